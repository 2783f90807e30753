/// Sliding with Coulomb friction: the stresses of a sliding Hertz contact (a sparse array,
/// a/l = 0.1, whose spots are nearly isolated) against Hamilton's explicit results for the
/// sliding sphere (Proc. IMechE 197C, 1983): the largest tensile stress, at the trailing edge,
/// p0 [(1 - 2 nu)/3 + (4 + nu) pi mu / 8]; first yield below the surface for small mu and at
/// the surface above mu of about 0.3; the two methods' fields agree.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/geometry/friction.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/solve.hpp"

namespace {

namespace pc = pericontact;
constexpr double kNu = 0.3;

/// Spheres R = 1 on a square lattice of pitch 1, elastically similar (E = 1, nu = 0.3: beta =
/// 0), at the Hertz load of a = 0.1.
pc::Problem sparse_spheres() {
  return pc::Problem(pc::Material::from_young(1.0, kNu, 1.0, kNu), pc::Lattice::square(1.0),
                     pc::Indenter::sphere(1.0));
}
double hertz_load(const pc::Problem& p) {
  const double a = 0.1;
  return 4.0 * p.material.contact_modulus * a * a * a / 3.0;
}

pc::Solution fft_solution(const pc::Problem& problem, int n) {
  pc::SolverOptions options;
  options.method = pc::Method::fft;
  options.fft.nx = options.fft.ny = n;
  options.fft.target_error = 0.0;
  options.fft.error_estimate = false;
  return pc::solve(problem, pc::LoadSpec{pc::LoadKind::load_per_indenter, hertz_load(problem)},
                   options);
}

pc::StressFieldOptions sliding(double mu) {
  pc::StressFieldOptions o;
  o.friction = pc::Friction{mu, 0.0};
  return o;
}

TEST(SlidingHertz, TheTensileStressAtTheTrailingEdgeIsHamiltons) {
  // The largest principal stress at the trailing edge (x = -a, y = 0, z = 0) on three grids:
  // the pressure's square-root edge makes it converge as h^0.6 or so; extrapolated from the
  // three (Richardson with the observed order) it is Hamilton's value.
  const pc::Problem problem = sparse_spheres();
  const double mu = 0.2;
  double s1[3], p0 = 0.0, a = 0.0;
  const int grids[3] = {256, 512, 1024};
  for (int g = 0; g < 3; ++g) {
    const pc::Solution s = fft_solution(problem, grids[g]);
    const pc::StressField field(problem, s, sliding(mu));
    p0 = s.isolated->max_pressure;  // Hertz's p0 at this load
    a = s.isolated->contact_radius;
    // the largest over the trailing edge's neighbourhood on the axis (the grid's band limit
    // smooths the edge over a pixel or two)
    s1[g] = -1.0;
    for (int k = 0; k <= 200; ++k) {
      const double x = -a * (0.85 + 0.3 * k / 200.0);
      s1[g] = std::max(s1[g], pc::measures(field.at(x, 0.0, 0.0)).s1);
    }
  }
  const double hamilton =
      p0 * ((1.0 - 2.0 * kNu) / 3.0 + (4.0 + kNu) * std::numbers::pi * mu / 8.0);
  // Each halving of the pixel brings it closer, by a factor of 1.5 or more (measured: 16.5 %,
  // 7.9 %, 4.4 % below Hamilton's value on 256, 512, 1024 pixels, 10 to 100 per radius) ...
  const double e0 = hamilton - s1[0], e1 = hamilton - s1[1], e2 = hamilton - s1[2];
  EXPECT_GT(e0, 0.0);
  EXPECT_GT(e0 / e1, 1.5) << s1[0] << " " << s1[1] << " " << s1[2];
  EXPECT_GT(e1 / e2, 1.5) << s1[0] << " " << s1[1] << " " << s1[2];
  EXPECT_LT(e2 / hamilton, 0.05);
  // ... and extrapolated with the observed order it is within 3 % (measured 2.1 %: the
  // neighbours, the half-space's a/R = 0.1 and the order still settling).
  const double order = std::log2((s1[1] - s1[0]) / (s1[2] - s1[1]));  // from the values alone
  const double extrapolated = s1[2] + (s1[2] - s1[1]) / (std::pow(2.0, order) - 1.0);
  EXPECT_NEAR(extrapolated / hamilton, 1.0, 0.03) << s1[0] << " " << s1[1] << " " << s1[2];
  // and the leading edge is in compression from the friction: smaller than the trailing one
  const pc::Solution s = fft_solution(problem, 256);
  const pc::StressField field(problem, s, sliding(mu));
  EXPECT_LT(pc::measures(field.at(a, 0.0, 0.0)).s1, 0.5 * s1[0]);
}

TEST(SlidingHertz, FirstYieldMovesToTheSurfaceAboveAFrictionOfAboutPointThree) {
  const pc::Problem problem = sparse_spheres();
  const pc::Solution s = fft_solution(problem, 256);
  const double a = s.isolated->contact_radius;
  const auto maxima = [&](double mu) {
    const pc::StressField field(problem, s, sliding(mu));
    return pc::stress_maxima(field, 3.0 * a);
  };
  // mu = 0.2: von Mises largest below the surface (Hamilton: z about 0.45 a, moved ahead of the
  // centre, toward the leading edge).
  const pc::StressMaxima low = maxima(0.2);
  EXPECT_GT(low.von_mises.z, 0.35 * a);
  EXPECT_LT(low.von_mises.z, 0.55 * a);
  EXPECT_GT(std::remainder(low.von_mises.x, 1.0), 0.1 * a);
  // mu = 0.4: at the surface, at the trailing edge.
  const pc::StressMaxima high = maxima(0.4);
  EXPECT_EQ(high.von_mises.z, 0.0);
  EXPECT_NEAR(std::remainder(high.von_mises.x, 1.0), -a, 0.1 * a);
  // without friction: below the surface on the axis (Hertz: z = 0.48 a for nu = 0.3)
  const pc::StressMaxima none = maxima(0.0);
  EXPECT_NEAR(none.von_mises.z / a, 0.48, 0.03);
  EXPECT_NEAR(std::remainder(none.von_mises.x, 1.0), 0.0, 0.02 * a);
}

TEST(SlidingHertz, BothMethodsGiveOneField) {
  // The localization method's field (its spots' quadrature and the friction's periodic field)
  // against the exact method's, below the surface where both are converged.
  const pc::Problem problem = sparse_spheres();
  const pc::Solution exact = fft_solution(problem, 512);
  pc::SolverOptions options;
  const pc::Solution local = pc::solve(
      problem, pc::LoadSpec{pc::LoadKind::load_per_indenter, hertz_load(problem)}, options);
  const pc::StressField f_exact(problem, exact, sliding(0.3));
  const pc::StressField f_local(problem, local, sliding(0.3));
  const double a = local.contact_radius;
  double worst = 0.0, scale = 0.0;
  for (const double x : {-0.8 * a, 0.0, 0.5 * a})
    for (const double z : {0.2 * a, 0.5 * a, a}) {
      const pc::StressTensor e = f_exact.at(x, 0.1 * a, z), l = f_local.at(x, 0.1 * a, z);
      for (const auto& [u, v] : {std::pair{e.sxx, l.sxx},
                                 {e.syy, l.syy},
                                 {e.szz, l.szz},
                                 {e.sxz, l.sxz},
                                 {e.syz, l.syz},
                                 {e.sxy, l.sxy}})
        worst = std::max(worst, std::abs(u - v));
      scale = std::max(scale, std::abs(e.szz));
    }
  EXPECT_LT(worst / scale, 0.01);  // measured 0.02 % of the largest |sigma_zz| there
}

}  // namespace

namespace {

/// A rigid sphere on an elastic half-space (beta = (1 - 2 nu) / (2 (1 - nu)) = 0.286), sliding
/// with mu along `direction`, by the FFT method on 128^2 of a unit square cell.
pc::Solution rigid_sliding(double mu, double direction) {
  const pc::Problem problem(
      pc::Material::from_young(std::numeric_limits<double>::infinity(), 0.0, 1.0, kNu),
      pc::Lattice::square(1.0), pc::Indenter::sphere(1.0));
  pc::SolverOptions options;
  options.method = pc::Method::fft;
  options.fft.nx = options.fft.ny = 128;
  options.fft.target_error = 0.0;
  options.fft.error_estimate = false;
  options.fft.solver.tolerance = 1e-11;
  options.fft.friction_coupling = mu * *problem.material.dundurs_beta;
  options.fft.friction_direction = direction;
  return pc::solve(problem, pc::LoadSpec{pc::LoadKind::nominal_pressure, 0.002}, options);
}

/// The pressure's centroid along x about the indenter at the origin (the cell wrapped round).
double centroid_x(const pc::Solution& s) {
  const pc::FftSolution& f = s.fft->field;
  double sum = 0.0, moment = 0.0;
  for (int i = 0; i < f.grid.nx; ++i)
    for (int j = 0; j < f.grid.ny; ++j) {
      const double p = f.pressure[static_cast<std::size_t>(i) * f.grid.ny + j];
      sum += p;
      moment += p * pc::periodic_offset(f.grid.x(i), f.grid.lx);
    }
  return moment / sum;
}

}  // namespace

TEST(SlidingDissimilar, BetaIsDundursForARigidIndenter) {
  EXPECT_NEAR(pc::dundurs_beta(std::numeric_limits<double>::infinity(), 0.0, 1.0, 0.3), 0.4 / 1.4,
              1e-15);
  EXPECT_EQ(pc::dundurs_beta(2.0, 0.3, 2.0, 0.3), 0.0);  // similar bodies
  // swapping the bodies' materials flips its sign
  EXPECT_NEAR(pc::dundurs_beta(1.0, 0.2, 3.0, 0.4), -pc::dundurs_beta(3.0, 0.4, 1.0, 0.2), 1e-15);
}

TEST(SlidingDissimilar, TheCoupledPressureShiftsInProportionAndMirrorsWithTheDirection) {
  // The friction traction's normal displacement tilts the pressure along the sliding direction:
  // at first order the centroid moves in proportion to mu beta; sliding the other way mirrors
  // the pressure; across the direction nothing moves; the load stays the load.
  const pc::Solution none = rigid_sliding(0.0, 0.0);
  const pc::Solution a = rigid_sliding(0.1, 0.0), b = rigid_sliding(0.2, 0.0);
  const pc::Solution back = rigid_sliding(0.2, std::numbers::pi);
  ASSERT_TRUE(a.converged() && b.converged() && back.converged());
  EXPECT_NEAR(centroid_x(none), 0.0, 1e-12);
  const double da = centroid_x(a), db = centroid_x(b);
  EXPECT_GT(std::abs(da), 1e-4 * a.contact_radius);
  EXPECT_NEAR(db / da, 2.0, 0.05);  // linear in mu beta (measured within 1 %)
  EXPECT_NEAR(centroid_x(back), -db, 1e-9);
  const pc::FftSolution& f = b.fft->field;
  const pc::FftSolution& g = back.fft->field;
  // The pixel centres sit at (i + 1/2) dx: x -> -x maps pixel i to nx - 1 - i.
  double mirror = 0.0, peak = 0.0;
  for (int i = 0; i < f.grid.nx; ++i)
    for (int j = 0; j < f.grid.ny; ++j) {
      const double p = f.pressure[static_cast<std::size_t>(i) * f.grid.ny + j];
      const double q = g.pressure[static_cast<std::size_t>(f.grid.nx - 1 - i) * f.grid.ny + j];
      mirror = std::max(mirror, std::abs(p - q));
      peak = std::max(peak, p);
    }
  EXPECT_LT(mirror, 1e-8 * peak);
  EXPECT_NEAR(b.nominal_pressure, 0.002, 1e-12);
  // Sliding along y moves the centroid along y only.
  const pc::Solution across = rigid_sliding(0.2, std::numbers::pi / 2);
  EXPECT_NEAR(centroid_x(across), 0.0, 1e-9);
}
