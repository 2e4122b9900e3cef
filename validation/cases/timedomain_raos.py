"""Linear time domain against the frequency-domain RAOs (issue 12): Series 60 CB = 0.60 and S-175 at
Fn 0, 0.2, 0.3, headings 180, 135, 90, 45, 0, both radiation memory forms, all six modes.

For every condition the package's default frequency grid is used (``compute_rao`` defaults; at speed
the encounter-frequency radiation dataset of ``api.radiation_dataset`` on the grid's frequencies).
Frequencies: five wave frequencies around the peak of each resonant mode the heading excites (heave
and pitch; roll off head and following seas), united. The model is linear, so all of them run at
once: one simulation per condition and memory form with one regular component (0.05 m) per
frequency, and the steady complex amplitude of each encounter frequency (and of the wave elevation at
the origin) is fitted by least squares together (cosine and sine per frequency, plus a constant and a
linear drift). Frequencies whose encounter frequencies lie closer than ``MIN_SEPARATION`` (following
seas) or below ``MIN_ENCOUNTER`` (where the RAO is not a steady response) or below the radiation
grid (the reference would extrapolate the coefficients; following seas at speed) are left out and
counted. At speed the radiation dataset is computed on the default grid's frequencies taken as
encounter frequencies and two more below them, down to 0.75 x the lowest (``radiation_grid``: data
under the lowest judged encounter frequency for the fit and the kernel; those points are not judged).
A condition whose every point lies below the wave grid (following seas at Fn 0.3: for ``w < g / U``
the encounter frequency is at most ``g / (4 U)``, 0.52 rad/s for the Series 60 and 0.20 for the
S-175, below the heave and pitch resonances; the grid's |RAO| peaks lie there, so the points are the
five wave frequencies around each peak, not a resonance; negative encounter frequencies, ``w > g / U``,
are not judged) gets its own radiation grid, continued at the wave grid's spacing down to 0.75 x its
lowest encounter frequency (``radiation_grid(w, lowest)``, ``own_radiation_grid``), and those points
are judged
(a grid reaching down to 0.1 rad/s was tried: with it no unfiltered heading
keeping of 120, 60 or 30 s stabilised the Series 60 at Fn 0.2, +0.034 1/s, a sway-yaw mode; with the
filtered autopilot a grid extended to 0.5 x its lowest frequency passes there, but it does not fix the
S-175 beam-sea yaw at the bottom of the grid: docs/timedomain.md, h12m).

Duration per condition (``START = "steady"``, the default of ``simulate``): the run starts on the
model's own steady state (``start="steady"``: each component's steady response of the time-domain
system, fitted memory, speed terms and controllers included), runs ``START_SKIP`` s and then the
``FIT_WINDOW`` s that are fitted; the fitted amplitudes are those the integration keeps, so a model
whose time integration drifts from its steady state (or a start that was not steady) shows in them.
With ``START = "ramp"`` (the runs before 24 Dec 2026, 11:00): the start-up ramp
(``simulate.default_ramp_time``), then the decay time to 0.2 % of the least damped restored mode
(``ln 500 / (zeta omega_n)``, zeta and omega_n from the coefficients, heave, roll and pitch) or, at
speed, of the slowest mode the heading keeping changed (the run's ``heading_keeping_settle_time``,
from the closed loop's eigenvalues), whichever is longer, then ``FIT_WINDOW`` s that are fitted (at
most ``MAX_DURATION``).

Criteria (per mode and frequency): amplitude ``||X_td| - |X_fd|| / max(|X_fd|, SMALL x peak) <= 2 %``
and phase ``|arg(X_td / X_fd)| <= 3 deg``, where ``peak`` is the mode's largest |RAO| over the five
grid and every heading of the condition (hull, Fn): a response below ``SMALL`` (5 %) of that peak is
judged relative to 5 % of the peak, and its phase is not judged. At forward speed the STF form
(``speed_form="stf"``) runs with ``heading_keeping="auto"``: the filtered autopilot designed for the
condition's components (docs/timedomain.md; regular waves: one exact notch per encounter frequency, so
that it does not act at them), else the slowest unfiltered heading keeping of T = 120,
60, 30 s that the system check accepts; its effect on sway/roll/yaw is part of what is measured here.
A condition whose system the check refuses fails all its points, with the message in the report.
Reference: the RAOs of the same dataset (the frequency-domain solution of the same coefficients).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from ..report import CaseResult, Markdown, finish
from ._shared import G, load_hull, require

NAME = "timedomain_raos"
DESCRIPTION = "Cummins time domain vs RAOs: S60 and S-175, Fn 0/0.2/0.3, 5 headings, both memory forms"
HEAVY = True
HULLS = ("series60_cb060", "s175")
FROUDE = (0.0, 0.2, 0.3)
HEADINGS = (180.0, 135.0, 90.0, 45.0, 0.0)
METHODS = ("statespace", "convolution")
AMPLITUDE = 0.05
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
SMALL = 0.05
MIN_SEPARATION = 0.02
MIN_ENCOUNTER = 0.15
FIT_WINDOW = 400.0
MAX_DURATION = 3000.0
START = "steady"  # "steady": simulate's steady start, START_SKIP + FIT_WINDOW s; "ramp": ramp + settling
START_SKIP = 100.0
HEADING_KEEPING = "auto"  # at speed: the filtered autopilot, else the slowest of 120, 60, 30 s
#: at speed the radiation grid reaches below the waves' lowest (encounter) frequency: this many points
#: down to ``RADIATION_LOW_FACTOR`` x the lowest, then the waves' frequencies (radiation_grid)
RADIATION_LOW_POINTS = 2
RADIATION_LOW_FACTOR = 0.75


def peak_frequencies(omega, rao_abs, n=5):
    """``n`` grid frequencies centred on the peak of |RAO| (inside the grid)."""
    k = int(np.argmax(rao_abs))
    lo = min(max(k - n // 2, 0), max(len(omega) - n, 0))
    return np.asarray(omega[lo:lo + n], dtype=float)


def radiation_grid(omega, lowest=None):
    """Encounter frequencies of the radiation dataset at speed: the wave grid ``omega`` (its coefficients
    unchanged, so the reference is the same) and points below it.

    ``lowest`` None (or not below the grid): ``RADIATION_LOW_POINTS`` points evenly spaced from
    ``RADIATION_LOW_FACTOR`` x the grid's lowest frequency: data for the fit and the kernel under the
    lowest judged encounter frequency, which is otherwise the bottom of the grid (docs/timedomain.md,
    h12m; 0.5 x made the S-175 at Fn 0.3 unstable in beam seas). ``lowest`` below the grid (the lowest
    encounter frequency a condition judges, e.g. following seas at speed): the grid continued down with
    its own lowest spacing to ``RADIATION_LOW_FACTOR`` x ``lowest``, so that the judged points lie inside
    data as dense as the wave grid's (the reference interpolates the coefficients there)."""
    w = np.sort(np.asarray(omega, dtype=float))
    if lowest is None or float(lowest) >= w[0]:
        low = np.linspace(RADIATION_LOW_FACTOR * w[0], w[0], RADIATION_LOW_POINTS + 1)[:-1]
        return np.concatenate([low, w])
    bottom = RADIATION_LOW_FACTOR * float(lowest)
    n = int(np.ceil((w[0] - bottom) / (w[1] - w[0])))
    return np.concatenate([np.linspace(bottom, w[0], n + 1)[:-1], w])


def judged_frequencies(w, rao, beta):
    """The wave frequencies a condition may judge (five grid frequencies around the |RAO| peak of each
    resonant mode the heading excites, united); ``rao`` (n_omega, 6) on ``w``."""
    head = float(np.degrees(beta))
    modes = [2, 4] if head in (0.0, 180.0) else [2, 3, 4]
    return np.unique(np.concatenate([peak_frequencies(w, np.abs(rao[:, d])) for d in modes]))


def candidate_encounter(model, w, rao, beta):
    """The encounter frequencies ``>= MIN_ENCOUNTER`` of the condition's candidate points
    (``judged_frequencies``), ascending."""
    we = np.asarray(model.encounter_frequency(judged_frequencies(w, rao, beta), beta), dtype=float)
    return np.sort(we[we >= MIN_ENCOUNTER])


def own_radiation_grid(model, w, rao, beta):
    """The lowest encounter frequency a condition at speed judges below the wave grid, or None: set only
    when every candidate point lies below the wave grid's lowest frequency (following seas at Fn 0.3,
    where ``w_e <= g / (4 U)``), which would otherwise judge nothing; the condition then gets its own
    radiation grid, ``radiation_grid(w, lowest)``. Conditions with points on the wave grid keep the
    common grid (their points below it stay dropped): extending them changed the form that ran under
    the former STF limit of 1 % (the S-175 at Fn 0.3 in quartering seas: with data from 0.152 rad/s
    the asymmetry is 1.2-1.9e-2, so the simulation fell back to the single kernel; docs/timedomain.md,
    h12n); under today's ``simulate.STF_MISMATCH_LIMIT`` (5e-2) it would pass that check, and whether
    those points can now be judged has not been rerun."""
    we = candidate_encounter(model, w, rao, beta)
    if len(we) and float(we[-1]) < float(np.min(w)):
        return float(we[0])
    return None


def harmonic_amplitudes(time, signal, omegas, t_start):
    """Complex amplitudes ``Q_k`` of ``signal ~ sum Re{Q_k exp(-i w_k t)} + c0 + c1 t`` for t >= t_start
    (``signal`` (n_time, m)); returns (len(omegas), m)."""
    t = np.asarray(time, dtype=float)
    sel = t >= t_start
    ts = t[sel]
    cols = []
    for w in omegas:
        cols += [np.cos(w * ts), np.sin(w * ts)]
    cols += [np.ones_like(ts), (ts - ts.mean()) / max(float(np.ptp(ts)), 1.0)]
    basis = np.column_stack(cols)
    coef = np.linalg.lstsq(basis, np.asarray(signal, dtype=float)[sel], rcond=None)[0]
    n = len(omegas)
    return coef[0:2 * n:2] + 1j * coef[1:2 * n:2]


def settle_time(model, b_visc):
    """Decay time [s] to 0.2 % (``ln 500 / (zeta omega_n)``) of the least damped of heave, roll and pitch,
    from the model's coefficients: ``omega_n`` the root of ``C = omega^2 (M + A(omega))``, ``zeta =
    (B(omega_n) + B_visc) / (2 (M + A) omega_n)`` (diagonal terms)."""
    w = model.radiation_omega
    worst = 0.0
    for d in (2, 3, 4):
        c = model.stiffness[d, d]
        if c <= 0:
            continue
        wn = np.sqrt(c / (model.inertia[d, d] + model.radiation_added_mass[0, d, d]))
        for _ in range(20):
            a = np.interp(wn, w, model.radiation_added_mass[:, d, d])
            wn = np.sqrt(c / (model.inertia[d, d] + a))
        b = np.interp(wn, w, model.radiation_damping[:, d, d]) + b_visc[d, d]
        zeta = max(b / (2 * (model.inertia[d, d] + a) * wn), 1e-4)
        worst = max(worst, float(np.log(500.0) / (zeta * wn)))
    return worst


def frequency_domain_response(model, omega, beta, b_visc):
    """``[-w_e^2 (M + A(w_e)) - i w_e (B(w_e) + B_visc) + C] X = F(omega, beta)`` from the model's own
    coefficients (interpolated on its radiation grid) and excitation: the RAO of the bare hull with the
    viscous damping of the run (with the dataset's B_visc(omega) it is the dataset's RAO)."""
    we = float(model.encounter_frequency(omega, beta))
    w = model.radiation_omega

    def at(tab):
        return np.array([[np.interp(we, w, tab[:, i, j]) for j in range(6)] for i in range(6)])

    z = (-we**2 * (model.inertia + at(model.radiation_added_mass))
         - 1j * we * (at(model.radiation_damping) + b_visc) + model.stiffness)
    return np.linalg.solve(z, model.excitation_at(np.array([omega]), beta)[0])


def _condition(sim, seastate, model, ds, sub, w, beta, u, method, roll_damping, peak=None, *,
               judge_from=None):
    """One simulation with all frequencies; returns (rows, message). ``peak`` (6,): the modes' largest
    |RAO| over the condition's headings (default: this heading's). ``judge_from``: the lowest encounter
    frequency judged (default the wave grid's lowest; lower only where the model's radiation grid was
    continued down to it at the grid's spacing, ``radiation_grid(w, lowest)``)."""
    from striptheory.errors import InputError
    from striptheory.seastate import WaveComponents

    rao = sub["RAO"].transpose("omega", "influenced_dof").values
    freqs = judged_frequencies(w, rao, beta)
    we = np.asarray(model.encounter_frequency(freqs, beta), dtype=float)
    keep, used = [], []
    # the reference needs the data there (the wave grid, or the grid continued at its spacing: the two
    # points the default radiation grid adds below the wave grid are not judged)
    bottom = float(np.min(w)) if judge_from is None else float(judge_from)
    lowest = max(MIN_ENCOUNTER, bottom, float(model.radiation_omega.min()))
    for k in np.argsort(we):
        if we[k] < lowest or any(abs(we[k] - x) < MIN_SEPARATION for x in used):
            continue
        keep.append(k)
        used.append(we[k])
    dropped = len(freqs) - len(keep)
    freqs, we = freqs[keep], we[keep]
    if not len(freqs):
        return [], f"no frequency left ({dropped} dropped: encounter frequency below the data or repeated)"
    b_visc = np.zeros((6, 6))  # linear: one value, at the roll resonance (the reference uses the same)
    b_visc[3, 3] = roll_damping(float(w[int(np.argmax(np.abs(rao[:, 3])))]))
    n = len(freqs)
    waves = WaveComponents(np.asarray(freqs, dtype=float), np.full(n, AMPLITUDE),
                           np.linspace(0.0, 2 * np.pi, n, endpoint=False), np.full(n, beta),
                           description=f"{n} regular components of {AMPLITUDE} m")
    kw = {}
    if u > 0:
        kw = dict(speed_form="stf")
    probe = None
    try:  # the system check on all components (the filtered autopilot is designed for these waves)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            probe = sim.simulate(model, waves, 1.0, 0.05, radiation=method, viscous_damping=b_visc,
                                 heading_keeping=HEADING_KEEPING if u > 0 else None, **kw)
        if probe.attrs["system_max_growth_rate"] > 1e-5:
            raise InputError(f"growth rate {probe.attrs['system_max_growth_rate']:.3g} 1/s")
    except InputError as exc:
        return [], f"refused: {str(exc)[:200]}"
    if u > 0:  # the same heading keeping in the run (auto tries the filtered autopilot first)
        kw["heading_keeping"] = (probe.attrs.get("heading_keeping_period") or "filtered"
                                 if probe.attrs.get("heading_keeping", "off") != "off" else "off")
    if START == "steady":  # on the steady state from t = 0: nothing to wait for
        ramp = settle = 0.0
        duration, t_fit = START_SKIP + FIT_WINDOW, START_SKIP
        kw["start"] = "steady"
    else:
        ramp = sim.default_ramp_time(model, waves)
        # the decay of the least damped restored mode, or of the slowest mode the heading keeping changed
        settle = max(settle_time(model, b_visc), float(probe.attrs.get("heading_keeping_settle_time", 0.0)))
        duration = min(ramp + settle + FIT_WINDOW, MAX_DURATION)
        t_fit = duration - FIT_WINDOW if ramp + settle + FIT_WINDOW <= MAX_DURATION else duration - 300.0
        kw["ramp_time"] = ramp
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, duration, 0.05, radiation=method, viscous_damping=b_visc, **kw)
    t = out.time.values
    q = harmonic_amplitudes(t, out.motion.values, we, t_fit)
    eta = harmonic_amplitudes(t, out.wave_elevation.values[:, None], we, t_fit)[:, 0]
    if peak is None:
        peak = np.max(np.abs(rao), axis=0)
    rows = []
    for k, f in enumerate(freqs):
        ref = frequency_domain_response(model, f, beta, b_visc)
        x = q[k] / eta[k]
        for d in range(6):
            if peak[d] <= 1e-6 * np.max(peak):  # not excited in this heading (e.g. sway in head seas)
                continue
            scale = max(abs(ref[d]), SMALL * peak[d])
            amp_err = abs(abs(x[d]) - abs(ref[d])) / scale
            phase = (float(np.degrees(np.angle(x[d] / ref[d]))) if abs(ref[d]) >= SMALL * peak[d]
                     else float("nan"))
            rows.append((d, float(f), float(we[k]), abs(x[d]) / abs(ref[d]) if ref[d] != 0 else np.nan,
                         amp_err, phase))
    # the reference is the dataset's RAO where B_visc is the dataset's: how far apart they are here
    bv_k = np.zeros((6, 6))
    dev = 0.0
    for f in freqs:
        bv_k[3, 3] = roll_damping(float(f))
        x_k = frequency_domain_response(model, f, beta, bv_k)
        r_k = np.array([np.interp(f, w, rao[:, d].real) + 1j * np.interp(f, w, rao[:, d].imag)
                        for d in range(6)])
        scale = np.maximum(np.abs(r_k), SMALL * np.maximum(peak, 1e-300))
        dev = max(dev, float(np.max(np.abs(x_k - r_k) / scale)))
    note = (f"FD solve vs dataset RAO {100 * dev:.2g} %; {dropped} frequencies dropped; "
            + (f"duration {duration:.0f} s (steady start, fitted from {t_fit:.0f} s)" if START == "steady"
               else f"duration {duration:.0f} s (ramp {ramp:.0f}, settle {settle:.0f})")
            + (f", heading keeping {probe.attrs['heading_keeping']}, speed form {out.attrs.get('speed_form')}"
               if u > 0 else ""))
    return rows, note


def run(outdir: Path) -> CaseResult:
    outdir = Path(outdir)
    compute_rao = require("striptheory.api", "compute_rao")
    radiation_dataset = require("striptheory.api", "radiation_dataset")
    from striptheory import seastate
    from striptheory.commands.simulate import _dataset_roll_damping
    from striptheory.timedomain import simulate as sim

    res = CaseResult(NAME, DESCRIPTION)
    md = Markdown("Linear time domain against the frequency-domain RAOs")
    md.p(__doc__.split("\n\n", 1)[1])
    table, notes, data = [], [], {}
    for hull_name in HULLS:
        hull = load_hull(hull_name)
        for fn in FROUDE:
            u = fn * np.sqrt(G * float(hull.lpp))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                ds = compute_rao(hull, wave_direction=np.radians(HEADINGS), forward_speed=[u])
                rad = radiation_dataset(hull, omega=radiation_grid(ds["omega"].values),
                                        forward_speed=u) if u > 0 else None
            model = sim.CumminsModel.from_dataset(ds, radiation=rad)
            w = np.asarray(ds.omega.values, dtype=float)
            peak = np.max(np.abs(ds["RAO"].isel(forward_speed=0).transpose(
                "wave_direction", "omega", "influenced_dof").values), axis=(0, 1))
            for head in HEADINGS:
                beta = np.radians(head)
                sub = ds.isel(forward_speed=0).sel(wave_direction=beta, method="nearest")
                cmodel, judge_from, grid_note = model, None, ""
                low = (own_radiation_grid(model, w, sub["RAO"].transpose("omega", "influenced_dof").values,
                                          beta) if u > 0 else None)
                if low is not None:  # every point below the wave grid (following seas at Fn 0.3): this
                    # condition's radiation grid reaches 0.75 x below them
                    grid = radiation_grid(w, low)
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        crad = radiation_dataset(hull, omega=grid, forward_speed=u)
                    cmodel = sim.CumminsModel.from_dataset(ds, radiation=crad)
                    judge_from = low
                    grid_note = (f"; radiation grid from {grid[0]:.3f} rad/s ({len(grid) - len(w)} points "
                                 f"below the waves' {w.min():.3f})")
                for method in METHODS:
                    cond = f"{hull_name} Fn={fn:g} beta={head:g} {method}"
                    rows, note = _condition(sim, seastate, cmodel, ds, sub, w, beta, u, method,
                                            lambda f, b=beta, d_=ds, v=u: _dataset_roll_damping(d_, f, b, v),
                                            peak, judge_from=judge_from)
                    note += grid_note
                    notes.append((cond, note))
                    if not rows:
                        res.add(cond, note[:60], 1.0, 0.0, note=note)
                        table.append((cond, "-", "-", "-", note))
                        continue
                    worst_amp = {}
                    worst_ph = {}
                    for d, f, we, ratio, amp_err, phase in rows:
                        lab = f"{cond} {DOFS[d]} w={f:.3f}"
                        res.add(lab + " amplitude", "||X|-|X_fd||/max(|X_fd|, 5 % peak)", amp_err, 0.02)
                        if np.isfinite(phase):
                            res.add(lab + " phase", "deg", abs(phase), 3.0)
                        data[lab] = [f, we, ratio, amp_err, phase]
                        if amp_err > worst_amp.get(d, (-1,))[0]:
                            worst_amp[d] = (amp_err, f)
                        if np.isfinite(phase) and abs(phase) > worst_ph.get(d, (-1,))[0]:
                            worst_ph[d] = (abs(phase), f)
                    n_pass = sum(1 for r in rows
                                 if r[4] <= 0.02 and (not np.isfinite(r[5]) or abs(r[5]) <= 3))
                    cells = " ".join(f"{DOFS[d][:2]} {100 * worst_amp[d][0]:.1f}%/"
                                     f"{worst_ph.get(d, (float('nan'),))[0]:.1f}" for d in sorted(worst_amp))
                    table.append((cond, f"{n_pass}/{len(rows)}", cells, "", note))
    md.h2("Per condition: points within 2 % / 3 deg; worst amplitude error [%] / phase [deg] per mode")
    md.table(["condition", "pass", "worst per mode (amp %/phase deg)", "", "note"], table)
    return finish(res, md, outdir, data)
