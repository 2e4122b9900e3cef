"""Where a ``striptheory rao`` process spends its numba time (issue 19): per compiled function, the
first-run compilation (a copy of the package with an empty numba cache, as a fresh install) and the
later runs' cache loading; and the CPU of the imports and of the rest.

Runs the PDStrip-sized Series 60 case of :mod:`bench_strip` in child processes (one core):

* ``cache``: numba cache warm; CPU of each cached entry point's first call (the cache index and data
  loaded; the first also initialises numba's target context), the imports before the run, the total;
* ``compile``: empty cache; per dispatcher the exclusive CPU of its compilation (its own type
  inference, lowering and the LLVM optimisation of its module with the callees linked in) and the
  inclusive CPU (with the callees it compiled), largest first.

    python benchmarks/bench_numba_kernels.py [cache|compile]   (default: both)

CPU time (``time.process_time``) in the child: a loaded machine inflates it less than the wall time,
but it is not immune (caches shared with the other processes); compare runs made at the same time.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

_CHILD = r"""
import json, sys, time
c_start = time.process_time()
import numba.core.caching as caching
import numba.core.dispatcher as dispatcher
mode, argv = sys.argv[1], sys.argv[2:]
stats, stack = {}, []
if mode == "cache":
    original = caching.Cache.load_overload
    def load_overload(self, sig, target_context):
        c = time.process_time()
        try:
            return original(self, sig, target_context)
        finally:
            name = self._name.split(" at ")[0].replace("<function ", "")
            stats[name] = stats.get(name, 0.0) + time.process_time() - c
    caching.Cache.load_overload = load_overload
else:
    original = dispatcher.Dispatcher.compile
    def compile(self, sig):
        c = time.process_time()
        stack.append(0.0)
        try:
            return original(self, sig)
        finally:
            dt = time.process_time() - c
            inner = stack.pop()
            if stack:
                stack[-1] += dt
            name = self.py_func.__module__ + "." + self.__qualname__
            excl, incl = stats.get(name, (0.0, 0.0))
            stats[name] = (excl + dt - inner, incl + dt)
    dispatcher.Dispatcher.compile = compile
c_numba = time.process_time()
from striptheory.cli import main
main(argv)
print(json.dumps({"stats": stats, "total": time.process_time(), "numba_import": c_numba - c_start}))
"""


def _child(mode: str, env: dict, cwd: str | None = None) -> dict:
    import json

    import bench_strip

    with tempfile.TemporaryDirectory() as out:
        argv = [*bench_strip.PDSTRIP_CLI, "--quiet", "-o", os.path.join(out, "r.nc")]
        res = subprocess.run([sys.executable, "-c", _CHILD, mode, *argv], env=env, cwd=cwd, check=True,
                             capture_output=True, text=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def cache_loading() -> None:
    _child("cache", dict(os.environ))  # fills the numba cache if needed
    best = min((_child("cache", dict(os.environ)) for _ in range(3)), key=lambda r: r["total"])
    stats = best["stats"]
    print(f"numba cache warm: {len(stats)} cached entry points loaded, {sum(stats.values()):.3f} s CPU "
          f"in all (the first includes numba's target-context set-up); whole process {best['total']:.2f} s "
          "CPU (best of 3)")
    for name, t in sorted(stats.items(), key=lambda kv: -kv[1]):
        print(f"  {t:7.3f} s  {name}")


def first_compilation(top: int = 15) -> None:
    import striptheory

    src = os.path.dirname(os.path.abspath(striptheory.__file__))
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copytree(src, os.path.join(tmp, "striptheory"),
                        ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
        env = dict(os.environ, PYTHONPATH=tmp, NUMBA_CACHE_DIR=os.path.join(tmp, "numba_cache"))
        res = _child("compile", env, cwd=tmp)
    stats = res["stats"]
    total = sum(e for e, _ in stats.values())
    print(f"empty numba cache: {len(stats)} functions compiled, {total:.2f} s CPU of compilation in a "
          f"{res['total']:.2f} s CPU process; largest (exclusive / inclusive of the callees it compiled):")
    for name, (excl, incl) in sorted(stats.items(), key=lambda kv: -kv[1][0])[:top]:
        print(f"  {excl:6.2f} s  {incl:6.2f} s  {name}")
    strip = {k: v for k, v in stats.items() if k.startswith("striptheory.strip.")}
    print(f"  strip kernels (striptheory.strip.*, the non-Frank ones of a rao): {len(strip)} functions, "
          f"{sum(e for e, _ in strip.values()):.2f} s CPU: "
          + ", ".join(f"{k.split('.')[-1]} {e:.2f}"
                      for k, (e, _) in sorted(strip.items(), key=lambda kv: -kv[1][0])))


if __name__ == "__main__":
    which = sys.argv[1:] or ["cache", "compile"]
    if "cache" in which:
        cache_loading()
    if "compile" in which:
        first_compilation()
