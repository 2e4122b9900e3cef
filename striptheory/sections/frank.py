"""Frank (1967) close-fit method: pulsating sources of constant strength on straight panels.

The section (both sides) is panelled (:mod:`striptheory.sections.panels`); the potential is a
distribution of free-surface sources (:mod:`striptheory.sections.green`) of constant strength per
panel, with the port/starboard symmetry used to halve the system: the source strengths are even in
y for heave and odd in y for sway and roll. Collocation at the panel mid-points gives, for a
field point P on panel i,

    pi sigma_i + sum_j sigma_j d/dn_i int_j G dl = V_n(P)      (normal out of the body)

and the potential ``phi(P) = sum_j sigma_j int_j G dl``. With ``irregular="lid"`` extra sources
of constant strength are put on the interior waterplane (z = 0, |y| < B/2) and the interior
potential is required to vanish at the lid mid-points; this removes the irregular frequencies (see
docs/sections_frank.md). The infinite-frequency problem uses G = ln r1 - ln r2 (phi = 0 on z = 0).

Radiation forces follow :mod:`striptheory.sections.base`:
``a_kj + i b_kj / omega = -rho int phi_j n_k dl``.

Far-field wave amplitudes: ``phi_j ~ H_j^{+-} exp(K z + i K |y|)`` for y -> +-inf with
``H^+ = -2 pi i sum sigma int exp(K (zeta - i eta)) dl``; the wave amplitude per unit *displacement*
amplitude of mode j is ``A_j^{+-} = K H_j^{+-}``, and energy conservation gives
``b_kj = rho g^2 / (2 omega^3) Re sum_{+-} A_k^{+-} conj(A_j^{+-})``.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
from numba import njit

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour, SectionHydrodynamics
from striptheory.sections.frank_fast import frank_fast_frequencies, frank_fast_setup, lid_weight, rankine_hull
from striptheory.sections.green import expe1_table, wave_panel, wave_vertex_values
from striptheory.sections.panels import HalfPanels, keel_cosine_weight, panel_contour

IRREGULAR_OPTIONS: tuple[str, ...] = ("auto", "lid", "none")
#: With ``irregular="auto"`` the lid is used from LID_SAFETY times the lower bound of the first
#: irregular wave number (:func:`lid_wave_number`); from LID_BLEND times it up to there the plain and
#: the lid solutions are blended smoothly (they differ by the discretisation error, up to ~1 %).
LID_SAFETY = 0.7
LID_BLEND = 0.5


@njit(cache=True)
def _wave_rows(py, pz, kk, s, vy, vz, lid_y, n_lid, fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml):
    """Wave-part influence (potential, y- and z-gradient; complex) of all unknowns on field point P."""
    n = vy.size - 1
    wave_vertex_values(py, pz, vy, vz, kk, fh, eh, lh)
    wave_vertex_values(py, pz, -vy, vz, kk, fm, em, lm)
    if n_lid > 0:
        zl = np.zeros(lid_y.size)
        wave_vertex_values(py, pz, lid_y, zl, kk, fl, el, ll)
        wave_vertex_values(py, pz, -lid_y, zl, kk, fml, eml, lml)
    rows = np.empty((1, 3, n + n_lid), dtype=np.complex128)
    wave_panel_rows(vy, vz, n_lid, kk, fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml, s, False, rows)
    return rows[0, 0], rows[0, 1], rows[0, 2]


@njit(cache=True)
def wave_panel_rows(vy, vz, n_lid, kk, fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml, s, both, rows):
    """The panel integrals of the wave part from the vertex values (``fh, eh, lh`` of the hull panels,
    ``fm, em, lm`` of their mirrors, ``fl ...`` and ``fml ...`` of the lid panels and their mirrors, as
    :func:`striptheory.sections.green.wave_vertex_values` gives them): ``rows[0, r, j]`` (r: potential,
    d/dy, d/dz) of the parity ``s``, or with ``both`` the symmetric (s = +1) in ``rows[0]`` and the
    antisymmetric (s = -1) in ``rows[1]``."""
    n = vy.size - 1
    for j in range(n + n_lid):
        if j < n:
            dy = vy[j + 1] - vy[j]
            dz = vz[j + 1] - vz[j]
            ln = math.hypot(dy, dz)
            c = complex(dz / ln, -dy / ln)
            cm = complex(dz / ln, dy / ln)
            a = wave_panel(fh[j], fh[j + 1], eh[j], eh[j + 1], lh[j], lh[j + 1], c, kk)
            b = wave_panel(fm[j], fm[j + 1], em[j], em[j + 1], lm[j], lm[j + 1], cm, kk)
        else:
            i = j - n
            a = wave_panel(fl[i], fl[i + 1], el[i], el[i + 1], ll[i], ll[i + 1], complex(0.0, -1.0), kk)
            b = wave_panel(fml[i], fml[i + 1], eml[i], eml[i + 1], lml[i], lml[i + 1], complex(0.0, 1.0), kk)
        for r in range(3):
            if both:
                rows[0, r, j] = complex(a[2 * r] + b[2 * r], a[2 * r + 1] + b[2 * r + 1])
                rows[1, r, j] = complex(a[2 * r] - b[2 * r], a[2 * r + 1] - b[2 * r + 1])
            else:
                rows[0, r, j] = complex(a[2 * r] + s * b[2 * r], a[2 * r + 1] + s * b[2 * r + 1])


@njit(cache=True)
def panel_frame(vy, vz, lid_y):
    """Mid-points ``my, mz``, unit normals ``lny, lnz`` (out of the body) and lengths ``plen`` of the
    port hull panels, and the lid mid-points ``lmy``."""
    n = vy.size - 1
    my = 0.5 * (vy[1:] + vy[:-1])
    mz = 0.5 * (vz[1:] + vz[:-1])
    lny = np.empty(n)
    lnz = np.empty(n)
    plen = np.empty(n)
    for i in range(n):
        dy = vy[i + 1] - vy[i]
        dz = vz[i + 1] - vz[i]
        plen[i] = math.hypot(dy, dz)
        lny[i] = dz / plen[i]
        lnz[i] = -dy / plen[i]
    lmy = 0.5 * (lid_y[1:] + lid_y[:-1])
    return my, mz, lny, lnz, plen, lmy


@njit(cache=True)
def wave_row_buffers(n, nl1):
    """The 12 work vectors of :func:`_wave_rows` (6 for the n + 1 hull vertices, 6 for the nl1 lid
    vertices)."""
    h = [np.empty(n + 1, dtype=np.complex128) for _ in range(6)]
    li = [np.empty(nl1, dtype=np.complex128) for _ in range(6)]
    return h[0], h[1], h[2], h[3], h[4], h[5], li[0], li[1], li[2], li[3], li[4], li[5]


@njit(cache=True)
def hull_row(amat, pmat, i, pot, gy, gz, lny_i, lnz_i, nu, prank, drank):
    """Row i (a hull mid-point) of the normal-velocity (``amat``) and potential (``pmat``) matrices:
    the wave part from :func:`_wave_rows` plus the Rankine part on the hull unknowns."""
    for j in range(nu):
        amat[i, j] = gy[j] * lny_i + gz[j] * lnz_i
        pmat[i, j] = pot[j]
    for j in range(prank.shape[1]):
        amat[i, j] += drank[i, j]
        pmat[i, j] += prank[i, j]


@njit(cache=True)
def lid_row(amat, row, kk, pot, nu):
    """Row of an interior rigid-lid point: phi_z(z = 0-) = K phi - 2 pi mu = 0 at the lid mid-point
    (``row`` = n + lid panel index)."""
    for j in range(nu):
        amat[row, j] = kk * pot[j]
    amat[row, row] -= 2.0 * math.pi


@njit(cache=True)
def frank_kernel(vy, vz, curv, lid_y, use_lid, kks, s, rhs):
    """Solve the symmetric (s = +1) or antisymmetric (s = -1) Frank problem at each wave number.

    Parameters
    ----------
    vy, vz : (n + 1,) port hull vertices, keel -> waterline.
    lid_y : (n_lid + 1,) port lid vertices on z = 0 (used if ``use_lid``).
    kks : (n_w,) wave numbers K = omega^2 / g (> 0).
    s : +1.0 or -1.0, parity of the source strengths in y.
    rhs : (n, n_r) complex normal velocities at the port mid-points (n_r right-hand sides).

    Returns
    -------
    phi : (n_w, n, n_r) complex potential at the port mid-points.
    hplus : (n_w, n_r) complex far-field coefficient H^+ (phi ~ H^+ exp(K z + i K y), y -> +inf).
    """
    n = vy.size - 1
    n_lid = lid_y.size - 1 if use_lid else 0
    nu = n + n_lid
    n_r = rhs.shape[1]
    n_w = kks.size
    prank, drank = rankine_hull(vy, vz, s, curv)
    my, mz, lny, lnz, plen, lmy = panel_frame(vy, vz, lid_y)
    fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml = wave_row_buffers(n, lid_y.size)
    phi = np.zeros((n_w, n, n_r), dtype=np.complex128)
    hplus = np.zeros((n_w, n_r), dtype=np.complex128)
    amat = np.zeros((nu, nu), dtype=np.complex128)
    pmat = np.zeros((n, nu), dtype=np.complex128)
    b = np.zeros((nu, n_r), dtype=np.complex128)
    ffar = np.zeros(nu, dtype=np.complex128)
    for w in range(n_w):
        kk = kks[w]
        for i in range(n):
            pot, gy, gz = _wave_rows(my[i], mz[i], kk, s, vy, vz, lid_y, n_lid,
                                     fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml)
            hull_row(amat, pmat, i, pot, gy, gz, lny[i], lnz[i], nu, prank, drank)
        for i in range(n_lid):
            pot, gy, gz = _wave_rows(lmy[i], 0.0, kk, s, vy, vz, lid_y, n_lid,
                                     fh, eh, lh, fm, em, lm, fl, el, ll, fml, eml, lml)
            lid_row(amat, n + i, kk, pot, nu)
        b[:, :] = 0.0
        b[:n, :] = rhs
        sigma = np.linalg.solve(amat, b)
        for i in range(n):
            for r in range(n_r):
                acc = 0j
                for j in range(nu):
                    acc += pmat[i, j] * sigma[j, r]
                phi[w, i, r] = acc
        # far field: int_j exp(K (zeta - i eta)) dl over panel j and s * its mirror image
        for j in range(n):
            dy = vy[j + 1] - vy[j]
            dz = vz[j + 1] - vz[j]
            c = complex(dz, -dy) / plen[j]
            e0 = np.exp(kk * complex(vz[j], -vy[j]))
            e1_ = np.exp(kk * complex(vz[j + 1], -vy[j + 1]))
            ej = (e1_ - e0) / (kk * c)
            ffar[j] = ej + s * ej.conjugate()
        for j in range(n_lid):
            e0 = np.exp(complex(0.0, -kk * lid_y[j]))
            e1_ = np.exp(complex(0.0, -kk * lid_y[j + 1]))
            ej = (e1_ - e0) / (kk * complex(0.0, -1.0))
            ffar[n + j] = ej + s * ej.conjugate()
        for r in range(n_r):
            acc = 0j
            for j in range(nu):
                acc += ffar[j] * sigma[j, r]
            hplus[w, r] = complex(0.0, -2.0 * math.pi) * acc
    return phi, hplus


@njit(cache=True)
def frank_kernel_inf(vy, vz, curv, s, rhs):
    """Infinite-frequency problem (G = ln r1 - ln r2): potential (n, n_r) at the port mid-points."""
    prank, drank = rankine_hull(vy, vz, s, curv)
    sigma = np.linalg.solve(drank, rhs)
    return prank @ sigma


def _port_normals(panels: HalfPanels) -> np.ndarray:
    """(n, 3) generalised normals (sway, heave, roll) of the port panels, out of the body."""
    nrm = panels.normal
    y, z = panels.mid_y, panels.mid_z
    return np.column_stack([nrm[:, 0], nrm[:, 1], y * nrm[:, 1] - z * nrm[:, 0]])


#: sign of the sway, heave and roll normals of a starboard panel against its port mirror image
_STARBOARD = np.array([-1.0, 1.0, -1.0])


def _full_panels(panels: HalfPanels, nrm: np.ndarray, length: np.ndarray):
    """Full-contour panel data (y, z, length, generalised normals (n_p, 3)), starboard first, from the
    port normals ``nrm`` (:func:`_port_normals`) and panel lengths already at hand: the starboard panels
    are the port ones mirrored, their sway and roll normals of opposite sign."""
    y, z = panels.mid_y, panels.mid_z
    ys = np.concatenate([-y[::-1], y])
    zs = np.concatenate([z[::-1], z])
    ls = np.concatenate([length[::-1], length])
    nfull = np.concatenate([nrm[::-1] * _STARBOARD, nrm])
    return ys, zs, ls, nfull


def _check_omega(omega, name: str) -> np.ndarray:
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    if om.ndim != 1 or om.size == 0 or not np.all(np.isfinite(om)) or np.any(om <= 0.0):
        raise InputError(f"{name}: omega must be a 1-D array of positive finite frequencies [rad/s]")
    return om


def lid_wave_number(contour: SectionContour, safety: float = LID_SAFETY) -> float:
    """Wave number [1/m] from which ``irregular="auto"`` uses the lid: ``safety`` times a lower bound of
    the first irregular wave number of the section.

    The irregular wave numbers are the eigenvalues K of the interior problem ``phi = 0`` on the hull,
    ``phi_z = K phi`` on the interior waterplane. By the Rayleigh quotient
    ``K = min int |grad phi|^2 / int_lid phi^2`` and domain monotonicity (a trial function of the section,
    extended by zero, is one of any larger domain with the same or a longer lid), the first eigenvalue of
    the bounding rectangle (beam B = 2 max y, draught T) is a lower bound:
    ``K_1 >= (pi / B) coth(pi T / B)``.
    """
    return _lid_wave_number(2.0 * float(np.max(contour.y)), contour.draught, safety)


def _lid_wave_number(beam: float, draught: float, safety: float) -> float:
    """:func:`lid_wave_number` of a section of beam ``beam`` and draught ``draught``."""
    return safety * (math.pi / beam) / math.tanh(math.pi * draught / beam)


def solve_half(
    panels: HalfPanels,
    wave_numbers: np.ndarray,
    parity: int,
    rhs: np.ndarray,
    irregular: str,
    curv: np.ndarray,
):
    """Reference path: solve the symmetric (parity +1) or antisymmetric (-1) problem for port normal
    velocities ``rhs``, lid at all wave numbers if ``irregular == "lid"``.

    Returns (phi (n_w, n, n_r) at the port mid-points, H^+ (n_w, n_r)).
    """
    rhs = np.ascontiguousarray(np.asarray(rhs, dtype=np.complex128).reshape(panels.n, -1))
    return frank_kernel(
        panels.vy, panels.vz, curv, panels.lid_y, irregular == "lid",
        np.ascontiguousarray(wave_numbers, dtype=float), float(parity), rhs,
    )


def solve_both(panels, wave_numbers, rhs_s, rhs_a, lid_from, curv, kernel="fast", setup=None):
    """Even and odd problems at all wave numbers with the lid blend ``lid_from = (lid_on, lid_full)``
    (see :func:`~striptheory.sections.frank_fast.frank_fast_kernel`).

    ``rhs_s``, ``rhs_a``: (n, n_r) or (n_w, n, n_r) port normal velocities. ``kernel="fast"`` uses
    :func:`~striptheory.sections.frank_fast.frank_fast_kernel`, ``"reference"`` the per-parity
    :func:`frank_kernel` with the reference E1 (for verification). Returns
    (phi_s, phi_a (n_w, n, n_r), h_s, h_a (n_w, n_r), lid weight (n_w,), phi_inf_s, phi_inf_a (n, n_r):
    the K -> inf potentials for the first right-hand sides). ``setup``: the
    :func:`~striptheory.sections.frank_fast.frank_fast_setup` result of these panels and first
    right-hand sides if already at hand (fast kernel only), or a list that receives it.
    """
    kk = np.ascontiguousarray(wave_numbers, dtype=float)
    n = panels.n

    def prep(r):
        r = np.asarray(r, dtype=np.complex128)
        return np.ascontiguousarray(r.reshape(n, -1)[None] if r.ndim < 3 else r)

    rs, ra = prep(rhs_s), prep(rhs_a)
    if kernel == "fast":
        return _solve_fast(panels, kk, rs, ra, lid_from, curv, setup)
    if kernel != "reference":
        raise InputError(f"kernel must be 'fast' or 'reference', got {kernel!r}")
    inf_s = np.column_stack([frank_kernel_inf(panels.vy, panels.vz, curv, 1.0, np.ascontiguousarray(part))
                             for part in (rs[0].real, rs[0].imag)])
    inf_a = np.column_stack([frank_kernel_inf(panels.vy, panels.vz, curv, -1.0, np.ascontiguousarray(part))
                             for part in (ra[0].real, ra[0].imag)])
    m_s, m_a = rs.shape[2], ra.shape[2]
    inf_s = inf_s[:, :m_s] + 1j * inf_s[:, m_s:]
    inf_a = inf_a[:, :m_a] + 1j * inf_a[:, m_a:]
    weight = np.array([lid_weight(k, *lid_from) for k in kk])
    if rs.shape[0] == 1 and ra.shape[0] == 1 and (np.all(weight == 0.0) or np.all(weight == 1.0)):
        mode = "lid" if weight[0] == 1.0 else "none"  # one call per parity, as the original solver
        ps, hs = solve_half(panels, kk, +1, rs[0], mode, curv)
        pa, ha = solve_half(panels, kk, -1, ra[0], mode, curv)
        return ps, pa, hs, ha, weight, inf_s, inf_a
    phi_s = np.zeros((kk.size, n, rs.shape[2]), dtype=complex)
    phi_a = np.zeros((kk.size, n, ra.shape[2]), dtype=complex)
    h_s = np.zeros((kk.size, rs.shape[2]), dtype=complex)
    h_a = np.zeros((kk.size, ra.shape[2]), dtype=complex)
    for w in range(kk.size):
        for mode, c in (("none", 1.0 - weight[w]), ("lid", weight[w])):
            if c == 0.0:
                continue
            ps, hs = solve_half(panels, kk[w:w + 1], +1, rs[w if rs.shape[0] > 1 else 0], mode, curv)
            pa, ha = solve_half(panels, kk[w:w + 1], -1, ra[w if ra.shape[0] > 1 else 0], mode, curv)
            phi_s[w] += c * ps[0]
            phi_a[w] += c * pa[0]
            h_s[w] += c * hs[0]
            h_a[w] += c * ha[0]
    return phi_s, phi_a, h_s, h_a, weight, inf_s, inf_a


#: Work per compiled call of the fast kernel, in (unknowns)^3 x wave numbers: about 0.05 s on one
#: core (~130 us per wave number at 60 panels, ~0.25 ms at the default 90), so that Ctrl-C is taken
#: within a fraction of a second (about 25 wave numbers per call at the default panelling with a lid).
CHUNK_WORK = 25_000_000


def frequency_chunk(n_unknowns: int) -> int:
    """Wave numbers per compiled call for a system of ``n_unknowns``: CHUNK_WORK / n^3, at least 1."""
    return max(1, int(CHUNK_WORK // max(1, n_unknowns) ** 3))


def _solve_fast(panels, kk, rs, ra, lid_from, curv, setup=None):
    """:func:`~striptheory.sections.frank_fast.frank_fast_kernel`, the wave numbers in chunks of
    :func:`frequency_chunk` (same numbers bit for bit), each in a
    :func:`~striptheory.interrupts.compiled_section`. ``setup``: the set-up tuple
    ``(geometry, phi_inf_s, phi_inf_a)`` to use, or a list to which the one made here is appended."""
    from striptheory.interrupts import compiled_section

    n = panels.n
    n_w = kk.size
    if isinstance(setup, tuple):
        geometry, inf_s, inf_a = setup
    else:  # (the set-up is numpy: no compiled call to guard)
        geometry, inf_s, inf_a = frank_fast_setup(panels.vy, panels.vz, curv, panels.lid_y, rs[0], ra[0])
        if setup is not None:
            setup.append((geometry, inf_s, inf_a))
    phi_s = np.zeros((n_w, n, rs.shape[2]), dtype=complex)
    phi_a = np.zeros((n_w, n, ra.shape[2]), dtype=complex)
    h_s = np.zeros((n_w, rs.shape[2]), dtype=complex)
    h_a = np.zeros((n_w, ra.shape[2]), dtype=complex)
    weight = np.zeros(n_w)
    table = expe1_table()
    step = frequency_chunk(n + panels.lid_y.size - 1)
    for lo in range(0, n_w, step):  # Ctrl-C is taken between two chunks
        with compiled_section():
            frank_fast_frequencies(geometry, n, float(lid_from[0]), float(lid_from[1]), kk, rs, ra, table,
                                   lo, min(n_w, lo + step), phi_s, phi_a, h_s, h_a, weight)
    return phi_s, phi_a, h_s, h_a, weight, inf_s, inf_a


#: Default lid: panels no longer than a sixth of the shortest wave length, at least MIN_LID_PANELS and
#: at most as many as the hull panel size gives.
MIN_LID_PANELS = 4


def _panels(
    contour: SectionContour, n_panels: int, spacing: str, n_lid: int | None, k_max: float,
    keel_weight: float | None = None,
) -> HalfPanels:
    """Panels with the default lid ``clip(ceil(3 b K_max / pi), MIN_LID_PANELS, b / hull panel length)``."""
    panels = panel_contour(contour, n_panels, spacing=spacing, n_lid=n_lid, keel_weight=keel_weight)
    if n_lid is None:
        b = float(panels.lid_y[-1])
        n_wave = max(MIN_LID_PANELS, math.ceil(3.0 * b * k_max / math.pi))
        if n_wave < panels.lid_y.size - 1:
            panels = replace(panels, lid_y=np.linspace(0.0, b, n_wave + 1))
    return panels


def _lid_from(contour: SectionContour, irregular: str) -> tuple[float, float]:
    """(lid_on, lid_full) wave numbers of the lid blend for the ``irregular`` option."""
    if irregular == "lid":
        return 0.0, 0.0
    if irregular == "none":
        return math.inf, math.inf
    beam = 2.0 * float(np.max(contour.y))
    draught = contour.draught
    return _lid_wave_number(beam, draught, LID_BLEND), _lid_wave_number(beam, draught, LID_SAFETY)


def _prepare(contour: SectionContour, omega, rho: float, g: float, n_panels: int, spacing: str,
             irregular: str, n_lid: int | None, curvature_correction: bool, kernel: str,
             keel_weight: float | None = None):
    """Checked options and the panelled half-section shared by the radiation and diffraction solves
    (``keel_weight``: :func:`~striptheory.sections.panels.panel_contour`'s, finite depth).

    Returns ``(omega, K = omega^2 / g, panels, port normals, curvature term)``.
    """
    om, kk = _checked(contour, omega, rho, g, irregular, kernel)
    panels = _panels(contour, n_panels, spacing, n_lid, float(kk.max()), keel_weight)
    curv = panels.curvature_term() if curvature_correction else np.zeros(panels.n)
    return om, kk, panels, _port_normals(panels), curv


def _checked(contour: SectionContour, omega, rho: float, g: float, irregular: str, kernel: str):
    """Checked frequencies and options of :func:`_prepare`: ``(omega, K = omega^2 / g)``."""
    name = contour.name
    om = _check_omega(omega, name)
    if irregular not in IRREGULAR_OPTIONS:
        raise InputError(f"{name}: irregular must be one of {IRREGULAR_OPTIONS}, got {irregular!r}")
    if kernel not in ("fast", "reference"):
        raise InputError(f"{name}: kernel must be 'fast' or 'reference', got {kernel!r}")
    if not (np.isfinite(rho) and rho > 0 and np.isfinite(g) and g > 0):
        raise InputError(f"{name}: rho and g must be positive, got rho={rho}, g={g}")
    kk = om * om / g
    if not np.all(np.isfinite(kk)):
        raise InputError(f"{name}: omega up to {float(om.max()):g} rad/s overflows the wave number omega^2/g")
    return om, kk


#: default panels on the full contour, with the default spacing (``"curvature"``, the keel end of a
#: smooth section less clustered than the waterline, panels.KEEL_COSINE_WEIGHT): every added-mass and
#: damping curve (sway, heave, roll, sway-roll) of the semicircle and of Lewis forms with B/T 1-4,
#: sigma 0.6-0.98 within 0.5 % of its peak against the exact multipole solutions (worst 0.42 %, roll
#: of B/T 3, sigma 0.98, as with the previous default of 90 panels clustered at both ends), and the
#: RAOs within 0.5 % of 240 panels (worst 0.37 %, Series 60 roll; benchmarks/bench_rao_panels.py);
#: tests/test_sections_frank.py, docs/sections_frank.md ("Ninth round")
DEFAULT_PANELS = 78


def solve_frank(
    contour: SectionContour,
    omega,
    *,
    rho: float = 1025.0,
    g: float = 9.81,
    n_panels: int = DEFAULT_PANELS,
    spacing: str = "curvature",
    irregular: str = "auto",
    n_lid: int | None = None,
    curvature_correction: bool = True,
    kernel: str = "fast",
    water_depth: float = math.inf,
    setups: dict | None = None,
) -> SectionHydrodynamics:
    """Added mass, damping and radiation potentials of a section by Frank's close-fit method.

    Parameters
    ----------
    contour
        Port half-contour of the section (hydrodynamic frame, z = 0 on the waterline).
    omega
        (n_w,) radian frequencies [rad/s], > 0.
    rho, g
        Water density [kg/m^3] and gravity [m/s^2].
    n_panels
        Panels on the full contour (both sides, even).
    spacing
        ``"curvature"`` (default: clustering in arc length plus turning angle, so that a tight bilge
        gets more panels, towards the waterline and corners; in finite depth also towards a smooth keel
        as the keel clearance closes, :func:`~striptheory.sections.panels.keel_cosine_weight`),
        ``"cosine"`` or ``"arc"`` (see :func:`~striptheory.sections.panels.panel_contour`).
    irregular
        ``"auto"`` (default): lid sources on the interior waterplane, which remove the irregular
        frequencies, at the wave numbers ``K >= lid_wave_number(contour)`` (0.7 x a lower bound of the
        first irregular one), the plain method below 0.5 x that bound and a smooth blend of the two
        solutions in between; ``"lid"``: lid at all frequencies;
        ``"none"``: the plain method of Frank (1967).
    n_lid
        Lid panels on the port half of the waterplane; default: lid panels shorter than a sixth of the
        shortest wave length (``ceil(3 b K_max / pi)``, b the half-breadth), at least 4 and at most the
        half-breadth divided by the mean hull panel length.
    kernel
        ``"fast"`` (default, tabulated E1, numba calls per section and block of frequencies) or
        ``"reference"`` (series / continued-fraction E1, one call per frequency and parity; for verification).
    water_depth
        Water depth h [m] (default inf: deep water). Finite: the finite-depth Green function
        (:mod:`striptheory.sections.frank_depth`; ``kernel`` is then not used); must exceed the draught.
    setups
        A dict owned by the caller in which the frequency-independent work of the section (panels,
        Rankine matrices, pair data, K -> inf potentials; deep water, fast kernel) is kept under
        ``id(contour)`` and taken up again by a later call for the same contour and options whose
        highest wave number is not above that of the call that made it. The panelling (its lid sized
        by that call's highest wave number) is then the one of that call: the numbers are, bit for bit,
        those of a call without ``setups`` on the same frequencies plus that highest one.
        :func:`striptheory.strip.section_grid.spline_section_solver` uses it for the sections it
        refines; the caller drops the entries it no longer needs.

    Returns
    -------
    SectionHydrodynamics
        Per unit length, modes (sway, heave, roll) about (y = 0, z = 0). ``info`` holds
        ``"far_field_amplitude"``: (n_w, 3, 2) complex radiated wave amplitude per unit displacement
        amplitude (roll: per radian) towards +y and -y, ``"irregular"``, ``"n_panels"``, ``"n_lid"``,
        ``"lid_from_wave_number"``, ``"lid_blend_from_wave_number"`` [1/m] and ``"lid_weight"`` (n_w,)
        (0: plain method, 1: lid, blended in between).
    """
    deep = isinstance(water_depth, int | float) and math.isinf(water_depth) and water_depth > 0
    if not deep:
        from striptheory.finite_depth import check_water_depth

        water_depth = check_water_depth(water_depth, contour.draught, f"{contour.name}: water_depth")
    options = (n_panels, spacing, irregular, n_lid, curvature_correction, kernel)
    reusable = setups is not None and deep and kernel == "fast"  # a set-up to keep or take up
    kept = setups.get(id(contour)) if reusable else None
    if kept is not None and kept[0] is contour and kept[1] == options:
        om, kk = _checked(contour, omega, rho, g, irregular, kernel)
        if not float(kk.max()) <= kept[2]:
            kept = None
    else:
        kept = None
    if kept is None:
        om, kk, panels, nrm, curv = _prepare(contour, omega, rho, g, n_panels, spacing, irregular, n_lid,
                                             curvature_correction, kernel, None if deep
                                             else keel_cosine_weight(water_depth, contour.draught))
        setup = [] if reusable else None
    else:
        panels, nrm, curv, setup = kept[3:]
    length = panels.length
    n_w = om.size
    lid_from = _lid_from(contour, irregular)
    if not deep:
        from striptheory.sections.frank_depth import solve_both_depth

        phi_s, phi_a, h_s, h_a, weight, pinf_s, pinf_a = solve_both_depth(
            panels, kk, nrm[:, 1], nrm[:, [0, 2]], lid_from, curv, water_depth, g)
    else:
        phi_s, phi_a, h_s, h_a, weight, pinf_s, pinf_a = solve_both(
            panels, kk, nrm[:, 1], nrm[:, [0, 2]], lid_from, curv, kernel, setup
        )
        if isinstance(setup, list) and setup:
            setups[id(contour)] = (contour, options, float(kk.max()), panels, nrm, curv, setup[0])
    # port potentials (n_w, 3, n); starboard follows from the parity
    phi_port = np.empty((n_w, 3, panels.n), dtype=complex)
    phi_port[:, 0] = phi_a[:, :, 0]
    phi_port[:, 1] = phi_s[:, :, 0]
    phi_port[:, 2] = phi_a[:, :, 1]
    parity = _STARBOARD
    # a_kj + i b_kj / omega = -rho int phi_j n_k dl = -2 rho sum_port (same parity), 0 otherwise
    coef = -2.0 * rho * np.swapaxes((phi_port * length) @ nrm, 1, 2)  # sum over the port panels p
    same = parity[:, None] == parity[None, :]
    added_mass = np.where(same, coef.real, 0.0)
    damping = np.where(same, coef.imag * om[:, None, None], 0.0)
    # infinite frequency
    pinf = np.column_stack([pinf_a[:, 0], pinf_s[:, 0], pinf_a[:, 1]]).real  # (n, 3)
    ainf = -2.0 * rho * (nrm.T @ (pinf * length[:, None]))
    ainf = np.where(same, ainf, 0.0)
    # far field amplitude per unit displacement amplitude: A = K H, (+y, -y)
    hplus = np.column_stack([h_a[:, 0], h_s[:, 0], h_a[:, 1]])  # (n_w, 3)
    amp = np.empty((n_w, 3, 2), dtype=complex)
    amp[:, :, 0] = kk[:, None] * hplus
    amp[:, :, 1] = kk[:, None] * hplus * parity[None, :]
    ys, zs, ls, nfull = _full_panels(panels, nrm, length)
    potential = np.empty((n_w, 3, 2 * panels.n), dtype=complex)  # starboard (mirrored), then port
    np.multiply(phi_port[:, :, ::-1], parity[None, :, None], out=potential[:, :, :panels.n])
    potential[:, :, panels.n:] = phi_port
    return SectionHydrodynamics(
        omega=om,
        added_mass=added_mass,
        damping=damping,
        added_mass_inf=ainf,
        panel_y=ys,
        panel_z=zs,
        panel_length=ls,
        panel_normal=nfull,
        potential=potential,
        method="frank",
        rho=float(rho),
        g=float(g),
        info={
            "far_field_amplitude": amp,
            "irregular": irregular,
            "n_panels": int(n_panels),
            "n_lid": int(panels.lid_y.size - 1) if bool(np.any(weight > 0)) else 0,
            "lid_from_wave_number": float(lid_from[1]),
            "lid_blend_from_wave_number": float(lid_from[0]),
            "lid_weight": np.asarray(weight, dtype=float),
            "spacing": spacing,
            "kernel": kernel if math.isinf(water_depth) else "finite_depth",
            "water_depth": float(water_depth),
        },
    )


def default_threads() -> int:
    """Threads for :func:`solve_frank_many`: NUMBA_NUM_THREADS if set, else the number of CPUs."""
    env = os.environ.get("NUMBA_NUM_THREADS", "")
    return max(1, int(env)) if env.strip().isdigit() else max(1, os.cpu_count() or 1)


def solve_frank_many(
    contours: Sequence[SectionContour], omega, *, threads: int | None = None, **options
) -> list[SectionHydrodynamics]:
    """:func:`solve_frank` for each contour (same grid), sections spread over ``threads`` threads.

    The numba kernel releases the GIL, so the sections run concurrently; ``threads=1`` (or
    NUMBA_NUM_THREADS=1) solves them one after the other. ``options`` go to :func:`solve_frank`
    (``setups``: one dict for all the sections, each under its own key).
    """
    threads = default_threads() if threads is None else int(threads)
    expe1_table()  # build the shared node table before any thread needs it
    if threads <= 1 or len(contours) <= 1:
        return [solve_frank(c, omega, **options) for c in contours]
    from striptheory.interrupts import interruptible_map

    return interruptible_map(lambda c: solve_frank(c, omega, **options), contours, threads)


def damping_from_far_field(hydro: SectionHydrodynamics) -> np.ndarray:
    """Damping (n_w, 3, 3) from the radiated energy, ``rho g c_g / omega^2 Re sum A_k conj(A_j)``
    (c_g the group velocity: ``g / (2 omega)`` in deep water, which gives
    ``rho g^2 / (2 omega^3) Re sum A_k conj(A_j)``; of the depth ``info["water_depth"]`` otherwise)."""
    amp = hydro.info["far_field_amplitude"]
    om = hydro.omega
    energy = np.einsum("wks,wjs->wkj", amp, amp.conj()).real
    depth = float(hydro.info.get("water_depth", math.inf))
    if math.isfinite(depth):
        from striptheory.waves import finite_depth_wave_number

        k = np.asarray(finite_depth_wave_number(om, depth, hydro.g), dtype=float)
        kh = k * depth
        ratio = np.where(kh < 350.0, 2.0 * kh / np.sinh(np.minimum(2.0 * kh, 700.0)), 0.0)
        cg = 0.5 * om / k * (1.0 + ratio)
    else:
        cg = 0.5 * hydro.g / om
    return hydro.rho * hydro.g * (cg / om**2)[:, None, None] * energy


def solve_frank_diffraction(
    contour: SectionContour,
    omega,
    *,
    sin_beta: float = 1.0,
    rho: float = 1025.0,
    g: float = 9.81,
    n_panels: int = DEFAULT_PANELS,
    spacing: str = "curvature",
    irregular: str = "auto",
    n_lid: int | None = None,
    curvature_correction: bool = True,
    kernel: str = "fast",
):
    """Direct 2-D diffraction solve: sectional exciting force in beam seas (zero speed).

    The diffraction potential satisfies ``d phi_D / dn = -d phi_I / dn`` with the incident potential
    ``phi_I = -(i g / omega) exp(k z + i k y sin(beta))``, ``k = omega^2 / g``; it is split into its
    even and odd parts in y and solved with the same Frank systems as the radiation problems.

    Returns
    -------
    (f_fk, f_diffraction) : (n_w, 3) complex forces per unit wave amplitude (modes sway, heave, roll),
    ``f_D = -i omega rho int phi_D n dl``.
    """
    om, kk, panels, nrm, curv = _prepare(contour, omega, rho, g, n_panels, spacing, irregular, n_lid,
                                         curvature_correction, kernel)
    y, z, length = panels.mid_y, panels.mid_z, panels.length
    k = kk[:, None]
    e_p = np.exp(k * z + 1j * k * sin_beta * y)  # (n_w, n)
    e_s = np.exp(k * z - 1j * k * sin_beta * y)
    c = -1j * g / om[:, None] * k
    dphin_p = c * e_p * (nrm[:, 1] + 1j * sin_beta * nrm[:, 0])
    dphin_s = c * e_s * (nrm[:, 1] - 1j * sin_beta * nrm[:, 0])  # starboard: n_y -> -n_y
    vs = -0.5 * (dphin_p + dphin_s)
    va = -0.5 * (dphin_p - dphin_s)
    phs, pha, *_ = solve_both(panels, k[:, 0], vs[:, :, None], va[:, :, None],
                                   _lid_from(contour, irregular), curv, kernel)
    phi_p = phs[:, :, 0] + pha[:, :, 0]
    phi_s = phs[:, :, 0] - pha[:, :, 0]
    parity = _STARBOARD
    integral = (phi_p * length) @ nrm + (phi_s * length) @ (nrm * parity)
    fd = -1j * om[:, None] * rho * integral
    fk = -((rho * g * e_p * length) @ nrm + (rho * g * e_s * length) @ (nrm * parity))
    return fk, fd
