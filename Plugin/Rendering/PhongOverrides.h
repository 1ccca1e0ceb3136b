// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongOverrides.h
 * @brief The bodies of the vtkOpenGLPolyDataMapper overrides that replace
 * VTK's lighting, written once for every mapper that draws with the model:
 * vtkPhongMapper, and the helper (VTK 9.2: a vtkCompositeMapperHelper2) or
 * delegate (VTK 9.3 and later: a vtkOpenGLBatchedPolyDataMapper) of
 * vtkCompositePhongMapper. Each such class declares PhongOverrides a friend
 * and forwards its overrides here with its PhongMapperCore and the settings
 * it reads. Not installed.
 */
#ifndef LI_VTK_PHONG_OVERRIDES_H
#define LI_VTK_PHONG_OVERRIDES_H

#include "PhongMapperCore.h"
#include "PhongScene.h"

#include "vtkActor.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShaderProperty.h"

#include <map>
#include <string>

class vtkPhongSettings;
class vtkRenderer;

namespace li
{
namespace vtk
{

struct PhongOverrides
{
  /**
   * GetNeedToRebuildShaders of `mapper`. `superclass()` calls the
   * superclass's GetNeedToRebuildShaders, which updates the primitive's light
   * complexity. With no light on VTK gives a shader no normals (complexity
   * 0); when the mirror-reflection term wants them the complexity is raised
   * to 1 (VTK then computes the normal and vertexVC as for one light) and
   * restored before VTK compares it again, so that VTK sees no change.
   * `vtkColors`: ka and kd come from VTK's per-fragment colours.
   */
  template<typename Mapper, typename Superclass>
  static bool GetNeedToRebuildShaders(Mapper* mapper,
    PhongMapperCore& core,
    vtkPhongSettings* settings,
    bool vtkColors,
    vtkOpenGLHelper& cellBO,
    vtkRenderer* ren,
    vtkActor* actor,
    Superclass&& superclass)
  {
    int& complexity = mapper->PrimitiveInfo[&cellBO].LastLightComplexity;
    bool& environmentNormals = core.NormalsForEnvironment(&cellBO);
    if (environmentNormals)
    {
      complexity = 0; // VTK's own value
    }
    const bool vtkRebuild = superclass();

    PhongPrimitiveState state;
    const bool tubesOrSpheres = mapper->DrawingTubesOrSpheres(cellBO, actor);
    state.Lit = IsLitByVtk(actor,
      cellBO.PrimitiveType == Mapper::PrimitiveTris ||
        cellBO.PrimitiveType == Mapper::PrimitiveTriStrips,
      mapper->CurrentInput->GetPointData()->GetNormals() != nullptr,
      tubesOrSpheres);
    environmentNormals = state.Lit && complexity == 0 && WantsEnvironment(ren, settings);
    if (environmentNormals)
    {
      complexity = 1;
    }
    state.HaveNormals = complexity > 0;
    state.PerVertexPossible = mapper->VBOs->GetNumberOfComponents("normalMC") == 3 &&
      !tubesOrSpheres && !mapper->DrawingEdges(ren, actor) && !mapper->HaveWideLines(ren, actor) &&
      !actor->GetShaderProperty()->HasGeometryShaderCode();
    state.VtkColors = vtkColors;
    state.FloatTarget = DrawingIntoFloatTarget();
    state.Translucent = actor->IsRenderingTranslucentPolygonalGeometry();

    std::string error, warning;
    const bool phongRebuild =
      core.NeedRebuild(&cellBO, ren, actor, settings, state, error, warning);
    if (!error.empty())
    {
      vtkErrorWithObjectMacro(mapper, << error);
    }
    if (!warning.empty())
    {
      vtkWarningWithObjectMacro(mapper, << warning);
    }
    return vtkRebuild || phongRebuild;
  }

  /// ReplaceShaderLight of `mapper`: ours when the primitive is lit, else
  /// `superclass()`.
  template<typename Mapper, typename Superclass>
  static void ReplaceShaderLight(Mapper* mapper,
    PhongMapperCore& core,
    std::map<vtkShader::Type, vtkShader*>& shaders,
    Superclass&& superclass)
  {
    if (!core.ReplaceShaderLight(mapper->LastBoundBO, shaders))
    {
      superclass();
    }
  }

  /// After the superclass's ReplaceShaderValues: counts the rebuild.
  template<typename Mapper>
  static void ShadersBuilt(Mapper* mapper,
    PhongMapperCore& core,
    std::map<vtkShader::Type, vtkShader*>& shaders)
  {
    core.ShadersBuilt(mapper->LastBoundBO, shaders);
  }

  /// SetLightingShaderParameters: our uniforms when the primitive is lit,
  /// else `superclass()`.
  template<typename Superclass>
  static void SetLightingShaderParameters(PhongMapperCore& core,
    vtkOpenGLHelper& cellBO,
    Superclass&& superclass)
  {
    if (!core.SetUniforms(&cellBO, cellBO.Program))
    {
      superclass();
    }
  }
};

} // namespace vtk
} // namespace li

#endif
