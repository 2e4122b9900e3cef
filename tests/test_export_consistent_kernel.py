"""The exported retardation kernel goes with the exported A(inf), A(w) and B(w) (issue 12).

Reference: Ogilvie's relations, ``A(w) = A_inf - (1/w) int K(t) sin(w t) dt`` and
``B(w) = int K(t) cos(w t) dt``, evaluated here by a trapezoidal quadrature of the kernel READ FROM
THE FILE (h5py on the paths WEC-Sim's readBEMIOH5.m reads; xarray for the netCDF export), with the
file's own A(inf), against the file's own A(w) and B(w). The kernel WEC-Sim's radiationIRF would
build from the same B(w) alone (trapezoid of B cos over the grid) misses A(w) by far more, so the
comparison can fail. The Series 60 (Fn 0) default grid is the case where the B-only kernel was 28 %
off in the heave-pitch coupling (docs/timedomain.md).
"""

import warnings

import h5py
import numpy as np
import pytest

import cli
from striptheory.dataset import write_netcdf

# the entries with a physical coupling (port-starboard symmetry zeroes the others)
PAIRS = [(0, 0), (0, 4), (1, 1), (1, 3), (1, 5), (2, 2), (2, 4), (3, 3), (3, 5), (4, 4), (5, 5)]


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    from striptheory import api
    from striptheory.hull import load_hull

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = api.compute_rao(load_hull("hulls/series60_cb060"), wave_direction=np.radians([90.0]),
                             forward_speed=[0.0])
    d = tmp_path_factory.mktemp("export")
    write_netcdf(ds, d / "s60.nc")
    for fmt, name in (("bemio", "s60.h5"), ("netcdf", "s60_k.nc")):
        assert cli.main(["export", str(d / "s60.nc"), "--format", fmt, "-o", str(d / name)]) == 0
    return d


def _read_h5(path):
    """The arrays as WEC-Sim reads them (h5py sees MATLAB's [f, j, i] as [i, j, f]), dimensional."""
    with h5py.File(path, "r") as h5:
        rho = float(h5["simulation_parameters/rho"][()].ravel()[0])
        w = h5["simulation_parameters/w"][()].ravel()
        h = h5["body1/hydro_coeffs"]
        out = {
            "omega": w,
            "A": np.moveaxis(h["added_mass/all"][()], -1, 0) * rho,
            "B": np.moveaxis(h["radiation_damping/all"][()], -1, 0) * rho * w[:, None, None],
            "Ainf": h["added_mass/inf_freq"][()] * rho,
            "Ainf_dataset": h["added_mass/inf_freq_dataset"][()] * rho,
            "K": np.moveaxis(h["radiation_damping/impulse_response_fun/K"][()], -1, 0) * rho,
            "t": h["radiation_damping/impulse_response_fun/t"][()].ravel(),
        }
        s = h["radiation_damping/state_space"]
        out["ss"] = {k: s[k + "/all"][()] for k in ("A", "B", "C")}
        out["ss"]["D"] = s["D/all"][()] * rho
        out["ss"]["C"] = out["ss"]["C"] * rho
        out["ss"]["it"] = s["it"][()]
    return out


def _ogilvie(t, k, omega, a_inf):
    """A(w), B(w) of a sampled kernel (n_t, 6, 6) by the trapezoidal rule."""
    wt = np.full(len(t), t[1] - t[0])
    wt[[0, -1]] *= 0.5
    c = np.cos(np.outer(omega, t)) * wt
    s = np.sin(np.outer(omega, t)) * wt
    b = np.einsum("wt,tij->wij", c, k)
    a = a_inf[None] - np.einsum("wt,tij->wij", s, k) / omega[:, None, None]
    return a, b


def _errors(model, data):
    """Per entry of PAIRS: max_w |model - data| / max_w |data|."""
    return {p: float(np.max(np.abs(model[:, p[0], p[1]] - data[:, p[0], p[1]]))
                     / np.max(np.abs(data[:, p[0], p[1]]))) for p in PAIRS}


def test_bemio_kernel_and_ainf_reproduce_the_files_added_mass_and_damping(exported):
    f = _read_h5(exported / "s60.h5")
    w = f["omega"]
    a, b = _ogilvie(f["t"], f["K"], w, f["Ainf"])
    err_a, err_b = _errors(a, f["A"]), _errors(b, f["B"])
    assert max(err_a.values()) < 0.01, err_a
    assert max(err_b.values()) < 0.01, err_b
    # the B-only kernel (WEC-Sim's radiationIRF: trapezoid of B cos(w t) over the grid) with the
    # dataset's A(inf) misses the heave-pitch added mass by far more: the check can fail
    t = f["t"]
    k_old = (2 / np.pi) * np.trapezoid(f["B"][:, None] * np.cos(np.outer(w, t))[:, :, None, None], w, axis=0)
    err_old = _errors(_ogilvie(t, k_old, w, f["Ainf_dataset"])[0], f["A"])
    assert err_old[(2, 4)] > 0.1 and err_old[(2, 2)] > 0.03, err_old
    # and so does the kernel this export wrote before (B alone, continued by a power tail, irf.py)
    from striptheory.timedomain.irf import retardation_kernel

    err_prev = _errors(_ogilvie(t, retardation_kernel(w, f["B"], t), w, f["Ainf_dataset"])[0], f["A"])
    assert err_prev[(2, 4)] > 0.1 and err_prev[(2, 2)] > 0.03, err_prev
    # the dataset's A(inf) is kept where it still fits: the diagonal heave, roll and pitch among them
    for d in (2, 3, 4):
        assert f["Ainf"][d, d] == pytest.approx(f["Ainf_dataset"][d, d], rel=1e-12)


def test_bemio_state_space_uses_the_same_ainf(exported):
    # WEC-Sim's state-space radiation force K_ss(iw) = C (iw - A)^-1 B + D per entry (the same Ainf in the
    # mass matrix): A(w) = Ainf + Im K_ss / w and B(w) = Re K_ss must return the file's A and B
    f = _read_h5(exported / "s60.h5")
    w, ss = f["omega"], f["ss"]
    k = np.zeros((len(w), 6, 6), dtype=complex)
    for i in range(6):
        for j in range(6):
            n = int(ss["it"][i, j])
            k[:, i, j] = ss["D"][i, j]
            if n == 0:
                continue
            am, bm, cm = ss["A"][i, j, :n, :n], ss["B"][i, j, :n, 0], ss["C"][i, j, 0, :n]
            for q, x in enumerate(w):
                k[q, i, j] += cm @ np.linalg.solve(1j * x * np.eye(n) - am, bm)
    err_a = _errors(f["Ainf"][None] + k.imag / w[:, None, None], f["A"])
    err_b = _errors(k.real, f["B"])
    # (a state space fitted with the dataset's A(inf) would be 5 % off in the heave-pitch A(w) here)
    assert max(err_a.values()) < 0.015, err_a
    assert max(err_b.values()) < 0.015, err_b


def test_netcdf_kernel_and_ainf_reproduce_the_added_mass_and_damping(exported):
    import xarray as xr

    with xr.open_dataset(exported / "s60_k.nc") as ds:
        src = ds.squeeze(drop=True).sortby("omega")
        order = ("influenced_dof", "radiating_dof")
        w = src["omega"].values
        a_data = src["added_mass"].transpose("omega", *order).values
        b_data = src["radiation_damping"].transpose("omega", *order).values
        k = src["retardation_kernel"].transpose("time", *order).values
        t = src["time"].values
        a_inf = src["added_mass_inf"].transpose(*order).values
        a_inf_ds = src["added_mass_inf_dataset"].transpose(*order).values
    a, b = _ogilvie(t, k, w, a_inf)
    err_a, err_b = _errors(a, a_data), _errors(b, b_data)
    assert max(err_a.values()) < 0.01, err_a
    assert max(err_b.values()) < 0.01, err_b
    # the same kernel with the dataset's A(inf) in the fitted entries would not be consistent
    assert _errors(_ogilvie(t, k, w, a_inf_ds)[0], a_data)[(2, 4)] > 0.02


def test_export_fits_the_state_space_to_the_package_default_tolerance():
    """The command line writes its default as a literal (command modules import no numpy at module
    level); it must be the fit's own default."""
    import argparse

    from striptheory.commands import export
    from striptheory.timedomain.statespace import STATESPACE_TOL

    parser = argparse.ArgumentParser()
    export.add_arguments(parser)
    assert parser._option_string_actions["--ss-tol"].default == STATESPACE_TOL
