#include "pericontact/geometry/rough_surface.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <mutex>
#include <numbers>
#include <random>
#include <vector>

#include "../numerics/fftw_planner.hpp"
#include "pericontact/error.hpp"

namespace pericontact {
namespace {

constexpr double kPi = std::numbers::pi;

/// Standard normal numbers from the 64-bit Mersenne twister (fully specified by the standard),
/// by the Box-Muller transform: the same on every platform, unlike std::normal_distribution.
class Normals {
 public:
  explicit Normals(std::uint64_t seed) : engine_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // uniform in (0, 1]: 53 random bits
    const auto uniform = [this] {
      return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    };
    const double u1 = uniform(), u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

void SelfAffineSurface::validate() const {
  if (!(lx > 0.0 && ly > 0.0 && std::isfinite(lx) && std::isfinite(ly)))
    throw InputError("size", format_value(lx) + " x " + format_value(ly),
                     "the cell's sides must be positive and finite");
  if (!grid_shape_allowed(nx, ny, 8, 8))
    throw InputError("grid", "[" + std::to_string(nx) + ", " + std::to_string(ny) + "]",
                     "must be [nx, ny], two integers in [8, 16384], at most 2^28 pixels");
  if (!(hurst > 0.0 && hurst <= 1.0))
    throw InputError("hurst", format_value(hurst), "the Hurst exponent must lie in (0, 1]");
  if (!(rms_slope > 0.0 && rms_slope <= 10.0))
    throw InputError("rms_slope", format_value(rms_slope),
                     "must lie in (0, 10] (the rms gradient of the topography)");
  const double side = std::max(lx, ly);
  const double nyquist = std::min(0.5 * nx * side / lx, 0.5 * ny * side / ly);
  const double high = k_high > 0.0 ? k_high : 0.25 * std::min(nx, ny);
  if (!(k_low >= 1.0 && std::isfinite(k_low)))
    throw InputError("k_low", format_value(k_low),
                     "must be >= 1 (waves per cell side: 1 is the longest the cell holds)");
  if (!(roll_off >= k_low && std::isfinite(roll_off)))
    throw InputError("roll_off", format_value(roll_off), "must lie in [k_low, k_high]");
  if (!(high >= roll_off && high <= nyquist))
    throw InputError("k_high", format_value(high),
                     "must lie in [roll_off, " + format_value(nyquist) +
                         "] (the grid's Nyquist wavenumber in waves per cell side)");
}

HeightMap generate_surface(const SelfAffineSurface& spec) {
  spec.validate();
  const int nx = spec.nx, ny = spec.ny, nyh = ny / 2 + 1;
  const double length = std::max(spec.lx, spec.ly);
  const double high = spec.k_high > 0.0 ? spec.k_high : 0.25 * std::min(nx, ny);
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(nx) * nyh);
  Normals normal(spec.seed);
  double slope_sq = 0.0;  // mean |grad z|^2 of the spectrum as drawn
  for (int i = 0; i < nx; ++i) {
    const int kx = i <= nx / 2 ? i : i - nx;
    for (int j = 0; j < nyh; ++j) {
      // drawn for every mode, in this order, so that the sequence does not depend on the band
      const double re = normal.next(), im = normal.next();
      const double qx = 2.0 * kPi * kx / spec.lx, qy = 2.0 * kPi * j / spec.ly;
      const double k = std::hypot(qx, qy) * length / (2.0 * kPi);  // waves per cell side
      if (k < spec.k_low || k > high) continue;
      const double amplitude = std::pow(std::max(k, spec.roll_off), -(1.0 + spec.hurst));
      const std::complex<double> h = amplitude * std::complex<double>(re, im) / std::sqrt(2.0);
      spectrum[static_cast<std::size_t>(i) * nyh + j] = h;
    }
  }
  // The columns j = 0 (and ny / 2) hold their own conjugates: make them Hermitian so that the
  // inverse transform is the real surface of this spectrum.
  for (const int j : {0, ny % 2 == 0 ? ny / 2 : -1}) {
    if (j < 0) continue;
    for (int i = 1; i < nx; ++i) {
      const int mirror = nx - i;
      if (mirror <= i) continue;
      spectrum[static_cast<std::size_t>(mirror) * nyh + j] =
          std::conj(spectrum[static_cast<std::size_t>(i) * nyh + j]);
    }
    for (const int i : {0, nx % 2 == 0 ? nx / 2 : 0})
      spectrum[static_cast<std::size_t>(i) * nyh + j].imag(0.0);
  }
  for (int i = 0; i < nx; ++i) {
    const int kx = i <= nx / 2 ? i : i - nx;
    for (int j = 0; j < nyh; ++j) {
      const double qx = 2.0 * kPi * kx / spec.lx, qy = 2.0 * kPi * j / spec.ly;
      const double weight = (j == 0 || (ny % 2 == 0 && j == ny / 2)) ? 1.0 : 2.0;
      slope_sq +=
          weight * std::norm(spectrum[static_cast<std::size_t>(i) * nyh + j]) * (qx * qx + qy * qy);
    }
  }
  if (!(slope_sq > 0.0))
    throw InputError("k_high", format_value(high), "the band holds no wave of the grid");
  const double scale = spec.rms_slope / std::sqrt(slope_sq);
  for (auto& c : spectrum) c *= scale;

  HeightMap map;
  map.grid = {spec.lx, spec.ly, nx, ny};
  map.height.resize(map.grid.size());
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    prepare_fftw_planner();
    fftw_plan_with_nthreads(1);
    fftw_plan plan = fftw_plan_dft_c2r_2d(nx, ny, reinterpret_cast<fftw_complex*>(spectrum.data()),
                                          map.height.data(), FFTW_ESTIMATE);
    if (plan == nullptr) throw std::runtime_error("FFTW could not make a plan");
    fftw_execute(plan);
    fftw_destroy_plan(plan);
  }
  const double top = *std::max_element(map.height.begin(), map.height.end());
  for (double& h : map.height) h = top - h;
  return map;
}

}  // namespace pericontact
