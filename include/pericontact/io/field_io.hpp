#pragma once
/// Grid fields on disk: NumPy .npy arrays and VTK XML image data (.vti) for ParaView.
#include <string>
#include <utility>
#include <vector>

#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"

namespace pericontact {

/// A named scalar field on a grid, stored like PeriodicGrid's fields (value(i, j) at
/// data[i * ny + j], i along x).
struct NamedField {
  std::string name;
  const std::vector<double>* values = nullptr;
};

/// The bytes of a .npy file (format 1.0, little-endian float64, C order) holding one field as
/// an array of shape (nx, ny).
std::string npy_bytes(const PeriodicGrid& grid, const std::vector<double>& values);
/// The same for any C-order array of the given shape.
std::string npy_array_bytes(const std::vector<std::size_t>& shape,
                            const std::vector<double>& values);

/// The text of a .vti file (VTK XML ImageData, version 1.0) holding the fields as point data
/// on the pixel centres: origin (dx/2, dy/2, z), spacing (dx, dy, max(dx, dy)), extent
/// 0..nx-1, 0..ny-1, 0..0. The values are written as base64-encoded binary Float64 arrays
/// (VTK's inline "binary" format with a UInt64 header), x fastest as VTK requires.
/// `z` is the third coordinate of the points (e.g. the depth of a stress map).
std::string vti_text(const PeriodicGrid& grid, const std::vector<NamedField>& fields,
                     double z = 0.0);
/// The same for a volume: nz planes z = 0, dz, ..., (nz - 1) dz below the cell (z is the depth,
/// positive into the body), each field holding nx * ny * nz values, value(i, j, k) at
/// [(i * ny + j) * nz + k].
std::string vti_volume_text(const PeriodicGrid& grid, int nz, double dz,
                            const std::vector<NamedField>& fields);

}  // namespace pericontact
