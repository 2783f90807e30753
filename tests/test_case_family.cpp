/// Families of cases from --set settings: every run is the case its label says, so that a
/// family cannot compute one case under several names, and nothing runs before every key and
/// the size of the family are checked.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/io/case_family.hpp"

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
