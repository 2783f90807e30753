#pragma once
/// Grid fields on disk: NumPy .npy arrays and VTK XML image data (.vti) for ParaView.
#include <string>
#include <utility>
#include <vector>

#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/io/output_folder.hpp"

namespace pericontact {

/// A named scalar field on a grid, stored like PeriodicGrid's fields (value(i, j) at
/// data[i * ny + j], i along x).
struct NamedField {
  std::string name;
  const std::vector<double>* values = nullptr;
};

/// Writes a .npy file (format 1.0, little-endian float64, C order) holding an array of the
/// given shape whose values are the parts one after the other (e.g. fields stacked along the
/// first axis), streamed from the parts.
void write_npy(ByteSink& sink, const std::vector<std::size_t>& shape,
               const std::vector<const std::vector<double>*>& parts);
/// The bytes of a .npy file holding one field as an array of shape (nx, ny).
std::string npy_bytes(const PeriodicGrid& grid, const std::vector<double>& values);
/// The same for any C-order array of the given shape.
std::string npy_array_bytes(const std::vector<std::size_t>& shape,
                            const std::vector<double>& values);

/// Writes a .vti file (VTK XML ImageData, version 1.0) holding the fields as point data on
/// nx x ny x nz points: the pixel centres, origin (dx/2, dy/2, z0), spacing (dx, dy, dz). The
/// values are raw Float64 arrays in the file's appended section, each after its UInt64 byte
/// count, x fastest as VTK requires (value(i, j, k) at [(i * ny + j) * nz + k]); VTK's
/// vtkXMLImageDataReader and ParaView read it. Nothing but a small buffer is held in memory.
void write_vti(ByteSink& sink, const PeriodicGrid& grid, int nz, double dz, double z0,
               const std::vector<NamedField>& fields);
/// The bytes of such a .vti file for one plane: spacing (dx, dy, max(dx, dy)), extent
/// 0..nx-1, 0..ny-1, 0..0; `z` is the third coordinate of the points (e.g. the depth of a
/// stress map).
std::string vti_text(const PeriodicGrid& grid, const std::vector<NamedField>& fields,
                     double z = 0.0);
/// The same for a volume: nz planes z = 0, dz, ..., (nz - 1) dz below the cell (z is the depth,
/// positive into the body), each field holding nx * ny * nz values, value(i, j, k) at
/// [(i * ny + j) * nz + k].
std::string vti_volume_text(const PeriodicGrid& grid, int nz, double dz,
                            const std::vector<NamedField>& fields);

}  // namespace pericontact
