#pragma once
/// A case file (TOML) read into a problem, a load, solver options and an optional sweep.
/// The one reader used by the command line and every other front end.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/localization.hpp"
#include "pericontact/problem.hpp"

namespace pericontact {

/// A range or list of load values, read from [sweep].
struct SweepSpec {
  std::string quantity;        ///< one of the [load] keys, e.g. "pbar_prime"
  std::vector<double> values;  ///< the values of `quantity`, in input units, in order
};

/// Everything a case file describes.
struct Case {
  Problem problem;
  std::optional<LoadSpec> load;      ///< from [load]; required by `solve`
  LocalizationOptions localization;  ///< from [solver]
  std::optional<SweepSpec> sweep;    ///< from [sweep]; required by `sweep`
  nlohmann::json resolved;           ///< the input with defaults filled in, for the output
  std::string source;                ///< file name, or "<string>"
};

/// Converts a value of one of the [load] keys ("load_per_indenter", "nominal_pressure",
/// "contact_radius", "P_prime", "pbar_prime") into a LoadSpec. The primed keys need a sphere.
LoadSpec load_from_key(const Problem& problem, const std::string& key, double value);

/// Reads and validates a case file. Relative paths inside (a profile table) are taken relative
/// to the file's folder. Throws InputError naming the key, the value and what is allowed.
Case read_case_file(const std::string& path);
/// The same for TOML text; `base_dir` resolves relative paths.
Case read_case_string(const std::string& text, const std::string& base_dir = ".");

}  // namespace pericontact
