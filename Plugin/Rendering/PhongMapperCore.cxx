// SPDX-License-Identifier: BSD-3-Clause
#include "PhongMapperCore.h"

#include "PhongUniforms.h"

#include "vtk_glew.h"

#include "vtkActor.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkLightingMapPass.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"

#include <cmath>

namespace li
{
namespace vtk
{

bool IsLitByVtk(vtkActor* actor,
  bool trianglesOrStrips,
  bool havePointNormals,
  bool drawingTubesOrSpheres)
{
  vtkProperty* property = actor->GetProperty();
  if (!property->GetLighting() || property->GetInterpolation() == VTK_PBR)
  {
    return false;
  }
  vtkInformation* info = actor->GetPropertyKeys();
  if (info &&
    (info->Has(vtkLightingMapPass::RENDER_NORMALS()) ||
      info->Has(vtkLightingMapPass::RENDER_LUMINANCE())))
  {
    return false;
  }
  bool need = false;
  if (property->GetRepresentation() == VTK_POINTS)
  {
    need = property->GetInterpolation() != VTK_FLAT && havePointNormals;
  }
  else
  {
    need = trianglesOrStrips || (property->GetInterpolation() != VTK_FLAT && havePointNormals);
  }
  return need || drawingTubesOrSpheres;
}

bool DrawingIntoFloatTarget()
{
  GLint framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  GLint buffer = GL_NONE;
  glGetIntegerv(GL_DRAW_BUFFER0, &buffer);
  if (buffer == GL_NONE)
  {
    return false;
  }
  if (framebuffer == 0)
  {
    // The default framebuffer names its buffers FRONT_LEFT, BACK_LEFT, ...
    buffer = buffer == GL_BACK ? GL_BACK_LEFT : buffer == GL_FRONT ? GL_FRONT_LEFT : buffer;
  }
  GLint type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER,
    static_cast<GLenum>(buffer),
    GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
    &type);
  return type == GL_FLOAT;
}

bool PhongMapperCore::NeedRebuild(const void* primitive,
  vtkRenderer* renderer,
  vtkActor* actor,
  vtkPhongSettings* settings,
  const PhongPrimitiveState& state,
  std::string& errorOut,
  std::string& warningOut)
{
  std::string error;
  PhongEnvironment::Messages environment;
  const PhongSignature now =
    this->Scene.Update(renderer, actor, settings, state, error, environment);
  errorOut.clear();
  if (error != this->Statistics->LastError)
  {
    this->Statistics->LastError = error;
    errorOut = error;
  }
  if (!environment.Error.empty()) // reported when the texture is prepared
  {
    errorOut += std::string(errorOut.empty() ? "" : "; ") + environment.Error;
  }
  warningOut = environment.Warning;
  if (now.Environment != EnvironmentKind::None)
  {
    this->Statistics->EnvironmentTextureSize[0] = this->Scene.Environment.UploadedWidth();
    this->Statistics->EnvironmentTextureSize[1] = this->Scene.Environment.UploadedHeight();
  }
  this->Current[primitive] = now;
  const auto built = this->Built.find(primitive);
  return built == this->Built.end() || built->second != now;
}

bool PhongMapperCore::ReplaceShaderLight(const void* primitive,
  std::map<vtkShader::Type, vtkShader*>& shaders)
{
  const PhongSignature& s = this->Current[primitive];
  if (!s.Lit)
  {
    return false;
  }
  li::vtk::ReplaceShaderLight(shaders, s);
  return true;
}

void PhongMapperCore::ShadersBuilt(const void* primitive,
  std::map<vtkShader::Type, vtkShader*>& shaders)
{
  const PhongSignature& s = this->Current[primitive];
  this->Built[primitive] = s;
  ++this->Statistics->RebuildCount;
  this->Statistics->LastFragmentSource = shaders[vtkShader::Fragment]->GetSource();
  this->Statistics->LastVertexSource = shaders[vtkShader::Vertex]->GetSource();
  this->Statistics->LastSignature = s.ToString();
  this->Statistics->LightLimit = s.MaxLights;
}

bool PhongMapperCore::SetUniforms(const void* primitive, vtkShaderProgram* program)
{
  const PhongSignature& s = this->Current[primitive];
  if (!s.Lit)
  {
    return false;
  }
  SetPhongUniforms(program, this->Scene, s);
  return true;
}

std::string CheckRenderInput(vtkPolyData* input)
{
  if (!input)
  {
    return {};
  }
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  if (!normals)
  {
    return {};
  }
  const std::string name = normals->GetName() ? normals->GetName() : "";
  if (normals->GetNumberOfComponents() != 3)
  {
    return "the point normals array \"" + name + "\" has " +
      std::to_string(normals->GetNumberOfComponents()) + " components, not 3; nothing drawn";
  }
  if (normals->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return "the point normals array \"" + name + "\" has " +
      std::to_string(normals->GetNumberOfTuples()) + " tuples, the input has " +
      std::to_string(input->GetNumberOfPoints()) + " points; nothing drawn";
  }
  return {};
}

bool HasInfiniteBounds(vtkPolyData* input)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  const double* b = input->GetBounds();
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(b[i]))
    {
      return true;
    }
  }
  return false;
}

RenderInputCheck CheckRenderInputs(vtkDataObject* input)
{
  RenderInputCheck check;
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    auto* poly = vtkPolyData::SafeDownCast(input);
    check.Problem = CheckRenderInput(poly);
    check.InfiniteBounds = HasInfiniteBounds(poly);
    return check;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal() && check.Problem.empty(); it->GoToNextItem())
  {
    auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    const std::string problem = CheckRenderInput(poly);
    if (!problem.empty()) // the first bad block is reported
    {
      check.Problem = "block " + std::to_string(it->GetCurrentFlatIndex()) + ": " + problem;
    }
    check.InfiniteBounds = check.InfiniteBounds || HasInfiniteBounds(poly);
  }
  return check;
}

} // namespace vtk
} // namespace li
