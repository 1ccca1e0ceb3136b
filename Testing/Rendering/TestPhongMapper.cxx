// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongMapper and vtkCompositePhongMapper offscreen: regression images
// against Data/Baselines/PhongMapper_*.png (each light type, mixed lights,
// spot edge, shininess, ambient, clamp, Blinn-Phong, per-vertex, headlight,
// composite data), wrong images that must fail, and the specialization rules
// (generated source, signature, rebuild counts).
#include "ImageCompare.h"
#include "RenderCapture.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePhongMapper.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPhongMapper.h"
#include "vtkPhongSettings.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 200;
constexpr double Background[3] = { 0.1, 0.1, 0.15 };

vtkSmartPointer<vtkPolyData> Sphere(int theta = 96,
  int phi = 48,
  bool flip = false,
  double endPhi = 180)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetEndPhi(endPhi);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> out = sphere->GetOutput();
  if (flip)
  {
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(out);
    reverse->ReverseCellsOff();
    reverse->ReverseNormalsOn();
    reverse->Update();
    out = reverse->GetOutput();
  }
  return out;
}

vtkSmartPointer<vtkLight> Distant(double x,
  double y,
  double z,
  double r = 1,
  double g = 1,
  double b = 1)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0, 0, 0);
  light->SetAmbientColor(0, 0, 0);
  light->SetDiffuseColor(r, g, b);
  light->SetSpecularColor(r, g, b);
  return light;
}

vtkSmartPointer<vtkLight> Point(double x,
  double y,
  double z,
  double r = 1,
  double g = 1,
  double b = 1)
{
  auto light = Distant(x, y, z, r, g, b);
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetAttenuationValues(1.0, 0.1, 0.05);
  return light;
}

vtkSmartPointer<vtkLight>
Spot(double x, double y, double z, double cone, double r = 1, double g = 1, double b = 1)
{
  auto light = Point(x, y, z, r, g, b);
  light->SetConeAngle(cone);
  light->SetExponent(2.0);
  light->SetAttenuationValues(1.0, 0.0, 0.0);
  return light;
}

/// One scene: a sphere of radius 1 at the origin seen from (0, 0, 4).
struct Scene
{
  std::vector<vtkSmartPointer<vtkLight>> lights;
  double color[3] = { 1.0, 0.6, 0.3 };
  double ambient = 0.1, diffuse = 0.7, specular = 0.4, specularPower = 30;
  double globalAmbient[3] = { 0.0, 0.0, 0.0 };
  double shininess = -1; ///< mapper override
  int specularModel = vtkPhongSettings::PHONG;
  int interpolation = vtkPhongSettings::PER_FRAGMENT;
  bool clamp = true;
  bool composite = false;
  bool stock = false; ///< VTK's own mapper
  int theta = 96, phi = 48;
  bool flipNormals = false;
  bool zeroNormals = false; ///< every point normal (0, 0, 0)
  bool unlit = false;       ///< the actor's lighting off (VTK's unlit shader)
  double endPhi = 180;      ///< < 180: an open cap around +z
  double redScale = 1.0;
  double cameraAzimuth = 0, cameraElevation = 0;
  std::function<void(vtkPolyData*)> edit; ///< changes the input (bad-input tests)
};

/// A scene set up for rendering; keeps the pipeline alive.
struct Rig
{
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPhongMapper> phong;
  vtkSmartPointer<vtkCompositePhongMapper> compositePhong;

  explicit Rig(const Scene& s)
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(s.theta, s.phi, s.flipNormals, s.endPhi);
    if (s.zeroNormals)
    {
      vtkDataArray* normals = sphere->GetPointData()->GetNormals();
      for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
      {
        normals->SetTuple3(i, 0, 0, 0);
      }
    }
    if (s.edit)
    {
      s.edit(sphere);
    }
    if (s.composite)
    {
      // Two blocks: the sphere, and a smaller copy beside it.
      vtkNew<vtkTransform> t;
      t->Translate(0.7, -0.7, 1.0);
      t->Scale(0.25, 0.25, 0.25);
      vtkNew<vtkTransformPolyDataFilter> move;
      move->SetInputData(sphere);
      move->SetTransform(t);
      move->Update();
      vtkNew<vtkMultiBlockDataSet> blocks;
      blocks->SetNumberOfBlocks(2);
      blocks->SetBlock(0, sphere);
      blocks->SetBlock(1, move->GetOutput());
      this->compositePhong = vtkSmartPointer<vtkCompositePhongMapper>::New();
      this->compositePhong->SetInputDataObject(blocks);
      this->compositePhong->GetSettings()->SetShininess(s.shininess);
      this->compositePhong->GetSettings()->SetSpecularModel(s.specularModel);
      this->compositePhong->GetSettings()->SetInterpolation(s.interpolation);
      this->compositePhong->GetSettings()->SetClamp(s.clamp);
      this->actor->SetMapper(this->compositePhong);
    }
    else if (s.stock)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(sphere);
      this->actor->SetMapper(mapper);
    }
    else
    {
      this->phong = vtkSmartPointer<vtkPhongMapper>::New();
      this->phong->SetInputData(sphere);
      this->phong->GetSettings()->SetShininess(s.shininess);
      this->phong->GetSettings()->SetSpecularModel(s.specularModel);
      this->phong->GetSettings()->SetInterpolation(s.interpolation);
      this->phong->GetSettings()->SetClamp(s.clamp);
      this->actor->SetMapper(this->phong);
    }
    vtkProperty* p = this->actor->GetProperty();
    p->SetColor(s.color[0] * s.redScale, s.color[1], s.color[2]);
    p->SetSpecularColor(1, 1, 1);
    p->SetAmbient(s.ambient);
    p->SetDiffuse(s.diffuse);
    p->SetSpecular(s.specular);
    p->SetSpecularPower(s.specularPower);
    p->SetInterpolationToPhong();
    p->SetLighting(!s.unlit);

    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(Background[0], Background[1], Background[2]);
    this->renderer->AutomaticLightCreationOff();
    this->renderer->SetAmbient(s.globalAmbient[0], s.globalAmbient[1], s.globalAmbient[2]);
    for (const auto& light : s.lights)
    {
      this->renderer->AddLight(light);
    }
    vtkCamera* camera = this->renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
    camera->Azimuth(s.cameraAzimuth);
    camera->Elevation(s.cameraElevation);
    camera->OrthogonalizeViewUp();
    this->renderer->ResetCameraClippingRange(-3, 3, -3, 3, -3, 3);
    this->window = li::testing::MakeOffscreenWindow(Size, Size);
    this->window->AddRenderer(this->renderer);
  }

  OIIO::ImageBuf Render() { return li::testing::Capture(this->window); }
  int Rebuilds() const { return this->phong ? this->phong->GetShaderRebuildCount() : -1; }
  std::string Source() const
  {
    return this->phong ? this->phong->GetLastFragmentShaderSource()
                       : this->compositePhong->GetLastFragmentShaderSource();
  }
};

/// Appends the text of every error `object` reports (and every warning, with
/// `warnings`) to `messages`.
void CollectMessages(vtkObject* object, std::vector<std::string>& messages, bool warnings = false)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&messages);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
    { static_cast<std::vector<std::string>*>(client)->push_back(static_cast<const char*>(call)); });
  object->AddObserver(vtkCommand::ErrorEvent, observer);
  if (warnings)
  {
    object->AddObserver(vtkCommand::WarningEvent, observer);
  }
}

OIIO::ImageBuf Render(const Scene& s)
{
  Rig rig(s);
  return rig.Render();
}

void ExpectBaseline(const Scene& s, const std::string& name)
{
  const li::testing::ImageComparison c =
    li::testing::CompareWithBaseline(Render(s), "PhongMapper_" + name);
  EXPECT_TRUE(c.passed) << name << ": " << c.message;
}

// The scenes of the regression tests.
Scene DistantScene()
{
  Scene s;
  s.lights = { Distant(1, 1, 1) };
  return s;
}

Scene MixedScene()
{
  Scene s;
  s.lights = { Distant(1, 1, 1, 0.5, 0.5, 0.5),
    Distant(-1, 0.2, 0.5, 0.2, 0.3, 0.6),
    Point(2, -1, 2, 0.8, 0.8, 0.5),
    Point(-1.5, -1.5, 1.5, 0.3, 0.9, 0.3),
    Spot(0, 2.5, 1.5, 20, 1.0, 0.3, 0.3),
    Spot(2, 2, 2, 15, 0.4, 0.4, 1.0),
    Distant(0, -1, 0.3, 0.2, 0.2, 0.2) };
  auto ambientOnly = Distant(0, 0, 1, 0, 0, 0);
  ambientOnly->SetAmbientColor(0.1, 0.05, 0.0);
  s.lights.push_back(ambientOnly);
  return s;
}

} // namespace

// --- regression images ---------------------------------------------------

TEST(PhongMapper, DistantLight)
{
  ExpectBaseline(DistantScene(), "Distant");
}

TEST(PhongMapper, PointLight)
{
  Scene s;
  s.lights = { Point(1.5, 1.0, 1.5) };
  ExpectBaseline(s, "Point");
}

TEST(PhongMapper, SpotLight)
{
  Scene s;
  s.lights = { Spot(0.5, 0.5, 3.0, 20) };
  ExpectBaseline(s, "Spot");
}

TEST(PhongMapper, Headlight)
{
  Scene s;
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToHeadlight();
  s.lights = { light };
  ExpectBaseline(s, "Headlight");
}

TEST(PhongMapper, CameraLight)
{
  Scene s;
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToCameraLight();
  light->SetPosition(1, 1, 1); // up and to the right of the camera
  light->SetFocalPoint(0, 0, 0);
  s.lights = { light };
  ExpectBaseline(s, "CameraLight");
}

TEST(PhongMapper, AmbientOnlyLight)
{
  Scene s;
  auto light = Distant(0, 0, 1, 0, 0, 0); // black diffuse and specular: ambient-only
  light->SetAmbientColor(0.6, 0.8, 1.0);
  s.lights = { light };
  s.ambient = 0.8;
  ExpectBaseline(s, "AmbientOnlyLight");
}

TEST(PhongMapper, GlobalAmbientOnly)
{
  Scene s; // no light at all
  s.globalAmbient[0] = 0.5;
  s.globalAmbient[1] = 0.7;
  s.globalAmbient[2] = 0.9;
  s.ambient = 0.9;
  ExpectBaseline(s, "GlobalAmbientOnly");
}

TEST(PhongMapper, EightMixedLights)
{
  ExpectBaseline(MixedScene(), "EightMixed");
}

TEST(PhongMapper, SpotEdgeOnTheSurface)
{
  // A wide, flat (exponent 0) spot whose cone edge crosses the sphere.
  Scene s;
  auto spot = Spot(0, 0, 3, 12);
  spot->SetExponent(0);
  s.lights = { spot };
  s.specular = 0;
  ExpectBaseline(s, "SpotEdge");
}

TEST(PhongMapper, Shininess)
{
  for (double alpha : { 1.0, 50.0, 5000.0 })
  {
    Scene s = DistantScene();
    s.lights[0]->SetPosition(0.3, 0.3, 1); // highlight near the centre
    s.shininess = alpha;
    s.specular = 0.8;
    ExpectBaseline(s, "Shininess" + std::to_string(static_cast<int>(alpha)));
  }
}

TEST(PhongMapper, ClampSaturates)
{
  Scene s;
  s.lights = { Distant(1, 1, 1, 3, 3, 3), Distant(-1, 1, 1, 2, 0.5, 0.5) };
  ExpectBaseline(s, "Clamp");
}

TEST(PhongMapper, AutomaticClampLeavesTranslucentColourUnclamped)
{
  // A translucent sphere under depth peeling, whose shader multiplies the
  // colour by the opacity before the 8-bit write: VTK's colour (up to 1.8
  // here, a VTK-exact scene) arrives there unclamped, and so must the
  // model's with CLAMP_AUTOMATIC; CLAMP_ON clamps first, darker at the
  // highlight.
  Scene s = DistantScene();
  s.color[0] = s.color[1] = s.color[2] = 1.0;
  s.ambient = 0;
  s.diffuse = 1;
  s.specular = 0.8;
  auto render = [&s](bool stock, int clamp)
  {
    Scene t = s;
    t.stock = stock;
    Rig rig(t);
    if (!stock)
    {
      rig.phong->GetSettings()->SetClamp(clamp);
    }
    rig.actor->GetProperty()->SetOpacity(0.3);
    rig.renderer->SetUseDepthPeeling(1);
    return rig.Render();
  };
  const OIIO::ImageBuf vtk = render(true, 0);
  const li::testing::ImageComparison automatic =
    li::testing::CompareImages(render(false, vtkPhongSettings::CLAMP_AUTOMATIC), vtk);
  EXPECT_LE(automatic.maxError, 1.0 / 255 + 1e-6) << "automatic: " << automatic.message;
  const li::testing::ImageComparison on =
    li::testing::CompareImages(render(false, vtkPhongSettings::CLAMP_ON), vtk);
  EXPECT_GT(on.maxError, 10.0 / 255) << "clamp on: " << on.message;
}

TEST(PhongMapper, BlinnPhongDiffersFromPhong)
{
  Scene s = DistantScene();
  s.specular = 0.8;
  s.specularModel = vtkPhongSettings::BLINN_PHONG;
  ExpectBaseline(s, "BlinnPhong");
  Scene phong = s;
  phong.specularModel = vtkPhongSettings::PHONG;
  const li::testing::ImageComparison c = li::testing::CompareImages(Render(s), Render(phong));
  EXPECT_FALSE(c.passed) << "Blinn-Phong and Phong must differ: " << c.message;
}

TEST(PhongMapper, PerVertexShading)
{
  Scene s;
  s.lights = { Distant(1, 1, 1), Point(-1.5, 1, 2, 0.5, 0.5, 1.0) };
  s.theta = 24;
  s.phi = 12;
  s.interpolation = vtkPhongSettings::PER_VERTEX;
  ExpectBaseline(s, "PerVertex");
  Scene perFragment = s;
  perFragment.interpolation = vtkPhongSettings::PER_FRAGMENT;
  const li::testing::ImageComparison c = li::testing::CompareImages(Render(s), Render(perFragment));
  EXPECT_FALSE(c.passed) << "Gouraud and Phong shading must differ on a coarse sphere: "
                         << c.message;
}

TEST(PhongMapper, HeadlightFollowsTheCamera)
{
  Scene s;
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToHeadlight();
  s.lights = { light };
  s.cameraAzimuth = 70;
  s.cameraElevation = 30;
  ExpectBaseline(s, "HeadlightMovedCamera");

  // The same rig, camera moved after a first frame: the headlight moves with it.
  Scene still = s;
  still.cameraAzimuth = 0;
  still.cameraElevation = 0;
  Rig rig(still);
  const OIIO::ImageBuf before = rig.Render();
  rig.renderer->GetActiveCamera()->Azimuth(70);
  rig.renderer->GetActiveCamera()->Elevation(30);
  rig.renderer->GetActiveCamera()->OrthogonalizeViewUp();
  const OIIO::ImageBuf after = rig.Render();
  std::string error;
  const OIIO::ImageBuf baseline =
    li::testing::ReadBaseline("PhongMapper_HeadlightMovedCamera", error);
  ASSERT_TRUE(error.empty()) << error;
  const li::testing::ImageComparison moved = li::testing::CompareImages(after, baseline);
  EXPECT_TRUE(moved.passed) << "moved camera: " << moved.message;
  // A headlight on a sphere: the highlight stays in the middle of the image,
  // so both views match closely (tessellation aside).
  const li::testing::ImageComparison same = li::testing::CompareImages(
    before, after, li::testing::ImageThresholds{ 4.0f / 255.0f, 0.01, 0.5 / 255.0 });
  EXPECT_TRUE(same.passed) << "headlight view before/after moving the camera: " << same.message;
}

TEST(PhongMapper, CompositeData)
{
  Scene s = MixedScene();
  s.composite = true;
  ExpectBaseline(s, "Composite");
}

TEST(PhongMapper, CompositeMatchesPlainMapper)
{
  // One block: the composite mapper must render what vtkPhongMapper renders.
  for (bool perVertex : { false, true })
  {
    Scene s = MixedScene();
    s.interpolation = perVertex ? vtkPhongSettings::PER_VERTEX : vtkPhongSettings::PER_FRAGMENT;
    Rig plain(s);
    const OIIO::ImageBuf a = plain.Render();
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(1);
    blocks->SetBlock(0, plain.phong->GetInput());
    vtkNew<vtkCompositePhongMapper> composite;
    composite->SetInputDataObject(blocks);
    composite->GetSettings()->SetInterpolation(s.interpolation);
    plain.actor->SetMapper(composite);
    const OIIO::ImageBuf b = plain.Render();
    const li::testing::ImageComparison c = li::testing::CompareImages(b, a);
    EXPECT_TRUE(c.passed) << (perVertex ? "per vertex: " : "per fragment: ") << c.message;
    const std::string source =
      perVertex ? composite->GetLastVertexShaderSource() : composite->GetLastFragmentShaderSource();
    EXPECT_NE(source.find("AddSpotLights"), std::string::npos)
      << composite->GetShaderSignature() << " rebuilds " << composite->GetShaderRebuildCount();
  }
}

TEST(PhongMapper, TwoSidedLighting)
{
  // An open cap seen from below: the inside is made of back faces, lit as
  // VTK does it (the normal of a back face is flipped towards the viewer).
  Scene s;
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToHeadlight();
  s.lights = { light };
  s.endPhi = 100;
  s.cameraAzimuth = 160; // from -z, into the opening
  s.cameraElevation = 25;
  s.ambient = 0;
  const OIIO::ImageBuf image = Render(s);
  float centre[3];
  image.getpixel(Size / 2, Size / 2, centre, 3);
  EXPECT_GT(centre[0], 0.3f) << "the inside of the cap must be lit by the headlight";
  const li::testing::ImageComparison c =
    li::testing::CompareWithBaseline(image, "PhongMapper_TwoSided");
  EXPECT_TRUE(c.passed) << c.message;
}

namespace
{
/// One flag per pixel (row-major, Size x Size).
using Mask = std::vector<char>;

/// The pixels `s`'s object covers: those that differ from the background in
/// a reference render of the same scene with the actor's lighting off (a flat
/// colour far from the background, the same mapper and geometry).
Mask Footprint(Scene s)
{
  s.unlit = true;
  s.color[0] = s.color[1] = s.color[2] = 1.0;
  s.redScale = 1.0;
  s.ambient = 0.5;
  s.diffuse = 0.5;
  const OIIO::ImageBuf image = Render(s);
  Mask mask(Size * Size, 0);
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      float pixel[3];
      image.getpixel(x, y, pixel, 3);
      for (int c = 0; c < 3; ++c)
      {
        mask[y * Size + x] |= std::abs(pixel[c] - Background[c]) > 0.25;
      }
    }
  }
  return mask;
}

/// Every pixel of `footprint` has the colour `inside`, and every other pixel
/// the background, within 1/255 per channel.
void ExpectRegions(const OIIO::ImageBuf& image,
  const Mask& footprint,
  const double inside[3],
  const std::string& what)
{
  std::size_t covered = 0, wrongInside = 0, wrongOutside = 0;
  std::string first;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const bool in = footprint[y * Size + x] != 0;
      const double* expected = in ? inside : Background;
      float pixel[3];
      image.getpixel(x, y, pixel, 3);
      bool wrong = false;
      for (int c = 0; c < 3; ++c)
      {
        wrong |= !(std::abs(pixel[c] - expected[c]) <= 1.0 / 255.0);
      }
      covered += in;
      (in ? wrongInside : wrongOutside) += wrong;
      if (wrong && first.empty())
      {
        first = "first at (" + std::to_string(x) + ", " + std::to_string(y) +
          "): " + std::to_string(pixel[0]) + " " + std::to_string(pixel[1]) + " " +
          std::to_string(pixel[2]) + ", expected " + std::to_string(expected[0]) + " " +
          std::to_string(expected[1]) + " " + std::to_string(expected[2]);
      }
    }
  }
  EXPECT_EQ(wrongInside, 0u) << what << ": pixels of the object's footprint (" << covered
                             << ") that differ; " << first;
  EXPECT_EQ(wrongOutside, 0u) << what << ": pixels outside the footprint that are not the "
                              << "background; " << first;
}

/// ExpectRegions with `s`'s footprint, which must be the sphere's (a third of
/// the image: radius 1 at distance 4, 40 degree view angle).
void ExpectOverTheObject(const OIIO::ImageBuf& image,
  const Scene& s,
  const double inside[3],
  const std::string& what)
{
  const Mask footprint = Footprint(s);
  const auto covered = std::count(footprint.begin(), footprint.end(), 1);
  ASSERT_GT(covered, Size * Size / 4) << "the reference render must show the sphere";
  ExpectRegions(image, footprint, inside, what);
}

/// ExpectRegions with no footprint: nothing but the background.
void ExpectNothingDrawn(const OIIO::ImageBuf& image, const std::string& what)
{
  ExpectRegions(image, Mask(Size * Size, 0), Background, what);
}
} // namespace

TEST(PhongMapper, ZeroNormalsGiveTheAmbientTermNotNaN)
{
  // n = 0: n.l = 0 for every light, so only ka (G + sum La) remains.
  Scene s = MixedScene(); // its ambient-only light has La = (0.1, 0.05, 0)
  s.zeroNormals = true;
  s.ambient = 0.4;
  s.globalAmbient[0] = s.globalAmbient[1] = s.globalAmbient[2] = 0.5;
  const OIIO::ImageBuf image = Render(s);
  const double ambientLight[3] = { 0.6, 0.55, 0.5 };
  double expected[3];
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = s.ambient * s.color[c] * ambientLight[c];
  }
  ExpectOverTheObject(image, s, expected, "ka (G + sum La) over the whole sphere");
}

TEST(PhongMapper, InvalidLightIsReportedOnceAndIgnored)
{
  Scene s;
  auto bad = Point(1.5, 1, 1.5);
  bad->SetAttenuationValues(-1, 0, 0);
  s.lights = { bad };
  s.globalAmbient[0] = s.globalAmbient[1] = s.globalAmbient[2] = 1.0;
  Rig rig(s);
  std::vector<std::string> errors;
  CollectMessages(rig.phong, errors);
  OIIO::ImageBuf image;
  for (int frame = 0; frame < 3; ++frame)
  {
    image = rig.Render();
  }
  ASSERT_EQ(errors.size(), 1u) << "one message for one problem, not one per frame";
  EXPECT_NE(errors[0].find("light 0 (point): AttenuationValues"), std::string::npos) << errors[0];
  // The light is ignored: ka G everywhere on the sphere.
  double expected[3];
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = s.ambient * s.color[c];
  }
  ExpectOverTheObject(image, s, expected, "ka G over the whole sphere");
}

// --- the bad-input contract (README, "Bad input") --------------------------

/// Renders `s` through vtkPhongMapper and returns the image, and the mapper's
/// errors and warnings in `errors`.
OIIO::ImageBuf RenderWatched(const Scene& s, std::vector<std::string>& errors, int frames = 1)
{
  Rig rig(s);
  CollectMessages(rig.phong, errors, true);
  OIIO::ImageBuf image;
  for (int frame = 0; frame < frames; ++frame)
  {
    image = rig.Render();
  }
  return image;
}

std::string Joined(const std::vector<std::string>& messages)
{
  std::string all;
  for (const std::string& m : messages)
  {
    all += m + "\n";
  }
  return all;
}

/// Number of pixels whose channels differ by more than 1/255.
int DifferentPixels(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b)
{
  int count = 0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      float p[3], q[3];
      a.getpixel(x, y, p, 3);
      b.getpixel(x, y, q, 3);
      count += std::abs(p[0] - q[0]) > 1.5f / 255 || std::abs(p[1] - q[1]) > 1.5f / 255 ||
        std::abs(p[2] - q[2]) > 1.5f / 255;
    }
  }
  return count;
}

TEST(PhongMapperBadInput, EmptyData)
{
  Scene s = MixedScene();
  s.edit = [](vtkPolyData* poly) { poly->Initialize(); };
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  ExpectNothingDrawn(image, "empty data");
}

TEST(PhongMapperBadInput, NoPolygons)
{
  // Lines only: drawn (VTK lights lines with its own code), no error.
  Scene s = MixedScene();
  s.edit = [](vtkPolyData* poly)
  {
    vtkNew<vtkCellArray> lines;
    for (vtkIdType i = 0; i + 1 < poly->GetNumberOfPoints(); i += 2)
    {
      lines->InsertNextCell({ i, i + 1 });
    }
    poly->SetPolys(nullptr);
    poly->SetLines(lines);
  };
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  Scene clean = MixedScene();
  EXPECT_GT(DifferentPixels(image, Render(clean)), Size * Size / 10) << "lines, not the sphere";
}

TEST(PhongMapperBadInput, NaNAndInfCoordinates)
{
  // The triangles of a NaN or Inf point are dropped by the rasterizer; the
  // rest of the sphere is unchanged.
  Scene s = MixedScene();
  s.edit = [](vtkPolyData* poly)
  {
    poly->GetPoints()->SetPoint(2000, std::nan(""), 0, 0);
    poly->GetPoints()->SetPoint(2500, 0, HUGE_VAL, 0);
  };
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  const int changed = DifferentPixels(image, Render(MixedScene()));
  EXPECT_LT(changed, Size * Size / 100) << "only the bad points' triangles may change";
}

TEST(PhongMapperBadInput, NaNNormalsGiveTheAmbientTerm)
{
  // A NaN normal is treated as a zero one: only ka (G + sum La) remains.
  Scene s = MixedScene(); // its ambient-only light has La = (0.1, 0.05, 0)
  s.edit = [](vtkPolyData* poly)
  {
    vtkDataArray* normals = poly->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      normals->SetTuple3(i, std::nan(""), 0, 1);
    }
  };
  s.ambient = 0.4;
  s.globalAmbient[0] = s.globalAmbient[1] = s.globalAmbient[2] = 0.5;
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  const double ambientLight[3] = { 0.6, 0.55, 0.5 };
  double expected[3];
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = s.ambient * s.color[c] * ambientLight[c];
  }
  ExpectOverTheObject(image, s, expected, "ka (G + sum La) over the whole sphere");
}

TEST(PhongMapperBadInput, MissingNormalsUseFacetNormals)
{
  // Without point normals VTK's shader takes each fragment's facet normal;
  // the lighting is ours and close to the smooth sphere's.
  Scene s = MixedScene();
  s.edit = [](vtkPolyData* poly) { poly->GetPointData()->SetNormals(nullptr); };
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  const int changed = DifferentPixels(image, Render(MixedScene()));
  EXPECT_GT(changed, 0) << "facets must show";
  EXPECT_LT(changed, Size * Size / 4);
}

TEST(PhongMapperBadInput, NormalsShorterThanThePointsAreAnError)
{
  Scene s = MixedScene();
  s.edit = [](vtkPolyData* poly)
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Short");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(5);
    normals->Fill(1.0);
    poly->GetPointData()->SetNormals(normals);
  };
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors, 3);
  ASSERT_EQ(errors.size(), 1u) << Joined(errors);
  EXPECT_NE(errors[0].find("\"Short\" has 5 tuples"), std::string::npos) << errors[0];
  ExpectNothingDrawn(image, "normals shorter than the points");
}

TEST(PhongMapperBadInput, NoLightsGiveGlobalAmbient)
{
  Scene s = MixedScene();
  s.lights.clear();
  s.globalAmbient[0] = 1.0;
  s.globalAmbient[1] = 0.5;
  s.globalAmbient[2] = 0.25;
  std::vector<std::string> errors;
  const OIIO::ImageBuf image = RenderWatched(s, errors);
  EXPECT_TRUE(errors.empty()) << Joined(errors);
  double expected[3];
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = s.ambient * s.color[c] * s.globalAmbient[c];
  }
  ExpectOverTheObject(image, s, expected, "ka G over the whole sphere");
}

TEST(PhongMapperBadInput, ThousandLightsAreCappedWithOneError)
{
  // Beyond the light limit (MaximumNumberOfLights, 64, or less on a driver
  // with fewer uniforms) the mapper says so once and renders the first
  // lights; the shader compiles in both the specialized and the all-features
  // form.
  const int cap = 64;
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (int i = 0; i < 1000; ++i)
  {
    const double a = 0.37 * i;
    auto light = i % 3 == 0 ? Distant(std::cos(a), std::sin(a), 1, 0.002, 0.002, 0.002)
                            : Point(2 * std::cos(a), 2 * std::sin(a), 2, 0.004, 0.003, 0.002);
    if (i % 3 == 2)
    {
      light->SetConeAngle(30);
    }
    lights.push_back(light);
  }
  for (bool specialize : { true, false })
  {
    SCOPED_TRACE(specialize ? "specialized" : "all features");
    Scene s = MixedScene();
    s.lights = lights;
    std::vector<std::string> errors;
    Rig rig(s);
    rig.phong->GetSettings()->SetSpecialization(specialize);
    CollectMessages(rig.phong, errors);
    OIIO::ImageBuf image = rig.Render();
    image = rig.Render();
    ASSERT_EQ(rig.phong->GetLightLimit(), cap) << "llvmpipe has room for 64 lights";
    ASSERT_EQ(errors.size(), 1u) << Joined(errors);
    const std::string expected =
      std::to_string(1000 - cap) + " lights beyond the maximum of " + std::to_string(cap);
    EXPECT_NE(errors[0].find(expected), std::string::npos) << errors[0];

    Scene first = s;
    first.lights.assign(lights.begin(), lights.begin() + cap);
    Rig reference(first);
    reference.phong->GetSettings()->SetSpecialization(specialize);
    EXPECT_EQ(DifferentPixels(image, reference.Render()), 0)
      << "the image must be that of the first " << cap << " lights";
  }
}

TEST(PhongMapperBadInput, ALowerLightLimitIsHonoured)
{
  // MaximumNumberOfLights = 3 (as a driver with few uniforms would force):
  // 5 lights render as the first 3, with one error naming the limit; the
  // all-features shader's arrays shrink with it.
  Scene s = MixedScene();
  s.lights.resize(5);
  for (bool specialize : { true, false })
  {
    SCOPED_TRACE(specialize ? "specialized" : "all features");
    Rig rig(s);
    rig.phong->GetSettings()->SetSpecialization(specialize);
    rig.phong->GetSettings()->SetMaximumNumberOfLights(3);
    std::vector<std::string> errors;
    CollectMessages(rig.phong, errors);
    const OIIO::ImageBuf image = rig.Render();
    EXPECT_EQ(rig.phong->GetLightLimit(), 3);
    ASSERT_EQ(errors.size(), 1u) << Joined(errors);
    EXPECT_NE(errors[0].find("2 lights beyond the maximum of 3"), std::string::npos) << errors[0];
    if (!specialize)
    {
      EXPECT_NE(rig.Source().find("li_lightType[3]"), std::string::npos) << "arrays of 3";
    }
    Scene first = s;
    first.lights.resize(3);
    Rig reference(first);
    reference.phong->GetSettings()->SetSpecialization(specialize);
    EXPECT_EQ(DifferentPixels(image, reference.Render()), 0);
  }
}

// --- the comparison catches small wrong changes ---------------------------

TEST(PhongMapper, FivePercentTintFailsTheBaseline)
{
  for (const char* name : { "Distant", "EightMixed" })
  {
    std::string error;
    const OIIO::ImageBuf baseline =
      li::testing::ReadBaseline(std::string("PhongMapper_") + name, error);
    ASSERT_TRUE(error.empty()) << error;
    Scene s = std::string(name) == "Distant" ? DistantScene() : MixedScene();
    s.redScale = 0.95;
    const li::testing::ImageComparison c = li::testing::CompareImages(Render(s), baseline);
    EXPECT_FALSE(c.passed) << c.message;
    std::cout << name << ", 5% less red: " << c.message << "\n";
  }
}

TEST(PhongMapper, FlippedNormalsFailTheBaseline)
{
  std::string error;
  const OIIO::ImageBuf baseline = li::testing::ReadBaseline("PhongMapper_Distant", error);
  ASSERT_TRUE(error.empty()) << error;
  Scene s = DistantScene();
  s.flipNormals = true;
  const li::testing::ImageComparison c = li::testing::CompareImages(Render(s), baseline);
  EXPECT_FALSE(c.passed) << c.message;
  std::cout << "flipped normals: " << c.message << "\n";
}

TEST(PhongMapper, RendersArePixelIdentical)
{
  const li::testing::ImageComparison c =
    li::testing::CompareImages(Render(MixedScene()), Render(MixedScene()));
  EXPECT_EQ(c.failingPixels, 0u) << c.message;
  EXPECT_EQ(c.maxError, 0.0) << c.message;
}

// --- specialization --------------------------------------------------------

namespace
{
bool Has(const std::string& source, const std::string& what)
{
  return source.find(what) != std::string::npos;
}
} // namespace

TEST(PhongMapperSpecialization, DistantOnlyHasNoAttenuationOrSpotCode)
{
  Scene s;
  s.lights = { Distant(1, 1, 1), Distant(-1, 0, 1, 0.5, 0.2, 0.2) };
  Rig rig(s);
  rig.Render();
  const std::string fs = rig.Source();
  ASSERT_TRUE(Has(fs, "AddDistantLights")) << fs;
  EXPECT_TRUE(Has(fs, "li_distantDiffuse[2]")) << fs;
  for (const char* absent : { "Attenuation",
         "SpotFactor",
         "li_spot",
         "li_point",
         "AddPointLights",
         "AddSpotLights",
         "AddAllLights",
         "lightColor0" })
  {
    EXPECT_FALSE(Has(fs, absent)) << "'" << absent << "' in\n" << fs;
  }
  EXPECT_EQ(rig.phong->GetShaderSignature(),
    "specialized per-fragment distant=2 point=0 spot=0 specular=phong clamp");
}

TEST(PhongMapperSpecialization, TrivialAttenuationHasNoAttenuationCode)
{
  Scene s;
  auto point = Point(1.5, 1, 1.5);
  point->SetAttenuationValues(1, 0, 0);
  s.lights = { point };
  Rig rig(s);
  rig.Render();
  EXPECT_TRUE(Has(rig.Source(), "AddPointLights"));
  EXPECT_FALSE(Has(rig.Source(), "Attenuation")) << rig.Source();
  const int before = rig.Rebuilds();
  point->SetAttenuationValues(1, 0.2, 0); // non-trivial: a new signature
  rig.Render();
  EXPECT_TRUE(Has(rig.Source(), "Attenuation(li_pointAttenuation[i]")) << rig.Source();
  EXPECT_EQ(rig.Rebuilds() - before, 1);
  point->SetAttenuationValues(1, 0.3, 0.1); // still non-trivial: values only
  rig.Render();
  EXPECT_EQ(rig.Rebuilds() - before, 1);
}

TEST(PhongMapperSpecialization, NoSpecularCodeWithoutSpecular)
{
  for (bool ksZero : { true, false })
  {
    Scene s;
    s.lights = { Distant(1, 1, 1) };
    if (ksZero)
    {
      s.specular = 0;
    }
    else
    {
      s.lights[0]->SetSpecularColor(0, 0, 0);
    }
    Rig rig(s);
    rig.Render();
    EXPECT_FALSE(Has(rig.Source(), "PhongSpecular")) << rig.Source();
    EXPECT_FALSE(Has(rig.Source(), "li_ks")) << rig.Source();
    EXPECT_TRUE(Has(rig.Source(), "AddLightDiffuse")) << rig.Source();
  }
}

TEST(PhongMapperSpecialization, SwitchedOffLightsAreAbsent)
{
  Scene s;
  s.lights = { Distant(1, 1, 1), Spot(0, 0, 3, 20) };
  s.lights[1]->SwitchOff();
  Rig rig(s);
  rig.Render();
  EXPECT_FALSE(Has(rig.Source(), "Spot")) << rig.Source();
  EXPECT_TRUE(Has(rig.Source(), "li_distantDiffuse[1]")) << rig.Source();
}

TEST(PhongMapperSpecialization, ClampOffHasNoSaturate)
{
  Scene s = DistantScene();
  Rig rig(s);
  rig.Render();
  EXPECT_TRUE(Has(rig.Source(), "li_color = Saturate(li_color);")) << rig.Source();
  const int before = rig.Rebuilds();
  rig.phong->GetSettings()->ClampOff();
  rig.Render();
  EXPECT_FALSE(Has(rig.Source(), "Saturate")) << rig.Source();
  EXPECT_EQ(rig.Rebuilds() - before, 1);
}

TEST(PhongMapperSpecialization, ValueSettingsDoNotModifyTheMapper)
{
  Scene s = DistantScene();
  Rig rig(s);
  rig.Render();
  const vtkMTimeType mtime = rig.phong->GetMTime();
  const int before = rig.Rebuilds();
  const OIIO::ImageBuf first = rig.Render();
  rig.phong->GetSettings()->SetShininess(3);
  rig.phong->GetSettings()->UseGlobalAmbientOn();
  rig.phong->GetSettings()->SetGlobalAmbient(0.3, 0.2, 0.1);
  const OIIO::ImageBuf second = rig.Render();
  EXPECT_EQ(rig.phong->GetMTime(), mtime);
  EXPECT_EQ(rig.Rebuilds() - before, 0);
  EXPECT_FALSE(li::testing::CompareImages(second, first).passed) << "the values must take effect";
}

TEST(PhongMapperSpecialization, LightingOffKeepsVtkCode)
{
  Scene s = MixedScene();
  Rig rig(s);
  rig.actor->GetProperty()->LightingOff();
  rig.Render();
  EXPECT_FALSE(Has(rig.Source(), "li_")) << rig.Source();
  EXPECT_FALSE(Has(rig.Source(), "ShadingPow")) << rig.Source();
}

TEST(PhongMapperSpecialization, HundredValueOnlyFramesRebuildNothing)
{
  Scene s = MixedScene();
  Rig rig(s);
  const OIIO::ImageBuf first = rig.Render();
  const int before = rig.Rebuilds();
  ASSERT_GT(before, 0);
  OIIO::ImageBuf last;
  for (int frame = 1; frame <= 100; ++frame)
  {
    const double t = frame / 100.0;
    for (int i = 0; i < rig.renderer->GetLights()->GetNumberOfItems(); ++i)
    {
      auto* light = vtkLight::SafeDownCast(rig.renderer->GetLights()->GetItemAsObject(i));
      if (light->GetDiffuseColor()[0] + light->GetDiffuseColor()[1] == 0)
      {
        light->SetAmbientColor(0.1 * t, 0.05, 0.1 * (1 - t)); // ambient-only stays so
        continue;
      }
      light->SetDiffuseColor(0.2 + 0.8 * t, 0.5, 1.0 - 0.5 * t);
      light->SetSpecularColor(1.0 - 0.5 * t, 0.8, 0.3 + 0.7 * t);
      double* p = light->GetPosition();
      light->SetPosition(p[0] + 0.01, p[1] - 0.01, p[2] + 0.005);
    }
    last = rig.Render();
  }
  EXPECT_EQ(rig.Rebuilds() - before, 0) << rig.phong->GetShaderSignature();
  // The values did reach the shader.
  EXPECT_FALSE(li::testing::CompareImages(last, first).passed);
}

TEST(PhongMapperSpecialization, AddingASpotRebuildsOnce)
{
  Scene s;
  s.lights = { Distant(1, 1, 1), Point(1.5, 1, 1.5) };
  Rig rig(s);
  rig.Render();
  EXPECT_FALSE(Has(rig.Source(), "SpotFactor"));
  const int before = rig.Rebuilds();
  rig.renderer->AddLight(Spot(0, 0, 3, 20));
  for (int frame = 0; frame < 5; ++frame)
  {
    rig.Render();
  }
  EXPECT_EQ(rig.Rebuilds() - before, 1) << rig.phong->GetShaderSignature();
  EXPECT_TRUE(Has(rig.Source(), "SpotFactor"));
  EXPECT_TRUE(Has(rig.Source(), "li_spotAxis[1]"));
}

TEST(PhongMapperSpecialization, OffGivesOneAllFeaturesShader)
{
  Scene s;
  s.lights = { Distant(1, 1, 1) };
  Rig rig(s);
  rig.phong->GetSettings()->SpecializationOff();
  const OIIO::ImageBuf general = rig.Render();
  EXPECT_TRUE(Has(rig.Source(), "AddAllLights")) << rig.Source();
  EXPECT_TRUE(Has(rig.Source(), "SpotFactor"));
  EXPECT_EQ(rig.phong->GetShaderSignature(),
    "all-features per-fragment distant=0 point=0 spot=0 "
    "attenuation specular=phong clamp");
  // Same picture as the specialized shader.
  rig.phong->GetSettings()->SpecializationOn();
  const OIIO::ImageBuf specialized = rig.Render();
  EXPECT_FALSE(Has(rig.Source(), "AddAllLights"));
  const li::testing::ImageComparison c = li::testing::CompareImages(general, specialized);
  EXPECT_TRUE(c.passed) << c.message;
}
