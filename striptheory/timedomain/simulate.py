"""Linear time-domain simulation with the Cummins equation (6 DOF, regular or irregular waves).

Equation of motion (matrices [influenced, radiating], about the dataset's reference point)::

    (M + A_inf) xdd + (B_inf + B_visc) xd + mu(t) + B44q |xd4| xd4 e4 + C x = F_exc(t) + f_extra(t, x, xd)
    mu(t) = int_0^t K(t - tau) xd(tau) dtau

``mu`` is either the convolution with K(t) (:mod:`striptheory.timedomain.irf`) or the output of the
fitted state-space model (:mod:`striptheory.timedomain.statespace`), selectable by ``radiation``.

Waves and forward speed
    The ship advances at U along +x; the body frame moves with it. A wave component of complex
    amplitude ``zeta`` (frequency w, direction beta) is seen at the moving origin at the encounter
    frequency ``we = w - k U cos(beta)``: ``eta(t) = Re{zeta exp(-i we t)}`` and
    ``F(t) = Re{zeta F(w, beta) exp(-i we t)}``, F the dataset's excitation per unit amplitude at
    (U, beta, w), interpolated linearly (real and imaginary parts) in w and beta (with the port-
    starboard mirror ``beta -> -beta`` and sign changes of Sway, Roll, Yaw when only one side is given).
    The radiation coefficients are those of the dataset on its encounter-frequency grid.

Integration
    Classical fixed-step RK4, written once (:func:`_rk4`) for both memory forms, which it takes as
    plain arrays plus a flag. The state-space memory states are integrated with the body states.
    The convolution uses K sampled at dt/2 and the trapezoidal rule over the velocity history, with
    the stage velocity at the current end, so every RK stage sees a consistent memory.

Start
    ``start="steady"`` (the default of a linear run): the run starts on the steady state of the waves.
    The system is linear in the wave components, so the steady response to each is one complex solve
    of the model's own system at its encounter frequency (:func:`steady_initial_state`: the same
    matrices the integrator and the eigenvalue check use, the convolution's transform being that of its
    own quadrature); the initial state is the sum of their real parts at t = 0 (positions, velocities,
    radiation states, heading/speed keeping controller and filter states), and the convolution reads the
    steady velocity history before t = 0. The response is then steady from t = 0: no ramp, no start-up
    transient, no drift velocity in the modes without restoring. A component at or near an eigenvalue
    of the system (``w_e = 0`` with a mode without restoring or a controller's integrator) has no steady
    state: its excitation alone is ramped (a warning). ``start="ramp"`` (the default with
    ``extra_force`` or quadratic roll damping, which make the model nonlinear, or when ``ramp_time`` is
    given): from rest, the excitation switched on by a smooth ramp over ``ramp_time``
    (:func:`ramp_factor`; default :func:`default_ramp_time`: five of the longest wave-encounter or
    natural periods, >= 20 s).

Extension point
    ``extra_force(t, x, xd) -> (6,)`` adds any force [N, N m] (e.g. a mooring, nonlinear
    Froude-Krylov or Pawlowski corrections); it is evaluated at every RK stage. Without it
    :func:`_rk4` runs compiled by numba; with it the same source runs as Python
    (``_rk4.py_func``; numba prunes the callback branch when ``extra_force`` is None), calling the
    compiled stage kernels.
"""

from __future__ import annotations

import contextlib
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numba
import numpy as np
import xarray as xr

from striptheory.conventions import DOF_NAMES, GRAVITY, convention_attributes
from striptheory.errors import InputError
from striptheory.seastate import WaveComponents
from striptheory.timedomain.autopilot import SPEED_KEEPING_PERIOD, design_heading_keeping
from striptheory.timedomain.autopilot import speed_keeping as speed_keeping_term
from striptheory.timedomain.forward_speed import (
    speed_memory_statespace,
    speed_operator,
    zero_speed_coefficients,
)
from striptheory.timedomain.irf import added_mass_inf_mismatch, consistent_kernel, implied_added_mass_inf
from striptheory.timedomain.stability import (
    NEGLIGIBLE_GROWTH,
    SimulationDiverged,
    SystemUnstable,
    check_stability,
    convolution_unstable_count,
    motion_bound,
)
from striptheory.timedomain.statespace import (
    STATESPACE_TOL,
    RadiationStateSpace,
    fit_radiation_statespace,
    passivity_warning,
)

__all__ = ["CumminsModel", "controller_decay_rate", "harmonic_amplitude", "heading_keeping_gains",
           "ramp_factor", "simulate"]

_ANTISYMMETRIC = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


def _mat(da: xr.DataArray, lead=()) -> np.ndarray:
    return np.asarray(da.transpose(*lead, "influenced_dof", "radiating_dof").values, dtype=float)


def _attr_float(ds: xr.Dataset, name: str) -> float:
    try:
        value = float(ds.attrs[name])
    except (KeyError, TypeError, ValueError):
        return math.nan
    return value if math.isfinite(value) and value > 0 else math.nan


@dataclass(frozen=True)
class CumminsModel:
    """Everything the simulation needs, as plain arrays (matrices [influenced, radiating]).

    Build with :meth:`from_dataset`. ``radiation_omega`` is the (encounter) frequency grid of
    ``radiation_added_mass`` / ``radiation_damping`` (n, 6, 6); ``excitation`` is (n_beta, n_omega, 6)
    complex per unit wave amplitude on ``excitation_omega`` (wave frequency) x ``excitation_direction``.
    """

    inertia: np.ndarray
    stiffness: np.ndarray
    added_mass_inf: np.ndarray
    damping_inf: np.ndarray
    radiation_omega: np.ndarray
    radiation_added_mass: np.ndarray
    radiation_damping: np.ndarray
    excitation_omega: np.ndarray
    excitation_direction: np.ndarray
    excitation: np.ndarray
    forward_speed: float = 0.0
    g: float = GRAVITY
    source: str = ""
    water_depth: float = math.inf  # [m]: the wave number of the encounter frequency (k tanh kh = w^2/g)
    lpp: float = math.nan  # [m], draught [m], displaced volume [m^3]: the calm-water resistance estimate
    draught: float = math.nan
    displaced_volume: float = math.nan

    @classmethod
    def from_dataset(cls, ds: xr.Dataset, forward_speed: float | None = None,
                     radiation: xr.Dataset | None = None) -> CumminsModel:
        """From an RAO dataset (docs/dataset.md), optionally with an encounter-grid radiation dataset.

        Without ``radiation``, the radiation coefficients come from ``ds`` itself: at U = 0 from any
        wave direction, at U > 0 from the direction closest to head seas, on its encounter frequencies
        (which must then be positive and increasing). ``added_mass_inf`` is required.
        """
        for name in ("excitation_force", "inertia_matrix", "hydrostatic_stiffness"):
            if name not in ds:
                raise InputError(f"dataset: variable '{name}' is missing")
        if "omega" in ds.dims:  # an RAO file keeps --omega's order; np.interp below needs it ascending
            ds = ds.sortby("omega")
        if "forward_speed" in ds.dims:
            speeds = np.asarray(ds["forward_speed"].values, dtype=float)
            if forward_speed is None:
                if len(speeds) != 1:
                    raise InputError(f"dataset has {len(speeds)} forward speeds {speeds}: choose one")
                forward_speed = float(speeds[0])
            idx = int(np.argmin(np.abs(speeds - forward_speed)))
            if abs(speeds[idx] - forward_speed) > 1e-9 * max(1.0, abs(forward_speed)):
                raise InputError(f"forward speed {forward_speed} m/s is not in the dataset ({speeds})")
            ds = ds.isel(forward_speed=idx)
        elif forward_speed is None:
            forward_speed = float(ds.attrs.get("forward_speed", 0.0))
        u = float(forward_speed)
        g = float(ds["g"]) if "g" in ds else GRAVITY
        rad = radiation if radiation is not None else ds
        if "added_mass_inf" not in rad:
            raise InputError("dataset: variable 'added_mass_inf' is missing (needed by the Cummins equation)")
        a_inf = _mat(rad["added_mass_inf"].squeeze(drop=True))
        b_inf = (_mat(rad["radiation_damping_inf"].squeeze(drop=True)) if "radiation_damping_inf" in rad
                 else np.zeros((6, 6)))
        if radiation is not None and "forward_speed" in radiation.attrs:
            if abs(float(radiation.attrs["forward_speed"]) - u) > 1e-6:
                raise InputError(f"radiation dataset is for U = {radiation.attrs['forward_speed']} m/s, "
                                 f"the excitation for U = {u} m/s")
        if "wave_direction" in rad["added_mass"].dims:
            betas = np.asarray(rad["wave_direction"].values, dtype=float)
            ib = 0 if u == 0 else int(np.argmin(np.abs(np.angle(np.exp(1j * (betas - np.pi))))))
            sub = rad.isel(wave_direction=ib)
            w_rad = (np.asarray(sub["encounter_omega"].values, dtype=float) if "encounter_omega" in sub
                     else np.asarray(sub["omega"].values, dtype=float))
            a = _mat(sub["added_mass"], ("omega",))
            b = _mat(sub["radiation_damping"], ("omega",))
        else:
            w_rad = np.asarray(rad["omega"].values, dtype=float)
            a = _mat(rad["added_mass"], ("omega",))
            b = _mat(rad["radiation_damping"], ("omega",))
        order = np.argsort(w_rad)
        w_rad, a, b = w_rad[order], a[order], b[order]
        if np.any(w_rad <= 0) or np.any(np.diff(w_rad) <= 0):
            raise InputError("radiation coefficients: encounter frequencies must be positive and distinct; "
                             "pass an encounter-frequency radiation dataset (api.radiation_dataset)")
        exc = ds["excitation_force"].transpose("wave_direction", "omega", "influenced_dof")
        return cls(
            inertia=_mat(ds["inertia_matrix"]), stiffness=_mat(ds["hydrostatic_stiffness"]),
            added_mass_inf=a_inf, damping_inf=b_inf, radiation_omega=w_rad, radiation_added_mass=a,
            radiation_damping=b, excitation_omega=np.asarray(ds["omega"].values, dtype=float),
            excitation_direction=np.asarray(ds["wave_direction"].values, dtype=float),
            excitation=np.asarray(exc.values, dtype=complex), forward_speed=u, g=g,
            source=str(ds.attrs.get("hull_name", "")),
            water_depth=float(ds["water_depth"]) if "water_depth" in ds else math.inf,
            lpp=_attr_float(ds, "lpp"), draught=_attr_float(ds, "draught"),
            displaced_volume=_attr_float(ds, "displaced_volume"))

    def encounter_frequency(self, omega, direction) -> np.ndarray:
        """``omega - k U cos(beta)``, k of the model's water depth."""
        from striptheory.waves import wave_number_for_depth

        k = wave_number_for_depth(omega, self.g, self.water_depth)
        return omega - k * self.forward_speed * np.cos(direction)

    def directions_outside(self, direction) -> np.ndarray:
        """The wave directions [rad] among ``direction`` that the excitation table does not cover (its
        range of directions in (-pi, pi], or the mirror image -beta of a port-starboard symmetric ship):
        :meth:`excitation_at` refuses them."""
        grid_b = np.angle(np.exp(1j * self.excitation_direction))
        b = np.angle(np.exp(1j * np.atleast_1d(np.asarray(direction, dtype=float))))
        bad = [x for x in np.unique(b) if not (_within(float(x), grid_b) or _within(-float(x), grid_b))]
        return np.asarray(bad, dtype=float)

    def excitation_at(self, omega, direction) -> np.ndarray:
        """Excitation per unit amplitude (n, 6) at the components' (omega, beta); 0 outside omega range."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        beta = np.atleast_1d(np.asarray(direction, dtype=float)) * np.ones_like(w)
        grid_b = np.angle(np.exp(1j * self.excitation_direction))
        order = np.argsort(grid_b)
        grid_b, table = grid_b[order], self.excitation[order]
        out = np.zeros((len(w), 6), dtype=complex)
        for n, (wn, bn) in enumerate(zip(w, beta, strict=True)):
            if wn < self.excitation_omega.min() or wn > self.excitation_omega.max():
                continue
            b0 = float(np.angle(np.exp(1j * bn)))
            sign = np.ones(6)
            if not _within(b0, grid_b):
                if _within(-b0, grid_b):
                    b0, sign = -b0, _ANTISYMMETRIC
                else:
                    raise InputError(f"wave direction {np.degrees(bn):.1f} deg is outside the dataset's "
                                     f"directions {np.degrees(grid_b).round(1).tolist()}")
            per_dir = np.array([[np.interp(wn, self.excitation_omega, table[d, :, k].real)
                                 + 1j * np.interp(wn, self.excitation_omega, table[d, :, k].imag)
                                 for k in range(6)] for d in range(len(grid_b))])
            if len(grid_b) == 1:
                out[n] = per_dir[0] * sign
            else:
                out[n] = np.array([np.interp(b0, grid_b, per_dir[:, k].real)
                                   + 1j * np.interp(b0, grid_b, per_dir[:, k].imag) for k in range(6)]) * sign
        return out


def _within(b, grid, tol=1e-9):
    return grid.min() - tol <= b <= grid.max() + tol


# ---------------------------------------------------------------------------------------------------
# numba kernels (pure functions on arrays)
# ---------------------------------------------------------------------------------------------------

#: time steps per compiled call of the harmonic sum (interrupts are taken between calls)
_CHUNK = 8192

#: time steps per compiled call of the RK4 integration (interrupts are taken between calls)
_RK4_CHUNK = 2048


@numba.njit(cache=True)
def _harmonic_sum(t, we, zeta, fz):
    """``Re sum_c zeta_c exp(-i we_c t)`` and the same for the forces, on an equally spaced t.

    Uses the rotation recurrence ``e_{k+1} = e_k exp(-i we dt)``, re-anchored exactly every 512 steps.
    """
    n = t.shape[0]
    nc = we.shape[0]
    eta = np.zeros(n)
    force = np.zeros((n, 6))
    step = t[1] - t[0] if n > 1 else 0.0
    rot = np.exp(-1j * we * step)
    e = np.zeros(nc, dtype=np.complex128)
    for k in range(n):
        if k % 512 == 0:
            e = np.exp(-1j * we * t[k])
        for c in range(nc):
            eta[k] += (zeta[c] * e[c]).real
            for d in range(6):
                force[k, d] += (fz[c, d] * e[c]).real
        e = e * rot
    return eta, force


@numba.njit(cache=True)
def _accel(x, v, f, mu, minv, cmat, blin, bq):
    rhs = f - blin @ v - cmat @ x - mu
    rhs[3] -= bq * abs(v[3]) * v[3]
    return minv @ rhs


@numba.njit(cache=True)
def _history(kh, vhist, n, c2, dt, pi, pj):
    """dt * trapezoid over past velocities of K(lag) v, lags (n - m) dt + c2 dt / 2, m = n .. 0."""
    mu = np.zeros(6)
    if n == 0:
        return mu
    nk = kh.shape[0]
    for m in range(n, -1, -1):
        idx = 2 * (n - m) + c2
        if idx >= nk:
            break
        w = 0.5 * dt if (m == n or m == 0) else dt
        for p in range(pi.shape[0]):
            mu[pi[p]] += w * kh[idx, pi[p], pj[p]] * vhist[m, pj[p]]
    return mu


@numba.njit(cache=True)
def _local(kh, v_s, v_n, c2, dt, pi, pj):
    """Trapezoid over the current partial step [t_n, t_n + c dt] (c = c2 / 2)."""
    mu = np.zeros(6)
    if c2 == 0:
        return mu
    h = 0.25 * c2 * dt
    for p in range(pi.shape[0]):
        i, j = pi[p], pj[p]
        mu[i] += h * (kh[0, i, j] * v_s[j] + kh[c2, i, j] * v_n[j])
    return mu


_STATESPACE = 0
_CONVOLUTION = 1


def _unused_memory(kind):
    """Empty arrays for the memory model not in use (same array types: one compiled driver serves both)."""
    if kind == _STATESPACE:
        return np.zeros((1, 6, 6)), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.zeros((0, 0)), np.zeros((0, 6)), np.zeros((6, 0))


def _checked_extra_force(extra_force, t, x, v):
    """``extra_force(t, x, xd)`` on copies of the stage state, checked to be 6 values."""
    ext = np.asarray(extra_force(t, x.copy(), v.copy()), dtype=float)
    if ext.shape != (6,):
        raise InputError(f"extra_force must return 6 values, got shape {ext.shape}")
    return ext


@numba.njit(cache=True)
def _rk4_stage_state(out, y, h, k):
    """``out = y + h k`` (the state at an RK4 stage from the previous stage's rate k)."""
    for i in range(y.shape[0]):
        out[i] = y[i] + h * k[i]
    return out


@numba.njit(cache=True)
def _rk4_combine(out, y, k, dt):
    """``out = y + dt / 6 (k1 + 2 k2 + 2 k3 + k4)`` from the four stage rates ``k`` (4, n); out may be y."""
    for i in range(y.shape[0]):
        out[i] = y[i] + dt / 6.0 * (k[0, i] + 2 * k[1, i] + 2 * k[2, i] + k[3, i])


@numba.njit(cache=True)
def _rk4(kind, minv, cmat, blin, bq, ar, br, cr, kh, pi, pj, fh, xs, vs, acc, z, n0, n1, dt, extra_force,
         bound):
    """Classical fixed-step RK4 of the Cummins equation; the one copy of the integrator.

    ``kind`` selects the radiation memory: ``_STATESPACE`` (states z with dz/dt = A z + B xd,
    mu = C z, integrated with the body; ``kh, pi, pj`` unused) or ``_CONVOLUTION`` (K sampled at
    dt / 2 in ``kh`` with its non-zero pairs ``pi, pj``: trapezoid over the velocity history, computed
    once per step for the three stage times, plus the current partial step with the stage velocity;
    ``ar, br, cr`` are then (0, 0), (0, 6), (6, 0), or the state-space speed terms added to it).
    ``fh`` is the excitation at t = k dt / 2.

    With ``extra_force=None`` this runs compiled (the branch calling it is pruned by numba). With a
    Python callable, call the same source as ``_rk4.py_func``: the step loop then runs in Python and
    calls the compiled kernels (``_history``, ``_local``, ``_accel``, ``_rk4_stage_state``,
    ``_rk4_combine``).

    ``bound`` (6,) is the largest admissible |x| per DOF: the run stops at the first step whose state is
    not finite or beyond it (divergence guard).

    One call runs the steps ``n0 .. n1 - 1`` (a chunk, so that interrupts are taken between calls):
    ``xs, vs, acc`` (nsteps + 1, 6) hold positions, velocities and accelerations at t = n dt, filled
    from row ``n0`` (``xs[n0], vs[n0]`` given; the convolution reads the velocity history from ``vs``),
    and ``z`` the state-space states at ``n0``, updated in place. The acceleration at the last point is
    computed by the chunk that ends at ``nsteps``. Chunks give the same numbers as one call.

    Returns the number of steps completed (``n1`` unless the guard stopped the run).
    """
    nodes = (0.0, 0.5, 0.5, 1.0)  # RK4 stage times / dt; the excitation index is 2 n + 2 nodes[s]
    half_steps = (0, 1, 1, 2)
    nz = ar.shape[0]
    nsteps = xs.shape[0] - 1
    kx = np.zeros((4, 6))  # stage rates of x, xd and z
    kv = np.zeros((4, 6))
    kz = np.zeros((4, nz))
    hist = np.zeros((3, 6))  # convolution memory over the stored history, at t_n + c2 dt / 2
    x_stage, v_stage, z_stage = np.zeros(6), np.zeros(6), np.zeros(nz)
    for n in range(n0, n1 + 1):
        if n == n1 and n1 < nsteps:  # the next chunk starts here
            break
        x, v = xs[n], vs[n]
        n_stages = 1 if n == nsteps else 4  # the last point only needs its acceleration
        if kind == _CONVOLUTION:
            for c2 in range(1 if n == nsteps else 3):
                hist[c2] = _history(kh, vs, n, c2, dt, pi, pj)
        for s in range(n_stages):
            xst, vst, zst = x, v, z
            if s > 0:
                h = nodes[s] * dt
                xst = _rk4_stage_state(x_stage, x, h, kx[s - 1])
                vst = _rk4_stage_state(v_stage, v, h, kv[s - 1])
                if nz > 0:
                    zst = _rk4_stage_state(z_stage, z, h, kz[s - 1])
            c2 = half_steps[s]
            f = fh[2 * n + c2]
            if extra_force is not None:
                f = f + _checked_extra_force(extra_force, n * dt + nodes[s] * dt, xst, vst)
            mu = np.zeros(6)
            if nz > 0:  # state-space memory (all of it, or the speed terms next to a convolution)
                mu = cr @ zst
                kz[s] = ar @ zst + br @ vst
            if kind == _CONVOLUTION:
                mu = mu + hist[c2] + _local(kh, vst, v, c2, dt, pi, pj)
            kx[s] = vst
            kv[s] = _accel(xst, vst, f, mu, minv, cmat, blin, bq)
        acc[n] = kv[0]
        if n == nsteps:
            break
        _rk4_combine(xs[n + 1], x, kx, dt)
        _rk4_combine(vs[n + 1], v, kv, dt)
        if nz > 0:
            _rk4_combine(z, z, kz, dt)
        for d in range(6):
            if not (abs(xs[n + 1, d]) <= bound[d] and abs(vs[n + 1, d]) < 1e30):  # also catches NaN
                return n + 1
    return n1


# ---------------------------------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------------------------------

#: relative difference (of max_w |A_ij|) between the stored and the implied A(inf) above which simulate warns
ADDED_MASS_INF_WARNING = 0.05

#: share of the wave energy outside the dataset's frequencies above which simulate() warns
LOST_ENERGY_WARNING = 0.01


def _check_wave_energy_inside(model: CumminsModel, waves: WaveComponents, lost: float) -> None:
    """Refuse waves entirely outside the dataset's frequency range; warn when a share is outside.

    Outside ``excitation_omega`` the excitation is taken as zero, so such waves would silently give no
    motion (e.g. a regular wave of a period the dataset does not cover).
    """
    lo, hi = float(model.excitation_omega.min()), float(model.excitation_omega.max())
    span = (f"the dataset's wave frequencies {lo:.4g}-{hi:.4g} rad/s "
            f"(periods {2 * np.pi / hi:.4g}-{2 * np.pi / lo:.4g} s)")
    if lost >= 1.0 - 1e-12:
        raise InputError(f"every wave component lies outside {span}: the excitation would be zero; "
                         "compute the dataset on a frequency range that covers the waves")
    if lost > LOST_ENERGY_WARNING:
        warnings.warn(f"{100 * lost:.1f} % of the wave energy lies outside {span} and is not "
                      "applied (zero excitation there)", stacklevel=3)


def _lost_energy(model: CumminsModel, waves: WaveComponents) -> float:
    """Share of the wave energy outside the dataset's wave frequencies (zero excitation there)."""
    inside = (waves.omega >= model.excitation_omega.min()) & (waves.omega <= model.excitation_omega.max())
    return float(np.sum(waves.amplitude[~inside] ** 2) / max(np.sum(waves.amplitude**2), 1e-300))


def _subset(waves: WaveComponents, mask) -> WaveComponents:
    mask = np.asarray(mask, dtype=bool)
    return WaveComponents(waves.omega[mask], waves.amplitude[mask], waves.phase[mask], waves.direction[mask],
                          description=waves.description)


def _wave_series(model: CumminsModel, waves: WaveComponents, t: np.ndarray, ramp_time: float):
    """Elevation at the moving origin and excitation force at the times t (ramped)."""
    we = model.encounter_frequency(waves.omega, waves.direction)
    zeta = waves.complex_amplitude
    fz = zeta[:, None] * model.excitation_at(waves.omega, waves.direction)  # (n, 6)
    from striptheory.interrupts import compiled_section

    t = np.asarray(t, dtype=float)
    parts = []
    for start in range(0, max(t.size, 1), _CHUNK):  # Ctrl-C is taken between two chunks
        with compiled_section():
            parts.append(_harmonic_sum(t[start:start + _CHUNK], we.astype(float), zeta.astype(complex),
                                       np.ascontiguousarray(fz, dtype=complex)))
    eta = np.concatenate([p[0] for p in parts])
    force = np.concatenate([p[1] for p in parts])
    if ramp_time > 0:
        r = ramp_factor(t, ramp_time)
        eta, force = eta * r, force * r[:, None]
    return eta, force, _lost_energy(model, waves)


#: a component whose steady-state solve has a condition number above this (an encounter frequency at or
#: near a system eigenvalue: w_e = 0 for the modes without restoring and the controllers' integrators)
#: gets no steady initial state; its excitation is ramped instead (:func:`steady_initial_state`)
STEADY_CONDITION_LIMIT = 1e12

#: encounter frequencies |w_e| [rad/s] at or below this are w_e = 0 (no steady harmonic state)
STEADY_ZERO_FREQUENCY = 1e-9


def _stage_kernel_transform(kh, dt, s, c2) -> np.ndarray:
    """The convolution of RK4 stage ``c2`` (at ``t_n + c2 dt / 2``: :func:`_history` over the stored
    steps, :func:`_local` over the partial step) applied to ``V exp(s t)``, per unit ``V exp(s t)``:
    ``dt (K(c) / 2 + sum_j K(j dt + c) exp(-s (j dt + c))) + c (K(0) + K(c) exp(-s c)) / 2``,
    ``c = c2 dt / 2``, ``kh`` the samples of K at ``dt / 2``; (n_s, 6, 6)."""
    k = np.asarray(kh, dtype=float)
    idx = np.arange(c2, k.shape[0], 2)
    w = np.full(len(idx), dt)
    w[0] = 0.5 * dt
    flat = (k[idx] * w[:, None, None]).reshape(len(idx), -1)
    out = np.exp(-np.outer(s, idx * 0.5 * dt)) @ flat
    if c2:
        c = 0.5 * c2 * dt
        out += 0.5 * c * (k[0].reshape(1, -1) + np.exp(-s * c)[:, None] * k[c2].reshape(1, -1))
    return out.reshape(len(s), 6, 6)


def _kernel_transform(kh, dt, s) -> np.ndarray:
    """The convolution memory the RK4 step applies to ``V exp(s t)``: its stages' transforms
    (:func:`_stage_kernel_transform`) with the RK4 weights 1/6, 4/6 (the two half-step stages), 1/6.
    With it the steady start is the integrator's own periodic state (a drift velocity below 1e-9 of the
    velocity amplitude; the transform of the first stage alone leaves ~3e-6)."""
    s = np.asarray(s, dtype=complex)
    return (_stage_kernel_transform(kh, dt, s, 0) + 4 * _stage_kernel_transform(kh, dt, s, 1)
            + _stage_kernel_transform(kh, dt, s, 2)) / 6


def steady_initial_state(s, fz, mass, damping, stiffness, memory=None, kernel_transform=None,
                         condition_limit: float = STEADY_CONDITION_LIMIT, chunk: int = 32):
    """Steady harmonic response of the linear Cummins system to each forcing ``Re{fz_c exp(s_c t)}``.

    ``Z(s) X = fz`` with ``Z(s) = s^2 mass + s (damping + G(s) + K^(s)) + stiffness``, ``G(s) =
    C (s - A)^-1 B`` the state-space part ``memory = (A, B, C)`` (radiation fit, speed terms, controller
    and filter states, all driven by the velocity; None: none) and ``K^(s)`` the convolution's transform
    (``kernel_transform`` (n, 6, 6) at the ``s``, or None). ``s = -i w_e`` for a component of encounter
    frequency ``w_e`` (``q(t) = Re{Q exp(-i w_e t)}``).

    Returns ``(X, V, Zs, ok)``: positions, velocities ``s X`` (n, 6), memory states ``(s - A)^-1 B V``
    (n, n_z), and the mask of the components solved; a component with ``|w_e| <=``
    STEADY_ZERO_FREQUENCY, within ``max(|s|, 1) / condition_limit`` of an eigenvalue of ``A``, or with
    a condition number of the equilibrated ``Z`` above ``condition_limit`` (at or near an eigenvalue of
    the whole system) is not solved (zeros, ``ok`` False).
    """
    s = np.asarray(s, dtype=complex)
    fz = np.asarray(fz, dtype=complex)
    n = len(s)
    nz = 0 if memory is None else memory[0].shape[0]
    x = np.zeros((n, 6), dtype=complex)
    zs = np.zeros((n, nz), dtype=complex)
    ok = np.abs(s) > STEADY_ZERO_FREQUENCY
    if nz:
        a, b, c = (np.asarray(m, dtype=float) for m in memory)
        lam = np.linalg.eigvals(a)
    for i0 in range(0, n, chunk):
        sl = slice(i0, min(n, i0 + chunk))
        sc = np.where(ok[sl], s[sl], 1.0)
        sw = sc[:, None, None]
        damp = np.broadcast_to(np.asarray(damping, dtype=complex), (len(sc), 6, 6)).copy()
        w = None
        if nz:
            gap = np.min(np.abs(sc[:, None] - lam[None]), axis=1)
            near = gap <= np.maximum(np.abs(sc), 1.0) / condition_limit
            ok[sl] &= ~near
            res = sw * np.eye(nz)[None] - a[None]
            res[near] = np.eye(nz)
            w = np.linalg.solve(res, np.broadcast_to(b, (len(sc),) + b.shape))  # (n, nz, 6)
            damp += c[None] @ w
        if kernel_transform is not None:
            damp += kernel_transform[sl]
        z = sw**2 * np.asarray(mass, dtype=float)[None] + sw * damp + np.asarray(stiffness, dtype=float)[None]
        d = np.sqrt(np.maximum(np.abs(np.diagonal(z, axis1=1, axis2=2)), 1e-300))  # equilibrated: the
        # units of the DOFs do not count, only a near-singular system does
        good = np.linalg.cond(z / (d[:, :, None] * d[:, None, :])) < condition_limit
        ok[sl] &= good
        z[~ok[sl]] = np.eye(6)
        xs = np.linalg.solve(z, fz[sl][..., None])[..., 0]
        xs[~ok[sl]] = 0.0
        x[sl] = xs
        if nz:
            zs[sl] = np.einsum("kij,kj->ki", w, sc[:, None] * xs)
    return x, s[:, None] * x, zs, ok


def ramp_factor(t, ramp_time: float) -> np.ndarray:
    """Start-up ramp of the excitation: 0 at t = 0, 1 from ``ramp_time`` on; the half-cosine
    ``h(u) = (1 - cos(pi u)) / 2`` applied twice, ``h(h(t / ramp_time))``.

    The composition has its first three derivatives zero at both ends (the half-cosine alone: one), so
    the spectrum of its derivative at the forcing frequency, which sets the drift velocity a mode without
    restoring keeps after the ramp, falls as ``(omega T)^-4`` instead of ``(omega T)^-2``: over
    ``omega T`` = 20-30 / 40-50 / 90-110 its envelope is 2.6e-3 / 2.0e-4 / 9e-6 against 2.1e-2 / 5.2e-3 /
    1.1e-3 for the half-cosine (the default ramp spans ``omega T >= 10 pi``).
    """
    if not ramp_time > 0:
        return np.ones_like(np.asarray(t, dtype=float))
    h = 0.5 * (1.0 - np.cos(np.pi * np.clip(np.asarray(t, dtype=float) / ramp_time, 0.0, 1.0)))
    return 0.5 * (1.0 - np.cos(np.pi * h))


@dataclass(frozen=True)
class _Memory:
    """The radiation state space the integrator (and the stability check) sees."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray

    @property
    def n_states(self) -> int:
        return self.A.shape[0]


def _combined_memory(fit: RadiationStateSpace, speed_ss, radiation: str) -> _Memory:
    """The zero-speed (or only) fit, with the speed-term states appended; for the convolution the fit
    stands in for the kernel in the stability check only."""
    if speed_ss is None:
        return _Memory(fit.A, fit.B, fit.C, fit.D)
    sa, sb, sc = speed_ss
    n, m = fit.n_states, sa.shape[0]
    a = np.zeros((n + m, n + m))
    a[:n, :n], a[n:, n:] = fit.A, sa
    return _Memory(a, np.vstack([fit.B, sb]), np.hstack([fit.C, sc]), fit.D)


#: the integrated displacement of the STF U^2 memory is leaky below this fraction of the lowest
#: radiation frequency (forward_speed.speed_memory_statespace): the fit's added mass far below the grid,
#: which the U^2 term would turn into a restoring, is not used
SPEED_MEMORY_CUTOFF = 0.1

#: the default ramp lasts this many of the longest relevant periods (default_ramp_time)
RAMP_PERIODS = 5.0


def default_ramp_time(model: CumminsModel, waves: WaveComponents) -> float:
    """``RAMP_PERIODS`` x the longest of: the waves' encounter periods (energy-weighted 95th percentile
    of the period over the components) and the natural periods ``2 pi sqrt((M + A_inf)_kk / C_kk)`` of
    the restored modes; at least 20 s.

    The residual drift velocity an unrestrained mode keeps after a ramp of a harmonic force falls
    quickly with the number of periods the ramp spans (the ramp derivative's spectrum at the forcing
    frequency), so a ramp over several of the longest periods leaves (almost) none.
    """
    we = np.abs(model.encounter_frequency(waves.omega, waves.direction))
    periods = []
    ok = we > 1e-9
    if np.any(ok):
        t = 2 * np.pi / we[ok]
        e = waves.amplitude[ok] ** 2
        order = np.argsort(t)
        cum = np.cumsum(e[order]) / max(float(np.sum(e)), 1e-300)
        periods.append(float(t[order][min(int(np.searchsorted(cum, 0.95)), len(t) - 1)]))
    mass = np.diag(model.inertia + model.added_mass_inf)
    c = np.diag(model.stiffness)
    for k in range(6):
        if c[k] > 0 and mass[k] > 0:
            periods.append(float(2 * np.pi * np.sqrt(mass[k] / c[k])))
    return float(max(20.0, RAMP_PERIODS * max(periods, default=0.0)))


#: relative mismatch below which radiation data at speed count as following the STF speed terms
#: (:func:`~striptheory.timedomain.forward_speed.zero_speed_coefficients`: this package's STF data
#: without transom ~3e-4, with transom terms up to ~2e-2 at encounter frequencies near 0.13 rad/s (the
#: S-175 at Fn 0.3 in following seas), Gerritsma-Beukelman speed terms ~1; the decomposition's
#: zero-speed coefficients are the exact preimage of the data either way, the limit keeps it to data
#: near a zero-speed radiation problem; 1e-2 until 24 Dec 2026, which sent that S-175 case to the
#: single-kernel approximation: heave 22 %, pitch 50 % off instead of 0.5 % / 1.8 %)
STF_MISMATCH_LIMIT = 5e-2


def _follows_stf(model: CumminsModel) -> bool:
    """True if the model's radiation coefficients at its speed follow the STF speed terms (without
    transom) closely enough for the STF decomposition (:func:`zero_speed_coefficients`)."""
    *_, err = zero_speed_coefficients(model.radiation_omega, model.radiation_added_mass,
                                      model.radiation_damping, model.forward_speed)
    return err < STF_MISMATCH_LIMIT


def simulate(model: CumminsModel | xr.Dataset, waves: WaveComponents, duration: float, dt: float = 0.05, *,
             radiation: str = "statespace", viscous_damping=None, roll_quadratic_damping: float = 0.0,
             extra_force: Callable[[float, np.ndarray, np.ndarray], np.ndarray] | None = None,
             ramp_time: float | None = None, kernel_duration: float = 40.0,
             statespace: RadiationStateSpace | None = None,
             ss_tol: float = STATESPACE_TOL, ss_max_order: int = 10, output_every: int = 1,
             motion_limit=None, speed_form: str | None = None,
             added_mass_inf: str | None = None, heading_keeping: float | str | None = "auto",
             heading_keeping_damping: float = 0.7, speed_keeping: float | str | None = "auto",
             start: str | None = None) -> xr.Dataset:
    """Simulate the Cummins equation in the given waves.

    Parameters
    ----------
    model : CumminsModel or xarray.Dataset
        The body (a dataset is converted with :meth:`CumminsModel.from_dataset`).
    waves : WaveComponents
        Incident waves (:func:`striptheory.seastate.regular_wave` or ``random_components``).
    duration, dt : float
        Simulated time and fixed step [s].
    radiation : {"statespace", "convolution"}
        Form of the radiation memory.
    viscous_damping : (6, 6) array, optional
        Additional linear damping [SI], e.g. the linearised viscous roll damping in [3, 3].
    roll_quadratic_damping : float
        B44q [N m s^2/rad^2] of ``B44q |roll rate| roll rate``.
    extra_force : callable, optional
        ``f(t, x, xd) -> (6,)`` additional force [N, N m], evaluated at each RK stage.
    ramp_time : float, optional
        Length of the start-up ramp of the excitation [s] (:func:`ramp_factor`) with ``start="ramp"``
        (and, with ``start="steady"``, of the components that have no steady state). Default
        :func:`default_ramp_time`: five times the longest period among the waves' encounter periods
        and the natural periods of the restored modes (at least 20 s), so that the start leaves
        little drift velocity in the unrestrained modes (surge, sway, yaw have no restoring to remove
        it; at zero speed a residue of 2-3e-4 m/s stays, docs/timedomain.md). The output's attribute
        ``ramp_time`` is 0 after a steady start with no ramped component.
    kernel_duration : float
        Length of K(t) in the convolution [s].
    statespace : RadiationStateSpace, optional
        A ready state-space fit (otherwise fitted with ``ss_tol``, ``ss_max_order``).
    output_every : int
        Keep every n-th step in the output.
    motion_limit : (6,) array, optional
        Largest admissible |x| per DOF [m, rad] (default
        :func:`~striptheory.timedomain.stability.motion_bound`: 10 ship lengths, 90 deg). A state
        beyond it, or not finite, stops the run with
        :class:`~striptheory.timedomain.stability.SimulationDiverged` (an InputError).

    speed_form : {None, "stf", "kernel"}
        At forward speed, ``"stf"`` (None, the default, is "stf" falling back to "kernel" with a warning
        when no heading keeping of ``heading_keeping="auto"`` makes it stable) integrates the
        zero-speed memory plus the exact STF speed
        terms (:mod:`striptheory.timedomain.forward_speed`, the U^2 memory leaky below
        ``SPEED_MEMORY_CUTOFF`` x the lowest frequency) when the coefficients follow them (else it falls
        back to the kernel, with a warning); the bare hull is then directionally unstable (the yaw Munk
        moment of a ship without rudder), so a run needs ``heading_keeping``. ``"kernel"`` fits the
        speed coefficients as one kernel of the encounter frequency (an approximation: the 1/w^2 speed
        terms are not representable; pitch 8-20 % low near resonance, docs/timedomain.md).

    added_mass_inf : {None, "dataset", "consistent"}
        ``"dataset"`` keeps the stored A(inf) (2-D infinite-frequency solutions); ``"consistent"`` uses
        the A(inf) the data imply by Ogilvie's relation
        (:func:`~striptheory.timedomain.irf.implied_added_mass_inf`) when it differs by more than 0.1 %.
        With the convolution, "consistent" is the A(inf) fitted together with its kernel
        (:func:`~striptheory.timedomain.irf.consistent_kernel`, which reproduces A(w) and B(w)).
        None (default): "consistent" for the convolution (its A(w) is built from A(inf) and B alone),
        "dataset" for the state space (its fit of ``B + i w (A - A_inf)`` carries A(w) itself). A
        difference above ADDED_MASS_INF_WARNING (of max|A_ij|) is warned either way, naming the entry.

    heading_keeping : float, "auto", "filtered" or "off"
        Heading keeping at forward speed with the STF form. ``"filtered"``: an autopilot with a wave
        filter (PD on the low-pass and notch filtered heading, with a filtered sway damping), its gains
        and filter designed for ``waves`` from the growth rate of the bare hull's Munk mode
        (:func:`~striptheory.timedomain.autopilot.design_heading_keeping`, docs/timedomain.md), the
        controller and filter states part of the checked linear system. A float: the natural period [s]
        of the unfiltered term ``N = -k_psi yaw - k_r yaw_rate`` (:func:`heading_keeping_gains`, with
        the low-pass sway damping of :func:`sway_keeping_statespace`; ``heading_keeping_damping`` is its
        damping ratio), which acts at the wave frequencies too. ``"auto"`` (default): "filtered", else
        the slowest of ``AUTO_HEADING_KEEPING`` (120, 60, 30 s) that the system check accepts (each
        refused try costs a set-up); off at U = 0 and with the kernel form. ``"off"`` or None: none.
    speed_keeping : float, "auto" or "off"
        Surge at forward speed (any form): the calm-water resistance derivative dR/dU as a linear surge
        damping (:mod:`~striptheory.timedomain.resistance`, from the dataset's lpp, draught and displaced
        volume) and a filtered speed governor (PD on the low-passed surge position) of period
        ``SPEED_KEEPING_PERIOD`` (300 s; a float: that period [s]); in regular waves its filter has an
        exact notch at each component's ``|w_e|`` between 3 and 30 w_n (zero governor force there,
        :func:`~striptheory.timedomain.autopilot.speed_keeping`). ``"off"`` or None: neither. Nothing
        at U = 0.

    start : {None, "steady", "ramp"}
        ``"steady"``: start on the steady state of the wave components (module docstring, Start), no ramp;
        components whose steady state cannot be formed (``w_e = 0`` with a mode without restoring or a
        controller's integrator, or a component at an eigenvalue of the system on the imaginary axis)
        are dropped from the initial state and their excitation ramped over ``ramp_time``, with a
        warning (attribute ``steady_start_components_ramped``). Needs a linear model: InputError with
        ``extra_force`` or ``roll_quadratic_damping``. ``"ramp"``: from rest with the excitation ramped.
        None (default): "steady", or "ramp" when ``ramp_time``, ``extra_force`` or
        ``roll_quadratic_damping`` is given. The attribute ``start`` records the start used.

    Before integrating, the whole linear system (mass, A_inf, restoring, linear damping, the
    passivity-enforced radiation state space) is checked by its eigenvalues
    (:func:`~striptheory.timedomain.stability.check_stability`): an unstable one raises InputError.

    Returns
    -------
    xarray.Dataset with ``motion``, ``velocity``, ``acceleration`` (time, dof), ``excitation_force``
    (time, dof) and ``wave_elevation`` (time) at the moving origin; units in the attributes.
    """
    if isinstance(model, xr.Dataset):
        model = CumminsModel.from_dataset(model)
    fallback = speed_form is None  # the default: STF, the kernel when no heading keeping holds it
    if speed_form is None:
        speed_form = "stf"
    if isinstance(speed_keeping, str) and speed_keeping not in ("auto", "off"):
        raise InputError(f"speed_keeping must be a period [s], 'auto' or 'off', got {speed_keeping!r}")
    if speed_keeping is not None and not isinstance(speed_keeping, str) and not float(speed_keeping) > 0:
        raise InputError(f"speed_keeping period must be > 0 s, got {speed_keeping}")
    if isinstance(heading_keeping, str):
        if heading_keeping not in ("auto", "off", "filtered"):
            raise InputError(f"heading_keeping must be a period [s], 'auto', 'filtered' or 'off', "
                             f"got {heading_keeping!r}")
        if (heading_keeping == "off" or model.forward_speed == 0.0 or speed_form != "stf"
                or not _follows_stf(model)):  # the kernel form will be used: there auto means off
            heading_keeping = None
        elif heading_keeping == "auto":  # the filtered autopilot, else the slowest unfiltered heading
            # keeping the system check accepts (docs/timedomain.md)
            kwargs = dict(radiation=radiation, viscous_damping=viscous_damping,
                          roll_quadratic_damping=roll_quadratic_damping, extra_force=extra_force,
                          ramp_time=ramp_time, kernel_duration=kernel_duration, statespace=statespace,
                          ss_tol=ss_tol, ss_max_order=ss_max_order, output_every=output_every,
                          motion_limit=motion_limit, speed_form=speed_form, added_mass_inf=added_mass_inf,
                          heading_keeping_damping=heading_keeping_damping, speed_keeping=speed_keeping,
                          start=start)
            last = None
            for period in ("filtered", *AUTO_HEADING_KEEPING):
                try:
                    out = simulate(model, waves, duration, dt, heading_keeping=period, **kwargs)
                except SystemUnstable as exc:
                    last = exc
                    continue
                out.attrs["heading_keeping_requested"] = "auto"
                return out
            tried = "filtered, " + ", ".join(f"{t:g}" for t in AUTO_HEADING_KEEPING)
            if fallback:
                warnings.warn(f"the STF speed form is unstable with every heading keeping tried ({tried} s; "
                              f"{last}); the single-kernel approximation (speed_form='kernel') is used",
                              stacklevel=2)
                kwargs["speed_form"] = "kernel"
                out = simulate(model, waves, duration, dt, heading_keeping=None, **kwargs)
                out.attrs["speed_form_requested"] = "default (stf; fell back to kernel)"
                return out
            raise SystemUnstable(f"{last} (heading keeping 'auto' tried periods {tried} s)", last.modes)
    duration = float(duration)
    dt = float(dt)
    if not (dt > 0 and duration > dt):
        raise InputError(f"need 0 < dt < duration, got dt = {dt}, duration = {duration}")
    if radiation not in ("statespace", "convolution"):
        raise InputError(f"radiation must be 'statespace' or 'convolution', got {radiation!r}")
    nsteps = int(round(duration / dt))
    t_half = np.arange(2 * nsteps + 1) * (0.5 * dt)
    linear = extra_force is None and float(roll_quadratic_damping) == 0.0
    if start is None:  # the steady start for a linear model whose ramp is not asked for
        start = "steady" if linear and ramp_time is None else "ramp"
    if start not in ("steady", "ramp"):
        raise InputError(f"start must be 'steady' or 'ramp', got {start!r}")
    if start == "steady" and not linear:
        raise InputError("start='steady' needs a linear model (no extra_force, no roll_quadratic_damping): "
                         "its steady state is not a sum of harmonic responses; use start='ramp'")
    if ramp_time is None:
        ramp_time = default_ramp_time(model, waves)
    lost = _lost_energy(model, waves)
    _check_wave_energy_inside(model, waves, lost)
    b_visc = np.zeros((6, 6)) if viscous_damping is None else np.asarray(viscous_damping, dtype=float)
    if b_visc.shape != (6, 6):
        raise InputError(f"viscous_damping must be 6 x 6, got shape {b_visc.shape}")
    minv = np.linalg.inv(model.inertia + model.added_mass_inf)
    x0 = np.zeros(6)
    v0 = np.zeros(6)
    attrs = {}
    stiffness = model.stiffness
    damping_inf = model.damping_inf
    w_rad, a_rad, b_rad = model.radiation_omega, model.radiation_added_mass, model.radiation_damping
    speed_ss = None
    stf = False
    if speed_form not in ("stf", "kernel"):
        raise InputError(f"speed_form must be 'stf' or 'kernel', got {speed_form!r}")
    if model.forward_speed != 0.0 and speed_form == "stf":
        a0, b0, err = zero_speed_coefficients(w_rad, a_rad, b_rad, model.forward_speed)
        if err < STF_MISMATCH_LIMIT:  # the data follow the STF speed terms: integrate them exactly
            # (forward_speed.py)
            p = speed_operator()
            u = model.forward_speed
            a_inf = model.added_mass_inf
            stiffness = stiffness - u**2 * p.T @ a_inf @ p
            damping_inf = u * (a_inf @ p - p.T @ a_inf)
            a_rad, b_rad, stf = a0, b0, True
            attrs.update(forward_speed_form="STF decomposition: zero-speed memory + speed terms")
        else:
            warnings.warn(f"the radiation coefficients at U = {model.forward_speed:g} m/s do not follow the "
                          f"STF speed terms without transom (relative mismatch {err:.2g}); their memory is "
                          "fitted as one kernel of the encounter frequency, an approximation", stacklevel=2)
            attrs.update(forward_speed_form="one kernel of the encounter frequency (approximate)")
    # the form actually used (stf falls back to the kernel when the data do not follow STF)
    attrs.update(speed_form="zero speed" if model.forward_speed == 0.0 else ("stf" if stf else "kernel"),
                 speed_form_requested=speed_form, heading_keeping="off")
    a_inf = model.added_mass_inf
    if added_mass_inf is None:
        added_mass_inf = "consistent" if radiation == "convolution" else "dataset"
    if added_mass_inf not in ("consistent", "dataset"):
        raise InputError(f"added_mass_inf must be 'consistent' or 'dataset', got {added_mass_inf!r}")
    implied, _ = implied_added_mass_inf(w_rad, a_rad, b_rad, damping_inf=None if stf else damping_inf)
    mismatch = added_mass_inf_mismatch(a_inf, implied, a_rad)
    worst = float(mismatch.max())
    attrs.update(added_mass_inf_mismatch=worst)
    if worst > ADDED_MASS_INF_WARNING:
        i, j = np.unravel_index(int(np.argmax(mismatch)), mismatch.shape)
        use = ("the implied values are used (added_mass_inf='consistent')" if added_mass_inf == "consistent"
               else "the dataset's values are used (the state-space fit carries A(w) itself)")
        warnings.warn(f"the stored infinite-frequency added mass disagrees with the value the A(w), B(w) "
                      f"data imply by Ogilvie's relation by up to {100 * worst:.3g} % of max|A_ij| "
                      f"(A[{DOF_NAMES[i]}, {DOF_NAMES[j]}] stored {a_inf[i, j]:.4g}, implied "
                      f"{implied[i, j]:.4g}): the frequency grid is too short for the kernel; {use}",
                      stacklevel=2)
    kfit = None  # the convolution's kernel reproduces the tabulated A(w) and B(w) (irf.consistent_kernel)
    if radiation == "convolution":
        kfit = consistent_kernel(w_rad, a_rad, b_rad, damping_inf=None if stf else damping_inf,
                                 added_mass_inf=None if added_mass_inf == "consistent" else a_inf)
        attrs.update(kernel_added_mass_error=float(kfit.added_mass_error.max()))
    if added_mass_inf == "consistent" and (worst > 1e-3 or kfit is not None):
        a_inf = implied if kfit is None else kfit.added_mass_inf
        if stf:  # the speed terms with the same A(inf)
            p = speed_operator()
            u = model.forward_speed
            stiffness = model.stiffness - u**2 * p.T @ a_inf @ p
            damping_inf = u * (a_inf @ p - p.T @ a_inf)
        minv = np.linalg.inv(model.inertia + a_inf)
    attrs.update(added_mass_inf_source=added_mass_inf)
    fit = statespace or fit_radiation_statespace(
        w_rad, a_rad, b_rad, a_inf, None if stf else damping_inf, tol=ss_tol, max_order=ss_max_order)
    kh = None
    if radiation == "convolution":
        nk = int(round(kernel_duration / (0.5 * dt))) + 1
        kh = kfit.kernel(np.arange(nk) * 0.5 * dt)
    filtered = heading_keeping == "filtered"
    keeping = []  # KeepingTerm's (autopilot.py): speed keeping, filtered heading and sway keeping
    if model.forward_speed != 0.0 and speed_keeping not in (None, "off"):
        # the surge damping of a ship at speed and a slow speed governor (docs/timedomain.md)
        drdu = _resistance_derivative(model)
        if drdu > 0:  # with the linear damping outside the memory (not B_inf: the kernel form's kernel
            # decays to its B_inf)
            b_visc = b_visc.copy()
            b_visc[0, 0] += drdu
        period = SPEED_KEEPING_PERIOD if speed_keeping == "auto" else float(speed_keeping)
        keeping.append(speed_keeping_term(model.inertia[0, 0] + a_inf[0, 0], period, model, waves))
        attrs.update(surge_resistance_derivative=drdu, speed_keeping=f"period {period:g} s; "
                     f"{keeping[-1].describe()}")
    if heading_keeping is not None and not filtered:
        k_psi, k_r = heading_keeping_gains(model.inertia, a_inf, stiffness, float(heading_keeping),
                                           float(heading_keeping_damping))
        stiffness = stiffness.copy()
        damping_inf = damping_inf.copy()
        stiffness[5, 5] += k_psi
        damping_inf[5, 5] += k_r
        attrs.update(heading_keeping=f"period {float(heading_keeping):g} s, damping ratio "
                                     f"{float(heading_keeping_damping):g}",
                     heading_keeping_period=float(heading_keeping), heading_keeping_stiffness=k_psi,
                     heading_keeping_damping=k_r)
    if stf:
        leak = SPEED_MEMORY_CUTOFF * float(np.min(w_rad))
        speed_ss = speed_memory_statespace(fit, model.forward_speed, leak=leak)
        attrs.update(speed_memory_cutoff=leak)
    if filtered and stf:
        design = _filtered_heading_keeping(model, waves, a_inf, stiffness, damping_inf + b_visc, fit,
                                           speed_ss, keeping, b_visc, kh, 0.5 * dt)
        keeping += design[0]
        attrs.update(design[1])
    for term in keeping:
        ks = term.statespace()
        speed_ss = ks if speed_ss is None else _append_states(speed_ss, ks)
    if heading_keeping is not None and not filtered and model.forward_speed != 0.0:
        sway = sway_keeping_statespace(model.inertia, a_inf, float(heading_keeping))
        speed_ss = sway if speed_ss is None else _append_states(speed_ss, sway)
        attrs.update(sway_keeping_damping=float(sway[2][1, 0]), sway_keeping_corner=float(-sway[0][0, 0]))
    memory = _combined_memory(fit, speed_ss, radiation)
    # the whole linear system (with the state-space memory, the convolution's approximation) must be
    # stable: an unstable one is refused before any step is taken
    eig = check_stability(model.inertia, a_inf, stiffness, damping_inf + b_visc,
                          memory, what=f"({radiation} radiation memory)", duration=duration)
    attrs.update(system_max_growth_rate=float(np.max(eig.real)))
    # RK4 limit on what is integrated: the whole system (state space) or the speed-term states next to a
    # convolution (its stand-in fit is not integrated)
    if radiation == "statespace":
        lam = float(np.max(np.abs(eig)))
    else:
        lam = float(np.max(np.abs(np.linalg.eigvals(speed_ss[0])))) if speed_ss is not None else 0.0
    if lam * dt > 2.5:
        raise InputError(f"time step {dt} s too large for the fastest mode of the system "
                         f"(|lambda| = {lam:.3g} 1/s, RK4 stability): use dt < {2.5 / lam:.3g}")
    if radiation == "statespace":
        kind = _STATESPACE
        ss = (np.ascontiguousarray(memory.A, dtype=float), np.ascontiguousarray(memory.B, dtype=float),
              np.ascontiguousarray(memory.C, dtype=float))
        conv = _unused_memory(kind)
        blin = damping_inf + b_visc + fit.D
        attrs.update(radiation_states=memory.n_states, statespace_max_error=fit.max_error,
                     statespace_passivity_margin=fit.passivity_fit,
                     statespace_passivity_cost=fit.passivity_cost, statespace_passive=int(fit.passive))
        note = passivity_warning(fit)
        if note:
            warnings.warn(note, stacklevel=2)
    else:
        nz = np.argwhere(np.max(np.abs(kh), axis=0) > 0)
        # the convolution model itself (the state-space check above used the fit as a stand-in)
        roots, resid = convolution_unstable_count(model.inertia, a_inf, stiffness, damping_inf + b_visc, kh,
                                                  0.5 * dt, speed_ss)
        attrs.update(convolution_unstable_roots=roots, convolution_root_count_residual=resid)
        rate = attrs["system_max_growth_rate"]  # the stand-in's instability was warned as negligible
        weak = rate > 1e-8 and rate * duration <= NEGLIGIBLE_GROWTH
        if roots > 0 and resid < 0.25 and not weak:
            raise SystemUnstable(f"the linear Cummins system with the convolution memory has {roots} "
                                 "root(s) in the right half plane (argument principle on det Z(i w) of the "
                                 "convolution model), refused before integrating. Check the restoring, the "
                                 "damping and the heading keeping at forward speed")
        kind = _CONVOLUTION
        ss = ((np.ascontiguousarray(speed_ss[0]), np.ascontiguousarray(speed_ss[1]),
               np.ascontiguousarray(speed_ss[2])) if speed_ss is not None else _unused_memory(kind))
        conv = (np.ascontiguousarray(kh, dtype=float), nz[:, 0].astype(np.int64).copy(),
                nz[:, 1].astype(np.int64).copy())
        blin = damping_inf + b_visc
        attrs.update(kernel_duration=float(kernel_duration))
    mats = (minv, np.ascontiguousarray(stiffness), np.ascontiguousarray(blin),
            float(roll_quadratic_damping))
    bound = motion_bound(model.inertia) if motion_limit is None else np.asarray(motion_limit, dtype=float)
    integrate = _rk4 if extra_force is None else _rk4.py_func
    from striptheory.interrupts import compiled_section

    z = np.zeros(ss[0].shape[0])
    n_pre = 0  # steps of steady velocity history before t = 0 (the convolution's memory reads them)
    if start == "steady":
        mem = None if ss[0].shape[0] == 0 else ss
        s_c = -1j * np.asarray(model.encounter_frequency(waves.omega, waves.direction), dtype=float)
        fz = waves.complex_amplitude[:, None] * model.excitation_at(waves.omega, waves.direction)
        khat = _kernel_transform(kh, dt, s_c) if kind == _CONVOLUTION else None
        xc, vc, zc, solved = steady_initial_state(s_c, fz, model.inertia + a_inf, blin, stiffness, mem, khat)
        solved |= ~np.any(np.abs(fz) > 0, axis=1)  # no force: at rest is its steady state
        x0, v0 = np.real(xc.sum(axis=0)), np.real(vc.sum(axis=0))
        z = np.ascontiguousarray(np.real(zc.sum(axis=0)))
        if kind == _CONVOLUTION:
            n_pre = (kh.shape[0] - 1) // 2 + 2
        steady_part = _subset(waves, solved)
        eta, force, _ = _wave_series(model, steady_part, t_half, 0.0)
        n_ramped = int(np.sum(~solved))
        if n_ramped:
            ramped = _subset(waves, ~solved)
            we_r = np.abs(model.encounter_frequency(ramped.omega, ramped.direction))
            freqs = ", ".join(f"{w:.3g}" for w in np.unique(we_r)[:5])
            warnings.warn(f"start='steady': {n_ramped} of {len(solved)} wave component(s) (encounter "
                          f"frequencies {freqs} rad/s) are at or near an eigenvalue of the system (w_e = 0 "
                          "for a mode without restoring or a controller's integrator): their excitation is "
                          f"ramped over {float(ramp_time):.3g} s instead (a start-up transient)",
                          stacklevel=2)
            eta_r, force_r, _ = _wave_series(model, ramped, t_half, float(ramp_time))
            eta, force = eta + eta_r, force + force_r
        else:
            ramp_time = 0.0
        attrs.update(start="steady", steady_start_components_ramped=n_ramped)
    else:
        eta, force, _ = _wave_series(model, waves, t_half, float(ramp_time))
        attrs.update(start="ramp")
    if start == "steady" and not np.all(np.abs(x0) <= bound):  # the linear response itself is unphysical
        bad = [d for d in range(6) if not abs(x0[d]) <= bound[d]]
        what = ", ".join(f"{DOF_NAMES[d]} {x0[d]:.3g} {'rad' if d >= 3 else 'm'} (bound {bound[d]:.3g})"
                         for d in bad)
        raise SimulationDiverged(f"the steady linear response to these waves is beyond the motion bound at "
                                 f"t = 0: {what}; nothing integrated, nothing written. Reduce the wave "
                                 "amplitude (a linear model is meaningless there)")
    ntot = n_pre + nsteps
    xs, vs, acc = np.zeros((ntot + 1, 6)), np.zeros((ntot + 1, 6)), np.zeros((ntot + 1, 6))
    xs[n_pre], vs[n_pre] = x0, v0
    if n_pre:  # the steady velocity (and position) history before t = 0
        t_pre = (np.arange(n_pre) - n_pre) * dt
        ph = np.exp(np.outer(t_pre, s_c))
        vs[:n_pre] = np.real(ph @ vc)
        xs[:n_pre] = np.real(ph @ xc)
    force_in = force if not n_pre else np.vstack([np.zeros((2 * n_pre, 6)), force])
    done = n_pre
    while True:  # in chunks: Ctrl-C is taken between two compiled calls
        n1 = min(ntot, done + _RK4_CHUNK)
        with (compiled_section() if extra_force is None else contextlib.nullcontext()):
            done = integrate(kind, *mats, *ss, *conv, force_in, xs, vs, acc, z, done, n1, dt, extra_force,
                             bound)
        if done < n1 or n1 == ntot:  # diverged, or the end
            break
    if done < ntot:
        bad = [d for d in range(6) if not abs(xs[done, d]) <= bound[d]] or list(range(6))
        what = ", ".join(f"{DOF_NAMES[d]} {xs[done, d]:.3g} {'rad' if d >= 3 else 'm'} (bound {bound[d]:.3g})"
                         for d in bad)
        raise SimulationDiverged(f"the simulation diverged at t = {(done - n_pre) * dt:.4g} s ({radiation} "
                                 f"radiation memory): {what}; stopped, nothing written. Check the model's "
                                 "passivity and stability, or reduce dt")
    xs, vs, acc = xs[n_pre:], vs[n_pre:], acc[n_pre:]
    keep = slice(None, None, max(1, int(output_every)))
    time = np.arange(nsteps + 1)[keep] * dt
    units = "m (Surge, Sway, Heave), rad (Roll, Pitch, Yaw)"
    ds = xr.Dataset(
        {
            "motion": (("time", "dof"), xs[keep], {"units": units}),
            "velocity": (("time", "dof"), vs[keep], {"units": "m/s, rad/s"}),
            "acceleration": (("time", "dof"), acc[keep], {"units": "m/s^2, rad/s^2"}),
            "excitation_force": (("time", "dof"), force[::2][keep], {"units": "N (Surge, Sway, Heave), N m"}),
            "wave_elevation": (("time",), eta[::2][keep], {
                "units": "m", "long_name": "incident wave elevation at the moving origin (reference x, y)"}),
        },
        coords={"time": ("time", time, {"units": "s"}), "dof": list(DOF_NAMES)},
    )
    ds.attrs.update(convention_attributes())
    ds.attrs.update({
        "equation": "Cummins: (M + A_inf) xdd + (B_inf + B_visc) xd + int K xd + C x = F_exc",
        "radiation": radiation, "dt": dt, "duration": duration, "ramp_time": float(ramp_time),
        "forward_speed": model.forward_speed, "waves": waves.description,
        "roll_quadratic_damping": float(roll_quadratic_damping),
        "wave_energy_outside_dataset_frequencies": lost, "integrator": "RK4 fixed step",
    })
    ds.attrs.update(attrs)
    return ds


def _resistance_derivative(model: CumminsModel) -> float:
    """dR/dU of the model's hull at its speed (:mod:`~striptheory.timedomain.resistance`), 0 without the
    hull's length, draught and volume (a warning)."""
    from striptheory.timedomain.resistance import resistance_derivative

    rho = float(model.inertia[0, 0] / model.displaced_volume) if model.displaced_volume > 0 else math.nan
    try:
        return resistance_derivative(model.lpp, model.draught, model.displaced_volume, model.forward_speed,
                                     rho=rho)
    except ValueError:
        warnings.warn("no calm-water surge damping dR/dU: the dataset lacks lpp, draught or displaced_volume "
                      "(attributes); only the speed keeping holds surge", stacklevel=3)
        return 0.0


def _filtered_heading_keeping(model, waves, a_inf, stiffness, damping, fit, speed_ss, keeping, b_visc,
                              kernel=None, h=None):
    """The filtered heading/sway keeping (autopilot.design_heading_keeping) for the assembled system;
    returns (terms, attrs). Raises SystemUnstable when no candidate is stable. With ``kernel`` (the
    convolution's samples, step ``h``) a candidate must also leave the convolution model itself stable
    (stability.convolution_unstable_count)."""
    from striptheory.timedomain.stability import STABILITY_TOLERANCE, cummins_state_matrix

    def with_terms(terms):
        ss = speed_ss
        for term in list(keeping) + list(terms):
            ks = term.statespace()
            ss = ks if ss is None else _append_states(ss, ks)
        return ss

    def accept(terms):
        roots, resid = convolution_unstable_count(model.inertia, a_inf, stiffness, damping, kernel, h,
                                                  with_terms(terms))
        return roots == 0 or resid >= 0.25

    spectra, blocks = {}, {}

    def spectrum(terms):  # the eigenvalues, per decoupled block (the blocks the controller leaves alone,
        # e.g. surge-heave-pitch of a symmetric hull, are solved once)
        key = tuple(terms)
        if key not in spectra:
            mem = _combined_memory(fit, with_terms(terms), "statespace")
            big = cummins_state_matrix(model.inertia, a_inf, stiffness, damping, mem)
            parts = []
            for idx in _decoupled_blocks(big):
                sub = big[np.ix_(idx, idx)]
                bkey = (sub.shape, sub.tobytes())
                if bkey not in blocks:
                    blocks[bkey] = np.linalg.eigvals(sub)
                parts.append(blocks[bkey])
            spectra[key] = np.concatenate(parts)
        return spectra[key]

    def growth(terms):
        lam = spectrum(terms)
        rate = float(np.max(lam.real))
        return rate if rate > STABILITY_TOLERANCE * max(1.0, float(np.max(np.abs(lam)))) else 0.0

    def decay(terms):  # the slowest decay rate of the modes the controller changed (or added)
        return controller_decay_rate(spectrum([]), spectrum(terms))

    sigma = growth([])
    if sigma <= 0.0:
        return [], {"heading_keeping": "filtered autopilot: not needed (the system is stable without it)"}
    terms, effect, tried = design_heading_keeping(model, waves, sigma, stiffness[5, 5], a_inf, growth, b_visc,
                                                  accept=None if kernel is None else accept, decay=decay)
    if terms is None:
        raise SystemUnstable(f"the linear Cummins system is unstable (growth rate {sigma:+.3g} 1/s) and none "
                             f"of the {tried} filtered heading keeping designs tried makes it stable", [])
    yaw = terms[0]
    rate = decay(terms)
    attrs = {"heading_keeping": f"filtered autopilot: {yaw.describe()}",
             "heading_keeping_bandwidth": float(np.sqrt(max(yaw.k_p + stiffness[5, 5], 0.0)
                                                        / (model.inertia[5, 5] + a_inf[5, 5]))),
             "heading_keeping_filter_corner": yaw.omega_f, "heading_keeping_filter_order": yaw.order,
             "heading_keeping_notch": yaw.notch if yaw.notch else 0.0,
             "heading_keeping_notch_width": float(yaw.notch_width) if yaw.notches else 0.0,
             "heading_keeping_notch_depth": float(yaw.notch_depth) if yaw.notches else 1.0,
             "heading_keeping_stiffness": yaw.k_p, "heading_keeping_damping": yaw.k_d,
             "heading_keeping_wave_effect": effect, "heading_keeping_bare_growth_rate": sigma,
             "heading_keeping_designs_tried": tried,
             "heading_keeping_decay_rate": rate,
             "heading_keeping_settle_time": float(np.log(500.0) / rate) if rate > 0 else float("inf")}
    if yaw.notches:
        attrs["heading_keeping_notches"] = np.asarray(yaw.notches, dtype=float)
    if len(terms) > 1:
        attrs["sway_keeping_damping"] = terms[1].k_d
    return terms, attrs


def _decoupled_blocks(matrix) -> list[np.ndarray]:
    """Index sets of the connected components of the nonzero pattern of ``matrix`` (square): the matrix
    is block diagonal on them, so its eigenvalues are those of the blocks together."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    pattern = csr_matrix(np.asarray(matrix) != 0)
    n, labels = connected_components(pattern, directed=True, connection="weak")
    return [np.flatnonzero(labels == k) for k in range(n)]


def controller_decay_rate(bare, closed, rtol: float = 1e-4) -> float:
    """The slowest decay rate ``min(-Re lambda)`` [1/s] of the eigenvalues ``closed`` of the system with
    the heading keeping that do not occur among ``bare``, those of the system without it (a match:
    within ``rtol`` x max(|lambda|, 1e-3 1/s)): the modes the controller changed or added (the decay
    time of its transient, ``ln 500 / rate`` to 0.2 %); ``inf`` when none, never below 0 (a mode at the
    stability limit does not decay)."""
    bare = np.asarray(bare, dtype=complex)
    rates = []
    for lam in np.asarray(closed, dtype=complex):
        if len(bare) and np.min(np.abs(bare - lam)) <= rtol * max(abs(lam), 1e-3):
            continue
        rates.append(-lam.real)
    return max(float(min(rates)), 0.0) if rates else float("inf")


def heading_keeping_gains(inertia, added_mass_inf, stiffness, period: float,
                          damping_ratio: float = 0.7) -> tuple[float, float]:
    """Gains ``(k_psi, k_r)`` of the heading-keeping term ``N = -k_psi yaw - k_r yaw_rate``.

    ``k_psi`` cancels the model's static yaw restoring ``stiffness[Yaw, Yaw]`` when it is negative
    (with the STF speed terms: the Munk moment ``-U^2 A22_inf`` of ``C_U``) and adds ``I omega_n^2``;
    ``k_r = 2 zeta I omega_n``, ``omega_n = 2 pi / period``, ``I = (M + A_inf)_66``. Physically: an
    autopilot on a rudder (whose own lift is ignored) that holds the heading against the Munk moment,
    slow (period far above the encounter periods) so that beyond that static correction it barely acts
    at wave frequencies.
    """
    if not period > 0:
        raise InputError(f"heading_keeping period must be > 0 s, got {period}")
    if not damping_ratio >= 0:
        raise InputError(f"heading_keeping damping ratio must be >= 0, got {damping_ratio}")
    big_i = float(np.asarray(inertia)[5, 5] + np.asarray(added_mass_inf)[5, 5])
    wn = 2 * np.pi / period
    return max(0.0, -float(np.asarray(stiffness)[5, 5])) + big_i * wn**2, 2 * damping_ratio * big_i * wn


#: heading-keeping periods [s] tried, slowest first, by ``heading_keeping="auto"`` at forward speed (the
#: slowest one the system check accepts changes the wave-frequency motions least)
AUTO_HEADING_KEEPING = (120.0, 60.0, 30.0)


#: damping ratio (on the sway mass and the heading-keeping frequency) and corner (x that frequency) of
#: the low-frequency sway damping that comes with the heading keeping at forward speed
SWAY_KEEPING_DAMPING = 0.3
SWAY_KEEPING_CORNER = 2.0


def sway_keeping_statespace(inertia, added_mass_inf, period: float,
                            damping_ratio: float = SWAY_KEEPING_DAMPING, corner: float = SWAY_KEEPING_CORNER):
    """(A, B, C) of a low-pass sway damping ``Y = -c w_f / (s + w_f) v`` driven by the velocity.

    ``c = 2 zeta (M + A_inf)_22 omega_n``, ``w_f = corner omega_n``, ``omega_n = 2 pi / period`` (the
    heading keeping's). With the heading held, the strip-theory hull at speed has no sway damping at
    low frequency (no lift: B22 -> 0, and the Fn 0.2 Series 60 then has a slow sway-yaw oscillation,
    ~0.14 rad/s, that the non-passive speed memory makes grow, +0.03 1/s at T = 60 s). A real hull's
    lift (Y_v) damps it; here a damper in series with a spring (positive real, so passive), whose real
    part ``c w_f^2 / (w^2 + w_f^2)`` is below 1 % of the sway inertia ``(M + A22) w^2`` at the encounter
    frequencies (Series 60, Fn 0.2, T = 60 s: 0.75 % at 1.29 rad/s).
    """
    wn = 2 * np.pi / float(period)
    c = 2 * float(damping_ratio) * float(np.asarray(inertia)[1, 1] + np.asarray(added_mass_inf)[1, 1]) * wn
    wf = float(corner) * wn
    a = np.array([[-wf]])
    b = np.zeros((1, 6))
    b[0, 1] = wf
    cc = np.zeros((6, 1))
    cc[1, 0] = c
    return a, b, cc


def _append_states(first, second):
    """Block-diagonal union of two (A, B, C) memories driven by the velocity (their outputs add)."""
    a1, b1, c1 = first
    a2, b2, c2 = second
    n, m = a1.shape[0], a2.shape[0]
    a = np.zeros((n + m, n + m))
    a[:n, :n], a[n:, n:] = a1, a2
    return a, np.vstack([b1, b2]), np.hstack([c1, c2])


def harmonic_amplitude(time, signal, omega: float, t_start: float = 0.0) -> np.ndarray:
    """Least-squares complex amplitude Q (``signal ~ Re{Q exp(-i omega t)} + mean``) for t >= t_start.

    ``signal`` is (n_time, ...); returns the complex amplitudes of the trailing shape.
    """
    t = np.asarray(time, dtype=float)
    y = np.asarray(signal, dtype=float)
    sel = t >= t_start
    basis = np.column_stack([np.cos(omega * t[sel]), np.sin(omega * t[sel]), np.ones(sel.sum())])
    coef = np.linalg.lstsq(basis, y[sel].reshape(sel.sum(), -1), rcond=None)[0]
    # Re{Q e^{-iwt}} = Re Q cos + Im Q sin
    return (coef[0] + 1j * coef[1]).reshape(y.shape[1:])

