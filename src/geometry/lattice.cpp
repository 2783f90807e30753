#include "pericontact/geometry/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pericontact/error.hpp"

namespace pericontact {

namespace {
constexpr double pi = std::numbers::pi;

double norm(const Vec2& v) { return std::hypot(v[0], v[1]); }

/// "[x, y]", appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + a temporary.
std::string vec_string(const Vec2& v) {
  std::string out = "[";
  out += format_value(v[0]);
  out += ", ";
  out += format_value(v[1]);
  out += "]";
  return out;
}

double wrap_angle(double angle) {
  angle = std::fmod(angle, 2.0 * pi);
  if (angle < 0.0) angle += 2.0 * pi;
  if (angle > 2.0 * pi - 1e-9) angle = 0.0;
  return angle;
}
}  // namespace

Lattice::Lattice(Vec2 first, Vec2 second, std::string kind)
    : first_(first), second_(second), kind_(std::move(kind)) {}

/// Throws InputError naming lattice.pitch where it is not a length the arithmetic can carry.
void check_pitch(double pitch) {
  if (!(pitch > 0.0) || std::isinf(pitch))
    throw InputError("lattice.pitch", format_value(pitch), "must be finite and > 0");
  if (!(pitch >= kMinLength && pitch <= kMaxLength))
    throw InputError("lattice.pitch", format_value(pitch),
                     "must lie in [" + format_value(kMinLength) + ", " + format_value(kMaxLength) +
                         "] (lengths beyond it make the cell's area and density under- or "
                         "overflow; choose the length unit so that the pitch is of order one)");
}

Lattice Lattice::hexagonal(double pitch) {
  check_pitch(pitch);
  return Lattice({pitch, 0.0}, {0.5 * pitch, 0.5 * std::sqrt(3.0) * pitch}, "hexagonal");
}

Lattice Lattice::square(double pitch) {
  check_pitch(pitch);
  return Lattice({pitch, 0.0}, {0.0, pitch}, "square");
}

Lattice Lattice::custom(Vec2 first, Vec2 second) {
  std::string value = "[";
  value += vec_string(first);
  value += ", ";
  value += vec_string(second);
  value += "]";
  for (double x : {first[0], first[1], second[0], second[1]})
    if (!std::isfinite(x)) throw InputError("lattice.vectors", value, "components must be finite");
  const double n1 = norm(first);
  const double n2 = norm(second);
  if (!(n1 > 0.0) || !(n2 > 0.0))
    throw InputError("lattice.vectors", value, "vectors must be non-zero");
  for (const double n : {n1, n2})
    if (!(n >= kMinLength && n <= kMaxLength))
      throw InputError("lattice.vectors", value,
                       "each vector's length must lie in [" + format_value(kMinLength) + ", " +
                           format_value(kMaxLength) +
                           "] (beyond it the cell's area under- or overflows; choose the length "
                           "unit so that the vectors are of order one)");
  // The sine of the angle between them, from the unit vectors (no product of lengths): the
  // cell's area carries a relative rounding error of about 1e-16 / sine. How elongated the
  // lattice itself is, is the reduced basis's concern below ([1, 0] and [1e6, 1] span the
  // square lattice).
  const double sine = (first[0] / n1) * (second[1] / n2) - (first[1] / n1) * (second[0] / n2);
  if (std::abs(sine) < 1e-12)
    throw InputError("lattice.vectors", value,
                     "the two vectors must not be parallel (nor so nearly that the cell's area "
                     "is lost in rounding: the sine of their angle is " +
                         format_value(std::abs(sine), 3) + ", at least 1e-12 is needed)");
  const Lattice lattice(first, second, "custom");
  // The lattice itself, whatever basis describes it: its shortest vector against the next.
  const auto [u, v] = lattice.reduced_vectors();
  const double aspect = norm(v) / norm(u);
  if (!(aspect <= kMaxAspect))
    throw InputError("lattice.vectors", value,
                     "the lattice's cell is " + format_value(aspect, 3) +
                         " times longer than wide (its shortest vector " + vec_string(u) +
                         ", the next " + vec_string(v) + "); at most " + format_value(kMaxAspect) +
                         ": a lattice so elongated is a row of indenters, not an array");
  return lattice;
}

double Lattice::cell_area() const {
  return std::abs(first_[0] * second_[1] - first_[1] * second_[0]);
}

double Lattice::density() const { return 1.0 / cell_area(); }

double Lattice::nearest_distance() const { return shells(1).front().distance; }

std::vector<Shell> Lattice::shells(int count) const {
  std::vector<Shell> result;
  if (count <= 0) return result;
  const double area = cell_area();
  // In the reduced basis (|u| <= |v|, the angle between them within [60, 120] degrees) a disc
  // of radius R holds at most about (2R/|u| + 1)(2R/|v| sin 60 + 1) points of the box searched:
  // the work grows with the shells asked for, whatever basis the lattice was given in.
  const auto [u, v] = reduced_vectors();
  const double scale = norm(u);
  // Grow the search radius until it holds `count` complete shells. A point at distance <= R has
  // |i| <= R |v| / area and |j| <= R |u| / area (Cramer's rule).
  for (double radius = 2.0 * scale * std::sqrt(count + 1.0);; radius *= 1.5) {
    const int imax = static_cast<int>(std::ceil(radius * norm(v) / area)) + 1;
    const int jmax = static_cast<int>(std::ceil(radius * norm(u) / area)) + 1;
    std::vector<std::pair<double, Vec2>> points;
    for (int i = -imax; i <= imax; ++i) {
      for (int j = -jmax; j <= jmax; ++j) {
        if (i == 0 && j == 0) continue;
        const Vec2 p{i * u[0] + j * v[0], i * u[1] + j * v[1]};
        const double d = norm(p);
        if (d <= radius) points.push_back({d, p});
      }
    }
    std::sort(points.begin(), points.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    result.clear();
    const double tolerance = 1e-9 * scale;
    for (const auto& [d, p] : points) {
      if (result.empty() || d > result.back().distance + tolerance) {
        result.push_back(Shell{d, {}});
      }
      result.back().points.push_back(p);
    }
    // The last shell found may be incomplete only if it lies at the search radius.
    if (static_cast<int>(result.size()) > count) {
      result.resize(count);
      for (auto& shell : result) {
        std::sort(shell.points.begin(), shell.points.end(), [](const Vec2& x, const Vec2& y) {
          return wrap_angle(std::atan2(x[1], x[0])) < wrap_angle(std::atan2(y[1], y[0]));
        });
      }
      return result;
    }
  }
}

std::vector<LatticeSymmetry> Lattice::point_group() const {
  // An orthogonal map belongs to the point group iff it maps both primitive vectors onto lattice
  // vectors (then, being linear and area-preserving, it maps the lattice onto itself).
  auto belongs = [&](const LatticeSymmetry& g) {
    return contains(apply(g, first_)) && contains(apply(g, second_));
  };

  std::vector<LatticeSymmetry> candidates;
  for (int k = 0; k < 12; ++k) candidates.push_back({1, 2.0 * pi * k / 12.0});
  // A reflection axis maps a nearest neighbour onto a nearest neighbour: its doubled angle is
  // the sum of two neighbour angles.
  const auto near = shells(2);
  for (const auto& shell : near)
    for (const auto& u : shell.points)
      for (const auto& v : shell.points)
        candidates.push_back({-1, wrap_angle(std::atan2(u[1], u[0]) + std::atan2(v[1], v[0]))});

  std::vector<LatticeSymmetry> group;
  for (const auto& g : candidates) {
    if (!belongs(g)) continue;
    const bool seen = std::any_of(group.begin(), group.end(), [&](const LatticeSymmetry& h) {
      const double difference = std::abs(wrap_angle(h.shift) - wrap_angle(g.shift));
      return h.sign == g.sign && (difference < 1e-9 || std::abs(difference - 2.0 * pi) < 1e-9);
    });
    if (!seen) group.push_back({g.sign, wrap_angle(g.shift)});
  }
  return group;
}

int Lattice::rotation_order() const {
  const auto group = point_group();
  return static_cast<int>(std::count_if(group.begin(), group.end(),
                                        [](const LatticeSymmetry& g) { return g.sign > 0; }));
}

}  // namespace pericontact

namespace pericontact {

std::array<double, 2> Lattice::neighbour_and_gap_angles() const {
  const auto polar = [](const Vec2& v) {
    const double angle = std::atan2(v[1], v[0]);
    return angle < 0.0 ? angle + 2.0 * std::numbers::pi : angle;
  };
  const std::vector<Vec2> shell = shells(1).front().points;
  const double neighbour = polar(shell.front());
  double next = neighbour + 2.0 * std::numbers::pi;  // wraps round if it is the largest
  for (const Vec2& p : shell) {
    const double angle = polar(p);
    if (angle > neighbour + 1e-12) next = std::min(next, angle);
  }
  return {neighbour, std::fmod(0.5 * (neighbour + next), 2.0 * std::numbers::pi)};
}

std::array<Vec2, 2> Lattice::reduced_vectors() const {
  Vec2 u = first_, v = second_;
  for (int step = 0; step < 100; ++step) {
    if (u[0] * u[0] + u[1] * u[1] > v[0] * v[0] + v[1] * v[1]) std::swap(u, v);
    const double m = std::round((u[0] * v[0] + u[1] * v[1]) / (u[0] * u[0] + u[1] * u[1]));
    if (m == 0.0) break;
    v = {v[0] - m * u[0], v[1] - m * u[1]};
  }
  return {u, v};
}

Vec2 Lattice::nearest_image(Vec2 d) const {
  // In the reduced basis the rounded coordinates leave d within one step of its nearest image.
  const auto [u, v] = reduced_vectors();
  const double det = u[0] * v[1] - u[1] * v[0];
  const double i = std::round((d[0] * v[1] - d[1] * v[0]) / det);
  const double j = std::round((u[0] * d[1] - u[1] * d[0]) / det);
  const Vec2 r{d[0] - i * u[0] - j * v[0], d[1] - i * u[1] - j * v[1]};
  Vec2 best = r;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b) {
      const Vec2 c{r[0] + a * u[0] + b * v[0], r[1] + a * u[1] + b * v[1]};
      if (std::hypot(c[0], c[1]) < std::hypot(best[0], best[1])) best = c;
    }
  return best;
}

Vec2 Lattice::deepest_hole() const {
  // Voronoi vertices of the origin are circumcentres of (0, p, q) for lattice points p, q whose
  // circumcircle holds no lattice point inside. With a reduced basis (Lagrange–Gauss: |u| <=
  // |v|, |u.v| <= |u|^2 / 2) the points i u + j v, |i|, |j| <= 2, hold every candidate and
  // every point that could lie inside such a circle, however elongated the cell.
  const auto [u, v] = reduced_vectors();
  std::vector<Vec2> points;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      if (i != 0 || j != 0) points.push_back({i * u[0] + j * v[0], i * u[1] + j * v[1]});
  const double scale = nearest_distance();
  Vec2 best{0.0, 0.0};
  double best_radius = -1.0, best_angle = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Vec2& p = points[i];
      const Vec2& q = points[j];
      const double det = 2.0 * (p[0] * q[1] - p[1] * q[0]);
      if (std::abs(det) < 1e-9 * scale * scale) continue;
      const double p2 = p[0] * p[0] + p[1] * p[1], q2 = q[0] * q[0] + q[1] * q[1];
      const Vec2 c{(p2 * q[1] - q2 * p[1]) / det, (q2 * p[0] - p2 * q[0]) / det};
      const double radius = std::hypot(c[0], c[1]);
      bool empty = true;
      for (const auto& other : points)
        if (std::hypot(other[0] - c[0], other[1] - c[1]) < radius * (1.0 - 1e-9)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      double angle = std::atan2(c[1], c[0]);
      if (angle < -1e-12) angle += 2.0 * std::numbers::pi;
      if (radius > best_radius * (1.0 + 1e-9) ||
          (radius > best_radius * (1.0 - 1e-9) && angle < best_angle - 1e-9)) {
        best = c, best_radius = radius, best_angle = angle;
      }
    }
  if (best_radius <= 0.0) throw std::logic_error("Lattice::deepest_hole: no Voronoi vertex found");
  return best;
}

}  // namespace pericontact

namespace pericontact {

Vec2 apply(const LatticeSymmetry& g, const Vec2& v) {
  const double c = std::cos(g.shift);
  const double s = std::sin(g.shift);
  if (g.sign > 0) return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
  // reflection: (r, theta) -> (r, shift - theta)
  return {c * v[0] + s * v[1], s * v[0] - c * v[1]};
}

bool Lattice::contains(const Vec2& v) const {
  const double det = first_[0] * second_[1] - first_[1] * second_[0];
  const double i = (v[0] * second_[1] - v[1] * second_[0]) / det;
  const double j = (first_[0] * v[1] - first_[1] * v[0]) / det;
  return std::abs(i - std::round(i)) < 1e-7 && std::abs(j - std::round(j)) < 1e-7;
}

}  // namespace pericontact
