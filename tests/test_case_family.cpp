/// Families of cases from --set settings: every run is the case its label says, so that a
/// family cannot compute one case under several names, and nothing runs before every key and
/// the size of the family are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/io/case_family.hpp"
#include "pericontact/io/family_table.hpp"
#include "pericontact/study/solve.hpp"

namespace {

namespace pc = pericontact;

const char* const kCase =
    "[material]\ncontact_modulus = 1.0\n"
    "[lattice]\nkind = \"hexagonal\"\npitch = 0.5\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
    "[[level]]\nheight = 0.0\n[[level]]\nheight = -0.014\n[[level]]\nheight = -0.037\n"
    "[load]\nP_prime = 0.059\n";

pc::CaseFamily family(const std::vector<std::string>& sets) {
  return pc::case_family(pc::parse_case_tables(kCase), sets, ".", "<test>");
}

/// The InputError's message, or "" where none was thrown.
std::string refusal(const std::vector<std::string>& sets) {
  try {
    family(sets);
  } catch (const pc::InputError& error) {
    return error.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CaseFamily, EachRunIsTheCaseItsLabelNames) {
  const pc::CaseFamily f = family({"level[02].height=-0.01,-0.02", "lattice.pitch=0.5,0.6"});
  ASSERT_EQ(f.runs.size(), 4u);
  EXPECT_FALSE(f.single.has_value());
  // One spelling for the key; the runs' cases hold the labelled values.
  EXPECT_EQ(f.runs[1].label, "level[2].height=-0.01 lattice.pitch=0.6");
  EXPECT_EQ(f.runs[1].folder, "level[2].height=-0.01/lattice.pitch=0.6");
  for (const pc::CaseRun& run : f.runs) {
    const pc::Case input = pc::read_run(run, ".", "<test>");
    const double height = input.problem.basis[1].height;
    const double pitch = input.problem.lattice.nearest_distance();
    EXPECT_EQ(run.label, "level[2].height=" + std::string(height == -0.01 ? "-0.01" : "-0.02") +
                             " lattice.pitch=" + std::string(pitch == 0.5 ? "0.5" : "0.6"));
  }
}

TEST(CaseFamily, ASettingThatWouldUndoAListIsRefused) {
  // The same key in another spelling, another quantity of [load], the table of a listed key,
  // the old name of the half-space's Poisson ratio: each would make every run the same case.
  const std::vector<std::vector<std::string>> lies = {
      {"level[2].height=-0.01,-0.02", "level[02].height=-0.03"},
      {"load.P_prime=0.01,0.02", "load.pbar_prime=0.05"},
      {"load.pbar_prime=0.05", "load.P_prime=0.01,0.02"},
      {"load.P_prime=0.01,0.02", "load={P_prime = 0.03}"},
      {"material.halfspace_nu=0.2,0.3", "material.halfspace_poisson=0.25"},
      {"lattice.pitch=0.5,0.6", "lattice.pitch=0.7"}};
  for (const auto& sets : lies) {
    const std::string message = refusal(sets);
    EXPECT_FALSE(message.empty()) << sets[0] << " " << sets[1];
    EXPECT_TRUE(has(message, "list")) << message;
  }
  // Settings of different keys, and single values given twice (the later wins), are fine.
  EXPECT_EQ(refusal({"load.P_prime=0.01", "load.pbar_prime=0.05"}), "");
  EXPECT_EQ(refusal({"level[2].height=-0.01,-0.02", "level[3].height=-0.03"}), "");
}

TEST(CaseFamily, AValueListedTwiceIsRefused) {
  // 0.5 and 5e-1 name different folders but the same case.
  const std::string message = refusal({"lattice.pitch=0.5,5e-1"});
  EXPECT_TRUE(has(message, "lattice.pitch")) << message;
  EXPECT_TRUE(has(message, "twice")) << message;
}

TEST(CaseFamily, EveryKeyIsCheckedBeforeTheRunsAreCounted) {
  // 64 unknown keys of two values each: 2^64 combinations, which overflowed to 0 runs and
  // checked nothing. The first unknown key is named.
  std::vector<std::string> sets;
  for (int k = 1; k <= 64; ++k) sets.push_back("solver.no_such_key" + std::to_string(k) + "=1,2");
  const std::string message = refusal(sets);
  EXPECT_TRUE(has(message, "solver.no_such_key1 = ")) << message;
}

TEST(CaseFamily, TheCountOfRunsIsCappedWithoutOverflow) {
  // Ten values of one key, 10000 of six others: 1e25 runs, far more than 2^64.
  std::vector<std::string> sets;
  for (const char* key :
       {"solver.rings", "solver.radial_nodes", "solver.angular_nodes", "solver.max_iterations",
        "stress.points", "solver.fft_max_iterations", "stress.volume_depths"}) {
    std::string values;
    for (int v = 1; v <= 10000; ++v) values += (v > 1 ? "," : "") + std::to_string(v + 10);
    sets.push_back(std::string(key) + "=" + values);
  }
  sets[0] = "solver.rings=1,2,3,4,5,6,7,8,9,10";  // within its range
  const std::string message = refusal(sets);
  EXPECT_TRUE(has(message, "--set = 1e+25 combinations")) << message;
  EXPECT_TRUE(has(message, "at most 10000 runs")) << message;
}

TEST(CaseFamily, OneCaseIsReadOnce) {
  const pc::CaseFamily f = family({"lattice.pitch=0.6"});
  ASSERT_EQ(f.runs.size(), 1u);
  ASSERT_TRUE(f.single.has_value());
  EXPECT_EQ(f.single->problem.lattice.nearest_distance(), 0.6);
  EXPECT_EQ(f.runs[0].folder, "");
  EXPECT_EQ(f.single->resolved["set"][0], "lattice.pitch=0.6");
}

}  // namespace

namespace {

/// The cells of one CSV line (RFC 4180 quotes).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
      cells.back() += '"';
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

TEST(FamilyTable, EachRowIsItsRunsSolutionAndTheVariedKeysAreColumns) {
  // Two keys varied: the table names both, and each row's results are the run's own
  // solution, with the per-level columns of three levels, whose loads make the cell's load.
  const pc::CaseFamily f = family({"lattice.pitch=1,0.8", "solver.rings=1,2"});
  pc::FamilyTable table;
  for (const pc::CaseRun& run : f.runs) {
    const pc::Case input = pc::read_run(run, ".", "<test>");
    const pc::Solution s = pc::solve(input.problem, input.load->spec, input.solver);
    table.add(run, "ok", 0, pc::headline(s));
  }
  ASSERT_EQ(table.keys(), (std::vector<std::string>{"lattice.pitch", "solver.rings"}));
  std::istringstream lines(table.csv());
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = csv_cells(line);
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    ADD_FAILURE() << name << " not in " << line;
    return std::size_t{0};
  };
  int rows = 0;
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const double pitch = std::stod(cells[column("lattice.pitch")]);
    EXPECT_EQ(cells[column("status")], "ok");
    // Each level's radius and load: the load per cell is the three levels' loads.
    double cell_load = 0.0;
    for (int m = 1; m <= 3; ++m)
      cell_load += std::stod(cells[column("load_per_indenter_" + std::to_string(m))]);
    // P' = pi P_cell / (2 E* R^2) = 0.059 (E* = R = 1)
    EXPECT_NEAR(std::numbers::pi * cell_load / 2.0, 0.059, 1e-9) << line;
    // The nominal pressure: the cell's load over the cell's area (the levels are sites of
    // the basis of one cell of the hexagonal lattice of pitch l, area sqrt(3)/2 l^2).
    const double cell_area = std::sqrt(3.0) / 2.0 * pitch * pitch;
    EXPECT_NEAR(std::stod(cells[column("nominal_pressure")]), cell_load / cell_area,
                1e-9 * cell_load / cell_area)
        << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST(FamilyTable, AFailedRunKeepsItsRowWithNoResultsAndTextIsQuoted) {
  pc::CaseRun run{{}, "", {}, "a"};
  run.varied = {{"title", "\"x, y\""}, {"lattice.pitch", "0.5"}};
  pc::FamilyTable table;
  table.add(run, "ok", 0, {{"contact_radius", 0.25}, {"max_pressure", 1.5}});
  run.varied[1].second = "0.1";
  table.add(run, "beyond_model", 3, {});
  pc::CaseRun other{{}, "", {}, "b"};
  other.varied = {{"lattice.pitch", "1"}};
  EXPECT_THROW(table.add(other, "ok", 0, {}), std::invalid_argument);  // another family's
  std::istringstream lines(table.csv());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "title,lattice.pitch,status,exit_code,folder,contact_radius,max_pressure");
  std::getline(lines, line);
  EXPECT_EQ(line.substr(0, 7), "\"x, y\",");  // the TOML quotes gone, the CSV's around it
  EXPECT_EQ(csv_cells(line)[0], "x, y");
  EXPECT_EQ(csv_cells(line)[5], "0.25");
  std::getline(lines, line);
  EXPECT_EQ(line.substr(line.find("beyond_model")), "beyond_model,3,a,nan,nan");
}
