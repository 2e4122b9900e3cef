"""`striptheory seakeeping`: a run on a synthetic RAO file, and bad input -> one ``error:`` line,
exit code 2, no output (the contract of striptheory/errors.py)."""

from __future__ import annotations

import numpy as np
import pytest
import seakeeping_synthetic as syn
from cli_helpers import assert_cli_error

from cli import main
from striptheory.dataset import read_netcdf, write_netcdf


@pytest.fixture(scope="module")
def rao_nc(tmp_path_factory):
    path = tmp_path_factory.mktemp("sk") / "r.nc"
    write_netcdf(syn.dataset(omega=np.linspace(0.2, 2.2, 60), speed=[0.0, 5.0]), path)
    return path


def test_statistics_and_operability_run(rao_nc, tmp_path, capsys):
    out = tmp_path / "sk.nc"
    rc = main(["seakeeping", str(rao_nc), "--hs", "2,4", "--tp", "9", "--scatter", "north-atlantic",
               "--spreading", "cosn", "--spreading-exponent", "2", "--plots", str(tmp_path / "png"),
               "-o", str(out)])
    assert rc == 0, capsys.readouterr().err
    ds = read_netcdf(out)
    assert ds["motion_rms"].dims == ("forward_speed", "wave_direction", "sea_state", "dof")
    assert ds["operability"].dims == ("forward_speed", "wave_direction")
    # linear: RMS doubles with Hs
    np.testing.assert_allclose(ds["motion_rms"].isel(sea_state=1), 2 * ds["motion_rms"].isel(sea_state=0),
                               rtol=1e-12)
    assert np.all((ds["operability"] >= 0) & (ds["operability"] <= 100))
    assert sorted(p.name for p in (tmp_path / "png").iterdir())


def _write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize("label, extra, fields", [
    ("hs zero", ["--hs", "0", "--tp", "8"], ["--hs"]),
    ("hs negative", ["--hs", "-1", "--tp", "8"], ["--hs"]),
    ("tp negative", ["--hs", "2", "--tp", "-8"], ["--tp"]),
    ("pm with tp", ["--spectrum", "pm", "--hs", "2", "--tp", "8"], ["pm"]),
    ("nothing", [], ["nothing to compute"]),
    ("duration zero", ["--hs", "2", "--tp", "8", "--duration", "0"], ["--duration"]),
    ("gamma below one", ["--hs", "2", "--tp", "8", "--gamma", "0.5"], ["--gamma"]),
    ("spreading exponent negative", ["--hs", "2", "--tp", "8", "--spreading", "cos2s",
                                     "--spreading-exponent", "-1"], ["--spreading-exponent"]),
    ("exponent without spreading", ["--hs", "2", "--tp", "8", "--spreading-exponent", "4"],
     ["--spreading-exponent"]),
    ("hs and tp lists differ", ["--hs", "2,3,4", "--tp", "8,9"], ["--tp"]),
])
def test_bad_options(rao_nc, tmp_path, capsys, label, extra, fields):
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), *extra, "-o", str(out)])
    assert_cli_error(capsys, rc, out, *fields)


def test_negative_spectrum_csv(rao_nc, tmp_path, capsys):
    spec = _write(tmp_path / "s.csv", "omega,S\n0.2,0.0\n0.5,1.2\n0.8,-0.3\n1.2,0.1\n")
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--spectrum", "csv", "--spectrum-file", str(spec), "-o", str(out)])
    assert_cli_error(capsys, rc, out, "s.csv:4", "negative")


def test_criteria_for_unknown_point(rao_nc, tmp_path, capsys):
    crit = _write(tmp_path / "c.toml", '[[criterion]]\nquantity = "vertical_acceleration_rms"\n'
                  'point = "helideck"\nlimit = 0.1\nunit = "g"\n')
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--scatter", "north-atlantic", "--criteria", str(crit),
               "-o", str(out)])
    assert_cli_error(capsys, rc, out, "helideck", "unknown point")


def test_scatter_not_summing_to_one(rao_nc, tmp_path, capsys):
    table = _write(tmp_path / "t.csv", "Hs\\Tz,6.5,8.5\n1.5,0.3,0.3\n3.5,0.2,0.1\n")
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--scatter", str(table), "-o", str(out)])
    assert_cli_error(capsys, rc, out, "t.csv", "sum to 0.9")


def test_scatter_normalise_and_user_points(rao_nc, tmp_path, capsys):
    table = _write(tmp_path / "t.csv", "Hs\\Tz,6.5,8.5\n1.5,30,30\n3.5,20,10\n")
    pts = _write(tmp_path / "p.toml", '[[point]]\nname = "heli"\nx = 80.0\ny = 0.0\nz = 12.0\n'
                 'kind = "helideck"\n')
    crit = _write(tmp_path / "c.toml", '[[criterion]]\nquantity = "vertical_acceleration_rms"\n'
                  'point = "heli"\nlimit = 0.1\nunit = "g"\n[[criterion]]\nquantity = "Roll_rms"\n'
                  'limit = 4.0\nunit = "deg"\n')
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--scatter", str(table), "--scatter-normalise",
               "--points", str(pts),
               "--criteria", str(crit), "-o", str(out)])
    assert rc == 0, capsys.readouterr().err
    ds = read_netcdf(out)
    assert list(ds["criterion_point"].values) == ["heli", ""]
    # operability is a sum of some of the normalised cells 30, 30, 20, 10 (of 90)
    import itertools
    cells = np.array([30, 30, 20, 10]) / 90 * 100
    sums = {round(float(cells[list(c)].sum()), 9)
            for r in range(5) for c in itertools.combinations(range(4), r)}
    assert all(round(float(v), 9) in sums for v in ds["operability"].values.ravel())


def test_bad_points_file(rao_nc, tmp_path, capsys):
    pts = _write(tmp_path / "p.toml", '[[point]]\nname = "a"\nx = 1.0\ny = 0.0\n')
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--hs", "2", "--tp", "8", "--points", str(pts), "-o", str(out)])
    assert_cli_error(capsys, rc, out, "p.toml", "'z'")


@pytest.mark.parametrize("lpp", [None, "x", -1.0])
def test_default_points_without_a_usable_lpp_name_the_file(rao_nc, tmp_path, capsys, lpp):
    # found by benchmarks/fuzz_campaign.py: the error named no file (and a text lpp was a traceback)
    ds = read_netcdf(rao_nc)
    if lpp is None:
        del ds.attrs["lpp"]
    else:
        ds.attrs["lpp"] = lpp
    bad = tmp_path / "bad.nc"
    write_netcdf(ds, bad)
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(bad), "--hs", "2", "--tp", "8", "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(bad), "lpp", "--points")


def test_output_onto_the_rao_file_is_refused(rao_nc, capsys):
    before = rao_nc.read_bytes()
    rc = main(["seakeeping", str(rao_nc), "--hs", "2", "--tp", "8", "-o", str(rao_nc)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.startswith("error: ") and "is an input" in err and len(err.splitlines()) == 1
    assert rao_nc.read_bytes() == before


def test_ochi_hubble_and_pm_sea_states(rao_nc, tmp_path, capsys):
    out = tmp_path / "o.nc"
    rc = main(["seakeeping", str(rao_nc), "--spectrum", "ochi-hubble", "--ochi", "2,14,3,3,8,1.5",
               "-o", str(out)])
    assert rc == 0, capsys.readouterr().err
    ds = read_netcdf(out)
    assert float(ds["significant_wave_height"].values[0]) == pytest.approx(np.hypot(2.0, 3.0))
    rc = main(["seakeeping", str(rao_nc), "--spectrum", "ochi-hubble", "--ochi", "2,14,3,-3,8,1.5",
               "-o", str(tmp_path / "bad.nc")])
    assert_cli_error(capsys, rc, tmp_path / "bad.nc", "Ochi-Hubble hs")


def test_scatter_energy_outside_the_rao_grid_is_warned(tmp_path, capsys):
    """An RAO grid 0.3..1.2 rad/s misses most of the energy of the short-period scatter columns
    (JONSWAP Tz 4.5 s peaks at 1.09 rad/s): the command says so, naming the share of the time."""
    nc = tmp_path / "narrow.nc"
    write_netcdf(syn.dataset(omega=np.linspace(0.3, 1.2, 20), speed=[0.0]), nc)
    rc = main(["seakeeping", str(nc), "--scatter", "north-atlantic", "-o", str(tmp_path / "o.nc")])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert "warning: scatter columns Tz" in err and "optimistic" in err
    ds = read_netcdf(tmp_path / "o.nc")
    assert float(ds["wave_energy_on_grid"].sel(tz=4.5)) < 0.95
