/// What the command line reports for a rough or measured height map, and the stress profiles'
/// maxima: a map has no indenters, so it is described as rough-contact users read it (the
/// approach, the mean gap, the spots and their sizes), its error estimate is a warning where it
/// is large, and a reported maximum of a profile is the maximum, not the best sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

using namespace cli_fixture;
using Json = nlohmann::json;

namespace {

const char* const kRough =
    "[material]\ncontact_modulus = 1.0\n"
    "[surface]\nsize = [1.0, 1.0]\n"
    "generate = {hurst = 0.8, rms_slope = 0.1, grid = [128, 128], seed = 1}\n"
    "[load]\nnominal_pressure = 0.005\n";

/// The rows of a CSV file as numbers, the header apart.
std::vector<std::vector<double>> csv_rows(const std::string& text,
                                          std::vector<std::string>& header) {
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  header.clear();
  std::istringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      row.push_back(end != cell.c_str() ? value : NAN);  // "ok" of the status column: NaN
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_F(CliTest, AMapSolveWritesItsSpotsAndWarnsOfItsEstimate) {
  write("rough.toml", kRough);
  const Outcome r = run("solve rough.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the console speaks of spots and separation, not of a/l and an isolated indenter
  EXPECT_NE(r.out.find("mean gap"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("spot radii"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("a/l"), std::string::npos) << r.out;
  const Json j = Json::parse(read_text(folder() / "out/summary.json"));
  // The map's estimate compares it with its 2 x 2 block means: several per cent, said so.
  const double area = j["discretisation_error"]["contact_area_fraction"].get<double>();
  ASSERT_GT(area, 1e-3);
  bool warned = false;
  for (const Json& w : j["warnings"])
    warned |= w.get<std::string>().find("2 x 2 block means") != std::string::npos;
  EXPECT_TRUE(warned) << j["warnings"].dump(1);
  // spots.csv: one row per spot; the areas add up to the contact area, the loads to the load
  std::vector<std::string> header;
  const auto rows = csv_rows(read_text(folder() / "out/spots.csv"), header);
  ASSERT_EQ(rows.size(), j["spots_per_cell"].get<std::size_t>());
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  double areas = 0.0, loads = 0.0;
  for (const auto& row : rows) {
    areas += row[column("area")];
    loads += row[column("load")];
  }
  EXPECT_NEAR(areas, j["contact_area_fraction"].get<double>(), 1e-9);  // a cell of area 1
  EXPECT_NEAR(loads, 0.005, 1e-9);
  EXPECT_GT(j["mean_gap"].get<double>(), 0.0);
}

TEST_F(CliTest, AMapSweepIsTheLoadAreaCurveWithSpotsAndSeparation) {
  write("rough.toml", std::string(kRough) +
                          "[sweep]\nquantity = \"nominal_pressure\"\nvalues = [0.002, 0.005, "
                          "0.01]\n");
  const Outcome r = run("sweep rough.toml -o out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> header;
  const auto rows = csv_rows(read_text(folder() / "out/curve.csv"), header);
  const auto has = [&](const std::string& c) {
    return std::find(header.begin(), header.end(), c) != header.end();
  };
  for (const char* column : {"nominal_pressure", "contact_area_fraction", "approach", "mean_gap",
                             "spots_per_cell", "mean_spot_radius"})
    EXPECT_TRUE(has(column)) << column;
  for (const char* gone : {"a_over_l", "isolated_contact_radius", "load_per_indenter"})
    EXPECT_FALSE(has(gone)) << gone;
  // more load: more area, a larger approach, a smaller separation
  const auto at = [&](std::size_t row, const std::string& name) {
    return rows[row][static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                              header.begin())];
  };
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_GT(at(k, "contact_area_fraction"), at(k - 1, "contact_area_fraction"));
    EXPECT_GT(at(k, "approach"), at(k - 1, "approach"));
    EXPECT_LT(at(k, "mean_gap"), at(k - 1, "mean_gap"));
  }
}

TEST_F(CliTest, AMapsStressProfilesPassThroughItsLargestPressureAndTauMax) {
  // On a map there is no spot centre: the profiles go through the largest pressure and the
  // largest tau_max; the second's maximum is the cell's (the profile was sampled at 0.0075
  // steps and found 0.0255 at z = 0 where the maximum is 0.062 at z = 0.001).
  write("rough.toml", kRough);
  const Outcome r = run("stress rough.toml -o out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json s = Json::parse(read_text(folder() / "out/summary.json"))["stress"];
  std::vector<std::string> names;
  for (const Json& p : s["profiles"]) names.push_back(p["file"].get<std::string>());
  EXPECT_NE(std::find(names.begin(), names.end(), "profile_peak_pressure.csv"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "profile_tau_max_peak.csv"), names.end());
  for (const Json& p : s["profiles"]) {
    if (p["file"] != "profile_tau_max_peak.csv") continue;
    // the profile's refined maximum is the cell's, found by the search in x, y and z
    EXPECT_NEAR(p["tau_max"]["max"].get<double>(), s["tau_max"]["max"].get<double>(),
                1e-9 * s["tau_max"]["max"].get<double>());
    EXPECT_NEAR(p["tau_max"]["z"].get<double>(), s["tau_max"]["z"].get<double>(), 1e-6);
  }
  // Every profile's maximum is at least its largest sample.
  for (const Json& p : s["profiles"]) {
    std::vector<std::string> header;
    const auto rows = csv_rows(read_text(folder() / "out" / p["file"].get<std::string>()), header);
    const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), "tau_max") -
                                            header.begin());
    double best = 0.0;
    for (const auto& row : rows) best = std::max(best, row[c]);
    EXPECT_GE(p["tau_max"]["max"].get<double>(), best);
    EXPECT_LT(p["tau_max"]["max"].get<double>(), best * 1.05);  // a refinement, not a jump
  }
  // The default depth follows the spots: five radii of the largest, not 1.5 cells.
  EXPECT_LT(s["max_depth"].get<double>(), 1.0);
}
