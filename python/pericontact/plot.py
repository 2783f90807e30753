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
- family.csv (a family of solve, compare or stress runs, --set KEY=V1,V2,...): each headline
  result against the first varied key, one curve per value of the others; a family of sweeps:
  every run's curve on one plot  -> plot_family.png
- profile_*.csv (stress): tau_max and von Mises against depth, the yield stress of [stress] and
  the depth where yield starts  -> plot_stress_profiles.png
- plane_K.npy (stress maps): tau_max and von Mises  -> plot_plane_K.png
- pressure.npy, gap.npy, displacement.npy, height.npy (FFT solve): every field written
  -> plot_fields.png, and the largest contact spot close up -> plot_largest_spot.png
- map.json, map.npy (design map): contours of the targets' results over the two keys, each
  target's boundary, the region where all hold hatched  -> plot_map.png
- design.json, samples.csv (design): each target's result against the varied key, the target,
  where all hold, the stretches beyond the model, the exact checks  -> plot_design.png

Axes carry the quantity's name and symbol, "[case units]" where it has the units of the case
file and none for the seed's dimensionless groups. Maps show one period (--periods N: N x N).
The PNG files are listed in the folder's manifest (.pericontact) as pericontact's own: the next
run into the folder replaces them with the rest.
"""

import argparse
import json
import os
import re
import sys

import numpy as np

from ._api import _csv

# ---------------------------------------------------------------------------------------------
# Axis labels: the quantity's name and symbol, "[case units]" for a dimensional one (the units
# of the case file: lengths, forces and pressures as it gives them), none for a dimensionless
# group (the seed's P', pbar', a/l, ...).

_LENGTH, _FORCE, _PRESSURE, _NONE = "length", "force", "pressure", None
_QUANTITIES = {
    "contact_radius": ("contact radius", "a", _LENGTH),
    "mean_contact_radius": ("mean contact radius", r"\bar a", _LENGTH),
    "mean_spot_radius": ("mean spot radius", r"\bar a", _LENGTH),
    "isolated_contact_radius": ("isolated indenter's contact radius", r"a_H", _LENGTH),
    "load_per_indenter": ("load per indenter", "P", _FORCE),
    "load_per_cell": ("load per cell", r"P_{cell}", _FORCE),
    "nominal_pressure": ("nominal pressure", r"\bar p", _PRESSURE),
    "max_pressure": ("peak pressure", r"p_{max}", _PRESSURE),
    "centre_pressure": ("pressure at the spot centre", r"p(0)", _PRESSURE),
    "mean_pressure": ("mean pressure on the spot", r"p_{mean}", _PRESSURE),
    "contact_area_fraction": ("real contact area fraction", r"A_r/A", _NONE),
    "approach": ("approach", r"\delta", _LENGTH),
    "mean_gap": ("mean gap", r"\bar g", _LENGTH),
    "spots_per_cell": ("contact spots per cell", "", _NONE),
    "P_prime": ("load", r"P' = \pi P/(2E^* R^2)", _NONE),
    "pbar_prime": ("nominal pressure", r"\bar p' = \pi \bar p/(2E^*)", _NONE),
    "p_max_prime": ("peak pressure", r"p'_{max} = \pi p_{max}/(2E^*)", _NONE),
    "a_over_l": ("contact density", "a/l", _NONE),
    "a_over_R": ("contact radius", "a/R", _NONE),
    "r": ("distance from the spot centre", "r", _LENGTH),
    "z": ("depth", "z", _LENGTH),
    "x": ("", "x", _LENGTH),
    "y": ("", "y", _LENGTH),
    "pressure": ("pressure", "p", _PRESSURE),
    "gap": ("gap", "g", _LENGTH),
    "displacement": ("surface displacement", "u_z", _LENGTH),
    "height": ("topography", "h", _LENGTH),
    "tau_max": ("principal shear stress", r"\tau_{max}", _PRESSURE),
    "tau_max_z": ("depth of the largest principal shear", r"z(\tau_{max})", _LENGTH),
    "von_mises": ("von Mises stress", r"\sigma_{vM}", _PRESSURE),
    "von_mises_z": ("depth of the largest von Mises stress", r"z(\sigma_{vM})", _LENGTH),
    "yield_nominal_pressure": ("nominal pressure at first yield", r"\bar p_Y", _PRESSURE),
    "error_contact_radius": ("estimated error of the radius", "", _NONE),
    "lattice.pitch": ("pitch", "l", _LENGTH),
    "indenter.radius": ("indenter radius", "R", _LENGTH),
    "material.contact_modulus": ("contact modulus", "E^*", _PRESSURE),
}
for _name in ("load_per_indenter", "nominal_pressure", "P_prime", "pbar_prime", "contact_radius",
              "approach", "load_per_cell"):
    _QUANTITIES["load." + _name] = _QUANTITIES[_name]


def _math(symbol):
    return "$%s$" % symbol if symbol else ""


def label(column):
    """An axis label for a column or case key: "peak pressure $p_{max}$ [case units]"."""
    suffix = ""
    m = re.fullmatch(r"(.+)_(\d+)", column)
    if column not in _QUANTITIES and m and m.group(1) in _QUANTITIES:
        column, suffix = m.group(1), " of level " + m.group(2)  # contact_radius_2
    for tail, what in (("_localization", ", localization"), ("_fft", ", exact (FFT)")):
        if column.endswith(tail) and column[:-len(tail)] in _QUANTITIES:
            column, suffix = column[:-len(tail)], what + suffix
    if column.endswith("_difference") and column[:-11] in _QUANTITIES:
        name = _QUANTITIES[column[:-11]][0]
        return "%s: localization against exact, relative" % name
    level = re.fullmatch(r"level\[(\d+)\]\.(\w+)", column)
    if column not in _QUANTITIES and level:
        return "level %s %s [case units]" % (level.group(1), level.group(2).replace("_", " "))
    if column not in _QUANTITIES:
        return column.replace("_", " ")
    name, symbol, dimension = _QUANTITIES[column]
    text = " ".join(t for t in (name + suffix, _math(symbol)) if t)
    return text + (" [case units]" if dimension else "")


# ---------------------------------------------------------------------------------------------
# The folder's manifest: the plots are pericontact's files, listed beside the run's own, so the
# next run into the folder replaces them with it.

_MANIFEST = ".pericontact"


def _manifest_of(folder):
    """(the manifest that lists ``folder``'s files, the folder's path relative to it), or
    (None, None) where no run of pericontact wrote the folder."""
    here, rel = os.path.abspath(folder), ""
    while True:
        path = os.path.join(here, _MANIFEST)
        if os.path.isfile(path):
            try:
                with open(path) as f:
                    files = json.load(f).get("files", [])
            except (OSError, ValueError, AttributeError):
                return None, None
            if not rel or any(name.startswith(rel + "/") for name in files):
                return path, rel
            return None, None
        parent = os.path.dirname(here)
        if parent == here:
            return None, None
        rel = os.path.basename(here) + ("/" + rel if rel else "")
        here = parent


def _record(folder, names):
    """Lists the plots ``names`` (in ``folder``) in the manifest of the run that wrote the
    folder (under "files", and under "plots"): they are replaced with the folder."""
    manifest, rel = _manifest_of(folder)
    if manifest is None or not names:
        return
    import fcntl
    # one writer at a time (two plots of one family's runs side by side): a lock on the folder
    # itself, which leaves no file behind
    folder_fd = os.open(os.path.dirname(manifest) or ".", os.O_RDONLY)
    try:
        fcntl.flock(folder_fd, fcntl.LOCK_EX)
        _update_manifest(manifest, rel, names)
    finally:
        os.close(folder_fd)


def _update_manifest(manifest, rel, names):
    with open(manifest) as f:
        content = json.load(f)
    for key in ("files", "plots"):
        listed = content.setdefault(key, [])
        for name in names:
            entry = (rel + "/" if rel else "") + name
            if entry not in listed:
                listed.append(entry)
    temporary = "%s.tmp-%d" % (manifest, os.getpid())
    with open(temporary, "w") as f:
        json.dump(content, f, indent=2)
        f.write("\n")
    os.replace(temporary, manifest)


def _read_csv(path):
    with open(path, "rb") as f:
        return _csv(f.read())


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(plt, fig, folder, name, written):
    """Saves the figure whole or not at all (written beside, then renamed into place)."""
    path = os.path.join(folder, name)
    temporary = os.path.join(folder, ".%s.tmp-%d.png" % (name, os.getpid()))
    titled = getattr(fig, "_suptitle", None) is not None  # room above the panels for it
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.12 / fig.get_figheight()) if titled else None)
    try:
        fig.savefig(temporary, dpi=120)
        os.replace(temporary, path)
    finally:
        plt.close(fig)
        if os.path.exists(temporary):
            os.remove(temporary)
    written.append(path)


def _profiles(plt, folder, written):
    names = sorted(n for n in os.listdir(folder)
                   if n.startswith("pressure_profile") and n.endswith(".csv"))
    if not names:
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k, name in enumerate(names):
        p = _read_csv(os.path.join(folder, name))
        color = "C%d" % k
        level = name[len("pressure_profile"):-4].lstrip("_")
        tag = ("level %s: " % level) if level else ""
        ax.plot(p["r"], p["pressure_neighbour"], "-", color=color, label=tag + "toward a neighbour")
        ax.plot(p["r"], p["pressure_gap"], "-.", color=color, label=tag + "toward the gap")
        ax.plot(p["r"], p["pressure_isolated"], "--", color=color, lw=0.9,
                label=tag + "isolated indenter, same load")
    ax.set_xlabel(label("r"))
    ax.set_ylabel(label("pressure"))
    ax.set_title("Pressure on a contact spot along two directions", fontsize=10)
    ax.legend(fontsize=7)
    _save(plt, fig, folder, "plot_profile.png", written)


def _comparison(plt, folder, written):
    path = os.path.join(folder, "profile_comparison.csv")
    if not os.path.isfile(path):
        return
    p = _read_csv(path)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k, theta in enumerate(np.unique(p["theta"])):
        m = p["theta"] == theta
        ax.plot(p["r"][m], p["pressure_localization"][m], "-", color="C%d" % k,
                label=r"localization, $\theta$ = %.0f°" % np.degrees(theta))
        ax.plot(p["r"][m][::4], p["pressure_fft"][m][::4], "o", ms=3, mfc="none",
                color="C%d" % k, label=r"exact (FFT), $\theta$ = %.0f°" % np.degrees(theta))
    ax.set_xlabel(label("r"))
    ax.set_ylabel(label("pressure"))
    ax.set_title("Pressure on a spot by both methods", fontsize=10)
    ax.legend(fontsize=7)
    _save(plt, fig, folder, "plot_comparison.png", written)


def _json(folder, name):
    try:
        with open(os.path.join(folder, name)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def _quantity(folder):
    return _json(folder, "sweep.json").get("quantity")


def _curve_axes(ax, curve, quantity, tag="", color=None):
    radius = next((n for n in ("contact_radius", "mean_spot_radius", "mean_contact_radius")
                   if n in curve), "contact_radius")
    x = curve[quantity] if quantity in curve else np.arange(len(curve[radius]))
    panels = ((radius, "isolated_contact_radius"), ("max_pressure", "isolated_max_pressure"),
              ("contact_area_fraction", None))
    for a, (name, iso) in zip(ax, panels):
        if name not in curve:
            continue
        line, = a.plot(x, curve[name], "-", color=color, label=tag or "periodic array")
        if iso and iso in curve:
            a.plot(x, curve[iso], "--", color=line.get_color(), lw=0.9,
                   label=(tag + ", " if tag else "") + "isolated indenter")
        if "fft_" + name in curve:
            a.plot(x, curve["fft_" + name], "o", ms=3, mfc="none", color=line.get_color(),
                   label=(tag + ", " if tag else "") + "exact (FFT)")
        a.set_xlabel(label(quantity) if quantity else "point")
        a.set_ylabel(label(name))


def _levels(curve):
    """The levels m of a curve with per-level columns (contact_radius_m), in order."""
    levels = []
    while "contact_radius_%d" % (len(levels) + 1) in curve:
        levels.append(len(levels) + 1)
    return levels


def _level_curves(plt, folder, curve, written):
    """Several levels: every level's radius, load and peak against the load, each with its
    isolated indenter at its own load (dashed) and the load at which it enters (dotted)."""
    quantity = _quantity(folder)
    x = curve[quantity] if quantity in curve else np.arange(len(curve["contact_radius_1"]))
    entries = {e["level"]: e.get("entry_" + (quantity or ""))
               for e in _json(folder, "sweep.json").get("entry_loads", [])}
    fig, ax = plt.subplots(1, 3, figsize=(13.5, 4.4))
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
    for a, name in zip(ax, ("contact_radius", "load_per_indenter", "max_pressure")):
        a.set_xlabel(label(quantity) if quantity else "point")
        a.set_ylabel(label(name).replace(" $", " of each level $", 1))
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
    fig, ax = plt.subplots(1, 3, figsize=(13.5, 4.4))
    _curve_axes(ax, curve, _quantity(folder))
    ax[0].legend(fontsize=7)
    dashed = "isolated_contact_radius" in curve
    fig.suptitle("Sweep" + (" (dashed: the isolated indenter under the same load)" if dashed
                            else ""), fontsize=10)
    _save(plt, fig, folder, "plot_curve.png", written)


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _family_table(plt, folder, written):
    """family.csv of solve, compare or stress runs: each headline result against the first
    varied key, one curve per value of the other keys (failed runs left out)."""
    path = os.path.join(folder, "family.csv")
    runs = _json(folder, "runs.json")
    if not os.path.isfile(path) or not runs:
        return
    import csv
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    header = list(rows[0].keys())
    keys = header[:header.index("status")]
    results = [c for c in header[header.index("folder") + 1:]
               if c not in ("points", "beyond_model", "not_converged", "spots_per_cell",
                            "error_contact_radius", "tau_max_z", "von_mises_z")
               and not c.startswith("in_contact_")]
    if not keys or not results:
        return  # a family of sweeps: its curves are plot_family.png
    varied, others = keys[0], keys[1:]
    xs = [_number(r[varied]) for r in rows]
    numeric = all(v is not None for v in xs)
    categories = list(dict.fromkeys(r[varied] for r in rows))
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    # the results that some run has and that vary (a constant one, as the load a family of
    # loads keeps, is named in the title), at most nine panels
    constant, shown = [], []
    for c in results:
        values = np.array([_number(r[c]) for r in rows if _number(r[c]) is not None])
        values = values[np.isfinite(values)]
        if not len(values):
            continue
        if np.ptp(values) <= 1e-9 * np.max(np.abs(values)):
            constant.append("%s = %.4g" % (c, values[0]))
        else:
            shown.append(c)
    # with levels: each level's radius, then peak, then load, after the cell's results (the
    # mean load over the basis says little there)
    per_level = lambda c: re.fullmatch(r"(contact_radius|max_pressure|load_per_indenter)_(\d+)",
                                       c)
    if any(per_level(c) for c in shown):
        order = {"contact_radius": 0, "max_pressure": 1, "load_per_indenter": 2}
        levels = sorted((c for c in shown if per_level(c)),
                        key=lambda c: (order[per_level(c).group(1)], int(per_level(c).group(2))))
        shown = [c for c in shown if not per_level(c) and c != "load_per_indenter"] + levels
    shown = shown[:12]
    if not shown:
        return
    cols = min(3, len(shown))
    nrows = (len(shown) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.6 * nrows), squeeze=False)
    for a, name in zip(axes.flat, shown):
        for k, (group, members) in enumerate(groups.items()):
            members = sorted(members, key=lambda r: (_number(r[varied]) if numeric
                                                     else categories.index(r[varied])))
            x = [(_number(r[varied]) if numeric else categories.index(r[varied]))
                 for r in members]
            y = [_number(r[name]) if r["status"] in ("ok", "not_converged") else np.nan
                 for r in members]
            tag = ", ".join("%s = %s" % (key, v) for key, v in zip(others, group))
            a.plot(x, y, "-o", ms=3, color="C%d" % (k % 10), label=tag or None)
            lost = [xv for xv, r in zip(x, members) if r["status"] == "beyond_model"]
            if lost:
                a.plot(lost, [np.nan] * len(lost))
                for xv in lost:
                    a.axvline(xv, color="C%d" % (k % 10), ls=":", lw=0.8)
        if not numeric:
            a.set_xticks(range(len(categories)))
            a.set_xticklabels(categories, rotation=30, fontsize=7)
        a.set_xlabel(label(varied))
        a.set_ylabel(label(name), fontsize=8)
    for a in list(axes.flat)[len(shown):]:
        a.set_visible(False)
    if others:
        axes.flat[0].legend(fontsize=7)
    beyond = sum(r["status"] == "beyond_model" for r in rows)
    failed = sum(r["status"] in ("input_error", "failed") for r in rows)
    note = []
    if beyond:
        note.append("dotted: %d run(s) beyond the localization model" % beyond)
    if failed:
        note.append("%d run(s) failed" % failed)
    if constant:
        note.append("the same in every run: " + ", ".join(constant[:3]))
    fig.suptitle("Family of %d runs against %s%s" % (len(rows), varied,
                                                     (" (" + "; ".join(note) + ")") if note
                                                     else ""), fontsize=10)
    _save(plt, fig, folder, "plot_family.png", written)


def _family(plt, folder, written):
    """A family of sweeps: every run's curve on one plot."""
    runs = _json(folder, "runs.json").get("runs")
    if not runs:
        return
    curves = [(r, os.path.join(folder, r["folder"])) for r in runs]
    curves = [(r, d) for r, d in curves if os.path.isfile(os.path.join(d, "curve.csv"))]
    if not curves:
        return
    fig, ax = plt.subplots(1, 3, figsize=(13.5, 4.4))
    for k, (run, sub) in enumerate(curves):
        _curve_axes(ax, _read_csv(os.path.join(sub, "curve.csv")), _quantity(sub),
                    tag=run["folder"].replace("/", ", "), color="C%d" % (k % 10))
    ax[0].legend(fontsize=7)
    fig.suptitle("Family of sweeps (dashed: the isolated indenter)", fontsize=10)
    _save(plt, fig, folder, "plot_family.png", written)


def _stress_profiles(plt, folder, written):
    names = sorted(n for n in os.listdir(folder) if n.startswith("profile_") and
                   n.endswith(".csv") and n != "profile_comparison.csv")
    if not names:
        return
    summary = _json(folder, "summary.json")
    stress = summary.get("stress") or {}
    coating = (summary.get("input") or {}).get("coating")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.6))
    if coating:
        # the coating's interface with the substrate, where sigma_xx and sigma_yy jump
        for a in ax:
            a.axhline(coating["thickness"], color="0.4", ls="--", lw=0.8,
                      label="coating/substrate: z = %.4g" % coating["thickness"])
    for k, name in enumerate(names):
        p = _read_csv(os.path.join(folder, name))
        tag = name[len("profile_"):-4].replace("_", " ")
        ax[0].plot(p["tau_max"], p["z"], color="C%d" % k, label=tag)
        ax[1].plot(p["von_mises"], p["z"], color="C%d" % k, label=tag)
    yield_stress = stress.get("yield_stress")
    criterion = stress.get("criterion", "von_mises")
    if yield_stress:
        # The criterion's limit on its own measure: Tresca tau_max = Y/2, von Mises = Y.
        a = ax[0] if criterion == "tresca" else ax[1]
        limit = yield_stress / 2 if criterion == "tresca" else yield_stress
        a.axvline(limit, color="k", ls="--", lw=0.9,
                  label="yield: %s = %.4g" % ("Y/2" if criterion == "tresca" else "Y", limit))
    onset = stress.get("yield_onset")
    if onset and onset.get("nominal_pressure") is not None:
        for a in ax:
            a.axhline(onset["z"], color="tab:red", ls=":", lw=0.9,
                      label=r"first yield: z = %.3g, at $\bar p$ = %.4g" %
                      (onset["z"], onset["nominal_pressure"]))
    for a, name in zip(ax, ("tau_max", "von_mises")):
        a.invert_yaxis()
        a.set_xlabel(label(name))
        a.set_ylabel(label("z"))
        a.legend(fontsize=7)
    pbar = stress.get("nominal_pressure")
    friction = stress.get("friction") or {}
    sliding = ""
    if friction.get("coefficient"):
        sliding = r", sliding with $\mu$ = %g along %g° from x" % (
            friction["coefficient"], friction.get("direction", 0.0))
    fig.suptitle("Stresses under the surface" +
                 (r" at $\bar p$ = %.4g [case units]" % pbar if pbar else "") + sliding,
                 fontsize=10)
    _save(plt, fig, folder, "plot_stress_profiles.png", written)


def _tiled(field, lx, ly, periods):
    nx, ny = field.shape
    x = (np.arange(nx * periods) + 0.5) * lx / nx
    y = (np.arange(ny * periods) + 0.5) * ly / ny
    return x, y, np.tile(field, (periods, periods))


def _planes(plt, folder, written, periods):
    stress = _json(folder, "summary.json").get("stress") or {}
    fields = stress.get("fields")
    cell = stress.get("cell")
    if not fields or not cell:
        return
    for plane in stress.get("planes") or []:
        path = os.path.join(folder, plane["npy"])
        if not os.path.isfile(path):
            continue
        data = np.load(path)
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.8))
        for a, name in zip(ax, ("tau_max", "von_mises")):
            x, y, f = _tiled(data[fields.index(name)], cell[0], cell[1], periods)
            im = a.pcolormesh(x, y, f.T, shading="auto", cmap="viridis")
            fig.colorbar(im, ax=a, shrink=0.8, label=label(name))
            a.set_aspect("equal")
            a.set_xlabel(label("x"))
            a.set_ylabel(label("y"))
            a.set_title("%s at depth z = %g" % (_QUANTITIES[name][0], plane["z"]), fontsize=9)
        _save(plt, fig, folder, "plot_" + plane["npy"].replace(".npy", ".png"), written)


_FIELD_MAPS = {"pressure": "magma", "gap": "Blues", "displacement": "viridis",
               "height": "terrain"}


def _largest_spot(folder, pressure, lx, ly):
    """(x, y, radius) of the largest contact spot (spots.csv's first row; its pressure peak
    where the spot wraps round the cell), or None."""
    path = os.path.join(folder, "spots.csv")
    nx, ny = pressure.shape
    if os.path.isfile(path):
        spots = _read_csv(path)
        if len(spots.get("equivalent_radius", [])):
            radius = float(spots["equivalent_radius"][0])
            x, y = float(spots["centroid_x"][0]), float(spots["centroid_y"][0])
            if not (np.isfinite(x) and np.isfinite(y)):
                i, j = np.unravel_index(np.argmax(pressure), pressure.shape)
                x, y = (i + 0.5) * lx / nx, (j + 0.5) * ly / ny
            return x, y, radius
    if pressure.max() <= 0:
        return None
    i, j = np.unravel_index(np.argmax(pressure), pressure.shape)
    return (i + 0.5) * lx / nx, (j + 0.5) * ly / ny, np.sqrt((pressure > 0).sum() * lx * ly /
                                                             (nx * ny) / np.pi)


def _fields(plt, folder, written, periods):
    if not os.path.isfile(os.path.join(folder, "pressure.npy")):
        return
    cell = _json(folder, "summary.json").get("cell") or {}
    lx, ly = cell.get("lx", 1.0), cell.get("ly", 1.0)
    names = [n for n in ("pressure", "gap", "displacement", "height")
             if os.path.isfile(os.path.join(folder, n + ".npy"))]
    pressure = np.load(os.path.join(folder, "pressure.npy"))
    cols = 2 if len(names) > 1 else 1
    rows = (len(names) + cols - 1) // cols
    fig, ax = plt.subplots(rows, cols, figsize=(5.6 * cols, 4.6 * rows), squeeze=False)
    for a, name in zip(ax.flat, names):
        x, y, f = _tiled(np.load(os.path.join(folder, name + ".npy")), lx, ly, periods)
        im = a.pcolormesh(x, y, f.T, shading="auto", cmap=_FIELD_MAPS[name])
        fig.colorbar(im, ax=a, shrink=0.8, label=label(name))
        a.set_aspect("equal")
        a.set_xlabel(label("x"))
        a.set_ylabel(label("y"))
        period = "one period" if periods == 1 else "%d x %d periods" % (periods, periods)
        a.set_title("%s (%s)" % (_QUANTITIES[name][0], period), fontsize=9)
    for a in list(ax.flat)[len(names):]:
        a.set_visible(False)
    _save(plt, fig, folder, "plot_fields.png", written)
    spot = _largest_spot(folder, pressure, lx, ly)
    if spot is None:
        return
    # The largest spot close up: the pressure around it (the cell wrapped round), its edge.
    x0, y0, radius = spot
    nx, ny = pressure.shape
    dx, dy = lx / nx, ly / ny
    half = max(2.0 * radius, 8 * max(dx, dy))
    ci, cj = int(x0 / dx), int(y0 / dy)
    hi, hj = min(int(np.ceil(half / dx)), nx // 2), min(int(np.ceil(half / dy)), ny // 2)
    ii = np.arange(ci - hi, ci + hi + 1)
    jj = np.arange(cj - hj, cj + hj + 1)
    window = pressure[np.ix_(ii % nx, jj % ny)]
    xs, ys = (ii + 0.5) * dx, (jj + 0.5) * dy
    fig, a = plt.subplots(figsize=(6, 5))
    im = a.pcolormesh(xs, ys, window.T, shading="auto", cmap="magma")
    fig.colorbar(im, ax=a, shrink=0.85, label=label("pressure"))
    if window.max() > 0:
        a.contour(xs, ys, (window > 0).T.astype(float), levels=[0.5], colors="c",
                  linewidths=0.8)
    a.set_aspect("equal")
    a.set_xlabel(label("x"))
    a.set_ylabel(label("y"))
    a.set_title("The largest contact spot: equivalent radius %.3g [case units]\n"
                "(cyan: the edges of the contact; the cell wraps round)" % radius, fontsize=9)
    _save(plt, fig, folder, "plot_largest_spot.png", written)


def _design_map(plt, folder, written):
    """A design map (map.json, map.npy): contours of the targets' results (or of the radius,
    the area fraction and the peak pressure), each target's boundary drawn, the region where
    every target holds shaded, the points beyond the model grey."""
    meta = _json(folder, "map.json")
    path = os.path.join(folder, "map.npy")
    if not meta or not os.path.isfile(path):
        return
    data = np.load(path)
    names = meta["results"]
    (ax_x, ax_y) = meta["axes"]
    x, y = np.array(ax_x["values"]), np.array(ax_y["values"])
    targets = meta.get("targets", [])
    shown = list(dict.fromkeys(t["result"] for t in targets if t["result"] in names))
    for default in ("contact_radius", "mean_contact_radius", "contact_area_fraction",
                    "max_pressure"):
        if len(shown) < 3 and default in names and default not in shown:
            shown.append(default)
    if not shown:
        return
    feasible = None
    if targets:
        feasible = np.ones(data.shape[1:], dtype=bool)
        for t in targets:
            v = data[names.index(t["result"])]
            with np.errstate(invalid="ignore"):
                holds = {"<=": v <= t["value"], ">=": v >= t["value"],
                         "=": np.isclose(v, t["value"], rtol=1e-3)}[t["relation"]]
            feasible &= holds
    fig, axes = plt.subplots(1, len(shown), figsize=(5.4 * len(shown), 4.6), squeeze=False)
    for a, name in zip(axes.flat, shown):
        v = np.ma.masked_invalid(data[names.index(name)])
        a.set_facecolor("0.85")  # no result: beyond the model (or not converged)
        filled = a.contourf(x, y, v.T, levels=14, cmap="viridis")
        fig.colorbar(filled, ax=a, shrink=0.85, label=label(name))
        from matplotlib.lines import Line2D
        handles = []
        for k, t in enumerate(targets):
            w = np.ma.masked_invalid(data[names.index(t["result"])])
            color, style = ("red", "white", "orange", "magenta")[k % 4], ("-", "--", "-.", ":")[k % 4]
            if np.nanmin(w) < t["value"] < np.nanmax(w):
                a.contour(x, y, w.T, levels=[t["value"]], colors=color, linewidths=1.8,
                          linestyles=style)
            handles.append(Line2D([], [], color=color, ls=style, lw=1.8, label=t["text"]))
        if handles:
            a.legend(handles=handles, fontsize=7, loc="upper right", framealpha=0.8)
        if feasible is not None and feasible.any():
            a.contourf(x, y, feasible.T.astype(float), levels=[0.5, 1.5], colors="none",
                       hatches=["//"])
        a.set_xlabel(label(ax_x["key"]))
        a.set_ylabel(label(ax_y["key"]))
        a.set_title(label(name).split(" [")[0], fontsize=9)
    note = "; hatched: every target holds" if feasible is not None else ""
    fig.suptitle("Design map by the %s method (%d points; grey: no result, beyond the model%s)"
                 % (meta.get("method", "?"), meta.get("points", 0), note), fontsize=10)
    _save(plt, fig, folder, "plot_map.png", written)


def _design(plt, folder, written):
    """A design (design.json, samples.csv): each target's result against the varied key, the
    target's value, the stretches where all hold shaded, those beyond the model grey, and the
    exact method's checks as markers."""
    d = _json(folder, "design.json")
    path = os.path.join(folder, "samples.csv")
    if not d or not os.path.isfile(path):
        return
    samples = _read_csv(path)
    key = d["key"]
    x = samples[key]
    targets = d["targets"]
    fig, axes = plt.subplots(1, len(targets), figsize=(max(7.5, 5.6 * len(targets)), 4.4),
                             squeeze=False)
    for a, t in zip(axes.flat, targets):
        a.plot(x, samples[t["result"]], "-o", ms=3, color="C0",
               label="%s method, samples" % d["method"])
        a.axhline(t["value"], color="k", ls="--", lw=0.9, label=t["text"])
        for f in d["feasible"]:
            a.axvspan(f["from"], f["to"], color="tab:green", alpha=0.15, lw=0)
        for r in d["roots"]:
            a.axvline(r, color="tab:green", lw=1.2)
        for b in d["beyond_model"]:
            a.axvspan(b["from"], b["to"], color="0.8", alpha=0.6, lw=0)
        for c in d["checks"]:
            v = (c["exact"].get("values") or {}).get(t["result"])
            if v is not None:
                a.plot(c["x"], v, "s", ms=6, mfc="none", color="tab:red")
        a.set_xlabel(label(key))
        a.set_ylabel(label(t["result"]))
        a.legend(fontsize=7)
    met = "met" if d["met"] else "NOT met"
    fig.suptitle("Design over %s: %s\ngreen: where every target holds; grey: beyond the model;\n"
                 "red squares: the exact method's checks" % (key, met), fontsize=9)
    _save(plt, fig, folder, "plot_design.png", written)


def plot(folder, periods=1):
    """Draws every plot the files in ``folder`` allow, lists them in the folder's manifest
    (so that the next run into the folder replaces them with its own files) and returns the
    PNG paths written. A case's folder (out/<case>, holding the commands' folders) draws each
    command's folder."""
    if not os.path.isdir(folder):
        raise FileNotFoundError("%s: not a folder (give the --output folder of a run)" % folder)
    plt = _pyplot()
    written = []
    try:
        _profiles(plt, folder, written)
        _comparison(plt, folder, written)
        _curve(plt, folder, written)
        _family_table(plt, folder, written)
        if not any(w.endswith("plot_family.png") for w in written):
            _family(plt, folder, written)
        _stress_profiles(plt, folder, written)
        _planes(plt, folder, written, periods)
        _fields(plt, folder, written, periods)
        _design_map(plt, folder, written)
        _design(plt, folder, written)
    finally:
        # what was drawn is listed even where a later plot failed
        _record(folder, [os.path.basename(w) for w in written])
    if not written and not os.path.isfile(os.path.join(folder, _MANIFEST)):
        # a case's folder (out/<case>): the commands' folders in it, each drawn
        for name in sorted(os.listdir(folder)):
            sub = os.path.join(folder, name)
            if os.path.isfile(os.path.join(sub, _MANIFEST)):
                written += plot(sub, periods)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m pericontact.plot",
        description="Draws what a pericontact run wrote (profiles, curves, a family's table, "
                    "stress profiles and maps, FFT fields and the largest spot) into PNG files "
                    "beside the outputs, listed in the folder's manifest: the next run into "
                    "the folder replaces them with its own files.")
    parser.add_argument("folder", help="the run's output folder (pericontact ... --output DIR)")
    parser.add_argument("--periods", type=int, default=1,
                        help="periods of the cell drawn along each side of maps (default 1)")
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
