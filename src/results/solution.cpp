/// The results stage: both methods' solutions in one form. The definitions of the derived
/// quantities (dimensionless groups, relative differences, per-site figures) live here only.
#include "pericontact/results/solution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

RelativeDifferences differences(double a, double max_pressure, double mean_pressure,
                                const std::optional<IsolatedReference>& isolated) {
  if (!isolated) return {};
  const double a_iso = isolated->contact_radius;
  // (isolated - periodic) / periodic
  return {relative_difference(a_iso, a), relative_difference(a_iso * a_iso, a * a),
          relative_difference(isolated->max_pressure, max_pressure),
          relative_difference(isolated->mean_pressure, mean_pressure)};
}

/// The seed's groups (section 4): a' = a/R, l' = l/R, P' = pi P/(2 E* R^2), pbar' = pi pbar/(2
/// E*), p' = pi p/(2 E*).
DimensionlessGroups groups(const Problem& problem, const Solution& s) {
  DimensionlessGroups g;
  const double modulus = problem.material.contact_modulus;
  g.pbar_prime = kPi * s.nominal_pressure / (2.0 * modulus);
  g.p_max_prime = kPi * s.max_pressure / (2.0 * modulus);
  if (!problem.has_indenters()) return g;
  const double pitch = problem.lattice.nearest_distance();
  g.a_over_l = s.contact_radius / pitch;
  if (problem.spheres_of_one_radius()) {
    const double radius = problem.indenter().radius();
    g.sphere = true;
    g.a_over_R = s.contact_radius / radius;
    g.l_over_R = pitch / radius;
    // Several sites: P' of the load per cell, the seed's "overall load" on one indenter of each.
    const double load = problem.basis.size() > 1 ? s.load_per_cell : s.load_per_indenter;
    g.P_prime = kPi * load / (2.0 * modulus * radius * radius);
    g.hertz_a_over_R = s.isolated ? s.isolated->contact_radius / radius : kNaN;
  }
  return g;
}

/// The quantities every method derives the same way.
/// Where a result lies outside the range in which its method was validated, a warning that
/// says so and what to do (docs/validation.md has the ranges).
void add_warnings(const Problem& problem, Solution& s) {
  const auto percent = [](double x) { return format_value(100.0 * x, 3) + " %"; };
  if (s.method == Method::localization) {
    // Every level its own warnings, named where there are several.
    const bool several = s.sites.size() > 1;
    const auto level = [&](int m) {
      return several ? "level " + std::to_string(m + 1) + ": " : std::string();
    };
    for (const SiteSolution& site : s.sites)
      if (site.in_contact && site.centre_pressure_spread &&
          *site.centre_pressure_spread > kValidatedCentreSpread)
        s.warnings.push_back(
            level(site.site) + "the localization method's pressure at the spot centre differs by " +
            percent(*site.centre_pressure_spread) + " between directions (validated up to " +
            percent(kValidatedCentreSpread) + "): " + (several ? "its " : "") +
            "max_pressure is the largest of them, too high by about half the spread against "
            "the exact solution; read " +
            (several ? "its " : "") +
            "centre_pressure (the mean over the directions), or run `pericontact compare` or "
            "the FFT method (solver.method = \"fft\")");
    // Two spots nearly touch where their radii sum to most of their centres' distance (one
    // level: 2a of the pitch l, a/l = 0.46 at the validated 92 %).
    if (problem.has_indenters()) {
      for (std::size_t m = 0; m < s.sites.size(); ++m)
        for (std::size_t j = m; j < s.sites.size(); ++j) {
          const SiteSolution& a = s.sites[m];
          const SiteSolution& b = s.sites[j];
          if (!a.in_contact || !b.in_contact) continue;
          const Vec2 d = problem.lattice.nearest_image(
              {problem.basis[j].position[0] - problem.basis[m].position[0],
               problem.basis[j].position[1] - problem.basis[m].position[1]});
          const double distance =
              j == m ? problem.lattice.nearest_distance() : std::hypot(d[0], d[1]);
          const double ratio = (a.contact_radius + b.contact_radius) / distance;
          if (!(ratio > kValidatedTouching)) continue;
          const std::string who =
              !several ? std::string()
              : j == m ? "level " + std::to_string(m + 1) + ": "
                       : "levels " + std::to_string(m + 1) + " and " + std::to_string(j + 1) + ": ";
          s.warnings.push_back(
              who + "the spots nearly touch (" +
              (several ? "their radii sum to " + percent(ratio) + " of their distance"
                       : "a = " + percent(ratio) + " of the touching radius") +
              "; the localization method was validated against the exact solution up to " +
              percent(kValidatedTouching) +
              ", a/l = 0.46 on one level): the spots are no longer circles; run `pericontact "
              "compare` or the FFT method (solver.method = \"fft\")");
        }
    }
  }
  if (s.fft) {
    // Spots the grid does not resolve (no pixel inside them): their area is their pixels'.
    int unresolved = 0;
    double area = 0.0, total = 0.0;
    for (const Spot& spot : s.fft->spots) {
      total += spot.area;
      if (spot.resolved) continue;
      ++unresolved;
      area += spot.area;
    }
    if (unresolved > 0 && area > 0.01 * total)
      s.warnings.push_back(
          std::to_string(unresolved) + " of " + std::to_string(s.fft->spots.size()) + " spots (" +
          percent(area / total) +
          " of the contact area) are too small for the grid: none of their pixels has all four "
          "neighbours in contact, so their area is their pixels' and their radius and peak are "
          "those of the grid, not of the contact; refine the grid (" +
          std::string(problem.has_indenters() ? "solver.grid or solver.points_per_radius"
                                              : "a finer height map") +
          ")");
  }
  if (s.dimensionless.sphere && s.dimensionless.a_over_R > kSmallSlope)
    s.warnings.push_back("a/R = " + format_value(s.dimensionless.a_over_R, 3) +
                         " is beyond the small slopes of half-space theory (a/R up to " +
                         format_value(kSmallSlope) +
                         "): the results are those of the linear theory, not of the real "
                         "geometry; lower the load or use larger spheres");
}

void derive(const Problem& problem, Solution& s) {
  s.relative_difference =
      differences(s.contact_radius, s.max_pressure, s.mean_pressure, s.isolated);
  if (problem.has_indenters()) s.load_per_cell = s.nominal_pressure * problem.lattice.cell_area();
  s.dimensionless = groups(problem, s);
  std::optional<IndependentAsperities> independent;
  // (Hertz's independent asperities are the bare half-space's: none beside a coated body)
  if (problem.basis.size() > 1 && s.nominal_pressure > 0.0 && problem.material.coating.empty()) {
    try {
      independent = independent_asperities(problem, s.nominal_pressure);
      s.independent_approach = independent->approach;
    } catch (const ModelLimitError&) {
      // profile tables that end before the simple model carries the load: no reference
    }
  }
  for (SiteSolution& site : s.sites) {
    site.height = problem.basis[site.site].height;
    if (independent) site.independent = independent->levels[site.site];
    double mean = kNaN;
    if (site.contact_radius > 0.0)
      mean = site.load_per_indenter / (kPi * site.contact_radius * site.contact_radius);
    site.relative_difference =
        differences(site.contact_radius, site.max_pressure, mean, site.isolated);
  }
  add_warnings(problem, s);
  if (s.fft && !s.fft->grid_note.empty()) s.warnings.push_back(s.fft->grid_note);
  if (s.fft && !s.fft->grid_size_note.empty()) s.warnings.push_back(s.fft->grid_size_note);
  if (s.fft && s.fft->target_met && !*s.fft->target_met)
    s.warnings.push_back(
        "the discretisation error estimate could not be brought below "
        "solver.target_error: " +
        s.fft->refinement_note +
        "; give solver.grid = [nx, ny] for a finer grid, or accept the estimate");
  // A grid given as it is (solver.grid, a height map) is not refined: where its estimate is
  // above the target, say so and what it means.
  if (s.fft && !s.fft->target_met && s.discretisation_error && s.fft->target_error > 0.0) {
    const DiscretisationError& e = *s.discretisation_error;
    std::string above;
    for (const auto& [name, value] :
         {std::pair<const char*, double>{"contact area fraction", e.contact_area_fraction},
          {"contact radius", e.contact_radius},
          {"peak pressure", e.max_pressure}})
      if (std::isfinite(value) && value > s.fft->target_error)
        above += (above.empty() ? "" : ", ") + std::string(name) + " " +
                 format_value(100.0 * value, 3) + " %";
    if (!e.same_topology) above += (above.empty() ? "" : "; ") + e.topology_note;
    if (!above.empty())
      s.warnings.push_back(
          "the discretisation error estimate is above solver.target_error = " +
          format_value(s.fft->target_error) + " (" + above + "): " +
          (problem.has_indenters()
               ? "the grid given (solver.grid) is solved as it is; leave solver.grid out to "
                 "have it refined toward the target, or give a finer one"
               : "the estimate compares the map with its 2 x 2 block means, a smoother "
                 "surface: the map's finest features decide the contact, and the area and spot "
                 "sizes depend on its resolution; a map sampled finer (or the same surface "
                 "generated on a finer grid) tells how much"));
  }
}

}  // namespace

std::string to_string(Method method) {
  switch (method) {
    case Method::localization:
      return "localization";
    case Method::fft:
      return "fft";
    case Method::both:
      return "both";
  }
  return "localization";
}

Method method_from_string(const std::string& name) {
  if (name == "localization") return Method::localization;
  if (name == "fft") return Method::fft;
  if (name == "both") return Method::both;
  throw InputError(
      "method", "\"" + name + "\"",
      did_you_mean(name, {"localization", "fft", "both"}) + "allowed: localization, fft, both");
}

std::string to_string(SolveStatus status) {
  return status == SolveStatus::converged ? "converged" : "not_converged";
}

Solution localization_solution(const Problem& problem, SingleLevelSolution solution) {
  Solution s;
  s.method = Method::localization;
  const LocalizationReport& report = solution.report;
  if (!report.converged) {
    s.status = SolveStatus::not_converged;
    s.message = "the contact radius did not meet the load to the load tolerance within " +
                std::to_string(report.iterations) + " linear solve" +
                (report.iterations == 1 ? "" : "s") + " (the iteration limit)";
  }
  s.contact_radius = solution.contact_radius;
  s.load_per_indenter = solution.load_per_indenter;
  s.nominal_pressure = solution.nominal_pressure;
  s.max_pressure = solution.max_pressure;
  s.max_pressure_radius = solution.max_pressure_radius;
  s.max_pressure_angle = solution.max_pressure_angle;
  s.centre_pressure = solution.centre_pressure;
  s.centre_pressure_spread = solution.centre_pressure_spread;
  s.mean_pressure = solution.mean_pressure;
  s.contact_area_fraction = solution.contact_area_fraction;
  s.touching_radius = 0.5 * problem.nearest_indenter_distance();
  s.isolated = solution.isolated;
  SiteSolution site;
  site.contact_radius = solution.contact_radius;
  site.load_per_indenter = solution.load_per_indenter;
  site.max_pressure = solution.max_pressure;
  site.centre_pressure = solution.centre_pressure;
  site.centre_pressure_spread = solution.centre_pressure_spread;
  site.in_contact = true;
  site.spots = 1;
  site.indenters = 1;
  site.isolated = solution.isolated;
  s.sites = {site};
  s.iterations = report.iterations;
  s.seconds = report.seconds;
  s.localization = std::make_shared<const SingleLevelSolution>(std::move(solution));
  derive(problem, s);
  return s;
}

Solution localization_solution(const Problem& problem, MultiLevelSolution solution) {
  Solution s;
  s.method = Method::localization;
  const LocalizationReport& report = solution.report;
  if (!report.converged) {
    s.status = SolveStatus::not_converged;
    s.message =
        "the contact radii did not meet the load and the height differences to the "
        "load tolerance within " +
        std::to_string(report.iterations) + " linear solve" + (report.iterations == 1 ? "" : "s") +
        " (the iteration limit)";
  }
  const LevelSolution& top = solution.levels[solution.reference_level];
  double radius_sum = 0.0, area = 0.0, peak = -1.0;
  int touching = 0;
  s.sites.resize(solution.levels.size());
  for (std::size_t m = 0; m < solution.levels.size(); ++m) {
    const LevelSolution& level = solution.levels[m];
    SiteSolution& site = s.sites[m];
    site.site = static_cast<int>(m);
    site.in_contact = level.in_contact;
    // Out of contact a level carries nothing: load, peak and radius 0 (as the FFT method).
    site.contact_radius = level.in_contact ? level.contact_radius : 0.0;
    site.load_per_indenter = level.in_contact ? level.load_per_indenter : 0.0;
    site.max_pressure = level.in_contact ? level.max_pressure : 0.0;
    site.centre_pressure = level.in_contact ? level.centre_pressure : 0.0;
    if (level.in_contact) site.centre_pressure_spread = level.centre_pressure_spread;
    site.spots = level.in_contact ? 1 : 0;
    site.indenters = 1;
    if (!level.in_contact) site.gap = level.gap;
    if (level.in_contact) {
      site.isolated = isolated_reference(problem.basis[m].indenter,
                                         problem.material.contact_modulus, level.load_per_indenter);
      radius_sum += level.contact_radius;
      area += kPi * level.contact_radius * level.contact_radius;
      ++touching;
      if (level.max_pressure > peak) {
        peak = level.max_pressure;
        s.max_pressure_radius = level.max_pressure_radius;
        s.max_pressure_angle = level.max_pressure_angle;
      }
    }
  }
  s.contact_radius = radius_sum / touching;
  s.nominal_pressure = solution.nominal_pressure;
  s.load_per_indenter = solution.nominal_pressure / problem.indenter_density();
  s.max_pressure = pressure_bounded(problem) && peak >= 0.0 ? peak : kNaN;
  s.centre_pressure = top.centre_pressure;
  s.centre_pressure_spread = top.centre_pressure_spread;
  s.mean_pressure = solution.load_per_cell / area;
  s.contact_area_fraction = solution.contact_area_fraction;
  s.touching_radius = 0.5 * problem.nearest_indenter_distance();
  if (problem.uniform_indenters())
    s.isolated = isolated_reference(problem.indenter(), problem.material.contact_modulus,
                                    s.load_per_indenter);
  s.iterations = report.iterations;
  s.seconds = report.seconds;
  s.multi_level = std::make_shared<const MultiLevelSolution>(std::move(solution));
  derive(problem, s);
  return s;
}

Solution fft_solution(const Problem& problem, PeriodicResult result) {
  Solution s;
  s.method = Method::fft;
  const FftReport& report = result.field.report;
  if (!report.converged) {
    s.status = SolveStatus::not_converged;
    s.message = report.stagnated
                    ? "the FFT solver's residual stopped falling at " +
                          format_value(report.best_residual, 3) + " after " +
                          std::to_string(report.iterations) + " iterations, above the tolerance " +
                          format_value(report.tolerance) +
                          ": rounding decides below it; solver.tolerance = " +
                          format_value(2.0 * report.best_residual, 2) + " or above can be met"
                    : "the FFT solver stopped after " + std::to_string(report.iterations) +
                          " iterations with the residual " + format_value(report.residual) +
                          " above the tolerance " + format_value(report.tolerance) +
                          (report.iterations >= report.max_iterations
                               ? " (the iteration limit)"
                               : " (the iteration broke down; the results are not a solution)");
  }
  const PeriodicFigures& f = result.figures;
  const bool bounded = pressure_bounded(problem);
  s.contact_radius = f.contact_radius;
  s.nominal_pressure = f.nominal_pressure;
  s.load_per_indenter = result.load_per_indenter;
  // An unbounded peak (cone tip, punch edge): the largest pixel pressure only measures the
  // pixel, and none is reported (as by the localization method).
  s.max_pressure = bounded ? f.max_pressure : kNaN;
  s.contact_area_fraction = f.contact_area_fraction;
  s.pixel_area_fraction = f.pixel_area_fraction;
  if (std::isfinite(result.hardness)) s.plastic_area_fraction = result.field.plastic_area_fraction;
  s.approach = f.approach;
  s.mean_gap = f.mean_gap;
  s.spots_per_cell = static_cast<int>(result.spots.size());
  s.iterations = report.iterations;
  s.seconds = report.seconds;
  if (result.coarse) s.discretisation_error = discretisation_error(problem, result);
  if (problem.has_indenters()) {
    const PeriodicGrid& g = result.field.grid;
    const std::vector<CellIndenter>& indenters = result.indenters;
    s.touching_radius = 0.5 * problem.nearest_indenter_distance();
    s.mean_pressure = s.load_per_indenter / (kPi * s.contact_radius * s.contact_radius);
    // The centre pressure of each site at its first indenter of the cell; the solution's at
    // the highest site's.
    std::vector<double> centre(problem.basis.size(), kNaN);
    for (const CellIndenter& c : indenters)
      if (std::isnan(centre[c.site]) && problem.basis[c.site].indenter.bounded_pressure())
        centre[c.site] =
            interpolate_periodic(g, result.field.pressure, c.position[0], c.position[1]);
    if (bounded) s.centre_pressure = centre[highest_site(problem)];
    // Where the pressure is largest, relative to the centre of the indenter whose surface it
    // is on (the envelope's owner there).
    const SpotShare* top = nullptr;
    for (const Spot& spot : result.spots)
      for (const SpotShare& share : spot.shares)
        if (share.indenter >= 0 && (top == nullptr || share.max_pressure > top->max_pressure))
          top = &share;
    if (top != nullptr) {
      const Vec2& c = indenters[static_cast<std::size_t>(top->indenter)].position;
      const double dx = periodic_offset(top->max_pressure_at[0] - c[0], g.lx);
      const double dy = periodic_offset(top->max_pressure_at[1] - c[1], g.ly);
      const double theta = std::atan2(dy, dx);
      s.max_pressure_radius = std::hypot(dx, dy);
      s.max_pressure_angle = theta < 0.0 ? theta + 2.0 * kPi : theta;
    }
    // (the isolated reference is that of the bare half-space: none for a coated one)
    const bool bare = problem.material.coating.empty();
    if (problem.uniform_indenters() && bare)
      s.isolated = isolated_reference(problem.indenter(), problem.material.contact_modulus,
                                      s.load_per_indenter);
    // Each site carries the pressure on its own indenters' surfaces (the method's figures);
    // out of contact its load and peak are 0 and its gap the gap at its apex.
    const std::size_t nsites = problem.basis.size();
    s.sites.resize(nsites);
    for (std::size_t k = 0; k < nsites; ++k) {
      const SiteFigures& figures = f.sites[k];
      SiteSolution& site = s.sites[k];
      site.site = static_cast<int>(k);
      site.indenters = figures.indenters;
      site.spots = figures.spots;
      site.in_contact = figures.in_contact();
      site.contact_radius = figures.contact_radius;
      site.load_per_indenter = figures.load_per_indenter;
      site.max_pressure = problem.basis[k].indenter.bounded_pressure() || !site.in_contact
                              ? figures.max_pressure
                              : kNaN;
      site.centre_pressure = site.in_contact ? centre[k] : 0.0;
      if (!site.in_contact) {
        for (const CellIndenter& c : indenters)
          if (c.site == static_cast<int>(k)) {
            site.gap = interpolate_periodic(g, result.field.gap, c.position[0], c.position[1]);
            break;
          }
      }
      if (site.in_contact && bare)
        site.isolated = isolated_reference(
            problem.basis[k].indenter, problem.material.contact_modulus, site.load_per_indenter);
    }
    // Joined: some spot holds the surfaces of more than one indenter (a level out of contact
    // joins nothing).
    s.spots_joined = f.topology.joined() > 0;
  }
  s.fft = std::make_shared<const PeriodicResult>(std::move(result));
  derive(problem, s);
  return s;
}

double relative_difference(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0) return kNaN;
  return (value - reference) / reference;
}

double load_quantity_value(const Solution& solution, LoadQuantity quantity) {
  switch (quantity) {
    case LoadQuantity::load_per_indenter:
      return solution.load_per_indenter;
    case LoadQuantity::nominal_pressure:
      return solution.nominal_pressure;
    case LoadQuantity::contact_radius:
      return solution.contact_radius;
    case LoadQuantity::P_prime:
      return solution.dimensionless.P_prime;
    case LoadQuantity::pbar_prime:
      return solution.dimensionless.pbar_prime;
    case LoadQuantity::approach:
      return solution.approach.value_or(kNaN);
    case LoadQuantity::load_per_cell:
      return solution.load_per_cell;
  }
  return kNaN;
}

}  // namespace pericontact
