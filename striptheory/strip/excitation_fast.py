"""The deep-water incident wave of one heading on the panels in one compiled pass: the Froude-Krylov force
and the incident normal velocity of the Haskind diffraction, without the (n, n_s, n_p) temporaries.

Same formulas as :func:`striptheory.strip.excitation.incident_wave`,
:func:`~striptheory.strip.excitation.froude_krylov` and
:func:`~striptheory.strip.excitation.incident_normal_velocity` (deep water; equal to them up to
round-off, tests/test_strip_fast_paths.py); :func:`striptheory.strip.assembly.strip_coefficients`
uses it for every heading in deep water.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from striptheory.strip.excitation import MODE_PARITY, _global
from striptheory.strip.model import StripModel


def heading_excitation(model: StripModel, omega, beta: float, x_ref: float, y_ref: float, factors,
                       fold: int = 0, trig: tuple[np.ndarray, np.ndarray] | None = None
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Froude-Krylov force (n, 6) in the strip frame and ``d phi0/dn dl`` on the panels for one heading.

    Parameters
    ----------
    model : the strip model; omega : (n,) wave frequencies [rad/s]; beta : wave direction [rad];
    x_ref, y_ref : the phase reference [m] (strip origin at (x_ref, 0, 0));
    factors : :func:`striptheory.strip.excitation.depth_factors` of the model at ``k = omega^2 / g``;
    fold : the first port panel of mirror-image panels (:func:`striptheory.strip.excitation.mirror_parity`),
        0 for none.
    trig : ``(cos, sin)`` of ``k y sin b`` on the panels from :func:`trig_table` (with the same
        ``fold``) for this sin b (b and pi - b share it), or None to compute it here.

    Returns
    -------
    ``(froude_krylov, dphi)``: as :func:`striptheory.strip.excitation.froude_krylov` and
    :func:`striptheory.strip.excitation.incident_normal_velocity` (folded (n, n_s, 2, fold) when
    ``fold``, else (n, n_s, n_p)).
    """
    omega = np.ascontiguousarray(np.atleast_1d(np.asarray(omega, dtype=float)))
    k = omega**2 / model.g
    exp_kz, (g1, g2) = factors
    n, n_s, n_p = exp_kz.shape
    fold = int(fold)
    fk = np.empty((n, 6), dtype=np.complex128)
    dphi = np.empty((n, n_s, 2, fold) if fold else (n, n_s, 1, n_p), dtype=np.complex128)
    w = np.ascontiguousarray(model.weights, dtype=float)
    x_rel = np.ascontiguousarray(model.x - x_ref, dtype=float)
    cos_t, sin_t = trig if trig is not None else trig_table(model, omega, beta, fold)
    args = (k, omega, math.sin(beta), math.cos(beta), x_rel, float(y_ref), cos_t, sin_t,
            np.ascontiguousarray(exp_kz), np.ascontiguousarray(g1), np.ascontiguousarray(g2),
            np.ascontiguousarray(model.panel_y, dtype=float),
            np.ascontiguousarray(model.panel_length, dtype=float),
            np.ascontiguousarray(model.panel_normal, dtype=float), w,
            np.ascontiguousarray(w * (model.x - x_ref)), float(model.rho), float(model.g))
    if fold:
        _heading_kernel(*args, fold, fk, dphi)
    else:
        _heading_kernel_full(*args, fk, dphi)
    return fk, (dphi if fold else dphi[:, :, 0])


def mirror_potentials(potential: np.ndarray, h: int, rtol: float = 1e-12) -> bool:
    """True if ``potential[..., m, h + p] == s_m potential[..., m, h - 1 - p]`` to round-off for every
    frequency, station, mode and port panel p (``s_m``: -1, 1, -1 for sway, heave, roll), i.e. the
    potentials have the parities :func:`striptheory.strip.excitation.mirror_parity` checks.

    To round-off: the real and imaginary parts within ``rtol`` of the largest real or imaginary part
    of that frequency, station and mode. A splined potential (:mod:`striptheory.strip.section_grid`)
    is a matrix product whose blocking may round a panel and its mirror differently, by ~1e-17
    relative; a non-finite value is never a mirror. The folded sums then read the port half only,
    which differs from the full sum by that round-off.

    In numpy on the real and imaginary parts (no complex modulus; a few ms once per run; a compiled
    loop would cost its compilation and a cache load in every process)."""
    pot = np.ascontiguousarray(potential, dtype=np.complex128)  # for the float view below
    h = int(h)
    n = pot.shape[-1] - h
    if pot.shape[-2] != 3 or n != h:
        return False
    scale = np.max(np.abs(pot.view(np.float64)), axis=-1, keepdims=True)  # re, im interleaved
    if not np.all(np.isfinite(scale)):
        return False
    off = pot[..., h:] - np.array(MODE_PARITY)[:, None] * pot[..., h - 1::-1]
    return bool(np.all(np.max(np.abs(off.view(np.float64)), axis=-1, keepdims=True) <= rtol * scale))


def trig_table(model: StripModel, omega, beta: float, fold: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``cos(k y sin b)`` and ``sin(k y sin b)`` (n, n_s, n_p - fold) on the panels from ``fold`` on (the
    port panels of mirror-image sections, :func:`heading_excitation`), k = omega^2 / g.

    Compiled: numpy's cos and sin of the same arguments (the same bits) take ~1.7x as long here."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    k = omega**2 / model.g
    py = np.ascontiguousarray(model.panel_y[:, int(fold):], dtype=float)
    cos_t = np.empty((k.size,) + py.shape)
    sin_t = np.empty_like(cos_t)
    _trig_kernel(k, math.sin(beta), py, cos_t, sin_t)
    return cos_t, sin_t


@njit(cache=True)
def _trig_kernel(k, sin_b, py, cos_t, sin_t):  # pragma: no cover - numba
    for n in range(k.size):
        t = k[n] * sin_b
        for s in range(py.shape[0]):
            for p in range(py.shape[1]):
                arg = t * py[s, p]
                cos_t[n, s, p] = math.cos(arg)
                sin_t[n, s, p] = math.sin(arg)


@njit(cache=True)
def _heading_kernel(k, omega, sin_b, cos_b, x_rel, y_ref, cos_t, sin_t, exp_kz, g1, g2, py, plen, pnrm, w,
                    wx, rho, g, fold, fk, dphi):  # pragma: no cover - numba
    """Fills ``fk`` (n, 6) and ``dphi`` (n, n_s, 2, fold), panels folded; see :func:`heading_excitation`
    and the numpy functions of :mod:`striptheory.strip.excitation`.

    Panel ``fold - 1 - j`` is the mirror of ``fold + j`` (y, n_y and the roll normal odd, the rest
    even, exp(i k y sin b) conjugate): the sums over a mirror pair are written in real arithmetic on the
    port panel: ``e (E + E*) = 2 e Re E`` and ``e (E - E*) = 2i e Im E``. (Unfolded panels:
    :func:`_heading_kernel_full`, a separate entry point with its own copy of the loops, so that the
    common symmetric case compiles and loads only this one.)"""
    n_w, n_s, n_p = exp_kz.shape
    rg = rho * g
    for n in range(n_w):
        kn = k[n]
        amp = kn * (-1j * g / omega[n])
        f0 = 0.0j
        f1 = 0.0j
        f2 = 0.0j
        f3 = 0.0j
        f4 = 0.0j
        f5 = 0.0j
        for s in range(n_s):
            pa = kn * (x_rel[s] * cos_b - y_ref * sin_b)
            phase = complex(math.cos(pa), math.sin(pa))
            ap = amp * phase
            sway = 0.0
            heave = 0.0
            roll = 0.0
            r1 = 0.0
            rz = 0.0
            ry = 0.0
            for j in range(n_p - fold):
                p = fold + j
                c = cos_t[n, s, j]
                sn = sin_t[n, s, j]
                el = exp_kz[n, s, p] * plen[s, p]
                n0 = pnrm[s, p, 0]
                n1 = pnrm[s, p, 1]
                sway += el * n0 * sn
                heave += el * n1 * c
                roll += el * pnrm[s, p, 2] * sn
                lnz = plen[s, p] * n1
                r1 += g1[n, s, p] * lnz * c
                rz += g2[n, s, p] * lnz * c
                ry += g1[n, s, p] * lnz * py[s, p] * sn
                dphi[n, s, 0, j] = ap * (2j * (el * (n1 * sn + sin_b * n0 * c)))
                dphi[n, s, 1, j] = ap * (2.0 * (el * (n1 * c - sin_b * n0 * sn)))
            a_sway = 2j * sway
            a_heave = complex(2.0 * heave, 0.0)
            a_roll = 2j * roll
            s1 = complex(2.0 * r1, 0.0)
            sz = complex(2.0 * rz, 0.0)
            sy = 2j * ry
            c = -rg * phase
            fy, fz, fr = c * a_sway, c * a_heave, c * a_roll
            f1 += fy * w[s]
            f5 += fy * wx[s]
            f2 += fz * w[s]
            f4 -= fz * wx[s]
            f3 += fr * w[s]
            dpdx = rg * 1j * kn * cos_b * phase * w[s]
            f0 -= dpdx * s1
            f4 -= dpdx * sz
            f5 += dpdx * sy
        fk[n, 0] = f0
        fk[n, 1] = f1
        fk[n, 2] = f2
        fk[n, 3] = f3
        fk[n, 4] = f4
        fk[n, 5] = f5


@njit(cache=True)
def _heading_kernel_full(k, omega, sin_b, cos_b, x_rel, y_ref, cos_t, sin_t, exp_kz, g1, g2, py, plen,
                         pnrm, w, wx, rho, g, fk, dphi):  # pragma: no cover - numba
    """:func:`_heading_kernel` for panels that are not mirror pairs: complex sums over every panel,
    ``dphi`` (n, n_s, 1, n_p)."""
    n_w, n_s, n_p = exp_kz.shape
    ey = np.empty(n_p, dtype=np.complex128)
    dp = np.empty(n_p, dtype=np.complex128)
    rg = rho * g
    for n in range(n_w):
        kn = k[n]
        amp = kn * (-1j * g / omega[n])
        f0 = 0.0j
        f1 = 0.0j
        f2 = 0.0j
        f3 = 0.0j
        f4 = 0.0j
        f5 = 0.0j
        for s in range(n_s):
            pa = kn * (x_rel[s] * cos_b - y_ref * sin_b)
            phase = complex(math.cos(pa), math.sin(pa))
            ap = amp * phase
            for p in range(n_p):
                ey[p] = complex(cos_t[n, s, p], sin_t[n, s, p])
            a_sway = 0.0j
            a_heave = 0.0j
            a_roll = 0.0j
            s1 = 0.0j
            sz = 0.0j
            sy = 0.0j
            for p in range(n_p):
                ep = exp_kz[n, s, p] * ey[p]
                el = ep * plen[s, p]
                a_sway += el * pnrm[s, p, 0]
                a_heave += el * pnrm[s, p, 1]
                a_roll += el * pnrm[s, p, 2]
                lnz = plen[s, p] * pnrm[s, p, 1]
                g1ey = g1[n, s, p] * ey[p]
                s1 += g1ey * lnz
                sz += (g2[n, s, p] * ey[p]) * lnz
                sy += g1ey * (lnz * py[s, p])
                dp[p] = ap * ep * ((pnrm[s, p, 1] + 1j * sin_b * pnrm[s, p, 0]) * plen[s, p])
            for p in range(n_p):
                dphi[n, s, 0, p] = dp[p]
            c = -rg * phase
            fy, fz, fr = c * a_sway, c * a_heave, c * a_roll
            f1 += fy * w[s]
            f5 += fy * wx[s]
            f2 += fz * w[s]
            f4 -= fz * wx[s]
            f3 += fr * w[s]
            dpdx = rg * 1j * kn * cos_b * phase * w[s]
            f0 -= dpdx * s1
            f4 -= dpdx * sz
            f5 += dpdx * sy
        fk[n, 0] = f0
        fk[n, 1] = f1
        fk[n, 2] = f2
        fk[n, 3] = f3
        fk[n, 4] = f4
        fk[n, 5] = f5


# ---------------------------------------------------------------------------------- shared by sin b
# The incident wave on the panels depends on the heading only through exp(i k y sin b) and the x phase
# exp(i k ((x - x_ref) cos b - y_ref sin b)), which is one complex factor per (frequency, station). On
# mirror-image panels the y part folds into real sums and real normal-velocity weights, so everything
# per panel is shared by b and pi - b (the same sin b), and the Haskind sums are real-weighted sums of
# the potentials, linear in them, so that each (wave frequency, 2-D grid frequency) pair is summed once
# for every heading and speed that needs it (:func:`striptheory.strip.assembly.strip_coefficients`).

def port_layout(model: StripModel, fold: int) -> tuple:
    """The port panels of mirror-image sections with the stations last (so that the compiled loops run
    over contiguous stations), for :func:`shared_excitation`: y, z, length (n_q, n_s), the normals
    (3, n_q, n_s) and the real and imaginary parts of the potentials (n_grid, 3, n_q, n_s)."""
    port = slice(int(fold), None)
    py, pz, plen = (np.ascontiguousarray(a[:, port].T, dtype=float)
                    for a in (model.panel_y, model.panel_z, model.panel_length))
    nrm = np.ascontiguousarray(model.panel_normal[:, port].transpose(2, 1, 0), dtype=float)
    pot = np.asarray(model.potential)[..., port]
    shape = (pot.shape[0], 3, pot.shape[3], pot.shape[1])
    pot_re, pot_im = np.empty(shape), np.empty(shape)
    pot_re[...] = pot.real.transpose(0, 2, 3, 1)
    pot_im[...] = pot.imag.transpose(0, 2, 3, 1)
    return py, pz, plen, nrm, pot_re, pot_im


#: the factor per mode (sway, heave, roll) of the folded Haskind sums of :func:`shared_excitation`:
#: the contraction is ``a (1j P_0, P_1, 1j P_2)``
FOLDED_MODE_FACTOR = np.array([1j, 1.0, 1j])


def shared_excitation(model: StripModel, omega, sines, keys, fold: int, layout: tuple | None = None
                      ) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """The heading-independent panel sums and the Haskind sums of every sin b, on the port panels of
    mirror-image sections (``fold`` > 0), deep water.

    Parameters
    ----------
    model : the strip model; omega : (n,) wave frequencies [rad/s];
    sines : (n_c,) the distinct sin b;
    keys : per sin b, the sorted (wave frequency, 2-D grid frequency) pairs its headings and speeds
        interpolate from, as ``n * n_grid + i`` (n_grid the model's 2-D grid size);
    fold : the first port panel (:func:`striptheory.strip.excitation.mirror_parity`);
    layout : :func:`port_layout` of the model and ``fold`` if already made (None: made here).

    Returns
    -------
    sums : per sin b, (n, 6, n_s) real: over the port panels, ``sum e l n_y sin``, ``sum e l n_z cos``,
        ``sum e l n_roll sin``, ``sum G1 l n_z cos``, ``sum G2 l n_z cos``, ``sum G1 l n_z y sin`` with
        ``e = exp(k z)``, ``cos``, ``sin`` of ``k y sin b``, G1, G2 the depth integrals of
        :func:`striptheory.strip.excitation.depth_factors` (k = omega^2 / g); a heading's Froude-Krylov
        force follows with its x phase (:func:`froude_krylov_from_sums`).
    pairs : per sin b, (n_keys, n_s, 3) complex: ``P = sum_p psi_m(w_i)[s, p] q_par(m)[n, s, p]`` with
        the real weights of the folded incident normal velocity ``q_0 = 2 e l (n_z sin + sin b n_y cos)``
        (sway, roll) and ``q_1 = 2 e l (n_z cos - sin b n_y sin)`` (heave): the folded sum of
        :func:`striptheory.strip.excitation.haskind_contraction` is ``a (1j P_0, P_1, 1j P_2)`` with
        ``a = k (-i g / omega) exp(i k ((x - x_ref) cos b - y_ref sin b))`` per frequency and station,
        at a frequency between two grid points the same linear interpolation of the sums at both (up
        to round-off), and for negative encounter frequencies their conjugate (q is real).

    One compiled pass over the wave frequencies (:func:`_shared_kernel`): the depth factors of a
    frequency are read once for every sin b, its weights q stay in cache for the Haskind sums.
    """
    from striptheory.interrupts import compiled_section
    from striptheory.strip.excitation import panel_depth_factors

    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    k = np.ascontiguousarray(omega**2 / model.g)
    n_w, n_grid = omega.size, model.omega.size
    py, pz, plen, nrm, pot_re, pot_im = layout if layout is not None else port_layout(model, fold)
    exp_kz, (g1, g2) = panel_depth_factors(pz, k)                      # (n, n_q, n_s)
    el = np.multiply(exp_kz, plen, out=exp_kz)
    lnz = plen * nrm[1]
    n_c, n_s = len(keys), py.shape[1]
    counts = np.array([kc.size for kc in keys], dtype=np.int64)
    base = np.concatenate([[0], np.cumsum(counts)])
    start = np.empty((n_c, n_w + 1), dtype=np.int64)
    for c, kc in enumerate(keys):
        start[c] = base[c] + np.searchsorted(kc // n_grid, np.arange(n_w + 1), side="left")
    pair_i = np.ascontiguousarray(np.concatenate([kc % n_grid for kc in keys]), dtype=np.int64)
    sums = np.empty((n_c, n_w, 6, n_s))
    out = np.empty((int(base[-1]), n_s, 3), dtype=np.complex128)
    sines = np.ascontiguousarray(sines, dtype=float)
    per_n = max(1, int(base[-1]) // max(1, n_w)) * n_s * 3 * py.shape[0] + n_c * py.shape[0] * n_s
    step = max(1, SHARED_CHUNK_WORK // max(1, per_n))
    work = (np.empty((2,) + py.shape), np.empty(n_s), np.empty(n_s))  # (made here: _shared_kernel)
    for lo in range(0, n_w, step):  # frequencies in chunks: Ctrl-C is taken between two compiled calls
        with compiled_section():
            _shared_kernel(k, sines, py, nrm, lnz, el, g1, g2, pot_re, pot_im, start, pair_i, lo,
                           min(lo + step, n_w), sums, out, work)
    return list(sums), [out[base[c]:base[c + 1]] for c in range(n_c)]


#: panel operations per compiled call of :func:`shared_excitation` (a few ms)
SHARED_CHUNK_WORK = 8_000_000


#: above this |k y sin b| the reduction of :func:`_cos_sin` loses digits (its 3-part pi/2 is exact
#: for |n| < 2^20 multiples); :func:`striptheory.strip.assembly.strip_coefficients` then takes the
#: heading-by-heading path with the library's cos and sin
COS_SIN_MAX_ARGUMENT = 1.0e5


@njit(inline="always")
def _cos_sin(x):  # pragma: no cover - numba
    """cos x and sin x to ~2e-16 absolute for |x| <= :data:`COS_SIN_MAX_ARGUMENT`, in straight-line
    arithmetic that runs in SIMD lanes (the library's cos and sin do not): Cody-Waite reduction by
    pi/2 with a three-part pi/2, then the minimax polynomials of fdlibm's ``__kernel_sin`` and
    ``__kernel_cos`` on |r| <= pi/4 (Sun Microsystems' fdlibm coefficients), and the quadrant by
    selection. Checked against numpy's cos and sin in tests/test_strip_fast_paths.py."""
    fn = math.floor(x * 6.36619772367581382433e-01 + 0.5)
    r = ((x - fn * 1.57079632673412561417e+00) - fn * 6.07710050630396597660e-11) \
        - fn * 2.02226624871116645580e-21
    z = r * r
    sr = r + r * z * (-1.66666666666666324348e-01 + z * (8.33333333332248946124e-03 + z * (
        -1.98412698298579493134e-04 + z * (2.75573137070700676789e-06 + z * (
            -2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))))
    cr = 1.0 - 0.5 * z + z * z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * (
        2.48015872894767294178e-05 + z * (-2.75573143513906633035e-07 + z * (
            2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))))
    quadrant = fn - 4.0 * math.floor(fn * 0.25)  # 0, 1, 2, 3
    sn = sr if quadrant == 0.0 else (cr if quadrant == 1.0 else (-sr if quadrant == 2.0 else -cr))
    c = cr if quadrant == 0.0 else (-sr if quadrant == 1.0 else (-cr if quadrant == 2.0 else sr))
    return c, sn


def cos_sin(x) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_cos_sin` of an array (for the tests)."""
    x = np.ascontiguousarray(x, dtype=float).ravel()
    c, sn = np.empty_like(x), np.empty_like(x)
    _cos_sin_array(x, c, sn)
    return c, sn


@njit(cache=True)
def _cos_sin_array(x, c, sn):  # pragma: no cover - numba
    for i in range(x.size):
        c[i], sn[i] = _cos_sin(x[i])


@njit(cache=True)
def _shared_kernel(k, sines, py, nrm, lnz, el, g1, g2, pot_re, pot_im, start, pair_i, n_lo, n_hi, sums,
                   out, work):  # pragma: no cover - numba
    """Fills ``sums`` (n_c, n, 6, n_s) and ``out`` of :func:`shared_excitation` for the wave frequencies
    ``n_lo <= n < n_hi``: per frequency and sin b the weights q (the formulas of
    :func:`_heading_kernel` without the x phase) and the panel sums, then the Haskind sums of that
    frequency's pairs ``start[c, n] <= kk < start[c, n + 1]``. The innermost loops run over the
    stations (independent sums, each over the panels in their order: SIMD lanes, no reassociation).
    ``work``: the weights q (2, n_q, n_s) and two (n_s,) sums, made by the caller (numba would compile
    an ``np.empty`` of its own for them)."""
    n_q, n_s = py.shape
    n_c = sines.size
    q, acc_re, acc_im = work
    for n in range(n_lo, n_hi):
        kn = k[n]
        for c in range(n_c):
            sin_b = sines[c]
            t = kn * sin_b
            sm = sums[c, n]
            sm[:, :] = 0.0
            for j in range(n_q):
                for s in range(n_s):
                    cs, sn = _cos_sin(t * py[j, s])
                    e = el[n, j, s]
                    e_sway = e * nrm[0, j, s]
                    e_heave = e * nrm[1, j, s]
                    a1 = g1[n, j, s] * lnz[j, s]
                    sm[0, s] += e_sway * sn
                    sm[1, s] += e_heave * cs
                    sm[2, s] += e * nrm[2, j, s] * sn
                    sm[3, s] += a1 * cs
                    sm[4, s] += g2[n, j, s] * lnz[j, s] * cs
                    sm[5, s] += a1 * py[j, s] * sn
                    q[0, j, s] = 2.0 * (e_heave * sn + sin_b * (e_sway * cs))
                    q[1, j, s] = 2.0 * (e_heave * cs - sin_b * (e_sway * sn))
            for kk in range(start[c, n], start[c, n + 1]):
                i = pair_i[kk]
                for m in range(3):
                    par = 1 if m == 1 else 0
                    for s in range(n_s):
                        acc_re[s] = 0.0
                        acc_im[s] = 0.0
                    for j in range(n_q):
                        for s in range(n_s):
                            w = q[par, j, s]
                            acc_re[s] += pot_re[i, m, j, s] * w
                            acc_im[s] += pot_im[i, m, j, s] * w
                    for s in range(n_s):
                        out[kk, s, m] = complex(acc_re[s], acc_im[s])


def froude_krylov_from_sums(model: StripModel, omega, beta: float, sums: np.ndarray, phase: np.ndarray,
                            x_ref: float) -> np.ndarray:
    """The Froude-Krylov force (n, 6) in the strip frame of one heading from the panel sums of its
    sin b (:func:`shared_excitation`) and its x phase
    (:func:`striptheory.strip.excitation.x_phase`); as
    :func:`striptheory.strip.excitation.froude_krylov` (deep water)."""
    omega = np.asarray(omega, dtype=float)
    k = omega**2 / model.g
    rg = model.rho * model.g
    c = -rg * phase
    sectional = np.stack([c * (2j * sums[:, 0]), c * (2.0 * sums[:, 1]), c * (2j * sums[:, 2])], axis=-1)
    fk = _global(model, sectional, x_ref)
    dpdx = (rg * 1j * math.cos(beta)) * k[:, None] * phase * model.weights[None, :]
    fk[:, 0] = -np.sum(dpdx * (2.0 * sums[:, 3]), axis=1)
    fk[:, 4] -= np.sum(dpdx * (2.0 * sums[:, 4]), axis=1)
    fk[:, 5] += np.sum(dpdx * (2j * sums[:, 5]), axis=1)
    return fk
