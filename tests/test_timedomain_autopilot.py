"""Heading, sway and speed keeping with a wave filter at forward speed (striptheory/timedomain/autopilot.py).

Independent references written here: scipy's analog Butterworth design for the wave filter; a
frequency-domain solve of the dataset's own speed coefficients with the controller's transfer function
(built here from scipy's filter and the gains the run reports) against the dataset's bare-hull RAO; the
eigenvalues of the assembled closed loop; the ITTC-1957 line differentiated numerically.
"""

import warnings

import numpy as np
import pytest
from scipy import signal

from striptheory import api
from striptheory.hull import load_hull
from striptheory.seastate import WaveComponents, regular_wave
from striptheory.timedomain import simulate as sim
from striptheory.timedomain.autopilot import (
    SPEED_KEEPING_CORNER,
    SPEED_KEEPING_DAMPING,
    SPEED_KEEPING_ORDER,
    SPEED_KEEPING_PERIOD,
    SPEED_NOTCH_HIGHEST,
    SPEED_NOTCH_LOWEST,
    cascade_statespace,
    filter_sections,
    sections_response,
    speed_keeping,
)
from striptheory.timedomain.resistance import frictional_resistance, resistance_derivative
from validation.cases import timedomain_raos as case

SURGE, SWAY, ROLL, YAW = 0, 1, 3, 5


@pytest.mark.parametrize("order", [2, 3, 4])
def test_wave_filter_and_its_state_space_are_the_butterworth_low_pass_with_the_notch(order):
    wf, w0 = 0.6, 1.4
    b, a = signal.butter(order, wf, analog=True)  # scipy's design, highest power first
    sections = filter_sections(wf, order, [w0], notch_depth=0.05, notch_width=0.5)
    k_p, k_d = 3.0, 7.0
    sa, sb, sc = cascade_statespace(YAW, k_p, k_d, sections)
    for w in (0.05, 0.3, 0.6, 1.4, 3.0):
        s = -1j * w
        notch = (s**2 + 2 * 0.05 * 0.5 * w0 * s + w0**2) / (s**2 + 2 * 0.5 * w0 * s + w0**2)
        ref = (k_p + k_d * s) * np.polyval(b, s) / np.polyval(a, s) * notch / s  # force per velocity
        g_ss = (sc @ np.linalg.solve(s * np.eye(sa.shape[0]) - sa, sb))[YAW, YAW]
        assert g_ss == pytest.approx(ref, rel=1e-9)
        assert (k_p + k_d * s) * sections_response(sections, s) / s == pytest.approx(ref, rel=1e-9)
    # the notch: gain 0.05 at its centre
    h = sections_response(sections, 1j * w0)
    lp = np.polyval(b, 1j * w0) / np.polyval(a, 1j * w0)
    assert abs(h / lp) == pytest.approx(0.05, rel=1e-9)


def test_resistance_derivative_is_the_derivative_of_the_ittc_friction_line():
    lpp, t, vol, u = 25.5, 1.357, 69.6, 3.16
    r = frictional_resistance(lpp, t, vol, u)
    # by hand: Mumford's wetted surface, ITTC-1957, (1 + k) = 1.2
    s = 1.7 * lpp * t + vol / t
    cf = 0.075 / (np.log10(u * lpp / 1.18831e-6) - 2) ** 2
    assert r == pytest.approx(0.5 * 1025.0 * s * u**2 * 1.2 * cf, rel=1e-12)
    h = 1e-4
    num = (frictional_resistance(lpp, t, vol, u + h) - frictional_resistance(lpp, t, vol, u - h)) / (2 * h)
    assert resistance_derivative(lpp, t, vol, u) == pytest.approx(num, rel=1e-6)
    assert 0.8 < resistance_derivative(lpp, t, vol, u) / (2 * r / u) < 0.95
    assert resistance_derivative(lpp, t, vol, 0.0) == 0.0


@pytest.mark.parametrize("notches", [(1.4,), (0.45, 0.9, 1.3, 1.31, 2.0)])
def test_exact_notches_zero_the_controller_at_their_frequencies(notches):
    """The cascade realisation (low-pass, then one depth-0 notch per frequency) against scipy's analog
    Butterworth and notches built here from their zeros +-i w0 and poles (zpk), in series."""
    from striptheory.timedomain.autopilot import KeepingTerm

    wf, order, z, k_p, k_d = 0.6, 2, 0.1, 3.0, 7.0
    term = KeepingTerm(YAW, k_p, k_d, wf, order, notches, z, 0.0)
    sa, sb, sc = term.statespace()
    b, a = signal.butter(order, wf, analog=True)
    sections = []
    for w0 in notches:
        zn, pn, kn = [1j * w0, -1j * w0], np.roots([1.0, 2 * z * w0, w0**2]), 1.0
        sections.append(signal.zpk2tf(zn, pn, kn))

    def ref(s):
        h = np.polyval(b, s) / np.polyval(a, s)
        for num, den in sections:
            h = h * np.polyval(num, s) / np.polyval(den, s)
        return (k_p + k_d * s) * h / s

    for w in (0.05, 0.3, 0.6, 1.0, 1.305, 3.0):
        s = -1j * w
        g_ss = (sc @ np.linalg.solve(s * np.eye(sa.shape[0]) - sa, sb))[YAW, YAW]
        assert g_ss == pytest.approx(ref(s), rel=1e-8)
        assert term.transfer(s) == pytest.approx(ref(s), rel=1e-9)
    scale = abs(ref(-1j * 0.3))
    for w0 in notches:  # exactly zero at every notch (to rounding), in the state space too
        s = -1j * w0
        g_ss = (sc @ np.linalg.solve(s * np.eye(sa.shape[0]) - sa, sb))[YAW, YAW]
        assert abs(term.transfer(s)) < 1e-12 * scale and abs(g_ss) < 1e-9 * scale


@pytest.fixture(scope="module")
def s60():
    hull = load_hull("hulls/series60_cb060")
    out = {}
    for fn in (0.2, 0.3):
        u = fn * np.sqrt(9.81 * hull.lpp)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ds = api.compute_rao(hull, wave_direction=np.radians([135.0, 0.0]), forward_speed=[u])
            rad = api.radiation_dataset(hull, omega=ds["omega"].values, forward_speed=u)
        out[fn] = (ds, sim.CumminsModel.from_dataset(ds, radiation=rad))
    return out


@pytest.fixture(scope="module")
def fits(s60):
    """Per Fn: the zero-speed state-space fit of the STF decomposition (the one simulate makes), made once
    and given to every run (``statespace=``) and to the closed loop assembled here."""
    from striptheory.timedomain.forward_speed import zero_speed_coefficients
    from striptheory.timedomain.statespace import fit_radiation_statespace

    out = {}
    for fn, (_, model) in s60.items():
        w = model.radiation_omega
        a0, b0, asym = zero_speed_coefficients(w, model.radiation_added_mass, model.radiation_damping,
                                               model.forward_speed)
        assert asym < 1e-2
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out[fn] = fit_radiation_statespace(w, a0, b0, model.added_mass_inf, None)
    return out


BOW = np.radians(135.0)
#: the time-domain run of the bow-sea cell (Fn 0.2): its length and the fitted window at its end
TD_DURATION, TD_WINDOW, TD_DT = 700.0, 250.0, 0.05


def _bow_sea_waves(ds, model, beta, modes=(2, 3, 4)):
    """One 0.05 m component at each of the five frequencies around the heave, roll and pitch resonances,
    united (as the acceptance matrix)."""
    rao = ds["RAO"].isel(forward_speed=0).sel(wave_direction=beta, method="nearest")
    w = np.unique(np.concatenate([case.peak_frequencies(ds.omega.values, np.abs(
        rao.sel(influenced_dof=rao.influenced_dof.values[d]).values)) for d in modes]))
    n = len(w)
    phases = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return WaveComponents(w, np.full(n, 0.05), phases, np.full(n, beta)), rao


def _roll_damping(ds, model, rao):
    """The run's single viscous roll damping: the dataset's at the roll resonance (as the matrix)."""
    from striptheory.commands.simulate import _dataset_roll_damping

    w_roll = float(rao.omega.values[int(np.argmax(np.abs(rao.sel(influenced_dof="Roll").values)))])
    b = np.zeros((6, 6))
    b[ROLL, ROLL] = _dataset_roll_damping(ds, w_roll, BOW, model.forward_speed)
    return b


@pytest.fixture(scope="module")
def bow(s60, fits):
    """Per Fn: the bow-sea waves, RAO, viscous damping and a run with the filtered autopilot designed for
    them (default speed keeping); at Fn 0.2 the run is the acceptance-matrix cell's time-domain run."""
    out = {}
    for fn in (0.2, 0.3):
        ds, model = s60[fn]
        waves, rao = _bow_sea_waves(ds, model, BOW)
        b_visc = _roll_damping(ds, model, rao)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = sim.simulate(model, waves, TD_DURATION if fn == 0.2 else 2.0, TD_DT, viscous_damping=b_visc,
                               heading_keeping="filtered", statespace=fits[fn])
        out[fn] = (waves, rao, b_visc, run)
    return out


def _scipy_keeping(attrs):
    """The yaw and sway keeping transfer (force per velocity) from the run's reported gains, corner and
    notches, with scipy's Butterworth filter and notches from their zeros and poles (zpk) written here;
    also the sections as transfer functions (for a realisation)."""
    b, a = signal.butter(attrs["heading_keeping_filter_order"], attrs["heading_keeping_filter_corner"],
                         analog=True)
    sections = [(b, a)]
    z, depth = attrs.get("heading_keeping_notch_width", 0.0), attrs.get("heading_keeping_notch_depth", 1.0)
    for w0 in np.atleast_1d(attrs.get("heading_keeping_notches", [])):
        poles = np.roots([1.0, 2 * z * w0, w0**2])
        zeros = np.roots([1.0, 2 * depth * z * w0, w0**2])
        sections.append(signal.zpk2tf(zeros, poles, 1.0))

    def h(s):
        out = 1.0 + 0j
        for num, den in sections:
            out = out * np.polyval(num, s) / np.polyval(den, s)
        return out

    def g(s):
        mat = np.zeros((6, 6), dtype=complex)
        mat[YAW, YAW] = (attrs["heading_keeping_stiffness"] + attrs["heading_keeping_damping"] * s) * h(s) / s
        mat[SWAY, SWAY] = attrs.get("sway_keeping_damping", 0.0) * h(s)
        return mat

    return g, sections


def _bare_and_closed(model, waves, beta, g, b_visc):
    """Frequency-domain responses (n, 6) of the bare hull (the dataset's speed coefficients at |w_e|,
    viscous damping ``b_visc``) and of the hull with the controller ``g(s)`` (force per velocity)."""
    ww = model.radiation_omega
    bare, closed = [], []
    for w in waves.omega:
        we = float(model.encounter_frequency(w, beta))

        def at(tab, we=we):
            return np.array([[np.interp(abs(we), ww, tab[:, i, j]) for j in range(6)] for i in range(6)])

        z = (-we**2 * (model.inertia + at(model.radiation_added_mass))
             - 1j * abs(we) * (at(model.radiation_damping) + b_visc) + model.stiffness)
        f = model.excitation_at(np.array([w]), beta)[0]
        f = np.conj(f) if we < 0 else f
        s = -1j * abs(we)
        bare.append(np.linalg.solve(z, f))
        closed.append(np.linalg.solve(z + s * g(s), f))
    return np.array(bare), np.array(closed)


@pytest.mark.parametrize("fn", [0.2, 0.3])
def test_exact_notch_autopilot_leaves_the_wave_frequency_response_of_the_bare_hull(s60, bow, fn):
    """Regular waves: the controller (gains and notches the run reports, scipy's filter) is zero at every
    component's |w_e|, so the closed-loop response there is the bare hull's (1e-6); the unfiltered yaw
    spring/damper of the earlier default changes it by per cents."""
    ds, model = s60[fn]
    waves, rao, b_visc, run = bow[fn]
    attrs = run.attrs
    assert attrs["heading_keeping"].startswith("filtered autopilot")
    we = np.sort(np.abs(model.encounter_frequency(waves.omega, BOW)))
    assert np.allclose(np.sort(attrs["heading_keeping_notches"]), we, rtol=1e-9)  # one notch each
    assert attrs["heading_keeping_notch_depth"] == 0.0
    g, _ = _scipy_keeping(attrs)
    for w in we:  # zero at the components, not elsewhere
        assert np.max(np.abs(g(-1j * w))) < 1e-9 * abs(g(-1j * 0.5 * we[0])[YAW, YAW])
    bare, closed = _bare_and_closed(model, waves, BOW, g, b_visc)
    x_rao = np.array([rao.interp(omega=w).values for w in waves.omega])
    assert np.max(np.abs(bare - x_rao) / np.abs(x_rao).max(axis=0)) < 0.01  # the solve is the bare RAO
    change = np.max(np.abs(closed - bare), axis=0) / np.abs(bare).max(axis=0)
    assert np.all(change < 1e-6), change
    assert attrs["heading_keeping_wave_effect"] < 1e-6
    # the unfiltered yaw spring/damper of the previous default (T = 60 s) in the same solve
    u = model.forward_speed
    k_psi, k_r = sim.heading_keeping_gains(model.inertia, model.added_mass_inf,
                                           np.diag([0, 0, 0, 0, 0, -u**2 * model.added_mass_inf[1, 1]]), 60.0)

    def g_old(s):
        mat = np.zeros((6, 6), dtype=complex)
        mat[YAW, YAW] = k_psi / s + k_r
        return mat

    _, old = _bare_and_closed(model, waves, BOW, g_old, b_visc)
    old_change = np.max(np.abs(old - bare), axis=0) / np.abs(bare).max(axis=0)
    assert np.all(old_change[[SWAY, ROLL, YAW]] > 0.005), old_change


def _band_waves(ds, model, n=24):
    """An irregular-sea stand-in (more components than MAX_NOTCHES): n components over the five
    frequencies around the roll resonance."""
    waves, _ = _bow_sea_waves(ds, model, BOW, modes=(3,))
    w = np.linspace(waves.omega.min(), waves.omega.max(), n)
    return WaveComponents(w, np.full(n, 0.02), np.linspace(0, 2 * np.pi, n, endpoint=False), np.full(n, BOW))


def _change(bare, closed):
    """Per DOF: largest |X' - X| over max(|X|, 5 % of the DOF's peak), as the matrix judges."""
    scale = np.maximum(np.abs(bare), 0.05 * np.abs(bare).max(axis=0))
    return np.max(np.abs(closed - bare) / scale, axis=0)


def test_band_autopilot_in_irregular_seas_barely_changes_the_wave_frequency_response(s60, fits):
    """More components than exact notches: the band design (low-pass and one partial notch), at Fn 0.3
    (the harder speed): its change at the components against the unfiltered heading keeping's."""
    from striptheory.timedomain.autopilot import MAX_NOTCHES

    ds, model = s60[0.3]
    waves = _band_waves(ds, model)
    assert len(waves.omega) > MAX_NOTCHES
    rao = ds["RAO"].isel(forward_speed=0).sel(wave_direction=BOW, method="nearest")
    b_visc = _roll_damping(ds, model, rao)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, 2.0, 0.05, viscous_damping=b_visc, heading_keeping="filtered",
                           speed_keeping="off", statespace=fits[0.3])
    attrs = out.attrs
    assert "heading_keeping_notches" not in attrs or len(attrs["heading_keeping_notches"]) <= 1
    g, _ = _scipy_keeping(attrs)
    bare, closed = _bare_and_closed(model, waves, BOW, g, b_visc)
    u = model.forward_speed
    k_psi, k_r = sim.heading_keeping_gains(model.inertia, model.added_mass_inf,
                                           np.diag([0, 0, 0, 0, 0, -u**2 * model.added_mass_inf[1, 1]]), 60.0)
    _, old = _bare_and_closed(model, waves, BOW, lambda s: np.diag([0, 0, 0, 0, 0, k_psi / s + k_r]), b_visc)
    new_change, old_change = _change(bare, closed), _change(bare, old)
    print(f"band design: change {new_change.round(4)}, unfiltered T = 60 s {old_change.round(4)}")
    assert new_change[ROLL] < 0.01 and new_change[YAW] < 0.05 and new_change[SWAY] < 0.015, new_change
    assert np.all(new_change[[SWAY, ROLL, YAW]] < old_change[[SWAY, ROLL, YAW]]), (new_change, old_change)
    assert np.all(2 * new_change[[ROLL, YAW]] < old_change[[ROLL, YAW]]), (new_change, old_change)


def _series(parts):
    """(A, B, C, D) of SISO state spaces in series (the output of one drives the next)."""
    a, b, c, d = parts[0]
    for a2, b2, c2, d2 in parts[1:]:
        n, m = a.shape[0], a2.shape[0]
        big = np.zeros((n + m, n + m))
        big[:n, :n], big[n:, :n], big[n:, n:] = a, b2 @ c, a2
        b, c, d = np.vstack([b, b2 @ d]), np.hstack([d2 @ c, c2]), d2 @ d
        a = big
    return a, b, c, d


def _integrated(parts, dof):
    """(A, B, C) of ``F_dof = -tf(s) q_dof``, ``q_dof = int xd_dof``, tf the series of scipy realisations."""
    ac, bc, cc, dc = _series(parts)
    n = ac.shape[0]
    a = np.zeros((n + 1, n + 1))
    a[1:, 1:] = ac
    a[1:, :1] = bc
    b = np.zeros((n + 1, 6))
    b[0, dof] = 1.0
    c = np.zeros((6, n + 1))
    c[dof, 1:] = cc[0]
    c[dof, 0] = dc[0, 0]
    return a, b, c


@pytest.mark.parametrize("fn", [0.2, 0.3])
def test_closed_loop_with_the_autopilot_is_stable_and_the_bare_hull_is_not(s60, fits, bow, fn):
    from striptheory.timedomain.forward_speed import speed_memory_statespace, speed_operator
    from striptheory.timedomain.simulate import SPEED_MEMORY_CUTOFF, _combined_memory
    from striptheory.timedomain.stability import cummins_state_matrix

    ds, model = s60[fn]
    a = bow[fn][3].attrs
    assert a["heading_keeping_bare_growth_rate"] > 0.15  # the Munk mode, +0.20 (Fn 0.2) / +0.3 1/s
    assert a["system_max_growth_rate"] < 1e-9
    # the same closed loop assembled here: the STF system from its public pieces, the controller
    # realised by scipy (tf2ss per section, in series) from the reported gains, filter and notches
    u, p = model.forward_speed, speed_operator()
    stiffness = model.stiffness - u**2 * p.T @ model.added_mass_inf @ p
    b_inf = u * (model.added_mass_inf @ p - p.T @ model.added_mass_inf)
    fit = fits[fn]
    memory = _combined_memory(fit, speed_memory_statespace(fit, u, leak=SPEED_MEMORY_CUTOFF
                                                           * model.radiation_omega.min()), "statespace")
    mass = model.inertia + model.added_mass_inf
    b_inf = b_inf + bow[fn][2]
    lam = np.linalg.eigvals(cummins_state_matrix(model.inertia, model.added_mass_inf, stiffness, b_inf,
                                                 memory))
    assert lam.real.max() > 0.15
    _, sections = _scipy_keeping(a)
    (bw, aw), notches = sections[0], sections[1:]
    rest = [signal.tf2ss(num, den) for num, den in notches]
    pd = [a["heading_keeping_damping"], a["heading_keeping_stiffness"]]
    parts = [_integrated([signal.tf2ss(np.polymul(pd, bw), aw), *rest], YAW)]
    if a.get("sway_keeping_damping"):
        parts.append(_integrated([signal.tf2ss(np.polymul([a["sway_keeping_damping"], 0.0], bw), aw), *rest],
                                 SWAY))
    big_a, big_b, big_c = memory.A, memory.B, memory.C
    for pa, pb, pc in parts:
        n, m = big_a.shape[0], pa.shape[0]
        new = np.zeros((n + m, n + m))
        new[:n, :n], new[n:, n:] = big_a, pa
        big_a, big_b, big_c = new, np.vstack([big_b, pb]), np.hstack([big_c, pc])
    held = type(memory)(big_a, big_b, big_c, memory.D)
    lam = np.linalg.eigvals(cummins_state_matrix(model.inertia, model.added_mass_inf, stiffness, b_inf, held))
    assert lam.real.max() < 1e-6 * np.abs(lam).max(), lam[np.argsort(-lam.real)[:3]]
    # the controller's slowest mode (reported, from the design's eigenvalues) is one of these
    rate = a["heading_keeping_decay_rate"]
    assert 0 < rate and np.min(np.abs(-lam.real - rate)) < 1e-3 * max(rate, 1e-2)
    assert mass[5, 5] > 0


def test_following_seas_at_speed_stay_bounded_with_the_speed_keeping(s60, fits):
    ds, model = s60[0.2]
    w = np.asarray(ds.omega.values)
    we = model.encounter_frequency(w, 0.0)
    k = int(np.argmin(np.abs(we)))  # the lowest encounter frequency of the grid (~3 rad/s waves)
    assert abs(we[k]) < 0.05
    wave = regular_wave(0.5, float(w[k]), 0.0)
    kw = dict(ramp_time=100.0, statespace=fits[0.2])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, wave, 1500.0, 0.1, **kw)
    a = out.attrs
    assert a["surge_resistance_derivative"] > 0
    x = out.motion.sel(dof="Surge").values
    assert np.all(np.isfinite(x))
    # the surge force is nearly steady (|w_e| small): the response is that of the governor's spring and
    # the damping, a frequency-domain solve of surge alone at w_e written here
    m = model.inertia[0, 0] + model.added_mass_inf[0, 0]
    assert a["speed_keeping"].startswith(f"period {SPEED_KEEPING_PERIOD:g} s")
    wn = 2 * np.pi / SPEED_KEEPING_PERIOD  # the governor's parameters (autopilot.py), its response here
    kp, kd = m * wn**2, 2 * SPEED_KEEPING_DAMPING * m * wn
    b, aa = signal.butter(SPEED_KEEPING_ORDER, SPEED_KEEPING_CORNER * wn, analog=True)
    s = -1j * abs(we[k])
    h = np.polyval(b, s) / np.polyval(aa, s)
    z = m * s**2 + a["surge_resistance_derivative"] * s + (kp + kd * s) * h
    f = abs(model.excitation_at(np.array([w[k]]), 0.0)[0, SURGE]) * 0.5
    expected = f / abs(z)
    assert np.max(np.abs(x[len(x) // 2:])) == pytest.approx(expected, rel=0.3)
    # without the speed keeping the same run leaves the physical bound (or is refused)
    with pytest.raises(sim.InputError):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sim.simulate(model, wave, 1500.0, 0.1, speed_keeping="off", **kw)


def _governor_scipy(m, notches, width):
    """The speed governor's force per unit surge velocity, ``(k_p + k_d s) H(s) / s``, from its constants
    (autopilot.py) with scipy's Butterworth and depth-0 notches from their zeros +-i w0 and poles (zpk)."""
    wn = 2 * np.pi / SPEED_KEEPING_PERIOD
    kp, kd = m * wn**2, 2 * SPEED_KEEPING_DAMPING * m * wn
    b, a = signal.butter(SPEED_KEEPING_ORDER, SPEED_KEEPING_CORNER * wn, analog=True)
    sections = [(b, a)] + [signal.zpk2tf([1j * w0, -1j * w0], np.roots([1.0, 2 * width * w0, w0**2]), 1.0)
                           for w0 in notches]

    def g(s):
        h = 1.0 + 0j
        for num, den in sections:
            h = h * np.polyval(num, s) / np.polyval(den, s)
        return (kp + kd * s) * h / s

    return g


def test_speed_governor_is_notched_at_regular_waves_and_leaves_surge_to_the_hull_with_dr_du(s60, fits):
    """Regular following waves at Fn 0.2 (|w_e| 0.26 and 0.50 rad/s, above SPEED_NOTCH_LOWEST w_n): the
    governor gets one exact notch per component, so its force there is zero (scipy's filter) and the
    time-domain surge is the frequency-domain solve of the hull with dR/dU alone (1 %); the un-notched
    governor would change it by ~0.5 % at 0.26 rad/s (the S-175's following-sea cell at Fn 0.3: 2.2 %).
    An irregular sea (many components) and components below SPEED_NOTCH_LOWEST or above
    SPEED_NOTCH_HIGHEST w_n (head seas; there the plain governor's force is below 1e-3 of the surge
    inertia force, checked here) get none."""
    ds, model = s60[0.2]
    w = np.asarray(ds.omega.values)
    we = np.abs(model.encounter_frequency(w, 0.0))
    picks = [int(np.argmin(np.abs(we - target) + (w < 2.0) * 10)) for target in (0.5, 0.26)]
    waves = WaveComponents(w[picks], np.full(2, 0.3), np.array([0.0, 1.0]), np.zeros(2))
    m = model.inertia[0, 0] + model.added_mass_inf[0, 0]
    term = speed_keeping(m, model=model, waves=waves)
    assert term.notches == pytest.approx(sorted(we[picks]), rel=1e-9) and term.notch_depth == 0.0
    g_ref = _governor_scipy(m, term.notches, term.notch_width)
    for w_e in we[picks]:
        assert abs(term.transfer(-1j * w_e)) < 1e-12 * abs(g_ref(-1j * 0.5 * w_e))
    for w_e in (0.2, 0.7, 2.0):
        assert term.transfer(-1j * w_e) == pytest.approx(g_ref(-1j * w_e), rel=1e-9)
    # without a notch the governor's force at 0.26 rad/s is a few per mille of the surge impedance
    z11 = m * 0.26**2
    assert abs(-1j * 0.26 * _governor_scipy(m, (), 0.5)(-1j * 0.26)) > 2e-3 * z11
    # no notch in an irregular sea, nor below SPEED_NOTCH_LOWEST w_n
    sea = WaveComponents(np.linspace(0.5, 2.0, 40), np.full(40, 0.01), np.zeros(40), np.zeros(40))
    assert speed_keeping(m, model=model, waves=sea).notches == ()
    low = SPEED_NOTCH_LOWEST * 2 * np.pi / SPEED_KEEPING_PERIOD
    k_low = int(np.argmin(we))  # ~3.1 rad/s waves, |w_e| ~0.008 rad/s
    assert we[k_low] < low
    assert speed_keeping(m, model=model, waves=regular_wave(0.1, float(w[k_low]), 0.0)).notches == ()
    high = SPEED_NOTCH_HIGHEST * 2 * np.pi / SPEED_KEEPING_PERIOD
    head = regular_wave(0.1, 1.0, np.pi)
    w_head = abs(float(model.encounter_frequency(1.0, np.pi)))
    assert w_head > high and speed_keeping(m, model=model, waves=head).notches == ()
    assert abs(-1j * high * _governor_scipy(m, (), 0.5)(-1j * high)) < 1e-3 * m * high**2

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, 600.0, 0.1, statespace=fits[0.2])
    a = out.attrs
    assert "2 exact notches" in a["speed_keeping"]
    b_visc = np.zeros((6, 6))
    b_visc[SURGE, SURGE] = a["surge_resistance_derivative"]
    w_e = np.asarray(model.encounter_frequency(waves.omega, 0.0), dtype=float)
    t = out.time.values
    q = case.harmonic_amplitudes(t, out.motion.values, w_e, 200.0)
    eta = case.harmonic_amplitudes(t, out.wave_elevation.values[:, None], w_e, 200.0)[:, 0]
    for k, f in enumerate(waves.omega):
        ref = case.frequency_domain_response(model, f, 0.0, b_visc)[SURGE]
        x = q[k, SURGE] / eta[k]
        assert abs(x) == pytest.approx(abs(ref), rel=0.01)
        assert abs(np.degrees(np.angle(x / ref))) < 1.0


def test_time_domain_with_the_autopilot_matches_the_bare_hull_raos_in_bow_seas(s60, bow):
    """The acceptance-matrix cell Series 60, Fn 0.2, 135 deg, state space (validation/cases/
    timedomain_raos.py): every mode at the five frequencies around the heave, roll and pitch resonances
    against the frequency-domain solve of the dataset's coefficients (the bare hull), after the ramp and
    the decay of the slowest restored or controller mode."""
    ds, model = s60[0.2]
    waves, rao, b_visc, out = bow[0.2]
    a = out.attrs
    settle = max(case.settle_time(model, b_visc), a["heading_keeping_settle_time"])
    t_fit = TD_DURATION - TD_WINDOW
    assert a["ramp_time"] + settle <= t_fit, (a["ramp_time"], settle)
    we = np.asarray(model.encounter_frequency(waves.omega, BOW), dtype=float)
    t = out.time.values
    q = case.harmonic_amplitudes(t, out.motion.values, we, t_fit)
    eta = case.harmonic_amplitudes(t, out.wave_elevation.values[:, None], we, t_fit)[:, 0]
    peak = np.max(np.abs(rao.transpose("omega", "influenced_dof").values), axis=0)
    failed, n = [], 0
    for k, f in enumerate(waves.omega):
        ref = case.frequency_domain_response(model, f, BOW, b_visc)
        x = q[k] / eta[k]
        for d in range(6):
            n += 1
            scale = max(abs(ref[d]), case.SMALL * peak[d])
            amp = abs(abs(x[d]) - abs(ref[d])) / scale
            phase = np.degrees(np.angle(x[d] / ref[d])) if abs(ref[d]) >= case.SMALL * peak[d] else 0.0
            if amp > 0.02 or abs(phase) > 3.0:
                failed.append((f, d, amp, phase))
    # with the unfiltered T = 60 s: 11 of 66 failed (roll 2.6 %, yaw 2.6 % / 4.5 deg)
    assert n >= 60 and not failed, failed


def test_exact_notch_design_is_kept_when_the_convolution_refuses_the_first_six(s60, fits, monkeypatch):
    """The convolution's root count refusing the first MAX_ACCEPT_TRIES exact-notch designs (a stand-in
    saying one right-half-plane root) still leaves an exact-notch design (depth 0, one notch per
    component's |w_e|), not the band filter that acts at the wave frequencies."""
    from striptheory.timedomain import autopilot

    ds, model = s60[0.2]
    waves, _ = _bow_sea_waves(ds, model, BOW)
    real = sim.convolution_unstable_count
    calls = []

    def refuse_first(*args, **kwargs):
        calls.append(1)
        return (1, 0.0) if len(calls) <= autopilot.MAX_ACCEPT_TRIES else real(*args, **kwargs)

    monkeypatch.setattr(sim, "convolution_unstable_count", refuse_first)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, 2.0, TD_DT, radiation="convolution", heading_keeping="filtered",
                           statespace=fits[0.2])
    a = out.attrs
    we = np.unique(np.round(np.abs(model.encounter_frequency(waves.omega, BOW)), 9))
    assert len(calls) > autopilot.MAX_ACCEPT_TRIES + 1  # refused six, then asked again
    assert a["heading_keeping_notch_depth"] == 0.0
    assert np.asarray(a["heading_keeping_notches"]) == pytest.approx(we, rel=1e-6)
