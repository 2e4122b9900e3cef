"""BEMIO HDF5 export read back with a separate h5py reader following WEC-Sim's readBEMIOH5.m paths."""

import h5py
import numpy as np
import pytest
import timedomain_analytic as ana

from striptheory.errors import InputError
from striptheory.io import bemio
from striptheory.timedomain import irf, statespace

OMEGA = np.linspace(0.1, 4.0, 60)
BETAS = np.radians([90.0, 180.0])
RHO, G = 1025.0, 9.81

# the datasets readBEMIOH5.m reads without try (they must exist), and the optional ones we write
REQUIRED = [
    "simulation_parameters/scaled",
    "simulation_parameters/wave_dir",
    "simulation_parameters/water_depth",
    "simulation_parameters/w",
    "simulation_parameters/T",
    "body1/properties/name",
    "body1/properties/body_number",
    "body1/properties/cg",
    "body1/properties/cb",
    "body1/properties/disp_vol",
    "body1/hydro_coeffs/linear_restoring_stiffness",
    "body1/hydro_coeffs/excitation/re",
    "body1/hydro_coeffs/excitation/im",
    "body1/hydro_coeffs/added_mass/all",
    "body1/hydro_coeffs/added_mass/inf_freq",
    "body1/hydro_coeffs/radiation_damping/all",
]


def test_layout_values_and_round_trip(tmp_path):
    ds = ana.rao_dataset(OMEGA, BETAS)
    rad = ana.radiation_dataset(OMEGA)
    k = irf.irf_dataset(rad, np.arange(0, 30, 0.1))
    a, b = ana.coefficients(OMEGA)
    fit = statespace.fit_radiation_statespace(OMEGA, a, b, ana.A_INF, tol=1e-3)
    path = tmp_path / "ship.h5"
    bemio.write_bemio_h5(ds, path, irf=k, statespace=fit)
    with h5py.File(path, "r") as h5:
        for name in REQUIRED:
            assert name in h5, name
        assert h5["simulation_parameters/water_depth"][()] == b"infinite"
        am = h5["body1/hydro_coeffs/added_mass/all"][()]
        assert am.shape == (6, 6, len(OMEGA))  # [influenced, radiating, frequency]
        np.testing.assert_allclose(am[4, 2, :], a[:, 4, 2] / RHO, rtol=1e-12)
        rd = h5["body1/hydro_coeffs/radiation_damping/all"][()]
        np.testing.assert_allclose(rd[3, 3, 7], b[7, 3, 3] / (RHO * OMEGA[7]), rtol=1e-12)
        re = h5["body1/hydro_coeffs/excitation/re"][()]
        im = h5["body1/hydro_coeffs/excitation/im"][()]
        assert re.shape == (6, 2, len(OMEGA))  # [dof, heading, frequency]
        x = ana.excitation(OMEGA[5], np.pi)[0, 0, 2]
        assert re[2, 1, 5] == pytest.approx(x.real / (RHO * G))
        assert im[2, 1, 5] == pytest.approx(-x.imag / (RHO * G))  # exp(+i w t), as WEC-Sim
        np.testing.assert_allclose(h5["simulation_parameters/wave_dir"][()].ravel(), [90.0, 180.0])
        kk = h5["body1/hydro_coeffs/radiation_damping/impulse_response_fun/K"][()]
        np.testing.assert_allclose(kk[2, 2, 0], ana.kernel_time([0.0])[0, 2, 2] / RHO, rtol=0.03)
        # WEC-Sim's per-entry SISO state space: K(t) = C exp(A t) B, with C normalised by rho
        ssa = h5["body1/hydro_coeffs/radiation_damping/state_space/A/all"][()]
        ssb = h5["body1/hydro_coeffs/radiation_damping/state_space/B/all"][()]
        ssc = h5["body1/hydro_coeffs/radiation_damping/state_space/C/all"][()]
        n = int(h5["body1/hydro_coeffs/radiation_damping/state_space/it"][()][2, 2])
        from scipy.linalg import expm

        k_ss = (ssc[2, 2, :, :n] @ expm(ssa[2, 2, :n, :n] * 1.5) @ ssb[2, 2, :n, :]).item() * RHO
        assert k_ss == pytest.approx(ana.kernel_time([1.5])[0, 2, 2], rel=1e-3)
    back = bemio.read_bemio_h5(path)
    np.testing.assert_allclose(back["added_mass"], a, rtol=1e-12)
    np.testing.assert_allclose(back["added_mass_inf"], ana.A_INF, rtol=1e-12)
    np.testing.assert_allclose(back["hydrostatic_stiffness"], ana.STIFF, rtol=1e-12)
    f = ds["excitation_force"].isel(forward_speed=0).transpose("influenced_dof", "wave_direction", "omega")
    np.testing.assert_allclose(back["excitation_force"], f.values, rtol=1e-12)


def test_forward_speed_refused(tmp_path):
    with pytest.raises(InputError, match="forward speed"):
        bemio.write_bemio_h5(ana.rao_dataset(OMEGA, BETAS, 5.0), tmp_path / "u.h5")


def test_centres_relative_to_the_reference_point_and_irf_grid(tmp_path):
    # the attributes compute_rao writes (hydro frame: x from AP, z from the waterline), typed here
    ds = ana.rao_dataset(OMEGA, BETAS)
    ds.attrs.update(reference_point=[40.0, 0.0, 1.0], cog=[41.5, 0.0, 2.0],
                    centre_of_buoyancy=np.array([39.0, 0.0, -3.0]))
    rad_omega = np.linspace(0.1, 6.0, 90)  # the IRF from a wider radiation grid than the RAO grid
    k = irf.irf_dataset(ana.radiation_dataset(rad_omega), np.arange(0, 10, 0.1))
    path = tmp_path / "ship.h5"
    bemio.write_bemio_h5(ds, path, irf=k, irf_omega=rad_omega)
    with h5py.File(path, "r") as h5:
        np.testing.assert_allclose(h5["body1/properties/cg"][()].ravel(), [1.5, 0.0, 1.0])
        np.testing.assert_allclose(h5["body1/properties/cb"][()].ravel(), [-1.0, 0.0, -4.0])
        w = h5["body1/hydro_coeffs/radiation_damping/impulse_response_fun/w"][()].ravel()
        np.testing.assert_allclose(w, rad_omega)


def test_missing_or_non_finite_inputs_are_refused(tmp_path):
    ds = ana.rao_dataset(OMEGA, BETAS)
    with pytest.raises(InputError, match="'hydrostatic_stiffness' is missing"):
        bemio.write_bemio_h5(ds.drop_vars("hydrostatic_stiffness"), tmp_path / "a.h5")
    bad = ds.copy(deep=True)
    bad["excitation_force"][..., 3, 2] = np.nan
    with pytest.raises(InputError, match="'excitation_force' has NaN"):
        bemio.write_bemio_h5(bad, tmp_path / "b.h5")
    assert not (tmp_path / "a.h5").exists() and not (tmp_path / "b.h5").exists()


def test_inf_freq_is_the_kernels_added_mass_inf_and_the_datasets_is_kept(tmp_path):
    # an IRF dataset whose A(inf) differs from the RAO dataset's (as the exported consistent kernel's
    # may): inf_freq carries the kernel's, inf_freq_dataset the dataset's; without an IRF, the dataset's
    ds = ana.rao_dataset(OMEGA, BETAS)
    k = irf.irf_dataset(ana.radiation_dataset(OMEGA), np.arange(0, 10, 0.1))
    shifted = ana.A_INF.copy()
    shifted[2, 4] = shifted[4, 2] = ana.A_INF[2, 4] + 1234.0
    k["added_mass_inf"] = (("influenced_dof", "radiating_dof"), shifted)
    bemio.write_bemio_h5(ds, tmp_path / "k.h5", irf=k)
    with h5py.File(tmp_path / "k.h5", "r") as h5:
        h = h5["body1/hydro_coeffs/added_mass"]
        np.testing.assert_allclose(h["inf_freq"][()] * RHO, shifted, rtol=1e-12)
        np.testing.assert_allclose(h["inf_freq_dataset"][()] * RHO, ana.A_INF, rtol=1e-12)
    back = bemio.read_bemio_h5(tmp_path / "k.h5")
    np.testing.assert_allclose(back["added_mass_inf_dataset"], ana.A_INF, rtol=1e-12)
    bemio.write_bemio_h5(ds, tmp_path / "plain.h5")
    with h5py.File(tmp_path / "plain.h5", "r") as h5:
        h = h5["body1/hydro_coeffs/added_mass"]
        assert "inf_freq_dataset" not in h
        np.testing.assert_allclose(h["inf_freq"][()] * RHO, ana.A_INF, rtol=1e-12)
