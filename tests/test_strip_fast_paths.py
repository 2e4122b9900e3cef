"""The fast paths of the strip integration equal the plain per-case formulation to round-off.

``strip_coefficients`` shares work between speeds and headings (the panel sums and the folded normal
velocity once per sin b, the Haskind sums once per (wave frequency, 2-D grid frequency) pair, the surge
pair once per distinct encounter frequency, the radiation from impedance operators on the 2-D grid) and
folds the Haskind sums of mirror-image panels onto the port half. Here the plain loop over (U, beta),
written with the unfolded public functions and the radiation impedance written out from the moments
as the code was before those changes, and the Kramers-Kronig sum written out with numpy, are the
references.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from striptheory.api import build_strip_model
from striptheory.hull import load_hull
from striptheory.strip.assembly import strip_coefficients
from striptheory.strip.excitation import (
    depth_factors,
    diffraction,
    froude_krylov,
    haskind_contraction,
    incident_normal_velocity,
    incident_wave,
    mirror_parity,
)
from striptheory.strip.radiation import radiation_impedance, radiation_moments, strip_operators
from striptheory.strip.restoring import rigid_transform, section_hydrostatics
from striptheory.strip.surge import _kk_prepare, surge_radiation

A11_ZERO = 30.0  # kg, a plausible zero-frequency surge added mass of the 3 m Wigley model


@pytest.fixture(scope="module")
def model():
    hull = load_hull("wigley:III")
    grid = np.linspace(np.sqrt(0.4), np.sqrt(14.0), 12) ** 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return build_strip_model(hull, float(hull.design_draught), grid)


def _impedance(model, mom, omega_e, u, floor):
    """The strip-frame impedance term by term from the moments interpolated at |omega_e| (the
    formulation of :mod:`striptheory.strip.radiation`'s docstring, without its grid operators)."""
    w = np.maximum(np.abs(omega_e), floor)
    i, t = model.interpolation(w)
    i1 = np.minimum(i + 1, model.omega.size - 1)

    def at(v):
        return v[i] * (1.0 - t)[:, None, None] + v[i1] * t[:, None, None]
    i0, i1_, i2, j0, j1 = (at(v) for v in (mom.i0, mom.i1, mom.i2, mom.j0, mom.j1))
    d0, d1, e = strip_operators()
    s_dd = d0.T @ i0 @ d0 + d0.T @ i1_ @ d1 + d1.T @ i1_ @ d0 + d1.T @ i2 @ d1
    s_de = (d0.T @ i0 + d1.T @ i1_) @ e
    t_ed = e.T @ (j0 @ d0 + j1 @ d1)
    t_ee = e.T @ j0 @ e
    wc = w[:, None, None]
    z = wc**2 * s_dd + 1j * wc * u * (s_de - t_ed) + u**2 * t_ee
    if model.transom and u != 0.0:
        d_a = d0 + mom.x_aft * d1
        z = z - u * (d_a.T @ at(mom.hbar_aft) @ (-1j * wc * d_a + u * e))
    return z, w


def _plain(model, omega, betas, speeds, ref, floor):
    """The per-(U, beta) loop of the strip integration, without shared or folded work."""
    t = rigid_transform([ref[0], 0.0, 0.0], ref)
    moments = radiation_moments(model, ref[0])
    k = omega**2 / model.g
    surge = surge_radiation(model, A11_ZERO)
    ratio = A11_ZERO / (model.rho * section_hydrostatics(model)["volume"])
    shape = (speeds.size, betas.size, omega.size)
    am, bd = np.empty(shape + (6, 6)), np.empty(shape + (6, 6))
    fk, fd = np.empty(shape + (6,), complex), np.empty(shape + (6,), complex)
    for ib, b in enumerate(betas):
        wave = incident_wave(model, omega, b, ref[0], ref[1], depth_factors(model, k))
        fk_s = froude_krylov(model, omega, b, ref[0], ref[1], wave=wave)
        for iu, u in enumerate(speeds):
            w_e = omega - k * u * np.cos(b)
            z, w = _impedance(model, moments, w_e, u, floor)
            z[:, 0, 0] += w**2 * surge.added_mass_at(w) + 1j * w * surge.damping_at(w)
            z = t.T @ z @ t
            am[iu, ib], bd[iu, ib] = z.real / w[:, None, None] ** 2, z.imag / w[:, None, None]
            fk[iu, ib] = fk_s @ t
            f = diffraction(model, omega, w_e, b, u, ref[0], ref[1], floor, wave=wave)
            f[:, 0] = ratio * (w_e / omega) * fk_s[:, 0]
            fd[iu, ib] = f @ t
    return am, bd, fk, fd


def test_strip_coefficients_equal_the_plain_per_case_loop(model):
    omega = np.linspace(0.5, 12.0, 23)
    betas = np.radians(np.linspace(0.0, 180.0, 7))  # b and pi - b pairs, and 90 deg
    speeds = np.array([0.0, 0.7, 1.6])
    ref = np.array([1.4, 0.05, 0.02])
    floor = float(model.omega[0])
    assert mirror_parity(model) == model.panel_y.shape[1] // 2  # the folded path is the one exercised
    c = strip_coefficients(model, omega, betas, speeds, ref, surge_added_mass=A11_ZERO, omega_floor=floor)
    am, bd, fk, fd = _plain(model, omega, betas, speeds, ref, floor)
    for ours, plain in ((c.added_mass, am), (c.radiation_damping, bd), (c.froude_krylov, fk),
                        (c.diffraction, fd)):
        assert np.max(np.abs(ours - plain)) <= 1e-12 * np.max(np.abs(plain))


def test_folded_haskind_sum_equals_the_full_sum(model):
    omega = np.array([1.0, 4.0, 9.0])
    wave = incident_wave(model, omega, np.radians(30.0), 1.5)
    h = mirror_parity(model)
    w_e = np.array([0.8, -2.5, 6.0])  # a negative encounter frequency takes the conjugate potentials
    i, t = model.interpolation(np.abs(w_e))
    full = haskind_contraction(model.potential, i, t, w_e < 0, incident_normal_velocity(model, wave))
    folded = haskind_contraction(model.potential, i, t, w_e < 0,
                                 incident_normal_velocity(model, wave, fold=h), parity=h)
    assert np.max(np.abs(folded - full)) <= 1e-13 * np.max(np.abs(full))
    # exp(i k y sin b) on the port half, conjugated for the mirrors, is the direct evaluation
    assert np.allclose(incident_wave(model, omega, np.radians(30.0), 1.5, fold=h).e_y, wave.e_y,
                       rtol=0, atol=1e-14)


def test_mirror_parity_refuses_asymmetric_potentials(model):
    from dataclasses import replace

    pot = model.potential.copy()
    pot[:, 3, 1, 0] += 1e-9  # one starboard heave value no longer the mirror of its port panel
    assert mirror_parity(replace(model, potential=pot)) == 0
    pot = model.potential.copy()
    pot[:, 3, 1, 0] = np.nan  # a NaN is never a mirror value
    assert mirror_parity(replace(model, potential=pot)) == 0


def test_mirror_parity_accepts_round_off_asymmetry(model):
    """A splined potential is a matrix product whose blocking may round a panel and its mirror
    differently (~1e-17 relative): still mirror potentials, and the folded coefficients are the
    unfolded ones to that round-off."""
    from dataclasses import replace

    h = mirror_parity(model)
    assert h > 0
    pot = model.potential.copy()
    scale = np.max(np.abs(pot[:, 3, 2, :]), axis=-1)
    pot[:, 3, 2, 0] += 3e-16 * scale  # roll, one starboard panel, a few ulps of that mode's largest value
    nudged = replace(model, potential=pot)
    assert mirror_parity(nudged) == h
    omega = np.linspace(0.5, 12.0, 9)
    betas = np.radians([30.0, 150.0])
    speeds, ref = np.array([0.0, 1.2]), np.array([1.4, 0.05, 0.02])
    floor = float(model.omega[0])
    folded = strip_coefficients(nudged, omega, betas, speeds, ref, surge_added_mass=A11_ZERO,
                                omega_floor=floor)
    unfolded = _plain(nudged, omega, betas, speeds, ref, floor)[3]  # every panel's potential summed
    assert np.max(np.abs(folded.diffraction - unfolded)) <= 1e-13 * np.max(np.abs(unfolded))


def test_kramers_kronig_sum_equals_the_dense_formula():
    nu = np.concatenate([[0.0], np.linspace(0.1, 6.0, 40)])
    b = nu**7 / (1.0 + nu**9)
    prep = _kk_prepare(nu, b, 0.0)
    spline, nodes, weights, f_nodes, _ = prep
    w = np.concatenate([np.linspace(0.05, 7.0, 37), nodes[5:8]])  # some exactly on quadrature nodes
    from striptheory.strip.surge import _kk_evaluate

    a, _ = _kk_evaluate(prep, w, 1.0)
    top = spline.x[-1]
    inside = w < top
    f_w = np.where(inside, spline(np.minimum(w, top)), 0.0)
    df_w = np.where(inside, spline(np.minimum(w, top), 1), 0.0)
    diff = nodes[None, :] - w[:, None]
    near = np.abs(diff) < 1e-9 * top
    ratio = (f_nodes[None, :] - f_w[:, None]) / np.where(near, 1.0, diff)
    pv = (np.where(near, df_w[:, None], ratio) / (nodes[None, :] + w[:, None])) @ weights
    pv[inside] += f_w[inside] * np.log(np.abs(top - w[inside]) / (top + w[inside])) / (2.0 * w[inside])
    assert a == pytest.approx(1.0 + (2.0 / np.pi) * w**2 * pv, rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("beta", [np.pi, 0.7, 2.0, -1.2, 0.0])
def test_heading_kernel_equals_the_numpy_incident_wave(model, beta):
    """The compiled Froude-Krylov force and d phi0/dn of one heading
    (:func:`striptheory.strip.excitation_fast.heading_excitation`) against the numpy formulation of
    :mod:`striptheory.strip.excitation` (a second implementation of the same formulas), folded onto the
    port panels and unfolded, with a phase reference off the centre plane."""
    from striptheory.strip.excitation_fast import heading_excitation, trig_table

    omega = np.linspace(0.5, 9.0, 17)
    k = omega**2 / model.g
    factors = depth_factors(model, k)
    x_ref, y_ref = 1.3, 0.05
    parity = mirror_parity(model)
    assert parity > 0
    for fold in (parity, 0):
        wave = incident_wave(model, omega, beta, x_ref, y_ref, factors, fold=fold)
        fk_ref = froude_krylov(model, omega, beta, x_ref, y_ref, wave=wave)
        dphi_ref = incident_normal_velocity(model, wave, fold=fold)
        # the cos/sin table of pi - b serves b (same sin b)
        for trig in (None, trig_table(model, omega, np.pi - beta, fold)):
            fk, dphi = heading_excitation(model, omega, beta, x_ref, y_ref, factors, fold=fold, trig=trig)
            assert dphi.shape == dphi_ref.shape
            assert np.allclose(fk, fk_ref, rtol=0, atol=1e-12 * np.max(np.abs(fk_ref)))
            assert np.allclose(dphi, dphi_ref, rtol=0, atol=1e-12 * np.max(np.abs(dphi_ref)))


def test_radiation_impedance_equals_the_moments_written_out(model):
    """:func:`radiation_impedance` (grid operators, one interpolation) against the term-by-term form,
    with the transom terms and a negative speed (Timman-Newman), below and inside the grid."""
    from dataclasses import replace

    mom_model = replace(model, transom=True)
    mom = radiation_moments(mom_model, 1.3, "gb")
    w_e = np.array([0.1, -0.7, 2.3, 5.0, 13.9, 30.0])
    for u in (0.0, 0.8, -1.1):
        z, w = radiation_impedance(mom_model, mom, w_e, u, omega_floor=0.3)
        z_ref, w_ref = _impedance(mom_model, mom, w_e, u, 0.3)
        assert np.array_equal(w, w_ref)
        assert np.max(np.abs(z - z_ref)) <= 1e-13 * np.max(np.abs(z_ref))


@pytest.mark.parametrize("speed_terms", ["stf", "gb"])
def test_shared_sine_path_equals_the_heading_path(model, speed_terms):
    """The excitation shared by sin b (panel sums, folded weights and Haskind pair sums once per sin b,
    compiled cos/sin) against the heading-by-heading path (the library's cos/sin, one Haskind
    contraction per case), with the transom terms, GB, negative encounter frequencies and a phase
    reference off the centre plane."""
    from dataclasses import replace

    from striptheory.strip import assembly

    m = replace(model, transom=True)
    omega = np.linspace(0.5, 12.0, 19)
    betas = np.radians([0.0, 30.0, 90.0, 150.0, 180.0, 250.0])
    speeds = np.array([0.0, 0.9, 1.6])
    ref = np.array([1.2, 0.04, 0.0])
    t = rigid_transform([ref[0], 0.0, 0.0], ref)
    k = omega**2 / m.g
    we = omega[None, None] - k[None, None] * speeds[:, None, None] * np.cos(betas)[None, :, None]
    floor = float(m.omega[0])
    weff = np.maximum(np.abs(we), floor)
    assert np.any(we < 0)
    parity = mirror_parity(m)
    fraction = assembly.damping_fraction(m) if speed_terms == "gb" else None
    shape = we.shape + (6,)
    out = {}
    for name in ("sine", "heading"):
        fk, fd = np.empty(shape, complex), np.empty(shape, complex)
        if name == "sine":
            assembly._excitation_by_sine(m, omega, betas, speeds, we, weff, ref[0], ref[1], t, parity,
                                         speed_terms, fraction, 0.05, fk, fd, None)
        else:
            assembly._excitation_by_heading(m, omega, betas, speeds, we, ref[0], ref[1], t, parity,
                                            speed_terms, fraction, 0.05, floor, np.inf, fk, fd, None)
        out[name] = fk, fd
    for ours, ref_ in zip(out["sine"], out["heading"], strict=True):
        assert np.max(np.abs(ours - ref_)) <= 1e-12 * np.max(np.abs(ref_))


def test_compiled_cos_sin_equals_numpy():
    """The SIMD-friendly cos/sin of the shared excitation against numpy's, near the quadrant
    boundaries and up to the largest argument it is used for."""
    from striptheory.strip.excitation_fast import COS_SIN_MAX_ARGUMENT, cos_sin

    rng = np.random.default_rng(7)
    quarter = np.pi / 2 * np.arange(-40, 41)
    x = np.concatenate([rng.uniform(-4.0, 4.0, 4000), rng.uniform(-300.0, 300.0, 4000),
                        rng.uniform(-COS_SIN_MAX_ARGUMENT, COS_SIN_MAX_ARGUMENT, 4000),
                        quarter, np.nextafter(quarter, np.inf), np.nextafter(quarter, -np.inf),
                        [0.0, -0.0, 1e-300, np.pi / 4, -np.pi / 4]])
    c, s = cos_sin(x)
    assert np.max(np.abs(c - np.cos(x))) <= 1e-15
    assert np.max(np.abs(s - np.sin(x))) <= 1e-15


def test_shared_path_in_frequency_blocks_equals_one_block(model, monkeypatch):
    """The shared excitation in frequency blocks (bounded memory for the pair sums of large sweeps)
    against one block; progress counts every (U, beta) pair once."""
    from striptheory.strip import assembly

    args = (model, np.linspace(0.5, 12.0, 23), np.radians(np.linspace(0.0, 180.0, 7)),
            np.array([0.0, 0.7, 1.6]), np.array([1.4, 0.05, 0.02]))
    calls = []
    one = strip_coefficients(*args, surge_added_mass=A11_ZERO, progress=calls.append)
    assert sum(calls) == 3 * 7
    monkeypatch.setattr(assembly, "SHARED_BLOCK_BYTES", 50_000.0)  # a few frequencies a block
    calls.clear()
    blocks = strip_coefficients(*args, surge_added_mass=A11_ZERO, progress=calls.append)
    assert sum(calls) == 3 * 7
    # ... and the bar moves with the blocks, not only after the last one: steps between the blocks
    events = []
    shared = assembly.shared_excitation
    monkeypatch.setattr(assembly, "shared_excitation",
                        lambda *a, **k: events.append("block") or shared(*a, **k))
    strip_coefficients(*args, surge_added_mass=A11_ZERO, progress=events.append)
    starts = [i for i, e in enumerate(events) if e == "block"]
    assert len(starts) > 2
    steps = [e for e in events if e != "block"]
    assert sum(steps) == 3 * 7 and min(steps) >= 1
    assert all(isinstance(e, int) for e in steps)
    assert sum(e for e in events[:starts[len(starts) // 2]] if e != "block") >= 3 * 7 // 3  # by mid-way
    for name in ("froude_krylov", "diffraction", "added_mass", "radiation_damping"):
        a, b = getattr(blocks, name), getattr(one, name)
        assert np.max(np.abs(a - b)) <= 1e-13 * np.max(np.abs(b))


@pytest.mark.parametrize("transom", [False, True])
@pytest.mark.parametrize("speed", [0.0, 1.3, "per case"])
def test_stf_diffraction_from_station_sums_equals_the_operators_written_out(model, transom, speed):
    """``diffraction_from_haskind`` (STF, from the station sums) against
    ``-rho [sum_s w_s D(x_s)^T (i omega_e g_s) + U E^T sum_s w_s g_s - U D_A^T g_A]`` with D = D0 + x D1
    and E of ``strip_operators`` written out here, random Haskind integrals, with and without a transom."""
    import dataclasses

    from striptheory.strip.excitation import diffraction_from_haskind

    m = dataclasses.replace(model, transom=transom)
    rng = np.random.default_rng(7)
    n, n_s = 9, m.x.size
    g_s = rng.standard_normal((n, n_s, 3)) + 1j * rng.standard_normal((n, n_s, 3))
    omega_e = rng.uniform(-2.0, 6.0, n)
    u = rng.uniform(0.0, 2.0, n) if speed == "per case" else np.full(n, speed)
    x_ref = 1.2
    i, t = m.interpolation(np.maximum(np.abs(omega_e), 0.4))
    got = diffraction_from_haskind(m, omega_e, g_s, u if speed == "per case" else speed, x_ref, i, t)
    d0, d1, e = strip_operators()
    xs = m.x - x_ref
    ref = np.empty((n, 6), dtype=complex)
    for c in range(n):
        f = sum(m.weights[s] * (d0 + xs[s] * d1).T @ (1j * omega_e[c] * g_s[c, s]) for s in range(n_s))
        f = f + u[c] * e.T @ (m.weights @ g_s[c])
        if transom:
            f = f - u[c] * (d0 + xs[0] * d1).T @ g_s[c, 0]
        ref[c] = -m.rho * f
    assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))
