"""Newman's unified slender-body theory at zero speed for the vertical modes (heave, pitch) and the
vertical diffraction force: the 3-D interaction of the sections' waves along the hull, added to the
strip-theory sections (``compute_rao(..., theory="unified")``, docs/unified_theory.md).

Strip theory takes each section's 2-D flow as if the hull were infinitely long. In the intermediate
frequency range (omega sqrt(L/g) of about 1-3) the waves radiated by one part of the hull reach the
others, and the 3-D added mass and damping of heave and pitch differ from the strip values by tens of
per cent (Series 60: strip A55 0.58-0.70 of the 3-D one at omega sqrt(L/g) 1.8-2.8, B55 up to 400
times it at 0.56). Newman's unified theory (Newman 1978, "The theory of ship motions", Adv. Appl.
Mech. 18; Newman and Sclavounos 1980) matches the 2-D inner solution of each section with the 3-D
outer flow of a line of sources along the hull.

Formulation (time factor exp(-i omega t), deep water, K = omega^2 / g, x from the AP)
    Inner problem at a section: ``phi = phi_2D + C(x) phi_h``, where ``phi_2D`` is the strip
    section's radiation (or diffraction) potential, with far field ``sigma G0`` (``G0`` the 2-D wave
    source at the free surface, unit volume flux, far field ``-i exp(Kz + iK|y|)``), and ``phi_h`` the
    homogeneous solution (no normal velocity on the section) with far field ``exp(Kz) cos(Ky) +
    tau G0``. Since ``conj(phi_2D)`` of a radiation potential satisfies the same body condition,
    ``phi_h = (phi_2D - conj(phi_2D)) / (-2i conj(sigma))`` and ``tau = i (sigma / conj(sigma) - 1) / 2``.
    ``sigma`` is the Green's-identity integral ``sum (psi dphi/dn - phi dpsi/dn) dl`` with
    ``psi = exp(Kz) cos(Ky)`` (:func:`source_strengths`; ``rho omega |sigma|^2`` is the 2-D damping,
    tested).

    Outer problem: a line of 3-D free-surface sources of strength ``q(x)`` per unit length on the
    waterline. Its inner expansion at x is ``q(x) G0 + I[q](x) exp(Kz) cos(Ky)``, where the Fourier
    transform of the interaction operator is ``D(k) = G_k(0, 0) - G_0(0, 0)``, the difference of the
    2-D transverse Green functions of wavenumber k along the hull and 0 (:func:`interaction_symbol`).
    In x (:func:`interaction_matrix`)::

        I[q](x) = (i - ln 2 / pi) q(x) - 1/(2 pi) int q'(xi) sgn(x - xi) (gamma + ln K|x - xi|) dxi
                  + K/4 int q(xi) [Y0(K|x - xi|) + H0(K|x - xi|) - 2i J0(K|x - xi|)] dxi

    (gamma Euler's constant, H0 Struve's function; the first line is the transform of the large-k
    part ``ln(|k| / 2K) / pi + i`` of D, the second its remainder, in closed form. The imaginary part
    ``-K/2 J0`` is the classical 3-D wave damping of a line of sources.)

    Matching: ``q = sigma + tau C`` and ``C = I[q]``, so ``C = (1 - W tau)^-1 W sigma`` with W the
    matrix of I on the stations (q piecewise linear between stations, zero outside the hull).

    Forces: ``-rho int phi_h n_z dl = -rho sigma`` (Green's identity of ``phi_h`` with ``phi_2D``,
    with ``rho omega |sigma|^2 = b33``), so the sectional
    vertical radiation force per unit velocity ``a33 + i b33 / omega`` of the strip section gains
    ``-rho sigma C``, with C of the motion's own source distribution: heave ``sigma``, pitch about
    x_r ``-(x - x_r) sigma``. The diffraction potential of the head-sea inner problem gains ``C_D
    phi_h`` with the sources ``sigma_D = -int phi_h dphi0/dn dl`` (Green's identity of the 2-D
    diffraction potential with ``phi_h``), i.e. the strip Haskind integral ``g_s`` of the heave
    column gains ``sigma C_D``.

Scope: zero speed (the forward-speed unified theory has other kernels), deep water, the vertical modes
and the vertical diffraction force; sway, roll and yaw and the surge stay strip theory. Reciprocity
(A35 = A53) holds because the operator is symmetric (tested); against a 3-D panel code
(Capytaine, Series 60) see docs/unified_theory.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.strip.model import StripModel

EULER_GAMMA = np.euler_gamma  # (numpy's constant)

#: Gauss-Legendre points per station interval for the regular part of the kernel
GAUSS_POINTS = 8
#: argument above which H0 - Y0 is taken from its asymptotic series (next term ~2e-9 there; the
#: table below it is linearly interpolated, ~1e-6)
_STRUVE_ASYMPTOTIC = 25.0
_STRUVE_STEP = 0.0025


def interaction_symbol(k, K: float) -> np.ndarray:
    """``D(k) = G_k(0,0) - G_0(0,0)``: Fourier transform (along the hull) of the interaction operator
    for the wavenumber K = omega^2 / g, k the wavenumber along the hull (any sign).

    ``G_k`` is the 2-D source at the origin (on the free surface) of ``(d_yy + d_zz - k^2) G``, with
    ``K G = G_z`` on z = 0 and outgoing waves; for |k| < K it radiates with wavenumber
    sqrt(K^2 - k^2) across the hull, for |k| > K it does not. Closed form of the principal-value
    integral ``-(1/pi) PV int_0^inf [1/(sqrt(l^2 + k^2) - K) - 1/(l - K)] dl`` plus the radiation
    residues (tested against the integral)."""
    k = np.abs(np.asarray(k, dtype=float))
    out = np.zeros(k.shape, dtype=complex)      # D(0) = 0, the limit k -> 0
    zero = k == 0
    k = np.where(zero, 1.0, k)
    lo = (k < K) & ~zero
    b = np.sqrt(K * K - k[lo] ** 2)
    out[lo] = (-(np.log(2.0 * K / k[lo]) - (K / b) * np.log((K + b) / k[lo])) / math.pi
               - 1j * (K / b - 1.0))
    hi = ~lo & ~zero
    a = np.sqrt(k[hi] ** 2 - K * K)
    out[hi] = -(np.log(2.0 * K / k[hi]) + (K / a) * (0.5 * math.pi + np.arccos(a / k[hi]))) / math.pi + 1j
    return out


def _struve_h0_table(x_max: float) -> tuple[np.ndarray, np.ndarray]:
    """H0 on [0, min(x_max, 25)] (scipy.special.struve is slow per value: one table per call)."""
    from scipy.special import struve

    top = min(max(float(x_max), _STRUVE_STEP), _STRUVE_ASYMPTOTIC)
    grid = np.linspace(0.0, top, int(math.ceil(top / _STRUVE_STEP)) + 1)
    return grid, struve(0, grid)


def _struve_h0(x: np.ndarray, table) -> np.ndarray:
    from scipy.special import y0

    grid, h0 = table
    out = np.interp(x, grid, h0)
    big = x > grid[-1]
    if np.any(big):  # H0 - Y0 ~ (2/pi)(1/x - 1/x^3 + 9/x^5 - 225/x^7)
        z = x[big]
        z2 = 1.0 / (z * z)
        out[big] = y0(z) + (2.0 / math.pi) / z * (1.0 - z2 * (1.0 - z2 * (9.0 - 225.0 * z2)))
    return out


def regular_kernel(X: np.ndarray, table=None) -> np.ndarray:
    """``(Y0 + H0 - 2i J0)(X) / 4 - ln(X) / (2 pi)`` for X >= 0 (continuous at 0): the interaction
    kernel without its logarithmic singularity, per unit K (the kernel is ``K`` times this of K|x|)."""
    from scipy.special import j0, y0

    X = np.asarray(X, dtype=float)
    table = table if table is not None else _struve_h0_table(float(np.max(X, initial=0.0)))
    out = np.empty(X.shape, dtype=complex)
    pos = X > 0
    xp = X[pos]
    out[pos] = 0.25 * (y0(xp) + _struve_h0(xp, table) - 2j * j0(xp)) - np.log(xp) / (2.0 * math.pi)
    out[~pos] = (math.log(0.5) + EULER_GAMMA) / (2.0 * math.pi) - 0.5j
    return out


@dataclass(frozen=True)
class _Geometry:
    """Frequency-independent parts of :func:`interaction_matrix` on stations ``x``."""

    x: np.ndarray
    gauss_x: np.ndarray       # (n_e, n_g) Gauss points in each interval
    gauss_w: np.ndarray       # (n_e, n_g) their weights
    shape_lo: np.ndarray      # (n_e, n_g) the lower node's hat function there
    dist: np.ndarray          # (n_s, n_e, n_g) |x_i - xi|


def _geometry(x: np.ndarray, n_gauss: int = GAUSS_POINTS) -> _Geometry:
    t, w = np.polynomial.legendre.leggauss(n_gauss)
    t, w = 0.5 * (t + 1.0), 0.5 * w
    h = np.diff(x)
    gx = x[:-1, None] + h[:, None] * t[None]
    return _Geometry(x=x, gauss_x=gx, gauss_w=h[:, None] * w[None],
                     shape_lo=np.broadcast_to(1.0 - t, gx.shape), dist=np.abs(x[:, None, None] - gx[None]))


def interaction_matrix(x, K: float, geometry: _Geometry | None = None, table=None) -> np.ndarray:
    """(n, n) complex matrix ``W`` with ``I[q](x_i) = sum_j W_ij q_j`` for ``q`` piecewise linear on the
    sorted stations ``x`` [m] and zero outside them (a jump at an end is kept), K = omega^2 / g [1/m].
    The logarithmic parts are integrated exactly on each interval, the rest by Gauss-Legendre."""
    geo = geometry if geometry is not None and geometry.x is x else _geometry(np.asarray(x, dtype=float))
    x = geo.x
    n = x.size
    if n < 2 or np.any(np.diff(x) <= 0) or not K > 0:
        raise InputError("unified theory: need >= 2 increasing stations and K > 0")
    h = np.diff(x)
    W = np.zeros((n, n), dtype=complex)
    W[np.diag_indices(n)] = 1j - math.log(2.0) / math.pi
    lnk = math.log(K)
    # -1/(2 pi) int q' sgn(x_i - xi) (gamma + ln K|x_i - xi|): q' = (q_{e+1} - q_e) / h_e on interval e,
    # and the end jumps q_0 delta(xi - x_0), -q_N delta(xi - x_N)
    rel_lo = x[:, None] - x[None, :-1]          # x_i - x_e
    rel_hi = x[:, None] - x[None, 1:]           # x_i - x_{e+1}

    def prim(u):  # int_0^u (gamma + ln K s) ds for u >= 0
        return np.where(u > 0, u * (EULER_GAMMA + lnk + np.log(np.where(u > 0, u, 1.0)) - 1.0), 0.0)

    e_int = np.where(rel_hi >= 0, prim(rel_lo) - prim(rel_hi), -(prim(-rel_hi) - prim(-rel_lo)))
    c = -e_int / (2.0 * math.pi * h[None])
    W[:, 1:] += c
    W[:, :-1] -= c
    for j, jump in ((0, 1.0), (n - 1, -1.0)):
        r = x - x[j]
        ok = r != 0
        W[ok, j] -= jump * np.sign(r[ok]) * (EULER_GAMMA + lnk + np.log(np.abs(r[ok]))) / (2.0 * math.pi)
    # K int q(xi) [regular(K|x_i - xi|) + ln(K|x_i - xi|) / (2 pi)]
    table = table if table is not None else _struve_h0_table(K * (x[-1] - x[0]))
    reg = regular_kernel(K * geo.dist, table) * geo.gauss_w[None]            # (n, n_e, n_g)
    lo = np.einsum("ieg,eg->ie", reg, geo.shape_lo)
    hi = reg.sum(axis=2) - lo
    W[:, :-1] += K * lo
    W[:, 1:] += K * hi
    ua, ub = -rel_lo, -rel_hi                      # interval e in u = xi - x_i: [ua, ub]

    def l0(u):
        return np.where(u != 0, u * np.log(np.where(u != 0, np.abs(u), 1.0)) - u, 0.0)

    def l1(u):
        return np.where(u != 0, 0.5 * u * u * np.log(np.where(u != 0, np.abs(u), 1.0)) - 0.25 * u * u, 0.0)

    i0 = l0(ub) - l0(ua) + lnk * (ub - ua)                     # int ln(K|u|) du
    i1 = l1(ub) - l1(ua) + lnk * 0.5 * (ub * ub - ua * ua)     # int u ln(K|u|) du
    s = K / (2.0 * math.pi) / (ub - ua)
    W[:, :-1] += s * (ub * i0 - i1)
    W[:, 1:] += s * (i1 - ua * i0)
    return W


def heave_potential(model: StripModel, omega: np.ndarray) -> np.ndarray:
    """(n_w, n_s, n_p) the sections' heave radiation potential per unit velocity at ``omega``,
    interpolated on the model's grid as the strip coefficients are."""
    return model.interpolate(model.potential[:, :, 1, :], np.asarray(omega, dtype=float))


def source_strengths(model: StripModel, omega: np.ndarray, phi: np.ndarray | None = None) -> np.ndarray:
    """(n_w, n_s) complex far-field source strength ``sigma`` of each section's heave radiation
    potential per unit velocity at the frequencies ``omega`` (``phi``: :func:`heave_potential` there,
    if already at hand): ``sum_p (psi n_z - phi dpsi/dn) dl`` with ``psi = exp(Kz) cos(Ky)``."""
    omega = np.asarray(omega, dtype=float)
    phi = heave_potential(model, omega) if phi is None else phi
    K = (omega**2 / model.g)[:, None, None]
    y, z, dl = model.panel_y[None], model.panel_z[None], model.panel_length[None]
    ny, nz = model.panel_normal[None, :, :, 0], model.panel_normal[None, :, :, 1]
    ekz = np.exp(K * z)
    cos_, sin_ = np.cos(K * y), np.sin(K * y)
    psi = ekz * cos_
    dpsi = K * ekz * (cos_ * nz - sin_ * ny)
    return np.sum(dl * (psi * nz - phi * dpsi), axis=-1)


@dataclass(frozen=True)
class UnifiedSections:
    """The interaction of :func:`unified_sections` at ``omega`` (n_w,).

    Attributes
    ----------
    potential : (n_w, n_s, n_p) the sections' heave potential there (:func:`heave_potential`).
    sigma : (n_w, n_s) source strength of the heave radiation potential per unit velocity [m].
    response : (n_w, n_s, n_s) ``(1 - W tau)^-1 W``: C at the stations for sources sigma_j.
    c_heave, c_pitch : (n_w, n_s) C per unit heave velocity and per unit pitch velocity about x_ref.
    """

    omega: np.ndarray
    x_ref: float
    potential: np.ndarray
    sigma: np.ndarray
    tau: np.ndarray
    response: np.ndarray
    c_heave: np.ndarray
    c_pitch: np.ndarray


def unified_sections(model: StripModel, omega, x_ref: float) -> UnifiedSections:
    """The 3-D interaction of the heave and pitch (about x = ``x_ref``) sources at zero speed."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if np.any(omega <= 0):
        raise InputError("unified theory: frequencies must be positive")
    x = model.x
    phi = heave_potential(model, omega)
    sigma = source_strengths(model, omega, phi)
    live = np.abs(sigma) > 0
    safe = np.where(live, sigma, 1.0)
    tau = np.where(live, 0.5j * (safe / np.conj(safe) - 1.0), 0.0)
    geo = _geometry(x)
    table = _struve_h0_table(float(np.max(omega)) ** 2 / model.g * (x[-1] - x[0]))
    n_w, n_s = sigma.shape
    response = np.empty((n_w, n_s, n_s), dtype=complex)
    for i, w in enumerate(omega):
        W = interaction_matrix(x, w * w / model.g, geo, table)
        response[i] = np.linalg.solve(np.eye(n_s) - W * tau[i][None, :], W)
    c_heave = np.einsum("nij,nj->ni", response, sigma)
    c_pitch = np.einsum("nij,nj->ni", response, -(x - x_ref)[None] * sigma)
    return UnifiedSections(omega=omega, x_ref=float(x_ref), potential=phi, sigma=sigma, tau=tau,
                           response=response, c_heave=c_heave, c_pitch=c_pitch)


def radiation_correction(model: StripModel, us: UnifiedSections) -> np.ndarray:
    """(n_w, 6, 6) complex ``Delta(A + i B / omega)`` in the strip frame (origin (x_ref, 0, 0)): heave
    and pitch rows and columns only."""
    w = model.weights
    arm = model.x - us.x_ref
    f_heave = -model.rho * us.sigma * us.c_heave      # sectional vertical force per unit velocity
    f_pitch = -model.rho * us.sigma * us.c_pitch
    out = np.zeros((us.omega.size, 6, 6), dtype=complex)
    out[:, 2, 2] = f_heave @ w
    out[:, 2, 4] = f_pitch @ w
    out[:, 4, 2] = -(f_heave @ (w * arm))
    out[:, 4, 4] = -(f_pitch @ (w * arm))
    return out


def diffraction_sources(model: StripModel, us: UnifiedSections, dphi: np.ndarray) -> np.ndarray:
    """(n_w, n_s) the heave column's correction ``sigma C_D`` to the strip Haskind integral ``g_s``
    (``-sum psi_heave dphi0/dn dl``) for the incident normal velocities ``dphi`` (n_w, n_s, n_p),
    :func:`striptheory.strip.excitation.incident_normal_velocity` unfolded; the potentials and the
    interaction at ``us.omega`` (the frequencies the strip potentials are taken at)."""
    phi = us.potential
    direct = np.sum(phi * dphi, axis=-1)
    mirror = np.sum(np.conj(phi) * dphi, axis=-1)
    live = np.abs(us.sigma) > 0
    safe = np.where(live, us.sigma, 1.0)
    sigma_d = np.where(live, (direct - mirror) / (2j * np.conj(safe)), 0.0)
    c_d = np.einsum("nij,nj->ni", us.response, sigma_d)
    return us.sigma * c_d


def check_zero_speed(speeds) -> None:
    if np.any(np.asarray(speeds, dtype=float) != 0.0):
        raise InputError("theory='unified' is implemented at zero forward speed only (the forward-speed "
                         "unified theory has other interaction kernels); use theory='strip'")


def corrected_coefficients(coeffs, model: StripModel, reference_point):
    """``coeffs`` (:class:`striptheory.strip.assembly.StripCoefficients`, zero speed) with the unified
    theory's heave and pitch radiation coefficients and vertical diffraction forces, about the same
    reference point and with the same wave phase reference."""
    from dataclasses import replace

    from striptheory.strip.excitation import _global, incident_normal_velocity, incident_wave
    from striptheory.strip.restoring import rigid_transform

    check_zero_speed(coeffs.forward_speed)
    ref = np.asarray(reference_point, dtype=float)
    x_ref, y_ref = float(ref[0]), float(ref[1])
    t = rigid_transform([x_ref, 0.0, 0.0], ref)
    omega = coeffs.omega
    # the radiation at the frequency the strip coefficients were taken at (max(omega, floor)), the
    # incident wave at omega, as in strip theory
    w_eff = coeffs.omega_effective[0, 0]
    us = unified_sections(model, w_eff, x_ref)
    d = t.T @ radiation_correction(model, us) @ t                         # (n_w, 6, 6)
    am = coeffs.added_mass + d.real[None, None]
    bd = coeffs.radiation_damping + (w_eff[:, None, None] * d.imag)[None, None]
    fd = coeffs.diffraction.copy()
    for ib, beta in enumerate(coeffs.wave_direction):
        dphi = incident_normal_velocity(model, incident_wave(model, omega, float(beta), x_ref, y_ref))
        sectional = np.zeros((omega.size, model.x.size, 3), dtype=complex)
        sectional[..., 1] = diffraction_sources(model, us, dphi)
        fd[:, ib] += (-model.rho * _global(model, 1j * omega[:, None, None] * sectional, x_ref)) @ t
    return replace(coeffs, added_mass=am, radiation_damping=bd, diffraction=fd)
