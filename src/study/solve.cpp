#include "pericontact/study/solve.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "pericontact/error.hpp"

namespace pericontact {

void SolverOptions::validate() const {
  localization.validate();
  fft.validate();
}

Solution solve(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
               const Progress& progress, double radius_hint) {
  if (options.method == Method::both)
    throw InputError("method", "\"both\"",
                     "one solve runs one method: \"localization\" or \"fft\"; compare() runs both");
  if (options.method == Method::localization)
    return localization_solution(problem,
                                 LocalizationSolver(problem, options.localization).solve(load));
  double hint = radius_hint;
  if (hint <= 0.0 && problem.has_indenters() && options.fft.nx == 0)
    hint = grid_radius_estimate(problem, load, options.localization);
  return fft_solution(problem, solve_periodic(problem, load, options.fft, progress, hint));
}

double largest_load(const Problem& problem, const LocalizationOptions& options,
                    LoadQuantity quantity) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!problem.has_indenters() || problem.basis.size() > 1) return nan;
  if (!problem.indenter().smooth()) return nan;
  try {
    const LocalizationSolver solver(problem, options);
    const double a = std::min(solver.largest_radius(), problem.indenter().max_radius());
    return load_quantity_value(
        localization_solution(problem, solver.solve({LoadKind::contact_radius, a})), quantity);
  } catch (const std::exception&) {
    return nan;
  }
}

}  // namespace pericontact
