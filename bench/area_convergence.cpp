// Prints the tables "Sub-pixel areas of spots of every shape" of docs/validation.md: the contact
// area fraction against the grid (each side doubled from row to row, tolerance 1e-10, one grid
// per row), from the pixel count, from the reported sub-pixel area, and as pi r^2 with r the
// mean distance of the edge points (the older round-spot area; "-" where a spot is not round).
//   build/bench/area_convergence        (about 30 s)
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/geometry/problem.hpp"

using namespace pericontact;

namespace {

void table(const char* title, const Lattice& lattice, LoadSpec load, int nx, int ny, int rows) {
  const Problem problem(Material::from_contact_modulus(1.0), lattice, Indenter::sphere(1.0));
  std::printf("%s\n%12s %10s %10s %10s\n", title, "grid", "pixels", "sub-pixel", "pi r_mean^2");
  for (int k = 0; k < rows; ++k, nx *= 2, ny *= 2) {
    FftMethodOptions o;
    o.nx = nx;
    o.ny = ny;
    o.error_estimate = false;
    o.solver.tolerance = 1e-10;
    const PeriodicResult r = solve_periodic(problem, load, o);
    const double cell = r.field.grid.lx * r.field.grid.ly;
    double round = 0.0;
    for (const Spot& s : r.spots) round += std::numbers::pi * s.subpixel_radius * s.subpixel_radius;
    char grid[32];
    std::snprintf(grid, sizeof grid, "%dx%d", nx, ny);
    std::printf("%12s %10.5f %10.5f ", grid, r.field.pixel_area_fraction,
                r.figures.contact_area_fraction);
    if (std::isfinite(round))
      std::printf("%10.5f\n", round / cell);
    else
      std::printf("%10s\n", "-");
  }
}

}  // namespace

int main() {
  const auto p_prime = [](double value) {  // P = 2 P' E* R^2 / pi
    return LoadSpec{LoadKind::load_per_indenter, 2.0 * value / std::numbers::pi};
  };
  table("rounded hexagons: hexagonal l' = 0.2, P' = 0.0044", Lattice::hexagonal(0.2),
        p_prime(0.0044), 40, 70, 6);
  // pbar' = pi pbar / (2 E*)
  table("round spots: hexagonal l' = 0.5, pbar' = 0.12", Lattice::hexagonal(0.5),
        LoadSpec{LoadKind::nominal_pressure, 2.0 * 0.12 / std::numbers::pi}, 64, 110, 5);
  table("merged past touching: square l' = 0.2, P' = 0.006", Lattice::square(0.2), p_prime(0.006),
        128, 128, 4);
  return 0;
}
