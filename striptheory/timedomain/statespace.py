"""State-space approximation of the radiation memory (frequency-domain identification).

Perez & Fossen (2009, Modeling, Identification and Control 30(1)): fit each entry of

    K(iw) = B(w) - B_inf + i w (A(w) - A_inf)            (Laplace transform of K(t) at s = i w)

by a rational function ``P(s)/Q(s)`` of relative degree 1 (``deg P = n - 1``, so K(t) is finite at
t = 0 and has no direct term), with ``P(0) = 0`` when the data go to zero at low frequency (a 3-D
body's K(t) integrates to B(0) = 0). Steps, per entry and order n:

1. frequency scaled by ``w_s = max(w)`` for conditioning; Q monic;
2. Sanathanan-Koerner iterations: linear least squares of ``(P - K Q) / Q_prev`` on the grid;
3. unstable roots of Q reflected into the left half plane (``p -> -conj(p)``), P refitted with Q
   fixed (linear least squares);
4. modal real realisation (``ds/dt = A s + B u``, ``y = C s``) from the residues;
5. error ``||K_fit - K||_2 / ||K||_2`` on the grid; the order is raised from 2 up to ``max_order``
   until the error is below ``tol`` (the best fit is kept otherwise, and reported).

Passivity (energy can only leave the body through the radiated waves) requires the Hermitian part
of the 6 x 6 K(iw) to be positive semi-definite; :func:`passivity_margin` reports its smallest
eigenvalue on a grid, for the data and for the fit. At forward speed the strip-theory data
themselves need not be passive.

Matrices are indexed ``[influenced, radiating]``: the memory force is
``mu_i(t) = sum_j int K_ij(t - tau) xd_j(tau) dtau = (C z)_i``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from striptheory.errors import InputError

__all__ = ["STATESPACE_TOL", "PairFit", "RadiationStateSpace", "enforce_passivity",
           "fit_radiation_statespace", "fit_siso", "hamiltonian_crossings", "passivity_check",
           "passivity_margin", "passivity_warning"]


@dataclass(frozen=True)
class PairFit:
    """State-space fit of one kernel entry K_ij (influenced i, radiating j)."""

    i: int
    j: int
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    order: int
    error: float
    poles: np.ndarray
    #: True for the states added by the passivity enforcement (:func:`enforce_passivity`), not fitted
    correction: bool = False

    def response(self, omega) -> np.ndarray:
        """Fitted ``K_ij(i w)``."""
        return _ss_response(self.A, self.B, self.C, omega)

    def impulse(self, time) -> np.ndarray:
        """Fitted ``K_ij(t) = C exp(A t) B``."""
        return _ss_impulse(self.A, self.B, self.C, time)


@dataclass(frozen=True)
class RadiationStateSpace:
    """Block-diagonal assembly of the entry fits: ``dz/dt = A z + B xd``, ``mu = C z``."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    pairs: tuple[PairFit, ...] = field(default_factory=tuple)
    tol: float = 0.0
    max_order: int = 0
    passivity_data: float = np.nan
    passivity_fit: float = np.nan
    #: feedthrough (6, 6) of ``mu = C z + D xd`` (a constant damping; zero unless passivity is enforced)
    D: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    #: the feedthrough added by the passivity enforcement, relative to the largest |K_ii(i w)| of its DOF
    #: (the largest over the DOFs: delta of :func:`enforce_passivity`)
    passivity_cost: float = 0.0
    #: True when the model passed the Hamiltonian passivity test at every frequency (enforce_passivity)
    passive: bool = False

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def max_error(self) -> float:
        return max((p.error for p in self.pairs if not p.correction), default=0.0)

    @property
    def fitted(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, C) of the fitted entries only, without the states of the passivity correction (which
        follow them in the assembly); the forward-speed memory is built from these."""
        n = sum(p.order for p in self.pairs if not p.correction)
        return self.A[:n, :n], self.B[:n], self.C[:, :n]

    def merged_pairs(self) -> tuple[PairFit, ...]:
        """One :class:`PairFit` per entry (i, j): the fit and its passivity correction, block-diagonal
        (for per-entry exports such as BEMIO's ``state_space``)."""
        out = []
        for key in dict.fromkeys((p.i, p.j) for p in self.pairs):
            parts = [p for p in self.pairs if (p.i, p.j) == key]
            if len(parts) == 1:
                out.append(parts[0])
                continue
            a, b, c = _assemble_siso(parts)
            out.append(PairFit(key[0], key[1], a, b, c, a.shape[0], parts[0].error, np.linalg.eigvals(a)))
        return tuple(out)

    def response(self, omega) -> np.ndarray:
        """Fitted 6 x 6 ``K(i w)`` including the feedthrough D, (n_omega, 6, 6)."""
        w = np.asarray(omega, dtype=float)
        out = np.zeros((len(w), 6, 6), dtype=complex) + self.D[None]
        for p in self.pairs:
            out[:, p.i, p.j] += p.response(w)
        return out

    def impulse(self, time) -> np.ndarray:
        t = np.asarray(time, dtype=float)
        out = np.zeros((len(t), 6, 6))
        for p in self.pairs:
            out[:, p.i, p.j] = p.impulse(t)
        return out

    def summary(self) -> str:
        lines = [f"radiation state space: {self.n_states} states, {len(self.pairs)} entries, "
                 f"tol {self.tol:g}, max order {self.max_order}"]
        for p in self.pairs:
            lines.append(f"  K[{p.i + 1},{p.j + 1}]: order {p.order}, relative error {p.error:.2e}")
        lines.append(f"  passivity margin (min eig of Hermitian part / max): data {self.passivity_data:.2e}, "
                     f"fit {self.passivity_fit:.2e}")
        if self.passive:
            lines.append(f"  passive at every frequency 0..inf (Hamiltonian test); the enforcement changed "
                         f"K by at most {100 * self.passivity_cost:.2g} % of max|K_ii| on the data grid")
        return "\n".join(lines)


def _assemble(pairs) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Block-diagonal (A, B, C) of the 6-input, 6-output memory from the entry fits, in their order."""
    n = sum(p.order for p in pairs)
    big_a, big_b, big_c = np.zeros((n, n)), np.zeros((n, 6)), np.zeros((6, n))
    pos = 0
    for p in pairs:
        m = p.order
        big_a[pos:pos + m, pos:pos + m] = p.A
        big_b[pos:pos + m, p.j] = p.B[:, 0]
        big_c[p.i, pos:pos + m] = p.C[0]
        pos += m
    return big_a, big_b, big_c


def _assemble_siso(parts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Block-diagonal (A, B, C) of one entry from several SISO parts (their responses add)."""
    n = sum(p.order for p in parts)
    a, b, c = np.zeros((n, n)), np.zeros((n, 1)), np.zeros((1, n))
    pos = 0
    for p in parts:
        m = p.order
        a[pos:pos + m, pos:pos + m] = p.A
        b[pos:pos + m] = p.B
        c[:, pos:pos + m] = p.C
        pos += m
    return a, b, c


def _ss_response(a, b, c, omega):
    w = np.asarray(omega, dtype=float)
    n = a.shape[0]
    eye = np.eye(n)
    return np.array([c @ np.linalg.solve(1j * wi * eye - a, b) for wi in w]).reshape(len(w))


def _ss_impulse(a, b, c, time):
    lam, v = np.linalg.eig(a)
    cv = (c @ v).ravel()
    vb = np.linalg.solve(v, b).ravel()
    t = np.asarray(time, dtype=float)
    return np.real(np.exp(np.outer(t, lam)) @ (cv * vb))


def _vander(s: np.ndarray, n: int) -> np.ndarray:
    """Columns s^0 .. s^(n-1)."""
    return s[:, None] ** np.arange(n)[None, :]


def _lstsq_real(m: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Real least squares of a complex system (stacked real and imaginary parts, column scaled)."""
    mr = np.vstack([m.real, m.imag])
    rr = np.concatenate([rhs.real, rhs.imag])
    scale = np.linalg.norm(mr, axis=0)
    scale[scale == 0] = 1.0
    sol = np.linalg.lstsq(mr / scale, rr, rcond=None)[0]
    return sol / scale


def _fit_order(s, k, n, zero_at_origin, iterations=30, point_weight=None):
    """SK iterations for one order: returns numerator p (ascending powers) and poles."""
    n_num = n - 1 if zero_at_origin else n  # number of free numerator coefficients
    offset = 1 if zero_at_origin else 0
    pw = np.ones(len(s)) if point_weight is None else point_weight
    weight = pw.copy()
    q = None
    for _ in range(iterations):
        vp = _vander(s, n_num + offset)[:, offset:]
        vq = _vander(s, n)
        m = np.hstack([vp, -k[:, None] * vq]) * weight[:, None]
        sol = _lstsq_real(m, k * s**n * weight)
        q_new = np.concatenate([sol[n_num:], [1.0]])  # ascending, monic
        qv = np.polyval(q_new[::-1], s)
        if np.any(qv == 0):
            break
        weight = pw / np.abs(qv)
        if q is not None and np.allclose(q_new, q, rtol=1e-10, atol=1e-12):
            q = q_new
            break
        q = q_new
    poles = np.roots(q[::-1])
    poles = np.where(poles.real > 0, -np.conj(poles), poles)
    poles = np.where(poles.real == 0, poles - 1e-6, poles)
    return poles


def _refit_numerator(s, k, poles, zero_at_origin, point_weight=None):
    n = len(poles)
    pw = np.ones(len(s)) if point_weight is None else point_weight
    q = np.real(np.poly(poles))[::-1]  # ascending
    qv = np.polyval(q[::-1], s)
    n_num = n - 1 if zero_at_origin else n
    offset = 1 if zero_at_origin else 0
    vp = _vander(s, n_num + offset)[:, offset:] / qv[:, None]
    p = np.concatenate([np.zeros(offset), _lstsq_real(vp * pw[:, None], k * pw)])
    return p, q


def _modal_realisation(p, q, poles, w_s):
    """Real modal realisation of P(s_n)/Q(s_n), then time-scaled to s = w_s s_n."""
    dq = np.polyder(q[::-1])
    blocks_a, blocks_b, blocks_c = [], [], []
    used = np.zeros(len(poles), dtype=bool)
    for idx, pole in enumerate(poles):
        if used[idx]:
            continue
        used[idx] = True
        r = np.polyval(p[::-1], pole) / np.polyval(dq, pole)
        if abs(pole.imag) < 1e-9 * max(1.0, abs(pole)):
            blocks_a.append(np.array([[pole.real]]))
            blocks_b.append(np.array([1.0]))
            blocks_c.append(np.array([r.real]))
        else:
            partner = np.argmin(np.abs(poles - np.conj(pole)) + used * 1e300)
            used[partner] = True
            sig, om = pole.real, pole.imag
            blocks_a.append(np.array([[sig, -om], [om, sig]]))
            blocks_b.append(np.array([1.0, 0.0]))
            blocks_c.append(np.array([2 * r.real, -2 * r.imag]))
    n = sum(len(bb) for bb in blocks_b)
    a = np.zeros((n, n))
    b = np.zeros((n, 1))
    c = np.zeros((1, n))
    pos = 0
    for ba, bb, bc in zip(blocks_a, blocks_b, blocks_c, strict=True):
        m = len(bb)
        a[pos:pos + m, pos:pos + m] = ba
        b[pos:pos + m, 0] = bb
        c[0, pos:pos + m] = bc
        pos += m
    return w_s * a, w_s * b, c


#: the pole bound of :func:`fit_siso`: an order whose fit has a pole oscillating below the lowest data
#: frequency with a damping ratio ``-Re p / |p|`` below this (or one faster than ``POLE_MAX_FACTOR``
#: x the highest frequency) is not accepted (the next order is tried;
#: if every order has one, the best of them is kept). Nothing constrains such a resonance: with
#: ``tol`` 0.002 the Series 60 heave entry at Fn 0.3 (radiation grid from 0.52 rad/s) took order 10
#: with a pole at -0.0002 + 0.344i 1/s (damping ratio 6e-4, A33 - A_inf 16 x its value at 0.52 rad/s
#: there), which the U^2 speed memory turned into an unstable heave-pitch mode (+5e-4 1/s); the
#: physical poles of a ship's radiation kernels have damping ratios of order 0.1 to 1
POLE_MIN_DAMPING = 0.05

#: the other half of the pole bound: no pole faster than this times the highest data frequency (the
#: fitted hulls' fastest poles are 4-8 x it). With ``tol`` 0.002 a kernel that grows at high frequency
#: (a stored A(inf) off by half the entry's scale, tests/test_timedomain_trust.py) was fitted at order 8
#: with a pole at 210 x the highest frequency (1050 1/s: RK4 needs dt < 0.0024 s); bounded, order 5
#: with 9 x (46 1/s), as the 0.005 fit
POLE_MAX_FACTOR = 20.0


def fit_siso(omega, k_data, *, tol: float = 0.03, max_order: int = 10, min_order: int = 2,
             zero_at_origin: bool | None = None, i: int = 0, j: int = 0, weight=None) -> PairFit:
    """Fit one entry ``K(i w)`` (complex, on ``omega``) by a stable rational model (module docstring).

    ``zero_at_origin=None`` chooses ``P(0) = 0`` when ``|K(i w_min)|`` is below 5 % of ``max |K|``.
    ``weight`` (one per frequency, default 1) weights the least squares and the error
    ``||weight (K_fit - K)|| / ||weight K||``; the frequencies with less than the largest weight are
    taken as a continuation below the data (the pole bound, :data:`POLE_MIN_DAMPING`, applies below
    the lowest of the others; no pole faster than :data:`POLE_MAX_FACTOR` x ``max(omega)``).
    """
    w = np.asarray(omega, dtype=float)
    k = np.asarray(k_data, dtype=complex)
    if w.ndim != 1 or len(w) != len(k) or len(w) < 4:
        raise InputError("state-space fit: need at least 4 frequencies with one K value each")
    if not (1 <= min_order <= max_order):
        raise InputError(f"state-space fit: need 1 <= min_order <= max_order, got {min_order}, {max_order}")
    pw = np.ones(len(w)) if weight is None else np.asarray(weight, dtype=float)
    if pw.shape != w.shape or np.any(pw < 0) or not np.any(pw > 0):
        raise InputError("state-space fit: need one non-negative weight per frequency, not all zero")
    norm = np.linalg.norm(pw * k)
    if norm == 0:
        raise InputError("state-space fit: K is identically zero")
    w_s = float(np.max(w))
    s = 1j * w / w_s
    if zero_at_origin is None:
        zero_at_origin = bool(np.abs(k[np.argmin(w)]) < 0.05 * np.max(np.abs(k)))
    # the lowest frequency of the data proper (points weighted less are the continuation below the grid)
    w_data = float(np.min(w[pw >= np.max(pw)]))
    best = rejected = None
    for n in range(max(min_order, 2 if zero_at_origin else 1), max_order + 1):
        poles = _fit_order(s, k, n, zero_at_origin, point_weight=pw)
        p, q = _refit_numerator(s, k, poles, zero_at_origin, point_weight=pw)
        a, b, c = _modal_realisation(p, q, poles, w_s)
        err = float(np.linalg.norm(pw * (_ss_response(a, b, c, w) - k)) / norm)
        if not np.isfinite(err):
            continue
        lam = np.linalg.eigvals(a)
        fit = PairFit(i, j, a, b, c, a.shape[0], err, lam)
        if (np.any((np.abs(lam.imag) < w_data) & (-lam.real < POLE_MIN_DAMPING * np.abs(lam)))
                or np.max(np.abs(lam)) > POLE_MAX_FACTOR * w_s):
            # a lightly damped resonance below the data, or a pole far above them: nothing constrains
            # them (the pole bound)
            if rejected is None or err < rejected.error:
                rejected = fit
            continue
        if best is None or err < best.error:
            best = fit
        if err <= tol:
            break
    best = best or rejected
    if best is None:
        raise InputError(f"state-space fit of K[{i + 1},{j + 1}] failed at every order")
    return best


def passivity_margin(k_matrix: np.ndarray) -> float:
    """Smallest eigenvalue of the Hermitian part of K(iw) over the grid, over its largest.

    ``k_matrix`` is (n_omega, n, n). >= 0 (up to round-off) means passive on the grid.
    """
    herm = 0.5 * (k_matrix + np.conj(np.swapaxes(k_matrix, -1, -2)))
    eig = np.linalg.eigvalsh(herm)
    scale = np.max(np.abs(eig))
    return float(np.min(eig) / scale) if scale > 0 else 0.0


#: passivity margins (relative, :func:`passivity_margin`) below this are warned: a third of the default
#: 3 % fit tolerance, so a departure the fit's own accuracy can explain is only reported in the summary
PASSIVITY_TOLERANCE = -0.01


#: enforcement costs (added damping relative to the largest |K_ii| of its DOF) above this are warned
PASSIVITY_COST_WARNING = 0.02


def passivity_warning(fit) -> str | None:
    """One line when the fit is not passive (or was made passive at a noticeable cost), else None.

    A non-passive radiation model can feed energy into the motions in a long time-domain run."""
    cost = float(getattr(fit, "passivity_cost", 0.0))
    if getattr(fit, "passive", False):
        if cost <= PASSIVITY_COST_WARNING:
            return None
        return (f"the radiation state-space fit was not passive (data margin {fit.passivity_data:.3g}); "
                f"passivity was enforced by a damping of up to {100 * cost:.3g} % of the largest |K_ii| "
                "on the data grid (docs/timedomain.md), which changes the damping by that much; compare "
                "with the convolution form")
    if fit.passivity_fit >= PASSIVITY_TOLERANCE:
        return None
    data = ("" if fit.passivity_data >= PASSIVITY_TOLERANCE else
            f"; the coefficients themselves are not passive either (margin {fit.passivity_data:.3g}, "
            "e.g. negative damping at forward speed)")
    return (f"the radiation state-space fit is not passive on the frequency grid (margin "
            f"{fit.passivity_fit:.3g} < 0){data}: a long simulation may gain energy; tighten the fit "
            "tolerance or use the convolution form")


def _low_frequency_continuation(omega, added_mass, damping, w_low):
    """A and B (= B - B_inf) at ``w_low`` (below ``omega[0]``) continuing the data smoothly to w = 0.

    Value and slope are matched at the lowest grid frequency ``w0`` (slopes by second-order one-sided
    differences), so the fitted data have no kink there:

    - ``A(w) = A(w0) + A'(w0) (w^2 - w0^2) / (2 w0)``: zero slope at w = 0 (K(iw) = iw (A - A_inf) is
      then smooth and odd), finite A(0);
    - ``B(w) = c1 w + c2 w^2`` with ``B(0) = 0``; where that quadratic would change sign inside
      (0, w0) (``c1 B(w0) <= 0``) the straight line ``B(w0) w / w0`` of the IRF's continuation is used.

    Holding A constant instead (a kink of slope ``A'(w0)``: -1.5e5 kg s for the Series 60 heave at
    0.695 rad/s) left a misfit at the added points that no order removed (6 % of ||K33||) and made the
    order selection pick between near-equal totals whose error on the data grid differed by 2x.
    """
    w = np.asarray(omega, dtype=float)
    wl = np.asarray(w_low, dtype=float)[:, None, None]
    w0 = w[0]
    if len(w) >= 3:
        da = np.gradient(added_mass, w, axis=0, edge_order=2)[0]
        db = np.gradient(damping, w, axis=0, edge_order=2)[0]
    else:
        da = (added_mass[1] - added_mass[0]) / (w[1] - w[0])
        db = (damping[1] - damping[0]) / (w[1] - w[0])
    a0, b0 = added_mass[0], damping[0]
    a_low = a0[None] + da[None] * (wl**2 - w0**2) / (2.0 * w0)
    c2 = (db * w0 - b0) / w0**2
    c1 = b0 / w0 - c2 * w0
    quadratic = c1[None] * wl + c2[None] * wl**2
    b_low = np.where((c1 * b0 > 0)[None], quadratic, b0[None] * wl / w0)
    return a_low, b_low


#: default relative error target per entry of :func:`fit_radiation_statespace` (and of ``simulate``'s
#: ``ss_tol``). 3 % (the first default) let the S-175's sway-roll and sway-yaw couplings stop at 2.5 %
#: and 1.4 % (orders 4 and 3): the fitted system's beam-sea yaw was then 11 % and roll 2.7 % off the
#: RAO (frequency-domain response of the fit; the time domain gave the same). The motions of the
#: coupled system are far more sensitive to a coupling's error than the entry's own norm says (a small
#: yaw response is a near-cancellation of sway-driven and wave-driven yaw), so every entry is fitted
#: to 0.5 %: worst beam-sea error 1.1 % (S-175) and 0.9 % (Series 60), orders up to 8, 61 and 85
#: states instead of 48 and 60. 0.5 % still left the S-175's zero-speed sway and yaw entries 1-2 % off
#: near the bottom of the grid (the norm is dominated by the peak), which the small beam-sea yaw at
#: speed amplified to 4-8 %; 0.2 % (with the radiation grid reaching below the waves) passes those
#: cells: S-175 90 states, Series 60 114 at zero speed (docs/timedomain.md, acceptance matrix, h12n)
STATESPACE_TOL = 0.002


#: least-squares weight of the continued points below the grid (fit_radiation_statespace), relative to 1
#: for the data: they keep the fit from turning active below the grid without being followed exactly
#: (the continuation is a guess; with weight 1 the Series 60 heave fit missed its own data by 3 % on
#: the grid, with 0.1 by 0.9 %, and what non-passivity is left below the grid is removed by the
#: enforcement)
LOW_FREQUENCY_WEIGHT = 0.1


def fit_radiation_statespace(omega, added_mass, damping, added_mass_inf, damping_inf=None, *,
                             tol: float = STATESPACE_TOL, max_order: int = 10, threshold: float = 1e-3,
                             zero_at_origin: bool | None = None,
                             enforce_passive: bool = True,
                             low_frequency_points: int = 6,
                             low_frequency_weight: float = LOW_FREQUENCY_WEIGHT) -> RadiationStateSpace:
    """Fit the 6 x 6 radiation memory of a body (matrices indexed [influenced, radiating]).

    Parameters
    ----------
    omega : (n,) encounter frequencies [rad/s].
    added_mass, damping : (n, 6, 6) A(w) and B(w).
    added_mass_inf, damping_inf : (6, 6) A(inf) and B(inf) (B(inf) = 0 by default).
    tol : target relative error per entry (``||K_fit - K|| / ||K||`` on the grid; default
        :data:`STATESPACE_TOL`, 0.2 %).
    max_order : largest order tried per entry.
    threshold : entries with ``max |K_ij| < threshold * sqrt(max|K_ii| max|K_jj|)`` are left out
        (structural zeros, e.g. the sway-heave coupling of a symmetric ship).
    enforce_passive : make the model passive at every frequency (:func:`enforce_passivity`); then
        ``passivity_fit`` is the smallest dof-scaled Hermitian eigenvalue over 0..inf (>= 0).
    low_frequency_points : this many points between 0 and the lowest frequency are added to the fitted
        data, continuing A and ``B - B_inf`` smoothly (value and slope) to ``B - B_inf = 0`` at w = 0
        (:func:`_low_frequency_continuation`); 0: none.
    """
    w = np.asarray(omega, dtype=float)
    a = np.asarray(added_mass, dtype=float)
    b = np.asarray(damping, dtype=float)
    b_inf = np.zeros((6, 6)) if damping_inf is None else np.asarray(damping_inf, dtype=float)
    point_weight = None
    if low_frequency_points and w.min() > 0:
        # below the grid: B - B_inf to 0 at w = 0 (as the IRF continues it, irf.py low_frequency="zero",
        # but with the slope of the data at w0) and A with its slope, so the fit is not free to turn
        # active there and the continuation has no kink the fit would have to follow
        order = np.argsort(w)
        w, a, b = w[order], a[order], b[order]
        w_low = np.arange(1, low_frequency_points + 1) / (low_frequency_points + 1.0) * w[0]
        a_low, b_low = _low_frequency_continuation(w, a, b - b_inf[None], w_low)
        point_weight = np.concatenate([np.full(len(w_low), float(low_frequency_weight)), np.ones(len(w))])
        w = np.concatenate([w_low, w])
        b = np.concatenate([b_inf[None] + b_low, b])
        a = np.concatenate([a_low, a])
        if zero_at_origin is None:  # the continued data reach K(0) = 0: so does the fit, exactly
            zero_at_origin = True
    k = (b - b_inf[None]) + 1j * w[:, None, None] * (a - np.asarray(added_mass_inf, dtype=float)[None])
    mag = np.max(np.abs(k), axis=0)
    diag = np.diagonal(mag)
    pairs = []
    for i in range(6):
        for j in range(6):
            scale = np.sqrt(diag[i] * diag[j])
            if mag[i, j] == 0 or mag[i, j] < threshold * scale:
                continue
            pairs.append(fit_siso(w, k[:, i, j], tol=tol, max_order=max_order, zero_at_origin=zero_at_origin,
                                  i=i, j=j, weight=point_weight))
    big_a, big_b, big_c = _assemble(pairs)
    out = RadiationStateSpace(big_a, big_b, big_c, tuple(pairs), tol, max_order)
    dense = np.linspace(w.min(), 3 * w.max(), 4 * len(w))
    object.__setattr__(out, "passivity_data", passivity_margin(k))
    object.__setattr__(out, "passivity_fit", passivity_margin(out.response(dense)))
    if enforce_passive:
        out = enforce_passivity(out, w)
    return out


# ---------------------------------------------------------------------------------------------------
# passivity at every frequency: Hamiltonian-matrix test and residue perturbation
# ---------------------------------------------------------------------------------------------------

#: feedthrough D = PASSIVITY_FEEDTHROUGH * diag(max|K_ii|) added by the enforcement, and the margin the
#: residue perturbation aims at; the Hamiltonian test of H + D then has no imaginary-axis crossing
PASSIVITY_FEEDTHROUGH = 1e-4


def dof_scaling(fit: RadiationStateSpace) -> np.ndarray:
    """``d_i = 1 / sqrt(max_w |K_ii|)`` (fitted diagonal on a dense grid): ``diag(d) K diag(d)`` is
    dimensionless with diagonal entries of order one (a congruence: passivity is unchanged)."""
    scale = np.zeros(6)
    top = max((np.max(np.abs(p.response(_dense_grid(fit)))) for p in fit.pairs
               if p.i == p.j and not p.correction), default=1.0)
    for p in fit.pairs:
        if p.i == p.j and not p.correction:
            scale[p.i] = np.max(np.abs(p.response(_dense_grid(fit))))
    scale = np.where(scale > 1e-12 * top, scale, top)
    return 1.0 / np.sqrt(scale)


def _dense_grid(fit: RadiationStateSpace, n: int = 400) -> np.ndarray:
    """Frequencies 0 .. 20 x the fastest pole modulus, denser at low frequency."""
    lam = np.abs(np.linalg.eigvals(fit.A)) if fit.n_states else np.array([1.0])
    top = 20.0 * float(np.max(lam))
    return np.concatenate([[0.0], np.geomspace(1e-4 * float(np.min(lam[lam > 0], initial=1.0)), top, n)])


def _resolvent_b(a, b, omega) -> np.ndarray:
    """``(i w - A)^-1 B`` for all w, (n_omega, n_states, n_in), by the eigen-decomposition of A."""
    lam, v = np.linalg.eig(a)
    vib = np.linalg.solve(v, b)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    return np.einsum("nk,wk,kj->wnj", v, 1.0 / (1j * w[:, None] - lam[None, :]), vib, optimize=True)


def hermitian_min_eig(a, b, c, d, omega) -> tuple[np.ndarray, np.ndarray]:
    """Smallest eigenvalue of ``(H + H^*)/2``, ``H(iw) = C (iw - A)^-1 B + D``, and its eigenvector."""
    h = np.einsum("in,wnj->wij", c, _resolvent_b(a, b, omega)) + d[None]
    e, v = np.linalg.eigh(0.5 * (h + np.conj(np.swapaxes(h, 1, 2))))
    return e[:, 0], v[:, :, 0]


def hamiltonian_crossings(a, b, c, d) -> np.ndarray:
    """Frequencies w >= 0 where an eigenvalue of ``H(iw) + H(iw)^*`` is zero (``D + D^T`` > 0).

    The imaginary eigenvalues ``i w`` of the Hamiltonian matrix (Boyd, Balakrishnan & Kabamba 1989;
    Grivet-Talocia 2004)::

        [[A - B R^-1 C,        -B R^-1 B^T        ],
         [C^T R^-1 C,   -A^T + C^T R^-1 B^T       ]],   R = D + D^T

    A system with no such eigenvalue and ``H(i w0) + H(i w0)^* > 0`` at one frequency is strictly
    passive at every frequency 0..inf. Eigenvalues within 1e-4 (relative to their modulus) of the
    axis are reported (candidates: the callers evaluate the Hermitian part there).
    """
    r = d + d.T
    ri = np.linalg.inv(r)
    ham = np.block([[a - b @ ri @ c, -b @ ri @ b.T], [c.T @ ri @ c, -a.T + c.T @ ri @ b.T]])
    ev = np.linalg.eigvals(ham)
    on_axis = np.abs(ev.real) < 1e-4 * np.abs(ev) + 1e-12
    w = np.abs(ev[on_axis].imag)
    return np.unique(np.round(w, 12))


def passivity_check(fit: RadiationStateSpace, d=None, scaling=None) -> tuple[bool, float, float]:
    """Passivity of ``K(s) + D`` at every frequency 0..inf (``D`` default ``fit.D``).

    Returns ``(passive, worst, w_worst)``: ``worst`` is the smallest eigenvalue of the Hermitian part
    of the dof-scaled response (:func:`dof_scaling`; 1 ~ the largest diagonal entry) over 0..inf,
    found from the Hamiltonian crossings (:func:`hamiltonian_crossings`) and a refined search between
    them. ``passive`` is ``worst >= 0`` (to 1e-9). ``scaling`` overrides the dof scaling.
    """
    d_mat = fit.D if d is None else np.asarray(d, dtype=float)
    if not fit.n_states:
        e = float(np.linalg.eigvalsh(0.5 * (d_mat + d_mat.T)).min())
        return e >= -1e-9, e, 0.0
    a, bs, cs, ds = _scaled(fit, d_mat, scaling)
    grid = _probe_frequencies(a, bs, cs, ds)
    lam, _ = hermitian_min_eig(a, bs, cs, ds, grid)
    k = int(np.argmin(lam))
    return bool(lam[k] >= -1e-9), float(lam[k]), float(grid[k])


def _scaled(fit, d_mat, scaling=None):
    s = dof_scaling(fit) if scaling is None else scaling
    return fit.A, fit.B * s[None, :], fit.C * s[:, None], d_mat * np.outer(s, s)


def _probe_frequencies(a, b, c, d) -> np.ndarray:
    """Sorted frequencies at which the Hermitian part is evaluated: a dense grid from 0 to 20 x the
    fastest pole, the Hamiltonian near-crossings (where ``min eig Herm(H)`` passes through zero, or
    through ``-1e-9`` when D = 0 and R would be singular) and the midpoints between all of them."""
    n_out = c.shape[0]
    shift = d + 1e-9 * np.eye(n_out) if np.linalg.eigvalsh(d + d.T).min() <= 1e-12 else d
    lam = np.abs(np.linalg.eigvals(a))
    top = 20.0 * float(np.max(lam))
    low = 1e-4 * float(np.min(lam[lam > 0], initial=1.0))
    grid = [np.array([0.0]), np.geomspace(low, top, 600), hamiltonian_crossings(a, b, c, shift)]
    w = np.unique(np.concatenate(grid))
    return np.unique(np.concatenate([w, 0.5 * (w[1:] + w[:-1])]))


def _dof_groups(fit: RadiationStateSpace) -> list[list[int]]:
    """DOFs connected by fitted couplings (e.g. Surge-Heave-Pitch and Sway-Roll-Yaw of a symmetric ship)."""
    parent = list(range(6))

    def root(k):
        while parent[k] != k:
            k = parent[k]
        return k

    for p in fit.pairs:
        parent[root(p.i)] = root(p.j)
    groups: dict[int, list[int]] = {}
    for k in range(6):
        groups.setdefault(root(k), []).append(k)
    return list(groups.values())


#: corner frequencies of the high-pass passivity correction tried, as multiples of the highest data
#: frequency (:func:`enforce_passivity`); 0 stands for the constant damping alone
PASSIVITY_CORNERS = (0.0, 1.0, 2.0, 4.0, 8.0)


def enforce_passivity(fit: RadiationStateSpace, omega=None, *,
                      margin: float = PASSIVITY_FEEDTHROUGH,
                      corners=PASSIVITY_CORNERS) -> RadiationStateSpace:
    """A copy of ``fit`` that is passive at every frequency 0..inf, corrected where it is not.

    For each group of coupled DOFs (:func:`_dof_groups`), in the dof-scaled coordinates of
    :func:`dof_scaling` (``diag(d) K diag(d)``, diagonal entries of order one), the smallest eigenvalue
    ``lambda(w)`` of the Hermitian part is evaluated on the probe frequencies (0 .. 20 x the fastest
    pole, the Hamiltonian crossings, :func:`_probe_frequencies`). The correction added to the group is
    ``diag(delta_c + delta_h g(s)) diag(1/d^2)`` (per DOF of the group, :func:`_per_dof_correction`),
    ``g(s) = s / (s + a)``: a constant damping ``delta_c``
    and a high-pass damping whose real part ``w^2 / (w^2 + a^2)`` acts above the corner ``a`` (a damper
    in series with a mass: positive real, so passive by itself). The smallest correction is a linear
    programme: minimise the largest per-DOF change of ``K`` on the data grid,
    ``delta_c,k + delta_h,k |g(i w_max)|``, subject to the Hermitian part plus the damping being
    ``>= margin`` at every probe (cutting planes on its eigenvectors) and ``delta_c >= margin``; it is
    solved for each corner ``a`` of ``corners`` x
    ``w_max`` (``w_max`` the highest frequency of ``omega``, else the fastest fitted pole) and the
    cheapest kept. A violation above the data grid (the Series 60's sway-roll-yaw fit at 15.6 rad/s)
    is then removed by a damping that is small at the wave frequencies; one inside the grid (non-passive
    data) still needs the constant part.

    Realisation: ``D = (delta_c + delta_h) diag(1/d^2)`` (feedthrough) and one state per DOF,
    ``z' = -a z + xd_i``, ``mu_i += -delta_h a z / d_i^2``, kept as ``PairFit(correction=True)`` entries
    after the fitted ones; the fitted poles and residues are unchanged. ``passivity_cost`` is the
    largest objective (the change relative to the largest ``|K_ii|`` of the DOF). Should the final
    Hamiltonian test still find a violation (a dip the probes missed), ``delta_c`` is raised by it (at
    most three times).
    """
    if not fit.n_states:
        return fit
    s = dof_scaling(fit)
    lam_all = np.abs(np.linalg.eigvals(fit.A))
    w_top = float(np.max(omega)) if omega is not None else float(np.max(lam_all))
    delta_c = np.full(6, margin)
    extra, cost = [], 0.0
    for group in _dof_groups(fit):
        idx = np.array(group)
        if not any(p.i in group for p in fit.pairs):
            continue
        grid, herm = _group_hermitian(fit, idx, s)
        if np.all(np.linalg.eigvalsh(herm)[:, 0] >= margin):
            continue
        best = None  # (objective, cost, dc (per DOF of the group), dh, a)
        for factor in corners:
            a = factor * w_top
            sol = _per_dof_correction(grid, herm, margin, a, w_top)
            if sol is not None and (best is None or sol[0] < best[0]):
                best = (*sol, a)
        if best is None:  # no LP solution (should not happen: the constant alone is always feasible)
            shift = float(margin - np.linalg.eigvalsh(herm)[:, 0].min())
            best = (0.0, shift + margin, np.full(len(idx), shift + margin), np.zeros(len(idx)), 0.0)
        _, c_group, dc, dh, a = best
        delta_c[idx] = dc
        cost = max(cost, c_group)
        for k, i in enumerate(group):
            if dh[k] > 1e-12:
                extra.append(PairFit(i, i, np.array([[-a]]), np.array([[1.0]]),
                                     np.array([[-dh[k] * a / s[i] ** 2]]), 1, 0.0, np.array([-a + 0j]),
                                     correction=True))
                delta_c[i] += dh[k]  # the feedthrough of g(s) = 1 - a / (s + a)
    pairs = tuple(p for p in fit.pairs if not p.correction)

    def build(dc):
        a, b, c = _assemble(pairs + tuple(extra))
        return RadiationStateSpace(a, b, c, pairs + tuple(extra), fit.tol, fit.max_order, fit.passivity_data,
                                   fit.passivity_fit, D=np.diag(dc / s**2))

    out = build(delta_c)
    ok, worst, _ = passivity_check(out, scaling=s)
    for _ in range(3):  # the probes missed a dip (a narrow band): shift by what the check found
        if ok:
            break
        delta_c = delta_c + (margin - worst)
        cost = cost + (margin - worst)
        out = build(delta_c)
        ok, worst, _ = passivity_check(out, scaling=s)
    object.__setattr__(out, "passivity_cost", float(max(cost, margin)))
    object.__setattr__(out, "passivity_fit", float(worst))
    object.__setattr__(out, "passive", bool(ok))
    return out


def _group_hermitian(fit: RadiationStateSpace, idx: np.ndarray,
                     s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Probe frequencies and the dof-scaled Hermitian part (n_probe, g, g) of the fitted entries of the
    DOFs ``idx``."""
    rows = np.zeros(fit.n_states, dtype=bool)
    pos = 0
    for p in fit.pairs:
        if p.i in idx and not p.correction:
            rows[pos:pos + p.order] = True
        pos += p.order
    a = fit.A[np.ix_(rows, rows)]
    b = (fit.B[rows] * s[None, :])[:, idx]
    c = (fit.C[:, rows] * s[:, None])[idx]
    zero = np.zeros((len(idx), len(idx)))
    grid = _probe_frequencies(a, b, c, zero)
    h = np.einsum("in,wnj->wij", c, _resolvent_b(a, b, grid))
    return grid, 0.5 * (h + np.conj(np.swapaxes(h, 1, 2)))


def _per_dof_correction(grid, herm, margin, a, w_top, iterations: int = 12):
    """Cheapest per-DOF damping ``diag(dc_k + dh_k Re g(iw))`` (``g = s / (s + a)``, ``a = 0``: constant
    only) that makes ``herm + diag(...) >= margin`` at every probe: a linear programme in (dc, dh)
    minimising the largest per-DOF change on the data grid ``dc_k + dh_k |g(i w_top)|`` (plus 1 % of
    their sum), with the
    semi-definite constraint imposed by cutting planes (``v^H (H + diag) v >= margin`` for the
    eigenvectors ``v`` below the margin, added until none is left; the eigenvalue is concave in the
    damping, so each plane is valid). Returns ``(objective, largest per-DOF change, dc, dh)`` or None.

    Per DOF, not one damping for the whole group: a violation that is all surge (the surge damping of
    a ship is ~1 % of its peak at the lowest wave frequencies, so a 1 % fit error below the grid is a
    negative surge damping) is removed by surge damping alone instead of damping heave and pitch at
    their resonances as well.
    """
    from scipy.optimize import linprog

    n = herm.shape[1]
    if a > 0:
        gr = grid**2 / (grid**2 + a**2)
        gabs = w_top / np.hypot(w_top, a)
    else:
        gr, gabs = np.zeros_like(grid), 0.0
    g_on_grid = gabs if a > 0 else 1.0
    # variables (dc, dh, t): minimise the largest per-DOF change t (+ a small share of their sum, so
    # DOFs that need nothing get nothing), dc_k + dh_k |g(i w_top)| <= t
    cost = np.concatenate([np.full(n, 1e-2), np.full(n, 1e-2 * g_on_grid), [1.0]])
    bounds = [(margin, None)] * n + [(0.0, None if a > 0 else 0.0)] * n + [(0.0, None)]
    rows = [np.concatenate([np.eye(n)[k], g_on_grid * np.eye(n)[k], [-1.0]]) for k in range(n)]
    rhs = [0.0] * n

    def add_planes(h):
        e, v = np.linalg.eigh(h)
        for kw in np.nonzero(e[:, 0] < margin)[0]:
            for m in range(n):
                if e[kw, m] >= margin:
                    break
                vv = np.abs(v[kw, :, m]) ** 2
                # v^H H v + sum_k |v_k|^2 (dc_k + dh_k gr) >= margin
                rows.append(-np.concatenate([vv, vv * gr[kw], [0.0]]))
                rhs.append(-(margin - e[kw, m]))

    add_planes(herm)
    sol = None
    for _ in range(iterations):
        res = linprog(cost, A_ub=np.array(rows), b_ub=np.array(rhs), bounds=bounds, method="highs")
        if res.status != 0:
            return None
        sol = res.x
        dc, dh = sol[:n], sol[n:2 * n]
        shifted = herm + (dc[None, :] + dh[None, :] * gr[:, None])[:, :, None] * np.eye(n)[None]
        if np.linalg.eigvalsh(shifted)[:, 0].min() >= margin * (1 - 1e-6):
            break
        add_planes(shifted)
    if sol is None:
        return None
    dc, dh = sol[:n], sol[n:2 * n]
    return float(cost @ sol), float(np.max(dc + dh * g_on_grid)), dc, dh
