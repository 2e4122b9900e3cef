"""Analytic 6-DOF test systems for the time-domain tests (not a test module).

Radiation kernels are sums of ``c exp(-a t) (cos(b t) - (a/b) sin(b t))`` whose Laplace transform is
``c s / ((s + a)^2 + b^2)``: ``B(w) = Re K(iw)``, ``A(w) = A_inf + Im K(iw) / w`` in closed form,
and ``Re K(iw) = 2 a c w^2 / |...|^2 >= 0`` (passive). The heave-pitch coupling uses the heave kernel
shape times a factor below the geometric mean of the diagonal factors, so K(iw) is positive
semi-definite. Numbers are of the order of a 100 m ship.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]

#: (dof_i, dof_j) -> list of (c, a, b)
KERNELS = {
    (2, 2): [(6.0e5, 0.6, 1.1), (2.0e5, 1.5, 2.5)],
    (4, 4): [(2.5e8, 0.6, 1.1), (8.0e7, 1.5, 2.5)],
    (2, 4): [(-2.0e6, 0.6, 1.1)],
    (4, 2): [(-2.0e6, 0.6, 1.1)],
    (3, 3): [(1.5e6, 0.8, 1.3)],
    (0, 0): [(3.0e4, 0.7, 1.0)],
    (1, 1): [(3.0e5, 0.7, 1.2)],
    (5, 5): [(3.0e8, 0.7, 1.2)],
    (1, 3): [(1.0e5, 0.7, 1.2)],
    (3, 1): [(1.0e5, 0.7, 1.2)],
}


def kernel_time(t):
    t = np.asarray(t, dtype=float)
    k = np.zeros((len(t), 6, 6))
    for (i, j), terms in KERNELS.items():
        for c, a, b in terms:
            k[:, i, j] += c * np.exp(-a * t) * (np.cos(b * t) - (a / b) * np.sin(b * t))
    return k


def kernel_laplace(s):
    s = np.asarray(s, dtype=complex)
    k = np.zeros((len(s), 6, 6), dtype=complex)
    for (i, j), terms in KERNELS.items():
        for c, a, b in terms:
            k[:, i, j] += c * s / ((s + a) ** 2 + b**2)
    return k


MASS = 8.0e6  # kg
INERTIA = np.diag([MASS, MASS, MASS, MASS * 6.0**2, MASS * 25.0**2, MASS * 25.0**2])
A_INF = np.diag([0.05 * MASS, 0.4 * MASS, 0.9 * MASS, 0.15 * MASS * 36, 0.8 * MASS * 625, 0.4 * MASS * 625])
A_INF[2, 4] = A_INF[4, 2] = -0.02 * MASS * 25
STIFF = np.zeros((6, 6))
STIFF[2, 2] = 1025 * 9.81 * 1500.0
STIFF[3, 3] = MASS * 9.81 * 1.2
STIFF[4, 4] = 1025 * 9.81 * 1500.0 * 25.0**2 * 0.8
STIFF[2, 4] = STIFF[4, 2] = -1025 * 9.81 * 1500.0 * 2.0


def coefficients(omega):
    """A(w), B(w) as (n, influenced, radiating) arrays."""
    w = np.asarray(omega, dtype=float)
    kj = kernel_laplace(1j * w)
    return A_INF[None] + kj.imag / w[:, None, None], kj.real


def excitation(omega, beta):
    """A smooth, analytic excitation per unit amplitude, (n_beta, n_omega, 6) complex."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    b = np.atleast_1d(np.asarray(beta, dtype=float))
    k = w**2 / 9.81
    out = np.zeros((len(b), len(w), 6), dtype=complex)
    for ib, bb in enumerate(b):
        att = np.exp(-k * 4.0)
        phase = np.exp(1j * (0.3 + 0.2 * w))
        out[ib, :, 0] = 3e5 * w * att * np.cos(bb) * phase
        out[ib, :, 1] = 8e5 * att * np.sin(bb) * phase
        out[ib, :, 2] = STIFF[2, 2] * att * np.sinc(k * 100 * np.cos(bb) / (2 * np.pi)) * phase
        out[ib, :, 3] = 2e6 * w * att * np.sin(bb) * np.exp(1j * 0.5)
        out[ib, :, 4] = 1j * STIFF[2, 2] * 30.0 * k * att * np.cos(bb) * np.exp(-((k * 100 - 3) ** 2) / 8)
        out[ib, :, 5] = 1e7 * w * att * np.sin(2 * bb) * phase
    return out


def rao_dataset(omega, beta, forward_speed=0.0, g=9.81):
    """A dataset per docs/dataset.md (one speed) built from the analytic system."""
    w = np.asarray(omega, dtype=float)
    b = np.asarray(beta, dtype=float)
    k = w**2 / g
    we = w[None, :] - k[None, :] * forward_speed * np.cos(b)[:, None]  # (beta, omega)
    a = np.zeros((1, len(b), len(w), 6, 6))
    bb = np.zeros_like(a)
    for ib in range(len(b)):
        ai, bi = coefficients(np.abs(we[ib]))
        a[0, ib], bb[0, ib] = ai, bi
    fex = excitation(w, b)[None]
    # solve [-we^2 (M + A) - i we B + C] X = F
    rao = np.zeros_like(fex)
    for ib in range(len(b)):
        for iw in range(len(w)):
            e = we[ib, iw]
            h = -(e**2) * (INERTIA + a[0, ib, iw]) - 1j * e * bb[0, ib, iw] + STIFF
            rao[0, ib, iw] = np.linalg.solve(h, fex[0, ib, iw])
    dims5 = ("forward_speed", "wave_direction", "omega", "influenced_dof", "radiating_dof")
    ds = xr.Dataset(
        {
            "added_mass": (dims5, a),
            "radiation_damping": (dims5, bb),
            "excitation_force": (("forward_speed", "wave_direction", "omega", "influenced_dof"), fex),
            "RAO": (("forward_speed", "wave_direction", "omega", "influenced_dof"), rao),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), STIFF),
            "inertia_matrix": (("influenced_dof", "radiating_dof"), INERTIA),
            "added_mass_inf": (("influenced_dof", "radiating_dof"), A_INF),
        },
        coords={
            "forward_speed": [float(forward_speed)], "wave_direction": b, "omega": w,
            "influenced_dof": DOFS, "radiating_dof": DOFS,
            "period": ("omega", 2 * np.pi / w), "wavenumber": ("omega", k),
            "encounter_omega": (("forward_speed", "wave_direction", "omega"), we[None]),
            "rho": 1025.0, "g": g, "water_depth": np.inf,
        },
        attrs={"reference_point": "0 0 0"},
    )
    return ds.transpose("forward_speed", "wave_direction", "omega", "radiating_dof", "influenced_dof")


def radiation_dataset(omega_e):
    w = np.asarray(omega_e, dtype=float)
    a, b = coefficients(w)
    dims = ("omega", "influenced_dof", "radiating_dof")
    return xr.Dataset(
        {"added_mass": (dims, a), "radiation_damping": (dims, b),
         "added_mass_inf": (dims[1:], A_INF), "hydrostatic_stiffness": (dims[1:], STIFF),
         "inertia_matrix": (dims[1:], INERTIA)},
        coords={"omega": w, "influenced_dof": DOFS, "radiating_dof": DOFS, "rho": 1025.0, "g": 9.81},
        attrs={"forward_speed": 0.0},
    ).transpose("omega", "radiating_dof", "influenced_dof")


def unstable_eigenvalue_count(mass, stiffness, damping, memory, threshold):
    """Eigenvalues with real part above ``threshold`` of the linear Cummins system assembled as one
    state matrix (positions, velocities, memory states ``memory = (A, B, C)`` driven by the velocity,
    force ``-C z``): the second method the convolution root counts are checked against."""
    a, b, c = memory
    nz = a.shape[0]
    minv = np.linalg.inv(mass)
    big = np.zeros((12 + nz, 12 + nz))
    big[:6, 6:12] = np.eye(6)
    big[6:12, :6] = -minv @ stiffness
    big[6:12, 6:12] = -minv @ damping
    big[6:12, 12:] = -minv @ c
    big[12:, 6:12] = b
    big[12:, 12:] = a
    return int(np.sum(np.linalg.eigvals(big).real > threshold))
