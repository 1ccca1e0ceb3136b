// SPDX-License-Identifier: BSD-3-Clause
// vtkReflectionVectors against analytic reflection vectors and cosines, its
// array options, invalid normals, invalid lights, composite input and SMP;
// and the renderer -> actor -> mapper -> filter -> renderer cycle of both
// lighting filters (vtkLightingAlgorithm).
#include "EnvironmentImages.h"
#include "FilterEvents.h"

#include "vtkPhongShading.h"
#include "vtkReflectionVectors.h"

#include "EnvironmentInput.h"
#include "li/Environment.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kS = 1.0 / std::sqrt(2.0);

using li::testing::EventCounter;
using li::testing::Watch;

/// A vertex-only polydata with the given points and active normals.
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

vtkSmartPointer<vtkLight> Distant(double x, double y, double z)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0, 0, 0);
  return light;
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

vtkDataSet* Execute(vtkReflectionVectors* filter, vtkDataObject* input)
{
  filter->SetInputData(input);
  filter->Update();
  return vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
}

/// A mapper that draws nothing: an actor's link to a filter, without OpenGL.
class NullMapper : public vtkPolyDataMapper
{
public:
  static NullMapper* New();
  vtkTypeMacro(NullMapper, vtkPolyDataMapper);
  void RenderPiece(vtkRenderer*, vtkActor*) override {}

protected:
  NullMapper() = default;
  ~NullMapper() override = default;
};
vtkStandardNewMacro(NullMapper);

/// Sets *flag when `object` is deleted (its DeleteEvent).
void ObserveDeletion(vtkObject* object, bool* flag)
{
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(flag);
  command->SetCallback([](vtkObject*, unsigned long, void* clientData, void*)
    { *static_cast<bool*>(clientData) = true; });
  object->AddObserver(vtkCommand::DeleteEvent, command);
}
} // namespace

TEST(ReflectionVectors, DistantLightAt45Degrees)
{
  // n = z, l = (1, 0, 1)/sqrt2: r = (-1, 0, 1)/sqrt2, cos theta = 1/sqrt2.
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  filter->SetEyePosition(-1, 0, 1); // v = r: cos phi = 1
  filter->ComputeViewReflectionOn();
  vtkDataSet* out = Execute(filter, input);
  vtkPointData* pd = out->GetPointData();
  ASSERT_NE(pd->GetArray("Reflection_0"), nullptr);
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), 0), glm::dvec3(-kS, 0, kS), 1e-15));
  EXPECT_NEAR(pd->GetArray("NdotL_0")->GetTuple1(0), kS, 1e-15);
  EXPECT_NEAR(pd->GetArray("RdotV_0")->GetTuple1(0), 1.0, 1e-15);
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("ViewReflection"), 0), glm::dvec3(kS, 0, kS), 1e-15));
  EXPECT_EQ(pd->GetArray("Reflection_0")->GetDataType(), VTK_DOUBLE) << "precision of the normals";

  filter->SetEyePosition(0, 0, 5); // v = z: cos phi = 1/sqrt2
  out = Execute(filter, input);
  EXPECT_NEAR(out->GetPointData()->GetArray("RdotV_0")->GetTuple1(0), kS, 1e-15);
  EXPECT_TRUE(Near(Tuple3(out->GetPointData()->GetArray("ViewReflection"), 0), { 0, 0, 1 }, 1e-15));
}

TEST(ReflectionVectors, PointLightDirectionIsFromThePointToTheLight)
{
  auto input = MakePoints({ { 0, 0, 0 }, { 2, 0, 0 } }, { { 0, 0, 1 }, { 0, 0, 1 } });
  vtkNew<vtkLight> light;
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetPosition(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  vtkDataSet* out = Execute(filter, input);
  vtkDataArray* r = out->GetPointData()->GetArray("Reflection_0");
  EXPECT_TRUE(Near(Tuple3(r, 0), glm::dvec3(-kS, 0, kS), 1e-15)); // l = (1,0,1)/sqrt2
  EXPECT_TRUE(Near(Tuple3(r, 1), glm::dvec3(kS, 0, kS), 1e-15));  // l = (-1,0,1)/sqrt2
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_0")->GetTuple1(1), kS, 1e-15);
}

TEST(ReflectionVectors, SignedCosinesBehindTheSurface)
{
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkSmartPointer<vtkLight> light = Distant(0, 1, -1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  vtkDataSet* out = Execute(filter, input);
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_0")->GetTuple1(0), -kS, 1e-15);
}

TEST(ReflectionVectors, ArraysAreNamedByCollectionIndexAndOnlyRequestedOnesExist)
{
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkSmartPointer<vtkLight> a = Distant(1, 0, 1);
  vtkSmartPointer<vtkLight> off = Distant(0, 1, 1);
  off->SwitchOff();
  vtkSmartPointer<vtkLight> c = Distant(0, 1, 1);
  vtkNew<vtkLight> ambient;
  ambient->SetDiffuseColor(0, 0, 0);
  ambient->SetSpecularColor(0, 0, 0);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ a, off, c, ambient }));
  vtkPointData* pd = Execute(filter, input)->GetPointData();
  for (const char* name :
    { "Reflection_0", "NdotL_0", "RdotV_0", "Reflection_2", "NdotL_2", "RdotV_2" })
  {
    EXPECT_NE(pd->GetArray(name), nullptr) << name;
  }
  for (const char* name :
    { "Reflection_1", "NdotL_1", "RdotV_1", "Reflection_3", "ViewReflection", "InvalidNormals" })
  {
    EXPECT_EQ(pd->GetArray(name), nullptr) << name << " must not exist";
  }
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_2"), 0), glm::dvec3(0, -kS, kS), 1e-15));

  filter->ComputeReflectionOff();
  filter->ComputeRdotVOff();
  pd = Execute(filter, input)->GetPointData();
  EXPECT_EQ(pd->GetArray("Reflection_0"), nullptr);
  EXPECT_EQ(pd->GetArray("RdotV_0"), nullptr);
  ASSERT_NE(pd->GetArray("NdotL_0"), nullptr);
  EXPECT_NEAR(pd->GetArray("NdotL_0")->GetTuple1(0), kS, 1e-15);

  off->SwitchOn(); // switching a light on adds its arrays
  pd = Execute(filter, input)->GetPointData();
  EXPECT_NE(pd->GetArray("NdotL_1"), nullptr);
}

TEST(ReflectionVectors, NonUnitNormalsAreNormalizedAndBadOnesGiveZero)
{
  const glm::dvec3 zero(0.0);
  auto input = MakePoints({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { kNaN, 0, 0 } },
    { { 0, 0, 7 }, zero, { kNaN, 0, 1 }, { 0, 0, 1 } });
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  filter->ComputeViewReflectionOn();
  filter->ReportInvalidOn();
  auto events = Watch(filter);
  vtkPointData* pd = Execute(filter, input)->GetPointData();
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 3);
  EXPECT_EQ(events->Warnings, 1);
  EXPECT_NE(events->LastMessage.find("3 points"), std::string::npos) << events->LastMessage;
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), 0), glm::dvec3(-kS, 0, kS), 1e-15));
  vtkDataArray* mask = pd->GetArray("InvalidNormals");
  ASSERT_NE(mask, nullptr);
  for (vtkIdType i = 0; i < 4; ++i)
  {
    EXPECT_EQ(mask->GetTuple1(i), i == 0 ? 0 : 1) << "point " << i;
    if (i == 0)
    {
      continue;
    }
    EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), i), zero, 0)) << "point " << i;
    EXPECT_TRUE(Near(Tuple3(pd->GetArray("ViewReflection"), i), zero, 0)) << "point " << i;
    EXPECT_EQ(pd->GetArray("NdotL_0")->GetTuple1(i), 0.0) << "point " << i;
    EXPECT_EQ(pd->GetArray("RdotV_0")->GetTuple1(i), 0.0) << "point " << i;
  }
}

TEST(ReflectionVectors, NormalsFromTheInputArraySelection)
{
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkNew<vtkFloatArray> other;
  other->SetName("MyNormals");
  other->SetNumberOfComponents(3);
  other->InsertNextTuple3(1, 0, 0);
  input->GetPointData()->AddArray(other);
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MyNormals");
  vtkPointData* pd = Execute(filter, input)->GetPointData();
  // n = x: r = 2 (l.n) n - l = (1/sqrt2)(2, 0, 0) - (1, 0, 1)/sqrt2 = (1, 0, -1)/sqrt2.
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), 0), glm::dvec3(kS, 0, -kS), 1e-7));
  EXPECT_EQ(pd->GetArray("Reflection_0")->GetDataType(), VTK_FLOAT);

  input->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkReflectionVectors> noNormals;
  noNormals->SetLights(Collection({ light }));
  auto events = Watch(noNormals);
  Execute(noNormals, input);
  EXPECT_EQ(events->Errors, 1);
  EXPECT_NE(events->LastMessage.find("no point normals"), std::string::npos) << events->LastMessage;
}

TEST(ReflectionVectors, InvalidLightGivesAnErrorAndNoArraysButKeepsTheInput)
{
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkNew<vtkFloatArray> keep;
  keep->SetName("Keep");
  keep->InsertNextValue(3);
  input->GetPointData()->AddArray(keep);
  vtkSmartPointer<vtkLight> good = Distant(0, 0, 1);
  vtkNew<vtkLight> spot;
  spot->PositionalOn();
  spot->SetConeAngle(-5);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ good, spot }));
  auto events = Watch(filter);
  vtkDataSet* out = Execute(filter, input);
  EXPECT_EQ(events->Errors, 1);
  EXPECT_NE(
    events->LastMessage.find("light 1 (spot): ConeAngle must be in (0, 90) degrees, got -5"),
    std::string::npos)
    << events->LastMessage;
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Reflection_0"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("NdotL_0"), nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("Keep"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Keep")->GetTuple1(0), 3);

  spot->SetConeAngle(30); // fixing the field fixes the output (MTime of the light is watched)
  out = Execute(filter, input);
  EXPECT_NE(out->GetPointData()->GetArray("Reflection_1"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("Keep"), nullptr);
  EXPECT_NE(out->GetPointData()->GetNormals(), nullptr);
}

TEST(ReflectionVectors, HeadlightAndEyeFromARenderer)
{
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkNew<vtkRenderer> renderer;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  renderer->AddLight(head);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetRenderer(renderer);
  vtkPointData* pd = Execute(filter, input)->GetPointData();
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), 0), glm::dvec3(-kS, 0, kS), 1e-15));
  EXPECT_NEAR(pd->GetArray("RdotV_0")->GetTuple1(0), 0.0, 1e-15) << "v = l is orthogonal to r";

  camera->SetPosition(-1, 0, 1); // moving the camera re-executes and moves the headlight
  pd = Execute(filter, input)->GetPointData();
  EXPECT_TRUE(Near(Tuple3(pd->GetArray("Reflection_0"), 0), glm::dvec3(kS, 0, kS), 1e-15));

  camera->ParallelProjectionOn(); // v = Position - FocalPoint for every point
  auto far = MakePoints({ { 100, 0, 0 } }, { { 0, 0, 1 } });
  pd = Execute(filter, far)->GetPointData();
  EXPECT_NEAR(pd->GetArray("RdotV_0")->GetTuple1(0), 0.0, 1e-15);
}

TEST(ReflectionVectors, CompositeInputProcessesEveryBlock)
{
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } }));
  blocks->SetBlock(1, MakePoints({ { 0, 0, 0 }, { 1, 1, 1 } }, { { 1, 0, 0 }, { 0, 0, 0 } }));
  vtkSmartPointer<vtkLight> light = Distant(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  filter->SetInputData(blocks);
  filter->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfBlocks(), 2u);
  auto* b0 = vtkDataSet::SafeDownCast(out->GetBlock(0));
  auto* b1 = vtkDataSet::SafeDownCast(out->GetBlock(1));
  ASSERT_NE(b0, nullptr);
  ASSERT_NE(b1, nullptr);
  EXPECT_TRUE(Near(Tuple3(b0->GetPointData()->GetArray("Reflection_0"), 0), { -kS, 0, kS }, 1e-15));
  EXPECT_TRUE(Near(Tuple3(b1->GetPointData()->GetArray("Reflection_0"), 0), { kS, 0, -kS }, 1e-15));
  EXPECT_EQ(filter->GetNumberOfInvalidPoints(), 1) << "summed over blocks";
  EXPECT_NE(blocks->GetBlock(0), out->GetBlock(0))
    << "blocks are copies: the input is not modified";
  EXPECT_EQ(vtkDataSet::SafeDownCast(blocks->GetBlock(0))->GetPointData()->GetArray("Reflection_0"),
    nullptr);
}

TEST(ReflectionVectors, ImageDataWithoutExplicitPoints)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 1, 1);
  image->SetSpacing(2, 1, 1);
  vtkNew<vtkFloatArray> n;
  n->SetNumberOfComponents(3);
  n->InsertNextTuple3(0, 0, 1);
  n->InsertNextTuple3(0, 0, 1);
  image->GetPointData()->SetNormals(n);
  vtkNew<vtkLight> light;
  light->PositionalOn();
  light->SetConeAngle(90);
  light->SetPosition(1, 0, 1);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ light }));
  vtkDataSet* out = Execute(filter, image);
  ASSERT_NE(vtkImageData::SafeDownCast(out), nullptr);
  EXPECT_TRUE(Near(Tuple3(out->GetPointData()->GetArray("Reflection_0"), 1), { kS, 0, kS }, 1e-7));
}

TEST(ReflectionVectors, ResultsAreIdenticalForEverySMPBackend)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(400);
  sphere->Update();
  vtkSmartPointer<vtkLight> a = Distant(1, 2, 3);
  vtkNew<vtkLight> b;
  b->PositionalOn();
  b->SetPosition(0.3, -2, 1);
  b->SetConeAngle(40);
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ a, b }));
  filter->SetEyePosition(0.5, 0.5, 4);
  filter->ComputeViewReflectionOn();
  auto events = Watch(filter);
  const std::string backend = vtkSMPTools::GetBackend();
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  vtkSmartPointer<vtkDataSet> sequential;
  sequential.TakeReference(Execute(filter, sphere->GetOutput())->NewInstance());
  sequential->DeepCopy(filter->GetOutput());
  EXPECT_GT(events->Progress, 2) << "progress is reported in chunks";
  ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  filter->Modified();
  vtkDataSet* threaded = Execute(filter, sphere->GetOutput());
  vtkSMPTools::SetBackend(backend.c_str());
  for (const char* name : { "Reflection_0",
         "NdotL_0",
         "RdotV_0",
         "Reflection_1",
         "NdotL_1",
         "RdotV_1",
         "ViewReflection" })
  {
    vtkDataArray* x = sequential->GetPointData()->GetArray(name);
    vtkDataArray* y = threaded->GetPointData()->GetArray(name);
    ASSERT_NE(x, nullptr) << name;
    ASSERT_NE(y, nullptr) << name;
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues());
    vtkIdType differ = 0;
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      differ += x->GetVariantValue(i).ToDouble() != y->GetVariantValue(i).ToDouble() ? 1 : 0;
    }
    EXPECT_EQ(differ, 0) << name;
  }
}

TEST(ReflectionVectors, HeadlightWithoutACameraUsesTheEyeFrame)
{
  // pvbatch has no camera for a filter: EyePosition/EyeFocalPoint/EyeViewUp
  // place the viewer, and a headlight sits at the eye.
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  vtkNew<vtkReflectionVectors> filter;
  filter->AddLight(headlight);
  filter->SetEyePosition(0, 3, 4);
  filter->SetEyeFocalPoint(0, 0, 0);
  vtkDataSet* out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  ASSERT_NE(out->GetPointData()->GetArray("NdotL_0"), nullptr);
  // The headlight shines from the eye towards the focal point: l = (0, 3, 4)/5.
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_0")->GetTuple1(0), 0.8, 1e-12);
  EXPECT_TRUE(Near(
    Tuple3(out->GetPointData()->GetArray("Reflection_0"), 0), glm::dvec3(0, -0.6, 0.8), 1e-12));
  // The eye moves, the headlight follows.
  filter->SetEyePosition(5, 0, 0);
  out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_0")->GetTuple1(0), 0.0, 1e-12);
  // A degenerate eye frame is an error, not NaN.
  filter->SetEyeFocalPoint(5, 0, 0);
  vtkSmartPointer<EventCounter> events = Watch(filter);
  out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  EXPECT_GE(events->Errors, 1);
  EXPECT_EQ(out->GetPointData()->GetArray("NdotL_0"), nullptr);
}

TEST(ReflectionVectors, AddLightAndRemoveAllLights)
{
  vtkNew<vtkReflectionVectors> filter;
  filter->AddLight(Distant(0, 0, 1));
  filter->AddLight(Distant(1, 0, 1));
  vtkDataSet* out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  EXPECT_NE(out->GetPointData()->GetArray("NdotL_1"), nullptr);
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_1")->GetTuple1(0), kS, 1e-12);
  filter->RemoveAllLights();
  out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  EXPECT_EQ(out->GetPointData()->GetArray("NdotL_0"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("Normals"), nullptr) << "input arrays are kept";
}

TEST(ReflectionVectors, ASelectionWithoutANameMeansTheActiveNormals)
{
  // ParaView sends an empty name while the input has no data yet.
  vtkNew<vtkReflectionVectors> filter;
  filter->AddLight(Distant(0, 0, 1));
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  vtkDataSet* out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  ASSERT_NE(out->GetPointData()->GetArray("NdotL_0"), nullptr);
  EXPECT_NEAR(out->GetPointData()->GetArray("NdotL_0")->GetTuple1(0), 1.0, 1e-12);
  // A name the input does not have is an error, not a silent default.
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "NoSuchArray");
  vtkSmartPointer<EventCounter> events = Watch(filter);
  out = Execute(filter, MakePoints({ glm::dvec3(0) }, { glm::dvec3(0, 0, 1) }));
  EXPECT_GE(events->Errors, 1);
  EXPECT_EQ(out->GetPointData()->GetArray("NdotL_0"), nullptr);
}

// The renderer holds the actor, whose mapper's input is the filter, which
// reads the renderer's lights and camera. vtkRenderer and vtkActor do not
// report their references to VTK's garbage collector, so if the filter held
// the renderer by a strong reference, neither would ever be deleted (and
// LeakSanitizer, in Scripts/sanitize.sh, reports the whole scene).
TEST(LightingAlgorithm, RendererActorMapperFilterCycleIsFreed)
{
  for (const bool shading : { false, true })
  {
    bool filterDeleted = false;
    bool rendererDeleted = false;
    {
      vtkSmartPointer<vtkLightingAlgorithm> filter;
      if (shading)
      {
        filter = vtkSmartPointer<vtkPhongShading>::New();
      }
      else
      {
        filter = vtkSmartPointer<vtkReflectionVectors>::New();
      }
      filter->SetInputData(MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } }));
      auto renderer = vtkSmartPointer<vtkRenderer>::New();
      renderer->AddLight(Distant(1, 0, 1));
      vtkNew<NullMapper> mapper;
      mapper->SetInputConnection(filter->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      renderer->AddActor(actor);
      filter->SetRenderer(renderer);
      ObserveDeletion(filter, &filterDeleted);
      ObserveDeletion(renderer, &rendererDeleted);

      mapper->Update(); // the filter executes with the renderer's light
      vtkPointData* pd = mapper->GetInput()->GetPointData();
      EXPECT_NE(pd->GetArray(shading ? "PhongColor" : "Reflection_0"), nullptr)
        << "the renderer's light was used";
      EXPECT_EQ(filter->GetRenderer(), renderer.Get());
    }
    EXPECT_TRUE(rendererDeleted) << (shading ? "vtkPhongShading" : "vtkReflectionVectors")
                                 << ": the renderer outlived its last external reference";
    EXPECT_TRUE(filterDeleted) << (shading ? "vtkPhongShading" : "vtkReflectionVectors")
                               << ": the filter outlived its last external reference";
  }
}

TEST(LightingAlgorithm, TheRendererIsNotKeptAlive)
{
  vtkNew<vtkReflectionVectors> filter;
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  {
    vtkNew<vtkRenderer> renderer;
    renderer->AddLight(Distant(1, 0, 1));
    filter->SetRenderer(renderer);
    EXPECT_NE(Execute(filter, input)->GetPointData()->GetArray("Reflection_0"), nullptr);
  }
  EXPECT_EQ(filter->GetRenderer(), nullptr) << "a deleted renderer is forgotten";
  auto events = Watch(filter);
  filter->Modified();
  vtkPointData* pd = Execute(filter, input)->GetPointData();
  EXPECT_EQ(pd->GetArray("Reflection_0"), nullptr) << "no renderer: no lights";
  EXPECT_EQ(events->Errors, 0);
}

TEST(ReflectionVectors, EnvironmentColorIsTheEnvironmentAlongViewReflection)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(10);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> input = sphere->GetOutput();
  // One bad normal, which must give black.
  input->GetPointData()->GetNormals()->SetTuple3(3, 0, 0, 0);
  const auto image = li::testing::MakeEnvironmentImage<vtkFloatArray>(12,
    6,
    1,
    3,
    [](vtkIdType t, int c) { return float(c == 0 ? t % 12 : (c == 1 ? t / 12 : 0.5)); });
  for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
  {
    vtkNew<vtkReflectionVectors> filter;
    filter->SetLights(Collection({ Distant(0, 0, 1) }));
    filter->SetEyePosition(1, 2, 4);
    filter->SetOutputPrecision(precision);
    filter->ComputeViewReflectionOn();
    filter->GenerateEnvironmentColorOn();
    filter->SetEnvironmentData(image);
    filter->SetEnvironmentUp(0, 0, 1);
    filter->SetEnvironmentRight(0, 1, 0);
    auto events = Watch(filter);
    vtkDataSet* out = Execute(filter, input);
    EXPECT_EQ(events->Errors, 0) << events->Messages;
    vtkDataArray* view = out->GetPointData()->GetArray("ViewReflection");
    vtkDataArray* color = out->GetPointData()->GetArray("EnvironmentColor");
    ASSERT_NE(view, nullptr);
    ASSERT_NE(color, nullptr);
    EXPECT_EQ(color->GetDataType(), VTK_FLOAT);
    EXPECT_EQ(color->GetNumberOfComponents(), 3);
    EXPECT_NE(out->GetPointData()->GetArray("Reflection_0"), nullptr) << "light arrays kept";
    EXPECT_NE(out->GetPointData()->GetNormals(), nullptr) << "input arrays kept";
    li::EnvironmentImage prepared;
    std::string error, warning;
    ASSERT_TRUE(li::vtk::EnvironmentFromImage(image, 0, prepared, error, warning)) << error;
    li::EnvironmentFrame<double> frame;
    frame.up = glm::dvec3(0, 0, 1);
    frame.right = glm::dvec3(0, 1, 0);
    double spread = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const glm::dvec3 e = li::SampleEnvironment(prepared, frame, Tuple3(view, i));
      EXPECT_TRUE(li::testing::EqualsAsFloat(color, i, e))
        << "point " << i << " precision " << precision;
      spread += glm::length(e - glm::dvec3(5.5, 2.5, 0.5));
    }
    EXPECT_EQ(Tuple3(color, 3), glm::dvec3(0)) << "bad normal";
    EXPECT_GT(spread, out->GetNumberOfPoints()) << "a constant colour would not test the lookup";
    // Without ViewReflection in the output: the same colours, no such array.
    vtkNew<vtkFloatArray> withView;
    withView->DeepCopy(color);
    filter->ComputeViewReflectionOff();
    out = Execute(filter, input);
    EXPECT_EQ(out->GetPointData()->GetArray("ViewReflection"), nullptr);
    vtkDataArray* alone = out->GetPointData()->GetArray("EnvironmentColor");
    ASSERT_NE(alone, nullptr);
    for (vtkIdType k = 0; k < withView->GetNumberOfValues(); ++k)
    {
      ASSERT_EQ(alone->GetComponent(k / 3, int(k % 3)), withView->GetValue(k)) << "value " << k;
    }
  }
}

TEST(ReflectionVectors, EnvironmentColorWithoutAnEnvironmentIsAnError)
{
  vtkNew<vtkReflectionVectors> filter;
  filter->SetLights(Collection({ Distant(0, 0, 1) }));
  filter->GenerateEnvironmentColorOn();
  auto events = Watch(filter);
  auto input = MakePoints({ { 0, 0, 0 } }, { { 0, 0, 1 } });
  vtkDataSet* out = Execute(filter, input);
  EXPECT_EQ(events->Errors, 1);
  EXPECT_NE(events->LastMessage.find("GenerateEnvironmentColor is on but there is no environment"),
    std::string::npos)
    << events->LastMessage;
  EXPECT_EQ(out->GetPointData()->GetArray("EnvironmentColor"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Reflection_0"), nullptr);
  EXPECT_NE(out->GetPointData()->GetNormals(), nullptr);
  // A bad environment: the error names it.
  filter->SetEnvironmentData(li::testing::MakeEnvironmentImage<vtkFloatArray>(
    2, 2, 2, 3, [](vtkIdType, int) { return 1.0; }));
  events = Watch(filter);
  out = Execute(filter, input);
  EXPECT_EQ(events->Errors, 1);
  EXPECT_NE(events->LastMessage.find("Invalid environment, no EnvironmentColor computed: the "
                                     "environment image (input port 1): the environment image is "
                                     "3-D (2 x 2 x 2 points)"),
    std::string::npos)
    << events->LastMessage;
  EXPECT_NE(out->GetPointData()->GetNormals(), nullptr);
  // Off: the environment is not read, whatever it is.
  filter->GenerateEnvironmentColorOff();
  events = Watch(filter);
  out = Execute(filter, input);
  EXPECT_EQ(events->Errors + events->Warnings, 0) << events->Messages;
  EXPECT_NE(out->GetPointData()->GetArray("Reflection_0"), nullptr);
}
