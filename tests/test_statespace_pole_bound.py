"""The state-space fit's pole bound (statespace.POLE_MIN_DAMPING, POLE_MAX_FACTOR), Series 60 at Fn 0.3.

Reference (physical): with a passive zero-speed memory and the slender-body speed restoring
``C55 - U^2 A33_inf > 0`` the vertical plane of the STF system is stable; the only unstable mode of the
bare strip-theory hull at speed is the directional (Munk) mode of the horizontal plane, sway and yaw
(docs/timedomain.md, "Forward speed"). The radiation data reach 0.75 x below the wave grid, as in the
acceptance case. Without the bound the 0.2 % fit put an almost undamped pole (damping ratio 6e-4) at
0.344 rad/s, below the data, into the heave entry, and the speed memory turned it into a growing
heave-pitch mode (checked below, so that the test can fail).
"""

import warnings

import numpy as np
import pytest

from striptheory import api
from striptheory.hull import load_hull
from striptheory.timedomain import statespace as ss
from striptheory.timedomain.forward_speed import (
    speed_memory_statespace,
    speed_operator,
    zero_speed_coefficients,
)
from striptheory.timedomain.simulate import SPEED_MEMORY_CUTOFF, CumminsModel, _combined_memory
from striptheory.timedomain.stability import cummins_state_matrix, unstable_modes

TOL = 0.002


@pytest.fixture(scope="module")
def s60_fn03():
    hull = load_hull("hulls/series60_cb060")
    u = 0.3 * np.sqrt(9.81 * hull.lpp)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = api.compute_rao(hull, wave_direction=np.radians([180.0]), forward_speed=u)
        w = np.sort(ds["omega"].values)
        grid = np.concatenate([np.linspace(0.75 * w[0], w[0], 3)[:-1], w])
        rad = api.radiation_dataset(hull, omega=grid, forward_speed=u)
    return CumminsModel.from_dataset(ds, radiation=rad)


def _vertical_share_of_unstable_modes(model):
    """Largest heave + pitch share of the kinetic energy over the STF system's unstable modes, and the
    fit."""
    u, p = model.forward_speed, speed_operator()
    w = model.radiation_omega
    a0, b0, asym = zero_speed_coefficients(w, model.radiation_added_mass, model.radiation_damping, u)
    assert asym < 1e-2
    a_inf = model.added_mass_inf
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = ss.fit_radiation_statespace(w, a0, b0, a_inf, None, tol=TOL)
    memory = _combined_memory(fit, speed_memory_statespace(fit, u, leak=SPEED_MEMORY_CUTOFF * w.min()),
                              "statespace")
    big = cummins_state_matrix(model.inertia, a_inf, model.stiffness - u**2 * p.T @ a_inf @ p,
                               u * (a_inf @ p - p.T @ a_inf), memory)
    bad = unstable_modes(big, model.inertia + a_inf)
    return max((s.get("Heave", 0.0) + s.get("Pitch", 0.0) for _, s in bad), default=0.0), bad, fit


def test_tight_fit_leaves_only_the_munk_mode_unstable(s60_fn03):
    share, bad, fit = _vertical_share_of_unstable_modes(s60_fn03)
    assert bad, "the bare hull at speed has its directional (Munk) mode"
    assert share < 0.05, bad
    w_low = s60_fn03.radiation_omega.min()
    for pair in fit.pairs:
        lam = pair.poles
        assert not np.any((np.abs(lam.imag) < w_low) & (-lam.real < ss.POLE_MIN_DAMPING * np.abs(lam)))


def test_without_the_pole_bound_the_tight_fit_makes_heave_pitch_grow(s60_fn03, monkeypatch):
    monkeypatch.setattr(ss, "POLE_MIN_DAMPING", 0.0)
    share, bad, _ = _vertical_share_of_unstable_modes(s60_fn03)
    assert share > 0.5, bad
