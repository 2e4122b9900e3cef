"""The 2-D finite-depth free-surface Green function (striptheory/sections/green_finite_depth.py) against
two representations written here: John's eigenfunction series (own root finder, many terms) and a
direct scipy quadrature of the Wehausen-Laitone integral; its symmetry, boundary conditions and the
deep-water limit (the deep-water closed form of striptheory.sections.green)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from striptheory.sections.green_finite_depth import deep_green, green_finite_depth, wave_numbers

G = 9.81


def john_reference(y, z, eta, zeta, nu, h, n_terms=3000):
    """John's series, written independently: k tanh kh = nu, k_n tan(k_n h) = -nu (brentq)."""
    k = brentq(lambda t: t * math.tanh(t * h) - nu, 1e-12, nu + 1.0 / h + 10.0)
    x = abs(y - eta)
    n0 = 0.5 * h * (1.0 + math.sinh(2 * k * h) / (2 * k * h))
    g = -1j * math.pi / (k * n0) * math.cosh(k * (z + h)) * math.cosh(k * (zeta + h)) * np.exp(1j * k * x)
    for n in range(1, n_terms + 1):
        kn = brentq(lambda t: t * math.sin(t * h) + nu * math.cos(t * h), (n - 0.5) * math.pi / h + 1e-13,
                    n * math.pi / h)
        nn = 0.5 * h * (1.0 + math.sin(2 * kn * h) / (2 * kn * h))
        term = math.pi / (kn * nn) * math.cos(kn * (z + h)) * math.cos(kn * (zeta + h)) * math.exp(-kn * x)
        g -= term
        if abs(term) < 1e-17:
            break
    return g


def wehausen_laitone(y, z, eta, zeta, nu, h):
    """G_h = ln(r1/h) + ln(r_b/h) + PV int [A cosh mu(z+h) cos mu x - 2 exp(-mu h)/mu] dmu + i pi Res,
    A = -2 exp(-mu h)(mu + nu) cosh mu(zeta+h) / (mu (mu sinh mu h - nu cosh mu h)), by scipy.quad
    (the pole term at k subtracted); written with cosh/sinh directly (moderate k h only)."""
    k = brentq(lambda t: t * math.tanh(t * h) - nu, 1e-12, nu + 1.0 / h + 10.0)
    x = y - eta

    def f(mu):
        mu = max(mu, 1e-9)  # finite at 0 (the 1/mu terms cancel); QUADPACK may sample the end point
        den = mu * math.sinh(mu * h) - nu * math.cosh(mu * h)
        a = -2 * math.exp(-mu * h) * (mu + nu) * math.cosh(mu * (zeta + h)) / (mu * den)
        return a * math.cosh(mu * (z + h)) * math.cos(mu * x) - 2 * math.exp(-mu * h) / mu

    dden = math.sinh(k * h) + k * h * math.cosh(k * h) - nu * h * math.sinh(k * h)

    res = (-2 * math.exp(-k * h) * (k + nu) * math.cosh(k * (zeta + h)) * math.cosh(k * (z + h))
           / (k * dden) * math.cos(k * x))
    # PV on [0, 2k]: the pole term res / (mu - k) subtracted (its PV integral over [0, 2k] is 0)
    pv = quad(lambda mu: f(mu) - res / (mu - k), 0.0, 2 * k, points=[k], epsabs=1e-13, epsrel=1e-12,
              limit=400)[0]
    tail = quad(f, 2 * k, 700.0 / h, epsabs=1e-13, epsrel=1e-12, limit=2000)[0]  # cosh overflows beyond
    r1 = math.hypot(x, z - zeta)
    rb = math.hypot(x, z + 2 * h + zeta)
    return math.log(r1 / h) + math.log(rb / h) + pv + tail + 1j * math.pi * res


POINTS = [(0.3, -0.5, 0.1, -0.8), (0.0, -0.1, 0.05, -0.02), (0.2, -0.99, -0.1, -0.95),
          (0.05, -0.4, 0.0, -0.6)]


@pytest.mark.parametrize("h, omega", [(1.5, 2.0), (3.0, 1.0), (2.0, 0.5), (1.2, 6.0), (10.0, 3.0)])
def test_against_john_series(h, omega):
    """|x| < h/2 (the package's integral branch) and |x| > h/2 (its series branch)."""
    nu, k, kn = wave_numbers(omega, h, G)
    pts = POINTS + [(0.45 * h, -1.0, 0.0, -0.2), (0.8 * h, -0.3, 0.0, -0.9)]
    for p in pts:
        ours = green_finite_depth(*p, nu, h, k, kn)[0]
        ref = john_reference(*p, nu, h)
        assert abs(ours - ref) < 1e-9 * max(1.0, abs(ref)), (p, ours, ref)


@pytest.mark.parametrize("h, omega", [(1.5, 2.0), (3.0, 1.0), (2.0, 3.0)])
def test_against_direct_quadrature_of_the_integral(h, omega):
    nu, k, kn = wave_numbers(omega, h, G)
    for p in POINTS[:3] + [(0.0, -0.4, 0.0, -0.6)]:  # x = 0 too (John's series is slow there)
        ours = green_finite_depth(*p, nu, h, k, kn)[0]
        ref = wehausen_laitone(*p, nu, h)
        assert abs(ours - ref) < 1e-6, (p, ours, ref)  # quad of the oscillating tail: ~3e-7


def test_symmetry_and_boundary_conditions():
    h, omega = 1.5, 2.5
    nu, k, kn = wave_numbers(omega, h, G)
    rng = np.random.default_rng(1)
    for _ in range(20):  # G(P; Q) = G(Q; P), both branches
        y, eta = rng.uniform(-1.5, 1.5, 2)
        z, zeta = rng.uniform(-1.4, -0.05, 2)
        a = green_finite_depth(y, z, eta, zeta, nu, h, k, kn)[0]
        b = green_finite_depth(eta, zeta, y, z, nu, h, k, kn)[0]
        assert abs(a - b) < 1e-10 * max(1.0, abs(a))
    for y in (0.1, 0.5, 1.2):  # G_z = nu G on z = 0, G_z = 0 on z = -h (the gradient of the kernel)
        g, _, gz = green_finite_depth(y, 0.0, 0.0, -0.4, nu, h, k, kn)
        assert abs(gz - nu * g) < 1e-9 * abs(g)
        _, _, gz = green_finite_depth(y, -h, 0.0, -0.4, nu, h, k, kn)
        assert abs(gz) < 1e-9
    # the gradient is that of the value (central differences)
    p, d = (0.3, -0.5, 0.1, -0.8), 1e-5
    g, gy, gz = green_finite_depth(*p, nu, h, k, kn)
    fy = (green_finite_depth(p[0] + d, *p[1:], nu, h, k, kn)[0]
          - green_finite_depth(p[0] - d, *p[1:], nu, h, k, kn)[0]) / (2 * d)
    fz = (green_finite_depth(p[0], p[1] + d, *p[2:], nu, h, k, kn)[0]
          - green_finite_depth(p[0], p[1] - d, *p[2:], nu, h, k, kn)[0]) / (2 * d)
    assert abs(gy - fy) < 1e-7 and abs(gz - fz) < 1e-7


def test_far_field_is_the_outgoing_finite_depth_wave():
    h, omega = 2.0, 1.5
    nu, k, kn = wave_numbers(omega, h, G)
    g1 = green_finite_depth(40.0, -0.5, 0.0, -0.3, nu, h, k, kn)[0]
    g2 = green_finite_depth(40.0 + math.pi / k, -0.5, 0.0, -0.3, nu, h, k, kn)[0]
    assert g2 == pytest.approx(-g1, rel=1e-10)  # half a wave length further: opposite phase


def test_deep_water_limit():
    """G_h -> G_deep as h -> inf; the difference falls as 1/(nu h)^2 (the deep-water source's
    non-wave part decays as 1/(nu r) downwards), not exponentially."""
    omega = 3.0
    p = (0.3, -0.5, 0.1, -0.8)
    diffs = []
    for h in (1e3, 1e4):
        nu, k, kn = wave_numbers(omega, h, G)
        diffs.append(abs(green_finite_depth(*p, nu, h, k, kn)[0] - deep_green(*p, nu)[0]))
    assert diffs[0] < 1e-5 and diffs[1] == pytest.approx(diffs[0] / 100.0, rel=0.05)


@pytest.mark.parametrize("h", [1.1, 1.5, 4.0, 50.0])
def test_section_correction_matrices_equal_the_pairwise_correction(h):
    """The correction D = G_h - G_deep - ln r_b between every field point and every source point of a
    section (one shared mu quadrature, separable factors, a matrix product: the section solver's path)
    equals the per-pair depth_correction (its own adaptive quadrature, John's series for |x| >= h/2),
    the mirror source (-eta, weight s) included: value and gradient to 1e-9, k h = 0.1 .. 20."""
    from striptheory.sections.green_finite_depth import (
        N_FACTORS,
        correction_field_factors,
        correction_nodes,
        correction_source_factors,
        depth_correction,
    )

    draught, half_breadth = 1.0, 1.25
    rng = np.random.default_rng(7)
    y, eta = rng.uniform(0.0, half_breadth, (2, 12))
    z, zeta = rng.uniform(-draught, 0.0, (2, 12))
    z[0] = zeta[0] = 0.0  # on the free surface (lid points)
    for kh in (0.1, 1.0, 5.0, 20.0):
        nu = kh / h * math.tanh(kh)
        _, k, kn = wave_numbers(math.sqrt(nu * G), h, G)
        mu, w, wk, wn, const = correction_nodes(nu, h, k, 2.0 * half_breadth, 2.0 * h - draught)
        fr, fi = correction_field_factors(y, z, mu, w, wk, wn, nu, h, k)
        src = correction_source_factors(eta, zeta, mu, nu, h, k)
        for p, s in enumerate((1.0, -1.0)):
            fast = fr[p] @ src[p] + 1j * (fi[p] @ src[p, -2 * N_FACTORS:])
            fast[0] += const * (1.0 + s)
            for i in range(y.size):
                for j in range(eta.size):
                    ref = (np.array(depth_correction(y[i], z[i], eta[j], zeta[j], nu, h, k, kn))
                           + s * np.array(depth_correction(y[i], z[i], -eta[j], zeta[j], nu, h, k, kn)))
                    scale = max(1.0, np.abs(ref).max())
                    assert np.abs(fast[:, i, j] - ref).max() < 1e-9 * scale, (kh, s, i, j)
