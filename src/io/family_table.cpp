#include "pericontact/io/family_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "pericontact/results/solution.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string level_name(const char* base, std::size_t m) {
  return std::string(base) + "_" + std::to_string(m + 1);
}

/// A CSV field: quoted where it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

/// A value as written on the command line, without the quotes of a TOML string.
std::string unquoted(const std::string& value) {
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
      value.back() == value.front())
    return value.substr(1, value.size() - 2);
  return value;
}

}  // namespace

std::vector<Headline> headline(const Solution& s) {
  const bool map = s.sites.empty() && !std::isfinite(s.load_per_indenter);
  const bool levels = s.sites.size() > 1;
  std::vector<Headline> out = {
      {map      ? "mean_spot_radius"
       : levels ? "mean_contact_radius"
                : "contact_radius",
       s.contact_radius},
      {"contact_area_fraction", s.contact_area_fraction},
      {"max_pressure", s.max_pressure},
      {"load_per_indenter", s.load_per_indenter},
      {"nominal_pressure", s.nominal_pressure},
  };
  if (!map && !levels) out.push_back({"a_over_l", s.dimensionless.a_over_l});
  if (s.fft) {
    out.push_back({"approach", s.approach.value_or(kNaN)});
    out.push_back({"mean_gap", s.mean_gap.value_or(kNaN)});
    out.push_back(
        {"spots_per_cell", s.spots_per_cell ? static_cast<double>(*s.spots_per_cell) : kNaN});
    out.push_back({"error_contact_radius",
                   s.discretisation_error ? s.discretisation_error->contact_radius : kNaN});
  }
  if (levels) {
    for (std::size_t m = 0; m < s.sites.size(); ++m) {
      const SiteSolution& site = s.sites[m];
      out.push_back({level_name("in_contact", m), site.in_contact ? 1.0 : 0.0});
      out.push_back({level_name("contact_radius", m), site.contact_radius});
      out.push_back({level_name("load_per_indenter", m), site.load_per_indenter});
      out.push_back({level_name("max_pressure", m), site.max_pressure});
    }
  }
  return out;
}

std::vector<Headline> headline(const Comparison& c) {
  std::vector<Headline> out;
  const std::pair<const char*, const ComparedQuantity*> rows[] = {
      {"contact_radius", &c.contact_radius},
      {"contact_area_fraction", &c.contact_area_fraction},
      {"max_pressure", &c.max_pressure},
      {"load_per_indenter", &c.load_per_indenter}};
  for (const auto& [name, q] : rows) {
    out.push_back({std::string(name) + "_localization", q->localization});
    out.push_back({std::string(name) + "_fft", q->fft});
    out.push_back({std::string(name) + "_difference", q->relative_difference});
  }
  for (std::size_t m = 0; m < c.levels.size(); ++m) {
    out.push_back({level_name("contact_radius", m) + "_localization",
                   c.levels[m].contact_radius.localization});
    out.push_back({level_name("contact_radius", m) + "_fft", c.levels[m].contact_radius.fft});
  }
  return out;
}

std::vector<Headline> headline(const StressReport& r) {
  std::vector<Headline> out = headline(r.solution);
  out.push_back({"tau_max", r.maxima.tau_max.value});
  out.push_back({"tau_max_z", r.maxima.tau_max.z});
  out.push_back({"von_mises", r.maxima.von_mises.value});
  out.push_back({"von_mises_z", r.maxima.von_mises.z});
  if (r.yield_onset)
    out.push_back({"yield_nominal_pressure",
                   r.yield_onset->reached ? r.yield_onset->nominal_pressure : kNaN});
  return out;
}

std::vector<Headline> headline(const Sweep& sweep) {
  return {{"points", static_cast<double>(sweep.points.size())},
          {"beyond_model", static_cast<double>(sweep.beyond_model())},
          {"not_converged", static_cast<double>(sweep.not_converged())}};
}

void FamilyTable::add(const CaseRun& run, std::string status, int exit_code,
                      std::vector<Headline> results) {
  std::vector<std::string> keys;
  Row row;
  for (const auto& [key, value] : run.varied) {
    keys.push_back(key);
    row.values.push_back(unquoted(value));
  }
  if (rows_.empty())
    keys_ = keys;
  else if (keys != keys_)
    throw std::invalid_argument("FamilyTable::add: a run of another family");
  row.folder = run.folder;
  row.status = std::move(status);
  row.exit_code = exit_code;
  row.results = std::move(results);
  rows_.push_back(std::move(row));
}

std::vector<std::string> FamilyTable::result_columns() const {
  std::vector<std::string> columns;
  for (const Row& row : rows_)
    for (const Headline& h : row.results)
      if (std::find(columns.begin(), columns.end(), h.name) == columns.end())
        columns.push_back(h.name);
  return columns;
}

double FamilyTable::value(const Row& row, const std::string& column) {
  for (const Headline& h : row.results)
    if (h.name == column) return std::isfinite(h.value) ? h.value : kNaN;
  return kNaN;
}

std::string FamilyTable::csv() const {
  const std::vector<std::string> columns = result_columns();
  std::string out;
  for (const std::string& key : keys_) out += csv_field(key) + ",";
  out += "status,exit_code,folder";
  for (const std::string& c : columns) out += "," + c;
  out += "\n";
  for (const Row& row : rows_) {
    for (const std::string& v : row.values) out += csv_field(v) + ",";
    out += row.status + "," + std::to_string(row.exit_code) + "," + csv_field(row.folder);
    for (const std::string& c : columns) out += "," + csv_number(value(row, c));
    out += "\n";
  }
  return out;
}

}  // namespace pericontact
