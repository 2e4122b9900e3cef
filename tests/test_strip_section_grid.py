"""Coarse 2-D solves with a cubic spline in sqrt(omega) (striptheory.strip.section_grid).

References: the closed-form sectional coefficients of ``strip_helpers.analytic_solver`` evaluated
directly on the fine grid; a kinked curve (not smooth, so the a-posteriori estimate must refuse the
spline); Frank solves at every grid frequency of a semicircle, a Lewis form and a Series 60 section with
a bilge (added mass, damping, potentials, beam-sea diffraction force); and compute_rao with every grid
frequency solved (n_section_solves=0), at forward speed and at zero speed.
"""

from __future__ import annotations

import numpy as np
import pytest
from strip_helpers import AnalyticHull, analytic_solver

from striptheory.api import compute_rao
from striptheory.strip.section_grid import (
    N_SECTION_SOLVES,
    SPLINE_TOLERANCE,
    estimated_spline_error,
    spline_section_solver,
)

RHO, G = 1025.0, 9.81


def _contours():
    return [c for _, c in AnalyticHull().underwater_sections()[::5]]


def test_spline_reproduces_smooth_coefficients_within_its_estimate():
    grid = np.linspace(np.sqrt(0.1), np.sqrt(4.0), 80) ** 2
    record: dict = {}
    splined = spline_section_solver(analytic_solver, 41, record=record)(_contours(), grid, RHO, G)
    direct = analytic_solver(_contours(), grid, RHO, G)
    assert record["solved_omega"].size == 41 and record["spline_error"] <= SPLINE_TOLERANCE
    for s, d in zip(splined, direct, strict=True):
        assert np.array_equal(s.omega, grid)
        for key in ("added_mass", "damping"):
            a, b = getattr(s, key), getattr(d, key)
            for k, j in ((0, 0), (1, 1), (2, 2), (0, 2)):
                err = np.max(np.abs(a[:, k, j] - b[:, k, j])) / np.max(np.abs(b[:, k, j]))
                assert err <= max(4.0 * record["spline_error"], 1e-9)
        # the potentials carry the same spline: h = -rho int phi n dl still holds on the fine grid
        h = -RHO * np.einsum("wjp,pk,p->wkj", s.potential, s.panel_normal, s.panel_length)
        assert np.allclose(h, s.added_mass + 1j * s.damping / grid[:, None, None], rtol=1e-3,
                           atol=1e-6 * np.max(np.abs(h)))


def test_the_estimate_refuses_a_kinked_curve_and_solves_the_full_grid():
    def kinked(contours, omega, rho, g):
        out = analytic_solver(contours, omega, rho, g)
        for h in out:
            h.damping[:, 1, 1] *= 1.0 + 3.0 * np.abs(omega - 0.5)  # a strong kink at 0.5 rad/s
        return out

    grid = np.linspace(np.sqrt(0.1), np.sqrt(4.0), 80) ** 2
    s = np.linspace(0.0, 1.0, 41)
    assert estimated_spline_error(s, np.sin(3 * s)[:, None, None] * np.ones((1, 3, 3))) < 1e-5
    record: dict = {}
    out = spline_section_solver(kinked, 41, record=record)(_contours(), grid, RHO, G)
    assert record["fallback_sections"] >= 1 and record["spline_error"] <= SPLINE_TOLERANCE
    ref = kinked(_contours(), grid, RHO, G)
    refused = [i for i, h in enumerate(out) if "spline_from_omega" not in h.info]
    assert len(refused) == record["fallback_sections"]
    # the sections the estimate refused are those solved on the full grid, bit for bit
    assert all(np.array_equal(out[i].damping, ref[i].damping) for i in refused)


@pytest.mark.parametrize("method", ["frank"])
def test_compute_rao_with_coarse_solves_matches_every_frequency_solved(method):
    hull = AnalyticHull(n_stations=11)
    kw = dict(omega=np.linspace(0.3, 1.4, 12), wave_direction=np.radians([180.0, 120.0, 60.0]),
              forward_speed=[0.0, 6.0], method=method, roll_damping={"ikeda": False},
              n_section_frequencies=60)
    coarse = compute_rao(hull, None, **kw)
    full = compute_rao(hull, None, n_section_solves=0, **kw)
    assert coarse.attrs["section_omega_solved"].size == N_SECTION_SOLVES
    assert full.attrs["section_omega_solved"].size == 60
    for dof in range(6):
        r, r0 = coarse.RAO.values[..., dof], full.RAO.values[..., dof]
        assert np.max(np.abs(r - r0)) <= 2e-3 * np.max(np.abs(r0)) + 1e-12


def test_each_section_decides_on_its_own_so_solving_together_or_apart_agrees():
    """One section's curve is kinked (its estimate refuses the spline), the others are smooth: the
    kinked one is solved on the full grid, the others splined, and solving them in one call or one by
    one (as with the progress bar) gives the same numbers (review r5: one section's refusal used to
    send every section of the call to the full grid)."""
    def one_kinked(contours, omega, rho, g):
        out = analytic_solver(contours, omega, rho, g)
        for c, h in zip(contours, out, strict=True):
            if c is kinked_contour:
                h.damping[:, 1, 1] *= 1.0 + 10.0 * np.abs(omega - 0.5)
        return out

    contours = _contours()
    kinked_contour = contours[1]
    grid = np.linspace(np.sqrt(0.1), np.sqrt(4.0), 80) ** 2
    record: dict = {}
    together = spline_section_solver(one_kinked, 41, record=record)(contours, grid, RHO, G)
    apart = [spline_section_solver(one_kinked, 41)([c], grid, RHO, G)[0] for c in contours]
    assert record["fallback_sections"] == 1 and record["solved_omega"].size == 41
    for a, b in zip(together, apart, strict=True):
        assert np.array_equal(a.added_mass, b.added_mass) and np.array_equal(a.damping, b.damping)
    assert "spline_from_omega" not in together[1].info
    assert all("spline_from_omega" in h.info for i, h in enumerate(together) if i != 1)


# --- the default coarse grid against Frank solves at every grid frequency --------------------------

def _frank_sections():
    """A semicircle (B/T 2), a Lewis form (B/T 2.5, sigma 0.9) and the Series 60 CB 0.60 midship section
    (41 stations, the 21st: flat bottom, round bilge; B/T 2.5), all with the package's Frank defaults."""
    from section_shapes import semicircle

    from striptheory.hull import load_hull
    from striptheory.sections.lewis import lewis_contour

    s60 = load_hull("hulls/series60_cb060").underwater_sections()[20][1]
    return [semicircle(1.0, n=81), lewis_contour(1.25, 1.0, 0.9, n=81), s60]


def _grid(b, xi_top, n=80, xi_floor=0.0025):
    """``n`` frequencies uniform in sqrt(omega) from xi = omega^2 B / (2 g) = ``xi_floor`` to ``xi_top``
    (as striptheory.api.section_frequency_grid: xi 0.0025 is the default floor of the widest section)."""
    w = np.sqrt(2 * G * np.array([xi_floor, xi_top]) / b)
    return np.linspace(np.sqrt(w[0]), np.sqrt(w[1]), n) ** 2


def _curve_errors(a, d):
    """Largest deviation of each added-mass and damping curve (sway, heave, roll, sway-roll), of each
    mode's potential and of the beam-sea diffraction force of ``a`` from ``d``, as a fraction of the
    curve's peak in ``d``."""
    from striptheory.sections.excitation import beam_wave_force

    out = {}
    for key in ("added_mass", "damping"):
        for k, j in ((0, 0), (1, 1), (2, 2), (0, 2)):
            ref = getattr(d, key)[:, k, j]
            out[f"{key}{k}{j}"] = np.max(np.abs(getattr(a, key)[:, k, j] - ref)) / np.max(np.abs(ref))
    for m in range(3):
        ref = d.potential[:, m]
        out[f"potential{m}"] = np.max(np.abs(a.potential[:, m] - ref)) / np.max(np.abs(ref))
    fa, fd = beam_wave_force(a)[1], beam_wave_force(d)[1]
    for m in range(3):
        out[f"diffraction{m}"] = np.max(np.abs(fa[:, m] - fd[:, m])) / np.max(np.abs(fd[:, m]))
    return out


@pytest.mark.parametrize("xi_top", [8.0, 19.0], ids=["series60-grid", "wigley-sweep-grid"])
def test_default_coarse_grid_holds_its_tolerance_against_every_frequency_solved(xi_top):
    """Every curve of every section within SPLINE_TOLERANCE (5e-3) of its peak and within the recorded
    estimate, against Frank solved at all 80 grid frequencies; the forward-speed grids of the PDStrip-sized
    Series 60 case (xi up to 8: the semicircle splined from 21 nodes, the Lewis form and the Series 60
    section refined locally) and of the Wigley III sweep (xi up to 19)."""
    from striptheory.api import default_section_solver

    frank = default_section_solver("frank")
    contours = _frank_sections()
    grid = _grid(2.0, xi_top)
    record: dict = {}
    splined = spline_section_solver(frank, record=record)(contours, grid, RHO, G)
    direct = frank(contours, grid, RHO, G)
    assert record["fallback_sections"] == 0  # all three splined
    assert record["refined_sections"] >= 1  # the Lewis form and the Series 60 section, refined locally
    assert record["section_solves"] < 0.4 * len(contours) * grid.size  # (whole halvings: 0.43-0.51)
    for s, d in zip(splined, direct, strict=True):
        assert "spline_from_omega" in s.info
        errs = _curve_errors(s, d)
        worst = max(errs, key=errs.get)
        assert errs[worst] <= min(SPLINE_TOLERANCE, record["spline_error"]), (d.info, worst, errs[worst])


def test_zero_speed_wave_frequencies_are_splined_within_tolerance():
    """The zero-speed grid is the wave frequencies (here 41, uniform in wavelength, with the floor):
    21 solves per section, every curve within the tolerance against all 42 solved."""
    from striptheory.api import default_section_solver

    frank = default_section_solver("frank")
    contours = _frank_sections()
    lam = np.linspace(0.3, 3.0, 41) * 12.0  # wave lengths of a 12 m long body, B 2 m
    grid = np.unique(np.concatenate([np.sqrt(2 * np.pi * G / lam), _grid(2.0, 1.0)[:1]]))
    record: dict = {}
    splined = spline_section_solver(frank, record=record)(contours, grid, RHO, G)
    direct = frank(contours, grid, RHO, G)
    assert record["solved_omega"].size == N_SECTION_SOLVES and record["fallback_sections"] == 0
    for s, d in zip(splined, direct, strict=True):
        errs = _curve_errors(s, d)
        assert max(errs.values()) <= SPLINE_TOLERANCE, errs


@pytest.mark.parametrize("speeds", [[0.0, 0.15, 0.3], [0.0]], ids=["forward-speed", "zero-speed"])
def test_series60_raos_with_the_default_coarse_grid_match_every_frequency_solved(speeds):
    """Issue 19: the RAOs of the Series 60 (41 stations; the PDStrip-sized case, fewer wave lengths and
    headings) with the default coarse 2-D grid within 0.1 % of each DOF's peak of those with every grid
    frequency solved."""
    from striptheory.hull import load_hull

    hull = load_hull("hulls/series60_cb060")
    length = 25.5
    lam = np.linspace(0.3, 3.0, 30) * length  # zero speed: the grid is these and the floor (> 21)
    kw = dict(omega=np.sqrt(2 * np.pi * G / lam), wave_direction=np.radians([180.0, 135.0, 90.0]),
              forward_speed=np.array(speeds) * np.sqrt(G * length), roll_damping={"ikeda": False})
    coarse = compute_rao(hull, None, **kw)
    full = compute_rao(hull, None, n_section_solves=0, **kw)
    assert coarse.attrs["section_omega_solved"].size == N_SECTION_SOLVES
    assert full.attrs["section_omega_solved"].size == full.attrs["section_omega"].size
    for dof in range(6):
        r, r0 = coarse.RAO.values[..., dof], full.RAO.values[..., dof]
        assert np.max(np.abs(r - r0)) <= 1e-3 * np.max(np.abs(r0)), dof


def test_refined_and_splined_sections_agree_solved_together_or_apart():
    """Both paths (splined from 21 nodes, refined locally) in one call give the same numbers as each
    section in its own call (as with the progress bar)."""
    from striptheory.api import default_section_solver

    frank = default_section_solver("frank")
    contours = _frank_sections()
    grid = _grid(2.0, 8.0)
    together = spline_section_solver(frank)(contours, grid, RHO, G)
    for c, t in zip(contours, together, strict=True):
        a = spline_section_solver(frank)([c], grid, RHO, G)[0]
        assert np.array_equal(a.added_mass, t.added_mass) and np.array_equal(a.potential, t.potential)
        assert np.array_equal(a.info["spline_from_omega"], t.info["spline_from_omega"])
    # splined from 21 nodes; refined locally (midpoints next to the nodes above the tolerance only)
    sizes = [t.info["spline_from_omega"].size for t in together]
    assert sizes[0] == 21 and all(21 < n < 41 for n in sizes[1:]), sizes


def test_refinement_with_kept_setups_is_bit_identical_to_solving_afresh():
    """The package's Frank solver keeps each section's frequency-independent work from the first level
    to its refinements (``reuses_setups``): the splined sections must equal, bit for bit, those of the
    same solver called without it (every call panels and sets up each section anew, the refinement
    solving the first level's top frequency again), with the same refinement choices."""
    from striptheory.api import default_section_solver
    from striptheory.sections.lewis import lewis_contour

    frank = default_section_solver("frank")
    assert frank.reuses_setups

    def afresh(contours, omega, rho, g):
        return frank(contours, omega, rho, g)

    contours = [lewis_contour(1.0, 0.6, s, n=30, name=f"lewis {s}") for s in (0.7, 0.9)]
    grid = np.linspace(np.sqrt(0.2), np.sqrt(6.0), 40) ** 2
    records: list = [{}, {}]
    kept = spline_section_solver(frank, 5, tol=1e-5, record=records[0])(contours, grid, RHO, G)
    fresh = spline_section_solver(afresh, 5, tol=1e-5, record=records[1])(contours, grid, RHO, G)
    assert records[0]["refined_sections"] + records[0]["fallback_sections"] == len(contours)  # refined
    assert records[0]["section_solves"] < records[1]["section_solves"]  # no top frequency solved again
    for a, b in zip(kept, fresh, strict=True):
        for name in ("omega", "added_mass", "damping", "potential", "added_mass_inf"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), name


@pytest.mark.parametrize("position", [0.45, 0.5, 0.591])
def test_local_refinement_adds_nodes_only_near_a_bump_and_holds_the_tolerance(position):
    """A smooth but narrow bump in one section's heave damping (+50 %, a Gaussian in sqrt(omega) of width
    1.2 node spacings of the first level): the estimate of the 21-node spline exceeds the tolerance
    there, so that section is refined; the new nodes must lie next to the bump only (fewer than the 20
    midpoints of a whole halving), and the splined curves must be within the tolerance of the closed
    form evaluated on the grid (the reference). The other sections, smooth, stay on the 21 nodes.
    At 0.5 and 0.591 of the range (a bump on a node, and between) the neighbours of the refined nodes
    estimate just under the tolerance while their actual error is above it: refining only next to
    nodes above the tolerance left 6.8e-3 and 1.05e-2 there (REFINE_FRACTION = 1)."""
    grid = np.linspace(np.sqrt(0.1), np.sqrt(2.0), 80) ** 2  # (no section starts on 41 nodes)
    s0, s1 = np.sqrt(grid[0]), np.sqrt(grid[-1])
    centre, width = s0 + position * (s1 - s0), 0.06 * (s1 - s0)  # first-level spacing 0.05 (s1 - s0)

    def bumped(contours, omega, rho, g):
        out = analytic_solver(contours, omega, rho, g)
        bump = 1.0 + 0.5 * np.exp(-(((np.sqrt(omega) - centre) / width) ** 2))
        for c, h in zip(contours, out, strict=True):
            if c is target:
                h.damping[:, 1, 1] *= bump
        return out

    contours = _contours()
    target = contours[2]
    record: dict = {}
    out = spline_section_solver(bumped, record=record)(contours, grid, RHO, G)
    direct = bumped(contours, grid, RHO, G)
    assert all(h.info["spline_from_omega"].size == N_SECTION_SOLVES for i, h in enumerate(out) if i != 2)
    if position == 0.45:  # (at 0.591 the refined section's deviations fall too slowly: the full grid)
        assert record["fallback_sections"] == 0 and record["refined_sections"] == 1
        nodes = np.sqrt(out[2].info["spline_from_omega"])
        first = np.linspace(s0, s1, N_SECTION_SOLVES)
        added = np.setdiff1d(np.round(nodes, 12), np.round(first, 12))
        assert 0 < added.size < N_SECTION_SOLVES - 1
        assert np.all(np.abs(added - centre) < 4.0 * width), (added - centre) / width
    for s, d in zip(out, direct, strict=True):
        for key in ("added_mass", "damping"):
            for k, j in ((0, 0), (1, 1), (2, 2), (0, 2)):
                ref = getattr(d, key)[:, k, j]
                err = np.max(np.abs(getattr(s, key)[:, k, j] - ref)) / np.max(np.abs(ref))
                assert err <= SPLINE_TOLERANCE, (key, k, j, err)


def test_a_section_solution_with_a_nan_goes_to_the_full_grid():
    """A NaN in one section's damping makes its error estimate NaN, which is not within the tolerance:
    that section is solved on the full grid (where the NaN stays for the caller's checks), the others
    are splined as usual (a NaN estimate used to desynchronise the two result lists: StopIteration)."""
    grid = np.linspace(np.sqrt(0.1), np.sqrt(2.0), 80) ** 2
    contours = _contours()

    def with_nan(cs, omega, rho, g):
        out = analytic_solver(cs, omega, rho, g)
        for c, h in zip(cs, out, strict=True):
            if c is contours[1]:
                h.damping[omega.size // 2, 1, 1] = np.nan
        return out

    record: dict = {}
    out = spline_section_solver(with_nan, record=record)(contours, grid, RHO, G)
    assert record["fallback_sections"] == 1
    assert out[1].omega.size == grid.size and "spline_from_omega" not in out[1].info
    assert all("spline_from_omega" in h.info for i, h in enumerate(out) if i != 1)
