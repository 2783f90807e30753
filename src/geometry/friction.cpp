#include "pericontact/geometry/friction.hpp"

#include <cmath>

#include "pericontact/error.hpp"

namespace pericontact {

void Friction::validate() const {
  if (!(coefficient >= 0.0 && coefficient <= 1.0))
    throw InputError("friction.coefficient", format_value(coefficient),
                     "the Coulomb coefficient mu, 0 ... 1");
  if (!std::isfinite(direction))
    throw InputError("friction.direction", format_value(direction),
                     "a finite angle in degrees from the x axis");
}

double dundurs_beta(double indenter_E, double indenter_nu, double halfspace_E,
                    double halfspace_nu) {
  // compliances 1/G of each body; a rigid indenter has none
  const double c1 = std::isinf(indenter_E) ? 0.0 : 2.0 * (1.0 + indenter_nu) / indenter_E;
  const double c2 = 2.0 * (1.0 + halfspace_nu) / halfspace_E;
  return ((1.0 - 2.0 * halfspace_nu) * c2 - (1.0 - 2.0 * indenter_nu) * c1) /
         (2.0 * ((1.0 - indenter_nu) * c1 + (1.0 - halfspace_nu) * c2));
}

}  // namespace pericontact
