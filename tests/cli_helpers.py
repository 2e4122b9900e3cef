"""Shared helpers of the CLI bad-input tests (the contract of striptheory/errors.py: exit code 2, one
``error:`` line naming the field, no output written)."""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

import cli


def assert_cli_error(capsys, rc: int, outputs: Path | Iterable[Path], *fields: str) -> str:
    """Assert the error contract for a finished ``cli.main`` call; return the error line."""
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    for f in fields:
        assert f in lines[0], (f, lines[0])
    for out in [outputs] if isinstance(outputs, Path) else outputs:
        assert not Path(out).exists(), out
    return lines[0]


def rao_file(folder: Path, root: Path, hull: str, rao_args: list[str]) -> Path:
    """``striptheory rao HULL ARGS -o folder/r.nc`` run from the repository root; the file's path."""
    here = os.getcwd()
    os.chdir(root)
    try:
        path = Path(folder) / "r.nc"
        assert cli.main(["rao", hull, *rao_args, "-o", str(path)]) == 0
    finally:
        os.chdir(here)
    return path


def communicate_after_signal(proc, timeout: float = 20.0) -> tuple[str, str]:
    """``proc.communicate(timeout)`` for a child that was just signalled; if it is still running at the
    timeout, fail with the child's signal state (blocked, ignored, caught masks from /proc) so that a
    lost signal can be told from a slow child."""
    import subprocess

    try:
        return proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        try:
            status = Path(f"/proc/{proc.pid}/status").read_text()
            state = " ".join(line for line in status.splitlines() if line.startswith(("State", "Sig", "Shd")))
        except OSError:
            state = "(no /proc status)"
        proc.kill()
        proc.communicate()
        raise AssertionError(f"the child did not end within {timeout} s of the signal: {state}") from None
