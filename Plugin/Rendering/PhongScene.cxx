// SPDX-License-Identifier: BSD-3-Clause
#include "PhongScene.h"

#include "EnvironmentInput.h"
#include "PhongMapping.h"
#include "vtkPhongSettings.h"

#include "vtk_glew.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

#include <algorithm>

namespace li
{
namespace vtk
{

int PhongScene::LightLimit(bool perVertex)
{
  if (this->FragmentUniformVectors < 0)
  {
    GLint fragment = 0, vertex = 0;
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &fragment);
    glGetIntegerv(GL_MAX_VERTEX_UNIFORM_VECTORS, &vertex);
    this->FragmentUniformVectors = fragment;
    this->VertexUniformVectors = vertex;
  }
  const int budget = perVertex ? this->VertexUniformVectors : this->FragmentUniformVectors;
  const int fit = (budget - ReservedUniformVectors) / UniformVectorsPerLight;
  return std::max(1, std::min(MaximumNumberOfLights, fit));
}

PhongSignature PhongScene::Update(vtkRenderer* renderer,
  vtkActor* actor,
  vtkPhongSettings* settings,
  const PhongPrimitiveState& state,
  std::string& error,
  PhongEnvironment::Messages& environmentMessages)
{
  PhongSignature s;
  s.Lit = state.Lit;
  if (!state.Lit)
  {
    return s;
  }
  const bool haveNormals = state.HaveNormals;
  const bool perVertex = settings->GetInterpolation() == vtkPhongSettings::PER_VERTEX;
  const bool perVertexPossible = state.PerVertexPossible;
  s.Specialize = settings->GetSpecialization();
  s.Model = settings->GetSpecularModel() == vtkPhongSettings::BLINN_PHONG
    ? li::SpecularModel::BlinnPhong
    : li::SpecularModel::Phong;
  // Automatic: the clamp is what an 8-bit target does anyway to an opaque
  // fragment; a float target (an HDR pass) and a translucent fragment (which
  // depth peeling multiplies by its opacity in the shader, before the 8-bit
  // write) get the unclamped colour, as from VTK's own lighting.
  s.Clamp = settings->GetClamp() == vtkPhongSettings::CLAMP_ON ||
    (settings->GetClamp() == vtkPhongSettings::CLAMP_AUTOMATIC && !state.FloatTarget &&
      !state.Translucent);
  s.VtkColors = state.VtkColors;
  s.HaveNormals = haveNormals;
  PhongSceneValues& v = this->Current;

  vtkCamera* camera = renderer->GetActiveCamera();
  v.Parallel = camera->GetParallelProjection() != 0;
  std::vector<li::Light<double>> world;
  std::string why;
  if (!ConvertLights(renderer->GetLights(), camera, world, why))
  {
    error = "lights ignored: " + why;
    world.clear();
  }
  if (!ConvertMaterial(actor->GetProperty(), settings->GetShininess(), v.Material, why))
  {
    error += std::string(error.empty() ? "" : "; ") + "material is black: " + why;
    v.Material.ka = v.Material.kd = v.Material.ks = glm::dvec3(0.0);
    v.Material.shininess = 1.0;
  }
  v.AmbientLight = settings->GetUseGlobalAmbient() ? glm::dvec3(settings->GetGlobalAmbient()[0],
                                                       settings->GetGlobalAmbient()[1],
                                                       settings->GetGlobalAmbient()[2])
                                                   : GlobalAmbient(renderer);

  // World to view coordinates (rigid: VTK's view transform).
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  auto point = [view](const glm::dvec3& p)
  {
    const double in[4] = { p.x, p.y, p.z, 1.0 };
    double out[4];
    view->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]);
  };
  auto vector = [view](const glm::dvec3& d)
  {
    const double in[4] = { d.x, d.y, d.z, 0.0 };
    double out[4];
    view->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]);
  };

  v.Lights.clear();
  bool anySpecularLight = false;
  int ignored = 0;
  s.MaxLights = std::min(
    settings->GetMaximumNumberOfLights(), this->LightLimit(perVertex && perVertexPossible));
  for (const li::Light<double>& light : world)
  {
    v.AmbientLight += light.ambient;
    if (light.type == li::LightType::Ambient || !haveNormals)
    {
      continue; // folded into the ambient constant; no code
    }
    if (static_cast<int>(v.Lights.size()) >= s.MaxLights)
    {
      ++ignored;
      continue;
    }
    li::Light<double> inView = light;
    inView.position = point(light.position);
    inView.toLight = vector(light.toLight);
    inView.spotAxis = vector(light.spotAxis);
    v.Lights.push_back(inView);
    anySpecularLight = anySpecularLight || li::MaxAbs(light.specular) > 0.0;
    switch (light.type)
    {
      case li::LightType::Distant:
        ++s.Distant;
        break;
      case li::LightType::Point:
        ++s.Point;
        break;
      case li::LightType::Spot:
        ++s.Spot;
        break;
      case li::LightType::Ambient:
        break;
    }
    if (light.type != li::LightType::Distant && light.attenuation != glm::dvec3(1.0, 0.0, 0.0))
    {
      s.Attenuation = true;
    }
  }
  if (ignored > 0)
  {
    error += std::string(error.empty() ? "" : "; ") + std::to_string(ignored) +
      " lights beyond the maximum of " + std::to_string(s.MaxLights) + " ignored";
  }
  s.Specular = anySpecularLight && li::MaxAbs(v.Material.ks) > 0.0;

  // The mirror-reflection term: prepared only when it is on.
  v.Reflectivity = glm::dvec3(
    settings->GetReflectivity()[0], settings->GetReflectivity()[1], settings->GetReflectivity()[2]);
  if (!IsFinite(v.Reflectivity) ||
    std::min({ v.Reflectivity.x, v.Reflectivity.y, v.Reflectivity.z }) < 0.0)
  {
    error += std::string(error.empty() ? "" : "; ") +
      "Reflectivity must be finite and non-negative; the reflection is off";
    v.Reflectivity = glm::dvec3(0.0);
  }
  if (haveNormals && li::MaxAbs(v.Reflectivity) > 0.0)
  {
    vtkTexture* texture = renderer->GetEnvironmentTexture() ? renderer->GetEnvironmentTexture()
                                                            : settings->GetEnvironmentTexture();
    s.Environment = this->Environment.Update(texture,
      vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()),
      settings->GetMaximumEnvironmentSize(),
      environmentMessages);
  }
  if (s.Environment != EnvironmentKind::None)
  {
    li::EnvironmentFrame<double> frame;
    std::string why;
    if (RendererEnvironmentFrame(renderer, frame, why))
    {
      li::vtk::EnvironmentBasis(frame, &view->Element[0][0], v.EnvironmentBasis);
    }
    else
    {
      error += std::string(error.empty() ? "" : "; ") + "the reflection is off: " + why;
      s.Environment = EnvironmentKind::None;
    }
  }
  s.PerVertex =
    perVertex && perVertexPossible && (!v.Lights.empty() || s.Environment != EnvironmentKind::None);
  if (!s.Specialize)
  {
    // One shader for every scene: only the settings are part of the signature.
    s.Distant = s.Point = s.Spot = 0;
    s.Attenuation = s.Specular = true;
    s.PerVertex = perVertex && perVertexPossible && haveNormals;
  }
  return s;
}

bool WantsEnvironment(vtkRenderer* renderer, vtkPhongSettings* settings)
{
  const double* kr = settings->GetReflectivity();
  if (!(kr[0] != 0.0 || kr[1] != 0.0 || kr[2] != 0.0))
  {
    return false;
  }
  return renderer->GetEnvironmentTexture() != nullptr ||
    settings->GetEnvironmentTexture() != nullptr;
}

} // namespace vtk
} // namespace li
