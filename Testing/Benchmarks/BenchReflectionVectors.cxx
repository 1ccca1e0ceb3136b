// SPDX-License-Identifier: BSD-3-Clause
// vtkReflectionVectors and vtkPhongShading on 1M and 4M points with 1 and 8
// lights, against a STREAM-like triad measured in the same process (the
// memory floor). Counters:
//   bytes_per_point  data the pass must move: normals + points read (float),
//                    output arrays written
//   floor_ms         bytes / the median triad bandwidth (preallocated arrays)
//   x_floor          median over the iterations of time / floor, each
//                    iteration timing one triad and then one re-execution,
//                    so that both see the same load on the shared machine
//                    (target for the reflection pass: <= 2)
//   median_ms        median time of a re-execution (Modified + Update): the
//                    filter writes into the memory of its previous output
//                    arrays (vtkLightingAlgorithm::ReuseOutputArrays)
//   first_ms         the first execution, which allocates the output arrays
//                    and pays their first-touch page faults
//   first_x_floor_alloc  first_ms / the floor of a triad whose output is
//                    freshly allocated in every run
//   threads          threads of the filters and of the triad (below)
// Threads: the filters run their loops with vtkSMPTools, so they use its
// backend and thread count: one thread with VTK's default Sequential backend,
// or e.g. VTK_SMP_BACKEND_IN_USE=STDThread VTK_SMP_MAX_THREADS=2 in the
// environment. The triad runs on vtkSMPTools::GetEstimatedNumberOfThreads()
// std::threads (contiguous slices), so that the floor is always the
// bandwidth available to the same number of threads as the filter.
// The floor counts the bytes the pass must move (each output written once,
// each input read once) at the triad's bandwidth; it does not count the
// read-for-ownership of written lines, which the triad pays but the
// reflection pass avoids with streaming stores.
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPhongShading.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkReflectionVectors.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <thread>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/// Threads of the filters' vtkSMPTools loops, and of the triad.
int Threads()
{
  return std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
}

/// Seconds of one triad a = b + s c over m floats each, on Threads() threads.
double TriadSeconds(float* a, const float* b, const float* c, std::size_t m)
{
  const auto t0 = Clock::now();
  const float s = 3.0f;
  auto triad = [&](std::size_t begin, std::size_t end)
  {
    for (std::size_t i = begin; i < end; ++i)
    {
      a[i] = b[i] + s * c[i];
    }
  };
  const std::size_t threads = static_cast<std::size_t>(Threads());
  if (threads == 1)
  {
    triad(0, m);
  }
  else
  {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t)
    {
      pool.emplace_back(triad, m * t / threads, m * (t + 1) / threads);
    }
    for (auto& thread : pool)
    {
      thread.join();
    }
  }
  benchmark::DoNotOptimize(a);
  benchmark::ClobberMemory();
  return Seconds(t0, Clock::now());
}

/// Triad arrays of 3n floats each (36 bytes per point), allocated and
/// touched once per n.
struct TriadArrays
{
  explicit TriadArrays(vtkIdType n)
    : m(3 * static_cast<std::size_t>(n))
    , a(m, 0.0f)
    , b(m, 1.0f)
    , c(m, 2.0f)
  {
  }
  std::size_t m;
  std::vector<float> a, b, c;
};

TriadArrays& Arrays(vtkIdType n)
{
  static std::map<vtkIdType, std::unique_ptr<TriadArrays>> cache;
  std::unique_ptr<TriadArrays>& arrays = cache[n];
  if (!arrays)
  {
    arrays.reset(new TriadArrays(n));
  }
  return *arrays;
}

/// Bandwidth (bytes/s) of one triad over 3n floats per array, on the
/// preallocated arrays: the memory floor's bandwidth at this moment.
double TriadBytesPerSecondNow(vtkIdType n)
{
  TriadArrays& t = Arrays(n);
  return 12.0 * static_cast<double>(t.m) / TriadSeconds(t.a.data(), t.b.data(), t.c.data(), t.m);
}

/// Median of 5 triads (after one warm-up) over 3n floats per array. fresh:
/// a is newly allocated (and page-faulted) in every run.
double TriadBytesPerSecond(vtkIdType n, bool fresh)
{
  static std::map<std::pair<vtkIdType, bool>, double> cache;
  const auto key = std::make_pair(n, fresh);
  if (cache.count(key))
  {
    return cache[key];
  }
  TriadArrays& t = Arrays(n);
  std::vector<double> times;
  for (int run = 0; run < 6; ++run)
  {
    std::unique_ptr<float[]> owned;
    float* a = t.a.data();
    const auto t0 = Clock::now();
    if (fresh)
    {
      owned.reset(new float[t.m]);
      a = owned.get();
    }
    TriadSeconds(a, t.b.data(), t.c.data(), t.m);
    const auto t1 = Clock::now();
    if (run > 0) // the first run warms up
    {
      times.push_back(Seconds(t0, t1));
    }
  }
  std::sort(times.begin(), times.end());
  return cache[key] = 12.0 * static_cast<double>(t.m) / times[times.size() / 2];
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// A filter's timings: re-executions each paired with a triad run just
/// before it, so that load on the shared machine affects both alike.
struct Timing
{
  double first = 0.0;  ///< seconds of the first execution (allocates the outputs)
  double median = 0.0; ///< median seconds of a re-execution
  double xFloor = 0.0; ///< median over the pairs of re-execution / floor
  double triad = 0.0;  ///< median triad bandwidth over the pairs, bytes/s
};

vtkSmartPointer<vtkPolyData> MakeCloud(vtkIdType n)
{
  std::mt19937 rng(11);
  std::normal_distribution<float> g;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  float* p = static_cast<float*>(points->GetVoidPointer(0));
  float* q = normals->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * n; i += 3)
  {
    const float x = g(rng), y = g(rng), z = g(rng);
    const float r = std::sqrt(x * x + y * y + z * z) + 1e-20f;
    q[i] = x / r;
    q[i + 1] = y / r;
    q[i + 2] = z / r;
    p[i] = q[i];
    p[i + 1] = q[i + 1];
    p[i + 2] = q[i + 2];
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->SetNormals(normals);
  return cloud;
}

vtkSmartPointer<vtkLightCollection> MakeLights(int count)
{
  auto lights = vtkSmartPointer<vtkLightCollection>::New();
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetPosition(2.0 + i, 1.0 - i, 3.0);
    if (i % 2 == 1) // alternate distant and point lights
    {
      light->PositionalOn();
      light->SetConeAngle(i % 4 == 3 ? 40 : 90);
      light->SetAttenuationValues(1, 0.1, 0.01);
    }
    lights->AddItem(light);
  }
  return lights;
}

/// First execution, then one (triad, re-execution) pair per state iteration.
/// Re-executions (Modified + Update) write into the memory of the previous
/// output arrays (vtkLightingAlgorithm::ReuseOutputArrays).
template<typename Filter>
Timing TimeFilter(benchmark::State& state, Filter* filter, vtkIdType n, double bytesPerPoint)
{
  Timing timing;
  const auto f0 = Clock::now();
  filter->Update(); // the first execution, not among the medians
  timing.first = Seconds(f0, Clock::now());
  const double bytes = bytesPerPoint * static_cast<double>(n);
  std::vector<double> times, ratios, triads;
  for (auto _ : state)
  {
    const double bandwidth = TriadBytesPerSecondNow(n);
    filter->Modified();
    const auto t0 = Clock::now();
    filter->Update();
    const double seconds = Seconds(t0, Clock::now());
    state.SetIterationTime(seconds);
    times.push_back(seconds);
    triads.push_back(bandwidth);
    ratios.push_back(seconds / (bytes / bandwidth));
  }
  timing.median = Median(times);
  timing.xFloor = Median(ratios);
  timing.triad = Median(triads);
  return timing;
}

void Report(benchmark::State& state, vtkIdType n, double bytesPerPoint, const Timing& timing)
{
  const double bytes = bytesPerPoint * static_cast<double>(n);
  const double floorAlloc = bytes / TriadBytesPerSecond(n, true);
  state.counters["median_ms"] = 1e3 * timing.median;
  state.counters["bytes_per_point"] = bytesPerPoint;
  state.counters["floor_ms"] = 1e3 * bytes / timing.triad;
  state.counters["x_floor"] = timing.xFloor;
  state.counters["first_ms"] = 1e3 * timing.first;
  state.counters["first_x_floor_alloc"] = timing.first / floorAlloc;
  state.counters["triad_GBps"] = 1e-9 * timing.triad;
  state.counters["threads"] = Threads();
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}

void ReflectionVectors(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int lights = static_cast<int>(state.range(1));
  vtkSmartPointer<vtkPolyData> cloud = MakeCloud(n);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetInputData(cloud);
  filter->SetLights(MakeLights(lights));
  filter->SetEyePosition(0.5, 0.5, 5);
  // float normals + points read; per light Reflection (12 B) + NdotL + RdotV (4 B each).
  const double bytesPerPoint = 24.0 + 20.0 * lights;
  Report(state, n, bytesPerPoint, TimeFilter(state, filter.Get(), n, bytesPerPoint));
}

void ReflectionOnly(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int lights = static_cast<int>(state.range(1));
  vtkSmartPointer<vtkPolyData> cloud = MakeCloud(n);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetInputData(cloud);
  filter->SetLights(MakeLights(lights));
  filter->ComputeNdotLOff();
  filter->ComputeRdotVOff();
  const double bytesPerPoint = 24.0 + 12.0 * lights;
  Report(state, n, bytesPerPoint, TimeFilter(state, filter.Get(), n, bytesPerPoint));
}

void PhongShading(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int lights = static_cast<int>(state.range(1));
  vtkSmartPointer<vtkPolyData> cloud = MakeCloud(n);
  vtkNew<vtkPhongShading> filter;
  filter->SetInputData(cloud);
  filter->SetLights(MakeLights(lights));
  filter->SetEyePosition(0.5, 0.5, 5);
  filter->GetProperty()->SetAmbient(0.1);
  filter->GetProperty()->SetSpecular(0.3);
  filter->GetProperty()->SetSpecularPower(20);
  const double bytesPerPoint = 24.0 + 12.0; // PhongColor: 12 B per point
  Report(state, n, bytesPerPoint, TimeFilter(state, filter.Get(), n, bytesPerPoint));
}

void Triad(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  for (auto _ : state)
  {
    state.SetIterationTime(36.0 * static_cast<double>(n) / TriadBytesPerSecond(n, false));
  }
  state.counters["triad_GBps"] = 1e-9 * TriadBytesPerSecond(n, false);
  state.counters["triad_fresh_GBps"] = 1e-9 * TriadBytesPerSecond(n, true);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * 36.0 * n));
}
} // namespace

BENCHMARK(Triad)->Arg(1 << 20)->Arg(1 << 22)->UseManualTime()->Iterations(1)->Unit(
  benchmark::kMillisecond);
BENCHMARK(ReflectionVectors)
  ->ArgsProduct({ { 1 << 20, 1 << 22 }, { 1, 8 } })
  ->UseManualTime()
  ->Iterations(9)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(ReflectionOnly)
  ->ArgsProduct({ { 1 << 20, 1 << 22 }, { 1, 8 } })
  ->UseManualTime()
  ->Iterations(9)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(PhongShading)
  ->ArgsProduct({ { 1 << 20, 1 << 22 }, { 1, 8 } })
  ->UseManualTime()
  ->Iterations(9)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
