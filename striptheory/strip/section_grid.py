"""Fewer 2-D solves on a section frequency grid: solve on a coarse grid, fill in by a cubic spline.

The 2-D coefficients are needed on a grid of section frequencies: at forward speed 80 encounter
frequencies by default, uniform in sqrt(omega) (:func:`striptheory.api.section_frequency_grid`), which
the strip integration interpolates linearly; at zero speed the wave frequencies themselves (and the
low-frequency floor). a(omega), b(omega) and the radiation potentials are smooth functions of
sqrt(omega) (the irregular frequencies are removed by the lid, blended in smoothly), so each section is
solved on ``n_solve`` nodes uniform in sqrt(omega) between the grid's end points and carried to the
grid by a not-a-knot cubic spline in sqrt(omega) (:func:`striptheory.cubic.not_a_knot_matrix`), the
potentials with the same spline, so that the Haskind diffraction stays consistent with the radiation.

Each section is refined on its own and locally (nested, the solved nodes kept). The estimate is kept
per node: after the first level, at each node that the spline through every 2nd node skips (below). Where
it exceeds ``tol`` times the peak of any added-mass or damping curve (diagonal sway, heave, roll and
sway-roll), the two intervals next to that node, and next to every other node of the section above
:data:`REFINE_FRACTION` ``tol``, are halved: their midpoints are solved, and their
estimates are the deviations there of the spline through the nodes before, divided by
:data:`CUBIC_RATIO` (the halved spacing around them); and so on while the nodes stay fewer than the
grid points. On the PDStrip-sized Series 60 case 7 of 41 sections are refined, by a few midpoints each
where a whole halving solved 20 (1001 -> 917 section-frequency solves; the measured errors unchanged,
2.3e-3). Deviations at the new nodes of more than twice their parents' estimates (falling by less
than 4 per halving, against 8-16 for a smooth curve: a kink or an unresolved feature) send the
section to the full grid, as does an estimate still above ``tol``.
Every section starts on the ``n_solve`` nodes: until the refinement was local, a section whose grid
reached above nu = omega^2 max(B/2, T) / g = 12 started on the halved grid (41 nodes), because such
sections needed all 20 midpoints anyway; refined locally they need fewer (Wigley III sweep: 1599 ->
1287 section-frequency solves; 1135, with errors 9.1e-4 -> 9.8e-4 of the peaks, before the refinement
reached the nodes above REFINE_FRACTION tol). The choices depend
on the section and the grid only, so a section's coefficients do not depend on which sections are
solved together (with or without the progress bar).

A solver marked ``reuses_setups`` (the package's Frank solver, :func:`striptheory.api.default_section_solver`)
is called with a ``setups`` dict, in which it keeps each section's frequency-independent work (panels,
Rankine matrices, pair data: ~2 ms a section at 90 panels) from the first level to the refinements; the
entries of the sections that need no (further) refinement are dropped as soon as that is known, and the
dict is gone when the call returns. The refinement then solves the new nodes only: another solver is
given the first level's top frequency as well, so that it sees the same highest wave number (Frank
sizes its lid by it). Both give the same numbers, bit for bit.

The estimate is a posteriori at no extra solve: the spline through every 2nd node, compared with the
solved values at the nodes it skips, gives the error at twice the spacing; the spline's own error is
that divided by :data:`CUBIC_RATIO` = 8, not the asymptotic 2^4 = 16: on the grids of practice (Series
60 at Fn 0.3, Wigley III up to xi = omega^2 B / (2 g) = 19, 21-41 nodes) the curves are not yet in the
asymptotic range, and with 16 the estimate fell short of the error measured against every grid
frequency solved by up to 1.85 times (per section); with 8 it bracketed it in all (at 15-17 nodes not
even 8 did: hence 21; docs/strip_theory.md; found since: the S-175, two sections near the stern 1.2
times over their estimate at 3e-4 of the peak).
A higher-order interpolant (Floater-Hormann d = 3, AAA, Chebyshev polynomials, other node maps) was
measured and not adopted: fewer solves only with the error known in advance (61-74 % of today's
counts); with an estimate that brackets the measured errors, 77-83 % (docs/strip_theory.md).
Measured errors of the default (21 nodes, refined locally, tolerance 5e-3 of each curve's peak): Series 60
PDStrip-sized grid 2.3e-3, Wigley III full sweep 8e-4, Series 60 at zero speed 4e-4 (of each curve's
peak, largest over sections, curves and the potentials; tests/test_strip_section_grid.py).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from striptheory.cubic import not_a_knot_matrix

#: 2-D solves per section on the first (coarsest) level (odd: the error estimate uses every other node)
N_SECTION_SOLVES = 21
#: tolerated estimated spline error, as a fraction of each curve's peak
SPLINE_TOLERANCE = 5e-3
#: ratio of the error of the spline through every 2nd node to that of the full spline, as measured on
#: the section grids of practice (pre-asymptotic; a smooth curve's limit is 2^4 = 16): module docstring
CUBIC_RATIO = 8.0
_CURVES = ((0, 0), (1, 1), (2, 2), (0, 2))


def estimated_spline_error(s: np.ndarray, values: np.ndarray) -> float:
    """Estimated error of the cubic spline through ``(s, values[:, k, j])`` as a fraction of each curve's
    peak (largest over the curves of :data:`_CURVES`): the error of the spline through every 2nd node
    at the nodes it skips, divided by :data:`CUBIC_RATIO` (module docstring), the largest of the
    first level's per-node estimates of the solver (:func:`_node_errors_all`). ``s.size`` odd (both
    ends kept). Assumes smooth curves: at a kink the error falls only like the spacing, and the
    estimate is then too small by up to 4 times.
    """
    keep, skip = np.arange(0, s.size, 2), np.arange(1, s.size, 2)
    v = np.asarray(values)[:, None]  # (n, 1, 3, 3): one curve set
    sub = np.tensordot(_spline_matrix(s[keep], s[skip]), v[keep], axes=1)
    return float(np.max(_curve_deviation(v[skip], sub, v), initial=0.0)) / CUBIC_RATIO


def _same_nodes(sections: list) -> list[list[int]]:
    """Indices of ``sections`` grouped by identical frequency nodes (first appearance order)."""
    groups: dict[bytes, list[int]] = {}
    for i, h in enumerate(sections):
        groups.setdefault(np.asarray(h.omega, dtype=float).tobytes(), []).append(i)
    return list(groups.values())


def _curve_deviation(values_at, sub, peak_values) -> np.ndarray:
    """Per node (axis 0 of ``values_at``, (m, ..., 2, 3, 3): added mass and damping, any batch axes
    between): the largest deviation of ``sub`` (the spline's values there) from ``values_at`` over the
    curves of :data:`_CURVES`, each as a fraction of its peak over axis 0 of ``peak_values`` (0 for a
    zero curve); result (m, ...)."""
    out = np.zeros(values_at.shape[:-3])
    for k, j in _CURVES:
        peak = np.max(np.abs(peak_values[..., k, j]), axis=0)  # (..., 2)
        inv = np.where(peak > 0, 1.0 / np.where(peak > 0, peak, 1.0), 0.0)
        out = np.maximum(out, np.max(np.abs(sub[..., k, j] - values_at[..., k, j]) * inv, axis=-1))
    return out


def _node_errors_all(sections: list) -> list[np.ndarray]:
    """Per solved section (odd number of nodes): the estimated spline error at each node, as a fraction
    of each curve's peak (largest over the curves of :data:`_CURVES`): at the skipped nodes of the
    spline through every 2nd node, their deviation divided by :data:`CUBIC_RATIO`; 0 at the others and
    for a null section. The sections on the same nodes share one spline (their arrays stacked)."""
    out: list = [None] * len(sections)
    for group in _same_nodes(sections):
        s = np.sqrt(sections[group[0]].omega)
        keep = np.arange(0, s.size, 2)
        skip = np.arange(1, s.size, 2)
        both = np.stack([np.stack([sections[i].added_mass, sections[i].damping], axis=1) for i in group],
                        axis=1)  # (n, sections, 2, 3, 3)
        sub = np.tensordot(_spline_matrix(s[keep], s[skip]), both[keep], axes=1)
        dev = _curve_deviation(both[skip], sub, both) / CUBIC_RATIO  # (skipped, sections)
        for c, i in enumerate(group):
            e = np.zeros(s.size)
            if not sections[i].info.get("null_section"):
                e[skip] = dev[:, c]
            out[i] = e
    return out


def _new_node_errors(hs: list, ms: list, mat: np.ndarray) -> list[np.ndarray]:
    """Estimated spline error at the new nodes of each ``ms[c]`` (solved at midpoints between the nodes
    of ``hs[c]``; all ``hs`` on the same nodes, all ``ms`` on the same new ones): the deviation there of
    the spline through the nodes of ``hs[c]`` (``mat``: its matrix from those nodes to the new ones),
    divided by :data:`CUBIC_RATIO` (the halved spacing around them), as a fraction of each curve's peak
    over both (0 for a null section)."""
    out = []
    for h, m in zip(hs, ms, strict=True):
        if h.info.get("null_section"):
            out.append(np.zeros(m.omega.size))
            continue
        both_h = np.stack([h.added_mass, h.damping], axis=1)
        both_m = np.stack([m.added_mass, m.damping], axis=1)
        sub = np.tensordot(mat, both_h, axes=1)
        out.append(_curve_deviation(both_m, sub, np.concatenate((both_h, both_m))) / CUBIC_RATIO)
    return out


#: once a section's estimate exceeds the tolerance, the intervals next to every node whose estimate
#: exceeds this fraction of it are halved: next to a feature about one node spacing wide a node's
#: estimate can fall short of the spline's actual error there. Measured (a Gaussian bump of 0.05-2
#: times a damping curve, width 0.02-0.2 of the range, at 23 positions: 552 cases): halving only next
#: to nodes above the tolerance (1.0) missed it in 20 cases that the whole halving of the previous
#: version held (up to 3.7e-2); 0.25 in 3 (up to 9.2e-3), with fewer misses in all than the whole
#: halving (72 against 74, narrow bumps that defeat the estimate itself), at 917 instead of 887
#: solves on the PDStrip-sized case and 1287 instead of 1135 on the Wigley III sweep
REFINE_FRACTION = 0.25


def _bisected(sc: np.ndarray, errs: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midpoints of the intervals of the nodes ``sc`` next to a node whose estimate ``errs`` exceeds
    ``REFINE_FRACTION tol`` (ascending), for each the larger estimate of its two end nodes (its
    parents), and the mask of those intervals."""
    e = np.where(errs > REFINE_FRACTION * tol, errs, 0.0)
    parent = np.maximum(e[1:], e[:-1])  # interval (p - 1, p) or (p, p + 1) of a node p so marked
    cut = parent > 0.0
    return 0.5 * (sc[1:] + sc[:-1])[cut], parent[cut], cut


def _merged(h, m):
    """Section ``h`` with the solution ``m`` at further frequencies merged in (ascending), and the order
    that sorts ``h``'s then ``m``'s frequencies."""
    n = h.omega.size
    omega = np.concatenate((h.omega, m.omega))
    order = np.argsort(omega, kind="stable")
    info = {k: v for k, v in h.info.items() if not (isinstance(v, np.ndarray) and v.ndim and v.shape[0] == n)}
    return dataclasses.replace(h, omega=omega[order],
                               added_mass=np.concatenate((h.added_mass, m.added_mass))[order],
                               damping=np.concatenate((h.damping, m.damping))[order],
                               potential=np.concatenate((h.potential, m.potential))[order], info=info), order


def _splined_all(sections: list, omega: np.ndarray) -> list:
    """Sections (each solved on its coarse nodes) carried to ``omega`` by the cubic spline in sqrt(omega);
    those on the same nodes share one spline matrix (the spline of the identity), applied to each
    section's added mass, damping and potential (real and imaginary parts as columns): column by column
    the same spline as each alone, and each result written once (no stacked copy of all sections)."""
    s = np.sqrt(omega)
    out: list = [None] * len(sections)
    for group in _same_nodes(sections):
        nodes = sections[group[0]].omega
        mat = _spline_matrix(np.sqrt(nodes), s)
        info_skip = nodes.size
        for i in group:
            h = sections[i]
            shape = (s.size,) + h.added_mass.shape[1:]
            # each array splined on its own (the same matrix for every column), written once
            pot = _real_columns(h.potential)
            potential = mat @ pot
            if np.iscomplexobj(h.potential):
                potential = potential.view(complex)
            info = {k: v for k, v in h.info.items()
                    if not (isinstance(v, np.ndarray) and v.ndim and v.shape[0] == info_skip)}
            info["spline_from_omega"] = nodes.copy()
            out[i] = dataclasses.replace(
                h, omega=omega.copy(), added_mass=(mat @ h.added_mass.reshape(nodes.size, -1)).reshape(shape),
                damping=(mat @ h.damping.reshape(nodes.size, -1)).reshape(shape),
                potential=potential.reshape((s.size,) + h.potential.shape[1:]), info=info)
    return out


def _spline_matrix(nodes: np.ndarray, at: np.ndarray) -> np.ndarray:
    """(at.size, nodes.size) matrix ``M`` with ``M @ v`` = the not-a-knot cubic spline through
    ``(nodes, v)`` evaluated at ``at``, for any columns ``v``: the spline is linear in the data, so ``M``
    is the spline of the identity (built once for all columns). Numpy (:mod:`striptheory.cubic`, the
    same spline as scipy's ``CubicSpline`` to rounding, tests/test_cubic.py): ``scipy.interpolate``'s
    import would cost a small ``rao`` process ~0.2 s (docs/startup.md)."""
    return not_a_knot_matrix(nodes, at)


def _real_columns(v: np.ndarray) -> np.ndarray:
    """(n, m) real columns of an (n, ...) array: its values, or real and imaginary parts side by side."""
    v = np.ascontiguousarray(v)
    return (v.view(float) if np.iscomplexobj(v) else v.astype(float, copy=False)).reshape(v.shape[0], -1)


def spline_section_solver(solver: Callable, n_solve: int = N_SECTION_SOLVES, tol: float = SPLINE_TOLERANCE,
                          record: dict | None = None) -> Callable:
    """A section solver ``f(contours, omega, rho, g)`` that calls ``solver`` on ``n_solve`` frequencies
    uniform in sqrt(omega) between ``omega[0]`` and ``omega[-1]`` (``omega`` ascending), refines each
    section whose estimated error exceeds ``tol`` by halving its spacing next to the nodes above
    :data:`REFINE_FRACTION` ``tol`` while it has fewer nodes than ``omega``, solves the sections still
    above ``tol`` (or not smooth) on ``omega`` itself, and splines the others to ``omega`` (module
    docstring). Falls back to ``solver`` on ``omega`` when ``omega`` has no more than
    ``n_solve`` points. ``record`` (a dict) receives ``"solved_omega"`` (the first-level grid if any
    section was splined, else ``omega``), ``"spline_error"`` (the largest estimate of a splined section,
    or of the coarsest level if none was), ``"fallback_sections"`` (solved on the full grid),
    ``"refined_sections"`` (splined after refinement) and ``"section_solves"`` (section-frequency solves).
    A ``solver`` with the attribute ``reuses_setups`` set is called with ``setups=`` (a dict kept for
    the duration of one call: module docstring).
    """
    n_solve = int(n_solve) | 1  # odd
    reuse = bool(getattr(solver, "reuses_setups", False))

    def solve(contours, omega, rho, g):
        omega = np.asarray(omega, dtype=float)
        if omega.size <= n_solve or n_solve < 5:
            out = solver(contours, omega, rho, g)
            _note(record, omega, 0.0, solves=len(out) * omega.size)
            return out
        # a solver with ``reuses_setups`` (the package's Frank) keeps each section's frequency-independent
        # work here from the first level to its refinements (module docstring)
        setups: dict | None = {} if reuse else None

        def level_solver(cs, w):
            return solver(cs, w, rho, g, setups=setups) if reuse else solver(cs, w, rho, g)
        s = np.sqrt(omega)
        first = np.linspace(s[0], s[-1], n_solve)
        first[0], first[-1] = s[0], s[-1]
        nodes = [first] * len(contours)
        level: list = [None] * len(contours)
        solves = 0
        for size in sorted({n.size for n in nodes}):
            group = [i for i, n in enumerate(nodes) if n.size == size]
            for i, h in zip(group, level_solver([contours[i] for i in group], nodes[group[0]] ** 2),
                            strict=True):
                level[i] = h
            solves += len(group) * size
        # per node: the estimated error of the spline near it (the first level: the skipped nodes)
        node_errs = _node_errors_all(level)
        errs = [float(np.max(e)) if e.size else 0.0 for e in node_errs]
        first_errs = list(errs)
        refined = np.zeros(len(level), dtype=bool)
        rough = np.zeros(len(level), dtype=bool)
        while True:
            # in a section above tol, the intervals next to each node above REFINE_FRACTION tol are halved
            # (local refinement), unless that would reach the grid size (then the full grid, below)
            new = [_bisected(nodes[i], node_errs[i], tol) if errs[i] > tol and not rough[i] else None
                   for i in range(len(contours))]
            bad = [i for i, m in enumerate(new) if m is not None and nodes[i].size + m[0].size < omega.size]
            if setups:
                for i in set(range(len(contours))) - set(bad):  # done with: free its set-up
                    setups.pop(id(contours[i]), None)
            if not bad:
                break
            # the spline through a node set at all its midpoints, once per node set (the first
            # refinement of every section starts from the same nodes); a group takes its rows
            at_mid: dict = {}
            for key in dict.fromkeys(new[i][0].tobytes() + nodes[i].tobytes() for i in bad):
                group = [i for i in bad if new[i][0].tobytes() + nodes[i].tobytes() == key]
                sc, mid, cut = nodes[group[0]], new[group[0]][0], new[group[0]][2]
                if sc.tobytes() not in at_mid:
                    at_mid[sc.tobytes()] = _spline_matrix(np.sqrt(level[group[0]].omega),
                                                          np.sqrt((0.5 * (sc[1:] + sc[:-1])) ** 2))
                # the solver must see the same highest wave number as on the first level (Frank sizes its
                # lid by it): the kept set-up has it, otherwise the top frequency is solved again
                top = [] if reuse else [sc[-1]]
                extra = level_solver([contours[i] for i in group], np.append(mid, top) ** 2)
                solves += len(group) * (mid.size + len(top))
                extra = [_first_n(m, mid.size) for m in extra]
                ests = _new_node_errors([level[i] for i in group], extra, at_mid[sc.tobytes()][cut])
                for i, m, est in zip(group, extra, ests, strict=True):
                    old_errs = np.where(node_errs[i] > REFINE_FRACTION * tol, 0.0, node_errs[i])  # resolved
                    # the spline's deviation at the new nodes was estimated (before they were solved) by
                    # their parents' estimates; more than twice that (deviations falling by less than 4
                    # per halving, against 8-16 for a smooth curve): not smooth, the full grid (below)
                    rough[i] = bool(np.any(CUBIC_RATIO * est > 2.0 * new[i][1]))
                    level[i], order = _merged(level[i], m)
                    nodes[i] = np.concatenate((sc, mid))[order]
                    node_errs[i] = np.concatenate((old_errs, est))[order]
                    errs[i] = np.inf if rough[i] else float(np.max(node_errs[i]))
                    refined[i] = True
        # each section on its own: splined, or solved on the full grid if its estimate still exceeds tol,
        # so the result for a section does not depend on which others are solved in the same call
        # (an estimate that is not finite, from a section solution with a NaN, is not within tol)
        bad = [i for i, e in enumerate(errs) if not e <= tol]
        fine = iter(solver([contours[i] for i in bad], omega, rho, g) if bad else [])
        solves += len(bad) * omega.size
        keep = [i for i, e in enumerate(errs) if e <= tol]
        splined = iter(_splined_all([level[i] for i in keep], omega))
        out = [next(splined) if e <= tol else next(fine) for e in errs]
        splined = [e for e in errs if e <= tol]
        _note(record, first**2 if splined else omega,
              max(splined) if splined else max(first_errs, default=0.0), len(bad),
              refined=int(np.sum(refined & (np.array(errs) <= tol))), solves=solves)
        return out
    return solve


def _first_n(h, n: int):
    """Section ``h`` restricted to its first ``n`` frequencies (the per-frequency arrays)."""
    m = h.omega.size
    info = {k: v for k, v in h.info.items() if not (isinstance(v, np.ndarray) and v.ndim and v.shape[0] == m)}
    return dataclasses.replace(h, omega=h.omega[:n], added_mass=h.added_mass[:n], damping=h.damping[:n],
                               potential=h.potential[:n], info=info)


def _note(record: dict | None, solved: np.ndarray, err: float, fallback: int = 0, *, refined: int = 0,
          solves: int = 0) -> None:
    """Record the first-level grid if any section was splined (a strip model rebuilt with the same solver
    then makes the same per-section choices), the largest estimate, the number of sections refined and
    solved on the full grid instead, and the section-frequency solves."""
    if record is None:
        return
    prev = record.get("solved_omega")
    record["solved_omega"] = solved if prev is None or solved.size < prev.size else prev
    record["spline_error"] = max(record.get("spline_error", 0.0), err)
    record["fallback_sections"] = record.get("fallback_sections", 0) + fallback
    record["refined_sections"] = record.get("refined_sections", 0) + refined
    record["section_solves"] = record.get("section_solves", 0) + solves
