/// The surface response of coated half-spaces (geometry/coating): the bare and the uniform
/// limits to round-off, the classic closed form of one bonded layer, a thin layer on a rigid
/// base, and a stack that is one layer cut in two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "pericontact/error.hpp"
#include "pericontact/geometry/coating.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"

namespace {

namespace pc = pericontact;

double halfspace(double E, double nu, double q) { return 2.0 * (1.0 - nu * nu) / (E * q); }

/// The closed form of one layer (shear modulus G1, nu1, thickness t) bonded to a half-space
/// (G2, nu2) under a pressure wave of number k, from the classic layered-half-space solution
/// (e.g. Perriot & Barthel, J. Mater. Res. 19, 2004): w / p = 2 (1 - nu1^2) / (E1 k) C(k t),
/// C(x) = (1 + 4 m x e^-2x - l m e^-4x) / (1 - (l + m + 4 m x^2) e^-2x + l m e^-4x),
/// l = 1 - 4 (1 - nu1) / (1 + a (3 - 4 nu2)), m = (a - 1) / (a + 3 - 4 nu1), a = G1 / G2.
double one_layer(double E1, double nu1, double E2, double nu2, double t, double k) {
  const double a = (E1 / (1.0 + nu1)) / (E2 / (1.0 + nu2));
  const double l = 1.0 - 4.0 * (1.0 - nu1) / (1.0 + a * (3.0 - 4.0 * nu2));
  const double m = (a - 1.0) / (a + 3.0 - 4.0 * nu1);
  const double x = k * t, e2 = std::exp(-2.0 * x), e4 = e2 * e2;
  const double c =
      (1.0 + 4.0 * m * x * e2 - l * m * e4) / (1.0 - (l + m + 4.0 * m * x * x) * e2 + l * m * e4);
  return halfspace(E1, nu1, k) * c;
}

TEST(LayeredHalfSpace, BareIsBoussinesqs) {
  const pc::LayeredHalfSpace bare({}, 3.0, 0.27);
  for (const double q : {1e-3, 1.0, 7.5, 1e4})
    EXPECT_NEAR(bare.compliance(q) / halfspace(3.0, 0.27, q), 1.0, 1e-14) << q;
}

TEST(LayeredHalfSpace, ALayerOfTheSubstratesOwnMaterialChangesNothing) {
  // one layer, and a stack of three, of the substrate's material: the half-space at any q t
  const pc::LayeredHalfSpace one({{{0.2, 2.0, 0.3}}}, 2.0, 0.3);
  const pc::LayeredHalfSpace three({{{0.2, 2.0, 0.3}, {0.05, 2.0, 0.3}, {1.0, 2.0, 0.3}}}, 2.0,
                                   0.3);
  for (const double q : {1e-3, 0.1, 1.0, 10.0, 1e3}) {
    EXPECT_NEAR(one.relative_compliance(q), 1.0, 1e-13) << q;
    EXPECT_NEAR(three.relative_compliance(q), 1.0, 1e-13) << q;
  }
}

TEST(LayeredHalfSpace, OneLayerIsTheClosedForm) {
  // hard and soft layers (G1 / G2 = 4 and 1/4, and 20), different Poisson ratios, k t from
  // 0.01 to 20
  struct Pair {
    double E1, nu1, E2, nu2;
  };
  for (const Pair& p : {Pair{4.0, 0.25, 1.0, 0.25}, Pair{0.25, 0.2, 1.0, 0.35},
                        Pair{21.0, 0.3, 1.0, 0.45}, Pair{1.0, 0.5, 3.0, 0.3}}) {
    const double t = 0.3;
    const pc::LayeredHalfSpace coated({{{t, p.E1, p.nu1}}}, p.E2, p.nu2);
    for (const double x : {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0}) {
      const double k = x / t;
      EXPECT_NEAR(coated.compliance(k) / one_layer(p.E1, p.nu1, p.E2, p.nu2, t, k), 1.0, 1e-11)
          << p.E1 << " " << x;
    }
  }
}

TEST(LayeredHalfSpace, ThinAndThickLayersTendToTheSubstrateAndTheLayer) {
  const double E1 = 4.0, nu1 = 0.22, E2 = 1.0, nu2 = 0.31, t = 0.5;
  const pc::LayeredHalfSpace coated({{{t, E1, nu1}}}, E2, nu2);
  // q t -> 0: the substrate (the layer's share is of order q t)
  EXPECT_NEAR(coated.compliance(1e-7 / t) / halfspace(E2, nu2, 1e-7 / t), 1.0, 1e-6);
  // q t -> infinity: the layer's own half-space (exponentially close)
  EXPECT_NEAR(coated.compliance(40.0 / t) / halfspace(E1, nu1, 40.0 / t), 1.0, 1e-13);
}

TEST(LayeredHalfSpace, AThinLayerOnARigidBaseIsCompressedInUniaxialStrain) {
  // A layer much thinner than the wave on a base 1e9 times stiffer: w = t (1 + nu)(1 - 2 nu)
  // p / (E (1 - nu)), the confined compression, independent of q.
  const double E = 2.0, nu = 0.3, t = 1e-3;
  const pc::LayeredHalfSpace coated({{{t, E, nu}}}, 1e9 * E, 0.3);
  const double confined = t * (1.0 + nu) * (1.0 - 2.0 * nu) / (E * (1.0 - nu));
  for (const double q : {0.01, 0.1})  // q t = 1e-5, 1e-4
    EXPECT_NEAR(coated.compliance(q) / confined, 1.0, 2e-3) << q;
}

TEST(LayeredHalfSpace, ALayerCutInTwoIsTheSameLayer) {
  const pc::LayeredHalfSpace whole({{{0.6, 5.0, 0.2}, {0.3, 0.5, 0.4}}}, 1.0, 0.3);
  const pc::LayeredHalfSpace cut({{{0.25, 5.0, 0.2}, {0.35, 5.0, 0.2}, {0.3, 0.5, 0.4}}}, 1.0, 0.3);
  for (const double q : {0.01, 0.3, 1.0, 4.0, 30.0})
    EXPECT_NEAR(cut.compliance(q) / whole.compliance(q), 1.0, 1e-12) << q;
}

TEST(SurfaceResponse, TheTableIsTheLayeredSolutionAndOneWithoutALayer) {
  // A hard and a soft coating with elastic indenters: the table's cubic against the layered
  // solution itself over q t from 1e-13 to 1e3; no coating or the substrate's own material: 1.
  for (const double E1 : {5.0, 0.2}) {
    const pc::SurfaceResponse response(pc::LayeredHalfSpace({{{0.1, E1, 0.25}}}, 1.0, 0.3),
                                       0.5 * (1.0 - 0.09));
    double worst = 0.0;
    for (double qt = 1e-13; qt < 1e3; qt *= 1.37) {
      const double q = qt / 0.1;
      worst = std::max(worst, std::abs(response.relative(q) / response.exact(q) - 1.0));
    }
    EXPECT_LT(worst, 2e-11) << E1;  // measured 1.5e-11 and 1.6e-11
    // the ends: the bare substrate with the indenters, and the layer with them
    const double E_bare = 1.0 / (0.5 * 0.91 + 0.91),
                 E_layer = 1.0 / (0.5 * 0.91 + (1 - 0.0625) / E1);
    EXPECT_NEAR(response.relative(1e-14), 1.0, 1e-12);
    EXPECT_NEAR(response.relative(1e4), E_bare / E_layer, 1e-12);
    EXPECT_NEAR(response.contact_modulus(), E_bare, 1e-15);
  }
  const pc::SurfaceResponse same(pc::LayeredHalfSpace({{{0.1, 1.0, 0.3}}}, 1.0, 0.3), 0.0);
  const pc::SurfaceResponse none(pc::LayeredHalfSpace({}, 1.0, 0.3), 0.0);
  for (const double q : {1e-9, 0.3, 17.0, 1e6}) {
    EXPECT_NEAR(same.relative(q), 1.0, 1e-14) << q;
    EXPECT_EQ(none.relative(q), 1.0);
  }
}

TEST(LayeredWave, TheBareWaveIsTheHalfSpacesAndACoatedOneMeetsItsConditions) {
  const double k = 3.0;
  const pc::LayeredHalfSpace bare({}, 2.0, 0.27);
  const pc::LayeredWave b = bare.wave(k);
  for (const double z : {0.0, 0.1, 0.5, 2.0}) {
    const double kz = k * z, e = std::exp(-kz);
    const pc::WaveStress w = b.stress(z);
    EXPECT_NEAR(w.along, -(1.0 - kz) * e, 1e-14) << z;
    EXPECT_NEAR(w.across, -2.0 * 0.27 * e, 1e-14) << z;
    EXPECT_NEAR(w.zz, -(1.0 + kz) * e, 1e-14) << z;
    EXPECT_NEAR(w.shear, kz * e, 1e-14) << z;
  }
  // two layers on a substrate: the surface is loaded by the wave alone, and sigma_zz, sigma_xz
  // are continuous through each interface (sigma_xx is not: the materials differ); layers of
  // the substrate's own material give its field
  const pc::LayeredHalfSpace coated({{{0.2, 5.0, 0.22}, {0.1, 0.4, 0.45}}}, 1.0, 0.3);
  const pc::LayeredWave c = coated.wave(k);
  EXPECT_NEAR(c.stress(0.0).zz, -1.0, 1e-13);
  EXPECT_NEAR(c.stress(0.0).shear, 0.0, 1e-13);
  for (const double t : {0.2, 0.3}) {
    // (either side of the interface by 1e-12 t: its depth is a sum of thicknesses, rounded)
    const pc::WaveStress above = c.stress(t * (1.0 - 1e-12)), below = c.stress(t * (1.0 + 1e-12));
    EXPECT_NEAR(above.zz, below.zz, 1e-10) << t;
    EXPECT_NEAR(above.shear, below.shear, 1e-10) << t;
    EXPECT_GT(std::abs(above.along - below.along), 1e-3) << t;
  }
  const pc::LayeredHalfSpace same({{{0.2, 2.0, 0.27}}}, 2.0, 0.27);
  for (const double z : {0.0, 0.15, 0.2, 0.7}) {
    const pc::WaveStress w = same.wave(k).stress(z), h = b.stress(z);
    EXPECT_NEAR(w.along, h.along, 1e-13);
    EXPECT_NEAR(w.across, h.across, 1e-13);
    EXPECT_NEAR(w.zz, h.zz, 1e-13);
    EXPECT_NEAR(w.shear, h.shear, 1e-13);
  }
}

/// Rigid spheres R = 1 on a square lattice of pitch 1 on a half-space of (E, nu) with the
/// coating given.
pc::Problem coated_problem(double E, double nu, const pc::Coating& coating) {
  pc::Material material =
      pc::Material::from_young(std::numeric_limits<double>::infinity(), 0.0, E, nu);
  material.coating = coating;
  return pc::Problem(material, pc::Lattice::square(1.0), pc::Indenter::sphere(1.0));
}

/// The FFT method on 128^2, on one grid.
pc::SolverOptions fft_128() {
  pc::SolverOptions options;
  options.method = pc::Method::fft;
  options.fft.nx = options.fft.ny = 128;
  options.fft.error_estimate = false;
  options.fft.target_error = 0.0;
  return options;
}

/// coated_problem() pressed at pbar, solved to a tolerance of 1e-11.
pc::Solution coated_solve(double E, double nu, const pc::Coating& coating, double pbar = 0.002) {
  pc::SolverOptions options = fft_128();
  options.fft.solver.tolerance = 1e-11;
  return pc::solve(coated_problem(E, nu, coating),
                   pc::LoadSpec{pc::LoadKind::nominal_pressure, pbar}, options);
}

/// A measured value for the test's record (XML output).
std::string sci(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

double worst_difference(const pc::Solution& a, const pc::Solution& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.fft->field.pressure.size(); ++k)
    worst = std::max(worst, std::abs(a.fft->field.pressure[k] - b.fft->field.pressure[k]));
  return worst / a.max_pressure;
}

TEST(CoatedFft, ACoatingOfTheSubstratesMaterialIsTheBareHalfSpace) {
  const pc::Solution bare = coated_solve(1.0, 0.3, {});
  const pc::Solution same = coated_solve(1.0, 0.3, {{{0.05, 1.0, 0.3}}});
  ASSERT_TRUE(bare.converged() && same.converged());
  ::testing::Test::RecordProperty("same_material", sci(worst_difference(bare, same)));
  // the kernel differs from the bare one by the table's rounding only; the bound is that of the
  // solver's tolerance 1e-11 with room (measured 1.5e-14)
  EXPECT_LT(worst_difference(bare, same), 1e-9);
  EXPECT_FALSE(same.isolated.has_value());  // no Hertz beside a coated body
}

TEST(CoatedFft, AThickCoatingIsTheLayersHalfSpaceAndAThinOneTheSubstrates) {
  // t = 5 cells: every wave of the cell decays within the layer (q t >= 31); t = 1e-7: none
  // feels it (q t <= 4e-5 on 128 pixels).
  const pc::Solution thick = coated_solve(1.0, 0.3, {{{5.0, 4.0, 0.2}}});
  const pc::Solution layer = coated_solve(4.0, 0.2, {});
  ::testing::Test::RecordProperty("thick", sci(worst_difference(thick, layer)));
  // (the waves' part left at q t >= 31 is exp(-62); the bound is the solver's tolerance with
  // room, measured 1.3e-14)
  EXPECT_LT(worst_difference(thick, layer), 1e-9);
  EXPECT_NEAR(*thick.approach / *layer.approach, 1.0, 1e-9);
  const pc::Solution thin = coated_solve(1.0, 0.3, {{{1e-7, 4.0, 0.2}}});
  const pc::Solution substrate = coated_solve(1.0, 0.3, {});
  ::testing::Test::RecordProperty("thin", sci(worst_difference(thin, substrate)));
  // the layer's share is of order q t (4e-5 at the Nyquist wave) times the moduli's contrast:
  // measured 6.1e-6
  EXPECT_LT(worst_difference(thin, substrate), 1e-4);
}

TEST(CoatedFft, AHardCoatingOfTheSpotsSizeGivesASpotBetweenTheTwoHalfSpaces) {
  // E_coat / E_sub = 4, t about a: the spot is smaller than on the substrate and larger than
  // on the coating's own half-space, its peak between theirs; the load is the load.
  const pc::Solution substrate = coated_solve(1.0, 0.3, {});
  const pc::Solution layer = coated_solve(4.0, 0.3, {});
  const pc::Solution coated = coated_solve(1.0, 0.3, {{{0.08, 4.0, 0.3}}});
  // 2 % apart at least, far above the grid's error (measured a = 0.1109, 0.0764, 0.0696: 31 %
  // and 10 % apart)
  EXPECT_LT(coated.contact_radius, 0.98 * substrate.contact_radius);
  EXPECT_GT(coated.contact_radius, 1.02 * layer.contact_radius);
  EXPECT_GT(coated.max_pressure, substrate.max_pressure);
  EXPECT_LT(coated.max_pressure, layer.max_pressure);
  EXPECT_NEAR(coated.nominal_pressure, 0.002, 1e-14);
  ::testing::Test::RecordProperty("radii", std::to_string(substrate.contact_radius) + " " +
                                               std::to_string(coated.contact_radius) + " " +
                                               std::to_string(layer.contact_radius));
}

TEST(CoatedFft, TheStressesUnderACoatingOfTheSubstratesMaterialAreTheHalfSpaces) {
  // the same pressure, the stresses of a coated body of one material and of the bare one
  const pc::Solution bare = coated_solve(1.0, 0.3, {});
  const pc::Problem plain = coated_problem(1.0, 0.3, {});
  const pc::Problem coated = coated_problem(1.0, 0.3, {{{0.05, 1.0, 0.3}}});
  const pc::StressField a(plain, bare), b(coated, bare);
  double worst = 0.0;
  for (const double z : {0.0, 0.02, 0.05, 0.08, 0.3})
    for (const double x : {0.0, 0.05, 0.12}) {
      const pc::StressTensor s = a.at(x, 0.03, z), t = b.at(x, 0.03, z);
      worst = std::max({worst, std::abs(s.sxx - t.sxx), std::abs(s.syy - t.syy),
                        std::abs(s.szz - t.szz), std::abs(s.sxy - t.sxy), std::abs(s.sxz - t.sxz),
                        std::abs(s.syz - t.syz)});
    }
  EXPECT_LT(worst, 1e-12 * bare.max_pressure);  // one material: the waves' coefficients agree
}  // with the homogeneous ones to round-off

TEST(CoatedFft, UnderAHardLayerTheStressesAreTheLayeredOnesWithTheirInterface) {
  // A hard layer (E ratio 4, t = 0.08 about a): at the surface sigma_zz = -p; sigma_zz and the
  // shears continuous through the interface, sigma_xx jumping; deep below, the nominal pressure
  const pc::Solution s = coated_solve(1.0, 0.3, {{{0.08, 4.0, 0.3}}});
  const pc::Problem problem = coated_problem(1.0, 0.3, {{{0.08, 4.0, 0.3}}});
  const pc::StressField field(problem, s);
  const pc::StressTensor top = field.at(0.0, 0.0, 0.0);
  EXPECT_NEAR(top.szz / s.max_pressure, -1.0, 0.01);  // the peak, between pixel centres
  const double t = 0.08;
  for (const double x : {0.0, 0.04, 0.1}) {
    const pc::StressTensor above = field.at(x, 0.0, t * (1.0 - 1e-12)),
                           below = field.at(x, 0.0, t * (1.0 + 1e-12));
    EXPECT_NEAR(above.szz, below.szz, 1e-9 * s.max_pressure) << x;
    EXPECT_NEAR(above.sxz, below.sxz, 1e-9 * s.max_pressure) << x;
    // (sigma_xx jumps by 0.44 and 0.33 of the peak at x = 0 and 0.04, where the layer bends;
    // 1 % is far above rounding)
    if (x < 0.05) EXPECT_GT(std::abs(above.sxx - below.sxx), 0.01 * s.max_pressure) << x;
  }
  // 1.5 cells down the longest wave is left at exp(-2 pi 1.5) = 8e-5 of its amplitude (below
  // pbar): 1e-6 absolute = 5e-4 pbar
  const pc::StressTensor deep = field.at(0.3, 0.2, 1.5);
  EXPECT_NEAR(deep.szz, -0.002, 1e-6);
}

TEST(CoatedFft, TheInterfacesTractionIsReportedAndCarriesTheLoad) {
  // The stress report of a hard layer: across the interface sigma_zz averages to -pbar over
  // the cell (the layer's equilibrium), its extremes and the largest shear are the field's own
  // values there (the plane's transform against the direct sum over the modes), the shear is
  // off the spot's axis (zero on it by symmetry) and the compression largest under the spot.
  const pc::Problem problem = coated_problem(1.0, 0.3, {{{0.08, 4.0, 0.3}}});
  const pc::SolverOptions options = fft_128();
  pc::StressReportOptions stress;
  stress.points = 11;
  const pc::StressReport report = pc::stress_report(
      problem, pc::LoadSpec{pc::LoadKind::nominal_pressure, 0.002}, options, stress);
  ASSERT_TRUE(report.interface.has_value());
  const pc::InterfaceStress& i = *report.interface;
  EXPECT_EQ(i.depth, 0.08);
  EXPECT_NEAR(i.mean_normal, -0.002, 1e-12);
  const pc::StressField field(problem, report.solution);
  const pc::StressTensor at_min = field.at(i.normal_min.x, i.normal_min.y, 0.08 * (1 + 1e-12));
  const pc::StressTensor at_shear = field.at(i.shear_max.x, i.shear_max.y, 0.08 * (1 + 1e-12));
  EXPECT_NEAR(at_min.szz, i.normal_min.value, 1e-10 * report.solution.max_pressure);
  EXPECT_NEAR(std::hypot(at_shear.sxz, at_shear.syz), i.shear_max.value,
              1e-10 * report.solution.max_pressure);
  EXPECT_LT(std::hypot(pc::periodic_offset(i.normal_min.x, 1.0),
                       pc::periodic_offset(i.normal_min.y, 1.0)),
            0.01);  // under the spot's centre, to a pixel
  const double r =
      std::hypot(pc::periodic_offset(i.shear_max.x, 1.0), pc::periodic_offset(i.shear_max.y, 1.0));
  // near the spot's edge (a = 0.076 here; measured r = 0.072), not on its axis nor far off
  EXPECT_GT(r, 0.02);
  EXPECT_LT(r, 0.2);
  EXPECT_LT(std::hypot(field.at(0.0, 0.0, 0.08).sxz, field.at(0.0, 0.0, 0.08).syz),
            1e-10 * report.solution.max_pressure);
  // a real shear (measured 0.0148 = 9 % of the peak pressure), not rounding
  EXPECT_GT(i.shear_max.value, 0.05 * report.solution.max_pressure);
}

TEST(LayeredHalfSpace, BadLayersAreRefusedByName) {
  const auto key = [](const pc::Coating& c) {
    try {
      pc::LayeredHalfSpace(c, 1.0, 0.3);
    } catch (const pc::InputError& e) {
      return std::string(e.key());
    }
    return std::string();
  };
  EXPECT_EQ(key({{{0.0, 1.0, 0.3}}}), "coating.thickness");
  EXPECT_EQ(key({{{0.1, -1.0, 0.3}}}), "coating.E");
  EXPECT_EQ(key({{{0.1, 1.0, 0.6}}}), "coating.nu");
}

}  // namespace
