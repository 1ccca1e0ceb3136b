// SPDX-License-Identifier: BSD-3-Clause
#include "ImageCompare.h"

#include <OpenImageIO/imagebufalgo.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace li::testing
{

std::string BaselinePath(const std::string& name)
{
  return std::string(LI_BASELINE_DIR) + "/" + name + ".png";
}

bool RegeneratingBaselines()
{
  const char* regenerate = std::getenv("LI_REGENERATE_BASELINES");
  return regenerate && *regenerate && std::string(regenerate) != "0";
}

std::string OutputDirectory()
{
  return LI_TEST_OUTPUT_DIR;
}

ImageComparison CompareImages(const OIIO::ImageBuf& actual,
  const OIIO::ImageBuf& baseline,
  const ImageThresholds& thresholds)
{
  ImageComparison result;
  const OIIO::ImageSpec& a = actual.spec();
  const OIIO::ImageSpec& b = baseline.spec();
  if (a.width != b.width || a.height != b.height || a.nchannels != b.nchannels)
  {
    std::ostringstream os;
    os << "size mismatch: actual " << a.width << "x" << a.height << "x" << a.nchannels
       << ", baseline " << b.width << "x" << b.height << "x" << b.nchannels;
    result.message = os.str();
    return result;
  }
  const OIIO::ImageBufAlgo::CompareResults c = OIIO::ImageBufAlgo::compare(
    actual, baseline, thresholds.failDifference, thresholds.failDifference);
  // CompareResults::error is set whenever some pixel fails the threshold,
  // so errors of the comparison itself are read from the buffers.
  if (actual.has_error() || baseline.has_error())
  {
    result.message = "OpenImageIO compare failed: " + actual.geterror() + baseline.geterror();
    return result;
  }
  result.meanError = c.meanerror;
  result.rmsError = c.rms_error;
  result.maxError = c.maxerror;
  result.failingPixels = static_cast<std::size_t>(c.nfail);
  result.totalPixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  const double allowed = thresholds.maxFailingFraction * static_cast<double>(result.totalPixels);
  result.passed = static_cast<double>(result.failingPixels) <= allowed &&
    result.meanError <= thresholds.maxMeanError;
  std::ostringstream os;
  os << (result.passed ? "match" : "MISMATCH") << ": " << result.failingPixels << " of "
     << result.totalPixels << " pixels differ by more than " << thresholds.failDifference * 255.0f
     << "/255 (allowed " << static_cast<std::size_t>(allowed) << "), mean error "
     << result.meanError * 255.0 << "/255 (allowed " << thresholds.maxMeanError * 255.0
     << "/255), max error " << result.maxError * 255.0 << "/255";
  result.message = os.str();
  return result;
}

OIIO::ImageBuf ReadBaseline(const std::string& name, std::string& error)
{
  const std::string path = BaselinePath(name);
  OIIO::ImageBuf baseline(path);
  if (!std::filesystem::exists(path) || !baseline.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    error = "cannot read baseline " + path + ": " + baseline.geterror();
    return OIIO::ImageBuf();
  }
  error.clear();
  return baseline;
}

namespace
{
bool Write(const OIIO::ImageBuf& image, const std::string& path, std::string& error)
{
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  if (!image.write(path))
  {
    error = "cannot write " + path + ": " + image.geterror();
    return false;
  }
  return true;
}
} // namespace

ImageComparison CompareWithBaseline(const OIIO::ImageBuf& actual,
  const std::string& name,
  const ImageThresholds& thresholds)
{
  const std::string baselinePath = BaselinePath(name);
  if (RegeneratingBaselines())
  {
    ImageComparison result;
    std::string error;
    result.passed = Write(actual, baselinePath, error);
    result.message = result.passed ? "baseline regenerated: " + baselinePath : error;
    return result;
  }
  const std::string actualPath = OutputDirectory() + "/" + name + ".actual.png";
  if (!std::filesystem::exists(baselinePath))
  {
    ImageComparison result;
    std::string error;
    Write(actual, actualPath, error);
    result.message = "missing baseline " + baselinePath + " (the rendered image is at " +
      actualPath +
      "); to create it, inspect that image and rerun the test with LI_REGENERATE_BASELINES=1";
    return result;
  }
  std::string readError;
  const OIIO::ImageBuf baseline = ReadBaseline(name, readError);
  if (!readError.empty())
  {
    ImageComparison result;
    result.message = readError;
    return result;
  }
  ImageComparison result = CompareImages(actual, baseline, thresholds);
  if (!result.passed)
  {
    std::string error;
    Write(actual, actualPath, error);
    if (actual.spec().width == baseline.spec().width &&
      actual.spec().height == baseline.spec().height &&
      actual.spec().nchannels == baseline.spec().nchannels)
    {
      OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, baseline);
      diff = OIIO::ImageBufAlgo::mul(diff, 10.0f);
      Write(diff, OutputDirectory() + "/" + name + ".diff.png", error);
    }
    result.message += "\n  baseline: " + baselinePath + "\n  actual:   " + actualPath +
      "\n  diff x10: " + OutputDirectory() + "/" + name + ".diff.png" +
      (error.empty() ? "" : "\n  " + error);
  }
  return result;
}

} // namespace li::testing
