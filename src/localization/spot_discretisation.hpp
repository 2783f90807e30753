#pragma once
/// The discretisation of one contact spot shared by the single- and multi-level localization
/// solvers (internal): node counts from the gap to the neighbours, the angular nodes with their
/// orbits under the spot's symmetry group, and the extremes of a solved spot pressure.
#include <vector>

#include "pericontact/geometry/lattice.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "spot_pressure_state.hpp"

namespace pericontact::detail {

/// Node counts of a spot.
struct Resolution {
  int radial = 0;
  int angular = 0;
  double clustering = 0.0;  ///< c in [0, 1): angular node clustering toward the neighbours
  bool operator==(const Resolution&) const = default;
};

/// Default node counts from a / d, half the spot diameter over the distance to the nearest
/// neighbour spot (the gap is 1 - 2 a / d); the options' own counts where they give them.
Resolution choose_resolution(const LocalizationOptions& options, double a_over_d);

/// The angular nodes of a spot: theta_m with trapezoid weights, and the orbit of each under
/// the spot's symmetry group (one unknown per orbit and radius).
struct AngularNodes {
  std::vector<double> theta, weight;
  std::vector<int> orbit;           ///< orbit of node m
  std::vector<int> representative;  ///< a node of each orbit
  int symmetry_order = 1;           ///< group elements used
};

/// `count` nodes (rounded up to a multiple of the group's rotation order when `use_symmetry`),
/// the first on a reflection axis where the group has one, clustered with density 1 / (1 - c)
/// toward the `nearest` neighbours (c = `clustering`; equally spaced neighbours only).
AngularNodes angular_nodes(const std::vector<LatticeSymmetry>& group, int count, bool use_symmetry,
                           double clustering, const std::vector<Vec2>& nearest);

/// The peak pressure of a bounded spot pressure (the best node, refined along its angle) and
/// the centre pressure's mean and spread over the direction of approach.
struct SpotExtremes {
  double max_pressure = 0.0;
  double max_pressure_radius = 0.0;
  double max_pressure_angle = 0.0;
  double centre_pressure = 0.0;
  double centre_pressure_spread = 0.0;
};
SpotExtremes spot_extremes(const SpotPressure::State& state, int radial_nodes);

}  // namespace pericontact::detail
