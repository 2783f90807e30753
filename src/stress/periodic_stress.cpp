/// Stresses under a periodic surface pressure, mode by mode.
///
/// A pressure wave p = P cos(k x') on the surface z = 0 of the half-space z > 0 (x' along the
/// wave vector q, k = |q|) has the plane-strain field
///   sigma_zz   = -P (1 + k z) e^{-k z} cos(k x'),   sigma_x'x' = -P (1 - k z) e^{-k z} cos(k x'),
///   sigma_x'z  = -P k z e^{-k z} sin(k x'),        sigma_y'y' = -2 nu P e^{-k z} cos(k x'),
/// (equilibrium and the boundary conditions check directly; sigma_y'y' = nu (sigma_x'x' +
/// sigma_zz) because the wave does not vary along y'). For a complex mode P e^{i q.x} the shear is
/// i P k z e^{-k z} e^{i q.x}; rotating from (x', y') to (x, y) with the direction cosines c, s of
/// q gives the six components. The q = 0 mode is sigma_zz = -p-bar with the chosen mean in-plane
/// stress.
///
/// A tangential traction wave T cos(k x') along a direction (fx, fy) of the surface splits into
/// Q = T (f . q/k) along the wave and S = T (f x q/k) across it. Along (plane strain, Airy
/// function Q z e^{-kz} sin(k x') / k):
///   sigma_x'z = -Q (1 - k z) e^{-k z} cos(k x'),  sigma_zz = -Q k z e^{-k z} sin(k x'),
///   sigma_x'x' = -Q (2 - k z) e^{-k z} sin(k x'),  sigma_y'y' = -2 nu Q e^{-k z} sin(k x');
/// across (anti-plane shear, u_y' = S e^{-k z} cos(k x') / (G k)):
///   sigma_y'z = -S e^{-k z} cos(k x'),  sigma_x'y' = -S e^{-k z} sin(k x').
/// At z = 0 the traction on the half-space (-sigma_iz) is T f, and sigma_zz = 0. Friction in
/// full sliding is the traction mu p(x, y) along the sliding direction: its modes are mu P(q);
/// its mean, mu p-bar, a uniform shear.
#include "pericontact/stress/periodic_stress.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "../numerics/fftw_planner.hpp"
#include "pericontact/error.hpp"
#include "pericontact/resources.hpp"
#include "pericontact/stress/localization_stress.hpp"

namespace pericontact {
namespace {

constexpr double kPi = std::numbers::pi;
/// exp(-k z) below exp(-kCutoff) is dropped (1e-22 of the mode's surface amplitude).
constexpr double kCutoff = 50.0;

/// The six components of a mode of unit pressure amplitude at k z, in the grid's axes, as
/// complex factors of the mode's coefficient: the pressure's (when `normal`) and that of the
/// friction traction mu p along (fx, fy) (when mu > 0).
struct ModeStress {
  std::complex<double> sxx, syy, szz, sxy, sxz, syz;
};

ModeStress mode_stress(double kz, double e, double c, double s, double nu, bool normal, double mu,
                       double fx, double fy, const LayeredWave* layered = nullptr, double z = 0.0) {
  using C = std::complex<double>;
  const C i(0.0, 1.0);
  ModeStress m{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (normal) {
    // the wave's plane-strain stresses (a coated body's from its layered solution), rotated
    const WaveStress w = layered
                             ? layered->stress(z)
                             : WaveStress{-(1.0 - kz) * e, -2.0 * nu * e, -(1.0 + kz) * e, kz * e};
    m.sxx = w.along * c * c + w.across * s * s;
    m.syy = w.along * s * s + w.across * c * c;
    m.szz = w.zz;
    m.sxy = (w.along - w.across) * c * s;
    m.sxz = i * (w.shear * c);
    m.syz = i * (w.shear * s);
  }
  if (mu > 0.0) {
    // The traction mu P along (fx, fy): Q along the wave (plane strain in x'z), S across it
    // (anti-plane shear), each solved in the wave's axes and rotated.
    const double q = mu * (fx * c + fy * s), t = mu * (-fx * s + fy * c);
    const C p11 = i * (q * (2.0 - kz) * e), p22 = i * (2.0 * nu * q * e), p12 = i * (t * e);
    const C p1z = -q * (1.0 - kz) * e, p2z = -t * e, pzz = i * (q * kz * e);
    m.sxx += c * c * p11 + s * s * p22 - 2.0 * c * s * p12;
    m.syy += s * s * p11 + c * c * p22 + 2.0 * c * s * p12;
    m.sxy += c * s * (p11 - p22) + (c * c - s * s) * p12;
    m.sxz += c * p1z - s * p2z;
    m.syz += s * p1z + c * p2z;
    m.szz += pzz;
  }
  return m;
}

}  // namespace

PeriodicStress::PeriodicStress(const PeriodicGrid& grid, const std::vector<double>& pressure,
                               double poisson, MeanStress convention, const Friction& friction,
                               bool normal, std::shared_ptr<const LayeredHalfSpace> coated)
    : grid_(grid),
      poisson_(poisson),
      friction_(friction),
      normal_(normal),
      convention_(convention),
      coated_(std::move(coated)) {
  friction.validate();
  if (coated_ && friction.active())
    throw std::invalid_argument("PeriodicStress: friction on a coated body is not solved");
  if (pressure.size() != grid.size()) {
    throw std::invalid_argument("PeriodicStress: pressure field size does not match the grid");
  }
  if (!(poisson > -1.0 && poisson <= 0.5)) {
    throw InputError("material.halfspace_nu", format_value(poisson), "must lie in (-1, 0.5]");
  }
  const int nx = grid.nx, ny = grid.ny, nyh = ny / 2 + 1;
  const std::size_t n = grid.size();
  std::vector<double> input(pressure);
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(nx) * nyh);
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    prepare_fftw_planner();
    fftw_plan_with_nthreads(1);
    fftw_plan plan =
        fftw_plan_dft_r2c_2d(nx, ny, input.data(), reinterpret_cast<fftw_complex*>(spectrum.data()),
                             FFTW_ESTIMATE | FFTW_UNALIGNED);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
  }
  nominal_ = spectrum[0].real() / static_cast<double>(n);
  mean_in_plane_ = normal ? mean_in_plane_stress(convention, nominal_, poisson) : 0.0;
  for (int i = 0; i < nx; ++i) {
    const int fi = i <= nx / 2 ? i : i - nx;
    for (int j = 0; j < nyh; ++j) {
      if (i == 0 && j == 0) continue;
      const double qx = 2.0 * kPi * fi / grid.lx, qy = 2.0 * kPi * j / grid.ly;
      const double k = std::hypot(qx, qy);
      // the conjugate mode -q is implied for 0 < j < ny/2 (a real field's half spectrum)
      const double weight = (j == 0 || (ny % 2 == 0 && j == ny / 2)) ? 1.0 : 2.0;
      const std::size_t at = static_cast<std::size_t>(i) * nyh + j;
      const std::complex<double> a = spectrum[at] / static_cast<double>(n);
      if (std::abs(a) == 0.0) continue;
      // A Nyquist row or column stands for the waves +q and -q alike: half each, so that the
      // field keeps the symmetries of the pressure between the samples too.
      const bool split_x = nx % 2 == 0 && i == nx / 2;
      const bool split_y = ny % 2 == 0 && j == ny / 2 && j > 0;
      const double share = (split_x ? 0.5 : 1.0) * (split_y ? 0.5 : 1.0);
      for (const double sx : {1.0, -1.0}) {
        if (sx < 0 && !split_x) continue;
        for (const double sy : {1.0, -1.0}) {
          if (sy < 0 && !split_y) continue;
          modes_.push_back({k, sx * qx, sy * qy, at, share * a, weight});
        }
      }
    }
  }
  // Sorted by |q|: deep below, the loop over a profile stops at the first negligible mode.
  std::sort(modes_.begin(), modes_.end(), [](const Mode& a, const Mode& b) { return a.k < b.k; });
  if (coated_) {
    // each wave number's layered solution once (the modes of one |q| share it)
    wave_of_.resize(modes_.size());
    std::size_t distinct = 0;
    for (std::size_t k = 0; k < modes_.size(); ++k) {
      if (k == 0 || modes_[k].k != modes_[k - 1].k) ++distinct;
      wave_of_[k] = distinct - 1;
    }
    waves_.resize(distinct);
    std::vector<double> numbers(distinct);
    for (std::size_t k = 0; k < modes_.size(); ++k) numbers[wave_of_[k]] = modes_[k].k;
#pragma omp parallel for schedule(static) num_threads(default_threads())
    for (long w = 0; w < static_cast<long>(distinct); ++w) waves_[w] = coated_->wave(numbers[w]);
  }
}

double PeriodicStress::mean_in_plane(double z) const {
  if (!coated_ || !normal_) return mean_in_plane_;
  return mean_in_plane_stress(convention_, nominal_, coated_->poisson_at(z));
}

std::vector<StressTensor> PeriodicStress::profile(double x, double y,
                                                  const std::vector<double>& depths) const {
  std::vector<StressTensor> out(depths.size());
  for (std::size_t d = 0; d < depths.size(); ++d) {
    if (!(depths[d] >= 0.0)) {
      throw InputError("z", format_value(depths[d]), "depths must be >= 0");
    }
    out[d].sxx = out[d].syy = mean_in_plane(depths[d]);
    out[d].szz = normal_ ? -nominal_ : 0.0;
    // the mean friction traction: a uniform shear
    out[d].sxz = -friction_.coefficient * nominal_ * friction_.cx();
    out[d].syz = -friction_.coefficient * nominal_ * friction_.cy();
  }
  const double mu = friction_.coefficient, fx = friction_.cx(), fy = friction_.cy();
  const double nu = poisson_;
  // Ascending, equally spaced depths (the usual profile): exp(-k z) by a running product.
  bool uniform = depths.size() > 2;
  for (std::size_t d = 1; uniform && d < depths.size(); ++d) {
    const double step = depths[1] - depths[0];
    uniform = step > 0.0 && std::abs(depths[d] - depths[d - 1] - step) <= 1e-9 * step;
  }
  const bool ascending = std::is_sorted(depths.begin(), depths.end());
  // The grid's first sample is at (dx/2, dy/2): phases are taken from there.
  const double x0 = x - 0.5 * grid_.dx(), y0 = y - 0.5 * grid_.dy();
  for (std::size_t index = 0; index < modes_.size(); ++index) {
    const Mode& m = modes_[index];
    const LayeredWave* wave = coated_ ? &waves_[wave_of_[index]] : nullptr;
    const std::complex<double> a =
        m.weight * m.coefficient * std::polar(1.0, m.qx * x0 + m.qy * y0);
    const double c = m.qx / m.k, s = m.qy / m.k;
    const double ratio = uniform ? std::exp(-m.k * (depths[1] - depths[0])) : 0.0;
    double e = uniform ? std::exp(-m.k * depths[0]) : 0.0;
    for (std::size_t d = 0; d < depths.size(); ++d, e *= ratio) {
      const double kz = m.k * depths[d];
      if (kz > kCutoff) {
        if (ascending) break;
        continue;
      }
      const ModeStress f = mode_stress(kz, uniform ? e : std::exp(-kz), c, s, nu, normal_, mu, fx,
                                       fy, wave, depths[d]);
      StressTensor& t = out[d];
      t.sxx += (a * f.sxx).real();
      t.syy += (a * f.syy).real();
      t.szz += (a * f.szz).real();
      t.sxy += (a * f.sxy).real();
      t.sxz += (a * f.sxz).real();
      t.syz += (a * f.syz).real();
    }
  }
  return out;
}

std::array<std::vector<double>, 6> PeriodicStress::plane(double z) const {
  if (!(z >= 0.0)) throw InputError("z", format_value(z), "depths must be >= 0");
  const int nx = grid_.nx, ny = grid_.ny, nyh = ny / 2 + 1;
  std::array<std::vector<std::complex<double>>, 6> spectra;
  for (auto& s : spectra) s.assign(static_cast<std::size_t>(nx) * nyh, 0.0);
  const double mu = friction_.coefficient, fx = friction_.cx(), fy = friction_.cy();
  const double mean = mean_in_plane(z);
  const double values[6] = {
      mean, mean, normal_ ? -nominal_ : 0.0, 0.0, -mu * nominal_ * fx, -mu * nominal_ * fy};
  for (int c = 0; c < 6; ++c) spectra[c][0] = values[c];
  for (std::size_t index = 0; index < modes_.size(); ++index) {
    const Mode& m = modes_[index];
    const double kz = m.k * z;
    if (kz > kCutoff) break;  // sorted by |q|
    const double c = m.qx / m.k, s = m.qy / m.k;
    const ModeStress f = mode_stress(kz, std::exp(-kz), c, s, poisson_, normal_, mu, fx, fy,
                                     coated_ ? &waves_[wave_of_[index]] : nullptr, z);
    const std::complex<double> a = m.coefficient;
    const std::size_t at = m.at;
    spectra[0][at] += a * f.sxx;
    spectra[1][at] += a * f.syy;
    spectra[2][at] += a * f.szz;
    spectra[3][at] += a * f.sxy;
    spectra[4][at] += a * f.sxz;
    spectra[5][at] += a * f.syz;
  }
  std::array<std::vector<double>, 6> out;
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  prepare_fftw_planner();
  fftw_plan_with_nthreads(1);
  for (int c = 0; c < 6; ++c) {
    out[c].resize(grid_.size());
    fftw_plan plan =
        fftw_plan_dft_c2r_2d(nx, ny, reinterpret_cast<fftw_complex*>(spectra[c].data()),
                             out[c].data(), FFTW_ESTIMATE | FFTW_UNALIGNED);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
  }
  return out;
}

}  // namespace pericontact
