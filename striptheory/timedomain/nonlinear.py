"""Nonlinear time-domain ship motions: forces on the instantaneous wetted sections (Pawlowski 1982).

Model (derivation in docs/pawlowski_nonlinear.md)::

    (M + A_inf + dA(t)) xdd + B_inf xd + integral K(t - s) xd(s) ds
        = F_col(x, t) + F_smith(x, t) + F_diff(t) + F_rad,NL(x, xd, t) + F_I,NL - B44(phi_dot)

* ``F_col``: hydrostatic + Froude-Krylov "column" pressure rho g (depth below the local wave plane)
  integrated exactly over the instantaneous wetted part of every section (tables, bicubic Hermite),
  with the weight; flare (Tyc) effects, the waterline wedge and the large-angle GZ are in it.
* ``F_smith``: the depth attenuation of the incident pressure, exact on the calm section and
  linearised in the relative immersion and heel (motion x wave products).
* ``F_rad,NL``: heave sectional added mass and damping at the instantaneous immersion in momentum
  form, ``-D/Dt[(a(h) - a(0)) w] - (b(h) - b(0)) w``, D/Dt = d/dt - U d/dx: the linear part (already
  in the Cummins terms) is subtracted, so nothing is counted twice. Optionally also at the
  instantaneous relative heel psi (equivalent symmetric Lewis section of the heeled wetted part;
  even in psi, tabulated against psi^2).
* ``F_I,NL``: translational inertia coupling of heave/pitch with roll through the lever of the CG from
  the reference point (zero when the reference point is the CG).
* Roll damping ``B1 phi_dot + B2 |phi_dot| phi_dot``.

Each nonlinear part is switched by :class:`NonlinearOptions`; with ``hydrostatics="linear"`` the
column/Smith forces are replaced by ``-C x + F_FK`` (C the Jacobian of the same model at rest, F_FK
the exact linear Froude-Krylov force), which is the linear Cummins model.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from striptheory.conventions import DOF_NAMES, GRAVITY
from striptheory.errors import InputError
from striptheory.interrupts import compiled_section
from striptheory.timedomain.nonlinear_geometry import SectionTables, build_section_tables
from striptheory.timedomain.nonlinear_kernel import LinearTerms, SectionData, integrate_chunk, section_forces
from striptheory.timedomain.nonlinear_waves import smith_coefficients

__all__ = ["NonlinearModel", "NonlinearOptions", "NonlinearSimulation", "build_nonlinear_model",
           "evaluate_forces", "simulate_nonlinear", "wave_coefficients"]


@dataclass(frozen=True)
class NonlinearOptions:
    """Switches of the nonlinear terms (all on by default) and the roll damping.

    hydrostatics : "nonlinear" (instantaneous wetted sections) or "linear" (``-C x + F_FK``).
    smith_motion : Smith correction linearised in relative immersion/heel (else at rest only).
    radiation_immersion : heave added mass/damping at the instantaneous immersion.
    radiation_heel : ... and at the instantaneous relative heel (needs ``radiation_immersion``; the
        heel tables are built only when both are on at :func:`build_nonlinear_model`).
    inertia_coupling : nonlinear translational inertia of a reference point off the CG.
    diffraction : add the linear diffraction force (needs an excitation dataset).
    roll_damping_linear [N m s], roll_damping_quadratic [N m s^2] : B1, B2.
    """

    hydrostatics: str = "nonlinear"
    smith_motion: bool = True
    radiation_immersion: bool = True
    radiation_heel: bool = True
    inertia_coupling: bool = True
    diffraction: bool = True
    roll_damping_linear: float = 0.0
    roll_damping_quadratic: float = 0.0

    def __post_init__(self):
        if self.hydrostatics not in ("nonlinear", "linear"):
            raise InputError("NonlinearOptions.hydrostatics must be 'nonlinear' or 'linear', "
                             f"got {self.hydrostatics!r}")
        if self.roll_damping_linear < 0 or self.roll_damping_quadratic < 0:
            raise InputError("NonlinearOptions: roll damping coefficients must be >= 0")

    def flags(self) -> np.ndarray:
        nl = self.hydrostatics == "nonlinear"
        return np.array([int(nl), int(nl and self.smith_motion), int(self.radiation_immersion),
                         int(self.inertia_coupling)], dtype=np.int64)


@dataclass(frozen=True)
class NonlinearModel:
    """Everything the nonlinear integrator needs (built by :func:`build_nonlinear_model`).

    Frames: hydrodynamic frame (x from AP, y to port, z from the calm waterline); the state is the
    motion of ``reference_point``. Matrices [influenced, radiating]. ``weight`` [N] is the discretised
    calm buoyancy of the section tables (acting at the CG: the reference configuration is an exact
    equilibrium of the model, so no spurious moment appears when the hull rotates about a point off
    the CG); ``mass`` [kg] is used in the inertia terms.
    """

    tables: SectionTables
    rho: float
    g: float
    mass: float
    cog: np.ndarray
    reference_point: np.ndarray
    inertia_o: np.ndarray
    m_lin: np.ndarray
    b_inf: np.ndarray
    kernel: np.ndarray
    kernel_dt: float
    c_lin: np.ndarray
    r_s: np.ndarray
    f_rest: np.ndarray
    speed: float
    a_tab: np.ndarray
    b_tab: np.ndarray
    ra0: np.ndarray
    rdh: np.ndarray
    options: NonlinearOptions
    zb0: np.ndarray = None
    weight: float = 0.0
    c_soft: np.ndarray = None
    excitation: object = None
    info: dict = field(default_factory=dict)
    a_heel: np.ndarray = None
    b_heel: np.ndarray = None
    du: float = 1.0

    def with_options(self, **changes) -> NonlinearModel:
        """A copy with some :class:`NonlinearOptions` fields changed (tables and kernels shared)."""
        return replace(self, options=replace(self.options, **changes))


def _loading(hull, loading):
    """The :class:`striptheory.loading.Loading` of ``loading`` (the hull's own when None)."""
    from striptheory.api import _as_loading

    return _as_loading(hull, loading)[0]


def _immersion_tables(hull, cond, tables, levels, method, omega_r, g):
    """Heave a33(inf) and b33(omega_r) of every station on an immersion grid (2-D solver).

    The 2-D solver's warnings on the immersed shapes (e.g. Lewis forms clipped into their valid band at
    the deepest or shallowest levels) are gathered into one warning with their count and an example.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = _immersion_tables_quiet(hull, cond, tables, levels, method, omega_r, g)
    if caught:
        first = str(caught[0].message)
        warnings.warn(f"{len(caught)} warning(s) of the 2-D {method} solver on the {levels}-level immersion "
                      f"tables of the nonlinear model (the sections at the changed draughts), e.g. {first}",
                      stacklevel=3)
    return out


def _immersion_tables_quiet(hull, cond, tables, levels, method, omega_r, g):
    from striptheory.api import default_section_solver
    from striptheory.hull.contour import clip_station
    from striptheory.sections.base import SectionContour

    solver = default_section_solver(method)
    stations = [s for s in hull.station_contours if not s.is_empty]
    n_s = len(stations)
    dmax = 0.5 * cond.draught
    hgrid = np.linspace(-dmax, dmax, levels)
    a_tab = np.zeros((n_s, levels))
    b_tab = np.zeros((n_s, levels))
    contours, where = [], []
    for i, st in enumerate(stations):
        for j, dh in enumerate(hgrid):
            try:
                c = clip_station(st, tables.zc[i] + dh)
            except InputError:
                c = None
            small = c is None or c.half_area_and_moment()[0] < 1e-6 * max(tables.area0.max(), 1e-12)
            if small or c.y.size < 3:
                continue
            contours.append(SectionContour(c.y, c.z, name=f"{st.label} dh={dh:g}"))
            where.append((i, j))
    if not contours:
        return a_tab, b_tab, np.full(n_s, hgrid[0]), np.full(n_s, hgrid[1] - hgrid[0])
    try:  # all stations and levels in one call (the Lewis solver batches them)
        batches = [(contours, where)]
        results = [solver(contours, np.array([omega_r]), hull.rho, g)]
    except Exception:  # a shape the 2-D method cannot treat: solve station by station, skip that one
        batches, results = [], []
        for i in range(n_s):
            cs = [c for c, (ii, _) in zip(contours, where, strict=True) if ii == i]
            wh = [w for w in where if w[0] == i]
            if not cs:
                continue
            try:
                results.append(solver(cs, np.array([omega_r]), hull.rho, g))
            except Exception:  # a 2-D method that cannot treat a degenerate shape: no correction there
                continue
            batches.append((cs, wh))
    for (_, wh), res in zip(batches, results, strict=True):
        for (i, j), r in zip(wh, res, strict=True):
            a_tab[i, j] = r.added_mass_inf[1, 1]
            b_tab[i, j] = r.damping[0, 1, 1]
    return a_tab, b_tab, np.full(n_s, hgrid[0]), np.full(n_s, hgrid[1] - hgrid[0])


def _lewis_equivalent_parameters(breadth, draught, area):
    """(b, T, sigma) of the Lewis forms with the waterline breadth, draught and area of (equivalent)
    sections (arrays), and a mask of the non-degenerate ones.

    The area coefficient (and B/2T) are clipped into the valid Lewis band (margin
    :data:`striptheory.sections.lewis.SIGMA_MARGIN`) as :func:`striptheory.sections.lewis.solve_lewis`
    does for an out-of-range section.
    """
    from striptheory.sections.lewis import H0_RANGE, SIGMA_MARGIN, sigma_limits

    breadth, draught, area = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (breadth, draught, area))
    ok = (breadth > 0) & (draught > 0) & (area > 0)
    b = 0.5 * np.where(ok, breadth, 1.0)
    h0 = np.clip(b / np.where(ok, draught, 1.0), *H0_RANGE)
    t = b / h0
    lo, hi = sigma_limits(h0)
    m = SIGMA_MARGIN * (hi - lo)
    sigma = np.clip(np.where(ok, area, 1.0) / (2 * b * t), lo + m, hi - m)
    return b, t, sigma, ok


def heel_equivalent_coefficients(breadth, draught, area, omega: float, rho: float,
                                 g: float = GRAVITY, n_terms: int | None = 12):
    """Heave a33(inf) [kg/m] and b33(omega) [kg/(m s)] of the equivalent symmetric Lewis section(s).

    ``breadth, draught, area`` [m, m, m^2] of the heeled wetted section(s)
    (:func:`striptheory.timedomain.nonlinear_geometry.equivalent_section`), scalars or arrays; Lewis
    multipole solution with ``n_terms`` wave-free multipoles, batched
    (:func:`striptheory.sections.lewis.lewis_form_coefficients`). 0 where a section is degenerate.
    Returns floats for scalar input, else arrays.
    """
    from striptheory.sections.lewis import lewis_form_coefficients

    scalar = np.ndim(breadth) == 0
    b, t, sigma, ok = _lewis_equivalent_parameters(breadth, draught, area)
    a33 = np.zeros(b.size)
    b33 = np.zeros(b.size)
    if np.any(ok):
        a33[ok], b33[ok] = lewis_form_coefficients(b[ok], t[ok], sigma[ok], omega, rho=rho, g=g,
                                                   n_terms=12 if n_terms is None else n_terms)
    if scalar:
        return float(a33[0]), float(b33[0])
    return a33, b33


def heel_grid(psi_max: float, heel_levels: int) -> np.ndarray:
    """Heel nodes [rad] of the radiation heel tables: uniform in psi^2 on [0, psi_max]."""
    return psi_max * np.sqrt(np.linspace(0.0, 1.0, heel_levels))


def _heel_tables(tables, levels, cond, heel_levels, psi_max, omega_r, rho, g):
    """Heel increments of a33, b33: equivalent Lewis section at (h, psi) minus the one at (h, 0).

    All equivalent sections (stations x immersion levels x heel nodes) are solved in one batch.
    """
    from striptheory.timedomain.nonlinear_geometry import equivalent_section

    n_s = tables.x.size
    hgrid = np.linspace(-0.5 * cond.draught, 0.5 * cond.draught, levels)
    psis = heel_grid(psi_max, heel_levels)
    a_heel = np.zeros((n_s, levels, heel_levels))
    b_heel = np.zeros((n_s, levels, heel_levels))
    a_min = 1e-6 * max(float(tables.area0.max()), 1e-12)
    geo = np.zeros((n_s, levels, heel_levels, 3))
    for i in range(n_s):
        py, pz = tables.polygons[i]
        for j, hh in enumerate(hgrid):
            for k, p in enumerate(psis):
                geo[i, j, k] = equivalent_section(py, pz, tables.zc[i], hh, p)
    use = np.all(geo[..., 2] >= a_min, axis=2)  # (nearly) dry at some heel: no heel correction there
    if np.any(use):
        g3 = geo[use].reshape(-1, 3)
        a, b = heel_equivalent_coefficients(g3[:, 0], g3[:, 1], g3[:, 2], omega_r, rho, g)
        a = a.reshape(-1, heel_levels)
        b = b.reshape(-1, heel_levels)
        a_heel[use] = a - a[:, :1]
        b_heel[use] = b - b[:, :1]
    du = float(psis[1] ** 2 - psis[0] ** 2) if heel_levels > 1 else 1.0
    return a_heel, b_heel, du


def build_nonlinear_model(hull, loading=None, *, forward_speed: float = 0.0, radiation=None,
                          added_mass=None, damping=None, excitation=None,
                          options: NonlinearOptions | None = None, dt: float = 0.05,
                          kernel_duration: float = 40.0, n_h: int = 41, n_psi: int = 41,
                          psi_max: float = np.radians(60.0), immersion_levels: int = 9,
                          heel_levels: int = 5,
                          section_method: str = "lewis", horizontal_period: float | None = 120.0,
                          reference_point=None, kernel_form: str = "consistent",
                          g: float = GRAVITY) -> NonlinearModel:
    """Build the nonlinear model of ``hull`` with ``loading`` (as :func:`striptheory.api.compute_rao`).

    Parameters
    ----------
    radiation : xarray.Dataset from :func:`striptheory.api.radiation_dataset` (encounter-frequency
        A, B, A_inf at ``forward_speed``, about the same reference point); its retardation kernel is
        sampled at ``dt`` over ``kernel_duration`` [s]. Without it, constant ``added_mass`` and
        ``damping`` (6x6 [influenced, radiating], default zero) are used.
    kernel_form : ``"consistent"`` (default): the kernel and A(inf) fitted to both A(w) and B(w)
        (:func:`striptheory.timedomain.irf.consistent_kernel`, as the linear model's convolution), so
        that the small-amplitude limit reproduces the tabulated coefficients; ``"damping"``: the kernel
        of B(w) alone (:func:`~striptheory.timedomain.irf.retardation_kernel`) with the stored A(inf).
    excitation : RAO dataset of :func:`striptheory.api.compute_rao` whose ``diffraction_force`` is
        added (linear) when ``options.diffraction``.
    n_h, n_psi, psi_max : section-table resolution (see :func:`build_section_tables`).
    immersion_levels, section_method : 2-D solutions per station for the immersion-dependent heave
        added mass and damping (``options.radiation_immersion``).
    heel_levels : heel nodes on [0, psi_max] (uniform in psi^2) of the heel increments of the heave
        added mass and damping (``options.radiation_heel``), equivalent Lewis sections.
    horizontal_period : natural period [s] of weak springs on surge, sway and yaw (a soft mooring /
        course-keeping stand-in, as usual in seakeeping simulations: without it the ship drifts away
        from the positions where the wave field is evaluated), damped at 70 % critical; None for none.
    reference_point : point O whose motions are the state (hydro frame: x from AP, y, z from the
        waterline) [m]; default the CG. ``added_mass``/``damping``/``radiation`` must be about it.
    """
    from striptheory.api import resolve_condition
    from striptheory.hull import load_hull
    from striptheory.strip.restoring import inertia_matrix

    if isinstance(hull, str) or hasattr(hull, "__fspath__"):
        hull = load_hull(hull)
    options = options or NonlinearOptions()
    if not (np.isfinite(forward_speed) and forward_speed >= 0):
        raise InputError(f"forward_speed must be >= 0 m/s, got {forward_speed!r}")
    if not (dt > 0):
        raise InputError(f"dt must be positive, got {dt!r}")
    if kernel_form not in ("consistent", "damping"):
        raise InputError(f"kernel_form must be 'consistent' or 'damping', got {kernel_form!r}")
    for name, data in (("radiation", radiation), ("excitation", excitation)):
        depth = float(data["water_depth"]) if data is not None and "water_depth" in data else math.inf
        if math.isfinite(depth):
            raise InputError(f"{name} dataset: water_depth = {depth:g} m; the nonlinear model is deep-water "
                             "only (its section pressures and wave numbers): use the linear model, or "
                             "data computed in deep water")
    cond = resolve_condition(hull, _loading(hull, loading), reference_point=reference_point)
    tables = build_section_tables(hull, cond.draught, cond.trim, n_h=n_h, n_psi=n_psi, psi_max=psi_max)
    ref = np.asarray(cond.reference_point, dtype=float)
    cog = np.asarray(cond.cog, dtype=float)
    m_rigid = inertia_matrix(cond.mass, cog, cond.inertia, ref)
    rho = float(hull.rho)
    r_s = np.column_stack([tables.x - ref[0], np.zeros_like(tables.x), np.full_like(tables.x, -ref[2])])

    if radiation is not None:
        from striptheory.timedomain.irf import consistent_kernel, retardation_kernel

        w = np.asarray(radiation["omega"].values, dtype=float)
        order = np.argsort(w)
        w = w[order]
        dims = ("influenced_dof", "radiating_dof")
        a_inf = np.asarray(radiation["added_mass_inf"].transpose(*dims).values, dtype=float)
        bw = np.asarray(radiation["radiation_damping"].transpose("omega", *dims).values, dtype=float)[order]
        if "radiation_damping_inf" in radiation:
            b_inf = np.asarray(radiation["radiation_damping_inf"].transpose(*dims).values, dtype=float)
        else:  # no high-frequency limit given: B at the highest frequency (0 at rest)
            b_inf = bw[-1].copy() if forward_speed > 0 else np.zeros((6, 6))
        t_k = np.arange(0.0, kernel_duration + 0.5 * dt, dt)
        if kernel_form == "consistent":  # fitted to A and B, with its A(inf) (as the convolution)
            aw = np.asarray(radiation["added_mass"].transpose("omega", *dims).values, dtype=float)[order]
            kfit = consistent_kernel(w, aw, bw, damping_inf=b_inf)
            kernel = kfit.kernel(t_k)
            a_inf = np.asarray(kfit.added_mass_inf, dtype=float)
        else:
            kernel = retardation_kernel(w, bw, t_k, damping_inf=b_inf)
    else:
        a_inf = np.zeros((6, 6)) if added_mass is None else np.asarray(added_mass, dtype=float)
        b_inf = np.zeros((6, 6)) if damping is None else np.asarray(damping, dtype=float)
        kernel = np.zeros((1, 6, 6))
    m_lin = m_rigid + a_inf

    n_s = tables.x.size
    a_tab = np.zeros((n_s, 2))
    b_tab = np.zeros((n_s, 2))
    ra0 = np.full(n_s, -1.0)
    rdh = np.full(n_s, 2.0)
    c33 = rho * g * float(np.sum(tables.weights * tables.breadth0))
    if options.radiation_immersion:
        omega_r = np.sqrt(c33 / (cond.mass + max(a_inf[2, 2], 0.0)))
        a_tab, b_tab, ra0, rdh = _immersion_tables(hull, cond, tables, immersion_levels, section_method,
                                                   omega_r, g)
    a_heel = np.zeros((n_s, a_tab.shape[1], 1))
    b_heel = np.zeros_like(a_heel)
    du = 1.0
    if options.radiation_immersion and options.radiation_heel:
        if heel_levels < 2:
            raise InputError(f"heel_levels must be >= 2, got {heel_levels!r}")
        a_heel, b_heel, du = _heel_tables(tables, immersion_levels, cond, heel_levels, psi_max, omega_r,
                                          rho, g)

    model = NonlinearModel(tables=tables, rho=rho, g=g, mass=cond.mass, cog=cog, reference_point=ref,
                           inertia_o=m_rigid[3:, 3:].copy(), m_lin=m_lin, b_inf=b_inf, kernel=kernel,
                           kernel_dt=dt, c_lin=np.zeros((6, 6)), r_s=r_s, f_rest=np.zeros(6),
                           speed=float(forward_speed), a_tab=a_tab, b_tab=b_tab, ra0=ra0, rdh=rdh,
                           a_heel=a_heel, b_heel=b_heel, du=du,
                           options=options, excitation=excitation, zb0=_centroids(tables),
                           weight=rho * g * float(np.sum(tables.weights * tables.area0)),
                           info={"draught": cond.draught, "trim": cond.trim, "hull": hull.name})
    f_rest = _column_force(model, np.zeros(6), np.zeros(6))
    model = replace(model, f_rest=f_rest)
    c = np.zeros((6, 6))
    eps = 1e-5 * max(1.0, float(np.max(np.abs(tables.dh))))
    for j in range(6):
        e = np.zeros(6)
        e[j] = eps if j < 3 else eps / max(1.0, hull.lpp / 2)
        c[:, j] = -(_column_force(model, e, np.zeros(6)) - _column_force(model, -e, np.zeros(6))) / (2 * e[j])
    c_soft = np.zeros((6, 6))
    if horizontal_period is not None:
        wn = 2 * np.pi / float(horizontal_period)
        b_inf = model.b_inf.copy()
        for j in (0, 1, 5):
            c_soft[j, j] = m_lin[j, j] * wn**2
            b_inf[j, j] += 2 * 0.7 * m_lin[j, j] * wn  # 70 % critical: no slow-drift resonance
        model = replace(model, b_inf=b_inf)
    return replace(model, c_lin=c, c_soft=c_soft)


def _centroids(tables: SectionTables) -> np.ndarray:
    """Calm centroid height of every section relative to its waterline point O_s [m]."""
    out = np.zeros(tables.x.size)
    for i in range(out.size):
        a, _, sz = tables.exact(i, 0.0, 0.0)
        out[i] = sz / a if a > 0 else 0.0
    return out


def _section_data(model: NonlinearModel, flags) -> SectionData:
    """The constant model data of :func:`nonlinear_kernel.section_forces` with the switches ``flags``."""
    tb = model.tables
    a_heel, b_heel = model.a_heel, model.b_heel
    if a_heel is None or not (model.options.radiation_heel and model.options.radiation_immersion):
        a_heel = np.zeros((tb.x.size, 2, 1))
        b_heel = a_heel
    elif a_heel.shape[2] < 2:
        raise InputError("radiation_heel is on but the model has no heel tables: build it with "
                         "NonlinearOptions(radiation_immersion=True, radiation_heel=True)")
    return SectionData(
        r_s=model.r_s, weights=tb.weights, tables=tb.table, h0=tb.h0, dh=tb.dh, p0=float(tb.p0),
        dp=float(tb.dp), rho=float(model.rho), g=float(model.g), mass=float(model.mass),
        weight=float(model.weight), r_g=model.cog - model.reference_point, f_rest=model.f_rest, flags=flags,
        a_tab=model.a_tab, b_tab=model.b_tab, ra0=model.ra0, rdh=model.rdh, speed=float(model.speed),
        oz=float(model.reference_point[2]), zb0=model.zb0, a_heel=np.ascontiguousarray(a_heel),
        b_heel=np.ascontiguousarray(b_heel), du=float(model.du))


def _column_force(model: NonlinearModel, q, qd, ws=None) -> np.ndarray:
    """Hydrostatic + weight (+ FK if ``ws``) force of the nonlinear model at state q (no radiation)."""
    n_s = model.tables.x.size
    ws = np.zeros((n_s, 17)) if ws is None else ws
    flags = np.array([1, 1, 0, 0], dtype=np.int64)
    f, _ = section_forces(np.asarray(q, float), np.asarray(qd, float), ws, np.zeros(12),
                          _section_data(model, flags))
    return f


def _dataset_force(model: NonlinearModel, name: str, omega, beta) -> np.ndarray:
    """Force ``name`` of the excitation dataset per unit amplitude (n, 6), phase referred to x = y = 0.

    The dataset (:func:`striptheory.api.compute_rao`) refers its phases to the incident crest at its
    ``reference_point`` (x_r, y_r): F_ref = F_0 exp(-i k (x_r cos b + y_r sin b)), so the force in the
    frame of the model's wave data (crest at x = 0, y = 0) is F_0 = F_ref exp(+i k (...)). Linear
    interpolation in omega (0 outside the tabulated band), nearest tabulated direction; the model's
    forward speed must be one of the dataset's.
    """
    ds = model.excitation
    da = ds[name]
    if "forward_speed" in da.dims:
        speeds = np.asarray(da["forward_speed"].values, dtype=float)
        iu = int(np.argmin(np.abs(speeds - model.speed)))
        if abs(speeds[iu] - model.speed) > 1e-9 * max(1.0, abs(model.speed)):
            raise InputError(f"excitation dataset: forward speed {model.speed} m/s of the model is not in "
                             f"the dataset ({speeds} m/s)")
        da = da.isel(forward_speed=iu)
    betas = np.asarray(da["wave_direction"].values, dtype=float)
    w_tab = np.asarray(da["omega"].values, dtype=float)
    order = np.argsort(w_tab)
    w_tab = w_tab[order]
    vals = da.transpose("wave_direction", "omega", "influenced_dof").values[:, order]
    ref = np.asarray(ds.attrs.get("reference_point", model.reference_point), dtype=float).ravel()
    out = np.zeros((np.size(omega), 6), dtype=complex)
    for i, (w, b) in enumerate(zip(np.atleast_1d(omega), np.atleast_1d(beta), strict=True)):
        ib = int(np.argmin(np.abs(np.angle(np.exp(1j * (betas - b))))))
        for d in range(6):
            re = np.interp(w, w_tab, vals[ib, :, d].real, left=0.0, right=0.0)
            im = np.interp(w, w_tab, vals[ib, :, d].imag, left=0.0, right=0.0)
            out[i, d] = re + 1j * im
        k = w * w / model.g
        out[i] *= np.exp(1j * k * (ref[0] * np.cos(b) + ref[1] * np.sin(b)))
    return out


def _diffraction(model: NonlinearModel, omega, beta) -> np.ndarray:
    """Linear diffraction force per unit amplitude (n, 6), phase referred to x = 0 (AP), y = 0."""
    if model.excitation is None or not model.options.diffraction:
        return np.zeros((np.size(omega), 6), dtype=complex)
    return _dataset_force(model, "diffraction_force", omega, beta)


def wave_coefficients(model: NonlinearModel, waves):
    """Complex coefficients of the per-section (17) and global (12) wave data, and omega_e.

    Returns ``(c_sec (n_comp, n_s, 17), c_glob (n_comp, 12), omega_e (n_comp,))``; the data at time t
    is ``Re(sum_j c_j exp(-i omega_e_j t))`` (see :mod:`striptheory.timedomain.nonlinear_kernel`).
    """
    w = np.asarray(waves.omega, dtype=float)
    beta = np.asarray(waves.direction, dtype=float)
    amp = np.asarray(waves.amplitude, dtype=float) * np.exp(1j * np.asarray(waves.phase, dtype=float))
    k = w * w / model.g
    we = w - k * model.speed * np.cos(beta)
    x = model.tables.x
    phase = amp[:, None] * np.exp(1j * np.outer(k * np.cos(beta), x))  # (n_comp, n_s)
    fk, s, dh, dp = smith_coefficients(model.tables, k, beta, model.rho, model.g)
    c_sec = np.zeros((w.size, x.size, 17), dtype=complex)
    c_sec[:, :, 0] = phase
    c_sec[:, :, 1] = phase * (1j * k * np.cos(beta))[:, None]
    c_sec[:, :, 2] = phase * (1j * k * np.sin(beta))[:, None]
    c_sec[:, :, 3] = phase * (-1j * we)[:, None]
    for m, arr in enumerate((s, dh, dp)):
        c_sec[:, :, 4 + 4 * m:8 + 4 * m] = np.transpose(arr, (1, 0, 2)) * phase[:, :, None]
    c_sec[:, :, 16] = c_sec[:, :, 2] * (-1j * we)[:, None]  # d/dt of d zeta/dy
    # linear global FK: sum_s w_s [f ; r_s x f + (m, 0, 0)]
    wt = model.tables.weights
    f3 = np.transpose(fk[:, :, :3], (1, 0, 2)) * phase[:, :, None]  # (n_comp, n_s, 3)
    mom = np.cross(model.r_s[None, :, :], f3)
    # pitch and yaw levers at the calm sectional centroid, as in the kernel
    rc = model.r_s + np.column_stack([np.zeros_like(model.zb0), np.zeros_like(model.zb0), model.zb0])
    mom_c = np.cross(rc[None, :, :], f3)
    mom[:, :, 1:] = mom_c[:, :, 1:]
    mom[:, :, 0] += np.transpose(fk[:, :, 3], (1, 0)) * phase
    c_glob = np.zeros((w.size, 12), dtype=complex)
    c_glob[:, 0:6] = _diffraction(model, w, beta) * amp[:, None]
    c_glob[:, 6:9] = np.einsum("s,jsd->jd", wt, f3)
    c_glob[:, 9:12] = np.einsum("s,jsd->jd", wt, mom)
    return c_sec, c_glob, we


def _series(c, we, t):
    cw = np.cos(np.outer(t, we))
    sw = np.sin(np.outer(t, we))
    flat = c.reshape(c.shape[0], -1)
    return (cw @ flat.real + sw @ flat.imag).reshape((t.size,) + c.shape[1:])


def evaluate_forces(model: NonlinearModel, waves, t: float, q, qd, qdd=None) -> np.ndarray:
    """Generalised force (6) of the model (all terms except the linear radiation) at one time.

    With ``qdd`` the state-dependent added-mass terms ``-dA(t) qdd`` are included.
    """
    c_sec, c_glob, we = wave_coefficients(model, waves)
    tt = np.array([float(t)])
    return _forces_from_series(model, _series(c_sec, we, tt)[0], _series(c_glob, we, tt)[0], q, qd, qdd)


def _forces_from_series(model, ws, wg, q, qd, qdd=None):
    flags = model.options.flags()
    q = np.asarray(q, float)
    qd = np.asarray(qd, float)
    f, dm = section_forces(q, qd, np.ascontiguousarray(ws), np.ascontiguousarray(wg),
                           _section_data(model, flags))
    if flags[0] == 0:
        f = f + wg[6:12] - model.c_lin @ q
    if qdd is not None:
        f = f - dm @ np.asarray(qdd, float)
    return f


def _ramp(t, ramp_time):
    from striptheory.timedomain.simulate import ramp_factor  # the one ramp of both models

    return ramp_factor(t, ramp_time)


@dataclass(frozen=True)
class NonlinearSimulation:
    """Result of :func:`simulate_nonlinear`: time [s] (n,), motion and velocity (n, 6) of the
    reference point (m, rad; m/s, rad/s), incident elevation at the reference point [m]."""

    time: np.ndarray
    motion: np.ndarray
    velocity: np.ndarray
    wave_elevation: np.ndarray
    options: NonlinearOptions

    def to_dataset(self, attrs: dict | None = None):
        """xarray.Dataset with ``motion``, ``velocity`` (time, dof), ``wave_elevation`` (time)."""
        import xarray as xr

        from striptheory.conventions import DOF_NAMES, convention_attributes

        ds = xr.Dataset(
            {"motion": (("time", "dof"), self.motion,
                        {"units": "m (Surge, Sway, Heave), rad (Roll, Pitch, Yaw)"}),
             "velocity": (("time", "dof"), self.velocity, {"units": "m/s, rad/s"}),
             "wave_elevation": (("time",), self.wave_elevation,
                                {"units": "m", "long_name": "incident elevation at the reference point"})},
            coords={"time": ("time", self.time, {"units": "s"}), "dof": list(DOF_NAMES)})
        ds.attrs.update(convention_attributes())
        ds.attrs.update({"model": "nonlinear (instantaneous wetted sections, docs/pawlowski_nonlinear.md)",
                         "integrator": "RK4 fixed step",
                         **{f"option_{k}": (int(v) if isinstance(v, bool) else v)
                            for k, v in vars(self.options).items()}})
        ds.attrs.update(attrs or {})
        return ds


def simulate_nonlinear(model: NonlinearModel, waves, duration: float, dt: float | None = None, *,
                       initial_motion=None, initial_velocity=None, ramp_time: float = 0.0,
                       chunk: int = 2000, progress=None, motion_limit=None) -> NonlinearSimulation:
    """Integrate the nonlinear model (RK4, fixed step) in the waves ``waves`` (WaveComponents).

    ``dt`` defaults to the model's kernel step (the retardation kernel is sampled at it). The ship
    starts at rest in its reference configuration plus ``initial_motion``/``initial_velocity``.
    ``ramp_time`` [s]: the incident wave (all its data: elevation, slopes, pressures) is switched on
    by the ramp of :func:`striptheory.timedomain.simulate.ramp_factor` over this time, which
    avoids the slow start transients of the weakly restrained surge/sway/yaw; 0 = no ramp.
    ``progress``: optional callable, called with the number of steps done after each ``chunk``.
    ``motion_limit`` (6,) [m, rad]: largest admissible |motion| per DOF (default LENGTH_BOUND = 10 hull
    lengths and ROTATION_BOUND = 90 deg of :mod:`striptheory.timedomain.stability`); a state beyond it
    or not finite (a capsize, a diverging run) stops the run with
    :class:`~striptheory.timedomain.stability.SimulationDiverged` (an InputError).
    """
    from striptheory.timedomain.stability import LENGTH_BOUND, ROTATION_BOUND, SimulationDiverged

    dt = model.kernel_dt if dt is None else float(dt)
    if abs(dt - model.kernel_dt) > 1e-12 * dt and model.kernel.shape[0] > 1:
        raise InputError(f"dt = {dt:g} s differs from the kernel step {model.kernel_dt:g} s of the model "
                         "(build the model with the same dt)")
    if not (duration > 0):
        raise InputError(f"duration must be positive, got {duration!r}")
    if not (ramp_time >= 0):
        raise InputError(f"ramp_time must be >= 0 s, got {ramp_time!r}")
    n = int(round(duration / dt))
    if motion_limit is None:
        length = float(np.ptp(model.tables.x)) or 100.0
        bound = np.array([LENGTH_BOUND * length] * 3 + [ROTATION_BOUND] * 3)
    else:
        bound = np.asarray(motion_limit, dtype=float)
        if bound.shape != (6,) or not np.all(bound > 0):
            raise InputError(f"motion_limit must be 6 positive values [m, rad], got {motion_limit!r}")
    c_sec, c_glob, we = wave_coefficients(model, waves)
    q = np.zeros(6) if initial_motion is None else np.asarray(initial_motion, float).copy()
    qd = np.zeros(6) if initial_velocity is None else np.asarray(initial_velocity, float).copy()
    for name, v in (("initial_motion", q), ("initial_velocity", qd)):
        if v.shape != (6,) or not np.all(np.isfinite(v)):
            raise InputError(f"{name} must be 6 finite values [m, rad], got {v.tolist()!r}")
    out_q = np.zeros((n + 1, 6))
    out_qd = np.zeros((n + 1, 6))
    out_q[0], out_qd[0] = q, qd
    kern = np.ascontiguousarray(model.kernel)
    hist = np.zeros((kern.shape[0], 6))
    hpos = 0
    sd = _section_data(model, model.options.flags())
    b44 = np.array([model.options.roll_damping_linear, model.options.roll_damping_quadratic], dtype=float)
    lin = LinearTerms(m_lin=model.m_lin, b_inf=model.b_inf, c_lin=model.c_lin, c_soft=model.c_soft, b44=b44)
    start = 0
    while start < n:
        m = min(chunk, n - start)
        tt = (start + 0.5 * np.arange(2 * m + 1)) * dt
        ws = np.ascontiguousarray(_series(c_sec, we, tt))
        wg = np.ascontiguousarray(_series(c_glob, we, tt))
        if ramp_time > 0 and tt[0] < ramp_time:
            r = _ramp(tt, ramp_time)
            ws *= r[:, None, None]
            wg *= r[:, None]
        oq = np.zeros((m, 6))
        oqd = np.zeros((m, 6))
        try:
            with compiled_section():  # Ctrl-C is taken between two chunks
                hpos, done = integrate_chunk(q, qd, hist, hpos, kern, dt, m, ws, wg, lin, sd, oq, oqd, bound)
        except np.linalg.LinAlgError:  # a stage state turned non-finite inside a step (solve refuses it)
            raise SimulationDiverged(f"the nonlinear simulation diverged between t = {start * dt:.4g} and "
                                     f"{(start + m) * dt:.4g} s: a non-finite state; stopped, nothing "
                                     "written (check GM and the terms, or reduce dt)") from None
        if done < m:
            x = oq[done - 1]
            bad = [d for d in range(6) if not abs(x[d]) <= bound[d]] or list(range(6))
            what = ", ".join(f"{DOF_NAMES[d]} {x[d]:.3g} {'rad' if d >= 3 else 'm'} (bound {bound[d]:.3g})"
                             for d in bad)
            raise SimulationDiverged(f"the nonlinear simulation diverged at t = {(start + done) * dt:.4g} s: "
                                     f"{what}; stopped, nothing written (capsized, or an unstable loading: "
                                     "check GM and the terms, or reduce dt)")
        out_q[start + 1:start + 1 + m] = oq
        out_qd[start + 1:start + 1 + m] = oqd
        q, qd = oq[-1].copy(), oqd[-1].copy()
        start += m
        if progress is not None:
            progress(m)
    time = np.arange(n + 1) * dt
    zeta = waves.elevation(np.zeros(1), 0.0, 0.0)  # shape check only
    del zeta
    c0 = (np.asarray(waves.amplitude) * np.exp(1j * np.asarray(waves.phase))
          * np.exp(1j * np.asarray(waves.omega) ** 2 / model.g * model.reference_point[0]
                   * np.cos(np.asarray(waves.direction))))
    elev = _series(c0[:, None], we, time)[:, 0]
    if ramp_time > 0:
        elev = elev * _ramp(time, ramp_time)
    return NonlinearSimulation(time=time, motion=out_q, velocity=out_qd, wave_elevation=elev,
                               options=model.options)
