// Prints the time of one FFT pair (a 2-D real-to-complex transform and its inverse) on an
// nx x ny grid: the unit in which docs/performance.md states the time to solution.
//
//   fft_pair_time NX NY [THREADS]
//
// The plans are FFTW_MEASURE plans of FFTW's own 2-D transforms, out of place as the solver's,
// on THREADS threads (default: all cores). It prints the median of five timings of 20 pairs.
#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fft_pair_time NX NY [THREADS]\n");
    return 2;
  }
  const int nx = std::atoi(argv[1]), ny = std::atoi(argv[2]);
  const int threads =
      argc > 3 ? std::atoi(argv[3]) : static_cast<int>(std::thread::hardware_concurrency());
  if (nx < 2 || ny < 2 || threads < 1) {
    std::fprintf(stderr, "fft_pair_time: NX, NY >= 2 and THREADS >= 1\n");
    return 2;
  }
  fftw_init_threads();
  fftw_plan_with_nthreads(threads);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  const std::size_t nh = static_cast<std::size_t>(nx) * (ny / 2 + 1);
  double* real = fftw_alloc_real(n);
  fftw_complex* half = fftw_alloc_complex(nh);
  fftw_plan forward = fftw_plan_dft_r2c_2d(nx, ny, real, half, FFTW_MEASURE);
  fftw_plan backward = fftw_plan_dft_c2r_2d(nx, ny, half, real, FFTW_MEASURE);
  for (std::size_t i = 0; i < n; ++i) real[i] = static_cast<double>(i % 97) - 48.0;
  const auto pair = [&] {
    fftw_execute(forward);
    fftw_execute(backward);
  };
  pair();
  pair();
  std::vector<double> samples;
  for (int s = 0; s < 5; ++s) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 20; ++k) pair();
    samples.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 20.0);
  }
  std::sort(samples.begin(), samples.end());
  std::printf("%.6e\n", samples[2]);
  fftw_destroy_plan(forward);
  fftw_destroy_plan(backward);
  fftw_free(real);
  fftw_free(half);
  return 0;
}
