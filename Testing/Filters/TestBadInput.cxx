// SPDX-License-Identifier: BSD-3-Clause
// The bad-input contract of the filters (README, "Bad input"): one test per
// row of the table, each running every filter the row applies to on the same
// input. Whatever the row, no filter crashes, writes NaN or Inf into an array
// it makes, or drops an input array; the row decides whether the filter
// succeeds silently, succeeds with a counted warning, or fails with an error
// that names the field (and then adds no array).
#include "FilterEvents.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImplicitNormals.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPhongShading.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReflectionVectors.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"
#include "vtkSurfaceNormals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
using li::testing::EventCounter;
using li::testing::Watch;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// What a filter must do with a row's input.
struct Expect
{
  enum Kind
  {
    Silent,  ///< no error, no warning
    Warning, ///< no error, warnings, one of them containing `text`
    Error,   ///< an error containing `text`, and no array added
  } kind = Silent;
  std::string text;
};

Expect Silent()
{
  return {};
}
Expect Warns(std::string text)
{
  return { Expect::Warning, std::move(text) };
}
Expect Fails(std::string text)
{
  return { Expect::Error, std::move(text) };
}

/// A closed UV sphere (rings rings of 2 rings points, plus the poles)
/// with analytic normals in "InputNormals" (active), a point scalar
/// "Temperature" and a cell scalar "Material", so every filter has work and
/// every input array can be checked in the output.
vtkSmartPointer<vtkPolyData> Sphere(int rings = 6)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("InputNormals");
  normals->SetNumberOfComponents(3);
  const double pi = std::acos(-1.0);
  auto add = [&](double theta, double phi)
  {
    const double p[3] = {
      std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)
    };
    points->InsertNextPoint(p);
    normals->InsertNextTuple(p);
  };
  const int around = 2 * rings;
  add(0, 0);
  for (int r = 1; r <= rings; ++r)
  {
    for (int k = 0; k < around; ++k)
    {
      add(pi * r / (rings + 1), 2 * pi * k / around);
    }
  }
  add(pi, 0);
  const vtkIdType south = points->GetNumberOfPoints() - 1;
  auto at = [&](int r, int k) -> vtkIdType { return 1 + (r - 1) * around + (k % around); };
  vtkNew<vtkCellArray> polys;
  for (int k = 0; k < around; ++k)
  {
    polys->InsertNextCell({ 0, at(1, k), at(1, k + 1) });
    polys->InsertNextCell({ south, at(rings, k + 1), at(rings, k) });
    for (int r = 1; r < rings; ++r)
    {
      polys->InsertNextCell({ at(r, k), at(r + 1, k), at(r + 1, k + 1) });
      polys->InsertNextCell({ at(r, k), at(r + 1, k + 1), at(r, k + 1) });
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetNormals(normals);
  vtkNew<vtkFloatArray> temperature;
  temperature->SetName("Temperature");
  temperature->SetNumberOfTuples(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    temperature->SetValue(i, static_cast<float>(i));
  }
  poly->GetPointData()->AddArray(temperature);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->SetNumberOfTuples(poly->GetNumberOfCells());
  material->FillValue(7);
  poly->GetCellData()->AddArray(material);
  return poly;
}

vtkSmartPointer<vtkLight> Light(double x, double y, double z, bool positional = false)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0, 0, 0);
  light->SetPositional(positional);
  return light;
}

/// A distant, a point and a spot light: every light type a row can break.
std::vector<vtkSmartPointer<vtkLight>> ThreeLights()
{
  auto spot = Light(0, 3, 3, true);
  spot->SetConeAngle(40);
  spot->SetExponent(2);
  auto point = Light(3, 0, 0, true);
  point->SetAttenuationValues(1, 0.1, 0.01);
  return { Light(1, 1, 1), point, spot };
}

/// The filters of the contract. Lighting filters get `lights`.
struct Filters
{
  vtkNew<vtkSurfaceNormals> surface;
  vtkNew<vtkImplicitNormals> implicit;
  vtkNew<vtkReflectionVectors> reflection;
  vtkNew<vtkPhongShading> shading;
  vtkNew<vtkSphere> sphere;

  explicit Filters(const std::vector<vtkSmartPointer<vtkLight>>& lights)
  {
    this->implicit->SetImplicitFunction(this->sphere);
    this->surface->ReportInvalidOn();
    vtkNew<vtkLightCollection> collection;
    for (const auto& light : lights)
    {
      collection->AddItem(light);
    }
    for (vtkLightingAlgorithm* filter :
      std::initializer_list<vtkLightingAlgorithm*>{ this->reflection, this->shading })
    {
      filter->SetLights(collection);
      filter->SetEyePosition(0, 0, 5);
    }
    this->reflection->ComputeViewReflectionOn();
    this->shading->SetSpecular(0.5);
    this->shading->SetAmbient(0.1);
    this->shading->SetGlobalAmbient(0.2, 0.2, 0.2);
  }
};

/// True when every value of `array` is finite.
::testing::AssertionResult AllFinite(vtkDataArray* array)
{
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    const double v = array->GetVariantValue(i).ToDouble();
    if (!std::isfinite(v))
    {
      return ::testing::AssertionFailure()
        << "value " << i << " of \"" << array->GetName() << "\" is " << v;
    }
  }
  return ::testing::AssertionSuccess();
}

std::set<std::string> ArrayNames(vtkFieldData* fd)
{
  std::set<std::string> names;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    if (const char* name = fd->GetArrayName(i))
    {
      names.insert(name);
    }
  }
  return names;
}

/**
 * Runs `filter` on `input` and checks the contract: the expected outcome,
 * every input array kept, no array added on error, and every array the
 * filter adds finite.
 */
void Check(const char* filterName,
  vtkAlgorithm* filter,
  vtkPolyData* input,
  const Expect& expect,
  const std::function<void(vtkDataSet*)>& more = {})
{
  SCOPED_TRACE(filterName);
  auto events = Watch(filter);
  filter->SetInputDataObject(0, input);
  filter->Update();
  auto* output = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  switch (expect.kind)
  {
    case Expect::Silent:
      EXPECT_EQ(events->Errors + events->Warnings, 0) << events->Messages;
      break;
    case Expect::Warning:
      EXPECT_EQ(events->Errors, 0) << events->Messages;
      EXPECT_GE(events->Warnings, 1) << events->Messages;
      EXPECT_NE(events->Messages.find(expect.text), std::string::npos)
        << "expected a warning containing \"" << expect.text << "\", got: " << events->Messages;
      break;
    case Expect::Error:
      EXPECT_GE(events->Errors, 1) << events->Messages;
      EXPECT_NE(events->Messages.find(expect.text), std::string::npos)
        << "expected an error containing \"" << expect.text << "\", got: " << events->Messages;
      break;
  }
  const std::set<std::string> inPoint = ArrayNames(input->GetPointData());
  const std::set<std::string> inCell = ArrayNames(input->GetCellData());
  const std::set<std::string> outPoint = ArrayNames(output->GetPointData());
  const std::set<std::string> outCell = ArrayNames(output->GetCellData());
  for (const std::string& name : inPoint)
  {
    EXPECT_TRUE(outPoint.count(name)) << "point array \"" << name << "\" was dropped";
  }
  for (const std::string& name : inCell)
  {
    EXPECT_TRUE(outCell.count(name)) << "cell array \"" << name << "\" was dropped";
  }
  if (expect.kind == Expect::Error && output->GetNumberOfPoints() > 0)
  {
    EXPECT_EQ(outPoint, inPoint) << "an array was added despite the error";
  }
  for (const std::string& name : outPoint)
  {
    if (!inPoint.count(name))
    {
      EXPECT_TRUE(AllFinite(output->GetPointData()->GetArray(name.c_str())));
    }
  }
  for (const std::string& name : outCell)
  {
    if (!inCell.count(name))
    {
      EXPECT_TRUE(AllFinite(output->GetCellData()->GetArray(name.c_str())));
    }
  }
  if (more)
  {
    more(output);
  }
}

/// Runs the normals filters (which take no lights) on `input`.
void CheckNormalsFilters(vtkPolyData* input, const Expect& surface, const Expect& implicit)
{
  Filters f(ThreeLights());
  Check("vtkSurfaceNormals", f.surface, input, surface);
  Check("vtkImplicitNormals", f.implicit, input, implicit);
}

/// Runs the lighting filters with `lights` on `input`.
void CheckLightingFilters(vtkPolyData* input,
  const std::vector<vtkSmartPointer<vtkLight>>& lights,
  const Expect& reflection,
  const Expect& shading,
  const std::function<void(vtkDataSet*)>& moreShading = {})
{
  Filters f(lights);
  Check("vtkReflectionVectors", f.reflection, input, reflection);
  Check("vtkPhongShading", f.shading, input, shading, moreShading);
}

/// Makes light 1 (the point light) or 2 (the spot) of ThreeLights invalid.
void CheckInvalidLight(const std::function<void(vtkLight*)>& breakIt,
  int which,
  const std::string& field)
{
  auto lights = ThreeLights();
  breakIt(lights[which]);
  auto input = Sphere();
  const std::string text = "light " + std::to_string(which);
  CheckLightingFilters(input, lights, Fails(text), Fails(text));
  Filters f(lights);
  auto events = Watch(f.shading);
  f.shading->SetInputData(input);
  f.shading->Update();
  EXPECT_NE(events->Messages.find(field), std::string::npos)
    << "the error must name " << field << ": " << events->Messages;
}
} // namespace

TEST(BadInput, EmptyData)
{
  auto empty = vtkSmartPointer<vtkPolyData>::New();
  CheckNormalsFilters(empty, Warns("empty"), Silent());
  CheckLightingFilters(empty, ThreeLights(), Silent(), Silent());
}

TEST(BadInput, NoPolygons)
{
  // Vertices and lines only, with normals: the normals filters have no face
  // to average, the pointwise filters do not care.
  auto input = Sphere();
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1, 2 });
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 3 });
  input->SetPolys(nullptr);
  input->SetLines(lines);
  input->SetVerts(verts);
  input->GetCellData()->Initialize();
  CheckNormalsFilters(input, Warns("no polygons"), Silent());
  CheckLightingFilters(input, ThreeLights(), Silent(), Silent());
}

TEST(BadInput, MixedCells)
{
  // A vertex, a line, triangles, a quad, a non-planar pentagon and a strip.
  auto input = Sphere();
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({ 1, 2, 14 });
  polys->InsertNextCell({ 2, 3, 15, 14 });
  polys->InsertNextCell({ 3, 4, 16, 28, 15 });
  vtkNew<vtkCellArray> strips;
  strips->InsertNextCell({ 5, 17, 6, 18, 7, 19 });
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 20, 21 });
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 22 });
  input->SetPolys(polys);
  input->SetStrips(strips);
  input->SetLines(lines);
  input->SetVerts(verts);
  input->GetCellData()->Initialize();
  // Points used by no face (most of the sphere's) are counted, with (0,0,0).
  CheckNormalsFilters(input, Warns("points"), Silent());
  CheckLightingFilters(input, ThreeLights(), Silent(), Silent());
}

TEST(BadInput, NaNAndInfCoordinates)
{
  auto input = Sphere();
  input->GetPoints()->SetPoint(0, kNaN, 0, 1);
  input->GetPoints()->SetPoint(10, 0, kInf, 0);
  CheckNormalsFilters(input, Warns("degenerate"), Warns("2 of"));
  CheckLightingFilters(input, ThreeLights(), Warns("2 points"), Warns("2 points"));
}

TEST(BadInput, NaNAndZeroNormals)
{
  auto input = Sphere();
  vtkDataArray* n = input->GetPointData()->GetNormals();
  n->SetTuple3(3, kNaN, 0, 1);
  n->SetTuple3(4, 0, 0, 0);
  n->SetTuple3(5, kInf, 0, 0);
  // vtkSurfaceNormals computes its own normals: bad input normals are just
  // another array to keep.
  CheckNormalsFilters(input, Silent(), Silent());
  CheckLightingFilters(input, ThreeLights(), Warns("3 points"), Warns("3 points"));
}

TEST(BadInput, MissingNormals)
{
  auto input = Sphere();
  input->GetPointData()->SetNormals(nullptr);
  input->GetPointData()->RemoveArray("InputNormals");
  CheckNormalsFilters(input, Silent(), Silent());
  CheckLightingFilters(input, ThreeLights(), Fails("no point normals"), Fails("no point normals"));
}

TEST(BadInput, NormalsWithTwoComponents)
{
  auto input = Sphere();
  vtkNew<vtkFloatArray> flat;
  flat->SetName("Flat");
  flat->SetNumberOfComponents(2);
  flat->SetNumberOfTuples(input->GetNumberOfPoints());
  flat->Fill(0.5);
  input->GetPointData()->SetNormals(nullptr);
  input->GetPointData()->AddArray(flat);
  Filters f(ThreeLights());
  for (vtkLightingAlgorithm* filter :
    std::initializer_list<vtkLightingAlgorithm*>{ f.reflection, f.shading })
  {
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Flat");
    Check(filter->GetClassName(), filter, input, Fails("\"Flat\" has 2 components, not 3"));
  }
}

TEST(BadInput, NormalsShorterThanThePoints)
{
  // VTK does not stop an array from having fewer tuples than the points; a
  // filter must not read past its end.
  auto input = Sphere();
  vtkNew<vtkFloatArray> shortNormals;
  shortNormals->SetName("Short");
  shortNormals->SetNumberOfComponents(3);
  shortNormals->SetNumberOfTuples(5);
  shortNormals->Fill(1.0);
  input->GetPointData()->RemoveArray("InputNormals");
  input->GetPointData()->SetNormals(shortNormals);
  const std::string text =
    "\"Short\" has 5 tuples, the input has " + std::to_string(input->GetNumberOfPoints());
  CheckLightingFilters(input, ThreeLights(), Fails(text), Fails(text));
}

TEST(BadInput, AttenuationAllZero)
{
  CheckInvalidLight([](vtkLight* l) { l->SetAttenuationValues(0, 0, 0); }, 1, "Attenuation");
}

TEST(BadInput, NegativeAttenuation)
{
  CheckInvalidLight([](vtkLight* l) { l->SetAttenuationValues(1, -0.5, 0); }, 1, "Attenuation");
}

TEST(BadInput, ConeAngleZeroNegativeOrNaN)
{
  for (double cone : { 0.0, -5.0, kNaN })
  {
    SCOPED_TRACE("ConeAngle " + std::to_string(cone));
    CheckInvalidLight([cone](vtkLight* l) { l->SetConeAngle(cone); }, 2, "ConeAngle");
  }
}

TEST(BadInput, NegativeExponentIsClampedByVtkLight)
{
  // vtkLight::SetExponent clamps to [0, 128]: a negative exponent cannot reach
  // the filters, it arrives as 0 (a spot of uniform intensity inside the
  // cone). The core's li::ValidateLight rejects it (TestCore).
  auto lights = ThreeLights();
  lights[2]->SetExponent(-3);
  ASSERT_EQ(lights[2]->GetExponent(), 0.0);
  auto input = Sphere();
  CheckLightingFilters(input, lights, Silent(), Silent());
}

TEST(BadInput, NaNColours)
{
  CheckInvalidLight([](vtkLight* l) { l->SetDiffuseColor(kNaN, 1, 1); }, 1, "DiffuseColor");
  CheckInvalidLight([](vtkLight* l) { l->SetSpecularColor(1, kNaN, 1); }, 2, "SpecularColor");
  CheckInvalidLight([](vtkLight* l) { l->SetAmbientColor(1, 1, kNaN); }, 1, "AmbientColor");
  CheckInvalidLight([](vtkLight* l) { l->SetIntensity(kNaN); }, 2, "Intensity");
  CheckInvalidLight([](vtkLight* l) { l->SetPosition(kNaN, 0, 0); }, 1, "Position");
}

TEST(BadInput, NoLights)
{
  // Reflection vectors have nothing to reflect (ViewReflection is still
  // made); Phong shading is the ambient term ka G alone.
  auto input = Sphere();
  CheckLightingFilters(input,
    {},
    Silent(),
    Silent(),
    [](vtkDataSet* out)
    {
      vtkDataArray* color = out->GetPointData()->GetArray("PhongColor");
      ASSERT_NE(color, nullptr);
      for (vtkIdType i = 0; i < color->GetNumberOfTuples(); ++i)
      {
        ASSERT_NEAR(color->GetComponent(i, 0), 0.1 * 0.2, 1e-7) << "point " << i;
      }
    });
  Filters f({});
  f.reflection->ComputeViewReflectionOff();
  Check("vtkReflectionVectors without ViewReflection",
    f.reflection,
    input,
    Warns("Nothing to compute"));
}

namespace
{
/// vtkPhongShading's PhongColor values for `input` lit by `lights` (the
/// material of Filters), clamped or not.
std::vector<double> PhongColors(vtkPolyData* input,
  const std::vector<vtkSmartPointer<vtkLight>>& lights,
  bool clamp)
{
  Filters f(lights);
  f.shading->SetClamp(clamp);
  f.shading->SetInputData(input);
  f.shading->Update();
  vtkDataArray* color = vtkDataSet::SafeDownCast(f.shading->GetOutputDataObject(0))
                          ->GetPointData()
                          ->GetArray("PhongColor");
  std::vector<double> values;
  for (vtkIdType i = 0; color && i < color->GetNumberOfValues(); ++i)
  {
    values.push_back(color->GetVariantValue(i).ToDouble());
  }
  return values;
}
} // namespace

TEST(BadInput, ThousandLights)
{
  // 1000 lights of every type: each gets its arrays, and the colour is the
  // clamped sum of the lights' contributions, checked at every point and
  // channel against the 1000 lights shaded one at a time, unclamped:
  // min(1, ka G + sum_i (colour with light i alone - ka G)).
  std::vector<vtkSmartPointer<vtkLight>> lights;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 1000; ++i)
  {
    auto light = Light(u(random), u(random), u(random) + 4, i % 3 != 0);
    light->SetIntensity(0.001);
    if (i % 3 == 2)
    {
      light->SetConeAngle(30 + i % 40);
    }
    lights.push_back(light);
  }
  auto input = Sphere(4);
  CheckLightingFilters(input,
    lights,
    Silent(),
    Silent(),
    [](vtkDataSet* out)
    {
      vtkDataArray* color = out->GetPointData()->GetArray("PhongColor");
      ASSERT_NE(color, nullptr);
      double maximum = 0;
      for (vtkIdType i = 0; i < color->GetNumberOfValues(); ++i)
      {
        maximum = std::max(maximum, color->GetVariantValue(i).ToDouble());
      }
      EXPECT_GT(maximum, 0.05) << "a thousand lights of intensity 1e-3 must light the top";
      EXPECT_LE(maximum, 1.0);
    });
  const std::vector<double> all = PhongColors(input, lights, true);
  const std::vector<double> ambient = PhongColors(input, {}, false); // ka G
  ASSERT_EQ(all.size(), 3 * static_cast<std::size_t>(input->GetNumberOfPoints()));
  ASSERT_EQ(ambient.size(), all.size());
  std::vector<double> sum = ambient;
  for (const auto& light : lights)
  {
    const std::vector<double> alone = PhongColors(input, { light }, false);
    ASSERT_EQ(alone.size(), sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i)
    {
      sum[i] += alone[i] - ambient[i];
    }
  }
  int clamped = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    clamped += sum[i] > 1;
    // PhongColor is float: each term is rounded to 2^-24 relative, 1000 of them.
    EXPECT_NEAR(all[i], std::min(1.0, sum[i]), 1e-5) << "point " << i / 3 << ", channel " << i % 3;
  }
  std::cout << clamped << " of " << all.size() << " values clamped to 1\n";
  Filters f(lights);
  f.reflection->SetInputData(input);
  f.reflection->Update();
  vtkPointData* pd = vtkDataSet::SafeDownCast(f.reflection->GetOutputDataObject(0))->GetPointData();
  for (const char* name : { "Reflection_0", "NdotL_999", "RdotV_999", "Reflection_999" })
  {
    EXPECT_NE(pd->GetArray(name), nullptr) << name;
  }
}

TEST(BadInput, ShininessZeroAndAMillion)
{
  auto input = Sphere(12);
  for (double shininess : { 0.0, 1e6 })
  {
    SCOPED_TRACE("shininess " + std::to_string(shininess));
    Filters f({ Light(0, 0, 1) });
    f.shading->SetShininessOverride(shininess);
    f.shading->SetDiffuse(0);
    f.shading->SetAmbient(0);
    f.shading->SetSpecular(1);
    f.shading->ClampOff();
    Check("vtkPhongShading",
      f.shading,
      input,
      Silent(),
      [shininess](vtkDataSet* out)
      {
        // Light and eye on +z: r.v = cos(2 theta) at polar angle theta.
        // Shininess 0: pow(max(0, r.v), 0) = 1 wherever the light is in
        // front (pow(0, 0) = 1). A million: 1 at the pole only.
        vtkDataArray* color = out->GetPointData()->GetArray("PhongColor");
        for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
        {
          double p[3];
          out->GetPoint(i, p);
          const double value = color->GetComponent(i, 0);
          if (p[2] <= 0)
          {
            EXPECT_EQ(value, 0.0) << "point " << i << " faces away from the light";
          }
          else if (shininess == 0)
          {
            EXPECT_NEAR(value, 1.0, 1e-6) << "point " << i;
          }
          else
          {
            EXPECT_NEAR(value, i == 0 ? 1.0 : 0.0, 1e-6) << "point " << i;
          }
        }
      });
  }
}
