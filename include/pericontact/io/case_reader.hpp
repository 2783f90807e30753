#pragma once
/// A case file (TOML) read into a problem, a load, the solver's and the stress report's options
/// and an optional sweep: the one reader of every front end.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"

namespace pericontact {

/// The [load] as written: the quantity and its value, and the load the solvers take.
struct CaseLoad {
  LoadQuantity quantity = LoadQuantity::load_per_indenter;
  double value = 0.0;  ///< in the quantity's own units
  LoadSpec spec;       ///< converted (P' to P, pbar' to pbar)
};

/// A range or list of load values, read from [sweep].
struct SweepSpec {
  LoadQuantity quantity = LoadQuantity::load_per_indenter;  ///< one of the [load] keys
  std::vector<double> values;  ///< the values of `quantity`, in input units, in order
};

/// Where a [surface] height map came from.
struct SurfaceInput {
  std::string path;  ///< resolved path of the .npy or CSV file
  double lx = 0.0;   ///< cell size  [length]
  double ly = 0.0;
};

/// Everything a case file describes.
struct Case {
  /// The material and the surface: a lattice of indenters, or the [surface] height map (read).
  Problem problem;
  std::optional<CaseLoad> load;         ///< from [load]; required by `solve`
  SolverOptions solver;                 ///< from [solver]
  std::optional<SurfaceInput> surface;  ///< from [surface]
  std::optional<SweepSpec> sweep;       ///< from [sweep]; required by `sweep`
  StressReportOptions stress;           ///< from [stress] (defaults where it is absent)
  nlohmann::json resolved;              ///< the input with defaults filled in, for the output
  std::string source;                   ///< file name, or "<string>"
};

/// Converts a value of one of the [load] keys ("load_per_indenter", "nominal_pressure",
/// "contact_radius", "P_prime", "pbar_prime", "approach") into a LoadSpec; errors name
/// "load.<key>". The primed keys need a sphere.
LoadSpec load_from_key(const Problem& problem, const std::string& key, double value);

/// A library error in the case file's terms: an option field the library names ("rings",
/// "points_per_radius", "volume_depths", ...) becomes its key ("solver.rings", ...); keys that
/// are already dotted ("lattice.vectors", "load.contact_radius") stay as they are.
InputError in_case_terms(const InputError& error);

/// Reads and validates a case file. Relative paths inside (a profile table, a height map) are
/// taken relative to the file's folder. Throws InputError naming the key, the value and what is
/// allowed.
Case read_case_file(const std::string& path);
/// The same for TOML text; `base_dir` resolves relative paths.
Case read_case_string(const std::string& text, const std::string& base_dir = ".");

}  // namespace pericontact
