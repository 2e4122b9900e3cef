"""``striptheory rao HULL``: strip-theory RAOs of a hull, written as a Capytaine-style netCDF file."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from striptheory.commands._options import check_headings, parse_values, require_positive
from striptheory.conventions import DOF_NAMES, GRAVITY
from striptheory.errors import InputError

NAME = "rao"
HELP = "strip-theory RAOs (6 DOF) of a hull for speeds, headings and wave frequencies -> netCDF"
#: largest Froude number U / sqrt(g Lpp) accepted: far beyond planing speeds, where strip theory has no
#: meaning; a larger value is a unit slip (or an overflow of the encounter frequencies)
FROUDE_MAX = 3.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="hull folder, hull.toml, sections file, mesh, the name of an embedded "
                        "hull (series60_cb060; see `striptheory hulls`), wigley:III or barge:L=,B=,T=")
    parser.add_argument("--loading", help="loading TOML ([loading], optional [roll_damping]); "
                        "default: the hull's [loading]")
    speed = parser.add_mutually_exclusive_group()
    speed.add_argument("--speeds", help="forward speeds [m/s], e.g. 0,5 (default 0)")
    speed.add_argument("--froude", help="Froude numbers U/sqrt(g Lpp), e.g. 0.2,0.3")
    parser.add_argument("--headings", default="0,30,60,90,120,150,180",
                        help="wave directions beta [deg], 180 = head seas, 90 = beam seas from starboard "
                             "(default 0,30,...,180), e.g. 180,135,90")
    freq = parser.add_mutually_exclusive_group()
    freq.add_argument("--omega", help="wave frequencies [rad/s]: start:stop:n or a list a,b,c "
                      "(default: 50 evenly spaced in omega, wavelength/Lpp from 5 to 0.25)")
    freq.add_argument("--wavelength-ratio", help="wavelength/Lpp values: start:stop:n or a list")
    parser.add_argument("--method", choices=("frank", "lewis"), default="frank", help="2-D section method")
    parser.add_argument("--speed-terms", choices=("stf", "gb"), default="stf",
                        help="forward-speed terms: Salvesen-Tuck-Faltinsen or Gerritsma-Beukelman")
    parser.add_argument("--theory", choices=("strip", "unified"), default="strip",  # api.THEORIES (not
                        # imported: a command module loads nothing heavy before run())
                        help="strip theory, or at zero speed in deep water Newman's unified theory for "
                             "heave, pitch and the vertical wave forces (3-D interaction along the hull; "
                             "docs/unified_theory.md)")
    lin = parser.add_mutually_exclusive_group()
    lin.add_argument("--roll-amplitude", type=float, metavar="DEG",
                     help="roll amplitude [deg] at which the amplitude-dependent roll damping (Ikeda, "
                          "quadratic) is linearised (default 10, or the loading TOML's)")
    lin.add_argument("--wave-amplitude", type=float, metavar="M",
                     help="linearise the roll damping for this wave amplitude [m] instead (iterated on "
                          "the roll response; scale it to the ship: a wave of steepness 1/50 at the roll "
                          "resonance is lambda/100)")
    parser.add_argument("--rho", type=float, help="water density [kg/m^3] (default: the hull's)")
    parser.add_argument("--reference-point", metavar="X,Y,Z",
                        help="point the motions and forces refer to [m]: x from the AP, y to port, z from "
                             "the BASELINE, as the loading's cog (default: the CG)")
    parser.add_argument("--section-frequencies", type=int, default=80,
                        help="size of the 2-D frequency grid used when some speed > 0 (default 80)")
    parser.add_argument("--surge-damping", choices=("haskind", "none"), default="haskind",
                        help="surge radiation: 'haskind' (B11 by Newman's Haskind relation, A11(omega) by "
                             "Kramers-Kronig; default) or 'none' (constant A11(0), no surge wave damping)")
    parser.add_argument("--surge-zero-frequency", choices=("panel", "lamb"), default="panel",
                        help="A11(0): 3-D double-body panel solve ('panel', default) or Lamb's spheroid")
    parser.add_argument("--water-depth", type=float, default=float("inf"), metavar="H",
                        help="water depth [m] (default inf, deep water); must exceed the draught; finite: "
                             "finite-depth waves and 2-D sections (Frank with the finite-depth Green "
                             "function; lewis: its Lewis forms through it) (docs/finite_depth.md)")
    parser.add_argument("-o", "--output", help="output netCDF (default <hullname>_rao.nc)")
    parser.add_argument("--radiation-output", metavar="RAD.nc",
                        help="also write the added mass and damping on ENCOUNTER frequencies (the --omega "
                             "values) at the one forward speed given: the --radiation-file of `export` and "
                             "`simulate` at forward speed")
    parser.add_argument("--quiet", action="store_true", help="no progress bar or summary")


def default_output(spec: str, hull_name: str) -> Path:
    p = Path(spec)
    stem = p.name if p.is_dir() else (p.stem if p.suffix else re.sub(r"[^A-Za-z0-9]+", "_", spec).strip("_"))
    if p.name == "hull.toml":
        stem = p.parent.name
    return Path(f"{stem or re.sub(r'[^A-Za-z0-9]+', '_', hull_name)}_rao.nc")


def summary(ds) -> str:
    import numpy as np

    from striptheory.api import natural_periods

    a = ds.attrs
    lines = [f"{a.get('hull_name', '')}: draught {a['draught']:.4g} m, mass {a['mass']:.5g} kg, "
             f"{a['n_stations']} stations, {a['section_method']}, speed terms {a['speed_terms']}, "
             f"theory {a.get('theory', 'strip')}, "
             f"roll damping {a['roll_damping_model']}"]
    ref = np.ravel(a.get("reference_point", [np.nan] * 3)).astype(float)
    lines.append(f"reference point x {ref[0]:.4g} m from AP, y {ref[1]:.4g} m, z {ref[2]:.4g} m from the "
                 f"waterline; rho {float(ds['rho']):g} kg/m^3" if "rho" in ds.coords else "")
    tn = natural_periods(ds)
    lines.append("natural periods (uncoupled, lowest speed): "
                 + ", ".join(f"{k} {v:.3g} s" if np.isfinite(v) else
                             f"{k} none (no restoring: stiffness <= 0)" for k, v in tn.items()))
    amp = np.abs(ds["RAO"])
    lines.append(f"{'mode':6s} {'peak |RAO|':>12s} {'unit':6s} {'omega':>7s} {'beta':>6s} {'U':>6s}"
                 "   (omega rad/s, beta deg, U m/s)")
    for dof in DOF_NAMES:
        r = amp.sel(influenced_dof=dof)
        idx = np.unravel_index(int(np.argmax(r.values)), r.shape)
        val = float(r.values[idx])
        unit = "m/m"
        if dof in ("Roll", "Pitch", "Yaw"):
            val, unit = np.degrees(val), "deg/m"
        w, b = ds.omega.values[idx[2]], np.degrees(ds.wave_direction.values[idx[1]])
        u = ds.forward_speed.values[idx[0]]
        line = f"{dof:6s} {val:12.4g} {unit:6s} {w:7.3f} {b:6.0f} {u:6.3g}"
        if dof == "Roll":
            line += "   " + _roll_note(a, float(r.values[idx]))
        lines.append(line)
    return "\n".join(line for line in lines if line)


def _roll_note(attrs, peak: float) -> str:
    """At what amplitude the roll RAO holds (its viscous damping is amplitude-dependent)."""
    import numpy as np

    lin = str(attrs.get("roll_damping_linearisation", ""))
    phi = attrs.get("roll_damping_roll_amplitude")
    if not lin or lin.startswith("none"):
        return "(linear: no amplitude-dependent roll damping)"
    if isinstance(phi, int | float | np.floating) and peak > 0 and "wave amplitude" not in lin:
        return f"(damping linearised at {lin}: at this peak a wave amplitude of {float(phi) / peak:.3g} m)"
    return f"(damping linearised for {lin})"


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from striptheory.api import compute_rao
    from striptheory.dataset import write_netcdf
    from striptheory.hull import hull_input_files, load_hull
    from striptheory.io.atomic import check_distinct_outputs, check_output_target
    from striptheory.loading import read_loading_toml

    inputs = [*hull_input_files(args.hull), args.loading]
    if args.output:
        check_output_target(args.output, inputs=inputs)
    if args.radiation_output:
        check_output_target(args.radiation_output, option="--radiation-output", inputs=inputs)
    headings = check_headings(parse_values(args.headings, "headings"), "--headings", args.headings.strip())
    n2d = args.section_frequencies
    if isinstance(n2d, bool) or not isinstance(n2d, int) or not 2 <= n2d <= 10_000:
        raise InputError(f"--section-frequencies must be a whole number from 2 to 10000, got {n2d!r}")
    if args.rho is not None:
        require_positive(args, ["rho"])
    if args.roll_amplitude is not None and not (0 < args.roll_amplitude < 90):
        raise InputError(f"--roll-amplitude {args.roll_amplitude!r}: degrees in (0, 90) expected")
    ref = None
    if args.reference_point:
        ref = parse_values(args.reference_point, "reference-point")
        if ref.size != 3:
            raise InputError(f"--reference-point {args.reference_point}: give x,y,z [m] (z from the "
                             "baseline)")
    hull = load_hull(args.hull, rho=args.rho)
    out = (Path(args.output) if args.output
           else check_output_target(default_output(args.hull, hull.name), inputs=inputs))
    check_distinct_outputs(**{"-o": out, "--radiation-output": args.radiation_output})
    loading, roll = (read_loading_toml(args.loading) if args.loading else (None, None))
    if args.froude:
        froude = parse_values(args.froude, "froude")
        if not np.all(np.isfinite(froude) & (froude >= 0) & (froude <= FROUDE_MAX)):
            raise InputError(f"--froude {args.froude}: Froude numbers must be >= 0 and <= {FROUDE_MAX:g}")
        speeds = froude * np.sqrt(GRAVITY * hull.lpp)
    elif args.speeds:
        speeds = parse_values(args.speeds, "speeds")
        froude = speeds / np.sqrt(GRAVITY * hull.lpp)
        if not np.all(np.isfinite(speeds) & (speeds >= 0)) or np.max(froude) > FROUDE_MAX:
            raise InputError(f"--speeds {args.speeds}: speeds must be >= 0 m/s and at most Froude number "
                             f"{FROUDE_MAX:g} ({FROUDE_MAX * np.sqrt(GRAVITY * hull.lpp):.4g} m/s for Lpp "
                             f"{hull.lpp:g} m; units? speeds are in m/s)")
    else:
        speeds = np.array([0.0])
    if args.radiation_output and np.size(speeds) != 1:
        raise InputError(f"--radiation-output: give one forward speed (got {np.size(speeds)}); the "
                         "radiation dataset belongs to one speed")
    if args.radiation_output and args.theory != "strip":
        raise InputError("--radiation-output: the radiation dataset is strip theory's; it is not "
                         f"available with --theory {args.theory}")
    if args.omega:
        omega = parse_values(args.omega, "omega")
        if np.any(omega <= 0):
            raise InputError(f"--omega {args.omega}: frequencies must be > 0 rad/s")
    elif args.wavelength_ratio:
        ratio = parse_values(args.wavelength_ratio, "wavelength-ratio")
        if np.any(ratio <= 0):
            raise InputError("--wavelength-ratio: values must be positive")
        omega = np.sort(np.sqrt(2 * np.pi * GRAVITY / (ratio * hull.lpp)))
    else:
        omega = None
    if args.wave_amplitude is not None or args.roll_amplitude is not None:
        from dataclasses import replace

        from striptheory.loading import RollDampingOptions
        if args.wave_amplitude is not None:
            require_positive(args, ["wave_amplitude"])
            roll = replace(roll or RollDampingOptions(), wave_amplitude=float(args.wave_amplitude),
                           roll_amplitude=None)
        else:
            roll = replace(roll or RollDampingOptions(),
                           roll_amplitude=float(np.radians(args.roll_amplitude)))
    ds = compute_rao(hull, loading, omega=omega, wave_direction=np.radians(headings), forward_speed=speeds,
                     method=args.method, speed_terms=args.speed_terms, theory=args.theory,
                     roll_damping=roll, n_section_frequencies=args.section_frequencies,
                     progress=not args.quiet,
                     reference_point=ref, reference_datum="baseline",
                     surge_damping=args.surge_damping, surge_zero_frequency=args.surge_zero_frequency,
                     water_depth=args.water_depth)
    ds.attrs["command"] = "striptheory rao " + args.hull
    write_netcdf(ds, out)
    if not args.quiet:
        print(summary(ds))
    print(f"wrote {out}")
    if args.radiation_output:
        from striptheory.api import radiation_dataset

        rad = radiation_dataset(hull, loading, omega=ds["omega"].values, forward_speed=float(speeds[0]),
                                method=args.method, speed_terms=args.speed_terms,
                                reference_point=ref, reference_datum="baseline",
                                surge_damping=args.surge_damping,
                                surge_zero_frequency=args.surge_zero_frequency)
        rad.attrs["command"] = "striptheory rao --radiation-output " + args.hull
        write_netcdf(rad, args.radiation_output)
        print(f"wrote {args.radiation_output} (encounter frequencies, U = {float(speeds[0]):g} m/s)")
    return 0
