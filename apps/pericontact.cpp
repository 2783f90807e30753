/// pericontact: the command line. It parses the arguments, reads the case file, calls one study
/// of the library, prints from its result and has the library write the files. All physics
/// lives in the library.
///
/// Exit codes: 0 success, 1 unexpected failure, 2 bad input (case file or command line),
/// 3 the load is beyond the model's limit (the contact spots would touch), 4 a solver did not
/// converge (the outputs are written, marked "converged": false).
#include <pthread.h>
#include <sys/auxv.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "console.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/case_design.hpp"
#include "pericontact/io/case_family.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/io/family_table.hpp"
#include "pericontact/io/output_folder.hpp"
#include "pericontact/io/writers.hpp"
#include "pericontact/resources.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"
#include "pericontact/version.hpp"

namespace {

namespace fs = std::filesystem;
namespace pc = pericontact;
using namespace console;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInput = 2;
constexpr int kExitModelLimit = 3;
constexpr int kExitNotConverged = 4;
constexpr int kExitTargetNotMet = 5;

const char* const kExitCodes =
    "Exit codes:\n"
    "  0  success\n"
    "  1  unexpected failure (e.g. the output folder cannot be written)\n"
    "  2  bad input: the case file or the command line (the message names the key,\n"
    "     the value and what is allowed); nothing is written\n"
    "  3  model limit: the load would make the contact spots touch (a = l/2), where the\n"
    "     localization method does not apply; nothing is written\n"
    "  4  not converged: a solver stopped at its iteration limit; the outputs are\n"
    "     written and marked \"converged\": false\n"
    "  5  design: the targets are not met anywhere in the range (design.json gives\n"
    "     the closest point and how far it is off)\n"
    "\n"
    "The case file format, every key and the output columns: docs/input.md";

struct Arguments {
  std::string command;  ///< solve, sweep, compare or stress
  std::string case_file;
  std::string output;
  std::optional<int> rings;
  std::vector<std::string> sets;  ///< --set KEY=VALUE[,VALUE...], in order
  bool quiet = false;
  bool brief = false;      ///< a run of a family: no report of its own (the family's table instead)
  bool force = false;      ///< replace an output folder that holds files pericontact did not write
  std::string max_memory;  ///< --max-memory SIZE ("8G", "500M", bytes); empty = the default
};

/// Bytes from "12G", "500M", "1.5GB", "64k" or a plain number. Throws InputError.
double parse_size(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!unit.empty() && unit.back() == 'B') unit.pop_back();
  const double scale = unit.empty()  ? 1.0
                       : unit == "K" ? 1e3
                       : unit == "M" ? 1e6
                       : unit == "G" ? 1e9
                       : unit == "T" ? 1e12
                                     : -1.0;
  if (used == 0 || scale < 0.0 || !(value > 0.0) || !std::isfinite(value))
    throw pc::InputError("--max-memory", "\"" + text.substr(0, 40) + "\"",
                         "a size > 0: bytes, or with k, M, G, T (e.g. 8G, 500M)");
  return value * scale;
}

/// One case of a command: the family's run (its settings and sub-folder), its output folder.
struct Run {
  pc::CaseRun member;
  std::string dir;
  pc::OutputFolder* out = nullptr;  ///< where its files go (set by run_all)
  /// The command's headline results, for the family's table (set by the command).
  mutable std::vector<pc::Headline> results;
  const std::string& label() const { return member.label; }
  const std::string& prefix() const { return member.folder; }
};

/// Writes a run's files into the output; a single run's output is then swapped in at once (a
/// family's when every run is done).
void emit(const Run& run, const std::vector<pc::OutputFile>& files) {
  for (const pc::OutputFile& file : files)
    run.out->write(run.prefix().empty() ? file.name : run.prefix() + "/" + file.name, file);
  if (run.prefix().empty()) run.out->commit();
}

/// The run whose messages are being printed, named in its warnings (empty: a single case).
std::string current_run;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

/// "pericontact: warning" (or another kind), with the run of a family it comes from and what
/// else `detail` says: "pericontact: warning (run lattice.pitch=0.2, localization method)".
std::string tag(const std::string& kind, const std::string& detail = "") {
  std::string within = current_run.empty() ? "" : "run " + current_run;
  if (!detail.empty()) within += (within.empty() ? "" : ", ") + detail;
  return "pericontact: " + kind + (within.empty() ? "" : " (" + within + ")");
}

/// --output, or out/<case file name>/<command>: each command of a case has a folder of its own,
/// so solve, compare, stress and sweep of one case keep each other's files.
std::string output_folder(const Arguments& args) {
  if (!args.output.empty()) return args.output;
  return (fs::path("out") / fs::path(args.case_file).stem() / args.command).string();
}

/// --rings on the command line, over solver.rings.
void apply_rings(const Arguments& args, pc::Case& input) {
  if (!args.rings) return;
  input.solver.localization.rings = *args.rings;
  input.resolved["solver"]["rings"] = *args.rings;
  input.resolved["solver"]["rings_from_command_line"] = true;
}

/// A command that solves its [load] by one method (solve, stress): the load must be given
/// (`why` says what for) and solver.method must not be "both". Throws InputError.
void check_one_method_case(const pc::Case& input, const std::string& command,
                           const std::string& why) {
  if (!input.load)
    throw pc::InputError("load", "(missing)", "`pericontact " + command + "` needs " + why);
  if (input.solver.method == pc::Method::both) {
    throw pc::InputError("solver.method", "\"both\"",
                         "`" + command +
                             "` runs one method: \"localization\" or \"fft\"; to run both on "
                             "one case use `pericontact compare`");
  }
}

/// A load beyond the localization model: the library's message, the largest value of the load
/// key the model carries, and that nothing was written. Returns exit code 3.
int report_model_limit(const pc::Case& input, const pc::ModelLimitError& error) {
  const pc::ModelLimitError framed = pc::in_case_terms(error, input);
  std::fprintf(stderr, "%s: %s\n  nothing was written%s.\n", tag("model limit").c_str(),
               framed.what(), current_run.empty() ? "" : " for this run");
  return kExitModelLimit;
}

/// A solve that did not converge: a warning (with the key to raise where the iteration limit
/// stopped it), and exit code 4 for the command.
int converged_or_warn(const pc::Solution& solution) {
  for (const std::string& warning : solution.warnings)
    std::fprintf(stderr, "%s: %s\n",
                 tag("warning", pc::to_string(solution.method) + " method").c_str(),
                 warning.c_str());
  if (solution.converged()) return kExitOk;
  std::string hint = "; raise solver.max_iterations";
  if (solution.fft) {
    const pc::FftReport& report = solution.fft->field.report;
    hint = report.iterations >= report.max_iterations ? "; raise solver.fft_max_iterations" : "";
  }
  std::fprintf(stderr, "%s: not converged: %s%s\n", tag("warning").c_str(),
               solution.message.c_str(), hint.c_str());
  return kExitNotConverged;
}

constexpr int kProgressWidth = 78;

/// Progress on a terminal (stderr), one line rewritten in place: the elapsed time, `prefix` +
/// message; nothing for the first half second (quick solves stay silent), and nothing at all
/// with --quiet or when stderr is not a terminal.
pc::Progress progress_printer(const Arguments& args, const std::string& prefix) {
  if (args.quiet || isatty(fileno(stderr)) == 0) return {};
  const auto start = std::chrono::steady_clock::now();
  return [prefix, start](const std::string& message) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds < 0.5) return;
    char elapsed[32];
    std::snprintf(elapsed, sizeof elapsed, "[%6.1f s] ", seconds);
    std::fprintf(stderr, "\r%-*.*s", kProgressWidth, kProgressWidth,
                 (elapsed + prefix + message).c_str());
    std::fflush(stderr);
  };
}

void clear_progress(const Arguments& args) {
  if (!args.quiet && isatty(fileno(stderr)) != 0)
    std::fprintf(stderr, "\r%*s\r", kProgressWidth, "");
}

void check_solve(const pc::Case& input) {
  check_one_method_case(input, "solve",
                        "a [load] table with one of load_per_indenter, nominal_pressure, "
                        "contact_radius, P_prime, pbar_prime, approach");
}

int run_solve(const Arguments& args, const Run& run, const pc::Case& input) {
  const std::string& dir = run.dir;
  std::optional<pc::Solution> solution;
  try {
    solution =
        pc::solve(input.problem, input.load->spec, input.solver, progress_printer(args, "fft: "));
  } catch (const pc::ModelLimitError& error) {
    return report_model_limit(input, error);
  }
  clear_progress(args);
  const std::vector<pc::OutputFile> files = pc::solution_files(input, *solution);
  emit(run, files);
  run.results = pc::headline(*solution);
  const int code = converged_or_warn(*solution);
  if (!args.quiet && !args.brief) {
    if (solution->localization) print_localization(input, *solution);
    if (solution->multi_level) print_multi_level(input, *solution);
    if (solution->fft) print_fft(input, *solution);
    std::printf("wrote %s:", dir.c_str());
    for (std::size_t k = 0; k < files.size(); ++k)
      std::printf("%s %s", k > 0 ? "," : "", files[k].name.c_str());
    std::printf("\n");
  }
  return code;
}

void check_compare(const pc::Case& input) {
  if (!input.load) {
    throw pc::InputError("load", "(missing)",
                         "`pericontact compare` needs a [load] table with load_per_indenter, "
                         "nominal_pressure, P_prime or pbar_prime");
  }
}

int run_compare(const Arguments& args, const Run& run, const pc::Case& input) {
  const std::string& dir = run.dir;
  const pc::Comparison c =
      pc::compare(input.problem, input.load->spec, input.solver, progress_printer(args, "fft: "));
  clear_progress(args);
  emit(run, pc::comparison_files(input, c));
  run.results = pc::headline(c);
  int code = converged_or_warn(c.fft);
  if (c.localization && converged_or_warn(*c.localization) != kExitOk) code = kExitNotConverged;
  if (args.quiet || args.brief) return code;
  print_problem(input);
  std::printf("\n%-24s %14s %14s %12s %12s\n", "", "localization", "fft (exact)", "difference",
              "fft error");
  const std::pair<const char*, const pc::ComparedQuantity*> rows[] = {
      {"contact_radius", &c.contact_radius},
      {"contact_area_fraction", &c.contact_area_fraction},
      {"max_pressure", &c.max_pressure},
      {"load_per_indenter", &c.load_per_indenter}};
  for (const auto& [key, q] : rows) {
    const std::string err = std::isfinite(q->fft_discretisation_error)
                                ? "+-" + show(100 * q->fft_discretisation_error, "n/a", 2) + " %"
                                : "";
    std::printf("%-24s %14s %14s %12s %12s\n", key, show(q->localization).c_str(),
                show(q->fft).c_str(), percent(q->relative_difference).c_str(), err.c_str());
  }
  for (std::size_t m = 0; m < c.levels.size(); ++m) {
    const pc::LevelComparison& level = c.levels[m];
    const std::string n = "_" + std::to_string(m + 1);
    const std::pair<std::string, const pc::ComparedQuantity*> per_level[] = {
        {"contact_radius" + n, &level.contact_radius},
        {"load_per_indenter" + n, &level.load_per_indenter},
        {"max_pressure" + n, &level.max_pressure},
        {"entry_nominal_pressure" + n, &level.entry_nominal_pressure}};
    for (const auto& [key, q] : per_level)
      std::printf("%-24s %14s %14s %12s\n", key.c_str(), show(q->localization).c_str(),
                  show(q->fft).c_str(), percent(q->relative_difference).c_str());
  }
  if (c.localization) {
    std::printf(
        "pressure on the spot: relative L2 difference %s, largest difference %s of the peak\n",
        show(c.pressure_relative_l2_difference, "n/a", 3).c_str(),
        show(c.pressure_max_difference_over_fft_peak, "n/a", 3).c_str());
  }
  const pc::PeriodicGrid& g = c.fft.fft->field.grid;
  std::printf("\ntrust: %s - %s\n",
              c.recommendation ? pc::to_string(*c.recommendation).c_str() : "none",
              c.reason.c_str());
  std::printf("time: localization %s s, fft %s s (grid %d x %d)\n",
              show(c.localization_seconds, "n/a", 3).c_str(), show(c.fft_seconds, "n/a", 3).c_str(),
              g.nx, g.ny);
  std::printf("wrote %s: comparison.json, summary_fft.json, %sprofile_comparison.csv\n",
              dir.c_str(), c.localization ? "summary_localization.json, " : "");
  return code;
}

void check_sweep(const pc::Case& input) {
  if (!input.sweep) {
    throw pc::InputError("sweep", "(missing)",
                         "`pericontact sweep` needs a [sweep] table: quantity and either from, "
                         "to, points (spacing) or values");
  }
}

int run_sweep(const Arguments& args, const Run& run, const pc::Case& input) {
  const std::string& dir = run.dir;
  const pc::SweepSpec& spec = *input.sweep;
  const pc::Sweep sweep = pc::sweep(input.problem, spec.quantity, spec.values, input.solver,
                                    progress_printer(args, "sweep "));
  clear_progress(args);
  emit(run, pc::sweep_files(input, sweep));
  run.results = pc::headline(sweep);
  const std::string name = pc::to_string(spec.quantity);
  if (const int beyond = sweep.beyond_model(); beyond > 0) {
    const double largest = sweep.largest_value;
    std::fprintf(stderr,
                 "%s: %d of %zu points are beyond the localization model (the "
                 "spots would touch; the largest %s it carries is about %s): status "
                 "beyond_model, nan in curve.csv\n",
                 tag("warning").c_str(), beyond, sweep.points.size(), name.c_str(),
                 show(largest, "n/a", 3).c_str());
  }
  std::size_t warned = 0;
  const std::string* first = nullptr;
  for (const pc::SweepPoint& point : sweep.points)
    for (const std::optional<pc::Solution>* s : {&point.localization, &point.fft})
      if (*s && !(*s)->warnings.empty()) {
        ++warned;
        if (first == nullptr) first = &(*s)->warnings.front();
      }
  if (warned > 0)
    std::fprintf(stderr,
                 "%s: %zu solutions of the sweep lie outside their method's "
                 "validated range (listed in sweep.json's \"warnings\"); the first: %s\n",
                 tag("warning").c_str(), warned, first->c_str());
  int code = kExitOk;
  if (const int failed = sweep.not_converged(); failed > 0) {
    std::fprintf(stderr,
                 "%s: %d solves did not converge (status not_converged in "
                 "curve.csv); raise solver.max_iterations or solver.fft_max_iterations\n",
                 tag("warning").c_str(), failed);
    code = kExitNotConverged;
  }
  if (!args.quiet && !args.brief) print_sweep(input, sweep, dir);
  return code;
}

void check_stress(const pc::Case& input) {
  check_one_method_case(input, "stress", "a [load] table: the stresses are those under that load");
}

int run_stress(const Arguments& args, const Run& run, const pc::Case& input) {
  const std::string& dir = run.dir;
  std::optional<pc::StressReport> report;
  try {
    report = pc::stress_report(input.problem, input.load->spec, input.solver, input.stress,
                               progress_printer(args, "stress: "));
  } catch (const pc::ModelLimitError& error) {
    clear_progress(args);
    return report_model_limit(input, error);
  }
  clear_progress(args);
  const std::vector<pc::OutputFile> files = pc::stress_files(input, *report);
  emit(run, files);
  run.results = pc::headline(*report);
  const int code = converged_or_warn(report->solution);
  if (args.quiet || args.brief) return code;
  print_problem(input);
  const double pbar = report->nominal_pressure;
  std::printf("  stresses  %s method, nu = %s, mean in-plane stress \"%s\", depth 0 .. %s\n",
              pc::to_string(report->solution.method).c_str(), show(report->halfspace_nu).c_str(),
              pc::to_string(report->mean_stress).c_str(), show(report->max_depth).c_str());
  std::printf("nominal pressure      pbar = %s\n", show(pbar).c_str());
  const auto line = [&](const char* name, const pc::StressPoint& p) {
    std::printf("%-21s %s = %s pbar at x = %s, y = %s, z = %s\n", name, show(p.value).c_str(),
                show(p.value / pbar, "n/a", 4).c_str(), show(p.x, "n/a", 4).c_str(),
                show(p.y, "n/a", 4).c_str(), show(p.z, "n/a", 4).c_str());
  };
  if (const pc::Friction& f = input.stress.field.friction; f.active()) {
    const std::optional<double>& beta = input.problem.material.dundurs_beta;
    std::printf("  sliding   mu = %s along %s deg from x (Dundurs' beta = %s)\n",
                show(f.coefficient).c_str(), show(f.direction * 180.0 / std::numbers::pi).c_str(),
                beta ? show(*beta, "n/a", 3).c_str() : "unknown");
  }
  line("max tau_max", report->maxima.tau_max);
  line("max von Mises", report->maxima.von_mises);
  line("max tensile (surface)", report->maxima.tensile);
  if (report->interface) {
    line("interface sigma_zz max", report->interface->normal_max);
    line("interface sigma_zz min", report->interface->normal_min);
    line("interface shear max", report->interface->shear_max);
  }
  if (!report->maxima_bounded)
    std::printf(
        "  (the indenter, %s, has an unbounded pressure, and the stresses at the\n"
        "   surface are unbounded there: the maxima above are where the search stopped)\n",
        input.problem.indenter().describe().c_str());
  if (report->yield_onset) {
    const pc::YieldOnset& onset = *report->yield_onset;
    if (!onset.reached) {
      std::printf("yield onset           not found: %s\n", onset.note.c_str());
    } else {
      std::printf(
          "yield onset (%s)  pbar = %s at x = %s, y = %s, z = %s, %s (%d solves)\n",
          input.stress.criterion == pc::YieldCriterion::tresca ? "Tresca" : "von Mises",
          show(onset.nominal_pressure).c_str(), show(onset.where.x, "n/a", 4).c_str(),
          show(onset.where.y, "n/a", 4).c_str(), show(onset.where.z, "n/a", 4).c_str(),
          onset.where.z <= 1e-9 * report->max_depth ? "at the surface" : "below the surface",
          onset.solves);
    }
  }
  std::printf("wrote %s: summary.json, %zu profiles, %zu maps%s\n", dir.c_str(),
              report->profiles.size(), report->planes.size(), report->volume ? ", volume" : "");
  return code;
}

/// A run's status in the family's table, from its exit code.
std::string run_status(int code) {
  switch (code) {
    case kExitOk:
      return "ok";
    case kExitInput:
      return "input_error";
    case kExitModelLimit:
      return "beyond_model";
    case kExitNotConverged:
      return "not_converged";
    default:
      return "failed";
  }
}

/// Runs a command on every case of the command line: all are read and checked first, then run
/// in turn (a family of --set values into one sub-folder each, listed in DIR/runs.json). The
/// exit code is the worst of the runs'.
int run_all(const Arguments& args, void (*check)(const pc::Case&),
            int (*command)(const Arguments&, const Run&, const pc::Case&)) {
  if (!args.max_memory.empty()) pc::set_memory_limit(parse_size(args.max_memory));
  const std::string base_dir = pc::case_folder(args.case_file);
  pc::CaseFamily family = pc::case_family(pc::read_case_tables(args.case_file), args.sets, base_dir,
                                          args.case_file, check);
  const fs::path folder = output_folder(args);
  // The output folder is checked (and its staging folder made) before anything is solved.
  pc::OutputFolder out(folder.string(), args.force);
  std::vector<Run> runs;
  for (pc::CaseRun& member : family.runs) {
    const std::string dir = (member.folder.empty() ? folder : folder / member.folder).string();
    runs.push_back(Run{std::move(member), dir, &out, {}});
  }
  if (runs.size() == 1) {
    apply_rings(args, *family.single);
    return command(args, runs.front(), *family.single);
  }
  int worst = kExitOk;
  nlohmann::json index = {{"case", args.case_file}, {"runs", nlohmann::json::array()}};
  pc::FamilyTable table;
  Arguments brief = args;
  brief.brief = true;  // each run's report is its files; the family prints one table
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& run = runs[k];
    current_run = run.label();
    if (!args.quiet) {
      std::printf("run %zu of %zu: %s", k + 1, runs.size(), run.label().c_str());
      std::fflush(stdout);
    }
    // One run's failure is reported and recorded, its files discarded; the others go on.
    int code = kExitFailure;
    try {
      pc::Case input = pc::read_run(run.member, base_dir, args.case_file);
      apply_rings(args, input);
      code = command(brief, run, input);
    } catch (const pc::InputError& library_error) {
      std::fprintf(stderr, "%s: %s\n", tag("input error").c_str(),
                   pc::in_case_terms(library_error).what());
      code = kExitInput;
    } catch (const pc::ModelLimitError& error) {
      std::fprintf(stderr, "%s: %s\n", tag("model limit").c_str(), error.what());
      code = kExitModelLimit;
    } catch (const std::exception& error) {
      std::fprintf(stderr, "%s: %s\n", tag("error").c_str(), error.what());
    }
    current_run.clear();
    if (code == kExitInput || code == kExitFailure) {
      out.discard(run.prefix());
      run.results.clear();
    }
    const std::string status = run_status(code);
    if (!args.quiet) std::printf(": %s\n", status.c_str());
    worst = std::max(worst, code);
    table.add(run.member, status, code, run.results);
    index["runs"].push_back({{"folder", run.prefix()},
                             {"set", run.member.assignments},
                             {"exit_code", code},
                             {"status", status}});
  }
  index["table"] = "family.csv";
  out.write("family.csv", table.csv());
  out.write("runs.json", pc::json_text(index));
  out.commit();
  if (!args.quiet) print_family(table, folder.string());
  return worst;
}

/// The arguments of `design` and `design map`.
struct DesignArguments {
  Arguments common;
  std::vector<std::string> vary;     ///< design: one KEY; design map: two KEY=FROM:TO:N
  std::string within;                ///< design: FROM,TO
  std::vector<std::string> targets;  ///< RESULT<=VALUE, ...
  int samples = 33;
};

/// The case's tables with the --set settings applied (single values only: a design varies its
/// own key).
pc::CaseTables design_tables(const Arguments& args, const std::string& base_dir) {
  const pc::CaseFamily family =
      pc::case_family(pc::read_case_tables(args.case_file), args.sets, base_dir, args.case_file);
  if (family.runs.size() != 1)
    throw pc::InputError("--set", "\"" + family.runs.front().label + " ...\"",
                         "a design varies its own key (--vary): give --set single values");
  pc::CaseTables tables = family.runs.front().tables;
  if (args.rings) pc::set_case_key(tables, "solver.rings", pc::CaseTables(*args.rings));
  return tables;
}

std::vector<pc::DesignTarget> design_targets(const DesignArguments& d) {
  std::vector<pc::DesignTarget> targets;
  for (const std::string& t : d.targets) targets.push_back(pc::parse_design_target(t));
  return targets;
}

/// A value of the varied key and each target's result there, for the console.
std::string design_values(const pc::DesignPoint& p, const std::vector<pc::DesignTarget>& targets) {
  std::string out;
  for (std::size_t k = 0; k < targets.size(); ++k)
    out += (k > 0 ? ", " : "") + targets[k].result + " = " +
           (k < p.values.size() ? show(p.values[k], "n/a", 5) : std::string("n/a"));
  return out;
}

int run_design(const DesignArguments& d) {
  const Arguments& args = d.common;
  if (!args.max_memory.empty()) pc::set_memory_limit(parse_size(args.max_memory));
  if (d.vary.size() != 1)
    throw pc::InputError("--vary", std::to_string(d.vary.size()) + " keys",
                         "one key for `design` (two KEY=FROM:TO:N for `design map`)");
  const std::vector<std::string> ends = pc::split_case_values(d.within);
  double from = 0.0, to = 0.0;
  try {
    if (ends.size() != 2) throw std::invalid_argument("two values");
    std::size_t a = 0, b = 0;
    from = std::stod(ends[0], &a);
    to = std::stod(ends[1], &b);
    if (a != ends[0].size() || b != ends[1].size()) throw std::invalid_argument("numbers");
  } catch (const std::exception&) {
    throw pc::InputError("--in", "\"" + d.within.substr(0, 60) + "\"",
                         "FROM,TO: two numbers, e.g. --in 5,40");
  }
  const std::vector<pc::DesignTarget> targets = design_targets(d);
  if (targets.empty())
    throw pc::InputError("--target", "(none)",
                         "at least one target, e.g. --target 'max_pressure<=1.2e3'");
  const std::string base_dir = pc::case_folder(args.case_file);
  const pc::CaseTables tables = design_tables(args, base_dir);
  pc::OutputFolder out(output_folder(args), args.force);
  pc::DesignOptions options;
  options.samples = d.samples;
  const pc::CaseDesign design =
      pc::design_case(tables, base_dir, args.case_file, d.vary.front(), from, to, targets, options,
                      progress_printer(args, ""));
  clear_progress(args);
  out.write(pc::design_files(design));
  out.commit();
  const pc::DesignResult& r = design.result;
  const std::string& key = design.key;
  if (!args.quiet) {
    std::printf("design: %s in [%s, %s]; targets:", key.c_str(), show(r.from).c_str(),
                show(r.to).c_str());
    for (std::size_t k = 0; k < targets.size(); ++k)
      std::printf("%s %s", k > 0 ? "," : "", targets[k].text().c_str());
    std::printf("\n  searched by the %s method: %d solves in %s s",
                pc::to_string(design.methods.fast).c_str(), r.evaluations,
                show(r.fast_seconds, "n/a", 3).c_str());
    if (design.methods.check)
      std::printf("; %zu answer%s checked by the %s method in %s s", r.checks.size(),
                  r.checks.size() == 1 ? "" : "s", pc::to_string(*design.methods.check).c_str(),
                  show(r.check_seconds, "n/a", 3).c_str());
    std::printf("\n");
    for (const pc::DesignInterval& b : r.beyond_model)
      std::printf(
          "  beyond the %s model: %s in [%s, %s] (the spots would touch there; the FFT "
          "method, --set solver.method=fft, solves it)\n",
          pc::to_string(design.methods.fast).c_str(), key.c_str(), show(b.from, "n/a", 6).c_str(),
          show(b.to, "n/a", 6).c_str());
    const auto end_text = [&](pc::DesignBound kind, int target) {
      if (kind == pc::DesignBound::range) return std::string("the range's end");
      if (kind == pc::DesignBound::model_limit) return std::string("the model's limit");
      return targets[static_cast<std::size_t>(target)].text();
    };
    if (r.met && !r.roots.empty()) {
      std::printf("met at %s =", key.c_str());
      for (std::size_t k = 0; k < r.roots.size(); ++k)
        std::printf("%s %s", k > 0 ? "," : "", show(r.roots[k], "n/a", 8).c_str());
      std::printf("\n");
    } else if (r.met) {
      for (const pc::DesignInterval& f : r.feasible)
        std::printf("met for %s in [%s, %s] (from %s to %s)\n", key.c_str(),
                    show(f.from, "n/a", 8).c_str(), show(f.to, "n/a", 8).c_str(),
                    end_text(f.from_kind, f.from_target).c_str(),
                    end_text(f.to_kind, f.to_target).c_str());
    } else if (r.best) {
      std::printf("NOT met in the range; closest at %s = %s: %s (%s off)\n", key.c_str(),
                  show(r.best->x, "n/a", 8).c_str(), design_values(*r.best, targets).c_str(),
                  percent(r.best_violation).c_str());
    } else {
      std::printf("NOT met: %s\n", r.note.c_str());
    }
    for (const pc::DesignCheck& c : r.checks) {
      std::printf("  check at %s = %s (%s):", key.c_str(), show(c.x, "n/a", 8).c_str(),
                  c.why.c_str());
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const double fv = c.fast.ok() ? c.fast.values[k] : std::nan("");
        const double ev = c.exact.ok() ? c.exact.values[k] : std::nan("");
        std::printf("%s %s %s (%s), %s (%s), %s", k > 0 ? ";" : "", targets[k].result.c_str(),
                    show(fv, "n/a", 5).c_str(), pc::to_string(design.methods.fast).c_str(),
                    show(ev, c.exact.status.c_str(), 5).c_str(),
                    pc::to_string(*design.methods.check).c_str(), percent(c.difference[k]).c_str());
      }
      std::printf("\n");
    }
    std::printf("wrote %s: design.json, samples.csv\n", out.dir().c_str());
  }
  return r.met ? kExitOk : kExitTargetNotMet;
}

int run_design_map(const DesignArguments& d) {
  const Arguments& args = d.common;
  if (!args.max_memory.empty()) pc::set_memory_limit(parse_size(args.max_memory));
  if (d.vary.size() != 2)
    throw pc::InputError("--vary", std::to_string(d.vary.size()) + " keys",
                         "two axes KEY=FROM:TO:N for `design map`");
  const pc::DesignAxis first = pc::parse_design_axis(d.vary[0]);
  const pc::DesignAxis second = pc::parse_design_axis(d.vary[1]);
  const std::vector<pc::DesignTarget> targets = design_targets(d);
  const std::string base_dir = pc::case_folder(args.case_file);
  const pc::CaseTables tables = design_tables(args, base_dir);
  pc::OutputFolder out(output_folder(args), args.force);
  const pc::DesignMap map = pc::design_map(tables, base_dir, args.case_file, first, second, targets,
                                           progress_printer(args, ""));
  clear_progress(args);
  out.write(pc::design_map_files(map));
  out.commit();
  if (!args.quiet) {
    std::size_t ok = 0, feasible = 0;
    for (std::size_t k = 0; k < map.status.size(); ++k) {
      ok += map.status[k] == "ok" ? 1 : 0;
      feasible += map.feasible[k] ? 1 : 0;
    }
    std::printf(
        "design map: %s (%zu values) x %s (%zu values) by the %s method: %zu points "
        "in %s s, %zu solved",
        first.key.c_str(), first.values.size(), second.key.c_str(), second.values.size(),
        pc::to_string(map.method).c_str(), map.status.size(), show(map.seconds, "n/a", 3).c_str(),
        ok);
    if (!targets.empty()) std::printf(", %zu meet every target", feasible);
    std::printf(
        "\nwrote %s: map.csv, map.npy, map.json (python3 -m pericontact.plot %s draws "
        "it)\n",
        out.dir().c_str(), out.dir().c_str());
  }
  return kExitOk;
}

void add_common_options(CLI::App& command, Arguments& args) {
  // design map's folder is out/<case>/design_map
  const CLI::App* parent = command.get_parent();
  args.command = parent != nullptr && parent->get_name() == "design"
                     ? parent->get_name() + "_" + command.get_name()
                     : command.get_name();
  command.add_option("case", args.case_file, "The case file (TOML), see docs/input.md")
      ->required()
      ->type_name("CASE.toml");
  command
      .add_option("-o,--output", args.output,
                  "Folder for the results (created if needed; replaced whole by the run);\n"
                  "default out/<case file name>/" +
                      args.command)
      ->type_name("DIR");
  command
      .add_option("--rings", args.rings,
                  "Override solver.rings: neighbour shells treated exactly (0 ... 100)")
      ->check(CLI::Range(0, 100))
      ->type_name("N");
  command
      .add_option("--max-memory", args.max_memory,
                  "Memory a request may take (default: half the machine's), e.g. 8G, 500M;\n"
                  "larger requests are refused before they start (exit 2)")
      ->type_name("SIZE");
  command
      .add_option("--set", args.sets,
                  "Change a key of the case file, validated like the file's own (repeatable):\n"
                  "--set lattice.pitch=0.2 --set level[2].height=-0.01; values in TOML syntax\n"
                  "(bare words are strings). Comma-separated values run one case per value\n"
                  "(every combination for several such keys), each into DIR/KEY=VALUE/, and\n"
                  "print and write one table of them, DIR/family.csv")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command.add_flag("--force", args.force,
                   "Replace the output folder even where it holds files pericontact did not\n"
                   "write (a run always replaces its folder whole)");
  command.add_flag("-q,--quiet", args.quiet,
                   "No report and no progress; warnings and errors still go to stderr\n"
                   "(a successful run without warnings prints nothing)");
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
          "Files written in DIR (default out/<case file name>/solve):\n"
          "  summary.json          results, isolated reference (key \"isolated\"), relative\n"
          "                        differences, dimensionless groups, solver report and\n"
          "                        the resolved input\n"
          "  pressure.csv          pressure on a polar grid: r,theta,x,y,pressure\n"
          "  pressure_profile.csv  radial profiles toward a neighbour and toward the gap,\n"
          "                        with the isolated profile at the same load\n"
          "With solver.method = \"fft\" (and for a [surface] height map) instead:\n"
          "  spots.csv             one row per contact spot: area, radius, load, peak, ...\n"
          "  pressure.npy, gap.npy, displacement.npy, height.npy (the topography, which\n"
          "                        [surface].file reads back), fields.vti (ParaView)\n"
          "\n"
          "Several levels ([[level]] tables): the summary lists every level's contact (each\n"
          "level carrying the pressure on its own indenters' surfaces), the load at which it\n"
          "enters contact, Hertz at its own load and the independent-asperity model;\n"
          "pressure_profile_<m>.csv per level in contact.\n"
          "\n"
          "Examples: pericontact solve examples/seed_fig4.toml\n"
          "          pericontact solve examples/seed_fig6.toml   (three levels)\n\n") +
      kExitCodes);

  Arguments sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "Solve a series of loads from [sweep] and write the curve");
  add_common_options(*sweep, sweep_args);
  sweep->footer(
      std::string(
          "Solves every value of [sweep] (quantity = any [load] key, from/to/points/\n"
          "spacing or values), each point starting from the previous contact radius,\n"
          "and prints a short table; for example the seed's Fig. 5, the contact radius\n"
          "against pbar_prime compared with Hertz. Progress goes to stderr when it is a\n"
          "terminal.\n"
          "\n"
          "Files written in DIR (default out/<case file name>/sweep):\n"
          "  curve.csv   one row per sweep value: contact_radius, load_per_indenter,\n"
          "              nominal_pressure, max_pressure, ..., isolated_contact_radius, ...\n"
          "              (every column is listed in docs/input.md)\n"
          "              and status (ok, beyond_model, not_converged)\n"
          "  sweep.json  the resolved input and the column names\n"
          "Points beyond the localization model's limit (the spots would touch) keep\n"
          "their row with status beyond_model and nan values but for the swept\n"
          "quantity; the sweep goes on (method = \"both\" solves them by the FFT\n"
          "method) and a warning says how many there were.\n"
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
          "Files written in DIR (default out/<case file name>/compare):\n"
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
          "the principal shear stress tau_max = (s1 - s3)/2 and von Mises, for the\n"
          "half-space's Poisson ratio material.halfspace_nu. [stress] sets the profiles'\n"
          "depth (max_depth, points), maps at depths (planes = [...]), a volume (volume = true),\n"
          "more profiles (profile_points = [[x, y], ...]), the mean in-plane stress\n"
          "convention (mean_stress = \"seed\", \"uniaxial_strain\" or \"zero\") and, with\n"
          "yield_stress and criterion (\"von_mises\" or \"tresca\"), the nominal pressure at\n"
          "which yield starts (found by solving at increasing load). [friction] coefficient\n"
          "and direction add the sliding traction mu p (the surface's largest tensile stress,\n"
          "stress.tensile, sits at a sliding spot's trailing edge).\n"
          "\n"
          "Files written in DIR (default out/<case file name>/stress):\n"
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

  DesignArguments design_args;
  CLI::App* design = app.add_subcommand(
      "design", "Find the values of one key that meet targets on the results (and maps)");
  add_common_options(*design, design_args.common);
  design->get_option("case")->required(false);
  design->add_option("--vary", design_args.vary, "The key to vary: any numeric key --set takes")
      ->type_name("KEY")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  design->add_option("--in", design_args.within, "The range of the key: FROM,TO")
      ->type_name("FROM,TO");
  design
      ->add_option("--target", design_args.targets,
                   "A target on a result (repeatable, all must hold): RESULT<=VALUE,\n"
                   "RESULT>=VALUE or RESULT=VALUE, quoted for the shell: 'max_pressure<=1.2e3'")
      ->type_name("RESULT<=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  design
      ->add_option("--samples", design_args.samples,
                   "Values of the key sampled before the roots are refined (default 33)")
      ->check(CLI::Range(3, 10001))
      ->type_name("N");
  design->footer(
      std::string(
          "Samples the key over the range with the fast method (the localization method;\n"
          "solver.method = \"fft\" or a height map: the FFT method), refines every change of a\n"
          "target by Brent's method and every end of the model's range (spots that would\n"
          "touch) by bisection, and checks the answer with the exact FFT method, printing\n"
          "both values and their difference. Targets with `=` give the values of the key\n"
          "where they are met; inequalities the intervals where all of them hold.\n"
          "\n"
          "Results: contact_radius, contact_area_fraction, max_pressure, centre_pressure,\n"
          "mean_pressure, load_per_indenter, load_per_cell, nominal_pressure, a_over_l,\n"
          "P_prime, pbar_prime, approach, mean_gap, spots_per_cell, entry_nominal_pressure,\n"
          "tau_max, von_mises, tau_max_depth, von_mises_depth, yield_nominal_pressure (with\n"
          "stress.yield_stress), levels[m].contact_radius, .load_per_indenter, .max_pressure,\n"
          ".centre_pressure, .in_contact, .entry_nominal_pressure.\n"
          "\n"
          "Files written in DIR (default out/<case file name>/design):\n"
          "  design.json   the answer (roots or feasible intervals), the stretches beyond the\n"
          "                model, the checks, the closest point where not met, the samples\n"
          "  samples.csv   the key, each target's result and the status at every sample\n"
          "\n"
          "  pericontact design map CASE.toml --vary KEY=FROM:TO:N --vary KEY2=FROM:TO:N\n"
          "      [--target ...]   solves the grid (in parallel) and writes map.csv, map.npy,\n"
          "                       map.json into DIR (default out/<case file name>/design_map)\n"
          "\n"
          "Example: pericontact design examples/design_steel_texture.toml --vary lattice.pitch\n"
          "           --in 5,40 --target 'max_pressure<=1.2e3'\n"
          "           --target 'contact_area_fraction>=0.03'\n\n") +
      kExitCodes);
  DesignArguments map_args;
  CLI::App* design_map = design->add_subcommand(
      "map", "Solve a grid of two keys and map every result (and where the targets hold)");
  add_common_options(*design_map, map_args.common);
  design_map
      ->add_option("--vary", map_args.vary,
                   "An axis: KEY=FROM:TO:N (N values, ends included) or KEY=V1,V2,...; twice")
      ->type_name("KEY=FROM:TO:N")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  design_map
      ->add_option("--target", map_args.targets,
                   "A target whose region the map marks (repeatable): RESULT<=VALUE, ...")
      ->type_name("RESULT<=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  design_map->footer(
      std::string("Example: pericontact design map examples/design_steel_texture.toml\n"
                  "           --vary lattice.pitch=5:40:60 --vary "
                  "load.nominal_pressure=1:50:60\n"
                  "           --target 'max_pressure<=1.2e3'\n\n") +
      kExitCodes);

  // A mistyped command: say which one was meant.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string given = argv[1];
    const std::vector<std::string> commands = {"solve", "sweep", "compare", "stress", "design"};
    if (std::find(commands.begin(), commands.end(), given) == commands.end()) {
      std::fprintf(stderr,
                   "pericontact: unknown command '%s'; %scommands: %s (pericontact --help)\n",
                   given.substr(0, 40).c_str(), pc::did_you_mean(given, commands).c_str(),
                   pc::join(commands).c_str());
      return kExitInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInput;
  }

  try {
    if (design_map->parsed()) return run_design_map(map_args);
    if (design->parsed()) {
      if (design_args.common.case_file.empty())
        throw pc::InputError("case", "(missing)", "pericontact design CASE.toml --vary KEY ...");
      return run_design(design_args);
    }
    if (solve->parsed()) return run_all(solve_args, check_solve, run_solve);
    if (compare->parsed()) return run_all(compare_args, check_compare, run_compare);
    if (stress->parsed()) return run_all(stress_args, check_stress, run_stress);
    return run_all(sweep_args, check_sweep, run_sweep);
  } catch (const pc::InputError& library_error) {
    pc::InputError error = pc::in_case_terms(library_error);
    if (error.key() == "output") error = pc::InputError("--output", error.value(), error.allowed());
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

namespace {

/// SIGINT, SIGTERM and SIGHUP go to one thread of their own (blocked everywhere else, before
/// any other thread exists): it removes the output being staged, says so and ends the process
/// with 128 + the signal (130 for Ctrl-C, 143 for SIGTERM). Nothing half-written is left.
/// SIGPIPE (the console piped into a reader that stopped, `| head`) and SIGXFSZ (a file beyond
/// `ulimit -f`) are ignored: the console output stops, a file too large fails its write (and
/// its run) with the system's reason, and the output folder stays one unit either way.
void handle_signals() {
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
  std::thread([set] {
    int signal = 0;
    if (sigwait(&set, &signal) != 0) return;
    pc::abandon_output_folders();
    const char* name = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "SIGHUP";
    std::fprintf(stderr, "\npericontact: stopped by %s; no output was written\n", name);
    std::_Exit(128 + signal);
  }).detach();
}

}  // namespace

/// The runtime's settings that the libraries read when they load, before main: the process
/// starts itself again with them, once, where the user has not set them.
/// - OMP_WAIT_POLICY=PASSIVE: OpenMP threads that spin while they wait take the cores from
///   whatever else runs; with one core busy a 1024^2 solve on two threads took 0.93-1.12 s
///   spinning, 0.85 s sleeping, 0.49 s on the idle machine (where sleeping costs nothing).
/// - GLIBC_TUNABLES=glibc.malloc.hugetlb=1: large arrays in transparent huge pages. The first
///   touch of every fresh 4 KiB page is a fault; at 1024 x 1764 they took about a fifth of a
///   whole solve (1.08 s against 0.75-0.80 s with huge pages). Older C libraries ignore it.
void tune_runtime(char** argv) {
  // once only, and never in a secure-execution process (the loader may drop the variables)
  if (std::getenv("PERICONTACT_REEXEC") != nullptr || ::getauxval(AT_SECURE) != 0) return;
  if (::setenv("PERICONTACT_REEXEC", "1", 1) != 0) return;
  bool changed = false;
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    ::setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    changed = true;
  }
  if (std::getenv("GLIBC_TUNABLES") == nullptr) {
    ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
    changed = true;
  }
  if (changed) ::execv("/proc/self/exe", argv);  // returns only on failure: go on as we are
}

int main(int argc, char** argv) {
  tune_runtime(argv);
  handle_signals();
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pericontact: error: %s\n", error.what());
  } catch (...) {
    std::fprintf(stderr, "pericontact: unknown error\n");
  }
  return kExitFailure;
}
