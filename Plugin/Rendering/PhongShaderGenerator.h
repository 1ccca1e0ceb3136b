// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongShaderGenerator.h
 * @brief The shader-generation unit shared by vtkPhongMapper and the helper of
 * vtkCompositePhongMapper: the scene of one frame in view coordinates, its
 * signature, the GLSL generated for that signature, and the uniforms.
 *
 * Per frame the mapper calls UpdateScene (lights and material through
 * li::vtk::ConvertLights / ConvertMaterial, the one mapping from VTK to the
 * model, then into view coordinates) and compares the returned signature
 * with the one its shader was built for: only a different signature rebuilds
 * the shader. Values (colours, intensities, positions, directions,
 * attenuation coefficients, cone angles, exponents, shininess, global
 * ambient) only change uniforms.
 *
 * Generated code, specialization on (the default):
 * - lighting off (or VTK's own passes): VTK's code, untouched;
 * - lit, no direct light: `gl_FragData[0] = ambient` (ka (G + sum La), folded on the CPU);
 * - per present light type (distant, point, spot) one loop over a uniform
 *   array of exactly that many lights; no function, uniform or call for an
 *   absent type; switched-off lights and ambient-only lights are absent;
 * - the Attenuation function and its uniforms only when some point or spot
 *   light has attenuation other than (1, 0, 0);
 * - specular code (PhongSpecular or BlinnPhongSpecular) only when ks != 0 and
 *   some light has Ls != 0;
 * - Saturate only when clamping is on;
 * - the mirror-reflection term kr E(r_v) (glsl/Environment.glsl:
 *   EnvironmentDirection, EquirectangularCoordinates or CubeMapCoordinates,
 *   BilinearLookup, the layout's EnvironmentLookup, SampleEnvironment;
 *   Reflect unless the Phong specular term brought it; the uniforms li_kr,
 *   li_environmentBasis, li_environmentSize and the sampler li_environment)
 *   only when kr != 0 in some channel, the primitive has normals and the
 *   renderer's EnvironmentTexture (else the mapper's) is an equirectangular
 *   image or a cube map. Per fragment r_v = Reflect(v, n) after the two-sided
 *   flip; per vertex E is sampled in the vertex shader for n and -n and
 *   interpolated like the light sums. kr, the frame and the image's texels
 *   are uniforms and uploads: they rebuild nothing.
 * Specialization off: one all-features loop over up to MaximumNumberOfLights
 * lights of any type (attenuation, cone and specular always evaluated); the
 * environment term as above (it needs a texture to sample).
 */
#ifndef LI_VTK_PHONG_SHADER_GENERATOR_H
#define LI_VTK_PHONG_SHADER_GENERATOR_H

#include "PhongEnvironment.h"

#include "li/PhongShading.h"

#include "vtkShader.h"       // for vtkShader::Type
#include "vtkSmartPointer.h" // for the environment texture
#include "vtkTexture.h"      // for the environment texture

#include <glm/vec3.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkDataObject;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;

namespace li
{
namespace vtk
{

/// The public settings of the Phong mappers (see vtkPhongMapper for each).
struct PhongSettings
{
  double Shininess = -1.0; ///< < 0: vtkProperty::SpecularPower
  li::SpecularModel Specular = li::SpecularModel::Phong;
  bool PerVertex = false;
  bool Clamp = true;
  bool UseGlobalAmbient = false;             ///< false: vtkRenderer::Ambient
  glm::dvec3 GlobalAmbient{ 0.0, 0.0, 0.0 }; ///< used when UseGlobalAmbient
  bool Specialize = true;
  int MaximumNumberOfLights = 64;                 ///< direct lights evaluated, in [1, 64]
  glm::dvec3 Reflectivity{ 0.0, 0.0, 0.0 };       ///< kr of the mirror-reflection term
  vtkSmartPointer<vtkTexture> EnvironmentTexture; ///< used when the renderer has none
  int MaximumEnvironmentSize = 0;                 ///< 0: the driver's limit
};

/// What decides the generated code. Two scenes with equal signatures share
/// one shader; values that are not part of it are uniforms.
struct PhongSignature
{
  bool Lit = false;        ///< our lighting replaces VTK's
  bool Specialize = true;  ///< false: the all-features shader
  bool PerVertex = false;  ///< Gouraud: sums in the vertex shader
  bool VtkColors = false;  ///< ka, kd from VTK's per-fragment colours (scalars, blocks)
  bool HaveNormals = true; ///< VTK provides normalVCVSOutput and vertexVC
  int Distant = 0;
  int Point = 0;
  int Spot = 0;
  bool Attenuation = false; ///< some positional light has attenuation != (1, 0, 0)
  bool Specular = false;    ///< ks != 0 and some Ls != 0
  li::SpecularModel Model = li::SpecularModel::Phong;
  bool Clamp = true;
  int MaxLights = 64; ///< the size of the all-features shader's uniform arrays
  EnvironmentKind Environment = EnvironmentKind::None; ///< the kr E(r_v) term

  bool operator==(const PhongSignature& o) const;
  bool operator!=(const PhongSignature& o) const { return !(*this == o); }
  /// e.g. "lit distant=2 point=0 spot=1 attenuation specular=phong clamp
  /// environment=equirectangular".
  std::string ToString() const;
};

class PhongShaderGenerator
{
public:
  /// Lights beyond this count are ignored (with an error). Lower when the
  /// driver's uniform budget is smaller (see LightLimit).
  static constexpr int MaximumNumberOfLights = 64;
  /// Uniform vectors a direct light may take (the all-features shader's 7
  /// arrays; a specialized shader needs at most 6), and those the rest of the
  /// shader may take (VTK's own uniforms, the material).
  static constexpr int UniformVectorsPerLight = 7;
  static constexpr int ReservedUniformVectors = 64;

  /**
   * The most direct lights a shader may evaluate with the current OpenGL
   * context: MaximumNumberOfLights, or fewer when the driver's
   * GL_MAX_FRAGMENT_UNIFORM_VECTORS (GL_MAX_VERTEX_UNIFORM_VECTORS for
   * per-vertex shading) leaves less room, so that no generated shader is
   * rejected. Queried once per generator, with the context current.
   */
  int LightLimit(bool perVertex);

  /**
   * Converts the renderer's lights and the actor's material for this frame
   * and returns the signature of the scene. `lit` says whether VTK would
   * light this primitive at all; `haveNormals` whether its shader has a
   * normal and a view-space position (VTK's light complexity > 0);
   * `perVertexPossible` whether a Gouraud vertex shader can be generated
   * (point normals, no geometry shader). Errors (invalid lights or
   * material) are returned in `error`, and the scene then has no direct
   * light (and a black material for a material error). The environment is
   * prepared and uploaded here when the term is on and it changed; its
   * messages go to `environmentMessages` then.
   */
  PhongSignature UpdateScene(vtkRenderer* renderer,
    vtkActor* actor,
    const PhongSettings& settings,
    bool lit,
    bool haveNormals,
    bool perVertexPossible,
    bool vtkColors,
    std::string& error,
    PhongEnvironment::Messages& environmentMessages);

  /// Replaces //VTK::Light::Dec and //VTK::Light::Impl (and the fragment
  /// normal's normalize) for `signature`. Requires signature.Lit.
  static void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*>& shaders,
    const PhongSignature& signature);

  /// Sets the uniforms of the current scene (UpdateScene) on `program`,
  /// binding the environment texture when the signature has the term.
  void SetUniforms(vtkShaderProgram* program, const PhongSignature& signature);

  /// The environment texture (bound by SetUniforms until Deactivate).
  PhongEnvironment Environment;

  /// The light and material declarations (uniforms) for `signature`.
  static std::string UniformDeclarations(const PhongSignature& signature, bool vertexStage);

private:
  std::vector<li::Light<double>> Lights; ///< view coordinates, no ambient-only lights
  li::Material<double> Material;
  glm::dvec3 AmbientLight{ 0.0 }; ///< G + sum La
  bool Parallel = false;
  glm::dvec3 Reflectivity{ 0.0 };
  float EnvironmentBasis[9] = {};  ///< li_environmentBasis, column-major
  int FragmentUniformVectors = -1; ///< the driver's limits, -1 until queried
  int VertexUniformVectors = -1;
};

/// What the mapper knows about the primitive being drawn (see LitState).
struct PhongPrimitiveState
{
  bool Lit = false;               ///< VTK would light it and no VTK pass overrides lighting
  bool HaveNormals = false;       ///< VTK's light complexity > 0 (normal, vertexVC in the shader)
  bool PerVertexPossible = false; ///< point normals and no geometry shader
  bool VtkColors = false;         ///< colours come per fragment from VTK (scalars, blocks)
};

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

/// Rebuild count and last sources, shared by all helpers of a composite mapper.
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
 * The state and the override bodies common to vtkPhongMapper and the
 * composite helper: the settings (shared with the composite parent), the
 * generator, and the signature each primitive's shader was built for.
 */
class PhongMapperCore
{
public:
  PhongMapperCore();

  std::shared_ptr<PhongSettings> Settings;
  std::shared_ptr<PhongStatistics> Statistics;

  /// GetNeedToRebuildShaders: converts the scene, true when the signature
  /// differs from the one `primitive`'s shader was built for. Reports new
  /// errors through `errorOut` (empty when none or unchanged), and the
  /// environment's warning when it was prepared through `warningOut`.
  bool NeedRebuild(const void* primitive,
    vtkRenderer* renderer,
    vtkActor* actor,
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
  void Finish() { this->Generator.Environment.Deactivate(); }

  /// ReleaseGraphicsResources: the environment texture.
  void ReleaseGraphicsResources(vtkWindow* window)
  {
    this->Generator.Environment.ReleaseGraphicsResources(window);
  }

private:
  PhongShaderGenerator Generator;
  std::map<const void*, PhongSignature> Current; ///< this frame's signature per primitive
  std::map<const void*, PhongSignature> Built;   ///< the signature of the built shader
};

} // namespace vtk
} // namespace li

#endif
