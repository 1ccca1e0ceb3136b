// SPDX-License-Identifier: BSD-3-Clause
// Throughput of the CPU Phong model per point, by light type and light count.
#include "li/PhongShading.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace
{
std::vector<li::Light<double>> MakeLights(li::LightType type, int count)
{
  std::vector<li::Light<double>> lights;
  for (int i = 0; i < count; ++i)
  {
    li::Light<double> light;
    light.type = type;
    light.position = glm::dvec3(2.0 + i, 1.0, 3.0);
    light.toLight = glm::dvec3(1, 1, 1);
    light.spotAxis = glm::dvec3(-1, -0.5, -1);
    light.attenuation = glm::dvec3(1, 0.1, 0.01);
    light.cosCutoff = 0.5;
    light.spotExponent = 4;
    lights.push_back(light);
  }
  return lights;
}

void PhongShading(benchmark::State& state)
{
  const auto type = static_cast<li::LightType>(state.range(0));
  const auto lights = MakeLights(type, static_cast<int>(state.range(1)));
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  std::vector<li::SurfacePoint<double>> points(4096);
  for (auto& p : points)
  {
    p.normal = glm::normalize(glm::dvec3(g(rng), g(rng), std::abs(g(rng))));
    p.position = p.normal;
    p.toEye = glm::dvec3(0, 0, 5) - p.position;
  }
  const li::Material<double> material;
  const li::ShadingOptions<double> options;
  for (auto _ : state)
  {
    glm::dvec3 sum(0);
    for (const auto& p : points)
    {
      sum +=
        li::PhongShading(p, material, li::Span<const li::Light<double>>(lights), options).color;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
  state.SetLabel(li::ToString(type));
}
} // namespace

BENCHMARK(PhongShading)->ArgsProduct({ { 1, 2, 3 }, { 1, 8 } });
BENCHMARK_MAIN();
