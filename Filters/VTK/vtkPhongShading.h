// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongShading
 * @brief   per-point colour of the lecture's Phong model, computed on the CPU
 * (the reference twin of the Phong mapper)
 *
 * For every point with position p, unit normal n and unit vector v to the eye:
 *
 *   I = ka G + sum_i ka La_i
 *         + sum_i att_i spot_i (kd Ld_i max(0, n.l_i) + ks Ls_i S_i)
 *
 * evaluated by the core's li::PhongShading (see li/PhongShading.h), with
 * S_i = max(0, r_i.v)^alpha (Phong) or max(0, n.h_i)^alpha (Blinn-Phong), the
 * attenuation att_i = 1/(a + b q + c q^2) and the spot factor for positional
 * lights. Beyond Phong, the mirror reflection of the surroundings:
 *
 *   I += kr E(r_v),   r_v = 2(n.v)n - v
 *
 * with kr = Reflectivity (per channel, default 0: no term) and E the
 * environment's linear RGB radiance along r_v (li::SampleEnvironment; n is
 * the normal after the two-sided flip). The environment is, in this order,
 * an equirectangular image on input port 1 (SetEnvironmentConnection), the
 * EnvironmentTexture (equirectangular or cube map), or the Renderer's
 * environment texture, converted by li::vtk::EnvironmentFromImage /
 * EnvironmentFromTexture (8-bit = sRGB, float = linear) and oriented by
 * EnvironmentUp and EnvironmentRight (the Renderer's own for its texture);
 * see vtkLightingAlgorithm. With Reflectivity 0 no environment is read,
 * converted or sampled. The result is clamped to [0, 1] per channel unless
 * Clamp is off (after the environment term).
 *
 * The output is the input plus a float RGB point array `PhongColor` and, with
 * GenerateUnsignedCharColors, a uint8 RGB point array `PhongColorRGB`
 * (round(255 clamp(I, 0, 1))), which is then made the active scalars for
 * direct display (vtkMapper::SetColorModeToDirectScalars). Every input array
 * is kept.
 *
 * Inputs, with the mapping of li::vtk (PhongMapping.h):
 * - lights: Lights, or the Renderer's lights when Lights is null;
 * - eye: Camera, or the Renderer's active camera, else EyePosition (with
 *   EyeFocalPoint and EyeViewUp, which place headlights); a parallel
 *   projection gives the constant v = Position - FocalPoint (normalized);
 * - material: Property (ka = Ambient x AmbientColor, kd = Diffuse x
 *   DiffuseColor, ks = Specular x SpecularColor, alpha = SpecularPower or
 *   ShininessOverride when >= 0, not clamped to 128);
 * - global ambient G: the Renderer's Ambient when a Renderer is set, else
 *   GlobalAmbient;
 * - normals: input array 0, by default the active point normals.
 *
 * Points with a zero or non-finite normal, non-finite coordinates, or at the
 * eye get black, are counted in a warning and, with ReportInvalid, flagged (1)
 * in a uint8 point array "InvalidNormals". Never NaN.
 *
 * Invalid light or material parameters give a vtkErrorMacro naming the light
 * (index, type) or the vtkProperty field; the filter then fails and the output
 * is the input without new arrays. So does, with a non-zero Reflectivity, an
 * environment that is not one (a 3-D image, no scalars, more than 4
 * components, a cube map without six square faces of one size, ...), named
 * with its source. NaN or Inf texels (replaced by 0) and a downsampled
 * environment give a warning; a non-zero Reflectivity without any
 * environment gives a warning and no term.
 *
 * Works on vtkDataSet and composite datasets; threaded with vtkSMPTools
 * (result independent of the backend); progress and AbortExecute.
 *
 * @sa vtkReflectionVectors li::PhongShading li::SampleEnvironment
 * li::vtk::EnvironmentFromTexture li::vtk::ConvertLight vtkProperty
 * vtkLightingAlgorithm
 */
#ifndef vtkPhongShading_h
#define vtkPhongShading_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkLightingAlgorithm.h"

class vtkProperty;

class LOCALILLUMINATIONFILTERS_EXPORT vtkPhongShading : public vtkLightingAlgorithm
{
public:
  static vtkPhongShading* New();
  vtkTypeMacro(vtkPhongShading, vtkLightingAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SpecularModels
  {
    PHONG = 0,      ///< max(0, r.v)^alpha
    BLINN_PHONG = 1 ///< max(0, n.h)^alpha
  };

  ///@{
  /**
   * The material. Default: a vtkProperty created by the filter (VTK's
   * defaults: Ambient 0, Diffuse 1, Specular 0, SpecularPower 1, white
   * colours). Setting nullptr is an error at execution.
   */
  virtual void SetProperty(vtkProperty* property);
  vtkGetObjectMacro(Property, vtkProperty);
  ///@}

  ///@{
  /**
   * The material's fields, forwarded to Property (created if null), for
   * ParaView where a filter has no vtkProperty: ka = Ambient x AmbientColor,
   * kd = Diffuse x DiffuseColor, ks = Specular x SpecularColor, and
   * SpecularPower (clamped by vtkProperty to [0, 128]; see
   * ShininessOverride). Defaults: vtkProperty's (0, 1, 0, white, 1).
   */
  void SetAmbient(double ambient);
  void SetAmbientColor(double r, double g, double b);
  void SetDiffuse(double diffuse);
  void SetDiffuseColor(double r, double g, double b);
  void SetSpecular(double specular);
  void SetSpecularColor(double r, double g, double b);
  void SetSpecularPower(double power);
  ///@}

  ///@{
  /**
   * Shininess alpha used instead of Property's SpecularPower when >= 0; not
   * clamped to 128 (vtkProperty clamps SpecularPower to [0, 128]).
   * Default: -1 (use SpecularPower).
   */
  vtkSetMacro(ShininessOverride, double);
  vtkGetMacro(ShininessOverride, double);
  ///@}

  ///@{
  /**
   * Reflectivity kr (RGB) of the environment term kr E(r_v): the fraction of
   * the environment's radiance mirrored by the surface, per channel, finite
   * and >= 0. Default: (0, 0, 0), no environment term (nothing about the
   * environment is read).
   */
  vtkSetVector3Macro(Reflectivity, double);
  vtkGetVector3Macro(Reflectivity, double);
  ///@}

  ///@{
  /**
   * Global ambient G (RGB), used when no Renderer is set. Default: (0, 0, 0).
   */
  vtkSetVector3Macro(GlobalAmbient, double);
  vtkGetVector3Macro(GlobalAmbient, double);
  ///@}

  ///@{
  /**
   * Specular model: PHONG (max(0, r.v)^alpha) or BLINN_PHONG
   * (max(0, n.h)^alpha). Default: PHONG.
   */
  vtkSetClampMacro(SpecularModel, int, PHONG, BLINN_PHONG);
  vtkGetMacro(SpecularModel, int);
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }
  ///@}

  ///@{
  /**
   * Clamp each channel of the colour to [0, 1]; switch off for HDR output.
   * Default: true.
   */
  vtkSetMacro(Clamp, bool);
  vtkGetMacro(Clamp, bool);
  vtkBooleanMacro(Clamp, bool);
  ///@}

  ///@{
  /**
   * Flip the normal where it faces away from the eye (two-sided lighting).
   * Default: false.
   */
  vtkSetMacro(TwoSided, bool);
  vtkGetMacro(TwoSided, bool);
  vtkBooleanMacro(TwoSided, bool);
  ///@}

  ///@{
  /**
   * Also write `PhongColorRGB`, uint8 RGB = round(255 clamp(I, 0, 1)), and
   * make it the active scalars. Default: false.
   */
  vtkSetMacro(GenerateUnsignedCharColors, bool);
  vtkGetMacro(GenerateUnsignedCharColors, bool);
  vtkBooleanMacro(GenerateUnsignedCharColors, bool);
  ///@}

  /**
   * Includes the property's modification time (and, through the superclass,
   * the lights', renderer's and camera's).
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkPhongShading();

  /// Property, created on first use by the forwarding setters.
  vtkProperty* EnsureProperty();
  ~vtkPhongShading() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// A non-zero Reflectivity.
  bool UsesEnvironment() override;

  vtkProperty* Property = nullptr;
  double Reflectivity[3] = { 0.0, 0.0, 0.0 };
  double ShininessOverride = -1.0;
  double GlobalAmbient[3] = { 0.0, 0.0, 0.0 };
  int SpecularModel = PHONG;
  bool Clamp = true;
  bool TwoSided = false;
  bool GenerateUnsignedCharColors = false;

private:
  vtkPhongShading(const vtkPhongShading&) = delete;
  void operator=(const vtkPhongShading&) = delete;
};

#endif
