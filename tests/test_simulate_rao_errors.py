"""`rao` / `simulate` bad input (review H4, H7, M2, M3, M4): one ``error:`` line, exit 2, no output file.

Also: the headings-in-radians guard leaves ordinary degree lists alone, and the warning printed when
the wave spectrum is cut to the dataset's frequency range states the Hs actually simulated, checked
against the band's m0 = integral of S computed here independently (closed form for Bretschneider,
scipy.integrate.quad for both spectra).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from cli_helpers import assert_cli_error, rao_file
from scipy.integrate import quad

import cli
from striptheory import seastate
from striptheory.commands._options import check_headings
from striptheory.commands.simulate import _warn_spectrum_cut
from striptheory.dataset import read_netcdf, write_netcdf
from striptheory.errors import InputError

HULL = "hulls/wigley_I"
RAO_ARGS = ["--method", "lewis", "--omega", "2:8:4", "--headings", "180,90", "--quiet"]
SHORT = ["--duration", "2", "--dt", "0.05"]


@pytest.fixture(autouse=True)
def _repo_root(monkeypatch, request):
    monkeypatch.chdir(request.config.rootpath)


@pytest.fixture(scope="module")
def result(tmp_path_factory, request):
    return rao_file(tmp_path_factory.mktemp("rao"), request.config.rootpath, HULL, RAO_ARGS)


def _modified(result, tmp_path, change, name="bad.nc"):
    ds = read_netcdf(result).load()
    ds = change(ds)
    path = tmp_path / name
    write_netcdf(ds, path, allow_nonfinite=True)
    return path


def _set(ds, var, index, value):
    v = ds[var].values.copy()
    v[index] = value
    ds[var] = (ds[var].dims, v)
    return ds


# ------------------------------------------------------------------------------------ H4 headings
@pytest.mark.parametrize("values", [[0, 45, 90, 135, 180], [180], [3], [0], [-90, 90], [22.5, 45],
                                    [1.5, 10], [0, 30, 60, 90, 120, 150, 180]])
def test_degree_lists_pass(values):
    np.testing.assert_array_equal(check_headings(np.array(values, float), "--headings", "x"), values)


@pytest.mark.parametrize("values", [[0, 1.57, 3.14], [3.14], [0.5], [-1.5708, 1.5708]])
def test_radian_lists_refused(values):
    with pytest.raises(InputError, match="look(s)? like radians; give degrees"):
        check_headings(np.array(values, float), "--headings", "x")


@pytest.mark.parametrize("values", [[180, 180], [0, 360], [180, -180], [90, 450 - 360, 10]])
def test_duplicate_directions_refused(values):
    with pytest.raises(InputError, match="distinct"):
        check_headings(np.array(values, float), "--headings", "x")


@pytest.mark.parametrize("headings, field", [("0,1.57,3.14", "--headings 0,1.57,3.14 look like radians"),
                                             ("180,180", "--headings"), ("90,-270", "--headings")])
def test_rao_headings_cli(tmp_path, capsys, monkeypatch, headings, field):
    import striptheory.api as api
    monkeypatch.setattr(api, "compute_rao", lambda *a, **k: pytest.fail("computed before refusing"))
    out = tmp_path / "r.nc"
    rc = cli.main(["rao", HULL, "--omega", "2:8:3", "--quiet", "--headings", headings, "-o", str(out)])
    assert_cli_error(capsys, rc, out, field)


def test_simulate_heading_in_radians(result, tmp_path, capsys):
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, "--heading", "3.14", "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--heading 3.14 looks like radians")


# ------------------------------------------------------------------------------------ -o checked first
def test_output_under_a_file_fails_before_computing(result, tmp_path, capsys, monkeypatch):
    import striptheory.api as api
    import striptheory.commands.simulate as sim_cmd
    (tmp_path / "afile").write_text("")
    out = tmp_path / "afile" / "x.nc"
    monkeypatch.setattr(api, "compute_rao", lambda *a, **k: pytest.fail("computed before refusing"))
    rc = cli.main(["rao", HULL, *RAO_ARGS, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "-o", "not a folder")
    monkeypatch.setattr(sim_cmd, "read_netcdf", lambda *a, **k: pytest.fail("read before refusing"))
    rc = cli.main(["simulate", str(result), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "-o", "not a folder")


# ------------------------------------------------------------------------------------ H7 datasets
def test_rao_file_as_radiation_file(result, tmp_path, capsys):
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, "--radiation-file", str(result), "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--radiation-file", str(result),
                     "(omega, radiating_dof, influenced_dof)")


def test_radiation_file_without_damping(result, tmp_path, capsys):
    def radiation_without_damping(ds):  # a radiation-file layout, but radiation_damping is missing
        return xr.Dataset({"added_mass": ds["added_mass"].isel(forward_speed=0, wave_direction=0, drop=True),
                           "added_mass_inf": ds["added_mass_inf"]})

    rad = _modified(result, tmp_path, radiation_without_damping, "rad.nc")
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, "--radiation-file", str(rad), "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(rad), "radiation_damping")


def test_irregular_waves_on_a_one_frequency_dataset_name_the_file(result, tmp_path, capsys):
    # found by benchmarks/fuzz_campaign.py: the error named omega_max and omega_min, not the file
    one = _modified(result, tmp_path, lambda ds: ds.isel(omega=[1]), "one.nc")
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(one), *SHORT, "--wave", "jonswap", "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(one), "one wave frequency only")


def test_a_text_roll_damping_variable_is_refused(result, tmp_path, capsys):
    # found by benchmarks/fuzz_campaign.py: --roll-damping dataset read it unchecked (a traceback)
    assert "roll_damping_viscous" in read_netcdf(result)
    def as_text(ds):
        da = ds["roll_damping_viscous"]
        return ds.assign(roll_damping_viscous=(da.dims, da.values.astype(str)))

    bad = _modified(result, tmp_path, as_text)
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(bad), "roll_damping_viscous", "non-numeric")


@pytest.mark.parametrize("scale", [1e300, 1e-300])
def test_a_dataset_scaled_out_of_all_proportion_is_refused(result, tmp_path, capsys, scale):
    # found by benchmarks/fuzz_campaign.py: an export of radiation data scaled by 1e300 failed in the
    # state-space fit's eigensolver (a traceback), one scaled by 1e-300 printed "inf %" with exit 0
    def scaled(ds):
        ds = ds.copy(deep=True)
        ds["added_mass"] = ds["added_mass"] * scale
        return ds

    bad = _modified(result, tmp_path, scaled, "scaled.nc")
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(bad), "added_mass", "magnitude")
    one = tmp_path / "one.nc"
    write_netcdf(read_netcdf(result).isel(forward_speed=[0]), one)
    rc = cli.main(["export", str(one), "--radiation-file", str(bad), "--format", "bemio", "-o",
                   str(tmp_path / "x.h5")])
    assert_cli_error(capsys, rc, tmp_path / "x.h5", str(bad), "added_mass", "magnitude")


@pytest.fixture
def no_heavy_work(monkeypatch):
    import striptheory.api as api
    import striptheory.timedomain.nonlinear as nl
    monkeypatch.setattr(api, "radiation_dataset", lambda *a, **k: pytest.fail("radiation before refusing"))
    monkeypatch.setattr(nl, "build_nonlinear_model", lambda *a, **k: pytest.fail("model before refusing"))


def test_nonlinear_hull_of_another_ship(result, tmp_path, capsys, no_heavy_work):
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, "--nonlinear", "hulls/series60_cb060", "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--nonlinear hulls/series60_cb060", "Series 60", "Wigley")


def test_nonlinear_hull_other_lpp(result, tmp_path, capsys, no_heavy_work):
    bad = _modified(result, tmp_path, lambda ds: ds.assign_attrs(lpp=float(ds.attrs["lpp"]) * (1 + 1e-4)))
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "--nonlinear", HULL, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--nonlinear", "Lpp")


def test_nonlinear_loading_other_mass(result, tmp_path, capsys, no_heavy_work):
    mass = float(read_netcdf(result).attrs["mass"])
    toml = tmp_path / "heavy.toml"
    toml.write_text(f"[loading]\nmass = {mass * 1.01}\ncog = [1.5, 0.0, 0.12]\n"
                    "radii_of_gyration = [0.105, 0.75, 0.75]\n")
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, "--nonlinear", HULL, "--loading", str(toml),
                   "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--nonlinear", "mass", "--loading")


@pytest.mark.parametrize("var, index, value", [
    ("added_mass", (0, 0, 1, 2, 2), np.nan), ("radiation_damping", (0, 0, 0, 4, 4), np.inf),
    ("excitation_force", (0, 1, 2, 2), np.nan), ("hydrostatic_stiffness", (2, 2), np.nan),
    ("inertia_matrix", (3, 3), np.inf), ("added_mass_inf", (2, 2), np.nan),
])
def test_non_finite_coefficients(result, tmp_path, capsys, var, index, value):
    bad = _modified(result, tmp_path, lambda ds: _set(ds, var, index, value))
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, str(bad), f"{var} has", "non-finite value")


# ------------------------------------------------------------------------------------ M2 mass matrix
def test_negative_heave_mass(result, tmp_path, capsys):
    bad = _modified(result, tmp_path, lambda ds: _set(ds, "inertia_matrix", (2, 2), -1.0))
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "inertia_matrix is not positive definite")


def test_asymmetric_mass_matrix(result, tmp_path, capsys):
    bad = _modified(result, tmp_path, lambda ds: _set(ds, "inertia_matrix", (0, 4), 10.0))
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "inertia_matrix is not symmetric")


def test_dof_subset_refused(result, tmp_path, capsys):
    bad = _modified(result, tmp_path, lambda ds: ds.sel(influenced_dof=["Heave", "Pitch"]))
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(bad), *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "influenced_dof", "all 6 DOFs")


# ------------------------------------------------------------------------------------ M4 options
@pytest.mark.parametrize("opts, field", [(["--loading", "x.toml"], "--loading"),
                                         (["--terms", "no-smith"], "--terms")])
def test_nonlinear_only_options(result, tmp_path, capsys, opts, field):
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *SHORT, *opts, "-o", str(out)])
    assert_cli_error(capsys, rc, out, field, "only used with --nonlinear")


# ------------------------------------------------------------------------------------ M3 spectrum cut
def _bretschneider(w, hs, tp):
    """ITTC / Bretschneider, written here: S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4)."""
    wp = 2 * np.pi / tp
    return 5 / 16 * hs**2 * wp**4 * w**-5 * np.exp(-1.25 * (wp / w) ** 4)


def _warned_hs(stderr: str) -> tuple[float, float, str]:
    """(simulated Hs, requested Hs, message) from the CLI's one-line ``warning:`` about the cut."""
    msgs = [line for line in stderr.splitlines() if "spectrum is cut" in line]
    assert len(msgs) == 1 and msgs[0].startswith("warning: "), stderr
    m = re.search(r"simulated sea has Hs ([0-9.eE+-]+) m, not the requested ([0-9.eE+-]+) m", msgs[0])
    assert m, msgs[0]
    return float(m.group(1)), float(m.group(2)), msgs[0]


@pytest.mark.parametrize("wave, tp", [("bretschneider", 4.0), ("jonswap", 3.0)])
def test_spectrum_cut_warning_states_simulated_hs(result, tmp_path, capsys, wave, tp):
    hs = 0.1
    w_lo, w_hi = 2.0, 8.0  # the dataset's omega range (RAO_ARGS)
    if wave == "bretschneider":
        wp = 2 * np.pi / tp
        # closed form of the band integral: Hs^2/16 [exp(-5/4 (wp/w_hi)^4) - exp(-5/4 (wp/w_lo)^4)]
        m0_band = hs**2 / 16 * (np.exp(-1.25 * (wp / w_hi) ** 4) - np.exp(-1.25 * (wp / w_lo) ** 4))
        assert quad(_bretschneider, w_lo, w_hi, args=(hs, tp))[0] == pytest.approx(m0_band, rel=1e-8)
    else:
        spec = lambda w: seastate.jonswap(w, hs, tp)  # noqa: E731
        assert quad(spec, 1e-3, 60.0, limit=200)[0] == pytest.approx(hs**2 / 16, rel=1e-3)
        m0_band = quad(spec, w_lo, w_hi, limit=200)[0]
    assert m0_band < 0.95 * hs**2 / 16  # the case really cuts energy
    out = tmp_path / "ts.nc"
    capsys.readouterr()
    rc = cli.main(["simulate", str(result), "--wave", wave, "--hs", str(hs), "--tp", str(tp),
                   "--duration", "2", "--dt", "0.02", "-o", str(out)])
    assert rc == 0 and out.exists()
    hs_sim, hs_req, msg = _warned_hs(capsys.readouterr().err)
    assert hs_req == hs
    assert hs_sim == pytest.approx(4 * np.sqrt(m0_band), rel=2e-3)
    share = float(re.search(r"([0-9.]+) % of its m0", msg).group(1))
    assert share == pytest.approx(100 * m0_band / (hs**2 / 16), rel=5e-3)


def test_no_warning_when_the_band_holds_the_spectrum():
    hs, tp = 2.0, 9.0
    waves = seastate.random_components(lambda w: _bretschneider(w, hs, tp), 0.05, 60.0, 400, seed=3)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _warn_spectrum_cut(hs, waves, 0.05, 60.0, "Bretschneider")


def test_spectrum_outside_the_band_refused(result, tmp_path, capsys):
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), "--wave", "jonswap", "--hs", "1", "--tp", "1000",
                   *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, "--wave", "no energy inside")


@pytest.mark.parametrize("opts, field", [
    (["--hs", "2"], "--hs is not used by --wave regular"),
    (["--tp", "6"], "--tp is not used by --wave regular"),
    (["--components", "50"], "--components"),
    (["--wave", "jonswap", "--amplitude", "1"], "--amplitude is not used by --wave jonswap"),
    (["--wave", "jonswap", "--period", "5"], "--period"),
    (["--wave", "bretschneider", "--gamma", "2"], "--gamma is not used by --wave bretschneider (only by "
                                                  "--wave jonswap)"),
])
def test_wave_options_of_the_other_wave_are_refused(result, tmp_path, capsys, opts, field):
    """An option the chosen --wave does not use would be silently ignored: refused instead (QA sweep:
    ``--hs 2 --tp 6`` without --wave simulated the default regular wave)."""
    out = tmp_path / "ts.nc"
    rc = cli.main(["simulate", str(result), *opts, *SHORT, "-o", str(out)])
    assert_cli_error(capsys, rc, out, field)


def test_forward_speed_without_radiation_file_is_warned(tmp_path, capsys):
    """At forward speed the linear simulation needs the encounter-frequency radiation dataset; without it
    the run goes on from RESULT.nc's coefficients with a warning pointing to rao --radiation-output.
    (The kernel speed form: the warning does not depend on the form, and the default STF form would
    spend most of the test designing its autopilot.)"""
    res = rao_file(tmp_path, Path.cwd(), HULL, [*RAO_ARGS, "--speeds", "1.5", "--section-frequencies", "8"])
    out = tmp_path / "ts.nc"
    capsys.readouterr()
    # (a small wave: near the pitch resonance the steady response to 1 m is beyond 90 deg)
    assert cli.main(["simulate", str(res), "--period", "1.5", "--amplitude", "0.01", "--method",
                     "convolution", "--speed-form", "kernel", *SHORT, "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "warning: forward speed 1.5 m/s without --radiation-file" in err and "--radiation-output" in err
    assert out.exists()
