#pragma once
/// Stresses inside the elastic half-space from the localization method's solution: Boussinesq's
/// point-force field over the spots around the point, the nominal pressure beyond.
#include <functional>
#include <vector>

#include "pericontact/geometry/friction.hpp"
#include "pericontact/geometry/lattice.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/localization/multi_level_solver.hpp"
#include "pericontact/stress/stress_tensor.hpp"

namespace pericontact {

/// The stress at (dx, dy, z) of a unit normal force pressing on the surface at the origin
/// (Boussinesq's solution), for the Poisson ratio nu; z > 0, or z = 0 away from the origin.
StressTensor boussinesq_point_force(double dx, double dy, double z, double poisson);

/// The stress at (dx, dy, z) of a unit tangential force along (fx, fy) (a unit vector) acting on
/// the surface at the origin (Cerruti's solution, Johnson, Contact Mechanics, 2.19, rotated),
/// for the Poisson ratio nu; z > 0, or z = 0 away from the origin. The traction's sign is the
/// half-space's: sigma_xz = -q_x at the surface under a traction q (as PeriodicStress).
StressTensor cerruti_point_force(double dx, double dy, double z, double poisson, double fx,
                                 double fy);

/// A uniform pressure p on the disc of radius A centred on the axis, at depth z on the axis
/// (closed form): sigma_zz = -p (1 - z^3/R^3), sigma_xx = sigma_yy = -(p/2) ((1 + 2 nu) -
/// 2 (1 + nu) z/R + z^3/R^3), R = sqrt(A^2 + z^2); the shears vanish.
StressTensor uniform_disc_axis_stress(double pressure, double radius, double z, double poisson);

/// The localization solution's pressure on the pixels of a grid of the lattice's rectangular
/// cell (spot centres at the cell's indenter centres and their periodic images), each pixel the
/// mean of `subsamples` x `subsamples` point values: the same pressure as a periodic field, for
/// PeriodicStress or a comparison with the FFT method. Throws InputError where the lattice has
/// no rectangular cell, std::invalid_argument where the grid is not that cell.
std::vector<double> localization_pressure_map(const Lattice& lattice,
                                              const SingleLevelSolution& solution,
                                              const PeriodicGrid& grid, int subsamples = 4);

/// The multi-level localization solution's pressure on the pixels of a grid of the lattice's
/// rectangular cell: each level's spot pressure about every indenter of that level (and their
/// periodic images), each pixel the mean of `subsamples` x `subsamples` point values. Throws as
/// localization_pressure_map().
std::vector<double> multi_level_pressure_map(const Problem& problem,
                                             const MultiLevelSolution& solution,
                                             const PeriodicGrid& grid, int subsamples = 4);

/// How the localization method's stresses treat the spots around the point of interest.
struct SpotStressOptions {
  /// rho_1: spots whose centres lie within this distance of the point's projection carry their
  /// own pressure in full. 0 = twice the nearest-neighbour distance.
  double near_radius = 0.0;
  /// W: beyond rho_1 the spots hand their share over to the nominal pressure smoothly, over a
  /// ring of this width (a C-infinity blend). 0 = the seed's sharp form: the spots within
  /// rho_1 exactly, the nominal pressure outside the circle of radius A with N pi A^2 = their
  /// number. Negative = the default, twice the nearest-neighbour distance.
  double blend_width = -1.0;
};

/// The most nearest-neighbour distances near_radius and blend_width may reach.
inline constexpr double kMaxSpotReach = 50.0;

/// The options with their defaults filled in for the lattice (near_radius > 0, blend_width >= 0).
/// Throws InputError (key near_radius, blend_width) for a near radius outside 1.5 ...
/// kMaxSpotReach nearest-neighbour distances, a blend width beyond kMaxSpotReach of them.
SpotStressOptions resolve_spot_options(const Lattice& lattice, SpotStressOptions options);

/// Stresses from the localization solution (the seed's way): the Boussinesq solution integrated
/// over the contact spots around the point of interest (with friction, Cerruti's solution for the
/// traction mu p as well), each carrying the central spot's
/// pressure p(r, theta) (translation symmetry of the lattice), plus the nominal pressure p-bar
/// over the rest of the surface, outside a circle centred on the point's projection, whose
/// field on the axis is closed-form. Near the surface the integral over a spot is taken in polar
/// coordinates around the point's projection, the local pressure subtracted and added back in
/// closed form, so that the surface values (sigma_zz = -p and the rest) come out right.
class LocalizationStress {
 public:
  /// `pressure(r, theta)` is the pressure on the spot of radius a centred on every lattice point
  /// (0 for r >= a), P = load_per_indenter the force it carries. With `friction` active every
  /// spot carries the traction mu p along its direction too (full sliding), and the nominal
  /// traction mu p-bar stands for the spots beyond, as p-bar does for their pressure.
  LocalizationStress(const Lattice& lattice, double contact_radius, double load_per_indenter,
                     std::function<double(double, double)> pressure, double poisson,
                     MeanStress convention = MeanStress::seed, SpotStressOptions options = {},
                     const Friction& friction = {});
  /// The same for a localization solution (its pressure tabulated by SpotPressureTable).
  LocalizationStress(const Lattice& lattice, const SingleLevelSolution& solution, double poisson,
                     MeanStress convention = MeanStress::seed, SpotStressOptions options = {},
                     const Friction& friction = {});

  /// The stress at (x, y, z), z >= 0.
  StressTensor at(double x, double y, double z) const;
  /// The stress at (x, y) and the given depths.
  std::vector<StressTensor> profile(double x, double y, const std::vector<double>& depths) const;

  double nominal_pressure() const { return nominal_; }
  double poisson() const { return poisson_; }
  double near_radius() const { return near_radius_; }
  double blend_width() const { return blend_width_; }
  const Friction& friction() const { return friction_; }

 private:
  struct Rule {
    std::vector<double> x, y, force;  ///< nodes on the spot; pressure times quadrature weight
  };
  StressTensor spot_by_rule(const Rule& rule, double ex, double ey, double z, bool blended) const;
  StressTensor spot_near(double ex, double ey, double z) const;
  double window(double rho) const;  ///< w(rho) of the blend
  StressTensor far_field(double z, int sites_within) const;

  Lattice lattice_;
  double a_;
  double load_;
  std::function<double(double, double)> pressure_;
  double poisson_;
  Friction friction_;
  double nominal_;
  double mean_in_plane_;  ///< per unit nominal pressure
  double near_radius_;
  double blend_width_;
  std::vector<Rule> rules_;  ///< product rules, coarse (far spots) to fine
  std::vector<Vec2> sites_;  ///< lattice points whose spots can reach rho_1 + W of a cell point
  std::vector<double> blend_s_, blend_w_;  ///< the blend ring's radii and weights (-w'(s) ds)
  std::vector<double> window_;             ///< w on the blend ring, tabulated
};

}  // namespace pericontact
