// Isolated-indenter pressure G(r): the seed's eq. (1.2) against the closed forms of Hertz and
// Sneddon, the general-profile path against the power law, and equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/geometry/indenter.hpp"
#include "pericontact/numerics/quadrature.hpp"

using namespace pericontact;

namespace {
// 2 pi int_0^a G(r) r dr with r = a sin t (smooth for square-root and logarithmic behaviour).
double integrated_load(const Indenter& indenter, double a) {
  const GaussLegendre rule(64, 0.0, 0.5 * M_PI);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double t = rule.nodes[i];
    sum += rule.weights[i] * indenter.isolated_pressure(a * std::sin(t), a) * a * a * std::sin(t) *
           std::cos(t);
  }
  return 2.0 * M_PI * sum;
}

std::vector<double> radii(double a) { return {0.05 * a, 0.3 * a, 0.6 * a, 0.9 * a, 0.99 * a}; }

Indenter quartic_table(double rmax, int rows) {
  // f = r^2/2 + r^4, tabulated
  std::vector<double> r, f;
  for (int i = 0; i < rows; ++i) {
    const double x = rmax * i / (rows - 1);
    r.push_back(x);
    f.push_back(0.5 * x * x + x * x * x * x);
  }
  return Indenter::table(r, f, "quartic");
}
}  // namespace

TEST(Indenter, SphereIsHertz) {
  // G = (2/(pi R)) sqrt(a^2 - r^2) per unit E*, P = 4 a^3/(3R), approach a^2/R.
  const double R = 2.0, a = 0.3;
  const auto s = Indenter::sphere(R);
  for (double r : radii(a))
    EXPECT_NEAR(s.isolated_pressure(r, a), 2.0 / (M_PI * R) * std::sqrt(a * a - r * r), 1e-14);
  EXPECT_NEAR(s.isolated_load(a), 4.0 * a * a * a / (3.0 * R), 1e-15);
  EXPECT_NEAR(s.isolated_contact_radius(s.isolated_load(a)), a, 1e-14);
}

TEST(Indenter, Eq12ReproducesHertz) {
  // The seed's eq. (1.2) evaluated literally (SEED-NOTES: exact for the paraboloid).
  const double R = 1.0, a = 0.2;
  const auto s = Indenter::sphere(R);
  for (double r : radii(a))
    EXPECT_NEAR(galin_pressure_direct(s, r, a), 2.0 / (M_PI * R) * std::sqrt(a * a - r * r), 1e-8)
        << "r/a = " << r / a;  // tolerance: the adaptive quadrature's, far below 1e-5 of G(0)
}

TEST(Indenter, Eq12ReproducesSneddonsCone) {
  // Sneddon: G = (tan(alpha)/2) arccosh(a/r) per unit E*.
  const double slope = 0.4, a = 0.5;
  const auto cone = Indenter::cone(slope);
  for (double r : radii(a)) {
    const double sneddon = 0.5 * slope * std::acosh(a / r);
    EXPECT_NEAR(cone.isolated_pressure(r, a), sneddon, 1e-14);
    EXPECT_NEAR(galin_pressure_direct(cone, r, a), sneddon, 1e-7 * (1.0 + sneddon));
  }
  EXPECT_NEAR(integrated_load(cone, a), cone.isolated_load(a), 1e-4 * cone.isolated_load(a))
      << "equilibrium; the log peak at r = 0 limits the 64-point rule";
}

TEST(Indenter, Eq12AgreesWithTheAbelFormForAPowerLaw) {
  // k = 3 has no textbook closed form for G: the Abel-form quadrature and eq. (1.2) are two
  // independent evaluations.
  const auto p = Indenter::power(2.0, 3.0);
  const double a = 0.4;
  for (double r : radii(a))
    EXPECT_NEAR(p.isolated_pressure(r, a), galin_pressure_direct(p, r, a),
                1e-7 * p.isolated_pressure(0.0, a));
}

TEST(Indenter, PowerLawTwoIsTheSphere) {
  const auto p = Indenter::power(0.25, 2.0);  // f = r^2/(2R) with R = 2
  const auto s = Indenter::sphere(2.0);
  for (double r : radii(0.3))
    EXPECT_NEAR(p.isolated_pressure(r, 0.3), s.isolated_pressure(r, 0.3), 1e-13);
  EXPECT_NEAR(p.isolated_load(0.3), s.isolated_load(0.3), 1e-15);
}

TEST(Indenter, TabulatedProfileIsLinearSuperpositionOfPowerLaws) {
  // G and P are linear in f: the table of f = r^2/2 + r^4 must give G_sphere(R=1) + G_power(1, 4).
  const auto table = quartic_table(0.6, 121);
  const auto sphere = Indenter::sphere(1.0);
  const auto quartic = Indenter::power(1.0, 4.0);
  const double a = 0.45;
  for (double r : radii(a)) {
    const double exact = sphere.isolated_pressure(r, a) + quartic.isolated_pressure(r, a);
    EXPECT_NEAR(table.isolated_pressure(r, a), exact, 2e-5 * exact)
        << "r/a = " << r / a << " (spline of 121 rows: error of order h^2 in f'')";
  }
  const double load = sphere.isolated_load(a) + quartic.isolated_load(a);
  EXPECT_NEAR(table.isolated_load(a), load, 2e-5 * load);
  EXPECT_NEAR(table.isolated_contact_radius(load), a, 2e-5 * a);
}

TEST(Indenter, EquilibriumOfTheIsolatedPressure) {
  // 2 pi int G r dr = P(a) for every smooth shape.
  const double a = 0.35;
  for (const auto& shape :
       {Indenter::sphere(1.3), Indenter::power(1.5, 2.5), quartic_table(0.5, 101)})
    EXPECT_NEAR(integrated_load(shape, a), shape.isolated_load(a), 1e-7 * shape.isolated_load(a))
        << shape.describe();
}

TEST(Indenter, FlatPunchIsBoussinesq) {
  // Per unit load: p = 1 / (2 pi a sqrt(a^2 - r^2)), which integrates to 1.
  const auto flat = Indenter::flat(0.2);
  EXPECT_NEAR(flat.isolated_pressure(0.1, 0.2), 1.0 / (2.0 * M_PI * 0.2 * std::sqrt(0.04 - 0.01)),
              1e-12);
  EXPECT_NEAR(integrated_load(flat, 0.2), 1.0, 1e-12);
  EXPECT_FALSE(flat.smooth());
}

TEST(Indenter, MalformedTablesAreRefused) {
  EXPECT_THROW(Indenter::table({0.0, 0.1, 0.2}, {0.0, 0.1, 0.2}), InputError);    // too short
  EXPECT_THROW(Indenter::table({0.1, 0.2, 0.3, 0.4}, {0, 0, 0, 0}), InputError);  // not from 0
  EXPECT_THROW(Indenter::table({0.0, 0.2, 0.2, 0.4}, {0, 0, 0, 0}), InputError);  // repeated r
  EXPECT_THROW(Indenter::table({0.0, 0.1, 0.2, NAN}, {0, 0, 0, 0}), InputError);  // not finite
  EXPECT_THROW(Indenter::power(1.0, 0.5), InputError);
  EXPECT_THROW(Indenter::cone(-0.1), InputError);
  try {
    Indenter::sphere(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "indenter.radius");
  }
}
