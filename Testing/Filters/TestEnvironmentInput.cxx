// SPDX-License-Identifier: BSD-3-Clause
// li::vtk::EnvironmentFromImage / EnvironmentFromTexture and EnvironmentCache:
// the rules of EnvironmentInput.h, one by one, with their messages.
#include "EnvironmentImages.h"
#include "EnvironmentInput.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
using li::testing::ConstantEnvironment;
using li::testing::CubeMapEnvironment;
using li::testing::MakeEnvironmentImage;

::testing::AssertionResult Contains(const std::string& text, const std::string& part)
{
  if (text.find(part) != std::string::npos)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

struct Converted
{
  bool ok = false;
  li::EnvironmentImage image;
  std::string error, warning;
};

Converted FromImage(vtkImageData* image, int maximumSize = 0)
{
  Converted c;
  c.ok = li::vtk::EnvironmentFromImage(image, maximumSize, c.image, c.error, c.warning);
  return c;
}

Converted FromTexture(vtkTexture* texture, int maximumSize = 0)
{
  Converted c;
  c.ok = li::vtk::EnvironmentFromTexture(texture, maximumSize, c.image, c.error, c.warning);
  return c;
}

/// Face f filled with the value f.
vtkSmartPointer<vtkTexture> CubeTexture(int faces, int size, int oddFace = -1, int oddSize = 0)
{
  return CubeMapEnvironment(
    faces, size, [](int f, int) { return f; }, oddFace, oddSize);
}
} // namespace

TEST(EnvironmentInput, FloatImageIsLinearAndKeepsItsTexels)
{
  // 4 x 2, texel t = (t, 2t, -t/4): rows from row 0, the points' order.
  const auto image = MakeEnvironmentImage<vtkFloatArray>(
    4, 2, 1, 3, [](vtkIdType t, int c) { return float(t) * (c + 1); });
  const Converted c = FromImage(image);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.warning, "");
  EXPECT_EQ(c.image.layout, li::EnvironmentLayout::Equirectangular);
  ASSERT_EQ(c.image.width, 4);
  ASSERT_EQ(c.image.height, 2);
  EXPECT_EQ(c.image.Texel(0, 1, 0), glm::vec3(1, 2, 3));
  EXPECT_EQ(c.image.Texel(0, 2, 1), glm::vec3(6, 12, 18));
}

TEST(EnvironmentInput, UnsignedCharIsSrgbOthersAreLinear)
{
  const auto bytes = MakeEnvironmentImage<vtkUnsignedCharArray>(
    2, 1, 1, 3, [](vtkIdType t, int c) { return t == 0 ? 128.0 * (c == 0) : 255.0; });
  const Converted c = FromImage(bytes);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.image.Texel(0, 0, 0), glm::vec3(float(li::SrgbToLinear(128.0 / 255.0)), 0, 0));
  EXPECT_NEAR(c.image.Texel(0, 0, 0).x, 0.2158605, 1e-6);
  EXPECT_EQ(c.image.Texel(0, 1, 0), glm::vec3(1));
  // double: linear, rounded to float.
  const auto doubles =
    MakeEnvironmentImage<vtkDoubleArray>(1, 1, 1, 1, [](vtkIdType, int) { return 0.5; });
  const Converted d = FromImage(doubles);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.image.Texel(0, 0, 0), glm::vec3(0.5f));
  // unsigned short: normalized by 65535, linear.
  const auto shorts = MakeEnvironmentImage<vtkUnsignedShortArray>(
    1, 1, 1, 4, [](vtkIdType, int c) { return 65535.0 / (c + 1); });
  const Converted s = FromImage(shorts);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_NEAR(s.image.Texel(0, 0, 0).x, 1.0, 1e-7);
  EXPECT_NEAR(s.image.Texel(0, 0, 0).y, 0.5, 1e-4);
  EXPECT_NEAR(s.image.Texel(0, 0, 0).z, 1.0 / 3.0, 1e-4);
  // signed integers: refused, naming the type.
  const auto ints =
    MakeEnvironmentImage<vtkIntArray>(1, 1, 1, 3, [](vtkIdType, int) { return 1.0; });
  const Converted i = FromImage(ints);
  EXPECT_FALSE(i.ok);
  EXPECT_TRUE(Contains(i.error, "scalars are of type int"));
  EXPECT_TRUE(i.image.Empty());
}

TEST(EnvironmentInput, BadImagesAreErrorsNamingTheProblem)
{
  EXPECT_TRUE(Contains(FromImage(nullptr).error, "is missing"));
  EXPECT_TRUE(FromImage(ConstantEnvironment(1, 1, 1, 4, 2)).ok);
  vtkNew<vtkImageData> empty;
  EXPECT_TRUE(Contains(FromImage(empty).error, "has no points"));
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(4, 2, 1);
  EXPECT_TRUE(Contains(FromImage(noScalars).error, "has no point scalars"));
  const auto volume =
    MakeEnvironmentImage<vtkFloatArray>(4, 2, 3, 3, [](vtkIdType, int) { return 1.0; });
  const Converted v = FromImage(volume);
  EXPECT_FALSE(v.ok);
  EXPECT_TRUE(Contains(v.error, "is 3-D (4 x 2 x 3 points)"));
  const auto five =
    MakeEnvironmentImage<vtkFloatArray>(4, 2, 1, 5, [](vtkIdType, int) { return 1.0; });
  EXPECT_TRUE(Contains(FromImage(five).error, "scalars have 5 components"));
  // An image in the x-z plane is 2-D: its non-unit dimensions are taken.
  const Converted xz =
    FromImage(MakeEnvironmentImage<vtkFloatArray>(4, 1, 2, 3, [](vtkIdType, int) { return 1.0; }));
  ASSERT_TRUE(xz.ok) << xz.error;
  EXPECT_EQ(xz.image.width, 4);
  EXPECT_EQ(xz.image.height, 2);
}

TEST(EnvironmentInput, WarnsOfNonFiniteTexelsAndDownsampling)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto image = MakeEnvironmentImage<vtkFloatArray>(
    8, 4, 1, 3, [&](vtkIdType t, int c) { return (t == 3 || t == 9) && c == 1 ? nan : 1.0f; });
  Converted c = FromImage(image);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.warning, "2 environment texels were NaN or Inf and were replaced by 0");
  EXPECT_EQ(c.image.Texel(0, 3, 0), glm::vec3(0));
  c = FromImage(image, 2);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.warning,
    "2 environment texels were NaN or Inf and were replaced by 0; the environment was "
    "downsampled from 8 x 4 to 2 x 1 texels (2 2x2 halvings) to fit the size limit of 2");
  EXPECT_EQ(c.image.width, 2);
  const Converted fits = FromImage(ConstantEnvironment(1, 1, 1, 8, 4), 8);
  EXPECT_EQ(fits.warning, "");
  EXPECT_EQ(fits.image.width, 8);
}

TEST(EnvironmentInput, TexturesEquirectangularAndCubeMap)
{
  EXPECT_TRUE(Contains(FromTexture(nullptr).error, "no environment texture"));
  vtkNew<vtkTexture> unconnected;
  EXPECT_TRUE(Contains(FromTexture(unconnected).error, "has no input image"));
  // Equirectangular through a pipeline connection: the producer is updated.
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(ConstantEnvironment(0.25f, 0.5f, 0.75f));
  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(producer->GetOutputPort());
  const Converted e = FromTexture(texture);
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_EQ(e.image.layout, li::EnvironmentLayout::Equirectangular);
  EXPECT_EQ(e.image.Texel(0, 3, 1), glm::vec3(0.25f, 0.5f, 0.75f));
  // A cube map: six faces in order.
  const Converted cube = FromTexture(CubeTexture(6, 4));
  ASSERT_TRUE(cube.ok) << cube.error;
  EXPECT_EQ(cube.image.layout, li::EnvironmentLayout::CubeMap);
  ASSERT_EQ(cube.image.faces, 6);
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_EQ(cube.image.Texel(f, 2, 3), glm::vec3(float(f))) << "face " << f;
  }
  EXPECT_TRUE(
    Contains(FromTexture(CubeTexture(5, 4)).error, "is a cube map with 5 of its 6 input images"));
  EXPECT_TRUE(Contains(FromTexture(CubeTexture(6, 4, 3, 8)).error,
    "faces must be square and of one size: face 3 is 8 x 8, face 0 4 x 4"));
  auto rectangular = CubeTexture(6, 4);
  rectangular->SetInputDataObject(
    2, MakeEnvironmentImage<vtkFloatArray>(4, 2, 1, 3, [](vtkIdType, int) { return 1.0; }));
  EXPECT_TRUE(Contains(FromTexture(rectangular).error, "face 2 is 4 x 2"));
}

TEST(EnvironmentInput, CacheConvertsOnlyWhenSomethingChanged)
{
  li::vtk::EnvironmentCache cache;
  std::string error, warning;
  const auto image = ConstantEnvironment(1, 2, 3);
  ASSERT_TRUE(cache.Update(image.Get(), 0, error, warning)) << error;
  EXPECT_TRUE(cache.Changed());
  EXPECT_EQ(cache.Image().Texel(0, 0, 0), glm::vec3(1, 2, 3));
  ASSERT_TRUE(cache.Update(image.Get(), 0, error, warning));
  EXPECT_FALSE(cache.Changed());
  // The scalars modified in place: converted again.
  vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())->SetComponent(0, 0, 7.0f);
  image->GetPointData()->GetScalars()->Modified();
  ASSERT_TRUE(cache.Update(image.Get(), 0, error, warning));
  EXPECT_TRUE(cache.Changed());
  EXPECT_EQ(cache.Image().Texel(0, 0, 0), glm::vec3(7, 2, 3));
  // Another size limit: converted again, and its warning kept while cached.
  ASSERT_TRUE(cache.Update(image.Get(), 2, error, warning));
  EXPECT_TRUE(cache.Changed());
  EXPECT_TRUE(Contains(warning, "downsampled from 4 x 2 to 2 x 1"));
  warning.clear();
  ASSERT_TRUE(cache.Update(image.Get(), 2, error, warning));
  EXPECT_FALSE(cache.Changed());
  EXPECT_TRUE(Contains(warning, "downsampled from 4 x 2 to 2 x 1"));
  // A texture whose input image changes: converted again.
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  ASSERT_TRUE(cache.Update(texture.Get(), 0, error, warning));
  EXPECT_TRUE(cache.Changed());
  ASSERT_TRUE(cache.Update(texture.Get(), 0, error, warning));
  EXPECT_FALSE(cache.Changed());
  image->Modified();
  ASSERT_TRUE(cache.Update(texture.Get(), 0, error, warning));
  EXPECT_TRUE(cache.Changed());
  // A failure is cached too, with its error.
  vtkNew<vtkImageData> bad;
  EXPECT_FALSE(cache.Update(bad.Get(), 0, error, warning));
  EXPECT_TRUE(cache.Image().Empty());
  error.clear();
  EXPECT_FALSE(cache.Update(bad.Get(), 0, error, warning));
  EXPECT_FALSE(cache.Changed());
  EXPECT_TRUE(Contains(error, "has no points"));
}

TEST(EnvironmentInput, RendererFrame)
{
  vtkNew<vtkRenderer> renderer;
  li::EnvironmentFrame<double> frame;
  std::string error;
  renderer->SetEnvironmentUp(1, 0, 0);
  renderer->SetEnvironmentRight(0, 0, 2);
  ASSERT_TRUE(li::vtk::RendererEnvironmentFrame(renderer, frame, error)) << error;
  EXPECT_EQ(frame.up, glm::dvec3(1, 0, 0));
  EXPECT_EQ(frame.right, glm::dvec3(0, 0, 2));
  renderer->SetEnvironmentRight(-3, 0, 0);
  EXPECT_FALSE(li::vtk::RendererEnvironmentFrame(renderer, frame, error));
  EXPECT_TRUE(Contains(error,
    "the renderer's EnvironmentUp (1, 0, 0) must be non-zero and "
    "EnvironmentRight (-3, 0, 0) not parallel to it"));
  renderer->SetEnvironmentUp(0, std::nan(""), 0);
  EXPECT_FALSE(li::vtk::RendererEnvironmentFrame(renderer, frame, error));
  EXPECT_TRUE(Contains(error, "must be finite"));
}
