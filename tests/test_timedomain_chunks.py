"""The linear RK4 runs in chunks of steps (issue 18: Ctrl-C is taken between two compiled calls): the
chunked run must give the same numbers, bit for bit, as one call over all steps, for both memory forms
and for the Python-callback path; the divergence guard must stop the run in a later chunk at the same
step; and a SIGINT sent to ``cli.py simulate`` mid-run must end it cleanly."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import timedomain_analytic as ana
from cli_helpers import communicate_after_signal

from striptheory import seastate
from striptheory.dataset import write_netcdf
from striptheory.timedomain import simulate as sim
from striptheory.timedomain.stability import SimulationDiverged

ROOT = Path(__file__).resolve().parents[1]
OMEGA = np.linspace(0.05, 5.0, 60)


def _case():
    ds = ana.rao_dataset(OMEGA, np.radians([90.0, 135.0, 180.0]))
    waves = seastate.random_components(lambda w: seastate.jonswap(w, 2.0, 9.0), 0.3, 2.0, 20,
                                       direction=np.radians(150.0), seed=7)
    b_visc = np.diag([2e5, 2e5, 0.0, 5e8, 0.0, 2e5 * 625])
    return sim.CumminsModel.from_dataset(ds), waves, b_visc


@pytest.mark.parametrize("radiation", ["statespace", "convolution"])
@pytest.mark.parametrize("python", [False, True])
def test_chunked_run_is_bit_identical_to_one_call(monkeypatch, radiation, python):
    model, waves, b_visc = _case()
    kw = dict(radiation=radiation, viscous_damping=b_visc, roll_quadratic_damping=5e9, ramp_time=5.0,
              kernel_duration=10.0)
    if python:
        kw["extra_force"] = lambda t, x, v: np.zeros(6)
    duration = 10.0 if python else 20.0
    monkeypatch.setattr(sim, "_RK4_CHUNK", 10**9)
    whole = sim.simulate(model, waves, duration, 0.05, **kw)
    monkeypatch.setattr(sim, "_RK4_CHUNK", 37)  # not a divisor of the 200/400 steps
    chunked = sim.simulate(model, waves, duration, 0.05, **kw)
    assert np.max(np.abs(whole.motion.values[:, 3])) > 1e-5  # something happens
    for name in ("motion", "velocity", "acceleration"):
        assert np.array_equal(whole[name].values, chunked[name].values), name
    assert np.all(chunked.acceleration.values[-1] != 0.0)  # the last point's acceleration is computed


def test_divergence_guard_stops_in_a_later_chunk_at_the_same_step(monkeypatch):
    model, waves, b_visc = _case()
    limit = np.full(6, 1e3)
    limit[2] = 1e-3  # heave passes 1 mm some way into the run
    kw = dict(viscous_damping=b_visc, ramp_time=5.0, motion_limit=limit)
    messages = []
    for chunk in (10**9, 5):
        monkeypatch.setattr(sim, "_RK4_CHUNK", chunk)
        with pytest.raises(SimulationDiverged, match=r"diverged at t = .*Heave") as err:
            sim.simulate(model, waves, 30.0, 0.05, **kw)
        messages.append(str(err.value))
    assert messages[0] == messages[1]
    t_stop = float(messages[0].split("t = ")[1].split(" s")[0])
    assert t_stop > 5 * 0.05  # beyond the first chunk of the chunked run


def test_sigint_during_simulate_exits_130_with_one_line_and_no_file(tmp_path):
    rao = tmp_path / "rao.nc"
    ds = ana.rao_dataset(OMEGA, np.radians([90.0, 135.0, 180.0]))
    write_netcdf(ds, rao)
    out = tmp_path / "ts.nc"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    # a long convolution run: several seconds of compiled chunks
    cmd = [sys.executable, str(ROOT / "cli.py"), "simulate", str(rao), "--wave", "jonswap", "--hs", "2",
           "--tp", "9", "--duration", "20000", "--dt", "0.05", "--method", "convolution", "-o", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            cwd=tmp_path)
    time.sleep(10.0)  # imports, set-up, into the integration
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    stdout, stderr = communicate_after_signal(proc, 60)
    assert proc.returncode == 130, (proc.returncode, stderr)
    assert stderr.strip() == "interrupted" and stdout == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rao.nc"]
