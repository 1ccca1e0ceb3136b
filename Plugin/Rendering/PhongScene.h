// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongScene.h
 * @brief Scene conversion of the Phong mappers: the renderer's lights, the
 * actor's material and the settings of one frame, through the one mapping
 * from VTK to the model (li::vtk::ConvertLights, ConvertMaterial,
 * GlobalAmbient in Filters/VTK/PhongMapping.h), into view coordinates, and
 * the signature of that scene (PhongShaderSource.h). Per frame the mapper
 * calls Update and compares the signature with the one its shader was built
 * for; the values (PhongSceneValues) become uniforms (PhongUniforms.h).
 * Not installed.
 */
#ifndef LI_VTK_PHONG_SCENE_H
#define LI_VTK_PHONG_SCENE_H

#include "PhongEnvironment.h"
#include "PhongShaderSource.h"

#include "li/PhongShading.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

class vtkActor;
class vtkPhongSettings;
class vtkRenderer;

namespace li
{
namespace vtk
{

/// What the mapper knows about the primitive being drawn.
struct PhongPrimitiveState
{
  bool Lit = false;         ///< VTK would light it and no VTK pass overrides lighting
  bool HaveNormals = false; ///< the shader has a normal and vertexVC (VTK's light complexity > 0)
  bool PerVertexPossible = false; ///< point normals and no geometry shader
  bool VtkColors = false;         ///< colours come per fragment from VTK (scalars, blocks)
  bool FloatTarget = false;       ///< the draw framebuffer's colour is floating point
  bool Translucent = false;       ///< the actor's translucent pass (blended, depth peeling)
};

/// The values of one frame's scene, in view coordinates: the uniforms.
struct PhongSceneValues
{
  std::vector<li::Light<double>> Lights; ///< direct lights only, at most the signature's MaxLights
  li::Material<double> Material;
  glm::dvec3 AmbientLight{ 0.0 }; ///< G + sum La
  bool Parallel = false;          ///< parallel projection: v = (0, 0, 1)
  glm::dvec3 Reflectivity{ 0.0 }; ///< kr
  float EnvironmentBasis[9] = {}; ///< li_environmentBasis, column-major
};

class PhongScene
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
   * rejected. Queried once per scene, with the context current.
   */
  int LightLimit(bool perVertex);

  /**
   * Converts the renderer's lights and the actor's material for this frame
   * and returns the signature of the scene. Errors (invalid lights or
   * material) are returned in `error`, and the scene then has no direct
   * light (and a black material for a material error). The environment is
   * prepared and uploaded here when the term is on and it changed; its
   * messages go to `environmentMessages` then.
   */
  PhongSignature Update(vtkRenderer* renderer,
    vtkActor* actor,
    vtkPhongSettings* settings,
    const PhongPrimitiveState& state,
    std::string& error,
    PhongEnvironment::Messages& environmentMessages);

  /// The values of the last Update.
  const PhongSceneValues& Values() const { return this->Current; }

  /// The environment texture (bound by the uniforms until Deactivate).
  PhongEnvironment Environment;

private:
  PhongSceneValues Current;
  int FragmentUniformVectors = -1; ///< the driver's limits, -1 until queried
  int VertexUniformVectors = -1;
};

/**
 * Whether a primitive drawn with `settings` would sample an environment if
 * its shader had normals: some Reflectivity channel is non-zero and the
 * renderer or the settings hold an environment texture. The mappers give
 * such a primitive normals even when no light is on (VTK gives none then).
 */
bool WantsEnvironment(vtkRenderer* renderer, vtkPhongSettings* settings);

} // namespace vtk
} // namespace li

#endif
