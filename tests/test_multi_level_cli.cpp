/// The command line on several levels: the bundled examples run, and what they write holds the
/// levels (summary.json's "levels", per-level profiles and curve.csv columns, the comparison
/// and stress profiles of every level) with numbers that satisfy equilibrium and agree with
/// the library's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

using namespace cli_fixture;
using Json = nlohmann::json;

namespace {

class LevelsCli : public CliTest {};

/// The header of a CSV file, split at commas.
std::vector<std::string> csv_header(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream line(text.substr(0, text.find('\n')));
  for (std::string name; std::getline(line, name, ',');) names.push_back(name);
  return names;
}

}  // namespace

TEST_F(LevelsCli, SolveTheSeedsFigure6) {
  const Outcome r = run("solve " + example("seed_fig6.toml") + " --output out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("periodic array of 3 levels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("enters at pbar"), std::string::npos);
  const Json j = Json::parse(read_text(folder() / "out/summary.json"));
  ASSERT_EQ(j["levels"].size(), 3u);
  double total = 0.0;
  for (const Json& level : j["levels"]) {
    EXPECT_TRUE(level["in_contact"].get<bool>());
    total += level["load_per_indenter"].get<double>();
    for (const char* key : {"height", "contact_radius", "max_pressure", "centre_pressure",
                            "entry_nominal_pressure", "isolated", "independent"})
      EXPECT_TRUE(level.contains(key)) << key;
    EXPECT_EQ(level["isolated"]["name"], "Hertz");
  }
  // equilibrium: the levels' loads make up the load per cell, P_cell = 2 P' / pi
  EXPECT_NEAR(total, 2.0 * 0.059 / M_PI, 1e-9);
  EXPECT_NEAR(j["load_per_cell"].get<double>(), 2.0 * 0.059 / M_PI, 1e-9);
  EXPECT_EQ(j["levels"][0]["entry_nominal_pressure"].get<double>(), 0.0);
  EXPECT_GT(j["levels"][2]["entry_nominal_pressure"].get<double>(),
            j["levels"][1]["entry_nominal_pressure"].get<double>());
  EXPECT_NEAR(j["dimensionless"]["P_prime"].get<double>(), 0.059, 1e-12);
  for (int m = 1; m <= 3; ++m) {
    const std::string profile =
        read_text(folder() / ("out/pressure_profile_" + std::to_string(m) + ".csv"));
    EXPECT_EQ(csv_header(profile),
              (std::vector<std::string>{"r", "r_over_a", "pressure_neighbour", "pressure_gap",
                                        "pressure_peak", "pressure_isolated"}));
    // The profile through the level's peak reaches the level's max_pressure (a profile toward
    // its neighbour need not: fig6.png drew level 2 below its reported peak), and the summary
    // says which directions the columns run along.
    double highest = 0.0;
    std::istringstream rows(profile);
    std::string line;
    std::getline(rows, line);
    while (std::getline(rows, line)) {
      std::istringstream cells(line);
      std::string cell;
      for (int c = 0; c < 5 && std::getline(cells, cell, ','); ++c)
        if (c == 4) highest = std::max(highest, std::stod(cell));
    }
    const Json& level = j["levels"][static_cast<std::size_t>(m - 1)];
    // the peak lies off the sampled radii by at most a step of 1 % of the radius
    EXPECT_NEAR(highest, level["max_pressure"].get<double>(),
                2e-3 * level["max_pressure"].get<double>());
    ASSERT_TRUE(level.contains("profile_directions"));
    EXPECT_NE(level["profile_directions"]["neighbour_level"].get<int>(), m);
  }
}

TEST_F(LevelsCli, SweepTheCheckerboard) {
  const Outcome r = run("sweep " + example("checkerboard_square.toml") + " --output out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("level 2 enters contact at nominal_pressure"), std::string::npos) << r.out;
  const std::string curve = read_text(folder() / "out/curve.csv");
  const std::vector<std::string> header = csv_header(curve);
  for (const char* column : {"contact_radius_1", "load_per_indenter_2", "in_contact_2",
                             "independent_contact_radius_2", "load_per_cell"})
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  const Json j = Json::parse(read_text(folder() / "out/sweep.json"));
  ASSERT_EQ(j["entry_loads"].size(), 2u);
  EXPECT_GT(j["entry_loads"][1]["entry_nominal_pressure"].get<double>(), 0.0);
}

TEST_F(LevelsCli, CompareAndStressOnLevels) {
  const Outcome c = run("compare " + example("seed_fig6.toml") + " --output cmp");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const Json j = Json::parse(read_text(folder() / "cmp/comparison.json"));
  ASSERT_EQ(j["levels"].size(), 3u);
  for (const Json& level : j["levels"]) {
    // measured: radii within 0.9 %, entry loads within 2.7 % (docs/validation.md)
    EXPECT_LT(std::abs(level["contact_radius"]["relative_difference"].get<double>()), 0.02);
    if (level["level"] != 1)
      EXPECT_LT(std::abs(level["entry_nominal_pressure"]["relative_difference"].get<double>()),
                0.05);
  }
  write("stress.toml", read_text(example("seed_fig6.toml")) + "\n[stress]\nmax_depth = 0.6\n");
  const Outcome s = run("stress stress.toml --output st");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  for (const char* file :
       {"profile_spot_centre.csv", "profile_gap_centre.csv", "profile_spot_centre_1.csv",
        "profile_spot_centre_2.csv", "profile_spot_centre_3.csv"})
    EXPECT_TRUE(std::filesystem::exists(folder() / "st" / file)) << file;
}

TEST_F(LevelsCli, EveryLevelHasItsOwnWarnings) {
  // examples/seed_fig6.toml: a level below the highest has a centre pressure that spreads
  // beyond the 5 % validated (level 2's largest peak error against the exact solution, +4.3 %,
  // comes with it: docs/validation.md); only the highest level's was checked before. Every
  // level's spread is in its entry, and exactly the levels above 5 % are warned of, by name.
  const Outcome r = run("solve " + example("seed_fig6.toml") + " --output out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(read_text(folder() / "out/summary.json"));
  bool lower_warned = false;
  for (const Json& level : j["levels"]) {
    ASSERT_TRUE(level.contains("centre_pressure_spread"));
    const double spread = level["centre_pressure_spread"].get<double>();
    const std::string tag = "level " + std::to_string(level["level"].get<int>()) + ": ";
    bool warned = false;
    for (const Json& w : j["warnings"])
      if (w.get<std::string>().rfind(tag, 0) == 0 &&
          w.get<std::string>().find("centre differs") != std::string::npos)
        warned = true;
    EXPECT_EQ(warned, spread > 0.05) << tag << spread;
    if (level["level"].get<int>() > 1) lower_warned |= warned;
  }
  EXPECT_TRUE(lower_warned) << j["warnings"].dump(1);
}

TEST_F(LevelsCli, ASweepOfLevelsReportsEachLevelNotTheirMean) {
  // The mean radius over the levels in contact saws down where a level enters (0.187 to 0.149
  // when level 3 enters): it is named as a mean, the one-level columns that mean nothing with
  // several levels are gone, and each level has its isolated reference.
  write("fig6.toml", read_text(example("seed_fig6.toml")) +
                         "\n[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.002\nto = 0.06\n"
                         "points = 30\n");
  const Outcome r = run("sweep fig6.toml --output out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> header = csv_header(read_text(folder() / "out/curve.csv"));
  const auto has = [&](const std::string& c) {
    return std::find(header.begin(), header.end(), c) != header.end();
  };
  EXPECT_TRUE(has("mean_contact_radius"));
  EXPECT_FALSE(has("contact_radius"));
  for (const char* gone : {"isolated_contact_radius", "relative_difference_contact_area",
                           "a_over_l", "hertz_contact_radius"})
    EXPECT_FALSE(has(gone)) << gone;
  for (int m = 1; m <= 3; ++m)
    for (const char* base : {"contact_radius_", "load_per_indenter_", "isolated_contact_radius_",
                             "isolated_max_pressure_", "centre_pressure_"})
      EXPECT_TRUE(has(base + std::to_string(m))) << base << m;
}

TEST_F(LevelsCli, TheFftMethodGivesALevelOutOfContactItsApexGap) {
  // examples/seed_fig6.toml at P' = 0.02 (pbar = 0.0147, below level 3's entry at 0.0236):
  // level 3 does not touch. It carries nothing, and the gap between its apex and the deformed
  // surface is below its depth of 0.037; the two methods compute that gap independently (the
  // FFT method from its gap field at the apex).
  for (const char* method : {"fft", "localization"}) {
    const Outcome r = run("solve " + example("seed_fig6.toml") + " --output out_" + method +
                          " -q --set solver.method=" + method + " --set load.P_prime=0.02");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const Json fft = Json::parse(read_text(folder() / "out_fft/summary.json"));
  const Json local = Json::parse(read_text(folder() / "out_localization/summary.json"));
  const Json& a = fft["levels"][2];
  const Json& b = local["levels"][2];
  ASSERT_FALSE(a["in_contact"].get<bool>());
  ASSERT_FALSE(b["in_contact"].get<bool>());
  EXPECT_EQ(a["load_per_indenter"].get<double>(), 0.0);
  EXPECT_EQ(b["load_per_indenter"].get<double>(), 0.0);
  EXPECT_EQ(a["max_pressure"].get<double>(), 0.0);
  EXPECT_EQ(b["max_pressure"].get<double>(), 0.0);
  const double gap = a["gap"].get<double>();
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.037);  // below the level's depth: the surface has come toward it
  // measured: 0.007696 and 0.007690; the methods agree to about 1 % on the radii
  EXPECT_NEAR(gap, b["gap"].get<double>(), 0.01 * gap);
}
