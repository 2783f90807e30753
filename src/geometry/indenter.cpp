#include "pericontact/geometry/indenter.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/numerics/quadrature.hpp"

namespace pericontact {

namespace {
constexpr double pi = std::numbers::pi;
const double nan = std::numeric_limits<double>::quiet_NaN();

void require_positive(const char* key, double value) {
  if (!(value > 0.0) || std::isinf(value))
    throw InputError(key, format_value(value), "must be finite and > 0");
}

// int_0^{pi/2} sin^{k-1}(phi) dphi = (sqrt(pi)/2) Gamma(k/2) / Gamma((k+1)/2).
double sine_power_integral(double k) {
  return 0.5 * std::sqrt(pi) * std::exp(std::lgamma(0.5 * k) - std::lgamma(0.5 * (k + 1.0)));
}

// Tanh-sinh (double-exponential) quadrature on [lo, hi]: x = mid + half tanh((pi/2) sinh u),
// the trapezoid rule in u. Its nodes crowd toward both ends doubly exponentially, so integrable
// end-point singularities (logarithms, inverse square roots) cost little. The step is halved
// until two successive sums agree to `tolerance` (relative).
double tanh_sinh(const std::function<double(double)>& f, double lo, double hi, double tolerance) {
  const double half = 0.5 * (hi - lo);
  auto term = [&](double u) {
    const double s = 0.5 * pi * std::sinh(u);
    const double c = std::cosh(s);
    const double offset = half * std::tanh(s);
    const double weight = half * 0.5 * pi * std::cosh(u) / (c * c);
    // distance to the nearer end, computed without cancellation
    const double to_end = half / (std::exp(2.0 * std::abs(s)) + 1.0) * 2.0;
    if (!(to_end > 0.0) || weight < 1e-300) return 0.0;
    const double x = offset > 0.0 ? hi - to_end : lo + to_end;
    return weight * f(x);
  };
  const double u_max = 3.2;  // weights below 1e-15 relative beyond
  double h = 0.5;
  double sum = term(0.0);
  for (double u = h; u <= u_max; u += h) sum += term(u) + term(-u);
  double estimate = h * sum;
  for (int level = 0; level < 9; ++level) {
    h *= 0.5;
    for (double u = h; u <= u_max; u += 2.0 * h) sum += term(u) + term(-u);
    const double next = h * sum;
    if (std::abs(next - estimate) <= tolerance * std::abs(next)) return next;
    estimate = next;
  }
  return estimate;
}
}  // namespace

std::string to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere:
      return "sphere";
    case ShapeKind::cone:
      return "cone";
    case ShapeKind::power:
      return "power";
    case ShapeKind::table:
      return "table";
    case ShapeKind::flat:
      return "flat";
  }
  return "unknown";
}

// Cubic spline of a tabulated profile, clamped to f'(0) = 0 (an axisymmetric smooth tip) and
// natural (f'' = 0) at the last radius. Also holds g(t) = delta'(t)/t, tabulated once on a fine
// uniform grid and itself interpolated by a natural cubic spline.
struct Indenter::Spline {
  std::vector<double> x, y, second;  // knots, values, second derivatives at the knots

  static std::vector<double> second_derivatives(const std::vector<double>& x,
                                                const std::vector<double>& y, bool clamp_start) {
    // Tridiagonal system for the knot second derivatives M_i (Thomas algorithm).
    const std::size_t n = x.size();
    if (n < 3) return std::vector<double>(n, 0.0);  // callers pass >= 4 knots
    std::vector<double> sub(n, 0.0), diag(n, 1.0), sup(n, 0.0), rhs(n, 0.0);
    if (clamp_start) {  // f'(x0) = 0: (2 M0 + M1) h0 / 6 = (y1 - y0) / h0
      const double h = x[1] - x[0];
      diag[0] = h / 3.0;
      sup[0] = h / 6.0;
      rhs[0] = (y[1] - y[0]) / h;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = x[i] - x[i - 1];
      const double h1 = x[i + 1] - x[i];
      sub[i] = h0 / 6.0;
      diag[i] = (h0 + h1) / 3.0;
      sup[i] = h1 / 6.0;
      rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    }
    for (std::size_t i = 1; i < n; ++i) {
      const double m = sub[i] / diag[i - 1];
      diag[i] -= m * sup[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    std::vector<double> m(n);
    m[n - 1] = rhs[n - 1] / diag[n - 1];
    for (int i = static_cast<int>(n) - 2; i >= 0; --i)
      m[i] = (rhs[i] - sup[i] * m[i + 1]) / diag[i];
    return m;
  }

  std::size_t segment(double r) const {
    const auto it = std::upper_bound(x.begin(), x.end(), r);
    std::size_t i = it == x.begin() ? 0 : static_cast<std::size_t>(it - x.begin()) - 1;
    return std::min(i, x.size() - 2);
  }
  // value, first and second derivative at r
  void evaluate(double r, double& f, double& df, double& d2f) const {
    const std::size_t i = segment(r);
    const double h = x[i + 1] - x[i];
    const double A = (x[i + 1] - r) / h;
    const double B = (r - x[i]) / h;
    f = A * y[i] + B * y[i + 1] +
        ((A * A * A - A) * second[i] + (B * B * B - B) * second[i + 1]) * h * h / 6.0;
    df = (y[i + 1] - y[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * second[i] +
         (3.0 * B * B - 1.0) / 6.0 * h * second[i + 1];
    d2f = A * second[i] + B * second[i + 1];
  }
  double laplacian(double r) const {
    double f, df, d2f;
    evaluate(r, f, df, d2f);
    if (r < 1e-12 * x.back()) return 2.0 * d2f;
    return d2f + df / r;
  }

  // g(t) = delta'(t)/t = int_0^{pi/2} sin(phi) Lap f(t sin phi) dphi, integrated piece by piece
  // between the knots (where Lap f is smooth) with a 6-point rule per piece.
  std::vector<double> gx, gy, gsecond;
  double g_exact(double t) const {
    static const GaussLegendre rule(6);
    std::vector<double> breaks{0.0};
    for (double knot : x)
      if (knot > 0.0 && knot < t) breaks.push_back(std::asin(knot / t));
    breaks.push_back(0.5 * pi);
    double sum = 0.0;
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      const double lo = breaks[b];
      const double hi = breaks[b + 1];
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double phi = 0.5 * (lo + hi) + 0.5 * (hi - lo) * rule.nodes[i];
        sum += 0.5 * (hi - lo) * rule.weights[i] * std::sin(phi) * laplacian(t * std::sin(phi));
      }
    }
    return sum;
  }
  /// Knots above which g is integrated on the spline resampled at this many knots: the work
  /// stays linear in the table's length (1025 values of g, each over every knot, took 24 s for
  /// 200 000 rows), and the curvature of so dense a table is mostly its rounding noise.
  static constexpr std::size_t kMaxLaplacianKnots = 2049;

  void tabulate_g() {
    if (x.size() > kMaxLaplacianKnots) {
      Spline coarse;
      coarse.x.resize(kMaxLaplacianKnots);
      coarse.y.resize(kMaxLaplacianKnots);
      for (std::size_t k = 0; k < kMaxLaplacianKnots; ++k) {
        coarse.x[k] = x.back() * static_cast<double>(k) / (kMaxLaplacianKnots - 1);
        double df = 0.0, d2f = 0.0;
        evaluate(coarse.x[k], coarse.y[k], df, d2f);
      }
      coarse.second = second_derivatives(coarse.x, coarse.y, true);
      coarse.tabulate_g();
      gx = std::move(coarse.gx);
      gy = std::move(coarse.gy);
      gsecond = std::move(coarse.gsecond);
      return;
    }
    const int n = 1024;
    gx.resize(n + 1);
    gy.resize(n + 1);
    for (int i = 0; i <= n; ++i) {
      gx[i] = x.back() * i / n;
      gy[i] = i == 0 ? laplacian(0.0) : g_exact(gx[i]);
    }
    gsecond = second_derivatives(gx, gy, false);
  }
  double g(double t) const {
    const double h = gx[1] - gx[0];
    const double q = t / h;  // (compared before the cast: a huge or NaN q has no index)
    const double last = static_cast<double>(gx.size() - 2);
    const std::size_t i = q >= 0.0 && q < last ? static_cast<std::size_t>(q)
                          : q >= last          ? gx.size() - 2
                                               : 0;
    const double A = (gx[i + 1] - t) / h;
    const double B = (t - gx[i]) / h;
    return A * gy[i] + B * gy[i + 1] +
           ((A * A * A - A) * gsecond[i] + (B * B * B - B) * gsecond[i + 1]) * h * h / 6.0;
  }
};

Indenter Indenter::sphere(double radius) {
  require_positive("indenter.radius", radius);
  Indenter s;
  s.kind_ = ShapeKind::sphere;
  s.radius_ = radius;
  return s;
}

Indenter Indenter::cone(double slope) {
  require_positive("indenter.slope", slope);
  Indenter s;
  s.kind_ = ShapeKind::cone;
  s.slope_ = slope;
  s.exponent_ = 1.0;
  s.radius_ = nan;
  return s;
}

Indenter Indenter::power(double coefficient, double exponent) {
  require_positive("indenter.coefficient", coefficient);
  if (!(exponent >= 1.0) || std::isinf(exponent))
    throw InputError("indenter.exponent", format_value(exponent), "must be finite and >= 1");
  Indenter s;
  s.kind_ = ShapeKind::power;
  s.slope_ = coefficient;
  s.exponent_ = exponent;
  s.radius_ = nan;
  return s;
}

Indenter Indenter::flat(double radius) {
  require_positive("indenter.radius", radius);
  Indenter s;
  s.kind_ = ShapeKind::flat;
  s.radius_ = radius;
  return s;
}

Indenter Indenter::table(std::vector<double> radius, std::vector<double> height,
                         std::string source) {
  const std::string key = "indenter.file";
  if (radius.size() != height.size())
    throw InputError(key, source, "radius and height columns must have the same length");
  if (radius.size() < 4)
    throw InputError(key, source,
                     "needs at least 4 rows (r, f), has " + std::to_string(radius.size()));
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (!std::isfinite(radius[i]) || !std::isfinite(height[i]))
      throw InputError(key, source, "row " + std::to_string(i + 1) + ": values must be finite");
  }
  if (radius[0] != 0.0)
    throw InputError(
        key, source,
        "the first radius must be 0 (the indenter's axis), is " + format_value(radius[0]));
  for (std::size_t i = 1; i < radius.size(); ++i)
    if (!(radius[i] > radius[i - 1]))
      throw InputError(key, source,
                       "row " + std::to_string(i + 1) + ": radii must increase strictly (" +
                           format_value(radius[i - 1]) + " then " + format_value(radius[i]) + ")");
  const double base = height[0];
  for (double& h : height) h -= base;
  // The spot is a disc about the axis: the profile must rise (or stay level) from the axis.
  for (std::size_t i = 1; i < height.size(); ++i)
    if (height[i] < height[i - 1])
      throw InputError(key, source,
                       "row " + std::to_string(i + 1) +
                           ": the profile falls with r (f = " + format_value(height[i - 1] + base) +
                           " then " + format_value(height[i] + base) +
                           "); an indenter's profile must not fall from its axis outward "
                           "(f(r) non-decreasing), or the contact is no disc about the axis");
  if (height.back() <= 0.0)
    throw InputError(key, source,
                     "the profile is level (f the same at every radius): that is a flat punch; "
                     "use shape = \"flat\" with its radius");
  auto spline = std::make_shared<Spline>();
  spline->x = std::move(radius);
  spline->y = std::move(height);
  spline->second = Spline::second_derivatives(spline->x, spline->y, true);
  spline->tabulate_g();
  Indenter s;
  s.kind_ = ShapeKind::table;
  s.radius_ = nan;
  s.source_ = std::move(source);
  s.spline_ = std::move(spline);
  return s;
}

double Indenter::max_radius() const {
  if (kind_ == ShapeKind::table) return spline_->x.back();
  if (kind_ == ShapeKind::flat) return radius_;
  return std::numeric_limits<double>::infinity();
}

double Indenter::height(double r) const {
  switch (kind_) {
    case ShapeKind::sphere:
      return r * r / (2.0 * radius_);
    case ShapeKind::cone:
      return slope_ * r;
    case ShapeKind::power:
      return slope_ * std::pow(r, exponent_);
    case ShapeKind::flat:
      return r <= radius_ ? 0.0 : std::numeric_limits<double>::infinity();
    case ShapeKind::table: {
      double f, df, d2f;
      spline_->evaluate(r, f, df, d2f);
      return f;
    }
  }
  return nan;
}

double Indenter::laplacian(double r) const {
  switch (kind_) {
    case ShapeKind::sphere:
      return 2.0 / radius_;
    case ShapeKind::cone:
      return slope_ / r;
    case ShapeKind::power:
      return slope_ * exponent_ * exponent_ * std::pow(r, exponent_ - 2.0);
    case ShapeKind::flat:
      return 0.0;
    case ShapeKind::table:
      return spline_->laplacian(r);
  }
  return nan;
}

double Indenter::approach_rate(double t) const {
  switch (kind_) {
    case ShapeKind::sphere:
      return 2.0 * t / radius_;
    case ShapeKind::cone:
      return 0.5 * pi * slope_;
    case ShapeKind::power:
      return slope_ * exponent_ * exponent_ * sine_power_integral(exponent_) *
             std::pow(t, exponent_ - 1.0);
    case ShapeKind::table:
      return t * spline_->g(t);
    case ShapeKind::flat:
      return nan;
  }
  return nan;
}

double Indenter::isolated_approach(double a) const {
  switch (kind_) {
    case ShapeKind::sphere:
      return a * a / radius_;
    case ShapeKind::cone:
      return 0.5 * pi * slope_ * a;
    case ShapeKind::power:
      return slope_ * exponent_ * sine_power_integral(exponent_) * std::pow(a, exponent_);
    case ShapeKind::table: {
      static const GaussLegendre rule(48);
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double t = 0.5 * a * (1.0 + rule.nodes[i]);
        sum += rule.weights[i] * approach_rate(t);
      }
      return 0.5 * a * sum;
    }
    case ShapeKind::flat:
      return nan;
  }
  return nan;
}

double Indenter::isolated_pressure(double r, double a) const {
  if (r >= a) return 0.0;
  switch (kind_) {
    case ShapeKind::sphere:
      return 2.0 * std::sqrt(a * a - r * r) / (pi * radius_);
    case ShapeKind::cone:
      if (r <= 0.0) return std::numeric_limits<double>::infinity();
      return 0.5 * slope_ * std::acosh(a / r);
    case ShapeKind::flat:
      return 1.0 / (2.0 * pi * a * std::sqrt(a * a - r * r));
    case ShapeKind::power: {
      // G = (1/pi) C k^2 beta int_0^U (r cosh u)^(k-1) du, U = arccosh(a/r): t = r cosh u.
      const double k = exponent_;
      const double factor = slope_ * k * k * sine_power_integral(k) / pi;
      if (r < 1e-14 * a)
        return k > 1.0 ? factor * std::pow(a, k - 1.0) / (k - 1.0)
                       : std::numeric_limits<double>::infinity();
      static const GaussLegendre rule(40);
      const double U = std::acosh(a / r);
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double u = 0.5 * U * (1.0 + rule.nodes[i]);
        sum += rule.weights[i] * std::pow(r * std::cosh(u), k - 1.0);
      }
      return factor * 0.5 * U * sum;
    }
    case ShapeKind::table: {
      // G = (1/pi) sqrt(a^2 - r^2) int_0^1 g(t) dv with t^2 = r^2 + (a^2 - r^2) v^2, g = delta'/t
      // (smooth in t^2 for a smooth profile, so the rule converges fast).
      static const GaussLegendre rule(32, 0.0, 1.0);
      const double b2 = a * a - r * r;
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double v = rule.nodes[i];
        sum += rule.weights[i] * spline_->g(std::sqrt(r * r + b2 * v * v));
      }
      return std::sqrt(b2) * sum / pi;
    }
  }
  return nan;
}

double Indenter::isolated_load(double a) const {
  switch (kind_) {
    case ShapeKind::sphere:
      return 4.0 * a * a * a / (3.0 * radius_);
    case ShapeKind::cone:
      return 0.5 * pi * slope_ * a * a;
    case ShapeKind::power: {
      const double k = exponent_;
      return 2.0 * slope_ * k * k * sine_power_integral(k) * std::pow(a, k + 1.0) / (k + 1.0);
    }
    case ShapeKind::table: {
      // P / E* = 2 int_0^a t delta'(t) dt = 2 int_0^a t^2 g(t) dt
      static const GaussLegendre rule(48);
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double t = 0.5 * a * (1.0 + rule.nodes[i]);
        sum += rule.weights[i] * t * t * spline_->g(t);
      }
      return a * sum;
    }
    case ShapeKind::flat:
      return nan;
  }
  return nan;
}

double Indenter::isolated_contact_radius(double load_over_modulus) const {
  const double w = load_over_modulus;
  switch (kind_) {
    case ShapeKind::sphere:
      return std::cbrt(0.75 * w * radius_);
    case ShapeKind::cone:
      return std::sqrt(2.0 * w / (pi * slope_));
    case ShapeKind::power: {
      const double k = exponent_;
      return std::pow((k + 1.0) * w / (2.0 * slope_ * k * k * sine_power_integral(k)),
                      1.0 / (k + 1.0));
    }
    case ShapeKind::flat:
      return radius_;
    case ShapeKind::table: {
      // P(a) increases with a: bisection on [0, r_max].
      double lo = 0.0;
      double hi = max_radius();
      if (isolated_load(hi) < w) return std::numeric_limits<double>::infinity();
      for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (isolated_load(mid) < w ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return nan;
}

bool Indenter::bounded_pressure() const {
  switch (kind_) {
    case ShapeKind::sphere:
    case ShapeKind::table:
      return true;
    case ShapeKind::power:
      return exponent_ > 1.0;
    case ShapeKind::cone:
    case ShapeKind::flat:
      return false;
  }
  return false;
}

std::string Indenter::describe() const {
  switch (kind_) {
    case ShapeKind::sphere:
      return "sphere, R = " + format_value(radius_);
    case ShapeKind::cone:
      return "cone, tan(alpha) = " + format_value(slope_);
    case ShapeKind::power:
      return "power law f = " + format_value(slope_) + " r^" + format_value(exponent_);
    case ShapeKind::flat:
      return "flat punch, radius " + format_value(radius_);
    case ShapeKind::table:
      return "tabulated profile " + source_ + " (" + std::to_string(spline_->x.size()) + " rows)";
  }
  return "unknown";
}

double galin_pressure_direct(const Indenter& indenter, double r, double a) {
  // Eq. (1.2): G(r) = (1/(4 pi^2)) int_0^a Lap f(r') H1(r, r') dr' (per unit E*), with
  // H1 = int_0^{2 pi} (2 r'/R) arctan( sqrt(a^2-r^2) sqrt(a^2-r'^2) / (a R) ) dtheta',
  // R^2 = r^2 - 2 r r' cos(theta') + r'^2. H1 has a logarithmic singularity at r' = r.
  const double sr = std::sqrt(a * a - r * r);
  auto h1 = [&](double rp) {
    const double c = sr * std::sqrt(std::max(a * a - rp * rp, 0.0)) / a;
    auto integrand = [&](double theta) {
      // R^2 = (r - r')^2 + 4 r r' sin^2(theta/2), free of cancellation near theta = 0
      const double half_sine = std::sin(0.5 * theta);
      const double R = std::sqrt((r - rp) * (r - rp) + 4.0 * r * rp * half_sine * half_sine);
      if (!(R > 0.0)) return 0.0;
      return 2.0 * rp / R * std::atan(c / R);
    };
    return 2.0 * tanh_sinh(integrand, 0.0, pi, 1e-11);  // integrand even in theta
  };
  auto outer = [&](double rp) { return indenter.laplacian(rp) * h1(rp); };
  const double tol = 1e-10;
  double total = 0.0;
  if (r > 0.0 && r < a)
    total = tanh_sinh(outer, 0.0, r, tol) + tanh_sinh(outer, r, a, tol);
  else
    total = tanh_sinh(outer, 0.0, a, tol);
  return total / (4.0 * pi * pi);
}

bool Indenter::same_profile(const Indenter& other) const {
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return kind_ == other.kind_ && same(radius_, other.radius_) && same(slope_, other.slope_) &&
         same(exponent_, other.exponent_) && spline_ == other.spline_;
}

IsolatedReference isolated_reference(const Indenter& indenter, double E, double load) {
  IsolatedReference ref;
  switch (indenter.kind()) {
    case ShapeKind::sphere:
      ref.name = "Hertz";
      break;
    case ShapeKind::cone:
      ref.name = "Sneddon";
      break;
    case ShapeKind::flat:
      ref.name = "Boussinesq";
      break;
    default:
      ref.name = "axisymmetric";
      break;
  }
  const double a = indenter.isolated_contact_radius(load / E);
  ref.contact_radius = a;
  ref.mean_pressure = load / (pi * a * a);
  if (indenter.kind() == ShapeKind::flat) {
    ref.max_pressure = nan;
    ref.approach = load / (2.0 * E * a);  // Boussinesq: P = 2 E* a delta
  } else {
    ref.approach = indenter.isolated_approach(a);
    ref.max_pressure = indenter.bounded_pressure() ? E * indenter.isolated_pressure(0.0, a) : nan;
  }
  return ref;
}

}  // namespace pericontact
