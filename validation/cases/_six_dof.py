"""Six-degree-of-freedom comparison at zero speed with a stored Capytaine result (Series 60, S-175).

Criteria (rows): heave and pitch RAOs within ``threshold`` (max_rel_peak over lambda/L 0.5-3) per
heading; roll RAO peak within ``roll_threshold`` and roll natural frequency within 5 %, with the same
linear roll damping (a fraction of critical, computed from the Capytaine coefficients) added on both
sides. Coefficients and wave forces of all six modes are plotted and their differences stored in the
JSON (not pass criteria: strip theory has no surge radiation and 2-D coefficients differ from 3-D at
low frequency by design).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..report import CaseResult, Markdown, Series, max_rel_peak, plot_panels
from . import _capytaine as cpt

DOFS = cpt.DOFS
LAMBDA_RANGE = (0.5, 3.0)
ROLL_ZETA = 0.05  # fraction of critical roll damping added on both sides
ROLL_FREQ_THRESHOLD = 0.05


def roll_natural_frequency(omega, a44, m44, c44) -> float:
    """omega with omega^2 (m44 + a44(omega)) = c44 (a44 interpolated linearly); nan if none."""
    f = omega**2 * (m44 + a44) - c44
    idx = np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    if c44 <= 0 or idx.size == 0:
        return float("nan")
    i = idx[0]
    return float(omega[i] - f[i] * (omega[i + 1] - omega[i]) / (f[i + 1] - f[i]))


def rao_on_grid(omega, a, b, f, m, c, b44, fine):
    """RAOs (n_fine, n_beta, 6) on ``fine`` from A, B (n_w, 6, 6), F (n_w, n_beta, 6) interpolated
    linearly (forces in magnitude and unwrapped phase)."""

    def lin(arr):
        flat = arr.reshape(arr.shape[0], -1)
        return np.stack([np.interp(fine, omega, col) for col in flat.T], axis=-1).reshape(
            (fine.size,) + arr.shape[1:]
        )

    ai, bi = lin(a), lin(b)
    mag, ph = np.abs(f), np.unwrap(np.angle(f), axis=0)
    fi = lin(mag) * np.exp(1j * lin(ph))
    out = np.empty(fi.shape, complex)
    for iw, w in enumerate(fine):
        bb = bi[iw].copy()
        bb[3, 3] += b44
        h = -w * w * (m + ai[iw]) - 1j * w * bb + c
        out[iw] = np.linalg.solve(h, fi[iw].T).T
    return out


def added_roll_damping(ref: cpt.CapytaineReference) -> float:
    """The linear roll damping added on both sides: ROLL_ZETA of critical from the reference's C44 and
    M44 + A44 at its roll natural frequency [N m s/rad]."""
    a_ref, _ = ref.coefficients()
    m, c = ref.mass_matrix, ref.stiffness
    wn = roll_natural_frequency(ref.omega, a_ref[:, 3, 3], m[3, 3], c[3, 3])
    a44n = np.interp(wn, ref.omega, a_ref[:, 3, 3]) if np.isfinite(wn) else a_ref[-1, 3, 3]
    return float(2 * ROLL_ZETA * np.sqrt(max(c[3, 3], 0.0) * (m[3, 3] + a44n)))


def compare_six_dof(
    res: CaseResult,
    md: Markdown,
    outdir: Path,
    hull,
    ref: cpt.CapytaineReference,
    label: str,
    threshold: float = 0.10,
    roll_threshold: float = 0.15,
    **options,
) -> dict:
    """Rows and plots for one hull against its Capytaine reference (Fn = 0)."""
    a_ref, b_ref = ref.coefficients()
    m, c = ref.mass_matrix, ref.stiffness
    wn = roll_natural_frequency(ref.omega, a_ref[:, 3, 3], m[3, 3], c[3, 3])
    b44 = added_roll_damping(ref)
    ds = cpt.our_dataset(hull, ref, b44_extra=b44, **options)
    a, b, f, rao = cpt.ours_arrays(ds)
    m_ours = ds["inertia_matrix"].transpose("influenced_dof", "radiating_dof").values
    c_ours = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    f_ref = ref.excitation()
    rao_ref = ref.rao(b44_extra=b44)
    lam = ref.lambda_over_L
    band = (lam >= LAMBDA_RANGE[0] - 1e-9) & (lam <= LAMBDA_RANGE[1] + 1e-9)
    k = ref.omega**2 / ref.info["g"]
    length = float(hull.lpp)
    data = {"lambda_over_L": lam, "omega": ref.omega, "b44_added": b44, "roll_zeta": ROLL_ZETA}
    md.p(
        f"Same loading on both sides ({ref.info['loading'].get('source', '')}; mass "
        f"{ref.info['loading']['mass_kg']:.6g} kg), reference point {ref.reference_point.tolist()} "
        f"(hydro frame). Added linear roll damping on both sides: B44 = {b44:.4g} N m s/rad = "
        f"{ROLL_ZETA:.0%} of critical from the Capytaine C44 and M44 + A44 at the roll natural frequency. "
        f"Capytaine mesh: {ref.info['mesh'].get('description', '')}, {ref.info['mesh'].get('panels_total')} "
        f"panels. Hydrostatics: C33 ours {c_ours[2, 2]:.5g} / Capytaine {c[2, 2]:.5g}; "
        f"C44 {c_ours[3, 3]:.5g} / "
        f"{c[3, 3]:.5g}; C55 {c_ours[4, 4]:.5g} / {c[4, 4]:.5g}; mass {m_ours[0, 0]:.6g} / {m[0, 0]:.6g}."
    )
    rao_panels, coef_panels, force_panels = [], [], []
    for ib, head in enumerate(ref.headings_deg):
        for dof in range(6):
            scale = k if dof >= 3 else np.ones_like(k)
            ours, theirs = np.abs(rao[:, ib, dof]) / scale, np.abs(rao_ref[:, ib, dof]) / scale
            rao_panels.append(
                {
                    "series": [
                        Series(lam, theirs, "Capytaine 3-D", "ko"),
                        Series(lam, ours, "striptheory", "-"),
                    ],
                    "xlabel": "lambda / L",
                    "xscale": "log",
                    "ylabel": f"|{DOFS[dof]}|/zeta_a" + (" / k" if dof >= 3 else ""),
                    "title": f"{label} beta={head:g}: {DOFS[dof]} RAO",
                }
            )
            fo, fr = np.abs(f[:, ib, dof]), np.abs(f_ref[:, ib, dof])
            force_panels.append(
                {
                    "series": [Series(lam, fr, "Capytaine", "ko"), Series(lam, fo, "striptheory", "-")],
                    "xlabel": "lambda / L",
                    "xscale": "log",
                    "ylabel": f"|F_{DOFS[dof]}| / zeta_a",
                    "title": f"{label} beta={head:g}: {DOFS[dof]} excitation",
                }
            )
            if np.max(fr[band]) > 0:
                data[f"excitation_{DOFS[dof]}_{head:g}_max_rel_peak"] = max_rel_peak(fo[band], fr[band])
            if dof in (2, 4) and not (dof == 4 and abs(head - 90) < 1e-6):
                err = max_rel_peak(ours[band], theirs[band])
                res.add(
                    f"{label} beta={head:g} {DOFS[dof].lower()} RAO",
                    "max_rel_peak",
                    err,
                    threshold,
                    note=f"lambda/L {LAMBDA_RANGE[0]}-{LAMBDA_RANGE[1]}",
                )
        if abs(np.sin(np.radians(head))) > 0.5 and np.isfinite(wn):
            fine = np.linspace(0.6 * wn, 1.4 * wn, 161)
            r_ours = rao_on_grid(ref.omega, a, b, f, m_ours, c_ours, b44, fine)[:, ib, 3]
            r_ref = rao_on_grid(ref.omega, a_ref, b_ref, f_ref, m, c, b44, fine)[:, ib, 3]
            p_ours, p_ref = np.max(np.abs(r_ours)), np.max(np.abs(r_ref))
            res.add(
                f"{label} beta={head:g} roll RAO peak",
                "rel",
                abs(p_ours - p_ref) / p_ref,
                roll_threshold,
                note=f"peak ours {p_ours:.4g}, Capytaine {p_ref:.4g} rad/m (B44 {ROLL_ZETA:.0%} crit. both)",
            )
            data[f"roll_peak_{head:g}"] = {
                "ours": p_ours,
                "capytaine": p_ref,
                "omega": fine,
                "rao_ours": np.abs(r_ours),
                "rao_capytaine": np.abs(r_ref),
            }
    wn_ours = roll_natural_frequency(ref.omega, a[:, 3, 3], m_ours[3, 3], c_ours[3, 3])
    if np.isfinite(wn):
        res.add(
            f"{label} roll natural frequency",
            "rel",
            abs(wn_ours - wn) / wn,
            ROLL_FREQ_THRESHOLD,
            note=f"omega_n ours {wn_ours:.4g}, Capytaine {wn:.4g} rad/s (C44/(I44+A44))",
        )
    wnd = ref.omega * np.sqrt(length / ref.info["g"])
    rho, vol = ref.info["rho"], ref.info["disp_volume_m3"]
    for dof in range(6):
        p = 2 if dof >= 3 else 0
        nd = rho * vol * length**p
        for kind, o, r, s in (("A", a, a_ref, 1.0), ("B", b, b_ref, np.sqrt(length / ref.info["g"]))):
            coef_panels.append(
                {
                    "series": [
                        Series(wnd, r[:, dof, dof] / nd * s, "Capytaine", "ko"),
                        Series(wnd, o[:, dof, dof] / nd * s, "striptheory", "-"),
                    ],
                    "xlabel": "omega sqrt(L/g)",
                    "ylabel": f"{kind}{dof + 1}{dof + 1} nd",
                    "title": f"{label}: {kind}{dof + 1}{dof + 1} / (rho V L^{p})",
                }
            )
            data[f"{kind}{dof + 1}{dof + 1}_max_rel_peak"] = (
                max_rel_peak(o[:, dof, dof], r[:, dof, dof]) if np.max(np.abs(r[:, dof, dof])) > 0 else None
            )
    for name, panels in (("rao", rao_panels), ("coefficients", coef_panels), ("excitation", force_panels)):
        png = plot_panels(
            Path(outdir) / f"{label}_{name}.png",
            panels,
            title=f"{label}: {name}",
            ncols=6 if name != "coefficients" else 4,
        )
        res.files.append(png)
        md.image(png, f"{label} {name}")
    data["_rao_ours"], data["_rao_ref"] = rao, rao_ref  # for callers; removed before writing JSON
    return data
