"""Series 60 CB = 0.60 at Fn = 0, all six modes, against Capytaine 3-D panel results.

Reference: Capytaine 3.0 (Ancellin and Dias 2019, J. Open Source Software 4(36), 1341) on a mesh of
the same hull (validation/capytaine/run_capytaine.py, results/series60_cb060.nc/.json). Criteria:
heave and pitch RAOs within 10 % over lambda/L 0.5-3; roll RAO peak within 15 % with the same linear
roll damping on both sides; roll natural frequency within 5 %.

Surge wave damping B11 (Newman's 3-D Haskind relation on the strip-theory surge exciting force,
striptheory.strip.surge): within 25 % for lambda/L >= 3, where both surge forces are Froude-Krylov
dominated and the G.I. Taylor diffraction term is the long-wave limit; over lambda/L 0.3-20 within 50 %
(expected to fail near lambda/L ~ 1, explained: the strip surge exciting force exceeds Capytaine's in head
seas by up to ~30 % and B11 goes as |X1|^2); the explanation itself is checked: B11 ours / Capytaine
within 15 % of |X1 ours / X1 Capytaine|^2 at 180 deg for lambda/L >= 0.8.

Causal surge added mass A11(omega) (Kramers-Kronig from B11, anchored at the package's 3-D double-body
panel A11(0) = 2594 kg, striptheory.bem3d; Capytaine's double body 2608 kg,
validation/capytaine/results/series60_double_body.json, checked to 3 %; the former Lamb anchor was
2131 kg): within 20 % for lambda/L >= 2.5 (observed +0.7 % to +14 %, the excess growing with omega from
our B11 excess; with the Lamb anchor it was -16.5 % to 0 %); the method itself is checked on Capytaine's own
pair (its B11 through the same Kramers-Kronig routine, anchored at 2608 kg, gives its A11 to 1 % for
omega <= 1.25 rad/s); over lambda/L 0.3-20 expected to fail (ours turns negative for lambda/L < 0.75,
the causal image of our B11 excess), explained.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..report import CaseResult, Markdown, finish, fmt, max_rel, max_rel_peak
from . import _capytaine as cpt
from ._shared import load_hull
from ._six_dof import LAMBDA_RANGE, added_roll_damping, compare_six_dof

NAME = "series60_capytaine"
DESCRIPTION = ("Series 60 CB=0.60, Fn=0, six modes vs Capytaine: heave/pitch RAO 10 %, roll peak 15 %, "
               "surge damping (Haskind) 25 % for lambda/L >= 3")
HEAVY = True
HULL = "series60_cb060"


def run(outdir: Path) -> CaseResult:
    outdir = Path(outdir)
    ref = cpt.load_reference(HULL)
    hull = load_hull(HULL)
    res = CaseResult(NAME, DESCRIPTION)
    md = Markdown("Series 60 CB = 0.60 at zero speed: striptheory vs Capytaine (six modes)")
    md.p("Hull `hulls/series60_cb060` (IIHR Series 60 CB = 0.60 geometry, see its README), Lpp = 25.5 m. "
         "Ours: compute_rao with Frank close-fit sections (defaults). Reference: Capytaine 3.0 3-D "
         "panel method (Ancellin and Dias 2019). Error measure `max_rel_peak` = max |ours - ref| / "
         "max |ref| over lambda/L 0.5-3; rotations divided by k. RAOs of Capytaine computed here from its "
         "A, B, F with the stated mass matrix and its hydrostatic stiffness.")
    data = compare_six_dof(res, md, outdir, hull, ref, HULL)
    rao_strip, rao_ref = data.pop("_rao_ours"), data.pop("_rao_ref")
    data["surge_damping"] = compare_surge_damping(res, md, hull, ref)
    data["surge_added_mass"] = compare_surge_added_mass(res, md, hull, ref)
    data["unified_theory"] = compare_unified_theory(res, md, hull, ref, rao_strip, rao_ref)
    return finish(res, md, outdir, data)


def compare_unified_theory(res: CaseResult, md: Markdown, hull, ref, rao_strip, rao_ref) -> dict:
    """Heave and pitch RAOs of ``theory="unified"`` (Newman's zero-speed unified theory,
    docs/unified_theory.md) against Capytaine, beside strip theory's, max_rel_peak over lambda/L 0.5-3;
    ``rao_strip``, ``rao_ref``: those of :func:`compare_six_dof` (the same loading and added roll
    damping)."""
    rao_unified = cpt.ours_arrays(cpt.our_dataset(hull, ref, b44_extra=added_roll_damping(ref),
                                                  theory="unified"))[3]
    raos = {"strip": rao_strip, "unified": rao_unified}
    lam = ref.lambda_over_L
    band = (lam >= LAMBDA_RANGE[0] - 1e-9) & (lam <= LAMBDA_RANGE[1] + 1e-9)
    k = ref.omega**2 / ref.info["g"]
    rows, out = [], {}
    for ib, head in enumerate(ref.headings_deg):
        for dof, name in ((2, "heave"), (4, "pitch")):
            scale = k if dof >= 3 else np.ones_like(k)
            theirs = np.abs(rao_ref[:, ib, dof])[band] / scale[band]
            err = {t: max_rel_peak(np.abs(r[:, ib, dof])[band] / scale[band], theirs)
                   for t, r in raos.items()}
            out[f"{name}_{head:g}"] = err
            rows.append((f"{head:g}", name, f"{err['strip']:.3f}", f"{err['unified']:.3f}"))
            res.add(f"{name} RAO {head:g} deg, unified theory", "max_rel_peak", err["unified"], 0.10)
    md.p("Heave and pitch RAOs with Newman's zero-speed unified theory (`theory=\"unified\"`, "
         "docs/unified_theory.md) beside strip theory's, max |ours - ref| / max |ref| over lambda/L 0.5-3:")
    md.table(["heading [deg]", "mode", "strip", "unified"], rows)
    return out


def compare_surge_damping(res: CaseResult, md: Markdown, hull, ref) -> dict:
    """B11(omega) ours (Haskind, striptheory.strip.surge) vs Capytaine, with the head-seas surge force."""
    ds = cpt.our_dataset(hull, ref, headings_deg=[180.0])
    _, b, f, _ = cpt.ours_arrays(ds)
    _, b_ref = ref.coefficients()
    head = int(np.argmin(np.abs(ref.headings_deg - 180.0)))
    ours, theirs = b[:, 0, 0], b_ref[:, 0, 0]
    x_ours, x_ref = np.abs(f[:, 0, 0]), np.abs(ref.excitation()[:, head, 0])
    lam = ref.lambda_over_L
    ratio = ours / theirs
    force2 = (x_ours / x_ref) ** 2
    long = lam >= 3.0
    res.add("surge wave damping B11, lambda/L >= 3", "max_rel", max_rel(ours[long], theirs[long]), 0.25,
            note=f"ratio ours/Capytaine {ratio[long].min():.3f}-{ratio[long].max():.3f}")
    res.add("surge wave damping B11, lambda/L 0.3-20", "max_rel", max_rel(ours, theirs), 0.5,
            note=f"ratio ours/Capytaine {ratio.min():.3f}-{ratio.max():.3f}",
            explanation="the strip surge exciting force (Froude-Krylov + G.I. Taylor term) exceeds "
                        "Capytaine's in head seas by up to ~30 % at lambda/L ~ 1 (no 3-D surge diffraction) "
                        "and B11 goes as |X1|^2 (next row)")
    expl = lam >= 0.8
    res.add("B11 ratio vs |X1 ratio|^2 (180 deg), lambda/L >= 0.8", "max_rel",
            max_rel(ratio[expl], force2[expl]), 0.15,
            note="the B11 difference is that of the exciting force (Haskind: B11 ~ |X1|^2)")
    md.h2("Surge wave damping (Newman's 3-D Haskind relation)")
    md.p("Ours: B11 = omega^3/(4 pi rho g^3) int |X1(theta)|^2 d theta with X1 the strip-theory surge "
         "exciting force (Froude-Krylov + G.I. Taylor term), see docs/strip_theory.md. Capytaine: its "
         "radiation damping. |X1| at 180 deg per unit wave amplitude.")
    cols = (ref.omega, lam, ours, theirs, ratio, x_ours, x_ref, force2)
    md.table(["omega [rad/s]", "lambda/L", "B11 ours [kg/s]", "B11 Capytaine [kg/s]", "ratio",
              "|X1| ours [N/m]", "|X1| Capytaine [N/m]", "(X ratio)^2"],
             [[fmt(w), fmt(lr, 3), fmt(o), fmt(t), fmt(r, 3), fmt(xo), fmt(xr), fmt(f2, 3)]
              for w, lr, o, t, r, xo, xr, f2 in zip(*cols, strict=True)])
    return {"omega": ref.omega, "lambda_over_L": lam, "b11_ours": ours, "b11_capytaine": theirs,
            "x1_head_ours": x_ours, "x1_head_capytaine": x_ref}


def _double_body_a11() -> float:
    import json

    path = Path(__file__).resolve().parents[1] / "capytaine" / "results" / "series60_double_body.json"
    return float(json.loads(path.read_text())["cases"]["series60"]["r1"]["added_mass"][0][0])


def compare_surge_added_mass(res: CaseResult, md: Markdown, hull, ref) -> dict:
    """Causal A11(omega) ours (striptheory.strip.surge.surge_radiation) vs Capytaine, and Capytaine's own
    Kramers-Kronig consistency through our routine."""
    from striptheory.strip.surge import kramers_kronig_added_mass

    ds = cpt.our_dataset(hull, ref, headings_deg=[180.0])
    a, _, _, _ = cpt.ours_arrays(ds)
    a_ref, b_ref = ref.coefficients()
    w = np.asarray(ref.omega, dtype=float)
    ours, theirs, b_cap = a[:, 0, 0], a_ref[:, 0, 0], b_ref[:, 0, 0]
    a0_3d = _double_body_a11()
    low = np.linspace(0.0, w[0], 12)[1:-1]
    high = w[-1] * 1.04 ** np.arange(1, 400)
    nu = np.concatenate([low, w, high])
    b_ext = np.concatenate([b_cap[0] * (low / w[0]) ** 7, b_cap, b_cap[-1] * (w[-1] / high) ** 2])
    kk_cap, kk_cap_inf = kramers_kronig_added_mass(nu, b_ext, w, a0_3d)
    lam = ref.lambda_over_L
    long = lam >= 2.5
    band = w <= 1.25
    res.add("Kramers-Kronig of Capytaine's B11 (A11(0) = 3-D double body) vs its A11, omega <= 1.25",
            "max_rel", max_rel(kk_cap[band], theirs[band]), 0.01,
            note=f"B11 continued as omega^-2 above {w[-1]:.2f} rad/s; implied A11(inf) {kk_cap_inf:.0f} kg")
    a0_ours = float(ds.attrs["surge_added_mass"])
    res.add("surge A11(0): panel double body (striptheory.bem3d) vs Capytaine omega = 0", "rel",
            abs(a0_ours / a0_3d - 1.0), 0.03,
            note=f"ours {a0_ours:.0f} kg ({ds.attrs.get('surge_added_mass_method', '?')}), Capytaine "
                 f"{a0_3d:.0f} kg")
    res.add("surge added mass A11(omega), lambda/L >= 2.5", "max_rel",
            max_rel(ours[long], theirs[long]), 0.20,
            note=f"anchor A11(0) {a0_ours:.0f} kg, 3-D double body (Capytaine) "
                 f"{a0_3d:.0f} kg; A11(inf) ours {float(ds.attrs['surge_added_mass_inf']):.0f} kg")
    res.add("surge added mass A11(omega), lambda/L 0.3-20", "max_rel", max_rel(ours, theirs), 0.25,
            note=f"ours {ours.min():.0f}-{ours.max():.0f} kg, "
                 f"Capytaine {theirs.min():.0f}-{theirs.max():.0f} kg",
            explanation="ours is the causal image of our B11, which peaks 1.6 x Capytaine's near "
                        "lambda/L = 0.9 (3-D-unaware strip surge force): above that peak the "
                        "Kramers-Kronig integral pulls A11 below A11(inf) and slightly negative (to "
                        "about -560 kg, 0.8 % of the mass); the same excess makes the A11 peak 18 % "
                        "high")
    md.h2("Causal surge added mass (Kramers-Kronig from B11)")
    md.p("Ours: A11(omega) = A11(0) + (2/pi) omega^2 PV int B11(nu) / (nu^2 (nu^2 - omega^2)) d nu with "
         "A11(0) the 3-D double-body panel value (docs/bem3d.md) and B11 the Haskind damping, see "
         "docs/strip_theory.md. "
         "'KK(Capytaine)': the same routine on Capytaine's B11, anchored at Capytaine's zero-frequency "
         f"double-body A11(0) = {a0_3d:.0f} kg.")
    md.table(["omega [rad/s]", "lambda/L", "A11 ours [kg]", "A11 Capytaine [kg]", "KK(Capytaine) [kg]"],
             [[fmt(x), fmt(lr, 3), fmt(o), fmt(t), fmt(k)]
              for x, lr, o, t, k in zip(w, lam, ours, theirs, kk_cap, strict=True)])
    return {"a11_ours": ours, "a11_capytaine": theirs, "a11_kk_of_capytaine": kk_cap,
            "a11_zero_3d": a0_3d, "a11_inf_kk_of_capytaine": kk_cap_inf}
