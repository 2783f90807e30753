#pragma once
/// Solving a problem at one load by the method chosen: the entry point every front end calls.
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/localization/multi_level_solver.hpp"
#include "pericontact/progress.hpp"
#include "pericontact/results/solution.hpp"

namespace pericontact {

/// Which method solves, and the settings of both (the [solver] table of a case file).
struct SolverOptions {
  Method method = Method::localization;  ///< `both` only for sweeps (and implied by compare)
  LocalizationOptions localization;
  FftMethodOptions fft;
  /// Several levels: solve() also finds the load at which each level enters contact, by the
  /// same method (study/entry_loads.hpp).
  bool entry_loads = true;
  /// A load beyond the localization model: the error also gives the largest value of every
  /// load quantity the model carries (several solves more); a design's search does without.
  bool model_limit_values = true;
  /// Throws InputError naming the field where a value is outside its range.
  void validate() const;
};

/// The localization method for a problem: the single-level solver for a basis of one site, the
/// multi-level solver (section 3 of the seed) for several sites, behind one interface.
class LocalizationMethod {
 public:
  /// Throws InputError for a problem the method does not take or options outside their ranges.
  LocalizationMethod(const Problem& problem, const LocalizationOptions& options);
  /// Solves at `load`, starting from `guess` (a previous solution of the same problem, e.g. the
  /// last point of a sweep) where given; a single level starts from `radius_guess` (> 0) where
  /// given, else from the guess's radius. Throws as the solvers do.
  Solution solve(const LoadSpec& load, const Solution* guess = nullptr,
                 double radius_guess = 0.0) const;
  /// Half the nearest indenter distance, where spots touch  [length].
  double touching_radius() const;
  /// Whether the problem has several levels (sites).
  bool multi_level() const { return multi_ != nullptr; }
  /// The nominal pressure at which each site first touches (0 for the highest; NaN where the
  /// model's limit comes first); for one site, {0}.
  std::vector<double> entry_nominal_pressures() const;

 private:
  const Problem& problem_;
  std::shared_ptr<const LocalizationSolver> single_;
  std::shared_ptr<const MultiLevelSolver> multi_;
};

/// Solves `problem` at `load` by options.method (localization or fft). A lattice's FFT grid is
/// sized by the localization method's contact radius with options.localization (or
/// `radius_hint`, > 0, where the caller has one). Throws InputError for a load or problem the
/// method does not take, ModelLimitError where the localization method's spots would touch (with
/// the largest value of every load quantity the model carries). A solve that does not converge
/// is not an error: its status says so. With several levels and options.entry_loads, the sites
/// carry their entry loads.
Solution solve(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
               const Progress& progress = {}, double radius_hint = 0.0);

/// The localization model at its limit: the solution whose spots (nearly) touch (a gap of 1e-3
/// of the spot diameter), or the profile table's last radius. None where there is no such limit
/// (the flat punch, whose radius is fixed; a height map; a basis of several sites).
std::optional<Solution> model_limit(const Problem& problem, const LocalizationOptions& options);

/// The largest value of `quantity` the localization model carries, from model_limit(). NaN where
/// there is none (also for the approach, not a load of that method).
double largest_load(const Problem& problem, const LocalizationOptions& options,
                    LoadQuantity quantity);

}  // namespace pericontact
