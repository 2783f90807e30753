#include "pericontact/geometry/periodic_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pericontact {

std::vector<double> topography(const HeightMap& map) {
  std::vector<double> out(map.height.size());
  for (std::size_t k = 0; k < map.height.size(); ++k)
    out[k] =
        map.reachable(map.height[k]) ? -map.height[k] : std::numeric_limits<double>::quiet_NaN();
  return out;
}

double periodic_coordinate(double x, double period) {
  const double r = std::fmod(x, period);
  const double wrapped = r < 0.0 ? r + period : r;
  return wrapped >= period ? 0.0 : wrapped;  // -1e-17 + period rounds to the period itself
}

double periodic_offset(double d, double period) { return d - period * std::round(d / period); }

double interpolate_periodic(const PeriodicGrid& g, const std::vector<double>& f, double x,
                            double y) {
  const double u = x / g.dx() - 0.5, v = y / g.dy() - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const double wu = u - fu, wv = v - fv;
  const auto at = [&](long i, long j) {
    i = ((i % g.nx) + g.nx) % g.nx;
    j = ((j % g.ny) + g.ny) % g.ny;
    return f[static_cast<std::size_t>(i) * g.ny + static_cast<std::size_t>(j)];
  };
  const long i = static_cast<long>(fu), j = static_cast<long>(fv);
  return (1 - wu) * (1 - wv) * at(i, j) + wu * (1 - wv) * at(i + 1, j) +
         (1 - wu) * wv * at(i, j + 1) + wu * wv * at(i + 1, j + 1);
}

int smooth_size(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int k = m;
    for (const int f : {2, 3, 5, 7}) {
      while (k % f == 0) k /= f;
    }
    if (k == 1) return m;
  }
}

}  // namespace pericontact
