#pragma once
/// Grid fields on disk: NumPy .npy arrays and VTK XML image data (.vti) for ParaView.
#include <string>
#include <utility>
#include <vector>

#include "pericontact/periodic.hpp"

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

/// The text of a .vti file (VTK XML ImageData, version 1.0) holding the fields as point data
/// on the pixel centres: origin (dx/2, dy/2, 0), spacing (dx, dy, max(dx, dy)), extent
/// 0..nx-1, 0..ny-1, 0..0. The values are written as base64-encoded binary Float64 arrays
/// (VTK's inline "binary" format with a UInt64 header), x fastest as VTK requires.
std::string vti_text(const PeriodicGrid& grid, const std::vector<NamedField>& fields);

}  // namespace pericontact
