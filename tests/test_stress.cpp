/// Stresses under a periodic pressure by the Fourier-mode solution: Hertz's closed form on the
/// axis (Johnson, Contact Mechanics, 3.4) with the periodic images' correction, the traction
/// boundary conditions at the surface, the mean stress at every depth and deep below (the mean
/// in-plane stress conventions), the principal stresses of known tensors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "pericontact/stress/localization_stress.hpp"
#include "pericontact/stress/periodic_stress.hpp"

namespace {

using namespace pericontact;
constexpr double kPi = std::numbers::pi;

/// Hertz's pressure p0 sqrt(1 - r^2/a^2) centred on a pixel centre of an n x n cell of side 1.
struct HertzGrid {
  PeriodicGrid grid;
  std::vector<double> pressure;
  double a, p0, xc, yc;
};

HertzGrid hertz_grid(int n, double a) {
  HertzGrid h{{1.0, 1.0, n, n}, {}, a, 1.0, 0.0, 0.0};
  h.xc = h.grid.x(n / 2);
  h.yc = h.grid.y(n / 2);
  h.pressure.resize(h.grid.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = h.grid.x(i) - h.xc, y = h.grid.y(j) - h.yc;
      const double r2 = (x * x + y * y) / (a * a);
      h.pressure[static_cast<std::size_t>(i) * n + j] = r2 < 1.0 ? h.p0 * std::sqrt(1.0 - r2) : 0.0;
    }
  }
  return h;
}

TEST(PeriodicStress, HertzOnTheAxisWithTheImagesOfThePeriodicCell) {
  const double nu = 0.3;
  const HertzGrid h = hertz_grid(512, 1.0 / 16.0);  // 32 pixels per contact radius
  const PeriodicStress stress(h.grid, h.pressure, nu);
  const double pbar = stress.nominal_pressure();
  // P / L^2 for p0 = 1; the pixelised disc's load differs from Hertz's by a fraction of the edge
  // pixels (measured 2e-4 at 32 pixels per radius)
  EXPECT_NEAR(pbar, 2.0 * kPi * h.a * h.a / 3.0, 2e-3 * pbar);
  // The images: a uniform p-bar over the plane (seed convention) minus a uniform p-bar over a
  // disc of the cell's area, A = 1/sqrt(pi), on its axis (good to O(p-bar (a/L)^2)).
  const double area_radius = 1.0 / std::sqrt(kPi);
  std::vector<double> depths;
  for (int k = 0; k < 150; ++k) depths.push_back(h.a * (0.02 + 3.0 * k / 149.0));
  const std::vector<StressTensor> profile = stress.profile(h.xc, h.yc, depths);
  double worst_z = 0, worst_r = 0, worst_tau = 0, worst_shear = 0;
  double tau_peak = 0, z_peak = 0;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    const double z = depths[k], s = z / h.a;
    double sz = -h.p0 / (1.0 + s * s);
    double sr = h.p0 * (-(1.0 + nu) * (1.0 - s * std::atan(1.0 / s)) + 0.5 / (1.0 + s * s));
    const double q = z / std::hypot(area_radius, z);
    sz += -pbar * q * q * q;
    sr += 0.5 * pbar * (-2.0 * (1.0 + nu) * q + q * q * q);
    const StressTensor& t = profile[k];
    worst_z = std::max(worst_z, std::abs(t.szz - sz));
    worst_r = std::max({worst_r, std::abs(t.sxx - sr), std::abs(t.syy - sr)});
    worst_shear = std::max({worst_shear, std::abs(t.sxy), std::abs(t.sxz), std::abs(t.syz)});
    const StressMeasures m = measures(t);
    worst_tau = std::max(worst_tau, std::abs(m.tau_max - 0.5 * std::abs(sz - sr)));
    if (m.tau_max > tau_peak) {
      tau_peak = m.tau_max;
      z_peak = z;
    }
  }
  // Measured: 5e-4 p0 at most (the pixels' representation of the edge and the images'
  // approximation).
  EXPECT_LT(worst_z, 1.5e-3);
  EXPECT_LT(worst_r, 1.5e-3);
  EXPECT_LT(worst_tau, 1.5e-3);
  EXPECT_LT(worst_shear, 1e-12);  // the axis of a symmetric load
  // Johnson: tau_max = 0.31 p0 at z = 0.48 a for nu = 0.3, given to two digits (hence 0.005);
  // the depth also carries the profile's step, 3a/149 = 0.02a
  EXPECT_NEAR(tau_peak, 0.31, 0.005);
  EXPECT_NEAR(z_peak / h.a, 0.48, 0.03);
}

TEST(PeriodicStress, SurfaceTractionsMeanStressAndFarField) {
  // A rough periodic pressure on a rectangular cell (odd and even sizes), positive everywhere.
  const PeriodicGrid grid{1.3, 0.7, 45, 32};
  std::vector<double> p(grid.size());
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      const double x = grid.x(i) / grid.lx, y = grid.y(j) / grid.ly;
      p[static_cast<std::size_t>(i) * grid.ny + j] =
          1.0 + 0.5 * std::cos(2 * kPi * x) * std::sin(4 * kPi * y) + 0.3 * std::sin(6 * kPi * x);
    }
  }
  const double nu = 0.25;
  for (const MeanStress convention :
       {MeanStress::seed, MeanStress::uniaxial_strain, MeanStress::zero}) {
    const PeriodicStress stress(grid, p, nu, convention);
    const double pbar = stress.nominal_pressure();
    EXPECT_NEAR(pbar, 1.0, 1e-12);
    const double s0 = mean_in_plane_stress(convention, pbar, nu);
    // At the surface: sigma_zz = -p and no shear traction, pixel by pixel.
    const auto surface = stress.plane(0.0);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      EXPECT_NEAR(surface[2][k], -p[k], 1e-12);
      EXPECT_NEAR(surface[4][k], 0.0, 1e-12);
      EXPECT_NEAR(surface[5][k], 0.0, 1e-12);
    }
    // At every depth the mean of sigma_zz is -p-bar and the mean in-plane stress the convention.
    for (const double z : {0.0, 0.05, 0.2, 1.0}) {
      const auto plane = stress.plane(z);
      double mzz = 0, mxx = 0, myy = 0;
      for (std::size_t k = 0; k < grid.size(); ++k) {
        mzz += plane[2][k];
        mxx += plane[0][k];
        myy += plane[1][k];
      }
      const double n = static_cast<double>(grid.size());
      EXPECT_NEAR(mzz / n, -pbar, 1e-12);
      EXPECT_NEAR(mxx / n, s0, 1e-12);
      EXPECT_NEAR(myy / n, s0, 1e-12);
    }
    // Far below (several cell sizes) only the mean is left: the slowest mode has decayed by
    // exp(-2 pi 5 / 1.3) = 3e-11.
    const auto deep = stress.profile(0.3, 0.2, {5.0});
    EXPECT_NEAR(deep[0].szz, -pbar, 1e-9);
    EXPECT_NEAR(deep[0].sxx, s0, 1e-9);
    EXPECT_NEAR(deep[0].syy, s0, 1e-9);
    EXPECT_NEAR(deep[0].sxz, 0.0, 1e-9);
    // The direct sum and the transforms agree at a pixel centre, at any depth.
    const auto plane = stress.plane(0.1);
    const int i = 7, j = 19;
    const auto direct = stress.profile(grid.x(i), grid.y(j), {0.1});
    const std::size_t at = static_cast<std::size_t>(i) * grid.ny + j;
    EXPECT_NEAR(direct[0].sxx, plane[0][at], 1e-12);
    EXPECT_NEAR(direct[0].syy, plane[1][at], 1e-12);
    EXPECT_NEAR(direct[0].szz, plane[2][at], 1e-12);
    EXPECT_NEAR(direct[0].sxy, plane[3][at], 1e-12);
    EXPECT_NEAR(direct[0].sxz, plane[4][at], 1e-12);
    EXPECT_NEAR(direct[0].syz, plane[5][at], 1e-12);
  }
}

TEST(PeriodicStress, ConventionsAreTheDocumentedValues) {
  EXPECT_DOUBLE_EQ(mean_in_plane_stress(MeanStress::seed, 2.0, 0.3), -1.6);
  EXPECT_DOUBLE_EQ(mean_in_plane_stress(MeanStress::uniaxial_strain, 2.0, 0.3), -0.6 / 0.7);
  EXPECT_DOUBLE_EQ(mean_in_plane_stress(MeanStress::zero, 2.0, 0.3), 0.0);
}

TEST(PeriodicStress, FrictionTractionsAtTheSurfaceAndEquilibriumBelow) {
  // A smooth periodic pressure with the friction traction mu p at 30 degrees: at z = 0 the
  // stresses carry the tractions (sigma_zz = -p, sigma_xz = -mu p cos, sigma_yz = -mu p sin),
  // and below they are in equilibrium (central differences of the field itself). The friction
  // alone (normal = false) is the difference of the two fields.
  const double lx = 1.0, ly = 1.3, mu = 0.4, angle = std::numbers::pi / 6.0, nu = 0.3;
  const PeriodicGrid grid{lx, ly, 32, 48};
  std::vector<double> p(grid.size());
  const auto pressure = [&](double x, double y) {
    return 1.0 + 0.5 * std::cos(2 * std::numbers::pi * x / lx) +
           0.3 * std::sin(2 * std::numbers::pi * (x / lx + 2 * y / ly));
  };
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      p[static_cast<std::size_t>(i) * grid.ny + j] = pressure(grid.x(i), grid.y(j));
  const Friction friction{mu, angle};
  const PeriodicStress both(grid, p, nu, MeanStress::seed, friction);
  const PeriodicStress plain(grid, p, nu, MeanStress::seed);
  const PeriodicStress alone(grid, p, nu, MeanStress::seed, friction, false);
  for (const auto& [x, y] : {std::pair{0.13, 0.71}, std::pair{0.5, 0.2}, std::pair{0.91, 1.1}}) {
    const StressTensor s = both.profile(x, y, {0.0}).front();
    const double q = pressure(x, y);
    EXPECT_NEAR(s.szz, -q, 1e-12);
    EXPECT_NEAR(s.sxz, -mu * q * std::cos(angle), 1e-12);
    EXPECT_NEAR(s.syz, -mu * q * std::sin(angle), 1e-12);
    const double z = 0.07, h = 1e-4;
    const auto at = [&](double dx, double dy, double dz) {
      return both.profile(x + dx, y + dy, {z + dz}).front();
    };
    const StressTensor px = at(h, 0, 0), mx = at(-h, 0, 0), py = at(0, h, 0), my = at(0, -h, 0),
                       pz = at(0, 0, h), mz = at(0, 0, -h);
    const double fx = (px.sxx - mx.sxx + py.sxy - my.sxy + pz.sxz - mz.sxz) / (2 * h);
    const double fy = (px.sxy - mx.sxy + py.syy - my.syy + pz.syz - mz.syz) / (2 * h);
    const double fz = (px.sxz - mx.sxz + py.syz - my.syz + pz.szz - mz.szz) / (2 * h);
    EXPECT_NEAR(fx, 0.0, 1e-6);
    EXPECT_NEAR(fy, 0.0, 1e-6);
    EXPECT_NEAR(fz, 0.0, 1e-6);
    // Compatibility (Beltrami-Michell): lap sigma_ij + (1/(1 + nu)) d_i d_j sigma_kk = 0, by
    // second differences; each term is of order (2 pi)^2 ~ 40 here, a wrong field O(1) off.
    {
      const double g = 2e-3;
      const auto field = [&](double dx, double dy, double dz) {
        return both.profile(x + dx, y + dy, {z + dz}).front();
      };
      const StressTensor o = field(0, 0, 0);
      const auto trace = [](const StressTensor& t) { return t.sxx + t.syy + t.szz; };
      const auto lap = [&](double StressTensor::*c) {
        double sum = -6.0 * (o.*c);
        for (const auto& d : {std::array<double, 3>{g, 0, 0},
                              {-g, 0, 0},
                              {0, g, 0},
                              {0, -g, 0},
                              {0, 0, g},
                              {0, 0, -g}})
          sum += field(d[0], d[1], d[2]).*c;
        return sum / (g * g);
      };
      const double sxx_xx =
          (trace(field(g, 0, 0)) - 2 * trace(o) + trace(field(-g, 0, 0))) / (g * g);
      const double s_xz = (trace(field(g, 0, g)) - trace(field(g, 0, -g)) - trace(field(-g, 0, g)) +
                           trace(field(-g, 0, -g))) /
                          (4 * g * g);
      const double s_zz = (trace(field(0, 0, g)) - 2 * trace(o) + trace(field(0, 0, -g))) / (g * g);
      EXPECT_NEAR(lap(&StressTensor::sxx) + sxx_xx / (1 + nu), 0.0, 0.02);
      EXPECT_NEAR(lap(&StressTensor::sxz) + s_xz / (1 + nu), 0.0, 0.02);
      EXPECT_NEAR(lap(&StressTensor::szz) + s_zz / (1 + nu), 0.0, 0.02);
    }
    // the friction's field is what it adds
    const StressTensor a = alone.profile(x, y, {z}).front(), b = plain.profile(x, y, {z}).front(),
                       c = both.profile(x, y, {z}).front();
    EXPECT_NEAR(c.sxx, a.sxx + b.sxx, 1e-12);
    EXPECT_NEAR(c.sxz, a.sxz + b.sxz, 1e-12);
    EXPECT_NEAR(c.szz, a.szz + b.szz, 1e-12);
  }
  // The maps are the profiles at the pixel centres.
  const auto plane = both.plane(0.05);
  const StressTensor s = both.profile(grid.x(5), grid.y(7), {0.05}).front();
  const std::size_t k = 5 * static_cast<std::size_t>(grid.ny) + 7;
  EXPECT_NEAR(plane[0][k], s.sxx, 1e-12);
  EXPECT_NEAR(plane[4][k], s.sxz, 1e-12);
  EXPECT_NEAR(plane[5][k], s.syz, 1e-12);
  EXPECT_NEAR(plane[2][k], s.szz, 1e-12);
}

TEST(StressMeasures, PrincipalStressesOfKnownTensors) {
  // diag(3, -1, 2) rotated by 30 degrees about z
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  StressTensor t;
  t.sxx = 3 * c * c + (-1) * s * s;
  t.syy = 3 * s * s + (-1) * c * c;
  t.sxy = (3 - (-1)) * c * s;
  t.szz = 2;
  StressMeasures m = measures(t);
  EXPECT_NEAR(m.s1, 3, 1e-12);
  EXPECT_NEAR(m.s2, 2, 1e-12);
  EXPECT_NEAR(m.s3, -1, 1e-12);
  EXPECT_NEAR(m.tau_max, 2, 1e-12);
  EXPECT_NEAR(m.hydrostatic, 4.0 / 3.0, 1e-12);
  // von Mises: sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2) / 2)
  EXPECT_NEAR(m.von_mises, std::sqrt((1.0 + 9.0 + 16.0) / 2.0), 1e-12);
  // uniaxial stress and pure shear
  m = measures(StressTensor{0, 0, -5, 0, 0, 0});
  EXPECT_NEAR(m.von_mises, 5, 1e-12);
  EXPECT_NEAR(m.tau_max, 2.5, 1e-12);
  m = measures(StressTensor{0, 0, 0, 0, 1.5, 0});
  EXPECT_NEAR(m.tau_max, 1.5, 1e-12);
  EXPECT_NEAR(m.von_mises, 1.5 * std::sqrt(3.0), 1e-12);
  m = measures(StressTensor{-2, -2, -2, 0, 0, 0});  // hydrostatic: all equal, no shear
  EXPECT_NEAR(m.s1, -2, 1e-12);
  EXPECT_NEAR(m.s3, -2, 1e-12);
  EXPECT_EQ(m.tau_max, 0.0);
}

}  // namespace
