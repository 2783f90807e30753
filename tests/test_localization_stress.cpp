/// Stresses from the localization solution (Boussinesq integration over the spots plus the
/// nominal pressure beyond): Hertz's closed forms on the axis and at the surface (Johnson,
/// Contact Mechanics, 3.4), the uniform disc on its axis against a direct integration of the
/// point-force solution, the far field and the mean-stress conventions, the lattice's symmetry,
/// agreement with the exact Fourier-mode field of the same pressure, and the two methods on the
/// seed's Fig. 7 cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/numerics/quadrature.hpp"
#include "pericontact/stress/localization_stress.hpp"
#include "pericontact/stress/periodic_stress.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"

namespace {

using namespace pericontact;
constexpr double kPi = std::numbers::pi;
constexpr double kNu = 0.3;

/// Johnson (3.44): Hertz on the axis, per p0, with the contact radius 1.
StressTensor hertz_axis(double z) {
  StressTensor s;
  s.szz = -1.0 / (1.0 + z * z);
  s.sxx = s.syy =
      -(1.0 + kNu) * (1.0 - (z > 0.0 ? z * std::atan(1.0 / z) : 0.0)) + 0.5 / (1.0 + z * z);
  return s;
}

/// Johnson (3.43): Hertz at the surface, per p0: radial, hoop and normal stress at radius r.
std::array<double, 3> hertz_surface(double r) {
  if (r >= 1.0) {
    const double s = (1.0 - 2.0 * kNu) / (3.0 * r * r);
    return {s, -s, 0.0};
  }
  const double q = 1.0 - r * r;
  const double f =
      r > 0.0 ? (1.0 - 2.0 * kNu) / (3.0 * r * r) * (1.0 - std::pow(q, 1.5)) : 0.5 * (1 - 2 * kNu);
  return {f - std::sqrt(q), -f - 2.0 * kNu * std::sqrt(q), -std::sqrt(q)};
}

/// An isolated Hertz pressure (a = p0 = 1) on a lattice so sparse (l = 2000 a) that the other
/// spots' share, p-bar / p0 = 6e-7, is far below the tolerances.
LocalizationStress isolated_hertz() {
  const double P = 2.0 / 3.0 * kPi;
  return LocalizationStress(
      Lattice::hexagonal(2000.0), 1.0, P,
      [](double r, double) { return r < 1.0 ? std::sqrt(1.0 - r * r) : 0.0; }, kNu);
}

TEST(LocalizationStress, HertzOnTheAxisAllComponents) {
  const auto field = isolated_hertz();
  for (double z : {0.0, 1e-4, 1e-3, 0.01, 0.1, 0.3, 0.48, 0.6, 1.0, 2.0, 5.0}) {
    const StressTensor s = field.at(0.0, 0.0, z);
    const StressTensor e = hertz_axis(z);
    // measured: at most 1e-8 p0 (the near-surface polar scheme included)
    EXPECT_NEAR(s.szz, e.szz, 1e-7) << "z = " << z;
    EXPECT_NEAR(s.sxx, e.sxx, 1e-7) << "z = " << z;
    EXPECT_NEAR(s.syy, e.syy, 1e-7) << "z = " << z;
    // measured: 0 (the load is axisymmetric and the rules symmetric about the axis)
    EXPECT_NEAR(s.sxy, 0.0, 1e-12);
    EXPECT_NEAR(s.sxz, 0.0, 1e-12);
    EXPECT_NEAR(s.syz, 0.0, 1e-12);
  }
  // tau_max's maximum: 0.31 p0 at 0.48 a for nu = 0.3 (Johnson's two-figure values, hence
  // half a unit of the last figure)
  double best = 0.0, where = 0.0;
  for (int k = 1; k < 200; ++k) {
    const double z = 0.005 * k;
    const double t = measures(field.at(0.0, 0.0, z)).tau_max;
    if (t > best) best = t, where = z;
  }
  EXPECT_NEAR(best, 0.31, 0.005);
  EXPECT_NEAR(where, 0.48, 0.01);
}

TEST(LocalizationStress, HertzAtTheSurfaceInsideAndOutsideTheSpot) {
  const auto field = isolated_hertz();
  for (double r : {0.0, 0.2, 0.5, 0.9, 0.99, 0.999, 1.0, 1.001, 1.01, 1.2, 3.0}) {
    for (double angle : {0.0, 0.7}) {
      const double c = std::cos(angle), s = std::sin(angle);
      const StressTensor t = field.at(r * c, r * s, 0.0);
      const auto [rr, hoop, zz] = hertz_surface(r);
      // measured: at most 1.2e-8 p0
      EXPECT_NEAR(t.sxx, rr * c * c + hoop * s * s, 1e-7) << "r = " << r;
      EXPECT_NEAR(t.syy, rr * s * s + hoop * c * c, 1e-7) << "r = " << r;
      EXPECT_NEAR(t.sxy, (rr - hoop) * c * s, 1e-7) << "r = " << r;
      EXPECT_NEAR(t.szz, zz, 1e-9) << "r = " << r;
    }
  }
}

TEST(LocalizationStress, UniformDiscOnItsAxisAgainstDirectIntegration) {
  // The closed form against the point-force solution integrated over the disc in polar
  // coordinates (Gauss-Legendre in r, whose kernel is smooth on the axis for z > 0).
  const double A = 0.7;
  const GaussLegendre rule(200, 0.0, A);
  for (double z : {0.05, 0.3, 1.0, 4.0}) {
    StressTensor direct;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double r = rule.nodes[i];
      // the in-plane components averaged over the angle: (sxx + syy) / 2 of a force at (r, 0)
      const StressTensor s = boussinesq_point_force(r, 0.0, z, kNu);
      const double w = rule.weights[i] * 2.0 * kPi * r;
      direct.szz += w * s.szz;
      direct.sxx += w * 0.5 * (s.sxx + s.syy);
    }
    const StressTensor closed = uniform_disc_axis_stress(1.0, A, z, kNu);
    // measured: 4e-16 (the 200-point rule is exact to round-off for this smooth integrand)
    EXPECT_NEAR(closed.szz, direct.szz, 1e-10) << "z = " << z;
    EXPECT_NEAR(closed.sxx, direct.sxx, 1e-10) << "z = " << z;
  }
  // The same disc as a spot of the localization stresses (uniform pressure, sparse lattice).
  const LocalizationStress disc(
      Lattice::square(2000.0), A, kPi * A * A, [&](double r, double) { return r < A ? 1.0 : 0.0; },
      kNu);
  for (double z : {0.0, 0.01, 0.3, 1.0}) {
    const StressTensor s = disc.at(0.0, 0.0, z);
    const StressTensor e = uniform_disc_axis_stress(1.0, A, z, kNu);
    EXPECT_NEAR(s.szz, e.szz, 1e-6) << "z = " << z;  // measured 2e-12
    EXPECT_NEAR(s.sxx, e.sxx, 1e-6) << "z = " << z;
  }
}

TEST(LocalizationStress, DeepBelowTheFieldTendsToTheMeanStressConvention) {
  const double a = 0.2, l = 0.5, P = 2.0 / 3.0 * kPi * a * a;
  const auto hertz = [a](double r, double) {
    return r < a ? std::sqrt(1.0 - r * r / (a * a)) : 0.0;
  };
  for (MeanStress convention : {MeanStress::seed, MeanStress::uniaxial_strain, MeanStress::zero}) {
    const LocalizationStress field(Lattice::hexagonal(l), a, P, hertz, kNu, convention);
    const double pbar = field.nominal_pressure();
    const double mean = mean_in_plane_stress(convention, pbar, kNu);
    for (double z : {3.0 * l, 6.0 * l}) {
      const StressTensor s = field.at(0.15, 0.05, z);
      // measured: at most 2.6e-4 pbar (sxz at 3 l; the blend of the spots into the nominal
      // pressure over 2 l .. 4 l from the point), 1e-6 at 6 l
      EXPECT_NEAR(s.szz / pbar, -1.0, 5e-4) << "z = " << z;
      EXPECT_NEAR(s.sxx / pbar, mean / pbar, 5e-4) << "z = " << z;
      EXPECT_NEAR(s.syy / pbar, mean / pbar, 5e-4) << "z = " << z;
      EXPECT_NEAR(s.sxz / pbar, 0.0, 5e-4) << "z = " << z;
    }
  }
}

/// The seed's Fig. 7 cases: spheres R = 1, hexagonal lattice of pitch l, pbar' = 0.12.
Case fig7_case(double pitch, const std::string& method) {
  return read_case_string(
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\n"
      "pitch = " +
      std::to_string(pitch) +
      "\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\n"
      "pbar_prime = 0.12\n[solver]\nmethod = \"" +
      method + "\"\n");
}

/// R sigma R^T for a rotation by `angle` about z.
StressTensor rotated(const StressTensor& s, double angle) {
  const double c = std::cos(angle), n = std::sin(angle);
  StressTensor t;
  t.sxx = c * c * s.sxx - 2 * c * n * s.sxy + n * n * s.syy;
  t.syy = n * n * s.sxx + 2 * c * n * s.sxy + c * c * s.syy;
  t.sxy = c * n * (s.sxx - s.syy) + (c * c - n * n) * s.sxy;
  t.sxz = c * s.sxz - n * s.syz;
  t.syz = n * s.sxz + c * s.syz;
  t.szz = s.szz;
  return t;
}

TEST(LocalizationStress, HexagonalSymmetryOfTheField) {
  const Case input = fig7_case(1.0, "localization");
  const auto solution =
      LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
  const LocalizationStress field(input.problem.lattice, solution, kNu);
  const double pbar = field.nominal_pressure();
  const double x = 0.23, y = 0.11;
  for (double z : {0.0, 0.05, 0.2, 0.6}) {
    const StressTensor s = field.at(x, y, z);
    for (int k = 1; k < 6; ++k) {
      const double angle = k * kPi / 3.0;
      const StressTensor image = field.at(std::cos(angle) * x - std::sin(angle) * y,
                                          std::sin(angle) * x + std::cos(angle) * y, z);
      const StressTensor expected = rotated(s, angle);
      // measured: at most 3.1e-6 pbar (the tabulated spot pressure's interpolation)
      EXPECT_NEAR(image.sxx, expected.sxx, 2e-5 * pbar) << "z = " << z << ", k = " << k;
      EXPECT_NEAR(image.sxy, expected.sxy, 2e-5 * pbar) << "z = " << z << ", k = " << k;
      EXPECT_NEAR(image.sxz, expected.sxz, 2e-5 * pbar) << "z = " << z << ", k = " << k;
      EXPECT_NEAR(image.szz, expected.szz, 2e-5 * pbar) << "z = " << z << ", k = " << k;
    }
    // a mirror: y -> -y flips sxy and syz
    const StressTensor m = field.at(x, -y, z);
    EXPECT_NEAR(m.sxy, -s.sxy, 2e-5 * pbar);
    EXPECT_NEAR(m.syz, -s.syz, 2e-5 * pbar);
    EXPECT_NEAR(m.sxx, s.sxx, 2e-5 * pbar);
  }
}

TEST(StressMethods, SymmetryOfTheExactPeriodicField) {
  // The FFT solution's field on the rectangular cell (spot centre on a pixel corner): the mirror
  // x -> -x maps pixel centres onto pixel centres, so it holds to the solver's tolerance (1e-8);
  // the 60-degree rotation holds up to the pixelisation of the spots.
  const Case input = fig7_case(1.0, "fft");
  const StressField field(input.problem, solve(input.problem, input.load->spec, input.solver),
                          input.stress.field);
  const double pbar = field.nominal_pressure();
  const double x = 0.23, y = 0.11;
  for (double z : {0.05, 0.2, 0.6}) {
    const StressTensor s = field.at(x, y, z);
    const StressTensor m = field.at(-x, y, z);
    // measured: at most 1.8e-8 pbar
    EXPECT_NEAR(m.sxy, -s.sxy, 1e-6 * pbar);
    EXPECT_NEAR(m.sxz, -s.sxz, 1e-6 * pbar);
    EXPECT_NEAR(m.sxx, s.sxx, 1e-6 * pbar);
    EXPECT_NEAR(m.szz, s.szz, 1e-6 * pbar);
    const double angle = kPi / 3.0;
    const StressTensor image = field.at(std::cos(angle) * x - std::sin(angle) * y,
                                        std::sin(angle) * x + std::cos(angle) * y, z);
    const StressTensor expected = rotated(s, angle);
    // measured: at most 9e-6 pbar
    EXPECT_NEAR(image.sxx, expected.sxx, 2e-4 * pbar) << "z = " << z;
    EXPECT_NEAR(image.sxy, expected.sxy, 2e-4 * pbar) << "z = " << z;
    EXPECT_NEAR(image.szz, expected.szz, 2e-4 * pbar) << "z = " << z;
  }
}

TEST(LocalizationStress, SolutionOfASparseArrayGivesHertzStresses) {
  // The localization solution (its tabulated pressure) for spheres 40 contact radii apart:
  // Hertz's axis field with the solution's own a and p0, to the neighbours' small share.
  const Case input = read_case_string(
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 4.0\n"
      "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\ncontact_radius = 0.1\n");
  const auto solution =
      LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
  const LocalizationStress field(input.problem.lattice, solution, kNu);
  const double a = solution.contact_radius, p0 = solution.max_pressure;
  for (double z : {0.0, 0.1, 0.48, 1.0, 2.0}) {
    const StressTensor s = field.at(0.0, 0.0, z * a);
    const StressTensor e = hertz_axis(z);
    // measured: at most 1.2e-4 p0 (the other spots and the nominal pressure; pbar = 1.3e-3 p0)
    EXPECT_NEAR(s.szz / p0, e.szz, 1e-3) << "z = " << z;
    EXPECT_NEAR(s.sxx / p0, e.sxx, 1e-3) << "z = " << z;
  }
  for (double r : {0.5, 0.95, 1.5}) {
    const StressTensor s = field.at(r * a, 0.0, 0.0);
    const auto [rr, hoop, zz] = hertz_surface(r);
    EXPECT_NEAR(s.sxx / p0, rr, 1e-3) << "r = " << r;
    EXPECT_NEAR(s.syy / p0, hoop, 1e-3) << "r = " << r;
    EXPECT_NEAR(s.szz / p0, zz, 1e-3) << "r = " << r;
  }
}

TEST(LocalizationStress, SameFieldAsTheFourierModesOfTheSamePressure) {
  // The localization solution's pressure, rasterised on a fine grid of the rectangular cell
  // (4 x 4 sub-samples per pixel), gives an exact periodic field by the Fourier modes: the
  // spot integration and the blend into the nominal pressure must reproduce it.
  const double l = 0.5;
  const Case input = fig7_case(l, "localization");
  const auto solution =
      LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
  const PeriodicGrid grid{l, l * std::sqrt(3.0), 128, 222};
  const std::vector<double> p = localization_pressure_map(input.problem.lattice, solution, grid);
  const PeriodicStress exact(grid, p, kNu);
  const LocalizationStress field(input.problem.lattice, solution, kNu);
  const double pbar = field.nominal_pressure();
  const Vec2 hole = input.problem.lattice.deepest_hole();
  for (const Vec2 point : {Vec2{0.0, 0.0}, hole, Vec2{0.15, 0.05}}) {
    for (double z : {0.05 * l, 0.2 * l, 0.4 * l, 0.8 * l, 1.6 * l, 3.0 * l}) {
      const StressTensor s = field.at(point[0], point[1], z);
      const StressTensor e = exact.profile(point[0], point[1], {z}).front();
      // measured: at most 5.6e-4 pbar (szz at 3 l on Oz: the blend), 1.7e-4 near the surface
      // (mostly the rasterisation)
      for (auto [got, want] : {std::pair{s.sxx, e.sxx},
                               {s.syy, e.syy},
                               {s.szz, e.szz},
                               {s.sxy, e.sxy},
                               {s.sxz, e.sxz},
                               {s.syz, e.syz}})
        EXPECT_NEAR(got / pbar, want / pbar, 1e-3)
            << "(" << point[0] << ", " << point[1] << "), z = " << z;
    }
  }
}

TEST(LocalizationStress, TableCopyOfTheSpotPressure) {
  for (double pitch : {1.0, 0.5}) {
    const Case input = fig7_case(pitch, "localization");
    const auto solution =
        LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
    const SpotPressureTable table(solution.pressure);
    const double a = solution.contact_radius;
    double worst = 0.0;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 37; ++j) {
        const double r = a * i / 40.0, theta = 2.0 * kPi * j / 37.0 + 0.01;
        worst = std::max(worst, std::abs(table(r, theta) - solution.pressure(r, theta)));
      }
    // measured: 3.3e-7 (l' = 1), 1.9e-6 (l' = 0.5, a/l = 0.42)
    EXPECT_LT(worst / solution.max_pressure, 5e-6) << "l' = " << pitch;
  }
}

TEST(StressMethods, TauMaxAlongOzAndOprimeZAgreeForTheSeedFig7Cases) {
  // The localization method against the exact periodic FFT solution, each with its own
  // pressure: tau_max along the spot axis Oz and the unloaded zone's axis O'z, 0 <= z <= 1.5 l
  // (301 depths).
  for (double pitch : {1.0, 0.5}) {
    const Case loc = fig7_case(pitch, "localization");
    const Case fft = fig7_case(pitch, "fft");
    const StressField a(loc.problem, solve(loc.problem, loc.load->spec, loc.solver));
    const StressField b(fft.problem, solve(fft.problem, fft.load->spec, fft.solver));
    std::vector<double> depths;
    for (int k = 0; k <= 300; ++k) depths.push_back(0.005 * k * pitch);
    for (const Vec2 point : {a.spot_centre(), a.gap_centre()}) {
      const auto pa = a.profile(point[0], point[1], depths);
      const auto pb = b.profile(point[0], point[1], depths);
      double largest = 0.0, difference = 0.0;
      for (std::size_t k = 0; k < depths.size(); ++k) {
        const double ta = measures(pa[k]).tau_max, tb = measures(pb[k]).tau_max;
        largest = std::max(largest, tb);
        difference = std::max(difference, std::abs(ta - tb));
      }
      // measured (build/bench/stress_agreement): l' = 1: 0.10 % (Oz), 0.20 % (O'z);
      // l' = 0.5: 0.33 %, 0.86 %
      EXPECT_LT(difference / largest, 0.01)
          << "l' = " << pitch << " at (" << point[0] << ", " << point[1] << ")";
    }
  }
}

TEST(StressMethods, YieldOnsetOfASparseArrayIsHertzs) {
  // Spheres (R = 1, E* = 1) 50 contact radii apart at yield: Hertz's axis field (Johnson 3.44)
  // gives the largest von Mises stress c p0 (c = max |sigma_z - sigma_r| / p0, about 0.62 for
  // nu = 0.3) and the largest sigma_1 - sigma_3, the same on the axis; yield at p0 = Y / c, i.e.
  // P = (Y / c)^3 pi^3 R^2 / (6 E*^2), pbar = N P.
  double c = 0.0;
  for (int k = 1; k < 20000; ++k)
    c = std::max(c, std::abs(hertz_axis(k * 1e-4).szz - hertz_axis(k * 1e-4).sxx));
  const double Y = 0.01;
  const double P = std::pow(Y / c, 3) * kPi * kPi * kPi / 6.0;
  for (const std::string criterion : {"von_mises", "tresca"}) {
    const Case input = read_case_string(
        "[material]\ncontact_modulus = 1.0\nhalfspace_poisson = 0.3\n[lattice]\n"
        "kind = \"square\"\npitch = 1.0\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
        "[load]\nnominal_pressure = 1e-6\n[stress]\nmax_depth = 0.2\ncriterion = \"" +
        criterion + "\"\nyield_stress = 0.01\n");
    const YieldOnset onset =
        yield_onset(input.problem, input.load->spec, input.solver, input.stress);
    ASSERT_TRUE(onset.reached) << onset.note;
    // measured: 8.6e-5 (the other spots' share at a/l = 0.02)
    EXPECT_NEAR(onset.nominal_pressure / (P * input.problem.lattice.density()), 1.0, 1e-3)
        << criterion;
    EXPECT_NEAR(std::hypot(std::remainder(onset.where.x, 1.0), std::remainder(onset.where.y, 1.0)),
                0.0, 1e-3);  // on a spot's axis
  }
}

TEST(Lattice, DeepestHoleIsTheCentreOfTheUnloadedZone) {
  const Vec2 h = Lattice::hexagonal(1.0).deepest_hole();
  EXPECT_NEAR(h[0], 0.5, 1e-12);
  EXPECT_NEAR(h[1], 0.5 / std::sqrt(3.0), 1e-12);
  const Vec2 s = Lattice::square(2.0).deepest_hole();
  EXPECT_NEAR(s[0], 1.0, 1e-12);
  EXPECT_NEAR(s[1], 1.0, 1e-12);
  // An elongated rectangle (its first shells are collinear) and a skewed, non-reduced basis of
  // the hexagonal lattice.
  const Vec2 r = Lattice::custom({1.0, 0.0}, {0.0, 3.5}).deepest_hole();
  EXPECT_NEAR(std::hypot(r[0], r[1]), std::hypot(0.5, 1.75), 1e-12);
  EXPECT_NEAR(std::abs(r[0]), 0.5, 1e-12);
  EXPECT_NEAR(std::abs(r[1]), 1.75, 1e-12);
  const Vec2 k = Lattice::custom({1.0, 0.0}, {2.5, std::sqrt(3.0) / 2.0}).deepest_hole();
  EXPECT_NEAR(std::hypot(k[0], k[1]), 1.0 / std::sqrt(3.0), 1e-12);
}

}  // namespace
