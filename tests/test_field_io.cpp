/// Field files: the .npy bytes follow NumPy's format 1.0 byte for byte, and both files read
/// back with the real readers (numpy.load and VTK's vtkXMLImageDataReader, through
/// tests/read_fields.py) give every value at the right (i, j): the fields encode their own
/// indices, so a transposed or shifted layout cannot pass.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/io/field_io.hpp"

namespace pericontact {
namespace {

namespace fs = std::filesystem;

// A non-square grid with nx != ny and dx != dy: dx = 0.4, dy = 0.5.
constexpr int kNx = 5;
constexpr int kNy = 3;
constexpr double kLx = 2.0;
constexpr double kLy = 1.5;

PeriodicGrid test_grid() {
  PeriodicGrid grid;
  grid.lx = kLx;
  grid.ly = kLy;
  grid.nx = kNx;
  grid.ny = kNy;
  return grid;
}

// Index-encoding fields (all values exact in binary, so they must round-trip exactly).
double pressure_at(int i, int j) { return 100.0 * i + j + 0.25; }
double gap_at(int i, int j) { return -0.5 * i + 0.125 * j * j - 3.0; }

std::vector<double> sample(double (*f)(int, int)) {
  std::vector<double> values(static_cast<std::size_t>(kNx) * kNy);
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNy; ++j) values[static_cast<std::size_t>(i) * kNy + j] = f(i, j);
  }
  return values;
}

std::uint64_t read_le(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int b = 0; b < count; ++b) {
    value |= std::uint64_t{static_cast<unsigned char>(bytes.at(at + b))} << (8 * b);
  }
  return value;
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The lines of read_fields.py's output, keyed by their first word.
using Facts = std::multimap<std::string, std::vector<std::string>>;

Facts parse_facts(const std::string& output) {
  Facts facts;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    std::vector<std::string> rest;
    for (std::string word; words >> word;) rest.push_back(word);
    facts.emplace(key, rest);
  }
  return facts;
}

/// The single line with `key`, or a test failure.
std::vector<std::string> one(const Facts& facts, const std::string& key) {
  EXPECT_EQ(facts.count(key), 1u) << "fact '" << key << "'";
  const auto it = facts.find(key);
  return it == facts.end() ? std::vector<std::string>{} : it->second;
}

double number(const std::string& word) {
  char* end = nullptr;
  const double value = std::strtod(word.c_str(), &end);
  EXPECT_TRUE(end != word.c_str() && *end == '\0') << "not a number: '" << word << "'";
  return value;
}

class FieldIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    folder_ = fs::temp_directory_path() /
              ("pericontact_field_io_" + std::to_string(random()) + std::to_string(random()));
    ASSERT_FALSE(fs::exists(folder_));
    ASSERT_TRUE(fs::create_directories(folder_));
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }

  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path path = folder_ / name;
    std::ofstream out(path, std::ios::binary);
    out << content;
    EXPECT_TRUE(out.good()) << path;
    return path;
  }

  /// Runs read_fields.py with PERICONTACT_PYTHON; returns its combined output and exit code.
  std::pair<int, std::string> read_back(const fs::path& npy, const fs::path& vti) const {
    const std::string script = std::string(PERICONTACT_SOURCE_DIR) + "/tests/read_fields.py";
    const std::string command = quoted(PERICONTACT_PYTHON) + " " + quoted(script) + " " +
                                quoted(npy.string()) + " " + quoted(vti.string()) + " 2>&1";
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return {-1, "popen failed for: " + command};
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
      output.append(buffer, n);
    }
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  }

  fs::path folder_;
};

TEST_F(FieldIoTest, NpyBytesFollowFormatOnePointZero) {
  const PeriodicGrid grid = test_grid();
  const std::vector<double> values = sample(pressure_at);
  const std::string bytes = npy_bytes(grid, values);

  ASSERT_GE(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 6), std::string("\x93NUMPY"));
  EXPECT_EQ(bytes[6], '\x01');
  EXPECT_EQ(bytes[7], '\x00');
  const std::size_t header_length = read_le(bytes, 8, 2);
  const std::size_t preamble = 10 + header_length;
  EXPECT_EQ(preamble % 64, 0u) << "preamble of " << preamble << " bytes";
  ASSERT_EQ(bytes.size(), preamble + 8 * grid.size());

  const std::string header = bytes.substr(10, header_length);
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (5, 3), }";
  EXPECT_EQ(header.substr(0, dict.size()), dict);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(header.find_first_not_of(' ', dict.size()), header.size() - 1)
      << "padding must be spaces: '" << header << "'";

  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNy; ++j) {
      const std::uint64_t bits = read_le(bytes, preamble + 8 * (i * kNy + j), 8);
      double value = 0.0;
      std::memcpy(&value, &bits, sizeof value);
      EXPECT_EQ(value, pressure_at(i, j)) << "(" << i << ", " << j << ")";
    }
  }
}

TEST_F(FieldIoTest, VtiAppendedDataIsEachArraysCountThenItsValuesXFastest) {
  // A 2 x 3 grid with two fields: the appended section holds, for each field, the UInt64 byte
  // count 48 and then the six values in VTK's order (x fastest), at the offsets the DataArray
  // elements give.
  PeriodicGrid grid{1.0, 1.5, 2, 3};
  const std::vector<double> a = {0.0, 1.0, 2.0, 10.0, 11.0, 12.0};  // a(i, j) = 10 i + j
  const std::vector<double> b = {-1.0, -2.0, -3.0, -4.0, -5.0, -6.0};
  const std::string text = vti_text(grid, {{"a", &a}, {"b", &b}});
  EXPECT_NE(text.find("format=\"appended\" offset=\"0\""), std::string::npos) << text;
  EXPECT_NE(text.find("format=\"appended\" offset=\"56\""), std::string::npos) << text;
  EXPECT_NE(text.find("WholeExtent=\"0 1 0 2 0 0\""), std::string::npos) << text;
  const std::string marker = "<AppendedData encoding=\"raw\">\n   _";
  const std::size_t start = text.find(marker);
  ASSERT_NE(start, std::string::npos) << text;
  const std::size_t data = start + marker.size();
  ASSERT_GE(text.size(), data + 2 * 56);
  EXPECT_EQ(read_le(text, data, 8), 48u);
  EXPECT_EQ(read_le(text, data + 56, 8), 48u);
  const auto value = [&](std::size_t at) {
    const std::uint64_t bits = read_le(text, at, 8);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  };
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) {
      const std::size_t id = static_cast<std::size_t>(i + 2 * j);  // VTK point id
      EXPECT_EQ(value(data + 8 + 8 * id), a[static_cast<std::size_t>(i * 3 + j)]);
      EXPECT_EQ(value(data + 56 + 8 + 8 * id), b[static_cast<std::size_t>(i * 3 + j)]);
    }
  }
  EXPECT_EQ(text.substr(data + 2 * 56), "\n  </AppendedData>\n</VTKFile>\n");
}

TEST_F(FieldIoTest, NumpyAndVtkReadTheValuesBackAtTheirIndices) {
  const PeriodicGrid grid = test_grid();
  const std::vector<double> pressure = sample(pressure_at);
  const std::vector<double> gap = sample(gap_at);
  const fs::path npy = write("pressure.npy", npy_bytes(grid, pressure));
  const fs::path vti =
      write("fields.vti", vti_text(grid, {{"pressure", &pressure}, {"gap", &gap}}));

  const auto [status, output] = read_back(npy, vti);
  if (status == 3 || output.find("import_error") != std::string::npos) {
    FAIL() << PERICONTACT_PYTHON
           << " cannot import numpy/vtk, which this test needs (install python3-numpy and "
              "python3-vtk9, or set PERICONTACT_PYTHON):\n"
           << output;
  }
  ASSERT_EQ(status, 0) << "read_fields.py failed:\n" << output;
  const Facts facts = parse_facts(output);
  ASSERT_EQ(facts.count("done"), 1u) << output;

  // numpy.load: shape (nx, ny), little-endian float64, C order, value(i, j) at [i, j].
  EXPECT_EQ(one(facts, "npy_shape"), (std::vector<std::string>{"5", "3"}));
  EXPECT_EQ(one(facts, "npy_dtype"), (std::vector<std::string>{"<f8"}));
  EXPECT_EQ(one(facts, "npy_fortran"), (std::vector<std::string>{"0"}));
  int npy_values = 0;
  for (auto [it, end] = facts.equal_range("npy_value"); it != end; ++it, ++npy_values) {
    const auto& w = it->second;
    ASSERT_EQ(w.size(), 3u);
    const int i = std::stoi(w[0]);
    const int j = std::stoi(w[1]);
    EXPECT_EQ(number(w[2]), pressure_at(i, j)) << "npy (" << i << ", " << j << ")";
  }
  EXPECT_EQ(npy_values, kNx * kNy);

  // VTK: the image geometry of the pixel centres.
  EXPECT_EQ(one(facts, "vti_dims"), (std::vector<std::string>{"5", "3", "1"}));
  const double dx = kLx / kNx;
  const double dy = kLy / kNy;
  const auto origin = one(facts, "vti_origin");
  ASSERT_EQ(origin.size(), 3u);
  EXPECT_DOUBLE_EQ(number(origin[0]), 0.2);
  EXPECT_DOUBLE_EQ(number(origin[1]), 0.25);
  EXPECT_EQ(number(origin[2]), 0.0);
  const auto spacing = one(facts, "vti_spacing");
  ASSERT_EQ(spacing.size(), 3u);
  EXPECT_DOUBLE_EQ(number(spacing[0]), 0.4);
  EXPECT_DOUBLE_EQ(number(spacing[1]), 0.5);
  EXPECT_DOUBLE_EQ(number(spacing[2]), 0.5);
  EXPECT_EQ(one(facts, "vti_arrays"), (std::vector<std::string>{"pressure", "gap"}));
  EXPECT_EQ(one(facts, "vti_scalars"), (std::vector<std::string>{"pressure"}));
  int tuples_lines = 0;
  for (auto [it, end] = facts.equal_range("vti_tuples"); it != end; ++it, ++tuples_lines) {
    ASSERT_EQ(it->second.size(), 3u);
    EXPECT_EQ(it->second[1], "15") << it->second[0];
    EXPECT_EQ(it->second[2], "1") << it->second[0];
  }
  EXPECT_EQ(tuples_lines, 2);

  // VTK's point id of (i, j) is i + nx j, and the point sits at the pixel centre.
  int points = 0;
  for (auto [it, end] = facts.equal_range("vti_point"); it != end; ++it, ++points) {
    const auto& w = it->second;
    ASSERT_EQ(w.size(), 6u);
    const int i = std::stoi(w[0]);
    const int j = std::stoi(w[1]);
    EXPECT_EQ(std::stoi(w[2]), i + kNx * j);
    EXPECT_NEAR(number(w[3]), (i + 0.5) * dx, 1e-12) << "x of (" << i << ", " << j << ")";
    EXPECT_NEAR(number(w[4]), (j + 0.5) * dy, 1e-12) << "y of (" << i << ", " << j << ")";
    EXPECT_EQ(number(w[5]), 0.0);
  }
  EXPECT_EQ(points, kNx * kNy);

  // The values at point id i + nx j are the index-encoding formulas at (i, j).
  std::map<std::string, int> seen;
  for (auto [it, end] = facts.equal_range("vti_value"); it != end; ++it) {
    const auto& w = it->second;
    ASSERT_EQ(w.size(), 4u);
    const int i = std::stoi(w[1]);
    const int j = std::stoi(w[2]);
    ASSERT_TRUE(w[0] == "pressure" || w[0] == "gap") << w[0];
    const double expected = w[0] == "pressure" ? pressure_at(i, j) : gap_at(i, j);
    EXPECT_EQ(number(w[3]), expected) << w[0] << " (" << i << ", " << j << ")";
    ++seen[w[0]];
  }
  EXPECT_EQ(seen["pressure"], kNx * kNy);
  EXPECT_EQ(seen["gap"], kNx * kNy);
}

TEST_F(FieldIoTest, BadFieldsAreRejected) {
  const PeriodicGrid grid = test_grid();
  const std::vector<double> good = sample(pressure_at);
  const std::vector<double> short_field(grid.size() - 1, 1.0);
  const std::vector<double> long_field(grid.size() + 1, 1.0);

  EXPECT_THROW(npy_bytes(grid, short_field), std::invalid_argument);
  EXPECT_THROW(npy_bytes(grid, long_field), std::invalid_argument);
  EXPECT_THROW(npy_bytes(grid, {}), std::invalid_argument);

  EXPECT_THROW(vti_text(grid, {{"p", &good}, {"q", &short_field}}), std::invalid_argument);
  EXPECT_THROW(vti_text(grid, {{"p", &long_field}}), std::invalid_argument);
  EXPECT_THROW(vti_text(grid, {{"p", nullptr}}), std::invalid_argument);
  EXPECT_THROW(vti_text(grid, {{"", &good}}), std::invalid_argument);
  EXPECT_THROW(vti_text(grid, {{"p", &good}, {"p", &good}}), std::invalid_argument);
  EXPECT_NO_THROW(vti_text(grid, {{"p", &good}, {"q", &good}}));
}

}  // namespace
}  // namespace pericontact
