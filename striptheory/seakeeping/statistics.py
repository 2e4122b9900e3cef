"""Spectral statistics of linear responses in irregular seas: works on ANY complex transfer function.

For a response with transfer function H(U, beta, omega) in a sea of spectrum S(omega) and spreading
D(theta) about the mean direction beta_m, the response moments in the encounter frequency are

    m_n = sum_j w_j integral |omega_e(U, beta_m + theta_j, omega)|^n |H(U, beta_m + theta_j, omega)|^2
          S(omega) domega

(trapezoidal rule in omega on the RAO grid: the sea's energy outside the grid is not counted;
quadrature weights w_j from :func:`striptheory.seakeeping.spreading.direction_weights`).
From these (Ochi 1973; Price and Bishop 1974):

* ``rms = sqrt(m0)``, significant amplitude ``2 sqrt(m0)`` (double amplitude ``4 sqrt(m0)``),
  zero-crossing period ``Tz = 2 pi sqrt(m0/m2)``, mean crest period ``Tc = 2 pi sqrt(m2/m4)``,
  bandwidth ``eps = sqrt(1 - m2^2/(m0 m4))``; the RMS velocity and acceleration of a displacement are
  ``sqrt(m2)`` and ``sqrt(m4)``;
* probability that a peak exceeds a: ``exp(-a^2/(2 m0))`` (Rayleigh, narrow band), the number of
  such events per hour ``3600/Tz * exp(-a^2/(2 m0))``;
* the most probable extreme amplitude in a duration T with Ochi's (1973) bandwidth correction,
  ``sqrt(2 m0 ln(2 sqrt(1-eps^2)/(1+sqrt(1-eps^2)) n))``, n = T/(2 pi) sqrt(m4/m2) the number of
  maxima (for eps -> 0 this is sqrt(2 m0 ln(T/Tz))), and the expected largest of the narrow-band
  process ``sqrt(2 m0 ln N) + 0.5772 sqrt(m0/(2 ln N))``, N = T/Tz (Cartwright and Longuet-Higgins
  1956, leading terms).

Nothing here depends on what the response is: a loads dataset passes its own transfer functions.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from striptheory.errors import InputError

EULER_GAMMA = np.euler_gamma  # (numpy's constant)

__all__ = ["expected_maximum", "moments", "most_probable_extreme", "statistics_from_moments",
           "transfer_moments", "trapezoid_weights", "direction_average"]


def trapezoid_weights(x: np.ndarray) -> np.ndarray:
    """Weights q with ``sum(q f) = trapezoid(f, x)``."""
    x = np.asarray(x, dtype=float)
    q = np.zeros_like(x)
    dx = np.diff(x)
    q[:-1] += dx / 2
    q[1:] += dx / 2
    return q


def moments(h2: np.ndarray, omega_e: np.ndarray, omega: np.ndarray, spectra: np.ndarray,
            orders=(0, 2, 4)) -> np.ndarray:
    """Long-crested response moments.

    Parameters
    ----------
    h2 : (nU, nB, nW, nR) |H|^2
    omega_e : (nU, nB, nW) encounter frequency (signed)
    omega : (nW,) wave frequency
    spectra : (nS, nW) wave spectra (one per sea state)

    Returns
    -------
    (len(orders), nU, nB, nS, nR)
    """
    if np.any(np.asarray(spectra) < 0):
        raise InputError("wave spectrum: negative spectral density")
    q = trapezoid_weights(omega)
    a = np.abs(omega_e)
    out = [np.einsum("ubwr,ubw,sw->ubsr", h2, a**n * q, spectra, optimize=True) for n in orders]
    return np.stack(out)


def spread_moments(h2: np.ndarray, omega_e: np.ndarray, beta_grid: np.ndarray, omega: np.ndarray,
                   spectra: np.ndarray, mean_directions: np.ndarray, offsets: np.ndarray,
                   weights: np.ndarray, orders=(0, 2, 4)) -> np.ndarray:
    """Short-crested moments: ``h2``, ``omega_e`` on the regular full-circle ``beta_grid`` (nG);
    returns (len(orders), nU, nM, nS, nR) for the mean directions (nM,). Directions between grid
    headings take |H|^2 and omega_e linearly interpolated (periodic)."""
    q = trapezoid_weights(omega)
    out = []
    for order in orders:
        f = h2 * (np.abs(omega_e) ** order * q)[..., None]            # (U, G, W, R)
        fw = np.einsum("ugwr,sw->ugsr", f, spectra, optimize=True)    # (U, G, S, R)
        out.append(direction_average(fw, beta_grid.size, mean_directions, offsets, weights))
    return np.stack(out)


def direction_average(f: np.ndarray, n_grid: int, mean_directions: np.ndarray, offsets: np.ndarray,
                      weights: np.ndarray) -> np.ndarray:
    """``sum_j w_j f(beta_m + theta_j)`` for ``f`` (nU, nG, ...) on the regular full-circle grid of
    ``n_grid`` headings from 0 (linear periodic interpolation between them); returns (nU, nM, ...)."""
    target = np.mod(mean_directions[:, None] + offsets[None, :], 2 * np.pi) / (2 * np.pi / n_grid)
    i0 = np.floor(target).astype(int) % n_grid
    i1 = (i0 + 1) % n_grid
    t = (target - np.floor(target)).reshape(target.shape + (1,) * (f.ndim - 2))[None]
    per_dir = f[:, i0] * (1 - t) + f[:, i1] * t                         # (U, M, J, ...)
    return np.einsum("umj...,j->um...", per_dir, weights)


def statistics_from_moments(m0, m2, m4) -> dict[str, np.ndarray]:
    """rms, significant amplitude, Tz, Tc and bandwidth from the moments (nan where m0 or m2 is 0)."""
    m0, m2, m4 = (np.asarray(m, dtype=float) for m in (m0, m2, m4))
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0, 2 * np.pi * np.sqrt(m0 / m2), np.nan)
        tc = np.where(m4 > 0, 2 * np.pi * np.sqrt(m2 / m4), np.nan)
        eps = np.sqrt(np.clip(1 - m2**2 / (m0 * m4), 0.0, 1.0))
    return {"rms": np.sqrt(m0), "significant_amplitude": 2 * np.sqrt(m0), "zero_crossing_period": tz,
            "crest_period": tc, "bandwidth": eps}


def most_probable_extreme(m0, m2, m4, duration: float) -> np.ndarray:
    """Ochi's (1973) most probable extreme amplitude in ``duration`` [s] with the bandwidth correction."""
    m0, m2, m4 = (np.asarray(m, dtype=float) for m in (m0, m2, m4))
    with np.errstate(divide="ignore", invalid="ignore"):
        eps2 = np.clip(1 - m2**2 / (m0 * m4), 0.0, 1.0)
        n_max = duration / (2 * np.pi) * np.sqrt(m4 / m2)
        r = np.sqrt(1 - eps2)
        n_eff = 2 * r / (1 + r) * n_max
        return np.where(n_eff > 1, np.sqrt(2 * m0 * np.log(np.maximum(n_eff, 1.0))), np.nan)


def expected_maximum(m0, m2, duration: float) -> np.ndarray:
    """Expected largest amplitude of a narrow-band Gaussian process in ``duration`` [s]."""
    m0, m2 = np.asarray(m0, dtype=float), np.asarray(m2, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        n = duration / (2 * np.pi) * np.sqrt(m2 / m0)
        ln = np.log(np.maximum(n, 1.0))
        return np.where(n > 1, np.sqrt(2 * m0 * ln) + EULER_GAMMA * np.sqrt(m0 / (2 * ln)), np.nan)


def transfer_moments(transfer: xr.DataArray, spectra: xr.DataArray, *, encounter_omega=None,
                     g: float = 9.81, orders=(0, 2, 4)) -> xr.Dataset:
    """Long-crested moments of any complex transfer function variable of a dataset.

    Parameters
    ----------
    transfer : DataArray with dims (forward_speed, wave_direction, omega, ...) -- RAOs, loads, ...
    spectra : DataArray (sea_state, omega) of wave spectra on the same omega (or interpolable)
    encounter_omega : DataArray (forward_speed, wave_direction, omega); default
        ``omega - omega^2/g U cos(beta)`` (deep water)

    Returns
    -------
    Dataset with ``m0``, ``m2``, ``m4`` (forward_speed, wave_direction, sea_state, ...).
    """
    t = transfer
    if "forward_speed" not in t.dims:
        t = t.expand_dims(forward_speed=np.atleast_1d(t["forward_speed"].values)
                          if "forward_speed" in t.coords else [0.0])
    if "wave_direction" not in t.dims:
        raise InputError("transfer function has no wave_direction dimension")
    rest = [d for d in t.dims if d not in ("forward_speed", "wave_direction", "omega")]
    t = t.transpose("forward_speed", "wave_direction", "omega", *rest)
    omega = np.asarray(t["omega"].values, dtype=float)
    if encounter_omega is None:
        u = np.asarray(t["forward_speed"].values, dtype=float)
        b = np.asarray(t["wave_direction"].values, dtype=float)
        we = omega[None, None] - (omega**2 / g)[None, None] * u[:, None, None] * np.cos(b)[None, :, None]
    else:
        we = np.asarray(encounter_omega.transpose("forward_speed", "wave_direction", "omega").values)
    s = spectra.transpose("sea_state", "omega")
    if not np.array_equal(np.asarray(s["omega"].values), omega):
        s = s.interp(omega=omega, kwargs={"fill_value": 0.0})
    h2 = np.abs(np.asarray(t.values)) ** 2
    shape = h2.shape
    h2 = h2.reshape(shape[:3] + (-1,))
    m = moments(h2, we, omega, np.asarray(s.values, dtype=float), orders)
    m = m.reshape(m.shape[:4] + shape[3:])
    dims = ("forward_speed", "wave_direction", "sea_state", *rest)
    coords = {d: t[d] for d in ("forward_speed", "wave_direction") if d in t.coords}
    coords.update({d: t[d] for d in rest if d in t.coords})
    coords.update({c: s[c] for c in s.coords if "sea_state" in s[c].dims})
    return xr.Dataset({f"m{n}": (dims, m[i]) for i, n in enumerate(orders)}, coords=coords)


#: what the non-finite values of the seakeeping results mean, by a part of the variable name (first match)
NONFINITE_MEANINGS = (
    ("limiting_hs", "inf: the criterion is not reached at any significant wave height"),
    ("limit", "inf: no limit is reached"),
    ("probability", "NaN: not applicable at this point (freeboard, immersion or draught not positive) "
                    "or the response is zero"),
    ("rate", "NaN: not applicable at this point or the response is zero"),
    ("per_hour", "NaN: not applicable at this point (freeboard, immersion or draught not positive)"),
    ("period", "NaN: undefined where the response variance (m0, m2 or m4) is zero"),
    ("bandwidth", "NaN: undefined where the response variance (m0, m2 or m4) is zero"),
    ("maximum", "NaN: undefined for a zero response or fewer than two cycles in the duration"),
    ("extreme", "NaN: undefined for a zero response or fewer than two cycles in the duration"),
)


def declare_nonfinite(ds):
    """``ds`` with the meaning of the non-finite values stated (attribute ``nonfinite_meaning``, see
    :data:`striptheory.validators.NONFINITE_MEANING`) on each seakeeping variable that holds them and
    whose name is a key of :data:`NONFINITE_MEANINGS` or starts or ends with one as a whole
    ``_``-separated part (``motion_zero_crossing_period`` and ``limiting_hs_all`` match,
    ``limiting_criterion`` does not match ``limit``); any other non-finite variable is left to the writers'
    NaN guard (an error). Applied by the dataset builders (:func:`seakeeping_statistics`,
    :func:`variable_statistics`, :func:`operability`), so their results can be written as they are."""
    from striptheory.validators import NONFINITE_MEANING

    out = ds.copy()
    for name in out.data_vars:
        vals = np.asarray(out[name].values)
        if not np.issubdtype(vals.dtype, np.number) or np.all(np.isfinite(vals)):
            continue
        for part, meaning in NONFINITE_MEANINGS:
            if name == part or name.startswith(part + "_") or name.endswith("_" + part):
                out[name].attrs[NONFINITE_MEANING] = meaning
                break
    return out
