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
#include "vtkPhongSettings.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToneMappingPass.h"
#include "vtkOpenGLRenderer.h"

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

} // namespace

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
  if (this->worstRow >= 0)
  {
    os << "; worst at row " << this->worstRow << ", column " << this->worstCol << ": ("
       << this->worstActual.x * 255 << ", " << this->worstActual.y * 255 << ", "
       << this->worstActual.z * 255 << ")/255, expected (" << this->worstExpected.x * 255 << ", "
       << this->worstExpected.y * 255 << ", " << this->worstExpected.z * 255 << ")/255";
  }
  if (this->milliseconds > 0)
  {
    os << ", " << this->milliseconds << " ms/frame";
  }
  return os.str();
}

void Errors::Add(const float actual[3], const glm::dvec3& expected, int row, int col)
{
  for (int ch = 0; ch < 3; ++ch)
  {
    const double e = std::abs(static_cast<double>(actual[ch]) - expected[ch]);
    this->sum[ch] += e;
    if (e > this->max[ch] && e > std::max({ this->max[0], this->max[1], this->max[2] }))
    {
      this->worstRow = row;
      this->worstCol = col;
      this->worstActual = glm::dvec3(actual[0], actual[1], actual[2]);
      this->worstExpected = expected;
    }
    this->max[ch] = std::max(this->max[ch], e);
  }
  ++this->pixels;
}

void Errors::Finish()
{
  for (int ch = 0; ch < 3; ++ch)
  {
    this->mean[ch] = this->pixels ? this->sum[ch] / static_cast<double>(this->pixels) : 0.0;
  }
}

bool Errors::WithinTarget() const
{
  for (int ch = 0; ch < 3; ++ch)
  {
    if (!(this->mean[ch] <= 0.5 / 255.0) || !(this->max[ch] <= 2.0 / 255.0))
    {
      return false;
    }
  }
  return true;
}

bool SphereHits::Interior(int row, int col, int margin) const
{
  if (row < margin || col < margin || row >= this->size - margin || col >= this->size - margin)
  {
    return false;
  }
  for (int dr = -margin; dr <= margin; ++dr)
  {
    for (int dc = -margin; dc <= margin; ++dc)
    {
      if (!this->hit[this->Index(row + dr, col + dc)])
      {
        return false;
      }
    }
  }
  return true;
}

SphereHits CastSphere(vtkCamera* camera, int n)
{
  SphereHits hits;
  hits.size = n;
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1));
  inverse->Invert();
  hits.eye =
    glm::dvec3(camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  auto unproject = [&inverse](double x, double y, double z)
  {
    const double in[4] = { x, y, z, 1.0 };
    double out[4];
    inverse->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]) / out[3];
  };
  const std::size_t count = static_cast<std::size_t>(n) * n;
  hits.hit.assign(count, 0);
  hits.where.assign(count, glm::dvec3(0.0));
  hits.from.assign(count, glm::dvec3(0.0));
  hits.direction.assign(count, glm::dvec3(0.0));
  for (int row = 0; row < n; ++row)
  {
    for (int col = 0; col < n; ++col)
    {
      const double x = 2.0 * (col + 0.5) / n - 1.0;
      const double y = 2.0 * ((n - 1 - row) + 0.5) / n - 1.0;
      const glm::dvec3 a = unproject(x, y, -1.0);
      const glm::dvec3 d = glm::normalize(unproject(x, y, 1.0) - a);
      const std::size_t k = hits.Index(row, col);
      hits.from[k] = a;
      hits.direction[k] = d;
      // |a + t d|^2 = 1
      const double b = glm::dot(a, d);
      const double c = glm::dot(a, a) - 1.0;
      const double disc = b * b - c;
      if (disc < 0)
      {
        continue;
      }
      const double t = -b - std::sqrt(disc);
      hits.hit[k] = 1;
      hits.where[k] = a + t * d;
    }
  }
  return hits;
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

glm::dvec3 ToneMap(const glm::dvec3& c, int type, double exposure)
{
  glm::dvec3 out;
  for (int ch = 0; ch < 3; ++ch)
  {
    const double linear = std::pow(std::max(c[ch], 0.0), 2.2);
    double toned = linear;
    switch (type)
    {
      case 0:
        toned = std::min(linear, 1.0);
        break;
      case 1:
        toned = linear / (linear + 1.0);
        break;
      default:
        toned = 1.0 - std::exp(-linear * exposure);
        break;
    }
    out[ch] = std::pow(toned, 1.0 / 2.2);
  }
  return out;
}

Errors Measure(const AccuracyScene& s, int timedFrames, std::string* signature)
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
    phong->GetSettings()->SetShininess(s.shininess);
    phong->GetSettings()->SetSpecularModel(
      s.blinn ? vtkPhongSettings::BLINN_PHONG : vtkPhongSettings::PHONG);
    phong->GetSettings()->SetInterpolation(
      s.perVertex ? vtkPhongSettings::PER_VERTEX : vtkPhongSettings::PER_FRAGMENT);
    phong->GetSettings()->SetSpecialization(s.specialize);
    phong->GetSettings()->SetClamp(s.clamp);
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
  if (s.parallel)
  {
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1.3);
  }
  renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  vtkNew<vtkToneMappingPass> toneMapping;
  vtkNew<vtkRenderStepsPass> steps;
  if (s.toneMapping >= 0)
  {
    toneMapping->SetToneMappingType(s.toneMapping);
    toneMapping->SetExposure(static_cast<float>(s.exposure));
    toneMapping->SetDelegatePass(steps);
    vtkOpenGLRenderer::SafeDownCast(renderer)->SetPass(toneMapping);
  }
  vtkSmartPointer<vtkRenderWindow> window = MakeOffscreenWindow(s.size, s.size);
  window->AddRenderer(renderer);
  const OIIO::ImageBuf image = Capture(window);
  LastSource = s.stock ? std::string() : phong->GetLastFragmentShaderSource();
  const std::string shaderSignature = s.stock ? std::string() : phong->GetShaderSignature();
  if (signature)
  {
    *signature = shaderSignature;
  }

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
  // Where the shader clamps (its signature says so; VTK's stock mapper never
  // does, but an 8-bit frame clamps what it draws).
  options.clamp = s.stock ? s.toneMapping < 0
                          : (" " + shaderSignature + " ").find(" clamp ") != std::string::npos;
  if (s.twinClamp >= 0)
  {
    options.clamp = s.twinClamp == 1;
  }

  const int n = s.size;
  const SphereHits hits = CastSphere(camera, n);
  const glm::dvec3& eye = hits.eye;
  for (int row = 2; row < n - 2; ++row)
  {
    for (int col = 2; col < n - 2; ++col)
    {
      if (!hits.Interior(row, col))
      {
        continue;
      }
      const glm::dvec3 p = hits.where[hits.Index(row, col)];
      // The rasterized fragment lies on the same pixel ray, off the exact
      // sphere by the tessellation's sagitta (~2e-5 at 512x256, more at
      // grazing angles): a pixel whose ray segment p -+ DepthTolerance crosses
      // a spot's cone edge may fall on either side of the discontinuity.
      bool onEdge = false;
      const glm::dvec3 d = hits.direction[hits.Index(row, col)];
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
      // Parallel projection: every fragment looks along the view direction.
      point.toEye = s.parallel ? -hits.direction[hits.Index(row, col)] : eye - p;
      const li::ShadeResult<double> expected = li::PhongShading(
        point, material, li::Span<const li::Light<double>>(lights.data(), lights.size()), options);
      float actual[3];
      image.getpixel(col, row, actual, 3);
      errors.Add(actual,
        s.toneMapping >= 0 ? ToneMap(expected.color, s.toneMapping, s.exposure) : expected.color,
        row,
        col);
    }
  }
  errors.Finish();
  return errors;
}

} // namespace li::testing::accuracy
