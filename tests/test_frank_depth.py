"""Frank close-fit in finite depth (striptheory/sections/frank_depth.py, solve_frank(water_depth=h)):
the deep-water limit, energy conservation (damping = radiated energy flux with the finite-depth group
velocity), the independent numerical wave tank (validation/cases/_tank2d.py, Rankine panels on the
sea bed too), and the refusal of a depth not below the keel."""

from __future__ import annotations

import numpy as np
import pytest

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour
from striptheory.sections.frank import damping_from_far_field, solve_frank
from striptheory.sections.lewis import lewis_contour

RHO, G = 1000.0, 9.81
OMEGA = np.array([1.0, 2.0, 3.0])  # T = 1 m: K T = 0.10, 0.41, 0.92


def _sections():
    th = np.linspace(-0.5 * np.pi, 0.0, 41)
    return [SectionContour(np.cos(th), np.sin(th), "semicircle"), lewis_contour(1.25, 1.0, 0.95, n=41)]


def _coefficients(hydro):
    return {"a22": hydro.added_mass[:, 0, 0], "b22": hydro.damping[:, 0, 0], "a33": hydro.added_mass[:, 1, 1],
            "b33": hydro.damping[:, 1, 1], "a44": hydro.added_mass[:, 2, 2]}


@pytest.mark.parametrize("contour", _sections(), ids=lambda c: c.name)
def test_deep_water_limit(contour):
    """h/T = 100: the deep-water result within 0.5 % at K T = 0.1 .. 0.9. h/T = 10 at K T = 0.92
    (wave length 0.7 h): within 0.7 % - in 2-D the bottom's effect decays only algebraically,
    ~ 1/(K h)^2 (the deep-water source's non-wave part falls as 1/(K r) downwards), and the numerical
    tank shows effects of that size (docs/finite_depth.md)."""
    deep = _coefficients(solve_frank(contour, OMEGA, rho=RHO, g=G, n_panels=40))
    t = contour.draught
    far = _coefficients(solve_frank(contour, OMEGA, rho=RHO, g=G, n_panels=40, water_depth=100.0 * t))
    ten = _coefficients(solve_frank(contour, OMEGA[2:], rho=RHO, g=G, n_panels=40, water_depth=10.0 * t))
    for name in deep:
        np.testing.assert_allclose(far[name], deep[name], rtol=5e-3, err_msg=name)
        np.testing.assert_allclose(ten[name], deep[name][2:], rtol=7e-3, err_msg=name)
    # and the finite depth matters in shallow water (heave damping at h/T = 1.5 up by > 30 %)
    shallow = _coefficients(solve_frank(contour, OMEGA[1:2], rho=RHO, g=G, n_panels=40, water_depth=1.5 * t))
    assert shallow["b33"][0] > 1.3 * deep["b33"][1]


@pytest.mark.parametrize("h_over_t", [1.5, 2.0])
def test_damping_is_the_radiated_energy_flux(h_over_t):
    """b_jj = rho g c_g |A_j|^2 / omega^2 summed over both sides, c_g of finite depth (an identity the
    solver does not impose: the damping comes from the body pressure, A from the far field)."""
    for contour in _sections():
        hydro = solve_frank(contour, OMEGA, rho=RHO, g=G, n_panels=60, water_depth=h_over_t * contour.draught)
        flux = damping_from_far_field(hydro)
        for j in (0, 1) if contour.name == "semicircle" else (0, 1, 2):  # a circle's roll makes no waves
            np.testing.assert_allclose(flux[:, j, j], hydro.damping[:, j, j], rtol=5e-3,
                                       err_msg=f"{contour.name} mode {j}")


def test_heave_against_the_numerical_wave_tank():
    """Semicircle at h/T = 2, omega = 1.5 rad/s: a33, b33 within 1 % of the tank (its mean over half a
    wave length of tank lengths, which averages out its end reflection)."""
    from validation.cases._tank2d import heave_in_tank, wavenumber

    contour = _sections()[0]
    h, w = 2.0, 1.5
    ours = solve_frank(contour, [w], rho=RHO, g=G, water_depth=h)
    half = np.pi / wavenumber(w, h, G)
    runs = [heave_in_tank(contour.y, contour.z, w, h, rho=RHO, g=G, far=3.0 + half / h * i / 4)
            for i in range(4)]
    a = np.mean([r.added_mass for r in runs])
    b = np.mean([r.damping for r in runs])
    assert ours.added_mass[0, 1, 1] == pytest.approx(a, rel=0.01)
    assert ours.damping[0, 1, 1] == pytest.approx(b, rel=0.01)
    assert ours.info["water_depth"] == h


def test_depth_not_below_the_keel_is_refused():
    contour = _sections()[0]
    for bad in (1.0, 0.5, -2.0, float("nan")):
        with pytest.raises(InputError, match="water_depth"):
            solve_frank(contour, [1.0], water_depth=bad)


def test_infinite_frequency_added_mass_in_finite_depth():
    """The omega -> inf problem with the sea bed (closed-form image sum): a(omega) of the finite-depth
    solver tends to it (as closely at K T = 92 as in deep water), and it differs from the deep-water
    A_inf by far more at h/T = 1.5 (heave +45 %); h/T = 1000 gives the deep-water value."""
    contour = _sections()[0]
    deep = solve_frank(contour, [30.0], rho=RHO, g=G, n_panels=40)
    for h in (1.5, 2.0):
        hydro = solve_frank(contour, [30.0], rho=RHO, g=G, n_panels=40, water_depth=h)
        for j in (0, 1):  # the same approach to the limit as in deep water (sway: 2 % at this omega)
            gap_deep = abs(deep.added_mass[0, j, j] / deep.added_mass_inf[j, j] - 1.0)
            gap = abs(hydro.added_mass[0, j, j] / hydro.added_mass_inf[j, j] - 1.0)
            assert gap < gap_deep + 0.005
        if h == 1.5:
            assert hydro.added_mass_inf[1, 1] > 1.3 * deep.added_mass_inf[1, 1]
    far = solve_frank(contour, [30.0], rho=RHO, g=G, n_panels=40, water_depth=1000.0)
    np.testing.assert_allclose(np.diag(far.added_mass_inf)[:2], np.diag(deep.added_mass_inf)[:2], rtol=1e-5)


def test_chunked_finite_depth_solve_equals_one_call(monkeypatch):
    """The finite-depth kernel runs in chunks of DEPTH_CHUNK wave numbers (Ctrl-C between them): each
    wave number is solved on its own, so any chunking gives the same numbers bit for bit."""
    from striptheory.sections import frank_depth

    contour = _sections()[1]
    omega = np.linspace(0.8, 4.0, 9)
    chunked = solve_frank(contour, omega, rho=RHO, g=G, n_panels=30, water_depth=2.0)
    monkeypatch.setattr(frank_depth, "DEPTH_CHUNK", 1000)
    whole = solve_frank(contour, omega, rho=RHO, g=G, n_panels=30, water_depth=2.0)
    assert frank_depth.DEPTH_CHUNK > omega.size > 4
    assert np.array_equal(chunked.added_mass, whole.added_mass)
    assert np.array_equal(chunked.damping, whole.damping)


@pytest.mark.parametrize("contour", _sections() + [lewis_contour(2.0, 1.0, 0.98, n=41, name="box")],
                         ids=lambda c: c.name)
def test_shared_quadrature_equals_the_per_pair_quadrature(contour, monkeypatch):
    """The solver's regular part of G_h (one mu quadrature shared by the whole section, separable
    factors and a matrix product) against the per-pair adaptive quadrature (``reference=True``, each
    field point / Gauss point pair its own integral, John's series beyond |y - eta| = h/2): added mass
    and damping within 1e-5 of each curve's peak, h/T = 1.1 .. 50, k h = 0.1 .. 20."""
    import functools

    from striptheory.sections import frank_depth
    from striptheory.waves import finite_depth_wave_number

    t = contour.draught
    fast_solver = frank_depth.solve_both_depth
    for h_over_t in (1.1, 1.5, 4.0, 50.0):
        h = h_over_t * t
        kh = np.array([0.1, 0.5, 2.0, 8.0, 20.0])
        omega = np.sqrt(G * kh / h * np.tanh(kh))
        np.testing.assert_allclose(finite_depth_wave_number(omega, h, G) * h, kh, rtol=1e-9)
        out = []
        for solver in (fast_solver, functools.partial(fast_solver, reference=True)):
            monkeypatch.setattr(frank_depth, "solve_both_depth", solver)
            out.append(solve_frank(contour, omega, rho=RHO, g=G, n_panels=30, water_depth=h))
        fast, ref = out
        for name in ("added_mass", "damping"):
            a, b = getattr(fast, name), getattr(ref, name)
            for j, k in ((0, 0), (1, 1), (2, 2), (0, 2)):
                peak = np.abs(b[:, j, k]).max()
                np.testing.assert_allclose(a[:, j, k], b[:, j, k], rtol=0, atol=1e-5 * peak,
                                           err_msg=f"{name}[{j}{k}] h/T = {h_over_t}")
