// Timing of the stress field of a periodic pressure (PeriodicStress): a depth profile of 200
// points by direct summation over the modes, and a volume of 64 planes by inverse transforms.
// The pressure is the FFT solution of the seed's Fig. 7 case (hexagonal lattice, R = E* = 1,
// l' = 0.5, pbar' = 0.12) on a 128 x 222 grid (about 35 pixels per contact radius).
// Run: build/bench/bench_stress   (see docs/performance.md)
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pericontact/fft_solver.hpp"
#include "pericontact/periodic.hpp"
#include "pericontact/stress.hpp"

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

}  // namespace

BENCHMARK_MAIN();
