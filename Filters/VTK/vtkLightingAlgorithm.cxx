// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLightingAlgorithm.h"

#include "ArrayRecycler.h"
#include "LightingInputs.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"

#include <algorithm>

vtkCxxSetObjectMacro(vtkLightingAlgorithm, Lights, vtkLightCollection);
vtkCxxSetObjectMacro(vtkLightingAlgorithm, Camera, vtkCamera);

vtkLightingAlgorithm::vtkLightingAlgorithm()
  : Recycler(new li::vtk::detail::ArrayRecycler)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::NORMALS);
}

vtkLightingAlgorithm::~vtkLightingAlgorithm()
{
  this->SetLights(nullptr);
  this->SetCamera(nullptr);
}

void vtkLightingAlgorithm::SetRenderer(vtkRenderer* renderer)
{
  if (this->Renderer != renderer)
  {
    this->Renderer = renderer;
    this->Modified();
  }
}

vtkRenderer* vtkLightingAlgorithm::GetRenderer()
{
  return this->Renderer;
}

void vtkLightingAlgorithm::AddLight(vtkLight* light)
{
  if (!this->Lights)
  {
    vtkNew<vtkLightCollection> lights;
    this->SetLights(lights);
  }
  this->Lights->AddItem(light);
  this->Modified();
}

void vtkLightingAlgorithm::RemoveAllLights()
{
  if (!this->Lights)
  {
    vtkNew<vtkLightCollection> lights;
    this->SetLights(lights);
  }
  this->Lights->RemoveAllItems();
  this->Modified();
}

void vtkLightingAlgorithm::SetReuseOutputArrays(bool reuse)
{
  if (reuse == this->ReuseOutputArrays)
  {
    return;
  }
  this->ReuseOutputArrays = reuse;
  if (!reuse)
  {
    this->Recycler->Clear();
  }
  // No Modified(): the output does not depend on it.
}

vtkIdType vtkLightingAlgorithm::GetNumberOfReusedArrays() const
{
  return static_cast<vtkIdType>(this->Recycler->GetNumberOfReusedArrays());
}

vtkSmartPointer<vtkDataArray> vtkLightingAlgorithm::NewOutputArray(int dataType,
  const char* name,
  int components,
  vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> a = this->ReuseOutputArrays
    ? this->Recycler->Take(dataType, name, components, tuples)
    : li::vtk::detail::ArrayRecycler::NewArray(dataType, name, components, tuples);
  if (!a)
  {
    vtkErrorMacro("Cannot allocate the output array \"" << name << "\" (" << tuples << " tuples of "
                                                        << components << " components).");
  }
  return a;
}

vtkMTimeType vtkLightingAlgorithm::GetMTime()
{
  return std::max(this->Superclass::GetMTime(),
    li::vtk::detail::LightingMTime(this->Lights, this->Renderer, this->Camera));
}

int vtkLightingAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

vtkDataArray* vtkLightingAlgorithm::GetInputNormals(vtkDataSet* input, int& association)
{
  if (vtkDataArray* normals = this->GetInputArrayToProcess(0, input, association))
  {
    return normals;
  }
  vtkInformation* selection = this->GetInputArrayInformation(0);
  const char* name = selection && selection->Has(vtkDataObject::FIELD_NAME())
    ? selection->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const bool namesAnArray = name && *name;
  if (!namesAnArray && !(selection && selection->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE())))
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    return input->GetPointData()->GetNormals();
  }
  return nullptr;
}

bool vtkLightingAlgorithm::BeginExecution(vtkInformationVector** inputVector,
  vtkInformationVector* outputVector,
  const char* result,
  li::vtk::detail::Execution& run)
{
  run = li::vtk::detail::Execution{};
  run.input = vtkDataObject::GetData(inputVector[0], 0);
  run.output = vtkDataObject::GetData(outputVector, 0);
  run.result = result;
  this->NumberOfInvalidPoints = 0;
  if (!run.input || !run.output)
  {
    vtkErrorMacro("Input and output must be vtkDataSet or vtkCompositeDataSet.");
    return false;
  }
  std::string error;
  if (!li::vtk::detail::ResolveScene(this->Lights,
        this->Renderer,
        this->Camera,
        { this->EyePosition, this->EyeFocalPoint, this->EyeViewUp },
        run.scene,
        error))
  {
    this->RefuseExecution(
      run, "Invalid lighting parameters, no " + run.result + " computed: " + error);
    return false;
  }
  return true;
}

int vtkLightingAlgorithm::RefuseExecution(const li::vtk::detail::Execution& run,
  const std::string& message)
{
  run.output->ShallowCopy(run.input); // keep the input's arrays, add none
  vtkErrorMacro(<< message);
  return 0;
}

int vtkLightingAlgorithm::ExecuteDataSets(li::vtk::detail::Execution& run,
  const DataSetFunction& process,
  const char* invalidWhat)
{
  auto withInputs = [&](vtkDataSet* in, vtkDataSet* out, double base, double scale) -> bool
  {
    li::vtk::detail::PointInputs inputs;
    std::string why;
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* normals = this->GetInputNormals(in, association);
    if (!li::vtk::detail::FetchPointInputs(normals, association, in, inputs, why))
    {
      vtkErrorMacro("Cannot compute " << run.result << ": " << why);
      return false;
    }
    return process(in, out, inputs, normals, base, scale);
  };
  const bool ok = li::vtk::detail::ForEachDataSet(run.input, run.output, withInputs);
  this->NumberOfInvalidPoints = run.invalid;
  this->Recycler->EndExecution();
  if (run.aborted)
  {
    return 1;
  }
  if (!ok)
  {
    return 0;
  }
  if (run.invalid > 0)
  {
    vtkWarningMacro(<< run.invalid << " points " << invalidWhat
                    << (this->ReportInvalid ? " and flagged in \"InvalidNormals\"." : "."));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLightingAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lights: " << this->Lights << "\n";
  os << indent << "Renderer: " << this->Renderer.GetPointer() << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "EyePosition: (" << this->EyePosition[0] << ", " << this->EyePosition[1] << ", "
     << this->EyePosition[2] << ")\n";
  os << indent << "EyeFocalPoint: (" << this->EyeFocalPoint[0] << ", " << this->EyeFocalPoint[1]
     << ", " << this->EyeFocalPoint[2] << ")\n";
  os << indent << "EyeViewUp: (" << this->EyeViewUp[0] << ", " << this->EyeViewUp[1] << ", "
     << this->EyeViewUp[2] << ")\n";
  os << indent << "ReportInvalid: " << this->ReportInvalid << "\n";
  os << indent << "NumberOfInvalidPoints: " << this->NumberOfInvalidPoints << "\n";
  os << indent << "ReuseOutputArrays: " << this->ReuseOutputArrays << "\n";
}
