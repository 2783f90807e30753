#include "pericontact/io/case_design.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <regex>

#include "pericontact/error.hpp"
#include "pericontact/io/family_table.hpp"
#include "pericontact/io/field_io.hpp"
#include "pericontact/io/writers.hpp"
#include "pericontact/resources.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// A map's point meets an `=` target within this relative difference (its grid is coarse).
constexpr double kMapEqualTolerance = 1e-3;

const std::vector<std::string>& plain_results() {
  static const std::vector<std::string> names = {"contact_radius",
                                                 "contact_area_fraction",
                                                 "max_pressure",
                                                 "centre_pressure",
                                                 "mean_pressure",
                                                 "load_per_indenter",
                                                 "load_per_cell",
                                                 "nominal_pressure",
                                                 "a_over_l",
                                                 "P_prime",
                                                 "pbar_prime",
                                                 "approach",
                                                 "mean_gap",
                                                 "spots_per_cell",
                                                 "entry_nominal_pressure"};
  return names;
}
const std::vector<std::string>& stress_results() {
  static const std::vector<std::string> names = {"tau_max", "von_mises", "tau_max_depth",
                                                 "von_mises_depth", "yield_nominal_pressure"};
  return names;
}
const std::vector<std::string>& level_results() {
  static const std::vector<std::string> names = {"contact_radius", "load_per_indenter",
                                                 "max_pressure",   "centre_pressure",
                                                 "in_contact",     "entry_nominal_pressure"};
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// "levels[2].max_pressure" -> (1, "max_pressure"); m < 0 for another name.
std::pair<int, std::string> level_result(const std::string& name) {
  static const std::regex pattern(R"(levels\[([1-9][0-9]{0,3})\]\.([a-z_]+))");
  std::smatch m;
  if (!std::regex_match(name, m, pattern)) return {-1, ""};
  return {std::stoi(m[1].str()) - 1, m[2].str()};
}

bool needs_stress(const std::string& name) { return contains(stress_results(), name); }
bool needs_entry(const std::string& name) {
  return name == "entry_nominal_pressure" || level_result(name).second == "entry_nominal_pressure";
}

/// A result's value in a solution (and its stress report).
double result_value(const std::string& name, const Solution& s, const StressReport* stress) {
  if (const auto [m, field] = level_result(name); m >= 0) {
    if (static_cast<std::size_t>(m) >= s.sites.size()) return kNaN;
    const SiteSolution& site = s.sites[static_cast<std::size_t>(m)];
    if (field == "contact_radius") return site.contact_radius;
    if (field == "load_per_indenter") return site.load_per_indenter;
    if (field == "max_pressure") return site.max_pressure;
    if (field == "centre_pressure") return site.centre_pressure;
    if (field == "in_contact") return site.in_contact ? 1.0 : 0.0;
    if (field == "entry_nominal_pressure") return site.entry_nominal_pressure.value_or(kNaN);
    return kNaN;
  }
  if (name == "contact_radius") return s.contact_radius;
  if (name == "contact_area_fraction") return s.contact_area_fraction;
  if (name == "max_pressure") return s.max_pressure;
  if (name == "centre_pressure") return s.centre_pressure;
  if (name == "mean_pressure") return s.mean_pressure;
  if (name == "load_per_indenter") return s.load_per_indenter;
  if (name == "load_per_cell") return s.load_per_cell;
  if (name == "nominal_pressure") return s.nominal_pressure;
  if (name == "a_over_l") return s.dimensionless.a_over_l;
  if (name == "P_prime") return s.dimensionless.P_prime;
  if (name == "pbar_prime") return s.dimensionless.pbar_prime;
  if (name == "approach") return s.approach.value_or(kNaN);
  if (name == "mean_gap") return s.mean_gap.value_or(kNaN);
  if (name == "spots_per_cell") return s.spots_per_cell ? *s.spots_per_cell : kNaN;
  if (name == "entry_nominal_pressure") {
    double last = kNaN;
    for (const SiteSolution& site : s.sites)
      if (site.entry_nominal_pressure)
        last = std::isfinite(last) ? std::max(last, *site.entry_nominal_pressure)
                                   : *site.entry_nominal_pressure;
    return last;
  }
  if (stress == nullptr) return kNaN;
  if (name == "tau_max") return stress->maxima.tau_max.value;
  if (name == "von_mises") return stress->maxima.von_mises.value;
  if (name == "tau_max_depth") return stress->maxima.tau_max.z;
  if (name == "von_mises_depth") return stress->maxima.von_mises.z;
  if (name == "yield_nominal_pressure")
    return stress->yield_onset && stress->yield_onset->reached
               ? stress->yield_onset->nominal_pressure
               : kNaN;
  return kNaN;
}

/// The case with `key` set to x, read and checked.
Case case_at(const CaseTables& tables, const std::string& base_dir, const std::string& source,
             const std::string& key, double x) {
  CaseTables changed = tables;
  set_case_key(changed, key, CaseTables(x));
  Case input = read_case(changed, base_dir, source);
  input.resolved["design"] = {{"key", key}, {"value", json_number(x)}};
  return input;
}

/// A solve's (or stress report's) point: the values of `names`.
DesignPoint evaluate_case(const Case& input, Method method, const std::vector<std::string>& names,
                          bool stress, bool entry, std::vector<Headline>* headlines) {
  DesignPoint p;
  if (!input.load)
    throw InputError("load", "(missing)",
                     "a design solves the case at its [load]: give one of load_per_indenter, "
                     "nominal_pressure, contact_radius, P_prime, pbar_prime, approach");
  SolverOptions options = input.solver;
  options.method = method;
  options.entry_loads = entry;
  options.model_limit_values = false;  // a point beyond the model is only marked so
  std::optional<StressReport> report;
  std::optional<Solution> solution;
  if (stress) {
    report = stress_report(input.problem, input.load->spec, options, input.stress);
  } else {
    solution = solve(input.problem, input.load->spec, options);
  }
  const Solution& s = report ? report->solution : *solution;
  if (!s.converged()) {
    p.status = "not_converged";
    p.note = s.message;
  }
  for (const std::string& name : names)
    p.values.push_back(p.ok() ? result_value(name, s, report ? &*report : nullptr) : kNaN);
  if (headlines != nullptr) *headlines = report ? headline(*report) : headline(s);
  return p;
}

/// Runs `body`, turning the errors of one point into its status.
template <class Body>
DesignPoint guarded(double x, const Body& body) {
  DesignPoint p;
  try {
    p = body();
  } catch (const ModelLimitError& e) {
    p = DesignPoint{};
    p.status = "beyond_model";
    p.note = e.what();
  } catch (const InputError& e) {
    p = DesignPoint{};
    p.status = "input_error";
    p.note = in_case_terms(e).what();
  } catch (const std::exception& e) {
    p = DesignPoint{};
    p.status = "failed";
    p.note = e.what();
  }
  p.x = x;
  return p;
}

nlohmann::json point_json(const DesignPoint& p, const std::vector<DesignTarget>& targets) {
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t k = 0; k < targets.size() && k < p.values.size(); ++k)
    values[targets[k].result] = json_number(p.values[k]);
  nlohmann::json j = {{"x", json_number(p.x)}, {"status", p.status}, {"values", values}};
  if (!p.note.empty()) j["note"] = p.note;
  return j;
}

nlohmann::json interval_json(const DesignInterval& i) {
  return {{"from", json_number(i.from)},
          {"to", json_number(i.to)},
          {"from_kind", to_string(i.from_kind)},
          {"to_kind", to_string(i.to_kind)},
          {"from_target", i.from_target >= 0 ? nlohmann::json(i.from_target + 1) : nullptr},
          {"to_target", i.to_target >= 0 ? nlohmann::json(i.to_target + 1) : nullptr}};
}

std::vector<double> range_values(double from, double to, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i == n - 1 ? to : from + (to - from) * i / (n - 1));
  return v;
}

}  // namespace

const std::vector<std::string>& design_result_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = plain_results();
    all.insert(all.end(), stress_results().begin(), stress_results().end());
    for (const std::string& f : level_results()) all.push_back("levels[m]." + f);
    return all;
  }();
  return names;
}

DesignTarget parse_design_target(const std::string& text) {
  const std::string key = "--target";
  static const std::regex pattern(R"(\s*([A-Za-z_][A-Za-z0-9_\[\].]*)\s*(<=|>=|=)\s*(\S+)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError(key, "\"" + text.substr(0, 60) + "\"",
                     "RESULT<=VALUE, RESULT>=VALUE or RESULT=VALUE, e.g. max_pressure<=1.2e3");
  DesignTarget t;
  t.result = m[1].str();
  const std::string relation = m[2].str();
  t.relation = relation == "="    ? DesignRelation::equal
               : relation == "<=" ? DesignRelation::at_most
                                  : DesignRelation::at_least;
  const auto [level, field] = level_result(t.result);
  const bool known =
      level >= 0 ? contains(level_results(), field)
                 : contains(plain_results(), t.result) || contains(stress_results(), t.result);
  if (!known)
    throw InputError(key, t.result,
                     "an unknown result; " + did_you_mean(t.result, design_result_names()) +
                         "results: " + join(design_result_names()));
  std::size_t used = 0;
  try {
    t.value = std::stod(m[3].str(), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != m[3].str().size() || !std::isfinite(t.value))
    throw InputError(key, text, "the value must be a finite number, e.g. " + t.result + "<=1.2e3");
  return t;
}

DesignMethods design_methods(const Case& input) {
  if (input.solver.method == Method::fft || !input.problem.has_indenters())
    return DesignMethods{Method::fft, std::nullopt};
  return DesignMethods{Method::localization, Method::fft};
}

DesignEvaluator case_design_evaluator(const CaseTables& tables, const std::string& base_dir,
                                      const std::string& source, const std::string& key,
                                      const std::vector<DesignTarget>& targets, Method method) {
  std::vector<std::string> names;
  bool stress = false, entry = false;
  for (const DesignTarget& t : targets) {
    names.push_back(t.result);
    stress = stress || needs_stress(t.result);
    entry = entry || needs_entry(t.result);
  }
  return [=](double x) {
    return guarded(x, [&] {
      return evaluate_case(case_at(tables, base_dir, source, key, x), method, names, stress, entry,
                           nullptr);
    });
  };
}

CaseDesign design_case(const CaseTables& tables, const std::string& base_dir,
                       const std::string& source, const std::string& key, double from, double to,
                       const std::vector<DesignTarget>& targets, const DesignOptions& options,
                       const Progress& progress) {
  CaseDesign design;
  design.key = canonical_case_key(key);
  design.source = source;
  if (!(std::isfinite(from) && std::isfinite(to) && from < to))
    throw InputError("--in", format_value(from) + "," + format_value(to),
                     "a range FROM,TO of finite values with FROM < TO");
  // The key and the range's ends read as a case (a key --set would refuse is refused here).
  std::optional<Case> first;
  for (const double x : {from, to}) {
    try {
      Case input = case_at(tables, base_dir, source, design.key, x);
      if (!first) first = std::move(input);
    } catch (const InputError& raw) {
      const InputError e = in_case_terms(raw);
      throw InputError(
          e.key(), e.value(),
          e.allowed() + " (at " + design.key + " = " + format_value(x) + ", an end of --in)");
    }
  }
  if (!first->load)
    throw InputError("load", "(missing)",
                     "`pericontact design` solves the case at its [load]: give one of "
                     "load_per_indenter, nominal_pressure, contact_radius, P_prime, pbar_prime");
  for (const DesignTarget& t : targets)
    if (t.result == "yield_nominal_pressure" && !first->stress.yield_stress)
      throw InputError("--target", t.result,
                       "needs stress.yield_stress (and stress.criterion) in the case");
  design.methods = design_methods(*first);
  const DesignEvaluator fast =
      case_design_evaluator(tables, base_dir, source, design.key, targets, design.methods.fast);
  const DesignEvaluator exact = design.methods.check
                                    ? case_design_evaluator(tables, base_dir, source, design.key,
                                                            targets, *design.methods.check)
                                    : DesignEvaluator{};
  design.result = design_solve(fast, exact, from, to, targets, options, progress);
  return design;
}

nlohmann::json design_json(const CaseDesign& d) {
  const DesignResult& r = d.result;
  nlohmann::json targets = nlohmann::json::array();
  for (const DesignTarget& t : r.targets)
    targets.push_back({{"result", t.result},
                       {"relation", to_string(t.relation)},
                       {"value", json_number(t.value)},
                       {"text", t.text()}});
  nlohmann::json j = {{"case", d.source},
                      {"key", d.key},
                      {"range", {json_number(r.from), json_number(r.to)}},
                      {"targets", targets},
                      {"method", to_string(d.methods.fast)},
                      {"check_method", d.methods.check ? nlohmann::json(to_string(*d.methods.check))
                                                       : nlohmann::json(nullptr)},
                      {"met", r.met}};
  nlohmann::json roots = nlohmann::json::array();
  for (const double x : r.roots) roots.push_back(json_number(x));
  j["roots"] = roots;
  nlohmann::json feasible = nlohmann::json::array();
  for (const DesignInterval& f : r.feasible) feasible.push_back(interval_json(f));
  j["feasible"] = feasible;
  nlohmann::json beyond = nlohmann::json::array();
  for (const DesignInterval& b : r.beyond_model) beyond.push_back(interval_json(b));
  j["beyond_model"] = beyond;
  j["best"] = r.best ? point_json(*r.best, r.targets) : nlohmann::json(nullptr);
  j["best_violation"] = json_number(r.best_violation);
  nlohmann::json checks = nlohmann::json::array();
  for (const DesignCheck& c : r.checks) {
    nlohmann::json diff = nlohmann::json::object();
    for (std::size_t k = 0; k < r.targets.size() && k < c.difference.size(); ++k)
      diff[r.targets[k].result] = json_number(c.difference[k]);
    checks.push_back({{"x", json_number(c.x)},
                      {"why", c.why},
                      {"fast", point_json(c.fast, r.targets)},
                      {"exact", point_json(c.exact, r.targets)},
                      {"relative_difference", diff}});
  }
  j["checks"] = checks;
  nlohmann::json samples = nlohmann::json::array();
  for (const DesignPoint& p : r.samples) samples.push_back(point_json(p, r.targets));
  j["samples"] = samples;
  j["evaluations"] = r.evaluations;
  j["seconds"] = r.seconds;
  j["fast_seconds"] = r.fast_seconds;
  j["check_seconds"] = r.check_seconds;
  if (!r.note.empty()) j["note"] = r.note;
  return j;
}

std::vector<OutputFile> design_files(const CaseDesign& d) {
  std::vector<std::string> columns = {d.key};
  for (const DesignTarget& t : d.result.targets) columns.push_back(t.result);
  std::string csv;
  for (std::size_t c = 0; c < columns.size(); ++c) csv += (c > 0 ? "," : "") + columns[c];
  csv += ",status\n";
  char number[32];
  for (const DesignPoint& p : d.result.samples) {
    std::snprintf(number, sizeof number, "%.10g", p.x);
    csv += number;
    for (std::size_t k = 0; k < d.result.targets.size(); ++k) {
      const double v = k < p.values.size() ? p.values[k] : kNaN;
      if (std::isnan(v))
        csv += ",nan";
      else {
        std::snprintf(number, sizeof number, ",%.10g", v);
        csv += number;
      }
    }
    csv += "," + p.status + "\n";
  }
  return {{"design.json", json_text(design_json(d))}, {"samples.csv", csv}};
}

DesignAxis parse_design_axis(const std::string& text) {
  const std::string key = "--vary";
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(key, "\"" + text.substr(0, 60) + "\"",
                     "KEY=FROM:TO:N (e.g. lattice.pitch=5:40:60) or KEY=V1,V2,...");
  DesignAxis axis;
  axis.key = canonical_case_key(text.substr(0, eq));
  const std::string rest = text.substr(eq + 1);
  const auto number = [&](const std::string& part) {
    std::size_t used = 0;
    double v = kNaN;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(v))
      throw InputError(key, text, "\"" + part + "\" is not a finite number");
    return v;
  };
  if (rest.find(':') != std::string::npos) {
    const auto a = rest.find(':'), b = rest.find(':', a + 1);
    if (b == std::string::npos)
      throw InputError(key, text, "FROM:TO:N with three parts, e.g. lattice.pitch=5:40:60");
    const double from = number(rest.substr(0, a)), to = number(rest.substr(a + 1, b - a - 1));
    const double n = number(rest.substr(b + 1));
    if (n != std::floor(n) || n < 2 || n > 1000)
      throw InputError(key, text, "N must be an integer from 2 to 1000");
    if (!(from < to)) throw InputError(key, text, "FROM must be below TO");
    axis.values = range_values(from, to, static_cast<int>(n));
  } else {
    std::size_t at = 0;
    while (at <= rest.size()) {
      const auto comma = rest.find(',', at);
      axis.values.push_back(number(rest.substr(at, comma - at)));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    if (axis.values.size() < 2 || axis.values.size() > 1000)
      throw InputError(key, text, "2 to 1000 values");
    for (std::size_t k = 1; k < axis.values.size(); ++k)
      if (!(axis.values[k] > axis.values[k - 1]))
        throw InputError(key, text, "the values must increase (each once)");
  }
  return axis;
}

DesignMap design_map(const CaseTables& tables, const std::string& base_dir,
                     const std::string& source, const DesignAxis& first, const DesignAxis& second,
                     const std::vector<DesignTarget>& targets, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (first.key == second.key)
    throw InputError("--vary", first.key, "two different keys for a map");
  DesignMap map;
  map.first = first;
  map.second = second;
  map.targets = targets;
  // The corners read as cases: a key --set would refuse is refused here.
  std::optional<Case> corner;
  for (const double x : {first.values.front(), first.values.back()})
    for (const double y : {second.values.front(), second.values.back()}) {
      CaseTables t = tables;
      set_case_key(t, first.key, CaseTables(x));
      try {
        Case input = case_at(t, base_dir, source, second.key, y);
        if (!corner) corner = std::move(input);
      } catch (const InputError& raw) {
        const InputError e = in_case_terms(raw);
        throw InputError(e.key(), e.value(),
                         e.allowed() + " (at " + first.key + " = " + format_value(x) + ", " +
                             second.key + " = " + format_value(y) + ", a corner of the map)");
      }
    }
  if (!corner->load)
    throw InputError("load", "(missing)", "`pericontact design map` solves the case at its [load]");
  map.method = design_methods(*corner).fast;
  std::vector<std::string> target_names;
  bool stress = false, entry = false;
  for (const DesignTarget& t : targets) {
    target_names.push_back(t.result);
    stress = stress || needs_stress(t.result);
    entry = entry || needs_entry(t.result);
  }
  const std::size_t n1 = first.values.size(), n2 = second.values.size(), points = n1 * n2;
  std::vector<std::vector<Headline>> headlines(points);
  std::vector<DesignPoint> results(points);
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stopping{false};
  std::exception_ptr stopped;  // the progress callback's exception (a Ctrl-C), rethrown after
  // The FFT method runs its own threads, each solve within the memory limit: one point at a
  // time. The localization method's solves are small and serial: the points side by side.
  const int threads = map.method == Method::fft ? 1 : default_threads();
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (std::size_t k = 0; k < points; ++k) {
    if (stopping) continue;
    const double x = first.values[k / n2], y = second.values[k % n2];
    results[k] = guarded(x, [&] {
      CaseTables t = tables;
      set_case_key(t, first.key, CaseTables(x));
      return evaluate_case(case_at(t, base_dir, source, second.key, y), map.method, target_names,
                           stress, entry, &headlines[k]);
    });
    const std::size_t now = ++done;
    if (progress && omp_get_thread_num() == 0) {
      char text[64];
      std::snprintf(text, sizeof text, "design map: %zu of %zu points", now, points);
      try {
        progress(text);
      } catch (...) {
        stopped = std::current_exception();  // only this thread writes it
        stopping = true;
      }
    }
  }
  if (stopped) std::rethrow_exception(stopped);
  // The columns: every headline result met, then the targets' results not among them.
  for (const auto& list : headlines)
    for (const Headline& h : list)
      if (!contains(map.results, h.name)) map.results.push_back(h.name);
  for (const std::string& name : target_names)
    if (!contains(map.results, name)) map.results.push_back(name);
  map.values.assign(map.results.size() * points, kNaN);
  map.status.resize(points);
  map.feasible.assign(points, false);
  for (std::size_t k = 0; k < points; ++k) {
    map.status[k] = results[k].status;
    for (std::size_t r = 0; r < map.results.size(); ++r) {
      double v = kNaN;
      for (const Headline& h : headlines[k])
        if (h.name == map.results[r]) v = h.value;
      for (std::size_t t = 0; t < target_names.size(); ++t)
        if (target_names[t] == map.results[r] && t < results[k].values.size())
          v = results[k].values[t];
      map.values[r * points + k] = std::isfinite(v) ? v : kNaN;
    }
    bool all = results[k].ok() && !targets.empty();
    for (std::size_t t = 0; all && t < targets.size(); ++t)
      all = design_violation(targets[t], results[k].values[t]) <=
            (targets[t].relation == DesignRelation::equal ? kMapEqualTolerance : 0.0);
    map.feasible[k] = all;
  }
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

std::vector<OutputFile> design_map_files(const DesignMap& map) {
  const std::size_t n1 = map.first.values.size(), n2 = map.second.values.size();
  std::string csv = map.first.key + "," + map.second.key + ",status,feasible";
  for (const std::string& r : map.results) csv += "," + r;
  csv += "\n";
  char number[32];
  for (std::size_t i = 0; i < n1; ++i)
    for (std::size_t j = 0; j < n2; ++j) {
      std::snprintf(number, sizeof number, "%.10g", map.first.values[i]);
      csv += number;
      std::snprintf(number, sizeof number, ",%.10g", map.second.values[j]);
      csv += number;
      csv += "," + map.status[i * n2 + j] + "," + (map.feasible[i * n2 + j] ? "1" : "0");
      for (std::size_t r = 0; r < map.results.size(); ++r) {
        const double v = map.at(r, i, j);
        if (std::isnan(v)) {
          csv += ",nan";
        } else {
          std::snprintf(number, sizeof number, ",%.10g", v);
          csv += number;
        }
      }
      csv += "\n";
    }
  nlohmann::json targets = nlohmann::json::array();
  for (const DesignTarget& t : map.targets)
    targets.push_back({{"result", t.result},
                       {"relation", to_string(t.relation)},
                       {"value", json_number(t.value)},
                       {"text", t.text()}});
  nlohmann::json axes = nlohmann::json::array();
  for (const DesignAxis* a : {&map.first, &map.second}) {
    nlohmann::json values = nlohmann::json::array();
    for (const double v : a->values) values.push_back(json_number(v));
    axes.push_back({{"key", a->key}, {"values", values}});
  }
  std::size_t feasible = 0, ok = 0;
  for (std::size_t k = 0; k < map.status.size(); ++k) {
    feasible += map.feasible[k] ? 1 : 0;
    ok += map.status[k] == "ok" ? 1 : 0;
  }
  const nlohmann::json meta = {{"axes", axes},
                               {"results", map.results},
                               {"npy_shape", {map.results.size(), n1, n2}},
                               {"targets", targets},
                               {"method", to_string(map.method)},
                               {"points", n1 * n2},
                               {"ok", ok},
                               {"feasible", feasible},
                               {"seconds", map.seconds}};
  return {{"map.csv", csv},
          {"map.npy", npy_array_bytes({map.results.size(), n1, n2}, map.values)},
          {"map.json", json_text(meta)}};
}

}  // namespace pericontact
