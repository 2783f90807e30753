/// The stress field of a solved case from either method, its maxima and the yield onset.
#include "pericontact/stress/stress_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"

namespace pericontact {
namespace {

constexpr int kSearchPoints = 16;  // per primitive-cell edge (localization method)
constexpr int kSearchDepths = 32;  // graded toward the surface: z_k = D (k / 31)^2
constexpr int kCandidates = 3;     // grid maxima refined by the compass search, per measure
constexpr int kDefaultMapPoints = 48;

/// The map grid of the localization method: the lattice's rectangular cell, or (for a lattice
/// without one) a box over the primitive cell.
PeriodicGrid localization_map_grid(const Lattice& lattice, const StressSettings& settings) {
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

StressField::StressField(const Case& input, const SingleLevelSolution& solution) {
  const StressSettings& s = input.stress;
  const Lattice& lattice = input.problem.lattice;
  localization_ = std::make_unique<LocalizationStress>(lattice, solution, s.poisson_ratio,
                                                       s.mean_stress, s.spot);
  grid_ = localization_map_grid(lattice, s);
  gap_ = lattice.deepest_hole();
  first_ = lattice.first();
  second_ = lattice.second();
  nominal_ = solution.nominal_pressure;
  contact_scale_ = solution.contact_radius;
  layer_scale_ = lattice.nearest_distance();
}

StressField::StressField(const Case& input, const PeriodicResult& result) {
  const StressSettings& s = input.stress;
  const FftSolution& field = result.field;
  periodic_ =
      std::make_unique<PeriodicStress>(field.grid, field.pressure, s.poisson_ratio, s.mean_stress);
  grid_ = field.grid;
  nominal_ = periodic_->nominal_pressure();
  contact_scale_ = result.figures.contact_radius;
  layer_scale_ = input.problem.lattice.nearest_distance();
  if (!input.problem.has_indenters()) {
    const auto peak = std::max_element(field.pressure.begin(), field.pressure.end());
    const auto gap = std::max_element(field.gap.begin(), field.gap.end());
    const auto at = [&](std::size_t k) {
      const int i = static_cast<int>(k / static_cast<std::size_t>(grid_.ny));
      const int j = static_cast<int>(k % static_cast<std::size_t>(grid_.ny));
      return Vec2{grid_.x(i), grid_.y(j)};
    };
    spot_ = at(static_cast<std::size_t>(peak - field.pressure.begin()));
    gap_ = at(static_cast<std::size_t>(gap - field.gap.begin()));
    first_ = {grid_.lx, 0.0};
    second_ = {0.0, grid_.ly};
  } else {
    const Lattice& lattice = input.problem.lattice;
    gap_ = lattice.deepest_hole();
    first_ = lattice.first();
    second_ = lattice.second();
  }
}

StressField::~StressField() = default;
StressField::StressField(StressField&&) noexcept = default;
StressField& StressField::operator=(StressField&&) noexcept = default;

StressTensor StressField::at(double x, double y, double z) const {
  if (localization_) return localization_->at(x, y, z);
  return periodic_->profile(x, y, {z}).front();
}

std::vector<StressTensor> StressField::profile(double x, double y,
                                               const std::vector<double>& depths) const {
  if (localization_) return localization_->profile(x, y, depths);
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
#pragma omp parallel for schedule(dynamic, 16)
  for (long k = 0; k < n; ++k) {
    const int i = static_cast<int>(k / grid_.ny), j = static_cast<int>(k % grid_.ny);
    out[k] = localization_->at(grid_.x(i), grid_.y(j), z);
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
    double x, y, z, tau, vm;
  };
  std::vector<Sample> samples;
  if (start) {
    for (const StressPoint& p : {start->tau_max, start->von_mises}) {
      const StressMeasures m = measures(field.at(p.x, p.y, p.z));
      samples.push_back({p.x, p.y, p.z, m.tau_max, m.von_mises});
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
        samples.push_back({g.x(i), g.y(j), z, m.tau_max, m.von_mises});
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
#pragma omp parallel for schedule(dynamic)
    for (int c = 0; c < n * n; ++c) columns[c] = field.profile(points[c][0], points[c][1], depths);
    for (std::size_t c = 0; c < points.size(); ++c)
      for (std::size_t k = 0; k < depths.size(); ++k) {
        const StressMeasures m = measures(columns[c][k]);
        samples.push_back({points[c][0], points[c][1], depths[k], m.tau_max, m.von_mises});
      }
  }
  // Step sizes of the compass search: the search grid's spacing.
  double h = field.method() == "fft"
                 ? std::max(field.map_grid().dx(), field.map_grid().dy())
                 : std::max(std::hypot(u[0], u[1]), std::hypot(v[0], v[1])) / kSearchPoints;
  const double reduce = start ? 0.25 : 1.0;  // a warm start is close to the maximum already
  h *= reduce;

  auto refine = [&](bool von_mises) {
    std::vector<std::size_t> order(samples.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto value = [&](std::size_t k) { return von_mises ? samples[k].vm : samples[k].tau; };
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
        return von_mises ? m.von_mises : m.tau_max;
      };
      double x = s.x, y = s.y, z = s.z, f = measure(x, y, z);
      const double hz = reduce * depth_step(s.z);
      double step = h, step_z = hz;
      for (int it = 0; it < 400 && (step > 1e-7 * h || step_z > 1e-7 * hz); ++it) {
        bool moved = false;
        const double trial[6][3] = {{step, 0, 0},  {-step, 0, 0},  {0, step, 0},
                                    {0, -step, 0}, {0, 0, step_z}, {0, 0, -step_z}};
        for (const auto& d : trial) {
          const double zz = std::clamp(z + d[2], 0.0, max_depth);
          if (d[2] != 0.0 && zz == z) continue;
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
  return {refine(false), refine(true)};
}

double yield_measure(const StressMaxima& maxima, const std::string& criterion) {
  return criterion == "tresca" ? 2.0 * maxima.tau_max.value : maxima.von_mises.value;
}

namespace {
/// The criterion's maximum and where it is (value = the yield measure).
StressPoint criterion_point(const StressMaxima& maxima, const std::string& criterion) {
  StressPoint where = criterion == "tresca" ? maxima.tau_max : maxima.von_mises;
  where.value = yield_measure(maxima, criterion);
  return where;
}
}  // namespace

void check_yield_onset_case(const Case& input) {
  const StressSettings& s = input.stress;
  if (!s.yield_stress)
    throw InputError("stress.yield_stress", "(missing)", "required for the yield onset");
  if (!pressure_bounded(input.problem))
    throw InputError("stress.yield_stress", format_value(*s.yield_stress),
                     "the indenter (" + input.problem.indenter().describe() +
                         ") has an unbounded contact pressure (at the punch's edge, the cone's "
                         "tip, a power law with k <= 1), and so are the stresses there: yield "
                         "starts at any load. Remove yield_stress");
  if (!input.load)
    throw InputError("load", "(missing)", "the yield search starts from the case's [load]");
}

YieldOnset yield_onset(const Case& input, const std::function<void(const std::string&)>& progress) {
  check_yield_onset_case(input);
  if (input.method == "fft") {
    const StressField field(input, solve_periodic(input.problem, *input.load, input.fft, {},
                                                   case_radius_hint(input, *input.load)));
    return yield_onset(input, field, stress_maxima(field, input.stress.max_depth), progress);
  }
  const SingleLevelSolution solution =
      LocalizationSolver(input.problem, input.localization).solve(*input.load);
  const StressField field(input, solution);
  return yield_onset(input, field, stress_maxima(field, input.stress.max_depth), progress);
}

YieldOnset yield_onset(const Case& input, const StressField& at_case_load,
                       const StressMaxima& maxima_at_case_load,
                       const std::function<void(const std::string&)>& progress) {
  check_yield_onset_case(input);
  const StressSettings& s = input.stress;
  const double Y = *s.yield_stress;
  const bool fft = input.method == "fft";
  Case quick = input;
  quick.fft.error_estimate = false;  // the iterations need the field, not its error estimate
  const double density = input.problem.lattice.density();

  YieldOnset out;
  out.solves = 1;  // the case's own load
  double guess = fft ? 0.0 : at_case_load.contact_scale();
  if (fft && input.problem.has_indenters()) {
    // Every further solve on the grid of the case's own load: one resolution throughout, and
    // no grid of millions of pixels for a tiny spot.
    quick.fft.nx = at_case_load.map_grid().nx;
    quick.fft.ny = at_case_load.map_grid().ny;
  }
  // The search for the maximum starts, after the first solve, from the previous maximum's
  // location (the field changes little between the iterations); the converged load is checked
  // with a full search, and the iteration goes on with full searches if that finds more.
  std::optional<StressMaxima> previous = maxima_at_case_load;
  bool warm = true;
  // The measure's maximum at a load; throws ModelLimitError beyond the localization model.
  std::optional<LocalizationSolver> solver;
  if (!fft) solver.emplace(input.problem, input.localization);
  auto evaluate = [&](const LoadSpec& load, double& pbar) {
    ++out.solves;
    const StressMaxima* start = warm && previous ? &*previous : nullptr;
    std::optional<StressField> field;
    if (fft) {
      field.emplace(quick, solve_periodic(quick.problem, load, quick.fft, {},
                                           case_radius_hint(quick, load)));
    } else {
      const SingleLevelSolution solution = solver->solve(load, guess);
      guess = solution.contact_radius;
      field.emplace(input, solution);
    }
    pbar = field->nominal_pressure();
    const StressMaxima maxima = stress_maxima(*field, s.max_depth, start);
    previous = maxima;
    const StressPoint where = criterion_point(maxima, s.criterion);
    if (progress) {
      char line[160];
      std::snprintf(line, sizeof line, "yield onset: solve %d, pbar = %.5g, max %s %.5g, Y = %.5g",
                    out.solves, pbar, s.criterion == "tresca" ? "s1-s3" : "vM", where.value, Y);
      progress(line);
    }
    return where;
  };

  double p = at_case_load.nominal_pressure();
  StressPoint at = criterion_point(maxima_at_case_load, s.criterion);
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();  // measure < Y / > Y
  double limit = std::numeric_limits<double>::infinity();         // model limit (localization)
  StressPoint at_lo{};
  double prev_p = 0.0, prev_m = 0.0;
  int stalled = 0;  // load increases in a row that did not raise the measure
  for (int iteration = 0; iteration < 80; ++iteration) {
    const double m = at.value;
    if (m < Y) {
      lo = p, at_lo = at;
    } else {
      hi = p;
    }
    if (std::abs(m / Y - 1.0) < 1e-6 || (std::isfinite(hi) && hi / lo < 1.0 + 1e-9)) {
      if (warm) {
        // Confirm with a full search at this load; a larger maximum elsewhere reopens the
        // iteration (with full searches from now on).
        warm = false;
        double check = 0.0;
        const StressPoint full = evaluate({LoadKind::nominal_pressure, p}, check);
        if (full.value > m * (1.0 + 1e-9)) {
          at = full;
          hi = std::numeric_limits<double>::infinity();
          lo = 0.0;
          prev_p = 0.0;
          continue;
        }
      }
      out.reached = true;
      out.nominal_pressure = p;
      out.where = at;
      break;
    }
    if (!std::isfinite(hi) && prev_p > 0.0 && p > 1.5 * prev_p) {
      stalled = m <= prev_m * (1.0 + 1e-6) ? stalled + 1 : 0;
      if (stalled >= 2) {
        out.note =
            "the yield stress is not reached: the criterion's maximum stops growing with "
            "the load (" +
            format_value(m) + " at pbar = " + format_value(p) +
            "), as under complete contact, where it is proportional to pbar and may vanish";
        break;
      }
    }
    // Secant in log-log (a Hertz contact has m ~ pbar^(1/3) to start with), kept in the
    // bracket, and at most a factor 10 per step.
    double slope = 1.0 / 3.0;
    if (prev_p > 0.0 && prev_p != p && prev_m > 0.0 && m > 0.0)
      slope = std::clamp(std::log(m / prev_m) / std::log(p / prev_p), 0.1, 2.0);
    double next = m > 0.0 ? p * std::pow(Y / m, 1.0 / slope) : 10.0 * p;
    next = std::clamp(next, 0.1 * p, 10.0 * p);
    const double upper = std::min(hi, limit);
    if (lo > 0.0 && std::isfinite(upper)) {
      if (!(next > lo && next < upper)) next = std::sqrt(lo * upper);
    } else if (!(next < upper)) {
      next = std::isfinite(upper) ? 0.5 * (p + upper) : next;
    }
    if (std::isfinite(limit) && !std::isfinite(hi) && limit / std::max(lo, 1e-300) < 1.0 + 1e-6) {
      out.note =
          "the yield stress is not reached below the localization model's limit (the "
          "spots touch at about pbar = " +
          format_value(limit) + ", where the maximum is " + format_value(at_lo.value) +
          "); use solver.method = \"fft\"";
      break;
    }
    prev_p = p, prev_m = m;
    try {
      at = evaluate({LoadKind::nominal_pressure, next}, p);
    } catch (const ModelLimitError&) {
      limit = next;
      p = lo, at = at_lo;
      prev_p = 0.0;
      continue;
    } catch (const std::exception& error) {
      out.note = "the search stopped at pbar = " + format_value(next) + ": " + error.what();
      break;
    }
  }
  if (out.reached) {
    out.load_per_indenter =
        !input.problem.has_indenters() ? std::numeric_limits<double>::quiet_NaN() : out.nominal_pressure / density;
  } else if (out.note.empty()) {
    out.note = "the search did not converge in " + std::to_string(out.solves) + " solves";
  }
  return out;
}

}  // namespace pericontact
