#pragma once
/// The stress field under a solved problem, from either method's solution, and its maxima.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/geometry/problem.hpp"
#include "pericontact/results/solution.hpp"
#include "pericontact/stress/localization_stress.hpp"
#include "pericontact/stress/periodic_stress.hpp"

namespace pericontact {

/// How the stress field is built.
struct StressFieldOptions {
  MeanStress mean_stress = MeanStress::seed;  ///< the uniform in-plane stress (a convention)
  SpotStressOptions spot;                     ///< the localization method's near region
  int map_nx = 0;  ///< the localization method's map grid, 2 ... 4096; 0 = 48 points along x
  int map_ny = 0;  ///< and square pixels
  /// Full sliding: the spots carry the traction mu p along the sliding direction as well.
  Friction friction;
  /// Throws InputError naming the field ("map_grid", "near_radius", "blend_width") where a value
  /// is outside its range.
  void validate() const;
};

/// The stress field under a solved problem, from the localization solution or the FFT solution,
/// with the same mean-stress convention for both and the half-space's own Poisson ratio
/// (Material::halfspace_nu).
class StressField {
 public:
  /// From the solution's own method: the localization method's spot pressure (lattices of one
  /// site), the multi-level localization method's spot pressures laid on a grid of the cell
  /// (about 16 pixels per smallest spot radius, each pixel the mean of 4 x 4 values; the
  /// stresses by the periodic solution of that pressure), or the FFT method's pressure on its
  /// grid. Throws InputError (key "near_radius") for
  /// a near region below 1.5 nearest-neighbour distances.
  StressField(const Problem& problem, const Solution& solution,
              const StressFieldOptions& options = {});
  ~StressField();
  StressField(StressField&&) noexcept;
  StressField& operator=(StressField&&) noexcept;

  /// "localization" or "fft".
  std::string method() const { return localization_ || multi_level_ ? "localization" : "fft"; }
  StressTensor at(double x, double y, double z) const;
  std::vector<StressTensor> profile(double x, double y, const std::vector<double>& depths) const;
  /// The stress on map_grid()'s points at depth z (layout of PeriodicGrid).
  std::vector<StressTensor> plane(double z) const;
  /// The grid of the maps: the FFT solution's, or the lattice's rectangular cell at
  /// StressFieldOptions::map_nx x map_ny (default 48 points along x) for the localization method.
  const PeriodicGrid& map_grid() const { return grid_; }
  /// Oz: a spot centre (the highest site's indenter axis; for a height map, the highest
  /// pressure).
  Vec2 spot_centre() const { return spot_; }
  /// O'z: the centre of the unloaded zone (the lattice's deepest hole; for a height map or a
  /// basis of several sites, the largest gap).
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
  bool multi_level_ = false;
  PeriodicGrid grid_;
  Vec2 spot_{0.0, 0.0}, gap_{0.0, 0.0}, first_{1.0, 0.0}, second_{0.0, 1.0};
  Vec2 origin_{0.0, 0.0};  ///< where the localization solution's spots stand: the site's offset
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
  /// The largest principal stress on the surface (z = 0): the tensile stress that opens cracks
  /// at a spot's edge (negative where the surface is in compression everywhere).
  StressPoint tensile;
};
/// The largest tau_max and von Mises stress in the cell for 0 <= z <= max_depth: a search on a
/// grid over the primitive cell (16 x 16 points, or the FFT grid; depths graded toward the
/// surface over 1.5 nearest-neighbour distances and over three contact radii, a few more down
/// to max_depth), then a compass search from the best grid points. With `start`, only the compass
/// search, from start's two locations (a field close to the one that gave them). Each maximum
/// is reported as its periodic image nearest spot_centre(); one that the search left within
/// 1e-6 of a length scale below the surface, with the surface's value the same to 1e-6, at z = 0.
StressMaxima stress_maxima(const StressField& field, double max_depth,
                           const StressMaxima* start = nullptr);

/// The yield criteria.
enum class YieldCriterion {
  von_mises,  ///< yield where sigma_vM = Y
  tresca      ///< yield where sigma_1 - sigma_3 = 2 tau_max = Y
};
/// "von_mises", "tresca".
std::string to_string(YieldCriterion criterion);

/// The yield measure of a criterion at the maxima: sigma_vM or sigma_1 - sigma_3.
double yield_measure(const StressMaxima& maxima, YieldCriterion criterion);
/// The criterion's maximum and where it is (value = the yield measure).
StressPoint criterion_point(const StressMaxima& maxima, YieldCriterion criterion);

}  // namespace pericontact
