#include "pericontact/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>

#include "pericontact/error.hpp"
#include "pericontact/study/entry_loads.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The solution's numbers without the method's own (large) solution.
Solution light(Solution solution) {
  solution.localization.reset();
  solution.multi_level.reset();
  solution.fft.reset();
  return solution;
}

PointStatus status_of(const Solution& solution) {
  return solution.converged() ? PointStatus::ok : PointStatus::not_converged;
}

}  // namespace

std::string to_string(PointStatus status) {
  switch (status) {
    case PointStatus::ok:
      return "ok";
    case PointStatus::beyond_model:
      return "beyond_model";
    case PointStatus::not_converged:
      return "not_converged";
  }
  return "ok";
}

int Sweep::beyond_model() const {
  int n = 0;
  for (const SweepPoint& p : points) n += p.status == PointStatus::beyond_model ? 1 : 0;
  return n;
}

int Sweep::not_converged() const {
  int n = 0;
  for (const SweepPoint& p : points)
    n += (p.status == PointStatus::not_converged ? 1 : 0) +
         (p.fft_status == PointStatus::not_converged ? 1 : 0);
  return n;
}

Sweep sweep(const Problem& problem, LoadQuantity quantity, const std::vector<double>& values,
            const SolverOptions& options, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  Sweep out;
  out.quantity = quantity;
  out.method = options.method;
  const std::string name = to_string(quantity);
  const auto at_point = [&](std::size_t i) {
    return " (sweep point " + std::to_string(i + 1) + " of " + std::to_string(values.size()) +
           ", " + name + " = " + format_value(values[i]) + ")";
  };
  if (values.empty() || values.size() > kMaxSweepPoints)
    throw InputError("sweep.values", std::to_string(values.size()) + " values",
                     "a sweep solves 1 ... " + std::to_string(kMaxSweepPoints) + " points");
  std::vector<LoadSpec> loads;  // converted (and checked) before anything is solved
  for (std::size_t i = 0; i < values.size(); ++i) {
    try {
      loads.push_back(to_load(problem, quantity, values[i]));
    } catch (const InputError& error) {
      throw InputError(error.key(), error.value(), error.allowed() + at_point(i));
    }
  }
  const bool local = options.method != Method::fft;
  const bool exact = options.method != Method::localization;
  std::optional<LocalizationMethod> solver;
  if (local) solver.emplace(problem, options.localization);
  SolverOptions fft_options = options;
  fft_options.method = Method::fft;
  fft_options.entry_loads = false;  // the sweep's own, once
  std::optional<Solution> guess;    // each point starts from the previous solution
  double beyond = std::numeric_limits<double>::infinity();  // the least value found beyond
  for (std::size_t i = 0; i < loads.size(); ++i) {
    if (progress)
      progress(std::to_string(i + 1) + "/" + std::to_string(loads.size()) + "  " + name + " = " +
               format_value(values[i], 6));
    SweepPoint point;
    point.value = values[i];
    try {
      if (local) {
        if (values[i] >= beyond) {
          // Every load quantity grows with the contact radius: a larger value is beyond too.
          point.status = PointStatus::beyond_model;
        } else {
          try {
            Solution s = solver->solve(loads[i], guess ? &*guess : nullptr);
            guess = s;
            point.status = status_of(s);
            point.localization = light(std::move(s));
          } catch (const ModelLimitError&) {
            point.status = PointStatus::beyond_model;
            beyond = values[i];
          }
        }
      }
      if (exact) {
        double hint = 0.0;
        if (local) {
          hint =
              point.localization ? point.localization->contact_radius : solver->touching_radius();
        }
        Solution s = solve(problem, loads[i], fft_options, {}, hint);
        (local ? point.fft_status : point.status) = status_of(s);
        point.fft = light(std::move(s));
      }
    } catch (const InputError& error) {
      throw InputError(error.key(), error.value(), error.allowed() + at_point(i));
    }
    out.points.push_back(std::move(point));
  }
  if (out.beyond_model() > 0)
    out.largest_value = largest_load(problem, options.localization, quantity);
  out.levels = problem.has_indenters() ? static_cast<int>(problem.basis.size()) : 1;
  out.map = !problem.has_indenters();
  if (out.levels > 1 && options.entry_loads) {
    SolverOptions entry = options;
    entry.method = local ? Method::localization : Method::fft;
    out.entry_nominal_pressure = entry_loads(problem, entry, progress).nominal_pressure;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

const std::vector<std::string>& curve_columns() {
  static const std::vector<std::string> names = {"contact_radius",
                                                 "load_per_indenter",
                                                 "nominal_pressure",
                                                 "max_pressure",
                                                 "centre_pressure",
                                                 "mean_pressure",
                                                 "contact_area_fraction",
                                                 "isolated_contact_radius",
                                                 "isolated_max_pressure",
                                                 "isolated_mean_pressure",
                                                 "relative_difference_contact_radius",
                                                 "relative_difference_contact_area",
                                                 "relative_difference_max_pressure",
                                                 "a_over_l",
                                                 "pbar_prime",
                                                 "p_max_prime",
                                                 "a_over_R",
                                                 "P_prime",
                                                 "hertz_a_over_R",
                                                 "iterations"};
  return names;
}

const std::vector<std::string>& curve_fft_columns() {
  static const std::vector<std::string> names = {
      "fft_contact_radius",
      "fft_contact_area_fraction",
      "fft_max_pressure",
      "fft_load_per_indenter",
      "fft_nominal_pressure",
      "fft_approach",
      "fft_spots_per_cell",
      "fft_error_contact_radius",
      "fft_error_max_pressure",
      "fft_iterations",
      "relative_difference_localization_fft_contact_radius"};
  return names;
}

std::vector<double> curve_row(const Solution* s) {
  if (s == nullptr) return std::vector<double>(curve_columns().size(), kNaN);
  const double iso_radius = s->isolated ? s->isolated->contact_radius : kNaN;
  const double iso_max = s->isolated ? s->isolated->max_pressure : kNaN;
  const double iso_mean = s->isolated ? s->isolated->mean_pressure : kNaN;
  const DimensionlessGroups& g = s->dimensionless;
  const RelativeDifferences& d = s->relative_difference;
  return {s->contact_radius,
          s->load_per_indenter,
          s->nominal_pressure,
          s->max_pressure,
          s->centre_pressure,
          s->mean_pressure,
          s->contact_area_fraction,
          iso_radius,
          iso_max,
          iso_mean,
          d.contact_radius,
          d.contact_area,
          d.max_pressure,
          g.a_over_l,
          g.pbar_prime,
          g.p_max_prime,
          g.a_over_R,
          g.P_prime,
          g.hertz_a_over_R,
          static_cast<double>(s->iterations)};
}

std::vector<std::string> curve_level_columns(int levels, bool both) {
  std::vector<std::string> names;
  if (levels <= 1) return names;
  for (int m = 1; m <= levels; ++m) {
    const std::string n = std::string("_").append(std::to_string(m));
    for (const char* base : {"in_contact", "contact_radius", "load_per_indenter", "max_pressure",
                             "centre_pressure", "isolated_contact_radius", "isolated_max_pressure",
                             "independent_contact_radius", "independent_load_per_indenter"})
      names.push_back(std::string(base) + n);
    if (both)
      for (const char* base : {"fft_contact_radius", "fft_load_per_indenter", "fft_max_pressure"})
        names.push_back(std::string(base) + n);
  }
  names.push_back("load_per_cell");
  return names;
}

namespace {
/// The per-level values of a row, in the order of curve_level_columns().
std::vector<double> level_values(const Sweep& sweep, const Solution* first, const Solution* fft,
                                 bool both) {
  std::vector<double> out;
  if (sweep.levels <= 1) return out;
  for (int m = 0; m < sweep.levels; ++m) {
    const SiteSolution* site =
        first && static_cast<int>(first->sites.size()) > m ? &first->sites[m] : nullptr;
    out.push_back(site ? (site->in_contact ? 1.0 : 0.0) : kNaN);
    out.push_back(site ? site->contact_radius : kNaN);
    out.push_back(site ? site->load_per_indenter : kNaN);
    out.push_back(site ? site->max_pressure : kNaN);
    out.push_back(site ? site->centre_pressure : kNaN);
    out.push_back(site && site->isolated ? site->isolated->contact_radius : kNaN);
    out.push_back(site && site->isolated ? site->isolated->max_pressure : kNaN);
    out.push_back(site && site->independent ? site->independent->contact_radius : kNaN);
    out.push_back(site && site->independent ? site->independent->load_per_indenter : kNaN);
    if (both) {
      const SiteSolution* f =
          fft && static_cast<int>(fft->sites.size()) > m ? &fft->sites[m] : nullptr;
      out.push_back(f ? f->contact_radius : kNaN);
      out.push_back(f ? f->load_per_indenter : kNaN);
      out.push_back(f ? f->max_pressure : kNaN);
    }
  }
  out.push_back(first ? first->load_per_cell : kNaN);
  return out;
}
}  // namespace

CurveTable curve_table(const Sweep& sweep) {
  CurveTable table;
  table.columns = curve_columns();
  const bool both = sweep.method == Method::both;
  table.both = both;
  if (both)
    table.columns.insert(table.columns.end(), curve_fft_columns().begin(),
                         curve_fft_columns().end());
  const std::string name = to_string(sweep.quantity);
  const std::vector<std::string> level_columns = curve_level_columns(sweep.levels, both);
  // The swept quantity's own column: among the columns, the per-level ones (load_per_cell), or
  // added (the approach).
  const bool among_levels =
      std::find(level_columns.begin(), level_columns.end(), name) != level_columns.end();
  if (!among_levels &&
      std::find(table.columns.begin(), table.columns.end(), name) == table.columns.end())
    table.columns.push_back(name);  // the approach: not a column of its own otherwise
  const std::size_t plain = table.columns.size();  // the columns before the per-level ones
  table.columns.insert(table.columns.end(), level_columns.begin(), level_columns.end());
  const auto own_index = static_cast<std::size_t>(
      std::find(table.columns.begin(), table.columns.end(), name) - table.columns.begin());
  // The isolated reference's columns under their old names, last (aliases, as "hertz" in JSON).
  const auto isolated_index = static_cast<std::size_t>(
      std::find(table.columns.begin(), table.columns.end(), "isolated_contact_radius") -
      table.columns.begin());
  for (const char* alias : {"hertz_contact_radius", "hertz_max_pressure", "hertz_mean_pressure"})
    table.columns.push_back(alias);
  // a height map's approach: a column of its own unless it is the swept quantity
  const bool approach_column = sweep.map && std::find(table.columns.begin(), table.columns.end(),
                                                      "approach") == table.columns.end();
  for (const SweepPoint& p : sweep.points) {
    const Solution* first = sweep.method == Method::fft
                                ? (p.fft ? &*p.fft : nullptr)
                                : (p.localization ? &*p.localization : nullptr);
    std::vector<double> row = curve_row(first);
    if (both) {
      const Solution* f = p.fft ? &*p.fft : nullptr;
      const DiscretisationError e =
          f && f->discretisation_error ? *f->discretisation_error : DiscretisationError{};
      const double local_radius = first ? first->contact_radius : kNaN;
      const std::vector<double> extra = {
          f ? f->contact_radius : kNaN,
          f ? f->contact_area_fraction : kNaN,
          f ? f->max_pressure : kNaN,  // NaN where the peak is unbounded
          f ? f->load_per_indenter : kNaN,
          f ? f->nominal_pressure : kNaN,
          f ? f->approach.value_or(kNaN) : kNaN,
          f && f->spots_per_cell ? static_cast<double>(*f->spots_per_cell) : kNaN,
          e.contact_radius,
          e.max_pressure,
          f ? static_cast<double>(f->iterations) : kNaN,
          relative_difference(local_radius, f ? f->contact_radius : kNaN)};
      row.insert(row.end(), extra.begin(), extra.end());
    }
    while (row.size() < plain) row.push_back(kNaN);
    const std::vector<double> levels = level_values(sweep, first, p.fft ? &*p.fft : nullptr, both);
    row.insert(row.end(), levels.begin(), levels.end());
    if (!std::isfinite(row[own_index]) || p.status == PointStatus::beyond_model)
      row[own_index] = p.value;
    for (std::size_t k = 0; k < 3; ++k) row.push_back(row[isolated_index + k]);
    // A height map: what rough-contact users read, the spots and the separation.
    if (sweep.map) {
      const Solution* f = p.fft ? &*p.fft : nullptr;
      if (approach_column) row.push_back(f ? f->approach.value_or(kNaN) : kNaN);
      row.push_back(f ? f->mean_gap.value_or(kNaN) : kNaN);
      row.push_back(f && f->spots_per_cell ? static_cast<double>(*f->spots_per_cell) : kNaN);
    }
    table.rows.push_back(std::move(row));
    table.status.push_back(to_string(p.status));
    if (both) table.fft_status.push_back(to_string(p.fft_status));
  }
  if (sweep.map) {
    if (approach_column) table.columns.push_back("approach");
    table.columns.push_back("mean_gap");
    table.columns.push_back("spots_per_cell");
  }
  // Columns that mean nothing for the kind of surface go, and a mean is named as one: several
  // levels have the levels' own radii (the mean of them saws when a level enters), a height
  // map has no indenters (no load per indenter, no isolated indenter, no a/l).
  // (the columns of one spot's own figures and of its isolated indenter)
  std::vector<std::string> dropped = {"centre_pressure",
                                      "mean_pressure",
                                      "isolated_contact_radius",
                                      "isolated_max_pressure",
                                      "isolated_mean_pressure",
                                      "relative_difference_contact_radius",
                                      "relative_difference_contact_area",
                                      "relative_difference_max_pressure",
                                      "a_over_l",
                                      "a_over_R",
                                      "hertz_a_over_R",
                                      "hertz_contact_radius",
                                      "hertz_max_pressure",
                                      "hertz_mean_pressure"};
  std::vector<std::pair<std::string, std::string>> renamed;
  if (sweep.levels > 1) {
    renamed = {{"contact_radius", "mean_contact_radius"}};
  } else if (sweep.map) {
    dropped.insert(dropped.end(), {"load_per_indenter", "P_prime"});
    renamed = {{"contact_radius", "mean_spot_radius"}};
  } else {
    dropped.clear();
  }
  if (!dropped.empty()) {
    std::vector<bool> keep(table.columns.size(), true);
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      keep[c] = std::find(dropped.begin(), dropped.end(), table.columns[c]) == dropped.end() ||
                table.columns[c] == name;  // the swept quantity stays
    const auto filtered = [&](const auto& values) {
      std::remove_cvref_t<decltype(values)> out;
      for (std::size_t c = 0; c < values.size(); ++c)
        if (keep[c]) out.push_back(values[c]);
      return out;
    };
    table.columns = filtered(table.columns);
    for (std::vector<double>& row : table.rows) row = filtered(row);
  }
  for (const auto& [from, to] : renamed)
    for (std::string& column : table.columns)
      if (column == from) column = to;
  return table;
}

}  // namespace pericontact
