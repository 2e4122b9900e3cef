"""Fast Frank kernel: all frequencies of one section, both parities at once.

Same discretisation and equations as :func:`striptheory.sections.frank.frank_kernel` (the reference
path, kept for verification), organised for speed:

* frequency-independent work once per section: the Rankine matrices of both parities, the geometric
  variable ``w`` of every (field point, vertex) pair, the logarithm terms of the panel integrals
  (``Log(K w) = log K + Log(w)``, so their panel differences do not depend on K; stored as the even
  and odd sums of the panel and its mirror) and the panel factors ``1 / c``;
* per frequency, one F(K w) per (field point, vertex) pair and mirror, shared by the symmetric and the
  antisymmetric problems, with exp(W) E1(W) from the node table of :func:`green.expe1_fast` (the same
  table and Taylor polynomials, evaluated in real arithmetic with fused multiply-adds, the
  polynomials of a row's points in a vectorised loop; :func:`_vertex_values`);
* real matrices: the imaginary part of G, ``-2 pi Re exp(K w)``, is separable,
  ``exp(K w) = exp(K (z + i y)) exp(K (zeta - i eta))``, so the imaginary parts of the collocation and
  potential matrices of each parity are of rank one (``u v^T``); each system is solved by one real LU
  and the Sherman-Morrison formula (:func:`_solve_block`), with a complex solve of the whole system
  (:func:`_solve_fallback`, numpy) where the real part is near-singular (the section's standing-wave
  problem has a solution there);
* the lid unknowns and rows only where they are needed (``irregular="auto"``, see
  :func:`striptheory.sections.frank.lid_wave_number`);
* the kernel releases the GIL, so that sections can be solved on several threads
  (:func:`striptheory.sections.frank.solve_frank_many`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

from striptheory.sections.green import (
    _LEVEL_SCALE,
    FAST_CELLS,
    FAST_LEVEL_MAX,
    FAST_LEVEL_MIN,
    FAST_ORDER,
    expe1_left_off_table,
    rankine_segment,
)

TWO_PI = 2.0 * math.pi


#: Gauss-Legendre rule for the curved-panel corrections of nearby panels (numba freezes it at compile).
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(16)
#: Panels closer than NEAR_ARC panel lengths (mid-point distance) get the quadrature correction; farther
#: ones its two-term expansion.
NEAR_ARC = 4.0
#: Panels that turn by more than this [rad] (kappa L) are taken as under-resolved (a knuckle between
#: sparse offsets rather than a smooth arc): they keep the flat geometry and only the self term.
ARC_MAX_TURN = 0.2


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def arc_correction(py, pz, ay, az, by, bz, kappa, sy, sz):
    """``int ln|P - Q| dl`` over the circular arc through A and B (curvature ``kappa``, bulging along
    the panel normal ``(dz, -dy) / L``) minus the same over the chord, and its P-gradient; the panel
    is reflected by ``(sy, sz)`` (+-1) after the arc is built.

    Near panels (mid-point distance < NEAR_ARC L) by Gauss-Legendre quadrature of the difference,
    far ones by its expansion in the sagitta, ``(kappa L^3 / 12) d/dn_Q ln r + (kappa^2 L^3 / 24) ln r``
    at the mid-point.
    """
    ly = by - ay
    lz = bz - az
    length = math.hypot(ly, lz)
    ty = ly / length
    tz = lz / length
    ny = tz * sy
    nz = -ty * sz
    my = 0.5 * (ay + by) * sy
    mz = 0.5 * (az + bz) * sz
    tys = ty * sy
    tzs = tz * sz
    half = 0.5 * length
    dy0 = py - my
    dz0 = pz - mz
    d2 = dy0 * dy0 + dz0 * dz0
    if d2 > (NEAR_ARC * length) ** 2:
        c1 = kappa * length**3 / 12.0
        c2 = kappa * kappa * length**3 / 24.0
        rn = dy0 * ny + dz0 * nz
        v = -c1 * rn / d2 + c2 * 0.5 * math.log(d2)
        gy = -c1 * (ny / d2 - 2.0 * rn * dy0 / (d2 * d2)) + c2 * dy0 / d2
        gz = -c1 * (nz / d2 - 2.0 * rn * dz0 / (d2 * d2)) + c2 * dz0 / d2
        return v, gy, gz
    v = 0.0
    gy = 0.0
    gz = 0.0
    for g in range(_GAUSS_X.size):
        sg = half * _GAUSS_X[g]
        wg = half * _GAUSS_W[g]
        off = 0.5 * kappa * (half * half - sg * sg)
        jac = math.sqrt(1.0 + (kappa * sg) ** 2)
        cy = my + sg * tys
        cz = mz + sg * tzs
        # arc point
        dy = py - (cy + off * ny)
        dz = pz - (cz + off * nz)
        r2 = dy * dy + dz * dz
        v += wg * jac * 0.5 * math.log(r2)
        gy += wg * jac * dy / r2
        gz += wg * jac * dz / r2
        # chord point
        dy = py - cy
        dz = pz - cz
        r2 = dy * dy + dz * dz
        v -= wg * 0.5 * math.log(r2)
        gy -= wg * dy / r2
        gz -= wg * dz / r2
    return v, gy, gz


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _field_point(vy, vz, i, curv_i, arc):
    """Field point (on the arc: the chord mid-point moved out by the sagitta kappa L^2 / 8) and unit
    normal (ny, nz) of port panel ``i``."""
    py = 0.5 * (vy[i] + vy[i + 1])
    pz = 0.5 * (vz[i] + vz[i + 1])
    dy = vy[i + 1] - vy[i]
    dz = vz[i + 1] - vz[i]
    ln = math.hypot(dy, dz)
    ny = dz / ln
    nz = -dy / ln
    sag = 0.25 * curv_i * ln if arc and abs(2.0 * curv_i) <= ARC_MAX_TURN else 0.0
    return py + sag * ny, pz + sag * nz, ny, nz


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _four_images(py, pz, ay, az, by, bz, is_self, curv_j, arc):
    """Potential and gradient (v, gy, gz) at (py, pz) of the source segment (a, b) and of its images in
    z = 0 (2), in y = 0 (3) and in both (4), as 12 numbers ``v1, g1y, g1z, ..., v4, g4y, g4z``; with
    ``arc``, the circular-arc corrections of a curved panel (:func:`arc_correction`)."""
    # a typed bool, not the literal False: one compiled specialisation of rankine_segment
    off = is_self and not is_self
    v1, g1y, g1z = rankine_segment(py, pz, ay, az, by, bz, is_self)
    v2, g2y, g2z = rankine_segment(py, pz, ay, -az, by, -bz, off)
    v3, g3y, g3z = rankine_segment(py, pz, -ay, az, -by, bz, off)
    v4, g4y, g4z = rankine_segment(py, pz, -ay, -az, -by, -bz, off)
    if arc and curv_j != 0.0 and abs(2.0 * curv_j) <= ARC_MAX_TURN:
        kap = 2.0 * curv_j / math.hypot(by - ay, bz - az)
        if not is_self:
            c1, c1y, c1z = arc_correction(py, pz, ay, az, by, bz, kap, 1.0, 1.0)
            v1 += c1
            g1y += c1y
            g1z += c1z
        c2, c2y, c2z = arc_correction(py, pz, ay, az, by, bz, kap, 1.0, -1.0)
        c3, c3y, c3z = arc_correction(py, pz, ay, az, by, bz, kap, -1.0, 1.0)
        c4, c4y, c4z = arc_correction(py, pz, ay, az, by, bz, kap, -1.0, -1.0)
        v2 += c2
        g2y += c2y
        g2z += c2z
        v3 += c3
        g3y += c3y
        g3z += c3z
        v4 += c4
        g4y += c4y
        g4z += c4z
    return v1, g1y, g1z, v2, g2y, g2z, v3, g3y, g3z, v4, g4y, g4z


@njit(cache=True)
def rankine_images(vy, vz, s, w, curv, arc):
    """Rankine potential (P) and normal-derivative (D) influence matrices of the port panels with images.

    (n, n) at the port mid-points for sources on the port panels plus ``s`` times their mirrors in
    y = 0, each with an image in z = 0 of strength ``w`` (-1: phi = 0 on the free surface, the
    infinite-frequency limit; +1: rigid wall, the double body). D includes the self-influence jump pi
    and the curvature correction ``curv`` (``kappa L / 2``).

    ``arc=False``: flat panels (the self term ``curv`` only; used by the double-body sway of
    :mod:`striptheory.manoeuvring.double_body`). ``arc=True``: with ``curv`` != 0 the panels are circular
    arcs of curvature ``kappa = 2 curv / L`` through their vertices for the influence on the other
    field points (:func:`arc_correction`; the field point is the arc mid-point and the self influence
    of the arc is ``pi + kappa L / 2``), so the Rankine part converges at second order on smooth
    sections; panels turning by more than ARC_MAX_TURN stay flat (self term only).
    """
    n = vy.size - 1
    P = np.zeros((n, n))
    D = np.zeros((n, n))
    for i in range(n):
        py, pz, ny, nz = _field_point(vy, vz, i, curv[i], arc)
        for j in range(n):
            v1, g1y, g1z, v2, g2y, g2z, v3, g3y, g3z, v4, g4y, g4z = _four_images(
                py, pz, vy[j], vz[j], vy[j + 1], vz[j + 1], i == j, curv[j], arc)
            P[i, j] = (v1 + w * v2) + s * (v3 + w * v4)
            gy = (g1y + w * g2y) + s * (g3y + w * g4y)
            gz = (g1z + w * g2z) + s * (g3z + w * g4z)
            D[i, j] = gy * ny + gz * nz
        D[i, i] += math.pi + curv[i]
    return P, D


@njit(cache=True)
def rankine_hull(vy, vz, s, curv):
    """Rankine part ``ln r1 - ln r2`` (image in z = 0 of opposite strength) of the influence matrices,
    port panels plus ``s`` times their mirrors (:func:`rankine_images` with ``w = -1``, arc panels)."""
    return rankine_images(vy, vz, s, -1.0, curv, True)


#: Reflections (s_y, s_z) of the four source copies: the panel, its image in z = 0, its mirror in
#: y = 0, both (:func:`_four_images`).
_IMAGES = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])


def rankine_hull_both(vy, vz, curv):
    """:func:`rankine_hull` for both parities at once, ``(P_s, D_s, P_a, D_a)`` (s = +1 and -1), in
    numpy (it runs once per section; compiled, it took ~1.6 s of first-call compilation, issue 19).

    The same integrals as :func:`rankine_images` with ``w = -1``, ``arc=True`` (round-off apart),
    organised by vertex: ``ln r^2`` of P - V once per (field point, vertex, copy), shared by the two
    panels that meet at V; per panel the flat-segment integral ``[u ln r - u]`` plus ``h`` times the
    subtended angle (``atan2(L h, u1 u2 + h^2)``, the angle from P - V_a to P - V_b, by ``arctan`` of
    the ratio: half the cost of ``arctan2``), its gradient ``(ln r_a - ln r_b) / 2`` along and the
    angle across the panel; the self
    panel (P on the chord: h = 0, the principal value) apart. The circular-arc corrections
    (:func:`arc_correction`) as there: the two-term sagitta expansion for panels farther than NEAR_ARC
    panel lengths, the 16-point Gauss rule for the near ones (gathered).
    """
    vy = np.asarray(vy, dtype=np.float64)
    vz = np.asarray(vz, dtype=np.float64)
    curv = np.asarray(curv, dtype=np.float64)
    n = vy.size - 1
    dy = vy[1:] - vy[:-1]
    dz = vz[1:] - vz[:-1]
    ln = np.hypot(dy, dz)
    ty = dy / ln
    tz = dz / ln
    # field points on the arcs (_field_point) and their normals
    fny = dz / ln
    fnz = -dy / ln
    sag = np.where(np.abs(2.0 * curv) <= ARC_MAX_TURN, 0.25 * curv * ln, 0.0)
    py = 0.5 * (vy[:-1] + vy[1:]) + sag * fny
    pz = 0.5 * (vz[:-1] + vz[1:]) + sag * fnz
    sy = _IMAGES[:, 0, None, None]  # (4, 1, 1)
    sz = _IMAGES[:, 1, None, None]
    # P - V for every copy, field point and vertex: (4, n, n + 1)
    ry = py[None, :, None] - sy * vy[None, None, :]
    rz = pz[None, :, None] - sz * vz[None, None, :]
    lr = np.log(ry * ry + rz * rz)
    # flat segments (rankine_segment): tangent of the reflected panel, local coordinates of P
    tys = sy * ty  # (4, 1, n)
    tzs = sz * tz
    u1 = ry[:, :, :-1] * tys + rz[:, :, :-1] * tzs
    u2 = u1 - ln
    h = rz[:, :, :-1] * tys - ry[:, :, :-1] * tzs
    lr1 = lr[:, :, :-1]
    lr2 = lr[:, :, 1:]
    # the subtended angle from (P - V_a) to (P - V_b): atan2 of their cross product L h and their dot
    # product u1 u2 + h^2, by arctan of the ratio (about half the cost of arctan2) and +-pi where the
    # dot product is negative
    dot = u1 * u2 + h * h
    dh = np.arctan(ln * h / dot)
    dh += np.where(dot < 0.0, np.copysign(np.pi, h), 0.0)
    val = 0.5 * (u1 * lr1 - u2 * lr2) - ln + h * dh
    ds = 0.5 * (lr1 - lr2)
    gy = ds * tys - dh * tzs
    gz = ds * tzs + dh * tys
    # the self panel: P taken on the chord (h = 0), the tangential principal value only (the same
    # expressions with h = 0 and the angle 0)
    diag = np.arange(n)
    u1d = u1[0, diag, diag]
    u2d = u2[0, diag, diag]
    l1d = np.log(u1d * u1d)
    l2d = np.log(u2d * u2d)
    val[0, diag, diag] = 0.5 * (u1d * l1d - u2d * l2d) - ln
    dsd = 0.5 * (l1d - l2d)
    gy[0, diag, diag] = dsd * tys[0, 0]
    gz[0, diag, diag] = dsd * tzs[0, 0]
    # circular-arc corrections (arc_correction) of the curved panels, all copies but the self panel's own
    arc = (curv != 0.0) & (np.abs(2.0 * curv) <= ARC_MAX_TURN)
    if np.any(arc):
        kap = np.where(arc, 2.0 * curv / ln, 0.0)
        any_ = np.broadcast_to(arc[None, None, :], val.shape).copy()
        any_[0, diag, diag] = False
        cny = tz * sy  # normal of the reflected panel (4, 1, n)
        cnz = -ty * sz
        my = 0.5 * (vy[:-1] + vy[1:]) * sy
        mz = 0.5 * (vz[:-1] + vz[1:]) * sz
        dy0 = py[None, :, None] - my
        dz0 = pz[None, :, None] - mz
        d2 = dy0 * dy0 + dz0 * dz0
        near = d2 <= (NEAR_ARC * ln) ** 2
        far = any_ & ~near
        d2 = np.where(far, d2, 1.0)  # (the self panel's mid-point: d2 = 0, no correction)
        inv = 1.0 / d2
        c2 = np.where(far, kap * kap * ln**3 / 24.0, 0.0)
        rn = dy0 * cny + dz0 * cnz
        ac = np.where(far, kap * ln**3 / -12.0, 0.0) * inv  # -c1 / d2
        e = (c2 - 2.0 * ac * rn) * inv
        val += ac * rn + 0.5 * c2 * np.log(d2)
        gy += ac * cny + e * dy0
        gz += ac * cnz + e * dz0
        q = np.flatnonzero(any_ & near)  # flat indices into (4, n, n) (1-D takes: cheaper than 3)
        if q.size:
            j = q % n
            kj = (q // (n * n)) * n + j  # into (4, n) per copy and panel
            # in the frame of each near pair's reflected panel (origin at its chord mid-point): P at
            # (xi, eta) (eta = rn, along the normal), the chord's Gauss points at (sg, 0), the arc's at
            # (sg, off); the gradient rotated back by the panel's tangent and normal
            half = 0.5 * ln[:, None]
            sg = half * _GAUSS_X[None, :]
            wg = half * _GAUSS_W[None, :]  # (n, 16)
            off = 0.5 * kap[:, None] * (half * half - sg * sg)
            wj = wg * np.sqrt(1.0 + (kap[:, None] * sg) ** 2)
            tny = np.broadcast_to(tys, (4, 1, n)).reshape(-1)[kj]
            tnz = np.broadcast_to(tzs, (4, 1, n)).reshape(-1)[kj]
            nny = np.broadcast_to(cny, (4, 1, n)).reshape(-1)[kj]
            nnz = np.broadcast_to(cnz, (4, 1, n)).reshape(-1)[kj]
            xi = dy0.reshape(-1)[q] * tny + dz0.reshape(-1)[q] * tnz
            eta = rn.reshape(-1)[q]
            xs = xi[:, None] - sg[j]  # (near pairs, 16)
            x2 = xs * xs
            es = eta[:, None] - off[j]
            ra2 = x2 + (eta * eta)[:, None]  # P - chord point
            rb2 = x2 + es * es  # P - arc point
            wgn = wg[j]
            wjn = wj[j]
            wa = wgn / ra2
            wb = wjn / rb2
            gxi = np.einsum("pg,pg->p", wb - wa, xs)
            geta = np.einsum("pg,pg->p", wb, es) - eta * np.sum(wa, axis=1)
            dv = np.einsum("pg,pg->p", wjn, np.log(rb2)) - np.einsum("pg,pg->p", wgn, np.log(ra2))
            val.reshape(-1)[q] += 0.5 * dv
            gy.reshape(-1)[q] += gxi * tny + geta * nny
            gz.reshape(-1)[q] += gxi * tnz + geta * nnz
    # copies with the image weight w = -1 (ln r1 - ln r2), panel plus (s = +1) or minus its mirror
    pd = val[0] - val[1]
    pm = val[2] - val[3]
    gdy = gy[0] - gy[1]
    gdz = gz[0] - gz[1]
    gmy = gy[2] - gy[3]
    gmz = gz[2] - gz[3]
    d_s = (gdy + gmy) * fny[:, None] + (gdz + gmz) * fnz[:, None]
    d_a = (gdy - gmy) * fny[:, None] + (gdz - gmz) * fnz[:, None]
    self_term = math.pi + curv
    d_s[diag, diag] += self_term
    d_a[diag, diag] += self_term
    return pd + pm, d_s, pd - pm, d_a


@intrinsic
def _float_bits(typingctx, x):
    """The IEEE-754 bits of a float64 as an int64 (a bit cast, no conversion)."""
    sig = types.int64(types.float64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.int64))

    return sig, codegen


@njit(cache=True, fastmath=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def lu_factor_real(a, m, piv):
    """In-place LU factorisation with partial pivoting of the leading (m, m) block of the real ``a``
    (row interchanges as LAPACK's dgetrf, ``piv[k]`` the row swapped with row k; ``fastmath``:
    reassociated / fused sums, round-off level). The row updates
    run over slices (indices from 0, so that numba needs no negative-index check and LLVM vectorises).
    Returns False (the factorisation unfinished) for an exactly singular matrix."""
    for k in range(m):
        p = k
        best = abs(a[k, k])
        for i in range(k + 1, m):
            v = abs(a[i, k])
            if v > best:
                best = v
                p = i
        if best == 0.0:
            return False
        piv[k] = p
        if p != k:
            rk = a[k, :m]
            rp = a[p, :m]
            for j in range(m):
                t = rk[j]
                rk[j] = rp[j]
                rp[j] = t
        inv = 1.0 / a[k, k]
        rk = a[k, k + 1:m]
        for i in range(k + 1, m):
            f = a[i, k] * inv
            a[i, k] = f
            ri = a[i, k + 1:m]
            for j in range(rk.size):
                ri[j] -= f * rk[j]
    return True


@njit(cache=True, fastmath=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def lu_solve_real(a, m, piv, b, nb):
    """Solve in place ``A x_r = b[r, :m]`` for r < nb (rows of ``b``: one right-hand side each) with the
    factors of :func:`lu_factor_real`. A zero right-hand side (the imaginary part of a real normal
    velocity) is left as it is: its solution is zero."""
    for r in range(nb):
        br = b[r, :m]
        nonzero = False
        for k in range(m):
            nonzero |= br[k] != 0.0
        if not nonzero:
            continue
        for k in range(m):
            p = piv[k]
            if p != k:
                t = br[k]
                br[k] = br[p]
                br[p] = t
        for i in range(1, m):
            li = a[i, :i]
            acc = 0.0
            for j in range(i):
                acc += li[j] * br[j]
            br[i] -= acc
        for i in range(m - 1, -1, -1):
            ui = a[i, i + 1:m]
            bu = br[i + 1:m]
            acc = 0.0
            for j in range(ui.size):
                acc += ui[j] * bu[j]
            br[i] = (br[i] - acc) / a[i, i]


#: Largest accepted growth (|x| + |y t|) / |sigma| of the rank-one update in :func:`_solve_block`;
#: beyond it (the real part of the system is near-singular) the whole complex system is solved
#: (:func:`_solve_fallback`).
GROWTH_MAX = 100.0


@njit(cache=True, fastmath={"contract", "reassoc"}, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _dot(a, b):
    """``sum a[j] b[j]`` over ``a.size`` (real; reassociated: a vectorised reduction, round-off level)."""
    acc = 0.0
    for j in range(a.size):
        acc += a[j] * b[j]
    return acc


#: Node count per axis of a table level (:func:`striptheory.sections.green.expe1_table`), and the
#: floats per node (FAST_ORDER + 1 complex coefficients).
_NODES = 2 * FAST_CELLS + 1
_NODE_FLOATS = 2 * (FAST_ORDER + 1)


@njit(cache=True, fastmath={"contract"}, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _estrin(c, ur, ui):
    """``c0 + c1 u + ... + c6 u^6`` (complex c_n as float pairs in ``c``, u = ur + i ui) by Estrin's
    scheme ``(c0 + c1 u) + u^2 (c2 + c3 u) + u^4 (c4 + c5 u + c6 u^2)``, in real arithmetic."""
    u2r = ur * ur - ui * ui
    u2i = 2.0 * ur * ui
    u4r = u2r * u2r - u2i * u2i
    u4i = 2.0 * u2r * u2i
    p0r = c[0] + c[2] * ur - c[3] * ui
    p0i = c[1] + c[2] * ui + c[3] * ur
    p1r = c[4] + c[6] * ur - c[7] * ui
    p1i = c[5] + c[6] * ui + c[7] * ur
    p2r = c[8] + c[10] * ur - c[11] * ui + c[12] * u2r - c[13] * u2i
    p2i = c[9] + c[10] * ui + c[11] * ur + c[12] * u2i + c[13] * u2r
    gr = p0r + (u2r * p1r - u2i * p1i) + (u4r * p2r - u4i * p2i)
    gi = p0i + (u2r * p1i + u2i * p1r) + (u4r * p2i + u4i * p2r)
    return gr, gi


@njit(cache=True, fastmath={"contract"}, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _expe1_pair(x1, y1, x2, y2, tflat):
    """exp(W) E1(W) (real and imaginary parts) at the two points ``W = -x + i y`` on the table: the table
    path of :func:`striptheory.sections.green.expe1_fast` in real arithmetic on the flat float view
    ``tflat`` of the node table, with
    fused multiply-adds (``contract``: one rounding less per product, nothing else), two at a time
    (the same code twice side by side, which LLVM packs into vector instructions). Returns
    ``(on_table, g1r, g1i, g2r, g2i)``; ``on_table`` False if either point is off the table (x < 0,
    max(x, |y|) out of the levels): the caller evaluates those apart (a call to the general function
    here would keep LLVM from optimising the loop around it)."""
    lo1 = y1 < 0.0
    lo2 = y2 < 0.0
    ya1 = -y1 if lo1 else y1
    ya2 = -y2 if lo2 else y2
    m1 = x1 if x1 > ya1 else ya1
    m2 = x2 if x2 > ya2 else ya2
    lev1 = ((_float_bits(m1) >> 52) & 0x7FF) - 1023 - FAST_LEVEL_MIN  # floor(log2 m) - FAST_LEVEL_MIN
    lev2 = ((_float_bits(m2) >> 52) & 0x7FF) - 1023 - FAST_LEVEL_MIN
    top = FAST_LEVEL_MAX - FAST_LEVEL_MIN
    if x1 < 0.0 or x2 < 0.0 or lev1 < 0 or lev2 < 0 or lev1 > top or lev2 > top:
        return False, 0.0, 0.0, 0.0, 0.0
    sc1 = _LEVEL_SCALE[lev1]
    sc2 = _LEVEL_SCALE[lev2]
    sx1 = x1 * sc1
    sy1 = ya1 * sc1
    sx2 = x2 * sc2
    sy2 = ya2 * sc2
    ix1 = int(sx1 + 0.5)
    iy1 = int(sy1 + 0.5)
    ix2 = int(sx2 + 0.5)
    iy2 = int(sy2 + 0.5)
    g1r, g1i = _estrin(tflat[((lev1 * _NODES + iy1) * _NODES + ix1) * _NODE_FLOATS:], ix1 - sx1, sy1 - iy1)
    g2r, g2i = _estrin(tflat[((lev2 * _NODES + iy2) * _NODES + ix2) * _NODE_FLOATS:], ix2 - sx2, sy2 - iy2)
    return True, g1r, (-g1i if lo1 else g1i), g2r, (-g2i if lo2 else g2i)


@njit(cache=True, fastmath={"contract"}, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _vertex_values(kk, ep, ev, wre, wim, tflat, fdr, fdi, fmr, fmi):
    """F(K w) = exp(K w) E1(K w) + i pi sgn(Im w) exp(K w) (real and imaginary parts; sgn(0) = +1) at
    the first ``nv = fdr.size`` vertices for one field point, direct (``wre[:nv] + i wim[:nv]``) and
    mirror (``wre[h:h + nv] + i wim[h:h + nv]``, h = wre.size / 2); ``exp(K w) = ep ev`` (direct) and
    ``ep conj(ev)`` (mirror). The direct and mirror values side by side (:func:`_expe1_pair`); the few
    values off the table (tiny or huge |K w|) in a second pass by
    :func:`striptheory.sections.green.expe1_left_off_table` (Re W <= 0 here: the rest of the general
    :func:`~striptheory.sections.green.expe1_fast`, the continued fraction above all, would only add
    compilation time)."""
    epr = ep.real
    epi = ep.imag
    nv = fdr.size
    h = wre.size // 2
    off = False
    for v in range(nv):
        wdr = wre[v]
        wdi = wim[v]
        wmr = wre[h + v]
        wmi = wim[h + v]
        ok, gr, gi, hr, hi = _expe1_pair(-kk * wdr, kk * wdi, -kk * wmr, kk * wmi, tflat)
        if not ok:
            off = True
            gr = math.nan
            hr = math.nan
        evr = ev[v].real
        evi = ev[v].imag
        sd = math.pi if wdi >= 0.0 else -math.pi
        sm = math.pi if wmi >= 0.0 else -math.pi
        fdr[v] = gr - sd * (epr * evi + epi * evr)
        fdi[v] = gi + sd * (epr * evr - epi * evi)
        fmr[v] = hr - sm * (epi * evr - epr * evi)
        fmi[v] = hi + sm * (epr * evr + epi * evi)
    if off:  # one call site (compile time), direct (q even) and mirror (odd)
        for q in range(2 * nv):
            v = q >> 1
            mirror = (q & 1) == 1
            fr = fmr if mirror else fdr
            fi = fmi if mirror else fdi
            if fr[v] != fr[v]:
                qs = h + v if mirror else v
                e = ep * (ev[v].conjugate() if mirror else ev[v])
                xq = -kk * wre[qs]
                y = kk * wim[qs]
                # the pair was off the table if either point was: this one may be on it
                ok, gr, gi, _, _ = _expe1_pair(xq, y, xq, y, tflat)
                if not ok:
                    # Re W <= 0 (the setup checks it); W = 0 (a field point on a vertex) cannot occur
                    gr, gi = expe1_left_off_table(xq, abs(y))
                    if y < 0.0:
                        gi = -gi
                sg = math.pi if wim[qs] >= 0.0 else -math.pi
                fr[v] = gr - sg * e.imag
                fi[v] = gi + sg * e.real


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _panel_sums(fdr, fdi, fmr, fmi, j, ar, ai):
    """Even and odd sums (real, imaginary parts) of the panel integrals ``dF alpha`` (direct) and
    ``dF conj(alpha)`` (mirror) of the panel with vertices j, j + 1 of the vertex values F."""
    pr = fdr[j + 1] - fdr[j]
    pi_ = fdi[j + 1] - fdi[j]
    mr = fmr[j + 1] - fmr[j]
    mi = fmi[j + 1] - fmi[j]
    qdr = pr * ar - pi_ * ai
    qdi = pr * ai + pi_ * ar
    qmr = mr * ar + mi * ai
    qmi = mi * ar - mr * ai
    return qdr + qmr, qdi + qmi, qdr - qmr, qdi - qmi


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _hull_row(fdr, fdi, fmr, fmi, alr, ali, nnr, nni, ik, lps, lpa, dr_s, dr_a, pr_s, pr_a, rs, ra, ps, pa):
    """A hull row (field point with normal ``nnr + i nni = n_z + i n_y``) for the ``rs.size`` panels
    of the vertex values F (panel j: vertices j, j + 1): normal derivative ``-2 Re((n_z + i n_y) q)``
    and potential ``(log terms - 2 Re q) / K`` of the even and odd combinations q, plus the Rankine
    parts ``dr_*``, ``pr_*``. All arrays are indexed from 0 (slices), so that LLVM vectorises the loop."""
    for j in range(rs.size):
        qsr, qsi, qar, qai = _panel_sums(fdr, fdi, fmr, fmi, j, alr[j], ali[j])
        rs[j] = -2.0 * (nnr * qsr - nni * qsi) + dr_s[j]
        ra[j] = -2.0 * (nnr * qar - nni * qai) + dr_a[j]
        ps[j] = (lps[j] - 2.0 * qsr) * ik + pr_s[j]
        pa[j] = (lpa[j] - 2.0 * qar) * ik + pr_a[j]


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _lid_row(fdr, fdi, fmr, fmi, alr, ali, lps, lpa, rs, ra):
    """Row of an interior rigid-lid point: phi_z(z = 0-) = K phi - 2 pi mu = 0 at the lid mid-point
    (without the -2 pi of the diagonal), K phi = log terms - 2 Re q (as :func:`_hull_row`)."""
    for j in range(rs.size):
        qsr, qsi, qar, qai = _panel_sums(fdr, fdi, fmr, fmi, j, alr[j], ali[j])
        rs[j] = lps[j] - 2.0 * qsr
        ra[j] = lpa[j] - 2.0 * qar


@njit(cache=True)
def lid_weight(kk, lid_on, lid_full):
    """Weight of the lid solution: 0 for K < lid_on, 1 for K >= lid_full, smoothstep in between."""
    if kk >= lid_full:
        return 1.0
    if kk < lid_on:
        return 0.0
    x = (kk - lid_on) / (lid_full - lid_on)
    return x * x * (3.0 - 2.0 * x)


def _real_solve(a, b):
    """``a^-1 b`` for a real matrix ``a`` and a real or complex ``b`` (n, m): one real LU for the real
    and imaginary parts side by side (a complex ``b`` would make numpy factor ``a`` as a complex
    matrix, about four times the work); a real result if ``b`` is real or has a zero imaginary part
    (a real normal velocity: then the products with it stay real too)."""
    if not np.iscomplexobj(b):
        return np.linalg.solve(a, b)
    if not np.any(b.imag):  # a real normal velocity (the radiation modes): its real part alone
        return np.linalg.solve(a, b.real)
    m = b.shape[1]
    x = np.linalg.solve(a, np.concatenate((b.real, b.imag), axis=1))
    return x[:, :m] + 1j * x[:, m:]


def frank_fast_setup(vy, vz, curv, lid_y, rhs_s0, rhs_a0):
    """Frequency-independent part of :func:`frank_fast_kernel` for one section: the pair data passed
    to :func:`frank_fast_frequencies` and the K -> inf potentials ``phi_inf_s, phi_inf_a`` (n, n_r)
    for the right-hand sides ``rhs_s0``, ``rhs_a0`` (n, n_r). Returns ``(geometry, phi_inf_s,
    phi_inf_a)``; ``geometry`` is a tuple of arrays, only for :func:`frank_fast_frequencies`.

    Plain numpy (the Rankine matrices too, :func:`rankine_hull_both`): it runs once per section (about
    1.5 ms at 90 panels) and compiling it took seconds (issue 19)."""
    vy = np.asarray(vy, dtype=np.float64)
    vz = np.asarray(vz, dtype=np.float64)
    lid_y = np.asarray(lid_y, dtype=np.float64)
    n = vy.size - 1
    nl = lid_y.size - 1
    nf = n + nl  # field points = unknowns with the lid
    prank_s, drank_s, prank_a, drank_a = rankine_hull_both(vy, vz, curv)
    phi_inf_s = (prank_s @ _real_solve(drank_s, rhs_s0)).astype(np.complex128, copy=False)
    phi_inf_a = (prank_a @ _real_solve(drank_a, rhs_a0)).astype(np.complex128, copy=False)
    # vertices (hull then lid), panels (first vertex, 1 / (dw/dl) of the direct and mirror panel)
    if nl > 0:
        gy_ = np.concatenate((vy, lid_y))
        gz_ = np.concatenate((vz, np.zeros(nl + 1)))
    else:
        gy_ = vy.copy()
        gz_ = vz.copy()
    j = np.arange(nf)
    pa = np.where(j < n, j, j + 1).astype(np.int64)
    dy = gy_[pa + 1] - gy_[pa]
    dz = gz_[pa + 1] - gz_[pa]
    ln = np.hypot(dy, dz)
    alpha = 1.0 / (dz / ln - 1j * (dy / ln))
    # field points (hull mid-points with normals, then lid mid-points)
    fy = 0.5 * (gy_[pa] + gy_[pa + 1])
    fz = 0.5 * (gz_[pa] + gz_[pa + 1])
    hull = j < n
    fny = np.where(hull, dz / ln, 0.0)
    fnz = np.where(hull, -dy / ln, 0.0)
    # frequency-independent pair data: w (direct, mirror), log-term panel integrals (log terms of the
    # panel and its mirror, even and odd combinations)
    nv = gy_.size
    wre = np.empty((nf, 2 * nv))  # (n_f, 2 n_v): direct then mirror, real and imaginary parts apart
    wim = np.empty((nf, 2 * nv))
    wre[:, :nv] = fz[:, None] + gz_[None, :]
    wre[:, nv:] = wre[:, :nv]
    wim[:, :nv] = fy[:, None] - gy_[None, :]
    wim[:, nv:] = fy[:, None] + gy_[None, :]
    if np.any(wre > 0.0):  # the kernel's exp(W) E1(W) covers Re W <= 0 only
        raise ValueError("section panels above the waterline z = 0")
    # Log w (cut along the positive real axis: arg in [0, 2 pi); 0 at w = 0), real and imaginary parts
    # (Re w <= 0: arg w = pi + arctan(Im w / Re w) where Re w < 0, pi/2 or 3 pi/2 on Re w = 0; arctan of
    # the ratio and the logarithm of |w|^2 cost about half of arctan2 and hypot)
    r2 = wre * wre + wim * wim
    lr = 0.5 * np.log(np.where(r2 != 0.0, r2, 1.0))
    left = wre < 0.0
    la = np.where(left, np.arctan(wim / np.where(left, wre, -1.0)) + np.pi,
                  np.where(wim > 0.0, 0.5 * np.pi, np.where(wim < 0.0, 1.5 * np.pi, 0.0)))
    # panel differences times alpha (direct) and conj(alpha) (mirror), real parts
    dlr = lr[:, pa + 1] - lr[:, pa]
    dla = la[:, pa + 1] - la[:, pa]
    dlrm = lr[:, nv + pa + 1] - lr[:, nv + pa]
    dlam = la[:, nv + pa + 1] - la[:, nv + pa]
    lpd = -2.0 * (dlr * alpha.real - dla * alpha.imag)
    lpm = -2.0 * (dlrm * alpha.real + dlam * alpha.imag)
    lps = lpd + lpm  # C order: the kernel's row slices are contiguous
    lpa = lpd - lpm
    geometry = (gy_, gz_, pa, alpha, np.ascontiguousarray(alpha.real), np.ascontiguousarray(alpha.imag),
                fy, fz, fny, fnz, wre, wim, lps, lpa, prank_s, drank_s, prank_a, drank_a)
    return geometry, phi_inf_s, phi_inf_a


#: Wave numbers assembled by one call of :func:`_assemble_block` before :func:`_solve_block` solves them
#: (four (B, n_f, n_f) real matrices: ~0.3 MB per 16 wave numbers at n_f = 48 unknowns).
BLOCK = 16


def frank_fast_frequencies(geometry, n, lid_on, lid_full, kks, rhs_s, rhs_a, table, lo, hi,
                           phi_s, phi_a, h_s, h_a, weight):
    """The wave numbers ``kks[lo:hi]`` of :func:`frank_fast_kernel`: fills rows ``lo:hi`` of the outputs
    ``phi_s, phi_a`` (n_w, n, n_r), ``h_s, h_a`` (n_w, n_r) (zero on entry) and ``weight`` (n_w,).

    ``geometry`` from :func:`frank_fast_setup`; ``n`` hull panels. Each wave number is solved on its
    own, so any split of ``0:n_w`` gives the same numbers, bit for bit: long solves are called in
    chunks so that Ctrl-C is taken between two of them.

    Blocks of :data:`BLOCK` wave numbers are assembled by one compiled call (:func:`_assemble_block`)
    and solved by another (:func:`_solve_block`), both releasing the GIL: two entry points rather than
    one compiled loop calling both, because numba optimises every callee again inside each caller's
    module, and one module holding the assembly and the solves took ~4 s more to compile (issue 19).
    """
    nf = geometry[2].size
    b = max(1, min(BLOCK, hi - lo))
    mats = (np.empty((b, nf, nf)), np.empty((b, nf, nf)), np.empty((b, n, nf)), np.empty((b, n, nf)),
            np.empty((b, nf)), np.empty((b, nf)), np.empty((b, n)), np.empty((b, n)),
            np.empty((b, nf)), np.empty((b, nf)))
    fallback = np.zeros((b, 4), dtype=np.bool_)
    tflat = table.view(np.float64).ravel()  # (levels, nodes, nodes, order + 1, re / im), a view
    vertex_work = _vertex_work(geometry[0].size, nf)
    solve_work = _solve_work(nf, max(rhs_s.shape[2], rhs_a.shape[2]))
    for start in range(lo, hi, b):
        stop = min(hi, start + b)
        _assemble_block(geometry, n, lid_on, lid_full, kks, tflat, start, stop, weight, mats, vertex_work)
        _solve_block(n, kks, rhs_s, rhs_a, start, stop, weight, mats, phi_s, phi_a, h_s, h_a, fallback,
                     solve_work)
        if fallback.any():
            _solve_fallback(n, kks, rhs_s, rhs_a, start, weight, mats, phi_s, phi_a, h_s, h_a, fallback)
            fallback[:] = False


def _vertex_work(nv: int, nf: int) -> tuple:
    """Work arrays of :func:`_assemble_block` for ``nv`` vertices and ``nf`` unknowns: exp(K (zeta - i
    eta)) at the vertices (complex), the F values direct and mirror (four real), a zero row (nf). Made
    here, not in the compiled code: numba compiles its own ``np.empty`` for every array kind a kernel
    allocates (~0.7 s of a first run for the kernels of a ``rao`` run, issue 19)."""
    return (np.empty(nv, dtype=np.complex128), np.empty(nv), np.empty(nv), np.empty(nv), np.empty(nv),
            np.zeros(nf))


def _solve_work(nf: int, n_rhs: int) -> tuple:
    """Work arrays of :func:`_solve_block` for ``nf`` unknowns and up to ``n_rhs`` right-hand sides:
    the LU factors (nf, nf), the pivots (nf,) and the real right-hand sides (1 + 2 n_rhs, nf) (made in
    Python, as :func:`_vertex_work`)."""
    return np.empty((nf, nf)), np.empty(nf, dtype=np.int64), np.empty((1 + 2 * n_rhs, nf))


@njit(cache=True, nogil=True)
def _assemble_block(geometry, n, lid_on, lid_full, kks, tflat, lo, hi, weight, mats, vertex_work):
    """Lid weights ``weight[lo:hi]`` and, for each wave number ``kk`` of ``kks[lo:hi]`` (row
    ``kk - lo`` of each array of ``mats`` = rmat_s, rmat_a, pmat_s, pmat_a, u_s, u_a, up_s, up_a, v_s,
    v_a), the even and odd influence matrices for the first ``nrow`` unknowns (n: hull only;
    n + n_lid: with the lid), as real parts and rank-one imaginary parts: ``A = rmat + i u v^T``
    (nrow, nrow) collocation, ``P = pmat + i up v^T`` (n, nrow) potentials.

    The imaginary part of G, ``-2 pi Re exp(K w)``, is separable,
    ``exp(K w) = exp(K (z + i y)) exp(K (zeta - i eta))``; its panel integrals over a panel and its
    mirror are ``Re(e_P Q_j) +- Re(e_P conj Q_j)`` with ``Q_j = int_j exp(K (zeta - i eta)) dl K``:
    ``2 Re e_P Re Q_j`` (even) and ``-2 Im e_P Im Q_j`` (odd), so ``v_s = Re Q``, ``v_a = Im Q``.
    With the lid, the leading (n, n) blocks are the matrices of the plain method (same values).
    (The loop over the wave numbers is in this function, not around a per-frequency one: numba
    optimises a callee again inside each caller, which cost ~2-4 s of first-call compilation.)
    """
    (gy_, gz_, pa, alpha, alr, ali, fy, fz, fny, fnz, wre, wim, lps, lpa,
     prank_s, drank_s, prank_a, drank_a) = geometry
    nf = pa.size
    nl = nf - n
    ev, fdr, fdi, fmr, fmi, zero = vertex_work  # (_vertex_work) ev: exp(K (zeta - i eta)) at the vertices
    rm_s, rm_a, pm_s, pm_a, uu_s, uu_a, uup_s, uup_a, vv_s, vv_a = mats
    for w in range(lo, hi):
        kk = kks[w]
        x = lid_weight(kk, lid_on, lid_full) if nl > 0 else 0.0
        weight[w] = x
        blk = w - lo
        # one assembly for both methods: the plain system is the leading (n, n) block of the lid system
        nrow = nf if x > 0.0 else n
        rmat_s = rm_s[blk]
        rmat_a = rm_a[blk]
        pmat_s = pm_s[blk]
        pmat_a = pm_a[blk]
        u_s = uu_s[blk]
        u_a = uu_a[blk]
        up_s = uup_s[blk]
        up_a = uup_a[blk]
        v_s = vv_s[blk]
        v_a = vv_a[blk]
        ik = 1.0 / kk
        nvu = pa[nrow - 1] + 2
        for v in range(nvu):
            ev[v] = math.exp(kk * gz_[v]) * complex(math.cos(kk * gy_[v]), -math.sin(kk * gy_[v]))
        for j in range(nrow):
            a = pa[j]
            q = (ev[a + 1] - ev[a]) * alpha[j]
            v_s[j] = q.real
            v_a[j] = q.imag
        for i in range(nrow):
            ep = math.exp(kk * fz[i]) * complex(math.cos(kk * fy[i]), math.sin(kk * fy[i]))
            nnr = fnz[i]
            nni = fny[i]
            if i < n:
                epn = ep * complex(nnr, nni)
                u_s[i] = -2.0 * TWO_PI * epn.real
                u_a[i] = 2.0 * TWO_PI * epn.imag
                up_s[i] = -2.0 * TWO_PI * ik * ep.real
                up_a[i] = 2.0 * TWO_PI * ik * ep.imag
            else:
                u_s[i] = -2.0 * TWO_PI * ep.real
                u_a[i] = 2.0 * TWO_PI * ep.imag
            # F(K w) = exp(K w) E1(K w) + i pi sgn(Im w) exp(K w) at every vertex, direct and mirror
            _vertex_values(kk, ep, ev[:nvu], wre[i], wim[i], tflat, fdr[:nvu], fdi[:nvu], fmr[:nvu],
                           fmi[:nvu])
            # panel integrals over the hull panels (vertices j, j + 1) and the lid panels (j + 1, j + 2)
            h = n + 1  # hull vertices; lid panels from vertex h
            ve = nrow + 2  # one past the last vertex of the last unknown
            if i < n:
                _hull_row(fdr[:h], fdi[:h], fmr[:h], fmi[:h], alr, ali, nnr, nni, ik, lps[i], lpa[i],
                          drank_s[i], drank_a[i], prank_s[i], prank_a[i], rmat_s[i, :n], rmat_a[i, :n],
                          pmat_s[i, :n], pmat_a[i, :n])
                nz = nrow - n  # the lid unknowns: no Rankine part
                _hull_row(fdr[h:ve], fdi[h:ve], fmr[h:ve], fmi[h:ve], alr[n:], ali[n:], nnr, nni, ik,
                          lps[i, n:], lpa[i, n:], zero[:nz], zero[:nz], zero[:nz], zero[:nz],
                          rmat_s[i, n:nrow], rmat_a[i, n:nrow], pmat_s[i, n:nrow], pmat_a[i, n:nrow])
            else:
                _lid_row(fdr[:h], fdi[:h], fmr[:h], fmi[:h], alr, ali, lps[i], lpa[i], rmat_s[i, :n],
                         rmat_a[i, :n])
                _lid_row(fdr[h:ve], fdi[h:ve], fmr[h:ve], fmi[h:ve], alr[n:], ali[n:], lps[i, n:], lpa[i, n:],
                         rmat_s[i, n:nrow], rmat_a[i, n:nrow])
            if i >= n:
                rmat_s[i, i] -= TWO_PI
                rmat_a[i, i] -= TWO_PI


@njit(cache=True, nogil=True)
def _solve_block(n, kks, rhs_s, rhs_a, lo, hi, weight, mats, phi_s, phi_a, h_s, h_a, fallback, solve_work):
    """Solve the systems that :func:`_assemble_block` left in ``mats`` for the wave numbers
    ``kks[lo:hi]`` (plain and/or lid solution by ``weight``, even and odd) and add the potentials and
    far-field coefficients to rows ``lo:hi`` of the outputs.

    Each system ``(R + i u v^T) sigma = b``, for the port right-hand sides ``rhs`` (n, n_r) (zero on
    the lid rows) on the leading (m, m) block, adds ``c`` (the weight of the plain or lid solution)
    times the potentials ``(P + i up v^T) sigma`` and ``hf`` times the far-field sums ``v^T sigma``.
    R, P, u, v, up are real: the imaginary part of the Frank matrices is the rank-one term of the
    separable ``-2 pi i Re exp(K w)``. By Sherman-Morrison, with x = R^-1 b and y = R^-1 u (one real LU,
    1 + 2 n_r real right-hand sides, the rows of ``xr``): ``t = v^T sigma = v^T x / (1 + i v^T y)``,
    ``sigma = x - i y t``. Where R is near-singular (the standing-wave problem of the section has a
    solution at this wave number) x and y t grow and cancel: if ``(|x| + |y t|) / |sigma| > GROWTH_MAX``,
    or R is exactly singular, the system is not added here but marked in ``fallback[w - lo, q]``
    (q = 0, 1 plain even / odd, 2, 3 lid even / odd) for :func:`_solve_fallback`, which solves the
    complex system as a whole (5 of 2124 systems on the PDStrip-sized case: keeping that rare path
    out of the compiled code saves its compilation). Work space ``solve_work`` (:func:`_solve_work`):
    ``work`` (m, m), ``piv`` (m,), ``xr`` (1 + 2 n_r, m), real.
    """
    rm_s, rm_a, pm_s, pm_a, uu_s, uu_a, uup_s, uup_a, vv_s, vv_a = mats
    nf = rm_s.shape[1]
    work, piv, xr = solve_work
    for w in range(lo, hi):
        kk = kks[w]
        x = weight[w]
        blk = w - lo
        rs = rhs_s[w if rhs_s.shape[0] > 1 else 0]
        ra = rhs_a[w if rhs_a.shape[0] > 1 else 0]
        # far field H^+ = -2 pi i sum sigma_j (e_j +- conj e_j), e_j = Q_j / K: (-4 pi i / K) v_s^T sigma
        # (even), (4 pi / K) v_a^T sigma (odd)
        hf_s = complex(0.0, -2.0 * TWO_PI / kk)
        hf_a = complex(2.0 * TWO_PI / kk, 0.0)
        for q in range(4):  # (plain, lid) x (even, odd); one call site (compile time)
            m = n if q < 2 else nf
            c = 1.0 - x if q < 2 else x
            if c == 0.0:
                continue
            even = q % 2 == 0
            rmat = rm_s[blk] if even else rm_a[blk]
            u = uu_s[blk] if even else uu_a[blk]
            v = vv_s[blk] if even else vv_a[blk]
            pmat = pm_s[blk] if even else pm_a[blk]
            up = uup_s[blk] if even else uup_a[blk]
            rhs = rs if even else ra
            hf = hf_s if even else hf_a
            phi_out = phi_s[w] if even else phi_a[w]
            h_out = h_s[w] if even else h_a[w]
            nr = rhs.shape[1]
            nb = 1 + 2 * nr
            for i in range(m):
                wi = work[i, :m]
                ri = rmat[i, :m]
                for j in range(m):
                    wi[j] = ri[j]
            if not lu_factor_real(work, m, piv):  # R exactly singular: the complex system, in Python
                fallback[blk, q] = True
                continue
            for i in range(m):
                xr[0, i] = u[i]
            for r in range(nr):
                for i in range(m):
                    b = rhs[i, r] if i < n else 0j
                    xr[2 * r + 1, i] = b.real
                    xr[2 * r + 2, i] = b.imag
            lu_solve_real(work, m, piv, xr, nb)
            vm = v[:m]
            y = xr[0, :m]
            vy = _dot(vm, y)
            ymax = 0.0
            for j in range(m):
                ay = abs(y[j])
                ymax = ay if ay > ymax else ymax  # (no builtin max: its own compilation)
            grown = False
            for r in range(nr):
                xa = xr[2 * r + 1, :m]
                xb = xr[2 * r + 2, :m]
                # t = (v^T xa + i v^T xb) / (1 + i v^T y), in real arithmetic (numba's complex division
                # compiles its special cases; 1 + (v^T y)^2 >= 1 here)
                ta = _dot(vm, xa)
                tb = _dot(vm, xb)
                den = 1.0 + vy * vy
                t_re = (ta + tb * vy) / den
                t_im = (tb - ta * vy) / den
                # sigma = x - i y t, in place of x (real part in xa, imaginary part in xb)
                xmax = 0.0
                smax = 0.0
                for j in range(m):
                    sr = xa[j] + y[j] * t_im
                    si = xb[j] - y[j] * t_re
                    ax = abs(xa[j]) + abs(xb[j])
                    as_ = abs(sr) + abs(si)
                    xmax = ax if ax > xmax else xmax
                    smax = as_ if as_ > smax else smax
                    xa[j] = sr
                    xb[j] = si
                if xmax + ymax * (abs(t_re) + abs(t_im)) > GROWTH_MAX * smax:
                    grown = True
            if grown:
                fallback[blk, q] = True
                continue
            for r in range(nr):
                sa = xr[2 * r + 1, :m]
                sb = xr[2 * r + 2, :m]
                t = complex(_dot(vm, sa), _dot(vm, sb))
                h_out[r] += c * (hf * t)
                for i in range(n):
                    pi_ = pmat[i, :m]
                    phi_out[i, r] += c * complex(_dot(pi_, sa) - up[i] * t.imag,
                                                 _dot(pi_, sb) + up[i] * t.real)


def _solve_fallback(n, kks, rhs_s, rhs_a, lo, weight, mats, phi_s, phi_a, h_s, h_a, fallback):
    """The systems that :func:`_solve_block` marked in ``fallback`` (its real part R near-singular),
    solved as complex systems ``(R + i u v^T) sigma = b`` by ``np.linalg.solve`` (LAPACK's LU with
    partial pivoting: the accuracy of a direct solve) and added to the outputs as there."""
    rm_s, rm_a, pm_s, pm_a, uu_s, uu_a, uup_s, uup_a, vv_s, vv_a = mats
    nf = rm_s.shape[1]
    for blk, q in zip(*np.nonzero(fallback), strict=True):
        w = lo + int(blk)
        x = weight[w]
        m = n if q < 2 else nf
        c = 1.0 - x if q < 2 else x
        even = q % 2 == 0
        rmat, u, v, pmat, up = ((rm_s, uu_s, vv_s, pm_s, uup_s) if even else (rm_a, uu_a, vv_a, pm_a, uup_a))
        rhs = (rhs_s if even else rhs_a)
        rhs = rhs[w if rhs.shape[0] > 1 else 0]
        hf = complex(0.0, -2.0 * TWO_PI / kks[w]) if even else complex(2.0 * TWO_PI / kks[w], 0.0)
        vm = v[blk, :m]
        a = rmat[blk, :m, :m] + 1j * np.outer(u[blk, :m], vm)
        b = np.zeros((m, rhs.shape[1]), dtype=complex)
        b[:n] = rhs
        try:
            sig = np.linalg.solve(a, b)
        except np.linalg.LinAlgError:
            raise ZeroDivisionError("singular Frank system") from None
        t = vm @ sig
        (h_s if even else h_a)[w] += c * (hf * t)
        (phi_s if even else phi_a)[w] += c * (pmat[blk, :, :m] @ sig + 1j * np.outer(up[blk], t))


def frank_fast_kernel(vy, vz, curv, lid_y, lid_on, lid_full, kks, rhs_s, rhs_a, table):
    """Symmetric and antisymmetric Frank problems of one section at all wave numbers (one call:
    :func:`frank_fast_setup` then :func:`frank_fast_frequencies` over all of them).

    Parameters
    ----------
    vy, vz : (n + 1,) port hull vertices, keel -> waterline [m].
    curv : (n,) curvature corrections of the self influence.
    lid_y : (n_lid + 1,) port lid vertices on z = 0 [m]; ``n_lid = 0`` for no lid.
    lid_on, lid_full : wave numbers [1/m]: plain method for K < lid_on, lid for K >= lid_full, and in
        between the blend ``(1 - x) plain + x lid`` with the smoothstep weight x of :func:`lid_weight`
        (both 0: lid always; both inf: never).
    kks : (n_w,) wave numbers K = omega^2 / g > 0 [1/m].
    rhs_s, rhs_a : (m, n, n_r) complex normal velocities at the port mid-points of the even (sources
        +sigma on the mirror panels) and odd problems; m = 1 (same at all K) or m = n_w.
    table : node table of :func:`striptheory.sections.green.expe1_table`.

    Returns
    -------
    phi_s, phi_a : (n_w, n, n_r) potentials at the port mid-points.
    h_s, h_a : (n_w, n_r) far-field coefficients H^+ (phi ~ H^+ exp(K z + i K y), y -> +inf).
    weight : (n_w,) weight of the lid solution.
    phi_inf_s, phi_inf_a : (n, n_r) potentials of the K -> inf problem (G = ln r1 - ln r2) for the
        first right-hand sides ``rhs_s[0]``, ``rhs_a[0]``.
    """
    n = vy.size - 1
    n_w = kks.size
    geometry, phi_inf_s, phi_inf_a = frank_fast_setup(vy, vz, curv, lid_y, rhs_s[0], rhs_a[0])
    phi_s = np.zeros((n_w, n, rhs_s.shape[2]), dtype=np.complex128)
    phi_a = np.zeros((n_w, n, rhs_a.shape[2]), dtype=np.complex128)
    h_s = np.zeros((n_w, rhs_s.shape[2]), dtype=np.complex128)
    h_a = np.zeros((n_w, rhs_a.shape[2]), dtype=np.complex128)
    weight = np.zeros(n_w)
    frank_fast_frequencies(geometry, n, lid_on, lid_full, kks, rhs_s, rhs_a, table, 0, n_w,
                           phi_s, phi_a, h_s, h_a, weight)
    return phi_s, phi_a, h_s, h_a, weight, phi_inf_s, phi_inf_a
