#pragma once
/// Two-dimensional Bravais lattices of indenter positions and their neighbour shells.
#include <array>
#include <string>
#include <vector>

namespace pericontact {

using Vec2 = std::array<double, 2>;

/// One distance shell ("layer" in the seed): all lattice points at the same distance from the
/// origin. Shell 1 of the hexagonal lattice is the 6 points at the pitch l, shell 2 the 6 at
/// l*sqrt(3).
struct Shell {
  double distance = 0.0;     ///< [length]
  std::vector<Vec2> points;  ///< positions of the points, relative to the central indenter
};

/// A point-group element of the lattice, acting on angles: theta -> sign * theta + shift.
/// sign = +1 is a rotation by `shift`, sign = -1 a reflection about the axis at shift/2.
struct LatticeSymmetry {
  int sign = 1;
  double shift = 0.0;  ///< [rad]
};

/// The image of the vector v under the point-group element g.
Vec2 apply(const LatticeSymmetry& g, const Vec2& v);

/// The lengths a lattice's pitch or vectors may have: beyond them the cell's area, its square
/// and the density under- or overflow. (Lengths have no unit of their own: this is a bound on
/// the numbers, not on the physics.)
inline constexpr double kMinLength = 1e-50;
inline constexpr double kMaxLength = 1e50;
/// The most elongated cell accepted: the next shortest lattice vector at most this many times
/// the shortest.
inline constexpr double kMaxAspect = 1e3;

/// A Bravais lattice spanned by two primitive vectors.
class Lattice {
 public:
  /// Hexagonal (triangular) lattice of pitch l: vectors (l, 0) and (l/2, l*sqrt(3)/2). Throws
  /// InputError (key "lattice.pitch") outside [kMinLength, kMaxLength].
  static Lattice hexagonal(double pitch);
  /// Square lattice of pitch l.
  static Lattice square(double pitch);
  /// Any lattice from two primitive vectors. Throws InputError (key "lattice.vectors") where
  /// they are (nearly) parallel, of a length outside [kMinLength, kMaxLength], or span a cell
  /// more elongated than kMaxAspect.
  static Lattice custom(Vec2 first, Vec2 second);

  const Vec2& first() const { return first_; }
  const Vec2& second() const { return second_; }
  /// "hexagonal", "square" or "custom".
  const std::string& kind() const { return kind_; }
  /// Area of the primitive cell  [length^2].
  double cell_area() const;
  /// Indenters per unit area, N = 1 / cell_area  [1/length^2].
  double density() const;
  /// Distance to the nearest neighbour  [length].
  double nearest_distance() const;
  /// The first `count` distance shells around the origin (count >= 0).
  std::vector<Shell> shells(int count) const;
  /// The point group of the lattice (always contains the identity and the inversion).
  std::vector<LatticeSymmetry> point_group() const;
  /// Order of the largest rotation subgroup (2, 4 or 6).
  int rotation_order() const;
  /// Polar angles in [0, 2 pi) of the first nearest neighbour and of the direction halfway to
  /// the next neighbour of the first shell (toward the gap between spots).
  std::array<double, 2> neighbour_and_gap_angles() const;
  /// The centre of the unloaded zone between the points: a point of the plane farthest from
  /// every lattice point (a vertex of the Voronoi cell of the origin; of several, the one of
  /// smallest polar angle). Hexagonal: (l/2, l/(2 sqrt 3)); square: (l/2, l/2).
  Vec2 deepest_hole() const;
  /// A reduced basis of the same lattice (Lagrange–Gauss: |u| <= |v|, |u.v| <= |u|^2 / 2).
  std::array<Vec2, 2> reduced_vectors() const;
  /// The offset d brought to its nearest periodic image: the shortest d - (i a + j b).
  Vec2 nearest_image(Vec2 d) const;
  /// Whether v is a lattice vector i a + j b (to 1e-7 in i and j).
  bool contains(const Vec2& v) const;

 private:
  Lattice(Vec2 first, Vec2 second, std::string kind);
  Vec2 first_;
  Vec2 second_;
  std::string kind_;
};

}  // namespace pericontact
