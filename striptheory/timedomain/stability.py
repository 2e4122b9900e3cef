"""System-level checks of the linear Cummins model before and during integration.

* :func:`cummins_state_matrix` assembles the first-order form of the whole linear system
  (body positions x, velocities xd, radiation states z)::

      d/dt [x, xd, z] = [[0, I, 0], [-M' C, -M' (B_inf + B_visc + D), -M' C_r], [0, B_r, A_r]] [x, xd, z]

  with ``M' = (M + A_inf)^-1`` and the radiation state space ``(A_r, B_r, C_r, D)``
  (:mod:`striptheory.timedomain.statespace`). :func:`check_stability` refuses a system with an
  eigenvalue in the right half plane (beyond round-off), naming the DOFs that carry it.
* :func:`motion_bound` gives the physical bound of the divergence guard of the integrator.
"""

from __future__ import annotations

import numpy as np

from striptheory.conventions import DOF_NAMES
from striptheory.errors import InputError

__all__ = ["SimulationDiverged", "SystemUnstable", "check_stability", "convolution_unstable_count",
           "cummins_state_matrix", "motion_bound", "unstable_modes"]

#: eigenvalues with a real part above this fraction of the largest |lambda| count as unstable (an
#: e-folding time of ~1e6 / |lambda|_max, beyond round-off of the double zero of an unrestrained mode)
STABILITY_TOLERANCE = 1e-6

#: rotations beyond this [rad] stop a run (a linear model at 90 deg of heel is meaningless)
ROTATION_BOUND = 0.5 * np.pi

#: translations beyond this many ship lengths stop a run
LENGTH_BOUND = 10.0


class SimulationDiverged(InputError):
    """The simulated state became non-finite or left the physical bound (nothing was written)."""


class SystemUnstable(InputError):
    """The linear Cummins system has unstable eigenvalues (refused before integrating).

    ``modes``: the :func:`unstable_modes` list ``[(eigenvalue, {dof: kinetic-energy share}), ...]``, so a
    caller can add advice for the DOFs concerned (e.g. heading keeping for a Sway-Yaw mode).
    """

    def __init__(self, message: str, modes=()):
        super().__init__(message)
        self.modes = list(modes)


def cummins_state_matrix(inertia, added_mass_inf, stiffness, damping, fit=None) -> np.ndarray:
    """The (12 + n_z) square matrix of the linear Cummins system (module docstring).

    ``damping`` (6, 6) is every linear damping outside the memory (B_inf + B_visc); ``fit`` is a
    :class:`~striptheory.timedomain.statespace.RadiationStateSpace` (its D is added) or None.
    """
    minv = np.linalg.inv(np.asarray(inertia, dtype=float) + np.asarray(added_mass_inf, dtype=float))
    nz = 0 if fit is None else fit.n_states
    d = np.zeros((6, 6)) if fit is None else fit.D
    big = np.zeros((12 + nz, 12 + nz))
    big[:6, 6:12] = np.eye(6)
    big[6:12, :6] = -minv @ np.asarray(stiffness, dtype=float)
    big[6:12, 6:12] = -minv @ (np.asarray(damping, dtype=float) + d)
    if nz:
        big[6:12, 12:] = -minv @ fit.C
        big[12:, 6:12] = fit.B
        big[12:, 12:] = fit.A
    return big


def unstable_modes(matrix: np.ndarray, mass: np.ndarray) -> list[tuple[complex, dict[str, float]]]:
    """Right-half-plane eigenvalues of ``matrix`` with the kinetic-energy share of each DOF, largest first.

    ``mass`` (6, 6) weights the velocity part of the eigenvector (``|conj(v_k) (M v)_k|``, normalised).
    """
    lam, vec = np.linalg.eig(matrix)
    scale = max(1.0, float(np.max(np.abs(lam)))) if lam.size else 1.0
    out = []
    for k in np.argsort(-lam.real):
        if lam[k].real <= STABILITY_TOLERANCE * scale:
            break
        if lam[k].imag < 0:  # one of a conjugate pair
            continue
        v = vec[6:12, k]
        if np.max(np.abs(v)) < 1e-12 * np.max(np.abs(vec[:, k])):
            v = vec[:6, k]
        share = np.abs(np.conj(v) * (mass @ v))
        share = share / share.sum() if share.sum() > 0 else share
        out.append((complex(lam[k]), {DOF_NAMES[i]: float(share[i]) for i in np.argsort(-share)
                                      if share[i] >= 0.05}))
    return out


#: an instability whose growth over the run, rate x duration, stays below this is warned, not refused
NEGLIGIBLE_GROWTH = 0.05


def check_stability(inertia, added_mass_inf, stiffness, damping, fit=None, *, what: str = "",
                    duration: float | None = None) -> np.ndarray:
    """Refuse (:class:`SystemUnstable`, an InputError) an unstable linear Cummins system; return its
    eigenvalues otherwise.

    The message names the growth rates and the DOFs sharing the kinetic energy of each unstable mode.
    With ``duration``, an instability that cannot grow by more than NEGLIGIBLE_GROWTH (5 %) within it
    (``rate x duration``) is only warned.
    """
    big = cummins_state_matrix(inertia, added_mass_inf, stiffness, damping, fit)
    mass = np.asarray(inertia, dtype=float) + np.asarray(added_mass_inf, dtype=float)
    bad = unstable_modes(big, mass)
    if bad and duration is not None and bad[0][0].real * float(duration) <= NEGLIGIBLE_GROWTH:
        import warnings

        lam = bad[0][0]
        src = f" {what}" if what else ""
        warnings.warn(f"the linear Cummins system{src} is weakly unstable (growth rate {lam.real:+.3g} 1/s, "
                      f"a factor {np.exp(lam.real * duration):.3g} over the {duration:g} s run, in "
                      f"{', '.join(bad[0][1])}): a longer run is refused", stacklevel=3)
        bad = []
    if bad:
        parts = []
        for lam, share in bad[:3]:
            dofs = ", ".join(f"{d} {100 * v:.0f} %" for d, v in share.items())
            osc = f" oscillating at {abs(lam.imag):.3g} rad/s" if abs(lam.imag) > 1e-9 else ""
            parts.append(f"growth rate {lam.real:+.3g} 1/s{osc} ({dofs})")
        src = f" {what}" if what else ""
        raise SystemUnstable(f"the linear Cummins system{src} is unstable, refused before integrating: "
                             + "; ".join(parts) + ". Check the restoring (negative GM?), the damping "
                             "(negative viscous or radiation damping) and the radiation model's passivity",
                             bad)
    return np.linalg.eigvals(big)


def motion_bound(inertia) -> np.ndarray:
    """Largest admissible |x| per DOF: LENGTH_BOUND ship lengths (m) for translations, ROTATION_BOUND
    for rotations; the length is estimated from the pitch radius of gyration (L ~ 4 k55), 100 m if the
    inertia gives none."""
    m = np.asarray(inertia, dtype=float)
    length = 4.0 * np.sqrt(m[4, 4] / m[0, 0]) if m[0, 0] > 0 and m[4, 4] > 0 else 100.0
    return np.array([LENGTH_BOUND * length] * 3 + [ROTATION_BOUND] * 3)


def _kernel_laplace_s(kernel, h, s_values, chunk=512):
    """``int_0^T K(t) exp(-s t) dt`` (trapezoid on the samples ``K(k h)``), (n_s, 6, 6)."""
    k = np.asarray(kernel, dtype=float)
    n = k.shape[0]
    wts = np.full(n, h)
    wts[0] = wts[-1] = 0.5 * h
    t = np.arange(n) * h
    flat = (k * wts[:, None, None]).reshape(n, -1)
    out = np.empty((len(s_values), flat.shape[1]), dtype=complex)
    for i in range(0, len(s_values), chunk):
        out[i:i + chunk] = np.exp(-np.outer(s_values[i:i + chunk], t)) @ flat
    return out.reshape(len(s_values), 6, 6)


def shifted_triangular_solve(tri, rhs, s) -> np.ndarray:
    """``X_k = (s_k I - T)^-1 R`` for every shift ``s_k``, ``T`` (n, n) upper triangular, ``R`` (n, m):
    (n_s, n, m), by one back substitution vectorised over the shifts (O(n^2 m) per shift, against
    O(n^3) for a fresh solve)."""
    t = np.asarray(tri)
    r = np.asarray(rhs)
    s = np.asarray(s)
    n = t.shape[0]
    x = np.zeros((s.size, n, r.shape[1]), dtype=complex)
    for i in range(n - 1, -1, -1):
        acc = r[i][None, :] + np.einsum("j,wjm->wm", t[i, i + 1:], x[:, i + 1:, :])
        x[:, i, :] = acc / (s - t[i, i])[:, None]
    return x


def convolution_unstable_count(inertia, added_mass_inf, stiffness, damping, kernel, h, memory=None, *,
                               omega_max: float | None = None, n_omega: int = 3000) -> tuple[int, float]:
    """Number of closed-loop roots with ``Re s > sigma0`` of the Cummins model **with the convolution
    itself** (not a state-space stand-in), by the argument principle.

    ``Z(s) = s^2 (M + A_inf) + s (B + K^(s) + G(s)) + C``, ``K^(s) = int_0^T K(t) e^{-st} dt`` from the
    samples of the kernel the integrator uses (step ``h``, trapezoid; an entire function, so Z has no
    poles to the right of the line), ``G(s) = C_r (s - A_r)^-1 B_r`` an optional stable state-space
    part (``memory`` = (A, B, C), e.g. the forward-speed terms next to the convolution). On the line
    ``s = sigma0 + i w`` (``sigma0 = STABILITY_TOLERANCE x omega_max``, the tolerance of
    :func:`check_stability`; the double roots of the unrestrained modes at s = 0 lie to its left) det Z
    is real at w = 0 and ``~ s^12 det(M + A_inf)`` at large |s|, so the number of roots to its right is
    ``6 - Delta_arg det Z(sigma0 + i w)|_0^inf / pi``. The phase is followed on a log grid refined
    wherever it jumps by more than 0.3 rad, and closed to the asymptote beyond ``omega_max`` (default
    50 x the largest natural frequency, at least 50 rad/s).

    Returns ``(count, residual)``: the rounded count and its distance from an integer (a large residual
    means the sweep was not resolved).
    """
    mt = np.asarray(inertia, dtype=float) + np.asarray(added_mass_inf, dtype=float)
    c = np.asarray(stiffness, dtype=float)
    b = np.asarray(damping, dtype=float)
    lam = np.abs(np.linalg.eigvals(np.linalg.solve(mt, c)))
    wn = float(np.sqrt(lam.max())) if lam.max() > 0 else 1.0
    top = omega_max or max(50.0, 50.0 * wn)
    sigma0 = STABILITY_TOLERANCE * top
    if memory is not None:
        a_r, b_r, c_r = (np.asarray(m, dtype=float) for m in memory)
        lam_r, v = np.linalg.eig(a_r)
        # a defective (or nearly) A_r, e.g. controller sections sharing a pole: no eigenvector basis,
        # G(s) through the complex Schur form instead (unitary, so always well conditioned)
        modal = bool(np.linalg.cond(v) < 1e10)
        if modal:
            vb = np.linalg.solve(v, b_r)
            cv = c_r @ v
        else:
            import scipy.linalg  # (only for a defective A_r: not at import)

            tri, q = scipy.linalg.schur(a_r.astype(complex), output="complex")
            qb = q.conj().T @ b_r
            cq = c_r @ q

    def phase(w):
        s = sigma0 + 1j * w
        z = (s[:, None, None] ** 2 * mt[None] + s[:, None, None] * (b[None] + _kernel_laplace_s(kernel, h, s))
             + c[None])
        if memory is not None:
            if modal:
                g = np.einsum("ik,wk,kj->wij", cv, 1.0 / (s[:, None] - lam_r[None]), vb)
            else:
                g = np.einsum("ik,wkj->wij", cq, shifted_triangular_solve(tri, qb, s))
            z = z + s[:, None, None] * g
        return np.angle(np.linalg.slogdet(z)[0])

    w = np.concatenate([[0.0], np.geomspace(1e-2 * sigma0, top, n_omega)])
    ph = phase(w)
    for _ in range(8):
        jump = np.abs(np.angle(np.exp(1j * np.diff(ph))))
        bad = np.nonzero(jump > 0.3)[0]
        if not len(bad):
            break
        new = np.concatenate([np.linspace(w[k], w[k + 1], 12)[1:-1] for k in bad[:2000]])
        w = np.concatenate([w, new])
        order = np.argsort(w)
        w = w[order]
        ph = np.concatenate([ph, phase(new)])[order]
    total = float(np.sum(np.angle(np.exp(1j * np.diff(ph)))))
    s_top = sigma0 + 1j * w[-1]
    asym = 12 * np.angle(s_top) + np.angle(np.linalg.det(mt) + 0j)
    total += float(np.angle(np.exp(1j * (asym - ph[-1]))))
    count = 6.0 - total / np.pi
    return int(round(count)), float(abs(count - round(count)))
