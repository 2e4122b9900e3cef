"""Irregular seas in the linear time domain (issue 12): standard deviations against the spectral
prediction, drift of the unrestrained modes, and long runs at every speed and heading.

Run: ``python -m validation.timedomain_irregular [--quick] [--long-hours H] [--hulls a,b] [--std-hulls a,b]
[--froude 0,0.2,0.3] [--start steady|ramp] [--ss-tol TOL]`` (prints tables).

1. **Standard deviations.** Series 60 CB 0.60, JONSWAP Hs 3 m, Tp 9 s, gamma 3.3 (the README's sea),
   200 components, 1 h, dt 0.05 s, both memory forms, long-crested at 180, 135 and 90 deg and
   short-crested (cos-2s, s = 10) about 135 deg, Fn 0 (and Fn 0.2, 0.3 in head, bow and short-crested
   bow seas, STF form with ``heading_keeping="auto"``: the filtered autopilot, else the slowest of
   120, 60, 30 s the system check accepts); ``--std-hulls`` adds the S-175 (same sea). Prediction:
   the std over the statistics window of the *steady response of the realised components*,
   ``Re sum_k zeta_k X(w_k, beta_k) exp(-i w_e,k t)`` (:func:`steady_std`), ``X`` the frequency-domain
   solution of the dataset's own coefficients with the run's viscous roll damping
   (``timedomain_raos.frequency_domain_response``; equal to the dataset RAO where that damping is the
   dataset's), so that the comparison is not blurred by the sampling scatter of one realisation (of
   the order of 5-10 % for a narrow-banded roll over 1 h) nor by the beating of components that share
   an encounter frequency (short-crested seas at speed); next to it the ratios to the sum of the
   component variances ``sum_k a_k^2 |X|^2 / 2`` and to the continuous-spectrum prediction
   ``sqrt(int |RAO|^2 S dw)``. The runs start on the steady state of the components
   (``simulate(start="steady")``, the default; ``--start ramp``: from rest with the ramp), so the
   statistics cover the whole run; after a ramp they start after the ramp plus the least-damped
   mode's decay time (``timedomain_raos.settle_time``; :func:`statistics_start`). ``--ss-tol``: the
   state-space fit tolerance. Criterion: 3 % for the restored modes (heave, roll, pitch).
2. **Drift.** The linear model has no second-order force, so the mean velocity of surge, sway and yaw
   over the statistics window must be small against their oscillation: printed as the displacement of
   the least-squares linear trend over the window, over the mode's std (the mean wave drift force of
   second order is not in the linear model, so "beyond the second-order mean forces" means: ~0); in
   brackets the same trend of the steady response of the realised components (``steady_series``; at
   speed that of the bare hull, without speed and heading keeping): the trend a stationary record of
   that length has by itself.
3. **Long runs.** 3 h (``--long-hours``) at Fn 0, 0.2, 0.3, headings 180, 135, 90, 45, 0, Series 60 and
   S-175, state space (and the convolution for the Series 60 at 135 deg), the kernel speed form
   and STF (the default) with heading keeping (120, 60 or 30 s), with the dataset's linearised viscous
   roll damping: the system check passes (or refuses, printed), the run ends finite (the divergence
   guard stops a run beyond 90 deg or 10 ship lengths), and the largest |motion| is printed.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np

from striptheory import api, seastate
from striptheory.commands.simulate import _dataset_roll_damping
from striptheory.errors import InputError
from striptheory.hull import load_hull
from striptheory.timedomain import simulate as sim

from .cases._shared import hull_path
from .cases.timedomain_raos import frequency_domain_response, radiation_grid, settle_time

G = 9.81
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
HS, TP, GAMMA = 3.0, 9.0, 3.3


def _dataset(hull, fn, headings):
    u = fn * np.sqrt(G * float(hull.lpp))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = api.compute_rao(hull, wave_direction=np.radians(headings), forward_speed=[u])
        # radiation data at speed reaching below the waves' lowest encounter frequency, as the README
        # advises for `rao --radiation-output` (the acceptance case's grid, docs/timedomain.md)
        rad = (api.radiation_dataset(hull, omega=radiation_grid(ds["omega"].values), forward_speed=u)
               if u > 0 else None)
    return ds, sim.CumminsModel.from_dataset(ds, radiation=rad), u


def _waves(ds, heading, spreading, seed=1, n=200):
    w = ds.omega.values
    spec = lambda x: seastate.jonswap(x, HS, TP, GAMMA)  # noqa: E731
    return seastate.random_components(spec, float(w.min()), float(w.max()), n, direction=np.radians(heading),
                                      spreading=spreading, seed=seed, description="JONSWAP")


def _roll_damping(ds, heading, u):
    """Linear viscous roll damping of the dataset at the frequency of the largest roll response of the
    sea (beam seas' roll resonance in head and following seas, where roll is not excited)."""
    w_grid = ds.omega.values
    beta = np.radians(heading if heading not in (0.0, 180.0) else 90.0)
    sub = ds.isel(forward_speed=0).sel(wave_direction=beta, method="nearest")
    spec = seastate.jonswap(w_grid, HS, TP, GAMMA)
    roll_resp = np.abs(sub["RAO"].sel(influenced_dof="Roll").values) ** 2 * spec
    b_visc = np.zeros((6, 6))
    b_visc[3, 3] = _dataset_roll_damping(ds, float(w_grid[int(np.argmax(roll_resp))]), beta, u)
    return b_visc


#: the start of the runs (simulate's ``start``: "steady", the default, or "ramp") and the state-space
#: fit tolerance (None: simulate's default); set by main()'s --start and --ss-tol
RUN_OPTIONS = {"start": "steady", "ss_tol": None}


def _run(model, waves, duration, method, b_visc, u):
    """One run; at speed the STF form with heading_keeping="auto" (the filtered autopilot designed for
    these waves, else the slowest accepted unfiltered period) and the default speed keeping."""
    kw = {"speed_form": "stf", "heading_keeping": "auto"} if u > 0 else {}
    kw["start"] = RUN_OPTIONS["start"]
    if RUN_OPTIONS["ss_tol"] is not None:
        kw["ss_tol"] = RUN_OPTIONS["ss_tol"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, duration, 0.05, radiation=method, viscous_damping=b_visc, **kw)
    return out, {"heading_keeping": _hk_label(out)} if u > 0 else {}


def _hk_label(out) -> str:
    """Short label of the heading keeping a run used."""
    a = out.attrs
    if "heading_keeping_period" in a:
        return f"{a['heading_keeping_period']:g} s"
    if str(a.get("heading_keeping", "")).startswith("filtered"):
        notch = f" notch {a['heading_keeping_notch']:.2g}" if a.get("heading_keeping_notch") else ""
        return (f"filtered (order {a.get('heading_keeping_filter_order', '?')}, corner "
                f"{a.get('heading_keeping_filter_corner', float('nan')):.2g} rad/s{notch})")
    return str(a.get("heading_keeping", "off"))


#: seas of the standard-deviation table: (heading, spreading s or None) at Fn 0 and at speed
STD_SEAS_ZERO_SPEED = ((180.0, None), (135.0, None), (90.0, None), (135.0, 10.0))
STD_SEAS_SPEED = ((180.0, None), (135.0, None), (135.0, 10.0))


def steady_series(model, waves, rao, t) -> np.ndarray:
    """The steady linear response ``Re sum_k zeta_k X_k exp(-i w_e,k t)`` (len(t), 6) at the times ``t``
    (``rao`` (n, 6) the frequency-domain responses per unit amplitude of the components)."""
    we = np.asarray(model.encounter_frequency(waves.omega, waves.direction), dtype=float)
    zx = waves.complex_amplitude[:, None] * np.asarray(rao)
    x = np.zeros((len(t), 6))
    for k in range(len(we)):
        x += np.real(np.exp(-1j * we[k] * t)[:, None] * zx[k][None, :])
    return x


def steady_std(model, waves, rao, t) -> np.ndarray:
    """Std (6,) over the times ``t`` of the steady linear response ``Re sum_k zeta_k X_k exp(-i w_e,k t)``
    (``rao`` (n, 6) the frequency-domain responses per unit amplitude of the components): the exact
    prediction of the time domain over that window, cross terms included. The sum of the component
    variances equals it only when every pair of encounter frequencies is separated by more than
    ~2 pi / window; at speed in short-crested seas, components of different frequencies and directions
    share an encounter frequency (Series 60, Fn 0.2, 135 deg, s = 10: 15 pairs closer than 2 pi /
    3370 s) and the sum is off by up to 4 % (heave)."""
    return steady_series(model, waves, rao, t).std(axis=0)


def statistics_start(out, model, b_visc, duration) -> float:
    """Start [s] of the statistics window of a run: 0 after a steady start (the response is steady from
    t = 0; no component ramped), else the ramp plus the least-damped mode's decay time (at most half
    the run)."""
    if out.attrs.get("start") == "steady" and not out.attrs.get("steady_start_components_ramped", 0):
        return 0.0
    return float(out.attrs["ramp_time"]) + min(settle_time(model, b_visc), 0.5 * duration)


def std_table(duration=3600.0, methods=("statespace", "convolution"), froude=(0.0, 0.2, 0.3),
              hulls=("series60_cb060",)):
    worst = 0.0
    for name in hulls:
        worst = max(worst, _std_table_hull(name, duration, methods, froude))
    print(f"\nlargest |std / prediction - 1| of heave, roll, pitch: {100 * worst:.2f} % (criterion 3 %)")
    return worst


def _std_table_hull(name, duration, methods, froude):
    hull = load_hull(hull_path(name))
    print(f"\n## Standard deviations, {name}, JONSWAP Hs {HS} m Tp {TP} s, {duration:.0f} s, "
          "200 components")
    print("| Fn | sea | method | " + " | ".join(f"{d} td/steady (td/sum, td/spectral)"
                                               for d in ("Heave", "Roll", "Pitch"))
          + " | drift Su/Sw/Ya (trend over the window / std; the steady response's) | window |")
    print("|---|---|---|---|---|---|---|---|")
    worst = 0.0
    for fn in froude:
        seas = STD_SEAS_ZERO_SPEED if fn == 0 else STD_SEAS_SPEED
        ds, model, u = _dataset(hull, fn, [0.0, 45.0, 90.0, 135.0, 180.0])
        for heading, spreading in seas:
            waves = _waves(ds, heading, spreading)
            w_grid = ds.omega.values
            beta = np.radians(heading)
            sub = ds.isel(forward_speed=0).sel(wave_direction=beta, method="nearest")
            b_visc = _roll_damping(ds, heading, u)
            # prediction from the realised components
            var = np.zeros(6)
            rao_k = []
            for wk, ak, bk in zip(waves.omega, waves.amplitude, waves.direction, strict=True):
                b0 = float(np.angle(np.exp(1j * bk)))
                x = frequency_domain_response(model, float(wk), b0, b_visc)
                rao_k.append(x)
                var += 0.5 * ak**2 * np.abs(x) ** 2
            spec = seastate.jonswap(w_grid, HS, TP, GAMMA)
            m0 = np.array([seastate.spectral_moment(w_grid, seastate.response_spectrum(
                spec, sub["RAO"].sel(influenced_dof=d).values), 0) for d in DOFS])
            for method in methods:
                t0 = time.process_time()
                try:
                    out, kw = _run(model, waves, duration, method, b_visc, u)
                except InputError as exc:
                    print(f"| {fn:g} | {heading:g} s={spreading} | {method} | refused: {str(exc)[:120]} |")
                    continue
                start = statistics_start(out, model, b_visc, duration)
                t = out.time.values
                late = t >= start
                x = out.motion.values[late]
                std = x.std(axis=0)
                ref = steady_series(model, waves, np.array(rao_k), t[late])
                steady = ref.std(axis=0)
                cells = []
                for d in (2, 3, 4):
                    if d == 3 and spreading is None and heading in (0.0, 180.0):
                        cells.append("- (not excited)")
                        continue
                    r = std[d] / steady[d]
                    worst = max(worst, abs(r - 1))
                    cells.append(f"{r:.3f} ({std[d] / np.sqrt(var[d]):.3f}, {std[d] / np.sqrt(m0[d]):.3f})")
                span = t[late][-1] - t[late][0]
                drift = []
                for d in (0, 1, 5):  # least-squares trend over the window: displacement / std
                    slope = np.polyfit(t[late] - t[late][0], x[:, d], 1)[0]
                    drift.append(f"{abs(slope) * span / max(std[d], 1e-300):.3f}")
                drift_ref = []  # the same trend of the steady response of the components (at speed: of the
                # bare hull, without the speed and heading keeping)
                for d in (0, 1, 5):
                    slope = np.polyfit(t[late] - t[late][0], ref[:, d], 1)[0]
                    drift_ref.append(f"{abs(slope) * span / max(steady[d], 1e-300):.3f}")
                hk = f", hk {kw['heading_keeping']}" if kw.get("heading_keeping") else ""
                sea = f"{heading:g}" + (f" s={spreading:g}" if spreading else "")
                trends = f"{'/'.join(drift)} ({'/'.join(drift_ref)})"
                print(f"| {fn:g} | {sea} | {method}{hk} | " + " | ".join(cells) + f" | {trends} | "
                      f"{start:.0f}-{duration:.0f} s, cpu {time.process_time() - t0:.0f} s |", flush=True)
    return worst


def long_table(hours=3.0, hulls=("series60_cb060", "s175")):
    duration = 3600.0 * hours
    print(f"\n## {hours:g}-hour runs (JONSWAP Hs {HS} m Tp {TP} s), max |motion| and the system check")
    print("| hull | Fn | heading | form | result | max |Heave| m, |Roll| deg, |Pitch| deg | growth rate |")
    print("|---|---|---|---|---|---|---|")
    bad = 0
    for name in hulls:
        hull = load_hull(hull_path(name))
        for fn in (0.0, 0.2, 0.3):
            ds, model, u = _dataset(hull, fn, [0.0, 45.0, 90.0, 135.0, 180.0])
            for heading in (180.0, 135.0, 90.0, 45.0, 0.0):
                waves = _waves(ds, heading, None)
                b_visc = _roll_damping(ds, heading, u)
                forms = [("statespace", "kernel")] + ([("statespace", "stf")] if u > 0 else [])
                if name == "series60_cb060" and heading == 135.0:
                    forms.append(("convolution", "stf" if u > 0 else "kernel"))
                for method, form in forms:
                    kw = {}
                    try:
                        if form == "stf":
                            out, kw = _run(model, waves, duration, method, b_visc, u)
                        else:
                            with warnings.catch_warnings():
                                warnings.simplefilter("ignore")
                                extra = {k: v for k, v in RUN_OPTIONS.items() if v is not None}
                                out = sim.simulate(model, waves, duration, 0.05, radiation=method,
                                                   viscous_damping=b_visc, speed_form="kernel", **extra)
                    except InputError as exc:
                        print(f"| {name} | {fn:g} | {heading:g} | {method} {form} | "
                              f"refused: {str(exc)[:100]} | | |", flush=True)
                        bad += form == "kernel" or form == "stf"
                        continue
                    x = out.motion.values
                    ok = bool(np.all(np.isfinite(x)))
                    bad += not ok
                    mx = np.max(np.abs(x), axis=0)
                    hk = f" hk {kw['heading_keeping']}" if kw.get("heading_keeping") else ""
                    print(f"| {name} | {fn:g} | {heading:g} | {method} {form}{hk} | "
                          f"{'finite' if ok else 'NOT FINITE'} | {mx[2]:.2f}, {np.degrees(mx[3]):.1f}, "
                          f"{np.degrees(mx[4]):.1f} | "
                          f"{out.attrs['system_max_growth_rate']:.1e} |", flush=True)
    print(f"\nruns refused or not finite: {bad}")
    return bad


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="600 s statistics, state space only, Fn 0")
    ap.add_argument("--long-hours", type=float, default=3.0, help="length of the long runs [h]; 0: skip")
    ap.add_argument("--hulls", default="series60_cb060,s175", help="hulls of the long runs")
    ap.add_argument("--std-hulls", default="series60_cb060", help="hulls of the standard-deviation table")
    ap.add_argument("--froude", default="0,0.2,0.3", help="Froude numbers of the standard-deviation table")
    ap.add_argument("--skip-std", action="store_true")
    ap.add_argument("--start", choices=["steady", "ramp"], default="steady",
                    help="start of the runs (simulate's start: the components' steady state, or the ramp)")
    ap.add_argument("--ss-tol", type=float, help="state-space fit tolerance (default: simulate's)")
    args = ap.parse_args(argv)
    RUN_OPTIONS.update(start=args.start, ss_tol=args.ss_tol)
    print(f"start {args.start}, ss_tol {args.ss_tol if args.ss_tol is not None else 'default'}")
    if not args.skip_std:
        if args.quick:
            std_table(600.0, ("statespace",), (0.0,))
        else:
            std_table(froude=tuple(float(f) for f in args.froude.split(",")),
                      hulls=tuple(args.std_hulls.split(",")))
    if args.long_hours > 0:
        long_table(args.long_hours, tuple(args.hulls.split(",")))


if __name__ == "__main__":
    main()
