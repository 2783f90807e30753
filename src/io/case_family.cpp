/// Families of cases from `--set` settings (docs/input.md, "Changing keys on the command line").
#include "pericontact/io/case_family.hpp"

#include <cctype>
#include <filesystem>
#include <string_view>
#include <utility>

#include "pericontact/error.hpp"

namespace pericontact {
namespace {

namespace fs = std::filesystem;

/// `text` without leading and trailing blanks.
std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

/// A folder name from "key=value": quotes dropped, the characters a path should not hold
/// (separators, blanks, controls) replaced by '_'.
std::string folder_name(const std::string& assignment) {
  std::string out;
  for (const char c : assignment) {
    if (c == '"' || c == '\'') continue;
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) != 0 ||
                       std::string_view("=.,+-_[]()").find(c) != std::string_view::npos;
    out += plain ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<std::string> split_case_values(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  bool escaped = false;
  for (const char c : text) {
    if (quote != 0) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\' && quote == '"') {
        escaped = true;
      } else if (c == quote) {
        quote = 0;
      }
    } else if ((c == '"' || c == '\'') && (depth > 0 || trimmed(out.back()).empty())) {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  for (std::string& value : out) value = trimmed(value);
  return out;
}

CaseSetting parse_case_setting(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "\"" + text + "\"",
                     "KEY=VALUE with a dotted key of the case file, e.g. --set lattice.pitch=0.2 "
                     "or --set lattice.pitch=0.25,0.5,1 (one run per value)");
  CaseSetting setting{trimmed(text.substr(0, eq)), split_case_values(text.substr(eq + 1))};
  for (const std::string& v : setting.values)
    if (v.empty())
      throw InputError(setting.key, "\"" + text.substr(eq + 1) + "\"",
                       "--set needs a value after '=' (and between commas)");
  return setting;
}

Case read_run(const CaseRun& run, const std::string& base_dir, const std::string& source) {
  Case input = read_case(run.tables, base_dir, source);
  if (!run.assignments.empty()) input.resolved["set"] = run.assignments;
  return input;
}

CaseFamily case_family(const CaseTables& tables, const std::vector<std::string>& sets,
                       const std::string& base_dir, const std::string& source,
                       const std::function<void(const Case&)>& check) {
  std::vector<CaseSetting> settings;
  for (const std::string& text : sets) {
    CaseSetting setting = parse_case_setting(text);
    for (const CaseSetting& earlier : settings)
      if (earlier.key == setting.key && (earlier.values.size() > 1 || setting.values.size() > 1))
        throw InputError(setting.key, "given twice",
                         "a key with a list of values (one run each) may be set once");
    settings.push_back(std::move(setting));
  }
  // Every combination, the last setting varying fastest.
  std::size_t combinations = 1;
  for (const CaseSetting& s : settings) combinations *= s.values.size();
  if (combinations > kMaxFamilyRuns)
    throw InputError("--set", std::to_string(combinations) + " combinations",
                     "at most " + std::to_string(kMaxFamilyRuns) + " runs in one command");
  CaseFamily family;
  for (std::size_t c = 0; c < combinations; ++c) {
    CaseRun run{tables, "", {}, ""};
    fs::path folder;
    std::size_t rest = c, stride = combinations;
    for (const CaseSetting& s : settings) {
      stride /= s.values.size();
      const std::string& value = s.values[rest / stride];
      rest %= stride;
      set_case_key(run.tables, s.key, parse_case_value(value));
      const std::string assignment = s.key + "=" + value;
      run.assignments.push_back(assignment);
      if (s.values.size() > 1) {
        run.label += (run.label.empty() ? "" : " ") + assignment;
        folder /= folder_name(assignment);
      }
    }
    run.folder = folder.generic_string();
    // Each run is read (and so checked) now; a family's cases are read again when they run.
    Case input = read_run(run, base_dir, source);
    if (check) {
      try {
        check(input);
      } catch (const InputError& error) {
        if (run.label.empty()) throw;
        throw InputError(error.key(), error.value(), error.allowed() + " (run " + run.label + ")");
      }
    }
    if (combinations == 1) family.single = std::move(input);
    family.runs.push_back(std::move(run));
  }
  // Each run its own folder: two values that name one folder would overwrite each other.
  for (std::size_t a = 0; a < family.runs.size(); ++a) {
    const CaseRun& run = family.runs[a];
    for (std::size_t b = 0; b < a; ++b)
      if (run.folder == family.runs[b].folder)
        throw InputError(
            "--set", "\"" + run.label + "\"",
            "two runs would share the folder " + run.folder + ": give each value once");
    if (fs::path(run.folder).filename().string().size() > 200)
      throw InputError("--set", "\"" + run.label.substr(0, 60) + "...\"",
                       "the run's folder name would be longer than 200 characters");
  }
  return family;
}

}  // namespace pericontact
