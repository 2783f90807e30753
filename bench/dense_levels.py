#!/usr/bin/env python3
"""The seed's Fig. 6 heights in dense contact (l' = 0.5) by the FFT method: every level's
contact, load, peak and radius, the invariants they must keep, and the grids the refinement
solves. Prints the tables of docs/validation.md ("Levels in dense contact").

    bench/dense_levels.py [--build build]

Cases (spheres of R = E* = 1, levels at 0, -0.014, -0.037, Fig. 2a):
  P' = 0.059 per cell (pbar = 0.1735): level 3 stays out of contact; again without level 3 at
          the same pbar (its indenters removed: nothing else may change)
  pbar = 0.21 (just below level 3's entry at 0.2151): the automatic refinement, and the grid
          1792 x 3072 (beyond the refinement's cap) as the reference
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

CASE = """[material]
contact_modulus = 1.0
[lattice]
kind = "hexagonal"
pitch = 0.5
[indenter]
shape = "sphere"
radius = 1.0
[[level]]
height = 0.0
[[level]]
height = -0.014
%s[load]
nominal_pressure = %.17g
[solver]
method = "fft"
%s"""
LEVEL3 = "[[level]]\nheight = -0.037\n"
PBAR_059 = 2 * 0.059 / 3.141592653589793 / (0.5 * 0.5 * 3 ** 0.5 / 2)  # P' per cell -> pbar


def solve(exe, folder, name, levels3, pbar, extra=""):
    path = os.path.join(folder, name + ".toml")
    with open(path, "w") as f:
        f.write(CASE % (LEVEL3 if levels3 else "", pbar, extra))
    out = os.path.join(folder, name)
    done = subprocess.run([exe, "solve", path, "-o", out, "-q"], capture_output=True, text=True)
    if done.returncode not in (0, 4):
        sys.exit("%s: exit %d: %s" % (name, done.returncode, done.stderr))
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def table(title, runs):
    print("\n" + title)
    print("%-26s %5s %7s %10s %10s %9s %10s %s" % ("run", "level", "contact", "load P",
                                                   "peak", "radius", "apex gap", "grid"))
    for name, s in runs:
        grid = "x".join(map(str, s["solver"]["grid"]))
        for level in s["levels"]:
            gap = level["gap"]
            print("%-26s %5d %7s %10.6f %10.6f %9.6f %10s %s" % (
                name, level["level"], "yes" if level["in_contact"] else "no",
                level["load_per_indenter"], level["max_pressure"], level["contact_radius"],
                "%.6f" % gap if gap is not None else "-", grid))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    exe = os.path.join(parser.parse_args().build, "pericontact")
    with tempfile.TemporaryDirectory() as folder:
        three = solve(exe, folder, "three levels", True, PBAR_059)
        two = solve(exe, folder, "level 3 removed", False, PBAR_059)
        table("P' = 0.059 per cell, pbar = %.5f" % PBAR_059,
              [("three levels", three), ("level 3 removed", two)])
        cell = three["load_per_cell"]
        total = sum(level["load_per_indenter"] for level in three["levels"])
        worst = max(abs(a["load_per_indenter"] - b["load_per_indenter"]) / b["load_per_indenter"]
                    for a, b in zip(three["levels"], two["levels"]))
        print("levels' loads summed %.9f, load per cell %.9f; removing level 3 changes the "
              "others' loads by %.1e" % (total, cell, worst))
        auto = solve(exe, folder, "automatic grids", True, 0.21)
        ref = solve(exe, folder, "1792 x 3072", True, 0.21, "grid = [1792, 3072]\n")
        table("pbar = 0.21", [("automatic grids", auto), ("1792 x 3072", ref)])
        e = auto["discretisation_error"]
        print("grids solved: %s; target met: %s" % (
            ", ".join("x".join(map(str, g)) for g in auto["solver"]["grids"]), e["target_met"]))
        print("spots per cell %d (joined: %s), area fraction %.6f (reference %.6f)" % (
            auto["spots_per_cell"], auto["spots_joined"], auto["contact_area_fraction"],
            ref["contact_area_fraction"]))
        if e.get("refinement_note"):
            print("note: " + e["refinement_note"])


if __name__ == "__main__":
    main()
