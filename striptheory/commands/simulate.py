"""``striptheory simulate RESULT.nc``: Cummins time-domain simulation in regular or irregular waves."""

from __future__ import annotations

import argparse
import math
import warnings
from typing import TYPE_CHECKING

from striptheory.commands._options import check_headings, require_positive, require_speed
from striptheory.conventions import DOF_NAMES
from striptheory.errors import InputError
from striptheory.io.atomic import check_output_target

if TYPE_CHECKING:  # imported where used, not on the --help path
    import numpy as np

    from striptheory.timedomain.simulate import CumminsModel

NAME = "simulate"
HELP = ("simulate the 6-DOF Cummins equation of a RAO dataset in regular or irregular waves "
        "(or the nonlinear instantaneous-wetted-section model with --nonlinear HULL)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("result", metavar="RESULT.nc", help="RAO dataset (striptheory rao ... -o RESULT.nc)")
    parser.add_argument(
        "--radiation-file",
        metavar="RAD.nc",
        help="encounter-frequency radiation dataset (needed at forward speed)",
    )
    parser.add_argument("--speed", type=float, help="forward speed [m/s] to select (default: the only one)")
    parser.add_argument("--wave", choices=["regular", "jonswap", "bretschneider"], default="regular")
    parser.add_argument("--amplitude", type=float, help="regular wave amplitude [m] (default 1)")
    parser.add_argument("--period", type=float, help="regular wave period [s] (default 8)")
    parser.add_argument(
        "--heading",
        type=float,
        default=180.0,
        help="wave direction beta [deg], 180 = head seas (Capytaine convention)",
    )
    parser.add_argument("--hs", type=float, help="irregular waves: significant wave height [m] (default 3)")
    parser.add_argument("--tp", type=float, help="irregular waves: peak period [s] (default 9)")
    parser.add_argument("--gamma", type=float, help="JONSWAP peak enhancement (default 3.3)")
    parser.add_argument("--spreading", type=float,
                        help="irregular waves: cos-2s spreading exponent s (short-crested; default "
                             "long-crested)")
    parser.add_argument("--components", type=int,
                        help="irregular waves: number of wave components (default 200)")
    parser.add_argument("--seed", type=int,
                        help="irregular waves: random seed of the wave phases (default 1)")
    parser.add_argument("--duration", type=float, default=600.0, help="simulated time [s]")
    parser.add_argument("--dt", type=float, default=0.05, help="time step [s]")
    parser.add_argument(
        "--method", choices=["statespace", "convolution"], default="statespace", help="radiation memory form"
    )
    parser.add_argument(
        "--speed-form", choices=["kernel", "stf"], default=None,
        help="forward-speed radiation form (linear model, docs/timedomain.md): 'stf' integrates the "
        "zero-speed memory plus the exact STF speed terms, with heading keeping (the bare hull is "
        "directionally unstable at speed); 'kernel' fits the encounter-frequency coefficients as one "
        "kernel (approximate); default: stf, or kernel with a warning when no heading keeping holds it")
    parser.add_argument(
        "--heading-keeping", metavar="T|auto|filtered|off",
        help="heading keeping at forward speed (linear model, docs/timedomain.md): 'auto' (default) the "
        "autopilot with a wave filter designed for the waves ('filtered'), else the slowest unfiltered "
        "yaw spring/damper of period 120, 60, 30 s that the system check accepts; T [s]: that unfiltered "
        "one; 'off': none")
    parser.add_argument(
        "--speed-keeping", metavar="T|auto|off",
        help="surge at forward speed (linear model): 'auto' (default) the calm-water resistance derivative "
        "dR/dU and a filtered speed governor of period 300 s; T [s]: that period; 'off': neither")
    parser.add_argument(
        "--roll-damping",
        choices=["dataset", "none"],
        default="dataset",
        help="linear viscous roll damping: the dataset's roll_damping_viscous at the wave "
        "(peak) frequency and heading, or none",
    )
    parser.add_argument("--roll-quadratic", type=float, default=0.0, help="B44q [N m s^2]")
    parser.add_argument(
        "--start", choices=["steady", "ramp"], default=None,
        help="start of the linear model (docs/timedomain.md): 'steady' (default) the steady state of every "
        "wave component at t = 0 (motions, velocities, radiation, controller and filter states, the "
        "convolution's past velocities), so no start-up transient and no drift of surge, sway, yaw; "
        "'ramp' from rest with the excitation ramped over five of the longest periods (the default with "
        "--roll-quadratic, which makes the model nonlinear; the --nonlinear model always ramps, 20 s)")
    parser.add_argument("--nonlinear", metavar="HULL",
                        help="run the nonlinear model (docs/pawlowski_nonlinear.md) of this hull (folder or "
                        "hull.toml, with its [loading]); RESULT.nc then supplies the diffraction force "
                        "and the frequency range")
    parser.add_argument("--loading",
                        help="loading TOML of the --nonlinear hull (default: the hull's [loading]); "
                        "only with --nonlinear")
    parser.add_argument("--terms",
                        help="only with --nonlinear: nonlinear terms (default all), comma list of all, "
                        "linear-hydrostatics, no-smith, "
                        "no-radiation-immersion, no-radiation-heel, no-inertia-coupling, no-diffraction")
    parser.add_argument("-o", "--output", required=True, help="output netCDF of the time series")


def _dataset_roll_damping(ds, omega: float, beta: float, speed: float | None) -> float:
    import numpy as np

    if "roll_damping_viscous" not in ds:
        return 0.0
    da = ds["roll_damping_viscous"]
    if "forward_speed" in da.dims:
        da = da.sel(forward_speed=speed, method="nearest") if speed is not None else da.isel(forward_speed=0)
    if "wave_direction" in da.dims:  # one heading only: a scalar coordinate
        da = da.isel(
            wave_direction=int(np.argmin(np.abs(np.angle(np.exp(1j * (da.wave_direction.values - beta))))))
        )
    da = da.sortby("omega")  # an RAO file keeps --omega's order; np.interp needs it ascending
    return float(np.interp(omega, da.omega.values, da.values))


_POSITIVE = ("amplitude", "period", "hs", "tp", "gamma", "duration", "dt")

#: significant wave heights accepted [m] (the spectrum's moments under- or overflow beyond)
HS_RANGE = (1e-6, 100.0)
#: wave periods accepted for --tp and --period [s] (beyond, omega^2 of the spectrum's peak overflows:
#: --tp 1e-300 was an OverflowError; found by benchmarks/fuzz_campaign.py)
PERIOD_RANGE = (1e-3, 1e4)


#: options of each kind of wave and their defaults; an option of the other kind is refused
_WAVE_OPTIONS = {"regular": {"amplitude": 1.0, "period": 8.0},
                 "jonswap": {"hs": 3.0, "tp": 9.0, "gamma": 3.3, "spreading": None, "components": 200,
                             "seed": 1},
                 "bretschneider": {"hs": 3.0, "tp": 9.0, "spreading": None, "components": 200, "seed": 1}}


def _wave_defaults(args: argparse.Namespace) -> None:
    """Refuse wave options that the chosen ``--wave`` does not use (they would be silently ignored), and
    fill in the defaults of those it uses."""
    own = _WAVE_OPTIONS[args.wave]
    for name in sorted({n for opts in _WAVE_OPTIONS.values() for n in opts} - set(own)):
        if getattr(args, name) is not None:
            users = ", ".join(w for w, opts in _WAVE_OPTIONS.items() if name in opts)
            raise InputError(f"--{name} is not used by --wave {args.wave} (only by --wave {users}); "
                             f"leave it out or choose the wave that uses it")
    for name, default in own.items():
        if getattr(args, name) is None:
            setattr(args, name, default)


def _check_options(args: argparse.Namespace) -> None:
    """InputError unless the numeric options are finite and in range (before any file is read)."""
    import numpy as np

    from striptheory.commands._options import require_scalars
    from striptheory.validators import check_allocation

    require_scalars(args)
    _wave_defaults(args)
    require_positive(args, [n for n in (*_POSITIVE, "spreading") if getattr(args, n) is not None])
    if not math.isfinite(args.heading):
        raise InputError(f"--heading must be a finite angle [deg], got {args.heading!r}")
    if not (math.isfinite(args.roll_quadratic) and args.roll_quadratic >= 0):
        raise InputError(f"--roll-quadratic must be finite and >= 0, got {args.roll_quadratic!r}")
    if args.components is not None and args.components < 1:
        raise InputError(f"--components must be >= 1, got {args.components}")
    if args.seed is not None and args.seed < 0:
        raise InputError(f"--seed must be >= 0, got {args.seed}")
    if args.hs is not None and not HS_RANGE[0] <= args.hs <= HS_RANGE[1]:  # beyond: under/overflow
        raise InputError(f"--hs must lie in [{HS_RANGE[0]:g}, {HS_RANGE[1]:g}] m, got {args.hs!r}")
    for opt in ("tp", "period"):
        value = getattr(args, opt, None)
        if value is not None and not PERIOD_RANGE[0] <= value <= PERIOD_RANGE[1]:
            lo, hi = PERIOD_RANGE
            raise InputError(f"--{opt} must lie in [{lo:g}, {hi:g}] s, got {value!r}")
    require_speed(args.speed)
    if args.dt > args.duration:
        raise InputError(f"--dt ({args.dt:g} s) must not exceed --duration ({args.duration:g} s)")
    check_allocation((args.duration / args.dt + 1, 64 + (args.components or 1)),
                     f"--duration {args.duration:g} / --dt {args.dt:g}")
    check_headings(np.array([args.heading]), "--heading", f"{args.heading:g}")
    for opt in ("loading", "terms"):
        if getattr(args, opt) is not None and not args.nonlinear:
            raise InputError(f"--{opt} is only used with --nonlinear HULL (the linear Cummins model takes "
                             "the mass, loading and terms of RESULT.nc as they are)")
    for opt, words in (("heading_keeping", ("auto", "filtered", "off")), ("speed_keeping", ("auto", "off"))):
        value = getattr(args, opt, None)
        if value is None or value in words:
            continue
        try:
            period = float(value)
        except ValueError:
            period = float("nan")
        if not (math.isfinite(period) and period > 0):
            raise InputError(f"--{opt.replace('_', '-')} must be a finite period > 0 [s], "
                             f"{', '.join(repr(w) for w in words)}, got {value!r}")
    if args.start == "steady" and args.roll_quadratic:
        raise InputError("--start steady needs a linear model: --roll-quadratic makes it nonlinear "
                         "(give --start ramp, the default with --roll-quadratic)")
    if args.nonlinear:
        for opt in ("speed_form", "heading_keeping", "speed_keeping", "start"):
            if getattr(args, opt) is not None:
                raise InputError(f"--{opt.replace('_', '-')} is only used by the linear Cummins model, not "
                                 "with --nonlinear HULL (whose surge, sway and yaw are held by weak springs)")


def _check_directions(model, waves, args: argparse.Namespace) -> None:
    """InputError naming --heading (and --spreading) when a wave component travels in a direction the
    dataset's excitation does not cover, with the directions RESULT.nc has."""
    import numpy as np

    bad = model.directions_outside(waves.direction)
    if bad.size == 0:
        return
    have = ", ".join(f"{d:g}" for d in np.degrees(np.sort(np.angle(np.exp(1j * model.excitation_direction)))))
    told = f"--heading {args.heading:g} deg is"
    if args.spreading:
        spread = np.degrees(np.angle(np.exp(1j * np.asarray(waves.direction, dtype=float))))
        told = (f"--heading {args.heading:g} deg with --spreading {args.spreading:g}: wave components travel "
                f"in directions {spread.min():.1f} to {spread.max():.1f} deg, partly")
    raise InputError(f"{told} outside the wave directions of {args.result} ({have} deg, and their mirror "
                     "images -beta by port-starboard symmetry); give a heading in that range"
                     + (" or less spreading" if args.spreading else "")
                     + ", or compute the RAOs for it")


def _nonlinear_options(terms: str | None) -> dict:
    """``--terms`` -> keyword arguments of NonlinearOptions (InputError naming an unknown term)."""
    opts = {}
    for term in (t.strip() for t in (terms or "all").split(",") if t.strip()):
        if term == "all":
            continue
        if term not in _TERMS:
            raise InputError(f"--terms: unknown term {term!r} (choose from all, {', '.join(_TERMS)})")
        opts[_TERMS[term][0]] = _TERMS[term][1]
    return opts


def _read_radiation(path: str):
    """The --radiation-file: a dataset with added_mass, radiation_damping (omega, radiating_dof,
    influenced_dof) on encounter frequencies (api.radiation_dataset), else a one-line InputError."""
    from striptheory.dataset import capytaine_layout, read_netcdf

    rad = capytaine_layout(read_netcdf(path))
    need = {"omega", "radiating_dof", "influenced_dof"}
    for name in ("added_mass", "radiation_damping"):
        if name not in rad:
            raise InputError(f"--radiation-file {path}: not a radiation dataset (no variable {name!r})")
        if set(rad[name].dims) != need:
            raise InputError(f"--radiation-file {path}: {name} has dimensions {tuple(rad[name].dims)}, a "
                             "radiation dataset has (omega, radiating_dof, influenced_dof) (an RAO "
                             "dataset is not one; write it with rao --radiation-output)")
    return rad


def _check_dofs(ds, path: str) -> None:
    for dim in ("influenced_dof", "radiating_dof"):
        if dim in ds.coords and sorted(map(str, ds[dim].values)) != sorted(DOF_NAMES):
            raise InputError(f"{path}: {dim} is {list(map(str, ds[dim].values))}; the simulation needs "
                             f"all 6 DOFs {', '.join(DOF_NAMES)}")


def _first_bad(values: np.ndarray, omega: np.ndarray | None, axis: int):
    import numpy as np

    bad = np.argwhere(~np.isfinite(values))
    if bad.size == 0:
        return None
    where = "" if omega is None else f" at omega = {omega[bad[0][axis]]:.4g} rad/s"
    return f"{int(len(bad))} NaN or inf value(s){where}"


def _check_model(model: CumminsModel, result: str, radiation: str | None, check_radiation: bool) -> None:
    """Finite coefficients (named, with their file) and a symmetric positive definite inertia_matrix."""
    import numpy as np

    rad_file = radiation or result
    items = [("inertia_matrix", model.inertia, None, 0, result),
             ("hydrostatic_stiffness", model.stiffness, None, 0, result),
             ("excitation_force", model.excitation, model.excitation_omega, 1, result)]
    if check_radiation:
        items += [("added_mass", model.radiation_added_mass, model.radiation_omega, 0, rad_file),
                  ("radiation_damping", model.radiation_damping, model.radiation_omega, 0, rad_file),
                  ("added_mass_inf", model.added_mass_inf, None, 0, rad_file)]
    for name, values, omega, axis, path in items:
        msg = _first_bad(values, omega, axis)
        if msg:
            raise InputError(f"{path}: {name} has {msg}")
    m = model.inertia
    scale = float(np.max(np.abs(m))) or 1.0
    if np.max(np.abs(m - m.T)) > 1e-8 * scale:
        raise InputError(f"{result}: inertia_matrix is not symmetric")
    eig = np.linalg.eigvalsh(m)
    if eig.min() <= 0:
        diag = ", ".join(f"{d} {v:.4g}" for d, v in zip(DOF_NAMES, np.diag(m), strict=True))
        raise InputError(f"{result}: inertia_matrix is not positive definite (smallest eigenvalue "
                         f"{eig.min():.4g}; diagonal {diag}): a mass or moment of inertia is zero or "
                         "negative")


def _relative_mismatch(a: float, b: float) -> bool:
    return abs(a - b) > 1e-6 * max(abs(a), abs(b))


def _load_nonlinear_hull(args: argparse.Namespace, ds):
    """The --nonlinear hull and loading, refused (before any heavy work) unless they match RESULT.nc's
    hull_name, lpp and mass attributes (mass relative 1e-6)."""
    from striptheory.api import _as_loading, resolve_condition
    from striptheory.hull import load_hull

    hull = load_hull(args.nonlinear)
    if args.loading:
        from striptheory.loading import read_loading_toml

        loading = read_loading_toml(args.loading)[0]
    else:
        loading = _as_loading(hull, None)[0]
    a = ds.attrs
    what = f"--nonlinear {args.nonlinear}"
    if "hull_name" in a and str(a["hull_name"]) != hull.name:
        raise InputError(f"{what}: hull {hull.name!r} is not the hull of {args.result} ({a['hull_name']!r})")
    if "lpp" in a and _relative_mismatch(float(a["lpp"]), hull.lpp):
        raise InputError(f"{what}: Lpp {hull.lpp:g} m differs from the Lpp of {args.result} "
                         f"({float(a['lpp']):g} m)")
    mass = resolve_condition(hull, loading).mass  # "displacement" resolved (cheap hydrostatics)
    if "mass" in a and _relative_mismatch(float(a["mass"]), mass):
        src = f"--loading {args.loading}" if args.loading else "the hull's [loading]"
        raise InputError(f"{what}: mass {mass:.6g} kg of {src} differs from the mass of "
                         f"{args.result} ({float(a['mass']):.6g} kg); give the loading the RAOs were "
                         "computed with (--loading)")
    return hull, loading


def _warn_spectrum_cut(hs: float, waves, w_lo: float, w_hi: float, text: str) -> None:
    """Warn (UserWarning) when the components in [w_lo, w_hi] hold less than 1 - LOST_ENERGY_WARNING of
    m0 = Hs^2 / 16, stating the Hs actually simulated 4 sqrt(sum a^2 / 2); refuse when they hold ~none."""
    import numpy as np

    from striptheory.timedomain.simulate import LOST_ENERGY_WARNING

    m0 = 0.5 * float(np.sum(waves.amplitude**2))
    m0_req = hs**2 / 16.0
    frac = m0 / m0_req
    span = f"the dataset's wave frequencies {w_lo:.4g}-{w_hi:.4g} rad/s"
    if frac < 1e-6:
        raise InputError(f"--wave: the {text} spectrum has no energy inside {span} (captured m0 fraction "
                         f"{frac:.2g}); compute the dataset on a frequency range that covers the waves")
    if frac < 1.0 - LOST_ENERGY_WARNING:
        warnings.warn(f"the wave spectrum is cut to {span}: {100 * frac:.3g} % of its m0 is inside, so "
                      f"the simulated sea has Hs {4 * math.sqrt(m0):.4g} m, not the requested {hs:g} m",
                      stacklevel=2)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from striptheory import seastate
    from striptheory.dataset import capytaine_layout, read_netcdf, write_netcdf
    from striptheory.hull import hull_input_files
    from striptheory.timedomain.simulate import CumminsModel, simulate
    from striptheory.timedomain.stability import SystemUnstable

    _check_options(args)
    terms = _nonlinear_options(args.terms)
    hull_files = hull_input_files(args.nonlinear) if args.nonlinear else []
    check_output_target(args.output, inputs=(args.result, args.radiation_file, args.loading, *hull_files))
    ds = capytaine_layout(read_netcdf(args.result))
    _check_dofs(ds, args.result)
    from striptheory.validators import check_dataset

    radiation_vars = ("added_mass", "radiation_damping", "added_mass_inf")
    check_dataset(ds, args.result, required=("inertia_matrix", "hydrostatic_stiffness", "excitation_force",
                                             *(() if args.radiation_file else radiation_vars)),
                  optional=(*radiation_vars, "roll_damping_viscous"), consumer="simulate")
    rad = _read_radiation(args.radiation_file) if args.radiation_file else None
    if rad is not None:
        _check_dofs(rad, args.radiation_file)
    hull = loading = None
    if args.nonlinear:
        hull, loading = _load_nonlinear_hull(args, ds)
    model = CumminsModel.from_dataset(ds, forward_speed=args.speed, radiation=rad)
    _check_model(model, args.result, args.radiation_file,
                 check_radiation=rad is not None or not args.nonlinear)
    if model.forward_speed > 0 and rad is None and not args.nonlinear:
        warnings.warn(f"forward speed {model.forward_speed:g} m/s without --radiation-file: the radiation "
                      f"memory is built from the added mass and damping in {args.result} on the encounter "
                      "frequencies of the heading closest to head seas, an approximation at speed; write the "
                      "encounter-frequency radiation dataset with `striptheory rao ... --radiation-output "
                      "RAD.nc` and pass --radiation-file RAD.nc", stacklevel=2)
    beta = np.radians(args.heading)
    w_lo, w_hi = float(model.excitation_omega.min()), float(model.excitation_omega.max())
    if args.wave == "regular":
        omega_ref = 2 * np.pi / args.period
        waves = seastate.regular_wave(args.amplitude, omega_ref, beta)
    else:
        if not w_hi > w_lo:
            raise InputError(f"{args.result}: the excitation is given at one wave frequency only "
                             f"({w_lo:g} rad/s); irregular waves need a band of frequencies")
        omega_ref = 2 * np.pi / args.tp
        if args.wave == "jonswap":
            spec = lambda w: seastate.jonswap(w, args.hs, args.tp, args.gamma)  # noqa: E731
            text = f"JONSWAP Hs {args.hs} m, Tp {args.tp} s, gamma {args.gamma}"
        else:
            spec = lambda w: seastate.bretschneider(w, args.hs, args.tp)  # noqa: E731
            text = f"Bretschneider Hs {args.hs} m, Tp {args.tp} s"
        waves = seastate.random_components(
            spec,
            w_lo,
            w_hi,
            args.components,
            direction=beta,
            spreading=args.spreading,
            seed=args.seed,
            description=text,
        )
        _warn_spectrum_cut(args.hs, waves, w_lo, w_hi, text)
    _check_directions(model, waves, args)
    b_visc = np.zeros((6, 6))
    if args.roll_damping == "dataset":
        b_visc[3, 3] = _dataset_roll_damping(ds, omega_ref, beta, model.forward_speed)
    if args.nonlinear:
        return _run_nonlinear(args, ds, rad, model.forward_speed, waves, b_visc[3, 3], hull, loading, terms)
    speed_form = args.speed_form  # None: STF, the kernel if no heading keeping holds it
    hk = args.heading_keeping or "auto"
    heading_keeping = hk if hk in ("auto", "filtered", "off") else float(hk)
    sk = args.speed_keeping or "auto"
    speed_keeping = sk if sk in ("auto", "off") else float(sk)
    try:
        out = simulate(
            model,
            waves,
            args.duration,
            args.dt,
            radiation=args.method,
            viscous_damping=b_visc,
            roll_quadratic_damping=args.roll_quadratic,
            speed_form=speed_form,
            heading_keeping=heading_keeping,
            speed_keeping=speed_keeping,
            start=args.start,
        )
    except SystemUnstable as exc:
        raise _heading_keeping_advice(exc, args, model.forward_speed) from None
    out.attrs["source_dataset"] = str(args.result)
    out.attrs["viscous_roll_damping_linear"] = float(b_visc[3, 3])
    write_netcdf(out, args.output)
    print(f"{len(out.time)} steps of {args.dt} s, radiation {args.method}; {_speed_text(out)}; "
          f"waves: {waves.description}")
    print(motion_summary(out))
    print(f"written {args.output}")
    return 0


def _speed_text(out) -> str:
    """Forward speed, speed form and heading keeping of a linear run, as its attributes state them."""
    a = out.attrs
    return (f"U = {float(a['forward_speed']):g} m/s, speed form {a['speed_form']}, "
            f"heading keeping {a['heading_keeping']}")


def _heading_keeping_advice(exc, args: argparse.Namespace, speed: float) -> InputError:
    """The system check's refusal, with advice on --heading-keeping when an STF speed run is refused for a
    mode of the horizontal plane (the Munk yaw moment of the bare hull: directional instability)."""
    horizontal = any(share.get("Sway", 0.0) + share.get("Yaw", 0.0) > 0.5 for _, share in exc.modes)
    if not (speed > 0 and (args.speed_form or "stf") == "stf" and horizontal):
        return exc
    if args.heading_keeping == "off":
        tip = ("the bare hull is directionally unstable at speed (the Munk yaw moment): give "
               "--heading-keeping T, an autopilot period T [s] far above the encounter periods (e.g. 30)")
    elif args.heading_keeping in (None, "auto"):
        if args.speed_form is None:  # the default also tried the single-kernel form
            tip = ("neither the filtered autopilot nor a heading keeping of 120, 60 or 30 s holds it, nor "
                   "the single-kernel form tried after them: give a shorter --heading-keeping T (e.g. 15)")
        else:
            tip = ("neither the filtered autopilot nor a heading keeping of 120, 60 or 30 s holds it: give a "
                   "shorter --heading-keeping T (e.g. 15) or --speed-form kernel")
    elif args.heading_keeping == "filtered":
        tip = ("no filtered autopilot design holds it: give --heading-keeping auto or an unfiltered period T "
               "[s] (e.g. 30)")
    else:
        period = float(args.heading_keeping)
        tip = (f"--heading-keeping {period:g} s acts too slowly for the directional "
               f"instability: give a shorter period (e.g. --heading-keeping {0.5 * period:g})")
    return InputError(f"{exc}; {tip}")


_TERMS = {"linear-hydrostatics": ("hydrostatics", "linear"), "no-smith": ("smith_motion", False),
          "no-radiation-immersion": ("radiation_immersion", False),
          "no-radiation-heel": ("radiation_heel", False),
          "no-inertia-coupling": ("inertia_coupling", False), "no-diffraction": ("diffraction", False)}


def motion_summary(out) -> str:
    """``2 x std`` of each motion of a simulation dataset, translations in m, rotations in deg."""
    import numpy as np

    sig = 2 * out.motion.std("time").values
    parts = [f"{d} {np.degrees(v):.4g} deg" if d in ("Roll", "Pitch", "Yaw") else f"{d} {v:.4g} m"
             for d, v in zip(out.dof.values, sig, strict=True)]
    return "2 x std of the motions (about the reference point): " + ", ".join(parts)


def _run_nonlinear(args, ds, rad, speed, waves, b44, hull, loading, opts) -> int:
    import numpy as np

    from striptheory.api import radiation_dataset
    from striptheory.dataset import write_netcdf
    from striptheory.timedomain.nonlinear import NonlinearOptions, build_nonlinear_model, simulate_nonlinear

    options = NonlinearOptions(roll_damping_linear=b44, roll_damping_quadratic=args.roll_quadratic, **opts)
    if rad is None:
        w = np.asarray(ds["omega"].values, dtype=float)
        rad = radiation_dataset(hull, loading, omega=np.linspace(max(w.min(), 0.05), w.max(), 24),
                                forward_speed=speed, method="lewis")
    model = build_nonlinear_model(hull, loading, forward_speed=speed, radiation=rad, excitation=ds,
                                  options=options, dt=args.dt)
    from tqdm import tqdm

    with tqdm(total=int(round(args.duration / args.dt)), desc="nonlinear time steps", unit="step",
              leave=False) as bar:
        sim = simulate_nonlinear(model, waves, args.duration, args.dt, ramp_time=20.0, chunk=500,
                                 progress=bar.update)
    out = sim.to_dataset({"source_dataset": str(args.result), "hull": hull.name, "waves": waves.description,
                          "forward_speed": speed, "dt": args.dt, "duration": args.duration})
    write_netcdf(out, args.output)
    print(f"nonlinear model of {hull.name}: {len(out.time)} steps of {args.dt} s; waves: {waves.description}")
    print(motion_summary(out))
    print(f"written {args.output}")
    return 0


#: names once imported at module level, still reachable as attributes (imported on first access)
_LAZY = {"capytaine_layout": "striptheory.dataset", "read_netcdf": "striptheory.dataset",
         "write_netcdf": "striptheory.dataset", "hull_input_files": "striptheory.hull",
         "LOST_ENERGY_WARNING": "striptheory.timedomain.simulate",
         "CumminsModel": "striptheory.timedomain.simulate", "simulate": "striptheory.timedomain.simulate",
         "seastate": None}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        if _LAZY[name] is None:
            return importlib.import_module(f"striptheory.{name}")
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
