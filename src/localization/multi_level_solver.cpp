// The localization method for several levels, eqs. (3.1)–(3.3) of the seed, discretised as the
// single-level solver does (Nyström: r = a sin t at Gauss–Legendre points, theta on a
// trapezoid grid, one unknown per node orbit of the spot's symmetry group).
//
// For fixed radii a_m of the levels in contact, the equation at a node x of the level-m spot is
//   p_m(x) - sum_{spots i of level j near m} sum_l w_l K_m(x, y_il) p_j(l) - pbar Q(r; a_m, A_m)
//     = E* G_m(r; a_m),        pbar = N sum_j sum_l w_l p_j(l),
// K_m the kernel of eq. (1.6) with a = a_m, y_il = x_i + x_l the l-th node of the spot i. It is
// linear in the pressures for fixed A_m; the nominal term is one rank-one update of the
// neighbour matrix (solved with the Sherman–Morrison formula). A_m follows from the equilibrium
// (3.3), pbar pi A_m^2 = P_m + sum_{i near m} P_{j(i)}, by a fixed point around the linear
// solve. The displacement at the centre of a spot of level m, less the far field's constant,
//   pi E* U_m = sum_l w_l p_m(l) / r_l + sum_i sum_l w_l p_j(l) / |y_il| - 2 pi pbar A_m
// (eq. (3.2) with the own-spot term's 1 / r restored), closes the system: U_ref - U_m equals the
// depth h_ref - h_m of every level in contact below the highest; the levels out of contact have
// a gap h_ref - h_m - (U_ref - U_m) > 0 at their apex. The radii are found by Newton's method in
// ln a (finite-difference Jacobian, Broyden updates), the set of levels in contact by adding
// those whose gap is negative.
#include "pericontact/localization/multi_level_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "pericontact/error.hpp"
#include "pericontact/geometry/independent_asperities.hpp"
#include "pericontact/localization/log_root.hpp"
#include "pericontact/numerics/quadrature.hpp"
#include "spot_discretisation.hpp"
#include "spot_pressure_state.hpp"

namespace pericontact {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The smallest gap between two spots, as a fraction of their distance, the solver accepts.
constexpr double minimum_gap = 1e-3;
}  // namespace

struct MultiLevelSolver::Arrangement {
  struct Neighbour {
    int level = 0;
    Vec2 offset{0.0, 0.0};  ///< from the central spot's centre
    double distance = 0.0;
  };
  struct Level {
    std::vector<Neighbour> neighbours;  ///< the first `rings` shells, all levels
    std::vector<Neighbour> nearest;     ///< the first shell
    std::vector<Neighbour> closest;     ///< the nearest spot of every level (its own included)
    std::vector<Neighbour> far;         ///< the lattice far field's point loads
    std::vector<LatticeSymmetry> group;
    int rotation_order = 1;
    bool regular_nearest = false;  ///< the nearest neighbours equally spaced in angle
  };
  std::vector<Level> levels;
  std::vector<double> depth;  ///< h_ref - h_m
  int reference = 0;
  double density = 0.0;  ///< of each level's sublattice
};

namespace {

using Arrangement = MultiLevelSolver::Arrangement;

// Every spot of every level at a distance in (inner, outer] from level m's centre.
std::vector<Arrangement::Neighbour> spots_around(const Problem& problem, int m, double inner,
                                                 double outer) {
  const auto [u, v] = problem.lattice.reduced_vectors();
  const double height =
      problem.lattice.cell_area() / std::max(std::hypot(u[0], u[1]), std::hypot(v[0], v[1]));
  const int span = static_cast<int>(std::ceil(outer / height)) + 2;
  std::vector<Arrangement::Neighbour> all;
  for (std::size_t j = 0; j < problem.basis.size(); ++j) {
    const Vec2 base = problem.lattice.nearest_image(
        {problem.basis[j].position[0] - problem.basis[m].position[0],
         problem.basis[j].position[1] - problem.basis[m].position[1]});
    for (int i1 = -span; i1 <= span; ++i1)
      for (int i2 = -span; i2 <= span; ++i2) {
        const Vec2 d{base[0] + i1 * u[0] + i2 * v[0], base[1] + i1 * u[1] + i2 * v[1]};
        const double r = std::hypot(d[0], d[1]);
        if (r > inner && r <= outer) all.push_back({static_cast<int>(j), d, r});
      }
  }
  return all;
}

// The spots of all levels around level m, grouped into distance shells; the first `count`.
std::vector<std::vector<Arrangement::Neighbour>> shells_around(const Problem& problem, int m,
                                                               int count) {
  const double scale = problem.nearest_indenter_distance();
  double reach = (count + 2.0) * scale;
  while (true) {
    std::vector<Arrangement::Neighbour> all = spots_around(problem, m, 1e-9 * scale, reach);
    std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) {
      if (std::abs(x.distance - y.distance) > 1e-9 * y.distance) return x.distance < y.distance;
      return std::atan2(x.offset[1], x.offset[0]) < std::atan2(y.offset[1], y.offset[0]);
    });
    std::vector<std::vector<Arrangement::Neighbour>> shells;
    for (const auto& n : all) {
      if (shells.empty() || n.distance > shells.back().front().distance * (1.0 + 1e-9))
        shells.emplace_back();
      shells.back().push_back(n);
    }
    // Complete shells only: those well inside the reach.
    while (!shells.empty() && shells.back().front().distance > reach - 2.0 * scale)
      shells.pop_back();
    if (static_cast<int>(shells.size()) >= count) {
      shells.resize(count);
      return shells;
    }
    reach *= 2.0;
  }
}

std::shared_ptr<const Arrangement> arrange(const Problem& problem,
                                           const LocalizationOptions& options) {
  const int rings = options.rings;
  auto out = std::make_shared<Arrangement>();
  const int k = static_cast<int>(problem.basis.size());
  out->reference = static_cast<int>(highest_site(problem));
  out->density = problem.lattice.density();
  for (int m = 0; m < k; ++m) {
    out->depth.push_back(problem.basis[out->reference].height - problem.basis[m].height);
    Arrangement::Level level;
    const auto shells = shells_around(problem, m, std::max(rings, 1));
    level.nearest = shells.front();
    for (int s = 0; s < rings; ++s)
      level.neighbours.insert(level.neighbours.end(), shells[s].begin(), shells[s].end());
    if (options.far_field != FarField::nominal) {
      // Every spot beyond the exact rings out to far_radius nearest-neighbour distances (the
      // lattice far field, the default for several levels).
      const double inner = rings > 0 ? shells[rings - 1].front().distance : 0.0;
      level.far = spots_around(problem, m, inner * (1.0 + 1e-9),
                               options.far_radius * problem.nearest_indenter_distance());
    }
    // The nearest spot of each level: where the spots would touch.
    for (int j = 0; j < k; ++j) {
      const Vec2 d = problem.lattice.nearest_image(
          {problem.basis[j].position[0] - problem.basis[m].position[0],
           problem.basis[j].position[1] - problem.basis[m].position[1]});
      const double r = std::hypot(d[0], d[1]);
      if (j != m) {
        level.closest.push_back({j, d, r});
      } else {
        const double l = problem.lattice.nearest_distance();
        level.closest.push_back({j, {l, 0.0}, l});
      }
    }
    level.group = site_symmetry(problem, m);
    level.rotation_order =
        static_cast<int>(std::count_if(level.group.begin(), level.group.end(),
                                       [](const LatticeSymmetry& g) { return g.sign > 0; }));
    // Equally spaced nearest neighbours: angles theta_0 + 2 pi i / s.
    const std::size_t s = level.nearest.size();
    std::vector<double> angle;
    for (const auto& n : level.nearest) angle.push_back(std::atan2(n.offset[1], n.offset[0]));
    std::sort(angle.begin(), angle.end());
    level.regular_nearest = s >= 2;
    for (std::size_t i = 0; i < s; ++i) {
      const double next = i + 1 < s ? angle[i + 1] : angle[0] + 2.0 * pi;
      if (std::abs(next - angle[i] - 2.0 * pi / s) > 1e-9) level.regular_nearest = false;
    }
    out->levels.push_back(std::move(level));
  }
  return out;
}

// The nodes of every level at one resolution.
struct Discretisation {
  detail::Resolution res;
  std::vector<double> t, t_weight;
  std::vector<detail::AngularNodes> angular;  // per level
};

Discretisation discretise(const Arrangement& arr, const LocalizationOptions& options,
                          detail::Resolution res) {
  Discretisation d;
  d.res = res;
  const GaussLegendre radial(res.radial, 0.0, 0.5 * pi);
  d.t = radial.nodes;
  d.t_weight = radial.weights;
  for (const auto& level : arr.levels) {
    std::vector<Vec2> nearest;
    for (const auto& n : level.nearest) nearest.push_back(n.offset);
    d.angular.push_back(detail::angular_nodes(level.group, res.angular, options.use_symmetry,
                                              level.regular_nearest ? res.clustering : 0.0,
                                              nearest));
  }
  return d;
}

// The pressures, loads and centre displacements for fixed radii (0 = out of contact).
struct Evaluation {
  std::vector<double> load;          // P_m
  std::vector<double> outer;         // A_m
  std::vector<double> displacement;  // pi E* U_m, less the far field's constant
  std::vector<double> own;           // its own-spot share
  double pbar = 0.0;
  int unknowns = 0;
  std::vector<std::shared_ptr<SpotPressure::State>> states;  // per level; null out of contact
};

Evaluation evaluate(const Problem& problem, const Arrangement& arr, const Discretisation& disc,
                    const std::vector<double>& a, const std::vector<double>& outer_guess) {
  const int k = static_cast<int>(arr.levels.size());
  const int nr = disc.res.radial;
  const double modulus = problem.material.contact_modulus;
  const double density = arr.density;
  // Global source nodes: every node of every level in contact.
  std::vector<int> block(k + 1, 0), node_begin(k + 1, 0);
  for (int j = 0; j < k; ++j) {
    const int nt = static_cast<int>(disc.angular[j].theta.size());
    const int norbit = static_cast<int>(disc.angular[j].representative.size());
    block[j + 1] = block[j] + (a[j] > 0.0 ? nr * norbit : 0);
    node_begin[j + 1] = node_begin[j] + (a[j] > 0.0 ? nr * nt : 0);
  }
  const int size = block[k];
  const int nodes = node_begin[k];
  // The lattice far field: one more source per level in contact, its point load P_j (weight 1,
  // pressure P_j), acting from that level's far sites.
  std::vector<int> virtual_level;
  for (int j = 0; j < k; ++j)
    if (a[j] > 0.0 && !arr.levels.front().far.empty()) virtual_level.push_back(j);
  const int sources = nodes + static_cast<int>(virtual_level.size());
  std::vector<double> gx(nodes), gy(nodes), gw(nodes), gr(nodes), gtheta(nodes);
  std::vector<int> column(nodes), level_of(nodes);
  for (int j = 0; j < k; ++j) {
    if (!(a[j] > 0.0)) continue;
    const auto& ang = disc.angular[j];
    const int nt = static_cast<int>(ang.theta.size());
    const int norbit = static_cast<int>(ang.representative.size());
    for (int i = 0; i < nr; ++i) {
      const double radius = a[j] * std::sin(disc.t[i]);
      const double weight =
          disc.t_weight[i] * a[j] * a[j] * std::sin(disc.t[i]) * std::cos(disc.t[i]);
      for (int m = 0; m < nt; ++m) {
        const int g = node_begin[j] + i * nt + m;
        gr[g] = radius;
        gtheta[g] = ang.theta[m];
        gx[g] = radius * std::cos(ang.theta[m]);
        gy[g] = radius * std::sin(ang.theta[m]);
        gw[g] = weight * ang.weight[m];
        column[g] = block[j] + i * norbit + ang.orbit[m];
        level_of[g] = j;
      }
    }
  }

  Evaluation ev;
  ev.unknowns = size;
  ev.states.assign(k, nullptr);
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(size, size);
  Eigen::VectorXd rhs(size);
  std::vector<double> row_radius(size);
  std::vector<int> row_level(size);
  for (int m = 0; m < k; ++m) {
    if (!(a[m] > 0.0)) continue;
    const auto& level = arr.levels[m];
    auto state = std::make_shared<SpotPressure::State>();
    state->a = a[m];
    state->smooth = true;
    state->modulus = modulus;
    state->indenter = problem.basis[m].indenter;
    state->rotation_order = level.rotation_order;
    state->nearest_gap = std::numeric_limits<double>::infinity();
    std::size_t count = 0;
    for (const auto& n : level.neighbours)
      if (a[n.level] > 0.0) {
        ++count;
        state->nearest_gap = std::min(state->nearest_gap, n.distance - a[m] - a[n.level]);
      }
    for (int g = node_begin[m]; g < node_begin[m + 1]; ++g) {
      state->r.push_back(gr[g]);
      state->theta.push_back(gtheta[g]);
      state->w.push_back(gw[g]);
    }
    state->source_w = gw;
    state->source_w.resize(sources, 1.0);
    state->pair_begin.assign(1, 0);
    const auto add_pair = [&](double sx, double sy) {
      state->source_x.push_back(sx);
      state->source_y.push_back(sy);
      state->source_L.push_back(std::sqrt(std::max(sx * sx + sy * sy - a[m] * a[m], 0.0)));
    };
    {
      // the pairs: every exact neighbour spot's nodes, then the far field's point loads
      std::vector<std::size_t> per_level(k, 0);
      for (const auto& n : level.neighbours) ++per_level[n.level];
      std::size_t total = 0;
      for (int j = 0; j < k; ++j) total += per_level[j] * (node_begin[j + 1] - node_begin[j]);
      if (!virtual_level.empty()) total += level.far.size();
      state->source_x.reserve(total);
      state->source_y.reserve(total);
      state->source_L.reserve(total);
      state->pair_begin.reserve(sources + 1);
    }
    for (int g = 0; g < nodes; ++g) {
      for (const auto& n : level.neighbours)
        if (n.level == level_of[g]) add_pair(n.offset[0] + gx[g], n.offset[1] + gy[g]);
      state->pair_begin.push_back(state->source_x.size());
    }
    for (const int j : virtual_level) {
      for (const auto& n : level.far)
        if (n.level == j) add_pair(n.offset[0], n.offset[1]);
      state->pair_begin.push_back(state->source_x.size());
    }
    if (!virtual_level.empty()) count += level.far.size();
    state->neighbour_count = count;
    const auto& ang = disc.angular[m];
    const int norbit = static_cast<int>(ang.representative.size());
    for (int i = 0; i < nr; ++i)
      for (int o = 0; o < norbit; ++o) {
        const int row = block[m] + i * norbit + o;
        row_radius[row] = a[m] * std::sin(disc.t[i]);
        row_level[row] = m;
        rhs(row) = modulus * state->indenter.isolated_pressure(row_radius[row], a[m]);
      }
    if (count > 0) {
      std::vector<double> kernel, scratch;
      for (int ro = 0; ro < nr * norbit; ++ro) {
        const int row = block[m] + ro;
        state->kernel_row(row_radius[row], ang.theta[ang.representative[ro % norbit]], kernel,
                          scratch);
        for (int g = 0; g < nodes; ++g) B(row, column[g]) -= gw[g] * kernel[g];
        // a far point load P_j = sum_g w_g p_g of the level's nodes
        for (std::size_t v = 0; v < virtual_level.size(); ++v) {
          const double kv = kernel[nodes + v];
          for (int g = node_begin[virtual_level[v]]; g < node_begin[virtual_level[v] + 1]; ++g)
            B(row, column[g]) -= gw[g] * kv;
        }
      }
    }
    ev.states[m] = state;
  }

  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
  const Eigen::VectorXd y = lu.solve(rhs);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(size);
  for (int g = 0; g < nodes; ++g) c(column[g]) += density * gw[g];
  const double cy = c.dot(y);

  // A_m: start from the guess, or the circle holding the spots inside at equal loads.
  ev.outer.assign(k, 0.0);
  for (int m = 0; m < k; ++m) {
    ev.outer[m] = outer_guess.size() == static_cast<std::size_t>(k) && outer_guess[m] > a[m]
                      ? outer_guess[m]
                      : std::sqrt((arr.levels[m].neighbours.size() + 1.0) / (pi * density * k));
    ev.outer[m] = std::max(ev.outer[m], a[m] * (1.0 + 1e-6));
  }
  Eigen::VectorXd q(size), x(size);
  ev.load.assign(k, 0.0);
  for (int iteration = 0; iteration < 200; ++iteration) {
    for (int row = 0; row < size; ++row) {
      const double am = a[row_level[row]], A = ev.outer[row_level[row]];
      q(row) = 2.0 / pi *
               std::atan(std::sqrt(am * am - row_radius[row] * row_radius[row]) /
                         std::sqrt(A * A - am * am));
    }
    const Eigen::VectorXd z = lu.solve(q);
    ev.pbar = cy / (1.0 - c.dot(z));
    x = y + ev.pbar * z;
    std::fill(ev.load.begin(), ev.load.end(), 0.0);
    for (int g = 0; g < nodes; ++g) ev.load[level_of[g]] += gw[g] * x(column[g]);
    double change = 0.0;
    for (int m = 0; m < k; ++m) {
      double inside = ev.load[m];
      for (const auto& n : arr.levels[m].neighbours) inside += ev.load[n.level];
      for (const auto& n : arr.levels[m].far) inside += ev.load[n.level];
      double A = std::sqrt(std::max(inside, 0.0) / (pi * ev.pbar));
      if (a[m] > 0.0) A = std::max(A, a[m] * (1.0 + 1e-6));
      if (a[m] > 0.0) change = std::max(change, std::abs(A - ev.outer[m]) / A);
      ev.outer[m] = A;
    }
    if (change < 1e-14 || size == 0) break;
  }

  // The states' pressures, and the centre displacements.
  std::vector<double> p(sources);
  for (int g = 0; g < nodes; ++g) p[g] = x(column[g]);
  for (std::size_t v = 0; v < virtual_level.size(); ++v) p[nodes + v] = ev.load[virtual_level[v]];
  ev.displacement.assign(k, 0.0);
  ev.own.assign(k, 0.0);
  for (int m = 0; m < k; ++m) {
    double neighbours = 0.0;
    if (auto& state = ev.states[m]) {
      state->p.assign(p.begin() + node_begin[m], p.begin() + node_begin[m + 1]);
      state->source_p = p;
      state->load = ev.load[m];
      state->nominal_pressure = ev.pbar;
      state->outer_radius = ev.outer[m];
      for (std::size_t l = 0; l < state->r.size(); ++l)
        ev.own[m] += state->w[l] * state->p[l] / state->r[l];
      // every source: the nodes of the exact spots, and the far field's point loads
      for (int g = 0; g < sources; ++g)
        for (std::size_t pq = state->pair_begin[g]; pq < state->pair_begin[g + 1]; ++pq)
          neighbours +=
              state->source_w[g] * p[g] / std::hypot(state->source_x[pq], state->source_y[pq]);
    } else {
      for (const auto& n : arr.levels[m].neighbours)
        for (int g = node_begin[n.level]; g < node_begin[n.level + 1]; ++g)
          neighbours += gw[g] * p[g] / std::hypot(n.offset[0] + gx[g], n.offset[1] + gy[g]);
      for (const auto& n : arr.levels[m].far) neighbours += ev.load[n.level] / n.distance;
    }
    ev.displacement[m] = ev.own[m] + neighbours - 2.0 * pi * ev.pbar * ev.outer[m];
  }
  return ev;
}

// a / d of the densest pair of spots in contact: their radii over the distance, halved.
double density_of_spots(const Arrangement& arr, const std::vector<double>& a) {
  double worst = 0.0;
  for (std::size_t m = 0; m < arr.levels.size(); ++m) {
    if (!(a[m] > 0.0)) continue;
    for (const auto& n : arr.levels[m].closest)
      worst = std::max(worst, 0.5 * (a[m] + a[n.level]) / n.distance);
  }
  return worst;
}

// The largest step fraction t in (0, 1] along ln a -> ln a + t dx that keeps every pair of
// spots apart by the minimum gap.
double feasible_fraction(const Arrangement& arr, const std::vector<double>& a,
                         const std::vector<int>& set, const Eigen::VectorXd& dx) {
  const auto trial = [&](double t) {
    std::vector<double> b = a;
    for (std::size_t i = 0; i < set.size(); ++i) b[set[i]] = a[set[i]] * std::exp(t * dx(i));
    for (std::size_t m = 0; m < arr.levels.size(); ++m) {
      if (!(b[m] > 0.0)) continue;
      for (const auto& n : arr.levels[m].closest)
        if (b[m] + b[n.level] > (1.0 - minimum_gap) * n.distance) return false;
    }
    return true;
  };
  double t = 1.0;
  for (int i = 0; i < 40 && !trial(t); ++i) t *= 0.5;
  return t;
}

}  // namespace

MultiLevelSolver::MultiLevelSolver(Problem problem, LocalizationOptions options)
    : problem_(std::move(problem)), options_(options) {
  if (!problem_.has_indenters())
    throw InputError("surface", "(height map)",
                     "the localization method needs a lattice of axisymmetric indenters; a "
                     "height map is solved by the FFT method");
  if (problem_.basis.size() == 1 && !problem_.basis[0].indenter.smooth())
    throw InputError("far_field", "\"lattice\"",
                     "the lattice far field takes smooth indenters; a flat punch is solved with "
                     "far_field = \"nominal\" (the default for one level)");
  for (std::size_t s = 0; s < problem_.basis.size(); ++s)
    if (!problem_.basis[s].indenter.smooth())
      throw InputError("level[" + std::to_string(s + 1) + "].shape", "\"flat\"",
                       "the localization method for several levels takes smooth indenters "
                       "(sphere, cone, power, table); flat punches at several levels are "
                       "solved by the FFT method (solver.method = \"fft\")");
  options_.validate();
  arrangement_ = arrange(problem_, options_);
}

namespace {

// Newton's method for the radii of the levels in `set` (the reference first) at the nominal
// pressure `target`. Returns the evaluation at the last iterate; `collapsed` is the level whose
// radius vanished (-1 if none).
struct NewtonResult {
  Evaluation ev;
  std::vector<double> radius;
  int collapsed = -1;
  bool converged = false;
};

}  // namespace

MultiLevelSolution MultiLevelSolver::solve_pbar(double target, const MultiLevelSolution* guess,
                                                int excluded) const {
  const auto start = std::chrono::steady_clock::now();
  const Arrangement& arr = *arrangement_;
  const int k = static_cast<int>(arr.levels.size());
  const double modulus = problem_.material.contact_modulus;
  const double tolerance = options_.load_tolerance;
  const int max_evaluations = options_.max_iterations * (k + 1);
  int evaluations = 0;
  bool converged = true;

  // Start: the guess's radii, or the highest levels carrying the load alone.
  std::vector<double> a(k, 0.0), outer;
  const int ref = arr.reference;
  if (guess && static_cast<int>(guess->levels.size()) == k) {
    for (int m = 0; m < k; ++m) {
      if (guess->levels[m].in_contact && m != excluded) a[m] = guess->levels[m].contact_radius;
      outer.push_back(guess->levels[m].outer_radius);
    }
  }
  if (!(a[ref] > 0.0)) {
    // The independent-asperity model's levels in contact and radii.
    try {
      const IndependentAsperities start = independent_asperities(problem_, target);
      for (int m = 0; m < k; ++m)
        if (start.levels[m].in_contact && m != excluded) a[m] = start.levels[m].contact_radius;
    } catch (const ModelLimitError&) {
      // profile tables too short for the simple model: the highest level alone
    }
    if (!(a[ref] > 0.0))
      a[ref] = std::min(
          problem_.basis[ref].indenter.isolated_contact_radius(target / arr.density / modulus),
          0.45 * problem_.nearest_indenter_distance());
  }
  // Keep the start inside the model's range.
  {
    const double fit = density_of_spots(arr, a);
    if (fit > 0.45)
      for (double& r : a) r *= 0.45 / fit;
  }

  const auto residuals = [&](const Evaluation& ev, const std::vector<int>& set, double scale) {
    Eigen::VectorXd f(set.size());
    f(0) = std::log(ev.pbar / target);
    for (std::size_t i = 1; i < set.size(); ++i) {
      const int m = set[i];
      f(i) = (ev.displacement[ref] - ev.displacement[m] - pi * modulus * arr.depth[m]) / scale;
    }
    return f;
  };

  Discretisation disc = discretise(arr, options_, detail::choose_resolution(options_, 0.0));
  Evaluation ev;
  Eigen::MatrixXd J;  // the last Jacobian, and the set of levels it is for
  std::vector<int> jacobian_set;
  double scale = 0.0;  // of the height residuals: the highest spot's own displacement
  for (int round = 0; round < 3 * k + 3; ++round) {
    std::vector<int> set{ref};
    for (int m = 0; m < k; ++m)
      if (m != ref && a[m] > 0.0) set.push_back(m);
    const int n = static_cast<int>(set.size());
    int collapsed = -1;
    // Resolution passes: moderate first, then that of the result.
    detail::Resolution used;
    // Pass 0 runs on half the nodes in r and theta (a sixteenth of the work per linear solve)
    // to near the answer; the next passes finish on the nodes the result asks for, starting
    // from pass 0's radii and Jacobian.
    constexpr int passes = 6;
    for (int pass = 0; pass < passes; ++pass) {
      const double fit = density_of_spots(arr, a);
      detail::Resolution res =
          detail::choose_resolution(options_, pass == 0 ? std::min(fit, 0.45) : fit);
      if (pass == 0) {
        res.radial = std::max(4, res.radial / 2);
        res.angular = std::max(12, res.angular / 2);
      }
      if (pass > 0 && res == used) break;
      used = res;
      disc = discretise(arr, options_, res);
      ev = evaluate(problem_, arr, disc, a, outer);
      ++evaluations;
      if (scale == 0.0) scale = std::max(ev.own[ref], 1e-300);
      Eigen::VectorXd f = residuals(ev, set, scale);
      bool fresh = false;
      int pinned = 0;
      const auto jacobian = [&]() {
        J.resize(n, n);
        jacobian_set = set;
        const double h = 1e-6;
        for (int i = 0; i < n; ++i) {
          std::vector<double> b = a;
          b[set[i]] *= std::exp(h);
          const Evaluation e = evaluate(problem_, arr, disc, b, ev.outer);
          ++evaluations;
          J.col(i) = (residuals(e, set, scale) - f) / h;
        }
        fresh = true;
      };
      // A Jacobian of the same levels (from the previous pass) is good enough to start with.
      if (jacobian_set != set) jacobian();
      while (f.cwiseAbs().maxCoeff() > tolerance) {
        if (evaluations >= max_evaluations) {
          converged = false;
          break;
        }
        // Close enough to know that the result needs another resolution: go on to it.
        if (pass + 1 < passes && f.cwiseAbs().maxCoeff() < (pass == 0 ? 1e-6 : 1e-5) &&
            !(detail::choose_resolution(options_, density_of_spots(arr, a)) == used)) {
          break;
        }
        Eigen::VectorXd dx = J.fullPivLu().solve(-f);
        if (!dx.allFinite()) dx = -f;
        const double biggest = dx.cwiseAbs().maxCoeff();
        if (biggest > 1.0) dx *= 1.0 / biggest;
        const double t_feasible = feasible_fraction(arr, a, set, dx);
        pinned = t_feasible < 1.0 ? pinned + 1 : 0;
        if (pinned >= 6 && f(0) < 0.0) {
          // The load needs spots closer than the model allows.
          std::string pair;
          for (int m : set)
            for (const auto& nb : arr.levels[m].closest)
              if (a[m] + a[nb.level] > 0.99 * (1.0 - minimum_gap) * nb.distance && pair.empty())
                pair = "levels " + std::to_string(m + 1) + " and " + std::to_string(nb.level + 1);
          throw ModelLimitError(
              "this load (nominal_pressure = " + format_value(target) +
              ") is too high for the localization method: the contact spots of " +
              (pair.empty() ? std::string("two levels") : pair) +
              " would touch, where the circular-spot model does not hold; the FFT method "
              "(solver.method = \"fft\") solves it");
        }
        double t = 0.95 * t_feasible;
        if (t_feasible == 1.0) t = 1.0;
        bool accepted = false;
        for (int attempt = 0; attempt < 10 && !accepted; ++attempt, t *= 0.5) {
          std::vector<double> b = a;
          for (int i = 0; i < n; ++i) b[set[i]] = a[set[i]] * std::exp(t * dx(i));
          Evaluation e = evaluate(problem_, arr, disc, b, ev.outer);
          ++evaluations;
          const Eigen::VectorXd fn = residuals(e, set, scale);
          if (fn.norm() < f.norm() || !fresh) {
            if (fn.norm() >= f.norm()) break;  // a stale Jacobian: refresh it below
            // Broyden's update of the Jacobian along the step taken.
            const Eigen::VectorXd step = t * dx;
            J += (fn - f - J * step) * step.transpose() / step.squaredNorm();
            fresh = false;
            a = b;
            ev = std::move(e);
            f = fn;
            accepted = true;
          }
        }
        if (!accepted) {
          if (fresh) {
            converged = false;
            break;
          }
          jacobian();
        }
        for (int i = 1; i < n; ++i)
          if (a[set[i]] < 1e-7 * a[ref]) collapsed = set[i];
        if (collapsed >= 0) break;
      }
      outer = ev.outer;
      if (collapsed >= 0 || !converged) break;
    }
    if (collapsed >= 0) {
      a[collapsed] = 0.0;
      converged = true;
      continue;
    }
    if (!converged) break;
    // Levels out of contact whose apex the surface has passed enter the contact.
    bool added = false;
    for (int m = 0; m < k; ++m) {
      if (a[m] > 0.0 || m == excluded) continue;
      const double gap =
          arr.depth[m] - (ev.displacement[ref] - ev.displacement[m]) / (pi * modulus);
      if (gap < -1e-12 * arr.depth[m]) {
        double radius = 0.0;
        isolated_load_at_approach(problem_.basis[m].indenter, -gap, radius);
        a[m] = std::max(radius, 1e-4 * a[ref]);
        added = true;
      }
    }
    if (!added) break;
  }

  MultiLevelSolution out;
  out.reference_level = ref;
  out.nominal_pressure = ev.pbar;
  out.levels.resize(k);
  for (int m = 0; m < k; ++m) {
    LevelSolution& level = out.levels[m];
    level.outer_radius = ev.outer[m];
    level.load_per_indenter = ev.load[m];
    level.neighbours = static_cast<int>(arr.levels[m].neighbours.size());
    out.load_per_cell += ev.load[m];
    if (ev.states[m]) {
      const auto& state = ev.states[m];
      level.in_contact = true;
      level.contact_radius = a[m];
      level.pressure = SpotPressure(state);
      out.contact_area_fraction += arr.density * pi * a[m] * a[m];
      if (problem_.basis[m].indenter.bounded_pressure()) {
        const detail::SpotExtremes e = detail::spot_extremes(*state, disc.res.radial);
        level.max_pressure = e.max_pressure;
        level.max_pressure_radius = e.max_pressure_radius;
        level.max_pressure_angle = e.max_pressure_angle;
        level.centre_pressure = e.centre_pressure;
        level.centre_pressure_spread = e.centre_pressure_spread;
      }
    } else {
      level.gap = arr.depth[m] - (ev.displacement[ref] - ev.displacement[m]) / (pi * modulus);
    }
  }
  auto& report = out.report;
  report.rings = options_.rings;
  report.radial_nodes = disc.res.radial;
  report.angular_nodes = static_cast<int>(disc.angular[ref].theta.size());
  report.unknowns = ev.unknowns;
  report.symmetry_order = disc.angular[ref].symmetry_order;
  report.neighbours = static_cast<int>(arr.levels[ref].neighbours.size());
  report.outer_radius = ev.outer[ref];
  report.iterations = evaluations;
  report.converged = converged;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

MultiLevelSolution MultiLevelSolver::solve(const LoadSpec& load,
                                           const MultiLevelSolution* guess) const {
  const std::string key = "load." + to_string(load.kind);
  if (!(load.value > 0.0) || !std::isfinite(load.value))
    throw InputError(key, format_value(load.value), "must be finite and > 0");
  double pbar = 0.0;
  switch (load.kind) {
    case LoadKind::nominal_pressure:
      pbar = load.value;
      break;
    case LoadKind::load_per_indenter:
      pbar = load.value * problem_.indenter_density();
      break;
    default:
      throw InputError(key, format_value(load.value),
                       "the localization method for several levels takes nominal_pressure, "
                       "load_per_cell, P_prime, pbar_prime or load_per_indenter (the mean over "
                       "the levels); the approach is a load of the FFT method");
  }
  return solve_pbar(pbar, guess, -1);
}

double MultiLevelSolver::entry_nominal_pressure(int level) const {
  const Arrangement& arr = *arrangement_;
  if (arr.depth.at(level) == 0.0) return 0.0;
  // The gap at the level's apex, kept out of contact, relative to its depth: it falls as the
  // load rises. Bracket the root from the independent-asperity model's entry load, then
  // regula falsi (Illinois) in ln pbar.
  const double depth = arr.depth[level];
  MultiLevelSolution last;
  bool have_last = false;
  const auto gap = [&](double pbar) {
    last = solve_pbar(pbar, have_last ? &last : nullptr, level);
    have_last = true;
    return last.levels[level].gap / depth;
  };
  try {
    return log_root(gap, independent_entry_pressure(problem_, level));
  } catch (const ModelLimitError&) {
    return nan;  // the spots would touch before the level enters
  }
}

std::vector<double> MultiLevelSolver::entry_nominal_pressures() const {
  std::vector<double> out;
  for (std::size_t m = 0; m < problem_.basis.size(); ++m)
    out.push_back(entry_nominal_pressure(static_cast<int>(m)));
  return out;
}

}  // namespace pericontact
