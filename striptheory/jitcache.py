"""Is numba's on-disk cache of the compiled kernels warm? And an honest notice while it is filled.

The kernels are compiled with ``cache=True``: the first run on a machine (or after the package's source
changes) compiles them, once, and later processes load them from the cache in well under a second.
:func:`compiling_notice` prints one line before a first compilation and its measured time after it, so
that a long first call is not mistaken for a hang nor folded into a progress bar's estimate.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Iterable, Iterator

#: typical first compilation of the 2-D section kernels on one core (README, benchmarks) [s]
TYPICAL_COMPILE_SECONDS = 10


def cold_kernels(kernels: Iterable) -> list[str]:
    """Names of the ``cache=True`` numba functions ``kernels`` (dispatchers) whose cache index is missing
    or older than their source file: they will be compiled on their first call. Empty when all look
    cached; an unknown numba internal layout also gives an empty list (no notice rather than a false
    one)."""
    cold = []
    for kernel in kernels:
        cache = getattr(kernel, "_cache", None)
        index = getattr(getattr(cache, "_cache_file", None), "_index_path", None)
        src = getattr(getattr(kernel, "py_func", None), "__code__", None)
        if index is None or src is None or not getattr(cache, "_enabled", True):
            continue
        try:
            fresh = os.path.getmtime(index) >= os.path.getmtime(src.co_filename)
        except OSError:
            fresh = False
        if not fresh:
            cold.append(getattr(kernel, "__qualname__", repr(kernel)))
    return cold


@contextlib.contextmanager
def compiling_notice(kernels: Iterable, what: str = "numerical kernels", stream=None,
                     typical: float = TYPICAL_COMPILE_SECONDS) -> Iterator[bool]:
    """Around a first call: when one of ``kernels`` (the entry points it compiles) is not cached,
    print ``compiling <what> (once, ~N s; cached for later runs) ...`` before and the measured time
    after (wall time, which a loaded machine stretches). ``typical``: the CPU time it usually takes [s].
    Yields whether the cache was cold."""
    stream = sys.stderr if stream is None else stream
    cold = bool(cold_kernels(kernels))
    if cold:
        print(f"compiling {what} (once, ~{typical:.0f} s of CPU; cached for later runs) ...",
              file=stream, flush=True)
    t0 = time.perf_counter()
    yield cold
    if cold:
        print(f"compiled {what} in {time.perf_counter() - t0:.0f} s", file=stream, flush=True)
