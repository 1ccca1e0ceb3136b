// SPDX-License-Identifier: BSD-3-Clause
#include "li/PhongShading.h"

namespace li
{

const char* ToString(Status status) noexcept
{
  switch (status)
  {
    case Status::Ok:
      return "ok";
    case Status::NonFinite:
      return "NaN or Inf input";
    case Status::ZeroVector:
      return "zero-length vector";
    case Status::Collinear:
      return "collinear points";
    case Status::InvalidParameter:
      return "parameter out of range";
    case Status::Overflow:
      return "result out of the floating-point range";
  }
  return "unknown status";
}

const char* ToString(LightType type) noexcept
{
  switch (type)
  {
    case LightType::Ambient:
      return "ambient";
    case LightType::Point:
      return "point";
    case LightType::Distant:
      return "distant";
    case LightType::Spot:
      return "spot";
  }
  return "unknown";
}

namespace
{

template<typename T>
bool IsNonNegative(const Vec3<T>& v)
{
  return IsFinite(v) && v.x >= T(0) && v.y >= T(0) && v.z >= T(0);
}

ParameterCheck Fail(Status status, const char* field)
{
  return ParameterCheck{ status, field };
}

template<typename T>
ParameterCheck CheckColor(const Vec3<T>& c, const char* field)
{
  if (!IsFinite(c))
  {
    return Fail(Status::NonFinite, field);
  }
  return IsNonNegative(c) ? ParameterCheck{} : Fail(Status::InvalidParameter, field);
}

} // namespace

template<typename T>
ParameterCheck ValidateLight(const Light<T>& light) noexcept
{
  for (const auto& [color, field] :
    { std::pair<const Vec3<T>&, const char*>{ light.ambient, "ambient" },
      { light.diffuse, "diffuse" },
      { light.specular, "specular" } })
  {
    const ParameterCheck check = CheckColor(color, field);
    if (!check.Ok())
    {
      return check;
    }
  }
  const bool positional = light.type == LightType::Point || light.type == LightType::Spot;
  if (positional)
  {
    if (!IsFinite(light.position))
    {
      return Fail(Status::NonFinite, "position");
    }
    if (!IsFinite(light.attenuation))
    {
      return Fail(Status::NonFinite, "attenuation");
    }
    if (!IsNonNegative(light.attenuation) || MaxAbs(light.attenuation) == T(0))
    {
      return Fail(Status::InvalidParameter, "attenuation");
    }
  }
  if (light.type == LightType::Distant || light.type == LightType::Spot)
  {
    const bool distant = light.type == LightType::Distant;
    const NormalResult<T> d = SafeNormalize(distant ? light.toLight : light.spotAxis);
    if (!d.Ok())
    {
      return Fail(d.status == Status::NonFinite ? Status::NonFinite : Status::InvalidParameter,
        distant ? "toLight" : "spotAxis");
    }
  }
  if (light.type == LightType::Spot)
  {
    if (!std::isfinite(light.cosCutoff))
    {
      return Fail(Status::NonFinite, "cosCutoff");
    }
    if (!(light.cosCutoff >= T(0) && light.cosCutoff < T(1)))
    {
      return Fail(Status::InvalidParameter, "cosCutoff");
    }
    if (!std::isfinite(light.spotExponent))
    {
      return Fail(Status::NonFinite, "spotExponent");
    }
    if (!(light.spotExponent >= T(0)))
    {
      return Fail(Status::InvalidParameter, "spotExponent");
    }
  }
  return ParameterCheck{};
}

template<typename T>
ParameterCheck ValidateMaterial(const Material<T>& material) noexcept
{
  for (const auto& [color, field] : { std::pair<const Vec3<T>&, const char*>{ material.ka, "ka" },
         { material.kd, "kd" },
         { material.ks, "ks" },
         { material.kr, "kr" } })
  {
    const ParameterCheck check = CheckColor(color, field);
    if (!check.Ok())
    {
      return check;
    }
  }
  if (!std::isfinite(material.shininess))
  {
    return Fail(Status::NonFinite, "shininess");
  }
  return material.shininess >= T(0) ? ParameterCheck{}
                                    : Fail(Status::InvalidParameter, "shininess");
}

template ParameterCheck ValidateLight(const Light<float>&) noexcept;
template ParameterCheck ValidateLight(const Light<double>&) noexcept;
template ParameterCheck ValidateMaterial(const Material<float>&) noexcept;
template ParameterCheck ValidateMaterial(const Material<double>&) noexcept;

} // namespace li
