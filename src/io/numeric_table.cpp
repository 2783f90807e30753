#include "numeric_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

#include "pericontact/error.hpp"

namespace pericontact {
namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

/// Cells of one line: split at commas and semicolons (keeping empty cells), each part split
/// again at runs of whitespace.
std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  const auto split_blanks = [&](const std::string& part, bool keep_empty) {
    std::size_t at = 0;
    bool any = false;
    while (at < part.size()) {
      const std::size_t begin = part.find_first_not_of(" \t\r", at);
      if (begin == std::string::npos) break;
      const std::size_t end = part.find_first_of(" \t\r", begin);
      cells.push_back(part.substr(begin, end == std::string::npos ? end : end - begin));
      any = true;
      at = end == std::string::npos ? part.size() : end;
    }
    if (!any && keep_empty) cells.emplace_back();
  };
  const bool delimited = line.find_first_of(",;") != std::string::npos;
  if (!delimited) {
    split_blanks(line, false);
    return cells;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find_first_of(",;", begin);
    split_blanks(line.substr(begin, end == std::string::npos ? end : end - begin), true);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return cells;
}

std::optional<double> parse_number(const std::string& cell) {
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::vector<NumericRow> read_numeric_rows(const std::filesystem::path& path, const std::string& key,
                                          const std::string& value, bool header) {
  std::ifstream in(path);
  if (!in || std::filesystem::is_directory(path)) {
    throw InputError(key, value, "cannot open " + path.string());
  }
  std::vector<NumericRow> rows;
  std::string line;
  int line_number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::vector<std::string> cells = split_cells(content);
    NumericRow row{line_number, {}};
    std::optional<std::size_t> bad_cell;
    for (std::size_t k = 0; k < cells.size() && !bad_cell; ++k) {
      if (const auto number = parse_number(cells[k])) {
        row.values.push_back(*number);
      } else {
        bad_cell = k;
      }
    }
    const bool skip_header = bad_cell && first_content && header;  // e.g. "r,f"
    first_content = false;
    if (skip_header) continue;
    if (bad_cell) {
      throw InputError(key, value,
                       "line " + std::to_string(line_number) + " of " + path.string() +
                           ", column " + std::to_string(*bad_cell + 1) + ": '" + cells[*bad_cell] +
                           "' is not a number");
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace pericontact
