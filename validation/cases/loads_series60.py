"""Vertical bending moment amidships of the Series 60 CB = 0.60 at Fn = 0, head seas: strip-theory sea
loads (striptheory.loads) against a 3-D Capytaine 3.0 result obtained by integrating the linear pressure
over the hull panels forward of the cut (validation/capytaine/run_loads.py, stored in
validation/capytaine/results/series60_cb060_loads.json; a panel row ends exactly at the cut).
Two hydrodynamic theories: the default strip theory (STF) and Newman's zero-speed unified theory
(``compute_rao(theory="unified")``, striptheory.strip.unified, docs/unified_theory.md), which adds the
3-D interaction along the hull to the heave and pitch radiation and the vertical diffraction force.

Both use the hull's loading and the same kind of mass distribution (striptheory.loads.
default_mass_distribution: mass, LCG, kyy exact); the 3-D side takes its own RAOs (Capytaine's added
mass, damping, excitation, hydrostatics). Magnitudes are compared; the breakdown moves the 3-D phases
from the AP to the CG (the strip dataset's reference). Criterion of issue 14: within 10 % (the
unified-theory rows; the strip rows keep the method's own deviation on record, explained).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..report import CaseResult, Markdown, Series, finish, plot_panels
from ._shared import CAPYTAINE_DIR, G, load_hull, require

NAME = "loads_series60"
DESCRIPTION = "Series 60 Fn 0 head seas: vertical bending moment amidships, strip vs 3-D Capytaine pressure"
HEAVY = True
HULL = "series60_cb060"
REFERENCE = CAPYTAINE_DIR / "series60_cb060_loads.json"
AUDIT = "series60_cb060_loads_audit_*.json"      # mesh / lid / cut-split audit runs (lambda/L 0.8-1)
TOLERANCE = 0.10
PARTS = ("inertia", "radiation", "restoring", "froude_krylov", "diffraction")
DOFS = (("Surge", 0), ("Heave", 2), ("Pitch", 4))


def strip_vbm(hull, omega, x_cut, rao=None, theory="strip"):
    """Strip-theory vertical bending moment at ``x_cut`` (body axes) for each ``omega`` in the order
    given, the strip RAOs (n, 6) (CG phase), and the parts (dict of (n,) complex, contributions to the
    moment, :func:`striptheory.loads.sectional_loads` ``parts=True``). ``rao`` (n, 6): drive the load
    integration with these motions instead (a diagnostic, not in equilibrium). ``theory``: "strip"
    (STF) or "unified" (``compute_rao(theory="unified")``: Newman's zero-speed unified theory for
    heave, pitch and the vertical diffraction force, the sectional loads with the same corrections)."""
    compute_rao = require("striptheory.api", "compute_rao")
    loads = require("striptheory.loads")
    omega = np.asarray(omega, dtype=float)
    ds = compute_rao(hull, omega=omega, wave_direction=np.pi, forward_speed=0.0, theory=theory)
    pos = np.array([int(np.argmin(np.abs(ds["omega"].values - w))) for w in omega])  # not assumed sorted
    if rao is not None:
        data = ds["RAO"].values.copy()
        data[0, 0, pos] = rao
        ds = ds.copy()
        ds["RAO"] = ds["RAO"].copy(data=data)
    model = loads.dataset_strip_model(hull, ds)
    mass, cog, inertia, _ = loads._loading_of(ds)
    dist = loads.default_mass_distribution(mass, cog, inertia, float(model.x[0]), float(model.x[-1]))
    m, parts = loads.sectional_loads(model, ds, dist, [x_cut], axes="body", parts=True)
    return (m[0, 0, pos, 0, 4], ds["RAO"].values[0, 0, pos],
            {k: v[0, 0, pos, 0, 4] for k, v in parts.items()}, dist.rigid_body(x_cut, np.inf, x_cut), ds)


def _c(v):
    return complex(v[0], v[1])


def reference_arrays(ref, x_g):
    """3-D VBM (n,), RAOs (n, 6) and, if stored, parts and per-unit-motion parts (M_y), all moved to the
    CG phase reference (incident crest at x_G: multiply by exp(-i k x_G cos beta) = exp(i k x_G))."""
    res = ref["results"]
    k = np.array([r["omega"] ** 2 / G for r in res])
    ph = np.exp(1j * k * x_g)
    m3 = np.array([_c(r["vbm_amidships"]) for r in res]) * ph
    rao = np.zeros((len(res), 6), dtype=complex)
    for i, r in enumerate(res):
        for name, j in DOFS:
            rao[i, j] = _c(r["rao"][name]) * ph[i]
    parts = per_unit = None
    if all("parts_Fz_My" in r for r in res):
        parts = {}
        for key in ("inertia", "radiation", "froude_krylov", "diffraction"):
            parts[key] = np.array([_c(r["parts_Fz_My"][key][1]) for r in res]) * ph
        parts["restoring"] = np.array([_c(r["parts_Fz_My"]["hydrostatic"][1])
                                       + _c(r["parts_Fz_My"]["gravity"][1]) for r in res]) * ph
        per_unit = {name: {key: np.array([_c(r["per_unit_motion_Fz_My"][name][key][1]) for r in res])
                           for key in ("radiation", "hydrostatic", "inertia", "gravity")} for name, _ in DOFS}
    return m3, rao, parts, per_unit


def recombine(parts3, per_unit, rao):
    """The 3-D pressure integration driven by other motions ``rao`` (n, 6): parts (dict, M_y)."""
    out = {"froude_krylov": parts3["froude_krylov"], "diffraction": parts3["diffraction"],
           "radiation": 0, "restoring": 0, "inertia": 0}
    for name, j in DOFS:
        pu = per_unit[name]
        out["radiation"] = out["radiation"] + rao[:, j] * pu["radiation"]
        out["inertia"] = out["inertia"] + rao[:, j] * pu["inertia"]
        out["restoring"] = out["restoring"] + rao[:, j] * (pu["hydrostatic"] + pu["gravity"])
    return out


def sectional_table(md: Markdown, ref, hull, ds, omega, lam, x_g, n_groups: int = 10) -> None:
    """Vertical radiation force per unit length, per unit heave and per unit pitch at the CG, 3-D
    (panel rows, summed in groups of consecutive rows) against the strip sections (w^2 h33 s_z,
    integrated over the same x intervals), at the stored frequency nearest lambda/L = 0.9."""
    loads = require("striptheory.loads")
    i = int(np.argmin(np.abs(lam - 0.9)))
    r = ref["results"][i]
    model = loads.dataset_strip_model(hull, ds)
    w = omega[i]
    h33 = model.interpolate(model.h, np.array([w]))[0][:, 1, 1]
    x = model.x
    xf = np.linspace(x[0], x[-1], 20001)
    f_heave = np.interp(xf, x, (w**2 * h33).real) + 1j * np.interp(xf, x, (w**2 * h33).imag)
    f_pitch = -(xf - x_g) * f_heave
    rows = []
    st = np.array(r["sectional_Fz_stations"])
    length = np.diff(st)
    groups = np.array_split(np.arange(length.size), n_groups)
    keys = ("heave_s", "heave_3", "pitch_s", "pitch_3")
    tot = dict.fromkeys(keys, 0)
    for g in groups:
        lo, hi = st[g[0]], st[g[-1] + 1]
        sel = (xf >= lo) & (xf <= hi)
        vals = {}
        for key, f3 in (("heave", "radiation_Heave"), ("pitch", "radiation_Pitch")):
            d3 = np.array([_c(v) for v in r["sectional_Fz"][f3]])
            vals[key + "_3"] = np.sum(d3[g] * length[g])
            fs = f_heave if key == "heave" else f_pitch
            vals[key + "_s"] = np.trapezoid(fs[sel], xf[sel])
        for k2 in tot:
            tot[k2] = tot[k2] + vals[k2]
        rows.append((f"{lo:.2f}-{hi:.2f}", *(_kc(vals[k2]) for k2 in keys)))
    rows.append(("whole hull", *(_kc(tot[k2]) for k2 in keys)))
    md.p(f"Vertical radiation force on hull stretches, lambda/L = {lam[i]:.2f} [kN per m or rad of "
         "motion at the CG], strip sections (omega^2 h33 s_z) vs 3-D panel rows: where the pitch "
         "radiation differs.")
    md.table(["x from AP [m]", "per heave strip", "per heave 3-D", "per pitch strip", "per pitch 3-D"], rows)


def _kc(z):
    return f"{z.real / 1e3:.0f}{z.imag / 1e3:+.0f}i"


def run(outdir: Path) -> CaseResult:
    outdir = Path(outdir)
    ref = json.loads(REFERENCE.read_text())
    hull = load_hull(HULL)
    lam = np.array([r["lambda_over_L"] for r in ref["results"]])
    omega = np.array([r["omega"] for r in ref["results"]])
    k = omega**2 / G
    x_cut = float(ref["x_cut"])
    m_s, rao_s, parts_s, (m_f, cog_f, m6_f), ds = strip_vbm(hull, omega, x_cut)
    x_g = float(ds.attrs["reference_point"][0])
    m3, rao3, parts3, per_unit = reference_arrays(ref, x_g)
    m_strip, m3d = np.abs(m_s), np.abs(m3)
    # diagnostic 1: the strip load integration driven by the 3-D motions (not in equilibrium)
    m_mixed = np.abs(strip_vbm(hull, omega, x_cut, rao=rao3)[0])
    res = CaseResult(NAME, DESCRIPTION)
    md = Markdown("Sea loads: vertical bending moment amidships, Series 60, Fn = 0, head seas")
    md.p(__doc__.split("\n\n", 1)[1])
    iyy_f = m6_f[0, 4, 4] - m_f[0] * ((cog_f[0, 0] - x_cut) ** 2 + cog_f[0, 2] ** 2)
    f3 = ref.get("mass_forward_part", {})
    md.p(f"3-D reference: Capytaine {ref['capytaine']}, {ref['panels_half_hull']} panels per half hull "
         f"(refine {ref['refine']}), lid {ref.get('lid', True)}, "
         f"{ref.get('panels_straddling_cut_half_hull', 'n/a')} panels straddling the cut. Forward half: "
         f"strip mass {m_f[0]:.6g} kg, LCG {cog_f[0, 0]:.4f} m, own kyy {np.sqrt(iyy_f / m_f[0]):.4f} m; 3-D "
         f"{f3.get('mass_kg', ref['mass_forward_of_cut']):.6g} kg, LCG {f3.get('xg_m', float('nan')):.4f} m, "
         f"own kyy {f3.get('kyy_own_m', float('nan')):.4f} m (the same distribution; the 3-D total mass "
         f"is rho times the mesh volume, {ref['mass_kg']:.6g} kg, strip {float(ds.attrs['mass']):.6g} kg).")
    m_u, rao_u = strip_vbm(hull, omega, x_cut, theory="unified")[:2]
    m_unified = np.abs(m_u)
    peak = int(np.argmax(m3d))
    for i, lv in enumerate(lam):
        res.add(f"|M_y| amidships, unified theory, lambda/L = {lv:.2f}", "rel. error vs 3-D",
                abs(m_unified[i] / m3d[i] - 1), TOLERANCE,
                note=f"unified {m_unified[i]:.4g}, 3-D {m3d[i]:.4g} N m/m; heave RAO unified/3-D "
                     f"{abs(rao_u[i, 2] / rao3[i, 2]):.3f}, pitch {abs(rao_u[i, 4] / rao3[i, 4]):.3f}")
    res.add("peak |M_y| (3-D peak frequency), unified theory", "rel. error vs 3-D",
            abs(m_unified[peak] / m3d[peak] - 1), TOLERANCE)
    limit = ("strip theory's heave and pitch hydrodynamics: its A55 is 0.6-0.7 of the 3-D one at these "
             "frequencies (no interaction along the hull), a method limit; the unified theory's rows hold")
    for i, lv in enumerate(lam):
        res.add(f"|M_y| amidships, strip theory, lambda/L = {lv:.2f}", "rel. error vs 3-D",
                abs(m_strip[i] / m3d[i] - 1), TOLERANCE,
                note=f"strip {m_strip[i]:.4g}, 3-D {m3d[i]:.4g} N m/m; heave RAO strip/3-D "
                     f"{abs(rao_s[i, 2] / rao3[i, 2]):.3f}, pitch {abs(rao_s[i, 4] / rao3[i, 4]):.3f}",
                explanation=limit)
    m_mixed2 = (np.abs(sum(recombine(parts3, per_unit, rao_s).values())) if parts3
                else np.full(lam.size, np.nan))
    md.table(["lambda/L", "strip |M_y| [N m/m]", "unified |M_y| [N m/m]", "3-D |M_y| [N m/m]", "strip / 3-D",
              "unified / 3-D", "strip loads, 3-D motions / 3-D", "3-D pressure, strip motions / 3-D"],
             [(f"{a:.2f}", f"{b:.4g}", f"{u:.4g}", f"{c:.4g}", f"{b / c:.3f}", f"{u / c:.3f}", f"{f / c:.3f}",
               f"{g / c:.3f}")
              for a, b, u, c, f, g in zip(lam, m_strip, m_unified, m3d, m_mixed, m_mixed2, strict=True)])
    md.p("Motions at the CG (phase: incident crest at the CG), strip and 3-D:")
    md.table(["lambda/L", "heave strip", "heave 3-D", "pitch/k strip", "pitch/k 3-D", "surge strip",
              "surge 3-D"],
             [(f"{lam[i]:.2f}", *(f"{abs(z):.3f} at {np.degrees(np.angle(z)):.0f} deg" for z in
                                  (rao_s[i, 2], rao3[i, 2], rao_s[i, 4] / k[i], rao3[i, 4] / k[i],
                                   rao_s[i, 0], rao3[i, 0])))
              for i in range(lam.size)])
    data = {"lambda_over_L": lam, "vbm_strip": m_strip, "vbm_unified": m_unified, "vbm_3d": m3d,
            "vbm_strip_loads_3d_motions": m_mixed,
            "vbm_3d_pressure_strip_motions": m_mixed2}
    if parts3:
        mix = recombine(parts3, per_unit, rao_s)
        md.p("Breakdown of M_y [kN m/m, complex, CG phase]: contributions that add up to the moment "
             "(inertia of the forward half, radiation, restoring = hydrostatic change + turned weight/"
             "buoyancy, Froude-Krylov, diffraction). Columns: strip; 3-D pressure with the strip "
             "motions (isolates the load integration); 3-D.")
        rows = []
        for i in range(lam.size):
            for key in PARTS:
                rows.append((f"{lam[i]:.2f}", key, _kc(parts_s[key][i]), _kc(mix[key][i]),
                             _kc(parts3[key][i])))
            rows.append((f"{lam[i]:.2f}", "total", _kc(m_s[i]), _kc(sum(mix.values())[i]), _kc(m3[i])))
        md.table(["lambda/L", "part", "strip", "3-D pressure, strip motions", "3-D"], rows)
        for key in PARTS:
            data[f"part_{key}_strip"] = np.abs(parts_s[key])
            data[f"part_{key}_3d"] = np.abs(parts3[key])
        # which strip motion moves the 3-D moment: the 3-D integration with one motion replaced
        swap = {}
        for name, j in DOFS:
            r = rao3.copy()
            r[:, j] = rao_s[:, j]
            swap[name] = np.abs(sum(recombine(parts3, per_unit, r).values())) / m3d
        md.p("The 3-D pressure integration with the 3-D motions, one of them replaced by the strip one "
             "(ratio to the 3-D moment): which motion difference moves the moment.")
        md.table(["lambda/L", "strip surge", "strip heave", "strip pitch"],
                 [(f"{lam[i]:.2f}", *(f"{swap[n][i]:.3f}" for n, _ in DOFS)) for i in range(lam.size)])
        # radiation load per unit motion, strip vs 3-D (the forward half's hydrodynamic coefficients)
        unit = {}
        for name, j in DOFS:
            r = np.zeros((lam.size, 6), dtype=complex)
            r[:, j] = 1.0
            unit[name] = strip_vbm(hull, omega, x_cut, rao=r)[2]["radiation"]
        md.p("Radiation moment of the forward half per unit motion at the CG [kN m/m per m or rad/m], "
             "real part = omega^2 x added-mass moment, imaginary = omega x damping moment; strip vs 3-D "
             "(strip surge radiation acts on the axis z = 0 of the moment, no moment):")
        md.table(["lambda/L", "heave strip", "heave 3-D", "pitch strip", "pitch 3-D"],
                 [(f"{lam[i]:.2f}", _kc(unit["Heave"][i]), _kc(per_unit["Heave"]["radiation"][i]),
                   _kc(unit["Pitch"][i]), _kc(per_unit["Pitch"]["radiation"][i])) for i in range(lam.size)])
        if all("added_mass_SHP" in r for r in ref["results"]):
            a_s = ds["added_mass"].transpose("forward_speed", "wave_direction", "omega", "influenced_dof",
                                             "radiating_dof").values[0, 0]
            b_s = ds["radiation_damping"].transpose("forward_speed", "wave_direction", "omega",
                                                    "influenced_dof", "radiating_dof").values[0, 0]
            pos = [int(np.argmin(np.abs(ds["omega"].values - w))) for w in omega]
            rows = []
            for i, r in enumerate(ref["results"]):
                a3, b3 = np.array(r["added_mass_SHP"]), np.array(r["radiation_damping_SHP"])
                q = pos[i]
                rows.append((f"{lam[i]:.2f}", *(f"{c_s[q, m, n] / c3[u, v]:.3f}" for m, n, u, v in
                                                ((2, 2, 1, 1), (4, 4, 2, 2), (2, 4, 1, 2))
                                                for c_s, c3 in ((a_s, a3), (b_s, b3)))))
            md.p("Global coefficients about the CG, strip / 3-D (Capytaine, the same run):")
            md.table(["lambda/L", "A33", "B33", "A55", "B55", "A35", "B35"], rows)
    if all("sectional_Fz" in r for r in ref["results"]):
        sectional_table(md, ref, hull, ds, omega, lam, x_g)
    audit = sorted(CAPYTAINE_DIR.glob(AUDIT))
    if audit:
        rows = []
        for path in audit:
            a = json.loads(path.read_text())
            for r in a["results"]:
                rows.append((path.stem.split("_audit_")[1], a["panels_half_hull"], a.get("lid", True),
                             a.get("panels_straddling_cut_half_hull", "?"), f"{r['lambda_over_L']:.2f}",
                             f"{abs(_c(r['vbm_amidships'])):.5g}", f"{abs(_c(r['rao']['Heave'])):.4f}",
                             f"{abs(_c(r['rao']['Pitch'])):.4f}"))
        md.p("3-D audit runs (validation/capytaine/run_loads.py --tag _audit_...): mesh refinement, no lid, "
             "cut not on a panel boundary:")
        md.table(["run", "panels/half", "lid", "straddling", "lambda/L", "|M_y| [N m/m]", "|heave|",
                  "|pitch| [rad/m]"], rows)
    md.p("Audit (2026-12-24, docs/loads.md): the 3-D moment is mesh-converged to 0.5 % (450-3528 panels "
         "per half hull), insensitive to the lid and to splitting the panels at the cut, and closes over "
         "the whole hull; with the same "
         "motions the two load integrations agree in inertia, restoring and Froude-Krylov to 1 %. The "
         "14-21 % excess at lambda/L 0.6-1.0 comes from strip theory's pitch hydrodynamics (A55 0.6-0.7 "
         "of the 3-D one, the 3-D radiation force per unit pitch 1.5-1.7 times the strip one along the "
         "hull), through the motions and through the forward half's radiation moment: a method limit. "
         "Newman's zero-speed unified theory (theory='unified'), which adds that interaction to the heave "
         "and pitch radiation and the vertical diffraction force, brings A33, A35, A55, B33, B55 within "
         "2-8 % of the 3-D ones (tests/test_strip_unified.py) and the moment within the criterion.")
    png = plot_panels(outdir / "loads_series60.png",
                      [{"series": [Series(lam, m_strip, "strip theory (STF)", "o-"),
                                   Series(lam, m_unified, "unified theory (theory='unified')", "^-"),
                                   Series(lam, m3d, "3-D Capytaine pressure", "s--")],
                        "xlabel": "lambda / L", "ylabel": "|M_y| amidships [N m / m]",
                        "title": "Series 60, Fn 0, head seas"}], ncols=1)
    res.files.append(png)
    md.image(png, "vertical bending moment amidships")
    return finish(res, md, outdir, data)
