"""The contract shared by every 2-D sectional method and by the strip integration.

A *section* here is the underwater part of one hull station in the hydrodynamic frame: y to port,
z up, z = 0 on the calm free surface. It is described by its port half-contour (the hull is
symmetric about y = 0) and every method returns a :class:`SectionHydrodynamics`.

Modes and reference point
    Index 0 = sway (y), 1 = heave (z), 2 = roll (about the x axis through the point y = 0, z = 0 on the
    waterline). Generalised normals point *out of the body into the fluid*:
    ``n_sway = n_y``, ``n_heave = n_z``, ``n_roll = y n_z - z n_y``.

Radiation potential
    ``potential[w, j, p]`` is the complex amplitude of the velocity potential on panel p for a unit
    velocity amplitude of mode j (``d phi_j / dn = n_j``), with the time factor ``exp(-i omega t)``
    (:mod:`striptheory.conventions`). The pressure is ``i omega rho phi``, and the sectional force in
    mode k is ``f_k = -i omega rho V_j integral(phi_j n_k dl)``, so that
    ``a_kj + i b_kj / omega = -rho integral(phi_j n_k dl)``.

Per unit length, the whole section (both sides).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from striptheory.errors import InputError

SECTION_MODES: tuple[str, ...] = ("sway", "heave", "roll")


@dataclass(frozen=True)
class SectionContour:
    """Port half of an underwater section contour, in the hydrodynamic frame.

    Parameters
    ----------
    y, z
        Points from the keel on the centre line (y = 0, z = -draught) up to the waterline
        (y = half-breadth, z = 0); y >= 0, z <= 0. A section may start above the keel line (y = 0,
        z > -draught of the ship) where the hull is cut away, but it starts on y = 0 and ends on z = 0.
    name
        Label used in error messages (for example ``"station 12"``).
    """

    y: np.ndarray
    z: np.ndarray
    name: str = "section"

    def __post_init__(self) -> None:
        y = np.asarray(self.y, dtype=float)
        z = np.asarray(self.z, dtype=float)
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "z", z)
        if y.ndim != 1 or y.shape != z.shape or y.size < 2:
            raise InputError(f"{self.name}: contour needs matching 1-D y and z with at least 2 points")
        if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
            raise InputError(f"{self.name}: contour contains NaN or infinite coordinates")
        tol = 1e-9 * max(1.0, float(np.max(np.abs(z))), float(np.max(np.abs(y))))
        if np.any(y < -tol):
            raise InputError(f"{self.name}: contour has negative half-breadth y (give the port half, y >= 0)")
        if np.any(z > tol):
            raise InputError(f"{self.name}: contour has points above the waterline z = 0")
        if abs(y[0]) > tol:
            raise InputError(f"{self.name}: contour must start on the centre line (y = 0), got y = {y[0]:g}")
        if abs(z[-1]) > tol:
            raise InputError(f"{self.name}: contour must end on the waterline (z = 0), got z = {z[-1]:g}")

    @property
    def half_breadth(self) -> float:
        """Half-breadth on the waterline [m]."""
        return float(self.y[-1])

    @property
    def draught(self) -> float:
        """Depth of the deepest point below the waterline [m]."""
        return float(-np.min(self.z))

    @cached_property
    def area(self) -> float:
        """Area of the whole (both sides) underwater section [m^2] (computed once: the contour is
        frozen, and the section solvers and the strip model ask for it several times)."""
        y = np.concatenate([self.y, [0.0]])
        z = np.concatenate([self.z, [0.0]])
        return float(abs(np.sum(y[:-1] * z[1:] - y[1:] * z[:-1])))


@dataclass(frozen=True)
class SectionHydrodynamics:
    """Added mass, damping and radiation potentials of one section on one frequency grid.

    Attributes
    ----------
    omega : (n_w,) radian frequencies [rad/s].
    added_mass, damping : (n_w, 3, 3) per unit length, modes (sway, heave, roll) about (y=0, z=0);
        ``[w, k, j]`` is the force in mode k due to motion in mode j.
    added_mass_inf : (3, 3) infinite-frequency added mass, from the omega -> inf boundary-value problem.
    panel_y, panel_z, panel_length : (n_p,) collocation points and lengths of the *full* contour
        (starboard and port), on which ``potential`` is given.
    panel_normal : (n_p, 3) generalised normals (n_sway, n_heave, n_roll), out of the body.
    potential : (n_w, 3, n_p) complex radiation potential per unit velocity (see module docstring).
    method : name of the method that produced it (``"frank"``, ``"lewis"``).
    rho, g : water density and gravity used.
    info : method-specific diagnostics (fallbacks taken, irregular-frequency treatment, ...).
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    added_mass_inf: np.ndarray
    panel_y: np.ndarray
    panel_z: np.ndarray
    panel_length: np.ndarray
    panel_normal: np.ndarray
    potential: np.ndarray
    method: str
    rho: float
    g: float
    info: dict = field(default_factory=dict)
