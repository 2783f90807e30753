#pragma once
/// Periodic height maps read from files (.npy or CSV).
#include <string>

#include "pericontact/geometry/periodic_grid.hpp"

namespace pericontact {

/// The largest height span of a map accepted, in cell sizes: steeper is beyond half-space theory
/// and beyond what the arithmetic resolves (a spike of 1e200 over a flat map of size 1).
inline constexpr double kMaxHeightSpan = 1e3;

/// Reads a periodic height map from a .npy file (2-D, float64 / float32 / integer, C or Fortran
/// order) or a CSV file (one row per x index, values separated by commas, semicolons or whitespace;
/// lines starting with # skipped). Shape (nx, ny): the first index runs along x. The values are
/// topography as a profilometer gives it (peaks high, pointing at the half-space); the stored
/// height is max - value, the gap at first touch. NaN marks no surface (as outside a flat
/// punch, in the height.npy pericontact writes): filled far above the rest, never touching
/// (HeightMap::unreachable).
/// Throws InputError naming `key` for unreadable or malformed files, and for heights that span
/// more than kMaxHeightSpan times the cell's longer side.
HeightMap read_height_map(const std::string& path, double lx, double ly,
                          const std::string& key = "surface.file");

}  // namespace pericontact
