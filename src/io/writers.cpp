/// Output files of pericontact: the studies' structs as JSON, CSV, .npy and .vti.
///
/// Conventions (also in docs/input.md):
///  - JSON: a number that is NaN or infinite (an unbounded pressure) is written as null.
///  - CSV: numbers with %.10g; NaN as "nan", infinities as "inf" / "-inf"; a header line, no
///    comment lines.
///  - Relative differences compare the isolated indenter with the periodic array at the same
///    load per indenter: (isolated - periodic) / periodic. Positive means the isolated model
///    (Hertz for spheres) overestimates.
#include "pericontact/io/writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "pericontact/geometry/surface.hpp"
#include "pericontact/io/field_io.hpp"
#include "pericontact/version.hpp"

namespace pericontact {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string csv_line(const std::vector<double>& values) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_number(values[i]);
  }
  return line + '\n';
}

std::string csv_header(const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += columns[i];
  }
  return out + '\n';
}

Json isolated_json(const std::optional<IsolatedReference>& iso) {
  if (!iso)
    return {{"name", "none"},
            {"contact_radius", nullptr},
            {"max_pressure", nullptr},
            {"mean_pressure", nullptr},
            {"approach", nullptr}};
  return {{"name", iso->name},
          {"contact_radius", json_number(iso->contact_radius)},
          {"max_pressure", json_number(iso->max_pressure)},
          {"mean_pressure", json_number(iso->mean_pressure)},
          {"approach", json_number(iso->approach)}};
}

Json differences_json(const RelativeDifferences& d) {
  return {{"contact_radius", json_number(d.contact_radius)},
          {"contact_area", json_number(d.contact_area)},
          {"max_pressure", json_number(d.max_pressure)},
          {"mean_pressure", json_number(d.mean_pressure)}};
}

Json localization_solver_json(const LocalizationReport& report) {
  return {{"method", "localization"},
          {"rings", report.rings},
          {"radial_nodes", report.radial_nodes},
          {"angular_nodes", report.angular_nodes},
          {"unknowns", report.unknowns},
          {"symmetry_order", report.symmetry_order},
          {"neighbours", report.neighbours},
          {"outer_radius", json_number(report.outer_radius)},
          {"iterations", report.iterations},
          {"converged", report.converged},
          {"solve_seconds", json_number(report.seconds)}};
}

/// summary.json's "levels": one entry per site of a multi-level array.
Json levels_json(const Problem& problem, const Solution& solution) {
  Json levels = Json::array();
  const double cell = problem.lattice.cell_area();
  for (const SiteSolution& site : solution.sites) {
    Json level = {{"level", site.site + 1},
                  {"height", site.height},
                  {"in_contact", site.in_contact},
                  {"contact_radius", json_number(site.contact_radius)},
                  {"load_per_indenter", json_number(site.load_per_indenter)},
                  {"max_pressure", json_number(site.max_pressure)},
                  {"centre_pressure", json_number(site.centre_pressure)},
                  {"gap", site.gap ? json_number(*site.gap) : Json(nullptr)},
                  {"spots", site.spots}};
    if (site.centre_pressure_spread)
      level["centre_pressure_spread"] = json_number(*site.centre_pressure_spread);
    if (solution.multi_level && site.in_contact) {
      // pressure_profile_<m>.csv: which directions its columns run along
      const SiteDirections d = site_directions(problem, static_cast<std::size_t>(site.site));
      const double peak =
          solution.multi_level->levels[static_cast<std::size_t>(site.site)].max_pressure_angle;
      level["profile_directions"] = {{"neighbour", d.neighbour},
                                     {"neighbour_level", d.toward_site + 1},
                                     {"gap", d.gap},
                                     {"peak", std::isfinite(peak) ? peak : d.neighbour}};
    }
    const double entry = site.entry_nominal_pressure.value_or(kNaN);
    level["entry_nominal_pressure"] = json_number(entry);
    level["entry_load_per_cell"] = json_number(entry * cell);
    level["isolated"] = isolated_json(site.isolated);
    level["relative_difference"] = differences_json(site.relative_difference);
    // The FFT method: the level's own discretisation error, or why there is none.
    if (solution.discretisation_error &&
        static_cast<std::size_t>(site.site) < solution.discretisation_error->sites.size()) {
      const SiteDiscretisationError& e =
          solution.discretisation_error->sites[static_cast<std::size_t>(site.site)];
      level["discretisation_error"] = {{"contact_radius", json_number(e.contact_radius)},
                                       {"load_per_indenter", json_number(e.load_per_indenter)},
                                       {"max_pressure", json_number(e.max_pressure)}};
      if (!e.note.empty()) level["discretisation_error"]["note"] = e.note;
    }
    if (site.independent) {
      const IndependentLevel& m = *site.independent;
      level["independent"] = {
          {"in_contact", m.in_contact},
          {"contact_radius", json_number(m.contact_radius)},
          {"load_per_indenter", json_number(m.load_per_indenter)},
          {"max_pressure", json_number(m.max_pressure)},
          {"penetration", json_number(m.penetration)},
          {"entry_nominal_pressure", json_number(m.entry_nominal_pressure)},
          {"entry_load_per_cell", json_number(m.entry_nominal_pressure * cell)}};
    } else {
      level["independent"] = nullptr;
    }
    levels.push_back(level);
  }
  return levels;
}

/// The FFT method's own keys of summary.json.
void add_fft_keys(const Case& input, const Solution& solution, Json& j) {
  const PeriodicResult& result = *solution.fft;
  const FftSolution& field = result.field;
  const FftReport& report = field.report;
  const PeriodicGrid& g = field.grid;
  const bool lattice = input.problem.has_indenters();
  j["approach"] = json_number(field.approach);
  j["mean_gap"] = json_number(result.figures.mean_gap);
  j["pixel_area_fraction"] = json_number(result.figures.pixel_area_fraction);
  if (solution.plastic_area_fraction) {
    j["plastic_area_fraction"] = json_number(*solution.plastic_area_fraction);
    j["hardness"] = json_number(input.solver.fft.solver.hardness);
  }
  j["cell"] = {{"lx", g.lx}, {"ly", g.ly}, {"indenters", result.indenters_per_cell}};
  j["solver"] = {
      {"method", "fft"},
      {"kernel", to_string(input.solver.fft.solver.kernel)},
      {"grid", {g.nx, g.ny}},
      {"pixel_size", {g.dx(), g.dy()}},
      {"points_per_radius", json_number(result.figures.contact_radius / std::max(g.dx(), g.dy()))},
      {"iterations", report.iterations},
      {"convolutions", report.convolutions},
      {"residual", json_number(report.residual)},
      {"tolerance", report.tolerance},
      {"converged", report.converged},
      {"solve_seconds", json_number(report.seconds)},
      {"setup_seconds", json_number(report.setup_seconds)},
      {"total_seconds", json_number(result.total_seconds)},
      {"threads", report.threads},
      {"preconditioner", input.solver.fft.solver.preconditioner}};
  Json grids = Json::array();
  for (const PeriodicGrid& grid : result.grids) grids.push_back({grid.nx, grid.ny});
  j["solver"]["grids"] = grids;
  Json spots = Json::array();
  const std::vector<CellIndenter>& indenters = result.indenters;
  for (const Spot& spot : result.spots) {
    spots.push_back(
        {{"area", spot.area},
         {"equivalent_radius", spot.equivalent_radius},
         {"pixel_area", spot.pixel_area},
         {"pixel_radius", spot.pixel_radius},
         {"subpixel_radius", json_number(spot.subpixel_radius)},
         {"subpixel_area", json_number(spot.subpixel_area)},
         {"pixels", spot.pixels},
         {"load", spot.load},
         {"max_pressure", spot.max_pressure},
         {"max_pressure_at", {spot.max_pressure_at[0], spot.max_pressure_at[1]}},
         {"centroid", spot.wraps ? Json(nullptr) : Json({spot.centroid[0], spot.centroid[1]})},
         {"roundness", spot.roundness},
         {"wraps", spot.wraps},
         {"resolved", spot.resolved}});
    if (lattice) {
      // Each indenter's part of the spot: the pressure on its own surface.
      Json shares = Json::array();
      for (const SpotShare& share : spot.shares) {
        if (share.indenter < 0) continue;
        const CellIndenter& indenter = indenters[static_cast<std::size_t>(share.indenter)];
        shares.push_back({{"level", indenter.site + 1},
                          {"indenter", {indenter.position[0], indenter.position[1]}},
                          {"pixels", share.pixels},
                          {"area", share.area},
                          {"load", share.load},
                          {"max_pressure", share.max_pressure}});
      }
      spots.back()["shares"] = shares;
    }
  }
  j["spots"] = spots;
  j["spots_per_cell"] = result.spots.size();
  if (lattice) j["crease_area_fraction"] = result.figures.crease_area_fraction;
  if (solution.spots_joined) j["spots_joined"] = *solution.spots_joined;
  Json error = {{"method",
                 "relative difference from the same solve on a grid of half the resolution "
                 "(the last two grids of the refinement); the areas and radii are sub-pixel "
                 "(better than first order), so this bounds the fine grid's error"},
                {"target_error", input.solver.fft.target_error},
                {"target_met", result.target_met ? Json(*result.target_met) : Json(nullptr)}};
  if (!result.refinement_note.empty()) error["refinement_note"] = result.refinement_note;
  if (result.coarse && solution.discretisation_error) {
    const DiscretisationError& e = *solution.discretisation_error;
    error["coarse_grid"] = {result.coarse_grid.nx, result.coarse_grid.ny};
    error["contact_radius"] = json_number(e.contact_radius);
    error["contact_area_fraction"] = json_number(e.contact_area_fraction);
    error["max_pressure"] = json_number(e.max_pressure);
    error["nominal_pressure"] = json_number(e.nominal_pressure);
    error["coarse_spots_per_cell"] = result.coarse->spots;
    if (lattice) {
      error["coarse_spots_joined"] = result.coarse->topology.joined() > 0;
      error["same_topology"] = e.same_topology;
      if (!e.same_topology) error["topology_note"] = e.topology_note;
    }
  } else {
    for (const char* key : {"coarse_grid", "contact_radius", "contact_area_fraction",
                            "max_pressure", "nominal_pressure", "coarse_spots_per_cell"}) {
      error[key] = nullptr;
    }
    if (lattice) {
      error["coarse_spots_joined"] = nullptr;
      error["same_topology"] = nullptr;
    }
    error["note"] = !input.solver.fft.error_estimate
                        ? "solver.error_estimate = false"
                        : (!lattice ? "a height map needs even nx, ny >= 8 for the coarse grid"
                                    : "the grid is too small (below 8 pixels) to halve");
  }
  j["discretisation_error"] = error;
}

/// A grid field to write: its values, or (for a height with unreachable points) a shared copy.
struct GridField {
  std::string name;
  std::shared_ptr<const std::vector<double>> values;
};

/// The grid fields of an FFT solution that [output] asks for, as .npy files and one .vti file,
/// streamed from the solution when written (the solution must outlive the files).
std::vector<OutputFile> field_files(const PeriodicResult& result, const OutputOptions& output) {
  const FftSolution& f = result.field;
  const auto borrowed = [](const std::vector<double>& values) {
    return std::shared_ptr<const std::vector<double>>(&values, [](const std::vector<double>*) {});
  };
  std::vector<GridField> fields;
  for (const std::string& name : output.fields) {
    if (name == "pressure") fields.push_back({name, borrowed(f.pressure)});
    if (name == "gap") fields.push_back({name, borrowed(f.gap)});
    if (name == "displacement") fields.push_back({name, borrowed(f.displacement)});
    if (name == "height")  // the topography, as [surface].file reads it
      fields.push_back(
          {name, std::make_shared<const std::vector<double>>(topography(*result.surface))});
  }
  std::vector<OutputFile> files;
  const PeriodicGrid grid = f.grid;
  const std::vector<std::size_t> shape = {static_cast<std::size_t>(grid.nx),
                                          static_cast<std::size_t>(grid.ny)};
  if (output.writes_format("npy")) {
    for (const GridField& field : fields) {
      files.push_back({field.name + ".npy", "", [shape, values = field.values](ByteSink& sink) {
                         write_npy(sink, shape, {values.get()});
                       }});
    }
  }
  if (output.writes_format("vti") && !fields.empty()) {
    files.push_back({"fields.vti", "", [grid, fields](ByteSink& sink) {
                       std::vector<NamedField> named;
                       for (const GridField& field : fields)
                         named.push_back({field.name, field.values.get()});
                       write_vti(sink, grid, 1, std::max(grid.dx(), grid.dy()), 0.0, named);
                     }});
  }
  return files;
}

}  // namespace

Json json_number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

std::string json_text(const Json& value) {
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Json summary_json(const Case& input, const Solution& solution) {
  const Problem& problem = input.problem;
  const DimensionlessGroups& g = solution.dimensionless;
  Json dimensionless = {{"a_over_l", json_number(g.a_over_l)},
                        {"pbar_prime", json_number(g.pbar_prime)},
                        {"p_max_prime", json_number(g.p_max_prime)}};
  if (g.sphere) {
    dimensionless["a_over_R"] = json_number(g.a_over_R);
    dimensionless["l_over_R"] = json_number(g.l_over_R);
    dimensionless["P_prime"] = json_number(g.P_prime);
    dimensionless["hertz_a_over_R"] = json_number(g.hertz_a_over_R);
  }
  const std::string iso_name = solution.isolated ? solution.isolated->name : "none";
  Json differences = differences_json(solution.relative_difference);
  differences["convention"] =
      !problem.has_indenters() ? std::string("no isolated reference for a height map")
      : !problem.material.coating.empty()
          ? std::string(
                "no isolated reference for a coated half-space (Hertz's and the "
                "other closed forms are the bare half-space's)")
      : !solution.isolated
          ? std::string(
                "no single isolated reference: the sites of the basis differ "
                "(each site's is under \"sites\")")
          : "(isolated - periodic) / periodic at the same load per indenter; > 0 means "
            "the isolated indenter (" +
                iso_name + ") gives the larger value";
  Json sites = Json::array();
  for (const SiteSolution& site : solution.sites) {
    const Site& s = problem.basis[static_cast<std::size_t>(site.site)];
    sites.push_back({{"site", site.site + 1},
                     {"position", {s.position[0], s.position[1]}},
                     {"height", s.height},
                     {"indenter", s.indenter.describe()},
                     {"contact_radius", json_number(site.contact_radius)},
                     {"load_per_indenter", json_number(site.load_per_indenter)},
                     {"max_pressure", json_number(site.max_pressure)},
                     {"spots", site.spots},
                     {"indenters", site.indenters},
                     {"isolated", isolated_json(site.isolated)},
                     {"relative_difference", differences_json(site.relative_difference)}});
  }
  Json j = {
      {"version", version},
      {"source", input.source},
      {"converged", solution.converged()},
      {"status", to_string(solution.status)},
      {"warnings", solution.warnings},
      {"contact_radius", json_number(solution.contact_radius)},
      {"load_per_indenter", json_number(solution.load_per_indenter)},
      {"nominal_pressure", json_number(solution.nominal_pressure)},
      {"max_pressure", json_number(solution.max_pressure)},
      {"centre_pressure", json_number(solution.centre_pressure)},
      {"centre_pressure_spread", json_number(solution.centre_pressure_spread.value_or(kNaN))},
      {"mean_pressure", json_number(solution.mean_pressure)},
      {"max_pressure_location",
       {{"r", json_number(solution.max_pressure_radius)},
        {"theta", json_number(solution.max_pressure_angle)}}},
      {"contact_area_fraction", json_number(solution.contact_area_fraction)},
      {"touching_radius", json_number(solution.touching_radius)},
      {"isolated_reference_name", iso_name},
      {"isolated", isolated_json(solution.isolated)},
      {"hertz", isolated_json(solution.isolated)},
      {"relative_difference", differences},
      {"dimensionless", dimensionless},
      {"sites", sites},
      {"input", input.resolved},
  };
  if (!solution.converged()) j["message"] = solution.message;
  if (problem.has_indenters() && problem.basis.size() > 1) {
    j["load_per_cell"] = json_number(solution.load_per_cell);
    j["levels"] = levels_json(problem, solution);
    j["independent_approach"] = json_number(solution.independent_approach.value_or(kNaN));
  }
  if (solution.localization) j["solver"] = localization_solver_json(solution.localization->report);
  if (solution.multi_level) j["solver"] = localization_solver_json(solution.multi_level->report);
  if (solution.fft) add_fft_keys(input, solution, j);
  return j;
}

std::vector<OutputFile> solution_files(const Case& input, const Solution& solution) {
  std::vector<OutputFile> files = {{"summary.json", json_text(summary_json(input, solution))}};
  if (solution.localization) {
    files.push_back({"pressure.csv", pressure_grid_csv(*solution.localization)});
    files.push_back(
        {"pressure_profile.csv", pressure_profile_csv(input.problem, *solution.localization)});
  }
  if (solution.multi_level) {
    for (std::size_t m = 0; m < solution.multi_level->levels.size(); ++m)
      if (solution.multi_level->levels[m].in_contact)
        files.push_back({"pressure_profile_" + std::to_string(m + 1) + ".csv",
                         level_profile_csv(input.problem, *solution.multi_level, m)});
  }
  if (solution.fft) {
    files.push_back({"spots.csv", spots_csv(input.problem, *solution.fft)});
    for (auto& file : field_files(*solution.fft, input.output)) files.push_back(std::move(file));
  }
  return files;
}

std::string spots_csv(const Problem& problem, const PeriodicResult& result) {
  const bool lattice = problem.has_indenters();
  const std::vector<CellIndenter>& indenters = result.indenters;
  std::vector<std::string> columns = {"spot",  "pixels",       "area",       "equivalent_radius",
                                      "load",  "max_pressure", "centroid_x", "centroid_y",
                                      "wraps", "resolved"};
  if (lattice) columns.insert(columns.end(), {"level", "indenters"});
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < result.spots.size(); ++k) {
    const Spot& spot = result.spots[k];
    std::vector<double> row = {static_cast<double>(k + 1),
                               static_cast<double>(spot.pixels),
                               spot.area,
                               spot.equivalent_radius,
                               spot.load,
                               spot.max_pressure,
                               spot.wraps ? kNaN : spot.centroid[0],
                               spot.wraps ? kNaN : spot.centroid[1],
                               spot.wraps ? 1.0 : 0.0,
                               spot.resolved ? 1.0 : 0.0};
    if (lattice) {
      // the level that carries most of the spot's load, and how many indenters' surfaces it holds
      const SpotShare* most = nullptr;
      int held = 0;
      for (const SpotShare& share : spot.shares) {
        if (share.indenter < 0) continue;
        ++held;
        if (most == nullptr || share.load > most->load) most = &share;
      }
      row.push_back(most ? indenters[static_cast<std::size_t>(most->indenter)].site + 1.0 : kNaN);
      row.push_back(static_cast<double>(held));
    }
    rows.push_back(std::move(row));
  }
  return table_csv(rows, columns);
}

std::string table_csv(const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& columns) {
  std::string out = csv_header(columns);
  for (const auto& row : rows) out += csv_line(row);
  return out;
}

std::string curve_csv(const CurveTable& table) {
  std::string out = csv_header(table.header());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    std::string line = csv_line(table.rows[i]);
    line.pop_back();
    line += ',' + table.status[i];
    if (table.both) line += ',' + table.fft_status[i];
    out += line + '\n';
  }
  return out;
}

std::vector<OutputFile> sweep_files(const Case& input, const Sweep& sweep) {
  const CurveTable table = curve_table(sweep);
  Json summary = {{"version", version},
                  {"source", input.source},
                  {"method", to_string(sweep.method)},
                  {"quantity", to_string(sweep.quantity)},
                  {"points", sweep.points.size()},
                  {"beyond_model", sweep.beyond_model()},
                  {"not_converged", sweep.not_converged()},
                  {"columns", table.header()},
                  {"solve_seconds", sweep.seconds},
                  {"input", input.resolved}};
  if (!sweep.entry_nominal_pressure.empty()) {
    Json entries = Json::array();
    for (std::size_t m = 0; m < sweep.entry_nominal_pressure.size(); ++m) {
      const double pbar = sweep.entry_nominal_pressure[m];
      entries.push_back({{"level", m + 1},
                         {"entry_nominal_pressure", json_number(pbar)},
                         {"entry_" + to_string(sweep.quantity),
                          json_number(load_quantity_at(input.problem, sweep.quantity, pbar))}});
    }
    summary["entry_loads"] = entries;
  }
  // The points whose results lie outside their method's validated range, with the warnings.
  Json warned = Json::array();
  for (const SweepPoint& point : sweep.points)
    for (const std::optional<Solution>* s : {&point.localization, &point.fft})
      if (*s && !(*s)->warnings.empty())
        warned.push_back({{"value", json_number(point.value)},
                          {"method", to_string((*s)->method)},
                          {"warnings", (*s)->warnings}});
  summary["warnings"] = warned;
  return {{"curve.csv", curve_csv(table)}, {"sweep.json", json_text(summary)}};
}

Json comparison_json(const Case& input, const Comparison& c) {
  const auto quantity = [](const ComparedQuantity& q) {
    return Json{{"localization", json_number(q.localization)},
                {"fft", json_number(q.fft)},
                {"relative_difference", json_number(q.relative_difference)},
                {"fft_discretisation_error", json_number(q.fft_discretisation_error)}};
  };
  const PeriodicGrid& g = c.fft.fft->field.grid;
  Json j = {
      {"version", version},
      {"source", input.source},
      {"convention",
       "relative_difference = (localization - fft) / fft: the error of the localization method "
       "for this case, the FFT solution taken as exact"},
      {"contact_radius", quantity(c.contact_radius)},
      {"contact_area_fraction", quantity(c.contact_area_fraction)},
      {"max_pressure", quantity(c.max_pressure)},
      {"load_per_indenter", quantity(c.load_per_indenter)},
      {"pressure_profile",
       {{"relative_l2_difference", json_number(c.pressure_relative_l2_difference)},
        {"max_difference_over_fft_peak", json_number(c.pressure_max_difference_over_fft_peak)},
        {"note",
         "both pressures at the FFT pixel centres on the first indenter's spot; "
         "profile_comparison.csv holds two radial lines (toward a neighbour, toward the gap)"}}},
      {"recommendation",
       {{"method", c.recommendation ? to_string(*c.recommendation) : "none"},
        {"reason", c.reason}}},
      {"converged",
       {{"localization", c.localization ? Json(c.localization->converged()) : Json(nullptr)},
        {"fft", c.fft.converged()}}},
      {"seconds", {{"localization", c.localization_seconds}, {"fft", c.fft_seconds}}},
      {"fft_grid", {g.nx, g.ny}},
      {"input", input.resolved}};
  if (!c.levels.empty()) {
    Json levels = Json::array();
    for (std::size_t m = 0; m < c.levels.size(); ++m)
      levels.push_back({{"level", m + 1},
                        {"contact_radius", quantity(c.levels[m].contact_radius)},
                        {"load_per_indenter", quantity(c.levels[m].load_per_indenter)},
                        {"max_pressure", quantity(c.levels[m].max_pressure)},
                        {"entry_nominal_pressure", quantity(c.levels[m].entry_nominal_pressure)}});
    j["levels"] = levels;
  }
  return j;
}

std::vector<OutputFile> comparison_files(const Case& input, const Comparison& c) {
  std::vector<std::vector<double>> rows;
  for (const PressureLinePoint& p : c.pressure_lines)
    rows.push_back({p.r, p.theta, p.localization, p.fft});
  std::vector<OutputFile> files = {
      {"comparison.json", json_text(comparison_json(input, c))},
      {"summary_fft.json", json_text(summary_json(input, c.fft))},
      {"profile_comparison.csv",
       table_csv(rows, {"r", "theta", "pressure_localization", "pressure_fft"})}};
  if (c.localization) {
    files.push_back({"summary_localization.json", json_text(summary_json(input, *c.localization))});
  }
  return files;
}

namespace {

/// A depth profile as CSV: z and the stress columns (without the hydrostatic stress).
std::string profile_csv(const StressProfile& profile) {
  const auto& names = stress_field_names();
  std::vector<std::string> columns = {"z"};
  columns.insert(columns.end(), names.begin(), names.end() - 1);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < profile.depths.size(); ++k) {
    const auto record = stress_record(profile.stress[k]);
    std::vector<double> row = {profile.depths[k]};
    row.insert(row.end(), record.begin(), record.end() - 1);
    rows.push_back(std::move(row));
  }
  return table_csv(rows, columns);
}

std::vector<NamedField> named(const std::vector<std::vector<double>>& columns) {
  std::vector<NamedField> fields;
  for (std::size_t c = 0; c < columns.size(); ++c)
    fields.push_back({stress_field_names()[c], &columns[c]});
  return fields;
}

/// The columns as the parts of one array stacked along its first axis.
std::vector<const std::vector<double>*> stacked(const std::vector<std::vector<double>>& columns) {
  std::vector<const std::vector<double>*> parts;
  for (const auto& c : columns) parts.push_back(&c);
  return parts;
}

Json point_json(const StressPoint& p) {
  return {{"max", p.value}, {"x", p.x}, {"y", p.y}, {"z", p.z}};
}

}  // namespace

Json stress_json(const Case& input, const StressReport& report) {
  const StressReportOptions& settings = input.stress;
  Json profiles = Json::array();
  for (const StressProfile& p : report.profiles)
    profiles.push_back(
        {{"file", "profile_" + p.name + ".csv"},
         {"x", p.at[0]},
         {"y", p.at[1]},
         {"tau_max", {{"max", p.tau_max_peak.value}, {"z", p.tau_max_peak.z}}},
         {"von_mises", {{"max", p.von_mises_peak.value}, {"z", p.von_mises_peak.z}}}});
  Json planes = Json::array();
  for (std::size_t k = 0; k < report.planes.size(); ++k) {
    const std::string stem = "plane_" + std::to_string(k + 1);
    planes.push_back({{"z", report.planes[k].z}, {"vti", stem + ".vti"}, {"npy", stem + ".npy"}});
  }
  Json volume = nullptr;
  if (report.volume)
    volume = {{"vti", "volume.vti"},
              {"npy", "volume.npy"},
              {"depths", report.volume->depths},
              {"dz", report.volume->dz}};
  const PeriodicGrid& grid = report.map_grid;
  Json stress = {{"method", to_string(report.solution.method)},
                 {"halfspace_nu", report.halfspace_nu},
                 {"mean_stress", to_string(report.mean_stress)},
                 {"mean_in_plane_stress", report.mean_in_plane_stress},
                 {"nominal_pressure", report.nominal_pressure},
                 {"max_depth", report.max_depth},
                 {"criterion", to_string(settings.criterion)},
                 {"tau_max", point_json(report.maxima.tau_max)},
                 {"von_mises", point_json(report.maxima.von_mises)},
                 {"tensile", point_json(report.maxima.tensile)},
                 {"fields", stress_field_names()},
                 {"profiles", profiles},
                 {"planes", planes},
                 {"volume", volume},
                 {"map_grid", {grid.nx, grid.ny}},
                 {"cell", {grid.lx, grid.ly}},
                 {"maxima_bounded", report.maxima_bounded}};
  if (!report.maxima_bounded) {
    stress["maxima_note"] =
        "the contact pressure of this indenter is unbounded, and so are the stresses at the "
        "surface there; tau_max and von_mises are the largest values the search reached and "
        "depend on its resolution";
  }
  const Friction& friction = settings.field.friction;
  const std::optional<double>& beta = input.problem.material.dundurs_beta;
  stress["friction"] = {{"coefficient", friction.coefficient},
                        {"direction", friction.direction * 180.0 / std::numbers::pi},
                        {"dundurs_beta", beta ? Json(*beta) : Json(nullptr)}};
  stress["yield_stress"] = settings.yield_stress ? Json(*settings.yield_stress) : Json(nullptr);
  if (report.interface) {
    const InterfaceStress& i = *report.interface;
    stress["interface"] = {{"depth", i.depth},
                           {"normal_max", point_json(i.normal_max)},
                           {"normal_min", point_json(i.normal_min)},
                           {"shear_max", point_json(i.shear_max)},
                           {"mean_normal", i.mean_normal},
                           {"note", "on the map grid's points, at the first layer's bottom"}};
  }
  if (report.yield_onset) {
    const YieldOnset& onset = *report.yield_onset;
    if (onset.reached) {
      stress["yield_onset"] = {{"nominal_pressure", onset.nominal_pressure},
                               {"load_per_indenter", json_number(onset.load_per_indenter)},
                               {"x", onset.where.x},
                               {"y", onset.where.y},
                               {"z", onset.where.z},
                               {"at_surface", onset.where.z <= 1e-9 * report.max_depth},
                               {"measure", onset.where.value},
                               {"solves", onset.solves}};
    } else {
      stress["yield_onset"] = {
          {"nominal_pressure", nullptr}, {"note", onset.note}, {"solves", onset.solves}};
    }
  }
  stress["seconds"] = report.seconds;
  return stress;
}

std::vector<OutputFile> stress_files(const Case& input, const StressReport& report) {
  Json summary = summary_json(input, report.solution);
  summary["stress"] = stress_json(input, report);
  std::vector<OutputFile> files = {{"summary.json", json_text(summary)}};
  for (const StressProfile& p : report.profiles)
    files.push_back({"profile_" + p.name + ".csv", profile_csv(p)});
  const PeriodicGrid& grid = report.map_grid;
  const auto nx = static_cast<std::size_t>(grid.nx), ny = static_cast<std::size_t>(grid.ny);
  const std::size_t nf = stress_field_names().size();
  const bool vti = input.output.writes_format("vti"), npy = input.output.writes_format("npy");
  for (std::size_t k = 0; k < report.planes.size(); ++k) {
    const StressMap& map = report.planes[k];
    const std::string stem = "plane_" + std::to_string(k + 1);
    if (vti)
      files.push_back({stem + ".vti", "", [&grid, &map](ByteSink& sink) {
                         write_vti(sink, grid, 1, std::max(grid.dx(), grid.dy()), map.z,
                                   named(map.fields));
                       }});
    if (npy)
      files.push_back({stem + ".npy", "", [nf, nx, ny, &map](ByteSink& sink) {
                         write_npy(sink, {nf, nx, ny}, stacked(map.fields));
                       }});
  }
  if (report.volume) {
    const StressVolume& v = *report.volume;
    if (vti)
      files.push_back({"volume.vti", "", [&grid, &v](ByteSink& sink) {
                         write_vti(sink, grid, v.depths, v.dz, 0.0, named(v.fields));
                       }});
    if (npy)
      files.push_back(
          {"volume.npy", "", [nf, nx, ny, &v](ByteSink& sink) {
             write_npy(sink, {nf, nx, ny, static_cast<std::size_t>(v.depths)}, stacked(v.fields));
           }});
  }
  return files;
}

std::string pressure_grid_csv(const SingleLevelSolution& solution, int radii, int angles) {
  radii = std::max(radii, 2);
  angles = std::max(angles, 1);
  const double a = solution.contact_radius;
  std::string out = "r,theta,x,y,pressure\n";
  for (int i = 0; i < radii; ++i) {
    const double r = a * static_cast<double>(i) / static_cast<double>(radii - 1);
    for (int j = 0; j < angles; ++j) {
      const double theta = 2.0 * std::numbers::pi * static_cast<double>(j) / angles;
      out += csv_line(
          {r, theta, r * std::cos(theta), r * std::sin(theta), solution.pressure(r, theta)});
    }
  }
  return out;
}

std::string pressure_profile_csv(const Problem& problem, const SingleLevelSolution& solution,
                                 int points) {
  points = std::max(points, 2);
  // Direction of a nearest neighbour, and halfway to the next one: the gap between spots.
  const auto [neighbour, gap] = problem.lattice.neighbour_and_gap_angles();
  const double a = solution.contact_radius;
  const double a_iso = solution.isolated.contact_radius;
  const double extent = std::isfinite(a_iso) ? std::max(a, a_iso) : a;
  // isolated_pressure is per unit E* for smooth shapes, per unit load for the flat punch.
  const double scale =
      problem.indenter().smooth() ? problem.material.contact_modulus : solution.load_per_indenter;
  std::string out = "r,r_over_a,pressure_neighbour,pressure_gap,pressure_isolated\n";
  for (int k = 0; k < points; ++k) {
    const double r = extent * static_cast<double>(k) / static_cast<double>(points - 1);
    const double isolated =
        std::isfinite(a_iso) ? scale * problem.indenter().isolated_pressure(r, a_iso) : kNaN;
    out +=
        csv_line({r, r / a, solution.pressure(r, neighbour), solution.pressure(r, gap), isolated});
  }
  return out;
}

std::string level_profile_csv(const Problem& problem, const MultiLevelSolution& solution,
                              std::size_t level, int points) {
  points = std::max(points, 2);
  const LevelSolution& s = solution.levels.at(level);
  const Indenter& indenter = problem.basis[level].indenter;
  const SiteDirections directions = site_directions(problem, level);
  // through the level's own peak where it lies off the axis, else along the neighbour
  const double peak =
      std::isfinite(s.max_pressure_angle) ? s.max_pressure_angle : directions.neighbour;
  const IsolatedReference iso =
      isolated_reference(indenter, problem.material.contact_modulus, s.load_per_indenter);
  const double a = s.contact_radius;
  const double extent = std::isfinite(iso.contact_radius) ? std::max(a, iso.contact_radius) : a;
  std::string out = "r,r_over_a,pressure_neighbour,pressure_gap,pressure_peak,pressure_isolated\n";
  for (int k = 0; k < points; ++k) {
    const double r = extent * static_cast<double>(k) / static_cast<double>(points - 1);
    const double isolated =
        problem.material.contact_modulus * indenter.isolated_pressure(r, iso.contact_radius);
    out += csv_line({r, r / a, s.pressure(r, directions.neighbour), s.pressure(r, directions.gap),
                     s.pressure(r, peak), isolated});
  }
  return out;
}

}  // namespace pericontact
