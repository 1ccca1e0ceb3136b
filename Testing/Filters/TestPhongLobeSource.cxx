// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongLobeSource: the lobe's radius is (cos phi)^alpha around r.
#include "vtkPhongLobeSource.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace
{
glm::dvec3 Point(vtkPolyData* pd, vtkIdType i)
{
  double p[3];
  pd->GetPoint(i, p);
  return glm::dvec3(p[0], p[1], p[2]);
}

class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
} // namespace

TEST(PhongLobeSource, RadiusIsCosPhiToTheAlpha)
{
  for (double alpha : { 1.0, 10.0, 100.0 })
  {
    vtkNew<vtkPhongLobeSource> lobe;
    lobe->SetLightDirection(1, 0, 1); // 45 degrees: r = (-1, 0, 1)/sqrt 2
    lobe->SetShininess(alpha);
    lobe->SetScale(2.0);
    lobe->SetOrigin(1, 2, 3);
    lobe->ClipBelowSurfaceOff();
    lobe->Update();
    vtkPolyData* out = lobe->GetOutput();
    const glm::dvec3 origin(1, 2, 3);
    const glm::dvec3 r = glm::normalize(glm::dvec3(-1, 0, 1));
    ASSERT_GT(out->GetNumberOfPoints(), 0);
    vtkDataArray* specular = out->GetPointData()->GetArray("Specular");
    ASSERT_NE(specular, nullptr);
    double maxRadius = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const glm::dvec3 d = Point(out, i) - origin;
      const double radius = glm::length(d);
      maxRadius = std::max(maxRadius, radius);
      if (radius > 1e-9)
      {
        const double cosPhi = glm::dot(d / radius, r);
        EXPECT_NEAR(radius, 2.0 * std::pow(std::max(0.0, cosPhi), alpha), 1e-12)
          << "alpha " << alpha;
        EXPECT_NEAR(specular->GetTuple1(i), radius / 2.0, 1e-12);
      }
    }
    EXPECT_NEAR(maxRadius, 2.0, 1e-12) << "the lobe reaches Scale along r";
    double fr[3];
    out->GetFieldData()->GetArray("Reflection")->GetTuple(0, fr);
    EXPECT_NEAR(fr[0], r.x, 1e-15);
    EXPECT_NEAR(fr[2], r.z, 1e-15);
  }
}

TEST(PhongLobeSource, HigherShininessIsNarrower)
{
  // Count directions whose specular exceeds one half: the lobe's solid angle.
  auto wide = [](double alpha)
  {
    vtkNew<vtkPhongLobeSource> lobe;
    lobe->SetLightDirection(0, 0, 1);
    lobe->SetShininess(alpha);
    lobe->Update();
    vtkDataArray* s = lobe->GetOutput()->GetPointData()->GetArray("Specular");
    int count = 0;
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      count += s->GetTuple1(i) > 0.5 ? 1 : 0;
    }
    return count;
  };
  EXPECT_GT(wide(2), wide(20));
  EXPECT_GT(wide(20), wide(200));
}

TEST(PhongLobeSource, BelowTheSurfaceAndClipping)
{
  vtkNew<vtkPhongLobeSource> lobe;
  lobe->SetLightDirection(1, 0, -1); // light below the surface: no lobe
  lobe->Update();
  vtkDataArray* s = lobe->GetOutput()->GetPointData()->GetArray("Specular");
  ASSERT_NE(s, nullptr);
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(s->GetTuple1(i), 0.0);
  }
  // Grazing light with clipping: nothing below the tangent plane.
  lobe->SetLightDirection(1, 0, 0.05);
  lobe->SetShininess(1);
  lobe->Update();
  vtkPolyData* out = lobe->GetOutput();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_GE(Point(out, i).z, -1e-12);
  }
}

TEST(PhongLobeSource, ZeroNormalIsAnError)
{
  vtkNew<vtkPhongLobeSource> lobe;
  vtkNew<ErrorCounter> errors;
  lobe->AddObserver(vtkCommand::ErrorEvent, errors);
  lobe->SetNormal(0, 0, 0);
  lobe->Update();
  EXPECT_EQ(errors->Count, 1);
  EXPECT_EQ(lobe->GetOutput()->GetNumberOfPoints(), 0);
}
