// SPDX-License-Identifier: BSD-3-Clause
// vtkReflectionVectors and vtkPhongShading on 1M and 4M points with 1 and 8
// lights, against a STREAM-like triad measured in the same process (the
// memory floor). Counters:
//   bytes_per_point  data the pass must move: normals + points read (float),
//                    output arrays written
//   floor_ms         bytes / triad bandwidth (preallocated arrays)
//   x_floor          time / floor_ms (target for the reflection pass: <= 2)
//   x_floor_alloc    time / the floor with freshly allocated output (a filter
//                    allocates its output arrays on every execution, so it
//                    pays the first-touch page faults the plain triad does not)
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

/// Median of 5 triads a = b + s c over 3n floats each (36 bytes per point),
/// on Threads() threads. fresh: a is newly allocated (and page-faulted) in
/// every run.
double TriadBytesPerSecond(vtkIdType n, bool fresh)
{
  static std::map<std::pair<vtkIdType, bool>, double> cache;
  const auto key = std::make_pair(n, fresh);
  if (cache.count(key))
  {
    return cache[key];
  }
  const std::size_t m = 3 * static_cast<std::size_t>(n);
  std::vector<float> b(m, 1.0f);
  std::vector<float> c(m, 2.0f);
  std::vector<float> kept(m, 0.0f);
  std::vector<double> times;
  for (int run = 0; run < 6; ++run)
  {
    const auto t0 = Clock::now();
    std::unique_ptr<float[]> owned;
    float* a = kept.data();
    if (fresh)
    {
      owned.reset(new float[m]);
      a = owned.get();
    }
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
    const auto t1 = Clock::now();
    if (run > 0) // the first run warms up
    {
      times.push_back(Seconds(t0, t1));
    }
  }
  std::sort(times.begin(), times.end());
  const double bytes = 3.0 * 4.0 * static_cast<double>(m);
  return cache[key] = bytes / times[times.size() / 2];
}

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

void Report(benchmark::State& state, vtkIdType n, double bytesPerPoint, double seconds)
{
  const double bytes = bytesPerPoint * static_cast<double>(n);
  const double floor = bytes / TriadBytesPerSecond(n, false);
  const double floorAlloc = bytes / TriadBytesPerSecond(n, true);
  state.counters["median_ms"] = 1e3 * seconds;
  state.counters["bytes_per_point"] = bytesPerPoint;
  state.counters["floor_ms"] = 1e3 * floor;
  state.counters["x_floor"] = seconds / floor;
  state.counters["x_floor_alloc"] = seconds / floorAlloc;
  state.counters["triad_GBps"] = 1e-9 * TriadBytesPerSecond(n, false);
  state.counters["threads"] = Threads();
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}

template<typename Filter>
double TimeFilter(benchmark::State& state, Filter* filter)
{
  filter->Update(); // warm-up
  std::vector<double> times;
  for (auto _ : state)
  {
    filter->Modified();
    const auto t0 = Clock::now();
    filter->Update();
    const auto t1 = Clock::now();
    state.SetIterationTime(Seconds(t0, t1));
    times.push_back(Seconds(t0, t1));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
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
  const double seconds = TimeFilter(state, filter.Get());
  // float normals + points read; per light Reflection (12 B) + NdotL + RdotV (4 B each).
  Report(state, n, 24.0 + 20.0 * lights, seconds);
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
  const double seconds = TimeFilter(state, filter.Get());
  Report(state, n, 24.0 + 12.0 * lights, seconds);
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
  const double seconds = TimeFilter(state, filter.Get());
  Report(state, n, 24.0 + 12.0, seconds); // PhongColor: 12 B per point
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
  ->Iterations(5)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(ReflectionOnly)
  ->ArgsProduct({ { 1 << 20, 1 << 22 }, { 1, 8 } })
  ->UseManualTime()
  ->Iterations(5)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(PhongShading)
  ->ArgsProduct({ { 1 << 20, 1 << 22 }, { 1, 8 } })
  ->UseManualTime()
  ->Iterations(5)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
