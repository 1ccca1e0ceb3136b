// SPDX-License-Identifier: BSD-3-Clause
#include "PhongUniforms.h"

#include "PhongScene.h"
#include "PhongShaderSource.h"

#include "vtkShaderProgram.h"

#include <glm/vec3.hpp>

#include <algorithm>

#include <string>
#include <utility>
#include <vector>

namespace li
{
namespace vtk
{
namespace
{

void SetVec3(vtkShaderProgram* program, const char* name, const glm::dvec3& v)
{
  const float f[3] = { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) };
  program->SetUniform3f(name, f);
}

glm::dvec3 Unit(const glm::dvec3& v)
{
  const li::NormalResult<double> n = li::SafeNormalize(v);
  return n.normal;
}

/// Uniform arrays, filled per light.
struct Arrays
{
  /// ToLight: a distant light's unit vector towards the light. Axis: the unit
  /// direction the light shines in: a spot light's axis, and in the
  /// all-features shader, which has one array for both, a distant light's
  /// -ToLight.
  std::vector<float> Position, ToLight, Axis, Diffuse, Specular, Attenuation, Cone;
  std::vector<int> Type;
  void Add(const li::Light<double>& light)
  {
    const bool distant = light.type == li::LightType::Distant;
    const glm::dvec3 toLight = distant ? Unit(light.toLight) : glm::dvec3(0.0);
    const glm::dvec3 axis = light.type == li::LightType::Spot ? Unit(light.spotAxis) : -toLight;
    for (const auto& [target, v] :
      { std::pair<std::vector<float>*, glm::dvec3>{ &this->Position, light.position },
        { &this->ToLight, toLight },
        { &this->Axis, axis },
        { &this->Diffuse, light.diffuse },
        { &this->Specular, light.specular },
        { &this->Attenuation, light.attenuation } })
    {
      target->push_back(static_cast<float>(v.x));
      target->push_back(static_cast<float>(v.y));
      target->push_back(static_cast<float>(v.z));
    }
    this->Cone.push_back(static_cast<float>(light.cosCutoff));
    this->Cone.push_back(static_cast<float>(light.spotExponent));
    this->Type.push_back(ShaderLightType(light.type));
  }
  int Count() const { return static_cast<int>(this->Type.size()); }
  void Set(vtkShaderProgram* program, const std::string& prefix, bool all) const
  {
    const int n = this->Count();
    if (n == 0)
    {
      return;
    }
    auto name = [&prefix](const char* field) { return prefix + field; };
    program->SetUniform3fv(name("Diffuse").c_str(), n, this->Diffuse.data());
    program->SetUniform3fv(name("Specular").c_str(), n, this->Specular.data());
    program->SetUniform3fv(name("Attenuation").c_str(), n, this->Attenuation.data());
    program->SetUniform3fv(name("Position").c_str(), n, this->Position.data());
    program->SetUniform2fv(name("Cone").c_str(), n, this->Cone.data());
    if (all)
    {
      program->SetUniform3fv(name("Axis").c_str(), n, this->Axis.data());
      program->SetUniform1iv(name("Type").c_str(), n, this->Type.data());
    }
    else if (prefix == "li_distant")
    {
      program->SetUniform3fv(name("ToLight").c_str(), n, this->ToLight.data());
    }
    else if (prefix == "li_spot")
    {
      program->SetUniform3fv(name("Axis").c_str(), n, this->Axis.data());
    }
  }
};

} // namespace

void SetPhongUniforms(vtkShaderProgram* program, PhongScene& scene, const PhongSignature& s)
{
  const PhongSceneValues& v = scene.Values();
  if (!s.Lit)
  {
    return;
  }
  SetVec3(program, "li_ambient", v.Material.ka * v.AmbientLight);
  SetVec3(program, "li_ambientLight", v.AmbientLight);
  if (!s.NeedsGeometry())
  {
    return;
  }
  program->SetUniformi("li_cameraParallel", v.Parallel ? 1 : 0);
  if (s.HasEnvironment())
  {
    SetVec3(program, "li_kr", v.Reflectivity);
    float basis[9];
    std::copy(v.EnvironmentBasis, v.EnvironmentBasis + 9, basis);
    program->SetUniformMatrix3x3("li_environmentBasis", basis); // takes float*
    scene.Environment.Activate(program);
  }
  if (!s.HasDirectLights())
  {
    return;
  }
  SetVec3(program, "li_kd", v.Material.kd);
  SetVec3(program, "li_ks", v.Material.ks);
  program->SetUniformf("li_shininess", static_cast<float>(v.Material.shininess));
  if (!s.Specialize)
  {
    Arrays all;
    for (const li::Light<double>& light : v.Lights)
    {
      all.Add(light);
    }
    program->SetUniformi("li_lightCount", all.Count());
    all.Set(program, "li_light", true);
    return;
  }
  Arrays distant, point, spot;
  for (const li::Light<double>& light : v.Lights)
  {
    (light.type == li::LightType::Distant    ? distant
        : light.type == li::LightType::Point ? point
                                             : spot)
      .Add(light);
  }
  distant.Set(program, "li_distant", false);
  point.Set(program, "li_point", false);
  spot.Set(program, "li_spot", false);
}

} // namespace vtk
} // namespace li
