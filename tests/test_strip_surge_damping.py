"""Surge wave damping by Newman's (1962) 3-D Haskind relation (striptheory.strip.surge).

References used here, all independent of the code under test:

* Capytaine 3.0 (Ancellin and Dias 2019) on a floating box: B_jj and X_j(theta) from the same BEM solve
  must obey ``B_jj = omega^3 / (4 pi rho g^3) int |X_j|^2 d theta`` (exact in linear theory; checks the
  constant of :func:`haskind_damping`).
* the long-wave limit in closed form: ``X1 -> -i (1 + k1) rho g k V cos(theta)`` (Froude-Krylov plus the
  G.I. Taylor term), hence ``B11 -> (1 + k1)^2 rho V^2 omega^7 / (4 g^3)``.
* strip theory's own heave and pitch damping, which for k L >> 1 must follow from its own exciting forces
  through the same 3-D relation (Parseval over the beam-sea lobe turns the 3-D relation into the 2-D
  Haskind relation section by section).
* the stored Capytaine 3.0 results of the Series 60 CB = 0.60 at Fn = 0
  (validation/capytaine/results/series60_cb060.nc) and its zero-frequency double-body solve
  (validation/capytaine/results/series60_double_body.json).

The causal surge added mass A11(omega) (Kramers-Kronig from B11, anchored at A11(0)) is checked against
a closed-form Hilbert pair, by the independent time-domain route (retardation function K11(t) and
Ogilvie's sine transform, written here with plain quadrature), against its low-frequency asymptote, and
against Capytaine (its own causal A11, B11 pair and our A11).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from striptheory.api import build_strip_model, compute_rao, radiation_dataset, resolve_condition
from striptheory.bem3d import double_body_added_mass
from striptheory.errors import InputError
from striptheory.hull import load_hull
from striptheory.loading import Loading
from striptheory.strip.excitation import froude_krylov
from striptheory.strip.restoring import section_hydrostatics
from striptheory.strip.surge import (
    filon_linear_weights,
    froude_krylov_surge,
    haskind_damping,
    kramers_kronig_added_mass,
    surge_exciting_force,
    surge_radiation,
    surge_wave_damping,
    uniform_headings,
)

ROOT = Path(__file__).resolve().parents[1]
S60_REF = ROOT / "validation" / "capytaine" / "results" / "series60_cb060.nc"
S60_DOUBLE_BODY = ROOT / "validation" / "capytaine" / "results" / "series60_double_body.json"
G = 9.81


@pytest.fixture(scope="module")
def s60():
    hull = load_hull(ROOT / "hulls" / "series60_cb060")
    loading = hull.default_loading
    loading = loading if isinstance(loading, Loading) else Loading.from_dict(dict(loading), source="test")
    cond = resolve_condition(hull, loading)
    model = build_strip_model(hull, cond.draught, np.array([0.5, 1.0]), trim=cond.trim)
    # A11(0) as compute_rao takes it by default: the 3-D double-body panel solve (docs/bem3d.md)
    a11 = double_body_added_mass(hull, cond.draught, cond.trim, rho=model.rho).m11
    return hull, model, a11


@pytest.fixture(scope="module")
def s60_pair(s60):
    _, model, a11 = s60
    return surge_radiation(model, a11)


def test_haskind_constant_against_capytaine_box():
    """B_jj of a floating box (2 x 1 x 1 m, open top) from Capytaine's own X_j(theta): 2 % (the mesh
    error: 1.7 % on a 288-panel mesh, 0.9 % on this 800-panel one, i.e. converging to the identity)."""
    cpt = pytest.importorskip("capytaine")
    import logging

    import xarray as xr

    mesh = cpt.mesh_parallelepiped(size=(2.0, 1.0, 1.0), center=(0, 0, -0.5), resolution=(20, 10, 10),
                                   missing_sides={"top"})
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -0.2))
    theta = uniform_headings(24)
    omega = np.array([1.5, 3.0])
    test = xr.Dataset(coords={"omega": omega, "wave_direction": theta,
                              "radiating_dof": ["Surge", "Heave", "Pitch"], "rho": 1025.0, "g": G,
                              "water_depth": np.inf})
    logging.disable(logging.WARNING)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ds = cpt.BEMSolver().fill_dataset(test, body, hydrostatics=False, progress_bar=False)
    finally:
        logging.disable(logging.NOTSET)
    for dof in ("Surge", "Heave", "Pitch"):
        x = ds.excitation_force.sel(influenced_dof=dof).transpose("omega", "wave_direction").values
        b = ds.radiation_damping.sel(radiating_dof=dof, influenced_dof=dof).values
        assert haskind_damping(omega, x, 1025.0, G) == pytest.approx(b, rel=0.02), dof


def test_filon_weights_exact_for_linear_data():
    x = np.array([0.0, 0.3, 1.0, 1.2, 2.5])
    q = 2.0 - 0.7 * x
    for alpha in (0.0, 1e-3, 0.4, 3.0, 40.0):
        w = filon_linear_weights(x, np.array([alpha]))[0]
        if alpha == 0.0:
            exact = np.trapezoid(q, x)
        else:  # int (2 - 0.7 x) exp(i a x) dx in closed form
            def prim(t, a=alpha):
                e = np.exp(1j * a * t)
                return 2.0 * e / (1j * a) - 0.7 * (e * t / (1j * a) + e / a**2)
            exact = prim(x[-1]) - prim(x[0])
        assert np.sum(w * q) == pytest.approx(exact, rel=1e-9, abs=1e-12)


def test_surge_froude_krylov_equals_the_strip_froude_krylov_in_long_waves(s60):
    """The Filon-integrated surge force against excitation.froude_krylov (trapezoidal in x, written
    separately) while k dx << 1; their difference is the trapezoidal error, O((k dx)^2)."""
    _, model, _ = s60
    x_mid = 0.5 * (model.x[0] + model.x[-1])
    betas = np.radians([0.0, 30.0, 75.0, 120.0, 180.0])
    for w in (0.3, 0.8, 1.2):
        f = froude_krylov_surge(model, w, betas)
        ref = np.array([froude_krylov(model, [w], b, x_mid)[0, 0] for b in betas])
        kdx = w**2 / G * np.diff(model.x).max()
        assert np.all(np.abs(f - ref) <= 0.2 * kdx**2 * np.abs(ref).max() + 1e-9)


def test_surge_damping_limits(s60):
    """B11 >= 0; long waves: the closed form (1 + k1)^2 rho V^2 omega^7 / (4 g^3) (to 0.5 %: V here is the
    sum of the section areas, the force uses the panelled contours); short waves -> 0."""
    hull, model, a11 = s60
    lpp = float(hull.lpp)
    vol = section_hydrostatics(model)["volume"]
    k1 = a11 / (model.rho * vol)
    wn = np.array([0.05, 0.1, 0.2, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 9.0, 13.0, 20.0])
    w = wn * np.sqrt(G / lpp)
    b11 = surge_wave_damping(model, w, a11)
    assert np.all(b11 >= 0.0)
    limit = (1 + k1) ** 2 * model.rho * vol**2 * w**7 / (4 * G**3)
    assert b11[:2] == pytest.approx(limit[:2], rel=5e-3)
    assert b11[2] == pytest.approx(limit[2], rel=0.01)
    peak = np.argmax(b11)
    assert 1.0 < wn[peak] < 6.0
    assert b11[-1] < 0.01 * b11[peak] and b11[-2] < 0.03 * b11[peak]
    assert np.all(np.diff(b11[wn >= 9.0]) < 0)


def test_strip_heave_pitch_damping_obey_haskind_for_short_waves(s60):
    """Strip theory B33, B55 against the 3-D Haskind integral of its own X3, X5 at k L = 20-50: 8 %.

    For k L >> 1 the theta integral is dominated by the beam-sea lobe |theta -+ 90 deg| < ~2 pi/(k L);
    there Parseval turns ``int |X(theta)|^2 d theta`` into ``(4 pi / k) int |f(x)|^2 dx``, f the beam-sea
    sectional force, which with the 2-D Haskind relation b = omega |f|^2 / (rho g^2) gives the strip B.
    The neglected terms are of relative order 1/(k L) (ends, the lobe width, the section force varying
    with k sin(theta) inside the lobe), a few per cent at k L = 20: observed 0.97-1.05 on this hull.
    (At k L ~ 2 the ratio is ~0.5-0.8: the 3-D interference that strip theory does not have.)"""
    hull, _, _ = s60
    lpp = float(hull.lpp)
    kl = np.array([20.0, 32.0, 50.0])
    w = np.sqrt(kl / lpp * G)
    theta = uniform_headings(256)
    ds = compute_rao(hull, None, omega=w, wave_direction=theta, forward_speed=[0.0],
                     roll_damping={"ikeda": False}, surge_damping="none").isel(forward_speed=0)
    x = ds.excitation_force.transpose("omega", "wave_direction", "influenced_dof").values
    b = ds.radiation_damping.isel(wave_direction=0).transpose("omega", "influenced_dof", "radiating_dof")
    hk = haskind_damping(w, x, float(ds.rho), float(ds.g))
    for j in (2, 4):
        assert hk[:, j] == pytest.approx(b.values[:, j, j], rel=0.08), j


def test_surge_damping_wiring(s60, s60_pair):
    hull, model, a11 = s60
    sr = s60_pair
    w = np.array([0.6, 1.0, 1.5, 2.0])
    on = compute_rao(hull, None, omega=w, wave_direction=[np.pi], forward_speed=[0.0, 2.0],
                     roll_damping={"ikeda": False})
    off = compute_rao(hull, None, omega=w, wave_direction=[np.pi], forward_speed=[0.0, 2.0],
                      roll_damping={"ikeda": False}, surge_damping="none")
    sel = {"radiating_dof": "Surge", "influenced_dof": "Surge"}
    bs = on.radiation_damping.sel(**sel).values[:, 0]
    as_ = on.added_mass.sel(**sel).values[:, 0]
    assert np.all(off.radiation_damping.sel(**sel).values == 0.0)
    assert np.all(off.added_mass.sel(**sel).values == a11)          # "none": the constant A11(0)
    assert float(off.added_mass_inf.sel(**sel)) == a11
    assert on.attrs["surge_damping"] == "haskind"
    # the zero-speed pair at the effective encounter frequency (U = 0 and U = 2 m/s head seas)
    for iu in (0, 1):
        w_eff = on.omega_effective.values[iu, 0]
        assert bs[iu] == pytest.approx(sr.damping_at(w_eff), rel=1e-9)
        assert as_[iu] == pytest.approx(sr.added_mass_at(w_eff), rel=1e-9)
    assert bs[0] == pytest.approx(surge_wave_damping(model, w, a11), rel=2e-3)  # spline of B11 / w^2
    assert float(on.added_mass_inf.sel(**sel)) == pytest.approx(sr.added_mass_inf, rel=1e-12)
    assert on.attrs["surge_added_mass_inf"] == pytest.approx(sr.added_mass_inf, rel=1e-12)
    # off the surge and pitch rows/columns nothing changes; pitch through the transfer to the
    # reference point (z_R below the waterline): dA55 = z_R^2 dA11, |dA15| = |z_R dA11|
    keep = np.ones((6, 6), bool)
    keep[[0, 4], :] = keep[:, [0, 4]] = False
    assert np.array_equal(on.added_mass.values[..., keep], off.added_mass.values[..., keep])
    z_r = float(on.attrs["reference_point"][2])
    d11 = on.added_mass.values[..., 0, 0] - off.added_mass.values[..., 0, 0]
    d55 = on.added_mass.values[..., 4, 4] - off.added_mass.values[..., 4, 4]
    d15 = on.added_mass.values[..., 0, 4] - off.added_mass.values[..., 0, 4]
    assert d55 == pytest.approx(z_r**2 * d11, rel=1e-9, abs=1e-9 * abs(d55).max())
    assert np.abs(d15) == pytest.approx(np.abs(z_r * d11), rel=1e-9)
    rd = radiation_dataset(hull, omega=w)
    assert rd.radiation_damping.sel(**sel).values == pytest.approx(sr.damping_at(w), rel=1e-9)
    assert rd.added_mass.sel(**sel).values == pytest.approx(sr.added_mass_at(w), rel=1e-9)
    assert float(rd.added_mass_inf.sel(**sel)) == pytest.approx(sr.added_mass_inf, rel=1e-12)
    with pytest.raises(InputError):
        compute_rao(hull, None, omega=w, surge_damping="newman")
    with pytest.raises(InputError):
        radiation_dataset(hull, omega=w, surge_damping=None)


def test_half_heading_rule_equals_full_rule(s60):
    """surge_wave_damping integrates over [0, pi] (port-starboard symmetry); the full periodic rule
    over [0, 2 pi] (haskind_damping, Capytaine-checked above) must give the same B11."""
    _, model, a11 = s60
    w = np.array([0.8, 1.7])
    full = haskind_damping(w, surge_exciting_force(model, w, uniform_headings(128), a11), model.rho, G)
    assert surge_wave_damping(model, w, a11) == pytest.approx(full, rel=1e-10)


def test_kramers_kronig_closed_form():
    """B(nu) = nu^2 / (1 + nu^4). With 1/((1 + nu^4)(nu^2 - w^2)) = [1/(nu^2 - w^2)
    - (nu^2 + w^2)/(1 + nu^4)] / (1 + w^4), PV int_0^inf d nu / (nu^2 - w^2) = 0 and
    int_0^inf nu^2/(1 + nu^4) = int_0^inf 1/(1 + nu^4) = pi / (2 sqrt 2):
    A(w) - A(0) = -w^2 (1 + w^2) / (sqrt(2) (1 + w^4)), A(inf) - A(0) = -1/sqrt(2).
    The grid is non-uniform and does not contain the target frequencies (nor 0); truncation at 80
    costs (2/pi) int_80^inf nu^-4 = 4e-7."""
    nu = np.concatenate([np.geomspace(0.01, 3.0, 150), np.linspace(3.0, 80.0, 800)[1:]])
    b = nu**2 / (1 + nu**4)
    w = np.array([0.05, 0.3, 0.7, 1.0, 1.234, 2.0, 5.0, 20.0])
    a, a_inf = kramers_kronig_added_mass(nu, b, w, 3.0)
    exact = 3.0 - w**2 * (1 + w**2) / (np.sqrt(2) * (1 + w**4))
    assert a == pytest.approx(exact, abs=2e-6)
    assert a_inf == pytest.approx(3.0 - 1 / np.sqrt(2), abs=2e-6)
    # a frequency on a grid node and one beyond the grid (no singularity there)
    a2, _ = kramers_kronig_added_mass(nu, b, np.array([nu[400], 100.0]), 0.0)
    w2 = np.array([nu[400], 100.0])
    assert a2 == pytest.approx(-w2**2 * (1 + w2**2) / (np.sqrt(2) * (1 + w2**4)), abs=2e-6)
    with pytest.raises(InputError):
        kramers_kronig_added_mass(nu[::-1], b, w, 0.0)
    with pytest.raises(InputError):
        kramers_kronig_added_mass(nu, b, np.array([0.0]), 0.0)


def test_surge_pair_obeys_ogilvie_in_the_time_domain(s60_pair):
    """Independent route: K11(t) = (2/pi) int B11 cos(w t) dw by Simpson's rule on a fine grid, then
    Ogilvie's A11(w) = A11(inf) - (1/w) int_0^T K11 sin(w t) dt: equal to the Kramers-Kronig A11 to 1 %
    of max |A11| for w = 0.3-3 rad/s (the band of B11)."""
    from scipy.integrate import simpson

    sr = s60_pair
    nu = np.linspace(0.0, 12.0, 6001)        # B11 < 1e-3 of its peak beyond 12 rad/s
    b = np.concatenate([[0.0], sr.damping_at(nu[1:])])
    t = np.linspace(0.0, 80.0, 4001)
    k = np.array([(2 / np.pi) * simpson(b * np.cos(nu * tt), x=nu) for tt in t])
    assert np.max(np.abs(k[-200:])) < 1e-3 * np.max(np.abs(k))           # K has decayed by T
    w = np.linspace(0.3, 3.0, 28)
    a_og = sr.added_mass_inf - np.array([simpson(k * np.sin(ww * t), x=t) for ww in w]) / w
    a_kk = sr.added_mass_at(w)
    assert np.max(np.abs(a_og - a_kk)) < 0.01 * np.max(np.abs(a_kk))


def test_surge_added_mass_low_frequency_limit(s60_pair):
    """A11 -> A11(0) as w -> 0, like A11(0) + (2/pi) w^2 int B11 / nu^4 d nu (the w^2 term of the
    Kramers-Kronig integrand expanded in w; the integral by scipy quad on the damping)."""
    from scipy.integrate import quad

    sr = s60_pair
    c2, _ = quad(lambda v: sr.damping_at(np.array([v]))[0] / v**4, 1e-3, sr.nu[-1], limit=400)
    w = np.array([0.003, 0.01, 0.02])
    a = sr.added_mass_at(w)
    # the increment itself, to 2 % (the next term, (2/pi) w^4 int B11/nu^6, is ~1 % of it at 0.02)
    assert a - sr.added_mass_zero == pytest.approx((2 / np.pi) * w**2 * c2, rel=0.02)
    assert np.all(np.diff(a) > 0)                                        # rises from A11(0)
    assert sr.added_mass_zero < sr.added_mass_at(np.array([1e-4]))[0] < sr.added_mass_zero * (1 + 1e-6)
    # A11(inf) = A11(0) - (2/pi) int B11 / nu^2 (quad on the damping), and > 0 for the Series 60
    c0, _ = quad(lambda v: sr.damping_at(np.array([v]))[0] / v**2, 1e-3, sr.nu[-1], limit=400)
    assert sr.added_mass_inf == pytest.approx(sr.added_mass_zero - (2 / np.pi) * c0, rel=1e-4)
    assert sr.added_mass_inf > 0.0


def _capytaine_surge():
    from striptheory.dataset import read_netcdf

    ref = read_netcdf(S60_REF)
    sel = {"radiating_dof": "Surge", "influenced_dof": "Surge"}
    return (ref, ref.omega.values, ref.added_mass.sel(**sel).values,
            ref.radiation_damping.sel(**sel).values)


def test_kramers_kronig_reproduces_capytaine_added_mass():
    """Capytaine's own 3-D pair: its B11(omega) through kramers_kronig_added_mass, anchored at its
    zero-frequency double-body A11(0) = 2608 kg, gives its A11(omega) to 1 % for omega <= 1.25 rad/s
    (observed 0.2 %). B11 is continued below the first sample like omega^7 and above the last
    (2.84 rad/s, not yet decayed) like omega^-2; the tail decides the last ~1 %: truncating it instead
    gives 1.3 %, omega^-6 0.7 %."""
    if not (S60_REF.is_file() and S60_DOUBLE_BODY.is_file()):
        pytest.skip("no stored Capytaine results for the Series 60")
    import json

    _, w, a_ref, b_ref = _capytaine_surge()
    a0 = json.loads(S60_DOUBLE_BODY.read_text())["cases"]["series60"]["r1"]["added_mass"][0][0]
    low = np.linspace(0.0, w[0], 12)[1:-1]
    high = w[-1] * 1.04 ** np.arange(1, 400)
    nu = np.concatenate([low, w, high])
    b = np.concatenate([b_ref[0] * (low / w[0]) ** 7, b_ref, b_ref[-1] * (w[-1] / high) ** 2])
    a, _ = kramers_kronig_added_mass(nu, b, w, a0)
    sel = w <= 1.25
    assert a[sel] == pytest.approx(a_ref[sel], rel=0.01)


def test_series60_causal_surge_added_mass_against_capytaine(s60_pair):
    """Series 60, Fn = 0: our causal A11(omega) against Capytaine 3.0.

    The pair is anchored at the 3-D double-body panel A11(0) = 2594 kg (Capytaine's double body: 2608 kg;
    Lamb's spheroid, the former anchor, 2131 kg gave -16.5 % to 0 % here).

    * lambda/L >= 5 (omega <= 0.70), where A11 is close to its anchor: within 6 % (observed +0.7 % to
      +5.3 %).
    * lambda/L >= 2.5 (omega <= 0.98): within 20 % (observed +0.7 % to +13.8 %). The growing excess is
      the rise above A11(0) (ours 120-1350 kg, Capytaine 90-860 kg), larger because our B11 is 10-60 %
      larger in the band that feeds it (the strip surge force knows no 3-D diffraction).
    * the maximum of A11: at a frequency within 6 % of Capytaine's (observed 1.120 vs 1.072 rad/s) and
      within 20 % in value (observed 4134 vs 3506 kg, +18 %: the same B11 excess; with the Lamb anchor
      the two errors cancelled to +4 %).
    * lambda/L < 0.8: ours falls below Capytaine's and turns slightly negative (down to about -560 kg,
      0.8 % of the ship's mass): the causal image of our B11 peak, 1.6 times Capytaine's near
      lambda/L = 0.9. Asserted as a bound, not as agreement: A11 ours < A11 Capytaine there and
      > -0.02 of the displaced mass."""
    if not S60_REF.is_file():
        pytest.skip("no stored Capytaine result for the Series 60")
    ref, w, a_ref, _ = _capytaine_surge()
    ours = s60_pair.added_mass_at(w)
    lam = 2 * np.pi * G / w**2 / float(ref.attrs["length"])
    assert np.all(np.abs(ours[lam >= 5.0] / a_ref[lam >= 5.0] - 1) < 0.06)
    long = lam >= 2.5
    assert np.all(np.abs(ours[long] / a_ref[long] - 1) < 0.20)
    assert w[np.argmax(ours)] == pytest.approx(w[np.argmax(a_ref)], rel=0.06)
    assert ours.max() == pytest.approx(a_ref.max(), rel=0.20)
    short = lam < 0.8
    assert np.all(ours[short] < a_ref[short])
    assert np.all(ours > -0.02 * float(ref.attrs["rho"]) * float(ref.attrs["disp_volume"]))


def test_series60_surge_damping_against_capytaine(s60):
    """Series 60 CB = 0.60, Fn = 0: B11 against Capytaine 3.0 (stored results).

    lambda/L >= 3: within 25 % (both exciting forces are Froude-Krylov dominated and the Taylor term is
    the long-wave limit; observed 0-20 %). All lambda/L 0.3-20: ratio 0.75-1.9 (observed 0.84-1.73). The
    excess at lambda/L ~ 1 is that of the strip surge exciting force (FK + Taylor) over Capytaine's in
    head seas, squared: checked by asserting that B11 ours / B11 Capytaine is within 15 % of
    |X1 ours / X1 Capytaine|^2 at 180 deg where lambda/L >= 0.8 (head seas dominate the theta integral
    for surge; observed 6 %)."""
    if not S60_REF.is_file():
        pytest.skip("no stored Capytaine result for the Series 60")
    from striptheory.dataset import read_netcdf

    hull, _, _ = s60
    ref = read_netcdf(S60_REF)
    w = ref.omega.values
    rc = np.asarray(ref.attrs["rotation_center"], float)
    ds = compute_rao(hull, None, omega=w, wave_direction=[np.pi], forward_speed=[0.0],
                     roll_damping={"ikeda": False}, reference_point=list(rc),
                     draught=float(ref.draught)).isel(forward_speed=0, wave_direction=0)
    ours = ds.radiation_damping.sel(radiating_dof="Surge", influenced_dof="Surge").values
    theirs = ref.radiation_damping.sel(radiating_dof="Surge", influenced_dof="Surge").values
    ratio = ours / theirs
    lam = 2 * np.pi * G / w**2 / float(hull.lpp)
    assert np.all(np.abs(ratio[lam >= 3.0] - 1.0) < 0.25)
    assert np.all((ratio > 0.75) & (ratio < 1.9))
    x_ours = np.abs(ds.excitation_force.sel(influenced_dof="Surge").values)
    head = int(np.argmin(np.abs(ref.wave_direction.values - np.pi)))
    x_ref = np.abs(ref.excitation_force.sel(influenced_dof="Surge").isel(wave_direction=head).values)
    sel = lam >= 0.8
    assert ratio[sel] == pytest.approx((x_ours[sel] / x_ref[sel]) ** 2, rel=0.15)


def test_negative_surge_added_mass_at_infinity_is_warned():
    """A11(inf) is the kinetic energy of the surge flow with phi = 0 on the free surface, so it is >= 0
    for any body. For a long box barge (blunt ends) Lamb's slender spheroid (surge_zero_frequency="lamb")
    gives A11(0) = 13.8 t, far below the 3-D double body (the panel solve gives 63.7 t, mesh-converging
    towards ~58-60 t: the end faces carry it), and the pair gives A11(inf) = -25 t < 0: the user is
    warned, and the value is still reported as computed. With the default panel A11(0) the same barge
    has A11(inf) = +24 t and no warning, as has the Series 60 (A11(inf) > 0 with either anchor)."""
    loading = {"mass": "displacement", "cog": [200.0, 0.0, 2.0], "radii_of_gyration": [3.5, 100.0, 100.0]}
    barge = load_hull("barge:L=400,B=10,T=2")
    kw = {"omega": [0.5, 1.0], "wave_direction": [np.pi], "forward_speed": [0.0],
          "roll_damping": {"ikeda": False}}
    with pytest.warns(UserWarning, match=r"A11\(inf\) = .* < 0"):
        ds = compute_rao(barge, loading, surge_zero_frequency="lamb", **kw)
    assert ds.attrs["surge_added_mass_inf"] < 0
    assert ds.attrs["surge_added_mass_method"].startswith("lamb")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        panel = compute_rao(barge, loading, **kw)
        s60 = compute_rao(load_hull(ROOT / "hulls" / "series60_cb060"), None, **kw)
    assert panel.attrs["surge_added_mass_method"].startswith("panel")
    assert panel.attrs["surge_added_mass"] > 3.0 * ds.attrs["surge_added_mass"]
    assert panel.attrs["surge_added_mass_inf"] > 0
    assert s60.attrs["surge_added_mass_inf"] > 0
    with pytest.raises(InputError):
        compute_rao(barge, loading, surge_zero_frequency="spheroid", **kw)


def test_haskind_surge_pair_needs_a_positive_zero_frequency_added_mass(s60):
    from striptheory.strip.assembly import strip_coefficients

    _, model, a11 = s60
    ref = np.array([12.0, 0.0, 0.0])
    with pytest.raises(InputError, match=r"A11\(0\) > 0"):
        strip_coefficients(model, [1.0], [np.pi], [0.0], ref)
    kw = dict(surge_added_mass=a11)
    none = strip_coefficients(model, [1.0], [np.pi], [0.0], ref, surge_damping="none", **kw)
    haskind = strip_coefficients(model, [1.0], [np.pi], [0.0], ref, **kw)
    assert none.radiation_damping[0, 0, 0, 0, 0] == 0.0
    assert none.added_mass[0, 0, 0, 0, 0] == pytest.approx(a11)
    assert haskind.radiation_damping[0, 0, 0, 0, 0] > 0.0


def test_surge_pair_memo_is_keyed_on_the_geometry_and_a11(s60):
    """The surge pair kept in the Hull memo: the same object for the same model and A11(0); a new one,
    equal to a fresh surge_radiation, for another A11(0) or another panel geometry (the key is the
    content of what the pair reads, not the object); its arrays are read-only."""
    import dataclasses

    from striptheory.api import _surge_pair

    hull, model, a11 = s60
    first = _surge_pair(hull, model, a11, "haskind")
    assert _surge_pair(hull, model, a11, "haskind") is first
    assert not first.damping.flags.writeable
    other = _surge_pair(hull, model, 0.8 * a11, "haskind")
    assert other is not first
    fresh = surge_radiation(model, 0.8 * a11)
    assert other.added_mass_inf == fresh.added_mass_inf
    assert np.array_equal(other.damping, fresh.damping)
    deeper = dataclasses.replace(model, panel_z=model.panel_z * 1.05)
    moved = _surge_pair(hull, deeper, a11, "haskind")
    assert moved is not first
    assert np.array_equal(moved.damping, surge_radiation(deeper, a11).damping)
    assert not np.array_equal(moved.damping, first.damping)


def test_surge_kernel_without_mirror_panels_equals_the_folded_one(s60):
    """The compiled surge Froude-Krylov sums over every panel (the entry point for sections that are not
    symmetric about y = 0: complex station sums) equal the folded ones of the symmetric model (cos sums
    doubled on the port half) to round-off, for headings with and without a shared sin b."""
    from striptheory.strip import surge

    _, model, _ = s60
    omega = np.array([0.4, 1.1, 2.5])
    betas = np.radians([0.0, 30.0, 90.0, 150.0, 200.0])
    folded_panels = surge._surge_panels(model)
    assert folded_panels[-1]  # the Series 60 panels are mirror pairs: the folded kernel is the default
    x = folded_panels[0]
    lnz = np.ascontiguousarray(model.panel_length * model.panel_normal[:, :, 1])
    full_panels = (x, lnz, np.ascontiguousarray(model.panel_y), np.ascontiguousarray(model.panel_z), False)
    folded = surge._fk_surge(folded_panels, model, omega, betas)
    full = surge._fk_surge(full_panels, model, omega, betas)
    assert np.max(np.abs(full - folded)) <= 1e-12 * np.max(np.abs(folded))
