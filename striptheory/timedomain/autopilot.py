"""Slow position and heading keeping with a wave filter (an autopilot), as linear states of the system.

A ship at speed in strip theory has no rudder, no lift and no resistance: the bare hull is directionally
unstable (the Munk yaw moment ``-U^2 A22_inf`` of the speed terms, a Sway-Yaw root of +0.2 1/s on the
Series 60 at Fn 0.2) and surge has neither restoring nor low-frequency damping. Real ships hold heading
with an autopilot that does not react to the first-order wave motion: its measurement goes through a
*wave filter* (Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion Control, ch. 11-12:
low-pass / notch filtering and observers). Here, per kept DOF k (Yaw: heading; Sway, Surge: slow
position keeping, a track or speed governor):

    q_k = int xd_k                               (the measured angle / position, a state)
    H(s) = w_f^n / B_n(s / w_f)                  (Butterworth low-pass of order n, the wave filter)
    F_k = -(k_p + k_d s) H(s) q_k                (PD on the filtered signal, as a force/moment)

realised as a cascade (states ``q``, the low-pass in controllable form, then two states per notch
section), driven by the velocity like the radiation memory (``mu = C z`` is subtracted from the force),
so the integrator and the eigenvalue check see the controller and the filter as states of the linear
system.

Regular waves (a few distinct encounter frequencies, :func:`exact_notch_frequencies`): one notch of
depth 0 per distinct ``|w_e|``, ``N_k(s) = (s^2 + w_k^2) / (s^2 + 2 z w_k s + w_k^2)``, so that the
controller's transfer is exactly zero at every component's frequency (no rudder action at the wave
frequency, what an adaptive wave-filter autopilot aims at) and the steady wave-frequency response is
the bare hull's. Irregular seas keep one partial notch at the centre of the encounter band. The speed
governor (:func:`speed_keeping`) gets exact notches in regular waves too, at the encounter frequencies
between SPEED_NOTCH_LOWEST and SPEED_NOTCH_HIGHEST times its w_n (width SPEED_NOTCH_WIDTH).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

__all__ = ["KeepingTerm", "bare_hull_response", "butterworth_denominator", "cascade_statespace",
           "design_heading_keeping", "encounter_band", "exact_notch_frequencies", "filter_sections",
           "heading_candidates", "speed_keeping", "transfer_matrix", "wave_frequency_effect"]


def butterworth_denominator(order: int) -> np.ndarray:
    """Coefficients ``[1, a_1, ..., a_n]`` (highest power first) of the normalised Butterworth
    polynomial ``B_n(p)`` (poles ``exp(i pi (2k + n - 1) / 2n)``, k = 1..n)."""
    n = int(order)
    if n < 1:
        raise ValueError(f"filter order must be >= 1, got {order}")
    k = np.arange(1, n + 1)
    poles = np.exp(1j * np.pi * (2 * k + n - 1) / (2 * n))
    return np.real(np.poly(poles))


def filter_sections(omega_f: float, order: int, notches=(), notch_depth: float = 0.1,
                    notch_width: float = 0.5):
    """The wave filter as a list of ``(num, den)`` sections (highest power first): the Butterworth
    low-pass of order n at ``omega_f`` (unit gain at 0), then one notch
    ``(s^2 + 2 d z w0 s + w0^2) / (s^2 + 2 z w0 s + w0^2)`` per frequency ``w0`` in ``notches``
    (``d = notch_depth``, 0 for an exact zero at ``w0``; ``z = notch_width``). Kept apart (not
    multiplied out), a filter with many notches stays well conditioned."""
    wf = float(omega_f)
    den = butterworth_denominator(order) * wf ** np.arange(int(order) + 1)
    out = [(np.array([den[-1]]), den)]
    z, d = float(notch_width), float(notch_depth)
    for w0 in notches:
        w0 = float(w0)
        out.append((np.array([1.0, 2 * d * z * w0, w0**2]), np.array([1.0, 2 * z * w0, w0**2])))
    return out


def sections_response(sections, s) -> np.ndarray:
    """``H(s)``, the product of the sections' responses at ``s``."""
    s = np.asarray(s, dtype=complex)
    out = np.ones_like(s)
    for num, den in sections:
        out = out * np.polyval(num, s) / np.polyval(den, s)
    return out


def cascade_statespace(dof: int, k_p: float, k_d: float, sections):
    """(A, B, C) of ``F_dof = -(k_p + k_d s) H(s) q_dof``, ``q_dof = int xd_dof``, ``H`` the
    :func:`filter_sections` (a low-pass of order >= 2 first, then biproper second-order notches) realised
    in cascade: ``q``; the low-pass in controllable form (``den(s) v = q``, output ``g (k_p v + k_d v')``,
    ``g`` its numerator); per notch two states ``p`` with ``p'' + 2 z w0 p' + w0^2 p = y_in`` and
    ``y_out = y_in + (b_1 - a_1) p'`` (``b_1, a_1`` the s coefficients of its numerator and denominator;
    the notch is 1 + (b_1 - a_1) s / den). Driven by the velocity (``z' = A z + B xd``, ``mu = C z``)."""
    (g, lp), notches = sections[0], sections[1:]
    lp = np.asarray(lp, dtype=float)
    g = float(np.asarray(g, dtype=float)[-1]) / lp[0]
    lp = lp / lp[0]
    n = len(lp) - 1
    if n < 2:
        raise ValueError("the keeping term needs a low-pass of order >= 2")
    m = 1 + n + 2 * len(notches)
    a = np.zeros((m, m))
    b = np.zeros((m, 6))
    b[0, dof] = 1.0                      # q' = xd_dof
    for j in range(1, n):                # w_j = v^(j-1)
        a[j, j + 1] = 1.0
    a[n, 0] = 1.0
    a[n, 1:n + 1] = -lp[::-1][:n]
    out = np.zeros(m)                    # the signal so far as a row on the state
    out[1], out[2] = g * float(k_p), g * float(k_d)
    i = n + 1
    for num, den in notches:
        num = np.asarray(num, dtype=float) / float(den[0])
        den = np.asarray(den, dtype=float) / float(den[0])
        if (len(num) != 3 or len(den) != 3 or abs(num[0] - 1.0) > 1e-12
                or abs(num[2] - den[2]) > 1e-12 * den[2]):
            raise ValueError("a notch section is (s^2 + b1 s + w0^2) / (s^2 + a1 s + w0^2)")
        a[i, i + 1] = 1.0
        a[i + 1, i] = -den[2]
        a[i + 1, i + 1] = -den[1]
        a[i + 1, :] += out               # driven by the previous section's output
        out = out.copy()
        out[i + 1] += num[1] - den[1]
        i += 2
    c = np.zeros((6, m))
    c[dof] = out
    return a, b, c


# --- automatic design (heading keeping with a wave filter; docs/timedomain.md "Autopilot") -------------

#: closed-loop heading bandwidth omega_n tried, as multiples of the bare hull's directional growth rate
AUTOPILOT_BANDWIDTH = (0.2, 0.35, 0.5, 0.75, 1.0, 1.5)
#: low-pass corner omega_f tried, as multiples of omega_n
AUTOPILOT_CORNER = (2.0, 4.0, 8.0)
#: Butterworth orders tried
AUTOPILOT_ORDERS = (2,)
#: notch (centred on the waves' encounter band) widths tried; None: no notch
AUTOPILOT_NOTCH_WIDTHS = (None, 1.0)
#: gain of the notch at its centre
AUTOPILOT_NOTCH_DEPTH = 0.05
#: damping ratios (on the sway mass and omega_n) of the filtered sway damping tried
AUTOPILOT_SWAY_DAMPING = (0.0, 0.3, 1.0)
#: damping ratios of the heading loop tried (a larger one: more phase lead against the filter's lag)
AUTOPILOT_DAMPING = (0.7, 2.0, 4.0)

#: regular waves: at most this many distinct encounter frequencies |w_e| get one exact notch each (more:
#: the band design above); frequencies within NOTCH_MERGE (relative) are one notch
MAX_NOTCHES = 16
NOTCH_MERGE = 1e-6
#: no exact notch below this multiple of the bare hull's directional growth rate sigma
EXACT_NOTCH_LOWEST = 0.5
#: pole damping ratios of the exact (depth 0) notches tried, widest (fastest settling) first
EXACT_NOTCH_WIDTHS = (0.2, 0.1, 0.05, 0.02)
#: at most this many (best-ranked) stable gain sets are compared for the exact notches (the one whose
#: slowest controller mode decays fastest is used)
EXACT_NOTCH_DESIGNS = 4
#: at most this many gain sets are tried for the exact notches
EXACT_NOTCH_GAIN_TRIES = 24

#: speed keeping (a propeller governor with integral action = PD on the filtered surge position):
#: natural period [s], damping ratio and low-pass corner (x omega_n), order
SPEED_KEEPING_PERIOD = 300.0
SPEED_KEEPING_DAMPING = 0.7
SPEED_KEEPING_CORNER = 4.0
SPEED_KEEPING_ORDER = 2
#: regular waves: exact notches (depth 0) in the governor's filter at the components' encounter
#: frequencies above this multiple of its w_n (and below SPEED_NOTCH_HIGHEST), pole damping ratio
#: SPEED_NOTCH_WIDTH (the governor then does not act at the wave frequencies: the steady response there
#: is the hull's with dR/dU)
SPEED_NOTCH_LOWEST = 3.0
SPEED_NOTCH_WIDTH = 0.2
#: ... and below this multiple of w_n: above it the plain governor's force is below 1e-3 of the surge
#: inertia force (``k_d |H| / (m w) ~ 2 zeta (corner / w)^2 w_n / w``, 8e-4 at 30 w_n), and no notch
#: states are added for it (head seas: none)
SPEED_NOTCH_HIGHEST = 30.0


@dataclass(frozen=True)
class KeepingTerm:
    """One kept DOF: ``F_dof = -(k_p + k_d s) H(s) q_dof`` (module docstring); ``H`` the Butterworth
    low-pass of ``order`` at ``omega_f`` times one notch per frequency of ``notches`` (pole damping ratio
    ``notch_width``, gain ``notch_depth`` at the notch, 0: an exact zero)."""

    dof: int
    k_p: float
    k_d: float
    omega_f: float
    order: int
    notches: tuple = ()
    notch_width: float = 0.5
    notch_depth: float = AUTOPILOT_NOTCH_DEPTH

    def __post_init__(self):
        # hashable whatever the caller gave (the design's spectrum memo keys on the terms)
        object.__setattr__(self, "notches", tuple(float(w) for w in np.atleast_1d(self.notches)))

    @property
    def notch(self) -> float | None:
        """The (first) notch frequency, None without notch."""
        return float(self.notches[0]) if self.notches else None

    @property
    def sections(self):
        return filter_sections(self.omega_f, self.order, self.notches, self.notch_depth, self.notch_width)

    @property
    def filter(self):
        """``(num, den)`` of the whole filter (expanded: use :attr:`sections` for many notches)."""
        num, den = np.array([1.0]), np.array([1.0])
        for n_, d_ in self.sections:
            num, den = np.polymul(num, n_), np.polymul(den, d_)
        return num, den

    def statespace(self):
        return cascade_statespace(self.dof, self.k_p, self.k_d, self.sections)

    def transfer(self, s):
        """Force per unit velocity (``F = -G(s) xd``) at ``s``."""
        s = np.asarray(s, dtype=complex)
        return (self.k_p + self.k_d * s) * sections_response(self.sections, s) / s

    def describe(self) -> str:
        if len(self.notches) == 1:
            notch = (f", notch {self.notches[0]:.3g} rad/s (width {self.notch_width:g}, "
                     f"depth {self.notch_depth:g})")
        elif self.notches:
            notch = (f", {len(self.notches)} exact notches at " + " ".join(f"{w:.4g}" for w in self.notches)
                     + f" rad/s (width {self.notch_width:g}, depth {self.notch_depth:g})")
        else:
            notch = ""
        return (f"k_p {self.k_p:.4g}, k_d {self.k_d:.4g}, low-pass order {self.order} at "
                f"{self.omega_f:.3g} rad/s{notch}")


def transfer_matrix(terms, s) -> np.ndarray:
    """(n_s, 6, 6) force per unit velocity of a list of :class:`KeepingTerm`."""
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    out = np.zeros((len(s), 6, 6), dtype=complex)
    for t in terms:
        out[:, t.dof, t.dof] += t.transfer(s)
    return out


def speed_keeping(surge_mass: float, period: float = SPEED_KEEPING_PERIOD, model=None,
                  waves=None) -> KeepingTerm:
    """The slow speed keeping on surge: ``k_p = m w_n^2``, ``k_d = 2 zeta m w_n``, ``w_n = 2 pi / period``,
    low-pass of order SPEED_KEEPING_ORDER at SPEED_KEEPING_CORNER w_n (``m = (M + A_inf)_11``).

    With ``model`` and ``waves`` of a few distinct encounter frequencies (regular waves,
    :func:`exact_notch_frequencies`), the filter has one exact notch (depth 0, pole damping ratio
    SPEED_NOTCH_WIDTH) per ``|w_e|`` between SPEED_NOTCH_LOWEST and SPEED_NOTCH_HIGHEST ``w_n``: the
    governor's force is then zero at those frequencies, as a governor fed by a wave-filtered speed log
    would be."""
    wn = 2 * np.pi / float(period)
    m = float(surge_mass)
    notches = ()
    if model is not None and waves is not None:
        notches = exact_notch_frequencies(model, waves, lowest=SPEED_NOTCH_LOWEST * wn,
                                          highest=SPEED_NOTCH_HIGHEST * wn) or ()
    return KeepingTerm(0, m * wn**2, 2 * SPEED_KEEPING_DAMPING * m * wn, SPEED_KEEPING_CORNER * wn,
                       SPEED_KEEPING_ORDER, notches, SPEED_NOTCH_WIDTH, 0.0)


def heading_candidates(sigma: float, yaw_inertia: float, yaw_stiffness: float, sway_mass: float,
                       band: tuple[float, float] | None):
    """Candidate (heading, sway) keeping pairs for a bare hull whose directional mode grows at
    ``sigma`` [1/s]: every combination of AUTOPILOT_BANDWIDTH (w_n / sigma), AUTOPILOT_CORNER
    (w_f / w_n), AUTOPILOT_ORDERS, AUTOPILOT_NOTCH_WIDTHS (notch at the geometric centre of ``band``)
    and AUTOPILOT_SWAY_DAMPING. Yaw: ``k_p = max(0, -C66) + I w_n^2`` (the static Munk moment
    cancelled below the corner), ``k_d = 2 zeta I w_n``; sway: ``k_d = 2 zeta_s m w_n`` on the filtered
    sway velocity (no position term)."""
    out = []
    centre = float(np.sqrt(band[0] * band[1])) if band is not None and band[0] > 0 else None
    grid = itertools.product(AUTOPILOT_BANDWIDTH, AUTOPILOT_CORNER, AUTOPILOT_ORDERS, AUTOPILOT_NOTCH_WIDTHS,
                             AUTOPILOT_SWAY_DAMPING, AUTOPILOT_DAMPING)
    for fn_, fc, order, width, zs, zeta in grid:
        if width is not None and centre is None:
            continue
        wn = fn_ * float(sigma)
        wf = fc * wn
        notch = () if width is None else (centre,)
        yaw = KeepingTerm(5, max(0.0, -float(yaw_stiffness)) + yaw_inertia * wn**2,
                          2 * zeta * yaw_inertia * wn, wf, order, notch, width or 0.5)
        terms = [yaw]
        if zs > 0:
            terms.append(KeepingTerm(1, 0.0, 2 * zs * sway_mass * wn, wf, order, notch, width or 0.5))
        out.append(terms)
    return out


#: DOFs whose wave-frequency response the heading keeping may change (judged by :func:`wave_frequency_effect`)
JUDGED_DOFS = (1, 3, 5)


def bare_hull_response(model, waves, viscous_damping=None):
    """Frequency-domain response of the bare hull to each wave component: ``(s, Z, X)``.

    ``Z = -w_e^2 (M + A(w_e)) - i w_e (B(w_e) + B_visc) + C`` from the model's own (speed) radiation
    coefficients interpolated at ``|w_e|`` and its hydrostatic restoring, ``X = Z^-1 zeta F``
    (``zeta F`` conjugated for a negative encounter frequency), ``s = -i |w_e|``. Components with
    ``|w_e|`` below 1e-6 rad/s are left out.
    """
    we = np.asarray(model.encounter_frequency(waves.omega, waves.direction), dtype=float)
    keep = np.abs(we) > 1e-6
    wa = np.abs(we[keep])
    w = model.radiation_omega
    flat_a = model.radiation_added_mass.reshape(len(w), 36)
    flat_b = model.radiation_damping.reshape(len(w), 36)
    a = np.stack([np.interp(wa, w, flat_a[:, k]) for k in range(36)], axis=-1).reshape(-1, 6, 6)
    b = np.stack([np.interp(wa, w, flat_b[:, k]) for k in range(36)], axis=-1).reshape(-1, 6, 6)
    bv = np.zeros((6, 6)) if viscous_damping is None else np.asarray(viscous_damping, dtype=float)
    z = (-wa[:, None, None] ** 2 * (model.inertia[None] + a) - 1j * wa[:, None, None] * (b + bv[None])
         + model.stiffness[None])
    f = model.excitation_at(waves.omega[keep], waves.direction[keep]) * waves.complex_amplitude[keep, None]
    f = np.where((we[keep] < 0)[:, None], np.conj(f), f)
    x = np.linalg.solve(z, f[..., None])[..., 0]
    return -1j * wa, z, x


def wave_frequency_effect(response, terms) -> np.ndarray:
    """Relative change of the wave-frequency response per DOF that the keeping ``terms`` cause:
    ``sqrt(sum_k |X'_k - X_k|^2 / sum_k |X_k|^2)`` over the components k, ``X'`` the solution of
    ``(Z + s G(s)) X' = zeta F`` (G: :func:`transfer_matrix`); (6,), 0 for a DOF the waves do not move."""
    s, z, x = response
    if not len(s):
        return np.zeros(6)
    zc = z + s[:, None, None] * transfer_matrix(terms, s)
    f = np.einsum("kij,kj->ki", z, x)
    xc = np.linalg.solve(zc, f[..., None])[..., 0]
    num = np.sum(np.abs(xc - x) ** 2, axis=0)
    den = np.sum(np.abs(x) ** 2, axis=0)
    return np.sqrt(np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0))


def encounter_band(model, waves) -> tuple[float, float] | None:
    """The 5 % and 95 % energy points of the waves' ``|w_e|`` (None without energy)."""
    we = np.abs(np.asarray(model.encounter_frequency(waves.omega, waves.direction), dtype=float))
    e = np.asarray(waves.amplitude, dtype=float) ** 2
    ok = we > 1e-6
    if not np.any(ok) or e[ok].sum() <= 0:
        return None
    order = np.argsort(we[ok])
    w, cum = we[ok][order], np.cumsum(e[ok][order]) / e[ok].sum()
    return float(w[min(np.searchsorted(cum, 0.05), len(w) - 1)]), float(w[min(np.searchsorted(cum, 0.95),
                                                                               len(w) - 1)])


def exact_notch_frequencies(model, waves, lowest: float = 0.0, max_notches: int = MAX_NOTCHES,
                            merge: float = NOTCH_MERGE, highest: float = np.inf):
    """The distinct encounter frequencies ``|w_e|`` [rad/s] (ascending) of the waves' components with
    energy, those within ``merge`` (relative) of each other taken as one (their mean); None when there
    are more than ``max_notches`` (an irregular sea: the band design; counted before ``highest``) or
    none between ``lowest`` (and 1e-6 rad/s) and ``highest``. Components below ``lowest`` get no notch
    (the loop acts there: a notch inside its bandwidth would undo the heading keeping), nor those above
    ``highest``."""
    we = np.abs(np.asarray(model.encounter_frequency(waves.omega, waves.direction), dtype=float))
    we = np.sort(we[(we > max(1e-6, float(lowest))) & (np.asarray(waves.amplitude, dtype=float) > 0)])
    groups: list[list[float]] = []
    for w in we:
        if groups and w - groups[-1][0] <= merge * w:
            groups[-1].append(float(w))
        else:
            groups.append([float(w)])
    if not groups or len(groups) > max_notches:
        return None
    means = (float(np.mean(g)) for g in groups)
    return tuple(m for m in means if m <= highest) or None


#: at most this many state-space-stable candidates are put to ``accept`` (the convolution's own check)
MAX_ACCEPT_TRIES = 6
#: ... and up to this many for the exact notches while none has been accepted (before falling back to the
#: band design, which acts at the wave frequencies: the convolution model can refuse several
#: exact-notch gain sets the state space accepts, by one to four roots)
MAX_ACCEPT_TRIES_NONE_FOUND = 16


def _with_exact_notches(terms, notches, width):
    return [KeepingTerm(t.dof, t.k_p, t.k_d, t.omega_f, t.order, tuple(notches), float(width), 0.0)
            for t in terms]


def design_heading_keeping(model, waves, sigma, yaw_stiffness, added_mass_inf, growth, viscous_damping=None,
                           accept=None, decay=None):
    """The heading (and sway) keeping for a bare hull whose directional mode grows at ``sigma``.

    Rule: among :func:`heading_candidates` (gains from ``sigma``, the filter from the waves' encounter
    band), ranked by their :func:`wave_frequency_effect` (largest over Sway, Roll, Yaw) on these waves:

    * regular waves (:func:`exact_notch_frequencies` not None, components with ``|w_e|`` above
      EXACT_NOTCH_LOWEST ``sigma``): the gains of the stable candidates, in
      rank order (at most EXACT_NOTCH_GAIN_TRIES), with their filter's notch replaced by one exact
      notch (depth 0) per encounter frequency in the yaw and sway filters: a gain set is kept when it is
      stable with the narrowest of EXACT_NOTCH_WIDTHS, with the widest stable width (the fastest
      settling); of the first EXACT_NOTCH_DESIGNS kept, the one whose slowest controller mode decays
      fastest (``decay(terms)`` [1/s]; without ``decay`` the first);
    * otherwise (or when no exact-notch design is stable) the least-effect candidate with the band notch.

    Stable: ``growth(terms) <= 0`` (the eigenvalues of the whole linear system with the controller and
    filter states) and, with ``accept``, ``accept(terms)`` (the convolution model's own root count; at
    most MAX_ACCEPT_TRIES stable designs are put to it per kind, up to MAX_ACCEPT_TRIES_NONE_FOUND
    exact-notch designs while none has passed). Returns ``(terms, effect, n_tried)``
    or ``(None, None, n_tried)`` when no candidate is stable.
    """
    mass = np.asarray(model.inertia, dtype=float) + np.asarray(added_mass_inf, dtype=float)
    band = encounter_band(model, waves)
    cands = heading_candidates(sigma, float(mass[5, 5]), float(yaw_stiffness), float(mass[1, 1]), band)
    response = bare_hull_response(model, waves, viscous_damping)
    scored = sorted(((float(np.max(wave_frequency_effect(response, t)[list(JUDGED_DOFS)])), i)
                     for i, t in enumerate(cands)))
    tried = 0
    notches = exact_notch_frequencies(model, waves, lowest=EXACT_NOTCH_LOWEST * float(sigma))
    if notches is not None:
        found, asked, seen, gains = [], 0, set(), 0
        narrow = min(EXACT_NOTCH_WIDTHS)
        for _, i in scored:  # in rank order, the gains that hold the hull with their own filter
            key = tuple((t.dof, t.k_p, t.k_d, t.omega_f, t.order) for t in cands[i])
            if key in seen:
                continue
            tried += 1
            if growth(cands[i]) > 0.0:
                continue
            seen.add(key)
            gains += 1
            if gains > EXACT_NOTCH_GAIN_TRIES:
                break
            tried += 1
            if growth(_with_exact_notches(cands[i], notches, narrow)) > 0.0:
                continue  # not even the narrowest notches leave these gains stable
            for width in sorted(EXACT_NOTCH_WIDTHS, reverse=True):  # the widest stable: fastest settling
                terms = _with_exact_notches(cands[i], notches, width)
                if width != narrow:
                    tried += 1
                    if growth(terms) > 0.0:
                        continue
                break
            if accept is not None:
                if asked >= (MAX_ACCEPT_TRIES if found else MAX_ACCEPT_TRIES_NONE_FOUND):
                    break
                asked += 1
                if not accept(terms):
                    continue
            found.append(terms)
            if len(found) >= (EXACT_NOTCH_DESIGNS if decay is not None else 1):
                break
        if found:
            best = max(found, key=decay) if decay is not None else found[0]
            eff = float(np.max(wave_frequency_effect(response, best)[list(JUDGED_DOFS)]))
            return best, eff, tried
    asked = 0
    for n, (eff, i) in enumerate(scored, 1):
        if growth(cands[i]) <= 0.0:
            if accept is None or accept(cands[i]):
                return cands[i], eff, tried + n
            asked += 1
            if asked >= MAX_ACCEPT_TRIES:
                break
    return None, None, tried + len(scored)
