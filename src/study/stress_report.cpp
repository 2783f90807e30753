/// The stress report of a solved problem: profiles, maps, volume, maxima and the yield onset.
#include "pericontact/study/stress_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "pericontact/error.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {

void StressReportOptions::validate() const {
  if (max_depth < 0.0 || !std::isfinite(max_depth))
    throw InputError("max_depth", format_value(max_depth),
                     "must be > 0 (the depth the profiles reach), or 0 for the default");
  if (points < 2 || points > 100000)
    throw InputError("points", std::to_string(points),
                     "must be an integer in [2, 100000] (depths per profile)");
  if (yield_stress && (!(*yield_stress > 0.0) || !std::isfinite(*yield_stress)))
    throw InputError("yield_stress", format_value(*yield_stress),
                     "must be > 0 (the yield stress Y)");
  if (planes.size() > 1000)
    throw InputError("planes", std::to_string(planes.size()) + " depths", "at most 1000 planes");
  for (const double z : planes)
    if (!(z >= 0.0) || !std::isfinite(z))
      throw InputError("planes", format_value(z), "must be a list of depths >= 0");
  if (profile_points.size() > 1000)
    throw InputError("profile_points", std::to_string(profile_points.size()) + " points",
                     "at most 1000 points");
  for (const Vec2& p : profile_points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw InputError("profile_points", "[" + format_value(p[0]) + ", " + format_value(p[1]) + "]",
                       "must be finite [x, y] points");
  if (volume_depths < 2 || volume_depths > 4096)
    throw InputError("volume_depths", std::to_string(volume_depths),
                     "must be an integer in [2, 4096] (planes of the volume, 0 .. max_depth)");
  field.validate();
}

double report_max_depth(const Problem& problem, const StressReportOptions& options,
                        const Solution& solution) {
  if (options.max_depth > 0.0) return options.max_depth;
  double largest = 0.0;  // the largest spot's radius
  if (solution.fft) {
    for (const Spot& spot : solution.fft->spots)
      largest = std::max(largest, spot.equivalent_radius);
  } else {
    for (const SiteSolution& site : solution.sites)
      if (site.in_contact && std::isfinite(site.contact_radius))
        largest = std::max(largest, site.contact_radius);
  }
  if (!problem.has_indenters()) {
    const PeriodicGrid& g = problem.height_map->grid;
    return std::min(std::min(g.lx, g.ly), std::max(5.0 * largest, 20.0 * std::max(g.dx(), g.dy())));
  }
  const double l = problem.lattice.nearest_distance();
  return std::min(1.5 * l, std::max(5.0 * largest, 0.25 * l));
}

namespace {

/// The largest value of `measure` along the profile, refined between the samples next to the
/// largest sample by golden section (the profile is smooth there).
StressPoint profile_peak(const StressField& field, const StressProfile& profile,
                         const std::function<double(const StressTensor&)>& measure) {
  const std::vector<double>& z = profile.depths;
  // the largest finite sample (an unbounded pressure leaves the surface's stresses infinite)
  std::size_t best = z.size();
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double v = measure(profile.stress[k]);
    if (std::isfinite(v) && (best == z.size() || v > measure(profile.stress[best]))) best = k;
  }
  if (best == z.size())
    return {std::numeric_limits<double>::quiet_NaN(), profile.at[0], profile.at[1], 0.0};
  StressPoint out{measure(profile.stress[best]), profile.at[0], profile.at[1], z[best]};
  const auto value = [&](double depth) {
    return measure(field.at(profile.at[0], profile.at[1], depth));
  };
  double lo = z[best > 0 ? best - 1 : 0], hi = z[std::min(best + 1, z.size() - 1)];
  // only between finite neighbours
  if (best > 0 && !std::isfinite(measure(profile.stress[best - 1]))) lo = z[best];
  if (best + 1 < z.size() && !std::isfinite(measure(profile.stress[best + 1]))) hi = z[best];
  if (!(hi > lo)) return out;
  constexpr double kGolden = 0.6180339887498949;
  double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
  double fa = value(a), fb = value(b);
  for (int k = 0; k < 40 && hi - lo > 1e-9 * (z.back() - z.front()); ++k) {
    if (fa > fb) {
      hi = b, b = a, fb = fa;
      a = hi - kGolden * (hi - lo);
      fa = value(a);
    } else {
      lo = a, a = b, fa = fb;
      b = lo + kGolden * (hi - lo);
      fb = value(b);
    }
  }
  const double zm = fa > fb ? a : b;
  const double fm = std::max(fa, fb);
  if (std::isfinite(fm) && fm > out.value) out = {fm, profile.at[0], profile.at[1], zm};
  return out;
}

}  // namespace

void check_yield_onset(const Problem& problem, const StressReportOptions& options) {
  if (!options.yield_stress)
    throw InputError("yield_stress", "(missing)", "required for the yield onset");
  if (!problem.material.coating.empty())
    throw InputError("yield_stress", format_value(*options.yield_stress),
                     "one yield stress does not fit a coated body (its layer and substrate "
                     "yield apart): the yield onset of a coated half-space is not computed; "
                     "remove yield_stress (the stresses and their maxima are)");
  if (!pressure_bounded(problem))
    throw InputError("yield_stress", format_value(*options.yield_stress),
                     "the indenter (" + problem.indenter().describe() +
                         ") has an unbounded contact pressure (at the punch's edge, the cone's "
                         "tip, a power law with k <= 1), and so are the stresses there: yield "
                         "starts at any load. Remove yield_stress");
}

YieldOnset yield_onset(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
                       const StressReportOptions& stress, const Progress& progress) {
  check_yield_onset(problem, stress);
  const Solution solution = solve(problem, load, options);
  const StressField at_load(problem, solution, stress.field);
  const double max_depth = report_max_depth(problem, stress, solution);
  return yield_onset(problem, options, stress, at_load, stress_maxima(at_load, max_depth),
                     max_depth, progress);
}

YieldOnset yield_onset(const Problem& problem, const SolverOptions& options,
                       const StressReportOptions& s, const StressField& at_case_load,
                       const StressMaxima& maxima_at_case_load, double max_depth,
                       const Progress& progress) {
  check_yield_onset(problem, s);
  const double Y = *s.yield_stress;
  const bool fft = options.method == Method::fft;
  SolverOptions quick = options;
  quick.fft.error_estimate = false;  // the iterations need the field, not its error estimate
  const double density = problem.indenter_density();

  YieldOnset out;
  out.solves = 1;  // the case's own load
  double guess = fft ? 0.0 : at_case_load.contact_scale();
  if (fft && problem.has_indenters()) {
    // Every further solve on the grid of the case's own load: one resolution throughout, and
    // no grid of millions of pixels for a tiny spot.
    quick.fft.nx = at_case_load.map_grid().nx;
    quick.fft.ny = at_case_load.map_grid().ny;
  }
  // The search for the maximum starts, after the first solve, from the previous maximum's
  // location (the field changes little between the iterations); the converged load is checked
  // with a full search, and the iteration goes on with full searches if that finds more.
  std::optional<StressMaxima> previous = maxima_at_case_load;
  bool warm = true;
  // The measure's maximum at a load; throws ModelLimitError beyond the localization model.
  std::optional<LocalizationMethod> solver;
  std::optional<Solution> previous_solution;
  if (!fft) solver.emplace(problem, options.localization);
  auto evaluate = [&](const LoadSpec& load, double& pbar) {
    ++out.solves;
    const StressMaxima* start = warm && previous ? &*previous : nullptr;
    std::optional<StressField> field;
    if (fft) {
      field.emplace(problem, fft_solution(problem, solve_periodic(problem, load, quick.fft)),
                    s.field);
    } else {
      const Solution solution =
          solver->solve(load, previous_solution ? &*previous_solution : nullptr, guess);
      guess = solution.contact_radius;
      previous_solution = solution;
      field.emplace(problem, solution, s.field);
    }
    pbar = field->nominal_pressure();
    const StressMaxima maxima = stress_maxima(*field, max_depth, start);
    previous = maxima;
    const StressPoint where = criterion_point(maxima, s.criterion);
    if (progress) {
      char line[160];
      std::snprintf(line, sizeof line, "yield onset: solve %d, pbar = %.5g, max %s %.5g, Y = %.5g",
                    out.solves, pbar, s.criterion == YieldCriterion::tresca ? "s1-s3" : "vM",
                    where.value, Y);
      progress(line);
    }
    return where;
  };

  double p = at_case_load.nominal_pressure();
  StressPoint at = criterion_point(maxima_at_case_load, s.criterion);
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();  // measure < Y / > Y
  double limit = std::numeric_limits<double>::infinity();         // model limit (localization)
  StressPoint at_lo{};
  double prev_p = 0.0, prev_m = 0.0;
  int stalled = 0;  // load increases in a row that did not raise the measure
  for (int iteration = 0; iteration < 80; ++iteration) {
    const double m = at.value;
    if (m < Y) {
      lo = p, at_lo = at;
    } else {
      hi = p;
    }
    if (std::abs(m / Y - 1.0) < 1e-6 || (std::isfinite(hi) && hi / lo < 1.0 + 1e-9)) {
      if (warm) {
        // Confirm with a full search at this load; a larger maximum elsewhere reopens the
        // iteration (with full searches from now on).
        warm = false;
        double check = 0.0;
        const StressPoint full = evaluate({LoadKind::nominal_pressure, p}, check);
        if (full.value > m * (1.0 + 1e-9)) {
          at = full;
          hi = std::numeric_limits<double>::infinity();
          lo = 0.0;
          prev_p = 0.0;
          continue;
        }
      }
      out.reached = true;
      out.nominal_pressure = p;
      out.where = at;
      break;
    }
    if (!std::isfinite(hi) && prev_p > 0.0 && p > 1.5 * prev_p) {
      stalled = m <= prev_m * (1.0 + 1e-6) ? stalled + 1 : 0;
      if (stalled >= 2) {
        out.note =
            "the yield stress is not reached: the criterion's maximum stops growing with "
            "the load (" +
            format_value(m) + " at pbar = " + format_value(p) +
            "), as under complete contact, where it is proportional to pbar and may vanish";
        break;
      }
    }
    // Secant in log-log (a Hertz contact has m ~ pbar^(1/3) to start with), kept in the
    // bracket, and at most a factor 10 per step.
    double slope = 1.0 / 3.0;
    if (prev_p > 0.0 && prev_p != p && prev_m > 0.0 && m > 0.0)
      slope = std::clamp(std::log(m / prev_m) / std::log(p / prev_p), 0.1, 2.0);
    double next = m > 0.0 ? p * std::pow(Y / m, 1.0 / slope) : 10.0 * p;
    next = std::clamp(next, 0.1 * p, 10.0 * p);
    const double upper = std::min(hi, limit);
    if (lo > 0.0 && std::isfinite(upper)) {
      if (!(next > lo && next < upper)) next = std::sqrt(lo * upper);
    } else if (!(next < upper)) {
      next = std::isfinite(upper) ? 0.5 * (p + upper) : next;
    }
    // Below the model's limit the measure cannot reach Y where even growing as the cube of
    // the load (steeper than any contact gives; the secant's slope is at most 2) it stays below
    // it at the limit: the search need not pin the limit down (each solve there is the
    // slowest, the spots nearly touching).
    if (std::isfinite(limit) && !std::isfinite(hi) && lo > 0.0 &&
        (limit / lo < 1.0 + 1e-6 || at_lo.value * std::pow(limit / lo, 3.0) < Y)) {
      if (warm) {
        // the maximum at lo from a full search first: a larger one elsewhere goes on
        warm = false;
        double check = 0.0;
        const StressPoint full = evaluate({LoadKind::nominal_pressure, lo}, check);
        if (full.value > at_lo.value * (1.0 + 1e-9)) {
          p = lo, at = full, at_lo = full, prev_p = 0.0;
          continue;
        }
      }
      out.note =
          "the yield stress is not reached below the localization model's limit (the "
          "spots touch between pbar = " +
          format_value(lo, 6) + " and " + format_value(limit, 6) + ", where the maximum is " +
          format_value(at_lo.value, 6) + " against Y = " + format_value(Y, 6) +
          "); use solver.method = \"fft\"";
      break;
    }
    prev_p = p, prev_m = m;
    try {
      at = evaluate({LoadKind::nominal_pressure, next}, p);
    } catch (const ModelLimitError&) {
      limit = next;
      p = lo, at = at_lo;
      prev_p = 0.0;
      continue;
    } catch (const std::invalid_argument& error) {  // a load a method refuses
      out.note = "the search stopped at pbar = " + format_value(next) + ": " + error.what();
      break;
    } catch (const std::runtime_error& error) {  // a solve that failed
      out.note = "the search stopped at pbar = " + format_value(next) + ": " + error.what();
      break;
    }  // anything else (a progress callback that stops the run, no memory) goes to the caller
  }
  if (out.reached) {
    out.load_per_indenter = !problem.has_indenters() ? std::numeric_limits<double>::quiet_NaN()
                                                     : out.nominal_pressure / density;
  } else if (out.note.empty()) {
    out.note = "the search did not converge in " + std::to_string(out.solves) + " solves";
  }
  return out;
}

namespace {

/// The twelve stress fields of a set of points, one vector per field.
std::vector<std::vector<double>> field_columns(const std::vector<StressTensor>& stresses) {
  std::vector<std::vector<double>> columns(stress_field_names().size(),
                                           std::vector<double>(stresses.size()));
  for (std::size_t k = 0; k < stresses.size(); ++k) {
    const auto record = stress_record(stresses[k]);
    for (std::size_t c = 0; c < record.size(); ++c) columns[c][k] = record[c];
  }
  return columns;
}

}  // namespace

StressReport stress_report(const Problem& problem, const LoadSpec& load,
                           const SolverOptions& options, const StressReportOptions& stress,
                           const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (stress.yield_stress) check_yield_onset(problem, stress);  // before any solve
  StressReport report;
  const Progress solving =
      progress ? Progress([&](const std::string& m) { progress("solving: " + m); }) : Progress();
  report.solution = solve(problem, load, options, solving);
  if (const Friction& f = stress.field.friction; f.active()) {
    // The pressure is the frictionless one: exact where the bodies are elastically similar.
    const std::optional<double>& beta = problem.material.dundurs_beta;
    if (!beta) {
      report.solution.warnings.push_back(
          "friction: the pressure is the frictionless one, exact for elastically similar bodies "
          "(Dundurs' beta = 0); with the contact modulus alone beta is unknown: give indenter_E, "
          "indenter_nu, halfspace_E and halfspace_nu to have it checked");
    }  // a known beta: the FFT method solves it coupled, the localization method warns
  }
  const StressField field(problem, report.solution, stress.field);
  report.halfspace_nu = problem.material.halfspace_nu;
  report.mean_stress = stress.field.mean_stress;
  report.nominal_pressure = field.nominal_pressure();
  report.mean_in_plane_stress =
      mean_in_plane_stress(report.mean_stress, report.nominal_pressure, report.halfspace_nu);
  report.max_depth = report_max_depth(problem, stress, report.solution);
  report.map_grid = field.map_grid();
  const PeriodicGrid& grid = report.map_grid;
  const auto nx = static_cast<std::size_t>(grid.nx), ny = static_cast<std::size_t>(grid.ny);
  if (stress.volume) {  // before any stress is computed
    const auto points = nx * ny * static_cast<std::size_t>(stress.volume_depths);
    if (points > kMaxVolumePoints)
      throw InputError("volume_depths", std::to_string(stress.volume_depths),
                       "the volume would hold " + std::to_string(points) + " points (" +
                           std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                           std::to_string(stress.volume_depths) +
                           "), more than 2^24 = 16777216; use fewer depths or a coarser "
                           "map grid");
  }

  {
    // The request's work and memory before any stress is computed. Measured: a point of the
    // localization method's field about 7e4 operations (70 us; its near-region quadrature over
    // the spot nodes and the exact neighbours), of the FFT method's a plane 12 fields of one
    // transform each; each point's 12 doubles are kept.
    const double profiles = 2.0 + static_cast<double>(stress.profile_points.size()) +
                            (problem.basis.size() > 1 ? problem.basis.size() : 0.0);
    const double plane_points = static_cast<double>(nx * ny);
    const double planes = static_cast<double>(stress.planes.size()) +
                          (stress.volume ? static_cast<double>(stress.volume_depths) : 0.0);
    const bool fft = report.solution.method == Method::fft;
    // The localization method's near region holds (rho_1 + W)^2 / (4 l)^2 times the default's
    // spots.
    double reach = 1.0;
    if (!fft && problem.has_indenters()) {
      const SpotStressOptions spot = resolve_spot_options(problem.lattice, stress.field.spot);
      const double l = problem.lattice.nearest_distance();
      reach = std::max(1.0, std::pow((spot.near_radius + spot.blend_width) / (4.0 * l), 2));
    }
    const double per_point = fft ? 0.0 : 7e4 * reach;
    const double plane_work =
        fft ? 12.0 * 5.0 * plane_points * std::log2(std::max(2.0, plane_points))
            : per_point * plane_points;
    const double work = profiles * stress.points * (fft ? 2e3 : per_point) + planes * plane_work;
    const double bytes = 8.0 * 12.0 * (plane_points * planes + profiles * stress.points) * 2.0;
    const std::string key = stress.volume            ? "volume_depths"
                            : !stress.planes.empty() ? "map_grid"
                                                     : "points";
    const std::string value = key == "volume_depths" ? std::to_string(stress.volume_depths)
                              : key == "map_grid"
                                  ? std::to_string(grid.nx) + " x " + std::to_string(grid.ny)
                                  : std::to_string(stress.points);
    check_resources(key, value, bytes, work,
                    "the stresses at " +
                        format_value(profiles * stress.points + planes * plane_points, 3) +
                        " points (" + format_value(profiles, 3) + " profiles of " +
                        std::to_string(stress.points) + " depths, " + format_value(planes, 3) +
                        " planes of " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                        ") by the " + to_string(report.solution.method) + " method");
  }

  std::vector<double> depths(stress.points);
  for (int k = 0; k < stress.points; ++k) depths[k] = report.max_depth * k / (stress.points - 1);
  const auto add_profile = [&](const std::string& name, Vec2 point) {
    StressProfile profile{name, point, depths, field.profile(point[0], point[1], depths), {}, {}};
    profile.tau_max_peak =
        profile_peak(field, profile, [](const StressTensor& t) { return measures(t).tau_max; });
    profile.von_mises_peak =
        profile_peak(field, profile, [](const StressTensor& t) { return measures(t).von_mises; });
    report.profiles.push_back(std::move(profile));
  };
  if (problem.has_indenters()) {
    add_profile("spot_centre", field.spot_centre());
    add_profile("gap_centre", field.gap_centre());
  } else {
    // A height map has no spot centre: through its largest pressure, and (after the search for
    // the maxima below) through its largest tau_max.
    add_profile("peak_pressure", field.spot_centre());
  }
  // Several levels: through each level's spot centre too.
  if (problem.has_indenters() && problem.basis.size() > 1)
    for (std::size_t m = 0; m < problem.basis.size(); ++m)
      add_profile("spot_centre_" + std::to_string(m + 1), problem.basis[m].position);
  for (std::size_t k = 0; k < stress.profile_points.size(); ++k)
    add_profile("point_" + std::to_string(k + 1), stress.profile_points[k]);

  for (std::size_t k = 0; k < stress.planes.size(); ++k) {
    if (progress)
      progress("map " + std::to_string(k + 1) + " of " + std::to_string(stress.planes.size()));
    report.planes.push_back({stress.planes[k], field_columns(field.plane(stress.planes[k]))});
  }
  if (stress.volume) {
    StressVolume volume;
    volume.depths = stress.volume_depths;
    volume.dz = report.max_depth / (volume.depths - 1);
    const auto nz = static_cast<std::size_t>(volume.depths);
    volume.fields.assign(stress_field_names().size(), std::vector<double>(nx * ny * nz));
    for (int k = 0; k < volume.depths; ++k) {
      if (progress)
        progress("volume, plane " + std::to_string(k + 1) + " of " + std::to_string(nz));
      const auto plane = field_columns(field.plane(k * volume.dz));
      for (std::size_t c = 0; c < volume.fields.size(); ++c)
        for (std::size_t p = 0; p < nx * ny; ++p) volume.fields[c][p * nz + k] = plane[c][p];
    }
    report.volume = std::move(volume);
  }
  if (progress) progress("searching the cell for the maxima");
  report.maxima = stress_maxima(field, report.max_depth);
  if (!problem.material.coating.empty()) {
    // the traction across the first interface, on the map grid (continuous through it: the
    // plane just below it, to stay clear of the depth's rounding)
    InterfaceStress across;
    across.depth = problem.material.coating.layers.front().thickness;
    const std::vector<StressTensor> plane = field.plane(across.depth * (1.0 + 1e-12));
    across.normal_max.value = -std::numeric_limits<double>::infinity();
    across.normal_min.value = std::numeric_limits<double>::infinity();
    across.shear_max.value = -1.0;
    double sum = 0.0;
    for (std::size_t k = 0; k < plane.size(); ++k) {
      const StressTensor& s = plane[k];
      const double x = grid.x(static_cast<int>(k / ny)), y = grid.y(static_cast<int>(k % ny));
      const double shear = std::hypot(s.sxz, s.syz);
      sum += s.szz;
      if (s.szz > across.normal_max.value) across.normal_max = {s.szz, x, y, across.depth};
      if (s.szz < across.normal_min.value) across.normal_min = {s.szz, x, y, across.depth};
      if (shear > across.shear_max.value) across.shear_max = {shear, x, y, across.depth};
    }
    across.mean_normal = sum / static_cast<double>(plane.size());
    report.interface = across;
  }
  if (!problem.has_indenters())
    add_profile("tau_max_peak", {report.maxima.tau_max.x, report.maxima.tau_max.y});
  report.maxima_bounded = pressure_bounded(problem);
  if (stress.yield_stress)
    report.yield_onset =
        yield_onset(problem, options, stress, field, report.maxima, report.max_depth, progress);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace pericontact
