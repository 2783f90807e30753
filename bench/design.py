#!/usr/bin/env python3
"""Design studies' speed: a one-key design (the localization method's search, then the exact
method's check) and a 60 x 60 design map, on the steel texture example. Prints medians.

    PYTHONPATH=build/python /usr/bin/python3 bench/design.py [--repeats N]
"""
import argparse
import os
import statistics
import time

import numpy as np

import pericontact as pc

HERE = os.path.dirname(os.path.abspath(__file__))
STEEL = os.path.join(HERE, "..", "examples", "design_steel_texture.toml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    case = pc.Case.from_file(STEEL)
    targets = {"max_pressure": ("<=", 1.2e3), "contact_area_fraction": (">=", 0.03)}
    rows = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        d = pc.design.solve_for(case, vary="lattice.pitch", within=(5, 40), targets=targets)
        rows.append((time.perf_counter() - start, d["fast_seconds"], d["check_seconds"],
                     d["evaluations"], len(d["checks"])))
    whole, fast, check, evaluations, checks = (statistics.median(c) for c in zip(*rows))
    print("one-key design (lattice.pitch in [5, 40], peak <= 1.2 GPa and area >= 3 %%), "
          "median of %d:" % args.repeats)
    print("  search: %d localization solves in %.1f ms (%.2f ms a solve)" %
          (evaluations, 1e3 * fast, 1e3 * fast / evaluations))
    print("  check:  %d exact (FFT) solve%s in %.0f ms" % (checks, "" if checks == 1 else "s",
                                                          1e3 * check))
    print("  whole call: %.0f ms" % (1e3 * whole))
    axes = {"lattice.pitch": np.linspace(5, 40, 60),
            "load.nominal_pressure": np.linspace(1, 50, 60)}
    times = []
    for _ in range(max(3, args.repeats // 2)):
        start = time.perf_counter()
        m = pc.design.map(case, axes, targets=targets)
        times.append(time.perf_counter() - start)
    ok = sum(s == "ok" for row in m["status"] for s in row)
    print("60 x 60 design map (%d solved, %d meet both targets), median of %d: %.2f s "
          "(%.2f ms a point, on %d cores)" %
          (ok, int(m["feasible"].sum()), len(times), statistics.median(times),
           1e3 * statistics.median(times) / 3600, len(os.sched_getaffinity(0))))


if __name__ == "__main__":
    main()
