"""striptheory.cubic: the numpy not-a-knot spline and PCHIP of the rao path (issue 19, start-up).

References: SciPy's ``CubicSpline`` (not-a-knot) and ``PchipInterpolator`` (an independent
implementation: banded solve and piecewise-polynomial evaluation), on random nodes; the exactness of a
not-a-knot spline for cubics (de Boor 1978, ch. IV) and of the Hermite integral formula.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline, PchipInterpolator

from striptheory.cubic import not_a_knot_matrix, not_a_knot_spline, pchip, pchip_at, pchip_slopes


def _nodes(rng, n):
    return np.cumsum(rng.uniform(0.3, 1.7, n)) - 2.0  # random, spacings within a factor 6


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 11, 21, 41, 81])
def test_not_a_knot_matrix_is_scipys_cubicspline_of_the_identity(n):
    rng = np.random.default_rng(n)
    x = _nodes(rng, n)
    at = np.concatenate([x, rng.uniform(x[0], x[-1], 60), [x[0] - 0.3, x[-1] + 0.3]])  # nodes, inside, out
    ref = CubicSpline(x, np.eye(n), axis=0)(at)
    assert np.max(np.abs(not_a_knot_matrix(x, at) - ref)) < 1e-12


@pytest.mark.parametrize("n", [2, 3, 4, 7, 33])
def test_not_a_knot_spline_values_derivative_and_integral_are_scipys(n):
    rng = np.random.default_rng(100 + n)
    x = _nodes(rng, n)
    y = rng.normal(size=n)
    at = np.concatenate([x, rng.uniform(x[0], x[-1], 50), [x[0] - 0.5]])
    ours, ref = not_a_knot_spline(x, y), CubicSpline(x, y)
    assert np.max(np.abs(ours(at) - ref(at))) < 1e-12
    assert np.max(np.abs(ours(at, 1) - ref(at, 1))) < 1e-12
    assert ours.integral() == pytest.approx(float(ref.integrate(x[0], x[-1])), abs=1e-12)


def test_not_a_knot_spline_reproduces_a_cubic():
    rng = np.random.default_rng(7)
    x = _nodes(rng, 9)

    def p(t):
        return 0.3 - 1.2 * t + 0.7 * t**2 - 0.25 * t**3

    s = not_a_knot_spline(x, p(x))
    t = np.linspace(x[0], x[-1], 101)
    assert np.max(np.abs(s(t) - p(t))) < 1e-12
    assert np.max(np.abs(s(t, 1) - (-1.2 + 1.4 * t - 0.75 * t**2))) < 1e-11
    a, b = x[0], x[-1]
    exact = 0.3 * (b - a) - 0.6 * (b**2 - a**2) + 0.7 / 3 * (b**3 - a**3) - 0.0625 * (b**4 - a**4)
    assert s.integral() == pytest.approx(exact, rel=1e-13)


@pytest.mark.parametrize("n", [2, 3, 4, 9, 25])
def test_pchip_is_scipys(n):
    rng = np.random.default_rng(200 + n)
    x = _nodes(rng, n)
    y = rng.normal(size=(n, 5))
    y[:, 1] = np.cumsum(np.abs(y[:, 1]))  # monotone
    y[:, 2] = 0.0                         # flat
    y[: n // 2, 3] = 1.0                  # flat part, then a turn
    at = np.concatenate([x, rng.uniform(x[0], x[-1], 50)])
    ref = PchipInterpolator(x, y, axis=0)
    assert np.max(np.abs(pchip_at(x, y, at) - ref(at))) < 1e-12
    assert np.max(np.abs(pchip_slopes(x, y) - ref(x, 1))) < 1e-12
    one = pchip(x, y[:, 0])
    assert np.max(np.abs(one(at) - ref(at)[:, 0])) < 1e-12
    assert np.max(np.abs(one(at, 1) - ref(at, 1)[:, 0])) < 1e-12


def test_bad_nodes_are_refused():
    with pytest.raises(ValueError, match="strictly increasing"):
        not_a_knot_matrix([0.0, 1.0, 1.0], [0.5])
    with pytest.raises(ValueError, match="strictly increasing"):
        pchip_at([0.0], [1.0], [0.0])
