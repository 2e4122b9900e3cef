"""Nonlinear model: frequency-domain data read from the strip-theory datasets.

* Phase frame of the dataset forces: the strip-theory Froude-Krylov force of ``compute_rao`` (phase
  referred to the incident crest at the dataset's reference point, here the CG, x = L/2 from the AP)
  shifted to the model's wave frame (crest at x = 0) by the same helper as the diffraction force must
  equal the model's own linear Froude-Krylov force, integrated separately from its sectional tables
  (``evaluate_forces`` with linear hydrostatics, no diffraction). Oblique waves (beta = 135 deg): a wrong
  shift sign leaves a phase error 2 k x_ref cos(beta) (~ 3 rad here).
  Both are also checked (heave) against the FK pressure integral written in the test (Gauss on the section).
* Forward speed of the model absent from the excitation dataset -> InputError.
* Radiation dataset read by dimension names, omega sorted, B_inf from ``radiation_damping_inf``.
"""

from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import simpson

from striptheory.api import compute_rao, radiation_dataset
from striptheory.errors import InputError
from striptheory.hull import load_hull
from striptheory.seastate import WaveComponents
from striptheory.timedomain.nonlinear import (
    NonlinearOptions,
    _dataset_force,
    _diffraction,
    build_nonlinear_model,
    evaluate_forces,
)

BETA = np.radians(135.0)
OMEGA = np.array([3.5, 4.5])  # wigley III, L = 3 m: lambda / L = 1.7 and 1.0
LIN = NonlinearOptions(hydrostatics="linear", diffraction=False, radiation_immersion=False)


@pytest.fixture(scope="module")
def wigley():
    h = load_hull("wigley:III")
    hs = h.hydrostatics()
    # KG 0.14 m as hull.toml (GMt > 0; 0.17 m would be unstable in roll)
    load = {"mass": "displacement", "cog": [float(hs.lcb), 0.0, 0.14], "radii_of_gyration": [0.1, 0.75, 0.75]}
    ds = compute_rao(h, load, omega=OMEGA, wave_direction=[BETA], forward_speed=0.0, method="lewis")
    model = build_nonlinear_model(h, load, excitation=ds, options=LIN, n_h=11, n_psi=11)
    return h, load, ds, model


def froude_krylov_heave(hull, omega, beta, rho, g):
    """Linear FK heave force per unit amplitude, crest at x = 0, written independently of the package.

    p = rho g exp(kz) exp(ik(x cos b + y sin b)); by Gauss on the section closed by its waterline,
    -int_wetted p n_z dl = rho g [int_lid e^(ik y sin b) dy - k int_A e^(kz) e^(ik y sin b) dA], i.e. per
    section rho g [2 sin(s hb)/s - k int_-T^0 e^(kz) 2 sin(s y(z))/s dz], s = k sin b; then Simpson in x
    (zero area at the Wigley ends).
    """
    k, s = omega**2 / g, omega**2 / g * np.sin(beta)
    xs, f = [0.0], [0.0j]
    for x, c in hull.underwater_sections():
        z = np.linspace(c.z[0], 0.0, 2001)
        y = np.interp(z, c.z, c.y)  # Wigley sections: half-breadth single-valued in z
        lid = 2 * np.sin(s * c.half_breadth) / s
        area = np.trapezoid(np.exp(k * z) * 2 * np.sin(s * y) / s, z)
        xs.append(x)
        f.append(rho * g * (lid - k * area) * np.exp(1j * k * x * np.cos(beta)))
    xs.append(hull.lpp)
    f.append(0.0j)
    return simpson(np.array(f), x=np.array(xs))


def test_dataset_force_phase_frame_matches_model_froude_krylov(wigley):
    h, _, ds, m = wigley
    ref = np.asarray(ds.attrs["reference_point"], dtype=float)
    assert ref[0] > 1.0  # the phase reference is far from x = 0: the shift matters
    for w in OMEGA:
        f_ds = _dataset_force(m, "Froude_Krylov_force", np.array([w]), np.array([BETA]))[0]
        wave = WaveComponents(np.array([w]), np.array([1.0]), np.array([0.0]), np.array([BETA]))
        period = 2 * np.pi / w
        # f(t) = Re(F exp(-i w t)): Re F at t = 0, Im F at a quarter period
        f_re = evaluate_forces(m, wave, 0.0, np.zeros(6), np.zeros(6))
        f_im = evaluate_forces(m, wave, 0.25 * period, np.zeros(6), np.zeros(6))
        f_model = f_re + 1j * f_im
        for d in (2, 4):  # heave, pitch
            assert abs(f_model[d] - f_ds[d]) < 0.04 * abs(f_ds[d]), (w, d, f_model[d], f_ds[d])
        # both against the closed-form pressure integral written above (heave): not only each other
        ref = froude_krylov_heave(h, w, BETA, h.rho, m.g)
        assert abs(f_model[2] - ref) < 0.01 * abs(ref), (w, f_model[2], ref)
        assert abs(f_ds[2] - ref) < 0.02 * abs(ref), (w, f_ds[2], ref)


def test_diffraction_uses_the_same_shift(wigley):
    _, _, ds, m = wigley
    md = m.with_options(diffraction=True)
    got = _diffraction(md, OMEGA, np.full(OMEGA.size, BETA))
    k = OMEGA**2 / md.g
    ref = np.asarray(ds.attrs["reference_point"], dtype=float)
    raw = ds["diffraction_force"].isel(forward_speed=0, wave_direction=0).transpose(
        "omega", "influenced_dof").values
    expect = raw * np.exp(1j * k * (ref[0] * np.cos(BETA) + ref[1] * np.sin(BETA)))[:, None]
    np.testing.assert_allclose(got, expect, rtol=1e-12, atol=1e-12 * np.abs(raw).max())
    assert np.all(_diffraction(m, OMEGA, np.full(OMEGA.size, BETA)) == 0)  # switched off


def test_speed_not_in_excitation_dataset_is_an_error(wigley):
    _, _, _, m = wigley
    md = replace(m.with_options(diffraction=True), speed=0.5)
    with pytest.raises(InputError, match="forward speed"):
        _diffraction(md, OMEGA, np.full(OMEGA.size, BETA))


def test_radiation_read_by_dimension_names_and_damping_inf(wigley):
    h, load, _, _ = wigley
    u = 0.5
    rad = radiation_dataset(h, load, omega=np.linspace(1.0, 12.0, 12), forward_speed=u, method="lewis")
    kw = dict(forward_speed=u, options=LIN, n_h=11, n_psi=11, horizontal_period=None, dt=0.05,
              kernel_duration=5.0)
    m1 = build_nonlinear_model(h, load, radiation=rad, **kw)
    b_inf = rad["radiation_damping_inf"].transpose("influenced_dof", "radiating_dof").values
    assert np.abs(b_inf).max() > 0  # at speed B_inf != 0 (e.g. B35 -> -U A33_inf)
    np.testing.assert_allclose(m1.b_inf, b_inf, rtol=0, atol=1e-12 * np.abs(b_inf).max())
    a_inf = rad["added_mass_inf"].transpose("influenced_dof", "radiating_dof").values
    # the kernel of B(w) alone keeps the stored A(inf) (the default kernel fits its own to A(w) and B(w))
    m0 = build_nonlinear_model(h, load, radiation=rad, kernel_form="damping", **kw)
    np.testing.assert_allclose(m0.b_inf, b_inf, rtol=0, atol=1e-12 * np.abs(b_inf).max())
    mass = m0.m_lin - a_inf
    np.testing.assert_allclose(mass, mass.T, atol=1e-9 * np.abs(mass).max())  # rigid-body inertia
    # same data with the dimensions in another order and omega reversed: the same model
    shuffled = rad.isel(omega=slice(None, None, -1)).transpose("influenced_dof", "radiating_dof", "omega")
    m2 = build_nonlinear_model(h, load, radiation=shuffled, **kw)
    np.testing.assert_allclose(m2.m_lin, m1.m_lin, rtol=1e-12)
    np.testing.assert_allclose(m2.b_inf, m1.b_inf, rtol=1e-12)
    np.testing.assert_allclose(m2.kernel, m1.kernel, rtol=1e-10, atol=1e-12 * np.abs(m1.kernel).max())
