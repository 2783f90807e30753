/// Grid fields on disk: NumPy .npy (format 1.0) and VTK XML ImageData (.vti, inline binary).
///
/// Both writers produce the bytes explicitly (little-endian regardless of the host), so the
/// output is the same on every platform.
#include "pericontact/io/field_io.hpp"

#include <algorithm>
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
void put_double(std::string& out, double value) {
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

/// Standard base64 (RFC 4648 alphabet, '=' padding, no line breaks).
std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 3 <= bytes.size(); k += 3) {
    const std::uint32_t triple = (std::uint32_t{static_cast<unsigned char>(bytes[k])} << 16) |
                                 (std::uint32_t{static_cast<unsigned char>(bytes[k + 1])} << 8) |
                                 std::uint32_t{static_cast<unsigned char>(bytes[k + 2])};
    out.push_back(kAlphabet[(triple >> 18) & 0x3f]);
    out.push_back(kAlphabet[(triple >> 12) & 0x3f]);
    out.push_back(kAlphabet[(triple >> 6) & 0x3f]);
    out.push_back(kAlphabet[triple & 0x3f]);
  }
  const std::size_t rest = bytes.size() - k;
  if (rest > 0) {
    std::uint32_t triple = std::uint32_t{static_cast<unsigned char>(bytes[k])} << 16;
    if (rest == 2) triple |= std::uint32_t{static_cast<unsigned char>(bytes[k + 1])} << 8;
    out.push_back(kAlphabet[(triple >> 18) & 0x3f]);
    out.push_back(kAlphabet[(triple >> 12) & 0x3f]);
    out.push_back(rest == 2 ? kAlphabet[(triple >> 6) & 0x3f] : '=');
    out.push_back('=');
  }
  return out;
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

std::string npy_array_bytes(const std::vector<std::size_t>& shape,
                            const std::vector<double>& values) {
  std::size_t count = 1;
  std::string dims;
  for (const std::size_t n : shape) {
    count *= n;
    dims += std::to_string(n) + ", ";
  }
  if (shape.empty() || count != values.size()) {
    throw std::invalid_argument("npy_array_bytes: the shape holds " + std::to_string(count) +
                                " values, the data " + std::to_string(values.size()));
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
  out.reserve(padded + 8 * values.size());
  out += "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  put_le(out, header.size(), 2);
  out += header;
  for (const double v : values) put_double(out, v);
  return out;
}

std::string npy_bytes(const PeriodicGrid& grid, const std::vector<double>& values) {
  check_dimensions(grid, "npy_bytes");
  check_size(grid, values, "npy_bytes", "the field");
  return npy_array_bytes({static_cast<std::size_t>(grid.nx), static_cast<std::size_t>(grid.ny)},
                         values);
}

namespace {

/// The .vti text for fields on nx x ny x nz points, value(i, j, k) = values[(i ny + j) nz + k].
std::string image_data(const PeriodicGrid& grid, int nz, double dz, double z0,
                       const std::vector<NamedField>& fields, const char* who) {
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
    if (field.values->size() != nx * ny * nk) {
      throw std::invalid_argument(std::string(who) + ": field '" + field.name + "' has " +
                                  std::to_string(field.values->size()) +
                                  " values, the grid needs " + std::to_string(nx * ny * nk));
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
  for (const NamedField& field : fields) {
    const std::vector<double>& values = *field.values;
    // One base64 stream: the UInt64 byte count, then the values with x fastest and z slowest
    // (VTK point id i + nx (j + ny k) holds value(i, j, k)).
    std::string raw;
    raw.reserve(8 + 8 * values.size());
    put_le(raw, 8 * static_cast<std::uint64_t>(values.size()), 8);
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) put_double(raw, values[(i * ny + j) * nk + k]);
    out += "        <DataArray type=\"Float64\" Name=\"" + xml_escaped(field.name) +
           "\" NumberOfComponents=\"1\" format=\"binary\">\n";
    out += "          " + base64(raw) + "\n";
    out += "        </DataArray>\n";
  }
  out += "      </PointData>\n";
  out += "      <CellData>\n      </CellData>\n";
  out += "    </Piece>\n";
  out += "  </ImageData>\n";
  out += "</VTKFile>\n";
  return out;
}

}  // namespace

std::string vti_text(const PeriodicGrid& grid, const std::vector<NamedField>& fields, double z) {
  return image_data(grid, 1, std::max(grid.dx(), grid.dy()), z, fields, "vti_text");
}

std::string vti_volume_text(const PeriodicGrid& grid, int nz, double dz,
                            const std::vector<NamedField>& fields) {
  return image_data(grid, nz, dz, 0.0, fields, "vti_volume_text");
}

}  // namespace pericontact
