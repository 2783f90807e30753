// Prints the comparison of the two methods of docs/validation.md: spheres R = 4 on hexagonal
// and square lattices of pitch 1, a/l = 0.1 ... 0.45 prescribed to the localization method
// (rings = 1), the FFT method at the same nominal pressure with 32 pixels per radius.
// Columns: grid, the two contact radii and their relative difference, the FFT solution's
// discretisation error estimate, the relative difference of the peak pressures.
// Run: build/bench/method_agreement
#include <cmath>
#include <cstdio>
#include <string>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/io/case_reader.hpp"

using namespace pericontact;

int main() {
  std::printf("%-9s %5s %10s %10s %10s %10s %10s %10s\n", "lattice", "a/l", "grid", "a_loc",
              "a_fft", "da", "fft_err", "dp_max");
  for (const char* kind : {"hexagonal", "square"}) {
    for (const double a_over_l : {0.1, 0.2, 0.3, 0.4, 0.45}) {
      const std::string text =
          std::string("[material]\ncontact_modulus = 1\n[lattice]\nkind = \"") + kind +
          "\"\npitch = 1\n[indenter]\nshape = \"sphere\"\nradius = 4\n"
          "[load]\ncontact_radius = " +
          std::to_string(a_over_l) + "\n[solver]\npoints_per_radius = 32\n";
      const Case input = read_case_string(text);
      const SingleLevelSolution local =
          LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
      const PeriodicResult exact = solve_periodic(
          input.problem, {LoadKind::nominal_pressure, local.nominal_pressure}, input.solver.fft);
      const double a = exact.figures.contact_radius;
      const std::string grid =
          std::to_string(exact.field.grid.nx) + "x" + std::to_string(exact.field.grid.ny);
      std::printf("%-9s %5.2f %10s %10.6f %10.6f %+9.3f%% %9.3f%% %+9.2f%%\n", kind, a_over_l,
                  grid.c_str(), local.contact_radius, a, 100.0 * (local.contact_radius / a - 1.0),
                  100.0 * discretisation_error(input.problem, exact).contact_radius,
                  100.0 * (local.max_pressure / exact.figures.max_pressure - 1.0));
    }
  }
  return 0;
}
