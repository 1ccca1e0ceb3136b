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
 * edge is inside its cone; pow(0, 0) = 1; clamped to [0, 1] (see vtkPhongSettings::Clamp). The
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
 * uniforms only. Up to the settings' MaximumNumberOfLights (64) direct lights are used;
 * more are ignored with an error message.
 *
 * Lighting is computed per fragment by default; per vertex (Gouraud) on
 * request, when the input has point normals (otherwise per fragment).
 *
 * Mirror reflection of the surroundings (li/Environment.h), beyond Phong:
 *
 *   I = Phong + kr E(r_v),  r_v = 2(n.v)n - v  (after the two-sided flip),
 *
 * added before the clamp; kr = the settings' Reflectivity (per channel,
 * default 0: off),
 * E the environment's linear radiance along r_v: the renderer's
 * EnvironmentTexture (ParaView's Skybox background), or the settings'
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
 * the object is drawn without the term. The term needs no light: with kr != 0
 * and an environment, the shader gets normals even when no light is on
 * (VTK's own shader has none then).
 *
 * The settings live in a vtkPhongSettings (GetSettings), which several
 * mappers may share. A setting that decides the generated code
 * (SpecularModel, Interpolation, Clamp, Specialization,
 * MaximumNumberOfLights) rebuilds the shader through the signature; values
 * (Shininess, UseGlobalAmbient, GlobalAmbient, Reflectivity) only set
 * uniforms; no setting rebuilds the vertex buffers. Changing kr between
 * non-zero values, the environment's frame or its image content rebuilds no
 * shader either (the image is uploaded again).
 *
 * @sa vtkPhongSettings, vtkCompositePhongMapper, li::PhongShading, li::vtk::ConvertLights
 */
#ifndef vtkPhongMapper_h
#define vtkPhongMapper_h

#include "LocalIlluminationRenderingModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h" // for the settings

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkPhongSettings;

namespace li
{
namespace vtk
{
class PhongMapperCore;
struct PhongOverrides;
struct PhongStatistics;
}
}

class LOCALILLUMINATIONRENDERING_EXPORT vtkPhongMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPhongMapper* New();
  vtkTypeMacro(vtkPhongMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Copies the Phong settings too (into this mapper's settings object) when
  /// `mapper` is a Phong mapper.
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  ///@{
  /**
   * The settings: shininess, specular model, interpolation, clamp, global
   * ambient, specialization, light limit, reflectivity and environment (see
   * vtkPhongSettings for each and its default). Each mapper creates its own;
   * giving several mappers one object makes them share it. nullptr gives
   * this mapper a new object with the defaults.
   */
  vtkPhongSettings* GetSettings();
  void SetSettings(vtkPhongSettings* settings);
  ///@}

  ///@{
  /**
   * Diagnostics. GetLightLimit: the light limit of the last generated shader
   * (0 before the first), the settings' MaximumNumberOfLights or lower (the
   * driver's budget). GetEnvironmentTextureSize: width and height of the
   * environment texture uploaded last (W x 6W for a cube map of W x W faces;
   * 0 x 0 before the first). GetShaderRebuildCount: how many times shader
   * sources were generated (every primitive type). GetLastFragmentShaderSource,
   * GetLastVertexShaderSource: the sources generated last (empty before the
   * first render). GetShaderSignature: the signature of the last generated
   * shader, e.g. "specialized per-fragment distant=2 point=0 spot=1
   * attenuation specular=phong clamp".
   */
  int GetLightLimit() const;
  void GetEnvironmentTextureSize(int size[2]) const;
  int GetShaderRebuildCount() const;
  std::string GetLastFragmentShaderSource() const;
  std::string GetLastVertexShaderSource() const;
  std::string GetShaderSignature() const;
  ///@}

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

  vtkSmartPointer<vtkPhongSettings> Settings;
  std::unique_ptr<li::vtk::PhongStatistics> Statistics;
  std::unique_ptr<li::vtk::PhongMapperCore> Core;

private:
  friend struct li::vtk::PhongOverrides;
  vtkPhongMapper(const vtkPhongMapper&) = delete;
  void operator=(const vtkPhongMapper&) = delete;
};

#endif
