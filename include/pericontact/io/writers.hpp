#pragma once
/// Output files of pericontact: the results of the studies as JSON, CSV, .npy and .vti.
/// Nothing here computes physics; every number comes from the study's structs.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/io/output_folder.hpp"
#include "pericontact/results/solution.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"

namespace pericontact {

/// A JSON number, or null where the value is not finite (NaN, infinity).
nlohmann::json json_number(double value);
/// A JSON file's text: indented by two, a newline at the end; bytes of a string that are not
/// UTF-8 (a file name of other bytes) written as U+FFFD rather than failing the file.
std::string json_text(const nlohmann::json& value);

/// summary.json of a solution, either method: the keys of the output contract (contact_radius,
/// load_per_indenter, nominal_pressure, max_pressure, contact_area_fraction, isolated (and its
/// alias hertz), relative_difference, dimensionless, sites, converged, solver, input, ...; the
/// FFT method adds approach, spots, cell, discretisation_error, ...). docs/input.md lists them.
nlohmann::json summary_json(const Case& input, const Solution& solution);

/// The files of `pericontact solve`: summary.json, and the localization method's pressure CSV
/// files or the FFT method's grid fields (.npy and fields.vti).
std::vector<OutputFile> solution_files(const Case& input, const Solution& solution);

/// spots.csv of an FFT solution: one row per contact spot of the cell, largest first (spot,
/// pixels, area, equivalent_radius, load, max_pressure, centroid_x, centroid_y (nan where it
/// wraps), wraps, resolved; a lattice adds level, the level carrying most of its load, and
/// indenters, how many indenters' surfaces it holds): the spot-size distribution.
std::string spots_csv(const Problem& problem, const PeriodicResult& result);

/// Numbers as CSV text: a header of `columns`, then one line per row (%.10g; NaN written "nan").
std::string table_csv(const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& columns);
/// curve.csv: the curve's columns, then `status` (and `fft_status` for method both).
std::string curve_csv(const CurveTable& table);
/// The files of `pericontact sweep`: curve.csv and sweep.json.
std::vector<OutputFile> sweep_files(const Case& input, const Sweep& sweep);

/// comparison.json of `pericontact compare`.
nlohmann::json comparison_json(const Case& input, const Comparison& comparison);
/// The files of `pericontact compare`: comparison.json, summary_fft.json,
/// summary_localization.json (where the load is within the model), profile_comparison.csv.
std::vector<OutputFile> comparison_files(const Case& input, const Comparison& comparison);

/// The files of `pericontact stress`: summary.json with its "stress" object, the profiles'
/// CSV files, the maps and the volume (.vti and .npy).
std::vector<OutputFile> stress_files(const Case& input, const StressReport& report);
/// The "stress" object of that summary.json.
nlohmann::json stress_json(const Case& input, const StressReport& report);

/// Pressure on the spot on a polar grid: columns r, theta, x, y, pressure.
std::string pressure_grid_csv(const SingleLevelSolution& solution, int radii = 41, int angles = 72);
/// The pressure on the spot of level `level` (0-based) of a multi-level solution along two
/// directions (toward its nearest spot, and toward the gap beside it) and the isolated
/// indenter's under the level's load: columns r, r_over_a, pressure_neighbour, pressure_gap,
/// pressure_isolated.
std::string level_profile_csv(const Problem& problem, const MultiLevelSolution& solution,
                              std::size_t level, int points = 101);
/// Radial pressure profiles toward the nearest neighbour and toward the gap between neighbours,
/// with the isolated profile at the same load: columns r, r_over_a, pressure_neighbour,
/// pressure_gap, pressure_isolated.
std::string pressure_profile_csv(const Problem& problem, const SingleLevelSolution& solution,
                                 int points = 101);

}  // namespace pericontact
