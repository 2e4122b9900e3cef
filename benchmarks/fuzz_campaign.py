"""Independent fuzz campaign of the command line (issue 18); not part of the test suite.

The suite's campaign (tests/test_fuzz_inputs.py) builds malformed inputs with hypothesis strategies.
This script uses another generator: random byte and field mutations of the valid files in ``hulls/``
(hull.toml, loading TOML, offsets and section CSVs, the STL mesh), of a small OBJ mesh, of generator
strings, of small RAO / radiation / time-series netCDF files (dropped, renamed, NaN-filled, scaled,
duplicated, string-typed variables and coordinates; read by plot, export, simulate, loads and
seakeeping) and of command-line option values. Each case runs
``striptheory.cli.main`` in-process and is classed as

- ``ok``: exit 0, no NaN/inf printed or written;
- ``clean``: exit 2 with one ``error:`` line naming a file, field or option of the case (argparse's
  usage errors count as clean);
- ``traceback``: any exception out of ``main`` (MemoryError under the address-space limit included);
- ``nan``: exit 0 but NaN/inf printed or in the output file;
- ``unclear``: an error line that names nothing of the case;
- ``left``: a failed run that left its output file (or a temporary) behind;
- ``slow``: a case stopped by the per-case time limit (not a failure of the contract, reported).

Usage::

    python benchmarks/fuzz_campaign.py --budget 300 --seed 1 [--memory 6G] [--show 5]

Prints a summary table per family and the first examples of each failure class.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import random
import re
import resource
import shutil
import signal
import sys
import tempfile
import time
import traceback
import warnings
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

BAD_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "-0", "1e300", "-1e300", "1e-300", "", "abc", "1e5",
               "3.5", "[1, 2]", "\"x\"", "1,2", "10000000000", "0x10", "true"]
BAD_OPTION_VALUES = ["", "nan", "inf", "-1", "0", "1e300", "1e-300", "0:1e10:4e10", "1:0:5", "a,b", "1,,2",
                     "0.5:1:0", "1e-9:1e-9:1", "--", "x", "180,180", "9" * 40, "-0", "1:2:1e9"]
NUMBER = re.compile(rb"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?")


class CaseTimeout(Exception):
    pass


def _alarm(signum, frame):
    raise CaseTimeout


# --------------------------------------------------------------------------- mutations
def mutate_bytes(rng: random.Random, data: bytes) -> bytes:
    """Random byte-level damage: flips, deletions, duplications, insertions, truncation."""
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if not b:
            b += bytes([rng.randrange(256)])
            continue
        op = rng.choice(["flip", "delete", "dup", "insert", "truncate", "high"])
        i = rng.randrange(len(b))
        if op == "flip":
            b[i] = rng.randrange(256)
        elif op == "delete":
            del b[i:i + rng.randint(1, 64)]
        elif op == "dup":
            j = min(len(b), i + rng.randint(1, 200))
            b[i:i] = b[i:j] * rng.randint(1, 3)
        elif op == "insert":
            b[i:i] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        elif op == "truncate":
            del b[i:]
        else:
            b[i:i] = "\u00e9\udcff".encode("utf-8", "surrogatepass")[: rng.randint(1, 5)]
    return bytes(b)


def mutate_fields(rng: random.Random, data: bytes) -> bytes:
    """Field-level damage of a text table or TOML: a number replaced by a bad one, lines removed,
    duplicated or swapped, a separator changed."""
    lines = data.split(b"\n")
    for _ in range(rng.randint(1, 3)):
        op = rng.choice(["number", "number", "number", "del", "dup", "swap", "sep", "key"])
        if not lines:
            break
        i = rng.randrange(len(lines))
        if op == "number":
            found = list(NUMBER.finditer(lines[i]))
            if found:
                m = rng.choice(found)
                lines[i] = lines[i][:m.start()] + rng.choice(BAD_NUMBERS).encode() + lines[i][m.end():]
        elif op == "del":
            del lines[i]
        elif op == "dup":
            lines[i:i] = [lines[i]] * rng.randint(1, 3)
        elif op == "swap":
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "sep":
            lines[i] = lines[i].replace(b",", rng.choice([b";", b",,", b" ", b""]))
        else:
            lines[i] = lines[i].replace(b"=", rng.choice([b"= [", b"== ", b".x ="]), 1)
    return b"\n".join(lines)


def mutate_text(rng: random.Random, data: bytes) -> bytes:
    return mutate_bytes(rng, data) if rng.random() < 0.35 else mutate_fields(rng, data)


def mutate_generator(rng: random.Random, spec: str) -> str:
    out = mutate_fields(rng, spec.encode()).decode("utf-8", "replace")
    if rng.random() < 0.3:
        out = out.replace(rng.choice([",", "=", ":"]), rng.choice(["", "==", ",,", ":"]), 1)
    return out


def mutate_dataset(rng: random.Random, ds):
    """A copy of ``ds`` with one to three structural or value mutations."""
    import numpy as np

    ds = ds.copy(deep=True)
    for _ in range(rng.randint(1, 3)):
        names = list(ds.data_vars)
        coords = [c for c in ds.coords if ds[c].ndim == 1]
        op = rng.choice(["drop_var", "drop_coord", "nan", "inf", "scale", "string", "dup_coord",
                         "reverse", "subset", "rename", "attr", "zero"])
        if op == "drop_var" and names:
            ds = ds.drop_vars(rng.choice(names))
        elif op == "drop_coord" and coords:
            ds = ds.drop_vars(rng.choice(coords))
        elif op in ("nan", "inf", "scale", "zero") and names:
            v = rng.choice(names)
            vals = np.array(ds[v].values)
            if not np.issubdtype(vals.dtype, np.number) or vals.size == 0:
                continue
            flat = vals.reshape(-1)
            if op == "scale":
                flat *= rng.choice([1e300, -1e200, 1e-300, 0.0])
            elif op == "zero":
                flat[:] = 0
            else:
                flat[rng.randrange(flat.size)] = np.nan if op == "nan" else np.inf
            ds[v] = (ds[v].dims, vals, ds[v].attrs)
        elif op == "string" and (names or coords):
            v = rng.choice(names + coords)
            ds = ds.assign({v: (ds[v].dims, ds[v].values.astype(str))}) if v in names else \
                ds.assign_coords({v: ds[v].values.astype(str)})
        elif op == "dup_coord" and coords:
            c = rng.choice(coords)
            vals = np.array(ds[c].values)
            if vals.size > 1:
                vals[-1] = vals[0]
                ds = ds.assign_coords({c: vals})
        elif op == "reverse" and coords:
            c = rng.choice(coords)
            ds = ds.isel({c: slice(None, None, -1)})
        elif op == "subset" and coords:
            c = rng.choice(coords)
            ds = ds.isel({c: slice(0, rng.choice([0, 1]))})
        elif op == "rename" and names:
            v = rng.choice(names)
            ds = ds.rename({v: v + "_x"})
        elif op == "attr":
            key = rng.choice(list(ds.attrs) or ["forward_speed"])
            ds.attrs[key] = rng.choice(["x", -1.0, 1e300, float("nan"), [1, 2]])
    return ds


# --------------------------------------------------------------------------- seeds
def make_seeds(work: Path) -> dict:
    """Valid inputs to mutate: hull folders copied from hulls/, a loading TOML, an OBJ box and small
    RAO, radiation and time-series datasets computed once."""
    from striptheory.cli import main

    seeds = {"hulls": []}
    for folder in sorted((ROOT / "hulls").iterdir()):
        if (folder / "hull.toml").exists():
            seeds["hulls"].append(folder)
    text = (ROOT / "hulls" / "wigley_III" / "hull.toml").read_text()
    seeds["loading"] = text[text.index("[loading]"):].encode()
    seeds["obj"] = b"\n".join([
        b"v 0 -1 -1", b"v 10 -1 -1", b"v 10 1 -1", b"v 0 1 -1", b"v 0 -1 1", b"v 10 -1 1", b"v 10 1 1",
        b"v 0 1 1", b"f 1 3 2", b"f 1 4 3", b"f 5 6 7", b"f 5 7 8", b"f 1 2 6", b"f 1 6 5", b"f 2 3 7",
        b"f 2 7 6", b"f 3 4 8", b"f 3 8 7", b"f 4 1 5", b"f 4 5 8", b""])
    seeds["generators"] = ["barge:L=20,B=5,T=2,D=4", "wigley:III", "wigley:L=10,B=1,T=0.6",
                           "barge:L=20,B=5,T=2,D=4,stations=11"]
    rao, rad, ts = work / "rao.nc", work / "rad.nc", work / "ts.nc"
    quiet = io.StringIO()
    with contextlib.redirect_stdout(quiet), contextlib.redirect_stderr(quiet):
        loading = _write(work / "base_loading.toml", b"[loading]\nmass = \"displacement\"\n"
                         b"cog = [10, 0, 2]\nradii_of_gyration = [2, 5, 5]\n")
        rc1 = main(["rao", "barge:L=20,B=5,T=2,D=4", "--loading", str(loading),
                    "--omega", "0.3:1.6:8", "--headings", "90,135,180", "--speeds", "0",
                    "--section-frequencies", "12", "-o", str(rao), "--radiation-output", str(rad)])
        rc2 = main(["simulate", str(rao), "--wave", "regular", "--duration", "20", "--dt", "0.1",
                    "-o", str(ts)])
    if rc1 or rc2:
        raise SystemExit(f"seed runs failed ({rc1}, {rc2}): {quiet.getvalue()[-2000:]}")
    seeds["rao"], seeds["rad"], seeds["ts"] = rao, rad, ts
    return seeds


def _write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


# --------------------------------------------------------------------------- cases
def case_hull(rng, seeds, case_dir: Path):
    """A copy of a hull folder with hull.toml or its geometry file mutated; hydrostatics or rao."""
    src = rng.choice(seeds["hulls"])
    dst = case_dir / src.name
    shutil.copytree(src, dst)
    files = [p for p in dst.iterdir() if p.suffix in (".toml", ".csv", ".stl")]
    target = rng.choice(files)
    data = target.read_bytes()
    target.write_bytes(mutate_bytes(rng, data) if target.suffix == ".stl" else mutate_text(rng, data))
    family = {".toml": "hull.toml", ".csv": "offsets/sections CSV", ".stl": "mesh"}[target.suffix]
    if rng.random() < 0.8 or target.suffix == ".stl":
        argv = ["hydrostatics", str(dst)]
    else:
        argv = ["rao", str(dst), "--omega", "0.5:1.5:2", "--headings", "180", "--speeds", "0",
                "--section-frequencies", "6", "--stations", "11", "-o", str(case_dir / "out.nc")]
        argv = [a for a in argv if a not in ("--stations", "11")]
    return family, argv, [target.name, dst.name, "hull.toml", "stations"]


def case_loading(rng, seeds, case_dir: Path):
    path = _write(case_dir / "loading.toml", mutate_text(rng, seeds["loading"]))
    argv = ["rao", "wigley:III", "--loading", str(path), "--omega", "3:6:2", "--headings", "180",
            "--speeds", "0", "--section-frequencies", "6", "-o", str(case_dir / "out.nc")]
    return "loading TOML", argv, ["loading.toml"]


def case_mesh(rng, seeds, case_dir: Path):
    _write(case_dir / "box.obj", mutate_text(rng, seeds["obj"]))
    toml = _write(case_dir / "hull.toml", b"[hull]\ngeometry = \"box.obj\"\ndraught = 0.5\n")
    return "mesh", ["hydrostatics", str(case_dir)], ["box.obj", "hull.toml", str(case_dir), "draught"] + \
        [str(toml)]


def case_generator(rng, seeds, case_dir: Path):
    spec = mutate_generator(rng, rng.choice(seeds["generators"]))
    if rng.random() < 0.7:
        argv = ["hydrostatics", spec]
    else:
        argv = ["rao", spec, "--loading", str(case_dir.parent / "base_loading.toml"), "--omega", "0.5:1.5:2",
                "--headings", "180", "--speeds", "0", "--section-frequencies", "6",
                "-o", str(case_dir / "out.nc")]
    head = spec.split(":")[0]
    return "generator string", argv, [spec, head, "hull", "L=", "B=", "T=", "D=", "stations"]


def case_netcdf(rng, seeds, case_dir: Path):
    from striptheory.dataset import read_netcdf, write_netcdf

    kind = rng.choice(["rao", "rao", "rad", "ts"])
    src = seeds[kind]
    path = case_dir / f"in_{kind}.nc"
    if rng.random() < 0.25:
        _write(path, mutate_bytes(rng, src.read_bytes()))
    else:
        try:
            write_netcdf(mutate_dataset(rng, read_netcdf(src)), path, allow_nonfinite=True)
        except Exception:  # a mutation xarray or the writer cannot make: not a case
            return None
    out = case_dir / "out"
    if kind == "ts":
        argv = ["plot", str(path), "-o", str(out) + ".png"]
    else:
        cmd = rng.choice(["plot", "export", "simulate", "loads", "seakeeping"])
        if kind == "rad" and cmd != "plot":
            cmd = "export"
            argv = ["export", str(seeds["rao"]), "--radiation-file", str(path), "--format",
                    rng.choice(["wamit", "bemio", "netcdf"]), "--irf-duration", "10", "--irf-dt", "0.1",
                    "-o", str(out) + ".nc"]
        elif cmd == "plot":
            argv = ["plot", str(path), "-o", str(out) + ".png"]
        elif cmd == "export":
            argv = ["export", str(path), "--format", rng.choice(["wamit", "bemio", "netcdf"]),
                    "--irf-duration", "10", "--irf-dt", "0.1", "-o", str(out) + ".nc"]
        elif cmd == "loads":
            argv = ["loads", str(path), "--cuts", "5", "-o", str(out) + ".nc"]
        elif cmd == "seakeeping":
            argv = ["seakeeping", str(path), "--hs", "2", "--tp", "8", "-o", str(out) + ".nc"]
        else:
            argv = ["simulate", str(path), "--wave", rng.choice(["regular", "jonswap"]), "--duration", "10",
                    "--dt", "0.1", "--components", "20", "-o", str(out) + ".nc"]
    return f"netCDF ({argv[0]})", argv, [path.name]


def case_option(rng, seeds, case_dir: Path):
    """A valid command line with one option value replaced (or an option repeated)."""
    base = rng.choice([
        ["hydrostatics", "barge:L=20,B=5,T=2,D=4", "--draught", "2", "--mass", "2e5", "--lcg", "10",
         "--vcg", "2", "--rho", "1025", "--trim", "0"],
        ["rao", "barge:L=20,B=5,T=2,D=4", "--loading", str(case_dir.parent / "base_loading.toml"),
         "--omega", "0.5:1.5:2", "--headings", "180", "--speeds", "0", "--section-frequencies", "6",
         "--rho", "1025", "-o", str(case_dir / "out.nc")],
        ["simulate", str(seeds["rao"]), "--wave", "jonswap", "--hs", "1", "--tp", "8", "--duration", "10",
         "--dt", "0.1", "--components", "20", "--heading", "180", "--seed", "2",
         "-o", str(case_dir / "o.nc")],
        ["export", str(seeds["rao"]), "--format", "wamit", "--irf-duration", "10", "--irf-dt", "0.1",
         "--length-scale", "1", "-o", str(case_dir / "o.nc")],
        ["plot", str(seeds["rao"]), "--dofs", "Heave,Pitch", "-o", str(case_dir / "o.png")],
    ])
    argv = list(base)
    slots = [i for i in range(1, len(argv)) if argv[i - 1].startswith("-") and argv[i - 1] not in ("-o",)]
    i = rng.choice(slots)
    option = argv[i - 1]
    if rng.random() < 0.15:
        argv += [option, rng.choice(BAD_OPTION_VALUES)]
    else:
        argv[i] = rng.choice(BAD_OPTION_VALUES) if rng.random() < 0.8 else mutate_generator(rng, argv[i])
    return "CLI option values", argv, [option, option.lstrip("-")]


FAMILIES = [(case_hull, 3), (case_loading, 1), (case_mesh, 1), (case_generator, 2), (case_netcdf, 3),
            (case_option, 3)]


# --------------------------------------------------------------------------- run and classify
_NAN = re.compile(r"(?<![A-Za-z_.])(nan|inf)(?![A-Za-z_])", re.IGNORECASE)  # not "0..inf"
#: lines that echo text fields of the input (hull.toml's name and source): a mutated name "S-inf" or
#: source "Journee (nan)" is the user's text, not a non-finite number
_ECHO = ("hull: ", "source: ")
#: names printed by the commands that hold "inf" (the export's report "A(inf): the dataset's, ..."): not
#: a non-finite number
_NAMES_WITH_INF = ("A(inf)",)


def _without_names(line: str) -> str:
    for name in _NAMES_WITH_INF:
        line = line.replace(name, "")
    return line


def _output_has_nan(paths) -> bool:
    import numpy as np
    import xarray as xr

    for p in paths:
        if p.suffix == ".nc" and p.exists():
            try:
                with xr.open_dataset(p) as ds:
                    for v in ds.data_vars:
                        if "nonfinite_meaning" in ds[v].attrs:  # the file says what they mean
                            continue                              # (validators.NONFINITE_MEANING)
                        vals = np.asarray(ds[v].values)
                        if np.issubdtype(vals.dtype, np.number) and not np.all(np.isfinite(vals)):
                            return True
            except Exception:
                return True
    return False


def run_case(argv, names, case_dir: Path, limit: float):
    from striptheory.cli import main

    out, err = io.StringIO(), io.StringIO()
    signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, limit)
    tb = None
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rc = main(argv)
    except SystemExit as exc:
        rc = exc.code if isinstance(exc.code, int) else 2
    except CaseTimeout:
        return "slow", "", None
    except BaseException:  # noqa: BLE001 - anything else is what the campaign counts
        tb = traceback.format_exc()
        rc = None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
    stderr = err.getvalue()
    outputs = [p for p in case_dir.iterdir() if p.name.startswith(("out", "o."))]
    if tb is not None:
        return "traceback", tb.strip().splitlines()[-1], tb
    if rc == 0:
        printed = out.getvalue() + stderr
        nan_printed = [ln for ln in printed.splitlines() if _NAN.search(_without_names(ln))
                       and not ln.startswith(("warning:", *_ECHO))]
        if nan_printed or _output_has_nan(outputs):
            return "nan", (nan_printed or ["in the output file"])[0][:200], None
        return "ok", "", None
    leftovers = [p for p in case_dir.rglob("*") if ".tmp" in p.name or "striptheory-tmp" in p.name]
    if outputs or leftovers:
        return "left", f"{[p.name for p in outputs + leftovers]} after exit {rc}", None
    lines = [ln for ln in stderr.strip().splitlines() if ln.startswith("error:")]
    if "usage:" in stderr and rc == 2:  # argparse
        return "clean", "", None
    if rc == 2 and len(lines) == 1:
        msg = lines[0]
        mentioned = [n for n in names + [Path(a).name for a in argv] + [a for a in argv if a.startswith("-")]
                     if n and len(n) > 1 and n in msg]
        return ("clean", "", None) if mentioned else ("unclear", msg[:200], None)
    if rc == 130:
        return "traceback", "exit 130 without an interrupt", None
    return "unclear", f"exit {rc}: {stderr.strip()[:200]!r}", None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--budget", type=float, default=300.0, help="seconds to run (default 300)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--limit", type=float, default=20.0, help="seconds per case before it counts as slow")
    ap.add_argument("--memory", default="6G", help="address-space limit of this process (MemoryError beyond)")
    ap.add_argument("--show", type=int, default=4, help="examples shown per failure class")
    args = ap.parse_args(argv)
    units = {"G": 1024**3, "M": 1024**2}
    mem = int(float(args.memory[:-1]) * units[args.memory[-1].upper()]) if args.memory[-1].isalpha() \
        else int(args.memory)
    resource.setrlimit(resource.RLIMIT_AS, (mem, resource.getrlimit(resource.RLIMIT_AS)[1]))
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="striptheory-campaign-"))
    try:
        seeds = make_seeds(work)
        counts: dict[str, Counter] = defaultdict(Counter)
        examples: dict[str, list] = defaultdict(list)
        start, n = time.monotonic(), 0
        pool = [f for f, w in FAMILIES for _ in range(w)]
        while time.monotonic() - start < args.budget:
            n += 1
            case_dir = work / f"case{n}"
            case_dir.mkdir()
            made = rng.choice(pool)(rng, seeds, case_dir)
            if made is None:
                shutil.rmtree(case_dir, ignore_errors=True)
                continue
            family, case_argv, names = made
            verdict, detail, tb = run_case(case_argv, names, case_dir, args.limit)
            counts[family][verdict] += 1
            seen = {d for _, _, d, _ in examples[verdict]}
            if verdict not in ("ok", "clean") and len(examples[verdict]) < args.show and detail not in seen:
                examples[verdict].append((family, case_argv, detail, tb))
            shutil.rmtree(case_dir, ignore_errors=True)
        elapsed = time.monotonic() - start
    finally:
        shutil.rmtree(work, ignore_errors=True)
    classes = ["ok", "clean", "traceback", "nan", "unclear", "left", "slow"]
    print(f"\nfuzz campaign: {sum(sum(c.values()) for c in counts.values())} cases in {elapsed:.0f} s "
          f"(seed {args.seed})\n")
    print(f"{'family':28s}" + "".join(f"{c:>10s}" for c in classes))
    total = Counter()
    for family in sorted(counts):
        total.update(counts[family])
        print(f"{family:28s}" + "".join(f"{counts[family][c]:10d}" for c in classes))
    print(f"{'total':28s}" + "".join(f"{total[c]:10d}" for c in classes))
    for verdict, items in ((v, i) for v, i in examples.items() if i):
        print(f"\n--- {verdict} (first {len(items)})")
        for family, case_argv, detail, tb in items:
            print(f"[{family}] {' '.join(case_argv)}\n    {detail}")
            if tb and verdict == "traceback":
                print("    " + "\n    ".join(tb.strip().splitlines()[-6:]))
    return 0 if all(total[c] == 0 for c in ("traceback", "nan", "unclear", "left")) else 1


if __name__ == "__main__":
    sys.exit(main())
