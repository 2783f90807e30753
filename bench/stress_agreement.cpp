// Prints the stress tables of docs/validation.md:
//  1. the two methods on the seed's Fig. 7 cases (hexagonal lattice, R = E* = 1, pbar' = 0.12,
//     l' = 1 and 0.5): tau_max / pbar along Oz and O'z, its largest value and depth, and the
//     largest difference; the cell's maxima of tau_max and von Mises with their locations;
//  2. the localization stresses against the Fourier modes of the same pressure (the localization
//     solution rasterised on a 128 x 222 grid with 4 x 4 sub-samples) for the seed's sharp circle
//     and for blends of several widths: the largest error in any component, per depth.
// Run: build/bench/stress_agreement
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/stress/localization_stress.hpp"
#include "pericontact/stress/periodic_stress.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/solve.hpp"

using namespace pericontact;

namespace {

Case fig7_case(double pitch, const std::string& method) {
  return read_case_string(
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\n"
      "pitch = " +
      std::to_string(pitch) +
      "\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\n"
      "pbar_prime = 0.12\n[solver]\nmethod = \"" +
      method + "\"\n");
}

void two_methods() {
  std::printf("Two methods, Fig. 7 cases (tau_max / pbar, 0 <= z <= 1.5 l, 301 depths)\n\n");
  std::printf(
      "| l' | a/l | axis | largest (loc.) | at z | largest (FFT) | at z | "
      "max difference / largest |\n|---|---|---|---|---|---|---|---|\n");
  for (double pitch : {1.0, 0.5}) {
    const Case loc = fig7_case(pitch, "localization");
    const Case fft = fig7_case(pitch, "fft");
    const Solution solution = solve(loc.problem, loc.load->spec, loc.solver);
    const StressField a(loc.problem, solution);
    const StressField b(fft.problem, solve(fft.problem, fft.load->spec, fft.solver));
    const double pbar = a.nominal_pressure();
    std::vector<double> depths;
    for (int k = 0; k <= 300; ++k) depths.push_back(0.005 * k * pitch);
    for (int axis = 0; axis < 2; ++axis) {
      const Vec2 p = axis == 0 ? a.spot_centre() : a.gap_centre();
      const auto pa = a.profile(p[0], p[1], depths);
      const auto pb = b.profile(p[0], p[1], depths);
      double ma = 0, za = 0, mb = 0, zb = 0, diff = 0;
      for (std::size_t k = 0; k < depths.size(); ++k) {
        const double ta = measures(pa[k]).tau_max, tb = measures(pb[k]).tau_max;
        if (ta > ma) ma = ta, za = depths[k];
        if (tb > mb) mb = tb, zb = depths[k];
        diff = std::max(diff, std::abs(ta - tb));
      }
      std::printf("| %g | %.3f | %s | %.4f | %.3f | %.4f | %.3f | %.2f %% |\n", pitch,
                  solution.contact_radius / pitch, axis == 0 ? "Oz" : "O'z", ma / pbar, za,
                  mb / pbar, zb, 100.0 * diff / mb);
    }
    for (const StressField* f : {&a, &b}) {
      const StressMaxima m = stress_maxima(*f, 1.5 * pitch);
      std::printf(
          "|   | cell maxima (%s): tau_max %.4f pbar at (%.3f, %.3f, %.4f), von Mises "
          "%.4f pbar at (%.3f, %.3f, %.4f) |\n",
          f->method().c_str(), m.tau_max.value / pbar, m.tau_max.x, m.tau_max.y, m.tau_max.z,
          m.von_mises.value / pbar, m.von_mises.x, m.von_mises.y, m.von_mises.z);
    }
  }
}

void blend_widths() {
  const double l = 0.5;
  const Case input = fig7_case(l, "localization");
  const auto solution =
      LocalizationSolver(input.problem, input.solver.localization).solve(input.load->spec);
  const PeriodicGrid grid{l, l * std::sqrt(3.0), 128, 222};
  const std::vector<double> p = localization_pressure_map(input.problem.lattice, solution, grid);
  const PeriodicStress exact(grid, p, 0.3);
  const std::vector<double> depths = {0.05 * l, 0.2 * l, 0.5 * l, l, 2.0 * l, 3.0 * l};
  std::printf(
      "\nLocalization stresses against the Fourier modes of the same pressure (l' = 0.5):"
      "\nlargest |error| / pbar over the six components at Oz, O'z and (0.15, 0.05)\n\n");
  std::printf(
      "| near region | z = 0.05 l | 0.2 l | 0.5 l | l | 2 l | 3 l |\n"
      "|---|---|---|---|---|---|---|\n");
  const Vec2 hole = input.problem.lattice.deepest_hole();
  struct Variant {
    const char* name;
    SpotStressOptions options;
  };
  for (const Variant& v : {Variant{"sharp circle, rho_1 = 2 l (the seed's form)", {2 * l, 0.0}},
                           Variant{"sharp circle, rho_1 = 4 l", {4 * l, 0.0}},
                           Variant{"blend rho_1 = 2 l, W = l", {2 * l, l}},
                           Variant{"blend rho_1 = 2 l, W = 2 l (default)", {2 * l, 2 * l}},
                           Variant{"blend rho_1 = 3 l, W = 3 l", {3 * l, 3 * l}}}) {
    const LocalizationStress field(input.problem.lattice, solution, 0.3, MeanStress::seed,
                                   v.options);
    const double pbar = field.nominal_pressure();
    std::printf("| %s |", v.name);
    for (double z : depths) {
      double worst = 0.0;
      for (const Vec2 point : {Vec2{0.0, 0.0}, hole, Vec2{0.15, 0.05}}) {
        const StressTensor s = field.at(point[0], point[1], z);
        const StressTensor e = exact.profile(point[0], point[1], {z}).front();
        for (double d : {s.sxx - e.sxx, s.syy - e.syy, s.szz - e.szz, s.sxy - e.sxy, s.sxz - e.sxz,
                         s.syz - e.syz})
          worst = std::max(worst, std::abs(d) / pbar);
      }
      std::printf(" %.1e |", worst);
    }
    std::printf("\n");
  }
}

}  // namespace

int main() {
  two_methods();
  blend_widths();
  return 0;
}
