// SPDX-License-Identifier: BSD-3-Clause
// The Phong mappers' mirror-reflection term I = Phong + kr E(r_v) offscreen:
// analytic cases (a constant environment, a white-above/black-below horizon
// on a mirror sphere, each orientation), the GPU against its CPU twin
// (li::PhongShading with options.environment, the texture prepared by the
// same li::vtk::EnvironmentFromTexture) on a ray-cast sphere in
// Data/Environments/city.exr per fragment and per vertex and on a cube map,
// the reflection against VTK's skybox, the specialization rules, bad
// environments, and wrong renders (a 5% tint, a flipped orientation) that
// must fail the comparison. EXRs are read with OpenImageIO, rows flipped so
// that row 0 is the bottom (v = 0), as in a vtkImageData.
#include "EnvironmentImages.h"
#include "EnvironmentInput.h"
#include "ImageCompare.h"
#include "PhongAccuracy.h"
#include "PhongMapping.h"
#include "RenderCapture.h"

#include "li/Environment.h"
#include "li/PhongShading.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellLocator.h"
#include "vtkCommand.h"
#include "vtkCompositePhongMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPhongMapper.h"
#include "vtkPhongSettings.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSkybox.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <OpenImageIO/imagebuf.h>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using li::testing::accuracy::CastSphere;
using li::testing::accuracy::Errors;
using li::testing::accuracy::ExactSphere;
using li::testing::accuracy::SphereHits;

namespace
{
constexpr int Size = 256;
constexpr double Pi = 3.14159265358979323846;

// --- environments ----------------------------------------------------------

/// A float RGB image of w x h texels, texel (i, j) = f(i, j), row 0 at the bottom.
vtkSmartPointer<vtkImageData> MakeImage(int w, int h, const std::function<glm::dvec3(int, int)>& f)
{
  glm::dvec3 texel(0.0); // of the tuple last asked for: f once per texel
  vtkIdType last = -1;
  return li::testing::MakeEnvironmentImage<vtkFloatArray>(w,
    h,
    1,
    3,
    [&](vtkIdType t, int c)
    {
      if (t != last)
      {
        texel = f(int(t % w), int(t / w));
        last = t;
      }
      return texel[c];
    });
}

/// Data/Environments/<name> read with OpenImageIO as float RGB, row 0 at the bottom.
vtkSmartPointer<vtkImageData> ReadEnvironment(const std::string& name)
{
  OIIO::ImageBuf file(std::string(LI_ENVIRONMENT_DIR) + "/" + name);
  if (!file.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    ADD_FAILURE() << name << ": " << file.geterror();
    return nullptr;
  }
  const int w = file.spec().width;
  const int h = file.spec().height;
  std::vector<float> pixels(std::size_t(w) * h * 3);
  file.get_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, pixels.data());
  return MakeImage(w,
    h,
    [&](int i, int j)
    {
      const std::size_t k = (std::size_t(h - 1 - j) * w + i) * 3; // file rows start at the top
      return glm::dvec3(pixels[k], pixels[k + 1], pixels[k + 2]);
    });
}

/// The direction in environment coordinates of (u, v) (EquirectangularCoordinates inverted).
glm::dvec3 EquirectangularDirection(double u, double v)
{
  const double phi = (u - 0.5) * 2.0 * Pi;
  const double theta = (v - 0.5) * Pi;
  return { std::cos(theta) * std::sin(phi), std::sin(theta), std::cos(theta) * std::cos(phi) };
}

/// A smooth equirectangular environment whose colour tells the direction:
/// 0.5 + 0.5 e at each texel centre.
vtkSmartPointer<vtkImageData> DirectionImage(int w, int h)
{
  return MakeImage(w,
    h,
    [w, h](int i, int j)
    { return 0.5 + 0.5 * EquirectangularDirection((i + 0.5) / w, (j + 0.5) / h); });
}

/// The direction in environment coordinates of (s, t) on cube face f
/// (CubeMapCoordinates inverted).
glm::dvec3 CubeDirection(int face, double s, double t)
{
  const double sc = 2.0 * s - 1.0;
  const double tc = 2.0 * t - 1.0;
  switch (face)
  {
    case 0:
      return { 1.0, -tc, -sc };
    case 1:
      return { -1.0, -tc, sc };
    case 2:
      return { sc, 1.0, tc };
    case 3:
      return { sc, -1.0, -tc };
    case 4:
      return { sc, -tc, 1.0 };
    default:
      return { -sc, -tc, -1.0 };
  }
}

vtkSmartPointer<vtkTexture> MakeTexture(vtkImageData* image)
{
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  return texture;
}

/// A cube-map texture of the first `count` of `faces` (6 for a valid one).
vtkSmartPointer<vtkTexture> MakeCubeTexture(
  const std::array<vtkSmartPointer<vtkImageData>, 6>& faces,
  int count = 6)
{
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->CubeMapOn();
  for (int f = 0; f < count; ++f)
  {
    texture->SetInputDataObject(f, faces[std::size_t(f)]);
  }
  return texture;
}

// --- scenes ----------------------------------------------------------------

/// A light VTK counts (so that the shader has normals) but that adds nothing.
vtkSmartPointer<vtkLight> BlackLight()
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetPosition(0, 0, 1);
  light->SetFocalPoint(0, 0, 0);
  light->SetAmbientColor(0, 0, 0);
  light->SetDiffuseColor(0, 0, 0);
  light->SetSpecularColor(0, 0, 0);
  return light;
}

vtkSmartPointer<vtkLight> WhiteLight(double x, double y, double z)
{
  auto light = BlackLight();
  light->SetPosition(x, y, z);
  light->SetDiffuseColor(1, 1, 1);
  light->SetSpecularColor(1, 1, 1);
  return light;
}

struct EnvScene
{
  vtkSmartPointer<vtkTexture> texture;
  bool onMapper = false; ///< the mapper's EnvironmentTexture instead of the renderer's
  glm::dvec3 kr{ 1.0 };
  glm::dvec3 color{ 1.0, 0.7, 0.4 };
  double ka = 0.0, kd = 0.0, ks = 0.0, specularPower = 30;
  std::vector<vtkSmartPointer<vtkLight>> lights{ BlackLight() };
  glm::dvec3 up{ 0, 1, 0 }, right{ 1, 0, 0 };
  bool perVertex = false;
  bool blinn = false;
  bool specialize = true;
  bool composite = false;
  int theta = 1024, phi = 512;
  int maximumSize = 0;
  glm::dvec3 camera{ 0.3, 0.2, 4.0 };
};

/// A mirror sphere (or what EnvScene says) in a window; keeps the pipeline alive.
struct EnvRig
{
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPhongMapper> phong;
  vtkSmartPointer<vtkCompositePhongMapper> composite;
  vtkSmartPointer<vtkPolyData> sphere;

  explicit EnvRig(const EnvScene& s)
  {
    this->sphere = ExactSphere(s.theta, s.phi);
    if (s.composite)
    {
      vtkNew<vtkMultiBlockDataSet> blocks;
      blocks->SetNumberOfBlocks(1);
      blocks->SetBlock(0, this->sphere);
      this->composite = vtkSmartPointer<vtkCompositePhongMapper>::New();
      this->composite->SetInputDataObject(blocks);
      this->Configure(this->composite.Get(), s);
    }
    else
    {
      this->phong = vtkSmartPointer<vtkPhongMapper>::New();
      this->phong->SetInputData(this->sphere);
      this->Configure(this->phong.Get(), s);
    }
    vtkProperty* p = this->actor->GetProperty();
    p->SetColor(s.color.x, s.color.y, s.color.z);
    p->SetSpecularColor(1, 1, 1);
    p->SetAmbient(s.ka);
    p->SetDiffuse(s.kd);
    p->SetSpecular(s.ks);
    p->SetSpecularPower(s.specularPower);
    p->SetInterpolationToPhong();

    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(0, 0, 0);
    this->renderer->AutomaticLightCreationOff();
    this->renderer->SetAmbient(0, 0, 0);
    for (const auto& light : s.lights)
    {
      this->renderer->AddLight(light);
    }
    if (!s.onMapper)
    {
      this->renderer->SetEnvironmentTexture(s.texture);
    }
    this->renderer->SetEnvironmentUp(s.up.x, s.up.y, s.up.z);
    this->renderer->SetEnvironmentRight(s.right.x, s.right.y, s.right.z);
    vtkCamera* camera = this->renderer->GetActiveCamera();
    camera->SetPosition(s.camera.x, s.camera.y, s.camera.z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
    this->renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
    this->window = li::testing::MakeOffscreenWindow(Size, Size);
    this->window->AddRenderer(this->renderer);
  }

  /// The scene's settings on either mapper class.
  template<typename Mapper>
  void Configure(Mapper* mapper, const EnvScene& s)
  {
    mapper->GetSettings()->SetReflectivity(s.kr.x, s.kr.y, s.kr.z);
    mapper->GetSettings()->SetInterpolation(
      s.perVertex ? vtkPhongSettings::PER_VERTEX : vtkPhongSettings::PER_FRAGMENT);
    mapper->GetSettings()->SetMaximumEnvironmentSize(s.maximumSize);
    mapper->GetSettings()->SetSpecularModel(
      s.blinn ? vtkPhongSettings::BLINN_PHONG : vtkPhongSettings::PHONG);
    mapper->GetSettings()->SetSpecialization(s.specialize);
    if (s.onMapper)
    {
      mapper->GetSettings()->SetEnvironmentTexture(s.texture);
    }
    this->actor->SetMapper(mapper);
  }

  OIIO::ImageBuf Render() { return li::testing::Capture(this->window); }
  int Rebuilds() const
  {
    return this->phong ? this->phong->GetShaderRebuildCount()
                       : this->composite->GetShaderRebuildCount();
  }
  std::string Source() const
  {
    return this->phong ? this->phong->GetLastFragmentShaderSource()
                       : this->composite->GetLastFragmentShaderSource();
  }
  std::string VertexSource() const
  {
    return this->phong ? this->phong->GetLastVertexShaderSource()
                       : this->composite->GetLastVertexShaderSource();
  }
  std::string Signature() const
  {
    return this->phong ? this->phong->GetShaderSignature() : this->composite->GetShaderSignature();
  }
  vtkObject* Mapper() const
  {
    return this->phong ? static_cast<vtkObject*>(this->phong)
                       : static_cast<vtkObject*>(this->composite);
  }
  /// The limit the mapper used, for the CPU twin: the width (and height) it uploaded.
  int UploadedLimit() const
  {
    int size[2] = { 0, 0 };
    if (this->phong)
    {
      this->phong->GetEnvironmentTextureSize(size);
    }
    else
    {
      this->composite->GetEnvironmentTextureSize(size);
    }
    return size[1] > size[0] * 2 ? size[0] : std::max(size[0], size[1]); // a cube map: W x 6W
  }
};

/// The CPU twin of a rig: its lights, material (kr from the scene), frame,
/// and the environment prepared by the mapper's adapter with `limit`.
struct Twin
{
  std::vector<li::Light<double>> lights;
  li::Material<double> material;
  li::ShadingOptions<double> options;
  li::EnvironmentImage image;
  glm::dvec3 eye{ 0.0 };

  Twin(EnvRig& rig, const EnvScene& s, int limit)
  {
    std::string error;
    vtkCamera* camera = rig.renderer->GetActiveCamera();
    EXPECT_TRUE(li::vtk::ConvertLights(rig.renderer->GetLights(), camera, this->lights, error))
      << error;
    EXPECT_TRUE(li::vtk::ConvertMaterial(rig.actor->GetProperty(), -1.0, this->material, error))
      << error;
    this->material.kr = s.kr;
    this->options.globalAmbient = li::vtk::GlobalAmbient(rig.renderer);
    this->options.clamp = true;
    this->options.specular = s.blinn ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
    if (s.texture)
    {
      std::string warning;
      EXPECT_TRUE(li::vtk::EnvironmentFromTexture(s.texture, limit, this->image, error, warning))
        << error;
      this->options.environment = &this->image;
    }
    this->options.environmentFrame.up = s.up;
    this->options.environmentFrame.right = s.right;
    this->eye =
      glm::dvec3(camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  }

  glm::dvec3 Shade(const glm::dvec3& p, const glm::dvec3& n, bool clamp = true)
  {
    li::SurfacePoint<double> point;
    point.position = p;
    point.normal = n;
    point.toEye = this->eye - p;
    this->options.clamp = clamp;
    return li::PhongShading(point,
      this->material,
      li::Span<const li::Light<double>>(this->lights.data(), this->lights.size()),
      this->options)
      .color;
  }
};

/// `image` against `expected(p)` on the interior pixels of the unit sphere.
Errors CompareOnSphere(EnvRig& rig,
  const OIIO::ImageBuf& image,
  const std::function<glm::dvec3(const glm::dvec3&)>& expected)
{
  const SphereHits hits = CastSphere(rig.renderer->GetActiveCamera(), Size);
  Errors errors;
  for (int row = 0; row < Size; ++row)
  {
    for (int col = 0; col < Size; ++col)
    {
      if (!hits.Interior(row, col))
      {
        continue;
      }
      float actual[3];
      image.getpixel(col, row, actual, 3);
      errors.Add(actual, expected(hits.where[hits.Index(row, col)]), row, col);
    }
  }
  errors.Finish();
  return errors;
}

/// The GPU against the twin per fragment (exact normals at the ray-cast points).
Errors MeasureFragment(EnvRig& rig, const EnvScene& s, const OIIO::ImageBuf& image)
{
  Twin twin(rig, s, rig.UploadedLimit());
  return CompareOnSphere(rig, image, [&](const glm::dvec3& p) { return twin.Shade(p, p); });
}

/// The GPU's Gouraud shading against the twin's: the unclamped twin at the
/// mesh's vertices, interpolated on the triangle each pixel ray hits, clamped.
Errors MeasureVertex(EnvRig& rig, const EnvScene& s, const OIIO::ImageBuf& image)
{
  Twin twin(rig, s, rig.UploadedLimit());
  vtkPolyData* mesh = rig.sphere;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  std::vector<glm::dvec3> vertex(std::size_t(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3];
    mesh->GetPoint(i, p);
    normals->GetTuple(i, n);
    vertex[std::size_t(i)] =
      twin.Shade(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(n[0], n[1], n[2]), false);
  }
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  const SphereHits hits = CastSphere(rig.renderer->GetActiveCamera(), Size);
  Errors errors;
  vtkNew<vtkIdList> ids;
  for (int row = 0; row < Size; ++row)
  {
    for (int col = 0; col < Size; ++col)
    {
      if (!hits.Interior(row, col))
      {
        continue;
      }
      const std::size_t k = hits.Index(row, col);
      const glm::dvec3 a = hits.from[k];
      const glm::dvec3 b = a + 20.0 * hits.direction[k];
      double t = 0, x[3], pcoords[3];
      int subId = 0;
      vtkIdType cell = -1;
      const double p1[3] = { a.x, a.y, a.z }, p2[3] = { b.x, b.y, b.z };
      if (!locator->IntersectWithLine(p1, p2, 0.0, t, x, pcoords, subId, cell))
      {
        continue;
      }
      mesh->GetCellPoints(cell, ids);
      double q[3][3];
      for (int c = 0; c < 3; ++c)
      {
        mesh->GetPoint(ids->GetId(c), q[c]);
      }
      // Barycentric weights of x in the triangle (q0, q1, q2).
      const glm::dvec3 q0(q[0][0], q[0][1], q[0][2]),
        e1 = glm::dvec3(q[1][0], q[1][1], q[1][2]) - q0,
        e2 = glm::dvec3(q[2][0], q[2][1], q[2][2]) - q0, w = glm::dvec3(x[0], x[1], x[2]) - q0;
      const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
      const double w1 = glm::dot(w, e1), w2 = glm::dot(w, e2);
      const double det = d11 * d22 - d12 * d12;
      const double b1 = (d22 * w1 - d12 * w2) / det;
      const double b2 = (d11 * w2 - d12 * w1) / det;
      const glm::dvec3 color = (1.0 - b1 - b2) * vertex[std::size_t(ids->GetId(0))] +
        b1 * vertex[std::size_t(ids->GetId(1))] + b2 * vertex[std::size_t(ids->GetId(2))];
      float actual[3];
      image.getpixel(col, row, actual, 3);
      errors.Add(actual, glm::clamp(color, 0.0, 1.0), row, col);
    }
  }
  errors.Finish();
  return errors;
}

void ExpectWithinTarget(const Errors& e, const std::string& name)
{
  std::cout << name << ": " << e.ToString() << "\n";
  ASSERT_GT(e.pixels, 10000u) << name << ": too few interior pixels";
  EXPECT_TRUE(e.WithinTarget()) << name << ": " << e.ToString()
                                << " (target: mean <= 0.5/255, max <= 2/255)";
}

/// Appends the text of every error and warning `object` reports.
void CollectMessages(vtkObject* object,
  std::vector<std::string>& errors,
  std::vector<std::string>& warnings)
{
  for (auto [event, target] :
    { std::pair<unsigned long, std::vector<std::string>*>{ vtkCommand::ErrorEvent, &errors },
      { vtkCommand::WarningEvent, &warnings } })
  {
    vtkNew<vtkCallbackCommand> observer;
    observer->SetClientData(target);
    observer->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call) {
        static_cast<std::vector<std::string>*>(client)->push_back(static_cast<const char*>(call));
      });
    object->AddObserver(event, observer);
  }
}

std::string Join(const std::vector<std::string>& messages)
{
  std::string all;
  for (const std::string& m : messages)
  {
    all += "[" + m + "] ";
  }
  return all;
}

/// The largest difference of a channel between two renders.
double MaxDifference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b)
{
  double difference = 0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      float p[3], q[3];
      a.getpixel(x, y, p, 3);
      b.getpixel(x, y, q, 3);
      for (int c = 0; c < 3; ++c)
      {
        difference = std::max(difference, double(std::abs(p[c] - q[c])));
      }
    }
  }
  return difference;
}

bool Has(const std::string& source, const std::string& what)
{
  return source.find(what) != std::string::npos;
}

/// The city, the test's real environment.
vtkSmartPointer<vtkTexture> City()
{
  static vtkSmartPointer<vtkImageData> image = ReadEnvironment("city.exr");
  return MakeTexture(image);
}

/// The mirror sphere in the city. Tessellated finely: the flat triangles'
/// normal error (~1e-5 rad at 1024 x 512, doubled by the reflection) times
/// the HDR's steepest texel differences costs up to 1.5/255 at 1024 x 512.
EnvScene CityScene()
{
  EnvScene s;
  s.texture = City();
  s.theta = 2048;
  s.phi = 1024;
  return s;
}

} // namespace

// --- analytic cases ------------------------------------------------------------

TEST(PhongEnvironment, ConstantEnvironmentAddsKrE0)
{
  // Phong + kr E0 exactly (1/255): the twin's Phong alone plus kr E0 by hand.
  const glm::dvec3 e0(0.3, 0.5, 0.2);
  for (int size : { 1, 16 })
  {
    EnvScene s;
    s.texture = MakeTexture(MakeImage(2 * size, size, [&](int, int) { return e0; }));
    s.kr = glm::dvec3(0.5, 0.4, 0.9);
    s.ka = 0.1;
    s.kd = 0.6;
    s.ks = 0.3;
    s.lights = { WhiteLight(1, 1, 1) };
    EnvRig rig(s);
    const OIIO::ImageBuf image = rig.Render();
    EnvScene phongOnly = s;
    phongOnly.texture = nullptr;
    Twin twin(rig, phongOnly, 0);
    twin.options.environment = nullptr;
    Errors e;
    const SphereHits hits = CastSphere(rig.renderer->GetActiveCamera(), Size);
    for (int row = 0; row < Size; ++row)
    {
      for (int col = 0; col < Size; ++col)
      {
        if (hits.Interior(row, col))
        {
          const glm::dvec3 p = hits.where[hits.Index(row, col)];
          float actual[3];
          image.getpixel(col, row, actual, 3);
          e.Add(actual, glm::clamp(twin.Shade(p, p, false) + s.kr * e0, 0.0, 1.0));
        }
      }
    }
    e.Finish();
    std::cout << "constant " << 2 * size << "x" << size << ": " << e.ToString() << "\n";
    ASSERT_GT(e.pixels, 10000u);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_LE(e.max[c], 1.0 / 255.0) << "channel " << c << ": " << e.ToString();
    }
    EXPECT_TRUE(Has(rig.Signature(), "environment=equirectangular")) << rig.Signature();
  }
}

TEST(PhongEnvironment, TheTermNeedsNoLight)
{
  // With no light switched on VTK gives a shader no normal; the mirror term
  // asks for one, so a mirror sphere in an environment shows it without any
  // light, exactly as with a black light (which VTK counts): kr E0 on a
  // constant environment, and the same pixels as with the black light on the
  // city, per fragment and per vertex, for both mapper classes.
  const glm::dvec3 e0(0.3, 0.5, 0.2);
  for (const bool perVertex : { false, true })
  {
    for (const bool composite : { false, true })
    {
      SCOPED_TRACE(
        std::string(perVertex ? "per vertex" : "per fragment") + (composite ? ", composite" : ""));
      EnvScene s;
      s.texture = MakeTexture(MakeImage(32, 16, [&](int, int) { return e0; }));
      s.kr = glm::dvec3(0.5, 0.4, 0.9);
      s.lights = {};
      s.perVertex = perVertex;
      s.composite = composite;
      EnvRig rig(s);
      const OIIO::ImageBuf image = rig.Render();
      EXPECT_TRUE(Has(rig.Signature(), "environment=equirectangular")) << rig.Signature();
      EXPECT_FALSE(Has(rig.Signature(), "no-normals")) << rig.Signature();
      Errors e;
      const SphereHits hits = CastSphere(rig.renderer->GetActiveCamera(), Size);
      for (int row = 0; row < Size; ++row)
      {
        for (int col = 0; col < Size; ++col)
        {
          if (hits.Interior(row, col))
          {
            float actual[3];
            image.getpixel(col, row, actual, 3);
            e.Add(actual, glm::clamp(s.kr * e0, 0.0, 1.0));
          }
        }
      }
      e.Finish();
      std::cout << "no light, constant environment: " << e.ToString() << "\n";
      ASSERT_GT(e.pixels, 10000u);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_LE(e.max[c], 1.0 / 255.0) << "channel " << c << ": " << e.ToString();
      }

      EnvScene city = CityScene();
      city.theta = 256;
      city.phi = 128;
      city.perVertex = perVertex;
      city.composite = composite;
      EnvRig withBlackLight(city);
      const OIIO::ImageBuf expected = withBlackLight.Render();
      city.lights = {};
      EnvRig withoutLight(city);
      const li::testing::ImageComparison d =
        li::testing::CompareImages(withoutLight.Render(), expected);
      EXPECT_EQ(d.maxError, 0.0) << "the city without a light differs from the city with a "
                                    "black light: "
                                 << d.message;
    }
  }
}

TEST(PhongEnvironment, MirrorSphereHorizonWhereTheModelPutsIt)
{
  // White above the horizon, black below, H rows: E = clamp(v H - H/2 + 0.5,
  // 0, 1) (bilinear between the two middle rows), v = elevation/pi + 0.5 of
  // r_v: predicted from the ray-cast sphere alone, without the core.
  const int h = 32;
  EnvScene s;
  s.texture = MakeTexture(
    MakeImage(2 * h, h, [&](int, int j) { return glm::dvec3(j >= h / 2 ? 1.0 : 0.0); }));
  EnvRig rig(s);
  const OIIO::ImageBuf image = rig.Render();
  const glm::dvec3 eye(s.camera);
  std::size_t white = 0, black = 0;
  const Errors e = CompareOnSphere(rig,
    image,
    [&](const glm::dvec3& p)
    {
      const glm::dvec3 v = glm::normalize(eye - p);
      const glm::dvec3 r = 2.0 * glm::dot(v, p) * p - v;
      const double v01 = std::asin(std::clamp(r.y, -1.0, 1.0)) / Pi + 0.5;
      const double value = std::clamp(v01 * h - h / 2.0 + 0.5, 0.0, 1.0);
      white += value == 1.0;
      black += value == 0.0;
      return glm::dvec3(value);
    });
  std::cout << "horizon: " << e.ToString() << ", " << white << " white and " << black
            << " black pixels predicted\n";
  EXPECT_GT(white, 5000u);
  EXPECT_GT(black, 5000u);
  ExpectWithinTarget(e, "mirror sphere, horizon");
}

TEST(PhongEnvironment, EachOrientationIsHonoured)
{
  // The direction-coloured environment under three frames: the GPU matches
  // the twin (and the colour 0.5 + 0.5 e of the direction, to bilinear
  // precision) in each, and the renders differ.
  struct Frame
  {
    glm::dvec3 up, right;
    const char* name;
  };
  const Frame frames[] = { { { 0, 1, 0 }, { 1, 0, 0 }, "up +Y right +X" },
    { { 1, 0, 0 }, { 0, 0, 1 }, "up +X right +Z" },
    { { 0, 0.6, 0.8 }, { 0, 0.8, -0.6 }, "up (0, .6, .8) right (0, .8, -.6)" } };
  std::vector<OIIO::ImageBuf> renders;
  for (const Frame& frame : frames)
  {
    EnvScene s;
    s.texture = MakeTexture(DirectionImage(128, 64));
    s.up = frame.up;
    s.right = frame.right;
    EnvRig rig(s);
    renders.push_back(rig.Render());
    ExpectWithinTarget(MeasureFragment(rig, s, renders.back()), frame.name);
    // The analytic colour of the reflected direction.
    li::EnvironmentFrame<double> f;
    f.up = s.up;
    f.right = s.right;
    const glm::dvec3 eye(s.camera);
    const Errors analytic = CompareOnSphere(rig,
      renders.back(),
      [&](const glm::dvec3& p)
      {
        const glm::dvec3 v = glm::normalize(eye - p);
        return 0.5 + 0.5 * li::EnvironmentDirection(f, 2.0 * glm::dot(v, p) * p - v);
      });
    std::cout << frame.name << ", against 0.5 + 0.5 e: " << analytic.ToString() << "\n";
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_LE(analytic.mean[c], 2.0 / 255.0) << frame.name << ": " << analytic.ToString();
    }
  }
  for (std::size_t a = 0; a < renders.size(); ++a)
  {
    for (std::size_t b = a + 1; b < renders.size(); ++b)
    {
      // Different frames move the colours: the images are not the same.
      const bool differ = MaxDifference(renders[a], renders[b]) > 0.1;
      EXPECT_TRUE(differ) << frames[a].name << " and " << frames[b].name << " render alike";
    }
  }
}

// --- the GPU against its CPU twin ----------------------------------------------

TEST(PhongEnvironment, CityPerFragmentMatchesTheTwinAcrossSeamAndPole)
{
  EnvScene s = CityScene();
  EnvRig rig(s);
  const OIIO::ImageBuf image = rig.Render();
  // The longitude seam (u = 0 or 1) and the pole (v = 1) are reflected by
  // interior pixels: count them with the model's directions.
  const SphereHits hits = CastSphere(rig.renderer->GetActiveCamera(), Size);
  li::EnvironmentFrame<double> frame;
  std::size_t seam = 0, pole = 0;
  bool poleQuadrant[4] = { false, false, false, false };
  const double w = 1024, h = 512;
  for (int row = 0; row < Size; ++row)
  {
    for (int col = 0; col < Size; ++col)
    {
      if (!hits.Interior(row, col))
      {
        continue;
      }
      const glm::dvec3 p = hits.where[hits.Index(row, col)];
      const glm::dvec3 v = glm::normalize(hits.eye - p);
      const glm::dvec2 uv = li::EquirectangularCoordinates(
        li::EnvironmentDirection(frame, 2.0 * glm::dot(v, p) * p - v));
      seam += std::min(uv.x, 1.0 - uv.x) < 1.0 / w;
      if (uv.y > 1.0 - 8.0 / h) // the last rows, where u turns around the pole
      {
        ++pole;
        poleQuadrant[std::min(3, int(uv.x * 4))] = true;
      }
    }
  }
  std::cout << seam << " interior pixels reflect the seam (within a texel), " << pole
            << " the pole (the last 8 rows)\n";
  EXPECT_GT(seam, 0u);
  EXPECT_GT(pole, 0u);
  EXPECT_TRUE(poleQuadrant[0] && poleQuadrant[1] && poleQuadrant[2] && poleQuadrant[3])
    << "the pole is surrounded by reflected directions of every longitude";
  const Errors e = MeasureFragment(rig, s, image);
  if (e.worstRow >= 0)
  {
    const glm::dvec3 p = hits.where[hits.Index(e.worstRow, e.worstCol)];
    const glm::dvec3 v = glm::normalize(hits.eye - p);
    const glm::dvec2 uv =
      li::EquirectangularCoordinates(li::EnvironmentDirection(frame, 2.0 * glm::dot(v, p) * p - v));
    std::cout << "worst pixel reflects (u, v) = (" << uv.x << ", " << uv.y << "), texel ("
              << uv.x * w - 0.5 << ", " << uv.y * h - 0.5 << ")\n";
  }
  ExpectWithinTarget(e, "city, per fragment");
  EXPECT_TRUE(Has(rig.Signature(), "per-fragment")) << rig.Signature();
}

TEST(PhongEnvironment, CityPerVertexMatchesTheTwinsGouraud)
{
  EnvScene s = CityScene();
  s.perVertex = true;
  s.theta = 128;
  s.phi = 64;
  s.kd = 0.3;
  s.ks = 0.2;
  s.kr = glm::dvec3(0.6, 0.7, 0.8);
  s.lights = { WhiteLight(1, 1, 1) };
  EnvRig rig(s);
  const OIIO::ImageBuf image = rig.Render();
  EXPECT_TRUE(Has(rig.Signature(), "per-vertex")) << rig.Signature();
  EXPECT_TRUE(Has(rig.VertexSource(), "SampleEnvironment")) << rig.VertexSource();
  ExpectWithinTarget(MeasureVertex(rig, s, image), "city, per vertex");
  // Gouraud is not per-fragment shading: the per-fragment twin is far off.
  const Errors perFragment = MeasureFragment(rig, s, image);
  std::cout << "per-vertex render against the per-fragment twin: " << perFragment.ToString()
            << "\n";
  EXPECT_FALSE(perFragment.WithinTarget());
}

TEST(PhongEnvironment, CubeMapMatchesTheTwin)
{
  // Six 128 x 128 faces of the city, each texel the city along its direction.
  li::EnvironmentImage city;
  std::string error, warning;
  ASSERT_TRUE(li::vtk::EnvironmentFromTexture(City(), 0, city, error, warning)) << error;
  const int n = 128;
  std::array<vtkSmartPointer<vtkImageData>, 6> faces;
  for (int f = 0; f < 6; ++f)
  {
    for (const glm::dvec2 st : { glm::dvec2(0.2, 0.7), glm::dvec2(0.9, 0.1) })
    {
      const li::CubeMapCoordinate<double> c = li::CubeMapCoordinates(CubeDirection(f, st.x, st.y));
      ASSERT_EQ(c.face, f);
      ASSERT_NEAR(c.st.x, st.x, 1e-12);
      ASSERT_NEAR(c.st.y, st.y, 1e-12);
    }
    faces[std::size_t(f)] = MakeImage(n,
      n,
      [&](int i, int j)
      {
        const glm::dvec3 e = glm::normalize(CubeDirection(f, (i + 0.5) / n, (j + 0.5) / n));
        return li::BilinearLookup(city, 0, li::EquirectangularCoordinates(e), true);
      });
  }
  EnvScene s;
  s.texture = MakeCubeTexture(faces);
  s.theta = 2048; // as CityScene: the city's gradients
  s.phi = 1024;
  EnvRig rig(s);
  const OIIO::ImageBuf image = rig.Render();
  EXPECT_TRUE(Has(rig.Signature(), "environment=cube-map")) << rig.Signature();
  EXPECT_TRUE(Has(rig.Source(), "CubeMapCoordinates"));
  EXPECT_FALSE(Has(rig.Source(), "EquirectangularCoordinates"));
  int size[2];
  rig.phong->GetEnvironmentTextureSize(size);
  EXPECT_EQ(size[0], n);
  EXPECT_EQ(size[1], 6 * n);
  ExpectWithinTarget(MeasureFragment(rig, s, image), "cube map, per fragment");
  EnvScene vertex = s;
  vertex.perVertex = true;
  vertex.theta = 128;
  vertex.phi = 64;
  EnvRig vertexRig(vertex);
  ExpectWithinTarget(MeasureVertex(vertexRig, vertex, vertexRig.Render()), "cube map, per vertex");
}

TEST(PhongEnvironment, CompositeMapperAndTheMappersOwnTexture)
{
  // The composite mapper; the mapper's texture when the renderer has none.
  EnvScene s = CityScene();
  s.composite = true;
  s.onMapper = true;
  EnvRig rig(s);
  const OIIO::ImageBuf image = rig.Render();
  ExpectWithinTarget(MeasureFragment(rig, s, image), "composite, the mapper's texture");
  // The renderer's texture wins over the mapper's.
  rig.renderer->SetEnvironmentTexture(MakeTexture(DirectionImage(64, 32)));
  const OIIO::ImageBuf other = rig.Render();
  EnvScene direction = s;
  direction.texture = rig.renderer->GetEnvironmentTexture();
  ExpectWithinTarget(MeasureFragment(rig, direction, other), "composite, the renderer's texture");
}

// --- the reflection and the skybox ---------------------------------------------

TEST(PhongEnvironment, MirrorPlaneShowsWhatTheSkyboxShowsBehindTheCamera)
{
  // A mirror plane z = 0 facing the camera at (0, 0, 4) reflects the pixel
  // ray (x, y, -f) into (x, y, f); the skybox seen from there looking at +z
  // (right = -x) shows (x, y, f) at the mirrored column. The skybox has
  // GammaCorrect off, so both are linear (ParaView's skybox draws
  // E^(1/2.2); the comparison is of the directions, i.e. of the texels).
  for (const auto& [up, right] :
    { std::pair<glm::dvec3, glm::dvec3>{ { 0, 1, 0 }, { 1, 0, 0 } }, { { 0, 1, 0 }, { 0, 0, 1 } } })
  {
    vtkSmartPointer<vtkTexture> texture = MakeTexture(DirectionImage(128, 64));
    texture->MipmapOff();
    texture->SetColorModeToDirectScalars(); // float RGB as it is, not through a lookup table
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-3, -3, 0);
    plane->SetPoint1(3, -3, 0);
    plane->SetPoint2(-3, 3, 0);
    vtkNew<vtkPhongMapper> mirror;
    mirror->SetInputConnection(plane->GetOutputPort());
    mirror->GetSettings()->SetReflectivity(1, 1, 1);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mirror);
    actor->GetProperty()->SetAmbient(0);
    actor->GetProperty()->SetDiffuse(0);
    actor->GetProperty()->SetSpecular(0);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->AutomaticLightCreationOff();
    renderer->AddLight(BlackLight());
    renderer->SetEnvironmentTexture(texture);
    renderer->SetEnvironmentUp(up.x, up.y, up.z);
    renderer->SetEnvironmentRight(right.x, right.y, right.z);
    renderer->GetActiveCamera()->SetPosition(0, 0, 4);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
    renderer->GetActiveCamera()->SetViewAngle(40);
    renderer->ResetCameraClippingRange(-3, 3, -3, 3, -1, 1);
    vtkSmartPointer<vtkRenderWindow> window = li::testing::MakeOffscreenWindow(Size, Size);
    window->AddRenderer(renderer);
    const OIIO::ImageBuf reflection = li::testing::Capture(window);

    // ParaView 5.11's skybox: Sphere projection, FloorRight = right x up,
    // FloorPlane (0, 1, 0, 0) (ParaView keeps it for every Environment North;
    // here up, which is +y in both frames).
    vtkNew<vtkSkybox> skybox;
    skybox->SetTexture(texture);
    skybox->SetProjectionToSphere();
    skybox->SetFloorPlane(float(up.x), float(up.y), float(up.z), 0.0f);
    const glm::dvec3 floorRight = glm::cross(right, up);
    skybox->SetFloorRight(float(floorRight.x), float(floorRight.y), float(floorRight.z));
    skybox->GammaCorrectOff();
    vtkNew<vtkRenderer> behind;
    behind->AddActor(skybox);
    behind->GetActiveCamera()->SetPosition(0, 0, 4);
    behind->GetActiveCamera()->SetFocalPoint(0, 0, 8);
    behind->GetActiveCamera()->SetViewUp(0, 1, 0);
    behind->GetActiveCamera()->SetViewAngle(40);
    vtkSmartPointer<vtkRenderWindow> skyWindow = li::testing::MakeOffscreenWindow(Size, Size);
    skyWindow->AddRenderer(behind);
    const OIIO::ImageBuf sky = li::testing::Capture(skyWindow);

    Errors e;
    for (int row = 2; row < Size - 2; ++row)
    {
      for (int col = 2; col < Size - 2; ++col)
      {
        float mirrored[3], seen[3];
        reflection.getpixel(col, row, mirrored, 3);
        sky.getpixel(Size - 1 - col, row, seen, 3);
        e.Add(mirrored, glm::dvec3(seen[0], seen[1], seen[2]), row, col);
      }
    }
    e.Finish();
    std::cout << "mirror plane against the skybox, right (" << right.x << ", " << right.y << ", "
              << right.z << "): " << e.ToString() << "\n";
    EXPECT_TRUE(e.WithinTarget()) << e.ToString();
    // And the comparison sees a wrong direction: the unmirrored skybox differs.
    Errors unmirrored;
    for (int row = 2; row < Size - 2; ++row)
    {
      for (int col = 2; col < Size - 2; ++col)
      {
        float mirrored[3], seen[3];
        reflection.getpixel(col, row, mirrored, 3);
        sky.getpixel(col, row, seen, 3);
        unmirrored.Add(mirrored, glm::dvec3(seen[0], seen[1], seen[2]));
      }
    }
    unmirrored.Finish();
    EXPECT_FALSE(unmirrored.WithinTarget()) << unmirrored.ToString();
  }
}

// --- specialization ------------------------------------------------------------

TEST(PhongEnvironmentSpecialization, NoEnvironmentCodeWithoutTheTerm)
{
  EnvScene zero = CityScene();
  zero.kr = glm::dvec3(0.0);
  EnvScene none;
  none.texture = nullptr;
  for (const EnvScene& s : { zero, none })
  {
    EnvRig rig(s);
    rig.Render();
    const std::string fs = rig.Source();
    for (const char* what : { "li_environment",
           "SampleEnvironment",
           "EnvironmentDirection",
           "BilinearLookup",
           "sampler2D li_",
           "li_kr" })
    {
      EXPECT_FALSE(Has(fs, what)) << what << " in\n" << fs;
    }
    EXPECT_FALSE(Has(rig.Signature(), "environment")) << rig.Signature();
    int size[2] = { -1, -1 };
    rig.phong->GetEnvironmentTextureSize(size);
    EXPECT_EQ(size[0], 0) << "nothing is prepared or uploaded";
  }
  EnvRig on(CityScene());
  on.Render();
  EXPECT_TRUE(Has(on.Source(), "uniform sampler2D li_environment"));
  EXPECT_TRUE(Has(on.Source(), "SampleEnvironment(Reflect(li_v, li_n))"));
}

TEST(PhongEnvironmentSpecialization, ValueChangesRebuildNothing)
{
  EnvScene s;
  vtkSmartPointer<vtkImageData> image = DirectionImage(128, 64);
  s.texture = MakeTexture(image);
  s.kd = 0.4;
  s.lights = { WhiteLight(1, 1, 1) };
  EnvRig rig(s);
  ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), "before");
  const int rebuilds = rig.Rebuilds();
  const unsigned long mtime = rig.phong->GetMTime();

  s.kr = glm::dvec3(0.5, 0.2, 0.9);
  rig.phong->GetSettings()->SetReflectivity(s.kr.x, s.kr.y, s.kr.z);
  EXPECT_EQ(rig.phong->GetMTime(), mtime) << "SetReflectivity is a value setter";
  ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), "kr changed");

  s.up = glm::dvec3(1, 0, 0);
  s.right = glm::dvec3(0, 0, 1);
  rig.renderer->SetEnvironmentUp(1, 0, 0);
  rig.renderer->SetEnvironmentRight(0, 0, 1);
  ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), "frame changed");

  vtkDataArray* rgb = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    double c[3];
    rgb->GetTuple(i, c);
    rgb->SetTuple3(i, c[2] * 0.5, c[0], c[1]);
  }
  rgb->Modified();
  ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), "image content changed");

  rig.renderer->GetActiveCamera()->Azimuth(30);
  ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), "camera moved");
  EXPECT_EQ(rig.Rebuilds(), rebuilds) << rig.Signature();
}

TEST(PhongEnvironmentSpecialization, EveryLightingVariantWithTheTerm)
{
  // The term beside Blinn-Phong (Reflect comes from the environment code),
  // Phong (from the specular code), and the all-features shader.
  struct Variant
  {
    bool blinn, specialize;
    const char* name;
  };
  for (const Variant& variant : { Variant{ false, true, "Phong" },
         Variant{ true, true, "Blinn-Phong" },
         Variant{ false, false, "all-features" } })
  {
    EnvScene s;
    s.texture = MakeTexture(DirectionImage(128, 64));
    s.kd = 0.4;
    s.ks = 0.3;
    s.kr = glm::dvec3(0.5, 0.6, 0.4);
    s.lights = { WhiteLight(1, 1, 1), WhiteLight(-1, 0.5, 1) };
    s.blinn = variant.blinn;
    s.specialize = variant.specialize;
    EnvRig rig(s);
    ExpectWithinTarget(MeasureFragment(rig, s, rig.Render()), variant.name);
    EXPECT_TRUE(Has(rig.Signature(), "environment=equirectangular")) << rig.Signature();
    const std::string fs = rig.Source();
    const std::size_t first = fs.find("vec3 Reflect(");
    EXPECT_NE(first, std::string::npos) << variant.name;
    EXPECT_EQ(fs.find("vec3 Reflect(", first + 1), std::string::npos)
      << variant.name << ": Reflect defined once";
  }
}

// --- bad input -----------------------------------------------------------------

TEST(PhongEnvironmentBadInput, AnImageAboveTheLimitIsHalvedWithOneWarning)
{
  EnvScene s = CityScene();
  s.maximumSize = 256;
  EnvRig rig(s);
  std::vector<std::string> errors, warnings;
  CollectMessages(rig.Mapper(), errors, warnings);
  const OIIO::ImageBuf image = rig.Render();
  rig.Render();
  EXPECT_TRUE(errors.empty()) << Join(errors);
  ASSERT_EQ(warnings.size(), 1u) << Join(warnings);
  EXPECT_TRUE(Has(warnings[0], "1024 x 512")) << warnings[0];
  EXPECT_TRUE(Has(warnings[0], "256 x 128")) << warnings[0];
  int size[2];
  rig.phong->GetEnvironmentTextureSize(size);
  EXPECT_EQ(size[0], 256);
  EXPECT_EQ(size[1], 128);
  ExpectWithinTarget(MeasureFragment(rig, s, image), "city halved to 256 x 128, twin limit 256");
}

TEST(PhongEnvironmentBadInput, NonFiniteTexelsBecomeZeroWithOneWarning)
{
  vtkSmartPointer<vtkImageData> image = DirectionImage(64, 32);
  vtkDataArray* rgb = image->GetPointData()->GetScalars();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  rgb->SetTuple3(100, nan, 0.5, 0.5);
  rgb->SetTuple3(700, 0.5, inf, 0.5);
  rgb->SetTuple3(1500, -inf, nan, inf);
  EnvScene s;
  s.texture = MakeTexture(image);
  EnvRig rig(s);
  std::vector<std::string> errors, warnings;
  CollectMessages(rig.Mapper(), errors, warnings);
  const OIIO::ImageBuf render = rig.Render();
  rig.Render();
  EXPECT_TRUE(errors.empty()) << Join(errors);
  ASSERT_EQ(warnings.size(), 1u) << Join(warnings);
  EXPECT_TRUE(Has(warnings[0], "3 ")) << warnings[0];
  EXPECT_TRUE(Has(warnings[0], "NaN")) << warnings[0];
  ExpectWithinTarget(MeasureFragment(rig, s, render), "NaN and Inf texels as 0");
}

TEST(PhongEnvironmentBadInput, NeitherEquirectangularNorACubeMapIsAnError)
{
  // A 3-D image, and a cube map with five faces: one error each, and the
  // sphere is drawn exactly as without the term.
  EnvScene off = CityScene();
  off.theta = 256;
  off.phi = 128;
  off.kr = glm::dvec3(0.0);
  off.kd = 0.5;
  off.lights = { WhiteLight(1, 1, 1) };
  EnvRig reference(off);
  const OIIO::ImageBuf expected = reference.Render();

  vtkNew<vtkImageData> volume;
  volume->SetDimensions(8, 4, 2);
  volume->AllocateScalars(VTK_FLOAT, 3);
  std::array<vtkSmartPointer<vtkImageData>, 6> faces;
  for (auto& face : faces)
  {
    face = DirectionImage(16, 16);
  }
  for (vtkSmartPointer<vtkTexture> texture : { MakeTexture(volume), MakeCubeTexture(faces, 5) })
  {
    EnvScene s = off;
    s.kr = glm::dvec3(1.0);
    s.texture = texture;
    EnvRig rig(s);
    std::vector<std::string> errors, warnings;
    CollectMessages(rig.Mapper(), errors, warnings);
    const OIIO::ImageBuf image = rig.Render();
    rig.Render();
    ASSERT_EQ(errors.size(), 1u) << Join(errors);
    std::cout << "error: " << errors[0] << "\n";
    EXPECT_TRUE(Has(errors[0], "environment")) << errors[0];
    EXPECT_FALSE(Has(rig.Signature(), "environment")) << rig.Signature();
    EXPECT_FALSE(Has(rig.Source(), "li_environment"));
    EXPECT_EQ(MaxDifference(image, expected), 0.0) << "drawn as without the term";
  }
}

// --- the comparison catches small wrong changes --------------------------------

TEST(PhongEnvironment, FivePercentTintAndAFlippedOrientationFailTheComparison)
{
  const EnvScene s = CityScene();
  vtkSmartPointer<vtkImageData> city =
    vtkImageData::SafeDownCast(s.texture->GetInputDataObject(0, 0));
  ASSERT_NE(city, nullptr);
  vtkNew<vtkImageData> tinted;
  tinted->DeepCopy(city);
  vtkDataArray* rgb = tinted->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    double c[3];
    rgb->GetTuple(i, c);
    rgb->SetTuple3(i, 1.05 * c[0], 1.05 * c[1], 1.05 * c[2]);
  }
  EnvScene tint = s;
  tint.texture = MakeTexture(tinted);
  EnvRig tintRig(tint);
  const Errors tintErrors = MeasureFragment(tintRig, s, tintRig.Render());
  std::cout << "city tinted 5%: " << tintErrors.ToString() << "\n";
  EXPECT_FALSE(tintErrors.WithinTarget()) << tintErrors.ToString();

  EnvScene flipped = s;
  flipped.up = glm::dvec3(0, -1, 0);
  EnvRig flipRig(flipped);
  const Errors flipErrors = MeasureFragment(flipRig, s, flipRig.Render());
  std::cout << "city upside down: " << flipErrors.ToString() << "\n";
  EXPECT_FALSE(flipErrors.WithinTarget()) << flipErrors.ToString();

  EnvScene turned = s;
  turned.right = glm::dvec3(-1, 0, 0);
  EnvRig turnRig(turned);
  const Errors turnErrors = MeasureFragment(turnRig, s, turnRig.Render());
  std::cout << "city turned by 180 degrees: " << turnErrors.ToString() << "\n";
  EXPECT_FALSE(turnErrors.WithinTarget()) << turnErrors.ToString();
}
