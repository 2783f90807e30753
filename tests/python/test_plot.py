"""python3 -m pericontact.plot OUTDIR: a PNG for every kind of output a run writes."""
import os
import subprocess
import sys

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
