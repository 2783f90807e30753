// The console summaries of the command line (apps/console.hpp).
#include "console.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/version.hpp"

namespace console {
namespace {
/// The levels of a multi-level array: each level's contact (the FFT method: with its own
/// discretisation error, and the apex gap of a level out of contact), its entry load in p-bar,
/// p-bar' and the seed's P' per cell, the isolated indenter at its own load and the
/// independent-asperity model at the same nominal pressure.
void print_levels(const pc::Problem& problem, const pc::Solution& s) {
  std::printf("  load per cell            P_cell = %s  (one indenter of every level)\n",
              show(s.load_per_cell).c_str());
  const std::vector<pc::SiteDiscretisationError> errors =
      s.discretisation_error ? s.discretisation_error->sites
                             : std::vector<pc::SiteDiscretisationError>{};
  std::printf("\n  %-5s %-10s %-8s %-20s %-11s %-11s %-11s %s\n", "level", "height", "contact", "a",
              "P", "p_max", "p(0)", "apex gap");
  for (const pc::SiteSolution& site : s.sites) {
    std::string a = show(site.contact_radius, "n/a", 5);
    const auto m = static_cast<std::size_t>(site.site);
    if (m < errors.size() && std::isfinite(errors[m].contact_radius))
      a += " (+-" + show(100.0 * errors[m].contact_radius, "n/a", 2) + "%)";
    else if (m < errors.size() && site.in_contact)
      a += " (+- n/a)";
    std::printf("  %-5d %-10s %-8s %-20s %-11s %-11s %-11s %s\n", site.site + 1,
                show(site.height, "n/a", 5).c_str(), site.in_contact ? "yes" : "no", a.c_str(),
                show(site.load_per_indenter, "n/a", 5).c_str(),
                show(site.max_pressure, site.in_contact ? "unbounded" : "n/a", 5).c_str(),
                show(site.centre_pressure, site.in_contact ? "unbounded" : "n/a", 5).c_str(),
                site.gap ? show(*site.gap, "n/a", 4).c_str() : "-");
  }
  for (std::size_t m = 0; m < errors.size() && m < s.sites.size(); ++m)
    if (!errors[m].note.empty() && s.sites[m].in_contact)
      std::printf("  (level %zu: no estimate of its radius: %s)\n", m + 1, errors[m].note.c_str());
  // Entry loads in the seed's groups too, where they apply (spheres of one radius).
  const bool groups = s.dimensionless.sphere;
  const double modulus = problem.material.contact_modulus;
  const double radius = groups ? problem.indenter().radius() : NAN;
  std::printf("\n  %-5s %-14s %-14s %s\n", "level", "enters at pbar", "pbar'",
              groups ? "P' per cell" : "P_cell");
  for (const pc::SiteSolution& site : s.sites) {
    const double pbar = site.entry_nominal_pressure.value_or(NAN);
    const double cell = pbar * problem.lattice.cell_area();
    std::printf(
        "  %-5d %-14s %-14s %s\n", site.site + 1, show(pbar, "n/a", 6).c_str(),
        show(std::numbers::pi * pbar / (2.0 * modulus), "n/a", 6).c_str(),
        show(groups ? std::numbers::pi * cell / (2.0 * modulus * radius * radius) : cell, "n/a", 6)
            .c_str());
  }
  std::printf(
      "\n  references: the isolated indenter at the level's own load (%% from the periodic), "
      "and\n  the independent asperities: isolated indenters under one rigid approach, the same "
      "pbar\n");
  std::printf("  %-5s %-11s %-10s %-11s %-10s | %-11s %-11s %s\n", "level", "a_iso", "", "p_iso",
              "", "a_indep", "P_indep", "enters at pbar");
  for (const pc::SiteSolution& site : s.sites) {
    const pc::IsolatedReference iso =
        site.isolated.value_or(pc::IsolatedReference{"none", NAN, NAN, NAN, NAN});
    // (no reference, e.g. a coated body: n/a throughout)
    pc::IndependentLevel none;
    none.contact_radius = none.load_per_indenter = none.entry_nominal_pressure = NAN;
    const pc::IndependentLevel ind = site.independent.value_or(none);
    std::printf("  %-5d %-11s %-10s %-11s %-10s | %-11s %-11s %s\n", site.site + 1,
                show(iso.contact_radius, "n/a", 5).c_str(),
                percent(site.relative_difference.contact_radius).c_str(),
                show(iso.max_pressure, site.isolated ? "unbounded" : "n/a", 5).c_str(),
                percent(site.relative_difference.max_pressure).c_str(),
                show(ind.contact_radius, "n/a", 5).c_str(),
                show(ind.load_per_indenter, "n/a", 5).c_str(),
                show(ind.entry_nominal_pressure, "n/a", 6).c_str());
  }
}

}  // namespace

/// A number for the terminal, or `missing` where it is not finite.
std::string show(double value, const char* missing, int digits) {
  return std::isfinite(value) ? pc::format_value(value, digits) : missing;
}

std::string percent(double relative) {
  if (!std::isfinite(relative)) return "n/a";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%+.2f %%", 100.0 * relative);
  return buffer;
}

/// The material line: E* (of the indenters and the bare half-space), and a coating's layers.
void print_material(const pc::Material& material) {
  std::printf("  material  E* = %s\n", show(material.contact_modulus).c_str());
  for (const pc::Layer& layer : material.coating.layers)
    std::printf("  coating   t = %s, E = %s, nu = %s on the half-space (E = %s, nu = %s)\n",
                show(layer.thickness).c_str(), show(layer.E).c_str(), show(layer.nu).c_str(),
                show(material.halfspace_E.value_or(0.0)).c_str(),
                show(material.halfspace_nu).c_str());
}

void print_problem(const pc::Case& input) {
  const pc::Problem& problem = input.problem;
  std::printf("pericontact %s: %s\n", pc::version, input.source.c_str());
  if (input.surface) {
    if (const auto& g = input.surface->generate) {
      std::printf(
          "  surface   self-affine, H = %s, rms slope %s, waves %s ... %s per side, seed %llu, "
          "%d x %d pixels, cell %s x %s\n",
          show(g->hurst).c_str(), show(g->rms_slope).c_str(), show(g->k_low).c_str(),
          show(g->k_high).c_str(), static_cast<unsigned long long>(g->seed), g->nx, g->ny,
          show(input.surface->lx).c_str(), show(input.surface->ly).c_str());
    } else {
      std::printf("  surface   height map %s, cell %s x %s\n", input.surface->path.c_str(),
                  show(input.surface->lx).c_str(), show(input.surface->ly).c_str());
    }
    print_material(problem.material);
    return;
  }
  std::printf("  indenter  %s\n", problem.indenter().describe().c_str());
  if (problem.basis.size() == 1) {
    std::printf("  lattice   %s, nearest-neighbour distance l = %s, %s indenters per unit area\n",
                problem.lattice.kind().c_str(), show(problem.lattice.nearest_distance()).c_str(),
                show(problem.indenter_density(), "n/a", 4).c_str());
  } else {
    // Each level is a sublattice of pitch l; together the nearest indenters stand closer.
    std::printf(
        "  lattice   %s, each level's sublattice pitch l = %s (%s indenters per unit area each);\n"
        "            the nearest indenters of any levels %s apart, %s indenters per unit area in "
        "all\n",
        problem.lattice.kind().c_str(), show(problem.lattice.nearest_distance()).c_str(),
        show(problem.lattice.density(), "n/a", 4).c_str(),
        show(problem.nearest_indenter_distance(), "n/a", 4).c_str(),
        show(problem.indenter_density(), "n/a", 4).c_str());
    for (std::size_t k = 0; k < problem.basis.size(); ++k) {
      const pc::Site& site = problem.basis[k];
      std::printf("  site %-4zu %s at (%s, %s), height %s\n", k + 1,
                  site.indenter.describe().c_str(), show(site.position[0]).c_str(),
                  show(site.position[1]).c_str(), show(site.height).c_str());
    }
  }
  print_material(problem.material);
}

/// The dimensionless groups line (the sphere-only groups where they are defined). With several
/// levels the radii are the levels' own (the table above): a/R and a/l of their mean are left
/// out, P' is per cell.
void print_groups(const pc::DimensionlessGroups& g, bool levels) {
  const auto group = [](double value) { return show(value, "unbounded", 4); };
  std::printf("\ndimensionless groups (seed, section 4)\n  ");
  if (g.sphere) {
    if (!levels) std::printf("a/R = %s, ", group(g.a_over_R).c_str());
    std::printf("l/R = %s, P'%s = %s, ", group(g.l_over_R).c_str(), levels ? " per cell" : "",
                group(g.P_prime).c_str());
  }
  if (!levels) std::printf("a/l = %s, ", group(g.a_over_l).c_str());
  std::printf("pbar' = %s, p'_max = %s\n", group(g.pbar_prime).c_str(),
              group(g.p_max_prime).c_str());
}

/// The localization solver's report line: nodes, unknowns, the exact neighbours (`where` they
/// are counted), the solves (`solves` names them) and the time.
static void print_solver(const pc::LocalizationReport& report, const char* where,
                         const char* solves) {
  std::printf(
      "\nsolver: %d x %d nodes, %d unknowns (symmetry order %d), %d neighbours exact %s = %s, "
      "%d %s, %s s\n",
      report.radial_nodes, report.angular_nodes, report.unknowns, report.symmetry_order,
      report.neighbours, where, show(report.outer_radius, "n/a", 4).c_str(), report.iterations,
      solves, show(report.seconds, "n/a", 3).c_str());
}

void print_localization(const pc::Case& input, const pc::Solution& s) {
  const pc::LocalizationReport& report = s.localization->report;
  const auto unbounded = [](double value) { return show(value, "unbounded"); };
  print_problem(input);
  std::printf("\nperiodic array (localization method, rings = %d)\n", report.rings);
  std::printf("  contact radius           a     = %-12s a/l = %s\n", show(s.contact_radius).c_str(),
              show(s.dimensionless.a_over_l, "unbounded", 4).c_str());
  std::printf("  load per indenter        P     = %s\n", show(s.load_per_indenter).c_str());
  std::printf("  nominal pressure         pbar  = %s\n", show(s.nominal_pressure).c_str());
  std::printf("  max pressure             p_max = %-12s at r = %s, theta = %s\n",
              unbounded(s.max_pressure).c_str(), show(s.max_pressure_radius).c_str(),
              show(s.max_pressure_angle).c_str());
  std::printf("  centre pressure          p(0)  = %s   (spread over directions %s)\n",
              unbounded(s.centre_pressure).c_str(),
              show(s.centre_pressure_spread.value_or(NAN)).c_str());
  std::printf("  mean pressure      P/(pi a^2)  = %s\n", show(s.mean_pressure).c_str());
  std::printf("  contact area fraction N pi a^2 = %s\n", show(s.contact_area_fraction).c_str());

  const pc::IsolatedReference iso =
      s.isolated.value_or(pc::IsolatedReference{"none", NAN, NAN, NAN, NAN});
  std::printf("\nisolated indenter under the same load (%s)\n", iso.name.c_str());
  std::printf("  contact radius           a_iso = %-12s %s\n", show(iso.contact_radius).c_str(),
              percent(s.relative_difference.contact_radius).c_str());
  std::printf("  spot area          pi a_iso^2  = %-12s %s\n",
              show(std::numbers::pi * iso.contact_radius * iso.contact_radius).c_str(),
              percent(s.relative_difference.contact_area).c_str());
  std::printf("  max pressure             p_iso = %-12s %s\n", unbounded(iso.max_pressure).c_str(),
              percent(s.relative_difference.max_pressure).c_str());
  std::printf("  (percentages: (isolated - periodic) / periodic)\n");
  print_groups(s.dimensionless, false);
  print_solver(report, "inside A_n", "iterations");
}

void print_multi_level(const pc::Case& input, const pc::Solution& s) {
  const pc::LocalizationReport& report = s.multi_level->report;
  print_problem(input);
  if (s.sites.size() == 1)
    std::printf("\nperiodic array (localization method, lattice far field, rings = %d)\n",
                report.rings);
  else
    std::printf("\nperiodic array of %zu levels (localization method, rings = %d)\n",
                s.sites.size(), report.rings);
  std::printf("  nominal pressure         pbar  = %s\n", show(s.nominal_pressure).c_str());
  std::printf("  contact area fraction          = %s\n", show(s.contact_area_fraction).c_str());
  print_levels(input.problem, s);
  print_groups(s.dimensionless, s.sites.size() > 1);
  print_solver(report, "around the highest level inside A", "linear solves");
}

void print_fft(const pc::Case& input, const pc::Solution& s) {
  const pc::PeriodicResult& result = *s.fft;
  const pc::FftReport& report = result.field.report;
  const pc::PeriodicGrid& g = result.field.grid;
  const bool lattice = input.problem.has_indenters();
  const pc::DiscretisationError error = s.discretisation_error.value_or(pc::DiscretisationError{});
  print_problem(input);
  if (lattice) {
    std::printf("  cell      %s x %s with %d indenters\n", show(g.lx).c_str(), show(g.ly).c_str(),
                result.indenters_per_cell);
  }
  const auto err = [](double e) {
    return std::isfinite(e) ? "(+- " + show(100.0 * e, "n/a", 2) + " %)" : std::string();
  };
  const bool joined = s.spots_joined.value_or(false);
  std::printf("\nperiodic contact (FFT method, %s kernel, grid %d x %d)\n",
              pc::to_string(input.solver.fft.solver.kernel).c_str(), g.nx, g.ny);
  std::printf("  contact spots per cell          %zu%s\n", result.spots.size(),
              joined ? "  (some hold the surfaces of several indenters: joined on this grid)" : "");
  if (lattice && input.problem.basis.size() > 1)
    std::printf("  contact radius, mean over the indenters in contact = %-12s %s\n",
                show(s.contact_radius).c_str(), err(error.contact_radius).c_str());
  else
    std::printf("  %s = %-12s %s\n",
                lattice ? "contact radius           a    " : "mean spot radius               ",
                show(s.contact_radius).c_str(), err(error.contact_radius).c_str());
  if (lattice)
    std::printf("  load per indenter        P     = %s\n", show(s.load_per_indenter).c_str());
  std::printf("  nominal pressure         pbar  = %s\n", show(s.nominal_pressure).c_str());
  std::printf("  rigid approach           delta = %s\n", show(s.approach.value_or(NAN)).c_str());
  if (!lattice) {
    std::printf("  mean gap (separation)          = %s\n", show(s.mean_gap.value_or(NAN)).c_str());
    // The spot sizes: a rough surface's contact is many spots of many sizes.
    std::vector<double> radii, areas;
    for (const pc::Spot& spot : result.spots) {
      radii.push_back(spot.equivalent_radius);
      areas.push_back(spot.area);
    }
    if (!radii.empty()) {
      std::sort(radii.begin(), radii.end());
      std::sort(areas.begin(), areas.end(), std::greater<>());
      double total = 0.0, half = 0.0;
      for (const double a : areas) total += a;
      std::size_t holding = 0;
      while (holding < areas.size() && half < 0.5 * total) half += areas[holding++];
      const auto quantile = [&](double q) {
        return radii[static_cast<std::size_t>(q * static_cast<double>(radii.size() - 1) + 0.5)];
      };
      std::printf(
          "  spot radii (sqrt(area/pi))     median %s, 90 %% below %s, largest %s; the %zu "
          "largest spots hold half the area (spots.csv)\n",
          show(quantile(0.5), "n/a", 4).c_str(), show(quantile(0.9), "n/a", 4).c_str(),
          show(radii.back(), "n/a", 4).c_str(), holding);
    }
  }
  std::printf("  max pressure             p_max = %-12s %s\n",
              show(s.max_pressure, "unbounded").c_str(), err(error.max_pressure).c_str());
  std::printf("  real contact area fraction     = %-12s %s\n",
              show(s.contact_area_fraction).c_str(), err(error.contact_area_fraction).c_str());
  if (s.plastic_area_fraction)
    std::printf("  plastic area fraction (p = H)  = %s  (hardness H = %s)\n",
                show(*s.plastic_area_fraction).c_str(),
                show(input.solver.fft.solver.hardness).c_str());
  if (lattice && s.isolated) {
    std::printf("  isolated (%s) radius at the same P = %s  (%s)\n",
                s.isolated ? s.isolated->name.c_str() : "none",
                show(s.isolated ? s.isolated->contact_radius : NAN).c_str(),
                percent(s.relative_difference.contact_radius).c_str());
  }
  if (input.problem.basis.size() > 1) print_levels(input.problem, s);
  if (s.discretisation_error) {
    std::printf(
        "  (+-: difference from a grid of half the resolution, the discretisation error "
        "estimate)\n");
  } else {
    std::printf("  (no discretisation error estimate: %s)\n",
                !input.solver.fft.error_estimate ? "solver.error_estimate = false"
                : lattice                        ? "the grid is too small to halve"
                          : "a height map needs even nx, ny >= 8 for the coarse grid");
  }
  if (result.grids.size() > 2) {
    std::printf("  grids solved:");
    for (std::size_t k = 0; k < result.grids.size(); ++k)
      std::printf("%s %d x %d", k > 0 ? "," : "", result.grids[k].nx, result.grids[k].ny);
    std::printf(" (refined toward solver.target_error = %s)\n",
                show(input.solver.fft.target_error).c_str());
  }
  std::printf(
      "\nsolver: %d iterations, %d convolutions, residual %s%s, %s s (setup %s s), %d "
      "thread%s\n",
      report.iterations, report.convolutions, show(report.residual, "n/a", 2).c_str(),
      report.converged ? "" : " (NOT CONVERGED)", show(report.seconds, "n/a", 3).c_str(),
      show(report.setup_seconds, "n/a", 3).c_str(), report.threads, report.threads == 1 ? "" : "s");
}

/// Up to `count` row indices spread evenly over `size` rows, first and last included.
std::vector<std::size_t> sample_rows(std::size_t size, std::size_t count) {
  std::vector<std::size_t> rows;
  if (size <= count) {
    for (std::size_t i = 0; i < size; ++i) rows.push_back(i);
    return rows;
  }
  for (std::size_t k = 0; k < count; ++k) rows.push_back(k * (size - 1) / (count - 1));
  return rows;
}

/// Prints a sample of the curve's rows (the numbers of curve.csv).
void print_sweep(const pc::Case& input, const pc::Sweep& sweep, const std::string& dir) {
  const pc::CurveTable table = pc::curve_table(sweep);
  const auto column = [&](std::size_t row, const std::string& name) {
    for (std::size_t k = 0; k < table.columns.size(); ++k)
      if (table.columns[k] == name) return table.rows[row][k];
    return static_cast<double>(NAN);
  };
  // The isolated reference's name: the localization method's own, else "isolated".
  std::string isolated = input.problem.has_indenters() ? "isolated" : "none";
  if (sweep.method == pc::Method::localization)
    for (const pc::SweepPoint& p : sweep.points)
      if (p.localization && p.localization->isolated) isolated = p.localization->isolated->name;
  print_problem(input);
  const std::string name = pc::to_string(sweep.quantity);
  const auto status_of = [&](std::size_t i) {
    const pc::PointStatus status = sweep.points[i].status;
    return status == pc::PointStatus::ok ? std::string() : "  " + pc::to_string(status);
  };
  if (sweep.map) {
    // What rough-contact users read: the area, the spots, the approach and the separation.
    std::printf("\n%14s %10s %8s %12s %12s %12s\n", name.c_str(), "area frac", "spots", "approach",
                "mean gap", "p_max");
    for (const std::size_t i : sample_rows(sweep.points.size(), 12))
      std::printf("%14s %10s %8s %12s %12s %12s%s\n", show(sweep.points[i].value).c_str(),
                  show(column(i, "contact_area_fraction"), "n/a", 4).c_str(),
                  show(column(i, "spots_per_cell"), "n/a", 6).c_str(),
                  show(column(i, "approach")).c_str(), show(column(i, "mean_gap")).c_str(),
                  show(column(i, "max_pressure")).c_str(), status_of(i).c_str());
    std::printf("(%zu points, %s s)\n", sweep.points.size(), show(sweep.seconds, "n/a", 3).c_str());
  } else if (sweep.levels > 1) {
    std::printf("\n%14s %12s %10s %12s\n", name.c_str(), "p_max", "area frac", "P_cell");
    for (const std::size_t i : sample_rows(sweep.points.size(), 12))
      std::printf("%14s %12s %10s %12s%s\n", show(sweep.points[i].value).c_str(),
                  show(column(i, "max_pressure"), "n/a").c_str(),
                  show(column(i, "contact_area_fraction"), "n/a", 4).c_str(),
                  show(column(i, "load_per_cell")).c_str(), status_of(i).c_str());
    std::printf("(%zu points, %s s)\n", sweep.points.size(), show(sweep.seconds, "n/a", 3).c_str());
  } else {
    std::printf("\n%14s %12s %8s %12s %10s %12s %12s\n", name.c_str(), "a", "a/l", "p_max",
                "area frac", ("a_" + isolated).c_str(), "d_area");
    for (const std::size_t i : sample_rows(sweep.points.size(), 12)) {
      const bool beyond = sweep.points[i].status == pc::PointStatus::beyond_model;
      std::printf(
          "%14s %12s %8s %12s %10s %12s %12s%s\n", show(sweep.points[i].value).c_str(),
          show(column(i, "contact_radius")).c_str(), show(column(i, "a_over_l"), "n/a", 4).c_str(),
          show(column(i, "max_pressure"), beyond ? "n/a" : "unbounded").c_str(),
          show(column(i, "contact_area_fraction"), "n/a", 4).c_str(),
          show(column(i, "isolated_contact_radius")).c_str(),
          percent(column(i, "relative_difference_contact_area")).c_str(), status_of(i).c_str());
    }
    std::printf("(d_area = (isolated - periodic) / periodic contact area; %zu points, %s s)\n",
                sweep.points.size(), show(sweep.seconds, "n/a", 3).c_str());
  }
  if (sweep.levels > 1) {
    // The levels' radii and loads on the same rows, and where each level enters contact.
    std::printf("\n%14s", name.c_str());
    for (int m = 1; m <= sweep.levels; ++m)
      std::printf(" %11s %11s", ("a_" + std::to_string(m)).c_str(),
                  ("P_" + std::to_string(m)).c_str());
    std::printf("\n");
    for (const std::size_t i : sample_rows(sweep.points.size(), 12)) {
      std::printf("%14s", show(sweep.points[i].value).c_str());
      for (int m = 1; m <= sweep.levels; ++m)
        std::printf(" %11s %11s",
                    show(column(i, "contact_radius_" + std::to_string(m)), "n/a", 5).c_str(),
                    show(column(i, "load_per_indenter_" + std::to_string(m)), "n/a", 5).c_str());
      std::printf("\n");
    }
    for (std::size_t m = 0; m < sweep.entry_nominal_pressure.size(); ++m) {
      const double pbar = sweep.entry_nominal_pressure[m];
      if (pbar == 0.0) continue;
      const bool fft = sweep.method == pc::Method::fft;
      if (!std::isfinite(pbar)) {
        std::printf("level %zu: %s\n", m + 1,
                    fft ? "no entry load found (the gap at its apex did not close)"
                        : "does not enter contact before the localization model's limit");
        continue;
      }
      const double value = pc::load_quantity_at(input.problem, sweep.quantity, pbar);
      if (std::isfinite(value))
        std::printf("level %zu enters contact at %s = %s (pbar = %s, %s method)\n", m + 1,
                    name.c_str(), show(value).c_str(), show(pbar).c_str(),
                    fft ? "FFT" : "localization");
      else
        std::printf("level %zu enters contact at pbar = %s (%s method)\n", m + 1,
                    show(pbar).c_str(), fft ? "FFT" : "localization");
    }
  }
  std::printf("wrote %s: curve.csv, sweep.json\n", dir.c_str());
}

void print_family(const pc::FamilyTable& table, const std::string& dir) {
  // The results a reader looks at first, in this order; the rest are in family.csv.
  static const char* const preferred[] = {"contact_radius",
                                          "mean_contact_radius",
                                          "mean_spot_radius",
                                          "contact_radius_fft",
                                          "contact_radius_difference",
                                          "contact_area_fraction",
                                          "max_pressure",
                                          "max_pressure_difference",
                                          "load_per_indenter",
                                          "nominal_pressure",
                                          "tau_max",
                                          "von_mises",
                                          "yield_nominal_pressure",
                                          "points",
                                          "beyond_model",
                                          "not_converged"};
  constexpr std::size_t kShown = 6;
  const std::vector<std::string> all = table.result_columns();
  std::vector<std::string> shown;
  for (const char* name : preferred)
    if (shown.size() < kShown && std::find(all.begin(), all.end(), name) != all.end())
      shown.emplace_back(name);
  for (const std::string& name : all)
    if (shown.size() < kShown && std::find(shown.begin(), shown.end(), name) == shown.end())
      shown.push_back(name);
  std::vector<std::string> header = table.keys();
  header.emplace_back("status");
  header.insert(header.end(), shown.begin(), shown.end());
  std::vector<std::vector<std::string>> cells;
  for (const pc::FamilyTable::Row& row : table.rows()) {
    std::vector<std::string> line = row.values;
    line.push_back(row.status);
    for (const std::string& name : shown)
      line.push_back(show(pc::FamilyTable::value(row, name), "-", 5));
    cells.push_back(std::move(line));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& line : cells) width[c] = std::max(width[c], line[c].size());
  }
  const auto print_line = [&](const std::vector<std::string>& line) {
    for (std::size_t c = 0; c < line.size(); ++c)
      std::printf("%s%*s", c > 0 ? "  " : "", static_cast<int>(width[c]), line[c].c_str());
    std::printf("\n");
  };
  std::printf("\n");
  print_line(header);
  for (const auto& line : cells) print_line(line);
  std::printf(
      "\nwrote %s: family.csv (%zu runs, %zu result columns), runs.json, one folder per "
      "run\n",
      dir.c_str(), table.rows().size(), all.size());
}

}  // namespace console
