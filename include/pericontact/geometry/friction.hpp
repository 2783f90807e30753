#pragma once
/// Coulomb friction in full sliding: the indenters slide over the half-space along a fixed
/// direction of the lattice plane, and every contact spot carries, besides its pressure p, the
/// tangential traction mu p along that direction (on the half-space's surface).
#include <cmath>

namespace pericontact {

struct Friction {
  double coefficient = 0.0;  ///< mu, 0 ... 1
  double direction = 0.0;    ///< the sliding direction's angle from the x axis  [rad]
  bool active() const { return coefficient > 0.0; }
  double cx() const { return std::cos(direction); }
  double cy() const { return std::sin(direction); }
  /// Throws InputError (friction.coefficient, friction.direction) outside 0 <= mu <= 1 and a
  /// finite direction.
  void validate() const;
};

/// Dundurs' second parameter of two elastic bodies, beta = ((1 - 2 nu2)/G2 - (1 - 2 nu1)/G1) /
/// (2 ((1 - nu1)/G1 + (1 - nu2)/G2)), G = E / (2 (1 + nu)); body 1 the indenter (E1 = infinity:
/// rigid, beta = (1 - 2 nu2) / (2 (1 - nu2)), 0.286 for nu2 = 0.3), body 2 the half-space.
/// beta = 0 for elastically similar bodies: the tangential traction then leaves the normal
/// displacement, and so the pressure, unchanged (Johnson, Contact Mechanics, 5.1).
double dundurs_beta(double indenter_E, double indenter_nu, double halfspace_E, double halfspace_nu);

}  // namespace pericontact
