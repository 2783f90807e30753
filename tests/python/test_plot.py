"""python3 -m pericontact.plot OUTDIR: a PNG for every kind of output a run writes."""
import os
import subprocess
import sys

import pytest

from conftest import EXAMPLES, run_cli


def plot(folder):
    done = subprocess.run([sys.executable, "-m", "pericontact.plot", str(folder)],
                          capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def test_each_run_gets_its_plots(tmp_path):
    runs = {
        "solve": (["solve", os.path.join(EXAMPLES, "seed_fig4.toml")], ["plot_profile.png"]),
        "levels": (["solve", os.path.join(EXAMPLES, "seed_fig6.toml")], ["plot_profile.png"]),
        "compare": (["compare", os.path.join(EXAMPLES, "compare_hexagonal.toml")],
                    ["plot_comparison.png"]),
        "sweep": (["sweep", os.path.join(EXAMPLES, "seed_fig5_sweep.toml"), "--set",
                   "sweep.points=5"], ["plot_curve.png"]),
        "family": (["sweep", os.path.join(EXAMPLES, "seed_fig5_sweep.toml"), "--set",
                    "sweep.points=5", "--set", "lattice.pitch=1,0.5"], ["plot_family.png"]),
        "stress": (["stress", os.path.join(EXAMPLES, "stress_fig8.toml")],
                   ["plot_stress_profiles.png", "plot_plane_1.png"]),
        "fft": (["solve", os.path.join(EXAMPLES, "fft_dense_hexagonal.toml")],
                ["plot_fields.png"]),
    }
    for name, (args, pngs) in runs.items():
        folder = tmp_path / name
        code, _, err = run_cli(*args, "-q", "-o", folder)
        assert code == 0, (name, err)
        code, out, err = plot(folder)
        assert code == 0, (name, err)
        for png in pngs:
            assert os.path.getsize(folder / png) > 5000, (name, png)
            assert str(folder / png) in out


def test_a_folder_without_outputs_exits_two(tmp_path):
    code, _, err = plot(tmp_path)
    assert code == 2 and "no pericontact output" in err
    code, _, err = plot(tmp_path / "missing")
    assert code == 2 and "not a folder" in err


def _manifest(folder):
    import json
    with open(os.path.join(folder, ".pericontact")) as f:
        return json.load(f)


def _tree(folder):
    """Every file under ``folder`` with its bytes' size and modification time."""
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            out[os.path.relpath(path, folder)] = os.stat(path).st_mtime_ns
    return out


def test_solve_compare_stress_plot_keep_every_file(tmp_path):
    # The day's sequence on one case, each command into its default folder: nothing of one
    # command is lost to the next, and a plot is pericontact's own file (the next run into the
    # folder takes it away with the rest instead of refusing the folder).
    case = os.path.join(EXAMPLES, "seed_fig6.toml")
    kept = {}
    for command in ("solve", "compare", "stress"):
        code, _, err = run_cli(command, case, "-q", cwd=tmp_path)
        assert code == 0, (command, err)
        folder = tmp_path / "out" / "seed_fig6" / command
        code, out, err = plot(folder)
        assert code == 0, (command, err)
        pngs = [os.path.basename(p) for p in out.split()]
        assert pngs and all(p in _manifest(folder)["files"] for p in pngs), (command, pngs)
        kept[command] = _tree(folder)
    for command in ("solve", "compare", "stress"):
        assert _tree(tmp_path / "out" / "seed_fig6" / command) == kept[command], command
    # The case's folder draws every command's folder (again: the same files, replaced whole).
    code, out, err = plot(tmp_path / "out" / "seed_fig6")
    assert code == 0, err
    assert sorted(os.path.relpath(p, tmp_path / "out" / "seed_fig6").split(os.sep)[0]
                  for p in out.split()) == ["compare", "solve", "stress"]
    kept = {c: _tree(tmp_path / "out" / "seed_fig6" / c) for c in kept}
    # Running solve again replaces its folder whole (its plot goes too) and touches no other.
    code, _, err = run_cli("solve", case, "-q", cwd=tmp_path)
    assert code == 0, err
    solve = tmp_path / "out" / "seed_fig6" / "solve"
    assert not (solve / "plot_profile.png").exists()
    assert (solve / "summary.json").exists()
    for command in ("compare", "stress"):
        assert _tree(tmp_path / "out" / "seed_fig6" / command) == kept[command], command


def test_a_family_of_solves_has_a_table_and_a_plot(tmp_path):
    import csv
    pitches = [1.0, 0.5, 0.3, 0.25, 0.15]  # the last beyond the model (spots would touch)
    code, out, err = run_cli("solve", os.path.join(EXAMPLES, "seed_fig4.toml"), "-o", tmp_path,
                             "--set", "lattice.pitch=" + ",".join("%g" % p for p in pitches))
    assert code == 3, err  # the worst of the runs'
    assert "(run lattice.pitch=0.15)" in err
    with open(tmp_path / "family.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["lattice.pitch"]) for r in rows] == pitches
    assert [r["status"] for r in rows] == ["ok"] * 4 + ["beyond_model"]
    # Each row is its run's summary (read back from the run's own folder), and the table is
    # physics: the same load per indenter in every run, a/l = a / pitch, the area fraction
    # N pi a^2 with N = 2 / (sqrt(3) l^2) on the hexagonal lattice, denser arrays smaller spots.
    import json
    for r in rows[:4]:
        with open(tmp_path / r["folder"] / "summary.json") as f:
            s = json.load(f)
        a, pitch = float(r["contact_radius"]), float(r["lattice.pitch"])
        assert a == pytest.approx(s["contact_radius"], rel=1e-9)
        assert float(r["a_over_l"]) == pytest.approx(a / pitch, rel=1e-9)
        assert float(r["contact_area_fraction"]) == pytest.approx(
            2 / (3 ** 0.5 * pitch ** 2) * 3.141592653589793 * a ** 2, rel=1e-9)
        assert float(r["load_per_indenter"]) == pytest.approx(
            float(rows[0]["load_per_indenter"]), rel=1e-12)
    radii = [float(r["contact_radius"]) for r in rows[:4]]
    assert radii == sorted(radii, reverse=True)
    assert rows[4]["contact_radius"] == "nan"
    # The console has the table: one line per run below a header naming the key.
    lines = out.splitlines()
    header = next(k for k, line in enumerate(lines) if line.split()[:2] == ["lattice.pitch",
                                                                          "status"])
    assert [line.split()[1] for line in lines[header + 1:header + 6]] == \
        ["ok"] * 4 + ["beyond_model"]
    code, printed, err = plot(tmp_path)
    assert code == 0, err
    assert str(tmp_path / "plot_family.png") in printed
    assert os.path.getsize(tmp_path / "plot_family.png") > 20000
    assert "plot_family.png" in _manifest(tmp_path)["files"]
    # A sub-folder's plot is recorded in the family's manifest, under the run's folder.
    code, printed, err = plot(tmp_path / "lattice.pitch=1")
    assert code == 0, err
    assert "lattice.pitch=1/plot_profile.png" in _manifest(tmp_path)["files"]
    # ... so the family runs again into its folder without --force.
    code, _, err = run_cli("solve", os.path.join(EXAMPLES, "seed_fig4.toml"), "-q", "-o",
                           tmp_path, "--set", "lattice.pitch=1,0.5")
    assert code == 0, err


def test_labels_name_the_quantity_its_symbol_and_units():
    from pericontact.plot import label
    assert label("nominal_pressure") == r"nominal pressure $\bar p$ [case units]"
    assert label("pbar_prime").endswith(r"$\bar p' = \pi \bar p/(2E^*)$")  # dimensionless
    assert "[case units]" not in label("a_over_l")
    assert label("contact_radius_2") == "contact radius of level 2 $a$ [case units]"
    assert label("level[2].height") == "level 2 height [case units]"
