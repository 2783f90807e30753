/// The library without the command line: the seed's Fig. 4, curve 2 (spheres R = 1 on a
/// hexagonal lattice of pitch l = 0.25, P' = 0.0044) solved by both methods, and a short sweep.
/// Build: part of the CMake project (target pericontact_library_example); run it from anywhere.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "pericontact/study/compare.hpp"
#include "pericontact/study/sweep.hpp"

int main() {
  namespace pc = pericontact;
  const pc::Problem problem(pc::Material::from_contact_modulus(1.0), pc::Lattice::hexagonal(0.25),
                            pc::Indenter::sphere(1.0));
  const pc::LoadSpec load = pc::to_load(problem, pc::LoadQuantity::P_prime, 0.0044);

  const pc::Comparison c = pc::compare(problem, load, pc::SolverOptions{});
  std::printf("a/l: localization %.4f, exact %.4f (seed: 0.45); trust %s\n",
              c.localization->contact_radius / 0.25, c.fft.contact_radius / 0.25,
              c.recommendation ? pc::to_string(*c.recommendation).c_str() : "none");

  const pc::Sweep s =
      pc::sweep(problem, pc::LoadQuantity::pbar_prime, {0.01, 0.05, 0.1}, pc::SolverOptions{});
  for (const pc::SweepPoint& p : s.points) {
    if (!p.localization) {
      std::printf("pbar' = %.3f: %s\n", p.value, pc::to_string(p.status).c_str());
      continue;
    }
    std::printf("pbar' = %.3f: a/l = %.4f, Hertz overestimates the area by %.1f %%\n", p.value,
                p.localization->dimensionless.a_over_l,
                100.0 * p.localization->relative_difference.contact_area);
  }
  return 0;
}
