"""Equations of motion: natural periods vs a hand calculation, point motions, roll-damping linearisation."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from scipy.integrate import quad
from strip_helpers import AnalyticHull, analytic_solver

from striptheory.api import compute_rao, natural_periods
from striptheory.conventions import NU_SEA_WATER
from striptheory.motions import point_motions, relative_vertical_motion
from striptheory.strip.roll_damping import ikeda_roll_damping

RHO, G = 1025.0, 9.81


def _rao(hull, omega, beta_deg, roll_damping=None, speeds=(0.0,)):
    return compute_rao(hull, None, omega=omega, wave_direction=np.radians(beta_deg),
                       forward_speed=list(speeds),
                       section_solver=analytic_solver, roll_damping=roll_damping or {"ikeda": False})


def _hand_period(mass, stiffness, added_mass_of_w):
    """T = 2 pi sqrt((m + A(w)) / C), iterated on w (plain fixed point, as by hand)."""
    w = np.sqrt(stiffness / mass)
    for _ in range(200):
        w_new = np.sqrt(stiffness / (mass + added_mass_of_w(w)))
        if abs(w_new - w) < 1e-9 * w:
            break
        w = w_new
    return 2 * np.pi / w_new


def test_heave_and_pitch_natural_periods_match_a_hand_calculation():
    hull = AnalyticHull(n_stations=41)
    ds = _rao(hull, np.linspace(0.3, 2.0, 60), [180.0])
    t_nat = natural_periods(ds)
    L, T = hull.lpp, hull.design_draught  # noqa: N806
    hb = hull.half_breadth
    x_g = L / 2

    def integral(f):
        return quad(f, 0.0, L, points=[0.1 * L, 0.9 * L], limit=200)[0]

    vol = integral(lambda x: 2 * hb(x) * T)
    mass = RHO * vol
    # sectional added mass of the test sections: a33 = rho A (0.7 + 0.8 exp(-w^2 hb / g))
    def a33(x, w):
        return RHO * 2 * hb(x) * T * (0.7 + 0.8 * np.exp(-w**2 * hb(x) / G))

    c33 = RHO * G * integral(lambda x: 2 * hb(x))
    t_heave = _hand_period(mass, c33, lambda w: integral(lambda x: a33(x, w)))
    # pitch about G: C55 = rho g int x'^2 b dx + rho g V (zB - zG), I55 = m kyy^2, A55 = int x'^2 a33 dx
    z_b, z_g = -T / 2, hull.default_loading["cog"][2] - T
    c55 = RHO * G * integral(lambda x: (x - x_g) ** 2 * 2 * hb(x)) + RHO * G * vol * (z_b - z_g)
    i55 = mass * hull.default_loading["radii_of_gyration"][1] ** 2
    t_pitch = _hand_period(i55, c55, lambda w: integral(lambda x: (x - x_g) ** 2 * a33(x, w)))
    assert t_nat["Heave"] == pytest.approx(t_heave, rel=5e-3)
    assert t_nat["Pitch"] == pytest.approx(t_pitch, rel=5e-3)


def test_point_motions_are_rigid_body_motions():
    hull = AnalyticHull()
    ds = _rao(hull, np.array([0.4, 0.7]), [150.0], speeds=[3.0])
    rao = ds.RAO.values[0, 0]  # (omega, 6)
    ref = np.asarray(ds.attrs["reference_point"])
    pts = ref + np.array([[0.0, 0.0, 0.0], [30.0, 0.0, 0.0], [0.0, 5.0, 2.0]])
    we = ds.encounter_omega.values[0, 0]
    m = point_motions(rao, we, pts, ref)
    s = m["displacement"]
    assert np.allclose(s[:, 0], rao[:, :3])
    assert np.allclose(s[:, 1, 2], rao[:, 2] - 30.0 * rao[:, 4])                 # heave - x pitch
    assert np.allclose(s[:, 2, 1], rao[:, 1] - 2.0 * rao[:, 3])                  # sway - z roll
    assert np.allclose(s[:, 2, 2], rao[:, 2] + 5.0 * rao[:, 3])                  # heave + y roll
    assert np.allclose(m["acceleration"], -(we[:, None, None] ** 2) * s)
    assert np.allclose(m["velocity"], -1j * we[:, None, None] * s)


@pytest.mark.parametrize("speed", [0.0, 3.0])
def test_motions_do_not_depend_on_the_reference_point(speed):
    # the same ship solved about a reference point 1.5 m to port and 4 m forward of the CG: rotations
    # are the same, translations follow rigid-body kinematics xi_P = xi_G + theta x (P - G); a
    # symmetric ship in head seas has no sway, roll or yaw about any point. (A yaw moment counted the
    # y_ref F1 lever twice here before.)
    hull = AnalyticHull()
    w = np.array([0.4, 0.7, 1.0])
    kw = dict(omega=w, wave_direction=np.radians([180.0, 150.0]), forward_speed=[speed],
              section_solver=analytic_solver, roll_damping={"ikeda": False})
    at_g = compute_rao(hull, None, **kw)
    g = np.asarray(at_g.attrs["reference_point"], dtype=float)
    r = np.array([4.0, 1.5, 0.0])
    at_p = compute_rao(hull, None, reference_point=g + r, **kw)
    # phases refer to the incident wave crest at the reference point's (x, y) (attribute
    # phase_reference): per unit wave at P the motion is the one per unit wave at G times
    # exp(-i k d.r), d = (cos beta, sin beta)
    beta = np.radians([180.0, 150.0])[:, None, None]
    k = (w**2 / G)[None, :, None]
    shift = np.exp(1j * k * (r[0] * np.cos(beta) + r[1] * np.sin(beta)))
    x_g = at_g.RAO.values[0]  # (beta, omega, 6)
    x_p = at_p.RAO.values[0] * shift
    scale = np.abs(x_g).max()
    np.testing.assert_allclose(x_p[..., 3:], x_g[..., 3:], atol=1e-9 * scale)
    expect = x_g[..., :3] + np.cross(x_g[..., 3:], r)
    np.testing.assert_allclose(x_p[..., :3], expect, atol=1e-9 * scale)
    assert np.abs(x_p[0, :, [1, 3, 5]]).max() < 1e-9 * scale  # head seas: no lateral motion


def test_relative_motion_vanishes_in_long_waves_and_is_the_wave_for_a_fixed_point():
    hull = AnalyticHull()
    ds = _rao(hull, np.array([0.03, 2.5]), [180.0])
    rao = ds.RAO.values[0, 0]
    ref = np.asarray(ds.attrs["reference_point"])
    pts = ref + np.array([[0.0, 0.0, 0.0], [40.0, 0.0, 0.0]])
    rel = relative_vertical_motion(rao, ds.omega.values, np.pi, pts, ref)
    assert np.all(np.abs(rel[0]) < 0.02)                        # follows long waves
    k = ds.wavenumber.values[1]
    assert rel[1, 1] == pytest.approx(np.exp(-1j * k * 40.0), abs=0.03)  # short waves: the ship is still


def test_quadratic_roll_damping_is_equivalent_linearised_at_the_wave_amplitude():
    hull = AnalyticHull()
    w = np.linspace(0.5, 1.3, 9)
    b2 = 5e9
    opts = {"ikeda": False, "quadratic": b2, "wave_amplitude": 1.5}
    ds = _rao(hull, w, [90.0], roll_damping=opts)
    roll = np.abs(ds.RAO.sel(influenced_dof="Roll").values[0, 0])
    b44 = ds.roll_damping_viscous.values[0, 0]
    we = np.abs(ds.encounter_omega.values[0, 0])
    # the fixed point: B44 = 8/(3 pi) w phi_a B2 with phi_a = |RAO| zeta_a
    assert b44 == pytest.approx(8 / (3 * np.pi) * we * roll * 1.5 * b2, rel=2e-3)
    # and the RAO is the plain solution of the 6x6 system with that B44 (Capytaine's RAO, as a check of the
    # rank-one updates used in the iteration)
    cpt_rao = pytest.importorskip("capytaine.post_pro").rao
    diss = np.zeros((6, 6))
    diss[3, 3] = 1.0
    dissipation = ds.roll_damping_viscous * xr.DataArray(diss, dims=("influenced_dof", "radiating_dof"))
    full = cpt_rao(ds, dissipation=dissipation).transpose(*ds.RAO.dims[:3], "radiating_dof")
    assert np.allclose(full.values, ds.RAO.values, rtol=1e-9, atol=1e-12)
    # more wave, more damping, smaller roll RAO at resonance (the non-linearity)
    ds2 = _rao(hull, w, [90.0], roll_damping={**opts, "wave_amplitude": 4.0})
    roll2 = np.abs(ds2.RAO.sel(influenced_dof="Roll").values[0, 0])
    assert roll2.max() < roll.max()
    # and no viscous damping at all gives the largest peak
    ds0 = _rao(hull, w, [90.0])
    assert np.abs(ds0.RAO.sel(influenced_dof="Roll").values).max() > roll.max()


def test_ikeda_damping_reduces_the_roll_peak():
    hull = AnalyticHull()
    w = np.linspace(0.6, 1.2, 13)
    zeta_a = 2.0
    with_ikeda = _rao(hull, w, [90.0], roll_damping={"ikeda": True, "wave_amplitude": zeta_a})
    without = _rao(hull, w, [90.0])
    assert with_ikeda.attrs["roll_damping_model"] == "ikeda"
    assert np.all(with_ikeda.roll_damping_viscous.values > 0)
    peak_i = np.abs(with_ikeda.RAO.sel(influenced_dof="Roll")).max()
    peak_0 = np.abs(without.RAO.sel(influenced_dof="Roll")).max()
    assert peak_i < peak_0
    # the fixed point of the equivalent linearisation: B44 = Ikeda's B44 (called here with the hull's own
    # sections, G and form coefficients) at the roll amplitude phi_a = |RAO| zeta_a of the solution itself.
    # The dataset interpolates Ikeda's components linearly on a geometric amplitude grid (step 10^0.1) and
    # stops the iteration at a 1e-4 change of |RAO|: 3e-3 (a factor 2 in phi_a changes the eddy part, 99 %
    # of the total here, by a factor 2).
    roll = np.abs(with_ikeda.RAO.sel(influenced_dof="Roll").values[0, 0])
    b44 = with_ikeda.roll_damping_viscous.values[0, 0]
    draught = with_ikeda.attrs["draught"]
    hs = hull.hydrostatics(draught)
    secs = hull.underwater_sections(draught)
    kw = dict(forward_speed=0.0, zg=hull.default_loading["cog"][2] - draught, lpp=hull.lpp,
              beam=2 * max(c.half_breadth for _, c in secs), draught=draught, block_coefficient=hs.cb,
              midship_coefficient=hs.cm, rho=hull.rho, nu=NU_SEA_WATER)
    ikeda = ikeda_roll_damping(secs, omega=w, roll_amplitude=roll * zeta_a, **kw)
    i_res = int(np.argmax(roll))
    assert 0 < i_res < w.size - 1  # the resonance is inside the range
    assert b44[i_res] == pytest.approx(ikeda.total[i_res], rel=3e-3)
    np.testing.assert_allclose(b44, ikeda.total, rtol=3e-3)
    # the RAO really is linearised at zeta_a (not at a unit wave): B44 at phi_a = |RAO| differs
    once = ikeda_roll_damping(secs, omega=w[i_res], roll_amplitude=roll[i_res], **kw)
    assert float(np.squeeze(once.total)) < 0.7 * b44[i_res]


def test_motions_at_points_dataset_matches_the_kernels():
    from striptheory.api import motions_at_points

    hull = AnalyticHull()
    ds = _rao(hull, np.array([0.4, 0.9]), [150.0, 90.0], speeds=[0.0, 3.0])
    ref = np.asarray(ds.attrs["reference_point"])
    pts = ref + np.array([[20.0, 3.0, 4.0], [-30.0, 0.0, 0.0]])
    out = motions_at_points(ds, pts)
    rao = ds.RAO.values
    s = out.displacement.values
    assert s.shape == (2, 2, 2, 2, 3)
    assert np.allclose(s[..., 1, 2], rao[..., 2] + 30.0 * rao[..., 4])
    assert np.allclose(out.acceleration.values, -(ds.encounter_omega.values[..., None, None] ** 2) * s)
    k = ds.wavenumber.values
    eta = np.exp(1j * k[None, None, :] * (-30.0) * np.cos(ds.wave_direction.values)[None, :, None])
    assert np.allclose(out.relative_motion.values[..., 1], eta - s[..., 1, 2])


def test_an_unstable_loading_is_warned_with_its_gm():
    # box sections of half-breadth b(x) and draught T: KB = T/2, BMt = int (2/3) b^3 dx / int 2 b T dx
    import re
    import warnings

    hull = AnalyticHull()
    t = hull.design_draught
    b_int = quad(lambda x: hull.half_breadth(x) ** 3, 0.0, hull.lpp, limit=200)[0]
    v = quad(lambda x: 2.0 * hull.half_breadth(x) * t, 0.0, hull.lpp, limit=200)[0]
    kg = 12.0
    gm = t / 2 + (2.0 / 3.0) * b_int / v - kg
    assert gm < 0
    loading = dict(hull.default_loading, cog=[hull.lpp / 2, 0.0, kg])
    kw = dict(omega=np.array([0.5]), wave_direction=[np.pi / 2], forward_speed=[0.0],
              section_solver=analytic_solver, roll_damping={"ikeda": False})
    with pytest.warns(UserWarning, match="not stable in roll") as rec:
        compute_rao(hull, loading, **kw)
    found = float(re.search(r"GMt = (-?[\d.e+-]+) m", str(rec[0].message)).group(1))
    assert found == pytest.approx(gm, rel=0.02)
    # GMt is the ship's, not that of the reference point: a point off the centre plane (whose C44
    # holds rho g Awp y_R^2) and off G gives the same value
    with pytest.warns(UserWarning, match="not stable in roll") as rec:
        compute_rao(hull, loading, reference_point=[hull.lpp / 3, 2.0, -1.0], **kw)
    off = float(re.search(r"GMt = (-?[\d.e+-]+) m", str(rec[0].message)).group(1))
    assert off == pytest.approx(found, rel=1e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", UserWarning)
        compute_rao(hull, None, **kw)  # the default loading is stable: no warning


def test_a_loading_unstable_in_pitch_is_warned_with_its_gml():
    # box sections: GMl = KB + IL / V - KG with IL about the centre of flotation (the heave-pitch
    # stiffness C33 C55 - C35^2 > 0 iff GMl > 0); a G above the longitudinal metacentre, possible inside
    # a short deep hull (a buoy: L = 10 m, T = 6 m, depth 15 m), is warned, with the hull's GMl, from
    # any reference point
    import re

    hull = AnalyticHull(lpp=10.0, beam=8.0, draught=6.0)
    t = hull.design_draught
    area = quad(lambda x: 2.0 * hull.half_breadth(x), 0.0, hull.lpp, limit=200)[0]
    x_f = quad(lambda x: 2.0 * x * hull.half_breadth(x), 0.0, hull.lpp, limit=200)[0] / area
    i_l = quad(lambda x: 2.0 * (x - x_f) ** 2 * hull.half_breadth(x), 0.0, hull.lpp, limit=200)[0]
    kg = t / 2 + i_l / (area * t) + 5.0
    gml = t / 2 + i_l / (area * t) - kg
    loading = dict(hull.default_loading, cog=[hull.default_loading["cog"][0], 0.0, kg])
    kw = dict(omega=np.array([0.5]), wave_direction=[np.pi], forward_speed=[0.0],
              section_solver=analytic_solver, roll_damping={"ikeda": False})
    for ref in (None, [hull.lpp / 3, 0.0, -1.0]):
        with pytest.warns(UserWarning) as rec:
            compute_rao(hull, loading, reference_point=ref, **kw)
        pitch = [str(r.message) for r in rec if "not stable in pitch" in str(r.message)]
        assert len(pitch) == 1
        assert float(re.search(r"GMl = (-?[\d.e+-]+) m", pitch[0]).group(1)) == pytest.approx(gml, abs=0.1)


def test_a_planing_speed_is_warned():
    # Fn = U / sqrt(g L): 40 m/s on the 100 m hull is Fn 1.28, far beyond displacement speeds
    hull = AnalyticHull()
    with pytest.warns(UserWarning, match=r"Froude number 1\.3"):
        _rao(hull, np.array([0.5]), [180.0], speeds=[40.0])


def test_natural_periods_do_not_depend_on_the_reference_point():
    # M and A are moved to the CG before w^2 = C / (M + A): a dataset about a point below and aft of
    # the CG gives the same uncoupled periods (the mass here is the displacement of the same sections,
    # so the restoring is in exact equilibrium and C44, C55 are independent of the point too)
    hull = AnalyticHull()
    w = np.linspace(0.2, 1.6, 30)
    kw = dict(omega=w, wave_direction=[np.pi / 2], forward_speed=[0.0], section_solver=analytic_solver,
              roll_damping={"ikeda": False})
    at_g = compute_rao(hull, None, **kw)
    g = np.asarray(at_g.attrs["reference_point"], dtype=float)
    at_p = compute_rao(hull, None, reference_point=g + np.array([-20.0, 0.0, -4.0]), **kw)
    t_g, t_p = natural_periods(at_g), natural_periods(at_p)
    for name in ("Heave", "Roll", "Pitch"):
        assert t_p[name] == pytest.approx(t_g[name], rel=1e-6), name
