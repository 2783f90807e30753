/// Output files of pericontact: summary.json, the pressure CSV files and the sweep curve.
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
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "pericontact/geometry/surface.hpp"
#include "pericontact/version.hpp"

namespace pericontact {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// (isolated - periodic) / periodic; NaN where either is not finite or periodic is 0.
double relative(double isolated, double periodic) {
  if (!std::isfinite(isolated) || !std::isfinite(periodic) || periodic == 0.0) return kNaN;
  return (isolated - periodic) / periodic;
}

bool is_sphere(const Problem& problem) {
  return problem.has_indenters() && problem.indenter().kind() == ShapeKind::sphere &&
         std::isfinite(problem.indenter().radius());
}

/// Neighbouring spots have joined on the grid: fewer spots than indenters (and some contact).
bool joined(int spots, int indenters) { return spots > 0 && spots < indenters; }

/// Whether the case is a lattice of indenters (a height map has no pitch, radius or load per
/// indenter to scale by).
bool has_indenters(const Case& input) { return input.problem.has_indenters(); }

/// The seed's dimensionless groups (section 4): a' = a/R, l' = l/R, P' = pi P/(2 E* R^2),
/// pbar' = pi pbar/(2 E*), p' = pi p/(2 E*). R only exists for the sphere (NaN otherwise).
struct Groups {
  double a_over_R = kNaN;
  double l_over_R = kNaN;
  double P_prime = kNaN;
  double hertz_a_over_R = kNaN;
  double a_over_l = kNaN;
  double pbar_prime = kNaN;
  double p_max_prime = kNaN;
};

Groups groups(const Case& input, const SingleLevelSolution& solution) {
  const Problem& problem = input.problem;
  Groups g;
  const double modulus = problem.material.contact_modulus;
  const double pitch = problem.lattice.nearest_distance();
  g.pbar_prime = std::numbers::pi * solution.nominal_pressure / (2.0 * modulus);
  g.p_max_prime = std::numbers::pi * solution.max_pressure / (2.0 * modulus);
  if (!has_indenters(input)) return g;
  g.a_over_l = solution.contact_radius / pitch;
  if (is_sphere(problem)) {
    const double radius = problem.indenter().radius();
    g.a_over_R = solution.contact_radius / radius;
    g.l_over_R = pitch / radius;
    g.P_prime = std::numbers::pi * solution.load_per_indenter / (2.0 * modulus * radius * radius);
    g.hertz_a_over_R = solution.isolated.contact_radius / radius;
  }
  return g;
}

struct Differences {
  double contact_radius = kNaN;
  double contact_area = kNaN;
  double max_pressure = kNaN;
  double mean_pressure = kNaN;
};

Differences differences(const SingleLevelSolution& solution) {
  const double a = solution.contact_radius;
  const double a_iso = solution.isolated.contact_radius;
  return {relative(a_iso, a), relative(a_iso * a_iso, a * a),
          relative(solution.isolated.max_pressure, solution.max_pressure),
          relative(solution.isolated.mean_pressure, solution.mean_pressure)};
}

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

std::string random_suffix() {
  static std::mt19937_64 engine{std::random_device{}()};
  static const char* digits = "0123456789abcdef";
  std::string suffix;
  std::uint64_t bits = engine();
  for (int i = 0; i < 8; ++i, bits >>= 4) suffix += digits[bits & 0xF];
  return suffix;
}

}  // namespace

Json summary_json(const Case& input, const SingleLevelSolution& solution) {
  const Problem& problem = input.problem;
  const Groups g = groups(input, solution);
  const Differences d = differences(solution);
  const IsolatedReference& iso = solution.isolated;
  const LocalizationReport& report = solution.report;

  Json dimensionless = {{"a_over_l", json_number(g.a_over_l)},
                        {"pbar_prime", json_number(g.pbar_prime)},
                        {"p_max_prime", json_number(g.p_max_prime)}};
  if (has_indenters(input) && is_sphere(problem)) {
    dimensionless["a_over_R"] = json_number(g.a_over_R);
    dimensionless["l_over_R"] = json_number(g.l_over_R);
    dimensionless["P_prime"] = json_number(g.P_prime);
    dimensionless["hertz_a_over_R"] = json_number(g.hertz_a_over_R);
  }

  return {
      {"version", version},
      {"source", input.source},
      {"contact_radius", json_number(solution.contact_radius)},
      {"load_per_indenter", json_number(solution.load_per_indenter)},
      {"nominal_pressure", json_number(solution.nominal_pressure)},
      {"max_pressure", json_number(solution.max_pressure)},
      {"centre_pressure", json_number(solution.centre_pressure)},
      {"centre_pressure_spread", json_number(solution.centre_pressure_spread)},
      {"mean_pressure", json_number(solution.mean_pressure)},
      {"max_pressure_location",
       {{"r", json_number(solution.max_pressure_radius)},
        {"theta", json_number(solution.max_pressure_angle)}}},
      {"contact_area_fraction", json_number(solution.contact_area_fraction)},
      {"touching_radius",
       json_number(has_indenters(input) ? 0.5 * problem.lattice.nearest_distance() : kNaN)},
      {"isolated_reference_name", iso.name},
      {"hertz",
       {{"name", iso.name},
        {"contact_radius", json_number(iso.contact_radius)},
        {"max_pressure", json_number(iso.max_pressure)},
        {"mean_pressure", json_number(iso.mean_pressure)},
        {"approach", json_number(iso.approach)}}},
      {"relative_difference",
       {{"convention", has_indenters(input)
                           ? "(isolated - periodic) / periodic at the same load per indenter; > "
                             "0 means the isolated indenter (" +
                                 iso.name + ") gives the larger value"
                           : std::string("no isolated reference for a height map")},
        {"contact_radius", json_number(d.contact_radius)},
        {"contact_area", json_number(d.contact_area)},
        {"max_pressure", json_number(d.max_pressure)},
        {"mean_pressure", json_number(d.mean_pressure)}}},
      {"solver",
       {{"method", "localization"},
        {"rings", report.rings},
        {"radial_nodes", report.radial_nodes},
        {"angular_nodes", report.angular_nodes},
        {"unknowns", report.unknowns},
        {"symmetry_order", report.symmetry_order},
        {"neighbours", report.neighbours},
        {"outer_radius", json_number(report.outer_radius)},
        {"iterations", report.iterations},
        {"solve_seconds", json_number(report.seconds)}}},
      {"dimensionless", dimensionless},
      {"input", input.resolved},
  };
}

std::vector<std::string> curve_columns() {
  return {"contact_radius",
          "load_per_indenter",
          "nominal_pressure",
          "max_pressure",
          "centre_pressure",
          "mean_pressure",
          "contact_area_fraction",
          "hertz_contact_radius",
          "hertz_max_pressure",
          "hertz_mean_pressure",
          "relative_difference_contact_radius",
          "relative_difference_contact_area",
          "relative_difference_max_pressure",
          "a_over_l",
          "pbar_prime",
          "p_max_prime",
          "a_over_R",
          "P_prime",
          "hertz_a_over_R",
          "iterations"};
}

std::vector<double> curve_row(const Case& input, const SingleLevelSolution& solution) {
  const Groups g = groups(input, solution);
  const Differences d = differences(solution);
  return {solution.contact_radius,
          solution.load_per_indenter,
          solution.nominal_pressure,
          solution.max_pressure,
          solution.centre_pressure,
          solution.mean_pressure,
          solution.contact_area_fraction,
          solution.isolated.contact_radius,
          solution.isolated.max_pressure,
          solution.isolated.mean_pressure,
          d.contact_radius,
          d.contact_area,
          d.max_pressure,
          g.a_over_l,
          g.pbar_prime,
          g.p_max_prime,
          g.a_over_R,
          g.P_prime,
          g.hertz_a_over_R,
          static_cast<double>(solution.report.iterations)};
}

std::string curve_csv(const std::vector<std::vector<double>>& rows) {
  return curve_csv(rows, curve_columns());
}

std::string curve_csv(const std::vector<std::vector<double>>& rows,
                      const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += columns[i];
  }
  out += '\n';
  for (const auto& row : rows) out += csv_line(row);
  return out;
}

void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path folder(dir);
  std::error_code error;
  const bool existed = fs::exists(folder, error);
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot create the output folder " + folder.string() +
                             (error ? ": " + error.message() : ""));
  }
  std::vector<fs::path> temporaries;
  const auto fail = [&](const fs::path& path, const std::string& why) {
    std::error_code ignored;
    for (const auto& temporary : temporaries) fs::remove(temporary, ignored);
    if (!existed) fs::remove(folder, ignored);  // only removes it if still empty
    throw std::runtime_error("cannot write " + path.string() + ": " + why);
  };
  // Write everything under temporary names first, then rename: a failure part-way leaves
  // neither half-written files nor a mixture of old and new results.
  for (const auto& [name, content] : files) {
    const fs::path target = folder / name;
    const fs::path temporary = folder / (name + ".tmp-" + random_suffix());
    temporaries.push_back(temporary);
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail(target, "cannot open " + temporary.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) fail(target, "write error");
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path target = folder / files[i].first;
    fs::rename(temporaries[i], target, error);
    if (error) {
      std::vector<fs::path> remaining(temporaries.begin() + static_cast<std::ptrdiff_t>(i),
                                      temporaries.end());
      temporaries = std::move(remaining);
      fail(target, error.message());
    }
  }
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

Json json_number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

SingleLevelSolution as_single_level(const Case& input, const PeriodicResult& result) {
  const Problem& problem = input.problem;
  SingleLevelSolution s;
  const PeriodicFigures& f = result.figures;
  s.contact_radius = f.contact_radius;
  s.nominal_pressure = f.nominal_pressure;
  s.load_per_indenter = result.load_per_indenter;
  // An unbounded peak (cone tip, punch edge): the largest pixel pressure only measures the
  // pixel, and none is reported (as by the localization method).
  s.max_pressure = pressure_bounded(input.problem) ? f.max_pressure : kNaN;
  s.contact_area_fraction = f.contact_area_fraction;
  s.centre_pressure = kNaN;
  s.centre_pressure_spread = kNaN;
  s.max_pressure_radius = kNaN;
  s.max_pressure_angle = kNaN;
  s.mean_pressure = kNaN;
  s.isolated = IsolatedReference{"none", kNaN, kNaN, kNaN, kNaN};
  s.report.iterations = result.field.report.iterations;
  s.report.seconds = result.field.report.seconds;
  if (!input.problem.has_indenters()) return s;
  const PeriodicGrid& g = result.field.grid;
  const RectangularCell cell = rectangular_cell(problem.lattice);
  s.mean_pressure = s.load_per_indenter / (std::numbers::pi * s.contact_radius * s.contact_radius);
  if (problem.indenter().bounded_pressure()) {
    s.centre_pressure =
        interpolate_periodic(g, result.field.pressure, cell.centres[0][0], cell.centres[0][1]);
  }
  // Where the pressure is largest, relative to the nearest indenter centre.
  if (!result.spots.empty()) {
    const Vec2 at = result.spots.front().max_pressure_at;
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& c : cell.centres) {
      const double dx = periodic_offset(at[0] - c[0], g.lx);
      const double dy = periodic_offset(at[1] - c[1], g.ly);
      const double r = std::hypot(dx, dy);
      if (r < best) {
        best = r;
        const double theta = std::atan2(dy, dx);
        s.max_pressure_radius = r;
        s.max_pressure_angle = theta < 0.0 ? theta + 2.0 * std::numbers::pi : theta;
      }
    }
  }
  s.isolated = isolated_reference(problem, s.load_per_indenter);
  return s;
}


Json periodic_summary_json(const Case& input, const PeriodicResult& result) {
  const SingleLevelSolution single = as_single_level(input, result);
  Json j = summary_json(input, single);
  const FftSolution& field = result.field;
  const FftReport& report = field.report;
  const PeriodicGrid& g = field.grid;
  j["approach"] = json_number(field.approach);
  j["pixel_area_fraction"] = json_number(result.figures.pixel_area_fraction);
  j["cell"] = {{"lx", g.lx}, {"ly", g.ly}, {"indenters", result.indenters_per_cell}};
  j["solver"] = {
      {"method", "fft"},
      {"kernel", to_string(input.fft.solver.kernel)},
      {"grid", {g.nx, g.ny}},
      {"pixel_size", {g.dx(), g.dy()}},
      {"points_per_radius", json_number(result.figures.contact_radius / std::max(g.dx(), g.dy()))},
      {"iterations", report.iterations},
      {"convolutions", report.convolutions},
      {"residual", json_number(report.residual)},
      {"tolerance", input.fft.solver.tolerance},
      {"converged", report.converged},
      {"solve_seconds", json_number(report.seconds)},
      {"setup_seconds", json_number(report.setup_seconds)},
      {"total_seconds", json_number(result.total_seconds)},
      {"threads", report.threads}};
  Json spots = Json::array();
  for (const Spot& spot : result.spots) {
    spots.push_back(
        {{"area", spot.area},
         {"equivalent_radius", spot.equivalent_radius},
         {"pixel_area", spot.pixel_area},
         {"pixel_radius", spot.pixel_radius},
         {"subpixel_radius", json_number(spot.subpixel_radius)},
         {"pixels", spot.pixels},
         {"load", spot.load},
         {"max_pressure", spot.max_pressure},
         {"max_pressure_at", {spot.max_pressure_at[0], spot.max_pressure_at[1]}},
         {"centroid", spot.wraps ? Json(nullptr) : Json({spot.centroid[0], spot.centroid[1]})},
         {"roundness", spot.roundness},
         {"wraps", spot.wraps}});
  }
  j["spots"] = spots;
  j["spots_per_cell"] = result.spots.size();
  if (input.problem.has_indenters()) {
    j["spots_joined"] = joined(static_cast<int>(result.spots.size()), result.indenters_per_cell);
  }
  Json error = {{"method",
                 "relative difference from the same solve on a grid of half the resolution; "
                 "for pixel-counted areas (first order) the fine grid's error is about this "
                 "large, for sub-pixel radii and the peak pressure it is an upper bound"}};
  if (result.coarse) {
    const DiscretisationError e = discretisation_error(input.problem, result);
    error["coarse_grid"] = {result.coarse_grid.nx, result.coarse_grid.ny};
    error["contact_radius"] = json_number(e.contact_radius);
    error["contact_area_fraction"] = json_number(e.contact_area_fraction);
    error["max_pressure"] = json_number(e.max_pressure);
    error["nominal_pressure"] = json_number(e.nominal_pressure);
    error["coarse_spots_per_cell"] = result.coarse->spots;
    if (input.problem.has_indenters()) {
      error["coarse_spots_joined"] = joined(result.coarse->spots, result.indenters_per_cell);
    }
  } else {
    for (const char* key : {"coarse_grid", "contact_radius", "contact_area_fraction",
                            "max_pressure", "nominal_pressure", "coarse_spots_per_cell"}) {
      error[key] = nullptr;
    }
    if (input.problem.has_indenters()) error["coarse_spots_joined"] = nullptr;
    error["note"] = !input.fft.error_estimate
                        ? "solver.error_estimate = false"
                        : (!input.problem.has_indenters() ? "a height map needs even nx, ny >= 8 for the coarse grid"
                                         : "the grid is too small (below 8 pixels) to halve");
  }
  j["discretisation_error"] = error;
  return j;
}


}  // namespace pericontact
