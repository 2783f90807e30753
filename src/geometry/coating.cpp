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

namespace {

/// The material m of a coated body (the substrate for m = layers): G, nu and the thickness
/// (0 for the substrate).
struct Part {
  double G, nu, thickness;
};

/// The coefficient c's mode of material `part` (layers: phi-, phi+, psi-, psi+; the substrate:
/// phi-, psi-): which potential, its sign and its exponential at zeta (lengths scaled by q).
struct Mode {
  bool psi;
  double s, e;
};
Mode mode_of(bool substrate, int c, double zeta, double tau) {
  const bool psi = substrate ? c == 1 : c >= 2;
  const double s = substrate ? -1.0 : (c % 2 == 0 ? -1.0 : 1.0);
  return {psi, s, s < 0.0 ? std::exp(-zeta) : std::exp(zeta - tau)};
}

}  // namespace

double LayeredHalfSpace::poisson_at(double z) const {
  double depth = 0.0;
  for (const Layer& layer : coating_.layers) {
    depth += layer.thickness;
    if (z < depth) return layer.nu;
  }
  return nu_;
}

LayeredWave LayeredHalfSpace::wave(double q) const {
  if (!(q > 0.0) || !std::isfinite(q))
    throw std::invalid_argument("LayeredHalfSpace::wave: the wave number must be > 0");
  const int layers = static_cast<int>(coating_.layers.size());
  const auto part = [&](int m) {
    const bool substrate = m == layers;
    const double E = substrate ? E_ : coating_.layers[m].E;
    const double nu = substrate ? nu_ : coating_.layers[m].nu;
    return Part{E / (2.0 * (1.0 + nu)), nu, substrate ? 0.0 : coating_.layers[m].thickness};
  };
  const int n = 4 * layers + 2;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  // The columns of material m at depth zeta below its top, into rows [row, row + 4) with the
  // factor `sign`; for the surface rows only sigma_zz and sigma_xz (entries 2, 3).
  const auto put = [&](int m, double zeta, int row, double sign, bool surface) {
    const bool substrate = m == layers;
    const Part p = part(m);
    const double tau = q * p.thickness;
    for (int c = 0; c < (substrate ? 2 : 4); ++c) {
      const Mode mode = mode_of(substrate, c, zeta, tau);
      const std::array<double, 4> v = mode_column(mode.psi, mode.s, zeta, mode.e, p.G, p.nu);
      if (surface) {
        M(row, 4 * m + c) += sign * v[2];
        M(row + 1, 4 * m + c) += sign * v[3];
      } else {
        for (int r = 0; r < 4; ++r) M(row + r, 4 * m + c) += sign * v[r];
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
  LayeredWave out;
  out.body_ = this;
  out.q_ = q;
  out.x_.assign(x.data(), x.data() + x.size());
  // u_z at the surface (k = 1), then scaled back: w = u_z / k for the wave k
  double uz = 0.0;
  {
    const bool substrate = layers == 0;
    const Part p = part(0);
    for (int c = 0; c < (substrate ? 2 : 4); ++c) {
      const Mode mode = mode_of(substrate, c, 0.0, q * p.thickness);
      uz += x[c] * mode_column(mode.psi, mode.s, 0.0, mode.e, p.G, p.nu)[1];
    }
  }
  out.surface_ = uz / q;
  return out;
}

WaveStress LayeredWave::stress(double z) const {
  const Coating& coating = body_->coating();
  const int layers = static_cast<int>(coating.layers.size());
  int m = 0;
  double top = 0.0;
  while (m < layers && z >= top + coating.layers[m].thickness) top += coating.layers[m++].thickness;
  const bool substrate = m == layers;
  const double nu = substrate ? body_->substrate_nu() : coating.layers[m].nu;
  const double tau = substrate ? 0.0 : q_ * coating.layers[m].thickness;
  const double zeta = q_ * (z - top);
  WaveStress out;
  for (int c = 0; c < (substrate ? 2 : 4); ++c) {
    const Mode mode = mode_of(substrate, c, zeta, tau);
    const double a = x_[4 * m + c] * mode.e;
    if (!mode.psi) {
      // phi: sigma_xx = -phi, sigma_yy = 0, sigma_zz = phi, sigma_xz = s phi (k = 1)
      out.along -= a;
      out.zz += a;
      out.shear += mode.s * a;
    } else {
      // psi: sigma_xx = -zeta psi - 2 nu s psi, sigma_yy = -2 nu s psi, sigma_zz = (zeta - 2 (1 -
      // nu) s) psi, sigma_xz = (zeta s - (1 - 2 nu)) psi
      out.along += (-zeta - 2.0 * nu * mode.s) * a;
      out.across += -2.0 * nu * mode.s * a;
      out.zz += (zeta - 2.0 * (1.0 - nu) * mode.s) * a;
      out.shear += (zeta * mode.s - (1.0 - 2.0 * nu)) * a;
    }
  }
  return out;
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
