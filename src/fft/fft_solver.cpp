/// The periodic FFT solver: Polonsky & Keer's constrained conjugate gradients with one
/// convolution per iteration.
///
/// State kept between iterations (all on the grid): p (pressure), v = w + h (displacement plus
/// height; the gap is v - delta) and t (search direction). An iteration is one convolution
/// r = K t with the element-wise work folded into its passes over the data:
///   stage 1, row by row: t = (v - vbar) + beta t on the contact set I (p > 0), t = 0 off it,
///            then the row's real-to-complex transform while the row is in cache;
///   stage 2, blocks of columns: the transform along x, the multiplier (and t.Kt by
///            Parseval), the inverse transform along x;
///   stage 3, row by row: the row's complex-to-real transform gives r for that row, and
///            p -= tau t, v -= tau r with the sums the next stage 1 needs.
/// r never goes to memory. v is updated through r, so it stays K p + h exactly as long as p
/// changes only along t. When a step makes pressures negative (set to 0) or finds overlap
/// outside I (pressure added), p changes off t: a few such points are applied to v by direct
/// summation with the influence column; many (while the contact set is still moving) by
/// recomputing v from p, rescaled to the load (one more convolution).
#include "pericontact/fft/fft_solver.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <thread>

#include "../numerics/fftw_planner.hpp"
#include "pericontact/error.hpp"
#include "pericontact/numerics/roots.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::size_t kThreadedPixels = std::size_t{1} << 16;
constexpr std::size_t kMeasuredPixels = std::size_t{1} << 18;
/// Up to this many changed points are applied by direct summation: each costs a pass over the
/// grid with the influence column, a refresh costs a convolution (about ten passes) and a pass.
/// (measured on the seed case at 1024 x 1764: 8 points per correction at most is the fastest)
constexpr std::size_t kDirectPoints = 8;
/// A solve stagnates when its best residual has not halved over the last kStagnationWindow
/// iterations, or over the last half of all its iterations if that is more: rounding then
/// decides (the seed case at 1024 x 1764 with tolerance 1e-12 levels at 1.5e-12 from iteration
/// 20 on, and ran all 20000 iterations before). Healthy solves gain a factor of ten in 5 to 30
/// iterations.
constexpr int kStagnationWindow = 100;
/// The load-controlled bounded iteration's budgets before the next way is tried: from the start
/// (where it works it takes about the elastic solve's iterations, where it fails it stops within
/// a few), and from the elastic pressure cut at the hardness (at least this, or four times the
/// elastic solve's iterations).
constexpr int kBoundedDirectIterations = 500;
constexpr int kBoundedRestartIterations = 200;
/// The conjugate directions restart when more than this fraction of the contact set joined in
/// one step. (Restarting at every join, as Polonsky & Keer do, measured on a 1024 x 1024 rough
/// surface at 10 % contact: 71 iterations; at 1 %: 35; never: 54. The seed case: 8, 9, 9.)
constexpr double kRestartFraction = 0.01;

template <class T>
struct FftwBuffer {
  T* data = nullptr;
  explicit FftwBuffer(std::size_t n) {
    data = static_cast<T*>(fftw_malloc(sizeof(T) * std::max<std::size_t>(n, 1)));
    if (data == nullptr) throw std::bad_alloc();
  }
  ~FftwBuffer() { fftw_free(data); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  T& operator[](std::size_t i) { return data[i]; }
  const T& operator[](std::size_t i) const { return data[i]; }
};

/// Puts a value back as it was when the scope ends (an option changed for one solve).
template <class T>
class Restore {
 public:
  explicit Restore(T& value) : value_(value), saved_(value) {}
  ~Restore() { value_ = saved_; }
  Restore(const Restore&) = delete;
  Restore& operator=(const Restore&) = delete;

 private:
  T& value_;
  T saved_;
};

/// sin(x)/x.
double sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

/// Multiplier of the pixel kernel times E*: the aliasing sum over k = q + Q, |m|, |n| <= M, of
/// 2/|k| times the pixel's transform sinc(kx dx/2) sinc(ky dy/2). The terms alternate in sign,
/// so weighting the outermost images by 1/2 leaves an O(M^-4) truncation error, which Richardson
/// extrapolation from M = 8 and M = 16 removes (measured: below 1e-7 of the value at the Nyquist
/// corner, against M = 200).
double pixel_multiplier(double qx, double qy, double dx, double dy) {
  if (qx == 0.0 && qy == 0.0) return 0.0;
  constexpr int kImages = 16;
  constexpr int kHalf = kImages / 2;
  double kx[2 * kImages + 1], ky[2 * kImages + 1], sx[2 * kImages + 1], sy[2 * kImages + 1];
  for (int m = -kImages; m <= kImages; ++m) {
    kx[m + kImages] = qx + 2.0 * kPi * m / dx;
    ky[m + kImages] = qy + 2.0 * kPi * m / dy;
    sx[m + kImages] = sinc(0.5 * kx[m + kImages] * dx);
    sy[m + kImages] = sinc(0.5 * ky[m + kImages] * dy);
  }
  const auto weight = [](int m, int limit) {
    const int a = std::abs(m);
    return a < limit ? 1.0 : (a == limit ? 0.5 : 0.0);
  };
  double fine = 0.0, coarse = 0.0;
  for (int m = -kImages; m <= kImages; ++m) {
    const double kx2 = kx[m + kImages] * kx[m + kImages];
    const double fx = weight(m, kImages) * sx[m + kImages];
    const double cx = weight(m, kHalf) * sx[m + kImages];
    for (int n = -kImages; n <= kImages; ++n) {
      const double k2 = kx2 + ky[n + kImages] * ky[n + kImages];
      if (k2 == 0.0) continue;
      const double term = 2.0 * sy[n + kImages] / std::sqrt(k2);
      fine += fx * weight(n, kImages) * term;
      coarse += cx * weight(n, kHalf) * term;
    }
  }
  return fine + (fine - coarse) / 15.0;
}

}  // namespace

void FftOptions::validate() const {
  if (!(tolerance >= 1e-12 && tolerance < 1.0))
    throw InputError("tolerance", format_value(tolerance),
                     "must lie in [1e-12, 1) (relative residual of the FFT solver; below 1e-12 "
                     "it is rounding, not convergence, that decides)");
  if (max_iterations < 1 || max_iterations > 1000000)
    throw InputError("max_iterations", std::to_string(max_iterations),
                     "must be an integer in [1, 1000000]");
  if (!(hardness > 0.0))
    throw InputError("hardness", format_value(hardness), "must be > 0 (the surface's hardness)");
  if (threads < 0 || threads > 1024)
    throw InputError("threads", std::to_string(threads),
                     "must be an integer in [0, 1024] (0 = all cores)");
}

std::string to_string(FftKernel kernel) {
  return kernel == FftKernel::spectral ? "spectral" : "pixel";
}

struct PeriodicContactSolver::Impl {
  int nx, ny, nyh;
  std::size_t n, nh;
  /// pressure, displacement plus height, search direction: handed to the solution at the end of
  /// a solve (no copies), made again by the next
  std::vector<double> p, v, t;
  /// K e_0: displacement of unit pressure on pixel (0, 0), made at the first direct correction
  std::vector<double> column;
  FftwBuffer<fftw_complex> spectrum;
  /// multiplier / (E* N) for |i| <= nx / 2 (it depends on |qx|): row i of the half spectrum
  /// takes row min(i, nx - i)
  FftwBuffer<double> kernel;
  /// The preconditioner's multiplier 1 / (kernel N^2), laid out as the kernel: the inverse of
  /// the elastic response on the whole cell (E* |q| / 2 for the spectral kernel), and at q = 0
  /// the stiffness of the cell's longest wave
  std::vector<double> inverse;
  std::vector<double> z;         ///< the preconditioned residual on the contact set (empty: none)
  std::vector<double> weight_j;  ///< Parseval weights of the half-spectrum columns
  // Every transform is split into passes: rows along y, blocks of columns along x (planned
  // for one thread; the threads run rows and column blocks side by side). The iteration fuses
  // its element-wise work into them; convolve() runs them plain.
  struct RowBuffer {
    FftwBuffer<double> real;
    FftwBuffer<fftw_complex> half;
    std::vector<std::pair<std::size_t, double>> changes;
    RowBuffer(int ny, int nyh) : real(ny), half(nyh) {}
  };
  std::vector<std::unique_ptr<RowBuffer>> buffers;  ///< one per thread
  fftw_plan row_forward = nullptr, row_backward = nullptr;
  int block = 8;  ///< columns per block of the x transforms
  fftw_plan column_forward = nullptr, column_backward = nullptr;
  fftw_plan tail_forward = nullptr, tail_backward = nullptr;  ///< the last, narrower block
  int threads = 1;

  Impl(int nx_, int ny_)
      : nx(nx_),
        ny(ny_),
        nyh(ny_ / 2 + 1),
        n(static_cast<std::size_t>(nx_) * ny_),
        nh(static_cast<std::size_t>(nx_) * (ny_ / 2 + 1)),
        spectrum(nh),
        kernel(static_cast<std::size_t>(nx_ / 2 + 1) * (ny_ / 2 + 1)) {}
  ~Impl() {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    for (fftw_plan plan : {row_forward, row_backward, column_forward, column_backward, tail_forward,
                           tail_backward}) {
      if (plan) fftw_destroy_plan(plan);
    }
  }

  /// Multiplies columns [j0, j1) of spectrum row i by scale times the kernel; returns that
  /// part of Parseval's sum for in.K in (the kernel holds 1/N).
  double multiply(int i, int j0, int j1, double scale, const double* table) {
    const std::size_t row = static_cast<std::size_t>(i) * nyh;
    const double* multiplier = table + static_cast<std::size_t>(std::min(i, nx - i)) * nyh;
    double energy = 0.0;
    for (int j = j0; j < j1; ++j) {
      fftw_complex& c = spectrum.data[row + j];
      const double k = scale * multiplier[j];
      energy += weight_j[j] * k * (c[0] * c[0] + c[1] * c[1]);
      c[0] *= k;
      c[1] *= k;
    }
    return energy;
  }

  /// Transforms columns [j0, j0 + width) along x, multiplies them by scale times the kernel (or
  /// the preconditioner's multiplier, `table`) and transforms them back; returns their part of
  /// Parseval's sum.
  double column_block(int j0, int width, double scale, const double* table = nullptr) {
    fftw_complex* at = spectrum.data + j0;
    fftw_execute_dft(width == block ? column_forward : tail_forward, at, at);
    double energy = 0.0;
    const double* multipliers = table != nullptr ? table : kernel.data;
    for (int i = 0; i < nx; ++i) energy += multiply(i, j0, j0 + width, scale, multipliers);
    fftw_execute_dft(width == block ? column_backward : tail_backward, at, at);
    return energy;
  }

  /// out = scale K in (one convolution; `in` is kept, `out` may be `in`); returns scale in.K in
  /// (Parseval).
  double convolve(const double* in, double* out, double scale = 1.0) {
    double energy = 0.0;
    const int blocks = (nyh + block - 1) / block;
#pragma omp parallel num_threads(threads)
    {
      RowBuffer& b = *buffers[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
      for (int i = 0; i < nx; ++i) {
        std::memcpy(b.real.data, in + static_cast<std::size_t>(i) * ny, sizeof(double) * ny);
        fftw_execute_dft_r2c(row_forward, b.real.data, b.half.data);
        std::memcpy(spectrum.data + static_cast<std::size_t>(i) * nyh, b.half.data,
                    sizeof(fftw_complex) * nyh);
      }
#pragma omp for schedule(static) reduction(+ : energy)
      for (int k = 0; k < blocks; ++k)
        energy += column_block(k * block, std::min(block, nyh - k * block), scale);
#pragma omp for schedule(static)
      for (int i = 0; i < nx; ++i) {
        std::memcpy(b.half.data, spectrum.data + static_cast<std::size_t>(i) * nyh,
                    sizeof(fftw_complex) * nyh);
        fftw_execute_dft_c2r(row_backward, b.half.data, b.real.data);
        std::memcpy(out + static_cast<std::size_t>(i) * ny, b.real.data, sizeof(double) * ny);
      }
    }
    return energy;
  }

  /// The influence column K e_0 (one convolution, the first time it is needed).
  const double* influence_column() {
    if (column.empty()) {
      column.assign(n, 0.0);
      column[0] = 1.0;
      convolve(column.data(), column.data());
    }
    return column.data();
  }

  /// v += sum_k delta_k K e_{i_k}: the displacement of a few changed pressures, by direct
  /// summation with the periodic influence column (K is translation invariant on the torus).
  void add_point_responses(double* out, const std::vector<std::pair<std::size_t, double>>& points) {
    const double* influence = influence_column();
    const std::ptrdiff_t rows = nx;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < rows; ++i) {
      double* row = out + static_cast<std::size_t>(i) * ny;
      for (const auto& [index, delta] : points) {
        const int pi = static_cast<int>(index / ny), pj = static_cast<int>(index % ny);
        const int di = static_cast<int>((i - pi + nx) % nx);
        const double* g = influence + static_cast<std::size_t>(di) * ny;
        // row[j] += delta * g[(j - pj) mod ny], in two contiguous runs
        const int split = pj;
        for (int j = split; j < ny; ++j) row[j] += delta * g[j - split];
        for (int j = 0; j < split; ++j) row[j] += delta * g[j - split + ny];
      }
    }
  }
};

PeriodicContactSolver::PeriodicContactSolver(HeightMap surface, double contact_modulus,
                                             FftOptions options)
    : PeriodicContactSolver(std::make_shared<const HeightMap>(std::move(surface)), contact_modulus,
                            options) {}

PeriodicContactSolver::PeriodicContactSolver(std::shared_ptr<const HeightMap> surface,
                                             double contact_modulus, FftOptions options)
    : surface_(std::move(surface)), modulus_(contact_modulus), options_(options) {
  if (!surface_) throw std::invalid_argument("PeriodicContactSolver: no surface");
  const PeriodicGrid& g = surface_->grid;
  if (g.nx < 2 || g.ny < 1) {
    throw InputError("solver.grid", format_value(g.nx) + " x " + format_value(g.ny),
                     "at least 2 x 1 pixels");
  }
  if (surface_->height.size() != g.size()) {
    throw std::invalid_argument("PeriodicContactSolver: height map size does not match its grid");
  }
  if (!(contact_modulus > 0.0) || !std::isfinite(contact_modulus)) {
    throw InputError("material.contact_modulus", format_value(contact_modulus), "> 0");
  }
  const auto setup_start = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(g.nx, g.ny);
  Impl& m = *impl_;
  // Threads pay off from about 256 x 256 pixels; below, one thread is faster.
  m.threads = options_.threads > 0 ? options_.threads
                                   : (g.size() < kThreadedPixels ? 1 : default_threads());
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    prepare_fftw_planner();
    // Only one-dimensional transforms are planned: measuring them costs milliseconds to a few
    // tenths of a second on the largest grids (and nothing with wisdom), small grids use
    // estimated plans.
    fftw_set_timelimit(0.2);
    const unsigned flags = g.size() < kMeasuredPixels ? FFTW_ESTIMATE : FFTW_MEASURE;
    for (int k = 0; k < m.threads; ++k)
      m.buffers.push_back(std::make_unique<Impl::RowBuffer>(g.ny, m.nyh));
    fftw_plan_with_nthreads(1);
    Impl::RowBuffer& b = *m.buffers.front();
    m.row_forward = fftw_plan_dft_r2c_1d(g.ny, b.real.data, b.half.data, flags);
    m.row_backward = fftw_plan_dft_c2r_1d(g.ny, b.half.data, b.real.data, flags);
    // Blocks of columns small enough to stay in the second-level cache.
    // (measured: 8 columns up to 1024 rows, 16 at 2048, 4 beyond, keep the split transforms as
    // fast as FFTW's own 2-D plans)
    m.block = std::max(1, std::min(m.nyh, g.nx >= 4096 ? 4 : (g.nx >= 2048 ? 16 : 8)));
    const auto columns = [&](int count, fftw_complex* at, int sign) {
      const int length = g.nx;
      return fftw_plan_many_dft(1, &length, count, at, nullptr, m.nyh, 1, at, nullptr, m.nyh, 1,
                                sign, flags);
    };
    m.column_forward = columns(m.block, m.spectrum.data, FFTW_FORWARD);
    m.column_backward = columns(m.block, m.spectrum.data, FFTW_BACKWARD);
    const int tail = m.nyh % m.block;
    if (tail > 0) {
      fftw_complex* at = m.spectrum.data + (m.nyh - tail);
      m.tail_forward = columns(tail, at, FFTW_FORWARD);
      m.tail_backward = columns(tail, at, FFTW_BACKWARD);
    }
    if (!m.row_forward || !m.row_backward || !m.column_forward || !m.column_backward ||
        (tail > 0 && (!m.tail_forward || !m.tail_backward))) {
      throw std::runtime_error("FFTW could not make a plan");
    }
    if (flags == FFTW_MEASURE) save_fftw_wisdom();
  }
  m.weight_j.assign(m.nyh, 2.0);
  m.weight_j[0] = 1.0;
  if (g.ny % 2 == 0) m.weight_j[m.nyh - 1] = 1.0;
  const double scale = 1.0 / (modulus_ * static_cast<double>(m.n));
  // The multiplier depends on |qx| and |qy| only: it is kept for i <= nx / 2.
  const int half_x = g.nx / 2;
  double* quarter = m.kernel.data;
  // A coated half-space: the response relative to the bare one, tabulated over this grid's
  // wave numbers.
  std::optional<SurfaceResponse> response;
  if (options_.coating) {
    if (options_.kernel != FftKernel::spectral)
      throw InputError("solver.kernel", "\"" + to_string(options_.kernel) + "\"",
                       "a coated half-space is solved with the spectral kernel (\"spectral\")");
    const double q_min = 2.0 * kPi / std::max(g.lx, g.ly);
    const double q_max = kPi * std::hypot(1.0 / g.dx(), 1.0 / g.dy()) * 1.0001;
    response.emplace(*options_.coating, options_.indenter_compliance, q_min, q_max);
    if (std::abs(response->contact_modulus() - modulus_) > 1e-12 * modulus_)
      throw std::invalid_argument("PeriodicContactSolver: the contact modulus " +
                                  format_value(modulus_) +
                                  " is not that of the indenters and the coating's substrate, " +
                                  format_value(response->contact_modulus()));
  }
#pragma omp parallel for num_threads(m.threads) schedule(dynamic, 4)
  for (int i = 0; i <= half_x; ++i) {
    for (int j = 0; j < m.nyh; ++j) {
      const double qx = 2.0 * kPi * i / g.lx;
      const double qy = 2.0 * kPi * j / g.ly;
      double value = 0.0;
      if (i != 0 || j != 0) {
        value = options_.kernel == FftKernel::spectral ? 2.0 / std::hypot(qx, qy)
                                                       : pixel_multiplier(qx, qy, g.dx(), g.dy());
        if (response) value *= response->relative(std::hypot(qx, qy));
      }
      quarter[static_cast<std::size_t>(i) * m.nyh + j] = scale * value;
    }
  }
  if (options_.preconditioner) {
    const double n2 = static_cast<double>(m.n) * static_cast<double>(m.n);
    const std::size_t size = static_cast<std::size_t>(half_x + 1) * m.nyh;
    m.inverse.resize(size);
    for (std::size_t k = 1; k < size; ++k) m.inverse[k] = 1.0 / (quarter[k] * n2);
    m.inverse[0] = modulus_ * kPi / std::max(g.lx, g.ly) / static_cast<double>(m.n);
    m.z.assign(m.n, 0.0);
  }
  setup_seconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();
}

PeriodicContactSolver::~PeriodicContactSolver() = default;

void PeriodicContactSolver::set_surface(std::shared_ptr<const HeightMap> surface) {
  const PeriodicGrid& g = surface_->grid;
  if (!surface || surface->grid.nx != g.nx || surface->grid.ny != g.ny ||
      surface->grid.lx != g.lx || surface->grid.ly != g.ly ||
      surface->height.size() != surface_->height.size())
    throw std::invalid_argument("PeriodicContactSolver::set_surface: not the solver's grid");
  surface_ = std::move(surface);
}

double PeriodicContactSolver::kernel_multiplier(int i, int j) const {
  const int row = std::min(i, impl_->nx - i);
  return impl_->kernel[static_cast<std::size_t>(row) * impl_->nyh + j] * modulus_ *
         static_cast<double>(impl_->n);
}

std::size_t PeriodicContactSolver::memory_bytes() const {
  const Impl& m = *impl_;
  return sizeof(double) * (surface_->height.size() + 3 * m.n + m.column.size() + m.z.size() +
                           m.inverse.size() + static_cast<std::size_t>(m.nx / 2 + 1) * m.nyh) +
         sizeof(fftw_complex) * m.nh;
}

void PeriodicContactSolver::transform_pair() {
  Impl& m = *impl_;
  m.t.resize(m.n);
  m.v.resize(m.n);
  m.convolve(m.t.data(), m.v.data());
}

std::vector<double> PeriodicContactSolver::displacement(const std::vector<double>& pressure) {
  Impl& m = *impl_;
  if (pressure.size() != m.n) throw std::invalid_argument("displacement: wrong field size");
  std::vector<double> out(m.n);
  m.convolve(pressure.data(), out.data());
  return out;
}

FftSolution PeriodicContactSolver::solve_nominal_pressure(double nominal_pressure,
                                                          const std::vector<double>& start) {
  return solve_nominal_pressure(nominal_pressure, std::vector<double>(start));
}

FftSolution PeriodicContactSolver::solve_nominal_pressure(double nominal_pressure,
                                                          std::vector<double>&& start) {
  if (!(nominal_pressure > 0.0) || !std::isfinite(nominal_pressure)) {
    throw InputError("load.nominal_pressure", format_value(nominal_pressure), "> 0");
  }
  if (std::isfinite(options_.hardness))
    return solve_bounded_load(nominal_pressure, std::move(start));
  return solve(true, nominal_pressure, std::move(start));
}

FftSolution PeriodicContactSolver::solve_bounded_load(double target, std::vector<double>&& start) {
  // First the load-controlled bounded iteration itself, from the start given (or the uniform
  // pressure): where it converges it takes about the elastic solve's iterations. It can lose its
  // way: where every point in contact turns plastic with the load short (the set must grow, and
  // under load control no free point is left to set the level), or where the plastic points alone
  // come to carry more than the load (no scaling of the free points mends that). It then stops
  // within an iteration or two, and the elastic solve at the load follows (plasticity only lowers
  // the pressure at a given approach, so the elastic approach is a lower end), the bounded
  // iteration again from the elastic pressure cut at H, and last the sure way: approaches found
  // by Brent's method on the nominal pressure, each a bounded solve at a prescribed approach
  // (where the bound acts point by point).
  const double H = options_.hardness;
  if (!(target < H))
    throw InputError("material.hardness", format_value(H),
                     "must exceed the nominal pressure " + format_value(target) +
                         " (the pressure never exceeds the hardness, and its mean is the nominal "
                         "pressure)");
  const auto begun = std::chrono::steady_clock::now();
  FftReport total;
  const auto add = [&](const FftReport& r) {
    total.iterations += r.iterations;
    total.convolutions += r.convolutions;
    total.preconditioner_convolutions += r.preconditioner_convolutions;
    total.direct_corrections += r.direct_corrections;
    total.refreshes += r.refreshes;
    total.iteration_seconds += r.iteration_seconds;
  };
  // The solution with the reports of every solve taken on the way.
  const auto finish = [&](FftSolution out, bool met) {
    total.residual = out.report.residual;
    total.best_residual = out.report.best_residual;
    total.converged = out.report.converged && met;
    total.stagnated = out.report.stagnated;
    total.tolerance = out.report.tolerance;
    total.max_iterations = options_.max_iterations;  // the limit asked for, not a stage's
    total.threads = out.report.threads;
    total.setup_seconds = setup_seconds_;
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
    out.report = total;
    return out;
  };
  const auto meets = [&](const FftSolution& s) {
    return std::abs(s.nominal_pressure - target) <= 1e-9 * target;
  };
  // The load-controlled bounded iteration within `budget` iterations.
  const auto load_controlled = [&](std::vector<double>&& from, int budget) {
    const Restore limit(options_.max_iterations);
    options_.max_iterations = std::min(options_.max_iterations, budget);
    FftSolution s = solve(true, target, std::move(from));
    add(s.report);
    return s;
  };
  {
    FftSolution direct = load_controlled(std::vector<double>(start), kBoundedDirectIterations);
    if (direct.report.converged && meets(direct)) return finish(std::move(direct), true);
  }
  FftSolution elastic;
  {
    const Restore bound(options_.hardness);
    options_.hardness = std::numeric_limits<double>::infinity();
    elastic = solve(true, target, std::move(start));
  }
  add(elastic.report);
  if (elastic.max_pressure <= H) return finish(std::move(elastic), true);  // the bound not reached
  {
    std::vector<double> cut = elastic.pressure;
    for (double& p : cut) p = std::min(p, H);
    FftSolution direct = load_controlled(
        std::move(cut), std::max(kBoundedRestartIterations, 4 * elastic.report.iterations));
    if (direct.report.converged && meets(direct)) return finish(std::move(direct), true);
  }
  const double lo_delta = elastic.approach;
  std::vector<double> warm = elastic.pressure;
  std::optional<FftSolution> best;
  const auto at = [&](double delta) {
    FftSolution s = solve(false, delta, std::vector<double>(warm));
    add(s.report);
    warm = s.pressure;
    const double f = s.nominal_pressure - target;
    if (!best || std::abs(f) < std::abs(best->nominal_pressure - target)) best = std::move(s);
    return f;
  };
  double a = lo_delta, fa = at(a);
  // the upper end: steps that double until the load is passed
  const double h_min = *std::min_element(surface_->height.begin(), surface_->height.end());
  // The first step from the load's deficit over the secant stiffness of the elastic curve from
  // first touch, target / (delta - h_min): below its tangent, so the step overshoots a little
  // and one step usually brackets the load.
  const double secant = target / std::max(lo_delta - h_min, std::numeric_limits<double>::min());
  double step = std::max(1.1 * (-fa) / secant, 1e-12 * std::max(1.0, std::abs(lo_delta)));
  double b = a, fb = fa;
  for (int k = 0; k < 60 && fb < 0.0; ++k) {
    a = b, fa = fb;
    b = a + step;
    fb = at(b);
    step *= 2.0;
  }
  bool met = fb >= 0.0 && fa <= 0.0;
  if (met && fa < 0.0 && fb > 0.0) {
    const double tolerance = 1e-13 * std::max(std::abs(b), std::abs(b - h_min));
    brent_root(at, a, b, fa, fb, tolerance, 80);
  }
  FftSolution out = std::move(*best);
  const bool close = meets(out);
  return finish(std::move(out), close);
}

FftSolution PeriodicContactSolver::solve_approach(double approach,
                                                  const std::vector<double>& start) {
  return solve_approach(approach, std::vector<double>(start));
}

FftSolution PeriodicContactSolver::solve_approach(double approach, std::vector<double>&& start) {
  if (!std::isfinite(approach)) throw InputError("load.approach", format_value(approach), "finite");
  // The displacement has zero mean, so the mean gap is mean(h) - delta: it must stay positive.
  // With a hardness the plastic points overlap (a negative gap), and any approach has its
  // solution: the pressure stays below H.
  if (std::isfinite(options_.hardness)) return solve(false, approach, std::move(start));
  double mean_height = 0.0;
  for (const double value : surface_->height) mean_height += value;
  mean_height /= static_cast<double>(surface_->height.size());
  if (!(approach < mean_height * (1.0 - 1e-12))) {
    throw InputError("load.approach", format_value(approach),
                     "must be below the mean height of the surface above its lowest point, " +
                         format_value(mean_height) +
                         ", where the contact is complete (the mean gap is that mean minus the "
                         "approach); for complete contact give a nominal_pressure");
  }
  return solve(false, approach, std::move(start));
}

FftSolution PeriodicContactSolver::solve(bool load_controlled, double target,
                                         std::vector<double>&& start_pressure) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double>& h = surface_->height;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(m.n);
  if (!start_pressure.empty() && start_pressure.size() != m.n) {
    throw std::invalid_argument("start pressure: wrong size");
  }
  // The start becomes the pressure array; the work arrays of a previous solve went with it.
  const bool given = !start_pressure.empty();
  m.p = std::move(start_pressure);
  m.p.resize(m.n);
  m.v.resize(m.n);
  m.t.resize(m.n);
  double* p = m.p.data();
  double* v = m.v.data();
  double* t = m.t.data();
  const int threads = m.threads;
  FftReport report;
  report.threads = threads;
  report.tolerance = options_.tolerance;
  report.max_iterations = options_.max_iterations;

  // Scale of the residual: the height variation over the part of the surface that can touch.
  double h_min = std::numeric_limits<double>::infinity(), h_max = -h_min;
  for (const double value : h) {
    h_min = std::min(h_min, value);
    if (surface_->reachable(value)) h_max = std::max(h_max, value);
  }
  // A surface with no height variation where it can touch (a flat punch) takes the elastic
  // displacement scale instead: p-bar L / E* (load control) or the approach (approach control).
  const double cell = std::sqrt(surface_->grid.lx * surface_->grid.ly);
  const double elastic = load_controlled ? target * cell / modulus_ : std::abs(target - h_min);
  const double h_scale = std::max({h_max - h_min, elastic, std::numeric_limits<double>::min()});

  const double total_load = load_controlled ? target * static_cast<double>(m.n) : 0.0;
  // The hardness bound: a point is free (in the conjugate-gradient set) for 0 < p < H, plastic
  // at p = H. H = infinity leaves every test as in the elastic problem.
  const double H = options_.hardness;
  const bool bounded = std::isfinite(H);
  if (bounded && load_controlled && !(target < H))
    throw InputError("material.hardness", format_value(H),
                     "must exceed the nominal pressure " + format_value(target) +
                         " (the pressure never exceeds the hardness, and its mean is the nominal "
                         "pressure)");
  // Start: uniform pressure (load control; its displacement is zero) or the overlap of the
  // undeformed surfaces, pressed with the stiffness of the cell's longest wave (approach).
  double start_sum = 0.0;
  if (load_controlled) {
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      p[i] = given ? std::min(std::max(0.0, p[i]), H) : target;
      start_sum += p[i];
    }
    if (!(start_sum > 0.0)) {  // an empty start: uniform instead
      std::fill(p, p + n, target);
      start_sum = total_load;
    }
  } else {
    // Every overlapping point starts in the set (a coarser grid may have missed a peak).
    const double stiffness = modulus_ * kPi / std::max(surface_->grid.lx, surface_->grid.ly);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double overlap = std::max(0.0, target - h[i]) * stiffness;
      p[i] = std::min(given ? std::max(overlap, p[i]) : overlap, H);
    }
  }

  // Sums over the contact set I = {p > 0} that the next pass 1 needs; `shift` is a value near
  // the mean of v on I, so that the sum of squares loses no digits near convergence.
  struct SetSums {
    double count = 0, v_sum = 0, v_shifted_sq = 0, t_sum = 0, p_sum = 0;
  };
  // The sums over I after v changed everywhere (one pass; `add_h` completes v = K p + h).
  // Rows without contact have t = 0 and a zero transform along y: stage 1 skips them.
  std::vector<int> row_contacts(static_cast<std::size_t>(m.nx), 1);
  std::vector<char> row_t_zero(static_cast<std::size_t>(m.nx), 0);
  const auto gather = [&](double shift, bool add_h) {
    double count = 0, v_sum = 0, v_sq = 0, t_sum = 0, p_sum = 0;
    const int rows = m.nx, cols = m.ny;
#pragma omp parallel for reduction(+ : count, v_sum, v_sq, t_sum, p_sum) num_threads(threads) \
    schedule(static)
    for (int i = 0; i < rows; ++i) {
      int contacts = 0;
      for (std::size_t k = static_cast<std::size_t>(i) * cols;
           k < static_cast<std::size_t>(i + 1) * cols; ++k) {
        if (add_h) v[k] += h[k];
        const double vk = v[k];
        if (p[k] > 0.0 && p[k] < H) {
          ++contacts;
          count += 1.0;
          v_sum += vk;
          v_sq += (vk - shift) * (vk - shift);
          t_sum += t[k];
          p_sum += p[k];
        } else if (p[k] == H) {
          p_sum += H;  // a plastic point carries its load, outside the set
        }
      }
      row_contacts[static_cast<std::size_t>(i)] = contacts;
    }
    return SetSums{count, v_sum, v_sq, t_sum, p_sum};
  };
  // Recomputes v = K p + h after p moved off the search direction: one convolution and one
  // pass. Under load control p is rescaled to the load: the scale enters the convolution and
  // the pass applies it to p.
  bool overloaded = false;  // bounded, load control: the plastic points carry the whole load
  const auto refresh = [&](double p_sum, double shift) {
    double c = load_controlled && p_sum > 0.0 ? total_load / p_sum : 1.0;
    if (bounded && load_controlled) {
      // Only the free points take the load's correction: the plastic ones stay at H (a free
      // point scaled past H becomes plastic).
      double free_sum = 0.0, plastic_sum = 0.0;
#pragma omp parallel for reduction(+ : free_sum, plastic_sum) num_threads(threads) schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (p[i] == H)
          plastic_sum += H;
        else
          free_sum += p[i];
      }
      if (plastic_sum >= total_load) overloaded = true;  // no scaling of free points mends it
      const double scale = free_sum > 0.0 ? (total_load - plastic_sum) / free_sum : 1.0;
      if (scale > 0.0 && scale != 1.0) {
#pragma omp parallel for num_threads(threads) schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i)
          if (p[i] != H) p[i] = std::min(p[i] * scale, H);
      }
      c = 1.0;
    }
    m.convolve(p, v, c);
    ++report.convolutions;
    if (c != 1.0) {
#pragma omp parallel for num_threads(threads) schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) p[i] *= c;
    }
    const SetSums sums = gather(shift, true);
    ++report.refreshes;
    return sums;
  };

  std::fill(t, t + n, 0.0);
  double shift = h_min;
  SetSums sums = refresh(start_sum, shift);  // (approach control: the sum is not used)
  bool restart = true;  // beta = 0: steepest descent (at the start and after points joined)
  bool used_z = false;  // the last direction came from the preconditioned residual
  bool clean = false;   // the last step changed no point of the set
  double g_old = 1.0;
  double residual = std::numeric_limits<double>::infinity();
  double vbar = load_controlled ? 0.0 : target;
  std::vector<std::pair<std::size_t, double>> changed_points;
  // The best residual so far and the iteration that reached it (stagnation).
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_at;  ///< best residual after each iteration

  while (report.iterations < options_.max_iterations) {
    if (overloaded) break;  // not converged (solve_bounded_load then searches by the approach)
    if (sums.count == 0.0 && bounded && !load_controlled) {
      // Every point in contact plastic: those whose surface lies above the level unload (a
      // start from a deeper approach), and the iteration goes on from there.
      // ... and points without pressure that overlap join (with the pressure of the overlap at
      // the cell's stiffness, as at the start): only then is it a solution.
      long released = 0;
      const double stiffness = modulus_ * kPi / std::max(surface_->grid.lx, surface_->grid.ly);
#pragma omp parallel for reduction(+ : released) num_threads(threads) schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (p[i] == H && v[i] > target) {
          p[i] = 0.0;
          ++released;
        } else if (p[i] == 0.0 && v[i] < target) {
          p[i] = std::min((target - v[i]) * stiffness, H);
          ++released;
        }
      }
      if (released > 0) {
        sums = refresh(0.0, shift);
        restart = true;
        clean = false;
        if (sums.count == 0.0 && sums.p_sum == 0.0) {
          // nothing left in contact: start again from the overlap
          for (std::ptrdiff_t i = 0; i < n; ++i)
            p[i] = std::min(std::max(0.0, target - h[i]) * stiffness, H);
          sums = refresh(0.0, shift);
        }
        continue;
      }
    }
    if (sums.count == 0.0) {
      // No free point: exact under approach control below the first touch (every gap is open,
      // p = 0), or where every point in contact is plastic (p = H) and carries the load; anything
      // else is a failure, not a solution.
      const bool open = !load_controlled && target <= h_min;
      const bool plastic =
          bounded && sums.p_sum > 0.0 &&
          (!load_controlled || std::abs(sums.p_sum - total_load) <= 1e-12 * total_load);
      residual = open || plastic ? 0.0 : std::numeric_limits<double>::infinity();
      report.converged = open || plastic;
      break;
    }
    // The level the set's v is driven to: its mean (load control) or delta (approach control).
    vbar = load_controlled ? sums.v_sum / sums.count : target;
    // sum over I of (v - vbar)^2 from the shifted sums
    const double d = vbar - shift;
    const double g_norm = std::max(
        0.0, sums.v_shifted_sq - 2.0 * d * (sums.v_sum - sums.count * shift) + sums.count * d * d);
    residual = std::sqrt(g_norm / sums.count) / h_scale;
    if (monitor_) monitor_(report.iterations, residual);
    best = std::min(best, residual);
    best_at.resize(static_cast<std::size_t>(report.iterations) + 1, best);  // one per iteration
    best_at.back() = best;
    const int window = std::max(kStagnationWindow, report.iterations / 2);
    if (report.iterations > window && residual >= options_.tolerance &&
        !(best < 0.5 * best_at[static_cast<std::size_t>(report.iterations - window)])) {
      report.stagnated = true;
      break;
    }
    if (residual < options_.tolerance && clean) {
      // Direct corrections leave the load slightly off: put it back and go on if that matters.
      if (load_controlled && std::abs(sums.p_sum - total_load) > 1e-13 * total_load) {
        sums = refresh(sums.p_sum, shift);
        restart = true;
        clean = false;
        continue;
      }
      report.converged = true;
      break;
    }
    // The preconditioned residual z = P_I M (v - vbar) with M the inverse of the elastic
    // response on the whole cell (one more convolution), of zero mean on I under load control;
    // the conjugate-gradient scalars then use z.g in place of g.g.
    const bool precondition = !m.z.empty();
    bool use_z = precondition;
    double z_mean = 0.0, zg = g_norm;
    if (precondition) {
      double z_sum = 0.0, z_dot_g = 0.0;
      const int nx = m.nx, ny = m.ny, nyh = m.nyh, block = m.block;
      const int blocks = (nyh + block - 1) / block;
      const double level = vbar;
      double* z = m.z.data();
#pragma omp parallel num_threads(threads)
      {
        Impl::RowBuffer& buffer = *m.buffers[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
        for (int i = 0; i < nx; ++i) {
          fftw_complex* out = m.spectrum.data + static_cast<std::size_t>(i) * nyh;
          if (row_contacts[static_cast<std::size_t>(i)] == 0) {
            std::memset(out, 0, sizeof(fftw_complex) * nyh);
            continue;
          }
          const std::size_t row = static_cast<std::size_t>(i) * ny;
          for (int j = 0; j < ny; ++j)
            buffer.real[j] = p[row + j] > 0.0 && p[row + j] < H ? v[row + j] - level : 0.0;
          fftw_execute_dft_r2c(m.row_forward, buffer.real.data, buffer.half.data);
          std::memcpy(out, buffer.half.data, sizeof(fftw_complex) * nyh);
        }
#pragma omp for schedule(static)
        for (int b = 0; b < blocks; ++b)
          m.column_block(b * block, std::min(block, nyh - b * block), 1.0, m.inverse.data());
#pragma omp for schedule(static) reduction(+ : z_sum, z_dot_g)
        for (int i = 0; i < nx; ++i) {
          if (row_contacts[static_cast<std::size_t>(i)] == 0) continue;
          const std::size_t row = static_cast<std::size_t>(i) * ny;
          std::memcpy(buffer.half.data, m.spectrum.data + static_cast<std::size_t>(i) * nyh,
                      sizeof(fftw_complex) * nyh);
          fftw_execute_dft_c2r(m.row_backward, buffer.half.data, buffer.real.data);
          for (int j = 0; j < ny; ++j) {
            const std::size_t k = row + j;
            if (p[k] > 0.0 && p[k] < H) {
              const double zk = buffer.real[j];
              z[k] = zk;
              z_sum += zk;
              z_dot_g += zk * (v[k] - level);
            }
          }
        }
      }
      ++report.convolutions;
      ++report.preconditioner_convolutions;
      if (load_controlled) z_mean = z_sum / sums.count;
      // sum over I of (z - zbar) g; the sum of g over I is zero under load control
      zg = z_dot_g - z_mean * (sums.v_sum - sums.count * vbar);
      if (!(zg > 0.0)) {  // rounding near convergence: fall back to steepest descent
        z_mean = 0.0;
        zg = g_norm;
        use_z = false;
      }
    }
    // beta compares this iteration's z.g with the last one's: a switch between z and g (the
    // fallback above) restarts the directions, their scales differ
    if (use_z != used_z) restart = true;
    used_z = use_z;
    const double beta = restart ? 0.0 : zg / g_old;
    g_old = zg;
    restart = false;

    // The fused iteration (see the top of the file): stages 1, 2, 3 in one parallel region.
    const double t_shift = load_controlled ? beta * sums.t_sum / sums.count : 0.0;
    double et = 0.0, tkt = 0.0, tau = 0.0;
    double count = 0, v_sum = 0, v_sq = 0, t_sum = 0, p_sum = 0;
    long changed = 0, joined = 0;
    const int nx = m.nx, ny = m.ny, nyh = m.nyh, block = m.block;
    const int blocks = (nyh + block - 1) / block;
    const auto fused_start = std::chrono::steady_clock::now();
    for (auto& buffer : m.buffers) buffer->changes.clear();
#pragma omp parallel num_threads(threads)
    {
      Impl::RowBuffer& buffer = *m.buffers[static_cast<std::size_t>(omp_get_thread_num())];
      // Stage 1: the new direction on the set (zero mean there under load control), each row
      // transformed along y at once.
#pragma omp for schedule(static) reduction(+ : et)
      for (int i = 0; i < nx; ++i) {
        const std::size_t row = static_cast<std::size_t>(i) * ny;
        fftw_complex* out = m.spectrum.data + static_cast<std::size_t>(i) * nyh;
        if (row_contacts[static_cast<std::size_t>(i)] == 0) {
          if (!row_t_zero[static_cast<std::size_t>(i)]) {
            std::fill(t + row, t + row + ny, 0.0);
            row_t_zero[static_cast<std::size_t>(i)] = 1;
          }
          std::memset(out, 0, sizeof(fftw_complex) * nyh);
          continue;
        }
        row_t_zero[static_cast<std::size_t>(i)] = 0;
        for (int j = 0; j < ny; ++j) {
          const std::size_t k = row + j;
          double ti = 0.0;
          if (p[k] > 0.0 && p[k] < H) {
            const double e = v[k] - vbar;
            ti = (use_z ? m.z[k] - z_mean : e) + beta * t[k] - t_shift;
            et += e * ti;
          }
          t[k] = ti;
          buffer.real[j] = ti;
        }
        fftw_execute_dft_r2c(m.row_forward, buffer.real.data, buffer.half.data);
        std::memcpy(out, buffer.half.data, sizeof(fftw_complex) * nyh);
      }
      // Stage 2: along x, block by block: forward, multiplier with Parseval's t.Kt, inverse.
#pragma omp for schedule(static) reduction(+ : tkt)
      for (int b = 0; b < blocks; ++b) {
        tkt += m.column_block(b * block, std::min(block, nyh - b * block), 1.0);
      }
#pragma omp single
      tau = tkt > 0.0 ? et / tkt : 0.0;
      // Stage 3: each row's r from its inverse transform along y, then the step on that row:
      // pressures that turn negative leave the set, overlapping points join. Each thread keeps
      // the first few changes (index, pressure added off the step).
      if (tkt > 0.0) {
#pragma omp for schedule(static) reduction(+ : count, v_sum, v_sq, t_sum, p_sum, changed, joined)
        for (int i = 0; i < nx; ++i) {
          const std::size_t row = static_cast<std::size_t>(i) * ny;
          std::memcpy(buffer.half.data, m.spectrum.data + static_cast<std::size_t>(i) * nyh,
                      sizeof(fftw_complex) * nyh);
          fftw_execute_dft_c2r(m.row_backward, buffer.half.data, buffer.real.data);
          int contacts = 0;
          for (int j = 0; j < ny; ++j) {
            const std::size_t k = row + j;
            const double e_old = v[k] - vbar;
            const double vk = v[k] - tau * buffer.real[j];
            v[k] = vk;
            double pk = p[k];
            if (pk > 0.0 && pk < H) {
              pk -= tau * t[k];
              if (pk <= 0.0) {
                if (buffer.changes.size() <= kDirectPoints) buffer.changes.emplace_back(k, -pk);
                pk = 0.0;
                ++changed;
              } else if (pk >= H) {  // the point reaches the hardness: plastic
                if (buffer.changes.size() <= kDirectPoints) buffer.changes.emplace_back(k, H - pk);
                pk = H;
                ++changed;
              }
            } else if (pk == 0.0 && e_old < 0.0) {
              pk = std::min(-tau * e_old, H);  // overlap: the point joins the set
              if (buffer.changes.size() <= kDirectPoints) buffer.changes.emplace_back(k, pk);
              ++changed;
              ++joined;
            } else if (pk == H && e_old > 0.0) {
              // a plastic point whose surface lies above the level: it unloads into the set
              pk = std::max(H - tau * e_old, 0.0);
              if (buffer.changes.size() <= kDirectPoints) buffer.changes.emplace_back(k, pk - H);
              ++changed;
              ++joined;
            }
            p[k] = pk;
            if (pk > 0.0 && pk < H) {
              ++contacts;
              count += 1.0;
              v_sum += vk;
              v_sq += (vk - vbar) * (vk - vbar);
              t_sum += t[k];
              p_sum += pk;
            } else if (pk == H) {
              p_sum += H;
            }
          }
          row_contacts[static_cast<std::size_t>(i)] = contacts;
        }
      }
    }
    report.iteration_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - fused_start).count();
    ++report.convolutions;
    ++report.iterations;
    if (!(tkt > 0.0)) {
      // t = 0: the gap is already uniform on the set (e.g. a flat surface): solved exactly.
      report.converged = g_norm == 0.0;
      break;
    }
    shift = vbar;
    clean = changed == 0;
    // Keep the conjugate direction when points only left (their t entries are masked out by
    // pass 1) or few joined; start again from steepest descent when many joined (Polonsky &
    // Keer restart at every join).
    if (static_cast<double>(joined) > kRestartFraction * count) restart = true;
    // A kept direction that was no descent direction (e.t <= 0 after a join): start again.
    if (!(et > 0.0)) restart = true;
    if (changed == 0) {
      sums = SetSums{count, v_sum, v_sq, t_sum, p_sum};
    } else if (static_cast<std::size_t>(changed) <= kDirectPoints) {
      changed_points.clear();
      for (const auto& buffer : m.buffers) {
        changed_points.insert(changed_points.end(), buffer->changes.begin(), buffer->changes.end());
      }
      m.add_point_responses(v, changed_points);
      ++report.direct_corrections;
      sums = gather(shift, false);
    } else {
      sums = refresh(p_sum, shift);
    }
  }

  // The result, from a final exact v = K p + h.
  sums = refresh(sums.p_sum, 0.0);
  FftSolution out;
  out.grid = surface_->grid;
  const double delta =
      load_controlled ? (sums.count > 0 ? sums.v_sum / sums.count : h_min) : target;
  double p_sum = 0.0, p_max = 0.0, contacts = 0.0, plastic = 0.0;
  // The gap into t's array, the displacement in v's place: the arrays become the solution's.
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    t[i] = p[i] > 0.0 ? 0.0 : std::max(0.0, v[i] - delta);
    v[i] -= h[i];
    p_sum += p[i];
    p_max = std::max(p_max, p[i]);
    if (p[i] > 0.0) contacts += 1.0;
    if (p[i] == H) plastic += 1.0;
  }
  out.pressure = std::move(m.p);
  out.displacement = std::move(m.v);
  out.gap = std::move(m.t);
  m.p = {};
  m.v = {};
  m.t = {};
  out.nominal_pressure = p_sum / static_cast<double>(m.n);
  out.approach = delta;
  out.pixel_area_fraction = (bounded ? contacts : sums.count) / static_cast<double>(m.n);
  out.plastic_area_fraction = plastic / static_cast<double>(m.n);
  out.max_pressure = p_max;
  report.residual = residual;
  report.best_residual = std::min(best, residual);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.setup_seconds = setup_seconds_;
  out.report = report;
  return out;
}

}  // namespace pericontact
