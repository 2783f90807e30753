#include "pericontact/numerics/roots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace pericontact {

Root brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                double x_tolerance, int max_evaluations) {
  Root root;
  if (fa == 0.0) return Root{a, 0.0, 0, true};
  if (fb == 0.0) return Root{b, 0.0, 0, true};
  if (!(fa * fb < 0.0))
    throw std::invalid_argument("brent_root: f(a) and f(b) must differ in sign");
  // b is the best estimate, a the previous one, c the end of the bracket opposite b.
  double c = a, fc = fa;
  double d = b - a, e = d;
  const double eps = std::numeric_limits<double>::epsilon();
  for (;;) {
    if (fb * fc > 0.0) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * eps * std::fabs(b) + 0.5 * x_tolerance;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.0) {
      root.x = b;
      root.fx = fb;
      root.converged = true;
      return root;
    }
    if (root.evaluations >= max_evaluations) break;
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      // interpolation: the secant where two points are known, inverse quadratic otherwise
      const double s = fb / fa;
      double p = 0.0, q = 0.0;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      // accepted only well inside the bracket and shrinking faster than bisection would
      if (2.0 * p < std::min(3.0 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    ++root.evaluations;
    if (std::isnan(fb)) {
      root.x = a;
      root.fx = fa;
      return root;
    }
  }
  root.x = b;
  root.fx = fb;
  return root;
}

}  // namespace pericontact
