// SPDX-License-Identifier: BSD-3-Clause
#include "PhongMapping.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <cmath>
#include <sstream>

namespace li
{
namespace vtk
{
namespace
{
glm::dvec3 ToVec(const double v[3])
{
  return glm::dvec3(v[0], v[1], v[2]);
}

std::string Format(const glm::dvec3& v)
{
  std::ostringstream os;
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}

std::string Format(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

bool IsBlack(const glm::dvec3& c)
{
  return c.x == 0.0 && c.y == 0.0 && c.z == 0.0;
}

/// p' = M p for a point (w = 1), with the homogeneous divide.
glm::dvec3 TransformPoint(vtkMatrix4x4* m, const glm::dvec3& p)
{
  const double in[4] = { p.x, p.y, p.z, 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  const double w = out[3] != 0.0 ? out[3] : 1.0;
  return glm::dvec3(out[0] / w, out[1] / w, out[2] / w);
}

/**
 * The one translation of a failed li::ValidateLight into VTK's terms: the
 * vtkLight field behind the core field (the colour or the Intensity that
 * scales it, Position or FocalPoint behind a direction, ConeAngle behind the
 * cosine of the cone), and its value. `position` and `focalPoint` are the
 * light's in world space.
 */
std::string VtkLightMessage(vtkLight* light,
  const li::ParameterCheck& check,
  const glm::dvec3& position,
  const glm::dvec3& focalPoint)
{
  const std::string field = check.field;
  const bool nonFinite = check.status == li::Status::NonFinite;
  auto vector = [&](const char* name, const glm::dvec3& value)
  {
    return std::string(name) + (nonFinite ? " must be finite" : " must be non-negative") +
      ", got " + Format(value);
  };
  if (field == "ambient" || field == "diffuse" || field == "specular")
  {
    const double intensity = light->GetIntensity();
    if (!std::isfinite(intensity) || intensity < 0)
    {
      return "Intensity must be finite and >= 0, got " + Format(intensity);
    }
    if (field == "ambient")
    {
      return vector("AmbientColor", ToVec(light->GetAmbientColor()));
    }
    return field == "diffuse" ? vector("DiffuseColor", ToVec(light->GetDiffuseColor()))
                              : vector("SpecularColor", LightSpecularColor(light));
  }
  if (field == "position" || field == "toLight" || field == "spotAxis")
  {
    if (!li::IsFinite(ToVec(light->GetPosition())))
    {
      return "Position must be finite, got " + Format(ToVec(light->GetPosition()));
    }
    if (field != "position" && !li::IsFinite(ToVec(light->GetFocalPoint())))
    {
      return "FocalPoint must be finite, got " + Format(ToVec(light->GetFocalPoint()));
    }
    if (nonFinite)
    {
      return "Position/FocalPoint are not finite in world space (camera or TransformMatrix): " +
        Format(position) + ", " + Format(focalPoint);
    }
    return std::string(field == "toLight" ? "Position - FocalPoint (light direction)"
                                          : "FocalPoint - Position (spot axis)") +
      " must be non-zero: Position " + Format(position) + " and FocalPoint " + Format(focalPoint) +
      " coincide";
  }
  if (field == "attenuation")
  {
    return std::string("AttenuationValues must be ") +
      (nonFinite ? "finite" : "non-negative and not all zero") + ", got " +
      Format(ToVec(light->GetAttenuationValues()));
  }
  if (field == "cosCutoff")
  {
    return std::string("ConeAngle must be ") + (nonFinite ? "finite" : "in (0, 90) degrees") +
      ", got " + Format(light->GetConeAngle());
  }
  if (field == "spotExponent")
  {
    return std::string("Exponent must be ") + (nonFinite ? "finite" : ">= 0") + ", got " +
      Format(light->GetExponent());
  }
  return field + ": " + li::ToString(check.status);
}
} // namespace

vtkInformationDoubleVectorKey* SpecularColorKey()
{
  // Owned by VTK's key lookup table, as vtkInformationKeyMacro's keys are.
  static vtkInformationDoubleVectorKey* key =
    new vtkInformationDoubleVectorKey("LI_SPECULAR_COLOR", "li::vtk", 3);
  return key;
}

glm::dvec3 LightSpecularColor(vtkLight* light)
{
  vtkInformation* info = light->GetInformation();
  if (info && info->Has(SpecularColorKey()))
  {
    return ToVec(info->Get(SpecularColorKey()));
  }
  return ToVec(light->GetSpecularColor());
}

li::LightType MappedLightType(vtkLight* light)
{
  const double intensity = light->GetIntensity();
  const glm::dvec3 diffuse = ToVec(light->GetDiffuseColor()) * intensity;
  const glm::dvec3 specular = LightSpecularColor(light) * intensity;
  if (IsBlack(diffuse) && IsBlack(specular))
  {
    return li::LightType::Ambient;
  }
  if (light->GetPositional())
  {
    return light->GetConeAngle() >= 90.0 ? li::LightType::Point : li::LightType::Spot;
  }
  return li::LightType::Distant;
}

std::string DescribeLight(vtkLight* light)
{
  if (!light)
  {
    return "null";
  }
  std::string text = li::ToString(MappedLightType(light));
  if (light->LightTypeIsHeadlight())
  {
    text += ", headlight";
  }
  else if (light->LightTypeIsCameraLight())
  {
    text += ", camera light";
  }
  return text;
}

bool ConvertLight(vtkLight* light,
  vtkCamera* camera,
  li::Light<double>& out,
  bool& present,
  std::string& error)
{
  present = false;
  out = li::Light<double>{};
  if (!light)
  {
    error = "the light is null";
    return false;
  }
  if (!light->GetSwitch())
  {
    return true; // absent, whatever its other fields hold
  }
  // World-space position and focal point.
  glm::dvec3 position;
  glm::dvec3 focalPoint;
  if (light->LightTypeIsHeadlight())
  {
    if (!camera && MappedLightType(light) != li::LightType::Ambient)
    {
      error = "a headlight needs a camera (none given)";
      return false;
    }
    // As vtkRenderer::UpdateLightsGeometryToFollowCamera: the headlight sits
    // at the camera and points at its focal point.
    position = camera ? ToVec(camera->GetPosition()) : ToVec(light->GetPosition());
    focalPoint = camera ? ToVec(camera->GetFocalPoint()) : ToVec(light->GetFocalPoint());
  }
  else if (light->LightTypeIsCameraLight())
  {
    if (!camera && MappedLightType(light) != li::LightType::Ambient)
    {
      error = "a camera light needs a camera (none given)";
      return false;
    }
    // Camera coordinates: the camera at (0, 0, 1) looking at the origin, in
    // units of the camera distance (vtkCamera::ComputeCameraLightTransform).
    position = ToVec(light->GetPosition());
    focalPoint = ToVec(light->GetFocalPoint());
    if (camera)
    {
      vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
      position = TransformPoint(m, position);
      focalPoint = TransformPoint(m, focalPoint);
    }
  }
  else
  {
    double p[3];
    double f[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    position = ToVec(p);
    focalPoint = ToVec(f);
  }
  const double intensity = light->GetIntensity();
  out.type = MappedLightType(light);
  out.ambient = ToVec(light->GetAmbientColor()) * intensity;
  out.diffuse = ToVec(light->GetDiffuseColor()) * intensity;
  out.specular = LightSpecularColor(light) * intensity;
  out.position = position;
  out.attenuation = ToVec(light->GetAttenuationValues());
  out.spotExponent = light->GetExponent();
  out.cosCutoff = 0.0;
  switch (out.type)
  {
    case li::LightType::Ambient:
    case li::LightType::Point:
      break; // no direction
    case li::LightType::Distant:
      out.toLight = position - focalPoint;
      break;
    case li::LightType::Spot:
    {
      out.spotAxis = focalPoint - position;
      // The half angle in (0, 90) degrees becomes its cosine in (0, 1). The
      // cosine cannot tell -5 from 5 degrees: a ConeAngle <= 0 becomes 1 (a
      // cone of no width), NaN stays NaN, and ValidateLight refuses both.
      const double cone = light->GetConeAngle();
      out.cosCutoff = cone > 0.0 || std::isnan(cone) ? std::cos(cone * M_PI / 180.0) : 1.0;
      break;
    }
  }
  // Every field is validated once, by the core, and reported in VTK's terms.
  const li::ParameterCheck check = li::ValidateLight(out);
  if (!check.Ok())
  {
    error = VtkLightMessage(light, check, position, focalPoint);
    return false;
  }
  present = true;
  return true;
}

bool ConvertLights(vtkLightCollection* lights,
  vtkCamera* camera,
  std::vector<li::Light<double>>& out,
  std::vector<int>& collectionIndex,
  std::string& error)
{
  out.clear();
  collectionIndex.clear();
  if (!lights)
  {
    return true;
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int index = 0;
  for (vtkLight* light = lights->GetNextLight(it); light; light = lights->GetNextLight(it), ++index)
  {
    li::Light<double> converted;
    bool present = false;
    std::string why;
    if (!ConvertLight(light, camera, converted, present, why))
    {
      error = "light " + std::to_string(index) + " (" + DescribeLight(light) + "): " + why;
      out.clear();
      collectionIndex.clear();
      return false;
    }
    if (present)
    {
      out.push_back(converted);
      collectionIndex.push_back(index);
    }
  }
  return true;
}

bool ConvertLights(vtkLightCollection* lights,
  vtkCamera* camera,
  std::vector<li::Light<double>>& out,
  std::string& error)
{
  std::vector<int> indices;
  return ConvertLights(lights, camera, out, indices, error);
}

bool ConvertMaterial(vtkProperty* property,
  double shininessOverride,
  li::Material<double>& out,
  std::string& error)
{
  out = li::Material<double>{};
  if (!property)
  {
    error = "the property is null";
    return false;
  }
  const struct
  {
    const char* scalarName;
    double scalar;
    const char* colorName;
    glm::dvec3 color;
    glm::dvec3* target;
  } terms[] = {
    { "Ambient",
      property->GetAmbient(),
      "AmbientColor",
      ToVec(property->GetAmbientColor()),
      &out.ka },
    { "Diffuse",
      property->GetDiffuse(),
      "DiffuseColor",
      ToVec(property->GetDiffuseColor()),
      &out.kd },
    { "Specular",
      property->GetSpecular(),
      "SpecularColor",
      ToVec(property->GetSpecularColor()),
      &out.ks },
  };
  for (const auto& t : terms)
  {
    if (!std::isfinite(t.scalar) || t.scalar < 0)
    {
      error = std::string(t.scalarName) + " must be finite and >= 0, got " + Format(t.scalar);
      return false;
    }
    if (!li::IsFinite(t.color) || t.color.x < 0 || t.color.y < 0 || t.color.z < 0)
    {
      error = std::string(t.colorName) + " must be finite and non-negative, got " + Format(t.color);
      return false;
    }
    *t.target = t.scalar * t.color;
  }
  if (std::isnan(shininessOverride) || shininessOverride == HUGE_VAL)
  {
    error = "the shininess override must be finite (negative = use SpecularPower), got " +
      Format(shininessOverride);
    return false;
  }
  out.shininess = shininessOverride >= 0 ? shininessOverride : property->GetSpecularPower();
  const li::ParameterCheck check = li::ValidateMaterial(out);
  if (!check.Ok())
  {
    error = std::string(shininessOverride >= 0 ? "shininess override" : "SpecularPower") +
      " must be finite and >= 0, got " + Format(out.shininess);
    return false;
  }
  return true;
}

glm::dvec3 GlobalAmbient(vtkRenderer* renderer)
{
  return renderer ? ToVec(renderer->GetAmbient()) : glm::dvec3(0.0);
}

} // namespace vtk
} // namespace li
