"""Nonlinear model, small-amplitude limit: the time integration (RK4 with the radiation memory
evaluated at every stage) against the frequency-domain solution of the same linear equations.

Reference (independent of the time stepping): X = F / (-w^2 (M + A_inf) - i w (B_inf + Kc(w)) + w Ks(w) + C)
with Kc, Ks the cosine and sine transforms of the model's retardation kernel (fitted to A(w) and B(w),
``irf.consistent_kernel``) computed on a 100x finer time grid, F the linear Froude-Krylov force and C
the model's restoring at rest (incl. its soft mooring). Issue 12: the first-order memory update (held
over the step) gave +2.5 % (dt 0.05 s) and +5 % (dt 0.1 s) on heave here.

Second reference (the linear model's limit, independent of any kernel): the same equation with the
tabulated coefficients, ``-w^2 (M + A(w)) - i w B(w) + C``, on a short frequency grid (0.3-1.3 rad/s)
where the kernel of B(w) alone (continued linearly to B(0) = 0, power tail) misses A(w).
"""

import warnings

import numpy as np
import pytest

from striptheory.seastate import WaveComponents
from striptheory.timedomain.irf import consistent_kernel
from striptheory.timedomain.nonlinear import (
    NonlinearOptions,
    build_nonlinear_model,
    simulate_nonlinear,
    wave_coefficients,
)
from striptheory.timedomain.nonlinear_hull import containership_generic

OMEGA = 0.9  # rad/s, just above the heave/pitch resonance of the form (largest error of the old scheme)


@pytest.fixture(scope="module")
def setup():
    from striptheory.api import radiation_dataset

    hull = containership_generic(n_stations=11, n_points=17)
    load = {"mass": "displacement", "cog": [75.0, 0.0, 8.9], "radii_of_gyration": [9.5, 37.5, 37.5]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rad = radiation_dataset(hull, load, omega=np.linspace(0.1, 3.0, 30), method="lewis")
    models = {dt: build_nonlinear_model(hull, load, radiation=rad, dt=dt, n_h=21, n_psi=21,
                                        options=NonlinearOptions(diffraction=False))
              for dt in (0.05, 0.1)}
    return rad, models


def _frequency_domain(model, rad, waves, omega):
    w = np.asarray(rad["omega"].values, dtype=float)
    order = np.argsort(w)
    bw = rad["radiation_damping"].transpose("omega", "influenced_dof", "radiating_dof").values[order]
    aw = rad["added_mass"].transpose("omega", "influenced_dof", "radiating_dof").values[order]
    t = np.arange(0.0, 40.0 + 1e-9, 0.05 / 100)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        k = consistent_kernel(w[order], aw, bw).kernel(t)
    kc = np.trapezoid(k * np.cos(omega * t)[:, None, None], t, axis=0)
    ks = np.trapezoid(k * np.sin(omega * t)[:, None, None], t, axis=0)
    _, c_glob, _ = wave_coefficients(model, waves)
    f = c_glob[0, 6:12]
    z = -omega**2 * model.m_lin - 1j * omega * (model.b_inf + kc) + omega * ks + model.c_lin + model.c_soft
    return np.linalg.solve(z, f)


def _steady_amplitude(sim, omega, last):
    t = sim.time
    sel = t > t[-1] - last
    a = np.column_stack([np.cos(omega * t[sel]), np.sin(omega * t[sel])])
    coef = np.linalg.lstsq(a, sim.motion[sel], rcond=None)[0]
    return coef[0] + 1j * coef[1]  # motion = Re(X exp(-i omega t))


@pytest.mark.parametrize("dt, tol", [(0.05, 0.01), (0.1, 0.01)])
def test_small_amplitude_heave_and_pitch_match_the_frequency_domain(setup, dt, tol):
    rad, models = setup
    model = models[dt]
    waves = WaveComponents(np.array([OMEGA]), np.array([1e-3]), np.array([0.0]), np.array([np.pi]))
    sim = simulate_nonlinear(model, waves, 160.0, dt, ramp_time=30.0)
    x_td = _steady_amplitude(sim, OMEGA, 70.0)
    x_fd = _frequency_domain(model, rad, waves, OMEGA)
    for j in (2, 4):  # heave, pitch
        ratio = x_td[j] / x_fd[j]
        assert abs(abs(ratio) - 1.0) < tol, (j, abs(ratio))
        assert abs(np.degrees(np.angle(ratio))) < 1.0, (j, np.degrees(np.angle(ratio)))


def test_small_amplitude_limit_reproduces_the_tabulated_coefficients_on_a_short_grid():
    """The amplitude-to-zero limit within 1 % of the linear frequency-domain solution (issue 12, dt =
    0.05 s) where the grid is short: with the kernel of B(w) alone and the stored A(inf) heave and pitch
    were 1.3-2.2 % off (0.6, 0.75, 0.9 rad/s) and up to 1.9 deg; with the kernel fitted to A and B
    0.1-0.3 % and 0.2 deg."""
    from striptheory.api import radiation_dataset

    hull = containership_generic(n_stations=11, n_points=17)
    load = {"mass": "displacement", "cog": [75.0, 0.0, 8.9], "radii_of_gyration": [9.5, 37.5, 37.5]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rad = radiation_dataset(hull, load, omega=np.linspace(0.3, 1.3, 21), method="lewis")
        models = {form: build_nonlinear_model(hull, load, radiation=rad, dt=0.05, n_h=21, n_psi=21,
                                              options=NonlinearOptions(diffraction=False), kernel_form=form)
                  for form in ("consistent", "damping")}
    dims = ("omega", "influenced_dof", "radiating_dof")
    w = rad["omega"].values
    a_w, b_w = rad["added_mass"].transpose(*dims).values, rad["radiation_damping"].transpose(*dims).values
    a_inf = rad["added_mass_inf"].transpose(*dims[1:]).values
    m_rigid = models["damping"].m_lin - a_inf  # the damping form keeps the stored A(inf)
    omega = 0.75
    a = np.array([[np.interp(omega, w, a_w[:, i, j]) for j in range(6)] for i in range(6)])
    b = np.array([[np.interp(omega, w, b_w[:, i, j]) for j in range(6)] for i in range(6)])
    waves = WaveComponents(np.array([omega]), np.array([1e-3]), np.array([0.0]), np.array([np.pi]))
    errors = {}
    for form, model in models.items():
        _, c_glob, _ = wave_coefficients(model, waves)
        z = -omega**2 * (m_rigid + a) - 1j * omega * b + model.c_lin + model.c_soft
        x_fd = np.linalg.solve(z, c_glob[0, 6:12])
        x_td = _steady_amplitude(simulate_nonlinear(model, waves, 160.0, 0.05, ramp_time=30.0), omega, 70.0)
        errors[form] = [abs(x_td[j] / x_fd[j] - 1.0) for j in (2, 4)]  # heave, pitch (complex ratio)
    assert max(errors["consistent"]) < 0.01, errors
    assert min(errors["damping"]) > 0.01, errors  # the B-only kernel misses it here (the test can fail)
