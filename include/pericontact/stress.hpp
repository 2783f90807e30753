#pragma once
/// Stresses inside the elastic half-space under a periodic surface pressure.
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "pericontact/periodic.hpp"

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

/// The stress field of a periodic pressure given on a grid, mode by mode: a Fourier mode of the
/// surface pressure with wave vector q decays as exp(-|q| z) with closed-form polynomials in
/// |q| z (the plane-strain solution for a pressure wave, rotated to the direction of q). The
/// pressure is taken as band limited (the spectral interpretation of the grid values).
class PeriodicStress {
 public:
  PeriodicStress(const PeriodicGrid& grid, const std::vector<double>& pressure, double poisson,
                 MeanStress convention = MeanStress::seed);

  /// The stress at (x, y) and depths z (>= 0), by direct summation over the modes.
  std::vector<StressTensor> profile(double x, double y, const std::vector<double>& depths) const;
  /// The six components on the grid's pixel centres at depth z (six inverse transforms):
  /// index 0..5 = sxx, syy, szz, sxy, sxz, syz, each grid.size() values in the grid layout.
  std::array<std::vector<double>, 6> plane(double z) const;

  double nominal_pressure() const { return nominal_; }
  double poisson() const { return poisson_; }
  const PeriodicGrid& grid() const { return grid_; }

 private:
  struct Mode {
    double k, qx, qy;                  ///< |q| and the wave vector
    std::size_t at;                    ///< index of the mode's coefficient in the half spectrum
    std::complex<double> coefficient;  ///< its share of P(q) / N (a split Nyquist mode: part)
    double weight;  ///< 2 where the conjugate mode -q is implied (not in the half spectrum), else 1
  };
  PeriodicGrid grid_;
  double poisson_;
  double nominal_;
  double mean_in_plane_;
  std::vector<Mode> modes_;  ///< every non-zero mode of the half spectrum
};

}  // namespace pericontact
