#pragma once
/// The independent-asperity model of a multi-level array (the "simple theory" of
/// Greenwood–Williamson type): every indenter is an isolated indenter, all share one rigid
/// approach, and the levels below the highest carry load once the approach exceeds their depth.
/// No interaction between the spots: the reference the periodic solution is measured against.
#include <limits>
#include <vector>

#include "pericontact/geometry/indenter.hpp"
#include "pericontact/geometry/problem.hpp"

namespace pericontact {

/// One level (site of the basis) of the independent-asperity model.
struct IndependentLevel {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool in_contact = false;
  double contact_radius = 0.0;     ///< [length]; 0 out of contact
  double load_per_indenter = 0.0;  ///< [force]
  double max_pressure = kNaN;      ///< [pressure]; NaN where unbounded or out of contact
  double mean_pressure = kNaN;     ///< P / (pi a^2)  [pressure]
  double penetration = 0.0;        ///< the approach less the level's depth, h - (h_max - delta)
  /// The nominal pressure at which the level first touches in this model (0 for the highest
  /// levels)  [pressure].
  double entry_nominal_pressure = 0.0;
};

/// The model at one nominal pressure.
struct IndependentAsperities {
  double approach = 0.0;                 ///< the rigid approach of the highest level  [length]
  std::vector<IndependentLevel> levels;  ///< one per site of the basis
};

/// The independent-asperity model of a lattice of indenters at the nominal pressure `pbar` (> 0).
/// Throws InputError for a height map, ModelLimitError where profile tables end before the
/// levels carry pbar.
IndependentAsperities independent_asperities(const Problem& problem, double pbar);

/// The nominal pressure at which site `site` first touches in the model (0 for the highest),
/// in closed form: N sum_j P_j(d_site - d_j).
double independent_entry_pressure(const Problem& problem, std::size_t site);

/// The isolated indenter's load (per unit E*) at the approach `delta` (0 for delta <= 0), and its
/// contact radius through `radius`. The flat punch: P = 2 E* a delta.
double isolated_load_at_approach(const Indenter& indenter, double delta, double& radius);

}  // namespace pericontact
