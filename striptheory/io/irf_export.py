"""The retardation kernel and A(inf) an export writes (BEMIO ``ra_K``/``Ainf``, netCDF kernels).

The kernel is :func:`striptheory.timedomain.irf.consistent_kernel` (B(w) continued outside the grid so
that K reproduces the tabulated A(w) and B(w), the convolution's kernel). Its A(inf) is the dataset's
for every entry where the kernel with the dataset's value still reproduces A(w) within
:data:`KEEP_DATASET_ERROR` of the entry's peak, and the fitted one elsewhere (docs/timedomain.md,
"Exported kernels"): the file then carries one A(inf) for which K, A(w) and B(w) satisfy Ogilvie's
relation, and the state space fitted with that A(inf) stays as close to the dataset as before.
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

__all__ = ["KEEP_DATASET_ERROR", "export_irf"]

#: the dataset's A(inf) is kept for an entry whose consistent kernel with it misses A(w) by at most this
#: fraction of max|A_ij| (t to infinity); with 1 % the Series 60 mixed fit reached 1.7 % (the entries
#: couple through the passivity projection), with 0.5 % 0.41 %
KEEP_DATASET_ERROR = 0.005


def _mat(da: xr.DataArray, lead=()) -> np.ndarray:
    return np.asarray(da.transpose(*lead, "influenced_dof", "radiating_dof").values, dtype=float)


def export_irf(radiation: xr.Dataset, time, *, keep: float = KEEP_DATASET_ERROR) -> xr.Dataset:
    """Kernel dataset of :func:`~striptheory.timedomain.irf.irf_dataset` (``consistent=True``) with the
    A(inf) chosen per entry as described in the module docstring.

    Extra variables: ``added_mass_inf_dataset`` (the input's A(inf)) and ``added_mass_inf_fitted``
    (1 where the exported A(inf) is the fitted one, 0 where it is the dataset's).
    """
    from striptheory.timedomain import irf

    with warnings.catch_warnings(record=True) as notes:  # A(inf) fitted for every entry
        warnings.simplefilter("always")
        out = irf.irf_dataset(radiation, time, consistent=True)
    src = radiation.sortby("omega")
    w = np.asarray(src["omega"].values, dtype=float)
    a = _mat(src["added_mass"], ("omega",))
    b = _mat(src["radiation_damping"], ("omega",))
    b_inf = _mat(out["radiation_damping_inf"])
    stored = _mat(src["added_mass_inf"])
    fitted_inf = _mat(out["added_mass_inf"])
    fitted_err = _mat(out["kernel_added_mass_error"])
    with warnings.catch_warnings():  # a trial: its misfit decides, it is not the exported kernel
        warnings.simplefilter("ignore")
        trial = irf.consistent_kernel(w, a, b, damping_inf=b_inf, added_mass_inf=stored)
    keep_entry = trial.added_mass_error <= keep
    keep_entry &= keep_entry.T
    dims = ("influenced_dof", "radiating_dof")
    flag = ~keep_entry
    if keep_entry.any():
        mixed = np.where(keep_entry, stored, fitted_inf)
        with warnings.catch_warnings(record=True) as mixed_notes:
            warnings.simplefilter("always")
            kfit = irf.consistent_kernel(w, a, b, damping_inf=b_inf, added_mass_inf=mixed)
        if kfit.added_mass_error.max() <= max(keep, fitted_err.max()):
            notes = mixed_notes
            t = np.asarray(out["time"].values, dtype=float)
            k = kfit.kernel(t)
            out["retardation_kernel"] = (("time",) + dims, k, out["retardation_kernel"].attrs)
            out["added_mass_inf"] = (dims, mixed, out["added_mass_inf"].attrs)
            out["kernel_added_mass_error"] = (dims, kfit.added_mass_error,
                                              out["kernel_added_mass_error"].attrs)
            out["ogilvie_relative_error"] = (dims, irf.ogilvie_check(w, a, mixed, t, k),
                                             out["ogilvie_relative_error"].attrs)
        else:  # the mixed fit is worse than the fully fitted one: export that
            flag = np.ones((6, 6), dtype=bool)
    for note in notes:  # the warnings of the exported kernel only (irf.KERNEL_ADDED_MASS_WARNING)
        warnings.warn(note.message, stacklevel=2)
    out["added_mass_inf_dataset"] = (dims, stored, {
        "long_name": "infinite-frequency added mass of the input dataset"})
    out["added_mass_inf_fitted"] = (dims, flag.astype(np.int8), {
        "long_name": "1: added_mass_inf fitted with the kernel to A(w) and B(w); 0: the dataset's value"})
    out["added_mass_inf"].attrs["comment"] = (
        "the dataset's value where the kernel reproduces A(w) with it, else fitted (added_mass_inf_fitted)")
    out.attrs["added_mass_inf_keep_error"] = keep
    return out.transpose("time", "radiating_dof", "influenced_dof")
