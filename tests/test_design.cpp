/// Design studies: the search finds what brute force finds. On functions whose answers are known
/// in closed form (the sine's level crossings, a model that ends at a known value), the roots,
/// the intervals, the model's end and the closest point; on a case, the answers agree with a
/// dense scan of single solves and meet their targets when solved again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/io/case_design.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/numerics/roots.hpp"
#include "pericontact/study/design.hpp"
#include "pericontact/study/solve.hpp"

namespace {

namespace pc = pericontact;
constexpr double kPi = std::numbers::pi;

/// An evaluator of functions of x: one value per target; beyond `limit` the model "ends".
pc::DesignEvaluator functions(std::vector<double (*)(double)> fs, double limit = 1e300) {
  return [fs, limit](double x) {
    pc::DesignPoint p;
    if (x > limit) {
      p.status = "beyond_model";
      return p;
    }
    for (auto* f : fs) p.values.push_back(f(x));
    return p;
  };
}

double sine(double x) { return std::sin(x); }
double line(double x) { return x; }

pc::DesignTarget target(const std::string& text) { return pc::parse_design_target(text); }

TEST(BrentRoot, FindsTheRootToTheTolerance) {
  // cos x = x at 0.7390851332151607 (the Dottie number)
  const auto f = [](double x) { return std::cos(x) - x; };
  const pc::Root r = pc::brent_root(f, 0.0, 1.0, f(0.0), f(1.0), 1e-14);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 0.7390851332151607, 1e-13);
  EXPECT_LT(r.evaluations, 12);  // superlinear: bisection would take 47
}

TEST(DesignSolve, TheRootsOfAnEqualityAreTheLevelCrossings) {
  // sin x = 0.5 on [0, 10]: pi/6, 5 pi/6, 13 pi/6, 17 pi/6.
  const pc::DesignResult r =
      pc::design_solve(functions({sine}), {}, 0.0, 10.0, {target("contact_radius=0.5")});
  ASSERT_TRUE(r.met);
  const std::vector<double> expected = {kPi / 6, 5 * kPi / 6, 13 * kPi / 6, 17 * kPi / 6};
  ASSERT_EQ(r.roots.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(r.roots[k], expected[k], 1e-6);
}

TEST(DesignSolve, AnInequalityHoldsOnSeveralIntervals) {
  // sin x <= 0.5 on [0, 10]: [0, pi/6], [5 pi/6, 13 pi/6], [17 pi/6, 10].
  const pc::DesignResult r =
      pc::design_solve(functions({sine}), {}, 0.0, 10.0, {target("max_pressure<=0.5")});
  ASSERT_TRUE(r.met);
  ASSERT_EQ(r.feasible.size(), 3U);
  EXPECT_EQ(r.feasible[0].from, 0.0);
  EXPECT_EQ(r.feasible[0].from_kind, pc::DesignBound::range);
  EXPECT_NEAR(r.feasible[0].to, kPi / 6, 1e-6);
  EXPECT_EQ(r.feasible[0].to_kind, pc::DesignBound::target);
  EXPECT_NEAR(r.feasible[1].from, 5 * kPi / 6, 1e-6);
  EXPECT_NEAR(r.feasible[1].to, 13 * kPi / 6, 1e-6);
  EXPECT_NEAR(r.feasible[2].from, 17 * kPi / 6, 1e-6);
  EXPECT_EQ(r.feasible[2].to, 10.0);
}

TEST(DesignSolve, SeveralTargetsGiveTheIntersection) {
  // sin x >= 0 and x >= 2 on [0, 10]: [2, pi] and [2 pi, 3 pi].
  const pc::DesignResult r = pc::design_solve(functions({sine, line}), {}, 0.0, 10.0,
                                              {target("max_pressure>=0"), target("a_over_l>=2")});
  ASSERT_TRUE(r.met);
  ASSERT_EQ(r.feasible.size(), 2U);
  EXPECT_NEAR(r.feasible[0].from, 2.0, 1e-6);
  EXPECT_EQ(r.feasible[0].from_target, 1);  // the second target's boundary
  EXPECT_NEAR(r.feasible[0].to, kPi, 1e-6);
  EXPECT_EQ(r.feasible[0].to_target, 0);
  EXPECT_NEAR(r.feasible[1].from, 2 * kPi, 1e-6);
  EXPECT_NEAR(r.feasible[1].to, 3 * kPi, 1e-6);
}

TEST(DesignSolve, WhereTheModelEndsIsAnEndOfItsOwnAndNotANoSolution) {
  // x <= 9 on [0, 10], but the model ends at 7.3: met on [0, 7.3], the rest beyond the model.
  const pc::DesignResult r =
      pc::design_solve(functions({line}, 7.3), {}, 0.0, 10.0, {target("a_over_l<=9")});
  ASSERT_TRUE(r.met);
  ASSERT_EQ(r.feasible.size(), 1U);
  EXPECT_EQ(r.feasible[0].to_kind, pc::DesignBound::model_limit);
  EXPECT_NEAR(r.feasible[0].to, 7.3, 1e-4 * 10.0);
  EXPECT_LE(r.feasible[0].to, 7.3);  // the last point where the model holds
  ASSERT_EQ(r.beyond_model.size(), 1U);
  EXPECT_NEAR(r.beyond_model[0].from, 7.3, 1e-4 * 10.0);
  EXPECT_EQ(r.beyond_model[0].to, 10.0);
}

TEST(DesignSolve, NotMetGivesTheClosestPoint) {
  // sin x >= 1.2 never holds: the closest is where sin x = 1 (pi/2 or 5 pi/2 among the samples
  // and refinements: the violation is (1.2 - max sin) / 1.2 >= 1/6).
  const pc::DesignResult r =
      pc::design_solve(functions({sine}), {}, 0.0, 10.0, {target("max_pressure>=1.2")});
  EXPECT_FALSE(r.met);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_GE(r.best_violation, 0.2 / 1.2 - 1e-12);
  EXPECT_LT(r.best_violation, 0.2 / 1.2 + 0.01);  // the samples are 10/32 apart
  EXPECT_NEAR(std::sin(r.best->x), 1.0, 0.02);
}

TEST(DesignSolve, TheAnswerIsCheckedByTheSecondMethod) {
  // The "exact" method is 1 % above the fast one: every check reports -1/1.01 of it.
  const pc::DesignEvaluator exact = [](double x) {
    pc::DesignPoint p;
    p.values = {1.01 * x};
    return p;
  };
  const pc::DesignResult r =
      pc::design_solve(functions({line}), exact, 0.0, 10.0, {target("a_over_l=4")});
  ASSERT_EQ(r.roots.size(), 1U);
  ASSERT_EQ(r.checks.size(), 1U);
  EXPECT_NEAR(r.checks[0].exact.values[0], 4.04, 1e-6);
  EXPECT_NEAR(r.checks[0].difference[0], (4.0 - 4.04) / 4.04, 1e-6);
}

TEST(DesignSolve, ABoundaryWhereTheMethodGivesNoResultIsNotAnAnswer) {
  // x = 0.51 lies where the method fails (0.505 < x < 0.515): no root is claimed there, and
  // the note says which boundary is unresolved.
  const pc::DesignEvaluator gap = [](double x) {
    pc::DesignPoint p;
    if (x > 0.505 && x < 0.515) {
      p.status = "not_converged";
      return p;
    }
    p.values = {x};
    return p;
  };
  const pc::DesignResult r = pc::design_solve(gap, {}, 0.0, 1.0, {target("a_over_l=0.51")});
  EXPECT_TRUE(r.roots.empty());
  EXPECT_FALSE(r.met);
  EXPECT_NE(r.note.find("not resolved"), std::string::npos) << r.note;
}

TEST(DesignSolve, TheClosestPointHasAResult) {
  // A result missing (NaN) below x = 5 is no "0 % off": the closest point is x = 10 (x >= 20
  // is 50 % off there).
  const pc::DesignEvaluator partly = [](double x) {
    pc::DesignPoint p;
    p.values = {x < 5.0 ? std::nan("") : x};
    return p;
  };
  const pc::DesignResult r = pc::design_solve(partly, {}, 0.0, 10.0, {target("a_over_l>=20")});
  EXPECT_FALSE(r.met);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_EQ(r.best->x, 10.0);
  EXPECT_NEAR(r.best_violation, 0.5, 1e-12);
}

TEST(DesignSolve, BadQuestionsAreRefusedNamingTheOption) {
  EXPECT_THROW(pc::design_solve(functions({line}), {}, 1.0, 1.0, {target("a_over_l=1")}),
               pc::InputError);
  EXPECT_THROW(pc::design_solve(functions({line}), {}, 0.0, 1.0, {}), pc::InputError);
  try {
    pc::parse_design_target("max_presure<=3");
    FAIL();
  } catch (const pc::InputError& e) {
    EXPECT_EQ(e.key(), "--target");
    EXPECT_NE(std::string(e.what()).find("max_pressure"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pc::parse_design_target("max_pressure<3"), pc::InputError);
  EXPECT_THROW(pc::parse_design_target("max_pressure<=abc"), pc::InputError);
  EXPECT_NO_THROW(pc::parse_design_target("levels[2].contact_radius >= 0.1"));
  EXPECT_THROW(pc::parse_design_axis("lattice.pitch=5,1,3"), pc::InputError);  // not increasing
}

const char* const kSteel =
    "[material]\nindenter_E = 210000.0\nindenter_nu = 0.3\nhalfspace_E = 210000.0\n"
    "halfspace_nu = 0.3\n[lattice]\nkind = \"hexagonal\"\npitch = 20.0\n"
    "[indenter]\nshape = \"sphere\"\nradius = 50.0\n[load]\nnominal_pressure = 20.0\n";

TEST(CaseDesign, TheAnswerIsWhatADenseScanOfSolvesFinds) {
  // The steel texture: peak <= 1.2 GPa and area >= 3 % over pitches 5 ... 40 um. A scan of 701
  // single solves brackets each end of the feasible set; the design's ends lie in the brackets
  // and, solved again, meet their targets to the root's tolerance.
  const pc::CaseTables tables = pc::parse_case_tables(kSteel);
  const std::vector<pc::DesignTarget> targets = {target("max_pressure<=1200"),
                                                 target("contact_area_fraction>=0.03")};
  const pc::CaseDesign d =
      pc::design_case(tables, ".", "<steel>", "lattice.pitch", 5.0, 40.0, targets);
  ASSERT_TRUE(d.result.met);
  ASSERT_EQ(d.result.feasible.size(), 1U);
  const auto solve_at = [&](double pitch) {
    pc::CaseTables t = tables;
    pc::set_case_key(t, "lattice.pitch", pc::CaseTables(pitch));
    const pc::Case input = pc::read_case(t, ".", "<steel>");
    return pc::solve(input.problem, input.load->spec, input.solver);
  };
  double first = NAN, last = NAN;
  const int n = 701;
  for (int i = 0; i < n; ++i) {
    const double pitch = 5.0 + 35.0 * i / (n - 1);
    const pc::Solution s = solve_at(pitch);
    if (s.max_pressure <= 1200.0 && s.contact_area_fraction >= 0.03) {
      if (std::isnan(first)) first = pitch;
      last = pitch;
    }
  }
  const double step = 35.0 / (n - 1);
  EXPECT_NEAR(d.result.feasible[0].from, first, step);
  EXPECT_NEAR(d.result.feasible[0].to, last, step);
  EXPECT_GE(d.result.feasible[0].to, last);  // the scan's last feasible pitch lies inside
  EXPECT_LT(d.result.feasible[0].to, last + step);
  EXPECT_EQ(d.result.feasible[0].to_target, 1);  // the area's boundary
  // the root to 1e-7 of the range (3.5e-6 um of pitch) moves the area by about 3e-8
  EXPECT_NEAR(solve_at(d.result.feasible[0].to).contact_area_fraction, 0.03, 1e-6);
  // The exact method's check at that end: both methods' values, within the method agreement
  // of a sparse array (a/l about 0.1 here: 0.1 %).
  ASSERT_FALSE(d.result.checks.empty());
  EXPECT_LT(std::fabs(d.result.checks[0].difference[1]), 1e-3);
}

TEST(CaseDesign, AMapIsTheSolvesAtItsPoints) {
  const pc::CaseTables tables = pc::parse_case_tables(kSteel);
  const pc::DesignAxis pitch = pc::parse_design_axis("lattice.pitch=5:40:4");
  const pc::DesignAxis load = pc::parse_design_axis("load.nominal_pressure=1,20,50");
  const pc::DesignMap map =
      pc::design_map(tables, ".", "<steel>", pitch, load, {target("max_pressure<=1200")});
  ASSERT_EQ(map.status.size(), 12U);
  const auto column = static_cast<std::size_t>(
      std::find(map.results.begin(), map.results.end(), "max_pressure") - map.results.begin());
  ASSERT_LT(column, map.results.size());
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      pc::CaseTables t = tables;
      pc::set_case_key(t, "lattice.pitch", pc::CaseTables(pitch.values[i]));
      pc::set_case_key(t, "load.nominal_pressure", pc::CaseTables(load.values[j]));
      const pc::Case input = pc::read_case(t, ".", "<steel>");
      const pc::Solution s = pc::solve(input.problem, input.load->spec, input.solver);
      EXPECT_NEAR(map.at(column, i, j), s.max_pressure, 1e-9 * s.max_pressure);
      EXPECT_EQ(map.feasible[i * 3 + j], s.max_pressure <= 1200.0);
    }
}

}  // namespace
