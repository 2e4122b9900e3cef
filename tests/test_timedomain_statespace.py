"""State-space identification of radiation kernels with a known rational transfer function."""

import numpy as np
import pytest
import timedomain_analytic as ana

from striptheory.errors import InputError
from striptheory.timedomain import statespace as ss

OMEGA = np.linspace(0.05, 5.0, 100)


def test_exact_rational_kernel_recovered():
    a, b = ana.coefficients(OMEGA)
    fit = ss.fit_radiation_statespace(OMEGA, a, b, ana.A_INF, tol=1e-3, max_order=8)
    assert fit.max_error < 1e-3  # stated bound
    # heave kernel is a sum of two 2nd-order terms -> order 4 suffices and is found
    heave = next(p for p in fit.pairs if (p.i, p.j) == (2, 2))
    assert heave.order <= 4
    # poles are those of the analytic kernel: -0.6 +- 1.1i and -1.5 +- 2.5i
    expected = np.array([-0.6 - 1.1j, -0.6 + 1.1j, -1.5 - 2.5j, -1.5 + 2.5j])
    np.testing.assert_allclose(np.sort_complex(heave.poles), np.sort_complex(expected), rtol=1e-4)
    # the impulse response of the realisation is the closed-form K(t)
    t = np.linspace(0, 20, 401)
    np.testing.assert_allclose(fit.impulse(t)[:, 2, 4], ana.kernel_time(t)[:, 2, 4], atol=2e-3 * 2e6)
    # every fitted mode is stable; structural zeros are left out; the system is passive
    assert np.all(np.linalg.eigvals(fit.A).real < 0)
    assert not any((p.i, p.j) == (0, 2) for p in fit.pairs)
    assert fit.passivity_data > -1e-10 and fit.passivity_fit > -1e-6


def test_non_rational_kernel_reaches_tolerance_and_stays_stable():
    # K(t) = c exp(-a t^2) cos(b t) is not rational; the fit must still be stable and reach 3 %
    c, a_, b_ = 1.0, 0.3, 1.2
    t = np.linspace(0, 40, 8001)
    kt = c * np.exp(-a_ * t**2) * np.cos(b_ * t)
    kw = np.array([np.trapezoid(kt * np.exp(-1j * w * t), t) for w in OMEGA])
    fit = ss.fit_siso(OMEGA, kw, tol=0.03, max_order=10, zero_at_origin=False)
    assert fit.error <= 0.03
    assert np.all(fit.poles.real < 0)
    # its impulse response approximates the kernel in the time domain too
    assert np.max(np.abs(fit.impulse(t) - kt)) < 0.1


def test_unstable_pole_reflection():
    # data from an unstable-looking transfer function s / ((s - 0.3)^2 + 1): the fit must be stable
    s = 1j * OMEGA
    k = s / ((s - 0.3) ** 2 + 1.0)
    fit = ss.fit_siso(OMEGA, k, tol=1e-6, max_order=2)
    assert np.all(fit.poles.real < 0)


def test_bad_input():
    with pytest.raises(InputError):
        ss.fit_siso(OMEGA, np.zeros(len(OMEGA)))


def test_s175_fitted_system_reproduces_the_beam_sea_raos_of_every_mode():
    """Issue 12: the fitted radiation model, put into the frequency-domain equation of motion
    ``[-w^2 (M + A_inf) - i w (B_inf + conj K_fit(iw) + B_visc) + C] X = F``, against the dataset's own
    RAO (the same equation with the tabulated A(w), B(w): an independent 6 x 6 solve), S-175, default
    grid, beam seas, the five frequencies around the heave, roll and pitch peaks, the acceptance
    matrix's criteria (2 % of max(|X|, 5 % of the mode's peak), 3 deg). With a 3 % tolerance per entry
    the sway-roll and sway-yaw couplings stopped at 2.5 % and 1.4 %: yaw 11 % and roll 2.7 % off."""
    import warnings

    from striptheory import api
    from striptheory.commands.simulate import _dataset_roll_damping
    from striptheory.hull import load_hull
    from striptheory.timedomain import simulate as sim
    from striptheory.timedomain.statespace import fit_radiation_statespace
    from validation.cases import timedomain_raos as case

    hull = load_hull("hulls/s175")
    beta = np.radians(90.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = api.compute_rao(hull, wave_direction=np.array([beta]), forward_speed=[0.0])
        model = sim.CumminsModel.from_dataset(ds)
        fit = fit_radiation_statespace(model.radiation_omega, model.radiation_added_mass,
                                       model.radiation_damping, model.added_mass_inf, model.damping_inf)
    assert fit.passive
    w = np.asarray(ds.omega.values, dtype=float)
    rao = ds["RAO"].isel(forward_speed=0, wave_direction=0).transpose("omega", "influenced_dof").values
    peak = np.max(np.abs(rao), axis=0)
    b_visc = np.zeros((6, 6))
    b_visc[3, 3] = _dataset_roll_damping(ds, float(w[int(np.argmax(np.abs(rao[:, 3])))]), beta, 0.0)
    freqs = np.unique(np.concatenate([case.peak_frequencies(w, np.abs(rao[:, d])) for d in (2, 3, 4)]))
    worst = np.zeros(6)
    for f in freqs:
        ref = case.frequency_domain_response(model, f, beta, b_visc)
        k = np.conj(fit.response(np.array([f]))[0])
        z = (-f**2 * (model.inertia + model.added_mass_inf) - 1j * f * (model.damping_inf + k + b_visc)
             + model.stiffness)
        x = np.linalg.solve(z, model.excitation_at(np.array([f]), beta)[0])
        for d in (1, 2, 3, 4, 5):
            scale = max(abs(ref[d]), case.SMALL * peak[d])
            worst[d] = max(worst[d], abs(abs(x[d]) - abs(ref[d])) / scale)
            if abs(ref[d]) >= case.SMALL * peak[d]:
                assert abs(np.degrees(np.angle(x[d] / ref[d]))) < 3.0, (d, f)
    assert np.all(worst < 0.02), worst
