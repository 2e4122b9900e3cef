"""``striptheory seakeeping RESULT.nc``: statistics in irregular seas and operability over a scatter
diagram, from an RAO dataset (docs/seakeeping.md)."""

from __future__ import annotations

import argparse

NAME = "seakeeping"
HELP = ("significant motions, accelerations at points, deck wetness / slamming / propeller emergence, "
        "MSI and MII in irregular seas, and operability over a wave scatter diagram, from an RAO file")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("result", metavar="RESULT.nc", help="RAO dataset (striptheory rao ... -o RESULT.nc)")
    sea = parser.add_argument_group("sea state")
    sea.add_argument("--spectrum", default="jonswap",
                     choices=["jonswap", "bretschneider", "pm", "ittc", "ochi-hubble", "csv"],
                     help="wave spectrum (default jonswap)")
    sea.add_argument("--hs", help="significant wave height(s) [m], comma list: one sea state each")
    sea.add_argument("--tp", help="peak period(s) [s] (one, or one per --hs)")
    sea.add_argument("--tz", help="zero-crossing period(s) [s] instead of --tp")
    sea.add_argument("--gamma", type=float, default=3.3, help="JONSWAP peak enhancement (default 3.3)")
    sea.add_argument("--ochi", metavar="HS1,TP1,L1,HS2,TP2,L2",
                     help="Ochi-Hubble parameters (with --spectrum ochi-hubble)")
    sea.add_argument("--spectrum-file", metavar="S.csv",
                     help="spectrum table 'omega [rad/s], S [m^2 s/rad]' (with --spectrum csv)")
    sea.add_argument("--spreading", default="long-crested", choices=["long-crested", "cos2s", "cosn"],
                     help="directional spreading (default long-crested)")
    sea.add_argument("--spreading-exponent", type=float,
                     help="s of cos-2s or n of cos^n (default 2 for cosn, 10 for cos2s)")
    sea.add_argument("--directions",
                     help="mean wave directions beta [deg], 180 = head seas (default: the file's headings)")
    parser.add_argument("--points", metavar="POINTS.toml",
                        help="points of interest ([[point]] name, x, y, z, kind; docs/seakeeping.md); "
                        "default: placeholder FP, bridge, FP_deck, slam, propeller points from Lpp and T")
    parser.add_argument("--freeboard", type=float,
                        help="freeboard at the FP [m] of the default FP_deck point "
                        "(default: the draught)")
    parser.add_argument("--criteria", metavar="CRITERIA.toml",
                        help="operability criteria ([[criterion]]; default NORDFORSK 1987 merchant ships)")
    parser.add_argument("--scatter", metavar="TABLE",
                        help="wave scatter diagram: 'north-atlantic' (IACS Rec. 34, embedded) or a CSV file "
                        "(header Hs\\Tz,Tz1,...; rows Hs,p1,...) -> operability")
    parser.add_argument("--scatter-normalise", action="store_true",
                        help="scale a CSV scatter table to sum 1 (default: its probabilities must sum to 1)")
    parser.add_argument("--variables", metavar="NAME,...",
                        help="also the statistics of these complex transfer-function variables of the file "
                        "(e.g. sectional loads; dims forward_speed, wave_direction, omega, ...)")
    parser.add_argument("--duration", type=float, default=3.0, help="duration for expected maxima [h] (3)")
    parser.add_argument("--exposure", type=float, default=2.0, help="exposure for the ISO 2631 MSDV [h] (2)")
    parser.add_argument("--plots", metavar="FOLDER",
                        help="also write PNG plots (polar operability, limiting Hs)")
    parser.add_argument("-o", "--output", required=True, help="output netCDF")


def _floats(text, option):
    from striptheory.commands._options import parse_values

    return parse_values(text, option) if text is not None else None


def _sea_states(args):
    import math

    import numpy as np

    from striptheory.errors import InputError
    from striptheory.seakeeping.spectra import SeaState, read_spectrum_csv

    if args.spectrum == "csv":
        if not args.spectrum_file:
            raise InputError("--spectrum csv needs --spectrum-file S.csv")
        if any(getattr(args, n) is not None for n in ("hs", "tp", "tz", "ochi")):
            raise InputError("--spectrum csv takes its Hs and periods from --spectrum-file; "
                             "leave out --hs/--tp/--tz")
        return [SeaState("csv", table=read_spectrum_csv(args.spectrum_file))]
    if args.spectrum_file:
        raise InputError("--spectrum-file is only used with --spectrum csv")
    if args.spectrum == "ochi-hubble":
        v = _floats(args.ochi, "ochi") if args.ochi else None
        if v is None or v.size != 6:
            raise InputError("--spectrum ochi-hubble needs --ochi HS1,TP1,L1,HS2,TP2,L2 (six numbers)")
        return [SeaState("ochi-hubble", ochi=tuple(float(x) for x in v))]
    if args.ochi:
        raise InputError("--ochi is only used with --spectrum ochi-hubble")
    if args.hs is None:
        return []
    hs = _floats(args.hs, "hs")
    if np.any(hs <= 0):
        raise InputError(f"--hs must be > 0 m, got {args.hs}")
    if args.tp is not None and args.tz is not None:
        raise InputError("give --tp or --tz, not both")
    if args.spectrum == "pm":
        if args.tp is not None or args.tz is not None:
            raise InputError("--spectrum pm (one-parameter) takes --hs only; use bretschneider for a period")
        return [SeaState("pm", float(h)) for h in hs]
    key = "tp" if args.tz is None else "tz"
    text = args.tp if key == "tp" else args.tz
    if text is None:
        raise InputError(f"--spectrum {args.spectrum} needs --tp or --tz")
    t = _floats(text, key)
    if t.size == 1:
        t = np.full(hs.size, t[0])
    if t.size != hs.size:
        raise InputError(f"--{key}: give one value or one per --hs ({hs.size}), got {t.size}")
    if not all(math.isfinite(x) and x > 0 for x in t):
        raise InputError(f"--{key} must be > 0 s, got {text}")
    return [SeaState(args.spectrum, float(h), **{key: float(x)}, gamma=args.gamma)
            for h, x in zip(hs, t, strict=True)]


def _check_directions(ds, path, args: argparse.Namespace, directions) -> None:
    """InputError naming --directions / --spreading when the sea needs RAOs at headings between or beyond
    those of the file (short-crested, or a mean direction not among them) and the file's headings do not
    go all round; lists the headings the file has."""
    import numpy as np

    from striptheory.errors import InputError
    from striptheory.seakeeping import responses
    from striptheory.seakeeping.analysis import _heading_index

    if "wave_direction" not in ds.coords or ds["wave_direction"].ndim != 1:
        return  # the dataset checks say what is missing
    try:
        beta = np.asarray(ds["wave_direction"].values, dtype=float)
    except (TypeError, ValueError):
        return
    if beta.size == 0 or not np.all(np.isfinite(beta)):
        return
    b, _, _ = responses.mirror_headings(beta, np.zeros((1, beta.size)))
    if responses.all_round(b):
        return
    have = ", ".join(f"{d:g}" for d in np.degrees(np.sort(np.mod(beta, 2 * np.pi))))
    if args.spreading != "long-crested":
        what = f"--spreading {args.spreading} (short-crested seas) needs"
    elif directions is not None and _heading_index(b, directions) is None:
        what = f"--directions {args.directions}: a direction not among the file's headings needs"
    else:
        return
    raise InputError(f"{path}: {what} RAOs all round, but the file has headings {have} deg only (give "
                     "0..180 deg for a port-starboard symmetric ship, or 0..360 deg, gaps <= 60 deg; or "
                     "--directions from that list with long-crested seas)")


def _length_attribute(ds, name: str) -> float:
    """The dataset attribute ``name`` as a float, NaN where it is absent or not one finite number."""
    import numpy as np

    try:
        v = np.asarray(ds.attrs[name], dtype=float)
    except (KeyError, TypeError, ValueError):
        return float("nan")
    return float(v.ravel()[0]) if v.size == 1 and np.isfinite(v).all() else float("nan")


def run(args: argparse.Namespace) -> int:
    import math
    import sys
    from pathlib import Path

    import numpy as np
    import xarray as xr

    from striptheory.commands._options import check_headings
    from striptheory.dataset import read_netcdf, write_netcdf
    from striptheory.errors import InputError
    from striptheory.io.atomic import check_output_target
    from striptheory.seakeeping import criteria as crit
    from striptheory.seakeeping import points as pts
    from striptheory.seakeeping import scatter as sc
    from striptheory.seakeeping.analysis import seakeeping_statistics, variable_statistics
    from striptheory.seakeeping.operability import operability

    for name in ("gamma", "duration", "exposure"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"--{name} must be a positive finite number, got {v!r}")
    if args.gamma < 1:
        raise InputError(f"--gamma must be >= 1, got {args.gamma!r}")
    exponent = args.spreading_exponent
    if args.spreading == "long-crested":
        if exponent is not None:
            raise InputError("--spreading-exponent needs --spreading cos2s or cosn")
    else:
        exponent = exponent if exponent is not None else (10.0 if args.spreading == "cos2s" else 2.0)
        if not (math.isfinite(exponent) and exponent > 0):
            raise InputError(f"--spreading-exponent must be > 0, got {exponent!r}")
    directions = None
    if args.directions is not None:
        directions = np.radians(check_headings(_floats(args.directions, "directions"), "--directions",
                                               args.directions))
    out_path = check_output_target(args.output, inputs=[args.result, args.points, args.criteria,
                                                        args.spectrum_file, args.scatter])
    if args.plots:
        check_output_target(args.plots, folder=True, option="--plots")
    if args.scatter and args.spectrum not in ("jonswap", "bretschneider", "ittc"):
        raise InputError(f"--scatter needs a spectrum shape given by (Hs, Tz): --spectrum jonswap, "
                         f"bretschneider or ittc, not {args.spectrum}")
    states = _sea_states(args)
    if not states and not args.scatter:
        raise InputError("nothing to compute: give a sea state (--hs with --tp/--tz, --ochi, "
                         "--spectrum-file) "
                         "and/or --scatter")
    path = Path(args.result)
    if not path.is_file():
        raise InputError(f"{path}: file not found")
    ds = read_netcdf(path)
    _check_directions(ds, path, args, directions)
    lpp, draught = _length_attribute(ds, "lpp"), _length_attribute(ds, "draught")
    if args.points:
        points = pts.read_points(args.points)
    else:
        if not (lpp > 0 and draught > 0):
            got = f"lpp {ds.attrs.get('lpp')!r:.30}, draught {ds.attrs.get('draught')!r:.30}"
            raise InputError(f"{path}: no positive lpp and draught attributes ({got}) for the default "
                             "points: give the points with --points")
        points = pts.default_points(lpp, draught, args.freeboard)
    if args.freeboard is not None and args.points:
        raise InputError("--freeboard sets the default FP_deck point; with --points give the point's z")
    if args.criteria and not args.scatter:
        raise InputError("--criteria is used with --scatter (operability)")
    if args.scatter:  # read and check everything before computing
        if args.scatter == "north-atlantic":
            table = sc.north_atlantic()
        else:
            table = sc.read_scatter_csv(args.scatter, normalise=args.scatter_normalise)
        criteria = crit.read_criteria(args.criteria) if args.criteria else crit.nordforsk_merchant(lpp)
        crit.check_points(criteria, [p.name for p in points], args.criteria or "NORDFORSK criteria")
    parts = []
    if states:
        stats = seakeeping_statistics(ds, states, points, spread=args.spreading, exponent=exponent,
                                      mean_directions=directions, duration=args.duration * 3600,
                                      exposure=args.exposure * 3600, source=str(path))
        parts.append(stats)
        cover = stats["wave_m0_on_grid"].values / (stats["significant_wave_height"].values ** 2 / 16)
        for s, c in zip(states, cover, strict=True):
            if c < 0.95:
                print(f"warning: {s.describe()}: only {100 * c:.0f} % of the wave energy lies in the RAO "
                      "frequency range; the rest is not counted", file=sys.stderr)
        _print_stats(stats)
        if args.variables:
            names = [v.strip() for v in args.variables.split(",") if v.strip()]
            parts.append(variable_statistics(ds, names, states, spread=args.spreading, exponent=exponent,
                                             mean_directions=directions, duration=args.duration * 3600,
                                             source=str(path)))
    elif args.variables:
        raise InputError("--variables needs a sea state (--hs with --tp/--tz, --ochi or --spectrum-file)")
    if args.scatter:
        op = operability(ds, criteria, points, table, spectrum=args.spectrum, gamma=args.gamma,
                         spread=args.spreading, exponent=exponent, mean_directions=directions,
                         source=str(path))
        parts.append(op)
        _print_operability(op)
        _warn_scatter_coverage(op)
    result = xr.merge(parts, compat="no_conflicts", join="outer", combine_attrs="drop_conflicts") \
        if len(parts) > 1 else parts[0]
    result.attrs["command"] = "striptheory seakeeping " + str(path)
    result.attrs["source_file"] = str(path)
    write_netcdf(result, out_path)
    print(f"wrote {out_path}")
    if args.plots:
        from striptheory import plotting

        for p in plotting.plot_seakeeping(result, args.plots, out_path.stem):
            print(f"wrote {p}")
    return 0


def _print_stats(stats) -> None:
    import numpy as np

    print("significant amplitudes (2 sqrt m0): heave [m], roll [deg], pitch [deg]")
    sig = stats["motion_significant_amplitude"]
    # round-off of a mode zero by symmetry (roll in head seas) printed as 0, relative to the largest value
    unit = {"Heave": 1.0, "Roll": 180 / np.pi, "Pitch": 180 / np.pi}  # printed units: m, deg
    floor = {d: 1e-9 * float(np.nanmax(np.abs(sig.sel(dof=d).values))) * f for d, f in unit.items()}

    def show(d, value):
        return f"{0.0 if abs(value) <= floor[d] else value:.3g}"

    for iss in range(stats.sizes["sea_state"]):
        print(f"  sea state {iss}: {stats['spectrum'].values[iss]}")
        for iu, u in enumerate(stats.forward_speed.values):
            for ib, b in enumerate(stats.wave_direction.values):
                a = stats["motion_significant_amplitude"].isel(forward_speed=iu, wave_direction=ib,
                                                               sea_state=iss)
                print(f"    U {u:5.2f} m/s  beta {np.degrees(b):5.0f} deg: "
                      f"heave {show('Heave', float(a.sel(dof='Heave')))}"
                      f"  roll {show('Roll', np.degrees(float(a.sel(dof='Roll'))))}"
                      f"  pitch {show('Pitch', np.degrees(float(a.sel(dof='Pitch'))))}")


def _warn_scatter_coverage(op, threshold: float = 0.95) -> None:
    """Warn when scatter cells of some probability have part of their wave energy outside the RAO
    frequencies: that energy is not counted, so the responses are low and the operability optimistic."""
    import sys

    cover = op["wave_energy_on_grid"].values
    p_tz = op["probability"].sum("hs").values
    short = (cover < threshold) & (p_tz > 0)
    if short.any():
        tz = op["tz"].values[short]
        print(f"warning: scatter columns Tz {tz.min():g}-{tz.max():g} s ({100 * p_tz[short].sum():.1f} % of "
              f"the time) have less than {100 * threshold:.0f} % of their wave energy in the RAO frequency "
              f"range (down to {100 * cover[short].min():.0f} %); the rest is not counted, so the "
              "operability is optimistic there (widen --omega of the RAO run)", file=sys.stderr)


def _print_operability(op) -> None:
    import numpy as np

    heads = "  ".join(f"{np.degrees(b):6.0f}" for b in op.wave_direction.values)
    print(f"operability [%] over the scatter diagram ({op.attrs.get('scatter_source', '')[:60]})")
    print(f"  U [m/s] \\ beta [deg] {heads}")
    for iu, u in enumerate(op.forward_speed.values):
        row = "  ".join(f"{v:6.1f}" for v in op["operability"].values[iu])
        print(f"  {u:8.2f}             {row}")
