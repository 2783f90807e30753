#pragma once
/// The pressure on the central contact spot of the localization method's solution, and a
/// tabulated copy of it for evaluation at very many points.
#include <memory>
#include <vector>

namespace pericontact {

/// Pressure on the central contact spot, p(r, theta) for r <= a. Between nodes it is evaluated
/// with the Nyström interpolant of the discretised integral equation, i.e. to quadrature accuracy.
class SpotPressure {
 public:
  SpotPressure() = default;
  /// p at polar coordinates (r, theta) around the spot centre; 0 for r >= a  [pressure].
  double operator()(double r, double theta) const;
  double contact_radius() const;
  /// Node radii, angles and pressures of the discretisation (all nodes, not only one per orbit).
  const std::vector<double>& node_radius() const;
  const std::vector<double>& node_angle() const;
  const std::vector<double>& node_pressure() const;
  struct State;
  explicit SpotPressure(std::shared_ptr<const State> state) : state_(std::move(state)) {}

 private:
  friend class SpotPressureTable;
  std::shared_ptr<const State> state_;
};

/// A tabulated copy of a spot pressure, for evaluation at very many points (the stress
/// integrals). The pressure is split as p = b(r) + E(r) h(r, theta): b holds the isolated and
/// nominal-pressure terms (closed form, or tabulated in r), E(r) = sqrt(a^2 - r^2) (its inverse
/// for the flat punch) holds the edge behaviour, and the neighbours' interaction h, smooth in
/// (r, theta), is interpolated by bicubic Lagrange polynomials on a polar grid. The grid is
/// refined with the closeness of the neighbours (the scale on which h varies); the copy agrees
/// with SpotPressure to a few 1e-6 of the peak pressure (tests/test_localization_stress.cpp).
class SpotPressureTable {
 public:
  explicit SpotPressureTable(const SpotPressure& pressure);
  /// p at polar coordinates (r, theta) around the spot centre; 0 for r >= a  [pressure].
  double operator()(double r, double theta) const;
  double contact_radius() const { return a_; }
  int radial_intervals() const { return nr_; }
  int angular_intervals() const { return nt_; }

 private:
  double radial_part(double r) const;
  std::shared_ptr<const SpotPressure::State> state_;
  double a_ = 0.0;
  bool smooth_ = true;
  bool exact_radial_ = true;  ///< b(r) evaluated in closed form (sphere, cone, flat punch)
  int nr_ = 0, nt_ = 0;    ///< intervals of the polar grid: r_i = i a / nr, theta_j = 2 pi j / nt
  std::vector<double> h_;  ///< h(r_i, theta_j) at [i * nt + j], i = 0 .. nr + 2
  int nb_ = 0;             ///< intervals of the b / E table in t (r = a sin t)
  std::vector<double> b_over_e_;
};

}  // namespace pericontact
