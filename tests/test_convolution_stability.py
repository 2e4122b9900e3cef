"""The stability check of the convolution model itself (argument principle on det Z(s) with the sampled
kernel, stability.convolution_unstable_count), issue 12.

Reference: the analytic rational kernels of timedomain_analytic (``c s / ((s + a)^2 + b^2)``), realised
exactly as a state space in this test, whose closed-loop eigenvalues (numpy) count the unstable roots
independently; cases made unstable on purpose (negative damping, negative restoring).
"""

import numpy as np
import pytest
import timedomain_analytic as ana

from striptheory.timedomain.stability import STABILITY_TOLERANCE, convolution_unstable_count


def _exact_statespace():
    blocks = []
    for (i, j), terms in ana.KERNELS.items():
        for c, a, b in terms:
            blocks.append((i, j, np.array([[0.0, 1.0], [-(a * a + b * b), -2 * a]]), np.array([0.0, 1.0]),
                           np.array([0.0, c])))
    n = 2 * len(blocks)
    big_a, big_b, big_c = np.zeros((n, n)), np.zeros((n, 6)), np.zeros((6, n))
    for k, (i, j, a, b, c) in enumerate(blocks):
        sl = slice(2 * k, 2 * k + 2)
        big_a[sl, sl], big_b[sl, j], big_c[i, sl] = a, b, c
    return big_a, big_b, big_c


def _eigen_count(stiffness, damping, sigma0):
    return ana.unstable_eigenvalue_count(ana.INERTIA + ana.A_INF, stiffness, damping, _exact_statespace(),
                                         sigma0)


@pytest.mark.parametrize("case", ["nominal", "negative heave damping", "negative GM", "negative yaw damping"])
def test_convolution_root_count_matches_the_exact_state_space(case):
    stiffness = ana.STIFF.copy()
    damping = np.zeros((6, 6))
    if case == "negative heave damping":
        damping[2, 2] = -4.0e6  # beyond the radiation damping near the heave resonance
    elif case == "negative GM":
        stiffness[3, 3] = -stiffness[3, 3]
    elif case == "negative yaw damping":
        damping[5, 5] = -2.0e8
    h = 0.025
    kernel = ana.kernel_time(np.arange(int(60.0 / h) + 1) * h)
    count, residual = convolution_unstable_count(ana.INERTIA, ana.A_INF, stiffness, damping, kernel, h)
    assert residual < 1e-3
    lam = np.abs(np.linalg.eigvals(np.linalg.solve(ana.INERTIA + ana.A_INF, stiffness)))
    sigma0 = STABILITY_TOLERANCE * max(50.0, 50.0 * np.sqrt(lam.max()))
    expected = _eigen_count(stiffness, damping, sigma0)
    assert count == expected
    assert (expected == 0) == (case == "nominal")
