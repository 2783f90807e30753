#include "pericontact/numerics/quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pericontact {

namespace {
// P_n(x) and P_n'(x) by the three-term recurrence k P_k = (2k-1) x P_{k-1} - (k-1) P_{k-2}.
void legendre(int n, double x, double& value, double& derivative) {
  double p0 = 1.0;
  double p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  value = p1;
  derivative = n * (x * p1 - p0) / (x * x - 1.0);
}
}  // namespace

// Nodes are the roots of P_n, found by Newton's method from cos(pi (i + 3/4) / (n + 1/2));
// weights 2 / ((1 - x^2) P_n'(x)^2).
GaussLegendre::GaussLegendre(int n, double lower, double upper) {
  if (n < 1) throw std::invalid_argument("GaussLegendre: n must be >= 1");
  nodes.resize(n);
  weights.resize(n);
  const double half = 0.5 * (upper - lower);
  const double mid = 0.5 * (upper + lower);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = n == 1 ? 0.0 : std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double value = 0.0, derivative = 1.0;
    for (int iteration = 0; iteration < 100 && n > 1; ++iteration) {
      legendre(n, x, value, derivative);
      const double step = value / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    legendre(n, x, value, derivative);
    const double w = n == 1 ? 2.0 : 2.0 / ((1.0 - x * x) * derivative * derivative);
    nodes[i] = mid - half * x;
    nodes[n - 1 - i] = mid + half * x;
    weights[i] = weights[n - 1 - i] = half * w;
  }
}

}  // namespace pericontact
