#!/usr/bin/env python3
"""Sliding friction's and the hardness limit's cost against the plain problems (medians):

- the stress report of a sliding Hertz array (mu = 0.3) against the frictionless one, by
  either method, on a dense array (l' = 0.5) and a sparse one (a/l = 0.1, nearly isolated);
- the FFT solve with a hardness (H = 0.75 p_max) against the elastic solve, on the seed's dense
  case (l' = 0.25, P' = 0.0044) and on a 1024^2 rough map; and a sparse sphere array (128^2)
  with H = 2 p_bar, nearly all plastic, where the load-controlled iteration gives way to the
  search by the approach.

    PYTHONPATH=build/python /usr/bin/python3 bench/friction_hardness.py [--repeats N]
"""
import argparse

import pericontact as pc
from timing import median_seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    r = args.repeats
    sliding = pc.Case({"material": {"indenter_E": 1.0, "indenter_nu": 0.3, "halfspace_E": 1.0,
                                    "halfspace_nu": 0.3},
                       "lattice": {"kind": "hexagonal", "pitch": 0.5},
                       "indenter": {"shape": "sphere", "radius": 1.0},
                       "load": {"pbar_prime": 0.05},
                       "solver": {"points_per_radius": 24, "target_error": 0}})
    # Hamilton's case of tests/test_friction.cpp: nearly isolated spots, a/l = 0.1
    sparse = pc.Case({"material": {"indenter_E": 1.0, "indenter_nu": 0.3, "halfspace_E": 1.0,
                                   "halfspace_nu": 0.3},
                      "lattice": {"kind": "square", "pitch": 1.0},
                      "indenter": {"shape": "sphere", "radius": 1.0},
                      "load": {"load_per_indenter": 4.0 / 3.0 * 0.001 / (2 * (1 - 0.09))},
                      "solver": {"points_per_radius": 24, "target_error": 0}})
    print("stress report (profiles, maxima), mu = 0.3 against mu = 0:")
    for name, case in (("l' = 0.5", sliding), ("a/l = 0.1", sparse)):
        for method in ("fft", "localization"):
            plain, _ = median_seconds(lambda: pc.stress(case, method=method), r)
            rub, _ = median_seconds(
                lambda: pc.stress(case.with_({"friction.coefficient": 0.3}), method=method), r)
            print("  %-10s %-13s %7.3f s  %7.3f s  ratio %.2f" %
                  (name, method, plain, rub, rub / plain))
    print("FFT solve with a hardness H = 0.75 p_max against the elastic solve:")
    seed = pc.Case({"material": {"contact_modulus": 1.0},
                    "lattice": {"kind": "hexagonal", "pitch": 0.25},
                    "indenter": {"shape": "sphere", "radius": 1.0},
                    "load": {"P_prime": 0.0044},
                    "solver": {"method": "fft", "target_error": 0, "error_estimate": False}})
    rough = pc.Case({"material": {"contact_modulus": 1.0},
                     "surface": {"size": [1.0, 1.0],
                                 "generate": {"hurst": 0.8, "rms_slope": 0.1,
                                              "grid": [1024, 1024], "seed": 1}},
                     "load": {"nominal_pressure": 0.005},
                     "solver": {"target_error": 0, "error_estimate": False}})
    # nearly all plastic: the real area must grow to about the load over H (the way by the
    # approach, after the load-controlled iteration stops)
    plastic = pc.Case({"material": {"contact_modulus": 1.0},
                       "lattice": {"kind": "square", "pitch": 1.0},
                       "indenter": {"shape": "sphere", "radius": 1.0},
                       "load": {"nominal_pressure": 0.01},
                       "solver": {"method": "fft", "grid": [128, 128], "target_error": 0,
                                  "error_estimate": False}})
    for name, case, factor in (("seed case", seed, 0.75), ("1024^2 rough", rough, 0.75),
                               ("all plastic", plastic, None)):
        t_e, e = median_seconds(lambda: pc.solve(case), r)
        H = 0.75 * e.max_pressure if factor else 2.0 * 0.01
        hard = case.with_({"material.hardness": H})
        t_h, h = median_seconds(lambda: pc.solve(hard), r)
        print("  %-13s elastic %6.3f s (%d it), H = %s %6.3f s (%d it): ratio %.2f, "
              "plastic %.3g of the area" %
              (name, t_e, e.summary()["solver"]["iterations"],
               "0.75 p_max" if factor else "2 p_bar   ", t_h,
               h.summary()["solver"]["iterations"], t_h / t_e,
               h.summary()["plastic_area_fraction"]))


if __name__ == "__main__":
    main()
