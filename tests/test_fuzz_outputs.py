"""Output targets and interrupts (issue 18): special files refused, one file for two outputs refused,
temporary files recognisable and cleaned, SIGINT/SIGTERM leave nothing behind, the writers' NaN guard."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from cli_helpers import communicate_after_signal

from striptheory.dataset import write_netcdf
from striptheory.errors import InputError
from striptheory.interrupts import compiled_section, handle_signals
from striptheory.io.atomic import (
    TMP_MARKER,
    atomic_path,
    check_distinct_outputs,
    check_output_target,
    remove_stale_temporaries,
)

ROOT = Path(__file__).resolve().parents[1]


def _no_temporaries(folder: Path) -> bool:
    return not [p for p in folder.iterdir() if TMP_MARKER in p.name or ".tmp-" in p.name]


def test_symlink_target_is_refused_and_kept(tmp_path):
    real = tmp_path / "real.nc"
    real.write_text("keep")
    link = tmp_path / "link.nc"
    link.symlink_to(real)
    with pytest.raises(InputError, match="link.nc: is a symbolic link"):
        check_output_target(link)
    with pytest.raises(InputError, match="symbolic link"), atomic_path(link) as tmp:
        tmp.write_text("new")
    assert link.is_symlink() and real.read_text() == "keep"
    assert _no_temporaries(tmp_path)


def test_fifo_target_is_refused(tmp_path):
    fifo = tmp_path / "pipe.nc"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="pipe.nc: is a FIFO"):
        check_output_target(fifo, option="-o")


def test_device_target_is_refused():
    with pytest.raises(InputError, match="is a device"):
        check_output_target("/dev/null")


def test_one_file_for_two_outputs_is_refused(tmp_path):
    out = tmp_path / "x.nc"
    with pytest.raises(InputError, match="--radiation-output .*x.nc: is also given as -o"):
        check_distinct_outputs(**{"-o": out, "--radiation-output": tmp_path / "." / "x.nc"})
    check_distinct_outputs(**{"-o": out, "--radiation-output": None})


def test_rao_cli_refuses_o_equal_radiation_output(tmp_path, capsys):
    from cli import main

    out = tmp_path / "x.nc"
    rc = main(["rao", "barge:L=20,B=5,T=2", "--omega", "0.5:1:2", "--headings", "180", "--speeds", "0",
               "-o", str(out), "--radiation-output", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.startswith("error: --radiation-output") and "-o" in err, err
    assert not out.exists()


def test_temporary_names_are_recognisable_and_stale_ones_removed(tmp_path):
    target = tmp_path / "res.nc"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".res.nc{TMP_MARKER}{dead.pid}-abc.nc"
    stale.write_text("left by a killed run")
    alive = tmp_path / f".res.nc{TMP_MARKER}{os.getpid()}-def.nc"
    alive.write_text("a run in progress")
    seen = []
    with atomic_path(target) as tmp:
        seen.append(tmp.name)
        tmp.write_text("ok")
    assert TMP_MARKER in seen[0] and str(os.getpid()) in seen[0]
    assert not stale.exists() and alive.exists() and target.read_text() == "ok"
    alive.unlink()
    assert remove_stale_temporaries(tmp_path) == []


def test_interrupt_inside_a_compiled_section_is_raised_after_it():
    # the handler the process had (Python's default, or SIG_IGN in a job started in the background by
    # a shell without job control) is the one restored
    before = signal.getsignal(signal.SIGINT)
    done = []
    with pytest.raises(KeyboardInterrupt), handle_signals(), compiled_section():
        os.kill(os.getpid(), signal.SIGINT)
        done.append("the section ran to its end")
    assert done
    assert signal.getsignal(signal.SIGINT) is before


@pytest.mark.parametrize("sig, rc, line", [(signal.SIGTERM, 143, "terminated"),
                                           (signal.SIGINT, 130, "interrupted")])
def test_signal_while_writing_leaves_no_temporary(tmp_path, sig, rc, line):
    script = textwrap.dedent(f"""
        import sys, time
        sys.path.insert(0, {str(ROOT)!r})
        from striptheory.interrupts import Terminated, handle_signals
        from striptheory.io.atomic import atomic_path
        try:
            with handle_signals(), atomic_path({str(tmp_path / 'out.txt')!r}) as tmp:
                tmp.write_text("half")
                print("writing", flush=True)
                for _ in range(300):  # short sleeps: a signal landing just before a sleep starts
                    time.sleep(0.1)  # is taken at the next one (one long sleep would hide it)
        except Terminated:
            print("terminated", file=sys.stderr); sys.exit(143)
        except KeyboardInterrupt:
            print("interrupted", file=sys.stderr); sys.exit(130)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    assert proc.stdout.readline().strip() == "writing"
    proc.send_signal(sig)
    _, err = communicate_after_signal(proc, 20)
    assert proc.returncode == rc and err.strip() == line
    assert list(tmp_path.iterdir()) == []


def test_writer_nan_guard_names_the_variable_and_writes_nothing(tmp_path):
    ds = xr.Dataset({"heave": (("omega",), np.array([1.0, np.nan, 2.0]))},
                    coords={"omega": [0.5, 1.0, 1.5]})
    out = tmp_path / "x.nc"
    with pytest.raises(InputError, match=r"x.nc: not written, heave has NaN at omega=1 "):
        write_netcdf(ds, out)
    assert not out.exists() and _no_temporaries(tmp_path)
    write_netcdf(ds, out, allow_nonfinite=True)
    assert out.exists()


@pytest.mark.parametrize("sig, rc, line", [(signal.SIGTERM, 143, "terminated"),
                                           (signal.SIGINT, 130, "interrupted")])
def test_the_command_line_exit_code_names_the_signal(sig, rc, line):
    """SIGTERM during a command is exit 143 'terminated', not taken for a Ctrl-C (Terminated is a
    KeyboardInterrupt: an inner ``except KeyboardInterrupt`` in the CLI once turned it into 130)."""
    script = textwrap.dedent(f"""
        import argparse, sys, time
        sys.path.insert(0, {str(ROOT)!r})
        from striptheory import cli

        def build_parser(argv):
            def run(args):
                print("running", flush=True)
                for _ in range(300):  # short sleeps: a signal landing just before a sleep starts
                    time.sleep(0.1)  # is taken at the next one (one long sleep would hide it)
            parser = argparse.ArgumentParser()
            parser.set_defaults(_run=run)
            return parser

        cli.build_parser = build_parser
        sys.exit(cli.main([]))
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    assert proc.stdout.readline().strip() == "running"
    proc.send_signal(sig)
    _, err = communicate_after_signal(proc, 20)
    assert (proc.returncode, err.strip()) == (rc, line)


def test_stale_temporaries_of_a_name_with_glob_characters_are_removed(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".run[1].nc{TMP_MARKER}{dead.pid}-abc.nc"
    stale.write_text("left by a killed run")
    other = tmp_path / f".run1.nc{TMP_MARKER}{dead.pid}-abc.nc"  # another target's: '[1]' is no pattern
    other.write_text("left by a killed run")
    assert remove_stale_temporaries(tmp_path, "run[1].nc") == [stale]
    assert other.exists()
