"""Zero-frequency (rigid free surface) added masses of a hull by a 3-D Rankine source-panel method.

At omega = 0 the free-surface condition is dphi/dz = 0 on z = 0: the hull and its mirror image above
the waterline form a *double body* in unbounded fluid; the hull's added masses are half the double
body's. The exterior Neumann problem for unit surge, sway and yaw velocity is solved with flat
constant-strength source panels (Hess & Smith 1964) on the port half of the underwater hull (one
quarter of the double body), the other three quarters entering as images (y -> -y: sign +1 for surge,
-1 for sway and yaw; z -> -z: sign +1 for all three).

Potential of the source density sigma: ``phi(x) = -1/(4 pi) int sigma(xi) / |x - xi| dS``; on the
wetted side ``dphi/dn = sigma/2 - 1/(4 pi) PV int sigma d/dn (1/r) dS`` (n out of the hull, into the
water). Boundary conditions ``dphi_j/dn = n_j`` with n_1 = n_x, n_2 = n_y, n_6 = (x - x_ref) n_y - y n_x.
Added mass (kinetic energy ``T = -rho/2 int phi dphi/dn dS``)::

    m_ij = -rho int_S phi_j n_i dS            (S the wetted hull, both sides, z < 0)

See docs/bem3d.md for the derivation and the verification.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from striptheory.bem3d.kernels import dense_solve, influence_matrices
from striptheory.bem3d.mesh import PanelMesh, hull_panel_mesh
from striptheory.errors import InputError

#: Reflections of the field points for the images of the quarter: identity, y -> -y, z -> -z, both.
_MIRRORS = (np.array([1.0, 1.0, 1.0]), np.array([1.0, -1.0, 1.0]), np.array([1.0, 1.0, -1.0]),
            np.array([1.0, -1.0, -1.0]))


@dataclass(frozen=True)
class PanelGeometry:
    """Flat panels (vertices projected on each panel's mean plane) and their collocation data.

    Attributes
    ----------
    quads : (n, 4, 3) projected vertices [m]. normals : (n, 3) unit normals out of the body.
    centroids : (n, 3) area centroids [m] (collocation points). areas : (n,) [m^2].
    diameters : (n,) largest vertex distance [m].
    """

    quads: np.ndarray
    normals: np.ndarray
    centroids: np.ndarray
    areas: np.ndarray
    diameters: np.ndarray


def panel_geometry(vertices: np.ndarray, faces: np.ndarray) -> PanelGeometry:
    """Flat-panel data of a quadrilateral mesh (Hess & Smith: the plane through the mean vertex with
    the normal of the diagonals' cross product; vertices projected on it).

    ``vertices`` (n_v, 3) [m], ``faces`` (n_f, 4) int, right-hand normals out of the body. Panels of
    zero area raise :class:`InputError`.
    """
    q = np.asarray(vertices, dtype=float)[np.asarray(faces)]
    cr = np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1])
    norm = np.linalg.norm(cr, axis=-1)
    if np.any(norm <= 1e-14 * max(norm.max(), 1e-300)):
        raise InputError("panel mesh has panels of zero area")
    n = cr / norm[:, None]
    mean = q.mean(axis=1)
    q = q - np.sum((q - mean[:, None, :]) * n[:, None, :], axis=-1)[..., None] * n[:, None, :]
    # area centroid of the two triangles (0, 1, 2) and (0, 2, 3)
    a1 = 0.5 * np.sum(np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]) * n, axis=-1)
    a2 = 0.5 * np.sum(np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 0]) * n, axis=-1)
    c1 = (q[:, 0] + q[:, 1] + q[:, 2]) / 3.0
    c2 = (q[:, 0] + q[:, 2] + q[:, 3]) / 3.0
    area = a1 + a2
    cen = (a1[:, None] * c1 + a2[:, None] * c2) / area[:, None]
    diam = np.max(np.linalg.norm(q[:, :, None, :] - q[:, None, :, :], axis=-1), axis=(1, 2))
    return PanelGeometry(np.ascontiguousarray(q), n, cen, area, diam)


def symmetric_influence(geom: PanelGeometry, sign_y: float, sign_z: float | None, far_ratio: float = 4.0
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Influence matrices of the quarter's sources with their images.

    ``sign_y`` (+1 / -1) is the sign of the image source across y = 0, ``sign_z`` that across z = 0
    (None: no z image, a body in unbounded fluid meshed on its port half). Returns ``(S, K)`` with the
    potential ``phi_i = S @ sigma`` and the normal velocity ``dphi/dn_i = K @ sigma`` on the wetted side
    (self term sigma/2 included).
    """
    mirrors = [(_MIRRORS[0], 1.0), (_MIRRORS[1], sign_y)]
    if sign_z is not None:
        mirrors += [(_MIRRORS[2], sign_z), (_MIRRORS[3], sign_y * sign_z)]
    n = geom.areas.size
    s = np.zeros((n, n))
    k = np.zeros((n, n))
    for mirror, sign in mirrors:
        pot, dn = influence_matrices(geom.centroids * mirror, geom.normals * mirror, geom.quads,
                                     geom.normals, geom.centroids, geom.areas, geom.diameters,
                                     float(far_ratio))
        if sign == 1.0 and mirror is _MIRRORS[0]:
            np.fill_diagonal(dn, -2.0 * np.pi)  # limit on the wetted side: dphi/dn = sigma / 2
        if sign > 0.0:
            s += pot
            k += dn
        else:
            s -= pot
            k -= dn
    scale = -1.0 / (4.0 * np.pi)
    s *= scale
    k *= scale
    return s, k


@dataclass(frozen=True)
class DoubleBodyAddedMass:
    """Zero-frequency (rigid free surface) added masses of the real (half) body.

    Attributes
    ----------
    m11 : surge [kg]. m22 : sway [kg]. m26 : sway force from yaw [kg m]; m62 : yaw moment from sway
        [kg m] (equal to m26 by Green's theorem; their difference measures the discretisation).
    m66 : yaw [kg m^2].
    x_ref : x of the yaw axis [m, hydro frame, from the AP].
    volume : displaced volume of the panel mesh [m^3] (``int z n_z dS``).
    n_panels : panels on the port half (a quarter of the double body).
    mesh : the :class:`PanelMesh` used.
    """

    m11: float
    m22: float
    m26: float
    m62: float
    m66: float
    x_ref: float
    volume: float
    n_panels: int
    mesh: PanelMesh

    @property
    def matrix(self) -> np.ndarray:
        """3x3 added-mass matrix in DOF order (Surge, Sway, Yaw) about (x_ref, 0, 0)."""
        return np.array([[self.m11, 0.0, 0.0], [0.0, self.m22, self.m26], [0.0, self.m62, self.m66]])


def mesh_added_mass(mesh: PanelMesh, x_ref: float, rho: float, *, double_body: bool = True,
                    far_ratio: float = 4.0, surge_only: bool = False) -> DoubleBodyAddedMass:
    """Surge, sway and yaw added masses of a port-half panel mesh.

    Parameters
    ----------
    mesh : port half (y >= 0) of the body, normals out of it. With ``double_body`` the mesh is the
        part below z = 0 and the body is mirrored about z = 0 (rigid free surface); the values returned
        are half the double body's (the real body). Without, the mesh is the whole port half of a body in
        unbounded fluid and the values are that body's.
    x_ref : yaw axis x [m]. rho : fluid density [kg/m^3].
    far_ratio : distance (in panel diameters) beyond which a panel acts as its centroid point source.
    surge_only : solve only the symmetric (surge) problem; m22, m26, m62 and m66 are then NaN (half
        the work; what the surge radiation of strip theory needs).
    """
    g = panel_geometry(mesh.vertices, mesh.faces)
    sign_z = 1.0 if double_body else None
    nx, ny = g.normals[:, 0], g.normals[:, 1]
    xr = g.centroids[:, 0] - x_ref
    n6 = xr * ny - g.centroids[:, 1] * nx
    s_sym, k_sym = symmetric_influence(g, 1.0, sign_z, far_ratio)
    phi1 = (s_sym @ dense_solve(k_sym, nx[:, None]))[:, 0]
    # port half -> both sides: factor 2 (the products phi_j n_i are even in y for these pairs)
    w = -2.0 * rho * g.areas
    m11 = float(np.sum(w * phi1 * nx))
    volume = float(2.0 * np.sum(g.centroids[:, 2] * g.normals[:, 2] * g.areas))
    if surge_only:
        nan = float("nan")
        return DoubleBodyAddedMass(m11, nan, nan, nan, nan, float(x_ref), volume, int(g.areas.size), mesh)
    s_anti, k_anti = symmetric_influence(g, -1.0, sign_z, far_ratio)
    phi_a = s_anti @ dense_solve(k_anti, np.column_stack([ny, n6]))
    m22 = float(np.sum(w * phi_a[:, 0] * ny))
    m26 = float(np.sum(w * phi_a[:, 1] * ny))
    m62 = float(np.sum(w * phi_a[:, 0] * n6))
    m66 = float(np.sum(w * phi_a[:, 1] * n6))
    return DoubleBodyAddedMass(m11, m22, m26, m62, m66, float(x_ref), volume, int(g.areas.size), mesh)


#: coarsest mesh :func:`double_body_added_mass` accepts (Series 60: n_x = 3 gives m11 = 2.5 kg for 2594)
MIN_PANELS_X = 12
MIN_PANELS_GIRTH = 6


def double_body_added_mass(hull, draught: float | None = None, trim: float = 0.0, *, n_x: int = 32,
                           n_girth: int = 12, x_ref: float | None = None, rho: float | None = None,
                           far_ratio: float = 4.0, surge_only: bool = False) -> DoubleBodyAddedMass:
    """Zero-frequency (rigid free surface, double body) surge, sway and yaw added masses of a hull.

    Parameters
    ----------
    hull : :class:`striptheory.hull.Hull`.
    draught : midship draught [m] (default the design draught). trim : [m], + by the stern (sections
        cut at the local waterline, small-trim approximation).
    n_x, n_girth : panels along x and round the girth of the port half (:func:`hull_panel_mesh`).
    x_ref : yaw axis x [m from the AP] (default midship, Lpp / 2).
    rho : water density [kg/m^3] (default the hull's).
    far_ratio : far-field distance in panel diameters (centroid point source beyond).
    surge_only : surge only (m11; the sway and yaw values NaN), half the work.

    Returns
    -------
    DoubleBodyAddedMass (real hull: half the double body), in the hydro frame (x forward from the AP,
    y to port, z up).
    """
    if int(n_x) < MIN_PANELS_X or int(n_girth) < MIN_PANELS_GIRTH:
        raise InputError(f"{getattr(hull, 'origin', 'hull')}: double-body added mass needs n_x >= "
                         f"{MIN_PANELS_X} and n_girth >= {MIN_PANELS_GIRTH} (coarser meshes, with their "
                         f"end-graded panels, give meaningless values), got {n_x}, {n_girth}")
    rho = float(hull.rho if rho is None else rho)
    x_ref = 0.5 * float(hull.lpp) if x_ref is None else float(x_ref)
    if not (np.isfinite(rho) and rho > 0):
        raise InputError(f"double-body added mass: rho = {rho!r} must be finite and > 0")
    if not np.isfinite(x_ref):
        raise InputError(f"double-body added mass: x_ref = {x_ref!r} must be finite")
    mesh = hull_panel_mesh(hull, draught, trim, n_x=n_x, n_girth=n_girth)
    return mesh_added_mass(mesh, x_ref, rho, double_body=True, far_ratio=far_ratio, surge_only=surge_only)
