// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongMapperCore.h
 * @brief What the Phong mappers (vtkPhongMapper and the helpers of
 * vtkCompositePhongMapper) do per primitive: the signature each primitive's
 * shader was built for, the rebuild decision, the input checks, and VTK's
 * rule for "is this primitive lit". Not installed.
 */
#ifndef LI_VTK_PHONG_MAPPER_CORE_H
#define LI_VTK_PHONG_MAPPER_CORE_H

#include "PhongScene.h"
#include "PhongShaderSource.h"

#include "vtkShader.h" // for vtkShader::Type

#include <map>
#include <string>

class vtkActor;
class vtkDataObject;
class vtkPhongSettings;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

namespace li
{
namespace vtk
{

/**
 * VTK's rule for "is this primitive lit" (vtkOpenGLPolyDataMapper::
 * GetNeedToRebuildShaders): surfaces always, points and lines only with point
 * normals and non-flat interpolation, spheres and tubes always; never with
 * vtkProperty::Lighting off, with PBR interpolation or under
 * vtkLightingMapPass (those keep VTK's code).
 */
bool IsLitByVtk(vtkActor* actor,
  bool trianglesOrStrips,
  bool havePointNormals,
  bool drawingTubesOrSpheres);

/// Whether the bound draw framebuffer's first colour buffer is floating
/// point (an HDR pass: tone mapping, SSAO), with the context current.
bool DrawingIntoFloatTarget();

/**
 * What a mapper must not draw: a point-normals array with fewer or more
 * tuples than the points (VTK would read past its end), or with other than 3
 * components. Returns the problem, naming the array, or an empty string.
 */
std::string CheckRenderInput(vtkPolyData* input);

/// True when the bounds of `input` are not finite (an Inf coordinate; VTK's
/// bounds skip NaN). VTK's automatic VBO shift and scale then misplace every
/// vertex, so the mappers disable it for such inputs.
bool HasInfiniteBounds(vtkPolyData* input);

/// CheckRenderInput and HasInfiniteBounds over a mapper's input: a polydata,
/// or every polydata block of a composite dataset (the problem then names
/// the first bad block).
struct RenderInputCheck
{
  std::string Problem;         ///< empty: drawable
  bool InfiniteBounds = false; ///< disable VBO shift and scale
};
RenderInputCheck CheckRenderInputs(vtkDataObject* input);

/// Rebuild count and last sources, shared by all helpers of a composite mapper.
struct PhongStatistics
{
  int RebuildCount = 0;
  std::string LastFragmentSource;
  std::string LastVertexSource;
  std::string LastSignature;
  std::string LastError;
  std::string LastInputError;               ///< of CheckRenderInputs, reported once
  int LightLimit = 0;                       ///< of the last generated shader
  int EnvironmentTextureSize[2] = { 0, 0 }; ///< of the last uploaded environment

  /// Remembers `problem`; true when it is new and not empty (to be reported).
  bool NewInputError(const std::string& problem)
  {
    const bool changed = problem != this->LastInputError;
    this->LastInputError = problem;
    return changed && !problem.empty();
  }
};

/**
 * The per-primitive state of one mapper (or composite helper): its scene,
 * and the signature each primitive's shader was built for. The statistics
 * are the mapper's (a composite mapper's helpers share them).
 */
class PhongMapperCore
{
public:
  explicit PhongMapperCore(PhongStatistics& statistics)
    : Statistics(&statistics)
  {
  }

  /// GetNeedToRebuildShaders: converts the scene, true when the signature
  /// differs from the one `primitive`'s shader was built for. Reports new
  /// errors through `errorOut` (empty when none or unchanged), and the
  /// environment's warning when it was prepared through `warningOut`.
  bool NeedRebuild(const void* primitive,
    vtkRenderer* renderer,
    vtkActor* actor,
    vtkPhongSettings* settings,
    const PhongPrimitiveState& state,
    std::string& errorOut,
    std::string& warningOut);

  /// ReplaceShaderLight: true when this class replaced the lighting code
  /// (false: let VTK do it).
  bool ReplaceShaderLight(const void* primitive, std::map<vtkShader::Type, vtkShader*>& shaders);

  /// After ReplaceShaderValues: counts the rebuild, keeps the sources.
  void ShadersBuilt(const void* primitive, std::map<vtkShader::Type, vtkShader*>& shaders);

  /// SetLightingShaderParameters: true when this class set the uniforms.
  bool SetUniforms(const void* primitive, vtkShaderProgram* program);

  /// RenderPieceFinish: unbinds the environment texture.
  void Finish() { this->Scene.Environment.Deactivate(); }

  /// ReleaseGraphicsResources: the environment texture.
  void ReleaseGraphicsResources(vtkWindow* window)
  {
    this->Scene.Environment.ReleaseGraphicsResources(window);
  }

  /// Whether the normals of `primitive`'s shader were requested for the
  /// environment alone (no light on: VTK's light complexity 0), so that the
  /// mapper restores VTK's value before VTK compares it again.
  bool& NormalsForEnvironment(const void* primitive) { return this->EnvironmentNormals[primitive]; }

private:
  PhongStatistics* Statistics;
  PhongScene Scene;
  std::map<const void*, PhongSignature> Current; ///< this frame's signature per primitive
  std::map<const void*, PhongSignature> Built;   ///< the signature of the built shader
  std::map<const void*, bool> EnvironmentNormals;
};

} // namespace vtk
} // namespace li

#endif
