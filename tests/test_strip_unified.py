"""Newman's zero-speed unified theory (striptheory.strip.unified).

References, none produced by the module itself: the principal-value integral that defines the
interaction symbol D(k) (scipy's Cauchy-weight quadrature); the Fourier integral of D(k) q^(k) for
smooth source distributions (the x-space operator must be its transform); the 2-D damping of each
section (energy: rho omega |sigma|^2 = b33); reciprocity (A35 = A53) and the 3-D far-field energy
flux of the matched line sources (B = rho omega / 2 pi int_{|k|<K} |q^(k)|^2 K / sqrt(K^2 - k^2) dk),
both identities of the 3-D problem that the construction does not impose; a long uniform hull (the
interaction of a uniform line vanishes, D(0) = 0); the 3-D panel code Capytaine 3.0 on the Series 60
and the S-175 (stored: validation/capytaine/results/series60_cb060.nc, s175.nc); and the equations of
motion (the sectional loads close at both ends).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from striptheory.api import build_strip_model, compute_rao
from striptheory.errors import InputError
from striptheory.hull import load_hull
from striptheory.hull.generators import barge_hull
from striptheory.loads import LOAD_NAMES, compute_loads
from striptheory.strip.unified import (
    interaction_matrix,
    interaction_symbol,
    radiation_correction,
    source_strengths,
    unified_sections,
)

ROOT = Path(__file__).resolve().parents[1]
S60_T, S60_XG, S60_L = 1.356822, 12.4224, 25.5
G = 9.81


@pytest.mark.parametrize("kappa", [0.3, 0.8, 1.5, 4.0])
def test_interaction_symbol_is_its_principal_value_integral(kappa):
    """Re D = -(1/pi) PV int_0^inf [1/(sqrt(l^2 + k^2) - K) - 1/(l - K)] dl (K = 1)."""
    K, top = 1.0, 4000.0

    def m(lv):
        return math.sqrt(lv * lv + kappa * kappa)

    pv_plain = quad(lambda lv: 1.0, 0.0, top, weight="cauchy", wvar=K, limit=400)[0]
    if kappa < K:
        l0 = math.sqrt(K * K - kappa * kappa)   # 1/(m - K) = (m + K) / ((l - l0)(l + l0))
        pv_m = quad(lambda lv: (m(lv) + K) / (lv + l0), 0.0, top, weight="cauchy", wvar=l0, limit=400)[0]
    else:
        pv_m = quad(lambda lv: 1.0 / (m(lv) - K), 0.0, top, limit=400)[0]
    d = interaction_symbol(np.array([kappa, -kappa]), K)
    assert d[0] == d[1]
    assert interaction_symbol(np.array([0.0]), K)[0] == 0.0   # D(0) = 0: a uniform line is 2-D
    assert d.real[0] == pytest.approx(-(pv_m - pv_plain) / math.pi, abs=2e-6)
    # the radiation residues: K / sqrt(K^2 - k^2) - 1 below K (3-D waves), -1 above (none)
    im = -(K / math.sqrt(K * K - kappa * kappa) - 1.0) if kappa < K else 1.0
    assert d.imag[0] == pytest.approx(im, rel=1e-12)


def _fourier_operator(x, K, spectrum, parity):
    """(1/2 pi) int D(k) q^(k) e^{ikx} dk for an even (q^ real even) or odd (q^ = -i k f(k)) q, by
    quadrature in k = K sin(theta) and k = K cosh(u) (the 1/sqrt singularities at |k| = K removed)."""
    t, w = np.polynomial.legendre.leggauss(24)

    def composite(edges):
        a, b = edges[:-1, None], edges[1:, None]
        return (0.5 * (b - a) * t + 0.5 * (b + a)).ravel(), (0.5 * (b - a) * w).ravel()

    th, wth = composite(np.concatenate([[0.0], np.geomspace(1e-10, math.pi / 2 - 1e-7, 60)]))
    u, wu = composite(np.geomspace(1e-7, 12.0, 400))
    k = np.concatenate([K * np.sin(th), K * np.cosh(u)])
    dk = np.concatenate([K * np.cos(th) * wth, K * np.sinh(u) * wu])
    if parity == "even":
        f = np.cos(np.outer(x, k)) * (interaction_symbol(k, K) * spectrum(k))
    else:
        f = np.sin(np.outer(x, k)) * (interaction_symbol(k, K) * k * spectrum(k))
    return f @ dk / math.pi


@pytest.mark.parametrize("parity", ["even", "odd"])
def test_interaction_operator_is_the_transform_of_its_symbol_second_order(parity):
    K, s = 0.7, 2.0
    spectrum = lambda k: s * math.sqrt(2 * math.pi) * np.exp(-0.5 * (k * s) ** 2)  # noqa: E731
    x_eval = np.array([0.0, 1.6, 3.2, 6.4]) if parity == "even" else np.array([0.8, 1.6, 3.2, 6.4])
    exact = _fourier_operator(x_eval, K, spectrum, parity)
    if parity == "odd":
        exact = exact * s * s   # q = x exp(-x^2 / 2 s^2): q^ = -i k s^2 f^
    errors = []
    for n in (121, 241, 481):
        x = np.linspace(-12 * s, 12 * s, n)        # the evaluation points are nodes
        q = np.exp(-0.5 * (x / s) ** 2) * (1.0 if parity == "even" else x)
        got = interaction_matrix(x, K) @ q
        idx = [int(np.argmin(np.abs(x - v))) for v in x_eval]
        assert np.allclose(x[idx], x_eval)
        errors.append(np.max(np.abs(got[idx] - exact)) / np.max(np.abs(exact)))
    assert errors[-1] < 3e-3
    assert 3.0 < errors[0] / errors[1] < 5.0 and 3.0 < errors[1] / errors[2] < 5.0   # second order


@pytest.fixture(scope="module")
def s60_model():
    hull = load_hull(ROOT / "hulls" / "series60_cb060")
    omega = np.array([0.6, 1.0, 1.5, 2.0, 2.6])
    return build_strip_model(hull, S60_T, omega), omega


def test_section_source_strength_carries_the_section_damping(s60_model):
    model, omega = s60_model
    sigma = source_strengths(model, omega)
    b33 = np.imag(model.interpolate(model.h, omega)[..., 1, 1]) * omega[:, None]
    assert np.max(np.abs(model.rho * omega[:, None] * np.abs(sigma) ** 2 - b33)) < 3e-3 * np.max(b33)


def test_unified_radiation_is_reciprocal_and_radiates_the_far_field_flux(s60_model):
    model, omega = s60_model
    x = model.x
    us = unified_sections(model, omega, S60_XG)
    d = radiation_correction(model, us)
    h33 = model.interpolate(model.h, omega)[..., 1, 1]
    arm = -(x - S60_XG)
    z = d.copy()
    z[:, 2, 2] += h33 @ model.weights
    z[:, 2, 4] += (arm * h33) @ model.weights
    z[:, 4, 2] += (arm * h33) @ model.weights
    z[:, 4, 4] += (arm**2 * h33) @ model.weights
    scale = np.sqrt(np.abs(z[:, 2, 2] * z[:, 4, 4]))
    assert np.all(np.abs(z[:, 2, 4] - z[:, 4, 2]) < 0.01 * scale)        # A35 = A53, B35 = B53
    t, w = np.polynomial.legendre.leggauss(16)
    t, w = 0.5 * (t + 1), 0.5 * w
    xs = (x[:-1, None] + np.diff(x)[:, None] * t).ravel()
    ws = (np.diff(x)[:, None] * w).ravel()
    th, wth = np.polynomial.legendre.leggauss(200)
    th, wth = 0.5 * math.pi * th, 0.5 * math.pi * wth
    for i, om in enumerate(omega):
        K = om * om / G
        for j, src, c in ((2, us.sigma[i], us.c_heave[i]), (4, arm * us.sigma[i], us.c_pitch[i])):
            q = src + us.tau[i] * c                      # the matched line sources
            qs = np.interp(xs, x, q.real) + 1j * np.interp(xs, x, q.imag)
            qh = (qs * ws) @ np.exp(-1j * np.outer(xs, K * np.sin(th)))
            b_far = model.rho * om / (2 * math.pi) * K * np.sum(wth * np.abs(qh) ** 2)
            assert om * z[i, j, j].imag == pytest.approx(b_far, rel=0.01)


def test_a_long_uniform_hull_has_no_interaction_amidships():
    """D(0) = 0: a uniform line of sources looks 2-D from its middle, so the correction there vanishes
    as the hull grows (box barge B = 10 m, T = 4 m, K B = 0.4, 81 stations; measured 0.28, 0.105, 0.028
    of the strip a33 + i b33 / omega at L = 100, 400, 1600 m)."""
    ratios = []
    for length in (100.0, 400.0, 1600.0):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "longer than any ship"
            hull = barge_hull(length, 10.0, 4.0, n_stations=81)
        omega = np.array([math.sqrt(0.04 * G)])
        model = build_strip_model(hull, 4.0, omega)
        us = unified_sections(model, omega, 0.5 * length)
        mid = int(np.argmin(np.abs(model.x - 0.5 * length)))
        ratios.append(abs(model.rho * us.sigma[0, mid] * us.c_heave[0, mid]) / abs(model.h[0, mid, 1, 1]))
    assert ratios[1] < 0.5 * ratios[0] and ratios[2] < 0.5 * ratios[1]
    assert ratios[2] < 0.04


def _capytaine_pair(name: str):
    """The stored Capytaine reference of an embedded hull and our unified and strip datasets at its
    frequencies, headings, reference point (its rotation centre) and draught."""
    import json

    xr = pytest.importorskip("xarray")
    ref = xr.open_dataset(ROOT / "validation" / "capytaine" / "results" / f"{name}.nc")
    info = json.loads((ROOT / "validation" / "capytaine" / "results" / f"{name}.json").read_text())
    hull = load_hull(ROOT / "hulls" / name)
    kw = dict(omega=ref["omega"].values, wave_direction=ref["wave_direction"].values,
              reference_point=list(info["rotation_center"]), draught=float(info["particulars"]["draught"]),
              surge_zero_frequency="lamb")
    return ref, compute_rao(hull, theory="unified", **kw), compute_rao(hull, **kw)


@pytest.fixture(scope="module")
def s60_capytaine():
    return _capytaine_pair("series60_cb060")


@pytest.fixture(scope="module", params=["series60_cb060", "s175"])
def capytaine_pair(request, s60_capytaine):
    return s60_capytaine if request.param == "series60_cb060" else _capytaine_pair(request.param)


def _coefficient(ds, name, a, b):
    v = ds[name].sel(influenced_dof=a, radiating_dof=b)
    return (v.isel(forward_speed=0, wave_direction=0) if "forward_speed" in v.dims else v).values


@pytest.mark.parametrize("name, a, b, tol", [
    ("added_mass", "Heave", "Heave", 0.04), ("added_mass", "Pitch", "Pitch", 0.08),
    ("added_mass", "Heave", "Pitch", 0.08), ("added_mass", "Pitch", "Heave", 0.08),
    ("radiation_damping", "Heave", "Heave", 0.02), ("radiation_damping", "Pitch", "Pitch", 0.08),
])
def test_unified_coefficients_against_the_3d_panel_code(capytaine_pair, name, a, b, tol):
    """Series 60 and S-175 at Fn 0, omega sqrt(L/g) 0.56-4.6 (32 frequencies): the unified heave and
    pitch coefficients within ``tol`` of Capytaine's at every frequency (measured: A33 2.5 / 3.1 %,
    A55 7.3 / 7.3 %, A35 6.8 / 2.7 %, B33 1.3 / 1.6 %, B55 6.8 / 5.5 %), where strip theory is 20 %
    (A33) to 400 times (B55) off."""
    ref, uni, strip = capytaine_pair
    r3 = _coefficient(ref, name, a, b)
    err_u = np.abs(_coefficient(uni, name, a, b) / r3 - 1.0)
    err_s = np.abs(_coefficient(strip, name, a, b) / r3 - 1.0)
    assert np.max(err_u) < tol
    assert np.max(err_s) > 0.2


@pytest.mark.parametrize("heading", [90.0, 135.0, 180.0])
def test_unified_excitation_against_the_3d_panel_code(s60_capytaine, heading):
    """Heave and pitch exciting forces for lambda/L >= 1 (below, the head-sea forces pass through
    short-wave cancellations): unified within 6 % of Capytaine (measured 0.8-4.1 %), strip theory 10-25 %
    off (measured 10.2 / 15.0 % at 90 deg, 11.8 / 22.2 % at 135, 14.3 / 25.3 % at 180)."""
    ref, uni, strip = s60_capytaine
    omega = ref["omega"].values
    long_waves = 2 * math.pi * G / omega**2 / S60_L >= 1.0
    exc = ref["excitation_force"]
    beta = math.radians(heading)
    exc = (exc.sel(complex="re") + 1j * exc.sel(complex="im")).sel(wave_direction=beta, method="nearest")
    for dof in ("Heave", "Pitch"):
        r3 = np.abs(exc.sel(influenced_dof=dof).values[long_waves])
        got = {}
        for key, ds in (("unified", uni), ("strip", strip)):
            f = ds["excitation_force"].sel(influenced_dof=dof).sel(wave_direction=beta, method="nearest")
            got[key] = np.abs(np.abs(f.isel(forward_speed=0).values[long_waves]) / r3 - 1.0)
        assert np.max(got["unified"]) < 0.06, dof
        assert np.max(got["strip"]) > 0.08, dof


def test_unified_loads_close_with_an_omega_floor_above_the_lowest_frequency():
    """The RAOs' coefficients at max(omega, floor): the unified corrections there too, in the global
    coefficients and in the sectional loads alike (frequencies unsorted)."""
    hull = load_hull(ROOT / "hulls" / "series60_cb060")
    ds = compute_rao(hull, omega=[1.6, 0.9, 1.2], wave_direction=math.pi, theory="unified", omega_floor=1.0,
                     surge_zero_frequency="lamb")
    v = compute_loads(hull, ds)["vertical_bending_moment"].values
    scale = np.abs(v).max(axis=-1)
    assert np.all(np.maximum(np.abs(v[..., 0]), np.abs(v[..., -1])) <= 0.01 * scale)


def test_end_jumps_are_the_limit_of_steep_ramps():
    """q = 1 + 0.3 x on [-5, 5], zero outside (jumps at both ends, kept by the end terms of W): at the
    interior nodes, the same as with the jump replaced by a linear ramp of width 1e-5 (the q' terms)."""
    K, a = 0.7, 5.0
    x = np.linspace(-a, a, 201)
    q = 1.0 + 0.3 * x
    with_jumps = interaction_matrix(x, K) @ q
    eps = 1e-5
    xe = np.concatenate([[-a - eps], x, [a + eps]])
    ramps = (interaction_matrix(xe, K) @ np.concatenate([[0.0], q, [0.0]]))[1:-1]
    inner = slice(20, -20)
    assert np.max(np.abs(with_jumps[inner] - ramps[inner])) < 1e-4 * np.max(np.abs(with_jumps[inner]))


def test_unified_loads_close_at_both_ends_and_from_both_sides():
    hull = load_hull(ROOT / "hulls" / "series60_cb060")
    omega = np.sqrt(2 * math.pi * G / (S60_L * np.array([0.6, 1.0, 2.0])))
    ds = compute_rao(hull, omega=omega, wave_direction=np.radians([180.0, 135.0, 90.0]), theory="unified",
                     surge_zero_frequency="lamb")
    assert ds.attrs["theory"] == "unified"
    fwd = compute_loads(hull, ds)            # 21 cuts from end to end
    aft = compute_loads(hull, ds, side="aft")
    ds_strip = compute_rao(hull, omega=omega, wave_direction=np.radians([180.0, 135.0, 90.0]),
                           surge_zero_frequency="lamb")
    strip = compute_loads(hull, ds_strip)
    for name, _, _, _ in LOAD_NAMES:
        for lo in (fwd, aft):
            v = lo[name].values
            scale = np.abs(v).max(axis=-1) + 1e-9 * np.abs(v).max()   # (lateral loads in head seas: 0)
            assert np.all(np.maximum(np.abs(v[..., 0]), np.abs(v[..., -1])) <= 0.01 * scale), name
        f, a = fwd[name].values, aft[name].values
        scale = np.abs(f).max(axis=-1) + 1e-9 * np.abs(f).max()
        assert np.all(np.abs(f - a) <= 0.01 * scale[..., None]), name
    vbm_u = np.abs(fwd["vertical_bending_moment"].values)
    vbm_s = np.abs(strip["vertical_bending_moment"].values)
    assert np.max(np.abs(vbm_u - vbm_s)) > 0.02 * np.max(vbm_s)   # the correction reaches the loads


def test_unified_theory_refuses_forward_speed_and_finite_depth():
    hull = load_hull(ROOT / "hulls" / "series60_cb060")
    with pytest.raises(InputError, match="zero forward speed"):
        compute_rao(hull, omega=[1.0], forward_speed=2.0, theory="unified")
    with pytest.raises(InputError, match="deep water"):
        compute_rao(hull, omega=[1.0], water_depth=5.0, theory="unified")
    with pytest.raises(InputError, match="theory must be one of"):
        compute_rao(hull, omega=[1.0], theory="3d")


def test_cli_rao_theory_unified(tmp_path, capsys):
    import argparse

    from striptheory.api import THEORIES
    from striptheory.cli import main
    from striptheory.commands import rao as rao_command

    xr = pytest.importorskip("xarray")
    parser = argparse.ArgumentParser()
    rao_command.add_arguments(parser)
    assert tuple(next(a for a in parser._actions if a.dest == "theory").choices) == THEORIES

    out = tmp_path / "u.nc"
    assert main(["rao", "series60_cb060", "--omega", "0.8,1.5", "--headings", "180", "--theory", "unified",
                 "--quiet", "-o", str(out)]) == 0
    with xr.open_dataset(out) as ds:
        assert ds.attrs["theory"] == "unified"
    bad = tmp_path / "v.nc"
    assert main(["rao", "series60_cb060", "--omega", "0.8", "--froude", "0.2", "--theory", "unified",
                 "--quiet", "-o", str(bad)]) == 2
    assert "zero forward speed" in capsys.readouterr().err
    assert not bad.exists()
