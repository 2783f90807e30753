#pragma once
/// The discretised solution behind SpotPressure (internal to the localization solver): the
/// nodes, weights and pressures of the Nystrom discretisation and the kernel rows that
/// interpolate it.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "pericontact/geometry/indenter.hpp"
#include "pericontact/localization/spot_pressure.hpp"

namespace pericontact {

struct SpotPressure::State {
  double a = 0.0;
  bool smooth = true;
  double modulus = 1.0;
  Indenter indenter = Indenter::sphere(1.0);
  std::size_t neighbour_count = 0;  // spots treated exactly
  int rotation_order = 1;           // of the spot's symmetry group (the solution's symmetry)
  double nearest_gap = 0.0;         // to the nearest neighbour spot's edge
  double outer_radius = 0.0;        // A_n (A_m of a level)
  double nominal_pressure = 0.0;    // pbar, acting beyond the outer radius
  double load = 0.0;                // P
  double flat_coefficient = 0.0;
  std::vector<double> r, theta, w, p;  // the spot's own nodes
  // The source nodes: every node of every spot that acts on this one (for a single level these
  // are the spot's own nodes, repeated on each neighbour), their weights and pressures.
  std::vector<double> source_w, source_p;
  // The pairs (source node l, neighbour spot j) in blocks by l: block l is [pair_begin[l],
  // pair_begin[l + 1]). Per pair: y = x_j + x_l and sqrt(|y|^2 - a^2).
  std::vector<std::size_t> pair_begin;
  std::vector<double> source_x, source_y, source_L;

  // Q(r, A) = (2/pi) arctan( sqrt(a^2 - r^2) / sqrt(A^2 - a^2) ), eq. (2.1)
  static constexpr double pi = std::numbers::pi;

  double nominal_shape(double radius) const {
    return 2.0 / pi *
           std::atan(std::sqrt(a * a - radius * radius) /
                     std::sqrt(outer_radius * outer_radius - a * a));
  }

  // sum_j K(x, x_l) / E(r) for a receiver at (radius, angle) and every source node l, into
  // `out`: the kernel without its edge factor E(r) = sqrt(a^2 - r^2) (1/sqrt for the flat
  // punch), so defined a little beyond r = a too. For the smooth kernel, with x = r e and
  // x_a = a e, the bracket is 1/d_a^2 - 1/d^2 = (d^2 - d_a^2) / (d_a^2 d^2) and
  // d^2 - d_a^2 = (a^2 - r^2)(2 e.y / (r + a) - 1), which removes E in closed form. The pairs
  // (l, j) are stored contiguously so that the loop vectorises.
  void node_factors(double radius, double angle, std::vector<double>& out,
                    std::vector<double>& scratch) const {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double x = radius * c, y = radius * s;
    const double xa = a * c, ya = a * s;
    const std::size_t n = source_w.size();
    const std::size_t pairs = source_x.size();
    scratch.resize(pairs);
    const double* sx = source_x.data();
    const double* sy = source_y.data();
    const double* sL = source_L.data();
    double* v = scratch.data();
    if (smooth) {
      const double to_edge = 2.0 / (radius + a);
      for (std::size_t q = 0; q < pairs; ++q) {
        const double dxa = xa - sx[q], dya = ya - sy[q];
        const double dx = x - sx[q], dy = y - sy[q];
        const double da2 = dxa * dxa + dya * dya;
        const double d2 = dx * dx + dy * dy;
        v[q] = sL[q] * (to_edge * (c * sx[q] + s * sy[q]) - 1.0) / (da2 * d2);
      }
    } else {
      for (std::size_t q = 0; q < pairs; ++q) {
        const double dx = x - sx[q], dy = y - sy[q];
        const double d2 = dx * dx + dy * dy;
        const double y2 = sx[q] * sx[q] + sy[q] * sy[q];
        v[q] = sL[q] * (d2 - y2) / (d2 * y2);
      }
    }
    out.resize(n);
    for (std::size_t l = 0; l < n; ++l) {
      double sum = 0.0;
      for (std::size_t q = pair_begin[l]; q < pair_begin[l + 1]; ++q) sum += v[q];
      out[l] = sum / (pi * pi);
    }
  }

  // sum_j K(x, x_l) for every source node l (the kernel row of eq. (2.1)), into `out`.
  void kernel_row(double radius, double angle, std::vector<double>& out,
                  std::vector<double>& scratch) const {
    node_factors(radius, angle, out, scratch);
    const double e = std::sqrt(a * a - radius * radius);
    const double edge = smooth ? e : 1.0 / e;
    for (double& k : out) k *= edge;
  }

  // The direction-independent terms of the interpolant: the isolated (or flat-punch) pressure
  // and the nominal pressure's share.
  double radial_part(double radius) const {
    const double pbar = nominal_pressure;
    if (smooth)
      return modulus * indenter.isolated_pressure(radius, a) + pbar * nominal_shape(radius);
    return flat_coefficient / std::sqrt(a * a - radius * radius) + pbar * nominal_shape(radius);
  }

  // Nyström interpolant: the discretised equation evaluated at any point of the spot.
  double evaluate(double radius, double angle) const {
    if (radius >= a) return 0.0;
    std::vector<double> k, scratch;
    kernel_row(radius, angle, k, scratch);
    double value = 0.0;
    for (std::size_t l = 0; l < source_w.size(); ++l) value += source_w[l] * k[l] * source_p[l];
    return value + radial_part(radius);
  }

  // The neighbours' share of the interpolant divided by its edge factor E(r): smooth in
  // (r, theta) and defined a little beyond r = a.
  double interaction_factor(double radius, double angle) const {
    std::vector<double> f, scratch;
    node_factors(radius, angle, f, scratch);
    double total = 0.0;
    for (std::size_t l = 0; l < source_w.size(); ++l) total += source_w[l] * source_p[l] * f[l];
    return total;
  }
};

}  // namespace pericontact
