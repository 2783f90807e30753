"""Timing helpers shared by the Python benchmarks of this folder."""
import statistics
import time


def median_seconds(f, repeats):
    """The median wall time of `repeats` calls of f(), and the last call's result."""
    times = []
    out = None
    for _ in range(repeats):
        start = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out
