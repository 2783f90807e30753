/// The surface response of a coated half-space, wave by wave.
///
/// A pressure wave P cos(k x) (k = |q|, x along q) on a stack of bonded layers over a half-space
/// is a plane-strain problem in (x, z), z into the body. In each material (shear modulus G,
/// Poisson's ratio nu) the Papkovich–Neuber form 2G u = grad(phi + z' psi) - 4 (1 - nu) psi e_z,
/// with phi and psi harmonic and z' the depth below the material's top, gives for the modes
/// phi, psi = A exp(s k z') cos(k x) (s = +-1; u_x and sigma_xz carry sin(k x)):
///   2G u_x   = k (phi + z' psi),            2G u_z   = phi_z + z' psi_z - (3 - 4 nu) psi,
///   sigma_zz = phi_zz + z' psi_zz - 2 (1 - nu) psi_z,
///   sigma_xz = k (phi_z + z' psi_z - (1 - 2 nu) psi)   (with the sine's sign taken out).
/// Each layer carries both signs (four coefficients, the growing exponentials written about the
/// layer's bottom, exp(k (z' - t)), so that no entry overflows), the substrate the decaying ones
/// (two). The surface's sigma_zz = -P and sigma_xz = 0 and the continuity of u_x, u_z,
/// sigma_zz and sigma_xz at every interface make 4 N + 2 linear equations for the 4 N + 2
/// coefficients; lengths are scaled by k, so that the system depends on k t alone.
#include "pericontact/geometry/coating.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "pericontact/error.hpp"

namespace pericontact {
namespace {

void check_material(const char* modulus_key, const char* ratio_key, double E, double nu) {
  if (!(E > 0.0) || !std::isfinite(E))
    throw InputError(modulus_key, format_value(E), "must be > 0 (a Young's modulus)");
  if (!(nu > -1.0 && nu <= 0.5))
    throw InputError(ratio_key, format_value(nu), "must lie in (-1, 0.5] (a Poisson's ratio)");
}

/// u_x, u_z, sigma_zz, sigma_xz of one mode (k = 1) of unit coefficient at depth zeta below the
/// material's top: phi-type (psi = false) or psi-type, sign s, with the exponential's value e.
std::array<double, 4> mode_column(bool psi, double s, double zeta, double e, double G, double nu) {
  const double g2 = 0.5 / G;
  if (!psi) return {e * g2, s * e * g2, e, s * e};
  return {zeta * e * g2, (zeta * s - (3.0 - 4.0 * nu)) * e * g2, (zeta - 2.0 * (1.0 - nu) * s) * e,
          (zeta * s - (1.0 - 2.0 * nu)) * e};
}

}  // namespace

void Coating::validate() const {
  for (const Layer& layer : layers) {
    if (!(layer.thickness > 0.0) || !std::isfinite(layer.thickness))
      throw InputError("coating.thickness", format_value(layer.thickness),
                       "must be > 0 (the layer's thickness, in the case's length unit)");
    check_material("coating.E", "coating.nu", layer.E, layer.nu);
  }
}

LayeredHalfSpace::LayeredHalfSpace(Coating coating, double substrate_E, double substrate_nu)
    : coating_(std::move(coating)), E_(substrate_E), nu_(substrate_nu) {
  coating_.validate();
  check_material("material.halfspace_E", "material.halfspace_nu", E_, nu_);
}

double LayeredHalfSpace::compliance(double q) const {
  if (!(q > 0.0) || !std::isfinite(q))
    throw std::invalid_argument("LayeredHalfSpace::compliance: the wave number must be > 0");
  const auto shear = [](double E, double nu) { return E / (2.0 * (1.0 + nu)); };
  const int layers = static_cast<int>(coating_.layers.size());
  const int n = 4 * layers + 2;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  // The columns of material m (0 .. layers - 1 the layers, `layers` the substrate) at depth
  // zeta below its top, into rows [row, row + 4) with the factor `sign`; for the surface rows
  // only sigma_zz and sigma_xz (entries 2, 3).
  const auto put = [&](int m, double zeta, int row, double sign, bool surface) {
    const bool substrate = m == layers;
    const double E = substrate ? E_ : coating_.layers[m].E;
    const double nu = substrate ? nu_ : coating_.layers[m].nu;
    const double G = shear(E, nu);
    const double tau = substrate ? 0.0 : q * coating_.layers[m].thickness;
    const int first = 4 * m;
    const int count = substrate ? 2 : 4;
    for (int c = 0; c < count; ++c) {
      // layers: phi-, phi+, psi-, psi+; the substrate: phi-, psi-
      const bool psi = substrate ? c == 1 : c >= 2;
      const double s = substrate ? -1.0 : (c % 2 == 0 ? -1.0 : 1.0);
      const double e = s < 0.0 ? std::exp(-zeta) : std::exp(zeta - tau);
      const std::array<double, 4> v = mode_column(psi, s, zeta, e, G, nu);
      if (surface) {
        M(row, first + c) += sign * v[2];
        M(row + 1, first + c) += sign * v[3];
      } else {
        for (int r = 0; r < 4; ++r) M(row + r, first + c) += sign * v[r];
      }
    }
  };
  put(0, 0.0, 0, 1.0, true);
  rhs[0] = -1.0;  // sigma_zz = -P at the surface (P = 1); sigma_xz = 0
  for (int j = 0; j < layers; ++j) {
    const int row = 2 + 4 * j;
    put(j, q * coating_.layers[j].thickness, row, 1.0, false);  // the layer's bottom
    put(j + 1, 0.0, row, -1.0, false);                          // the next material's top
  }
  const Eigen::VectorXd x = M.partialPivLu().solve(rhs);
  // u_z at the surface (k = 1), then scaled back: w = u_z / k for the wave k
  double uz = 0.0;
  {
    const bool substrate = layers == 0;
    const double E = substrate ? E_ : coating_.layers[0].E;
    const double nu = substrate ? nu_ : coating_.layers[0].nu;
    const double G = shear(E, nu);
    const double tau = substrate ? 0.0 : q * coating_.layers[0].thickness;
    const int count = substrate ? 2 : 4;
    for (int c = 0; c < count; ++c) {
      const bool psi = substrate ? c == 1 : c >= 2;
      const double s = substrate ? -1.0 : (c % 2 == 0 ? -1.0 : 1.0);
      const double e = s < 0.0 ? 1.0 : std::exp(-tau);
      uz += x[c] * mode_column(psi, s, 0.0, e, G, nu)[1];
    }
  }
  return uz / q;
}

double LayeredHalfSpace::relative_compliance(double q) const {
  return compliance(q) * q * substrate_modulus() / 2.0;
}

namespace {
constexpr double kTableLow = 1e-12, kTableHigh = 60.0;  // q t1 (the default range, the deep end)
constexpr double kNodesPerDecade = 600.0;
}  // namespace

SurfaceResponse::SurfaceResponse(const LayeredHalfSpace& body, double indenter_compliance,
                                 double q_min, double q_max)
    : body_(body), indenter_(indenter_compliance) {
  if (!(indenter_compliance >= 0.0) || !std::isfinite(indenter_compliance))
    throw std::invalid_argument("SurfaceResponse: the indenters' compliance must be >= 0");
  modulus_ = 1.0 / (indenter_ + 1.0 / body_.substrate_modulus());
  if (body_.coating().empty()) return;
  scale_ = body_.coating().layers.front().thickness;
  const double lo = q_min > 0.0 ? q_min * scale_ : kTableLow;
  const double hi = q_max > 0.0 ? q_max * scale_ : kTableHigh;
  low_ = std::log(std::min(lo, kTableHigh));
  high_ = std::log(std::min(std::max(hi, lo), kTableHigh));
  // at least four nodes, for the cubic
  intervals_ =
      std::max(3, static_cast<int>(std::ceil((high_ - low_) / std::log(10.0) * kNodesPerDecade)));
  step_ = (high_ - low_) / intervals_;
  if (!(step_ > 0.0)) step_ = 1e-3, high_ = low_ + 3 * step_, intervals_ = 3;
  values_.resize(static_cast<std::size_t>(intervals_) + 1);
  for (int k = 0; k <= intervals_; ++k) values_[k] = exact(std::exp(low_ + k * step_) / scale_);
  deep_ = exact(kTableHigh / scale_);
}

double SurfaceResponse::exact(double q) const {
  return (2.0 * indenter_ / q + body_.compliance(q)) * q * modulus_ / 2.0;
}

double SurfaceResponse::relative(double q) const {
  if (body_.coating().empty()) return 1.0;
  if (q * scale_ >= kTableHigh) return deep_;
  const double u = (std::log(q * scale_) - low_) / step_;
  if (!(u >= 0.0 && u <= intervals_)) return exact(q);  // outside the table: rare
  // Lagrange's cubic through the nodes i - 1 ... i + 2 (the end intervals shifted inward)
  const int i = std::clamp(static_cast<int>(u), 1, intervals_ - 2);
  const double f = u - i;
  const double w0 = -f * (f - 1.0) * (f - 2.0) / 6.0, w1 = (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0,
               w2 = -(f + 1.0) * f * (f - 2.0) / 2.0, w3 = (f + 1.0) * f * (f - 1.0) / 6.0;
  return w0 * values_[i - 1] + w1 * values_[i] + w2 * values_[i + 1] + w3 * values_[i + 2];
}

}  // namespace pericontact
