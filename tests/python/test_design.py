"""pericontact design and design map, from the command line and from Python: the same answers,
the exit codes, the files, and answers that meet their targets when solved again."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import pericontact as pc
from conftest import EXAMPLES, run_cli, without_timings

STEEL = os.path.join(EXAMPLES, "design_steel_texture.toml")
TARGETS = ["--target", "max_pressure<=1.2e3", "--target", "contact_area_fraction>=0.03"]


def test_the_command_line_and_python_give_one_answer(tmp_path):
    code, out, err = run_cli("design", STEEL, "--vary", "lattice.pitch", "--in", "5,40",
                             *TARGETS, "-o", tmp_path)
    assert code == 0, err
    with open(tmp_path / "design.json") as f:
        cli = json.load(f)
    assert cli["met"] and len(cli["feasible"]) == 1
    assert "met for lattice.pitch in [5, " in out
    py = pc.design.solve_for(STEEL, vary="lattice.pitch", within=(5, 40),
                             targets={"max_pressure": ("<=", 1.2e3),
                                      "contact_area_fraction": (">=", 0.03)})
    assert py["feasible"] == cli["feasible"]
    assert py["evaluations"] == cli["evaluations"]
    # The upper end is the area's boundary: solved there, the area is 3 %, the peak below.
    end = cli["feasible"][0]["to"]
    r = pc.solve(pc.Case.from_file(STEEL).with_({"lattice.pitch": end}))
    assert r.contact_area_fraction == pytest.approx(0.03, rel=1e-6)
    assert r.max_pressure < 1.2e3
    # ... and the exact method's check there agrees to the methods' agreement (a/l = 0.09).
    check = cli["checks"][0]
    assert check["exact"]["status"] == "ok"
    assert abs(check["relative_difference"]["contact_area_fraction"]) < 1e-3


def test_targets_not_met_exit_five_with_the_closest_point(tmp_path):
    code, out, err = run_cli("design", STEEL, "--vary", "lattice.pitch", "--in", "5,40",
                             "--target", "max_pressure<=500", "-o", tmp_path)
    assert code == 5, err
    with open(tmp_path / "design.json") as f:
        d = json.load(f)
    assert not d["met"] and d["best"]["x"] == 5.0  # the densest array has the lowest peak
    assert d["best_violation"] == pytest.approx((d["best"]["values"]["max_pressure"] - 500) / 500)
    assert "NOT met" in out


def test_where_the_model_ends_is_reported_as_such(tmp_path):
    code, out, err = run_cli("design", os.path.join(EXAMPLES, "seed_fig4.toml"), "--vary",
                             "lattice.pitch", "--in", "0.1,1", "--target",
                             "contact_area_fraction>=0.5", "-o", tmp_path)
    assert code == 0, err
    with open(tmp_path / "design.json") as f:
        d = json.load(f)
    (beyond,) = d["beyond_model"]
    assert beyond["from"] == 0.1 and beyond["to_kind"] == "model_limit"
    # the model's end: a = l/2 near a/l = 0.5 of the seed's case at P' = 0.0044 (l' = 0.198)
    assert 0.19 < beyond["to"] < 0.2
    assert d["feasible"][0]["from_kind"] == "model_limit"
    assert "beyond the localization model" in out
    done = subprocess.run([sys.executable, "-m", "pericontact.plot", str(tmp_path)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert os.path.getsize(tmp_path / "plot_design.png") > 15000


def test_bad_questions_exit_two_naming_the_option(tmp_path):
    for args, key in ((["--vary", "lattice.pitch", "--in", "5,40", "--target",
                        "max_presure<=1"], "--target"),
                      (["--vary", "lattice.pich", "--in", "5,40", "--target",
                        "max_pressure<=1"], "lattice.pich"),
                      (["--vary", "lattice.pitch", "--in", "40,5", "--target",
                        "max_pressure<=1"], "--in"),
                      (["--vary", "lattice.pitch", "--in", "-5,40", "--target",
                        "max_pressure<=1"], "lattice.pitch")):
        code, _, err = run_cli("design", STEEL, *args, "-o", tmp_path / "x")
        assert code == 2 and key in err, (args, err)
        assert not (tmp_path / "x").exists()


def test_a_map_is_its_points_solves_and_is_plotted(tmp_path):
    code, out, err = run_cli("design", "map", STEEL, "--vary", "lattice.pitch=5:40:12",
                             "--vary", "load.nominal_pressure=1:50:10", *TARGETS, "-o", tmp_path)
    assert code == 0, err
    with open(tmp_path / "map.json") as f:
        meta = json.load(f)
    data = np.load(tmp_path / "map.npy")
    assert data.shape == (len(meta["results"]), 12, 10)
    i, j = 7, 3
    pitch = meta["axes"][0]["values"][i]
    pbar = meta["axes"][1]["values"][j]
    r = pc.solve(pc.Case.from_file(STEEL).with_({"lattice.pitch": pitch,
                                                  "load.nominal_pressure": pbar}))
    assert data[meta["results"].index("max_pressure"), i, j] == pytest.approx(r.max_pressure,
                                                                               rel=1e-12)
    py = pc.design.map(STEEL, {"lattice.pitch": np.linspace(5, 40, 12),
                               "load.nominal_pressure": np.linspace(1, 50, 10)},
                       targets=["max_pressure<=1.2e3", "contact_area_fraction>=0.03"])
    # the same points (numpy's linspace and the axis' FROM:TO:N differ in the last bit)
    np.testing.assert_allclose(py["results"]["max_pressure"],
                               data[meta["results"].index("max_pressure")], rtol=1e-12)
    assert int(py["feasible"].sum()) == meta["feasible"]
    done = subprocess.run([sys.executable, "-m", "pericontact.plot", str(tmp_path)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert os.path.getsize(tmp_path / "plot_map.png") > 20000
