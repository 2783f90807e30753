"""--set on the command line: keys changed as if written in the file, families of runs.

The checks are physics where they can be: the seed's Fig. 4 a/l at l' = 1 reached by --set,
and the seed's statement on Fig. 5 that at a fixed nominal pressure a denser array (smaller
l') has smaller spots."""
import json
import os

import numpy as np
import pytest

import pericontact as pc
from conftest import EXAMPLES, run_cli, without_timings

FIG4 = os.path.join(EXAMPLES, "seed_fig4.toml")
FIG5 = os.path.join(EXAMPLES, "seed_fig5_sweep.toml")


def test_set_is_the_key_written_in_the_file(tmp_path):
    code, _, err = run_cli("solve", FIG4, "-q", "-o", tmp_path, "--set", "lattice.pitch=1")
    assert code == 0, err
    with open(tmp_path / "summary.json") as f:
        cli = json.load(f)
    # The seed's Fig. 4, curve 1: a/l = 0.128 at l' = 1.
    assert cli["dimensionless"]["a_over_l"] == pytest.approx(0.128, abs=0.001)
    python = pc.solve(pc.Case.from_file(FIG4).with_({"lattice.pitch": 1})).summary()
    cli_input = cli["input"]
    assert cli_input.pop("set") == ["lattice.pitch=1"]
    assert without_timings(python) == without_timings(cli)


def test_bad_set_exits_two_naming_the_key_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    for args, key in ((["--set", "lattice.pich=0.3"], "lattice.pich"),
                      (["--set", "lattice.pitch=abc"], "lattice.pitch"),
                      (["--set", "lattice.pitch"], "--set = \"lattice.pitch\""),
                      (["--set", "lattice.pitch=0.25,-1"], "lattice.pitch")):
        code, _, err = run_cli("solve", FIG4, "-o", out, *args)
        assert code == 2, args
        assert key in err, err
        assert not out.exists()


def test_a_list_runs_one_case_per_value_into_sub_folders(tmp_path):
    code, out, err = run_cli("sweep", FIG5, "-o", tmp_path, "--set", "lattice.pitch=1,0.5,0.2",
                             "--set", "sweep.points=6")
    assert code == 0, err
    with open(tmp_path / "runs.json") as f:
        runs = json.load(f)["runs"]
    assert [r["folder"] for r in runs] == ["lattice.pitch=1", "lattice.pitch=0.5",
                                           "lattice.pitch=0.2"]
    assert [line.split(": ")[-1] for line in out.splitlines() if line.startswith("run ")] == \
        ["ok"] * 3
    curves = {}
    for r in runs:
        assert r["exit_code"] == 0
        curves[r["folder"]] = np.genfromtxt(tmp_path / r["folder"] / "curve.csv",
                                            delimiter=",", names=True, dtype=None, encoding=None)
    # The same nominal pressures in every run; smaller spots in the denser arrays.
    a1, a05 = curves["lattice.pitch=1"], curves["lattice.pitch=0.5"]
    np.testing.assert_allclose(a1["pbar_prime"], a05["pbar_prime"])
    assert np.all(a1["contact_radius"] > a05["contact_radius"])


def test_several_lists_run_every_combination(tmp_path):
    code, _, err = run_cli("solve", FIG4, "-q", "-o", tmp_path, "--set",
                           "lattice.pitch=0.25,1", "--set", "load.P_prime=0.001,0.002")
    assert code == 0, err
    with open(tmp_path / "runs.json") as f:
        runs = json.load(f)["runs"]
    assert len(runs) == 4
    assert os.path.isfile(tmp_path / "lattice.pitch=1" / "load.P_prime=0.002" / "summary.json")


def test_runs_that_would_share_a_folder_are_refused(tmp_path):
    for args in (["--set", "lattice.pitch=0.25,0.25"],
                 ["--set", "lattice.pitch=0.25,0.5", "--set", "lattice.pitch=1"]):
        code, _, err = run_cli("solve", FIG4, "-q", "-o", tmp_path / "out", *args)
        assert code == 2 and "lattice.pitch" in err, err
        assert not (tmp_path / "out").exists()


def test_a_run_beyond_the_model_does_not_stop_the_family(tmp_path):
    # P' = 0.03 at l' = 0.25 is beyond the localization model (exit 3); the other run is solved
    # and runs.json records both.
    code, _, err = run_cli("solve", FIG4, "-q", "-o", tmp_path, "--set", "load.P_prime=0.03,0.001")
    assert code == 3, err
    with open(tmp_path / "runs.json") as f:
        runs = json.load(f)["runs"]
    assert [r["exit_code"] for r in runs] == [3, 0]
    assert os.path.isfile(tmp_path / "load.P_prime=0.001" / "summary.json")
    assert not os.path.exists(tmp_path / "load.P_prime=0.03")


def test_a_list_inside_brackets_is_one_value(tmp_path):
    code, _, err = run_cli("solve", FIG4, "-q", "-o", tmp_path, "--set", "solver.method=fft",
                           "--set", "solver.grid=[64, 112]")
    assert code == 0, err
    with open(tmp_path / "summary.json") as f:
        summary = json.load(f)
    assert summary["input"]["solver"]["grid"] == [64, 112]


def test_help_teaches_set():
    code, out, _ = run_cli("solve", "--help")
    assert code == 0
    assert "--set KEY=VALUE" in out and "lattice.pitch=0.2" in out


def test_a_later_setting_that_would_undo_a_list_is_refused(tmp_path):
    # Each of these computed one case under several labels: the later setting replaced the
    # listed values in every run.
    fig6 = os.path.join(EXAMPLES, "seed_fig6.toml")
    for case, sets in ((FIG4, ["load.P_prime=0.01,0.02", "load.pbar_prime=0.05"]),
                       (fig6, ["level[2].height=-0.01,-0.02", "level[02].height=-0.03"]),
                       (FIG4, ["lattice.pitch=0.25,2.5e-1"])):
        args = [a for s in sets for a in ("--set", s)]
        code, _, err = run_cli("solve", case, "-q", "-o", tmp_path / "out", *args)
        assert code == 2, err
        assert sets[-1].split("=")[0] in err or "level[2].height" in err, err
        assert not (tmp_path / "out").exists()


def test_unknown_keys_are_named_and_the_previous_folder_is_kept(tmp_path):
    # 64 lists of two values overflowed the count of runs to 0: nothing was read or checked,
    # and the previous folder was replaced by an empty runs.json.
    out = tmp_path / "out"
    code, _, err = run_cli("solve", FIG4, "-q", "-o", out)
    assert code == 0, err
    before = sorted(os.listdir(out))
    args = [a for k in range(1, 65) for a in ("--set", "no.such_key%d=1,2" % k)]
    code, _, err = run_cli("solve", FIG4, "-q", "-o", out, *args)
    assert code == 2 and "no = " in err and "unknown table" in err, err
    assert sorted(os.listdir(out)) == before
