// SPDX-License-Identifier: BSD-3-Clause
// Determinism: every filter's output (points, cells and every point, cell and
// field array) is bit-identical across repeated runs and across 1 and 2
// threads, for vtkSMPTools' Sequential and STDThread backends and for
// vtkSurfaceNormals' own NumberOfThreads.
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImplicitNormals.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPhongLobeSource.h"
#include "vtkPhongShading.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadric.h"
#include "vtkReflectionVectors.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkSurfaceNormals.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/// A sphere of about 80k triangles with every point moved a little at random
/// (fixed seed), so that sums depend on their order, plus a few triangles
/// flipped (consistency has work) and one NaN point.
vtkSmartPointer<vtkPolyData> Input()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(300);
  source->SetPhiResolution(140);
  source->Update();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(source->GetOutput());
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-2e-3, 2e-3);
  vtkPoints* points = poly->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] + jitter(random), p[1] + jitter(random), p[2] + jitter(random));
  }
  points->SetPoint(points->GetNumberOfPoints() / 2, vtkMath::Nan(), 0, 0);
  for (vtkIdType c = 0; c < poly->GetNumberOfPolys(); c += 97)
  {
    poly->ReverseCell(c);
  }
  return poly;
}

std::vector<vtkSmartPointer<vtkLight>> Lights()
{
  auto distant = vtkSmartPointer<vtkLight>::New();
  distant->SetPosition(1, 2, 3);
  auto point = vtkSmartPointer<vtkLight>::New();
  point->PositionalOn();
  point->SetConeAngle(90);
  point->SetPosition(-2, 1, 1);
  point->SetAttenuationValues(1, 0.2, 0.05);
  auto spot = vtkSmartPointer<vtkLight>::New();
  spot->PositionalOn();
  spot->SetPosition(0, -1, 3);
  spot->SetConeAngle(35);
  spot->SetExponent(3);
  return { distant, point, spot };
}

/// Appends the raw bytes of an array (type, shape, values) to `out`.
void AppendBytes(vtkDataArray* array, std::string& out)
{
  if (!array)
  {
    out += "<none>";
    return;
  }
  std::ostringstream head;
  head << (array->GetName() ? array->GetName() : "") << ':' << array->GetDataType() << ':'
       << array->GetNumberOfComponents() << 'x' << array->GetNumberOfTuples() << ';';
  out += head.str();
  const auto bytes = static_cast<std::size_t>(array->GetNumberOfValues()) *
    static_cast<std::size_t>(array->GetDataTypeSize());
  out.append(static_cast<const char*>(array->GetVoidPointer(0)), bytes);
}

void AppendFields(vtkFieldData* fd, std::string& out)
{
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    AppendBytes(fd->GetArray(i), out);
  }
}

/// Everything of a polydata output, as bytes.
std::string Fingerprint(vtkPolyData* poly)
{
  std::string out;
  AppendBytes(poly->GetPoints() ? poly->GetPoints()->GetData() : nullptr, out);
  for (vtkCellArray* cells :
    { poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips() })
  {
    AppendBytes(cells ? cells->GetOffsetsArray() : nullptr, out);
    AppendBytes(cells ? cells->GetConnectivityArray() : nullptr, out);
  }
  AppendFields(poly->GetPointData(), out);
  AppendFields(poly->GetCellData(), out);
  AppendFields(poly->GetFieldData(), out);
  return out;
}

/// A thread configuration: vtkSMPTools' backend and thread count.
struct Threads
{
  const char* backend;
  int count;
};

const Threads kConfigurations[] = { { "Sequential", 1 },
  { "STDThread", 1 },
  { "STDThread", 2 },
  { "Sequential", 1 } };

/**
 * Runs `run(threads)` (which must execute the filter afresh and return its
 * output) under every configuration, twice each, and expects one fingerprint.
 */
void ExpectDeterministic(const std::string& what,
  const std::function<vtkPolyData*(int threads)>& run)
{
  SCOPED_TRACE(what);
  const std::string backend = vtkSMPTools::GetBackend();
  std::string first;
  for (const Threads& t : kConfigurations)
  {
    ASSERT_TRUE(vtkSMPTools::SetBackend(t.backend)) << t.backend;
    vtkSMPTools::Initialize(t.count);
    for (int repeat = 0; repeat < 2; ++repeat)
    {
      vtkPolyData* output = run(t.count);
      ASSERT_NE(output, nullptr);
      ASSERT_GT(output->GetNumberOfPoints(), 0);
      const std::string fingerprint = Fingerprint(output);
      if (first.empty())
      {
        first = fingerprint;
        continue;
      }
      EXPECT_TRUE(fingerprint == first)
        << what << ": output differs with " << t.backend << " on " << t.count << " thread(s), run "
        << repeat + 1 << " (" << fingerprint.size() << " vs " << first.size() << " bytes)";
    }
  }
  vtkSMPTools::SetBackend(backend.c_str());
}

} // namespace

TEST(Determinism, SurfaceNormals)
{
  vtkSmartPointer<vtkPolyData> input = Input();
  for (int weighting : { vtkSurfaceNormals::UNIFORM,
         vtkSurfaceNormals::AREA,
         vtkSurfaceNormals::ANGLE,
         vtkSurfaceNormals::MAX })
  {
    for (bool everything : { false, true })
    {
      vtkNew<vtkSurfaceNormals> filter;
      filter->SetInputData(input);
      filter->SetWeightingMode(weighting);
      filter->SetSplitting(everything);
      filter->SetConsistency(everything);
      filter->SetAutoOrientNormals(everything);
      filter->SetComputeCellNormals(everything);
      filter->SetReportInvalid(everything);
      filter->SetGlobalWarningDisplay(false);
      ExpectDeterministic("vtkSurfaceNormals weighting " + std::to_string(weighting) +
          (everything ? " with splitting, consistency, orientation, cell normals" : ""),
        [&](int threads)
        {
          filter->SetNumberOfThreads(threads);
          filter->Modified();
          filter->Update();
          return filter->GetOutput();
        });
    }
  }
}

TEST(Determinism, ImplicitNormals)
{
  vtkSmartPointer<vtkPolyData> input = Input();
  vtkNew<vtkQuadric> quadric;
  quadric->SetCoefficients(1, 2, 3, 0.1, 0, 0.2, 0, 0, 0, -1);
  vtkNew<vtkImplicitNormals> filter;
  filter->SetInputData(input);
  filter->SetImplicitFunction(quadric);
  filter->ReportInvalidOn();
  filter->SetGlobalWarningDisplay(false);
  ExpectDeterministic("vtkImplicitNormals",
    [&](int)
    {
      filter->Modified();
      filter->Update();
      return vtkPolyData::SafeDownCast(filter->GetOutput());
    });
}

TEST(Determinism, LightingFilters)
{
  vtkNew<vtkSurfaceNormals> normals;
  normals->SetInputData(Input());
  normals->SetGlobalWarningDisplay(false);
  normals->Update();
  vtkNew<vtkLightCollection> lights;
  for (const auto& light : Lights())
  {
    lights->AddItem(light);
  }
  vtkNew<vtkReflectionVectors> reflection;
  reflection->SetInputConnection(normals->GetOutputPort());
  reflection->SetLights(lights);
  reflection->SetEyePosition(0.3, 0.2, 4);
  reflection->ComputeViewReflectionOn();
  reflection->ReportInvalidOn();
  reflection->SetGlobalWarningDisplay(false);
  ExpectDeterministic("vtkReflectionVectors",
    [&](int)
    {
      reflection->Modified();
      reflection->Update();
      return vtkPolyData::SafeDownCast(reflection->GetOutput());
    });

  vtkNew<vtkPhongShading> shading;
  shading->SetInputConnection(normals->GetOutputPort());
  shading->SetLights(lights);
  shading->SetEyePosition(0.3, 0.2, 4);
  shading->SetAmbient(0.1);
  shading->SetSpecular(0.6);
  shading->SetSpecularPower(45);
  shading->SetGlobalAmbient(0.1, 0.1, 0.2);
  shading->GenerateUnsignedCharColorsOn();
  shading->ReportInvalidOn();
  shading->SetGlobalWarningDisplay(false);
  for (int model : { vtkPhongShading::PHONG, vtkPhongShading::BLINN_PHONG })
  {
    shading->SetSpecularModel(model);
    ExpectDeterministic("vtkPhongShading model " + std::to_string(model),
      [&](int)
      {
        shading->Modified();
        shading->Update();
        return vtkPolyData::SafeDownCast(shading->GetOutput());
      });
  }
}

TEST(Determinism, PhongLobeSource)
{
  vtkNew<vtkPhongLobeSource> lobe;
  ExpectDeterministic("vtkPhongLobeSource",
    [&](int)
    {
      lobe->Modified();
      lobe->Update();
      return lobe->GetOutput();
    });
}

TEST(Determinism, TheFingerprintSeesOneBit)
{
  // The comparison must be able to fail: flipping the lowest bit of one
  // normal changes the fingerprint.
  vtkNew<vtkSurfaceNormals> filter;
  filter->SetInputData(Input());
  filter->SetGlobalWarningDisplay(false);
  filter->Update();
  vtkPolyData* output = filter->GetOutput();
  const std::string before = Fingerprint(output);
  auto* normals = static_cast<float*>(output->GetPointData()->GetNormals()->GetVoidPointer(0));
  std::uint32_t bits;
  std::memcpy(&bits, normals + 1234, sizeof bits);
  bits ^= 1u;
  std::memcpy(normals + 1234, &bits, sizeof bits);
  EXPECT_NE(Fingerprint(output), before);
}
