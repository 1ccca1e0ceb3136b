// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImplicitNormals
 * @brief   point normals from the normalized gradient of an implicit function
 *
 * vtkImplicitNormals sets the point normals of any dataset to
 * grad f / |grad f| of a vtkImplicitFunction f (vtkSphere, vtkPlane,
 * vtkQuadric, vtkImplicitBoolean, ...), evaluated at each point. On the
 * surface f = 0 this is the exact surface normal: for a vtkSphere it is
 * (p - c)/|p - c|, for a vtkPlane it is the plane's normalized normal
 * (Method I, from ax+by+cz+d=0). The normal points towards increasing f, i.e.
 * outward for VTK's functions, which are negative inside; FlipNormals reverses
 * it.
 *
 * A point where the gradient is zero or not finite (a critical point of f, or
 * NaN coordinates) has no normal: it gets (0, 0, 0), the number of such points
 * is reported in a warning, and with ReportInvalid on they are flagged in a
 * uint8 point array "InvalidNormals" (1 = no normal).
 *
 * The output is the input with a point array "Normals" added and set as the
 * active normals; every input array is kept. The function is evaluated
 * serially because vtkImplicitFunction subclasses are not all thread-safe
 * (vtkImplicitPolyDataDistance, for one, shares a locator).
 *
 * @sa vtkSurfaceNormals vtkImplicitFunction vtkSphere vtkPlane vtkQuadric
 */
#ifndef vtkImplicitNormals_h
#define vtkImplicitNormals_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

class vtkImplicitFunction;

class LOCALILLUMINATIONFILTERS_EXPORT vtkImplicitNormals : public vtkDataSetAlgorithm
{
public:
  static vtkImplicitNormals* New();
  vtkTypeMacro(vtkImplicitNormals, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The implicit function whose gradient gives the normals. Required: the
   * filter reports an error and produces no output without one.
   * Default: nullptr.
   */
  virtual void SetImplicitFunction(vtkImplicitFunction* function);
  vtkGetObjectMacro(ImplicitFunction, vtkImplicitFunction);
  ///@}

  ///@{
  /**
   * Reverse every normal (point towards decreasing f). Default: false.
   */
  vtkSetMacro(FlipNormals, bool);
  vtkGetMacro(FlipNormals, bool);
  vtkBooleanMacro(FlipNormals, bool);
  ///@}

  ///@{
  /**
   * Add a uint8 point array "InvalidNormals", 1 where the gradient is zero or
   * not finite. Default: false.
   */
  vtkSetMacro(ReportInvalid, bool);
  vtkGetMacro(ReportInvalid, bool);
  vtkBooleanMacro(ReportInvalid, bool);
  ///@}

  ///@{
  /**
   * Precision of the "Normals" array: vtkAlgorithm::SINGLE_PRECISION (float),
   * DOUBLE_PRECISION (double) or DEFAULT_PRECISION (that of the input points;
   * float when the input has no points array). Default: DEFAULT_PRECISION.
   */
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  /**
   * Number of points without a normal in the last execution.
   */
  vtkGetMacro(NumberOfInvalidPoints, vtkIdType);

  /**
   * Includes the implicit function's modification time.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkImplicitNormals();
  ~vtkImplicitNormals() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkImplicitFunction* ImplicitFunction = nullptr;
  bool FlipNormals = false;
  bool ReportInvalid = false;
  int OutputPrecision = DEFAULT_PRECISION;
  vtkIdType NumberOfInvalidPoints = 0;

private:
  vtkImplicitNormals(const vtkImplicitNormals&) = delete;
  void operator=(const vtkImplicitNormals&) = delete;
};

#endif
