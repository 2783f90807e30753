// The localization method, eq. (2.1) of the seed, discretised by the Nyström method.
//
// Unknown: the pressure p(r, theta) on the central spot r <= a. Nodes: r = a sin(t) with t at
// Gauss–Legendre points of [0, pi/2] (so that the square-root edge behaviour of p, and the
// inverse square root of the flat punch, become smooth integrands), theta on an equispaced
// (trapezoid) grid. The equation at every node reads
//   p(x) - sum_l w_l K(x, x_l) p_l - N Q(r, A_n) sum_l w_l p_l = E* G(r)            (smooth)
//   p(x) - sum_l w_l K_f(x, x_l) p_l - C / sqrt(a^2 - r^2)     = N P Q(r, A_n)      (flat)
// with, for the neighbour spot j at x_j and the source point y = x_j + x_l (eq. (1.6)),
//   K   =  sqrt(|y|^2 - a^2) / (pi^2 sqrt(a^2 - r^2)) [ 1/|x_a - y|^2 - 1/|x - y|^2 ],
//   K_f = -sqrt(|y|^2 - a^2) / (pi^2 sqrt(a^2 - r^2)) [ 1/|x - y|^2   - 1/|y|^2 ],
// x_a = a (cos theta, sin theta) the edge point at the receiver's angle. The lattice's point
// group maps the node set onto itself, and so the solution is constant on node orbits: one
// unknown per orbit.
#include "pericontact/localization/localization_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/numerics/quadrature.hpp"
#include "pericontact/resources.hpp"
#include "spot_discretisation.hpp"
#include "spot_pressure_state.hpp"

namespace pericontact {

namespace {
constexpr double pi = std::numbers::pi;
const double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

namespace {

using detail::choose_resolution;
using detail::Resolution;

// Discretisation of one spot for a fixed contact radius.
class SpotSystem {
 public:
  SpotSystem(const Problem& problem, const LocalizationOptions& options, Resolution res)
      : problem_(problem), options_(options), res_(res) {
    const auto shells = problem.lattice.shells(options.rings);
    int count = 0;
    for (const auto& shell : shells) {
      count += static_cast<int>(shell.points.size());
      for (const auto& point : shell.points) neighbours_.push_back(point);
    }
    // A_n^2 = (sum m_i + 1) / (pi N): the circle holding the central spot and its neighbours.
    outer_radius_ = std::sqrt((count + 1.0) / (pi * problem.lattice.density()));

    const detail::AngularNodes nodes =
        detail::angular_nodes(problem.lattice.point_group(), res.angular, options.use_symmetry,
                              res.clustering, problem.lattice.shells(1).front().points);
    const int nt = static_cast<int>(nodes.theta.size());
    res_.angular = nt;
    {
      // Before anything large is made: the dense system (U^2, factorised in place beside the
      // matrix) and its assembly over every node of every exact spot (U N (K + 1) kernels).
      const double n = static_cast<double>(res.radial) * nt;
      const double u =
          static_cast<double>(res.radial) * static_cast<double>(nodes.representative.size());
      const double bytes = 16.0 * u * u + 64.0 * n * (count + 1.0);
      // (measured: about 300 operations a node pair and spot; about 8 solves for a load)
      const double work = 300.0 * u * n * (count + 1.0) + 8.0 * u * u * u / 3.0;
      const bool shells = count > 6 * 50;
      const std::string key = shells                      ? "rings"
                              : options.angular_nodes > 0 ? "angular_nodes"
                              : options.radial_nodes > 0  ? "radial_nodes"
                                                          : "points";
      const std::string value = shells                   ? std::to_string(options.rings)
                                : key == "angular_nodes" ? std::to_string(options.angular_nodes)
                                : key == "radial_nodes"
                                    ? std::to_string(options.radial_nodes)
                                    : std::to_string(res.radial) + " x " + std::to_string(nt);
      check_resources(key, value, bytes, work,
                      "the localization system of " + std::to_string(res.radial) + " x " +
                          std::to_string(nt) + " nodes with " + std::to_string(count) +
                          " exact neighbour spots");
    }
    theta_ = nodes.theta;
    theta_weight_ = nodes.weight;
    orbit_of_angle_ = nodes.orbit;
    representative_angle_ = nodes.representative;
    symmetry_order_ = nodes.symmetry_order;

    const GaussLegendre radial(res.radial, 0.0, 0.5 * pi);
    t_ = radial.nodes;
    t_weight_ = radial.weights;

    // Unknown of node l = i * nt + m (radial i, angular m): (i, orbit of m).
    const int norbit = static_cast<int>(representative_angle_.size());
    column_of_.resize(res_.radial * nt);
    for (int l = 0; l < res_.radial * nt; ++l)
      column_of_[l] = (l / nt) * norbit + orbit_of_angle_[l % nt];
  }

  int unknowns() const {
    return res_.radial * static_cast<int>(representative_angle_.size()) + (smooth() ? 0 : 1);
  }
  bool smooth() const { return problem_.indenter().smooth(); }
  const Problem& problem() const { return problem_; }
  const LocalizationOptions& options() const { return options_; }
  const Resolution& resolution() const { return res_; }
  int symmetry_order() const { return symmetry_order_; }
  int neighbour_count() const { return static_cast<int>(neighbours_.size()); }
  double outer_radius() const { return outer_radius_; }

  // Solves at contact radius a. For the flat punch `load` is the prescribed P (the system is
  // linear in it); for smooth indenters the load follows from the solution.
  std::shared_ptr<SpotPressure::State> solve(double a, double load) const {
    auto state = std::make_shared<SpotPressure::State>();
    state->a = a;
    state->smooth = smooth();
    state->modulus = problem_.material.contact_modulus;
    state->indenter = problem_.indenter();
    state->neighbour_count = neighbours_.size();
    state->rotation_order = problem_.lattice.rotation_order();
    state->nearest_gap = problem_.lattice.nearest_distance() - 2.0 * a;
    state->outer_radius = outer_radius_;
    const double density = problem_.lattice.density();

    const int nr = res_.radial;
    const int nt = res_.angular;
    const int norbit = static_cast<int>(representative_angle_.size());
    const int n = nr * nt;
    state->r.resize(n);
    state->theta.resize(n);
    state->w.resize(n);
    for (int i = 0; i < nr; ++i) {
      // int_0^a g r dr = int_0^{pi/2} g(a sin t) a^2 sin t cos t dt
      const double radius = a * std::sin(t_[i]);
      const double weight = t_weight_[i] * a * a * std::sin(t_[i]) * std::cos(t_[i]);
      for (int m = 0; m < nt; ++m) {
        state->r[i * nt + m] = radius;
        state->theta[i * nt + m] = theta_[m];
        state->w[i * nt + m] = weight * theta_weight_[m];
      }
    }
    const std::size_t mj = neighbours_.size();
    state->source_w = state->w;
    state->pair_begin.resize(n + 1);
    for (int l = 0; l <= n; ++l) state->pair_begin[l] = l * mj;
    state->source_x.resize(n * mj);
    state->source_y.resize(n * mj);
    state->source_L.resize(n * mj);
    for (int l = 0; l < n; ++l) {
      const double x = state->r[l] * std::cos(state->theta[l]);
      const double y = state->r[l] * std::sin(state->theta[l]);
      for (std::size_t j = 0; j < mj; ++j) {
        const double sx = neighbours_[j][0] + x;
        const double sy = neighbours_[j][1] + y;
        state->source_x[l * mj + j] = sx;
        state->source_y[l * mj + j] = sy;
        state->source_L[l * mj + j] = std::sqrt(std::max(sx * sx + sy * sy - a * a, 0.0));
      }
    }

    // Reduced system: row = (radial i, orbit representative), column = (radial i', orbit o).
    const int size = unknowns();
    const int flat_column = nr * norbit;
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(size, size);
    Eigen::VectorXd b(size);
    std::vector<double> k, scratch;
    for (int i = 0; i < nr; ++i) {
      const double radius = state->r[i * nt];
      const double q = state->nominal_shape(radius);
      for (int o = 0; o < norbit; ++o) {
        const int row = i * norbit + o;
        state->kernel_row(radius, theta_[representative_angle_[o]], k, scratch);
        const double nominal = smooth() ? density * q : 0.0;
        for (int l = 0; l < n; ++l) A(row, column_of_[l]) -= state->w[l] * (k[l] + nominal);
        if (smooth()) {
          b(row) = state->modulus * problem_.indenter().isolated_pressure(radius, a);
        } else {
          A(row, flat_column) = -1.0 / std::sqrt(a * a - radius * radius);
          b(row) = density * load * q;
        }
      }
    }
    if (!smooth()) {  // equilibrium row: sum_l w_l p_l = P
      A.row(flat_column).setZero();
      for (int l = 0; l < n; ++l) A(flat_column, column_of_[l]) += state->w[l];
      b(flat_column) = load;
    }
    const Eigen::VectorXd solution = A.partialPivLu().solve(b);
    state->p.resize(n);
    double total = 0.0;
    for (int l = 0; l < n; ++l) {
      state->p[l] = solution(column_of_[l]);
      total += state->w[l] * state->p[l];
    }
    state->load = smooth() ? total : load;
    state->nominal_pressure = density * state->load;
    state->source_p = state->p;
    state->flat_coefficient = smooth() ? 0.0 : solution(flat_column);
    return state;
  }

 private:
  const Problem& problem_;
  LocalizationOptions options_;
  Resolution res_;
  std::vector<Vec2> neighbours_;
  double outer_radius_ = 0.0;
  std::vector<double> theta_, theta_weight_;
  std::vector<int> orbit_of_angle_;
  std::vector<int> representative_angle_;
  std::vector<int> column_of_;
  int symmetry_order_ = 1;
  std::vector<double> t_, t_weight_;
};

}  // namespace

std::string to_string(FarField far_field) {
  switch (far_field) {
    case FarField::automatic:
      return "auto";
    case FarField::nominal:
      return "nominal";
    case FarField::lattice:
      return "lattice";
  }
  return "auto";
}

void LocalizationOptions::validate() const {
  if (rings < 0 || rings > 100)
    throw InputError("rings", std::to_string(rings),
                     "must be an integer in [0, 100] (neighbour shells treated exactly; 100 "
                     "shells, 1164 spots on a hexagonal lattice, take seconds, and beyond a few "
                     "shells the results no longer change)");
  if (radial_nodes != 0 && (radial_nodes < 2 || radial_nodes > 1000))
    throw InputError("radial_nodes", std::to_string(radial_nodes),
                     "must be 0 (automatic) or an integer in [2, 1000]");
  if (angular_nodes != 0 && (angular_nodes < 4 || angular_nodes > 10000))
    throw InputError("angular_nodes", std::to_string(angular_nodes),
                     "must be 0 (automatic) or an integer in [4, 10000]");
  if (!(angular_clustering < 1.0) || std::isnan(angular_clustering))
    throw InputError("angular_clustering", format_value(angular_clustering),
                     "must be below 1 (negative = automatic)");
  if (!(load_tolerance > 0.0 && load_tolerance < 1.0))
    throw InputError("load_tolerance", format_value(load_tolerance),
                     "must lie in (0, 1) (relative tolerance on the load)");
  if (max_iterations < 1 || max_iterations > 10000)
    throw InputError("max_iterations", std::to_string(max_iterations),
                     "must be an integer in [1, 10000]");
  if (!(far_radius >= 2.0 && far_radius <= 200.0))
    throw InputError("far_radius", format_value(far_radius),
                     "must lie in [2, 200] (nearest-neighbour distances)");
}

LocalizationSolver::LocalizationSolver(Problem problem, LocalizationOptions options)
    : problem_(std::move(problem)), options_(options) {
  if (!problem_.has_indenters())
    throw InputError("surface", "(height map)",
                     "the localization method needs a lattice of axisymmetric indenters; a "
                     "height map is solved by the FFT method");
  if (options.far_field == FarField::lattice)
    throw InputError("far_field", "\"lattice\"",
                     "the single-level solver has the nominal far field only; the multi-level "
                     "solver (study::LocalizationMethod) solves the lattice far field for any "
                     "number of levels");
  if (problem_.basis.size() > 1)
    throw InputError("basis", std::to_string(problem_.basis.size()) + " sites",
                     "the localization method solves one indenter per primitive cell; a basis "
                     "of several sites is solved by the FFT method (solver.method = \"fft\")");
  options_.validate();
}

double LocalizationSolver::touching_radius() const {
  return 0.5 * problem_.lattice.nearest_distance();
}

namespace {

// Ratio of the gap to the spot diameter below which the localization method refuses a load:
// a / d <= (1 - minimum_gap) / 2.
constexpr double minimum_gap = 1e-3;

// The pure nominal-pressure model (n = 0) in closed form: p = E* G + N P Q(r, A_0) integrates to
// P = E* P_iso(a) + N P I(a), with I(a) = int Q dA = 2 A^2 arctan(a/b) - 2 a b, b^2 = A^2 - a^2.
double nominal_model_load(const Problem& problem, double a) {
  const double density = problem.lattice.density();
  const double A2 = 1.0 / (pi * density);
  const double b = std::sqrt(std::max(A2 - a * a, 0.0));
  const double integral = 2.0 * A2 * std::atan2(a, b) - 2.0 * a * b;
  return problem.material.contact_modulus * problem.indenter().isolated_load(a) /
         (1.0 - density * integral);
}

// Contact radius of the nominal-pressure model under the load P, by bisection in ln a; used to
// start the search of the full model. At most `upper`.
double nominal_model_radius(const Problem& problem, double load, double upper) {
  double lo = 1e-9 * upper, hi = upper;
  if (nominal_model_load(problem, hi) <= load) return hi;
  for (int i = 0; i < 80 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (nominal_model_load(problem, mid) < load ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

// Root of ln P(a) = ln P* on (0, a_limit] for a smooth indenter: secant iteration in
// (ln a, ln P), safeguarded by a bracket [lo, hi] with h(lo) < 0 <= h(hi).
// Where the load is not met within max_iterations linear solves, `converged` is set to false and
// the last iterate returned.
std::shared_ptr<SpotPressure::State> find_radius(const SpotSystem& system, double target,
                                                 double guess, double a_limit, int& iterations,
                                                 const LoadSpec& load, double a_touch,
                                                 bool& converged) {
  const Problem& problem = system.problem();
  const Indenter& indenter = problem.indenter();
  const double tolerance = system.options().load_tolerance;
  const std::string key = to_string(load.kind);  // the load as the solver was given it
  auto residual = [&](double a, std::shared_ptr<SpotPressure::State>& s) {
    s = system.solve(a, 0.0);
    ++iterations;
    return std::log(s->load / target);
  };
  double lo = 0.0, hi = a_limit;
  bool bracketed = false;
  auto update_bracket = [&](double a, double h) {
    if (h < 0.0 && a > lo) lo = a;
    if (h >= 0.0 && a <= hi) hi = a, bracketed = true;
  };
  double a0 = std::min(guess, 0.98 * a_limit);
  std::shared_ptr<SpotPressure::State> s0, s1;
  double h0 = residual(a0, s0);
  update_bracket(a0, h0);
  if (std::abs(h0) <= tolerance) return s0;
  if (iterations >= system.options().max_iterations) {  // no second solve allowed
    converged = false;
    return s0;
  }
  // Second point: P(a) = rho P_0(a), P_0 the nominal-pressure model, with rho frozen at a0.
  const double rho = s0->load / nominal_model_load(problem, a0);
  double a1 = nominal_model_radius(problem, target / rho, 0.999 * a_limit);
  if (std::abs(a1 - a0) < 1e-14 * a0) a1 = a0 * (1.0 + 1e-9);
  double h1 = residual(a1, s1);
  update_bracket(a1, h1);
  while (std::abs(h1) > tolerance) {
    if (iterations >= system.options().max_iterations) {
      converged = false;
      break;
    }
    double a2 = std::exp(std::log(a1) - h1 * (std::log(a1) - std::log(a0)) / (h1 - h0));
    if (!std::isfinite(a2) || a2 <= lo || a2 >= hi) {
      if (!bracketed) {
        // Nothing above the target yet: try the limit. If even that carries too little, the
        // spots would have to touch (or the table would have to be longer).
        // Checked at the resolution the limit itself needs.
        const SpotSystem limit_system(
            problem, system.options(),
            choose_resolution(system.options(), a_limit / problem.lattice.nearest_distance()));
        const auto s_limit = limit_system.solve(a_limit, 0.0);
        ++iterations;
        const double h_limit = std::log(s_limit->load / target);
        if (h_limit < 0.0) {
          if (a_limit < a_touch * (1.0 - minimum_gap))
            throw ModelLimitError("this load (" + key + " = " + format_value(load.value) +
                                  ") needs a contact radius beyond the tabulated profile's last "
                                  "radius, " +
                                  format_value(indenter.max_radius()));
          throw ModelLimitError(
              "this load (" + key + " = " + format_value(load.value) +
              ") is too high for the localization method: the contact spots would touch (a "
              "reaching half the nearest-neighbour distance, " +
              format_value(a_touch) +
              "), where the circular-spot model does not hold. The largest load it carries is "
              "about load_per_indenter = " +
              format_value(s_limit->load) + " (nominal_pressure = " +
              format_value(s_limit->load * problem.lattice.density()) + ")");
        }
        update_bracket(a_limit, h_limit);
      }
      a2 = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
    }
    a0 = a1, h0 = h1, s0 = s1;
    a1 = a2;
    h1 = residual(a1, s1);
    update_bracket(a1, h1);
    if (std::abs(a1 - a0) < 1e-15 * a1) break;
  }
  return s1;
}

}  // namespace

double LocalizationSolver::largest_radius() const {
  return touching_radius() * (1.0 - minimum_gap);
}

SingleLevelSolution LocalizationSolver::solve(const LoadSpec& load, double radius_guess) const {
  const auto start = std::chrono::steady_clock::now();
  const Indenter& indenter = problem_.indenter();
  const double density = problem_.lattice.density();
  const double d = problem_.lattice.nearest_distance();
  const double a_touch = 0.5 * d;
  const std::string key = "load." + to_string(load.kind);
  if (!(load.value > 0.0) || std::isinf(load.value))
    throw InputError(key, format_value(load.value), "must be finite and > 0");

  if (load.kind == LoadKind::approach)
    throw InputError(key, format_value(load.value),
                     "the rigid approach is a load of the FFT method (solver.method = \"fft\"); "
                     "the localization method takes load_per_indenter, nominal_pressure or "
                     "contact_radius");
  std::shared_ptr<SpotPressure::State> state;
  int iterations = 0;
  bool converged = true;
  std::unique_ptr<SpotSystem> system;

  if (!indenter.smooth()) {
    if (load.kind == LoadKind::contact_radius)
      throw InputError(key, format_value(load.value),
                       "not allowed for the flat punch: its contact radius is indenter.radius; "
                       "give load_per_indenter or nominal_pressure");
    const double a = indenter.radius();
    if (a >= a_touch)
      throw InputError("indenter.radius", format_value(a),
                       "the flat punches would touch: must be < half the nearest-neighbour "
                       "distance, " +
                           format_value(a_touch));
    const double P = load.kind == LoadKind::load_per_indenter ? load.value : load.value / density;
    system = std::make_unique<SpotSystem>(problem_, options_, choose_resolution(options_, a / d));
    state = system->solve(a, P);
    iterations = 1;
  } else if (load.kind == LoadKind::contact_radius) {
    const double a = load.value;
    if (a > a_touch * (1.0 - minimum_gap))
      throw ModelLimitError("this contact radius (" + to_string(load.kind) + " = " +
                            format_value(a) +
                            ") is too large for the localization "
                            "method: it allows at most " +
                            format_value(a_touch * (1.0 - minimum_gap)) +
                            ", just under half the nearest-neighbour distance; larger spots would "
                            "touch and the circular-spot model does not hold");
    if (a > indenter.max_radius())
      throw InputError(
          key, format_value(a),
          "exceeds the tabulated profile's last radius " + format_value(indenter.max_radius()));
    system = std::make_unique<SpotSystem>(problem_, options_, choose_resolution(options_, a / d));
    state = system->solve(a, 0.0);
    iterations = 1;
  } else {
    const double target =
        load.kind == LoadKind::load_per_indenter ? load.value : load.value / density;
    const double a_limit = std::min(a_touch * (1.0 - minimum_gap), indenter.max_radius());
    // The search starts from the nominal-pressure model's radius. The resolution follows the
    // contact radius: search with the resolution of the current estimate, and search again
    // (warm) if the converged radius asks for another one.
    double a = radius_guess > 0.0 ? radius_guess : nominal_model_radius(problem_, target, a_limit);
    Resolution used;
    for (int pass = 0; pass < 4; ++pass) {
      // The first pass runs at a moderate resolution; the final one at that of the result.
      const Resolution res = choose_resolution(options_, pass == 0 ? std::min(a / d, 0.45) : a / d);
      if (system && res == used) break;
      used = res;
      system = std::make_unique<SpotSystem>(problem_, options_, res);
      state = find_radius(*system, target, a, a_limit, iterations, load, a_touch, converged);
      a = state->a;
      if (!converged) break;
    }
  }

  SingleLevelSolution out;
  const double a = state->a;
  out.contact_radius = a;
  out.load_per_indenter = state->load;
  out.nominal_pressure = state->load * density;
  out.mean_pressure = state->load / (pi * a * a);
  out.contact_area_fraction = density * pi * a * a;
  out.pressure = SpotPressure(state);

  // Peak pressure: the best of the centre and all nodes, refined by golden-section search in r
  // along the best node's angle.
  if (indenter.bounded_pressure()) {
    const detail::SpotExtremes e = detail::spot_extremes(*state, system->resolution().radial);
    out.max_pressure = e.max_pressure;
    out.max_pressure_radius = e.max_pressure_radius;
    out.max_pressure_angle = e.max_pressure_angle;
    out.centre_pressure = e.centre_pressure;
    out.centre_pressure_spread = e.centre_pressure_spread;
  } else {
    out.max_pressure = nan;
    out.max_pressure_radius = indenter.kind() == ShapeKind::flat ? a : 0.0;
    out.centre_pressure = indenter.kind() == ShapeKind::cone ? nan : state->evaluate(0.0, 0.0);
    if (indenter.kind() == ShapeKind::power && indenter.exponent() <= 1.0)
      out.centre_pressure = nan;
  }
  out.isolated = isolated_reference(indenter, problem_.material.contact_modulus, state->load);

  auto& report = out.report;
  report.rings = options_.rings;
  report.radial_nodes = system->resolution().radial;
  report.angular_nodes = system->resolution().angular;
  report.unknowns = system->unknowns();
  report.symmetry_order = system->symmetry_order();
  report.neighbours = system->neighbour_count();
  report.outer_radius = system->outer_radius();
  report.iterations = iterations;
  report.converged = converged;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace pericontact
