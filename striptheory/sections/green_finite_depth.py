"""Numba kernels of the 2-D free-surface Green function in water of finite depth h.

Frame and normalisation as :mod:`striptheory.sections.green` (y horizontal, z up, fluid in
-h < z < 0, time factor ``exp(-i omega t)``, ``nu = omega^2 / g``): ``G_h`` is harmonic except at the
source (eta, zeta), where it behaves as ``ln r1``; ``G_z = nu G`` on z = 0, ``G_z = 0`` on the bottom
z = -h, and far away it is an outgoing wave of the finite-depth wave number k, ``k tanh(k h) = nu``.

Two representations (x = y - eta, Z1 = z + zeta, Z2 = z - zeta):

* **John's eigenfunction series** (John 1950) - exact, converging like exp(-n pi |x| / h)::

      G_h = -(pi i / (k N0)) cosh k(z+h) cosh k(zeta+h) exp(i k |x|)
            - sum_n (pi / (k_n N_n)) cos k_n(z+h) cos k_n(zeta+h) exp(-k_n |x|),

  ``k_n tan(k_n h) = -nu`` (k_n in ((n - 1/2) pi / h, n pi / h)), ``N0 = h/2 + sinh(2kh) / (4k)``,
  ``N_n = h/2 + sin(2 k_n h) / (4 k_n)``. Used for ``|x| >= h / 2`` (30 terms: < 1e-16).

* **Wehausen-Laitone integral**, written as the deep-water Green function of the same nu
  (:func:`striptheory.sections.green`, closed form) plus a correction ``D = G_h - G_deep`` that is
  regular in the fluid (its nearest singularity is the image of the source in the bottom, at
  (eta, -2h - zeta))::

      D = ln(r_b / c) + PV int_0^inf [E(mu) cos(mu x) - exp(-mu c) / mu] dmu
          + i pi (R_k cos(k x) + R_nu cos(nu x)),
      E = (mu + nu) / (mu Den) [-(mu + nu) exp(mu (Z1 - 2h)) / (mu - nu)
          - (exp(-mu (Z2 + 2h)) + exp(mu (Z2 - 2h)) + exp(-mu (Z1 + 4h)))],
      Den = mu (1 - exp(-2 mu h)) - nu (1 + exp(-2 mu h)),

  r_b the distance to the bottom image, c = 2h - |Z2| > 0 (any positive c gives the same D; this one
  makes the integrand decay like exp(-mu c)), R_k and R_nu the residues of E at its two simple poles,
  mu = k (Den = 0) and mu = nu. Every exponential is written decaying, so that no term overflows for any
  k h. The principal values are taken by subtracting the two pole terms on a window that holds both
  poles (their analytic PV integrals are logarithms), which stays accurate when k and nu nearly
  coincide (deep water). Gauss-Legendre on [0, window], the window, and the decaying tail. Used for
  ``|x| < h / 2``, where the series converges slowly.

On a whole section the section solver does not call :func:`depth_correction` pair by pair: with one
convergence constant c for all pairs the integral's integrand is a sum of products of field- and
source-point factors, so one shared mu quadrature gives every pair at once (:func:`correction_nodes`,
:func:`correction_field_factors`, :func:`correction_source_factors`, used by
:func:`striptheory.sections.frank_depth.depth_correction_matrices`).

The gradients are with respect to the field point (y, z). All kernels are pure functions on floats and
plain arrays (:func:`depth_correction` is the entry point of the section solver).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from striptheory.sections.green import wave_f

#: evanescent modes of John's series (terms exp(-k_n |x|), k_n > (n - 1/2) pi / h; |x| >= h/2)
N_MODES = 30
#: |x| / h from which the series is used (below: the integral)
SERIES_FROM = 0.5
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


@njit(cache=True)
def evanescent_wave_numbers(nu, h, n):
    """The first ``n`` roots k_n > 0 of ``k tan(k h) = -nu`` [1/m] (bisection on
    ``t sin t + nu h cos t`` in ((m - 1/2) pi, m pi), t = k h)."""
    out = np.empty(n)
    c = nu * h
    for m in range(1, n + 1):
        lo = (m - 0.5) * math.pi
        hi = m * math.pi
        flo = lo * math.sin(lo) + c * math.cos(lo)
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            fm = mid * math.sin(mid) + c * math.cos(mid)
            if (fm > 0.0) == (flo > 0.0):
                lo = mid
                flo = fm
            else:
                hi = mid
            if hi - lo <= 1e-15 * hi:
                break
        out[m - 1] = 0.5 * (lo + hi) / h
    return out


@njit(cache=True)
def john_series(y, z, eta, zeta, nu, h, k, kn):
    """G_h and its field-point gradient by John's series (accurate for |y - eta| >~ h / 4).

    Returns (G, dG/dy, dG/dz), complex. ``k``: the wave number (k tanh kh = nu), ``kn``: evanescent
    roots (:func:`evanescent_wave_numbers`)."""
    x = y - eta
    ax = abs(x)
    sx = 1.0 if x >= 0.0 else -1.0
    # propagating mode, scaled: C(z) C(zeta) / N0 with every exponential decaying
    q = math.exp(-2.0 * k * h)
    a = math.exp(-2.0 * k * (z + h))
    b = math.exp(-2.0 * k * (zeta + h))
    n0 = 0.5 * h * q + (1.0 - q * q) / (8.0 * k)  # N0 exp(-2kh)
    cc = math.exp(k * (z + zeta)) * (1.0 + a) * (1.0 + b) / 4.0 / n0
    ccz = k * math.exp(k * (z + zeta)) * (1.0 - a) * (1.0 + b) / 4.0 / n0  # d/dz
    e = complex(math.cos(k * ax), math.sin(k * ax))
    f = complex(0.0, -math.pi / k)
    g = f * cc * e
    gy = f * cc * e * complex(0.0, k * sx)
    gz = f * ccz * e
    for m in range(kn.size):
        km = kn[m]
        decay = math.exp(-km * ax)
        if decay < 1e-18:
            break
        nm = 0.5 * h + math.sin(2.0 * km * h) / (4.0 * km)
        c0 = -math.pi / (km * nm) * math.cos(km * (zeta + h)) * decay
        cz = math.cos(km * (z + h))
        g += c0 * cz
        gy += c0 * cz * (-km * sx)
        gz += c0 * (-km * math.sin(km * (z + h)))
    return g, gy, gz


@njit(cache=True)
def deep_green(y, z, eta, zeta, nu):
    """Deep-water G of :mod:`striptheory.sections.green` and its field-point gradient (complex)."""
    w = complex(z + zeta, y - eta)
    r1 = (y - eta) ** 2 + (z - zeta) ** 2
    r2 = (y - eta) ** 2 + (z + zeta) ** 2
    f = wave_f(nu * w)
    df = nu * f - 1.0 / w  # d F(nu w) / dw
    ew = math.exp(nu * (z + zeta))
    cx = math.cos(nu * (y - eta))
    snx = math.sin(nu * (y - eta))
    g = complex(0.5 * math.log(r1) - 0.5 * math.log(r2) - 2.0 * f.real, -2.0 * math.pi * ew * cx)
    gz = complex((z - zeta) / r1 - (z + zeta) / r2 - 2.0 * df.real, -2.0 * math.pi * nu * ew * cx)
    gy = complex((y - eta) / r1 - (y - eta) / r2 + 2.0 * df.imag, 2.0 * math.pi * nu * ew * snx)
    return g, gy, gz


@njit(cache=True)
def _integrand(mu, x, z1, z2, nu, h, c):
    """(E cos(mu x) - exp(-mu c)/mu, -mu E sin(mu x), dE/dz cos(mu x)) at mu > 0 (see module doc)."""
    q = math.exp(-2.0 * mu * h)
    den = -mu * math.expm1(-2.0 * mu * h) - nu * (1.0 + q)
    e1 = math.exp(mu * (z1 - 2.0 * h))
    e2 = math.exp(-mu * (z2 + 2.0 * h))
    e3 = math.exp(mu * (z2 - 2.0 * h))
    e4 = math.exp(-mu * (z1 + 4.0 * h))
    pre = (mu + nu) / (mu * den)
    t1 = -(mu + nu) / (mu - nu)
    ev = pre * (t1 * e1 - (e2 + e3 + e4))
    ez = pre * mu * (t1 * e1 - (-e2 + e3 - e4))
    cs = math.cos(mu * x)
    sn = math.sin(mu * x)
    return ev * cs - math.exp(-mu * c) / mu, -mu * ev * sn, ez * cs


@njit(cache=True)
def _residues(p_k, x, z1, z2, nu, h):
    """Residues of the three integrands at mu = k and mu = nu: ((v, y, z) at k, (v, y, z) at nu)."""
    k = p_k
    q = math.exp(-2.0 * k * h)
    dden = -math.expm1(-2.0 * k * h) + 2.0 * h * q * (k + nu)
    e1 = math.exp(k * z1)  # exp(k (Z1 - 2h)) / (k - nu) = exp(k Z1) / (k + nu) on Den(k) = 0
    e2 = math.exp(-k * (z2 + 2.0 * h))
    e3 = math.exp(k * (z2 - 2.0 * h))
    e4 = math.exp(-k * (z1 + 4.0 * h))
    pre = (k + nu) / (k * dden)
    rk = pre * (-e1 - (e2 + e3 + e4))
    rkz = pre * k * (-e1 - (-e2 + e3 - e4))
    en = math.exp(nu * z1)
    rn = 2.0 * en
    rnz = 2.0 * nu * en
    return (rk * math.cos(k * x), -k * rk * math.sin(k * x), rkz * math.cos(k * x),
            rn * math.cos(nu * x), -nu * rn * math.sin(nu * x), rnz * math.cos(nu * x))


@njit(cache=True)
def _gl(a, b, x, z1, z2, nu, h, c, sub, k, res):
    """Gauss-Legendre (8 points) of the integrands on [a, b], minus the pole terms if ``sub``."""
    half = 0.5 * (b - a)
    mid = 0.5 * (b + a)
    sv = 0.0
    sy = 0.0
    sz = 0.0
    for g in range(_GL_X.size):
        mu = mid + half * _GL_X[g]
        v, vy, vz = _integrand(mu, x, z1, z2, nu, h, c)
        if sub:
            dk = 1.0 / (mu - k)
            dn = 1.0 / (mu - nu)
            v -= res[0] * dk + res[3] * dn
            vy -= res[1] * dk + res[4] * dn
            vz -= res[2] * dk + res[5] * dn
        sv += _GL_W[g] * v
        sy += _GL_W[g] * vy
        sz += _GL_W[g] * vz
    return half * sv, half * sy, half * sz


@njit(cache=True)
def _panels_to(t, end, growth, origin, width, x, z1, z2, nu, h, c, pv, k, res, sv, sy, sz):
    """Add the Gauss-Legendre panels of [t, end] to the sums (sv, sy, sz): each panel
    ``growth (t - origin)`` long, at most ``width``, the last one stretched to ``end``."""
    while t < end:
        step = min(growth * (t - origin), width)
        if t + 1.2 * step >= end:
            step = end - t
        v, vy, vz = _gl(t, t + step, x, z1, z2, nu, h, c, pv, k, res)
        t += step
        sv += v
        sy += vy
        sz += vz
    return sv, sy, sz


@njit(cache=True)
def depth_correction_integral(y, z, eta, zeta, nu, h, k):
    """``D = G_h - G_deep`` minus ``ln r_b`` (the bottom image, integrated in closed form by the
    caller) and its field-point gradient, by the integral of the module docstring. Complex triple."""
    x = y - eta
    z1 = z + zeta
    z2 = z - zeta
    c = 2.0 * h - abs(z2)
    res = _residues(k, x, z1, z2, nu, h)
    lo = min(k, nu)
    hi = max(k, nu)
    wa = 0.5 * lo
    wb = hi + 0.5 * lo
    sv = -math.log(c)
    sy = 0.0
    sz = 0.0
    width = 2.0 / max(abs(x), 1e-300)  # longest panel: a third of an oscillation of cos(mu x)
    # [0, wa]: the integrand varies on the scale 1 / c (~ 1 / 2h) near 0 and on the scale of mu
    # further up: a first panel [0, min(wa, 0.5 / c)], then panels doubling in length up to wa
    t = min(wa, 0.5 / c)
    v, vy, vz = _gl(0.0, t, x, z1, z2, nu, h, c, False, k, res)
    sv += v
    sy += vy
    sz += vz
    sv, sy, sz = _panels_to(t, wa, 1.0, 0.0, width, x, z1, z2, nu, h, c, False, k, res, sv, sy, sz)
    # the window [wa, wb] with both poles: pole terms subtracted, their PV integrals added; panels
    # growing with mu (the integrand varies on the scale of mu itself near the deep-water pole when
    # nu << k) and no longer than 2 / |x| (oscillation)
    sv, sy, sz = _panels_to(wa, wb, 0.5, 0.0, width, x, z1, z2, nu, h, c, True, k, res, sv, sy, sz)
    lk = math.log((wb - k) / (k - wa))
    ln_ = math.log((wb - nu) / (nu - wa))
    sv += res[0] * lk + res[3] * ln_
    sy += res[1] * lk + res[4] * ln_
    sz += res[2] * lk + res[5] * ln_
    # tail [wb, wb + 40 / c] (integrand ~ exp(-mu c)): panels growing geometrically away from the
    # poles, no longer than 3 / c or 2 / |x|
    top = wb + 40.0 / c
    width = min(5.0 / c, width)
    sv, sy, sz = _panels_to(wb, top, 1.0, hi, width, x, z1, z2, nu, h, c, False, k, res, sv, sy, sz)
    # beyond: exp(-mu c)/mu alone is not negligible at the top only through E1(c top) < 1e-19
    im = math.pi * (res[0] + res[3])
    imy = math.pi * (res[1] + res[4])
    imz = math.pi * (res[2] + res[5])
    return complex(sv, im), complex(sy, imy), complex(sz, imz)


@njit(cache=True)
def depth_correction(y, z, eta, zeta, nu, h, k, kn):
    """``G_h - G_deep - ln r_b`` at the field point (y, z) for the source (eta, zeta), and its
    field-point gradient (complex triple); r_b = distance to (eta, -2h - zeta). Integral for
    |y - eta| < SERIES_FROM h, John's series minus the deep-water closed form beyond."""
    if abs(y - eta) < SERIES_FROM * h:
        return depth_correction_integral(y, z, eta, zeta, nu, h, k)
    g, gy, gz = john_series(y, z, eta, zeta, nu, h, k, kn)
    d, dy, dz = deep_green(y, z, eta, zeta, nu)
    zb = z + 2.0 * h + zeta
    rb2 = (y - eta) ** 2 + zb * zb
    return g - d - 0.5 * math.log(rb2), gy - dy - (y - eta) / rb2, gz - dz - zb / rb2


@njit(cache=True)
def green_finite_depth(y, z, eta, zeta, nu, h, k, kn):
    """G_h (complex) and its field-point gradient: deep-water closed form + :func:`depth_correction`
    + ln r_b. For tests and diagnostics (the section solver integrates the parts over panels)."""
    d, dy, dz = deep_green(y, z, eta, zeta, nu)
    c, cy, cz = depth_correction(y, z, eta, zeta, nu, h, k, kn)
    zb = z + 2.0 * h + zeta
    rb2 = (y - eta) ** 2 + zb * zb
    return d + c + 0.5 * math.log(rb2), dy + cy + (y - eta) / rb2, dz + cz + zb / rb2


def wave_numbers(omega: float, h: float, g: float = 9.81, n: int = N_MODES):
    """(nu, k, k_n) of the frequency ``omega`` in water of depth ``h``: ``nu = omega^2 / g``, the
    propagating k (``k tanh kh = nu``) and ``n`` evanescent roots."""
    from striptheory.waves import finite_depth_wave_number

    nu = omega * omega / g
    k = float(finite_depth_wave_number(omega, h, g))
    return nu, k, evanescent_wave_numbers(nu, h, n)


# --- the correction D on a whole section at once: one mu quadrature shared by every pair ---------------
#
# With a single convergence constant c for all pairs (any c > 0 gives the same D) the integrand of
# :func:`depth_correction_integral` is a sum of products of a field-point factor and a source-point
# factor: exp(mu (z - h)) exp(mu (zeta - h)) etc. (every factor <= 1) times
# cos(mu (y - eta)) = cos(mu y) cos(mu eta) + sin(mu y) sin(mu eta); the pole terms likewise (the
# residues are the same products at mu = k and mu = nu). Summed with the port/starboard mirror of the
# source (weight s) the trigonometric part is 2 cos(mu y) cos(mu eta) (s = +1) or 2 sin sin (s = -1).
# So the correction between every field point and every source point of a section is one matrix
# product over the shared nodes (:func:`correction_nodes`, :func:`correction_field_factors`,
# :func:`correction_source_factors`).

#: panels of the shared quadrature no longer than OSCILLATION / x_max (x_max the largest |y - eta| of
#: the section): 8 Gauss points on about a period of cos(mu x_max) (the per-pair integral: 1/3)
OSCILLATION = 6.0
#: factors per node: three products (see :func:`correction_field_factors`)
N_FACTORS = 3


@njit(cache=True)
def _edges_to(edges, t, end, growth, origin, width):
    """Append to ``edges`` the panel ends of [t, end] (as :func:`_panels_to` cuts it)."""
    while t < end:
        step = min(growth * (t - origin), width)
        if t + 1.2 * step >= end:
            step = end - t
        t += step
        edges.append(t)


@njit(cache=True)
def correction_nodes(nu, h, k, x_max, c):
    """The shared mu quadrature of the correction on a section.

    ``x_max`` [m]: the largest |y - eta| between a field and a source point (mirror images included),
    ``c`` [m]: the convergence constant, at most ``2h - max |z - zeta|``. The panels are those of
    :func:`depth_correction_integral` for |x| = x_max with the oscillation limit OSCILLATION / x_max.

    Returns
    -------
    mu, w : (M,) nodes and weights of the regular part (the window's pole terms excluded);
    wk, wn : complex weights of the two pole terms (mu = k, mu = nu): their principal-value logarithm
    minus the window's sum of w / (mu - pole), plus i pi;
    const : ``-ln c - sum w exp(-mu c) / mu`` (the pair-independent part of D).
    """
    lo = min(k, nu)
    hi = max(k, nu)
    wa = 0.5 * lo
    wb = hi + 0.5 * lo
    width = OSCILLATION / x_max
    edges = [0.0]
    t = min(wa, 0.5 / c)
    edges.append(t)
    _edges_to(edges, t, wa, 1.0, 0.0, width)
    n_low = len(edges) - 1
    _edges_to(edges, wa, wb, 0.5, 0.0, width)
    n_win = len(edges) - 1
    # the tail: the integrand is below ~exp(-mu c) / mu beyond the window (the two pole terms cancel
    # there to ~exp(-2 k h) when k c is large), so [wb, max(40 / c, wb + 10 / c)]
    _edges_to(edges, wb, max(40.0 / c, wb + 10.0 / c), 1.0, hi, min(5.0 / c, width))
    n_pan = len(edges) - 1
    ng = _GL_X.size
    mu = np.empty(n_pan * ng)
    w = np.empty(n_pan * ng)
    sk = 0.0
    sn = 0.0
    const = -math.log(c)
    for p in range(n_pan):
        a = edges[p]
        b = edges[p + 1]
        half = 0.5 * (b - a)
        mid = 0.5 * (b + a)
        for g in range(ng):
            m = mid + half * _GL_X[g]
            wt = half * _GL_W[g]
            mu[p * ng + g] = m
            w[p * ng + g] = wt
            const -= wt * math.exp(-m * c) / m
            if n_low <= p < n_win:
                sk += wt / (m - k)
                sn += wt / (m - nu)
    wk = complex(math.log((wb - k) / (k - wa)) - sk, math.pi)
    wn = complex(math.log((wb - nu) / (nu - wa)) - sn, math.pi)
    return mu, w, wk, wn, const


@njit(cache=True)
def correction_field_factors(y, z, mu, w, wk, wn, nu, h, k):
    """Field-point factors of the correction on the shared nodes (value, d/dy, d/dz), both parities.

    ``y, z`` (n_f,) field points, ``mu, w, wk, wn`` from :func:`correction_nodes`.
    Returns real (2, 3, n_f, N_FACTORS (M + 2)) with the weights folded in (pole nodes last, real part
    of their weight) and (2, 3, n_f, 2 N_FACTORS) the imaginary parts of the two pole columns (pi times
    the residue factors); first index: parity s = +1, then s = -1. Column N_FACTORS m + i pairs with
    row N_FACTORS m + i of :func:`correction_source_factors`.
    """
    nf = y.size
    nm = mu.size
    nc = N_FACTORS * (nm + 2)
    fr = np.zeros((2, 3, nf, nc))
    fi = np.zeros((2, 3, nf, 2 * N_FACTORS))
    for m in range(nm):
        u = mu[m]
        q = math.exp(-2.0 * u * h)
        den = -u * math.expm1(-2.0 * u * h) - nu * (1.0 + q)
        pre = w[m] * (u + nu) / (u * den)
        t1 = -(u + nu) / (u - nu)
        col = N_FACTORS * m
        for i in range(nf):
            a1 = math.exp(u * (z[i] - h))
            b = math.exp(-u * (z[i] + h))
            d = math.exp(-u * (z[i] + 2.0 * h))
            cs = math.cos(u * y[i])
            sn = math.sin(u * y[i])
            f = (pre * (t1 * a1 - b), -pre * a1, -pre * d)
            fz = (pre * u * (t1 * a1 + b), -pre * u * a1, pre * u * d)
            for j in range(N_FACTORS):
                fr[0, 0, i, col + j] = f[j] * cs
                fr[0, 1, i, col + j] = -u * f[j] * sn
                fr[0, 2, i, col + j] = fz[j] * cs
                fr[1, 0, i, col + j] = f[j] * sn
                fr[1, 1, i, col + j] = u * f[j] * cs
                fr[1, 2, i, col + j] = fz[j] * sn
    # the pole at mu = k: residue (k + nu) / (k Den'(k)) [-exp(k Z1) - e2 - e3 - e4] cos(k x)
    q = math.exp(-2.0 * k * h)
    dden = -math.expm1(-2.0 * k * h) + 2.0 * h * q * (k + nu)
    prek = (k + nu) / (k * dden)
    for p in range(2):
        u = k if p == 0 else nu
        col = N_FACTORS * (nm + p)
        wt = wk if p == 0 else wn
        for i in range(nf):
            cs = math.cos(u * y[i])
            sn = math.sin(u * y[i])
            if p == 0:
                ez = math.exp(k * z[i])
                bb = math.exp(-2.0 * k * (z[i] + h))
                f2 = -prek * math.exp(k * (z[i] - h))
                f3 = -prek * math.exp(-k * (z[i] + 2.0 * h))
                f = (-prek * ez * (1.0 + bb), f2, f3)
                fz = (-prek * k * ez * (1.0 - bb), k * f2, -k * f3)
            else:  # the pole at mu = nu: residue 2 exp(nu Z1) cos(nu x)
                en = 2.0 * math.exp(nu * z[i])
                f = (en, 0.0, 0.0)
                fz = (nu * en, 0.0, 0.0)
            for j in range(N_FACTORS):
                for part in range(2):
                    c = wt.real if part == 0 else wt.imag
                    v = (c * f[j] * cs, -c * u * f[j] * sn, c * fz[j] * cs,
                         c * f[j] * sn, c * u * f[j] * cs, c * fz[j] * sn)
                    for r in range(6):
                        if part == 0:
                            fr[r // 3, r % 3, i, col + j] = v[r]
                        else:
                            fi[r // 3, r % 3, i, N_FACTORS * p + j] = v[r]
    return fr, fi


@njit(cache=True)
def correction_source_factors(eta, zeta, mu, nu, h, k):
    """Source-point factors (2, N_FACTORS (M + 2), n_s) of the correction on the shared nodes, the
    mirror source (-eta, weight s) included (first index: s = +1, then s = -1); rows as the columns of
    :func:`correction_field_factors`."""
    ns = eta.size
    nm = mu.size
    out = np.zeros((2, N_FACTORS * (nm + 2), ns))
    for m in range(nm + 2):
        u = mu[m] if m < nm else (k if m == nm else nu)
        row = N_FACTORS * m
        for j in range(ns):
            cs = 2.0 * math.cos(u * eta[j])
            sn = 2.0 * math.sin(u * eta[j])
            e = (math.exp(u * (zeta[j] - h)) if m < nm else math.exp(u * zeta[j]),
                 math.exp(-u * (zeta[j] + h)) if m <= nm else 0.0,
                 math.exp(-u * (zeta[j] + 2.0 * h)) if m <= nm else 0.0)
            for i in range(N_FACTORS):
                out[0, row + i, j] = cs * e[i]
                out[1, row + i, j] = sn * e[i]
    return out
