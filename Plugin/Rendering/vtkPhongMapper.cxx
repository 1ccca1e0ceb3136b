// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongMapper.h"

#include "PhongMapperCore.h"
#include "PhongOverrides.h"
#include "vtkPhongSettings.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLVertexBufferObject.h"

vtkStandardNewMacro(vtkPhongMapper);

vtkPhongMapper::vtkPhongMapper()
  : Settings(vtkSmartPointer<vtkPhongSettings>::New())
  , Statistics(new li::vtk::PhongStatistics)
  , Core(new li::vtk::PhongMapperCore(*this->Statistics))
{
}

vtkPhongMapper::~vtkPhongMapper() = default;

vtkPhongSettings* vtkPhongMapper::GetSettings()
{
  return this->Settings;
}

void vtkPhongMapper::SetSettings(vtkPhongSettings* settings)
{
  if (settings == this->Settings)
  {
    return;
  }
  this->Settings = settings ? settings : vtkSmartPointer<vtkPhongSettings>::New().Get();
  this->Modified();
}

void vtkPhongMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  if (auto* other = vtkPhongMapper::SafeDownCast(mapper))
  {
    this->Settings->DeepCopy(other->GetSettings());
  }
  this->Superclass::ShallowCopy(mapper);
}

int vtkPhongMapper::GetLightLimit() const
{
  return this->Statistics->LightLimit;
}

void vtkPhongMapper::GetEnvironmentTextureSize(int size[2]) const
{
  size[0] = this->Statistics->EnvironmentTextureSize[0];
  size[1] = this->Statistics->EnvironmentTextureSize[1];
}

int vtkPhongMapper::GetShaderRebuildCount() const
{
  return this->Statistics->RebuildCount;
}

std::string vtkPhongMapper::GetLastFragmentShaderSource() const
{
  return this->Statistics->LastFragmentSource;
}

std::string vtkPhongMapper::GetLastVertexShaderSource() const
{
  return this->Statistics->LastVertexSource;
}

std::string vtkPhongMapper::GetShaderSignature() const
{
  return this->Statistics->LastSignature;
}

// --- overrides --------------------------------------------------------------

void vtkPhongMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  const li::vtk::RenderInputCheck check = li::vtk::CheckRenderInputs(this->GetInput());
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
  this->Superclass::RenderPiece(ren, act);
}

bool vtkPhongMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  const bool vtkColors = this->VBOs->GetNumberOfComponents("scalarColor") != 0 ||
    (this->InterpolateScalarsBeforeMapping && this->ColorCoordinates) || this->HaveCellScalars;
  return li::vtk::PhongOverrides::GetNeedToRebuildShaders(this,
    *this->Core,
    this->Settings,
    vtkColors,
    cellBO,
    ren,
    actor,
    [&] { return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor); });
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
  li::vtk::PhongOverrides::ShadersBuilt(this, *this->Core, shaders);
}

void vtkPhongMapper::ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  li::vtk::PhongOverrides::ReplaceShaderLight(
    this, *this->Core, shaders, [&] { this->Superclass::ReplaceShaderLight(shaders, ren, actor); });
}

void vtkPhongMapper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  li::vtk::PhongOverrides::SetLightingShaderParameters(*this->Core,
    cellBO,
    [&] { this->Superclass::SetLightingShaderParameters(cellBO, ren, actor); });
}

void vtkPhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Settings:\n";
  this->Settings->PrintSelf(os, indent.GetNextIndent());
  os << indent << "ShaderRebuildCount: " << this->Statistics->RebuildCount << "\n"
     << indent << "ShaderSignature: " << this->Statistics->LastSignature << "\n";
}
