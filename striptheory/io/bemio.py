"""BEMIO HDF5 file for WEC-Sim (layout of WEC-Sim's writeBEMIOH5.m / readBEMIOH5.m).

Matched layout (h5py / C order shown; WEC-Sim writes MATLAB column-major arrays, which h5py sees with
the dimensions reversed, so ``hydro.A(i, j, f)`` appears as ``[i, j, f]`` after WEC-Sim's permute):

* ``/bem_data/code`` (string), ``/simulation_parameters/{scaled, g, rho, T, w, wave_dir, water_depth}``
  (``water_depth`` is the string ``infinite`` in deep water, as BEMIO writes it);
* ``/body1/properties/{name, body_number, cg, cb, disp_vol, dof, dof_start, dof_end}``;
* ``/body1/hydro_coeffs/linear_restoring_stiffness`` [i, j] = C / (rho g);
* ``added_mass/all`` [i, j, f] = A / rho, ``added_mass/inf_freq`` [i, j] = A(inf) / rho: the A(inf) of
  the IRF when one is written (``striptheory export``: the kernel fitted to A and B with the
  dataset's A(inf) where it fits and a fitted one elsewhere, ``io/irf_export.py``, so that K, A(inf),
  A(w) and B(w) satisfy Ogilvie's relation, as WEC-Sim's radiationIRF itself
  recomputes Ainf from its kernel for non-WAMIT data), the dataset's otherwise; the dataset's value
  is kept in ``added_mass/inf_freq_dataset`` when it differs (not read by WEC-Sim);
* ``radiation_damping/all`` [i, j, f] = B / (rho w);
* ``excitation/{re, im, mag, phase}`` [i, beta, f] = X / (rho g) in WAMIT's ``exp(+i w t)``
  convention (the conjugate of ours, as WEC-Sim's readCAPYTAINE does), phase in rad;
* ``radiation_damping/impulse_response_fun/{K [i, j, t] = K / rho, t, w}``;
* ``radiation_damping/state_space/{A/all [i, j, r, c], B/all [i, j, r, 0], C/all [i, j, 0, c],
  D/all [i, j], it [i, j]}`` per entry, padded to the largest order; C and D normalised by rho. D is
  the feedthrough that makes the model passive at every frequency (docs/timedomain.md); a model that
  is not passive is refused.

i = influenced (force) DOF, j = radiating DOF, f = frequency index. Vectors are written as MATLAB row
vectors (h5py shape (n, 1)), scalars as (1, 1). BEMIO/WEC-Sim has no forward speed: the excitation
and the radiation coefficients share one frequency vector, so only U = 0 datasets are accepted.
"""

from __future__ import annotations

import os

import h5py
import numpy as np
import xarray as xr

from striptheory.errors import InputError
from striptheory.io.atomic import atomic_path
from striptheory.io.wamit import radiation_tables, single_speed
from striptheory.validators import nonfinite_location

__all__ = ["read_bemio_h5", "write_bemio_h5"]


def _put(h5, path, value, description="", units=""):
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = arr.reshape(1, 1)
    elif arr.ndim == 1:
        arr = arr.reshape(-1, 1)
    d = h5.create_dataset(path, data=arr)
    d.attrs["description"] = description
    d.attrs["units"] = units


def _put_text(h5, path, text):
    h5.create_dataset(path, data=np.bytes_(text))


def _point(ds: xr.Dataset, name: str, default=None) -> np.ndarray:
    """The point attribute ``name`` of ``ds`` (:func:`striptheory.dataset.point_attribute`; InputError
    unless three finite numbers), ``default`` where it is absent."""
    from striptheory.dataset import point_attribute

    if name not in ds.attrs:
        return np.asarray(default, dtype=float)
    return point_attribute(ds.attrs[name], f"BEMIO export: attribute {name!r}")


def write_bemio_h5(
    ds: xr.Dataset,
    path: str | os.PathLike,
    *,
    irf: xr.Dataset | None = None,
    irf_omega=None,
    statespace=None,
    body_name: str = "ship",
    code: str = "striptheory",
) -> None:
    """Write a zero-speed RAO dataset (and optionally its IRF and state-space fit) as BEMIO HDF5.

    Parameters
    ----------
    ds : RAO dataset (docs/dataset.md), one forward speed, U = 0.
    path : output ``.h5`` file.
    irf : output of :func:`striptheory.timedomain.irf.irf_dataset` (optional); its ``added_mass_inf``
        is written as ``inf_freq`` (the A(inf) the kernel goes with; the state space must be fitted
        with the same one).
    irf_omega : the frequencies [rad/s] the IRF was computed from (default: those of ``ds``); written
        to ``impulse_response_fun/w``.
    statespace : :class:`striptheory.timedomain.statespace.RadiationStateSpace` (optional).
    """
    _, u = single_speed(ds, "BEMIO")
    if u != 0.0:
        raise InputError(
            f"BEMIO export: U = {u} m/s; BEMIO/WEC-Sim files have no forward speed (radiation and "
            "excitation share one frequency vector); use the WAMIT or netCDF export"
        )
    w, a, b, a_inf, _, _ = radiation_tables(ds, None, "BEMIO")
    if a_inf is None:
        raise InputError("BEMIO export: variable 'added_mass_inf' is missing")
    for name in ("excitation_force", "hydrostatic_stiffness"):
        if name not in ds:
            raise InputError(f"BEMIO export: variable '{name}' is missing")
        where = nonfinite_location(ds[name])
        if where is not None:
            raise InputError(f"BEMIO export: '{name}' has {where}")
    d1 = ds.isel(forward_speed=0) if "forward_speed" in ds.dims else ds
    rho = float(ds["rho"]) if "rho" in ds else 1025.0
    g = float(ds["g"]) if "g" in ds else 9.81
    x = np.conj(
        np.asarray(d1["excitation_force"].transpose("influenced_dof", "wave_direction", "omega").values)
    )
    w_x = np.asarray(d1["omega"].values, dtype=float)
    if not np.allclose(np.sort(w_x), np.sort(w)):
        raise InputError("BEMIO export: excitation and radiation frequencies differ")
    order = np.argsort(w)
    w, a, b = w[order], a[order], b[order]
    x = x[:, :, np.argsort(w_x)]
    c = np.asarray(
        d1["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values, dtype=float
    )
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as h5:
        _put_text(h5, "bem_data/code", code)
        _put_text(h5, "body1/properties/name", body_name)
        _put(h5, "simulation_parameters/scaled", 0)
        _put(h5, "simulation_parameters/g", g, "Gravitational acceleration", "m/s^2")
        _put(h5, "simulation_parameters/rho", rho, "Water density", "kg/m^3")
        _put(h5, "simulation_parameters/T", 2 * np.pi / w, "Wave periods", "s")
        _put(h5, "simulation_parameters/w", w, "Wave frequencies", "rad/s")
        _put(
            h5,
            "simulation_parameters/wave_dir",
            np.degrees(d1["wave_direction"].values),
            "Wave direction",
            "deg",
        )
        depth = float(ds["water_depth"]) if "water_depth" in ds else np.inf
        if np.isinf(depth):
            _put_text(h5, "simulation_parameters/water_depth", "infinite")
        else:
            _put(h5, "simulation_parameters/water_depth", depth, "Water depth", "m")
        ref = _point(ds, "reference_point", np.zeros(3))
        p = "body1/properties/"
        _put(h5, p + "body_number", 1, "Number of rigid body from the BEM simulation")
        # attributes of compute_rao, hydro frame (x from AP, y, z from the waterline), like the reference
        cg = _point(ds, "cog", ref) - ref
        cb = _point(ds, "centre_of_buoyancy", ref) - ref
        _put(h5, p + "cg", cg, "Center of gravity (relative to the reference point)", "m")
        _put(h5, p + "cb", cb, "Center of buoyancy (relative to the reference point)", "m")
        mass = float(d1["inertia_matrix"].values[0, 0]) if "inertia_matrix" in d1 else np.nan
        _put(h5, p + "disp_vol", mass / rho, "Displaced volume (mass / rho, floating at rest)", "m^3")
        _put(h5, p + "dof", 6, "Degrees of freedom")
        _put(h5, p + "dof_start", 1, "Degrees of freedom")
        _put(h5, p + "dof_end", 6, "Degrees of freedom")
        h = "body1/hydro_coeffs/"
        _put(
            h5, h + "linear_restoring_stiffness", c / (rho * g), "Hydrostatic stiffness (normalized by rho*g)"
        )
        a_inf_k = a_inf
        if irf is not None and "added_mass_inf" in irf:
            a_inf_k = np.asarray(irf["added_mass_inf"].transpose("influenced_dof", "radiating_dof").values,
                                 dtype=float)
        _put(h5, h + "added_mass/inf_freq", a_inf_k / rho,
             "Infinite frequency added mass (normalized by rho)")
        if not np.array_equal(a_inf_k, a_inf):
            _put(h5, h + "added_mass/inf_freq_dataset", a_inf / rho, "Infinite frequency added mass of the "
                 "input dataset (normalized by rho; inf_freq is the one fitted with the impulse response "
                 "function)")
        _put(h5, h + "added_mass/all", np.moveaxis(a, 0, -1) / rho, "Added mass (normalized by rho)")
        _put(
            h5,
            h + "radiation_damping/all",
            np.moveaxis(b / w[:, None, None], 0, -1) / rho,
            "Radiation damping (normalized by rho*w)",
        )
        xn = x / (rho * g)
        _put(h5, h + "excitation/re", xn.real, "Real component of excitation force (normalized by rho*g)")
        _put(
            h5, h + "excitation/im", xn.imag, "Imaginary component of excitation force (normalized by rho*g)"
        )
        _put(h5, h + "excitation/mag", np.abs(xn), "Magnitude of excitation force (normalized by rho*g)")
        _put(h5, h + "excitation/phase", np.angle(xn), "Phase angle of excitation force", "rad")
        if irf is not None:
            k = np.asarray(
                irf["retardation_kernel"].transpose("influenced_dof", "radiating_dof", "time").values
            )
            r = h + "radiation_damping/impulse_response_fun/"
            _put(h5, r + "K", k / rho, "Impulse response function (normalized by rho)")
            _put(h5, r + "t", irf["time"].values, "Time vector for the impulse response function", "s")
            w_irf = w if irf_omega is None else np.sort(np.asarray(irf_omega, dtype=float))
            _put(h5, r + "w", w_irf, "Frequencies used to compute the impulse response function", "rad/s")
        if statespace is not None and statespace.pairs:
            if not (getattr(statespace, "passive", False) or _passive(statespace)):
                raise InputError("BEMIO export: the radiation state-space model is not passive at every "
                                 "frequency (fit it with enforce_passive=True)")
            merged = statespace.merged_pairs() if hasattr(statespace, "merged_pairs") else statespace.pairs
            n = max(pf.order for pf in merged)
            ssa = np.zeros((6, 6, n, n))
            ssb = np.zeros((6, 6, n, 1))
            ssc = np.zeros((6, 6, 1, n))
            it = np.zeros((6, 6))
            for pf in merged:
                m = pf.order
                ssa[pf.i, pf.j, :m, :m] = pf.A
                ssb[pf.i, pf.j, :m, 0] = pf.B[:, 0]
                ssc[pf.i, pf.j, 0, :m] = pf.C[0] / rho
                it[pf.i, pf.j] = m
            s = h + "radiation_damping/state_space/"
            _put(h5, s + "A/all", ssa, "State Space A Coefficient")
            _put(h5, s + "B/all", ssb, "State Space B Coefficient")
            _put(h5, s + "C/all", ssc, "State Space C Coefficient (normalized by rho)")
            d_all = np.asarray(getattr(statespace, "D", np.zeros((6, 6))), dtype=float) / rho
            _put(h5, s + "D/all", d_all, "State Space D Coefficient (normalized by rho; the feedthrough of "
                 "the passivity enforcement)")
            _put(h5, s + "it", it, "Order of state space realization")


def read_bemio_h5(path: str | os.PathLike) -> dict:
    """Read the arrays of a BEMIO file back, dimensional and in our conventions (for round trips)."""
    try:
        h5 = h5py.File(path, "r")
    except OSError as exc:
        raise InputError(f"{path}: not a readable HDF5 file ({exc})") from None
    with h5:
        rho = float(h5["simulation_parameters/rho"][()].ravel()[0])
        g = float(h5["simulation_parameters/g"][()].ravel()[0])
        w = h5["simulation_parameters/w"][()].ravel()
        h = h5["body1/hydro_coeffs"]
        out = {
            "rho": rho,
            "g": g,
            "omega": w,
            "wave_direction": np.radians(h5["simulation_parameters/wave_dir"][()].ravel()),
            "added_mass": np.moveaxis(h["added_mass/all"][()], -1, 0) * rho,
            "added_mass_inf": h["added_mass/inf_freq"][()] * rho,
            "added_mass_inf_dataset": h["added_mass/inf_freq_dataset"][()] * rho
            if "added_mass/inf_freq_dataset" in h else h["added_mass/inf_freq"][()] * rho,
            "radiation_damping": np.moveaxis(h["radiation_damping/all"][()], -1, 0) * rho * w[:, None, None],
            "hydrostatic_stiffness": h["linear_restoring_stiffness"][()] * rho * g,
            "excitation_force": np.conj(h["excitation/re"][()] + 1j * h["excitation/im"][()]) * rho * g,
        }
        if "radiation_damping/impulse_response_fun/K" in h:
            out["retardation_kernel"] = h["radiation_damping/impulse_response_fun/K"][()] * rho
            out["time"] = h["radiation_damping/impulse_response_fun/t"][()].ravel()
    return out


def _passive(statespace) -> bool:
    """The Hamiltonian / sweep test of a model not flagged passive by the enforcement (a plain fit may be
    passive by itself: it is tested, not refused for the missing flag)."""
    from striptheory.timedomain.statespace import passivity_check

    return bool(passivity_check(statespace)[0])
