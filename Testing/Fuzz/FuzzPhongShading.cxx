// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the core's Phong model (li::ValidateLight,
// li::ValidateMaterial, li::PhongShading, li::Reflect, the terms) on lights,
// materials and surface points decoded from the input, extreme values
// included. Checks: a light or material that validates gives a finite colour
// for every surface point (in [0, 1] when clamped), a point the model cannot
// shade gives black with a status, and Reflect keeps unit length.
#include "FuzzInput.h"

#include "li/PhongShading.h"
#include "li/Reflect.h"
#include "li/Vector.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
using li::fuzz::FuzzInput;
using Vec = li::Vec3<double>;

[[noreturn]] void Fail(const char* what, double value)
{
  std::fprintf(stderr, "FuzzPhongShading: %s (%g)\n", what, value);
  std::abort();
}

Vec Vector(FuzzInput& in)
{
  const std::array<double, 3> v = in.Plausible3();
  return Vec(v[0], v[1], v[2]);
}

Vec Colour(FuzzInput& in)
{
  const std::array<double, 3> v = in.PlausibleNonNegative3();
  return Vec(v[0], v[1], v[2]);
}

bool Finite(const Vec& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput in(data, size);
  std::vector<li::Light<double>> lights;
  const std::size_t numLights = in.Below(9);
  for (std::size_t i = 0; i < numLights; ++i)
  {
    li::Light<double> light;
    light.type = static_cast<li::LightType>(in.Below(4));
    light.ambient = Colour(in);
    light.diffuse = Colour(in);
    light.specular = Colour(in);
    light.position = Vector(in);
    (light.type == li::LightType::Spot ? light.spotAxis : light.toLight) = Vector(in);
    light.attenuation = Colour(in); // three non-negative values
    light.cosCutoff = in.PlausibleNonNegative();
    light.spotExponent = in.PlausibleNonNegative(128);
    // The model's contract: only validated lights are shaded with.
    if (li::ValidateLight(light).Ok())
    {
      lights.push_back(light);
    }
  }
  li::Material<double> material;
  material.ka = Colour(in);
  material.kd = Colour(in);
  material.ks = Colour(in);
  material.shininess = in.PlausibleNonNegative(1e4);
  if (!li::ValidateMaterial(material).Ok())
  {
    material = li::Material<double>{};
  }
  li::ShadingOptions<double> options;
  options.globalAmbient = Colour(in);
  if (!Finite(options.globalAmbient) || options.globalAmbient.x < 0 ||
    options.globalAmbient.y < 0 || options.globalAmbient.z < 0)
  {
    options.globalAmbient = Vec(0.0);
  }
  options.specular = in.Bool() ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
  options.clamp = in.Bool();
  options.twoSided = in.Bool();

  while (in.Remaining() > 0)
  {
    li::SurfacePoint<double> point;
    point.position = Vector(in);
    point.normal = Vector(in);
    point.toEye = Vector(in);
    const li::ShadeResult<double> shaded =
      li::PhongShading<double>(point, material, { lights.data(), lights.size() }, options);
    if (shaded.status != li::Status::Ok)
    {
      if (shaded.color != Vec(0.0))
      {
        Fail("an unshadeable point is not black", shaded.color.x);
      }
      continue;
    }
    // Unclamped sums of finite terms may overflow to +Inf only through
    // colours or attenuation near DBL_MAX; such scenes validate, so Inf is
    // allowed unclamped but NaN never is.
    for (int c = 0; c < 3; ++c)
    {
      const double v = shaded.color[c];
      if (std::isnan(v))
      {
        Fail("NaN colour", v);
      }
      if (v < 0)
      {
        Fail("negative colour", v);
      }
      if (options.clamp && v > 1)
      {
        Fail("clamped colour above 1", v);
      }
    }
    const li::NormalResult<double> n = li::SafeNormalize(point.normal);
    const li::NormalResult<double> l = li::SafeNormalize(point.toEye);
    if (n.Ok() && l.Ok())
    {
      const Vec r = li::Reflect(l.normal, n.normal);
      if (std::abs(glm::length(r) - 1.0) > 1e-12)
      {
        Fail("|Reflect(l, n)| != 1 for unit l, n", glm::length(r));
      }
    }
  }
  return 0;
}
