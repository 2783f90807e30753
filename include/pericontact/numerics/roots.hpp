#pragma once
/// Roots of a function of one variable on a bracket.
#include <functional>

namespace pericontact {

struct Root {
  double x = 0.0;          ///< the root's estimate
  double fx = 0.0;         ///< f there
  int evaluations = 0;     ///< of f, by the search (the bracket's ends not counted)
  bool converged = false;  ///< the bracket shrank below the tolerance (or f(x) = 0)
};

/// Brent's method (inverse quadratic interpolation or the secant where it shrinks the bracket
/// fast enough, bisection otherwise: superlinear at a simple root, never much slower than
/// bisection's count of steps squared) for a root of `f` in [a, b], where fa =
/// f(a) and fb = f(b) differ in sign. Stops when the bracket is shorter than `x_tolerance`
/// (plus a few units of round-off of x), at an exact zero, or after `max_evaluations`. A NaN
/// from f ends the search (converged false, x the last point where f was finite).
Root brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                double x_tolerance, int max_evaluations = 100);

}  // namespace pericontact
