// SPDX-License-Identifier: BSD-3-Clause
// A lit sphere through VTK's stock mapper, offscreen, against a baseline; a
// 5% tint and flipped normals must fail the same comparison.
#include "ImageCompare.h"
#include "RenderCapture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <iostream>

namespace
{
struct SceneChange
{
  double redScale = 1.0;
  bool flipNormals = false;
};

OIIO::ImageBuf RenderLitSphere(const SceneChange& change = {})
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(33);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(sphere->GetOutputPort());
  reverse->ReverseCellsOff();
  reverse->ReverseNormalsOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(
    change.flipNormals ? reverse->GetOutputPort() : sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0 * change.redScale, 0.6, 0.3);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(20);
  actor->GetProperty()->SetInterpolationToPhong();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(1, 1, 1);
  light->SetFocalPoint(0, 0, 0);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 3);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();

  vtkSmartPointer<vtkRenderWindow> window = li::testing::MakeOffscreenWindow(300, 300);
  window->AddRenderer(renderer);
  return li::testing::Capture(window);
}
} // namespace

TEST(StockRendering, LitSphereMatchesBaseline)
{
  const li::testing::ImageComparison c =
    li::testing::CompareWithBaseline(RenderLitSphere(), "StockLitSphere");
  EXPECT_TRUE(c.passed) << c.message;
}

TEST(StockRendering, RendersArePixelIdentical)
{
  const li::testing::ImageComparison c =
    li::testing::CompareImages(RenderLitSphere(), RenderLitSphere());
  EXPECT_EQ(c.failingPixels, 0u) << c.message;
  EXPECT_EQ(c.maxError, 0.0) << c.message;
}

// The same comparison must reject small wrong changes of the scene.
TEST(StockRendering, FivePercentTintFailsTheBaseline)
{
  std::string error;
  const OIIO::ImageBuf baseline = li::testing::ReadBaseline("StockLitSphere", error);
  ASSERT_TRUE(error.empty()) << error;
  SceneChange tint;
  tint.redScale = 0.95;
  const li::testing::ImageComparison c =
    li::testing::CompareImages(RenderLitSphere(tint), baseline);
  EXPECT_FALSE(c.passed) << c.message;
  std::cout << "5% less red: " << c.message << "\n";
}

TEST(StockRendering, FlippedNormalsFailTheBaseline)
{
  std::string error;
  const OIIO::ImageBuf baseline = li::testing::ReadBaseline("StockLitSphere", error);
  ASSERT_TRUE(error.empty()) << error;
  SceneChange flip;
  flip.flipNormals = true;
  const li::testing::ImageComparison c =
    li::testing::CompareImages(RenderLitSphere(flip), baseline);
  EXPECT_FALSE(c.passed) << c.message;
  std::cout << "flipped normals: " << c.message << "\n";
}
