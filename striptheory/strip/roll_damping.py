"""Viscous roll damping by Ikeda's component method (friction, eddy, lift, bilge keels).

The roll damping of a ship is split into components that are predicted separately (Ikeda, Himeno &
Tanaka 1978; summary and formulas in Himeno 1981, "Prediction of ship roll damping: state of the art",
Univ. Michigan NAME report 239). This module gives the *viscous* components only; the wave (radiation)
component comes from the strip theory itself and must not be added twice.

All components are returned as equivalent-linear roll damping coefficients ``B44`` [N m s/rad] about
the longitudinal axis through the centre of gravity G, for harmonic roll ``phi = phi_a cos(omega t)``:
the linear coefficient that dissipates the same energy per cycle. A quadratic damping moment
``b_q |phi'| phi'`` has the equivalent ``8 / (3 pi) omega phi_a b_q`` (:func:`equivalent_linear`).

Geometry is taken from the hull itself: ``sections`` are the underwater port half-contours
(:class:`~striptheory.sections.base.SectionContour`, z = 0 on the waterline) at stations x. The
sectional half-breadth, draught and area coefficient give the Lewis coefficients used by the eddy
component; the contours give the wetted surface and the mean radius for the friction component and the
position of the bilge (keel root) for the bilge-keel component. See ``docs/roll_damping.md``.

Sign convention: ``zg`` is the height of G above the waterline (negative below). Ikeda's papers use
``OG``, the distance from the waterline down to G (positive downward), so ``OG = -zg``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour
from striptheory.sections.lewis import lewis_coefficients, sigma_limits

__all__ = [
    "BilgeKeels", "IkedaHull", "RollDamping", "bilge_keels_from_dict", "equivalent_linear",
    "ikeda_hull", "ikeda_roll_damping", "kato_friction_coefficient",
]

#: Sections with half-breadth or draught below this fraction of the largest are ignored (pointed ends).
_TINY = 1e-3


def equivalent_linear(b_quadratic, omega, amplitude):
    """Equivalent-linear damping of a quadratic damping ``b_q |phi'| phi'`` [N m s^2/rad^2].

    ``B_eq = 8 / (3 pi) * omega * amplitude * b_q`` [N m s/rad] (equal energy dissipated per cycle of
    ``phi = amplitude cos(omega t)``); numpy-broadcast over the arguments.
    """
    return 8.0 / (3.0 * np.pi) * np.asarray(omega) * np.asarray(amplitude) * np.asarray(b_quadratic)


@dataclass(frozen=True)
class BilgeKeels:
    """A pair of bilge keels (one each side), fitted at the turn of the bilge.

    Parameters
    ----------
    breadth : height of the keel normal to the hull, b_BK [m] (> 0).
    x_start, x_end : longitudinal extent, x from the AP [m] (x_start < x_end).

    Use :meth:`centred` to give length and centre instead of the ends.
    """

    breadth: float
    x_start: float
    x_end: float

    def __post_init__(self) -> None:
        vals = (self.breadth, self.x_start, self.x_end)
        if not all(math.isfinite(float(v)) for v in vals):
            raise InputError(f"bilge_keels: breadth and extent must be finite, got {vals}")
        if self.breadth <= 0.0:
            raise InputError(f"bilge_keels.breadth must be > 0 m, got {self.breadth:g}")
        if not self.x_end > self.x_start:
            raise InputError(f"bilge_keels: x_end ({self.x_end:g}) must exceed x_start ({self.x_start:g})")

    @classmethod
    def centred(cls, *, breadth: float, length: float, x_centre: float) -> BilgeKeels:
        """Bilge keels of ``length`` [m] centred at ``x_centre`` [m from AP]."""
        if not length > 0.0:
            raise InputError(f"bilge_keels.length must be > 0 m, got {length:g}")
        return cls(breadth=breadth, x_start=x_centre - 0.5 * length, x_end=x_centre + 0.5 * length)

    @property
    def length(self) -> float:
        """Length of each keel [m]."""
        return self.x_end - self.x_start


_KEEL_FORMS = ({"breadth", "length", "x_centre"}, {"breadth", "x_start", "x_end"})


def bilge_keels_from_dict(data, source: str = "bilge_keels") -> BilgeKeels:
    """:class:`BilgeKeels` from ``{breadth, length, x_centre}`` or ``{breadth, x_start, x_end}`` [m].

    Anything else (not a table, missing or unknown keys, non-numbers) raises InputError naming
    ``source``.
    """
    if isinstance(data, BilgeKeels):
        return data
    if not isinstance(data, dict):
        raise InputError(f"{source} must be a table {{breadth, length, x_centre}} or "
                         f"{{breadth, x_start, x_end}} [m], got {data!r}")
    keys = set(data)
    if keys not in _KEEL_FORMS:
        form = max(_KEEL_FORMS, key=lambda f: len(f & keys))
        missing, unknown = sorted(form - keys), sorted(keys - form)
        what = "; ".join(t for t in (f"missing {missing}" if missing else "",
                                     f"unknown {unknown}" if unknown else "") if t)
        raise InputError(f"{source}: {what} (give breadth, length, x_centre or breadth, x_start, x_end [m])")
    for key, value in data.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(f"{source}.{key} must be a number [m], got {value!r}")
    vals = {k: float(v) for k, v in data.items()}
    try:
        return BilgeKeels.centred(**vals) if "length" in vals else BilgeKeels(**vals)
    except InputError as exc:
        raise InputError(f"{source}: {exc}") from None


@dataclass(frozen=True)
class RollDamping:
    """Equivalent-linear viscous roll damping components [N m s/rad] about the roll axis through G.

    Arrays broadcast from ``omega`` and ``roll_amplitude``. ``total`` is the sum of the four.
    """

    friction: np.ndarray
    eddy: np.ndarray
    lift: np.ndarray
    bilge_keel: np.ndarray
    total: np.ndarray


# ------------------------------------------------------------------------------------------------
# Friction (Kato 1958, Ikeda's speed correction)

#: Kato's ``Cf = LAMINAR Rn^(-1/2) + TURBULENT Rn^(-TURBULENT_POWER)``,
#: ``Rn = RN_FACTOR r_f^2 phi_a^2 / (T nu)``
_KATO_LAMINAR, _KATO_TURBULENT, _KATO_TURBULENT_POWER, _KATO_RN_FACTOR = 1.328, 0.014, 0.114, 3.22


def kato_friction_coefficient(reynolds):
    """Kato's skin-friction coefficient of a rolling hull, laminar plus turbulent term.

    ``Cf = 1.328 Rn^(-1/2) + 0.014 Rn^(-0.114)`` with ``Rn = 3.22 r_f^2 phi_a^2 / (T nu)`` and T the roll
    period (Kato 1958, as quoted by Himeno 1981).
    """
    rn = np.asarray(reynolds, dtype=float)
    return _KATO_LAMINAR * rn**-0.5 + _KATO_TURBULENT * rn**-_KATO_TURBULENT_POWER


def _friction(area, r_f, omega, phi_a, u, lpp, rho, nu):
    """Kato's friction component at ``omega`` and ``phi_a`` (broadcast together). ``Rn = c omega phi_a^2``
    (``c = 3.22 r_f^2 / (2 pi nu)``), so the powers of :func:`kato_friction_coefficient` split into
    powers of ``c omega`` and of ``phi_a``, each taken on its own array (a table of frequencies times
    amplitudes needs a power per frequency and per amplitude, not per entry)."""
    omega = np.asarray(omega, dtype=float)
    phi_a = np.asarray(phi_a, dtype=float)
    cw = _KATO_RN_FACTOR * r_f**2 * omega / (2.0 * np.pi * nu)
    cf = (_KATO_LAMINAR * cw**-0.5 / phi_a
          + _KATO_TURBULENT * (cw**-_KATO_TURBULENT_POWER * phi_a**(-2.0 * _KATO_TURBULENT_POWER)))
    b0 = 4.0 / (3.0 * np.pi) * rho * area * r_f**3 * phi_a * omega * cf
    return b0 * (1.0 + 4.1 * u / (omega * lpp))


# ------------------------------------------------------------------------------------------------
# Eddy (Ikeda, Himeno & Tanaka 1978)

def _section_lewis(b, d, sigma):
    """Lewis a1, a3, M of a section, with sigma clipped into the valid Lewis band."""
    h0 = b / d
    lo, hi = sigma_limits(h0)
    margin = 0.02 * (hi - lo)
    s = min(max(sigma, lo + margin), hi - margin)
    return lewis_coefficients(b, d, s)


def _bilge_radius(d, h0, sigma):
    """Ikeda's bilge radius from H0 = B/(2d) and sigma (circular bilge of a box-like section)."""
    if sigma >= 1.0:
        return 0.0
    r = 2.0 * d * math.sqrt(max(h0 * (sigma - 1.0) / (math.pi - 4.0), 0.0))
    if r > d or r > h0 * d:
        r = d if h0 > 1.0 else h0 * d
    return r


def _eddy_cr(b, d, sigma, og):
    """Ikeda's eddy-making coefficient C_R of one section (zero speed, per unit length).

    The sectional eddy damping is ``B'_E0 = 4/(3 pi) rho d^4 omega phi_a C_R`` [N m s/rad per m].
    """
    h0 = b / d
    # Form parameters of the section measured from the roll axis (draught d - OG): Ikeda's H0', sigma'.
    # Its Lewis form gives r_max, M, A, B and H (distances from the roll axis).
    ogd = og / d
    if 1.0 - ogd < 0.05:  # section (almost) entirely above the roll axis: formula undefined, negligible
        return 0.0
    dp = d * (1.0 - ogd)
    a1, a3, m = _section_lewis(b, dp, (sigma - ogd) / (1.0 - ogd))
    h0p = b / dp
    sigp = math.pi / 4.0 * (1.0 - a1**2 - 3.0 * a3**2) / ((1.0 + a3) ** 2 - a1**2)  # after clipping
    # largest distance of that Lewis contour from its origin (the roll axis): at psi1 = 0 or psi2
    psis = [0.0]
    if a3 != 0.0:
        c = a1 * (1.0 + a3) / (4.0 * a3)
        if abs(c) <= 1.0:
            psis.append(0.5 * math.acos(c))

    def radius(psi):
        return m * math.hypot((1 + a1) * math.sin(psi) - a3 * math.sin(3 * psi),
                              (1 - a1) * math.cos(psi) + a3 * math.cos(3 * psi))

    psi = max(psis, key=radius)
    r_max = radius(psi)
    aa = (-2 * a3 * math.cos(5 * psi) + a1 * (1 - a3) * math.cos(3 * psi)
          + ((6 - 3 * a1) * a3**2 + (a1**2 - 3 * a1) * a3 + a1**2) * math.cos(psi))
    bb = (-2 * a3 * math.sin(5 * psi) + a1 * (1 - a3) * math.sin(3 * psi)
          + ((6 + 3 * a1) * a3**2 + (3 * a1 + a1**2) * a3 + a1**2) * math.sin(psi))
    hh = 1 + a1**2 + 9 * a3**2 + 2 * a1 * (1 - 3 * a3) * math.cos(2 * psi) - 6 * a3 * math.cos(4 * psi)
    f3 = 1.0 + 4.0 * math.exp(-1.65e5 * (1.0 - sigma) ** 2)
    gamma = (math.sqrt(math.pi) * f3 / (2.0 * dp * math.sqrt(h0p * sigp))
             * (r_max + 2.0 * m / hh * math.hypot(aa, bb)))
    cp = 0.5 * (0.87 * math.exp(-gamma) - 4.0 * math.exp(-0.187 * gamma) + 3.0)
    f1 = 0.5 * (1.0 + math.tanh(20.0 * sigma - 14.0))
    f2 = (0.5 * (1.0 - math.cos(math.pi * sigma))
          - 1.5 * (1.0 - math.exp(-5.0 * (1.0 - sigma))) * math.sin(math.pi * sigma) ** 2)
    rd = _bilge_radius(d, h0, sigma) / d
    bracket = (1.0 - f1 * rd) * (1.0 - ogd - f1 * rd) + f2 * (h0 - f1 * rd) ** 2
    return max((r_max / d) ** 2 * cp * bracket, 0.0)


# ------------------------------------------------------------------------------------------------
# Bilge keels (Ikeda 1979 as in Himeno 1981): normal force and hull pressure, per unit keel length

def _bilge_keel_section(b, d, sigma, og, r_b, b_bk, omega, phi_a, rho):
    """Normal-force and hull-pressure damping per unit length of a pair of bilge keels."""
    h0 = b / d
    f = 1.0 + 0.3 * np.exp(-160.0 * (1.0 - sigma))
    ratio = b_bk / (np.pi * r_b * phi_a * f)
    cd = 22.5 * ratio + 2.4
    normal = 8.0 / (3.0 * np.pi) * rho * r_b**3 * b_bk * omega * phi_a * f**2 * cd
    # pressure on the hull in front of (C_p+) and behind (C_p-) the keels
    cp_plus = 1.2
    cp_minus = -22.5 * ratio - 1.2
    s0 = 0.3 * np.pi * f * r_b * phi_a + 1.95 * b_bk
    r = _bilge_radius(d, h0, sigma)
    m1 = r / d
    m2 = og / d
    m3 = 1.0 - m1 - m2
    m4 = h0 - m1
    den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 + 0.0106 * h0) * m1) / den
    long = s0 > 0.25 * np.pi * r
    m7 = np.where(long, s0 / d - 0.25 * np.pi * m1, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        short_m8 = m7 + 1.414 * m1 * (1.0 - np.cos(s0 / r)) if r > 0 else m7
    m8 = np.where(long, m7 + 0.414 * m1, short_m8)
    a_coef = (m3 + m4) * m8 - m7**2
    b_coef = (m4**3 / (3.0 * (h0 - 0.215 * m1))
              + (1.0 - m1) ** 2 * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
              + m1 * (m3 * m5 + m4 * m6))
    integral = -a_coef * cp_minus + b_coef * cp_plus
    pressure = 4.0 / (3.0 * np.pi) * rho * r_b**2 * d**2 * omega * phi_a * f**2 * integral
    return normal, pressure


# ------------------------------------------------------------------------------------------------
# Geometry of the sections

@dataclass(frozen=True)
class _Section:
    x: float
    b: float        # largest half-breadth of the underwater section (the waterline one for most) [m]
    d: float        # draught [m]
    sigma: float    # area coefficient A / (2 b d)
    girth: float    # half girth, keel to waterline [m]
    r3: float       # integral of r^3 dl over the half contour, r from G [m^4]
    r_bilge: float  # distance from G to the bilge point (nearest to the corner (b, -d)) [m]


def _geometry(sections, zg) -> list[_Section]:
    out = []
    for item in sections:
        try:
            x, c = item
        except (TypeError, ValueError):
            raise InputError("sections must be a list of (x, SectionContour) pairs") from None
        if not isinstance(c, SectionContour):
            raise InputError(f"sections: item at x={x!r} is not a SectionContour")
        x = float(x)
        if not math.isfinite(x):
            raise InputError(f"{c.name}: station x must be finite, got {x!r}")
        y, z = c.y, c.z
        seg = np.hypot(np.diff(y), np.diff(z))
        ym, zm = 0.5 * (y[1:] + y[:-1]), 0.5 * (z[1:] + z[:-1])
        r = np.hypot(ym, zm - zg)
        # Largest half-breadth, not the waterline one: a bulb or a flared-in section then still has
        # sigma <= 1 and a meaningful H0 (Ikeda's sectional parameters assume B on the waterline).
        b, d = float(np.max(y)), c.draught
        sigma = min(c.area / (2.0 * b * d), 1.0) if b > 0 and d > 0 else 0.0
        k = int(np.argmin(np.hypot(y - b, z + d)))
        out.append(_Section(x, b, d, sigma, float(seg.sum()), float(np.sum(r**3 * seg)),
                            float(np.hypot(y[k], z[k] - zg))))
    if len(out) < 2:
        raise InputError("sections: need at least two stations")
    out.sort(key=lambda s: s.x)
    xs = np.array([s.x for s in out])
    if np.any(np.diff(xs) <= 0):
        raise InputError("sections: station x values must be distinct")
    return out


@dataclass(frozen=True)
class IkedaHull:
    """The speed-, frequency- and amplitude-independent part of :func:`ikeda_roll_damping`.

    Attributes
    ----------
    zg : height of G above the waterline [m] it was computed for.
    sections : the stations' form parameters, sorted by x; wet : per station, whether it counts
        (not a pointed end); x : (n_s,) station positions [m].
    area : wetted surface of both sides [m^2]; r_f : mean radius from G, ``(int r^3 dS / S)^(1/3)`` [m].
    eddy_integral : ``integral C_R d^4 dx`` of the eddy component [m^5].
    """

    zg: float
    sections: tuple
    wet: tuple
    x: np.ndarray
    area: float
    r_f: float
    eddy_integral: float


def ikeda_hull(sections: Sequence[tuple[float, SectionContour]], zg: float) -> IkedaHull:
    """:class:`IkedaHull` of ``sections`` (as :func:`ikeda_roll_damping`) for G at ``zg`` [m above the
    waterline]: the friction surface and radius, and the eddy integral (the sectional ``C_R d^4``)."""
    zg = float(zg)
    secs = _geometry(sections, zg)
    x = np.array([s.x for s in secs])
    x.setflags(write=False)
    b_max = max(s.b for s in secs)
    d_max = max(s.d for s in secs)
    wet = tuple(s.b > _TINY * b_max and s.d > _TINY * d_max and s.sigma > 0 for s in secs)
    # friction: wetted surface and mean radius from the contours (both sides)
    area = float(np.trapezoid(2.0 * np.array([s.girth for s in secs]), x))
    r3 = float(np.trapezoid(2.0 * np.array([s.r3 for s in secs]), x))
    r_f = (r3 / area) ** (1.0 / 3.0)
    # eddy: sectional C_R d^4 integrated along x
    og = -zg
    cr_d4 = np.array([_eddy_cr(s.b, s.d, s.sigma, og) * s.d**4 if ok else 0.0
                      for s, ok in zip(secs, wet, strict=True)])
    return IkedaHull(zg, tuple(secs), wet, x, area, r_f, float(np.trapezoid(cr_d4, x)))


def _integrate_over(x, values, a, b):
    """Trapezoidal integral of samples ``values[..., i]`` at ``x[i]`` over [a, b] (linear in between)."""
    a, b = max(a, x[0]), min(b, x[-1])
    if b <= a:
        return np.zeros(values.shape[:-1])
    grid = np.unique(np.concatenate([[a, b], x[(x > a) & (x < b)]]))
    flat = values.reshape(-1, values.shape[-1])
    interp = np.array([np.interp(grid, x, row) for row in flat])
    return np.trapezoid(interp, grid, axis=-1).reshape(values.shape[:-1])


def _positive(name, value):
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise InputError(f"{name} must be a positive finite number, got {value!r}")
    return v


def ikeda_roll_damping(
    sections: Sequence[tuple[float, SectionContour]],
    *,
    omega,
    roll_amplitude,
    forward_speed: float,
    zg: float,
    lpp: float,
    beam: float,
    draught: float,
    block_coefficient: float,
    midship_coefficient: float,
    rho: float = 1025.0,
    nu: float = 1.1883e-6,
    bilge_keels: BilgeKeels | None = None,
    hull_part: IkedaHull | None = None,
) -> RollDamping:
    """Viscous roll damping of a ship by Ikeda's component method (wave component excluded).

    Parameters
    ----------
    sections : list of ``(x, SectionContour)``, x from the AP [m]; underwater port half-contours in the
        hydrodynamic frame (z = 0 on the waterline). At least two stations, covering the hull.
    omega : roll (encounter) frequency [rad/s], array, > 0.
    roll_amplitude : roll amplitude phi_a [rad], scalar or array broadcastable with ``omega``, > 0.
    forward_speed : ship speed U [m/s], >= 0.
    zg : height of G above the waterline [m] (negative below); the roll axis passes through G.
    lpp, beam, draught : ship length, breadth and draught [m] (lift component and speed corrections).
    block_coefficient : C_B [-] (kept for the signature; the friction area comes from the sections).
    midship_coefficient : C_M [-] (lift component: Ikeda's kappa).
    rho, nu : water density [kg/m^3] and kinematic viscosity [m^2/s].
    bilge_keels : :class:`BilgeKeels` or None (no bilge keels: that component is zero). Keels are
        clipped to the stations' x range; keels entirely outside it raise InputError.
    hull_part : :func:`ikeda_hull` of ``sections`` and ``zg``, if already computed (it depends on
        neither speed, frequency nor amplitude: one serves the calls for several speeds); None
        computes it here.

    Returns
    -------
    RollDamping
        ``friction, eddy, lift, bilge_keel, total`` [N m s/rad], equivalent-linear about the axis
        through G, arrays of the broadcast shape of ``omega`` and ``roll_amplitude``.

    Notes
    -----
    Friction: Kato's formula ``B_F = 4/(3 pi) rho S r_f^3 phi_a omega C_f``, S the wetted surface and r_f
    the mean radius (``S r_f^3 = integral r^3 dS``, r from G) both integrated over the sections, times
    ``1 + 4.1 U / (omega L)``. Eddy: Ikeda's sectional ``4/(3 pi) rho d^4 omega phi_a C_R`` integrated
    over x, times ``(0.04 K)^2 / (1 + (0.04 K)^2)``, ``K = omega L / U``. Lift:
    ``rho/2 L d U k_N l_O l_R (1 - 1.4 OG/l_R + 0.7 OG^2/(l_O l_R))``. Bilge keels: normal-force and
    hull-pressure components integrated over the keel length, independent of speed.
    """
    lpp = _positive("lpp", lpp)
    beam = _positive("beam", beam)
    draught = _positive("draught", draught)
    rho = _positive("rho", rho)
    nu = _positive("nu", nu)
    cb = _positive("block_coefficient", block_coefficient)
    cm = _positive("midship_coefficient", midship_coefficient)
    if cb > 1.0 or cm > 1.0:
        raise InputError(f"block_coefficient ({cb:g}) and midship_coefficient ({cm:g}) must be <= 1")
    u = float(forward_speed)
    if not (math.isfinite(u) and u >= 0.0):
        raise InputError(f"forward_speed must be finite and >= 0 m/s, got {forward_speed!r}")
    zg = float(zg)
    if not math.isfinite(zg) or zg <= -draught:
        raise InputError(f"zg must be finite and above the keel (zg > -draught = {-draught:g} m), got {zg:g}")
    w = np.asarray(omega, dtype=float)
    phi = np.asarray(roll_amplitude, dtype=float)
    if not (np.all(np.isfinite(w)) and np.all(w > 0)):
        raise InputError("omega must be finite and > 0 rad/s")
    if not (np.all(np.isfinite(phi)) and np.all(phi > 0)):
        raise InputError("roll_amplitude must be finite and > 0 rad")
    if np.any(phi > 1.0):
        raise InputError("roll_amplitude looks like degrees (> 1 rad); give radians")
    w, phi = np.broadcast_arrays(w, phi)
    og = -zg

    if hull_part is None:
        hull_part = ikeda_hull(sections, zg)
    elif hull_part.zg != zg:
        raise InputError(f"hull_part was prepared for zg = {hull_part.zg:g} m, not {zg:g} m")
    elif (len(hull_part.x) != len(sections)
          or not np.allclose(np.sort([float(xs) for xs, _ in sections]), hull_part.x, rtol=0.0, atol=1e-9)):
        raise InputError("hull_part was prepared for other sections (station positions differ)")
    secs, wet, x = hull_part.sections, hull_part.wet, hull_part.x
    area, r_f = hull_part.area, hull_part.r_f
    friction = _friction(area, r_f, w, phi, u, lpp, rho, nu)

    # eddy: sectional C_R d^4 integrated along x
    eddy0 = 4.0 / (3.0 * np.pi) * rho * w * phi * hull_part.eddy_integral
    if u > 0.0:
        k2 = (0.04 * w * lpp / u) ** 2
        eddy = eddy0 * k2 / (1.0 + k2)
    else:
        eddy = eddy0

    # lift (Ikeda): linear in U, independent of omega and amplitude
    kappa = 0.0 if cm <= 0.92 else (0.1 if cm <= 0.97 else 0.3)
    k_n = 2.0 * np.pi * draught / lpp + kappa * (4.1 * beam / lpp - 0.045)
    l_o, l_r = 0.3 * draught, 0.5 * draught
    lift_value = (0.5 * rho * lpp * draught * u * k_n * l_o * l_r
                  * (1.0 - 1.4 * og / l_r + 0.7 * og**2 / (l_o * l_r)))
    lift = np.full(w.shape, max(lift_value, 0.0))

    # bilge keels
    if bilge_keels is None:
        bk = np.zeros(w.shape)
    else:
        if min(bilge_keels.x_end, x[-1]) <= max(bilge_keels.x_start, x[0]):
            raise InputError(
                f"bilge_keels: x_start..x_end = {bilge_keels.x_start:g}..{bilge_keels.x_end:g} m does not "
                f"overlap the hull (stations x = {x[0]:g}..{x[-1]:g} m from AP)")
        per_length = np.zeros(w.shape + (len(secs),))
        for i, (s, ok) in enumerate(zip(secs, wet, strict=True)):
            if ok:
                n, p = _bilge_keel_section(s.b, s.d, s.sigma, og, s.r_bilge, bilge_keels.breadth, w, phi, rho)
                per_length[..., i] = n + p
        bk = _integrate_over(x, per_length, bilge_keels.x_start, bilge_keels.x_end)
        bk = np.maximum(bk, 0.0)

    total = friction + eddy + lift + bk
    return RollDamping(friction=friction, eddy=eddy, lift=lift, bilge_keel=bk, total=total)
