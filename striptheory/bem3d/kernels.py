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

#: (field point, panel) pairs per block of rows (the temporaries stay in the CPU caches)
_BLOCK = 16384
#: exact (near) pairs per call of the closed-form integrals
_CHUNK = 8192


def _half_angle(num, den):
    """``2 atan2(num, den)``, the solid angle of a triangle from Van Oosterom & Strackee's (1983)
    ``tan(Omega / 2) = num / den``; a degenerate triangle (or x on its edge: num 0, den <= 0) gives 0."""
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
    pot, gx, gy, gz = _pair_integrals(x[:, 0], x[:, 1], x[:, 2], None, idx, _edge_data(quads, normals))
    return pot, np.stack([gx, gy, gz], axis=-1)


def _edge_data(quads, normals):
    """Per-panel data: vertices (4, 3, n), edge lengths (4, n), ``nu`` (4, 3, n), normals (3, n), twice
    the triangle areas."""
    q = np.ascontiguousarray(np.transpose(quads, (1, 2, 0)))             # (4, 3, n)
    t = np.roll(q, -1, axis=0) - q                                        # edge k: vertex k -> k + 1
    ln = np.sqrt(np.sum(t * t, axis=1))                                   # (4, n)
    ok = ln >= 1e-14                                                      # repeated vertex: no edge
    t = t / np.where(ok, ln, 1.0)[:, None, :]
    nv = np.ascontiguousarray(np.asarray(normals, float).T)               # (3, n)
    nu = np.stack([t[:, 1] * nv[2] - t[:, 2] * nv[1], t[:, 2] * nv[0] - t[:, 0] * nv[2],
                   t[:, 0] * nv[1] - t[:, 1] * nv[0]], axis=1)            # t x n, in-plane outward
    nu = np.where(ok[:, None, :], nu, 0.0)                                # skipped edges add nothing
    # twice the signed areas of the triangles (0, 1, 2) and (0, 2, 3): the triple product of
    # Van Oosterom & Strackee's numerator is -2 A w for a flat panel (w the height of x above it)
    e1, e2, e3 = q[1] - q[0], q[2] - q[0], q[3] - q[0]
    twice = [np.sum(np.stack([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                              u[0] * v[1] - u[1] * v[0]]) * nv, axis=0) for u, v in ((e1, e2), (e2, e3))]
    return q, ln, nu, nv, twice


def _pair_integrals(xx, xy, xz, fn, j, edges):
    """``I`` and ``fn . grad I`` for field points (xx, xy, xz) (p,), directions ``fn`` (p, 3) and
    panels ``j`` (p,); ``fn`` None: ``I`` and the three components of ``grad I``."""
    q, ln, nu, nv, twice = edges
    rel = [(q[k, 0][j] - xx, q[k, 1][j] - xy, q[k, 2][j] - xz) for k in range(4)]
    r = [np.sqrt(a * a + b * b + c * c) for a, b, c in rel]
    lks = []
    pot = 0.0
    for k in range(4):
        lnk = ln[k][j]
        rs = r[k] + r[(k + 1) % 4]
        lk = np.log((rs + lnk) / np.maximum(rs - lnk, 1e-300))
        ax, ay, az = rel[k]
        pot = pot + (ax * nu[k, 0][j] + ay * nu[k, 1][j] + az * nu[k, 2][j]) * lk
        lks.append(lk)
    nx, ny, nz = nv[0][j], nv[1][j], nv[2][j]
    ax, ay, az = rel[0]
    w = -(ax * nx + ay * ny + az * nz)                     # height of x above the panel's plane
    dots = {}
    for u, v in ((0, 1), (0, 2), (1, 2), (0, 3), (2, 3)):
        (ux, uy, uz), (vx, vy, vz) = rel[u], rel[v]
        dots[u, v] = ux * vx + uy * vy + uz * vz
    r0, r1, r2, r3 = r
    omega = (_half_angle(-twice[0][j] * w,
                         r0 * r1 * r2 + dots[0, 1] * r2 + dots[0, 2] * r1 + dots[1, 2] * r0)
             + _half_angle(-twice[1][j] * w,
                           r0 * r2 * r3 + dots[0, 2] * r3 + dots[0, 3] * r2 + dots[2, 3] * r0))
    pot = pot + w * omega
    if fn is None:
        grads = []
        for c, nc in enumerate((nx, ny, nz)):
            g = omega * nc
            for k in range(4):
                g = g - nu[k, c][j] * lks[k]
            grads.append(g)
        return (pot, *grads)
    fx, fy, fz = fn[:, 0], fn[:, 1], fn[:, 2]
    d = omega * (fx * nx + fy * ny + fz * nz)
    for k in range(4):
        d = d - (fx * nu[k, 0][j] + fy * nu[k, 1][j] + fz * nu[k, 2][j]) * lks[k]
    return pot, d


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
    m, n = points.shape[0], centroids.shape[0]
    points = np.ascontiguousarray(points, dtype=float)
    field_normals = np.ascontiguousarray(field_normals, dtype=float)
    centroids = np.ascontiguousarray(centroids, dtype=float)
    pot = np.empty((m, n))
    dn = np.empty((m, n))
    edges = _edge_data(quads, normals)
    ct = np.ascontiguousarray(centroids.T)
    cc = np.einsum("ni,ni->n", centroids, centroids)
    pp = np.einsum("mi,mi->m", points, points)
    fp = np.einsum("mi,mi->m", field_normals, points)
    reach2 = (far_ratio * np.asarray(diameters, float)) ** 2
    # candidates for the exact integrals: |x - c|^2 from the expansion (rounding ~1e-16 |x|^2) with a
    # margin, then decided on the differences (the same pairs as the direct distance would pick)
    margin = reach2 * (1.0 + 1e-9) + 1e-12 * (pp.max(initial=0.0) + cc.max(initial=0.0))
    rows = max(1, _BLOCK // max(n, 1))
    near_i, near_j = [np.empty(0, int)], [np.empty(0, int)]
    for r0 in range(0, m, rows):  # blocks of rows small enough for the CPU caches
        r1 = min(m, r0 + rows)
        r2 = pp[r0:r1, None] + cc - 2.0 * (points[r0:r1] @ ct)
        # far field: the centroid point source (everywhere; the near pairs overwritten below)
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.sqrt(r2)
            pot[r0:r1] = areas / r
            dn[r0:r1] = areas * (field_normals[r0:r1] @ ct - fp[r0:r1, None]) / (r2 * r)
        i, j = np.nonzero(r2 <= margin)
        near_i.append(i + r0)
        near_j.append(j)
    i_all = np.concatenate(near_i)
    j_all = np.concatenate(near_j)
    d = points[i_all] - centroids[j_all]
    keep = np.einsum("pi,pi->p", d, d) <= reach2[j_all]
    i_all, j_all = i_all[keep], j_all[keep]
    for start in range(0, i_all.size, _CHUNK):  # the exact integrals, a block of pairs at a time
        i = i_all[start:start + _CHUNK]
        j = j_all[start:start + _CHUNK]
        p, d = _pair_integrals(points[i, 0], points[i, 1], points[i, 2], field_normals[i], j, edges)
        pot[i, j] = p
        dn[i, j] = d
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
