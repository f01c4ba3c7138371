"""Timing helpers shared by the benchmarks."""

import time


def best_of(fn, repeat=5):
    """The smallest wall time of ``repeat`` calls of fn (the least disturbed by a noisy machine)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def timed(fn):
    """(fn(), seconds) for one call."""
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0
