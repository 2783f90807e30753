#pragma once
/// The exact periodic contact solver: frictionless contact of a rigid periodic surface with an
/// elastic half-space, discretised on the pixels of a rectangular cell (boundary elements),
/// the elastic response applied by FFT, the constrained problem solved by the conjugate-gradient
/// method of Polonsky & Keer (1999).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pericontact/geometry/coating.hpp"
#include "pericontact/geometry/periodic_grid.hpp"
#include "pericontact/geometry/surface.hpp"

namespace pericontact {

/// The discrete elastic response, as the Fourier multiplier from pressure to displacement.
enum class FftKernel {
  /// 2 / (E* |q|) at the grid's wave vectors: exact for band-limited pressure.
  spectral,
  /// Uniform pressure on each pixel, displacement at pixel centres (the periodised Love
  /// solution): the aliasing sum of 2 / (E* |k|) times the pixel's transform over all k = q + Q.
  pixel
};
std::string to_string(FftKernel kernel);

/// Controls of the FFT solver.
struct FftOptions {
  FftKernel kernel = FftKernel::spectral;
  double tolerance = 1e-8;     ///< on the relative residual (see FftReport::residual), 1e-12 ... 1
  int max_iterations = 20000;  ///< conjugate-gradient iterations at most, 1 ... 10^6
  /// Preconditioned conjugate gradients: the residual on the contact set is multiplied by the
  /// inverse of the elastic response on the whole cell (one more convolution per iteration,
  /// about four times fewer iterations on large grids). false: Polonsky & Keer's plain method.
  bool preconditioner = true;
  int threads = 0;  ///< threads of the transforms and loops, 0 ... 1024; 0 = all cores from
                    ///< 256 x 256 pixels on, one below
  /// The surface's hardness H: the pressure is bounded, 0 <= p <= H (an elastic-perfectly
  /// plastic surface; where p = H the surfaces may overlap, the plastic deformation). Infinity:
  /// none (the elastic problem, unchanged).
  double hardness = std::numeric_limits<double>::infinity();
  /// A coated half-space (geometry/coating.hpp), and the indenters' own compliance
  /// (1 - nu1^2) / E1 beside it: the kernel is then 2 / (E* |q|) times the surface's relative
  /// response (SurfaceResponse, tabulated for the solver's grid), E* the contact modulus given
  /// to the solver (the indenters' and the bare substrate's). The spectral kernel only. None:
  /// the homogeneous half-space.
  std::shared_ptr<const LayeredHalfSpace> coating;
  double indenter_compliance = 0.0;
  /// Throws InputError naming the field ("tolerance", "max_iterations", "threads") where a value
  /// is outside its range.
  void validate() const;
};

/// What the solver did.
struct FftReport {
  int iterations = 0;                   ///< conjugate-gradient iterations
  int convolutions = 0;                 ///< FFT convolutions (pairs of r2c + c2r transforms)
  int preconditioner_convolutions = 0;  ///< of which applied the preconditioner
  int direct_corrections = 0;      ///< iterations whose set change was applied by direct summation
  int refreshes = 0;               ///< recomputations of the displacement from the pressure
  double iteration_seconds = 0.0;  ///< time in the iterations proper (one convolution each)
  double residual = 0.0;           ///< final relative residual
  bool converged = false;
  /// The residual stopped falling above the tolerance (rounding decides there): the solve
  /// stopped early, not converged; best_residual is the lowest it reached.
  bool stagnated = false;
  double best_residual = 0.0;
  double tolerance = 0.0;  ///< the tolerance and iteration limit it ran with
  int max_iterations = 0;
  double seconds = 0.0;  ///< solve time (plans and kernel excluded)
  double setup_seconds = 0.0;
  int threads = 1;
};

/// Solution on the grid.
struct FftSolution {
  PeriodicGrid grid;
  std::vector<double> pressure;      ///< p >= 0  [pressure]
  std::vector<double> gap;           ///< g >= 0, p g = 0  [length]
  std::vector<double> displacement;  ///< w = K p, surface displacement into the body, zero
                                     ///< mean  [length]
  double nominal_pressure = 0.0;     ///< mean of p over the cell  [pressure]
  /// Rigid approach delta: the indenters' lowest point lies delta below the mean plane of the
  /// deformed surface; the gap is g = h + w - delta  [length].
  double approach = 0.0;
  double pixel_area_fraction = 0.0;    ///< pixels in contact / all pixels
  double plastic_area_fraction = 0.0;  ///< pixels at the hardness (p = H) / all pixels
  double max_pressure = 0.0;
  FftReport report;
};

/// The FFT solver for one height map: plans, kernel and work arrays are made once and reused by
/// every solve. Not thread-safe (one solve at a time per object).
class PeriodicContactSolver {
 public:
  PeriodicContactSolver(HeightMap surface, double contact_modulus, FftOptions options = {});
  /// The same for a map shared with the caller (no copy of it).
  PeriodicContactSolver(std::shared_ptr<const HeightMap> surface, double contact_modulus,
                        FftOptions options = {});
  ~PeriodicContactSolver();
  PeriodicContactSolver(const PeriodicContactSolver&) = delete;
  PeriodicContactSolver& operator=(const PeriodicContactSolver&) = delete;

  /// Solves with the nominal pressure (mean pressure over the cell) prescribed (> 0).
  /// `start`, if given (grid.size() values), is the first pressure iterate: its contact set is
  /// what matters (it is rescaled to the load), e.g. a solution on a coarser grid or of the
  /// localization method. By default the iteration starts from the uniform pressure.
  /// With a hardness: the load-controlled bounded iteration; where it loses its way (the whole
  /// contact plastic with the load short, or the plastic points carrying more than the load),
  /// the approach at which the bounded solution carries the load, by Brent's method.
  FftSolution solve_nominal_pressure(double nominal_pressure,
                                     const std::vector<double>& start = {});
  /// The same with the start's array taken over as the solver's pressure (no copy).
  FftSolution solve_nominal_pressure(double nominal_pressure, std::vector<double>&& start);
  /// Solves with the rigid approach delta prescribed (see FftSolution::approach). Without a
  /// hardness it must stay below the surface's mean height (InputError load.approach).
  FftSolution solve_approach(double approach, const std::vector<double>& start = {});
  FftSolution solve_approach(double approach, std::vector<double>&& start);

  /// w = K p for a pressure field on the grid (one convolution).
  std::vector<double> displacement(const std::vector<double>& pressure);
  /// The Fourier multiplier of the kernel at mode (i, j) of the r2c layout, times E*.
  double kernel_multiplier(int i, int j) const;

  /// Called with the iteration count and the relative residual after each iteration's
  /// residual is known (progress reports; empty = none). It must not throw unless the solve is
  /// to be abandoned.
  using Monitor = std::function<void(int iterations, double residual)>;
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  const HeightMap& surface() const { return *surface_; }
  /// Solves from now on against another height map on the same grid (plans, kernel and work
  /// arrays kept): e.g. the gap shifted by the friction's normal displacement. Throws
  /// std::invalid_argument for another grid.
  void set_surface(std::shared_ptr<const HeightMap> surface);
  /// Bytes held by the solver's arrays (height map, work arrays, spectrum, kernel, plans
  /// excluded), during a solve (the pressure, displacement and search direction then go to the
  /// solution).
  std::size_t memory_bytes() const;
  /// Runs one convolution through the solver's split transforms (for benchmarks).
  void transform_pair();

 private:
  FftSolution solve(bool load_controlled, double target, std::vector<double>&& start);
  /// The nominal pressure prescribed with a hardness: approaches solved until the load is met.
  FftSolution solve_bounded_load(double target, std::vector<double>&& start);
  struct Impl;
  std::shared_ptr<const HeightMap> surface_;
  double modulus_;
  FftOptions options_;
  std::unique_ptr<Impl> impl_;
  double setup_seconds_ = 0.0;
  Monitor monitor_;
};

}  // namespace pericontact
