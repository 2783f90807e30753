// Timing of the periodic FFT solver (PeriodicContactSolver, Polonsky-Keer conjugate gradients).
// Run: build/bench/bench_fft  (Release build; see docs/performance.md)
//
// 1. Square lattice of spheres, pitch l = 1, R = 1, E* = 1, nominal pressure pbar = 0.036
//    (Hertz a = (3 pbar l^2 R / (4 E*))^(1/3) = 0.3, so a/l ~ 0.3), on n x n grids:
//    - BM_TransformPair/n: one r2c + one c2r transform with the solver's own plans and threads;
//    - BM_SolverIteration/n/start: time per CG iteration, report.seconds / report.iterations of
//      a full solve to 1e-8 (manual time), from the uniform pressure (start = 0) or from the
//      solution on the n/2 grid (start = 1, what `pericontact solve` does), with counters
//        iteration_ratio    time of an iteration proper (one fused convolution) / pair_ms,
//        refreshes, direct  set changes applied by a refresh (a convolution) or directly,
//        cg_iterations      iterations of the solve,
//        conv_per_iter      convolutions (transform pairs) per iteration,
//        pair_ms            mean of 20 transform_pair() calls, measured in the same function,
//        ratio              per-iteration time / pair_ms,
//        ratio_per_conv     (solve seconds / convolutions) / pair_ms,
//        doubles_per_point  memory_bytes() / (8 n^2),
//        a_over_l           equivalent contact radius sqrt(contact area / pi) / l,
//        solve_s            seconds of one solve,
//        threads            the solver's threads (FftOptions::threads = 0: its default).
// 2. BM_SeedCase/k: the seed's cases, hexagonal lattice of spheres R = 1, E* = 1, to relative
//    1e-8: k = 0: l' = 1, pbar' = 0.12; k = 1: l' = 0.5, pbar' = 0.12; k = 2: l' = 0.25,
//    P' = 0.01 (pbar' = pi pbar / (2 E*), P' = pi P / (2 E* R^2)). The grid has about 32 pixels
//    per Hertz contact radius a = (3 P R / (4 E*))^(1/3) along x; the time is the solve time.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/study/solve.hpp"

using namespace pericontact;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kModulus = 1.0;  // E*
constexpr double kRadius = 1.0;   // R
constexpr int kPairCalls = 20;    // transform pairs averaged inside BM_SolverIteration

// Square lattice, l = 1: pbar = P / l^2 with the Hertz load P = 4 E* a^3 / (3 R) for a = 0.3.
constexpr double kSquarePitch = 1.0;
constexpr double kSquarePressure = 4.0 * kModulus * 0.3 * 0.3 * 0.3 / (3.0 * kRadius);

Problem square_problem() {
  return {Material::from_contact_modulus(kModulus), Lattice::square(kSquarePitch),
          Indenter::sphere(kRadius)};
}

FftOptions options() {
  FftOptions o;
  o.tolerance = 1e-8;
  return o;
}

// Mean seconds of one transform pair over kPairCalls calls (after two warm-up calls).
double mean_pair_seconds(PeriodicContactSolver& solver) {
  solver.transform_pair();
  solver.transform_pair();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kPairCalls; ++k) solver.transform_pair();
  const auto stop = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(stop - start).count() / kPairCalls;
}

void BM_TransformPair(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PeriodicContactSolver solver(lattice_surface(square_problem(), n, n), kModulus, options());
  for (auto _ : state) {
    solver.transform_pair();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TransformPair)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond);

void BM_SolverIteration(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> start;
  if (state.range(1) == 1) {  // the coarse solution, each coarse pixel on its 2 x 2 fine ones
    PeriodicContactSolver coarse(lattice_surface(square_problem(), n / 2, n / 2), kModulus,
                                 options());
    const FftSolution c = coarse.solve_nominal_pressure(kSquarePressure);
    start.resize(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        start[static_cast<std::size_t>(i) * n + j] =
            c.pressure[static_cast<std::size_t>(i / 2) * (n / 2) + j / 2];
  }
  PeriodicContactSolver solver(lattice_surface(square_problem(), n, n), kModulus, options());
  FftSolution s;
  double seconds = 0.0, iterations = 0.0, convolutions = 0.0;  // over all solves
  double proper = 0.0;
  for (auto _ : state) {
    s = solver.solve_nominal_pressure(kSquarePressure, start);
    proper += s.report.iteration_seconds;
    state.SetIterationTime(s.report.seconds / s.report.iterations);
    seconds += s.report.seconds;
    iterations += s.report.iterations;
    convolutions += s.report.convolutions;
  }
  if (!s.report.converged) state.SkipWithError("solve did not converge");
  // The transform pair side by side, in the same process and with the same plans.
  const double pair = mean_pair_seconds(solver);
  const double per_iteration = seconds / iterations;
  const double n2 = static_cast<double>(n) * n;
  state.counters["cg_iterations"] = s.report.iterations;
  state.counters["conv_per_iter"] = convolutions / iterations;
  state.counters["pair_ms"] = 1e3 * pair;
  state.counters["ratio"] = per_iteration / pair;
  state.counters["ratio_per_conv"] = seconds / convolutions / pair;
  state.counters["iteration_ratio"] = proper / iterations / pair;
  state.counters["refreshes"] = s.report.refreshes;
  state.counters["direct"] = s.report.direct_corrections;
  state.counters["doubles_per_point"] =
      static_cast<double>(solver.memory_bytes()) / (sizeof(double) * n2);
  state.counters["a_over_l"] =
      std::sqrt(s.pixel_area_fraction * kSquarePitch * kSquarePitch / kPi) / kSquarePitch;
  state.counters["solve_s"] = seconds / state.iterations();
  state.counters["threads"] = s.report.threads;
}
// Two solves at 512^2 and 1024^2, one at 2048^2 (a few seconds each).
BENCHMARK(BM_SolverIteration)
    ->Args({512, 0})
    ->Args({512, 1})
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Iterations(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolverIteration)
    ->Args({2048, 0})
    ->Args({2048, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The seed's cases on the hexagonal lattice (rectangular cell l x l sqrt(3), two spheres).
struct SeedCase {
  const char* name;
  double pitch;  // l' = l / R
  double pbar;   // nominal pressure
};

SeedCase seed_case(int k) {
  const double density_unit = 2.0 / std::sqrt(3.0);  // density times l^2
  switch (k) {
    case 0:
      return {"l'=1 pbar'=0.12", 1.0, 0.12 * 2.0 * kModulus / kPi};
    case 1:
      return {"l'=0.5 pbar'=0.12", 0.5, 0.12 * 2.0 * kModulus / kPi};
    default: {
      const double load = 0.01 * 2.0 * kModulus * kRadius * kRadius / kPi;  // P from P'
      return {"l'=0.25 P'=0.01", 0.25, load * density_unit / (0.25 * 0.25)};
    }
  }
}

void BM_SeedCase(benchmark::State& state) {
  const SeedCase c = seed_case(static_cast<int>(state.range(0)));
  const Lattice lattice = Lattice::hexagonal(c.pitch * kRadius);
  const Problem problem{Material::from_contact_modulus(kModulus), lattice,
                        Indenter::sphere(kRadius)};
  const double load = c.pbar / lattice.density();  // P per indenter
  const double a_hertz = std::cbrt(3.0 * load * kRadius / (4.0 * kModulus));
  const double l = c.pitch * kRadius;
  const int nx = smooth_size(static_cast<int>(std::ceil(32.0 * l / a_hertz)));
  const int ny = smooth_size(static_cast<int>(std::ceil(nx * std::sqrt(3.0))));
  PeriodicContactSolver solver(lattice_surface(problem, nx, ny), kModulus, options());
  FftSolution s;
  double seconds = 0.0;
  for (auto _ : state) {
    s = solver.solve_nominal_pressure(c.pbar);
    state.SetIterationTime(s.report.seconds);
    seconds += s.report.seconds;
  }
  if (!s.report.converged) state.SkipWithError("solve did not converge");
  char label[160];
  std::snprintf(label, sizeof label, "%s grid %dx%d, a_Hertz/dx=%.1f", c.name, nx, ny,
                a_hertz / (l / nx));
  state.SetLabel(label);
  state.counters["cg_iterations"] = s.report.iterations;
  state.counters["convolutions"] = s.report.convolutions;
  state.counters["solve_s"] = seconds / state.iterations();
  state.counters["pixel_area_fraction"] = s.pixel_area_fraction;
  // Equivalent radius of one spot, sqrt(area per indenter in contact / pi), over l.
  state.counters["a_over_l"] = std::sqrt(s.pixel_area_fraction / (lattice.density() * kPi)) / l;
  state.counters["a_hertz_over_l"] = a_hertz / l;
  state.counters["residual"] = s.report.residual;
  state.counters["threads"] = s.report.threads;
}
BENCHMARK(BM_SeedCase)->DenseRange(0, 2)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
// The seed's Fig. 6 case (three levels, l' = 1, P' = 0.059 per cell) as `pericontact solve`
// runs it with solver.method = "fft": the grid from the multi-level localization method's
// smallest radius, the fine and the error-estimate solves (no entry loads).
void BM_Fig6Levels(benchmark::State& state) {
  const Indenter sphere = Indenter::sphere(1.0);
  const Vec2 third{0.5, 0.5 / std::sqrt(3.0)};
  const Problem problem{
      Material::from_contact_modulus(1.0), Lattice::hexagonal(1.0),
      std::vector<Site>{Site{{0.0, 0.0}, sphere, 0.0}, Site{third, sphere, -0.014},
                        Site{{2.0 * third[0], 2.0 * third[1]}, sphere, -0.037}}};
  SolverOptions options;
  options.method = Method::fft;
  options.entry_loads = false;
  const LoadSpec load = to_load(problem, LoadQuantity::P_prime, 0.059);
  Solution s;
  for (auto _ : state) {
    s = solve(problem, load, options);
    benchmark::DoNotOptimize(s.contact_radius);
  }
  char label[80];
  std::snprintf(label, sizeof label, "grid %dx%d", s.fft->field.grid.nx, s.fft->field.grid.ny);
  state.SetLabel(label);
}
BENCHMARK(BM_Fig6Levels)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
