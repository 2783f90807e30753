// Prints the self-convergence table of docs/validation.md: the contact radius from the default
// discretisation and from fixed coarse ones, against a fine reference, on the hexagonal lattice.
// Run: build/bench/convergence_table
#include <cmath>
#include <cstdio>

#include "pericontact/localization/localization_solver.hpp"
using namespace pericontact;
int main() {
  Problem pb{Material::from_contact_modulus(1.0), Lattice::hexagonal(0.25), Indenter::sphere(1.0)};
  printf(
      "| a/l (target) | default nodes (r x theta) | rel. error of a, default | 8x24 | 8x36 | 12x48 "
      "|\n|---|---|---|---|---|---|\n");
  for (double al : {0.15, 0.3, 0.4, 0.45, 0.47, 0.475, 0.48, 0.49, 0.495, 0.499}) {
    LocalizationOptions fine;
    fine.radial_nodes = 24;
    fine.angular_nodes = 720;
    fine.angular_clustering = 0.8;
    double P =
        LocalizationSolver(pb, fine).solve({LoadKind::contact_radius, al * 0.25}).load_per_indenter;
    double ref = al * 0.25;
    auto d = LocalizationSolver(pb).solve({LoadKind::load_per_indenter, P});
    printf("| %.3f | %d x %d | %.1e |", al, d.report.radial_nodes, d.report.angular_nodes,
           std::abs(d.contact_radius / ref - 1));
    for (auto [nr, nt] : {std::pair{8, 24}, {8, 36}, {12, 48}}) {
      LocalizationOptions o;
      o.radial_nodes = nr;
      o.angular_nodes = nt;
      o.angular_clustering = 0.0;
      try {
        auto s = LocalizationSolver(pb, o).solve({LoadKind::load_per_indenter, P});
        printf(" %.1e |", std::abs(s.contact_radius / ref - 1));
      } catch (...) {
        printf(" refused |");
      }
    }
    printf("\n");
  }
}
