"""Validators at the input boundary: one per input kind, each raising a one-line :class:`InputError`.

Input kinds and their validators

* CLI values: :func:`scalar_option` (an option repeated on the command line arrives as a list),
  :func:`check_allocation` (a request whose arrays would exceed the memory budget is refused before
  anything is allocated; the budget is :func:`memory_budget`, set by ``STRIPTHEORY_MEMORY_BUDGET``).
* API arguments: :func:`as_float_array`, :func:`as_count`.
* Datasets read by a consumer (plot, export, simulate, WAMIT/BEMIO writers): :func:`check_dataset`,
  the one dataset validator (variables, dimensions, numeric dtype, the six DOFs, distinct finite
  coordinates, finite values); :func:`nonfinite_location` says where the first non-finite value is.
* Datasets about to be written: :func:`check_writable_dataset` (the NaN guard of every writer).

Hull geometry, hull.toml and loading tables are validated by their readers
(:mod:`striptheory.hull.readers`, :mod:`striptheory.hull.loading`), which use these helpers.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence

import numpy as np

from striptheory.errors import InputError

#: environment variable holding the memory budget (bytes, or with a suffix K, M, G: ``"4G"``)
MEMORY_BUDGET_ENV = "STRIPTHEORY_MEMORY_BUDGET"
#: default memory budget [bytes] for one array request
DEFAULT_MEMORY_BUDGET = 4 * 1024**3

#: largest hull or loading coordinate accepted [m]: beyond it the input is taken as a unit slip or
#: garbage (squares and cubes of such values overflow in the hydrostatics and inertia)
MAX_COORDINATE = 1.0e5
#: most stations accepted when cutting a mesh or generating a hull
MAX_STATIONS = 10_000

_SUFFIX = {"": 1, "B": 1, "K": 1024, "KB": 1024, "KIB": 1024, "M": 1024**2, "MB": 1024**2,
           "MIB": 1024**2, "G": 1024**3, "GB": 1024**3, "GIB": 1024**3, "T": 1024**4, "TB": 1024**4,
           "TIB": 1024**4}

from striptheory.conventions import DOF_NAMES  # noqa: E402


# --------------------------------------------------------------------------- resources
def memory_budget() -> int:
    """The memory budget [bytes] of one array request: ``STRIPTHEORY_MEMORY_BUDGET`` or 4 GiB."""
    text = os.environ.get(MEMORY_BUDGET_ENV, "").strip()
    if not text:
        return DEFAULT_MEMORY_BUDGET
    number = text.rstrip("bBkKmMgGtTiI")
    unit = text[len(number):].strip().upper()
    try:
        value = float(number) * _SUFFIX[unit]
    except (ValueError, KeyError):
        raise InputError(f"{MEMORY_BUDGET_ENV}={text!r}: give a size such as 4G, 512M or a number of "
                         "bytes") from None
    if not (math.isfinite(value) and value > 0):
        raise InputError(f"{MEMORY_BUDGET_ENV}={text!r}: must be a positive size")
    return int(value)


def _human(n_bytes: float) -> str:
    for unit, size in (("TiB", 1024**4), ("GiB", 1024**3), ("MiB", 1024**2), ("KiB", 1024)):
        if n_bytes >= size:
            return f"{n_bytes / size:.3g} {unit}"
    return f"{n_bytes:.0f} B"


def check_allocation(shape: Sequence[float] | float, what: str, *, itemsize: int = 8,
                     copies: float = 1.0) -> None:
    """InputError naming ``what`` if arrays of ``shape`` (``copies`` of them) exceed the memory budget.

    ``shape`` may hold floats (a count computed from a range or a duration); a non-finite or negative
    count is refused too. Call this before allocating.
    """
    dims = [shape] if np.isscalar(shape) or shape is None else list(shape)
    total = float(itemsize) * float(copies)
    for d in dims:
        if isinstance(d, bool) or not isinstance(d, int | float | np.integer | np.floating):
            raise InputError(f"{what}: a count must be a number, got {d!r:.40}")
        d = float(d)
        if not math.isfinite(d) or d < 0:
            raise InputError(f"{what}: asks for {d:g} values")
        total *= max(d, 0.0)
    budget = memory_budget()
    if total > budget:
        raise InputError(f"{what}: needs about {_human(total)}, more than the memory budget "
                         f"{_human(budget)} (set {MEMORY_BUDGET_ENV} to raise it)")


# --------------------------------------------------------------------------- CLI values and API arguments
def scalar_option(value, option: str):
    """``value`` unless it is a list/tuple (an option repeated on the command line): InputError then."""
    if isinstance(value, list | tuple):
        raise InputError(f"{option}: given {len(value)} times; give it once")
    return value


def as_float_array(value, name: str, *, positive: bool = False, nonnegative: bool = False,
                   min_size: int = 1, ndim: int = 1) -> np.ndarray:
    """``value`` as a finite float array (InputError naming ``name`` for strings, NaN, wrong sign...)."""
    if isinstance(value, str | bytes | dict) or value is None:
        raise InputError(f"{name}: expected numbers, got {type(value).__name__} {value!r:.60}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected numbers, got {value!r:.60}") from None
    if arr.ndim > ndim:
        raise InputError(f"{name}: expected at most {ndim} dimension(s), got shape {arr.shape}")
    arr = np.atleast_1d(arr) if ndim >= 1 else arr
    if arr.size < min_size:
        raise InputError(f"{name}: expected at least {min_size} value(s), got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: NaN or infinite value(s) in {arr.ravel()[:6].tolist()}")
    if positive and np.any(arr <= 0):
        raise InputError(f"{name}: values must be > 0, got {arr.ravel()[:6].tolist()}")
    if nonnegative and np.any(arr < 0):
        raise InputError(f"{name}: values must be >= 0, got {arr.ravel()[:6].tolist()}")
    return arr


def as_count(value, name: str, *, minimum: int = 1, maximum: int | None = None) -> int:
    """``value`` as an int >= ``minimum`` (and <= ``maximum``); a float must be whole, not NaN/inf."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InputError(f"{name}: expected a whole number, got {type(value).__name__} {value!r:.60}")
    if not math.isfinite(float(value)) or float(value) != round(float(value)):
        raise InputError(f"{name}: expected a whole number, got {value!r}")
    n = int(value)
    if n < minimum or (maximum is not None and n > maximum):
        upper = "" if maximum is None else f" and <= {maximum}"
        raise InputError(f"{name}: must be >= {minimum}{upper}, got {n}")
    return n


# --------------------------------------------------------------------------- datasets
def nonfinite_location(da) -> str | None:
    """None if every value of the DataArray ``da`` is finite, else where the first non-finite one is.

    E.g. ``"NaN at omega=0.7143, influenced_dof=Heave (3 non-finite values)"``; angles named
    ``wave_direction`` are given in degrees.
    """
    vals = np.asarray(da.values)
    if not np.issubdtype(vals.dtype, np.number):
        return f"non-numeric values (dtype {vals.dtype})"
    bad = ~np.isfinite(vals)
    if not bad.any():
        return None
    idx = np.unravel_index(int(np.argmax(bad)), vals.shape)
    where = []
    for dim, i in zip(da.dims, idx, strict=True):
        if dim in da.coords:
            v = da.coords[dim].values[i]
            if dim == "wave_direction" and isinstance(v, float | np.floating):
                where.append(f"wave_direction={np.degrees(float(v)):g} deg")
            elif isinstance(v, float | np.floating):
                where.append(f"{dim}={float(v):.4g}")
            else:
                where.append(f"{dim}={v}")
        else:
            where.append(f"{dim}[{i}]")
    first = vals[idx]
    kind = "NaN" if np.isnan(first) else "inf"
    at = f" at {', '.join(where)}" if where else ""
    return f"{kind}{at} ({int(bad.sum())} non-finite value{'s' if bad.sum() > 1 else ''})"


#: dimensions whose coordinate values the consumers read
_NEEDS_COORDINATE = ("omega", "wave_direction", "forward_speed", "influenced_dof", "radiating_dof")


def _check_coordinate(ds, name: str, where: str, variable: str, six_dofs: bool = True) -> None:
    c = ds.coords[name]
    vals = np.asarray(c.values)
    if vals.ndim != 1:
        return
    if name in ("influenced_dof", "radiating_dof", "dof"):
        if not six_dofs:
            return
        have = [str(v) for v in vals]
        if sorted(have) != sorted(DOF_NAMES):
            raise InputError(f"{where}: {variable} has the DOFs {', '.join(have)} ({name}); all six "
                             f"({', '.join(DOF_NAMES)}) are needed")
        return
    if not np.issubdtype(vals.dtype, np.number):
        raise InputError(f"{where}: coordinate {name} is not numeric (dtype {vals.dtype})")
    if np.iscomplexobj(vals) or not np.all(np.isfinite(vals)):
        raise InputError(f"{where}: coordinate {name} has NaN, infinite or complex values")
    if len(np.unique(vals)) != len(vals):
        raise InputError(f"{where}: coordinate {name} has repeated values")
    if name == "omega" and np.any(vals <= 0):
        raise InputError(f"{where}: omega must be > 0 rad/s, got {vals.min():g}")


def check_dataset(ds, where: str, *, required: Iterable[str] = (), optional: Iterable[str] = (),
                  dims: dict[str, Sequence[str]] | None = None, consumer: str = "", finite: bool = True,
                  six_dofs: bool = True) -> None:
    """The one validator of datasets read by a consumer (plot, export, simulate, WAMIT, BEMIO).

    InputError (one line naming ``where`` and the variable or coordinate) unless ``ds`` is an xarray
    Dataset with every ``required`` variable (and each ``optional`` one that is present) numeric,
    with the dimensions ``dims[name]`` (when given), finite values and, on its DOF coordinates, the
    six DOFs; and unless every 1-D coordinate those variables use has distinct finite numeric values
    (omega > 0). ``consumer`` (e.g. ``"WAMIT export"``) is named when a variable is missing.
    ``finite=False`` lets non-finite values through (a plot skips them), ``six_dofs=False`` accepts a
    subset of the DOFs.
    """
    import xarray as xr

    if not isinstance(ds, xr.Dataset):
        raise InputError(f"{where}: expected an xarray Dataset, got {type(ds).__name__}")
    dims = dims or {}
    needed = f", needed by {consumer}" if consumer else ""
    names = list(required)
    for name in names:
        if name not in ds.variables:
            raise InputError(f"{where}: no variable {name!r}{needed}")
    names += [n for n in optional if n in ds.variables]
    seen: set[str] = set()
    for name in names:
        da = ds[name]
        missing = [d for d in dims.get(name, ()) if d not in da.dims]
        if missing:
            raise InputError(f"{where}: {name} has dimensions {da.dims}, missing {', '.join(missing)}")
        for dim in da.dims:
            if dim in _NEEDS_COORDINATE and dim not in ds.coords:
                raise InputError(f"{where}: {name} has the dimension {dim} without coordinate values")
            if dim in ds.coords and dim not in seen:
                seen.add(dim)
                _check_coordinate(ds, dim, where, name, six_dofs)
        if not finite:
            vals = np.asarray(da.values)
            if not np.issubdtype(vals.dtype, np.number):
                raise InputError(f"{where}: {name} has non-numeric values (dtype {vals.dtype})")
            continue
        msg = nonfinite_location(da)
        if msg is not None:
            raise InputError(f"{where}: {name} has {msg}")
        _check_magnitude(da, where, name)


#: largest and smallest (nonzero) magnitude of a dataset variable that consumers accept: beyond, the
#: fits and products over the values overflow or underflow (a radiation table scaled by 1e300 made the
#: state-space fit's eigensolver fail; one scaled by 1e-300 printed an "inf %" error)
MAGNITUDE_RANGE = (1e-100, 1e100)


def _check_magnitude(da, where: str, name: str) -> None:
    vals = np.abs(np.asarray(da.values))
    top = float(vals.max(initial=0.0))
    lo, hi = MAGNITUDE_RANGE
    if top > hi or 0.0 < top < lo:
        raise InputError(f"{where}: {name} has values of magnitude {top:.3g} (its largest), outside "
                         f"{lo:g}..{hi:g}: not physical data in SI units (the computations with it would "
                         "overflow or underflow)")


#: attribute by which a data variable declares what its non-finite values mean (e.g. "inf: the
#: criterion is not reached at any Hs"); the NaN guard lets such a variable through, and the file says why
NONFINITE_MEANING = "nonfinite_meaning"


def check_writable_dataset(ds, target, *, allow_nonfinite: bool = False) -> None:
    """NaN guard of the writers: InputError naming ``target``, the variable and where, if a numeric
    data variable of ``ds`` holds NaN or inf (unless ``allow_nonfinite``, or unless the variable states
    the meaning of its non-finite values in its :data:`NONFINITE_MEANING` attribute)."""
    if allow_nonfinite:
        return
    for name in ds.data_vars:
        if str(ds[name].attrs.get(NONFINITE_MEANING, "")).strip():
            continue
        vals = np.asarray(ds[name].values)
        if not np.issubdtype(vals.dtype, np.number):
            continue
        msg = nonfinite_location(ds[name])
        if msg is not None:
            raise InputError(f"{target}: not written, {name} has {msg} (pass allow_nonfinite=True to "
                             "write it anyway)")
