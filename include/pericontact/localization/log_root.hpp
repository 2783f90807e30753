#pragma once
/// A root in ln p of a function whose sign changes once: the entry-load searches of both methods.
#include <cmath>
#include <limits>

namespace pericontact {

/// Settings of log_root.
struct LogRootOptions {
  double growth = 1.5;         ///< factor by which p moves while the bracket is grown (> 1)
  int growth_steps = 60;       ///< at most this many
  double x_tolerance = 1e-8;   ///< stop where the bracket in ln p is this narrow
  double g_tolerance = 1e-12;  ///< or where |g| is this small
  int max_iterations = 100;
};

/// The root of g(p), p > 0, from p0: the bracket is grown by `growth` in the direction the sign
/// of g(p0) asks for (g > 0 at p0: upward), then narrowed by regula falsi in ln p with the
/// Illinois modification. NaN where no sign change is found. Exceptions of g pass through.
template <class G>
double log_root(G&& g, double p0, const LogRootOptions& o = {}) {
  double g0 = g(p0);
  const double factor = g0 > 0.0 ? o.growth : 1.0 / o.growth;
  double p1 = p0 * factor, g1 = g(p1);
  for (int i = 0; i < o.growth_steps && (g0 > 0.0) == (g1 > 0.0); ++i) {
    p0 = p1, g0 = g1;
    p1 *= factor;
    g1 = g(p1);
  }
  if ((g0 > 0.0) == (g1 > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  double x0 = std::log(p0), x1 = std::log(p1);
  int side = 0;
  for (int i = 0; i < o.max_iterations && std::abs(x1 - x0) > o.x_tolerance; ++i) {
    const double x = x1 - g1 * (x1 - x0) / (g1 - g0);
    const double gx = g(std::exp(x));
    if (std::abs(gx) < o.g_tolerance) return std::exp(x);
    if ((gx > 0.0) == (g1 > 0.0)) {
      x1 = x, g1 = gx;
      if (side == 1) g0 *= 0.5;
      side = 1;
    } else {
      x0 = x1, g0 = g1;
      x1 = x, g1 = gx;
      side = -1;
    }
  }
  return std::exp(x1 - g1 * (x1 - x0) / (g1 - g0));
}

}  // namespace pericontact
