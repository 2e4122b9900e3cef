"""Benchmark: the speed figures of issue 19's "Done when", one core, CPU time (``time.process_time``,
and the children's CPU for the processes), with wall time alongside.

1. Full sweep: Wigley III (39 stations), 100 wave frequencies x 13 headings x 4 speeds, 6 DOF, Frank,
   Ikeda roll damping; the 2-D solve and the strip integration + equations of motion apart (warm,
   in-process). Target: the whole ``compute_rao`` <= 0.5 s.
2. PDStrip-sized: Series 60 CB 0.60 (41 stations), 40 wave lengths x 5 headings x 3 speeds, default
   loading, warm in-process (target 0.25 s) and as a whole CLI process with the numba cache warm
   (``striptheory rao series60_cb060 ...``, target 1.5 s).
3. First-call compilation: the same CLI run from a copy of the package in a temporary folder with an
   empty numba cache (a fresh install), then once more on that cache (target: compile <= 10 s, 0 s later).

Run: ``NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 python benchmarks/bench_strip.py [--no-cold]``
(``--no-cold`` skips 3, which takes ~20-30 s).

``python benchmarks/bench_strip.py split`` (:func:`split_2d`): where the 2-D part of the PDStrip-sized
case goes, warm, CPU per ``compute_rao`` (best of 5): the Frank per-frequency kernel (assembly and
solves), the Rankine matrices and the rest of the per-section set-up, the rest of the 2-D solve
(panelling, post-processing), and how many section-frequency solves carry the lid
(docs/sections_frank.md, "Fifth round").

Measured (issue 19, h19w, 2026-12-24 09:25-09:35, loaded shared machine, CPU; main ``9d580a3`` and h19w
alternately): fresh-install first-call compilation 15.1 -> 11.1 s (9.9 s in a quieter run;
``bench_numba_kernels.py compile``: 11.9 / 13.4 -> 9.9 / 10.6 s); PDStrip-sized ``compute_rao`` warm
0.409 / 0.400 -> 0.359 / 0.363 s (``split``: 0.383 / 0.389 -> 0.368 / 0.397 s; 2-D part 0.30-0.33 s:
kernel 0.17-0.18 s, set-up 0.08-0.09 s); full sweep 0.706 / 0.602 -> 0.681 / 0.648 s; CLI process
2.99 / 2.60 -> 2.77 / 2.81 s. Targets 0.25 s / 0.5 s / 1.5 s / 10 s.

Measured (issue 19, h19x, 2026-12-24 12:12-12:23, load 3.5-4.5 on the 2 shared cores, CPU; ``194d911``
and h19x alternately): ``split`` over 10 pairs, min / median: ``compute_rao`` 0.360 / 0.388 ->
0.320 / 0.361 s, 2-D solve 0.291 / 0.316 -> 0.265 / 0.289 s (kernel, unchanged, 0.168 / 0.180 ->
0.168 / 0.178 s; the 2-D solve without it 0.123 / 0.138 -> 0.097 / 0.111 s; per-section set-up 0.080 /
0.086 -> 0.063 / 0.070 s); full sweep 0.762 / 0.733 -> 0.679 / 0.721 s (2 pairs); numba compilation
unchanged (same 26 functions; 14.1 / 13.4 -> 12.5 / 14.6 s on this load).

Measured (issue 19, h19y, 2026-12-24 12:20-12:37, shared machine at load ~3, CPU, best of 3; ``194d911``
and h19y alternately; the strip integration, equations of motion and dataset, docs/strip_theory.md
"Third pass"): full sweep "strip + equations of motion" 0.250 / 0.248 -> 0.117 / 0.117 s, total
0.738 / 0.723 -> 0.586 / 0.588 s (the 2-D part 0.47 s on the loaded machine); PDStrip-sized "the rest"
0.059 / 0.062 -> 0.041 / 0.044 s, warm total 0.397 / 0.399 -> 0.357 / 0.385 s (2-D 0.31-0.33 s); with the
strip model memoized (no 2-D work at all): full sweep 0.20-0.29 -> 0.08-0.10 s, PDStrip-sized
0.041-0.072 -> 0.030-0.033 s. CLI process (numba cache warm) unchanged, 2.2-2.5 s both. Compilation
(``bench_numba_kernels.py compile``, same minutes): 10.16 / 9.88 -> 10.04 s (12:42, load ~5: 13.75 ->
13.21 s). RAOs and every dataset
variable equal to ``194d911`` to 8.5e-16 of each variable's peak on both cases.

Both merged (main, 2026-12-24 13:44, quiet machine, CPU, best of 3): full sweep 0.480 s (2-D 0.384 s,
strip + equations of motion 0.096 s; target 0.5 s met), PDStrip-sized 0.297 s (2-D 0.267 s; target
0.25 s), CLI process 1.99 s (target 1.5 s); first-call compilation ~9.9 s (13:40, the other core
busy; target 10 s). RAOs equal to those of f536e59 to 2.5e-13 of each mode's peak.

Measured (issue 19, h19fk, 2026-12-24 14:56-15:02, load 1.6-3.1 on the 2 shared cores, CPU; main
``e9fee37`` and h19fk alternately, separate processes; local refinement of the section grid, no start
on 41 nodes, table levels down to 2^-12; docs/sections_frank.md "Seventh round"): PDStrip-sized
``compute_rao`` warm (minimum of 12 calls, 4 pairs) 0.327 / 0.320 / 0.309 / 0.299 -> 0.262 / 0.311 /
0.259 / 0.253 s; ``split`` (3 pairs) 2-D solve 0.322 / 0.290 / 0.299 -> 0.337 / 0.240 / 0.252 s (the
first pair disturbed), kernel 0.199 / 0.186 / 0.187 -> 0.195 / 0.140 / 0.145 s, 1001 -> 887
section-frequency solves; full sweep (minimum of 6, 3 pairs) 0.515 / 0.496 / 0.487 -> 0.399 / 0.405 /
0.400 s (1599 -> 1135 solves); compilation unchanged (the same compiled code but for one constant;
10.58 / 10.11 -> 10.66 / 10.50 s at 15:12, load 1). RAOs within 4.2e-5 (PDStrip-sized) and 1.1e-4 (full
sweep) of each mode's peak of main. Over 11 PDStrip-sized pairs the cut is 0.009-0.080 s, median
0.046 s (median ratio 0.85; target of the round 0.065 s).

Measured (2026-12-24 20:30, session of the evening, a quiet host, after the 78-panel default and the
round-off mirror parity of the potentials; best of 3, two runs): full sweep 0.299 / 0.301 s (2-D 0.222 /
0.228 s, strip + equations of motion 0.077 / 0.072 s), 0.368 / 0.378 s on a freshly loaded hull;
PDStrip-sized 0.179 / 0.192 s (2-D 0.153 / 0.174 s), 0.256 / 0.269 s fresh; CLI process 1.080 / 1.196 s;
fresh install: first CLI run 9.19 s, second 1.31 s, compilation ~7.9 s. At 20:16 on another quiet host:
0.267 s, 0.161 s, CLI 0.939 s, first run 6.99 s (compilation ~5.8 s). Every target of issue 19 is met on
both; the shared host of the afternoon was 10-30 % slower and missed some (above).
"""

from __future__ import annotations

import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from striptheory.api import compute_rao, default_section_solver  # noqa: E402
from striptheory.hull import load_hull  # noqa: E402
from striptheory.strip.section_grid import N_SECTION_SOLVES  # noqa: E402


def main() -> None:
    hull = load_hull("wigley:III")
    n_st = len(hull.underwater_sections())
    omega = np.linspace(2.0, 12.0, 100)      # Wigley III model, L = 3 m: lambda/L ~ 0.14 .. 5
    betas = np.radians(np.linspace(0.0, 180.0, 13))
    speeds = np.array([0.0, 0.5, 1.0, 1.6])  # Fn up to 0.3
    loading = {"mass": "displacement", "cog": [1.5, 0.0, 0.1875], "radii_of_gyration": [0.1, 0.75, 0.75]}
    frank = default_section_solver("frank")
    timings: dict[str, float] = {}

    def timed_solver(contours, w, rho, g, **kw):
        t0, c0 = time.perf_counter(), time.process_time()
        out = frank(contours, w, rho, g, **kw)
        timings["2-D solve"] = timings.get("2-D solve", 0.0) + time.perf_counter() - t0
        timings["2-D cpu"] = timings.get("2-D cpu", 0.0) + time.process_time() - c0
        timings["n_2d"] = timings.get("n_2d", 0) + len(contours) * w.size  # section-frequency solves
        return out

    timed_solver.reuses_setups = frank.reuses_setups  # as the package's solver (the set-ups kept)

    kwargs = dict(omega=omega, wave_direction=betas, forward_speed=speeds, method="frank",
                  section_solver=timed_solver, roll_damping={"ikeda": True},
                  n_section_solves=N_SECTION_SOLVES)  # as for the package's solver (a given one: off)
    compute_rao(hull, loading, **{**kwargs, "omega": omega[:3], "wave_direction": betas[:2]})  # warm-up
    best = None
    for _ in range(3):
        timings.clear()
        t0, c0 = time.perf_counter(), time.process_time()
        ds = compute_rao(hull, loading, **kwargs)
        total, cpu = time.perf_counter() - t0, time.process_time() - c0
        if best is None or cpu < best[1]:
            best = (total, cpu, dict(timings))
    total, cpu, timings = best
    print(f"full sweep: Wigley III, stations {n_st}, wave frequencies {omega.size}, headings {betas.size}, "
          f"speeds {speeds.size}; 2-D: {timings['n_2d']} section-frequency solves "
          f"(grid {ds.attrs['section_omega'].size}, spline estimate {ds.attrs['section_spline_error']:.1e}), "
          f"Frank defaults; best of 3")
    print(f"  2-D solve (sections):          {timings['2-D cpu']:7.3f} s CPU "
          f"({timings['2-D solve']:.3f} s wall)")
    print(f"  strip + equations of motion:   {cpu - timings['2-D cpu']:7.3f} s CPU "
          f"({total - timings['2-D solve']:.3f} s wall)")
    print(f"  total compute_rao (warm):      {cpu:7.3f} s CPU ({total:.3f} s wall)   (target 0.5 s)")
    print(f"  RAO array {ds.RAO.shape}, finite: {bool(np.isfinite(ds.RAO.values).all())}")
    fresh = min(_timed_cpu(lambda: compute_rao(_fresh_hull("wigley:III"), loading, **kwargs))[1]
                for _ in range(3))
    print(f"  total on a freshly loaded hull (no memoized hydrostatics, equilibrium, double body): "
          f"{fresh:7.3f} s CPU")


def _fresh_hull(spec: str):
    """The hull loaded anew: what a first compute_rao on a hull costs (the Hull memoizes its
    hydrostatics, equilibrium and double body, so a repeated call on the same hull and condition
    skips them)."""
    return load_hull(spec)


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PDSTRIP_CLI = ["rao", os.path.join(ROOT, "hulls", "series60_cb060"), "--froude", "0,0.15,0.3",
               "--headings", "180,135,90,45,0", "--wavelength-ratio", "0.3:3:40"]


def pdstrip_sized() -> None:
    """The PDStrip-sized case of issue 19: Series 60 CB 0.60 (41 stations), 40 wave lengths
    lambda/L 0.3-3, 5 headings, 3 speeds (Fn 0, 0.15, 0.3), default loading, warm, in-process."""
    hull = load_hull("hulls/series60_cb060")
    length = 25.5
    lam = np.linspace(0.3, 3.0, 40) * length
    kwargs = dict(omega=np.sqrt(2 * np.pi * 9.81 / lam), wave_direction=np.radians([180, 135, 90, 45, 0]),
                  forward_speed=np.array([0.0, 0.15, 0.3]) * np.sqrt(9.81 * length))
    compute_rao(hull, None, **kwargs)  # warm-up (compilation or cache load)
    runs = [_timed_cpu(lambda: compute_rao(hull, None, **kwargs)) for _ in range(3)]
    wall, cpu = min(r[0] for r in runs), min(r[1] for r in runs)
    print(f"PDStrip-sized: Series 60, 41 stations, 40 x 5 x 3: compute_rao warm {cpu:6.3f} s CPU "
          f"({wall:.3f} s wall; best of 3; target 0.25 s)")
    frank = default_section_solver("frank")
    spent = [0.0]

    def timed_solver(contours, w, rho, g, **kw):
        c0 = time.process_time()
        out = frank(contours, w, rho, g, **kw)
        spent[0] += time.process_time() - c0
        return out

    timed_solver.reuses_setups = frank.reuses_setups

    split = []
    for _ in range(3):  # the package's solver, timed (n_section_solves as for it: a given one turns it off)
        spent[0] = 0.0
        cpu_all = _timed_cpu(lambda: compute_rao(hull, None, section_solver=timed_solver,
                                                 n_section_solves=N_SECTION_SOLVES, **kwargs))[1]
        split.append((cpu_all - spent[0], spent[0]))
    rest, two_d = min(split)
    print(f"  of which 2-D solve {two_d:6.3f} s CPU, the rest (strip + equations of motion + dataset) "
          f"{rest:6.3f} s CPU (best of 3)")
    fresh = min(_timed_cpu(lambda: compute_rao(_fresh_hull("hulls/series60_cb060"), None, **kwargs))[1]
                for _ in range(3))
    print(f"  on a freshly loaded hull (no memoized hydrostatics, equilibrium, double body): "
          f"{fresh:6.3f} s CPU")


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cli_run(env: dict | None = None, cwd: str | None = None) -> tuple[float, float]:
    """Wall and CPU time of one ``python -m striptheory rao ...`` process (the PDStrip-sized case)."""
    with tempfile.TemporaryDirectory() as out:
        t0, c0 = time.perf_counter(), _children_cpu()
        subprocess.run([sys.executable, "-m", "striptheory", *PDSTRIP_CLI, "-o", os.path.join(out, "r.nc")],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, cwd=cwd)
        return time.perf_counter() - t0, _children_cpu() - c0


def installed_env() -> dict:
    """The environment without ``PYTHONDONTWRITEBYTECODE``: the package's bytecode is written on the
    first run and read later, as for an installed package (with the variable set and no
    ``__pycache__``, every process compiles the package's sources, 0.1-0.2 s; docs/startup.md)."""
    return {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def cli_warm() -> None:
    env = installed_env()
    cli_run(env)  # fills the OS file cache, the bytecode and, if needed, the numba cache
    runs = [cli_run(env) for _ in range(3)]
    print(f"PDStrip-sized as a CLI process (numba cache warm): {min(r[1] for r in runs):6.3f} s CPU "
          f"({min(r[0] for r in runs):.3f} s wall; best of 3; target 1.5 s)")


def cli_cold() -> None:
    """The CLI run from a copy of the package with an empty numba cache, then again on that cache."""
    import striptheory

    src = os.path.dirname(os.path.abspath(striptheory.__file__))
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copytree(src, os.path.join(tmp, "striptheory"),
                        ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
        env = dict(os.environ, PYTHONPATH=tmp, NUMBA_CACHE_DIR=os.path.join(tmp, "numba_cache"))
        cold = cli_run(env, cwd=tmp)
        warm = cli_run(env, cwd=tmp)
    print(f"fresh install (package copy, empty numba cache): first CLI run {cold[1]:6.2f} s CPU "
          f"({cold[0]:.1f} s wall), second {warm[1]:6.2f} s CPU ({warm[0]:.1f} s wall); first-call "
          f"compilation ~{cold[1] - warm[1]:.1f} s CPU (target 10 s)")


def _timed_cpu(f) -> tuple[float, float]:
    t0, c0 = time.perf_counter(), time.process_time()
    f()
    return time.perf_counter() - t0, time.process_time() - c0


def split_2d(repeats: int = 5) -> None:
    """The 2-D part of the PDStrip-sized case by function (CPU, best of ``repeats`` whole runs)."""
    import striptheory.sections.frank_fast as ff
    from striptheory.sections.frank_fast import lid_weight

    hull = load_hull("hulls/series60_cb060")
    length = 25.5
    lam = np.linspace(0.3, 3.0, 40) * length
    kwargs = dict(omega=np.sqrt(2 * np.pi * 9.81 / lam), wave_direction=np.radians([180, 135, 90, 45, 0]),
                  forward_speed=np.array([0.0, 0.15, 0.3]) * np.sqrt(9.81 * length))
    frank = default_section_solver("frank")
    spent: dict[str, float] = {}
    lids = {"plain": 0, "blend": 0, "lid": 0}

    def timed(name, f):
        def g(*args, **kw):
            c0 = time.process_time()
            try:
                return f(*args, **kw)
            finally:
                spent[name] = spent.get(name, 0.0) + time.process_time() - c0
        return g

    def count_lids(geometry, n, lid_on, lid_full, kks, *rest):
        for k in kks[rest[3]:rest[4]]:  # rest: rhs_s, rhs_a, table, lo, hi, outputs
            x = lid_weight(k, lid_on, lid_full) if geometry[2].size > n else 0.0
            lids["plain" if x == 0.0 else "lid" if x == 1.0 else "blend"] += 1
        return frequencies(geometry, n, lid_on, lid_full, kks, *rest)

    solver = timed("2-D solve", frank)
    solver.reuses_setups = frank.reuses_setups
    saved = {name: getattr(ff, name) for name in ("_assemble_block", "_solve_block", "rankine_hull_both",
                                                  "frank_fast_setup")}
    import striptheory.sections.frank as fr
    frequencies = fr.frank_fast_frequencies
    saved_setup = fr.frank_fast_setup
    try:
        for name, f in saved.items():
            setattr(ff, name, timed(name, f))
        fr.frank_fast_setup = ff.frank_fast_setup
        fr.frank_fast_frequencies = count_lids
        best = None
        for _ in range(repeats):
            spent.clear()
            for key in lids:
                lids[key] = 0
            cpu = _timed_cpu(lambda: compute_rao(hull, None, section_solver=solver,
                                                 n_section_solves=N_SECTION_SOLVES, **kwargs))[1]
            if best is None or cpu < best[0]:
                best = (cpu, dict(spent), dict(lids))
    finally:
        for name, f in saved.items():
            setattr(ff, name, f)
        fr.frank_fast_setup = saved_setup
        fr.frank_fast_frequencies = frequencies
    cpu, spent, lids = best
    n_solves = sum(lids.values())
    kernel = spent["_assemble_block"] + spent["_solve_block"]
    print(f"PDStrip-sized 2-D part, warm, CPU per compute_rao (best of {repeats}): compute_rao {cpu:.3f} s, "
          f"2-D solve {spent['2-D solve']:.3f} s, {n_solves} section-frequency solves "
          f"(plain {lids['plain']}, blend {lids['blend']}, lid {lids['lid']})")
    print(f"  per-frequency kernel {kernel:.3f} s ({1e6 * kernel / n_solves:.0f} us a solve, both parities): "
          f"assembly {spent['_assemble_block']:.3f} s, solves {spent['_solve_block']:.3f} s")
    print(f"  per-section set-up {spent['frank_fast_setup']:.3f} s (Rankine matrices "
          f"{spent['rankine_hull_both']:.3f} s); the rest of the 2-D solve (panelling, post-processing) "
          f"{spent['2-D solve'] - kernel - spent['frank_fast_setup']:.3f} s; the section-grid spline and the "
          f"strip theory are outside the 2-D solve")


if __name__ == "__main__":
    if sys.argv[1:2] == ["split"]:
        split_2d()
        sys.exit()
    main()
    pdstrip_sized()
    cli_warm()
    if "--no-cold" not in sys.argv[1:]:
        cli_cold()
