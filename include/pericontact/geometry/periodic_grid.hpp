#pragma once
/// The rectangular periodic cell and its pixel grid, height maps on it, and periodic coordinates.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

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
/// per side (2^28 in all).
constexpr std::int64_t kMaxGridSide = 16384;
constexpr std::int64_t kMaxGridPixels = std::int64_t{1} << 28;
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
  /// Heights at or above this are no surface at all but the filler put where no indenter
  /// reaches (outside a flat punch); infinity for a measured or generated map  [length]
  double unreachable = std::numeric_limits<double>::infinity();
  /// The surface of an indenter array: per pixel, which indenter's surface it is — the index
  /// (into cell_indenters()) of the indenter whose profile is the lowest there, the envelope
  /// argmin over indenters i of d_i + f_i(|x - x_i|); -1 where none reaches (filler). Empty for
  /// a measured or generated map. The force on an indenter is the pressure where its own
  /// surface touches: its creases are not the bisectors between centres where heights or
  /// shapes differ.
  std::vector<std::int32_t> owner;
  /// Whether `value` belongs to the surface proper, not to the filler.
  bool reachable(double value) const { return value < unreachable; }
};

/// The topography of a map as a height map's file gives it (peaks high, [surface].file): -height,
/// its highest point at 0, NaN where no indenter reaches (off a flat punch). Read back as a
/// [surface], it is the same surface.
std::vector<double> topography(const HeightMap& map);

/// x modulo the period, in [0, period).
double periodic_coordinate(double x, double period);
/// The offset d brought to its nearest periodic image, in [-period/2, period/2].
double periodic_offset(double d, double period);

/// Bilinear interpolation of a grid field (values at the pixel centres, periodic) at (x, y).
double interpolate_periodic(const PeriodicGrid& grid, const std::vector<double>& field, double x,
                            double y);

/// The smallest integer >= n whose prime factors are 2, 3, 5 and 7 only (fast FFT sizes).
int smooth_size(int n);

}  // namespace pericontact
