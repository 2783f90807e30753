"""The Python module against the command line and against physics.

The module and the CLI are two front ends of one library: for every shipped example the
Python summary must be the CLI's summary.json; a case given as dicts must solve as the same
case written in TOML; errors name the key. The numbers checked against physics are the seed's
(Fig. 4's a/l) and Hertz's closed form."""
import glob
import json
import math
import os
import threading
import time

import numpy as np
import pytest

import pericontact as pc
from conftest import EXAMPLES, run_cli, without_timings

EXAMPLE_FILES = sorted(glob.glob(os.path.join(EXAMPLES, "*.toml")))

FIG4_TABLES = {
    "material": {"contact_modulus": 1.0},
    "lattice": {"kind": "hexagonal", "pitch": 0.25},
    "indenter": {"shape": "sphere", "radius": 1.0},
    "load": {"P_prime": 0.0044},
}

FIG4_TOML = """
[material]
contact_modulus = 1.0
[lattice]
kind = "hexagonal"
pitch = 0.25
[indenter]
shape = "sphere"
radius = 1.0
[load]
P_prime = 0.0044
"""


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=os.path.basename)
def test_solve_summary_equals_the_cli_summary(path, tmp_path):
    code, _, err = run_cli("solve", path, "-q", "-o", tmp_path)
    assert code == 0, err
    with open(tmp_path / "summary.json") as f:
        cli = json.load(f)
    result = pc.solve(pc.Case.from_file(path))
    assert without_timings(result.summary()) == without_timings(cli)
    assert result.converged
    # The attributes are the summary's keys.
    assert result.contact_radius == cli["contact_radius"]
    assert result.contact_area_fraction == cli["contact_area_fraction"]
    # The files the module writes are the CLI's.
    assert sorted(result.files()) == sorted(n for n in os.listdir(tmp_path)
                                            if n != ".pericontact")


def test_a_dict_case_solves_as_the_same_toml_case():
    from_dict = pc.solve(pc.Case(FIG4_TABLES)).summary()
    from_toml = pc.solve(pc.Case.from_toml(FIG4_TOML)).summary()
    for s in (from_dict, from_toml):
        s.pop("source")
        s["input"].pop("source")
    assert without_timings(from_dict) == without_timings(from_toml)
    # The seed's Fig. 4, curve 2: a/l = 0.45 at l' = 0.25, P' = 0.0044.
    assert from_dict["dimensionless"]["a_over_l"] == pytest.approx(0.45, abs=0.005)


def test_hertz_reference_is_the_closed_form():
    r = pc.solve(pc.Case(FIG4_TABLES).with_({"lattice.pitch": 1.0}))
    p_prime = r.dimensionless["P_prime"]
    assert p_prime == pytest.approx(0.0044, rel=1e-12)
    # a' = (3 P' / (2 pi))^(1/3), p'_max = a' (SEED-NOTES, units)
    hertz_a = (3 * p_prime / (2 * math.pi)) ** (1 / 3)
    assert r.isolated["contact_radius"] == pytest.approx(hertz_a, rel=1e-10)
    assert math.pi / 2 * r.isolated["max_pressure"] == pytest.approx(hertz_a, rel=1e-10)
    # At l' = 1 (a/l = 0.128) the array is nearly Hertzian (Fig. 4, curve 1).
    assert r.contact_radius == pytest.approx(hertz_a, rel=0.01)


def test_set_and_with_change_keys_and_validate_them():
    case = pc.Case(FIG4_TABLES)
    other = case.with_({"lattice.pitch": 1.0})
    assert case.get("lattice.pitch") == 0.25 and other.get("lattice.pitch") == 1.0
    case.set("load.pbar_prime", 0.05)  # replaces P_prime
    assert case.get("load") == {"pbar_prime": 0.05}
    case.set("load.P_prime", None)  # removing a quantity the case does not give: no change
    assert case.get("load") == {"pbar_prime": 0.05}
    with pytest.raises(pc.InputError) as error:
        case.set("lattice.pich", 0.3)
    assert error.value.key == "lattice.pich"
    assert "did you mean 'pitch'" in str(error.value)
    assert case.get("lattice.pich") is None  # the failed change left the case as it was
    with pytest.raises(pc.InputError) as error:
        case.set("lattice.pitch", -1)
    assert isinstance(error.value, ValueError)
    assert error.value.key == "lattice.pitch" and error.value.value == "-1"
    assert case.get("lattice.pitch") == 0.25


def test_every_level_is_reachable():
    case = pc.Case.from_file(os.path.join(EXAMPLES, "seed_fig6.toml"))
    assert case.levels == 3
    assert case.get("level[2].height") == -0.014
    r = pc.solve(case)
    assert len(r.levels) == 3
    # Lowering level 3 further takes load off it: its radius falls (monotone in the height).
    lower = pc.solve(case.with_({"level[3].height": -0.045}))
    assert lower.levels[2]["contact_radius"] < r.levels[2]["contact_radius"]
    # Level by level, the polar pressure grid and the profiles.
    for m in (1, 2, 3):
        grid = r.polar(level=m, radii=11, angles=12)
        assert grid["pressure"].shape == (11, 12)
        assert grid["r"][-1] == pytest.approx(r.levels[m - 1]["contact_radius"])
        assert r.profile(m) is not None
    for bad in (0, 4):
        with pytest.raises(pc.InputError) as error:
            r.polar(level=bad)
        assert error.value.key == "level"


def test_errors_name_the_key():
    with pytest.raises(pc.InputError) as error:
        pc.Case({**FIG4_TABLES, "lattice": {"kind": "hexagonall", "pitch": 0.25}})
    assert error.value.key == "lattice.kind"
    with pytest.raises(pc.InputError) as error:
        pc.solve(pc.Case(FIG4_TABLES), rings=-1)
    assert error.value.key == "solver.rings"
    with pytest.raises(pc.InputError) as error:
        pc.Case({**FIG4_TABLES, "load": {"P_prime": None}})
    assert error.value.key == "load.P_prime"
    with pytest.raises(pc.InputError) as error:
        pc.Case({**FIG4_TABLES, "lattice": {"kind": "hexagonal", "pitch": object()}})
    assert error.value.key == "lattice.pitch"
    nested = []
    nested.append(nested)
    with pytest.raises(pc.InputError) as error:
        pc.Case(FIG4_TABLES).set("solver.grid", nested)
    assert error.value.key.startswith("solver.grid")
    with pytest.raises(pc.InputError) as error:
        pc.Case(FIG4_TABLES).set("lattice..pitch", 1)
    assert error.value.key == "lattice..pitch"
    with pytest.raises(FileNotFoundError) as missing:
        pc.Case.from_file(os.path.join(EXAMPLES, "no_such_case.toml"))
    assert missing.value.filename.endswith("no_such_case.toml")
    with pytest.raises(IsADirectoryError):
        pc.Case.from_file(EXAMPLES)
    with pytest.raises(pc.InputError) as error:
        pc.Case.from_toml("[lattice\nkind = 1")
    assert "line 1" in str(error.value)


def test_the_model_limit_raises_with_the_largest_load():
    case = pc.Case(FIG4_TABLES).with_({"load.P_prime": 0.03})
    with pytest.raises(pc.ModelLimitError) as error:
        pc.solve(case)
    largest = error.value.largest["P_prime"]
    assert 0.0044 < largest < 0.03
    # Just below the largest load the model solves, with a just below l/2.
    r = pc.solve(case.with_({"load.P_prime": 0.999 * largest}))
    assert r.dimensionless["a_over_l"] == pytest.approx(0.5, abs=0.01)
    # The exact method takes the load the model refuses.
    assert pc.solve(case, method="fft", grid=[64, 112]).converged


def test_sweep_columns_are_the_curve_csv_columns(tmp_path):
    path = os.path.join(EXAMPLES, "seed_fig5_sweep.toml")
    code, _, err = run_cli("sweep", path, "-q", "-o", tmp_path, "--set", "sweep.points=8")
    assert code == 0, err
    with open(tmp_path / "curve.csv") as f:
        header = f.readline().strip().split(",")
    s = pc.sweep(pc.Case.from_file(path).with_({"sweep.points": 8}))
    assert list(s.columns) == header
    cli = np.genfromtxt(tmp_path / "curve.csv", delimiter=",", names=True, dtype=None,
                        encoding=None)
    np.testing.assert_allclose(s["contact_radius"], cli["contact_radius"], rtol=1e-9)
    # An explicit quantity and values: a grows with the load, Hertz's column is the closed form.
    values = np.linspace(0.005, 0.1, 6)
    s = pc.sweep(pc.Case(FIG4_TABLES), "pbar_prime", values)
    assert np.all(np.diff(s["contact_radius"]) > 0)
    np.testing.assert_allclose(s["pbar_prime"], values, rtol=1e-12)
    np.testing.assert_allclose(s["hertz_a_over_R"], (3 * s["P_prime"] / (2 * np.pi)) ** (1 / 3),
                               rtol=1e-10)
    assert s.status == ["ok"] * 6
    with pytest.raises(pc.InputError) as error:
        pc.sweep(pc.Case(FIG4_TABLES), "pressure", values)
    assert error.value.key == "sweep.quantity"
    with pytest.raises(pc.InputError) as error:
        pc.sweep(pc.Case(FIG4_TABLES), "pbar_prime", [])
    assert error.value.key == "values"


def test_compare_is_comparison_json(tmp_path):
    path = os.path.join(EXAMPLES, "compare_hexagonal.toml")
    code, _, err = run_cli("compare", path, "-q", "-o", tmp_path)
    assert code == 0, err
    with open(tmp_path / "comparison.json") as f:
        cli = json.load(f)
    c = pc.compare(pc.Case.from_file(path))
    assert without_timings(dict(c)) == without_timings(cli)
    # The two methods agree on the radius to the method's validated 0.2 % (docs/validation.md).
    assert abs(c["contact_radius"]["relative_difference"]) < 2e-3
    assert c.fft.method == "fft" and c.localization.method == "localization"


def test_stress_profiles_and_maxima(tmp_path):
    path = os.path.join(EXAMPLES, "stress_fig7.toml")
    st = pc.stress(pc.Case.from_file(path), yield_stress=None, planes=[0.08], points=61)
    pbar = st.solution.nominal_pressure
    centre = st.profiles["spot_centre"]
    assert set(centre) >= {"z", "sxx", "szz", "tau_max", "von_mises"}
    # Deep below the surface the stress is that of the nominal pressure: szz -> -pbar.
    assert centre["szz"][-1] == pytest.approx(-pbar, rel=0.02)
    # The largest tau_max of the report is at least the largest on the spot's axis.
    assert st.maxima["tau_max"]["max"] >= centre["tau_max"].max() * (1 - 1e-9)
    assert st.yield_onset is None
    assert st.planes[0].shape[0] == 12
    st.write(tmp_path)
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "plane_1.npy").is_file()


def test_fft_fields_are_arrays_and_the_load_is_met():
    r = pc.solve(pc.Case(FIG4_TABLES), method="fft", grid=(64, 112))
    p = r.pressure
    assert p.shape == (64, 112) and r.x.shape == (64,) and r.y.shape == (112,)
    assert p.min() >= 0.0
    # The mean pressure over the cell is the nominal pressure (equilibrium).
    assert p.mean() == pytest.approx(r.nominal_pressure, rel=1e-9)
    # Where there is pressure the gap is closed.
    assert np.all(r.fields["gap"][p > 0] < 1e-9 * r.contact_radius)


def test_progress_callback_and_threads():
    messages = []
    pc.solve(pc.Case(FIG4_TABLES), method="fft", grid=(256, 448), progress=messages.append)
    assert any("grid 256 x 448" in m for m in messages)
    # Long FFT solves report their iteration and residual.
    assert any("iteration 5, residual" in m for m in messages), messages
    # Two threads solving at once give what one gives alone (the GIL is released; no shared
    # state between solves).
    cases = [pc.Case(FIG4_TABLES).with_({"lattice.pitch": p}) for p in (0.25, 0.5)]
    alone = [pc.solve(c, method="fft", grid=(64, 112)).contact_radius for c in cases]
    together = [None, None]

    def work(k):
        together[k] = pc.solve(cases[k], method="fft", grid=(64, 112)).contact_radius

    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone


def test_the_gil_is_released_while_solving():
    # While another thread solves, this one keeps running. Holding the GIL would stop it for
    # the whole solve but Python's 5 ms switch interval (a pause of about 100 % of the solve);
    # the bound of 80 % leaves room for the system descheduling this thread while ctest runs
    # other suites on both cores (50 % failed once so).
    case = pc.Case(FIG4_TABLES)
    worker = threading.Thread(target=pc.solve, args=(case,),
                              kwargs=dict(method="fft", grid=(256, 448), error_estimate=False))
    start = time.perf_counter()
    worker.start()
    stamps = []
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    solve_time = time.perf_counter() - start
    assert solve_time > 0.05
    longest_pause = max(np.diff([start] + stamps + [time.perf_counter()]))
    assert longest_pause < 0.8 * solve_time, (longest_pause, solve_time)


def test_an_exception_in_the_progress_callback_stops_the_study():
    class Stop(Exception):
        pass

    def stop_at_the_yield_search(message):
        if "yield" in message:
            raise Stop(message)

    case = pc.Case.from_file(os.path.join(EXAMPLES, "stress_fig7.toml"))
    with pytest.raises(Stop):
        pc.stress(case, planes=None, progress=stop_at_the_yield_search)


def test_the_memory_limit_refuses_a_grid_up_front():
    case = pc.Case(FIG4_TABLES)
    try:
        pc.set_memory_limit(10e6)
        with pytest.raises(pc.InputError) as error:
            pc.solve(case, method="fft", grid=(512, 896))
        assert error.value.key == "solver.grid" and "memory" in str(error.value)
    finally:
        pc.set_memory_limit(0)
    assert pc.memory_limit() > 10e6
    assert pc.solve(case, method="fft", grid=(64, 112)).converged


def test_write_replaces_the_folder_whole_and_refuses_foreign_files(tmp_path):
    r = pc.solve(pc.Case(FIG4_TABLES))
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    with pytest.raises(pc.InputError) as error:
        r.write(tmp_path / "mine")
    assert error.value.key == "output" and "notes.txt" in str(error.value)
    r.write(tmp_path / "mine", force=True)
    assert sorted(os.listdir(tmp_path / "mine")) == sorted(list(r.files()) + [".pericontact"])


def test_write_through_a_missing_folder_or_a_link_is_checked_where_it_lands(tmp_path):
    # "nothere/../victim" is victim: the check and the write take the same folder, so the
    # user's files there are not replaced without force.
    r = pc.solve(pc.Case(FIG4_TABLES))
    (tmp_path / "victim").mkdir()
    (tmp_path / "victim" / "notes.txt").write_text("mine")
    os.makedirs(tmp_path / "a" / "b")
    os.symlink(tmp_path / "a" / "b", tmp_path / "link")
    (tmp_path / "a" / "victim").mkdir()
    (tmp_path / "a" / "victim" / "notes.txt").write_text("mine")
    for folder in (tmp_path / "nothere" / ".." / "victim", tmp_path / "link" / ".." / "victim"):
        with pytest.raises(pc.InputError) as error:
            r.write(folder)
        assert error.value.key == "output" and "notes.txt" in str(error.value)
    assert (tmp_path / "victim" / "notes.txt").read_text() == "mine"
    assert (tmp_path / "a" / "victim" / "notes.txt").read_text() == "mine"
    assert not (tmp_path / "nothere").exists()


def test_a_written_height_map_read_back_is_the_same_surface(tmp_path):
    # height.npy is the topography that [surface].file reads: a run's own map fed back solves
    # the same surface (it once solved the mirrored one: area 0.1058 against 0.0985).
    case = _generated(0.8, seed=7)
    first = pc.solve(case)
    first.write(tmp_path / "first")
    again = pc.Case({"material": {"contact_modulus": 1.0},
                     "surface": {"size": [1.0, 1.0], "file": str(tmp_path / "first" / "height.npy")},
                     "load": {"nominal_pressure": 0.004},
                     "solver": {"method": "fft", "error_estimate": False}})
    second = pc.solve(again)
    assert np.array_equal(first.fields["height"], second.fields["height"])
    assert np.array_equal(first.fields["pressure"], second.fields["pressure"])
    assert second.contact_area_fraction == first.contact_area_fraction
    # and the lattice's own surface read back as a map gives its pressure too
    lattice = pc.Case(FIG4_TABLES).with_({"solver.method": "fft", "solver.grid": [64, 112],
                                          "solver.error_estimate": False})
    r = pc.solve(lattice)
    r.write(tmp_path / "lattice")
    as_map = pc.Case({"material": {"contact_modulus": 1.0},
                      "surface": {"size": [r.summary()["cell"]["lx"], r.summary()["cell"]["ly"]],
                                  "file": str(tmp_path / "lattice" / "height.npy")},
                      "load": {"nominal_pressure": r.nominal_pressure},
                      "solver": {"method": "fft", "error_estimate": False}})
    m = pc.solve(as_map)
    assert np.max(np.abs(m.fields["pressure"] - r.fields["pressure"])) < 1e-9 * r.max_pressure


def test_bad_text_and_bad_values_raise_input_errors_naming_them():
    case = pc.Case(FIG4_TABLES)
    # a lone surrogate (bytes decoded with surrogateescape) has no UTF-8 form
    with pytest.raises(pc.InputError) as error:
        case.with_({"title": "run \udcff"})
    assert error.value.key == "title"
    with pytest.raises(pc.InputError):
        case.with_({"ti\udcfftle": "x"})
    # a NUL inside a key no longer cuts the message short
    with pytest.raises(pc.InputError) as error:
        case.with_({"lattice.pi\x00tch": 0.3})
    assert error.value.key == "lattice.pi\x00tch"
    assert "unknown key in [lattice]" in str(error.value) and "\\x00" in str(error.value)
    # sweep values: text is no list of loads, and a sweep has at most 100000 points
    with pytest.raises(pc.InputError) as error:
        pc.sweep(case, "P_prime", "0.001")
    assert error.value.key == "values"
    with pytest.raises(pc.InputError) as error:
        pc.sweep(case, "P_prime", np.full(100001, 0.001))
    assert error.value.key == "sweep.values" and "100000" in str(error.value)
    # 0 restores the default memory limit, as the message says; a negative size is refused
    pc.set_memory_limit(0)
    with pytest.raises(pc.InputError) as error:
        pc.set_memory_limit(-1)
    assert "0 for the default" in str(error.value)


def test_help_teaches():
    for f in (pc.solve, pc.sweep, pc.compare, pc.stress, pc.Case, pc.Case.set, pc.Result):
        assert f.__doc__ and len(f.__doc__) > 100, f
    assert "key" in pc.InputError.__doc__


def _generated(hurst, seed, grid=(256, 256), **extra):
    spec = {"hurst": hurst, "rms_slope": 0.1, "grid": list(grid), "seed": seed}
    spec.update(extra)
    return pc.Case({"material": {"contact_modulus": 1.0},
                    "surface": {"size": [1.0, 1.0], "generate": spec},
                    "load": {"nominal_pressure": 0.004},
                    "solver": {"method": "fft", "error_estimate": False}})


def test_generated_surface_has_its_spectrum_slope_and_seed():
    # A random self-affine surface: the rms gradient is the one asked for, the power spectrum
    # falls as q^-2(1+H) over the band, and a seed gives one surface.
    for hurst in (0.4, 0.8):
        r = pc.solve(_generated(hurst, seed=3))
        h = r.fields["height"]  # the topography, peaks high, its highest point at 0
        n = h.shape[0]
        assert h.max() == 0.0
        z = h - h.mean()
        spectrum = np.fft.fft2(z) / z.size
        q = 2 * np.pi * np.fft.fftfreq(n, 1.0 / n)
        qx, qy = np.meshgrid(q, q, indexing="ij")
        q2 = qx ** 2 + qy ** 2
        slope = math.sqrt(np.sum(np.abs(spectrum) ** 2 * q2))
        assert slope == pytest.approx(0.1, rel=1e-9)  # scaled to it exactly: rounding only
        # Radially averaged power between 4 and 48 waves per side: log-log slope -2(1 + H).
        k = np.sqrt(q2) / (2 * np.pi)
        bins = np.geomspace(4, 48, 12)
        power = [np.mean(np.abs(spectrum[(k >= a) & (k < b)]) ** 2)
                 for a, b in zip(bins[:-1], bins[1:])]
        centres = np.sqrt(bins[:-1] * bins[1:])
        fit = np.polyfit(np.log(centres), np.log(power), 1)[0]
        # Each bin's mean power scatters as 1/sqrt(its modes) (about 50 in the lowest bin, 14 %),
        # which moves a fitted slope by a tenth or two; measured here: 3e-3 (H = 0.4), 4e-4 (0.8).
        assert fit == pytest.approx(-2 * (1 + hurst), abs=0.25), fit
        # Nothing above the band's upper end (a quarter of the grid: 64 waves per side).
        assert np.max(np.abs(spectrum[k > 64.5])) < 1e-15 * np.max(np.abs(spectrum))
    a = pc.solve(_generated(0.8, seed=5)).fields["height"]
    b = pc.solve(_generated(0.8, seed=5)).fields["height"]
    c = pc.solve(_generated(0.8, seed=6)).fields["height"]
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_generated_surface_errors_name_the_key():
    with pytest.raises(pc.InputError) as error:
        pc.solve(_generated(1.5, seed=1))
    assert error.value.key == "surface.generate.hurst"
    with pytest.raises(pc.InputError) as error:
        pc.solve(_generated(0.8, seed=1, k_high=500))
    assert error.value.key == "surface.generate.k_high"


def test_every_result_has_a_one_line_summary(example):
    case = pc.Case.from_file(example("seed_fig4.toml"))
    r = pc.solve(case)
    text = repr(r)
    assert text.startswith("Result(localization: a = ") and "\n" not in text
    assert ("%.4g" % r.contact_radius) in text and "converged" in text
    s = pc.sweep(case, "pbar_prime", [0.01, 0.05, 0.3])  # the last beyond the model
    assert repr(s).startswith("Sweep(pbar_prime = 0.01 ... 0.3, 3 points: 2 ok, 1 beyond_model")
    c = pc.compare(pc.Case.from_file(example("compare_hexagonal.toml")))
    assert repr(c).startswith("Comparison(a: localization ") and "trust " in repr(c)
    st = pc.stress(pc.Case.from_file(example("stress_fig7.toml")))
    assert repr(st).startswith("Stress(localization, pbar = ") and "first yield" in repr(st)


def test_a_load_beyond_the_model_is_named_by_the_cases_own_key(example):
    case = pc.Case.from_file(example("seed_fig4.toml")).with_({"load.P_prime": 0.05})
    with pytest.raises(pc.ModelLimitError) as error:
        pc.solve(case)
    message = str(error.value)
    assert message.startswith("load.P_prime = 0.05: ")
    assert "load.load_per_indenter" not in message and "the load load" not in message
    # the largest P' it carries, in the message as in .largest
    assert "the largest load.P_prime the model carries is about %.3g" % \
        error.value.largest["P_prime"] in message


def test_hardness_and_friction_are_keys_of_the_case(tmp_path):
    tables = {"material": {"indenter_E": 1.0, "indenter_nu": 0.3, "halfspace_E": 1.0,
                           "halfspace_nu": 0.3},
              "lattice": {"kind": "square", "pitch": 1.0},
              "indenter": {"shape": "sphere", "radius": 1.0},
              "load": {"nominal_pressure": 0.002},
              "solver": {"method": "fft", "grid": [128, 128], "target_error": 0}}
    case = pc.Case(tables)
    elastic = pc.solve(case)
    # H below the elastic peak: the peak is H, part of the contact plastic, the area larger
    hard = pc.solve(case.with_({"material.hardness": 0.5 * elastic.max_pressure}))
    assert hard.max_pressure == pytest.approx(0.5 * elastic.max_pressure, rel=1e-12)
    assert 0 < hard.summary()["plastic_area_fraction"] < hard.pixel_area_fraction
    assert hard.pixel_area_fraction > elastic.pixel_area_fraction
    assert hard.nominal_pressure == pytest.approx(0.002, rel=1e-9)
    with pytest.raises(pc.InputError) as error:
        pc.solve(case.with_({"material.hardness": 0.01, "solver.method": "localization"}))
    assert error.value.key == "material.hardness" and "FFT" in str(error.value)
    with pytest.raises(pc.InputError) as error:
        case.with_({"friction.coefficient": 1.5})
    assert error.value.key == "friction.coefficient"
    with pytest.raises(pc.InputError) as error:
        case.with_({"friction.angle": 10})
    assert error.value.key.startswith("friction")
    # friction reaches the stresses: the surface's tensile maximum grows with mu, beta is 0
    st0 = pc.stress(case, max_depth=0.3, points=31)
    st = pc.stress(case.with_({"friction.coefficient": 0.3}), max_depth=0.3, points=31)
    assert st.stress["friction"] == {"coefficient": 0.3, "direction": 0.0, "dundurs_beta": 0.0}
    assert st.maxima["tensile"]["max"] > 1.5 * st0.maxima["tensile"]["max"]
    assert st.maxima["tensile"]["z"] == 0.0


def test_a_coating_is_a_table_of_the_case():
    tables = {"material": {"indenter_E": "rigid", "halfspace_E": 1.0, "halfspace_nu": 0.3},
              "lattice": {"kind": "square", "pitch": 1.0},
              "indenter": {"shape": "sphere", "radius": 1.0},
              "load": {"nominal_pressure": 0.002},
              "solver": {"method": "fft", "grid": [128, 128], "target_error": 0}}
    bare = pc.solve(pc.Case(tables))
    hard = pc.solve(pc.Case(dict(tables, coating={"thickness": 0.08, "E": 4.0, "nu": 0.3})))
    soft = pc.solve(pc.Case(dict(tables, coating={"thickness": 0.08, "E": 0.25, "nu": 0.3})))
    # a stiffer layer makes a smaller spot, a softer one a larger: the load is the same
    assert hard.contact_radius < bare.contact_radius < soft.contact_radius
    assert hard.nominal_pressure == pytest.approx(0.002, rel=1e-12)
    case = pc.Case(dict(tables, coating={"thickness": 0.08, "E": 4.0, "nu": 0.3}))
    assert case.with_({"coating.thickness": 0.04}).resolved["coating"]["thickness"] == 0.04
    with pytest.raises(pc.InputError) as error:
        pc.solve(case, method="localization")
    assert error.value.key == "coating.thickness" and "FFT" in str(error.value)
    # the stresses are the layered ones: under the hard layer von Mises peaks at its bottom
    st = pc.stress(case)
    assert st.stress["von_mises"]["z"] == pytest.approx(0.08, abs=0.004)
    with pytest.raises(pc.InputError) as error:
        pc.stress(case, yield_stress=0.3)
    assert error.value.key == "stress.yield_stress"
