// SPDX-License-Identifier: BSD-3-Clause
// vtkImplicitNormals against the analytic normals of vtkSphere, vtkPlane and
// vtkQuadric.
#include "FilterEvents.h"

#include "vtkImplicitNormals.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkQuadric.h"
#include "vtkSphere.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
double DegreesBetween(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / M_PI;
}

glm::dvec3 Tuple(vtkDataArray* array, vtkIdType i)
{
  double t[3];
  array->GetTuple(i, t);
  return glm::dvec3(t[0], t[1], t[2]);
}

/// Counts error and warning events of an object.
using li::testing::EventCounter;
using li::testing::Watch;

vtkSmartPointer<vtkPolyData> MakeSphere(double radius, const double center[3])
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(radius);
  source->SetCenter(center[0], center[1], center[2]);
  source->SetThetaResolution(64);
  source->SetPhiResolution(33);
  source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  vtkSmartPointer<vtkPolyData> sphere = source->GetOutput();
  sphere->GetPointData()->SetNormals(nullptr); // the filter must add its own
  return sphere;
}
} // namespace

TEST(ImplicitNormals, SphereMatchesTheRadiusVector)
{
  const double c[3] = { 1, -2, 3 };
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(2.5, c);
  vtkNew<vtkSphere> function;
  function->SetCenter(c[0], c[1], c[2]);
  function->SetRadius(2.5);
  vtkNew<vtkImplicitNormals> filter;
  filter->SetInputData(sphere);
  filter->SetImplicitFunction(function);
  filter->Update();
  vtkPolyData* out = vtkPolyData::SafeDownCast(filter->GetOutput());
  ASSERT_NE(out, nullptr);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_TRUE(vtkDoubleArray::SafeDownCast(normals))
    << "DEFAULT_PRECISION follows the double points";
  double worst = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(p[0] - c[0], p[1] - c[1], p[2] - c[2]));
    worst = std::max(worst, DegreesBetween(Tuple(normals, i), expected));
  }
  EXPECT_LE(worst, 1e-5) << "worst angular error in degrees";
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 0);
}

TEST(ImplicitNormals, PlaneIsMethodOne)
{
  vtkNew<vtkPlaneSource> source;
  source->SetResolution(4, 4);
  source->Update();
  vtkNew<vtkPlane> plane; // 2x + 4y + 4z + d = 0
  plane->SetNormal(2, 4, 4);
  vtkNew<vtkImplicitNormals> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetImplicitFunction(plane);
  filter->SetOutputPrecision(vtkAlgorithm::SINGLE_PRECISION);
  filter->Update();
  vtkDataArray* normals = filter->GetOutput()->GetPointData()->GetNormals();
  ASSERT_TRUE(vtkFloatArray::SafeDownCast(normals));
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    EXPECT_LT(DegreesBetween(Tuple(normals, i), glm::dvec3(1, 2, 2) / 3.0), 1e-5);
  }
  filter->FlipNormalsOn();
  filter->Update();
  normals = filter->GetOutput()->GetPointData()->GetNormals();
  EXPECT_LT(DegreesBetween(Tuple(normals, 0), -glm::dvec3(1, 2, 2) / 3.0), 1e-5);
}

TEST(ImplicitNormals, QuadricEllipsoid)
{
  // x^2/9 + y^2/4 + z^2 - 1 = 0: sample a sphere scaled onto it.
  const double a = 3, b = 2, cc = 1;
  const double origin[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkPolyData> mesh = MakeSphere(1.0, origin);
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, a * p[0], b * p[1], cc * p[2]);
  }
  vtkNew<vtkQuadric> quadric;
  quadric->SetCoefficients(1 / (a * a), 1 / (b * b), 1 / (cc * cc), 0, 0, 0, 0, 0, 0, -1);
  vtkNew<vtkImplicitNormals> filter;
  filter->SetInputData(mesh);
  filter->SetImplicitFunction(quadric);
  filter->Update();
  vtkDataArray* normals = filter->GetOutput()->GetPointData()->GetNormals();
  double worst = 0;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const glm::dvec3 expected =
      glm::normalize(glm::dvec3(p[0] / (a * a), p[1] / (b * b), p[2] / (cc * cc)));
    worst = std::max(worst, DegreesBetween(Tuple(normals, i), expected));
  }
  EXPECT_LE(worst, 1e-5);
}

TEST(ImplicitNormals, ZeroGradientIsReportedAndArraysAreKept)
{
  vtkNew<vtkImageData> grid; // a 3x3x3 grid around the sphere's centre
  grid->SetDimensions(3, 3, 3);
  grid->SetOrigin(-1, -1, -1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("Temperature");
  scalars->SetNumberOfTuples(27);
  scalars->Fill(7.0);
  grid->GetPointData()->SetScalars(scalars);
  vtkNew<vtkSphere> sphere;
  vtkNew<vtkImplicitNormals> filter;
  vtkNew<EventCounter> events;
  filter->AddObserver(vtkCommand::WarningEvent, events);
  filter->SetInputData(grid);
  filter->SetImplicitFunction(sphere);
  filter->ReportInvalidOn();
  filter->Update();
  vtkDataSet* out = filter->GetOutput();
  EXPECT_TRUE(vtkImageData::SafeDownCast(out));
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 1); // the centre, point 13
  EXPECT_EQ(events->Warnings, 1);
  EXPECT_NE(events->LastMessage.find("1 of 27 points"), std::string::npos) << events->LastMessage;
  auto* mask = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("InvalidNormals"));
  ASSERT_NE(mask, nullptr);
  for (vtkIdType i = 0; i < 27; ++i)
  {
    EXPECT_EQ(mask->GetValue(i), i == 13 ? 1 : 0) << "point " << i;
    const glm::dvec3 n = Tuple(out->GetPointData()->GetNormals(), i);
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
  }
  EXPECT_EQ(Tuple(out->GetPointData()->GetNormals(), 13), glm::dvec3(0));
  ASSERT_NE(out->GetPointData()->GetArray("Temperature"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Temperature")->GetTuple1(5), 7.0);
}

TEST(ImplicitNormals, NaNPointsGetNoNormalAndDoNotSpread)
{
  const double c[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(1.0, c);
  sphere->GetPoints()->SetPoint(5, std::nan(""), 0, 0);
  vtkNew<vtkSphere> function;
  vtkNew<vtkImplicitNormals> filter;
  vtkNew<EventCounter> events;
  filter->AddObserver(vtkCommand::WarningEvent, events);
  filter->SetInputData(sphere);
  filter->SetImplicitFunction(function);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 1);
  vtkDataArray* normals = filter->GetOutput()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    const glm::dvec3 n = Tuple(normals, i);
    ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << "point " << i;
    EXPECT_NEAR(glm::length(n), i == 5 ? 0.0 : 1.0, 1e-12) << "point " << i;
  }
}

TEST(ImplicitNormals, MissingFunctionIsAnError)
{
  const double c[3] = { 0, 0, 0 };
  vtkNew<vtkImplicitNormals> filter;
  vtkNew<EventCounter> events;
  filter->AddObserver(vtkCommand::ErrorEvent, events);
  filter->SetInputData(MakeSphere(1.0, c));
  filter->Update();
  EXPECT_EQ(events->Errors, 1);
  EXPECT_NE(events->LastMessage.find("No ImplicitFunction"), std::string::npos)
    << events->LastMessage;
}

TEST(ImplicitNormals, ReexecutesWhenTheFunctionChanges)
{
  const double c[3] = { 0, 0, 0 };
  vtkNew<vtkPlane> plane;
  plane->SetNormal(0, 0, 1);
  vtkNew<vtkImplicitNormals> filter;
  filter->SetInputData(MakeSphere(1.0, c));
  filter->SetImplicitFunction(plane);
  filter->Update();
  EXPECT_EQ(Tuple(filter->GetOutput()->GetPointData()->GetNormals(), 0), glm::dvec3(0, 0, 1));
  plane->SetNormal(0, 1, 0);
  filter->Update();
  EXPECT_EQ(Tuple(filter->GetOutput()->GetPointData()->GetNormals(), 0), glm::dvec3(0, 1, 0));
}
