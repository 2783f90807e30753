#include "pericontact/study/entry_loads.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/localization/log_root.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The FFT method's entry load of site m: with the site removed, the gap that its apex (at the
/// depth h_max - h_m below the highest) would have, w(x_m) + depth - delta, closes.
double fft_entry(const Problem& problem, std::size_t m, double start, const SolverOptions& options,
                 const PeriodicGrid& grid, int& solves) {
  std::vector<Site> others;
  for (std::size_t s = 0; s < problem.basis.size(); ++s)
    if (s != m) others.push_back(problem.basis[s]);
  const Problem reduced(problem.material, problem.lattice, others);
  const double top = problem.basis[highest_site(problem)].height;
  const double depth = top - problem.basis[m].height;
  const RectangularCell cell = rectangular_cell(problem.lattice);
  Vec2 apex{0.0, 0.0};
  for (const CellIndenter& c : cell_indenters(problem, cell))
    if (c.site == static_cast<int>(m)) {
      apex = c.position;
      break;
    }
  FftMethodOptions fft = options.fft;
  fft.nx = grid.nx;
  fft.ny = grid.ny;
  fft.error_estimate = false;
  const auto gap = [&](double pbar) {
    const PeriodicResult r = solve_periodic(reduced, {LoadKind::nominal_pressure, pbar}, fft);
    ++solves;
    const double w = interpolate_periodic(r.field.grid, r.field.displacement, apex[0], apex[1]);
    return (w + depth - r.figures.approach) / depth;
  };
  LogRootOptions root;
  root.growth = 1.25;
  root.growth_steps = 40;
  root.x_tolerance = 1e-5;
  root.g_tolerance = 1e-10;
  root.max_iterations = 60;
  return log_root(gap, start, root);
}

}  // namespace

EntryLoads entry_loads(const Problem& problem, const SolverOptions& options,
                       const Progress& progress) {
  if (!problem.has_indenters())
    throw InputError("surface", "(height map)", "entry loads need a lattice of indenter levels");
  const auto start = std::chrono::steady_clock::now();
  EntryLoads out;
  out.method = options.method == Method::fft ? Method::fft : Method::localization;
  // The localization method's entry loads: the answer, or the FFT method's start.
  std::vector<double> local;
  try {
    local = LocalizationMethod(problem, options.localization).entry_nominal_pressures();
  } catch (const InputError&) {
    if (out.method == Method::localization) throw;
  }
  if (out.method == Method::localization) {
    out.nominal_pressure = local;
  } else {
    const double top = problem.basis[highest_site(problem)].height;
    for (std::size_t m = 0; m < problem.basis.size(); ++m) {
      if (problem.basis[m].height == top) {
        out.nominal_pressure.push_back(0.0);
        continue;
      }
      double guess = m < local.size() && std::isfinite(local[m]) && local[m] > 0.0
                         ? local[m]
                         : independent_entry_pressure(problem, m);
      if (progress) progress("entry load of level " + std::to_string(m + 1));
      // One grid for every solve: the one the method chooses for spots of half the touching
      // radius (what matters is the displacement at the apex, away from the spots; at the
      // entry the spots above are small, and a grid sized for them would be needlessly fine).
      const PeriodicGrid grid =
          choose_grid(problem, options.fft, 0.25 * problem.nearest_indenter_distance());
      out.nominal_pressure.push_back(fft_entry(problem, m, guess, options, grid, out.solves));
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

void attach_entry_loads(Solution& solution, const EntryLoads& entry) {
  for (SiteSolution& site : solution.sites)
    if (static_cast<std::size_t>(site.site) < entry.nominal_pressure.size())
      site.entry_nominal_pressure = entry.nominal_pressure[site.site];
}

}  // namespace pericontact
