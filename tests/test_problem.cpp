/// One problem description for every method: a lattice with a basis of indenter sites. A basis
/// of one site is today's single-level array whatever its position and height (translation and
/// a shift of the reference height change nothing), and three sites of equal height on a
/// hexagonal lattice of pitch l sqrt(3) (the seed's Fig. 2a arrangement) are the single-level
/// hexagonal lattice of pitch l, so the exact periodic solutions must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/stress/stress_field.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"

namespace {

using namespace pericontact;

const Material kMaterial = Material::from_contact_modulus(1.0);

/// The seed's Fig. 2a: three sites at 0, (a1 + a2) / 3 and 2 (a1 + a2) / 3 of the hexagonal
/// lattice of pitch L = l sqrt(3); together they form a triangular lattice of pitch l.
std::vector<Site> fig2a_basis(double l, const Indenter& indenter, double h2 = 0.0,
                              double h3 = 0.0) {
  const double L = l * std::sqrt(3.0);
  const Vec2 third{(L + 0.5 * L) / 3.0, (0.5 * std::sqrt(3.0) * L) / 3.0};
  return {Site{{0.0, 0.0}, indenter, 0.0}, Site{third, indenter, h2},
          Site{{2.0 * third[0], 2.0 * third[1]}, indenter, h3}};
}

/// Every number of two solutions agrees to `tolerance` (relative; absolute below 1e-300).
void expect_same(const Solution& a, const Solution& b, double tolerance) {
  const auto near = [&](double x, double y, const char* what) {
    if (std::isnan(x) && std::isnan(y)) return;
    EXPECT_NEAR(x, y, tolerance * std::max(std::abs(x), std::abs(y))) << what;
  };
  near(a.contact_radius, b.contact_radius, "contact_radius");
  near(a.load_per_indenter, b.load_per_indenter, "load_per_indenter");
  near(a.nominal_pressure, b.nominal_pressure, "nominal_pressure");
  near(a.max_pressure, b.max_pressure, "max_pressure");
  near(a.mean_pressure, b.mean_pressure, "mean_pressure");
  near(a.contact_area_fraction, b.contact_area_fraction, "contact_area_fraction");
  near(a.approach.value_or(NAN), b.approach.value_or(NAN), "approach");
  ASSERT_TRUE(a.isolated && b.isolated);
  near(a.isolated->contact_radius, b.isolated->contact_radius, "isolated.contact_radius");
  near(a.relative_difference.contact_area, b.relative_difference.contact_area,
       "relative_difference.contact_area");
}

TEST(Problem, OneSiteAnywhereAtAnyHeightIsTheSingleLevelArray) {
  // A site one lattice vector away and 0.02 below the reference: the same indenters, and
  // heights measured from the highest apex, so the same arithmetic to the last bit.
  const Lattice lattice = Lattice::hexagonal(0.5);
  const Indenter sphere = Indenter::sphere(1.0);
  const Problem plain(kMaterial, lattice, sphere);
  const Problem site(kMaterial, lattice, std::vector<Site>{Site{{0.5, 0.0}, sphere, -0.02}});
  const LoadSpec load{LoadKind::nominal_pressure, 0.05};
  for (const Method method : {Method::localization, Method::fft}) {
    SolverOptions options;
    options.method = method;
    options.fft.nx = 64;
    options.fft.ny = 110;
    // measured: equal to the last bit
    expect_same(solve(plain, load, options), solve(site, load, options), 1e-12);
  }
}

TEST(Problem, ASiteOffsetByWholePixelsMovesEverythingWithIt) {
  // The array translated by 8 x 11 pixels of its 64 x 110 grid: the FFT solution is the same
  // field shifted, so every number about an indenter (the centre pressure, where the peak is)
  // stays, and the stresses follow the spot to its new place, by both methods.
  const Lattice lattice = Lattice::hexagonal(0.5);
  const Indenter sphere = Indenter::sphere(1.0);
  const PeriodicGrid grid = {0.5, 0.5 * std::sqrt(3.0), 64, 110};
  const Vec2 offset{8 * grid.dx(), 11 * grid.dy()};
  const Problem plain(kMaterial, lattice, sphere);
  const Problem moved(kMaterial, lattice, std::vector<Site>{Site{offset, sphere, 0.0}});
  const LoadSpec load{LoadKind::nominal_pressure, 0.05};
  SolverOptions options;
  options.fft.nx = grid.nx;
  options.fft.ny = grid.ny;
  options.fft.solver.tolerance = 1e-12;
  const std::vector<double> depths = {0.0, 0.05, 0.2};
  for (const Method method : {Method::localization, Method::fft}) {
    options.method = method;
    const Solution a = solve(plain, load, options);
    const Solution b = solve(moved, load, options);
    // measured: differences of 1e-17 ... 3e-12 (the same iterations on a rolled grid, to 1e-12)
    expect_same(a, b, 1e-10);
    // the same numbers as above, and positions to rounding of the pixel offsets
    EXPECT_NEAR(a.centre_pressure, b.centre_pressure, 1e-10 * a.centre_pressure);
    EXPECT_NEAR(a.max_pressure_radius, b.max_pressure_radius, 1e-9);
    const StressField fa(plain, a), fb(moved, b);
    EXPECT_NEAR(fb.spot_centre()[0] - fa.spot_centre()[0], offset[0], 1e-12);
    EXPECT_NEAR(fb.gap_centre()[1] - fa.gap_centre()[1], offset[1], 1e-12);
    const auto pa = fa.profile(fa.gap_centre()[0], fa.gap_centre()[1], depths);
    const auto pb = fb.profile(fb.gap_centre()[0], fb.gap_centre()[1], depths);
    // stresses of fields equal to 1e-12 (FFT) or identical (localization), at moved points
    for (std::size_t k = 0; k < depths.size(); ++k)
      EXPECT_NEAR(pa[k].szz, pb[k].szz, 1e-9 * a.nominal_pressure) << to_string(method);
  }
  const Comparison ca = compare(plain, load, options), cb = compare(moved, load, options);
  // the same pressures compared about the same (moved) spot centre
  EXPECT_NEAR(ca.pressure_relative_l2_difference, cb.pressure_relative_l2_difference, 1e-9);
}

TEST(Problem, ThreeSitesOfEqualHeightAreTheSingleLevelLatticeOfTheirSpacing) {
  // The single-level lattice of pitch l on its cell l x l sqrt(3) (nx x ny pixels) and the
  // three-site basis on the cell l sqrt(3) x 3l (ny x 3 nx pixels) sample the same surface,
  // mirrored in the diagonal and repeated three times: the heights agree pixel by pixel and the
  // two exact solutions must be one.
  const double l = 0.25;
  const Indenter sphere = Indenter::sphere(1.0);
  const Problem single(kMaterial, Lattice::hexagonal(l), sphere);
  const Problem basis(kMaterial, Lattice::hexagonal(l * std::sqrt(3.0)), fig2a_basis(l, sphere));
  EXPECT_NEAR(basis.nearest_indenter_distance(), l, 1e-12);
  EXPECT_NEAR(basis.indenter_density(), single.indenter_density(),
              1e-9);  // 3 / (3 sqrt(3) l^2 / 2)
  const int nx = 48, ny = 84;
  const HeightMap a = lattice_surface(single, nx, ny);
  const HeightMap b = lattice_surface(basis, ny, 3 * nx);
  ASSERT_NEAR(b.grid.lx, a.grid.ly, 1e-12);
  ASSERT_NEAR(b.grid.ly, 3.0 * a.grid.lx, 1e-12);
  double worst = 0.0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int copy = 0; copy < 3; ++copy)
        worst = std::max(worst,
                         std::abs(a.height[static_cast<std::size_t>(i) * ny + j] -
                                  b.height[static_cast<std::size_t>(j) * 3 * nx + copy * nx + i]));
  EXPECT_LT(worst, 1e-14);  // measured: 2.8e-17 (the sites' rounded positions)

  const LoadSpec load{LoadKind::load_per_indenter, 2.0 * 0.0044 / M_PI};  // P' = 0.0044
  SolverOptions options;
  options.method = Method::fft;
  options.fft.nx = nx;
  options.fft.ny = ny;
  options.fft.solver.tolerance = 1e-12;  // both iterations to the same discrete solution
  const Solution s = solve(single, load, options);
  options.fft.nx = ny;
  options.fft.ny = 3 * nx;
  const Solution t = solve(basis, load, options);
  ASSERT_TRUE(s.converged() && t.converged());
  EXPECT_NEAR(t.touching_radius, s.touching_radius, 1e-12);  // half the indenters' spacing
  EXPECT_NEAR(t.centre_pressure, s.centre_pressure, 1e-9 * s.centre_pressure);
  // The seed's a/l is per the lattice's pitch: sqrt(3) times larger for the one-site lattice.
  EXPECT_NEAR(s.dimensionless.a_over_l / t.dimensionless.a_over_l, std::sqrt(3.0), 1e-9);
  // Both converge to the one discrete solution; the residual tolerance bounds how far apart the
  // iterations stop (at 1e-12: differences of 1e-18 ... 2e-12, at most 1e-10 relative; at the
  // default 1e-8: 2e-7 in the peak pressure).
  expect_same(s, t, 1e-9);
  ASSERT_EQ(t.sites.size(), 3u);
  for (const SiteSolution& site : t.sites) {
    EXPECT_EQ(site.indenters, 2);  // six indenters in the cell, two per site
    EXPECT_EQ(site.spots, 2);
    // every site carries the same load (measured: 1e-10 apart)
    EXPECT_NEAR(site.load_per_indenter / t.load_per_indenter, 1.0, 1e-7);
    EXPECT_NEAR(site.contact_radius / t.contact_radius, 1.0, 1e-7);
    ASSERT_TRUE(site.isolated.has_value());
    EXPECT_NEAR(site.isolated->contact_radius / s.isolated->contact_radius, 1.0, 1e-7);
  }
  // The seed's Fig. 4, curve 2 (a/l = 0.45 at l' = 0.25): the basis reproduces it.
  EXPECT_NEAR(t.contact_radius / l, 0.453, 0.005);  // 48 x 84 pixels: within 1 % of 0.4530
}

TEST(Problem, TheLocalizationMethodOnTheEqualHeightBasisIsTheCombinedLattice) {
  // Three sites of one height: the multi-level solver (per-site symmetry C3v, six neighbours of
  // the other two sites) against the single-level problem of the triangular lattice (D6), with
  // the seed's nominal far field (the single-level solver) and with the lattice far field (the
  // multi-level solver on one site).
  const double l = 0.5;
  const Indenter sphere = Indenter::sphere(1.0);
  const Problem single(kMaterial, Lattice::hexagonal(l), sphere);
  const Problem basis(kMaterial, Lattice::hexagonal(l * std::sqrt(3.0)), fig2a_basis(l, sphere));
  const LoadSpec load{LoadKind::nominal_pressure, 0.05};
  for (const FarField far : {FarField::nominal, FarField::lattice})
    for (const int rings : {1, 2, 3}) {
      SolverOptions options;
      options.localization.rings = rings;
      options.localization.far_field = far;
      options.entry_loads = false;
      const Solution s = solve(single, load, options);
      const Solution t = solve(basis, load, options);
      ASSERT_TRUE(t.multi_level != nullptr);
      // the same discrete equations on other node orbits: measured 8e-13 apart (nominal); with
      // the lattice far field 1.2e-8 here, and 3e-6 at l = 1 (a site on the rim of the point
      // loads' circle may be taken or not as the positions round)
      const double tolerance = far == FarField::nominal ? 1e-8 : 2e-5;
      expect_same(s, t, tolerance);
      for (const SiteSolution& site : t.sites) {
        EXPECT_TRUE(site.in_contact);
        EXPECT_NEAR(site.contact_radius, s.contact_radius, tolerance * s.contact_radius);
        EXPECT_NEAR(site.max_pressure, s.max_pressure, tolerance * s.max_pressure);
      }
    }
}

TEST(Problem, ABasisNeedsDistinctSitesAndAMapHasNoIndenters) {
  const Indenter sphere = Indenter::sphere(1.0);
  const Lattice lattice = Lattice::square(1.0);
  EXPECT_THROW(Problem(kMaterial, lattice, std::vector<Site>{}), InputError);
  // the same position, and the same position one lattice vector away
  for (const Vec2 second : {Vec2{0.25, 0.25}, Vec2{1.25, -0.75}}) {
    try {
      Problem(kMaterial, lattice,
              std::vector<Site>{Site{{0.25, 0.25}, sphere, 0.0}, Site{second, sphere, -0.1}});
      FAIL() << "two sites at one position accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), "basis");
    }
  }
  // The checkerboard: two sites of a square lattice of pitch l sqrt(2) rotated by 45 degrees,
  // nearest indenters l apart.
  const double l = 0.3;
  const Lattice wide = Lattice::custom({l, l}, {l, -l});
  const Problem board(
      kMaterial, wide,
      std::vector<Site>{Site{{0.0, 0.0}, sphere, 0.0}, Site{{l, 0.0}, sphere, 0.0}});
  EXPECT_NEAR(board.nearest_indenter_distance(), l, 1e-12);
  EXPECT_NEAR(board.indenter_density(), 1.0 / (l * l), 1e-9);

  HeightMap map;
  map.grid = {1.0, 2.0, 4, 8};
  map.height.assign(map.grid.size(), 0.0);
  const Problem surface(kMaterial, map);
  EXPECT_FALSE(surface.has_indenters());
  EXPECT_TRUE(surface.basis.empty());
  EXPECT_NEAR(surface.lattice.cell_area(), 2.0, 1e-15);
  EXPECT_THROW(surface.indenter(), InputError);
  EXPECT_THROW(to_load(surface, LoadQuantity::P_prime, 0.01), InputError);
  EXPECT_NO_THROW(to_load(surface, LoadQuantity::nominal_pressure, 0.01));
}

TEST(Problem, OptionsNameTheFieldOutsideItsRange) {
  const auto field_of = [](const auto& validate) {
    try {
      validate();
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("(accepted)");
  };
  LocalizationOptions local;
  local.rings = 1001;
  EXPECT_EQ(field_of([&] { local.validate(); }), "rings");
  FftMethodOptions fft;
  fft.points_per_radius = 1.5;
  EXPECT_EQ(field_of([&] { fft.validate(); }), "points_per_radius");
  fft = {};
  fft.solver.max_iterations = 0;
  EXPECT_EQ(field_of([&] { fft.validate(); }), "max_iterations");
  StressReportOptions stress;
  stress.volume_depths = 1;
  EXPECT_EQ(field_of([&] { stress.validate(); }), "volume_depths");
  stress = {};
  stress.planes = {0.1, -0.2};
  EXPECT_EQ(field_of([&] { stress.validate(); }), "planes");
  EXPECT_EQ(field_of([] { SolverOptions{}.validate(); }), "(accepted)");
}

}  // namespace
