"""Wave-induced sectional loads by strip theory (Salvesen, Tuck & Faltinsen 1970, "sea loads").

At a cut x = x_c the internal load is the force and moment that the part of the hull AFT of the cut
exerts on the part FORWARD of it; Newton for the forward part gives

    L(x_c) = I_f - H_f,      I_f = -omega_e^2 M_f(P) eta_P,

with M_f(P) the 6x6 rigid-body mass matrix of the forward part about the cut point P = (x_c, 0, 0)
(calm waterline, centre plane), eta_P the motions at P, and H_f every external force on the forward
part: radiation (with the STF or GB speed terms), Froude-Krylov, diffraction, hydrostatic restoring,
gravity, viscous roll damping. The same load from the aft part is ``-(I_a - H_a)``: both agree exactly
when the forces integrate to those of the equations of motion (tests/test_loads.py).

Sectional forces: the strip force per unit length is ``f = A(x) + U d/dx B(x)`` with (sectional modes
sway, heave, roll about the waterline point; V = -i w s + U E eta the sectional normal velocity)

    radiation:   A = i w h V,          B = hbar V      (hbar = h for STF, Re h for GB)
    diffraction: A = -rho i w_e g,     B = -rho (1 - R) g   (R = 0 for STF; see strip/excitation.py)

and the d/dx is integrated by parts over the part: for the forward part
``integral_{x_c}^{F} D_c^T U B' dx = -U D0^T B(x_c) + U E^T integral_{x_c}^{F} B dx`` (D_c the strip
operators about x_c). The aft part gets ``+U D0^T B(x_c)`` and, with a transom, the STF end term
``-U D_c(x_A)^T B_A``. This is the discrete counterpart of the global strip integrals of
:mod:`striptheory.strip.radiation` and :mod:`striptheory.strip.excitation` (same trapezoidal weights,
the cut inserted as a node with linearly interpolated samples), so the loads close at both ends.

Froude-Krylov: sectional pressure integrals, plus the longitudinal pressure gradient (axial force and
its z and y levers) per station. Surge radiation and diffraction (global 3-D quantities) act on the
waterline axis, distributed along the hull in proportion to the sectional area (radiation) and to the
Froude-Krylov axial force (diffraction). Viscous roll damping is distributed in proportion to the
square of the waterline breadth.

Restoring and gravity: the buoyancy change ``-rho g b (eta3 - x eta5)`` and the roll moment
``-rho g b^3/12 eta4`` per unit length, and the moments of the static buoyancy ``rho g a`` at
(x, 0, z_b(x)) and of the part's weight at its centre of gravity whose lever arms rotate with the hull.
``axes="inertial"`` (default) gives the loads in the steadily translating axes of the equations of
motion: summed over the ship these terms are exactly the hydrostatic stiffness matrix (Capytaine's
form, C46 = -rho g V (xB - xr) + m g (xG - xr)), so the loads close for any loading. ``axes="body"``
gives them in ship axes rotating with the hull: gravity per unit mass is then ``g (eta5, -eta4, -1)``
and the static buoyancy ``rho g a (-eta5, eta4, 1)``, which adds axial and lateral force components
(the still-water shear force turned by pitch and roll); the two agree in the vertical loads, and the
body-axes loads close only for a ship in equilibrium (mass = rho V, LCG = LCB of the sections).

Loads are about the axis y = 0, z = ``axis_z`` (hydro frame, z from the calm waterline) at x_c:

    axial_force N = L_x,  horizontal_shear_force = L_y,  vertical_shear_force = L_z,
    torsional_moment = M_x,  vertical_bending_moment = M_y,  horizontal_bending_moment = M_z.

Mass distribution (:class:`MassDistribution`): uniform line-mass segments, each with its centre-of-
gravity height and a local inertia tensor per unit mass about its own centroid; built from a weight
table CSV (x_from, x_to, mass, zG, kxx) or by :func:`default_mass_distribution` (see docs/loads.md).
"""

from __future__ import annotations

import csv
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from striptheory.errors import InputError
from striptheory.strip.excitation import (
    damping_fraction,
    depth_factors,
    haskind_contraction,
    incident_normal_velocity,
    incident_wave,
)
from striptheory.strip.model import StripModel
from striptheory.strip.restoring import rigid_transform

__all__ = ["LOAD_NAMES", "MassDistribution", "compute_loads", "cut_weights", "dataset_strip_model",
           "default_mass_distribution",
           "mass_distribution_from_table", "read_weight_table", "sectional_loads"]

#: dataset variable names of the six load components, their index in (F_x, F_y, F_z, M_x, M_y, M_z) and units
LOAD_NAMES = (
    ("axial_force", 0, "N/m", "axial force at the cut, from the aft part on the forward part"),
    ("horizontal_shear_force", 1, "N/m", "horizontal (y) shear force at the cut"),
    ("vertical_shear_force", 2, "N/m", "vertical (z) shear force at the cut"),
    ("torsional_moment", 3, "N m/m", "torsional moment about the load axis"),
    ("vertical_bending_moment", 4, "N m/m", "vertical bending moment (about y) at the cut"),
    ("horizontal_bending_moment", 5, "N m/m", "horizontal bending moment (about z) at the cut"),
)
#: "inertial": forces in the steadily translating axes (those of the equations of motion and of
#: Capytaine); "body": in ship axes that rotate with the hull (adds the gravity components)
AXES = ("inertial", "body")
#: mass (relative) and LCG (fraction of the segment span) mismatch of a weight table: warned / refused
TABLE_WARN = (0.005, 0.001)
TABLE_REFUSE = (0.05, 0.02)


# ----------------------------------------------------------------------------------- mass distribution
@dataclass(frozen=True)
class MassDistribution:
    """Uniform line-mass segments along the ship.

    Attributes
    ----------
    x0, x1 : (n,) segment ends [m, x from AP], x1 > x0.
    mass : (n,) segment masses [kg].
    zg : (n,) centre-of-gravity height of each segment [m, hydro frame: z from the calm waterline].
    inertia : (n, 3, 3) local inertia tensor per unit mass [m^2] about the segment's centroid,
        excluding the spread along its own length (added as l^2/12 in yy and zz).
    source : where it came from.
    """

    x0: np.ndarray
    x1: np.ndarray
    mass: np.ndarray
    zg: np.ndarray
    inertia: np.ndarray
    source: str = "default"

    @property
    def total_mass(self) -> float:
        return float(np.sum(self.mass))

    def rigid_body(self, x_lo, x_hi, point):
        """Mass (n_c,), centroid (n_c, 3) and 6x6 mass matrices about P = (point, 0, 0) of the parts
        of the distribution between ``x_lo`` and ``x_hi`` (arrays broadcast to (n_c,))."""
        lo, hi, p = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float))
                                          for v in (x_lo, x_hi, point)))
        a = np.maximum(self.x0[None], lo[:, None])
        b = np.minimum(self.x1[None], hi[:, None])
        length = self.x1 - self.x0
        frac = np.clip(b - a, 0.0, None) / length[None]
        m = self.mass[None] * frac                                     # (n_c, n)
        ln = np.clip(b - a, 0.0, None)
        dx = 0.5 * (a + b) - p[:, None]
        dz = self.zg[None]
        out = np.zeros(lo.shape + (6, 6))
        mt = m.sum(axis=1)
        out[:, 0, 0] = out[:, 1, 1] = out[:, 2, 2] = mt
        sx, sz = (m * dx).sum(axis=1), (m * dz).sum(axis=1)
        # [[m I, -m S(r)], [m S(r), J]] summed; r = (dx, 0, dz)
        s = np.zeros(lo.shape + (3, 3))
        s[:, 0, 1], s[:, 0, 2] = -sz, 0.0
        s[:, 1, 0], s[:, 1, 2] = sz, -sx
        s[:, 2, 1] = sx
        out[:, :3, 3:] = -s
        out[:, 3:, :3] = s
        j = np.einsum("cn,nij->cij", m, self.inertia)
        j[:, 1, 1] += (m * (dx**2 + dz**2 + ln**2 / 12.0)).sum(axis=1)
        j[:, 2, 2] += (m * (dx**2 + ln**2 / 12.0)).sum(axis=1)
        j[:, 0, 0] += (m * dz**2).sum(axis=1)
        j[:, 0, 2] -= (m * dx * dz).sum(axis=1)
        j[:, 2, 0] -= (m * dx * dz).sum(axis=1)
        out[:, 3:, 3:] = j
        with np.errstate(invalid="ignore", divide="ignore"):
            centroid = np.stack([p + np.where(mt > 0, sx / mt, 0.0), np.zeros_like(p),
                                 np.where(mt > 0, sz / mt, 0.0)], axis=-1)
        return mt, centroid, out


def _with_residual_inertia(x0, x1, mass, zg, local, mass_total, cog, inertia_cog, source):
    """Spread (loading inertia about G - distribution inertia about G) over the segments by mass."""
    dist = MassDistribution(x0, x1, mass, zg, local, source)
    _, _, m6 = dist.rigid_body(-np.inf, np.inf, cog[0])
    # 6x6 about (xG, 0, 0); move to G: J_G = J_P - m (|r|^2 I - r r^T), r = G - P
    r = np.array([0.0, cog[1], cog[2]])
    j_g = m6[0, 3:, 3:] - mass_total * (r @ r * np.eye(3) - np.outer(r, r))
    resid = np.asarray(inertia_cog, dtype=float) - j_g
    local = local + resid[None] / mass_total
    return MassDistribution(x0, x1, mass, zg, local, source)


def default_mass_distribution(mass: float, cog, inertia_cog, x_aft: float, x_fwd: float,
                              n: int = 100) -> MassDistribution:
    """Mass distribution reproducing the loading exactly (mass, LCG, kyy; and the whole inertia tensor).

    ``n`` equal segments between ``x_aft`` and ``x_fwd`` (the wetted length) with a density quadratic
    in x, ``q = c0 + c1 xi + c2 xi^2`` (xi from the middle), whose three coefficients give the mass, LCG
    and pitch inertia Iyy = m kyy^2 exactly (the segments' own length spread included); every segment
    at the height zG of the loading, with roll radius of gyration kxx. The remaining inertia (Izz when
    kzz != kyy, products of inertia) is spread over the segments in proportion to their mass, so that the
    distribution's 6x6 mass matrix equals the loading's. A density that turns negative (kyy below
    about 0.22 of the wetted length for a parabola that vanishes at the ends) is warned: use a weight
    table.
    """
    cog = np.asarray(cog, dtype=float)
    inertia_cog = np.asarray(inertia_cog, dtype=float)
    edges = np.linspace(float(x_aft), float(x_fwd), int(n) + 1)
    x0, x1 = edges[:-1], edges[1:]
    xm, ln = 0.5 * (x0 + x1), x1 - x0
    xi = (xm - 0.5 * (x_aft + x_fwd)) / (x_fwd - x_aft)
    basis = np.stack([np.ones_like(xi), xi, xi**2]) * ln                # mass per unit coefficient
    kyy2 = (inertia_cog[1, 1]) / mass                                   # zg uniform: no z spread
    lhs = np.stack([basis.sum(axis=1), (basis * (xm - cog[0])).sum(axis=1),
                    (basis * ((xm - cog[0]) ** 2 + ln**2 / 12.0)).sum(axis=1)])
    c = np.linalg.solve(lhs, np.array([mass, 0.0, mass * kyy2]))
    m = c @ basis
    if np.any(m < 0):
        warnings.warn(f"default mass distribution: negative mass density near the ends (kyy = "
                      f"{math.sqrt(kyy2):.4g} m is small for the wetted length {x_fwd - x_aft:.4g} m); "
                      "the loads are consistent but the distribution is not physical: give a weight "
                      "table", stacklevel=2)
    kxx2 = inertia_cog[0, 0] / mass
    local = np.zeros((n, 3, 3))
    local[:, 0, 0] = kxx2
    return _with_residual_inertia(x0, x1, m, np.full(n, cog[2]), local, mass, cog, inertia_cog,
                                  "default: quadratic density on the wetted length (mass, LCG, kyy exact)")


def read_weight_table(path) -> dict[str, np.ndarray]:
    """Read a weight table CSV with header ``x_from, x_to, mass, zG, kxx`` (hull frame: x from AP, zG
    from the baseline [m], mass [kg], kxx the item's roll radius of gyration about its own CG [m];
    ``#`` comment lines allowed)."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputError(f"{path}: weight table not found") from None
    rows = [r for r in csv.reader(line for line in text.splitlines() if line.strip()
                                  and not line.lstrip().startswith("#"))]
    if not rows:
        raise InputError(f"{path}: empty weight table")
    header = [h.strip() for h in rows[0]]
    need = ("x_from", "x_to", "mass", "zG", "kxx")
    missing = [k for k in need if k not in header]
    if missing:
        raise InputError(f"{path}: line 1: missing column(s) {missing} (need {', '.join(need)})")
    idx = [header.index(k) for k in need]
    data = {k: [] for k in need}
    for n, row in enumerate(rows[1:], start=2):
        try:
            vals = [float(row[i]) for i in idx]
        except (ValueError, IndexError):
            raise InputError(f"{path}: line {n}: need numbers in {', '.join(need)}") from None
        if not all(math.isfinite(v) for v in vals):
            raise InputError(f"{path}: line {n}: values must be finite")
        if vals[1] <= vals[0]:
            raise InputError(f"{path}: line {n}: x_to must be greater than x_from")
        if vals[2] < 0 or vals[4] < 0:
            raise InputError(f"{path}: line {n}: mass and kxx must be >= 0")
        for k, v in zip(need, vals, strict=True):
            data[k].append(v)
    if len(data["mass"]) == 0 or sum(data["mass"]) <= 0:
        raise InputError(f"{path}: the weight table holds no mass")
    return {k: np.asarray(v, dtype=float) for k, v in data.items()}


def mass_distribution_from_table(table: dict, mass: float, cog, inertia_cog, z_waterline: float,
                                 source: str = "weight table") -> MassDistribution:
    """Mass distribution from a weight table (:func:`read_weight_table`), adjusted to the loading.

    The table's total mass and LCG must be within 5 % and 2 % of the span of the loading's (else
    InputError; warned above 0.5 % / 0.1 %); the masses are then scaled by ``a + b (x - xG)`` so that
    mass and LCG match exactly, the heights are shifted by a constant to the loading's VCG (warned
    beyond 5 % of their range or 5 cm), and the remaining inertia tensor (loading minus table, about
    G) is spread in proportion to mass, so the loads close with the equations of motion of the loading.
    """
    cog = np.asarray(cog, dtype=float)
    x0, x1, m = table["x_from"], table["x_to"], table["mass"]
    zg = table["zG"] - z_waterline
    xm = 0.5 * (x0 + x1)
    mt = m.sum()
    lcg = float((m * xm).sum() / mt)
    span = float(x1.max() - x0.min())
    d_m, d_x = abs(mt / mass - 1.0), abs(lcg - cog[0]) / span
    if d_m > TABLE_REFUSE[0] or d_x > TABLE_REFUSE[1]:
        raise InputError(f"{source}: total mass {mt:.6g} kg / LCG {lcg:.5g} m do not match the loading "
                         f"({mass:.6g} kg, LCG {cog[0]:.5g} m)")
    if d_m > TABLE_WARN[0] or d_x > TABLE_WARN[1]:
        warnings.warn(f"{source}: total mass {mt:.6g} kg / LCG {lcg:.5g} m differ from the loading's "
                      f"({mass:.6g} kg, {cog[0]:.5g} m); masses adjusted to it", stacklevel=2)
    d = xm - cog[0]
    a_mat = np.array([[mt, (m * d).sum()], [(m * d).sum(), (m * d * d).sum()]])
    a, b = np.linalg.solve(a_mat, np.array([mass, 0.0]))
    m = m * (a + b * d)
    shift = float(cog[2] - (m * zg).sum() / m.sum())
    if abs(shift) > 0.05 * max(float(np.ptp(table["zG"])), 1.0):
        warnings.warn(f"{source}: the table's VCG is {abs(shift):.3g} m off the loading's; heights "
                      "shifted to it", stacklevel=2)
    zg = zg + shift
    local = np.zeros((m.size, 3, 3))
    local[:, 0, 0] = table["kxx"] ** 2
    return _with_residual_inertia(x0, x1, m, zg, local, mass, cog, inertia_cog, source)


# ----------------------------------------------------------------------------------- cut integration
def cut_weights(x: np.ndarray, weights: np.ndarray, x_cut: np.ndarray):
    """Forward-part trapezoidal weights W (n_c, n_s) and cut interpolation weights P (n_c, n_s).

    ``sum_s W[c, s] f_s`` is the trapezoidal integral from x_cut[c] to the bow of the piecewise-linear
    interpolant of the samples (the cut inserted as a node), so that W of a cut at or aft of the first
    station equals ``weights`` and the aft-part weights are ``weights - W``. ``P[c] @ f`` is the linear
    interpolation at the cut (zero outside the stations).
    """
    x = np.asarray(x, dtype=float)
    xc = np.atleast_1d(np.asarray(x_cut, dtype=float))
    n_s = x.size
    w_f = np.zeros((xc.size, n_s))
    p = np.zeros((xc.size, n_s))
    for c, xv in enumerate(xc):
        if xv <= x[0]:
            w_f[c] = weights
            if xv == x[0]:
                p[c, 0] = 1.0
            continue
        if xv >= x[-1]:
            if xv == x[-1]:
                p[c, -1] = 1.0
            continue
        i = int(np.searchsorted(x, xv, side="right") - 1)
        t = (xv - x[i]) / (x[i + 1] - x[i])
        seg = x[i + 1] - xv
        p[c, i], p[c, i + 1] = 1.0 - t, t
        w_f[c, i] += 0.5 * seg * (1.0 - t)
        w_f[c, i + 1] += 0.5 * seg * (1.0 + t)
        dx = np.diff(x)
        w_f[c, i + 1:-1] += 0.5 * dx[i + 1:]
        w_f[c, i + 2:] += 0.5 * dx[i + 1:]
    return w_f, p


def _part_integral(dens3, ax, w_part, x_rel):
    """Generalised 6-vector about the cut of sectional densities over one part.

    dens3 : (n, n_s, 3) sway force, heave force, roll moment (about the waterline point) per length;
    ax : (n, n_s, 3) axial force, its y-moment (z lever) and z-moment (y lever) per length, or None;
    w_part : (n_c, n_s) weights; x_rel : (n_c, n_s) = x_s - x_c. Returns (n, n_c, 6).
    """
    wx = w_part * x_rel
    out = np.zeros(dens3.shape[:1] + (w_part.shape[0], 6), dtype=complex)
    out[..., 1] = dens3[:, :, 0] @ w_part.T
    out[..., 2] = dens3[:, :, 1] @ w_part.T
    out[..., 3] = dens3[:, :, 2] @ w_part.T
    out[..., 4] = -(dens3[:, :, 1] @ wx.T)
    out[..., 5] = dens3[:, :, 0] @ wx.T
    if ax is not None:
        out[..., 0] += ax[:, :, 0] @ w_part.T
        out[..., 4] += ax[:, :, 1] @ w_part.T
        out[..., 5] += ax[:, :, 2] @ w_part.T
    return out


def _speed_part(b3, u, w_part, p_cut, aft_term, sign):
    """``U [sign D0^T B(x_c) + E^T integral B] (+ aft end term)`` (n, n_c, 6); sign -1 forward, +1 aft."""
    out = np.zeros(b3.shape[:1] + (w_part.shape[0], 6), dtype=complex)
    if u == 0.0:
        return out
    bc = np.matmul(p_cut[None], b3)
    out[..., 1:4] += sign * u * bc
    ib = np.matmul(w_part[None], b3)
    out[..., 4] += u * ib[..., 1]       # E^T b = (0, 0, 0, 0, b_z, -b_y)
    out[..., 5] -= u * ib[..., 0]
    if aft_term is not None:
        out = out - u * aft_term
    return out


def _end_term(b_aft, x_aft_rel):
    """``D_c(x_A)^T B_A`` (n, n_c, 6) for the aft part with a transom; x_aft_rel (n_c,) = x_A - x_c."""
    out = np.zeros(b_aft.shape[:1] + x_aft_rel.shape + (6,), dtype=complex)
    out[..., 1:4] = b_aft[:, None, :]
    out[..., 4] = -x_aft_rel[None] * b_aft[:, None, 1]
    out[..., 5] = x_aft_rel[None] * b_aft[:, None, 0]
    return out


def _froude_krylov_sections(model: StripModel, wave, beta: float):
    """Sectional Froude-Krylov densities: (n, n_s, 3) pressure force (sway, heave, roll about the
    waterline point) and (n, n_s, 3) axial force, its z-lever (pitch) and y-lever (yaw) moments, per
    unit length (the integrands of :func:`striptheory.strip.excitation.froude_krylov`); and (n, n_s, 3)
    the incident pressure integrals over the section area, ``integral(p dA)``, ``integral(z p dA)``,
    ``integral(y p dA)`` (for the cut face, see :func:`sectional_loads`)."""
    el = (wave.e_panel * model.panel_length[None]).transpose(1, 0, 2)            # (n_s, n, n_p)
    f = np.matmul(el, model.panel_normal.astype(complex)).transpose(1, 0, 2)  # (n, n_s, 3)
    f *= -model.rho * model.g * wave.phase[:, :, None]
    g1, g2 = wave.depth_integrals
    ey = wave.e_y
    lnz = model.panel_length * model.panel_normal[:, :, 1]
    g1e = g1 * ey
    s1 = (g1e * lnz[None]).sum(axis=-1)
    sz = (g2 * ey * lnz[None]).sum(axis=-1)
    sy = (g1e * (lnz * model.panel_y)[None]).sum(axis=-1)
    dpdx = model.rho * model.g * 1j * wave.k[:, None] * np.cos(beta) * wave.phase
    ax = np.stack([-dpdx * s1, -dpdx * sz, dpdx * sy], axis=-1)
    face = model.rho * model.g * wave.phase[:, :, None] * np.stack([s1, sz, sy], axis=-1)
    return f, ax, face


def _haskind_sections(model: StripModel, dphi: np.ndarray, omega_e, floor: float):
    """The 2-D Haskind quantity g_s (n, n_s, 3) of the STF diffraction at the encounter frequency,
    and the grid interval/weight used."""
    w_eff = np.maximum(np.abs(omega_e), floor)
    i, t = model.interpolation(w_eff)
    return -haskind_contraction(model.potential, i, t, omega_e < 0, dphi), i, t


def sectional_loads(model: StripModel, ds: xr.Dataset, distribution: MassDistribution, x_cut, *,
                    axis_z: float = 0.0, side: str = "forward", axes: str = "inertial",
                    gb_resistance: bool = False, parts: bool = False):
    """Sectional load RAOs (n_u, n_b, n_w, n_c, 6) per unit wave amplitude, components
    (F_x, F_y, F_z, M_x, M_y, M_z) about (x_c, 0, axis_z): the load the aft part exerts on the forward
    part, computed from the forward part (``side="forward"``) or from the aft part (``"aft"``, as
    minus the load on the aft part; the two agree when the loads close).

    Parameters
    ----------
    model : the strip model the RAO dataset was computed with (:func:`compute_loads` rebuilds it).
    ds : RAO dataset of :func:`striptheory.api.compute_rao`.
    distribution : the mass distribution (its mass matrix should equal the dataset's inertia_matrix).
    x_cut : (n_c,) cut positions [m from AP] (may be empty, then ``distribution`` may be None).
    gb_resistance : also return the Gerritsma-Beukelman added resistance (n_u, n_b, n_w) [N/m^2] of
        the same pass (:func:`striptheory.added_resistance.added_resistance`; the 2-D diffraction and
        radiation quantities are shared).
    parts : also return a dict of the contributions that add up to the load, each (n_u, n_b, n_w,
        n_c, 6) like the load: ``inertia`` (of the part), ``radiation`` (sectional radiation with its
        speed terms, surge radiation, viscous roll damping), ``diffraction`` (sectional, and the surge
        share), ``froude_krylov`` and ``restoring`` (waterplane, static buoyancy and weight with their
        turned lever arms/axes, hydrostatic change on the cut face), for a breakdown of a load. The
        returned tuple is ``(loads[, r_gb][, parts])``.
    """
    if side not in ("forward", "aft"):
        raise InputError(f"side must be 'forward' or 'aft', got {side!r}")
    if axes not in AXES:
        raise InputError(f"axes must be one of {AXES}, got {axes!r}")
    body_axes = axes == "body"
    xc = np.atleast_1d(np.asarray(x_cut, dtype=float))
    if xc.ndim != 1 or not np.all(np.isfinite(xc)):
        raise InputError("x_cut: need a 1-D list of finite positions [m from AP]")
    ref = np.asarray(ds.attrs["reference_point"], dtype=float)
    x_ref, y_ref = float(ref[0]), float(ref[1])
    speed_terms = str(ds.attrs.get("speed_terms", "stf"))
    floor = float(ds.attrs.get("omega_floor", model.omega[0]))
    rho, g = model.rho, model.g
    omega = np.asarray(ds["omega"].values, dtype=float)
    betas = np.atleast_1d(ds["wave_direction"].values).astype(float)
    speeds = np.atleast_1d(ds["forward_speed"].values).astype(float)
    dims = ("forward_speed", "wave_direction", "omega", "influenced_dof")
    rao_all = ds["RAO"].transpose(*dims).values
    we_all = ds["encounter_omega"].transpose(*dims[:3]).values
    weff_all = ds["omega_effective"].transpose(*dims[:3]).values
    b44_all = (ds["roll_damping_viscous"].transpose(*dims[:3]).values if "roll_damping_viscous" in ds
               else np.zeros(we_all.shape))
    md = ("forward_speed", "wave_direction", "omega", "influenced_dof", "radiating_dof")
    a_ref = ds["added_mass"].transpose(*md).values
    b_ref = ds["radiation_damping"].transpose(*md).values
    # surge radiation in the strip frame (origin O = (x_ref, 0, 0)): A_O = Tinv^T A_R Tinv
    t_inv = rigid_transform(ref, [x_ref, 0.0, 0.0])
    a11 = np.einsum("i,...ij,j->...", t_inv[:, 0], a_ref, t_inv[:, 0])
    b11 = np.einsum("i,...ij,j->...", t_inv[:, 0], b_ref, t_inv[:, 0])
    t_o = rigid_transform([x_ref, 0.0, 0.0], ref)            # eta_O = T eta_R
    volume = float(np.sum(model.weights * model.area))
    surge_ratio = float(ds.attrs.get("surge_added_mass", 0.0)) / (rho * volume) if volume > 0 else 0.0

    x = model.x
    w_f, p_cut = cut_weights(x, model.weights, xc)
    w_part = w_f if side == "forward" else model.weights[None] - w_f
    x_rel = x[None] - xc[:, None]
    sgn = -1.0 if side == "forward" else 1.0
    # hbar at the ends: without a transom the strip integrals take B = 0 at the aft end, and always at
    # the bow (no bow term), so the cut interpolation uses the same end values
    p_b = p_cut.copy()
    if not model.transom:
        p_b[:, 0] = 0.0
    p_b[:, -1] = 0.0
    aft_rel = x[0] - xc
    # cut-face weights: interior cuts only (a cut at an end has no face inside the hull)
    p_face = np.where(((xc > x[0]) & (xc < x[-1]))[:, None], p_cut, 0.0)
    face_sign = 1.0 if side == "forward" else -1.0
    area_c, zb_c = p_face @ model.area, p_face @ (model.area * model.centroid_z)
    iyy = np.sum(model.panel_y**3 / 3.0 * model.panel_normal[:, :, 0] * model.panel_length, axis=1)
    iyy_c = p_face @ iyy
    use_end = side == "aft" and model.transom
    area_d = model.area / volume if volume > 0 else np.zeros_like(model.area)
    b2 = model.breadth**2
    b2_d = b2 / float(np.sum(model.weights * b2))
    zb = model.centroid_z
    # mass properties of the part about P = (x_c, 0, 0)
    if xc.size == 0:
        m_part, cog_part, m6 = np.zeros(0), np.zeros((0, 3)), np.zeros((0, 6, 6))
    elif side == "forward":
        m_part, cog_part, m6 = distribution.rigid_body(xc, np.inf, xc)
    else:
        m_part, cog_part, m6 = distribution.rigid_body(-np.inf, xc, xc)
    t_cut = np.array([rigid_transform([v, 0.0, 0.0], ref) for v in xc]).reshape(-1, 6, 6)
    m6t = np.matmul(m6, t_cut)                                               # inertia per eta_R
    fraction = damping_fraction(model) if speed_terms == "gb" else None
    hbar_src = model.h if speed_terms == "stf" else model.h.real.astype(complex)
    n_u, n_b, n_w = speeds.size, betas.size, omega.size
    out = np.empty((n_u, n_b, n_w, xc.size, 6), dtype=complex)
    part_names = ("inertia", "radiation", "diffraction", "froude_krylov", "restoring")
    pieces = {k: np.zeros_like(out) for k in part_names} if parts else None
    r_gb = np.zeros((n_u, n_b, n_w)) if gb_resistance else None
    if gb_resistance:
        from striptheory.secondorder import radiated_energy_resistance
    depth = float(ds["water_depth"]) if "water_depth" in ds else math.inf
    if math.isfinite(depth):  # the incident wave of the RAOs' depth (striptheory.finite_depth)
        from striptheory.finite_depth import incident_wave as finite_depth_wave
        from striptheory.waves import finite_depth_wave_number

        k_wave = np.asarray(finite_depth_wave_number(omega, depth, g), dtype=float)
    else:
        factors = depth_factors(model, omega**2 / g)
        k_wave = omega**2 / g
    unified = None
    if ds.attrs.get("theory", "strip") == "unified":  # the same sectional corrections as the RAOs'
        from striptheory.strip.unified import check_zero_speed, diffraction_sources, unified_sections

        check_zero_speed(speeds)
        unified = unified_sections(model, weff_all[0, 0], x_ref)   # at max(omega, floor), as the RAOs
    for ib, beta in enumerate(betas):
        if math.isfinite(depth):
            wave = finite_depth_wave(model, omega, beta, x_ref, y_ref, depth, g)
        else:
            wave = incident_wave(model, omega, beta, x_ref, y_ref, factors)
        dphi = incident_normal_velocity(model, wave)
        g_unified = None if unified is None else diffraction_sources(model, unified, dphi)
        if xc.size == 0:
            fk3 = fk_ax = fk_face = np.zeros((n_w, x.size, 3), dtype=complex)
        else:
            fk3, fk_ax, fk_face = _froude_krylov_sections(model, wave, beta)
        h_fk = _part_integral(fk3, fk_ax, w_part, x_rel)
        # the longitudinal pressure gradient is integrated over the part's volume (Gauss), which adds
        # the pressure on the cut face, not a hull surface: remove it (interior cuts only)
        face_c = np.matmul(p_face[None], fk_face)
        h_fk[..., 0] -= face_sign * face_c[..., 0]
        h_fk[..., 4] -= face_sign * face_c[..., 1]
        h_fk[..., 5] += face_sign * face_c[..., 2]
        for iu, u in enumerate(speeds):
            w_e = we_all[iu, ib]
            w_s = np.where(w_e < 0, -1.0, 1.0) * weff_all[iu, ib]
            eta_r = rao_all[iu, ib]
            eta_o = eta_r @ t_o.T
            xr_ = x - x_ref
            s3 = np.stack([eta_o[:, 1, None] + xr_ * eta_o[:, 5, None],
                           eta_o[:, 2, None] - xr_ * eta_o[:, 4, None],
                           np.broadcast_to(eta_o[:, 3, None], (n_w, x.size))], axis=-1)
            e_eta = np.stack([-eta_o[:, 5], eta_o[:, 4], np.zeros(n_w)], axis=-1)
            v3 = -1j * w_s[:, None, None] * s3 + u * e_eta[:, None, :]
            h = model.interpolate(model.h, w_s)
            hv = np.matmul(h, v3[..., None])[..., 0]
            if unified is not None:  # heave and pitch velocities at O times the interaction's C
                c_v = (unified.c_heave * (-1j * w_s * eta_o[:, 2])[:, None]
                       + unified.c_pitch * (-1j * w_s * eta_o[:, 4])[:, None])
                hv[..., 1] -= rho * unified.sigma * c_v
            a3 = 1j * w_s[:, None, None] * hv
            hbar = h if speed_terms == "stf" else model.interpolate(hbar_src, w_s)
            b3 = hv if speed_terms == "stf" else np.matmul(hbar, v3[..., None])[..., 0]
            a3_rad, b3_rad = a3, b3
            # diffraction
            g_s, gi, gt = _haskind_sections(model, dphi, w_e, floor)
            if gb_resistance:   # GB: equivalent water velocity W = rho g3 / h33 minus the section's
                h33 = h[..., 1, 1]
                ok = np.abs(h33) > 0
                w_water = np.where(ok, rho * g_s[..., 1] / np.where(ok, h33, 1.0), 0.0)
                v_rel = w_water - (-1j * w_s[:, None] * s3[..., 1] + u * eta_o[:, 4, None])
                h_abs = np.where((w_s < 0)[:, None], np.conj(h33), h33)
                r_gb[iu, ib] = radiated_energy_resistance(
                    x, model.weights, h_abs.real, h_abs.imag * np.abs(w_s)[:, None], v_rel,
                    k_wave, math.cos(beta), w_s, u)[0]
            if xc.size == 0:
                continue
            if g_unified is not None:
                g_s = g_s.copy()
                g_s[..., 1] += g_unified
            a3 = a3 - rho * 1j * w_e[:, None, None] * g_s
            bd = g_s
            if speed_terms == "gb" and u != 0.0:
                gi1 = np.minimum(gi + 1, model.omega.size - 1)
                r_e = fraction[gi] * (1.0 - gt)[:, None, None, None] + fraction[gi1] * gt[:, None, None, None]
                r_e = np.where((w_e < 0)[:, None, None, None], np.conj(r_e), r_e)
                bd = g_s - np.einsum("nsjm,nsm->nsj", r_e, g_s)
            b3 = b3 - rho * bd
            # restoring (waterplane) and the roll moment of the static buoyancy / viscous roll damping
            heave = s3[..., 1]
            rest = np.zeros_like(s3)
            rest[..., 1] = -rho * g * model.breadth * heave
            rest[..., 2] = (-rho * g * (model.breadth**3 / 12.0 + model.area * zb))[None] * eta_o[:, 3, None]
            roll_visc = (1j * w_s * b44_all[iu, ib] * eta_o[:, 3])[:, None] * b2_d[None]
            rest[..., 2] += roll_visc
            # axial: surge radiation (by area) and diffraction (by the FK axial force)
            ax = np.zeros((n_w, x.size, 3), dtype=complex)
            f_surge = (w_s**2 * a11[iu, ib] + 1j * w_s * b11[iu, ib]) * eta_o[:, 0]
            ax_surge = f_surge[:, None] * area_d[None]
            ax_dif = surge_ratio * (w_e / omega)[:, None] * fk_ax[..., 0]
            ax[..., 0] = ax_surge + ax_dif
            buoy = rho * g * model.area
            ax[..., 1] += -(buoy * zb)[None] * eta_o[:, 4, None]     # static buoyancy at z_b, pitched
            if body_axes:   # the static buoyancy rho g a (-eta5, eta4, 1) seen in the rotated axes
                ax[..., 0] += -buoy[None] * eta_o[:, 4, None]
                rest[..., 0] += buoy[None] * eta_o[:, 3, None]
            h_tot = _part_integral(a3 + rest, ax, w_part, x_rel) + h_fk
            end = None
            if use_end:
                end = _end_term(b3[:, 0], aft_rel)
            h_tot = h_tot + _speed_part(b3, u, w_part, p_b, end, sgn)
            # weight of the part (m_part at its centroid): the roll and pitch moments of the rotated
            # lever arms, in both axes systems
            weight = m_part[None] * g
            dxg = cog_part[:, 0] - xc
            h_tot[..., 3] += cog_part[None, :, 2] * weight * eta_o[:, 3, None]
            h_tot[..., 4] += cog_part[None, :, 2] * weight * eta_o[:, 4, None]
            if body_axes:   # gravity m g (eta5, -eta4, -1) in ship axes: axial and lateral components
                fgy = -weight * eta_o[:, 3, None]
                h_tot[..., 0] += weight * eta_o[:, 4, None]
                h_tot[..., 1] += fgy
                h_tot[..., 5] += dxg[None] * fgy
            else:           # inertial axes: the yawed lever arms of the vertical static forces (C46)
                h_tot[..., 3] += eta_o[:, 5, None] * ((w_part * x_rel) @ buoy - weight * dxg[None])
            # hydrostatic pressure change -rho g (s_z + y eta4) on the cut face (as for Froude-Krylov)
            sz_c = eta_o[:, 2, None] - (xc - x_ref)[None] * eta_o[:, 4, None]
            h_tot[..., 0] -= face_sign * (-rho * g * sz_c * area_c[None])
            h_tot[..., 4] -= face_sign * (-rho * g * sz_c * zb_c[None])
            h_tot[..., 5] += face_sign * (-rho * g * eta_o[:, 3, None] * iyy_c[None])
            # inertia of the part
            inert = -(w_s**2)[:, None, None] * np.matmul(m6t[None], eta_r[:, None, :, None])[..., 0]
            load = inert - h_tot
            if side == "aft":
                load = -load
            out[iu, ib] = load
            if parts:   # the same sums, term by term (each linear): contributions to the load
                sgn_load = -1.0 if side == "aft" else 1.0

                def hydro(a3_p, b3_p, ax_p, u=u):
                    end_p = _end_term(b3_p[:, 0], aft_rel) if use_end else None
                    return (_part_integral(a3_p, ax_p, w_part, x_rel)
                            + _speed_part(b3_p, u, w_part, p_b, end_p, sgn))

                ax_r = np.zeros_like(ax)
                ax_r[..., 0] = ax_surge
                visc = np.zeros_like(s3)
                visc[..., 2] = roll_visc
                h_rad = hydro(a3_rad + visc, b3_rad, ax_r)
                ax_d = np.zeros_like(ax)
                ax_d[..., 0] = ax_dif
                h_dif = hydro(a3 - a3_rad, b3 - b3_rad, ax_d)
                pieces["inertia"][iu, ib] = sgn_load * inert
                pieces["radiation"][iu, ib] = -sgn_load * h_rad
                pieces["diffraction"][iu, ib] = -sgn_load * h_dif
                pieces["froude_krylov"][iu, ib] = -sgn_load * h_fk
                pieces["restoring"][iu, ib] = -sgn_load * (h_tot - h_rad - h_dif - h_fk)
    for arr in [out] + (list(pieces.values()) if parts else []):
        if axis_z != 0.0:
            # about (x_c, 0, axis_z): M' = M + (P - P') x F with P - P' = (0, 0, -axis_z)
            arr[..., 3] += axis_z * arr[..., 1]
            arr[..., 4] -= axis_z * arr[..., 0]
    result = (out,) + ((r_gb,) if gb_resistance else ()) + ((pieces,) if parts else ())
    return result if len(result) > 1 else out


def dataset_strip_model(hull, ds: xr.Dataset, section_solver=None) -> StripModel:
    """The StripModel of an RAO dataset, rebuilt from its attributes (draught, trim, 2-D section
    frequencies and method, g), as used by :func:`compute_loads` and
    :func:`striptheory.added_resistance.added_resistance`."""
    from striptheory.api import _as_hull, build_strip_model, default_section_solver

    grid = np.atleast_1d(np.asarray(ds.attrs["section_omega"], dtype=float))
    method = str(ds.attrs.get("section_method", "frank"))
    depth = float(ds["water_depth"]) if "water_depth" in ds else np.inf
    solved = np.atleast_1d(np.asarray(ds.attrs.get("section_omega_solved", grid), dtype=float))
    if section_solver is None and 5 <= solved.size < grid.size:
        # the RAOs were computed with the coarse 2-D solves and the spline (strip/section_grid.py):
        # the same here, so that the loads see the same sectional coefficients
        from striptheory.strip.section_grid import spline_section_solver

        section_solver = spline_section_solver(default_section_solver(method, depth), solved.size)
    return build_strip_model(_as_hull(hull), float(ds.attrs["draught"]), grid,
                             trim=float(ds.attrs.get("trim", 0.0)), method=method,
                             section_solver=section_solver, g=float(ds["g"]), water_depth=depth)


def _loading_of(ds: xr.Dataset):
    import json
    mass = float(ds.attrs["mass"])
    cog = np.asarray(ds.attrs["cog"], dtype=float)
    inertia = np.asarray(ds.attrs["inertia_about_cog"], dtype=float).reshape(3, 3)
    z_wl = 0.0
    lo = ds.attrs.get("loading")
    if isinstance(lo, str):
        try:
            z_wl = float(json.loads(lo)["cog_hull_frame"][2]) - float(cog[2])
        except (ValueError, KeyError, IndexError, TypeError):
            z_wl = 0.0
    return mass, cog, inertia, z_wl


def compute_loads(hull, ds: xr.Dataset, x_cut=None, *, weights=None, axis_z: float = 0.0,
                  side: str = "forward", axes: str = "inertial", model: StripModel | None = None,
                  section_solver=None, n_segments: int = 100) -> xr.Dataset:
    """Sectional load RAOs for an RAO dataset: a Dataset with the six load variables of
    :data:`LOAD_NAMES` (dims forward_speed, wave_direction, omega, x_cut; complex per unit wave
    amplitude; units attributes) and the mass distribution per cut.

    Parameters
    ----------
    hull : the hull the dataset was computed for (Hull or spec).
    ds : RAO dataset of :func:`striptheory.api.compute_rao`.
    x_cut : cut positions [m from AP] within the wetted length (InputError otherwise; default 21 cuts
        evenly over the wetted length, ends included).
    weights : a weight table CSV path, a table dict (:func:`read_weight_table`), a
        :class:`MassDistribution`, or None for :func:`default_mass_distribution`.
    axis_z : height of the load axis (torsion, bending about it) [m, from the calm waterline].
    side : "forward" (integrate the part forward of the cut) or "aft".
    axes : "inertial" (default) or "body" (ship axes rotating with the hull), see the module docstring.
    model : the StripModel of the RAO computation (default: rebuilt from the dataset's attributes).
    """
    from striptheory.api import _as_hull

    hull = _as_hull(hull)
    for name in ("RAO", "encounter_omega", "omega_effective", "added_mass"):
        if name not in ds:
            raise InputError(f"compute_loads: dataset has no {name!r} (from compute_rao?)")
    if model is None:
        model = dataset_strip_model(hull, ds, section_solver=section_solver)
    mass, cog, inertia, z_wl = _loading_of(ds)
    if isinstance(weights, MassDistribution):
        dist = weights
    elif weights is None:
        dist = default_mass_distribution(mass, cog, inertia, float(model.x[0]), float(model.x[-1]),
                                         n=n_segments)
    else:
        table = weights if isinstance(weights, dict) else read_weight_table(weights)
        dist = mass_distribution_from_table(table, mass, cog, inertia, z_wl,
                                            source=str(weights) if not isinstance(weights, dict)
                                            else "weight table")
    if x_cut is None:
        x_cut = np.linspace(float(model.x[0]), float(model.x[-1]), 21)
    xc = np.atleast_1d(np.asarray(x_cut, dtype=float))
    x_a, x_f = float(model.x[0]), float(model.x[-1])
    tol = 1e-9 * (x_f - x_a)
    outside = xc[(xc < x_a - tol) | (xc > x_f + tol)] if np.all(np.isfinite(xc)) else xc[:0]
    if outside.size:   # a cut outside the hull carries no load: almost surely a typo or a frame mix-up
        raise InputError(f"x_cut: {outside[0]:g} m is outside the wetted length {x_a:.4g} to {x_f:.4g} m "
                         "(x from AP)")
    loads = sectional_loads(model, ds, dist, xc, axis_z=axis_z, side=side, axes=axes)
    m_part, _, _ = dist.rigid_body(xc, np.inf, xc)
    dims = ("forward_speed", "wave_direction", "omega", "x_cut")
    coords = {"forward_speed": np.atleast_1d(ds["forward_speed"].values),
              "wave_direction": np.atleast_1d(ds["wave_direction"].values),
              "omega": ds["omega"].values, "x_cut": xc}
    out = xr.Dataset(coords=coords)
    for name, i, units, long_name in LOAD_NAMES:
        out[name] = xr.DataArray(loads[..., i], dims=dims,
                                 attrs={"units": units, "long_name": long_name + ", per unit wave amplitude"})
    out["x_cut"].attrs.update(units="m", long_name="cut position, x from AP")
    out["mass_forward_of_cut"] = xr.DataArray(m_part, dims=("x_cut",), attrs={"units": "kg"})
    out.attrs.update({"loads_axis_z": float(axis_z), "loads_side": side, "loads_axes": axes,
                      "loads_mass_distribution": dist.source,
                      "loads_sign": "internal load exerted by the aft part on the forward part, "
                                    "x forward, y port, z up; moments about (x_cut, 0, loads_axis_z)"})
    return out


def add_loads(ds: xr.Dataset, loads: xr.Dataset) -> xr.Dataset:
    """The RAO dataset with the load variables of :func:`compute_loads` merged in (replacing the loads
    of an earlier run, whatever their cuts)."""
    merged = ds.drop_dims("x_cut", errors="ignore").copy()
    for name in loads.data_vars:
        merged[name] = loads[name]
    merged.coords["x_cut"] = loads["x_cut"]
    for k, v in loads.attrs.items():
        merged.attrs[k] = v
    return merged

