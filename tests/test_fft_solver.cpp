// The periodic FFT contact solver against closed forms: Hertz in a large cell, Westergaard's
// wavy contact, complete contact of a bisinusoid and of an arbitrary smooth surface, Love's
// solution for one loaded pixel; equilibrium and the agreement of load and approach control;
// independence of the grid's parity and of the array's origin; the rectangular cell of a
// lattice, FFT sizes and height-map files.
//
// Every tolerance is set from the error measured with this grid, with a modest margin; the
// measured errors are recorded as test properties (see --gtest_output=xml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/fft/spots.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/io/height_map_reader.hpp"

using namespace pericontact;

namespace {

constexpr double kPi = std::numbers::pi;

std::size_t at(const PeriodicGrid& g, int i, int j) {
  return static_cast<std::size_t>(i) * g.ny + j;
}

/// The height map h(x, y) sampled at the pixel centres, shifted so that its lowest value is 0.
HeightMap sample(const PeriodicGrid& grid, const std::function<double(double, double)>& f) {
  HeightMap map{grid, std::vector<double>(grid.size())};
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) map.height[at(grid, i, j)] = f(grid.x(i), grid.y(j));
  }
  const double low = *std::min_element(map.height.begin(), map.height.end());
  for (double& h : map.height) h -= low;
  return map;
}

FftOptions options(FftKernel kernel, double tolerance) {
  FftOptions o;
  o.kernel = kernel;
  o.tolerance = tolerance;
  // One thread: fast and steady on a shared machine. (With two OpenMP threads on two busy
  // cores the many short parallel regions of each iteration can run 10-50 times slower.)
  o.threads = 1;
  return o;
}

/// Records a measured error in the test's properties (XML output), for the record.
void record(const std::string& name, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  ::testing::Test::RecordProperty(name, text);
}

/// A smooth periodic surface: a few Fourier modes A cos(qx x + qy y + phase) with random
/// amplitudes and phases, the wave numbers far below the grid's Nyquist limit.
struct Mode {
  int kx, ky;
  double amplitude, phase;
};

std::vector<Mode> random_modes(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> amplitude(0.2 * scale, scale), phase(0.0, 2 * kPi);
  std::vector<Mode> modes;
  const std::vector<std::pair<int, int>> waves{{1, 0},  {0, 1}, {1, 1},  {-1, 1}, {2, 1},
                                               {-3, 2}, {0, 3}, {4, -1}, {5, 4}};
  for (const auto& [kx, ky] : waves) modes.push_back({kx, ky, amplitude(rng), phase(rng)});
  return modes;
}

double mode_value(const Mode& m, const PeriodicGrid& g, double x, double y) {
  return m.amplitude * std::cos(2 * kPi * (m.kx * x / g.lx + m.ky * y / g.ly) + m.phase);
}

double mode_wavenumber(const Mode& m, const PeriodicGrid& g) {
  return 2 * kPi * std::hypot(m.kx / g.lx, m.ky / g.ly);
}

HeightMap modal_surface(const PeriodicGrid& grid, const std::vector<Mode>& modes) {
  return sample(grid, [&](double x, double y) {
    double h = 0.0;
    for (const Mode& m : modes) h += mode_value(m, grid, x, y);
    return h;
  });
}

/// A load above which complete contact is certain: the linear solution's pressure variation,
/// sum of E* |q| A / 2 over the modes, cannot exceed it.
double complete_contact_bound(const PeriodicGrid& grid, const std::vector<Mode>& modes, double E) {
  double bound = 0.0;
  for (const Mode& m : modes) bound += 0.5 * E * mode_wavenumber(m, grid) * m.amplitude;
  return bound;
}

/// Love (1929): pi E* / p times the displacement at (x, y) of the uniformly loaded rectangle
/// |x'| <= a, |y'| <= b, the integral of 1 / r over the rectangle.
double love_integral(double x, double y, double a, double b) {
  const auto F = [](double u, double v) {  // d^2 F / du dv = 1 / sqrt(u^2 + v^2)
    const double r = std::hypot(u, v);
    return u * std::log(v + r) + v * std::log(u + r);
  };
  return F(x + a, y + b) - F(x - a, y + b) - F(x + a, y - b) + F(x - a, y - b);
}

Problem sphere_problem(const Lattice& lattice) {
  return Problem{Material::from_contact_modulus(1.0), lattice, Indenter::sphere(1.0)};
}

/// Periodic distance between two coordinates on a period `length`.
double periodic_distance(double a, double b, double length) {
  return std::abs(periodic_offset(a - b, length));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. Hertz: a sphere h = r^2 / (2R) in a cell of side L = 16 a behaves as an isolated sphere.
// The periodic images change a by ~0.02 %; the grid has 32 pixels per contact radius.
class HertzInLargeCell : public ::testing::TestWithParam<FftKernel> {};

TEST_P(HertzInLargeCell, RadiusPeakPressureAndLoad) {
  const double E = 2.0, R = 1.0, a = 0.1;
  const double P = 4.0 * E * a * a * a / (3.0 * R);
  const double p0 = 3.0 * P / (2.0 * kPi * a * a);
  const double L = 16.0 * a;
  const PeriodicGrid grid{L, L, 512, 512};
  const HeightMap map = sample(grid, [&](double x, double y) {
    return (std::pow(x - 0.5 * L, 2) + std::pow(y - 0.5 * L, 2)) / (2.0 * R);
  });
  PeriodicContactSolver solver(map, E, options(GetParam(), 1e-9));
  const FftSolution s = solver.solve_nominal_pressure(P / (L * L));
  ASSERT_TRUE(s.report.converged);
  const auto spots = find_spots(s, E);
  ASSERT_EQ(spots.size(), 1u);
  const Spot& spot = spots.front();
  record("subpixel_radius_error", spot.subpixel_radius / a - 1.0);
  record("pixel_radius_error", spot.pixel_radius / a - 1.0);
  record("max_pressure_error", spot.max_pressure / p0 - 1.0);
  // Sub-pixel edge: measured -1.4e-4 (spectral), -5.8e-4 (pixel); 1.5e-3 is 0.05 pixel.
  EXPECT_NEAR(spot.subpixel_radius / a, 1.0, 1.5e-3);
  // Pixel count: the discrete contact set reaches a fraction of a pixel beyond the edge,
  // measured +0.54 % (spectral, 0.17 pixel), +0.42 % (pixel); 0.8 % is 0.25 pixel.
  EXPECT_NEAR(spot.pixel_radius / a, 1.0, 8e-3);
  // The nearest pixel centres are dx / sqrt(2) from the axis, p = p0 (1 - 2.4e-4); measured
  // +0.6e-4 (spectral), +1.0e-4 (pixel).
  EXPECT_NEAR(spot.max_pressure / p0, 1.0, 1e-3);
  // The load is met exactly (p is rescaled to it): only round-off remains.
  EXPECT_NEAR(spot.load / P, 1.0, 1e-9);
  double total = 0.0;
  for (const double p : s.pressure) total += p * grid.dx() * grid.dy();
  EXPECT_NEAR(total / P, 1.0, 1e-9);
  EXPECT_FALSE(spot.wraps);
  EXPECT_GT(spot.roundness, 0.95);
  // the centroid is on the axis by symmetry
  EXPECT_NEAR(spot.centroid[0], 0.5 * L, 1e-9 * L);
  EXPECT_NEAR(spot.centroid[1], 0.5 * L, 1e-9 * L);
}

INSTANTIATE_TEST_SUITE_P(Kernels, HertzInLargeCell,
                         ::testing::Values(FftKernel::spectral, FftKernel::pixel),
                         [](const auto& info) { return to_string(info.param); });

// ---------------------------------------------------------------------------------------------
// 2. Westergaard (1939): h = Delta (1 + cos(2 pi x / lambda)), uniform along y, touches first at
// x = lambda / 2. With p* = pi E* Delta / lambda and pbar < p*, the half-width a of the contact
// strip obeys sin^2(pi a / lambda) = pbar / p* and, x measured from the strip's centre,
// p = (2 pbar / sin^2(pi a / lambda)) cos(pi x / lambda) sqrt(sin^2(pi a / lambda) -
// sin^2(pi x / lambda)).
TEST(Westergaard, HalfWidthAndPressureProfile) {
  const double E = 1.0, lambda = 1.0, Delta = 1e-3;
  const double p_star = kPi * E * Delta / lambda;
  const PeriodicGrid grid{lambda, 0.01, 512, 4};
  const double dx = grid.dx();
  const HeightMap map = sample(
      grid, [&](double x, double) { return Delta * (1.0 + std::cos(2 * kPi * x / lambda)); });
  for (const FftKernel kernel : {FftKernel::spectral, FftKernel::pixel}) {
    PeriodicContactSolver solver(map, E, options(kernel, 1e-10));
    for (const double ratio : {0.1, 0.5}) {
      SCOPED_TRACE(to_string(kernel) + ", pbar / p* = " + std::to_string(ratio));
      const double pbar = ratio * p_star;
      const FftSolution s = solver.solve_nominal_pressure(pbar);
      ASSERT_TRUE(s.report.converged);
      const double sin2 = ratio;
      const double a = lambda / kPi * std::asin(std::sqrt(sin2));
      const double peak = 2.0 * pbar / std::sqrt(sin2);
      double error = 0.0, inner_error = 0.0, y_variation = 0.0;
      int count = 0;
      for (int i = 0; i < grid.nx; ++i) {
        const double x = grid.x(i) - 0.5 * lambda;
        const double s2 = std::pow(std::sin(kPi * x / lambda), 2);
        const double exact =
            std::abs(x) < a ? 2.0 * pbar / sin2 * std::cos(kPi * x / lambda) * std::sqrt(sin2 - s2)
                            : 0.0;
        const double p = s.pressure[at(grid, i, 0)];
        error = std::max(error, std::abs(p - exact));
        if (std::abs(x) < a - 3 * dx) inner_error = std::max(inner_error, std::abs(p - exact));
        if (p > 0.0) ++count;
        for (int j = 1; j < grid.ny; ++j) {
          y_variation = std::max(y_variation, std::abs(s.pressure[at(grid, i, j)] - p));
        }
      }
      // A plane problem: the solution does not vary along y (round-off only).
      EXPECT_LT(y_variation, 1e-10 * peak);
      // Half-width from the pixel count: the contact pixels are the centres within the edge
      // (rounding: half a pixel) plus at most a pixel the discrete solution adds beyond it.
      // Measured: +0.56 dx at pbar/p* = 0.1 (a = 52.4 dx), 0 at 0.5 (a = 128 dx).
      const double a_count = 0.5 * count * dx;
      EXPECT_NEAR(a_count, a, dx);
      // Sub-pixel half-width: the edge between the last pixel in contact and the first open one
      // from the local edge law, mean of both edges. Measured: 0.075 dx (0.1), 0.04-0.06 dx
      // (0.5) for both kernels.
      const int right = grid.nx / 2 + count / 2 - 1;  // last pixel in contact, x > lambda / 2
      const int left = grid.nx / 2 - count / 2;       // first pixel in contact
      ASSERT_GT(s.pressure[at(grid, right, 0)], 0.0);
      ASSERT_GT(s.pressure[at(grid, left, 0)], 0.0);
      ASSERT_EQ(s.pressure[at(grid, right + 1, 0)], 0.0);
      ASSERT_EQ(s.pressure[at(grid, left - 1, 0)], 0.0);
      const double a_right =
          grid.x(right) - 0.5 * lambda +
          edge_offset(s.pressure[at(grid, right, 0)], s.gap[at(grid, right + 1, 0)], E, dx);
      const double a_left =
          0.5 * lambda - grid.x(left) +
          edge_offset(s.pressure[at(grid, left, 0)], s.gap[at(grid, left - 1, 0)], E, dx);
      const double a_edge = 0.5 * (a_right + a_left);
      EXPECT_NEAR(a_edge, a, 0.15 * dx);
      // The same through find_spots: one strip that wraps around the cell along y, whose
      // sub-pixel area (row and column sums of the faces moved to the edge) is 2 a ly.
      const std::vector<Spot> spots = find_spots(s, E);
      ASSERT_EQ(spots.size(), 1u);
      EXPECT_TRUE(spots.front().wraps);
      const double a_area = 0.5 * spots.front().area / grid.ly;
      EXPECT_NEAR(a_area, a, 0.15 * dx);
      // Its rows carry the whole correction (the normal lies along x): it is the two edges'
      // estimate above, to the edge normal's rounding.
      EXPECT_NEAR(a_area, a_edge, 0.01 * dx);
      record(to_string(kernel) + "_" + std::to_string(ratio) + "_area_halfwidth_error_dx",
             (a_area - a) / dx);
      // Pressure profile. At the edge, where p ~ sqrt(a - |x|), the edge pixels' pressure errs
      // by ~ peak sqrt(dx / a) times a fraction of a pixel's offset: measured 2.2e-2 (spectral)
      // and 2.0e-2 (pixel) of the peak at 0.1, 3.9e-3 and 5.0e-3 at 0.5; the bound
      // 0.25 sqrt(dx / a) is 3.5e-2 and 2.2e-2. Three pixels or more inside the edge the error
      // is measured below 4e-4 of the peak.
      EXPECT_LT(error, 0.25 * std::sqrt(dx / a) * peak);
      EXPECT_LT(inner_error, 1e-3 * peak);
      record(to_string(kernel) + "_" + std::to_string(ratio) + "_edge_halfwidth_error_dx",
             (a_edge - a) / dx);
      record(to_string(kernel) + "_" + std::to_string(ratio) + "_pressure_error", error / peak);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Bisinusoid h = Delta (1 - cos(qx) cos(qy)), q = 2 pi / lambda. Complete contact has
// p = pbar + p* cos(qx) cos(qy), p* = (E* sqrt(2) q / 2) Delta = sqrt(2) pi E* Delta / lambda,
// which is admissible (p >= 0) if and only if pbar >= p*.
TEST(Bisinusoid, CompleteContactStartsAtPStar) {
  const double E = 1.0, lambda = 1.0, Delta = 1e-3;
  const double q = 2 * kPi / lambda;
  const double p_star = std::sqrt(2.0) * kPi * E * Delta / lambda;
  const PeriodicGrid grid{lambda, lambda, 64, 64};
  const HeightMap map = sample(
      grid, [&](double x, double y) { return Delta * (1.0 - std::cos(q * x) * std::cos(q * y)); });
  PeriodicContactSolver solver(map, E, options(FftKernel::spectral, 1e-10));
  {
    const double pbar = 1.02 * p_star;
    const FftSolution s = solver.solve_nominal_pressure(pbar);
    ASSERT_TRUE(s.report.converged);
    EXPECT_EQ(s.pixel_area_fraction, 1.0);
    double error = 0.0;
    for (int i = 0; i < grid.nx; ++i) {
      for (int j = 0; j < grid.ny; ++j) {
        const double exact = pbar + p_star * std::cos(q * grid.x(i)) * std::cos(q * grid.y(j));
        error = std::max(error, std::abs(s.pressure[at(grid, i, j)] - exact));
      }
    }
    // One mode on the grid: the conjugate gradients are exact after one step (spectral kernel),
    // measured 9e-14 of pbar.
    EXPECT_LT(error, 1e-9 * pbar);
    record("complete_contact_pressure_error", error / pbar);
  }
  // Just below p* the highest points open (measured: 32 pixels at 0.98 p*, 104 at 0.95 p*).
  double previous_open = 0.0;
  for (const double ratio : {0.98, 0.95}) {
    const FftSolution s = solver.solve_nominal_pressure(ratio * p_star);
    ASSERT_TRUE(s.report.converged);
    const double open = 1.0 - s.pixel_area_fraction;
    EXPECT_GT(open, 0.0) << ratio;
    EXPECT_GT(open, previous_open) << ratio;
    previous_open = open;
    // the open pixels surround the highest points (cos qx cos qy = -1) and carry no pressure
    for (int i = 0; i < grid.nx; ++i) {
      for (int j = 0; j < grid.ny; ++j) {
        if (s.pressure[at(grid, i, j)] == 0.0) {
          EXPECT_LT(std::cos(q * grid.x(i)) * std::cos(q * grid.y(j)), -0.5) << i << ", " << j;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Complete contact of an arbitrary smooth surface: g = 0 everywhere, so K (p - pbar) =
// -(h - mean h), mode by mode: the mode of p - pbar is the mode of -h divided by the kernel's
// multiplier (2 / (E* |q|) for the spectral kernel). Non-square grid, rectangular pixels.
TEST(CompleteContact, ArbitrarySurfaceMatchesTheLinearSolution) {
  const double E = 3.0;
  const PeriodicGrid grid{1.2, 1.0, 96, 64};  // dx = 0.0125, dy = 0.015625
  const auto modes = random_modes(2024, 1e-3);
  const HeightMap map = modal_surface(grid, modes);
  const double pbar = 1.5 * complete_contact_bound(grid, modes, E);
  for (const FftKernel kernel : {FftKernel::spectral, FftKernel::pixel}) {
    SCOPED_TRACE(to_string(kernel));
    PeriodicContactSolver solver(map, E, options(kernel, 1e-12));
    const FftSolution s = solver.solve_nominal_pressure(pbar);
    ASSERT_TRUE(s.report.converged);
    EXPECT_EQ(s.pixel_area_fraction, 1.0);
    std::vector<double> stiffness;  // pressure amplitude per unit amplitude of -h
    double deviation = 0.0;         // of the multiplier from the continuum 2 / |q|
    for (const Mode& m : modes) {
      // the r2c half spectrum holds ky >= 0; the multiplier is even in q
      const int kx = m.ky >= 0 ? m.kx : -m.kx, ky = std::abs(m.ky);
      const double multiplier = solver.kernel_multiplier((kx + grid.nx) % grid.nx, ky);
      deviation = std::max(deviation, std::abs(multiplier * mode_wavenumber(m, grid) / 2 - 1.0));
      stiffness.push_back(kernel == FftKernel::spectral ? 0.5 * E * mode_wavenumber(m, grid)
                                                        : E / multiplier);
    }
    if (kernel == FftKernel::spectral) {
      EXPECT_LT(deviation, 1e-13);
    } else {
      // The pixel kernel tends to the continuum one at long waves; for these modes
      // (q dx <= 0.45) the pixel's transform sinc(qx dx/2) sinc(qy dy/2) alone is 1 - 1.1e-2.
      // Measured 8.9e-3.
      EXPECT_GT(deviation, 1e-4);
      EXPECT_LT(deviation, 2e-2);
    }
    double error = 0.0, range = 0.0;
    for (int i = 0; i < grid.nx; ++i) {
      for (int j = 0; j < grid.ny; ++j) {
        double exact = pbar;
        for (std::size_t k = 0; k < modes.size(); ++k) {
          exact -= stiffness[k] * mode_value(modes[k], grid, grid.x(i), grid.y(j));
        }
        error = std::max(error, std::abs(s.pressure[at(grid, i, j)] - exact));
        range = std::max(range, std::abs(exact - pbar));
      }
    }
    // Linear problem on the whole cell, solved to round-off: measured 8e-14 of the range.
    EXPECT_LT(error, 1e-9 * range);
    record(to_string(kernel) + "_complete_contact_error", error / range);
  }
}

// The pixel kernel is the periodised Love solution: around one loaded pixel, differences of the
// displacement are Love's up to the periodic images, whose correction to a difference over a
// few pixels is of order (dx / L)^3 (measured: 4.5e-5 on 64^2, 5.6e-6 on 128^2 — the factor 8
// of the images). The band-limited spectral kernel differs by ~2 % next to the load.
TEST(PixelKernel, OneLoadedPixelIsLovesSolution) {
  const double E = 2.0;
  const PeriodicGrid grid{1.0, 0.8, 64, 64};  // rectangular pixels
  const HeightMap map{grid, std::vector<double>(grid.size(), 0.0)};
  const int i0 = 20, j0 = 30;
  std::vector<double> pressure(grid.size(), 0.0);
  pressure[at(grid, i0, j0)] = 1.0;
  const double a = 0.5 * grid.dx(), b = 0.5 * grid.dy();
  const double w0 = love_integral(0.0, 0.0, a, b) / (kPi * E);
  for (const FftKernel kernel : {FftKernel::pixel, FftKernel::spectral}) {
    PeriodicContactSolver solver(map, E, options(kernel, 1e-8));
    const auto w = solver.displacement(pressure);
    double error = 0.0, scale = 0.0;
    for (int di = -3; di <= 3; ++di) {
      for (int dj = -3; dj <= 3; ++dj) {
        const double love = love_integral(di * grid.dx(), dj * grid.dy(), a, b) / (kPi * E) - w0;
        const double got = w[at(grid, i0 + di, j0 + dj)] - w[at(grid, i0, j0)];
        error = std::max(error, std::abs(got - love));
        scale = std::max(scale, std::abs(love));
      }
    }
    record(to_string(kernel) + "_love_error", error / scale);
    if (kernel == FftKernel::pixel) {
      EXPECT_LT(error, 2e-4 * scale);
    } else {
      EXPECT_GT(error, 5e-3 * scale);  // the check tells the kernels apart
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 5. Equilibrium and the two control modes, on a random surface in partial contact.
TEST(Equilibrium, LoadAndApproachControlAgree) {
  const double E = 1.0;
  const PeriodicGrid grid{1.2, 1.0, 96, 64};
  const auto modes = random_modes(7, 1e-3);
  const HeightMap map = modal_surface(grid, modes);
  const double pbar = 0.2 * complete_contact_bound(grid, modes, E);
  PeriodicContactSolver solver(map, E, options(FftKernel::spectral, 1e-10));
  const FftSolution s = solver.solve_nominal_pressure(pbar);
  ASSERT_TRUE(s.report.converged);
  ASSERT_GT(s.pixel_area_fraction, 0.1);
  ASSERT_LT(s.pixel_area_fraction, 0.9);
  const std::size_t n = grid.size();
  double mean = 0.0;
  for (const double p : s.pressure) mean += p;
  mean /= static_cast<double>(n);
  // The mean pressure is the prescribed one (round-off: measured 7e-16).
  EXPECT_NEAR(mean / pbar, 1.0, 1e-12);
  EXPECT_NEAR(s.nominal_pressure / pbar, 1.0, 1e-12);

  const double h_scale = *std::max_element(map.height.begin(), map.height.end());
  const auto w = solver.displacement(s.pressure);
  double w_mean = 0.0, contact_gap = 0.0, open_gap = 0.0, w_error = 0.0;
  int in_contact = 0;
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_GE(s.pressure[k], 0.0);
    EXPECT_GE(s.gap[k], 0.0);
    EXPECT_EQ(s.pressure[k] * s.gap[k], 0.0);
    w_mean += s.displacement[k];
    w_error = std::max(w_error, std::abs(w[k] - s.displacement[k]));
    const double g = map.height[k] + s.displacement[k] - s.approach;  // g = h + w - delta
    if (s.pressure[k] > 0.0) {
      ++in_contact;
      contact_gap = std::max(contact_gap, std::abs(g));
    } else {
      open_gap = std::min(open_gap, g);
      EXPECT_NEAR(s.gap[k], g, 1e-12 * h_scale);  // the same sum; measured 0
    }
  }
  EXPECT_NEAR(s.pixel_area_fraction, in_contact / static_cast<double>(n), 1e-15);
  // w = K p with zero mean (round-off).
  EXPECT_LT(std::abs(w_mean) / static_cast<double>(n), 1e-14 * h_scale);
  EXPECT_LT(w_error, 1e-14 * h_scale);
  // The gap closes on the contact set to the solver's tolerance (1e-10 on its rms over the set,
  // relative to the height range; the largest value measured 3.9e-10) and nowhere overlaps.
  EXPECT_LT(contact_gap, 1e-8 * h_scale);
  EXPECT_GT(open_gap, -1e-8 * h_scale);
  record("contact_gap", contact_gap / h_scale);

  // Approach control at the approach the load-controlled solve found gives back its solution:
  // measured 2.7e-10 on pbar and 3.1e-9 of the peak on the pressure field.
  const FftSolution d = solver.solve_approach(s.approach);
  ASSERT_TRUE(d.report.converged);
  EXPECT_NEAR(d.nominal_pressure / pbar, 1.0, 1e-8);
  double dp = 0.0;
  int set_changes = 0;
  for (std::size_t k = 0; k < n; ++k) {
    dp = std::max(dp, std::abs(d.pressure[k] - s.pressure[k]));
    if ((d.pressure[k] > 0.0) != (s.pressure[k] > 0.0)) ++set_changes;
  }
  EXPECT_LT(dp, 3e-8 * s.max_pressure);
  EXPECT_LE(set_changes, 2);  // at most pixels at the edge with p ~ 0
  record("approach_control_pressure_error", dp / s.max_pressure);
  record("approach_control_set_changes", set_changes);
}

// The preconditioned and the plain conjugate gradients are two iterations for one discrete
// problem: both controls give the same field, and the preconditioner needs far fewer
// iterations (measured on this 192 x 160 random surface to 1e-11: 34 against 108 under load
// control, 38 under approach control).
TEST(Preconditioner, SameSolutionAsPlainConjugateGradientsInFewerIterations) {
  const double E = 1.0;
  const PeriodicGrid grid{1.2, 1.0, 192, 160};
  const auto modes = random_modes(11, 1e-3);
  const HeightMap map = modal_surface(grid, modes);
  const double pbar = 0.15 * complete_contact_bound(grid, modes, E);
  FftOptions plain_options = options(FftKernel::spectral, 1e-11);
  plain_options.preconditioner = false;
  PeriodicContactSolver plain(map, E, plain_options);
  PeriodicContactSolver preconditioned(map, E, options(FftKernel::spectral, 1e-11));
  for (const bool load_control : {true, false}) {
    const FftSolution a = plain.solve_nominal_pressure(pbar);
    const FftSolution b = load_control ? preconditioned.solve_nominal_pressure(pbar)
                                       : preconditioned.solve_approach(a.approach);
    ASSERT_TRUE(a.report.converged);
    ASSERT_TRUE(b.report.converged);
    ASSERT_GT(a.pixel_area_fraction, 0.05);
    ASSERT_LT(a.pixel_area_fraction, 0.6);
    double dp = 0.0;
    for (std::size_t k = 0; k < grid.size(); ++k)
      dp = std::max(dp, std::abs(a.pressure[k] - b.pressure[k]));
    // Both stop at a residual of 1e-11 of the height range: the fields then differ by that
    // times the stiffness, far below the bound (measured 8.1e-10 and 8.8e-10 of the peak). Under
    // approach control the load is an output, met to the residual (1e-7 allows for the edge
    // pixels that may differ); under load control it is exact to rounding.
    EXPECT_LT(dp, 1e-7 * a.max_pressure) << (load_control ? "load" : "approach") << " control";
    EXPECT_NEAR(b.nominal_pressure / pbar, 1.0, load_control ? 1e-12 : 1e-7);
    record(load_control ? "pressure_difference_load" : "pressure_difference_approach",
           dp / a.max_pressure);
    EXPECT_GT(b.report.preconditioner_convolutions, 0);
    EXPECT_LT(2 * b.report.iterations, a.report.iterations)
        << b.report.iterations << " preconditioned, " << a.report.iterations << " plain";
    record(load_control ? "iterations_plain_load" : "iterations_plain_approach",
           a.report.iterations);
    record(load_control ? "iterations_preconditioned_load" : "iterations_preconditioned_approach",
           b.report.iterations);
  }
}

// ---------------------------------------------------------------------------------------------
// 6. Lattice surfaces: the grid's parity and the array's origin do not matter beyond the
// discretisation. Square lattice, pitch 1, spheres R = 1, Hertz radius 0.2 (25.6 pixels on
// 128^2).
TEST(LatticeSurface, EvenOddGridsAndOriginShifts) {
  const Problem problem = sphere_problem(Lattice::square(1.0));
  const double a = 0.2, P = 4.0 * a * a * a / 3.0;  // E* = 1, R = 1; pbar = P for pitch 1
  const auto solve = [&](int n, Vec2 origin, FftSolution& out) {
    PeriodicContactSolver solver(lattice_surface(problem, n, n, origin), 1.0,
                                 options(FftKernel::spectral, 1e-11));
    out = solver.solve_nominal_pressure(P);
    EXPECT_TRUE(out.report.converged);
    const auto spots = find_spots(out, 1.0);
    EXPECT_EQ(spots.size(), 1u);
    return spots.empty() ? Spot{} : spots.front();
  };
  const int n = 128;
  const double dx = 1.0 / n;
  FftSolution s_even, s_odd, s_odd2, s_whole, s_part;
  const Spot even = solve(n, {0.0, 0.0}, s_even);
  const Spot odd = solve(n - 1, {0.0, 0.0}, s_odd);
  const Spot odd2 = solve(n + 1, {0.0, 0.0}, s_odd2);
  const Vec2 whole_shift{3 * dx, 125 * dx};
  const Spot whole = solve(n, whole_shift, s_whole);
  const Spot part = solve(n, {0.37 * dx, 0.61 * dx}, s_part);
  ASSERT_FALSE(std::isnan(even.subpixel_radius));
  // The spot straddles the cell's corner but does not connect to its own images.
  EXPECT_FALSE(even.wraps);

  // Sub-pixel radius: measured deviations from the even grid 0.9e-4 (127), 5.6e-4 (129),
  // 6.1e-4 (fractional shift): 0.015 pixel; tolerance 1e-3 = 0.026 pixel.
  // Pixel-count radius: the count of pixel centres in a disc jumps by 4 or 8 pixels at a time
  // (0.1-0.2 % of the radius here) and the contact edge lies within a fraction of a pixel:
  // measured 0 (127), 0.38 % (129), 0.07 % (fractional shift); tolerance 0.6 % = 0.15 pixel.
  for (const Spot* other : {&odd, &odd2, &part}) {
    EXPECT_NEAR(other->subpixel_radius / even.subpixel_radius, 1.0, 1e-3);
    EXPECT_NEAR(other->pixel_radius / even.pixel_radius, 1.0, 6e-3);
    EXPECT_NEAR(other->load / P, 1.0, 1e-9);
  }
  record("odd_subpixel_radius_change", odd.subpixel_radius / even.subpixel_radius - 1);
  record("odd2_subpixel_radius_change", odd2.subpixel_radius / even.subpixel_radius - 1);
  record("fraction_shift_subpixel_radius_change", part.subpixel_radius / even.subpixel_radius - 1);
  record("odd_pixel_radius_change", odd.pixel_radius / even.pixel_radius - 1);
  record("odd2_pixel_radius_change", odd2.pixel_radius / even.pixel_radius - 1);
  record("fraction_shift_pixel_radius_change", part.pixel_radius / even.pixel_radius - 1);
  record("fraction_shift_centroid_offset_dx",
         std::hypot(periodic_distance(part.centroid[0], 0.37 * dx, 1.0),
                    periodic_distance(part.centroid[1], 0.61 * dx, 1.0)) /
             dx);

  // A shift by whole pixels rolls the solution: identical to the solver's tolerance (measured
  // 2e-9 of the peak for the field, 1.6e-10 for the radius; the iterations differ by round-off).
  double dp = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double rolled = s_whole.pressure[at(s_whole.grid, (i + 3) % n, (j + 125) % n)];
      dp = std::max(dp, std::abs(s_even.pressure[at(s_even.grid, i, j)] - rolled));
    }
  }
  EXPECT_LT(dp, 1e-8 * s_even.max_pressure);
  EXPECT_NEAR(whole.subpixel_radius / even.subpixel_radius, 1.0, 1e-9);
  EXPECT_EQ(whole.pixels, even.pixels);
  EXPECT_NEAR(s_whole.approach, s_even.approach, 1e-9 * s_even.approach);  // measured 3e-14
  record("whole_shift_pressure_change", dp / s_even.max_pressure);
  // the spot is centred on the indenter (by symmetry for whole-pixel origins)
  EXPECT_LT(periodic_distance(whole.centroid[0], whole_shift[0], 1.0), 1e-9);
  EXPECT_LT(periodic_distance(whole.centroid[1], whole_shift[1], 1.0), 1e-9);
  // measured: 0.033 dx and 0.004 dx
  EXPECT_LT(periodic_distance(part.centroid[0], 0.37 * dx, 1.0), 0.1 * dx);
  EXPECT_LT(periodic_distance(part.centroid[1], 0.61 * dx, 1.0), 0.1 * dx);
}

// The hexagonal lattice's rectangular cell is l x l sqrt(3) with two indenters; both spots are
// the same.
TEST(LatticeSurface, HexagonalCellHasTwoEqualSpots) {
  const double l = 1.0;
  const Problem problem = sphere_problem(Lattice::hexagonal(l));
  const RectangularCell cell = rectangular_cell(problem.lattice);
  EXPECT_NEAR(cell.lx, l, 1e-12);
  EXPECT_NEAR(cell.ly, std::sqrt(3.0) * l, 1e-12);
  ASSERT_EQ(cell.centres.size(), 2u);
  std::vector<Vec2> centres = cell.centres;
  std::sort(centres.begin(), centres.end());
  EXPECT_NEAR(centres[0][0], 0.0, 1e-12);
  EXPECT_NEAR(centres[0][1], 0.0, 1e-12);
  EXPECT_NEAR(centres[1][0], 0.5 * l, 1e-12);
  EXPECT_NEAR(centres[1][1], 0.5 * std::sqrt(3.0) * l, 1e-12);

  const double a = 0.2, P = 4.0 * a * a * a / 3.0;
  const double pbar = 2.0 * P / (cell.lx * cell.ly);  // two indenters per cell
  // ny even: the second indenter (l/2, l sqrt(3)/2) sits on a pixel corner like the first, and
  // the half-cell translation maps one spot onto the other exactly (measured: equal to 1e-14).
  // ny odd: it sits on a pixel centre; the spots agree within the discretisation, measured
  // 1.2e-3 on the sub-pixel radius (0.016 pixel at 12.8 pixels per radius), 3e-5 on the loads.
  for (const int ny : {110, 111}) {
    SCOPED_TRACE("ny = " + std::to_string(ny));
    const HeightMap map = lattice_surface(problem, 64, ny);
    PeriodicContactSolver solver(map, 1.0, options(FftKernel::spectral, 1e-11));
    const FftSolution s = solver.solve_nominal_pressure(pbar);
    ASSERT_TRUE(s.report.converged);
    const auto spots = find_spots(s, 1.0);
    ASSERT_EQ(spots.size(), 2u);
    const bool exact = ny % 2 == 0;
    EXPECT_NEAR(spots[1].subpixel_radius / spots[0].subpixel_radius, 1.0, exact ? 1e-9 : 2.5e-3);
    EXPECT_NEAR(spots[0].load / P, 1.0, exact ? 1e-9 : 1e-4);
    EXPECT_NEAR(spots[1].load / P, 1.0, exact ? 1e-9 : 1e-4);
    if (exact) {
      EXPECT_EQ(spots[0].pixels, spots[1].pixels);
    }
    record("ny" + std::to_string(ny) + "_radius_difference",
           spots[1].subpixel_radius / spots[0].subpixel_radius - 1);
  }
}

// ---------------------------------------------------------------------------------------------
// 7. The rectangular cell of other lattices, and FFT sizes.
TEST(RectangularCell, FoundWhenItExistsRefusedOtherwise) {
  // (1, 0), (0.3, 0.77): 10 b - 3 a = (0, 7.7) lies along y: a 1 x 7.7 cell of 10 indenters.
  const RectangularCell cell = rectangular_cell(Lattice::custom({1.0, 0.0}, {0.3, 0.77}));
  EXPECT_NEAR(cell.lx, 1.0, 1e-12);
  EXPECT_NEAR(cell.ly, 7.7, 1e-12);
  EXPECT_EQ(cell.centres.size(), 10u);  // cell area / primitive area
  // An irrational slope: no lattice vector along y at all (along x: a itself).
  try {
    rectangular_cell(Lattice::custom({1.0, 0.0}, {std::sqrt(2.0) - 1.0, 0.77}));
    FAIL() << "no error for a lattice without a vector along y";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "lattice.vectors");
    EXPECT_NE(std::string(e.what()).find("along y"), std::string::npos) << e.what();
  }
  // ... and none along x.
  try {
    rectangular_cell(Lattice::custom({1.0, std::sqrt(2.0) - 1.0}, {0.0, 1.0}));
    FAIL() << "no error for a lattice without a vector along x";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "lattice.vectors");
    EXPECT_NE(std::string(e.what()).find("along x"), std::string::npos) << e.what();
  }
  // The FFT solver's surfaces need a rectangular cell too.
  EXPECT_THROW(
      lattice_surface(sphere_problem(Lattice::custom({1.0, 0.0}, {std::sqrt(2.0), 0.9})), 16, 16),
      InputError);
}

TEST(SmoothSize, SmallestSevenSmoothNumberNotBelow) {
  const auto is_smooth = [](int m) {
    for (const int f : {2, 3, 5, 7}) {
      while (m % f == 0) m /= f;
    }
    return m == 1;
  };
  for (int n = 1; n <= 3000; ++n) {
    const int m = smooth_size(n);
    ASSERT_GE(m, n);
    ASSERT_TRUE(is_smooth(m)) << n << " -> " << m;
    for (int k = n; k < m; ++k) ASSERT_FALSE(is_smooth(k)) << n << " -> " << m;
  }
  EXPECT_EQ(smooth_size(1), 1);
  EXPECT_EQ(smooth_size(11), 12);
  EXPECT_EQ(smooth_size(97), 98);
  EXPECT_EQ(smooth_size(101), 105);
  EXPECT_EQ(smooth_size(512), 512);
  EXPECT_EQ(smooth_size(1021), 1024);
}

// ---------------------------------------------------------------------------------------------
// 8. Height maps from CSV files: topography in, gap at first touch (max - value) out.
class HeightMapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device seed;
    dir_ = std::filesystem::temp_directory_path() /
           ("pericontact-test-fft-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(HeightMapFile, CsvRoundTrip) {
  // two rows (x), three values (y); commas, semicolons or whitespace; comments and blank lines
  const std::string path =
      write("surface.csv", "# profilometer export\n0.5, 1.5, 2.0\n\n3.0;1.0  0.25\n");
  const HeightMap map = read_height_map(path, 2.0, 0.75);
  EXPECT_EQ(map.grid.nx, 2);
  EXPECT_EQ(map.grid.ny, 3);
  EXPECT_EQ(map.grid.lx, 2.0);
  EXPECT_EQ(map.grid.ly, 0.75);
  const std::vector<double> expected{2.5, 1.5, 1.0, 0.0, 2.0, 2.75};  // 3.0 - value
  ASSERT_EQ(map.height.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_DOUBLE_EQ(map.height[k], expected[k]);

  // and the solver solves on it
  PeriodicContactSolver solver(map, 1.0, options(FftKernel::spectral, 1e-8));
  EXPECT_TRUE(solver.solve_nominal_pressure(0.01).report.converged);
}

TEST_F(HeightMapFile, MalformedCsvNamesTheLine) {
  {
    // line 3 (the comment counts): not a number
    const std::string path = write("bad.csv", "1, 2, 3\n# comment\n4, abc, 6\n");
    try {
      read_height_map(path, 1.0, 1.0);
      FAIL() << "no error for a non-numeric field";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "surface.file");
      const std::string what = e.what();
      EXPECT_NE(what.find("line 3"), std::string::npos) << what;
      EXPECT_NE(what.find("abc"), std::string::npos) << what;
    }
  }
  {
    // line 2: a row of the wrong length, reported under the caller's key
    const std::string path = write("ragged.csv", "1, 2, 3\n4, 5\n");
    try {
      read_height_map(path, 1.0, 1.0, "case.surface");
      FAIL() << "no error for a ragged row";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "case.surface");
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_height_map(write("one_row.csv", "1, 2, 3\n"), 1.0, 1.0), InputError);
  EXPECT_THROW(read_height_map((dir_ / "missing.csv").string(), 1.0, 1.0), InputError);
}

// ---------------------------------------------------------------------------------------------
// The hardness limit: 0 <= p <= H (an elastic-perfectly plastic surface). A bound far above
// every pressure changes nothing; a flat punch pressed far enough carries p = H on its whole
// face; a hard-pressed array's real area tends to the load over H.

TEST(FftSolver, AnotherSurfaceOnTheSameGridSolvesAsAFreshSolver) {
  // set_surface keeps the plans and the kernel: a solve against the new map is a fresh
  // solver's, bit for bit; a map on another grid is refused.
  const PeriodicGrid grid{1.0, 1.0, 64, 64};
  const auto sphere = [&](double cx) {
    return sample(grid, [&](double x, double y) {
      return (std::pow(periodic_offset(x - cx, 1.0), 2) + std::pow(y - 0.5, 2)) / 2.0;
    });
  };
  PeriodicContactSolver reused(sphere(0.5), 1.0, options(FftKernel::spectral, 1e-10));
  (void)reused.solve_nominal_pressure(0.01);
  reused.set_surface(std::make_shared<const HeightMap>(sphere(0.3)));
  PeriodicContactSolver fresh(sphere(0.3), 1.0, options(FftKernel::spectral, 1e-10));
  const FftSolution a = reused.solve_nominal_pressure(0.01), b = fresh.solve_nominal_pressure(0.01);
  ASSERT_TRUE(a.report.converged);
  EXPECT_EQ(a.pressure, b.pressure);
  const PeriodicGrid other{1.0, 1.0, 32, 32};
  EXPECT_THROW(reused.set_surface(std::make_shared<const HeightMap>(
                   HeightMap{other, std::vector<double>(other.size(), 0.0)})),
               std::invalid_argument);
}

TEST(Hardness, ABoundAboveEveryPressureChangesNothing) {
  const double E = 2.0, R = 1.0, a = 0.1, L = 8.0 * a;
  const double P = 4.0 * E * a * a * a / (3.0 * R);
  const PeriodicGrid grid{L, L, 128, 128};
  const HeightMap map = sample(grid, [&](double x, double y) {
    return (std::pow(x - 0.5 * L, 2) + std::pow(y - 0.5 * L, 2)) / (2.0 * R);
  });
  PeriodicContactSolver elastic(map, E, options(FftKernel::spectral, 1e-10));
  FftOptions bounded_options = options(FftKernel::spectral, 1e-10);
  const double p0 = 3.0 * P / (2.0 * kPi * a * a);
  bounded_options.hardness = 10.0 * p0;
  PeriodicContactSolver bounded(map, E, bounded_options);
  const FftSolution e = elastic.solve_nominal_pressure(P / (L * L));
  const FftSolution b = bounded.solve_nominal_pressure(P / (L * L));
  ASSERT_TRUE(e.report.converged && b.report.converged);
  double worst = 0.0;
  for (std::size_t k = 0; k < e.pressure.size(); ++k)
    worst = std::max(worst, std::abs(e.pressure[k] - b.pressure[k]));
  EXPECT_LT(worst, 1e-8 * p0);
  EXPECT_EQ(b.plastic_area_fraction, 0.0);
}

TEST(Hardness, AFlatPunchPressedFarEnoughCarriesTheHardnessOnItsWholeFace) {
  // A rigid flat punch of radius a (a cliff of 10 a around it, never reached): pressed by
  // delta, elastically p >= E* delta / (pi a) on the face (its least, at the centre, is half the
  // mean); with H below that, every pixel of the face is at H and the load is H times the face.
  const double E = 1.0, a = 0.2, L = 1.0, delta = 0.01;
  const PeriodicGrid grid{L, L, 128, 128};
  const HeightMap map = sample(grid, [&](double x, double y) {
    return std::hypot(x - 0.5 * L, y - 0.5 * L) < a ? 0.0 : 10.0 * a;
  });
  FftOptions o = options(FftKernel::spectral, 1e-10);
  o.hardness = 0.5 * E * delta / (kPi * a);
  PeriodicContactSolver solver(map, E, o);
  const FftSolution s = solver.solve_approach(delta);
  ASSERT_TRUE(s.report.converged);
  std::size_t face = 0;
  for (std::size_t k = 0; k < s.pressure.size(); ++k) {
    if (map.height[k] == 0.0) {
      ++face;
      EXPECT_EQ(s.pressure[k], o.hardness) << k;
    } else {
      EXPECT_EQ(s.pressure[k], 0.0) << k;
    }
  }
  EXPECT_NEAR(s.plastic_area_fraction, static_cast<double>(face) / grid.size(), 1e-15);
  EXPECT_NEAR(s.nominal_pressure, o.hardness * static_cast<double>(face) / grid.size(),
              1e-12 * o.hardness);
}

TEST(Hardness, TheLoadAndTheApproachGiveOneBoundedSolution) {
  // A dense sphere array half plastic: the load-controlled bounded solve, and the bounded solve
  // at the approach it reports (the bound then acts point by point, no load to keep), must be
  // one solution: the same load, pressure and plastic set. Both satisfy p <= H, with p = H
  // only where the surfaces still overlap at the level.
  const double E = 1.0, R = 1.0, L = 0.25, pbar = 0.05;
  const PeriodicGrid grid{L, L, 128, 128};
  const HeightMap map = sample(grid, [&](double x, double y) {
    return (std::pow(x - 0.5 * L, 2) + std::pow(y - 0.5 * L, 2)) / (2.0 * R);
  });
  FftOptions o = options(FftKernel::spectral, 1e-10);
  PeriodicContactSolver elastic(map, E, o);
  const FftSolution e = elastic.solve_nominal_pressure(pbar);
  o.hardness = 0.75 * e.max_pressure;
  PeriodicContactSolver solver(map, E, o);
  const FftSolution load = solver.solve_nominal_pressure(pbar);
  ASSERT_TRUE(load.report.converged);
  EXPECT_GT(load.plastic_area_fraction, 0.2);  // well inside the bounded regime
  const FftSolution approach = solver.solve_approach(load.approach);
  ASSERT_TRUE(approach.report.converged);
  EXPECT_NEAR(approach.nominal_pressure / pbar, 1.0, 1e-7);
  double worst = 0.0, p_max = 0.0;
  for (std::size_t k = 0; k < load.pressure.size(); ++k) {
    worst = std::max(worst, std::abs(load.pressure[k] - approach.pressure[k]));
    p_max = std::max(p_max, load.pressure[k]);
  }
  record("bounded_load_vs_approach_pressure", worst / o.hardness);
  record("bounded_load_vs_approach_load", approach.nominal_pressure / pbar - 1.0);
  EXPECT_LT(worst, 1e-6 * o.hardness);
  EXPECT_LE(p_max, o.hardness);
  EXPECT_EQ(load.plastic_area_fraction, approach.plastic_area_fraction);
  // Where the pressure is below H the gap is closed; where it is H, the surfaces overlap (the
  // elastic displacement alone would not lift them apart): v = u + h <= delta.
  for (std::size_t k = 0; k < load.pressure.size(); ++k)
    if (load.pressure[k] == o.hardness)
      EXPECT_LE(load.displacement[k] + map.height[k], load.approach + 1e-9 * L) << k;
  // And it took about the elastic solve's iterations (measured 12 against 15 at 128 x 128 of
  // the seed's l' = 0.25), not the search by the approach's several solves.
  EXPECT_LT(load.report.iterations, 3 * e.report.iterations);
}

TEST(Hardness, TheRealAreaTendsToTheLoadOverTheHardness) {
  // Spheres on a square lattice at a nominal pressure near the hardness: p <= H everywhere, so
  // the area fraction A >= pbar / H, and A H / pbar -> 1 as H comes down to pbar (the contact
  // nearly all plastic). The plastic part grows as H falls.
  const double E = 1.0, R = 1.0, L = 1.0, pbar = 0.01;
  const PeriodicGrid grid{L, L, 128, 128};
  const HeightMap map = sample(grid, [&](double x, double y) {
    return (std::pow(x - 0.5 * L, 2) + std::pow(y - 0.5 * L, 2)) / (2.0 * R);
  });
  double previous_ratio = std::numeric_limits<double>::infinity(), previous_plastic = 0.0;
  for (const double factor : {8.0, 4.0, 2.0, 1.25}) {
    FftOptions o = options(FftKernel::spectral, 1e-9);
    o.hardness = factor * pbar;
    PeriodicContactSolver solver(map, E, o);
    const FftSolution s = solver.solve_nominal_pressure(pbar);
    ASSERT_TRUE(s.report.converged) << factor;
    double p_max = 0.0;
    for (const double p : s.pressure) p_max = std::max(p_max, p);
    EXPECT_LE(p_max, o.hardness);
    const double ratio = s.pixel_area_fraction * o.hardness / pbar;
    EXPECT_GE(ratio, 1.0 - 1e-12) << factor;
    // closer to 1 as H falls (to the pixel: a ring of one free pixel more or less); measured
    // 1.088, 1.008, 1.000, 1.001
    EXPECT_LT(ratio, previous_ratio + 2e-3) << factor;
    EXPECT_GE(s.plastic_area_fraction, previous_plastic) << factor;
    previous_ratio = ratio;
    previous_plastic = s.plastic_area_fraction;
    if (factor <= 2.0) EXPECT_LT(ratio, 1.01) << factor;  // the contact nearly all plastic
    if (factor == 8.0) EXPECT_GT(ratio, 1.02);            // an elastic ring around the plastic core
    // The spots' reported (sub-pixel) area obeys the same bound: where the plastic zone reaches
    // the edge there is no square-root edge to move the pixel faces by (it fell to 0.985 of the
    // bound at H = 2 pbar when it did), and where the edge is elastic the edge law holds.
    double area = 0.0;
    for (const Spot& spot : find_spots(s, E, true)) area += spot.area;
    EXPECT_GE(area / (L * L) * o.hardness / pbar, 1.0 - 1e-12) << factor;
  }
}
