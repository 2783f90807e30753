// Accuracy of the FFT method at its default settings (points_per_radius = 32,
// target_error = 1e-3), against references extrapolated from two finer grids.
//
//   build/bench/default_accuracy        (about a minute; docs/validation.md)
//
// Cases: spheres R = 1, E* = 1 on the hexagonal lattice at P' = 0.0044 (P = 2 P' E* R^2 / pi)
// for l' = l / R = 0.2, 0.25, 0.5, 1, and on the square lattice of pitch 0.2 at P' = 0.006, past
// touching (the spots have merged into one contact that wraps around the cell). For each the
// default solve gives its final grid F; the same case solved on 2F and 4F (each side doubled,
// tolerance 1e-10) gives the Richardson extrapolation f_4F + (f_4F - f_2F) / (2^q - 1) with the
// observed order q = log2(|f_F - f_2F| / |f_2F - f_4F|) (q limited to [1, 4]; the extrapolation's
// own uncertainty is |f_4F - f_2F| / (2^q - 1)). Printed: the default value, the reference, the
// default's relative error, the order q.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/geometry/problem.hpp"

using namespace pericontact;

namespace {

struct Case {
  std::string name;
  bool hexagonal;
  double pitch;
  double p_prime;
};

Problem sphere_problem(const Case& c) {
  const Lattice lattice = c.hexagonal ? Lattice::hexagonal(c.pitch) : Lattice::square(c.pitch);
  return Problem(Material::from_contact_modulus(1.0), lattice, Indenter::sphere(1.0));
}

std::vector<double> figures(const PeriodicResult& r) {
  return {r.figures.contact_radius, r.figures.contact_area_fraction, r.figures.max_pressure};
}

}  // namespace

int main() {
  const std::vector<Case> cases = {{"hexagonal l' = 0.2", true, 0.2, 0.0044},
                                   {"hexagonal l' = 0.25", true, 0.25, 0.0044},
                                   {"hexagonal l' = 0.5", true, 0.5, 0.0044},
                                   {"hexagonal l' = 1", true, 1.0, 0.0044},
                                   {"square l' = 0.2 (merged)", false, 0.2, 0.006}};
  const char* names[3] = {"contact radius", "area fraction", "peak pressure"};
  std::printf("%-26s %-14s %-26s %12s %12s %10s %5s\n", "case", "quantity", "default grids",
              "default", "reference", "error", "q");
  double worst = 0.0;
  for (const Case& c : cases) {
    const Problem problem = sphere_problem(c);
    const LoadSpec load{LoadKind::load_per_indenter, 2.0 * c.p_prime / std::numbers::pi};
    const PeriodicResult d = solve_periodic(problem, load, FftMethodOptions{});
    std::string grids;
    for (const PeriodicGrid& g : d.grids)
      grids += (grids.empty() ? "" : ",") + std::to_string(g.nx) + "x" + std::to_string(g.ny);
    std::vector<std::vector<double>> levels = {figures(d)};
    for (const int factor : {2, 4}) {
      FftMethodOptions o;
      o.nx = d.field.grid.nx * factor;
      o.ny = d.field.grid.ny * factor;
      o.solver.tolerance = 1e-10;
      o.error_estimate = false;
      levels.push_back(figures(solve_periodic(problem, load, o)));
    }
    for (int k = 0; k < 3; ++k) {
      const double f1 = levels[0][k], f2 = levels[1][k], f4 = levels[2][k];
      double q = std::log2(std::abs(f1 - f2) / std::max(std::abs(f2 - f4), 1e-300));
      q = std::clamp(std::isfinite(q) ? q : 4.0, 1.0, 4.0);
      const double reference = f4 + (f4 - f2) / (std::pow(2.0, q) - 1.0);
      const double error = (f1 - reference) / reference;
      worst = std::max(worst, std::abs(error));
      std::printf("%-26s %-14s %-26s %12.7g %12.7g %9.3f%% %5.2f\n", k == 0 ? c.name.c_str() : "",
                  names[k], k == 0 ? grids.c_str() : "", f1, reference, 100.0 * error, q);
    }
  }
  std::printf("largest error of the defaults: %.3f %%\n", 100.0 * worst);
  return 0;
}
