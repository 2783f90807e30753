/// Which indenter carries which pressure. The force on an indenter is the pressure where its own
/// surface is the one touching: the envelope, argmin over the indenters of d_i + f_i(|x - x_i|),
/// whose creases are not the bisectors between centres where heights differ. Checked by
/// invariants that need no reference: a level that does not touch changes nothing when it is
/// removed; the levels' loads sum to the cell's; a level out of contact carries nothing, in both
/// methods; the crease lies where the two surfaces are level; and a grid that joins two levels'
/// spots gives them the loads of a finer grid that keeps them apart.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pericontact/geometry/surface.hpp"
#include "pericontact/study/solve.hpp"

namespace {

using namespace pericontact;

const Material kMaterial = Material::from_contact_modulus(1.0);

/// The seed's Fig. 2a on the hexagonal lattice of pitch l, spheres of R = 1 at the heights of
/// its Fig. 6 (0, -0.014, -0.037); `levels` = 2 leaves the lowest out.
Problem fig6_heights(double l, int levels = 3) {
  const Vec2 third{0.5 * l, 0.5 * l / std::sqrt(3.0)};
  const Indenter sphere = Indenter::sphere(1.0);
  std::vector<Site> sites = {Site{{0.0, 0.0}, sphere, 0.0}, Site{third, sphere, -0.014},
                             Site{{2.0 * third[0], 2.0 * third[1]}, sphere, -0.037}};
  sites.erase(sites.begin() + levels, sites.end());
  return {kMaterial, Lattice::hexagonal(l), sites};
}

SolverOptions fft_on(int nx, int ny) {
  SolverOptions options;
  options.method = Method::fft;
  options.fft.nx = nx;
  options.fft.ny = ny;
  options.fft.error_estimate = false;
  options.entry_loads = false;
  return options;
}

SolverOptions localization() {
  SolverOptions options;
  options.entry_loads = false;
  return options;
}

}  // namespace

TEST(LevelAttribution, TheCreaseLiesWhereTheTwoSurfacesAreLevel) {
  // Along the line from level 1's centre to level 3's (d = l / sqrt 3 apart, level 3 lower by
  // 0.037 R), r1^2 / 2R = r2^2 / 2R + 0.037 puts the crease at r1 = d/2 + 0.037 R / d = 0.272
  // for l = 0.5: nearly twice the bisector's 0.144. The surface's owners change there.
  const double l = 0.5;
  const Problem problem = fig6_heights(l);
  const int nx = 500, ny = 866;
  const HeightMap map = lattice_surface(problem, nx, ny);
  const std::vector<CellIndenter> indenters =
      cell_indenters(problem, rectangular_cell(problem.lattice));
  const double d = l / std::sqrt(3.0);
  const double crease = 0.5 * d + 0.037 / d;
  // Level 3's indenter nearest the origin lies at (-l/2, -d/2) mod the cell; walk toward it
  // from level 1's at the origin (unit direction (-sqrt 3 / 2, -1/2)).
  int last_level = -1;
  double change = -1.0;
  for (int k = 1; k < 200; ++k) {
    const double r = d * k / 200.0;
    const double x = periodic_coordinate(-0.5 * std::sqrt(3.0) * r, map.grid.lx);
    const double y = periodic_coordinate(-0.5 * r, map.grid.ly);
    const int i = static_cast<int>(x / map.grid.dx()), j = static_cast<int>(y / map.grid.dy());
    const int owner = map.owner[static_cast<std::size_t>(i) * ny + j];
    ASSERT_GE(owner, 0);
    const int level = indenters[static_cast<std::size_t>(owner)].site;
    if (last_level == 0 && level == 2) change = r;
    last_level = level;
  }
  // within two pixels along the line (a pixel is 0.001)
  EXPECT_NEAR(change, crease, 2.5e-3) << "the bisector would give " << 0.5 * d;
}

TEST(LevelAttribution, ALevelThatDoesNotTouchChangesNothingWhenRemoved) {
  // Fig. 6's heights at l = 0.5 under P' = 0.059 per cell: level 3 stays out of contact. Its
  // indenters removed at the same nominal pressure, the pressure field is the same, and so must
  // be every other level's load, peak and radius (by nearest-centre attribution level 1 and 2
  // carried 0.0175 and 0.0113 with level 3 there, 0.0235 and 0.0141 without it).
  const LoadSpec load{LoadKind::nominal_pressure, 0.17348};
  // The conjugate gradients stop at a residual relative to the surface's height range, which
  // level 3 changes: a tight tolerance makes both fields the same to rounding.
  SolverOptions tight = fft_on(448, 768);
  tight.fft.solver.tolerance = 1e-11;
  for (const SolverOptions& options : {tight, localization()}) {
    const double l = options.method == Method::fft ? 0.5 : 1.0;  // the localization method's
                                                                 // range: spots apart
    const LoadSpec at =
        options.method == Method::fft ? load : LoadSpec{LoadKind::nominal_pressure, 0.02};
    const Solution three = solve(fig6_heights(l, 3), at, options);
    const Solution two = solve(fig6_heights(l, 2), at, options);
    ASSERT_FALSE(three.sites[2].in_contact) << to_string(options.method);
    for (int m = 0; m < 2; ++m) {
      const SiteSolution& a = three.sites[static_cast<std::size_t>(m)];
      const SiteSolution& b = two.sites[static_cast<std::size_t>(m)];
      // (the same field: measured 1e-14 relative by the localization method, by the FFT
      // method at its tolerance of 1e-11: at most 2.5e-11)
      EXPECT_NEAR(a.load_per_indenter, b.load_per_indenter, 1e-9 * b.load_per_indenter)
          << to_string(options.method) << " level " << m + 1;
      EXPECT_NEAR(a.max_pressure, b.max_pressure, 1e-9 * b.max_pressure);
      EXPECT_NEAR(a.contact_radius, b.contact_radius, 1e-9 * b.contact_radius);
    }
  }
}

TEST(LevelAttribution, TheLevelsLoadsSumToTheCellsAndALevelOutOfContactCarriesNothing) {
  // Apart (l = 1, both methods) and joined (l = 0.5 near level 3's entry, where the coarse grid
  // joins level 1's and 2's spots): one indenter of every level carries the load per cell,
  // p-bar times the cell's area.
  struct Case {
    double l;
    double pbar;
    SolverOptions options;
  };
  for (const Case& c : {Case{1.0, 0.02, localization()}, Case{1.0, 0.02, fft_on(250, 432)},
                        Case{0.5, 0.21, fft_on(224, 384)}, Case{0.5, 0.21, fft_on(896, 1536)}}) {
    const Problem problem = fig6_heights(c.l);
    const Solution s = solve(problem, LoadSpec{LoadKind::nominal_pressure, c.pbar}, c.options);
    double sum = 0.0;
    for (const SiteSolution& site : s.sites) sum += site.load_per_indenter;
    const double cell = c.pbar * problem.lattice.cell_area();
    // (rounding: 1e-12 relative measured)
    EXPECT_NEAR(sum, cell, 1e-9 * cell) << to_string(c.options.method) << " l = " << c.l;
    const SiteSolution& lowest = s.sites[2];
    ASSERT_FALSE(lowest.in_contact) << "level 3 does not touch below its entry load";
    EXPECT_EQ(lowest.load_per_indenter, 0.0);
    EXPECT_EQ(lowest.max_pressure, 0.0);
    EXPECT_EQ(lowest.contact_radius, 0.0);
    ASSERT_TRUE(lowest.gap.has_value());
    EXPECT_GT(*lowest.gap, 0.0);
  }
}

TEST(LevelAttribution, AGridThatJoinsTwoLevelsSpotsGivesThemTheirOwnLoads) {
  // At l = 0.5 and pbar = 0.21 E* the crease between level 1's and 2's spots is about a pixel
  // of 448 x 768 wide: that grid joins the spots, 896 x 1536 keeps them apart. Each level's
  // load and peak are those of its own surface on both (measured: 2e-6 and 3e-6 apart); by
  // nearest-centre attribution the joined grid moved tens of per cent between levels.
  const Problem problem = fig6_heights(0.5);
  const LoadSpec load{LoadKind::nominal_pressure, 0.21};
  const Solution joined = solve(problem, load, fft_on(448, 768));
  const Solution apart = solve(problem, load, fft_on(896, 1536));
  ASSERT_TRUE(joined.spots_joined.value_or(false));
  ASSERT_FALSE(apart.spots_joined.value_or(true));
  for (int m = 0; m < 2; ++m) {
    const SiteSolution& a = joined.sites[static_cast<std::size_t>(m)];
    const SiteSolution& b = apart.sites[static_cast<std::size_t>(m)];
    EXPECT_TRUE(a.in_contact && b.in_contact);
    // a first-order grid error of the pressure field, not of the attribution
    EXPECT_NEAR(a.load_per_indenter, b.load_per_indenter, 1e-4 * b.load_per_indenter);
    EXPECT_NEAR(a.max_pressure, b.max_pressure, 1e-4 * b.max_pressure);
    // each level's radius is that of its own share of the joined spot
    EXPECT_NEAR(a.contact_radius, b.contact_radius, 3e-3 * b.contact_radius);
  }
}

TEST(LevelAttribution, RefinementDoesNotStopOnGridsThatJoinWhatAFinerOneKeepsApart) {
  // The same case with the automatic grids: 224 x 384 and 448 x 768 both join the spots (the
  // same wrong topology twice), 896 x 1536 parts them. The refinement must reach 896 x 1536,
  // and without a finer grid of the same topology it cannot claim the target.
  SolverOptions options;
  options.method = Method::fft;
  options.entry_loads = false;
  const Solution s = solve(fig6_heights(0.5), LoadSpec{LoadKind::nominal_pressure, 0.21}, options);
  ASSERT_TRUE(s.fft);
  const PeriodicGrid& last = s.fft->grids.back();
  EXPECT_GE(last.nx, 896);
  EXPECT_FALSE(s.spots_joined.value_or(true));
  ASSERT_TRUE(s.discretisation_error);
  EXPECT_FALSE(s.discretisation_error->same_topology);
  ASSERT_TRUE(s.fft->target_met.has_value());
  EXPECT_FALSE(*s.fft->target_met);
  EXPECT_NE(s.fft->refinement_note.find("topology"), std::string::npos) << s.fft->refinement_note;
  // Every level in contact is reported so, each radius that of its own share: the circles of
  // the levels' radii, one per indenter, hold the contact area (the two indenters of a level
  // in the cell are images of each other under the lattice's symmetry, so their areas are
  // equal). The joined grid gave level 1 the whole spot, a = 0.364, and level 2 none.
  EXPECT_TRUE(s.sites[0].in_contact && s.sites[1].in_contact);
  const double cell = s.fft->field.grid.lx * s.fft->field.grid.ly;
  double circles = 0.0;
  for (const SiteSolution& site : s.sites)
    circles += site.indenters * M_PI * site.contact_radius * site.contact_radius;
  EXPECT_NEAR(circles, s.contact_area_fraction * cell, 1e-9 * cell);
}
