/// The command line's contract: exit codes (0 ok, 2 bad input, 3 model limit), no output
/// folder on bad input, the keys of summary.json and the columns of curve.csv. The physics
/// behind the numbers is tested in the other suites.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/version.hpp"

namespace {

using namespace cli_fixture;
namespace fs = std::filesystem;

const char* const kSphereCase =
    "[material]\ncontact_modulus = 1.0\n"
    "[lattice]\nkind = \"hexagonal\"\npitch = 0.5\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n";

TEST_F(CliTest, VersionPrintsTheLibraryVersion) {
  const Outcome r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find(pericontact::version), std::string::npos) << r.out;
}

TEST_F(CliTest, BadInputExitsTwoNamesTheKeyAndWritesNothing) {
  write("bad.toml", std::string(kSphereCase) + "[load]\nload_per_indenter = -0.5\n");
  const Outcome r = run("solve bad.toml --output results");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("load.load_per_indenter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-0.5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "results"));
  EXPECT_FALSE(fs::exists(folder() / "out"));
}

TEST_F(CliTest, UnknownKeyExitsTwoWithASuggestion) {
  write("typo.toml",
        "[material]\ncontact_modulus = 1.0\n"
        "[lattice]\nkind = \"hexagonal\"\npich = 0.5\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n");
  const Outcome r = run("sweep typo.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lattice.pich"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pitch"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "out"));
}

TEST_F(CliTest, SolveWithoutLoadExitsTwo) {
  write("noload.toml", kSphereCase);
  const Outcome r = run("solve noload.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("load"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "out"));
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").exit_code, 2);                               // no subcommand
  EXPECT_EQ(run("solve").exit_code, 2);                          // no case file
  EXPECT_EQ(run("solve x.toml --no-such-option").exit_code, 2);  // unknown option
  EXPECT_EQ(run("solve " + example("seed_fig4.toml") + " --rings -1").exit_code, 2);
  EXPECT_EQ(run("solve missing.toml").exit_code, 2);  // unreadable case
}

TEST_F(CliTest, HelpTeachesFilesExitCodesAndDocs) {
  for (const std::string command : {"solve", "sweep"}) {
    const Outcome r = run(command + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("docs/input.md"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(command == "solve" ? "summary.json" : "curve.csv"), std::string::npos);
  }
}

TEST_F(CliTest, SolveWritesTheSummaryContract) {
  const Outcome r = run("solve '" + example("seed_fig4.toml") + "' --output results");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("contact radius"), std::string::npos) << r.out;
  const nlohmann::json summary =
      nlohmann::json::parse(read_text(folder() / "results/summary.json"));
  for (const char* key : {"contact_radius", "load_per_indenter", "nominal_pressure", "max_pressure",
                          "centre_pressure", "mean_pressure", "max_pressure_location",
                          "contact_area_fraction", "hertz", "isolated_reference_name",
                          "relative_difference", "solver", "input", "dimensionless", "version"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  for (const char* key : {"name", "contact_radius", "max_pressure", "mean_pressure", "approach"}) {
    EXPECT_TRUE(summary["hertz"].contains(key)) << "hertz." << key;
  }
  for (const char* key : {"contact_radius", "contact_area", "max_pressure"}) {
    EXPECT_TRUE(summary["relative_difference"].contains(key)) << "relative_difference." << key;
  }
  for (const char* key :
       {"method", "rings", "radial_nodes", "angular_nodes", "unknowns", "symmetry_order",
        "neighbours", "outer_radius", "iterations", "solve_seconds"}) {
    EXPECT_TRUE(summary["solver"].contains(key)) << "solver." << key;
  }
  for (const char* key :
       {"a_over_R", "a_over_l", "l_over_R", "P_prime", "pbar_prime", "p_max_prime"}) {
    EXPECT_TRUE(summary["dimensionless"].contains(key)) << "dimensionless." << key;
  }
  EXPECT_GT(summary["contact_radius"].get<double>(), 0.0);
  EXPECT_EQ(summary["hertz"]["name"], "Hertz");
  EXPECT_EQ(summary["version"], pericontact::version);
  EXPECT_EQ(summary["input"]["lattice"]["kind"], "hexagonal");
  const std::string grid = read_text(folder() / "results/pressure.csv");
  EXPECT_EQ(grid.substr(0, grid.find('\n')), "r,theta,x,y,pressure");
  const std::string profile = read_text(folder() / "results/pressure_profile.csv");
  EXPECT_EQ(profile.substr(0, profile.find('\n')),
            "r,r_over_a,pressure_neighbour,pressure_gap,pressure_isolated");
}

TEST_F(CliTest, SolveWritesWhatTheLibraryComputes) {
  // The command line is a thin front end: its summary holds the library's numbers for the case
  // (JSON numbers keep 17 significant digits, so they must agree to round-off).
  const Outcome r = run("solve '" + example("seed_fig4.toml") + "' --output results --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_text(folder() / "results/summary.json"));
  const pericontact::Case input = pericontact::read_case_file(example("seed_fig4.toml"));
  const auto s = pericontact::LocalizationSolver(input.problem, input.solver.localization)
                     .solve(input.load->spec);
  EXPECT_NEAR(summary["contact_radius"].get<double>(), s.contact_radius, 1e-15);
  EXPECT_NEAR(summary["load_per_indenter"].get<double>(), s.load_per_indenter, 1e-15);
  EXPECT_NEAR(summary["max_pressure"].get<double>(), s.max_pressure, 1e-15);
  EXPECT_NEAR(summary["hertz"]["contact_radius"].get<double>(), s.isolated.contact_radius, 1e-15);
}

TEST_F(CliTest, SolveDefaultsToOutSlashStemSlashCommandAndQuietPrintsNothing) {
  const Outcome r = run("solve '" + example("hertz_isolated.toml") + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(fs::exists(folder() / "out/hertz_isolated/solve/summary.json"));
  EXPECT_TRUE(fs::exists(folder() / "out/hertz_isolated/solve/pressure.csv"));
  EXPECT_TRUE(fs::exists(folder() / "out/hertz_isolated/solve/pressure_profile.csv"));
}

TEST_F(CliTest, UnboundedPressureIsNullInJson) {
  // Sneddon's cone pressure has a logarithmic peak at the centre.
  const Outcome r = run("solve '" + example("cone_square.toml") + "' --quiet --output cone");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(folder() / "cone/summary.json"));
  EXPECT_TRUE(summary["max_pressure"].is_null());
  EXPECT_FALSE(summary["dimensionless"].contains("P_prime"));  // sphere-only group
  EXPECT_GT(summary["contact_radius"].get<double>(), 0.0);
}

TEST_F(CliTest, SweepWritesOneRowPerValue) {
  write("sweep.toml", std::string(kSphereCase) +
                          "[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.01\nto = 0.1\n"
                          "points = 7\n");
  const Outcome r = run("sweep sweep.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string curve = read_text(folder() / "out/sweep/sweep/curve.csv");
  std::istringstream lines(curve);
  std::string header;
  std::getline(lines, header);
  for (const char* column : {"contact_radius", "load_per_indenter", "nominal_pressure",
                             "hertz_contact_radius", "pbar_prime", "a_over_l"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  }
  EXPECT_EQ(header.substr(0, header.find(',')), "contact_radius");
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << line;
  }
  EXPECT_EQ(rows, 7);
}

TEST_F(CliTest, SweepBeyondTouchingKeepsTheSolvedPointsAndMarksTheRest) {
  // A load per indenter of 0.1 would need a contact radius far beyond l/2 = 0.25: that row keeps
  // its load, nan elsewhere and the status beyond_model; the points below are solved, and the
  // command succeeds with a warning that counts the points beyond the model.
  write("touching.toml", std::string(kSphereCase) +
                             "[sweep]\nquantity = \"load_per_indenter\"\n"
                             "values = [0.001, 0.002, 0.1]\n");
  const Outcome r = run("sweep touching.toml --output results");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 of 3 points are beyond the localization model"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  std::istringstream lines(read_text(folder() / "results/curve.csv"));
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  for (std::istringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  ASSERT_EQ(header.back(), "status");
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    for (std::istringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    ASSERT_EQ(cells.size(), header.size());
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(rows[k][at("status")], "ok");
    const double a = std::stod(rows[k][at("contact_radius")]);
    EXPECT_GT(a, 0.0);
    EXPECT_LT(a, 0.25);  // below touching, l/2
  }
  EXPECT_DOUBLE_EQ(std::stod(rows[0][at("load_per_indenter")]), 0.001);  // the load asked for
  EXPECT_EQ(rows[2][at("status")], "beyond_model");
  EXPECT_EQ(rows[2][at("load_per_indenter")], "0.1");  // the swept quantity is always filled
  EXPECT_EQ(rows[2][at("contact_radius")], "nan");
  EXPECT_EQ(rows[2][at("nominal_pressure")], "nan");
}

TEST_F(CliTest, SolveBeyondTouchingExitsThree) {
  write("heavy.toml", std::string(kSphereCase) + "[load]\nP_prime = 0.2\n");
  const Outcome r = run("solve heavy.toml");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "out"));
}

}  // namespace
