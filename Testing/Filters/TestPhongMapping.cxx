// SPDX-License-Identifier: BSD-3-Clause
// li::vtk::ConvertLight / ConvertLights / ConvertMaterial / GlobalAmbient:
// the mapping from vtkLight, vtkProperty and vtkRenderer to the model, field
// by field, and its validation.
#include "PhongMapping.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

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

li::Light<double> Convert(vtkLight* light, vtkCamera* camera = nullptr)
{
  li::Light<double> out;
  bool present = false;
  std::string error;
  EXPECT_TRUE(li::vtk::ConvertLight(light, camera, out, present, error)) << error;
  EXPECT_TRUE(present);
  return out;
}

/// The error of a light that must fail conversion inside a collection at index 1.
std::string ErrorOf(vtkLight* bad, vtkCamera* camera = nullptr)
{
  vtkNew<vtkLightCollection> lights;
  vtkNew<vtkLight> good;
  lights->AddItem(good);
  lights->AddItem(bad);
  std::vector<li::Light<double>> out(3);
  std::string error;
  EXPECT_FALSE(li::vtk::ConvertLights(lights, camera, out, error));
  EXPECT_TRUE(out.empty()) << "no lights on error";
  return error;
}

vtkSmartPointer<vtkLight> PointLight()
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetPosition(1, 2, 3);
  return light;
}

vtkSmartPointer<vtkLight> SpotLight()
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->PositionalOn();
  light->SetConeAngle(30);
  light->SetPosition(0, 0, 2);
  light->SetFocalPoint(0, 0, 0);
  return light;
}
} // namespace

TEST(PhongMapping, DefaultLightIsAWhiteDistantLightFromPlusZ)
{
  vtkNew<vtkLight> light;
  const li::Light<double> l = Convert(light);
  EXPECT_EQ(l.type, li::LightType::Distant);
  EXPECT_TRUE(Near(l.ambient, glm::dvec3(0), 0));
  EXPECT_TRUE(Near(l.diffuse, glm::dvec3(1), 0));
  EXPECT_TRUE(Near(l.specular, glm::dvec3(1), 0));
  EXPECT_TRUE(Near(glm::normalize(l.toLight), glm::dvec3(0, 0, 1), 1e-15));
  EXPECT_TRUE(li::ValidateLight(l).Ok());
}

TEST(PhongMapping, ColorsAreTimesIntensity)
{
  vtkNew<vtkLight> light;
  light->SetAmbientColor(0.1, 0.2, 0.3);
  light->SetDiffuseColor(0.4, 0.5, 0.6);
  light->SetSpecularColor(0.7, 0.8, 0.9);
  light->SetIntensity(2.0);
  const li::Light<double> l = Convert(light);
  EXPECT_TRUE(Near(l.ambient, glm::dvec3(0.2, 0.4, 0.6), 1e-15));
  EXPECT_TRUE(Near(l.diffuse, glm::dvec3(0.8, 1.0, 1.2), 1e-15));
  EXPECT_TRUE(Near(l.specular, glm::dvec3(1.4, 1.6, 1.8), 1e-15));
}

TEST(PhongMapping, DistantDirectionIsPositionMinusFocalPoint)
{
  vtkNew<vtkLight> light;
  light->SetPosition(1, 2, 3);
  light->SetFocalPoint(1, 1, 1);
  const li::Light<double> l = Convert(light);
  EXPECT_EQ(l.type, li::LightType::Distant);
  EXPECT_TRUE(Near(l.toLight, glm::dvec3(0, 1, 2), 1e-15));
}

TEST(PhongMapping, PositionalWithWideConeIsAPointLight)
{
  for (double cone : { 90.0, 120.0, 180.0 })
  {
    vtkSmartPointer<vtkLight> light = PointLight();
    light->SetConeAngle(cone);
    light->SetAttenuationValues(1, 0.5, 0.25);
    const li::Light<double> l = Convert(light);
    EXPECT_EQ(l.type, li::LightType::Point) << "cone " << cone;
    EXPECT_TRUE(Near(l.position, glm::dvec3(1, 2, 3), 0));
    EXPECT_TRUE(Near(l.attenuation, glm::dvec3(1, 0.5, 0.25), 0));
  }
}

TEST(PhongMapping, PositionalWithConeBelow90IsASpot)
{
  vtkSmartPointer<vtkLight> light = SpotLight();
  light->SetPosition(1, 1, 3);
  light->SetFocalPoint(1, 1, 0);
  light->SetConeAngle(60);
  light->SetExponent(7);
  const li::Light<double> l = Convert(light);
  EXPECT_EQ(l.type, li::LightType::Spot);
  EXPECT_NEAR(l.cosCutoff, 0.5, 1e-15);
  EXPECT_EQ(l.spotExponent, 7);
  EXPECT_TRUE(Near(l.spotAxis, glm::dvec3(0, 0, -3), 0)) << "axis = FocalPoint - Position";
  EXPECT_TRUE(Near(l.position, glm::dvec3(1, 1, 3), 0));
}

TEST(PhongMapping, BlackDiffuseAndSpecularMakeAnAmbientLight)
{
  vtkNew<vtkLight> light;
  light->SetDiffuseColor(0, 0, 0);
  light->SetSpecularColor(0, 0, 0);
  light->SetAmbientColor(0.3, 0.3, 0.3);
  EXPECT_EQ(Convert(light).type, li::LightType::Ambient);
  light->SetSpecularColor(0, 0.1, 0);
  EXPECT_EQ(Convert(light).type, li::LightType::Distant) << "specular alone keeps it directional";
  vtkNew<vtkLight> dark;
  dark->SetIntensity(0);
  EXPECT_EQ(Convert(dark).type, li::LightType::Ambient) << "intensity 0 blackens both";
}

TEST(PhongMapping, SwitchOffIsAbsentAndKeepsIndices)
{
  vtkNew<vtkLight> off;
  off->SwitchOff();
  off->SetConeAngle(kNaN); // an absent light is not validated
  li::Light<double> l;
  bool present = true;
  std::string error;
  EXPECT_TRUE(li::vtk::ConvertLight(off, nullptr, l, present, error)) << error;
  EXPECT_FALSE(present);

  vtkNew<vtkLightCollection> lights;
  vtkNew<vtkLight> a;
  vtkNew<vtkLight> c;
  c->SetPosition(1, 0, 0);
  lights->AddItem(a);
  lights->AddItem(off);
  lights->AddItem(c);
  std::vector<li::Light<double>> out;
  std::vector<int> indices;
  ASSERT_TRUE(li::vtk::ConvertLights(lights, nullptr, out, indices, error)) << error;
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(indices, (std::vector<int>{ 0, 2 }));
  EXPECT_TRUE(Near(out[1].toLight, glm::dvec3(1, 0, 0), 0));
  ASSERT_TRUE(li::vtk::ConvertLights(nullptr, nullptr, out, error));
  EXPECT_TRUE(out.empty());
}

TEST(PhongMapping, HeadlightFollowsTheCamera)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(3, 4, 5);
  camera->SetFocalPoint(1, 1, 1);
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  light->SetPosition(100, 100, 100); // ignored: VTK moves headlights to the camera
  li::Light<double> l = Convert(light, camera);
  EXPECT_EQ(l.type, li::LightType::Distant);
  EXPECT_TRUE(Near(l.toLight, glm::dvec3(2, 3, 4), 1e-15));
  light->PositionalOn();
  light->SetConeAngle(90);
  l = Convert(light, camera);
  EXPECT_EQ(l.type, li::LightType::Point);
  EXPECT_TRUE(Near(l.position, glm::dvec3(3, 4, 5), 1e-15));

  const std::string error = ErrorOf(light);
  EXPECT_NE(error.find("light 1 (point, headlight)"), std::string::npos) << error;
  EXPECT_NE(error.find("camera"), std::string::npos) << error;
}

TEST(PhongMapping, CameraLightUsesTheCameraLightTransform)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetPosition(1, 0, 1); // camera frame: one camera distance to the right of the camera
  li::Light<double> l = Convert(light, camera);
  EXPECT_TRUE(Near(l.position, glm::dvec3(10, 0, 10), 1e-12));

  // Same as VTK's own resolution (the renderer sets the transform matrix).
  camera->SetPosition(2, -3, 7);
  camera->SetFocalPoint(1, 1, 1);
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  l = Convert(light, camera);
  vtkNew<vtkLight> reference;
  reference->SetPosition(light->GetPosition());
  reference->SetTransformMatrix(camera->GetCameraLightTransformMatrix());
  double p[3];
  reference->GetTransformedPosition(p);
  EXPECT_TRUE(Near(l.position, glm::dvec3(p[0], p[1], p[2]), 1e-12));

  light->PositionalOff(); // default FocalPoint (0,0,0) = camera focal point: a headlight direction
  light->SetPosition(0, 0, 1);
  l = Convert(light, camera);
  EXPECT_TRUE(Near(glm::normalize(l.toLight), glm::normalize(glm::dvec3(1, -4, 6)), 1e-12));
}

TEST(PhongMapping, SceneLightHonoursItsTransformMatrix)
{
  vtkNew<vtkMatrix4x4> m;
  m->SetElement(0, 3, 5); // translate x by 5
  vtkSmartPointer<vtkLight> light = PointLight();
  light->SetTransformMatrix(m);
  EXPECT_TRUE(Near(Convert(light).position, glm::dvec3(6, 2, 3), 0));
}

TEST(PhongMapping, InvalidParametersNameTheLightAndField)
{
  struct Case
  {
    const char* expect;
    void (*edit)(vtkLight*);
  };
  const Case cases[] = {
    { "light 1 (spot): ConeAngle must be in (0, 90) degrees, got -5",
      [](vtkLight* l) { l->SetConeAngle(-5); } },
    { "light 1 (spot): ConeAngle must be in (0, 90) degrees, got 0",
      [](vtkLight* l) { l->SetConeAngle(0); } },
    { "ConeAngle must be finite", [](vtkLight* l) { l->SetConeAngle(kNaN); } },
    { "light 1 (spot): AttenuationValues", [](vtkLight* l) { l->SetAttenuationValues(0, 0, 0); } },
    { "AttenuationValues", [](vtkLight* l) { l->SetAttenuationValues(1, -1, 0); } },
    { "AttenuationValues must be finite",
      [](vtkLight* l) { l->SetAttenuationValues(1, kNaN, 0); } },
    { "Exponent must be finite", [](vtkLight* l) { l->SetExponent(kNaN); } },
    { "Position must be finite", [](vtkLight* l) { l->SetPosition(kInf, 0, 0); } },
    { "FocalPoint must be finite", [](vtkLight* l) { l->SetFocalPoint(0, kNaN, 0); } },
    { "Intensity must be finite and >= 0", [](vtkLight* l) { l->SetIntensity(-1); } },
    { "Intensity must be finite and >= 0", [](vtkLight* l) { l->SetIntensity(kNaN); } },
    { "DiffuseColor must be non-negative", [](vtkLight* l) { l->SetDiffuseColor(1, -0.5, 1); } },
    { "AmbientColor must be finite", [](vtkLight* l) { l->SetAmbientColor(kNaN, 0, 0); } },
    { "SpecularColor must be non-negative", [](vtkLight* l) { l->SetSpecularColor(-1, 0, 0); } },
    { "spot axis", [](vtkLight* l) { l->SetFocalPoint(l->GetPosition()); } },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkLight> light = SpotLight();
    c.edit(light);
    const std::string error = ErrorOf(light);
    EXPECT_NE(error.find(c.expect), std::string::npos)
      << "expected \"" << c.expect << "\" in \"" << error << "\"";
  }
  // ConeAngle >= 90 is no cone, in VTK as here: an infinite one gives a point light.
  vtkSmartPointer<vtkLight> wide = SpotLight();
  wide->SetConeAngle(kInf);
  EXPECT_EQ(Convert(wide).type, li::LightType::Point);
  vtkNew<vtkLight> distant;
  distant->SetFocalPoint(distant->GetPosition());
  const std::string error = ErrorOf(distant);
  EXPECT_NE(error.find("light 1 (distant): Position - FocalPoint"), std::string::npos) << error;
  vtkSmartPointer<vtkLight> point = PointLight();
  point->SetAttenuationValues(0, 0, 0);
  EXPECT_NE(ErrorOf(point).find("light 1 (point): AttenuationValues"), std::string::npos)
    << ErrorOf(point);
}

TEST(PhongMapping, UnusedFieldsOfADistantLightAreNotRangeChecked)
{
  vtkNew<vtkLight> light; // distant: cone angle and attenuation do not apply
  light->SetConeAngle(-5);
  light->SetAttenuationValues(0, 0, 0);
  EXPECT_EQ(Convert(light).type, li::LightType::Distant);
}

TEST(PhongMapping, MaterialIsScalarTimesColor)
{
  vtkNew<vtkProperty> property;
  property->SetAmbient(0.5);
  property->SetAmbientColor(0.2, 0.4, 0.6);
  property->SetDiffuse(0.25);
  property->SetDiffuseColor(1, 0.5, 0);
  property->SetSpecular(0.75);
  property->SetSpecularColor(0.4, 0.8, 1);
  property->SetSpecularPower(42);
  li::Material<double> m;
  std::string error;
  ASSERT_TRUE(li::vtk::ConvertMaterial(property, -1, m, error)) << error;
  EXPECT_TRUE(Near(m.ka, glm::dvec3(0.1, 0.2, 0.3), 1e-15));
  EXPECT_TRUE(Near(m.kd, glm::dvec3(0.25, 0.125, 0), 1e-15));
  EXPECT_TRUE(Near(m.ks, glm::dvec3(0.3, 0.6, 0.75), 1e-15));
  EXPECT_EQ(m.shininess, 42);
  ASSERT_TRUE(li::vtk::ConvertMaterial(property, 1e4, m, error)) << error;
  EXPECT_EQ(m.shininess, 1e4) << "the override is not clamped to 128";
  ASSERT_TRUE(li::vtk::ConvertMaterial(property, 0, m, error)) << error;
  EXPECT_EQ(m.shininess, 0);
  property->SetSpecularPower(1000);
  ASSERT_TRUE(li::vtk::ConvertMaterial(property, -1, m, error)) << error;
  EXPECT_EQ(m.shininess, 128) << "vtkProperty itself clamps SpecularPower";
}

TEST(PhongMapping, InvalidMaterialNamesTheField)
{
  vtkNew<vtkProperty> property;
  li::Material<double> m;
  std::string error;
  EXPECT_FALSE(li::vtk::ConvertMaterial(property, kNaN, m, error));
  EXPECT_NE(error.find("shininess override"), std::string::npos) << error;
  EXPECT_FALSE(li::vtk::ConvertMaterial(property, kInf, m, error));
  EXPECT_NE(error.find("shininess override"), std::string::npos) << error;
  property->SetDiffuseColor(kNaN, 0, 0);
  EXPECT_FALSE(li::vtk::ConvertMaterial(property, -1, m, error));
  EXPECT_NE(error.find("DiffuseColor"), std::string::npos) << error;
  property->SetDiffuseColor(1, 1, 1);
  property->SetSpecularColor(-1, 0, 0);
  EXPECT_FALSE(li::vtk::ConvertMaterial(property, -1, m, error));
  EXPECT_NE(error.find("SpecularColor"), std::string::npos) << error;
  EXPECT_FALSE(li::vtk::ConvertMaterial(nullptr, -1, m, error));
  EXPECT_NE(error.find("null"), std::string::npos) << error;
}

TEST(PhongMapping, GlobalAmbientIsTheRenderersAmbient)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetAmbient(0.1, 0.2, 0.3);
  EXPECT_TRUE(Near(li::vtk::GlobalAmbient(renderer), glm::dvec3(0.1, 0.2, 0.3), 0));
  EXPECT_TRUE(Near(li::vtk::GlobalAmbient(nullptr), glm::dvec3(0), 0));
}
