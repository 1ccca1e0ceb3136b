// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongMapper.h"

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

// --- settings -------------------------------------------------------------

void vtkPhongMapper::SetShininess(double shininess)
{
  this->Core->Settings->Shininess = shininess; // a uniform: no Modified()
}

double vtkPhongMapper::GetShininess() const
{
  return this->Core->Settings->Shininess;
}

void vtkPhongMapper::SetSpecularModel(int model)
{
  const li::SpecularModel m =
    model == BLINN_PHONG ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
  if (this->Core->Settings->Specular != m)
  {
    this->Core->Settings->Specular = m;
    this->Modified();
  }
}

int vtkPhongMapper::GetSpecularModel() const
{
  return this->Core->Settings->Specular == li::SpecularModel::BlinnPhong ? BLINN_PHONG : PHONG;
}

void vtkPhongMapper::SetInterpolation(int interpolation)
{
  const bool perVertex = interpolation == PER_VERTEX;
  if (this->Core->Settings->PerVertex != perVertex)
  {
    this->Core->Settings->PerVertex = perVertex;
    this->Modified();
  }
}

int vtkPhongMapper::GetInterpolation() const
{
  return this->Core->Settings->PerVertex ? PER_VERTEX : PER_FRAGMENT;
}

void vtkPhongMapper::SetClamp(bool clamp)
{
  if (this->Core->Settings->Clamp != clamp)
  {
    this->Core->Settings->Clamp = clamp;
    this->Modified();
  }
}

bool vtkPhongMapper::GetClamp() const
{
  return this->Core->Settings->Clamp;
}

void vtkPhongMapper::SetUseGlobalAmbient(bool use)
{
  this->Core->Settings->UseGlobalAmbient = use; // a uniform: no Modified()
}

bool vtkPhongMapper::GetUseGlobalAmbient() const
{
  return this->Core->Settings->UseGlobalAmbient;
}

void vtkPhongMapper::SetGlobalAmbient(double r, double g, double b)
{
  this->Core->Settings->GlobalAmbient = glm::dvec3(r, g, b); // a uniform: no Modified()
}

void vtkPhongMapper::GetGlobalAmbient(double rgb[3]) const
{
  const glm::dvec3& g = this->Core->Settings->GlobalAmbient;
  rgb[0] = g.x;
  rgb[1] = g.y;
  rgb[2] = g.z;
}

void vtkPhongMapper::SetMaximumNumberOfLights(int count)
{
  count = std::max(1, std::min(li::vtk::PhongShaderGenerator::MaximumNumberOfLights, count));
  if (this->Core->Settings->MaximumNumberOfLights != count)
  {
    this->Core->Settings->MaximumNumberOfLights = count;
    this->Modified();
  }
}

int vtkPhongMapper::GetMaximumNumberOfLights() const
{
  return this->Core->Settings->MaximumNumberOfLights;
}

int vtkPhongMapper::GetLightLimit() const
{
  return this->Core->Statistics->LightLimit;
}

void vtkPhongMapper::SetSpecialization(bool specialize)
{
  if (this->Core->Settings->Specialize != specialize)
  {
    this->Core->Settings->Specialize = specialize;
    this->Modified();
  }
}

bool vtkPhongMapper::GetSpecialization() const
{
  return this->Core->Settings->Specialize;
}

int vtkPhongMapper::GetShaderRebuildCount() const
{
  return this->Core->Statistics->RebuildCount;
}

std::string vtkPhongMapper::GetLastFragmentShaderSource() const
{
  return this->Core->Statistics->LastFragmentSource;
}

std::string vtkPhongMapper::GetLastVertexShaderSource() const
{
  return this->Core->Statistics->LastVertexSource;
}

std::string vtkPhongMapper::GetShaderSignature() const
{
  return this->Core->Statistics->LastSignature;
}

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

  std::string error;
  const bool phongRebuild = this->Core->NeedRebuild(&cellBO, ren, actor, state, error);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
  }
  return vtkRebuild || phongRebuild;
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

void vtkPhongMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  if (auto* other = vtkPhongMapper::SafeDownCast(mapper))
  {
    *this->Core->Settings = *other->Core->Settings; // the settings, not the statistics
    this->Modified();
  }
  this->Superclass::ShallowCopy(mapper);
}

void vtkPhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const li::vtk::PhongSettings& s = *this->Core->Settings;
  os << indent << "Shininess: " << s.Shininess << "\n"
     << indent
     << "SpecularModel: " << (s.Specular == li::SpecularModel::Phong ? "Phong" : "BlinnPhong")
     << "\n"
     << indent << "Interpolation: " << (s.PerVertex ? "PerVertex" : "PerFragment") << "\n"
     << indent << "Clamp: " << s.Clamp << "\n"
     << indent << "UseGlobalAmbient: " << s.UseGlobalAmbient << "\n"
     << indent << "GlobalAmbient: (" << s.GlobalAmbient.x << ", " << s.GlobalAmbient.y << ", "
     << s.GlobalAmbient.z << ")\n"
     << indent << "Specialization: " << s.Specialize << "\n"
     << indent << "ShaderRebuildCount: " << this->Core->Statistics->RebuildCount << "\n";
}
