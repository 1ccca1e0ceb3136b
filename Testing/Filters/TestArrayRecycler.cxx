// SPDX-License-Identifier: BSD-3-Clause
// The output-array recycling of vtkReflectionVectors and vtkPhongShading
// (vtkLightingAlgorithm::ReuseOutputArrays, ArrayRecycler.h): a re-execution
// writes into the memory of a free array from an earlier execution, gives the
// same values as a fresh filter, never writes into an array (or memory) held
// elsewhere, and keeps no array longer than two executions.
#include "vtkPhongShading.h"
#include "vtkReflectionVectors.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkWeakPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace
{
/// A sphere with normals; point `bad` gets a NaN normal (its outputs must be
/// rewritten to zero in a reused array too).
vtkSmartPointer<vtkPolyData> Sphere(int resolution, vtkIdType bad = 7)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution);
  source->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  sphere->GetPointData()->GetNormals()->SetTuple3(
    bad, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  return sphere;
}

vtkSmartPointer<vtkLightCollection> Lights(double x)
{
  auto lights = vtkSmartPointer<vtkLightCollection>::New();
  vtkNew<vtkLight> distant;
  distant->SetPosition(x, 1.0, 2.0);
  lights->AddItem(distant);
  vtkNew<vtkLight> point;
  point->PositionalOn();
  point->SetPosition(-1.0, x, 3.0);
  point->SetAttenuationValues(1.0, 0.2, 0.0);
  lights->AddItem(point);
  return lights;
}

/// The settings of one execution; `x` moves the lights and the eye.
void Configure(vtkReflectionVectors* filter, vtkPolyData* input, double x)
{
  filter->SetInputData(input);
  filter->SetLights(Lights(x));
  filter->SetEyePosition(0.3 * x, 0.2, 4.0);
  filter->ComputeViewReflectionOn();
  filter->ReportInvalidOn();
}

vtkDataArray* Array(vtkAlgorithm* filter, const char* name)
{
  auto* output = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  return output ? output->GetPointData()->GetArray(name) : nullptr;
}

std::vector<double> Values(vtkDataArray* a)
{
  std::vector<double> v;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    v.push_back(a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()));
  }
  return v;
}

/// The arrays vtkReflectionVectors adds with Configure's settings.
const std::vector<std::string> kAdded = { "Reflection_0",
  "NdotL_0",
  "RdotV_0",
  "Reflection_1",
  "NdotL_1",
  "RdotV_1",
  "ViewReflection",
  "InvalidNormals" };

/// Every array `filter` added equals the one a fresh filter (no recycling)
/// computes for the same settings.
void ExpectSameAsFresh(vtkReflectionVectors* filter, vtkPolyData* input, double lightX)
{
  vtkNew<vtkReflectionVectors> fresh;
  fresh->ReuseOutputArraysOff();
  Configure(fresh, input, lightX);
  fresh->Update();
  for (const std::string& name : kAdded)
  {
    vtkDataArray* actual = Array(filter, name.c_str());
    vtkDataArray* expected = Array(fresh, name.c_str());
    ASSERT_NE(actual, nullptr) << name;
    ASSERT_NE(expected, nullptr) << name;
    EXPECT_EQ(Values(actual), Values(expected)) << name;
  }
}

} // namespace

TEST(ArrayRecycler, AReExecutionWritesIntoTheFreeArraysOfTheLastOne)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(40);
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, sphere, 2.0);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), 0);
  std::vector<void*> memory;
  for (const std::string& name : kAdded)
  {
    memory.push_back(Array(filter, name.c_str())->GetVoidPointer(0));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(memory.back()) % 64, 0u)
      << name << ": output arrays start on a cache line (the AVX-512F path needs it)";
  }

  // The lights and the eye moved, and another point has the bad normal: the
  // same shapes, new values in every array.
  vtkSmartPointer<vtkPolyData> moved = Sphere(40, 12);
  Configure(filter, moved, -3.0);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), static_cast<vtkIdType>(kAdded.size()));
  for (std::size_t k = 0; k < kAdded.size(); ++k)
  {
    EXPECT_EQ(Array(filter, kAdded[k].c_str())->GetVoidPointer(0), memory[k]) << kAdded[k];
  }
  ExpectSameAsFresh(filter, moved, -3.0);
  EXPECT_EQ(Array(filter, "InvalidNormals")->GetComponent(7, 0), 0.0);
  EXPECT_EQ(Array(filter, "InvalidNormals")->GetComponent(12, 0), 1.0);
  EXPECT_EQ(Array(filter, "NdotL_0")->GetComponent(12, 0), 0.0);
  EXPECT_NE(Array(filter, "NdotL_0")->GetComponent(7, 0), 0.0);
}

TEST(ArrayRecycler, AnArrayHeldElsewhereIsNeverWritten)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(30);
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, sphere, 2.0);
  filter->Update();
  vtkSmartPointer<vtkDataArray> held = Array(filter, "Reflection_0");
  const std::vector<double> before = Values(held);

  Configure(filter, sphere, -3.0);
  filter->Update();
  EXPECT_EQ(Values(held), before) << "an array the user still holds was overwritten";
  EXPECT_NE(Array(filter, "Reflection_0"), held.Get());
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), static_cast<vtkIdType>(kAdded.size() - 1));
  ExpectSameAsFresh(filter, sphere, -3.0);
}

TEST(ArrayRecycler, MemoryHeldByAShallowCopyIsNeverWritten)
{
  // vtkAOSDataArrayTemplate::ShallowCopy shares the memory (the vtkBuffer),
  // not the array: the array's own reference count is back to 1 while its
  // memory is still in use.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(30);
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, sphere, 2.0);
  filter->Update();
  vtkNew<vtkFloatArray> copy;
  copy->ShallowCopy(Array(filter, "Reflection_0"));
  ASSERT_EQ(copy->GetVoidPointer(0), Array(filter, "Reflection_0")->GetVoidPointer(0));
  const std::vector<double> before = Values(copy);

  Configure(filter, sphere, -3.0);
  filter->Update();
  EXPECT_EQ(Values(copy), before) << "memory a shallow copy shares was overwritten";
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), static_cast<vtkIdType>(kAdded.size() - 1));
  ExpectSameAsFresh(filter, sphere, -3.0);
}

TEST(ArrayRecycler, ADownstreamHolderDelaysReuseByOneExecution)
{
  // As in ParaView: a representation keeps a shallow copy of the output until
  // it re-executes after this filter, so the arrays of execution N are free
  // again at execution N + 2.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(30);
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, sphere, 2.0);
  vtkNew<vtkPolyData> downstream;
  const vtkIdType perExecution = static_cast<vtkIdType>(kAdded.size());
  std::vector<vtkIdType> reused;
  for (int execution = 0; execution < 4; ++execution)
  {
    Configure(filter, sphere, 1.0 + execution);
    filter->Update();
    downstream->ShallowCopy(filter->GetOutputDataObject(0)); // releases the previous copy
    reused.push_back(filter->GetNumberOfReusedArrays());
    ExpectSameAsFresh(filter, sphere, 1.0 + execution);
  }
  EXPECT_EQ(reused, (std::vector<vtkIdType>{ 0, 0, perExecution, 2 * perExecution }));
}

TEST(ArrayRecycler, ArraysAreKeptNoLongerThanTwoExecutions)
{
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, Sphere(30), 2.0);
  filter->Update();
  vtkWeakPointer<vtkDataArray> first = Array(filter, "Reflection_0");
  ASSERT_NE(first, nullptr);
  // Other shapes: the first execution's arrays cannot be reused and must go.
  Configure(filter, Sphere(31), 2.0);
  filter->Update();
  Configure(filter, Sphere(32), 2.0);
  filter->Update();
  EXPECT_EQ(first, nullptr) << "an array no execution can reuse is still alive";
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), 0);
}

TEST(ArrayRecycler, TurningReuseOffReleasesTheKeptArrays)
{
  vtkNew<vtkReflectionVectors> filter;
  Configure(filter, Sphere(30), 2.0);
  filter->Update();
  vtkWeakPointer<vtkDataArray> first = Array(filter, "Reflection_0");
  filter->ReuseOutputArraysOff();
  filter->SetLights(Lights(-3.0));
  filter->Update();
  EXPECT_EQ(first, nullptr);
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), 0);
}

TEST(ArrayRecycler, PhongShadingReusesItsColours)
{
  auto run = [&](vtkPhongShading* f, double x)
  {
    f->SetInputData(Sphere(40, x > 0 ? 7 : 12)); // the bad normal moves too
    f->SetLights(Lights(x));
    f->SetEyePosition(0.3 * x, 0.2, 4.0);
    f->GetProperty()->SetSpecular(0.4);
    f->GenerateUnsignedCharColorsOn();
    f->ReportInvalidOn();
    f->Update();
  };
  vtkNew<vtkPhongShading> filter;
  run(filter, 2.0);
  void* memory = Array(filter, "PhongColor")->GetVoidPointer(0);
  run(filter, -3.0);
  EXPECT_EQ(filter->GetNumberOfReusedArrays(), 3); // PhongColor, PhongColorRGB, InvalidNormals
  EXPECT_EQ(Array(filter, "PhongColor")->GetVoidPointer(0), memory);
  vtkNew<vtkPhongShading> fresh;
  fresh->ReuseOutputArraysOff();
  run(fresh, -3.0);
  for (const char* name : { "PhongColor", "PhongColorRGB", "InvalidNormals" })
  {
    EXPECT_EQ(Values(Array(filter, name)), Values(Array(fresh, name))) << name;
  }
}
