/// The command line on hostile input, as a user would meet it: no silent wrong answer (a
/// profile or load that gives no contact is refused), no absurd magnitude solved, results
/// outside the validated ranges flagged, and the exit code of every failure non-zero.
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"

namespace {

using namespace cli_fixture;

const char* const kHexagonal =
    "[material]\ncontact_modulus = 1.0\n"
    "[lattice]\nkind = \"hexagonal\"\npitch = 0.25\n";
const char* const kSphere = "[indenter]\nshape = \"sphere\"\nradius = 1.0\n";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CliTest, AProfileThatFallsFromTheAxisIsRefused) {
  // f = -r^2/2: the "indenter" is a cup; no disc of contact about the axis exists.
  std::string table = "r,f\n";
  for (int k = 0; k < 20; ++k) {
    const double r = 0.05 * k;
    table += std::to_string(r) + "," + std::to_string(-0.5 * r * r) + "\n";
  }
  write("cup.csv", table);
  write("cup.toml", std::string(kHexagonal) +
                        "[indenter]\nshape = \"table\"\nfile = \"cup.csv\"\n"
                        "[load]\nload_per_indenter = 0.005\n");
  for (const char* command : {"solve", "stress"}) {
    const Outcome r = run(std::string(command) + " cup.toml -o out");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(has(r.err, "indenter.file")) << r.err;
    EXPECT_TRUE(has(r.err, "falls")) << r.err;
    EXPECT_FALSE(fs::exists(folder() / "out"));
  }
}

TEST_F(CliTest, ASolutionWithNegativePressureIsRefusedAsBeyondTheModel) {
  // A profile that rises and then stays level: a spot wider than the rise would need tension
  // at its edge. The localization method must refuse it (exit 3), not print it.
  std::string table = "r,f\n";
  for (int k = 0; k < 41; ++k) {
    const double r = 0.01 * k;
    table += std::to_string(r) + "," + std::to_string(r < 0.1 ? 0.5 * r * r : 0.005) + "\n";
  }
  write("plateau.csv", table);
  write("plateau.toml", std::string(kHexagonal) +
                            "[indenter]\nshape = \"table\"\nfile = \"plateau.csv\"\n"
                            "[load]\ncontact_radius = 0.11\n");
  const Outcome r = run("solve plateau.toml -o out");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(has(r.err, "not a contact")) << r.err;
  EXPECT_FALSE(fs::exists(folder() / "out"));
}

TEST_F(CliTest, AbsurdLoadMagnitudesAreRefusedNamingTheKey) {
  for (const char* load : {"nominal_pressure = 1e-300", "nominal_pressure = 1e100",
                           "load_per_indenter = 1e50", "pbar_prime = 2.0"}) {
    for (const char* method : {"localization", "fft"}) {
      write("absurd.toml", std::string(kHexagonal) + kSphere + "[load]\n" + load +
                               "\n[solver]\nmethod = \"" + method + "\"\n");
      const Outcome r = run("solve absurd.toml -o out");
      EXPECT_EQ(r.exit_code, 2) << load << " " << method << ": " << r.err;
      const std::string key =
          std::string("load.") + std::string(load).substr(0, std::string(load).find(' '));
      EXPECT_TRUE(has(r.err, key)) << r.err;
      EXPECT_TRUE(has(r.err, "E*")) << r.err;
      EXPECT_FALSE(fs::exists(folder() / "out"));
    }
  }
}

TEST_F(CliTest, TheIterationLimitIsTheNumberOfSolvesDone) {
  write("one.toml", std::string(kHexagonal) + kSphere +
                        "[load]\nP_prime = 0.0044\n[solver]\nmax_iterations = 1\n");
  const Outcome r = run("solve one.toml -o out -q");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(has(r.err, "within 1 linear solve ")) << r.err;
}

TEST_F(CliTest, ResultsOutsideTheValidatedRangesCarryWarnings) {
  // l' = 0.2 at P' = 0.0044: a/l = 0.499 and a centre-pressure spread of 19 %.
  write("dense.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.2\n" +
            std::string(kSphere) + "[load]\nP_prime = 0.0044\n");
  const Outcome dense = run("solve dense.toml -o dense -q");
  ASSERT_EQ(dense.exit_code, 0) << dense.err;
  EXPECT_TRUE(has(dense.err, "differs by 18.7 %")) << dense.err;
  EXPECT_TRUE(has(dense.err, "nearly touch")) << dense.err;
  const std::string summary = read_text(folder() / "dense" / "summary.json");
  EXPECT_TRUE(has(summary, "\"warnings\": [")) << summary;
  EXPECT_TRUE(has(summary, "pericontact compare")) << summary;
  // a/R = 0.71: beyond the small slopes of half-space theory, for either method.
  write("steep.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 4.0\n" +
            std::string(kSphere) + "[load]\ncontact_radius = 0.71\n");
  const Outcome steep = run("solve steep.toml -o steep -q");
  ASSERT_EQ(steep.exit_code, 0) << steep.err;
  EXPECT_TRUE(has(steep.err, "a/R = 0.71")) << steep.err;
  // A sparse array well inside every range: no warning.
  write("sparse.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 1.0\n" +
            std::string(kSphere) + "[load]\nP_prime = 0.0044\n");
  const Outcome sparse = run("solve sparse.toml -o sparse -q");
  ASSERT_EQ(sparse.exit_code, 0) << sparse.err;
  EXPECT_EQ(sparse.err, "");
  EXPECT_TRUE(has(read_text(folder() / "sparse" / "summary.json"), "\"warnings\": []"));
}

}  // namespace

namespace {

/// Names in `dir` and its parent that a staged output would leave behind.
int leftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}

const char* const kFftCase =
    "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.5\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\npbar_prime = 0.12\n";

TEST_F(CliTest, ARunReplacesItsFolderWhole) {
  // An FFT run, then a localization run into the same folder: no .npy or .vti of the first
  // stays beside the second's summary.
  write("fft.toml", std::string(kFftCase) + "[solver]\nmethod = \"fft\"\ngrid = [32, 56]\n");
  write("local.toml", kFftCase);
  ASSERT_EQ(run("solve fft.toml -o out -q").exit_code, 0);
  ASSERT_TRUE(fs::exists(folder() / "out" / "pressure.npy"));
  const Outcome second = run("solve local.toml -o out -q");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(folder() / "out" / "pressure.npy"));
  EXPECT_FALSE(fs::exists(folder() / "out" / "fields.vti"));
  EXPECT_TRUE(fs::exists(folder() / "out" / "pressure_profile.csv"));
  // A stress run with a map, then one without: the old map goes.
  write("map.toml", std::string(kFftCase) + "[stress]\nplanes = [0.05]\npoints = 11\n");
  write("nomap.toml", std::string(kFftCase) + "[stress]\npoints = 11\n");
  ASSERT_EQ(run("stress map.toml -o st -q").exit_code, 0);
  ASSERT_TRUE(fs::exists(folder() / "st" / "plane_1.npy"));
  ASSERT_EQ(run("stress nomap.toml -o st -q").exit_code, 0);
  EXPECT_FALSE(fs::exists(folder() / "st" / "plane_1.npy"));
  EXPECT_FALSE(fs::exists(folder() / "st" / "plane_1.vti"));
  EXPECT_EQ(leftovers(folder()), 0);
}

TEST_F(CliTest, AFolderWithFilesOfItsOwnIsNeverEmptiedSilently) {
  write("case.toml", kFftCase);
  fs::create_directories(folder() / "mine");
  write("mine/notes.txt", "my notes\n");
  const Outcome refused = run("solve case.toml -o mine");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(has(refused.err, "--output")) << refused.err;
  EXPECT_TRUE(has(refused.err, "notes.txt")) << refused.err;
  EXPECT_TRUE(has(refused.err, "--force")) << refused.err;
  EXPECT_TRUE(fs::exists(folder() / "mine" / "notes.txt"));
  // A folder in place of one of the outputs, inside a previous run's folder: refused before
  // anything is solved, the previous run's files as they were.
  ASSERT_EQ(run("solve case.toml -o prev -q").exit_code, 0);
  const std::string summary = read_text(folder() / "prev" / "summary.json");
  fs::remove(folder() / "prev" / "pressure.csv");
  fs::create_directories(folder() / "prev" / "pressure.csv");
  const Outcome blocked = run("solve case.toml -o prev -q");
  EXPECT_EQ(blocked.exit_code, 2) << blocked.err;
  EXPECT_TRUE(read_text(folder() / "prev" / "summary.json") == summary);
  // --force replaces the folder whole.
  const Outcome forced = run("solve case.toml -o mine --force -q");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(folder() / "mine" / "notes.txt"));
  EXPECT_TRUE(fs::exists(folder() / "mine" / "summary.json"));
  // Never the current folder, even forced.
  EXPECT_EQ(run("solve case.toml -o . --force -q").exit_code, 2);
  EXPECT_TRUE(fs::exists(folder() / "case.toml"));
  EXPECT_EQ(leftovers(folder()), 0);
}

TEST_F(CliTest, ASignalLeavesThePreviousFolderAndNoTemporaryFiles) {
  // A first run's folder, then a long run into it stopped by SIGINT and SIGTERM.
  write("case.toml", kFftCase);
  ASSERT_EQ(run("solve case.toml -o out -q").exit_code, 0);
  const std::string summary = read_text(folder() / "out" / "summary.json");
  write("long.toml", std::string(kFftCase) + "[solver]\nmethod = \"fft\"\ngrid = [1536, 2646]\n");
  for (const auto& [signal, code] : {std::pair<const char*, int>{"INT", 130}, {"TERM", 143}}) {
    const std::string command = "cd '" + folder().string() + "' && timeout --preserve-status -s " +
                                signal + " 1 '" + PERICONTACT_EXE +
                                "' solve long.toml -o out -q > /dev/null 2> signal.txt";
    const int status = std::system(command.c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, code)
        << read_text(folder() / "signal.txt");
    EXPECT_TRUE(has(read_text(folder() / "signal.txt"), "no output was written"));
    EXPECT_TRUE(read_text(folder() / "out" / "summary.json") == summary);
    EXPECT_EQ(leftovers(folder()), 0);
  }
}

}  // namespace

namespace {

const char* const kSeedCase =
    "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.25\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nP_prime = 0.0044\n";

TEST_F(CliTest, RequestsBeyondTheResourcesAreRefusedBeforeTheyStart) {
  write("case.toml", kSeedCase);
  struct Request {
    std::string arguments, key;
  };
  const Request requests[] = {
      // 1000 x 10000 localization nodes: terabytes of dense system.
      {"solve case.toml --set solver.radial_nodes=1000 --set solver.angular_nodes=10000",
       "solver.angular_nodes"},
      {"solve case.toml --rings 1001", "--rings"},
      {"solve case.toml --rings 2000000000", "--rings"},
      {"solve case.toml --set solver.rings=1000", "solver.rings"},
      // An FFT grid beyond the memory limit set on the command line.
      {"solve case.toml --set solver.method=fft --set solver.grid=[4096,4096] --max-memory 1G",
       "solver.grid"},
      {"stress case.toml --set stress.planes=[0.05] --set stress.map_grid=[4000,4000]",
       "stress.map_grid"},
      {"solve case.toml --max-memory lots", "--max-memory"},
  };
  for (const Request& request : requests) {
    const auto start = std::chrono::steady_clock::now();
    const Outcome r = run(request.arguments + " -o out");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 2) << request.arguments << ": " << r.err;
    EXPECT_TRUE(has(r.err, request.key)) << request.arguments << ": " << r.err;
    EXPECT_FALSE(fs::exists(folder() / "out")) << request.arguments;
    EXPECT_LT(seconds, 30.0) << request.arguments;  // refused up front, not after the work
  }
}

TEST_F(CliTest, AnAutomaticGridIsCappedWithAWarning) {
  // The sparse isolated-Hertz example at 32 points per radius would want 2e7 pixels.
  const Outcome r = run("compare '" + example("hertz_isolated.toml") + "' -o out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "capped at")) << r.err;
  const std::string summary = read_text(folder() / "out" / "summary_fft.json");
  EXPECT_TRUE(has(summary, "capped at"));
  // Capped, the exact solver agrees with the localization method (Hertz's own radius at this
  // density) to within the discretisation error it estimates for itself.
  const auto comparison = nlohmann::json::parse(read_text(folder() / "out" / "comparison.json"));
  const auto& radius = comparison["contact_radius"];
  EXPECT_LT(std::abs(radius["relative_difference"].get<double>()),
            2.0 * std::abs(radius["fft_discretisation_error"].get<double>()));
  EXPECT_LT(std::abs(radius["relative_difference"].get<double>()), 0.03);
}

}  // namespace

namespace {

TEST_F(CliTest, SmallOnesAsTheUserMeetsThem) {
  write("case.toml", kSeedCase);
  // A mistyped command gets a suggestion.
  const Outcome typo = run("solv case.toml");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_TRUE(has(typo.err, "did you mean 'solve'")) << typo.err;
  // The model limit names the user's own key, not the converted one.
  const Outcome limit = run("solve case.toml --set load.P_prime=0.03 -o out");
  EXPECT_EQ(limit.exit_code, 3) << limit.err;
  EXPECT_TRUE(has(limit.err, "load.P_prime = 0.03")) << limit.err;
  EXPECT_FALSE(has(limit.err, "load.load_per_indenter")) << limit.err;
  // A long bad token is cut in the message.
  const std::string token(300, 'x');
  const Outcome long_token = run("solve case.toml --set lattice.kind=" + token + " -o out");
  EXPECT_EQ(long_token.exit_code, 2);
  EXPECT_TRUE(has(long_token.err, "(302 characters)")) << long_token.err;  // with its quotes
  EXPECT_LT(long_token.err.size(), 600U) << long_token.err;
  // A range's end is a number, not 309 digits.
  const Outcome range = run("solve case.toml --rings -1");
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_TRUE(has(range.err, "0 to 100")) << range.err;
  // FFT spot centroids lie in the cell, [0, lx) x [0, ly).
  const Outcome fft = run("solve '" + example("fft_dense_hexagonal.toml") + "' -o fft -q");
  ASSERT_EQ(fft.exit_code, 0) << fft.err;
  const auto summary = nlohmann::json::parse(read_text(folder() / "fft" / "summary.json"));
  for (const auto& spot : summary["spots"]) {
    EXPECT_GE(spot["centroid"][0].get<double>(), 0.0);
    EXPECT_LT(spot["centroid"][0].get<double>(), summary["cell"]["lx"].get<double>());
    EXPECT_GE(spot["centroid"][1].get<double>(), 0.0);
    EXPECT_LT(spot["centroid"][1].get<double>(), summary["cell"]["ly"].get<double>());
  }
}

TEST_F(CliTest, ALongProfileTableIsTheShapeItTabulates) {
  // 200 000 rows of f = r^2 / 2: the sphere of radius 1, within the table's rounding.
  std::string table = "r,f\n";
  table.reserve(200000 * 30);
  char row[64];
  for (int k = 0; k < 200000; ++k) {
    const double r = k / 199999.0;
    std::snprintf(row, sizeof row, "%.9g,%.9g\n", r, 0.5 * r * r);
    table += row;
  }
  write("long.csv", table);
  write("table.toml", std::string(kHexagonal) +
                          "[indenter]\nshape = \"table\"\nfile = \"long.csv\"\n"
                          "[load]\nload_per_indenter = 0.005\n");
  write("sphere.toml", std::string(kHexagonal) + kSphere + "[load]\nload_per_indenter = 0.005\n");
  ASSERT_EQ(run("solve table.toml -o t -q").exit_code, 0);
  ASSERT_EQ(run("solve sphere.toml -o s -q").exit_code, 0);
  const auto t = nlohmann::json::parse(read_text(folder() / "t" / "summary.json"));
  const auto s = nlohmann::json::parse(read_text(folder() / "s" / "summary.json"));
  EXPECT_NEAR(t["contact_radius"].get<double>() / s["contact_radius"].get<double>(), 1.0, 1e-5);
}

}  // namespace

namespace {

TEST_F(CliTest, ASweepListsItsPointsOutsideTheValidatedRanges) {
  // l' = 0.2: the denser points of the seed's Fig. 5 curve 3 come near touching.
  write("sweep.toml",
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.2\n" +
            std::string(kSphere) +
            "[sweep]\nquantity = \"pbar_prime\"\nvalues = [0.005, 0.1, 0.12]\n");
  const Outcome r = run("sweep sweep.toml -o out -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "outside their method's validated range")) << r.err;
  const auto summary = nlohmann::json::parse(read_text(folder() / "out" / "sweep.json"));
  ASSERT_FALSE(summary["warnings"].empty());
  for (const auto& point : summary["warnings"])
    EXPECT_GT(point["value"].get<double>(), 0.005);  // the sparse point is inside every range
}

}  // namespace
