#include "pericontact/fft/periodic_method.hpp"

#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <mutex>
#include <numbers>

#include "../numerics/fftw_planner.hpp"
#include "pericontact/error.hpp"
#include "pericontact/geometry/surface.hpp"
#include "pericontact/localization/multi_level_solver.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Faces between two pixels in contact on the surfaces of different indenters (two indenters
/// of the cell, or an indenter and its own periodic image): where a grid joins two indenters'
/// spots across the crease of the envelope, which stays open at any finite load.
std::size_t crease_faces(const FftSolution& field, const HeightMap& surface,
                         const std::vector<CellIndenter>& indenters) {
  const PeriodicGrid& g = field.grid;
  const std::vector<double>& p = field.pressure;
  const std::vector<std::int32_t>& owner = surface.owner;
  if (owner.size() != p.size()) return 0;
  std::size_t faces = 0;
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * g.ny + j;
      if (!(p[k] > 0.0) || owner[k] < 0) continue;
      // the faces toward +x and +y (each face once), across the cell's edge too
      for (int d = 0; d < 2; ++d) {
        const int ni = d == 0 ? (i + 1) % g.nx : i, nj = d == 1 ? (j + 1) % g.ny : j;
        const std::size_t q = static_cast<std::size_t>(ni) * g.ny + nj;
        if (!(p[q] > 0.0) || owner[q] < 0) continue;
        if (owner[q] != owner[k]) {
          ++faces;
          continue;
        }
        // one indenter: the same image unless the offset to its nearest image jumps by a period
        const Vec2& c = indenters[static_cast<std::size_t>(owner[k])].position;
        const double a =
            periodic_offset(d == 0 ? g.x(i) - c[0] : g.y(j) - c[1], d == 0 ? g.lx : g.ly);
        const double b =
            periodic_offset(d == 0 ? g.x(ni) - c[0] : g.y(nj) - c[1], d == 0 ? g.lx : g.ly);
        if (b < a) ++faces;  // the step went past the half period: the next image's surface
      }
    }
  return faces;
}

/// The figures of one grid solution of `surface`. With `indenters` (a lattice: cell_indenters(),
/// whose indices the spots' shares carry) every indenter's area, load and peak are those of its
/// own surface, summed over the spots it touches in, and each site's are its indenters'.
PeriodicFigures figures_of(const Problem& problem, const HeightMap& surface,
                           const FftSolution& field, const std::vector<Spot>& spots,
                           const std::vector<CellIndenter>& indenters) {
  PeriodicFigures f;
  const double cell = field.grid.lx * field.grid.ly;
  double radius_sum = 0.0, area = 0.0;
  for (const Spot& spot : spots) {
    radius_sum += spot.equivalent_radius;
    area += spot.area;
  }
  f.spots = static_cast<int>(spots.size());
  f.contact_radius = spots.empty() ? 0.0 : radius_sum / static_cast<double>(spots.size());
  f.contact_area_fraction = area / cell;
  f.pixel_area_fraction = field.pixel_area_fraction;
  f.max_pressure = field.max_pressure;
  f.nominal_pressure = field.nominal_pressure;
  f.approach = field.approach;
  double gap_sum = 0.0;
  for (const double g : field.gap) gap_sum += g;
  f.mean_gap = field.gap.empty() ? 0.0 : gap_sum / static_cast<double>(field.gap.size());
  if (indenters.empty()) return f;

  const std::size_t n = indenters.size();
  std::vector<double> own_area(n, 0.0), load(n, 0.0), peak(n, 0.0);
  std::vector<int> pixels(n, 0);
  for (const Spot& spot : spots) {
    SpotTopology held{{}, spot.wraps};
    for (const SpotShare& share : spot.shares) {
      if (share.indenter < 0) continue;  // filler (off a punch): never in contact
      const auto k = static_cast<std::size_t>(share.indenter);
      own_area[k] += share.area;
      load[k] += share.load;
      pixels[k] += share.pixels;
      peak[k] = std::max(peak[k], share.max_pressure);
      held.indenters.push_back(share.indenter);
    }
    f.topology.spots.push_back(std::move(held));
  }
  std::sort(f.topology.spots.begin(), f.topology.spots.end());

  // Each indenter's radius is that of the circle of its own area.
  f.sites.resize(problem.basis.size());
  radius_sum = 0.0;
  int touching = 0;
  std::vector<double> site_load(problem.basis.size(), 0.0), site_radius(f.sites.size(), 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    SiteFigures& site = f.sites[static_cast<std::size_t>(indenters[k].site)];
    ++site.indenters;
    site_load[static_cast<std::size_t>(indenters[k].site)] += load[k];
    if (pixels[k] == 0) continue;
    const double radius = std::sqrt(own_area[k] / std::numbers::pi);
    ++site.touching;
    site_radius[static_cast<std::size_t>(indenters[k].site)] += radius;
    radius_sum += radius;
    ++touching;
    site.max_pressure = std::max(site.max_pressure, peak[k]);
  }
  for (std::size_t s = 0; s < f.sites.size(); ++s) {
    SiteFigures& site = f.sites[s];
    site.load_per_indenter = site.indenters > 0 ? site_load[s] / site.indenters : 0.0;
    site.contact_radius = site.touching > 0 ? site_radius[s] / site.touching : 0.0;
  }
  for (const SpotTopology& held : f.topology.spots) {
    std::vector<bool> counted(f.sites.size(), false);
    for (const int k : held.indenters) {
      const auto s = static_cast<std::size_t>(indenters[static_cast<std::size_t>(k)].site);
      if (!counted[s]) ++f.sites[s].spots, counted[s] = true;
    }
  }
  f.contact_radius = touching > 0 ? radius_sum / touching : 0.0;
  f.crease_area_fraction = 2.0 * static_cast<double>(crease_faces(field, surface, indenters)) *
                           field.grid.dx() * field.grid.dy() / cell;
  return f;
}

/// 2 x 2 block means of a height map with even sizes (the coarse grid of a height map).
HeightMap coarsen(const HeightMap& map) {
  HeightMap out;
  out.grid = {map.grid.lx, map.grid.ly, map.grid.nx / 2, map.grid.ny / 2};
  out.unreachable = map.unreachable;
  out.height.resize(out.grid.size());
  const int ny = map.grid.ny, cy = out.grid.ny;
  for (int i = 0; i < out.grid.nx; ++i) {
    for (int j = 0; j < cy; ++j) {
      const auto at = [&](int a, int b) {
        return map.height[static_cast<std::size_t>(a) * ny + b];
      };
      out.height[static_cast<std::size_t>(i) * cy + j] =
          0.25 * (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) +
                  at(2 * i + 1, 2 * j + 1));
    }
  }
  return out;
}

/// A field of one grid sampled at the pixel centres of another (nearest pixel).
std::vector<double> resample(const FftSolution& from, const PeriodicGrid& to) {
  std::vector<double> out(to.size());
  const PeriodicGrid& g = from.grid;
  for (int i = 0; i < to.nx; ++i) {
    const int si = std::min(g.nx - 1, static_cast<int>(to.x(i) / g.dx()));
    for (int j = 0; j < to.ny; ++j) {
      const int sj = std::min(g.ny - 1, static_cast<int>(to.y(j) / g.dy()));
      out[static_cast<std::size_t>(i) * to.ny + j] =
          from.pressure[static_cast<std::size_t>(si) * g.ny + sj];
    }
  }
  return out;
}

}  // namespace

void FftMethodOptions::validate() const {
  if (nx != 0 || ny != 0) {
    if (!grid_shape_allowed(nx, ny))
      throw InputError("grid", "[" + std::to_string(nx) + ", " + std::to_string(ny) + "]",
                       "must be [nx, ny], two integers in [2, 16384] (pixels along x and y), at "
                       "most 2^25 = 33554432 in all");
  }
  if (!(target_error == 0.0 || (target_error >= 1e-5 && target_error <= 0.5)))
    throw InputError("target_error", format_value(target_error),
                     "must be 0 (no grid refinement) or lie in [1e-5, 0.5] (the relative "
                     "discretisation error aimed at)");
  if (!(points_per_radius >= 2.0 && points_per_radius <= 1024.0))
    throw InputError("points_per_radius", format_value(points_per_radius),
                     "must lie in [2, 1024] (pixels per contact radius)");
  solver.validate();
}

int largest_prime_factor(int n) {
  int largest = 1;
  for (int f = 2; static_cast<long long>(f) * f <= n; ++f)
    while (n % f == 0) {
      largest = f;
      n /= f;
    }
  return n > 1 ? std::max(largest, n) : largest;
}

std::string slow_size_note(const std::string& key, int nx, int ny) {
  std::string out;
  for (const int n : {nx, ny}) {
    if (n < 2 || largest_prime_factor(n) <= 13) continue;
    int below = n;
    while (below > 2 && smooth_size(below) != below) --below;
    if (!out.empty()) out += "; ";
    out += key + " side " + std::to_string(n) + " has the prime factor " +
           std::to_string(largest_prime_factor(n)) +
           ": its transforms are several times slower than a size of small primes; the "
           "nearest fast sizes are " +
           std::to_string(below) + " and " + std::to_string(smooth_size(n));
  }
  return out;
}

double grid_radius_estimate(const Problem& problem, const LoadSpec& load,
                            const LocalizationOptions& localization) {
  const double half_pitch = 0.5 * problem.nearest_indenter_distance();
  const Indenter& indenter = problem.indenter();
  if (!indenter.smooth()) return indenter.radius();
  if (load.kind == LoadKind::approach) {
    if (load.value <= 0.0) return half_pitch;  // at or before the first touch: no contact
    // The spots at the approach delta are no larger than the geometric overlap f(r) = delta.
    double lo = 0.0, hi = half_pitch;
    if (indenter.height(hi) <= load.value) return half_pitch;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (indenter.height(mid) < load.value ? lo : hi) = mid;
    }
    return std::max(0.7 * lo, 0.02 * half_pitch);
  }
  if (problem.basis.size() > 1) {
    // Several levels: the smallest radius of the levels in contact by the multi-level
    // localization method (at least a fifth of the largest, so that a level just touching does
    // not ask for a huge grid); where it does not apply, the isolated radius under the mean
    // load per indenter, at most half the nearest indenter distance.
    try {
      const MultiLevelSolution s = MultiLevelSolver(problem, localization).solve(load);
      double smallest = half_pitch, largest = 0.0;
      for (const LevelSolution& level : s.levels)
        if (level.in_contact) {
          smallest = std::min(smallest, level.contact_radius);
          largest = std::max(largest, level.contact_radius);
        }
      return std::max(smallest, 0.2 * largest);
    } catch (const ModelLimitError&) {
      return half_pitch;
    } catch (const InputError&) {
    }
    const double load_per_indenter = load.kind == LoadKind::load_per_indenter
                                         ? load.value
                                         : load.value / problem.indenter_density();
    const double isolated =
        indenter.isolated_contact_radius(load_per_indenter / problem.material.contact_modulus);
    return std::isfinite(isolated) ? std::min(isolated, half_pitch) : half_pitch;
  }
  try {
    return LocalizationSolver(problem, localization).solve(load).contact_radius;
  } catch (const ModelLimitError&) {
    return half_pitch;
  }
}

PeriodicGrid choose_grid(const Problem& problem, const FftMethodOptions& options, double radius) {
  const RectangularCell cell = rectangular_cell(problem.lattice);
  PeriodicGrid grid{cell.lx, cell.ly, options.nx, options.ny};
  if (grid.nx > 0) return grid;
  const double ppr = options.points_per_radius;
  const double dx = radius / ppr;
  const double nx = std::ceil(cell.lx / dx), ny = std::ceil(cell.ly / dx);
  if (nx > static_cast<double>(kMaxGridSide) || ny > static_cast<double>(kMaxGridSide) ||
      !grid_shape_allowed(static_cast<std::int64_t>(nx), static_cast<std::int64_t>(ny), 1, 1)) {
    throw InputError("solver.points_per_radius", format_value(ppr),
                     "the grid would be " + format_value(nx) + " x " + format_value(ny) +
                         " pixels for the estimated contact radius " + format_value(radius) +
                         " (at most 16384 per side); lower points_per_radius or "
                         "give solver.grid = [nx, ny]");
  }
  double scale = 1.0;  // an automatic grid beyond kMaxAutomaticPixels is coarsened to it
  if (nx * ny > static_cast<double>(kMaxAutomaticPixels))
    scale = std::sqrt(static_cast<double>(kMaxAutomaticPixels) / (nx * ny));
  const auto even = [](double n) { return 2 * smooth_size(std::max(4, static_cast<int>(n / 2))); };
  grid.nx = even(nx * scale);
  grid.ny = even(ny * scale);
  while (static_cast<std::int64_t>(grid.nx) * grid.ny > kMaxAutomaticPixels) {
    grid.nx = even(grid.nx * 15.0 / 16.0);
    grid.ny = even(grid.ny * 15.0 / 16.0);
  }
  return grid;
}

namespace {

/// The normal displacement of the surfaces that the friction traction mu p along (cos, sin)
/// of `direction` makes between bodies of Dundurs' beta: coupling = mu beta; by the spectral
/// multiplier -i coupling (q/|q| . f) 2 / (E* |q|) (the difference of the two bodies' Cerruti
/// displacements; Nyquist modes, which a real field cannot carry as an odd part, left out).
std::vector<double> tangential_displacement(const PeriodicGrid& grid,
                                            const std::vector<double>& pressure, double modulus,
                                            double coupling, double direction) {
  const int nx = grid.nx, ny = grid.ny, nyh = ny / 2 + 1;
  std::vector<double> in(pressure);
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(nx) * nyh);
  std::vector<double> out(grid.size());
  const std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  prepare_fftw_planner();
  fftw_plan_with_nthreads(1);
  fftw_plan forward =
      fftw_plan_dft_r2c_2d(nx, ny, in.data(), reinterpret_cast<fftw_complex*>(spectrum.data()),
                           FFTW_ESTIMATE | FFTW_UNALIGNED);
  fftw_execute(forward);
  fftw_destroy_plan(forward);
  const double fx = std::cos(direction), fy = std::sin(direction);
  const double n = static_cast<double>(grid.size());
  for (int i = 0; i < nx; ++i) {
    const int fi = i <= nx / 2 ? i : i - nx;
    for (int j = 0; j < nyh; ++j) {
      std::complex<double>& c = spectrum[static_cast<std::size_t>(i) * nyh + j];
      const bool nyquist = (nx % 2 == 0 && i == nx / 2) || (ny % 2 == 0 && j == ny / 2);
      if ((i == 0 && j == 0) || nyquist) {
        c = 0.0;
        continue;
      }
      const double qx = 2.0 * std::numbers::pi * fi / grid.lx,
                   qy = 2.0 * std::numbers::pi * j / grid.ly;
      const double q = std::hypot(qx, qy);
      const double along = (qx * fx + qy * fy) / q;
      c *= std::complex<double>(0.0, -coupling * along * 2.0 / (modulus * q)) / n;
    }
  }
  fftw_plan backward =
      fftw_plan_dft_c2r_2d(nx, ny, reinterpret_cast<fftw_complex*>(spectrum.data()), out.data(),
                           FFTW_ESTIMATE | FFTW_UNALIGNED);
  fftw_execute(backward);
  fftw_destroy_plan(backward);
  return out;
}

}  // namespace

PeriodicResult solve_periodic(const Problem& problem, const LoadSpec& load,
                              const FftMethodOptions& options,
                              const std::function<void(const std::string&)>& progress,
                              double radius_hint) {
  const auto start = std::chrono::steady_clock::now();
  PeriodicResult result;
  result.hardness = options.solver.hardness;
  const double modulus = problem.material.contact_modulus;
  const bool lattice = problem.has_indenters();
  // The sub-pixel edge law (p ~ s^1/2) holds for smooth surfaces, not at a flat punch's edge.
  // (a map with pixels of no surface has cliffs there, a punch's edge: no sub-pixel edges)
  const bool subpixel = lattice ? std::all_of(problem.basis.begin(), problem.basis.end(),
                                              [](const Site& s) { return s.indenter.smooth(); })
                                : std::isinf(problem.height_map->unreachable);

  double nominal = kNaN;
  const auto owners = [](const HeightMap& map) { return map.owner.empty() ? nullptr : &map.owner; };
  if (lattice) {
    const RectangularCell cell = rectangular_cell(problem.lattice);
    // the cell's indenters, whose indices the lattice surface's owners carry
    result.indenters = cell_indenters(problem, cell);
    result.indenters_per_cell = static_cast<int>(result.indenters.size());
    // (a grid given in the options, or a caller's radius, needs no estimate: near touching that
    // saves a localization solve of up to seconds)
    const double radius = options.nx > 0      ? 0.0
                          : radius_hint > 0.0 ? radius_hint
                                              : grid_radius_estimate(problem, load);
    const PeriodicGrid grid = choose_grid(problem, options, radius);
    if (options.nx == 0) {
      const double dx = radius / options.points_per_radius;
      const double wanted = std::ceil(cell.lx / dx) * std::ceil(cell.ly / dx);
      if (wanted > static_cast<double>(kMaxAutomaticPixels))
        result.grid_note =
            "the grid for points_per_radius = " + format_value(options.points_per_radius) +
            " would have " + format_value(wanted, 3) + " pixels; it was capped at " +
            std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " (about " +
            format_value(radius / (cell.lx / grid.nx), 3) +
            " points per radius): the discretisation error says what that costs; "
            "give solver.grid = [nx, ny] for a finer one";
    }
    check_resources(options.nx > 0 ? "grid" : "points_per_radius",
                    options.nx > 0 ? std::to_string(options.nx) + " x " + std::to_string(options.ny)
                                   : format_value(options.points_per_radius),
                    kFftBytesPerPixel * static_cast<double>(grid.size()), 0.0,
                    "the FFT solve on " + std::to_string(grid.nx) + " x " +
                        std::to_string(grid.ny) + " pixels");
    result.surface = std::make_shared<const HeightMap>(lattice_surface(problem, grid.nx, grid.ny));
  } else {
    const PeriodicGrid& g = problem.height_map->grid;
    check_resources("surface.file", std::to_string(g.nx) + " x " + std::to_string(g.ny),
                    kFftBytesPerPixel * static_cast<double>(g.size()), 0.0,
                    "the FFT solve of the height map's " + std::to_string(g.nx) + " x " +
                        std::to_string(g.ny) + " pixels");
    result.surface = problem.height_map;
  }
  switch (load.kind) {
    case LoadKind::nominal_pressure:
      nominal = load.value;
      break;
    case LoadKind::load_per_indenter:
      if (!lattice)
        throw InputError("load_per_indenter", format_value(load.value),
                         "a height map has no indenters: give nominal_pressure or approach");
      nominal = load.value * problem.indenter_density();
      break;
    case LoadKind::approach:
      break;
    case LoadKind::contact_radius:
      throw InputError("load.contact_radius", format_value(load.value),
                       "a prescribed contact radius is a load of the localization method only");
  }
  // A coated half-space: its layered response in the kernel (the spectral one).
  FftOptions solver_options = options.solver;
  if (!problem.material.coating.empty()) {
    if (!problem.material.halfspace_E || !problem.material.indenter_compliance)
      throw InputError("coating", "[coating]",
                       "needs the substrate's and the indenters' own moduli: give "
                       "material.halfspace_E, halfspace_nu, indenter_E and indenter_nu in place "
                       "of contact_modulus");
    solver_options.coating = std::make_shared<const LayeredHalfSpace>(
        problem.material.coating, *problem.material.halfspace_E, problem.material.halfspace_nu);
    solver_options.indenter_compliance = *problem.material.indenter_compliance;
    if (options.friction_coupling != 0.0)
      throw InputError("coating", "[coating]",
                       "sliding friction between dissimilar bodies (mu beta = " +
                           format_value(options.friction_coupling) +
                           ") is coupled to the pressure on a bare half-space only");
  }
  // The sub-pixel edge law's modulus: the gap opens at a spot's edge on the scale of the pixel,
  // where a coated body responds with its stiffness at the wave number pi / pixel (its first
  // layer's where the pixel is much finer than the layer, the substrate's where much coarser).
  const auto edge_modulus_of = [&](const PeriodicGrid& grid) {
    if (!solver_options.coating) return modulus;
    const double q = std::numbers::pi / std::max(grid.dx(), grid.dy());
    const double relative =
        (2.0 * solver_options.indenter_compliance / q + solver_options.coating->compliance(q)) * q *
        modulus / 2.0;
    return modulus / relative;
  };
  const auto run = [&](std::shared_ptr<const HeightMap> surface, std::vector<double>&& first) {
    PeriodicContactSolver solver(surface, modulus, solver_options);
    if (progress) {
      // Every 5th iteration (each costs about four FFT pairs): where the conjugate gradients
      // are, for runs of seconds.
      const std::string grid =
          "grid " + std::to_string(surface->grid.nx) + " x " + std::to_string(surface->grid.ny);
      solver.set_monitor([&progress, grid](int iteration, double residual) {
        if (iteration > 0 && iteration % 5 == 0)
          progress(grid + ", iteration " + std::to_string(iteration) + ", residual " +
                   format_value(residual, 2));
      });
    }
    FftSolution field = load.kind == LoadKind::approach
                            ? solver.solve_approach(load.value, std::move(first))
                            : solver.solve_nominal_pressure(nominal, std::move(first));
    if (options.friction_coupling == 0.0) return field;
    // Friction between dissimilar bodies: the traction's normal displacement w_t(p) changes the
    // gap; solved again on h + w_t until the pressure stops changing (12 to 19 solves for mu
    // beta from 0.06 to 0.29, docs/theory.md), each solve starting from the last pressure.
    FftReport total = field.report;
    std::vector<double> w;
    for (int outer = 0; outer < 100; ++outer) {
      w = tangential_displacement(surface->grid, field.pressure, modulus, options.friction_coupling,
                                  options.friction_direction);
      HeightMap shifted = *surface;
      for (std::size_t k = 0; k < w.size(); ++k) shifted.height[k] += w[k];
      solver.set_surface(std::make_shared<const HeightMap>(std::move(shifted)));
      const std::vector<double> previous = field.pressure;
      field = load.kind == LoadKind::approach ? solver.solve_approach(load.value, previous)
                                              : solver.solve_nominal_pressure(nominal, previous);
      total.iterations += field.report.iterations;
      total.convolutions += field.report.convolutions;
      total.seconds += field.report.seconds;
      double change = 0.0, peak = 0.0;
      for (std::size_t k = 0; k < previous.size(); ++k) {
        change = std::max(change, std::abs(field.pressure[k] - previous[k]));
        peak = std::max(peak, field.pressure[k]);
      }
      if (!field.report.converged || change <= 1e-9 * peak) break;
    }
    // the displacement reported is the whole one, normal and tangential: gap = h + w - delta
    w = tangential_displacement(surface->grid, field.pressure, modulus, options.friction_coupling,
                                options.friction_direction);
    for (std::size_t k = 0; k < w.size(); ++k) field.displacement[k] += w[k];
    total.residual = field.report.residual;
    total.converged = field.report.converged;
    field.report = total;
    return field;
  };
  const PeriodicGrid fine = result.surface->grid;
  if (!lattice || options.nx > 0)
    result.grid_size_note =
        slow_size_note(lattice ? "solver.grid" : "the height map's", fine.nx, fine.ny);
  std::vector<double> first;
  if (options.error_estimate) {
    HeightMap coarse;
    if (lattice && fine.nx >= 8 && fine.ny >= 8) {
      // exactly half where the grid is even (every automatic grid), else the nearest fast size
      const auto half = [](int n) { return n % 2 == 0 ? n / 2 : smooth_size((n + 1) / 2); };
      coarse = lattice_surface(problem, half(fine.nx), half(fine.ny));
    } else if (!lattice && fine.nx % 2 == 0 && fine.ny % 2 == 0 && fine.nx >= 8 && fine.ny >= 8) {
      coarse = coarsen(*result.surface);
    }
    if (!coarse.height.empty()) {
      if (progress) {
        progress("coarse grid " + std::to_string(coarse.grid.nx) + " x " +
                 std::to_string(coarse.grid.ny) + " (error estimate)");
      }
      const PeriodicGrid coarse_grid = coarse.grid;
      const auto coarse_surface = std::make_shared<const HeightMap>(std::move(coarse));
      const FftSolution field = run(coarse_surface, {});
      result.coarse = figures_of(
          problem, *coarse_surface, field,
          find_spots(field, edge_modulus_of(field.grid), subpixel, owners(*coarse_surface)),
          result.indenters);
      result.coarse_grid = coarse_grid;
      result.grids.push_back(coarse_grid);
      first = resample(field, fine);  // the coarse contact set starts the fine solve
    }
  }
  if (progress) {
    progress("grid " + std::to_string(fine.nx) + " x " + std::to_string(fine.ny));
  }
  result.field = run(result.surface, std::move(first));
  first = {};
  result.spots = find_spots(result.field, edge_modulus_of(result.field.grid), subpixel,
                            owners(*result.surface));
  result.figures =
      figures_of(problem, *result.surface, result.field, result.spots, result.indenters);
  result.grids.push_back(fine);

  // Toward the target: double the grid while an estimate is above it, the last fine grid now
  // the coarse one and its solution the start.
  const bool refine = lattice && options.nx == 0 && result.coarse && options.target_error > 0.0;
  while (refine) {
    if (!result.field.report.converged) {  // its estimate says nothing: no finer grid
      result.refinement_note = "the solve did not converge";
      result.target_met = false;
      break;
    }
    const DiscretisationError e = discretisation_error(problem, result);
    double worst = 0.0;
    int estimates = 0;
    const auto judge = [&](double value) {
      if (!std::isfinite(value)) return;
      worst = std::max(worst, value);
      ++estimates;
    };
    for (const double value : {e.contact_radius, e.contact_area_fraction, e.max_pressure})
      judge(value);
    // Several sites: each level's radius, load and peak too.
    if (problem.basis.size() > 1)
      for (const SiteDiscretisationError& site : e.sites)
        for (const double value : {site.contact_radius, site.load_per_indenter, site.max_pressure})
          judge(value);
    if (e.same_topology && estimates == 0) {  // nothing to judge the grid by (no contact, say)
      result.refinement_note = "no estimate of the radius, area or peak pressure to refine by";
      break;
    }
    // Two grids of different contact topology say nothing of either: refine on. Nor does a
    // grid that joins spots across a crease that may hold more contact than the target allows
    // (a finer grid opens it: the seed's Fig. 6 heights at l = 0.5 and pbar = 0.21 E* join at
    // 224 x 384 and 448 x 768 and part at 896 x 1536, their area 0.14 % lower).
    const bool creases_resolved = result.figures.crease_area_fraction <=
                                  options.target_error * result.figures.contact_area_fraction;
    result.target_met = e.same_topology && creases_resolved && worst <= options.target_error;
    if (*result.target_met) break;
    const std::string why =
        !e.same_topology
            ? "; the last two grids differ in topology: " + e.topology_note
            : (!creases_resolved
                   ? "; the spots join across creases narrower than a pixel, which may hold " +
                         format_value(100.0 * result.figures.crease_area_fraction, 2) +
                         " % of the cell's area in contact that a finer grid would open"
                   : std::string());
    const PeriodicGrid now = result.field.grid;
    const PeriodicGrid next{now.lx, now.ly, 2 * now.nx, 2 * now.ny};
    const std::string size = std::to_string(next.nx) + " x " + std::to_string(next.ny);
    if (static_cast<std::int64_t>(next.nx) * next.ny > kMaxRefinedPixels ||
        next.nx > kMaxGridSide || next.ny > kMaxGridSide) {
      result.refinement_note =
          "the next grid, " + size + ", is beyond the refinement's cap of 2^22 pixels" + why;
      break;
    }
    try {
      check_resources("target_error", format_value(options.target_error),
                      kFftBytesPerPixel * static_cast<double>(next.size()), 0.0,
                      "the FFT solve on " + size + " pixels");
    } catch (const InputError& error) {
      result.refinement_note =
          "the next grid, " + size + ", would not fit: " + error.allowed() + why;
      break;
    }
    first = resample(result.field, next);
    result.coarse = result.figures;
    result.coarse_grid = now;
    result.field = {};  // its figures are kept: the fine grid's arrays can go
    result.surface = std::make_shared<const HeightMap>(lattice_surface(problem, next.nx, next.ny));
    if (progress) progress("grid " + size + " (refined toward target_error)");
    result.field = run(result.surface, std::move(first));
    first = {};
    result.spots = find_spots(result.field, edge_modulus_of(result.field.grid), subpixel,
                              owners(*result.surface));
    result.figures =
        figures_of(problem, *result.surface, result.field, result.spots, result.indenters);
    result.grids.push_back(next);
  }
  result.target_error = options.target_error;
  if (lattice)
    result.load_per_indenter = result.field.nominal_pressure / problem.indenter_density();
  result.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int ContactTopology::joined() const {
  return static_cast<int>(std::count_if(spots.begin(), spots.end(), [](const SpotTopology& spot) {
    return spot.indenters.size() > 1;
  }));
}

DiscretisationError discretisation_error(const Problem& problem, const PeriodicResult& result) {
  DiscretisationError e;
  if (!result.coarse) return e;
  const PeriodicFigures& c = *result.coarse;
  const PeriodicFigures& f = result.figures;
  const auto relative = [](double fine, double coarse) {
    return std::isfinite(fine) && std::isfinite(coarse) && fine != 0.0
               ? std::abs(coarse - fine) / std::abs(fine)
               : kNaN;
  };
  e.same_topology = c.topology == f.topology;
  const std::string coarse_grid =
      std::to_string(result.coarse_grid.nx) + " x " + std::to_string(result.coarse_grid.ny);
  if (!e.same_topology) {
    const auto describe = [](const ContactTopology& t) {
      int wrapping = 0;
      for (const SpotTopology& spot : t.spots) wrapping += spot.wraps ? 1 : 0;
      return std::to_string(t.spots.size()) + " spots (" + std::to_string(t.joined()) +
             " joined across indenters, " + std::to_string(wrapping) + " wrapping round the cell)";
    };
    e.topology_note = "the grid of half the resolution (" + coarse_grid + ") has " +
                      describe(c.topology) + ", this grid " + describe(f.topology) +
                      ": the two solve different contacts, and their difference is no estimate "
                      "of this grid's error";
  }
  // Only two grids of the same topology compare: their difference estimates the error.
  if (e.same_topology) {
    e.contact_radius = relative(f.contact_radius, c.contact_radius);
    e.contact_area_fraction = relative(f.contact_area_fraction, c.contact_area_fraction);
    if (pressure_bounded(problem)) e.max_pressure = relative(f.max_pressure, c.max_pressure);
  }
  e.nominal_pressure = relative(f.nominal_pressure, c.nominal_pressure);
  if (f.sites.size() != c.sites.size()) return e;
  // A site compares where both grids hold its indenters in the same spots.
  const std::vector<CellIndenter>& indenters = result.indenters;
  const auto spots_of = [&](const ContactTopology& t, std::size_t site) {
    std::vector<SpotTopology> out;
    for (const SpotTopology& spot : t.spots)
      if (std::any_of(spot.indenters.begin(), spot.indenters.end(), [&](int k) {
            return indenters[static_cast<std::size_t>(k)].site == static_cast<int>(site);
          }))
        out.push_back(spot);
    return out;
  };
  for (std::size_t m = 0; m < f.sites.size(); ++m) {
    SiteDiscretisationError site;
    const SiteFigures& fine_site = f.sites[m];
    const SiteFigures& coarse_site = c.sites[m];
    if (fine_site.in_contact() != coarse_site.in_contact()) {
      site.note = std::string("in contact on ") +
                  (fine_site.in_contact() ? "this grid" : coarse_grid) +
                  " only: the level is about to enter contact, refine the grid or read the "
                  "entry load";
    } else if (!fine_site.in_contact()) {
      site.note = "out of contact on both grids";
    } else if (spots_of(c.topology, m) != spots_of(f.topology, m)) {
      site.note = "the grid of half the resolution (" + coarse_grid +
                  ") joins this level's spots otherwise than this grid: its radius there is "
                  "that of another contact, no estimate";
      site.load_per_indenter = relative(fine_site.load_per_indenter, coarse_site.load_per_indenter);
    } else {
      site.contact_radius = relative(fine_site.contact_radius, coarse_site.contact_radius);
      site.load_per_indenter = relative(fine_site.load_per_indenter, coarse_site.load_per_indenter);
      if (problem.basis[m].indenter.bounded_pressure())
        site.max_pressure = relative(fine_site.max_pressure, coarse_site.max_pressure);
    }
    e.sites.push_back(site);
  }
  return e;
}

}  // namespace pericontact
