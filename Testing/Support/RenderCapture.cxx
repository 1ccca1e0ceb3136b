// SPDX-License-Identifier: BSD-3-Clause
#include "RenderCapture.h"

#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <OpenImageIO/imagebufalgo.h>

namespace li::testing
{

vtkSmartPointer<vtkRenderWindow> MakeOffscreenWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

OIIO::ImageBuf Capture(vtkRenderWindow* window)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const int width = dims[0];
  const int height = dims[1];
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf bottomUp(spec);
  // VTK's rows start at the bottom; images are stored top row first.
  const OIIO::stride_t row = static_cast<OIIO::stride_t>(width) * 3;
  bottomUp.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, pixels, OIIO::AutoStride, row);
  OIIO::ImageBuf topDown = OIIO::ImageBufAlgo::flip(bottomUp);
  OIIO::ImageBuf result;
  result.copy(topDown, OIIO::TypeDesc::FLOAT);
  return result;
}

} // namespace li::testing
