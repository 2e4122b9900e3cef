"""Analytic hulls: the Wigley hull forms of Journee (1992) and a rectangular barge.

Wigley hulls (Journee 1992, "Experiments and calculations on four Wigley hullforms", TU Delft Ship
Hydromechanics Laboratory report 909)::

    eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4
    xi = 2 x'/L (x' from midship), eta = 2 y/B, zeta = z'/d (z' from the waterline)

with L = 3.0 m and d = 0.1875 m for all four models, and

    ======  =====  ======  ==========================
    model   alpha  B [m]   volume [m^3] (Cb)
    ======  =====  ======  ==========================
    I       1      0.30    0.0946 (0.5607)
    II      1      0.60    0.1892 (0.5607)
    III     0      0.30    0.0780 (0.4622)
    IV      0      0.60    0.1560 (0.4622)
    ======  =====  ======  ==========================

(L/B = 10 for I and III, 5 for II and IV; B/d = 1.6 and 3.2). Above the design waterline the sides
are continued vertically (the formula has vertical sides at zeta = 0) up to a deck at 1.6 d.
"""

from __future__ import annotations

import re

import numpy as np

from striptheory.conventions import RHO_FRESH_WATER, RHO_SEA_WATER
from striptheory.errors import InputError, shown
from striptheory.hull.contour import StationContour
from striptheory.hull.hull import Hull

#: Journee (1992) Wigley models: alpha, L, B, d [m].
WIGLEY_MODELS: dict[str, dict[str, float]] = {
    "I": {"alpha": 1.0, "L": 3.0, "B": 0.3, "d": 0.1875},
    "II": {"alpha": 1.0, "L": 3.0, "B": 0.6, "d": 0.1875},
    "III": {"alpha": 0.0, "L": 3.0, "B": 0.3, "d": 0.1875},
    "IV": {"alpha": 0.0, "L": 3.0, "B": 0.6, "d": 0.1875},
}

WIGLEY_SOURCE = (
    "Journee, J.M.J. (1992), Experiments and calculations on four Wigley hullforms, TU Delft Ship "
    "Hydromechanics Laboratory report 909; "
    "eta = (1-zeta^2)(1-xi^2)(1+0.2xi^2) + alpha zeta^2(1-zeta^8)(1-xi^2)^4"
)


def wigley_eta(xi, zeta, alpha: float):
    """Non-dimensional half-breadth eta = 2y/B of the Wigley formula at xi = 2x'/L, zeta = z'/d."""
    xi = np.asarray(xi, dtype=float)
    zeta = np.asarray(zeta, dtype=float)
    eta = ((1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2)
           + alpha * zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4)
    return np.clip(eta, 0.0, None)


def wigley_hull(model: str = "III", n_stations: int = 41, n_points: int = 61,
                rho: float = RHO_FRESH_WATER) -> Hull:
    """Journee's Wigley hull ``model`` ("I".."IV") as station contours.

    Stations are equally spaced from the AP (x = 0) to the FP (x = L), the end stations being the
    zero-breadth stem and stern lines. Each contour has ``n_points`` points from the keel to the
    waterline, clustered towards the keel (zeta = -cos(pi s / 2)), then the vertical side up to the
    deck at 1.6 d. Fresh water (the tank) by default.
    """
    key = str(model).strip().upper()
    if key not in WIGLEY_MODELS:
        raise InputError(f"wigley:{model}: unknown Wigley model (use I, II, III or IV)")
    if n_stations < 3 or n_points < 3:
        raise InputError(f"wigley:{model}: need at least 3 stations and 3 points per station")
    p = WIGLEY_MODELS[key]
    L, B, d, alpha = p["L"], p["B"], p["d"], p["alpha"]
    deck = 1.6 * d
    zeta = -np.cos(0.5 * np.pi * np.linspace(0.0, 1.0, n_points))  # -1 (keel) .. 0 (waterline)
    zeta[-1] = 0.0
    stations = []
    for i, x in enumerate(np.linspace(0.0, L, n_stations)):
        xi = 2.0 * x / L - 1.0
        y = 0.5 * B * wigley_eta(xi, zeta, alpha)
        z = d * (1.0 + zeta)
        y = np.concatenate([y, [y[-1]]])
        z = np.concatenate([z, [deck]])
        if np.max(y) == 0.0:  # stem / stern line: a degenerate contour on the centre line
            y, z = np.zeros(2), np.array([0.0, deck])
        stations.append(StationContour(float(x), y, z, f"station {i}"))
    return Hull(
        name=f"Wigley {key}", lpp=L, design_draught=d, stations=stations, rho=rho,
        source=WIGLEY_SOURCE + f"; model {key}: alpha={alpha:g}, L={L:g} m, B={B:g} m, d={d:g} m",
        origin=f"wigley:{key}",
    )


#: smallest ratio of a barge's beam, draught or depth to its length (and of L to each of them)
BARGE_PROPORTION = 1e-6


def barge_hull(L: float, B: float, T: float, D: float | None = None, n_stations: int = 11,  # noqa: N803
               rho: float = RHO_SEA_WATER) -> Hull:
    """Rectangular barge of length L, beam B, design draught T and depth D (default 2 T) [m].

    The AP and FP are at the ends (Lpp = L); both ends are vertical transoms.
    """
    spec = f"barge:L={L:g},B={B:g},T={T:g}" + ("" if D is None else f",D={D:g}")
    d_name = "D (default 2 T)" if D is None else "D"
    D = 2.0 * T if D is None else D
    for name, value in (("L", L), ("B", B), ("T", T), ("D", D)):
        if not (np.isfinite(value) and value > 0):
            raise InputError(f"{shown(spec)}: {name} must be a positive number, got {value:g}")
    if D <= T:
        raise InputError(f"{shown(spec)}: depth D = {D:g} m must exceed the draught T = {T:g} m")
    for name, value in (("B", B), ("T", T), (d_name, D)):
        # beyond, the sections are degenerate at the geometry's own tolerances (a B of 1e-300 m was
        # refused later as a "zero area" of station 0, naming nothing of the generator)
        if not BARGE_PROPORTION <= value / L <= 1.0 / BARGE_PROPORTION:
            raise InputError(f"{shown(spec)}: {name} = {value:g} m is out of proportion with L = {L:g} m "
                             f"(need {BARGE_PROPORTION:g} L <= {name[0]} <= {1.0 / BARGE_PROPORTION:g} L)")
    y = np.array([0.0, 0.5 * B, 0.5 * B])
    z = np.array([0.0, 0.0, D])
    stations = [StationContour(float(x), y, z, f"station {i}")
                for i, x in enumerate(np.linspace(0.0, L, n_stations))]
    return Hull(name=f"barge {L:g} x {B:g} x {T:g} m", lpp=L, design_draught=T, stations=stations,
                rho=rho, source=f"rectangular barge generator ({spec})", origin=spec)


_KV = re.compile(r"^\s*([A-Za-z_]+)\s*=\s*([^=]+?)\s*$")


def parse_generator(spec: str, rho: float | None = None) -> Hull:
    """Hull from a generator string: ``wigley:I`` .. ``wigley:IV`` or ``barge:L=..,B=..,T=..[,D=..]``.

    Optional ``n=`` (stations) is accepted by both, e.g. ``wigley:III,n=61``.
    """
    kind, _, rest = spec.partition(":")
    kind = kind.strip().lower()
    parts = [p for p in rest.split(",") if p.strip()]
    if kind == "wigley":
        if not parts:
            raise InputError(f"{shown(spec)}: give the Wigley model, e.g. wigley:III")
        model, options = parts[0].strip(), _parse_options(spec, parts[1:], {"n"})
        kwargs = {"n_stations": int(options["n"])} if "n" in options else {}
        if rho is not None:
            kwargs["rho"] = rho
        return wigley_hull(model, **kwargs)
    if kind == "barge":
        options = _parse_options(spec, parts, {"L", "B", "T", "D", "n"})
        for key in ("L", "B", "T"):
            if key not in options:
                raise InputError(f"{shown(spec)}: barge needs L=, B= and T= (missing {key})")
        kwargs = {"n_stations": int(options["n"])} if "n" in options else {}
        if rho is not None:
            kwargs["rho"] = rho
        return barge_hull(options["L"], options["B"], options["T"], options.get("D"), **kwargs)
    raise InputError(f"{shown(spec)}: unknown hull generator '{kind}' (use wigley:I..IV or "
                     "barge:L=..,B=..,T=..)")


def _parse_options(spec: str, parts: list[str], allowed: set[str]) -> dict[str, float]:
    out: dict[str, float] = {}
    for part in parts:
        m = _KV.match(part)
        if not m:
            raise InputError(f"{shown(spec)}: cannot read '{part.strip()}' (expected key=value)")
        key, value = m.group(1), m.group(2)
        if key not in allowed:
            raise InputError(f"{shown(spec)}: unknown parameter '{key}' (allowed: "
                             f"{', '.join(sorted(allowed))})")
        try:
            out[key] = float(value)
        except ValueError:
            raise InputError(f"{shown(spec)}: parameter {key} = '{value}' is not a number") from None
        if key == "n" and (out[key] < 3 or out[key] != int(out[key])):
            raise InputError(f"{shown(spec)}: n must be an integer >= 3")
    return out
