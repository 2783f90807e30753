#include "pericontact/fft/periodic_method.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/io/height_map_reader.hpp"
#include "pericontact/io/writers.hpp"

namespace pericontact {
namespace {

using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

/// The radius of a spot as reported: the sub-pixel radius where the spot is round, else the
/// radius of the disc of the spot's pixel area.
double best_radius(const Spot& spot) {
  return std::isfinite(spot.subpixel_radius) ? spot.subpixel_radius : spot.equivalent_radius;
}
/// The area of that disc: the sub-pixel area of a round spot, the pixel area of any other.
double best_area(const Spot& spot) { return kPi * best_radius(spot) * best_radius(spot); }

/// Neighbouring spots have joined on the grid: fewer spots than indenters (and some contact).
bool joined(int spots, int indenters) { return spots > 0 && spots < indenters; }

PeriodicFigures figures_of(const FftSolution& field, const std::vector<Spot>& spots) {
  PeriodicFigures f;
  const double cell = field.grid.lx * field.grid.ly;
  double radius_sum = 0.0, area = 0.0;
  for (const Spot& spot : spots) {
    radius_sum += best_radius(spot);
    area += best_area(spot);
  }
  f.spots = static_cast<int>(spots.size());
  f.contact_radius = spots.empty() ? 0.0 : radius_sum / static_cast<double>(spots.size());
  f.contact_area_fraction = area / cell;
  f.pixel_area_fraction = field.contact_fraction;
  f.max_pressure = field.max_pressure;
  f.nominal_pressure = field.nominal_pressure;
  f.approach = field.approach;
  return f;
}

/// 2 x 2 block means of a height map with even sizes (the coarse grid of a height map).
HeightMap coarsen(const HeightMap& map) {
  HeightMap out;
  out.grid = {map.grid.lx, map.grid.ly, map.grid.nx / 2, map.grid.ny / 2};
  out.height.resize(out.grid.size());
  const int ny = map.grid.ny, cy = out.grid.ny;
  for (int i = 0; i < out.grid.nx; ++i) {
    for (int j = 0; j < cy; ++j) {
      const auto at = [&](int a, int b) {
        return map.height[static_cast<std::size_t>(a) * ny + b];
      };
      out.height[static_cast<std::size_t>(i) * cy + j] =
          0.25 * (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) +
                  at(2 * i + 1, 2 * j + 1));
    }
  }
  return out;
}

/// A field of one grid sampled at the pixel centres of another (nearest pixel).
std::vector<double> resample(const FftSolution& from, const PeriodicGrid& to) {
  std::vector<double> out(to.size());
  const PeriodicGrid& g = from.grid;
  for (int i = 0; i < to.nx; ++i) {
    const int si = std::min(g.nx - 1, static_cast<int>(to.x(i) / g.dx()));
    for (int j = 0; j < to.ny; ++j) {
      const int sj = std::min(g.ny - 1, static_cast<int>(to.y(j) / g.dy()));
      out[static_cast<std::size_t>(i) * to.ny + j] =
          from.pressure[static_cast<std::size_t>(si) * g.ny + sj];
    }
  }
  return out;
}

/// The radius the grid is built for: the localization method's, else (beyond touching, or a
/// load it does not take) a fraction of the pitch.
double radius_estimate(const Case& input, const LoadSpec& load) {
  const Problem& problem = input.problem;
  const double half_pitch = 0.5 * problem.lattice.nearest_distance();
  if (!problem.indenter.smooth()) return problem.indenter.radius();
  if (load.kind == LoadKind::approach) {
    if (load.value <= 0.0) return half_pitch;  // at or before the first touch: no contact
    // The spots at the approach delta are no larger than the geometric overlap f(r) = delta.
    double lo = 0.0, hi = half_pitch;
    if (problem.indenter.height(hi) <= load.value) return half_pitch;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (problem.indenter.height(mid) < load.value ? lo : hi) = mid;
    }
    return std::max(0.7 * lo, 0.02 * half_pitch);
  }
  try {
    return LocalizationSolver(problem, input.localization).solve(load).contact_radius;
  } catch (const ModelLimitError&) {
    return half_pitch;
  }
}

}  // namespace

PeriodicGrid choose_grid(const Case& input, double radius) {
  const RectangularCell cell = rectangular_cell(input.problem.lattice);
  PeriodicGrid grid{cell.lx, cell.ly, input.fft.nx, input.fft.ny};
  if (grid.nx > 0) return grid;
  const double ppr = input.fft.points_per_radius;
  const double dx = radius / ppr;
  const double nx = std::ceil(cell.lx / dx), ny = std::ceil(cell.ly / dx);
  if (nx > static_cast<double>(kMaxGridSide) || ny > static_cast<double>(kMaxGridSide) ||
      !grid_shape_allowed(static_cast<std::int64_t>(nx), static_cast<std::int64_t>(ny), 1, 1)) {
    throw InputError("solver.points_per_radius", format_value(ppr),
                     "the grid would be " + format_value(nx) + " x " + format_value(ny) +
                         " pixels for the estimated contact radius " + format_value(radius) +
                         " (at most 16384 per side and 2^25 in all); lower points_per_radius or "
                         "give solver.grid = [nx, ny]");
  }
  grid.nx = smooth_size(std::max(8, static_cast<int>(nx)));
  grid.ny = smooth_size(std::max(8, static_cast<int>(ny)));
  return grid;
}

PeriodicResult solve_periodic(const Case& input, const LoadSpec& load,
                              const std::function<void(const std::string&)>& progress,
                              double radius_hint) {
  const auto start = std::chrono::steady_clock::now();
  const Problem& problem = input.problem;
  PeriodicResult result;
  const double modulus = problem.material.contact_modulus;
  const bool lattice = !input.surface.has_value();
  // The sub-pixel edge law (p ~ s^1/2) holds for smooth surfaces, not at a flat punch's edge.
  const bool subpixel = !lattice || problem.indenter.smooth();

  double nominal = kNaN;
  if (lattice) {
    const RectangularCell cell = rectangular_cell(problem.lattice);
    result.indenters_per_cell = static_cast<int>(cell.centres.size());
    // (a grid given in the case, or a caller's radius, needs no estimate: near touching that
    // saves a localization solve of up to seconds)
    const double radius = input.fft.nx > 0    ? 0.0
                          : radius_hint > 0.0 ? radius_hint
                                              : radius_estimate(input, load);
    const PeriodicGrid grid = choose_grid(input, radius);
    result.surface = lattice_surface(problem, grid.nx, grid.ny);
  } else {
    result.surface = read_height_map(input.surface->path, input.surface->lx, input.surface->ly);
  }
  switch (load.kind) {
    case LoadKind::nominal_pressure:
      nominal = load.value;
      break;
    case LoadKind::load_per_indenter:
      nominal = load.value * problem.lattice.density();
      break;
    case LoadKind::approach:
      break;
    case LoadKind::contact_radius:
      throw InputError("load.contact_radius", format_value(load.value),
                       "a prescribed contact radius is a load of the localization method only");
  }
  const auto run = [&](const HeightMap& surface, const std::vector<double>& first) {
    PeriodicContactSolver solver(surface, modulus, input.fft.solver);
    return load.kind == LoadKind::approach ? solver.solve_approach(load.value, first)
                                           : solver.solve_nominal_pressure(nominal, first);
  };
  const PeriodicGrid& fine = result.surface.grid;
  std::vector<double> first;
  if (input.fft.error_estimate) {
    HeightMap coarse;
    if (lattice && fine.nx >= 8 && fine.ny >= 8) {
      const int cx = smooth_size((fine.nx + 1) / 2), cy = smooth_size((fine.ny + 1) / 2);
      coarse = lattice_surface(problem, cx, cy);
    } else if (!lattice && fine.nx % 2 == 0 && fine.ny % 2 == 0 && fine.nx >= 8 && fine.ny >= 8) {
      coarse = coarsen(result.surface);
    }
    if (!coarse.height.empty()) {
      if (progress) {
        progress("coarse grid " + std::to_string(coarse.grid.nx) + " x " +
                 std::to_string(coarse.grid.ny) + " (error estimate)");
      }
      const FftSolution field = run(coarse, {});
      result.coarse = figures_of(field, find_spots(field, modulus, subpixel));
      result.coarse_grid = coarse.grid;
      first = resample(field, fine);  // the coarse contact set starts the fine solve
    }
  }
  if (progress) {
    progress("grid " + std::to_string(fine.nx) + " x " + std::to_string(fine.ny));
  }
  result.field = run(result.surface, first);
  result.spots = find_spots(result.field, modulus, subpixel);
  result.figures = figures_of(result.field, result.spots);
  if (lattice) result.load_per_indenter = result.field.nominal_pressure / problem.lattice.density();
  result.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

SingleLevelSolution as_single_level(const Case& input, const PeriodicResult& result) {
  const Problem& problem = input.problem;
  SingleLevelSolution s;
  const PeriodicFigures& f = result.figures;
  s.contact_radius = f.contact_radius;
  s.nominal_pressure = f.nominal_pressure;
  s.load_per_indenter = result.load_per_indenter;
  // An unbounded peak (cone tip, punch edge): the largest pixel pressure only measures the
  // pixel, and none is reported (as by the localization method).
  s.max_pressure = pressure_bounded(input) ? f.max_pressure : kNaN;
  s.contact_area_fraction = f.contact_area_fraction;
  s.centre_pressure = kNaN;
  s.centre_pressure_spread = kNaN;
  s.max_pressure_radius = kNaN;
  s.max_pressure_angle = kNaN;
  s.mean_pressure = kNaN;
  s.isolated = IsolatedReference{"none", kNaN, kNaN, kNaN, kNaN};
  s.report.iterations = result.field.report.iterations;
  s.report.seconds = result.field.report.seconds;
  if (input.surface) return s;
  const PeriodicGrid& g = result.field.grid;
  const RectangularCell cell = rectangular_cell(problem.lattice);
  s.mean_pressure = s.load_per_indenter / (kPi * s.contact_radius * s.contact_radius);
  if (problem.indenter.bounded_pressure()) {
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
        s.max_pressure_angle = theta < 0.0 ? theta + 2.0 * kPi : theta;
      }
    }
  }
  s.isolated = isolated_reference(problem, s.load_per_indenter);
  return s;
}

DiscretisationError discretisation_error(const Case& input, const PeriodicResult& result) {
  DiscretisationError e;
  if (!result.coarse) return e;
  const PeriodicFigures& c = *result.coarse;
  const PeriodicFigures& f = result.figures;
  const auto relative = [](double fine, double coarse) {
    return std::isfinite(fine) && std::isfinite(coarse) && fine != 0.0
               ? std::abs(coarse - fine) / std::abs(fine)
               : kNaN;
  };
  e.contact_radius = relative(f.contact_radius, c.contact_radius);
  e.contact_area_fraction = relative(f.contact_area_fraction, c.contact_area_fraction);
  if (pressure_bounded(input)) e.max_pressure = relative(f.max_pressure, c.max_pressure);
  e.nominal_pressure = relative(f.nominal_pressure, c.nominal_pressure);
  return e;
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
        {{"area", best_area(spot)},
         {"equivalent_radius", best_radius(spot)},
         {"pixel_area", spot.area},
         {"pixel_radius", spot.equivalent_radius},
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
  if (!input.surface) {
    j["spots_joined"] = joined(static_cast<int>(result.spots.size()), result.indenters_per_cell);
  }
  Json error = {{"method",
                 "relative difference from the same solve on a grid of half the resolution; "
                 "for pixel-counted areas (first order) the fine grid's error is about this "
                 "large, for sub-pixel radii and the peak pressure it is an upper bound"}};
  if (result.coarse) {
    const DiscretisationError e = discretisation_error(input, result);
    error["coarse_grid"] = {result.coarse_grid.nx, result.coarse_grid.ny};
    error["contact_radius"] = json_number(e.contact_radius);
    error["contact_area_fraction"] = json_number(e.contact_area_fraction);
    error["max_pressure"] = json_number(e.max_pressure);
    error["nominal_pressure"] = json_number(e.nominal_pressure);
    error["coarse_spots_per_cell"] = result.coarse->spots;
    if (!input.surface) {
      error["coarse_spots_joined"] = joined(result.coarse->spots, result.indenters_per_cell);
    }
  } else {
    for (const char* key : {"coarse_grid", "contact_radius", "contact_area_fraction",
                            "max_pressure", "nominal_pressure", "coarse_spots_per_cell"}) {
      error[key] = nullptr;
    }
    if (!input.surface) error["coarse_spots_joined"] = nullptr;
    error["note"] = !input.fft.error_estimate
                        ? "solver.error_estimate = false"
                        : (input.surface ? "a height map needs even nx, ny >= 8 for the coarse grid"
                                         : "the grid is too small (below 8 pixels) to halve");
  }
  j["discretisation_error"] = error;
  return j;
}

}  // namespace pericontact
