"""Frank close-fit method: Green function kernels, semicircle vs Ursell multipoles, identities, limits,
irregular frequencies, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import exp1

from striptheory.errors import InputError
from striptheory.sections import SectionContour, solve_section, solve_sections
from striptheory.sections.frank import damping_from_far_field, solve_frank
from striptheory.sections.green import e1_vec, green_function
from tests.reference_ursell import semicircle_added_mass_inf_sway, ursell_semicircle
from tests.section_shapes import half_ellipse, semicircle

G = 9.81
RHO = 1000.0


def test_e1_matches_scipy_in_complex_plane():
    r = np.concatenate([np.geomspace(1e-3, 2.0, 15), np.linspace(2.0, 60.0, 40)])
    th = np.linspace(-np.pi + 1e-9, np.pi, 97)
    z = (r[:, None] * np.exp(1j * th[None, :])).ravel()
    ours = e1_vec(z)
    ref = exp1(z)
    # relative accuracy on E1 and absolute accuracy on exp(z) E1 (what the Green function uses)
    assert np.max(np.abs(ours - ref) / np.abs(ref)) < 1e-9
    assert np.max(np.abs(np.exp(z) * (ours - ref))) < 1e-10
    # on the cut the value from above is returned
    assert np.allclose(e1_vec(np.array([-3.0 + 0j])), exp1(-3.0 + 1e-300j))


def test_green_function_pv_integral_free_surface_and_radiation():
    kk, eta, zeta = 1.3, 0.2, -0.4
    y, z = 0.9, -0.3
    # PV integral by quadrature (Cauchy weight) against the E1 closed form
    f = lambda k: np.exp(k * (z + zeta)) * np.cos(k * (y - eta))  # noqa: E731
    pv = quad(f, 0.0, 2 * kk, weight="cauchy", wvar=kk, limit=200)[0]
    pv += quad(lambda k: f(k) / (k - kk), 2 * kk, np.inf, limit=200)[0]
    r1, r2 = np.hypot(y - eta, z - zeta), np.hypot(y - eta, z + zeta)
    wave = -2j * np.pi * np.exp(kk * (z + zeta)) * np.cos(kk * (y - eta))
    expected = np.log(r1) - np.log(r2) - 2 * pv + wave
    assert green_function(y, z, eta, zeta, kk) == pytest.approx(expected, rel=1e-9)
    # free-surface condition G_z = K G on z = 0 (finite differences)
    h = 1e-5
    for yy in (-2.0, 0.05, 0.7, 3.0):
        g0 = green_function(yy, -1e-9, eta, zeta, kk)
        gz = (green_function(yy, -1e-9, eta, zeta, kk) - green_function(yy, -h, eta, zeta, kk)) / h
        assert gz == pytest.approx(kk * g0, rel=1e-3, abs=1e-4)
    # outgoing waves: G ~ -2 pi i exp(K (z + zeta)) exp(i K |y - eta|)
    for yy in (60.0, -60.0):
        far = -2j * np.pi * np.exp(kk * (z + zeta)) * np.exp(1j * kk * abs(yy - eta))
        assert abs(green_function(yy, z, eta, zeta, kk) - far) < 0.02


def test_semicircle_matches_ursell_multipoles():
    radius = 1.0
    xi = np.array([0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5])  # omega^2 B / (2 g)
    om = np.sqrt(xi * G / radius)
    ref = ursell_semicircle(om, radius, rho=RHO, g=G)
    h = solve_frank(semicircle(radius), om, rho=RHO, g=G, n_panels=100)
    np.testing.assert_allclose(h.added_mass[:, 1, 1], ref["a33"], rtol=0.01)
    np.testing.assert_allclose(h.damping[:, 1, 1], ref["b33"], rtol=0.01)
    np.testing.assert_allclose(h.added_mass[:, 0, 0], ref["a22"], rtol=0.01)
    np.testing.assert_allclose(h.damping[:, 0, 0], ref["b22"], rtol=0.01)
    # radiated wave amplitudes too (sign included)
    amp = h.info["far_field_amplitude"]
    np.testing.assert_allclose(amp[:, 1, 0], ref["amp3"], rtol=0.01)
    np.testing.assert_allclose(amp[:, 0, 0], ref["amp2"], rtol=0.01)
    # symmetry: heave/sway uncoupled
    assert np.all(np.abs(h.added_mass[:, 0, 1]) < 1e-12 * np.abs(h.added_mass[:, 1, 1]).max())


def test_infinite_frequency_added_mass_and_high_frequency_limit():
    radius = 1.0
    h = solve_frank(semicircle(radius), np.sqrt(np.array([50.0, 200.0]) * G), rho=RHO, g=G, n_panels=100)
    half_circle = RHO * np.pi * radius**2 / 2
    assert h.added_mass_inf[1, 1] == pytest.approx(half_circle, rel=0.005)  # heave: double body = circle
    assert h.added_mass_inf[0, 0] == pytest.approx(semicircle_added_mass_inf_sway(radius, RHO), rel=0.005)
    # finite-frequency heave and sway approach the omega -> inf values
    err = np.abs(h.added_mass[:, 1, 1] / h.added_mass_inf[1, 1] - 1)
    assert err[-1] < 0.005 and err[-1] < err[0]
    err = np.abs(h.added_mass[:, 0, 0] / h.added_mass_inf[0, 0] - 1)
    assert err[-1] < 0.02 and err[-1] < err[0]


def test_low_frequency_limits():
    radius = 1.0
    xi = np.array([1e-4, 1e-3, 1e-2])
    h = solve_frank(semicircle(radius), np.sqrt(xi * G / radius), rho=RHO, g=G)
    a33 = h.added_mass[:, 1, 1]
    # logarithmic growth of heave added mass: equal steps per decade
    d1, d2 = a33[0] - a33[1], a33[1] - a33[2]
    assert d1 > 0 and d2 > 0 and d1 / d2 == pytest.approx(1.0, abs=0.05)
    # damping vanishes: heave ~ omega, sway ~ omega^5
    b33, b22 = h.damping[:, 1, 1], h.damping[:, 0, 0]
    assert b33[0] < b33[1] < b33[2] and b33[0] / b33[2] < 0.15
    assert 0.5e-5 < b22[0] / b22[2] < 2e-5  # omega ratio 10 -> 1e-5
    # sway added mass -> rigid-wall value: the doubled body is a circle in rigid sway
    assert h.added_mass[0, 0, 0] == pytest.approx(RHO * np.pi * radius**2 / 2, rel=0.01)


def test_reciprocity_and_radiated_energy():
    om = np.sqrt(np.array([0.1, 0.4, 0.8, 1.2, 2.0]) * G)
    h = solve_frank(half_ellipse(), om, rho=RHO, g=G, n_panels=80)
    scale_a = np.abs(h.added_mass[:, 0, 2]).max()
    scale_b = np.abs(h.damping[:, 0, 2]).max()
    np.testing.assert_allclose(h.added_mass[:, 0, 2], h.added_mass[:, 2, 0], atol=0.01 * scale_a)
    np.testing.assert_allclose(h.damping[:, 0, 2], h.damping[:, 2, 0], atol=0.01 * scale_b)
    bff = damping_from_far_field(h)
    for k, j in [(0, 0), (1, 1), (2, 2), (0, 2)]:
        np.testing.assert_allclose(bff[:, k, j], h.damping[:, k, j], rtol=0.01)
    # the potential on the full contour reproduces the coefficients (base.py contract, both sides)
    coef = -RHO * np.einsum("wjp,pk,p->wkj", h.potential, h.panel_normal, h.panel_length)
    np.testing.assert_allclose(coef.real, h.added_mass, atol=1e-9 * np.abs(h.added_mass).max())
    np.testing.assert_allclose(coef.imag * om[:, None, None], h.damping, atol=1e-9 * np.abs(h.damping).max())


def test_rectangle_irregular_frequency_removed_by_lid():
    # B/T = 2: interior Dirichlet problem with phi_z = K phi on the lid, phi = 0 on the hull:
    # phi = sin(n pi (y + b) / B) sinh(n pi (z + T) / B), K = (n pi / B) coth(n pi T / B); n = 1 is
    # symmetric (heave).
    b, t = 1.0, 1.0
    rect = SectionContour([0.0, b, b], [-t, -t, 0.0], name="rectangle")
    k_irr = (np.pi / (2 * b)) / np.tanh(np.pi * t / (2 * b))
    xi = np.linspace(k_irr * b - 0.1, k_irr * b + 0.1, 41)
    om = np.sqrt(xi * G / b)
    plain = solve_frank(rect, om, rho=RHO, g=G, n_panels=40, irregular="none")
    lid = solve_frank(rect, om, rho=RHO, g=G, n_panels=40, irregular="lid")
    for h, smooth in ((plain, False), (lid, True)):
        for arr in (h.added_mass[:, 1, 1], h.damping[:, 1, 1]):
            fit = np.polyval(np.polyfit(xi, arr, 3), xi)
            dev = np.max(np.abs(fit / arr - 1))
            assert (dev < 1e-3) if smooth else (dev > 0.02)
    spike = np.abs(plain.damping[:, 1, 1] / lid.damping[:, 1, 1] - 1)
    assert spike.max() > 0.5 and abs(xi[np.argmax(spike)] - k_irr * b) < 0.03
    # away from it both agree
    far = solve_frank(rect, np.sqrt(np.array([0.3, 0.8]) * G), rho=RHO, g=G, n_panels=40, irregular="none")
    near = solve_frank(rect, np.sqrt(np.array([0.3, 0.8]) * G), rho=RHO, g=G, n_panels=40)
    np.testing.assert_allclose(far.added_mass[:, 1, 1], near.added_mass[:, 1, 1], rtol=5e-3)


@pytest.mark.parametrize(
    "y, z, msg",
    [([0.0, 1.0], [-1.0, 0.0], "at least 3 points"), ([0.0, 0.0, 0.0], [-1.0, -0.5, 0.0], "zero area")],
)
def test_bad_contours_raise_input_error_naming_the_section(y, z, msg):
    c = SectionContour(y, z, name="station 7")
    with pytest.raises(InputError, match=f"station 7.*{msg}"):
        solve_section(c, [1.0])


def test_bad_options_raise_input_error():
    c = semicircle()
    with pytest.raises(InputError, match="semicircle"):
        solve_frank(c, [0.0, 1.0])
    with pytest.raises(InputError, match="irregular"):
        solve_frank(c, [1.0], irregular="maybe")
    with pytest.raises(InputError, match="method"):
        solve_section(c, [1.0], method="strip")


def test_dispatcher_accepts_callable_and_shares_grid():
    seen = []

    def fake(contour, omega, *, rho, g, **options):
        seen.append((contour.name, omega.copy(), rho, g, options))
        return solve_frank(contour, omega, rho=rho, g=g, n_panels=20)

    out = solve_sections([semicircle(), half_ellipse()], [0.5, 1.0], method=fake, rho=RHO, g=G, tag=1)
    assert [s[0] for s in seen] == ["semicircle", "ellipse"] and all(s[4] == {"tag": 1} for s in seen)
    assert all(np.array_equal(o.omega, [0.5, 1.0]) for o in out)


def test_fast_expe1_table_matches_scipy_and_mpmath_in_left_half_plane():
    # exp(W) E1(W) from the node table + Taylor recurrence (green.expe1_fast), over all the levels,
    # the series region below them and the asymptotic region above, both quadrants and both axes
    from striptheory.sections.green import expe1_fast_vec

    rng = np.random.default_rng(3)
    r = np.geomspace(1e-6, 1e5, 20000)
    th = rng.uniform(np.pi / 2, 3 * np.pi / 2, r.size)
    near_axis = r * np.exp(1j * np.pi / 2 * (1 + 1e-7))
    z = np.concatenate([r * np.exp(1j * th), -r + 0j, 1j * r, -1j * r, near_axis])
    z = z[z.real > -650.0]  # scipy's exp1 overflows beyond
    ref = np.exp(z) * exp1(z)
    assert np.max(np.abs(expe1_fast_vec(z) - ref) / np.abs(ref)) < 1e-9
    # far out on the negative axis (the Green function at great depth x wave number), against mpmath
    mpmath = pytest.importorskip("mpmath")
    for w in (-360.0 + 0j, -368.0 + 1.0j, -1000.0 + 0j, -5000.0 + 30.0j, -3.0e4 + 2.0e4j):
        exact = complex(mpmath.exp(w) * mpmath.e1(mpmath.mpc(w.real, w.imag or 1e-300)))
        assert abs(expe1_fast_vec(np.array([w]))[0] - exact) < 1e-12 * abs(exact)


def rectangle(b=1.0, t=1.0):
    return SectionContour([0.0, b, b], [-t, -t, 0.0], name="rectangle")


def vee():
    return SectionContour([0.0, 0.5, 1.0], [-1.0, -0.5, 0.0], name="vee")


@pytest.mark.parametrize("irregular", ["auto", "lid", "none"])
def test_fast_path_matches_reference_path(irregular):
    # the fast kernel (tabulated E1, frequency-independent terms hoisted, both parities per call) against
    # the original per-parity kernel with the series / continued-fraction E1, frequencies across the
    # lid blend band of "auto"
    from striptheory.sections.frank import lid_wave_number

    for contour in (half_ellipse(), rectangle(1.0, 0.5)):
        k_lid = lid_wave_number(contour)
        kk = np.concatenate([np.geomspace(1e-3, 0.6 * k_lid, 4), np.linspace(0.75, 1.05, 4) * k_lid])
        kk = np.append(kk, 4 * k_lid)
        om = np.sqrt(kk * G)
        fast = solve_frank(contour, om, rho=RHO, g=G, n_panels=24, irregular=irregular)
        ref = solve_frank(contour, om, rho=RHO, g=G, n_panels=24, irregular=irregular, kernel="reference")
        for name in ("added_mass", "damping", "potential", "added_mass_inf"):
            a, b = getattr(fast, name), getattr(ref, name)
            assert np.max(np.abs(a - b)) < 1e-7 * np.max(np.abs(b)), name
        amp_f, amp_r = fast.info["far_field_amplitude"], ref.info["far_field_amplitude"]
        assert np.max(np.abs(amp_f - amp_r)) < 1e-7 * np.max(np.abs(amp_r))
        np.testing.assert_array_equal(fast.info["lid_weight"], ref.info["lid_weight"])
    from striptheory.sections.frank import solve_frank_diffraction

    om = np.sqrt(np.array([0.3, 1.2]) * G)
    f1 = solve_frank_diffraction(half_ellipse(), om, rho=RHO, g=G, n_panels=24, irregular=irregular)
    f2 = solve_frank_diffraction(half_ellipse(), om, rho=RHO, g=G, n_panels=24, irregular=irregular,
                                 kernel="reference")
    np.testing.assert_allclose(f1[1], f2[1], rtol=1e-7, atol=1e-7 * np.abs(f2[1]).max())


def test_auto_lid_switches_below_the_irregular_frequency_bound():
    from striptheory.sections.frank import LID_BLEND, LID_SAFETY, lid_wave_number

    # (1) the bound: for the rectangle it is the analytic first irregular wave number (heave, n = 1);
    # below 0.9 of it plain and lid solutions differ only by the discretisation (< 2 %) for a rectangle,
    # a semicircle and a V section, while the plain method shows its irregular-frequency spike above it
    b, t = 1.0, 1.0
    k_rect = (np.pi / (2 * b)) / np.tanh(np.pi * t / (2 * b))
    assert lid_wave_number(rectangle(b, t), 1.0) == pytest.approx(k_rect)
    for contour in (rectangle(b, t), semicircle(), vee()):
        k1 = lid_wave_number(contour, 1.0)
        kk = np.linspace(0.3, 2.5, 221) * k1
        plain = solve_frank(contour, np.sqrt(kk * G), rho=RHO, g=G, n_panels=40, irregular="none")
        lid = solve_frank(contour, np.sqrt(kk * G), rho=RHO, g=G, n_panels=40, irregular="lid")
        dev = np.zeros(kk.size)
        for arr in ("added_mass", "damping"):
            p, q = getattr(plain, arr), getattr(lid, arr)
            for j in range(3):
                dev = np.maximum(dev, np.abs(p[:, j, j] - q[:, j, j]) / np.abs(q[:, j, j]).max())
        assert dev[kk <= 0.9 * k1].max() < 0.02, contour.name
        assert dev[kk >= k1].max() > 0.05, contour.name
    # (2) "auto" is the plain solution below LID_BLEND k1, the lid one from LID_SAFETY k1 and a smooth,
    # monotone blend in between
    contour = rectangle(b, t)
    k1 = lid_wave_number(contour, 1.0)
    kk = np.linspace(0.3, 1.2, 46) * k1
    om = np.sqrt(kk * G)
    auto = solve_frank(contour, om, rho=RHO, g=G, n_panels=24)
    plain = solve_frank(contour, om, rho=RHO, g=G, n_panels=24, irregular="none")
    lid = solve_frank(contour, om, rho=RHO, g=G, n_panels=24, irregular="lid")
    x = auto.info["lid_weight"]
    below, above = kk < LID_BLEND * k1, kk >= LID_SAFETY * k1
    assert np.all(x[below] == 0) and np.all(x[above] == 1) and np.all(np.diff(x) >= 0)
    assert np.all((x > 0) & (x < 1) | below | above)
    np.testing.assert_allclose(auto.added_mass[below], plain.added_mass[below], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(auto.added_mass[above], lid.added_mass[above], rtol=1e-12, atol=1e-9)
    mix = (1 - x)[:, None, None] * plain.damping + x[:, None, None] * lid.damping
    np.testing.assert_allclose(auto.damping, mix, rtol=1e-10, atol=1e-9)


def _lewis_form(b_over_t, sigma, n=2001):
    """A Lewis form (T = 1 m) as a fine polyline and its map coefficients."""
    from striptheory.sections.lewis import lewis_coefficients

    a1, a3, m = lewis_coefficients(0.5 * b_over_t, 1.0, sigma)
    t = np.linspace(0.0, 0.5 * np.pi, n)
    y = m * ((1 + a1) * np.sin(t) - a3 * np.sin(3 * t))
    z = -m * ((1 - a1) * np.cos(t) + a3 * np.cos(3 * t))
    y[0], z[-1] = 0.0, 0.0
    return SectionContour(y=np.clip(y, 0.0, None), z=np.clip(z, None, 0.0), name="lewis")


def _peak_errors(h, ref, modes):
    pairs = ((h.added_mass, ref.added_mass), (h.damping, ref.damping))
    return np.array([np.max(np.abs(x[:, k, j] - r[:, k, j])) / np.max(np.abs(r[:, k, j]))
                     for k, j in modes for x, r in pairs])


def test_frank_default_panelling_on_a_tight_bilge_and_second_order_convergence():
    """Against the conformal-mapping multipole solution of the same Lewis form (a different method,
    exact up to the multipole truncation, 64 terms): the default (60 panels, curvature spacing, arc
    panels) is within 1.25 % of each curve's peak on a B/T = 3, sigma = 0.98 form, where the cosine
    spacing of flat panels was 8 % off (sway-roll a24), and the worst error drops by 2^1.5-2^2.3 when
    the panels are doubled (second order; measured 1.7-1.9 from 40 to 320 panels on Lewis forms)."""
    from striptheory.sections.lewis import solve_lewis

    contour = _lewis_form(3.0, 0.98)
    b = float(np.max(contour.y))
    om = np.sqrt(np.linspace(0.05, 3.0, 12) * G / b)  # xi = omega^2 b / g
    ref = solve_lewis(contour, om, rho=RHO, g=G, n_terms=64, n_points=400)
    modes = [(0, 0), (1, 1), (2, 2), (0, 2)]
    default = _peak_errors(solve_frank(contour, om, rho=RHO, g=G), ref, modes)
    flat = _peak_errors(solve_frank(contour, om, rho=RHO, g=G, spacing="cosine", curvature_correction=False),
                        ref, modes)
    assert default.max() < 0.0125 and flat.max() > 0.05
    worst = [_peak_errors(solve_frank(contour, om, rho=RHO, g=G, n_panels=n), ref, modes).max()
             for n in (80, 160)]
    order = np.log2(worst[0] / worst[1])
    assert 1.5 < order < 2.3, order


def test_default_panelling_within_half_a_percent_of_every_curve_peak_on_lewis_forms():
    """The acceptance bound of issue 19 at the defaults: every added-mass and damping curve (sway,
    heave, roll, sway-roll; 164 curves) of the semicircle and of the Lewis forms B/T = 1, 2, 3, 4 with
    sigma = 0.6, 0.7, 0.8, 0.9, 0.98 (those that exist) within 0.5 % of its peak over xi = omega^2 b / g
    = 0.05-3, against the conformal-mapping multipole solution (a different method, 64 terms)."""
    from striptheory.sections.lewis import lewis_coefficients, lewis_is_valid, solve_lewis

    forms = [(2.0, 0.25 * np.pi)]  # the semicircle: B/T 2, sigma pi/4
    for bt in (1.0, 2.0, 3.0, 4.0):
        for sigma in (0.6, 0.7, 0.8, 0.9, 0.98):
            if lewis_is_valid(*lewis_coefficients(0.5 * bt, 1.0, sigma)[:2]):
                forms.append((bt, sigma))
    assert len(forms) == 21
    modes = [(0, 0), (1, 1), (2, 2), (0, 2)]
    worst = []
    for bt, sigma in forms:
        contour = _lewis_form(bt, sigma)
        b = float(np.max(contour.y))
        om = np.sqrt(np.linspace(0.05, 3.0, 14) * G / b)
        ref = solve_lewis(contour, om, rho=RHO, g=G, n_terms=64, n_points=400)
        h = solve_frank(contour, om, rho=RHO, g=G)
        pairs = ((h.added_mass, ref.added_mass), (h.damping, ref.damping))
        for k, j in modes:
            for x, r in pairs:
                peak = np.max(np.abs(r[:, k, j]))
                if peak > 1e-6 * np.max(np.abs(r)):  # vanishing by symmetry: circle roll, heave-roll
                    worst.append(np.max(np.abs(x[:, k, j] - r[:, k, j])) / peak)
    assert len(worst) == 164
    assert max(worst) < 0.005, max(worst)


def test_rankine_matrices_of_both_parities_in_one_pass_equal_the_separate_ones():
    """The shared pass (frank_fast.rankine_hull_both, numpy, organised by vertex) gives the integrals of
    two compiled rankine_hull calls (per panel pair, per copy) to round-off; with sections whose field
    points lie near other panels (the Gauss rule of the arc correction), knuckles and flat panels."""
    from striptheory.sections.frank_fast import rankine_hull, rankine_hull_both

    t = np.linspace(-0.5 * np.pi, 0.0, 23)
    cases = []
    vy, vz = 1.3 * np.cos(t), 0.8 * np.sin(t)
    curv = np.linspace(0.01, 0.08, 22)
    curv[5] = 0.3  # a panel that turns too much: flat, self term only
    cases.append((vy, vz, curv))
    # a box-like section: flat bottom and side (zero curvature) and a tight bilge, uneven panels
    vy = np.concatenate([np.linspace(0.0, 0.8, 9)[:-1], 0.8 + 0.2 * np.sin(np.linspace(0, np.pi / 2, 7)),
                         np.ones(6)])
    vz = np.concatenate([-np.ones(8), -0.8 - 0.2 * np.cos(np.linspace(0, np.pi / 2, 7)),
                         np.linspace(-0.8, 0.0, 7)[1:]])
    curv = np.zeros(vy.size - 1)
    curv[8:14] = 0.06
    cases.append((vy, vz, curv))
    for vy, vz, curv in cases:
        both = rankine_hull_both(vy, vz, curv)
        separate = rankine_hull(vy, vz, 1.0, curv) + rankine_hull(vy, vz, -1.0, curv)
        for a, b in zip(both, separate, strict=True):
            assert np.max(np.abs(a - b)) < 1e-13 * np.max(np.abs(b))


def test_waterline_clustering_map_and_the_keel_of_smooth_and_v_sections():
    """The first piece's map (panels.waterline_clustering): onto [0, 1], increasing, slope 0 at the
    waterline end and (1 - c) pi / 2 at the keel, the two-sided cosine for c = 1. A smooth keel (a
    semicircle) gets its panels longer than the waterline's; a V keel (a corner of the full section)
    keeps the two-sided cosine, so there the keel weight changes nothing."""
    from striptheory.sections.panels import (
        KEEL_COSINE_WEIGHT,
        cosine_clustering,
        keel_cosine_weight,
        panel_contour,
        waterline_clustering,
    )

    u = np.linspace(0.0, 1.0, 2001)
    for c in (0.0, KEEL_COSINE_WEIGHT, 1.0):
        f = waterline_clustering(u, c)
        assert f[0] == 0.0 and abs(f[-1] - 1.0) < 1e-15 and np.all(np.diff(f) > 0.0)
        d = 1e-7
        ends = waterline_clustering(np.array([0.0, d, 1.0 - d, 1.0]), c)
        assert abs((ends[1] - ends[0]) / d - (1.0 - c) * np.pi / 2) < 1e-5
        assert abs((ends[3] - ends[2]) / d) < 1e-5
    np.testing.assert_allclose(waterline_clustering(u, 1.0), cosine_clustering(u), atol=1e-15)
    p = panel_contour(semicircle(1.0, 801), 78, spacing="curvature")
    lengths = np.hypot(np.diff(p.vy), np.diff(p.vz))
    assert lengths[0] > 2.0 * lengths[-1]
    cosine = panel_contour(semicircle(1.0, 801), 78, spacing="curvature", keel_weight=1.0)
    assert np.hypot(np.diff(cosine.vy), np.diff(cosine.vz))[0] < 0.5 * lengths[0]
    z = np.linspace(-1.0, 0.0, 201)
    v = SectionContour(y=1.0 + z, z=z, name="V")  # meets the centre line at 45 deg: a keel corner
    np.testing.assert_array_equal(panel_contour(v, 40, spacing="curvature").vy,
                                  panel_contour(v, 40, spacing="curvature", keel_weight=1.0).vy)
    # finite depth: the deep-water weight far from the bed, the two-sided cosine as the gap closes
    assert keel_cosine_weight(np.inf, 2.0) == KEEL_COSINE_WEIGHT
    assert abs(keel_cosine_weight(20.0, 2.0) - KEEL_COSINE_WEIGHT) < 1e-4
    assert keel_cosine_weight(2.0 + 1e-9, 2.0) == pytest.approx(1.0)
    assert keel_cosine_weight(3.0, 2.0) > keel_cosine_weight(4.0, 2.0) > KEEL_COSINE_WEIGHT
