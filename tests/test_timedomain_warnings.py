"""Quality warnings of the time-domain hand-over: a non-passive state-space fit and an IRF that does
not reproduce the added mass (Ogilvie) are warned on one line instead of only printed (QA sweep)."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest
from cli_helpers import rao_file

import cli
from striptheory.timedomain.statespace import PASSIVITY_TOLERANCE, passivity_warning

ROOT = Path(__file__).resolve().parents[1]


def test_passivity_warning_only_below_the_round_off_tolerance():
    assert passivity_warning(SimpleNamespace(passivity_fit=0.0, passivity_data=0.0)) is None
    tiny = SimpleNamespace(passivity_fit=0.5 * PASSIVITY_TOLERANCE, passivity_data=0.0)
    assert passivity_warning(tiny) is None
    msg = passivity_warning(SimpleNamespace(passivity_fit=-0.05, passivity_data=0.0))
    assert "not passive" in msg and "-0.05" in msg and "themselves" not in msg
    both = passivity_warning(SimpleNamespace(passivity_fit=-0.05, passivity_data=-0.02))
    assert "coefficients themselves are not passive" in both


@pytest.mark.parametrize("omega, warned", [("0.3:3.0:8", True), ("0.2:4.0:24", False)])
def test_export_warns_when_the_irf_misses_the_ogilvie_relation(tmp_path, capsys, omega, warned):
    """A short, coarse frequency grid cannot carry the retardation kernel: the IRF's added mass (Ogilvie
    relation) misses the data and is warned, naming the entry; a fine grid to high omega is not warned
    by the Ogilvie check, and its kernel reproduces A(w) within a few % of each entry's peak."""
    res = rao_file(tmp_path, ROOT, "hulls/series60_cb060",
                   ["--omega", omega, "--headings", "180", "--method", "lewis", "--quiet"])
    capsys.readouterr()
    assert cli.main(["export", str(res), "--format", "netcdf", "-o", str(tmp_path / "k.nc")]) == 0
    io = capsys.readouterr()
    line = next(s for s in io.out.splitlines() if "Ogilvie consistency" in s)
    error = float(line.rsplit(" ", 1)[1])
    # the exported kernel is fitted to A and B (io/irf_export.py): the fit names the entries it cannot
    # reproduce within 2 % (irf.KERNEL_ADDED_MASS_WARNING, as the convolution does), the sampled kernel's
    # Ogilvie check warns above 10 % (scaled by the diagonal pair)
    kernel = next(s for s in io.out.splitlines() if "kernel A(w) error" in s)
    kernel_error = float(kernel.rsplit(" ", 2)[1]) / 100
    assert f"{error:.2g} relative" in io.err or "Ogilvie relation" not in io.err  # quotes the printed error
    if warned:
        assert "retardation kernel reproduces A[" in io.err and kernel_error > 0.05
    else:
        assert "Ogilvie relation" not in io.err and error < 0.05 and kernel_error < 0.03
