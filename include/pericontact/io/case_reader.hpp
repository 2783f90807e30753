#pragma once
/// A case file (TOML) read into a problem, a load, solver options and an optional sweep.
/// The one reader used by the command line and every other front end.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/stress/periodic_stress.hpp"
#include "pericontact/stress/localization_stress.hpp"

namespace pericontact {

/// A range or list of load values, read from [sweep].
struct SweepSpec {
  std::string quantity;        ///< one of the [load] keys, e.g. "pbar_prime"
  std::vector<double> values;  ///< the values of `quantity`, in input units, in order
};

/// A periodic height map given in [surface] instead of a lattice of indenters.
struct SurfaceInput {
  std::string path;  ///< resolved path of the .npy or CSV file
  double lx = 0.0;   ///< cell size  [length]
  double ly = 0.0;
};

/// Settings of `pericontact stress`, read from [stress].
struct StressSettings {
  double poisson_ratio = 0.3;           ///< nu of the half-space (default: the material's)
  double max_depth = 0.0;               ///< profiles run from z = 0 to max_depth  [length]
  int points = 201;                     ///< depths per profile
  std::string criterion = "von_mises";  ///< "von_mises" or "tresca"
  std::optional<double> yield_stress;   ///< Y: yield when sigma_vM = Y, or sigma_1 - sigma_3 = Y
  MeanStress mean_stress = MeanStress::seed;
  std::vector<double> planes;        ///< depths of the maps z = const  [length]
  std::vector<Vec2> profile_points;  ///< more profiles, at these (x, y)
  bool volume = false;               ///< write the field on a volume grid
  int volume_depths = 32;            ///< depths of the volume, 0 .. max_depth
  int map_nx = 0, map_ny = 0;        ///< map grid of the localization method; 0 = chosen
  SpotStressOptions spot;            ///< the localization method's near region
};

/// Everything a case file describes.
struct Case {
  /// The material and the surface: a lattice of indenters, or the [surface] height map (read).
  Problem problem;
  std::optional<LoadSpec> load;         ///< from [load]; required by `solve`
  LocalizationOptions localization;     ///< from [solver]
  std::string method = "localization";  ///< solver.method: "localization", "fft" or "both"
  FftMethodOptions fft;                   ///< from [solver]
  std::optional<SurfaceInput> surface;  ///< from [surface]
  std::optional<SweepSpec> sweep;       ///< from [sweep]; required by `sweep`
  StressSettings stress;                ///< from [stress] (defaults where it is absent)
  nlohmann::json resolved;              ///< the input with defaults filled in, for the output
  std::string source;                   ///< file name, or "<string>"
};

/// Converts a value of one of the [load] keys ("load_per_indenter", "nominal_pressure",
/// "contact_radius", "P_prime", "pbar_prime") into a LoadSpec. The primed keys need a sphere.
LoadSpec load_from_key(const Problem& problem, const std::string& key, double value);

/// The contact radius the FFT method's grid is built for in this case (0 where the grid is
/// given or the surface is a height map): grid_radius_estimate with the case's localization
/// options.
double case_radius_hint(const Case& input, const LoadSpec& load);

/// Reads and validates a case file. Relative paths inside (a profile table) are taken relative
/// to the file's folder. Throws InputError naming the key, the value and what is allowed.
Case read_case_file(const std::string& path);
/// The same for TOML text; `base_dir` resolves relative paths.
Case read_case_string(const std::string& text, const std::string& base_dir = ".");

}  // namespace pericontact
