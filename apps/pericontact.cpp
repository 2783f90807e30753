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
#include <exception>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/case.hpp"
#include "pericontact/error.hpp"
#include "pericontact/localization.hpp"
#include "pericontact/version.hpp"
#include "pericontact/writers.hpp"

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
double largest_value(const pc::LocalizationSolver& solver, const std::string& key) {
  const pc::Problem& problem = solver.problem();
  if (!problem.indenter.smooth()) return std::numeric_limits<double>::quiet_NaN();
  // Just inside the touching radius, as the solver's own search limit.
  const double a = std::min(solver.touching_radius() * (1.0 - 2e-4), problem.indenter.max_radius());
  try {
    return column(pc::curve_row(problem, solver.solve({pc::LoadKind::contact_radius, a})), key);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

void print_problem(const pc::Case& input) {
  const pc::Problem& problem = input.problem;
  std::printf("pericontact %s: %s\n", pc::version, input.source.c_str());
  std::printf("  indenter  %s\n", problem.indenter.describe().c_str());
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

int run_solve(const Arguments& args) {
  pc::Case input = load_case(args);
  if (!input.load) {
    throw pc::InputError("load", "(missing)",
                         "`pericontact solve` needs a [load] table with one of load_per_indenter, "
                         "nominal_pressure, contact_radius, P_prime, pbar_prime");
  }
  const std::string dir = output_folder(args);
  const pc::LocalizationSolver solver(input.problem, input.localization);
  pc::SingleLevelSolution solution;
  try {
    solution = solver.solve(*input.load);
  } catch (const pc::ModelLimitError& error) {
    std::fprintf(stderr, "pericontact: model limit: %s\n", error.what());
    const std::string key = input.resolved["load"]["given"].begin().key();
    const double largest = largest_value(solver, key);
    if (std::isfinite(largest)) {
      std::fprintf(stderr, "  the largest load.%s the model carries is about %s.\n", key.c_str(),
                   show(largest, "n/a", 3).c_str());
    }
    std::fprintf(stderr, "  nothing was written.\n");
    return kExitModelLimit;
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
  const pc::LocalizationSolver solver(input.problem, input.localization);
  const bool progress = !args.quiet && isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  std::string isolated_name = "isolated";
  std::vector<std::vector<double>> rows;
  double guess = 0.0;  // each point starts from the previous point's contact radius
  for (std::size_t i = 0; i < loads.size(); ++i) {
    if (progress) {
      std::fprintf(stderr, "\rsweep %zu/%zu  %s = %s   ", i + 1, loads.size(),
                   sweep.quantity.c_str(), show(sweep.values[i]).c_str());
      std::fflush(stderr);
    }
    try {
      const pc::SingleLevelSolution solution = solver.solve(loads[i], guess);
      guess = solution.contact_radius;
      isolated_name = solution.isolated.name;
      rows.push_back(pc::curve_row(input.problem, solution));
    } catch (const pc::ModelLimitError& error) {
      if (progress) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "pericontact: model limit at sweep point %zu of %zu (%s = %s): %s\n",
                   i + 1, loads.size(), sweep.quantity.c_str(), show(sweep.values[i]).c_str(),
                   error.what());
      if (i > 0) {
        std::fprintf(stderr, "  points 1-%zu solved (%s up to %s).\n", i, sweep.quantity.c_str(),
                     show(sweep.values[i - 1]).c_str());
      }
      const double largest = largest_value(solver, sweep.quantity);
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
  if (progress) std::fprintf(stderr, "\r%*s\r", 60, "");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary = {{"version", pc::version},         {"source", input.source},
                                  {"quantity", sweep.quantity},     {"points", rows.size()},
                                  {"columns", pc::curve_columns()}, {"solve_seconds", seconds},
                                  {"input", input.resolved}};
  pc::write_files_atomically(
      dir, {{"curve.csv", pc::curve_csv(rows)}, {"sweep.json", summary.dump(2) + "\n"}});
  if (!args.quiet) {
    print_sweep(input, rows, isolated_name, seconds, dir);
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
      "pericontact: periodic contact of a regular array of axisymmetric indenters with an\n"
      "elastic half-space, by the localization method (Goryacheva). The case file describes\n"
      "the material, the lattice, the indenter shape, the load and the solver; see\n"
      "docs/input.md. Run `pericontact solve --help` or `pericontact sweep --help` for more.",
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInput;
  }

  try {
    if (solve->parsed()) return run_solve(solve_args);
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
