"""Benchmark of the finite-depth Frank close-fit (striptheory/sections/frank_depth.py).

Run: ``python benchmarks/bench_finite_depth.py`` (sets NUMBA_NUM_THREADS=1 unless given). Prints, on
one core, the CPU time (``time.process_time``) per (section, frequency) solve (both parities, the three
modes) at the default panelling for a semicircle, a Lewis form (B/2T = 1.25, sigma = 0.95) and a box-like
Lewis form (B/2T = 2, sigma = 0.98) at h/T = 1.1, 1.5, 4 and 50 on 12 frequencies k h = 0.1 .. 20:

* the solver's path (:func:`~striptheory.sections.frank_depth.frank_depth_kernel_fast`: the regular
  part of G_h on the whole section by one shared mu quadrature and a matrix product);
* the per-pair reference path (``solve_both_depth(..., reference=True)``: every field point / Gauss
  point pair its own adaptive mu quadrature or John's series, the kernel before issue h21d);
* the largest difference of the two in added mass and damping, as a fraction of each curve's peak;
* the deep-water solve of the same sections, and the CPU time of ``compute_rao`` on an 11-station barge
  (10 section frequencies, ``method="frank"``) in deep water and at h = 2 T.

Not a test (no assertions); the machine may be shared, so figures vary by tens of per cent between runs.
"""

from __future__ import annotations

import functools
import math
import os
import time
import warnings

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from striptheory.sections import frank_depth  # noqa: E402
from striptheory.sections.base import SectionContour  # noqa: E402
from striptheory.sections.frank import solve_frank  # noqa: E402
from striptheory.sections.lewis import lewis_contour  # noqa: E402

G = 9.81
DEPTHS = (1.1, 1.5, 4.0, 50.0)
KH = np.geomspace(0.1, 20.0, 12)


def contours() -> list[SectionContour]:
    th = np.linspace(-0.5 * np.pi, 0.0, 41)
    return [SectionContour(np.cos(th), np.sin(th), "semicircle"), lewis_contour(1.25, 1.0, 0.95, n=41),
            lewis_contour(2.0, 1.0, 0.98, n=41, name="box")]


def _timed(fn):
    t = time.process_time()
    out = fn()
    return out, time.process_time() - t


def sections_main() -> None:
    fast_solver = frank_depth.solve_both_depth
    reference = functools.partial(fast_solver, reference=True)
    solve_frank(contours()[0], [1.0, 6.0], water_depth=1.5)  # load the compiled kernels
    solve_frank(contours()[0], [1.0, 6.0])
    frank_depth.solve_both_depth = reference
    solve_frank(contours()[0], [1.0], water_depth=1.5, n_panels=20)
    frank_depth.solve_both_depth = fast_solver
    print(f"CPU per (section, frequency) solve, both parities, default panels, {KH.size} frequencies "
          f"k h = {KH[0]:g} .. {KH[-1]:g}, NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']}")
    worst = 0.0
    try:
        for c in contours():
            for h_over_t in DEPTHS:
                h = h_over_t * c.draught
                om = np.sqrt(G * KH / h * np.tanh(KH))
                frank_depth.solve_both_depth = fast_solver
                fast, t_fast = _timed(lambda: solve_frank(c, om, g=G, water_depth=h))  # noqa: B023
                frank_depth.solve_both_depth = reference
                ref, t_ref = _timed(lambda: solve_frank(c, om, g=G, water_depth=h))  # noqa: B023
                err = 0.0
                for name in ("added_mass", "damping"):
                    a, b = getattr(fast, name), getattr(ref, name)
                    for j, k in ((0, 0), (1, 1), (2, 2), (0, 2)):
                        err = max(err, np.abs(a[:, j, k] - b[:, j, k]).max() / np.abs(b[:, j, k]).max())
                worst = max(worst, err)
                print(f"  {c.name:10s} h/T = {h_over_t:4g}: fast {1e3 * t_fast / om.size:6.1f} ms, "
                      f"per-pair reference {1e3 * t_ref / om.size:6.1f} ms (x {t_ref / t_fast:4.1f}); "
                      f"max |difference| / peak {err:.1e}")
    finally:
        frank_depth.solve_both_depth = fast_solver
    print(f"  worst difference fast vs reference: {worst:.1e} of the curve's peak")
    for c in contours():  # the frequencies of h/T = 4
        om = np.sqrt(G * KH / (4.0 * c.draught) * np.tanh(KH))
        _, t = _timed(lambda: solve_frank(c, om, g=G))  # noqa: B023
        print(f"  {c.name:10s} deep water: {1e3 * t / om.size:6.2f} ms")


def rao_main() -> None:
    from striptheory.api import compute_rao
    from striptheory.hull import load_hull

    hull = load_hull("barge:L=20,B=4,T=3,n=11")
    loading = {"mass": "displacement", "cog": [10.0, 0.0, 1.2], "radii_of_gyration": [1.4, 5.0, 5.0]}
    options = dict(omega=[0.6, 0.9, 1.2], wave_direction=[math.pi, 0.75 * math.pi], forward_speed=[0.0],
                   method="frank", n_section_frequencies=10)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        compute_rao(hull, loading, draught=1.5, water_depth=3.0, **options)
        _, t_deep = _timed(lambda: compute_rao(hull, loading, draught=1.5, **options))
        _, t_h = _timed(lambda: compute_rao(hull, loading, draught=1.5, water_depth=3.0, **options))
    print(f"compute_rao, 11-station barge, 10 section frequencies, frank: deep water {t_deep:.2f} s CPU, "
          f"h = 2 T {t_h:.2f} s CPU")


if __name__ == "__main__":
    sections_main()
    rao_main()
