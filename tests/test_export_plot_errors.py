"""`export` and `plot` on datasets that are not, or not quite, our RAO datasets (review H1, H2, H3, M2).

Bad input: exit code 2, one ``error:`` line naming the file (and the variable), no output file left.
Capytaine layouts (forward_speed a scalar coordinate or absent, a subset of DOFs, no wavelength
coordinate) are plotted. References: the analytic dataset of ``timedomain_analytic`` (written out
independently of the exporters), the deep-water dispersion relation and label-order invariance.
"""

from __future__ import annotations

import numpy as np
import pytest
import timedomain_analytic as ana
import xarray as xr
from cli_helpers import assert_cli_error

from cli import main
from striptheory.dataset import read_netcdf, write_netcdf
from striptheory.errors import InputError
from striptheory.io import wamit
from striptheory.plotting import plot_rao_all, prepare_rao

OMEGA = np.linspace(0.3, 2.0, 8)
BETAS = np.radians([90.0, 180.0])
G = 9.81


def _ds() -> xr.Dataset:
    return ana.rao_dataset(OMEGA, BETAS)


def _nan_added_mass(ds):
    ds = ds.copy(deep=True)
    ds["added_mass"][0, 1, 3, 2, 2] = np.nan  # heave-heave, head seas, fourth frequency
    return ds


def _nan_excitation(ds):
    ds = ds.copy(deep=True)
    ds["excitation_force"][0, 0, 5, 4] = np.nan
    return ds


def _inf_stiffness(ds):
    ds = ds.copy(deep=True)
    ds["hydrostatic_stiffness"][2, 2] = np.inf
    return ds


def _attr(name, value):
    def modify(ds):
        ds = ds.copy()
        ds.attrs[name] = value
        return ds
    return modify


def _two_dofs(ds):
    return ds.sel(influenced_dof=["Heave", "Pitch"], radiating_dof=["Heave", "Pitch"])


def _outputs(fmt, out):
    if fmt == "wamit":
        return [out.with_name(out.name + s) for s in (".1", ".3", ".hst")]
    return [out]


CASES = [
    ("other", lambda ds: xr.Dataset({"a": ("x", [1.0, 2.0, 3.0])}), "bemio", ["not an RAO", "'added_mass'"]),
    ("simulate-like", lambda ds: ds.drop_vars(["added_mass"]), "wamit", ["not an RAO", "'added_mass'"]),
    ("no-speed-2dof", lambda ds: _two_dofs(ds).drop_vars("forward_speed").isel(forward_speed=0), "bemio",
     ["added_mass", "Heave, Pitch", "six"]),
    ("2dof", _two_dofs, "wamit", ["six"]),
    ("nan-A-bemio", _nan_added_mass, "bemio", ["added_mass", "NaN", f"omega={OMEGA[3]:.4g}", "Heave"]),
    ("nan-A-netcdf", _nan_added_mass, "netcdf", ["added_mass", "NaN", f"omega={OMEGA[3]:.4g}"]),
    ("nan-A-wamit", _nan_added_mass, "wamit", ["added_mass", "NaN", "wave_direction=180 deg"]),
    ("nan-X-wamit", _nan_excitation, "wamit", ["excitation_force", "NaN", f"omega={OMEGA[5]:.4g}", "Pitch"]),
    ("nan-X-bemio", _nan_excitation, "bemio", ["excitation_force", "NaN"]),
    ("inf-C-wamit", _inf_stiffness, "wamit", ["hydrostatic_stiffness", "inf"]),
    ("no-X-wamit", lambda ds: ds.drop_vars("excitation_force"), "wamit", ["'excitation_force'", "WAMIT"]),
    ("no-C-wamit", lambda ds: ds.drop_vars("hydrostatic_stiffness"), "wamit", ["'hydrostatic_stiffness'"]),
    ("no-C-bemio", lambda ds: ds.drop_vars("hydrostatic_stiffness"), "bemio", ["'hydrostatic_stiffness'"]),
    ("no-Ainf-netcdf", lambda ds: ds.drop_vars("added_mass_inf"), "netcdf", ["'added_mass_inf'"]),
    # point attributes (found by benchmarks/fuzz_campaign.py: a 2-vector cog was a traceback)
    ("cog-2-bemio", _attr("cog", [1.0, 2.0]), "bemio", ["attribute 'cog'", "three finite numbers"]),
    ("ref-nan-netcdf", _attr("reference_point", [np.nan, 0.0, 0.0]), "netcdf", ["'reference_point'"]),
    ("cob-text-wamit", _attr("centre_of_buoyancy", "x"), "wamit", ["'centre_of_buoyancy'"]),
    ("speed-text-netcdf", _attr("forward_speed", "x"), "netcdf", ["'forward_speed'", "speed"]),
]


@pytest.mark.parametrize("label, modify, fmt, fields", CASES, ids=[c[0] for c in CASES])
def test_export_rejects_a_bad_dataset_before_any_work(tmp_path, capsys, label, modify, fmt, fields):
    src = tmp_path / f"{label}.nc"
    write_netcdf(modify(_ds()), src, allow_nonfinite=True)
    out = tmp_path / "out" / ("x" if fmt == "wamit" else "x.h5" if fmt == "bemio" else "x.nc")
    rc = main(["export", str(src), "--format", fmt, "-o", str(out)])
    line = assert_cli_error(capsys, rc, _outputs(fmt, out), str(src), *fields)
    assert "differs between wave directions" not in line  # NaN != NaN is not a heading dependence
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_export_checks_the_output_before_the_irf(tmp_path, capsys):
    src = tmp_path / "r.nc"
    write_netcdf(_ds(), src)
    blocker = tmp_path / "afile"
    blocker.write_text("")
    out = blocker / "x.h5"
    rc = main(["export", str(src), "--format", "bemio", "-o", str(out)])
    assert_cli_error(capsys, rc, [], str(blocker), "not a folder")
    assert capsys.readouterr().out == ""  # no IRF / state-space report: it failed first


def test_wamit_error_leaves_no_partial_set_and_old_files_untouched(tmp_path):
    """H3: a missing .hst table must not leave a new .1/.3 beside an older .hst (a mixed set)."""
    prefix = tmp_path / "s60"
    old = {s: f"old {s}\n" for s in (".1", ".3", ".hst")}
    for s, text in old.items():
        prefix.with_name(prefix.name + s).write_text(text)
    with pytest.raises(InputError, match="hydrostatic_stiffness"):
        wamit.write_wamit(_ds().drop_vars("hydrostatic_stiffness"), prefix)
    with pytest.raises(InputError, match="excitation_force"):
        wamit.write_wamit(_ds().drop_vars("excitation_force"), prefix)
    for s, text in old.items():
        assert prefix.with_name(prefix.name + s).read_text() == text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s60.1", "s60.3", "s60.hst"]  # no temp files


def test_wamit_api_refuses_nan_without_the_heading_message(tmp_path):
    with pytest.raises(InputError) as info:
        wamit.write_wamit(_nan_added_mass(_ds()), tmp_path / "x")
    assert "added_mass" in str(info.value) and "NaN" in str(info.value)
    assert "differs" not in str(info.value)
    with pytest.raises(InputError, match="excitation_force has NaN"):
        wamit.write_wamit(_nan_excitation(_ds()), tmp_path / "x")
    assert list(tmp_path.iterdir()) == []


def test_wamit_export_of_capytaine_layout_matches_ours(tmp_path, capsys):
    """No forward_speed coordinate, DOFs in another order: the same files as the standard layout."""
    ref, cap = tmp_path / "ref.nc", tmp_path / "cap.nc"
    ds = _ds()
    write_netcdf(ds, ref)
    rev = list(reversed(ds["influenced_dof"].values.tolist()))
    write_netcdf(ds.isel(forward_speed=0).drop_vars("forward_speed")
                 .sel(influenced_dof=rev, radiating_dof=rev[::-1][2:] + rev[::-1][:2]), cap)
    assert main(["export", str(ref), "--format", "wamit", "-o", str(tmp_path / "a")]) == 0
    assert main(["export", str(cap), "--format", "wamit", "-o", str(tmp_path / "b")]) == 0
    for s in (".1", ".3", ".hst"):
        assert (tmp_path / ("a" + s)).read_text() == (tmp_path / ("b" + s)).read_text()
    # and the heave-heave added mass in .1 is the analytic one, A / rho (ULEN = 1)
    rows = np.loadtxt(tmp_path / "b.1", usecols=(0, 1, 2, 3))
    a, _ = ana.coefficients([OMEGA[2]])
    r = rows[np.isclose(rows[:, 0], 2 * np.pi / OMEGA[2]) & (rows[:, 1] == 3) & (rows[:, 2] == 3)][0]
    assert r[3] == pytest.approx(a[0, 2, 2] / 1025.0, rel=1e-6)


# ---------------------------------------------------------------- plot

def _pngs(folder):
    return sorted(p.name for p in folder.glob("*.png")) if folder.exists() else []


@pytest.mark.parametrize("label, modify, names", [
    ("scalar", lambda ds: ds.isel(forward_speed=0), ["omega_U0", "polar_U0", "wavelength_U0"]),
    ("absent", lambda ds: ds.isel(forward_speed=0).drop_vars("forward_speed").assign_attrs(forward_speed=2.0),
     ["omega_U2", "polar_U2", "wavelength_U2"]),
    ("subset", _two_dofs, ["omega_U0", "polar_U0", "wavelength_U0"]),
])
def test_plot_accepts_capytaine_layouts(tmp_path, capsys, label, modify, names):
    src = tmp_path / f"{label}.nc"
    ds = modify(_ds())
    assert "wavelength" not in ds.coords
    write_netcdf(ds, src)
    out = tmp_path / "png"
    assert main(["plot", str(src), "-o", str(out)]) == 0
    assert _pngs(out) == [f"{label}_{n}.png" for n in names]


def test_prepare_rao_wavelength_and_dofs():
    ds = _two_dofs(_ds()).isel(forward_speed=0).drop_vars("wavenumber")
    p = prepare_rao(ds)
    assert p["RAO"].dims == ("forward_speed", "wave_direction", "omega", "influenced_dof")
    assert list(p["influenced_dof"].values) == ["Heave", "Pitch"]
    # deep water: lambda = 2 pi g / omega^2
    np.testing.assert_allclose(p["wavelength"].values, 2 * np.pi * G / OMEGA**2, rtol=1e-12)
    # finite depth h = 5 m: the computed lambda satisfies omega^2 = g k tanh(k h)
    p5 = prepare_rao(ds.assign_coords(water_depth=5.0))
    k = 2 * np.pi / p5["wavelength"].values
    np.testing.assert_allclose(G * k * np.tanh(k * 5.0), OMEGA**2, rtol=1e-9)
    assert np.all(p5["wavelength"].values < 2 * np.pi * G / OMEGA**2)  # shallower water, shorter waves
    # a wavelength coordinate of the dataset is used as it is
    given = ds.assign_coords(wavelength=("omega", np.arange(1.0, 9.0)))
    np.testing.assert_array_equal(prepare_rao(given)["wavelength"].values, np.arange(1.0, 9.0))


def _all_nan_rao(ds):
    ds = ds.copy(deep=True)
    ds["RAO"][:] = np.nan
    return ds


@pytest.mark.parametrize("label, modify, fields", [
    ("norao", lambda ds: ds.drop_vars("RAO"), ["no RAO variable"]),
    ("nanrao", _all_nan_rao, ["no finite value"]),
    ("baddof", lambda ds: ds.assign_coords(influenced_dof=list("abcdef")), ["influenced_dof"]),
    ("extradim", lambda ds: ds.expand_dims(body=["A", "B"]), ["body"]),
])
def test_plot_bad_dataset_is_one_line_and_no_png(tmp_path, capsys, label, modify, fields):
    src = tmp_path / f"{label}.nc"
    write_netcdf(modify(_ds()), src, allow_nonfinite=True)
    out = tmp_path / "png"
    rc = main(["plot", str(src), "-o", str(out)])
    assert_cli_error(capsys, rc, [], str(src), *fields)
    assert _pngs(out) == []


def test_plot_output_that_is_a_file(tmp_path, capsys):
    src = tmp_path / "r.nc"
    write_netcdf(_ds(), src)
    blocker = tmp_path / "afile"
    blocker.write_text("")
    rc = main(["plot", str(src), "-o", str(blocker)])
    assert_cli_error(capsys, rc, [], str(blocker))
    assert blocker.read_text() == ""


def test_a_figure_failing_late_leaves_no_png(tmp_path, monkeypatch):
    """All PNGs are renamed into place together: a failure in the last figure leaves none."""
    import striptheory.plotting as plotting

    def broken(p, stem):
        def draw():
            raise RuntimeError("drawing failed")
        return [(f"{stem}_polar_U0.png", draw)]

    monkeypatch.setattr(plotting, "_polar_plan", broken)
    with pytest.raises(RuntimeError, match="drawing failed"):
        plot_rao_all(_ds(), tmp_path / "png", "r")
    assert list((tmp_path / "png").iterdir()) == []


def test_permuted_dofs_give_the_same_bemio_netcdf_and_simulation(tmp_path, capsys):
    """DOFs in another order (as another tool may write them) are put in the package order on
    reading, so every consumer gets the same numbers as from the standard layout: the BEMIO file's
    hydrostatic stiffness and excitation, the exported netCDF and a simulated time series."""
    import h5py

    ref, perm = tmp_path / "ref.nc", tmp_path / "perm.nc"
    ds = _ds()
    write_netcdf(ds, ref)
    rev = list(reversed(ds["influenced_dof"].values.tolist()))
    write_netcdf(ds.sel(influenced_dof=rev, radiating_dof=rev[2:] + rev[:2]), perm)
    for name in ("ref", "perm"):
        src = tmp_path / f"{name}.nc"
        assert main(["export", str(src), "--format", "bemio", "-o", str(tmp_path / f"{name}.h5")]) == 0
        assert main(["export", str(src), "--format", "netcdf", "-o", str(tmp_path / f"{name}_k.nc")]) == 0
        assert main(["simulate", str(src), "--period", str(2 * np.pi / OMEGA[2]), "--duration", "5",
                     "--method", "convolution", "-o", str(tmp_path / f"{name}_ts.nc")]) == 0
    with h5py.File(tmp_path / "ref.h5") as a, h5py.File(tmp_path / "perm.h5") as b:
        for key in ("body1/hydro_coeffs/linear_restoring_stiffness", "body1/hydro_coeffs/excitation/re",
                    "body1/hydro_coeffs/added_mass/all"):
            np.testing.assert_allclose(b[key][()], a[key][()], rtol=1e-12, atol=0)
    a, b = read_netcdf(tmp_path / "ref_k.nc"), read_netcdf(tmp_path / "perm_k.nc")
    np.testing.assert_allclose(b["RAO"].values, a["RAO"].values, rtol=1e-12)
    a, b = read_netcdf(tmp_path / "ref_ts.nc"), read_netcdf(tmp_path / "perm_ts.nc")
    np.testing.assert_allclose(b["motion"].values, a["motion"].values, rtol=1e-10, atol=1e-14)


def test_simulate_accepts_the_single_heading_layout(tmp_path, capsys):
    """A dataset cut to one heading and speed (scalar coordinates, as Capytaine writes one direction)
    simulates exactly like the full dataset at that heading."""
    full, one = tmp_path / "full.nc", tmp_path / "one.nc"
    ds = _ds()
    write_netcdf(ds, full)
    i180 = int(np.argmin(np.abs(ds["wave_direction"].values - np.pi)))
    write_netcdf(ds.isel(wave_direction=i180, forward_speed=0), one)
    common = ["--period", str(2 * np.pi / OMEGA[2]), "--duration", "5", "--method", "convolution"]
    for src in (full, one):
        assert main(["simulate", str(src), *common, "-o", str(src.with_suffix(".ts.nc"))]) == 0
    a, b = read_netcdf(full.with_suffix(".ts.nc")), read_netcdf(one.with_suffix(".ts.nc"))
    np.testing.assert_allclose(b["motion"].values, a["motion"].values, rtol=1e-10, atol=1e-14)


def test_point_attributes_read_back_as_three_floats(tmp_path):
    # as written (arrays) and as a space-separated string (another writer's netCDF)
    src = tmp_path / "r.nc"
    write_netcdf(_attr("cog", "12.5 0 -0.25")(_attr("reference_point", [1.0, 0.0, 2.0])(_ds())), src)
    ds = read_netcdf(src)
    assert ds.attrs["cog"].tolist() == [12.5, 0.0, -0.25]
    assert ds.attrs["reference_point"].tolist() == [1.0, 0.0, 2.0]
