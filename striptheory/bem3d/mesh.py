"""Structured quadrilateral panel meshes of the port half of an underwater hull (pure numpy).

Frame: the hydrodynamic frame of :mod:`striptheory.conventions` (x from the AP, positive forward; y to
port; z up, z = 0 on the calm waterline). Only the port half (y >= 0, z <= 0) is meshed: the solvers
add the mirror images about y = 0 (and, for the double body, about z = 0).

A hull is a grid of points ``X, Y, Z`` of shape ``(nx + 1, ng + 1)``: index i runs along x from aft to
fore, index j along the girth from the centre line (j = 0, y = 0) to the waterline (j = ng, z = 0).
Quadrilateral panels are ``(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)``: with the girth running
from the keel up to the waterline on the port side, their right-hand normal points out of the hull into
the water. Panels collapsed at a pointed end keep a repeated vertex (a triangle) or have zero area.

This module also serves ``validation/capytaine/meshing.py`` (the meshes of the Capytaine reference
runs), which imports :func:`stretched`, :func:`grid_quads`, :func:`end_cap`, :func:`resample_girth` and
:func:`loft` from here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from striptheory.cubic import pchip_at
from striptheory.errors import InputError


@dataclass(frozen=True)
class PanelMesh:
    """Quadrilateral panels of the port half (y >= 0) of an underwater hull.

    Attributes
    ----------
    vertices : (n_v, 3) float [m], hydro frame.
    faces : (n_f, 4) int, quadrilaterals with normals out of the hull (a triangle repeats a vertex).
    description : what the mesh is and how it was built.
    """

    vertices: np.ndarray
    faces: np.ndarray
    description: str

    @property
    def quads(self) -> np.ndarray:
        """(n_f, 4, 3) vertex coordinates of every panel [m]."""
        return self.vertices[self.faces]


def stretched(n: int, blend: float = 0.5) -> np.ndarray:
    """``n + 1`` points on [0, 1], a blend of uniform and cosine spacing (finer at both ends)."""
    t = np.linspace(0.0, 1.0, n + 1)
    return (1.0 - blend) * t + blend * 0.5 * (1.0 - np.cos(np.pi * t))


def end_graded(n: int, end_spacing: float) -> np.ndarray:
    """``n + 1`` points on [0, 1], tanh-graded so that the first and last intervals are ``end_spacing``.

    ``t = (1 + tanh(d (u - 1/2)) / tanh(d/2)) / 2`` for uniform u, d solved for the end spacing; uniform
    where that is already finer than ``end_spacing``.

    The first interval decreases monotonically in d (from 1/n at d -> 0 to 0), so d is found by
    bisection on [1e-6, 200] down to adjacent floating-point numbers (~60 steps of one ``math.tanh``
    pair; not ``scipy.optimize.brentq``, whose import would cost the small ``rao`` process, which meshes
    the double body, ~0.2 s: docs/startup.md).
    """
    u = np.linspace(0.0, 1.0, n + 1)
    if n <= 2 or end_spacing >= 1.0 / n:
        return u  # n = 2: the symmetric grading has no freedom (the midpoint stays at 1/2)

    def first(d: float) -> float:
        return 0.5 * (1.0 + math.tanh(d * (1.0 / n - 0.5)) / math.tanh(0.5 * d)) - end_spacing

    lo, hi = 1e-6, 200.0
    if not first(lo) > 0.0 > first(hi):
        raise ValueError(f"end_graded: no grading of {n} intervals has the end spacing {end_spacing:g}")
    while True:
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if first(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    d = lo if abs(first(lo)) <= abs(first(hi)) else hi
    t = 0.5 * (1.0 + np.tanh(d * (u - 0.5)) / np.tanh(0.5 * d))
    t[0], t[-1] = 0.0, 1.0
    return t


def grid_quads(nx: int, ng: int, offset: int = 0) -> np.ndarray:
    """Faces ``(i, j), (i, j+1), (i+1, j+1), (i+1, j)`` of an ``(nx + 1) x (ng + 1)`` point grid."""
    i, j = np.meshgrid(np.arange(nx), np.arange(ng), indexing="ij")
    k = i * (ng + 1) + j
    return offset + np.stack([k, k + 1, k + ng + 2, k + ng + 1], axis=-1).reshape(-1, 4)


def end_cap(x_end: float, y: np.ndarray, z: np.ndarray, forward: bool) -> tuple[np.ndarray, np.ndarray]:
    """Flat end (transom or cut bulb face) at ``x = x_end`` between the centre line and a contour.

    The contour ``(y, z)`` runs with z increasing from the keel to the waterline. Returns the vertices
    (centre-line points, then contour points) and the faces, normal +x for a forward end and -x aft;
    strips of zero width (on the centre line) are dropped.
    """
    n = y.size
    verts = np.concatenate([
        np.stack([np.full(n, x_end), np.zeros(n), z], axis=-1),
        np.stack([np.full(n, x_end), y, z], axis=-1),
    ])
    j = np.arange(n - 1)
    faces = np.stack([j, n + j, n + j + 1, j + 1], axis=-1)
    if not forward:
        faces = faces[:, ::-1]
    keep = (y[:-1] > 0) | (y[1:] > 0)
    return verts, faces[keep]


def grid_cap(x_end: float, y: np.ndarray, z: np.ndarray, n_across: int, forward: bool
             ) -> tuple[np.ndarray, np.ndarray]:
    """Flat end cap at ``x = x_end`` meshed as a grid: ``n_across`` panels from the centre line out.

    Point (j, k) is ``(x_end, y_j k / n_across, z_j)`` for the contour points j (z increasing from the
    keel to the waterline). Normal +x for a forward end, -x aft. Rows of zero height (a flat bottom) give
    zero-area panels, which :func:`hull_panel_mesh` drops.
    """
    frac = np.arange(n_across + 1) / n_across
    n = y.size
    pts = np.stack([np.full((n, n_across + 1), x_end), y[:, None] * frac[None, :],
                    np.broadcast_to(z[:, None], (n, n_across + 1))], axis=-1).reshape(-1, 3)
    # (j, k), (j, k+1), (j+1, k+1), (j+1, k) with j along +z and k along +y: normal (+y) x (+z) = +x
    faces = grid_quads(n - 1, n_across)
    if not forward:
        faces = faces[:, ::-1]
    return pts, faces


def panel_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area of each (possibly non-planar) quadrilateral: half the cross product of its diagonals [m^2]."""
    q = vertices[faces]
    return 0.5 * np.linalg.norm(np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1]), axis=-1)


def resample_girth(y: np.ndarray, z: np.ndarray, ng: int, blend: float = 0.4,
                   corner_angle: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A contour resampled at ``ng + 1`` points of equal (cosine-blended) fraction of its girth.

    With ``corner_angle`` [rad], every contour vertex where the contour turns by more than that (a chine
    or the bilge of a box) moves the nearest interior resampled point onto it, so that panels do not cut
    the corner off.
    """
    seg = np.hypot(np.diff(y), np.diff(z))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    keep = np.concatenate([[True], seg > 1e-12])
    s, y, z = s[keep], y[keep], z[keep]
    t = stretched(ng, blend=blend) * s[-1]
    if corner_angle is not None and s.size > 2:
        d = np.stack([np.diff(y), np.diff(z)], axis=-1)
        ang = np.abs(np.arctan2(d[1:, 0] * d[:-1, 1] - d[1:, 1] * d[:-1, 0], np.sum(d[1:] * d[:-1], axis=-1)))
        for sc in s[1:-1][ang > corner_angle]:
            j = 1 + int(np.argmin(np.abs(t[1:-1] - sc)))
            if t[j - 1] < sc < t[j + 1]:
                t[j] = sc
    return np.interp(t, s, y), np.interp(t, s, z)


def loft(xs: np.ndarray, ys: np.ndarray, zs: np.ndarray, nx: int, blend: float = 0.3,
         x_fractions: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Grid ``X, Y, Z`` (nx + 1, ng + 1) through girth-resampled stations, PCHIP along x.

    ``xs`` (n_s,) ascending station positions, ``ys, zs`` (n_s, ng + 1) their resampled contours.
    The ``nx + 1`` grid stations are cosine-blended (``blend``) between the end stations, or at the given
    ``x_fractions`` (nx + 1,) of the length from the aft end station; the keel line
    is put on y = 0 and the last girth point on z = 0.
    """
    frac = stretched(nx, blend=blend) if x_fractions is None else np.asarray(x_fractions, dtype=float)
    x = xs[0] + (xs[-1] - xs[0]) * frac
    ng = ys.shape[1] - 1
    X = np.broadcast_to(x[:, None], (nx + 1, ng + 1)).copy()
    Y = np.clip(pchip_at(xs, ys, x), 0.0, None)
    Z = np.clip(pchip_at(xs, zs, x), None, 0.0)
    Y[:, 0] = 0.0
    Z[:, -1] = 0.0
    return X, Y, Z


def _polygon_area(y: np.ndarray, z: np.ndarray) -> float:
    """Area of the half section bounded by the contour and the centre line [m^2]."""
    return 0.5 * abs(float(np.sum(y[:-1] * z[1:] - y[1:] * z[:-1])))


def hull_panel_mesh(hull, draught: float | None = None, trim: float = 0.0, *, n_x: int = 32,
                    n_girth: int = 12, tiny_area: float = 2e-3) -> PanelMesh:
    """Port-half panel mesh of a hull's underwater part from its stations.

    Parameters
    ----------
    hull : :class:`striptheory.hull.Hull`.
    draught : midship draught [m] (default the design draught). trim : [m], positive by the stern (the
        sections are cut at the local waterline and moved to z = 0, the small-trim approximation of
        :meth:`Hull.underwater_sections`).
    n_x : panels along x, tanh-graded so that the end panels are as long as the mean girth panel of
        the largest section (the end flow carries most of the surge added mass); uniform if that is
        already finer. n_girth : panels round the girth from the keel to the waterline (cosine-blended;
        contour corners sharper than 30 deg are kept as panel edges).
    tiny_area : an end station whose area is below this fraction of the largest one is collapsed to a
        point; a larger wetted end station is closed by a flat cap (transom); where the hull ends
        between two stations (dry station beyond), it closes to a point on the waterline centre line
        at the wetted end from :meth:`Hull.x_extent`.

    Returns
    -------
    PanelMesh (normals out of the hull into the water).
    """
    if int(n_x) < 2 or int(n_girth) < 2:
        raise InputError(f"{hull.origin}: panel mesh needs n_x >= 2 and n_girth >= 2, got {n_x}, {n_girth}")
    n_x, n_girth = int(n_x), int(n_girth)
    sections = hull.underwater_sections(draught, trim)
    if len(sections) < 2:
        raise InputError(f"{hull.origin}: a panel mesh needs at least 2 wetted stations, got {len(sections)}")
    x_aft, x_fwd = hull.x_extent(draught, trim)
    xs = [float(x) for x, _ in sections]
    areas = [_polygon_area(np.asarray(c.y), np.asarray(c.z)) for _, c in sections]
    a_max = max(areas)
    corner = np.radians(30.0)
    res = [resample_girth(np.asarray(c.y, float), np.asarray(c.z, float), n_girth, corner_angle=corner)
           for _, c in sections]
    ys = [r[0] for r in res]
    zs = [r[1] for r in res]
    point = np.zeros(n_girth + 1)
    caps = []
    tol = 1e-9 * max(1.0, abs(x_fwd - x_aft))
    if areas[0] < tiny_area * a_max:
        ys[0], zs[0] = point, point
    elif x_aft < xs[0] - tol:
        xs.insert(0, x_aft)
        ys.insert(0, point)
        zs.insert(0, point)
    else:
        caps.append(False)
    if areas[-1] < tiny_area * a_max:
        ys[-1], zs[-1] = point, point
    elif x_fwd > xs[-1] + tol:
        xs.append(x_fwd)
        ys.append(point)
        zs.append(point)
    else:
        caps.append(True)
    girth = max(float(np.sum(np.hypot(np.diff(c.y), np.diff(c.z)))) for _, c in sections)
    length = xs[-1] - xs[0]
    X, Y, Z = loft(np.array(xs), np.array(ys), np.array(zs), n_x,
                   x_fractions=end_graded(n_x, girth / n_girth / length))
    verts = [np.stack([X, Y, Z], axis=-1).reshape(-1, 3)]
    faces = [grid_quads(n_x, n_girth)]
    n_v = verts[0].shape[0]
    for forward in caps:
        i = -1 if forward else 0
        cv, cf = grid_cap(float(X[i, 0]), Y[i], Z[i], max(2, n_girth // 2), forward)
        verts.append(cv)
        faces.append(cf + n_v)
        n_v += cv.shape[0]
    vertices, faces = np.concatenate(verts), np.concatenate(faces)
    area = panel_areas(vertices, faces)
    faces = faces[area > 1e-10 * area.max()]
    desc = (f"{getattr(hull, 'name', 'hull')}: port half below z=0, {len(xs)} stations resampled at "
            f"{n_girth} girth panels, PCHIP along x to {n_x} panels, {len(caps)} flat end cap(s)")
    return PanelMesh(vertices, faces, desc)
