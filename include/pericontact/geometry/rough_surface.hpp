#pragma once
/// Random periodic self-affine (fractal) surfaces: a height map whose power spectrum falls as
/// |q|^-2(1+H) between two wavenumbers, with random phases and amplitudes, scaled to a given
/// rms slope. For tests, benchmarks and studies of rough contact (`[surface] generate`).
#include <cstdint>

#include "pericontact/geometry/periodic_grid.hpp"

namespace pericontact {

/// What generate_surface() makes.
struct SelfAffineSurface {
  double lx = 1.0, ly = 1.0;  ///< the cell  [length]
  int nx = 256, ny = 256;     ///< pixels, 8 ... 16384 each
  double hurst = 0.8;         ///< Hurst exponent H, (0, 1]
  double rms_slope = 0.1;     ///< root-mean-square gradient of the topography, > 0
  /// The band of wavenumbers in waves per max(lx, ly): the spectrum is flat (roll-off) below
  /// `roll_off`, zero below `k_low` and above `k_high` (0: a quarter of the smaller grid side,
  /// four pixels per shortest wave at least). 1 <= k_low <= roll_off <= k_high.
  double k_low = 1.0;
  double roll_off = 1.0;
  double k_high = 0.0;
  std::uint64_t seed = 1;  ///< the random sequence (the same seed gives the same surface)
  /// Throws InputError naming the field ("hurst", "rms_slope", "grid", "k_low", "roll_off",
  /// "k_high", "size") where a value is outside its range.
  void validate() const;
};

/// The topography as a height map in the library's convention: the gap at first touch, zero at
/// the highest peak (height = max z - z). The same seed gives the same surface on every
/// platform (a 64-bit Mersenne twister and Box-Muller normals of our own).
HeightMap generate_surface(const SelfAffineSurface& spec);

}  // namespace pericontact
