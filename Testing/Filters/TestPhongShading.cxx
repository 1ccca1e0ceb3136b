// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongShading: analytic Phong colours, every vtkLight and vtkProperty field
// changing the result as the mapping documents, invalid parameters, invalid
// normals, 8-bit output, composite input and SMP determinism.
#include "EnvironmentImages.h"
#include "FilterEvents.h"

#include "vtkPhongShading.h"

#include "EnvironmentInput.h"
#include "li/PhongShading.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kS = 1.0 / std::sqrt(2.0);
constexpr double kDeg = M_PI / 180.0;

using li::testing::EventCounter;
using li::testing::Watch;

vtkSmartPointer<vtkPolyData> MakePoints(const std::vector<glm::dvec3>& positions,
  const std::vector<glm::dvec3>& normals)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> n;
  n->SetName("Normals");
  n->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    points->InsertNextPoint(positions[i].x, positions[i].y, positions[i].z);
    n->InsertNextTuple3(normals[i].x, normals[i].y, normals[i].z);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->GetPointData()->SetNormals(n);
  return poly;
}

/// One point at the origin with n = z.
vtkSmartPointer<vtkPolyData> Origin()
{
  return MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
}

glm::dvec3 Tuple3(vtkDataArray* a, vtkIdType i)
{
  double t[3];
  a->GetTuple(i, t);
  return glm::dvec3(t[0], t[1], t[2]);
}

::testing::AssertionResult Near(const glm::dvec3& actual, const glm::dvec3& expected, double tol)
{
  if (glm::length(actual - expected) <= tol)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "got (" << actual.x << ", " << actual.y << ", " << actual.z << "), expected (" << expected.x
    << ", " << expected.y << ", " << expected.z << ")";
}

vtkSmartPointer<vtkLightCollection> Collection(std::initializer_list<vtkLight*> lights)
{
  auto c = vtkSmartPointer<vtkLightCollection>::New();
  for (vtkLight* l : lights)
  {
    c->AddItem(l);
  }
  return c;
}

vtkSmartPointer<vtkLight> Distant(double x, double y, double z)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetPosition(x, y, z);
  return light;
}

vtkSmartPointer<vtkLight> Point(double x, double y, double z)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetPosition(x, y, z);
  return light;
}

vtkDataSet* Out(vtkPhongShading* filter)
{
  return vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
}

/// PhongColor of point i after running the filter on input.
glm::dvec3 Shade(vtkPhongShading* filter, vtkDataObject* input, vtkIdType i = 0)
{
  filter->SetInputData(input);
  filter->Modified();
  filter->Update();
  vtkDataArray* color = Out(filter)->GetPointData()->GetArray("PhongColor");
  if (!color)
  {
    ADD_FAILURE() << "no PhongColor";
    return glm::dvec3(-1);
  }
  return Tuple3(color, i);
}

/// The filter with an eye on +z and material ka = 0.1, kd = 0.6, ks = 0.3.
vtkSmartPointer<vtkPhongShading> Filter(vtkLightCollection* lights)
{
  auto filter = vtkSmartPointer<vtkPhongShading>::New();
  filter->SetLights(lights);
  filter->SetEyePosition(0, 0, 5);
  filter->GetProperty()->SetAmbient(0.1);
  filter->GetProperty()->SetDiffuse(0.6);
  filter->GetProperty()->SetSpecular(0.3);
  filter->GetProperty()->SetSpecularPower(8);
  return filter;
}
} // namespace

TEST(PhongShading, DistantLightAt45Degrees)
{
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  // v = z: cos theta = cos phi = 1/sqrt2; La = 0, G = 0.
  const double expected = 0.6 * kS + 0.3 * std::pow(kS, 8);
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(expected), 1e-7));
  filter->SetEyePosition(-5, 0, 5); // v = r: cos phi = 1
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(0.6 * kS + 0.3), 1e-7));
  vtkDataArray* color = Out(filter)->GetPointData()->GetArray("PhongColor");
  EXPECT_EQ(color->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(color->GetNumberOfComponents(), 3);
}

TEST(PhongShading, PointLightAttenuationAtSeveralDistances)
{
  vtkSmartPointer<vtkLight> light = Point(0, 0, 1);
  light->SetAttenuationValues(1, 0.5, 0.25);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->GetProperty()->SetSpecular(0);
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetDiffuse(1);
  for (double d : { 0.5, 1.0, 2.0, 4.0, 8.0 })
  {
    light->SetPosition(0, 0, d);
    const double expected = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
    EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(expected), 1e-7)) << "distance " << d;
  }
}

TEST(PhongShading, SpotInsideOnTheEdgeAndOutsideTheCone)
{
  // Spot at (0,0,1) shining down -z with a 45 degree half angle, exponent 2;
  // the point at (tan a, 0, 0) sees it at angle a off the axis, with n.l = cos a.
  vtkNew<vtkLight> spot;
  spot->PositionalOn();
  spot->SetPosition(0, 0, 1);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(45);
  spot->SetExponent(2);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ spot }));
  filter->GetProperty()->SetSpecular(0);
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetDiffuse(1);
  struct Case
  {
    double degrees;
    bool lit;
  };
  for (const Case c : { Case{ 0, true },
         Case{ 20, true },
         Case{ 45 - 1e-6, true },
         Case{ 45 + 1e-6, false },
         Case{ 60, false } })
  {
    const double a = c.degrees * kDeg;
    auto input = MakePoints({ { std::tan(a), 0, 0 } }, { { 0, 0, 1 } });
    const double expected = c.lit ? std::pow(std::cos(a), 3) : 0.0;
    EXPECT_TRUE(Near(Shade(filter, input), glm::dvec3(expected), 1e-7)) << c.degrees << " deg";
  }
}

TEST(PhongShading, SeveralLightsAddUp)
{
  vtkSmartPointer<vtkLight> a = Distant(1, 0, 1);
  vtkSmartPointer<vtkLight> b = Point(-1, 2, 3);
  b->SetDiffuseColor(0.2, 0.5, 1);
  vtkSmartPointer<vtkLight> c = Distant(0, -1, 2);
  c->SetSpecularColor(1, 0, 0.5);
  vtkSmartPointer<vtkPhongShading> filter = Filter(nullptr);
  filter->GetProperty()->SetAmbient(0);
  filter->ClampOff();
  glm::dvec3 sum(0.0);
  for (vtkLight* light : { a.Get(), b.Get(), c.Get() })
  {
    filter->SetLights(Collection({ light }));
    sum += Shade(filter, Origin());
  }
  filter->SetLights(Collection({ a, b, c }));
  EXPECT_TRUE(Near(Shade(filter, Origin()), sum, 1e-6));
  EXPECT_GT(sum.x, 1.0) << "the test needs the sum above the clamp";
}

TEST(PhongShading, AmbientOnlyLightAndGlobalAmbient)
{
  vtkNew<vtkLight> ambient;
  ambient->SetDiffuseColor(0, 0, 0);
  ambient->SetSpecularColor(0, 0, 0);
  ambient->SetAmbientColor(0.2, 0.3, 0.4);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ ambient }));
  filter->GetProperty()->SetAmbient(0.5);
  filter->GetProperty()->SetAmbientColor(1, 0.5, 1);
  filter->SetGlobalAmbient(0.1, 0.1, 0.1);
  // ka (G + La), whatever the normal: ka = (0.5, 0.25, 0.5).
  const glm::dvec3 expected(0.5 * 0.3, 0.25 * 0.4, 0.5 * 0.5);
  auto input = MakePoints({ { 0, 0, 0 }, { 1, 0, 0 } }, { { 0, 0, 1 }, { 0, 0, -1 } });
  EXPECT_TRUE(Near(Shade(filter, input, 0), expected, 1e-7));
  EXPECT_TRUE(Near(Shade(filter, input, 1), expected, 1e-7));

  vtkNew<vtkRenderer> renderer; // a renderer's Ambient replaces GlobalAmbient
  renderer->SetAmbient(0.3, 0.3, 0.3);
  filter->SetRenderer(renderer);
  const glm::dvec3 withRenderer(0.5 * 0.5, 0.25 * 0.6, 0.5 * 0.7);
  EXPECT_TRUE(Near(Shade(filter, input, 0), withRenderer, 1e-7));
}

TEST(PhongShading, ClampSaturatesAndCanBeSwitchedOff)
{
  vtkSmartPointer<vtkLight> light = Distant(0, 0, 1);
  light->SetIntensity(5);
  light->SetDiffuseColor(1, 0.1, 0);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetSpecular(0.1);
  // n.l = 1, r.v = 1: I = 5 (0.6 Ld + 0.1) = (3.5, 0.8, 0.5).
  const glm::dvec3 hdr(5 * (0.6 + 0.1), 5 * (0.06 + 0.1), 5 * 0.1);
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(1, hdr.y, hdr.z), 1e-6));
  filter->ClampOff();
  EXPECT_TRUE(Near(Shade(filter, Origin()), hdr, 1e-6));
}

TEST(PhongShading, BlinnVersusPhong)
{
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetDiffuse(0);
  filter->GetProperty()->SetSpecular(1);
  // l at 45 degrees, v = z: r.v = cos 45; h halfway, n.h = cos 22.5.
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(std::pow(kS, 8)), 1e-7));
  filter->SetSpecularModelToBlinnPhong();
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(std::pow(std::cos(22.5 * kDeg), 8)), 1e-7));
}

TEST(PhongShading, ShininessTenThousandNeitherOverflowsNorGivesNaN)
{
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetDiffuse(0);
  filter->GetProperty()->SetSpecular(1);
  filter->SetShininessOverride(1e4);
  filter->SetEyePosition(-5, 0, 5); // v = r: 1^1e4 = 1
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(1), 1e-6));
  filter->SetEyePosition(0, 0, 5); // cos 45 ^ 1e4 underflows to 0
  const glm::dvec3 c = Shade(filter, Origin());
  EXPECT_TRUE(Near(c, glm::dvec3(0), 0)) << "finite and zero";
}

TEST(PhongShading, ShininessZeroUsesPowZeroZeroEqualsOne)
{
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->GetProperty()->SetAmbient(0);
  filter->GetProperty()->SetDiffuse(0);
  filter->GetProperty()->SetSpecular(0.5);
  filter->SetShininessOverride(0);
  filter->SetEyePosition(5, 0, 5); // v = l: r.v = 0, and 0^0 = 1
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(0.5), 1e-7));
  filter->SetEyePosition(5, 0, 0.5); // r.v < 0: still x^0 = 1 for a lit point
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(0.5), 1e-7));
  light->SetPosition(1, 0, -1); // light behind the surface: no specular even with alpha 0
  EXPECT_TRUE(Near(Shade(filter, Origin()), glm::dvec3(0), 0));
}

// --- The mapping, field by field ------------------------------------------
// Base scene: a point light at (0, 0, 2) above the point at the origin (n = z),
// eye on +z: n.l = r.v = 1, attenuation 1. Material ka = kd = 0.5, ks = 0.25,
// alpha = 4. I = 0.5 La + 0.5 Ld + 0.25 Ls = 0.75 per channel for a white light.
namespace
{
struct Scene
{
  vtkSmartPointer<vtkLight> light = Point(0, 0, 2);
  vtkSmartPointer<vtkPhongShading> filter = vtkSmartPointer<vtkPhongShading>::New();
  Scene()
  {
    this->filter->SetLights(Collection({ this->light }));
    this->filter->SetEyePosition(0, 0, 5);
    this->filter->ClampOff();
    vtkProperty* p = this->filter->GetProperty();
    p->SetAmbient(0.5);
    p->SetDiffuse(0.5);
    p->SetSpecular(0.25);
    p->SetSpecularPower(4);
  }
  glm::dvec3 Color() { return Shade(this->filter, Origin()); }
};
// At 45 degrees (light at (2, 0, 2)): n.l = r.v = 1/sqrt2.
const double kTilted = 0.5 * kS + 0.25 * std::pow(kS, 4);
} // namespace

TEST(PhongMappingFields, BaseScene)
{
  Scene s;
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
}

TEST(PhongMappingFields, LightAmbientColorIsLaAndVtkOwnLightingIgnoresIt)
{
  Scene s;
  s.light->SetAmbientColor(0.2, 0.4, 0.6);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75) + 0.5 * glm::dvec3(0.2, 0.4, 0.6), 1e-7));
}

TEST(PhongMappingFields, LightDiffuseColorIsLd)
{
  Scene s;
  s.light->SetDiffuseColor(1, 0, 0.5);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75, 0.25, 0.5), 1e-7));
}

TEST(PhongMappingFields, LightSpecularColorIsLs)
{
  Scene s;
  s.light->SetSpecularColor(0, 1, 0.4);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5, 0.75, 0.6), 1e-7));
}

TEST(PhongMappingFields, IntensityScalesAllThreeColours)
{
  Scene s;
  s.light->SetAmbientColor(0.2, 0.2, 0.2);
  s.light->SetIntensity(0.5);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5 * (0.75 + 0.1)), 1e-7));
}

TEST(PhongMappingFields, PositionOfAPointLight)
{
  Scene s;
  s.light->SetPosition(2, 0, 2);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(kTilted), 1e-7));
}

TEST(PhongMappingFields, FocalPointGivesTheDirectionOfADistantLight)
{
  Scene s;
  s.light->PositionalOff();
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
  s.light->SetFocalPoint(-2, 0, 0); // Position - FocalPoint = (2, 0, 2)
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(kTilted), 1e-7));
  s.light->PositionalOn(); // a point light ignores its focal point
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
}

TEST(PhongMappingFields, PositionalSwitchesAttenuationOn)
{
  Scene s;
  s.light->SetAttenuationValues(1, 0, 1); // 1/(1 + q^2) = 1/5 at q = 2
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75 / 5), 1e-7));
  s.light->PositionalOff(); // distant: not attenuated
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
}

TEST(PhongMappingFields, AttenuationValuesAreABC)
{
  Scene s;
  for (const glm::dvec3 abc :
    { glm::dvec3(2, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0.5, 0.25, 0.125) })
  {
    s.light->SetAttenuationValues(abc.x, abc.y, abc.z);
    const double att = 1.0 / (abc.x + abc.y * 2 + abc.z * 4);
    EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75 * att), 1e-7))
      << abc.x << " " << abc.y << " " << abc.z;
  }
}

TEST(PhongMappingFields, ConeAngleMakesASpotAndCutsIt)
{
  Scene s;
  const double t = 2 * std::tan(20 * kDeg); // tilt the axis by 20 degrees
  s.light->SetFocalPoint(t, 0, 0);
  s.light->SetConeAngle(30);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75 * std::cos(20 * kDeg)), 1e-7)) << "exponent 1";
  s.light->SetConeAngle(10);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0), 0)) << "outside the cone";
  s.light->SetConeAngle(90);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7)) << ">= 90: a point light";
}

TEST(PhongMappingFields, ExponentIsTheSpotExponent)
{
  Scene s;
  const double t = 2 * std::tan(20 * kDeg);
  s.light->SetFocalPoint(t, 0, 0);
  s.light->SetConeAngle(30);
  s.light->SetExponent(3);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75 * std::pow(std::cos(20 * kDeg), 3)), 1e-7));
  s.light->SetExponent(0);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
}

TEST(PhongMappingFields, SwitchOffRemovesTheLight)
{
  Scene s;
  s.light->SetAmbientColor(1, 1, 1);
  vtkSmartPointer<vtkLight> other = Distant(2, 0, 2);
  s.filter->SetLights(Collection({ s.light, other }));
  s.light->SwitchOff();
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(kTilted), 1e-7)) << "only the other light, no La";
  other->SwitchOff();
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0), 0));
}

TEST(PhongMappingFields, HeadlightAndCameraLightFollowTheCamera)
{
  Scene s;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 5);
  s.filter->SetCamera(camera);
  s.light->SetLightTypeToHeadlight();
  s.light->PositionalOff();
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7));
  camera->SetPosition(5, 0, 5); // l = v at 45 degrees: r.v = 0
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5 * kS), 1e-7));

  camera->SetPosition(0, 0, 5);
  s.light->SetLightTypeToCameraLight();
  s.light->SetPosition(1, 0, 1); // camera frame: (5, 0, 5) in the world
  s.light->SetFocalPoint(0, 0, 0);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(kTilted), 1e-7));
}

TEST(PhongMappingFields, PropertyFields)
{
  Scene s;
  s.light->SetAmbientColor(0.2, 0.2, 0.2);
  vtkProperty* p = s.filter->GetProperty();
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75 + 0.1), 1e-7));
  p->SetAmbientColor(1, 0, 0);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.85, 0.75, 0.75), 1e-7)) << "AmbientColor";
  p->SetAmbient(0);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.75), 1e-7)) << "Ambient";
  p->SetDiffuse(1);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(1.25), 1e-7)) << "Diffuse";
  p->SetDiffuseColor(0, 1, 0.5);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.25, 1.25, 0.75), 1e-7)) << "DiffuseColor";
  p->SetDiffuse(0);
  p->SetSpecular(1);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(1), 1e-7)) << "Specular";
  p->SetSpecularColor(0.5, 0, 1);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5, 0, 1), 1e-7)) << "SpecularColor";
  s.light->SetPosition(2, 0, 2); // r.v = 1/sqrt2: the exponent matters
  p->SetSpecularPower(16);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5, 0, 1) * std::pow(kS, 16), 1e-7)) << "SpecularPower";
  s.filter->SetShininessOverride(2);
  EXPECT_TRUE(Near(s.Color(), glm::dvec3(0.5, 0, 1) * 0.5, 1e-7)) << "ShininessOverride";
}

// --- Robustness ----------------------------------------------------------

TEST(PhongShading, InvalidParametersGiveAnErrorNoArrayAndKeepTheInput)
{
  struct Case
  {
    const char* expect;
    std::function<void(vtkLight*, vtkPhongShading*)> edit;
  };
  const std::vector<Case> cases = {
    { "light 0 (point): AttenuationValues",
      [](vtkLight* l, vtkPhongShading*) { l->SetAttenuationValues(0, 0, 0); } },
    { "AttenuationValues",
      [](vtkLight* l, vtkPhongShading*) { l->SetAttenuationValues(-1, 0, 0); } },
    { "light 0 (spot): ConeAngle must be in (0, 90) degrees, got 0",
      [](vtkLight* l, vtkPhongShading*) { l->SetConeAngle(0); } },
    { "ConeAngle must be finite", [](vtkLight* l, vtkPhongShading*) { l->SetConeAngle(kNaN); } },
    { "Exponent must be finite",
      [](vtkLight* l, vtkPhongShading*)
      {
        l->SetConeAngle(30);
        l->SetExponent(kNaN);
      } },
    { "Position must be finite",
      [](vtkLight* l, vtkPhongShading*) { l->SetPosition(0, kNaN, 1); } },
    { "Intensity", [](vtkLight* l, vtkPhongShading*) { l->SetIntensity(kNaN); } },
    { "DiffuseColor", [](vtkLight* l, vtkPhongShading*) { l->SetDiffuseColor(-1, 0, 0); } },
    { "Property",
      [](vtkLight*, vtkPhongShading* f) { f->GetProperty()->SetDiffuseColor(kNaN, 0, 0); } },
    { "shininess override", [](vtkLight*, vtkPhongShading* f) { f->SetShininessOverride(kNaN); } },
    { "GlobalAmbient", [](vtkLight*, vtkPhongShading* f) { f->SetGlobalAmbient(-1, 0, 0); } },
    { "property is null", [](vtkLight*, vtkPhongShading* f) { f->SetProperty(nullptr); } },
  };
  for (const Case& c : cases)
  {
    Scene s;
    auto input = Origin();
    vtkNew<vtkFloatArray> keep;
    keep->SetName("Keep");
    keep->InsertNextValue(7);
    input->GetPointData()->AddArray(keep);
    c.edit(s.light, s.filter);
    auto events = Watch(s.filter);
    s.filter->SetInputData(input);
    s.filter->Update();
    EXPECT_EQ(events->Errors, 1) << c.expect;
    EXPECT_NE(events->LastMessage.find(c.expect), std::string::npos)
      << "expected \"" << c.expect << "\" in \"" << events->LastMessage << "\"";
    vtkPointData* pd = Out(s.filter)->GetPointData();
    EXPECT_EQ(pd->GetArray("PhongColor"), nullptr) << c.expect;
    ASSERT_NE(pd->GetArray("Keep"), nullptr) << c.expect;
    EXPECT_EQ(pd->GetArray("Keep")->GetTuple1(0), 7) << c.expect;
  }
}

TEST(PhongShading, BadNormalsAndPointsAreBlackAndCounted)
{
  auto input = MakePoints({ { 0, 0, 0 }, { 1, 0, 0 }, { kNaN, 0, 0 }, { 0, 0, 5 }, { 2, 0, 0 } },
    { { 0, 0, 3 }, { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, kNaN, 1 } });
  vtkSmartPointer<vtkLight> light = Distant(0, 0, 1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ light }));
  filter->ReportInvalidOn();
  auto events = Watch(filter);
  filter->SetInputData(input);
  filter->Update();
  vtkPointData* pd = Out(filter)->GetPointData();
  vtkDataArray* color = pd->GetArray("PhongColor");
  vtkDataArray* mask = pd->GetArray("InvalidNormals");
  ASSERT_NE(color, nullptr);
  ASSERT_NE(mask, nullptr);
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 4);
  EXPECT_EQ(events->Warnings, 1);
  EXPECT_NE(events->LastMessage.find("4 points"), std::string::npos) << events->LastMessage;
  EXPECT_TRUE(Near(Tuple3(color, 0), glm::dvec3(0.6 + 0.3), 1e-7)) << "non-unit normal normalized";
  for (vtkIdType i = 1; i < 5; ++i)
  {
    const glm::dvec3 c = Tuple3(color, i);
    EXPECT_TRUE(Near(c, glm::dvec3(0), 0)) << "point " << i; // also rules out NaN
    EXPECT_EQ(mask->GetTuple1(i), 1) << "point " << i;
  }
  EXPECT_EQ(mask->GetTuple1(0), 0);
}

TEST(PhongShading, UnsignedCharColorsAreRoundedAndActive)
{
  Scene s;
  s.filter->ClampOn();
  s.filter->GenerateUnsignedCharColorsOn();
  s.light->SetDiffuseColor(1, 0, 4); // 0.75, 0.25, 2.25 -> clamp 1
  const glm::dvec3 c = s.Color();
  EXPECT_TRUE(Near(c, glm::dvec3(0.75, 0.25, 1), 1e-7));
  vtkDataArray* rgb = Out(s.filter)->GetPointData()->GetScalars();
  ASSERT_NE(rgb, nullptr);
  EXPECT_STREQ(rgb->GetName(), "PhongColorRGB");
  EXPECT_EQ(rgb->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_TRUE(Near(Tuple3(rgb, 0), glm::dvec3(191, 64, 255), 0)); // round(191.25), round(63.75)
  s.filter->ClampOff(); // 8-bit output is clamped regardless
  s.Color();
  EXPECT_TRUE(
    Near(Tuple3(Out(s.filter)->GetPointData()->GetScalars(), 0), glm::dvec3(191, 64, 255), 0));
}

TEST(PhongShading, TwoSidedFlipsNormalsFacingAway)
{
  Scene s;
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, -1 } });
  EXPECT_TRUE(Near(Shade(s.filter, input), glm::dvec3(0), 0));
  s.filter->TwoSidedOn();
  EXPECT_TRUE(Near(Shade(s.filter, input), glm::dvec3(0.75), 1e-7));
}

TEST(PhongShading, CompositeInputAndPreservedArrays)
{
  vtkNew<vtkMultiBlockDataSet> blocks;
  auto a = Origin();
  vtkNew<vtkFloatArray> keep;
  keep->SetName("Keep");
  keep->InsertNextValue(1);
  a->GetPointData()->AddArray(keep);
  blocks->SetBlock(0, a);
  blocks->SetBlock(1, MakePoints({ { 0, 0, 0 } }, { { 1, 0, 1 } }));
  Scene s;
  s.filter->SetInputData(blocks);
  s.filter->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(s.filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  auto* b0 = vtkDataSet::SafeDownCast(out->GetBlock(0));
  auto* b1 = vtkDataSet::SafeDownCast(out->GetBlock(1));
  ASSERT_TRUE(b0 && b1);
  EXPECT_TRUE(Near(Tuple3(b0->GetPointData()->GetArray("PhongColor"), 0), glm::dvec3(0.75), 1e-7));
  EXPECT_NE(b0->GetPointData()->GetArray("Keep"), nullptr);
  EXPECT_NE(b0->GetPointData()->GetNormals(), nullptr);
  // n = (1,0,1)/sqrt2, l = v = z: n.l = 1/sqrt2, r = (1,0,0): r.v = 0.
  EXPECT_TRUE(
    Near(Tuple3(b1->GetPointData()->GetArray("PhongColor"), 0), glm::dvec3(0.5 * kS), 1e-7));
}

TEST(PhongShading, ResultsAreIdenticalForEverySMPBackend)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(300);
  sphere->SetPhiResolution(300);
  sphere->Update();
  vtkSmartPointer<vtkLight> a = Distant(1, 2, 3);
  vtkNew<vtkLight> b;
  b->PositionalOn();
  b->SetPosition(0.3, -2, 1);
  b->SetConeAngle(40);
  b->SetAttenuationValues(1, 0.2, 0.1);
  vtkSmartPointer<vtkPhongShading> filter = Filter(Collection({ a, b }));
  filter->GenerateUnsignedCharColorsOn();
  const std::string backend = vtkSMPTools::GetBackend();
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  filter->SetInputData(sphere->GetOutput());
  filter->Update();
  vtkNew<vtkFloatArray> sequential;
  sequential->DeepCopy(Out(filter)->GetPointData()->GetArray("PhongColor"));
  ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  filter->Modified();
  filter->Update();
  vtkSMPTools::SetBackend(backend.c_str());
  vtkDataArray* threaded = Out(filter)->GetPointData()->GetArray("PhongColor");
  ASSERT_EQ(sequential->GetNumberOfValues(), threaded->GetNumberOfValues());
  vtkIdType differ = 0;
  double maxValue = 0;
  for (vtkIdType i = 0; i < sequential->GetNumberOfValues(); ++i)
  {
    differ += sequential->GetValue(i) != threaded->GetVariantValue(i).ToFloat() ? 1 : 0;
    maxValue = std::max(maxValue, static_cast<double>(sequential->GetValue(i)));
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(maxValue, 0.5) << "the scene must be lit for the comparison to mean anything";
}

namespace
{
/// A sphere of normals around the origin, seen from +z, with an extra array
/// "Keep" that must survive; lights and material of Filter().
struct EnvironmentScene
{
  vtkSmartPointer<vtkPolyData> input;
  vtkSmartPointer<vtkLight> light = Distant(1, 2, 3);
  vtkSmartPointer<vtkPhongShading> filter;
  EnvironmentScene()
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(12);
    sphere->Update();
    this->input = sphere->GetOutput();
    vtkNew<vtkFloatArray> keep;
    keep->SetName("Keep");
    keep->SetNumberOfTuples(this->input->GetNumberOfPoints());
    keep->FillValue(7.0f);
    this->input->GetPointData()->AddArray(keep);
    this->filter = Filter(Collection({ this->light }));
    this->filter->ClampOff();
    this->filter->SetInputData(this->input);
  }
  /// PhongColor after an update (a deep copy), or empty with an error.
  vtkSmartPointer<vtkFloatArray> Run()
  {
    this->filter->Modified();
    this->filter->Update();
    vtkDataArray* color = Out(this->filter)->GetPointData()->GetArray("PhongColor");
    if (!color)
    {
      return nullptr;
    }
    auto copy = vtkSmartPointer<vtkFloatArray>::New();
    copy->DeepCopy(color);
    return copy;
  }
  /// The point arrays of the input are all in the output, with their values.
  ::testing::AssertionResult KeepsInputArrays()
  {
    vtkPointData* pd = Out(this->filter)->GetPointData();
    if (!pd->GetNormals() || !pd->GetArray("Keep") || pd->GetArray("Keep")->GetTuple1(0) != 7.0)
    {
      return ::testing::AssertionFailure() << "an input array was lost";
    }
    return ::testing::AssertionSuccess();
  }
};

/// color = reference + kr E0 at every point, to float's rounding.
::testing::AssertionResult AddsKrE0(vtkDataArray* color,
  vtkDataArray* reference,
  const glm::dvec3& kr,
  const glm::dvec3& e0)
{
  if (!color || !reference || color->GetNumberOfTuples() != reference->GetNumberOfTuples())
  {
    return ::testing::AssertionFailure() << "missing PhongColor";
  }
  for (vtkIdType i = 0; i < color->GetNumberOfTuples(); ++i)
  {
    const glm::dvec3 expected = Tuple3(reference, i) + kr * e0;
    ::testing::AssertionResult near = Near(Tuple3(color, i), expected, 1e-6);
    if (!near)
    {
      return near << " at point " << i;
    }
  }
  return ::testing::AssertionSuccess();
}

using li::testing::ConstantEnvironment;
using li::testing::CubeMapEnvironment;
using li::testing::MakeEnvironmentImage;
} // namespace

TEST(PhongShadingEnvironment, ConstantEnvironmentAddsKrE0FromEachSource)
{
  EnvironmentScene s;
  const vtkSmartPointer<vtkFloatArray> reference = s.Run();
  ASSERT_NE(reference, nullptr);
  const glm::dvec3 kr(0.5, 0.25, 0.75);
  const glm::dvec3 e0(double(0.2f), double(0.4f), double(0.8f)); // the texels, floats
  s.filter->SetReflectivity(kr.x, kr.y, kr.z);
  // (a) an image on input port 1.
  s.filter->SetEnvironmentData(ConstantEnvironment(0.2f, 0.4f, 0.8f));
  auto events = Watch(s.filter);
  EXPECT_TRUE(AddsKrE0(s.Run(), reference, kr, e0)) << "input port 1";
  EXPECT_TRUE(s.KeepsInputArrays());
  EXPECT_EQ(events->Errors + events->Warnings, 0) << events->Messages;
  // 8-bit: sRGB-decoded.
  s.filter->SetEnvironmentData(MakeEnvironmentImage<vtkUnsignedCharArray>(
    2, 1, 1, 4, [](vtkIdType, int c) { return c == 3 ? 0.0 : 64.0 * (c + 1); }));
  const glm::dvec3 decoded(float(li::SrgbToLinear(64 / 255.0)),
    float(li::SrgbToLinear(128 / 255.0)),
    float(li::SrgbToLinear(192 / 255.0)));
  EXPECT_TRUE(AddsKrE0(s.Run(), reference, kr, decoded)) << "8-bit sRGB, alpha ignored";
  // (b) EnvironmentTexture, a cube map, when port 1 is not connected.
  s.filter->SetEnvironmentConnection(nullptr);
  s.filter->SetEnvironmentTexture(CubeMapEnvironment(6, 2, [&](int, int c) { return e0[c]; }));
  EXPECT_TRUE(AddsKrE0(s.Run(), reference, kr, e0)) << "cube map";
  // (c) the Renderer's environment texture (its ambient adds to the
  // reference: compare with the same renderer at Reflectivity 0).
  s.filter->SetEnvironmentTexture(nullptr);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTexture> texture;
  texture->SetInputData(ConstantEnvironment(0.2f, 0.4f, 0.8f));
  renderer->SetEnvironmentTexture(texture);
  s.filter->SetRenderer(renderer);
  s.filter->SetReflectivity(0, 0, 0);
  const vtkSmartPointer<vtkFloatArray> withRenderer = s.Run();
  s.filter->SetReflectivity(kr.x, kr.y, kr.z);
  EXPECT_TRUE(AddsKrE0(s.Run(), withRenderer, kr, e0)) << "renderer";
  EXPECT_EQ(events->Errors + events->Warnings, 0) << events->Messages;
  // Clamp on: the term is added before the clamp.
  s.filter->ClampOn();
  const vtkSmartPointer<vtkFloatArray> clamped = s.Run();
  ASSERT_NE(clamped, nullptr);
  for (vtkIdType i = 0; i < clamped->GetNumberOfTuples(); ++i)
  {
    const glm::dvec3 sum = Tuple3(withRenderer, i) + kr * e0;
    EXPECT_TRUE(Near(Tuple3(clamped, i), glm::clamp(sum, 0.0, 1.0), 1e-6)) << "point " << i;
  }
}

TEST(PhongShadingEnvironment, TheEnvironmentIsSampledAlongTheViewReflectionInItsFrame)
{
  // A mirror (ka = kd = ks = 0, kr = 1): PhongColor = E(r_v) exactly as the
  // core samples the image the adapter prepares, in the filter's frame.
  EnvironmentScene s;
  s.filter->GetProperty()->SetAmbient(0);
  s.filter->GetProperty()->SetDiffuse(0);
  s.filter->GetProperty()->SetSpecular(0);
  s.filter->SetReflectivity(1, 1, 1);
  const auto image = MakeEnvironmentImage<vtkFloatArray>(16,
    8,
    1,
    3,
    [](vtkIdType t, int c) { return float(c == 0 ? t % 16 : (c == 1 ? t / 16 : 1.0 + t % 5)); });
  s.filter->SetEnvironmentData(image);
  struct Case
  {
    glm::dvec3 up, right;
    int maximumSize;
  } cases[] = { { { 0, 1, 0 }, { 1, 0, 0 }, 0 },
    { { 1, 0, 0 }, { 0, 0, 1 }, 0 },
    { { 0, 0, -2 }, { 0, 3, 1 }, 0 },
    { { 0, 1, 0 }, { 1, 0, 0 }, 4 } };
  vtkSmartPointer<vtkFloatArray> previous;
  for (const Case& c : cases)
  {
    s.filter->SetEnvironmentUp(c.up.x, c.up.y, c.up.z);
    s.filter->SetEnvironmentRight(c.right.x, c.right.y, c.right.z);
    s.filter->SetMaximumEnvironmentSize(c.maximumSize);
    auto events = Watch(s.filter);
    const vtkSmartPointer<vtkFloatArray> color = s.Run();
    ASSERT_NE(color, nullptr) << events->Messages;
    EXPECT_EQ(events->Warnings, c.maximumSize > 0 ? 1 : 0) << events->Messages;
    li::EnvironmentImage prepared;
    std::string error, warning;
    ASSERT_TRUE(li::vtk::EnvironmentFromImage(image, c.maximumSize, prepared, error, warning));
    li::EnvironmentFrame<double> frame;
    frame.up = c.up;
    frame.right = c.right;
    vtkDataArray* normals = s.input->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < s.input->GetNumberOfPoints(); ++i)
    {
      double p[3];
      s.input->GetPoint(i, p);
      const glm::dvec3 v = glm::normalize(glm::dvec3(0, 0, 5) - glm::dvec3(p[0], p[1], p[2]));
      const glm::dvec3 n = glm::normalize(Tuple3(normals, i));
      const glm::dvec3 e = li::SampleEnvironment(prepared, frame, li::Reflect(v, n));
      EXPECT_TRUE(Near(Tuple3(color, i), e, 1e-6 * (1 + glm::length(e))))
        << "point " << i << " up (" << c.up.x << ", " << c.up.y << ", " << c.up.z << ") size "
        << c.maximumSize;
    }
    if (previous)
    {
      double change = 0;
      for (vtkIdType i = 0; i < color->GetNumberOfTuples(); ++i)
      {
        change += glm::length(Tuple3(color, i) - Tuple3(previous, i));
      }
      EXPECT_GT(change, 1.0) << "the frame or size made no difference";
    }
    previous = color;
  }
}

TEST(PhongShadingEnvironment, ReflectivityZeroReadsNoEnvironment)
{
  EnvironmentScene s;
  const vtkSmartPointer<vtkFloatArray> reference = s.Run();
  // An image that is not an environment, a cube map missing faces, and a
  // degenerate frame: all ignored while Reflectivity is 0.
  s.filter->SetEnvironmentData(
    MakeEnvironmentImage<vtkFloatArray>(4, 2, 3, 5, [](vtkIdType, int) { return kNaN; }));
  s.filter->SetEnvironmentTexture(CubeMapEnvironment(3, 2, [](int, int) { return 1.0; }));
  s.filter->SetEnvironmentUp(0, 0, 0);
  auto events = Watch(s.filter);
  const vtkSmartPointer<vtkFloatArray> color = s.Run();
  EXPECT_EQ(events->Errors + events->Warnings, 0) << events->Messages;
  ASSERT_NE(color, nullptr);
  ASSERT_EQ(color->GetNumberOfValues(), reference->GetNumberOfValues());
  for (vtkIdType k = 0; k < color->GetNumberOfValues(); ++k)
  {
    ASSERT_EQ(color->GetValue(k), reference->GetValue(k)) << "value " << k;
  }
  EXPECT_TRUE(s.KeepsInputArrays());
  // The same setting with a non-zero Reflectivity is refused (so the
  // environment was indeed not read above).
  s.filter->SetReflectivity(0.1, 0, 0);
  EXPECT_EQ(s.Run(), nullptr);
  EXPECT_EQ(events->Errors, 1);
}

TEST(PhongShadingEnvironment, BadEnvironmentsGiveErrorsNamingTheProblem)
{
  struct Case
  {
    const char* expect;
    std::function<void(vtkPhongShading*, vtkRenderer*)> edit;
  };
  const std::vector<Case> cases = {
    { "Invalid environment, no PhongColor computed: the environment image (input port 1): the "
      "environment image is 3-D (4 x 2 x 3 points)",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentData(
          MakeEnvironmentImage<vtkFloatArray>(4, 2, 3, 3, [](vtkIdType, int) { return 1.0; }));
      } },
    { "the environment image has no point scalars",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        vtkNew<vtkImageData> image;
        image->SetDimensions(4, 2, 1);
        f->SetEnvironmentData(image);
      } },
    { "scalars have 5 components",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentData(
          MakeEnvironmentImage<vtkFloatArray>(4, 2, 1, 5, [](vtkIdType, int) { return 1.0; }));
      } },
    { "EnvironmentTexture: the environment texture is a cube map with 5 of its 6 input images",
      [](vtkPhongShading* f, vtkRenderer*)
      { f->SetEnvironmentTexture(CubeMapEnvironment(5, 2, [](int, int) { return 1.0; })); } },
    { "faces must be square and of one size: face 4 is 4 x 4, face 0 2 x 2",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentTexture(CubeMapEnvironment(
          6, 2, [](int, int) { return 1.0; }, 4, 4));
      } },
    { "EnvironmentUp (0, 0, 0) must be non-zero and EnvironmentRight (1, 0, 0) not parallel",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentData(ConstantEnvironment(1, 1, 1));
        f->SetEnvironmentUp(0, 0, 0);
      } },
    { "the renderer's EnvironmentUp (0, 2, 0) must be non-zero and EnvironmentRight (0, -1, 0)",
      [](vtkPhongShading* f, vtkRenderer* renderer)
      {
        vtkNew<vtkTexture> texture;
        texture->SetInputData(ConstantEnvironment(1, 1, 1));
        renderer->SetEnvironmentTexture(texture);
        renderer->SetEnvironmentUp(0, 2, 0);
        renderer->SetEnvironmentRight(0, -1, 0);
        f->SetRenderer(renderer);
      } },
    { "Reflectivity must be finite and non-negative, got (0.5, -1, 0)",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentData(ConstantEnvironment(1, 1, 1));
        f->SetReflectivity(0.5, -1, 0);
      } },
    { "Reflectivity must be finite and non-negative, got (nan, 0, 0)",
      [](vtkPhongShading* f, vtkRenderer*)
      {
        f->SetEnvironmentData(ConstantEnvironment(1, 1, 1));
        f->SetReflectivity(kNaN, 0, 0);
      } },
  };
  for (const Case& c : cases)
  {
    EnvironmentScene s;
    vtkNew<vtkRenderer> renderer; // outlives the filter's weak reference
    s.filter->SetReflectivity(0.5, 0.5, 0.5);
    c.edit(s.filter, renderer);
    auto events = Watch(s.filter);
    EXPECT_EQ(s.Run(), nullptr) << c.expect;
    EXPECT_EQ(events->Errors, 1) << c.expect;
    EXPECT_NE(events->LastMessage.find(c.expect), std::string::npos)
      << "expected \"" << c.expect << "\" in \"" << events->LastMessage << "\"";
    EXPECT_TRUE(s.KeepsInputArrays()) << c.expect;
  }
}

TEST(PhongShadingEnvironment, WarningsForReplacedTexelsDownsamplingAndNoEnvironment)
{
  EnvironmentScene s;
  const vtkSmartPointer<vtkFloatArray> reference = s.Run();
  s.filter->SetReflectivity(1, 1, 1);
  auto events = Watch(s.filter);
  // No environment at all: a warning and no term.
  const vtkSmartPointer<vtkFloatArray> none = s.Run();
  EXPECT_EQ(events->Warnings, 1);
  EXPECT_NE(events->LastMessage.find("Reflectivity is non-zero but there is no environment"),
    std::string::npos)
    << events->LastMessage;
  EXPECT_TRUE(AddsKrE0(none, reference, glm::dvec3(1), glm::dvec3(0)));
  // NaN texels in an image too large: both in one warning, the sum of the rest.
  s.filter->SetEnvironmentData(MakeEnvironmentImage<vtkFloatArray>(
    8, 4, 1, 3, [](vtkIdType t, int) { return t < 3 ? kNaN : 0.25; }));
  s.filter->SetMaximumEnvironmentSize(1);
  events = Watch(s.filter);
  const vtkSmartPointer<vtkFloatArray> downsampled = s.Run();
  ASSERT_NE(downsampled, nullptr);
  EXPECT_EQ(events->Errors, 0) << events->Messages;
  EXPECT_EQ(events->Warnings, 1) << events->Messages;
  EXPECT_NE(events->LastMessage.find("the environment image (input port 1): 3 environment texels "
                                     "were NaN or Inf and were replaced by 0; the environment "
                                     "was downsampled from 8 x 4 to 1 x 1 texels (3 2x2 halvings) "
                                     "to fit the size limit of 1"),
    std::string::npos)
    << events->LastMessage;
  // 1 x 1: the mean of 29 texels of 0.25 and 3 of 0.
  EXPECT_TRUE(AddsKrE0(downsampled, reference, glm::dvec3(1), glm::dvec3(0.25f * 29.0f / 32.0f)));
  EXPECT_TRUE(s.KeepsInputArrays());
}

TEST(PhongShadingEnvironment, AChangedEnvironmentTextureReExecutes)
{
  // Nothing but the texture's image changes: the filter's MTime includes it
  // (while Reflectivity is non-zero), so Update() runs again.
  EnvironmentScene s;
  auto image = ConstantEnvironment(0.5f, 0.5f, 0.5f);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  s.filter->SetEnvironmentTexture(texture);
  s.filter->SetReflectivity(1, 1, 1);
  s.filter->Update();
  const double before = Out(s.filter)->GetPointData()->GetArray("PhongColor")->GetComponent(0, 0);
  vtkDataArray* texels = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < texels->GetNumberOfTuples(); ++t)
  {
    texels->SetComponent(t, 0, 1.5);
  }
  texels->Modified();
  s.filter->Update();
  const double after = Out(s.filter)->GetPointData()->GetArray("PhongColor")->GetComponent(0, 0);
  EXPECT_NEAR(after - before, 1.0, 1e-6) << "red gains (1.5 - 0.5) kr";
}
