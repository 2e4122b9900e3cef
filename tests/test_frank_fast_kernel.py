"""The fast Frank kernel (frank_fast: real matrices, rank-one imaginary part, Sherman-Morrison) against
a direct numpy transcription of the Frank equations in complex arithmetic (the formulas of the module
docstrings of frank.py and green.py, written here independently of the kernel), with the same tabulated
exp(W) E1(W) (green.expe1_fast), to 1e-10; also at a wave number where the real part of the system is
singular (the kernel must fall back to a complex solve there); the small-|W| series against scipy."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import exp1

from striptheory.sections import frank
from striptheory.sections.frank_fast import frank_fast_kernel, lid_weight, rankine_hull_both
from striptheory.sections.green import FAST_LEVEL_MIN, expe1_fast_vec, expe1_table
from striptheory.sections.lewis import lewis_contour

TWO_PI = 2.0 * np.pi


def _log_cut(w):
    """log w with the branch cut on the positive real axis (arg in [0, 2 pi))."""
    return np.log(np.abs(w)) + 1j * np.mod(np.angle(w), TWO_PI)


def _wave_f(kw):
    """F(W) = exp(W) [E1(W) + i pi sgn(Im W)] (Im W = 0 taken as +0), E1 from the node table."""
    sgn = np.where(kw.imag >= 0.0, 1.0, -1.0)
    return expe1_fast_vec(kw) + 1j * np.pi * sgn * np.exp(kw)


def _matrices(panels, curv, kk, with_lid):
    """Complex collocation (A) and potential (P) matrices of the even (s = +1) and odd (s = -1) problems
    and the far-field vectors E (H^+ = -2 pi i E^T sigma), straight from the equations:

    G = ln r1 - ln r2 - 2 Re F(K w) - 2 pi i Re exp(K w), w = (z + zeta) + i (y - eta); along a panel
    dw/dl = c (unit), d F(K w)/dw = K F - 1/w, so int F dl = [F + Log w] / (K c),
    int exp(K w) dl = [exp(K w)] / (K c) and d/dn = (n_z + i n_y) d/dw at the field point.
    """
    n = panels.n
    vy, vz = panels.vy, panels.vz
    # unknown panels: hull, then (with the lid) the lid on z = 0; vertices a -> b
    ay, az, by, bz = vy[:-1], vz[:-1], vy[1:], vz[1:]
    if with_lid:
        ly = panels.lid_y
        ay, az = np.concatenate([ay, ly[:-1]]), np.concatenate([az, 0 * ly[:-1]])
        by, bz = np.concatenate([by, ly[1:]]), np.concatenate([bz, 0 * ly[1:]])
    nu = ay.size
    length = np.hypot(by - ay, bz - az)
    c = ((bz - az) - 1j * (by - ay)) / length  # dw/dl of the panel; its mirror: conj(c)
    # field points: hull mid-points with normals, then lid mid-points
    py, pz = 0.5 * (ay + by), 0.5 * (az + bz)
    nn = (-(by - ay) + 1j * (bz - az)) / length  # n_z + i n_y, normal (n_y, n_z) = (dz, -dy) / L
    mats = {}
    for s in (1.0, -1.0):
        wave_pot = np.zeros((nu, nu), dtype=complex)
        wave_dn = np.zeros((nu, nu), dtype=complex)
        far = np.zeros(nu, dtype=complex)
        for sign_y, cj in ((1.0, c), (-1.0, c.conj())):  # the panel and its mirror in y = 0
            weight = 1.0 if sign_y > 0 else s
            wa = (pz[:, None] + az[None]) + 1j * (py[:, None] - sign_y * ay[None])
            wb = (pz[:, None] + bz[None]) + 1j * (py[:, None] - sign_y * by[None])
            fa, fb = _wave_f(kk * wa), _wave_f(kk * wb)
            ea, eb = np.exp(kk * wa), np.exp(kk * wb)
            int_f = (fb + _log_cut(wb) - fa - _log_cut(wa)) / (kk * cj[None])
            int_e = (eb - ea) / (kk * cj[None])
            wave_pot += weight * (-2.0 * int_f.real - TWO_PI * 1j * int_e.real)
            dn_f = nn[:, None] * (fb - fa) / cj[None]
            dn_e = nn[:, None] * (eb - ea) / cj[None]
            wave_dn += weight * (-2.0 * dn_f.real - TWO_PI * 1j * dn_e.real)
            ez = np.exp(kk * (bz - 1j * sign_y * by)) - np.exp(kk * (az - 1j * sign_y * ay))
            far += weight * ez / (kk * cj)
        p_rank_s, d_rank_s, p_rank_a, d_rank_a = rankine_hull_both(vy, vz, curv)
        prank, drank = (p_rank_s, d_rank_s) if s > 0 else (p_rank_a, d_rank_a)
        amat = wave_dn.copy()
        amat[:n, :n] += drank
        pmat = wave_pot[:n].copy()
        pmat[:, :n] += prank
        # lid rows: K phi - 2 pi mu = 0 at the lid mid-points (there ln r1 - ln r2 = 0)
        amat[n:] = kk * wave_pot[n:]
        amat[n:, n:] -= TWO_PI * np.eye(nu - n)
        mats[s] = (amat, pmat, far)
    return mats


def _direct(panels, curv, kks, rhs_s, rhs_a, lid_on, lid_full):
    """phi_s, phi_a, h_s, h_a of the blend (1 - x) plain + x lid by np.linalg.solve."""
    n = panels.n
    out = [[], [], [], []]
    for kk in kks:
        x = lid_weight(kk, lid_on, lid_full)
        res = [0.0, 0.0, 0.0, 0.0]
        for with_lid, cw in ((False, 1.0 - x), (True, x)):
            if cw == 0.0:
                continue
            mats = _matrices(panels, curv, kk, with_lid)
            for k, (s, rhs) in enumerate(((1.0, rhs_s), (-1.0, rhs_a))):
                amat, pmat, far = mats[s]
                b = np.zeros((amat.shape[0], rhs.shape[1]), dtype=complex)
                b[:n] = rhs
                sig = np.linalg.solve(amat, b)
                res[k] = res[k] + cw * (pmat @ sig)
                res[2 + k] = res[2 + k] + cw * (-TWO_PI * 1j * far @ sig)
        for k in range(4):
            out[k].append(res[k])
    return [np.array(o) for o in out]


def _section(n_panels=24):
    c = lewis_contour(1.0, 0.8, 0.85, n=40, name="lewis test section")
    om = np.array([0.5, 5.0])
    _, _, panels, nrm, curv = frank._prepare(c, om, 1025.0, 9.81, n_panels, "curvature", "auto", None,
                                              True, "fast")
    rhs_s = nrm[:, 1].astype(complex).reshape(panels.n, 1)
    rhs_a = nrm[:, [0, 2]].astype(complex)
    return c, panels, curv, rhs_s, rhs_a


def _fast(panels, curv, kks, rhs_s, rhs_a, lid_on, lid_full):
    out = frank_fast_kernel(panels.vy, panels.vz, curv, panels.lid_y, lid_on, lid_full,
                            np.ascontiguousarray(kks, dtype=float), np.ascontiguousarray(rhs_s[None]),
                            np.ascontiguousarray(rhs_a[None]), expe1_table())
    return out[:4], out[4]


def _assert_close(fast, ref, tol):
    for name, a, b in zip(("phi_s", "phi_a", "h_s", "h_a"), fast, ref, strict=True):
        scale = np.abs(b).reshape(b.shape[0], -1).max(axis=1)
        err = np.abs(a - b).reshape(b.shape[0], -1).max(axis=1) / scale
        assert np.all(err < tol), (name, err.max())


def test_fast_kernel_equals_a_direct_complex_solve_of_the_frank_equations():
    c, panels, curv, rhs_s, rhs_a = _section()
    k_lid = frank.lid_wave_number(c)
    # long waves (|K w| below the table: the series), plain method, the blend band, the lid, short waves
    kks = np.array([2e-3, 0.05, 0.4, 0.6 * k_lid, 0.85 * k_lid, 1.5 * k_lid, 6.0])
    lid_on, lid_full = frank.lid_wave_number(c, frank.LID_BLEND), k_lid
    fast, weight = _fast(panels, curv, kks, rhs_s, rhs_a, lid_on, lid_full)
    assert np.any((weight > 0) & (weight < 1)) and weight[-1] == 1.0 and weight[0] == 0.0
    ref = _direct(panels, curv, kks, rhs_s, rhs_a, lid_on, lid_full)
    _assert_close(fast, ref, 1e-10)


def test_fast_kernel_where_the_real_part_of_the_system_is_singular():
    # the standing-wave (real) part of the even system is singular at discrete wave numbers; there the
    # Sherman-Morrison solve of the kernel cancels and it must solve the complex system directly
    c, panels, curv, rhs_s, rhs_a = _section()

    def det_real(kk):
        amat = _matrices(panels, curv, kk, False)[1.0][0]
        return np.linalg.slogdet(amat.real)[0] * np.exp(np.linalg.slogdet(amat.real)[1] / amat.shape[0])

    grid = np.linspace(0.3, 8.0, 60)
    d = np.array([det_real(k) for k in grid])
    flips = np.nonzero(np.sign(d[1:]) != np.sign(d[:-1]))[0]
    assert flips.size > 0, "no singular wave number of the real part in the scanned band"
    k_star = brentq(det_real, grid[flips[0]], grid[flips[0] + 1], xtol=1e-15, rtol=1e-15)
    amat = _matrices(panels, curv, k_star, False)[1.0][0]
    assert np.linalg.cond(amat.real) > 1e10 * np.linalg.cond(amat)  # the real part is singular here
    kks = np.array([k_star, k_star * (1 + 1e-9), k_star * (1 + 1e-6)])
    fast, _ = _fast(panels, curv, kks, rhs_s, rhs_a, np.inf, np.inf)
    ref = _direct(panels, curv, kks, rhs_s, rhs_a, np.inf, np.inf)
    _assert_close(fast, ref, 1e-10)


@pytest.mark.parametrize("scale", [1e-7, 1e-4, 5e-4, 3e-3, 0.2, 5.0, 100.0])
def test_kernel_expe1_against_scipy(scale):
    # the kernel's exp(W) E1(W) off its real-arithmetic pair path: green.expe1_fast (the table, the
    # series below it) in the left half-plane, both quadrants
    rng = np.random.default_rng(7)
    z = scale * rng.uniform(0.3, 1.0, 400) * np.exp(1j * rng.uniform(np.pi / 2, 3 * np.pi / 2, 400))
    z = np.concatenate([z, -scale + 0j * z[:1], 1j * scale * np.ones(1), -1j * scale * np.ones(1)])
    ref = np.exp(z) * exp1(z)
    tol = 1e-14 if scale < 2.0**FAST_LEVEL_MIN else 1e-9  # the series below the table
    assert np.max(np.abs(expe1_fast_vec(z) - ref) / np.abs(ref)) < tol


@pytest.mark.parametrize("weight", [1.0, 0.3, 0.0])
@pytest.mark.parametrize("case", ["random", "near_singular_real_part", "singular_real_part"])
def test_rank_one_solve_against_a_direct_complex_solve(case, weight):
    # (R + i u v^T) sigma = b by one real LU and Sherman-Morrison, or the LU of the whole system where R is
    # (near-)singular; potentials (P + i up v^T) sigma and far-field sums hf v^T sigma, as the blend
    # (1 - weight) plain (the leading n x n block) + weight lid (all m unknowns), even and odd problems;
    # the systems the compiled solve leaves out (R near-singular) by the Python fallback
    from striptheory.sections.frank_fast import _solve_block, _solve_fallback, _solve_work

    rng = np.random.default_rng(11)
    m, n, nr = 9, 7, 2  # 7 hull rows, 2 lid rows (zero right-hand side there)
    r = rng.standard_normal((m, m)) + 4.0 * np.eye(m)
    u, v = rng.standard_normal(m), rng.standard_normal(m)
    if case != "random":
        # make R singular along a vector z with v^T z != 0: R z = 0 (A = R + i u v^T stays regular)
        z = rng.standard_normal(m)
        r -= np.outer(r @ z, z) / (z @ z)
        if case == "near_singular_real_part":
            r += 1e-13 * np.outer(rng.standard_normal(m), rng.standard_normal(m))
        else:
            r[:, -1] = 0.0  # exactly singular: a zero column, the real LU stops at it
            v[-1] = 1.0
            u[-1] = 1.0
    p, up = rng.standard_normal((n, m)), rng.standard_normal(n)
    rhs = rng.standard_normal((n, nr)) + 1j * rng.standard_normal((n, nr))
    kk = 0.37
    # the odd problem: the same matrices, other right-hand sides
    rhs_a = rng.standard_normal((n, nr)) + 1j * rng.standard_normal((n, nr))
    mats = tuple(np.ascontiguousarray(x[None]) for x in (r, r, p, p, u, u, up, up, v, v))
    phi_s = np.zeros((1, n, nr), dtype=complex)
    phi_a = np.zeros((1, n, nr), dtype=complex)
    h_s = np.zeros((1, nr), dtype=complex)
    h_a = np.zeros((1, nr), dtype=complex)
    fallback = np.zeros((1, 4), dtype=bool)
    args = (n, np.array([kk]), rhs[None], rhs_a[None], 0)
    _solve_block(*args, 1, np.array([weight]), mats, phi_s, phi_a, h_s, h_a, fallback, _solve_work(m, nr))
    # the random case is solved by the rank-one update; the (near-)singular R (all m unknowns: the lid
    # systems) is left out
    assert not fallback.any() if case == "random" else (weight == 0.0 or fallback[0, 2:].any())
    _solve_fallback(*args, np.array([weight]), mats, phi_s, phi_a, h_s, h_a, fallback)

    def direct(b_port, hf):
        phi_ref = np.zeros((n, nr), dtype=complex)
        h_ref = np.zeros(nr, dtype=complex)
        for mm, c in ((n, 1.0 - weight), (m, weight)):
            if c == 0.0:
                continue
            a = r[:mm, :mm] + 1j * np.outer(u[:mm], v[:mm])
            b = np.zeros((mm, nr), dtype=complex)
            b[:n] = b_port
            sig = np.linalg.solve(a, b)
            phi_ref += c * ((p[:, :mm] + 1j * np.outer(up, v[:mm])) @ sig)
            h_ref += c * hf * (v[:mm] @ sig)
        return phi_ref, h_ref

    for phi, h, b_port, hf in ((phi_s[0], h_s[0], rhs, -4j * np.pi / kk),
                               (phi_a[0], h_a[0], rhs_a, 4 * np.pi / kk)):
        ref_phi, ref_h = direct(b_port, hf)
        assert np.max(np.abs(phi - ref_phi)) < 1e-12 * np.max(np.abs(ref_phi))
        assert np.max(np.abs(h - ref_h)) < 1e-12 * np.max(np.abs(ref_h))
