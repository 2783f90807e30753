#!/usr/bin/env python3
"""The coated FFT solve against the homogeneous one (medians): a sphere array (l = 1, R = 1,
t about the contact radius, hard and soft layers) and a 1024^2 rough map with a hard layer.
The coated kernel is the bare one times the layered response, tabulated once per grid.

    PYTHONPATH=build/python /usr/bin/python3 bench/coating.py [--repeats N]
"""
import argparse

import pericontact as pc
from timing import median_seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    material = {"indenter_E": "rigid", "halfspace_E": 1.0, "halfspace_nu": 0.3}
    spheres = dict({"material": material,
                       "lattice": {"kind": "square", "pitch": 1.0},
                       "indenter": {"shape": "sphere", "radius": 1.0},
                       "load": {"nominal_pressure": 0.002},
                       "solver": {"method": "fft", "target_error": 0, "error_estimate": False,
                                  "points_per_radius": 32}})
    rough = dict({"material": material,
                     "surface": {"size": [1.0, 1.0],
                                 "generate": {"hurst": 0.8, "rms_slope": 0.1,
                                              "grid": [1024, 1024], "seed": 1}},
                     "load": {"nominal_pressure": 0.005},
                     "solver": {"target_error": 0, "error_estimate": False}})
    print("FFT solve, coated against bare (the same grid):")
    for name, case, layer in (("spheres, hard", spheres, {"thickness": 0.1, "E": 4.0, "nu": 0.25}),
                              ("spheres, soft", spheres, {"thickness": 0.1, "E": 0.25, "nu": 0.25}),
                              ("1024^2 rough", rough, {"thickness": 0.01, "E": 4.0, "nu": 0.25})):
        bare_case = pc.Case(case)
        coated_case = pc.Case(dict(case, coating=layer))
        t_bare, bare = median_seconds(lambda: pc.solve(bare_case), args.repeats)
        t_coat, coat = median_seconds(lambda: pc.solve(coated_case), args.repeats)
        sb, sc = bare.summary()["solver"], coat.summary()["solver"]
        print("  %-14s bare %6.3f s (%d it), coated %6.3f s (%d it, setup %.4f s): ratio %.2f; "
              "area %.4g -> %.4g" %
              (name, t_bare, sb["iterations"], t_coat, sc["iterations"], sc["setup_seconds"],
               t_coat / t_bare, bare.summary()["contact_area_fraction"],
               coat.summary()["contact_area_fraction"]))


if __name__ == "__main__":
    main()
