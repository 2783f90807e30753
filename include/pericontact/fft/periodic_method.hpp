#pragma once
/// The FFT method applied to a case: grid choice, the solve (with a coarser grid for the error
/// estimate), spots, and the same summary as the localization method.
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/fft/spots.hpp"

namespace pericontact {

/// Quantities of one grid solution that the summary reports and the error estimate compares.
struct PeriodicFigures {
  double contact_radius = 0.0;         ///< mean equivalent radius of the spots  [length]
  double contact_area_fraction = 0.0;  ///< sum of spot areas / cell area  [-]
  double pixel_area_fraction = 0.0;    ///< contact pixels / all pixels  [-]
  double max_pressure = 0.0;           ///< [pressure]
  double nominal_pressure = 0.0;       ///< [pressure]
  double approach = 0.0;               ///< [length]
  int spots = 0;
};

/// The FFT solution of a case.
struct PeriodicResult {
  HeightMap surface;  ///< the surface solved (lattice surface or height map)
  FftSolution field;
  std::vector<Spot> spots;
  PeriodicFigures figures;
  int indenters_per_cell = 0;  ///< 0 for a height map
  double load_per_indenter = std::numeric_limits<double>::quiet_NaN();
  /// The same figures on a grid of half the resolution (solver.error_estimate), if solved.
  std::optional<PeriodicFigures> coarse;
  PeriodicGrid coarse_grid;
  double total_seconds = 0.0;
};

/// Chooses the grid for a lattice case: points_per_radius pixels per estimated contact radius
/// (from the localization method, or the touching radius where it does not apply), sizes with
/// prime factors 2, 3, 5, 7 only, pixels as square as the cell allows.
/// A grid given in the case (solver.grid) is returned as it is.
PeriodicGrid choose_grid(const Case& input, double radius_estimate);

/// Solves the case by the FFT method at `load` (nominal_pressure, load_per_indenter or
/// approach). `progress`, if given, is called with a short message before each grid solve.
/// `radius_hint` (> 0), the contact radius a caller has already found (the localization
/// method's), sizes the grid instead of a localization solve of its own.
PeriodicResult solve_periodic(const Case& input, const LoadSpec& load,
                              const std::function<void(const std::string&)>& progress = {},
                              double radius_hint = 0.0);

/// Relative differences |coarse - fine| / |fine| of the half-resolution solve; NaN where there
/// is none (no coarse grid, an unbounded peak pressure).
struct DiscretisationError {
  double contact_radius = std::numeric_limits<double>::quiet_NaN();
  double contact_area_fraction = std::numeric_limits<double>::quiet_NaN();
  double max_pressure = std::numeric_limits<double>::quiet_NaN();
  double nominal_pressure = std::numeric_limits<double>::quiet_NaN();
};
DiscretisationError discretisation_error(const Case& input, const PeriodicResult& result);

/// summary.json of an FFT solution: the keys of the localization summary (same meaning; the
/// contact radius is the spots' mean equivalent radius), plus solver {method, iterations,
/// residual, solve_seconds, grid, ...}, spots [...], discretisation_error {...}.
nlohmann::json periodic_summary_json(const Case& input, const PeriodicResult& result);

/// The localization figures in the form of SingleLevelSolution for an FFT result, so that the
/// sweep curve and the comparison use one set of definitions.
SingleLevelSolution as_single_level(const Case& input, const PeriodicResult& result);

}  // namespace pericontact
