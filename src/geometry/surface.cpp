#include "pericontact/geometry/surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "pericontact/error.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {
namespace {
/// The shortest lattice vector i a + j b along the axis (0 = x, 1 = y), or 0 if none with
/// |i|, |j| <= reach.
double axis_period(const Vec2& a, const Vec2& b, int axis, int reach) {
  const double scale = std::max(std::hypot(a[0], a[1]), std::hypot(b[0], b[1]));
  double best = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      if (i == 0 && j == 0) continue;
      const double along = i * a[axis] + j * b[axis];
      const double across = i * a[1 - axis] + j * b[1 - axis];
      if (std::abs(across) > 1e-9 * scale || along <= 0.0) continue;
      if (best == 0.0 || along < best) best = along;
    }
  }
  return best;
}

}  // namespace

double unreachable_height(const PeriodicGrid& grid) { return 10.0 * std::hypot(grid.lx, grid.ly); }

RectangularCell rectangular_cell(const Lattice& lattice) {
  constexpr int kReach = 24;
  // The basis as given, else its reduced form (whatever basis describes the lattice, its short
  // vectors are found in a few steps of the reduced one).
  Vec2 a = lattice.first(), b = lattice.second();
  double lx = axis_period(a, b, 0, kReach), ly = axis_period(a, b, 1, kReach);
  if (lx == 0.0 || ly == 0.0) {
    const auto [u, v] = lattice.reduced_vectors();
    const double rx = axis_period(u, v, 0, kReach), ry = axis_period(u, v, 1, kReach);
    if (rx > 0.0 && ry > 0.0) a = u, b = v, lx = rx, ly = ry;
  }
  if (lx == 0.0 || ly == 0.0) {
    throw InputError(
        "lattice.vectors",
        "[[" + format_value(a[0]) + ", " + format_value(a[1]) + "], [" + format_value(b[0]) + ", " +
            format_value(b[1]) + "]]",
        std::string("the FFT method needs a rectangular periodic cell with sides along x and y, "
                    "but no lattice vector within 24 steps lies along ") +
            (lx == 0.0 ? "x" : "y") +
            "; rotate the lattice so that one vector lies along x and a combination along y, "
            "or use solver.method = \"localization\"");
  }
  RectangularCell cell{lx, ly, {}};
  const double eps = 1e-9 * std::max(lx, ly);
  const int reach = 2 * kReach + 2;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      const double x = i * a[0] + j * b[0];
      const double y = i * a[1] + j * b[1];
      if (x > -eps && x < lx - eps && y > -eps && y < ly - eps) {
        cell.centres.push_back({std::max(x, 0.0), std::max(y, 0.0)});
      }
    }
  }
  return cell;
}

std::vector<CellIndenter> cell_indenters(const Problem& problem, const RectangularCell& cell) {
  std::vector<CellIndenter> out;
  for (const Vec2& c : cell.centres)
    for (std::size_t s = 0; s < problem.basis.size(); ++s) {
      const Vec2& offset = problem.basis[s].position;
      out.push_back({{periodic_coordinate(c[0] + offset[0], cell.lx),
                      periodic_coordinate(c[1] + offset[1], cell.ly)},
                     static_cast<int>(s)});
    }
  return out;
}

HeightMap lattice_surface(const Problem& problem, int nx, int ny, Vec2 origin) {
  const RectangularCell cell = rectangular_cell(problem.lattice);
  HeightMap map;
  map.grid = {cell.lx, cell.ly, nx, ny};
  const double cap = unreachable_height(map.grid);
  map.unreachable = 0.5 * cap;
  const std::vector<Site>& basis = problem.basis;
  const std::size_t sites = basis.size();
  double top = -std::numeric_limits<double>::infinity();
  for (const Site& site : basis) top = std::max(top, site.height);
  // Each site's shifted centres in the cell and their images in the eight cells around it,
  // with the index of the cell's indenter each stands for.
  std::vector<std::vector<Vec2>> centres(sites);
  std::vector<std::vector<std::int32_t>> centre_of(sites);
  const std::vector<CellIndenter> indenters = cell_indenters(problem, cell);
  for (std::size_t k = 0; k < indenters.size(); ++k) {
    const CellIndenter& indenter = indenters[k];
    const double x = periodic_coordinate(indenter.position[0] + origin[0], cell.lx);
    const double y = periodic_coordinate(indenter.position[1] + origin[1], cell.ly);
    for (int sx = -1; sx <= 1; ++sx) {
      for (int sy = -1; sy <= 1; ++sy) {
        centres[indenter.site].push_back({x + sx * cell.lx, y + sy * cell.ly});
        centre_of[indenter.site].push_back(static_cast<std::int32_t>(k));
      }
    }
  }
  map.height.resize(map.grid.size());
  map.owner.resize(map.grid.size());
  // A table must reach from a pixel to its nearest indenter wherever no other site covers the
  // pixel: the farthest such distance, per site (0 where none is missing).
  std::vector<double> missing(sites, 0.0);
  const bool threaded = map.grid.size() >= (std::size_t{1} << 16);
#pragma omp parallel num_threads(default_threads()) if (threaded)
  {
    std::vector<double> nearest(sites), missed(sites, 0.0);
#pragma omp for schedule(static)
    for (int i = 0; i < nx; ++i) {
      const double x = map.grid.x(i);
      for (int j = 0; j < ny; ++j) {
        const double y = map.grid.y(j);
        double h = cap;
        std::int32_t owner = -1;
        for (std::size_t s = 0; s < sites; ++s) {
          double d2 = std::numeric_limits<double>::infinity();
          std::int32_t which = -1;
          for (std::size_t c = 0; c < centres[s].size(); ++c) {
            const double ex = x - centres[s][c][0], ey = y - centres[s][c][1];
            const double e2 = ex * ex + ey * ey;
            if (e2 < d2) d2 = e2, which = centre_of[s][c];
          }
          const double d = std::sqrt(d2);
          nearest[s] = d;
          const Indenter& indenter = basis[s].indenter;
          double hs =
              d <= indenter.max_radius() ? indenter.height(d) + (top - basis[s].height) : cap;
          if (!std::isfinite(hs) || hs > cap) hs = cap;
          // the envelope: the lowest surface is the one that touches here
          if (hs < h) h = hs, owner = which;
        }
        if (h == cap) {
          for (std::size_t s = 0; s < sites; ++s)
            if (basis[s].indenter.kind() == ShapeKind::table &&
                nearest[s] > basis[s].indenter.max_radius())
              missed[s] = std::max(missed[s], nearest[s]);
        }
        map.height[static_cast<std::size_t>(i) * ny + j] = h;
        map.owner[static_cast<std::size_t>(i) * ny + j] = owner;
      }
    }
#pragma omp critical
    for (std::size_t s = 0; s < sites; ++s) missing[s] = std::max(missing[s], missed[s]);
  }
  for (std::size_t s = 0; s < sites; ++s) {
    if (missing[s] == 0.0) continue;
    const Indenter& indenter = basis[s].indenter;
    throw InputError(
        "indenter.file", format_value(indenter.max_radius()),
        "the profile table ends at r = " + format_value(indenter.max_radius()) +
            ", but the FFT method needs the height up to r = " + format_value(missing[s]) +
            " (the point of the cell farthest from an indenter); extend the table");
  }
  return map;
}

}  // namespace pericontact
