"""Numba kernels of the 2-D deep-water free-surface Green function and its straight-panel integrals.

Frame: y horizontal, z up, fluid in z < 0, time factor ``exp(-i omega t)``, ``K = omega^2 / g``.
For a source at (eta, zeta) and a field point (y, z), with the complex "geometric" variable
``w = (z + zeta) + i (y - eta)`` (Re w <= 0) the Green function is

    G = ln r1 - ln r2 - 2 Re F(K w) - 2 pi i Re exp(K w)

r1 the distance to the source, r2 to its image (eta, -zeta) above the free surface and

    F(W) = exp(W) [E1(W) + i pi sgn(Im W)],

the analytic continuation (across the negative real axis) of
``PV int_0^inf exp(k w) / (k - K) dk``. G satisfies ``G_z = K G`` on z = 0 and behaves as
``-2 pi i exp(K (z + zeta)) exp(i K |y - eta|)`` far away (outgoing waves). In the limit
K -> inf, G -> ln r1 - ln r2 (phi = 0 on the free surface, negative image).

Only the real (geometric) parts of F and exp(K w) enter; the physical imaginary unit multiplies
``Re exp(K w)`` only. Because ``dF/dw = K F - 1/w`` and w is linear along a straight panel, the
panel integrals of F, of its gradient and of exp(K w) are closed forms in the end-point values
(Frank 1967): one E1 evaluation per (field point, panel vertex) pair.

All kernels are pure functions on floats / complex / plain arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

EULER_GAMMA = np.euler_gamma  # (numpy's constant)
TWO_PI = 2.0 * math.pi


@njit(cache=True)
def _e1_series(z):
    """E1(z) = -gamma - log z - sum_{n>=1} (-z)^n / (n n!), principal branch."""
    mz = -z
    term = mz  # (-z)^n / n!
    s = term
    az = abs(z)
    n = 1
    while n < 1000:
        n += 1
        term = term * mz / n
        d = term / n
        s += d
        if n > az and (d.real * d.real + d.imag * d.imag) < 1e-32 * (s.real * s.real + s.imag * s.imag):
            break
    return -EULER_GAMMA - np.log(z) - s


@njit(cache=True)
def _expe1_cfrac(z):
    """exp(z) E1(z) by the continued fraction 1 / (z + 1 - 1/(z + 3 - 4/(z + 5 - ...))), modified Lentz.

    Used for |z| >= 40 only, where it converges in a few tens of terms in the whole plane; computed
    without the factor exp(-z), so it neither overflows nor underflows in the left half-plane. On the cut
    (Im z = +0, Re z < 0) the imaginary part ``-pi exp(z)`` of the value from above is added.
    """
    tiny = 1e-300
    b = z + 1.0
    c = 1.0 / tiny + 0j
    d = 1.0 / b
    h = d
    for i in range(1, 2000):
        an = -float(i * i)
        b = b + 2.0
        d = 1.0 / (an * d + b)
        c = b + an / c
        if c == 0:
            c = tiny + 0j
        de = c * d
        h = h * de
        dr = de.real - 1.0
        if dr * dr + de.imag * de.imag < 1e-32:
            break
    if z.imag == 0.0 and z.real < 0.0:
        h = complex(h.real, -math.pi * math.exp(z.real))
    return h


@njit(cache=True)
def _expe1_asymptotic(z):
    """exp(z) E1(z) ~ sum_n (-1)^n n! / z^(n+1), stopped at the smallest term (|z| large)."""
    term = 1.0 / z
    s = term
    for n in range(1, 200):
        new = -term * n / z
        if abs(new) > abs(term):
            break
        term = new
        s += term
        if abs(term) < 1e-16 * abs(s):
            break
    return s


@njit(cache=True)
def expe1(z):
    """Reference exp(z) E1(z) for complex z, principal branch (value from above on the negative real axis).

    Power series for |z| <= 2 or (|z| + Re z < 14 and |z| < 40) (it loses about exp(|z| + Re z) in
    relative precision, harmless there), asymptotic series for |z| > 40 away from the negative axis,
    continued fraction elsewhere (|z| >= 40 near the negative axis, |z| + Re z >= 14 at moderate |z|).
    """
    z = complex(z.real, z.imag if z.imag != 0.0 else 0.0)
    r = abs(z)
    if r == 0.0:
        return complex(np.inf, 0.0)
    if r <= 2.0 or (r + z.real < 14.0 and r < 40.0):
        return np.exp(z) * _e1_series(z)
    if r > 40.0 and z.real > -r * 0.7:
        return _expe1_asymptotic(z)
    return _expe1_cfrac(z)


@njit(cache=True)
def e1(z):
    """Exponential integral E1(z) for complex z, principal branch (cut on the negative real axis).

    On the cut (Im z == 0, Re z < 0) the value from above (Im z = +0) is returned. Branches as
    :func:`expe1`.
    """
    z = complex(z.real, z.imag if z.imag != 0.0 else 0.0)
    r = abs(z)
    if r == 0.0:
        return complex(np.inf, 0.0)
    if r <= 2.0 or (r + z.real < 14.0 and r < 40.0):
        return _e1_series(z)
    return expe1(z) * np.exp(-z)


@njit(cache=True)
def wave_f(w):
    """F(W) = exp(W) [E1(W) + i pi sgn(Im W)], analytic in Re W < 0 (Im W = 0 taken as +0)."""
    zz = complex(w.real, w.imag if w.imag != 0.0 else 0.0)
    sgn = 1.0 if zz.imag >= 0.0 else -1.0
    return expe1(zz) + 1j * math.pi * sgn * np.exp(zz)


@njit(cache=True)
def log_cut_positive(w):
    """log w with the branch cut on the positive real axis (arg in [0, 2 pi)): analytic in Re w < 0."""
    a = math.atan2(w.imag, w.real)
    if a < 0.0:
        a += TWO_PI
    return complex(math.log(abs(w)), a)


@njit(cache=True)
def rankine_segment(py, pz, ay, az, by, bz, on_segment):
    """Integrals of ln r over the segment A-B for the field point P.

    Returns (I, Iy, Iz): ``int ln|P - Q| dl`` and its derivatives with respect to P (y, z).
    With ``on_segment`` True, P is taken to lie on the segment (self influence): the gradient
    returned is then the principal value (tangential part) only, the normal jump is left to the caller.
    """
    ly = by - ay
    lz = bz - az
    length = math.hypot(ly, lz)
    ty = ly / length
    tz = lz / length
    # local coordinates: s along the segment from A, h normal (rotated +90 deg from the tangent)
    dy = py - ay
    dz = pz - az
    s = dy * ty + dz * tz
    h = -dy * tz + dz * ty
    u1 = s
    u2 = s - length
    if on_segment:
        h = 0.0
    r1sq = u1 * u1 + h * h
    r2sq = u2 * u2 + h * h
    f1 = 0.5 * u1 * math.log(r1sq) - u1 if r1sq > 0 else 0.0
    f2 = 0.5 * u2 * math.log(r2sq) - u2 if r2sq > 0 else 0.0
    if h != 0.0:
        f1 += h * math.atan(u1 / h)
        f2 += h * math.atan(u2 / h)
    val = f1 - f2
    # d/ds int ln r dt = 0.5 ln(r1sq / r2sq); d/dh = atan(u1/h) - atan(u2/h) (angle subtended)
    if r1sq > 0 and r2sq > 0:
        ds = 0.5 * math.log(r1sq / r2sq)
    else:
        ds = 0.0
    if h != 0.0:
        dh = math.atan(u1 / h) - math.atan(u2 / h)
    else:
        dh = 0.0
    gy = ds * ty - dh * tz
    gz = ds * tz + dh * ty
    return val, gy, gz


@njit(cache=True)
def wave_vertex_values(py, pz, vy, vz, kk, out_f, out_e, out_l):
    """F(K w), exp(K w) and log_cut(K w) at the vertices (vy, vz) for the field point (py, pz)."""
    for m in range(vy.shape[0]):
        w = complex(pz + vz[m], py - vy[m])
        kw = kk * w
        out_f[m] = wave_f(kw)
        out_e[m] = np.exp(kw)
        if kw.real == 0.0 and kw.imag == 0.0:
            out_l[m] = 0.0
        else:
            out_l[m] = log_cut_positive(kw)


@njit(cache=True)
def wave_panel(fa, fb, ea, eb, la, lb, c, kk):
    """Wave-part integrals over one straight panel from its vertex values.

    ``c = dw/dl`` along the panel (unit complex). Returns (pot_re, pot_im, gy_re, gy_im, gz_re, gz_im):
    the integral over the panel of the wave part ``-2 Re F - 2 pi i Re exp(K w)`` of G and of its
    y and z derivatives at the field point (real and imaginary physical parts).
    """
    dfl = (fb + lb) - (fa + la)
    de = eb - ea
    dff = fb - fa
    pot_re = -2.0 * (dfl / (c * kk)).real
    pot_im = -TWO_PI * (de / (c * kk)).real
    gz_re = -2.0 * (dff / c).real
    gz_im = -TWO_PI * (de / c).real
    gy_re = -2.0 * (1j * dff / c).real
    gy_im = -TWO_PI * (1j * de / c).real
    return pot_re, pot_im, gy_re, gy_im, gz_re, gz_im


def green_function(y, z, eta, zeta, wave_number):
    """Point value of G(y, z; eta, zeta) (complex), for tests and diagnostics (not vectorised)."""
    w = complex(z + zeta, y - eta)
    r1 = np.hypot(y - eta, z - zeta)
    r2 = np.hypot(y - eta, z + zeta)
    kw = wave_number * w
    return (np.log(r1) - np.log(r2) - 2.0 * wave_f(kw).real) - 2j * np.pi * np.exp(kw).real


def e1_vec(z):
    """Vectorised :func:`e1` over a complex array (for tests)."""
    z = np.asarray(z, dtype=complex)
    out = np.empty(z.shape, dtype=complex)
    flat = z.ravel()
    res = out.ravel()
    for i in range(flat.size):
        res[i] = e1(flat[i])
    return out


# --------------------------------------------------------------------------------------------------
# Fast exp(W) E1(W) in the left half-plane: multi-level table + Taylor series from the nearest node
# --------------------------------------------------------------------------------------------------
#: Levels k of the table: level k serves max(-Re W, |Im W|) in [2^k, 2^(k+1)). The top level is
#: limited by the forward Taylor recurrence, which amplifies rounding by about exp(|h|) (|h| <= 5.7 at
#: k = 7); above it the asymptotic series with 8 terms is accurate to < 1e-16. The bottom level (-8
#: until issue 19's seventh 2-D round) reaches down to |W| ~ 2^-12 so that the lowest section frequency
#: of a strip-theory grid (K ~ 1e-3 1/m: most (field point, vertex) pairs of a section at |K w| < 2^-8)
#: stays on the table: the series below it took ~4 times a table value there.
FAST_LEVEL_MIN = -12
# (numba freezes these module constants into the cached code of the kernels that use them, in other
# files too: frank_fast, multipole, lewis, frank_depth, and it notices only a change of the caller's
# own file. After changing one here, delete the caches: find striptheory -name '*.nb[ic]' -delete.)
FAST_LEVEL_MAX = 7
#: Grid intervals per 2^k on each axis of a level (node spacing 2^k / FAST_CELLS), a power of two.
FAST_CELL_BITS = 4
FAST_CELLS = 1 << FAST_CELL_BITS
#: Taylor terms beyond the node value; the step ratio |h / W0| is at most 1 / (sqrt(2) (FAST_CELLS - 1/2)).
#: (:func:`expe1_fast` evaluates the degree-6 polynomial explicitly.)
FAST_ORDER = 6
#: Per level: 1 / node spacing (exact powers of two).
_LEVEL_SCALE = np.array([2.0 ** (FAST_CELL_BITS - k) for k in range(FAST_LEVEL_MIN, FAST_LEVEL_MAX + 1)])


def _expe1_vec(z: np.ndarray) -> np.ndarray:
    """:func:`expe1` on an array of nonzero ``z`` with Im z >= 0 in numpy: the same branches and the same
    recurrences, each point stopped where the scalar loop stops. Builds the node table without compiling
    a numba entry point for it (about 0.5 s of a first run)."""
    z = np.asarray(z, dtype=complex)
    r = np.abs(z)
    out = np.empty(z.shape, dtype=complex)
    series = (r <= 2.0) | ((r + z.real < 14.0) & (r < 40.0))
    asym = ~series & (r > 40.0) & (z.real > -r * 0.7)
    cfrac = ~series & ~asym
    if series.any():  # exp(z) E1(z), E1 by its power series (_e1_series)
        zs = z[series]
        mz = -zs
        acc = mz.copy()
        # the points still iterating, compacted (their sums written back once they stop)
        live, term, acc_l, mz_l, az_l = np.arange(zs.size), mz.copy(), mz.copy(), mz, np.abs(zs)
        n = 1
        while n < 1000 and live.size:
            n += 1
            term = term * mz_l / n
            d = term / n
            acc_l = acc_l + d
            s2 = acc_l.real ** 2 + acc_l.imag ** 2
            done = (n > az_l) & ((d.real * d.real + d.imag * d.imag) < 1e-32 * s2)
            acc[live[done]] = acc_l[done]
            keep = ~done
            live, term, acc_l, mz_l, az_l = live[keep], term[keep], acc_l[keep], mz_l[keep], az_l[keep]
        acc[live] = acc_l  # any left at n = 1000
        out[series] = np.exp(zs) * (-EULER_GAMMA - np.log(zs) - acc)
    if asym.any():  # _expe1_asymptotic, stopped at the smallest term
        za = z[asym]
        term = 1.0 / za
        acc = term.copy()
        live = np.arange(za.size)
        for n in range(1, 200):
            if not live.size:
                break
            new = -term[live] * n / za[live]
            grow = np.abs(new) > np.abs(term[live])
            keep = live[~grow]
            term[keep] = new[~grow]
            acc[keep] += term[keep]
            live = keep[~(np.abs(term[keep]) < 1e-16 * np.abs(acc[keep]))]
        out[asym] = acc
    if cfrac.any():  # _expe1_cfrac, modified Lentz
        zc = z[cfrac]
        tiny = 1e-300
        b = zc + 1.0
        c = np.full(zc.shape, 1.0 / tiny + 0j)
        d = 1.0 / b
        h = d.copy()
        live = np.arange(zc.size)  # the points still iterating, their state compacted
        h_l = h.copy()
        for i in range(1, 2000):
            if not live.size:
                break
            an = -float(i * i)
            b = b + 2.0
            d = 1.0 / (an * d + b)
            c = b + an / c
            c = np.where(c == 0, tiny + 0j, c)
            de = c * d
            h_l = h_l * de
            dr = de.real - 1.0
            keep = ~(dr * dr + de.imag * de.imag < 1e-32)
            h[live[~keep]] = h_l[~keep]
            live, b, c, d, h_l = live[keep], b[keep], c[keep], d[keep], h_l[keep]
        h[live] = h_l  # any left after the last step
        cut = (zc.imag == 0.0) & (zc.real < 0.0)
        h[cut] = h[cut].real - 1j * math.pi * np.exp(zc.real[cut])
        out[cfrac] = h
    return out


def _build_expe1_table(levels: np.ndarray, cells: int, order: int) -> np.ndarray:
    """The node table of :func:`expe1_table` (numpy; every level in one :func:`_expe1_vec` call, whose
    recurrences then run once over all nodes instead of once per level: 0.03 s instead of 0.07 s)."""
    nn = 2 * cells + 1
    tab = np.zeros((levels.size, nn, nn, order + 1), dtype=np.complex128)
    iy, ix = np.meshgrid(np.arange(nn), np.arange(nn), indexing="ij")
    d = np.array([math.ldexp(1.0, int(k)) / cells for k in levels])[:, None]
    w0 = (-ix.ravel()[None, 1:] * d + 1j * (iy.ravel()[None, 1:] * d))  # all nodes but W0 = 0 (the first)
    # b_n = c_n d^n, c_n the Taylor coefficients: b_n = (b_{n-1} d + (-d / W0)^n) / n
    b = _expe1_vec(w0.ravel()).reshape(w0.shape)
    t = -d / w0
    tn = t.copy()
    rows = tab.reshape(levels.size, nn * nn, order + 1)
    rows[:, 1:, 0] = b
    for n in range(1, order + 1):
        b = (b * d + tn) / n
        rows[:, 1:, n] = b
        tn = tn * t
    return tab


_TABLE_CACHE: list = []


def expe1_table() -> np.ndarray:
    """Node table for :func:`expe1_fast`: (levels, 2 c + 1, 2 c + 1, FAST_ORDER + 1) complex, read-only.

    ``[m, iy, ix, n]`` is ``c_n d^n``: the n-th Taylor coefficient of exp(W) E1(W) about the node
    ``W0 = (-ix + i iy) d`` times the node spacing ``d = 2^k / c`` to the n, ``k = FAST_LEVEL_MIN + m``,
    ``c = FAST_CELLS`` (upper-left quadrant). Built once per process (about 0.03 s, numpy) by the
    branches and recurrences of the reference :func:`expe1` and kept.
    """
    if not _TABLE_CACHE:
        levels = np.arange(FAST_LEVEL_MIN, FAST_LEVEL_MAX + 1, dtype=np.int64)
        tab = _build_expe1_table(levels, FAST_CELLS, FAST_ORDER)
        tab.setflags(write=False)
        _TABLE_CACHE.append(tab)
    return _TABLE_CACHE[0]


@njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def expe1_left_off_table(x, y):
    """exp(W) E1(W) at ``W = -x + i y`` with x >= 0, y >= 0, W != 0, where :func:`expe1_fast` has no
    table level (the left half-plane part of :func:`_expe1_off_table`, on its own so that a kernel that
    only meets Re W <= 0 compiles no more than this): max(x, y) >= 2^(FAST_LEVEL_MAX + 1) by the
    asymptotic series (8 terms), smaller |W| (max(x, y) < 2^FAST_LEVEL_MIN) by the power series of E1
    (8 terms reach 1e-26 there). Returns the real and imaginary parts: written in real arithmetic,
    it compiles in about a third of the time of the same sums in numba's complex type (0.3 against
    0.7-1.2 s on its own; the values agree to 1 ulp)."""
    m = x if x > y else y
    if m >= math.ldexp(1.0, FAST_LEVEL_MAX + 1):
        d = x * x + y * y
        ur = -x / d  # u = 1 / W
        ui = -y / d
        gr = 1.0 - 7.0 * ur  # g = 1 - n u g, n = 7 .. 1
        gi = -7.0 * ui
        for n in range(6, 0, -1):
            pr = ur * gr - ui * gi
            pi_ = ur * gi + ui * gr
            gr = 1.0 - n * pr
            gi = -n * pi_
        return ur * gr - ui * gi, ur * gi + ui * gr
    tr = x  # (-W)^n / n!, -W = x - i y
    ti = -y
    ar = tr
    ai = ti
    for n in range(2, 9):
        nr = (tr * x + ti * y) / n
        ti = (ti * x - tr * y) / n
        tr = nr
        ar += tr / n
        ai += ti / n
    e = math.exp(-x)
    cr = e * math.cos(y)
    ci = e * math.sin(y)
    br = -EULER_GAMMA - math.log(math.hypot(x, y)) - ar
    bi = -math.atan2(y, -x) - ai
    return cr * br - ci * bi, cr * bi + ci * br


@njit(cache=True)
def _expe1_off_table(w):
    """exp(W) E1(W) where :func:`expe1_fast` has no table level, in one function of real math calls
    (it is compiled, and optimised again, inside every kernel that calls :func:`expe1_fast`; calling
    :func:`expe1` here cost ~1 s of a first run for points those kernels rarely or never reach):

    * Re W <= 0: :func:`expe1_left_off_table` (asymptotic series for large, power series for small |W|);
    * Re W > 0 with |W| + Re W < 14: the power series of E1 (as :func:`expe1`; 80 terms up to |W| = 14);
    * Re W > 0 beyond: the continued fraction of :func:`_expe1_cfrac` (it converges there).
    """
    x = -w.real
    y = w.imag
    lower = y < 0.0
    if lower:
        y = -y
    r = math.hypot(x, y)
    if r == 0.0:
        return complex(np.inf, 0.0)
    z = complex(-x, y)
    if x >= 0.0:
        gr, gi = expe1_left_off_table(x, y)
        g = complex(gr, gi)
    elif r - x < 14.0:
        term = -z  # (-z)^n / n!
        acc = term
        for n in range(2, 81):
            term = term * (-z) / n
            acc += term / n
        e = math.exp(-x)
        g = complex(e * math.cos(y), e * math.sin(y)) * (
            -EULER_GAMMA - complex(math.log(r), math.atan2(y, -x)) - acc)
    else:  # Re z > 0: no cut
        g = _expe1_cfrac(z)
    if lower:
        return g.conjugate()
    return g


@njit(cache=True)
def expe1_fast(w, table):
    """exp(W) E1(W) for Re W <= 0 (principal branch; value from above on the cut) from the node table.

    The upper-branch function g(W) = exp(W) E1(W) obeys g' = g - 1/W, so its Taylor coefficients
    about a node W0 follow from g(W0) and 1/W0 alone: ``c_n = (c_{n-1} + (-1/W0)^n) / n``. The table
    holds ``c_n d^n`` (n <= FAST_ORDER) at the nodes of the level that holds W, and
    ``g(W) = sum c_n d^n u^n`` with ``u = (W - W0) / d`` (|u| <= 1/sqrt 2) by Estrin's scheme. The step
    ratio |W - W0| / |W0| is < 0.046, so FAST_ORDER = 6 leaves a relative error < 1e-9 (tested against
    scipy.special.exp1 and mpmath). Lower half-plane by reflection g(conj W) = conj g(W);
    |W| < 2^FAST_LEVEL_MIN by the power series, max(-Re W, |Im W|) >= 2^(FAST_LEVEL_MAX + 1) by the
    asymptotic series. For Re W > 0 (not in the table) the series or continued fraction of
    :func:`_expe1_off_table`.
    """
    x = -w.real
    y = w.imag
    lower = y < 0.0
    if lower:
        y = -y
    m = x if x > y else y
    mant, ex = math.frexp(m)  # m = mant 2^ex, mant in [0.5, 1): level k = ex - 1
    lev = ex - 1 - FAST_LEVEL_MIN
    if x < 0.0 or lev < 0 or lev > FAST_LEVEL_MAX - FAST_LEVEL_MIN:
        return _expe1_off_table(w)  # out of line: keeps this function small enough to be inlined
    sc = _LEVEL_SCALE[lev]  # 1 / d, d = 2^k / FAST_CELLS
    sx = x * sc
    sy = y * sc
    ix = int(sx + 0.5)
    iy = int(sy + 0.5)
    u = complex(ix - sx, sy - iy)
    c = table[lev, iy, ix]
    # Estrin's scheme for the degree-6 polynomial (shorter dependency chain than Horner's)
    u2 = u * u
    g = (c[0] + c[1] * u + u2 * (c[2] + c[3] * u)) + (u2 * u2) * (c[4] + c[5] * u + u2 * c[6])
    if lower:
        return g.conjugate()
    return g


def expe1_fast_vec(z, table=None):
    """Vectorised :func:`expe1_fast` over a complex array (tests, benchmarks)."""
    table = expe1_table() if table is None else table
    z = np.asarray(z, dtype=complex)
    return _expe1_fast_loop(z.ravel(), table).reshape(z.shape)


@njit(cache=True)
def _expe1_fast_loop(z, table):
    out = np.empty(z.size, dtype=np.complex128)
    for i in range(z.size):
        out[i] = expe1_fast(z[i], table)
    return out
