// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkPhongSettings
 * @brief The settings of the Phong mappers: one object that vtkPhongMapper,
 * vtkCompositePhongMapper and ParaView's Phong Surface representation share.
 *
 * Set once, read by every mapper that holds it: each mapper creates its own
 * on construction, and SetSettings() makes several mappers share one (the
 * Phong Surface representation gives one to its full-resolution, LOD and
 * back-face mappers). Mappers read the settings every frame:
 *
 * - what decides the generated code (SpecularModel, Interpolation, Clamp,
 *   Specialization, MaximumNumberOfLights) rebuilds a mapper's shaders when
 *   it changes, through the scene's signature (see vtkPhongMapper);
 * - values (Shininess, UseGlobalAmbient, GlobalAmbient, Reflectivity between
 *   non-zero values) only set uniforms;
 * - EnvironmentTexture and MaximumEnvironmentSize prepare and upload the
 *   environment again.
 *
 * A change never rebuilds a mapper's vertex buffers: the settings' MTime is
 * not part of the mappers' MTime. Every setter calls Modified() on the
 * settings when the value changes (as any VTK object), so that a pipeline or
 * ParaView knows to render again.
 *
 * @sa vtkPhongMapper vtkCompositePhongMapper
 */
#ifndef vtkPhongSettings_h
#define vtkPhongSettings_h

#include "LocalIlluminationRenderingModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the environment texture

class vtkTexture;

class LOCALILLUMINATIONRENDERING_EXPORT vtkPhongSettings : public vtkObject
{
public:
  static vtkPhongSettings* New();
  vtkTypeMacro(vtkPhongSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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

  enum ClampModes
  {
    CLAMP_OFF = 0,      ///< never clamp in the shader
    CLAMP_ON = 1,       ///< always clamp to [0, 1] in the shader (the lecture's model)
    CLAMP_AUTOMATIC = 2 ///< clamp in the shader for opaque fragments into 8-bit targets
  };

  /// Copies every setting of `other` (nothing when null or this).
  void DeepCopy(vtkPhongSettings* other);

  ///@{
  /**
   * Shininess alpha of the specular term, unbounded (vtkProperty clamps
   * SpecularPower to 128). Negative: use vtkProperty::SpecularPower.
   * Default -1.
   */
  vtkSetMacro(Shininess, double);
  vtkGetMacro(Shininess, double);
  ///@}

  ///@{
  /// PHONG (default) or BLINN_PHONG.
  vtkSetClampMacro(SpecularModel, int, PHONG, BLINN_PHONG);
  vtkGetMacro(SpecularModel, int);
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }
  ///@}

  ///@{
  /**
   * PER_FRAGMENT (default) or PER_VERTEX. Per vertex needs point normals;
   * without them the model is evaluated per fragment.
   */
  vtkSetClampMacro(Interpolation, int, PER_FRAGMENT, PER_VERTEX);
  vtkGetMacro(Interpolation, int);
  void SetInterpolationToPerFragment() { this->SetInterpolation(PER_FRAGMENT); }
  void SetInterpolationToPerVertex() { this->SetInterpolation(PER_VERTEX); }
  ///@}

  ///@{
  /**
   * Where the colour is clamped to [0, 1] per channel. CLAMP_AUTOMATIC
   * (default): in the shader when it draws opaque geometry into an 8-bit
   * (fixed-point) target, where the clamp is what the frame does anyway,
   * and nowhere in the shader, as VTK's own lighting, when it draws into a
   * float target or draws translucent geometry: an HDR pass
   * (vtkToneMappingPass, vtkSSAOPass, ParaView's tone mapping and ambient
   * occlusion) then sees the model's unclamped colour, depth peeling
   * multiplies the unclamped colour by the opacity (as it does VTK's), and
   * the frame is clamped where it becomes 8-bit. CLAMP_ON: always in the
   * shader (the lecture's model, the HDR pass sees values in [0, 1]).
   * CLAMP_OFF: never in the shader.
   */
  vtkSetClampMacro(Clamp, int, CLAMP_OFF, CLAMP_AUTOMATIC);
  vtkGetMacro(Clamp, int);
  void ClampOn() { this->SetClamp(CLAMP_ON); }
  void ClampOff() { this->SetClamp(CLAMP_OFF); }
  void SetClampToAutomatic() { this->SetClamp(CLAMP_AUTOMATIC); }
  ///@}

  ///@{
  /**
   * Use GlobalAmbient instead of vtkRenderer::Ambient as the global ambient
   * light G. Default off.
   */
  vtkSetMacro(UseGlobalAmbient, bool);
  vtkGetMacro(UseGlobalAmbient, bool);
  vtkBooleanMacro(UseGlobalAmbient, bool);
  ///@}

  ///@{
  /// The global ambient light G when UseGlobalAmbient is on. Default (0, 0, 0).
  vtkSetVector3Macro(GlobalAmbient, double);
  vtkGetVector3Macro(GlobalAmbient, double);
  ///@}

  ///@{
  /**
   * Generate code for the scene's lights only (on, default), or one
   * all-features shader for every scene (off; for benchmarks and debugging).
   */
  vtkSetMacro(Specialization, bool);
  vtkGetMacro(Specialization, bool);
  vtkBooleanMacro(Specialization, bool);
  ///@}

  ///@{
  /**
   * The most direct (distant, point, spot) lights a shader evaluates, in
   * [1, 64]. Default: 64. Further lights are ignored with one error message
   * naming the limit. A mapper lowers the limit when the driver's uniform
   * budget (GL_MAX_FRAGMENT_UNIFORM_VECTORS, or the vertex one for
   * per-vertex shading) cannot hold 7 vectors per light beside 64 others, so
   * that no generated shader is rejected (vtkPhongMapper::GetLightLimit()).
   * Ambient-only lights never count: they fold into one constant.
   */
  vtkSetClampMacro(MaximumNumberOfLights, int, 1, 64);
  vtkGetMacro(MaximumNumberOfLights, int);
  ///@}

  ///@{
  /**
   * Reflectivity kr (per channel, >= 0) of the mirror-reflection term
   * kr E(r_v). Default (0, 0, 0): no reflection, no environment code.
   */
  vtkSetVector3Macro(Reflectivity, double);
  vtkGetVector3Macro(Reflectivity, double);
  ///@}

  ///@{
  /**
   * The environment reflected when the renderer has no EnvironmentTexture
   * (the renderer's wins), oriented by the renderer's EnvironmentUp and
   * EnvironmentRight: an equirectangular image or a cube map. Default:
   * nullptr.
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
  vtkSetClampMacro(MaximumEnvironmentSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumEnvironmentSize, int);
  ///@}

protected:
  vtkPhongSettings();
  ~vtkPhongSettings() override;

  double Shininess = -1.0;
  int SpecularModel = PHONG;
  int Interpolation = PER_FRAGMENT;
  int Clamp = CLAMP_AUTOMATIC;
  bool UseGlobalAmbient = false;
  double GlobalAmbient[3] = { 0.0, 0.0, 0.0 };
  bool Specialization = true;
  int MaximumNumberOfLights = 64;
  double Reflectivity[3] = { 0.0, 0.0, 0.0 };
  vtkSmartPointer<vtkTexture> EnvironmentTexture;
  int MaximumEnvironmentSize = 0;

private:
  vtkPhongSettings(const vtkPhongSettings&) = delete;
  void operator=(const vtkPhongSettings&) = delete;
};

#endif
