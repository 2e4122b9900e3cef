"""RAO datasets: build the Capytaine-compatible xarray Dataset, write and read netCDF.

Layout and names: docs/dataset.md. Complex variables are stored in netCDF as Capytaine does: an extra
leading dimension ``complex = ["re", "im"]``. Attributes are kept netCDF-safe (str, int, float, 1-D
float arrays); nested inputs are stored as JSON strings (``inputs_json``) so that a file alone says
how it was made.
"""

from __future__ import annotations

import json
import os
import threading

import numpy as np
import xarray as xr

from striptheory.conventions import DOF_NAMES, convention_attributes
from striptheory.errors import InputError
from striptheory.io.atomic import atomic_path
from striptheory.strip.assembly import StripCoefficients


def _attr_value(v):
    if isinstance(v, bool):
        return int(v)
    if v is None:
        return "none"
    if isinstance(v, str | int | float | np.integer | np.floating):
        return v
    arr = np.asarray(v)
    if arr.dtype.kind in "fiu" and arr.ndim <= 1:
        return arr.astype(float)
    return json.dumps(v if not isinstance(v, np.ndarray) else v.tolist())


def safe_attributes(attrs: dict) -> dict:
    """Attributes converted to netCDF-safe values (bool -> int, None -> "none", nested -> JSON)."""
    return {str(k): _attr_value(v) for k, v in attrs.items()}


def build_dataset(coefficients: StripCoefficients, rao: np.ndarray, inertia_matrix: np.ndarray,
                  hydrostatic_stiffness: np.ndarray, roll_damping_viscous: np.ndarray, *,
                  rho: float, g: float, attrs: dict | None = None,
                  water_depth: float = np.inf) -> xr.Dataset:
    """Assemble the RAO dataset (docs/dataset.md) from the strip coefficients and the solved RAOs;
    ``wavenumber``/``wavelength`` are those of the ``water_depth`` [m] (deep water by default)."""
    c = coefficients
    dims3 = ("forward_speed", "wave_direction", "omega")
    if np.isfinite(water_depth):
        from striptheory.waves import finite_depth_wave_number
        k = np.asarray(finite_depth_wave_number(c.omega, water_depth, g), dtype=float)
    else:
        k = c.omega**2 / g
    coords = {
        "omega": ("omega", c.omega),
        "period": ("omega", 2 * np.pi / c.omega),
        "wavenumber": ("omega", k),
        "wavelength": ("omega", 2 * np.pi / k),
        "wave_direction": ("wave_direction", c.wave_direction),
        "forward_speed": ("forward_speed", c.forward_speed),
        "radiating_dof": ("radiating_dof", list(DOF_NAMES)),
        "influenced_dof": ("influenced_dof", list(DOF_NAMES)),
        "encounter_omega": (dims3, c.encounter_omega),
        "rho": rho, "g": g, "water_depth": float(water_depth),
    }
    # [..., influenced, radiating] -> dims (..., radiating_dof, influenced_dof)
    mat_dims = dims3 + ("radiating_dof", "influenced_dof")
    vec_dims = dims3 + ("influenced_dof",)
    data = {
        "added_mass": (mat_dims, np.swapaxes(c.added_mass, -1, -2)),
        "radiation_damping": (mat_dims, np.swapaxes(c.radiation_damping, -1, -2)),
        "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), hydrostatic_stiffness),
        "inertia_matrix": (("influenced_dof", "radiating_dof"), inertia_matrix),
        "added_mass_inf": (("radiating_dof", "influenced_dof"), c.added_mass_inf.T),
        "Froude_Krylov_force": (vec_dims, c.froude_krylov),
        "diffraction_force": (vec_dims, c.diffraction),
        "excitation_force": (vec_dims, c.froude_krylov + c.diffraction),
        "RAO": (vec_dims, rao),
        "roll_damping_viscous": (dims3, roll_damping_viscous),
        "omega_effective": (dims3, c.omega_effective),
    }
    ds = xr.Dataset(data, coords=coords)
    ds["added_mass"].attrs.update(units="kg, kg m, kg m^2", long_name="added mass at omega_effective")
    ds["radiation_damping"].attrs.update(units="kg/s, kg m/s, kg m^2/s")
    ds["RAO"].attrs.update(units="m/m (translations), rad/m (rotations)")
    ds["roll_damping_viscous"].attrs.update(units="N m s/rad", long_name="linearised additional B44")
    ds["omega_effective"].attrs.update(
        units="rad/s", long_name="max(|encounter_omega|, floor): where the 2-D data were taken")
    ds["encounter_omega"].attrs.update(units="rad/s", long_name="omega - k U cos(beta), signed")
    for name, units, long_name in (
            ("omega", "rad/s", "wave frequency"), ("period", "s", "wave period"),
            ("wavenumber", "rad/m", "wavenumber: omega^2/g, or k tanh(k h) = omega^2/g in depth h"),
            ("wavelength", "m", "wave length"),
            ("wave_direction", "rad",
             "direction the waves travel, from +x (pi = head seas, pi/2 = waves travelling to port)"),
            ("forward_speed", "m/s", "ship speed"), ("rho", "kg/m^3", "water density"),
            ("g", "m/s^2", "gravity"), ("water_depth", "m", "water depth")):
        ds[name].attrs.update(units=units, long_name=long_name)
    force_units = "N/m (forces), N m/m (moments), per unit wave amplitude"
    for name in ("Froude_Krylov_force", "diffraction_force", "excitation_force"):
        ds[name].attrs.update(units=force_units)
    ds["hydrostatic_stiffness"].attrs.update(units="N/m, N/rad, N m/m, N m/rad")
    ds["inertia_matrix"].attrs.update(units="kg, kg m, kg m^2")
    ds["added_mass_inf"].attrs.update(units="kg, kg m, kg m^2", long_name="infinite-frequency added mass")
    ds.attrs.update(convention_attributes())
    ds.attrs["reference_point"] = np.asarray(c.reference_point, dtype=float)
    ds.attrs["reference_point_frame"] = "x from AP, y to port, z from the calm waterline [m]"
    ds.attrs["phase_reference"] = "incident wave crest at the reference point's (x, y)"
    ds.attrs.update(safe_attributes(attrs or {}))
    return ds


def separate_complex_values(ds: xr.Dataset) -> xr.Dataset:
    """Complex variables -> real with a leading ``complex = ["re", "im"]`` dimension (as Capytaine)."""
    ds = ds.copy()
    for name in list(ds.data_vars):
        da = ds[name]
        if np.iscomplexobj(da.values):
            ds[name] = xr.DataArray(np.stack([da.values.real, da.values.imag]), dims=("complex",) + da.dims,
                                    attrs=da.attrs)
            ds.coords["complex"] = ["re", "im"]
    return ds


def merge_complex_values(ds: xr.Dataset) -> xr.Dataset:
    """Inverse of :func:`separate_complex_values`."""
    if "complex" not in ds.coords:
        return ds
    ds = ds.copy()
    for name in list(ds.data_vars):
        da = ds[name]
        if "complex" in da.dims:
            merged = da.sel(complex="re") + 1j * da.sel(complex="im")
            ds[name] = merged.drop_vars("complex", errors="ignore")
            ds[name].attrs = da.attrs
    return ds.drop_vars("complex", errors="ignore")


def capytaine_layout(ds: xr.Dataset) -> xr.Dataset:
    """Accept the layouts Capytaine writes: without ``forward_speed`` the dataset gets a scalar
    coordinate (the ``forward_speed`` attribute if there is one, else 0 m/s); a single wave direction
    given as a scalar coordinate becomes a dimension of length 1 of the wave-force variables; DOF
    coordinates in another order are put in the package order (Surge .. Yaw), so that code reading
    the arrays by position gets the right mode."""
    for dim in ("influenced_dof", "radiating_dof"):
        if dim in ds.dims:
            names = [str(v) for v in ds[dim].values]
            if names != list(DOF_NAMES) and sorted(names) == sorted(DOF_NAMES):
                ds = ds.reindex({dim: list(DOF_NAMES)})
    if "forward_speed" not in ds.dims and "forward_speed" not in ds.coords:
        ds = ds.assign_coords(forward_speed=float(ds.attrs.get("forward_speed", 0.0)))
    if "wave_direction" in ds.coords and ds["wave_direction"].ndim == 0:
        for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force", "RAO"):
            if name in ds and "wave_direction" not in ds[name].dims:
                ds[name] = ds[name].expand_dims("wave_direction")
    return ds


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike, *, allow_nonfinite: bool = False) -> None:
    """Write ``ds`` to netCDF (netCDF4 engine, complex split), atomically.

    A data variable holding NaN or inf is refused (:class:`InputError` naming it and where) unless
    ``allow_nonfinite``: nothing is written then.
    """
    from striptheory.validators import check_writable_dataset

    check_writable_dataset(ds, path, allow_nonfinite=allow_nonfinite)
    out = separate_complex_values(ds)
    out.attrs = safe_attributes(out.attrs)
    with _NETCDF_LOCK, atomic_path(path) as tmp:
        _to_netcdf4(out, tmp)


def _to_netcdf4(ds: xr.Dataset, path) -> None:
    """``ds.to_netcdf(path, engine="netcdf4")`` with the store opened under a plain thread lock.

    xarray asks dask which scheduler is active to choose its write lock, and that question imports
    ``dask.distributed`` (0.4 s, a quarter of a small CLI run). The data here are never dask arrays, so
    the lock xarray would choose is a thread lock anyway; the same encoding and writing path
    (``Dataset.dump_to_store``) is used.
    """
    from xarray.backends import NetCDF4DataStore

    store = NetCDF4DataStore.open(os.fspath(path), mode="w", format="NETCDF4", lock=threading.Lock())
    try:
        ds.dump_to_store(store)
    finally:
        store.close()


#: netCDF-C/HDF5 are not thread-safe, and xarray's own locks do not cover every call (closing a file,
#: for one): the writers and readers here take this lock, so that threads (a sweep on a threaded dask
#: cluster) never use the library at the same time. One process-wide lock, as the library is.
_NETCDF_LOCK = threading.RLock()


def read_netcdf(path: str | os.PathLike) -> xr.Dataset:
    """Read a dataset written by :func:`write_netcdf` (or Capytaine), complex values merged."""
    try:
        with _NETCDF_LOCK, xr.open_dataset(path, engine="netcdf4") as raw:
            ds = raw.load()
    except FileNotFoundError:
        raise InputError(f"{path}: file not found") from None
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: not a readable netCDF file ({exc})") from None
    except Exception as exc:  # noqa: BLE001 - a damaged file fails in many ways inside netCDF4/HDF5
        raise InputError(f"{path}: not a readable netCDF file ({type(exc).__name__}: {exc})") from None
    ds = merge_complex_values(ds)
    for name in ("radiating_dof", "influenced_dof", "dof"):
        if name in ds.coords:
            ds.coords[name] = ds.coords[name].astype(str)
    for name in POINT_ATTRIBUTES:
        if name in ds.attrs:
            ds.attrs[name] = point_attribute(ds.attrs[name], f"{path}: attribute {name!r}")
    if "forward_speed" in ds.attrs:  # a radiation dataset's speed (capytaine_layout, the exporters)
        ds.attrs["forward_speed"] = speed_attribute(ds.attrs["forward_speed"], f"{path}: attribute "
                                                    "'forward_speed'")
    return ds


def speed_attribute(value, where: str) -> float:
    """A forward-speed attribute as a float [m/s]; InputError naming ``where`` unless it is one finite
    number >= 0."""
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        v = None
    if v is None or v.size != 1 or not np.isfinite(v).all() or float(v.ravel()[0]) < 0:
        raise InputError(f"{where} = {value!r:.60}: need one finite speed >= 0 [m/s]")
    return float(v.ravel()[0])


#: dataset attributes that are points (x, y, z) [m]: read back as three finite floats
POINT_ATTRIBUTES = ("reference_point", "cog", "centre_of_buoyancy")


def point_attribute(value, where: str) -> np.ndarray:
    """A point attribute as (3,) floats (netCDF keeps it as an array; a space-separated string is
    accepted); InputError naming ``where`` unless it is three finite numbers."""
    try:
        p = np.asarray(value.split() if isinstance(value, str) else value, dtype=float).ravel()
    except (TypeError, ValueError):
        p = None
    if p is None or p.size != 3 or not np.all(np.isfinite(p)):
        raise InputError(f"{where} = {value!r}: need three finite numbers (x, y, z) [m]")
    return p
