#include "pericontact/study/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"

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
  if (!problem.has_indenters())
    throw InputError("surface", "(given)",
                     "`compare` needs a lattice of axisymmetric indenters ([lattice] and "
                     "[indenter]): the localization method does not apply to a height map");
  if (load.kind == LoadKind::contact_radius || load.kind == LoadKind::approach)
    throw InputError("load." + to_string(load.kind), format_value(load.value),
                     "`compare` needs a load both methods take: load_per_indenter, "
                     "nominal_pressure, P_prime or pbar_prime");
  const LocalizationMethod solver(problem, options.localization);
  Comparison c;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    c.localization = solver.solve(load);
  } catch (const ModelLimitError& error) {
    c.localization_note = error.what();
  }
  c.localization_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The grid is sized by the localization radius just found (or, beyond it, the touching one).
  const double hint = c.localization ? c.localization->contact_radius : solver.touching_radius();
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
  const Vec2 centre = cell_indenters(problem, rectangular_cell(problem.lattice)).front().position;
  if (local) {
    const SpotPressure& pressure = local->localization->pressure;
    double l2_diff = 0.0, l2_ref = 0.0, max_diff = 0.0;
    const double reach = std::max(local->contact_radius, fft.contact_radius);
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
    for (const double th : problem.lattice.neighbour_and_gap_angles()) {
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

  // Which method to trust: the localization method where it applies and its radius and peak
  // pressure agree with the exact solution to 0.5 % and 2 %; the FFT solution otherwise. A solve
  // that did not converge leaves nothing to compare.
  if (!fft.converged() || (local && !local->converged())) {
    c.recommendation.reset();
    c.reason = "no recommendation: the " + std::string(!fft.converged() ? "FFT" : "localization") +
               " solve did not converge (" + (!fft.converged() ? fft.message : local->message) +
               ")";
  } else if (!local) {
    c.recommendation = Method::fft;
    c.reason = "the localization method does not apply at this load (" + c.localization_note + ")";
  } else {
    const double dr = std::abs(relative_difference(local->contact_radius, fft.contact_radius));
    const double dp = std::abs(relative_difference(local->max_pressure, fft.max_pressure));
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
