// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchHarness.h
 * @brief A small timing harness without VTK: median wall time, a STREAM-like
 * triad, and the angular error of normals against the unit sphere's.
 */
#ifndef LI_BENCH_HARNESS_H
#define LI_BENCH_HARNESS_H

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <thread>
#include <vector>

namespace bench
{

inline double NowMs()
{
  using Clock = std::chrono::steady_clock;
  return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

inline double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

struct Timing
{
  double medianMs = 0;
  double minMs = 0;
  int runs = 0;  ///< samples the median is taken over
  int inner = 1; ///< calls per sample (small meshes repeat the call to reach minSampleMs)
};

/**
 * Calls f once untimed (warm-up: page faults, lazy allocations), then takes
 * `runs` samples; each sample times `inner` back-to-back calls and divides,
 * with `inner` chosen from the warm-up so that a sample lasts >= minSampleMs.
 * A warm-up longer than skipWarmupMs counts as the first sample instead, so
 * multi-second peers are not run an extra time.
 */
template<typename F>
Timing TimeCalls(F&& f, int runs, double minSampleMs = 20.0, double skipWarmupMs = 1000.0)
{
  const double t0 = NowMs();
  f();
  const double warm = NowMs() - t0;
  Timing timing;
  timing.inner =
    warm >= minSampleMs ? 1 : static_cast<int>(std::ceil(minSampleMs / std::max(warm, 1e-3)));
  std::vector<double> samples;
  if (warm >= skipWarmupMs)
  {
    samples.push_back(warm);
  }
  while (static_cast<int>(samples.size()) < runs)
  {
    const double s = NowMs();
    for (int i = 0; i < timing.inner; ++i)
    {
      f();
    }
    samples.push_back((NowMs() - s) / timing.inner);
  }
  timing.runs = runs;
  timing.medianMs = Median(samples);
  timing.minMs = *std::min_element(samples.begin(), samples.end());
  return timing;
}

/**
 * Times re-executions one by one: calls prepare() then run() once untimed
 * (warm-up), then `runs` times prepare() untimed and run() timed; the median
 * and minimum of the run() times. prepare() is where a benchmark marks what
 * changed (Modified() on a filter or its input, moved points) so that run()
 * re-executes. A warm-up longer than skipWarmupMs counts as the first sample
 * instead (pass a huge value for code whose first execution differs, e.g.
 * allocates or fills a cache).
 */
template<typename P, typename R>
Timing TimeReexecutions(P&& prepare, R&& run, int runs, double skipWarmupMs = 1e300)
{
  prepare();
  const double t0 = NowMs();
  run();
  const double warm = NowMs() - t0;
  std::vector<double> samples;
  if (warm >= skipWarmupMs)
  {
    samples.push_back(warm);
  }
  while (static_cast<int>(samples.size()) < runs)
  {
    prepare();
    const double s = NowMs();
    run();
    samples.push_back(NowMs() - s);
  }
  Timing timing;
  timing.runs = runs;
  timing.medianMs = Median(samples);
  timing.minMs = *std::min_element(samples.begin(), samples.end());
  return timing;
}

struct TriadResult
{
  double bestGBs = 0;   ///< best repetition (STREAM's convention)
  double medianGBs = 0; ///< median repetition
};

/**
 * STREAM triad a[i] = b[i] + s*c[i] on three double arrays of n elements,
 * split into contiguous blocks, one per thread, each block first touched by
 * its thread. Counts 24 bytes per element (two reads, one write; no
 * write-allocate), as STREAM does.
 */
inline TriadResult Triad(unsigned threads, std::size_t n, int reps)
{
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  auto parallel = [&](auto&& body)
  {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] { body(n * t / threads, n * (t + 1) / threads); });
    }
    for (auto& th : pool)
    {
      th.join();
    }
  };
  parallel(
    [&](std::size_t lo, std::size_t hi)
    {
      for (std::size_t i = lo; i < hi; ++i)
      {
        a[i] = 0.0;
        b[i] = 1.0 + 1e-9 * static_cast<double>(i);
        c[i] = 2.0;
      }
    });
  std::vector<double> gbs;
  for (int r = 0; r < reps; ++r)
  {
    const double s = 0.5 + 1e-3 * r;
    const double t0 = NowMs();
    parallel(
      [&](std::size_t lo, std::size_t hi)
      {
        double* __restrict pa = a.get();
        const double* __restrict pb = b.get();
        const double* __restrict pc = c.get();
        for (std::size_t i = lo; i < hi; ++i)
        {
          pa[i] = pb[i] + s * pc[i];
        }
      });
    const double ms = NowMs() - t0;
    gbs.push_back(24.0 * static_cast<double>(n) / (ms * 1e6));
  }
  volatile double sink = a[n / 2]; // keep the stores observable
  (void)sink;
  TriadResult result;
  result.bestGBs = *std::max_element(gbs.begin(), gbs.end());
  result.medianGBs = Median(gbs);
  return result;
}

struct AngularError
{
  double meanDeg = 0;
  double maxDeg = 0;
  std::size_t bad = 0; ///< zero-length or non-finite normals (not in mean/max)
};

/// Angle between each normal and p/|p| (the unit sphere's normal at p), in
/// degrees, from atan2(|n x p|, n.p) in double.
template<typename N>
AngularError SphereError(const glm::vec3* points, const N* normals, std::size_t count)
{
  AngularError e;
  double sum = 0;
  std::size_t good = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const glm::dvec3 n(normals[i].x, normals[i].y, normals[i].z);
    const glm::dvec3 p(points[i]);
    const double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len))
    {
      ++e.bad;
      continue;
    }
    const double deg =
      std::atan2(glm::length(glm::cross(n, p)), glm::dot(n, p)) * (180.0 / 3.14159265358979323846);
    sum += deg;
    e.maxDeg = std::max(e.maxDeg, deg);
    ++good;
  }
  e.meanDeg = good ? sum / static_cast<double>(good) : 0.0;
  return e;
}

} // namespace bench

#endif
