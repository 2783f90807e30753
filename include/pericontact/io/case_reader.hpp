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
#include "pericontact/geometry/rough_surface.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"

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

/// Where a [surface] height map came from: a file, or the generator.
struct SurfaceInput {
  std::optional<SelfAffineSurface> generate;  ///< [surface] generate = {...}
  std::string path;  ///< resolved path of the .npy or CSV file (empty when generated)
  double lx = 0.0;   ///< cell size  [length]
  double ly = 0.0;
};

/// The grid fields an FFT solution can write ("pressure", "gap", "displacement", "height").
const std::vector<std::string>& output_field_names();
/// The formats of grid fields and stress maps ("npy", "vti").
const std::vector<std::string>& output_format_names();

/// [output]: what the grid fields of an FFT solution (and the stress maps and volume) are
/// written as. The defaults write every field in both formats.
struct OutputOptions {
  std::vector<std::string> fields = output_field_names();
  std::vector<std::string> formats = output_format_names();
  bool writes_field(const std::string& name) const;
  bool writes_format(const std::string& name) const;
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
  OutputOptions output;                 ///< from [output] (defaults where it is absent)
  Friction friction;                    ///< from [friction] (none where it is absent)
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
/// A load beyond the localization model in the case's terms: the message starts with the
/// case's own load key and value ("load.P_prime = 0.0044: this load (load_per_indenter = ...)
/// is too high ...") and ends with the largest value of that key the model carries, where known.
/// The largest values are kept.
ModelLimitError in_case_terms(const ModelLimitError& error, const Case& input);

/// A case's tables as data, in the order written: TOML tables as JSON objects, [[level]] as an
/// array of objects, integers and floating-point numbers kept apart. Front ends that build or
/// change a case (the command line's --set, the Python module) work on this form.
using CaseTables = nlohmann::ordered_json;

/// The tables of a case file, parsed but not yet validated. Throws InputError for a file that
/// cannot be read or is not TOML.
CaseTables read_case_tables(const std::string& path);
/// The same for TOML text; `source` names it in messages.
CaseTables parse_case_tables(const std::string& text, const std::string& source = "<string>");
/// A value as written on the command line: TOML syntax (0.2, 1e-3, "text", [256, 448], true);
/// anything that is not a TOML value is taken as a bare string (sphere).
CaseTables parse_case_value(const std::string& text);
/// Sets the dotted `key` ("lattice.pitch", "level[2].height", "title") to `value`, creating the
/// tables on the way (and the next [[level]] for level[k+1]). A quantity of [load] replaces
/// the one given; a null value removes the key. The key itself is checked when the case is read.
/// Throws InputError for a key that cannot be a path (naming it).
void set_case_key(CaseTables& tables, const std::string& key, const CaseTables& value);
/// A dotted key in one spelling, as set_case_key reads it: elements without leading zeros
/// ("level[02].height" -> "level[2].height"). Throws
/// InputError for a key that cannot be a path.
std::string canonical_case_key(const std::string& key);
/// Reads and validates a case from its tables, exactly as from the file; relative paths are
/// taken relative to `base_dir`, and `source` names the case in the output.
Case read_case(const CaseTables& tables, const std::string& base_dir, const std::string& source);
/// The folder relative paths of a case file are taken from ("." for a bare file name).
std::string case_folder(const std::string& path);

/// Reads and validates a case file. Relative paths inside (a profile table, a height map) are
/// taken relative to the file's folder. Throws InputError naming the key, the value and what is
/// allowed.
Case read_case_file(const std::string& path);
/// The same for TOML text; `base_dir` resolves relative paths.
Case read_case_string(const std::string& text, const std::string& base_dir = ".");

}  // namespace pericontact
