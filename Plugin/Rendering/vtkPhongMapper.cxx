// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongMapper.h"

#include "PhongMapperSettings.h"
#include "PhongShaderGenerator.h"

#include "vtkActor.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkPhongMapper);

vtkPhongMapper::vtkPhongMapper()
  : Core(new li::vtk::PhongMapperCore)
{
}

vtkPhongMapper::~vtkPhongMapper() = default;

LI_DEFINE_PHONG_MAPPER_SETTINGS(vtkPhongMapper, Core->Settings, Core->Statistics)

// --- overrides --------------------------------------------------------------

void vtkPhongMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  const li::vtk::RenderInputCheck check = li::vtk::CheckRenderInputs(this->GetInput());
  if (this->Core->Statistics->NewInputError(check.Problem))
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
  this->Superclass::RenderPiece(ren, act);
}

bool vtkPhongMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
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
  state.VtkColors = this->VBOs->GetNumberOfComponents("scalarColor") != 0 ||
    (this->InterpolateScalarsBeforeMapping && this->ColorCoordinates) || this->HaveCellScalars;

  std::string error, warning;
  const bool phongRebuild = this->Core->NeedRebuild(&cellBO, ren, actor, state, error, warning);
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

void vtkPhongMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  this->Core->Finish();
  this->Superclass::RenderPieceFinish(ren, actor);
}

void vtkPhongMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Core->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkPhongMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
  this->Core->ShadersBuilt(this->LastBoundBO, shaders);
}

void vtkPhongMapper::ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  if (!this->Core->ReplaceShaderLight(this->LastBoundBO, shaders))
  {
    this->Superclass::ReplaceShaderLight(shaders, ren, actor);
  }
}

void vtkPhongMapper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  if (!this->Core->SetUniforms(&cellBO, cellBO.Program))
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, actor);
  }
}

void vtkPhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  li::vtk::PrintPhongSettings(os, indent, *this->Core->Settings, *this->Core->Statistics);
}
