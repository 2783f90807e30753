#pragma once
/// Gauss–Legendre quadrature rules.
#include <vector>

namespace pericontact {

/// n-point Gauss–Legendre rule on [lower, upper]: exact for polynomials of degree 2n-1.
struct GaussLegendre {
  std::vector<double> nodes;
  std::vector<double> weights;
  GaussLegendre(int n, double lower = -1.0, double upper = 1.0);
};

}  // namespace pericontact
