#pragma once
/// Elastic materials of the indenters and the half-space.

#include <optional>

#include "pericontact/geometry/coating.hpp"

namespace pericontact {

/// The moduli accepted (in any unit of pressure): beyond them pressures, their squares in the
/// stresses and the displacements they give under- or overflow.
inline constexpr double kMinModulus = 1e-100;
inline constexpr double kMaxModulus = 1e100;

/// The two elastic bodies. Only the contact modulus E* enters the contact problem;
/// the half-space's own Poisson ratio is kept for the subsurface stresses.
struct Material {
  double contact_modulus = 1.0;  ///< E* = ((1-nu1^2)/E1 + (1-nu2^2)/E2)^-1  [pressure]
  double halfspace_nu = 0.3;  ///< nu2, the half-space's Poisson ratio  [-]; used for stresses only
  /// Dundurs' beta of the pair (geometry/friction.hpp), where the bodies' moduli are given
  /// (from_young); unknown from the contact modulus alone.
  std::optional<double> dundurs_beta;
  /// The half-space's Young's modulus E2, where given (from_young)  [pressure].
  std::optional<double> halfspace_E;
  /// The indenters' own compliance (1 - nu1^2) / E1, 0 for rigid ones, where given
  /// (from_young)  [1 / pressure].
  std::optional<double> indenter_compliance;
  /// Elastic layers bonded on the half-space (geometry/coating.hpp; empty: none). With a
  /// coating, contact_modulus stays that of the indenters and the bare half-space.
  Coating coating;

  /// E* from the Young moduli and Poisson ratios of indenter (1) and half-space (2).
  /// A rigid indenter is indenter_E = infinity. Throws InputError for E <= 0 or nu outside (-1,
  /// 0.5], and for moduli (and E*) outside [kMinModulus, kMaxModulus].
  static Material from_young(double indenter_E, double indenter_nu, double halfspace_E,
                             double halfspace_nu);
  /// Material given directly by its contact modulus. Throws InputError for E* outside
  /// [kMinModulus, kMaxModulus].
  static Material from_contact_modulus(double contact_modulus, double halfspace_nu = 0.3);
};

}  // namespace pericontact
