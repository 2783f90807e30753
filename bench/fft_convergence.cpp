// Prints the convergence of the FFT solver with grid size on Hertz's problem (docs/validation.md):
// a sphere R = 1 in a square periodic cell L = 16 a (a = 1/16 for E* = 1, P = 4 a^3 / 3), grids
// of 8 ... 64 pixels per contact radius, both kernels. Columns: relative errors of the contact
// radius from the pixel count (sqrt(area / pi)), the mean distance of the sub-pixel edge points
// from the centroid, and the reported radius sqrt(sub-pixel area / pi), of the
// peak pressure against p0 = 3 P / (2 pi a^2), and the iterations. At L = 16 a the periodic
// images change the radius by about -0.02 % (the localization method gives the periodic value).
// Run: build/bench/fft_convergence
#include <cmath>
#include <cstdio>
#include <numbers>

#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/fft/spots.hpp"

using namespace pericontact;

int main() {
  const double modulus = 1.0, radius = 1.0, cell = 1.0, a = cell / 16.0;
  const double load = 4.0 * modulus * a * a * a / (3.0 * radius);
  const double p0 = 3.0 * load / (2.0 * std::numbers::pi * a * a);
  std::printf("%-9s %6s %6s %12s %12s %12s %12s %6s\n", "kernel", "grid", "px/a", "a_pixels",
              "a_subpixel", "a_area", "p_max", "iter");
  for (const FftKernel kernel : {FftKernel::spectral, FftKernel::pixel}) {
    for (const int n : {128, 192, 256, 384, 512, 768, 1024}) {
      HeightMap map;
      map.grid = {cell, cell, n, n};
      map.height.resize(map.grid.size());
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double x = map.grid.x(i) - 0.5 * cell, y = map.grid.y(j) - 0.5 * cell;
          map.height[static_cast<std::size_t>(i) * n + j] = (x * x + y * y) / (2.0 * radius);
        }
      }
      FftOptions options;
      options.kernel = kernel;
      PeriodicContactSolver solver(map, modulus, options);
      const FftSolution solution = solver.solve_nominal_pressure(load / (cell * cell));
      const Spot spot = find_spots(solution, modulus).front();
      std::printf("%-9s %6d %6.0f %+11.3f%% %+11.3f%% %+11.3f%% %+11.3f%% %6d\n",
                  to_string(kernel).c_str(), n, a * n / cell, 100.0 * (spot.pixel_radius / a - 1.0),
                  100.0 * (spot.subpixel_radius / a - 1.0),
                  100.0 * (spot.equivalent_radius / a - 1.0),
                  100.0 * (solution.max_pressure / p0 - 1.0), solution.report.iterations);
    }
  }
  return 0;
}
