#include "pericontact/geometry/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "pericontact/error.hpp"

namespace pericontact {
namespace {

std::string site_text(const Site& site) {
  return "[" + format_value(site.position[0]) + ", " + format_value(site.position[1]) + "]";
}

}  // namespace

Problem::Problem(Material material_, Lattice lattice_, Indenter indenter)
    : material(material_), lattice(std::move(lattice_)), basis{Site{{0.0, 0.0}, indenter, 0.0}} {}

Problem::Problem(Material material_, Lattice lattice_, std::vector<Site> basis_)
    : material(material_), lattice(std::move(lattice_)), basis(std::move(basis_)) {
  if (basis.empty()) throw InputError("basis", "[]", "a lattice needs at least one indenter site");
  const double scale = lattice.nearest_distance();
  for (std::size_t s = 0; s < basis.size(); ++s) {
    for (const double v : {basis[s].position[0], basis[s].position[1], basis[s].height})
      if (!std::isfinite(v))
        throw InputError("basis", site_text(basis[s]), "positions and heights must be finite");
    for (std::size_t t = 0; t < s; ++t) {
      const Vec2 d = lattice.nearest_image({basis[s].position[0] - basis[t].position[0],
                                            basis[s].position[1] - basis[t].position[1]});
      if (std::hypot(d[0], d[1]) < 1e-9 * scale)
        throw InputError("basis", site_text(basis[s]),
                         "sites " + std::to_string(t + 1) + " and " + std::to_string(s + 1) +
                             " stand at the same position of the cell");
    }
  }
}

Problem::Problem(Material material_, HeightMap surface)
    : material(material_),
      lattice(Lattice::custom({surface.grid.lx, 0.0}, {0.0, surface.grid.ly})),
      height_map(std::make_shared<const HeightMap>(std::move(surface))) {}

double Problem::indenter_density() const {
  return has_indenters() ? static_cast<double>(basis.size()) * lattice.density() : 0.0;
}

double Problem::nearest_indenter_distance() const {
  if (basis.size() <= 1) return lattice.nearest_distance();
  double best = lattice.nearest_distance();
  for (std::size_t s = 0; s < basis.size(); ++s)
    for (std::size_t t = 0; t < s; ++t) {
      const Vec2 d = lattice.nearest_image({basis[s].position[0] - basis[t].position[0],
                                            basis[s].position[1] - basis[t].position[1]});
      best = std::min(best, std::hypot(d[0], d[1]));
    }
  return best;
}

const Indenter& Problem::indenter() const {
  if (basis.empty()) throw InputError("surface", "(height map)", "a height map has no indenters");
  return basis.front().indenter;
}

bool Problem::spheres_of_one_radius() const {
  if (basis.empty()) return false;
  const Indenter& first = basis.front().indenter;
  return std::all_of(basis.begin(), basis.end(), [&](const Site& s) {
    return s.indenter.kind() == ShapeKind::sphere && std::isfinite(s.indenter.radius()) &&
           s.indenter.radius() == first.radius();
  });
}

bool Problem::uniform_indenters() const {
  if (basis.empty()) return false;
  return std::all_of(basis.begin(), basis.end(), [&](const Site& s) {
    return s.height == basis.front().height && s.indenter.same_profile(basis.front().indenter);
  });
}

std::vector<LatticeSymmetry> site_symmetry(const Problem& problem, std::size_t site) {
  std::vector<LatticeSymmetry> group;
  const Vec2 centre = problem.basis.at(site).position;
  for (const LatticeSymmetry& g : problem.lattice.point_group()) {
    const bool maps = std::all_of(problem.basis.begin(), problem.basis.end(), [&](const Site& s) {
      const Vec2 d{s.position[0] - centre[0], s.position[1] - centre[1]};
      const Vec2 image = apply(g, d);
      return problem.lattice.contains({image[0] - d[0], image[1] - d[1]});
    });
    if (maps) group.push_back(g);
  }
  return group;
}

std::size_t highest_site(const Problem& problem) {
  std::size_t best = 0;
  for (std::size_t s = 1; s < problem.basis.size(); ++s)
    if (problem.basis[s].height > problem.basis[best].height) best = s;
  return best;
}

SiteDirections site_directions(const Problem& problem, std::size_t m) {
  if (problem.basis.size() == 1) {
    const auto [neighbour, gap] = problem.lattice.neighbour_and_gap_angles();
    return {neighbour, 0, gap};
  }
  struct Near {
    double distance, angle;
    int site;
  };
  std::vector<Near> near;
  // Each site's nearest image first, then its neighbours in the reduced basis: the same
  // directions whatever basis the lattice is given in and wherever the offsets are written.
  const auto [a, b] = problem.lattice.reduced_vectors();
  for (std::size_t s = 0; s < problem.basis.size(); ++s)
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j) {
        const Site& site = problem.basis[s];
        const Vec2 base =
            problem.lattice.nearest_image({site.position[0] - problem.basis[m].position[0],
                                           site.position[1] - problem.basis[m].position[1]});
        const double dx = base[0] + i * a[0] + j * b[0];
        const double dy = base[1] + i * a[1] + j * b[1];
        const double d = std::hypot(dx, dy);
        if (d > 1e-9 * problem.lattice.nearest_distance()) {
          double angle = std::atan2(dy, dx);
          if (angle < 0.0) angle += 2.0 * std::numbers::pi;
          near.push_back({d, angle, static_cast<int>(s)});
        }
      }
  double d0 = near.front().distance;
  for (const Near& n : near) d0 = std::min(d0, n.distance);
  std::vector<Near> shell;
  for (const Near& n : near)
    if (n.distance < d0 * (1.0 + 1e-9)) shell.push_back(n);
  std::sort(shell.begin(), shell.end(),
            [](const Near& x, const Near& y) { return x.angle < y.angle; });
  // Toward the nearest spot of the highest site among them (the largest neighbour spot), the
  // first in angle of those.
  std::size_t pick = 0;
  for (std::size_t k = 1; k < shell.size(); ++k) {
    const double h = problem.basis[static_cast<std::size_t>(shell[k].site)].height;
    const double best = problem.basis[static_cast<std::size_t>(shell[pick].site)].height;
    if (h > best) pick = k;
  }
  const double theta = shell[pick].angle;
  const double next = shell.size() > 1 ? shell[(pick + 1) % shell.size()].angle : theta;
  const double step = shell.size() > 1
                          ? std::fmod(next - theta + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi)
                          : 2.0 * std::numbers::pi;
  return {theta, shell[pick].site, std::fmod(theta + 0.5 * step, 2.0 * std::numbers::pi)};
}

bool pressure_bounded(const Problem& problem) {
  return std::all_of(problem.basis.begin(), problem.basis.end(),
                     [](const Site& s) { return s.indenter.bounded_pressure(); });
}

}  // namespace pericontact
