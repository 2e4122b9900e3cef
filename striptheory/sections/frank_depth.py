"""Frank close-fit in water of finite depth h: the finite-depth free-surface Green function on the panels.

Same discretisation, unknowns and equations as the reference deep-water kernel
(:func:`striptheory.sections.frank.frank_kernel`: constant-strength sources on straight panels,
port/starboard parity, collocation at the mid-points, optional interior lid against the irregular
frequencies), with the Green function of finite depth (:mod:`striptheory.sections.green_finite_depth`)
split into three parts whose panel integrals are each done the robust way:

* the deep-water Green function of the same nu = omega^2 / g - Rankine part and wave part in closed
  form, exactly as the deep-water solver (:func:`striptheory.sections.frank._wave_rows`,
  :func:`striptheory.sections.frank_fast.rankine_hull`);
* ``ln r_b``, r_b the distance to the image of the source in the sea bed, in closed form
  (:func:`striptheory.sections.green.rankine_segment` on the reflected panel);
* the rest, ``G_h - G_deep - ln r_b``, regular on and near the section (its nearest singularity is
  at least 2 (h - T) away), by Gauss-Legendre on each panel (:data:`N_GAUSS` points), for all pairs of
  the section at once by one shared mu quadrature whose integrand separates into field- and
  source-point factors (:func:`depth_correction_matrices`: a matrix product; docs/finite_depth.md).
  :func:`frank_depth_kernel` (``solve_both_depth(..., reference=True)``) is the former per-pair path
  (each pair its own quadrature or John's series), kept as the reference.

The far field of G_h is ``-(pi i / (k N0)) cosh k(z+h) cosh k(zeta+h) exp(i k |y - eta|)``, so the
radiated wave is ``phi ~ H^+ cosh k(z+h) / cosh(kh) exp(i k y)`` with
``H^+ = -(pi i cosh(kh) / (k N0)) sum_j sigma_j int_j cosh k(zeta+h) (exp(-i k eta) + s exp(i k eta)) dl``;
the wave amplitude per unit displacement is ``nu H^+`` as in deep water.

The infinite-frequency problem (``phi = 0`` on z = 0, ``phi_z = 0`` on z = -h) has the closed-form
image sum ``ln|tanh(pi (w - w_s) / 4h)| - ln|tanh(pi (w - conj w_s) / 4h)|`` (w = y + i z), integrated
as the deep-water ``ln r1 - ln r2`` in closed form plus a regular rest by Gauss-Legendre
(:func:`infinite_frequency_correction`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from striptheory.sections.frank import (
    _wave_rows,
    hull_row,
    lid_row,
    panel_frame,
    wave_panel_rows,
    wave_row_buffers,
)
from striptheory.sections.frank_fast import lid_weight, rankine_hull
from striptheory.sections.green import expe1_fast, expe1_table, log_cut_positive, rankine_segment
from striptheory.sections.green_finite_depth import (
    N_FACTORS,
    N_MODES,
    correction_field_factors,
    correction_nodes,
    correction_source_factors,
    depth_correction,
    evanescent_wave_numbers,
)

#: wave numbers per compiled call of the finite-depth kernel (~0.005 s each at the default panelling,
#: the reference path ~0.15 s): Ctrl-C is taken between two calls
DEPTH_CHUNK = 4

#: Gauss points per panel for the regular part of the finite-depth Green function
N_GAUSS = 2
_GX, _GW = np.polynomial.legendre.leggauss(N_GAUSS)
_FX, _FW = np.polynomial.legendre.leggauss(6)


@njit(cache=True)
def _unknown_segment(vy, vz, lid_y, j):
    """End points (a, b) and length of unknown j: hull panel j (j < n), else lid panel j - n."""
    n = vy.size - 1
    if j < n:
        ay, az, by, bz = vy[j], vz[j], vy[j + 1], vz[j + 1]
    else:
        ay, az, by, bz = lid_y[j - n], 0.0, lid_y[j - n + 1], 0.0
    return ay, az, by, bz, math.hypot(by - ay, bz - az)


@njit(cache=True)
def _depth_rows(py, pz, vy, vz, lid_y, n_lid, s, nu, h, k, kn, pot, gy, gz):
    """Add the finite-depth parts (bottom image in closed form, the regular rest by Gauss-Legendre)
    of the influence of every unknown (hull panels, then lid panels) on the field point P."""
    n = vy.size - 1
    for j in range(n + n_lid):
        ay, az, by, bz, ln = _unknown_segment(vy, vz, lid_y, j)
        pr = 0j
        yr = 0j
        zr = 0j
        for m in range(2):  # the panel, then its mirror in y = 0 (weight s)
            sg = 1.0 if m == 0 else -1.0
            w = 1.0 if m == 0 else s
            v, vyy, vzz = rankine_segment(py, pz, sg * ay, -2.0 * h - az, sg * by, -2.0 * h - bz, False)
            pr += w * v
            yr += w * vyy
            zr += w * vzz
            for g in range(_GX.size):
                t = 0.5 * (1.0 + _GX[g])
                qy = sg * (ay + t * (by - ay))
                qz = az + t * (bz - az)
                c, cy, cz = depth_correction(py, pz, qy, qz, nu, h, k, kn)
                wg = w * 0.5 * ln * _GW[g]
                pr += wg * c
                yr += wg * cy
                zr += wg * cz
        pot[j] += pr
        gy[j] += yr
        gz[j] += zr


@njit(cache=True)
def _bottom_image_rows(py, pz, vy, bz_, lid_y, bl_, n_lid, rows):
    """Add ``ln r_b`` of every unknown (the source's image in the sea bed: the panel reflected in
    z = -h, vertices ``(vy, bz_)`` for the hull and ``(lid_y, bl_)`` for the lid, in closed form, and
    its mirror in y = 0) to the field point P for both parities: ``rows`` (2, 3, n + n_lid) complex
    (s = +1 then -1; potential, d/dy, d/dz)."""
    n = vy.size - 1
    for j in range(n + n_lid):
        if j < n:
            ay, az, by, bz = vy[j], bz_[j], vy[j + 1], bz_[j + 1]
        else:
            ay, az, by, bz = lid_y[j - n], bl_, lid_y[j - n + 1], bl_
        v1, y1, z1 = rankine_segment(py, pz, ay, az, by, bz, False)
        v2, y2, z2 = rankine_segment(py, pz, -ay, az, -by, bz, False)
        rows[0, 0, j] += v1 + v2
        rows[0, 1, j] += y1 + y2
        rows[0, 2, j] += z1 + z2
        rows[1, 0, j] += v1 - v2
        rows[1, 1, j] += y1 - y2
        rows[1, 2, j] += z1 - z2


@njit(cache=True)
def _vertex_values_fast(py, pz, vy, vz, kk, table, out_f, out_e, out_l):
    """:func:`striptheory.sections.green.wave_vertex_values` with exp(W) E1(W) from the node table
    (:func:`striptheory.sections.green.expe1_fast`, relative error < 1e-9) instead of the series."""
    for m in range(vy.shape[0]):
        kw = kk * complex(pz + vz[m], py - vy[m])
        if kw.imag == 0.0:
            kw = complex(kw.real, 0.0)
        e = np.exp(kw)
        out_e[m] = e
        sgn = 1.0 if kw.imag >= 0.0 else -1.0
        out_f[m] = expe1_fast(kw, table) + 1j * math.pi * sgn * e
        if kw.real == 0.0 and kw.imag == 0.0:
            out_l[m] = 0.0
        else:
            out_l[m] = log_cut_positive(kw)


@njit(cache=True)
def _wave_rows_both(py, pz, kk, vy, vz, lid_y, n_lid, table, fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml,
                    lml, rows):
    """The deep-water wave part of :func:`striptheory.sections.frank._wave_rows` for both parities at
    once (the vertex values of the panels and of their mirrors are shared; exp(W) E1(W) from the node
    ``table`` of :func:`striptheory.sections.green.expe1_table`): ``rows`` (2, 3, n + n_lid) complex,
    overwritten (s = +1 then -1; potential, d/dy, d/dz)."""
    _vertex_values_fast(py, pz, vy, vz, kk, table, fh, eh, lh)
    _vertex_values_fast(py, pz, -vy, vz, kk, table, fm, em, lm)
    if n_lid > 0:
        zl = np.zeros(lid_y.size)
        _vertex_values_fast(py, pz, lid_y, zl, kk, table, fl, el, ll)
        _vertex_values_fast(py, pz, -lid_y, zl, kk, table, fml, eml, lml)
    wave_panel_rows(vy, vz, n_lid, kk, fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml, 1.0, True, rows)


@njit(cache=True)
def depth_correction_matrices(fy, fz, vy, vz, lid_y, n_lid, nu, h, k):
    """The regular part ``G_h - G_deep - ln r_b`` of the influence of every unknown (hull panels, then
    lid panels; each with its mirror in y = 0, weight s) on every field point (fy, fz), both parities:
    complex (2, 3, n_f, n + n_lid) (s = +1 then -1; value, d/dy, d/dz), by :data:`N_GAUSS`-point
    Gauss-Legendre on the panels and the section's shared mu quadrature
    (:func:`striptheory.sections.green_finite_depth.correction_nodes`): two thin factor matrices and
    one matrix product per parity."""
    n = vy.size - 1
    nu_ = n + n_lid
    ng = _GX.size
    qy = np.empty(nu_ * ng)
    qz = np.empty(nu_ * ng)
    qw = np.empty(nu_ * ng)
    lens = np.empty(nu_)
    for j in range(nu_):
        ay, az, by, bz, ln = _unknown_segment(vy, vz, lid_y, j)
        lens[j] = ln
        for g in range(ng):
            t = 0.5 * (1.0 + _GX[g])
            qy[j * ng + g] = ay + t * (by - ay)
            qz[j * ng + g] = az + t * (bz - az)
            qw[j * ng + g] = 0.5 * ln * _GW[g]
    y_max = max(np.abs(qy).max(), np.abs(fy).max())
    z_span = max(fz.max(), qz.max()) - min(fz.min(), qz.min())
    mu, w, wk, wn, const = correction_nodes(nu, h, k, max(2.0 * y_max, 1e-9 * h), 2.0 * h - z_span)
    src = correction_source_factors(qy, qz, mu, nu, h, k)
    nc = src.shape[1]
    fr, fi = correction_field_factors(fy, fz, mu, w, wk, wn, nu, h, k)
    nf = fy.size
    out = np.empty((2, 3, nf, nu_), dtype=np.complex128)
    for p in range(2):
        sint = np.zeros((nc, nu_))  # the source factors integrated over the panels
        for r in range(nc):
            for j in range(nu_):
                acc = 0.0
                for g in range(ng):
                    acc += qw[j * ng + g] * src[p, r, j * ng + g]
                sint[r, j] = acc
        re = np.dot(fr[p].reshape(3 * nf, nc), sint)
        im = np.dot(fi[p].reshape(3 * nf, 2 * N_FACTORS), np.ascontiguousarray(sint[nc - 2 * N_FACTORS:]))
        out[p] = (re + 1j * im).reshape(3, nf, nu_)
    for j in range(nu_):  # the pair-independent constant, (1 + s) times: the even parity only
        for i in range(nf):
            out[0, 0, i, j] += 2.0 * const * lens[j]
    return out


@njit(cache=True)
def _far_field_row(vy, vz, lid_y, n_lid, s, k, h, out):
    """``int_j cosh k(zeta+h) cosh(kh) / N0 (exp(-i k eta) + s exp(i k eta)) dl`` for every unknown."""
    n = vy.size - 1
    q = math.exp(-2.0 * k * h)
    n0 = 0.5 * h * q + (1.0 - q * q) / (8.0 * k)  # N0 exp(-2kh)
    for j in range(n + n_lid):
        ay, az, by, bz, ln = _unknown_segment(vy, vz, lid_y, j)
        acc = 0j
        for g in range(_FX.size):
            t = 0.5 * (1.0 + _FX[g])
            ey = ay + t * (by - ay)
            ez = az + t * (bz - az)
            b = math.exp(-2.0 * k * (ez + h))
            amp = (1.0 + q) * (1.0 + b) * math.exp(k * ez) / (4.0 * n0)
            e = complex(math.cos(k * ey), -math.sin(k * ey))
            acc += 0.5 * ln * _FW[g] * amp * (e + s * e.conjugate())
        out[j] = acc


@njit(cache=True)
def _solve_modes(amat, pmat, ffar, n, nu, x, rhs, k, phi_w, hplus_w):
    """Solve the plain (hull unknowns only) and the lid system, blended with the lid weight ``x``:
    adds to ``phi_w`` (n, n_r) the potentials at the mid-points and to ``hplus_w`` (n_r,) the far-field
    coefficient."""
    n_r = rhs.shape[1]
    for mode in range(2):  # plain (hull unknowns only), then with the lid
        c = 1.0 - x if mode == 0 else x
        if c == 0.0:
            continue
        m = n if mode == 0 else nu
        b = np.zeros((m, n_r), dtype=np.complex128)
        b[:n, :] = rhs
        sigma = np.linalg.solve(np.ascontiguousarray(amat[:m, :m]), b)
        for i in range(n):
            for r in range(n_r):
                acc = 0j
                for j in range(m):
                    acc += pmat[i, j] * sigma[j, r]
                phi_w[i, r] += c * acc
        for r in range(n_r):
            acc = 0j
            for j in range(m):
                acc += ffar[j] * sigma[j, r]
            hplus_w[r] += c * complex(0.0, -math.pi / k) * acc


@njit(cache=True)
def frank_depth_kernel_fast(vy, vz, curv, lid_y, lid_on, lid_full, kks, ks, h, rhs_s, rhs_a, table):
    """Both parities of the Frank problem in water of depth ``h`` (the solver's path).

    As :func:`frank_depth_kernel` (same discretisation and equations) for s = +1 with ``rhs_s`` and
    s = -1 with ``rhs_a`` at once: the deep-water vertex values, the bottom images and the shared mu
    quadrature of the regular part (:func:`depth_correction_matrices`) serve both parities; exp(W) E1(W)
    of the deep-water part from the node ``table`` (:func:`striptheory.sections.green.expe1_table`).

    Returns
    -------
    phi_s, phi_a : (n_w, n, n_r) potentials; hplus_s, hplus_a : (n_w, n_r) far-field coefficients;
    weight : (n_w,) lid weight.
    """
    n = vy.size - 1
    n_lid_all = lid_y.size - 1
    n_w = kks.size
    prank_s, drank_s = rankine_hull(vy, vz, 1.0, curv)
    prank_a, drank_a = rankine_hull(vy, vz, -1.0, curv)
    my, mz, lny, lnz, _plen, lmy = panel_frame(vy, vz, lid_y)
    fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml = wave_row_buffers(n, lid_y.size)
    bz_ = -2.0 * h - vz  # the hull panels reflected in the sea bed; the lid's image is at z = -2h
    phi_s = np.zeros((n_w, n, rhs_s.shape[1]), dtype=np.complex128)
    phi_a = np.zeros((n_w, n, rhs_a.shape[1]), dtype=np.complex128)
    hplus_s = np.zeros((n_w, rhs_s.shape[1]), dtype=np.complex128)
    hplus_a = np.zeros((n_w, rhs_a.shape[1]), dtype=np.complex128)
    weight = np.zeros(n_w)
    for w in range(n_w):
        kk = kks[w]
        k = ks[w]
        x = lid_weight(kk, lid_on, lid_full) if n_lid_all > 0 else 0.0
        weight[w] = x
        n_lid = n_lid_all if x > 0.0 else 0
        nu = n + n_lid
        fy = np.concatenate((my, lmy[:n_lid]))
        fz = np.concatenate((mz, np.zeros(n_lid)))
        corr = depth_correction_matrices(fy, fz, vy, vz, lid_y, n_lid, kk, h, k)
        amat_s = np.zeros((nu, nu), dtype=np.complex128)
        amat_a = np.zeros((nu, nu), dtype=np.complex128)
        pmat_s = np.zeros((n, nu), dtype=np.complex128)
        pmat_a = np.zeros((n, nu), dtype=np.complex128)
        rows = np.empty((2, 3, nu), dtype=np.complex128)
        for i in range(nu):
            py = fy[i]
            pz = fz[i]
            _wave_rows_both(py, pz, kk, vy, vz, lid_y, n_lid, table, fh, eh, lh, fm, em, lm, fl, el, ll, fml,
                            eml, lml, rows)
            _bottom_image_rows(py, pz, vy, bz_, lid_y, -2.0 * h, n_lid, rows)
            rows += corr[:, :, i, :]
            if i < n:
                hull_row(amat_s, pmat_s, i, rows[0, 0], rows[0, 1], rows[0, 2], lny[i], lnz[i], nu, prank_s,
                         drank_s)
                hull_row(amat_a, pmat_a, i, rows[1, 0], rows[1, 1], rows[1, 2], lny[i], lnz[i], nu, prank_a,
                         drank_a)
            else:  # G_h obeys G_z = K G on z = 0 as the deep-water G does
                lid_row(amat_s, i, kk, rows[0, 0], nu)
                lid_row(amat_a, i, kk, rows[1, 0], nu)
        ffar = np.zeros(nu, dtype=np.complex128)
        _far_field_row(vy, vz, lid_y, n_lid, 1.0, k, h, ffar)
        _solve_modes(amat_s, pmat_s, ffar, n, nu, x, rhs_s, k, phi_s[w], hplus_s[w])
        _far_field_row(vy, vz, lid_y, n_lid, -1.0, k, h, ffar)
        _solve_modes(amat_a, pmat_a, ffar, n, nu, x, rhs_a, k, phi_a[w], hplus_a[w])
    return phi_s, phi_a, hplus_s, hplus_a, weight


@njit(cache=True)
def frank_depth_kernel(vy, vz, curv, lid_y, lid_on, lid_full, kks, ks, h, s, rhs):
    """Symmetric (s = +1) or antisymmetric (s = -1) Frank problem in water of depth ``h``, the regular
    part of G_h pair by pair (:func:`_depth_rows`: each field point / Gauss point pair its own adaptive
    mu quadrature or John's series; some 10-30 times slower than :func:`frank_depth_kernel_fast`,
    kept as its reference).

    Parameters as :func:`striptheory.sections.frank.frank_kernel`, plus ``ks`` (n_w,) the finite-depth
    wave numbers (``k tanh(kh) = K``), ``h`` [m] and the lid blend ``lid_on``, ``lid_full`` of
    :func:`striptheory.sections.frank_fast.lid_weight` (``lid_y`` has at least one panel).

    Returns
    -------
    phi : (n_w, n, n_r) potential at the port mid-points; hplus : (n_w, n_r) far-field coefficient
    (``phi ~ H^+ cosh k(z+h) / cosh(kh) exp(i k y)``, y -> +inf); weight : (n_w,) lid weight.
    """
    n = vy.size - 1
    n_lid_all = lid_y.size - 1
    n_r = rhs.shape[1]
    n_w = kks.size
    prank, drank = rankine_hull(vy, vz, s, curv)
    my, mz, lny, lnz, _plen, lmy = panel_frame(vy, vz, lid_y)
    fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml = wave_row_buffers(n, lid_y.size)
    phi = np.zeros((n_w, n, n_r), dtype=np.complex128)
    hplus = np.zeros((n_w, n_r), dtype=np.complex128)
    weight = np.zeros(n_w)
    for w in range(n_w):
        kk = kks[w]
        k = ks[w]
        kn = evanescent_wave_numbers(kk, h, N_MODES)
        x = lid_weight(kk, lid_on, lid_full) if n_lid_all > 0 else 0.0
        weight[w] = x
        n_lid = n_lid_all if x > 0.0 else 0
        nu = n + n_lid
        amat = np.zeros((nu, nu), dtype=np.complex128)
        pmat = np.zeros((n, nu), dtype=np.complex128)
        for i in range(n):
            pot, gy, gz = _wave_rows(my[i], mz[i], kk, s, vy, vz, lid_y, n_lid,
                                     fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml)
            _depth_rows(my[i], mz[i], vy, vz, lid_y, n_lid, s, kk, h, k, kn, pot, gy, gz)
            hull_row(amat, pmat, i, pot, gy, gz, lny[i], lnz[i], nu, prank, drank)
        for i in range(n_lid):
            pot, gy, gz = _wave_rows(lmy[i], 0.0, kk, s, vy, vz, lid_y, n_lid,
                                     fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml)
            _depth_rows(lmy[i], 0.0, vy, vz, lid_y, n_lid, s, kk, h, k, kn, pot, gy, gz)
            lid_row(amat, n + i, kk, pot, nu)  # G_h obeys G_z = K G on z = 0 as the deep-water G does
        ffar = np.zeros(nu, dtype=np.complex128)
        _far_field_row(vy, vz, lid_y, n_lid, s, k, h, ffar)
        _solve_modes(amat, pmat, ffar, n, nu, x, rhs, k, phi[w], hplus[w])
    return phi, hplus, weight


@njit(cache=True)
def _log_tanh_ratio(d, a):
    """``log(tanh(a d) / (a d))`` and its d-derivative ``2a / sinh(2 a d) - 1/d`` (complex d), by their
    series where a d is small (the two terms cancel there)."""
    u = a * d
    if abs(u) < 0.05:
        u2 = u * u
        val = u2 * (-1.0 / 3.0 + u2 * (7.0 / 90.0 - u2 * 62.0 / 2835.0))
        der = a * u * (-2.0 / 3.0 + u2 * (14.0 / 45.0 - u2 * 124.0 / 945.0))
        return val, der
    return np.log(np.tanh(u) / u), 2.0 * a / np.sinh(2.0 * u) - 1.0 / d


@njit(cache=True)
def infinite_frequency_corrections(vy, vz, h):
    """Potential (P) and normal-derivative (D) influence corrections (n, n) of the omega -> inf problem
    in depth h (phi = 0 on z = 0, phi_z = 0 on z = -h), to be added to those of ``ln r1 - ln r2``, for
    both parities: ``(P_s, D_s, P_a, D_a)`` (s = +1, then -1).

    The image system of that problem (period 4h, alternating signs) sums to
    ``G = ln|tanh(a (w - w_s))| - ln|tanh(a (w - conj w_s))|``, a = pi / (4h), w = y + i z; minus the deep
    limit ``ln r1 - ln r2`` it is regular on the section, integrated by Gauss-Legendre (N_GAUSS points)."""
    n = vy.size - 1
    a = math.pi / (4.0 * h)
    out = np.zeros((2, 2, n, n))  # (panel, mirror) x (P, D)
    for i in range(n):
        py = 0.5 * (vy[i] + vy[i + 1])
        pz = 0.5 * (vz[i] + vz[i + 1])
        ln_i = math.hypot(vy[i + 1] - vy[i], vz[i + 1] - vz[i])
        ny = (vz[i + 1] - vz[i]) / ln_i
        nz = -(vy[i + 1] - vy[i]) / ln_i
        for j in range(n):
            ln = math.hypot(vy[j + 1] - vy[j], vz[j + 1] - vz[j])
            for m in range(2):
                sg = 1.0 if m == 0 else -1.0
                pv = 0.0
                dv = 0.0
                for g in range(_GX.size):
                    t = 0.5 * (1.0 + _GX[g])
                    qy = sg * (vy[j] + t * (vy[j + 1] - vy[j]))
                    qz = vz[j] + t * (vz[j + 1] - vz[j])
                    v1, d1 = _log_tanh_ratio(complex(py - qy, pz - qz), a)
                    v2, d2 = _log_tanh_ratio(complex(py - qy, pz + qz), a)
                    wg = 0.5 * ln * _GW[g]
                    pv += wg * (v1.real - v2.real)
                    # grad Re f(w) = (Re f', -Im f') for w = y + i z
                    dv += wg * ((d1.real - d2.real) * ny - (d1.imag - d2.imag) * nz)
                out[m, 0, i, j] = pv
                out[m, 1, i, j] = dv
    return out[0, 0] + out[1, 0], out[0, 1] + out[1, 1], out[0, 0] - out[1, 0], out[0, 1] - out[1, 1]


@njit(cache=True)
def infinite_frequency_correction(vy, vz, s, h):
    """The parity ``s`` of :func:`infinite_frequency_corrections`: (P, D)."""
    p_s, d_s, p_a, d_a = infinite_frequency_corrections(vy, vz, h)
    return (p_s, d_s) if s > 0.0 else (p_a, d_a)


@njit(cache=True)
def frank_depth_kernel_inf(vy, vz, curv, h, rhs_s, rhs_a):
    """The omega -> inf problem in depth h, both parities: potentials (n, n_r) at the port mid-points
    for the real right-hand sides ``rhs_s`` (s = +1) and ``rhs_a`` (s = -1)."""
    p_s, d_s, p_a, d_a = infinite_frequency_corrections(vy, vz, h)
    out = []
    for s, pc, dc, rhs in ((1.0, p_s, d_s, rhs_s), (-1.0, p_a, d_a, rhs_a)):
        prank, drank = rankine_hull(vy, vz, s, curv)
        sigma = np.linalg.solve(drank + dc, rhs)
        out.append((prank + pc) @ sigma)
    return out[0], out[1]


def solve_both_depth(panels, wave_numbers, rhs_s, rhs_a, lid_from, curv, water_depth: float, g: float,
                     reference: bool = False):
    """The even and odd problems in water of depth ``water_depth``, returning what
    :func:`striptheory.sections.frank.solve_both` returns (potentials, far-field coefficients, lid
    weight, the K -> inf potentials in depth h). ``rhs``: (n, n_r) port normal velocities;
    ``reference``: the per-pair quadrature of the regular part (:func:`frank_depth_kernel`, for
    verification) instead of :func:`frank_depth_kernel_fast`."""
    from striptheory.waves import finite_depth_wave_number

    kk = np.ascontiguousarray(wave_numbers, dtype=float)
    omega = np.sqrt(kk * g)
    ks = np.ascontiguousarray(finite_depth_wave_number(omega, water_depth, g), dtype=float)
    lid_y = panels.lid_y if panels.lid_y.size > 1 else np.array([0.0, float(panels.vy[-1])])
    from striptheory.interrupts import compiled_section

    h = float(water_depth)
    lid_on, lid_full = float(lid_from[0]), float(lid_from[1])
    r_s, r_a = (np.ascontiguousarray(np.asarray(r, dtype=np.complex128).reshape(panels.n, -1))
                for r in (rhs_s, rhs_a))
    geo = (panels.vy, panels.vz, curv, lid_y, lid_on, lid_full)
    table = expe1_table()
    parts = []
    for lo in range(0, kk.size, DEPTH_CHUNK):  # each wave number on its own: Ctrl-C between chunks
        sl = slice(lo, lo + DEPTH_CHUNK)
        with compiled_section():
            if reference:
                ps, hs, weight = frank_depth_kernel(*geo, kk[sl], ks[sl], h, 1.0, r_s)
                pa, ha, _ = frank_depth_kernel(*geo, kk[sl], ks[sl], h, -1.0, r_a)
                parts.append((ps, pa, hs, ha, weight))
            else:
                parts.append(frank_depth_kernel_fast(*geo, kk[sl], ks[sl], h, r_s, r_a, table))
    phi_s, phi_a, h_s, h_a, weight = (np.concatenate([p[i] for p in parts]) for i in range(5))
    ri = [np.ascontiguousarray(np.concatenate((r.real, r.imag), axis=1)) for r in (r_s, r_a)]
    with compiled_section():
        inf_s, inf_a = frank_depth_kernel_inf(panels.vy, panels.vz, curv, h, ri[0], ri[1])
    inf_s = inf_s[:, :r_s.shape[1]] + 1j * inf_s[:, r_s.shape[1]:]
    inf_a = inf_a[:, :r_a.shape[1]] + 1j * inf_a[:, r_a.shape[1]:]
    return phi_s, phi_a, h_s, h_a, weight, inf_s, inf_a
