#include "pericontact/localization/spot_pressure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "pericontact/geometry/indenter.hpp"
#include "pericontact/resources.hpp"
#include "spot_pressure_state.hpp"

namespace pericontact {

namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

double SpotPressure::operator()(double r, double theta) const { return state_->evaluate(r, theta); }

namespace {
/// Weights of the cubic Lagrange polynomial through the nodes 0, 1, 2, 3 at u.
std::array<double, 4> cubic_weights(double u) {
  return {-(u - 1.0) * (u - 2.0) * (u - 3.0) / 6.0, u * (u - 2.0) * (u - 3.0) / 2.0,
          -u * (u - 1.0) * (u - 3.0) / 2.0, u * (u - 1.0) * (u - 2.0) / 6.0};
}
}  // namespace

SpotPressureTable::SpotPressureTable(const SpotPressure& pressure) : state_(pressure.state_) {
  const SpotPressure::State& s = *state_;
  a_ = s.a;
  smooth_ = s.smooth;
  const ShapeKind kind = s.indenter.kind();
  exact_radial_ = kind == ShapeKind::sphere || kind == ShapeKind::cone || kind == ShapeKind::flat;
  // h varies on the scale of the gap g to the nearest neighbour spot (its kernel's sources sit
  // there): intervals of about g / 8 in r and g / (8 a) in theta, cubic interpolation.
  const double gap = s.neighbour_count > 0 ? std::max(s.nearest_gap, 1e-3 * a_) : a_;
  // nt is a multiple of 24, hence of the rotation order k (1, 2, 3, 4 or 6): h has the lattice's
  // rotation symmetry, so one k-th of the angles is computed and the rest copied.
  nr_ = std::clamp(static_cast<int>(std::ceil(8.0 * a_ / gap)), 32, 160);
  nt_ = 24 * std::clamp(static_cast<int>(std::ceil(2.0 * pi * 8.0 * a_ / gap / 24.0)), 6, 24);
  h_.assign(static_cast<std::size_t>(nr_ + 3) * nt_, 0.0);
  if (s.neighbour_count > 0) {
    const int k = std::max(1, s.rotation_order);
    const int sector = nt_ / k;
#pragma omp parallel for schedule(dynamic) num_threads(default_threads())
    for (int i = 0; i <= nr_ + 2; ++i) {
      double* row = &h_[static_cast<std::size_t>(i) * nt_];
      for (int j = 0; j < sector; ++j)
        row[j] = s.interaction_factor(a_ * i / nr_, 2.0 * pi * j / nt_);
      for (int j = sector; j < nt_; ++j) row[j] = row[j % sector];
    }
  }
  if (!exact_radial_) {
    // b / E as a function of t, r = a sin t: smooth for the power law with k > 1 and tables.
    nb_ = 256;
    b_over_e_.resize(nb_ + 1);
    for (int i = 0; i <= nb_; ++i) {
      const double t = std::min(0.5 * pi * i / nb_, 0.5 * pi * (1.0 - 1e-9));
      const double r = a_ * std::sin(t);
      const double e = a_ * std::cos(t);
      b_over_e_[i] = s.radial_part(r) / e;
    }
  }
}

double SpotPressureTable::radial_part(double r) const {
  if (exact_radial_) return state_->radial_part(r);
  const double t = std::asin(std::min(r / a_, 1.0));
  const double u = t / (0.5 * pi) * nb_;
  const int i0 = std::clamp(static_cast<int>(u) - 1, 0, nb_ - 3);
  const auto w = cubic_weights(u - i0);
  double v = 0.0;
  for (int k = 0; k < 4; ++k) v += w[k] * b_over_e_[i0 + k];
  return v * a_ * std::cos(t);
}

double SpotPressureTable::operator()(double r, double theta) const {
  if (r >= a_) return 0.0;
  const double e2 = a_ * a_ - r * r;
  const double edge = smooth_ ? std::sqrt(e2) : 1.0 / std::sqrt(e2);
  double h = 0.0;
  if (state_->neighbour_count > 0) {
    const double u = r / a_ * nr_;
    const int i0 = std::clamp(static_cast<int>(u) - 1, 0, nr_ - 1);
    const auto wr = cubic_weights(u - i0);
    double v = theta / (2.0 * pi) * nt_;
    v -= std::floor(v / nt_) * nt_;
    const int j = static_cast<int>(v);
    const auto wt = cubic_weights(v - j + 1.0);
    int column[4];
    for (int m = 0; m < 4; ++m) {
      column[m] = j - 1 + m;
      if (column[m] < 0) column[m] += nt_;
      if (column[m] >= nt_) column[m] -= nt_;
    }
    for (int k = 0; k < 4; ++k) {
      const double* row = &h_[static_cast<std::size_t>(i0 + k) * nt_];
      double along = 0.0;
      for (int m = 0; m < 4; ++m) along += wt[m] * row[column[m]];
      h += wr[k] * along;
    }
  }
  return radial_part(r) + edge * h;
}
double SpotPressure::contact_radius() const { return state_->a; }
const std::vector<double>& SpotPressure::node_radius() const { return state_->r; }
const std::vector<double>& SpotPressure::node_angle() const { return state_->theta; }
const std::vector<double>& SpotPressure::node_pressure() const { return state_->p; }

}  // namespace pericontact
