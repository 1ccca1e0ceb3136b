// SPDX-License-Identifier: BSD-3-Clause
// The image comparison catches a 5% tint of a lit sphere and passes a
// one-pixel change; missing baselines and size mismatches fail.
#include "ImageCompare.h"

#include "li/PhongShading.h"

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace
{
/// A 200x200 Phong-lit sphere drawn with the core (no renderer needed).
OIIO::ImageBuf LitSphere()
{
  const int size = 200;
  OIIO::ImageBuf image(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  li::Material<double> material;
  material.ka = glm::dvec3(0.1);
  material.kd = glm::dvec3(0.8, 0.5, 0.3);
  material.ks = glm::dvec3(0.3);
  material.shininess = 20;
  li::Light<double> light;
  light.type = li::LightType::Distant;
  light.toLight = glm::dvec3(1, 1, 2);
  const std::vector<li::Light<double>> lights{ light };
  li::ShadingOptions<double> options;
  options.globalAmbient = glm::dvec3(0.2);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const double u = (x + 0.5) / size * 2 - 1, v = 1 - (y + 0.5) / size * 2;
      float rgb[3] = { 0.05f, 0.05f, 0.1f };
      if (u * u + v * v < 0.81)
      {
        const glm::dvec3 p(u, v, std::sqrt(0.81 - u * u - v * v));
        const li::ShadeResult<double> r = li::PhongShading({ p, p, glm::dvec3(0, 0, 1) },
          material,
          li::Span<const li::Light<double>>(lights),
          options);
        for (int c = 0; c < 3; ++c)
        {
          rgb[c] = static_cast<float>(r.color[c]);
        }
      }
      image.setpixel(x, y, rgb);
    }
  }
  // Quantize like a PNG.
  OIIO::ImageBuf quantized;
  quantized.copy(image, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf result;
  result.copy(quantized, OIIO::TypeDesc::FLOAT);
  return result;
}

OIIO::ImageBuf Quantized(const OIIO::ImageBuf& image)
{
  OIIO::ImageBuf q;
  q.copy(image, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf f;
  f.copy(q, OIIO::TypeDesc::FLOAT);
  return f;
}
} // namespace

TEST(ImageCompare, IdenticalImagesMatch)
{
  const OIIO::ImageBuf a = LitSphere();
  const li::testing::ImageComparison c = li::testing::CompareImages(a, a);
  EXPECT_TRUE(c.passed) << c.message;
  EXPECT_EQ(c.failingPixels, 0u);
  EXPECT_EQ(c.totalPixels, 40000u);
}

TEST(ImageCompare, FivePercentTintFails)
{
  const OIIO::ImageBuf a = LitSphere();
  // 5% less red (a warm/cool tint of the whole image).
  const float scale[3] = { 0.95f, 1.0f, 1.0f };
  const OIIO::ImageBuf tinted = Quantized(OIIO::ImageBufAlgo::mul(a, OIIO::cspan<float>(scale)));
  const li::testing::ImageComparison c = li::testing::CompareImages(tinted, a);
  EXPECT_FALSE(c.passed) << c.message;
  // And a 5% brightening of every channel.
  const OIIO::ImageBuf brighter = Quantized(OIIO::ImageBufAlgo::mul(a, 1.05f));
  EXPECT_FALSE(li::testing::CompareImages(brighter, a).passed);
  // A 5% blend towards a tint colour.
  const float tint[3] = { 0.0f, 0.0f, 1.0f };
  const OIIO::ImageBuf blended =
    Quantized(OIIO::ImageBufAlgo::add(OIIO::ImageBufAlgo::mul(a, 0.95f),
      OIIO::ImageBufAlgo::mul(OIIO::ImageBufAlgo::fill(OIIO::cspan<float>(tint), a.roi()), 0.05f)));
  EXPECT_FALSE(li::testing::CompareImages(blended, a).passed);
}

TEST(ImageCompare, OneChangedPixelPasses)
{
  const OIIO::ImageBuf a = LitSphere();
  OIIO::ImageBuf b;
  b.copy(a);
  const float white[3] = { 1, 1, 1 };
  b.setpixel(100, 100, white);
  const li::testing::ImageComparison c = li::testing::CompareImages(b, a);
  EXPECT_TRUE(c.passed) << c.message;
  EXPECT_EQ(c.failingPixels, 1u);
}

TEST(ImageCompare, SizeMismatchFails)
{
  const OIIO::ImageBuf a = LitSphere();
  const OIIO::ImageBuf b = OIIO::ImageBufAlgo::cut(a, OIIO::ROI(0, 100, 0, 100, 0, 1, 0, 3));
  const li::testing::ImageComparison c = li::testing::CompareImages(b, a);
  EXPECT_FALSE(c.passed);
  EXPECT_NE(c.message.find("size mismatch"), std::string::npos) << c.message;
}

TEST(ImageCompare, MissingBaselineFailsAndSaysHowToCreateIt)
{
  if (li::testing::RegeneratingBaselines())
  {
    GTEST_SKIP() << "baselines are being regenerated";
  }
  const std::string name = "NoSuchBaseline_ForTestingOnly";
  ASSERT_FALSE(std::filesystem::exists(li::testing::BaselinePath(name)));
  const li::testing::ImageComparison c = li::testing::CompareWithBaseline(LitSphere(), name);
  EXPECT_FALSE(c.passed);
  EXPECT_NE(c.message.find("missing baseline"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("LI_REGENERATE_BASELINES=1"), std::string::npos) << c.message;
  EXPECT_TRUE(std::filesystem::exists(li::testing::OutputDirectory() + "/" + name + ".actual.png"));
}
