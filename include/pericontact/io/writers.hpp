#pragma once
/// Output of solutions: summary.json, pressure CSV files, the sweep curve.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/localization/localization_solver.hpp"

namespace pericontact {

/// The summary of one solution: the keys of the output contract (contact_radius,
/// load_per_indenter, nominal_pressure, max_pressure, contact_area_fraction, hertz, solver,
/// dimensionless, input, ...).
nlohmann::json summary_json(const Case& input, const SingleLevelSolution& solution);
/// summary.json of an FFT solution: the keys of the localization summary (same meaning; the
/// contact radius is the spots' mean equivalent radius), plus solver {method, iterations,
/// residual, solve_seconds, grid, ...}, spots [...], discretisation_error {...}.
nlohmann::json periodic_summary_json(const Case& input, const PeriodicResult& result);

/// The localization figures in the form of SingleLevelSolution for an FFT result, so that the
/// sweep curve and the comparison use one set of definitions.
SingleLevelSolution as_single_level(const Case& input, const PeriodicResult& result);

/// A JSON number, or null where the value is not finite (NaN, infinity).
nlohmann::json json_number(double value);

/// Column names of the sweep curve, in order.
std::vector<std::string> curve_columns();
/// One row of the sweep curve, in the order of curve_columns().
/// For a height map the columns that need indenters (pitch, radius, load per indenter) are NaN.
std::vector<double> curve_row(const Case& input, const SingleLevelSolution& solution);
/// The sweep curve as CSV text: a header of curve_columns(), then one line per row (%.10g;
/// NaN written "nan", e.g. the sphere-only columns for other shapes).
std::string curve_csv(const std::vector<std::vector<double>>& rows);
/// The same with the given header (rows as long as `columns`).
std::string curve_csv(const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& columns);

/// Writes `files` (name -> content) into `dir`, creating it. Every file is first written to a
/// temporary name and renamed, so a failure leaves no half-written file behind.
void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files);

/// Pressure on the spot on a polar grid: columns r, theta, x, y, pressure.
std::string pressure_grid_csv(const SingleLevelSolution& solution, int radii = 41, int angles = 72);
/// Radial pressure profiles toward the nearest neighbour and toward the gap between neighbours,
/// with the isolated (Hertz) profile at the same load: columns r, r_over_a, pressure_neighbour,
/// pressure_gap, pressure_isolated.
std::string pressure_profile_csv(const Problem& problem, const SingleLevelSolution& solution,
                                 int points = 101);

}  // namespace pericontact
