"""Tests of Ikeda's viscous roll damping (striptheory.strip.roll_damping).

References used here, written separately in this file:
* Kato's friction formula (Kato 1958, as quoted by Himeno 1981, Univ. Michigan NAME report 239, and
  by the ITTC procedure 7.5-02-07-04.5) for a semicircular cylinder, where S and r_f are exact.
* Ikeda's simplified regression method: Kawahara, Maekawa & Ikeda (2009), "A simple prediction formula
  of roll damping of conventional cargo ships on the basis of Ikeda's method and its limitation"
  (STAB 2009; J. Shipping and Ocean Engineering 2, 2012), transcribed from the authors' Fortran program
  ``Roll_Damping.for`` (Ikeda, Kawahara, Maekawa, Osaka Prefecture University, 2009-07-08). Its
  regressions were fitted to Ikeda's component method on systematically varied cargo-ship hulls, so the
  two methods should agree for a Series-60-like hull inside its range (B/d 2.5-4.5, Cb 0.5-0.85,
  Cm 0.9-0.99, OG/d -1.5..0.2, omega_hat < 1).
* Physical identities: quadratic scaling, linearity of lift in U, speed reduction of eddy damping, the
  energy balance behind the equivalent-linear damping, the near-zero eddy damping of a circle.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour
from striptheory.strip.roll_damping import BilgeKeels, equivalent_linear, ikeda_roll_damping

REPO = Path(__file__).resolve().parents[1]
RHO, NU, G = 1025.0, 1.1883e-6, 9.81

# Series 60 CB = 0.60 (hulls/series60_cb060/README.md): design draught and main particulars
S60_T, S60_L, S60_B, S60_CB, S60_CM = 1.356822, 25.5, 3.392055, 0.59342, 0.97455
# S-175 (hulls/s175/README.md): a bulbous bow, a stern skeg and a transom-like counter
S175_T, S175_L, S175_B, S175_CB, S175_CM = 9.5, 175.0, 25.4, 0.569, 0.97


def hull_sections(folder, draught):
    """Underwater port half-contours of hulls/<folder>/sections.csv (z above baseline) at ``draught``."""
    rows: dict[str, list] = {}
    with open(REPO / "hulls" / folder / "sections.csv", newline="") as fh:
        for r in csv.DictReader(fh):
            rows.setdefault(r["station"], []).append((float(r["x_m"]), float(r["y_m"]), float(r["z_m"])))
    out = []
    for name, pts in rows.items():
        a = np.array(pts)
        y, z = a[:, 1], a[:, 2] - draught
        if z[0] >= 0.0:
            continue
        j = int(np.argmax(z >= 0.0))
        t = -z[j - 1] / (z[j] - z[j - 1])
        yw = y[j - 1] + t * (y[j] - y[j - 1])
        contour = SectionContour(np.append(y[:j], yw), np.append(z[:j], 0.0), name=f"station {name}")
        out.append((a[0, 0], contour))
    return out


SECTIONS = hull_sections("series60_cb060", S60_T)


def s60(omega, phi, *, u=0.0, zg=0.0, bilge_keels=None):
    return ikeda_roll_damping(
        SECTIONS, omega=omega, roll_amplitude=phi, forward_speed=u, zg=zg, lpp=S60_L, beam=S60_B,
        draught=S60_T, block_coefficient=S60_CB, midship_coefficient=S60_CM, rho=RHO, nu=NU,
        bilge_keels=bilge_keels,
    )


def semicircle_hull(radius, length, n_sections=5, n_points=400):
    th = np.linspace(0.0, 0.5 * np.pi, n_points)
    c = SectionContour(radius * np.sin(th), -radius * np.cos(th), name="semicircle")
    return [(x, c) for x in np.linspace(0.0, length, n_sections)]


def box_hull(half_breadth, draught, length, n_sections=5):
    c = SectionContour(np.array([0.0, half_breadth, half_breadth]), np.array([-draught, -draught, 0.0]),
                       name="box")
    return [(x, c) for x in np.linspace(0.0, length, n_sections)]


# --------------------------------------------------------------------------------------------------
# Friction: Kato's formula on a semicircular cylinder (S = pi R L and r_f = R exactly, G at the centre)

def kato_reference(area, r_f, omega, phi, nu, rho):
    period = 2 * np.pi / omega
    rn = 3.22 * r_f**2 * phi**2 / (period * nu)
    cf = 1.328 / np.sqrt(rn) + 0.014 * rn ** (-0.114)
    return 4.0 / (3.0 * np.pi) * rho * area * r_f**3 * phi * omega * cf


def test_friction_matches_kato_on_semicircular_cylinder():
    radius, length = 2.0, 40.0
    omega = np.array([0.3, 0.6, 1.2])
    phi = np.deg2rad(8.0)
    kw = dict(omega=omega, roll_amplitude=phi, zg=0.0, lpp=length, beam=2 * radius, draught=radius,
              block_coefficient=np.pi / 4, midship_coefficient=np.pi / 4, rho=RHO, nu=NU)
    r0 = ikeda_roll_damping(semicircle_hull(radius, length), forward_speed=0.0, **kw)
    ref = kato_reference(np.pi * radius * length, radius, omega, phi, NU, RHO)
    np.testing.assert_allclose(r0.friction, ref, rtol=1e-4)
    # Ikeda's forward-speed correction of friction: 1 + 4.1 U / (omega L)
    u = 3.0
    r1 = ikeda_roll_damping(semicircle_hull(radius, length), forward_speed=u, **kw)
    np.testing.assert_allclose(r1.friction / r0.friction, 1.0 + 4.1 * u / (omega * length), rtol=1e-12)


# --------------------------------------------------------------------------------------------------
# Second method: Kawahara, Maekawa & Ikeda (2009) regression of Ikeda's method (zero speed)

def kawahara_2009(omega, phi, ogd, *, lpp, beam, draught, cb, cm, bbk_b=None, lbk_l=None, rho=RHO, nu=NU):
    """Friction, eddy and bilge-keel B44 [N m s/rad] of the simplified method (OG/d positive downward)."""
    bd = beam / draught
    w_hat = omega * np.sqrt(beam / (2 * G))
    scale = rho * lpp * beam * draught * cb * beam**2 / np.sqrt(beam / (2 * G))  # B44 = B44_hat * scale
    # friction: Ikeda's estimates of r_f and S, laminar Kato coefficient
    r_f = draught * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / np.pi
    s_f = lpp * (1.75 * draught + cb * beam)
    c_f = 1.328 * (3.22 * r_f**2 * phi**2 / (2 * np.pi / omega * nu)) ** -0.5
    b_f = 4.0 / (3.0 * np.pi) * rho * s_f * r_f**3 * phi * omega * c_f
    # eddy
    fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3
    fe2 = -79.414 * cb**4 + 215.695 * cb**3 - 215.883 * cb**2 + 93.894 * cb - 14.848
    be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd * ((0.9717 * cb**2 - 1.55 * cb + 0.723) * ogd
                                                            + 0.04567 * cb + 0.9408)
    be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * cb**3 + 443.7 * cb**2 - 283.3 * cb + 59.6
    be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    c_r = (fe1 + fe2) * np.exp(be1 + be2 * cm**be3)
    b_e = 4.0 * w_hat * phi / (3.0 * np.pi * cb * bd**3) * c_r * scale
    # bilge keels (roll amplitude in degrees in this regression)
    b_bk = np.zeros_like(b_e)
    if bbk_b is not None:
        pd = np.rad2deg(phi)
        f1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
        f2 = 0.00255 * pd**2 + 0.122 * pd + 0.4794
        f3 = ((-0.8913 * bbk_b**2 - 0.0733 * bbk_b) * lbk_l**2
              + (5.2857 * bbk_b**2 - 0.01185 * bbk_b + 0.00189) * lbk_l)
        g1 = (5.0 * bbk_b + 0.3 * bd - 0.2 * lbk_l + 0.00125 * pd**2 - 0.0425 * pd - 1.86) * ogd
        g2 = -15.0 * bbk_b + 1.2 * cb - 0.1 * bd - 0.0657 * ogd**2 + 0.0586 * ogd + 1.6164
        g3 = 2.5 * ogd + 15.75
        b_bk = f1 * f2 * f3 * np.exp(g1 + g2 * cm**g3) * w_hat * scale
    return b_f, b_e, b_bk


# Ranges found (ours / regression) for OG/d = -0.5 .. 0.2, omega_hat 0.1-0.4, phi_a = 10 deg,
# bilge keels b/B = 0.02, l/L = 0.25:   eddy       bilge keels   total (friction + eddy + keels)
#   Series 60 CB 0.60 (B/d 2.5)         0.59-0.85  0.85-0.97     0.80-0.94
#   S-175 (B/d 2.67, bulb, skeg)        0.49-0.72  0.85-0.91     0.76-0.85
# The eddy part is the most sensitive to the actual section shapes (the regression only knows B/d, Cb,
# Cm), and ours falls faster than the regression's as G is lowered. Friction from the hull's own surface
# with Kato's turbulent term exceeds the regression's laminar estimate (1.7-4x) but is small.
HULLS = {
    "series60": (lambda: SECTIONS, S60_L, S60_B, S60_T, S60_CB, S60_CM, np.array([0.4, 0.7, 1.0])),
    "s175": (lambda: hull_sections("s175", S175_T), S175_L, S175_B, S175_T, S175_CB, S175_CM,
             np.array([0.2, 0.35, 0.5])),
}


@pytest.mark.parametrize("hull", list(HULLS))
@pytest.mark.parametrize("ogd", [-0.5, -0.2, 0.0, 0.2])
def test_agrees_with_kawahara_regression(hull, ogd):
    make, lpp, beam, draught, cb, cm, omega = HULLS[hull]
    phi = np.deg2rad(10.0)
    bbk_b, lbk_l = 0.02, 0.25
    keels = BilgeKeels.centred(breadth=bbk_b * beam, length=lbk_l * lpp, x_centre=0.5 * lpp)
    ours = ikeda_roll_damping(make(), omega=omega, roll_amplitude=phi, forward_speed=0.0, zg=-ogd * draught,
                              lpp=lpp, beam=beam, draught=draught, block_coefficient=cb,
                              midship_coefficient=cm, rho=RHO, nu=NU, bilge_keels=keels)
    b_f, b_e, b_bk = kawahara_2009(omega, phi, ogd, lpp=lpp, beam=beam, draught=draught, cb=cb, cm=cm,
                                   bbk_b=bbk_b, lbk_l=lbk_l)
    np.testing.assert_allclose(ours.eddy, b_e, rtol=0.55)
    np.testing.assert_allclose(ours.bilge_keel, b_bk, rtol=0.2)
    np.testing.assert_allclose(ours.friction + ours.eddy + ours.bilge_keel, b_f + b_e + b_bk, rtol=0.3)
    assert np.all(ours.friction > b_f) and np.all(ours.friction < 5.0 * b_f)


# --------------------------------------------------------------------------------------------------
# Physical identities

def test_eddy_is_quadratic_and_bilge_keel_linear_in_omega_at_zero_speed():
    keels = BilgeKeels(breadth=0.07, x_start=8.0, x_end=16.0)
    base = s60(np.array([0.5]), 0.1, bilge_keels=keels)
    double_w = s60(np.array([1.0]), 0.1, bilge_keels=keels)
    double_phi = s60(np.array([0.5]), 0.2, bilge_keels=keels)
    np.testing.assert_allclose(double_w.eddy, 2 * base.eddy, rtol=1e-12)
    np.testing.assert_allclose(double_phi.eddy, 2 * base.eddy, rtol=1e-12)
    np.testing.assert_allclose(double_w.bilge_keel, 2 * base.bilge_keel, rtol=1e-12)
    # not exactly quadratic in amplitude (C_D, C_p- and the pressure length S0 depend on the keel's KC
    # number), but it grows with amplitude
    assert double_phi.bilge_keel[0] > base.bilge_keel[0] > 0.0


def test_lift_is_linear_in_speed_and_zero_at_rest():
    omega = np.array([0.5, 0.8])
    r0, r1, r2 = (s60(omega, 0.1, u=u, zg=0.3) for u in (0.0, 2.0, 4.0))
    assert np.all(r0.lift == 0.0)
    assert np.all(r1.lift > 0.0)
    np.testing.assert_allclose(r2.lift, 2 * r1.lift, rtol=1e-12)


def test_eddy_reduced_by_speed_and_recovered_as_speed_vanishes():
    omega = np.array([0.5])
    e0 = s60(omega, 0.1).eddy[0]
    speeds = [1e-4, 1.0, 2.0, 4.0, 8.0]
    e = [s60(omega, 0.1, u=u).eddy[0] for u in speeds]
    assert e[0] == pytest.approx(e0, rel=1e-6)
    assert all(a > b for a, b in zip(e, e[1:], strict=False))
    assert e[-1] < 0.5 * e0
    # Ikeda's speed correction of the eddy component (Ikeda, Himeno & Tanaka 1978, as quoted by
    # Himeno 1981, NAME report 239):
    # B_E(U) / B_E(0) = (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U
    kk = (0.04 * 0.5 * S60_L / np.array(speeds)) ** 2
    np.testing.assert_allclose(np.array(e) / e0, kk / (1 + kk), rtol=1e-9)


def test_all_components_non_negative():
    keels = BilgeKeels(breadth=0.06, x_start=6.0, x_end=18.0)
    omega = np.linspace(0.2, 2.0, 7)[:, None]
    phi = np.deg2rad([2.0, 10.0, 25.0])[None, :]
    for zg in (-0.6, 0.0, 0.4, 1.0):
        for u in (0.0, 3.0):
            r = s60(omega, phi, u=u, zg=zg, bilge_keels=keels)
            assert r.total.shape == (7, 3)
            for comp in (r.friction, r.eddy, r.lift, r.bilge_keel):
                assert np.all(np.isfinite(comp)) and np.all(comp >= 0.0)
            np.testing.assert_allclose(r.total, r.friction + r.eddy + r.lift + r.bilge_keel)


def test_bilge_keel_component_zero_without_keels_and_proportional_to_length_on_parallel_body():
    omega = np.array([0.6])
    assert np.all(s60(omega, 0.1).bilge_keel == 0.0)
    # keels entirely beyond the hull's ends are an input error, not a silent zero
    outside = BilgeKeels(breadth=0.05, x_start=30.0, x_end=35.0)
    with pytest.raises(InputError, match="bilge_keels.*does not overlap"):
        s60(omega, 0.1, bilge_keels=outside)
    hull = box_hull(8.0, 6.0, 100.0)
    kw = dict(omega=omega, roll_amplitude=0.1, forward_speed=0.0, zg=1.0, lpp=100.0, beam=16.0, draught=6.0,
              block_coefficient=0.99, midship_coefficient=0.99)
    one = ikeda_roll_damping(hull, bilge_keels=BilgeKeels.centred(breadth=0.4, length=20.0, x_centre=50.0),
                             **kw)
    two = ikeda_roll_damping(hull, bilge_keels=BilgeKeels.centred(breadth=0.4, length=40.0, x_centre=50.0),
                             **kw)
    assert one.bilge_keel[0] > 0.0
    np.testing.assert_allclose(two.bilge_keel, 2 * one.bilge_keel, rtol=1e-12)


def test_circular_section_has_almost_no_eddy_damping_compared_with_a_box():
    # A circle rolling about its centre sheds no pressure moment; Ikeda's C_R is nearly zero for it.
    kw = dict(omega=np.array([0.8]), roll_amplitude=0.15, forward_speed=0.0, zg=0.0, lpp=40.0, beam=4.0,
              draught=2.0, rho=RHO, nu=NU)
    circle = ikeda_roll_damping(semicircle_hull(2.0, 40.0), block_coefficient=0.785,
                                midship_coefficient=0.785, **kw)
    box = ikeda_roll_damping(box_hull(2.0, 2.0, 40.0), block_coefficient=0.99, midship_coefficient=0.99, **kw)
    assert box.eddy[0] > 0.0
    assert circle.eddy[0] < 0.02 * box.eddy[0]


def test_equivalent_linear_dissipates_the_same_energy_per_cycle():
    b_q, omega, amp = 3.7e5, 0.7, 0.2
    period = 2 * np.pi / omega

    def power(t):  # quadratic damping moment times roll velocity, phi = amp cos(omega t)
        v = -amp * omega * np.sin(omega * t)
        return b_q * abs(v) * v * v

    energy, _ = quad(power, 0.0, period, limit=200)
    b_eq = equivalent_linear(b_q, omega, amp)
    assert energy == pytest.approx(np.pi * omega * amp**2 * b_eq, rel=1e-8)


@pytest.mark.parametrize(
    "change",
    [dict(zg=-2.0), dict(roll_amplitude=10.0), dict(omega=np.array([-1.0])), dict(forward_speed=-1.0),
     dict(lpp=0.0), dict(block_coefficient=1.2)],
)
def test_bad_input_raises(change):
    kw = dict(omega=np.array([0.5]), roll_amplitude=0.1, forward_speed=0.0, zg=0.0, lpp=S60_L, beam=S60_B,
              draught=S60_T, block_coefficient=S60_CB, midship_coefficient=S60_CM)
    kw.update(change)
    with pytest.raises(InputError):
        ikeda_roll_damping(SECTIONS, **kw)


def test_bilge_keel_input_validation():
    with pytest.raises(InputError):
        BilgeKeels(breadth=-0.1, x_start=0.0, x_end=1.0)
    with pytest.raises(InputError):
        BilgeKeels(breadth=0.1, x_start=2.0, x_end=1.0)
    assert BilgeKeels.centred(breadth=0.1, length=4.0, x_centre=10.0).length == pytest.approx(4.0)


def test_hull_part_prepared_once_serves_every_speed():
    """The speed-independent part (ikeda_hull) given to ikeda_roll_damping changes nothing: the same
    components, bit for bit, as computing it inside each call; the friction area of the semicircular
    cylinder is the exact pi R L; a part prepared for another G is refused."""
    from striptheory.strip.roll_damping import ikeda_hull

    radius, length = 2.0, 40.0
    hull = semicircle_hull(radius, length)
    part = ikeda_hull(hull, 0.0)
    assert part.area == pytest.approx(np.pi * radius * length, rel=1e-4)
    kw = dict(omega=np.array([0.3, 0.6, 1.2]), roll_amplitude=np.deg2rad(8.0), zg=0.0, lpp=length,
              beam=2 * radius, draught=radius, block_coefficient=np.pi / 4, midship_coefficient=np.pi / 4,
              rho=RHO, nu=NU)
    for u in (0.0, 3.0):
        inside = ikeda_roll_damping(hull, forward_speed=u, **kw)
        given = ikeda_roll_damping(hull, forward_speed=u, hull_part=part, **kw)
        for name in ("friction", "eddy", "lift", "bilge_keel", "total"):
            assert np.array_equal(getattr(inside, name), getattr(given, name))
    with pytest.raises(InputError, match="zg"):
        ikeda_roll_damping(hull, forward_speed=0.0, hull_part=ikeda_hull(hull, -0.5), **kw)


def test_factored_friction_is_kato_with_ikedas_speed_correction():
    """The friction term's split powers against Kato's Cf(Rn), Rn = 3.22 r_f^2 phi_a^2 / (T nu), and
    B_F = 4/(3 pi) rho S r_f^3 phi_a omega Cf (1 + 4.1 U / (omega L)) written out here."""
    from striptheory.strip.roll_damping import _friction, kato_friction_coefficient

    area, r_f, rho, nu, lpp, u = 1.9, 0.21, 1025.0, 1.19e-6, 3.0, 0.8
    omega = np.array([2.0, 4.5, 7.0])[:, None]
    phi = np.radians([2.0, 10.0, 25.0])[None, :]
    rn = 3.22 * r_f**2 * phi**2 / ((2 * np.pi / omega) * nu)
    ref = (4.0 / (3.0 * np.pi) * rho * area * r_f**3 * phi * omega * kato_friction_coefficient(rn)
           * (1.0 + 4.1 * u / (omega * lpp)))
    assert _friction(area, r_f, omega, phi, u, lpp, rho, nu) == pytest.approx(ref, rel=1e-12)
