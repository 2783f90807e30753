/// Grid fields on disk: NumPy .npy (format 1.0) and VTK XML ImageData (.vti, raw appended).
///
/// Both writers produce the bytes explicitly (little-endian regardless of the host), so the
/// output is the same on every platform.
#include "pericontact/io/field_io.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pericontact {
namespace {

/// Appends `value` as `bytes` little-endian bytes.
void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int b = 0; b < bytes; ++b) {
    out.push_back(static_cast<char>((value >> (8 * b)) & 0xffu));
  }
}

/// Appends the IEEE 754 binary64 representation of `value`, little-endian.
[[maybe_unused]] void put_double(std::string& out, double value) {
  static_assert(sizeof(double) == sizeof(std::uint64_t));
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put_le(out, bits, 8);
}

/// A number as %.17g (round-trips every double).
std::string g17(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

/// `text` with the XML special characters replaced by entities (for attribute values).
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

void check_dimensions(const PeriodicGrid& grid, const char* who) {
  if (grid.nx <= 0 || grid.ny <= 0) {
    throw std::invalid_argument(std::string(who) + ": grid has " + std::to_string(grid.nx) + " x " +
                                std::to_string(grid.ny) + " points; both must be positive");
  }
}

void check_size(const PeriodicGrid& grid, const std::vector<double>& values, const char* who,
                const std::string& what) {
  if (values.size() != grid.size()) {
    throw std::invalid_argument(std::string(who) + ": " + what + " has " +
                                std::to_string(values.size()) + " values, the " +
                                std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                                " grid needs " + std::to_string(grid.size()));
  }
}

}  // namespace

namespace {

/// Writes `count` doubles little-endian (as they are on a little-endian host).
void put_doubles(ByteSink& sink, const double* values, std::size_t count) {
  if constexpr (std::endian::native == std::endian::little) {
    sink.write(values, sizeof(double) * count);
  } else {
    std::string bytes;
    bytes.reserve(8 * count);
    for (std::size_t k = 0; k < count; ++k) put_double(bytes, values[k]);
    sink.write(bytes);
  }
}

}  // namespace

void write_npy(ByteSink& sink, const std::vector<std::size_t>& shape,
               const std::vector<const std::vector<double>*>& parts) {
  std::size_t count = 1;
  std::string dims;
  for (const std::size_t n : shape) {
    count *= n;
    dims += std::to_string(n) + ", ";
  }
  std::size_t values = 0;
  for (const std::vector<double>* part : parts) {
    if (part == nullptr) throw std::invalid_argument("write_npy: a part has no values");
    values += part->size();
  }
  if (shape.empty() || count != values) {
    throw std::invalid_argument("npy_array_bytes: the shape holds " + std::to_string(count) +
                                " values, the data " + std::to_string(values));
  }
  if (shape.size() > 1)
    dims.erase(dims.size() - 2);  // (n,) keeps its comma
  else
    dims.erase(dims.size() - 1);
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + dims + "), }";
  // Magic (6) + version (2) + header length (2) = 10 bytes before the header, which is padded
  // with spaces and ends in '\n' so that the data starts at a multiple of 64.
  constexpr std::size_t kPrefix = 10;
  constexpr std::size_t kAlign = 64;
  const std::size_t unpadded = kPrefix + header.size() + 1;
  const std::size_t padded = (unpadded + kAlign - 1) / kAlign * kAlign;
  header.append(padded - unpadded, ' ');
  header.push_back('\n');
  if (header.size() > 0xffffu) throw std::invalid_argument("npy_bytes: header too long");
  std::string out;
  out += "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  put_le(out, header.size(), 2);
  out += header;
  sink.write(out);
  for (const std::vector<double>* part : parts) put_doubles(sink, part->data(), part->size());
}

std::string npy_array_bytes(const std::vector<std::size_t>& shape,
                            const std::vector<double>& values) {
  StringSink sink;
  write_npy(sink, shape, {&values});
  return std::move(sink.text);
}

std::string npy_bytes(const PeriodicGrid& grid, const std::vector<double>& values) {
  check_dimensions(grid, "npy_bytes");
  check_size(grid, values, "npy_bytes", "the field");
  return npy_array_bytes({static_cast<std::size_t>(grid.nx), static_cast<std::size_t>(grid.ny)},
                         values);
}

void write_vti(ByteSink& sink, const PeriodicGrid& grid, int nz, double dz, double z0,
               const std::vector<NamedField>& fields) {
  const char* who = "write_vti";
  check_dimensions(grid, who);
  if (!(std::isfinite(grid.lx) && grid.lx > 0.0 && std::isfinite(grid.ly) && grid.ly > 0.0)) {
    throw std::invalid_argument(std::string(who) + ": cell size " + g17(grid.lx) + " x " +
                                g17(grid.ly) + " must be positive and finite");
  }
  if (nz < 1 || !(dz > 0.0) || !std::isfinite(dz)) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(nz) + " planes spaced " +
                                g17(dz) + " (need >= 1, spacing > 0)");
  }
  const auto nx = static_cast<std::size_t>(grid.nx);
  const auto ny = static_cast<std::size_t>(grid.ny);
  const auto nk = static_cast<std::size_t>(nz);
  const std::size_t count = nx * ny * nk;
  std::set<std::string> names;
  for (const NamedField& field : fields) {
    if (field.name.empty()) {
      throw std::invalid_argument(std::string(who) + ": a field has an empty name");
    }
    if (!names.insert(field.name).second) {
      throw std::invalid_argument(std::string(who) + ": field name '" + field.name +
                                  "' appears twice");
    }
    if (field.values == nullptr) {
      throw std::invalid_argument(std::string(who) + ": field '" + field.name + "' has no values");
    }
    if (field.values->size() != count) {
      throw std::invalid_argument(std::string(who) + ": field '" + field.name + "' has " +
                                  std::to_string(field.values->size()) +
                                  " values, the grid needs " + std::to_string(count));
    }
  }
  const double dx = grid.dx();
  const double dy = grid.dy();
  const std::string extent = "0 " + std::to_string(grid.nx - 1) + " 0 " +
                             std::to_string(grid.ny - 1) + " 0 " + std::to_string(nz - 1);
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out +=
      "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + g17(dx / 2) + " " + g17(dy / 2) +
         " " + g17(z0) + "\" Spacing=\"" + g17(dx) + " " + g17(dy) + " " + g17(dz) + "\">\n";
  out += "    <Piece Extent=\"" + extent + "\">\n";
  if (fields.empty()) {
    out += "      <PointData>\n";
  } else {
    out += "      <PointData Scalars=\"" + xml_escaped(fields.front().name) + "\">\n";
  }
  const std::uint64_t array_bytes = 8 * static_cast<std::uint64_t>(count);
  for (std::size_t f = 0; f < fields.size(); ++f) {
    out += "        <DataArray type=\"Float64\" Name=\"" + xml_escaped(fields[f].name) +
           "\" NumberOfComponents=\"1\" format=\"appended\" offset=\"" +
           std::to_string(f * (8 + array_bytes)) + "\"/>\n";
  }
  out += "      </PointData>\n";
  out += "      <CellData>\n      </CellData>\n";
  out += "    </Piece>\n";
  out += "  </ImageData>\n";
  out += "  <AppendedData encoding=\"raw\">\n   _";
  sink.write(out);
  // Each array: its UInt64 byte count, then the values with x fastest and z slowest (VTK point
  // id i + nx (j + ny k) holds value(i, j, k)), transposed through a buffer of a few rows.
  const std::size_t rows = std::max<std::size_t>(1, std::min<std::size_t>(ny, 32768 / nx + 1));
  std::vector<double> buffer(rows * nx);
  for (const NamedField& field : fields) {
    std::string length;
    put_le(length, array_bytes, 8);
    sink.write(length);
    const std::vector<double>& values = *field.values;
    for (std::size_t k = 0; k < nk; ++k) {
      for (std::size_t j0 = 0; j0 < ny; j0 += rows) {
        const std::size_t j1 = std::min(ny, j0 + rows);
        for (std::size_t i = 0; i < nx; ++i)
          for (std::size_t j = j0; j < j1; ++j)
            buffer[(j - j0) * nx + i] = values[(i * ny + j) * nk + k];
        put_doubles(sink, buffer.data(), (j1 - j0) * nx);
      }
    }
  }
  sink.write(std::string("\n  </AppendedData>\n</VTKFile>\n"));
}

std::string vti_text(const PeriodicGrid& grid, const std::vector<NamedField>& fields, double z) {
  StringSink sink;
  write_vti(sink, grid, 1, std::max(grid.dx(), grid.dy()), z, fields);
  return std::move(sink.text);
}

std::string vti_volume_text(const PeriodicGrid& grid, int nz, double dz,
                            const std::vector<NamedField>& fields) {
  StringSink sink;
  write_vti(sink, grid, nz, dz, 0.0, fields);
  return std::move(sink.text);
}

}  // namespace pericontact
