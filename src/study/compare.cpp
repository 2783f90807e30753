#include "pericontact/study/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/study/entry_loads.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A number for the reason text: two digits, "n/a" where there is none.
std::string short_number(double value) {
  return std::isfinite(value) ? format_value(value, 2) : "n/a";
}

}  // namespace

Comparison compare(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
                   const Progress& progress) {
  if (std::isfinite(options.fft.solver.hardness))
    throw InputError("material.hardness", format_value(options.fft.solver.hardness),
                     "`compare` runs the localization method too, whose spots are elastic: solve "
                     "a hardness limit by the FFT method (`pericontact solve`, solver.method = "
                     "\"fft\")");
  if (!problem.material.coating.empty())
    throw InputError("coating.thickness",
                     format_value(problem.material.coating.layers.front().thickness),
                     "`compare` runs the localization method too, which takes the homogeneous "
                     "half-space: solve a coated one by the FFT method (`pericontact solve`)");
  if (!problem.has_indenters())
    throw InputError("surface", "(given)",
                     "`compare` needs a lattice of axisymmetric indenters ([lattice] and "
                     "[indenter]): the localization method does not apply to a height map");
  if (load.kind == LoadKind::contact_radius || load.kind == LoadKind::approach)
    throw InputError("load." + to_string(load.kind), format_value(load.value),
                     "`compare` needs a load both methods take: load_per_indenter, "
                     "nominal_pressure, P_prime or pbar_prime");
  Comparison c;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    c.localization = LocalizationMethod(problem, options.localization).solve(load);
  } catch (const ModelLimitError& error) {
    c.localization_note = error.what();
  } catch (const InputError& error) {
    // Several levels with a flat punch: the localization method does not take the problem.
    if (problem.basis.size() == 1) throw;
    c.localization_note = error.what();
  }
  c.localization_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The grid is sized by the localization radius just found (or, beyond it, the touching one);
  // several levels: by the smallest radius of the levels in contact, as solve() does.
  double hint =
      c.localization ? c.localization->contact_radius : 0.5 * problem.nearest_indenter_distance();
  if (problem.basis.size() > 1) hint = grid_radius_estimate(problem, load, options.localization);
  c.fft = fft_solution(problem, solve_periodic(problem, load, options.fft, progress, hint));
  c.fft_seconds = c.fft.fft->total_seconds;
  const std::optional<Solution>& local = c.localization;
  const Solution& fft = c.fft;
  const DiscretisationError error = fft.discretisation_error.value_or(DiscretisationError{});
  const auto quantity = [&](double l, double f, double err) {
    ComparedQuantity q;
    q.localization = local ? l : kNaN;
    q.fft = f;
    q.relative_difference = local ? relative_difference(l, f) : kNaN;
    q.fft_discretisation_error = err;
    return q;
  };
  c.contact_radius =
      quantity(local ? local->contact_radius : kNaN, fft.contact_radius, error.contact_radius);
  c.contact_area_fraction = quantity(local ? local->contact_area_fraction : kNaN,
                                     fft.contact_area_fraction, error.contact_area_fraction);
  c.max_pressure =
      quantity(local ? local->max_pressure : kNaN, fft.max_pressure, error.max_pressure);
  c.load_per_indenter =
      quantity(local ? local->load_per_indenter : kNaN, fft.load_per_indenter, kNaN);

  // The pressure on the spot of the first indenter of the cell: both solutions at the FFT
  // grid's pixel centres within the larger of the two radii.
  const FftSolution& field = fft.fft->field;
  const PeriodicGrid& g = field.grid;
  // The first indenter of the highest site: the spot compared.
  const std::size_t top = highest_site(problem);
  Vec2 centre{0.0, 0.0};
  for (const CellIndenter& ci : cell_indenters(problem, rectangular_cell(problem.lattice)))
    if (ci.site == static_cast<int>(top)) {
      centre = ci.position;
      break;
    }
  if (local) {
    const SpotPressure& pressure = local->multi_level ? local->multi_level->levels[top].pressure
                                                      : local->localization->pressure;
    const double top_radius = local->sites[top].contact_radius;
    double l2_diff = 0.0, l2_ref = 0.0, max_diff = 0.0;
    const double reach = problem.basis.size() == 1
                             ? std::max(local->contact_radius, fft.contact_radius)
                             : std::max(top_radius, fft.sites[top].contact_radius);
    for (int i = 0; i < g.nx; ++i) {
      for (int j = 0; j < g.ny; ++j) {
        const double dx = periodic_offset(g.x(i) - centre[0], g.lx);
        const double dy = periodic_offset(g.y(j) - centre[1], g.ly);
        const double r = std::hypot(dx, dy);
        if (r >= reach) continue;
        double theta = std::atan2(dy, dx);
        if (theta < 0) theta += 2 * std::numbers::pi;
        const double pl = pressure(r, theta);
        const double pf = field.pressure[static_cast<std::size_t>(i) * g.ny + j];
        if (!std::isfinite(pl)) continue;
        l2_diff += (pl - pf) * (pl - pf);
        l2_ref += pf * pf;
        max_diff = std::max(max_diff, std::abs(pl - pf));
      }
    }
    // Two radial lines: toward the nearest neighbour and toward the gap between neighbours.
    const SiteDirections directions = site_directions(problem, top);
    for (const double th : {directions.neighbour, directions.gap}) {
      for (int k = 0; k <= 100; ++k) {
        const double r = 1.1 * reach * k / 100.0;
        const double pf = interpolate_periodic(g, field.pressure, centre[0] + r * std::cos(th),
                                               centre[1] + r * std::sin(th));
        c.pressure_lines.push_back({r, th, pressure(r, th), pf});
      }
    }
    if (l2_ref > 0) c.pressure_relative_l2_difference = std::sqrt(l2_diff / l2_ref);
    if (field.max_pressure > 0)
      c.pressure_max_difference_over_fft_peak = max_diff / field.max_pressure;
  }

  // Several levels: each level by both methods, and the entry loads.
  if (problem.basis.size() > 1) {
    std::vector<double> entry_local(problem.basis.size(), kNaN), entry_fft = entry_local;
    if (options.entry_loads) {
      SolverOptions entry = options;
      entry.method = Method::localization;
      entry_local = entry_loads(problem, entry).nominal_pressure;
      entry.method = Method::fft;
      entry_fft = entry_loads(problem, entry, progress).nominal_pressure;
      attach_entry_loads(c.fft, {Method::fft, entry_fft});
      if (c.localization) attach_entry_loads(*c.localization, {Method::localization, entry_local});
    }
    for (std::size_t m = 0; m < problem.basis.size(); ++m) {
      const SiteSolution* l = local ? &local->sites[m] : nullptr;
      const SiteSolution& f = fft.sites[m];
      LevelComparison level;
      level.contact_radius = quantity(l ? l->contact_radius : kNaN, f.contact_radius, kNaN);
      level.load_per_indenter =
          quantity(l ? l->load_per_indenter : kNaN, f.load_per_indenter, kNaN);
      level.max_pressure = quantity(l ? l->max_pressure : kNaN, f.max_pressure, kNaN);
      level.entry_nominal_pressure = quantity(entry_local[m], entry_fft[m], kNaN);
      c.levels.push_back(level);
    }
  }

  // Which method to trust: the localization method where it applies and its radius and peak
  // pressure agree with the exact solution to 0.5 % and 2 % (every level in contact); the FFT
  // solution otherwise. A solve that did not converge leaves nothing to compare.
  if (!fft.converged() || (local && !local->converged())) {
    c.recommendation.reset();
    c.reason = "no recommendation: the " + std::string(!fft.converged() ? "FFT" : "localization") +
               " solve did not converge (" + (!fft.converged() ? fft.message : local->message) +
               ")";
  } else if (!local) {
    c.recommendation = Method::fft;
    c.reason = "the localization method does not apply at this load (" + c.localization_note + ")";
  } else {
    double dr = std::abs(relative_difference(local->contact_radius, fft.contact_radius));
    double dp = std::abs(relative_difference(local->max_pressure, fft.max_pressure));
    for (const LevelComparison& level : c.levels) {
      if (std::isfinite(level.contact_radius.relative_difference))
        dr = std::max(dr, std::abs(level.contact_radius.relative_difference));
      if (std::isfinite(level.max_pressure.relative_difference))
        dp = std::max(dp, std::abs(level.max_pressure.relative_difference));
    }
    if (dr <= 0.005 && (!std::isfinite(dp) || dp <= 0.02)) {
      c.recommendation = Method::localization;
      c.reason =
          "it agrees with the exact solution within 0.5 % in contact radius and 2 % in peak "
          "pressure, and took " +
          short_number(c.localization_seconds) + " s against " + short_number(c.fft_seconds) + " s";
    } else {
      c.recommendation = Method::fft;
      c.reason = "the localization method differs from the exact solution by " +
                 short_number(100 * dr) + " % in contact radius and " + short_number(100 * dp) +
                 " % in peak pressure";
    }
  }
  return c;
}

}  // namespace pericontact
