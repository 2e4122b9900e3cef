"""How the ``striptheory`` program ends (striptheory.cli.run_command_line): main's exit code, the exit
handlers run and the output flushed, the interpreter's tear-down skipped; the ordinary exit while
another thread is alive.

Reference: the interpreter's own behaviour, observed from outside in a fresh process: an ``atexit``
handler's output and the exit status, and a ``__del__`` of a ``__main__`` global, which only the
tear-down runs (it prints on an ordinary exit, the third case).
"""

from __future__ import annotations

import subprocess
import sys

_PROGRAM = """
import atexit, sys, threading, time
class Teardown:
    def __del__(self):
        print("teardown ran", flush=True)
keep = Teardown()  # a __main__ global: freed only by the interpreter's tear-down
atexit.register(lambda: print("atexit ran"))
if sys.argv[1] == "thread":
    threading.Thread(target=time.sleep, args=(0.3,)).start()  # alive at the end, not a daemon
sys.argv = ["striptheory", *sys.argv[2:]]
from striptheory.cli import run_command_line
run_command_line()
print("not reached")
"""


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _PROGRAM, *args], capture_output=True, text=True,
                          timeout=120)


def test_a_finished_command_runs_the_exit_handlers_flushes_and_skips_the_teardown():
    res = _run("plain", "hulls")
    assert res.returncode == 0, res.stderr
    assert "series60_cb060" in res.stdout  # the command's own output, flushed
    assert res.stdout.rstrip().endswith("atexit ran")
    assert "teardown ran" not in res.stdout
    assert "not reached" not in res.stdout


def test_the_exit_code_of_an_error_is_kept():
    res = _run("plain", "rao", "no_such_hull_here")
    assert res.returncode == 2
    assert res.stderr.startswith("error: no_such_hull_here")
    assert "atexit ran" in res.stdout and "teardown ran" not in res.stdout


def test_with_another_thread_alive_the_exit_is_the_ordinary_one():
    res = _run("thread", "hulls")
    assert res.returncode == 0, res.stderr
    assert "atexit ran" in res.stdout and "teardown ran" in res.stdout
    assert "not reached" not in res.stdout


_BLAS = """
import os, sys
import striptheory.cli as cli
cli.main = lambda **_: print("blas", [os.environ.get(v) for v in cli.BLAS_THREAD_ENV],
                         "numpy loaded" if "numpy" in sys.modules else "numpy not loaded") or 0
cli.run_command_line()
"""


def test_the_program_runs_blas_on_one_thread_unless_told_otherwise():
    """The BLAS/OpenMP thread counts are set before numpy (and so its BLAS) is loaded, and a value in
    the environment wins (threadpool sizes are read by the BLAS library when it loads)."""
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                                            "MKL_NUM_THREADS")}
    res = subprocess.run([sys.executable, "-c", _BLAS], capture_output=True, text=True, timeout=120, env=env)
    assert "blas ['1', '1', '1'] numpy not loaded" in res.stdout, res.stdout + res.stderr
    res = subprocess.run([sys.executable, "-c", _BLAS], capture_output=True, text=True, timeout=120,
                         env={**env, "OPENBLAS_NUM_THREADS": "3"})
    assert "blas ['3', '1', '1']" in res.stdout, res.stdout + res.stderr
