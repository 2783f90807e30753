#pragma once
/// Stress tensors in the elastic half-space, their principal values and measures, and the
/// convention for the mean in-plane stress of a periodic problem.
#include <string>

namespace pericontact {

/// The uniform in-plane stress sigma_xx = sigma_yy of the cell-averaged (q = 0) part of the
/// field. A periodic half-space under the nominal pressure p-bar has sigma_zz = -p-bar, but any
/// uniform in-plane stress satisfies its equations: the value is a convention.
enum class MeanStress {
  /// -p-bar (1 + 2 nu) / 2: the limit, deep below, of a uniform pressure p-bar on a disc whose
  /// radius grows without bound, i.e. the far field of the localization method's nominal
  /// pressure (the seed's convention)
  seed,
  /// -p-bar nu / (1 - nu): no lateral strain (a layer held laterally)
  uniaxial_strain,
  /// 0: no mean in-plane stress
  zero
};
std::string to_string(MeanStress convention);
/// The mean in-plane stress of a convention at the nominal pressure (positive, compressive).
double mean_in_plane_stress(MeanStress convention, double nominal_pressure, double poisson);

/// Stress components, tension positive; z points into the body.
struct StressTensor {
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
};

/// Principal stresses s1 >= s2 >= s3, the principal shear stress (s1 - s3)/2, von Mises and the
/// hydrostatic stress (sxx + syy + szz)/3.
struct StressMeasures {
  double s1 = 0, s2 = 0, s3 = 0, tau_max = 0, von_mises = 0, hydrostatic = 0;
};
StressMeasures measures(const StressTensor& s);

}  // namespace pericontact
