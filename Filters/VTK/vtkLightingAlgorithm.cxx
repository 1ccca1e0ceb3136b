// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLightingAlgorithm.h"

#include "ArrayRecycler.h"
#include "EnvironmentInput.h"
#include "LightingInputs.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTexture.h"

#include <algorithm>

vtkCxxSetObjectMacro(vtkLightingAlgorithm, Lights, vtkLightCollection);
vtkCxxSetObjectMacro(vtkLightingAlgorithm, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkLightingAlgorithm, EnvironmentTexture, vtkTexture);

vtkLightingAlgorithm::vtkLightingAlgorithm()
  : Recycler(new li::vtk::detail::ArrayRecycler)
  , Environment(new li::vtk::EnvironmentCache)
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::NORMALS);
}

vtkLightingAlgorithm::~vtkLightingAlgorithm()
{
  this->SetLights(nullptr);
  this->SetCamera(nullptr);
  this->SetEnvironmentTexture(nullptr);
}

void vtkLightingAlgorithm::SetEnvironmentConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkLightingAlgorithm::SetEnvironmentData(vtkImageData* image)
{
  this->SetInputData(1, image);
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
  vtkMTimeType t = std::max(this->Superclass::GetMTime(),
    li::vtk::detail::LightingMTime(this->Lights, this->Renderer, this->Camera));
  if (this->UsesEnvironment())
  {
    vtkTexture* texture = this->EnvironmentTexture;
    if (!texture && this->Renderer)
    {
      texture = this->Renderer->GetEnvironmentTexture();
    }
    t = std::max(t, li::vtk::EnvironmentTextureMTime(texture));
  }
  return t;
}

int vtkLightingAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkLightingAlgorithm::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    // The environment is one image, whichever piece of the surface this is.
    vtkInformation* info = inputVector[1]->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()),
        6);
    }
  }
  return 1;
}

bool vtkLightingAlgorithm::ResolveEnvironment(vtkInformationVector** inputVector,
  const li::EnvironmentImage*& image,
  li::EnvironmentFrame<double>& frame,
  std::string& error,
  std::string& warning)
{
  image = nullptr;
  error.clear();
  warning.clear();
  const bool port = this->GetNumberOfInputConnections(1) > 0;
  vtkTexture* rendererTexture = this->Renderer ? this->Renderer->GetEnvironmentTexture() : nullptr;
  if (!port && !this->EnvironmentTexture && !rendererTexture)
  {
    return true; // no environment
  }
  std::string source;
  std::string why;
  std::string note;
  bool ok = false;
  if (port || this->EnvironmentTexture)
  {
    source = port ? "the environment image (input port 1)" : "EnvironmentTexture";
    ok = li::vtk::MakeEnvironmentFrame(this->EnvironmentUp,
           this->EnvironmentRight,
           "EnvironmentUp",
           "EnvironmentRight",
           frame,
           why) &&
      (port ? this->Environment->Update(
                vtkImageData::GetData(inputVector[1], 0), this->MaximumEnvironmentSize, why, note)
            : this->Environment->Update(
                this->EnvironmentTexture, this->MaximumEnvironmentSize, why, note));
  }
  else
  {
    source = "the Renderer's environment texture";
    ok = li::vtk::RendererEnvironmentFrame(this->Renderer, frame, why) &&
      this->Environment->Update(rendererTexture, this->MaximumEnvironmentSize, why, note);
  }
  if (!ok)
  {
    error = source + ": " + why;
    return false;
  }
  if (!note.empty())
  {
    warning = source + ": " + note;
  }
  image = &this->Environment->Image();
  return true;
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
  os << indent << "EnvironmentTexture: " << this->EnvironmentTexture << "\n";
  os << indent << "EnvironmentUp: (" << this->EnvironmentUp[0] << ", " << this->EnvironmentUp[1]
     << ", " << this->EnvironmentUp[2] << ")\n";
  os << indent << "EnvironmentRight: (" << this->EnvironmentRight[0] << ", "
     << this->EnvironmentRight[1] << ", " << this->EnvironmentRight[2] << ")\n";
  os << indent << "MaximumEnvironmentSize: " << this->MaximumEnvironmentSize << "\n";
}
