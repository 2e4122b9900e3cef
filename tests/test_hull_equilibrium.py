"""Free-floating equilibrium: recovers the draught and trim that produced a mass and LCG."""

from __future__ import annotations

import pytest

from striptheory.errors import ConvergenceError, InputError
from striptheory.hull import load_hull


def test_barge_equilibrium_is_the_analytic_one():
    L, B, T0, t0, rho = 40.0, 10.0, 2.0, 0.4, 1025.0
    hull = load_hull(f"barge:L={L},B={B},T=3,D=5")
    mass = rho * L * B * T0  # trim about midship does not change the volume of a box
    lcg = L / 2 - t0 * L / (12 * T0)  # LCB of the trimmed box
    draught, trim = hull.equilibrium(mass, lcg)
    assert draught == pytest.approx(T0, rel=1e-9)
    assert trim == pytest.approx(t0, rel=1e-7)


@pytest.mark.parametrize("model, t0, trim0", [("III", 0.17, 0.015), ("I", 0.19, -0.02)])
def test_wigley_equilibrium_recovers_draught_and_trim(model, t0, trim0):
    hull = load_hull(f"wigley:{model}")
    hs = hull.hydrostatics(t0, trim0)
    draught, trim = hull.equilibrium(hs.displacement, hs.lcb)
    assert draught == pytest.approx(t0, abs=1e-7)
    assert trim == pytest.approx(trim0, abs=1e-7)


def test_equilibrium_with_vcg_puts_g_on_the_normal_through_b():
    hull = load_hull("wigley:III")
    mass, lcg, vcg = 70.0, 1.45, 0.14
    draught, trim = hull.equilibrium(mass, lcg, vcg=vcg)
    hs = hull.hydrostatics(draught, trim)
    assert hs.displacement == pytest.approx(mass, rel=1e-8)
    # The normal to the waterline z = T + t (1/2 - x/L) is (t/L, 1): G - B parallel to it.
    assert (lcg - hs.lcb) == pytest.approx((vcg - hs.kb) * trim / hull.lpp, abs=1e-9)
    # LCG aft of midship: trim by the stern; G above B lowers GMl, so the trim is a little larger
    # than with the small-angle condition LCB = LCG.
    _, trim_simple = hull.equilibrium(mass, lcg)
    assert trim > trim_simple > 0


def test_equilibrium_bad_input():
    hull = load_hull("barge:L=10,B=2,T=1")
    with pytest.raises(InputError, match="mass must be positive"):
        hull.equilibrium(-1.0, 5.0)
    with pytest.raises(InputError, match="LCG must be finite"):
        hull.equilibrium(1000.0, float("nan"))
    with pytest.raises(ConvergenceError):
        hull.equilibrium(1025 * 10 * 2 * 5.0, 5.0)  # more than the barge (D = 2 m) can carry


@pytest.mark.parametrize("t0", [0.1875, 0.15])
def test_wigley_iii_equilibrium_at_the_closed_form_displacement(t0):
    """Independent of hull.hydrostatics: Wigley III (eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), zeta =
    z / d - 1, Journee 1992) has V(t) = L B d c_x (zeta_t - zeta_t^3 / 3 + 2 / 3) below the waterline
    z = t, zeta_t = t / d - 1, with c_x = (1/2) int_-1^1 (1 - xi^2)(1 + 0.2 xi^2) d xi = 1 - 0.8/3 - 0.2/5,
    and LCB = L / 2 (fore-aft symmetric). That mass at that LCG floats at t on even keel."""
    L, B, d = 3.0, 0.3, 0.1875
    hull = load_hull("wigley:III")
    zt = t0 / d - 1.0
    volume = L * B * d * (1 - 0.8 / 3 - 0.2 / 5) * (zt - zt**3 / 3 + 2.0 / 3.0)
    draught, trim = hull.equilibrium(hull.rho * volume, L / 2)
    assert draught == pytest.approx(t0, rel=2e-3)  # the section hydrostatics are good to 1e-3 in V
    assert abs(trim) < 1e-3 * t0


def _scipy_equilibrium(hull, mass, lcg, vcg=None):
    """The reference: scipy.optimize.root ("hybr", finite-difference Jacobian: independent of the
    waterplane Jacobian of the package's Newton) on the conditions written out here."""
    import numpy as np
    from scipy.optimize import root

    def f(p):
        h = hull.hydrostatics(p[0], p[1], hull.rho, wetted_surface=False)
        x_eff = lcg if vcg is None else lcg - p[1] / hull.lpp * (vcg - h.kb)
        v = mass / hull.rho
        return [(h.volume - v) / v, h.volume * (h.lcb - x_eff) / (v * hull.lpp)]

    sol = root(f, [hull.design_draught, 0.0], method="hybr", options={"xtol": 1e-13})
    assert sol.success and np.max(np.abs(f(sol.x))) < 1e-12
    return sol.x


@pytest.mark.parametrize("name, t_frac, trim_frac, vcg_frac", [
    ("series60_cb060", 1.0, 0.0, None), ("series60_cb060", 0.8, 0.01, None),
    ("series60_cb060", 1.15, -0.008, 1.0),
    ("s175", 0.9, 0.004, None), ("s175", 1.05, -0.006, 0.9), ("wigley:III", 0.7, 0.02, None),
    ("barge:L=40,B=10,T=3,D=5", 0.6, 0.03, 1.5),
])
def test_newton_equilibrium_is_scipys_root(name, t_frac, trim_frac, vcg_frac):
    """Varied hulls and loadings (draught, trim by the stern or the bow, with and without the VCG
    condition): the package's Newton lands where scipy.optimize.root does, to 1e-9 m."""
    from striptheory.hull.equilibrium import solve_equilibrium

    hull = load_hull(name)
    t0 = t_frac * hull.design_draught
    hs = hull.hydrostatics(t0, trim_frac * t0)
    mass, lcg = hs.displacement * 1.01, hs.lcb - 0.002 * hull.lpp  # not exactly the state sampled
    vcg = None if vcg_frac is None else vcg_frac * hull.design_draught
    draught, trim = solve_equilibrium(hull, mass, lcg, vcg=vcg)
    ref = _scipy_equilibrium(hull, mass, lcg, vcg)
    assert draught == pytest.approx(ref[0], abs=1e-9)
    assert trim == pytest.approx(ref[1], abs=1e-9)


def test_equilibrium_of_more_mass_than_the_hull_carries_names_it():
    hull = load_hull("barge:L=10,B=2,T=1,D=2")
    with pytest.raises(ConvergenceError, match="mass 1e\\+06 kg"):
        hull.equilibrium(1e6, 5.0)


@pytest.mark.parametrize("spec, factor", [("barge:L=10,B=2,T=1,D=2", 42_000 / 41_000), ("s175", 1.01)])
def test_a_mass_just_above_what_the_hull_carries_is_no_floating_position(spec, factor):
    """Just above the displacement at the depth (the barge carries 1025 x 10 x 2 x 2 = 41 000 kg) the
    iteration creeps towards the deck with damped steps: the error names the hull's edge, not a
    'converged' iteration with a residual left."""
    hull = load_hull(spec)
    capacity = hull.hydrostatics(hull.depth * (1 - 1e-9), 0.0).displacement
    with pytest.raises(ConvergenceError) as info:
        hull.equilibrium(capacity * factor, hull.hydrostatics(hull.design_draught, 0.0).lcb)
    message = str(info.value)
    assert "no floating position" in message and "converged;" not in message, message
    assert "\n" not in message
