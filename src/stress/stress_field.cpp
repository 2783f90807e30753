/// The stress field of a solved problem from either method, and its maxima.
#include "pericontact/stress/stress_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "pericontact/error.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {
namespace {

constexpr int kSearchPoints = 16;  // per primitive-cell edge (localization method)
constexpr int kSearchDepths = 32;  // graded toward the surface: z_k = D (k / 31)^2
constexpr int kCandidates = 3;     // grid maxima refined by the compass search, per measure
constexpr int kDefaultMapPoints = 48;
// Surface points about the spot's edge for the tensile search (localization method): radii in
// units of the contact radius, and points per ring.
constexpr double kEdgeRings[] = {0.9, 0.95, 0.98, 0.995, 1.0, 1.005, 1.02};
constexpr int kEdgeAngles = 64;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The map grid of the localization method: the lattice's rectangular cell, or (for a lattice
/// without one) a box over the primitive cell.
PeriodicGrid localization_map_grid(const Lattice& lattice, const StressFieldOptions& settings) {
  double lx = 0.0, ly = 0.0;
  try {
    const RectangularCell cell = rectangular_cell(lattice);
    lx = cell.lx, ly = cell.ly;
  } catch (const InputError&) {
    const Vec2 u = lattice.first();
    lx = std::hypot(u[0], u[1]);
    ly = lattice.cell_area() / lx;
  }
  int nx = settings.map_nx, ny = settings.map_ny;
  if (nx == 0) {
    nx = kDefaultMapPoints;
    ny = std::clamp(static_cast<int>(std::lround(nx * ly / lx)), 2, 4096);
  }
  return PeriodicGrid{lx, ly, nx, ny};
}

StressTensor tensor_of(const std::array<std::vector<double>, 6>& c, std::size_t k) {
  return {c[0][k], c[1][k], c[2][k], c[3][k], c[4][k], c[5][k]};
}

}  // namespace

void StressFieldOptions::validate() const {
  if (map_nx != 0 || map_ny != 0) {
    if (map_nx < 2 || map_nx > 4096 || map_ny < 2 || map_ny > 4096)
      throw InputError("map_grid",
                       "[" + std::to_string(map_nx) + ", " + std::to_string(map_ny) + "]",
                       "must be [nx, ny], two integers in [2, 4096]");
  }
  if (spot.near_radius < 0.0 || !std::isfinite(spot.near_radius))
    throw InputError("near_radius", format_value(spot.near_radius),
                     "must be > 0 (the exact spots' radius), or 0 for the default");
  if (!std::isfinite(spot.blend_width))
    throw InputError("blend_width", format_value(spot.blend_width),
                     "must be >= 0 (0 = the seed's sharp circle)");
}

StressField::StressField(const Problem& problem, const Solution& solution,
                         const StressFieldOptions& options) {
  const bool coated = !problem.material.coating.empty();
  if (coated && !solution.fft)
    throw InputError("coating.thickness",
                     format_value(problem.material.coating.layers.front().thickness),
                     "the stresses under a [coating] come from the FFT method's solution "
                     "(solver.method = \"fft\")");
  if (coated && !problem.material.halfspace_E)
    throw InputError("coating", "[coating]",
                     "needs the substrate's own modulus, material.halfspace_E");
  const double nu = problem.material.halfspace_nu;
  const Lattice& lattice = problem.lattice;
  nominal_ = solution.nominal_pressure;
  contact_scale_ = solution.contact_radius;
  layer_scale_ = lattice.nearest_distance();
  if (solution.localization) {
    localization_ = std::make_unique<LocalizationStress>(
        lattice, *solution.localization, nu, options.mean_stress, options.spot, options.friction);
    grid_ = localization_map_grid(lattice, options);
    // The spots stand at the site's position (the localization solution is about its centre).
    origin_ = problem.basis.front().position;
    spot_ = origin_;
    const Vec2 hole = lattice.deepest_hole();
    gap_ = {hole[0] + origin_[0], hole[1] + origin_[1]};
    first_ = lattice.first();
    second_ = lattice.second();
    return;
  }
  if (solution.multi_level) {
    // The levels' pressures on a grid of the cell, about 16 pixels per smallest spot radius.
    const RectangularCell cell = rectangular_cell(lattice);
    double smallest = 0.5 * problem.nearest_indenter_distance();
    for (const LevelSolution& level : solution.multi_level->levels)
      if (level.in_contact) smallest = std::min(smallest, level.contact_radius);
    const double dx = std::max(smallest / 16.0, cell.lx / 1024.0);
    int nx = static_cast<int>(std::ceil(cell.lx / dx)),
        ny = static_cast<int>(std::ceil(cell.ly / dx));
    nx += nx % 2, ny += ny % 2;
    grid_ = PeriodicGrid{cell.lx, cell.ly, nx, ny};
    std::vector<double> map = multi_level_pressure_map(problem, *solution.multi_level, grid_);
    // The pixel means carry the spots' load to about 1e-5; scaled to the solved load, so that
    // the field's nominal pressure is the solution's (the yield search compares the two).
    double mean = 0.0;
    for (const double v : map) mean += v;
    mean /= static_cast<double>(map.size());
    if (mean > 0.0)
      for (double& v : map) v *= solution.nominal_pressure / mean;
    periodic_ =
        std::make_unique<PeriodicStress>(grid_, map, nu, options.mean_stress, options.friction);
    multi_level_ = true;
    nominal_ = periodic_->nominal_pressure();
    spot_ = problem.basis[highest_site(problem)].position;
    // O'z: the pixel farthest from every indenter.
    const std::vector<CellIndenter> indenters = cell_indenters(problem, cell);
    double best = -1.0;
    for (int i = 0; i < grid_.nx; ++i)
      for (int j = 0; j < grid_.ny; ++j) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const CellIndenter& c : indenters)
          nearest =
              std::min(nearest, std::hypot(periodic_offset(grid_.x(i) - c.position[0], grid_.lx),
                                           periodic_offset(grid_.y(j) - c.position[1], grid_.ly)));
        if (nearest > best) best = nearest, gap_ = {grid_.x(i), grid_.y(j)};
      }
    first_ = lattice.first();
    second_ = lattice.second();
    return;
  }
  if (!solution.fft)
    throw std::invalid_argument("StressField: the solution holds neither method's result");
  const FftSolution& field = solution.fft->field;
  // a coated body: the layered solution's stresses, in the layer and the substrate
  std::shared_ptr<const LayeredHalfSpace> body;
  if (coated)
    body = std::make_shared<const LayeredHalfSpace>(problem.material.coating,
                                                    *problem.material.halfspace_E, nu);
  periodic_ = std::make_unique<PeriodicStress>(field.grid, field.pressure, nu, options.mean_stress,
                                               options.friction, true, body);
  grid_ = field.grid;
  nominal_ = periodic_->nominal_pressure();
  const auto at = [&](std::size_t k) {
    const int i = static_cast<int>(k / static_cast<std::size_t>(grid_.ny));
    const int j = static_cast<int>(k % static_cast<std::size_t>(grid_.ny));
    return Vec2{grid_.x(i), grid_.y(j)};
  };
  const auto largest_gap = [&] {
    const auto gap = std::max_element(field.gap.begin(), field.gap.end());
    return at(static_cast<std::size_t>(gap - field.gap.begin()));
  };
  if (!problem.has_indenters()) {
    const auto peak = std::max_element(field.pressure.begin(), field.pressure.end());
    spot_ = at(static_cast<std::size_t>(peak - field.pressure.begin()));
    gap_ = largest_gap();
    first_ = {grid_.lx, 0.0};
    second_ = {0.0, grid_.ly};
    return;
  }
  spot_ = problem.basis[highest_site(problem)].position;
  const Vec2 hole = lattice.deepest_hole();
  gap_ = problem.basis.size() == 1 ? Vec2{hole[0] + spot_[0], hole[1] + spot_[1]} : largest_gap();
  first_ = lattice.first();
  second_ = lattice.second();
}

StressField::~StressField() = default;
StressField::StressField(StressField&&) noexcept = default;
StressField& StressField::operator=(StressField&&) noexcept = default;

StressTensor StressField::at(double x, double y, double z) const {
  if (localization_) return localization_->at(x - origin_[0], y - origin_[1], z);
  return periodic_->profile(x, y, {z}).front();
}

std::vector<StressTensor> StressField::profile(double x, double y,
                                               const std::vector<double>& depths) const {
  if (localization_) return localization_->profile(x - origin_[0], y - origin_[1], depths);
  return periodic_->profile(x, y, depths);
}

std::vector<StressTensor> StressField::plane(double z) const {
  std::vector<StressTensor> out(grid_.size());
  if (periodic_) {
    const auto c = periodic_->plane(z);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = tensor_of(c, k);
    return out;
  }
  const long n = static_cast<long>(out.size());
#pragma omp parallel for schedule(dynamic, 16) num_threads(default_threads())
  for (long k = 0; k < n; ++k) {
    const int i = static_cast<int>(k / grid_.ny), j = static_cast<int>(k % grid_.ny);
    out[k] = at(grid_.x(i), grid_.y(j), z);
  }
  return out;
}

const std::vector<std::string>& stress_field_names() {
  static const std::vector<std::string> names = {"sxx", "syy",     "szz",       "sxy",
                                                 "sxz", "syz",     "s1",        "s2",
                                                 "s3",  "tau_max", "von_mises", "hydrostatic"};
  return names;
}

std::array<double, 12> stress_record(const StressTensor& s) {
  const StressMeasures m = measures(s);
  return {s.sxx, s.syy, s.szz, s.sxy,     s.sxz,       s.syz,
          m.s1,  m.s2,  m.s3,  m.tau_max, m.von_mises, m.hydrostatic};
}

StressMaxima stress_maxima(const StressField& field, double max_depth, const StressMaxima* start) {
  struct Sample {
    double x, y, z, tau, vm, s1;
  };
  std::vector<Sample> samples;
  if (start) {
    for (const StressPoint& p : {start->tau_max, start->von_mises}) {
      const StressMeasures m = measures(field.at(p.x, p.y, p.z));
      samples.push_back({p.x, p.y, p.z, m.tau_max, m.von_mises, -kInf});
    }
  }
  // Depths: graded toward the surface over the stressed layer (1.5 nearest-neighbour distances,
  // below which the field is the mean) and over three contact radii, then a few down to
  // max_depth.
  std::vector<double> depths;
  const double layer = std::min(max_depth, 1.5 * field.layer_scale());
  const double spot = std::min(max_depth, 3.0 * field.contact_scale());
  for (int k = 0; k < kSearchDepths; ++k) {
    const double u = static_cast<double>(k) / (kSearchDepths - 1);
    depths.push_back(layer * u * u);
    if (spot > 0.0 && k % 2 == 0) depths.push_back(spot * u * u);
  }
  for (int k = 1; k <= 8 && max_depth > layer; ++k)
    depths.push_back(layer + (max_depth - layer) * k / 8.0);
  std::sort(depths.begin(), depths.end());
  depths.erase(std::unique(depths.begin(), depths.end(),
                           [&](double a, double b) { return b - a <= 1e-12 * max_depth; }),
               depths.end());
  // The compass search's first depth step: the search grid's spacing at that depth.
  const auto depth_step = [&](double z) {
    const auto it = std::lower_bound(depths.begin(), depths.end(), z);
    const std::size_t k = static_cast<std::size_t>(it - depths.begin());
    double step = 0.0;
    if (k + 1 < depths.size()) step = std::max(step, depths[k + 1] - depths[k]);
    if (k > 0) step = std::max(step, depths[k] - depths[k - 1]);
    return step > 0.0 ? step : max_depth;
  };
  const Vec2 u = field.cell_first(), v = field.cell_second();
  if (start) {
    // warm start: the compass search alone
  } else if (field.method() == "fft") {
    const PeriodicGrid& g = field.map_grid();
    for (double z : depths) {
      const auto plane = field.plane(z);
      for (std::size_t k = 0; k < plane.size(); ++k) {
        const StressMeasures m = measures(plane[k]);
        const int i = static_cast<int>(k / g.ny), j = static_cast<int>(k % g.ny);
        samples.push_back({g.x(i), g.y(j), z, m.tau_max, m.von_mises, z == 0.0 ? m.s1 : -kInf});
      }
    }
  } else {
    const int n = kSearchPoints;
    std::vector<Vec2> points;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double a = (i + 0.5) / n, b = (j + 0.5) / n;
        points.push_back({a * u[0] + b * v[0], a * u[1] + b * v[1]});
      }
    std::vector<std::vector<StressTensor>> columns(points.size());
#pragma omp parallel for schedule(dynamic) num_threads(default_threads())
    for (int c = 0; c < n * n; ++c) columns[c] = field.profile(points[c][0], points[c][1], depths);
    for (std::size_t c = 0; c < points.size(); ++c)
      for (std::size_t k = 0; k < depths.size(); ++k) {
        const StressMeasures m = measures(columns[c][k]);
        samples.push_back({points[c][0], points[c][1], depths[k], m.tau_max, m.von_mises,
                           depths[k] == 0.0 ? m.s1 : -kInf});
      }
    // The surface's largest principal stress peaks at a spot's edge, where it has a kink (the
    // pressure's square root): rings of surface points about the edge give the search its start.
    const double a = field.contact_scale();
    if (a > 0.0) {
      const Vec2 c = field.spot_centre();
      std::vector<Vec2> ring;
      for (const double f : kEdgeRings)
        for (int j = 0; j < kEdgeAngles; ++j) {
          const double t = 2.0 * std::numbers::pi * j / kEdgeAngles;
          ring.push_back({c[0] + f * a * std::cos(t), c[1] + f * a * std::sin(t)});
        }
      std::vector<double> s1(ring.size());
#pragma omp parallel for schedule(dynamic) num_threads(default_threads())
      for (long k = 0; k < static_cast<long>(ring.size()); ++k)
        s1[k] = measures(field.at(ring[k][0], ring[k][1], 0.0)).s1;
      for (std::size_t k = 0; k < ring.size(); ++k)
        samples.push_back({ring[k][0], ring[k][1], 0.0, -kInf, -kInf, s1[k]});
    }
  }
  // Step sizes of the compass search: the search grid's spacing.
  double h = field.method() == "fft"
                 ? std::max(field.map_grid().dx(), field.map_grid().dy())
                 : std::max(std::hypot(u[0], u[1]), std::hypot(v[0], v[1])) / kSearchPoints;
  const double reduce = start ? 0.25 : 1.0;  // a warm start is close to the maximum already
  h *= reduce;

  // which: 0 tau_max, 1 von Mises, 2 the surface's largest principal stress (z stays 0)
  auto refine = [&](int which) {
    const bool von_mises = which == 1, tensile = which == 2;
    std::vector<std::size_t> order(samples.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto value = [&](std::size_t k) {
      return tensile ? samples[k].s1 : von_mises ? samples[k].vm : samples[k].tau;
    };
    const std::size_t top = std::min<std::size_t>(order.size(), 64);
    std::partial_sort(order.begin(), order.begin() + top, order.end(),
                      [&](std::size_t a, std::size_t b) { return value(a) > value(b); });
    StressPoint best{-std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
    std::vector<Sample> starts;
    for (std::size_t r = 0; r < top && starts.size() < static_cast<std::size_t>(kCandidates); ++r) {
      const Sample& s = samples[order[r]];
      bool distinct = true;
      for (const Sample& t : starts)
        if (std::hypot(s.x - t.x, s.y - t.y) < 2.0 * h &&
            std::abs(s.z - t.z) < 2.0 * depth_step(t.z))
          distinct = false;
      if (distinct) starts.push_back(s);
    }
    for (const Sample& s : starts) {
      const auto measure = [&](double x, double y, double z) {
        const StressMeasures m = measures(field.at(x, y, z));
        return tensile ? m.s1 : von_mises ? m.von_mises : m.tau_max;
      };
      double x = s.x, y = s.y, z = s.z, f = measure(x, y, z);
      const double hz = tensile ? 0.0 : reduce * depth_step(s.z);
      // the tensile peak is a kink at the spot's edge: a step on the edge's scale
      const double a = field.contact_scale();
      double step = tensile && a > 0.0 ? std::min(h, 0.02 * a) : h, step_z = hz;
      for (int it = 0; it < 400 && (step > 1e-7 * h || (!tensile && step_z > 1e-7 * hz)); ++it) {
        bool moved = false;
        const double trial[6][3] = {{step, 0, 0},  {-step, 0, 0},  {0, step, 0},
                                    {0, -step, 0}, {0, 0, step_z}, {0, 0, -step_z}};
        for (const auto& d : trial) {
          const double zz = std::clamp(z + d[2], 0.0, max_depth);
          if (d[2] != 0.0 && (zz == z || tensile)) continue;
          const double g = measure(x + d[0], y + d[1], zz);
          if (g > f) {
            x += d[0], y += d[1], z = zz, f = g;
            moved = true;
            break;
          }
        }
        if (!moved) step *= 0.5, step_z *= 0.5;
      }
      if (f > best.value) best = {f, x, y, z};
    }
    return best;
  };
  StressMaxima out{refine(0), refine(1), {}};
  if (start) {
    // a warm start (the yield search) refines from the last maxima: the surface's as well
    const StressMeasures m = measures(field.at(start->tensile.x, start->tensile.y, 0.0));
    samples.push_back({start->tensile.x, start->tensile.y, 0.0, -kInf, -kInf, m.s1});
  }
  out.tensile = refine(2);
  // Each maximum as the image nearest the spot centre (the search may step into a neighbouring
  // cell), and on the surface where the search ended a rounding step below it (within 1e-6 a)
  // and the surface holds the same value to 1e-6.
  // (in a reduced basis of the cell's vectors, whose 3 x 3 images about the rounded one hold the
  // nearest; Lagrange-Gauss reduction)
  Vec2 a = u, b = v;
  const auto dot = [](const Vec2& p, const Vec2& q) { return p[0] * q[0] + p[1] * q[1]; };
  for (int pass = 0; pass < 64; ++pass) {
    if (dot(a, a) > dot(b, b)) std::swap(a, b);
    const double m = std::round(dot(a, b) / dot(a, a));
    if (m == 0.0) break;
    b = {b[0] - m * a[0], b[1] - m * a[1]};
  }
  const Vec2 c = field.spot_centre();
  const double det = a[0] * b[1] - a[1] * b[0];
  const double tie = 1e-12 * (std::hypot(a[0], a[1]) + std::hypot(b[0], b[1]));
  for (StressPoint* point : {&out.tau_max, &out.von_mises, &out.tensile}) {
    const double rx = point->x - c[0], ry = point->y - c[1];
    const double fa = std::round((rx * b[1] - ry * b[0]) / det);
    const double fb = std::round((a[0] * ry - a[1] * rx) / det);
    double best_x = point->x, best_y = point->y, best_d = kInf;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        const double x = point->x - (fa + i) * a[0] - (fb + j) * b[0];
        const double y = point->y - (fa + i) * a[1] - (fb + j) * b[1];
        const double d = std::hypot(x - c[0], y - c[1]);
        if (d < best_d - tie) best_x = x, best_y = y, best_d = d;
      }
    point->x = best_x, point->y = best_y;
  }
  for (const int which : {0, 1}) {
    StressPoint& point = which == 0 ? out.tau_max : out.von_mises;
    if (point.z <= 0.0 || point.z > 1e-6 * std::max(field.contact_scale(), field.layer_scale()))
      continue;
    const StressMeasures m = measures(field.at(point.x, point.y, 0.0));
    const double at_surface = which == 0 ? m.tau_max : m.von_mises;
    if (at_surface >= point.value * (1.0 - 1e-6)) point.z = 0.0, point.value = at_surface;
  }
  return out;
}

std::string to_string(YieldCriterion criterion) {
  return criterion == YieldCriterion::tresca ? "tresca" : "von_mises";
}

double yield_measure(const StressMaxima& maxima, YieldCriterion criterion) {
  return criterion == YieldCriterion::tresca ? 2.0 * maxima.tau_max.value : maxima.von_mises.value;
}

StressPoint criterion_point(const StressMaxima& maxima, YieldCriterion criterion) {
  StressPoint where = criterion == YieldCriterion::tresca ? maxima.tau_max : maxima.von_mises;
  where.value = yield_measure(maxima, criterion);
  return where;
}

}  // namespace pericontact
