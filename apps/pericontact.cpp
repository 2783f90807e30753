/// pericontact: the command line. It reads a case file, calls the library and writes the
/// results; all physics lives in the library.
///
/// Exit codes: 0 success, 1 unexpected failure, 2 bad input (case file or command line),
/// 3 the load is beyond the model's limit (the contact spots would touch).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/field_io.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/version.hpp"
#include "pericontact/io/writers.hpp"

namespace {

namespace fs = std::filesystem;
namespace pc = pericontact;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInput = 2;
constexpr int kExitModelLimit = 3;

const char* const kExitCodes =
    "Exit codes:\n"
    "  0  success\n"
    "  1  unexpected failure (e.g. the output folder cannot be written)\n"
    "  2  bad input: the case file or the command line (the message names the key,\n"
    "     the value and what is allowed); nothing is written\n"
    "  3  model limit: the load would make the contact spots touch (a = l/2), where the\n"
    "     localization method does not apply; nothing is written\n"
    "\n"
    "The case file format, every key and the output columns: docs/input.md";

struct Arguments {
  std::string case_file;
  std::string output;
  std::optional<int> rings;
  bool quiet = false;
};

/// A number for the terminal, or `missing` where it is not finite.
std::string show(double value, const char* missing = "n/a", int digits = 6) {
  if (!std::isfinite(value)) return missing;
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string percent(double relative) {
  if (!std::isfinite(relative)) return "n/a";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%+.2f %%", 100.0 * relative);
  return buffer;
}

std::string output_folder(const Arguments& args) {
  if (!args.output.empty()) return args.output;
  return (fs::path("out") / fs::path(args.case_file).stem()).string();
}

/// Reads the case and applies the command-line overrides. Throws InputError.
pc::Case load_case(const Arguments& args) {
  pc::Case input = pc::read_case_file(args.case_file);
  if (args.rings) {
    input.localization.rings = *args.rings;
    input.resolved["solver"]["rings"] = *args.rings;
    input.resolved["solver"]["rings_from_command_line"] = true;
  }
  return input;
}

/// A number of the summary JSON (null, i.e. unbounded or undefined, becomes NaN).
double number(const nlohmann::json& json) {
  return json.is_number() ? json.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

/// The value of the curve column `name` (any [load] key is a column) in a curve row.
double column(const std::vector<double>& row, const std::string& name) {
  const std::vector<std::string> names = pc::curve_columns();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::numeric_limits<double>::quiet_NaN();
  return row[static_cast<std::size_t>(it - names.begin())];
}

/// The largest value of load quantity `key` the model carries: the load at which the spots
/// (nearly) touch. NaN if it cannot be found (e.g. the flat punch, whose radius is fixed).
double largest_value(const pc::Case& input, const pc::LocalizationSolver& solver,
                     const std::string& key) {
  const pc::Problem& problem = solver.problem();
  if (!problem.indenter().smooth()) return std::numeric_limits<double>::quiet_NaN();
  const double a = std::min(solver.largest_radius(), problem.indenter().max_radius());
  try {
    return column(pc::curve_row(input, solver.solve({pc::LoadKind::contact_radius, a})), key);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

/// A [load] beyond the localization model: the library's message, the largest value of the
/// case's load key the model carries, and that nothing was written. Returns exit code 3.
int report_model_limit(const pc::Case& input, const pc::LocalizationSolver& solver,
                       const pc::ModelLimitError& error) {
  std::fprintf(stderr, "pericontact: model limit: %s\n", error.what());
  const std::string key = input.resolved["load"]["given"].begin().key();
  const double largest = largest_value(input, solver, key);
  if (std::isfinite(largest)) {
    std::fprintf(stderr, "  the largest load.%s the model carries is about %s.\n", key.c_str(),
                 show(largest, "n/a", 3).c_str());
  }
  std::fprintf(stderr, "  nothing was written.\n");
  return kExitModelLimit;
}

void print_problem(const pc::Case& input) {
  const pc::Problem& problem = input.problem;
  std::printf("pericontact %s: %s\n", pc::version, input.source.c_str());
  if (input.surface) {
    std::printf("  surface   height map %s, cell %s x %s\n", input.surface->path.c_str(),
                show(input.surface->lx).c_str(), show(input.surface->ly).c_str());
    std::printf("  material  E* = %s\n", show(problem.material.contact_modulus).c_str());
    return;
  }
  std::printf("  indenter  %s\n", problem.indenter().describe().c_str());
  std::printf("  lattice   %s, nearest-neighbour distance l = %s, %s indenters per unit area\n",
              problem.lattice.kind().c_str(), show(problem.lattice.nearest_distance()).c_str(),
              show(problem.lattice.density(), "n/a", 4).c_str());
  std::printf("  material  E* = %s\n", show(problem.material.contact_modulus).c_str());
}

/// Prints the numbers of summary.json (so the terminal and the file always agree).
void print_solution(const pc::Case& input, const nlohmann::json& summary) {
  const auto& iso = summary["hertz"];
  const auto& diff = summary["relative_difference"];
  const auto& groups = summary["dimensionless"];
  const auto& solver = summary["solver"];
  const auto value = [&](const char* key) { return show(number(summary[key])); };
  const auto unbounded = [](const nlohmann::json& json) { return show(number(json), "unbounded"); };
  const auto group = [&](const char* key) {
    return show(number(groups[key]), groups.contains(key) ? "unbounded" : "n/a", 4);
  };
  print_problem(input);
  std::printf("\nperiodic array (localization method, rings = %d)\n", solver["rings"].get<int>());
  std::printf("  contact radius           a     = %-12s a/l = %s\n",
              value("contact_radius").c_str(), group("a_over_l").c_str());
  std::printf("  load per indenter        P     = %s\n", value("load_per_indenter").c_str());
  std::printf("  nominal pressure         pbar  = %s\n", value("nominal_pressure").c_str());
  std::printf("  max pressure             p_max = %-12s at r = %s, theta = %s\n",
              unbounded(summary["max_pressure"]).c_str(),
              show(number(summary["max_pressure_location"]["r"])).c_str(),
              show(number(summary["max_pressure_location"]["theta"])).c_str());
  std::printf("  centre pressure          p(0)  = %s   (spread over directions %s)\n",
              unbounded(summary["centre_pressure"]).c_str(),
              show(number(summary["centre_pressure_spread"])).c_str());
  std::printf("  mean pressure      P/(pi a^2)  = %s\n", value("mean_pressure").c_str());
  std::printf("  contact area fraction N pi a^2 = %s\n", value("contact_area_fraction").c_str());

  std::printf("\nisolated indenter under the same load (%s)\n",
              iso["name"].get<std::string>().c_str());
  const double a_iso = number(iso["contact_radius"]);
  std::printf("  contact radius           a_iso = %-12s %s\n", show(a_iso).c_str(),
              percent(number(diff["contact_radius"])).c_str());
  std::printf("  spot area          pi a_iso^2  = %-12s %s\n",
              show(std::numbers::pi * a_iso * a_iso).c_str(),
              percent(number(diff["contact_area"])).c_str());
  std::printf("  max pressure             p_iso = %-12s %s\n",
              unbounded(iso["max_pressure"]).c_str(),
              percent(number(diff["max_pressure"])).c_str());
  std::printf("  (percentages: (isolated - periodic) / periodic)\n");

  std::printf("\ndimensionless groups (seed, section 4)\n  ");
  if (groups.contains("a_over_R")) {
    std::printf("a/R = %s, l/R = %s, P' = %s, ", group("a_over_R").c_str(),
                group("l_over_R").c_str(), group("P_prime").c_str());
  }
  std::printf("a/l = %s, pbar' = %s, p'_max = %s\n", group("a_over_l").c_str(),
              group("pbar_prime").c_str(), group("p_max_prime").c_str());

  std::printf(
      "\nsolver: %d x %d nodes, %d unknowns (symmetry order %d), %d neighbours exact inside "
      "A_n = %s, %d iterations, %s s\n",
      solver["radial_nodes"].get<int>(), solver["angular_nodes"].get<int>(),
      solver["unknowns"].get<int>(), solver["symmetry_order"].get<int>(),
      solver["neighbours"].get<int>(), show(number(solver["outer_radius"]), "n/a", 4).c_str(),
      solver["iterations"].get<int>(), show(number(solver["solve_seconds"]), "n/a", 3).c_str());
}

constexpr int kProgressWidth = 78;

/// Progress on a terminal (stderr), one line rewritten in place: `prefix` + message + " ...";
/// empty (no output) with --quiet or when stderr is not a terminal.
std::function<void(const std::string&)> progress_printer(const Arguments& args,
                                                         const std::string& prefix) {
  if (args.quiet || isatty(fileno(stderr)) == 0) return {};
  return [prefix](const std::string& message) {
    std::fprintf(stderr, "\r%-*.*s", kProgressWidth, kProgressWidth,
                 (prefix + message + " ...").c_str());
    std::fflush(stderr);
  };
}

/// Progress of the FFT method.
std::function<void(const std::string&)> fft_progress(const Arguments& args) {
  return progress_printer(args, "fft: solving on the ");
}

void clear_progress(const Arguments& args) {
  if (!args.quiet && isatty(fileno(stderr)) != 0)
    std::fprintf(stderr, "\r%*s\r", kProgressWidth, "");
}

/// The grid fields of an FFT solution as .npy files and one .vti file.
std::vector<std::pair<std::string, std::string>> field_files(const pc::PeriodicResult& result) {
  const pc::FftSolution& f = result.field;
  std::vector<double> height = result.surface.height;
  for (double& h : height) {
    if (!pc::reachable_height(f.grid, h))
      h = std::numeric_limits<double>::quiet_NaN();  // off a punch
  }
  return {{"pressure.npy", pc::npy_bytes(f.grid, f.pressure)},
          {"gap.npy", pc::npy_bytes(f.grid, f.gap)},
          {"displacement.npy", pc::npy_bytes(f.grid, f.displacement)},
          {"height.npy", pc::npy_bytes(f.grid, height)},
          {"fields.vti", pc::vti_text(f.grid, {{"pressure", &f.pressure},
                                               {"gap", &f.gap},
                                               {"displacement", &f.displacement},
                                               {"height", &height}})}};
}

void print_fft_solution(const pc::Case& input, const nlohmann::json& summary) {
  const auto value = [&](const char* key) { return show(number(summary[key])); };
  const auto& solver = summary["solver"];
  const auto& error = summary["discretisation_error"];
  print_problem(input);
  if (!input.surface) {
    std::printf(
        "  cell      %s x %s with %d indenters\n", show(number(summary["cell"]["lx"])).c_str(),
        show(number(summary["cell"]["ly"])).c_str(), summary["cell"]["indenters"].get<int>());
  }
  const auto err = [&](const char* key) {
    return error.contains(key) && error[key].is_number()
               ? "(+- " + show(100.0 * error[key].get<double>(), "n/a", 2) + " %)"
               : std::string();
  };
  std::printf("\nperiodic contact (FFT method, %s kernel, grid %d x %d)\n",
              solver["kernel"].get<std::string>().c_str(), solver["grid"][0].get<int>(),
              solver["grid"][1].get<int>());
  std::printf("  contact spots per cell          %zu%s\n", summary["spots"].size(),
              summary.contains("spots_joined") && summary["spots_joined"].get<bool>()
                  ? "  (neighbouring spots have joined on this grid)"
                  : "");
  std::printf("  contact radius (mean)    a     = %-12s %s\n", value("contact_radius").c_str(),
              err("contact_radius").c_str());
  if (!input.surface) {
    std::printf("  load per indenter        P     = %s\n", value("load_per_indenter").c_str());
  }
  std::printf("  nominal pressure         pbar  = %s\n", value("nominal_pressure").c_str());
  std::printf("  rigid approach           delta = %s\n", value("approach").c_str());
  std::printf("  max pressure             p_max = %-12s %s\n",
              show(number(summary["max_pressure"]), "unbounded").c_str(),
              err("max_pressure").c_str());
  std::printf("  real contact area fraction     = %-12s %s\n",
              value("contact_area_fraction").c_str(), err("contact_area_fraction").c_str());
  if (!input.surface) {
    const auto& iso = summary["hertz"];
    std::printf("  isolated (%s) radius at the same P = %s  (%s)\n",
                iso["name"].get<std::string>().c_str(), show(number(iso["contact_radius"])).c_str(),
                percent(number(summary["relative_difference"]["contact_radius"])).c_str());
  }
  std::printf(
      "  (+-: difference from a grid of half the resolution, the discretisation error "
      "estimate)\n");
  std::printf(
      "\nsolver: %d iterations, %d convolutions, residual %s%s, %s s (setup %s s), %d "
      "threads\n",
      solver["iterations"].get<int>(), solver["convolutions"].get<int>(),
      show(number(solver["residual"]), "n/a", 2).c_str(),
      solver["converged"].get<bool>() ? "" : " (NOT CONVERGED)",
      show(number(solver["solve_seconds"]), "n/a", 3).c_str(),
      show(number(solver["setup_seconds"]), "n/a", 3).c_str(), solver["threads"].get<int>());
}

void warn_unconverged(const pc::PeriodicResult& result, const pc::Case& input) {
  if (result.field.report.converged) return;
  const pc::FftReport& report = result.field.report;
  std::fprintf(stderr,
               "pericontact: warning: the FFT solver stopped after %d iterations with the "
               "residual %.3g above solver.tolerance = %.3g%s\n",
               report.iterations, report.residual, input.fft.solver.tolerance,
               report.iterations >= input.fft.solver.max_iterations
                   ? "; raise solver.fft_max_iterations"
                   : " (the iteration broke down; the results are not a solution)");
}

int run_solve_fft(const Arguments& args, const pc::Case& input) {
  const std::string dir = output_folder(args);
  const pc::PeriodicResult result = pc::solve_periodic(
      input.problem, *input.load, input.fft, fft_progress(args), pc::case_radius_hint(input, *input.load));
  clear_progress(args);
  const nlohmann::json summary = pc::periodic_summary_json(input, result);
  std::vector<std::pair<std::string, std::string>> files = {
      {"summary.json", summary.dump(2) + "\n"}};
  for (auto& file : field_files(result)) files.push_back(std::move(file));
  pc::write_files_atomically(dir, files);
  warn_unconverged(result, input);
  if (!args.quiet) {
    print_fft_solution(input, summary);
    std::printf(
        "wrote %s: summary.json, pressure.npy, gap.npy, displacement.npy, height.npy, "
        "fields.vti\n",
        dir.c_str());
  }
  return kExitOk;
}

/// The case of a command that solves its [load] by one method (solve, stress): the load must
/// be given (`why` says what for) and solver.method must not be "both".
pc::Case load_one_method_case(const Arguments& args, const std::string& command,
                              const std::string& why) {
  pc::Case input = load_case(args);
  if (!input.load)
    throw pc::InputError("load", "(missing)", "`pericontact " + command + "` needs " + why);
  if (input.method == "both") {
    throw pc::InputError("solver.method", "\"both\"",
                         "`" + command +
                             "` runs one method: \"localization\" or \"fft\"; to run both on "
                             "one case use `pericontact compare`");
  }
  return input;
}

int run_solve(const Arguments& args) {
  const pc::Case input =
      load_one_method_case(args, "solve",
                           "a [load] table with one of load_per_indenter, nominal_pressure, "
                           "contact_radius, P_prime, pbar_prime, approach");
  if (input.method == "fft") return run_solve_fft(args, input);
  const std::string dir = output_folder(args);
  const pc::LocalizationSolver solver(input.problem, input.localization);
  pc::SingleLevelSolution solution;
  try {
    solution = solver.solve(*input.load);
  } catch (const pc::ModelLimitError& error) {
    return report_model_limit(input, solver, error);
  }
  const nlohmann::json summary = pc::summary_json(input, solution);
  pc::write_files_atomically(
      dir, {{"summary.json", summary.dump(2) + "\n"},
            {"pressure.csv", pc::pressure_grid_csv(solution)},
            {"pressure_profile.csv", pc::pressure_profile_csv(input.problem, solution)}});
  if (!args.quiet) {
    print_solution(input, summary);
    std::printf("wrote %s: summary.json, pressure.csv, pressure_profile.csv\n", dir.c_str());
  }
  return kExitOk;
}

/// (localization - fft) / fft, or NaN.
double relative_to(double localization, double fft) {
  if (!std::isfinite(localization) || !std::isfinite(fft) || fft == 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (localization - fft) / fft;
}

/// Checks that the case suits both methods (a lattice, a load both take).
void check_both_methods(const pc::Case& input, const std::string& command) {
  if (input.surface) {
    throw pc::InputError("surface", "(given)",
                         command +
                             " needs a lattice of axisymmetric indenters ([lattice] and "
                             "[indenter]): the localization method does not apply to a "
                             "height map");
  }
}

int run_compare(const Arguments& args) {
  pc::Case input = load_case(args);
  check_both_methods(input, "`compare`");
  if (!input.load) {
    throw pc::InputError("load", "(missing)",
                         "`pericontact compare` needs a [load] table with load_per_indenter, "
                         "nominal_pressure, P_prime or pbar_prime");
  }
  const std::string given = input.resolved["load"]["given"].begin().key();
  if (given == "contact_radius" || given == "approach") {
    throw pc::InputError("load." + given, pc::format_value(input.load->value),
                         "`compare` needs a load both methods take: load_per_indenter, "
                         "nominal_pressure, P_prime or pbar_prime");
  }
  const std::string dir = output_folder(args);
  const pc::LocalizationSolver solver(input.problem, input.localization);
  std::optional<pc::SingleLevelSolution> local;
  std::string local_note;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    local = solver.solve(*input.load);
  } catch (const pc::ModelLimitError& error) {
    local_note = error.what();
  }
  const double local_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The grid is sized by the localization radius just found (or, beyond it, the touching one).
  const double hint = local ? local->contact_radius : solver.touching_radius();
  const pc::PeriodicResult exact = pc::solve_periodic(input.problem, *input.load, input.fft, fft_progress(args), hint);
  clear_progress(args);
  warn_unconverged(exact, input);
  const nlohmann::json fft_summary = pc::periodic_summary_json(input, exact);
  const pc::SingleLevelSolution fft = pc::as_single_level(input, exact);
  const nlohmann::json& error = fft_summary["discretisation_error"];

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto quantity = [&](double l, double f, const char* err_key) {
    return nlohmann::json{{"localization", pc::json_number(local ? l : nan)},
                          {"fft", pc::json_number(f)},
                          {"relative_difference", pc::json_number(local ? relative_to(l, f) : nan)},
                          {"fft_discretisation_error",
                           error.contains(err_key) ? error[err_key] : nlohmann::json(nullptr)}};
  };
  nlohmann::json comparison = {
      {"version", pc::version},
      {"source", input.source},
      {"convention",
       "relative_difference = (localization - fft) / fft: the error of the localization method "
       "for this case, the FFT solution taken as exact"},
      {"contact_radius",
       quantity(local ? local->contact_radius : nan, fft.contact_radius, "contact_radius")},
      {"contact_area_fraction", quantity(local ? local->contact_area_fraction : nan,
                                         fft.contact_area_fraction, "contact_area_fraction")},
      {"max_pressure",
       quantity(local ? local->max_pressure : nan, fft.max_pressure, "max_pressure")},
      {"load_per_indenter",
       quantity(local ? local->load_per_indenter : nan, fft.load_per_indenter, "")},
  };

  // The pressure on the spot of the first indenter of the cell: both solutions at the FFT
  // grid's pixel centres within the larger of the two radii.
  std::vector<std::vector<double>> profile_rows;
  double l2_diff = 0.0, l2_ref = 0.0, max_diff = 0.0;
  const pc::PeriodicGrid& g = exact.field.grid;
  const pc::RectangularCell cell = pc::rectangular_cell(input.problem.lattice);
  const pc::Vec2 centre = cell.centres.front();
  if (local) {
    const double reach = std::max(local->contact_radius, fft.contact_radius);
    for (int i = 0; i < g.nx; ++i) {
      for (int j = 0; j < g.ny; ++j) {
        const double dx = pc::periodic_offset(g.x(i) - centre[0], g.lx);
        const double dy = pc::periodic_offset(g.y(j) - centre[1], g.ly);
        const double r = std::hypot(dx, dy);
        if (r >= reach) continue;
        double theta = std::atan2(dy, dx);
        if (theta < 0) theta += 2 * std::numbers::pi;
        const double pl = local->pressure(r, theta);
        const double pf = exact.field.pressure[static_cast<std::size_t>(i) * g.ny + j];
        if (!std::isfinite(pl)) continue;
        l2_diff += (pl - pf) * (pl - pf);
        l2_ref += pf * pf;
        max_diff = std::max(max_diff, std::abs(pl - pf));
      }
    }
    // Two radial lines: toward the nearest neighbour and toward the gap between neighbours.
    for (const double th : input.problem.lattice.neighbour_and_gap_angles()) {
      for (int k = 0; k <= 100; ++k) {
        const double r = 1.1 * reach * k / 100.0;
        const double pf = pc::interpolate_periodic(
            g, exact.field.pressure, centre[0] + r * std::cos(th), centre[1] + r * std::sin(th));
        profile_rows.push_back({r, th, local->pressure(r, th), pf});
      }
    }
  }
  const double peak = exact.field.max_pressure;
  comparison["pressure_profile"] = {
      {"relative_l2_difference",
       local && l2_ref > 0 ? nlohmann::json(std::sqrt(l2_diff / l2_ref)) : nlohmann::json()},
      {"max_difference_over_fft_peak",
       local && peak > 0 ? nlohmann::json(max_diff / peak) : nlohmann::json()},
      {"note",
       "both pressures at the FFT pixel centres on the first indenter's spot; "
       "profile_comparison.csv holds two radial lines (toward a neighbour, toward the gap)"}};

  // Which method to trust: the localization method where it applies and its radius and peak
  // pressure agree with the exact solution to 0.5 % and 2 %; the FFT solution otherwise.
  std::string trust = "fft";
  std::string reason;
  if (!local) {
    reason = "the localization method does not apply at this load (" + local_note + ")";
  } else {
    const double dr = std::abs(relative_to(local->contact_radius, fft.contact_radius));
    const double dp = std::abs(relative_to(local->max_pressure, fft.max_pressure));
    if (dr <= 0.005 && (!std::isfinite(dp) || dp <= 0.02)) {
      trust = "localization";
      reason =
          "it agrees with the exact solution within 0.5 % in contact radius and 2 % in peak "
          "pressure, and took " +
          show(local_seconds, "n/a", 2) + " s against " + show(exact.total_seconds, "n/a", 2) +
          " s";
    } else {
      reason = "the localization method differs from the exact solution by " +
               show(100 * dr, "n/a", 2) + " % in contact radius and " + show(100 * dp, "n/a", 2) +
               " % in peak pressure";
    }
  }
  comparison["recommendation"] = {{"method", trust}, {"reason", reason}};
  comparison["seconds"] = {{"localization", local_seconds}, {"fft", exact.total_seconds}};
  comparison["fft_grid"] = {g.nx, g.ny};
  comparison["input"] = input.resolved;

  std::vector<std::pair<std::string, std::string>> files = {
      {"comparison.json", comparison.dump(2) + "\n"},
      {"summary_fft.json", fft_summary.dump(2) + "\n"},
      {"profile_comparison.csv",
       pc::curve_csv(profile_rows, {"r", "theta", "pressure_localization", "pressure_fft"})}};
  if (local) {
    files.push_back({"summary_localization.json", pc::summary_json(input, *local).dump(2) + "\n"});
  }
  pc::write_files_atomically(dir, files);
  if (!args.quiet) {
    print_problem(input);
    std::printf("\n%-24s %14s %14s %12s %12s\n", "", "localization", "fft (exact)", "difference",
                "fft error");
    for (const char* key :
         {"contact_radius", "contact_area_fraction", "max_pressure", "load_per_indenter"}) {
      const auto& q = comparison[key];
      const std::string err =
          q["fft_discretisation_error"].is_number()
              ? "+-" + show(100 * q["fft_discretisation_error"].get<double>(), "n/a", 2) + " %"
              : "";
      std::printf("%-24s %14s %14s %12s %12s\n", key, show(number(q["localization"])).c_str(),
                  show(number(q["fft"])).c_str(), percent(number(q["relative_difference"])).c_str(),
                  err.c_str());
    }
    if (local) {
      std::printf(
          "pressure on the spot: relative L2 difference %s, largest difference %s of the peak\n",
          show(number(comparison["pressure_profile"]["relative_l2_difference"]), "n/a", 3).c_str(),
          show(number(comparison["pressure_profile"]["max_difference_over_fft_peak"]), "n/a", 3)
              .c_str());
    }
    std::printf("\ntrust: %s - %s\n", trust.c_str(), reason.c_str());
    std::printf("time: localization %s s, fft %s s (grid %d x %d)\n",
                show(local_seconds, "n/a", 3).c_str(), show(exact.total_seconds, "n/a", 3).c_str(),
                g.nx, g.ny);
    std::printf("wrote %s: comparison.json, summary_fft.json, %sprofile_comparison.csv\n",
                dir.c_str(), local ? "summary_localization.json, " : "");
  }
  return kExitOk;
}

/// The columns the FFT method adds to a sweep with method = "both".
const std::vector<std::string> kFftColumns = {
    "fft_contact_radius",
    "fft_contact_area_fraction",
    "fft_max_pressure",
    "fft_load_per_indenter",
    "fft_nominal_pressure",
    "fft_approach",
    "fft_spots_per_cell",
    "fft_error_contact_radius",
    "fft_error_max_pressure",
    "fft_iterations",
    "relative_difference_localization_fft_contact_radius"};

/// A sweep point of the FFT method: the curve row (same columns as the localization method)
/// and the extra columns of kFftColumns.
/// `radius_hint`, where positive, sizes the grid (see solve_periodic).
std::pair<std::vector<double>, std::vector<double>> fft_point(const pc::Case& input,
                                                              const pc::LoadSpec& load,
                                                              double localization_radius,
                                                              double radius_hint) {
  const pc::PeriodicResult result = pc::solve_periodic(
      input.problem, load, input.fft, {}, radius_hint > 0.0 ? radius_hint : pc::case_radius_hint(input, load));
  warn_unconverged(result, input);
  const pc::SingleLevelSolution single = pc::as_single_level(input, result);
  const pc::DiscretisationError error = pc::discretisation_error(input.problem, result);
  const pc::PeriodicFigures& f = result.figures;
  std::vector<double> extra = {
      f.contact_radius,
      f.contact_area_fraction,
      single.max_pressure,  // NaN where the peak is unbounded (cone tip, punch edge)
      result.load_per_indenter,
      f.nominal_pressure,
      f.approach,
      static_cast<double>(f.spots),
      error.contact_radius,
      error.max_pressure,
      static_cast<double>(result.field.report.iterations),
      relative_to(localization_radius, f.contact_radius)};
  return {pc::curve_row(input, single), extra};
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

/// Prints a sample of the curve rows (the numbers of curve.csv).
void print_sweep(const pc::Case& input, const std::vector<std::vector<double>>& rows,
                 const std::string& isolated_name, double seconds, const std::string& dir) {
  const pc::SweepSpec& sweep = *input.sweep;
  print_problem(input);
  std::printf("\n%14s %12s %8s %12s %10s %12s %12s\n", sweep.quantity.c_str(), "a", "a/l", "p_max",
              "N pi a^2", ("a_" + isolated_name).c_str(), "d_area");
  for (const std::size_t i : sample_rows(rows.size(), 12)) {
    const std::vector<double>& row = rows[i];
    std::printf("%14s %12s %8s %12s %10s %12s %12s\n", show(sweep.values[i]).c_str(),
                show(column(row, "contact_radius")).c_str(),
                show(column(row, "a_over_l"), "n/a", 4).c_str(),
                show(column(row, "max_pressure"), "unbounded").c_str(),
                show(column(row, "contact_area_fraction"), "n/a", 4).c_str(),
                show(column(row, "hertz_contact_radius")).c_str(),
                percent(column(row, "relative_difference_contact_area")).c_str());
  }
  std::printf("(d_area = (isolated - periodic) / periodic contact area; %zu points, %s s)\n",
              rows.size(), show(seconds, "n/a", 3).c_str());
  std::printf("wrote %s: curve.csv, sweep.json\n", dir.c_str());
}

int run_sweep(const Arguments& args) {
  pc::Case input = load_case(args);
  if (!input.sweep) {
    throw pc::InputError("sweep", "(missing)",
                         "`pericontact sweep` needs a [sweep] table: quantity and either from, "
                         "to, points (spacing) or values");
  }
  const pc::SweepSpec& sweep = *input.sweep;
  std::vector<pc::LoadSpec> loads;  // converted (and checked) before anything is solved
  for (const double value : sweep.values) {
    loads.push_back(pc::load_from_key(input.problem, sweep.quantity, value));
  }
  const std::string dir = output_folder(args);
  std::optional<pc::LocalizationSolver> local_solver;
  if (input.method != "fft") local_solver.emplace(input.problem, input.localization);
  const auto progress = progress_printer(args, "sweep ");
  const auto start = std::chrono::steady_clock::now();
  std::string isolated_name = input.surface ? "none" : "isolated";
  std::vector<std::vector<double>> rows;
  std::vector<std::string> columns = pc::curve_columns();
  if (input.method == "both") columns.insert(columns.end(), kFftColumns.begin(), kFftColumns.end());
  double guess = 0.0;  // each point starts from the previous point's contact radius
  for (std::size_t i = 0; i < loads.size(); ++i) {
    if (progress)
      progress(std::to_string(i + 1) + "/" + std::to_string(loads.size()) + "  " + sweep.quantity +
               " = " + show(sweep.values[i]));
    try {
      if (input.method == "fft") {
        rows.push_back(
            fft_point(input, loads[i], std::numeric_limits<double>::quiet_NaN(), 0.0).first);
        continue;
      }
      std::vector<double> row;
      double local_radius = std::numeric_limits<double>::quiet_NaN();
      if (input.method == "both") {
        // Beyond the localization method's limit its columns are NaN; the FFT columns go on.
        try {
          const pc::SingleLevelSolution solution = local_solver->solve(loads[i], guess);
          guess = solution.contact_radius;
          local_radius = solution.contact_radius;
          row = pc::curve_row(input, solution);
        } catch (const pc::ModelLimitError&) {
          row.assign(pc::curve_columns().size(), std::numeric_limits<double>::quiet_NaN());
        }
        const double hint = std::isfinite(local_radius) ? local_radius : local_solver->touching_radius();
        const auto fft = fft_point(input, loads[i], local_radius, hint);
        row.insert(row.end(), fft.second.begin(), fft.second.end());
        rows.push_back(row);
        continue;
      }
      const pc::SingleLevelSolution solution = local_solver->solve(loads[i], guess);
      guess = solution.contact_radius;
      isolated_name = solution.isolated.name;
      rows.push_back(pc::curve_row(input, solution));
    } catch (const pc::ModelLimitError& error) {
      if (progress) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "pericontact: model limit at sweep point %zu of %zu (%s = %s): %s\n",
                   i + 1, loads.size(), sweep.quantity.c_str(), show(sweep.values[i]).c_str(),
                   error.what());
      if (i > 0) {
        std::fprintf(stderr, "  points 1-%zu solved (%s up to %s).\n", i, sweep.quantity.c_str(),
                     show(sweep.values[i - 1]).c_str());
      }
      const double largest =
          local_solver ? largest_value(input, *local_solver, sweep.quantity) : std::nan("");
      if (std::isfinite(largest)) {
        std::fprintf(stderr,
                     "  the largest %s the model carries is about %s (near touching it depends "
                     "on the discretisation): keep sweep.to, or every sweep.values entry, below "
                     "it.\n",
                     sweep.quantity.c_str(), show(largest, "n/a", 3).c_str());
      }
      std::fprintf(stderr, "  nothing was written.\n");
      return kExitModelLimit;
    } catch (const pc::InputError& error) {
      if (progress) std::fprintf(stderr, "\n");
      std::fprintf(stderr,
                   "pericontact: input error at sweep point %zu of %zu (%s = %s): %s\n"
                   "  nothing was written. (keys and allowed values: docs/input.md)\n",
                   i + 1, loads.size(), sweep.quantity.c_str(), show(sweep.values[i]).c_str(),
                   error.what());
      return kExitInput;
    }
  }
  clear_progress(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary = {{"version", pc::version},   {"source", input.source},
                                  {"method", input.method},   {"quantity", sweep.quantity},
                                  {"points", rows.size()},    {"columns", columns},
                                  {"solve_seconds", seconds}, {"input", input.resolved}};
  pc::write_files_atomically(
      dir, {{"curve.csv", pc::curve_csv(rows, columns)}, {"sweep.json", summary.dump(2) + "\n"}});
  if (!args.quiet) {
    print_sweep(input, rows, isolated_name, seconds, dir);
  }
  return kExitOk;
}

// ---------------------------------------------------------------------------------------------
// stress

/// A depth profile as CSV: z and the stress columns (without the hydrostatic stress).
std::string profile_csv(const std::vector<double>& depths,
                        const std::vector<pc::StressTensor>& stresses) {
  const auto& names = pc::stress_field_names();
  std::vector<std::string> columns = {"z"};
  columns.insert(columns.end(), names.begin(), names.end() - 1);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    const auto record = pc::stress_record(stresses[k]);
    std::vector<double> row = {depths[k]};
    row.insert(row.end(), record.begin(), record.end() - 1);
    rows.push_back(std::move(row));
  }
  return pc::curve_csv(rows, columns);
}

/// The twelve stress fields of a set of points, one vector per field.
std::vector<std::vector<double>> field_columns(const std::vector<pc::StressTensor>& stresses) {
  std::vector<std::vector<double>> columns(pc::stress_field_names().size(),
                                           std::vector<double>(stresses.size()));
  for (std::size_t k = 0; k < stresses.size(); ++k) {
    const auto record = pc::stress_record(stresses[k]);
    for (std::size_t c = 0; c < record.size(); ++c) columns[c][k] = record[c];
  }
  return columns;
}

std::vector<pc::NamedField> named(const std::vector<std::vector<double>>& columns) {
  std::vector<pc::NamedField> fields;
  for (std::size_t c = 0; c < columns.size(); ++c)
    fields.push_back({pc::stress_field_names()[c], &columns[c]});
  return fields;
}

nlohmann::json point_json(const pc::StressPoint& p) {
  return {{"max", p.value}, {"x", p.x}, {"y", p.y}, {"z", p.z}};
}

int run_stress(const Arguments& args) {
  const pc::Case input = load_one_method_case(
      args, "stress", "a [load] table: the stresses are those under that load");
  const pc::StressSettings& settings = input.stress;
  if (settings.yield_stress) pc::check_yield_onset_case(input);  // before any solve
  const std::string dir = output_folder(args);
  const auto start = std::chrono::steady_clock::now();
  const auto progress = progress_printer(args, "stress: ");
  nlohmann::json summary;
  std::optional<pc::StressField> field;
  if (input.method == "fft") {
    const pc::PeriodicResult result = pc::solve_periodic(
      input.problem, *input.load, input.fft, fft_progress(args), pc::case_radius_hint(input, *input.load));
    clear_progress(args);
    warn_unconverged(result, input);
    summary = pc::periodic_summary_json(input, result);
    field.emplace(input, result);
  } else {
    const pc::LocalizationSolver solver(input.problem, input.localization);
    pc::SingleLevelSolution solution;
    try {
      solution = solver.solve(*input.load);
    } catch (const pc::ModelLimitError& error) {
      return report_model_limit(input, solver, error);
    }
    summary = pc::summary_json(input, solution);
    field.emplace(input, solution);
  }

  const pc::PeriodicGrid& grid = field->map_grid();
  const auto nx = static_cast<std::size_t>(grid.nx), ny = static_cast<std::size_t>(grid.ny);
  if (settings.volume) {  // before any stress is computed
    const auto points = nx * ny * static_cast<std::size_t>(settings.volume_depths);
    constexpr std::size_t kMaxVolumePoints = std::size_t{1} << 24;  // 12 fields: 1.6 GB
    if (points > kMaxVolumePoints)
      throw pc::InputError("stress.volume_depths", std::to_string(settings.volume_depths),
                           "the volume would hold " + std::to_string(points) + " points (" +
                               std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                               std::to_string(settings.volume_depths) +
                               "), more than 2^24 = 16777216; use fewer depths or a coarser "
                               "map grid");
  }

  std::vector<double> depths(settings.points);
  for (int k = 0; k < settings.points; ++k)
    depths[k] = settings.max_depth * k / (settings.points - 1);
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json profiles = nlohmann::json::array();
  auto add_profile = [&](const std::string& name, pc::Vec2 point) {
    files.push_back({name, profile_csv(depths, field->profile(point[0], point[1], depths))});
    profiles.push_back({{"file", name}, {"x", point[0]}, {"y", point[1]}});
  };
  add_profile("profile_spot_centre.csv", field->spot_centre());
  add_profile("profile_gap_centre.csv", field->gap_centre());
  for (std::size_t k = 0; k < settings.profile_points.size(); ++k)
    add_profile("profile_point_" + std::to_string(k + 1) + ".csv", settings.profile_points[k]);

  const std::size_t nf = pc::stress_field_names().size();
  nlohmann::json planes = nlohmann::json::array();
  for (std::size_t k = 0; k < settings.planes.size(); ++k) {
    if (progress)
      progress("map " + std::to_string(k + 1) + " of " + std::to_string(settings.planes.size()));
    const auto columns = field_columns(field->plane(settings.planes[k]));
    std::vector<double> stacked;
    for (const auto& c : columns) stacked.insert(stacked.end(), c.begin(), c.end());
    const std::string stem = "plane_" + std::to_string(k + 1);
    files.push_back({stem + ".vti", pc::vti_text(grid, named(columns), settings.planes[k])});
    files.push_back({stem + ".npy", pc::npy_array_bytes({nf, nx, ny}, stacked)});
    planes.push_back({{"z", settings.planes[k]}, {"vti", stem + ".vti"}, {"npy", stem + ".npy"}});
  }
  nlohmann::json volume = nullptr;
  if (settings.volume) {
    const int nz = settings.volume_depths;
    const double dz = settings.max_depth / (nz - 1);
    std::vector<std::vector<double>> columns(nf, std::vector<double>(nx * ny * nz));
    for (int k = 0; k < nz; ++k) {
      if (progress)
        progress("volume, plane " + std::to_string(k + 1) + " of " + std::to_string(nz));
      const auto plane = field_columns(field->plane(k * dz));
      for (std::size_t c = 0; c < nf; ++c)
        for (std::size_t p = 0; p < nx * ny; ++p) columns[c][p * nz + k] = plane[c][p];
    }
    std::vector<double> stacked;
    for (const auto& c : columns) stacked.insert(stacked.end(), c.begin(), c.end());
    files.push_back({"volume.vti", pc::vti_volume_text(grid, nz, dz, named(columns))});
    files.push_back(
        {"volume.npy", pc::npy_array_bytes({nf, nx, ny, static_cast<std::size_t>(nz)}, stacked)});
    volume = {{"vti", "volume.vti"}, {"npy", "volume.npy"}, {"depths", nz}, {"dz", dz}};
  }
  if (progress) progress("searching the cell for the maxima");
  const pc::StressMaxima maxima = pc::stress_maxima(*field, settings.max_depth);

  nlohmann::json stress = {
      {"method", field->method()},
      {"poisson_ratio", settings.poisson_ratio},
      {"mean_stress", pc::to_string(settings.mean_stress)},
      {"mean_in_plane_stress",
       pc::mean_in_plane_stress(settings.mean_stress, field->nominal_pressure(),
                                settings.poisson_ratio)},
      {"nominal_pressure", field->nominal_pressure()},
      {"max_depth", settings.max_depth},
      {"criterion", settings.criterion},
      {"tau_max", point_json(maxima.tau_max)},
      {"von_mises", point_json(maxima.von_mises)},
      {"fields", pc::stress_field_names()},
      {"profiles", profiles},
      {"planes", planes},
      {"volume", volume},
      {"map_grid", {grid.nx, grid.ny}},
      {"cell", {grid.lx, grid.ly}}};
  // Unbounded pressures (flat punch edge, cone tip, power law k <= 1) make the stresses
  // unbounded there: the maxima found are those the search reached, not the field's.
  const bool bounded = pc::pressure_bounded(input.problem);
  stress["maxima_bounded"] = bounded;
  if (!bounded) {
    stress["maxima_note"] =
        "the contact pressure of this indenter is unbounded, and so are the stresses at the "
        "surface there; tau_max and von_mises are the largest values the search reached and "
        "depend on its resolution";
  }
  stress["yield_stress"] = settings.yield_stress ? nlohmann::json(*settings.yield_stress) : nullptr;
  if (settings.yield_stress) {
    const pc::YieldOnset onset = pc::yield_onset(input, *field, maxima, progress);
    if (onset.reached) {
      stress["yield_onset"] = {{"nominal_pressure", onset.nominal_pressure},
                               {"load_per_indenter", onset.load_per_indenter},
                               {"x", onset.where.x},
                               {"y", onset.where.y},
                               {"z", onset.where.z},
                               {"measure", onset.where.value},
                               {"solves", onset.solves}};
    } else {
      stress["yield_onset"] = {
          {"nominal_pressure", nullptr}, {"note", onset.note}, {"solves", onset.solves}};
    }
  }
  clear_progress(args);
  stress["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary["stress"] = stress;
  files.insert(files.begin(), {"summary.json", summary.dump(2) + "\n"});
  pc::write_files_atomically(dir, files);

  if (!args.quiet) {
    print_problem(input);
    const double pbar = field->nominal_pressure();
    std::printf("  stresses  %s method, nu = %s, mean in-plane stress \"%s\", depth 0 .. %s\n",
                field->method().c_str(), show(settings.poisson_ratio).c_str(),
                pc::to_string(settings.mean_stress).c_str(), show(settings.max_depth).c_str());
    std::printf("nominal pressure      pbar = %s\n", show(pbar).c_str());
    const auto line = [&](const char* name, const pc::StressPoint& p) {
      std::printf("%-21s %s = %s pbar at x = %s, y = %s, z = %s\n", name, show(p.value).c_str(),
                  show(p.value / pbar, "n/a", 4).c_str(), show(p.x, "n/a", 4).c_str(),
                  show(p.y, "n/a", 4).c_str(), show(p.z, "n/a", 4).c_str());
    };
    line("max tau_max", maxima.tau_max);
    line("max von Mises", maxima.von_mises);
    if (!bounded)
      std::printf(
          "  (the indenter, %s, has an unbounded pressure, and the stresses at the\n"
          "   surface are unbounded there: the maxima above are where the search stopped)\n",
          input.problem.indenter().describe().c_str());
    if (settings.yield_stress) {
      const auto& onset = stress["yield_onset"];
      if (onset["nominal_pressure"].is_null()) {
        std::printf("yield onset           not found: %s\n",
                    onset["note"].get<std::string>().c_str());
      } else {
        std::printf("yield onset (%s)  pbar = %s at x = %s, y = %s, z = %s (%d solves)\n",
                    settings.criterion == "tresca" ? "Tresca" : "von Mises",
                    show(number(onset["nominal_pressure"])).c_str(),
                    show(number(onset["x"]), "n/a", 4).c_str(),
                    show(number(onset["y"]), "n/a", 4).c_str(),
                    show(number(onset["z"]), "n/a", 4).c_str(), onset["solves"].get<int>());
      }
    }
    std::printf("wrote %s: summary.json, %zu profiles, %zu maps%s\n", dir.c_str(), profiles.size(),
                planes.size(), settings.volume ? ", volume" : "");
  }
  return kExitOk;
}

void add_common_options(CLI::App& command, Arguments& args) {
  command.add_option("case", args.case_file, "The case file (TOML), see docs/input.md")
      ->required()
      ->type_name("CASE.toml");
  command
      .add_option("-o,--output", args.output,
                  "Folder for the results (created if needed); default out/<case file name>")
      ->type_name("DIR");
  command
      .add_option("--rings", args.rings,
                  "Override solver.rings: neighbour shells treated exactly (>= 0)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  command.add_flag("-q,--quiet", args.quiet,
                   "Print nothing on success (errors still go to stderr)");
}

/// Parses the command line and runs the subcommand; returns the exit code.
int run_cli(int argc, char** argv) {
  CLI::App app{
      "pericontact: periodic contact of a regular array of axisymmetric indenters (or of any\n"
      "periodic height map) with an elastic half-space, by Goryacheva's localization method\n"
      "(fast) or by an exact periodic FFT boundary-element solver. The case file describes the\n"
      "material, the lattice and the indenter shape (or a [surface] height map), the load and\n"
      "the solver (solver.method = \"localization\" or \"fft\"); see docs/input.md.\n"
      "Run `pericontact <command> --help` for each command.",
      "pericontact"};
  app.set_version_flag("--version", std::string("pericontact ") + pc::version,
                       "Print the version and exit");
  app.require_subcommand(1);
  app.footer(kExitCodes);

  Arguments solve_args;
  CLI::App* solve =
      app.add_subcommand("solve", "Solve one case: contact radius, loads and pressure on a spot");
  add_common_options(*solve, solve_args);
  solve->footer(
      std::string(
          "Computes, for the load in [load], the contact radius a, the load per indenter P,\n"
          "the nominal pressure pbar = N P, the pressure on each contact spot (maximum,\n"
          "centre, mean) and the real contact area fraction N pi a^2 of the periodic\n"
          "array, and compares them with the isolated indenter under the same P (Hertz\n"
          "for spheres, Sneddon for cones, Boussinesq for flat punches). Prints a summary.\n"
          "\n"
          "Files written in DIR (default out/<case file name>):\n"
          "  summary.json          results, isolated reference (key \"hertz\"), relative\n"
          "                        differences, dimensionless groups, solver report and\n"
          "                        the resolved input\n"
          "  pressure.csv          pressure on a polar grid: r,theta,x,y,pressure\n"
          "  pressure_profile.csv  radial profiles toward a neighbour and toward the gap,\n"
          "                        with the isolated profile at the same load\n"
          "\n"
          "Example: pericontact solve examples/seed_fig4.toml\n\n") +
      kExitCodes);

  Arguments sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "Solve a series of loads from [sweep] and write the curve");
  add_common_options(*sweep, sweep_args);
  sweep->footer(
      std::string("Solves every value of [sweep] (quantity = any [load] key, from/to/points/\n"
                  "spacing or values), each point starting from the previous contact radius,\n"
                  "and prints a short table; for example the seed's Fig. 5, the contact radius\n"
                  "against pbar_prime compared with Hertz. Progress goes to stderr when it is a\n"
                  "terminal.\n"
                  "\n"
                  "Files written in DIR (default out/<case file name>):\n"
                  "  curve.csv   one row per sweep value: contact_radius, load_per_indenter,\n"
                  "              nominal_pressure, max_pressure, ..., hertz_contact_radius, ...\n"
                  "              (every column is listed in docs/input.md)\n"
                  "  sweep.json  the resolved input and the column names\n"
                  "A point beyond the model limit stops the sweep with exit code 3 and writes\n"
                  "nothing; the message names the point and the largest value allowed.\n"
                  "\n"
                  "Example: pericontact sweep examples/seed_fig5_sweep.toml\n\n") +
      kExitCodes);

  Arguments compare_args;
  CLI::App* compare = app.add_subcommand(
      "compare", "Solve one case by both methods and report the localization method's error");
  add_common_options(*compare, compare_args);
  compare->footer(
      std::string(
          "Solves the case's [load] by the localization method and by the exact periodic FFT\n"
          "solver, and reports for the contact radius, the real contact area fraction, the\n"
          "peak pressure and the load per indenter the two values and their relative\n"
          "difference (localization - fft) / fft, with the FFT result's own discretisation\n"
          "error; then the difference of the pressure on a spot, and which method to trust for\n"
          "this case. The FFT settings come from [solver] (grid or points_per_radius, kernel,\n"
          "tolerance); solver.method is ignored.\n"
          "\n"
          "Files written in DIR (default out/<case file name>):\n"
          "  comparison.json            for contact_radius, contact_area_fraction, max_pressure,\n"
          "                             load_per_indenter: localization, fft,\n"
          "                             relative_difference; pressure_profile; recommendation\n"
          "  summary_fft.json           the FFT solution (the keys of `solve`)\n"
          "  summary_localization.json  the localization solution (if the load is within it)\n"
          "  profile_comparison.csv     r,theta,pressure_localization,pressure_fft along two\n"
          "                             radial lines (toward a neighbour, toward the gap)\n"
          "\n"
          "Example: pericontact compare examples/compare_hexagonal.toml\n\n") +
      kExitCodes);

  Arguments stress_args;
  CLI::App* stress = app.add_subcommand(
      "stress", "Stresses under the surface: profiles, maps, maxima and the yield onset");
  add_common_options(*stress, stress_args);
  stress->footer(
      std::string(
          "Solves the case's [load] (solver.method = \"localization\" or \"fft\") and computes\n"
          "the stress field in the half-space: all six components, the principal stresses,\n"
          "the principal shear stress tau_max = (s1 - s3)/2 and von Mises. [stress] sets the\n"
          "Poisson ratio (poisson_ratio, default the material's), the profiles' depth\n"
          "(max_depth, points), maps at depths (planes = [...]), a volume (volume = true),\n"
          "more profiles (profile_points = [[x, y], ...]), the mean in-plane stress\n"
          "convention (mean_stress = \"seed\", \"uniaxial_strain\" or \"zero\") and, with\n"
          "yield_stress and criterion (\"von_mises\" or \"tresca\"), the nominal pressure at\n"
          "which yield starts (found by solving at increasing load).\n"
          "\n"
          "Files written in DIR (default out/<case file name>):\n"
          "  summary.json             the solution (keys of `solve`) and \"stress\": tau_max and\n"
          "                           von_mises {max, x, y, z}, yield_onset, files, settings\n"
          "  profile_spot_centre.csv  z,sxx,syy,szz,sxy,sxz,syz,s1,s2,s3,tau_max,von_mises on\n"
          "                           the axis of a spot (Oz)\n"
          "  profile_gap_centre.csv   the same through the centre of the unloaded zone (O'z)\n"
          "  profile_point_K.csv      the same at the K-th of stress.profile_points\n"
          "  plane_K.vti, plane_K.npy the K-th map of stress.planes (ParaView; NumPy array of\n"
          "                           shape (12, nx, ny), fields in summary's stress.fields)\n"
          "  volume.vti, volume.npy   with stress.volume = true (shape (12, nx, ny, nz))\n"
          "\n"
          "Example: pericontact stress examples/stress_fig7.toml\n\n") +
      kExitCodes);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInput;
  }

  try {
    if (solve->parsed()) return run_solve(solve_args);
    if (compare->parsed()) return run_compare(compare_args);
    if (stress->parsed()) return run_stress(stress_args);
    return run_sweep(sweep_args);
  } catch (const pc::InputError& error) {
    std::fprintf(stderr,
                 "pericontact: input error: %s\n  (keys and allowed values: docs/input.md)\n",
                 error.what());
    return kExitInput;
  } catch (const pc::ModelLimitError& error) {
    std::fprintf(stderr, "pericontact: model limit: %s\n", error.what());
    return kExitModelLimit;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pericontact: error: %s\n", error.what());
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pericontact: error: %s\n", error.what());
  } catch (...) {
    std::fprintf(stderr, "pericontact: unknown error\n");
  }
  return kExitFailure;
}
