// Lattice geometry: neighbour shells, density and point groups of the standard lattices.
#include <gtest/gtest.h>

#include <cmath>

#include "pericontact/error.hpp"
#include "pericontact/geometry/lattice.hpp"

using namespace pericontact;

TEST(Lattice, HexagonalShellsAreTheSeedsLayers) {
  // The seed's layers: 6 spots at l, 6 at l sqrt(3), 6 at 2l, then 12 at l sqrt(7).
  const double l = 0.3;
  const auto shells = Lattice::hexagonal(l).shells(4);
  ASSERT_EQ(shells.size(), 4u);
  const int counts[] = {6, 6, 6, 12};
  const double distances[] = {1.0, std::sqrt(3.0), 2.0, std::sqrt(7.0)};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(static_cast<int>(shells[i].points.size()), counts[i]) << "shell " << i + 1;
    EXPECT_NEAR(shells[i].distance, distances[i] * l, 1e-12);
  }
}

TEST(Lattice, SquareShells) {
  const auto shells = Lattice::square(2.0).shells(4);
  const int counts[] = {4, 4, 4, 8};
  const double distances[] = {1.0, std::sqrt(2.0), 2.0, std::sqrt(5.0)};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(static_cast<int>(shells[i].points.size()), counts[i]);
    EXPECT_NEAR(shells[i].distance, 2.0 * distances[i], 1e-12);
  }
}

TEST(Lattice, DensityIsOnePerCell) {
  // Hexagonal: N = 2 / (sqrt(3) l^2) as in section 4 of the seed.
  EXPECT_NEAR(Lattice::hexagonal(0.5).density(), 2.0 / (std::sqrt(3.0) * 0.25), 1e-12);
  EXPECT_NEAR(Lattice::square(0.5).density(), 4.0, 1e-12);
  EXPECT_NEAR(Lattice::custom({2.0, 0.0}, {0.5, 3.0}).density(), 1.0 / 6.0, 1e-12);
}

TEST(Lattice, PointGroupOrders) {
  // D6 (12 elements), D4 (8), a centred rectangular lattice D2 (4), an oblique lattice C2 (2).
  EXPECT_EQ(Lattice::hexagonal(1.0).point_group().size(), 12u);
  EXPECT_EQ(Lattice::hexagonal(1.0).rotation_order(), 6);
  EXPECT_EQ(Lattice::square(1.0).point_group().size(), 8u);
  EXPECT_EQ(Lattice::custom({1.0, 0.0}, {0.0, 2.0}).point_group().size(), 4u);
  EXPECT_EQ(Lattice::custom({1.0, 0.0}, {0.3, 1.1}).point_group().size(), 2u);
  EXPECT_EQ(Lattice::custom({1.0, 0.0}, {0.3, 1.1}).rotation_order(), 2);
}

TEST(Lattice, CustomVectorsDescribingTheHexagonalLatticeFindItsSymmetry) {
  // The same lattice given by other primitive vectors, rotated by 15 degrees.
  const double c = std::cos(M_PI / 12), s = std::sin(M_PI / 12);
  const Vec2 u{c, s};
  const Vec2 v{c * 0.5 - s * std::sqrt(0.75) - u[0], s * 0.5 + c * std::sqrt(0.75) - u[1]};
  const auto lattice = Lattice::custom(u, v);
  EXPECT_EQ(lattice.point_group().size(), 12u);
  EXPECT_NEAR(lattice.nearest_distance(), 1.0, 1e-12);
}

TEST(Lattice, BadInputNamesTheKey) {
  try {
    Lattice::hexagonal(-1.0);
    FAIL() << "no error for a negative pitch";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "lattice.pitch");
    EXPECT_EQ(e.value(), "-1");
  }
  EXPECT_THROW(Lattice::square(0.0), InputError);
  EXPECT_THROW(Lattice::custom({1.0, 0.0}, {2.0, 1e-9}), InputError);
  EXPECT_THROW(Lattice::custom({0.0, 0.0}, {0.0, 1.0}), InputError);
}
