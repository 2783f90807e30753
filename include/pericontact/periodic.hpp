#pragma once
/// Periodic surfaces on a rectangular cell: the grid, height maps, and the surface of an indenter
/// array on the smallest rectangular cell of its lattice.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pericontact/lattice.hpp"
#include "pericontact/problem.hpp"

namespace pericontact {

/// A rectangular periodic cell [0, lx) x [0, ly) sampled at nx x ny pixel centres
/// x_i = (i + 1/2) lx / nx, y_j = (j + 1/2) ly / ny. Fields are stored row-major with x slow:
/// value(i, j) = data[i * ny + j], the layout of a NumPy array of shape (nx, ny).
struct PeriodicGrid {
  double lx = 1.0;  ///< [length]
  double ly = 1.0;  ///< [length]
  int nx = 0;
  int ny = 0;
  double dx() const { return lx / nx; }
  double dy() const { return ly / ny; }
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  double x(int i) const { return (i + 0.5) * dx(); }
  double y(int j) const { return (j + 0.5) * dy(); }
};

/// The largest grids accepted anywhere (case files, height maps, the chosen grid): 16384 pixels
/// per side and 2^25 in all.
constexpr std::int64_t kMaxGridSide = 16384;
constexpr std::int64_t kMaxGridPixels = std::int64_t{1} << 25;
/// Whether nx x ny pixels are within those limits and at least min_nx x min_ny.
constexpr bool grid_shape_allowed(std::int64_t nx, std::int64_t ny, std::int64_t min_nx = 2,
                                  std::int64_t min_ny = 2) {
  return nx >= min_nx && ny >= min_ny && nx <= kMaxGridSide && ny <= kMaxGridSide &&
         nx * ny <= kMaxGridPixels;
}

/// A periodic height map of the rigid surface: z = height(x, y) is the distance of the rigid
/// surface above its lowest point (>= 0), on the grid.
struct HeightMap {
  PeriodicGrid grid;
  std::vector<double> height;  ///< [length], grid.size() values
};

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

/// Reads a periodic height map from a .npy file (2-D, float64 / float32 / integer, C or Fortran
/// order) or a CSV file (one row per x index, values separated by commas, semicolons or whitespace;
/// lines starting with # skipped). Shape (nx, ny): the first index runs along x. The values are
/// topography as a profilometer gives it (peaks high, pointing at the half-space); the stored
/// height is max - value, the gap at first touch.
/// Throws InputError naming `key` for unreadable or malformed files.
HeightMap read_height_map(const std::string& path, double lx, double ly,
                          const std::string& key = "surface.file");

/// x modulo the period, in [0, period).
double periodic_coordinate(double x, double period);
/// The offset d brought to its nearest periodic image, in [-period/2, period/2].
double periodic_offset(double d, double period);

/// Bilinear interpolation of a grid field (values at the pixel centres, periodic) at (x, y).
double interpolate_periodic(const PeriodicGrid& grid, const std::vector<double>& field, double x,
                            double y);

/// The height given to points no indenter reaches (outside a flat punch): 10 cell diagonals.
double unreachable_height(const PeriodicGrid& grid);
/// Whether a height belongs to the surface proper, not to the unreachable filler.
inline bool reachable_height(const PeriodicGrid& grid, double height) {
  return height < 0.5 * unreachable_height(grid);
}

/// The smallest integer >= n whose prime factors are 2, 3, 5 and 7 only (fast FFT sizes).
int smooth_size(int n);

}  // namespace pericontact
