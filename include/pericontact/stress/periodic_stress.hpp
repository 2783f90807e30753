#pragma once
/// Stresses inside the elastic half-space under a periodic surface pressure given on a grid.
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "pericontact/geometry/coating.hpp"
#include "pericontact/geometry/friction.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/stress/stress_tensor.hpp"

namespace pericontact {

/// The stress field of a periodic pressure given on a grid, mode by mode: a Fourier mode of the
/// surface pressure with wave vector q decays as exp(-|q| z) with closed-form polynomials in
/// |q| z (the plane-strain solution for a pressure wave, rotated to the direction of q). The
/// pressure is taken as band limited (the spectral interpretation of the grid values).
class PeriodicStress {
 public:
  /// With `friction` active, the surface also carries the traction mu p along its direction
  /// (Cerruti's problem, mode by mode); `normal` = false leaves the pressure's own field out
  /// (the friction's field alone, to add to another method's normal field).
  /// With `coated`, the body is that coated half-space: each wave's stresses come from its
  /// layered solution (in the layer or the substrate at the depth asked for), the mean in-plane
  /// stress by the convention with the Poisson ratio there; no friction then.
  PeriodicStress(const PeriodicGrid& grid, const std::vector<double>& pressure, double poisson,
                 MeanStress convention = MeanStress::seed, const Friction& friction = {},
                 bool normal = true, std::shared_ptr<const LayeredHalfSpace> coated = nullptr);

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
  double mean_in_plane(double z) const;  ///< the mean in-plane stress at depth z
  PeriodicGrid grid_;
  double poisson_;
  Friction friction_;
  bool normal_ = true;
  MeanStress convention_ = MeanStress::seed;
  std::shared_ptr<const LayeredHalfSpace> coated_;
  std::vector<LayeredWave> waves_;    ///< a coated body: one per distinct |q|
  std::vector<std::size_t> wave_of_;  ///< each mode's wave
  double nominal_;
  double mean_in_plane_;
  std::vector<Mode> modes_;  ///< every non-zero mode of the half spectrum
};

}  // namespace pericontact
