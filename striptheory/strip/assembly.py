"""Global hydrodynamic coefficients and wave forces for every (speed, heading, frequency).

One 2-D solution (:class:`~striptheory.strip.model.StripModel`) serves every speed and heading: the
moments of the sectional coefficients are formed once on the 2-D grid, then each (U, beta) needs only
an interpolation at its encounter frequencies and a few 6x6 products.

Everything is computed in the strip frame (origin on the waterline at x_ref, y = 0) and then moved to
the reference point by the rigid-body transformation ``A_R = T^T A_O T``, ``F_R = T^T F_O``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.strip.excitation import (
    damping_fraction,
    depth_factors,
    diffraction,
    diffraction_from_haskind,
    froude_krylov,
    incident_normal_velocity,
    mirror_parity,
    x_phase,
)
from striptheory.strip.excitation_fast import (
    COS_SIN_MAX_ARGUMENT,
    FOLDED_MODE_FACTOR,
    froude_krylov_from_sums,
    heading_excitation,
    port_layout,
    shared_excitation,
    trig_table,
)
from striptheory.strip.model import StripModel
from striptheory.strip.radiation import (
    added_mass_damping,
    impedance_operators,
    infinite_frequency_added_mass,
    radiation_moments,
)
from striptheory.strip.restoring import rigid_transform, section_hydrostatics
from striptheory.strip.surge import surge_radiation


@dataclass(frozen=True)
class StripCoefficients:
    """Coefficients about the reference point for a grid of (U, beta, omega).

    Attributes
    ----------
    omega : (n_w,) wave frequencies; wave_direction : (n_b,) [rad]; forward_speed : (n_u,) [m/s].
    encounter_omega : (n_u, n_b, n_w) signed encounter frequencies [rad/s].
    omega_effective : (n_u, n_b, n_w) positive frequency at which the 2-D data were taken
        (``max(|omega_e|, floor)``).
    added_mass, radiation_damping : (n_u, n_b, n_w, 6, 6), ``[..., i, j]`` = force in mode i due to mode j.
    froude_krylov, diffraction : (n_u, n_b, n_w, 6) complex, per unit wave amplitude.
    added_mass_inf : (6, 6).
    reference_point : (3,) hydro frame (x from AP, y, z from waterline).
    """

    omega: np.ndarray
    wave_direction: np.ndarray
    forward_speed: np.ndarray
    encounter_omega: np.ndarray
    omega_effective: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    froude_krylov: np.ndarray
    diffraction: np.ndarray
    added_mass_inf: np.ndarray
    reference_point: np.ndarray


def strip_coefficients(model: StripModel, omega, wave_direction, forward_speed, reference_point, *,
                       surge_added_mass: float = 0.0, surge_damping: str = "haskind",
                       speed_terms: str = "stf",
                       omega_floor: float | None = None,
                       progress: Callable[[int], None] | None = None,
                       water_depth: float = np.inf, surge_pair=None) -> StripCoefficients:
    """A, B, Froude-Krylov and diffraction forces about ``reference_point`` for all (U, beta, omega).

    Parameters
    ----------
    model : the 2-D solution along the ship.
    omega : (n_w,) wave frequencies [rad/s]; wave_direction : (n_b,) [rad]; forward_speed : (n_u,) [m/s].
    reference_point : (3,) in the hydro frame [m] (x from AP, y, z from waterline); the strip frame has
        its origin at (x_ref, 0, 0) and the wave phase reference is (x_ref, y_ref).
    surge_added_mass : A11(0) [kg], the zero-frequency (rigid-wall, double-body) surge added mass.
    surge_damping : "haskind" (default): B11 from the surge exciting force by Newman's 3-D Haskind
        relation and A11(omega) from B11 by the Kramers-Kronig relation anchored at A11(0)
        (:func:`striptheory.strip.surge.surge_radiation`), both zero-speed functions taken at the
        encounter frequency, A(inf) with A11(inf); "none": B11 = 0 and A11 = A11(0) at all frequencies.
    speed_terms : "stf" or "gb": radiation (:mod:`striptheory.strip.radiation`) and diffraction
        (:mod:`striptheory.strip.excitation`) from the same sectional force.
    omega_floor : lowest |omega_e| for the 2-D data (default: the grid minimum).
    progress : called with the number of (U, beta) pairs done since the last call (a large sweep in
        frequency blocks: their share as the blocks are done, whole pairs, so the calls sum to the pairs).
    water_depth : h [m]; finite: the finite-depth incident wave (wave number, encounter frequency,
        Froude-Krylov pressure and the diffraction forcing, :mod:`striptheory.finite_depth`); the 2-D
        potentials are those of the model's section solver (finite depth if the model was built with
        ``water_depth``, :func:`striptheory.api.build_strip_model`).
    surge_pair : :func:`striptheory.strip.surge.surge_radiation` of ``model``, ``surge_added_mass`` and
        ``surge_damping`` if already computed (it depends on the hull's geometry only), else None.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    betas = np.atleast_1d(np.asarray(wave_direction, dtype=float))
    speeds = np.atleast_1d(np.asarray(forward_speed, dtype=float))
    ref = np.asarray(reference_point, dtype=float)
    x_ref, y_ref = float(ref[0]), float(ref[1])
    t = rigid_transform([x_ref, 0.0, 0.0], ref)
    moments = radiation_moments(model, x_ref, speed_terms)
    finite = bool(np.isfinite(water_depth))
    if finite:
        from striptheory.waves import finite_depth_wave_number
        k = np.asarray(finite_depth_wave_number(omega, water_depth, model.g), dtype=float)
    else:
        k = omega**2 / model.g
    n_u, n_b, n_w = speeds.size, betas.size, omega.size
    am = np.empty((n_u, n_b, n_w, 6, 6))
    bd = np.empty((n_u, n_b, n_w, 6, 6))
    fk = np.empty((n_u, n_b, n_w, 6), dtype=complex)
    fd = np.empty((n_u, n_b, n_w, 6), dtype=complex)
    we = np.empty((n_u, n_b, n_w))
    weff = np.empty((n_u, n_b, n_w))
    fraction = damping_fraction(model) if speed_terms == "gb" else None
    volume = section_hydrostatics(model)["volume"]
    surge_ratio = surge_added_mass / (model.rho * volume) if volume > 0 else 0.0
    if surge_damping != "none" and not surge_added_mass > 0:
        raise InputError(f"surge_damping={surge_damping!r} needs the zero-frequency surge added mass "
                         f"A11(0) > 0 (it anchors the Kramers-Kronig pair), got {surge_added_mass!r}")
    surge = surge_pair if surge_pair is not None else surge_radiation(model, surge_added_mass, surge_damping)
    floor = model.omega[0] if omega_floor is None else float(omega_floor)
    for ib, b in enumerate(betas):
        for iu, u in enumerate(speeds):
            we[iu, ib] = omega - k * u * np.cos(b)
    weff[:] = np.maximum(np.abs(we), floor)
    # the surge pair at every encounter frequency at once (many coincide: all headings at U = 0)
    a11, b11 = _surge_at(surge, weff)
    # radiation: the impedance operators on the 2-D grid moved to the reference point once, then every
    # (U, beta, omega) by one interpolation; the surge pair enters as A11, B11 times T^T e1 e1^T T
    ops = t.T @ impedance_operators(model, moments) @ t
    surge_dyad = np.outer(t[0], t[0])
    for iu, u in enumerate(speeds):
        a_u, b_u, _ = added_mass_damping(model, ops, we[iu].ravel(), u, omega_floor)
        am[iu] = (a_u + a11[iu].reshape(-1, 1, 1) * surge_dyad).reshape(n_b, n_w, 6, 6)
        bd[iu] = (b_u + b11[iu].reshape(-1, 1, 1) * surge_dyad).reshape(n_b, n_w, 6, 6)
    parity = mirror_parity(model)
    shared = (not finite and parity and np.max(k, initial=0.0) * np.max(np.abs(model.panel_y), initial=0.0)
              <= COS_SIN_MAX_ARGUMENT)
    if shared:  # deep water, mirror-image panels: the work shared by sin b
        _excitation_by_sine(model, omega, betas, speeds, we, weff, x_ref, y_ref, t, parity, speed_terms,
                            fraction, surge_ratio, fk, fd, progress)
    else:
        _excitation_by_heading(model, omega, betas, speeds, we, x_ref, y_ref, t, parity, speed_terms,
                               fraction, surge_ratio, omega_floor, water_depth, fk, fd, progress)
    a_inf = infinite_frequency_added_mass(moments)
    a_inf[0, 0] += surge.added_mass_inf
    a_inf = t.T @ a_inf @ t
    return StripCoefficients(omega=omega, wave_direction=betas, forward_speed=speeds, encounter_omega=we,
                             omega_effective=weff, added_mass=am, radiation_damping=bd, froude_krylov=fk,
                             diffraction=fd, added_mass_inf=a_inf, reference_point=ref)


def _sine_keys(betas: np.ndarray) -> np.ndarray:
    """sin b of each heading rounded to 14 digits: b and pi - b (equal sin b to round-off) get the same
    key, so that the heading-independent work of a sin b is done once for both."""
    return np.round(np.sin(betas), 14)


def _surge_diffraction(fk_surge, w_e, omega, surge_ratio):
    """Surge diffraction force: added mass times the (encounter-frequency) fluid acceleration, i.e. the
    Froude-Krylov surge force ``fk_surge`` scaled by A11 / (rho V) (``surge_ratio``) and omega_e / omega
    (G.I. Taylor / Morison); A11 is the zero-frequency value, the long-wave limit in which the Taylor
    term is exact (docs/strip_theory.md, "Causal surge added mass")."""
    return surge_ratio * (w_e / omega) * fk_surge


def _excitation_by_heading(model, omega, betas, speeds, we, x_ref, y_ref, t, parity, speed_terms, fraction,
                           surge_ratio, omega_floor, water_depth, fk, fd, progress) -> None:
    """Froude-Krylov and diffraction forces heading by heading (finite depth, or panels that are not
    mirror pairs), into ``fk``, ``fd`` (n_u, n_b, n_w, 6)."""
    finite = bool(np.isfinite(water_depth))
    if finite:
        from striptheory.finite_depth import incident_wave as finite_depth_wave
    n_b = betas.size
    factors = None if finite else depth_factors(model, omega**2 / model.g)
    # cos, sin of k y sin b: b and pi - b share them; the headings taken in the order of sin b, so that
    # only one table is kept at a time
    sines = _sine_keys(betas).tolist()
    trig_key, trig = None, None
    for ib in sorted(range(n_b), key=lambda i: sines[i]):
        b = betas[ib]
        if finite:
            wave = finite_depth_wave(model, omega, b, x_ref, y_ref, water_depth)
            fk_strip = froude_krylov(model, omega, b, x_ref, y_ref, wave=wave)
            dphi = incident_normal_velocity(model, wave, fold=parity)
        else:  # deep water: the incident wave, Froude-Krylov and d phi0/dn in one compiled pass
            wave = None
            if sines[ib] != trig_key:
                trig_key, trig = sines[ib], trig_table(model, omega, b, parity)
            fk_strip, dphi = heading_excitation(model, omega, b, x_ref, y_ref, factors, fold=parity,
                                                trig=trig)
        fk_b = fk_strip @ t
        for iu, u in enumerate(speeds):
            w_e = we[iu, ib]
            fk[iu, ib] = fk_b
            fd_strip = diffraction(model, omega, w_e, b, u, x_ref, y_ref, omega_floor, wave=wave,
                                   speed_terms=speed_terms, fraction=fraction, dphi=dphi, parity=parity)
            fd_strip[:, 0] = _surge_diffraction(fk_strip[:, 0], w_e, omega, surge_ratio)
            fd[iu, ib] = fd_strip @ t
            if progress is not None:
                progress(1)


def _excitation_by_sine(model, omega, betas, speeds, we, weff, x_ref, y_ref, t, parity, speed_terms,
                        fraction, surge_ratio, fk, fd, progress) -> None:
    """Froude-Krylov and diffraction forces in deep water on mirror-image panels, into ``fk``, ``fd``.

    The headings are taken by sin b (b and pi - b share it): the panel sums and the real weights of
    the folded normal velocity once per sin b, the Haskind sums once per (wave frequency, 2-D grid
    frequency) pair that some heading and speed of that sin b interpolates from (at U = 0 both
    headings and, at 90 deg, every speed share them), all in one compiled pass
    (:func:`striptheory.strip.excitation_fast.shared_excitation`); then per heading, all speeds at
    once, the linear interpolation of those sums, the x phase and the strip integration
    (:func:`striptheory.strip.excitation.diffraction_from_haskind`). Equal to the heading-by-heading
    formulation up to round-off (tests/test_strip_fast_paths.py).
    """
    n_grid = model.omega.size
    n_w = omega.size
    n_s = model.x.size
    k = omega**2 / model.g
    amp = k * (-1j * model.g / omega)
    idx, tt = model.interpolation(weff)                       # (n_u, n_b, n_w)
    idx1 = np.minimum(idx + 1, n_grid - 1)
    row = np.arange(n_w) * n_grid
    lo_key = np.where(tt == 1.0, idx1, idx) + row             # a zero weight shares the other point's sum
    hi_key = np.where(tt == 0.0, idx, idx1) + row
    sines = _sine_keys(betas)
    classes = []
    for sin_b in np.unique(sines):
        members = np.flatnonzero(sines == sin_b)
        keys, inverse = np.unique(np.stack([lo_key[:, members], hi_key[:, members]]), return_inverse=True)
        classes.append((members, keys, inverse.reshape((2, speeds.size, members.size, n_w))))
    class_sines = [float(np.sin(betas[m[0]])) for m, _, _ in classes]
    layout = port_layout(model, parity)
    # wave frequencies in blocks: the pair sums of a block at most SHARED_BLOCK_BYTES
    per_frequency = (sum(kc.size for _, kc, _ in classes) / n_w * n_s * 3 * 16
                     + len(classes) * 6 * n_s * 8)
    block = max(1, int(SHARED_BLOCK_BYTES // max(per_frequency, 1.0)))
    # progress in (U, beta) pairs, as the frequency blocks and their headings are done: after heading
    # number `done` of the block [lo, hi), floor(pairs (lo + (hi - lo) done / n_b) / n_w) in all
    n_b = betas.size
    pairs_all, reported = n_b * speeds.size, 0
    for lo in range(0, n_w, block):
        hi = min(lo + block, n_w)
        part = slice(lo, hi)
        spans = [np.searchsorted(kc, [lo * n_grid, hi * n_grid]) for _, kc, _ in classes]
        block_keys = [kc[a:b] - lo * n_grid for (_, kc, _), (a, b) in zip(classes, spans, strict=True)]
        all_sums, all_pairs = shared_excitation(model, omega[part], class_sines, block_keys, parity, layout)
        done = 0
        for (members, _, inverse), (first, _), sums, pairs in zip(classes, spans, all_sums, all_pairs,
                                                                  strict=True):
            for jb, ib in enumerate(members):
                _heading_block(model, omega[part], amp[part], float(betas[ib]), speeds, we[:, ib, part],
                               idx[:, ib, part], tt[:, ib, part], inverse[:, :, jb, part] - first, sums,
                               pairs, x_ref, y_ref, t, speed_terms, fraction, surge_ratio, fk[:, ib, part],
                               fd[:, ib, part])
                done += 1
                if progress is not None:
                    target = pairs_all * (lo * n_b + (hi - lo) * done) // (n_w * n_b)
                    if target > reported:
                        progress(target - reported)
                        reported = target


def _heading_block(model, omega, amp, b, speeds, w_e, idx, tt, inverse, sums, pairs, x_ref, y_ref, t,
                   speed_terms, fraction, surge_ratio, fk, fd) -> None:
    """Froude-Krylov and diffraction forces of one heading, all speeds, at the wave frequencies of a
    block (views into the outputs ``fk``, ``fd`` (n_u, n, 6)) from its sin b's panel sums and pair sums
    (``inverse`` (2, n_u, n): the pairs of the lower and upper grid frequency of each case)."""
    n_w, n_s = omega.size, model.x.size
    phase = x_phase(model, omega, b, x_ref, y_ref)
    fk_strip = froude_krylov_from_sums(model, omega, b, sums, phase, x_ref)
    factor = -(amp[:, None] * phase)[:, :, None] * FOLDED_MODE_FACTOR
    w1 = tt[:, :, None, None]
    sums_e = (1.0 - w1) * pairs[inverse[0]] + w1 * pairs[inverse[1]]
    neg = w_e < 0
    if np.any(neg):
        sums_e[neg] = np.conj(sums_e[neg])
    fd_strip = diffraction_from_haskind(model, w_e.ravel(), (factor * sums_e).reshape(-1, n_s, 3),
                                        np.repeat(speeds, n_w), x_ref, idx.ravel(), tt.ravel(),
                                        speed_terms=speed_terms, fraction=fraction)
    fd_strip = fd_strip.reshape(speeds.size, n_w, 6)
    fd_strip[:, :, 0] = _surge_diffraction(fk_strip[:, 0], w_e, omega, surge_ratio)
    fk[...] = fk_strip @ t
    fd[...] = fd_strip @ t


#: bytes of the Haskind pair sums held at a time by :func:`_excitation_by_sine` (its frequency blocks)
SHARED_BLOCK_BYTES = 64e6


#: rows per block of the Kramers-Kronig evaluation (bounds its (rows, quadrature nodes) temporaries)
SURGE_BLOCK = 512


def _surge_at(surge, w_eff: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A11 and B11 of the surge pair at the frequencies ``w_eff`` (any shape), each distinct value once."""
    uniq, inverse = np.unique(w_eff, return_inverse=True)
    a = np.empty(uniq.size)
    for lo in range(0, uniq.size, SURGE_BLOCK):
        a[lo:lo + SURGE_BLOCK] = surge.added_mass_at(uniq[lo:lo + SURGE_BLOCK])
    b = surge.damping_at(uniq)
    return a[inverse].reshape(w_eff.shape), b[inverse].reshape(w_eff.shape)
