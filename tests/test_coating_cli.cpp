/// A coated half-space from the command line: solved by the FFT method with the layer in
/// summary.json, and refused by name (exit 2, nothing written) wherever the homogeneous
/// half-space is assumed: the localization method, `compare`, one yield stress for the layer and
/// the substrate, sliding friction, the pixel kernel, and a material given by its contact
/// modulus alone; `stress` by the FFT method gives the layered stresses.
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"

namespace {

using namespace cli_fixture;

const char* const kCoated =
    "[material]\nindenter_E = \"rigid\"\nhalfspace_E = 1.0\nhalfspace_nu = 0.3\n"
    "[coating]\nthickness = 0.08\nE = 4.0\nnu = 0.25\n"
    "[lattice]\nkind = \"square\"\npitch = 1.0\n"
    "[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
    "[load]\nnominal_pressure = 0.002\n";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CliTest, ACoatedHalfSpaceIsSolvedByTheFftMethod) {
  write("coated.toml", std::string(kCoated) + "[solver]\nmethod = \"fft\"\ngrid = [128, 128]\n");
  const Outcome r = run("solve coated.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(folder() / "out" / "summary.json"));
  EXPECT_EQ(s["input"]["coating"]["thickness"], 0.08);
  EXPECT_EQ(s["input"]["coating"]["E"], 4.0);
  // Hertz is the bare half-space's: not beside it
  EXPECT_EQ(s["isolated_reference_name"], "none");
  EXPECT_TRUE(s["hertz"]["contact_radius"].is_null());
  EXPECT_TRUE(has(s["relative_difference"]["convention"].get<std::string>(), "coated"));
  EXPECT_NEAR(s["nominal_pressure"].get<double>(), 0.002, 1e-12);
}

TEST_F(CliTest, TheStressesUnderACoatingAreReported) {
  // `stress` on a coated body by the FFT method: profiles and maxima; sigma_zz = -p at the top
  // of the spot's profile
  write("coated.toml", std::string(kCoated) + "[solver]\nmethod = \"fft\"\ngrid = [128, 128]\n");
  const Outcome r = run("stress coated.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(folder() / "out" / "summary.json"));
  EXPECT_GT(s["stress"]["von_mises"]["max"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(folder() / "out" / "profile_spot_centre.csv"));
  // a hard layer bends over the softer substrate: von Mises is largest at the interface
  EXPECT_NEAR(s["stress"]["von_mises"]["z"].get<double>(), 0.08, 0.004);
  // the interface's traction: the load passes through it
  EXPECT_NEAR(s["stress"]["interface"]["mean_normal"].get<double>(), -0.002, 1e-12);
  EXPECT_TRUE(has(r.out, "interface shear max"));
}

TEST_F(CliTest, TwoLevelsOnACoatingCarryNoBareReferences) {
  // Hertz's and the independent asperities' figures are the bare half-space's: with a coating
  // the levels carry neither (n/a on the console), while their loads still sum to the cell's.
  std::string text = kCoated;
  text +=
      "[[level]]\noffset = [0.0, 0.0]\nheight = 0.0\n"
      "[[level]]\noffset = [0.5, 0.5]\nheight = -0.002\n"
      "[solver]\nmethod = \"fft\"\ngrid = [128, 128]\n";
  write("levels.toml", text);
  const Outcome r = run("solve levels.toml -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(folder() / "out" / "summary.json"));
  double load = 0.0;
  for (const nlohmann::json& site : s["sites"]) {
    EXPECT_TRUE(!site.contains("independent") || site["independent"].is_null());
    load += site["load_per_indenter"].get<double>();
  }
  EXPECT_NEAR(load, s["nominal_pressure"].get<double>(), 1e-12);  // one indenter per level
  EXPECT_FALSE(has(r.out, "| 0           0"));
}

TEST_F(CliTest, WhereTheHomogeneousHalfSpaceIsAssumedACoatingIsRefusedByName) {
  struct Refusal {
    std::string command, extra, key;
  };
  for (const Refusal& c :
       {Refusal{"solve", "", "coating.thickness"},  // the localization method by default
        Refusal{"compare", "", "coating.thickness"},
        Refusal{"stress", "[solver]\nmethod = \"fft\"\n[stress]\nyield_stress = 0.3\n",
                "yield_stress"},
        Refusal{"solve", "[solver]\nmethod = \"fft\"\nkernel = \"pixel\"\n", "solver.kernel"},
        Refusal{"solve", "[solver]\nmethod = \"fft\"\n[friction]\ncoefficient = 0.3\n",
                "friction.coefficient"}}) {
    write("coated.toml", std::string(kCoated) + c.extra);
    const Outcome r = run(c.command + " coated.toml -o out");
    EXPECT_EQ(r.exit_code, 2) << c.command << " " << c.extra << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.key)) << r.err;
    EXPECT_FALSE(fs::exists(folder() / "out")) << c.command;
  }
  write("modulus.toml",
        "[material]\ncontact_modulus = 1.0\n[coating]\nthickness = 0.1\nE = 2.0\nnu = 0.3\n"
        "[lattice]\nkind = \"square\"\npitch = 1.0\n[indenter]\nshape = \"sphere\"\n"
        "radius = 1.0\n[load]\nnominal_pressure = 0.002\n[solver]\nmethod = \"fft\"\n");
  const Outcome r = run("solve modulus.toml -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "halfspace_E")) << r.err;
  for (const char* bad : {"thickness = 0.0", "thickness = -1.0", "E = 0.0", "nu = 0.7"}) {
    std::string text = kCoated;
    const std::string key = std::string(bad).substr(0, std::string(bad).find(' '));
    const std::size_t at = text.find("\n" + key + " = ", text.find("[coating]")) + 1;
    text.replace(at, text.find('\n', at) - at, bad);
    write("bad.toml", text + "[solver]\nmethod = \"fft\"\n");
    const Outcome b = run("solve bad.toml -o out");
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.err;
    EXPECT_TRUE(has(b.err, "coating." + key)) << b.err;
  }
}

}  // namespace
