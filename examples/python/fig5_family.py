"""The seed's Fig. 5 as a family of curves, in a few lines of Python.

The contact radius a' = a/R of a hexagonal array of spheres against the nominal pressure
pbar' = pi pbar / (2 E*), for three pitches l' = l/R, beside Hertz's radius under the same
load per sphere; where Hertz's spot area is more than 2.5 % off is marked.

Run from the repository (after scripts/build.sh):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig5_family.py [OUTPUT.png]
"""
import sys

import numpy as np

import pericontact as pc

case = pc.Case({
    "material": {"contact_modulus": 1.0},
    "lattice": {"kind": "hexagonal", "pitch": 1.0},
    "indenter": {"shape": "sphere", "radius": 1.0},
    "load": {"pbar_prime": 0.05},
})
pbar = np.linspace(0.005, 0.15, 40)

curves = {}
for pitch in (1.0, 0.5, 0.2):
    s = pc.sweep(case.with_({"lattice.pitch": pitch}), "pbar_prime", pbar)
    curves[pitch] = s
    error = s["relative_difference_contact_area"]  # (Hertz - periodic) / periodic, same load
    ok = np.isfinite(error)
    first = pbar[ok][np.argmax(error[ok] > 0.025)] if np.any(error[ok] > 0.025) else None
    print("l' = %-4g a' from %.3f to %.3f; Hertz's area 2.5 %% too large from pbar' = %s on;"
          " %d points beyond the localization model"
          % (pitch, np.nanmin(s["a_over_R"]), np.nanmax(s["a_over_R"]),
             "%.3f" % first if first is not None else "-", s.beyond_model))

if len(sys.argv) > 1:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for k, (pitch, s) in enumerate(curves.items()):
        ax.plot(pbar, s["a_over_R"], "-", color="C%d" % k, label="l' = %g" % pitch)
        ax.plot(pbar, s["hertz_a_over_R"], "--", color="C%d" % k, lw=0.8)
    ax.set_xlabel("pbar' = pi pbar / (2 E*)")
    ax.set_ylabel("a' = a / R")
    ax.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)
    print("wrote", sys.argv[1])
