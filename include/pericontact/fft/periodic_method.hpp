#pragma once
/// The FFT method applied to a case: grid choice, the solve (with a coarser grid for the error
/// estimate), spots, and the same summary as the localization method.
#include <compare>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/fft/spots.hpp"
#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/localization/localization_solver.hpp"

namespace pericontact {

/// Settings of the FFT method for a problem.
struct FftMethodOptions {
  int nx = 0;                       ///< grid along x; 0 = chosen from points_per_radius (lattices)
  int ny = 0;                       ///< grid along y
  double points_per_radius = 32.0;  ///< pixels per estimated contact radius (lattices), 2 ... 1024
  FftOptions solver;                ///< the conjugate-gradient solver's controls
  bool error_estimate = true;       ///< also solve on a grid of half the resolution
  /// The discretisation error the method aims at (0 = no refinement, else 1e-5 ... 0.5): while
  /// the estimate of the contact radius, the area fraction or the peak pressure is above it, an
  /// automatic grid (a lattice without solver.grid) is doubled along both axes, up to
  /// kMaxRefinedPixels, each grid started from the last.
  double target_error = 1e-3;
  /// Full sliding between dissimilar bodies: mu times Dundurs' beta, and the sliding direction
  /// [rad]. The friction traction mu p then displaces the surfaces normally as well (w_t(q) =
  /// -i mu beta (q/|q| . f) 2 P(q) / (E* |q|)), and the pressure is solved with that coupling,
  /// by repeated solves on the gap it changes. 0: uncoupled (beta = 0, or no friction).
  double friction_coupling = 0.0;
  double friction_direction = 0.0;
  /// Throws InputError naming the field ("grid", "points_per_radius", or the solver's) where a
  /// value is outside its range.
  void validate() const;
};

/// One site's part of a grid solution: its indenters' own surfaces (HeightMap::owner), so that
/// where spots join, each site carries the pressure on its own surface.
struct SiteFigures {
  int indenters = 0;               ///< the site's indenters in the rectangular cell
  int touching = 0;                ///< of which touch (some pixel of their surface in contact)
  int spots = 0;                   ///< spots that hold some of the site's contact
  double contact_radius = 0.0;     ///< mean of sqrt(area / pi) over the touching indenters; 0
                                   ///< out of contact  [length]
  double load_per_indenter = 0.0;  ///< the site's load over its indenters  [force]
  double max_pressure = 0.0;       ///< on the site's surfaces; 0 out of contact  [pressure]
  bool in_contact() const { return touching > 0; }
};

/// One spot of a contact topology: the sorted indices (cell_indenters()) of the indenters whose
/// surfaces it holds, and whether it reaches its own periodic image.
struct SpotTopology {
  std::vector<int> indenters;
  bool wraps = false;
  auto operator<=>(const SpotTopology&) const = default;
};

/// Which indenters touch, which of them touch within one spot, which spots percolate: the
/// spots sorted. Two grids compare only where their topologies are equal.
struct ContactTopology {
  std::vector<SpotTopology> spots;
  bool operator==(const ContactTopology&) const = default;
  /// Spots that hold more than one indenter's surface.
  int joined() const;
};

/// Quantities of one grid solution that the summary reports and the error estimate compares.
struct PeriodicFigures {
  /// The mean radius sqrt(area / pi) of the indenters in contact (a lattice: each indenter's
  /// area its own, however its spots have joined), the mean equivalent radius of the spots for
  /// a height map  [length]
  double contact_radius = 0.0;
  double contact_area_fraction = 0.0;  ///< sum of spot areas / cell area  [-]
  double pixel_area_fraction = 0.0;    ///< contact pixels / all pixels  [-]
  double max_pressure = 0.0;           ///< [pressure]
  double nominal_pressure = 0.0;       ///< [pressure]
  double approach = 0.0;               ///< [length]
  double mean_gap = 0.0;  ///< the gap's mean over the cell: the mean separation [length]
  int spots = 0;
  std::vector<SiteFigures> sites;  ///< one per site of the basis; empty for a height map
  ContactTopology topology;        ///< a lattice's; empty for a height map
  /// A lattice whose spots join across the crease between two indenters' surfaces (the
  /// envelope's, open at any finite load): twice the pixel area per face in contact across it,
  /// over the cell's area, a bound on the contact the grid may count there that a finer grid
  /// opens. 0 where no spots join  [-]
  double crease_area_fraction = 0.0;
};

/// The FFT solution of a case.
struct PeriodicResult {
  /// the surface solved (lattice surface, or the problem's height map itself)
  std::shared_ptr<const HeightMap> surface;
  FftSolution field;
  std::vector<Spot> spots;
  PeriodicFigures figures;
  int indenters_per_cell = 0;  ///< 0 for a height map
  /// The surface's hardness the solve bounded the pressure by (infinity: none).
  double hardness = std::numeric_limits<double>::infinity();
  /// The rectangular cell's indenters (cell_indenters()), whose indices the surface's owners
  /// and the spots' shares carry; empty for a height map.
  std::vector<CellIndenter> indenters;
  double load_per_indenter = std::numeric_limits<double>::quiet_NaN();
  /// The same figures on a grid of half the resolution (solver.error_estimate), if solved.
  std::optional<PeriodicFigures> coarse;
  PeriodicGrid coarse_grid;
  double total_seconds = 0.0;
  /// Where the grid chosen from points_per_radius was capped at kMaxAutomaticPixels: what it
  /// would have been.
  std::string grid_note;
  /// Where a grid given (solver.grid, a height map) has a large prime factor (above 13): how
  /// much slower its transforms are and the nearest fast sizes.
  std::string grid_size_note;
  /// Every grid solved, in order (the coarse grid first; the last is `field`'s).
  std::vector<PeriodicGrid> grids;
  /// Whether the estimates met FftMethodOptions::target_error; empty where no target applies
  /// (no estimate, a grid or height map given, target 0).
  std::optional<bool> target_met;
  /// Why the refinement stopped short of the target (the cap, memory), or empty.
  std::string refinement_note;
  double target_error = 0.0;  ///< FftMethodOptions::target_error of the solve
};

/// The most pixels a grid chosen from points_per_radius may have (2^20, 1024 x 1024); finer grids
/// are given with solver.grid.
inline constexpr std::int64_t kMaxAutomaticPixels = std::int64_t{1} << 20;
/// The most pixels the refinement toward target_error goes to (2^22, 2048 x 2048).
inline constexpr std::int64_t kMaxRefinedPixels = std::int64_t{1} << 22;
/// The memory of an FFT solve and its outputs per pixel  [bytes]: the solver's arrays, the
/// coarse grid's, the fields (streamed to their files). Measured: 7.8 doubles per pixel at the
/// peak of a whole `pericontact solve` at 2048 x 2048; 12 allows for the spots' labels.
inline constexpr double kFftBytesPerPixel = 8.0 * 12.0;

/// The largest prime factor of n (n >= 2).
int largest_prime_factor(int n);
/// A note on a grid side with a prime factor above 13 (slow transforms), naming `key` and the
/// nearest sizes whose prime factors are 2, 3, 5, 7; empty for fast sizes.
std::string slow_size_note(const std::string& key, int nx, int ny);

/// The contact radius a lattice problem's grid is built for: the localization method's (with
/// `localization`), else, beyond it or for a basis of several sites, half the nearest indenter
/// distance (the isolated radius where smaller); for an approach, the geometric overlap; a flat
/// punch's own radius.
double grid_radius_estimate(const Problem& problem, const LoadSpec& load,
                            const LocalizationOptions& localization = {});

/// Chooses the grid for a lattice problem: points_per_radius pixels per estimated contact
/// radius, even sizes whose halves have prime factors 2, 3, 5, 7 only (so that the coarse grid
/// of the error estimate is exactly half), pixels as square as the cell allows.
/// A grid given in the options (nx, ny) is returned as it is.
PeriodicGrid choose_grid(const Problem& problem, const FftMethodOptions& options,
                         double radius_estimate);

/// Solves the problem by the FFT method at `load` (nominal_pressure, load_per_indenter or
/// approach). `progress`, if given, is called with a short message before each grid solve.
/// `radius_hint` (> 0), the contact radius a caller has already found (the localization
/// method's), sizes the grid instead of grid_radius_estimate() with default localization
/// options (solve() passes the estimate with the caller's own).
PeriodicResult solve_periodic(const Problem& problem, const LoadSpec& load,
                              const FftMethodOptions& options,
                              const std::function<void(const std::string&)>& progress = {},
                              double radius_hint = 0.0);

/// One site's estimate: relative differences of its figures; NaN with `note` saying why where
/// they mean nothing (the two grids join the site's spots differently, the site touches on one
/// grid only, an unbounded peak).
struct SiteDiscretisationError {
  double contact_radius = std::numeric_limits<double>::quiet_NaN();
  double load_per_indenter = std::numeric_limits<double>::quiet_NaN();
  double max_pressure = std::numeric_limits<double>::quiet_NaN();
  std::string note;
};

/// Relative differences |coarse - fine| / |fine| of the half-resolution solve; NaN where there
/// is none (no coarse grid, an unbounded peak pressure, grids of different contact topology).
struct DiscretisationError {
  double contact_radius = std::numeric_limits<double>::quiet_NaN();
  double contact_area_fraction = std::numeric_limits<double>::quiet_NaN();
  double max_pressure = std::numeric_limits<double>::quiet_NaN();
  double nominal_pressure = std::numeric_limits<double>::quiet_NaN();
  /// Whether the two grids have the same contact topology (spots, which indenters touch, which
  /// are joined); where not, the radius and area estimates compare different contacts and are
  /// NaN, and `topology_note` says how they differ.
  bool same_topology = true;
  std::string topology_note;
  std::vector<SiteDiscretisationError> sites;  ///< one per site of a lattice
};
DiscretisationError discretisation_error(const Problem& problem, const PeriodicResult& result);

}  // namespace pericontact
