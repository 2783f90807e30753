#pragma once
/// A family of cases: a case's tables changed by the command line's `--set KEY=VALUE` settings,
/// one case per combination of the values listed with commas (`--set lattice.pitch=1,0.5`),
/// each with the sub-folder of the output folder its files go into.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/io/case_reader.hpp"

namespace pericontact {

/// One `--set`: a dotted key and its values as written (one value, or a list: one run each).
struct CaseSetting {
  std::string key;
  std::vector<std::string> values;
};

/// `text` split at the commas outside brackets and quoted strings, each value trimmed:
/// "0.25, 0.5" gives two values, "[256, 448]" and "\"a,b\"" one. A quote opens a string only at
/// the start of a value or inside brackets (an apostrophe in a bare word is a letter); a
/// backslash escapes the next character inside "...".
std::vector<std::string> split_case_values(const std::string& text);

/// "KEY=VALUE[,VALUE...]" as a setting. Throws InputError (key "--set", or the key itself for
/// an empty value).
CaseSetting parse_case_setting(const std::string& text);

/// One case of a family.
struct CaseRun {
  CaseTables tables;                     ///< the case's tables with the run's settings applied
  std::string label;                     ///< "lattice.pitch=0.5" (empty for a single case)
  std::vector<std::string> assignments;  ///< every KEY=VALUE applied, in order
  std::string folder;  ///< its sub-folder of the output folder, '/'-separated (empty: the folder)
  /// The keys listed with several values and this run's value of each (as written), in order.
  std::vector<std::pair<std::string, std::string>> varied = {};
};

/// The most runs one family may have.
inline constexpr std::size_t kMaxFamilyRuns = 10000;

/// The cases of a command line, every one read and checked.
struct CaseFamily {
  std::vector<CaseRun> runs;  ///< in order, the last setting's values varying fastest
  /// The case itself where there is one run (a family's runs are read again when they run, so
  /// that only one run's surface is held at a time).
  std::optional<Case> single;
};

/// The runs of `tables` under `sets` ("KEY=VALUE[,VALUE...]", in order; a later single value
/// replaces an earlier one). Each run is read and checked (by read_case, then by `check`, the
/// command's own demands) before this returns, so a bad key or value is refused before anything
/// runs. Throws InputError naming the key (and the run, in a family).
CaseFamily case_family(const CaseTables& tables, const std::vector<std::string>& sets,
                       const std::string& base_dir, const std::string& source,
                       const std::function<void(const Case&)>& check = {});

/// Reads a run's case as read_case does, its settings recorded under resolved["set"].
Case read_run(const CaseRun& run, const std::string& base_dir, const std::string& source);

}  // namespace pericontact
