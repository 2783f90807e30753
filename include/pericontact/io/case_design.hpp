#pragma once
/// Design studies on a case: a numeric key of the case file varied over a range until the
/// results meet targets (study/design), and maps of the results over two keys. The key is any
/// one `--set` takes (lattice.pitch, indenter.radius, level[2].height, a [load] quantity,
/// material.*); the results are named as below.
#include <optional>
#include <string>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/io/output_folder.hpp"
#include "pericontact/progress.hpp"
#include "pericontact/results/solution.hpp"
#include "pericontact/study/design.hpp"

namespace pericontact {

/// The results a target may name: contact_radius, contact_area_fraction, max_pressure,
/// centre_pressure, mean_pressure, load_per_indenter, load_per_cell, nominal_pressure,
/// a_over_l, P_prime, pbar_prime, approach, mean_gap, spots_per_cell, entry_nominal_pressure
/// (several levels: the nominal pressure at which the last level enters contact), the
/// stresses' tau_max, von_mises, tau_max_depth, von_mises_depth and yield_nominal_pressure (the
/// nominal pressure at first yield, with stress.yield_stress); and per level
/// levels[m].contact_radius, .load_per_indenter, .max_pressure, .centre_pressure, .in_contact,
/// .entry_nominal_pressure (m = 1, 2, ...).
const std::vector<std::string>& design_result_names();

/// "max_pressure<=1.2e3", "contact_area_fraction >= 0.03", "contact_radius=5". Throws
/// InputError (key "--target") naming what is wrong, with the result names.
DesignTarget parse_design_target(const std::string& text);

/// How a design question is solved: the fast method searches, the exact one checks.
struct DesignMethods {
  Method fast = Method::localization;
  std::optional<Method> check = Method::fft;  ///< none where the fast method is the exact one
};
/// The case's: solver.method "localization" (the default) and "both" search by the
/// localization method and check by the FFT method; "fft" and a height map search by the FFT
/// method alone.
DesignMethods design_methods(const Case& input);

/// The targets' values at `key` = x by `method`: the case read with the key set (as --set
/// would), solved at its load (and the stress report where a target needs it).
DesignEvaluator case_design_evaluator(const CaseTables& tables, const std::string& base_dir,
                                      const std::string& source, const std::string& key,
                                      const std::vector<DesignTarget>& targets, Method method);

/// A design question on a case and its answer.
struct CaseDesign {
  std::string key;
  std::string source;
  DesignMethods methods;
  DesignResult result;
};

/// Varies `key` over [from, to] until the targets are met. The key and both ends are checked
/// first (InputError naming the key and the value); so is every target's result.
CaseDesign design_case(const CaseTables& tables, const std::string& base_dir,
                       const std::string& source, const std::string& key, double from, double to,
                       const std::vector<DesignTarget>& targets, const DesignOptions& options = {},
                       const Progress& progress = {});

/// design.json: key, range, targets, methods, met, roots or feasible intervals, the stretches
/// beyond the model, the best point where not met, the checks (both methods' values and their
/// relative difference), the samples and the number of evaluations.
nlohmann::json design_json(const CaseDesign& design);
/// design.json and samples.csv (the key, status, each target's result at every sample).
std::vector<OutputFile> design_files(const CaseDesign& design);

/// One axis of a map: a key and its values ("lattice.pitch=5:40:60": 60 values from 5 to 40).
struct DesignAxis {
  std::string key;
  std::vector<double> values;
};
/// "KEY=FROM:TO:N" (N from 2 to 1000) or "KEY=V1,V2,..." (increasing). Throws InputError (key
/// "--vary").
DesignAxis parse_design_axis(const std::string& text);

/// A map of the results over two keys.
struct DesignMap {
  DesignAxis first, second;
  std::vector<DesignTarget> targets;
  Method method = Method::localization;
  std::vector<std::string> results;  ///< the headline results, then the targets' own
  /// results x first x second, C order: values[(r * n1 + i) * n2 + j]; NaN where none.
  std::vector<double> values;
  std::vector<std::string> status;  ///< n1 x n2: ok, beyond_model, not_converged, input_error
  /// n1 x n2: every target holds (with targets; an `=` target within 1e-3 relative)
  std::vector<bool> feasible;
  double seconds = 0.0;
  double at(std::size_t r, std::size_t i, std::size_t j) const {
    return values[(r * first.values.size() + i) * second.values.size() + j];
  }
};

/// Solves the case at every point of the grid by the fast method, in parallel over the points.
DesignMap design_map(const CaseTables& tables, const std::string& base_dir,
                     const std::string& source, const DesignAxis& first, const DesignAxis& second,
                     const std::vector<DesignTarget>& targets, const Progress& progress = {});

/// map.csv (one row per point: both keys, status, feasible, every result), map.npy (shape
/// (results, n1, n2)) and map.json (the axes, the result names in the array's order, the
/// targets, the method).
std::vector<OutputFile> design_map_files(const DesignMap& map);

}  // namespace pericontact
