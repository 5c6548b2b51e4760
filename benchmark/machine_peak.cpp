// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The machine's limits for the roofline of benchmark/run_scaling.sh, measured with the
// compiler flags of the package's builds (no -march: x86-64's SSE2):
//   machine_peak [threads]      (default: every hardware thread)
// prints one CSV line: threads, double-precision Gflop/s (independent multiply-add chains, two
// lanes a vector: the peak of this instruction set), float Gflop/s (four lanes), and the memory
// bandwidth in GB/s (STREAM's triad a = b + s c over arrays of 256 MiB each, every thread its
// own slice; 3 x 8 bytes an element, the write's read for ownership not counted, as STREAM).
// Each figure is the best of 5 runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <utility>
#include <thread>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace {

typedef std::chrono::steady_clock Clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

template <typename F>
double best_of_5(unsigned threads, const F& work) // the least wall time of `work(thread)` on every thread at once
{
  double best = 1e300;
  for(int run = 0; run < 5; ++run)
  {
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    for(unsigned t = 0; t < threads; ++t) pool.emplace_back([&work, t] { work(t); });
    for(std::thread& th : pool) th.join();
    best = (std::min)(best, seconds_since(t0));
  }
  return best;
}

volatile double sink = 0; // keeps the results alive

#if defined(__SSE2__)
const long flop_rounds = 100000000; // rounds of 12 chains, each a multiply and an add of 2 or 4 lanes

void double_chains(unsigned)
{
  __m128d a[12];
  for(int j = 0; j < 12; ++j) a[j] = _mm_set1_pd(1. + j * 1e-3);
  const __m128d m = _mm_set1_pd(0.999999), c = _mm_set1_pd(1e-6);
  for(long r = 0; r < flop_rounds; ++r)
    for(int j = 0; j < 12; ++j) a[j] = _mm_add_pd(_mm_mul_pd(a[j], m), c);
  double s[2];
  for(int j = 1; j < 12; ++j) a[0] = _mm_add_pd(a[0], a[j]);
  _mm_storeu_pd(s, a[0]);
  sink = sink + s[0] + s[1];
}

void float_chains(unsigned)
{
  __m128 a[12];
  for(int j = 0; j < 12; ++j) a[j] = _mm_set1_ps(1.f + j * 1e-3f);
  const __m128 m = _mm_set1_ps(0.9999f), c = _mm_set1_ps(1e-4f);
  for(long r = 0; r < flop_rounds; ++r)
    for(int j = 0; j < 12; ++j) a[j] = _mm_add_ps(_mm_mul_ps(a[j], m), c);
  float s[4];
  for(int j = 1; j < 12; ++j) a[0] = _mm_add_ps(a[0], a[j]);
  _mm_storeu_ps(s, a[0]);
  sink = sink + s[0] + s[1] + s[2] + s[3];
}
#endif

} // namespace

int main(int argc, char** argv)
{
  const unsigned threads = (std::max)(1u, argc > 1 ? unsigned(std::atoi(argv[1])) : std::thread::hardware_concurrency());
  double gflops_double = 0, gflops_float = 0;
#if defined(__SSE2__)
  gflops_double = threads * double(flop_rounds) * 12 * 2 * 2 / best_of_5(threads, double_chains) * 1e-9;
  gflops_float = threads * double(flop_rounds) * 12 * 2 * 4 / best_of_5(threads, float_chains) * 1e-9;
#endif
  const std::size_t n = (std::size_t(256) << 20) / sizeof(double);
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]); // not touched yet
  const std::size_t slice = (n + threads - 1) / threads;
  auto range = [&](unsigned t) { const std::size_t lo = (std::min)(n, t * slice); return std::make_pair(lo, (std::min)(n, lo + slice)); };
  std::vector<std::thread> pool; // each slice first touched by its thread (its pages on its node)
  for(unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const auto r = range(t);
      for(std::size_t i = r.first; i < r.second; ++i) { a[i] = 0; b[i] = 1; c[i] = 2; }
    });
  for(std::thread& th : pool) th.join();
  const double seconds = best_of_5(threads, [&](unsigned t) {
    const auto r = range(t);
    for(std::size_t i = r.first; i < r.second; ++i) a[i] = b[i] + 3. * c[i];
  });
  sink = sink + a[n / 2];
  const double gbs = 3. * double(n) * sizeof(double) / seconds * 1e-9;
  std::printf("%u,%.2f,%.2f,%.2f\n", threads, gflops_double, gflops_float, gbs);
  return 0;
}
