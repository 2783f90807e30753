// The seed's quoted results (section 4) for spheres on a hexagonal lattice, in its groups:
// P' = pi P / (2 E* R^2), pbar' = pi pbar / (2 E*), l' = l / R, with R = E* = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "pericontact/localization/localization_solver.hpp"

using namespace pericontact;

namespace {
Problem seed_problem(double l_prime) {
  return {Material::from_contact_modulus(1.0), Lattice::hexagonal(l_prime), Indenter::sphere(1.0)};
}
LoadSpec from_P_prime(double P_prime) {
  return {LoadKind::load_per_indenter, 2.0 * P_prime / M_PI};
}
LoadSpec from_pbar_prime(double pbar) { return {LoadKind::nominal_pressure, 2.0 * pbar / M_PI}; }
}  // namespace

TEST(SeedFig3, OneAndTwoRingsGiveTheSamePressureDistribution) {
  // Fig. 3: a' = 0.1, l' = 0.2, the close-contact limit (our model stops just short of touching,
  // a/l = 0.4995). The distributions p / P for n = 1 and n = 2 differ by less than 0.2 % of
  // their peak; the loads themselves differ by under 1 % at this extreme radius.
  const double a = 0.0999;
  LocalizationOptions one, two;
  one.rings = 1;
  two.rings = 2;
  const auto s1 = LocalizationSolver(seed_problem(0.2), one).solve({LoadKind::contact_radius, a});
  const auto s2 = LocalizationSolver(seed_problem(0.2), two).solve({LoadKind::contact_radius, a});
  double worst = 0.0;
  for (double r = 0.0; r < a; r += 0.05 * a)
    for (double theta : {0.0, M_PI / 12.0, M_PI / 6.0})
      worst = std::max(worst, std::abs(s1.pressure(r, theta) / s1.load_per_indenter -
                                       s2.pressure(r, theta) / s2.load_per_indenter));
  EXPECT_LT(worst / (s2.max_pressure / s2.load_per_indenter), 2e-3);
  EXPECT_LT(std::abs(s1.load_per_indenter / s2.load_per_indenter - 1.0), 1e-2);
}

TEST(SeedFig3, OneAndTwoRingsGiveTheSameRadiusUnderLoad) {
  // SEED-NOTES: for P' = 0.0044, the contact radius for n = 1 and n = 2 differs by < 0.2 %.
  for (double l_prime : {0.25, 0.2}) {
    LocalizationOptions one, two;
    one.rings = 1;
    two.rings = 2;
    const LoadSpec load{LoadKind::load_per_indenter, 2.0 * 0.0044 / M_PI};
    const double a1 = LocalizationSolver(seed_problem(l_prime), one).solve(load).contact_radius;
    const double a2 = LocalizationSolver(seed_problem(l_prime), two).solve(load).contact_radius;
    EXPECT_LT(std::abs(a1 / a2 - 1.0), 2e-3) << "l' = " << l_prime;
  }
}

struct Fig4Case {
  double l_prime;
  double a_over_l;   // SEED-NOTES' independent Nyström solution
  double tolerance;  // the third digit quoted there
};
class SeedFig4 : public ::testing::TestWithParam<Fig4Case> {};

TEST_P(SeedFig4, ContactRadiusUnderPPrime0044) {
  // Fig. 4: P' = 0.0044 gives a/l = 0.128, 0.45 (0.453) and 0.5 (0.499) for l' = 1, 0.25, 0.2.
  const auto c = GetParam();
  const auto s = LocalizationSolver(seed_problem(c.l_prime)).solve(from_P_prime(0.0044));
  EXPECT_NEAR(s.contact_radius / c.l_prime, c.a_over_l, c.tolerance);
}
INSTANTIATE_TEST_SUITE_P(Curves, SeedFig4,
                         ::testing::Values(Fig4Case{1.0, 0.128, 5e-4}, Fig4Case{0.25, 0.453, 5e-4},
                                           Fig4Case{0.2, 0.499, 1e-3}));

TEST(SeedFig4, SparseArrayPracticallyCoincidesWithHertz) {
  // Curve 1 (l' = 1): "practically coincides" with Hertz — within 1 % in a and p_max.
  const auto s = LocalizationSolver(seed_problem(1.0)).solve(from_P_prime(0.0044));
  EXPECT_LT(std::abs(s.contact_radius / s.isolated.contact_radius - 1.0), 1e-2);
  EXPECT_LT(std::abs(s.max_pressure / s.isolated.max_pressure - 1.0), 1e-2);
  // Hertz in the seed's groups: a' = (3 P' / (2 pi))^(1/3), p'_max = a'
  const double a_prime = std::cbrt(3.0 * 0.0044 / (2.0 * M_PI));
  EXPECT_NEAR(s.isolated.contact_radius, a_prime, 1e-12);
  EXPECT_NEAR(M_PI * s.isolated.max_pressure / 2.0, a_prime, 1e-12);
}

TEST(SeedFig5, HertzAreaErrorAtQuarterSpacing) {
  // SEED-NOTES: at the same load, Hertz overestimates the radius by 1.4 % and the area by 2.8 %
  // at a/l = 0.25; the solution depends on a/l alone, so any l' gives the same figures.
  for (double l_prime : {1.0, 0.5, 0.2}) {
    const auto s =
        LocalizationSolver(seed_problem(l_prime)).solve({LoadKind::contact_radius, 0.25 * l_prime});
    const double ratio = s.isolated.contact_radius / s.contact_radius;
    EXPECT_NEAR(ratio - 1.0, 0.014, 1e-3) << "l' = " << l_prime;
    EXPECT_NEAR(ratio * ratio - 1.0, 0.028, 1e-3) << "l' = " << l_prime;
  }
}

TEST(SeedFig5, HertzWithinTwoAndAHalfPercentBelowAQuarter) {
  // The seed: "for a/l < 0.25 the difference in the contact area does not exceed 2.5 %".
  // Along the l' = 0.5 curve of Fig. 5, the area difference grows with the load and stays
  // under 2.5 % while a/l < 0.24 (2.8 % is reached only at a/l = 0.25, see above).
  LocalizationSolver solver(seed_problem(0.5));
  double previous = 0.0;
  for (double pbar : {0.005, 0.01, 0.02, 0.03, 0.04}) {
    const auto s = solver.solve(from_pbar_prime(pbar));
    const double area_difference = std::pow(s.isolated.contact_radius / s.contact_radius, 2) - 1.0;
    EXPECT_GT(area_difference, previous);
    previous = area_difference;
    if (s.contact_radius / 0.5 < 0.24) EXPECT_LT(area_difference, 0.025) << "pbar' = " << pbar;
  }
}

TEST(SeedFig5, FifteenPercentRemarkUnderHertzsReading) {
  // "for l' = 0.5 and a/l = 0.44 the error of Hertz's theory is 15 %". Read with 0.44 as
  // Hertz's a/l, the area difference is 14 % of Hertz's area and 17 % of the periodic one: 15 %
  // lies between the two normalisations. Read with 0.44 as the periodic a/l it is 19 % or 24 %
  // (Hertz's radius 11 % larger, SEED-NOTES), which the remark cannot mean.
  LocalizationSolver solver(seed_problem(0.5));
  const double a_hertz = 0.44 * 0.5;
  const double P = 4.0 * a_hertz * a_hertz * a_hertz / 3.0;  // Hertz with R = E* = 1
  const double area_ratio =
      std::pow(a_hertz / solver.solve({LoadKind::load_per_indenter, P}).contact_radius, 2);
  EXPECT_NEAR(1.0 - 1.0 / area_ratio, 0.14, 0.005);
  EXPECT_LT(1.0 - 1.0 / area_ratio, 0.15);
  EXPECT_GT(area_ratio - 1.0, 0.15);
  const auto t = solver.solve({LoadKind::contact_radius, 0.44 * 0.5});
  const double ratio = t.isolated.contact_radius / t.contact_radius;
  EXPECT_NEAR(ratio - 1.0, 0.11, 0.005);
  EXPECT_NEAR(ratio * ratio - 1.0, 0.24, 0.01);
  EXPECT_GT(1.0 - 1.0 / (ratio * ratio), 0.15);
}

TEST(SeedFig7, ContactRadiiAtNominalPressure012) {
  // Fig. 7 caption: pbar' = 0.12 gives a' = 0.35 for l' = 1 and a' = 0.21 for l' = 0.5
  // (SEED-NOTES' exact periodic solution: a' = 0.352 at l' = 1).
  EXPECT_NEAR(LocalizationSolver(seed_problem(1.0)).solve(from_pbar_prime(0.12)).contact_radius,
              0.352, 1e-3);
  EXPECT_NEAR(LocalizationSolver(seed_problem(0.5)).solve(from_pbar_prime(0.12)).contact_radius,
              0.21, 5e-3);
}
