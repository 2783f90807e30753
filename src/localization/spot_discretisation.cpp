#include "spot_discretisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace pericontact::detail {

namespace {
constexpr double pi = std::numbers::pi;

// Default node counts from the gap between neighbouring spots, g = 1 - 2a/d. The kernel of a
// neighbour is peaked toward it over an angle of order sqrt(g), so the angular node count grows
// as 1/sqrt(g) and, for dense arrays, the nodes are clustered toward the neighbours. The rule
// keeps the relative error of a below about 1e-6 (docs/validation.md, self-convergence).
Resolution default_resolution(double a_over_d) {
  const double gap = std::max(1.0 - 2.0 * a_over_d, 1e-4);
  Resolution res;
  res.radial = gap > 0.05 ? 8 : 12;
  const double nodes_per_root_gap = gap > 0.05 ? 11.0 : 14.0;
  res.angular =
      std::max(24, 12 * static_cast<int>(std::ceil(nodes_per_root_gap / std::sqrt(gap) / 12.0)));
  if (gap > 0.4) res.angular = 24;
  res.clustering = gap < 0.05 ? 0.7 : 0.0;
  return res;
}
}  // namespace

Resolution choose_resolution(const LocalizationOptions& options, double a_over_d) {
  Resolution res = default_resolution(a_over_d);
  if (options.radial_nodes > 0) res.radial = options.radial_nodes;
  if (options.angular_nodes > 0) res.angular = options.angular_nodes;
  if (options.angular_clustering >= 0.0) res.clustering = options.angular_clustering;
  return res;
}

AngularNodes angular_nodes(const std::vector<LatticeSymmetry>& group, int count, bool use_symmetry,
                           double clustering, const std::vector<Vec2>& nearest) {
  AngularNodes out;
  // A multiple of the rotation order, starting on a reflection axis if any.
  const int order = static_cast<int>(std::count_if(
      group.begin(), group.end(), [](const LatticeSymmetry& g) { return g.sign > 0; }));
  int nt = std::max(count, 4);
  if (use_symmetry) nt = (nt + order - 1) / order * order;
  double theta0 = 0.0;
  for (const auto& g : group)
    if (g.sign < 0) {
      theta0 = 0.5 * g.shift;
      break;
    }
  // theta(phi) = phi - (c/s) sin(s (phi - theta_n)) clusters the nodes toward the s nearest
  // neighbours at theta_n + 2 pi k / s (density 1/(1-c) there). It commutes with the group,
  // which maps the nearest neighbours onto themselves, so the node set keeps its symmetry.
  const double theta_n = nearest.empty() ? 0.0 : std::atan2(nearest.front()[1], nearest.front()[0]);
  const int s = std::max(1, static_cast<int>(nearest.size()));
  const double c = clustering;
  std::vector<double> phi(nt);
  out.theta.resize(nt);
  out.weight.resize(nt);
  for (int m = 0; m < nt; ++m) {
    phi[m] = theta0 + 2.0 * pi * m / nt;
    out.theta[m] = phi[m] - c / s * std::sin(s * (phi[m] - theta_n));
    out.weight[m] = 2.0 * pi / nt * (1.0 - c * std::cos(s * (phi[m] - theta_n)));
  }

  // Orbit of each angular node under the group (acting on phi, as on theta).
  out.orbit.assign(nt, -1);
  for (int m = 0; m < nt; ++m) {
    if (out.orbit[m] >= 0) continue;
    const int id = static_cast<int>(out.representative.size());
    out.representative.push_back(m);
    out.orbit[m] = id;
    if (!use_symmetry) continue;
    for (const auto& g : group) {
      const double image = g.sign * phi[m] + g.shift;
      const double index = (image - theta0) * nt / (2.0 * pi);
      int k = static_cast<int>(std::lround(index));
      if (std::abs(index - k) > 1e-6) continue;  // not a node (cannot happen for a valid group)
      k = ((k % nt) + nt) % nt;
      out.orbit[k] = id;
    }
  }
  out.symmetry_order = use_symmetry ? static_cast<int>(group.size()) : 1;
  return out;
}

SpotExtremes spot_extremes(const SpotPressure::State& state, int radial_nodes) {
  // Peak pressure: the best of the centre and all nodes, refined by golden-section search in r
  // along the best node's angle.
  SpotExtremes out;
  const double a = state.a;
  double best_r = 0.0, best_theta = 0.0, best = state.evaluate(0.0, 0.0);
  for (std::size_t l = 0; l < state.r.size(); ++l)
    if (state.p[l] > best) best = state.p[l], best_r = state.r[l], best_theta = state.theta[l];
  if (best_r > 0.0) {
    const double step = a / radial_nodes;
    double lo = std::max(0.0, best_r - step), hi = std::min(a, best_r + step);
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = state.evaluate(x1, best_theta), f2 = state.evaluate(x2, best_theta);
    for (int it = 0; it < 30; ++it) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - golden * (hi - lo), f1 = state.evaluate(x1, best_theta);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + golden * (hi - lo), f2 = state.evaluate(x2, best_theta);
      }
    }
    const double r_opt = 0.5 * (lo + hi);
    const double v = state.evaluate(r_opt, best_theta);
    if (v > best) best = v, best_r = r_opt;
  }
  out.max_pressure = best;
  out.max_pressure_radius = best_r;
  out.max_pressure_angle = best_theta;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, mean = 0.0;
  const int directions = 24;  // every 15 degrees: holds the extremes of D6, D4 and D3 groups
  for (int k = 0; k < directions; ++k) {
    const double value = state.evaluate(0.0, 2.0 * pi * k / directions);
    lowest = std::min(lowest, value);
    highest = std::max(highest, value);
    mean += value / directions;
  }
  out.centre_pressure = mean;
  out.centre_pressure_spread = (highest - lowest) / mean;
  return out;
}

}  // namespace pericontact::detail
