/// The FFT method through the command line: the summary carries the localization method's keys
/// plus the solver report and the spots; the field files hold the load the case prescribes (read
/// back with NumPy and VTK's own reader); `compare` reports the two methods consistently;
/// sweeps with method = "both" add the exact columns; height maps in CSV form; bad input stops
/// with exit code 2 and writes nothing.
#include <gtest/gtest.h>
#include <sched.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace cli_fixture;
namespace fs = std::filesystem;
using Json = nlohmann::json;

/// Hexagonal array of spheres, l = 0.5 R, P' = 0.0044 (a/l about 0.3): quick on a 32-pixel grid.
const char* const kHexagonalCase =
    "[material]\ncontact_modulus = 1.0\n"
    "[lattice]\nkind = \"hexagonal\"\npitch = 0.5\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
    "[load]\nP_prime = 0.0044\n";

Json read_json(const fs::path& path) { return Json::parse(read_text(path)); }

/// Output of a Python snippet run by the interpreter that has numpy and vtk.
std::string python(const std::string& code) {
  const std::string command = std::string(PERICONTACT_PYTHON) + " -c '" + code + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  return out;
}

/// The lines of a CSV text split at commas; the first is the header.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::string> csv_header(const std::string& text) { return csv_rows(text).front(); }

TEST_F(CliTest, FftSummaryHasTheLocalizationKeysAndTheSolverReport) {
  write("loc.toml", kHexagonalCase);
  write("fft.toml", std::string(kHexagonalCase) + "[solver]\nmethod = \"fft\"\n");
  ASSERT_EQ(run("solve loc.toml -o loc -q").exit_code, 0);
  const Outcome fft = run("solve fft.toml -o fft");
  ASSERT_EQ(fft.exit_code, 0) << fft.err;
  const Json loc_summary = read_json(folder() / "loc" / "summary.json");
  const Json summary = read_json(folder() / "fft" / "summary.json");
  for (const auto& [key, value] : loc_summary.items()) {
    EXPECT_TRUE(summary.contains(key)) << "summary.json of the fft method lacks " << key;
  }
  for (const char* key : {"iterations", "residual", "solve_seconds", "grid"}) {
    EXPECT_TRUE(summary["solver"].contains(key)) << key;
  }
  EXPECT_EQ(summary["solver"]["method"], "fft");
  EXPECT_TRUE(summary["solver"]["converged"].get<bool>());
  ASSERT_EQ(summary["spots"].size(), 2u);  // two indenters in the l x l sqrt(3) cell
  for (const Json& spot : summary["spots"]) {
    for (const char* key :
         {"area", "equivalent_radius", "load", "max_pressure", "centroid", "roundness"}) {
      EXPECT_TRUE(spot.contains(key)) << key;
    }
    // each spot carries the load of one indenter (measured: 6e-9, the solver's tolerance on an
    // odd ny, where the two spots' pixels differ; 1e-6 leaves margin)
    EXPECT_NEAR(spot["load"].get<double>(), summary["load_per_indenter"].get<double>(),
                1e-6 * summary["load_per_indenter"].get<double>());
  }
  // The two methods agree on this case (a/l = 0.3) within the bar of 0.5 %.
  EXPECT_NEAR(summary["contact_radius"].get<double>(), loc_summary["contact_radius"].get<double>(),
              0.005 * loc_summary["contact_radius"].get<double>());
  EXPECT_NE(fft.out.find("FFT method"), std::string::npos);
}

TEST_F(CliTest, FieldFilesHoldThePrescribedLoadInNumpyAndVtk) {
  write("fft.toml", std::string(kHexagonalCase) + "[solver]\nmethod = \"fft\"\n");
  ASSERT_EQ(run("solve fft.toml -o out -q").exit_code, 0);
  const Json summary = read_json(folder() / "out" / "summary.json");
  const int nx = summary["solver"]["grid"][0], ny = summary["solver"]["grid"][1];
  const double lx = summary["cell"]["lx"], ly = summary["cell"]["ly"];
  const double load = 2.0 * summary["load_per_indenter"].get<double>();  // two per cell
  const std::string dir = (folder() / "out").string();
  // Equilibrium: the pressure integrated over the cell is the load of its two indenters.
  const std::string npy = python("import numpy; p = numpy.load(\"" + dir +
                                 "/pressure.npy\"); print(p.shape[0], p.shape[1], repr(p.sum()))");
  int rows = 0, cols = 0;
  double sum = 0.0;
  ASSERT_EQ(std::sscanf(npy.c_str(), "%d %d %lf", &rows, &cols, &sum), 3) << npy;
  EXPECT_EQ(rows, nx);
  EXPECT_EQ(cols, ny);
  // (the solver holds the load to 1e-13; measured 2e-15 after the round trip through .npy)
  EXPECT_NEAR(sum * (lx / nx) * (ly / ny), load, 1e-9 * load);
  // The same field through VTK's XML reader, on the grid of the summary.
  const std::string vtk = python(
      "from vtkmodules.vtkIOXML import vtkXMLImageDataReader\n"
      "from vtkmodules.util.numpy_support import vtk_to_numpy\n"
      "r = vtkXMLImageDataReader(); r.SetFileName(\"" +
      dir +
      "/fields.vti\"); r.Update(); d = r.GetOutput()\n"
      "p = vtk_to_numpy(d.GetPointData().GetArray(\"pressure\"))\n"
      "g = vtk_to_numpy(d.GetPointData().GetArray(\"gap\"))\n"
      "print(*d.GetDimensions(), repr(p.sum()), repr((p * g).max()), repr(g.min()))");
  int dims[3] = {0, 0, 0};
  double vtk_sum = 0.0, complementarity = 1.0, gap_min = -1.0;
  ASSERT_EQ(std::sscanf(vtk.c_str(), "%d %d %d %lf %lf %lf", &dims[0], &dims[1], &dims[2], &vtk_sum,
                        &complementarity, &gap_min),
            6)
      << vtk;
  EXPECT_EQ(dims[0], nx);
  EXPECT_EQ(dims[1], ny);
  EXPECT_EQ(dims[2], 1);
  EXPECT_NEAR(vtk_sum, sum, 1e-12 * sum);  // the same doubles, summed in another order
  EXPECT_EQ(complementarity, 0.0);         // p g = 0 pixel by pixel
  EXPECT_GE(gap_min, 0.0);
}

TEST_F(CliTest, CompareReportsBothMethodsAndTheirDifference) {
  write("case.toml", kHexagonalCase);
  const Outcome outcome = run("compare case.toml -o cmp");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const Json c = read_json(folder() / "cmp" / "comparison.json");
  for (const char* key : {"contact_radius", "contact_area_fraction", "max_pressure"}) {
    const Json& q = c[key];
    ASSERT_TRUE(q["localization"].is_number() && q["fft"].is_number()) << key;
    const double l = q["localization"], f = q["fft"];
    EXPECT_NEAR(q["relative_difference"].get<double>(), (l - f) / f, 1e-12) << key;
  }
  EXPECT_LT(std::abs(c["contact_radius"]["relative_difference"].get<double>()), 0.005);
  // The localization value is the one `solve` gives for the same case.
  ASSERT_EQ(run("solve case.toml -o loc -q").exit_code, 0);
  EXPECT_DOUBLE_EQ(c["contact_radius"]["localization"].get<double>(),
                   read_json(folder() / "loc" / "summary.json")["contact_radius"].get<double>());
  EXPECT_TRUE(c["recommendation"]["method"] == "localization" ||
              c["recommendation"]["method"] == "fft");
  EXPECT_TRUE(fs::exists(folder() / "cmp" / "profile_comparison.csv"));
}

TEST_F(CliTest, SweepWithBothMethodsAddsExactColumnsAndGoesBeyondTouching) {
  // l' = 0.2, P' up to 0.006: the last point is beyond the localization method (a = l/2).
  write("sweep.toml",
        "[material]\ncontact_modulus = 1.0\n"
        "[lattice]\nkind = \"hexagonal\"\npitch = 0.2\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
        "[solver]\nmethod = \"both\"\npoints_per_radius = 16\n"
        "[sweep]\nquantity = \"P_prime\"\nvalues = [0.001, 0.006]\n");
  const Outcome outcome = run("sweep sweep.toml -o sw -q");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const std::string text = read_text(folder() / "sw" / "curve.csv");
  const std::vector<std::string> header = csv_header(text);
  const auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  ASSERT_LT(static_cast<std::size_t>(column("fft_contact_radius")), header.size());
  std::vector<std::vector<std::string>> rows = csv_rows(text);
  rows.erase(rows.begin());  // the header
  ASSERT_EQ(rows.size(), 2u);
  // First point: both methods, agreeing; second: only the exact solution.
  const double a_loc = std::stod(rows[0][column("contact_radius")]);
  const double a_fft = std::stod(rows[0][column("fft_contact_radius")]);
  EXPECT_NEAR(a_loc, a_fft, 0.005 * a_fft);
  EXPECT_EQ(rows[1][column("contact_radius")], "nan");
  // The exact columns carry a dense contact (measured 0.987 at P' = 0.006; touching circles
  // would cover 0.907): 0.85 only checks they are the dense solution, not a placeholder.
  EXPECT_GT(std::stod(rows[1][column("fft_contact_area_fraction")]), 0.85);
}

TEST_F(CliTest, HeightMapFromCsvAboveFullContactGivesTheBisinusoidPressure) {
  // h = Delta cos(2 pi x / lambda) cos(2 pi y / lambda) on one wavelength, 32 x 32 samples.
  const int n = 32;
  const double lambda = 1.0, delta = 0.01;
  std::string csv = "# bisinusoid\n";
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      char value[40];
      std::snprintf(value, sizeof value, "%s%.17g", j ? "," : "",
                    delta * std::cos(2 * std::numbers::pi * x / lambda) *
                        std::cos(2 * std::numbers::pi * y / lambda));
      csv += value;
    }
    csv += "\n";
  }
  write("map.csv", csv);
  const double p_star = std::sqrt(2.0) * std::numbers::pi * delta / lambda;  // E* = 1
  write("map.toml",
        "[material]\ncontact_modulus = 1.0\n"
        "[surface]\nfile = \"map.csv\"\nsize = [1.0, 1.0]\n"
        "[load]\nnominal_pressure = " +
            std::to_string(1.05 * p_star) + "\n");
  const double pbar = std::stod(std::to_string(1.05 * p_star));  // as written in the file
  const Outcome outcome = run("solve map.toml -o map -q");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const Json summary = read_json(folder() / "map" / "summary.json");
  EXPECT_DOUBLE_EQ(summary["pixel_area_fraction"].get<double>(), 1.0);
  // full contact: p = pbar + p* cos cos, the largest value pbar + p* (up to the sampling of the
  // peak, which the pixel centres miss by cos^2(pi/32))
  const double peak = pbar + p_star * std::pow(std::cos(std::numbers::pi / n), 2);
  // measured 2e-12 (complete contact is linear, the spectral kernel exact for one mode); the
  // tolerance only has to catch a wrong surface reading or sign, the exactness itself is
  // asserted to 1e-9 in test_fft_solver's Bisinusoid
  EXPECT_NEAR(summary["max_pressure"].get<double>(), peak, 1e-5 * peak);
  EXPECT_TRUE(summary["load_per_indenter"].is_null());
  EXPECT_EQ(summary["hertz"]["name"], "none");
}

TEST_F(CliTest, LoadsAndMethodsThatDoNotFitStopWithExitTwoAndWriteNothing) {
  const std::string hex =
      "[material]\ncontact_modulus = 1.0\n"
      "[lattice]\nkind = \"hexagonal\"\npitch = 0.5\n"
      "[indenter]\nshape = \"sphere\"\nradius = 1.0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"solve", hex + "[load]\nP_prime = 0.004\n[solver]\nmethod = \"both\"\n"},
      {"solve", hex + "[load]\ncontact_radius = 0.1\n[solver]\nmethod = \"fft\"\n"},
      {"solve", hex + "[load]\napproach = 0.001\n"},
      {"solve", hex + "[load]\nP_prime = 0.004\n[solver]\nmethod = \"fft\"\ngrid = [1, 8]\n"},
      {"solve", hex + "[load]\nP_prime = 0.004\n[solver]\nkernel = \"love\"\n"},
      {"solve", hex + "[surface]\nfile = \"m.csv\"\nsize = [1, 1]\n[load]\nnominal_pressure = 1\n"},
      {"compare", hex + "[load]\ncontact_radius = 0.1\n"},
  };
  int k = 0;
  for (const auto& [command, text] : cases) {
    const std::string name = "bad" + std::to_string(k++) + ".toml";
    write(name, text);
    const Outcome outcome = run(command + " " + name + " -o out");
    EXPECT_EQ(outcome.exit_code, 2) << text << outcome.err;
    EXPECT_NE(outcome.err.find("input error"), std::string::npos) << outcome.err;
    EXPECT_FALSE(fs::exists(folder() / "out")) << text;
  }
}

}  // namespace

namespace {

TEST_F(CliTest, FlatPunchConeAndDegenerateSurfacesSolveAndSayWhatIsUnbounded) {
  const std::string square =
      "[material]\ncontact_modulus = 1.0\n"
      "[lattice]\nkind = \"square\"\npitch = 1.0\n";
  // Flat punch of radius 0.1: the contact is the punch face, its edge pressure unbounded.
  write("flat.toml", square +
                         "[indenter]\nshape = \"flat\"\nradius = 0.1\n"
                         "[load]\nnominal_pressure = 0.02\n[solver]\nmethod = \"fft\"\n");
  ASSERT_EQ(run("solve flat.toml -o flat -q").exit_code, 0);
  const Json flat = read_json(folder() / "flat" / "summary.json");
  EXPECT_TRUE(flat["solver"]["converged"].get<bool>());
  // measured 34 iterations; a residual scaled by the face's zero height range once took 1244
  EXPECT_LT(flat["solver"]["iterations"].get<int>(), 200);
  const double dx = flat["solver"]["pixel_size"][0];
  // the punch, to a pixel: the pixel count of a disc (measured 0.055 dx)
  EXPECT_NEAR(flat["contact_radius"].get<double>(), 0.1, dx);
  EXPECT_TRUE(flat["max_pressure"].is_null());
  EXPECT_TRUE(flat["spots"][0]["subpixel_radius"].is_null());  // no sqrt edge to fit
  // Cone: logarithmic peak at the tip, reported unbounded like the localization method does.
  write("cone.toml", square +
                         "[indenter]\nshape = \"cone\"\nslope = 0.1\n"
                         "[load]\nnominal_pressure = 0.005\n[solver]\nmethod = \"fft\"\n");
  ASSERT_EQ(run("solve cone.toml -o cone -q").exit_code, 0);
  const Json cone = read_json(folder() / "cone" / "summary.json");
  EXPECT_TRUE(cone["max_pressure"].is_null());
  EXPECT_TRUE(cone["discretisation_error"]["max_pressure"].is_null());
  // A flat height map: complete contact at once, uniform pressure.
  write("flat.csv", "0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n");
  write("map.toml",
        "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"flat.csv\"\n"
        "size = [1, 1]\n[load]\nnominal_pressure = 0.1\n");
  const Outcome map = run("solve map.toml -o map -q");
  ASSERT_EQ(map.exit_code, 0) << map.err;
  EXPECT_EQ(map.err.find("warning"), std::string::npos) << map.err;
  const Json uniform = read_json(folder() / "map" / "summary.json");
  EXPECT_TRUE(uniform["solver"]["converged"].get<bool>());
  EXPECT_DOUBLE_EQ(uniform["max_pressure"].get<double>(), 0.1);
  // An approach below the first touch: no contact, which is the exact solution.
  write("csv.csv", "0 1\n1 0\n");
  write("away.toml",
        "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"csv.csv\"\n"
        "size = [1, 1]\n[load]\napproach = -0.5\n");
  const Outcome away = run("solve away.toml -o away -q");
  ASSERT_EQ(away.exit_code, 0) << away.err;
  const Json none = read_json(folder() / "away" / "summary.json");
  EXPECT_TRUE(none["solver"]["converged"].get<bool>());
  EXPECT_EQ(none["nominal_pressure"].get<double>(), 0.0);
  EXPECT_EQ(none["spots"].size(), 0u);
}

}  // namespace

namespace {

TEST_F(CliTest, ApproachControlFindsContactTheCoarseGridMissesAndRefusesTheImpossible) {
  // Square lattice, R = 1: the apex lies on a pixel corner, so the half-resolution grid's lowest
  // height is four times the fine grid's and an approach between the two touches only the
  // fine grid. The coarse start must not hide that contact.
  const std::string square =
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
      "[indenter]\nshape = \"sphere\"\nradius = 1.0\n";
  write("with.toml", square +
                         "[load]\napproach = 1e-4\n[solver]\nmethod = \"fft\"\n"
                         "grid = [64, 64]\n");
  write("without.toml", square +
                            "[load]\napproach = 1e-4\n[solver]\nmethod = \"fft\"\n"
                            "grid = [64, 64]\nerror_estimate = false\n");
  ASSERT_EQ(run("solve with.toml -o with -q").exit_code, 0);
  ASSERT_EQ(run("solve without.toml -o without -q").exit_code, 0);
  const Json with = read_json(folder() / "with" / "summary.json");
  const Json without = read_json(folder() / "without" / "summary.json");
  ASSERT_GT(without["nominal_pressure"].get<double>(), 0.0);
  // Both converge to the same solution (measured: equal to the last digit); 1e-6 is far above
  // what the tolerance 1e-8 on the residual allows and far below a missed contact (100 %).
  EXPECT_NEAR(with["nominal_pressure"].get<double>(), without["nominal_pressure"].get<double>(),
              1e-6 * without["nominal_pressure"].get<double>());
  EXPECT_EQ(with["spots"].size(), 1u);
  // The mean gap is mean(h) - delta (w has zero mean): at or beyond mean(h) = 1/12 there is no
  // solution, and the case is refused.
  write("deep.toml", square +
                         "[load]\napproach = 0.09\n[solver]\nmethod = \"fft\"\n"
                         "grid = [32, 32]\n");
  const Outcome deep = run("solve deep.toml -o deep");
  EXPECT_EQ(deep.exit_code, 2) << deep.err;
  EXPECT_NE(deep.err.find("load.approach"), std::string::npos) << deep.err;
  EXPECT_FALSE(fs::exists(folder() / "deep"));
}

TEST_F(CliTest, SmallGridsMalformedMapsAndHeightMapSweeps) {
  const std::string square =
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
      "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 0.05\n";
  // A grid too small to halve: solved, with the error estimate's keys null.
  write("thin.toml", square + "[solver]\nmethod = \"fft\"\ngrid = [2, 16]\n");
  const Outcome thin = run("solve thin.toml -o thin -q");
  ASSERT_EQ(thin.exit_code, 0) << thin.err;
  const Json summary = read_json(folder() / "thin" / "summary.json");
  EXPECT_TRUE(summary["discretisation_error"]["contact_radius"].is_null());
  EXPECT_TRUE(summary["discretisation_error"].contains("coarse_grid"));
  // A file that claims to be .npy but is not: bad input (exit 2), not a crash.
  write("bad.npy", std::string("\x93NUMPY\x01\x00\x10\x00{'descr': '<f8',}\n", 26));
  write("bad.toml",
        "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"bad.npy\"\n"
        "size = [1, 1]\n[load]\nnominal_pressure = 0.1\n");
  const Outcome bad = run("solve bad.toml -o bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("surface.file"), std::string::npos) << bad.err;
  // A sweep over a height map: the columns that need indenters are nan.
  write("map.csv", "0 1 2 1\n1 2 3 2\n2 3 4 3\n1 2 3 2\n");
  write("sweep.toml",
        "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"map.csv\"\n"
        "size = [1, 1]\n[sweep]\nquantity = \"nominal_pressure\"\n"
        "values = [0.5, 0.9]\n");
  const Outcome sweep = run("sweep sweep.toml -o sweep -q");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const std::string curve = read_text(folder() / "sweep" / "curve.csv");
  const std::vector<std::string> header = csv_header(curve);
  const std::vector<std::string> cells = csv_rows(curve).at(1);
  ASSERT_EQ(cells.size(), header.size());
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "a_over_l" || header[k] == "a_over_R" || header[k] == "load_per_indenter") {
      EXPECT_EQ(cells[k], "nan") << header[k];
    }
    if (header[k] == "iterations") {
      EXPECT_GT(std::stod(cells[k]), 0.0);
    }
  }
}

}  // namespace

namespace {

TEST_F(CliTest, TheGridIsRefinedUntilTheEstimatesMeetTheTarget) {
  // The seed's rounded hexagons (Fig. 4, curve 3) from 32 points per radius: each estimate is
  // the difference from the grid before, every grid doubles the last.
  write("dense.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.2\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nP_prime = 0.0044\n"
        "[solver]\nmethod = \"fft\"\n[output]\nfields = [\"pressure\"]\nformats = [\"npy\"]\n");
  const Outcome r = run("solve dense.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = read_json(folder() / "out" / "summary.json");
  const Json& grids = summary["solver"]["grids"];
  ASSERT_GE(grids.size(), 3u) << grids.dump();
  for (std::size_t k = 2; k < grids.size(); ++k) {
    EXPECT_EQ(grids[k][0].get<int>(), 2 * grids[k - 1][0].get<int>());
    EXPECT_EQ(grids[k][1].get<int>(), 2 * grids[k - 1][1].get<int>());
  }
  const Json& error = summary["discretisation_error"];
  EXPECT_TRUE(error["target_met"].get<bool>());
  for (const char* key : {"contact_radius", "contact_area_fraction", "max_pressure"})
    EXPECT_LE(error[key].get<double>(), 1e-3) << key;
  EXPECT_EQ(error["coarse_grid"], grids[grids.size() - 2]);
  // The area fraction agrees with the converged value of docs/validation.md (0.91866, from
  // 1280 x 2240) to the target.
  EXPECT_NEAR(summary["contact_area_fraction"].get<double>(), 0.91866, 1e-3 * 0.91866);
  // [output]: only the pressure, only as .npy.
  EXPECT_TRUE(fs::exists(folder() / "out" / "pressure.npy"));
  EXPECT_FALSE(fs::exists(folder() / "out" / "gap.npy"));
  EXPECT_FALSE(fs::exists(folder() / "out" / "fields.vti"));
  EXPECT_NE(r.out.find("grids solved:"), std::string::npos) << r.out;
  // Without a target: the first grid and its half only.
  const Outcome once = run("solve dense.toml -o once --set solver.target_error=0 -q");
  ASSERT_EQ(once.exit_code, 0) << once.err;
  EXPECT_EQ(read_json(folder() / "once" / "summary.json")["solver"]["grids"].size(), 2u);
}

TEST_F(CliTest, OutputAndTargetKeysAreChecked) {
  write("c.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 0.05\n"
        "[solver]\nmethod = \"fft\"\n");
  const struct {
    const char* set;
    const char* key;
  } bad[] = {{"output.fields=[\\\"presure\\\"]", "output.fields"},
             {"output.formats=[\\\"npy\\\",\\\"npy\\\"]", "output.formats"},
             {"output.colour=1", "output.colour"},
             {"solver.target_error=0.9", "solver.target_error"},
             {"solver.target_error=1e-9", "solver.target_error"}};
  for (const auto& b : bad) {
    const Outcome r = run(std::string("solve c.toml -o out --set \"") + b.set + "\"");
    EXPECT_EQ(r.exit_code, 2) << b.set << ": " << r.err;
    EXPECT_NE(r.err.find(b.key), std::string::npos) << b.set << ": " << r.err;
    EXPECT_FALSE(fs::exists(folder() / "out")) << b.set;
  }
}

TEST_F(CliTest, AGridSideWithALargePrimeFactorIsWarnedAbout) {
  write("prime.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 0.05\n"
        "[solver]\nmethod = \"fft\"\ngrid = [96, 97]\n");
  const Outcome r = run("solve prime.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 97 is prime; 96 = 2^5 3 is not named. The nearest sizes of small primes: 96 and 98.
  EXPECT_NE(r.err.find("side 97 has the prime factor 97"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("96 and 98"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("side 96"), std::string::npos) << r.err;
  const Json summary = read_json(folder() / "out" / "summary.json");
  EXPECT_NE(summary["warnings"].dump().find("prime factor 97"), std::string::npos);
}

TEST_F(CliTest, FftwWisdomIsKeptInTheCacheFolderAndABadFileIsIgnored) {
  // 512 x 512 pixels: measured plans, remembered in $XDG_CACHE_HOME/pericontact/fftw-wisdom.
  write("grid.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 0.05\n"
        "[solver]\nmethod = \"fft\"\ngrid = [512, 512]\n[output]\nfields = []\n");
  const fs::path cache = folder() / "cache";
  const fs::path wisdom = cache / "pericontact" / "fftw-wisdom";
  fs::create_directories(wisdom.parent_path());
  write("cache/pericontact/fftw-wisdom", "not wisdom at all\n");
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  const Outcome first = run("solve grid.toml -o first -q");
  const Outcome second = run("solve grid.toml -o second -q");
  ::setenv("PERICONTACT_FFTW_WISDOM", "off", 1);
  ::setenv("XDG_CACHE_HOME", (folder() / "unused").c_str(), 1);
  const Outcome off = run("solve grid.toml -o off -q");
  ::unsetenv("PERICONTACT_FFTW_WISDOM");
  ::unsetenv("XDG_CACHE_HOME");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  ASSERT_EQ(off.exit_code, 0) << off.err;
  // The unreadable file was ignored and replaced by FFTW's own.
  EXPECT_EQ(read_text(wisdom).rfind("(fftw-3", 0), 0u) << read_text(wisdom).substr(0, 80);
  EXPECT_FALSE(fs::exists(folder() / "unused"));
  // With wisdom or without, the same solution (plans change the rounding only); no field files.
  const Json a = read_json(folder() / "first" / "summary.json");
  const Json b = read_json(folder() / "second" / "summary.json");
  const Json c = read_json(folder() / "off" / "summary.json");
  for (const Json* other : {&b, &c})
    EXPECT_NEAR((*other)["contact_radius"].get<double>(), a["contact_radius"].get<double>(),
                1e-9 * a["contact_radius"].get<double>());
  EXPECT_FALSE(fs::exists(folder() / "first" / "pressure.npy"));
  EXPECT_FALSE(fs::exists(folder() / "first" / "fields.vti"));
}

TEST_F(CliTest, ASolveThatDoesNotConvergeExitsFourAndSaysSoInItsOutputs) {
  // Two conjugate-gradient iterations cannot solve this contact: the outputs are written,
  // marked as not converged, and the exit code is 4.
  write("short.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
        "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 0.05\n"
        "[solver]\nmethod = \"fft\"\nfft_max_iterations = 2\n");
  const Outcome r = run("solve short.toml -o short");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("not converged"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("solver.fft_max_iterations"), std::string::npos) << r.err;
  const Json summary = read_json(folder() / "short" / "summary.json");
  EXPECT_FALSE(summary["converged"].get<bool>());
  EXPECT_EQ(summary["status"], "not_converged");
  EXPECT_FALSE(summary["solver"]["converged"].get<bool>());
  EXPECT_EQ(summary["solver"]["iterations"].get<int>(), 2);
  EXPECT_TRUE(fs::exists(folder() / "short" / "pressure.npy"));
  // The same through compare and stress: exit 4 with their files written.
  EXPECT_EQ(run("compare short.toml -o cmp -q").exit_code, 4);
  const Json comparison = read_json(folder() / "cmp" / "comparison.json");
  EXPECT_FALSE(comparison["converged"]["fft"].get<bool>());
  EXPECT_EQ(comparison["recommendation"]["method"], "none");  // nothing to compare with
  EXPECT_FALSE(read_json(folder() / "cmp" / "summary_fft.json")["converged"].get<bool>());
  EXPECT_EQ(run("stress short.toml -o st -q").exit_code, 4);
  EXPECT_FALSE(read_json(folder() / "st" / "summary.json")["converged"].get<bool>());
}

TEST_F(CliTest, EveryExampleRuns) {
  // Each case file in examples/ with the command its header names: sweep for a [sweep],
  // compare for compare_*.toml, stress for stress_*.toml, solve otherwise.
  int count = 0;
  for (const auto& entry :
       fs::directory_iterator(std::string(PERICONTACT_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string text = read_text(entry.path());
    const std::string name = entry.path().stem().string();
    const std::string command = text.find("\n[sweep]") != std::string::npos ? "sweep"
                                : name.rfind("compare", 0) == 0             ? "compare"
                                : name.rfind("stress", 0) == 0              ? "stress"
                                                                            : "solve";
    const Outcome outcome = run(command + " '" + entry.path().string() + "' --output out_" + name);
    EXPECT_EQ(outcome.exit_code, 0) << name << ": " << outcome.err;
    EXPECT_NE(outcome.out.find(name), std::string::npos) << name << ": no summary printed";
    EXPECT_TRUE(fs::exists(folder() / ("out_" + name))) << name;
    ++count;
  }
  EXPECT_GE(count, 10);
}

}  // namespace

TEST_F(CliTest, DefaultThreadsFollowTheCpuAffinity) {
  // A grid large enough for threads (512 x 512): on every CPU the process may use, and on one
  // under `taskset -c 0` (a machine of one core: one thread either way).
  write("big.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
        "[indenter]\nshape = \"sphere\"\nradius = 4.0\n[load]\nnominal_pressure = 0.001\n"
        "[solver]\nmethod = \"fft\"\ngrid = [512, 512]\n[output]\nfields = []\n");
  const Outcome one = run_in(".", "solve big.toml -q -o one", "taskset -c 0");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const nlohmann::json pinned = nlohmann::json::parse(read_text(folder() / "one/summary.json"));
  EXPECT_EQ(pinned["solver"]["threads"].get<int>(), 1);
  const Outcome all = run("solve big.toml -q -o all");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const nlohmann::json free = nlohmann::json::parse(read_text(folder() / "all/summary.json"));
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  EXPECT_LE(free["solver"]["threads"].get<int>(), CPU_COUNT(&set));
  EXPECT_GE(free["solver"]["threads"].get<int>(), 1);
}
