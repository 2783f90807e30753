/// The command line against a hostile user, second round: an output folder that cannot be
/// walked around or filled behind a run's back, case files that read at once whatever scale
/// they give, a tolerance the arithmetic cannot reach, heights that make no sense, families
/// whose write fails half-way, and the signals of a closed pipe and a file-size limit. Each
/// test states what the user must find afterwards: their files, an exit code, a message naming
/// the key.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_fixture.hpp"

namespace {

using namespace cli_fixture;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_text(path)); }

/// Whether `dir` holds a staging folder of pericontact's (".NAME.tmp-...").
bool staging_left(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

const char* const kSphere =
    "[material]\ncontact_modulus = 1.0\n"
    "[lattice]\nkind = \"hexagonal\"\npitch = 0.25\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
    "[load]\nP_prime = 0.0044\n";

TEST_F(CliTest, DotsAndLinksDoNotWalkAroundTheOutputGuard) {
  // From inside w/, "nothere/../../w" is w itself: the kernel cannot walk through the missing
  // folder, but a lexical commit would have replaced w and its case file.
  fs::create_directories(folder() / "w");
  write("w/case.toml", kSphere);
  write("w/notes.txt", "the user's own\n");
  const Outcome here = run_in("w", "solve case.toml --output nothere/../../w -q");
  EXPECT_EQ(here.exit_code, 2) << here.err;
  EXPECT_TRUE(has(here.err, "--output")) << here.err;
  EXPECT_TRUE(has(here.err, "current folder")) << here.err;
  EXPECT_TRUE(fs::exists(folder() / "w" / "case.toml"));
  EXPECT_EQ(read_text(folder() / "w" / "notes.txt"), "the user's own\n");

  // A sibling with the user's files, through a missing folder and through a link.
  fs::create_directories(folder() / "precious");
  write("precious/a.txt", "mine\n");
  const Outcome sibling = run("solve w/case.toml --output nothere/../precious -q");
  EXPECT_EQ(sibling.exit_code, 2) << sibling.err;
  EXPECT_TRUE(has(sibling.err, "a.txt")) << sibling.err;
  fs::create_directories(folder() / "deep" / "er");
  fs::create_directories(folder() / "deep" / "victim");
  write("deep/victim/v.txt", "mine\n");
  fs::create_directory_symlink("deep/er", folder() / "lnk");
  // lnk/.. is deep/, so lnk/../victim is deep/victim (lexically it would be ./victim).
  const Outcome linked = run("solve w/case.toml --output lnk/../victim -q");
  EXPECT_EQ(linked.exit_code, 2) << linked.err;
  EXPECT_TRUE(has(linked.err, "v.txt")) << linked.err;
  EXPECT_TRUE(has(linked.err, "deep/victim")) << linked.err;  // the folder it names
  EXPECT_EQ(read_text(folder() / "precious" / "a.txt"), "mine\n");
  EXPECT_EQ(read_text(folder() / "deep" / "victim" / "v.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(folder() / "victim"));
  EXPECT_FALSE(fs::exists(folder() / "nothere"));

  // A link to a folder: the folder it points to takes the run, the link stays a link.
  fs::create_directories(folder() / "real");
  fs::create_directory_symlink("real", folder() / "results");
  const Outcome through = run("solve w/case.toml --output results -q");
  EXPECT_EQ(through.exit_code, 0) << through.err;
  EXPECT_TRUE(fs::is_symlink(folder() / "results"));
  EXPECT_TRUE(fs::exists(folder() / "real" / "summary.json"));
  // A link to nothing is refused, not replaced by a folder.
  fs::create_directory_symlink("nowhere/x", folder() / "dangling");
  const Outcome dangling = run("solve w/case.toml --output dangling -q");
  EXPECT_EQ(dangling.exit_code, 2) << dangling.err;
  EXPECT_TRUE(has(dangling.err, "symbolic link")) << dangling.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder() / "dangling")));
  EXPECT_FALSE(staging_left(folder()));
}

TEST_F(CliTest, AFilePutIntoTheOutputWhileARunComputesIsKept) {
  // A solve of a second or more; the user creates the output folder with a file of their own
  // while it runs. The commit checks the folder again and keeps the file.
  write("case.toml", std::string(kSphere) + "[solver]\nmethod = \"fft\"\ngrid = [1024, 1764]\n");
  Outcome outcome;
  std::thread solve([&] { outcome = run("solve case.toml --output out -q"); });
  // The staging folder appears before the solve starts.
  const auto start = std::chrono::steady_clock::now();
  while (!staging_left(folder()) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  fs::create_directories(folder() / "out");
  write("out/mine.txt", "mine\n");
  solve.join();
  EXPECT_EQ(outcome.exit_code, 2) << outcome.err;
  EXPECT_TRUE(has(outcome.err, "while the run computed")) << outcome.err;
  EXPECT_TRUE(has(outcome.err, "mine.txt")) << outcome.err;
  EXPECT_EQ(read_text(folder() / "out" / "mine.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(folder() / "out" / "summary.json"));
  EXPECT_FALSE(staging_left(folder()));
}

TEST_F(CliTest, AbsurdScalesAreRefusedAtOnceNamingTheKey) {
  // Each of these read for ever (a cell area of 0 or infinity, a shell search of 1e12 lattice
  // points); now each is refused at once (no timing asserted: a hang fails by ctest's
  // timeout).
  struct Case {
    std::string set, key, why;
  };
  const Case cases[] = {
      {"lattice.pitch=1e-200", "lattice.pitch", "[1e-50, 1e+50]"},
      {"lattice.pitch=1e-170", "lattice.pitch", "[1e-50, 1e+50]"},
      {"lattice.pitch=1e154", "lattice.pitch", "[1e-50, 1e+50]"},
      {"lattice.pitch=1e200", "lattice.pitch", "[1e-50, 1e+50]"},
      {"lattice.kind=square --set lattice.pitch=1e-200", "lattice.pitch", "[1e-50, 1e+50]"},
      {"indenter.radius=1e-30", "indenter.radius", "sphere's radius"},
      {"material.contact_modulus=1e-300", "material.contact_modulus", "[1e-100, 1e+100]"},
      {"stress.max_depth=1e300", "stress.max_depth", "at most 1e4"},
  };
  write("case.toml", kSphere);
  for (const Case& c : cases) {
    const Outcome r = run("solve case.toml -o out -q --set " + c.set);
    EXPECT_EQ(r.exit_code, 2) << c.set << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.key + " = ")) << c.set << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.why)) << c.set << ": " << r.err;
  }
  // Several levels take the same bounds, and a level's height names the level.
  const std::string fig6 = example("seed_fig6.toml");
  for (const std::string& set : {std::string("lattice.pitch=1e-200"),
                                 std::string("level[1].height=1e300 --set solver.method=fft")}) {
    const Outcome r = run("solve '" + fig6 + "' -o out -q --set " + set);
    EXPECT_EQ(r.exit_code, 2) << set << ": " << r.err;
    EXPECT_TRUE(has(r.err, set.substr(0, set.find('=')) + " = ")) << set << ": " << r.err;
  }
  // Custom vectors: an elongated lattice refused (it spans 250000 and 2500 times longer than
  // wide), one of 250 read and solved; lengths beyond the range named as lengths, not as
  // parallel vectors; [1, 0] and [1e6, 1] are the square lattice itself.
  for (const auto& [vectors, code, why] :
       {std::tuple<std::string, int, std::string>{"[[1, 0], [0.5, 1e-6]]", 2, "longer than wide"},
        {"[[1, 0], [0.5, 1e-4]]", 2, "longer than wide"},
        {"[[1e300, 0], [0, 1e300]]", 2, "length must lie in"},
        {"[[1e-300, 0], [0, 1e-300]]", 2, "length must lie in"},
        {"[[1, 0], [0.5, 1e-3]]", 0, ""},
        {"[[1, 0], [1e6, 1]]", 0, ""}}) {
    write("custom.toml",
          "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"custom\"\nvectors = " + vectors +
              "\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 1e-6\n");
    const Outcome r = run("solve custom.toml -o out -q");
    EXPECT_EQ(r.exit_code, code) << vectors << ": " << r.err;
    if (code != 0) {
      EXPECT_TRUE(has(r.err, "lattice.vectors")) << r.err;
      EXPECT_TRUE(has(r.err, why)) << vectors << ": " << r.err;
      EXPECT_FALSE(has(r.err, "parallel")) << vectors << ": " << r.err;
    }
  }
}

TEST_F(CliTest, AToleranceTheArithmeticCannotReachStopsAsStagnated) {
  // The seed case at 1024 x 1764: the residual levels at about 1.4e-12 after some 20
  // iterations. The solve stops (exit 4, files written and marked) instead of running all
  // 20000 iterations, and says what tolerance can be met.
  const Outcome r = run("solve '" + example("seed_fig4.toml") +
                        "' -o out -q --set solver.method=fft --set 'solver.grid=[1024, 1764]' "
                        "--set solver.tolerance=1e-12");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(has(r.err, "stopped falling")) << r.err;
  EXPECT_TRUE(has(r.err, "solver.tolerance = ")) << r.err;
  const nlohmann::json summary = read_json(folder() / "out" / "summary.json");
  EXPECT_FALSE(summary["converged"].get<bool>());
  EXPECT_LT(summary["solver"]["iterations"].get<int>(), 1000);
}

TEST_F(CliTest, HeightsThatMakeNoSenseAreRefusedAndSteepOnesWrittenWhole) {
  const auto map_case = [&](const std::string& name, const std::string& file) {
    write(name, "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"" + file +
                    "\"\nsize = [1.0, 1.0]\n[load]\nnominal_pressure = 0.01\n");
  };
  // A flat 8 x 8 map with one spike of 1e200: it was solved as complete contact.
  std::string spike;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j)
      spike += (j ? "," : "") + std::string(i == 2 && j == 5 ? "1e200" : "0");
    spike += "\n";
  }
  write("spike.csv", spike);
  map_case("spike.toml", "spike.csv");
  const Outcome refused = run("solve spike.toml -o out -q");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(has(refused.err, "surface.file")) << refused.err;
  EXPECT_TRUE(has(refused.err, "times the cell's longer side")) << refused.err;
  EXPECT_FALSE(fs::exists(folder() / "out"));

  // A bisinusoid of amplitude 5 on a cell of 1 (heights 0 ... 10, above the flat punch's
  // filler level of 5 cell diagonals): every height is written as read.
  std::string wave;
  const int n = 32;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      wave +=
          (j ? "," : "") + std::to_string(5.0 * std::cos(2 * M_PI * x) * std::cos(2 * M_PI * y));
    }
    wave += "\n";
  }
  write("wave.csv", wave);
  map_case("wave.toml", "wave.csv");
  const Outcome solved = run("solve wave.toml -o wave -q");
  EXPECT_EQ(solved.exit_code, 0) << solved.err;
  const std::string check =
      std::string(PERICONTACT_PYTHON) +
      " -c \"import numpy as np; h = np.load('wave/height.npy'); "
      "print(int(np.isnan(h).sum()), round(float(np.nanmax(h) - np.nanmin(h)), 3))\"";
  const std::string printed = [&] {
    const std::string command = "cd '" + folder().string() + "' && " + check + " > py.txt";
    EXPECT_EQ(std::system(command.c_str()), 0);
    return read_text(folder() / "py.txt");
  }();
  // no NaN; the span of the samples, 10 cos^2(pi / 32) = 9.904
  EXPECT_EQ(printed, "0 9.904\n") << printed;
}

TEST_F(CliTest, AOnePixelContactHasItsPixelsAreaAndAWarning) {
  // One pixel of 64 x 64 stands 0.5 above a flat map: the contact is that pixel. Its area was
  // reported as 1e-4 of the pixel (the edge law has no edge to work with).
  std::string map;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j)
      map += (j ? "," : "") + std::string(i == 10 && j == 20 ? "0.5" : "0");
    map += "\n";
  }
  write("spike.csv", map);
  write("spike.toml",
        "[material]\ncontact_modulus = 1.0\n[surface]\nfile = \"spike.csv\"\nsize = [1.0, 1.0]\n"
        "[load]\nnominal_pressure = 0.001\n");
  const Outcome r = run("solve spike.toml -o out -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "too small for the grid")) << r.err;
  const nlohmann::json s = read_json(folder() / "out" / "summary.json");
  const double pixel = 1.0 / (64.0 * 64.0);
  EXPECT_NEAR(s["pixel_area_fraction"].get<double>(), pixel, 1e-15);
  EXPECT_NEAR(s["contact_area_fraction"].get<double>(), pixel, 1e-15);
  EXPECT_NEAR(s["contact_radius"].get<double>(), std::sqrt(pixel / M_PI), 1e-12);
}

TEST_F(CliTest, BytesThatAreNotUtf8AreRefusedOrWrittenAsText) {
  // A --set value of another encoding is refused (it would reach summary.json, whose writing
  // failed after the solve); a case file whose name is not UTF-8 is solved, and the JSON says
  // its name with U+FFFD.
  const Outcome value =
      run("solve '" + example("seed_fig4.toml") + "' -o out -q --set \"$(printf 'title=\\377')\"");
  EXPECT_EQ(value.exit_code, 2) << value.err;
  EXPECT_TRUE(has(value.err, "UTF-8")) << value.err;
  EXPECT_TRUE(has(value.err, "\\xff")) << value.err;
  write("\xff.toml", kSphere);
  const Outcome name = run("solve \"$(printf '\\377.toml')\" -o out -q");
  EXPECT_EQ(name.exit_code, 0) << name.err;
  const nlohmann::json summary = read_json(folder() / "out" / "summary.json");
  EXPECT_EQ(summary["input"]["source"].get<std::string>(), "\xef\xbf\xbd.toml");
}

TEST_F(CliTest, AFlatPunchWiderThanHalfThePitchIsRefusedByBothMethods) {
  for (const char* method : {"localization", "fft"}) {
    write("punch.toml",
          std::string("[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"square\"\n"
                      "pitch = 1.0\n[indenter]\nshape = \"flat\"\nradius = 0.5\n"
                      "[load]\nnominal_pressure = 0.01\n[solver]\nmethod = \"") +
              method + "\"\n");
    const Outcome r = run("solve punch.toml -o out -q");
    EXPECT_EQ(r.exit_code, 2) << method << ": " << r.err;
    EXPECT_TRUE(has(r.err, "indenter.radius = 0.5")) << r.err;
    EXPECT_TRUE(has(r.err, "overlap")) << r.err;
  }
}

TEST_F(CliTest, AFamilyRunWhoseWriteFailsLeavesNothingHalfWritten) {
  // Under a file-size limit of 1 MB (dash counts 512-byte blocks) the first run's fields fit,
  // the second's .vti does not: that run fails (exit 1) and leaves no folder; the first is
  // committed with runs.json, and the same command again is not refused as foreign.
  const std::string command =
      "solve '" + example("seed_fig4.toml") +
      "' -o fam -q --set solver.method=fft --set solver.error_estimate=false "
      "--set 'solver.grid=[32, 56],[256, 448]'";
  for (int pass = 0; pass < 2; ++pass) {
    const Outcome r = run_in(".", command, "ulimit -f 2048;");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(has(r.err, "File too large")) << r.err;
    const nlohmann::json runs = read_json(folder() / "fam" / "runs.json");
    ASSERT_EQ(runs["runs"].size(), 2u);
    EXPECT_EQ(runs["runs"][0]["exit_code"].get<int>(), 0);
    EXPECT_EQ(runs["runs"][1]["exit_code"].get<int>(), 1);
    const std::string failed = runs["runs"][1]["folder"].get<std::string>();
    EXPECT_FALSE(fs::exists(folder() / "fam" / failed)) << failed;
    EXPECT_TRUE(
        fs::exists(folder() / "fam" / runs["runs"][0]["folder"].get<std::string>() / "fields.vti"));
    const std::string manifest = read_text(folder() / "fam" / ".pericontact");
    EXPECT_FALSE(has(manifest, failed)) << manifest;
    EXPECT_FALSE(staging_left(folder()));
  }
  // A single run over the limit: exit 1, nothing written.
  const Outcome single = run_in(".",
                                "solve '" + example("seed_fig4.toml") +
                                    "' -o one -q --set solver.method=fft --set 'solver.grid=[256, "
                                    "448]'",
                                "ulimit -f 2048;");
  EXPECT_EQ(single.exit_code, 1) << single.err;
  EXPECT_FALSE(fs::exists(folder() / "one"));
  EXPECT_FALSE(staging_left(folder()));
}

TEST_F(CliTest, AFamilyPipedIntoAReaderThatStopsIsStillWrittenWhole) {
  // `| head -c 10` closes the pipe after the first line: the console output stops, the runs
  // go on and the family is committed whole (it was killed by SIGPIPE, exit 141, with its
  // staging folder left behind).
  const std::string script = "cd '" + folder().string() + "' && { '" + PERICONTACT_EXE +
                             "' solve '" + example("seed_fig4.toml") +
                             "' -o fam --set lattice.pitch=1,0.5,0.25; echo $? > code.txt; } | "
                             "head -c 10 > head.txt";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(read_text(folder() / "code.txt"), "0\n");
  const nlohmann::json runs = read_json(folder() / "fam" / "runs.json");
  EXPECT_EQ(runs["runs"].size(), 3u);
  for (const auto& run : runs["runs"])
    EXPECT_TRUE(fs::exists(folder() / "fam" / run["folder"].get<std::string>() / "summary.json"));
  EXPECT_FALSE(staging_left(folder()));
}

}  // namespace
