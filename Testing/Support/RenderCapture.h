// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RenderCapture.h
 * @brief Offscreen render windows for tests, and their pixels as an
 * OpenImageIO image.
 */
#ifndef LI_TESTING_RENDER_CAPTURE_H
#define LI_TESTING_RENDER_CAPTURE_H

#include <OpenImageIO/imagebuf.h>

#include "vtkSmartPointer.h"

class vtkRenderWindow;

namespace li::testing
{

/// An offscreen window of the given size with multisampling off, as baseline
/// images need (Mesa's llvmpipe is then pixel-identical across runs).
vtkSmartPointer<vtkRenderWindow> MakeOffscreenWindow(int width, int height);

/// Renders the window and returns its RGB pixels, top row first, as floats in
/// [0, 1].
OIIO::ImageBuf Capture(vtkRenderWindow* window);

} // namespace li::testing

#endif
