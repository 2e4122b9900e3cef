"""Surge wave damping from the surge exciting force by Newman's (1962) 3-D Haskind relation.

Strip theory has no 2-D surge radiation problem, so the surge wave damping is taken from the energy
radiated to infinity, which at zero speed is fixed by the exciting forces from all headings (Newman
1962, "The exciting forces on fixed bodies in waves", J. Ship Res. 6(3); Newman 1977, Marine
Hydrodynamics, ch. 6). In deep water, with X_j(theta) the exciting force per unit wave amplitude
from wave direction theta,

    B_jj(omega) = k / (8 pi rho g C_g) * integral_0^{2 pi} |X_j(theta)|^2 d theta
                = omega^3 / (4 pi rho g^3) * integral_0^{2 pi} |X_j(theta)|^2 d theta   (C_g = g/(2 omega))

exact in linear potential theory for any body at zero speed (checked against Capytaine in
tests/test_strip_surge_damping.py). For surge, X_1 is the strip-theory surge exciting force: the
Froude-Krylov force plus the G.I. Taylor diffraction term of :mod:`striptheory.strip.assembly`, which
at zero speed is ``X_1 = (1 + A11 / (rho V)) F_FK,1``.

The theta integral uses the periodic trapezoidal rule (spectrally accurate for a smooth periodic
integrand); |X(theta)|^2 contains exp(i k (x - x') cos theta) with |x - x'| up to the ship length, so
the number of headings grows with k L (:func:`n_headings`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba import njit

from striptheory.cubic import not_a_knot_spline
from striptheory.errors import InputError
from striptheory.strip.model import StripModel
from striptheory.strip.restoring import section_hydrostatics

SURGE_DAMPING = ("haskind", "none")


def uniform_headings(n: int) -> np.ndarray:
    """``n`` wave directions ``2 pi m / n`` [rad], m = 0..n-1, the nodes of :func:`haskind_damping`."""
    if int(n) < 4:
        raise InputError(f"the Haskind heading quadrature needs at least 4 headings, got {n!r}")
    return 2.0 * np.pi * np.arange(int(n)) / int(n)


def haskind_damping(omega, force, rho: float, g: float) -> np.ndarray:
    """Diagonal wave damping from exciting forces on the headings of :func:`uniform_headings`.

    Parameters
    ----------
    omega : (n_w,) wave frequencies [rad/s] (zero speed, deep water).
    force : (n_w, n_theta, ...) complex exciting force per unit wave amplitude [N/m or N m/m] for the
        wave directions ``2 pi m / n_theta`` (any trailing axes, e.g. the modes).
    rho, g : fluid density [kg/m^3], gravity [m/s^2].

    Returns
    -------
    (n_w, ...) ``omega^3 / (4 pi rho g^3) * integral |X|^2 d theta`` (trapezoidal rule in theta),
    [N s/m] for forces, [N m s] for moments.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    force = np.asarray(force)
    if force.ndim < 2 or force.shape[0] != omega.size:
        raise InputError(f"force must be (n_omega={omega.size}, n_theta, ...), got shape {force.shape}")
    integral = np.mean(np.abs(force) ** 2, axis=1) * 2.0 * np.pi
    scale = omega**3 / (4.0 * np.pi * rho * g**3)
    return scale.reshape((-1,) + (1,) * (integral.ndim - 1)) * integral


def n_headings(k: float, length: float, minimum: int = 32, maximum: int = 8192) -> int:
    """Headings for the trapezoidal theta rule at wavenumber ``k`` [1/m] over a body ``length`` [m] long.

    The integrand is a sum of ``exp(i k (x - x') cos theta + ...)`` with ``|x - x'| <= L``, whose Fourier
    coefficients in theta are Bessel functions ``J_n(k L)``; they fall off faster than exponentially
    once ``n > k L + O((k L)^(1/3))``. ``k L + 4 (k L)^(1/3) + 16`` nodes (rounded up to a multiple of 8,
    at least ``minimum``, at most ``maximum``) resolve it: on the Series 60 the result agrees to 1e-8
    with four times as many nodes for k L = 1-400.
    """
    kl = float(k) * float(length)
    need = kl + 4.0 * kl ** (1.0 / 3.0) + 16.0
    n = max(int(minimum), 8 * int(np.ceil(need / 8.0)))
    return min(n, int(maximum))


def filon_linear_weights(x: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Weights (n_a, n_x) with ``sum(W * q) = integral(q(x) exp(i alpha x) dx)`` for q linear between nodes.

    Exact for piecewise-linear q at any ``alpha`` [1/m] (Filon's idea with linear interpolation), so the
    integral keeps decaying like the Fourier transform of the station data when the wave is shorter
    than the station spacing, where the trapezoidal rule aliases; equal to the trapezoidal weights at
    alpha = 0.
    """
    x = np.asarray(x, dtype=float)
    alpha = np.atleast_1d(np.asarray(alpha, dtype=float))
    h = np.diff(x)[None, :]
    phi = alpha[:, None] * h
    e = np.exp(1j * phi)
    i0 = np.empty(phi.shape, dtype=complex)
    i1 = np.empty(phi.shape, dtype=complex)
    for idx in np.ndindex(phi.shape):  # the interval formula of the compiled surge kernel
        i0[idx], i1[idx] = _filon_pair(float(phi[idx]), complex(e[idx]))
    left = h * np.exp(1j * alpha[:, None] * x[None, :-1])
    w = np.zeros((alpha.size, x.size), dtype=complex)
    w[:, :-1] += left * (i0 - i1)
    w[:, 1:] += left * i1
    return w


def _mirror_half(model: StripModel) -> int:
    """Index of the first starboard panel if the panels of every station are port/starboard mirror
    images in reverse order (y -> -y, same z, length and n_z), else 0."""
    n_p = model.panel_y.shape[1]
    if n_p % 2:
        return 0
    rev = slice(None, None, -1)
    nz = model.panel_normal[:, :, 1]
    same = (np.array_equal(model.panel_y, -model.panel_y[:, rev])
            and np.array_equal(model.panel_z, model.panel_z[:, rev])
            and np.array_equal(model.panel_length, model.panel_length[:, rev])
            and np.array_equal(nz, nz[:, rev]))
    return n_p // 2 if same else 0


def froude_krylov_surge_many(model: StripModel, omega, wave_direction) -> np.ndarray:
    """Froude-Krylov surge force (n_w, n_theta) per unit wave amplitude [N/m], all frequencies and headings.

    ``F1 = -integral(dp0/dx dV)`` as in :func:`striptheory.strip.excitation.froude_krylov` (the sectional
    area integral of exp(k z) exp(i k y sin b) written as a contour integral of G1 n_z, G1 = expm1(kz)/k),
    but integrated in x with the weights of :func:`filon_linear_weights` instead of the trapezoidal
    rule; the two agree while the wave is long compared with the station spacing. Phase reference at
    mid-length.

    One compiled pass (:func:`_fk_surge_kernel`) over the (frequency, heading) pairs: the sectional
    sums of ``G1 n_z dl cos(k y sin b)`` and ``sin(...)`` (once per distinct sin b: b and pi - b share
    them), then the Filon sum in x, without temporaries.
    When the panels of each station are mirror pairs (sections symmetric about y = 0, the usual case)
    only the port half is summed: the ``sin`` sums vanish and the ``cos`` sums double (equal to the
    full sums up to round-off).
    """
    return _fk_surge(_surge_panels(model), model, omega, wave_direction)


def _surge_panels(model: StripModel) -> tuple:
    """The model's arrays read by :func:`_fk_surge_kernel`, prepared once: x from mid-length, and
    ``l n_z``, y, z of the panels (the port half only when the panels are mirror pairs), and that
    flag."""
    lnz = model.panel_length * model.panel_normal[:, :, 1]
    py, pz = model.panel_y, model.panel_z
    half = _mirror_half(model)
    if half:  # port/starboard mirror panels: the sin sums cancel, the cos sums are twice the port ones
        lnz, py, pz = lnz[:, half:], py[:, half:], pz[:, half:]
    x = model.x - 0.5 * (model.x[0] + model.x[-1])
    return (np.ascontiguousarray(x), np.ascontiguousarray(lnz, dtype=float),
            np.ascontiguousarray(py, dtype=float), np.ascontiguousarray(pz, dtype=float), bool(half))


def _fk_surge(panels: tuple, model: StripModel, omega, wave_direction) -> np.ndarray:
    """:func:`froude_krylov_surge_many` with the panels of :func:`_surge_panels`."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    betas = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    k = omega**2 / model.g
    x, lnz, py, pz, half = panels
    out = np.empty((omega.size, betas.size), dtype=complex)
    # b and pi - b have the same sin b (to round-off), hence the same station sums: each distinct once
    sin_u, which = np.unique(np.round(np.sin(betas), 14), return_inverse=True)
    kernel = _fk_surge_kernel if half else _fk_surge_kernel_full
    # work arrays made here (numba compiles an np.empty of its own for each array kind a kernel makes)
    g1 = np.empty(lnz.shape)
    q = np.empty((sin_u.size, lnz.shape[0]), dtype=np.complex128)
    kernel(np.ascontiguousarray(k), sin_u, which.astype(np.int64).ravel(), np.cos(betas),
           x, lnz, py, pz, model.rho * model.g, out, g1, q)
    return out


@njit(cache=True)
def _filon_pair(phi, e):  # pragma: no cover - numba
    """``(I0, I1)`` of one interval of :func:`filon_linear_weights`, ``phi = alpha h``, ``e = exp(i phi)``:
    ``I0 = int_0^1 exp(i phi t) dt``, ``I1 = int_0^1 t exp(i phi t) dt`` in closed form, or by the 10-term
    series ``I0 = sum (i phi)^n / (n + 1)!``, ``I1 = sum (i phi)^n / (n! (n + 2))`` for |phi| < 0.5."""
    iphi = 1j * phi
    if abs(phi) < 0.5:
        term = 1.0 + 0.0j
        s0 = 0.0j
        s1 = 0.0j
        fact = 1.0
        for n in range(10):
            s0 += term / (fact * (n + 1))
            s1 += term / (fact * (n + 2))
            term = term * iphi
            fact *= n + 1
        return s0, s1
    i0 = (e - 1.0) / iphi
    i1 = e / iphi - (e - 1.0) / iphi**2
    return i0, i1


@njit(cache=True)
def _fk_surge_kernel(k, sin_u, which, cos_b, x, lnz, py, pz, rho_g, out, g1, q):  # pragma: no cover - numba
    """``out[f, m]`` = the Froude-Krylov surge force of :func:`froude_krylov_surge_many` at wave number
    ``k[f]`` and heading m, of sin b ``sin_u[which[m]]`` and cos b ``cos_b[m]``, for panels that are
    mirror pairs (only the port ones given): station sums ``q_s = 2 sum_p G1 lnz cos(k y sin b)``, once
    per distinct sin b, ``G1 = expm1(k z) / k`` (series for |k z| < 1e-4, as
    :func:`striptheory.strip.excitation.depth_factors`), then the Filon sum over x.

    Panels that are not mirror pairs: :func:`_fk_surge_kernel_full`, the same loops with complex
    station sums. Two entry points with the loops written out in each (not one with a branch, nor
    shared small callees, which compile slower): the common symmetric case compiles and loads only
    this one."""
    n_s, n_p = lnz.shape  # g1 (n_s, n_p), q (n_sin, n_s): work arrays
    for f in range(k.size):
        kf = k[f]
        ks = kf if kf > 0 else 1.0
        for s in range(n_s):
            for p in range(n_p):
                z = pz[s, p]
                kz = kf * z
                if abs(kz) < 1e-4:
                    g1[s, p] = (z + 0.5 * kf * z**2) * lnz[s, p]
                else:
                    g1[s, p] = (math.expm1(kz) / ks) * lnz[s, p]
        for u in range(sin_u.size):
            t = kf * sin_u[u]
            for s in range(n_s):
                acc = 0.0
                for p in range(n_p):
                    acc += math.cos(t * py[s, p]) * g1[s, p]
                q[u, s] = 2.0 * acc
        for m in range(cos_b.size):
            u = which[m]
            alpha = kf * cos_b[m]
            tot = 0.0j
            # exp(i alpha x_j), advanced by exp(i alpha h_j) (math calls: no complex exp to compile)
            ex = complex(math.cos(alpha * x[0]), math.sin(alpha * x[0]))
            for j in range(n_s - 1):
                h = x[j + 1] - x[j]
                phi = alpha * h
                e = complex(math.cos(phi), math.sin(phi))
                i0, i1 = _filon_pair(phi, e)
                tot += h * ex * ((i0 - i1) * q[u, j] + i1 * q[u, j + 1])
                ex = ex * e
            out[f, m] = -rho_g * 1j * alpha * tot


@njit(cache=True)
def _fk_surge_kernel_full(k, sin_u, which, cos_b, x, lnz, py, pz, rho_g, out, g1,
                          q):  # pragma: no cover - numba
    """:func:`_fk_surge_kernel` over every panel (sections not symmetric about y = 0): complex station
    sums ``q_s = sum_p G1 lnz exp(i k y sin b)``."""
    n_s, n_p = lnz.shape  # g1 (n_s, n_p), q (n_sin, n_s): work arrays
    for f in range(k.size):
        kf = k[f]
        ks = kf if kf > 0 else 1.0
        for s in range(n_s):
            for p in range(n_p):
                z = pz[s, p]
                kz = kf * z
                if abs(kz) < 1e-4:
                    g1[s, p] = (z + 0.5 * kf * z**2) * lnz[s, p]
                else:
                    g1[s, p] = (math.expm1(kz) / ks) * lnz[s, p]
        for u in range(sin_u.size):
            t = kf * sin_u[u]
            for s in range(n_s):
                ac = 0.0
                as_ = 0.0
                for p in range(n_p):
                    arg = t * py[s, p]
                    ac += math.cos(arg) * g1[s, p]
                    as_ += math.sin(arg) * g1[s, p]
                q[u, s] = ac + 1j * as_
        for m in range(cos_b.size):
            u = which[m]
            alpha = kf * cos_b[m]
            tot = 0.0j
            # exp(i alpha x_j), advanced by exp(i alpha h_j) (math calls: no complex exp to compile)
            ex = complex(math.cos(alpha * x[0]), math.sin(alpha * x[0]))
            for j in range(n_s - 1):
                h = x[j + 1] - x[j]
                phi = alpha * h
                e = complex(math.cos(phi), math.sin(phi))
                i0, i1 = _filon_pair(phi, e)
                tot += h * ex * ((i0 - i1) * q[u, j] + i1 * q[u, j + 1])
                ex = ex * e
            out[f, m] = -rho_g * 1j * alpha * tot


def froude_krylov_surge(model: StripModel, omega: float, wave_direction) -> np.ndarray:
    """Froude-Krylov surge force (n_theta,) per unit wave amplitude [N/m] at one frequency, many headings
    (:func:`froude_krylov_surge_many` at one frequency)."""
    return froude_krylov_surge_many(model, np.array([float(omega)]), wave_direction)[0]


def surge_exciting_force(model: StripModel, omega, wave_direction, surge_added_mass: float) -> np.ndarray:
    """Strip-theory zero-speed surge exciting force (n_w, n_theta) per unit wave amplitude [N/m].

    ``(1 + A11 / (rho V)) F_FK,1`` as in :func:`striptheory.strip.assembly.strip_coefficients` at U = 0,
    the Froude-Krylov part from :func:`froude_krylov_surge_many` (only |X| is needed for the damping).
    """
    return _surge_exciting(model, omega, wave_direction, surge_added_mass, _surge_panels(model))


def _surge_exciting(model: StripModel, omega, wave_direction, surge_added_mass: float, panels: tuple
                    ) -> np.ndarray:
    """:func:`surge_exciting_force` with the panels of :func:`_surge_panels`."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    volume = section_hydrostatics(model)["volume"]
    ratio = surge_added_mass / (model.rho * volume) if volume > 0 else 0.0
    return (1.0 + ratio) * _fk_surge(panels, model, omega, wave_direction)


def surge_wave_damping(model: StripModel, omega, surge_added_mass: float) -> np.ndarray:
    """Zero-speed surge wave damping B11(omega) [N s/m] by the Haskind relation (module docstring).

    Parameters
    ----------
    model : the strip model (its sections give the Froude-Krylov surge force at any frequency).
    omega : (n,) frequencies [rad/s], > 0.
    surge_added_mass : A11 [kg], which sets the Taylor diffraction part of the exciting force.

    Returns
    -------
    (n,) B11 >= 0, -> 0 as omega -> 0 (like omega^7) and as omega -> inf.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if np.any(omega <= 0) or not np.all(np.isfinite(omega)):
        raise InputError("surge_wave_damping: omega must be finite and > 0")
    length = float(model.x[-1] - model.x[0])
    k = omega**2 / model.g
    counts = np.array([n_headings(kk, length) for kk in k])
    b11 = np.empty(omega.size)
    panels = _surge_panels(model)  # once for every heading count
    for n in np.unique(counts):
        sel = counts == n
        # the sections are symmetric about y = 0, so |X1(theta)| = |X1(-theta)|: the nodes of
        # uniform_headings(n) on [0, pi] with the end nodes weighted once and the others twice
        half = uniform_headings(n)[: n // 2 + 1]
        weight = np.full(half.size, 2.0)
        weight[0] = weight[-1] = 1.0
        force = _surge_exciting(model, omega[sel], half, surge_added_mass, panels)
        integral = (np.abs(force) ** 2 @ weight) * (2.0 * np.pi / n)
        b11[sel] = omega[sel] ** 3 / (4.0 * np.pi * model.rho * model.g**3) * integral
    return b11


def damping_ratio_spline(nu: np.ndarray, damping: np.ndarray, ratio_at_zero: float | None = None):
    """Not-a-knot cubic spline (:func:`striptheory.cubic.not_a_knot_spline`, scipy's ``CubicSpline`` to
    rounding, without importing ``scipy.interpolate``: docs/startup.md) of ``B(nu) / nu^2`` on
    ``[0, nu_max]``.

    The samples at nu > 0 are used; the value at nu = 0 is ``ratio_at_zero`` (0 when B vanishes faster
    than nu^2, e.g. surge, B ~ nu^7) or, if None, the spline's extrapolation.
    """
    pos = nu > 0
    f_pos = damping[pos] / nu[pos] ** 2
    f0 = float(not_a_knot_spline(nu[pos], f_pos)(0.0)) if ratio_at_zero is None else float(ratio_at_zero)
    return not_a_knot_spline(np.concatenate([[0.0], nu[pos]]), np.concatenate([[f0], f_pos]))


def kramers_kronig_added_mass(nu, damping, omega, added_mass_zero: float,
                              ratio_at_zero: float | None = None) -> tuple[np.ndarray, float]:
    """Added mass A(omega) and A(inf) from a damping curve B(nu) by the Kramers-Kronig relation.

    Causality of the radiation force (Kotik and Mangulis 1962, Ogilvie 1964) gives
    ``A(w) - A(inf) = (2/pi) PV integral_0^inf B(nu) / (nu^2 - w^2) d nu``; subtracting its value at
    w = 0 anchors the pair at the zero-frequency added mass ``A(0)`` instead of ``A(inf)``::

        A(w)   = A(0) + (2/pi) w^2 PV integral_0^inf B(nu) / (nu^2 (nu^2 - w^2)) d nu
        A(inf) = A(0) - (2/pi) integral_0^inf B(nu) / nu^2 d nu

    which needs B / nu^2 integrable at 0 (B ~ nu^7 for surge).

    Numerical method: ``f(nu) = B(nu) / nu^2`` is interpolated by a cubic spline through the samples
    (f(0) given or extrapolated from the positive samples; B = 0 beyond the last sample, which must
    therefore lie where B has decayed). The
    principal value is taken by subtracting the singularity,
    ``PV int_0^N f / (nu^2 - w^2) = int_0^N (f(nu) - f(w)) / (nu^2 - w^2) d nu
    + f(w) ln|(N - w) / (N + w)| / (2 w)``; the first integrand is bounded (a divided difference of the
    spline) and is integrated by 8-point Gauss-Legendre on every spline interval (exact on the
    interval that holds w, where it is a polynomial). A(inf) uses the spline's exact integral.

    Parameters
    ----------
    nu : (n,) strictly increasing frequencies [rad/s], nu[0] >= 0.
    damping : (n,) B(nu) [N s/m] (any units: the result has the units of B times s).
    omega : (m,) frequencies [rad/s] > 0 at which A is wanted.
    added_mass_zero : A(0) [kg].
    ratio_at_zero : ``lim B / nu^2`` at nu = 0 (0 for B ~ nu^7, the surge case); None extrapolates the
        spline of the samples (as :func:`damping_ratio_spline`).

    Returns
    -------
    ((m,) A(omega), A(inf)), same units as ``added_mass_zero``.
    """
    nu = np.asarray(nu, dtype=float)
    b = np.asarray(damping, dtype=float)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if nu.ndim != 1 or nu.size != b.size or nu.size < 4 or nu[0] < 0 or np.any(np.diff(nu) <= 0):
        raise InputError("kramers_kronig_added_mass: nu must be >= 4 strictly increasing frequencies >= 0, "
                         "one damping value each")
    if np.any(w <= 0) or not np.all(np.isfinite(w)) or not np.all(np.isfinite(b)):
        raise InputError("kramers_kronig_added_mass: omega must be finite and > 0, damping finite")
    return _kk_evaluate(_kk_prepare(nu, b, ratio_at_zero), w, added_mass_zero)


def _kk_prepare(nu: np.ndarray, b: np.ndarray, ratio_at_zero: float | None):
    """The frequency-independent part of :func:`kramers_kronig_added_mass` (checked inputs): the spline
    of B / nu^2, its Gauss-Legendre nodes, weights and values, and its integral."""
    spline = damping_ratio_spline(nu, b, ratio_at_zero)
    knots = spline.x
    x, wt = np.polynomial.legendre.leggauss(8)
    h = np.diff(knots)
    nodes = (knots[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)).ravel()
    weights = (0.5 * h[:, None] * wt[None, :]).ravel()
    return spline, nodes, weights, spline(nodes), spline.integral()


@njit(cache=True, error_model="numpy")
def _pv_sum(nodes, weights, f_nodes, w, f_w, df_w, near, out):  # pragma: no cover - numba
    """``out[i] = sum_j weights[j] (f_nodes[j] - f_w[i]) / ((nodes[j] - w[i]) (nodes[j] + w[i]))``, the
    divided difference replaced by the derivative ``df_w[i]`` where |nodes[j] - w[i]| < near.

    The nodes in the outer loop and the frequencies in the inner one (independent sums, each in the
    nodes' order), one division per term, numpy's error model (no zero-division branch: the nodes and
    the frequencies are > 0, so no denominator vanishes): the inner loop runs in SIMD lanes."""
    for i in range(w.size):
        out[i] = 0.0
    for j in range(nodes.size):
        nj = nodes[j]
        fj = f_nodes[j]
        wj = weights[j]
        for i in range(w.size):
            d = nj - w[i]
            sm = nj + w[i]
            if abs(d) < near:
                term = df_w[i] / sm
            else:
                term = (fj - f_w[i]) / (d * sm)
            out[i] += wj * term


def _kk_evaluate(prep, w: np.ndarray, added_mass_zero: float) -> tuple[np.ndarray, float]:
    """A(w) and A(inf) of :func:`kramers_kronig_added_mass` from :func:`_kk_prepare`."""
    spline, nodes, weights, f_nodes, integral = prep
    top = spline.x[-1]
    inside = (w < top) & (np.abs(top - w) > 1e-12 * top)
    f_w = np.where(inside, spline(np.minimum(w, top)), 0.0)
    df_w = np.where(inside, spline(np.minimum(w, top), 1), 0.0)
    pv = np.empty(w.size)
    _pv_sum(nodes, weights, f_nodes, np.ascontiguousarray(w, dtype=float), f_w, df_w, 1e-9 * top, pv)
    log = np.log(np.abs(top - w[inside]) / (top + w[inside]))
    pv[inside] += f_w[inside] * log / (2.0 * w[inside])
    a_w = added_mass_zero + (2.0 / np.pi) * w**2 * pv
    a_inf = added_mass_zero - (2.0 / np.pi) * integral
    return a_w, float(a_inf)


@dataclass(frozen=True)
class SurgeRadiation:
    """A causal surge pair: B11(omega) sampled on a wide grid and A11(omega) from it by Kramers-Kronig.

    Attributes
    ----------
    option : "haskind" or "none" (B11 = 0, A11 = A11(0) at all frequencies).
    added_mass_zero : A11(0) [kg], the zero-frequency (rigid-wall) value that anchors the pair.
    added_mass_inf : A11(inf) [kg].
    nu, damping, added_mass : (n,) the wide grid [rad/s] (from 0, with its power-law tail), B11 [N s/m]
        and A11 [kg] on it. B11 / omega^2 is splined with the value 0 at omega = 0 (B11 ~ omega^7).
    """

    option: str
    added_mass_zero: float
    added_mass_inf: float
    nu: np.ndarray
    damping: np.ndarray
    added_mass: np.ndarray

    def damping_at(self, omega) -> np.ndarray:
        """B11 [N s/m] at frequencies ``omega`` [rad/s] > 0 (``nu^2`` times the spline of ``B / nu^2``,
        the function :func:`kramers_kronig_added_mass` transforms; 0 beyond the grid)."""
        w = np.asarray(omega, dtype=float)
        if self.option == "none":
            return np.zeros(w.shape)
        spline = self._kk[0]
        return np.where(w < self.nu[-1], w**2 * spline(np.minimum(w, self.nu[-1])), 0.0)

    def added_mass_at(self, omega) -> np.ndarray:
        """A11 [kg] at frequencies ``omega`` [rad/s] > 0 by :func:`kramers_kronig_added_mass`."""
        w = np.asarray(omega, dtype=float)
        if self.option == "none":
            return np.full(w.shape, self.added_mass_zero)
        wf = w.ravel()
        if np.any(wf <= 0) or not np.all(np.isfinite(wf)):
            raise InputError("kramers_kronig_added_mass: omega must be finite and > 0, damping finite")
        a, _ = _kk_evaluate(self._kk, wf, self.added_mass_zero)
        return a.reshape(w.shape)

    @cached_property
    def _kk(self):
        """Spline of B / nu^2 and quadrature data of :func:`kramers_kronig_added_mass`, built once."""
        return _kk_prepare(self.nu, self.damping, 0.0)


def damping_grid(length: float, g: float, top: float = 12.0, step: float = 0.2) -> np.ndarray:
    """The wide B11 grid [rad/s]: ``omega sqrt(L/g)`` in steps of ``step / 2`` up to ``top / 2``, then
    ``step`` up to ``top``.

    On the Series 60 (L = 25.5 m) a cubic spline of ``B11 / omega^2`` through this grid is within
    0.1 % of B11 computed directly (0.3 % of the local value at omega sqrt(L/g) = 1.5, where B11 is 0.1 %
    of its peak); ``omega sqrt(L/g) = 12`` (k L = 144) is past the decay of B11 to ~4 % of its peak,
    the rest is the power-law tail of :func:`surge_radiation`.
    """
    fine = np.arange(1, int(round(top / step)) + 1) * (0.5 * step)
    coarse = 0.5 * top + np.arange(1, int(round(0.5 * top / step)) + 1) * step
    return np.concatenate([fine, coarse]) * np.sqrt(g / length)


def power_tail(nu: np.ndarray, b: np.ndarray, n_fit: int = 6, floor: float = 1e-4):
    """Continue a decaying B(nu) beyond its last sample by ``B_N (nu_N / nu)^n`` on a geometric grid.

    n is fitted to the last ``n_fit`` samples in log-log and clipped to [2, 12] (B11 decays at least
    like nu^-2 here: the surge force of the wetted ends), the grid (ratio 1.04) runs until the tail is
    below ``floor`` times the peak of B. Returns the appended (nu, b); empty if B is already below it.
    """
    peak = float(np.max(b))
    if peak <= 0 or b[-1] <= floor * peak:
        return np.empty(0), np.empty(0)
    tail_b = np.maximum(b[-n_fit:], 1e-300)
    slope = np.polyfit(np.log(nu[-n_fit:]), np.log(tail_b), 1)[0]
    n = float(np.clip(-slope, 2.0, 12.0))
    ratio = (b[-1] / (floor * peak)) ** (1.0 / n)
    count = int(np.ceil(np.log(ratio) / np.log(1.04)))
    nu_t = nu[-1] * 1.04 ** np.arange(1, count + 1)
    return nu_t, b[-1] * (nu[-1] / nu_t) ** n


def surge_radiation(model: StripModel, added_mass_zero: float, option: str = "haskind", *,
                    top: float = 12.0, step: float = 0.2) -> SurgeRadiation:
    """The causal surge pair of the strip model (module docstring, docs/strip_theory.md).

    Parameters
    ----------
    model : the strip model (only its section contours are used: no 2-D solve is needed for B11).
    added_mass_zero : A11(0) [kg] (the Lamb double-body spheroid value,
        :func:`striptheory.strip.radiation.surge_added_mass`); it also sets the Taylor diffraction term
        of the exciting force that gives B11.
    option : "haskind" (B11 by :func:`surge_wave_damping` on :func:`damping_grid`, with
        :func:`power_tail`; A11(omega) by :func:`kramers_kronig_added_mass`) or "none" (B11 = 0,
        A11 = A11(0), the pre-causal constant).
    top, step : the grid of :func:`damping_grid`, in ``omega sqrt(L/g)``.
    """
    if option not in SURGE_DAMPING:
        raise InputError(f"surge_damping must be one of {SURGE_DAMPING}, got {option!r}")
    a0 = float(added_mass_zero)
    if option == "none":
        z = np.zeros(1)
        return SurgeRadiation(option, a0, a0, z, z, np.full(1, a0))
    return _surge_radiation(model, a0, option, top, step)


def _surge_radiation(model: StripModel, a0: float, option: str, top: float, step: float) -> SurgeRadiation:
    """:func:`surge_radiation` computed (``option`` "haskind")."""
    length = float(model.x[-1] - model.x[0])
    nu = damping_grid(length, model.g, top, step)
    b = surge_wave_damping(model, nu, a0)
    nu_t, b_t = power_tail(nu, b)
    nu = np.concatenate([[0.0], nu, nu_t])
    b = np.concatenate([[0.0], b, b_t])
    a_w, a_inf = kramers_kronig_added_mass(nu, b, nu[1:], a0, 0.0)
    return SurgeRadiation(option, a0, a_inf, nu, b, np.concatenate([[a0], a_w]))
