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
  std::vector<Vec2> centres;  ///< the lattice points inside [0, lx) x [0, ly)
};

/// The rectangular periodic cell of a lattice: hexagonal pitch l gives l x l sqrt(3) with two
/// lattice points, square l x l with one. Throws InputError (key "lattice.vectors") when the
/// lattice has no lattice vector along x or along y within 24 primitive steps.
RectangularCell rectangular_cell(const Lattice& lattice);

/// An indenter of the rectangular cell: where it stands and which site of the basis it is.
struct CellIndenter {
  Vec2 position{0.0, 0.0};  ///< in [0, lx) x [0, ly)  [length]
  int site = 0;             ///< index into Problem::basis
};

/// The indenters inside the rectangular cell: for every lattice point of the cell, in the order
/// of RectangularCell::centres, every site of the basis (its position wrapped into the cell).
std::vector<CellIndenter> cell_indenters(const Problem& problem, const RectangularCell& cell);

/// The indenter array as a height map: over each pixel centre the lowest of the sites' surfaces
/// f_s(r) + h_max - h_s, each site's profile taken about its nearest indenter (the upper envelope
/// of the rigid bodies, seen from the half-space; zero at the highest apexes). `origin` shifts
/// the array: the indenters stand at origin + cell_indenters(). Heights outside a flat punch's
/// radius are set to a value the surface never reaches (10 cell diagonals), recorded in the
/// map's `unreachable`. Throws InputError
/// (key "indenter.file") where a profile table ends short of the points it must cover.
HeightMap lattice_surface(const Problem& problem, int nx, int ny, Vec2 origin = {0.0, 0.0});

/// The height given to points no indenter reaches (outside a flat punch): 10 cell diagonals.
/// lattice_surface() marks it in HeightMap::unreachable (at half of it).
double unreachable_height(const PeriodicGrid& grid);

}  // namespace pericontact
