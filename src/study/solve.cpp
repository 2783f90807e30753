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

namespace {

/// A solution whose spot carries a negative load or pressure (beyond round-off) is not a
/// contact: it is refused, never reported. `level` names the spot for several levels.
void check_contact(double load, const SpotPressure& pressure, const std::string& level) {
  const std::vector<double>& p = pressure.node_pressure();
  double largest = 0.0, least = 0.0;
  for (const double v : p) {
    largest = std::max(largest, std::abs(v));
    least = std::min(least, v);
  }
  if (load > 0.0 && least >= -1e-6 * largest) return;
  throw NotAContactError(
      "the localization method's solution is not a contact" + level + ": " +
      (load > 0.0 ? "the pressure falls to " + format_value(least, 3) + " (" +
                        format_value(-100.0 * least / largest, 2) + " % of the peak) on the spot"
                  : "the load on the spot is " + format_value(load, 3)) +
      ". The localization method holds for profiles that rise from the axis and loads that keep "
      "the pressure positive; the FFT method (solver.method = \"fft\") solves the contact "
      "exactly");
}

}  // namespace

Solution LocalizationMethod::solve(const LoadSpec& load, const Solution* guess,
                                   double radius_guess) const {
  if (multi_) {
    Solution s = localization_solution(
        problem_, multi_->solve(load, guess ? guess->multi_level.get() : nullptr));
    for (std::size_t m = 0; m < s.multi_level->levels.size(); ++m) {
      const LevelSolution& level = s.multi_level->levels[m];
      if (level.in_contact)
        check_contact(level.load_per_indenter, level.pressure,
                      " on level " + std::to_string(m + 1));
    }
    return s;
  }
  double radius = radius_guess;
  if (radius <= 0.0 && guess && guess->contact_radius > 0.0) radius = guess->contact_radius;
  Solution s = localization_solution(problem_, single_->solve(load, radius));
  check_contact(s.load_per_indenter, s.localization->pressure, "");
  return s;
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
  if (options.method == Method::localization && std::isfinite(options.fft.solver.hardness))
    throw InputError("material.hardness", format_value(options.fft.solver.hardness),
                     "a hardness limit (p <= H) is solved by the FFT method only: set "
                     "solver.method = \"fft\"");
  if (options.method == Method::localization && !problem.material.coating.empty())
    throw InputError("coating.thickness",
                     format_value(problem.material.coating.layers.front().thickness),
                     "a coated half-space is solved by the FFT method: set solver.method = "
                     "\"fft\" (the localization method takes the homogeneous half-space)");
  if (options.method == Method::localization) {
    const LocalizationMethod method(problem, options.localization);
    try {
      Solution s = method.solve(load);
      if (std::abs(options.fft.friction_coupling) > 1e-3)
        s.warnings.push_back(
            "friction: the localization method's pressure is the frictionless one (uncoupled), "
            "while |mu beta| = " +
            format_value(std::abs(options.fft.friction_coupling), 3) +
            " (Dundurs' beta of dissimilar bodies): the pressure and the stresses are off by about "
            "that fraction; the FFT method (solver.method = \"fft\") solves it coupled");
      if (levels) attach_entry_loads(s, entry_loads(problem, options, progress));
      return s;
    } catch (const NotAContactError&) {
      throw;  // no load of this case is a contact: no largest load to give
    } catch (const ModelLimitError& error) {
      // The same error, with the largest value of every load quantity the model carries.
      std::vector<std::pair<std::string, double>> largest;
      if (!options.model_limit_values) throw;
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
