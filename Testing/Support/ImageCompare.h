// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageCompare.h
 * @brief Pixel comparison of rendered images against baselines in
 * Data/Baselines, built on OpenImageIO's ImageBufAlgo::compare.
 *
 * VTK's vtkRegressionTestImage passes a 30% tint (threshold 0.15, 2-pixel
 * shift search): it cannot catch shading regressions. These thresholds are
 * absolute, on the 0-1 scale, per channel, and tight enough that a 5% colour
 * change of a lit sphere fails (TestImageCompare shows it).
 *
 * Baselines: Data/Baselines/<name>.png. On failure the actual image and a
 * difference image (|actual - baseline| x 10) are written to
 * <build>/Testing/Images. A missing baseline fails with a message saying how
 * to create it: set LI_REGENERATE_BASELINES=1 and run the test again, which
 * writes the baseline instead of comparing.
 */
#ifndef LI_TESTING_IMAGE_COMPARE_H
#define LI_TESTING_IMAGE_COMPARE_H

#include <OpenImageIO/imagebuf.h>

#include <cstddef>
#include <string>

namespace li::testing
{

struct ImageThresholds
{
  /// A pixel fails when any channel differs by more than this (0-1 scale).
  float failDifference = 2.0f / 255.0f;
  /// At most this fraction of the pixels may fail (rasterization edge noise).
  double maxFailingFraction = 0.0005;
  /// Mean absolute difference over all channels must stay below this.
  double maxMeanError = 0.25 / 255.0;
};

struct ImageComparison
{
  bool passed = false;
  std::string message; ///< a one-line summary, or why the comparison failed
  double meanError = 0;
  double rmsError = 0;
  double maxError = 0;
  std::size_t failingPixels = 0;
  std::size_t totalPixels = 0;
};

/// Compares two images of the same size and channel count.
ImageComparison CompareImages(const OIIO::ImageBuf& actual,
  const OIIO::ImageBuf& baseline,
  const ImageThresholds& thresholds = {});

/**
 * Compares `actual` with Data/Baselines/<name>.png (see the file comment),
 * writing the actual and difference images into the build tree on failure, or
 * writing the baseline when LI_REGENERATE_BASELINES is set.
 */
ImageComparison CompareWithBaseline(const OIIO::ImageBuf& actual,
  const std::string& name,
  const ImageThresholds& thresholds = {});

/**
 * Reads Data/Baselines/<name>.png as float RGB. Never regenerates: tests that
 * check that a wrong image fails compare with this, so that a regeneration
 * run cannot overwrite a baseline with their deliberately wrong images.
 * Returns an uninitialized buffer (and a message in `error`) when missing.
 */
OIIO::ImageBuf ReadBaseline(const std::string& name, std::string& error);

/// True when LI_REGENERATE_BASELINES is set to anything but "" or "0": then
/// CompareWithBaseline writes baselines instead of comparing.
bool RegeneratingBaselines();

/// Path of the baseline of `name` (whether or not it exists).
std::string BaselinePath(const std::string& name);

/// Directory in the build tree where actual and difference images go.
std::string OutputDirectory();

} // namespace li::testing

#endif
