"""Irregular seas in the linear time domain (issue 12), the fast part of validation/timedomain_irregular.py:
Series 60, Fn 0, JONSWAP Hs 3 m Tp 9 s (the README's sea), bow seas 135 deg, 1 h, state space.

Reference: the variance of the realised components, ``sum a_k^2 |X(w_k)|^2 / 2``, with X the
frequency-domain solution of the dataset's own coefficients (a 6 x 6 solve per component, independent
of the time-domain code); the issue's criterion 3 % for the restored modes. Drift: the linear model has
no mean force, so the trend of surge, sway and yaw over the window must be that of the steady response
of the same components (written from the same frequency-domain solutions; a stationary record has a
small trend of its own): the run starts on its steady state (simulate's default start). The ramp start
left 1.4 std in surge and 1.0 in sway (docs/timedomain.md).
"""

import warnings

import numpy as np

from striptheory.timedomain import simulate as sim
from validation import timedomain_irregular as irr


def test_bow_sea_std_within_3_percent_of_the_realised_spectrum_and_no_runaway_drift():
    hull = irr.load_hull(irr.hull_path("series60_cb060"))
    ds, model, u = irr._dataset(hull, 0.0, [90.0, 135.0, 180.0])
    waves = irr._waves(ds, 135.0, None)
    beta = np.radians(135.0)
    b_visc = np.zeros((6, 6))
    b_visc[3, 3] = irr._dataset_roll_damping(ds, 1.3, beta, 0.0)
    var = np.zeros(6)
    rao = []
    for wk, ak in zip(waves.omega, waves.amplitude, strict=True):
        rao.append(irr.frequency_domain_response(model, float(wk), beta, b_visc))
        var += 0.5 * ak**2 * np.abs(rao[-1]) ** 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = sim.simulate(model, waves, 3600.0, 0.05, viscous_damping=b_visc)
    t = out.time.values
    late = t >= out.attrs["ramp_time"] + irr.settle_time(model, b_visc)
    x = out.motion.values[late]
    std = x.std(axis=0)
    for d in (2, 3, 4):
        assert abs(std[d] / np.sqrt(var[d]) - 1) < 0.03, (d, std[d] / np.sqrt(var[d]))
    assert out.attrs["start"] == "steady"
    ref = irr.steady_series(model, waves, np.array(rao), t[late])
    span = t[late][-1] - t[late][0]
    for d in (0, 1, 5):
        slope = np.polyfit(t[late] - t[late][0], x[:, d], 1)[0]
        slope_ref = np.polyfit(t[late] - t[late][0], ref[:, d], 1)[0]
        assert abs(slope - slope_ref) * span < 0.02 * std[d], (d, slope, slope_ref)


def test_steady_std_includes_the_beating_of_components_that_share_an_encounter_frequency():
    """The prediction of validation/timedomain_irregular.py: two components of one encounter frequency
    add coherently (std = |z1 X1 + z2 X2| / sqrt 2, not sqrt(|z1 X1|^2 + |z2 X2|^2) / sqrt 2); two far
    apart in frequency add in variance (analytic)."""
    from striptheory.seastate import WaveComponents

    class Still:  # zero speed: the encounter frequency is the wave frequency
        @staticmethod
        def encounter_frequency(omega, direction):
            return np.asarray(omega, dtype=float)

    t = np.arange(0.0, 2000.0, 0.05)
    rao = np.array([[0, 0, 1.0, 0, 0, 0], [0, 0, 1j, 0, 0, 0]], dtype=complex)
    same = WaveComponents(np.array([0.8, 0.8]), np.array([1.0, 2.0]), np.array([0.0, 0.3]),
                          np.array([np.pi, 0.5 * np.pi]))
    zx = same.complex_amplitude * rao[:, 2]
    assert abs(irr.steady_std(Still, same, rao, t)[2] - abs(zx.sum()) / np.sqrt(2)) < 1e-3
    apart = WaveComponents(np.array([0.8, 1.3]), np.array([1.0, 2.0]), np.array([0.0, 0.3]),
                           np.array([np.pi, np.pi]))
    assert abs(irr.steady_std(Still, apart, rao, t)[2] - np.sqrt((1.0 + 4.0) / 2)) < 2e-3
