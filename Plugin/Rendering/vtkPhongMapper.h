// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkPhongMapper
 * @brief A vtkOpenGLPolyDataMapper that lights with the lecture's Phong model
 * instead of VTK's, with a shader generated for what the scene holds.
 *
 * The colour of a surface point, in view coordinates, is the CPU twin's
 * (li::PhongShading, Filters/Core/li/PhongShading.h):
 *
 *   I = ka (G + sum La) + sum_i att_i spot_i (kd Ld_i max(0, n.l_i) + ks Ls_i S_i)
 *
 * S_i = max(0, r_i.v)^alpha with r_i = 2(l_i.n)n - l_i (Phong) or
 * max(0, n.h_i)^alpha (Blinn-Phong); no diffuse and no specular when
 * n.l_i <= 0; att = 1/(a + b q + c q^2) for point and spot lights; a spot's
 * edge is inside its cone; pow(0, 0) = 1; clamped to [0, 1] by default. The
 * GLSL functions carry the names of their CPU twins (ShadingPow,
 * LambertDiffuse, PhongSpecular, BlinnPhongSpecular, Attenuation, SpotFactor,
 * Reflect, Saturate, SafeNormalize); see glsl/PhongTerms.glsl and glsl/PhongLights.glsl.
 *
 * Lights, material and global ambient come through li::vtk::ConvertLights,
 * ConvertMaterial and GlobalAmbient (Filters/VTK/PhongMapping.h): light
 * AmbientColor, DiffuseColor and SpecularColor times Intensity, property
 * Ambient x AmbientColor, Diffuse x DiffuseColor, Specular x SpecularColor,
 * vtkRenderer::Ambient. A light with black diffuse and specular colours is an
 * ambient-only light. Headlights and camera lights follow the camera: lights
 * go to view coordinates every frame. Two-sided lighting as VTK does it:
 * the normal of a back-facing fragment is flipped. With scalar colouring, ka
 * and kd are VTK's per-fragment colours (Ambient and Diffuse times the scalar
 * colour). A zero interpolated normal gives the ambient term only, never NaN.
 *
 * Specialization (on by default): the fragment shader holds code only for
 * the light types present, no attenuation code when every point and spot
 * light has attenuation (1, 0, 0), no specular code when ks = 0 or every
 * Ls = 0, nothing for switched-off or ambient-only lights, and VTK's own
 * code when lighting is off. The scene's signature (counts per light type
 * and those feature flags, see GetShaderSignature) decides rebuilds: value
 * changes (colours, intensities, positions, directions, non-trivial
 * attenuation values, cone angles, exponents, shininess, global ambient) set
 * uniforms only. Up to MaximumNumberOfLights (64) direct lights are used;
 * more are ignored with an error message.
 *
 * Lighting is computed per fragment by default; per vertex (Gouraud) on
 * request, when the input has point normals (otherwise per fragment).
 *
 * Mirror reflection of the surroundings (li/Environment.h), beyond Phong:
 *
 *   I = Phong + kr E(r_v),  r_v = 2(n.v)n - v  (after the two-sided flip),
 *
 * added before the clamp; kr = Reflectivity (per channel, default 0: off),
 * E the environment's linear radiance along r_v: the renderer's
 * EnvironmentTexture (ParaView's Skybox background), or this mapper's
 * EnvironmentTexture when the renderer has none, oriented by the renderer's
 * EnvironmentUp and EnvironmentRight in both cases (the skybox's
 * conventions). An equirectangular image or a cube map (vtkTexture CubeMap,
 * six inputs), prepared by li::vtk::EnvironmentFromTexture as for the CPU
 * twin (8-bit: sRGB decoded; float: linear; NaN/Inf texels become 0 with a
 * warning), uploaded as float texels and interpolated bilinearly in the
 * shader with the CPU's arithmetic (texelFetch, longitude wrap, pole clamp).
 * Per vertex, E is sampled per vertex and interpolated like the light sums.
 * With kr = 0 or no usable environment the shader has no environment code
 * and no texture is prepared or bound; any other texture is an error and
 * the object is drawn without the term.
 *
 * Setters that change the generated code (SpecularModel, Interpolation,
 * Clamp, Specialization) or the environment (EnvironmentTexture,
 * MaximumEnvironmentSize) call Modified(); value setters (Shininess,
 * UseGlobalAmbient, GlobalAmbient, Reflectivity) do not, so they never
 * rebuild shaders or buffers. Changing kr between non-zero values, the
 * environment's frame or its image content rebuilds no shader either (the
 * image is uploaded again).
 *
 * @sa vtkCompositePhongMapper, li::PhongShading, li::vtk::ConvertLights
 */
#ifndef vtkPhongMapper_h
#define vtkPhongMapper_h

#include "LocalIlluminationRenderingModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkTexture;

namespace li
{
namespace vtk
{
class PhongMapperCore;
}
}

class LOCALILLUMINATIONRENDERING_EXPORT vtkPhongMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPhongMapper* New();
  vtkTypeMacro(vtkPhongMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Copies the Phong settings too when `mapper` is of this class.
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  enum SpecularModels
  {
    PHONG = 0,      ///< max(0, r.v)^alpha
    BLINN_PHONG = 1 ///< max(0, n.h)^alpha
  };

  enum Interpolations
  {
    PER_FRAGMENT = 0, ///< Phong shading: the model per fragment
    PER_VERTEX = 1    ///< Gouraud shading: per vertex, sums interpolated
  };

  ///@{
  /**
   * Shininess alpha of the specular term, unbounded (vtkProperty clamps
   * SpecularPower to 128). Negative: use vtkProperty::SpecularPower.
   * Default -1. A uniform: does not call Modified().
   */
  void SetShininess(double shininess);
  double GetShininess() const;
  ///@}

  ///@{
  /// PHONG (default) or BLINN_PHONG.
  void SetSpecularModel(int model);
  int GetSpecularModel() const;
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }
  ///@}

  ///@{
  /// PER_FRAGMENT (default) or PER_VERTEX.
  void SetInterpolation(int interpolation);
  int GetInterpolation() const;
  void SetInterpolationToPerFragment() { this->SetInterpolation(PER_FRAGMENT); }
  void SetInterpolationToPerVertex() { this->SetInterpolation(PER_VERTEX); }
  ///@}

  ///@{
  /// Clamp the colour to [0, 1] per channel. Default on.
  void SetClamp(bool clamp);
  bool GetClamp() const;
  void ClampOn() { this->SetClamp(true); }
  void ClampOff() { this->SetClamp(false); }
  ///@}

  ///@{
  /**
   * Use GlobalAmbient instead of vtkRenderer::Ambient as the global ambient
   * light G. Default off. GlobalAmbient default (0, 0, 0). Uniforms: no
   * Modified().
   */
  void SetUseGlobalAmbient(bool use);
  bool GetUseGlobalAmbient() const;
  void UseGlobalAmbientOn() { this->SetUseGlobalAmbient(true); }
  void UseGlobalAmbientOff() { this->SetUseGlobalAmbient(false); }
  void SetGlobalAmbient(double r, double g, double b);
  void SetGlobalAmbient(const double rgb[3]) { this->SetGlobalAmbient(rgb[0], rgb[1], rgb[2]); }
  void GetGlobalAmbient(double rgb[3]) const;
  ///@}

  ///@{
  /**
   * Generate code for the scene's lights only (on, default), or one
   * all-features shader for every scene (off; for benchmarks and debugging).
   */
  void SetSpecialization(bool specialize);
  bool GetSpecialization() const;
  void SpecializationOn() { this->SetSpecialization(true); }
  void SpecializationOff() { this->SetSpecialization(false); }
  ///@}

  /**
   * The most direct (distant, point, spot) lights a shader evaluates, in
   * [1, 64]. Default: 64. Further lights are ignored with one error message
   * naming the limit. The limit is lowered when the driver's uniform budget
   * (GL_MAX_FRAGMENT_UNIFORM_VECTORS, or the vertex one for per-vertex
   * shading) cannot hold 7 vectors per light beside 64 others, so that no
   * generated shader is rejected; GetLightLimit() tells the limit in use.
   * Ambient-only lights never count: they fold into one constant.
   */
  void SetMaximumNumberOfLights(int count);
  int GetMaximumNumberOfLights() const;
  /// The light limit of the last generated shader (0 before the first).
  int GetLightLimit() const;

  ///@{
  /**
   * Reflectivity kr (per channel, >= 0) of the mirror-reflection term kr
   * E(r_v). Default (0, 0, 0): no reflection, no environment code. A uniform
   * between non-zero values: does not call Modified().
   */
  void SetReflectivity(double r, double g, double b);
  void SetReflectivity(const double rgb[3]) { this->SetReflectivity(rgb[0], rgb[1], rgb[2]); }
  void GetReflectivity(double rgb[3]) const;
  ///@}

  ///@{
  /**
   * The environment reflected when the renderer has no EnvironmentTexture
   * (the renderer's wins); oriented by the renderer's EnvironmentUp and
   * EnvironmentRight. Default: nullptr.
   */
  void SetEnvironmentTexture(vtkTexture* texture);
  vtkTexture* GetEnvironmentTexture() const;
  ///@}

  ///@{
  /**
   * The largest width or height of the uploaded environment image (of one
   * face of a cube map); a larger image is halved (2x2 box average) until it
   * fits, with one warning. 0 (default): the driver's GL_MAX_TEXTURE_SIZE
   * (divided by 6 for a cube map, whose faces are stacked).
   */
  void SetMaximumEnvironmentSize(int size);
  int GetMaximumEnvironmentSize() const;
  ///@}

  /// Width and height of the environment texture uploaded last (W x 6W for
  /// a cube map of W x W faces); 0 x 0 before the first.
  void GetEnvironmentTextureSize(int size[2]) const;

  /// How many times shader sources were generated (every primitive type).
  int GetShaderRebuildCount() const;
  /// The fragment shader source generated last (empty before the first render).
  std::string GetLastFragmentShaderSource() const;
  /// The vertex shader source generated last.
  std::string GetLastVertexShaderSource() const;
  /// The signature of the last generated shader, e.g.
  /// "specialized per-fragment distant=2 point=0 spot=1 attenuation specular=phong clamp".
  std::string GetShaderSignature() const;

protected:
  vtkPhongMapper();
  ~vtkPhongMapper() override;

  /// Draws nothing, with one error, for point normals of the wrong size;
  /// disables VTK's VBO shift and scale for an input with Inf coordinates.
  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  /// Unbinds the environment texture after drawing.
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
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

  std::unique_ptr<li::vtk::PhongMapperCore> Core;

private:
  vtkPhongMapper(const vtkPhongMapper&) = delete;
  void operator=(const vtkPhongMapper&) = delete;
};

#endif
