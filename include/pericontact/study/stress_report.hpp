#pragma once
/// The stresses under a solved problem as a report: depth profiles through a spot (Oz), through
/// the unloaded zone (O'z) and at given points, maps at given depths, a volume, the largest
/// tau_max and von Mises stress in the cell, and the nominal pressure at which yield starts.
#include <optional>
#include <string>
#include <vector>

#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/solve.hpp"

namespace pericontact {

/// What the report computes (the [stress] table of a case file).
struct StressReportOptions {
  /// Profiles, the volume and the maxima cover 0 <= z <= max_depth; 0 = from the solution
  /// (report_max_depth): the depth scales with the largest spot  [length]
  double max_depth = 0.0;
  int points = 201;  ///< depths per profile, 2 ... 100000
  YieldCriterion criterion = YieldCriterion::von_mises;
  std::optional<double> yield_stress;  ///< Y (> 0): find the nominal pressure at first yield
  std::vector<double> planes;          ///< depths of maps z = const (>= 0, at most 1000)  [length]
  std::vector<Vec2> profile_points;    ///< more profiles at these (x, y) (at most 1000)
  bool volume = false;                 ///< the field on a volume grid as well
  int volume_depths = 32;              ///< planes of the volume, 0 ... max_depth, 2 ... 4096
  StressFieldOptions field;            ///< mean in-plane stress, near region, map grid
  /// Throws InputError naming the field where a value is outside its range.
  void validate() const;
};

/// max_depth, or its default for the solution: five radii of the largest spot (where the
/// stresses of a spot have fallen to those of the nominal pressure), at least a quarter of the
/// nearest-neighbour distance and at most 1.5 of it (a height map: 20 pixels, the shorter cell
/// side). A tenth of the pitch for a 2 um spot in a 40 um array, not 60 um.
double report_max_depth(const Problem& problem, const StressReportOptions& options,
                        const Solution& solution);

/// The first yield under increasing load.
struct YieldOnset {
  bool reached = false;
  double nominal_pressure = 0.0;   ///< p-bar at which the measure's maximum reaches Y
  double load_per_indenter = 0.0;  ///< p-bar / N (NaN for a height map)
  StressPoint where;               ///< the maximum at that load (value = the measure)
  int solves = 0;
  std::string note;  ///< why it was not reached, where it was not
};

/// Throws InputError (key "yield_stress") where the problem cannot have a yield onset: no
/// yield_stress, or an indenter with an unbounded pressure (yield at any load).
void check_yield_onset(const Problem& problem, const StressReportOptions& options);

/// Solves at increasing nominal pressure (options.method) until the criterion's maximum equals
/// yield_stress, to a relative 1e-6, starting from the field already solved at `load` and its
/// maxima (searched for down to `max_depth`); `progress` is told of each solve. The FFT method
/// solves every load on the grid of `at_load`. Where the yield stress is not reached (the
/// localization model's limit first, a maximum that stops growing, a failed solve) the result
/// says why in `note`.
YieldOnset yield_onset(const Problem& problem, const SolverOptions& options,
                       const StressReportOptions& stress, const StressField& at_load,
                       const StressMaxima& maxima_at_load, double max_depth,
                       const Progress& progress = {});
/// The same, solving `load` first.
YieldOnset yield_onset(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
                       const StressReportOptions& stress, const Progress& progress = {});

/// A depth profile: the stress at (x, y) and the depths.
struct StressProfile {
  /// "spot_centre" (Oz), "gap_centre" (O'z), "spot_centre_<m>" (several levels), "point_K"
  /// (profile_points); a height map: "peak_pressure" and "tau_max_peak" (through the points of
  /// the largest pressure and of the largest tau_max)
  std::string name;
  Vec2 at{0.0, 0.0};
  std::vector<double> depths;
  std::vector<StressTensor> stress;
  /// The largest tau_max and von Mises stress along the profile and their depths (x, y = at):
  /// refined between the samples around the largest one (golden section), so that a maximum
  /// between two samples is found.
  StressPoint tau_max_peak;
  StressPoint von_mises_peak;
};

/// The twelve fields of stress_field_names() on the map grid's points: fields[f][i * ny + j].
struct StressMap {
  double z = 0.0;
  std::vector<std::vector<double>> fields;
};

/// The twelve fields on `depths` planes z = 0, dz, ... below the map grid:
/// fields[f][(i * ny + j) * depths + k].
struct StressVolume {
  int depths = 0;
  double dz = 0.0;
  std::vector<std::vector<double>> fields;
};

/// The stresses across a coating's interface with the substrate (z = the layer's thickness; the
/// traction there, sigma_zz and the shear, is continuous through it): what drives delamination.
struct InterfaceStress {
  double depth = 0.0;        ///< [length]
  StressPoint normal_max;    ///< the largest sigma_zz (> 0: tension pulling the layer off)
  StressPoint normal_min;    ///< the smallest (the largest compression)
  StressPoint shear_max;     ///< the largest sqrt(sigma_xz^2 + sigma_yz^2)
  double mean_normal = 0.0;  ///< sigma_zz's mean over the cell: -p-bar (the layer's equilibrium)
};

struct StressReport {
  Solution solution;          ///< the solve at the load
  double halfspace_nu = 0.0;  ///< the half-space's Poisson ratio
  MeanStress mean_stress = MeanStress::seed;
  double mean_in_plane_stress = 0.0;  ///< of the convention at the nominal pressure
  double nominal_pressure = 0.0;
  double max_depth = 0.0;
  std::vector<StressProfile> profiles;
  PeriodicGrid map_grid;
  std::vector<StressMap> planes;
  std::optional<StressVolume> volume;
  StressMaxima maxima;
  /// false where the contact pressure is unbounded (flat punch, cone tip, power law k <= 1):
  /// the stresses are unbounded there too, and the maxima are where the search stopped.
  bool maxima_bounded = true;
  std::optional<YieldOnset> yield_onset;  ///< with options.yield_stress
  /// A coated body (the FFT method): the stresses across the first layer's interface, on the
  /// map grid's points.
  std::optional<InterfaceStress> interface;
  double seconds = 0.0;
};

/// The volume grids allowed: nx * ny * volume_depths at most 2^24 points (12 fields: 1.6 GB).
constexpr std::size_t kMaxVolumePoints = std::size_t{1} << 24;

/// Solves the problem at the load by options.method and computes the report. Checks the yield
/// onset's preconditions and the volume's size before the stresses are computed (InputError).
StressReport stress_report(const Problem& problem, const LoadSpec& load,
                           const SolverOptions& options, const StressReportOptions& stress,
                           const Progress& progress = {});

}  // namespace pericontact
