"""``striptheory export RESULT.nc --format wamit|bemio|netcdf -o PREFIX``: files for time-domain tools."""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

from striptheory.commands._options import require_positive, require_speed
from striptheory.conventions import DOF_NAMES
from striptheory.errors import InputError
from striptheory.io.atomic import check_output_target

NAME = "export"
HELP = "export a RAO dataset to WAMIT .1/.3/.hst, a BEMIO .h5 for WEC-Sim, or netCDF with IRFs"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("result", metavar="RESULT.nc", help="RAO dataset (or radiation dataset)")
    parser.add_argument("--format", choices=["wamit", "bemio", "netcdf"], required=True)
    parser.add_argument(
        "--radiation-file",
        metavar="RAD.nc",
        help="encounter-frequency radiation dataset (WAMIT/netCDF at forward speed)",
    )
    parser.add_argument("--speed", type=float, help="forward speed to select [m/s]")
    parser.add_argument("--length-scale", type=float, default=1.0, help="WAMIT ULEN [m] (default 1)")
    parser.add_argument("--irf-duration", type=float, default=40.0, help="length of K(t) [s]")
    parser.add_argument("--irf-dt", type=float, default=0.05, help="step of K(t) [s]")
    parser.add_argument("--ss-tol", type=float, default=0.002,
                        help="state-space fit relative error target per entry (default 0.2 %%)")
    parser.add_argument("--ss-max-order", type=int, default=10, help="largest state-space order per entry")
    parser.add_argument("-o", "--output", required=True, help="output prefix (wamit) or file (bemio, netcdf)")


def _select(ds, speed):
    import numpy as np

    if "forward_speed" in ds.dims and (speed is not None or ds.sizes["forward_speed"] == 1):
        idx = 0 if speed is None else int(np.argmin(np.abs(ds.forward_speed.values - speed)))
        if speed is not None and abs(ds.forward_speed.values[idx] - speed) > 1e-9:
            raise InputError(f"--speed {speed}: not in the dataset ({ds.forward_speed.values})")
        ds = ds.isel(forward_speed=[idx])
    return ds


def _radiation_source(ds, rad):
    """Dataset with dims (omega, radiating_dof, influenced_dof) for the IRF and state-space fit."""
    if rad is not None:
        return rad
    if "wave_direction" in ds["added_mass"].dims:
        one = ds.isel(forward_speed=0) if "forward_speed" in ds.dims else ds
        if float(one["forward_speed"]) != 0.0:
            raise InputError("IRFs at forward speed need --radiation-file (encounter-frequency dataset)")
        return one.isel(wave_direction=0)
    return ds


def _check_options(args: argparse.Namespace) -> None:
    """InputError unless the numeric options are finite and positive (before any file is read)."""
    from striptheory.commands._options import require_scalars

    require_scalars(args)
    require_positive(args, ("irf_duration", "irf_dt", "length_scale", "ss_tol"))
    if not 1e-6 <= args.length_scale <= 1e6:  # beyond: the non-dimensional tables overflow
        raise InputError(f"--length-scale must lie in [1e-06, 1e+06] m, got {args.length_scale!r}")
    if args.irf_dt > args.irf_duration:
        raise InputError(f"--irf-dt ({args.irf_dt:g} s) must not exceed "
                         f"--irf-duration ({args.irf_duration:g} s)")
    if args.ss_max_order < 1:
        raise InputError(f"--ss-max-order must be >= 1, got {args.ss_max_order}")
    require_speed(args.speed)


#: Ogilvie consistency error of the IRF above which the export warns (relative, over all entries)
OGILVIE_WARNING = 0.1


_DIMS = {
    "added_mass": ("omega", "radiating_dof", "influenced_dof"),
    "radiation_damping": ("omega", "radiating_dof", "influenced_dof"),
    "added_mass_inf": ("radiating_dof", "influenced_dof"),
    "excitation_force": ("omega", "wave_direction", "influenced_dof"),
    "hydrostatic_stiffness": ("radiating_dof", "influenced_dof"),
}


def _needed(fmt: str, separate_radiation: bool) -> tuple[list[str], list[str]]:
    """(variables needed in the RAO dataset, variables needed in the radiation source) for ``fmt``."""
    rad_vars = ["added_mass", "radiation_damping"] + ([] if fmt == "wamit" else ["added_mass_inf"])
    own = {"wamit": ["excitation_force", "hydrostatic_stiffness"],
           "bemio": ["excitation_force", "hydrostatic_stiffness"], "netcdf": []}[fmt]
    if not separate_radiation:
        return rad_vars + own, []
    if fmt == "wamit":  # .hst may come from either file
        return ["excitation_force"], rad_vars
    return own, rad_vars


def check_export_dataset(ds, path, names, *, fmt: str, optional=()) -> None:
    """InputError (one line naming ``path``) unless ``ds`` has the variables ``names`` with their
    dimensions, the six DOFs Surge..Yaw, finite values and positive distinct frequencies.

    ``optional`` variables are checked the same way when present (they are exported too).
    """
    from striptheory.validators import check_dataset

    for name in names:
        if name not in ds:
            if name in ("added_mass", "radiation_damping"):
                raise InputError(f"{path}: not an RAO or radiation dataset (no variable {name!r})")
            label = {"wamit": "WAMIT", "bemio": "BEMIO", "netcdf": "netCDF"}.get(fmt, fmt)
            raise InputError(f"{path}: no variable {name!r}, needed for the {label} export")
    check_dataset(ds, path, required=names, optional=optional, dims=_DIMS)


def run(args: argparse.Namespace) -> int:
    from striptheory.dataset import capytaine_layout, read_netcdf

    _check_options(args)
    inputs = (args.result, args.radiation_file)
    if args.format == "wamit":  # the prefix itself is not written: its three files are
        prefix = Path(args.output)
        for kind in ("1", "3", "hst"):
            check_output_target(prefix.with_name(prefix.name + "." + kind), inputs=inputs)
    else:
        check_output_target(args.output, inputs=inputs)
    ds = _select(capytaine_layout(read_netcdf(args.result)), args.speed)
    rad = capytaine_layout(read_netcdf(args.radiation_file)) if args.radiation_file else None
    own, of_rad = _needed(args.format, rad is not None)
    optional = ["excitation_force", "hydrostatic_stiffness"] if args.format == "netcdf" else []
    if args.format == "wamit" and rad is not None and "hydrostatic_stiffness" not in rad:
        own.append("hydrostatic_stiffness")
    check_export_dataset(ds, args.result, own, fmt=args.format, optional=optional)
    if rad is not None:
        check_export_dataset(rad, args.radiation_file, of_rad, fmt=args.format,
                             optional=["hydrostatic_stiffness"] if args.format == "wamit" else [])
    # a RAO file keeps the frequencies in the order --omega gave them; the IRF and the writers need them
    # ascending (distinct: checked above)
    ds, rad = (None if d is None else d.sortby("omega") if "omega" in d.dims else d for d in (ds, rad))
    try:
        return _export(args, ds, rad)
    except InputError as exc:  # name the input file in errors found while exporting
        msg = str(exc)
        if str(args.result) in msg or (args.radiation_file and str(args.radiation_file) in msg):
            raise
        raise InputError(f"{args.result}: {msg}") from None


def _export(args: argparse.Namespace, ds, rad) -> int:
    import numpy as np

    from striptheory.dataset import write_netcdf
    from striptheory.io.bemio import write_bemio_h5
    from striptheory.io.wamit import single_speed, write_wamit
    from striptheory.timedomain.statespace import fit_radiation_statespace, passivity_warning

    if args.format == "wamit":
        files = write_wamit(ds, args.output, radiation=rad, length_scale=args.length_scale)
        print("written " + ", ".join(str(f) for f in files))
        depth = float(ds["water_depth"]) if "water_depth" in ds else np.inf
        if np.isfinite(depth):  # WAMIT keeps the depth in its .out file, not in the numeric tables
            print(f"water depth {depth:g} m (WAMIT's .1/.3/.hst have no depth field: give it to the reader)")
        return 0
    # one speed only: the IRF and the state-space fit belong to one radiation problem
    _, speed = single_speed(ds, args.format)
    if rad is not None:
        rad_speed = float(rad.attrs.get("forward_speed", 0.0))
        if abs(rad_speed - speed) > 1e-9:
            raise InputError(f"{args.radiation_file}: radiation dataset speed {rad_speed:g} m/s differs from "
                             f"the exported speed {speed:g} m/s")
    src = _radiation_source(ds, rad)
    from striptheory.validators import check_allocation

    check_allocation((args.irf_duration / args.irf_dt + 1, 36 + src.sizes.get("omega", 1)),
                     f"--irf-duration {args.irf_duration:g} / --irf-dt {args.irf_dt:g}")
    time = np.arange(0.0, args.irf_duration + 0.5 * args.irf_dt, args.irf_dt)
    # the kernel fitted to A(w) and B(w) (irf.consistent_kernel, the convolution's) with the dataset's
    # A(inf) where it still fits, else a fitted one: the file's K, A(inf), A(w) and B(w) satisfy Ogilvie's
    # relation; the state space is fitted with the same A(inf) (docs/timedomain.md, "Exported kernels")
    from striptheory.io.irf_export import export_irf

    k = export_irf(src, time)
    rd = src["radiation_damping"].transpose("omega", "influenced_dof", "radiating_dof").values
    am = src["added_mass"].transpose("omega", "influenced_dof", "radiating_dof").values
    ainf = k["added_mass_inf"].transpose("influenced_dof", "radiating_dof").values
    binf = k["radiation_damping_inf"].transpose("influenced_dof", "radiating_dof").values
    try:
        fit = fit_radiation_statespace(
            src["omega"].values, am, rd, ainf, binf, tol=args.ss_tol, max_order=args.ss_max_order
        )
    except np.linalg.LinAlgError as exc:
        raise InputError(f"the radiation state-space fit failed ({exc}); nothing exported") from None
    _check_fit_finite(k, fit)
    worst = float(k["ogilvie_relative_error"].max())
    print(
        f"IRF: {len(time)} samples to {time[-1]:.1f} s; Ogilvie consistency (max relative error) {worst:.3g}"
    )
    if worst > OGILVIE_WARNING:
        warnings.warn(f"the IRF does not reproduce the added mass (Ogilvie relation) to {worst:.2g} relative "
                      "error: the frequency grid is too coarse or too short for the kernel; compute the RAO "
                      "dataset on more frequencies, up to higher omega", stacklevel=2)
    from striptheory.timedomain.irf import added_mass_inf_mismatch

    stored = k["added_mass_inf_dataset"].transpose("influenced_dof", "radiating_dof").values
    change = added_mass_inf_mismatch(ainf, stored, am)
    i, j = np.unravel_index(int(np.argmax(change)), change.shape)
    n_fit = int(k["added_mass_inf_fitted"].sum())
    print(f"A(inf): the dataset's, {n_fit} of 36 entries fitted with the kernel "
          f"(up to {100 * change.max():.3g} % of max|A_ij|: A[{DOF_NAMES[i]}, {DOF_NAMES[j]}] "
          f"{ainf[i, j]:.4g}, dataset {stored[i, j]:.4g}); "
          f"kernel A(w) error {100 * float(k['kernel_added_mass_error'].max()):.2g} %")
    print(fit.summary())
    if not fit.passive:  # never happens with the enforcement; refused rather than exported
        raise InputError("the radiation state-space fit could not be made passive; nothing exported")
    note = passivity_warning(fit)
    if note:
        warnings.warn(note, stacklevel=2)
    if args.format == "bemio":
        write_bemio_h5(ds, args.output, irf=k, irf_omega=src["omega"].values, statespace=fit)
    else:
        out = ds.merge(k.drop_vars(["added_mass_inf"]), compat="override")
        out["added_mass_inf"] = k["added_mass_inf"]
        out.attrs["statespace_max_error"] = fit.max_error
        out.attrs["statespace_states"] = fit.n_states
        out.attrs["statespace_passive"] = int(fit.passive)
        out.attrs["statespace_passivity_cost"] = fit.passivity_cost
        write_netcdf(out, Path(args.output))
    print(f"written {args.output}")
    return 0


def _check_fit_finite(kernel, fit) -> None:
    """InputError unless the exported kernel (IRF, A(inf), consistency errors) and the state-space
    matrices are finite: nothing non-finite is printed or written."""
    import numpy as np

    for name, da in kernel.data_vars.items():
        vals = np.asarray(da.values)
        if np.issubdtype(vals.dtype, np.number) and not np.all(np.isfinite(vals)):
            raise InputError(f"the radiation kernel fit gave non-finite values ({name}); nothing exported")
    for name in ("A", "B", "C", "D"):
        if not np.all(np.isfinite(np.asarray(getattr(fit, name)))):
            raise InputError("the radiation state-space fit gave non-finite matrices; nothing exported")


#: names once imported at module level, still reachable as attributes (imported on first access)
_LAZY = {"capytaine_layout": "striptheory.dataset", "read_netcdf": "striptheory.dataset",
         "write_netcdf": "striptheory.dataset", "write_bemio_h5": "striptheory.io.bemio",
         "nonfinite_location": "striptheory.io.wamit", "single_speed": "striptheory.io.wamit",
         "write_wamit": "striptheory.io.wamit", "irf_dataset": "striptheory.timedomain.irf",
         "fit_radiation_statespace": "striptheory.timedomain.statespace",
         "passivity_warning": "striptheory.timedomain.statespace"}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
