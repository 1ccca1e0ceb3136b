// SPDX-License-Identifier: BSD-3-Clause
// vtkSurfaceNormals in VTK pipelines: every property, against analytic normals
// and against vtkPolyDataNormals where the two should agree.
#include "FilterEvents.h"

#include "vtkSurfaceNormals.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnstructuredGrid.h"
#include "vtkStripper.h"
#include "vtkTessellatedBoxSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"

#include "BenchMeshes.h"
#include "BenchVtkMesh.h"
#include "Reference/ReferenceTopology.h"
#include "li/MeshTopology.h"
#include "li/SurfaceNormals.h"

#ifdef LI_HAVE_GHOST_CELLS_GENERATOR
#include "vtkGhostCellsGenerator.h"
#endif

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{
/// The region order of this VTK's vtkPolyDataNormals (li::RegionOrder), which
/// vtkSurfaceNormals follows: VTK 9.3's static cell links list a point's cells
/// in descending order (SplittingFollowsThisVtksCellLinks checks the rule).
li::RegionOrder VtkRegionOrder()
{
  return 100 * vtkVersion::GetVTKMajorVersion() + vtkVersion::GetVTKMinorVersion() >= 903
    ? li::RegionOrder::HighestCellFirst
    : li::RegionOrder::LowestCellFirst;
}

double DegreesBetween(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / M_PI;
}

glm::dvec3 Tuple(vtkDataArray* array, vtkIdType i)
{
  double t[3];
  array->GetTuple(i, t);
  return glm::dvec3(t[0], t[1], t[2]);
}

glm::dvec3 Point(vtkPolyData* mesh, vtkIdType i)
{
  double p[3];
  mesh->GetPoint(i, p);
  return glm::dvec3(p[0], p[1], p[2]);
}

/// Counts error, warning and progress events of an object.
using li::testing::EventCounter;
using li::testing::Watch;

vtkSmartPointer<vtkPolyData> Sphere(int theta = 64,
  int phi = 33,
  const glm::dvec3& center = glm::dvec3(0.0),
  double radius = 1.0,
  bool doublePoints = true)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(theta);
  source->SetPhiResolution(phi);
  source->SetCenter(center.x, center.y, center.z);
  source->SetRadius(radius);
  source->SetOutputPointsPrecision(
    doublePoints ? vtkAlgorithm::DOUBLE_PRECISION : vtkAlgorithm::SINGLE_PRECISION);
  source->Update();
  vtkSmartPointer<vtkPolyData> sphere = source->GetOutput();
  sphere->GetPointData()->SetNormals(nullptr);
  sphere->GetPointData()->RemoveArray("Normals");
  return sphere;
}

vtkSmartPointer<vtkPolyData> RunFilter(vtkSurfaceNormals* filter, vtkDataObject* input)
{
  filter->SetInputData(input);
  filter->Update();
  return vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
}

using Cells = std::vector<std::vector<vtkIdType>>;

Cells CellsOf(vtkCellArray* array)
{
  Cells cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < array->GetNumberOfCells(); ++c)
  {
    array->GetCellAtId(c, ids);
    cells.emplace_back(ids->begin(), ids->end());
  }
  return cells;
}

vtkSmartPointer<vtkCellArray> ToCellArray(const Cells& cells)
{
  auto array = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& c : cells)
  {
    array->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  return array;
}

/// Directed edges without their reverse, or used twice: 0 for a consistently
/// oriented closed manifold.
int InconsistentEdges(const Cells& cells)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const auto& c : cells)
  {
    for (std::size_t i = 0; i < c.size(); ++i)
    {
      ++directed[{ c[i], c[(i + 1) % c.size()] }];
    }
  }
  int bad = 0;
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({ edge.second, edge.first });
    bad += (count != 1 || reverse == directed.end() || reverse->second != 1) ? 1 : 0;
  }
  return bad;
}

/// The input with the polygons flagged by a fixed-seed coin reversed.
vtkSmartPointer<vtkPolyData> WithFlippedPolygons(vtkPolyData* mesh,
  unsigned seed,
  std::vector<bool>& flipped,
  bool all = false)
{
  Cells cells = CellsOf(mesh->GetPolys());
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  flipped.assign(cells.size(), false);
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    flipped[c] = all || coin(rng);
    if (flipped[c])
    {
      std::reverse(cells[c].begin(), cells[c].end());
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(mesh);
  out->SetPolys(ToCellArray(cells));
  return out;
}

/// Polydata from points and polygons (double points).
vtkSmartPointer<vtkPolyData> MakeMesh(const std::vector<glm::dvec3>& points, const Cells& polys)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p.x, p.y, p.z);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(pts);
  mesh->SetPolys(ToCellArray(polys));
  return mesh;
}

bool AllFinite(vtkDataArray* array)
{
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(array->GetComponent(i / 3, static_cast<int>(i % 3))))
    {
      return false;
    }
  }
  return true;
}

/// vtkCubeSource or vtkCylinderSource with shared points (vtkCleanPolyData),
/// optionally triangulated.
vtkSmartPointer<vtkPolyData> Merged(vtkAlgorithm* source, bool triangulate)
{
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  vtkAlgorithm* last = triangulate ? static_cast<vtkAlgorithm*>(triangles) : clean;
  last->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(last->GetOutputDataObject(0));
  mesh->GetPointData()->SetNormals(nullptr);
  mesh->GetPointData()->RemoveArray("Normals");
  return mesh;
}
} // namespace

TEST(SurfaceNormals, DefaultsAreAsDocumented)
{
  vtkNew<vtkSurfaceNormals> f;
  EXPECT_EQ(f->GetWeightingMode(), vtkSurfaceNormals::MAX);
  EXPECT_STREQ(f->GetWeightingModeAsString(), "max");
  EXPECT_TRUE(f->GetComputePointNormals());
  EXPECT_FALSE(f->GetComputeCellNormals());
  EXPECT_TRUE(f->GetSplitting());
  EXPECT_EQ(f->GetFeatureAngle(), 30.0);
  EXPECT_TRUE(f->GetConsistency());
  EXPECT_FALSE(f->GetAutoOrientNormals());
  EXPECT_FALSE(f->GetFlipNormals());
  EXPECT_TRUE(f->GetNonManifoldTraversal());
  EXPECT_EQ(f->GetOutputPrecision(), vtkAlgorithm::DEFAULT_PRECISION);
  EXPECT_FALSE(f->GetReportInvalid());
  EXPECT_EQ(f->GetNumberOfThreads(), 0);
  // The same defaults as vtkPolyDataNormals where both have the property.
  vtkNew<vtkPolyDataNormals> vtk;
  EXPECT_EQ(f->GetSplitting(), static_cast<bool>(vtk->GetSplitting()));
  EXPECT_EQ(f->GetFeatureAngle(), vtk->GetFeatureAngle());
  EXPECT_EQ(f->GetConsistency(), static_cast<bool>(vtk->GetConsistency()));
  EXPECT_EQ(f->GetNonManifoldTraversal(), static_cast<bool>(vtk->GetNonManifoldTraversal()));
  EXPECT_EQ(f->GetAutoOrientNormals(), static_cast<bool>(vtk->GetAutoOrientNormals()));
}

TEST(SurfaceNormals, EveryWeightingIsAccurateOnASphereAndMaxIsBest)
{
  const glm::dvec3 c(1, -2, 3);
  vtkSmartPointer<vtkPolyData> sphere = Sphere(64, 33, c, 2.5);
  double maxError[4] = { 0, 0, 0, 0 };
  for (int mode = vtkSurfaceNormals::UNIFORM; mode <= vtkSurfaceNormals::MAX; ++mode)
  {
    vtkNew<vtkSurfaceNormals> f;
    f->SetWeightingMode(mode);
    f->SplittingOff();
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    ASSERT_TRUE(out);
    EXPECT_EQ(events->Warnings + events->Errors, 0) << events->Messages;
    vtkDataArray* n = out->GetPointData()->GetNormals();
    ASSERT_TRUE(n);
    EXPECT_STREQ(n->GetName(), "Normals");
    ASSERT_EQ(n->GetNumberOfTuples(), sphere->GetNumberOfPoints());
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      maxError[mode] = std::max(maxError[mode], DegreesBetween(Tuple(n, i), Point(out, i) - c));
    }
  }
  for (int mode = 0; mode < 4; ++mode)
  {
    EXPECT_LT(maxError[mode], 1.0) << "mode " << mode;
  }
  EXPECT_LT(maxError[vtkSurfaceNormals::MAX], 1e-3);
  EXPECT_LT(maxError[vtkSurfaceNormals::MAX], 0.1 * maxError[vtkSurfaceNormals::UNIFORM])
    << "max " << maxError[3] << " uniform " << maxError[0];
}

TEST(SurfaceNormals, UniformWeightingMatchesVtkPolyDataNormals)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 13);
  vtkNew<vtkSurfaceNormals> f;
  f->SetWeightingModeToUniform();
  f->SplittingOff();
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SplittingOff();
  vtk->SetInputData(sphere);
  vtk->Update();
  vtkDataArray* ours = out->GetPointData()->GetNormals();
  vtkDataArray* theirs = vtk->GetOutput()->GetPointData()->GetNormals();
  ASSERT_EQ(ours->GetNumberOfTuples(), theirs->GetNumberOfTuples());
  for (vtkIdType i = 0; i < ours->GetNumberOfTuples(); ++i)
  {
    EXPECT_LT(DegreesBetween(Tuple(ours, i), Tuple(theirs, i)), 1e-4) << "point " << i;
  }
}

TEST(SurfaceNormals, OutputPrecisionChoosesTheArrayType)
{
  for (const bool doublePoints : { false, true })
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 9, glm::dvec3(0.0), 1.0, doublePoints);
    for (const int precision : { vtkAlgorithm::SINGLE_PRECISION,
           vtkAlgorithm::DOUBLE_PRECISION,
           vtkAlgorithm::DEFAULT_PRECISION })
    {
      vtkNew<vtkSurfaceNormals> f;
      f->SetOutputPrecision(precision);
      f->ComputeCellNormalsOn();
      vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
      const bool wantDouble = precision == vtkAlgorithm::DOUBLE_PRECISION ||
        (precision == vtkAlgorithm::DEFAULT_PRECISION && doublePoints);
      const int type = wantDouble ? VTK_DOUBLE : VTK_FLOAT;
      EXPECT_EQ(out->GetPointData()->GetNormals()->GetDataType(), type)
        << "double points " << doublePoints << " precision " << precision;
      EXPECT_EQ(out->GetCellData()->GetNormals()->GetDataType(), type);
      EXPECT_EQ(out->GetPoints()->GetDataType(), doublePoints ? VTK_DOUBLE : VTK_FLOAT);
    }
  }
}

TEST(SurfaceNormals, ComputePointAndCellNormalsSwitchTheirArrays)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 9);
  {
    vtkNew<vtkSurfaceNormals> f;
    f->ComputePointNormalsOff();
    f->ComputeCellNormalsOn();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr);
    EXPECT_EQ(
      out->GetNumberOfPoints(), sphere->GetNumberOfPoints()); // no splitting without point normals
    vtkDataArray* n = out->GetCellData()->GetNormals();
    ASSERT_TRUE(n);
    EXPECT_STREQ(n->GetName(), "Normals");
    ASSERT_EQ(n->GetNumberOfTuples(), out->GetNumberOfCells());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      out->GetCellPoints(c, ids);
      const glm::dvec3 a = Point(out, ids->GetId(0));
      const glm::dvec3 b = Point(out, ids->GetId(1));
      const glm::dvec3 d = Point(out, ids->GetId(2));
      const glm::dvec3 expected = glm::normalize(glm::cross(b - a, d - a));
      EXPECT_LT(DegreesBetween(Tuple(n, c), expected), 1e-6) << "cell " << c;
      EXPECT_NEAR(glm::length(Tuple(n, c)), 1.0, 1e-12);
      EXPECT_GT(glm::dot(Tuple(n, c), a), 0.0) << "outward, cell " << c;
    }
  }
  {
    vtkNew<vtkSurfaceNormals> f;
    f->ComputePointNormalsOff();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr);
    EXPECT_EQ(out->GetCellData()->GetNormals(), nullptr);
    EXPECT_EQ(out->GetPolys(), sphere->GetPolys()); // passed through untouched
  }
  {
    vtkNew<vtkSurfaceNormals> f;
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    EXPECT_TRUE(out->GetPointData()->GetNormals());
    EXPECT_EQ(out->GetCellData()->GetNormals(), nullptr);
  }
}

namespace
{
/// Runs both filters with splitting at 30 degrees and compares point count,
/// connectivity, point coordinates and normals.
void ExpectSameSplitAsVtk(vtkPolyData* mesh, int weighting, const std::string& what)
{
  vtkNew<vtkSurfaceNormals> f;
  f->SetWeightingMode(weighting);
  f->SetFeatureAngle(30);
  f->ComputeCellNormalsOn();
  vtkSmartPointer<vtkPolyData> ours = RunFilter(f, mesh);
  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SetFeatureAngle(30);
  vtk->ComputeCellNormalsOn();
  vtk->SetInputData(mesh);
  vtk->Update();
  vtkPolyData* theirs = vtk->GetOutput();
  ASSERT_GT(theirs->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << what << ": nothing split";
  ASSERT_EQ(ours->GetNumberOfPoints(), theirs->GetNumberOfPoints()) << what;
  EXPECT_EQ(f->GetNumberOfSplitPoints(), theirs->GetNumberOfPoints() - mesh->GetNumberOfPoints());
  EXPECT_EQ(CellsOf(ours->GetPolys()), CellsOf(theirs->GetPolys())) << what;
  vtkDataArray* n = ours->GetPointData()->GetNormals();
  vtkDataArray* m = theirs->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(Point(ours, i), Point(theirs, i)) << what << " point " << i;
    EXPECT_LT(DegreesBetween(Tuple(n, i), Tuple(m, i)), 1e-4)
      << what << " point " << i << " weighting " << weighting;
  }
  vtkDataArray* cn = ours->GetCellData()->GetNormals();
  vtkDataArray* cm = theirs->GetCellData()->GetNormals();
  for (vtkIdType c = 0; c < ours->GetNumberOfCells(); ++c)
  {
    EXPECT_LT(DegreesBetween(Tuple(cn, c), Tuple(cm, c)), 1e-4) << what << " cell " << c;
  }
}
} // namespace

TEST(SurfaceNormals, SplittingMatchesVtkPolyDataNormalsOnCubes)
{
  vtkNew<vtkCubeSource> cube;
  for (const bool triangulate : { false, true })
  {
    vtkSmartPointer<vtkPolyData> mesh = Merged(cube, triangulate);
    ASSERT_EQ(mesh->GetNumberOfPoints(), 8);
    for (const int weighting : { vtkSurfaceNormals::UNIFORM, vtkSurfaceNormals::MAX })
    {
      ExpectSameSplitAsVtk(mesh, weighting, triangulate ? "triangulated cube" : "quad cube");
    }
    vtkNew<vtkSurfaceNormals> f;
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(out->GetNumberOfPoints(), 24);
    // Split normals are the face normals: axis-aligned unit vectors.
    vtkDataArray* n = out->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      const glm::dvec3 v = Tuple(n, i);
      EXPECT_NEAR(std::abs(v.x) + std::abs(v.y) + std::abs(v.z), 1.0, 1e-6) << "point " << i;
    }
  }
}

TEST(SurfaceNormals, SplittingMatchesVtkPolyDataNormalsOnCylinders)
{
  for (const int resolution : { 6, 16 })
  {
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetResolution(resolution);
    for (const bool triangulate : { false, true })
    {
      vtkSmartPointer<vtkPolyData> mesh = Merged(cylinder, triangulate);
      for (const int weighting : { vtkSurfaceNormals::UNIFORM, vtkSurfaceNormals::AREA })
      {
        ExpectSameSplitAsVtk(mesh,
          weighting,
          "cylinder " + std::to_string(resolution) + (triangulate ? " triangulated" : " polygons"));
      }
    }
  }
}

TEST(SurfaceNormals, SplittingFollowsThisVtksCellLinks)
{
  // vtkPolyDataNormals meets a point's cells in the order of vtkPolyData's
  // links, and so numbers its split points; VtkRegionOrder() must name it.
  vtkNew<vtkCubeSource> cube;
  vtkSmartPointer<vtkPolyData> mesh = Merged(cube, false);
  mesh->BuildLinks();
  vtkNew<vtkIdList> cells;
  mesh->GetPointCells(0, cells);
  ASSERT_EQ(cells->GetNumberOfIds(), 3);
  const bool descending = cells->GetId(0) > cells->GetId(2);
  EXPECT_EQ(descending, VtkRegionOrder() == li::RegionOrder::HighestCellFirst)
    << "VTK " << vtkVersion::GetVTKVersion() << " lists point 0's cells " << cells->GetId(0) << ", "
    << cells->GetId(1) << ", " << cells->GetId(2);
  // The cell that keeps point 0 is the first of that list, in both filters.
  vtkNew<vtkSurfaceNormals> f;
  vtkSmartPointer<vtkPolyData> ours = RunFilter(f, mesh);
  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SetInputData(mesh);
  vtk->Update();
  for (vtkPolyData* out : { ours.Get(), vtk->GetOutput() })
  {
    vtkNew<vtkIdList> points;
    out->GetCellPoints(cells->GetId(0), points);
    EXPECT_NE(points->IsId(0), -1) << (out == ours ? "ours" : "vtkPolyDataNormals");
  }
}

TEST(SurfaceNormals, FeatureAngleDecidesWhatIsSharp)
{
  vtkNew<vtkCubeSource> cube;
  vtkSmartPointer<vtkPolyData> mesh = Merged(cube, false);
  vtkNew<vtkSurfaceNormals> f;
  f->SetFeatureAngle(91); // the cube's edges are 90 degrees
  EXPECT_EQ(RunFilter(f, mesh)->GetNumberOfPoints(), 8);
  f->SetFeatureAngle(89);
  EXPECT_EQ(RunFilter(f, mesh)->GetNumberOfPoints(), 24);
  f->SplittingOff();
  EXPECT_EQ(RunFilter(f, mesh)->GetNumberOfPoints(), 8);
  EXPECT_EQ(f->GetNumberOfSplitPoints(), 0);
}

TEST(SurfaceNormals, ConsistencyRepairsRandomlyFlippedFacesLikeVtk)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 13);
  {
    const li::PolygonTopology topology(static_cast<std::size_t>(sphere->GetNumberOfPoints()),
      li::PolygonCells{ { reinterpret_cast<const std::int64_t*>(
                            sphere->GetPolys()->GetOffsetsArray64()->GetPointer(0)),
                          static_cast<std::size_t>(sphere->GetPolys()->GetNumberOfCells() + 1) },
        { reinterpret_cast<const std::int64_t*>(
            sphere->GetPolys()->GetConnectivityArray64()->GetPointer(0)),
          static_cast<std::size_t>(sphere->GetPolys()->GetNumberOfConnectivityIds()) } });
    ASSERT_EQ(topology.CountEdges().boundary, 0u) << "the test sphere must be closed";
  }
  for (unsigned seed = 1; seed <= 5; ++seed)
  {
    std::vector<bool> flipped;
    vtkSmartPointer<vtkPolyData> scrambled = WithFlippedPolygons(sphere, seed, flipped);
    ASSERT_GT(InconsistentEdges(CellsOf(scrambled->GetPolys())), 0);
    vtkNew<vtkSurfaceNormals> f;
    f->SplittingOff();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, scrambled);
    const Cells cells = CellsOf(out->GetPolys());
    EXPECT_EQ(InconsistentEdges(cells), 0) << "seed " << seed;
    // The first polygon keeps its orientation, so the normals point outward
    // exactly when it was not flipped.
    const double sign = flipped[0] ? -1.0 : 1.0;
    vtkDataArray* n = out->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      EXPECT_LT(DegreesBetween(sign * Tuple(n, i), Point(out, i)), 1.0) << "seed " << seed;
    }
    // Same traversal as vtkPolyDataNormals: the same polygons reversed.
    vtkNew<vtkPolyDataNormals> vtk;
    vtk->SplittingOff();
    vtk->SetInputData(scrambled);
    vtk->Update();
    EXPECT_EQ(cells, CellsOf(vtk->GetOutput()->GetPolys())) << "seed " << seed;
    // Consistency off: the scrambled order is kept.
    f->ConsistencyOff();
    EXPECT_EQ(CellsOf(RunFilter(f, scrambled)->GetPolys()), CellsOf(scrambled->GetPolys()));
    EXPECT_EQ(f->GetNumberOfReversedCells(), 0);
  }
}

TEST(SurfaceNormals, AutoOrientPointsOutwardOnAnInsideOutSphere)
{
  const glm::dvec3 c(5, -3, 2);
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 13, c, 0.5);
  std::vector<bool> flipped;
  for (const bool all : { true, false })
  {
    vtkSmartPointer<vtkPolyData> inside = WithFlippedPolygons(sphere, 7, flipped, all);
    for (const bool flip : { false, true })
    {
      vtkNew<vtkSurfaceNormals> f;
      f->SplittingOff();
      f->AutoOrientNormalsOn();
      f->SetFlipNormals(flip);
      f->ComputeCellNormalsOn();
      vtkSmartPointer<vtkPolyData> out = RunFilter(f, inside);
      vtkDataArray* n = out->GetPointData()->GetNormals();
      const double sign = flip ? -1.0 : 1.0;
      for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
      {
        ASSERT_LT(DegreesBetween(sign * Tuple(n, i), Point(out, i) - c), 1.0)
          << "all flipped " << all << " FlipNormals " << flip << " point " << i;
      }
      vtkDataArray* cn = out->GetCellData()->GetNormals();
      vtkNew<vtkIdList> ids;
      for (vtkIdType k = 0; k < cn->GetNumberOfTuples(); ++k)
      {
        out->GetCellPoints(k, ids);
        ASSERT_GT(sign * glm::dot(Tuple(cn, k), Point(out, ids->GetId(0)) - c), 0.0)
          << "cell " << k;
      }
    }
  }
  // Without AutoOrient, the all-flipped sphere stays inside out.
  vtkSmartPointer<vtkPolyData> inside = WithFlippedPolygons(sphere, 7, flipped, true);
  vtkNew<vtkSurfaceNormals> f;
  f->SplittingOff();
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, inside);
  EXPECT_LT(glm::dot(Tuple(out->GetPointData()->GetNormals(), 0), Point(out, 0) - c), 0.0);
}

TEST(SurfaceNormals, AutoOrientKeepsALoneOpenTriangleWhereVtkFlipsIt)
{
  // Normal +x: vtkPolyDataNormals' left-most-cell rule makes it face -x.
  vtkSmartPointer<vtkPolyData> triangle =
    MakeMesh({ { 0, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, { { 0, 1, 2 } });
  vtkNew<vtkSurfaceNormals> f;
  f->AutoOrientNormalsOn();
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, triangle);
  EXPECT_EQ(f->GetNumberOfReversedCells(), 0);
  EXPECT_EQ(Tuple(out->GetPointData()->GetNormals(), 0), glm::dvec3(1, 0, 0));
  EXPECT_EQ(CellsOf(out->GetPolys()), (Cells{ { 0, 1, 2 } }));

  vtkNew<vtkPolyDataNormals> vtk;
  vtk->AutoOrientNormalsOn();
  vtk->SetInputData(triangle);
  vtk->Update();
  EXPECT_LT(Tuple(vtk->GetOutput()->GetPointData()->GetNormals(), 0).x, -0.99)
    << "vtkPolyDataNormals no longer flips a lone +x triangle: update the documentation";
}

TEST(SurfaceNormals, FlipNormalsReversesPointAndCellNormals)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 9);
  for (const bool consistency : { true, false })
  {
    vtkNew<vtkSurfaceNormals> plain;
    plain->SplittingOff();
    plain->ComputeCellNormalsOn();
    plain->SetConsistency(consistency);
    vtkSmartPointer<vtkPolyData> a = RunFilter(plain, sphere);
    vtkNew<vtkSurfaceNormals> flipped;
    flipped->SplittingOff();
    flipped->ComputeCellNormalsOn();
    flipped->SetConsistency(consistency);
    flipped->FlipNormalsOn();
    vtkSmartPointer<vtkPolyData> b = RunFilter(flipped, sphere);
    EXPECT_EQ(flipped->GetNumberOfReversedCells(), sphere->GetNumberOfPolys());
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
    {
      EXPECT_LT(DegreesBetween(-Tuple(a->GetPointData()->GetNormals(), i),
                  Tuple(b->GetPointData()->GetNormals(), i)),
        1e-9)
        << "consistency " << consistency << " point " << i;
    }
    for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
    {
      EXPECT_LT(DegreesBetween(-Tuple(a->GetCellData()->GetNormals(), c),
                  Tuple(b->GetCellData()->GetNormals(), c)),
        1e-9)
        << "consistency " << consistency << " cell " << c;
    }
  }
}

TEST(SurfaceNormals, NonManifoldTraversalControlsOrientationAcrossFins)
{
  // Three triangles on the edge {0, 1}; the second runs it the same way as the
  // first (inconsistent).
  vtkSmartPointer<vtkPolyData> fins =
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0.1 }, { 0.5, 0, 1 } },
      { { 0, 1, 2 }, { 0, 1, 3 }, { 1, 0, 4 } });
  vtkNew<vtkSurfaceNormals> f;
  f->SplittingOff();
  RunFilter(f, fins);
  EXPECT_EQ(f->GetNumberOfReversedCells(), 1);
  f->NonManifoldTraversalOff();
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, fins);
  EXPECT_EQ(f->GetNumberOfReversedCells(), 0);
  EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(fins->GetPolys()));
}

TEST(SurfaceNormals, ReportInvalidFlagsDegenerateCellsAndLonePoints)
{
  // A good triangle, a triangle with a repeated id, one with a NaN point, and
  // point 4 used by nothing.
  const double nan = std::nan("");
  vtkSmartPointer<vtkPolyData> mesh =
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { nan, 0, 0 }, { 5, 5, 5 } },
      { { 0, 1, 2 }, { 0, 1, 1 }, { 1, 3, 2 } });
  for (const bool report : { true, false })
  {
    vtkNew<vtkSurfaceNormals> f;
    f->ComputeCellNormalsOn();
    f->SetReportInvalid(report);
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(f->GetNumberOfDegenerateCells(), 2);
    EXPECT_EQ(events->Errors, 0);
    EXPECT_EQ(events->Warnings, 2) << events->Messages;
    EXPECT_NE(events->Messages.find("2 of 3 polygons are degenerate"), std::string::npos)
      << events->Messages;
    EXPECT_NE(events->Messages.find("have no normal"), std::string::npos) << events->Messages;
    vtkDataArray* n = out->GetPointData()->GetNormals();
    EXPECT_TRUE(AllFinite(n));
    EXPECT_TRUE(AllFinite(out->GetCellData()->GetNormals()));
    auto* pointMask =
      vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("InvalidNormals"));
    auto* cellMask =
      vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("InvalidNormals"));
    if (!report)
    {
      EXPECT_EQ(pointMask, nullptr);
      EXPECT_EQ(cellMask, nullptr);
      continue;
    }
    ASSERT_TRUE(pointMask);
    ASSERT_TRUE(cellMask);
    // Splitting may add points; map each back through its coordinates' id.
    ASSERT_EQ(cellMask->GetNumberOfTuples(), 3);
    EXPECT_EQ(cellMask->GetValue(0), 0);
    EXPECT_EQ(cellMask->GetValue(1), 1);
    EXPECT_EQ(cellMask->GetValue(2), 1);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const bool noNormal = glm::length(Tuple(n, i)) == 0.0;
      EXPECT_EQ(pointMask->GetValue(i), noNormal ? 1 : 0) << "point " << i;
    }
    EXPECT_EQ(pointMask->GetValue(4), 1);
    EXPECT_EQ(pointMask->GetValue(3), 1);
    EXPECT_EQ(pointMask->GetValue(0), 0);
    EXPECT_EQ(f->GetNumberOfPointsWithoutNormal(), 2);
  }
}

TEST(SurfaceNormals, EveryInputArrayIsKeptAndSplitPointsCopyTheirOriginal)
{
  vtkNew<vtkCubeSource> cube;
  vtkSmartPointer<vtkPolyData> mesh = Merged(cube, true);
  vtkNew<vtkDoubleArray> pointId;
  pointId->SetName("PointId");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    pointId->InsertNextValue(static_cast<double>(i));
  }
  mesh->GetPointData()->AddArray(pointId);
  vtkNew<vtkIntArray> cellId;
  cellId->SetName("CellId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellId->InsertNextValue(static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(cellId);
  vtkNew<vtkIntArray> meta;
  meta->SetName("Meta");
  meta->InsertNextValue(42);
  mesh->GetFieldData()->AddArray(meta);
  const int pointArrays = mesh->GetPointData()->GetNumberOfArrays();

  vtkNew<vtkSurfaceNormals> f;
  f->ComputeCellNormalsOn();
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
  ASSERT_EQ(out->GetNumberOfPoints(), 24);
  EXPECT_EQ(out->GetPointData()->GetNumberOfArrays(), pointArrays + 1);
  EXPECT_TRUE(out->GetPointData()->GetTCoords()); // vtkCubeSource's texture coordinates
  vtkDataArray* ids = out->GetPointData()->GetArray("PointId");
  ASSERT_TRUE(ids);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const auto original = static_cast<vtkIdType>(ids->GetTuple1(i));
    EXPECT_EQ(Point(out, i), Point(mesh, original)) << "point " << i;
    if (i < mesh->GetNumberOfPoints())
    {
      EXPECT_EQ(original, i);
    }
  }
  vtkDataArray* cells = out->GetCellData()->GetArray("CellId");
  ASSERT_TRUE(cells);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(cells->GetTuple1(c), static_cast<double>(c));
  }
  ASSERT_TRUE(out->GetFieldData()->GetArray("Meta"));
  EXPECT_EQ(out->GetFieldData()->GetArray("Meta")->GetTuple1(0), 42);
}

TEST(SurfaceNormals, VerticesLinesAndStripsWithTheirCellData)
{
  // A sphere as triangle strips, plus one vertex and one line.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 9);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(sphere);
  stripper->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(stripper->GetOutput());
  ASSERT_GT(mesh->GetNumberOfStrips(), 0);
  ASSERT_EQ(mesh->GetNumberOfPolys(), 0);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 0 });
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1, 2 });
  mesh->SetVerts(verts);
  mesh->SetLines(lines);
  // One ordinary polygon too, apart from the sphere, facing +x.
  const vtkIdType spherePoints = mesh->GetNumberOfPoints();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->DeepCopy(mesh->GetPoints());
  const vtkIdType q0 = points->InsertNextPoint(5, 0, 0);
  const vtkIdType q1 = points->InsertNextPoint(5, 1, 0);
  const vtkIdType q2 = points->InsertNextPoint(5, 0, 1);
  mesh->SetPoints(points);
  mesh->GetPointData()->Initialize();
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({ q0, q1, q2 });
  mesh->SetPolys(polys);
  const vtkIdType numStrips = mesh->GetNumberOfStrips();
  vtkNew<vtkIntArray> cellId;
  cellId->SetName("CellId");
  for (vtkIdType c = 0; c < 3 + numStrips; ++c)
  {
    cellId->InsertNextValue(static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(cellId);

  vtkNew<vtkSurfaceNormals> f;
  f->SplittingOff();
  f->ComputeCellNormalsOn();
  auto events = Watch(f);
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
  EXPECT_EQ(events->Warnings, 0) << events->Messages;
  EXPECT_EQ(out->GetNumberOfStrips(), 0);
  EXPECT_EQ(out->GetVerts(), mesh->GetVerts());
  EXPECT_EQ(out->GetLines(), mesh->GetLines());
  EXPECT_EQ(out->GetNumberOfPolys(), 1 + sphere->GetNumberOfPolys());
  // Cell data: the vertex, the line, the polygon, then each strip's id once
  // per triangle, in order.
  vtkDataArray* ids = out->GetCellData()->GetArray("CellId");
  ASSERT_EQ(ids->GetNumberOfTuples(), out->GetNumberOfCells());
  EXPECT_EQ(ids->GetTuple1(0), 0);
  EXPECT_EQ(ids->GetTuple1(1), 1);
  EXPECT_EQ(ids->GetTuple1(2), 2);
  vtkNew<vtkIdList> stripPoints;
  vtkIdType k = 3;
  for (vtkIdType s = 0; s < numStrips; ++s)
  {
    mesh->GetStrips()->GetCellAtId(s, stripPoints);
    for (vtkIdType t = 0; t + 2 < stripPoints->GetNumberOfIds(); ++t, ++k)
    {
      ASSERT_EQ(ids->GetTuple1(k), 3 + s) << "output cell " << k;
    }
  }
  EXPECT_EQ(k, out->GetNumberOfCells());
  // Cell normals: zero for the vertex and the line, outward for the surface.
  vtkDataArray* cn = out->GetCellData()->GetNormals();
  EXPECT_EQ(Tuple(cn, 0), glm::dvec3(0.0));
  EXPECT_EQ(Tuple(cn, 1), glm::dvec3(0.0));
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 2; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, cellPoints);
    EXPECT_GT(glm::dot(Tuple(cn, c), Point(out, cellPoints->GetId(0))), 0.5) << "cell " << c;
  }
  // Point normals: outward on the sphere, +x on the extra triangle.
  vtkDataArray* n = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < spherePoints; ++i)
  {
    EXPECT_LT(DegreesBetween(Tuple(n, i), Point(out, i)), 2.0) << "point " << i;
  }
  for (const vtkIdType q : { q0, q1, q2 })
  {
    EXPECT_LT(DegreesBetween(Tuple(n, q), glm::dvec3(1, 0, 0)), 1e-9);
  }
}

TEST(SurfaceNormals, EmptyAndLinesOnlyInputsWarnAndGiveNoNaN)
{
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkSurfaceNormals> f;
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, empty);
    ASSERT_TRUE(out);
    EXPECT_EQ(out->GetNumberOfPoints(), 0);
    EXPECT_EQ(events->Errors, 0);
    EXPECT_EQ(events->Warnings, 1);
    EXPECT_NE(events->Messages.find("empty"), std::string::npos) << events->Messages;
  }
  {
    // An empty piece of several is normal (a reader gives another process
    // everything): no warning.
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkSurfaceNormals> f;
    auto events = Watch(f);
    f->SetInputData(empty);
    f->UpdatePiece(1, 2, 0);
    EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(events->Errors, 0) << events->Messages;
    EXPECT_EQ(events->Warnings, 0) << events->Messages;
  }
  {
    auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 } }, {});
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell({ 0, 1, 2 });
    mesh->SetLines(lines);
    vtkNew<vtkSurfaceNormals> f;
    f->ComputeCellNormalsOn();
    f->ReportInvalidOn();
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(events->Errors, 0);
    EXPECT_EQ(events->Warnings, 1) << events->Messages;
    EXPECT_NE(events->Messages.find("no polygons"), std::string::npos) << events->Messages;
    EXPECT_EQ(out->GetNumberOfLines(), 1);
    vtkDataArray* n = out->GetPointData()->GetNormals();
    ASSERT_TRUE(n);
    ASSERT_EQ(n->GetNumberOfTuples(), 3);
    EXPECT_TRUE(AllFinite(n));
    for (vtkIdType i = 0; i < 3; ++i)
    {
      EXPECT_EQ(Tuple(n, i), glm::dvec3(0.0));
      EXPECT_EQ(out->GetPointData()->GetArray("InvalidNormals")->GetTuple1(i), 1);
    }
    ASSERT_EQ(out->GetCellData()->GetNormals()->GetNumberOfTuples(), 1);
  }
}

TEST(SurfaceNormals, CompositeInputOfTwoSpheres)
{
  vtkSmartPointer<vtkPolyData> a = Sphere(16, 9, glm::dvec3(0, 0, 0), 1.0);
  vtkSmartPointer<vtkPolyData> b = Sphere(24, 13, glm::dvec3(3, 0, 0), 0.5);
  vtkNew<vtkMultiBlockDataSet> inner;
  inner->SetNumberOfBlocks(2);
  inner->SetBlock(0, b);
  vtkNew<vtkImageData> image; // not polydata: passed through with a warning
  image->SetDimensions(2, 2, 2);
  inner->SetBlock(1, image);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, a);
  blocks->SetBlock(1, inner);

  vtkNew<vtkSurfaceNormals> f;
  f->SplittingOff();
  auto events = Watch(f);
  f->SetInputData(blocks);
  f->Update();
  EXPECT_EQ(events->Errors, 0);
  EXPECT_EQ(events->Warnings, 1) << events->Messages;
  auto* out = vtkMultiBlockDataSet::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_TRUE(out);
  auto* outA = vtkPolyData::SafeDownCast(out->GetBlock(0));
  auto* outInner = vtkMultiBlockDataSet::SafeDownCast(out->GetBlock(1));
  ASSERT_TRUE(outA);
  ASSERT_TRUE(outInner);
  auto* outB = vtkPolyData::SafeDownCast(outInner->GetBlock(0));
  ASSERT_TRUE(outB);
  EXPECT_TRUE(vtkImageData::SafeDownCast(outInner->GetBlock(1)));
  const std::pair<vtkPolyData*, vtkPolyData*> pairs[2] = { { a, outA }, { b, outB } };
  for (const auto& [in, result] : pairs)
  {
    vtkNew<vtkSurfaceNormals> single;
    single->SplittingOff();
    vtkSmartPointer<vtkPolyData> expected = RunFilter(single, in);
    vtkDataArray* n = result->GetPointData()->GetNormals();
    ASSERT_TRUE(n);
    vtkDataArray* m = expected->GetPointData()->GetNormals();
    ASSERT_EQ(n->GetNumberOfTuples(), m->GetNumberOfTuples());
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      ASSERT_EQ(Tuple(n, i), Tuple(m, i)) << "point " << i;
    }
  }
  EXPECT_GT(events->ProgressValues.size(), 4u);
  EXPECT_EQ(events->ProgressValues.back(), 1.0);
}

namespace
{
/// Piece of a mesh: the cells with the given owner plus, with ghosts, every
/// cell sharing a point with them (one ghost level), marked in vtkGhostType.
/// Point data "OriginalId" maps back to the whole mesh.
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* mesh,
  const std::vector<int>& owner,
  int piece,
  bool ghosts)
{
  const Cells cells = CellsOf(mesh->GetPolys());
  std::vector<char> ownedPoint(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    if (owner[c] == piece)
    {
      for (const vtkIdType p : cells[c])
      {
        ownedPoint[p] = 1;
      }
    }
  }
  std::vector<vtkIdType> newId(ownedPoint.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> originalId;
  originalId->SetName("OriginalId");
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  Cells pieceCells;
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    bool touches = false;
    for (const vtkIdType p : cells[c])
    {
      touches = touches || ownedPoint[p];
    }
    if (owner[c] != piece && !(ghosts && touches))
    {
      continue;
    }
    std::vector<vtkIdType> ids;
    for (const vtkIdType p : cells[c])
    {
      if (newId[p] < 0)
      {
        newId[p] = points->InsertNextPoint(mesh->GetPoint(p));
        originalId->InsertNextValue(p);
        pointGhosts->InsertNextValue(ownedPoint[p] ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
      }
      ids.push_back(newId[p]);
    }
    pieceCells.push_back(ids);
    cellGhosts->InsertNextValue(owner[c] == piece ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(ToCellArray(pieceCells));
  out->GetPointData()->AddArray(originalId);
  if (ghosts)
  {
    out->GetPointData()->AddArray(pointGhosts);
    out->GetCellData()->AddArray(cellGhosts);
  }
  return out;
}
} // namespace

TEST(SurfaceNormals, GhostCellsGiveEachPieceTheWholeMeshsNormals)
{
  // A jittered sphere (irregular faces, so that a missing face is visible),
  // cut into two pieces by the sign of each triangle's centroid's z.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(48, 25);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    glm::dvec3 p = Point(sphere, i);
    p += glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
    sphere->GetPoints()->SetPoint(i, p.x, p.y, p.z);
  }
  const Cells cells = CellsOf(sphere->GetPolys());
  std::vector<int> owner;
  for (const auto& c : cells)
  {
    double z = 0;
    for (const vtkIdType p : c)
    {
      z += Point(sphere, p).z;
    }
    owner.push_back(z > 0.1 ? 0 : 1);
  }
  for (const int weighting : { vtkSurfaceNormals::UNIFORM,
         vtkSurfaceNormals::AREA,
         vtkSurfaceNormals::ANGLE,
         vtkSurfaceNormals::MAX })
  {
    const auto normals = [weighting](vtkPolyData* mesh)
    {
      vtkNew<vtkSurfaceNormals> f;
      f->SetWeightingMode(weighting);
      f->SplittingOff();
      f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
      f->SetInputData(mesh);
      f->Update();
      auto out = vtkSmartPointer<vtkPolyData>::New();
      out->ShallowCopy(f->GetOutput());
      return out;
    };
    vtkSmartPointer<vtkPolyData> whole = normals(sphere);
    vtkDataArray* wholeNormals = whole->GetPointData()->GetNormals();
    for (int piece = 0; piece < 2; ++piece)
    {
      double seamError = 0.0;
      vtkIdType checked = 0;
      for (const bool ghosts : { true, false })
      {
        vtkSmartPointer<vtkPolyData> part = normals(Piece(sphere, owner, piece, ghosts));
        vtkDataArray* n = part->GetPointData()->GetNormals();
        vtkDataArray* ids = part->GetPointData()->GetArray("OriginalId");
        vtkDataArray* ghostType =
          part->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
        ASSERT_EQ(ghostType != nullptr, ghosts) << "vtkGhostType is passed through";
        EXPECT_EQ(
          part->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()) != nullptr, ghosts);
        for (vtkIdType i = 0; i < part->GetNumberOfPoints(); ++i)
        {
          if (ghosts && ghostType->GetTuple1(i) != 0)
          {
            continue;
          }
          const auto original = static_cast<vtkIdType>(ids->GetTuple1(i));
          if (ghosts)
          {
            // Bit-identical: same faces, same accumulation order.
            ASSERT_EQ(Tuple(n, i), Tuple(wholeNormals, original))
              << "weighting " << weighting << " piece " << piece << " point " << i;
            ++checked;
          }
          else
          {
            seamError =
              std::max(seamError, DegreesBetween(Tuple(n, i), Tuple(wholeNormals, original)));
          }
        }
      }
      EXPECT_GT(checked, 100);
      EXPECT_GT(seamError, 0.5) << "without ghost cells the seam must differ; weighting "
                                << weighting;
    }
  }
}

TEST(SurfaceNormals, AsksForOneGhostLevelWhenThePipelineIsPartitioned)
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkSurfaceNormals> f;
  f->SetInputConnection(source->GetOutputPort());
  using SDDP = vtkStreamingDemandDrivenPipeline;
  f->UpdatePiece(0, 2, 0);
  EXPECT_EQ(f->GetInputInformation(0, 0)->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()), 1);
  f->UpdatePiece(1, 4, 2);
  EXPECT_EQ(f->GetInputInformation(0, 0)->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()), 3);
  f->UpdatePiece(0, 1, 0);
  EXPECT_EQ(f->GetInputInformation(0, 0)->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()), 0);
}

TEST(SurfaceNormals, WarnsWhenPiecesWithoutGhostCellsHaveNoControllerToMatchSeams)
{
  // vtkSphereSource makes pieces without ghost cells; with no controller of
  // more than one process the seams cannot be exchanged: one warning, which
  // says what to add. SeamExchange off: the user asked for pieces alone.
  for (const bool exchange : { true, false })
  {
    vtkNew<vtkSphereSource> source;
    vtkNew<vtkSurfaceNormals> f;
    f->SetController(nullptr);
    f->SetSeamExchange(exchange);
    f->SetInputConnection(source->GetOutputPort());
    auto events = li::testing::Watch(f);
    f->UpdatePiece(0, 2, 0);
    EXPECT_EQ(events->Warnings, exchange ? 1 : 0) << events->Messages;
    if (exchange)
    {
      EXPECT_NE(events->Messages.find("Ghost Cells Generator"), std::string::npos)
        << events->Messages;
    }
    EXPECT_EQ(f->GetLastExchangeBytes(), 0);
    EXPECT_EQ(f->GetNumberOfExchanges(), 0);
    // One piece: nothing to match, no warning.
    f->UpdatePiece(0, 1, 0);
    EXPECT_EQ(events->Warnings, exchange ? 1 : 0) << events->Messages;
  }
}

TEST(SurfaceNormals, ThreadCountDoesNotChangeABit)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(64, 33);
  vtkSmartPointer<vtkPolyData> reference;
  for (const int threads : { 1, 2, 3, 0 })
  {
    vtkNew<vtkSurfaceNormals> f;
    f->SetNumberOfThreads(threads);
    f->ComputeCellNormalsOn();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    if (!reference)
    {
      reference = vtkSmartPointer<vtkPolyData>::New();
      reference->DeepCopy(out);
      continue;
    }
    for (const bool cellData : { false, true })
    {
      vtkDataArray* a =
        cellData ? out->GetCellData()->GetNormals() : out->GetPointData()->GetNormals();
      vtkDataArray* b =
        cellData ? reference->GetCellData()->GetNormals() : reference->GetPointData()->GetNormals();
      ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        ASSERT_EQ(Tuple(a, i), Tuple(b, i)) << "threads " << threads << " tuple " << i;
      }
    }
  }
}

namespace
{
class AbortOnProgress : public vtkCommand
{
public:
  static AbortOnProgress* New() { return new AbortOnProgress; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    ++this->Calls;
  }
  int Calls = 0;
};
} // namespace

TEST(SurfaceNormals, ReportsProgressAndHonoursAbort)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(32, 17);
  {
    vtkNew<vtkSurfaceNormals> f;
    auto events = Watch(f);
    RunFilter(f, sphere);
    ASSERT_GE(events->ProgressValues.size(), 4u);
    for (std::size_t i = 1; i < events->ProgressValues.size(); ++i)
    {
      EXPECT_GE(events->ProgressValues[i], events->ProgressValues[i - 1]);
    }
    EXPECT_EQ(events->ProgressValues.back(), 1.0);
  }
  {
    vtkNew<vtkSurfaceNormals> f;
    vtkNew<AbortOnProgress> abort;
    f->AddObserver(vtkCommand::ProgressEvent, abort);
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    EXPECT_GE(abort->Calls, 1);
    EXPECT_EQ(events->Errors, 0) << events->Messages;
    ASSERT_TRUE(out);
    EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr) << "aborted before the point normals";
  }
}

TEST(SurfaceNormals, DocumentedDifferencesFromVtkPolyDataNormals)
{
  // Each block asserts what vtkPolyDataNormals (VTK 9.1 to 9.3) does and what
  // we do instead; a failure on the VTK side means the documentation needs an
  // update.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 9);
  {
    // 1. FlipNormals without Consistency: VTK negates the point normals only,
    //    its cell normals still point outward. Ours re-winds the polygons, so
    //    point normals, cell normals and winding agree.
    vtkNew<vtkPolyDataNormals> vtk;
    vtk->SplittingOff();
    vtk->ConsistencyOff();
    vtk->FlipNormalsOn();
    vtk->ComputeCellNormalsOn();
    vtk->SetInputData(sphere);
    vtk->Update();
    vtkNew<vtkSurfaceNormals> f;
    f->SplittingOff();
    f->ConsistencyOff();
    f->FlipNormalsOn();
    f->ComputeCellNormalsOn();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, sphere);
    const glm::dvec3 p = Point(sphere, 0);
    EXPECT_LT(glm::dot(Tuple(vtk->GetOutput()->GetPointData()->GetNormals(), 0), p), 0.0);
    EXPECT_GT(glm::dot(Tuple(vtk->GetOutput()->GetCellData()->GetNormals(), 0), p), 0.0);
    EXPECT_LT(glm::dot(Tuple(out->GetPointData()->GetNormals(), 0), p), 0.0);
    EXPECT_LT(glm::dot(Tuple(out->GetCellData()->GetNormals(), 0), p), 0.0);
  }
  {
    // 2. A degenerate polygon: VTK splits its points off (new points without
    //    a normal); ours keeps them.
    vtkSmartPointer<vtkPolyData> mesh =
      MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } },
        { { 0, 1, 2 }, { 2, 1, 3 }, { 1, 1, 3 } });
    vtkNew<vtkPolyDataNormals> vtk;
    vtk->SetInputData(mesh);
    vtk->Update();
    vtkNew<vtkSurfaceNormals> f;
    auto events = Watch(f);
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(events->Warnings, 1) << events->Messages; // the degenerate polygon
    EXPECT_EQ(vtk->GetOutput()->GetNumberOfPoints(), 6);
    EXPECT_EQ(out->GetNumberOfPoints(), 4);
    EXPECT_EQ(f->GetNumberOfPointsWithoutNormal(), 0);
  }
  {
    // 3. Strips beside vertices: VTK's cell data is shifted (the polygon gets
    //    the vertex's tuple, the strip triangles the polygon's) and one tuple
    //    short; its vertex cell normal is (1, 0, 0). Ours: each cell its own.
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(sphere->GetPoints());
    vtkNew<vtkCellArray> verts;
    verts->InsertNextCell({ 0 });
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell({ 0, 1, 2 });
    vtkNew<vtkCellArray> strips;
    strips->InsertNextCell({ 3, 4, 5, 6 });
    mesh->SetVerts(verts);
    mesh->SetPolys(polys);
    mesh->SetStrips(strips);
    vtkNew<vtkIntArray> cellId;
    cellId->SetName("CellId");
    for (int c = 0; c < 3; ++c)
    {
      cellId->InsertNextValue(c);
    }
    mesh->GetCellData()->AddArray(cellId);
    vtkNew<vtkPolyDataNormals> vtk;
    vtk->SplittingOff();
    vtk->ComputeCellNormalsOn();
    vtk->SetInputData(mesh);
    vtk->Update();
    vtkNew<vtkSurfaceNormals> f;
    f->SplittingOff();
    f->ComputeCellNormalsOn();
    auto events = Watch(f); // points 7.. are used by nothing: one warning
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(events->Warnings, 1) << events->Messages;
    const auto values = [](vtkPolyData* r)
    {
      std::vector<double> v;
      vtkDataArray* ids = r->GetCellData()->GetArray("CellId");
      for (vtkIdType c = 0; ids && c < ids->GetNumberOfTuples(); ++c)
      {
        v.push_back(ids->GetTuple1(c));
      }
      return v;
    };
    EXPECT_EQ(vtk->GetOutput()->GetNumberOfCells(), 4);
    // VTK 9.3 copies the cell data tuple by tuple as ours does.
    const bool fixedInVtk =
      100 * vtkVersion::GetVTKMajorVersion() + vtkVersion::GetVTKMinorVersion() >= 903;
    EXPECT_EQ(values(vtk->GetOutput()),
      fixedInVtk ? (std::vector<double>{ 0, 1, 2, 2 }) : (std::vector<double>{ 0, 1, 1 }))
      << "VTK " << vtkVersion::GetVTKVersion();
    EXPECT_EQ(Tuple(vtk->GetOutput()->GetCellData()->GetNormals(), 0), glm::dvec3(1, 0, 0));
    EXPECT_EQ(out->GetNumberOfCells(), 4);
    EXPECT_EQ(values(out), (std::vector<double>{ 0, 1, 2, 2 }));
    EXPECT_EQ(Tuple(out->GetCellData()->GetNormals(), 0), glm::dvec3(0.0));
  }
  {
    // 4. Lines only: VTK passes the input through without a "Normals" array;
    //    ours adds all-zero normals (the same arrays as every other piece).
    auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 } }, {});
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell({ 0, 1 });
    mesh->SetLines(lines);
    vtkNew<vtkPolyDataNormals> vtk;
    vtk->SetInputData(mesh);
    vtk->Update();
    EXPECT_EQ(vtk->GetOutput()->GetPointData()->GetNormals(), nullptr);
    vtkNew<vtkSurfaceNormals> f;
    vtkNew<EventCounter> quiet; // the warning is tested elsewhere
    f->AddObserver(vtkCommand::WarningEvent, quiet);
    EXPECT_TRUE(RunFilter(f, mesh)->GetPointData()->GetNormals());
  }
}

TEST(SurfaceNormals, Accepts32BitCellsIntegerPointsAndTheirResultsAgree)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(2);
  cube->SetYLength(4);
  cube->SetZLength(6);
  vtkSmartPointer<vtkPolyData> mesh = Merged(cube, true); // corners at integers
  vtkNew<vtkSurfaceNormals> f;
  f->ComputeCellNormalsOn();
  vtkSmartPointer<vtkPolyData> reference = vtkSmartPointer<vtkPolyData>::New();
  reference->DeepCopy(RunFilter(f, mesh));

  auto narrow = vtkSmartPointer<vtkPolyData>::New();
  narrow->DeepCopy(mesh);
  vtkNew<vtkCellArray> polys32;
  polys32->DeepCopy(mesh->GetPolys());
  ASSERT_TRUE(polys32->ConvertTo32BitStorage());
  ASSERT_FALSE(polys32->IsStorage64Bit());
  narrow->SetPolys(polys32);
  vtkNew<vtkPoints> intPoints;
  intPoints->SetDataType(VTK_INT);
  intPoints->DeepCopy(mesh->GetPoints());
  intPoints->SetDataType(VTK_INT);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    intPoints->InsertPoint(i, mesh->GetPoint(i));
  }
  ASSERT_EQ(intPoints->GetDataType(), VTK_INT);
  narrow->SetPoints(intPoints);
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, narrow);
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE); // documented conversion
  ASSERT_EQ(out->GetNumberOfPoints(), reference->GetNumberOfPoints());
  EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(reference->GetPolys()));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(Point(out, i), Point(reference, i));
    EXPECT_LT(DegreesBetween(Tuple(out->GetPointData()->GetNormals(), i),
                Tuple(reference->GetPointData()->GetNormals(), i)),
      1e-6)
      << "point " << i;
  }
}

#ifdef LI_HAVE_GHOST_CELLS_GENERATOR
TEST(SurfaceNormals, GhostCellsFromVtkGhostCellsGeneratorCloseTheSeam)
{
  // vtkGhostCellsGenerator (BuildIfRequired, its default) builds the layer only
  // because vtkSurfaceNormals asks for it.
  vtkSmartPointer<vtkPolyData> sphere = Sphere(48, 25);
  const Cells cells = CellsOf(sphere->GetPolys());
  std::vector<int> owner;
  for (const auto& c : cells)
  {
    owner.push_back(
      Point(sphere, c[0]).x + Point(sphere, c[1]).x + Point(sphere, c[2]).x > 0 ? 0 : 1);
  }
  vtkNew<vtkPartitionedDataSet> partitions;
  partitions->SetNumberOfPartitions(2);
  for (int piece = 0; piece < 2; ++piece)
  {
    vtkSmartPointer<vtkPolyData> part = Piece(sphere, owner, piece, false);
    // Measured: without point global ids this VTK 9.2 generator does not link
    // the two polydata partitions (every seam point stays non-ghost in both,
    // normals off by up to 3.7 degrees).
    part->GetPointData()->SetGlobalIds(part->GetPointData()->GetArray("OriginalId"));
    partitions->SetPartition(piece, part);
  }
  vtkNew<vtkGhostCellsGenerator> ghosts;
  ghosts->SetInputData(partitions);
  vtkNew<vtkSurfaceNormals> f;
  f->SplittingOff();
  f->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  f->SetInputConnection(ghosts->GetOutputPort());
  f->Update();
  auto* out = vtkPartitionedDataSet::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_TRUE(out);
  ASSERT_EQ(out->GetNumberOfPartitions(), 2u);

  vtkNew<vtkSurfaceNormals> single;
  single->SplittingOff();
  single->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkSmartPointer<vtkPolyData> whole = RunFilter(single, sphere);
  vtkDataArray* wholeNormals = whole->GetPointData()->GetNormals();
  double worst = 0.0;
  vtkIdType checked = 0;
  vtkIdType ghostCells = 0;
  for (unsigned piece = 0; piece < 2; ++piece)
  {
    auto* part = vtkPolyData::SafeDownCast(out->GetPartition(piece));
    ASSERT_TRUE(part);
    vtkDataArray* cellGhosts =
      part->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    ASSERT_TRUE(cellGhosts) << "no ghost layer was generated";
    for (vtkIdType c = 0; c < cellGhosts->GetNumberOfTuples(); ++c)
    {
      ghostCells += cellGhosts->GetTuple1(c) != 0 ? 1 : 0;
    }
    vtkDataArray* pointGhosts =
      part->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    vtkDataArray* ids = part->GetPointData()->GetArray("OriginalId");
    vtkDataArray* n = part->GetPointData()->GetNormals();
    ASSERT_TRUE(pointGhosts && ids && n);
    for (vtkIdType i = 0; i < part->GetNumberOfPoints(); ++i)
    {
      if (pointGhosts->GetTuple1(i) != 0)
      {
        continue;
      }
      const auto original = static_cast<vtkIdType>(ids->GetTuple1(i));
      worst = std::max(worst, DegreesBetween(Tuple(n, i), Tuple(wholeNormals, original)));
      ++checked;
    }
  }
  EXPECT_GT(ghostCells, 0);
  EXPECT_EQ(checked, sphere->GetNumberOfPoints()); // every point once as non-ghost
  // The generated ghost cells come after the owned ones, so some sums are
  // formed in another order: equal up to rounding (measured: 24 of 1106
  // points differ, by at most 1.3e-14 degrees = 2.2e-16 rad, one double ulp).
  EXPECT_LT(worst, 1e-12);
}
#endif

TEST(SurfaceNormals, UnstructuredGridInputSaysToExtractTheSurface)
{
  // What RedistributeDataSet hands on in ParaView: an unstructured grid.
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(sphere->GetOutput()->GetPoints());
  grid->Allocate(sphere->GetOutput()->GetNumberOfCells());
  for (vtkIdType c = 0; c < sphere->GetOutput()->GetNumberOfCells(); ++c)
  {
    grid->InsertNextCell(VTK_TRIANGLE, sphere->GetOutput()->GetCell(c)->GetPointIds());
  }
  vtkNew<vtkSurfaceNormals> filter;
  vtkSmartPointer<EventCounter> events = Watch(filter);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_GE(events->Errors, 1);
  EXPECT_NE(events->Messages.find("vtkUnstructuredGrid: apply Extract Surface"), std::string::npos)
    << events->Messages;
}

// --- Real meshes against the reference implementation ------------------------
// vtkSurfaceNormals with its defaults (Max, Splitting at 30 degrees,
// Consistency) must give, bit for bit and for any thread count, what the
// first implementation of the topology (Testing/Core/Reference) gives through
// the same kernels: the same points, polygons and normals.
namespace
{
struct DefaultsOutput
{
  std::vector<float> points;
  std::vector<std::int64_t> connectivity;
  std::vector<float> normals;
};

/// The defaults pipeline on the reference topology, serial.
DefaultsOutput ReferenceDefaults(const bench::Mesh& mesh)
{
  const std::size_t n = mesh.points.size();
  const li::PolygonCells cells{ mesh.offsets, mesh.connectivity };
  const li::Span<const li::Vec3<float>> points(mesh.points.data(), n);
  const li::reference::PolygonTopology topology(n, cells);
  std::vector<std::uint8_t> reversed(cells.Size());
  li::reference::OrientConsistently(topology, true, reversed);
  const std::vector<std::int64_t> oriented = li::reference::ReverseCells(cells, reversed);
  const li::PolygonCells orientedCells{ mesh.offsets, oriented };
  std::vector<li::Vec3<float>> faceNormals(cells.Size());
  li::FaceNormals<float, float>(points, orientedCells, faceNormals, 1);
  const li::reference::SharpEdgeSplit split = li::reference::SplitSharpEdges<float>(
    topology, oriented, faceNormals, 30.0, 1, VtkRegionOrder());
  std::vector<li::Vec3<float>> outPoints(split.originalPoint.size());
  for (std::size_t i = 0; i < outPoints.size(); ++i)
  {
    outPoints[i] = mesh.points[static_cast<std::size_t>(split.originalPoint[i])];
  }
  std::vector<li::Vec3<float>> normals(outPoints.size());
  li::NormalsOptions options; // Max, double sums, 1 thread
  li::PointNormals<float, float>(
    outPoints, li::PolygonCells{ mesh.offsets, split.connectivity }, options, normals);
  DefaultsOutput out;
  out.points.assign(&outPoints.data()->x, &outPoints.data()->x + 3 * outPoints.size());
  out.connectivity = split.connectivity;
  out.normals.assign(&normals.data()->x, &normals.data()->x + 3 * normals.size());
  return out;
}

DefaultsOutput FilterDefaults(vtkPolyData* input, int threads)
{
  vtkNew<vtkSurfaceNormals> f;
  f->SetNumberOfThreads(threads);
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, input);
  DefaultsOutput result;
  auto* p = vtkFloatArray::SafeDownCast(out->GetPoints()->GetData());
  auto* n = vtkFloatArray::SafeDownCast(out->GetPointData()->GetNormals());
  if (!p || !n)
  {
    ADD_FAILURE() << "float points and normals expected";
    return result;
  }
  result.points.assign(p->GetPointer(0), p->GetPointer(0) + 3 * p->GetNumberOfTuples());
  result.normals.assign(n->GetPointer(0), n->GetPointer(0) + 3 * n->GetNumberOfTuples());
  vtkCellArray* polys = out->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ids;
    polys->GetCellAtId(c, ids);
    result.connectivity.insert(result.connectivity.end(), ids->begin(), ids->end());
  }
  return result;
}

void ExpectSameDefaults(const DefaultsOutput& a,
  const DefaultsOutput& b,
  const std::string& context)
{
  ASSERT_EQ(a.points.size(), b.points.size()) << context << ": point count";
  EXPECT_TRUE(std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(float)) == 0)
    << context << ": points";
  EXPECT_EQ(a.connectivity, b.connectivity) << context << ": polygons";
  ASSERT_EQ(a.normals.size(), b.normals.size()) << context;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.normals.size(); ++i)
  {
    differing += std::memcmp(&a.normals[i], &b.normals[i], sizeof(float)) != 0;
  }
  EXPECT_EQ(differing, 0u) << context << ": normal components not bit-identical";
}

/// Every other cell reversed (fixed pattern), so Consistency has work to do.
void FlipEveryThirdCell(bench::Mesh& mesh)
{
  for (std::size_t c = 0; c < mesh.Cells(); c += 3)
  {
    std::reverse(
      mesh.connectivity.begin() + mesh.offsets[c], mesh.connectivity.begin() + mesh.offsets[c + 1]);
  }
}
} // namespace

TEST(SurfaceNormals, RealMeshesMatchTheReferenceForAnyThreadCount)
{
  // CGAL's meshes (Debian's libcgal-demo, unpacked by Scripts/setup.sh): the
  // benchmark's real meshes, sharp CAD edges, holes, polygons.

  for (const char* name : bench::kCgalMeshes)
  {
    const std::string file = std::string(LI_REAL_MESHES) + "/" + name + ".off";
    bench::Mesh mesh;
    try
    {
      mesh = bench::ReadOff(file, name);
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << e.what() << " (Scripts/setup.sh unpacks CGAL's meshes)";
      continue;
    }
    for (const bool scrambled : { false, true })
    {
      if (scrambled)
      {
        FlipEveryThirdCell(mesh);
      }
      const DefaultsOutput reference = ReferenceDefaults(mesh);
      vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);
      for (const int threads : { 1, 2, 3 })
      {
        ExpectSameDefaults(FilterDefaults(input, threads),
          reference,
          std::string(name) + (scrambled ? " (every third cell flipped)" : "") + ", " +
            std::to_string(threads) + " threads");
      }
    }
  }
}

TEST(SurfaceNormals, StressMeshesMatchTheReferenceForAnyThreadCount)
{
  // A jittered, partly quad sphere with random extra polygons over its
  // points (repeated ids, fins on existing edges), some cells flipped.
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    std::mt19937 rng(seed);
    bench::Mesh mesh = bench::UVSphere(8 + 4 * static_cast<int>(seed));
    const auto n = static_cast<std::int64_t>(mesh.points.size());
    std::uniform_int_distribution<std::int64_t> point(0, n - 1);
    std::uniform_int_distribution<std::size_t> anyCell(0, mesh.Cells() - 1);
    for (int extra = 0; extra < 10 * static_cast<int>(seed); ++extra)
    {
      const std::size_t c = anyCell(rng);
      const std::int64_t a = mesh.connectivity[mesh.offsets[c]];
      const std::int64_t b = mesh.connectivity[mesh.offsets[c] + 1];
      if (extra % 3 == 0)
      {
        mesh.connectivity.insert(mesh.connectivity.end(), { a, b, point(rng) }); // a fin
      }
      else if (extra % 3 == 1)
      {
        mesh.connectivity.insert(mesh.connectivity.end(), { a, point(rng), point(rng), a, b });
      }
      else
      {
        mesh.connectivity.insert(mesh.connectivity.end(), { point(rng), point(rng), point(rng) });
      }
      mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
    }
    std::bernoulli_distribution coin(0.3);
    for (std::size_t c = 0; c < mesh.Cells(); ++c)
    {
      if (coin(rng))
      {
        std::reverse(mesh.connectivity.begin() + mesh.offsets[c],
          mesh.connectivity.begin() + mesh.offsets[c + 1]);
      }
    }
    const DefaultsOutput reference = ReferenceDefaults(mesh);
    vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);
    for (const int threads : { 1, 2, 3 })
    {
      ExpectSameDefaults(FilterDefaults(input, threads),
        reference,
        "seed " + std::to_string(seed) + ", " + std::to_string(threads) + " threads");
    }
  }
}

// --- The topology cache ------------------------------------------------------
namespace
{
/// A closed, consistently oriented mesh with sharp edges: the cube, 12
/// triangles on 8 shared points.
vtkSmartPointer<vtkPolyData> SharpMesh()
{
  vtkNew<vtkCubeSource> cube;
  vtkSmartPointer<vtkPolyData> mesh = Merged(cube, true);
  return mesh;
}

std::vector<double> AllNormals(vtkPolyData* out)
{
  std::vector<double> values;
  vtkDataArray* n = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      values.push_back(n->GetComponent(i, c));
    }
  }
  return values;
}

/// A fresh filter's output, for comparison.
vtkSmartPointer<vtkPolyData> Fresh(vtkPolyData* input)
{
  vtkNew<vtkSurfaceNormals> f;
  return RunFilter(f, input);
}
} // namespace

TEST(SurfaceNormals, TopologyIsReusedWhenOnlyThePointsMove)
{
  vtkSmartPointer<vtkPolyData> mesh = SharpMesh();
  vtkNew<vtkSurfaceNormals> f;
  RunFilter(f, mesh);
  EXPECT_EQ(f->GetNumberOfReusedTopologies(), 0);
  // A deforming mesh: new coordinates, the same cells.
  for (int step = 1; step <= 3; ++step)
  {
    vtkPoints* points = mesh->GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      points->SetPoint(i, p[0] * (1 + 0.2 * step * p[1]), p[1], p[2] + 0.1 * step * p[0]);
    }
    points->Modified();
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(f->GetNumberOfReusedTopologies(), 1) << "step " << step;
    vtkSmartPointer<vtkPolyData> fresh = Fresh(mesh);
    EXPECT_EQ(out->GetNumberOfPoints(), fresh->GetNumberOfPoints()) << "step " << step;
    EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(fresh->GetPolys())) << "step " << step;
    EXPECT_EQ(AllNormals(out), AllNormals(fresh)) << "step " << step;
  }
}

TEST(SurfaceNormals, TopologyIsRebuiltWhenTheCellsChange)
{
  vtkSmartPointer<vtkPolyData> mesh = SharpMesh();
  vtkNew<vtkSurfaceNormals> f;
  RunFilter(f, mesh);
  // A new cell array: the same triangles in reverse order, which renumbers
  // the cells (and so the output polygons).
  Cells cells = CellsOf(mesh->GetPolys());
  std::reverse(cells.begin(), cells.end());
  mesh->SetPolys(ToCellArray(cells));
  vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
  EXPECT_EQ(f->GetNumberOfReusedTopologies(), 0);
  EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(Fresh(mesh)->GetPolys()));
  EXPECT_EQ(AllNormals(out), AllNormals(Fresh(mesh)));
  // The same cell array edited in place, then Modified(): rebuilt too.
  vtkCellArray* polys = mesh->GetPolys();
  ASSERT_TRUE(polys->IsStorage64Bit());
  vtkTypeInt64Array* connectivity = polys->GetConnectivityArray64();
  // Flip one triangle (not the first, which the traversal keeps) in place:
  // Consistency must turn it back, which a stale Consistency result (nothing
  // to reverse) would not.
  std::swap(connectivity->GetPointer(0)[3], connectivity->GetPointer(0)[4]);
  polys->Modified();
  out = RunFilter(f, mesh);
  EXPECT_EQ(f->GetNumberOfReusedTopologies(), 0);
  EXPECT_EQ(f->GetNumberOfReversedCells(), 1);
  EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(Fresh(mesh)->GetPolys()));
  EXPECT_EQ(AllNormals(out), AllNormals(Fresh(mesh)));
}

TEST(SurfaceNormals, ChangedParametersReuseTheTopologyAndAgreeWithAFreshFilter)
{
  vtkSmartPointer<vtkPolyData> mesh = SharpMesh();
  vtkNew<vtkSurfaceNormals> f;
  RunFilter(f, mesh);
  const auto check = [&](const char* what)
  {
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(f->GetNumberOfReusedTopologies(), 1) << what;
    vtkNew<vtkSurfaceNormals> fresh;
    fresh->SetFeatureAngle(f->GetFeatureAngle());
    fresh->SetAutoOrientNormals(f->GetAutoOrientNormals());
    fresh->SetNonManifoldTraversal(f->GetNonManifoldTraversal());
    fresh->SetFlipNormals(f->GetFlipNormals());
    vtkSmartPointer<vtkPolyData> expected = RunFilter(fresh, mesh);
    EXPECT_EQ(CellsOf(out->GetPolys()), CellsOf(expected->GetPolys())) << what;
    EXPECT_EQ(AllNormals(out), AllNormals(expected)) << what;
  };
  f->SetFeatureAngle(100);
  check("feature angle 100");
  f->AutoOrientNormalsOn();
  check("AutoOrientNormals");
  f->NonManifoldTraversalOff();
  check("NonManifoldTraversal off");
  f->FlipNormalsOn();
  check("FlipNormals");
}

// --- The core pipeline, called without VTK, is the filter -----------------------
namespace
{
/// The filter's settings as the core's.
li::SurfaceNormalsSettings SettingsOf(vtkSurfaceNormals* f)
{
  li::SurfaceNormalsSettings s;
  s.weighting = static_cast<li::NormalWeighting>(f->GetWeightingMode());
  s.computePointNormals = f->GetComputePointNormals();
  s.computeCellNormals = f->GetComputeCellNormals();
  s.splitting = f->GetSplitting();
  s.featureAngle = f->GetFeatureAngle();
  s.regionOrder = VtkRegionOrder();
  s.consistency = f->GetConsistency();
  s.autoOrientNormals = f->GetAutoOrientNormals();
  s.flipNormals = f->GetFlipNormals();
  s.nonManifoldTraversal = f->GetNonManifoldTraversal();
  s.reportInvalid = f->GetReportInvalid();
  s.threads = static_cast<unsigned>(f->GetNumberOfThreads());
  return s;
}

template<typename T>
::testing::AssertionResult SameValues(vtkDataArray* array, const T* values, std::size_t n)
{
  if (!array || static_cast<std::size_t>(array->GetNumberOfValues()) != n)
  {
    return ::testing::AssertionFailure()
      << (array ? std::to_string(array->GetNumberOfValues()) : std::string("no")) << " values, "
      << n << " expected";
  }
  if (std::memcmp(array->GetVoidPointer(0), values, n * sizeof(T)) != 0)
  {
    return ::testing::AssertionFailure() << "the values differ";
  }
  return ::testing::AssertionSuccess();
}
} // namespace

TEST(SurfaceNormals, TheCorePipelineOnPlainArraysIsTheFilter)
{
  // li::SurfaceNormals on the mesh's own arrays (no VTK object in the call)
  // against vtkSurfaceNormals on the same mesh, bit for bit, for several
  // settings: the same points, polygons, normals and masks.
  std::vector<std::pair<std::string, bench::Mesh>> meshes;
  for (const char* name : { "fandisk", "mech-holes-shark", "mpi", "double-torus-example" })
  {
    try
    {
      meshes.emplace_back(
        name, bench::ReadOff(std::string(LI_REAL_MESHES) + "/" + name + ".off", name));
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << e.what() << " (Scripts/setup.sh unpacks CGAL's meshes)";
    }
  }
  bench::Mesh scrambled = bench::UVSphere(24);
  FlipEveryThirdCell(scrambled);
  meshes.emplace_back("scrambled sphere", scrambled);
  const std::function<void(vtkSurfaceNormals*)> configurations[] = {
    [](vtkSurfaceNormals*) {},
    [](vtkSurfaceNormals* f)
    {
      f->SetWeightingModeToUniform();
      f->ComputeCellNormalsOn();
      f->ReportInvalidOn();
      f->SetFeatureAngle(60);
    },
    [](vtkSurfaceNormals* f)
    {
      f->AutoOrientNormalsOn();
      f->FlipNormalsOn();
      f->SetWeightingModeToAngle();
      f->SetNumberOfThreads(2);
    },
    [](vtkSurfaceNormals* f)
    {
      f->NonManifoldTraversalOff();
      f->ConsistencyOff();
      f->SetWeightingModeToArea();
      f->ComputeCellNormalsOn();
    },
  };
  for (auto& [name, mesh] : meshes)
  {
    vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);
    for (std::size_t k = 0; k < std::size(configurations); ++k)
    {
      const std::string what = name + ", configuration " + std::to_string(k);
      vtkNew<vtkSurfaceNormals> f;
      configurations[k](f);
      vtkNew<EventCounter> quiet; // the degenerate polygons' warnings
      f->AddObserver(vtkCommand::WarningEvent, quiet);
      vtkSmartPointer<vtkPolyData> out = RunFilter(f, input);

      li::SurfaceNormalsTopology topology;
      topology.Reset(mesh.points.size(), { mesh.offsets, mesh.connectivity });
      li::SurfaceNormalsArrays<float, float> core;
      const li::SurfaceNormalsResult result =
        li::SurfaceNormals<float, float>(SettingsOf(f), topology, mesh.points, core);
      ASSERT_EQ(result.status, li::SurfaceNormalsStatus::Ok) << what;
      const std::vector<glm::vec3>& points = core.points.empty() ? mesh.points : core.points;
      EXPECT_TRUE(SameValues(out->GetPoints()->GetData(), &points.data()->x, 3 * points.size()))
        << what << ": points";
      vtkCellArray* polys = out->GetPolys();
      ASSERT_TRUE(polys->IsStorage64Bit()) << what;
      EXPECT_TRUE(SameValues(polys->GetConnectivityArray64(),
        result.cells.connectivity.data(),
        result.cells.connectivity.size()))
        << what << ": polygons";
      EXPECT_TRUE(SameValues(out->GetPointData()->GetNormals(),
        &core.pointNormals.data()->x,
        3 * core.pointNormals.size()))
        << what << ": point normals";
      if (f->GetComputeCellNormals())
      {
        EXPECT_TRUE(SameValues(out->GetCellData()->GetNormals(),
          &core.cellNormals.data()->x,
          3 * core.cellNormals.size()))
          << what << ": cell normals";
      }
      if (f->GetReportInvalid())
      {
        EXPECT_TRUE(SameValues(out->GetPointData()->GetArray("InvalidNormals"),
          core.invalidPoints.data(),
          core.invalidPoints.size()))
          << what << ": point mask";
        EXPECT_TRUE(SameValues(out->GetCellData()->GetArray("InvalidNormals"),
          core.invalidCells.data(),
          core.invalidCells.size()))
          << what << ": cell mask";
      }
      EXPECT_EQ(f->GetNumberOfSplitPoints(), static_cast<vtkIdType>(result.splitPoints)) << what;
      EXPECT_EQ(f->GetNumberOfReversedCells(), static_cast<vtkIdType>(result.reversedCells))
        << what;
      EXPECT_EQ(f->GetNumberOfDegenerateCells(), static_cast<vtkIdType>(result.degenerateCells))
        << what;
    }
  }
}

// --- A deforming mesh ----------------------------------------------------------
namespace
{
/// The bulged, tessellated box: sharp edges and many split points.
vtkSmartPointer<vtkPolyData> BulgedBox(int level)
{
  vtkNew<vtkTessellatedBoxSource> box;
  box->SetLevel(level);
  box->QuadsOff();
  box->DuplicateSharedPointsOff();
  box->SetBounds(-1.0, 1.0, -0.7, 0.7, -0.5, 0.5);
  box->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(box->GetOutput());
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    const double s = 1.0 + 0.1 * std::cos(x[0]) * std::cos(x[1]) * std::cos(x[2]);
    points->SetPoint(i, s * x[0], s * x[1], s * x[2]);
  }
  return mesh;
}

/// The mesh's points turned about z by `degrees` times z (a twist).
void Twist(vtkPolyData* mesh, const std::vector<glm::dvec3>& rest, double degrees)
{
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    const glm::dvec3& p = rest[static_cast<std::size_t>(i)];
    const double a = degrees * M_PI / 180.0 * p.z;
    points->SetPoint(
      i, p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z);
  }
  points->Modified();
}

/// Points, polygons and normals of two outputs are the same, bit for bit.
::testing::AssertionResult SameOutputs(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return ::testing::AssertionFailure()
      << a->GetNumberOfPoints() << " and " << b->GetNumberOfPoints() << " points";
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    if (Point(a, i) != Point(b, i) ||
      Tuple(a->GetPointData()->GetNormals(), i) != Tuple(b->GetPointData()->GetNormals(), i))
    {
      return ::testing::AssertionFailure() << "point " << i;
    }
  }
  if (CellsOf(a->GetPolys()) != CellsOf(b->GetPolys()))
  {
    return ::testing::AssertionFailure() << "the polygons differ";
  }
  return ::testing::AssertionSuccess();
}
} // namespace

TEST(SurfaceNormals, ADeformingMeshReusesTheSplitAndItsPolygonsUntilAnEdgeChangesClass)
{
  // 32-bit cells (converted), 64-bit cells (viewed), and the same mesh as
  // strips (decomposed): each time the twist keeps every edge's class, and
  // pulling a corner out makes edges around it smooth.
  for (const int variant : { 0, 1, 2 })
  {
    vtkSmartPointer<vtkPolyData> mesh = BulgedBox(8);
    if (variant == 1)
    {
      vtkNew<vtkCellArray> wide;
      wide->Use64BitStorage();
      wide->DeepCopy(mesh->GetPolys());
      mesh->SetPolys(wide);
    }
    else if (variant == 2)
    {
      vtkNew<vtkStripper> stripper;
      stripper->SetInputData(mesh);
      stripper->Update();
      mesh->ShallowCopy(stripper->GetOutput());
      ASSERT_GT(mesh->GetNumberOfStrips(), 0);
    }
    const std::string what = variant == 0 ? "32-bit" : (variant == 1 ? "64-bit" : "strips");
    std::vector<glm::dvec3> rest;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      rest.push_back(Point(mesh, i));
    }
    vtkNew<vtkSurfaceNormals> f;
    vtkSmartPointer<vtkPolyData> first = vtkSmartPointer<vtkPolyData>::New();
    first->DeepCopy(RunFilter(f, mesh));
    vtkSmartPointer<vtkCellArray> polys = f->GetOutput()->GetPolys();
    ASSERT_GT(f->GetNumberOfSplitPoints(), 0) << what;
    for (const double twist : { 1.0, 2.0, 3.0 })
    {
      Twist(mesh, rest, twist);
      vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
      EXPECT_EQ(f->GetNumberOfReusedTopologies(), 1) << what;
      EXPECT_EQ(out->GetPolys(), polys) << what << ", twist " << twist << ": the split is reused";
      EXPECT_TRUE(SameOutputs(out, Fresh(mesh))) << what << ", twist " << twist;
      EXPECT_NE(Point(out, 0), Point(first, 0)) << what << ": the points moved";
    }
    // The corner at (1, 0.7, 0.5) pulled out along its diagonal: the faces
    // around it turn towards each other and their edges there become smooth.
    vtkPoints* points = mesh->GetPoints();
    vtkIdType corner = 0;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      const glm::dvec3 p = rest[static_cast<std::size_t>(i)];
      if (p.x + p.y + p.z > rest[static_cast<std::size_t>(corner)].x +
          rest[static_cast<std::size_t>(corner)].y + rest[static_cast<std::size_t>(corner)].z)
      {
        corner = i;
      }
    }
    const glm::dvec3 c = rest[static_cast<std::size_t>(corner)] * 1.5;
    points->SetPoint(corner, c.x, c.y, c.z);
    points->Modified();
    vtkSmartPointer<vtkPolyData> changed = RunFilter(f, mesh);
    EXPECT_EQ(f->GetNumberOfReusedTopologies(), 1) << what;
    EXPECT_NE(changed->GetPolys(), polys) << what << ": a class changed, the split is redone";
    EXPECT_NE(changed->GetNumberOfPoints(), first->GetNumberOfPoints()) << what;
    EXPECT_TRUE(SameOutputs(changed, Fresh(mesh))) << what << ", pulled corner";
  }
}

TEST(SurfaceNormals, AConnectivityReallocatedWithoutModifiedIsNotReadAgain)
{
  // The input's connectivity buffer is reallocated in place (the array
  // object and the cell array's modification time unchanged), as a filter
  // that rewrites cells upstream may do: the kept topology must not read
  // the buffer it viewed (AddressSanitizer, Scripts/sanitize.sh, sees such a
  // read), and a rewrite that came with it must be seen.
  for (const bool rewrite : { false, true })
  {
    vtkSmartPointer<vtkPolyData> mesh = BulgedBox(6);
    vtkNew<vtkCellArray> wide;
    wide->Use64BitStorage();
    wide->DeepCopy(mesh->GetPolys());
    mesh->SetPolys(wide);
    vtkNew<vtkSurfaceNormals> f;
    RunFilter(f, mesh);
    vtkTypeInt64Array* connectivity = wide->GetConnectivityArray64();
    const vtkMTimeType time = wide->GetMTime();
    const vtkIdType n = connectivity->GetNumberOfValues();
    const void* before = connectivity->GetVoidPointer(0);
    connectivity->Resize(4 * n); // a new buffer; the old one is freed
    connectivity->SetNumberOfValues(n);
    connectivity->Squeeze(); // and again, to its size
    ASSERT_NE(connectivity->GetVoidPointer(0), before);
    if (rewrite)
    {
      // One triangle flipped (not the first: Consistency keeps cell 0's orientation).
      std::swap(connectivity->GetPointer(0)[4], connectivity->GetPointer(0)[5]);
    }
    ASSERT_EQ(wide->GetMTime(), time) << "the cell array does not know";
    f->Modified(); // re-executes (as a changed parameter would), the cells' key unchanged
    vtkSmartPointer<vtkPolyData> out = RunFilter(f, mesh);
    EXPECT_EQ(f->GetNumberOfReusedTopologies(), 0) << "rewrite " << rewrite;
    EXPECT_EQ(f->GetNumberOfReversedCells(), rewrite ? 1 : 0);
    EXPECT_TRUE(SameOutputs(out, Fresh(mesh))) << "rewrite " << rewrite;
  }
}
