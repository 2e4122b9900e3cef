"""``striptheory loads RAO.nc``: sectional wave loads (and added resistance) of an RAO dataset -> netCDF."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

NAME = "loads"
HELP = "sectional wave loads (shear forces, bending and torsional moments) and added resistance of a RAO file"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("rao", help="RAO netCDF written by `striptheory rao`")
    parser.add_argument("--hull", help="hull of the RAO file (default: the hull its `command` attribute "
                                       "names, as written by `striptheory rao`)")
    parser.add_argument("--weights", metavar="CSV",
                        help="weight table: x_from,x_to,mass,zG,kxx (x from AP, zG from the baseline "
                             "[m], kg); default: a distribution reproducing the loading's mass, LCG, kyy")
    parser.add_argument("--cuts", default="21",
                        help="cut positions [m from AP] as a list a,b,c or start:stop:n, or a number N of "
                             "evenly spaced cuts over the wetted length, ends included (default 21; "
                             "write 12.0 for one cut at 12 m)")
    parser.add_argument("--axis-z", type=float, default=0.0,
                        help="height of the load axis above the calm waterline [m] (default 0)")
    parser.add_argument("--axes", choices=("inertial", "body"), default="inertial",
                        help="loads in the translating axes of the equations of motion (default) or in "
                             "ship axes rotating with the hull")
    parser.add_argument("--added-resistance", action="store_true",
                        help="also write the added resistance in regular waves (Gerritsma-Beukelman + "
                             "short-wave reflection)")
    parser.add_argument("--added-resistance-method", choices=("gb", "salvesen", "boese", "ittc2021"),
                        default=None,
                        help="added-resistance method: Gerritsma-Beukelman 1972 (default), Salvesen 1978 or "
                             "Boese 1970 motion part, each + Faltinsen 1980 reflection; or ittc2021, the "
                             "ITTC 2021 semi-empirical formula of Liu & Papanikolaou "
                             "(docs/added_resistance.md); implies --added-resistance")
    parser.add_argument("-o", "--output", help="output netCDF (default <rao>_loads.nc): the RAO dataset "
                                               "with the load variables (dimension x_cut) added")


def _cuts(text: str, x0: float, x1: float):
    import numpy as np

    from striptheory.commands._options import parse_values
    from striptheory.errors import InputError

    t = text.strip()
    if t.isdigit():
        n = int(t)
        if n < 2:
            raise InputError(f"--cuts {text}: need at least 2 cuts")
        return np.linspace(x0, x1, n)
    return np.asarray(parse_values(t, "cuts"), dtype=float)


#: the variables of an RAO file that the loads read (numeric, finite, six DOFs): required, optional
LOADS_VARIABLES = (("RAO", "encounter_omega", "omega_effective", "added_mass", "radiation_damping", "g"),
                   ("roll_damping_viscous",))
#: its attributes that the loads read: name -> (number of values, must be > 0, largest value); the
#: section_omega bound [rad/s] is striptheory.api.ENCOUNTER_MAX (not imported: a test ties them)
LOADS_ATTRIBUTES = {"draught": (1, True, math.inf), "mass": (1, True, math.inf),
                    "inertia_about_cog": (9, False, math.inf), "section_omega": (None, True, 1e4)}


def check_loads_dataset(ds, path) -> None:
    """InputError (one line naming ``path`` and the variable or attribute) unless the RAO dataset has
    what the loads read, numeric and finite (:data:`LOADS_VARIABLES`, :data:`LOADS_ATTRIBUTES`)."""
    import numpy as np

    from striptheory.errors import InputError
    from striptheory.validators import check_dataset

    required, optional = LOADS_VARIABLES
    check_dataset(ds, path, required=required, optional=optional, consumer="loads")
    if "water_depth" in ds:  # inf: deep water
        try:
            depth = float(ds["water_depth"])
        except (TypeError, ValueError):
            depth = math.nan
        if not depth > 0:
            raise InputError(f"{path}: water_depth = {ds['water_depth'].values!r:.60}: need a positive "
                             "depth [m] (inf: deep water)")
    for name, (size, positive, top) in LOADS_ATTRIBUTES.items():
        if name not in ds.attrs:
            raise InputError(f"{path}: no attribute {name!r} (not a file of `striptheory rao`)")
        value = ds.attrs[name]
        try:
            v = np.atleast_1d(np.asarray(value, dtype=float)).ravel()
        except (TypeError, ValueError):
            v = None
        if (v is None or v.size == 0 or (size is not None and v.size != size) or not np.all(np.isfinite(v))
                or (positive and not np.all(v > 0)) or not np.all(v <= top)):
            need = f"{size} finite" if size else "finite"
            upto = f" up to {top:g}" if math.isfinite(top) else ""
            raise InputError(f"{path}: attribute {name!r} = {value!r:.80}: need {need}"
                             f"{' positive' if positive else ''} number{'s' if size != 1 else ''}{upto}")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from striptheory.dataset import read_netcdf, write_netcdf
    from striptheory.errors import InputError
    from striptheory.hull import load_hull
    from striptheory.io.atomic import check_output_target
    from striptheory.loads import add_loads, compute_loads, dataset_strip_model

    rao = Path(args.rao)
    out = Path(args.output) if args.output else rao.with_name(rao.stem + "_loads.nc")
    check_output_target(out, inputs=[rao, args.weights])
    ds = read_netcdf(rao)
    check_loads_dataset(ds, rao)
    command = str(ds.attrs.get("rao_command", ds.attrs.get("command", "")))   # a loads file keeps it
    spec = args.hull or (command[len("striptheory rao "):] if command.startswith("striptheory rao ") else "")
    if not spec:
        raise InputError(f"{rao}: the file does not say which hull it was computed for; give --hull")
    try:
        hull = load_hull(spec)
    except InputError as exc:
        if args.hull:
            raise
        raise InputError(f"{exc} (the hull named in {rao}'s `command` attribute, relative to where "
                         "`striptheory rao` ran; give --hull)") from None
    model = dataset_strip_model(hull, ds)
    x_cut = _cuts(args.cuts, float(model.x[0]), float(model.x[-1]))
    loads = compute_loads(hull, ds, x_cut, weights=args.weights, axis_z=args.axis_z, axes=args.axes,
                          model=model)
    merged = add_loads(ds, loads)
    if args.added_resistance or args.added_resistance_method:
        from striptheory.added_resistance import added_resistance

        ar = added_resistance(hull, ds, model=model, method=args.added_resistance_method or "gb")
        merged = merged.drop_vars([n for n in merged.data_vars if str(n).startswith("added_resistance")])
        for name in ar.data_vars:   # (an earlier run's, e.g. Salvesen's R_7, replaced)
            merged[name] = ar[name]
        merged.attrs["added_resistance_method"] = ar.attrs["added_resistance_method"]
    if command.startswith("striptheory rao "):
        merged.attrs["rao_command"] = command
    merged.attrs["command"] = "striptheory loads " + str(rao)
    write_netcdf(merged, out)
    vbm = np.abs(loads["vertical_bending_moment"].values)
    idx = np.unravel_index(int(np.argmax(vbm)), vbm.shape)
    w_max = float(ds["omega"][idx[2]])
    print(f"{x_cut.size} cuts from x = {x_cut[0]:.4g} to {x_cut[-1]:.4g} m; largest vertical bending moment "
          f"{vbm[idx]:.4g} N m/m at x = {x_cut[idx[3]]:.4g} m, omega = {w_max:.3f} rad/s")
    print(f"wrote {out}")
    return 0
