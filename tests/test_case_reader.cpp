/// The case-file reader: every class of bad input is rejected with an InputError that names the
/// dotted key and repeats the offending value; good input resolves to the right E*, pitch,
/// load and sweep values (the conversions of the seed's dimensionless groups, section 4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/io/case_reader.hpp"

namespace pericontact {
namespace {

namespace fs = std::filesystem;

/// A valid case built from its tables; a test replaces the table it is about.
struct CaseText {
  std::string material = "[material]\ncontact_modulus = 1.0\n";
  std::string lattice = "[lattice]\nkind = \"hexagonal\"\npitch = 0.3\n";
  std::string indenter = "[indenter]\nshape = \"sphere\"\nradius = 1.0\n";
  std::string load = "[load]\nload_per_indenter = 0.0028\n";
  std::string rest;
  std::string top;  ///< top-level keys, before the first table
  std::string text() const { return top + material + lattice + indenter + load + rest; }
};

/// The default case with one part replaced by `header` + `body`.
CaseText with(std::string CaseText::*part, const char* header, std::string body) {
  CaseText c;
  c.*part = header + body;
  return c;
}
CaseText with_material(std::string s) { return with(&CaseText::material, "[material]\n", s); }
CaseText with_lattice(std::string s) { return with(&CaseText::lattice, "[lattice]\n", s); }
CaseText with_indenter(std::string s) { return with(&CaseText::indenter, "[indenter]\n", s); }
CaseText with_load(std::string s) { return with(&CaseText::load, "[load]\n", s); }
CaseText with_rest(std::string s) { return with(&CaseText::rest, "", s); }
CaseText with_top(std::string s) { return with(&CaseText::top, "", s); }
CaseText with_cone_load(std::string s) {
  CaseText c = with_load(std::move(s));
  c.indenter = "[indenter]\nshape = \"cone\"\nslope = 0.1\n";
  return c;
}

// ---------------------------------------------------------------------------------------------
// Bad input: one row per class of mistake.

struct BadInput {
  std::string name;
  CaseText text;
  std::string key;        ///< expected InputError::key()
  std::string value;      ///< must appear in what()
  std::string hint = "";  ///< must also appear in what(), if given
};

void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class BadCaseTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadCaseTest, ThrowsInputErrorNamingKeyAndValue) {
  const BadInput& bad = GetParam();
  try {
    read_case_string(bad.text.text());
    FAIL() << "no InputError for:\n" << bad.text.text();
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), bad.key) << error.what();
    const std::string message = error.what();
    EXPECT_NE(message.find(bad.value), std::string::npos) << message;
    if (!bad.hint.empty()) {
      EXPECT_NE(message.find(bad.hint), std::string::npos) << message;
    }
  }
}

const BadInput kBadInputs[] = {
    // structure and types
    {"UnknownTable", with_rest("[loads]\nP_prime = 0.1\n"), "loads", "P_prime",
     "did you mean 'load'"},
    {"UnknownKey", with_lattice("kind = \"hexagonal\"\npich = 0.3\n"), "lattice.pich", "0.3",
     "did you mean 'pitch'"},
    {"UnknownKeyCase", with_load("p_prime = 0.1\n"), "load.p_prime", "0.1", "P_prime"},
    {"UnknownTopLevelKey", with_top("name = \"x\"\n"), "name", "\"x\""},
    {"TableAsValue", with_top("solver = 3\n"), "solver", "3"},
    {"StringForNumber", with_lattice("kind = \"square\"\npitch = \"0.3\"\n"), "lattice.pitch",
     "\"0.3\"", "must be a number"},
    {"FloatForInteger", with_rest("[solver]\nrings = 1.5\n"), "solver.rings", "1.5", "integer"},
    {"WholeFloatForInteger", with_rest("[solver]\nrings = 2.0\n"), "solver.rings",
     "= 2.0:", "integer"},
    {"NumberForBoolean", with_rest("[solver]\nuse_symmetry = 1\n"), "solver.use_symmetry", "1"},
    {"NotANumber", with_lattice("kind = \"square\"\npitch = nan\n"), "lattice.pitch", "nan"},
    {"ParseError", with_rest("[solver\nrings = 1\n"), "<string>", "line"},
    {"MissingMaterial", with_material(""), "material.contact_modulus", "(missing)"},
    // material
    {"ZeroContactModulus", with_material("contact_modulus = 0\n"), "material.contact_modulus", "0",
     "> 0"},
    {"NegativeYoung", with_material("halfspace_E = -1\nhalfspace_nu = 0.3\n"),
     "material.halfspace_E", "-1"},
    {"PoissonAboveHalf", with_material("halfspace_E = 1\nhalfspace_nu = 0.6\n"),
     "material.halfspace_nu", "0.6", "(-1, 0.5]"},
    {"PoissonMinusOne",
     with_material("indenter_E = 1\nindenter_nu = -1\nhalfspace_E = 1\nhalfspace_nu = 0.3\n"),
     "material.indenter_nu", "-1"},
    {"HalfspacePoissonOutOfRange", with_material("contact_modulus = 1\nhalfspace_poisson = 0.7\n"),
     "material.halfspace_poisson", "0.7"},
    {"ElasticIndenterWithoutPoisson",
     with_material("indenter_E = 2\nhalfspace_E = 1\nhalfspace_nu = 0.3\n"), "material.indenter_nu",
     "(missing)"},
    {"BadIndenterModulusWord",
     with_material("indenter_E = \"soft\"\nhalfspace_E = 1\nhalfspace_nu = 0.3\n"),
     "material.indenter_E", "\"soft\""},
    {"PoissonRatioUnderBothNames",
     with_material("contact_modulus = 1\nhalfspace_nu = 0.3\nhalfspace_poisson = 0.3\n"),
     "material.halfspace_poisson", "0.3", "halfspace_nu"},
    {"ModulusTwice", with_material("contact_modulus = 1\nhalfspace_E = 2\n"),
     "material.halfspace_E", "2", "contact_modulus"},
    // lattice
    {"NegativePitch", with_lattice("kind = \"hexagonal\"\npitch = -1\n"), "lattice.pitch", "-1"},
    {"MissingPitch", with_lattice("kind = \"square\"\n"), "lattice.pitch", "(missing)"},
    {"UnknownLatticeKind", with_lattice("kind = \"triangular\"\npitch = 1\n"), "lattice.kind",
     "\"triangular\"", "hexagonal"},
    {"CustomOneVector", with_lattice("kind = \"custom\"\nvectors = [[1.0, 0.0]]\n"),
     "lattice.vectors", "[[1.0, 0.0]]"},
    {"CustomShortVector", with_lattice("kind = \"custom\"\nvectors = [[1.0, 0.0], [1.0]]\n"),
     "lattice.vectors", "[1.0]"},
    {"CustomParallel", with_lattice("kind = \"custom\"\nvectors = [[1.0, 0.0], [-2.0, 0.0]]\n"),
     "lattice.vectors", "[[1.0, 0.0], [-2.0, 0.0]]", "parallel"},
    {"CustomWithPitch",
     with_lattice("kind = \"custom\"\npitch = 1\nvectors = [[1.0, 0.0], [0.0, 1.0]]\n"),
     "lattice.pitch", "1"},
    {"VectorsWithoutCustom", with_lattice("kind = \"square\"\npitch = 1\nvectors = []\n"),
     "lattice.vectors", "[]"},
    // indenter
    {"UnknownShape", with_indenter("shape = \"ellipsoid\"\n"), "indenter.shape", "\"ellipsoid\""},
    {"NegativeRadius", with_indenter("shape = \"sphere\"\nradius = -2\n"), "indenter.radius", "-2"},
    {"ZeroSlope", with_indenter("shape = \"cone\"\nslope = 0\n"), "indenter.slope", "0"},
    {"NegativeCoefficient", with_indenter("shape = \"power\"\ncoefficient = -1\nexponent = 2\n"),
     "indenter.coefficient", "-1"},
    {"ExponentBelowOne", with_indenter("shape = \"power\"\ncoefficient = 1\nexponent = 0.5\n"),
     "indenter.exponent", "0.5", ">= 1"},
    {"KeyOfOtherShape", with_indenter("shape = \"sphere\"\nradius = 1\nslope = 0.1\n"),
     "indenter.slope", "0.1", "sphere"},
    {"TableWithoutFile", with_indenter("shape = \"table\"\n"), "indenter.file", "(missing)"},
    {"MissingProfileFile", with_indenter("shape = \"table\"\nfile = \"no_such_profile.csv\"\n"),
     "indenter.file", "no_such_profile.csv", "cannot open"},
    // load
    {"TwoLoads", with_load("load_per_indenter = 0.1\nnominal_pressure = 0.2\n"),
     "load.nominal_pressure", "0.2", "load.load_per_indenter"},
    {"EmptyLoad", with_load(""), "load", "(empty)"},
    {"NegativeLoad", with_load("load_per_indenter = -1\n"), "load.load_per_indenter", "-1"},
    {"PPrimeWithoutSphere", with_cone_load("P_prime = 0.01\n"), "load.P_prime", "0.01", "sphere"},
    {"PbarPrimeWithoutSphere", with_cone_load("pbar_prime = 0.1\n"), "load.pbar_prime", "0.1"},
    {"ContactRadiusOfFlatPunch",
     [] {
       CaseText c = with_load("contact_radius = 0.05\n");
       c.indenter = "[indenter]\nshape = \"flat\"\nradius = 0.1\n";
       return c;
     }(),
     "load.contact_radius", "0.05", "flat punch"},
    // solver
    {"UnknownMethod", with_rest("[solver]\nmethod = \"fem\"\n"), "solver.method", "\"fem\""},
    {"NegativeRings", with_rest("[solver]\nrings = -1\n"), "solver.rings", "-1"},
    {"OneRadialNode", with_rest("[solver]\nradial_nodes = 1\n"), "solver.radial_nodes", "1"},
    {"ThreeAngularNodes", with_rest("[solver]\nangular_nodes = 3\n"), "solver.angular_nodes", "3"},
    // sweep
    {"SweepRangeAndValues",
     with_rest("[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.01\nto = 0.1\npoints = 5\n"
               "values = [0.1]\n"),
     "sweep.from", "0.01", "values"},
    {"SweepOnePoint",
     with_rest("[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.01\nto = 0.1\n"
               "points = 1\n"),
     "sweep.points", "1"},
    {"SweepLogFromZero",
     with_rest("[sweep]\nquantity = \"load_per_indenter\"\nfrom = 0\nto = 0.1\npoints = 5\n"
               "spacing = \"log\"\n"),
     "sweep.from", "0", "log"},
    {"SweepUnknownSpacing",
     with_rest("[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.01\nto = 0.1\npoints = 5\n"
               "spacing = \"cubic\"\n"),
     "sweep.spacing", "\"cubic\""},
    {"SweepUnknownQuantity",
     with_rest("[sweep]\nquantity = \"force\"\nfrom = 0.01\nto = 0.1\npoints = 5\n"),
     "sweep.quantity", "\"force\""},
    {"SweepPrimedWithoutSphere",
     [] {
       CaseText c = with_rest("[sweep]\nquantity = \"P_prime\"\nvalues = [0.01]\n");
       c.indenter = "[indenter]\nshape = \"cone\"\nslope = 0.1\n";
       return c;
     }(),
     "sweep.quantity", "\"P_prime\"", "sphere"},
    {"SweepNegativeValue",
     with_rest("[sweep]\nquantity = \"pbar_prime\"\nvalues = [0.01, -0.02]\n"), "sweep.values",
     "-0.02"},
    {"SweepMissingTo", with_rest("[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.01\npoints = 3\n"),
     "sweep.to", "(missing)"},
    // [stress]
    {"StressMapGridNotPair", with_rest("[stress]\nmap_grid = [48]\n"), "stress.map_grid", "48",
     "[nx, ny]"},
    {"StressProfilePointNotPair", with_rest("[stress]\nprofile_points = [[0.1, 0.2, 0.3]]\n"),
     "stress.profile_points", "0.3", "[x, y]"},
    {"StressNearRadiusTooSmall", with_rest("[stress]\nnear_radius = 0.1\n"), "stress.near_radius",
     "0.1", "1.5 times"},
    {"StressVolumeDepthsRange", with_rest("[stress]\nvolume_depths = 1\n"), "stress.volume_depths",
     "1", "[2, 4096]"},
    {"StressPoissonRange", with_rest("[stress]\npoisson_ratio = 0.7\n"), "stress.poisson_ratio",
     "0.7", "(-1, 0.5]"},
    {"StressMeanStressUnknown", with_rest("[stress]\nmean_stress = \"plane\"\n"),
     "stress.mean_stress", "\"plane\"", "uniaxial_strain"},
};

INSTANTIATE_TEST_SUITE_P(CaseReader, BadCaseTest, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return info.param.name; });

// ---------------------------------------------------------------------------------------------
// Malformed profile tables, read from a temporary folder.

class TemporaryFolder {
 public:
  TemporaryFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->test_suite_name()) + "_" + test->name();
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = fs::temp_directory_path() / ("pericontact_reader_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name) << content;
  }

 private:
  fs::path path_;
};

std::string table_case(const std::string& file) {
  CaseText c = with_indenter("shape = \"table\"\nfile = \"" + file + "\"\n");
  return c.text();
}

struct BadProfile {
  std::string name;
  std::string csv;
  std::string hint;  ///< must appear in what(), e.g. the line number
};

void PrintTo(const BadProfile& bad, std::ostream* os) { *os << bad.name; }

class BadProfileTest : public ::testing::TestWithParam<BadProfile> {};

TEST_P(BadProfileTest, ThrowsInputErrorNamingTheFileAndRow) {
  const BadProfile& bad = GetParam();
  const TemporaryFolder folder;
  folder.write("profile.csv", bad.csv);
  try {
    read_case_string(table_case("profile.csv"), folder.path().string());
    FAIL() << "no InputError for the profile\n" << bad.csv;
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "indenter.file");
    const std::string message = error.what();
    EXPECT_NE(message.find("profile.csv"), std::string::npos) << message;
    EXPECT_NE(message.find(bad.hint), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    CaseReader, BadProfileTest,
    ::testing::Values(
        BadProfile{"NonNumericCell", "r,f\n0,0\n0.1,0.005\n0.2,abc\n0.3,0.045\n", "line 4"},
        BadProfile{"TooFewRows", "r,f\n0,0\n0.1,0.005\n0.2,0.02\n", "3 data rows"},
        BadProfile{"NotIncreasing", "0,0\n0.1,0.005\n0.1,0.02\n0.3,0.045\n", "row 3"},
        BadProfile{"NotStartingAtZero", "r,f\n0.1,0.005\n0.2,0.02\n0.3,0.045\n0.4,0.08\n", "row 1"},
        BadProfile{"ThreeColumns", "0,0,1\n0.1,0.005,1\n0.2,0.02,1\n0.3,0.045,1\n", "two columns"}),
    [](const auto& info) { return info.param.name; });

// ---------------------------------------------------------------------------------------------
// Good input.

TEST(CaseReader, YoungModuliGiveTheContactModulus) {
  // E* = ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)^-1 = (1 + 1)^-1 for E1 = E2 = 1, nu = 0.
  const Case c = read_case_string(
      with_material("indenter_E = 1\nindenter_nu = 0\nhalfspace_E = 1\nhalfspace_nu = 0\n").text());
  EXPECT_DOUBLE_EQ(c.problem.material.contact_modulus, 0.5);
  EXPECT_DOUBLE_EQ(c.resolved["material"]["contact_modulus"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(c.problem.material.halfspace_nu, 0.0);
}

TEST(CaseReader, OmittedIndenterModulusMeansRigid) {
  // E* = E2 / (1 - nu2^2) = 0.91 / 0.91 for a rigid indenter.
  for (const std::string rigid :
       {"", "indenter_E = \"inf\"\n", "indenter_E = inf\n", "indenter_E = \"rigid\"\n"}) {
    const Case c =
        read_case_string(with_material(rigid + "halfspace_E = 0.91\nhalfspace_nu = 0.3\n").text());
    EXPECT_NEAR(c.problem.material.contact_modulus, 1.0, 1e-14) << rigid;
    EXPECT_EQ(c.resolved["material"]["indenter_E"], "inf") << rigid;
  }
}

TEST(CaseReader, ContactModulusAndDefaults) {
  const Case c = read_case_string(CaseText{}.text());
  EXPECT_DOUBLE_EQ(c.problem.material.contact_modulus, 1.0);
  EXPECT_DOUBLE_EQ(c.problem.material.halfspace_nu, 0.3);  // documented default
  EXPECT_EQ(c.problem.lattice.kind(), "hexagonal");
  EXPECT_DOUBLE_EQ(c.problem.lattice.nearest_distance(), 0.3);
  EXPECT_DOUBLE_EQ(c.resolved["lattice"]["pitch"].get<double>(), 0.3);
  EXPECT_EQ(c.resolved["lattice"]["vectors"].size(), 2u);
  EXPECT_EQ(c.problem.indenter().kind(), ShapeKind::sphere);
  ASSERT_TRUE(c.load.has_value());
  EXPECT_EQ(c.load->spec.kind, LoadKind::load_per_indenter);
  EXPECT_DOUBLE_EQ(c.load->spec.value, 0.0028);
  EXPECT_FALSE(c.sweep.has_value());
  EXPECT_EQ(c.solver.localization.rings, 1);
  EXPECT_EQ(c.solver.localization.radial_nodes, 0);
  EXPECT_TRUE(c.solver.localization.use_symmetry);
  EXPECT_EQ(c.resolved["solver"]["method"], "localization");
  EXPECT_EQ(c.source, "<string>");
}

TEST(CaseReader, LoadMayBeAbsent) {
  CaseText text;
  text.load = "";
  const Case c = read_case_string(text.text());
  EXPECT_FALSE(c.load.has_value());
  EXPECT_TRUE(c.resolved["load"].is_null());
}

TEST(CaseReader, ApproachSweepsTakeApproachesBeforeTheFirstTouch) {
  // delta <= 0 is a valid approach (no contact yet), in [load] and in [sweep] alike.
  CaseText text = with_rest(
      "[solver]\nmethod = \"fft\"\n[sweep]\nquantity = \"approach\"\n"
      "values = [-0.001, 0.0, 0.001]\n");
  const Case c = read_case_string(text.text());
  ASSERT_TRUE(c.sweep.has_value());
  EXPECT_EQ(c.sweep->values, (std::vector<double>{-0.001, 0.0, 0.001}));
  text = with_rest(
      "[solver]\nmethod = \"fft\"\n[sweep]\nquantity = \"approach\"\n"
      "from = -0.001\nto = 0.001\npoints = 3\n");
  EXPECT_DOUBLE_EQ(read_case_string(text.text()).sweep->values[1], 0.0);
}

TEST(CaseReader, PPrimeBecomesTheLoadPerIndenter) {
  // P' = pi P / (2 E* R^2), so P = 2 E* R^2 P' / pi.
  CaseText text = with_load("P_prime = 0.01\n");
  text.material = "[material]\ncontact_modulus = 3.0\n";
  text.indenter = "[indenter]\nshape = \"sphere\"\nradius = 2.0\n";
  const Case c = read_case_string(text.text());
  ASSERT_TRUE(c.load.has_value());
  EXPECT_EQ(c.load->spec.kind, LoadKind::load_per_indenter);
  EXPECT_DOUBLE_EQ(c.load->spec.value, 2.0 * 3.0 * 4.0 * 0.01 / std::numbers::pi);
}

TEST(CaseReader, PbarPrimeBecomesTheNominalPressure) {
  // pbar' = pi pbar / (2 E*), so pbar = 2 E* pbar' / pi.
  CaseText text = with_load("pbar_prime = 0.12\n");
  text.material = "[material]\ncontact_modulus = 2.5\n";
  const Case c = read_case_string(text.text());
  ASSERT_TRUE(c.load.has_value());
  EXPECT_EQ(c.load->spec.kind, LoadKind::nominal_pressure);
  EXPECT_DOUBLE_EQ(c.load->spec.value, 2.0 * 2.5 * 0.12 / std::numbers::pi);
}

TEST(CaseReader, CustomLatticeKeepsItsVectors) {
  const Case c = read_case_string(
      with_lattice("kind = \"custom\"\nvectors = [[2.0, 0.0], [0.0, 1.0]]\n").text());
  EXPECT_EQ(c.problem.lattice.kind(), "custom");
  EXPECT_DOUBLE_EQ(c.problem.lattice.nearest_distance(), 1.0);
  EXPECT_DOUBLE_EQ(c.problem.lattice.cell_area(), 2.0);
}

TEST(CaseReader, LinearSweepIsEvenlySpaced) {
  const Case c = read_case_string(
      with_rest("[sweep]\nquantity = \"pbar_prime\"\nfrom = 0.005\nto = 0.15\npoints = 100\n")
          .text());
  ASSERT_TRUE(c.sweep.has_value());
  const auto& v = c.sweep->values;
  EXPECT_EQ(c.sweep->quantity, LoadQuantity::pbar_prime);
  ASSERT_EQ(v.size(), 100u);
  EXPECT_DOUBLE_EQ(v.front(), 0.005);
  EXPECT_DOUBLE_EQ(v.back(), 0.15);
  const double step = (0.15 - 0.005) / 99.0;
  EXPECT_NEAR(v[1] - v[0], step, 1e-15);
  EXPECT_NEAR(v[57] - v[56], step, 1e-15);
  EXPECT_EQ(c.resolved["sweep"]["spacing"], "linear");
}

TEST(CaseReader, LogSweepIsGeometric) {
  const Case c = read_case_string(
      with_rest("[sweep]\nquantity = \"load_per_indenter\"\nfrom = 1e-4\nto = 1e-2\n"
                "points = 5\nspacing = \"log\"\n")
          .text());
  ASSERT_TRUE(c.sweep.has_value());
  const auto& v = c.sweep->values;
  ASSERT_EQ(v.size(), 5u);
  EXPECT_DOUBLE_EQ(v.front(), 1e-4);
  EXPECT_DOUBLE_EQ(v.back(), 1e-2);
  // Two decades in four steps: every ratio is sqrt(10).
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i] / v[i - 1], std::sqrt(10.0), 1e-12);
}

TEST(CaseReader, SweepValuesAreKeptInOrder) {
  const Case c = read_case_string(
      with_rest("[sweep]\nquantity = \"contact_radius\"\nvalues = [0.05, 0.01, 0.1]\n").text());
  ASSERT_TRUE(c.sweep.has_value());
  EXPECT_EQ(c.sweep->values, (std::vector<double>{0.05, 0.01, 0.1}));
}

TEST(CaseReader, LoadFromKeyConvertsAndChecks) {
  const Case c = read_case_string(CaseText{}.text());
  const LoadSpec spec = load_from_key(c.problem, "pbar_prime", 0.1);
  EXPECT_EQ(spec.kind, LoadKind::nominal_pressure);
  EXPECT_DOUBLE_EQ(spec.value, 0.2 / std::numbers::pi);
  EXPECT_THROW(load_from_key(c.problem, "force", 1.0), InputError);
  EXPECT_THROW(load_from_key(c.problem, "load_per_indenter", 0.0), InputError);
}

TEST(CaseReader, TableProfileIsReadRelativeToTheCase) {
  const TemporaryFolder folder;
  std::string csv = "r,f\n";
  for (int i = 0; i < 20; ++i) {
    const double r = 0.5 * i / 19.0;
    csv += std::to_string(r) + "," + std::to_string(r * r / 2.0) + "\n";
  }
  fs::create_directories(folder.path() / "profiles");
  folder.write("profiles/parabola.csv", csv);
  const Case c = read_case_string(table_case("profiles/parabola.csv"), folder.path().string());
  EXPECT_EQ(c.problem.indenter().kind(), ShapeKind::table);
  EXPECT_NEAR(c.problem.indenter().max_radius(), 0.5, 1e-6);
  EXPECT_NEAR(c.problem.indenter().height(0.25), 0.25 * 0.25 / 2.0, 1e-5);
  EXPECT_EQ(c.resolved["indenter"]["rows"], 20);
}

TEST(CaseReader, ReadsAFileAndNamesIt) {
  const TemporaryFolder folder;
  folder.write("case.toml", CaseText{}.text());
  const std::string path = (folder.path() / "case.toml").string();
  const Case c = read_case_file(path);
  EXPECT_EQ(c.source, path);
  EXPECT_THROW(read_case_file((folder.path() / "missing.toml").string()), InputError);
}

TEST(CaseReader, TheHalfspacePoissonRatioHasOneNameAndTwoOldOnes) {
  // halfspace_nu with either form of the material; halfspace_poisson and stress.poisson_ratio
  // are read as its old names, and the resolved input says halfspace_nu.
  for (const std::string material : {"contact_modulus = 1\nhalfspace_nu = 0.25\n",
                                     "contact_modulus = 1\nhalfspace_poisson = 0.25\n",
                                     "halfspace_E = 1\nhalfspace_nu = 0.25\n"}) {
    const Case c = read_case_string(with_material(material).text());
    EXPECT_DOUBLE_EQ(c.problem.material.halfspace_nu, 0.25) << material;
    EXPECT_DOUBLE_EQ(c.resolved["material"]["halfspace_nu"].get<double>(), 0.25) << material;
    EXPECT_FALSE(c.resolved["material"].contains("halfspace_poisson")) << material;
  }
  CaseText text;
  text.rest = "[stress]\npoisson_ratio = 0.2\n";
  EXPECT_DOUBLE_EQ(read_case_string(text.text()).problem.material.halfspace_nu, 0.2);
}

TEST(CaseReader, LibraryErrorsAreGivenTheCaseFilesKeys) {
  // The options name their fields; in the case file's terms they are keys of their tables.
  const auto key = [](const std::string& field) {
    return in_case_terms(InputError(field, "1", "range")).key();
  };
  EXPECT_EQ(key("rings"), "solver.rings");
  // a bare max_iterations after the reader is the localization method's (the FFT solver's is
  // checked by the reader, which names it solver.fft_max_iterations)
  EXPECT_EQ(key("max_iterations"), "solver.max_iterations");
  EXPECT_EQ(key("points_per_radius"), "solver.points_per_radius");
  EXPECT_EQ(key("volume_depths"), "stress.volume_depths");
  EXPECT_EQ(key("yield_stress"), "stress.yield_stress");
  EXPECT_EQ(key("P_prime"), "load.P_prime");
  EXPECT_EQ(key("lattice.vectors"), "lattice.vectors");  // already the file's key
  EXPECT_EQ(key("basis"), "basis");
  // The reader checks ranges with the options' own rules and names the key it read.
  CaseText text;
  text.rest = "[solver]\nfft_max_iterations = 0\n";
  try {
    read_case_string(text.text());
    FAIL() << "fft_max_iterations = 0 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "solver.fft_max_iterations");
    EXPECT_EQ(error.value(), "0");
  }
}

// The case as tables (the form --set and the Python module change): a key set there reads as
// the same key written in the file; a new [load] quantity replaces the old one; a level is
// reachable by its index; a bad path is refused naming it.
TEST(CaseTables, SetKeyReadsAsTheKeyWrittenInTheFile) {
  CaseText text;
  CaseTables tables = parse_case_tables(text.text());
  set_case_key(tables, "lattice.pitch", parse_case_value("0.2"));
  set_case_key(tables, "load.P_prime", parse_case_value("0.0044"));
  set_case_key(tables, "solver.grid", parse_case_value("[64, 112]"));
  set_case_key(tables, "solver.method", parse_case_value("fft"));  // a bare word: a string
  const Case changed = read_case(tables, ".", "<tables>");
  const Case written =
      read_case_string(with_lattice("kind = \"hexagonal\"\npitch = 0.2\n")
                           .text()
                           .replace(text.text().find("load_per_indenter"), 26, "P_prime = 0.0044") +
                       "[solver]\ngrid = [64, 112]\nmethod = \"fft\"\n");
  EXPECT_DOUBLE_EQ(changed.problem.lattice.nearest_distance(),
                   written.problem.lattice.nearest_distance());
  EXPECT_EQ(changed.load->quantity, LoadQuantity::P_prime);
  EXPECT_DOUBLE_EQ(changed.load->spec.value, written.load->spec.value);
  EXPECT_EQ(changed.solver.fft.nx, 64);
  EXPECT_EQ(changed.solver.fft.ny, 112);
  EXPECT_EQ(changed.solver.method, Method::fft);
  EXPECT_EQ(changed.resolved["lattice"], written.resolved["lattice"]);
}

TEST(CaseTables, LevelsAreReachableByIndex) {
  CaseText text;
  text.rest = "[[level]]\nheight = 0.0\n[[level]]\nheight = -0.01\n";
  CaseTables tables = parse_case_tables(text.text());
  set_case_key(tables, "level[2].height", parse_case_value("-0.02"));
  set_case_key(tables, "level[3].height", parse_case_value("-0.03"));  // the next level: added
  const Case c = read_case(tables, ".", "<tables>");
  ASSERT_EQ(c.problem.basis.size(), 3U);
  EXPECT_DOUBLE_EQ(c.problem.basis[1].height, -0.02);
  EXPECT_DOUBLE_EQ(c.problem.basis[2].height, -0.03);
  try {
    set_case_key(tables, "level[5].height", 0.0);
    FAIL() << "level[5] of 3 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "level[5].height");
  }
  for (const char* bad : {"lattice..pitch", "level[0].height", "level[x].height", ""}) {
    EXPECT_THROW(set_case_key(tables, bad, 1.0), InputError) << bad;
  }
  // A level is a table: a number in its place is refused, naming the element.
  try {
    set_case_key(tables, "level[1]", 5);
    FAIL() << "level[1] = 5 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "level[1]");
  }
}

TEST(CaseTables, AValueOfTheWrongKindIsNamedLikeTheFilesOwn) {
  CaseTables tables = parse_case_tables(CaseText{}.text());
  set_case_key(tables, "lattice.pitch", parse_case_value("abc"));
  try {
    read_case(tables, ".", "<tables>");
    FAIL() << "pitch = \"abc\" accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "lattice.pitch");
    EXPECT_EQ(error.value(), "\"abc\"");
  }
  // Removing a load quantity the case does not give leaves its own.
  set_case_key(tables, "lattice.pitch", 0.3);
  set_case_key(tables, "load.P_prime", nullptr);
  EXPECT_EQ(read_case(tables, ".", "<tables>").load->quantity, LoadQuantity::load_per_indenter);
  set_case_key(tables, "lattice.pitch", nullptr);  // removed: the pitch is required
  try {
    read_case(tables, ".", "<tables>");
    FAIL() << "a lattice without pitch accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "lattice.pitch");
  }
}

// Every shipped example stays valid.
class ExampleTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleTest, Reads) {
  const std::string path = std::string(PERICONTACT_SOURCE_DIR) + "/examples/" + GetParam();
  EXPECT_NO_THROW(read_case_file(path)) << path;
}

INSTANTIATE_TEST_SUITE_P(CaseReader, ExampleTest,
                         ::testing::Values("hertz_isolated.toml", "seed_fig4.toml",
                                           "seed_fig5_sweep.toml", "cone_square.toml",
                                           "flat_punch.toml", "table_profile.toml",
                                           "stress_fig7.toml", "stress_fig8.toml"),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           return name;
                         });

}  // namespace
}  // namespace pericontact
