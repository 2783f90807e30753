// The localization solver: equilibrium, lattice symmetry, convergence under refinement, the
// nominal-pressure model in closed form, dimensional scaling and the touching limit.
#include <gtest/gtest.h>

#include <cmath>

#include "pericontact/error.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/numerics/quadrature.hpp"

using namespace pericontact;

namespace {
Problem hexagonal_spheres(double pitch, double R = 1.0, double E = 1.0) {
  return {Material::from_contact_modulus(E), Lattice::hexagonal(pitch), Indenter::sphere(R)};
}

// int p dA over the spot from the Nyström interpolant on an independent polar grid
// (Gauss–Legendre in t, r = a sin t; trapezoid in theta offset from the solver's nodes).
double integrate_pressure(const SingleLevelSolution& s) {
  const double a = s.contact_radius;
  const GaussLegendre rule(40, 0.0, 0.5 * M_PI);
  const int nt = 90;
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double t = rule.nodes[i];
    for (int m = 0; m < nt; ++m) {
      const double theta = 2.0 * M_PI * (m + 0.37) / nt;
      sum += rule.weights[i] * a * a * std::sin(t) * std::cos(t) * (2.0 * M_PI / nt) *
             s.pressure(a * std::sin(t), theta);
    }
  }
  return sum;
}

double solve_radius(const Problem& problem, LocalizationOptions options, double P) {
  return LocalizationSolver(problem, options)
      .solve({LoadKind::load_per_indenter, P})
      .contact_radius;
}
}  // namespace

class Equilibrium : public ::testing::TestWithParam<double> {};

TEST_P(Equilibrium, IntegratedPressureIsTheLoad) {
  // int p dA = P on each spot; a dense case where the neighbours matter.
  const double pitch = GetParam();
  const auto s =
      LocalizationSolver(hexagonal_spheres(pitch)).solve({LoadKind::load_per_indenter, 2.8e-3});
  // tolerance: at a/l = 0.45 the default discretisation's own error in P is a few 1e-6
  // (docs/validation.md); the independent 40 x 90 grid adds less than 1e-6
  EXPECT_NEAR(integrate_pressure(s), s.load_per_indenter, 1e-5 * s.load_per_indenter)
      << "a/l = " << s.contact_radius / pitch;
  EXPECT_NEAR(s.load_per_indenter, 2.8e-3, 1e-9 * 2.8e-3);  // met to the solver's 1e-10
  EXPECT_NEAR(s.nominal_pressure, s.load_per_indenter * Lattice::hexagonal(pitch).density(), 1e-15);
}
INSTANTIATE_TEST_SUITE_P(Pitches, Equilibrium, ::testing::Values(1.0, 0.5, 0.3, 0.25));

TEST(Localization, PressureHasTheLatticeSymmetry) {
  // Solved on all nodes without the symmetry reduction, p(r, theta) must still be invariant
  // under the hexagonal group: rotation by 60 degrees and reflection about the neighbour axis.
  // Tolerance 1e-9: the node set is itself symmetric, so only round-off of the solve remains.
  LocalizationOptions full;
  full.use_symmetry = false;
  const auto s =
      LocalizationSolver(hexagonal_spheres(0.25), full).solve({LoadKind::contact_radius, 0.11});
  for (double r : {0.02, 0.06, 0.1}) {
    for (double theta : {0.1, 0.4, 0.9}) {
      const double p = s.pressure(r, theta);
      EXPECT_NEAR(s.pressure(r, theta + M_PI / 3.0), p, 1e-9 * p);
      EXPECT_NEAR(s.pressure(r, -theta), p, 1e-9 * p);
    }
  }
  // ... and the reduced solve gives the same answer
  const auto reduced =
      LocalizationSolver(hexagonal_spheres(0.25)).solve({LoadKind::contact_radius, 0.11});
  EXPECT_NEAR(reduced.load_per_indenter, s.load_per_indenter,
              1e-12 * s.load_per_indenter);  // same equations
  EXPECT_LT(reduced.report.unknowns * 6, s.report.unknowns);
}

TEST(Localization, SquareLatticeHasFourfoldSymmetry) {
  Problem problem{Material::from_contact_modulus(1.0), Lattice::square(0.3), Indenter::sphere(1.0)};
  LocalizationOptions full;
  full.use_symmetry = false;
  const auto s = LocalizationSolver(problem, full).solve({LoadKind::contact_radius, 0.12});
  const double p = s.pressure(0.09, 0.2);  // tolerances below: round-off, as for D6
  EXPECT_NEAR(s.pressure(0.09, 0.2 + M_PI / 2.0), p, 1e-9 * p);
  EXPECT_NEAR(s.pressure(0.09, M_PI / 2.0 - 0.2), p, 1e-9 * p);  // reflection about the diagonal
  // not sixfold: the pressure toward a neighbour differs from that 60 degrees away
  EXPECT_GT(std::abs(s.pressure(0.115, 0.0) - s.pressure(0.115, M_PI / 3.0)), 1e-3 * p);
}

class Convergence : public ::testing::TestWithParam<double> {};

TEST_P(Convergence, DefaultResolutionMeetsTheAccuracyTarget) {
  // Self-convergence: the default discretisation against a much finer one, a to 1e-5 or better;
  // and the error falls as angular nodes are added.
  const double pitch = 0.25;
  const auto problem = hexagonal_spheres(pitch);
  const double a_over_l = GetParam();
  // the load that gives this a/l (from a fine solve at prescribed radius)
  LocalizationOptions fine;
  fine.radial_nodes = 24;
  fine.angular_nodes = 360;
  fine.angular_clustering = 0.7;
  const double P = LocalizationSolver(problem, fine)
                       .solve({LoadKind::contact_radius, a_over_l * pitch})
                       .load_per_indenter;
  const double reference = a_over_l * pitch;
  const double a_default = solve_radius(problem, {}, P);
  EXPECT_LT(std::abs(a_default / reference - 1.0), 1e-5);
  double previous = 1.0;
  for (int nt : {12, 24, 48}) {
    LocalizationOptions coarse;
    coarse.radial_nodes = 12;
    coarse.angular_nodes = nt;
    coarse.angular_clustering = 0.0;
    const double error = std::abs(solve_radius(problem, coarse, P) / reference - 1.0);
    EXPECT_LT(error, previous) << nt << " angular nodes";
    previous = error;
  }
}
INSTANTIATE_TEST_SUITE_P(SpotDensities, Convergence, ::testing::Values(0.15, 0.3, 0.45, 0.49));

TEST(Localization, NoRingsIsTheNominalPressureModel) {
  // n = 0: p = E* G + N P Q(r, A_0), so P = E* P_Hertz(a) / (1 - N I), I = int Q dA
  // = 2 A^2 arctan(a/b) - 2 a b, b^2 = A^2 - a^2, A_0^2 = 1/(pi N).
  const double pitch = 0.3, a = 0.12, R = 1.0, E = 1.0;
  LocalizationOptions options;
  options.rings = 0;
  const auto s = LocalizationSolver(hexagonal_spheres(pitch, R, E), options)
                     .solve({LoadKind::contact_radius, a});
  const double N = 2.0 / (std::sqrt(3.0) * pitch * pitch);
  const double A2 = 1.0 / (M_PI * N);
  const double b = std::sqrt(A2 - a * a);
  const double I = 2.0 * A2 * std::atan(a / b) - 2.0 * a * b;
  const double expected = E * 4.0 * a * a * a / (3.0 * R) / (1.0 - N * I);
  EXPECT_NEAR(s.load_per_indenter, expected,
              1e-8 * expected);  // 8 radial nodes integrate Q to ~1e-9
  EXPECT_NEAR(s.report.outer_radius, std::sqrt(A2), 1e-14);
}

TEST(Localization, SpheresScaleWithAOverLAlone) {
  // For the paraboloid the problem has one length scale ratio: P R / (E* l^3) is a function of
  // a/l. Two arrays with different R, l and E* at the same a/l must agree.
  const auto s1 =
      LocalizationSolver(hexagonal_spheres(0.3, 1.0, 1.0)).solve({LoadKind::contact_radius, 0.12});
  const auto s2 = LocalizationSolver(hexagonal_spheres(0.06, 7.0, 3.0))
                      .solve({LoadKind::contact_radius, 0.024});
  EXPECT_NEAR(s1.load_per_indenter * 1.0 / (1.0 * 0.027),
              s2.load_per_indenter * 7.0 / (3.0 * 0.000216), 1e-9 * s1.load_per_indenter / 0.027);
}

TEST(Localization, MoreRingsConverge) {
  // The kernel series (1.5) converges: successive rings change the radius less and less.
  const auto problem = hexagonal_spheres(0.25);
  double a[4];
  for (int n = 0; n < 4; ++n) {
    LocalizationOptions options;
    options.rings = n;
    a[n] = solve_radius(problem, options, 2.8e-3);
  }
  EXPECT_GT(std::abs(a[0] - a[1]), std::abs(a[1] - a[2]));
  EXPECT_GT(std::abs(a[1] - a[2]), std::abs(a[2] - a[3]));
  EXPECT_LT(std::abs(a[1] / a[2] - 1.0), 2e-3);  // the seed: n = 1 is enough (Fig. 3)
}

TEST(Localization, LoadsThatMakeSpotsTouchAreRefused) {
  const auto problem = hexagonal_spheres(0.2);
  LocalizationSolver solver(problem);
  EXPECT_THROW(solver.solve({LoadKind::load_per_indenter, 0.01}), ModelLimitError);
  EXPECT_THROW(solver.solve({LoadKind::contact_radius, 0.1}), ModelLimitError);
  EXPECT_NO_THROW(solver.solve({LoadKind::contact_radius, 0.0995}));
  try {
    solver.solve({LoadKind::load_per_indenter, -1.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "load.load_per_indenter");
  }
}

TEST(Localization, FlatPunchCarriesItsLoadAndKeepsItsRadius) {
  Problem problem{Material::from_contact_modulus(1.0), Lattice::hexagonal(0.3),
                  Indenter::flat(0.1)};
  const auto s = LocalizationSolver(problem).solve({LoadKind::nominal_pressure, 0.05});
  EXPECT_DOUBLE_EQ(s.contact_radius, 0.1);
  EXPECT_NEAR(integrate_pressure(s), s.load_per_indenter, 1e-4 * s.load_per_indenter)
      << "the 1/sqrt edge singularity limits the independent grid";
  EXPECT_THROW(LocalizationSolver(problem).solve({LoadKind::contact_radius, 0.1}), InputError);
  // the neighbours push the pressure toward the centre relative to Boussinesq's distribution
  const double a = 0.1, P = s.load_per_indenter;
  EXPECT_GT(s.pressure(0.0, 0.0), P / (2.0 * M_PI * a * a));
}
