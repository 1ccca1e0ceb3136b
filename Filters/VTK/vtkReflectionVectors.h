// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkReflectionVectors
 * @brief   per-point reflected light vectors r = 2(l.n)n - l, cos(theta) and
 * cos(phi) of the lecture's Phong model, and the reflected eye vector
 *
 * For every point with position p and unit normal n (the input normals,
 * normalized), and every light i that is switched on and not ambient-only:
 *
 * - l_i: unit vector from p to the light (point and spot lights: towards the
 *   light's Position; distant lights: along Position - FocalPoint),
 * - `Reflection_i` = r_i = 2(l_i.n)n - l_i, a unit vector (3 components),
 * - `NdotL_i` = n.l_i = cos(theta_i), signed, not clamped (1 component),
 * - `RdotV_i` = r_i.v = cos(phi_i), signed, not clamped, with v the unit vector
 *   from p to the eye (1 component),
 *
 * and, independent of the lights, `ViewReflection` = 2(v.n)n - v, the eye
 * vector reflected about n (the lookup direction of an environment map),
 * and, with GenerateEnvironmentColor, `EnvironmentColor` = E(r_v), the
 * environment's linear RGB radiance along r_v = ViewReflection
 * (li::SampleEnvironment; float, 3 components): what a mirror would reflect
 * at each point, the E of vtkPhongShading's term kr E(r_v). The environment
 * is input port 1, EnvironmentTexture or the Renderer's environment texture,
 * with EnvironmentUp and EnvironmentRight (see vtkLightingAlgorithm); with
 * GenerateEnvironmentColor on and no environment, or an environment that is
 * not one, the filter fails with an error (the output is the input).
 * Points with an unusable normal get black.
 * i is the light's index in its vtkLightCollection, so switching a light off
 * removes its arrays without renaming the others. Ambient-only lights (black
 * diffuse and specular colours) have no direction and get no arrays. These
 * arrays are geometry only: a spot's cone, attenuation and the colours do not
 * change them (vtkPhongShading applies those), and the cosines are not
 * clamped (n.l < 0: the light is behind the surface).
 *
 * Lights come from the Lights collection or, when that is null, from the
 * Renderer's lights; they are mapped to the model by li::vtk::ConvertLight
 * (see PhongMapping.h for the table, headlights and camera lights are resolved
 * with the camera). The eye is the Camera's position (or the Renderer's active
 * camera); with a parallel projection v is the constant unit vector
 * Position - FocalPoint of the camera. Without a camera, v points to
 * EyePosition.
 *
 * Normals are input array 0: by default the active point normals; choose
 * another point array with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name).
 * A point whose normal is zero or not finite, or whose coordinates are not
 * finite, gets zero vectors and zero cosines (never NaN); their number is
 * reported in a warning and, with ReportInvalid, they are flagged (1) in a
 * uint8 point array "InvalidNormals". A point at a light's position or at the
 * eye has no l or v: the affected outputs are zero there too.
 *
 * Invalid light parameters (see PhongMapping.h) give a vtkErrorMacro naming
 * the light's index, type and the vtkLight field, e.g.
 * "light 2 (spot): ConeAngle must be in (0, 90) degrees, got -5"; the filter
 * then fails (RequestData returns 0) and the output is the input without any
 * new array. The output always keeps every input array.
 *
 * Works on vtkDataSet and composite datasets (each vtkDataSet leaf is
 * processed; warnings are summed over leaves). Threaded with vtkSMPTools: it
 * runs on vtkSMPTools' backend and thread count, one thread with VTK's
 * default Sequential backend; select threads as for any VTK filter, e.g.
 * VTK_SMP_BACKEND_IN_USE=STDThread and VTK_SMP_MAX_THREADS=2 in the
 * environment, or vtkSMPTools::SetBackend("STDThread") and
 * vtkSMPTools::Initialize(2). The result is bit-identical for every backend
 * and thread count (each point is computed independently, by
 * li::ReflectionVectors). Reports progress and honours AbortExecute.
 *
 * @sa li::ReflectionVectors vtkPhongShading li::vtk::ConvertLight vtkLight
 * vtkLightCollection li::SampleEnvironment vtkLightingAlgorithm
 */
#ifndef vtkReflectionVectors_h
#define vtkReflectionVectors_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkLightingAlgorithm.h"

class LOCALILLUMINATIONFILTERS_EXPORT vtkReflectionVectors : public vtkLightingAlgorithm
{
public:
  static vtkReflectionVectors* New();
  vtkTypeMacro(vtkReflectionVectors, vtkLightingAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Produce `Reflection_i` (unit r_i, 3 components) for each light.
   * Default: true.
   */
  vtkSetMacro(ComputeReflection, bool);
  vtkGetMacro(ComputeReflection, bool);
  vtkBooleanMacro(ComputeReflection, bool);
  ///@}

  ///@{
  /**
   * Produce `NdotL_i` (cos theta_i = n.l_i, signed) for each light.
   * Default: true.
   */
  vtkSetMacro(ComputeNdotL, bool);
  vtkGetMacro(ComputeNdotL, bool);
  vtkBooleanMacro(ComputeNdotL, bool);
  ///@}

  ///@{
  /**
   * Produce `RdotV_i` (cos phi_i = r_i.v, signed) for each light.
   * Default: true.
   */
  vtkSetMacro(ComputeRdotV, bool);
  vtkGetMacro(ComputeRdotV, bool);
  vtkBooleanMacro(ComputeRdotV, bool);
  ///@}

  ///@{
  /**
   * Produce `ViewReflection` = 2(v.n)n - v (unit, 3 components), the eye
   * vector reflected about the normal. Default: false.
   */
  vtkSetMacro(ComputeViewReflection, bool);
  vtkGetMacro(ComputeViewReflection, bool);
  vtkBooleanMacro(ComputeViewReflection, bool);
  ///@}

  ///@{
  /**
   * Produce `EnvironmentColor` = E(ViewReflection), float RGB, linear (not
   * clamped): the environment seen in the mirror direction. Needs an
   * environment (input port 1, EnvironmentTexture or the Renderer's).
   * Default: false.
   */
  vtkSetMacro(GenerateEnvironmentColor, bool);
  vtkGetMacro(GenerateEnvironmentColor, bool);
  vtkBooleanMacro(GenerateEnvironmentColor, bool);
  ///@}

  ///@{
  /**
   * Precision of the output arrays: vtkAlgorithm::SINGLE_PRECISION (float),
   * DOUBLE_PRECISION (double) or DEFAULT_PRECISION (that of the normals
   * array; float when it is neither float nor double). The computation is
   * in float when the normals, the points and the output are float (the
   * inputs then hold no more precision than float), else in double.
   * Default: DEFAULT_PRECISION.
   */
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

protected:
  vtkReflectionVectors();
  ~vtkReflectionVectors() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// GenerateEnvironmentColor.
  bool UsesEnvironment() override { return this->GenerateEnvironmentColor; }

  bool ComputeReflection = true;
  bool ComputeNdotL = true;
  bool ComputeRdotV = true;
  bool ComputeViewReflection = false;
  bool GenerateEnvironmentColor = false;
  int OutputPrecision = DEFAULT_PRECISION;

private:
  vtkReflectionVectors(const vtkReflectionVectors&) = delete;
  void operator=(const vtkReflectionVectors&) = delete;
};

#endif
