#pragma once
/// The localization method (sections 1–2 of the seed): the pressure on one contact spot from its
/// exact interaction with the spots of the nearest `rings` neighbour shells, the rest of the
/// array replaced by the nominal pressure outside a circle of radius A_n.
#include <memory>
#include <string>
#include <vector>

#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/spot_pressure.hpp"

namespace pericontact {

/// What stands for the spots beyond the exact rings.
enum class FarField {
  automatic,  ///< nominal for one level (the seed's, validated), lattice for several
  nominal,    ///< the seed's: the nominal pressure outside a circle A (eq. (2.1), (3.1))
  /// every spot as a point load (its level's load) at its lattice site out to
  /// `far_radius`, the nominal pressure beyond (its circle again from the equilibrium)
  lattice
};
/// "auto", "nominal", "lattice".
std::string to_string(FarField far_field);

/// Discretisation and iteration controls of the localization solver.
struct LocalizationOptions {
  int rings = 1;          ///< n, neighbour shells treated exactly, 0 ... 100 (0 = nominal
                          ///< pressure only)
  int radial_nodes = 0;   ///< Gauss–Legendre nodes in r on [0, a], 2 ... 1000; 0 = chosen from
                          ///< a / d
  int angular_nodes = 0;  ///< trapezoid nodes in theta on [0, 2 pi), 4 ... 10000; 0 = chosen
                          ///< from a / d. Rounded up to a multiple of the lattice's rotation order.
  double angular_clustering = -1.0;  ///< c in [0, 1): node density 1/(1-c) toward the nearest
                                     ///< neighbours; negative = chosen from a / d
  bool use_symmetry = true;          ///< solve for one node per orbit of the lattice's point group
  double load_tolerance = 1e-10;     ///< relative tolerance on P when the load is prescribed,
                                     ///< in (0, 1)
  int max_iterations = 60;           ///< root-finding iterations on the contact radius, 1 ... 10000
  FarField far_field = FarField::automatic;
  /// The point loads of the lattice far field reach this many nearest-neighbour distances,
  /// 2 ... 200.
  double far_radius = 16.0;
  /// Throws InputError naming the field (e.g. "rings") where a value is outside its range.
  void validate() const;
};

/// What the solver did.
struct LocalizationReport {
  int rings = 0;
  int radial_nodes = 0;
  int angular_nodes = 0;
  int unknowns = 0;           ///< size of the linear system after the symmetry reduction
  int symmetry_order = 1;     ///< number of point-group elements used
  int neighbours = 0;         ///< spots treated exactly (sum of the shell counts m_i)
  double outer_radius = 0.0;  ///< A_n, inside which the spots are exact  [length]
  int iterations = 0;         ///< linear solves (one per trial contact radius)
  double seconds = 0.0;
  /// Whether the load was met to load_tolerance within max_iterations linear solves (a
  /// prescribed contact radius always is); the solution is the last iterate where not.
  bool converged = true;
};

/// Solution of the single-level periodic problem.
struct SingleLevelSolution {
  double contact_radius = 0.0;       ///< a  [length]
  double load_per_indenter = 0.0;    ///< P  [force]
  double nominal_pressure = 0.0;     ///< p-bar = N P  [pressure]
  double max_pressure = 0.0;         ///< [pressure]; NaN where unbounded (cone, flat punch)
  double max_pressure_radius = 0.0;  ///< where p is largest  [length]
  double max_pressure_angle = 0.0;   ///< [rad]
  double centre_pressure = 0.0;      ///< p at r -> 0, averaged over the direction  [pressure];
                                     ///< NaN where unbounded
  /// (max - min) / mean of p at r -> 0 over the direction of approach. The edge condition of
  /// eq. (1.6) makes the model's pressure at the centre depend on the direction; the exact
  /// solution has one value, so this spread is a measure of the model's own error.
  double centre_pressure_spread = 0.0;
  double mean_pressure = 0.0;          ///< P / (pi a^2)  [pressure]
  double contact_area_fraction = 0.0;  ///< N pi a^2  [-]
  IsolatedReference isolated;
  LocalizationReport report;
  SpotPressure pressure;
};

/// Solver of eq. (2.1) for smooth indenters, and of its flat-punch counterpart.
class LocalizationSolver {
 public:
  /// Throws InputError for a problem the method does not take (a height map, a basis of several
  /// sites) or options outside their ranges.
  explicit LocalizationSolver(Problem problem, LocalizationOptions options = {});
  /// Solves for the given load. `radius_guess` (> 0) starts the root search, e.g. from the
  /// previous point of a sweep. Throws InputError for a load that is not allowed for the shape,
  /// ModelLimitError where the spots would touch.
  SingleLevelSolution solve(const LoadSpec& load, double radius_guess = 0.0) const;
  /// Half the nearest-neighbour distance, where the spots touch.
  double touching_radius() const;
  /// The largest contact radius the solver accepts: just under the touching radius (a gap of
  /// 1e-3 of the spot diameter between neighbours).
  double largest_radius() const;
  const Problem& problem() const { return problem_; }
  const LocalizationOptions& options() const { return options_; }

 private:
  Problem problem_;
  LocalizationOptions options_;
};

}  // namespace pericontact
