"""Wave excitation by strip theory: Froude-Krylov and STF or GB diffraction, any heading, forward speed.

Incident wave (per unit amplitude, :mod:`striptheory.conventions`), phases relative to the wave crest
at the reference point (x_ref, y_ref) on the waterline:

    phi0 = (-i g / w) exp(k z) exp(i k ((x - x_ref) cos b + (y - y_ref) sin b)),   p0 = rho g exp(kz) exp(...)

with w the wave (absolute) frequency; in the ship frame everything oscillates at omega_e.

Froude-Krylov: the incident pressure integrated over the mean wetted surface, section by section,
``f_s = -integral(p0 n_s dl)``. The parts that involve n_x (surge, the ``z n_x`` part of pitch and the
``-y n_x`` part of yaw) come from the longitudinal pressure gradient integrated over the volume
(Gauss: ``F1 = -integral(dp0/dx dV)``, the transom face included), the sectional area integrals
written as contour integrals ``integral(G n_z dl)`` with ``dG/dz`` = the integrand and G = 0 on z = 0.

Diffraction (STF 1970, Haskind-type relation per section): the 2-D diffraction potential phi_D with
``d phi_D/dn = -d phi0/dn`` (x-derivative of phi0 neglected, slender body) and the 2-D radiation
potential psi_s at the encounter frequency satisfy the same free-surface and radiation conditions, so
``integral(phi_D n_s dl) = -integral(psi_s d phi0/dn dl) =: g_s(x)``. The pressure
``rho (i omega_e + U d/dx) phi_D`` integrated as for radiation gives

    F_D = -rho [ integral((i omega_e D + U E)^T g dx) - U D_A^T g_A ]          (transom term g_A)

Gerritsma-Beukelman (``speed_terms="gb"``, relative-motion form): the sectional force is
``-(D/Dt)(a V_r) - b V_r`` with V_r the velocity of the section relative to the water, so the wave part is
``+(D/Dt)(a W) + b W`` with W the *equivalent water velocity* that gives the 2-D diffraction force at
zero speed, ``h W = rho g`` (``W = -i omega zeta exp(-k T*)`` in Smith's approximation; exact here, from the
same 2-D potentials). The same integration by parts gives

    F_D(gb) = F_D(stf) + rho U [ integral(E^T R g dx) - D_A^T R_A g_A ],    R = (i b / omega_e) h^{-1}

i.e. the d/dx acts on ``a W`` only, as in the GB radiation, and the two coincide at U = 0. With the GB
radiation this makes the hydrodynamic force vanish for a ship that follows a long wave (V_r -> 0).

Surge diffraction is added in :mod:`striptheory.strip.assembly` (A11 times the fluid acceleration).
For omega_e < 0 the potentials are the conjugates of those at
|omega_e| (the same physical motion with exp(+i|omega_e| t)); |omega_e| below the 2-D grid is clamped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from striptheory.errors import InputError
from striptheory.strip.model import StripModel
from striptheory.strip.radiation import strip_operators


@dataclass(frozen=True)
class IncidentWave:
    """The incident wave on the panels for one heading, shared by Froude-Krylov and diffraction.

    ``e_panel`` (n, n_s, n_p) = exp(k z + i k y sin b), ``e_y`` its exp(i k y sin b) factor,
    ``depth_integrals`` from :func:`depth_factors`; ``phase`` (n, n_s) = exp(i k ((x - x_ref) cos b
    - y_ref sin b)); ``k`` (n,), ``omega`` (n,), ``beta``, ``x_ref``, ``y_ref``.
    """

    omega: np.ndarray
    k: np.ndarray
    beta: float
    x_ref: float
    y_ref: float
    e_panel: np.ndarray
    phase: np.ndarray
    e_y: np.ndarray
    depth_integrals: tuple[np.ndarray, np.ndarray]
    #: the vertical-velocity factor where it differs from ``e_panel`` (finite depth: S(z) instead of
    #: C(z), :mod:`striptheory.finite_depth`); None: ``e_panel`` (deep water, exp(k z) for both)
    e_panel_z: np.ndarray | None = None


def depth_factors(model: StripModel, k: np.ndarray):
    """Heading-independent panel factors: exp(k z) and the depth integrals G1, G2 (n, n_s, n_p).

    ``G1 = int_0^z exp(k s) ds = expm1(kz)/k``, ``G2 = int_0^z s exp(k s) ds``.
    """
    return panel_depth_factors(model.panel_z, k)


def panel_depth_factors(panel_z: np.ndarray, k: np.ndarray):
    """:func:`depth_factors` of panels at depths ``panel_z`` (any 2-D shape) [m, <= 0]: the closed
    forms everywhere, their Taylor series where |k z| < 1e-4 (only those entries recomputed)."""
    kc = k[:, None, None]
    z = np.asarray(panel_z)[None]
    kz = kc * z
    exp_kz = np.exp(kz)
    ks = np.where(kc > 0, kc, 1.0)
    g1 = np.expm1(kz) / ks
    g2 = (z * exp_kz - g1) / ks
    small = np.abs(kz) < 1e-4
    if np.any(small):
        zs = np.broadcast_to(z, kz.shape)[small]
        ksmall = np.broadcast_to(kc, kz.shape)[small]
        g1[small] = zs + 0.5 * ksmall * zs**2
        g2[small] = 0.5 * zs**2 + ksmall * zs**3 / 3.0
    return exp_kz, (g1, g2)


def incident_wave(model: StripModel, omega, beta: float, x_ref: float, y_ref: float = 0.0,
                  factors=None, e_y: np.ndarray | None = None, fold: int = 0) -> IncidentWave:
    """Incident-wave factors on the panels (``factors`` from :func:`depth_factors` may be reused, and
    ``e_y`` = exp(i k y sin b) (n, n_s, n_p) from an earlier heading with the same sin b). ``fold``:
    the index h of the first port panel of mirror-image panels (:func:`mirror_parity`), with which
    exp(i k y sin b) is evaluated on the port panels only and conjugated for their mirrors."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    k = omega**2 / model.g
    exp_kz, depth = factors if factors is not None else depth_factors(model, k)
    if e_y is None and fold:
        arg = (k[:, None, None] * np.sin(beta)) * model.panel_y[None, :, fold:]
        e_y = np.empty(exp_kz.shape, dtype=complex)
        e_y[:, :, fold:] = np.cos(arg) + 1j * np.sin(arg)
        e_y[:, :, :fold] = np.conj(e_y[:, :, fold:][:, :, ::-1])
    elif e_y is None:
        arg = (k[:, None, None] * np.sin(beta)) * model.panel_y[None]
        e_y = np.cos(arg) + 1j * np.sin(arg)
    e_p = exp_kz * e_y
    return IncidentWave(omega, k, float(beta), float(x_ref), float(y_ref), e_p,
                        x_phase(model, omega, beta, x_ref, y_ref), e_y, depth)


def x_phase(model: StripModel, omega, beta: float, x_ref: float, y_ref: float) -> np.ndarray:
    """``exp(i k ((x - x_ref) cos b - y_ref sin b))`` (n, n_s) at the stations, k = omega^2 / g (deep
    water): the incident wave's phase of each station relative to the reference point."""
    k = np.asarray(omega, dtype=float) ** 2 / model.g
    pa = k[:, None] * ((model.x - x_ref)[None, :] * math.cos(beta) - y_ref * math.sin(beta))
    return np.cos(pa) + 1j * np.sin(pa)


def _global(model: StripModel, sectional: np.ndarray, x_ref: float) -> np.ndarray:
    """Generalised forces ``sum_s w_s D(x_s)^T f_s``: (n, n_s, 3) -> (n, 6).

    Sway -> Sway and x * Yaw, heave -> Heave and -x * Pitch, roll -> Roll (see ``strip_operators``).
    """
    w = model.weights
    wx = w * (model.x - x_ref)
    out = np.zeros(sectional.shape[:1] + (6,), dtype=sectional.dtype)
    out[:, 1] = sectional[:, :, 0] @ w
    out[:, 5] = sectional[:, :, 0] @ wx
    out[:, 2] = sectional[:, :, 1] @ w
    out[:, 4] = -(sectional[:, :, 1] @ wx)
    out[:, 3] = sectional[:, :, 2] @ w
    return out


def froude_krylov(model: StripModel, omega, beta: float, x_ref: float, y_ref: float = 0.0,
                  wave: IncidentWave | None = None) -> np.ndarray:
    """Froude-Krylov force (n, 6) per unit wave amplitude in the strip frame (origin waterline, x_ref).

    Parameters
    ----------
    omega : (n,) wave frequencies [rad/s]; beta : wave direction [rad]; x_ref, y_ref : the phase
        reference [m, x from AP]; the strip origin (moment axis) is (x_ref, 0, 0) on the centre plane,
        whatever y_ref (the rigid move to the reference point adds the y_ref lever); wave : precomputed
        :func:`incident_wave` (optional).
    """
    wave = wave or incident_wave(model, omega, beta, x_ref, y_ref)
    k, e_p, phase = wave.k, wave.e_panel, wave.phase
    el = (e_p * model.panel_length[None]).transpose(1, 0, 2)            # (n_s, n, n_p)
    f = np.matmul(el, model.panel_normal.astype(complex)).transpose(1, 0, 2)  # (n, n_s, 3)
    f *= -model.rho * model.g * phase[:, :, None]
    force = _global(model, f, x_ref)
    # longitudinal pressure gradient dp/dx = i k cos(b) p over the volume (Gauss):
    # surge F1 = -int(dp/dx dV); the z n_x part of pitch -int(z dp/dx dV); the -y n_x part of yaw
    # +int(y dp/dx dV). Area integrals as contour integrals of G n_z with dG/dz = integrand, G(z=0) = 0.
    g1, g2 = wave.depth_integrals
    ey = wave.e_y
    lnz = model.panel_length * model.panel_normal[:, :, 1]
    g1ey = g1 * ey
    s1 = np.einsum("nsp,sp->ns", g1ey, lnz)
    sz = np.einsum("nsp,sp->ns", g2 * ey, lnz)
    sy = np.einsum("nsp,sp->ns", g1ey, lnz * model.panel_y)
    dpdx = model.rho * model.g * 1j * k[:, None] * np.cos(beta) * phase * model.weights[None]
    force[:, 0] = -np.sum(dpdx * s1, axis=1)
    force[:, 4] += -np.sum(dpdx * sz, axis=1)
    force[:, 5] += np.sum(dpdx * sy, axis=1)  # about the strip origin (y = 0); the rigid move adds y_ref F1
    return force


def damping_fraction(model: StripModel) -> np.ndarray:
    """``R = (i b / omega) h^{-1}`` (n_w, n_s, 3, 3) on the 2-D grid, for the GB diffraction.

    ``R rho g`` is the damping part ``(i b / omega) W`` of the sectional force ``h W`` produced by the
    equivalent water velocity ``W = rho h^{-1} g``. Pseudo-inverse, so a null section (h = 0) gives R = 0.
    """
    h = model.h
    damp = h - h.real
    return damp @ np.linalg.pinv(h, rcond=1e-12)


def incident_normal_velocity(model: StripModel, wave: IncidentWave, fold: int = 0) -> np.ndarray:
    """``d phi0 / dn * dl`` (n, n_s, n_p) on the panels, with the x phase (strip-sense normal: n_y, n_z).

    ``fold``: the index h of the first port panel from :func:`mirror_parity` (0: none). With h > 0 the
    result is folded onto the port panels, (n, n_s, 2, h): ``[:, :, 0]`` the odd combination
    ``dphi_p - dphi_mirror(p)`` (for sway and roll), ``[:, :, 1]`` the even one (heave), as
    :func:`haskind_contraction` takes it.
    """
    omega, k, beta = wave.omega, wave.k, wave.beta
    n_y = model.panel_normal[:, :, 0]
    n_z = model.panel_normal[:, :, 1]
    amp = k * (-1j * model.g / omega)
    if wave.e_panel_z is None:
        dphi = ((amp[:, None] * wave.phase)[:, :, None] * wave.e_panel
                * ((n_z + 1j * np.sin(beta) * n_y) * model.panel_length)[None])
    else:  # finite depth: vertical velocity ~ S(z), horizontal ~ C(z)
        dphi = ((amp[:, None] * wave.phase)[:, :, None]
                * (wave.e_panel_z * n_z[None] + wave.e_panel * (1j * np.sin(beta) * n_y)[None])
                * model.panel_length[None])
    if not fold:
        return dphi
    port = dphi[:, :, fold:]
    mirror = dphi[:, :, fold - 1::-1]
    folded = np.empty(dphi.shape[:2] + (2, fold), dtype=dphi.dtype)
    np.subtract(port, mirror, out=folded[:, :, 0])
    np.add(port, mirror, out=folded[:, :, 1])
    return folded


#: parities in y of the sectional radiation potentials (sway, heave, roll)
MODE_PARITY = (-1.0, 1.0, -1.0)


def mirror_parity(model: StripModel) -> int:
    """Index ``h`` of the first port panel if every station's panels are mirror pairs in reverse order
    (panel ``h - 1 - p`` is the mirror of ``h + p``: y -> -y, same z and length, n_y -> -n_y, and the
    potentials of sway, heave and roll odd, even and odd in y to round-off,
    :func:`striptheory.strip.excitation_fast.mirror_potentials`), else 0.

    Then the Haskind sums over a station's panels fold onto the port half
    (:func:`haskind_contraction`), which halves their cost.
    """
    from striptheory.strip.excitation_fast import mirror_potentials  # the potentials' parity check

    n_p = model.panel_y.shape[1]
    if n_p % 2:
        return 0
    h = n_p // 2
    rev = slice(h - 1, None, -1)
    port = slice(h, None)
    nrm = model.panel_normal
    same = (np.array_equal(model.panel_y[:, port], -model.panel_y[:, rev])
            and np.array_equal(model.panel_z[:, port], model.panel_z[:, rev])
            and np.array_equal(model.panel_length[:, port], model.panel_length[:, rev])
            and np.array_equal(nrm[:, port, 0], -nrm[:, rev, 0])
            and np.array_equal(nrm[:, port, 1], nrm[:, rev, 1])
            and mirror_potentials(model.potential, h))
    return h if same else 0


def diffraction(model: StripModel, omega, omega_e, beta: float, forward_speed: float, x_ref: float,
                y_ref: float = 0.0, omega_floor: float | None = None,
                wave: IncidentWave | None = None, speed_terms: str = "stf",
                fraction: np.ndarray | None = None, dphi: np.ndarray | None = None,
                parity: int | None = None) -> np.ndarray:
    """Diffraction force (n, 6) per unit wave amplitude in the strip frame.

    Parameters
    ----------
    omega, omega_e : (n,) wave and signed encounter frequencies [rad/s].
    beta : wave direction [rad]; forward_speed : U [m/s]; x_ref, y_ref : phase reference [m].
    omega_floor : lowest |omega_e| at which the 2-D potentials are taken (default: grid minimum).
    wave : precomputed :func:`incident_wave` (optional).
    speed_terms : "stf" (Salvesen-Tuck-Faltinsen) or "gb" (Gerritsma-Beukelman relative motion, the
        d/dx acting on the added-mass part only; see the module docstring).
    fraction : precomputed :func:`damping_fraction` (optional, "gb" only).
    dphi : precomputed :func:`incident_normal_velocity` of ``wave`` (optional; it depends on the
        heading and the wave frequencies only, so one serves every speed), folded with ``parity``.
    parity : precomputed :func:`mirror_parity` of the model (optional).
    """
    if speed_terms not in ("stf", "gb"):
        raise InputError(f"speed_terms must be 'stf' or 'gb', got {speed_terms!r}")
    omega_e = np.atleast_1d(np.asarray(omega_e, dtype=float))
    floor = model.omega[0] if omega_floor is None else float(omega_floor)
    if dphi is None:  # the incident wave is needed only for d phi0/dn
        wave = wave or incident_wave(model, omega, beta, x_ref, y_ref)
        dphi = incident_normal_velocity(model, wave, fold=parity or 0)
    w_eff = np.maximum(np.abs(omega_e), floor)
    i, t = model.interpolation(w_eff)
    g_s = -haskind_contraction(model.potential, i, t, omega_e < 0, dphi, parity=parity)
    return diffraction_from_haskind(model, omega_e, g_s, forward_speed, x_ref, i, t,
                                    speed_terms=speed_terms, fraction=fraction)


def diffraction_from_haskind(model: StripModel, omega_e: np.ndarray, g_s: np.ndarray, forward_speed: float,
                             x_ref: float, i: np.ndarray, t: np.ndarray, speed_terms: str = "stf",
                             fraction: np.ndarray | None = None) -> np.ndarray:
    """The diffraction force (n, 6) of :func:`diffraction` from the sectional Haskind integrals
    ``g_s`` (n, n_s, 3) = ``-integral(psi_m d phi0/dn dl)`` at the signed encounter frequencies
    ``omega_e`` (``i``, ``t``: their grid interval and weight, :meth:`StripModel.interpolation` of
    ``max(|omega_e|, floor)``; for the GB fraction); ``forward_speed`` a scalar or one per case (n,)."""
    d0, d1, e = strip_operators()
    U = np.asarray(forward_speed, dtype=float)       # a scalar, or one speed per case
    u_c = U[:, None] if U.ndim else U
    if not (speed_terms == "gb" and np.any(U != 0.0)):  # STF: the station sums are all it needs
        return _force_from_station_sums(model, omega_e, g_s, U, x_ref)
    # (GB speed terms at some speed > 0 from here on)
    f_d = _global(model, 1j * omega_e[:, None, None] * g_s, x_ref)
    f_d = f_d + u_c * (np.einsum("s,nsm->nm", model.weights, g_s) @ e)  # (sum_s w_s g_s) E
    if model.transom:
        d_a = d0 + (model.x[0] - x_ref) * d1
        f_d = f_d - u_c * np.einsum("nm,mj->nj", g_s[:, 0], d_a)
    r = fraction if fraction is not None else damping_fraction(model)
    i1 = np.minimum(i + 1, model.omega.size - 1)
    r_e = r[i] * (1.0 - t)[:, None, None, None] + r[i1] * t[:, None, None, None]
    r_e = np.where((omega_e < 0)[:, None, None, None], np.conj(r_e), r_e)
    rg = np.einsum("nsjm,nsm->nsj", r_e, g_s)
    corr = np.einsum("s,nsm->nm", model.weights, rg) @ e
    if model.transom:
        corr = corr - np.einsum("nm,mj->nj", rg[:, 0], d0 + (model.x[0] - x_ref) * d1)
    f_d = f_d - u_c * corr
    return -model.rho * f_d


def _force_from_station_sums(model: StripModel, omega_e: np.ndarray, g_s: np.ndarray, U: np.ndarray,
                             x_ref: float) -> np.ndarray:
    """The STF part of :func:`diffraction_from_haskind` from the station sums ``sum_s w_s g_s`` and
    ``sum_s w_s (x_s - x_ref) g_s`` (one product over the stations) and the aftmost station (transom):
    ``-rho [integral((i omega_e D + U E)^T g dx) - U D_A^T g_A]``, D = D0 + x D1, E = -D1."""
    w2 = np.stack([model.weights, model.weights * (model.x - x_ref)], axis=1)   # (n_s, 2)
    sums = np.swapaxes(g_s, 1, 2) @ w2                                          # (n, 3, 2)
    sw, sx = sums[:, :, 0], sums[:, :, 1]
    u = U if U.ndim else np.full(omega_e.shape, float(U))
    iw = 1j * omega_e
    f = np.empty(omega_e.shape + (6,), dtype=complex)
    f[:, 0] = 0.0
    f[:, 1] = iw * sw[:, 0]
    f[:, 2] = iw * sw[:, 1]
    f[:, 3] = iw * sw[:, 2]
    f[:, 4] = -(iw * sx[:, 1]) + u * sw[:, 1]     # the speed term (sum_s w_s g_s) E, E = -D1
    f[:, 5] = iw * sx[:, 0] - u * sw[:, 0]
    if model.transom and np.any(u != 0.0):
        xa = model.x[0] - x_ref                   # - U D_A^T g_A, D_A = D0 + x_A D1
        g_a = g_s[:, 0]
        f[:, 1] -= u * g_a[:, 0]
        f[:, 2] -= u * g_a[:, 1]
        f[:, 3] -= u * g_a[:, 2]
        f[:, 4] += u * (xa * g_a[:, 1])
        f[:, 5] -= u * (xa * g_a[:, 0])
    return -model.rho * f


@njit(cache=True)
def _haskind_kernel(potential, idx, t, conj, dphi, out):  # pragma: no cover - numba
    n_grid = potential.shape[0]
    for n in range(idx.size):
        i0 = idx[n]
        i1 = min(i0 + 1, n_grid - 1)
        w0 = 1.0 - t[n]
        w1 = t[n]
        for s in range(potential.shape[1]):
            for m in range(3):
                acc = 0.0j
                for p in range(potential.shape[3]):
                    psi = w0 * potential[i0, s, m, p] + w1 * potential[i1, s, m, p]
                    if conj[n]:
                        psi = psi.conjugate()
                    acc += psi * dphi[n, s, p]
                out[n, s, m] = acc


def _fold(dphi: np.ndarray, h: int) -> np.ndarray:
    port = dphi[:, :, h:]
    mirror = dphi[:, :, h - 1::-1]
    return np.stack([port - mirror, port + mirror], axis=2)


def haskind_contraction(potential: np.ndarray, idx: np.ndarray, t: np.ndarray, conj: np.ndarray,
                        dphi: np.ndarray, parity: int | None = 0) -> np.ndarray:
    """``sum_p psi_m(w_n)[s, p] dphi[n, s, p]`` (n, n_s, 3) with psi linearly interpolated on the grid.

    ``potential`` (n_grid, n_s, 3, n_p); ``idx``, ``t`` grid interval and weight per n; ``conj``: use
    the conjugate potential (negative encounter frequency). ``parity``: the index h of the first port
    panel from :func:`mirror_parity` (0: none). With h > 0 the sum is folded onto the port panels,
    ``sum_port psi_m,p (dphi_p + s_m dphi_mirror(p))`` with the parities s_m of :data:`MODE_PARITY`
    (equal to the full sum up to round-off, half the work); ``dphi`` may then be given already folded
    (``incident_normal_velocity(..., fold=h)``).
    """
    from striptheory.interrupts import compiled_section

    out = np.empty((idx.size, potential.shape[1], 3), dtype=np.complex128)
    potential = np.ascontiguousarray(potential)
    idx = np.ascontiguousarray(idx, dtype=np.int64)
    t = np.ascontiguousarray(t, dtype=np.float64)
    conj = np.ascontiguousarray(conj, dtype=np.bool_)
    h = int(parity or 0)
    if h:
        dphi = dphi if dphi.ndim == 4 else _fold(dphi, h)
    dphi = np.ascontiguousarray(dphi, dtype=np.complex128)
    n_p = potential.shape[3] - h  # panels summed per mode (the port half when folded)
    step = max(1, HASKIND_CHUNK_WORK // max(1, potential.shape[1] * 3 * n_p))
    for lo in range(0, idx.size, step):  # cases in chunks: Ctrl-C is taken between two compiled calls
        hi = lo + step
        with compiled_section():
            if h:
                _haskind_folded_kernel(potential, h, idx[lo:hi], t[lo:hi], conj[lo:hi], dphi[lo:hi],
                                       out[lo:hi])
            else:
                _haskind_kernel(potential, idx[lo:hi], t[lo:hi], conj[lo:hi], dphi[lo:hi], out[lo:hi])
    return out


#: complex multiply-adds per compiled call of :func:`haskind_contraction` (a few ms). (No fastmath: with
#: reassociated sums the result depends, in the last bit, on which compiled layout, C or A, numba's
#: dispatcher picks, so two processes could disagree; tests/test_sweep.py wants them bit-identical.)
HASKIND_CHUNK_WORK = 2_000_000


@njit(cache=True)
def _haskind_folded_kernel(potential, h, idx, t, conj, folded, out):  # pragma: no cover - numba
    """The folded sums of :func:`haskind_contraction`, in real arithmetic (the interpolation weights
    are real: no complex promotion; the same operations, in the same order, as the complex form)."""
    n_grid = potential.shape[0]
    for n in range(idx.size):
        i0 = idx[n]
        i1 = min(i0 + 1, n_grid - 1)
        w0 = 1.0 - t[n]
        w1 = t[n]
        sign = -1.0 if conj[n] else 1.0
        for s in range(potential.shape[1]):
            for m in range(3):
                par = 1 if m == 1 else 0  # heave even, sway and roll odd in y
                acc_re = 0.0
                acc_im = 0.0
                for p in range(folded.shape[3]):
                    p0 = potential[i0, s, m, h + p]
                    p1 = potential[i1, s, m, h + p]
                    a_re = w0 * p0.real + w1 * p1.real
                    a_im = sign * (w0 * p0.imag + w1 * p1.imag)
                    d = folded[n, s, par, p]
                    acc_re += a_re * d.real - a_im * d.imag
                    acc_im += a_re * d.imag + a_im * d.real
                out[n, s, m] = complex(acc_re, acc_im)
