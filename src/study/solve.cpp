#include "pericontact/study/solve.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/study/entry_loads.hpp"

namespace pericontact {

void SolverOptions::validate() const {
  localization.validate();
  fft.validate();
}

LocalizationMethod::LocalizationMethod(const Problem& problem, const LocalizationOptions& options)
    : problem_(problem) {
  // The lattice far field is the multi-level solver's, for one level too.
  if (problem.has_indenters() &&
      (problem.basis.size() > 1 || options.far_field == FarField::lattice))
    multi_ = std::make_shared<const MultiLevelSolver>(problem, options);
  else
    single_ = std::make_shared<const LocalizationSolver>(problem, options);
}

Solution LocalizationMethod::solve(const LoadSpec& load, const Solution* guess,
                                   double radius_guess) const {
  if (multi_)
    return localization_solution(problem_,
                                 multi_->solve(load, guess ? guess->multi_level.get() : nullptr));
  double radius = radius_guess;
  if (radius <= 0.0 && guess && guess->contact_radius > 0.0) radius = guess->contact_radius;
  return localization_solution(problem_, single_->solve(load, radius));
}

double LocalizationMethod::touching_radius() const {
  return 0.5 * problem_.nearest_indenter_distance();
}

std::vector<double> LocalizationMethod::entry_nominal_pressures() const {
  return multi_ ? multi_->entry_nominal_pressures() : std::vector<double>{0.0};
}

Solution solve(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
               const Progress& progress, double radius_hint) {
  if (options.method == Method::both)
    throw InputError("method", "\"both\"",
                     "one solve runs one method: \"localization\" or \"fft\"; compare() runs both");
  const bool levels = problem.has_indenters() && problem.basis.size() > 1 && options.entry_loads;
  if (options.method == Method::localization) {
    const LocalizationMethod method(problem, options.localization);
    try {
      Solution s = method.solve(load);
      if (levels) attach_entry_loads(s, entry_loads(problem, options, progress));
      return s;
    } catch (const ModelLimitError& error) {
      // The same error, with the largest value of every load quantity the model carries.
      std::vector<std::pair<std::string, double>> largest;
      if (const std::optional<Solution> limit = model_limit(problem, options.localization)) {
        for (const std::string& name : load_quantity_names()) {
          const double value = load_quantity_value(*limit, load_quantity(name));
          if (std::isfinite(value)) largest.emplace_back(name, value);
        }
      }
      throw ModelLimitError(error.what(), std::move(largest));
    }
  }
  double hint = radius_hint;
  if (hint <= 0.0 && problem.has_indenters() && options.fft.nx == 0)
    hint = grid_radius_estimate(problem, load, options.localization);
  Solution s = fft_solution(problem, solve_periodic(problem, load, options.fft, progress, hint));
  if (levels) attach_entry_loads(s, entry_loads(problem, options, progress));
  return s;
}

std::optional<Solution> model_limit(const Problem& problem, const LocalizationOptions& options) {
  if (!problem.has_indenters() || problem.basis.size() > 1) return std::nullopt;
  if (!problem.indenter().smooth()) return std::nullopt;
  try {
    const LocalizationSolver solver(problem, options);
    const double a = std::min(solver.largest_radius(), problem.indenter().max_radius());
    return localization_solution(problem, solver.solve({LoadKind::contact_radius, a}));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

double largest_load(const Problem& problem, const LocalizationOptions& options,
                    LoadQuantity quantity) {
  const std::optional<Solution> limit = model_limit(problem, options);
  return limit ? load_quantity_value(*limit, quantity) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace pericontact
