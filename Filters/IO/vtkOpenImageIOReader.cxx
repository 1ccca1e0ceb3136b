// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenImageIOReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <cstddef>
#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkOpenImageIOReader);

namespace
{
// The configuration every open uses: alpha as stored, not premultiplied.
OIIO::ImageSpec OpenConfiguration()
{
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

bool IsUInt8(const OIIO::ImageSpec& spec)
{
  return spec.format.basetype == OIIO::TypeDesc::UINT8;
}

// OIIO's message after a failed open: the global error, or a generic text
// when OIIO set none.
std::string GlobalError()
{
  std::string message = OIIO::geterror();
  return message.empty() ? std::string("OpenImageIO reported no message") : message;
}
} // namespace

//------------------------------------------------------------------------------
vtkOpenImageIOReader::vtkOpenImageIOReader()
{
  this->SetDataScalarTypeToFloat();
  this->FileLowerLeft = 1;
}

//------------------------------------------------------------------------------
vtkOpenImageIOReader::~vtkOpenImageIOReader() = default;

//------------------------------------------------------------------------------
int vtkOpenImageIOReader::CanReadFile(const char* fname)
{
  if (!fname || !fname[0])
  {
    return 0;
  }
  auto input = OIIO::ImageInput::create(fname);
  const bool valid = input && input->valid_file(fname);
  OIIO::geterror(); // clear what create() may have left
  return valid ? 3 : 0;
}

//------------------------------------------------------------------------------
const char* vtkOpenImageIOReader::GetFileExtensions()
{
  if (this->Extensions.empty())
  {
    // "openexr:exr,sxr,mxr;tiff:tif,tiff,tx;..."
    const std::string list = OIIO::get_string_attribute("extension_list");
    std::istringstream formats(list);
    std::string format;
    while (std::getline(formats, format, ';'))
    {
      const std::size_t colon = format.find(':');
      std::istringstream extensions(colon == std::string::npos ? "" : format.substr(colon + 1));
      std::string extension;
      while (std::getline(extensions, extension, ','))
      {
        if (!extension.empty())
        {
          this->Extensions += (this->Extensions.empty() ? "." : " .") + extension;
        }
      }
    }
  }
  return this->Extensions.c_str();
}

//------------------------------------------------------------------------------
void vtkOpenImageIOReader::Fail(const std::string& what, unsigned long errorCode)
{
  vtkErrorMacro(<< "cannot read \"" << (this->FileName ? this->FileName : "") << "\": " << what);
  this->SetErrorCode(errorCode);
  this->ChannelNames.clear();
  this->FormatName.clear();
  this->DataExtent[0] = this->DataExtent[2] = this->DataExtent[4] = 0;
  this->DataExtent[1] = this->DataExtent[3] = this->DataExtent[5] = -1;
  if (auto* output = vtkImageData::SafeDownCast(this->GetOutputDataObject(0)))
  {
    output->Initialize();
  }
}

//------------------------------------------------------------------------------
void vtkOpenImageIOReader::ExecuteInformation()
{
  if (!this->FileName || !this->FileName[0])
  {
    this->Fail("no FileName set", vtkErrorCode::NoFileNameError);
    return;
  }
  const OIIO::ImageSpec config = OpenConfiguration();
  auto input = OIIO::ImageInput::open(this->FileName, &config);
  if (!input)
  {
    this->Fail(GlobalError(), vtkErrorCode::CannotOpenFileError);
    return;
  }
  const OIIO::ImageSpec& spec = input->spec(0, 0);
  if (spec.deep)
  {
    this->Fail("deep images are not supported", vtkErrorCode::FileFormatError);
    return;
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.depth <= 0 || spec.nchannels <= 0)
  {
    this->Fail("the header gives no pixels", vtkErrorCode::FileFormatError);
    return;
  }
  this->FormatName = input->format_name();
  this->ChannelNames.clear();
  for (int c = 0; c < spec.nchannels; ++c)
  {
    this->ChannelNames += (c ? " " : "") + std::string(spec.channel_name(c));
  }
  this->DataExtent[0] = 0;
  this->DataExtent[1] = spec.width - 1;
  this->DataExtent[2] = 0;
  this->DataExtent[3] = spec.height - 1;
  this->DataExtent[4] = 0;
  this->DataExtent[5] = spec.depth - 1;
  this->SetDataSpacing(1.0, 1.0, 1.0);
  this->SetDataOrigin(0.0, 0.0, 0.0);
  this->SetNumberOfScalarComponents(spec.nchannels);
  this->SetDataScalarType(IsUInt8(spec) ? VTK_UNSIGNED_CHAR : VTK_FLOAT);
}

//------------------------------------------------------------------------------
int vtkOpenImageIOReader::RequestInformation(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  outputVector->GetInformationObject(0)->Remove(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkOpenImageIOReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  auto* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    return 0;
  }
  const OIIO::ImageSpec config = OpenConfiguration();
  auto input = OIIO::ImageInput::open(this->FileName ? this->FileName : "", &config);
  if (!input)
  {
    this->Fail(GlobalError(), vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  const OIIO::ImageSpec spec = input->spec(0, 0);
  // The file may have changed since RequestInformation.
  if (spec.width - 1 != this->DataExtent[1] || spec.height - 1 != this->DataExtent[3] ||
    spec.depth - 1 != this->DataExtent[5] || spec.nchannels != this->NumberOfScalarComponents ||
    IsUInt8(spec) != (this->DataScalarType == VTK_UNSIGNED_CHAR))
  {
    this->Fail(
      "the file changed between reading its header and its pixels", vtkErrorCode::FileFormatError);
    return 0;
  }
  const bool bytes = IsUInt8(spec);
  output->SetExtent(0, spec.width - 1, 0, spec.height - 1, 0, spec.depth - 1);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->AllocateScalars(bytes ? VTK_UNSIGNED_CHAR : VTK_FLOAT, spec.nchannels);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  scalars->SetName("ImageScalars");
  for (int c = 0; c < spec.nchannels; ++c)
  {
    scalars->SetComponentName(c, std::string(spec.channel_name(c)).c_str());
  }

  // The flip: the file's scanline 0 (its top) goes to VTK's last row, through
  // a negative y stride from the last row's start.
  const OIIO::stride_t pixel = static_cast<OIIO::stride_t>(spec.nchannels) * (bytes ? 1 : 4);
  const OIIO::stride_t row = pixel * spec.width;
  const OIIO::stride_t slice = row * spec.height;
  char* data = static_cast<char*>(scalars->GetVoidPointer(0));
  char* lastRow = data + row * (spec.height - 1);
  if (!input->read_image(0,
        0,
        0,
        spec.nchannels,
        bytes ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT,
        lastRow,
        pixel,
        -row,
        slice))
  {
    std::string message = input->geterror();
    this->Fail(message.empty() ? GlobalError() : message, vtkErrorCode::FileFormatError);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenImageIOReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FormatName: " << this->FormatName << "\n";
  os << indent << "ChannelNames: " << this->ChannelNames << "\n";
}
