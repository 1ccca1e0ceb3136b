// SPDX-License-Identifier: BSD-3-Clause
#include "PhongAccuracy.h"

#include "RenderCapture.h"

#include "PhongMapping.h"
#include "li/PhongShading.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPhongMapper.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace li::testing::accuracy
{
namespace
{
constexpr double DepthTolerance = 2e-4;

vtkSmartPointer<vtkLight>
MakeLight(bool positional, double x, double y, double z, double r, double g, double b)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetPositional(positional);
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0, 0, 0);
  light->SetAmbientColor(0, 0, 0);
  light->SetDiffuseColor(r, g, b);
  light->SetSpecularColor(r, g, b);
  light->SetConeAngle(90);
  return light;
}

vtkSmartPointer<vtkLight>
MakeSpot(double x, double y, double z, double cone, double exponent, double r, double g, double b)
{
  auto light = MakeLight(true, x, y, z, r, g, b);
  light->SetConeAngle(cone);
  light->SetExponent(exponent);
  light->SetAttenuationValues(0.5, 0.1, 0.05);
  return light;
}

/// The unit sphere with exact normals n = (p - c)/|p - c|, c = 0.
vtkSmartPointer<vtkPolyData> ExactSphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(1.0);
  source->SetThetaResolution(theta);
  source->SetPhiResolution(phi);
  source->Update();
  vtkSmartPointer<vtkPolyData> sphere = source->GetOutput();
  vtkPoints* points = sphere->GetPoints();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const glm::dvec3 n = glm::normalize(glm::dvec3(p[0], p[1], p[2]));
    normals->SetTuple3(i, n.x, n.y, n.z);
  }
  sphere->GetPointData()->SetNormals(normals);
  return sphere;
}
} // namespace

AccuracyScene AccuracyScene::Distant()
{
  AccuracyScene s;
  s.lights = { MakeLight(false, 1, 1, 1, 1, 1, 1) };
  return s;
}

AccuracyScene AccuracyScene::Point()
{
  AccuracyScene s;
  auto light = MakeLight(true, 1.5, 1.0, 2.0, 1, 0.9, 0.8);
  light->SetAttenuationValues(0.5, 0.2, 0.1);
  s.lights = { light };
  return s;
}

AccuracyScene AccuracyScene::Spot()
{
  AccuracyScene s;
  s.lights = { MakeSpot(0.5, 0.5, 3.0, 18, 3, 1, 1, 1) };
  return s;
}

AccuracyScene AccuracyScene::Headlight()
{
  AccuracyScene s;
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToHeadlight();
  s.lights = { light };
  return s;
}

AccuracyScene AccuracyScene::Ambient()
{
  AccuracyScene s;
  auto light = MakeLight(false, 0, 0, 1, 0, 0, 0);
  light->SetAmbientColor(0.3, 0.5, 0.7);
  s.lights = { light };
  s.ka = 0.55;
  s.globalAmbient[0] = 0.2;
  s.globalAmbient[1] = 0.3;
  s.globalAmbient[2] = 0.1;
  return s;
}

AccuracyScene AccuracyScene::Mixed()
{
  AccuracyScene s;
  s.ka = 0.2;
  s.globalAmbient[0] = s.globalAmbient[1] = s.globalAmbient[2] = 0.1;
  auto point1 = MakeLight(true, 2, -1, 2, 0.5, 0.5, 0.3);
  point1->SetAttenuationValues(0.8, 0.1, 0.02);
  auto point2 = MakeLight(true, -1.5, -1.5, 1.5, 0.2, 0.5, 0.2);
  point2->SetAttenuationValues(1, 0, 0.1);
  auto ambient = MakeLight(false, 0, 0, 1, 0, 0, 0);
  ambient->SetAmbientColor(0.1, 0.05, 0.0);
  auto head = vtkSmartPointer<vtkLight>::New();
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.2);
  s.lights = { MakeLight(false, 1, 1, 1, 0.4, 0.4, 0.4),
    MakeLight(false, -1, 0.2, 0.5, 0.1, 0.2, 0.4),
    point1,
    point2,
    MakeSpot(0, 2.5, 1.5, 20, 1, 0.6, 0.2, 0.2),
    MakeSpot(2, 2, 2, 15, 5, 0.3, 0.3, 0.7),
    ambient,
    head };
  return s;
}

std::string Errors::ToString() const
{
  std::ostringstream os;
  os.precision(3);
  os << "mean (" << this->mean[0] * 255 << ", " << this->mean[1] * 255 << ", "
     << this->mean[2] * 255 << ")/255, max (" << this->max[0] * 255 << ", " << this->max[1] * 255
     << ", " << this->max[2] * 255 << ")/255 over " << this->pixels << " pixels";
  if (this->excluded)
  {
    os << " (" << this->excluded << " on a spot edge excluded)";
  }
  if (this->milliseconds > 0)
  {
    os << ", " << this->milliseconds << " ms/frame";
  }
  return os.str();
}

namespace
{
std::string LastSource;
}

std::string FragmentSource(const AccuracyScene& scene)
{
  Measure(scene);
  return LastSource;
}

Errors Measure(const AccuracyScene& s, int timedFrames)
{
  vtkSmartPointer<vtkPolyData> sphere = ExactSphere(s.theta, s.phi);
  vtkNew<vtkActor> actor;
  vtkNew<vtkPhongMapper> phong;
  vtkNew<vtkPolyDataMapper> stock;
  if (s.stock)
  {
    stock->SetInputData(sphere);
    actor->SetMapper(stock);
  }
  else
  {
    phong->SetInputData(sphere);
    phong->SetShininess(s.shininess);
    phong->SetSpecularModel(s.blinn ? vtkPhongMapper::BLINN_PHONG : vtkPhongMapper::PHONG);
    phong->SetInterpolation(
      s.perVertex ? vtkPhongMapper::PER_VERTEX : vtkPhongMapper::PER_FRAGMENT);
    phong->SetSpecialization(s.specialize);
    actor->SetMapper(phong);
  }
  vtkProperty* property = actor->GetProperty();
  property->SetColor(s.color[0], s.color[1], s.color[2]);
  property->SetSpecularColor(1, 1, 1);
  property->SetAmbient(s.ka);
  property->SetDiffuse(s.kd);
  property->SetSpecular(s.ks);
  property->SetSpecularPower(s.specularPower);
  property->SetInterpolationToPhong();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->AutomaticLightCreationOff();
  renderer->SetAmbient(s.globalAmbient[0], s.globalAmbient[1], s.globalAmbient[2]);
  for (const auto& light : s.lights)
  {
    renderer->AddLight(light);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.3, 0.2, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40);
  renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  vtkSmartPointer<vtkRenderWindow> window = MakeOffscreenWindow(s.size, s.size);
  window->AddRenderer(renderer);
  const OIIO::ImageBuf image = Capture(window);
  LastSource = s.stock ? std::string() : phong->GetLastFragmentShaderSource();

  Errors errors;
  if (timedFrames > 0)
  {
    std::vector<double> times;
    for (int i = 0; i < timedFrames; ++i)
    {
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      window->WaitForCompletion();
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
          .count());
    }
    std::sort(times.begin(), times.end());
    errors.milliseconds = times[times.size() / 2];
  }

  // The CPU twin with the same mapping of lights and material.
  std::vector<li::Light<double>> lights;
  std::string error;
  li::Material<double> material;
  if (!li::vtk::ConvertLights(renderer->GetLights(), camera, lights, error) ||
    !li::vtk::ConvertMaterial(property, s.stock ? -1.0 : s.shininess, material, error))
  {
    errors.pixels = 0;
    return errors;
  }
  li::ShadingOptions<double> options;
  options.globalAmbient = li::vtk::GlobalAmbient(renderer);
  options.specular = s.blinn ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
  options.clamp = true;

  // Pixel rays from the camera's own matrices (world -> clip, inverted).
  const int n = s.size;
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1));
  inverse->Invert();
  const glm::dvec3 eye(
    camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  auto unproject = [&inverse](double x, double y, double z)
  {
    const double in[4] = { x, y, z, 1.0 };
    double out[4];
    inverse->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]) / out[3];
  };
  // hit[row][col] with row 0 at the top, as in the captured image.
  std::vector<char> hit(static_cast<std::size_t>(n) * n, 0);
  std::vector<glm::dvec3> where(hit.size());
  for (int row = 0; row < n; ++row)
  {
    for (int col = 0; col < n; ++col)
    {
      const double x = 2.0 * (col + 0.5) / n - 1.0;
      const double y = 2.0 * ((n - 1 - row) + 0.5) / n - 1.0;
      const glm::dvec3 a = unproject(x, y, -1.0);
      const glm::dvec3 d = glm::normalize(unproject(x, y, 1.0) - a);
      // |a + t d|^2 = 1
      const double b = glm::dot(a, d);
      const double c = glm::dot(a, a) - 1.0;
      const double disc = b * b - c;
      if (disc < 0)
      {
        continue;
      }
      const double t = -b - std::sqrt(disc);
      hit[row * n + col] = 1;
      where[row * n + col] = a + t * d;
    }
  }
  double sum[3] = { 0, 0, 0 };
  for (int row = 2; row < n - 2; ++row)
  {
    for (int col = 2; col < n - 2; ++col)
    {
      bool inside = true;
      for (int dr = -2; dr <= 2 && inside; ++dr)
      {
        for (int dc = -2; dc <= 2 && inside; ++dc)
        {
          inside = hit[(row + dr) * n + col + dc] != 0;
        }
      }
      if (!inside)
      {
        continue;
      }
      const glm::dvec3 p = where[row * n + col];
      // The rasterized fragment lies on the same pixel ray, off the exact
      // sphere by the tessellation's sagitta (~2e-5 at 512x256, more at
      // grazing angles): a pixel whose ray segment p -+ DepthTolerance crosses
      // a spot's cone edge may fall on either side of the discontinuity.
      bool onEdge = false;
      const glm::dvec3 d = glm::normalize(p - eye);
      for (const li::Light<double>& light : lights)
      {
        if (light.type == li::LightType::Spot)
        {
          auto inside = [&light](const glm::dvec3& q)
          {
            const glm::dvec3 l = glm::normalize(light.position - q);
            return -glm::dot(l, glm::normalize(light.spotAxis)) >= light.cosCutoff;
          };
          onEdge = onEdge || inside(p - DepthTolerance * d) != inside(p + DepthTolerance * d);
        }
      }
      if (onEdge)
      {
        ++errors.excluded;
        continue;
      }
      li::SurfacePoint<double> point;
      point.position = p;
      point.normal = p;
      point.toEye = eye - p;
      const li::ShadeResult<double> expected = li::PhongShading(
        point, material, li::Span<const li::Light<double>>(lights.data(), lights.size()), options);
      float actual[3];
      image.getpixel(col, row, actual, 3);
      for (int ch = 0; ch < 3; ++ch)
      {
        const double e = std::abs(static_cast<double>(actual[ch]) - expected.color[ch]);
        sum[ch] += e;
        errors.max[ch] = std::max(errors.max[ch], e);
      }
      ++errors.pixels;
    }
  }
  for (int ch = 0; ch < 3; ++ch)
  {
    errors.mean[ch] = errors.pixels ? sum[ch] / static_cast<double>(errors.pixels) : 0.0;
  }
  return errors;
}

} // namespace li::testing::accuracy
