// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LightingInputs.h
 * @brief Internal helpers shared by vtkReflectionVectors and vtkPhongShading:
 * resolving lights, camera and eye; fetching point normals and coordinates as
 * float/double arrays; walking composite inputs; chunked vtkSMPTools loops
 * with progress and abort. Not installed.
 */
#ifndef LI_VTK_LIGHTING_INPUTS_H
#define LI_VTK_LIGHTING_INPUTS_H

#include "VtkCompatibility.h"

#include "li/PhongShading.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

class vtkCamera;
class vtkDataObject;
class vtkDataSet;
class vtkLightCollection;
class vtkRenderer;

namespace li
{
namespace vtk
{
namespace detail
{

/// Lights and viewer of one execution, in world space.
struct Scene
{
  std::vector<li::Light<double>> lights; ///< switched-off lights removed
  std::vector<int> indices;              ///< collection index of each light (for array names)
  bool parallel = false;                 ///< parallel projection: one eye direction
  glm::dvec3 eye{ 0.0, 0.0, 1.0 };       ///< eye position (perspective)
  glm::dvec3 toEye{ 0.0, 0.0, 1.0 };     ///< unit vector to the eye (parallel projection)
};

/// One execution of vtkReflectionVectors or vtkPhongShading (see
/// vtkLightingAlgorithm::BeginExecution and ExecuteDataSets).
struct Execution
{
  vtkDataObject* input = nullptr;
  vtkDataObject* output = nullptr;
  Scene scene;           ///< the lights and the viewer
  std::string result;    ///< what the filter computes, for messages
  vtkIdType invalid = 0; ///< points without a usable normal, summed over datasets
  bool aborted = false;
};

/// The viewer when no vtkCamera is given: a perspective camera at `position`
/// looking at `focalPoint` with `viewUp`, which also places headlights and
/// camera lights (as in pvbatch, where a filter has no view).
struct EyeFrame
{
  const double* position;
  const double* focalPoint;
  const double* viewUp;
};

/**
 * Resolves the filter inputs: lights = `lights` if set, else the renderer's
 * lights; camera = `camera` if set, else the renderer's active camera (only if
 * the renderer has one), else a camera made from `eye`; the eye = the
 * camera's position (or, for a parallel projection, the direction
 * Position - FocalPoint). Returns false with an error naming the light and
 * field.
 */
bool ResolveScene(vtkLightCollection* lights,
  vtkRenderer* renderer,
  vtkCamera* camera,
  const EyeFrame& eye,
  Scene& scene,
  std::string& error);

/// The latest MTime of the collection, its lights, the renderer, its lights and camera, and the
/// camera.
vtkMTimeType LightingMTime(vtkLightCollection* lights, vtkRenderer* renderer, vtkCamera* camera);

/// Point normals and coordinates of a dataset, each a 3-component vtkFloatArray or vtkDoubleArray
/// (other types and layouts are copied into a vtkDoubleArray).
struct PointInputs
{
  vtkSmartPointer<vtkDataArray> normals;
  vtkSmartPointer<vtkDataArray> points;
};

/// Checks and converts `normals` (input array 0 of the filter, fetched with its `association`)
/// and fetches the points of the dataset.
bool FetchPointInputs(vtkDataArray* normals,
  int association,
  vtkDataSet* input,
  PointInputs& out,
  std::string& error);

/// Calls f(const float*) or f(const double*) with the array's raw tuples.
template<typename F>
void WithTuples(vtkDataArray* array, F&& f)
{
  if (auto* fa = vtkFloatArray::SafeDownCast(array))
  {
    f(static_cast<const float*>(fa->GetPointer(0)));
  }
  else
  {
    f(static_cast<const double*>(vtkDoubleArray::SafeDownCast(array)->GetPointer(0)));
  }
}

/**
 * Runs body(begin, end) over [0, n) with vtkSMPTools::For, in chunks between
 * which progress is reported (progress = base + scale * done / n) and
 * CheckAbort is called. Results do not depend on the SMP backend as long as
 * body writes per point only. Returns false when aborted.
 */
template<typename Body>
bool ForChunks(vtkAlgorithm* self, vtkIdType n, double base, double scale, Body&& body)
{
  const vtkIdType chunk = std::max<vtkIdType>(vtkIdType(1) << 18, n / 10);
  for (vtkIdType begin = 0; begin < n; begin += chunk)
  {
    self->UpdateProgress(base + scale * static_cast<double>(begin) / static_cast<double>(n));
    if (li::vtk::CheckAbort(self))
    {
      return false;
    }
    const vtkIdType end = std::min(n, begin + chunk);
    vtkSMPTools::For(begin, end, body);
  }
  return true;
}

/**
 * Applies process(inputBlock, outputBlock, progressBase, progressScale) to the
 * input dataset, or to each vtkDataSet leaf of a composite input; the output
 * is a shallow copy of the input (same structure, every input array kept)
 * before process adds its arrays. Returns false when process does.
 */
bool ForEachDataSet(vtkDataObject* input,
  vtkDataObject* output,
  const std::function<bool(vtkDataSet*, vtkDataSet*, double, double)>& process);

} // namespace detail
} // namespace vtk
} // namespace li

#endif
