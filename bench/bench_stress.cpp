// Timing of the stress fields. Exact method (PeriodicStress): a depth profile of 200 points by
// direct summation over the modes, and a volume of 64 planes by inverse transforms, for the FFT
// solution of the seed's Fig. 7 case (hexagonal lattice, R = E* = 1, l' = 0.5, pbar' = 0.12) on a
// 128 x 222 grid (about 35 pixels per contact radius). Localization method (LocalizationStress):
// the set-up (tabulated spot pressure, quadrature rules) and a 200-point profile along Oz and
// O'z (0 <= z <= 1.5 l) for both Fig. 7 cases (l' = 1 and 0.5), on one thread and on two.
// Run: build/bench/bench_stress   (see docs/performance.md)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/stress/localization_stress.hpp"
#include "pericontact/stress/periodic_stress.hpp"

using namespace pericontact;

namespace {

const FftSolution& seed_solution() {
  static const FftSolution solution = [] {
    const Problem problem{Material::from_contact_modulus(1.0), Lattice::hexagonal(0.5),
                          Indenter::sphere(1.0)};
    PeriodicContactSolver solver(lattice_surface(problem, 128, 222), 1.0, {});
    return solver.solve_nominal_pressure(0.12 * 2.0 / std::numbers::pi);
  }();
  return solution;
}

void BM_Profile200(benchmark::State& state) {
  const FftSolution& s = seed_solution();
  const PeriodicStress stress(s.grid, s.pressure, 0.3);
  std::vector<double> depths;
  for (int k = 0; k < 200; ++k) depths.push_back(0.5 * k / 199.0);  // 0 ... l (z/R up to 0.5)
  for (auto _ : state) benchmark::DoNotOptimize(stress.profile(0.0, 0.0, depths));
  state.counters["modes"] = static_cast<double>(s.grid.size()) / 2.0;
}
BENCHMARK(BM_Profile200)->Unit(benchmark::kMillisecond);

void BM_Volume128x222x64(benchmark::State& state) {
  const FftSolution& s = seed_solution();
  const PeriodicStress stress(s.grid, s.pressure, 0.3);
  for (auto _ : state) {
    double peak = 0.0;
    for (int k = 0; k < 64; ++k) {
      const auto plane = stress.plane(0.5 * k / 63.0);
      for (std::size_t i = 0; i < s.grid.size(); ++i) {
        const StressMeasures m = measures(
            {plane[0][i], plane[1][i], plane[2][i], plane[3][i], plane[4][i], plane[5][i]});
        peak = std::max(peak, m.tau_max);
      }
    }
    benchmark::DoNotOptimize(peak);
  }
}
BENCHMARK(BM_Volume128x222x64)->Unit(benchmark::kMillisecond);

/// The localization solution of a Fig. 7 case (pitch l' = 1 or 0.5).
const SingleLevelSolution& localization_solution(double pitch) {
  static const auto solve = [](double l) {
    const Problem problem{Material::from_contact_modulus(1.0), Lattice::hexagonal(l),
                          Indenter::sphere(1.0)};
    return LocalizationSolver(problem).solve(
        {LoadKind::nominal_pressure, 0.12 * 2.0 / std::numbers::pi});
  };
  static const SingleLevelSolution dense = solve(0.5), sparse = solve(1.0);
  return pitch < 0.75 ? dense : sparse;
}

void BM_LocalizationSetup(benchmark::State& state) {
  const double pitch = state.range(0) == 0 ? 1.0 : 0.5;
  const SingleLevelSolution& solution = localization_solution(pitch);
  for (auto _ : state) {
    const LocalizationStress stress(Lattice::hexagonal(pitch), solution, 0.3);
    benchmark::DoNotOptimize(stress.nominal_pressure());
  }
  state.SetLabel(pitch > 0.75 ? "l'=1" : "l'=0.5");
}
BENCHMARK(BM_LocalizationSetup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Args: case (0: l' = 1, 1: l' = 0.5), axis (0: Oz, 1: O'z), threads.
void BM_LocalizationProfile200(benchmark::State& state) {
  const double pitch = state.range(0) == 0 ? 1.0 : 0.5;
  const Lattice lattice = Lattice::hexagonal(pitch);
  const LocalizationStress stress(lattice, localization_solution(pitch), 0.3);
  const Vec2 point = state.range(1) == 0 ? Vec2{0.0, 0.0} : lattice.deepest_hole();
  std::vector<double> depths;
  for (int k = 0; k < 200; ++k) depths.push_back(1.5 * pitch * k / 199.0);
  const int threads = static_cast<int>(state.range(2));
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  for (auto _ : state) benchmark::DoNotOptimize(stress.profile(point[0], point[1], depths));
  omp_set_num_threads(before);
  state.SetLabel(std::string(pitch > 0.75 ? "l'=1" : "l'=0.5") +
                 (state.range(1) == 0 ? " Oz" : " O'z") + " threads=" + std::to_string(threads));
}
BENCHMARK(BM_LocalizationProfile200)
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
