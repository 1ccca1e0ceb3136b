// SPDX-License-Identifier: BSD-3-Clause
/**
 * @brief Small environment images for the filter tests: a vtkImageData of
 * any scalar type, size and component count, and a cube-map vtkTexture.
 */
#ifndef LocalIllumination_EnvironmentImages_h
#define LocalIllumination_EnvironmentImages_h

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

namespace li
{
namespace testing
{

/// A w x h x d image whose active scalars ("texels") are an ArrayT of
/// `components` components, value(t, c) at tuple t, component c.
template<typename ArrayT, typename F>
vtkSmartPointer<vtkImageData> MakeEnvironmentImage(int w, int h, int d, int components, F value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, d);
  vtkNew<ArrayT> scalars;
  scalars->SetName("texels");
  scalars->SetNumberOfComponents(components);
  scalars->SetNumberOfTuples(vtkIdType(w) * h * d);
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      scalars->SetComponent(t, c, value(t, c));
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// Tuple i of a float RGB array equals `expected` rounded to float, compared
/// per component as floats. (Not against glm::dvec3(glm::vec3(expected)) or
/// dvec3(float(x), float(y), float(z)): GCC 12 at -O2 vectorizes that round
/// trip and drops the rounding of some components.)
inline ::testing::AssertionResult EqualsAsFloat(vtkDataArray* array,
  vtkIdType i,
  const glm::dvec3& expected)
{
  for (int c = 0; c < 3; ++c)
  {
    const float stored = static_cast<float>(array->GetComponent(i, c));
    const float wanted = static_cast<float>(expected[c]);
    if (!(stored == wanted))
    {
      return ::testing::AssertionFailure()
        << "component " << c << " of tuple " << i << " is " << stored << ", expected " << wanted;
    }
  }
  return ::testing::AssertionSuccess();
}

/// A float RGB image of one colour.
inline vtkSmartPointer<vtkImageData> ConstantEnvironment(float r,
  float g,
  float b,
  int w = 4,
  int h = 2)
{
  const float rgb[3] = { r, g, b };
  return MakeEnvironmentImage<vtkFloatArray>(w, h, 1, 3, [&](vtkIdType, int c) { return rgb[c]; });
}

/// A cube-map texture of `faces` square float faces of `size` (face
/// `oddFace` of `oddSize`), face f filled with value(f).
template<typename F>
vtkSmartPointer<vtkTexture> CubeMapEnvironment(int faces,
  int size,
  F value,
  int oddFace = -1,
  int oddSize = 0)
{
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->CubeMapOn();
  for (int f = 0; f < faces; ++f)
  {
    const int s = f == oddFace ? oddSize : size;
    texture->SetInputDataObject(f,
      MakeEnvironmentImage<vtkFloatArray>(
        s, s, 1, 3, [&](vtkIdType, int c) { return static_cast<float>(value(f, c)); }));
  }
  return texture;
}

} // namespace testing
} // namespace li

#endif
