// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongShaderSource.h
 * @brief GLSL assembly of the Phong mappers: the signature of a scene (what
 * decides the generated code) and the shader code generated for it from the
 * sections of glsl/ files. Pure functions of the signature: no VTK state, no
 * uniforms (PhongUniforms.h), no scene conversion (PhongScene.h). Not
 * installed.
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
 * - Saturate only when the colour is clamped in the shader;
 * - the mirror-reflection term kr E(r_v) (glsl/Environment.glsl:
 *   EnvironmentDirection, EquirectangularCoordinates or CubeMapCoordinates,
 *   BilinearLookup, the layout's EnvironmentLookup, SampleEnvironment;
 *   Reflect unless the Phong specular term brought it; the uniforms li_kr,
 *   li_environmentBasis, li_environmentSize and the sampler li_environment)
 *   only when the signature has an environment. Per fragment r_v =
 *   Reflect(v, n) after the two-sided flip; per vertex E is sampled in the
 *   vertex shader for n and -n and interpolated like the light sums.
 * Specialization off: one all-features loop over up to MaxLights lights of
 * any type (attenuation, cone and specular always evaluated); the
 * environment term as above.
 */
#ifndef LI_VTK_PHONG_SHADER_SOURCE_H
#define LI_VTK_PHONG_SHADER_SOURCE_H

#include "LocalIlluminationRenderingModule.h" // for the export macro
#include "PhongEnvironment.h"                 // for EnvironmentKind

#include "li/PhongShading.h"

#include "vtkShader.h" // for vtkShader::Type

#include <map>
#include <string>

namespace li
{
namespace vtk
{

/// What decides the generated code. Two scenes with equal signatures share
/// one shader; values that are not part of it are uniforms.
struct PhongSignature
{
  bool Lit = false;        ///< our lighting replaces VTK's
  bool Specialize = true;  ///< false: the all-features shader
  bool PerVertex = false;  ///< Gouraud: sums in the vertex shader
  bool VtkColors = false;  ///< ka, kd from VTK's per-fragment colours (scalars, blocks)
  bool HaveNormals = true; ///< the shader has normalVCVSOutput and vertexVC
  int Distant = 0;
  int Point = 0;
  int Spot = 0;
  bool Attenuation = false; ///< some positional light has attenuation != (1, 0, 0)
  bool Specular = false;    ///< ks != 0 and some Ls != 0
  li::SpecularModel Model = li::SpecularModel::Phong;
  bool Clamp = true;  ///< clamp to [0, 1] in the shader
  int MaxLights = 64; ///< the size of the all-features shader's uniform arrays
  EnvironmentKind Environment = EnvironmentKind::None; ///< the kr E(r_v) term

  bool operator==(const PhongSignature& o) const;
  bool operator!=(const PhongSignature& o) const { return !(*this == o); }
  /// e.g. "specialized per-fragment distant=2 point=0 spot=1 attenuation
  /// specular=phong clamp environment=equirectangular".
  std::string ToString() const;

  /// The shader evaluates direct (distant, point, spot) lights.
  bool HasDirectLights() const
  {
    return this->HaveNormals && (!this->Specialize || this->Distant + this->Point + this->Spot > 0);
  }
  /// The shader has the mirror-reflection term.
  bool HasEnvironment() const { return this->Environment != EnvironmentKind::None; }
  /// The shader needs n, v and the eye vector: direct lights or the environment.
  bool NeedsGeometry() const { return this->HasDirectLights() || this->HasEnvironment(); }
};

/// The value of li_lightType for a light of `type` in the all-features
/// shader: the C++ enumerator, the one source of the numbers (the shader
/// names them with GLSL constants generated from it).
inline int ShaderLightType(li::LightType type)
{
  return static_cast<int>(type);
}

/**
 * The GLSL of section `name` of the embedded glsl/ files files (the text
 * from "//LI::Section <name>" to the next section), or an `#error` line for
 * an unknown name. Exported for the benchmark, which adds sections to VTK's
 * own mapper.
 */
LOCALILLUMINATIONRENDERING_EXPORT std::string GlslSection(const std::string& name);

/// The light and material declarations (uniforms) for `signature`.
std::string UniformDeclarations(const PhongSignature& signature, bool vertexStage);

/// Replaces //VTK::Light::Dec and //VTK::Light::Impl (and the fragment
/// normal's normalize) for `signature`. Requires signature.Lit.
void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*>& shaders,
  const PhongSignature& signature);

} // namespace vtk
} // namespace li

#endif
