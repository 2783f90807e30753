#pragma once
/// Solving a problem at one load by the method chosen: the entry point every front end calls.
#include <limits>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/progress.hpp"
#include "pericontact/results/solution.hpp"

namespace pericontact {

/// Which method solves, and the settings of both (the [solver] table of a case file).
struct SolverOptions {
  Method method = Method::localization;  ///< `both` only for sweeps (and implied by compare)
  LocalizationOptions localization;
  FftMethodOptions fft;
  /// Throws InputError naming the field where a value is outside its range.
  void validate() const;
};

/// Solves `problem` at `load` by options.method (localization or fft). A lattice's FFT grid is
/// sized by the localization method's contact radius (or `radius_hint`, > 0, where the caller
/// has one). Throws InputError for a load or problem the method does not take, ModelLimitError
/// where the localization method's spots would touch. A solve that does not converge is not an
/// error: its status says so.
Solution solve(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
               const Progress& progress = {}, double radius_hint = 0.0);

/// The largest value of `quantity` the localization model carries: its value where the spots
/// (nearly) touch. NaN where there is none (the flat punch, whose radius is fixed; the approach).
double largest_load(const Problem& problem, const LocalizationOptions& options,
                    LoadQuantity quantity);

}  // namespace pericontact
