// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenImageIONetworkSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenImageIOReader.h"
#include "vtkPVSession.h"
#include "vtkProcessModule.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkOpenImageIONetworkSource);

namespace
{
// The tag of the client-to-render-server message (vtkNetworkImageSource uses 0x287823).
const int ImageTag = 0x4c4931;
} // namespace

//------------------------------------------------------------------------------
vtkOpenImageIONetworkSource::vtkOpenImageIONetworkSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkOpenImageIONetworkSource::~vtkOpenImageIONetworkSource()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkOpenImageIONetworkSource::UpdateImage()
{
  if (this->GetMTime() < this->UpdateImageTime || !this->FileName || !this->FileName[0])
  {
    return;
  }
  auto* processModule = vtkProcessModule::GetProcessModule();
  auto* session =
    processModule ? vtkPVSession::SafeDownCast(processModule->GetActiveSession()) : nullptr;
  if (!session)
  {
    vtkErrorMacro("the active session must be a vtkPVSession");
    return;
  }
  const vtkPVSession::ServerFlags roles = session->GetProcessRoles();
  if ((roles & vtkPVSession::CLIENT) != 0)
  {
    vtkNew<vtkOpenImageIOReader> reader;
    reader->SetFileName(this->FileName);
    reader->Update(); // a failure is the reader's error, and an empty image
    this->Buffer->ShallowCopy(reader->GetOutput());
    if (auto* renderServer = session->GetController(vtkPVSession::RENDER_SERVER))
    {
      renderServer->Send(this->Buffer.Get(), 1, ImageTag);
    }
  }
  else if ((roles & (vtkPVSession::RENDER_SERVER | vtkPVSession::RENDER_SERVER_ROOT)) != 0)
  {
    if (auto* client = session->GetController(vtkPVSession::CLIENT))
    {
      client->Receive(this->Buffer.Get(), 1, ImageTag);
    }
  }
  auto* global = vtkMultiProcessController::GetGlobalController();
  if (global && global->GetNumberOfProcesses() > 1)
  {
    global->Broadcast(this->Buffer.Get(), 0);
  }
  this->UpdateImageTime.Modified();
}

//------------------------------------------------------------------------------
int vtkOpenImageIONetworkSource::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Buffer->GetExtent(), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkOpenImageIONetworkSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->ShallowCopy(this->Buffer);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenImageIONetworkSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
