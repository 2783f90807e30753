#pragma once
/// What `pericontact stress` reports: the stress field of a solved case from either method, its
/// profiles, maps and maxima, and the nominal pressure at which yield starts.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/stress/periodic_stress.hpp"
#include "pericontact/stress/localization_stress.hpp"

namespace pericontact {

/// The stress field under a solved case, from the localization solution or the FFT solution,
/// with the same mean-stress convention and Poisson ratio (StressSettings) for both.
class StressField {
 public:
  /// From the localization solution (lattice cases).
  StressField(const Case& input, const SingleLevelSolution& solution);
  /// From the FFT solution (lattice or height-map cases).
  StressField(const Case& input, const PeriodicResult& result);
  ~StressField();
  StressField(StressField&&) noexcept;
  StressField& operator=(StressField&&) noexcept;

  /// "localization" or "fft".
  std::string method() const { return localization_ ? "localization" : "fft"; }
  StressTensor at(double x, double y, double z) const;
  std::vector<StressTensor> profile(double x, double y, const std::vector<double>& depths) const;
  /// The stress on map_grid()'s points at depth z (layout of PeriodicGrid).
  std::vector<StressTensor> plane(double z) const;
  /// The grid of the maps: the FFT solution's, or the lattice's rectangular cell at
  /// stress.map_grid (default 48 points along x) for the localization method.
  const PeriodicGrid& map_grid() const { return grid_; }
  /// Oz: a spot centre (an indenter's axis; for a height map, the highest pressure).
  Vec2 spot_centre() const { return spot_; }
  /// O'z: the centre of the unloaded zone (the lattice's deepest hole; for a height map, the
  /// largest gap).
  Vec2 gap_centre() const { return gap_; }
  double nominal_pressure() const { return nominal_; }
  /// The contact spots' radius (the FFT method: their mean equivalent radius)  [length].
  double contact_scale() const { return contact_scale_; }
  /// The lattice's nearest-neighbour distance (a height map: the shorter cell side)  [length].
  double layer_scale() const { return layer_scale_; }
  /// The primitive cell searched for the maxima: corner and two edge vectors.
  Vec2 cell_first() const { return first_; }
  Vec2 cell_second() const { return second_; }

 private:
  std::unique_ptr<LocalizationStress> localization_;
  std::unique_ptr<PeriodicStress> periodic_;
  PeriodicGrid grid_;
  Vec2 spot_{0.0, 0.0}, gap_{0.0, 0.0}, first_{1.0, 0.0}, second_{0.0, 1.0};
  double nominal_ = 0.0;
  double contact_scale_ = 0.0;
  double layer_scale_ = 1.0;
};

/// The twelve columns of a stress record: sxx, syy, szz, sxy, sxz, syz, s1, s2, s3, tau_max,
/// von_mises, hydrostatic.
const std::vector<std::string>& stress_field_names();
/// The twelve values of a tensor in the order of stress_field_names().
std::array<double, 12> stress_record(const StressTensor& s);

/// A maximum and where it is.
struct StressPoint {
  double value = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
};
struct StressMaxima {
  StressPoint tau_max;
  StressPoint von_mises;
};
/// The largest tau_max and von Mises stress in the cell for 0 <= z <= max_depth: a search on a
/// grid over the primitive cell (16 x 16 points, or the FFT grid; depths graded toward the
/// surface over 1.5 nearest-neighbour distances and over three contact radii, a few more down
/// to max_depth), then a compass search from the best grid points. With `start`, only the compass
/// search, from start's two locations (a field close to the one that gave them).
StressMaxima stress_maxima(const StressField& field, double max_depth,
                           const StressMaxima* start = nullptr);

/// The yield measure of a criterion: sigma_vM ("von_mises") or sigma_1 - sigma_3 ("tresca").
double yield_measure(const StressMaxima& maxima, const std::string& criterion);

/// The first yield under increasing load.
struct YieldOnset {
  bool reached = false;
  double nominal_pressure = 0.0;   ///< p-bar at which the measure's maximum reaches Y
  double load_per_indenter = 0.0;  ///< p-bar / N (NaN for a height map)
  StressPoint where;               ///< the maximum at that load (value = the measure)
  int solves = 0;
  std::string note;  ///< why it was not reached, where it was not
};
/// Throws InputError where the case cannot have a yield onset: no stress.yield_stress, no
/// [load], or an indenter with an unbounded pressure (yield at any load).
void check_yield_onset_case(const Case& input);

/// Solves the case at increasing nominal pressure (the method of solver.method) until the
/// criterion's maximum equals stress.yield_stress, to a relative 1e-6; `progress` is told of
/// each solve. The FFT method solves every load on the grid of the case's own load. Where the
/// yield stress is not reached (the localization model's limit first, a maximum that stops
/// growing, a failed solve) the result says why in `note`.
YieldOnset yield_onset(const Case& input,
                       const std::function<void(const std::string&)>& progress = {});
/// The same from a field already solved at the case's load, with its maxima (no second solve).
YieldOnset yield_onset(const Case& input, const StressField& at_case_load,
                       const StressMaxima& maxima_at_case_load,
                       const std::function<void(const std::string&)>& progress = {});

}  // namespace pericontact
