"""Test-session set-up: one BLAS thread per process.

The suite runs on every core through pytest-xdist (``addopts`` in pyproject.toml); OpenBLAS' own
threads on top of that oversubscribe the cores (its idle threads spin), for matrices that are small
anyway. Set before numpy is imported by a test module; an explicit setting in the environment wins.
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_name, "1")
