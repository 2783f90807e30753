#pragma once
/// Periodic height maps read from files (.npy or CSV).
#include <string>

#include "pericontact/geometry/periodic_grid.hpp"

namespace pericontact {

/// Reads a periodic height map from a .npy file (2-D, float64 / float32 / integer, C or Fortran
/// order) or a CSV file (one row per x index, values separated by commas, semicolons or whitespace;
/// lines starting with # skipped). Shape (nx, ny): the first index runs along x. The values are
/// topography as a profilometer gives it (peaks high, pointing at the half-space); the stored
/// height is max - value, the gap at first touch.
/// Throws InputError naming `key` for unreadable or malformed files.
HeightMap read_height_map(const std::string& path, double lx, double ly,
                          const std::string& key = "surface.file");

}  // namespace pericontact
