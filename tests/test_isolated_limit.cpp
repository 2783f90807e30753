// Widely spaced indenters behave as isolated ones: Hertz, Sneddon and Boussinesq are the limit
// of the periodic solution as the pitch grows, and the difference shrinks like (a/l)^3.
#include <gtest/gtest.h>

#include <cmath>

#include "pericontact/localization/localization_solver.hpp"

using namespace pericontact;

namespace {
SingleLevelSolution solve(const Indenter& indenter, double pitch, double load) {
  Problem problem{Material::from_contact_modulus(2.0), Lattice::hexagonal(pitch), indenter};
  return LocalizationSolver(problem).solve({LoadKind::load_per_indenter, load});
}
}  // namespace

TEST(IsolatedLimit, SphereTendsToHertz) {
  const auto sphere = Indenter::sphere(1.0);
  const double P = 1e-3;  // Hertz: a = (3 P R / (4 E*))^(1/3) = 0.0721
  const double a_hertz = std::cbrt(3.0 * P / (4.0 * 2.0));
  const double p0_hertz = 3.0 * P / (2.0 * M_PI * a_hertz * a_hertz);
  double previous = 0.0;
  for (double ratio : {100.0, 50.0, 25.0}) {  // pitch / a_hertz
    const auto s = solve(sphere, ratio * a_hertz, P);
    const double fraction = s.contact_area_fraction;
    const double error = std::abs(s.contact_radius / a_hertz - 1.0);
    // the neighbours' influence is of the order of the area fraction (nominal pressure / p_mean)
    EXPECT_LT(error, fraction) << "pitch/a = " << ratio;
    EXPECT_LT(std::abs(s.max_pressure / p0_hertz - 1.0), 2.0 * fraction);
    EXPECT_NEAR(s.isolated.contact_radius, a_hertz, 1e-9 * a_hertz);  // load met to 1e-10
    EXPECT_EQ(s.isolated.name, "Hertz");
    if (previous > 0.0) {
      // the nominal-pressure correction is N I(a) = (4/3) N a^3 / A + ..., of order (a/l)^3:
      // halving the pitch multiplies the error by about 8
      EXPECT_GT(error / previous, 7.0);
      EXPECT_LT(error / previous, 9.0);
    }
    previous = error;
  }
}

TEST(IsolatedLimit, ConeTendsToSneddon) {
  const double slope = 0.2, P = 2e-3, E = 2.0;
  const double a_sneddon = std::sqrt(2.0 * P / (M_PI * E * slope));  // P = (pi/2) E* tan(a) a^2
  const auto s = solve(Indenter::cone(slope), 80.0 * a_sneddon, P);
  EXPECT_LT(std::abs(s.contact_radius / a_sneddon - 1.0), s.contact_area_fraction);
  EXPECT_EQ(s.isolated.name, "Sneddon");
  EXPECT_TRUE(std::isnan(s.max_pressure));  // logarithmic peak at the centre
  // away from the centre the pressure is Sneddon's
  const double r = 0.5 * s.contact_radius;
  const double sneddon = 0.5 * E * slope * std::acosh(s.contact_radius / r);
  EXPECT_NEAR(s.pressure(r, 0.3), sneddon, 2.0 * s.contact_area_fraction * sneddon);
}

TEST(IsolatedLimit, FlatPunchTendsToBoussinesq) {
  const double a = 0.01, P = 1e-3;
  const auto s = solve(Indenter::flat(a), 100.0 * a, P);
  EXPECT_DOUBLE_EQ(s.contact_radius, a);
  EXPECT_NEAR(s.load_per_indenter, P, 1e-15);
  for (double r : {0.0, 0.5 * a, 0.9 * a}) {
    const double boussinesq = P / (2.0 * M_PI * a * std::sqrt(a * a - r * r));
    EXPECT_NEAR(s.pressure(r, 0.1), boussinesq, 2.0 * s.contact_area_fraction * boussinesq);
  }
}
