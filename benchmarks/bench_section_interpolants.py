"""Measurement (issue 19): which interpolant in frequency needs the fewest 2-D solves per section?

For the sections and section-frequency grids of four cases (Series 60 CB 0.60 PDStrip-sized at
Fn 0-0.3 and at zero speed, Wigley III full sweep, S-175 at Fn 0-0.275), Frank is solved at every grid
frequency (the reference) and on ``n`` nodes uniform in sqrt(omega); each candidate interpolant carries
the nodes to the grid, and the error of every curve (a and b of sway, heave, roll, sway-roll, and the
radiation potentials of the three modes) is taken against the reference as a fraction of the curve's
peak. Printed per case, candidate and n: the worst section, the median section, and how many sections
exceed the 5e-3 tolerance; then, for the cubic spline and Floater-Hormann d = 3, the spread of the
ratio (a-posteriori estimate: the interpolant through every 2nd node at the nodes it skips) / (true
error), which decides how many sections a bracketing estimate refines. Results: docs/strip_theory.md
("Fewer 2-D solves").

Run: ``NUMBA_NUM_THREADS=1 python benchmarks/bench_section_interpolants.py [--aaa]`` (~1.5 min on one
core; ``--aaa`` adds AAA, column by column: more than 15 minutes).
"""

from __future__ import annotations

import os
import sys
import warnings

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from scipy.interpolate import AAA, CubicSpline, FloaterHormannInterpolator  # noqa: E402

from striptheory.api import compute_rao, default_section_solver  # noqa: E402
from striptheory.hull import load_hull  # noqa: E402

G = 9.81
CURVES = ((0, 0), (1, 1), (2, 2), (0, 2))
TOL = 5e-3


def cases(frank) -> dict:
    """Per case: the (contours, grid, rho, g, reference sections) of its one section solve call."""
    out = {}

    def run(name, hull, loading, **kw):
        calls = []

        def capture(contours, w, rho, g):
            res = frank(contours, w, rho, g)
            calls.append((list(contours), np.asarray(w, dtype=float), rho, g, res))
            return res
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            compute_rao(hull, loading, section_solver=capture, n_section_solves=0, **kw)
        out[name] = max(calls, key=lambda c: len(c[0]))

    s60, length = load_hull("hulls/series60_cb060"), 25.5
    omega = np.sqrt(2 * np.pi * G / (np.linspace(0.3, 3.0, 40) * length))
    heads = np.radians([180, 135, 90, 45, 0])
    run("Series 60 PDStrip-sized", s60, None, omega=omega, wave_direction=heads,
        forward_speed=np.array([0, 0.15, 0.3]) * np.sqrt(G * length))
    run("Series 60 zero speed", s60, None, omega=omega, wave_direction=heads, forward_speed=[0.0])
    run("Wigley III sweep", load_hull("wigley:III"),
        {"mass": "displacement", "cog": [1.5, 0.0, 0.1875], "radii_of_gyration": [0.1, 0.75, 0.75]},
        omega=np.linspace(2.0, 12.0, 100), wave_direction=np.radians(np.linspace(0, 180, 13)),
        forward_speed=[0.0, 0.5, 1.0, 1.6], roll_damping={"ikeda": False})
    length = 175.0
    run("S-175 (transom)", load_hull("hulls/s175"), None,
        omega=np.sqrt(2 * np.pi * G / (np.linspace(0.3, 3.0, 40) * length)), wave_direction=heads,
        forward_speed=np.array([0, 0.15, 0.275]) * np.sqrt(G * length))
    return out


def _curves(h) -> np.ndarray:
    k, j = [c[0] for c in CURVES], [c[1] for c in CURVES]
    return np.concatenate([h.added_mass[:, k, j], h.damping[:, k, j]], axis=1)


def _potentials(h) -> np.ndarray:
    return h.potential.reshape(h.potential.shape[0], h.potential.shape[1], -1)


def interpolate(kind: str, x, y, at):
    """``kind`` through (x, y[:, ...]) at ``at``: "cubic" (not-a-knot), "fhD" (Floater-Hormann, d = D),
    "aaa" (column by column)."""
    cols = y.reshape(y.shape[0], -1)
    if kind == "cubic":
        v = CubicSpline(x, cols, axis=0)(at)
    elif kind.startswith("fh"):
        v = FloaterHormannInterpolator(x, cols, d=int(kind[2:]))(at)
    else:
        v = np.zeros((at.size, cols.shape[1]), dtype=complex)
        for c in range(cols.shape[1]):
            if np.any(cols[:, c]):
                v[:, c] = AAA(x, cols[:, c], rtol=1e-13)(at)
        v = v if np.iscomplexobj(y) else v.real
    return v.reshape((at.size,) + y.shape[1:])


def _rel(a, ref) -> float:
    """Largest deviation of each curve (axis 1) as a fraction of its peak, largest over curves."""
    r = ref.reshape(ref.shape[0], ref.shape[1], -1)
    peak = np.max(np.abs(r), axis=(0, 2))
    dev = np.max(np.abs(a.reshape(r.shape) - r), axis=(0, 2))
    return float(np.max(np.where(peak > 0, dev / np.where(peak > 0, peak, 1.0), 0.0)))


def section_error(kind, x, h, ref, s) -> float:
    return max(_rel(interpolate(kind, x, _curves(h), s), _curves(ref)),
               _rel(interpolate(kind, x, _potentials(h), s), _potentials(ref)))


def skip_estimate(kind, x, h) -> float:
    """The interpolant through every 2nd node at the nodes it skips, as a fraction of each curve's peak."""
    y = _curves(h)
    sub = interpolate(kind, x[::2], y[::2], x[1::2])
    peak = np.max(np.abs(y), axis=0)
    return float(np.max(np.abs(sub - y[1::2]).max(axis=0) / np.where(peak > 0, peak, 1.0)))


def main() -> None:
    frank = default_section_solver("frank")
    kinds = ["cubic", "fh3", "fh4", "fh5"] + (["aaa"] if "--aaa" in sys.argv[1:] else [])
    for name, (contours, grid, rho, g, ref) in cases(frank).items():
        live = [i for i, h in enumerate(ref) if not h.info.get("null_section")]
        s = np.sqrt(grid)
        print(f"{name}: {len(live)} sections, grid {grid.size} ({grid[0]:.3g}-{grid[-1]:.3g} rad/s)")
        for n in (13, 17, 21, 25, 29, 33, 41):
            if n >= grid.size:
                continue
            x = np.linspace(s[0], s[-1], n)
            x[0], x[-1] = s[0], s[-1]
            sol = frank(contours, x**2, rho, g)
            parts = []
            for kind in kinds:
                e = np.array([section_error(kind, x, sol[i], ref[i], s) for i in live])
                parts.append(f"{kind} {e.max():.1e}/{np.median(e):.0e}/{np.sum(e > TOL)}")
            ratios = []
            for kind in ("cubic", "fh3"):
                r = [skip_estimate(kind, x, sol[i]) / max(section_error(kind, x, sol[i], ref[i], s), 1e-12)
                     for i in live]
                ratios.append(f"{kind} {min(r):.1f}-{max(r):.0f}")
            print(f"  n {n:2d} (worst/median/sections > tol): " + ", ".join(parts)
                  + " | skip estimate / error: " + ", ".join(ratios), flush=True)


if __name__ == "__main__":
    main()
