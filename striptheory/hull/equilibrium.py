"""Free-floating equilibrium: the draught and trim at which a hull carries a given mass and LCG."""

from __future__ import annotations

import numpy as np

from striptheory.errors import ConvergenceError, InputError


def solve_equilibrium(hull, mass: float, lcg: float, rho: float | None = None, vcg: float | None = None,
                      tol: float = 1e-10) -> tuple[float, float]:
    """Draught [m, midship] and trim [m, AP minus FP] at which ``hull`` floats freely.

    Solves ``rho V(T, t) = mass`` and ``LCB(T, t) = lcg`` (or, with ``vcg`` given, that G lies on the
    normal to the trimmed waterplane through B: ``x_G - x_B = (z_G - z_B) t / Lpp``) with
    Newton's method with the Jacobian of the waterplane (dV/dT = Awp, dV/dt = Awp (1/2 - LCF/Lpp), and
    the matching moments about the AP; exact but for the small change of KB in the ``vcg`` condition)
    and a step control (:func:`_newton`: the step halved until the residual decreases, and a trial
    position off the hull counts as no decrease), from the draught the waterplane gives for the mass on
    even keel. The same floating position as :func:`scipy.optimize.root` ("hybr"): tested to 1e-9 m,
    measured within 4e-14 m (tests/test_hull_equilibrium.py), without importing ``scipy.optimize``
    (~0.2 s of a small ``rao`` process, docs/startup.md).

    Raises :class:`InputError` for a non-positive mass or non-finite LCG/VCG, and
    :class:`ConvergenceError` if no floating position is found (for example a mass larger than the
    hull can carry).
    """
    rho = hull.rho if rho is None else float(rho)
    try:
        mass = float(mass)
        lcg = float(lcg)
        vcg = None if vcg is None else float(vcg)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{hull.origin}: mass, LCG and VCG must be numbers ({exc})") from None
    if not (np.isfinite(mass) and mass > 0):
        raise InputError(f"{hull.origin}: mass must be positive, got {mass:g} kg")
    if not np.isfinite(lcg):
        raise InputError(f"{hull.origin}: LCG must be finite, got {lcg:g} m")
    if vcg is not None and not np.isfinite(vcg):
        raise InputError(f"{hull.origin}: VCG must be finite, got {vcg:g} m")
    if not (np.isfinite(rho) and rho > 0):
        raise InputError(f"{hull.origin}: rho must be positive, got {rho:g} kg/m^3")
    L = hull.lpp
    v_target = mass / rho
    design = hull.hydrostatics(rho=rho, wetted_surface=False)
    t0 = hull.design_draught + (v_target - design.volume) / design.waterplane_area
    t0 = float(np.clip(t0, 0.05 * hull.design_draught, 0.95 * hull.depth))
    scale_v = v_target
    scale_m = v_target * L

    def residual(p):
        draught, trim = p
        try:
            h = hull.hydrostatics(draught, trim, rho, wetted_surface=False)
        except InputError as exc:
            raise _OffHull(
                f"{hull.origin}: no floating position for mass {mass:g} kg, LCG {lcg:g} m "
                f"(iteration left the hull at draught {draught:g} m, trim {trim:g} m: {exc})"
            ) from None
        x_eff = lcg
        dx_eff = 0.0
        if vcg is not None:
            x_eff = lcg - trim / L * (vcg - h.kb)
            dx_eff = -(vcg - h.kb) / L
        f = np.array([(h.volume - v_target) / scale_v, (h.volume * (h.lcb - x_eff)) / scale_m])
        awp, lcf = h.waterplane_area, h.lcf
        dv_dt = awp
        dv_dtrim = awp * (0.5 - lcf / L)
        dm_dt = awp * lcf
        dm_dtrim = 0.5 * awp * lcf - (h.il + awp * lcf**2) / L
        jac = np.array([
            [dv_dt / scale_v, dv_dtrim / scale_v],
            [(dm_dt - x_eff * dv_dt) / scale_m, (dm_dtrim - x_eff * dv_dtrim - h.volume * dx_eff) / scale_m],
        ])
        return f, jac

    try:
        x, f, message = _newton(residual, np.array([t0, 0.0]), tol)
    except _OffHull as exc:  # the starting point itself, or every trial step, left the hull
        raise ConvergenceError(str(exc)) from None
    if not np.all(np.isfinite(f)) or np.max(np.abs(f)) > 1e-7:  # the residual decides
        raise ConvergenceError(
            f"{hull.origin}: equilibrium did not converge for mass {mass:g} kg, LCG {lcg:g} m "
            f"({message}; residual {np.max(np.abs(f)):.2e})"
        )
    return float(x[0]), float(x[1])


class _OffHull(ConvergenceError):
    """A trial position at which the hull's hydrostatics are not defined (left the hull)."""


def _newton(residual, x0: np.ndarray, tol: float, max_iter: int = 60, min_factor: float = 2.0**-30):
    """Newton's method for ``residual(x) -> (f, J)`` from ``x0`` with a step control: each Newton step
    ``-J^-1 f`` is halved (down to ``min_factor``) until ``max |f|`` decreases, a trial point where
    ``residual`` raises :class:`_OffHull` counting as no decrease. Stops after a full (undamped) step no
    larger than ``tol (|x| + tol)`` (max norms), or when the residual no longer decreases from a value at
    round-off (1e-14), or when the step control fails or ``max_iter`` steps are done (the caller checks
    the residual). Returns ``(x, f, message)``; raises :class:`_OffHull` if ``x0`` is off the hull, if
    the step control failed with every trial off the hull, or if ``max_iter`` steps end above a residual
    of 1e-7 after some trial left the hull (the iteration crept towards the hull's edge)."""
    x = np.asarray(x0, dtype=float)
    f, jac = residual(x)
    norm = float(np.max(np.abs(f)))
    last_off_hull = None  # the latest trial that left the hull: the reason when the iteration stalls
    for _ in range(max_iter):
        if not np.isfinite(norm):
            return x, f, "the residual is not finite"
        try:
            step = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            return x, f, "singular Jacobian"
        if not np.all(np.isfinite(step)):
            return x, f, "singular Jacobian"
        factor, off_hull, accepted = 1.0, None, False
        while factor >= min_factor:
            trial = x + factor * step
            try:
                f_t, jac_t = residual(trial)
            except _OffHull as exc:
                off_hull = last_off_hull = exc
            else:
                off_hull = None
                norm_t = float(np.max(np.abs(f_t)))
                if norm_t < norm or (norm_t <= 1e-14 and norm <= 1e-14):
                    accepted = True
                    break
            factor *= 0.5
        if not accepted:
            if off_hull is not None and norm > 1e-14:
                raise off_hull
            return x, f, "the step control found no decrease of the residual"
        # converged when the full Newton step is small: a damped step is small also when the
        # iteration only creeps towards the edge of the hull (a mass just above what it carries)
        small = factor == 1.0 and float(np.max(np.abs(step))) <= tol * (float(np.max(np.abs(x))) + tol)
        x, f, jac, norm = trial, f_t, jac_t, norm_t
        if small:
            return x, f, "converged"
    if last_off_hull is not None and norm > 1e-7:
        raise last_off_hull
    return x, f, f"no convergence in {max_iter} Newton steps"
