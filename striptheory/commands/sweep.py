"""``striptheory sweep SWEEP.toml``: a design sweep (hull, loading and method variants x speeds x
headings) on a dask.distributed cluster, stored per variant, resumable; see docs/sweep.md."""

from __future__ import annotations

import argparse

NAME = "sweep"
HELP = "design sweep of hull/loading/method variants on a dask cluster -> folder of netCDF + sweep.nc"
#: the program leaves dask importable for this command only (striptheory.cli._hide_unused_dask)
USES_DASK = True


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("sweep", help="sweep TOML file ([sweep], optional [loading], [grid], [[variant]])")
    parser.add_argument("-o", "--output", help="output folder (default <sweep file stem>_sweep); a rerun "
                        "into the same folder resumes: finished variants are not recomputed")
    parser.add_argument("--workers", type=int, default=2,
                        help="worker processes of the local cluster, one thread each (default 2)")
    parser.add_argument("--threads", action="store_true",
                        help="local cluster of threads instead of processes (no speed-up: the GIL)")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                        help="use a running dask.distributed scheduler instead of a local cluster")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from striptheory.errors import InputError
    from striptheory.io.atomic import check_output_target
    from striptheory.sweep import COMBINED, INDEX, read_sweep, run_sweep

    if args.workers < 1:
        raise InputError(f"--workers {args.workers}: need at least 1")
    spec = read_sweep(args.sweep)
    out = Path(args.output) if args.output else Path(f"{Path(args.sweep).stem}_sweep")
    check_output_target(out, folder=True, option="-o")
    result = run_sweep(spec, out, scheduler=args.scheduler, n_workers=args.workers,
                       processes=not args.threads, progress=not args.quiet)
    print(f"{len(spec.variants)} variants: {len(result.computed)} computed, {len(result.skipped)} already "
          f"done, {len(result.failed)} failed ({result.seconds:.1f} s)")
    for name in result.failed:
        print(f"  failed {name}: {result.dataset['error'].sel(variant=name).item()}")
    print(f"wrote {out / COMBINED} and {out / INDEX}")
    return 1 if result.failed else 0
