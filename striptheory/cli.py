"""Console entry point ``striptheory``: parses arguments, calls the package, prints, exits.

Each sub-command lives in its own module in :mod:`striptheory.commands` and defines

* ``NAME`` (the sub-command), ``HELP`` (one line),
* ``add_arguments(parser)`` and ``run(args) -> int``.

Commands are discovered automatically. Only the command being run is imported: the others are listed
from the ``NAME`` and ``HELP`` constants read from their source, so ``striptheory --help`` and
``striptheory CMD --help`` stay fast (a command module imports only light modules at module level).
Bad input raises :class:`striptheory.errors.InputError`, which is printed as one ``error:`` line with
exit code 2.

The same entry point runs as ``striptheory``, ``python -m striptheory`` and, in a source checkout,
``python cli.py``; as a program it ends without the interpreter's tear-down (:func:`run_command_line`).
"""

from __future__ import annotations

import argparse
import ast
import importlib
import pkgutil
import re
import sys
import warnings
from pathlib import Path

from striptheory import __version__, commands
from striptheory.errors import ConvergenceError, InputError, one_line


class _Parser(argparse.ArgumentParser):
    """Argument errors as one ``error:`` line (and exit code 2), like every other bad input; the usage
    is one ``--help`` away. A negative number after an option needs ``--option=-1``: argparse
    otherwise reads it as an option, and the hint says so."""

    def error(self, message: str):
        hint = (" (if the value is negative, write --option=-1)" if "expected one argument" in message
                else "")
        print(f"error: {self.prog}: {message}{hint} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(2)


def _header(info: pkgutil.ModuleInfo) -> tuple[str, str] | None:
    """``(NAME, HELP)`` of a command module read from its source without importing it; None when they
    are not plain string constants (the module is then imported)."""
    path = Path(info.module_finder.path) / f"{info.name}.py"
    try:
        text = path.read_text(encoding="utf-8")
        # the constants stand before the functions: parse the part up to the first top-level def/class
        # (a statement boundary; every command is parsed on every call, the whole files took ~30 ms)
        cut = re.search(r"^(?:def|class|async def|@)\b", text, re.M)
        tree = ast.parse(text[:cut.start()] if cut else text)
    except (OSError, SyntaxError, UnicodeDecodeError):
        return None
    found: dict[str, str] = {}
    for node in tree.body:
        if (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)
                and node.targets[0].id in ("NAME", "HELP") and isinstance(node.value, ast.Constant)
                and isinstance(node.value.value, str)):
            found[node.targets[0].id] = node.value.value
    return (found["NAME"], found["HELP"]) if len(found) == 2 else None


def _command_infos():
    return [info for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name)
            if not info.name.startswith("_")]


def _selected(argv: list[str]) -> str | None:
    """The sub-command named on the command line (the first argument not an option)."""
    for arg in argv:
        if not arg.startswith("-"):
            return arg
    return None


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The ``striptheory`` parser. With ``argv``, only the command it names is imported (the others get
    a help line only); without, every command is imported and fully defined."""
    parser = _Parser(
        prog="striptheory",
        description="Ship motions in waves by strip theory, and manoeuvring, from a hull.",
        epilog="Embedded hulls (by name, from any folder): striptheory hulls",
    )
    parser.add_argument("--version", action="version", version=f"striptheory {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = None if argv is None else _selected(argv)
    for info in _command_infos():
        header = None if argv is None else _header(info)
        if header is not None and header[0] != wanted:
            sub.add_parser(header[0], help=header[1], description=header[1])
            continue
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run, _module=module)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings on the command line: one ``warning:`` line each (no source location)."""
    print(f"warning: {one_line(message)}", file=sys.stderr if file is None else file)


def main(argv: list[str] | None = None, *, hide_unused_dask: bool = False) -> int:
    """Run a sub-command; Ctrl-C (anywhere, start-up imports included) is one ``interrupted`` line and
    exit 130, SIGTERM one ``terminated`` line and exit 143, with no temporary file left behind.

    ``hide_unused_dask`` (the program, :func:`run_command_line`, whose process ends with the command):
    for a command that does not use dask (:func:`_hide_unused_dask`), dask is made unimportable first."""
    from striptheory.interrupts import Terminated, handle_signals

    try:
        with handle_signals():
            return _main(argv, hide_unused_dask=hide_unused_dask)
    except Terminated:
        print("terminated", file=sys.stderr)
        return 143
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except SystemError as exc:  # Ctrl-C inside a compiled (numba) call surfaces as a SystemError
        cause, seen = exc, set()
        while cause is not None and id(cause) not in seen:  # possibly several SystemErrors deep
            seen.add(id(cause))
            if isinstance(cause, KeyboardInterrupt):
                print("terminated" if isinstance(cause, Terminated) else "interrupted", file=sys.stderr)
                return 143 if isinstance(cause, Terminated) else 130
            cause = cause.__cause__ or cause.__context__
        raise


#: the collector's threshold for its youngest generation in the program (:func:`run_command_line`)
_GC_YOUNG = 10_000


def _hide_unused_dask(command_module) -> bool:
    """Make dask unimportable in this process (``sys.modules["dask"] = None``, the import system's own
    way) unless ``command_module`` declares ``USES_DASK = True`` (``sweep``) or dask is imported
    already; returns whether it did. Only for the program, whose process ends with the command.

    Where dask is installed (the ``sweep`` and ``test`` extras), xarray imports ``dask.array`` (and
    with it ``scipy.fft``, ``fftpack``, ``sparse``, ``special``) on the first Variable it makes, only
    to ask whether the data are a dask array: 0.3-0.4 s CPU of a small ``rao`` process, none of which
    the commands here use (their data are numpy arrays). xarray takes a dask that cannot be imported
    as absent (its probe catches the ImportError), as in a core install (docs/startup.md)."""
    if getattr(command_module, "USES_DASK", False) or "dask" in sys.modules:
        return False
    sys.modules["dask"] = None
    return True


#: thread pools of the BLAS and OpenMP runtimes in the ``striptheory`` program: one thread unless the
#: environment says otherwise. The linear algebra here is small (tens to a few hundred unknowns), where
#: a threaded BLAS spins instead of working: with the other core of this 2-core machine busy, the
#: PDStrip-sized ``rao`` process took 3.3-4.0 s (3.0-3.2 s user CPU) with OpenBLAS's 2 threads against
#: 1.9-3.7 s (1.75-2.4 s) with one, interleaved (docs/startup.md). Numba's kernels are serial.
BLAS_THREAD_ENV = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def run_command_line() -> None:
    """The ``striptheory`` program (the console script, ``python -m striptheory``): :func:`main` on
    ``sys.argv``, then the process ends without the interpreter's tear-down.

    Freeing every object of a finished run (numba's and LLVM's, pandas', xarray's, a garbage
    collection) costs 0.2-0.4 s of CPU after a small ``rao`` run, a fifth of the process
    (docs/startup.md). What an ordinary exit does that can matter is done first: it waits for other
    (non-daemon) threads, so with one alive the exit is the ordinary one; the exit handlers run
    (``atexit``: logging's, ``weakref.finalize`` ones such as temporary folders, the libraries' own)
    and stdout and stderr are flushed; then ``os._exit`` with main's exit code (as mypy's
    ``--fast-exit`` does). An exception out of :func:`main` (argparse's exit for ``--help``, a bug's
    traceback) leaves the ordinary way. :func:`main` itself returns (tests, scripts). The garbage
    collector's youngest generation is collected every :data:`_GC_YOUNG` allocations instead of 700,
    and the BLAS/OpenMP pools get one thread (:data:`BLAS_THREAD_ENV`) unless the environment sets them.
    A command that does not use dask runs with dask hidden (:func:`_hide_unused_dask`).
    """
    import atexit
    import gc
    import os
    import threading

    for name in BLAS_THREAD_ENV:  # before numpy loads its BLAS; a value the user set is kept
        os.environ.setdefault(name, "1")
    # A run's imports make ~170 000 long-lived objects; the collector's young generation, every 700
    # allocations by default, scans them again and again: 0.2 s of a small rao process, 0.1 s at
    # 10 000 (young garbage waits for that many allocations: bounded, and rare in numpy code).
    young, *older = gc.get_threshold()
    gc.set_threshold(max(young, _GC_YOUNG), *older)
    code = main(hide_unused_dask=True)
    others = [t for t in threading.enumerate() if t is not threading.main_thread() and not t.daemon]
    run_exit_handlers = getattr(atexit, "_run_exitfuncs", None)  # CPython's own (undocumented)
    if others or run_exit_handlers is None:
        sys.exit(code)
    run_exit_handlers()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):  # a closed or broken pipe: the ordinary exit reports it
        sys.exit(code)
    os._exit(code)


def _main(argv: list[str] | None = None, *, hide_unused_dask: bool = False) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    if hide_unused_dask:
        _hide_unused_dask(args._module)
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            return int(args._run(args) or 0)
    except (InputError, ConvergenceError) as exc:  # a loading that cannot float is bad input too
        print(f"error: {one_line(exc)}", file=sys.stderr)
        return 2
    except (FileNotFoundError, IsADirectoryError, PermissionError, FileExistsError,
            NotADirectoryError) as exc:
        print(f"error: {one_line(exc.filename)}: {exc.strerror}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. `head`: not an error of the run
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    run_command_line()
