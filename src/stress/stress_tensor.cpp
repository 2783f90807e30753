#include "pericontact/stress/stress_tensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pericontact {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

std::string to_string(MeanStress convention) {
  switch (convention) {
    case MeanStress::seed:
      return "seed";
    case MeanStress::uniaxial_strain:
      return "uniaxial_strain";
    case MeanStress::zero:
      return "zero";
  }
  return "seed";
}

double mean_in_plane_stress(MeanStress convention, double pbar, double nu) {
  switch (convention) {
    case MeanStress::seed:
      return -0.5 * pbar * (1.0 + 2.0 * nu);
    case MeanStress::uniaxial_strain:
      return -pbar * nu / (1.0 - nu);
    case MeanStress::zero:
      return 0.0;
  }
  return 0.0;
}

StressMeasures measures(const StressTensor& t) {
  // Eigenvalues of the symmetric 3 x 3 tensor (trigonometric solution of the characteristic
  // cubic, exact for repeated roots).
  const double mean = (t.sxx + t.syy + t.szz) / 3.0;
  const double a = t.sxx - mean, b = t.syy - mean, c = t.szz - mean;
  const double off = t.sxy * t.sxy + t.sxz * t.sxz + t.syz * t.syz;
  const double j2 = (a * a + b * b + c * c) / 2.0 + off;  // second deviatoric invariant
  StressMeasures m;
  m.hydrostatic = mean;
  m.von_mises = std::sqrt(3.0 * j2);
  if (j2 <= 1e-300) {
    m.s1 = m.s2 = m.s3 = mean;
    return m;
  }
  const double j3 = a * (b * c - t.syz * t.syz) - t.sxy * (t.sxy * c - t.syz * t.sxz) +
                    t.sxz * (t.sxy * t.syz - b * t.sxz);
  const double r = std::sqrt(j2 / 3.0);
  const double cos3 = std::clamp(j3 / (2.0 * r * r * r), -1.0, 1.0);
  const double phi = std::acos(cos3) / 3.0;
  m.s1 = mean + 2.0 * r * std::cos(phi);
  m.s3 = mean + 2.0 * r * std::cos(phi + 2.0 * kPi / 3.0);
  m.s2 = 3.0 * mean - m.s1 - m.s3;
  m.tau_max = 0.5 * (m.s1 - m.s3);
  return m;
}

}  // namespace pericontact
