#pragma once
/// The loads at which the levels of a multi-level array enter contact, by either method.
#include <vector>

#include "pericontact/geometry/problem.hpp"
#include "pericontact/progress.hpp"
#include "pericontact/study/solve.hpp"

namespace pericontact {

/// The nominal pressure at which every site first touches: 0 for the highest sites, NaN where
/// the localization model's limit (spots touching) comes first. Found where the gap at the
/// site's apex, with the site kept out of contact, closes: by the localization method to 1e-7
/// relative, by the FFT method (regula falsi on its solves with the site removed, from the
/// localization method's entry load, on one grid: the one the FFT method chooses for spots of
/// half the touching radius, or the user's) to 1e-5 in the root and about 1e-4 in the grid.
struct EntryLoads {
  Method method = Method::localization;
  std::vector<double> nominal_pressure;  ///< one per site  [pressure]
  int solves = 0;                        ///< the FFT method's solves
  double seconds = 0.0;
};

/// The entry loads of `problem`'s sites by options.method (localization or fft). Throws
/// InputError for a height map.
EntryLoads entry_loads(const Problem& problem, const SolverOptions& options,
                       const Progress& progress = {});

/// Copies the entry loads into the solution's sites.
void attach_entry_loads(Solution& solution, const EntryLoads& entry);

}  // namespace pericontact
