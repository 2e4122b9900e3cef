"""``striptheory loads``: the load and added-resistance variables written next to the RAOs; bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cli
from striptheory.dataset import read_netcdf
from tests.cli_helpers import assert_cli_error, rao_file

ROOT = Path(__file__).resolve().parents[1]
RAO_ARGS = ["--headings", "180,120", "--froude", "0.2", "--omega", "0.9:1.8:3", "--section-frequencies",
            "12", "--surge-zero-frequency", "lamb", "--quiet"]


@pytest.fixture(scope="module")
def rao(tmp_path_factory):
    return rao_file(tmp_path_factory.mktemp("loads_cli"), ROOT, "hulls/wigley_III", RAO_ARGS)


def test_loads_command_writes_closing_loads(rao, tmp_path):
    out = tmp_path / "l.nc"
    hull = str(ROOT / "hulls" / "wigley_III")   # the file names "hulls/wigley_III", relative to the root
    args = ["loads", str(rao), "--hull", hull, "--cuts", "9", "--added-resistance", "-o", str(out)]
    assert cli.main(args) == 0
    ds = read_netcdf(out)
    vbm = ds["vertical_bending_moment"]
    assert vbm.dims == ("forward_speed", "wave_direction", "omega", "x_cut")
    assert vbm.attrs["units"] == "N m/m" and np.iscomplexobj(vbm.values)
    v = np.abs(vbm.values)
    assert np.all(v[..., [0, -1]] <= 0.01 * v.max(axis=-1, keepdims=True))   # closes at both ends
    assert "RAO" in ds and ds["added_resistance"].dims == ("forward_speed", "wave_direction", "omega")
    # the written file names the RAO file's hull (rao_command): it can be read by `loads` again
    assert ds.attrs["rao_command"].startswith("striptheory rao ")
    again = tmp_path / "l2.nc"      # loads of a loads file, other cuts: the earlier loads are replaced
    assert cli.main(["loads", str(out), "--hull", hull, "--cuts", "4", "-o", str(again)]) == 0
    assert read_netcdf(again).sizes["x_cut"] == 4


@pytest.mark.parametrize("extra, field", [(["--cuts", "1"], "--cuts"),
                                          (["--cuts", "1.0,40"], "outside the wetted length"),
                                          (["--weights", "missing.csv"], "missing.csv")])
def test_loads_command_bad_input(rao, tmp_path, capsys, extra, field):
    out = tmp_path / "bad.nc"
    rc = cli.main(["loads", str(rao), "--hull", str(ROOT / "hulls" / "wigley_III"), *extra, "-o", str(out)])
    assert_cli_error(capsys, rc, out, field)


def test_loads_command_salvesen_added_resistance(rao, tmp_path):
    """``--added-resistance-method salvesen``: the motion part is the Salvesen (1978) one, its R_7 term
    written beside it, and the method named in the attributes; R_aw >= 0 in head seas."""
    out = tmp_path / "s.nc"
    hull = str(ROOT / "hulls" / "wigley_III")
    args = ["loads", str(rao), "--hull", hull, "--cuts", "3",     # the method implies --added-resistance
            "--added-resistance-method", "salvesen", "-o", str(out)]
    assert cli.main(args) == 0
    ds = read_netcdf(out)
    assert ds.attrs["added_resistance_method"].startswith("Salvesen (1978)")
    assert "added_resistance_salvesen_r7" in ds
    assert np.all(ds["added_resistance"].sel(wave_direction=np.pi, method="nearest").values >= 0)


def test_loads_command_ittc2021_added_resistance(rao, tmp_path):
    """``--added-resistance-method ittc2021``: the ITTC 2021 / Liu-Papanikolaou formula replaces both
    parts (no Salvesen R_7 left from another method), named in the attributes; >= 0 in head seas."""
    out = tmp_path / "i.nc"
    hull = str(ROOT / "hulls" / "wigley_III")
    args = ["loads", str(rao), "--hull", hull, "--cuts", "3", "--added-resistance-method", "ittc2021",
            "-o", str(out)]
    assert cli.main(args) == 0
    ds = read_netcdf(out)
    assert "ITTC (2021)" in ds.attrs["added_resistance_method"]
    assert "added_resistance_salvesen_r7" not in ds
    head = ds["added_resistance"].sel(wave_direction=np.pi, method="nearest").values
    assert np.all(np.isfinite(head)) and np.all(head >= 0)


def test_loads_command_hull_not_found_hints_at_hull_option(tmp_path, capsys, monkeypatch):
    """The RAO file names its hull relative to where `striptheory rao` ran: from elsewhere (and not an
    embedded hull's name) the error says so and points to --hull."""
    import shutil

    shutil.copytree(ROOT / "hulls" / "wigley_III", tmp_path / "my_hull")
    rao = rao_file(tmp_path, tmp_path, "my_hull", RAO_ARGS)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    out = elsewhere / "h.nc"
    rc = cli.main(["loads", str(rao), "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--hull")


def _changed(rao, tmp_path, change):
    from striptheory.dataset import write_netcdf

    ds = read_netcdf(rao)
    change(ds)
    path = tmp_path / "bad.nc"
    write_netcdf(ds, path, allow_nonfinite=True)
    return path


@pytest.mark.parametrize("label, change, fields", [
    # found by benchmarks/fuzz_campaign.py (loads on mutated RAO files: tracebacks in the loads' products)
    ("text RAO", lambda ds: ds.__setitem__("RAO", (ds["RAO"].dims, ds["RAO"].values.astype(str))),
     ["RAO", "non-numeric"]),
    ("text omega_effective", lambda ds: ds.__setitem__(
        "omega_effective", (ds["omega_effective"].dims, ds["omega_effective"].values.astype(str))),
     ["omega_effective", "non-numeric"]),
    ("NaN added mass", lambda ds: ds["added_mass"].values.__setitem__((0, 0, 0, 2, 2), np.nan),
     ["added_mass", "NaN"]),
    ("no radiation damping", lambda ds: ds.__delitem__("radiation_damping"), ["radiation_damping"]),
    ("no RAO", lambda ds: ds.__delitem__("RAO"), ["'RAO'"]),
    ("attribute draught", lambda ds: ds.attrs.__setitem__("draught", -1.0), ["'draught'", "positive"]),
    ("attribute inertia", lambda ds: ds.attrs.__setitem__("inertia_about_cog", [1.0, 2.0]),
     ["'inertia_about_cog'", "9 finite"]),
    ("attribute section_omega", lambda ds: ds.attrs.__setitem__("section_omega", "x"), ["'section_omega'"]),
    ("section_omega overflow",
     lambda ds: ds.attrs.__setitem__("section_omega", ds.attrs["section_omega"] * 1e300),
     ["'section_omega'", "up to 10000"]),
    ("water depth", lambda ds: ds.__setitem__("water_depth", ((), -3.0)), ["water_depth", "positive"]),
])
def test_loads_command_refuses_a_damaged_rao_file(rao, tmp_path, capsys, label, change, fields):
    bad = _changed(rao, tmp_path, change)
    out = tmp_path / "l.nc"
    rc = cli.main(["loads", str(bad), "--hull", str(ROOT / "hulls" / "wigley_III"), "--cuts", "5",
                   "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(bad), *fields)


def test_loads_section_omega_bound_is_compute_rao_s():
    """The loads accept the section frequencies compute_rao may write (its encounter bound): the two
    constants are kept apart only so that ``loads --help`` does not import the API."""
    from striptheory.api import ENCOUNTER_MAX
    from striptheory.commands.loads import LOADS_ATTRIBUTES

    assert LOADS_ATTRIBUTES["section_omega"][2] == ENCOUNTER_MAX
