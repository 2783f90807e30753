/// Indenters at several heights (the seed's section 3), checked against what must hold whatever
/// the discretisation: the limits in which the problem is a single-level one (equal heights: the
/// combined lattice; lower levels far below: the highest sublattice alone), equilibrium, the
/// entry load against solves just below and above it, the independent-asperity model in closed
/// form, the two methods against each other, and the seed's Fig. 6 statement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/geometry/independent_asperities.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/numerics/quadrature.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/entry_loads.hpp"
#include "pericontact/study/solve.hpp"

namespace {

using namespace pericontact;

const Material kMaterial = Material::from_contact_modulus(1.0);

/// The seed's Fig. 2a on the hexagonal lattice of pitch l: three sublattices interleaved.
Problem fig2a(double l, double h2, double h3, const Indenter& indenter = Indenter::sphere(1.0)) {
  const Vec2 third{0.5 * l, 0.5 * l / std::sqrt(3.0)};
  return {kMaterial, Lattice::hexagonal(l),
          std::vector<Site>{Site{{0.0, 0.0}, indenter, 0.0}, Site{third, indenter, h2},
                            Site{{2.0 * third[0], 2.0 * third[1]}, indenter, h3}}};
}

/// The seed's Fig. 6 case at l' = 1 (the seed gives no l'): (h1 - h2)/R = 0.014,
/// (h1 - h3)/R = 0.037, P' = 0.059 on one indenter of each level.
const Problem kFig6 = fig2a(1.0, -0.014, -0.037);
LoadSpec fig6_load() { return to_load(kFig6, LoadQuantity::P_prime, 0.059); }

SolverOptions method(Method m, int rings = 1, FarField far = FarField::automatic) {
  SolverOptions options;
  options.method = m;
  options.localization.rings = rings;
  options.localization.far_field = far;
  return options;
}

/// int p dA over level m's spot from the Nyström interpolant on an independent polar grid.
double integrate_level(const LevelSolution& level) {
  const double a = level.contact_radius;
  const GaussLegendre rule(40, 0.0, 0.5 * M_PI);
  const int nt = 90;
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i)
    for (int k = 0; k < nt; ++k) {
      const double t = rule.nodes[i], theta = 2.0 * M_PI * (k + 0.37) / nt;
      sum += rule.weights[i] * a * a * std::sin(t) * std::cos(t) * (2.0 * M_PI / nt) *
             level.pressure(a * std::sin(t), theta);
    }
  return sum;
}

}  // namespace

TEST(MultiLevel, LevelsFarBelowLeaveTheHighestSublatticeAlone) {
  // Levels 2 and 3 one radius below never touch at this load: level 1's sublattice carries all
  // of it. Its exact neighbours are those of the combined arrangement: rings = 2 reaches its
  // own first shell (six at l) and so is the single-level problem with rings = 1, and rings = 1
  // (the empty spots at l / sqrt 3 only) the nominal-pressure model, rings = 0.
  const double l = 0.5;
  const Problem levels = fig2a(l, -1.0, -1.0);
  const Problem single(kMaterial, Lattice::hexagonal(l), Indenter::sphere(1.0));
  const LoadSpec load{LoadKind::nominal_pressure, 0.08};
  for (const FarField far : {FarField::nominal, FarField::lattice})
    for (const auto [multi_rings, single_rings] : {std::pair{1, 0}, std::pair{2, 1}}) {
      SolverOptions options = method(Method::localization, multi_rings, far);
      options.entry_loads = false;  // the lower levels do not enter within the model
      const Solution m = solve(levels, load, options);
      // The lattice far field reaches far_radius nearest indenter distances: l / sqrt 3 with
      // the levels, l without; the same circle of point loads for both.
      SolverOptions alone = method(Method::localization, single_rings, far);
      alone.localization.far_radius = options.localization.far_radius / std::sqrt(3.0);
      const Solution s = solve(single, load, alone);
      ASSERT_TRUE(m.converged());
      EXPECT_TRUE(m.sites[0].in_contact);
      EXPECT_FALSE(m.sites[1].in_contact);
      EXPECT_FALSE(m.sites[2].in_contact);
      // the same equations solved on other node orbits: measured 1e-11 apart
      EXPECT_NEAR(m.sites[0].contact_radius, s.contact_radius, 1e-8 * s.contact_radius);
      EXPECT_NEAR(m.sites[0].load_per_indenter, s.load_per_indenter, 1e-9 * s.load_per_indenter);
      EXPECT_NEAR(m.sites[0].max_pressure, s.max_pressure, 1e-8 * s.max_pressure);
      // the gap at the lower apexes: about their depth less the approach of the highest
      ASSERT_TRUE(m.sites[1].gap.has_value());
      EXPECT_GT(*m.sites[1].gap, 0.9);
      EXPECT_LT(*m.sites[1].gap, 1.0);
    }
  // The FFT method: the lower levels' surfaces lie below level 1's everywhere, so the height
  // map and the solution are the single-level ones to the last bit.
  SolverOptions fft = method(Method::fft);
  fft.fft.nx = 64;
  fft.fft.ny = 110;
  fft.entry_loads = false;
  const Solution f = solve(levels, load, fft);
  const Solution g = solve(single, load, fft);
  EXPECT_EQ(f.sites[0].contact_radius, g.contact_radius);
  EXPECT_EQ(f.max_pressure, g.max_pressure);
  EXPECT_EQ(f.sites[1].spots, 0);
  EXPECT_EQ(f.sites[2].spots, 0);
}

TEST(MultiLevel, EquilibriumOfEveryLevel) {
  // sum_m N P_m = pbar, and each level's P_m is the integral of its pressure.
  for (const FarField far : {FarField::nominal, FarField::lattice})
    for (const int rings : {1, 3}) {
      const MultiLevelSolver solver(kFig6, [&] {
        LocalizationOptions o;
        o.rings = rings;
        o.far_field = far;
        return o;
      }());
      const MultiLevelSolution s = solver.solve(fig6_load());
      const double pbar = fig6_load().value;
      double total = 0.0;
      for (const LevelSolution& level : s.levels) {
        ASSERT_TRUE(level.in_contact);
        total += level.load_per_indenter;
        // the interpolant on another grid against the nodes' sum: measured 4e-8
        EXPECT_NEAR(integrate_level(level), level.load_per_indenter,
                    2e-5 * level.load_per_indenter);
      }
      EXPECT_NEAR(total * kFig6.lattice.density(), pbar, 1e-9 * pbar);  // met to 1e-10
      EXPECT_NEAR(s.nominal_pressure, pbar, 1e-9 * pbar);
      // A_m from (3.3): pbar pi A_m^2 is the load inside it: of the 6 n exact spots and the own
      // (nominal), or of every spot out to the far radius (lattice), 16 l / sqrt 3
      for (std::size_t m = 0; m < s.levels.size(); ++m) {
        const double inside = pbar * M_PI * s.levels[m].outer_radius * s.levels[m].outer_radius;
        EXPECT_GT(inside, s.levels[m].load_per_indenter);
        if (far == FarField::nominal) {
          EXPECT_LT(inside, s.load_per_cell * (1.0 + 6.0 * rings));
        } else {
          EXPECT_NEAR(s.levels[m].outer_radius / (16.0 / std::sqrt(3.0)), 1.0, 0.02);
        }
      }
    }
}

TEST(MultiLevel, EntryLoadAgainstSolvesJustBelowAndAbove) {
  const EntryLoads entry = entry_loads(kFig6, method(Method::localization));
  ASSERT_EQ(entry.nominal_pressure.size(), 3u);
  EXPECT_EQ(entry.nominal_pressure[0], 0.0);
  // the lower level enters later
  EXPECT_GT(entry.nominal_pressure[2], entry.nominal_pressure[1]);
  for (const std::size_t m : {1u, 2u}) {
    const double pbar = entry.nominal_pressure[m];
    const Solution below = solve(kFig6, {LoadKind::nominal_pressure, pbar * (1.0 - 1e-4)},
                                 method(Method::localization));
    const Solution above = solve(kFig6, {LoadKind::nominal_pressure, pbar * (1.0 + 1e-4)},
                                 method(Method::localization));
    EXPECT_FALSE(below.sites[m].in_contact) << "level " << m + 1;
    ASSERT_TRUE(below.sites[m].gap.has_value());
    EXPECT_GT(*below.sites[m].gap, 0.0);
    EXPECT_TRUE(above.sites[m].in_contact) << "level " << m + 1;
    EXPECT_GT(above.sites[m].contact_radius, 0.0);
  }
  // The FFT method: its entry load against full FFT solves 2 % below (no spot of the level)
  // and 2 % above (the level's spots are there), on one grid of 1/128 of the pitch.
  SolverOptions fft = method(Method::fft);
  fft.fft.nx = 128;
  fft.fft.ny = 222;
  const EntryLoads exact = entry_loads(kFig6, fft);
  fft.entry_loads = false;
  fft.fft.error_estimate = false;
  for (const std::size_t m : {1u, 2u}) {
    // the two methods' entry loads: measured 0.07 % (level 2) and 0.01 % (level 3) apart
    EXPECT_NEAR(exact.nominal_pressure[m] / entry.nominal_pressure[m], 1.0, 1e-3);
    const double pbar = exact.nominal_pressure[m];
    const Solution below = solve(kFig6, {LoadKind::nominal_pressure, 0.98 * pbar}, fft);
    const Solution above = solve(kFig6, {LoadKind::nominal_pressure, 1.02 * pbar}, fft);
    EXPECT_EQ(below.sites[m].spots, 0) << "level " << m + 1;
    EXPECT_GT(above.sites[m].spots, 0) << "level " << m + 1;
  }
}

TEST(MultiLevel, IndependentAsperitiesInClosedForm) {
  // Spheres under one approach delta: P_m = (4/3) E* sqrt(R) (delta - d_m)^(3/2), and level m
  // enters at delta = d_m, where pbar = N sum_j (4/3) E* sqrt(R) (d_m - d_j)^(3/2).
  const double depths[] = {0.0, 0.014, 0.037};
  const double N = kFig6.lattice.density();
  const auto pbar_at = [&](double delta) {
    double total = 0.0;
    for (const double d : depths)
      if (delta > d) total += 4.0 / 3.0 * std::pow(delta - d, 1.5);
    return N * total;
  };
  const double pbar = 0.05;
  const IndependentAsperities model = independent_asperities(kFig6, pbar);
  EXPECT_NEAR(pbar_at(model.approach), pbar, 1e-12);
  for (std::size_t m = 0; m < 3; ++m) {
    const IndependentLevel& level = model.levels[m];
    EXPECT_NEAR(level.entry_nominal_pressure, pbar_at(depths[m]), 1e-12);
    EXPECT_NEAR(level.penetration, model.approach - depths[m], 1e-13);
    ASSERT_TRUE(level.in_contact);
    EXPECT_NEAR(level.contact_radius, std::sqrt(level.penetration), 1e-12);  // Hertz a^2 = R d
    EXPECT_NEAR(level.load_per_indenter, 4.0 / 3.0 * std::pow(level.penetration, 1.5), 1e-12);
  }
}

TEST(MultiLevel, TheTwoMethodsAgreeLevelByLevel) {
  // The seed's Fig. 6 case: every level touches at l' = 1. The localization method's error for
  // unequal levels, measured against the FFT method (its grid converged to 0.3 %), rings = 1 and
  // the default (lattice) far field: radius +0.05, -0.30, +0.25 %; load +0.19, -0.45, +0.56 %;
  // peak +2.8, +4.3, +1.2 % (levels 1, 2, 3). The peak is the centre pressure's direction
  // spread (as for one level, docs/validation.md).
  SolverOptions fft = method(Method::fft);
  fft.entry_loads = false;
  const Solution f = solve(kFig6, fig6_load(), fft);
  const Solution l = solve(kFig6, fig6_load(), method(Method::localization));
  const double radius_tolerance[] = {0.006, 0.006, 0.006};
  const double load_tolerance[] = {0.01, 0.01, 0.01};
  const double peak_tolerance[] = {0.04, 0.06, 0.02};
  double total = 0.0;
  for (std::size_t m = 0; m < 3; ++m) {
    ASSERT_TRUE(l.sites[m].in_contact && f.sites[m].in_contact);
    EXPECT_NEAR(l.sites[m].contact_radius / f.sites[m].contact_radius, 1.0, radius_tolerance[m]);
    EXPECT_NEAR(l.sites[m].load_per_indenter / f.sites[m].load_per_indenter, 1.0,
                load_tolerance[m]);
    EXPECT_NEAR(l.sites[m].max_pressure / f.sites[m].max_pressure, 1.0, peak_tolerance[m]);
    total += l.sites[m].load_per_indenter;
  }
  // both carry the load given
  EXPECT_NEAR(total, l.load_per_cell, 1e-9 * total);
  EXPECT_NEAR(f.nominal_pressure / fig6_load().value, 1.0, 1e-6);
}

TEST(MultiLevel, TheLatticeFarFieldConvergesWhereTheNominalOneDoesNot) {
  // Level 3's load on the Fig. 6 case against the FFT method, rings 1 ... 6. The nominal far
  // field: -2.5, -14.9, +9.0, -5.5, -7.3 % (rings 1, 2, 3, 4, 6), no convergence; the lattice
  // far field: +0.6, +3.2, +2.4, +1.8, +2.5 %, closer at every ring count.
  SolverOptions fft = method(Method::fft);
  fft.entry_loads = false;
  fft.fft.nx = 320;
  fft.fft.ny = 554;
  const Solution exact = solve(kFig6, fig6_load(), fft);
  std::vector<double> lattice;
  for (const int rings : {1, 2, 3, 4, 6}) {
    const auto error = [&](FarField far) {
      const LocalizationMethod solver(kFig6, method(Method::localization, rings, far).localization);
      const Solution s = solver.solve(fig6_load());
      return relative_difference(s.sites[2].load_per_indenter, exact.sites[2].load_per_indenter);
    };
    const double nominal = error(FarField::nominal), with_lattice = error(FarField::lattice);
    EXPECT_LT(std::abs(with_lattice), std::abs(nominal)) << "rings = " << rings;
    EXPECT_LT(std::abs(with_lattice), 0.04) << "rings = " << rings;
    lattice.push_back(with_lattice);
  }
  // from rings = 2 on, the lattice far field's answer moves by less than 1.5 % (measured 1.4 %)
  const auto [lo, hi] = std::minmax_element(lattice.begin() + 1, lattice.end());
  EXPECT_LT(*hi - *lo, 0.015);
}

TEST(MultiLevel, EntryLoadsOfTheLatticeFarFieldMatchTheExactOnes) {
  // With the lattice far field (the default for several levels) the localization method's
  // entry loads are within 0.1 % of the FFT method's (measured: -0.07 % and -0.01 %).
  const EntryLoads local = entry_loads(kFig6, method(Method::localization));
  const EntryLoads exact = entry_loads(kFig6, method(Method::fft));
  for (const std::size_t m : {1u, 2u})
    EXPECT_NEAR(local.nominal_pressure[m] / exact.nominal_pressure[m], 1.0, 1e-3);
}

TEST(MultiLevel, TheLowerTheLevelTheFartherFromHertz) {
  // The seed's remark on Fig. 6: the lower the indenter, the more its contact radius differs
  // from Hertz's at its own load. By both methods (localization: 3.7, 4.6, 5.0 %).
  for (const Method m : {Method::localization, Method::fft}) {
    SolverOptions options = method(m);
    options.entry_loads = false;
    const Solution s = solve(kFig6, fig6_load(), options);
    double previous = 0.0;
    for (const SiteSolution& site : s.sites) {
      const double difference = site.relative_difference.contact_radius;  // Hertz over periodic
      EXPECT_GT(difference, previous) << to_string(m) << ", level " << site.site + 1;
      previous = difference;
    }
  }
}

TEST(MultiLevel, ASquareCheckerboardOfEqualHeightsIsTheTurnedSquareLattice) {
  // Two levels on a square lattice of pitch l, the second at the cell centre: with equal
  // heights, the square lattice of pitch l / sqrt 2 turned by 45 degrees.
  const Indenter sphere = Indenter::sphere(1.0);
  const double l = 1.0;
  const Problem board(
      kMaterial, Lattice::square(l),
      std::vector<Site>{Site{{0.0, 0.0}, sphere, 0.0}, Site{{0.5 * l, 0.5 * l}, sphere, 0.0}});
  const Problem turned(kMaterial, Lattice::custom({0.5 * l, 0.5 * l}, {-0.5 * l, 0.5 * l}), sphere);
  const LoadSpec load{LoadKind::nominal_pressure, 0.03};
  for (const FarField far : {FarField::nominal, FarField::lattice})
    for (const int rings : {1, 2}) {
      const Solution a = solve(board, load, method(Method::localization, rings, far));
      const Solution b = solve(turned, load, method(Method::localization, rings, far));
      // measured 7e-13 apart
      EXPECT_NEAR(a.sites[0].contact_radius, b.contact_radius, 1e-8 * b.contact_radius);
      EXPECT_NEAR(a.sites[1].contact_radius, b.contact_radius, 1e-8 * b.contact_radius);
      EXPECT_NEAR(a.max_pressure, b.max_pressure, 1e-8 * b.max_pressure);
    }
}

namespace {

/// A case with the given lattice kind and [[level]] tables.
std::string levels_case(const std::string& kind, const std::string& levels,
                        const std::string& load = "nominal_pressure = 0.01") {
  return "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"" + kind +
         "\"\npitch = 1.0\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n" + levels + "[load]\n" +
         load + "\n";
}

std::string error_key(const std::string& text) {
  try {
    read_case_string(text);
  } catch (const InputError& error) {
    return error.key();
  }
  return "(no error)";
}

}  // namespace

TEST(MultiLevel, LevelsInTheCaseFile) {
  const Case c = read_case_string(levels_case(
      "hexagonal", "[[level]]\nheight = 0.0\n[[level]]\nheight = -0.014\nradius = 2.0\n"));
  ASSERT_EQ(c.problem.basis.size(), 2u);
  EXPECT_EQ(c.problem.basis[1].height, -0.014);
  EXPECT_EQ(c.problem.basis[1].indenter.radius(), 2.0);  // overrides [indenter]
  EXPECT_EQ(c.problem.basis[0].indenter.radius(), 1.0);
  // Fig. 2a: the second level a third of the way along a1 + a2
  EXPECT_NEAR(c.problem.basis[1].position[0], 0.5, 1e-15);
  EXPECT_NEAR(c.problem.basis[1].position[1], 0.5 / std::sqrt(3.0), 1e-15);
  // P' with several levels is the load per cell: P' = pi P_cell / (2 E* R^2)
  const Case p = read_case_string(
      levels_case("hexagonal", "[[level]]\n[[level]]\nheight = -0.01\n", "P_prime = 0.059"));
  const double cell = p.problem.lattice.cell_area();
  EXPECT_NEAR(p.load->spec.value * cell, 2.0 * 0.059 / M_PI, 1e-15);
  const Case q = read_case_string(
      levels_case("hexagonal", "[[level]]\n[[level]]\nheight = -0.01\n", "load_per_cell = 0.02"));
  EXPECT_NEAR(q.load->spec.value * cell, 0.02, 1e-15);
}

TEST(MultiLevel, BadLevelInputNamesTheKey) {
  // four levels on a hexagonal lattice: no default arrangement
  EXPECT_EQ(error_key(levels_case("hexagonal", "[[level]]\n[[level]]\n[[level]]\n[[level]]\n")),
            "level[2].offset");
  // three on a square lattice
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\n[[level]]\n[[level]]\n")),
            "level[2].offset");
  // one offset given, another missing
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\noffset = [0, 0]\n[[level]]\n")),
            "level[2].offset");
  // two levels at one position (one lattice vector apart)
  EXPECT_EQ(error_key(levels_case("square",
                                  "[[level]]\noffset = [0, 0]\n[[level]]\noffset = [1.0, 0]\n")),
            "level[2].offset");
  // an unknown key, a bad offset, a bad height, a key the shape does not use, a bad radius
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\nhieght = 0\n")), "level[1].hieght");
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\noffset = [0]\n")), "level[1].offset");
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\nheight = \"low\"\n")), "level[1].height");
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\nslope = 0.2\n")), "level[1].slope");
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\nradius = -1\n")), "level[1].radius");
  // [level] as a table, not an array of tables
  EXPECT_EQ(error_key(levels_case("square", "[level]\nheight = 0\n")), "level");
  // a prescribed contact radius does not load several levels
  EXPECT_EQ(error_key(levels_case("hexagonal", "[[level]]\n[[level]]\nheight = -0.01\n",
                                  "contact_radius = 0.1")),
            "load.contact_radius");
  // the far field's keys
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\n") + "[solver]\nfar_field = \"latice\"\n"),
            "solver.far_field");
  EXPECT_EQ(error_key(levels_case("square", "[[level]]\n") + "[solver]\nfar_radius = 1.0\n"),
            "solver.far_radius");
  // a flat punch at one of several levels: the localization method refuses it when the file
  // is read, naming the key that made it flat (the level's own, or the shared [indenter]'s);
  // the FFT method takes it
  EXPECT_EQ(
      error_key(levels_case(
          "hexagonal", "[[level]]\n[[level]]\nheight = -0.01\nshape = \"flat\"\nradius = 0.1\n")),
      "level[2].shape");
  std::string flat = levels_case("square", "[[level]]\n[[level]]\nheight = -0.01\n");
  flat.replace(flat.find("shape = \"sphere\""), 16, "shape = \"flat\"");
  flat.replace(flat.find("radius = 1.0"), 12, "radius = 0.1");
  EXPECT_EQ(error_key(flat), "indenter.shape");
  EXPECT_EQ(error_key(flat + "[solver]\nmethod = \"fft\"\n"), "(no error)");
  // a contact radius is no sweep quantity for several levels
  EXPECT_EQ(error_key(levels_case("hexagonal", "[[level]]\n[[level]]\nheight = -0.01\n") +
                      "[sweep]\nquantity = \"contact_radius\"\nvalues = [0.1]\n"),
            "sweep.quantity");
}

TEST(MultiLevel, TheSolverKeysOfSeveralLevelsAreRead) {
  const Case c =
      read_case_string(levels_case("hexagonal", "[[level]]\n[[level]]\nheight = -0.01\n") +
                       "[solver]\nfar_field = \"nominal\"\nfar_radius = 24\nentry_loads = false\n");
  EXPECT_EQ(c.solver.localization.far_field, FarField::nominal);
  EXPECT_EQ(c.solver.localization.far_radius, 24.0);
  EXPECT_FALSE(c.solver.entry_loads);
  // and a solve without entry loads carries none
  const Solution s = solve(c.problem, c.load->spec, c.solver);
  EXPECT_FALSE(s.sites[1].entry_nominal_pressure.has_value());
  // one level with the lattice far field: the multi-level solver on one site
  const Case one =
      read_case_string(levels_case("hexagonal", "") + "[solver]\nfar_field = \"lattice\"\n");
  const Solution t = solve(one.problem, one.load->spec, one.solver);
  EXPECT_TRUE(t.multi_level != nullptr);
  EXPECT_TRUE(t.converged());
}

TEST(MultiLevel, ProfileTablesAtSeveralLevels) {
  // A tabulated profile ends at its last radius: the independent-asperity model must not search
  // for an approach it cannot reach (it used to loop forever), and the solve must finish.
  const std::string text =
      "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 0.6\n"
      "[indenter]\nshape = \"table\"\nfile = \"profiles/quartic.csv\"\n[[level]]\n[[level]]\n"
      "height = -0.001\n[load]\nnominal_pressure = 0.001\n";
  const Case c = read_case_string(text, std::string(PERICONTACT_SOURCE_DIR) + "/examples");
  const Solution s = solve(c.problem, c.load->spec, c.solver);
  ASSERT_TRUE(s.converged());
  EXPECT_TRUE(s.sites[1].in_contact);
  ASSERT_TRUE(s.sites[1].entry_nominal_pressure.has_value());
  EXPECT_GT(*s.sites[1].entry_nominal_pressure, 0.0);
  EXPECT_LT(*s.sites[1].entry_nominal_pressure, 0.001);
  // far beyond what the table carries: no independent reference, and no endless search
  EXPECT_THROW(independent_asperities(c.problem, 1e6), ModelLimitError);
}
