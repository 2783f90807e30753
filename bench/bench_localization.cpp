// Timing of the localization solver: one solve at default accuracy and a 100-point sweep.
// Run: build/bench/bench_localization  (Release build; see docs/performance.md)
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <vector>

#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/localization/multi_level_solver.hpp"
#include "pericontact/study/solve.hpp"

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
// The seed's Fig. 6 case: three levels (Fig. 2a) at l' = 1, (h1 - h2)/R = 0.014,
// (h1 - h3)/R = 0.037.
Problem fig6_problem() {
  const Indenter sphere = Indenter::sphere(1.0);
  const Vec2 third{0.5, 0.5 / std::sqrt(3.0)};
  return {Material::from_contact_modulus(1.0), Lattice::hexagonal(1.0),
          std::vector<Site>{Site{{0.0, 0.0}, sphere, 0.0}, Site{third, sphere, -0.014},
                            Site{{2.0 * third[0], 2.0 * third[1]}, sphere, -0.037}}};
}

// One k = 3 solve at the overall load P' = 0.059 on the three indenters (every level touches).
void BM_MultiLevelSolve(benchmark::State& state) {
  const Problem problem = fig6_problem();
  const MultiLevelSolver solver(problem);
  const LoadSpec load{LoadKind::nominal_pressure, 2.0 * 0.059 / M_PI * problem.lattice.density()};
  MultiLevelSolution s;
  for (auto _ : state) {
    s = solver.solve(load);
    benchmark::DoNotOptimize(s.nominal_pressure);
  }
  state.counters["linear_solves"] = s.report.iterations;
  state.counters["unknowns"] = s.report.unknowns;
}
BENCHMARK(BM_MultiLevelSolve)->Unit(benchmark::kMillisecond);

// The entry loads of levels 2 and 3 (each a root search of solves with the level kept out).
void BM_MultiLevelEntryLoads(benchmark::State& state) {
  const MultiLevelSolver solver(fig6_problem());
  for (auto _ : state) benchmark::DoNotOptimize(solver.entry_nominal_pressures());
}
BENCHMARK(BM_MultiLevelEntryLoads)->Unit(benchmark::kMillisecond);

// A 100-point sweep of P' from 0.001 to 0.1 over the three levels (both lower levels enter on
// the way), each point started from the previous one, as `pericontact sweep` does.
void BM_MultiLevelSweep100(benchmark::State& state) {
  const Problem problem = fig6_problem();
  const LocalizationMethod method(problem, {});
  for (auto _ : state) {
    std::optional<Solution> previous;
    for (int i = 0; i < 100; ++i) {
      const double p_prime = 0.001 + (0.1 - 0.001) * i / 99.0;
      previous = method.solve(to_load(problem, LoadQuantity::P_prime, p_prime),
                              previous ? &*previous : nullptr);
    }
    benchmark::DoNotOptimize(previous->contact_radius);
  }
}
BENCHMARK(BM_MultiLevelSweep100)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
