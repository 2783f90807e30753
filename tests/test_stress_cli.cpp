/// `pericontact stress` through the command line: the profile files and their columns, the maps
/// and the volume (read back with NumPy and VTK), the maxima in summary.json against the
/// profiles, the yield onset against a direct stress evaluation at that load (both methods), and
/// bad [stress] input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace cli_fixture;
using Json = nlohmann::json;

/// Square array of spheres, l = 1 R, a/l about 0.2, on a small FFT grid.
std::string square_case(const std::string& method, const std::string& load,
                        const std::string& stress) {
  return "[material]\ncontact_modulus = 1.0\nhalfspace_poisson = 0.3\n"
         "[lattice]\nkind = \"square\"\npitch = 1.0\n"
         "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
         "[load]\n" +
         load + "\n[solver]\nmethod = \"" + method + "\"\ngrid = [48, 48]\n" +
         "error_estimate = false\n[stress]\n" + stress + "\n";
}

std::vector<std::vector<double>> read_csv(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class StressCli : public CliTest {
 protected:
  /// The yield onset, then the stresses solved directly at that nominal pressure and a little
  /// below it: the criterion's maximum must equal Y there and stay below Y under it.
  void check_yield(const std::string& method, const std::string& criterion) {
    const std::string settings =
        "max_depth = 0.6\npoints = 21\ncriterion = \"" + criterion + "\"\n";
    write("yield.toml", square_case(method, "pbar_prime = 0.01", settings + "yield_stress = 0.05"));
    const Outcome r = run("stress yield.toml -o yield -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Json onset =
        Json::parse(read_text(folder() / "yield/summary.json"))["stress"]["yield_onset"];
    ASSERT_FALSE(onset["nominal_pressure"].is_null()) << onset.dump();
    const double pstar = onset["nominal_pressure"].get<double>();
    auto measure_at = [&](double pbar, const std::string& name) {
      char load[64];
      std::snprintf(load, sizeof load, "nominal_pressure = %.17g", pbar);
      write(name + ".toml", square_case(method, load, settings));
      const Outcome done = run("stress " + name + ".toml -o " + name + " -q");
      EXPECT_EQ(done.exit_code, 0) << done.err;
      const Json s = Json::parse(read_text(folder() / name / "summary.json"))["stress"];
      return criterion == "tresca" ? 2.0 * s["tau_max"]["max"].get<double>()
                                   : s["von_mises"]["max"].get<double>();
    };
    // measured: 9e-7 (FFT), 3e-9 (localization); the search stops at 1e-6
    EXPECT_NEAR(measure_at(pstar, "at") / 0.05, 1.0, 1e-5) << method << " " << criterion;
    EXPECT_LT(measure_at(0.98 * pstar, "below"), 0.05) << method << " " << criterion;
  }
};

TEST_F(StressCli, ProfilesMapsVolumeAndMaxima) {
  write("case.toml", square_case("fft", "pbar_prime = 0.01",
                                 "max_depth = 1.5\npoints = 61\nplanes = [0.0, 0.1]\n"
                                 "volume = true\nvolume_depths = 8\n"
                                 "profile_points = [[0.25, 0.1]]"));
  const Outcome r = run("stress case.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name :
       {"summary.json", "profile_spot_centre.csv", "profile_gap_centre.csv", "profile_point_1.csv",
        "plane_1.vti", "plane_1.npy", "plane_2.vti", "plane_2.npy", "volume.vti", "volume.npy"})
    EXPECT_TRUE(fs::exists(folder() / "out" / name)) << name;
  std::string header;
  const auto spot = read_csv(read_text(folder() / "out/profile_spot_centre.csv"), header);
  EXPECT_EQ(header, "z,sxx,syy,szz,sxy,sxz,syz,s1,s2,s3,tau_max,von_mises");
  ASSERT_EQ(spot.size(), 61u);
  EXPECT_DOUBLE_EQ(spot.front()[0], 0.0);
  EXPECT_NEAR(spot.back()[0], 1.5, 1e-12);
  const Json summary = Json::parse(read_text(folder() / "out/summary.json"));
  const Json& stress = summary["stress"];
  const double pbar = stress["nominal_pressure"].get<double>();
  // 1.5 periods below the spot the field is the mean stress (seed convention) to within
  // exp(-2 pi 1.5) p0: sigma_zz = -pbar, sigma_xx = -pbar (1 + 2 nu) / 2.
  // measured: 3.1e-3 (szz), 1.2e-3 (sxx)
  EXPECT_NEAR(spot.back()[3] / pbar, -1.0, 0.01);
  EXPECT_NEAR(spot.back()[1] / pbar, -0.8, 0.01);
  // The cell's maximum is at least every profile value and on the spot's axis for this sparse
  // array (Hertz-like: the largest tau_max under the spot centre).
  double profile_max = 0.0;
  for (const auto& row : spot) profile_max = std::max(profile_max, row[10]);
  const Json& tmax = stress["tau_max"];
  EXPECT_GE(tmax["max"].get<double>(), profile_max * (1.0 - 1e-9));
  EXPECT_LT(tmax["max"].get<double>(), profile_max * 1.01);  // the profile samples every 0.025
  const double x = tmax["x"].get<double>(), y = tmax["y"].get<double>();
  const double dx = std::remainder(x, 1.0), dy = std::remainder(y, 1.0);
  EXPECT_LT(std::hypot(dx, dy), 0.02);  // measured 3e-7 (a twentieth of the search grid's step)
  // The map files read back (NumPy shape (12, nx, ny); VTK ImageData of 48 x 48 x 8 points).
  const std::string script =
      "import numpy, vtk, sys\n"
      "a = numpy.load('out/plane_1.npy'); assert a.shape == (12, 48, 48), a.shape\n"
      "v = numpy.load('out/volume.npy'); assert v.shape == (12, 48, 48, 8), v.shape\n"
      "assert abs(v[:, :, :, 0] - a).max() < 1e-12\n"
      "r = vtk.vtkXMLImageDataReader(); r.SetFileName('out/volume.vti'); r.Update()\n"
      "d = r.GetOutput(); assert d.GetDimensions() == (48, 48, 8), d.GetDimensions()\n"
      "t = d.GetPointData().GetArray('tau_max'); assert t is not None\n"
      "assert abs(t.GetValue(3 + 48 * (5 + 48 * 2)) - v[9, 3, 5, 2]) < 1e-15\n"
      "print('ok')\n";
  write("check.py", script);
  const std::string command =
      "cd '" + folder().string() + "' && " + PERICONTACT_PYTHON + " check.py > py.txt 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << read_text(folder() / "py.txt");
}

TEST_F(StressCli, YieldOnsetMatchesADirectEvaluationFft) { check_yield("fft", "von_mises"); }

TEST_F(StressCli, YieldOnsetMatchesADirectEvaluationLocalization) {
  check_yield("localization", "tresca");
}

TEST_F(StressCli, BadStressInputNamesTheKey) {
  write("bad.toml", square_case("fft", "pbar_prime = 0.01", "criterion = \"mises\""));
  Outcome r = run("stress bad.toml -o bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stress.criterion"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("von_mises"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "bad"));
  write("bad2.toml", square_case("fft", "pbar_prime = 0.01", "poisson_ratio = 0.25"));
  r = run("stress bad2.toml -o bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stress.poisson_ratio"), std::string::npos) << r.err;
  write("bad3.toml", square_case("fft", "pbar_prime = 0.01", "planes = [-0.1]"));
  r = run("stress bad3.toml -o bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stress.planes"), std::string::npos) << r.err;
  // A flat punch's pressure, and so its stresses, are unbounded at its edge: no yield onset.
  const std::string flat =
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\npitch = 1.0\n"
      "[indenter]\nshape = \"flat\"\nradius = 0.2\n[load]\nnominal_pressure = 0.01\n"
      "[stress]\npoints = 11\n";
  write("flat.toml", flat + "yield_stress = 0.1\n");
  r = run("stress flat.toml -o bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stress.yield_stress"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unbounded"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "bad"));
  write("flat_ok.toml", flat);
  r = run("stress flat_ok.toml -o flat");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json stress = Json::parse(read_text(folder() / "flat/summary.json"))["stress"];
  EXPECT_FALSE(stress["maxima_bounded"].get<bool>());
  EXPECT_TRUE(stress.contains("maxima_note"));
}

}  // namespace
