"""RAOs at the default Frank settings against a 240-panel reference on every grid frequency (issue 19).

The criterion of issue 19: the RAOs of the default 2-D settings (panels, spacing, the section-frequency
spline of :mod:`striptheory.strip.section_grid`) unchanged within 0.5 % of each response's peak against
240 panels solved at every frequency of the section grid. The reference keeps the panelling of that day
(``spacing="curvature"`` clustered at both ends of each piece, :data:`KEEL_COSINE_WEIGHT` = 1), so the
comparison also checks the change of the default spacing.

Cases: the PDStrip-sized Series 60 run (41 stations, 40 wave lengths lambda/L 0.3-3, headings 180, 135,
90, 45, 0 deg, Fn 0, 0.15, 0.3) and a Wigley III sweep subset (13 headings, 30 frequencies, Fn 0 and
0.3). Printed per case and DOF: max |RAO - RAO_ref| / max |RAO_ref|.

    python benchmarks/bench_rao_panels.py

Figures (2026-12-24, the defaults of 78 panels, the keel less clustered than the waterline): see
docs/sections_frank.md ("Ninth round").
"""

from __future__ import annotations

import warnings

import numpy as np

import striptheory.sections.panels as panels_module
from striptheory import compute_rao
from striptheory.api import _null_section
from striptheory.hull import load_hull
from striptheory.sections.solve import solve_sections

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
REFERENCE_PANELS = 240


def reference_solver(contours, omega, rho, g):
    """Frank with 240 panels, clustered at both ends of every piece (the spacing before issue 19's
    ninth round), every frequency solved."""
    a_max = max(c.area for c in contours)
    ok = [c.y.size >= 3 and c.area > 1e-6 * a_max for c in contours]
    saved = panels_module.KEEL_COSINE_WEIGHT
    panels_module.KEEL_COSINE_WEIGHT = 1.0
    try:
        solved = iter(solve_sections([c for c, k in zip(contours, ok, strict=True) if k], omega,
                                     method="frank", rho=rho, g=g, n_panels=REFERENCE_PANELS))
        return [next(solved) if k else _null_section(omega, rho, g, "frank") for k in ok]
    finally:
        panels_module.KEEL_COSINE_WEIGHT = saved


def cases():
    s60 = load_hull("hulls/series60_cb060")
    length = 25.5
    lam = np.linspace(0.3, 3.0, 40) * length
    yield "Series 60, PDStrip-sized", s60, None, dict(
        omega=np.sqrt(2 * np.pi * 9.81 / lam), wave_direction=np.radians([180, 135, 90, 45, 0]),
        forward_speed=np.array([0.0, 0.15, 0.3]) * np.sqrt(9.81 * length))
    wigley = load_hull("wigley:III")
    # bench_strip's loading with G lowered to 0.1 m above the keel (its own is unstable in roll)
    loading = {"mass": "displacement", "cog": [1.5, 0.0, 0.1], "radii_of_gyration": [0.1, 0.75, 0.75]}
    yield "Wigley III sweep subset", wigley, loading, dict(
        omega=np.linspace(2.0, 12.0, 30), wave_direction=np.radians(np.linspace(0, 180, 13)),
        forward_speed=np.array([0.0, 0.3]) * np.sqrt(9.81 * 3.0))


def main() -> None:
    print(f"RAOs at the defaults against {REFERENCE_PANELS} panels on every section-grid frequency: "
          "max |RAO - RAO_ref| / max |RAO_ref| per DOF (target 0.5 %)")
    worst = 0.0
    for name, hull, loading, kwargs in cases():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ours = compute_rao(hull, loading, **kwargs)
            ref = compute_rao(hull, loading, section_solver=reference_solver, n_section_solves=0, **kwargs)
        r, r0 = ours["RAO"].values, ref["RAO"].values
        errs = []
        for j, dof in enumerate(DOFS):
            peak = np.max(np.abs(r0[..., j]))
            errs.append((dof, float(np.max(np.abs(r[..., j] - r0[..., j])) / peak)))
        worst = max(worst, max(e for _, e in errs))
        print(f"  {name}: " + ", ".join(f"{d} {100 * e:.3f} %" for d, e in errs))
    print(f"worst {100 * worst:.3f} %: {'within' if worst <= 5e-3 else 'ABOVE'} the 0.5 % target")


if __name__ == "__main__":
    main()
