// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCompositePhongMapper.h"

#include "PhongShaderGenerator.h"

// vtkCompositeMapperHelper2.h uses vtkHardwareSelector and OpenGL types
// without including their headers (VTK 9.2): include them first.
#include "vtkHardwareSelector.h"
#include "vtk_glew.h"

#include "vtkActor.h"
#include "vtkCompositeMapperHelper2.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"

#include <algorithm>

namespace
{
/// The helper: a vtkCompositeMapperHelper2 (itself a vtkOpenGLPolyDataMapper)
/// with vtkPhongMapper's overrides, through the shared PhongMapperCore.
class vtkCompositePhongMapperHelper : public vtkCompositeMapperHelper2
{
public:
  static vtkCompositePhongMapperHelper* New();
  vtkTypeMacro(vtkCompositePhongMapperHelper, vtkCompositeMapperHelper2);

  void Share(const std::shared_ptr<li::vtk::PhongSettings>& settings,
    const std::shared_ptr<li::vtk::PhongStatistics>& statistics)
  {
    this->Core.Settings = settings;
    this->Core.Statistics = statistics;
  }

protected:
  vtkCompositePhongMapperHelper() = default;
  ~vtkCompositePhongMapperHelper() override = default;

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void SetLightingShaderParameters(vtkOpenGLHelper& cellBO,
    vtkRenderer* ren,
    vtkActor* act) override;

  li::vtk::PhongMapperCore Core;

private:
  vtkCompositePhongMapperHelper(const vtkCompositePhongMapperHelper&) = delete;
  void operator=(const vtkCompositePhongMapperHelper&) = delete;
};

vtkStandardNewMacro(vtkCompositePhongMapperHelper);

// --- overrides --------------------------------------------------------------

bool vtkCompositePhongMapperHelper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  // First: the superclass updates the primitive's light complexity.
  const bool vtkRebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);

  li::vtk::PhongPrimitiveState state;
  const bool tubesOrSpheres = this->DrawingTubesOrSpheres(cellBO, actor);
  state.Lit = li::vtk::IsLitByVtk(actor,
    cellBO.PrimitiveType == PrimitiveTris || cellBO.PrimitiveType == PrimitiveTriStrips,
    this->CurrentInput->GetPointData()->GetNormals() != nullptr,
    tubesOrSpheres);
  state.HaveNormals = this->PrimitiveInfo[&cellBO].LastLightComplexity > 0;
  state.PerVertexPossible = this->VBOs->GetNumberOfComponents("normalMC") == 3 && !tubesOrSpheres &&
    !this->DrawingEdges(ren, actor) && !this->HaveWideLines(ren, actor) &&
    !actor->GetShaderProperty()->HasGeometryShaderCode();
  state.VtkColors = true; // blocks may override the colour

  std::string error;
  const bool phongRebuild = this->Core.NeedRebuild(&cellBO, ren, actor, state, error);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
  }
  return vtkRebuild || phongRebuild;
}

void vtkCompositePhongMapperHelper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
  this->Core.ShadersBuilt(this->LastBoundBO, shaders);
}

void vtkCompositePhongMapperHelper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  if (!this->Core.ReplaceShaderLight(this->LastBoundBO, shaders))
  {
    this->Superclass::ReplaceShaderLight(shaders, ren, actor);
  }
}

void vtkCompositePhongMapperHelper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  if (!this->Core.SetUniforms(&cellBO, cellBO.Program))
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, actor);
  }
}

} // namespace

vtkStandardNewMacro(vtkCompositePhongMapper);

vtkCompositePhongMapper::vtkCompositePhongMapper()
  : Settings(std::make_shared<li::vtk::PhongSettings>())
  , Statistics(std::make_shared<li::vtk::PhongStatistics>())
{
}

vtkCompositePhongMapper::~vtkCompositePhongMapper() = default;

vtkCompositeMapperHelper2* vtkCompositePhongMapper::CreateHelper()
{
  vtkCompositePhongMapperHelper* helper = vtkCompositePhongMapperHelper::New();
  helper->Share(this->Settings, this->Statistics);
  return helper;
}

void vtkCompositePhongMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  const li::vtk::RenderInputCheck check =
    li::vtk::CheckRenderInputs(this->GetInputDataObject(0, 0));
  if (this->Statistics->NewInputError(check.Problem))
  {
    vtkErrorMacro(<< check.Problem);
  }
  if (!check.Problem.empty())
  {
    return;
  }
  if (check.InfiniteBounds &&
    this->GetVBOShiftScaleMethod() != vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE)
  {
    this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  }
  this->Superclass::Render(ren, act);
}

// --- settings -------------------------------------------------------------

void vtkCompositePhongMapper::SetShininess(double shininess)
{
  this->Settings->Shininess = shininess; // a uniform: no Modified()
}

double vtkCompositePhongMapper::GetShininess() const
{
  return this->Settings->Shininess;
}

void vtkCompositePhongMapper::SetSpecularModel(int model)
{
  const li::SpecularModel m =
    model == BLINN_PHONG ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
  if (this->Settings->Specular != m)
  {
    this->Settings->Specular = m;
    this->Modified();
  }
}

int vtkCompositePhongMapper::GetSpecularModel() const
{
  return this->Settings->Specular == li::SpecularModel::BlinnPhong ? BLINN_PHONG : PHONG;
}

void vtkCompositePhongMapper::SetInterpolation(int interpolation)
{
  const bool perVertex = interpolation == PER_VERTEX;
  if (this->Settings->PerVertex != perVertex)
  {
    this->Settings->PerVertex = perVertex;
    this->Modified();
  }
}

int vtkCompositePhongMapper::GetInterpolation() const
{
  return this->Settings->PerVertex ? PER_VERTEX : PER_FRAGMENT;
}

void vtkCompositePhongMapper::SetClamp(bool clamp)
{
  if (this->Settings->Clamp != clamp)
  {
    this->Settings->Clamp = clamp;
    this->Modified();
  }
}

bool vtkCompositePhongMapper::GetClamp() const
{
  return this->Settings->Clamp;
}

void vtkCompositePhongMapper::SetUseGlobalAmbient(bool use)
{
  this->Settings->UseGlobalAmbient = use; // a uniform: no Modified()
}

bool vtkCompositePhongMapper::GetUseGlobalAmbient() const
{
  return this->Settings->UseGlobalAmbient;
}

void vtkCompositePhongMapper::SetGlobalAmbient(double r, double g, double b)
{
  this->Settings->GlobalAmbient = glm::dvec3(r, g, b); // a uniform: no Modified()
}

void vtkCompositePhongMapper::GetGlobalAmbient(double rgb[3]) const
{
  const glm::dvec3& g = this->Settings->GlobalAmbient;
  rgb[0] = g.x;
  rgb[1] = g.y;
  rgb[2] = g.z;
}

void vtkCompositePhongMapper::SetMaximumNumberOfLights(int count)
{
  count = std::max(1, std::min(li::vtk::PhongShaderGenerator::MaximumNumberOfLights, count));
  if (this->Settings->MaximumNumberOfLights != count)
  {
    this->Settings->MaximumNumberOfLights = count;
    this->Modified();
  }
}

int vtkCompositePhongMapper::GetMaximumNumberOfLights() const
{
  return this->Settings->MaximumNumberOfLights;
}

int vtkCompositePhongMapper::GetLightLimit() const
{
  return this->Statistics->LightLimit;
}

void vtkCompositePhongMapper::SetSpecialization(bool specialize)
{
  if (this->Settings->Specialize != specialize)
  {
    this->Settings->Specialize = specialize;
    this->Modified();
  }
}

bool vtkCompositePhongMapper::GetSpecialization() const
{
  return this->Settings->Specialize;
}

int vtkCompositePhongMapper::GetShaderRebuildCount() const
{
  return this->Statistics->RebuildCount;
}

std::string vtkCompositePhongMapper::GetLastFragmentShaderSource() const
{
  return this->Statistics->LastFragmentSource;
}

std::string vtkCompositePhongMapper::GetLastVertexShaderSource() const
{
  return this->Statistics->LastVertexSource;
}

std::string vtkCompositePhongMapper::GetShaderSignature() const
{
  return this->Statistics->LastSignature;
}

void vtkCompositePhongMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  if (auto* other = vtkCompositePhongMapper::SafeDownCast(mapper))
  {
    *this->Settings = *other->Settings; // the settings, not the statistics
    this->Modified();
  }
  this->Superclass::ShallowCopy(mapper);
}

void vtkCompositePhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const li::vtk::PhongSettings& s = *this->Settings;
  os << indent << "Shininess: " << s.Shininess << "\n"
     << indent
     << "SpecularModel: " << (s.Specular == li::SpecularModel::Phong ? "Phong" : "BlinnPhong")
     << "\n"
     << indent << "Interpolation: " << (s.PerVertex ? "PerVertex" : "PerFragment") << "\n"
     << indent << "Clamp: " << s.Clamp << "\n"
     << indent << "UseGlobalAmbient: " << s.UseGlobalAmbient << "\n"
     << indent << "Specialization: " << s.Specialize << "\n"
     << indent << "ShaderRebuildCount: " << this->Statistics->RebuildCount << "\n";
}
