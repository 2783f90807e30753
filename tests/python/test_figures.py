"""python3 -m pericontact.figures: every figure and its CSV is produced, and the CSV numbers
are the seed's (section 4): Fig. 4's a/l, Fig. 5's 2.5 % and 15 % remarks, Fig. 7's a'."""
import csv
import os

import numpy as np
import pytest

from pericontact import figures


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    columns = {name: [] for name in rows[0]}
    for row in rows[1:]:
        for name, value in zip(rows[0], row):
            if value != "":
                columns[name].append(float(value))
    return {k: np.array(v) for k, v in columns.items()}


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    folder = tmp_path_factory.mktemp("figures")
    assert figures.main(["--output", str(folder), "--quiet"]) == 0
    return folder


def test_every_figure_has_its_png_and_csv(made):
    for name in figures.FIGURES:
        assert os.path.getsize(made / (name + ".png")) > 10000, name
        assert os.path.getsize(made / (name + ".csv")) > 100, name


def test_fig4_contact_densities_are_the_seeds(made):
    fig4 = read(made / "fig4.csv")
    # The seed: a/l = 0.128 (l' = 1), 0.45 (l' = 0.25), 0.5 (l' = 0.2) at P' = 0.0044.
    np.testing.assert_allclose(fig4["a_over_l"], [0.128, 0.45, 0.5], atol=0.005)
    # The exact solution agrees where the spots are apart.
    np.testing.assert_allclose(fig4["a_over_l_fft"][:2], fig4["a_over_l"][:2], rtol=0.002)


def test_fig5_hertz_area_error_remarks(made):
    fig5 = read(made / "fig5.csv")
    crossings = []
    for curve in (1, 2, 3):
        a_l = fig5["a_over_l_%d" % curve]
        error = fig5["hertz_area_error_over_periodic_%d" % curve]
        ok = np.isfinite(error)
        assert np.all(np.diff(error[ok]) > 0)
        crossings.append(np.interp(0.025, error[ok], a_l[ok]))
    # "For a/l < 0.25 the difference in contact area does not exceed 2.5 %": the 2.5 % is
    # reached just below a/l = 0.25, and at the same a/l for every l' (spheres scale with a/l).
    assert 0.23 < crossings[0] < 0.26
    assert max(crossings) - min(crossings) < 0.002
    # "For l' = 0.5 and a/l = 0.44 the error of Hertz's theory is 15 %": read with Hertz's
    # a/l = 0.44 and relative to Hertz's area, about 14 %.
    hertz_a_l = fig5["hertz_a_over_l_2"]
    of_hertz = fig5["hertz_area_error_over_hertz_2"]
    ok = np.isfinite(of_hertz)
    assert 0.12 < np.interp(0.44, hertz_a_l[ok], of_hertz[ok]) < 0.16


def test_fig7_spot_radii_are_the_seeds(made):
    fig7 = read(made / "fig7.csv")
    # The seed: a' = 0.35 at l' = 1 and a' = 0.21 at l' = 0.5, pbar' = 0.12; both methods.
    for method in ("localization", "fft"):
        assert fig7["a_prime_%s_1" % method][0] == pytest.approx(0.35, abs=0.005)
        assert fig7["a_prime_%s_2" % method][0] == pytest.approx(0.21, abs=0.005)
    # Deep below, tau_max tends to the nominal pressure's (1 - 2 nu)/4 pbar = 0.1 pbar (seed
    # convention) on both axes; near the surface the spot's axis carries far more.
    for key in ("localization_1", "localization_1prime"):
        tau = fig7["tau_max_over_pbar_" + key]
        assert tau[-1] == pytest.approx(0.1, abs=0.03)


def test_applicability_map_errors_grow_with_density(made):
    m = read(made / "applicability.csv")
    assert np.all(np.diff(m["hertz_area_error"]) > 0)
    # The nominal-pressure model is better than Hertz at every density.
    assert np.all(np.abs(m["nominal_model_area_error"]) < np.abs(m["hertz_area_error"]))
    # Hertz's tau_max / p0 for nu = 0.3 (Johnson): 0.31.
    assert m["hertz_tau_max_over_p0"][0] == pytest.approx(0.31, abs=0.005)


def test_fig8_maps_of_both_methods_agree(made):
    fig8 = read(made / "fig8.csv")
    # The largest tau_max / pbar on the plane z/R = 0.08: the localization map against the
    # exact one, sparse (a) and at the touching limit (b).
    for label in ("a", "b"):
        assert fig8["tau_max_over_pbar_max_%s" % label][0] == pytest.approx(
            fig8["tau_max_over_pbar_max_fft_%s" % label][0], rel=0.01)
        # The maps themselves are in the table: every point of both, with its coordinates; for
        # the sparse array (a) the two methods' means over the window within 2 % (at the
        # touching limit, b, the model's spots are no longer circles: measured 8 % there).
        for method in ("localization", "fft"):
            tau = np.asarray(fig8["tau_max_over_pbar_%s_%s" % (method, label)], dtype=float)
            tau = tau[np.isfinite(tau)]
            assert len(tau) > 1000
            assert len(fig8["x_%s_%s" % (method, label)]) >= len(tau)
    loc = np.mean(fig8["tau_max_over_pbar_localization_a"])
    fft = np.mean(fig8["tau_max_over_pbar_fft_a"])
    assert loc == pytest.approx(fft, rel=0.02)


def test_fig7_under_friction_both_methods_and_the_far_field(made):
    f = read(made / "fig7_friction.csv")
    for mu in (0, 0.2, 0.4):
        loc = f["tau_max_over_pbar_localization_mu%g" % mu]
        fft = f["tau_max_over_pbar_fft_mu%g" % mu]
        np.testing.assert_allclose(loc, fft, rtol=0.02, atol=0.01)
    # Deep below the spots (z = l) the friction adds the mean traction's uniform shear mu pbar
    # to the frictionless state: tau_max^2 grows by (mu pbar)^2 (the waves of either have
    # decayed to a few per cent there).
    base = f["tau_max_over_pbar_localization_mu0"][-1]
    for mu in (0.2, 0.4):
        deep = f["tau_max_over_pbar_localization_mu%g" % mu][-1]
        assert deep ** 2 - base ** 2 == pytest.approx(mu ** 2, rel=0.03), mu
    # friction raises the shear at the surface: the spot axis' top grows with mu
    assert f["tau_max_over_pbar_localization_mu0.4"][0] > \
        2 * f["tau_max_over_pbar_localization_mu0"][0]
