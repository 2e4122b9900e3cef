"""Piecewise-cubic interpolation in numpy: the not-a-knot spline and PCHIP (issue 19, start-up).

The small `rao` process needs three interpolants, all piecewise cubic Hermite: the not-a-knot cubic
spline of the section frequency grid (:mod:`striptheory.strip.section_grid`, as a matrix: the spline is
linear in the data), that of B11 / nu^2 in the Kramers-Kronig surge pair (:mod:`striptheory.strip.surge`:
values, first derivative, integral) and PCHIP along the length of the 3-D double-body mesh
(:mod:`striptheory.bem3d.mesh`). ``scipy.interpolate`` would give them, but importing it loads
``scipy.optimize``, ``sparse``, ``special``, ``fft`` and ``spatial`` with it (~0.2 s of a 1.5 s process
on a quiet core, docs/startup.md); the formulas are short, so they are written here and tested against
SciPy's ``CubicSpline`` and ``PchipInterpolator`` (tests/test_cubic.py).

Both are the cubic Hermite interpolant of the values ``y`` and slopes ``m`` at the nodes ``x``; on
``[x_k, x_k+1]``, with ``h = x_k+1 - x_k`` and ``u = (t - x_k) / h``::

    p(t) = y_k (1 - u)^2 (1 + 2u) + y_k+1 u^2 (3 - 2u) + h m_k u (1 - u)^2 - h m_k+1 u^2 (1 - u)

(outside ``[x_0, x_n-1]`` the end interval's cubic continues, as SciPy extrapolates). They differ in the
slopes:

* **not-a-knot spline** (de Boor, *A Practical Guide to Splines*, 1978, ch. IV): C2 at the interior nodes,
  ``h_k m_k-1 + 2 (h_k-1 + h_k) m_k + h_k-1 m_k+1 = 3 (h_k d_k-1 + h_k-1 d_k)`` with ``d_k`` the
  divided differences, and the third derivative continuous at ``x_1`` and ``x_n-2`` (the first two and
  the last two intervals one cubic); 3 nodes give the parabola through them, 2 the straight line. The
  slopes are linear in ``y``: :func:`not_a_knot_slope_matrix` solves the (n, n) system once for the
  identity (dense ``numpy.linalg.solve``: n is a few tens here).
* **PCHIP** (Fritsch and Butland 1984, the variant SciPy uses): at an interior node the weighted harmonic
  mean of the adjacent divided differences, 0 where they differ in sign or one is 0 (monotone data stay
  monotone); at the ends the non-centred three-point formula, limited to keep the sign of the end
  interval's divided difference and to 3 times it where the data turn.
"""

from __future__ import annotations

import numpy as np


def _checked_nodes(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 2 or not np.all(np.diff(x) > 0) or not np.all(np.isfinite(x)):
        raise ValueError("cubic interpolation needs >= 2 finite, strictly increasing nodes")
    return x


def not_a_knot_slope_matrix(x) -> np.ndarray:
    """(n, n) matrix ``S``: the not-a-knot spline through ``(x, y)`` has the slopes ``S @ y`` at ``x``
    (module docstring). ``x`` (n,) strictly increasing, n >= 2."""
    x = _checked_nodes(x)
    n = x.size
    h = np.diff(x)
    eye = np.eye(n)
    dd = (eye[1:] - eye[:-1]) / h[:, None]  # (n - 1, n): divided differences as rows acting on y
    if n == 2:
        return np.vstack([dd[0], dd[0]])
    if n == 3:  # the parabola through the three points
        span = x[2] - x[0]
        second = (dd[1] - dd[0]) / span  # its second divided difference
        return np.vstack([dd[0] - h[0] * second, dd[0] + h[0] * second, dd[1] + h[1] * second])
    a = np.zeros((n, n))
    b = np.empty((n, n))
    i = np.arange(1, n - 1)
    a[i, i - 1] = h[1:]
    a[i, i] = 2.0 * (h[:-1] + h[1:])
    a[i, i + 1] = h[:-1]
    b[1:-1] = 3.0 * (h[1:, None] * dd[:-1] + h[:-1, None] * dd[1:])
    # not-a-knot at x_1: third derivative continuous (de Boor's end row, scaled as SciPy's)
    d0 = x[2] - x[0]
    a[0, 0], a[0, 1] = h[1], d0
    b[0] = ((h[0] + 2.0 * d0) * h[1] * dd[0] + h[0] ** 2 * dd[1]) / d0
    d1 = x[-1] - x[-3]
    a[-1, -1], a[-1, -2] = h[-2], d1
    b[-1] = (h[-1] ** 2 * dd[-2] + (2.0 * d1 + h[-1]) * h[-2] * dd[-1]) / d1
    return np.linalg.solve(a, b)


def pchip_slopes(x, y) -> np.ndarray:
    """Slopes of the PCHIP interpolant through ``(x, y)`` (module docstring), ``y`` (n, ...) with the
    nodes along axis 0; the same shape as ``y``."""
    x = _checked_nodes(x)
    y = np.asarray(y, dtype=float)
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    d = np.diff(y, axis=0) / h
    if x.size == 2:
        return np.concatenate([d, d], axis=0)
    m = np.zeros_like(y)
    w1 = 2.0 * h[1:] + h[:-1]
    w2 = h[1:] + 2.0 * h[:-1]
    same = (np.sign(d[1:]) == np.sign(d[:-1])) & (d[1:] != 0) & (d[:-1] != 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        harmonic = 1.0 / ((w1 / d[:-1] + w2 / d[1:]) / (w1 + w2))
    m[1:-1] = np.where(same, harmonic, 0.0)
    m[0] = _pchip_end(h[0], h[1], d[0], d[1])
    m[-1] = _pchip_end(h[-1], h[-2], d[-1], d[-2])
    return m


def _pchip_end(h0, h1, d0, d1):
    """PCHIP's end slope: the three-point formula, limited (module docstring)."""
    m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
    m = np.where(np.sign(m) != np.sign(d0), 0.0, m)
    return np.where((np.sign(d0) != np.sign(d1)) & (np.abs(m) > 3.0 * np.abs(d0)), 3.0 * d0, m)


def _basis(u, h):
    """The four cubic Hermite basis functions at ``u`` on an interval of length ``h``, the weights of
    ``y_k, y_k+1, m_k, m_k+1`` in ``p(t)`` (module docstring)."""
    return ((1.0 - u) ** 2 * (1.0 + 2.0 * u), u**2 * (3.0 - 2.0 * u), h * u * (1.0 - u) ** 2,
            -h * u**2 * (1.0 - u))


def _intervals(x: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Interval index k of each ``t`` (the end intervals continued outside), its length and u."""
    k = np.clip(np.searchsorted(x, t, side="right") - 1, 0, x.size - 2)
    h = x[k + 1] - x[k]
    return k, h, (t - x[k]) / h


def hermite_matrix(x, at, slopes: np.ndarray) -> np.ndarray:
    """(at.size, n) matrix ``M``: ``M @ y`` is the cubic Hermite interpolant with the slopes
    ``slopes @ y`` ((n, n), e.g. :func:`not_a_knot_slope_matrix`) evaluated at ``at``."""
    x = _checked_nodes(x)
    t = np.asarray(at, dtype=float).ravel()
    k, h, u = _intervals(x, t)
    rows = np.arange(t.size)
    b0, b1, c0, c1 = _basis(u, h)
    out = c0[:, None] * slopes[k] + c1[:, None] * slopes[k + 1]
    out[rows, k] += b0
    out[rows, k + 1] += b1
    return out


def not_a_knot_matrix(x, at) -> np.ndarray:
    """(at.size, n) matrix ``M`` with ``M @ y`` the not-a-knot cubic spline through ``(x, y)`` at ``at``
    (any columns ``y``: the spline is linear in the data)."""
    return hermite_matrix(x, at, not_a_knot_slope_matrix(x))


class CubicHermite:
    """The cubic Hermite interpolant of values ``y`` and slopes ``m`` (1-D) at nodes ``x``: value and first
    derivative at any points (the end intervals continued outside) and its exact integral.

    Build it with :func:`not_a_knot_spline` or :func:`pchip`.
    """

    def __init__(self, x, y, m):
        self.x = _checked_nodes(x)
        self.y = np.asarray(y, dtype=float)
        self.m = np.asarray(m, dtype=float)

    def __call__(self, t, nu: int = 0) -> np.ndarray:
        """Value (``nu = 0``) or first derivative (``nu = 1``) at ``t``, the shape of ``t``."""
        t = np.asarray(t, dtype=float)
        k, h, u = _intervals(self.x, t.ravel())
        y0, y1, m0, m1 = self.y[k], self.y[k + 1], self.m[k], self.m[k + 1]
        if nu == 0:
            b0, b1, c0, c1 = _basis(u, h)
            v = y0 * b0 + y1 * b1 + m0 * c0 + m1 * c1
        elif nu == 1:
            v = (6.0 * u * (1.0 - u) * (y1 - y0) / h + m0 * (1.0 - u) * (1.0 - 3.0 * u)
                 + m1 * u * (3.0 * u - 2.0))
        else:
            raise ValueError("CubicHermite: nu must be 0 or 1")
        return v.reshape(t.shape)

    def integral(self) -> float:
        """Exact integral over ``[x_0, x_n-1]``: per interval
        ``h (y_k + y_k+1) / 2 + h^2 (m_k - m_k+1) / 12``."""
        h = np.diff(self.x)
        return float(np.sum(h * (self.y[:-1] + self.y[1:]) / 2.0 + h**2 * (self.m[:-1] - self.m[1:]) / 12.0))


def not_a_knot_spline(x, y) -> CubicHermite:
    """The not-a-knot cubic spline through ``(x, y)``, ``y`` (n,) (module docstring)."""
    y = np.asarray(y, dtype=float)
    return CubicHermite(x, y, not_a_knot_slope_matrix(x) @ y)


def pchip(x, y) -> CubicHermite:
    """The PCHIP interpolant through ``(x, y)``, ``y`` (n,) (module docstring)."""
    return CubicHermite(x, y, pchip_slopes(x, y))


def pchip_at(x, y, at) -> np.ndarray:
    """PCHIP through ``(x, y)`` (``y`` (n, ...), nodes along axis 0) evaluated at ``at`` (m,): (m, ...)."""
    x = _checked_nodes(x)
    y = np.asarray(y, dtype=float)
    m = pchip_slopes(x, y)
    k, h, u = _intervals(x, np.asarray(at, dtype=float).ravel())
    sh = (-1,) + (1,) * (y.ndim - 1)
    b0, b1, c0, c1 = _basis(u.reshape(sh), h.reshape(sh))
    return y[k] * b0 + y[k + 1] * b1 + m[k] * c0 + m[k + 1] * c1
