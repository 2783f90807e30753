/// The studies as library calls, without the command line: compare (both methods on one load),
/// sweep (a curve of loads, kept past the model's limit) and the stress report (profiles, maps,
/// volume, maxima, yield onset). Each check is a physical fact about what the study returns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"

namespace {

using namespace pericontact;

constexpr double kPi = std::numbers::pi;

/// Spheres R = 1 on a hexagonal lattice of pitch l' (E* = 1): the seed's section 4.
Problem spheres(double pitch) {
  return Problem(Material::from_contact_modulus(1.0), Lattice::hexagonal(pitch),
                 Indenter::sphere(1.0));
}

LoadSpec P_prime(double value) { return {LoadKind::load_per_indenter, 2.0 * value / kPi}; }

TEST(Compare, SeedFig4Curve2ByBothMethods) {
  // l' = 0.25, P' = 0.0044: the seed gives a/l = 0.45; both methods carry the load asked for,
  // and their radii agree within 0.5 %; the peak pressure of this dense array is 2 % apart
  // (measured 2.1 %), so the exact solution is the one to trust here.
  const LoadSpec load = P_prime(0.0044);
  const Comparison c = compare(spheres(0.25), load, SolverOptions{});
  ASSERT_TRUE(c.localization.has_value()) << c.localization_note;
  ASSERT_TRUE(c.fft.converged());
  // Equilibrium: the localization method's root search meets P to 1e-10; the FFT pressure
  // summed over its contact pixels carries P to rounding.
  EXPECT_NEAR(c.localization->load_per_indenter / load.value, 1.0, 1e-9);
  EXPECT_NEAR(c.fft.sites.at(0).load_per_indenter / load.value, 1.0, 1e-9);
  // measured: a/l = 0.4526 and 0.4530; 0.002 holds both and the seed's two digits
  EXPECT_NEAR(c.localization->contact_radius / 0.25, 0.453, 0.002);
  EXPECT_NEAR(c.fft.contact_radius / 0.25, 0.453, 0.002);
  EXPECT_LT(std::abs(c.contact_radius.relative_difference), 0.005);  // measured -0.10 %
  EXPECT_GT(std::abs(c.max_pressure.relative_difference), 0.02);     // measured +2.1 %
  EXPECT_EQ(c.recommendation, std::optional<Method>(Method::fft));
  EXPECT_TRUE(std::isfinite(c.contact_radius.fft_discretisation_error));
  // Two radial lines of 101 points; at the spot centre the pressures are 2 % apart (measured
  // 2.2 %), beyond both radii both vanish.
  ASSERT_EQ(c.pressure_lines.size(), 202u);
  const PressureLinePoint& centre = c.pressure_lines.front();
  EXPECT_NEAR(centre.localization / centre.fft, 1.0, 0.03);
  const PressureLinePoint& outside = c.pressure_lines[100];
  EXPECT_EQ(outside.localization, 0.0);
  EXPECT_LT(outside.fft, 1e-3 * centre.fft);  // measured 0: open gap beyond 1.1 times the radius
  EXPECT_LT(c.pressure_relative_l2_difference, 0.06);  // measured 4.4 %
}

TEST(Compare, SeedFig4Curve1IsHertzianAndTheFastMethodIsTrusted) {
  // l' = 1, a/l = 0.128: the spots hardly interact; the methods agree to a fraction of a per
  // cent in radius and peak pressure, so the localization method is recommended.
  const Comparison c = compare(spheres(1.0), P_prime(0.0044), SolverOptions{});
  ASSERT_TRUE(c.localization.has_value());
  EXPECT_LT(std::abs(c.contact_radius.relative_difference), 0.002);  // measured -0.011 %
  EXPECT_LT(std::abs(c.max_pressure.relative_difference), 0.01);     // measured +0.017 %
  EXPECT_EQ(c.recommendation, std::optional<Method>(Method::localization));
  EXPECT_NEAR(c.localization->contact_radius, 0.128, 0.001);  // the seed's a/l = 0.128; 0.12786
}

TEST(Compare, BeyondTheModelOnlyTheExactSolutionAndItIsTrusted) {
  // l' = 0.2, P' = 0.01: the spots would touch for the localization method.
  const Comparison c = compare(spheres(0.2), P_prime(0.01), SolverOptions{});
  EXPECT_FALSE(c.localization.has_value());
  EXPECT_FALSE(c.localization_note.empty());
  EXPECT_EQ(c.recommendation, std::optional<Method>(Method::fft));
  EXPECT_TRUE(std::isnan(c.contact_radius.localization));
  EXPECT_GT(c.fft.contact_area_fraction, kPi / (2.0 * std::sqrt(3.0)));  // beyond touching
  EXPECT_THROW(compare(spheres(0.2), {LoadKind::contact_radius, 0.05}, SolverOptions{}),
               InputError);
}

TEST(Sweep, SeedFig5CurveGrowsAndStartsAtHertz) {
  // Fig. 5, curve 2 (l' = 0.5): the radius grows with pbar', Hertz's at the lowest load (a/l =
  // 0.16, within 1 %) and overestimates it more and more.
  std::vector<double> values;
  for (int k = 0; k < 6; ++k) values.push_back(0.005 + 0.029 * k);
  const Sweep s = sweep(spheres(0.5), LoadQuantity::pbar_prime, values, SolverOptions{});
  ASSERT_EQ(s.points.size(), values.size());
  EXPECT_EQ(s.beyond_model(), 0);
  EXPECT_EQ(s.not_converged(), 0);
  double previous = 0.0, previous_difference = -1.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const Solution& p = *s.points[k].localization;
    EXPECT_NEAR(p.dimensionless.pbar_prime / values[k], 1.0, 1e-9);  // load met to 1e-10
    EXPECT_GT(p.contact_radius, previous);
    EXPECT_GT(p.relative_difference.contact_radius, previous_difference);
    previous = p.contact_radius;
    previous_difference = p.relative_difference.contact_radius;
    EXPECT_FALSE(p.localization) << "sweep points keep their numbers only";
  }
  EXPECT_LT(s.points.front().localization->relative_difference.contact_radius, 0.01);
  const CurveTable table = curve_table(s);
  ASSERT_EQ(table.rows.size(), values.size());
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(table.columns.begin(), table.columns.end(), name) -
                                    table.columns.begin());
  };
  ASSERT_LT(column("pbar_prime"), table.columns.size());
  ASSERT_LT(column("hertz_contact_radius"), table.columns.size());  // the old name, an alias
  EXPECT_EQ(table.rows[2][column("hertz_contact_radius")],
            table.rows[2][column("isolated_contact_radius")]);
}

TEST(Sweep, PointsBeyondTheModelAreKeptAndMethodBothSolvesThemExactly) {
  // l' = 0.2: touching near pbar' = 0.13. The points above are beyond the localization model,
  // without a solve of their own once one is found beyond; the FFT method goes on past it.
  const std::vector<double> values = {0.02, 0.2, 0.08, 0.3};
  SolverOptions options;
  options.method = Method::both;
  options.fft.points_per_radius = 12.0;
  const Sweep s = sweep(spheres(0.2), LoadQuantity::pbar_prime, values, options);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.points[0].status, PointStatus::ok);
  EXPECT_EQ(s.points[1].status, PointStatus::beyond_model);
  EXPECT_EQ(s.points[2].status, PointStatus::ok);  // a value below the limit again
  EXPECT_EQ(s.points[3].status, PointStatus::beyond_model);
  EXPECT_EQ(s.beyond_model(), 2);
  for (const SweepPoint& p : s.points) {
    ASSERT_TRUE(p.fft.has_value());
    EXPECT_EQ(p.fft_status, PointStatus::ok);
    EXPECT_NEAR(p.fft->dimensionless.pbar_prime / p.value, 1.0, 1e-10);  // load control
  }
  EXPECT_GT(s.points[3].fft->contact_area_fraction, kPi / (2.0 * std::sqrt(3.0)));
  const CurveTable table = curve_table(s);
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(table.columns.begin(), table.columns.end(), name) -
                                    table.columns.begin());
  };
  EXPECT_EQ(table.status[1], "beyond_model");
  EXPECT_TRUE(std::isnan(table.rows[1][at("contact_radius")]));
  EXPECT_EQ(table.rows[1][at("pbar_prime")], 0.2);  // the swept quantity is always filled
  EXPECT_TRUE(std::isfinite(table.rows[1][at("fft_contact_radius")]));
}

TEST(Sweep, AForcedNonConvergenceIsAStatusNotAnError) {
  SolverOptions options;
  options.method = Method::fft;
  options.fft.solver.max_iterations = 2;
  const Sweep s = sweep(spheres(0.5), LoadQuantity::pbar_prime, {0.05}, options);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].status, PointStatus::not_converged);
  EXPECT_EQ(s.not_converged(), 1);
  EXPECT_FALSE(s.points[0].fft->message.empty());
  EXPECT_EQ(curve_table(s).status[0], "not_converged");
}

TEST(StressReport, ProfilesMapsVolumeAndMaximaOfTheSeedFig7Case) {
  // l' = 0.5, pbar' = 0.12, both methods: at the surface sigma_zz is minus the pressure, on the
  // spot's axis, and zero in the open gap; the cell's maxima bound every profile. The
  // localization method's map at a depth averages sigma_zz to -pbar (equilibrium of the layer
  // above it; exact for the FFT field by its q = 0 mode, a check of the spot quadratures and
  // their blend into the nominal pressure for the localization method).
  for (const Method method : {Method::localization, Method::fft}) {
    SolverOptions options;
    options.method = method;
    StressReportOptions stress;
    stress.points = 41;
    stress.planes = {0.0, 0.1, 0.3};
    stress.volume = true;
    stress.volume_depths = 3;
    const LoadSpec load{LoadKind::nominal_pressure, 2.0 * 0.12 / kPi};
    const StressReport r = stress_report(spheres(0.5), load, options, stress);
    const std::string name = to_string(method);
    ASSERT_TRUE(r.solution.converged());
    const double pbar = r.nominal_pressure;
    EXPECT_NEAR(r.max_depth, 0.75, 1e-12);  // 1.5 nearest-neighbour distances by default
    ASSERT_EQ(r.profiles.size(), 2u);
    const StressProfile& axis = r.profiles[0];
    const StressProfile& gap = r.profiles[1];
    EXPECT_EQ(axis.name, "spot_centre");
    EXPECT_EQ(gap.name, "gap_centre");
    ASSERT_EQ(axis.depths.size(), 41u);
    // The localization method: its spot pressure at the centre approached along theta = 0 (the
    // centre pressure depends on the direction in that model); the FFT method: the pressure at
    // the indenter's centre interpolated from the pixels.
    const double p0 = method == Method::localization ? r.solution.localization->pressure(0.0, 0.0)
                                                     : r.solution.centre_pressure;
    // measured: localization 1e-16 (the surface values are exact), FFT 0.28 % (the band-limited
    // field against the pixels)
    EXPECT_NEAR(-axis.stress[0].szz / p0, 1.0, method == Method::localization ? 1e-9 : 0.01)
        << name;
    EXPECT_LT(std::abs(gap.stress[0].szz), 0.01 * pbar) << name;
    if (method == Method::localization) {
      for (const StressMap& map : r.planes) {
        if (map.z == 0.0) continue;  // the surface's pressure is not smooth enough to sample
        const std::vector<double>& szz = map.fields[2];
        const double mean = std::accumulate(szz.begin(), szz.end(), 0.0) / szz.size();
        // measured: 3e-8 at z = 0.1, 1e-6 at z = 0.3 (the blend into the nominal pressure)
        EXPECT_NEAR(mean / pbar, -1.0, 1e-4) << "z = " << map.z;
      }
    }
    // The volume's layout: its first plane is the map at z = 0.
    ASSERT_TRUE(r.volume.has_value());
    const StressVolume& v = *r.volume;
    EXPECT_NEAR(v.dz, r.max_depth / 2.0, 1e-15);
    const std::size_t points = static_cast<std::size_t>(r.map_grid.nx) * r.map_grid.ny;
    ASSERT_EQ(v.fields[9].size(), points * 3);
    for (std::size_t p = 0; p < points; p += 97)
      EXPECT_EQ(v.fields[9][p * 3], r.planes[0].fields[9][p]);
    for (const StressProfile& p : r.profiles)
      for (const StressTensor& t : p.stress)
        EXPECT_LE(measures(t).tau_max, r.maxima.tau_max.value * (1.0 + 1e-9)) << name;
    EXPECT_TRUE(r.maxima_bounded);
    EXPECT_FALSE(r.yield_onset.has_value());
  }
}

TEST(StressReport, YieldOnsetAndItsPreconditionsBeforeAnySolve) {
  // Below the yield stress at the case's load, the onset lies above it, where the criterion's
  // maximum equals Y.
  StressReportOptions stress;
  stress.yield_stress = 0.1;
  stress.points = 11;
  const StressReport r =
      stress_report(spheres(1.0), {LoadKind::nominal_pressure, 0.01}, SolverOptions{}, stress);
  ASSERT_TRUE(r.yield_onset.has_value());
  ASSERT_TRUE(r.yield_onset->reached) << r.yield_onset->note;
  EXPECT_GT(r.yield_onset->nominal_pressure, 0.01);
  // the search stops at 1e-6 of Y (measured 1e-10)
  EXPECT_NEAR(r.yield_onset->where.value / 0.1, 1.0, 1e-5);
  EXPECT_GT(yield_measure(r.maxima, YieldCriterion::von_mises), 0.0);
  EXPECT_LT(yield_measure(r.maxima, YieldCriterion::von_mises), 0.1);
  // A cone's pressure is unbounded at its tip: refused, naming the field.
  const Problem cones(Material::from_contact_modulus(1.0), Lattice::square(1.0),
                      Indenter::cone(0.1));
  try {
    stress_report(cones, {LoadKind::nominal_pressure, 0.01}, SolverOptions{}, stress);
    FAIL() << "yield onset of a cone accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "yield_stress");
  }
  // A volume beyond 2^24 points: refused before the stresses are computed.
  StressReportOptions huge;
  huge.volume = true;
  huge.volume_depths = 4096;
  huge.field.map_nx = 4096;
  huge.field.map_ny = 4096;
  try {
    stress_report(spheres(1.0), {LoadKind::nominal_pressure, 0.01}, SolverOptions{}, huge);
    FAIL() << "a volume of 2^36 points accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "volume_depths");
  }
}

}  // namespace
