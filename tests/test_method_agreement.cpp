/// Two independent methods on one problem: Goryacheva's localization method (rings = 1) and the
/// exact periodic FFT solution agree on the contact radius within 0.5 % for a/l <= 0.4 on
/// hexagonal and square lattices of spheres. Beyond touching only the exact solver applies: at
/// the seed's l' = 0.2, P' = 0.0044 the spots grow into rounded hexagons covering about 0.92 of
/// the surface, more than touching circles can (pi / (2 sqrt 3) = 0.907).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/io/case_reader.hpp"

namespace {

using namespace pericontact;

Case sphere_case(const std::string& lattice, double a_over_l, int points_per_radius) {
  return read_case_string("[material]\ncontact_modulus = 1\n[lattice]\nkind = \"" + lattice +
                          "\"\npitch = 1\n[indenter]\nshape = \"sphere\"\nradius = 4\n"
                          "[load]\ncontact_radius = " +
                          std::to_string(a_over_l) + "\n[solver]\npoints_per_radius = " +
                          std::to_string(points_per_radius) + "\n");
}

struct Agreement {
  const char* lattice;
  double a_over_l;
};

class MethodsAgree : public ::testing::TestWithParam<Agreement> {};

TEST_P(MethodsAgree, ContactRadiusWithinHalfAPercent) {
  const Agreement c = GetParam();
  const Case input = sphere_case(c.lattice, c.a_over_l, 32);
  const SingleLevelSolution local =
      LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
  const PeriodicResult exact = solve_periodic(
      input.problem, {LoadKind::nominal_pressure, local.nominal_pressure}, input.solver.fft);
  ASSERT_TRUE(exact.field.report.converged);
  ASSERT_EQ(static_cast<int>(exact.spots.size()), exact.indenters_per_cell);
  const double a = exact.figures.contact_radius;
  // Measured: |difference| <= 0.1 % at 32 pixels per radius (0.05 % discretisation error).
  EXPECT_NEAR(local.contact_radius, a, 0.005 * a) << c.lattice << " a/l = " << c.a_over_l;
  // The load per indenter is the one prescribed, on both sides.
  // (both hold the load far tighter: 1e-10 localization, 1e-13 FFT)
  EXPECT_NEAR(exact.load_per_indenter, local.load_per_indenter, 1e-9 * local.load_per_indenter);
}

INSTANTIATE_TEST_SUITE_P(Lattices, MethodsAgree,
                         ::testing::Values(Agreement{"hexagonal", 0.2}, Agreement{"hexagonal", 0.3},
                                           Agreement{"hexagonal", 0.4}, Agreement{"square", 0.2},
                                           Agreement{"square", 0.3}, Agreement{"square", 0.4}));

TEST(BeyondTouching, DenseHexagonalArrayCoversMoreThanTouchingCircles) {
  // Seed Fig. 4, curve 3: l' = 0.2, P' = 0.0044.
  const Case input = read_case_string(
      "[material]\ncontact_modulus = 1\n[lattice]\nkind = \"hexagonal\"\npitch = 0.2\n"
      "[indenter]\nshape = \"sphere\"\nradius = 1\n[load]\nP_prime = 0.0044\n"
      "[solver]\nmethod = \"fft\"\ngrid = [120, 210]\n");
  const PeriodicResult exact = solve_periodic(input.problem, input.load->spec, input.solver.fft);
  ASSERT_TRUE(exact.field.report.converged);
  const double touching = std::numbers::pi / (2.0 * std::sqrt(3.0));
  EXPECT_GT(exact.figures.contact_area_fraction, touching);
  // measured 0.9206 here, 0.9203 on 160 x 280: 0.01 is the spread between grids (0.4-0.7 %)
  // with margin
  EXPECT_NEAR(exact.figures.contact_area_fraction, 0.92, 0.01);
  // Not round any more: a hexagon has roundness 0.909, a disc about 1 (measured 0.948).
  for (const Spot& spot : exact.spots) EXPECT_LT(spot.roundness, 0.97);
}

}  // namespace
