"""The strip model: sections along the ship with their 2-D hydrodynamics on one frequency grid.

:class:`StripModel` gathers, as plain arrays, everything the strip integration needs:

* station positions ``x`` [m from AP] and trapezoidal integration weights,
* sectional geometry (waterline breadth, area, centroid) for the hydrostatics,
* the complex sectional coefficient ``h = a + i b / omega`` (n_w, n_s, 3, 3) on the 2-D grid,
  sectional modes (sway, heave, roll about the waterline point), see :mod:`striptheory.sections.base`,
* the radiation potentials per unit velocity on the panels, zero-padded to a common panel count.

Frequencies outside the grid are clamped to its ends; between grid points everything is linearly
interpolated (coefficients *and* potentials), so any number of speeds and headings reuse one 2-D solve.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from striptheory.errors import InputError
from striptheory.sections.base import SectionContour, SectionHydrodynamics


def trapezoid_weights(x: np.ndarray) -> np.ndarray:
    """Weights w such that ``sum(w * f) = trapz(f, x)``."""
    x = np.asarray(x, dtype=float)
    w = np.zeros_like(x)
    if x.size < 2:
        return w
    dx = np.diff(x)
    w[:-1] += 0.5 * dx
    w[1:] += 0.5 * dx
    return w


def contour_centroid_z(contour: SectionContour) -> float:
    """Vertical centroid [m, z from the waterline] of the whole underwater section."""
    y = np.concatenate([contour.y, [0.0]])
    z = np.concatenate([contour.z, [0.0]])
    cross = y[:-1] * z[1:] - y[1:] * z[:-1]
    area2 = np.sum(cross)
    if abs(area2) < 1e-300:
        return 0.0
    return float(np.sum((z[:-1] + z[1:]) * cross) / (3.0 * area2))


@dataclass(frozen=True)
class StripModel:
    """Sections and their 2-D hydrodynamics as arrays (see module docstring).

    Attributes
    ----------
    x : (n_s,) station positions [m from AP], increasing.
    weights : (n_s,) trapezoidal weights in x.
    breadth, area, centroid_z : (n_s,) waterline breadth [m], area [m^2], centroid z [m] (<= 0).
    omega : (n_w,) 2-D frequency grid [rad/s], increasing, > 0.
    h : (n_w, n_s, 3, 3) complex ``a + i b / omega`` per unit length.
    a_inf : (n_s, 3, 3) infinite-frequency added mass per unit length.
    potential : (n_w, n_s, 3, n_p) complex radiation potentials per unit velocity (zero-padded).
    panel_y, panel_z, panel_length : (n_s, n_p) (padding has length 0).
    panel_normal : (n_s, n_p, 3) generalised normals (sway, heave, roll), out of the body.
    transom : if True the aftmost section is a transom (its values enter the STF end terms).
    rho, g : fluid density [kg/m^3] and gravity [m/s^2].
    method : name of the 2-D method.
    """

    x: np.ndarray
    weights: np.ndarray
    breadth: np.ndarray
    area: np.ndarray
    centroid_z: np.ndarray
    omega: np.ndarray
    h: np.ndarray
    a_inf: np.ndarray
    potential: np.ndarray
    panel_y: np.ndarray
    panel_z: np.ndarray
    panel_length: np.ndarray
    panel_normal: np.ndarray
    transom: bool
    rho: float
    g: float
    method: str

    @property
    def n_sections(self) -> int:
        return int(self.x.size)

    @classmethod
    def from_sections(cls, x, contours: list[SectionContour], hydro: list[SectionHydrodynamics], *,
                      transom: bool = False) -> StripModel:
        """Assemble from station positions, contours and one SectionHydrodynamics per station.

        All sections must share the same frequency grid, rho and g.
        """
        x = np.asarray(x, dtype=float)
        if x.ndim != 1 or x.size < 2 or len(contours) != x.size or len(hydro) != x.size:
            raise InputError("strip model: need at least 2 stations with one contour and one solution each")
        order = np.argsort(x)
        if np.any(np.diff(x[order]) <= 0):
            raise InputError("strip model: station positions must be distinct")
        x = x[order]
        contours = [contours[i] for i in order]
        hydro = [hydro[i] for i in order]
        omega = np.asarray(hydro[0].omega, dtype=float)
        for hs in hydro:
            if hs.omega.shape != omega.shape or not (hs.omega is omega or np.array_equal(hs.omega, omega)
                                                     or np.allclose(hs.omega, omega)):
                raise InputError("strip model: all sections must be solved on the same frequency grid")
        if np.any(np.diff(omega) <= 0) or omega[0] <= 0:
            raise InputError("strip model: the 2-D frequency grid must be positive and increasing")
        n_s, n_w = x.size, omega.size
        n_p = max(hs.panel_y.size for hs in hydro)
        # (the same elementwise operations as section by section, on the stacked arrays)
        h = (np.stack([hs.added_mass for hs in hydro], axis=1)
             + 1j * np.stack([hs.damping for hs in hydro], axis=1) / omega[:, None, None, None])
        potential = np.zeros((n_w, n_s, 3, n_p), dtype=complex)
        py = np.zeros((n_s, n_p))
        pz = np.zeros((n_s, n_p))
        pl = np.zeros((n_s, n_p))
        pn = np.zeros((n_s, n_p, 3))
        a_inf = np.array([hs.added_mass_inf for hs in hydro], dtype=float).reshape(n_s, 3, 3)
        for i, hs in enumerate(hydro):
            m = hs.panel_y.size
            potential[:, i, :, :m] = hs.potential
            py[i, :m], pz[i, :m], pl[i, :m] = hs.panel_y, hs.panel_z, hs.panel_length
            pn[i, :m] = hs.panel_normal
        return cls(
            x=x, weights=trapezoid_weights(x),
            breadth=np.array([2.0 * c.half_breadth for c in contours]),
            area=np.array([c.area for c in contours]),
            centroid_z=np.array([contour_centroid_z(c) for c in contours]),
            omega=omega, h=h, a_inf=a_inf, potential=potential, panel_y=py, panel_z=pz,
            panel_length=pl, panel_normal=pn, transom=bool(transom),
            rho=float(hydro[0].rho), g=float(hydro[0].g), method=str(hydro[0].method),
        )

    def interpolation(self, omega_abs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower grid index i and weight t for linear interpolation at ``omega_abs`` (clamped)."""
        w = np.clip(np.asarray(omega_abs, dtype=float), self.omega[0], self.omega[-1])
        if self.omega.size == 1:
            return np.zeros(w.shape, dtype=int), np.zeros(w.shape)
        i = np.clip(np.searchsorted(self.omega, w, side="right") - 1, 0, self.omega.size - 2)
        t = (w - self.omega[i]) / (self.omega[i + 1] - self.omega[i])
        return i, t

    def interpolate(self, values: np.ndarray, omega_signed: np.ndarray) -> np.ndarray:
        """Interpolate an array with leading grid axis at signed frequencies.

        Negative frequencies use the conjugate-symmetric continuation ``v(-w) = conj(v(w))``.
        """
        omega_signed = np.asarray(omega_signed, dtype=float)
        i, t = self.interpolation(np.abs(omega_signed))
        shape = (-1,) + (1,) * (values.ndim - 1)
        i1 = np.minimum(i + 1, self.omega.size - 1)
        out = values[i] * (1.0 - t).reshape(shape) + values[i1] * t.reshape(shape)
        if np.iscomplexobj(out):
            neg = (omega_signed < 0).reshape(shape)
            out = np.where(neg, np.conj(out), out)
        return out
