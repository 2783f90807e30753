#pragma once
/// Text tables of numbers (profile tables, height maps): one reader for every CSV input.
#include <filesystem>
#include <string>
#include <vector>

namespace pericontact {

/// One line of numbers of a text table, with its line number in the file (from 1).
struct NumericRow {
  int line = 0;
  std::vector<double> values;
};

/// The rows of numbers of a text file. Cells are separated by commas or semicolons (then an
/// empty cell is an error) and by whitespace; blank lines and lines starting with '#' are
/// skipped; with `header`, a first line that is not all numbers is skipped as column names.
/// Throws InputError(key, value, ...) naming the path, the line and the column of a cell that
/// is not a finite number, or that the file cannot be opened.
std::vector<NumericRow> read_numeric_rows(const std::filesystem::path& path, const std::string& key,
                                          const std::string& value, bool header);

}  // namespace pericontact
