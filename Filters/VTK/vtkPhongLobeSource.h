// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongLobeSource
 * @brief   the specular lobe (cos phi)^alpha of the Phong model as a surface
 *
 * vtkPhongLobeSource draws the lecture's picture of shininess: for a light
 * direction l and a surface normal n, the reflected vector is
 * r = 2(l.n)n - l, and the specular term seen from direction v is
 * max(0, r.v)^alpha. The source outputs the polar surface
 * { Origin + Scale * max(0, r.v)^alpha * v : v on the unit sphere }, a lobe
 * around r that narrows as alpha grows, with a point array "Specular" holding
 * max(0, r.v)^alpha and field arrays "LightDirection", "Normal", "Reflection".
 * Only the half space above the surface (v.n >= 0) is drawn when
 * ClipBelowSurface is on. The lobe is empty (one degenerate point) when the
 * light is below the surface (l.n <= 0).
 *
 * @sa vtkReflectionVectors vtkPhongShading
 */
#ifndef vtkPhongLobeSource_h
#define vtkPhongLobeSource_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class LOCALILLUMINATIONFILTERS_EXPORT vtkPhongLobeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPhongLobeSource* New();
  vtkTypeMacro(vtkPhongLobeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Direction from the surface point towards the light (need not be unit).
   * Default: (1, 0, 1).
   */
  vtkSetVector3Macro(LightDirection, double);
  vtkGetVector3Macro(LightDirection, double);
  ///@}

  ///@{
  /**
   * Surface normal (need not be unit). Default: (0, 0, 1).
   */
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  ///@}

  ///@{
  /**
   * Shininess alpha >= 0, unbounded. Default: 10.
   */
  vtkSetClampMacro(Shininess, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Shininess, double);
  ///@}

  ///@{
  /**
   * Where the lobe starts (the surface point) and its length along r.
   * Defaults: (0, 0, 0) and 1.
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetClampMacro(Scale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Samples around and along the lobe's axis. Defaults: 64 and 64.
   */
  vtkSetClampMacro(ThetaResolution, int, 3, 4096);
  vtkGetMacro(ThetaResolution, int);
  vtkSetClampMacro(PhiResolution, int, 3, 4096);
  vtkGetMacro(PhiResolution, int);
  ///@}

  ///@{
  /**
   * Draw only directions above the surface (v.n >= 0): the lobe a viewer can
   * see. Default: true.
   */
  vtkSetMacro(ClipBelowSurface, bool);
  vtkGetMacro(ClipBelowSurface, bool);
  vtkBooleanMacro(ClipBelowSurface, bool);
  ///@}

protected:
  vtkPhongLobeSource();
  ~vtkPhongLobeSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LightDirection[3] = { 1.0, 0.0, 1.0 };
  double Normal[3] = { 0.0, 0.0, 1.0 };
  double Shininess = 10.0;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Scale = 1.0;
  int ThetaResolution = 64;
  int PhiResolution = 64;
  bool ClipBelowSurface = true;

private:
  vtkPhongLobeSource(const vtkPhongLobeSource&) = delete;
  void operator=(const vtkPhongLobeSource&) = delete;
};

#endif
