"""Global radiation coefficients by strip theory with forward speed (Salvesen, Tuck & Faltinsen 1970).

Derivation (our convention, time factor exp(-i w t), w the encounter frequency; see
docs/strip_theory.md). The *strip frame* has its origin on the calm waterline at ``x = x_ref`` on the
centre plane; ``x`` below is measured from ``x_ref``. Sectional modes (sway, heave, roll about the
waterline point) move with the ship as

    s(x) = D(x) eta,   D(x) = D0 + x D1       (sway = eta2 + x eta6, heave = eta3 - x eta5, roll = eta4)

and the body boundary condition (uniform-stream approximation: m5 = n3, m6 = -n2) gives the sectional
normal velocity ``V(x) = P(x) eta`` with ``P = -i w D + U E``, ``E = -D1``. The sectional hydrodynamic force
is the 2-D force in a frame convected with the flow,

    f(x) = (i w + U d/dx) [h(x) V(x)]        h = a + i b / w          ("stf")
    f(x) = (i w + U d/dx) [a(x) V(x)] - b V  (d/dx on a only)           ("gb", Gerritsma-Beukelman)

(for "gb" the wave force is the same sectional force driven by the water velocity, see
:mod:`striptheory.strip.excitation`; the GB coefficient table is in docs/strip_theory.md)

and the generalised forces are ``F = integral(D^T f dx)``. Integrating the d/dx term by parts from the
aft end x_A (transom) to the bow (where h = 0) gives the strip form, with j-bar the part the d/dx
acts on (h for STF, a for GB):

    Z = w^2 S_DD + i w U S_DE - i w U T_ED + U^2 T_EE - U D_A^T hbar_A (-i w D_A + U E)

    S_DD = integral(D^T h D),  S_DE = integral(D^T h) E,
    T_ED = E^T integral(hbar D),  T_EE = E^T integral(hbar) E

and the radiation force is ``Z eta = (w^2 A + i w B) eta``, so ``A = Re Z / w^2``, ``B = Im Z / w``. This
reproduces every STF 1970 coefficient including the transom terms (checked term by term in
docs/strip_theory.md and in the tests), and obeys Timman-Newman ``Z(U)^T = Z(-U)`` without transom.

Surge is not a strip mode: its zero-frequency added mass comes from the 3-D double-body panel solve
(:mod:`striptheory.bem3d`) or, as :func:`surge_added_mass` here, from Lamb's longitudinal coefficient
of the prolate spheroid of the same length and twice the displaced volume (hull plus its mirror
image); its wave damping comes from the surge exciting force by Newman's 3-D Haskind relation and the
frequency-dependent added mass from that by Kramers-Kronig (:mod:`striptheory.strip.surge`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.strip.model import StripModel

SPEED_TERMS = ("stf", "gb")


def strip_operators() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``D0, D1, E`` (each 3 x 6): sectional modes from global modes in the strip frame."""
    d0 = np.zeros((3, 6))
    d0[0, 1] = d0[1, 2] = d0[2, 3] = 1.0
    d1 = np.zeros((3, 6))
    d1[0, 5] = 1.0
    d1[1, 4] = -1.0
    return d0, d1, -d1


@dataclass(frozen=True)
class RadiationMoments:
    """Longitudinal moments of the sectional coefficients on the 2-D grid (strip frame).

    ``i0, i1, i2`` : (n_w, 3, 3) integrals of h, x h, x^2 h; ``j0, j1`` : of hbar and x hbar;
    ``h_aft, hbar_aft`` : (n_w, 3, 3) values at the aft end (zero unless there is a transom);
    ``a_inf0, a_inf1, a_inf2`` : (3, 3) moments of the infinite-frequency added mass;
    ``x_aft`` : aft-end position in the strip frame [m].
    """

    i0: np.ndarray
    i1: np.ndarray
    i2: np.ndarray
    j0: np.ndarray
    j1: np.ndarray
    h_aft: np.ndarray
    hbar_aft: np.ndarray
    a_inf0: np.ndarray
    a_inf1: np.ndarray
    a_inf2: np.ndarray
    x_aft: float


def radiation_moments(model: StripModel, x_ref: float, speed_terms: str = "stf") -> RadiationMoments:
    """Moments of h along the ship about ``x_ref`` [m from AP], once per 2-D frequency."""
    if speed_terms not in SPEED_TERMS:
        raise InputError(f"speed_terms must be one of {SPEED_TERMS}, got {speed_terms!r}")
    xr = model.x - x_ref
    w = model.weights
    h = model.h
    hbar = h if speed_terms == "stf" else h.real.astype(complex)
    i0 = np.einsum("s,wsjk->wjk", w, h)
    i1 = np.einsum("s,wsjk->wjk", w * xr, h)
    i2 = np.einsum("s,wsjk->wjk", w * xr**2, h)
    j0 = np.einsum("s,wsjk->wjk", w, hbar)
    j1 = np.einsum("s,wsjk->wjk", w * xr, hbar)
    if model.transom:
        h_aft, hbar_aft = h[:, 0], hbar[:, 0]
    else:
        h_aft = np.zeros_like(i0)
        hbar_aft = np.zeros_like(i0)
    a0 = np.einsum("s,sjk->jk", w, model.a_inf)
    a1 = np.einsum("s,sjk->jk", w * xr, model.a_inf)
    a2 = np.einsum("s,sjk->jk", w * xr**2, model.a_inf)
    return RadiationMoments(i0, i1, i2, j0, j1, h_aft, hbar_aft, a0, a1, a2, float(xr[0]))


def impedance_operators(model: StripModel, moments: RadiationMoments) -> np.ndarray:
    """The strip-frame impedance split by powers of U on the 2-D grid: (n_grid, 3, 6, 6) complex
    ``O0, O1, O2`` with ``Z(w, U) = w^2 O0(w) + i w U O1(w) + U^2 O2(w)``.

    ``O0 = S_DD``, ``O1 = S_DE - T_ED (+ D_A^T hbar_A D_A)``, ``O2 = T_EE (- D_A^T hbar_A E)`` (the
    transom terms with a transom): the operators are linear in the moments, so their linear
    interpolation between grid frequencies is that of the moments (up to round-off)."""
    d0, d1, e = strip_operators()
    i0, i1, i2, j0, j1 = moments.i0, moments.i1, moments.i2, moments.j0, moments.j1
    ops = np.empty((i0.shape[0], 3, 6, 6), dtype=complex)
    ops[:, 0] = d0.T @ i0 @ d0 + d0.T @ i1 @ d1 + d1.T @ i1 @ d0 + d1.T @ i2 @ d1
    ops[:, 1] = (d0.T @ i0 + d1.T @ i1) @ e - e.T @ (j0 @ d0 + j1 @ d1)
    ops[:, 2] = e.T @ j0 @ e
    if model.transom:
        d_a = d0 + moments.x_aft * d1
        ops[:, 1] += d_a.T @ moments.hbar_aft @ d_a
        ops[:, 2] -= d_a.T @ moments.hbar_aft @ e
    return ops


def added_mass_damping(model: StripModel, operators: np.ndarray, omega_e, forward_speed,
                       omega_floor: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``A = Re Z / w^2``, ``B = Im Z / w`` (n, 6, 6) and ``w = max(|omega_e|, floor)`` (n,) from the
    grid operators of :func:`impedance_operators` (any congruence ``T^T O T`` applied to them);
    ``forward_speed`` a scalar or one speed per frequency. Real arithmetic: ``A = Re O0 - (U / w) Im O1
    + (U / w)^2 Re O2``, ``B = w Im O0 + U Re O1 + (U^2 / w) Im O2``."""
    floor = model.omega[0] if omega_floor is None else float(omega_floor)
    w = np.maximum(np.abs(np.atleast_1d(np.asarray(omega_e, dtype=float))), floor)
    u = np.broadcast_to(np.asarray(forward_speed, dtype=float), w.shape)
    ops = np.asarray(operators)
    table = np.concatenate([ops.real, ops.imag], axis=1)  # (n_grid, 6, 6, 6)
    i, t = model.interpolation(w)
    i1 = np.minimum(i + 1, model.omega.size - 1)
    tc = t[:, None, None, None]
    o = table[i] * (1.0 - tc) + table[i1] * tc
    r = (u / w)[:, None, None]
    wc = w[:, None, None]
    uc = u[:, None, None]
    a = o[:, 0] - r * o[:, 4] + r**2 * o[:, 2]
    b = wc * o[:, 3] + uc * o[:, 1] + (uc * r) * o[:, 5]
    return a, b, w


def radiation_impedance(model: StripModel, moments: RadiationMoments, omega_e, forward_speed: float,
                        omega_floor: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Strip-frame impedance ``Z = w^2 A + i w B`` (n, 6, 6) and the frequency it was evaluated at.

    Parameters
    ----------
    omega_e : (n,) signed encounter frequencies [rad/s].
    forward_speed : U [m/s] (any sign: U < 0 is used for the Timman-Newman check).
    omega_floor : |omega_e| below this is raised to it (default: the lowest 2-D grid frequency), which
        keeps the U/omega_e^2 terms finite as omega_e -> 0.

    Returns
    -------
    Z : (n, 6, 6) complex, at ``w_eff = max(|omega_e|, omega_floor)``.
    w_eff : (n,) positive frequencies used. A and B are even in omega_e (conjugate-symmetric
        continuation), so ``A = Re Z / w_eff^2`` and ``B = Im Z / w_eff`` hold for either sign.
    """
    floor = model.omega[0] if omega_floor is None else float(omega_floor)
    w = np.maximum(np.abs(np.atleast_1d(np.asarray(omega_e, dtype=float))), floor)
    U = float(forward_speed)
    ops = impedance_operators(model, moments)
    i, t = model.interpolation(w)
    i1 = np.minimum(i + 1, model.omega.size - 1)
    tc = t[:, None, None, None]
    o = ops[i] * (1.0 - tc) + ops[i1] * tc
    wc = w[:, None, None]
    z = wc**2 * o[:, 0] + 1j * wc * U * o[:, 1] + U**2 * o[:, 2]
    return z, w


def infinite_frequency_added_mass(moments: RadiationMoments) -> np.ndarray:
    """Strip-frame A(inf) (6, 6) (speed terms vanish as omega -> inf); surge not included."""
    d0, d1, _ = strip_operators()
    return (d0.T @ moments.a_inf0 @ d0 + d0.T @ moments.a_inf1 @ d1 + d1.T @ moments.a_inf1 @ d0
            + d1.T @ moments.a_inf2 @ d1)


def infinite_frequency_damping(model: StripModel, moments: RadiationMoments,
                               forward_speed: float) -> np.ndarray:
    """Strip-frame B(inf) (6, 6): the limit of ``Im Z / w`` as w -> inf at speed U.

    With h -> a_inf (real) the speed terms leave ``B(inf) = U (S_DE - T_ED) + U D_A^T a_A D_A`` (the last
    term only with a transom), e.g. ``B35(inf) = U A33(inf)``. Zero at U = 0; needed so that the
    retardation functions at forward speed decay (``K`` is built from ``B - B(inf)``).
    """
    u = float(forward_speed)
    d0, d1, e = strip_operators()
    s_de = (d0.T @ moments.a_inf0 + d1.T @ moments.a_inf1) @ e
    t_ed = e.T @ (moments.a_inf0 @ d0 + moments.a_inf1 @ d1)
    b_inf = u * (s_de - t_ed)
    if model.transom and u != 0.0:
        d_a = d0 + moments.x_aft * d1
        b_inf = b_inf + u * (d_a.T @ model.a_inf[0] @ d_a)
    return b_inf


def surge_added_mass(volume: float, length: float, rho: float) -> float:
    """Surge added mass [kg]: Lamb's k1 of a prolate spheroid, length L, volume 2 V, halved.

    ``k1 = alpha0 / (2 - alpha0)``, ``alpha0 = 2 (1 - e^2)/e^3 (atanh(e) - e)``, e the eccentricity
    (Lamb, Hydrodynamics, art. 373). A slender-body estimate, typically 3-6 % of the mass.
    """
    if volume <= 0 or length <= 0:
        return 0.0
    a = 0.5 * length
    b = np.sqrt(3.0 * volume / (2.0 * np.pi * a))
    if b >= a:
        return 0.5 * rho * volume  # sphere limit
    ecc = np.sqrt(1.0 - (b / a) ** 2)
    alpha0 = 2.0 * (1.0 - ecc**2) / ecc**3 * (np.arctanh(ecc) - ecc)
    return float(alpha0 / (2.0 - alpha0) * rho * volume)
