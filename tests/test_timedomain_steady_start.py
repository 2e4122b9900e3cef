"""The linear simulation started on its steady state (simulate(start="steady")): no start-up transient, no
drift of the modes without restoring. References: the frequency-domain solution of the analytic system
(timedomain_analytic.py) written here, with the speed governor's transfer written from its documented
formula; the ramp start as the case that does drift."""

import warnings

import numpy as np
import pytest
import timedomain_analytic as ana

from striptheory import seastate
from striptheory.errors import InputError
from striptheory.timedomain import simulate as sim

OMEGA = np.linspace(0.05, 5.0, 100)
BETAS = np.radians([0.0, 45.0, 90.0, 135.0, 180.0])
DT = 0.05


def _roll_damping():
    b = np.zeros((6, 6))
    b[3, 3] = 0.1 * 2 * np.sqrt(ana.STIFF[3, 3] * (ana.INERTIA[3, 3] + ana.A_INF[3, 3]))
    return b


def _model(speed):
    ds = ana.rao_dataset(OMEGA, BETAS, forward_speed=speed)
    if speed == 0:
        return sim.CumminsModel.from_dataset(ds)
    rad = ana.radiation_dataset(OMEGA)  # the analytic A, B do not depend on U: an encounter grid
    rad.attrs["forward_speed"] = speed
    return sim.CumminsModel.from_dataset(ds, radiation=rad)


def _governor(s):
    """Surge force per unit velocity of the documented speed governor (autopilot.speed_keeping, written out):
    F = -(k_p + k_d s) H(s) x, H the 2nd-order Butterworth low-pass at w_f = 4 w_n, w_n = 2 pi / 300 s,
    k_p = m w_n^2, k_d = 2 0.7 m w_n, m = (M + A_inf)_11."""
    m = ana.INERTIA[0, 0] + ana.A_INF[0, 0]
    wn = 2 * np.pi / 300.0
    wf = 4 * wn
    h = wf**2 / (s**2 + np.sqrt(2.0) * wf * s + wf**2)
    return (m * wn**2 + 1.4 * m * wn * s) * h / s


def _fd_response(omega, beta, speed, b_visc, force=None):
    """[-we^2 (M + A(we)) - i we (B(we) + Bv + G(s)) + C] X = F, s = -i we (G: the governor at speed); F
    the analytic excitation, or ``force``."""
    we = omega - omega**2 / 9.81 * speed * np.cos(beta)
    a, b = ana.coefficients([abs(we)])
    extra = np.zeros((6, 6), dtype=complex)
    if speed > 0:
        extra[0, 0] = _governor(-1j * we)
    h = -(we**2) * (ana.INERTIA + a[0]) - 1j * we * (b[0] + b_visc + extra) + ana.STIFF
    return np.linalg.solve(h, ana.excitation(omega, beta)[0, 0] if force is None else force), we


@pytest.mark.parametrize("radiation", ["statespace", "convolution"])
@pytest.mark.parametrize("omega,beta_deg,speed", [(0.75, 135.0, 0.0), (0.55, 180.0, 5.0)])
def test_steady_start_is_the_frequency_domain_response_from_the_first_period(radiation, omega, beta_deg,
                                                                             speed):
    beta = np.radians(beta_deg)
    model = _model(speed)
    b_visc = _roll_damping()  # no damping on surge, sway, yaw: any start-up transient would stay there
    waves = seastate.regular_wave(0.01, omega, beta)
    with warnings.catch_warnings():  # at speed: no dR/dU, no STF speed terms (the analytic data)
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, 60.0, DT, radiation=radiation, viscous_damping=b_visc)
    assert out.attrs["start"] == "steady" and out.attrs["ramp_time"] == 0.0
    x, we = _fd_response(omega, beta, speed, b_visc)
    t = out.time.values
    first = t <= 3 * 2 * np.pi / abs(we)  # the first three encounter periods
    eta = sim.harmonic_amplitude(t[first], out.wave_elevation.values[first], we)
    assert abs(eta) == pytest.approx(0.01, rel=1e-9)
    q = sim.harmonic_amplitude(t[first], out.motion.values[first], we)
    ramp = sim.simulate(model, waves, 60.0, DT, radiation=radiation, viscous_damping=b_visc, start="ramp") \
        if speed == 0 else None
    checked = 0
    for k in range(6):
        expected = x[k] * eta
        if abs(x[k]) < 1e-6 * np.max(np.abs(x[:3])) and abs(x[k]) < 1e-6 * np.max(np.abs(x[3:])):
            continue  # not excited (head seas: sway, roll, yaw)
        checked += 1
        assert abs(q[k]) == pytest.approx(abs(expected), rel=5e-3), (k, q[k], expected)
        assert abs(np.angle(q[k] / expected)) < 5e-3, (k, np.degrees(np.angle(q[k] / expected)))
        if ramp is not None:  # the check sees a start-up: the ramp start is far off over the same periods
            qr = sim.harmonic_amplitude(t[first], ramp.motion.values[first, k], we)
            assert abs(qr / expected - 1) > 0.1, k
    assert checked == (6 if speed == 0 else 3)


def _trend(t, y, omega):
    """Slope [unit/s] of the linear trend in ``y ~ c0 + c1 t + Re{X exp(-i omega t)}`` (least squares)."""
    basis = np.column_stack([np.ones_like(t), t, np.cos(omega * t), np.sin(omega * t)])
    return np.linalg.lstsq(basis, y, rcond=None)[0][1]


@pytest.mark.parametrize("radiation", ["statespace", "convolution"])
def test_no_drift_of_the_modes_without_restoring_at_zero_speed(radiation):
    # surge and sway (and yaw) of the zero-speed model have no restoring and B(w) -> 0 at w -> 0, so a
    # mean velocity left by the start never decays. Bound on the drift velocity, as a fraction of the
    # velocity amplitude |w X|: the steady start departs from the integrator's own periodic state by the
    # RK4 error, ~ (w dt)^4 / 120 ~ 1e-8 here (the convolution's transform is that of the integrator's
    # own quadrature over the RK stages), bound 1e-6; a short ramp (two periods) leaves a drift more than
    # 10 x above it.
    omega, beta = 0.6, np.radians(135.0)
    bound = 1e-6
    model = _model(0.0)
    waves = seastate.regular_wave(0.5, omega, beta)
    kw = dict(radiation=radiation, viscous_damping=_roll_damping())
    steady = sim.simulate(model, waves, 200.0, DT, **kw)
    ramp = sim.simulate(model, waves, 200.0, DT, start="ramp", ramp_time=2 * 2 * np.pi / omega, **kw)
    t = steady.time.values
    after = t >= ramp.attrs["ramp_time"]
    for k in (0, 1, 5):
        v_amp = abs(sim.harmonic_amplitude(t, steady.velocity.values[:, k], omega))
        drift_steady = abs(_trend(t, steady.motion.values[:, k], omega))
        drift_ramp = abs(_trend(t[after], ramp.motion.values[after, k], omega))
        assert drift_steady < bound * v_amp, (k, drift_steady, v_amp)
        assert drift_ramp > 10 * bound * v_amp, (k, drift_ramp, v_amp)


def test_irregular_short_crested_sea_starts_steady():
    # superposition: the steady start of a sum of components is the sum of their steady states, so the
    # run equals, from t = 0, the steady linear response sum_k zeta_k X_k exp(-i we_k t) (written here
    # from the frequency-domain solutions; the excitation the model interpolates between its directions),
    # surge, sway and yaw included
    model = _model(0.0)
    waves = seastate.random_components(lambda w: seastate.jonswap(w, 2.0, 9.0), 0.4, 1.6, 12,
                                       direction=np.radians(150.0), spreading=8.0, seed=3)
    b_visc = _roll_damping()
    out = sim.simulate(model, waves, 40.0, DT, radiation="statespace", viscous_damping=b_visc)
    t = out.time.values
    ref = np.zeros((len(t), 6))
    forces = model.excitation_at(waves.omega, waves.direction)
    for w, z, b, f in zip(waves.omega, waves.complex_amplitude, waves.direction, forces, strict=True):
        x, we = _fd_response(w, b, 0.0, b_visc, f)
        ref += np.real(np.exp(-1j * we * t)[:, None] * (z * x)[None])
    scale = np.max(np.abs(ref), axis=0)
    # the state-space fit's own error (statespace_max_error) bounds the difference
    tol = max(5e-3, 2 * float(out.attrs["statespace_max_error"]))
    assert np.all(np.max(np.abs(out.motion.values - ref), axis=0) <= tol * scale), (
        np.max(np.abs(out.motion.values - ref), axis=0) / scale)


def test_component_at_zero_encounter_frequency_is_ramped_with_a_warning():
    # following seas at U = 5 m/s: w = g / U has w_e = w - w^2 U / g = 0 (surge has no restoring and the
    # speed governor an integrator: no steady state), its excitation is ramped instead
    u = 5.0
    w0 = 9.81 / u
    waves = seastate.WaveComponents(np.array([w0, 0.6]), np.array([0.01, 0.01]), np.zeros(2), np.zeros(2))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = sim.simulate(_model(u), waves, 30.0, DT, viscous_damping=_roll_damping())
    assert any("near an eigenvalue" in str(w.message) for w in caught), [str(w.message) for w in caught]
    assert out.attrs["start"] == "steady" and out.attrs["steady_start_components_ramped"] == 1
    assert out.attrs["ramp_time"] > 0


def test_start_is_checked_and_nonlinear_runs_ramp():
    model = _model(0.0)
    waves = seastate.regular_wave(0.1, 0.7, np.radians(135.0))
    with pytest.raises(InputError, match="start"):
        sim.simulate(model, waves, 5.0, DT, start="sudden")
    with pytest.raises(InputError, match="linear model"):
        sim.simulate(model, waves, 5.0, DT, start="steady", roll_quadratic_damping=1e9)
    with pytest.raises(InputError, match="linear model"):
        sim.simulate(model, waves, 5.0, DT, start="steady", extra_force=lambda t, x, v: np.zeros(6))
    out = sim.simulate(model, waves, 5.0, DT, extra_force=lambda t, x, v: np.zeros(6))
    assert out.attrs["start"] == "ramp"  # a callback may be nonlinear: the default keeps the ramp
    assert sim.simulate(model, waves, 5.0, DT, ramp_time=2.0).attrs["start"] == "ramp"  # a ramp asked for


def test_cli_start_flag(tmp_path):
    import xarray as xr

    from cli import main
    from striptheory.dataset import write_netcdf

    res = tmp_path / "res.nc"
    write_netcdf(ana.rao_dataset(np.linspace(0.1, 3.0, 40), np.radians([90.0, 180.0])), res)
    for start in ("steady", "ramp"):
        ts = tmp_path / f"{start}.nc"
        assert main(["simulate", str(res), "--period", "9", "--amplitude", "0.5", "--duration", "20",
                     "--start", start, "-o", str(ts)]) == 0
        with xr.open_dataset(ts) as out:
            assert out.attrs["start"] == start
            assert (out.attrs["ramp_time"] == 0.0) == (start == "steady")
    assert main(["simulate", str(res), "--start", "steady", "--roll-quadratic", "1e9",
                 "-o", str(tmp_path / "x.nc")]) == 2
    assert not (tmp_path / "x.nc").exists()


@pytest.mark.slow
def test_series60_at_speed_with_the_filtered_autopilot_starts_steady():
    # Fn 0.2, bow seas, STF form: the filtered autopilot (exact notch at the encounter frequency) and the
    # speed governor add controller and filter states, started on their steady state too. References:
    # the dataset's RAO (frequency domain, bare hull: heave, roll, pitch within 2 % / 3 deg, the issue's
    # criterion) and the same run's harmonic fit after 60 s (a transient would differ: 1e-4)
    from striptheory import api
    from striptheory.hull import load_hull

    hull = load_hull("hulls/series60_cb060")
    u = 0.2 * np.sqrt(9.81 * hull.lpp)
    beta = np.radians(135.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = api.compute_rao(hull, wave_direction=np.array([beta]), forward_speed=u)
        rad = api.radiation_dataset(hull, omega=ds["omega"].values, forward_speed=u)
        model = sim.CumminsModel.from_dataset(ds, radiation=rad)
        i_omega = 7
        w = float(ds["omega"][i_omega])
        bv = np.zeros((6, 6))
        bv[3, 3] = float(ds["roll_damping_viscous"].isel(forward_speed=0, wave_direction=0, omega=i_omega))
        out = sim.simulate(model, seastate.regular_wave(0.05, w, beta), 120.0, DT, viscous_damping=bv,
                           speed_form="stf", heading_keeping="filtered")
    assert out.attrs["start"] == "steady" and str(out.attrs["heading_keeping"]).startswith("filtered")
    we = float(model.encounter_frequency(w, beta))
    t = out.time.values
    first = sim.harmonic_amplitude(t[t <= 3 * 2 * np.pi / we], out.motion.values[t <= 3 * 2 * np.pi / we], we)
    late = sim.harmonic_amplitude(t, out.motion.values, we, t_start=60.0)
    rao = ds["RAO"].isel(forward_speed=0, wave_direction=0, omega=i_omega).values
    for k in range(6):
        assert abs(first[k] / late[k] - 1) < 1e-4, (k, first[k], late[k])
    for k in (2, 3, 4):
        ratio = first[k] / (0.05 * rao[k])
        assert abs(abs(ratio) - 1) < 0.02 and abs(np.angle(ratio)) < np.radians(3), (k, ratio)
