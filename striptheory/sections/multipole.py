"""Numba kernels of the multipole method for Lewis forms (Ursell 1949, Tasai 1959/1961, Porter 1960).

Pure functions on plain arrays; the typed API is :mod:`striptheory.sections.lewis`.

Geometry
    Complex physical coordinate ``Z = y + i z`` (y to port, z up, fluid in z < 0). The Lewis map
    ``Z = M (zeta + a1 / zeta + a3 / zeta**3)`` takes the exterior of the unit circle in the lower
    half ``zeta``-plane onto the fluid; ``zeta = exp(i theta)``, ``theta`` in ``[-pi/2, 0]`` is the port
    half contour from the keel to the waterline, ``[-pi, -pi/2]`` the starboard half.

Free-surface condition ``phi_z = K phi`` on ``z = 0`` (``K = omega**2 / g``, deep water), time factor
``exp(-i omega t)``, outgoing waves ``~ exp(i K |y|)``.

Basis (column 0 radiates, columns 1..N are wave-free multipoles of the mapped plane)
    symmetric (heave)       0: wave source at Z = 0,
                               G = Re F(Z) + i pi Re exp(-i K Z),
                               F(Z) = PV int_0^inf exp(-i k Z) / (k - K) dk = -exp(-u) Ei(u), u = i K Z
                            m: Re[zeta^-2m + i K M (zeta^-(2m-1)/(2m-1) - a1 zeta^-(2m+1)/(2m+1)
                                                    - 3 a3 zeta^-(2m+3)/(2m+3))]
    antisymmetric (sway,    0: horizontal wave dipole dG/dy at Z = 0
      roll)                 m: Re[zeta^-(2m+1) + i K M (zeta^-2m/(2m) - a1 zeta^-(2m+2)/(2m+2)
                                                        - 3 a3 zeta^-(2m+4)/(2m+4))]
    infinite frequency (phi = 0 on z = 0, no radiating column):
      symmetric  Re[i zeta^-(2m-1)],  antisymmetric  Re[i zeta^-2m],  m = 1..N.

Every wave-free multipole satisfies the free-surface condition exactly (the coefficients follow from
``-Im W'(xi) = K Z'(xi) Re W(xi)`` on the real ``zeta`` axis). The normal-derivative kernels return
``|Z'| d phi / dn = Re(zeta W'(zeta))`` on ``|zeta| = 1``, the body condition multiplied by the map's
scale factor (normals out of the body into the fluid).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from striptheory.sections.green import expe1_fast

EULER_GAMMA = np.euler_gamma  # (numpy's constant)


@njit(cache=True)
def exp_ei(u):
    """``exp(-u) Ei(u)`` for complex ``u`` with ``Re u >= 0`` (principal branch of Ei, real on u > 0).

    Power series for small ``|u|`` and near the positive real axis, asymptotic series for large real-ish
    ``u``, and the continued fraction of ``E1(-u)`` (Ei(u) = -E1(-u) + i pi sign(Im u)) elsewhere.
    """
    r = abs(u)
    if r == 0.0:
        return complex(-np.inf, 0.0)
    near_real = abs(u.imag) <= 0.45 * u.real
    if r <= 6.0 or (near_real and r <= 45.0):
        # Ei(u) = gamma + log(u) + sum_{n>=1} u^n / (n n!)
        term = 1.0 + 0.0j
        s = 0.0 + 0.0j
        n = 1
        while n < 400:
            term = term * u / n
            inc = term / n
            s += inc
            if abs(inc) < 1e-17 * abs(s):
                break
            n += 1
        return np.exp(-u) * (EULER_GAMMA + np.log(u) + s)
    if near_real:
        # asymptotic: exp(-u) Ei(u) ~ sum k! / u^(k+1); |u| > 45, so the smallest term is ~ e^-45
        s = 0.0 + 0.0j
        term = 1.0 / u
        k = 0
        while k < 60:
            s += term
            k += 1
            nxt = term * k / u
            if abs(nxt) >= abs(term) or abs(nxt) < 1e-17 * abs(s):
                break
            term = nxt
        sgn = 1.0 if u.imag > 0 else (-1.0 if u.imag < 0 else 0.0)
        return s + 1j * np.pi * sgn * np.exp(-u)
    # continued fraction (modified Lentz) for exp(w) E1(w), w = -u:
    # exp(w) E1(w) = 1/(w+1- 1/(w+3- 4/(w+5- ...)))
    w = -u
    tiny = 1e-300
    b = w + 1.0
    c = 1.0 / tiny
    d = 1.0 / b
    h = d
    i = 1
    while i < 2000:
        an = -float(i * i)
        b = b + 2.0
        d = 1.0 / (an * d + b)
        c = b + an / c
        de = c * d
        h = h * de
        if abs(de - 1.0) < 1e-16:
            break
        i += 1
    sgn = 1.0 if u.imag > 0 else -1.0
    return -h + 1j * np.pi * sgn * np.exp(-u)


@njit(cache=True)
def source_parts(Z, K):
    """Analytic pieces of the wave source at ``Z = 0``: ``F, F', F''`` and ``E = exp(-i K Z)``.

    ``G = Re F + i pi Re E``; derivatives with respect to ``Z``: ``F' = -1/Z - i K F``,
    ``F'' = 1/Z**2 + i K / Z - K**2 F``, ``E' = -i K E``, ``E'' = -K**2 E``.
    """
    F = -exp_ei(1j * K * Z)
    F1 = -1.0 / Z - 1j * K * F
    F2 = 1.0 / (Z * Z) + 1j * K / Z - K * K * F
    E = np.exp(-1j * K * Z)
    return F, F1, F2, E


@njit(cache=True)
def source_parts_fast(Z, K, table):
    """:func:`source_parts` with ``exp(-u) Ei(u)`` from the node table of
    :func:`striptheory.sections.green.expe1_fast` (relative error < 1e-9, ~30x faster).

    With ``W = -u = -i K Z`` (Re W <= 0): ``exp(-u) Ei(u) = -exp(W) E1(W) + i pi s exp(W)``, s = sign(Im u)
    and s = -1 on the cut (Im u = 0, where the table gives the value of E1 from above, W + i0).
    """
    E = np.exp(-1j * K * Z)
    W = -1j * K * Z
    s = 1.0 if W.imag < 0.0 else -1.0
    F = expe1_fast(W, table) - 1j * np.pi * s * E
    zi = 1.0 / Z
    F1 = -zi - 1j * K * F
    F2 = zi * zi + 1j * K * zi - K * K * F
    return F, F1, F2, E


@njit(cache=True)
def lewis_map(zeta, M, a1, a3):
    """Physical point ``Z`` and map derivative ``dZ/dzeta`` of the Lewis map."""
    zi = 1.0 / zeta
    zi2 = zi * zi
    Z = M * (zeta + a1 * zi + a3 * zi * zi2)
    dZ = M * (1.0 - a1 * zi2 - 3.0 * a3 * zi2 * zi2)
    return Z, dZ


@njit(cache=True)
def _inverse_powers(zeta, nmax):
    """``zeta**-n`` for n = 0..nmax by recurrence."""
    pw = np.empty(nmax + 1, dtype=np.complex128)
    zi = 1.0 / zeta
    pw[0] = 1.0
    for n in range(1, nmax + 1):
        pw[n] = pw[n - 1] * zi
    return pw


@njit(cache=True)
def _multipole_terms(pw, m, kM, a1, a3, symmetric):
    """Wave-free multipole m (>= 1) from the inverse powers ``pw``: returns ``W`` and ``zeta W'``."""
    if symmetric:
        p, q0 = 2 * m, 2 * m - 1
    else:
        p, q0 = 2 * m + 1, 2 * m
    W = pw[p] + 1j * kM * (pw[q0] / q0 - a1 * pw[q0 + 2] / (q0 + 2) - 3.0 * a3 * pw[q0 + 4] / (q0 + 4))
    zW = -p * pw[p] - 1j * kM * (pw[q0] - a1 * pw[q0 + 2] - 3.0 * a3 * pw[q0 + 4])
    return W, zW


@njit(cache=True)
def basis_normal(theta, M, a1, a3, K, n_terms, symmetric):
    """Body-condition matrix ``|Z'| d phi_j / dn`` at ``zeta = exp(i theta)``.

    Parameters
    ----------
    theta : (n,) float, contour parameters.
    M, a1, a3 : Lewis scale [m] and coefficients.
    K : wave number omega^2/g [1/m]; ``K < 0`` selects the infinite-frequency basis.
    n_terms : number of multipoles N.
    symmetric : True for heave, False for sway/roll.

    Returns
    -------
    (n, N + 1) complex for finite K (column 0 the source or dipole), (n, N) for K < 0.
    """
    n = theta.shape[0]
    inf = K < 0.0
    ncol = n_terms if inf else n_terms + 1
    out = np.zeros((n, ncol), dtype=np.complex128)
    for i in range(n):
        zeta = np.exp(1j * theta[i])
        Z, dZ = lewis_map(zeta, M, a1, a3)
        zdZ = zeta * dZ
        if inf:
            pw = _inverse_powers(zeta, 2 * n_terms + 1)
            for m in range(1, n_terms + 1):
                p = 2 * m - 1 if symmetric else 2 * m
                out[i, m - 1] = (-1j * p * pw[p]).real
            continue
        F, F1, F2, E = source_parts(Z, K)
        if symmetric:
            out[i, 0] = (F1 * zdZ).real + 1j * np.pi * (-1j * K * E * zdZ).real
        else:
            out[i, 0] = (F2 * zdZ).real + 1j * np.pi * (-K * K * E * zdZ).real
        pw = _inverse_powers(zeta, 2 * n_terms + 5)
        for m in range(1, n_terms + 1):
            W, zW = _multipole_terms(pw, m, K * M, a1, a3, symmetric)
            out[i, m] = zW.real
    return out


@njit(cache=True)
def basis_potential(zeta, M, a1, a3, K, n_terms, symmetric):
    """Basis potentials ``phi_j`` at points ``zeta`` (``|zeta| >= 1``, ``Im zeta <= 0``).

    Same column layout as :func:`basis_normal`.
    """
    n = zeta.shape[0]
    inf = K < 0.0
    ncol = n_terms if inf else n_terms + 1
    out = np.zeros((n, ncol), dtype=np.complex128)
    for i in range(n):
        zt = zeta[i]
        if inf:
            pw = _inverse_powers(zt, 2 * n_terms + 1)
            for m in range(1, n_terms + 1):
                p = 2 * m - 1 if symmetric else 2 * m
                out[i, m - 1] = (1j * pw[p]).real
            continue
        Z, dZ = lewis_map(zt, M, a1, a3)
        F, F1, F2, E = source_parts(Z, K)
        if symmetric:
            out[i, 0] = F.real + 1j * np.pi * E.real
        else:
            out[i, 0] = F1.real + 1j * np.pi * (-1j * K * E).real
        pw = _inverse_powers(zt, 2 * n_terms + 5)
        for m in range(1, n_terms + 1):
            W, zW = _multipole_terms(pw, m, K * M, a1, a3, symmetric)
            out[i, m] = W.real
    return out


@njit(cache=True)
def basis_gradient(zeta, M, a1, a3, K, n_terms, symmetric):
    """Basis velocities ``(d phi_j/dy, d phi_j/dz)`` at points ``zeta`` (finite K only).

    Returns two (n, N + 1) complex arrays; used to check the free-surface condition.
    """
    n = zeta.shape[0]
    gy = np.zeros((n, n_terms + 1), dtype=np.complex128)
    gz = np.zeros((n, n_terms + 1), dtype=np.complex128)
    for i in range(n):
        zt = zeta[i]
        Z, dZ = lewis_map(zt, M, a1, a3)
        F, F1, F2, E = source_parts(Z, K)
        # for a real harmonic Re W: (phi_y, phi_z) = (Re W_Z, -Im W_Z)
        if symmetric:
            wr, we = F1, -1j * K * E
        else:
            wr, we = F2, -K * K * E
        gy[i, 0] = wr.real + 1j * np.pi * we.real
        gz[i, 0] = -wr.imag - 1j * np.pi * we.imag
        pw = _inverse_powers(zt, 2 * n_terms + 5)
        for m in range(1, n_terms + 1):
            W, zW = _multipole_terms(pw, m, K * M, a1, a3, symmetric)
            WZ = zW / (zt * dZ)
            gy[i, m] = WZ.real
            gz[i, m] = -WZ.imag
    return gy, gz


# ------------------------------------------------------------------------------------------------------
# batched solver: many sections (same number of multipoles and nodes) x many frequencies
# ------------------------------------------------------------------------------------------------------


@njit(cache=True)
def _node_geometry(theta, M, a1, a3, n_terms):
    """Frequency-independent data of one Lewis form at the nodes ``zeta = exp(i theta)``.

    Returns ``Z``, ``zeta Z'`` (complex, (n,)), the body right-hand sides ``|Z'| n_j`` (n, 3) for sway,
    heave, roll and, per symmetry class c (0 symmetric/heave, 1 antisymmetric/sway-roll), the
    wave-free multipole columns split in their frequency-independent and K-proportional parts: normal
    derivative ``|Z'| d phi / dn = N0 + K N1`` and potential ``phi = P0 + K P1`` (each (2, n, N)), and
    the infinite-frequency columns ``Ninf``, ``Pinf`` (2, n, N).
    """
    n = theta.shape[0]
    Zs = np.empty(n, dtype=np.complex128)
    zdZs = np.empty(n, dtype=np.complex128)
    rhs = np.empty((n, 3))
    N0 = np.empty((2, n, n_terms))
    N1 = np.empty((2, n, n_terms))
    P0 = np.empty((2, n, n_terms))
    P1 = np.empty((2, n, n_terms))
    Ninf = np.empty((2, n, n_terms))
    Pinf = np.empty((2, n, n_terms))
    for i in range(n):
        zeta = np.exp(1j * theta[i])
        Z, dZ = lewis_map(zeta, M, a1, a3)
        zdZ = zeta * dZ
        Zs[i] = Z
        zdZs[i] = zdZ
        rhs[i, 0] = zdZ.real
        rhs[i, 1] = zdZ.imag
        rhs[i, 2] = (np.conj(Z) * zdZ).imag
        pw = _inverse_powers(zeta, 2 * n_terms + 5)
        for c in range(2):
            for m in range(1, n_terms + 1):
                if c == 0:
                    p, q0 = 2 * m, 2 * m - 1
                    pinf = 2 * m - 1
                else:
                    p, q0 = 2 * m + 1, 2 * m
                    pinf = 2 * m
                poly_n = pw[q0] - a1 * pw[q0 + 2] - 3.0 * a3 * pw[q0 + 4]
                poly_p = pw[q0] / q0 - a1 * pw[q0 + 2] / (q0 + 2) - 3.0 * a3 * pw[q0 + 4] / (q0 + 4)
                N0[c, i, m - 1] = -p * pw[p].real
                N1[c, i, m - 1] = (-1j * M * poly_n).real
                P0[c, i, m - 1] = pw[p].real
                P1[c, i, m - 1] = (1j * M * poly_p).real
                Ninf[c, i, m - 1] = (-1j * pinf * pw[pinf]).real
                Pinf[c, i, m - 1] = (1j * pw[pinf]).real
    return Zs, zdZs, rhs, N0, N1, P0, P1, Ninf, Pinf


@njit(cache=True)
def _gram(A, B, w):
    """``A^T diag(w) B`` for (n, N) real A, B."""
    n, nc = A.shape
    out = np.zeros((nc, nc))
    for i in range(n):
        for a in range(nc):
            wa = w[i] * A[i, a]
            for b in range(nc):
                out[a, b] += wa * B[i, b]
    return out


@njit(cache=True)
def _cholesky_scaled(G):
    """Cholesky factor L of ``D G D`` (D = diag(G)^-1/2) and D; G symmetric positive definite."""
    n = G.shape[0]
    d = np.empty(n)
    for i in range(n):
        d[i] = 1.0 / np.sqrt(G[i, i]) if G[i, i] > 0.0 else 1.0
    L = np.zeros((n, n))
    for j in range(n):
        s = G[j, j] * d[j] * d[j]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        ljj = np.sqrt(s) if s > 1e-300 else 1e-150
        L[j, j] = ljj
        for i in range(j + 1, n):
            s = G[i, j] * d[i] * d[j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            L[i, j] = s / ljj
    return L, d


@njit(cache=True)
def _chol_solve(L, d, rhs):
    """Solve ``G x = rhs`` (rhs (N,) complex) with the factor of :func:`_cholesky_scaled`."""
    n = L.shape[0]
    y = np.empty(n, dtype=np.complex128)
    for i in range(n):
        s = rhs[i] * d[i]
        for k in range(i):
            s -= L[i, k] * y[k]
        y[i] = s / L[i, i]
    for i in range(n - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, n):
            s -= L[k, i] * y[k]
        y[i] = s / L[i, i]
    for i in range(n):
        y[i] *= d[i]
    return y


@njit(cache=True)
def _fit_source_multipoles(s, N0, N1, kk, w, L, d, gb, sb, bn):
    """Weighted least squares ``min sum_i w_i |s_i c0 + (Nk c)_i - b_i|^2`` for real right-hand sides b.

    ``s`` (n,) complex radiating column; ``Nk = N0 + kk N1`` (n, N) real wave-free columns whose Gram
    matrix ``Nk^T W Nk`` is factorised in (L, d); per right-hand side j: ``gb[:, j] = Nk^T W b_j``,
    ``sb[j] = s^H W b_j``, ``bn[j] = b_j^T W b_j``. The multipole coefficients are eliminated (Schur
    complement on the normal equations). Returns c0 (n_rhs,), c (N, n_rhs) complex and the relative
    residual ``||r||_W / ||b||_W`` (n_rhs,), from ``||r||^2 = ||b||^2 - Re(c^H A^H W b)``.
    """
    n, nt = N0.shape
    nr = gb.shape[1]
    h = np.zeros(nt, dtype=np.complex128)  # Nk^T W s
    ss = 0.0
    for i in range(n):
        ws = w[i] * s[i]
        ss += w[i] * (s[i].real * s[i].real + s[i].imag * s[i].imag)
        for m in range(nt):
            h[m] += (N0[i, m] + kk * N1[i, m]) * ws
    v = _chol_solve(L, d, h)
    den = ss
    for m in range(nt):
        den -= (np.conj(h[m]) * v[m]).real
    c0 = np.zeros(nr, dtype=np.complex128)
    c = np.zeros((nt, nr), dtype=np.complex128)
    res = np.zeros(nr)
    for j in range(nr):
        u = _chol_solve(L, d, gb[:, j].astype(np.complex128))
        num = sb[j]
        for m in range(nt):
            num -= np.conj(h[m]) * u[m]
        c0[j] = num / den
        proj = (np.conj(c0[j]) * sb[j]).real
        for m in range(nt):
            c[m, j] = u[m] - v[m] * c0[j]
            proj += (np.conj(c[m, j]) * gb[m, j]).real
        res[j] = np.sqrt(max(bn[j] - proj, 0.0) / max(bn[j], 1e-300))
    return c0, c, res


@njit(cache=True, nogil=True)
def solve_lewis_batch(M, a1, a3, n_terms, theta, wq, theta_out, K, rho, same_nodes, table,
                      added, damp, added_inf, pot, resid, resid_inf, amp):
    """Multipole solution of several Lewis forms on one frequency grid (fills the output arrays).

    Parameters
    ----------
    M, a1, a3 : (n_s,) Lewis scale [m] and coefficients of each form.
    n_terms : wave-free multipoles per symmetry class (the same for all forms of the batch).
    theta, wq : (n_q,) Gauss-Legendre nodes on [-pi/2, 0] and weights: collocation points of the
        weighted least-squares body condition and quadrature of the forces.
    theta_out : (n_o,) port-side nodes where the potentials are returned; ``same_nodes`` when they
        are ``theta`` (no second evaluation of the source).
    K : (n_w,) wave numbers omega^2/g [1/m], > 0; rho [kg/m^3].
    table : node table of :func:`striptheory.sections.green.expe1_table` (the wave-source integral).

    Outputs (filled)
    ----------------
    added, damp : (n_s, n_w, 3, 3) real and imaginary parts of ``a + i b / omega`` per unit length
        (the caller multiplies ``damp`` by omega); added_inf (n_s, 3, 3);
    pot : (n_s, n_w, 3, 2 n_o) complex potentials per unit velocity (sway, heave, roll) on the
        starboard nodes (mirrored, reversed) then the port nodes ``theta_out``;
    resid : (n_s, n_w, 3), resid_inf (n_s, 3) relative weighted residuals of the body condition;
    amp : (n_s, n_w, 3) complex far-field wave amplitudes (as in
        :func:`striptheory.sections.lewis.solve_lewis`).

    Memory: per form only (n_q + n_o) x n_terms work arrays; nothing grows with forms x frequencies
    beyond the outputs.
    """
    n_s = M.shape[0]
    nq = theta.shape[0]
    no = theta_out.shape[0]
    nw = K.shape[0]
    nt = n_terms
    for s_i in range(n_s):
        m_, b1, b3 = M[s_i], a1[s_i], a3[s_i]
        Zq, zdZq, rhs, N0, N1, P0, P1, Ninf, Pinf = _node_geometry(theta, m_, b1, b3, nt)
        if same_nodes:
            Zo = Zq
            Po0 = P0
            Po1 = P1
        else:
            Zo, _zo, _ro, _a, _b, Po0, Po1, _ni, _pi = _node_geometry(theta_out, m_, b1, b3, nt)
        # Gram matrices (frequency-independent parts) and force projections T[k, m] = sum w b_k P_m
        G0 = np.empty((2, nt, nt))
        G1 = np.empty((2, nt, nt))
        G2 = np.empty((2, nt, nt))
        T0 = np.zeros((2, 3, nt))
        T1 = np.zeros((2, 3, nt))
        Tinf = np.zeros((2, 3, nt))
        for c in range(2):
            G0[c] = _gram(N0[c], N0[c], wq)
            g01 = _gram(N0[c], N1[c], wq)
            G1[c] = g01 + g01.T
            G2[c] = _gram(N1[c], N1[c], wq)
            for i in range(nq):
                for k in range(3):
                    wb = wq[i] * rhs[i, k]
                    for m in range(nt):
                        T0[c, k, m] += wb * P0[c, i, m]
                        T1[c, k, m] += wb * P1[c, i, m]
                        Tinf[c, k, m] += wb * Pinf[c, i, m]
        # right-hand sides per class: sym (heave), anti (sway, roll); their projections N^T W b
        rhs_c = np.zeros((2, nq, 2))
        rhs_c[0, :, 0] = rhs[:, 1]
        rhs_c[1, :, 0] = rhs[:, 0]
        rhs_c[1, :, 1] = rhs[:, 2]
        gb0 = np.zeros((2, nt, 2))
        gb1 = np.zeros((2, nt, 2))
        bn = np.zeros((2, 2))
        for c in range(2):
            for i in range(nq):
                for j in range(2):
                    wb = wq[i] * rhs_c[c, i, j]
                    bn[c, j] += wb * rhs_c[c, i, j]
                    for m in range(nt):
                        gb0[c, m, j] += N0[c, i, m] * wb
                        gb1[c, m, j] += N1[c, i, m] * wb
        # infinite frequency (phi = 0 on the free surface): real least squares, no radiating column
        for c in range(2):
            L, d = _cholesky_scaled(_gram(Ninf[c], Ninf[c], wq))
            if c == 0:
                b = np.empty((nq, 1))
                b[:, 0] = rhs[:, 1]
            else:
                b = np.empty((nq, 2))
                b[:, 0] = rhs[:, 0]
                b[:, 1] = rhs[:, 2]
            for j in range(b.shape[1]):
                g = np.zeros(nt, dtype=np.complex128)
                b2 = 0.0
                for i in range(nq):
                    b2 += wq[i] * b[i, j] * b[i, j]
                    for m in range(nt):
                        g[m] += Ninf[c, i, m] * wq[i] * b[i, j]
                coef = _chol_solve(L, d, g)
                rr = 0.0
                for i in range(nq):
                    acc = -b[i, j]
                    for m in range(nt):
                        acc += Ninf[c, i, m] * coef[m].real
                    rr += wq[i] * acc * acc
                mode = 1 if c == 0 else (0 if j == 0 else 2)
                resid_inf[s_i, mode] = np.sqrt(rr / max(b2, 1e-300))
                for k in range(3):
                    if c == 0 and k != 1:
                        continue
                    if c == 1 and k == 1:
                        continue
                    acc2 = 0.0
                    for m in range(nt):
                        acc2 += Tinf[c, k, m] * coef[m].real
                    added_inf[s_i, k, mode] = -2.0 * rho * acc2
        # finite frequencies
        G = np.empty((nt, nt))
        sn = np.empty(nq, dtype=np.complex128)
        sp = np.empty(nq, dtype=np.complex128)
        dn = np.empty(nq, dtype=np.complex128)
        dp = np.empty(nq, dtype=np.complex128)
        spo = np.empty(no, dtype=np.complex128)
        dpo = np.empty(no, dtype=np.complex128)
        gb = np.empty((nt, 2))
        sb = np.empty(2, dtype=np.complex128)
        for iw in range(nw):
            kk = K[iw]
            for i in range(nq):
                F, F1, F2, E = source_parts_fast(Zq[i], kk, table)
                zdZ = zdZq[i]
                sn[i] = (F1 * zdZ).real + 1j * np.pi * (-1j * kk * E * zdZ).real
                sp[i] = F.real + 1j * np.pi * E.real
                dn[i] = (F2 * zdZ).real + 1j * np.pi * (-kk * kk * E * zdZ).real
                dp[i] = F1.real + 1j * np.pi * (-1j * kk * E).real
            if same_nodes:
                spo[:] = sp
                dpo[:] = dp
            else:
                for i in range(no):
                    F, F1, F2, E = source_parts_fast(Zo[i], kk, table)
                    spo[i] = F.real + 1j * np.pi * E.real
                    dpo[i] = F1.real + 1j * np.pi * (-1j * kk * E).real
            for c in range(2):
                for a in range(nt):
                    for b in range(nt):
                        G[a, b] = G0[c, a, b] + kk * (G1[c, a, b] + kk * G2[c, a, b])
                L, d = _cholesky_scaled(G)
                nr = 1 if c == 0 else 2
                src_n = sn if c == 0 else dn
                for j in range(nr):
                    acc = 0.0 + 0.0j
                    for i in range(nq):
                        acc += np.conj(src_n[i]) * (wq[i] * rhs_c[c, i, j])
                    sb[j] = acc
                    for m in range(nt):
                        gb[m, j] = gb0[c, m, j] + kk * gb1[c, m, j]
                c0, cm, res = _fit_source_multipoles(src_n, N0[c], N1[c], kk, wq, L, d, gb[:, :nr],
                                                     sb[:nr], bn[c, :nr])
                if c == 0:
                    src_q, src_o = sp, spo
                else:
                    src_q, src_o = dp, dpo
                for j in range(c0.shape[0]):
                    mode = 1 if c == 0 else (0 if j == 0 else 2)
                    resid[s_i, iw, mode] = res[j]
                    # forces -2 rho sum_q w_q b_k phi_j
                    for k in range(3):
                        if (c == 0) != (k == 1):
                            continue
                        acc = 0.0 + 0.0j
                        for i in range(nq):
                            acc += wq[i] * rhs[i, k] * src_q[i]
                        acc *= c0[j]
                        for m in range(nt):
                            acc += (T0[c, k, m] + kk * T1[c, k, m]) * cm[m, j]
                        f = -2.0 * rho * acc
                        added[s_i, iw, k, mode] = f.real
                        damp[s_i, iw, k, mode] = f.imag
                    for i in range(no):
                        acc = src_o[i] * c0[j]
                        for m in range(nt):
                            acc += (Po0[c, i, m] + kk * Po1[c, i, m]) * cm[m, j]
                        # port node i -> column no + i; starboard mirror no - 1 - i with the parity
                        pot[s_i, iw, mode, no + i] = acc
                        pot[s_i, iw, mode, no - 1 - i] = acc if c == 0 else -acc
                    if c == 0:
                        amp[s_i, iw, 1] = 1j * np.pi * c0[0]
                    else:
                        amp[s_i, iw, mode] = -np.pi * kk * c0[j]
