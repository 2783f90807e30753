"""Plots of what a command-line run wrote, as PNG files beside its outputs.

    python3 -m pericontact.plot OUTDIR [--periods N]

Draws whatever OUTDIR holds:

- pressure_profile.csv / pressure_profile_<m>.csv (solve): the pressure toward a neighbour and
  toward the gap against the isolated indenter's (dashed)  -> plot_profile.png
- profile_comparison.csv (compare): localization against the exact FFT pressure
  -> plot_comparison.png
- curve.csv (sweep): the contact radius, the peak pressure and the area fraction against the
  swept quantity, with the isolated indenter dashed; of several levels every level's radius,
  load and peak, each level's isolated indenter and its entry load  -> plot_curve.png
- runs.json (a family of --set runs): every run's curve on one plot  -> plot_family.png
- profile_*.csv (stress): tau_max and von Mises against depth  -> plot_stress_profiles.png
- plane_K.npy (stress maps): tau_max and von Mises over a few periods  -> plot_plane_K.png
- pressure.npy, gap.npy (FFT solve): the fields over a few periods  -> plot_fields.png
"""

import argparse
import json
import os
import sys

import numpy as np

from ._api import _csv


def _read_csv(path):
    with open(path, "rb") as f:
        return _csv(f.read())


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(plt, fig, folder, name, written):
    path = os.path.join(folder, name)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)


def _profiles(plt, folder, written):
    names = sorted(n for n in os.listdir(folder)
                   if n.startswith("pressure_profile") and n.endswith(".csv"))
    if not names:
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, name in enumerate(names):
        p = _read_csv(os.path.join(folder, name))
        color = "C%d" % k
        level = name[len("pressure_profile"):-4].lstrip("_")
        tag = ("level %s: " % level) if level else ""
        ax.plot(p["r"], p["pressure_neighbour"], "-", color=color, label=tag + "toward a neighbour")
        ax.plot(p["r"], p["pressure_gap"], "-.", color=color, label=tag + "toward the gap")
        ax.plot(p["r"], p["pressure_isolated"], "--", color=color, lw=0.9,
                label=tag + "isolated indenter, same load")
    ax.set_xlabel("r")
    ax.set_ylabel("pressure p")
    ax.set_title("Pressure on a contact spot", fontsize=10)
    ax.legend(fontsize=7)
    _save(plt, fig, folder, "plot_profile.png", written)


def _comparison(plt, folder, written):
    path = os.path.join(folder, "profile_comparison.csv")
    if not os.path.isfile(path):
        return
    p = _read_csv(path)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, theta in enumerate(np.unique(p["theta"])):
        m = p["theta"] == theta
        ax.plot(p["r"][m], p["pressure_localization"][m], "-", color="C%d" % k,
                label="localization, theta = %.0f deg" % np.degrees(theta))
        ax.plot(p["r"][m][::4], p["pressure_fft"][m][::4], "o", ms=3, mfc="none",
                color="C%d" % k, label="exact (FFT), theta = %.0f deg" % np.degrees(theta))
    ax.set_xlabel("r")
    ax.set_ylabel("pressure p")
    ax.set_title("Both methods on one case", fontsize=10)
    ax.legend(fontsize=7)
    _save(plt, fig, folder, "plot_comparison.png", written)


def _quantity(folder):
    try:
        with open(os.path.join(folder, "sweep.json")) as f:
            return json.load(f).get("quantity")
    except OSError:
        return None


def _curve_axes(ax, curve, quantity, label="", color=None):
    radius = next((n for n in ("contact_radius", "mean_spot_radius", "mean_contact_radius")
                   if n in curve), "contact_radius")
    x = curve[quantity] if quantity in curve else np.arange(len(curve[radius]))
    panels = ((radius, "isolated_contact_radius"), ("max_pressure", "isolated_max_pressure"),
              ("contact_area_fraction", None))
    for a, (name, iso) in zip(ax, panels):
        if name not in curve:
            continue
        line, = a.plot(x, curve[name], "-", color=color, label=label or "periodic")
        if iso and iso in curve:
            a.plot(x, curve[iso], "--", color=line.get_color(), lw=0.9,
                   label=(label + ", " if label else "") + "isolated")
        if "fft_" + name in curve:
            a.plot(x, curve["fft_" + name], "o", ms=3, mfc="none", color=line.get_color(),
                   label=(label + ", " if label else "") + "exact (FFT)")
        a.set_xlabel(quantity or "point")
        a.set_ylabel(name.replace("_", " "))


def _levels(curve):
    """The levels m of a curve with per-level columns (contact_radius_m), in order."""
    levels = []
    while "contact_radius_%d" % (len(levels) + 1) in curve:
        levels.append(len(levels) + 1)
    return levels


def _sweep_json(folder):
    try:
        with open(os.path.join(folder, "sweep.json")) as f:
            return json.load(f)
    except OSError:
        return {}


def _level_curves(plt, folder, curve, written):
    """Several levels: every level's radius, load and peak against the load, each with its
    isolated indenter at its own load (dashed) and the load at which it enters (dotted)."""
    quantity = _quantity(folder)
    x = curve[quantity] if quantity in curve else np.arange(len(curve["contact_radius_1"]))
    entries = {e["level"]: e.get("entry_" + (quantity or ""))
               for e in _sweep_json(folder).get("entry_loads", [])}
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for m in _levels(curve):
        color = "C%d" % (m - 1)
        ax[0].plot(x, curve["contact_radius_%d" % m], "-", color=color, label="level %d" % m)
        if "isolated_contact_radius_%d" % m in curve:
            ax[0].plot(x, curve["isolated_contact_radius_%d" % m], "--", color=color, lw=0.9,
                       label="level %d, isolated at its load" % m)
        if "fft_contact_radius_%d" % m in curve:
            ax[0].plot(x, curve["fft_contact_radius_%d" % m], "o", ms=3, mfc="none", color=color,
                       label="level %d, exact (FFT)" % m)
        ax[1].plot(x, curve["load_per_indenter_%d" % m], "-", color=color, label="level %d" % m)
        ax[2].plot(x, curve["max_pressure_%d" % m], "-", color=color, label="level %d" % m)
        if "isolated_max_pressure_%d" % m in curve:
            ax[2].plot(x, curve["isolated_max_pressure_%d" % m], "--", color=color, lw=0.9)
        entry = entries.get(m)
        if entry is not None and entry > 0:
            for a in ax:
                a.axvline(entry, color=color, ls=":", lw=0.9)
    for a, name in zip(ax, ("contact radius of the level", "load per indenter of the level",
                            "peak pressure of the level")):
        a.set_xlabel(quantity or "point")
        a.set_ylabel(name)
    ax[0].legend(fontsize=7)
    fig.suptitle("Sweep of several levels (dashed: each level's isolated indenter at its own "
                 "load; dotted: where the level enters contact)", fontsize=10)
    _save(plt, fig, folder, "plot_curve.png", written)


def _curve(plt, folder, written):
    path = os.path.join(folder, "curve.csv")
    if not os.path.isfile(path):
        return
    curve = _read_csv(path)
    if _levels(curve):
        _level_curves(plt, folder, curve, written)
        return
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    _curve_axes(ax, curve, _quantity(folder))
    ax[0].legend(fontsize=7)
    dashed = "isolated_contact_radius" in curve
    fig.suptitle("Sweep" + (" (dashed: the isolated indenter under the same load)" if dashed
                            else ""), fontsize=10)
    _save(plt, fig, folder, "plot_curve.png", written)


def _family(plt, folder, written):
    path = os.path.join(folder, "runs.json")
    if not os.path.isfile(path):
        return
    with open(path) as f:
        runs = json.load(f)["runs"]
    curves = [(r, os.path.join(folder, r["folder"])) for r in runs]
    curves = [(r, d) for r, d in curves if os.path.isfile(os.path.join(d, "curve.csv"))]
    if not curves:
        return
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for k, (run, sub) in enumerate(curves):
        _curve_axes(ax, _read_csv(os.path.join(sub, "curve.csv")), _quantity(sub),
                    label=run["folder"], color="C%d" % k)
    ax[0].legend(fontsize=7)
    fig.suptitle("Family of runs (dashed: the isolated indenter)", fontsize=10)
    _save(plt, fig, folder, "plot_family.png", written)


def _stress_profiles(plt, folder, written):
    names = sorted(n for n in os.listdir(folder) if n.startswith("profile_") and
                   n.endswith(".csv") and n != "profile_comparison.csv")
    if not names:
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    for k, name in enumerate(names):
        p = _read_csv(os.path.join(folder, name))
        label = name[len("profile_"):-4].replace("_", " ")
        ax[0].plot(p["tau_max"], p["z"], color="C%d" % k, label=label)
        ax[1].plot(p["von_mises"], p["z"], color="C%d" % k, label=label)
    for a, name in zip(ax, ("tau_max", "von Mises")):
        a.invert_yaxis()
        a.set_xlabel(name)
        a.set_ylabel("depth z")
    ax[0].legend(fontsize=7)
    fig.suptitle("Stresses under the surface", fontsize=10)
    _save(plt, fig, folder, "plot_stress_profiles.png", written)


def _tiled(field, lx, ly, periods):
    nx, ny = field.shape
    x = (np.arange(nx * periods) + 0.5) * lx / nx
    y = (np.arange(ny * periods) + 0.5) * ly / ny
    return x, y, np.tile(field, (periods, periods))


def _summary(folder):
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            return json.load(f)
    except OSError:
        return {}


def _planes(plt, folder, written, periods):
    summary = _summary(folder)
    stress = summary.get("stress") or {}
    fields = stress.get("fields")
    cell = stress.get("cell")
    if not fields or not cell:
        return
    for plane in stress.get("planes") or []:
        path = os.path.join(folder, plane["npy"])
        if not os.path.isfile(path):
            continue
        data = np.load(path)
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.6))
        for a, name in zip(ax, ("tau_max", "von_mises")):
            x, y, f = _tiled(data[fields.index(name)], cell[0], cell[1], periods)
            im = a.pcolormesh(x, y, f.T, shading="auto", cmap="viridis")
            fig.colorbar(im, ax=a, shrink=0.8)
            a.set_aspect("equal")
            a.set_xlabel("x")
            a.set_ylabel("y")
            a.set_title("%s at z = %g" % (name.replace("_", " "), plane["z"]), fontsize=9)
        _save(plt, fig, folder, "plot_" + plane["npy"].replace(".npy", ".png"), written)


def _fields(plt, folder, written, periods):
    if not os.path.isfile(os.path.join(folder, "pressure.npy")):
        return
    cell = _summary(folder).get("cell") or {}
    lx, ly = cell.get("lx", 1.0), cell.get("ly", 1.0)
    names = [n for n in ("pressure", "gap") if os.path.isfile(os.path.join(folder, n + ".npy"))]
    fig, ax = plt.subplots(1, len(names), figsize=(5.5 * len(names), 4.6))
    ax = np.atleast_1d(ax)
    for a, name in zip(ax, names):
        x, y, f = _tiled(np.load(os.path.join(folder, name + ".npy")), lx, ly, periods)
        im = a.pcolormesh(x, y, f.T, shading="auto", cmap="magma" if name == "pressure" else "Blues")
        fig.colorbar(im, ax=a, shrink=0.8)
        a.set_aspect("equal")
        a.set_xlabel("x")
        a.set_ylabel("y")
        a.set_title("%s (%d x %d periods)" % (name, periods, periods), fontsize=9)
    _save(plt, fig, folder, "plot_fields.png", written)


def plot(folder, periods=2):
    """Draws every plot the files in ``folder`` allow; returns the PNG paths written."""
    if not os.path.isdir(folder):
        raise FileNotFoundError("%s: not a folder (give the --output folder of a run)" % folder)
    plt = _pyplot()
    written = []
    _profiles(plt, folder, written)
    _comparison(plt, folder, written)
    _curve(plt, folder, written)
    _family(plt, folder, written)
    _stress_profiles(plt, folder, written)
    _planes(plt, folder, written, periods)
    _fields(plt, folder, written, periods)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m pericontact.plot",
        description="Draws what a pericontact run wrote (profiles, curves, stress profiles and "
                    "maps, FFT fields) into PNG files beside the outputs.")
    parser.add_argument("folder", help="the run's output folder (pericontact ... --output DIR)")
    parser.add_argument("--periods", type=int, default=2,
                        help="periods of the cell drawn along each side of maps (default 2)")
    args = parser.parse_args(argv)
    if not 1 <= args.periods <= 20:
        parser.error("--periods = %d: must be 1 ... 20" % args.periods)
    try:
        written = plot(args.folder, args.periods)
    except FileNotFoundError as error:
        print("pericontact.plot: %s" % error, file=sys.stderr)
        return 2
    if not written:
        print("pericontact.plot: %s holds no pericontact output to plot" % args.folder,
              file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
