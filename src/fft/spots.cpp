#include "pericontact/fft/spots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Brings a neighbour's index back into [0, size), counting the cells crossed in `offset`.
void wrap(int& index, int size, int& offset) {
  if (index < 0) {
    index += size;
    --offset;
  } else if (index >= size) {
    index -= size;
    ++offset;
  }
}

}  // namespace

double edge_offset(double p_inside, double gap_outside, double contact_modulus, double spacing) {
  // (spacing - s)^(3/2) / s^(1/2) falls monotonically from +inf to 0: bisection.
  const double ratio = 3.0 * contact_modulus * gap_outside / (4.0 * p_inside);
  double lo = 0.0, hi = spacing;
  for (int k = 0; k < 60; ++k) {
    const double s = 0.5 * (lo + hi);
    (std::pow(spacing - s, 1.5) / std::sqrt(s) > ratio ? lo : hi) = s;
  }
  return 0.5 * (lo + hi);
}

std::vector<Spot> find_spots(const FftSolution& solution, double contact_modulus,
                             bool subpixel_wanted, const std::vector<std::int32_t>* owner) {
  if (owner != nullptr && owner->size() != solution.pressure.size())
    throw std::invalid_argument("find_spots: the owners do not match the grid");
  bool subpixel = subpixel_wanted;
  const PeriodicGrid& grid = solution.grid;
  const int nx = grid.nx, ny = grid.ny;
  const double dx = grid.dx(), dy = grid.dy();
  const std::vector<double>& p = solution.pressure;
  const std::vector<double>& g = solution.gap;
  const auto index = [ny](int i, int j) { return static_cast<std::size_t>(i) * ny + j; };

  const int di[4] = {1, -1, 0, 0};
  const int dj[4] = {0, 0, 1, -1};
  const auto pressure = [&](int i, int j) { return p[index((i + nx) % nx, (j + ny) % ny)]; };
  // Calls visit(d, q, cosine, oriented) for each face of pixel (i, j) toward an open pixel q
  // (direction d): cosine between the face's grid line and the edge's outward normal, the
  // direction in which p^2, linear in the distance from the edge, falls (central
  // differences); `oriented` is false where p^2 has no gradient there (cosine 1 then).
  const auto for_each_open_face = [&](int i, int j, const auto& visit) {
    double gx = 0.0, gy = 0.0;
    bool gradient = false;
    for (int d = 0; d < 4; ++d) {
      const std::size_t q = index((i + di[d] + nx) % nx, (j + dj[d] + ny) % ny);
      if (p[q] > 0.0) continue;
      if (!gradient) {
        const auto sq = [](double v) { return v * v; };
        gx = (sq(pressure(i + 1, j)) - sq(pressure(i - 1, j))) / (2.0 * dx);
        gy = (sq(pressure(i, j + 1)) - sq(pressure(i, j - 1))) / (2.0 * dy);
        gradient = true;
      }
      const double norm = std::hypot(gx, gy);
      visit(d, q, norm > 0.0 ? -(di[d] * gx + dj[d] * gy) / norm : 1.0, norm > 0.0);
    }
  };
  // The area inside the spot's sub-pixel edge: the pixels' area with each boundary face moved
  // from the pixel's edge to where the local edge law puts the contact edge along that grid
  // line. Rows alone give the area as the sum of their chords, and so do columns, each well
  // where the edge crosses them steeply: each face's correction is weighted by the square of
  // the normal's component along its line (a straight edge then gets the exact area from
  // both together, a strip along y from its rows alone).
  // Pixel k's part of that area: the pixel with its open faces moved.
  const auto pixel_area = [&](std::size_t k) {
    double along_x = 0.0, along_y = 0.0;
    const int i = static_cast<int>(k / ny), j = static_cast<int>(k % ny);
    for_each_open_face(i, j, [&](int d, std::size_t q, double cosine, bool oriented) {
      const double spacing = di[d] != 0 ? dx : dy;
      // a grid line nearly along the edge says little about it: the edge stays midway
      const double s =
          cosine < 0.3 ? 0.5 * spacing : edge_offset(p[k] * cosine, g[q], contact_modulus, spacing);
      const double weight = oriented ? cosine * cosine : 0.5;
      (di[d] != 0 ? along_x : along_y) += weight * (s - 0.5 * spacing);
    });
    return dx * dy + along_x * dy + along_y * dx;
  };
  const auto subpixel_area = [&](const std::vector<std::size_t>& pixels) {
    double area = 0.0;
    for (const std::size_t k : pixels) area += pixel_area(k);
    return area;
  };
  // The spot's parts on each indenter's surface (owner[k] of every pixel), the spot's area
  // apportioned by the pixels' own areas (sub-pixel where the spot is).
  const auto shares_of = [&](Spot& spot, const std::vector<std::size_t>& pixels, bool edges) {
    std::vector<SpotShare> shares;
    const auto share_of = [&](std::size_t k) {
      const int who = (*owner)[k];
      return static_cast<std::size_t>(
          std::find_if(shares.begin(), shares.end(),
                       [who](const SpotShare& share) { return share.indenter == who; }) -
          shares.begin());
    };
    for (const std::size_t k : pixels) {
      const std::size_t m = share_of(k);
      if (m == shares.size())
        shares.push_back(SpotShare{(*owner)[k], 0, 0.0, 0.0, 0.0, {0.0, 0.0}});
      SpotShare& share = shares[m];
      ++share.pixels;
      share.load += p[k] * dx * dy;
      if (p[k] > share.max_pressure) {
        share.max_pressure = p[k];
        share.max_pressure_at = {grid.x(static_cast<int>(k / ny)),
                                 grid.y(static_cast<int>(k % ny))};
      }
    }
    if (shares.size() == 1) {
      shares.front().area = spot.area;
    } else {
      std::vector<double> raw(shares.size(), 0.0);
      double total = 0.0;
      for (const std::size_t k : pixels) {
        const double part = edges ? std::max(0.0, pixel_area(k)) : dx * dy;
        raw[share_of(k)] += part;
        total += part;
      }
      for (std::size_t m = 0; m < shares.size(); ++m)
        shares[m].area =
            total > 0.0 ? spot.area * raw[m] / total : spot.area * shares[m].pixels / spot.pixels;
    }
    std::sort(shares.begin(), shares.end(),
              [](const SpotShare& a, const SpotShare& b) { return a.indenter < b.indenter; });
    spot.shares = std::move(shares);
  };

  // The area of a spot that is star-shaped about its centroid (cx, cy), (1/2) the integral of
  // r(theta)^2 over the sub-pixel edge points of its boundary faces (on each face's grid line,
  // the edge normal from the fall of p^2), taken in the order of their angle.
  std::vector<std::pair<double, double>> edge_points;  // (angle, distance)
  const auto star_area = [&](const std::vector<std::size_t>& pixels, double cx, double cy,
                             const std::vector<std::int16_t>& wx,
                             const std::vector<std::int16_t>& wy) {
    edge_points.clear();
    for (const std::size_t k : pixels) {
      const int i = static_cast<int>(k / ny), j = static_cast<int>(k % ny);
      const double x = grid.x(i) + wx[k] * grid.lx - cx;
      const double y = grid.y(j) + wy[k] * grid.ly - cy;
      for_each_open_face(i, j, [&](int d, std::size_t q, double cosine, bool) {
        if (cosine < 0.5) return;
        const double spacing = di[d] != 0 ? dx : dy;
        const double s = edge_offset(p[k] * cosine, g[q], contact_modulus, spacing);
        const double ex = x + di[d] * s, ey = y + dj[d] * s;
        edge_points.emplace_back(std::atan2(ey, ex), std::hypot(ex, ey));
      });
    }
    if (edge_points.size() < 8) return kNaN;
    std::sort(edge_points.begin(), edge_points.end());
    double area = 0.0;
    for (std::size_t k = 0; k < edge_points.size(); ++k) {
      const auto& a = edge_points[k];
      const auto& b = edge_points[(k + 1) % edge_points.size()];
      double step = b.first - a.first;
      if (k + 1 == edge_points.size()) step += 2.0 * std::numbers::pi;
      if (step > 0.5 * std::numbers::pi) return kNaN;  // a gap: not star-shaped as seen
      // (1/2) the integral of r^2 over the angle, by the trapezoidal rule: exact on a circle
      // however few the points (a polygon through them would cut its arcs)
      area += 0.25 * (a.second * a.second + b.second * b.second) * step;
    }
    return area;
  };

  std::vector<std::int32_t> label(grid.size(), -1);
  // Unwrapped cell offsets of each pixel relative to its spot's seed, to detect wrap-around and
  // to average positions across the cell edge.
  std::vector<std::int16_t> shift_x(grid.size(), 0), shift_y(grid.size(), 0);
  std::vector<Spot> spots;
  std::vector<std::size_t> queue;
  std::vector<std::size_t> members;

  for (int i0 = 0; i0 < nx; ++i0) {
    for (int j0 = 0; j0 < ny; ++j0) {
      const std::size_t seed = index(i0, j0);
      if (p[seed] <= 0.0 || label[seed] >= 0) continue;
      const auto id = static_cast<std::int32_t>(spots.size());
      Spot spot;
      label[seed] = id;
      queue.assign(1, seed);
      members.clear();
      double sx = 0.0, sy = 0.0;
      while (!queue.empty()) {
        const std::size_t k = queue.back();
        queue.pop_back();
        members.push_back(k);
        const int i = static_cast<int>(k / ny), j = static_cast<int>(k % ny);
        const double x = grid.x(i) + shift_x[k] * grid.lx;
        const double y = grid.y(j) + shift_y[k] * grid.ly;
        sx += x;
        sy += y;
        spot.load += p[k];
        if (p[k] > spot.max_pressure) {
          spot.max_pressure = p[k];
          spot.max_pressure_at = {grid.x(i), grid.y(j)};
        }
        for (int d = 0; d < 4; ++d) {
          int ni = i + di[d], nj = j + dj[d];
          int wx = shift_x[k], wy = shift_y[k];
          wrap(ni, nx, wx);
          wrap(nj, ny, wy);
          const std::size_t q = index(ni, nj);
          if (p[q] <= 0.0) continue;
          if (label[q] < 0) {
            label[q] = id;
            shift_x[q] = static_cast<std::int16_t>(wx);
            shift_y[q] = static_cast<std::int16_t>(wy);
            queue.push_back(q);
          } else if (shift_x[q] != wx || shift_y[q] != wy) {
            spot.wraps = true;  // reached again as another periodic image
          }
        }
      }
      spot.pixels = static_cast<int>(members.size());
      spot.pixel_area = spot.pixels * dx * dy;
      spot.pixel_radius = std::sqrt(spot.pixel_area / std::numbers::pi);
      spot.load *= dx * dy;
      const double cx = sx / spot.pixels, cy = sy / spot.pixels;
      spot.centroid = {periodic_coordinate(cx, grid.lx), periodic_coordinate(cy, grid.ly)};
      spot.subpixel_radius = kNaN;
      // The edge law needs an edge between pixels inside and outside: a spot with no pixel
      // whose four neighbours all touch (one pixel, a line of them) keeps its pixels' area.
      spot.resolved = std::any_of(members.begin(), members.end(), [&](std::size_t k) {
        const int i = static_cast<int>(k / ny), j = static_cast<int>(k % ny);
        for (int d = 0; d < 4; ++d)
          if (!(pressure(i + di[d], j + dj[d]) > 0.0)) return false;
        return true;
      });
      // Where the plastic zone (p = H, the largest pressure of a solution with plastic pixels)
      // comes within a pixel of the spot's edge, the pressure falls from H to nothing within a
      // pixel or two: no square-root edge to follow (as at a punch's edge), and the spot keeps
      // its pixels' area, which p <= H bounds from below by its load over H.
      const bool plastic_edge = solution.plastic_area_fraction > 0.0 &&
                                std::any_of(members.begin(), members.end(), [&](std::size_t k) {
                                  const int i = static_cast<int>(k / ny),
                                            j = static_cast<int>(k % ny);
                                  bool edge = false;
                                  for (int d = 0; d < 4; ++d)
                                    edge = edge || !(pressure(i + di[d], j + dj[d]) > 0.0);
                                  if (!edge) return false;
                                  for (int u = -1; u <= 1; ++u)
                                    for (int v = -1; v <= 1; ++v)
                                      if (pressure(i + u, j + v) == solution.max_pressure)
                                        return true;
                                  return false;
                                });
      subpixel = subpixel_wanted && spot.resolved && !plastic_edge;
      spot.subpixel_area = subpixel ? subpixel_area(members) : kNaN;
      const auto report_area = [&spot] {
        spot.area = std::isfinite(spot.subpixel_area) ? spot.subpixel_area : spot.pixel_area;
        spot.equivalent_radius = std::sqrt(spot.area / std::numbers::pi);
      };
      if (spot.wraps) {
        spot.roundness = 0.0;
        report_area();
        if (owner != nullptr) shares_of(spot, members, subpixel);
        spots.push_back(spot);
        continue;
      }
      double far = 0.0;
      double edge_sum = 0.0;
      int edge_count = 0;
      for (const std::size_t k : members) {
        const int i = static_cast<int>(k / ny), j = static_cast<int>(k % ny);
        const double x = grid.x(i) + shift_x[k] * grid.lx - cx;
        const double y = grid.y(j) + shift_y[k] * grid.ly - cy;
        const double dist = std::hypot(x, y);
        far = std::max(far, dist);
        if (dist == 0.0 || !subpixel) continue;
        for (int d = 0; d < 4; ++d) {
          const int ni = (i + di[d] + nx) % nx, nj = (j + dj[d] + ny) % ny;
          const std::size_t q = index(ni, nj);
          if (p[q] > 0.0) continue;
          // cosine between the grid line and the outward normal, taken as the radial direction
          const double cosine = std::abs(di[d] * x + dj[d] * y) / dist;
          if (cosine < 0.5) continue;
          const double spacing = di[d] != 0 ? dx : dy;
          // along the grid line the edge law's pressure gradient is the radial one times cosine
          const double s = edge_offset(p[k] * cosine, g[q], contact_modulus, spacing);
          edge_sum += std::hypot(x + di[d] * s, y + dj[d] * s);
          ++edge_count;
        }
      }
      spot.roundness = spot.pixel_radius / (far + 0.5 * std::min(dx, dy));
      if (subpixel && spot.roundness > 0.8) {
        const double star = star_area(members, cx, cy, shift_x, shift_y);
        if (std::isfinite(star)) spot.subpixel_area = star;
      }
      if (subpixel && spot.roundness > 0.95 && edge_count > 0) {
        spot.subpixel_radius = edge_sum / edge_count;
      }
      report_area();
      if (owner != nullptr) shares_of(spot, members, subpixel);
      spots.push_back(spot);
    }
  }
  std::sort(spots.begin(), spots.end(),
            [](const Spot& a, const Spot& b) { return a.pixels > b.pixels; });
  return spots;
}

}  // namespace pericontact
