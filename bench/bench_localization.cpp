// Timing of the localization solver: one solve at default accuracy and a 100-point sweep.
// Run: build/bench/bench_localization  (Release build; see docs/performance.md)
#include <benchmark/benchmark.h>

#include <cmath>

#include "pericontact/localization/localization_solver.hpp"

using namespace pericontact;

namespace {
Problem seed_problem(double l_prime) {
  return {Material::from_contact_modulus(1.0), Lattice::hexagonal(l_prime), Indenter::sphere(1.0)};
}

// One solve for a prescribed load P' = 0.0044 (the seed's Fig. 4) at l' = range / 100.
void BM_SolveLoad(benchmark::State& state) {
  const double l_prime = state.range(0) / 100.0;
  LocalizationSolver solver(seed_problem(l_prime));
  const LoadSpec load{LoadKind::load_per_indenter, 2.0 * 0.0044 / M_PI};
  SingleLevelSolution s;
  for (auto _ : state) {
    s = solver.solve(load);
    benchmark::DoNotOptimize(s.contact_radius);
  }
  state.counters["linear_solves"] = s.report.iterations;
  state.counters["unknowns"] = s.report.unknowns;
}
BENCHMARK(BM_SolveLoad)->Arg(100)->Arg(50)->Arg(25)->Unit(benchmark::kMillisecond);

// One solve for a prescribed contact radius (a single linear system), a/l = 0.45.
void BM_SolveRadius(benchmark::State& state) {
  LocalizationSolver solver(seed_problem(0.25));
  for (auto _ : state)
    benchmark::DoNotOptimize(solver.solve({LoadKind::contact_radius, 0.1125}).load_per_indenter);
}
BENCHMARK(BM_SolveRadius)->Unit(benchmark::kMillisecond);

// The seed's Fig. 5 curve at l' = 0.5: 100 nominal pressures pbar' from 0.005 to 0.15, each
// point started from the previous radius, as `pericontact sweep` does.
void BM_Sweep100(benchmark::State& state) {
  LocalizationSolver solver(seed_problem(0.5));
  for (auto _ : state) {
    double a = 0.0;
    for (int i = 0; i < 100; ++i) {
      const double pbar_prime = 0.005 + (0.15 - 0.005) * i / 99.0;
      a = solver.solve({LoadKind::nominal_pressure, 2.0 * pbar_prime / M_PI}, a).contact_radius;
    }
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Sweep100)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
