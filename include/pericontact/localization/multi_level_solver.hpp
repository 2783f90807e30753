#pragma once
/// The localization method for indenters at several heights (section 3 of the seed): every site
/// of the lattice's basis is a level with its own indenter and apex height. The central spot of
/// each level interacts exactly with the spots of all levels in the first `rings` distance
/// shells of the combined arrangement. Beyond them (LocalizationOptions::far_field) either the
/// nominal pressure acts outside a circle A_m whose nominal load equals the load of the spots
/// inside it (the equilibrium (3.3); the seed's far field), or — the default here — every spot
/// out to far_radius is its level's point load at its lattice site, and the nominal pressure
/// acts beyond that (again from the equilibrium). The radii follow from the load and from the
/// height differences (3.2), with the displacement under a spot's own pressure taken with
/// Boussinesq's 1 / r kernel. The derivation is in docs/theory.md, "Several levels".
#include <limits>
#include <memory>
#include <vector>

#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/localization/spot_pressure.hpp"

namespace pericontact {

/// The contact of one level.
struct LevelSolution {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool in_contact = false;
  double contact_radius = 0.0;           ///< a_m; 0 out of contact  [length]
  double load_per_indenter = 0.0;        ///< P_m  [force]
  double max_pressure = kNaN;            ///< [pressure]; NaN where unbounded or out of contact
  double max_pressure_radius = kNaN;     ///< about the level's indenter centre  [length]
  double max_pressure_angle = kNaN;      ///< [rad]
  double centre_pressure = kNaN;         ///< at r -> 0, averaged over the direction  [pressure]
  double centre_pressure_spread = kNaN;  ///< (max - min) / mean over the direction  [-]
  /// The distance from the indenter's apex to the deformed surface (0 in contact)  [length].
  double gap = 0.0;
  double outer_radius = 0.0;  ///< A_m  [length]
  int neighbours = 0;         ///< spots of all levels treated exactly
  SpotPressure pressure;      ///< the spot's pressure (empty out of contact)
};

/// Solution of the multi-level problem at one load.
struct MultiLevelSolution {
  std::vector<LevelSolution> levels;   ///< one per site of the basis, in its order
  int reference_level = 0;             ///< the highest level (it touches first)
  double nominal_pressure = 0.0;       ///< p-bar = sum_m N P_m  [pressure]
  double load_per_cell = 0.0;          ///< sum_m P_m: one indenter of every level  [force]
  double contact_area_fraction = 0.0;  ///< N sum_m pi a_m^2  [-]
  LocalizationReport report;
};

/// Solver of eqs. (3.1)–(3.3) for smooth indenters at several levels.
class MultiLevelSolver {
 public:
  /// Throws InputError for a problem it does not take (a height map, a flat punch in a level)
  /// or options outside their ranges.
  explicit MultiLevelSolver(Problem problem, LocalizationOptions options = {});
  /// Solves at the load: nominal_pressure, or load_per_indenter (the mean over the levels; a
  /// load per cell is converted to either by to_load). `guess` (a previous solution, e.g. of a
  /// sweep) starts the search. Throws InputError for another kind of load, ModelLimitError where
  /// spots would touch.
  MultiLevelSolution solve(const LoadSpec& load, const MultiLevelSolution* guess = nullptr) const;
  /// The nominal pressure at which level `level` first touches: where the gap at its apex,
  /// under the levels that touch before it, closes (to 1e-7 relative). 0 for the highest
  /// levels; NaN where the model's limit comes first.
  double entry_nominal_pressure(int level) const;
  /// entry_nominal_pressure of every level.
  std::vector<double> entry_nominal_pressures() const;
  const Problem& problem() const { return problem_; }
  const LocalizationOptions& options() const { return options_; }

  struct Arrangement;

 private:
  MultiLevelSolution solve_pbar(double pbar, const MultiLevelSolution* guess, int excluded) const;
  Problem problem_;
  LocalizationOptions options_;
  std::shared_ptr<const Arrangement> arrangement_;
};

}  // namespace pericontact
