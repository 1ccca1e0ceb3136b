// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCompositePhongMapper.h"

#include "PhongMapperSettings.h"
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
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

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

  std::string error, warning;
  const bool phongRebuild = this->Core.NeedRebuild(&cellBO, ren, actor, state, error, warning);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  return vtkRebuild || phongRebuild;
}

void vtkCompositePhongMapperHelper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  this->Core.Finish();
  this->Superclass::RenderPieceFinish(ren, actor);
}

void vtkCompositePhongMapperHelper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Core.ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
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

LI_DEFINE_PHONG_MAPPER_SETTINGS(vtkCompositePhongMapper, Settings, Statistics)

void vtkCompositePhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  li::vtk::PrintPhongSettings(os, indent, *this->Settings, *this->Statistics);
}
