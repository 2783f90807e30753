#include "pericontact/io/height_map_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "numeric_table.hpp"
#include "pericontact/error.hpp"

namespace pericontact {
namespace {
[[noreturn]] void bad_file(const std::string& key, const std::string& path,
                           const std::string& why) {
  throw InputError(key, "\"" + path + "\"", why);
}

/// Parses the header dictionary of a .npy file.
struct NpyHeader {
  std::string descr;
  bool fortran = false;
  std::vector<long> shape;
};

NpyHeader parse_npy_header(const std::string& text, const std::string& key,
                           const std::string& path) {
  NpyHeader header;
  const auto value_of = [&](const std::string& name) -> std::string {
    const std::size_t at = text.find("'" + name + "'");
    if (at == std::string::npos) bad_file(key, path, "the .npy header has no '" + name + "'");
    const std::size_t colon = text.find(':', at);
    return text.substr(colon + 1);
  };
  {
    std::string rest = value_of("descr");
    const std::size_t q1 = rest.find('\'');
    const std::size_t q2 = rest.find('\'', q1 + 1);
    header.descr = rest.substr(q1 + 1, q2 - q1 - 1);
  }
  {
    std::string rest = value_of("fortran_order");
    const std::size_t first = rest.find_first_not_of(' ');
    header.fortran = rest.compare(first, 4, "True") == 0;
  }
  {
    std::string rest = value_of("shape");
    const std::size_t open = rest.find('(');
    const std::size_t close = rest.find(')');
    std::stringstream dims(rest.substr(open + 1, close - open - 1));
    std::string item;
    while (std::getline(dims, item, ',')) {
      if (item.find_first_not_of(" ") == std::string::npos) continue;
      header.shape.push_back(std::stol(item));
    }
  }
  return header;
}

template <class T>
void convert(const std::vector<char>& raw, std::vector<double>& out) {
  const std::size_t count = raw.size() / sizeof(T);
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    T value;
    std::memcpy(&value, raw.data() + i * sizeof(T), sizeof(T));
    out[i] = static_cast<double>(value);
  }
}

void read_npy(const std::string& path, const std::string& key, int& nx, int& ny,
              std::vector<double>& values) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_file(key, path, "cannot be opened");
  char magic[8];
  in.read(magic, 8);
  if (!in || std::memcmp(magic, "\x93NUMPY", 6) != 0) {
    bad_file(key, path, "is not a .npy file (no \\x93NUMPY signature)");
  }
  const int major = static_cast<unsigned char>(magic[6]);
  std::uint32_t header_length = 0;
  if (major == 1) {
    unsigned char bytes[2];
    in.read(reinterpret_cast<char*>(bytes), 2);
    header_length = bytes[0] | (bytes[1] << 8);
  } else {
    unsigned char bytes[4];
    in.read(reinterpret_cast<char*>(bytes), 4);
    header_length = bytes[0] | (bytes[1] << 8) | (bytes[2] << 16) | (std::uint32_t(bytes[3]) << 24);
  }
  // Nothing is allocated for more than the file holds (a header's length and a shape are the
  // file's own claims).
  std::error_code size_error;
  const auto file_size = std::filesystem::file_size(path, size_error);
  const std::uintmax_t after_length = major == 1 ? 10 : 12;
  if (size_error || header_length > file_size - std::min<std::uintmax_t>(file_size, after_length))
    bad_file(key, path,
             "ends inside its .npy header (the header claims " + std::to_string(header_length) +
                 " bytes)");
  std::string header_text(header_length, ' ');
  in.read(header_text.data(), header_length);
  if (!in) bad_file(key, path, "ends inside its .npy header");
  NpyHeader header;
  try {
    header = parse_npy_header(header_text, key, path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    bad_file(key, path, "has a malformed .npy header: " + header_text);
  }
  if (header.shape.size() != 2) {
    bad_file(key, path,
             "must hold a 2-D array (nx, ny); its shape has " +
                 std::to_string(header.shape.size()) + " dimensions");
  }
  if (!grid_shape_allowed(header.shape[0], header.shape[1], 2, 1)) {
    bad_file(key, path,
             "shape (" + std::to_string(header.shape[0]) + ", " + std::to_string(header.shape[1]) +
                 ") is outside 2 ... 16384 by 1 ... 16384 pixels");
  }
  const std::string& d = header.descr;
  if (d.size() < 3 || d[0] == '>') {
    bad_file(key, path,
             "dtype '" + d +
                 "' is not supported (little-endian float64, float32, "
                 "int64 or int32)");
  }
  const std::string kind = d.substr(1);
  const std::size_t count = static_cast<std::size_t>(header.shape[0] * header.shape[1]);
  std::size_t item = 0;
  if (kind == "f8" || kind == "i8") item = 8;
  if (kind == "f4" || kind == "i4") item = 4;
  if (item == 0) {
    bad_file(key, path, "dtype '" + d + "' is not supported (float64, float32, int64, int32)");
  }
  if (count * item > file_size - std::min<std::uintmax_t>(file_size, after_length + header_length))
    bad_file(key, path, "holds fewer values than its shape says");
  std::vector<char> raw(count * item);
  in.read(raw.data(), static_cast<std::streamsize>(raw.size()));
  if (!in) bad_file(key, path, "holds fewer values than its shape says");
  std::vector<double> flat;
  if (kind == "f8") convert<double>(raw, flat);
  if (kind == "f4") convert<float>(raw, flat);
  if (kind == "i8") convert<std::int64_t>(raw, flat);
  if (kind == "i4") convert<std::int32_t>(raw, flat);
  nx = static_cast<int>(header.shape[0]);
  ny = static_cast<int>(header.shape[1]);
  values.resize(count);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const std::size_t from = header.fortran ? static_cast<std::size_t>(j) * nx + i
                                              : static_cast<std::size_t>(i) * ny + j;
      values[static_cast<std::size_t>(i) * ny + j] = flat[from];
    }
  }
}

void read_csv(const std::string& path, const std::string& key, int& nx, int& ny,
              std::vector<double>& values) {
  const std::vector<NumericRow> rows = read_numeric_rows(path, key, "\"" + path + "\"", false);
  if (rows.size() < 2 || rows.front().values.empty()) {
    bad_file(key, path, "needs at least 2 rows (x) of at least 1 value (y)");
  }
  const std::size_t columns = rows.front().values.size();
  if (!grid_shape_allowed(static_cast<std::int64_t>(rows.size()),
                          static_cast<std::int64_t>(columns), 0, 0)) {
    bad_file(key, path, "holds more than 16384 rows or columns");
  }
  values.clear();
  for (const NumericRow& row : rows) {
    if (row.values.size() != columns) {
      bad_file(key, path,
               "line " + std::to_string(row.line) + " has " + std::to_string(row.values.size()) +
                   " values, the first row " + std::to_string(columns) +
                   " (every row is one x index and holds ny values)");
    }
    values.insert(values.end(), row.values.begin(), row.values.end());
  }
  nx = static_cast<int>(rows.size());
  ny = static_cast<int>(columns);
}

}  // namespace

HeightMap read_height_map(const std::string& path, double lx, double ly, const std::string& key) {
  HeightMap map;
  std::vector<double> values;
  int nx = 0, ny = 0;
  const bool npy = path.size() >= 4 && path.substr(path.size() - 4) == ".npy";
  if (npy) {
    read_npy(path, key, nx, ny, values);
  } else {
    read_csv(path, key, nx, ny, values);
  }
  // NaN marks no surface at all (outside a flat punch, as pericontact writes height.npy):
  // such pixels are filled far above the rest, where the surface never reaches.
  double top = -std::numeric_limits<double>::infinity(), bottom = -top;
  std::size_t missing = 0;
  for (const double v : values) {
    if (std::isnan(v)) {
      ++missing;
      continue;
    }
    if (!std::isfinite(v)) bad_file(key, path, "holds a value that is infinite");
    top = std::max(top, v);
    bottom = std::min(bottom, v);
  }
  if (missing == values.size()) bad_file(key, path, "holds no height at all (every value is nan)");
  // Heights that span many cell sizes are slopes far outside half-space theory, and their
  // rounding (1e-16 of the span) reaches the elastic displacements of the smallest loads.
  const double cell = std::max(lx, ly);
  if (!(top - bottom <= kMaxHeightSpan * cell))
    bad_file(key, path,
             "spans " + format_value(top - bottom, 3) + " in height, more than " +
                 format_value(kMaxHeightSpan) + " times the cell's longer side " +
                 format_value(cell) +
                 ": the arithmetic cannot resolve the contact of so steep a surface (check the "
                 "units of surface.size and of the heights)");
  map.grid = {lx, ly, nx, ny};
  map.height.resize(values.size());
  const double filler = 2.0 * (top - bottom) + 10.0 * std::hypot(lx, ly);
  if (missing > 0) map.unreachable = 0.5 * filler + 0.5 * (top - bottom);
  for (std::size_t k = 0; k < values.size(); ++k)
    map.height[k] = std::isnan(values[k]) ? filler : top - values[k];
  return map;
}

}  // namespace pericontact
