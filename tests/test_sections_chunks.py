"""The 2-D section solves run in chunks of compiled calls (issue 18: Ctrl-C is taken between two of
them): the chunked solve must give the same numbers, bit for bit, as one call over all frequencies
(Frank: blocks of wave numbers, plain, lid and blended; Lewis: blocks of sections; the Haskind
contraction: blocks of cases), an interrupt must be taken long before a long section solve ends, and a
SIGINT sent to ``striptheory rao`` during its 2-D solve must end it cleanly (exit 130, one line, no
file)."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import communicate_after_signal

from striptheory.interrupts import handle_signals
from striptheory.sections import frank, lewis
from striptheory.sections.frank_fast import frank_fast_kernel
from striptheory.sections.green import expe1_table
from striptheory.sections.lewis import lewis_contour

ROOT = Path(__file__).resolve().parents[1]
# up to K B/2 ~ 3: through the lid blend of irregular="auto" (weights strictly between 0 and 1)
OMEGA = np.linspace(0.3, 5.5, 23)


def _contour():
    return lewis_contour(1.0, 0.8, 0.85, n=40, name="lewis test section")


@pytest.mark.parametrize("irregular", ["auto", "lid", "none"])
def test_frank_in_chunks_is_bit_identical_to_one_call(monkeypatch, irregular):
    c = _contour()
    om, kk, panels, nrm, curv = frank._prepare(c, OMEGA, 1025.0, 9.81, 30, "curvature", irregular, None,
                                               True, "fast")
    lid_from = frank._lid_from(c, irregular)
    rs = np.ascontiguousarray(nrm[:, 1].astype(complex).reshape(panels.n, 1)[None])
    ra = np.ascontiguousarray(nrm[:, [0, 2]].astype(complex)[None])
    whole = frank_fast_kernel(panels.vy, panels.vz, curv, panels.lid_y, float(lid_from[0]),
                              float(lid_from[1]), kk, rs, ra, expe1_table())
    if irregular == "auto":
        assert np.any((whole[4] > 0) & (whole[4] < 1))  # the blend is exercised
    nf = panels.n + panels.lid_y.size - 1
    for per_call in (1, 7):  # 7: not a divisor of the 23 wave numbers
        monkeypatch.setattr(frank, "CHUNK_WORK", per_call * nf**3)
        assert frank.frequency_chunk(nf) == per_call
        chunked = frank._solve_fast(panels, kk, rs, ra, lid_from, curv)
        for a, b in zip(whole, chunked, strict=True):
            assert np.array_equal(a, b)
    # and through the public API: solve_frank with one call per wave number against the default
    monkeypatch.setattr(frank, "CHUNK_WORK", 10**15)
    ref = frank.solve_frank(c, OMEGA, n_panels=30, irregular=irregular)
    monkeypatch.setattr(frank, "CHUNK_WORK", 1)
    one_by_one = frank.solve_frank(c, OMEGA, n_panels=30, irregular=irregular)
    for name in ("added_mass", "damping", "added_mass_inf", "potential"):
        assert np.array_equal(getattr(ref, name), getattr(one_by_one, name)), name
    assert np.all(np.isfinite(ref.added_mass)) and np.max(ref.damping[:, 1, 1]) > 0


def test_lewis_in_blocks_of_sections_is_bit_identical(monkeypatch):
    contours = [lewis_contour(1.0 + 0.1 * i, 0.8, 0.7 + 0.02 * i, n=40, name=f"s{i}") for i in range(5)]
    monkeypatch.setattr(lewis, "CHUNK_WORK", 10**15)
    whole = lewis.solve_lewis_many(contours, OMEGA, threads=1)
    monkeypatch.setattr(lewis, "CHUNK_WORK", 1)  # one section per call
    blocks = lewis.solve_lewis_many(contours, OMEGA, threads=1)
    threaded = lewis.solve_lewis_many(contours, OMEGA, threads=2)
    for a, b, t in zip(whole, blocks, threaded, strict=True):
        for name in ("added_mass", "damping", "added_mass_inf", "potential"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), name
            assert np.array_equal(getattr(a, name), getattr(t, name)), name


def test_haskind_contraction_in_chunks_is_bit_identical(monkeypatch):
    from striptheory.strip import excitation

    rng = np.random.default_rng(3)
    pot = rng.normal(size=(6, 4, 3, 10)) + 1j * rng.normal(size=(6, 4, 3, 10))
    n = 17
    idx = rng.integers(0, 6, n)
    t = rng.random(n)
    conj = rng.random(n) < 0.5
    dphi = rng.normal(size=(n, 4, 10)) + 1j * rng.normal(size=(n, 4, 10))
    # an independent reference: the interpolated (conjugated) potential contracted with numpy
    i1 = np.minimum(idx + 1, 5)
    psi = (1 - t)[:, None, None, None] * pot[idx] + t[:, None, None, None] * pot[i1]
    psi = np.where(conj[:, None, None, None], psi.conj(), psi)
    ref = np.einsum("nsmp,nsp->nsm", psi, dphi)
    monkeypatch.setattr(excitation, "HASKIND_CHUNK_WORK", 10**12)
    whole = excitation.haskind_contraction(pot, idx, t, conj, dphi)
    monkeypatch.setattr(excitation, "HASKIND_CHUNK_WORK", 3 * 4 * 10 * 5)  # 5 cases per call
    chunked = excitation.haskind_contraction(pot, idx, t, conj, dphi)
    assert np.array_equal(whole, chunked)
    assert np.allclose(whole, ref, rtol=1e-12, atol=1e-12)


def test_interrupt_is_taken_between_frequency_chunks():
    """A SIGINT during a long Frank solve of one section (about 2 s of compiled work) is raised within a
    small fraction of it, not when the section is done."""
    c = _contour()
    omega = np.linspace(0.3, 3.0, 8000)
    frank.solve_frank(c, omega[:10], n_panels=60)  # warm: kernels loaded, E1 table built
    t0 = time.perf_counter()
    frank.solve_frank(c, omega[::10], n_panels=60)
    t_tenth = time.perf_counter() - t0  # a tenth of the whole solve
    timer = threading.Timer(2 * t_tenth, os.kill, (os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt), handle_signals():
            frank.solve_frank(c, omega, n_panels=60)
            time.sleep(60)  # not reached when the interrupt is taken during the solve
        elapsed = time.perf_counter() - t0
    finally:
        timer.cancel()
        timer.join()
    # whole solve ~10 t_tenth; the interrupt arrives at 2 t_tenth and is taken at the next chunk end
    assert elapsed < 5 * t_tenth, (elapsed, t_tenth)


_SHIM = textwrap.dedent("""
    import sys
    sys.path.insert(0, {root!r})
    from striptheory.sections import frank
    real = frank.frank_fast_setup
    def announce(*args):  # tell the test that the 2-D solve has begun
        if not getattr(announce, "done", False):
            announce.done = True
            print("2-D solve", flush=True)
        return real(*args)
    frank.frank_fast_setup = announce
    from striptheory.cli import main
    sys.exit(main(sys.argv[1:]))
""")


def test_sigint_during_the_2d_solve_of_rao_exits_130_with_one_line_and_no_file(tmp_path):
    out = tmp_path / "rao.nc"
    # zero speed: the 2-D grid is the 600 wave frequencies, 41 sections: seconds of compiled chunks
    cmd = [sys.executable, "-c", _SHIM.format(root=str(ROOT)), "rao", "series60_cb060", "--speeds", "0",
           "--headings", "180", "--omega", "0.3:3:600", "--quiet", "-o", str(out)]
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            cwd=tmp_path)
    line = proc.stdout.readline()
    assert line.strip() == "2-D solve", (line, proc.communicate())
    time.sleep(0.5)  # into the compiled chunks
    assert proc.poll() is None, proc.communicate()
    t0 = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    stdout, stderr = communicate_after_signal(proc, 60)
    latency = time.perf_counter() - t0
    assert proc.returncode == 130, (proc.returncode, stderr)
    assert stderr.strip() == "interrupted", stderr
    assert "Traceback" not in stderr and "SystemError" not in stderr and stdout == ""
    assert list(tmp_path.iterdir()) == []  # neither rao.nc nor a hidden .rao.nc temporary
    assert latency < 10.0  # to exit, interpreter shutdown included (typically under a second)


def test_threaded_frank_matches_one_thread_and_a_failure_cancels_the_rest():
    from striptheory.interrupts import interruptible_map

    contours = [lewis_contour(1.0 + 0.1 * i, 0.8, 0.8, n=30, name=f"s{i}") for i in range(4)]
    one = frank.solve_frank_many(contours, OMEGA[:6], threads=1, n_panels=24)
    two = frank.solve_frank_many(contours, OMEGA[:6], threads=2, n_panels=24)
    for a, b in zip(one, two, strict=True):
        assert np.array_equal(a.added_mass, b.added_mass) and np.array_equal(a.damping, b.damping)
    assert interruptible_map(lambda x: x * x, range(7), 3) == [0, 1, 4, 9, 16, 25, 36]
    started = []

    def work(i):
        started.append(i)
        if i == 0:
            raise KeyboardInterrupt
        time.sleep(0.2)
        return i

    with pytest.raises(KeyboardInterrupt):
        interruptible_map(work, range(50), 2)
    assert len(started) < 10  # the items not yet started were cancelled


def _same_section(a, b):
    for name in ("omega", "added_mass", "damping", "added_mass_inf", "potential", "panel_y", "panel_normal"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert np.array_equal(a.info["far_field_amplitude"], b.info["far_field_amplitude"])
    assert a.info["n_lid"] == b.info["n_lid"]


def test_kept_setup_gives_the_numbers_of_a_fresh_solve_with_the_same_panelling():
    """solve_frank(setups=...): a second call for the same contour below the first call's highest wave
    number takes up the kept set-up; it must equal, bit for bit, a fresh solve whose panelling (its lid
    sized by the highest wave number) is the same, i.e. one with the first call's top frequency added.
    A call reaching higher, other options or another contour must not take it up."""
    c = _contour()
    setups: dict = {}
    frank.solve_frank(c, OMEGA, n_panels=30, setups=setups)
    assert list(setups) == [id(c)]
    lower = 0.5 * (OMEGA[1:] + OMEGA[:-1])[:15]
    kept = frank.solve_frank(c, lower, n_panels=30, setups=setups)
    fresh = frank.solve_frank(c, np.append(lower, OMEGA[-1]), n_panels=30)
    n = lower.size
    for name in ("added_mass", "damping", "potential"):
        assert np.array_equal(getattr(kept, name), getattr(fresh, name)[:n]), name
    assert np.array_equal(kept.added_mass_inf, fresh.added_mass_inf)
    assert np.array_equal(kept.info["far_field_amplitude"], fresh.info["far_field_amplitude"][:n])
    # not taken up: a higher top frequency (the lid would be too coarse), other options, another contour
    higher = np.linspace(0.3, 8.0, 9)
    _same_section(frank.solve_frank(c, higher, n_panels=30, setups=setups),
                  frank.solve_frank(c, higher, n_panels=30))
    _same_section(frank.solve_frank(c, lower, n_panels=40, setups={id(c): setups[id(c)]}),
                  frank.solve_frank(c, lower, n_panels=40))
    other = lewis_contour(1.0, 0.8, 0.85, n=40, name="another section")
    _same_section(frank.solve_frank(other, lower, n_panels=30, setups={id(other): setups[id(c)]}),
                  frank.solve_frank(other, lower, n_panels=30))
