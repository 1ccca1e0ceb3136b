// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongShading: analytic Phong colours, every vtkLight and vtkProperty field
// changing the result as the mapping documents, invalid parameters, invalid
// normals, 8-bit output, composite input and SMP determinism.
#include "FilterEvents.h"

#include "vtkPhongShading.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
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
#include "vtkUnsignedCharArray.h"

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
