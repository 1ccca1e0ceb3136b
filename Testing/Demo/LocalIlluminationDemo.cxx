// SPDX-License-Identifier: BSD-3-Clause
// LocalIlluminationDemo [output.png]
//
// Three spheres over a floor, lit by the lecture's model: global ambient, an
// ambient-only light, a point light with attenuation, a spot light and a
// distant light. Left: the CPU Phong core, ray-casting the exact geometry per
// pixel. Right: VTK's stock OpenGL lighting of the same scene, which has no
// global ambient, no ambient-only light and one colour per light.
#include "RenderCapture.h"

#include "li/PhongShading.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <OpenImageIO/imagebufalgo.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <vector>

namespace
{
using glm::dvec3;

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kViewAngle = 30.0; // vertical, degrees
const dvec3 kEye(0, -9, 4);
const dvec3 kFocus(0, 0, 0.6);
const dvec3 kUp(0, 0, 1);

struct Ball
{
  dvec3 center;
  double radius;
  li::Material<double> material;
};

li::Material<double> MakeMaterial(dvec3 color, double ka, double kd, double ks, double shininess)
{
  li::Material<double> m;
  m.ka = ka * color;
  m.kd = kd * color;
  m.ks = dvec3(ks);
  m.shininess = shininess;
  return m;
}

const std::vector<Ball>& Balls()
{
  static const std::vector<Ball> balls{
    { dvec3(-2.2, 0, 1), 1.0, MakeMaterial(dvec3(0.9, 0.3, 0.2), 0.3, 0.8, 0.5, 10) },
    { dvec3(0, 0.5, 1), 1.0, MakeMaterial(dvec3(0.3, 0.8, 0.3), 0.3, 0.8, 0.8, 60) },
    { dvec3(2.2, 0, 1), 1.0, MakeMaterial(dvec3(0.3, 0.4, 0.95), 0.3, 0.8, 1.0, 400) },
  };
  return balls;
}

const li::Material<double> kFloor = MakeMaterial(dvec3(0.85), 0.3, 0.8, 0.1, 5);

std::vector<li::Light<double>> Lights()
{
  std::vector<li::Light<double>> lights(4);
  lights[0].type = li::LightType::Ambient;
  lights[0].ambient = dvec3(0.05, 0.05, 0.12); // a bluish sky fill
  lights[0].diffuse = lights[0].specular = dvec3(0);
  lights[1].type = li::LightType::Point;
  lights[1].position = dvec3(-3, -3, 4);
  lights[1].diffuse = dvec3(1.0, 0.85, 0.6);
  lights[1].specular = dvec3(1.0);
  lights[1].attenuation = dvec3(0.2, 0.08, 0.02);
  lights[2].type = li::LightType::Spot;
  lights[2].position = dvec3(3, -2, 6);
  lights[2].spotAxis = dvec3(2.2, 0, 1) - lights[2].position;
  lights[2].diffuse = dvec3(0.6, 0.7, 1.0);
  lights[2].specular = dvec3(1.0);
  lights[2].cosCutoff = std::cos(20.0 * M_PI / 180.0);
  lights[2].spotExponent = 8;
  lights[3].type = li::LightType::Distant;
  lights[3].toLight = dvec3(1, -1, 2);
  lights[3].diffuse = dvec3(0.35);
  lights[3].specular = dvec3(0.5);
  return lights;
}

/// Nearest hit of a ray with the balls or the floor z = 0 (|x|, |y| < 6).
struct Hit
{
  dvec3 position;
  dvec3 normal;
  const li::Material<double>* material;
};

std::optional<Hit> Trace(const dvec3& origin, const dvec3& dir)
{
  std::optional<Hit> best;
  double bestT = 1e300;
  for (const Ball& b : Balls())
  {
    const dvec3 oc = origin - b.center;
    const double half = glm::dot(oc, dir);
    const double disc = half * half - (glm::dot(oc, oc) - b.radius * b.radius);
    if (disc < 0)
    {
      continue;
    }
    const double t = -half - std::sqrt(disc);
    if (t > 0 && t < bestT)
    {
      bestT = t;
      const dvec3 p = origin + t * dir;
      best = Hit{ p, (p - b.center) / b.radius, &b.material };
    }
  }
  if (dir.z < 0)
  {
    const double t = -origin.z / dir.z;
    const dvec3 p = origin + t * dir;
    if (t < bestT && std::abs(p.x) < 6 && std::abs(p.y) < 6)
    {
      best = Hit{ p, dvec3(0, 0, 1), &kFloor };
    }
  }
  return best;
}

OIIO::ImageBuf RayCastWithCore(const dvec3& background)
{
  const std::vector<li::Light<double>> lights = Lights();
  li::ShadingOptions<double> options;
  options.globalAmbient = dvec3(0.08);
  const dvec3 w = glm::normalize(kFocus - kEye);
  const dvec3 u = glm::normalize(glm::cross(w, kUp));
  const dvec3 v = glm::cross(u, w);
  const double h = std::tan(kViewAngle * M_PI / 360.0);
  OIIO::ImageBuf image(OIIO::ImageSpec(kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < kHeight; ++y)
  {
    for (int x = 0; x < kWidth; ++x)
    {
      const double sx = ((x + 0.5) / kWidth * 2 - 1) * h * kWidth / kHeight;
      const double sy = (1 - (y + 0.5) / kHeight * 2) * h;
      const dvec3 dir = glm::normalize(w + sx * u + sy * v);
      dvec3 c = background;
      if (const std::optional<Hit> hit = Trace(kEye, dir))
      {
        c = li::PhongShading({ hit->position, hit->normal, kEye - hit->position },
          *hit->material,
          li::Span<const li::Light<double>>(lights),
          options)
              .color;
      }
      const float rgb[3] = { float(c.x), float(c.y), float(c.z) };
      image.setpixel(x, y, rgb);
    }
  }
  return image;
}

/// The same scene through VTK's own lighting: the closest it can express.
OIIO::ImageBuf RenderWithVtk(const dvec3& background)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(background.x, background.y, background.z);
  auto addActor = [&](vtkAlgorithmOutput* port, const li::Material<double>& m)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(port);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetInterpolationToPhong();
    p->SetAmbient(1);
    p->SetAmbientColor(m.ka.x, m.ka.y, m.ka.z);
    p->SetDiffuse(1);
    p->SetDiffuseColor(m.kd.x, m.kd.y, m.kd.z);
    p->SetSpecular(m.ks.x);
    p->SetSpecularPower(std::min(m.shininess, 128.0)); // VTK clamps to 128
    renderer->AddActor(actor);
  };
  std::vector<vtkSmartPointer<vtkSphereSource>> spheres;
  for (const Ball& b : Balls())
  {
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetCenter(b.center.x, b.center.y, b.center.z);
    s->SetRadius(b.radius);
    s->SetThetaResolution(128);
    s->SetPhiResolution(64);
    spheres.push_back(s);
    addActor(s->GetOutputPort(), b.material);
  }
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-6, -6, 0);
  floor->SetPoint1(6, -6, 0);
  floor->SetPoint2(-6, 6, 0);
  floor->SetResolution(64, 64);
  addActor(floor->GetOutputPort(), kFloor);

  renderer->AutomaticLightCreationOff();
  for (const li::Light<double>& l : Lights())
  {
    if (l.type == li::LightType::Ambient)
    {
      continue; // VTK has no ambient-only light
    }
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetColor(l.diffuse.x, l.diffuse.y, l.diffuse.z);
    if (l.type == li::LightType::Distant)
    {
      light->SetPosition(l.toLight.x, l.toLight.y, l.toLight.z);
      light->SetFocalPoint(0, 0, 0);
    }
    else
    {
      light->PositionalOn();
      light->SetPosition(l.position.x, l.position.y, l.position.z);
      light->SetAttenuationValues(l.attenuation.x, l.attenuation.y, l.attenuation.z);
      const dvec3 f = l.type == li::LightType::Spot ? l.position + l.spotAxis : dvec3(0);
      light->SetFocalPoint(f.x, f.y, f.z);
      light->SetConeAngle(
        l.type == li::LightType::Spot ? std::acos(l.cosCutoff) * 180.0 / M_PI : 180.0);
      light->SetExponent(l.spotExponent);
    }
    renderer->AddLight(light);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(kEye.x, kEye.y, kEye.z);
  camera->SetFocalPoint(kFocus.x, kFocus.y, kFocus.z);
  camera->SetViewUp(kUp.x, kUp.y, kUp.z);
  camera->SetViewAngle(kViewAngle);
  renderer->ResetCameraClippingRange();
  vtkSmartPointer<vtkRenderWindow> window = li::testing::MakeOffscreenWindow(kWidth, kHeight);
  window->AddRenderer(renderer);
  return li::testing::Capture(window);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "demo.png";
  const dvec3 background(0.02, 0.02, 0.04);
  const auto t0 = std::chrono::steady_clock::now();
  const OIIO::ImageBuf cpu = RayCastWithCore(background);
  const auto t1 = std::chrono::steady_clock::now();
  const OIIO::ImageBuf vtk = RenderWithVtk(background);
  OIIO::ImageBuf both(OIIO::ImageSpec(2 * kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::paste(both, 0, 0, 0, 0, cpu);
  OIIO::ImageBufAlgo::paste(both, kWidth, 0, 0, 0, vtk);
  if (!both.write(output))
  {
    std::cerr << "cannot write " << output << ": " << both.geterror() << "\n";
    return 1;
  }
  std::cout << "CPU Phong core (left, " << kWidth << "x" << kHeight << " ray-cast in "
            << std::chrono::duration<double>(t1 - t0).count()
            << " s) beside VTK's stock lighting (right)\n"
            << "wrote " << output << "\n";
  return 0;
}
