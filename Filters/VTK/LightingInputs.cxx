// SPDX-License-Identifier: BSD-3-Clause
#include "LightingInputs.h"

#include "vtkNew.h"

#include "CompositeLeaves.h"
#include "PhongMapping.h"

#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"

namespace li
{
namespace vtk
{
namespace detail
{

bool ResolveScene(vtkLightCollection* lights,
  vtkRenderer* renderer,
  vtkCamera* camera,
  const EyeFrame& eye,
  Scene& scene,
  std::string& error)
{
  scene = Scene{};
  if (!camera && renderer && renderer->IsActiveCameraCreated())
  {
    camera = renderer->GetActiveCamera();
  }
  vtkNew<vtkCamera> eyeCamera;
  if (!camera)
  {
    const glm::dvec3 p(eye.position[0], eye.position[1], eye.position[2]);
    const glm::dvec3 f(eye.focalPoint[0], eye.focalPoint[1], eye.focalPoint[2]);
    const glm::dvec3 up(eye.viewUp[0], eye.viewUp[1], eye.viewUp[2]);
    if (!li::IsFinite(p) || !li::IsFinite(f) || !li::IsFinite(up))
    {
      error = "EyePosition, EyeFocalPoint and EyeViewUp must be finite";
      return false;
    }
    if (!li::SafeNormalize(p - f).Ok() || !li::SafeNormalize(glm::cross(p - f, up)).Ok())
    {
      error =
        "EyePosition and EyeFocalPoint must differ, and EyeViewUp must not be parallel to the view "
        "direction";
      return false;
    }
    eyeCamera->SetPosition(eye.position);
    eyeCamera->SetFocalPoint(eye.focalPoint);
    eyeCamera->SetViewUp(eye.viewUp);
    camera = eyeCamera;
  }
  if (!lights && renderer)
  {
    lights = renderer->GetLights();
  }
  if (camera)
  {
    const double* p = camera->GetPosition();
    const double* f = camera->GetFocalPoint();
    scene.eye = glm::dvec3(p[0], p[1], p[2]);
    scene.parallel = camera->GetParallelProjection() != 0;
    const li::NormalResult<double> d = li::SafeNormalize(scene.eye - glm::dvec3(f[0], f[1], f[2]));
    if (!li::IsFinite(scene.eye) || (scene.parallel && !d.Ok()))
    {
      error = "the camera's Position and FocalPoint must be finite and distinct";
      return false;
    }
    scene.toEye = d.normal;
  }
  return ConvertLights(lights, camera, scene.lights, scene.indices, error);
}

vtkMTimeType LightingMTime(vtkLightCollection* lights, vtkRenderer* renderer, vtkCamera* camera)
{
  vtkMTimeType t = 0;
  auto addCollection = [&t](vtkLightCollection* c)
  {
    if (!c)
    {
      return;
    }
    t = std::max(t, c->GetMTime());
    vtkCollectionSimpleIterator it;
    c->InitTraversal(it);
    while (vtkLight* light = c->GetNextLight(it))
    {
      t = std::max(t, light->GetMTime());
    }
  };
  addCollection(lights);
  if (renderer)
  {
    t = std::max(t, renderer->GetMTime());
    if (!lights)
    {
      addCollection(renderer->GetLights());
    }
    if (!camera && renderer->IsActiveCameraCreated())
    {
      t = std::max(t, renderer->GetActiveCamera()->GetMTime());
    }
  }
  if (camera)
  {
    t = std::max(t, camera->GetMTime());
  }
  return t;
}

namespace
{
bool IsPlainVectorArray(vtkDataArray* a)
{
  return a && a->GetNumberOfComponents() == 3 &&
    (vtkFloatArray::SafeDownCast(a) || vtkDoubleArray::SafeDownCast(a));
}

vtkSmartPointer<vtkDataArray> AsPlainVectors(vtkDataArray* a)
{
  if (IsPlainVectorArray(a))
  {
    return a;
  }
  auto copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->SetNumberOfComponents(3);
  copy->SetNumberOfTuples(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    copy->SetTuple(i, a->GetTuple(i));
  }
  return copy;
}
} // namespace

bool FetchPointInputs(vtkDataArray* normals,
  int association,
  vtkDataSet* input,
  PointInputs& out,
  std::string& error)
{
  out = PointInputs{};
  const vtkIdType n = input->GetNumberOfPoints();
  if (!normals && n > 0)
  {
    error = "no point normals: the input has no active point normals and no array chosen with "
            "SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name)";
    return false;
  }
  if (normals && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    error = "the normals array \"" + std::string(normals->GetName() ? normals->GetName() : "") +
      "\" is not a point array";
    return false;
  }
  if (normals && normals->GetNumberOfComponents() != 3)
  {
    error = "the normals array \"" + std::string(normals->GetName() ? normals->GetName() : "") +
      "\" has " + std::to_string(normals->GetNumberOfComponents()) + " components, not 3";
    return false;
  }
  if (normals && normals->GetNumberOfTuples() != n)
  {
    error = "the normals array \"" + std::string(normals->GetName() ? normals->GetName() : "") +
      "\" has " + std::to_string(normals->GetNumberOfTuples()) + " tuples, the input has " +
      std::to_string(n) + " points";
    return false;
  }
  if (!normals)
  {
    out.normals = vtkSmartPointer<vtkFloatArray>::New();
    out.normals->SetNumberOfComponents(3);
  }
  else
  {
    out.normals = AsPlainVectors(normals);
  }
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  if (pointSet && pointSet->GetPoints())
  {
    out.points = AsPlainVectors(pointSet->GetPoints()->GetData());
  }
  else
  {
    auto points = vtkSmartPointer<vtkDoubleArray>::New();
    points->SetNumberOfComponents(3);
    points->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      input->GetPoint(i, x);
      points->SetTypedTuple(i, x);
    }
    out.points = points;
  }
  return true;
}

bool ForEachDataSet(vtkDataObject* input,
  vtkDataObject* output,
  const std::function<bool(vtkDataSet*, vtkDataSet*, double, double)>& process)
{
  if (auto* in = vtkDataSet::SafeDownCast(input))
  {
    auto* out = vtkDataSet::SafeDownCast(output);
    out->ShallowCopy(in);
    return process(in, out, 0.0, 1.0);
  }
  auto* in = vtkCompositeDataSet::SafeDownCast(input);
  auto* out = vtkCompositeDataSet::SafeDownCast(output);
  if (!in || !out)
  {
    return false;
  }
  out->CopyStructure(in);
  vtkIdType total = 0;
  ForEachLeaf(in,
    [&total](vtkCompositeDataIterator* it)
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        total += ds->GetNumberOfPoints();
      }
      return true;
    });
  vtkIdType done = 0;
  bool ok = true;
  ForEachLeaf(in,
    [&](vtkCompositeDataIterator* it)
    {
      vtkDataObject* block = it->GetCurrentDataObject();
      vtkSmartPointer<vtkDataObject> copy;
      copy.TakeReference(block->NewInstance());
      copy->ShallowCopy(block);
      out->SetDataSet(it, copy);
      auto* ds = vtkDataSet::SafeDownCast(block);
      if (!ds || !ok)
      {
        return true; // non-dataset leaves, and every leaf after a failure, pass through
      }
      const double scale =
        total > 0 ? static_cast<double>(ds->GetNumberOfPoints()) / static_cast<double>(total) : 0.0;
      const double base = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
      ok = process(ds, vtkDataSet::SafeDownCast(copy), base, scale);
      done += ds->GetNumberOfPoints();
      return true;
    });
  return ok;
}

} // namespace detail
} // namespace vtk
} // namespace li
