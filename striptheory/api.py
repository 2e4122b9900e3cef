"""Public strip-theory API: RAOs of a hull in regular waves, and encounter-frequency radiation data.

Three lines::

    hull = load_hull("hulls/series60_cb060")
    ds = compute_rao(hull, hull.default_loading, omega=np.linspace(0.3, 2.0, 40),
                     wave_direction=np.radians([180]), forward_speed=[0.0])
    write_netcdf(ds, "out.nc")

Angles are radians here (the CLI takes degrees). Frames: hull input frame for the loading (x from AP,
z from baseline); results about the reference point in the hydrodynamic frame (z from the waterline),
by default the centre of gravity.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import xarray as xr

from striptheory import __version__
from striptheory.conventions import (
    GRAVITY,
    MAX_DISPLACEMENT_FROUDE,
    NU_SEA_WATER,
    REFERENCE_DATUMS,
    convention_attributes,
)
from striptheory.dataset import build_dataset, safe_attributes
from striptheory.errors import InputError
from striptheory.loading import (
    Loading,
    RollDampingOptions,
    check_cog_inside,
    default_loading_of,
    roll_damping_options,
)
from striptheory.motions import equivalent_quadratic_damping, solve_rao, solve_rao_with_roll_damping
from striptheory.sections.base import SectionContour, SectionHydrodynamics
from striptheory.strip.assembly import StripCoefficients, strip_coefficients
from striptheory.strip.model import StripModel
from striptheory.strip.radiation import (
    infinite_frequency_added_mass,
    infinite_frequency_damping,
    radiation_impedance,
    radiation_moments,
    surge_added_mass,
)
from striptheory.strip.restoring import (
    hydrostatic_stiffness,
    inertia_matrix,
    rigid_transform,
    section_hydrostatics,
)
from striptheory.strip.surge import SURGE_DAMPING, surge_radiation

SectionSolver = Callable[[list, np.ndarray, float, float], list]
ANGLE_TOLERANCE = 1e-9


# --------------------------------------------------------------------------------------------- inputs
def _as_hull(hull):
    if isinstance(hull, str) or hasattr(hull, "__fspath__"):
        from striptheory.hull import load_hull
        return load_hull(hull)
    return hull


def check_frequencies(omega, name: str = "omega") -> np.ndarray:
    """Finite, positive, distinct frequencies [rad/s] as a 1-D array sorted ascending, else InputError.

    Unsorted input is accepted and sorted, so every result computed on it (and interpolation in it,
    e.g. ``numpy.interp`` in the simulation) sees increasing omega.
    """
    from striptheory.validators import as_float_array

    w = as_float_array(omega, name)
    if w.ndim != 1 or w.size == 0 or not np.all(np.isfinite(w)):
        raise InputError(f"{name}: need a 1-D list of finite frequencies [rad/s]")
    if np.any(w <= 0):
        raise InputError(f"{name}: frequencies must be positive [rad/s], got min {w.min():g}")
    if np.unique(w).size != w.size:
        raise InputError(f"{name}: frequencies must be distinct")
    if w.min() < OMEGA_RANGE[0] or w.max() > OMEGA_RANGE[1]:
        raise InputError(f"{name}: frequencies must lie in [{OMEGA_RANGE[0]:g}, {OMEGA_RANGE[1]:g}] rad/s "
                         f"(water waves), got {w.min():g} to {w.max():g}")
    return np.sort(w)


#: wave frequencies accepted [rad/s]: beyond them the wave numbers under- or overflow
OMEGA_RANGE = (1e-4, 1e3)

#: largest |encounter frequency| accepted by compute_rao [rad/s] (the 2-D grid reaches it)
ENCOUNTER_MAX = 1e4

#: gravity accepted by compute_rao [m/s^2] (model-scale and non-dimensional values included)
G_RANGE = (1e-2, 1e3)


def _given_order(omega_in, omega_sorted: np.ndarray) -> np.ndarray | None:
    """Index that puts a result computed on ascending ``omega_sorted`` back into the caller's order
    (None when the caller's order is already ascending)."""
    w = np.atleast_1d(np.asarray(omega_in, dtype=float))
    if w.shape == omega_sorted.shape and np.array_equal(w, omega_sorted):
        return None
    return np.searchsorted(omega_sorted, w)


def check_wave_directions(beta) -> np.ndarray:
    """Wave directions in radians; values beyond 2 pi are taken for degrees given by mistake."""
    from striptheory.validators import as_float_array

    b = as_float_array(beta, "wave_direction")
    if b.ndim != 1 or b.size == 0 or not np.all(np.isfinite(b)):
        raise InputError("wave_direction: need a 1-D list of finite angles [rad]")
    if np.any(np.abs(b) > 2 * np.pi + ANGLE_TOLERANCE):
        raise InputError(
            f"wave_direction: {b[np.argmax(np.abs(b))]:g} is beyond 2 pi; the API takes radians "
            "(degrees given? use numpy.radians)")
    return b


#: mass = "displacement" with |LCG - LCB| above this fraction of Lpp solves the trimmed equilibrium
LCG_TOLERANCE = 1e-4


def check_speeds(speed) -> np.ndarray:
    """Forward speeds [m/s], finite and >= 0."""
    from striptheory.validators import as_float_array

    u = as_float_array(speed, "forward_speed")
    if u.ndim != 1 or u.size == 0 or not np.all(np.isfinite(u)):
        raise InputError("forward_speed: need a 1-D list of finite speeds [m/s]")
    if np.any(u < 0):
        raise InputError(f"forward_speed: speeds must be >= 0 m/s (waves from behind: wave_direction), "
                         f"got {u.min():g}")
    return u


def _as_loading(hull, loading) -> tuple[Loading, RollDampingOptions | None]:
    # errors name where the loading comes from: the hull's file (its default [loading]) or the hull
    where = getattr(hull, "name", "hull")
    if loading is None:
        loading = default_loading_of(hull)
        where = getattr(hull, "origin", None) or where
    if isinstance(loading, Loading):
        return loading, None
    if isinstance(loading, dict):
        data = dict(loading)
        roll = data.pop("roll_damping", None)
        src = f"{where}: [loading]"
        return Loading.from_dict(data, source=src), (roll_damping_options(roll) if roll else None)
    raise InputError(f"loading must be a Loading or a dict, got {type(loading).__name__}")


def default_omega(lpp: float, g: float = GRAVITY, n: int = 50) -> np.ndarray:
    """Default wave frequencies: evenly spaced in omega, wavelength/Lpp from 5 (the long-wave limit is
    visible) down to 0.25 (short waves, motions small)."""
    w_long, w_short = (np.sqrt(2 * np.pi * g / (lpp * r)) for r in (5.0, 0.25))
    return np.linspace(w_long, w_short, n)


# ------------------------------------------------------------------------------------ strip model
@dataclass(frozen=True)
class Condition:
    """Resolved floating condition.

    draught [m, midship] and trim [m, + by the stern] as in :class:`striptheory.hull.Hull`; mass [kg];
    cog and reference_point in the hydro frame (x from AP, y, z from the waterline at the CG's x).
    """

    draught: float
    trim: float
    mass: float
    cog: np.ndarray
    inertia: np.ndarray
    reference_point: np.ndarray
    loading: Loading


def _sections(hull, draught: float, trim: float = 0.0):
    secs = hull.underwater_sections(draught=draught, trim=trim)
    if len(secs) < 2:
        raise InputError(
            f"{getattr(hull, 'name', 'hull')}: fewer than 2 underwater sections at T = {draught:g} m")
    x = np.array([s[0] for s in secs], dtype=float)
    return x, [s[1] for s in secs]


def resolve_condition(hull, loading: Loading, draught: float | None = None,
                      reference_point=None, reference_datum: str = "waterline",
                      trim: float | None = None) -> Condition:
    """Draught and trim (given, from the loading, free-floating equilibrium for the mass, else the design
    draught), mass, CG and reference point in the hydro frame; checks that the CG is inside the hull.

    ``mass = "displacement"`` is the design displacement: with an LCG off the design LCB (by more than
    :data:`LCG_TOLERANCE` Lpp) the trimmed equilibrium is solved. A numeric mass at a given draught
    that is not in equilibrium there is warned. A given ``trim`` [m, + by the stern] is used with the
    given (or the loading's, else the design) draught instead of any equilibrium.
    """
    t = draught if draught is not None else loading.draught
    if trim is not None:
        if not math.isfinite(trim):
            raise InputError(f"trim must be a finite number [m], got {trim!r}")
        if t is None:
            t = float(hull.design_draught)
    given_trim = trim
    trim = 0.0 if trim is None else float(trim)
    if t is None and loading.mass is None and callable(getattr(hull, "equilibrium", None)):
        # mass = "displacement": the design displacement; an LCG off the design LCB trims the ship
        design = _volume_hydrostatics(hull, float(hull.design_draught), 0.0)
        lcb = float(getattr(design, "lcb", loading.cog[0]))
        if abs(float(loading.cog[0]) - lcb) > LCG_TOLERANCE * hull.lpp:
            loading = loading.with_mass(float(design.displacement))
    if t is None and loading.mass is not None:
        t, trim = hull.equilibrium(loading.mass, float(loading.cog[0]), vcg=float(loading.cog[2]))
    elif t is not None and loading.mass is not None and callable(getattr(hull, "hydrostatics", None)):
        hs = _volume_hydrostatics(hull, float(t), trim)
        lcb = float(getattr(hs, "lcb", loading.cog[0]))
        off_mass = abs(loading.mass / hs.displacement - 1.0)
        off_lcg = abs(float(loading.cog[0]) - lcb) / hull.lpp
        if off_mass > 0.01 or off_lcg > 0.005:
            warnings.warn(f"{getattr(hull, 'name', 'hull')}: the loading is not in equilibrium at the given "
                          f"draught {float(t):g} m (mass {loading.mass:.5g} kg against {hs.displacement:.5g} "
                          f"kg displaced; LCG {float(loading.cog[0]):.4g} m against LCB {lcb:.4g} m); the "
                          "motions are computed at that draught, "
                          + ("even keel" if given_trim is None else f"trim {trim:g} m"), stacklevel=2)
    if t is None:
        t = float(hull.design_draught)
    if not (math.isfinite(t) and t > 0):
        raise InputError(f"draught must be positive, got {t!r}")
    t, trim = float(t), float(trim)
    if loading.mass is None:
        loading = loading.with_mass(float(_volume_hydrostatics(hull, t, trim).displacement))
    x_ext = hull.x_extent(t, trim) if callable(getattr(hull, "x_extent", None)) else \
        tuple(getattr(hull, "x_extent", (-np.inf, np.inf)))
    _, contours = _sections(hull, t, trim)
    depth = getattr(hull, "depth", None)
    check_cog_inside(loading, x_ext, max(c.half_breadth for c in contours), depth)
    z_wl = float(hull.waterline_z(loading.cog[0], t, trim)) if hasattr(hull, "waterline_z") else t
    cog = loading.cog - np.array([0.0, 0.0, z_wl])
    if not cog[2] > -t:  # the roll damping's bound, in its own arithmetic (a cog z of round-off size)
        raise InputError(f"{loading.source}: cog[2] = {float(loading.cog[2]):g} m puts G {-cog[2]:g} m "
                         f"below the waterline, not above the keel at draught {t:g} m (cog z is up from the "
                         "baseline)")
    if reference_datum not in REFERENCE_DATUMS:
        raise InputError(f"reference_datum must be one of {REFERENCE_DATUMS} (the datum of the reference "
                         f"point's z), got {reference_datum!r}")
    ref = cog.copy() if reference_point is None else np.array(reference_point, dtype=float)
    if ref.shape != (3,) or not np.all(np.isfinite(ref)):
        raise InputError(f"reference_point must be 3 finite numbers (x from AP, y, z from the "
                         f"{reference_datum}) [m]")
    from striptheory.validators import MAX_COORDINATE

    if np.max(np.abs(ref)) > MAX_COORDINATE:
        raise InputError(f"reference_point {ref.tolist()}: a coordinate beyond {MAX_COORDINATE:g} m (give "
                         "metres)")
    if reference_point is not None and reference_datum == "baseline":
        ref[2] -= z_wl  # to the hydro frame, as the cog
    return Condition(draught=t, trim=trim, mass=float(loading.mass), cog=cog, inertia=loading.inertia,
                     reference_point=ref, loading=loading)


def _volume_hydrostatics(hull, draught: float, trim: float):
    """``hull.hydrostatics(draught, trim)`` without the wetted surface (its slowest part, which no
    quantity of a rao run reads; the equilibrium iteration makes the same call, memoized) where the
    hull offers that option (:class:`striptheory.hull.Hull`); a hull-like object's own otherwise."""
    from striptheory.hull import Hull

    if isinstance(hull, Hull):
        return hull.hydrostatics(draught, trim, wetted_surface=False)
    return hull.hydrostatics(draught, trim)


def default_section_solver(method: str, water_depth: float = math.inf) -> SectionSolver:
    """The package's 2-D solver (:func:`striptheory.sections.solve.solve_sections`) for ``method``.

    A finite ``water_depth`` [m] solves the sections with the finite-depth Green function (Frank
    close-fit, :mod:`striptheory.sections.frank_depth`); ``method="lewis"`` then solves each section's
    *Lewis form* (same breadth, draught and area) by that finite-depth close-fit (the multipole
    expansion of the Lewis method is a deep-water one), with a warning saying so. The deep-water
    solver takes an optional ``setups`` dict (Frank: :func:`striptheory.sections.frank.solve_frank`;
    ``solver.reuses_setups``, used by :mod:`striptheory.strip.section_grid`)."""
    if method not in ("frank", "lewis"):
        raise InputError(f"method must be 'frank' or 'lewis', got {method!r}")
    if math.isfinite(water_depth):
        return _finite_depth_solver(method, float(water_depth))

    def solver(contours, omega, rho, g, setups=None):
        from striptheory.sections.solve import solve_sections

        # vanishing end sections (fewer than 3 points or ~zero area) cannot be panelled: zero data
        a_max = max(c.area for c in contours)
        ok = [c.y.size >= 3 and c.area > 1e-6 * a_max for c in contours]
        extra = {"setups": setups} if setups is not None and method == "frank" else {}
        solved = iter(solve_sections([c for c, k in zip(contours, ok, strict=True) if k], omega,
                                     method=method, rho=rho, g=g, **extra))
        return [next(solved) if k else _null_section(omega, rho, g, method) for k in ok]
    # Frank keeps a section's frequency-independent work in ``setups`` for the spline grid's refinement
    solver.reuses_setups = method == "frank"
    return solver


def _finite_depth_solver(method: str, water_depth: float) -> SectionSolver:
    """Section solver in water of depth ``water_depth``: Frank close-fit with the finite-depth Green
    function, on the section itself (``frank``) or on its Lewis form (``lewis``)."""

    def solver(contours, omega, rho, g):
        from striptheory.sections.solve import solve_sections

        a_max = max(c.area for c in contours)
        ok = [c.y.size >= 3 and c.area > 1e-6 * a_max for c in contours]
        todo = [c for c, k in zip(contours, ok, strict=True) if k]
        if method == "lewis":
            from striptheory.sections.lewis import lewis_contour, lewis_parameters

            warnings.warn(f"method lewis in water of depth {water_depth:g} m: the Lewis forms of the "
                          "sections are solved by Frank close-fit with the finite-depth Green function "
                          "(docs/finite_depth.md)", stacklevel=4)
            forms = []
            for c in todo:
                p = lewis_parameters(c)
                forms.append(lewis_contour(p["b_used"], p["T_used"], p["sigma_used"], n=41, name=c.name))
            todo = forms
        solved = iter(solve_sections(todo, omega, method="frank", rho=rho, g=g, water_depth=water_depth))
        out = [next(solved) if k else _null_section(omega, rho, g, method) for k in ok]
        return [replace(h, method=method) if method == "lewis" and not h.info.get("null_section") else h
                for h in out]
    return solver


def _null_section(omega, rho: float, g: float, method: str) -> SectionHydrodynamics:
    """Zero coefficients for a degenerate (vanishing) end section that a 2-D method cannot panel."""
    n = np.size(omega)
    return SectionHydrodynamics(
        omega=np.asarray(omega, dtype=float), added_mass=np.zeros((n, 3, 3)), damping=np.zeros((n, 3, 3)),
        added_mass_inf=np.zeros((3, 3)), panel_y=np.zeros(1), panel_z=np.zeros(1), panel_length=np.zeros(1),
        panel_normal=np.zeros((1, 3)), potential=np.zeros((n, 3, 1), dtype=complex), method=method,
        rho=rho, g=g, info={"null_section": True})


def section_frequency_grid(omega_e_abs: np.ndarray, floor: float, n: int) -> np.ndarray:
    """2-D frequency grid from ``floor`` to max |omega_e|, uniform in sqrt(omega) (denser low down)."""
    top = max(float(np.max(omega_e_abs)), floor) * 1.0001
    if n < 2 or top <= floor:
        return np.array([floor])
    return np.linspace(np.sqrt(floor), np.sqrt(top), n) ** 2


def build_strip_model(hull, draught: float, omega_grid, *, trim: float = 0.0, method: str = "frank",
                      section_solver: SectionSolver | None = None, g: float = GRAVITY,
                      progress: bool = False, water_depth: float = math.inf) -> StripModel:
    """Cut the hull at ``draught`` (and trim) and solve every section once on ``omega_grid``
    (``water_depth`` [m]: the sections in finite depth, :func:`default_section_solver`; a
    ``section_solver`` given is used as it is)."""
    x, contours = _sections(hull, draught, trim)
    if section_solver is not None:
        solver = section_solver
    elif math.isfinite(water_depth):
        solver = default_section_solver(method, water_depth=water_depth)
    else:
        solver = default_section_solver(method)
    rho = float(getattr(hull, "rho", 1025.0))
    grid = np.asarray(omega_grid, dtype=float)
    if progress:
        from tqdm import tqdm

        from striptheory.jitcache import compiling_notice
        # the first section apart: on a cold numba cache it compiles the kernels (said so, and kept out
        # of the progress bar's estimate)
        with compiling_notice(_section_kernels(method), "the 2-D section kernels"):
            hydro = solver(contours[:1], grid, rho, g)
        for c in tqdm(contours[1:], desc=f"2-D sections ({grid.size} frequencies)", unit="section",
                      leave=False, initial=1, total=len(contours)):
            hydro += solver([c], grid, rho, g)
    else:
        hydro = solver(contours, grid, rho, g)
    transom = _has_transom(hull, contours, x, draught, trim)
    x, contours, hydro = _close_pointed_ends(hull, x, contours, hydro, draught, trim, grid, rho, g, method)
    return StripModel.from_sections(x, contours, hydro, transom=transom)


def _section_kernels(method: str) -> list:
    """The numba entry kernels a 2-D method compiles on its first call (for the compile notice)."""
    import importlib

    names = {"frank": [("frank_fast", "_assemble_block"), ("frank_fast", "_solve_block")],
             "lewis": [("multipole", "basis_potential"), ("multipole", "basis_normal")]}.get(method, [])
    kernels = []
    for mod, name in names:
        kernel = getattr(importlib.import_module(f"striptheory.sections.{mod}"), name, None)
        if kernel is not None:
            kernels.append(kernel)
    return kernels


#: an outermost section smaller than this fraction of the largest section area closes the strip sums
CLOSED_END_AREA = 1e-3


def _close_pointed_ends(hull, x, contours, hydro, draught, trim, grid, rho, g, method):
    """Add a null section (zero area, breadth and coefficients) at each end of the wetted hull that lies
    beyond the outermost section with area (a stem or stern post ending in a point or an edge).

    :meth:`Hull.underwater_sections` drops stations without wetted area, so without this the strip sums
    stop at the last section with area and miss the taper to the end (Wigley III with 41 stations: C33
    0.5 %, C55 2.2 % low); with it the trapezoidal rule closes on zero at ``Hull.x_extent``. A wetted
    transom is the end itself and gets nothing, nor does an outermost section whose area is below
    :data:`CLOSED_END_AREA` of the largest (it already closes the sums, as a stem station does).
    """
    extent = getattr(hull, "x_extent", None)
    if not callable(extent):
        return x, contours, hydro
    aft, fwd = (float(v) for v in extent(draught, trim))
    tol = 1e-9 * float(getattr(hull, "lpp", 1.0))
    x, contours, hydro = list(np.asarray(x, dtype=float)), list(contours), list(hydro)
    i_aft, i_fwd = int(np.argmin(x)), int(np.argmax(x))
    closes = CLOSED_END_AREA * max(c.area for c in contours)
    ends = []
    if aft < x[i_aft] - tol and contours[i_aft].area > closes:
        ends.append((aft, "aft end"))
    if fwd > x[i_fwd] + tol and contours[i_fwd].area > closes:
        ends.append((fwd, "forward end"))
    for xe, label in ends:
        x.append(xe)
        contours.append(SectionContour(np.zeros(2), np.zeros(2), name=label))
        hydro.append(_null_section(grid, rho, g, method))
    return np.array(x), contours, hydro


def _has_transom(hull, contours, x, draught, trim) -> bool:
    flag = getattr(hull, "has_transom", None)
    if callable(flag):
        return bool(flag(draught, trim))
    if flag is not None:
        return bool(flag)
    aft = contours[int(np.argmin(x))]
    return bool(aft.area > CLOSED_END_AREA * max(c.area for c in contours))


# ------------------------------------------------------------------------------------ roll damping
def _ikeda_function():
    try:
        from striptheory.strip.roll_damping import ikeda_roll_damping
    except ImportError:
        return None
    return ikeda_roll_damping


def roll_damping_model(hull, model: StripModel, condition: Condition, options: RollDampingOptions,
                       omega_e: np.ndarray, speeds: np.ndarray, nu: float = NU_SEA_WATER):
    """Function amplitude -> additional B44 about G, shaped like ``omega_e`` (n_u, n_b, n_w), and a note.

    Sum of the user's linear term, the equivalent-linear quadratic term and (if enabled and available)
    Ikeda's viscous components (:func:`striptheory.strip.roll_damping.ikeda_roll_damping`) at
    ``max(|omega_e|, floor)``.
    """
    ikeda = _ikeda_function() if options.ikeda else None
    parts = ["ikeda"] if ikeda is not None else (["ikeda unavailable"] if options.ikeda else [])
    if options.linear > 0:
        parts.append(f"linear {options.linear:.4g} N m s/rad")
    if options.quadratic > 0:
        parts.append(f"quadratic {options.quadratic:.4g} N m s^2/rad^2")
    note = " + ".join(parts) if parts else "off"
    w = np.maximum(np.abs(omega_e), model.omega[0])
    kw = None
    if ikeda is not None:
        from striptheory.strip.roll_damping import bilge_keels_from_dict, ikeda_hull
        x, contours = _sections(hull, condition.draught, condition.trim)
        try:
            hs = _volume_hydrostatics(hull, condition.draught, condition.trim)
            cb, cm = float(hs.cb), float(hs.cm)
        except AttributeError:
            cb = float(np.trapezoid([c.area for c in contours], x) / (
                hull.lpp * np.max(model.breadth) * condition.draught))
            cm = float(max(c.area for c in contours) / (np.max(model.breadth) * condition.draught))
        bk = options.bilge_keels
        if bk is not None:
            bk = bilge_keels_from_dict(bk, source="roll_damping.bilge_keels")
        sections = list(zip(x, contours, strict=True))
        kw = dict(sections=sections, zg=float(condition.cog[2]),
                  lpp=float(hull.lpp), beam=float(np.max(model.breadth)), draught=condition.draught,
                  block_coefficient=min(cb, 1.0), midship_coefficient=min(cm, 1.0), rho=model.rho, nu=nu,
                  bilge_keels=bk)
        # speed-independent: once for all speeds, and once per hull, condition and zg (Hull._memoized;
        # an IkedaHull is immutable: tuples, frozen dataclasses, a read-only array)
        key = ("ikeda_hull", float(condition.draught), float(condition.trim), kw["zg"])
        kw["hull_part"] = _hull_memo(hull, key, lambda: ikeda_hull(sections, kw["zg"]))

    table = None
    if kw is not None:
        # Ikeda's components tabulated once per speed on an amplitude grid (they are smooth, mostly
        # linear in the amplitude), then interpolated linearly during the iteration.
        amps = np.geomspace(1e-4, 1.0, 41)
        table = np.empty(w.shape + amps.shape)
        for iu, u in enumerate(speeds):  # each distinct frequency once (at U = 0 all headings coincide)
            uniq, inverse = np.unique(w[iu], return_inverse=True)
            comp = ikeda(omega=uniq[:, None], roll_amplitude=amps, forward_speed=float(u), **kw)
            table[iu] = np.asarray(comp.total, dtype=float)[inverse.ravel()].reshape(w[iu].shape + amps.shape)

    def b44(amp: np.ndarray) -> np.ndarray:
        amp = np.broadcast_to(np.asarray(amp, dtype=float), w.shape)
        out = options.linear + equivalent_quadratic_damping(w, amp, options.quadratic)
        if table is not None:
            a = np.clip(amp, amps[0], amps[-1])
            j = np.clip(np.searchsorted(amps, a) - 1, 0, amps.size - 2)
            t = (a - amps[j]) / (amps[j + 1] - amps[j])
            lo = np.take_along_axis(table, j[..., None], axis=-1)[..., 0]
            hi = np.take_along_axis(table, j[..., None] + 1, axis=-1)[..., 0]
            out = out + (1.0 - t) * lo + t * hi
        return np.broadcast_to(out, w.shape).astype(float)
    return b44, note


#: default linearisation of the amplitude-dependent roll damping: a roll amplitude [rad] (10 deg, the
#: amplitude of the Ikeda regression check in docs/roll_damping.md), hull-independent, unlike a wave
#: amplitude in metres
DEFAULT_ROLL_AMPLITUDE = math.radians(10.0)
#: above this linearisation roll amplitude [rad] Ikeda's empirical components (fitted to model tests
#: of moderate roll) are extrapolated and a warning is given (our stated limit, docs/roll_damping.md)
IKEDA_MAX_ROLL_AMPLITUDE = math.radians(20.0)


def _check_linearisation(rao, w_solve, phi_lin, options: RollDampingOptions, hull) -> str:
    """The linearisation point as a sentence for the attributes and the summary; a warning when its roll
    amplitude is beyond :data:`IKEDA_MAX_ROLL_AMPLITUDE`."""
    name = getattr(hull, "name", "hull")
    if phi_lin is not None:
        text = f"roll amplitude {math.degrees(phi_lin):.3g} deg"
        if options.roll_amplitude is None:
            text += " (default)"
        top = float(phi_lin)
        where = ""
    else:
        amp = np.abs(rao[..., 3]) * options.wave_amplitude
        i = np.unravel_index(int(np.argmax(amp)), amp.shape)
        top = float(amp[i])
        text = (f"wave amplitude {options.wave_amplitude:.3g} m (roll amplitude up to "
                f"{math.degrees(top):.3g} deg)")
        where = (f" (wave amplitude {options.wave_amplitude:g} m, at omega_e "
                 f"{abs(float(w_solve[i])):.3g} rad/s)")
    if top > IKEDA_MAX_ROLL_AMPLITUDE:
        warnings.warn(f"{name}: the roll damping is linearised at a roll amplitude of "
                      f"{math.degrees(top):.3g} deg{where}, beyond the "
                      f"{math.degrees(IKEDA_MAX_ROLL_AMPLITUDE):.0f} deg up to which "
                      "Ikeda's empirical method is used here; give a smaller wave or roll amplitude "
                      "(--wave-amplitude / --roll-amplitude)", stacklevel=3)
    return text


# ------------------------------------------------------------------------------------ main API
def compute_rao(hull, loading=None, omega=None, wave_direction=None, forward_speed=0.0, *,
                method: str = "frank", speed_terms: str = "stf", theory: str = "strip",
                roll_damping: RollDampingOptions | dict | None = None, reference_point=None,
                reference_datum: str = "waterline", draught: float | None = None,
                trim: float | None = None, n_section_frequencies: int = 80,
                n_section_solves: int | None = None, omega_floor: float | None = None,
                section_solver: SectionSolver | None = None,
                progress: bool = False, g: float = GRAVITY, surge_damping: str = "haskind",
                surge_zero_frequency: str = "panel", water_depth: float = np.inf) -> xr.Dataset:
    """Strip-theory RAOs of all six modes for every (forward speed, wave direction, wave frequency).

    Parameters
    ----------
    hull : a Hull (``striptheory.hull.load_hull``) or a hull spec/path.
    loading : Loading, a [loading] dict (as ``hull.default_loading``) or None for the hull's default.
    omega : wave frequencies [rad/s] (default: 50, evenly spaced, wavelength/Lpp from 5 to 0.25); the
        result keeps the order given (computed on the ascending set).
    wave_direction : beta [rad], pi = head seas (default pi). |beta| > 2 pi -> InputError (degrees?).
    forward_speed : U [m/s] >= 0.
    method : 2-D method, "frank" or "lewis". speed_terms : "stf" or "gb".
    theory : "strip" (Salvesen-Tuck-Faltinsen) or "unified" (zero speed, deep water: Newman's unified
        slender-body theory for the heave and pitch radiation and the vertical diffraction force, the
        other modes strip theory; :mod:`striptheory.strip.unified`, docs/unified_theory.md). Attribute
        ``theory``.
    roll_damping : additional roll damping options (Ikeda, linear, quadratic; linearised at a roll
        amplitude, default :data:`DEFAULT_ROLL_AMPLITUDE` = 10 deg, or for a wave amplitude); see
        :class:`striptheory.loading.RollDampingOptions`. Attribute ``roll_damping_linearisation``.
    reference_point : point [m] the motions and forces refer to, x from the AP, y; z from the calm
        waterline (``reference_datum="waterline"``, the frame of the dataset's attributes ``cog`` and
        ``reference_point``) or from the baseline (``"baseline"``, the datum of the hull input and of
        the loading's ``cog``); default the CG. See :mod:`striptheory.conventions` (frames).
    draught : mean draught [m]; default from the loading, else equilibrium for the mass, else design.
    trim : trim [m, + by the stern] imposed at ``draught`` (default: even keel, or the equilibrium's).
    n_section_frequencies : size of the 2-D frequency grid when some U > 0.
    n_section_solves : 2-D solves per section on the section grid (the encounter-frequency grid when
        some U > 0, else the wave frequencies; odd; default
        :data:`striptheory.strip.section_grid.N_SECTION_SOLVES` = 21 for the package's solvers, off for a
        given ``section_solver``; 0: solve every grid frequency): the rest by a cubic spline in
        sqrt(omega), checked a posteriori to 5e-3 of each curve's peak per section, else that section's
        node spacing is halved, and at last its full grid solved (:mod:`striptheory.strip.section_grid`;
        attributes ``section_omega_solved``, ``section_spline_error``).
    omega_floor : lowest |omega_e| for the 2-D data [rad/s] (default 0.05 sqrt(2 g / B), at most min omega).
    section_solver : ``f(contours, omega, rho, g) -> list[SectionHydrodynamics]`` (default: the package's).
    progress : show a tqdm progress bar.
    surge_damping : "haskind" (B11 from the surge exciting force by Newman's 3-D Haskind relation and
        A11(omega) from it by Kramers-Kronig, anchored at A11(0); zero-speed values at the encounter
        frequency, see docs/strip_theory.md) or "none" (B11 = 0, A11 = A11(0)).
    surge_zero_frequency : where A11(0) comes from: "panel" (3-D Rankine panel solve of the double body,
        rigid free surface, ``striptheory.bem3d``, docs/bem3d.md; ~0.15 s) or "lamb" (Lamb's prolate
        spheroid of the same length and volume). Recorded in the attribute ``surge_added_mass_method``.
    water_depth : h [m] (default inf, deep water); must exceed the deepest draught. Finite: the
        finite-depth incident wave (wave number, encounter frequency, Froude-Krylov, diffraction forcing;
        :mod:`striptheory.finite_depth`) and the sections solved with the finite-depth Green function
        (:mod:`striptheory.sections.frank_depth`; ``lewis``: its Lewis forms by that solver, warned;
        a ``section_solver`` given is used as it is, warned; docs/finite_depth.md).

    Returns
    -------
    xarray.Dataset as in docs/dataset.md.
    """
    from striptheory.validators import as_count, as_float_array

    n_section_frequencies = as_count(n_section_frequencies, "n_section_frequencies", maximum=10_000)
    g = float(as_float_array(g, "g", positive=True, ndim=0))
    if not G_RANGE[0] <= g <= G_RANGE[1]:  # beyond it the surge damping grid under- or overflows
        raise InputError(f"g: must lie in [{G_RANGE[0]:g}, {G_RANGE[1]:g}] m/s^2, got {g:g}")
    if omega_floor is not None:
        omega_floor = float(as_float_array(omega_floor, "omega_floor", positive=True, ndim=0))
    if draught is not None:
        draught = float(as_float_array(draught, "draught", positive=True, ndim=0))
    hull = _as_hull(hull)
    loading, roll_from_loading = _as_loading(hull, loading)
    if roll_damping is None:
        roll_damping = roll_from_loading or RollDampingOptions()
    elif isinstance(roll_damping, dict):
        roll_damping = roll_damping_options(roll_damping)
    lpp = float(hull.lpp)
    if omega is None:
        omega = default_omega(lpp, g)
    omega_in, omega = omega, check_frequencies(omega)
    betas = check_wave_directions(np.pi if wave_direction is None else wave_direction)
    speeds = check_speeds(forward_speed)
    from striptheory.validators import check_allocation

    check_allocation((speeds.size, betas.size, omega.size, 6 * 6 * 8),
                     f"compute_rao: {speeds.size} speeds x {betas.size} headings x {omega.size} frequencies")
    froude = float(np.max(speeds)) / np.sqrt(g * lpp)
    if froude > MAX_DISPLACEMENT_FROUDE:
        warnings.warn(f"{getattr(hull, 'name', 'hull')}: Froude number {froude:.2g} (U = "
                      f"{np.max(speeds):g} m/s, Lpp {lpp:g} m) is beyond displacement speeds; strip theory "
                      "(and its speed terms) is not meant for it (units? speeds are in m/s)", stacklevel=2)
    if speed_terms not in ("stf", "gb"):
        raise InputError(f"speed_terms must be 'stf' or 'gb', got {speed_terms!r}")
    if theory not in THEORIES:
        raise InputError(f"theory must be one of {THEORIES}, got {theory!r}")
    if method not in ("frank", "lewis") and section_solver is None:
        raise InputError(f"method must be 'frank' or 'lewis', got {method!r}")
    if surge_damping not in SURGE_DAMPING:
        raise InputError(f"surge_damping must be one of {SURGE_DAMPING}, got {surge_damping!r}")
    if surge_zero_frequency not in SURGE_ZERO_FREQUENCY:
        raise InputError(f"surge_zero_frequency must be one of {SURGE_ZERO_FREQUENCY}, "
                         f"got {surge_zero_frequency!r}")
    if int(n_section_frequencies) < 2:
        raise InputError(f"n_section_frequencies must be >= 2, got {n_section_frequencies!r}")
    cond = resolve_condition(hull, loading, draught, reference_point, reference_datum, trim=trim)
    from striptheory.finite_depth import check_water_depth
    water_depth = check_water_depth(water_depth, cond.draught + 0.5 * abs(cond.trim))
    if theory == "unified":
        from striptheory.strip.unified import check_zero_speed
        check_zero_speed(speeds)
        if math.isfinite(water_depth):
            raise InputError("theory='unified' is implemented in deep water only; use theory='strip'")
    if math.isfinite(water_depth) and section_solver is not None:
        warnings.warn(f"water_depth {water_depth:g} m: the section_solver given is used as it is (the "
                      "finite depth enters its potentials only if it takes it into account)", stacklevel=2)

    from striptheory.waves import finite_depth_wave_number
    k = np.asarray(finite_depth_wave_number(omega, water_depth, g), dtype=float)
    w_e = omega[None, None, :] - k[None, None, :] * speeds[:, None, None] * np.cos(betas)[None, :, None]
    top = float(np.max(np.abs(w_e)))
    if not top <= ENCOUNTER_MAX:  # the 2-D grid spans |omega_e|: beyond, the wave numbers overflow
        raise InputError(f"forward_speed: speeds up to {float(np.max(speeds)):g} m/s give encounter "
                         f"frequencies up to {top:.3g} rad/s at omega up to {float(omega.max()):g} rad/s, "
                         f"beyond {ENCOUNTER_MAX:g} rad/s (units? speeds are in m/s)")
    _, contours = _sections(hull, cond.draught, cond.trim)
    b_max = 2.0 * max(c.half_breadth for c in contours)
    floor = omega_floor if omega_floor is not None else min(0.05 * np.sqrt(2 * g / b_max), float(omega.min()))
    if np.all(speeds == 0.0):
        grid = np.unique(np.concatenate([omega, [floor]] if floor < omega.min() else [omega]))
    else:
        grid = section_frequency_grid(np.abs(w_e), floor, n_section_frequencies)
        _warn_encounter_floor(w_e, floor, omega, betas, speeds)
    n_solves = n_section_solves
    if n_solves is None:
        from striptheory.strip.section_grid import N_SECTION_SOLVES
        n_solves = N_SECTION_SOLVES if section_solver is None else 0
    n_solves = as_count(n_solves, "n_section_solves", minimum=0, maximum=10_000)
    spline_record: dict = {}
    solver = section_solver
    if n_solves:
        from striptheory.strip.section_grid import spline_section_solver
        solver = spline_section_solver(section_solver or default_section_solver(method, water_depth),
                                       n_solves,
                                       record=spline_record)
    model = build_strip_model(hull, cond.draught, grid, trim=cond.trim, method=method,
                              section_solver=solver, g=g, progress=progress, water_depth=water_depth)

    hs = section_hydrostatics(model)
    # (the 3-D double body behind surge_zero_frequency="panel" is numpy: nothing to compile)
    a11, a11_method = _surge_zero_frequency(hull, cond, hs["volume"], model.rho, surge_zero_frequency)
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=speeds.size * betas.size, desc="strip theory", unit="case", leave=False)
    try:
        coeffs = strip_coefficients(model, omega, betas, speeds, cond.reference_point, surge_added_mass=a11,
                                    surge_damping=surge_damping, speed_terms=speed_terms, omega_floor=floor,
                                    progress=bar.update if bar is not None else None,
                                    water_depth=water_depth,
                                    surge_pair=_surge_pair(hull, model, a11, surge_damping))
    finally:
        if bar is not None:
            bar.close()
    if theory == "unified":
        from striptheory.strip.unified import corrected_coefficients
        coeffs = corrected_coefficients(coeffs, model, cond.reference_point)
    _warn_negative_surge_inf(float(coeffs.added_mass_inf[0, 0]), a11, hull, a11_method)
    m_mat = inertia_matrix(cond.mass, cond.cog, cond.inertia, cond.reference_point)
    c_mat = hydrostatic_stiffness(model, cond.mass, cond.cog, cond.reference_point)
    centre = np.array([cond.cog[0], 0.0, cond.cog[2]])  # C44 about a point on the centre plane at G
    c_g = hydrostatic_stiffness(model, cond.mass, cond.cog, centre)
    gm_t = c_g[3, 3] / (cond.mass * model.g)
    if gm_t <= 0:
        warnings.warn(f"{getattr(hull, 'name', 'hull')}: GMt = {gm_t:.3g} m <= 0 (z_G = {cond.cog[2]:.3g} m "
                      "from the waterline): the loading is not stable in roll; roll RAOs and the roll "
                      "natural period are meaningless", stacklevel=2)
    # heave-pitch: stable iff C33 C55 - C35^2 > 0, i.e. C55 about the centre of flotation (any point's
    # C55 less C35^2 / C33) > 0: GMl = that / (m g), independent of the reference point
    gm_l = ((c_g[4, 4] - c_g[2, 4] * c_g[4, 2] / c_g[2, 2]) / (cond.mass * model.g) if c_g[2, 2] > 0
            else np.inf)  # (no waterplane: a hull-like object, not a Hull, which refuses it)
    if gm_l <= 0:
        warnings.warn(f"{getattr(hull, 'name', 'hull')}: GMl = {gm_l:.3g} m <= 0 (z_G = {cond.cog[2]:.3g} m "
                      "from the waterline): the loading is not stable in pitch; heave and pitch RAOs and "
                      "their natural periods are meaningless", stacklevel=2)
    force = coeffs.froude_krylov + coeffs.diffraction
    w_enc = coeffs.encounter_omega
    w_solve = np.where(w_enc < 0, -1.0, 1.0) * np.maximum(np.abs(w_enc), floor)
    b44_fn, note = roll_damping_model(hull, model, cond, roll_damping, coeffs.encounter_omega, speeds)
    if note.startswith("ikeda unavailable"):
        warnings.warn("striptheory.strip.roll_damping is not available: Ikeda roll damping skipped",
                      stacklevel=2)
    nonlinear = note.startswith("ikeda") and not note.startswith("ikeda unavailable") or \
        roll_damping.quadratic > 0.0
    phi_lin = roll_damping.roll_amplitude
    if phi_lin is None and roll_damping.wave_amplitude is None:
        phi_lin = DEFAULT_ROLL_AMPLITUDE
    if not nonlinear:
        b44 = b44_fn(np.zeros_like(w_solve))
        rao = solve_rao(w_solve, m_mat, coeffs.added_mass, coeffs.radiation_damping, c_mat, force, b44)
        linearisation = "none (no amplitude-dependent roll damping)"
    else:
        rao, b44 = solve_rao_with_roll_damping(
            w_solve, m_mat, coeffs.added_mass, coeffs.radiation_damping, c_mat, force, b44_fn,
            wave_amplitude=roll_damping.wave_amplitude or 0.0, roll_amplitude=phi_lin)
        linearisation = _check_linearisation(rao, w_solve, phi_lin, roll_damping, hull)

    attrs = {
        "title": ("strip-theory RAOs (striptheory)" if theory == "strip" else
                  "strip-theory RAOs, unified theory for heave and pitch (striptheory)"),
        "software": f"striptheory {__version__}",
        "hull_name": str(getattr(hull, "name", "hull")),
        "hull_source": str(getattr(hull, "source", getattr(hull, "path", ""))),
        "lpp": lpp, "draught": cond.draught, "trim": cond.trim, "mass": cond.mass,
        "cog": cond.cog, "cog_frame": "hydro frame: x from AP, y, z from the waterline [m]",
        "inertia_about_cog": cond.inertia.ravel(),
        "displaced_volume": hs["volume"], "centre_of_buoyancy": np.array([hs["x_b"], 0.0, hs["z_b"]]),
        "section_method": model.method, "speed_terms": speed_terms, "theory": theory,
        "n_stations": model.n_sections,
        "transom_terms": model.transom, "section_omega": model.omega,
        "section_omega_solved": spline_record.get("solved_omega", model.omega),
        "section_spline_error": float(spline_record.get("spline_error", 0.0)),
        "omega_floor": float(floor), "surge_added_mass": a11, "surge_added_mass_method": a11_method,
        "surge_damping": surge_damping,
        "surge_added_mass_inf": float(coeffs.added_mass_inf[0, 0]),
        "roll_damping_model": note, "roll_damping_linear": roll_damping.linear,
        "roll_damping_quadratic": roll_damping.quadratic,
        "roll_damping_wave_amplitude": roll_damping.wave_amplitude if phi_lin is None else None,
        "roll_damping_roll_amplitude": phi_lin if nonlinear else None,
        "roll_damping_linearisation": linearisation,
        "roll_damping_bilge_keels": roll_damping.bilge_keels,
        "loading": {k2: (v.tolist() if isinstance(v, np.ndarray) else v)
                    for k2, v in cond.loading.attributes().items()},
    }
    b44 = np.asarray(b44, dtype=float) * np.ones(w_solve.shape)
    order = _given_order(omega_in, omega)
    if order is not None:  # the frequencies in the order given (the arrays, cheaper than Dataset.isel)
        coeffs, rao, b44 = _take_frequencies(coeffs, order), rao[:, :, order], b44[:, :, order]
    return build_dataset(coeffs, rao, m_mat, c_mat, b44, rho=model.rho, g=g, attrs=attrs,
                         water_depth=water_depth)


def _take_frequencies(coeffs: StripCoefficients, order: np.ndarray) -> StripCoefficients:
    """``coeffs`` at the wave frequencies ``coeffs.omega[order]`` (the omega axis of every array)."""
    return replace(coeffs, omega=coeffs.omega[order],
                   **{name: getattr(coeffs, name)[:, :, order]
                      for name in ("encounter_omega", "omega_effective", "added_mass", "radiation_damping",
                                   "froude_krylov", "diffraction")})


SURGE_ZERO_FREQUENCY = ("panel", "lamb")
#: hydrodynamic theories of ``compute_rao(theory=...)``
THEORIES = ("strip", "unified")


def _warn_encounter_floor(w_e, floor: float, omega, betas, speeds) -> None:
    """Warn when some encounter frequencies fall below ``floor`` (following seas near omega = g / (U cos
    beta)): the radiation and diffraction there are taken at ``floor``, so the RAOs (surge above all)
    are set by omega_floor rather than by the physics."""
    low = np.abs(w_e) < floor
    if not np.any(low):
        return
    iu, ib, iw = (int(i[0]) for i in np.nonzero(low))
    warnings.warn(f"{int(low.sum())} case(s) have an encounter frequency below omega_floor = {floor:.3g} "
                  f"rad/s (first: U = {speeds[iu]:g} m/s, wave_direction {np.degrees(betas[ib]):g} deg, "
                  f"omega = {omega[iw]:.4g} rad/s, omega_e = {w_e[iu, ib, iw]:.3g} rad/s): their "
                  "hydrodynamic coefficients are taken at omega_floor, so the RAOs there (surge above all) "
                  "depend on that choice, not on the physics", stacklevel=3)


def _surge_zero_frequency(hull, cond, volume: float, rho: float, option: str) -> tuple[float, str]:
    """A11(0) [kg] anchoring the surge pair, and a description of where it comes from.

    "panel": the 3-D double-body (rigid free surface) panel solve of :mod:`striptheory.bem3d` at the
    condition's draught and trim; "lamb": Lamb's prolate spheroid of length Lpp and volume 2 V, halved.
    """
    if option == "panel":
        from striptheory.bem3d import double_body_added_mass

        def solve() -> tuple[float, int]:
            res = double_body_added_mass(hull, cond.draught, cond.trim, rho=rho, surge_only=True)
            return float(res.m11), int(res.n_panels)
        # once per hull and condition (Hull._memoized: the hull's geometry is fixed)
        key = ("double_body_m11", float(cond.draught), float(cond.trim), float(rho))
        m11, n_panels = _hull_memo(hull, key, solve)
        return m11, (f"panel: 3-D Rankine double body (rigid free surface), {n_panels} panels on the "
                     "port half, striptheory.bem3d")
    if option == "lamb":
        a11 = surge_added_mass(volume, float(hull.lpp), rho)
        return a11, "lamb: prolate spheroid of length Lpp, volume 2 V"
    raise InputError(f"surge_zero_frequency must be one of {SURGE_ZERO_FREQUENCY}, got {option!r}")


def _surge_pair(hull, model: StripModel, a11: float, option: str):
    """:func:`striptheory.strip.surge.surge_radiation` of ``model``, once per hull and content of the
    model's geometry (Hull._memoized, keyed on a hash of everything the pair reads from the model, with
    A11(0) and the option): a repeated run on the same hull and condition (other loadings' radii of
    gyration, headings, speeds or wave frequencies) does not redo the Haskind heading integrals. Its
    arrays are made read-only, as the memo's other values."""
    if option not in SURGE_DAMPING or not (np.isfinite(a11) and a11 > 0):  # surge_radiation's own error,
        return surge_radiation(model, a11, option)                         # nothing memoized

    def compute():
        pair = surge_radiation(model, a11, option)
        for v in (pair.nu, pair.damping, pair.added_mass):
            v.setflags(write=False)
        return pair
    if option == "none":
        return compute()
    return _hull_memo(hull, ("surge_pair", _model_digest(model), float(a11), option), compute)


def _hull_memo(hull, key: tuple, compute):
    """``compute()``, once per hull and ``key`` where the hull memoizes (:class:`Hull`'s ``_memoized``:
    its geometry is fixed), every time for other hull-like objects."""
    memo = getattr(hull, "_memoized", None)
    return memo(key, compute) if callable(memo) else compute()


def _model_digest(model: StripModel) -> bytes:
    """Content hash of what :func:`striptheory.strip.surge.surge_radiation` reads from the model
    (stations, weights, section areas, panels, rho, g)."""
    import hashlib

    h = hashlib.blake2b(digest_size=20)
    for a in (model.x, model.weights, model.area, model.panel_y, model.panel_z, model.panel_length,
              model.panel_normal, np.array([model.rho, model.g])):
        a = np.ascontiguousarray(a, dtype=float)
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.digest()


def _warn_negative_surge_inf(a11_inf: float, a11_zero: float, hull, method: str = "lamb") -> None:
    """Warn when the causal surge pair gives A11(inf) < 0, which no real body has.

    A11(inf) is the fluid kinetic energy of surge with phi = 0 on the free surface, >= 0 for any body;
    a negative value means the A11(0) that anchors the Kramers-Kronig pair is too small for the strip
    B11 of this hull (docs/strip_theory.md).
    """
    if a11_inf < 0:
        name = getattr(hull, "name", "hull")
        src = method.split(":")[0]
        warnings.warn(f"{name}: the surge pair gives A11(inf) = {a11_inf:.4g} kg < 0 "
                      f"(A11(0) = {a11_zero:.4g} kg, {src}, is too small for this hull's B11); "
                      "surge radiation is unreliable here, consider surge_damping='none' "
                      "(CLI: --surge-damping none)", stacklevel=3)


def radiation_dataset(hull, loading=None, omega=None, forward_speed: float = 0.0, *, method: str = "frank",
                      speed_terms: str = "stf", reference_point=None, reference_datum: str = "waterline",
                      draught: float | None = None,
                      section_solver: SectionSolver | None = None, g: float = GRAVITY,
                      surge_damping: str = "haskind", surge_zero_frequency: str = "panel") -> xr.Dataset:
    """Added mass and damping on a grid of *encounter* frequencies at one speed (for time-domain export).

    Returns a Dataset with ``added_mass``, ``radiation_damping`` (omega, radiating_dof, influenced_dof)
    where ``omega`` is the encounter frequency, ``added_mass_inf``, ``radiation_damping_inf`` (the
    omega -> inf limit of B at speed U, zero at U = 0), ``hydrostatic_stiffness``,
    ``inertia_matrix`` and the attribute ``forward_speed``. ``surge_damping`` and
    ``surge_zero_frequency`` as in :func:`compute_rao` (attributes ``surge_added_mass``,
    ``surge_added_mass_method``;
    B11 and the causal A11 are the zero-speed values at the encounter frequency; A11(inf) from the
    Kramers-Kronig relation; B11(inf) = 0).
    """
    from striptheory.conventions import DOF_NAMES
    hull = _as_hull(hull)
    loading, _ = _as_loading(hull, loading)
    if omega is None:
        omega = np.linspace(0.1, 3.0, 60) * np.sqrt(g / hull.lpp)
    omega_in, omega = omega, check_frequencies(omega)
    u = float(check_speeds(forward_speed)[0])
    if surge_damping not in SURGE_DAMPING:
        raise InputError(f"surge_damping must be one of {SURGE_DAMPING}, got {surge_damping!r}")
    if surge_zero_frequency not in SURGE_ZERO_FREQUENCY:
        raise InputError(f"surge_zero_frequency must be one of {SURGE_ZERO_FREQUENCY}, "
                         f"got {surge_zero_frequency!r}")
    cond = resolve_condition(hull, loading, draught, reference_point, reference_datum)
    grid = omega
    model = build_strip_model(hull, cond.draught, grid, trim=cond.trim, method=method,
                              section_solver=section_solver, g=g)
    hs = section_hydrostatics(model)
    a11, a11_method = _surge_zero_frequency(hull, cond, hs["volume"], model.rho, surge_zero_frequency)
    ref = cond.reference_point
    t = rigid_transform([ref[0], 0.0, 0.0], ref)
    moments = radiation_moments(model, ref[0], speed_terms)
    z, w = radiation_impedance(model, moments, grid, u)
    surge = _surge_pair(hull, model, a11, surge_damping)
    z[:, 0, 0] += w**2 * surge.added_mass_at(w) + 1j * w * surge.damping_at(w)
    z = t.T @ z @ t
    a_inf = infinite_frequency_added_mass(moments)
    a_inf[0, 0] += surge.added_mass_inf
    _warn_negative_surge_inf(surge.added_mass_inf, a11, hull, a11_method)
    a_inf = t.T @ a_inf @ t
    b_inf = t.T @ infinite_frequency_damping(model, moments, u) @ t
    dofs = list(DOF_NAMES)
    md = ("radiating_dof", "influenced_dof")
    ds = xr.Dataset(
        {"added_mass": (("omega",) + md, np.swapaxes(z.real / w[:, None, None] ** 2, -1, -2)),
         "radiation_damping": (("omega",) + md, np.swapaxes(z.imag / w[:, None, None], -1, -2)),
         "added_mass_inf": (md, a_inf.T),
         "radiation_damping_inf": (md, b_inf.T),
         "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"),
                                   hydrostatic_stiffness(model, cond.mass, cond.cog, ref)),
         "inertia_matrix": (("influenced_dof", "radiating_dof"),
                            inertia_matrix(cond.mass, cond.cog, cond.inertia, ref))},
        coords={"omega": grid, "radiating_dof": dofs, "influenced_dof": dofs, "rho": model.rho, "g": g,
                "water_depth": np.inf})
    ds.attrs.update(convention_attributes())
    ds.attrs.update(safe_attributes({
        "forward_speed": u, "omega_is": "encounter frequency [rad/s]", "speed_terms": speed_terms,
        "surge_damping": surge_damping, "surge_added_mass": a11, "surge_added_mass_method": a11_method,
        "surge_added_mass_inf": float(surge.added_mass_inf),
        "section_method": model.method, "reference_point": ref, "draught": cond.draught,
        "hull_name": str(getattr(hull, "name", "hull")), "software": f"striptheory {__version__}"}))
    order = _given_order(omega_in, omega)
    return ds if order is None else ds.isel(omega=order)  # the frequencies in the order given


# ------------------------------------------------------------------------------------ post-processing
def motions_at_points(ds: xr.Dataset, points) -> xr.Dataset:
    """Motions, velocities, accelerations and relative vertical motion at body points, per unit amplitude.

    Parameters
    ----------
    ds : RAO dataset from :func:`compute_rao`.
    points : (n, 3) points in the hydro frame (x from AP, y to port, z from the waterline) [m].

    Returns
    -------
    Dataset with ``displacement``, ``velocity``, ``acceleration`` (forward_speed, wave_direction, omega,
    point, axis = x, y, z) and ``relative_motion`` (forward_speed, wave_direction, omega, point): wave
    elevation minus vertical displacement (positive = the water rises relative to the point).
    """
    from striptheory.motions import point_motions, relative_vertical_motion

    pts = np.atleast_2d(np.asarray(points, dtype=float))
    if pts.ndim != 2 or pts.shape[1] != 3 or not np.all(np.isfinite(pts)):
        raise InputError("points must be an (n, 3) array of finite coordinates [m]")
    ref = np.asarray(ds.attrs["reference_point"], dtype=float)
    rao = ds["RAO"].transpose("forward_speed", "wave_direction", "omega", "influenced_dof").values
    we = ds["encounter_omega"].transpose("forward_speed", "wave_direction", "omega").values
    m = point_motions(rao, we, pts, ref)
    rel = relative_vertical_motion(rao, ds["omega"].values[None, None, :],
                                   ds["wave_direction"].values[None, :, None], pts, ref, g=float(ds["g"]))
    dims = ("forward_speed", "wave_direction", "omega", "point")
    coords = {c: ds.coords[c] for c in ("forward_speed", "wave_direction", "omega", "encounter_omega")}
    coords.update(point=np.arange(pts.shape[0]), axis=["x", "y", "z"],
                  point_position=(("point", "axis"), pts))
    data = {name: (dims + ("axis",), m[name]) for name in ("displacement", "velocity", "acceleration")}
    data["relative_motion"] = (dims, rel)
    out = xr.Dataset(data, coords=coords)
    out.attrs.update(ds.attrs)
    return out


# ------------------------------------------------------------------------------------ summaries
def natural_periods(ds: xr.Dataset, dofs: Sequence[str] = ("Heave", "Roll", "Pitch")) -> dict[str, float]:
    """Undamped uncoupled natural periods [s] at the lowest speed: ``w^2 = C / (M + A(w))``, iterated
    by :func:`striptheory.motions.natural_frequency` (nan where C <= 0).

    The matrices are taken about the centre of gravity (attribute ``cog``; moved there from the
    ``reference_point`` by the rigid-body transformation), so the periods do not depend on the point
    the dataset was computed about. A(w) is interpolated in the dataset's effective encounter
    frequency (first heading); a natural frequency outside the computed frequencies is warned (A is
    then held at its end value).
    """
    from striptheory.conventions import DOF_NAMES
    from striptheory.motions import natural_frequency
    from striptheory.strip.restoring import rigid_transform

    iu = int(np.argmin(ds.forward_speed.values))
    sub = ds.isel(forward_speed=iu, wave_direction=0)
    order = np.argsort(sub["omega_effective"].values)
    w_tab = sub["omega_effective"].values[order]
    a_tab = sub["added_mass"].transpose("omega", "influenced_dof", "radiating_dof").values[order]
    mass = ds["inertia_matrix"].transpose("influenced_dof", "radiating_dof").values
    stiffness = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    t = np.eye(6)
    if "cog" in ds.attrs and "reference_point" in ds.attrs:
        t = rigid_transform(np.ravel(ds.attrs["reference_point"]).astype(float)[:3],
                            np.ravel(ds.attrs["cog"]).astype(float)[:3])
    mass, stiffness = t.T @ mass @ t, t.T @ stiffness @ t
    a_tab = np.einsum("ki,wkl,lj->wij", t, a_tab, t)

    def added_mass(w: float) -> np.ndarray:
        return np.array([[np.interp(w, w_tab, a_tab[:, i, j]) for j in range(6)] for i in range(6)])

    out = {}
    for name in dofs:
        w_n = natural_frequency(DOF_NAMES.index(name), mass, added_mass, stiffness, max_iter=500)
        if np.isfinite(w_n) and not (w_tab[0] <= w_n <= w_tab[-1]):
            warnings.warn(f"{name} natural frequency {w_n:.3g} rad/s is outside the computed frequencies "
                          f"({w_tab[0]:.3g}-{w_tab[-1]:.3g} rad/s): its added mass is extrapolated as "
                          "constant, the period is approximate", stacklevel=2)
        out[name] = float(2 * np.pi / w_n) if np.isfinite(w_n) else float("nan")
    return out
