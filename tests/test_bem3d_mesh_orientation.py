"""Orientation of the flat end caps of ``hull_panel_mesh``: normals out of the hull into the water.

Physical identity (divergence theorem on the closed real hull, waterplane z = 0 and centre plane y = 0
contributing nothing): V = int x n_x dS = int y n_y dS = int z n_z dS with n out of the body. A cap
whose normal points into the hull flips the sign of its x n_x term (the transom / barge ends) and,
in the solver, takes the interior limit of the source jump there (the 40 x 10 x 2 m box barge gave
m11 = 61 t instead of 87 t; Capytaine on the corrected mesh agrees with the corrected value).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from striptheory.bem3d import hull_panel_mesh
from striptheory.bem3d.mesh import grid_cap
from striptheory.hull import load_hull

ROOT = Path(__file__).resolve().parents[1]


def _divergence_volumes(mesh) -> np.ndarray:
    """(V_x, V_y, V_z) of the real hull (twice the port half) from the panels' vector areas."""
    q = mesh.quads
    vec_area = 0.5 * np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1])
    c = q.mean(axis=1)
    return 2.0 * np.sum(c * vec_area, axis=0)


@pytest.mark.parametrize("forward, sign", [(True, 1.0), (False, -1.0)])
def test_grid_cap_normal_points_away_from_the_hull(forward, sign):
    """A forward cap's normal is +x, an aft cap's -x (out of the hull)."""
    z = np.linspace(-2.0, 0.0, 5)
    y = np.full(5, 3.0)
    pts, faces = grid_cap(0.0, y, z, 3, forward)
    q = pts[faces]
    n = np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1])
    assert np.all(np.sign(n[:, 0]) == sign)
    assert np.allclose(n[:, 1:], 0.0)


def test_box_barge_volume_identities():
    """40 x 10 x 2 m box (two flat end caps): V_x = V_y = V_z = 800 m^3 exactly."""
    mesh = hull_panel_mesh(load_hull("barge:L=40,B=10,T=2"))
    assert "2 flat end cap" in mesh.description
    assert _divergence_volumes(mesh) == pytest.approx([800.0, 800.0, 800.0], rel=1e-9)


@pytest.mark.parametrize("trim", [0.0, 1.0])
def test_s175_capped_end_volume_identities(trim):
    """S-175 (the wetted bow end closed by a flat cap; trimmed by the stern the transom too): the three
    divergence volumes agree to the discretisation (the panels are not exactly flat, observed 0.1 %);
    with the caps reversed (the bug fixed here) V_x was 20 % low."""
    mesh = hull_panel_mesh(load_hull(ROOT / "hulls" / "s175"), trim=trim)
    assert ("1 flat end cap" if trim == 0.0 else "2 flat end cap") in mesh.description
    vx, vy, vz = _divergence_volumes(mesh)
    assert vx == pytest.approx(vz, rel=5e-3)
    assert vy == pytest.approx(vz, rel=5e-3)


def test_two_panels_along_x_mesh_without_error():
    """n_x = 2 is accepted by the argument check and meshes (the tanh grading used to fail in brentq);
    the two panels split the wetted length at its middle, where the symmetric grading puts it."""
    from striptheory.bem3d.mesh import end_graded

    assert end_graded(2, 0.01) == pytest.approx([0.0, 0.5, 1.0])
    mesh = hull_panel_mesh(load_hull("barge:L=40,B=10,T=2"), n_x=2, n_girth=4)
    assert _divergence_volumes(mesh) == pytest.approx([800.0, 800.0, 800.0], rel=1e-9)


def test_added_mass_refuses_meshes_too_coarse_to_mean_anything_and_bad_rho():
    """With n_x = 3 the end grading leaves two tiny end panels and one long middle panel: the Series 60
    gave m11 = 2.5 kg (2594 kg converged). The added-mass API refuses such meshes and non-finite rho or
    x_ref with one-line errors; the coarsest accepted mesh (12 x 6) is within 10 % of the surge value of
    the 40 m barge's double body on a fine mesh (observed 5 %; 8 x 4 would be 10.4 % off)."""
    from striptheory.bem3d import double_body_added_mass
    from striptheory.errors import InputError

    barge = load_hull("barge:L=40,B=10,T=2")
    with pytest.raises(InputError, match="n_x >= 12"):
        double_body_added_mass(barge, n_x=3)
    with pytest.raises(InputError, match="rho"):
        double_body_added_mass(barge, rho=float("nan"))
    with pytest.raises(InputError, match="x_ref"):
        double_body_added_mass(barge, x_ref=float("nan"))
    coarse = double_body_added_mass(barge, n_x=12, n_girth=6).m11
    fine = double_body_added_mass(barge, n_x=48, n_girth=20).m11
    assert coarse == pytest.approx(fine, rel=0.10)


@pytest.mark.parametrize("n, spacing", [(8, 0.02), (32, 0.005), (60, 0.01), (3, 0.2)])
def test_end_graded_has_the_end_spacing_and_brentqs_grading(n, spacing):
    """The defining property (first and last intervals = ``spacing``, symmetric, increasing) and the
    grading parameter scipy.optimize.brentq finds for it (the bisection replaced it: docs/startup.md)."""
    import numpy as np
    from scipy.optimize import brentq

    from striptheory.bem3d.mesh import end_graded

    t = end_graded(n, spacing)
    assert t[1] - t[0] == pytest.approx(spacing, rel=1e-12)
    assert t[-1] - t[-2] == pytest.approx(spacing, rel=1e-12)
    assert np.all(np.diff(t) > 0) and np.allclose(t + t[::-1], 1.0, atol=1e-15)
    d = brentq(lambda d: 0.5 * (1 + np.tanh(d * (1 / n - 0.5)) / np.tanh(0.5 * d)) - spacing, 1e-6, 200.0,
               xtol=1e-14)
    u = np.linspace(0.0, 1.0, n + 1)
    assert np.max(np.abs(t - 0.5 * (1 + np.tanh(d * (u - 0.5)) / np.tanh(0.5 * d)))) < 1e-12
