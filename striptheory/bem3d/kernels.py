"""Potential and normal velocity of flat constant-strength source panels, vectorised in numpy.

Pure functions on plain arrays, evaluated over all (field point, panel) pairs at once (no numba: the
double body is solved once per hull, and compiling loop kernels for it cost ~2.3 s on a fresh install,
issue 19). For a flat polygon P with unit normal n (right-hand rule of its vertex order) and a field
point x, with ``I(x) = int_P dS / |x - xi|``:

* exact (Hess & Smith 1964, in the edge/solid-angle form of Newman 1986)::

      I = sum_k d_k L_k + w Omega,          grad I = -sum_k nu_k L_k + Omega n

  with, for edge k from vertex a to vertex b of length l: ``L_k = ln((r_a + r_b + l)/(r_a + r_b - l))``
  (the integral of 1/r along the edge), ``nu_k = t_k x n`` the in-plane outward edge normal, ``d_k =
  (a - x) . nu_k`` (positive when the projection of x lies inside), ``w = (x - a) . n`` the height of x
  above the plane, and ``Omega = int_P (xi - x) . n / r^3 dS`` the signed solid angle (Van Oosterom &
  Strackee 1983 on the two triangles of a quadrilateral; -2 pi just above the panel);
* far field (|x - c| > ``far_ratio`` times the panel diameter): the centroid point source ``I = A / r``,
  ``grad I = -A (x - c) / r^3`` (first moments vanish about the centroid, so the relative error is the
  quadrupole term, O((D / r)^2 / 8) < 0.5 % of an already small influence at far_ratio = 4).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

#: near pairs evaluated per block (the temporaries stay in the CPU caches)
_CHUNK = 16384


def _tri_solid_angle(a, b, c, na, nb, nc):
    """Signed solid angle of the triangles (x + a, x + b, x + c) seen from the field points x.

    ``a``, ``b``, ``c``: tuples of the three component arrays of the vertices relative to x; ``na``,
    ``nb``, ``nc`` their lengths. Degenerate triangles (or x on an edge: numerator 0, denominator
    <= 0) contribute 0 (Van Oosterom & Strackee 1983).
    """
    ax, ay, az = a
    bx, by, bz = b
    cx, cy, cz = c
    num = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)
    den = (na * nb * nc + (ax * bx + ay * by + az * bz) * nc + (ax * cx + ay * cy + az * cz) * nb
           + (bx * cx + by * cy + bz * cz) * na)
    omega = 2.0 * np.arctan2(num, den)
    omega[(num == 0.0) & (den <= 0.0)] = 0.0
    return omega


def panel_integrals_many(x, quads, normals):
    """Exact ``I`` (p,) and ``grad I`` (p, 3) of flat quadrilaterals at field points, pairwise.

    ``x`` (p, 3) field points, ``quads`` (p, 4, 3) panels, ``normals`` (p, 3) their unit right-hand
    normals: row k is the k-th point with the k-th panel. A repeated vertex (triangle) is allowed. At
    a point on a panel's plane inside it, the normal part of the gradient is 0 or +-2 pi: the caller
    replaces it by the one-sided limit it needs.
    """
    idx = np.arange(len(x))
    pot, gx, gy, gz = _pair_integrals(x[:, 0], x[:, 1], x[:, 2], idx, _edge_data(quads, normals))
    return pot, np.stack([gx, gy, gz], axis=-1)


def _edge_data(quads, normals):
    """Per-panel data of the four edges: vertices (4, 3, n), lengths (4, n), ``nu`` (4, 3, n), normals."""
    q = np.ascontiguousarray(np.transpose(quads, (1, 2, 0)))             # (4, 3, n)
    t = np.roll(q, -1, axis=0) - q                                        # edge k: vertex k -> k + 1
    ln = np.sqrt(np.sum(t * t, axis=1))                                   # (4, n)
    ok = ln >= 1e-14                                                      # repeated vertex: no edge
    t = t / np.where(ok, ln, 1.0)[:, None, :]
    nv = np.ascontiguousarray(np.asarray(normals, float).T)               # (3, n)
    nu = np.stack([t[:, 1] * nv[2] - t[:, 2] * nv[1], t[:, 2] * nv[0] - t[:, 0] * nv[2],
                   t[:, 0] * nv[1] - t[:, 1] * nv[0]], axis=1)            # t x n, in-plane outward
    nu = np.where(ok[:, None, :], nu, 0.0)                                # skipped edges add nothing
    return q, ln, nu, nv


def _pair_integrals(xx, xy, xz, j, edges):
    """``I`` and the components of ``grad I`` for field points (xx, xy, xz) (p,) and panels ``j`` (p,)."""
    q, ln, nu, nv = edges
    rel = [(q[k, 0][j] - xx, q[k, 1][j] - xy, q[k, 2][j] - xz) for k in range(4)]
    r = [np.sqrt(a * a + b * b + c * c) for a, b, c in rel]
    pot = 0.0
    gx = 0.0
    gy = 0.0
    gz = 0.0
    for k in range(4):
        lnk = ln[k][j]
        rs = r[k] + r[(k + 1) % 4]
        lk = np.log((rs + lnk) / np.maximum(rs - lnk, 1e-300))
        nux, nuy, nuz = nu[k, 0][j], nu[k, 1][j], nu[k, 2][j]
        ax, ay, az = rel[k]
        pot = pot + (ax * nux + ay * nuy + az * nuz) * lk
        gx = gx - nux * lk
        gy = gy - nuy * lk
        gz = gz - nuz * lk
    omega = (_tri_solid_angle(rel[0], rel[1], rel[2], r[0], r[1], r[2])
             + _tri_solid_angle(rel[0], rel[2], rel[3], r[0], r[2], r[3]))
    nx, ny, nz = nv[0][j], nv[1][j], nv[2][j]
    ax, ay, az = rel[0]
    pot = pot - (ax * nx + ay * ny + az * nz) * omega
    return pot, gx + omega * nx, gy + omega * ny, gz + omega * nz


def panel_integrals(x, quad, normal):
    """Exact ``I`` and ``grad I`` of one flat quadrilateral ``quad`` (4, 3) at the point ``x`` (3,).

    ``normal`` (3,) is the unit right-hand normal of the vertex order; returns ``(I, gx, gy, gz)``
    (see :func:`panel_integrals_many`).
    """
    pot, grad = panel_integrals_many(np.asarray(x, float)[None], np.asarray(quad, float)[None],
                                     np.asarray(normal, float)[None])
    return float(pot[0]), float(grad[0, 0]), float(grad[0, 1]), float(grad[0, 2])


def influence_matrices(points, field_normals, quads, normals, centroids, areas, diameters, far_ratio):
    """Potential and normal-velocity influence of unit-strength panels on field points.

    Parameters
    ----------
    points : (m, 3) field points. field_normals : (m, 3) unit vectors along which the gradient is taken.
    quads : (n, 4, 3) flat panels. normals, centroids : (n, 3). areas, diameters : (n,).
    far_ratio : beyond ``far_ratio * diameter`` from the centroid a panel acts as a point source.

    Returns
    -------
    pot : (m, n) ``I = int dS / r``; dn : (m, n) ``field_normal . grad_x I``. (The source potential of
    unit density is ``-I / (4 pi)``.)
    """
    dx = points[:, 0, None] - centroids[None, :, 0]                      # (m, n)
    dy = points[:, 1, None] - centroids[None, :, 1]
    dz = points[:, 2, None] - centroids[None, :, 2]
    r2 = dx * dx + dy * dy + dz * dz
    near = r2 <= (far_ratio * diameters[None, :]) ** 2
    fx, fy, fz = field_normals[:, 0, None], field_normals[:, 1, None], field_normals[:, 2, None]
    # far field: centroid point source (computed everywhere, the near pairs overwritten below)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.sqrt(r2)
        pot = areas[None, :] / r
        dn = -areas[None, :] * (fx * dx + fy * dy + fz * dz) / (r2 * r)
    i_all, j_all = np.nonzero(near)
    edges = _edge_data(quads, normals)
    for start in range(0, i_all.size, _CHUNK):  # chunks small enough for the CPU caches
        i = i_all[start:start + _CHUNK]
        j = j_all[start:start + _CHUNK]
        p, gx, gy, gz = _pair_integrals(points[i, 0], points[i, 1], points[i, 2], j, edges)
        pot[i, j] = p
        dn[i, j] = field_normals[i, 0] * gx + field_normals[i, 1] * gy + field_normals[i, 2] * gz
    return pot, dn


def dense_solve(a, b):
    """Solve ``a x = b`` (``a`` (n, n), ``b`` (n, k)) by LU with partial pivoting (LAPACK ``getrf``).

    A singular matrix raises ``ValueError``. The thread count of the BLAS is the user's setting
    (``OPENBLAS_NUM_THREADS``); for the few hundred unknowns here one thread takes about a millisecond.
    """
    lu, piv = scipy.linalg.lu_factor(a, check_finite=True)
    if np.any(np.diag(lu) == 0.0):
        raise ValueError("singular influence matrix")
    return scipy.linalg.lu_solve((lu, piv), b)
