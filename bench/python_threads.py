"""Does pericontact's Python module release the GIL? Two threads solving at once against one.

    PYTHONPATH=build/python OMP_WAIT_POLICY=PASSIVE /usr/bin/python3 bench/python_threads.py

For each kind of solve: the wall time of one solve alone, and of two solves started together
in two threads. With the GIL released and two free cores, the pair takes about as long as one
(a ratio near 1); holding the GIL would make it about 2. Two processes at once show what the
machine itself costs for two solves side by side. The FFT grid is below 256 x 256 pixels,
where a solve uses one thread of its own.
"""
import threading
import time

import pericontact as pc

CASE = pc.Case({
    "material": {"contact_modulus": 1.0},
    "lattice": {"kind": "hexagonal", "pitch": 0.5},
    "indenter": {"shape": "sphere", "radius": 1.0},
    "load": {"pbar_prime": 0.12},
})

KINDS = {
    "fft 160 x 277, tolerance 1e-8": dict(method="fft", grid=(160, 277), error_estimate=False),
    "localization, 3 shells, 48 x 96 nodes": dict(rings=3, radial_nodes=48, angular_nodes=96),
}


def once(options):
    start = time.perf_counter()
    pc.solve(CASE, **options)
    return time.perf_counter() - start


def side_by_side(workers):
    """The wall time of `workers` (threads or processes) started together."""
    start = time.perf_counter()
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    return time.perf_counter() - start


def pair(options):
    return side_by_side([threading.Thread(target=pc.solve, args=(CASE,), kwargs=options)
                         for _ in range(2)])


def _solve_in_process(options):
    pc.solve(CASE, **options)


def processes(options):
    """Two processes at once: the machine's own cost of two solves side by side (shared caches
    and memory bandwidth, clock), which no GIL can cause."""
    import multiprocessing
    context = multiprocessing.get_context("fork")
    return side_by_side([context.Process(target=_solve_in_process, args=(options,))
                         for _ in range(2)])


def main():
    print("%-40s %9s %12s %7s %14s %7s" % ("solve", "one [s]", "2 threads", "ratio",
                                           "2 processes", "ratio"))
    for name, options in KINDS.items():
        once(options)  # warm-up
        one = min(once(options) for _ in range(5))
        two = min(pair(options) for _ in range(5))
        procs = min(processes(options) for _ in range(5))
        print("%-40s %9.3f %12.3f %7.2f %14.3f %7.2f" % (name, one, two, two / one, procs,
                                                         procs / one))


if __name__ == "__main__":
    main()
