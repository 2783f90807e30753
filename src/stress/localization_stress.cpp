/// Stresses from the localization solution: Boussinesq's point-force solution integrated over the
/// spots around the point of interest, plus the nominal pressure over the rest of the surface.
///
/// Far part. Around the projection x0 of the point, every point x of the spots' pressure carries
/// the weight w(|x - x0|): 1 up to rho_1, falling smoothly to 0 at rho_1 + W. The surface carries
/// the nominal pressure p-bar (1 - w(|x - x0|)) as well, a superposition of uniform pressures
/// outside circles centred on x0: p-bar (1 - w(rho)) = p-bar int (-w'(s)) H(rho - s) ds. On the
/// axis of each circle the field is closed-form (a uniform load everywhere, with the chosen mean
/// in-plane stress, minus the disc), so the far part is a one-dimensional quadrature over s. A
/// smooth w makes the difference between the spots and the nominal pressure they stand for (a
/// lattice sum against its integral) fall off rapidly with W; W = 0 is the seed's sharp circle.
///
/// Spots. Away from the spot (distance from the point to the disc above 0.25a) product rules in
/// r = a sin t (Gauss–Legendre in t) and theta (trapezoid), coarser the farther the spot,
/// integrate the kernel; the pressure at their nodes is evaluated once. Closer, the integral is
/// taken in polar coordinates (rho, phi) around x0: for each rho the circle's part inside the spot
/// is an arc (whose ends, where p vanishes like a square root, a cosine substitution smooths), and
/// the kernel's dependence on phi has only the harmonics 0, 1, 2, so five angular moments of p per
/// circle suffice. The radial panels are graded geometrically toward rho = 0 on the scale of z,
/// and mapped so that square-root behaviour at their ends costs no accuracy.
/// On the full circles rho < a - d, the local pressure p(x0) is subtracted and its field added
/// back as that of a uniform disc (closed form), so that at z -> 0 the integrand stays regular and
/// sigma_zz = -p(x0), sigma_xx + sigma_yy = -(1 + 2 nu) p(x0) come out exactly.
#include "pericontact/stress/localization_stress.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "pericontact/error.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/numerics/quadrature.hpp"
#include "pericontact/resources.hpp"
#include "pericontact/stress/periodic_stress.hpp"

namespace pericontact {
namespace {

constexpr double kPi = std::numbers::pi;

void add(StressTensor& s, const StressTensor& t, double f = 1.0) {
  s.sxx += f * t.sxx, s.syy += f * t.syy, s.szz += f * t.szz;
  s.sxy += f * t.sxy, s.sxz += f * t.sxz, s.syz += f * t.syz;
}

/// The radial factors of the point-force field at horizontal distance rho and depth z:
/// sigma_theta-like term `st` and D = (sigma_r - sigma_theta) / rho^2, written without 1/rho^2
/// cancellations (1 - z/r = rho^2 / (r (r + z))), with one square root and two reciprocals so
/// that loops over quadrature nodes vectorise.
struct RadialFactors {
  double st, D, zz, xz;  ///< xz: the factor of dx in sigma_xz
};
inline RadialFactors radial_factors(double rho2, double z, double nu) {
  const double c = 0.5 / kPi;
  const double m = 1.0 - 2.0 * nu;
  const double r = std::sqrt(rho2 + z * z);
  const double ir = 1.0 / r, irz = 1.0 / (r + z);
  const double ir3 = ir * ir * ir, ir5 = ir3 * ir * ir;
  const double xz = -3.0 * c * z * z * ir5;
  return {-m * c * (ir * irz - z * ir3), c * (m * (2.0 * r + z) * ir3 * irz * irz - 3.0 * z * ir5),
          xz * z, xz};
}

/// The radial factors of Cerruti's point-force field (a unit tangential force along x at the
/// origin) at horizontal offset (X, Y), rho^2 = X^2 + Y^2, depth z, r = |(X, Y, z)| (Johnson 2.19
/// gathered by powers of X and Y):
///   sigma_xx = g1 X + g3 X^3,   sigma_yy = g1y X + g3 X Y^2,   sigma_xy = gy Y + g3 X^2 Y,
///   sigma_zz = A z^2 X,         sigma_xz = A z X^2,            sigma_yz = A z X Y,
/// A = -3 / (2 pi r^5); the rest carry (1 - 2 nu) / (2 pi). No term cancels another at any
/// rho / z. A force along y is the same with x and y exchanged.
struct CerrutiFactors {
  double g1, g1y, gy, g3, A;
};
inline CerrutiFactors cerruti_factors(double rho2, double z, double nu) {
  const double b = (1.0 - 2.0 * nu) * 0.5 / kPi;
  const double r = std::sqrt(rho2 + z * z);
  const double ir = 1.0 / r, irz = 1.0 / (r + z);
  const double ir3 = ir * ir * ir, irz2 = irz * irz;
  const double A = -1.5 / kPi * ir3 * ir * ir;
  return {b * (ir3 - 3.0 * ir * irz2), b * (ir3 - ir * irz2), -b * ir * irz2,
          A + b * (ir3 * irz2 + 2.0 * ir * ir * irz2 * irz), A};
}

/// The field on the axis of a uniform tangential traction q along (fx, fy) on the disc of radius
/// `radius`: only sigma_xz, sigma_yz = -q (fx, fy) (1 - 3z / 2R + z^3 / 2R^3), R^2 = radius^2 +
/// z^2 (the other components vanish there by the disc's symmetry).
StressTensor uniform_shear_disc_axis_stress(double q, double fx, double fy, double radius,
                                            double z) {
  StressTensor s;
  const double R = std::sqrt(radius * radius + z * z);
  if (R == 0.0) return s;
  const double zr = z / R;
  const double h = 1.0 - 1.5 * zr + 0.5 * zr * zr * zr;
  s.sxz = -q * fx * h;
  s.syz = -q * fy * h;
  return s;
}

/// C-infinity step: 0 at u <= 0, 1 at u >= 1, and its derivative.
double smooth_step(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  const double f = std::exp(-1.0 / u), g = std::exp(-1.0 / (1.0 - u));
  return f / (f + g);
}
double smooth_step_derivative(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double f = std::exp(-1.0 / u), g = std::exp(-1.0 / (1.0 - u));
  const double df = f / (u * u), dg = -g / ((1.0 - u) * (1.0 - u));
  return (df * (f + g) - f * (df + dg)) / ((f + g) * (f + g));
}

/// Product rule on the disc r < a: r = a sin t, Gauss–Legendre in t, trapezoid in theta; the
/// nodes' pressure times weight, scaled so that the rule carries exactly the force `load`.
template <class Rule>
Rule disc_rule(int radial, int angular, double a, double load,
               const std::function<double(double, double)>& pressure) {
  const GaussLegendre rule(radial, 0.0, 0.5 * kPi);
  Rule out;
  double total = 0.0;
  for (int i = 0; i < radial; ++i) {
    const double t = rule.nodes[i];
    const double r = a * std::sin(t);
    const double w = rule.weights[i] * a * a * std::sin(t) * std::cos(t) * 2.0 * kPi / angular;
    for (int j = 0; j < angular; ++j) {
      const double theta = 2.0 * kPi * (j + 0.5) / angular;
      out.x.push_back(r * std::cos(theta));
      out.y.push_back(r * std::sin(theta));
      out.force.push_back(w * pressure(r, theta));
      total += out.force.back();
    }
  }
  if (total > 0.0)
    for (double& f : out.force) f *= load / total;
  return out;
}

// Product rules by the distance from the point to the disc, in units of a (the trapezoid's
// error falls like (a / distance)^n with n nodes on the circle): {distance, radial, angular}.
struct RuleLevel {
  double distance;
  int radial, angular;
};
constexpr std::array<RuleLevel, 7> kRules{{{12.0, 3, 6},
                                           {6.0, 4, 8},
                                           {3.0, 6, 12},
                                           {1.5, 8, 16},
                                           {1.0, 12, 24},
                                           {0.5, 24, 48},
                                           {0.25, 32, 96}}};
constexpr int kPanelNodes = 12;   // Gauss–Legendre nodes per radial panel (near scheme)
constexpr int kArcNodes = 24;     // per arc of a circle crossing the spot's edge
constexpr int kCircleNodes = 32;  // per full circle inside the spot
constexpr double kGrading = 4.0;  // ratio of successive radial panels from rho = 0
constexpr int kBlendNodes = 32;   // in the blend ring of the far part
// The blend w(rho) weighs the spots' quadrature nodes through a table (linear interpolation;
// its error, below 1e-8, is what the spots and the nominal pressure see differently).
constexpr int kWindowIntervals = 8192;

}  // namespace

StressTensor boussinesq_point_force(double dx, double dy, double z, double nu) {
  const auto f = radial_factors(dx * dx + dy * dy, z, nu);
  return {f.st + f.D * dx * dx, f.st + f.D * dy * dy, f.zz, f.D * dx * dy, f.xz * dx, f.xz * dy};
}

StressTensor cerruti_point_force(double dx, double dy, double z, double nu, double fx, double fy) {
  const auto f = cerruti_factors(dx * dx + dy * dy, z, nu);
  const double X = dx, Y = dy;
  StressTensor s;
  // along x
  s.sxx = fx * (f.g1 * X + f.g3 * X * X * X) + fy * (f.g1y * Y + f.g3 * Y * X * X);
  s.syy = fx * (f.g1y * X + f.g3 * X * Y * Y) + fy * (f.g1 * Y + f.g3 * Y * Y * Y);
  s.sxy = fx * (f.gy * Y + f.g3 * X * X * Y) + fy * (f.gy * X + f.g3 * Y * Y * X);
  s.szz = f.A * z * z * (fx * X + fy * Y);
  s.sxz = f.A * z * X * (fx * X + fy * Y);
  s.syz = f.A * z * Y * (fx * X + fy * Y);
  return s;
}

StressTensor uniform_disc_axis_stress(double p, double radius, double z, double nu) {
  StressTensor s;
  const double R = std::sqrt(radius * radius + z * z);
  if (R == 0.0) return s;
  const double zr = z / R, zr3 = zr * zr * zr;
  s.szz = -p * (1.0 - zr3);
  s.sxx = s.syy = -0.5 * p * ((1.0 + 2.0 * nu) - 2.0 * (1.0 + nu) * zr + zr3);
  return s;
}

namespace {

/// A spot laid on the map: its centre in the cell, radius and tabulated pressure.
struct MapSpot {
  Vec2 centre;
  double a;
  const SpotPressureTable* table;
};

/// Checks that `grid` is the lattice's rectangular cell and returns the cell.
RectangularCell map_cell(const Lattice& lattice, const PeriodicGrid& grid, const char* caller) {
  const RectangularCell cell = rectangular_cell(lattice);
  if (std::abs(cell.lx - grid.lx) > 1e-9 * cell.lx || std::abs(cell.ly - grid.ly) > 1e-9 * cell.ly)
    throw std::invalid_argument(std::string(caller) + ": the grid " + format_value(grid.lx) +
                                " x " + format_value(grid.ly) +
                                " must be the lattice's rectangular cell, " +
                                format_value(cell.lx) + " x " + format_value(cell.ly));
  return cell;
}

/// The spots' pressure on the pixels, each pixel the mean of n x n point values (the spots and
/// their periodic images in the eight neighbouring cells).
std::vector<double> pressure_map(const std::vector<MapSpot>& spots, const PeriodicGrid& grid,
                                 int subsamples) {
  const int n = std::max(1, subsamples);
  std::vector<double> p(grid.size(), 0.0);
#pragma omp parallel for schedule(static) num_threads(default_threads())
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j) {
      double sum = 0.0;
      for (int si = 0; si < n; ++si)
        for (int sj = 0; sj < n; ++sj) {
          const double x = (i + (si + 0.5) / n) * grid.dx(), y = (j + (sj + 0.5) / n) * grid.dy();
          for (const MapSpot& c : spots)
            for (int u = -1; u <= 1; ++u)
              for (int v = -1; v <= 1; ++v) {
                const double dx = x - c.centre[0] - u * grid.lx, dy = y - c.centre[1] - v * grid.ly;
                const double r = std::sqrt(dx * dx + dy * dy);
                if (r < c.a) sum += (*c.table)(r, std::atan2(dy, dx));
              }
        }
      p[static_cast<std::size_t>(i) * grid.ny + j] = sum / (n * n);
    }
  return p;
}

}  // namespace

std::vector<double> localization_pressure_map(const Lattice& lattice,
                                              const SingleLevelSolution& solution,
                                              const PeriodicGrid& grid, int subsamples) {
  const RectangularCell cell = map_cell(lattice, grid, "localization_pressure_map");
  const SpotPressureTable table(solution.pressure);
  std::vector<MapSpot> spots;
  for (const Vec2& c : cell.centres) spots.push_back({c, solution.contact_radius, &table});
  return pressure_map(spots, grid, subsamples);
}

std::vector<double> multi_level_pressure_map(const Problem& problem,
                                             const MultiLevelSolution& solution,
                                             const PeriodicGrid& grid, int subsamples) {
  const RectangularCell cell = map_cell(problem.lattice, grid, "multi_level_pressure_map");
  std::vector<SpotPressureTable> tables;
  tables.reserve(solution.levels.size());
  std::vector<int> table_of(solution.levels.size(), -1);
  for (std::size_t m = 0; m < solution.levels.size(); ++m)
    if (solution.levels[m].in_contact) {
      table_of[m] = static_cast<int>(tables.size());
      tables.emplace_back(solution.levels[m].pressure);
    }
  std::vector<MapSpot> spots;
  for (const CellIndenter& c : cell_indenters(problem, cell))
    if (table_of[c.site] >= 0)
      spots.push_back(
          {c.position, solution.levels[c.site].contact_radius, &tables[table_of[c.site]]});
  return pressure_map(spots, grid, subsamples);
}

SpotStressOptions resolve_spot_options(const Lattice& lattice, SpotStressOptions options) {
  const double l = lattice.nearest_distance();
  if (options.near_radius <= 0.0) options.near_radius = 2.0 * l;
  if (options.near_radius < 1.5 * l || options.near_radius > kMaxSpotReach * l)
    throw InputError("near_radius", format_value(options.near_radius),
                     "must be at least 1.5 times the nearest-neighbour distance and at most " +
                         format_value(kMaxSpotReach) + " times it, [" + format_value(1.5 * l) +
                         ", " + format_value(kMaxSpotReach * l) +
                         "] (the stresses stop changing a few distances out)");
  if (options.blend_width < 0.0) options.blend_width = 2.0 * l;
  if (options.blend_width > kMaxSpotReach * l)
    throw InputError("blend_width", format_value(options.blend_width),
                     "must lie in [0, " + format_value(kMaxSpotReach * l) + "], at most " +
                         format_value(kMaxSpotReach) + " nearest-neighbour distances");
  return options;
}

LocalizationStress::LocalizationStress(const Lattice& lattice, const SingleLevelSolution& solution,
                                       double poisson, MeanStress convention,
                                       SpotStressOptions options, const Friction& friction)
    : LocalizationStress(
          lattice, solution.contact_radius, solution.load_per_indenter,
          [table = std::make_shared<SpotPressureTable>(solution.pressure)](double r, double t) {
            return (*table)(r, t);
          },
          poisson, convention, options, friction) {}

LocalizationStress::LocalizationStress(const Lattice& lattice, double contact_radius,
                                       double load_per_indenter,
                                       std::function<double(double, double)> pressure,
                                       double poisson, MeanStress convention,
                                       SpotStressOptions options, const Friction& friction)
    : lattice_(lattice),
      a_(contact_radius),
      load_(load_per_indenter),
      pressure_(std::move(pressure)),
      poisson_(poisson),
      friction_(friction) {
  if (!(poisson > -1.0 && poisson <= 0.5))
    throw InputError("material.halfspace_nu", format_value(poisson), "must lie in (-1, 0.5]");
  friction_.validate();
  const double l = lattice.nearest_distance();
  if (!(a_ > 0.0) || !(a_ < 0.5 * l))
    throw std::invalid_argument("LocalizationStress: the contact radius " + format_value(a_) +
                                " must lie in (0, half the nearest-neighbour distance " +
                                format_value(0.5 * l) + ")");
  nominal_ = load_ * lattice.density();
  mean_in_plane_ = mean_in_plane_stress(convention, 1.0, poisson);
  const SpotStressOptions resolved = resolve_spot_options(lattice, options);
  near_radius_ = resolved.near_radius;
  blend_width_ = resolved.blend_width;

  // Each rule is scaled to carry exactly the force P, which the nominal pressure N P assumes:
  // the coarse rules' own error in the force would otherwise show deep below, where the far
  // spots' share dominates.
  for (const RuleLevel& level : kRules)
    rules_.push_back(disc_rule<Rule>(level.radial, level.angular, a_, load_, pressure_));

  // Every lattice point whose spot reaches within rho_1 + W of some point of the primitive cell
  // (a cell of the reduced basis: the box searched holds about the points of the disc).
  const auto [u, v] = lattice.reduced_vectors();
  const double reach = near_radius_ + blend_width_ + a_ +
                       std::max({std::hypot(u[0], u[1]), std::hypot(v[0], v[1]),
                                 std::hypot(u[0] + v[0], u[1] + v[1])});
  const double area = lattice.cell_area();
  const int imax = static_cast<int>(std::ceil(reach * std::hypot(v[0], v[1]) / area)) + 1;
  const int jmax = static_cast<int>(std::ceil(reach * std::hypot(u[0], u[1]) / area)) + 1;
  for (int i = -imax; i <= imax; ++i)
    for (int j = -jmax; j <= jmax; ++j) {
      const Vec2 c{i * u[0] + j * v[0], i * u[1] + j * v[1]};
      if (std::hypot(c[0], c[1]) <= reach) sites_.push_back(c);
    }

  if (blend_width_ > 0.0) {
    window_.resize(kWindowIntervals + 2);
    for (int k = 0; k <= kWindowIntervals + 1; ++k)
      window_[k] = 1.0 - smooth_step(static_cast<double>(k) / kWindowIntervals);
    const GaussLegendre rule(kBlendNodes, 0.0, 1.0);
    for (int k = 0; k < kBlendNodes; ++k) {
      blend_s_.push_back(near_radius_ + blend_width_ * rule.nodes[k]);
      blend_w_.push_back(rule.weights[k] * smooth_step_derivative(rule.nodes[k]));
    }
  }
}

double LocalizationStress::window(double rho) const {
  const double u = (rho - near_radius_) / blend_width_ * kWindowIntervals;
  if (u <= 0.0) return 1.0;
  if (u >= kWindowIntervals) return 0.0;
  const int k = static_cast<int>(u);
  const double f = u - k;
  return (1.0 - f) * window_[k] + f * window_[k + 1];
}

StressTensor LocalizationStress::spot_by_rule(const Rule& rule, double ex, double ey, double z,
                                              bool blended) const {
  const double nu = poisson_;
  const double* node_x = rule.x.data();
  const double* node_y = rule.y.data();
  const double* F = rule.force.data();
  const std::size_t n = rule.x.size();
  // The blend's weights in a pass of their own: the window's table lookup in the main loop would
  // keep it from vectorising.
  thread_local std::vector<double> weighted;
  if (blended) {
    weighted.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = ex - node_x[k], dy = ey - node_y[k];
      weighted[k] = F[k] * window(std::sqrt(dx * dx + dy * dy));
    }
    F = weighted.data();
  }
  double sxx = 0.0, syy = 0.0, sxy = 0.0, szz = 0.0, sxz = 0.0, syz = 0.0;
#pragma omp simd reduction(+ : sxx, syy, sxy, szz, sxz, syz)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ex - node_x[k], dy = ey - node_y[k];
    const auto f = radial_factors(dx * dx + dy * dy, z, nu);
    const double force = F[k];
    sxx += force * (f.st + f.D * dx * dx);
    syy += force * (f.st + f.D * dy * dy);
    sxy += force * f.D * dx * dy;
    szz += force * f.zz;
    sxz += force * f.xz * dx;
    syz += force * f.xz * dy;
  }
  if (friction_.active()) {
    // Cerruti's field of the traction mu p along (fx, fy) at the same nodes
    const double mu = friction_.coefficient, fx = friction_.cx(), fy = friction_.cy();
    double txx = 0.0, tyy = 0.0, txy = 0.0, tzz = 0.0, txz = 0.0, tyz = 0.0;
#pragma omp simd reduction(+ : txx, tyy, txy, tzz, txz, tyz)
    for (std::size_t k = 0; k < n; ++k) {
      const double X = ex - node_x[k], Y = ey - node_y[k];
      const auto f = cerruti_factors(X * X + Y * Y, z, nu);
      const double force = F[k];
      const double along = fx * X + fy * Y;  // the offset's component along the traction
      txx += force * (f.g1 * fx * X + f.g1y * fy * Y + f.g3 * X * X * along);
      tyy += force * (f.g1y * fx * X + f.g1 * fy * Y + f.g3 * Y * Y * along);
      txy += force * (f.gy * (fx * Y + fy * X) + f.g3 * X * Y * along);
      tzz += force * f.A * z * z * along;
      txz += force * f.A * z * X * along;
      tyz += force * f.A * z * Y * along;
    }
    sxx += mu * txx, syy += mu * tyy, sxy += mu * txy;
    szz += mu * tzz, sxz += mu * txz, syz += mu * tyz;
  }
  StressTensor s;
  s.sxx = sxx, s.syy = syy, s.sxy = sxy, s.szz = szz, s.sxz = sxz, s.syz = syz;
  return s;
}

StressTensor LocalizationStress::spot_near(double ex, double ey, double z) const {
  // (ex, ey): the point's projection relative to the spot centre.
  static const GaussLegendre panel(kPanelNodes, 0.0, 1.0);
  static const GaussLegendre arc(kArcNodes, 0.0, kPi);
  static const auto circle = [] {
    std::array<std::array<double, 2>, kCircleNodes> nodes{};
    for (int j = 0; j < kCircleNodes; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / kCircleNodes;
      nodes[j] = {std::cos(phi), std::sin(phi)};
    }
    return nodes;
  }();
  const double a = a_, nu = poisson_;
  const bool sliding = friction_.active();
  const double mu = friction_.coefficient, fx = friction_.cx(), fy = friction_.cy();
  const double d = std::hypot(ex, ey);
  const double towards = std::atan2(-ey, -ex);  // direction from the point to the spot centre
  const double lo = std::max(0.0, d - a), hi = d + a;
  const double inner = std::max(0.0, a - d);  // circles of smaller radius lie inside the spot
  double p0 = d < a ? pressure_(d, std::atan2(ey, ex)) : 0.0;
  if (!std::isfinite(p0)) {
    // An unbounded pressure here (a cone's tip): the stress at the surface point is unbounded;
    // below it the integral converges without the subtraction.
    if (z == 0.0) {
      const double inf = std::numeric_limits<double>::infinity();
      return {-inf, -inf, -inf, 0.0, 0.0, 0.0};
    }
    p0 = 0.0;
  }

  std::vector<double> breaks{lo, hi};
  if (inner > lo && inner < hi) breaks.push_back(inner);
  // Below the surface the integrand varies on the scale of z near rho = 0; at z = 0 (the local
  // pressure subtracted) on the scale of the distance to the spot's edge.
  const double scale = 0.25 * std::max({z, lo, z == 0.0 ? inner : 0.0, 1e-4 * a});
  for (double g = scale; lo + g < hi; g *= kGrading) breaks.push_back(lo + g);
  std::sort(breaks.begin(), breaks.end());

  StressTensor s;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double r0 = breaks[b], r1 = breaks[b + 1];
    if (r1 - r0 <= 1e-14 * a) continue;
    for (int k = 0; k < kPanelNodes; ++k) {
      // rho = r0 + (r1 - r0)(3u^2 - 2u^3): square-root behaviour at a panel's end (the spot's
      // edge reached by a full circle, or an arc closing) becomes smooth in u.
      const double u = panel.nodes[k];
      const double rho = r0 + (r1 - r0) * u * u * (3.0 - 2.0 * u);
      const double wr = (r1 - r0) * 6.0 * u * (1.0 - u) * panel.weights[k] * rho;
      // Angular moments of p on the circle of radius rho around the point.
      double m0 = 0.0, c1 = 0.0, s1 = 0.0, c2 = 0.0, s2 = 0.0;
      double ccc = 0.0, ccs = 0.0, css = 0.0, sss = 0.0;  // the cubic ones (Cerruti's kernel)
      auto sample = [&](double c, double sn, double w) {
        const double px = ex + rho * c, py = ey + rho * sn;
        const double value = w * pressure_(std::sqrt(px * px + py * py), std::atan2(py, px));
        m0 += value, c1 += value * c, s1 += value * sn;
        c2 += value * (c * c - sn * sn), s2 += value * 2.0 * c * sn;
        if (sliding) {
          ccc += value * c * c * c, ccs += value * c * c * sn;
          css += value * c * sn * sn, sss += value * sn * sn * sn;
        }
      };
      const bool full = rho < inner;
      if (full && d <= 1e-9 * a) {
        // a circle around the spot centre: the pressure is smooth along it (trapezoid rule)
        for (int j = 0; j < kCircleNodes; ++j)
          sample(circle[j][0], circle[j][1], 2.0 * kPi / kCircleNodes);
        m0 -= 2.0 * kPi * p0;  // added back below as a uniform disc
      } else if (full) {
        // nodes clustered toward the spot's nearest edge, where the circle comes closest to
        // it: phi = towards + pi cos t puts both ends of t at the edge's direction
        for (int j = 0; j < kArcNodes; ++j) {
          const double t = arc.nodes[j];
          const double phi = towards + kPi * std::cos(t);
          sample(std::cos(phi), std::sin(phi), arc.weights[j] * kPi * std::sin(t));
        }
        m0 -= 2.0 * kPi * p0;
      } else {
        const double cos_alpha = (rho * rho + d * d - a * a) / (2.0 * rho * d);
        if (cos_alpha >= 1.0) continue;
        const double alpha = cos_alpha <= -1.0 ? kPi : std::acos(cos_alpha);
        for (int j = 0; j < kArcNodes; ++j) {
          const double t = arc.nodes[j];
          const double phi = towards + alpha * std::cos(t);
          sample(std::cos(phi), std::sin(phi), arc.weights[j] * alpha * std::sin(t));
        }
      }
      // The source sits at +rho (cos phi, sin phi) from the point: the kernel's offset (point
      // minus source) is -rho (cos phi, sin phi), which flips the sign of the dx, dy terms.
      const auto f = radial_factors(rho * rho, z, nu);
      const double dd = f.D * rho * rho;
      s.sxx += wr * (f.st * m0 + 0.5 * dd * (m0 + c2));
      s.syy += wr * (f.st * m0 + 0.5 * dd * (m0 - c2));
      s.sxy += wr * 0.5 * dd * s2;
      s.szz += wr * f.zz * m0;
      s.sxz -= wr * f.xz * rho * c1;
      s.syz -= wr * f.xz * rho * s1;
      if (sliding) {
        // Cerruti's kernel at the offset (X, Y) = -rho (cos phi, sin phi), by the moments:
        // X = -rho c, X^3 = -rho^3 c^3, X^2 = rho^2 c^2, X Y = rho^2 c s, ...
        const auto g = cerruti_factors(rho * rho, z, nu);
        const double r3 = rho * rho * rho, r2 = rho * rho, w = wr * mu;
        const double cc = 0.5 * (m0 + c2), ss = 0.5 * (m0 - c2), cs = 0.5 * s2;
        s.sxx -= w * (fx * (g.g1 * rho * c1 + g.g3 * r3 * ccc) +
                      fy * (g.g1y * rho * s1 + g.g3 * r3 * ccs));
        s.syy -= w * (fx * (g.g1y * rho * c1 + g.g3 * r3 * css) +
                      fy * (g.g1 * rho * s1 + g.g3 * r3 * sss));
        s.sxy -= w * (fx * (g.gy * rho * s1 + g.g3 * r3 * ccs) +
                      fy * (g.gy * rho * c1 + g.g3 * r3 * css));
        s.szz -= w * g.A * z * z * rho * (fx * c1 + fy * s1);
        s.sxz += w * g.A * z * r2 * (fx * cc + fy * cs);
        s.syz += w * g.A * z * r2 * (fx * cs + fy * ss);
      }
    }
  }
  if (p0 != 0.0 && inner > 0.0) {
    add(s, uniform_disc_axis_stress(p0, inner, z, nu));
    if (sliding) add(s, uniform_shear_disc_axis_stress(mu * p0, fx, fy, inner, z));
  }
  return s;
}

StressTensor LocalizationStress::far_field(double z, int sites_within) const {
  // Unit nominal pressure outside the circle of radius s centred on the point, on its axis.
  const double nu = poisson_;
  // With friction the nominal traction mu p-bar outside the circle too: a uniform shear minus
  // its disc.
  const double mu = friction_.coefficient, fx = friction_.cx(), fy = friction_.cy();
  auto outside = [&](double radius) {
    StressTensor t = uniform_disc_axis_stress(-1.0, radius, z, nu);
    t.szz -= 1.0;
    t.sxx += mean_in_plane_;
    t.syy += mean_in_plane_;
    if (mu > 0.0) {
      add(t, uniform_shear_disc_axis_stress(-mu, fx, fy, radius, z));
      t.sxz -= mu * fx;
      t.syz -= mu * fy;
    }
    return t;
  };
  StressTensor s;
  if (blend_width_ > 0.0) {
    for (std::size_t k = 0; k < blend_s_.size(); ++k) add(s, outside(blend_s_[k]), blend_w_[k]);
  } else {
    const double A = std::sqrt(sites_within / (kPi * lattice_.density()));
    s = outside(A);
  }
  StressTensor out;
  add(out, s, nominal_);
  return out;
}

StressTensor LocalizationStress::at(double x, double y, double z) const {
  if (!(z >= 0.0)) throw InputError("z", format_value(z), "depths must be >= 0");
  // Reduce the projection to the primitive cell (the field is periodic).
  const Vec2 u = lattice_.first(), v = lattice_.second();
  const double det = u[0] * v[1] - u[1] * v[0];
  const double fu = std::floor((x * v[1] - y * v[0]) / det);
  const double fv = std::floor((u[0] * y - u[1] * x) / det);
  const double x0 = x - fu * u[0] - fv * v[0], y0 = y - fu * u[1] - fv * v[1];

  const double rho1 = near_radius_, rho2 = near_radius_ + blend_width_;
  StressTensor s;
  int within = 0;
  for (const Vec2& c : sites_) {
    const double ex = x0 - c[0], ey = y0 - c[1];
    const double d = std::sqrt(ex * ex + ey * ey);
    // The blend weighs each point of a spot's pressure by w(|x - x0|), as the nominal pressure
    // is weighed by 1 - w: both sides then share the same window (weighing whole spots by the
    // centre's distance would leave an error of order (a / W)^2 deep below).
    bool blended = false;
    if (blend_width_ > 0.0) {
      if (d - a_ >= rho2) continue;
      blended = d + a_ > rho1;
    } else if (d > rho1) {
      continue;
    }
    ++within;
    const double gap = std::max(0.0, d - a_);
    const double distance = std::sqrt(gap * gap + z * z);
    std::size_t level = 0;
    while (level < kRules.size() && distance < kRules[level].distance * a_) ++level;
    add(s, level < kRules.size() ? spot_by_rule(rules_[level], ex, ey, z, blended)
                                 : spot_near(ex, ey, z));
  }
  add(s, far_field(z, within));
  return s;
}

std::vector<StressTensor> LocalizationStress::profile(double x, double y,
                                                      const std::vector<double>& depths) const {
  std::vector<StressTensor> out(depths.size());
  for (double z : depths)
    if (!(z >= 0.0)) throw InputError("z", format_value(z), "depths must be >= 0");
  const long n = static_cast<long>(depths.size());
#pragma omp parallel for schedule(dynamic) num_threads(default_threads())
  for (long k = 0; k < n; ++k) out[k] = at(x, y, depths[k]);
  return out;
}

}  // namespace pericontact
