"""The seed paper's figures (Goryacheva, *The periodic contact problem for an elastic
half-space*, Figs. 3-8) and an applicability map of the simple models, computed by pericontact.

    python3 -m pericontact.figures --output DIR [--only fig4,fig5] [--quiet]

Each figure is a PNG with its data as CSV beside it (fig3.png, fig3.csv, ...), in the seed's
dimensionless groups: rho = r/R, p' = pi p / (2 E*), pbar' = pi pbar / (2 E*), a' = a/R,
l' = l/R, z/R (spheres of radius R = 1, E* = 1). Hertz is dashed where the seed has it; the
localization method is drawn solid and the exact FFT solution with markers where both apply.

applicability.png / applicability.csv: over a/l, how far Hertz per asperity and the
nominal-pressure model (the localization method with no neighbour shell, n = 0) are from the
exact periodic solution in the spot area, the peak pressure and the largest principal shear
stress, with the seed's 2.5 % and 15 % remarks marked.
"""

import argparse
import csv
import math
import os
import sys
import time

import numpy as np

from . import _api as pc
from .plot import _pyplot

SQRT3 = math.sqrt(3.0)
NU = 0.3


def _sphere_case(pitch, load_key, load_value, **solver):
    tables = {
        "material": {"indenter_E": 2.0 * (1.0 - NU ** 2), "indenter_nu": NU,
                     "halfspace_E": 2.0 * (1.0 - NU ** 2), "halfspace_nu": NU},
        "lattice": {"kind": "hexagonal", "pitch": float(pitch)},
        "indenter": {"shape": "sphere", "radius": 1.0},
        "load": {load_key: float(load_value)},
    }
    if solver:
        tables["solver"] = dict(solver)
    return pc.Case(tables, source="<figure>")


def _write_csv(path, columns):
    """Columns of equal or unequal length (shorter ones padded with empty cells)."""
    names = list(columns)
    length = max(len(v) for v in columns.values())
    with open(path, "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(names)
        for k in range(length):
            row = []
            for name in names:
                column = columns[name]
                if k < len(column):
                    v = column[k]
                    row.append(("%.10g" % v) if isinstance(v, (float, np.floating)) else v)
                else:
                    row.append("")
            writer.writerow(row)


def _profiles(result):
    """Localization profiles: rho, p' toward the neighbour and toward the gap, Hertz's p'."""
    p = result.profile()
    k = math.pi / 2.0
    return p["r"], k * p["pressure_neighbour"], k * p["pressure_gap"], k * p["pressure_isolated"]


def _fft_lines(comparison):
    """The FFT pressure along the two radial lines of profile_comparison.csv: {theta: (r, p')}."""
    table = pc._csv(comparison.files()["profile_comparison.csv"])
    lines = {}
    for theta in np.unique(table["theta"]):
        mask = table["theta"] == theta
        lines[float(theta)] = (table["r"][mask], math.pi / 2.0 * table["pressure_fft"][mask])
    return lines


# ---------------------------------------------------------------------------------------------

def fig3(out, plt):
    """Pressure for a' = 0.1, l' = 0.2 (a/l at the model's limit) with n = 0, 1, 2 shells."""
    data = {}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    a = 0.0999  # a/l = 0.4995: just inside the localization model (a/l = 0.5 is its limit)
    load = None
    for n, style in ((0, ":"), (1, "-"), (2, "--"), (3, "-.")):
        r = pc.solve(_sphere_case(0.2, "contact_radius", a, rings=n))
        rho, pn, pg, ph = _profiles(r)
        data["rho_n%d" % n] = rho
        data["p_neighbour_n%d" % n] = pn
        data["p_gap_n%d" % n] = pg
        data["P_prime_n%d" % n] = [math.pi / 2 * r.load_per_indenter]
        ax.plot(rho, pn, "k" + style, label="n = %d, toward a neighbour" % n)
        if n in (1, 2):
            ax.plot(rho, pg, style, color="tab:blue", label="n = %d, toward the gap" % n)
        if n == 1:
            load = r.load_per_indenter
            data["p_hertz"] = ph
    c = pc.compare(_sphere_case(0.2, "load_per_indenter", load, rings=1))
    for k, (theta, (rho, p)) in enumerate(sorted(_fft_lines(c).items())):
        data["rho_fft_%d" % k], data["p_fft_%d" % k] = rho, p
        ax.plot(rho[::6], p[::6], "o", ms=3, mfc="none",
                color="k" if k == 0 else "tab:blue", label="exact (FFT), theta = %.0f deg"
                % math.degrees(theta))
    ax.plot(data["rho_n1"], data["p_hertz"], "--", color="gray", label="Hertz, same load")
    ax.set_xlabel(r"$\rho = r/R$")
    ax.set_ylabel(r"$p' = \pi p / (2E^*)$")
    ax.set_title("Fig. 3: a' = 0.1, l' = 0.2 (a/l = 0.4995), shells n = 0 ... 3", fontsize=10)
    ax.legend(fontsize=7)
    return fig, data


def fig4(out, plt):
    """Pressure under one indenter at P' = 0.0044 for l' = 1, 0.25, 0.2, with Hertz."""
    data = {}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    colors = {1.0: "tab:green", 0.25: "tab:blue", 0.2: "tab:red"}
    summary = {"l_prime": [], "a_over_l": [], "a_over_l_fft": [], "p_max_prime": []}
    for curve, pitch in enumerate((1.0, 0.25, 0.2), start=1):
        c = pc.compare(_sphere_case(pitch, "P_prime", 0.0044))
        rho, pn, pg, ph = _profiles(c.localization)
        color = colors[pitch]
        data["rho_%d" % curve], data["p_neighbour_%d" % curve] = rho, pn
        data["p_gap_%d" % curve], data["p_hertz_%d" % curve] = pg, ph
        a_l = c.localization.dimensionless["a_over_l"]
        ax.plot(rho, pn, "-", color=color,
                label="%d: l' = %g, a/l = %.3f" % (curve, pitch, a_l))
        ax.plot(rho, pg, "-.", color=color, lw=0.8)
        lines = sorted(_fft_lines(c).items())
        rho_f, p_f = lines[0][1]
        data["rho_fft_%d" % curve], data["p_fft_%d" % curve] = rho_f, p_f
        ax.plot(rho_f[::5], p_f[::5], "o", ms=3, mfc="none", color=color)
        summary["l_prime"].append(pitch)
        summary["a_over_l"].append(a_l)
        summary["a_over_l_fft"].append(c.fft.dimensionless["a_over_l"])
        summary["p_max_prime"].append(c.localization.dimensionless["p_max_prime"])
    ax.plot(data["rho_1"], data["p_hertz_1"], "k--", label="Hertz (P' = 0.0044)")
    ax.set_xlabel(r"$\rho = r/R$")
    ax.set_ylabel(r"$p' = \pi p / (2E^*)$")
    ax.set_title("Fig. 4: P' = 0.0044; solid toward a neighbour, dash-dot toward the gap,"
                 "\no exact (FFT)", fontsize=9)
    ax.legend(fontsize=8)
    data.update(summary)
    return fig, data


def fig5(out, plt):
    """Contact radius a' against pbar' for l' = 1, 0.5, 0.2, with Hertz dashed."""
    data = {}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    pbar = np.linspace(0.005, 0.15, 59)
    colors = ("tab:green", "tab:blue", "tab:red")
    for curve, (pitch, color) in enumerate(zip((1.0, 0.5, 0.2), colors), start=1):
        case = _sphere_case(pitch, "pbar_prime", 0.05)
        s = pc.sweep(case, "pbar_prime", pbar)
        for name in ("pbar_prime", "a_over_R", "hertz_a_over_R", "a_over_l",
                     "relative_difference_contact_area", "relative_difference_contact_radius"):
            data["%s_%d" % (name, curve)] = s[name]
        # Hertz's area error relative to the periodic area, and relative to Hertz's own (the
        # seed's "error of Hertz's theory" may mean either).
        d = s["relative_difference_contact_area"]
        data["hertz_area_error_over_periodic_%d" % curve] = d
        data["hertz_area_error_over_hertz_%d" % curve] = d / (1.0 + d)
        data["hertz_a_over_l_%d" % curve] = s["hertz_a_over_R"] / pitch
        ax.plot(pbar, s["a_over_R"], "-", color=color, label="%d: l' = %g" % (curve, pitch))
        ax.plot(pbar, s["hertz_a_over_R"], "--", color=color, lw=0.9)
        exact = pc.sweep(case, "pbar_prime", pbar[4::12], method="fft", points_per_radius=24,
                         target_error=0)
        data["pbar_prime_fft_%d" % curve] = pbar[4::12]
        data["a_over_R_fft_%d" % curve] = exact["a_over_R"]
        ax.plot(pbar[4::12], exact["a_over_R"], "o", ms=4, mfc="none", color=color)
    ax.set_xlabel(r"$\bar p' = \pi \bar p / (2E^*)$")
    ax.set_ylabel(r"$a' = a/R$")
    ax.set_title("Fig. 5: spot radius; dashed Hertz, o exact (FFT)", fontsize=10)
    ax.legend(fontsize=8)
    return fig, data


def fig6(out, plt, source_dir):
    """Three levels (0, -0.014 R, -0.037 R), P' = 0.059 per cell, l' = 1: pressure per level."""
    data = {}
    case = pc.Case.from_file(os.path.join(source_dir, "seed_fig6.toml")) if source_dir else None
    if case is None:
        case = pc.Case({
            "material": {"contact_modulus": 1.0},
            "lattice": {"kind": "hexagonal", "pitch": 1.0},
            "indenter": {"shape": "sphere", "radius": 1.0},
            "level": [{"height": 0.0}, {"height": -0.014}, {"height": -0.037}],
            "load": {"P_prime": 0.059}}, source="<figure>")
    c = pc.compare(case)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    colors = ("tab:green", "tab:blue", "tab:red")
    fft_levels = c.fft.levels
    for m in range(1, case.levels + 1):
        p = c.localization.profile(m)
        color = colors[(m - 1) % 3]
        k = math.pi / 2.0
        data["rho_%d" % m] = p["r"]
        # through the level's own peak, so that the curve reaches the peak the summary reports
        data["p_%d" % m] = k * p["pressure_peak"]
        data["p_hertz_%d" % m] = k * p["pressure_isolated"]
        ax.plot(p["r"], k * p["pressure_peak"], "-", color=color,
                label="%d: h%d" % (m, m))
        ax.plot(p["r"], k * p["pressure_isolated"], "--", color=color, lw=0.9)
        f = fft_levels[m - 1]
        data["a_fft_%d" % m] = [f["contact_radius"]]
        data["p_max_fft_%d" % m] = [k * f["max_pressure"]]
        ax.plot([f["contact_radius"]], [0.0], "|", ms=12, color=color)
        ax.plot([0.0], [k * f["max_pressure"]], "o", ms=4, mfc="none", color=color)
    ax.set_xlabel(r"$\rho = r/R$")
    ax.set_ylabel(r"$p' = \pi p / (2E^*)$")
    ax.set_title("Fig. 6: three levels, (h1-h2)/R = 0.014, (h1-h3)/R = 0.037, P' = 0.059,"
                 " l' = 1\nthrough each level's peak; dashed Hertz at the level's load;"
                 " o | exact peak and radius",
                 fontsize=8)
    ax.legend(fontsize=8)
    return fig, data


def fig7(out, plt):
    """tau_max / pbar against z/R at pbar' = 0.12 for l' = 1 and 0.5, through Oz and O'z."""
    data = {}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    pbar_prime = 0.12
    for curve, (pitch, color) in enumerate(((1.0, "tab:green"), (0.5, "tab:blue")), start=1):
        case = _sphere_case(pitch, "pbar_prime", pbar_prime)
        for method, style in (("localization", "-"), ("fft", "o")):
            st = pc.stress(case, method=method, max_depth=1.0, points=81)
            pbar = st.solution.nominal_pressure
            for axis, mark in (("spot_centre", ""), ("gap_centre", "'")):
                prof = st.profiles[axis]
                key = "%s_%d%s" % (method, curve, "prime" if mark else "")
                data["z_" + key] = prof["z"]
                data["tau_max_over_pbar_" + key] = prof["tau_max"] / pbar
                if method == "localization":
                    ax.plot(prof["z"], prof["tau_max"] / pbar, "-" if not mark else "-.",
                            color=color,
                            label="%d%s: l' = %g, a' = %.2f" % (curve, mark, pitch,
                                                               st.solution.contact_radius))
                else:
                    _exact_points(ax, prof["z"], prof["tau_max"] / pbar, color)
            data["a_prime_%s_%d" % (method, curve)] = [st.solution.contact_radius]
    ax.set_xlabel("z/R")
    ax.set_ylabel(r"$\tau_{max} / \bar p$")
    ax.set_title("Fig. 7: pbar' = 0.12; solid Oz (spot centre), dash-dot O'z (unloaded zone),"
                 "\no exact (FFT)", fontsize=9)
    ax.legend(fontsize=8)
    return fig, data


def _exact_points(ax, z, values, color):
    """The exact (FFT) method's profile as open circles, every fifth depth, beside a curve."""
    ax.plot(z[::5], values[::5], "o", ms=3, mfc="none", color=color)


def fig7_friction(out, plt):
    """Fig. 7's curve 1 (pbar' = 0.12, l' = 1, through Oz) under sliding, mu = 0, 0.2, 0.4: the
    friction pulls the largest principal shear toward the surface."""
    data = {}
    fig, ax = plt.subplots(figsize=(6, 4.2))
    case = _sphere_case(1.0, "pbar_prime", 0.12)
    for mu, color in ((0.0, "k"), (0.2, "tab:blue"), (0.4, "tab:red")):
        sliding = case.with_({"friction.coefficient": mu})
        for method, style in (("localization", "-"), ("fft", "o")):
            st = pc.stress(sliding, method=method, max_depth=1.0, points=81, yield_stress=None)
            pbar = st.solution.nominal_pressure
            prof = st.profiles["spot_centre"]
            key = "%s_mu%g" % (method, mu)
            data["z_" + key] = prof["z"]
            data["tau_max_over_pbar_" + key] = prof["tau_max"] / pbar
            data["tensile_over_pbar_" + key] = [st.stress["tensile"]["max"] / pbar]
            data["tau_max_max_z_" + key] = [st.maxima["tau_max"]["z"]]
            if method == "localization":
                ax.plot(prof["z"], prof["tau_max"] / pbar, style, color=color,
                        label=r"$\mu$ = %g" % mu)
            else:
                _exact_points(ax, prof["z"], prof["tau_max"] / pbar, color)
    ax.set_xlabel("z/R")
    ax.set_ylabel(r"$\tau_{max} / \bar p$ on the spot's axis Oz")
    ax.set_title("Fig. 7, curve 1 (pbar' = 0.12, l' = 1) under sliding friction\n"
                 "solid localization, o exact (FFT)", fontsize=9)
    ax.legend(fontsize=8)
    return fig, data


def _tiled_plane(st, pitch):
    """tau_max / pbar of the map, tiled over the seed's window of the plane."""
    plane = st.planes[0]
    fields = st.stress["fields"]
    tau = plane[fields.index("tau_max")] / st.solution.nominal_pressure
    nx, ny = tau.shape
    lx, ly = pitch, pitch * SQRT3
    x = (np.arange(nx) + 0.5) * lx / nx
    y = (np.arange(ny) + 0.5) * ly / ny
    tiles = np.tile(tau, (3, 2))
    xs = np.concatenate([x - lx, x, x + lx])
    ys = np.concatenate([y - ly, y])
    keep_x = (xs >= -pitch / 2) & (xs <= pitch)
    keep_y = (ys >= -pitch * SQRT3 / 4) & (ys <= pitch * SQRT3 / 2)
    return xs[keep_x], ys[keep_y], tiles[np.ix_(keep_x, keep_y)]


def _long_form(x, y, field):
    """A map as three columns of equal length: x, y and the value at every point."""
    X, Y = np.meshgrid(x, y, indexing="ij")
    return X.ravel(), Y.ravel(), field.ravel()


def fig8(out, plt):
    """Isolines of tau_max / pbar at z/R = 0.08 for a' = 0.2, l' = 1 (a) and l' = 0.4 (b)."""
    data = {}
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.8))
    # l' = 0.4 with a' = 0.2 is a/l = 0.5, the model's limit: a' = 0.199 just inside it.
    for ax, (label, pitch, a) in zip(axes, (("a", 1.0, 0.2), ("b", 0.4, 0.199))):
        st = pc.stress(_sphere_case(pitch, "contact_radius", a), planes=[0.08], max_depth=0.3,
                       points=31, map_grid=[60, 104])
        x, y, tau = _tiled_plane(st, pitch)
        # The exact solution at the same load per indenter, on the same levels.
        exact = pc.stress(_sphere_case(pitch, "load_per_indenter", st.solution.load_per_indenter,
                                       points_per_radius=16, target_error=0),
                          method="fft", planes=[0.08], max_depth=0.3, points=31)
        xe, ye, tau_e = _tiled_plane(exact, pitch)
        levels = np.linspace(min(tau.min(), tau_e.min()), max(tau.max(), tau_e.max()), 11)
        filled = ax.contourf(x, y, tau.T, levels=levels, cmap="viridis")
        ax.contour(x, y, tau.T, levels=levels, colors="k", linewidths=0.4)
        lines = ax.contour(xe, ye, tau_e.T, levels=levels[1::2], colors="w",
                           linestyles="dashed", linewidths=0.9)
        ax.clabel(lines, fontsize=7, fmt="%.2f", inline_spacing=2)
        fig.colorbar(filled, ax=ax, shrink=0.85,
                     label=r"$\tau_{max} / \bar p$ (localization; dashed white: exact)")
        ax.set_aspect("equal")
        ax.set_xlabel("x/R")
        ax.set_ylabel("y/R")
        ax.set_title("Fig. 8%s: principal shear stress $\\tau_{max}/\\bar p$ at z/R = 0.08\n"
                     "a' = %g, l' = %g (a/l = %.3g)" % (label, a, pitch, a / pitch), fontsize=9)
        for name, (xs, ys, field) in (("localization", (x, y, tau)), ("fft", (xe, ye, tau_e))):
            X, Y, F = _long_form(xs, ys, field)
            data["x_%s_%s" % (name, label)] = X
            data["y_%s_%s" % (name, label)] = Y
            data["tau_max_over_pbar_%s_%s" % (name, label)] = F
        data["tau_max_over_pbar_max_%s" % label] = [float(tau.max())]
        data["tau_max_over_pbar_min_%s" % label] = [float(tau.min())]
        data["tau_max_over_pbar_max_fft_%s" % label] = [float(tau_e.max())]
        data["tau_max_over_pbar_min_fft_%s" % label] = [float(tau_e.min())]
    return fig, data


def _hertz_tau_max_over_p0(nu=NU):
    """The largest principal shear stress under a Hertz contact over its peak pressure p0: on
    the axis, (sigma_r - sigma_z)/2 (Johnson, Contact Mechanics, 3.4)."""
    z = np.linspace(1e-4, 3.0, 30001)  # z / a
    sz = -1.0 / (1.0 + z ** 2)
    sr = -(1.0 + nu) * (1.0 - z * np.arctan(1.0 / z)) + 0.5 / (1.0 + z ** 2)
    return float(np.max(np.abs(sr - sz) / 2.0))


def applicability(out, plt):
    """Errors of Hertz and of the nominal-pressure model against the exact solution, over a/l."""
    pitch = 0.5
    ratios = np.array([0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.44, 0.48])
    hertz_tau = _hertz_tau_max_over_p0()
    rows = {k: [] for k in ("a_over_l", "load_per_indenter", "exact_area_fraction",
                            "exact_max_pressure", "exact_tau_max", "hertz_area_error",
                            "hertz_max_pressure_error", "hertz_tau_max_error",
                            "nominal_model_area_error", "nominal_model_max_pressure_error",
                            "nominal_model_tau_max_error")}
    for ratio in ratios:
        # The load that gives a/l = ratio (localization, one shell), then every model at it.
        load = pc.solve(_sphere_case(pitch, "contact_radius", ratio * pitch)).load_per_indenter
        case = _sphere_case(pitch, "load_per_indenter", load)
        depth = {"max_depth": 0.6 * pitch, "points": 61, "planes": None}
        # One grid of 24 points per radius (no refinement): the stress fields cost in proportion
        # to the grid, and the models' errors measured here are percents.
        exact = pc.stress(case.with_({"solver.points_per_radius": 24, "solver.target_error": 0}),
                          method="fft", **depth)
        model = pc.stress(case.with_({"solver.rings": 0}), method="localization", **depth)
        e, m = exact.solution, model.solution
        iso = e.isolated
        a_exact, p_exact, t_exact = e.contact_radius, e.max_pressure, exact.maxima["tau_max"]["max"]
        rel = lambda v, ref: (v - ref) / ref
        rows["a_over_l"].append(e.dimensionless["a_over_l"])
        rows["load_per_indenter"].append(load)
        rows["exact_area_fraction"].append(e.contact_area_fraction)
        rows["exact_max_pressure"].append(p_exact)
        rows["exact_tau_max"].append(t_exact)
        rows["hertz_area_error"].append(rel(iso["contact_radius"] ** 2, a_exact ** 2))
        rows["hertz_max_pressure_error"].append(rel(iso["max_pressure"], p_exact))
        rows["hertz_tau_max_error"].append(rel(hertz_tau * iso["max_pressure"], t_exact))
        rows["nominal_model_area_error"].append(rel(m.contact_radius ** 2, a_exact ** 2))
        rows["nominal_model_max_pressure_error"].append(rel(m.max_pressure, p_exact))
        rows["nominal_model_tau_max_error"].append(rel(model.maxima["tau_max"]["max"], t_exact))
    rows = {k: np.array(v) for k, v in rows.items()}
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    x = rows["a_over_l"]
    for name, color in (("area", "tab:blue"), ("max_pressure", "tab:red"),
                        ("tau_max", "tab:green")):
        ax.plot(x, 100 * np.abs(rows["hertz_%s_error" % name]), "-o", ms=3, color=color,
                label="Hertz: %s" % name.replace("_", " "))
        ax.plot(x, 100 * np.abs(rows["nominal_model_%s_error" % name]), "--s", ms=3,
                color=color, label="nominal-pressure model: %s" % name.replace("_", " "))
    ax.axhline(2.5, color="k", lw=0.6, ls=":")
    ax.axhline(15, color="k", lw=0.6, ls=":")
    ax.axvline(0.25, color="gray", lw=0.6)
    ax.axvline(0.44, color="gray", lw=0.6)
    ax.text(0.252, 2.7, "seed: < 2.5 % (area) for a/l < 0.25", fontsize=7)
    ax.text(0.30, 16, "seed: 15 % at a/l = 0.44, l' = 0.5", fontsize=7)
    ax.set_yscale("log")
    ax.set_xlabel("a/l (exact)")
    ax.set_ylabel("|error| against the exact solution, %")
    ax.set_title("Error of the simple models (spheres; any l': the errors depend on a/l only)",
                 fontsize=9)
    ax.legend(fontsize=7)
    # Where each model is within 2.5 % on the area, over (a/l, l'); and where a/R leaves the
    # small-slope range of half-space theory.
    grid_al = np.linspace(0.02, 0.5, 200)
    grid_l = np.linspace(0.1, 2.0, 200)
    A, L = np.meshgrid(grid_al, grid_l)
    hertz_ok = np.interp(A, x, np.abs(rows["hertz_area_error"])) <= 0.025
    nominal_ok = np.interp(A, x, np.abs(rows["nominal_model_area_error"])) <= 0.025
    zone = np.where(hertz_ok, 2, np.where(nominal_ok, 1, 0))
    ax2.contourf(A, L, zone, levels=[-0.5, 0.5, 1.5, 2.5],
                 colors=["#f4c7c3", "#fce8b2", "#b7e1cd"])
    cs = ax2.contour(A, L, A * L, levels=[0.1, 0.2, 0.3], colors="k", linewidths=0.7)
    ax2.clabel(cs, fmt="a/R = %.1f", fontsize=7)
    ax2.set_xlabel("a/l")
    ax2.set_ylabel("l' = l/R")
    ax2.set_title("area within 2.5 %: green Hertz, yellow only the nominal-pressure model,\n"
                  "red neither (use pericontact); lines: a/R (small slopes need a/R << 1)",
                  fontsize=8)
    rows["hertz_tau_max_over_p0"] = np.array([hertz_tau])
    return fig, rows


FIGURES = ("fig3", "fig4", "fig5", "fig6", "fig7", "fig7_friction", "fig8", "applicability")


def _examples_dir():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "..", "..", "examples"),
                      os.path.join(here, "..", "..", "..", "examples")):
        if os.path.isfile(os.path.join(candidate, "seed_fig6.toml")):
            return os.path.normpath(candidate)
    return None


def make(output, only=FIGURES, quiet=False):
    """Computes the figures into ``output``; returns {name: (png path, csv path, seconds)}."""
    plt = _pyplot()
    os.makedirs(output, exist_ok=True)
    done = {}
    for name in only:
        start = time.monotonic()
        builder = globals()[name]
        fig, data = builder(output, plt, _examples_dir()) if name == "fig6" else builder(output, plt)
        png = os.path.join(output, name + ".png")
        table = os.path.join(output, name + ".csv")
        fig.tight_layout()
        fig.savefig(png, dpi=130)
        plt.close(fig)
        _write_csv(table, data)
        seconds = time.monotonic() - start
        done[name] = (png, table, seconds)
        if not quiet:
            print("%-14s %6.1f s  %s, %s" % (name, seconds, png, table), flush=True)
    return done


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m pericontact.figures",
        description="Reproduces the seed paper's Figs. 3-8 and draws the applicability map of "
                    "Hertz and of the nominal-pressure model, as PNG with the data as CSV.")
    parser.add_argument("--output", "-o", default="figures", help="folder (default: figures)")
    parser.add_argument("--only", default=",".join(FIGURES),
                        help="comma-separated subset of " + ", ".join(FIGURES))
    parser.add_argument("--quiet", "-q", action="store_true", help="print nothing")
    args = parser.parse_args(argv)
    only = [n.strip() for n in args.only.split(",") if n.strip()]
    unknown = [n for n in only if n not in FIGURES]
    if unknown:
        parser.error("--only: unknown figure %s (allowed: %s)" % (", ".join(unknown),
                                                                   ", ".join(FIGURES)))
    start = time.monotonic()
    make(args.output, only, args.quiet)
    if not args.quiet:
        print("all in %.1f s" % (time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
