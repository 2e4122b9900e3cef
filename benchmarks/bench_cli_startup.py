"""Start-up time of the command line: ``striptheory --help`` and each ``striptheory CMD --help``.

Prints the best and the median wall time of ``REPEAT`` fresh processes each (warm: the files are in
the OS cache after the first), and the median CPU time (user + system) of the process, which a loaded
(shared) machine inflates much less than the wall time. Target: under 1 s each (issue 17); only the
command being run is imported and command modules import nothing heavy at module level
(tests/test_packaging.py). Then the whole ``rao`` process of the PDStrip-sized Series 60 case with the
numba cache warm (issue 19, target 1.5 s; :func:`bench_strip.cli_warm`) and where its imports go
(``python -X importtime``, the largest top-level packages).

    python benchmarks/bench_cli_startup.py [REPEAT]
    python benchmarks/bench_cli_startup.py compare NAME=PYTHON[@PYTHONPATH] ...   # installs interleaved

Figures (2026-12-24 14:24-14:28 UTC, load 1.6-2.7, CPU best / median of 5 interleaved, two runs; `compare`
with fresh venvs of main e9fee37 and of the h19cli branch, and /work/venv with each tree on PYTHONPATH;
docs/startup.md): the warm PDStrip-sized ``rao`` process in a fresh core install (no dask) 1.67-1.68 /
1.72 s on main, 1.44-1.47 / 1.47-1.50 s with scipy.interpolate and scipy.optimize off the rao path
(target 1.5 s); in /work/venv (dask installed: xarray imports dask.array, and with it scipy.fft, sparse,
special, for every Variable, +0.25-0.3 s) 1.81-1.88 / 1.88-1.93 s on main, 1.71-1.78 / 1.77-1.85 s.
"""

from __future__ import annotations

import pkgutil
import resource
import statistics
import subprocess
import sys
import time

import striptheory.commands

REPEAT = int(sys.argv[1]) if len(sys.argv) > 1 and sys.argv[1].isdigit() else 5
TARGET = 1.0  # s


def _bench_strip():
    """benchmarks/bench_strip.py as a module (its PDStrip-sized CLI case and installed environment)."""
    import os

    here = os.path.dirname(os.path.abspath(__file__))
    if here not in sys.path:
        sys.path.insert(0, here)
    import bench_strip

    return bench_strip


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(argv: list[str]) -> tuple[list[float], list[float]]:
    wall, cpu = [], []
    for _ in range(REPEAT + 1):  # the first run warms the OS file cache and is dropped
        t0, c0 = time.perf_counter(), _children_cpu()
        subprocess.run([sys.executable, "-m", "striptheory", *argv], check=True, stdout=subprocess.DEVNULL)
        wall.append(time.perf_counter() - t0)
        cpu.append(_children_cpu() - c0)
    return wall[1:], cpu[1:]


def main() -> None:
    commands = [m.name for m in pkgutil.iter_modules(striptheory.commands.__path__)
                if not m.name.startswith("_")]
    t0, c0 = time.perf_counter(), _children_cpu()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    print(f"python itself: {time.perf_counter() - t0:.3f} s wall, {_children_cpu() - c0:.3f} s CPU")
    print(f"{'command':32s} {'best [s]':>9s} {'median [s]':>11s} {'CPU [s]':>8s}  target < {TARGET:g} s")
    worst = 0.0
    for argv in [["--help"], ["--version"]] + [[c, "--help"] for c in commands]:
        t, c = timed(argv)
        worst = max(worst, statistics.median(t))
        print(f"{'striptheory ' + ' '.join(argv):32s} {min(t):9.3f} {statistics.median(t):11.3f} "
              f"{statistics.median(c):8.3f}")
    print(f"slowest median wall time {worst:.3f} s: {'within' if worst < TARGET else 'ABOVE'} the target")

    bench_strip = _bench_strip()

    bench_strip.cli_warm()
    cli_variants(bench_strip.PDSTRIP_CLI)
    phase_breakdown(bench_strip.PDSTRIP_CLI)
    import_breakdown(bench_strip.PDSTRIP_CLI)


_HIDE_DASK = """
import runpy, sys
sys.modules["dask"] = None  # as if not installed: importlib.util.find_spec -> None, import -> ImportError
sys.argv = ["striptheory", *sys.argv[1:]]
runpy.run_module("striptheory", run_name="__main__", alter_sys=True)
"""


def cli_variants(argv: list[str], repeat: int = 3) -> None:
    """CPU of the warm ``rao`` process as installed and with dask hidden (xarray imports dask and
    dask.array whenever it is installed; a core install, without the test/sweep extras, has no dask).
    Interleaved, best of ``repeat``, with the bytecode written (:func:`bench_strip.installed_env`)."""
    import tempfile

    bench_strip = _bench_strip()

    variants = {"as installed": False, "dask hidden": True}
    best: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as out:
        for i in range(repeat + 1):  # the first round warms the caches and is dropped
            for name, hide in variants.items():
                cmd = [sys.executable, "-c", _HIDE_DASK] if hide else [sys.executable, "-m", "striptheory"]
                c0 = _children_cpu()
                subprocess.run([*cmd, *argv, "--quiet", "-o", f"{out}/r.nc"], check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               env=bench_strip.installed_env())
                if i:
                    best[name] = min(best.get(name, float("inf")), _children_cpu() - c0)
    print(f"rao process (quiet), CPU best of {repeat}: "
          + ", ".join(f"{k} {v:.3f} s" for k, v in best.items()))


_PHASES = """
import gc, json, sys, time
gc.set_threshold(10_000, *gc.get_threshold()[1:])  # as the program does (striptheory.cli._GC_YOUNG)
if sys.argv[1] == "hide":
    sys.modules["dask"] = None
marks, last = {}, time.process_time()
def mark(name):
    global last
    now = time.process_time()
    marks[name] = now - last
    last = now
import numpy
mark("numpy")
import pandas, xarray
mark("pandas + xarray")
import numba
mark("numba")
import scipy.linalg
mark("scipy.linalg (numba's target set-up needs it)")
import netCDF4, shapely
mark("netCDF4, shapely")
import striptheory.api, striptheory.cli
mark("striptheory")
from numba.core.registry import cpu_target
cpu_target.target_context.refresh()
mark("numba target set-up (first cached kernel)")
assert striptheory.cli.main(sys.argv[2:]) == 0
mark("the run (work, cache loading, files)")
marks["dask imported"] = float(sys.modules.get("dask") is not None)
marks["scipy.optimize/interpolate imported"] = float("scipy.optimize" in sys.modules
                                                     or "scipy.interpolate" in sys.modules)
print(json.dumps(marks))
"""


def phase_breakdown(argv: list[str], repeat: int = 3) -> None:
    """CPU of the phases of the warm ``rao`` process (best of ``repeat`` each; dask hidden and as
    installed): the imports the run needs in order, numba's target set-up (which every process with a
    cached kernel pays before loading it), then the run itself (the tear-down, which the program skips,
    is not in it). What lies below the work: the imports and the target set-up, the floor of the
    whole-process figure with these libraries."""
    import json
    import tempfile

    bench_strip = _bench_strip()

    for variant in ("hide", "installed"):
        best: dict[str, float] = {}
        with tempfile.TemporaryDirectory() as out:
            for _ in range(repeat):
                res = subprocess.run([sys.executable, "-c", _PHASES, variant, *argv, "--quiet", "-o",
                                      f"{out}/r.nc"], check=True, capture_output=True, text=True,
                                     env=bench_strip.installed_env())
                for k, v in json.loads(res.stdout.strip().splitlines()[-1]).items():
                    best[k] = min(best.get(k, float("inf")), v)
        dask = "imported" if best.pop("dask imported") else "not imported"
        sp = "imported" if best.pop("scipy.optimize/interpolate imported") else "not imported"
        name = "dask hidden" if variant == "hide" else "as installed"
        print(f"rao process phases, CPU best of {repeat} ({name}, dask {dask}, "
              f"scipy.optimize/interpolate {sp}): "
              + ", ".join(f"{k} {v:.3f} s" for k, v in best.items()) + f"; sum {sum(best.values()):.3f} s")


def import_breakdown(argv: list[str]) -> None:
    """Cumulative import time [wall] of the heavy packages (each package's own top module, wherever it is
    first imported) and of all imports of one ``striptheory ARGV`` process."""
    import re
    import tempfile

    with tempfile.TemporaryDirectory() as out:
        res = subprocess.run([sys.executable, "-X", "importtime", "-m", "striptheory", *argv, "-o",
                              f"{out}/r.nc"], check=True, capture_output=True, text=True)
    heavy = ("numpy", "scipy.optimize", "scipy.interpolate", "xarray", "pandas", "numba", "dask",
             "dask.array", "distributed", "netCDF4", "tqdm", "matplotlib")
    found: dict[str, int] = {}
    total = 0
    for line in res.stderr.splitlines():
        m = re.match(r"import time:\s+\d+ \|\s+(\d+) \| (\s*)(\S+)$", line)
        if not m:
            continue
        if not m.group(2):
            total += int(m.group(1))
        if m.group(3) in heavy and m.group(3) not in found:
            found[m.group(3)] = int(m.group(1))
    print(f"imports of that process: {total / 1e6:.2f} s wall in all, of which "
          + ", ".join(f"{k} {v / 1e6:.2f} s" for k, v in sorted(found.items(), key=lambda kv: -kv[1]))
          + " (nested: a package's time includes what it imports)")


def compare(specs: list[str], repeat: int = 5) -> None:
    """CPU (user + system) of the warm PDStrip-sized ``rao`` process for several installs, interleaved,
    best and median of ``repeat`` rounds after one warming round (numba cache, bytecode, OS file cache;
    a fresh install compiles its numba cache on that first run). Each spec is ``NAME=PYTHON`` or
    ``NAME=PYTHON@PYTHONPATH`` (a package tree put first on the path, e.g. a checkout run in the dev
    venv); the processes run in an empty directory with ``PYTHONPATH`` only as given."""
    import tempfile

    bench_strip = _bench_strip()

    variants = {}
    for spec in specs:
        name, _, rest = spec.partition("=")
        python, _, path = rest.partition("@")
        env = {k: v for k, v in bench_strip.installed_env().items() if k != "PYTHONPATH"}
        if path:
            env["PYTHONPATH"] = path
        variants[name] = (python, env)
    cpu: dict[str, list[float]] = {name: [] for name in variants}
    with tempfile.TemporaryDirectory() as out:
        for i in range(repeat + 1):  # the first round warms everything and is dropped
            for name, (python, env) in variants.items():
                c0 = _children_cpu()
                subprocess.run([python, "-m", "striptheory", *bench_strip.PDSTRIP_CLI, "--quiet", "-o",
                                f"{out}/r.nc"], check=True, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, env=env, cwd=out)
                if i:
                    cpu[name].append(_children_cpu() - c0)
    for name, c in cpu.items():
        print(f"rao process, {name}: CPU best {min(c):.3f} s, median {statistics.median(c):.3f} s "
              f"(of {repeat}, interleaved)")


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "compare":
        compare(sys.argv[2:])
    else:
        main()
