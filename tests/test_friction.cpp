/// Sliding with Coulomb friction: the stresses of a sliding Hertz contact (a sparse array,
/// a/l = 0.1, whose spots are nearly isolated) against Hamilton's explicit results for the
/// sliding sphere (Proc. IMechE 197C, 1983): the largest tensile stress, at the trailing edge,
/// p0 [(1 - 2 nu)/3 + (4 + nu) pi mu / 8]; first yield below the surface for small mu and at
/// the surface above mu of about 0.3; the two methods' fields agree.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/geometry/friction.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/numerics/quadrature.hpp"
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

TEST(CerrutiPointForce, IsInEquilibriumCompatibleAndCarriesItsForce) {
  // The point-force field of a unit tangential force along (cos 0.4, sin 0.4): div sigma = 0 and
  // the Beltrami-Michell equations (1 + nu) lap sigma_ij + d_i d_j tr sigma = 0 (central
  // differences), a free surface away from the force, and -sigma_iz integrated over a plane
  // z = h gives the force (Gauss-Legendre in the radius, to r = 400 h, the tail closed-form).
  const double fx = std::cos(0.4), fy = std::sin(0.4);
  const auto field = [&](const std::array<double, 3>& p) {
    const pc::StressTensor s = pc::cerruti_point_force(p[0], p[1], p[2], kNu, fx, fy);
    return std::array<std::array<double, 3>, 3>{
        {{s.sxx, s.sxy, s.sxz}, {s.sxy, s.syy, s.syz}, {s.sxz, s.syz, s.szz}}};
  };
  for (const std::array<double, 3> p :
       {std::array<double, 3>{0.3, 0.7, 0.4}, {-1.1, 0.2, 0.05}, {0.5, -0.4, 2.0}}) {
    const double scale = 1.0 / (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);  // ~ |sigma|
    const auto at = [&](int i, double h, int j = 0, double k = 0.0) {
      std::array<double, 3> q = p;
      q[i] += h;
      q[j] += k;
      return field(q);
    };
    const double h = 1e-5 * std::sqrt(1.0 / scale);
    for (int i = 0; i < 3; ++i) {
      double div = 0.0;
      for (int j = 0; j < 3; ++j) div += (at(j, h)[i][j] - at(j, -h)[i][j]) / (2.0 * h);
      EXPECT_LT(std::abs(div), 1e-6 * scale / std::sqrt(1.0 / scale));
    }
    const double g = 1e-3 * std::sqrt(1.0 / scale);
    const auto trace = [](const std::array<std::array<double, 3>, 3>& t) {
      return t[0][0] + t[1][1] + t[2][2];
    };
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        double lap = 0.0;
        for (int k = 0; k < 3; ++k)
          lap += (at(k, g)[i][j] - 2.0 * field(p)[i][j] + at(k, -g)[i][j]) / (g * g);
        const double dd = (trace(at(i, g, j, g)) - trace(at(i, g, j, -g)) - trace(at(i, -g, j, g)) +
                           trace(at(i, -g, j, -g))) /
                          (4.0 * g * g);
        EXPECT_LT(std::abs((1.0 + kNu) * lap + dd), 1e-4 * std::abs(lap) + 1e-4 * scale * scale)
            << i << j;
      }
  }
  const pc::StressTensor surface = pc::cerruti_point_force(0.3, -0.2, 0.0, kNu, fx, fy);
  EXPECT_EQ(surface.szz, 0.0);
  EXPECT_EQ(surface.sxz, 0.0);
  EXPECT_EQ(surface.syz, 0.0);
  const double depth = 0.5, reach = 400.0 * depth;
  const pc::GaussLegendre radial(64, 0.0, 1.0);
  double force_x = 0.0, force_y = 0.0, force_z = 0.0;
  for (int k = 0; k < 64; ++k) {
    // r = reach u^2 clusters the nodes under the force
    const double u = radial.nodes[k], r = reach * u * u, w = radial.weights[k] * 2.0 * reach * u;
    for (int j = 0; j < 64; ++j) {
      const double t = 2.0 * std::numbers::pi * (j + 0.5) / 64;
      const pc::StressTensor s =
          pc::cerruti_point_force(r * std::cos(t), r * std::sin(t), depth, kNu, fx, fy);
      const double da = w * r * 2.0 * std::numbers::pi / 64;
      force_x -= s.sxz * da, force_y -= s.syz * da, force_z -= s.szz * da;
    }
  }
  // the tail beyond the reach carries 3 h / (2 reach) of the force (sigma_iz ~ 1 / r^4 there)
  EXPECT_NEAR(force_x / (1.0 - 1.5 * depth / reach), fx, 1e-4);
  EXPECT_NEAR(force_y / (1.0 - 1.5 * depth / reach), fy, 1e-4);
  EXPECT_NEAR(force_z, 0.0, 1e-9);
}

TEST(SlidingHertz, TheSurfaceStressesInsideTheSpotAreHamiltons) {
  // Inside a sliding Hertz contact the friction's surface stresses are linear (Hamilton 1983;
  // Johnson, Contact Mechanics, 7.2): sigma_xx = -(4 + nu) pi mu p0 x / 8a, sigma_yy =
  // -3 nu pi mu p0 x / 8a, sigma_xy = -(2 - nu) pi mu p0 y / 8a, sigma_xz = -mu p. Both methods'
  // friction part (the field at mu = 0.3 less that at mu = 0) on points of the spot; the exact
  // method on 512^2 (51 pixels per radius).
  const pc::Problem problem = sparse_spheres();
  const double mu = 0.3, pi = std::numbers::pi;
  pc::SolverOptions options;
  const pc::LoadSpec load{pc::LoadKind::load_per_indenter, hertz_load(problem)};
  const pc::Solution local = pc::solve(problem, load, options);
  const pc::Solution exact = fft_solution(problem, 512);
  for (const pc::Solution* s : {&local, &exact}) {
    const pc::StressField with(problem, *s, sliding(mu)), without(problem, *s, sliding(0.0));
    const double p0 = s->isolated->max_pressure, a = s->isolated->contact_radius;
    double worst = 0.0;
    for (const double x : {-0.9, -0.5, 0.0, 0.3, 0.8})
      for (const double y : {0.0, 0.3, -0.4}) {
        if (x * x + y * y > 0.85) continue;
        const pc::StressTensor t = with.at(x * a, y * a, 0.0), n = without.at(x * a, y * a, 0.0);
        const double p = -n.szz;
        worst = std::max({worst, std::abs(t.sxx - n.sxx + (4.0 + kNu) * pi * mu * p0 * x / 8.0),
                          std::abs(t.syy - n.syy + 3.0 * kNu * pi * mu * p0 * x / 8.0),
                          std::abs(t.sxy - n.sxy + (2.0 - kNu) * pi * mu * p0 * y / 8.0),
                          std::abs(t.sxz + mu * p), std::abs(t.szz - n.szz)});
      }
    // measured 0.1 % of mu p0 (localization) and 0.24 % (exact method)
    EXPECT_LT(worst, (s == &local ? 0.005 : 0.01) * mu * p0)
        << (s == &local ? "localization" : "fft") << " " << worst / (mu * p0);
    // Below the centre the traction adds only its shear (the spot's mirror symmetries), and
    // that is the isolated sliding contact's sigma_xz = -(3z/2) mu int_0^a p r^3 / (r^2 + z^2)^
    // (5/2) dr for Hertz's p (Simpson's rule in r = a sin t here); the array's neighbours add
    // 0.1-0.2 % of mu p0 above z = a/2 (measured 0.13 % to 0.24 %, both methods).
    for (const double z : {0.1, 0.25, 0.5}) {
      const int n = 4000;
      double sum = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double t = 0.5 * pi * k / n, r = a * std::sin(t), c = std::cos(t);
        const double f = c * r * r * r / std::pow(r * r + z * z * a * a, 2.5) * a * c;
        sum += (k == 0 || k == n ? 1.0 : k % 2 == 1 ? 4.0 : 2.0) * f;
      }
      const double isolated = -1.5 * z * a * mu * p0 * sum * (0.5 * pi / n) / 3.0;
      const pc::StressTensor t = with.at(0.0, 0.0, z * a), n0 = without.at(0.0, 0.0, z * a);
      EXPECT_NEAR(t.sxz, isolated, 0.005 * mu * p0) << z;
      for (const double other :
           {t.sxx - n0.sxx, t.syy - n0.syy, t.szz - n0.szz, t.sxy - n0.sxy, t.syz - n0.syz})
        EXPECT_LT(std::abs(other), 1e-9 * p0) << z;
    }
  }
  // The localization method's largest tensile stress at the surface: at the trailing edge, of
  // Hamilton's size (the array's neighbours and the spot's 0.06 % smaller radius leave it
  // measured 0.05 % below).
  const pc::StressField field(problem, local, sliding(mu));
  const pc::StressMaxima maxima = pc::stress_maxima(field, 3.0 * local.contact_radius);
  const double p0 = local.isolated->max_pressure;
  EXPECT_NEAR(maxima.tensile.value / (p0 * ((1.0 - 2.0 * kNu) / 3.0 + (4.0 + kNu) * pi * mu / 8.0)),
              1.0, 0.01);
  // (reported as the image nearest the spot at the origin, whichever cell the search ended in)
  EXPECT_NEAR(maxima.tensile.x, -local.contact_radius, 0.01 * local.contact_radius);
  EXPECT_NEAR(maxima.tensile.y, 0.0, 0.01 * local.contact_radius);
  for (const pc::StressPoint& p : {maxima.tau_max, maxima.von_mises})
    EXPECT_LT(std::hypot(p.x, p.y), 2.0 * local.contact_radius);
}

TEST(SlidingHertz, TheMaximaAreReportedAtTheSpotTheyBelongTo) {
  // A dense hexagonal steel texture (examples/sliding_steel_texture.toml): the compass search
  // may end in a neighbouring cell (it did, at x = 10.81 for a spot at the origin and a pitch
  // of 7.47); each maximum is reported as its image nearest the spot centre, within the
  // Wigner-Seitz cell's reach of it (l / sqrt 3), and a maximum on the surface at z = 0 exactly.
  const pc::Problem problem(pc::Material::from_young(210000.0, kNu, 210000.0, kNu),
                            pc::Lattice::hexagonal(7.47), pc::Indenter::sphere(50.0));
  const pc::Solution s =
      pc::solve(problem, pc::LoadSpec{pc::LoadKind::nominal_pressure, 20.0}, pc::SolverOptions{});
  const pc::StressField field(problem, s, sliding(0.3));
  const pc::StressMaxima m = pc::stress_maxima(field, 5.0 * s.contact_radius);
  for (const pc::StressPoint& p : {m.tau_max, m.von_mises, m.tensile})
    EXPECT_LE(std::hypot(p.x, p.y), 7.47 / std::sqrt(3.0) * 1.0001)  // the hexagonal cell's reach
        << p.x << " " << p.y;
  EXPECT_NEAR(m.tensile.x, -s.contact_radius, 0.02 * s.contact_radius);  // trailing edge
  EXPECT_EQ(m.tau_max.z, 0.0);  // Tresca's at the surface for mu = 0.3 (docs/validation.md)
}

TEST(SlidingHertz, BothMethodsGiveOneField) {
  // The localization method's field (Boussinesq's and Cerruti's solutions over its spots)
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
