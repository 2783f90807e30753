#include "pericontact/geometry/material.hpp"

#include <cmath>

#include "pericontact/error.hpp"
#include "pericontact/geometry/friction.hpp"

namespace pericontact {

namespace {
void check_poisson(const char* key, double nu) {
  if (!(nu > -1.0 && nu <= 0.5)) throw InputError(key, format_value(nu), "must be in (-1, 0.5]");
}

void check_modulus(const char* key, double modulus) {
  if (!(modulus >= kMinModulus && modulus <= kMaxModulus))
    throw InputError(key, format_value(modulus),
                     "must lie in [" + format_value(kMinModulus) + ", " +
                         format_value(kMaxModulus) +
                         "] (beyond it the pressures and stresses under- or overflow; choose "
                         "the unit of pressure so that it is of order one)");
}
}  // namespace

Material Material::from_young(double indenter_E, double indenter_nu, double halfspace_E,
                              double halfspace_nu) {
  if (!(indenter_E > 0.0))
    throw InputError("material.indenter_E", format_value(indenter_E), "must be > 0 (inf = rigid)");
  if (!(halfspace_E > 0.0) || std::isinf(halfspace_E))
    throw InputError("material.halfspace_E", format_value(halfspace_E), "must be finite and > 0");
  check_poisson("material.indenter_nu", indenter_nu);
  check_poisson("material.halfspace_nu", halfspace_nu);
  if (!std::isinf(indenter_E)) check_modulus("material.indenter_E", indenter_E);
  check_modulus("material.halfspace_E", halfspace_E);
  // E* = ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)^-1; a rigid indenter (E1 = inf) drops its term.
  const double compliance =
      (std::isinf(indenter_E) ? 0.0 : (1.0 - indenter_nu * indenter_nu) / indenter_E) +
      (1.0 - halfspace_nu * halfspace_nu) / halfspace_E;
  const double contact_modulus = 1.0 / compliance;
  if (!(contact_modulus >= kMinModulus && contact_modulus <= kMaxModulus))
    throw InputError("material.halfspace_E", format_value(halfspace_E),
                     "the contact modulus E* it gives with the other moduli and Poisson ratios, " +
                         format_value(contact_modulus) + ", must lie in [" +
                         format_value(kMinModulus) + ", " + format_value(kMaxModulus) + "]");
  Material out;
  out.contact_modulus = contact_modulus;
  out.halfspace_nu = halfspace_nu;
  out.dundurs_beta = pericontact::dundurs_beta(indenter_E, indenter_nu, halfspace_E, halfspace_nu);
  out.halfspace_E = halfspace_E;
  out.indenter_compliance =
      std::isinf(indenter_E) ? 0.0 : (1.0 - indenter_nu * indenter_nu) / indenter_E;
  return out;
}

Material Material::from_contact_modulus(double contact_modulus, double halfspace_nu) {
  if (!(contact_modulus > 0.0) || std::isinf(contact_modulus))
    throw InputError("material.contact_modulus", format_value(contact_modulus),
                     "must be finite and > 0");
  check_modulus("material.contact_modulus", contact_modulus);
  check_poisson("material.halfspace_nu", halfspace_nu);
  Material out;
  out.contact_modulus = contact_modulus;
  out.halfspace_nu = halfspace_nu;
  return out;
}

}  // namespace pericontact
