"""Benchmark (not a test): 1 h of simulated time, 6 DOF, 200 wave components, dt = 0.05 s.

Run ``python benchmarks/bench_timedomain.py`` (on one core: ``taskset -c 0 python ...``). Prints the
cold (first call, includes numba compilation unless cached) and warm wall times of the state-space
and convolution forms, then the warm time of 10 min simulated with an ``extra_force`` callback (a
Python-level linear mooring spring), which drives the same RK4 step from Python. Last, the state-space
path on a hull: the Series 60's zero-speed dataset (default grid), its radiation fitted with the
default ``STATESPACE_TOL`` (0.2 %) and the former 0.5 %: states, fit and 1 h run CPU time.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

import timedomain_analytic as ana  # noqa: E402

from striptheory import seastate  # noqa: E402
from striptheory.timedomain.simulate import CumminsModel, simulate  # noqa: E402


def main() -> None:
    ds = ana.rao_dataset(np.linspace(0.1, 3.0, 60), np.radians([0.0, 45.0, 90.0, 135.0, 180.0]))
    model = CumminsModel.from_dataset(ds)
    waves = seastate.random_components(lambda w: seastate.jonswap(w, 3.0, 9.0), 0.2, 2.5, 200,
                                       direction=np.radians(150.0), spreading=10.0, seed=1)
    b_visc = np.diag([2e5, 2e5, 0.0, 5e8, 0.0, 1.25e8])
    print("1 h simulated, 6 DOF, 200 components, dt = 0.05 s (72 000 RK4 steps)")
    for radiation in ("statespace", "convolution"):
        for label in ("cold", "warm"):
            t0 = time.perf_counter()
            out = simulate(model, waves, 3600.0, 0.05, radiation=radiation, viscous_damping=b_visc)
            dt = time.perf_counter() - t0
            extra = (f", {out.attrs['radiation_states']} radiation states" if radiation == "statespace"
                     else f", kernel {out.attrs['kernel_duration']} s")
            print(f"  {radiation:12s} {label}: {dt:6.2f} s wall{extra}; "
                  f"heave 2 std = {2 * float(out.motion.sel(dof='Heave').std()):.3f} m")
    k_moor = np.diag([5e4, 5e4, 0.0, 0.0, 0.0, 5e6])
    print("10 min simulated with an extra_force callback (linear mooring spring, 12 000 RK4 steps)")
    for radiation in ("statespace", "convolution"):
        simulate(model, waves, 1.0, 0.05, radiation=radiation, viscous_damping=b_visc,
                 extra_force=lambda t, x, v: -k_moor @ x)  # warm-up
        t0 = time.perf_counter()
        out = simulate(model, waves, 600.0, 0.05, radiation=radiation, viscous_damping=b_visc,
                       extra_force=lambda t, x, v: -k_moor @ x)
        dt = time.perf_counter() - t0
        print(f"  {radiation:12s} warm: {dt:6.2f} s wall; "
              f"surge std = {float(out.motion.sel(dof='Surge').std()):.3f} m")
    hull_statespace(waves)


def hull_statespace(waves) -> None:
    """CPU time of the state-space path on the Series 60 (zero speed), default fit and the former one."""
    import warnings

    from striptheory.api import compute_rao
    from striptheory.hull import load_hull
    from striptheory.timedomain.statespace import STATESPACE_TOL, fit_radiation_statespace

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = compute_rao(load_hull(ROOT / "hulls" / "series60_cb060"),
                         wave_direction=np.radians([0.0, 45.0, 90.0, 135.0, 180.0]))
    model = CumminsModel.from_dataset(ds)
    print("Series 60 (zero speed, default grid): 1 h simulated, state space, 200 components, dt = 0.05 s")
    for tol in (STATESPACE_TOL, 0.005):
        t0 = time.process_time()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            fit = fit_radiation_statespace(model.radiation_omega, model.radiation_added_mass,
                                           model.radiation_damping, model.added_mass_inf, tol=tol)
        t_fit = time.process_time() - t0
        with warnings.catch_warnings():  # the waves reach below the grid's 0.70 rad/s (a timing case)
            warnings.simplefilter("ignore")
            simulate(model, waves, 1.0, 0.05, statespace=fit)  # warm-up
            t0 = time.process_time()
            out = simulate(model, waves, 3600.0, 0.05, statespace=fit)
            t_run = time.process_time() - t0
        print(f"  ss_tol {tol:g}: {fit.n_states} states (max entry error {100 * fit.max_error:.2f} %), fit "
              f"{t_fit:.2f} s CPU, 1 h run {t_run:.2f} s CPU; heave 2 std = "
              f"{2 * float(out.motion.sel(dof='Heave').std()):.3f} m")


if __name__ == "__main__":
    main()
