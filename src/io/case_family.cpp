/// Families of cases from `--set` settings (docs/input.md, "Changing keys on the command line").
#include "pericontact/io/case_family.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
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

/// Whether setting one key can change what setting the other does: the same key, a table and
/// a key inside it, two quantities of [load] (one replaces the other), two names of one key.
bool overlapping(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto inside = [](const std::string& key, const std::string& table) {
    return key.size() > table.size() && key.compare(0, table.size(), table) == 0 &&
           (key[table.size()] == '.' || key[table.size()] == '[');
  };
  if (inside(a, b) || inside(b, a)) return true;
  const auto load = [](const std::string& key) {
    const std::vector<std::string>& names = load_quantity_names();
    return key.rfind("load.", 0) == 0 &&
           std::find(names.begin(), names.end(), key.substr(5)) != names.end();
  };
  if (load(a) && load(b)) return true;
  const auto poisson = [](const std::string& key) {
    return key == "material.halfspace_nu" || key == "material.halfspace_poisson";
  };
  return poisson(a) && poisson(b);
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
  // Case files are UTF-8 (TOML), and so are the JSON files a run writes its input into.
  if (!valid_utf8(text))
    throw InputError(valid_utf8(setting.key) ? setting.key : "--set", "\"" + text + "\"",
                     "must be UTF-8 text (it holds bytes of another encoding)");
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
    setting.key = canonical_case_key(setting.key);
    if (setting.values.size() > 1) {
      // Each value as the case reads it (1, 1.0 and 1e0 are one number).
      std::map<std::string, std::size_t> seen;
      for (std::size_t v = 0; v < setting.values.size(); ++v) {
        const CaseTables value = parse_case_value(setting.values[v]);
        const std::string read =
            value.is_number() ? format_value(value.get<double>(), 17)
                              : value.dump(-1, ' ', false, CaseTables::error_handler_t::replace);
        const auto [at, fresh] = seen.emplace(read, v);
        if (!fresh)
          throw InputError(
              setting.key,
              "\"" + setting.values[at->second] + "\" and \"" + setting.values[v] + "\"",
              "a value is listed twice: both runs would be the same case");
      }
    }
    // A later setting that changes what a listed one sets would make the family's runs one
    // case under several labels.
    for (const CaseSetting& earlier : settings)
      if (overlapping(earlier.key, setting.key) &&
          (earlier.values.size() > 1 || setting.values.size() > 1))
        throw InputError(
            setting.key, earlier.key == setting.key ? "given twice" : "given with " + earlier.key,
            earlier.key == setting.key
                ? "a key with a list of values (one run each) may be set once"
                : "the two settings change the same value (" + earlier.key + " and " + setting.key +
                      "), and one of them is a list: the later would undo the "
                      "list's values; set the value once");
    settings.push_back(std::move(setting));
  }
  // Every key and the first of its values are checked before the runs are counted.
  {
    CaseTables first = tables;
    for (const CaseSetting& s : settings)
      set_case_key(first, s.key, parse_case_value(s.values.front()));
    read_case(first, base_dir, source);
  }
  // Every combination, the last setting varying fastest; counted without overflow.
  std::size_t combinations = 1;
  double wanted = 1.0;
  for (const CaseSetting& s : settings) wanted *= static_cast<double>(s.values.size());
  for (const CaseSetting& s : settings) {
    if (combinations > kMaxFamilyRuns / s.values.size())
      throw InputError("--set", format_value(wanted, 15) + " combinations",
                       "at most " + std::to_string(kMaxFamilyRuns) + " runs in one command");
    combinations *= s.values.size();
  }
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
        run.varied.emplace_back(s.key, value);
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
    for (const fs::path& part : fs::path(run.folder))
      if (part.string().size() > 200)
        throw InputError("--set", "\"" + part.string().substr(0, 60) + "...\"",
                         "a run's folder name would be longer than 200 characters");
  }
  return family;
}

}  // namespace pericontact
