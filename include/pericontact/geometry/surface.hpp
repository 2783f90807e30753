#pragma once
/// The surface of an indenter array as a height map on the smallest rectangular cell of its
/// lattice.
#include <vector>

#include "pericontact/geometry/lattice.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/problem.hpp"

namespace pericontact {

/// The smallest rectangular cell with sides along x and y that the lattice tiles periodically.
struct RectangularCell {
  double lx = 0.0;
  double ly = 0.0;
  std::vector<Vec2> centres;  ///< indenter centres inside [0, lx) x [0, ly)
};

/// The rectangular periodic cell of a lattice: hexagonal pitch l gives l x l sqrt(3) with two
/// indenters, square l x l with one. Throws InputError (key "lattice.vectors") when the lattice
/// has no lattice vector along x or along y within 24 primitive steps.
RectangularCell rectangular_cell(const Lattice& lattice);

/// The indenter array as a height map: the lowest of the indenter profiles over each pixel
/// centre (the upper envelope of the rigid bodies, seen from the half-space). `origin` shifts the
/// array: the indenter centres are at origin + the cell's centres. Heights of the flat punch
/// outside its radius are set to a value the surface never reaches (10 cell diagonals).
HeightMap lattice_surface(const Problem& problem, int nx, int ny, Vec2 origin = {0.0, 0.0});

/// The height given to points no indenter reaches (outside a flat punch): 10 cell diagonals.
double unreachable_height(const PeriodicGrid& grid);
/// Whether a height belongs to the surface proper, not to the unreachable filler.
inline bool reachable_height(const PeriodicGrid& grid, double height) {
  return height < 0.5 * unreachable_height(grid);
}

}  // namespace pericontact
