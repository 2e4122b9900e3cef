"""Panelling of a :class:`~striptheory.sections.base.SectionContour` for close-fit methods.

The port half-contour (keel on the centre line -> waterline) is cut into straight panels whose
vertices lie on the given polyline. Corners of the polyline (turn > ``corner_angle``) are kept as
vertices, and the panels are shared among the pieces between corners in proportion to their arc
length. Within a piece the vertices are spaced uniformly in arc length (``spacing="arc"``), with
cosine clustering towards both ends of the piece (``spacing="cosine"``), or (``spacing="curvature"``,
the Frank default) in a variable that adds the turning angle to the arc length,
``s + w L_piece / (pi/2) Theta(s)``, Theta the cumulative turning angle, w = ``curvature_weight``: on a
tight bilge the panels turn by similar angles. With ``"curvature"`` the piece that starts at a smooth
keel (the contour meets the centre line at less than ``corner_angle / 2``, so that the keel is no
corner of the full section) is clustered towards its far end only (:func:`waterline_clustering`):
the keel of a smooth section is an ordinary point of the full contour, while the waterline (or the
next corner) is where the flow is singular. Every other piece is cosine-clustered at both ends. In
finite depth the flow through the gap between the keel and the sea bed wants the keel resolved as
well: :func:`keel_cosine_weight` raises the two-sided share of the first piece's map as the gap closes.

The full contour (both sides) is the port half and its mirror image in y = 0. Its panel order is:
starboard panels from the starboard waterline down to the keel, then port panels from the keel up
to the port waterline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour


@dataclass(frozen=True)
class HalfPanels:
    """Straight panels on the port half-contour and on the interior waterplane (lid).

    Attributes
    ----------
    vy, vz : (n + 1,) hull vertices from the keel (y = 0) to the waterline (z = 0) [m].
    lid_y : (n_lid + 1,) lid vertices on z = 0 from y = 0 to the half-breadth [m].
    """

    vy: np.ndarray
    vz: np.ndarray
    lid_y: np.ndarray

    @property
    def n(self) -> int:
        return self.vy.size - 1

    @property
    def mid_y(self) -> np.ndarray:
        return 0.5 * (self.vy[1:] + self.vy[:-1])

    @property
    def mid_z(self) -> np.ndarray:
        return 0.5 * (self.vz[1:] + self.vz[:-1])

    @property
    def length(self) -> np.ndarray:
        return np.hypot(_diff(self.vy), _diff(self.vz))

    @property
    def normal(self) -> np.ndarray:
        """(n, 2) unit normals (n_y, n_z) out of the body into the fluid (port half)."""
        dy = _diff(self.vy)
        dz = _diff(self.vz)
        ln = np.hypot(dy, dz)
        return np.column_stack([dz / ln, -dy / ln])

    def curvature_term(self, corner_angle: float = np.radians(30.0)) -> np.ndarray:
        """(n,) curvature correction ``kappa L / 2`` of each panel's own normal-derivative influence.

        A flat panel misses the principal-value contribution ``kappa L / 2`` that the curved contour
        would give at its mid-point (for a circle the kernel ``d ln r / dn_P`` equals ``1 / (2 R)``).
        ``kappa`` is the mean of the curvatures at the panel's two vertices, each the turning angle there
        divided by the mean length of the two panels that meet (the keel vertex turns towards the
        mirror panel, the waterline vertex copies its neighbour); turns larger than ``corner_angle``
        are real corners and get no correction.
        """
        alpha = np.arctan2(_diff(self.vz), _diff(self.vy))
        ln = self.length
        turn = np.empty(self.n + 1)
        turn[0] = 2.0 * alpha[0]
        turn[1:-1] = _wrap_angle(_diff(alpha))
        turn[np.abs(turn) > corner_angle] = 0.0
        # curvature at the vertices: turn over the mean length of the two panels that meet there (the
        # keel vertex joins the first panel and its mirror; the waterline vertex copies its neighbour)
        kap = np.empty(self.n + 1)
        kap[0] = turn[0] / ln[0]
        kap[1:-1] = turn[1:-1] / (0.5 * (ln[:-1] + ln[1:]))
        kap[-1] = kap[-2] if self.n > 1 else 0.0
        return 0.25 * (kap[:-1] + kap[1:]) * ln


def _diff(a: np.ndarray) -> np.ndarray:
    """``np.diff`` of a 1-D array (the same values, without its Python-level overhead: these run
    several times per section)."""
    return a[1:] - a[:-1]


def _wrap_angle(d: np.ndarray) -> np.ndarray:
    """Differences ``d`` of two angles in (-pi, pi] taken to (-pi, pi] (as ``np.angle(np.exp(1j d))``,
    without the complex exponential)."""
    return np.where(d > np.pi, d - 2.0 * np.pi, np.where(d <= -np.pi, d + 2.0 * np.pi, d))


def _clean_polyline(contour: SectionContour) -> tuple[np.ndarray, np.ndarray]:
    y = np.asarray(contour.y, dtype=float).copy()
    z = np.asarray(contour.z, dtype=float).copy()
    scale = max(float(np.max(np.abs(y))), float(np.max(np.abs(z))), 1e-300)
    tol = 1e-9 * scale
    y[np.abs(y) < tol] = 0.0
    z[np.abs(z) < tol] = 0.0
    keep = np.concatenate([[True], np.hypot(_diff(y), _diff(z)) > tol])
    y, z = y[keep], z[keep]
    # leading points on the centre line: keep only the last of them
    off_axis = np.nonzero(y > tol)[0]
    first = int(off_axis[0]) - 1 if off_axis.size else 0
    y, z = y[first:], z[first:]
    # trailing points on the waterline: keep only the first of them
    on_wl = np.nonzero(z >= -tol)[0]
    last = int(on_wl[0]) if on_wl.size else y.size - 1
    while last > 0 and z[last - 1] >= -tol:
        last -= 1
    y, z = y[: last + 1], z[: last + 1]
    return y, z


SPACINGS: tuple[str, ...] = ("cosine", "arc", "curvature")

#: Share of the two-sided cosine in :func:`waterline_clustering` (the rest is the one-sided sine) in
#: deep water. Chosen with the default panel count on the two accuracy measures of issue 19
#: (docs/sections_frank.md, "Ninth round"): 0.25 favours the Lewis-form curves (worst of 164 0.39 % at
#: 76 panels) but moves the Series 60 roll RAO by 0.81 % against 240 panels; 0.6 at 78 panels gives
#: 0.42 % and 0.37 %.
KEEL_COSINE_WEIGHT = 0.6


def cosine_clustering(u: np.ndarray) -> np.ndarray:
    """Map of [0, 1] onto itself clustered towards both ends: ``(1 - cos(pi u)) / 2``."""
    return 0.5 * (1.0 - np.cos(np.pi * u))


def waterline_clustering(u: np.ndarray, c: float = KEEL_COSINE_WEIGHT) -> np.ndarray:
    """Map of [0, 1] onto itself clustered towards u = 1: ``c (1 - cos(pi u)) / 2 + (1 - c)
    sin(pi u / 2)``. Its slope is 0 at u = 1 (as the cosine's) and ``(1 - c) pi / 2`` at u = 0 (0.63
    with the default c, against 0 for the two-sided cosine, c = 1, and 1 for uniform spacing)."""
    return c * cosine_clustering(u) + (1.0 - c) * np.sin(0.5 * np.pi * u)


def keel_cosine_weight(water_depth: float, draught: float) -> float:
    """The c of :func:`waterline_clustering` for a section of ``draught`` in ``water_depth``:
    ``c_deep + (1 - c_deep) exp(-(h - T) / T)``, c_deep = :data:`KEEL_COSINE_WEIGHT`. It tends to the
    deep-water value as the keel clearance grows (within 1e-4 from h = 10 T: the finite-depth solver
    keeps its deep-water limit) and to the two-sided cosine as the gap closes (0.84 at h = 1.5 T; with
    c = 0.25 at that depth the 60-panel roll damping of a Lewis form missed the radiated energy by 3 %,
    with c = 0.7-1 by 0.2-0.3 %; tests/test_frank_depth.py)."""
    c = KEEL_COSINE_WEIGHT
    if not math.isfinite(water_depth):
        return c
    return c + (1.0 - c) * math.exp(-max(water_depth - draught, 0.0) / draught)


def _turn_weighted_length(s, y, z, corners, weight):
    """Monotone spacing variable ``s + weight * L_piece / (pi / 2) * Theta(s)`` per piece, Theta the
    cumulative absolute turning angle of the polyline inside the piece (each vertex's turn spread over
    its two segments; the corners between pieces excluded).

    For a circular arc Theta is proportional to s, so the spacing is unchanged; a tight bilge gets
    more panels. Corners (piece ends) keep their positions.
    """
    t = np.arctan2(_diff(z), _diff(y))
    turn = np.zeros(s.size)
    turn[1:-1] = np.abs(_wrap_angle(_diff(t)))
    turn[list(corners)] = 0.0
    seg_turn = 0.5 * (turn[:-1] + turn[1:])
    out = np.empty_like(s)
    out[0] = 0.0
    for k in range(len(corners) - 1):
        a, b = corners[k], corners[k + 1]
        theta = np.concatenate([[0.0], np.cumsum(seg_turn[a:b])])
        out[a:b + 1] = out[a] + (s[a:b + 1] - s[a]) + weight * (s[b] - s[a]) / (0.5 * np.pi) * theta
    return out


def panel_contour(
    contour: SectionContour,
    n_panels: int = 40,
    *,
    spacing: str = "cosine",
    corner_angle: float = np.radians(30.0),
    n_lid: int | None = None,
    curvature_weight: float = 0.5,
    keel_weight: float | None = None,
) -> HalfPanels:
    """Cut a section contour into straight panels.

    Parameters
    ----------
    contour
        The port half-contour.
    n_panels
        Number of panels on the *full* contour (both sides); must be even, >= 4.
    spacing
        ``"cosine"`` (clustered towards the ends and corners), ``"arc"`` (uniform in arc length) or
        ``"curvature"`` (cosine clustering in arc length plus weighted turning angle, see the module
        docstring).
    corner_angle
        Polyline vertices where the contour turns by more than this [rad] are kept as panel vertices.
    n_lid
        Number of lid panels on the port half of the interior waterplane; default: about the
        half-breadth divided by the mean hull panel length (at least 2).
    curvature_weight
        Weight w of the turning angle for ``spacing="curvature"``.
    keel_weight
        With ``spacing="curvature"``: the two-sided cosine's share c in the first piece's map
        (:func:`waterline_clustering`; default :data:`KEEL_COSINE_WEIGHT`, deep water; 1 clusters a
        smooth keel as the other piece ends).

    Raises
    ------
    InputError
        Fewer than 3 contour points, a degenerate (zero-area or zero-breadth) section or a bad option.
    """
    name = contour.name
    if contour.y.size < 3:
        raise InputError(f"{name}: contour needs at least 3 points, got {contour.y.size}")
    if n_panels < 4 or n_panels % 2:
        raise InputError(f"{name}: n_panels must be an even number >= 4, got {n_panels}")
    if not (np.isfinite(curvature_weight) and curvature_weight >= 0.0):
        raise InputError(f"{name}: curvature_weight must be finite and >= 0, got {curvature_weight}")
    if spacing not in SPACINGS:
        raise InputError(f"{name}: spacing must be one of {SPACINGS}, got {spacing!r}")
    y, z = _clean_polyline(contour)
    scale = max(contour.half_breadth, contour.draught, 1e-300)
    if y.size < 2 or contour.area <= 1e-9 * scale * scale or contour.half_breadth <= 1e-9 * scale:
        raise InputError(f"{name}: section has zero area (degenerate contour)")
    if contour.draught <= 1e-9 * scale:
        raise InputError(f"{name}: section has zero draught (degenerate contour)")
    seg = np.hypot(_diff(y), _diff(z))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    # corners
    t = np.column_stack([_diff(y), _diff(z)]) / seg[:, None]
    turn = np.arccos(np.clip(np.sum(t[1:] * t[:-1], axis=1), -1.0, 1.0))
    corners = [0] + [i + 1 for i in np.nonzero(turn > corner_angle)[0]] + [y.size - 1]
    pieces = _diff(s[corners])
    n_half = n_panels // 2
    if n_half < len(pieces):
        raise InputError(f"{name}: n_panels = {n_panels} is too small for {len(pieces)} contour pieces")
    counts = np.maximum(1, np.floor(pieces / s[-1] * n_half).astype(int))
    while counts.sum() < n_half:
        counts[np.argmax(pieces / counts)] += 1
    while counts.sum() > n_half:
        j = np.argmax(np.where(counts > 1, counts / pieces, -np.inf))
        counts[j] -= 1
    # spacing variable: arc length, or arc length plus the turning angle scaled to the piece length
    sv = s if spacing in ("cosine", "arc") else _turn_weighted_length(s, y, z, corners, curvature_weight)
    # the keel is a corner of the full section where the contour meets the centre line obliquely
    smooth_keel = 2.0 * abs(math.atan2(z[1] - z[0], y[1] - y[0])) <= corner_angle
    targets = []
    for k, m in enumerate(counts):
        u = np.linspace(0.0, 1.0, m + 1)
        if spacing == "curvature" and k == 0 and smooth_keel:
            u = waterline_clustering(u, KEEL_COSINE_WEIGHT if keel_weight is None else keel_weight)
        elif spacing != "arc":
            u = cosine_clustering(u)
        s0, s1 = sv[corners[k]], sv[corners[k + 1]]
        targets.append(s0 + (s1 - s0) * u[:-1])
    targets.append([sv[-1]])
    st = np.interp(np.concatenate(targets), sv, s)
    vy = np.interp(st, s, y)
    vz = np.interp(st, s, z)
    vy[0] = 0.0
    vz[-1] = 0.0
    b = vy[-1]
    if n_lid is None:
        n_lid = max(2, int(round(b / (s[-1] / n_half))))
    lid_y = np.linspace(0.0, b, n_lid + 1)
    return HalfPanels(vy=vy, vz=vz, lid_y=lid_y)
