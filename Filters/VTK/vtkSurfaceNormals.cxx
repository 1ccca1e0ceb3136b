// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceNormals.h"

#include "ArrayRecycler.h"
#include "NormalsOutput.h"
#include "SeamExchange.h"
#include "VtkCompatibility.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include "li/Memory.h"
#include "li/MeshTopology.h"
#include "li/Orientation.h"
#include "li/Parallel.h"
#include "li/SharpEdges.h"
#include "li/PointNormals.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>
#include <vector>

namespace
{
static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids");

/// A vtkCellArray as li::PolygonCells: a view of its 64-bit storage, or a
/// converted copy of its 32-bit storage (in `offsets`, `connectivity`).
li::PolygonCells ViewCells(vtkCellArray* array,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& connectivity)
{
  offsets.clear();
  connectivity.clear();
  if (!array || array->GetNumberOfCells() == 0)
  {
    return {};
  }
  if (array->IsStorage64Bit())
  {
    vtkTypeInt64Array* o = array->GetOffsetsArray64();
    vtkTypeInt64Array* c = array->GetConnectivityArray64();
    return { { reinterpret_cast<const std::int64_t*>(o->GetPointer(0)),
               static_cast<std::size_t>(o->GetNumberOfValues()) },
      { reinterpret_cast<const std::int64_t*>(c->GetPointer(0)),
        static_cast<std::size_t>(c->GetNumberOfValues()) } };
  }
  vtkTypeInt32Array* o = array->GetOffsetsArray32();
  vtkTypeInt32Array* c = array->GetConnectivityArray32();
  offsets.assign(o->GetPointer(0), o->GetPointer(0) + o->GetNumberOfValues());
  connectivity.assign(c->GetPointer(0), c->GetPointer(0) + c->GetNumberOfValues());
  return { offsets, connectivity };
}

/// A new 64-bit id array holding a copy of `values` (huge pages from 2 MiB).
vtkSmartPointer<vtkDataArray> NewIdArray(li::Span<const std::int64_t> values, unsigned threads)
{
  vtkSmartPointer<vtkDataArray> array = li::vtk::detail::ArrayRecycler::NewArray(
    VTK_TYPE_INT64, nullptr, 1, static_cast<vtkIdType>(values.size()));
  if (!array)
  {
    return nullptr;
  }
  auto* out = static_cast<std::int64_t*>(array->GetVoidPointer(0));
  li::ParallelRanges(values.size(),
    threads,
    [&](unsigned, std::size_t begin, std::size_t end)
    { std::copy(values.begin() + begin, values.begin() + end, out + begin); });
  return array;
}

template<typename T>
using ArrayOf = std::conditional_t<std::is_same<T, float>::value, vtkFloatArray, vtkDoubleArray>;

template<typename T>
li::Span<li::Vec3<T>> Vectors(vtkDataArray* array)
{
  auto* typed = ArrayOf<T>::FastDownCast(array);
  return { reinterpret_cast<li::Vec3<T>*>(typed->GetPointer(0)),
    static_cast<std::size_t>(typed->GetNumberOfTuples()) };
}

template<typename T>
li::Span<const T> AsConst(li::Span<T> span)
{
  return { span.data(), span.size() };
}

/// A new xyz array of n tuples (huge pages from 2 MiB: its first touch is cheap).
template<typename T>
vtkSmartPointer<vtkDataArray> NewVectors(vtkIdType n, const char* name)
{
  return li::vtk::detail::ArrayRecycler::NewArray(
    std::is_same<T, float>::value ? VTK_FLOAT : VTK_DOUBLE, name, 3, n);
}

vtkSmartPointer<vtkUnsignedCharArray> NewMask(vtkIdType n)
{
  auto mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
  mask->SetName("InvalidNormals");
  mask->SetNumberOfTuples(n);
  return mask;
}

/// valid -> mask of invalid, in place.
void InvertMask(li::Span<std::uint8_t> mask)
{
  for (auto& v : mask)
  {
    v = v ? 0 : 1;
  }
}

li::NormalWeighting Weighting(int mode)
{
  switch (mode)
  {
    case vtkSurfaceNormals::UNIFORM:
      return li::NormalWeighting::Uniform;
    case vtkSurfaceNormals::AREA:
      return li::NormalWeighting::Area;
    case vtkSurfaceNormals::ANGLE:
      return li::NormalWeighting::Angle;
    default:
      return li::NormalWeighting::Max;
  }
}

/// The input's points as float or double xyz: the input's own when they are
/// contiguous float or double, else a double copy.
vtkSmartPointer<vtkPoints> FloatOrDoublePoints(vtkPolyData* input)
{
  vtkSmartPointer<vtkPoints> points = input->GetPoints();
  if (!points || vtkFloatArray::FastDownCast(points->GetData()) ||
    vtkDoubleArray::FastDownCast(points->GetData()))
  {
    return points;
  }
  auto converted = vtkSmartPointer<vtkPoints>::New();
  converted->SetDataTypeToDouble();
  const vtkIdType n = points->GetNumberOfPoints();
  converted->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    converted->SetPoint(i, points->GetPoint(i));
  }
  return converted;
}

/**
 * The point data of the input for the split points: output point i gets
 * input point originalPoint[i]'s tuple of every array. Arrays with a plain
 * memory layout are gathered tuple by tuple with memcpy on `threads`
 * threads; others go through vtkAbstractArray::InsertTuples. Attribute flags
 * (active scalars, normals, ...) and the copy flags follow
 * vtkDataSetAttributes::CopyAllocate.
 */
void GatherPointData(vtkPointData* in,
  vtkPointData* out,
  const li::Buffer<std::int64_t>& originalPoint,
  unsigned threads)
{
  const auto n = static_cast<vtkIdType>(originalPoint.size());
  out->CopyAllocate(in, n);
  // The id lists of the generic copies, made once when one needs them.
  vtkSmartPointer<vtkIdList> from;
  vtkSmartPointer<vtkIdList> to;
  const auto idLists = [&]
  {
    if (from)
    {
      return;
    }
    from = vtkSmartPointer<vtkIdList>::New();
    to = vtkSmartPointer<vtkIdList>::New();
    from->SetNumberOfIds(n);
    to->SetNumberOfIds(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      from->SetId(i, static_cast<vtkIdType>(originalPoint[static_cast<std::size_t>(i)]));
      to->SetId(i, i);
    }
  };
  for (int a = 0; a < out->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* target = out->GetAbstractArray(a);
    vtkAbstractArray* source =
      target->GetName() ? in->GetAbstractArray(target->GetName()) : nullptr;
    if (!source)
    {
      // An unnamed array cannot be matched: the generic copy for everything.
      out->Initialize();
      out->CopyAllocate(in, n);
      idLists();
      out->CopyData(in, from, to);
      return;
    }
    target->SetNumberOfTuples(n);
    auto* plainSource = vtkDataArray::SafeDownCast(source);
    auto* plainTarget = vtkDataArray::SafeDownCast(target);
    if (plainSource && plainTarget && plainSource->HasStandardMemoryLayout() &&
      plainTarget->HasStandardMemoryLayout() &&
      plainSource->GetDataType() == plainTarget->GetDataType() &&
      plainSource->GetNumberOfComponents() == plainTarget->GetNumberOfComponents())
    {
      const std::size_t bytes = static_cast<std::size_t>(plainSource->GetNumberOfComponents()) *
        static_cast<std::size_t>(plainSource->GetDataTypeSize());
      const auto* src = static_cast<const unsigned char*>(plainSource->GetVoidPointer(0));
      auto* dst = static_cast<unsigned char*>(plainTarget->GetVoidPointer(0));
      li::ParallelRanges(originalPoint.size(),
        li::ResolveThreads(threads, originalPoint.size()),
        [&](unsigned, std::size_t begin, std::size_t end)
        {
          for (std::size_t i = begin; i < end; ++i)
          {
            std::memcpy(
              dst + i * bytes, src + static_cast<std::size_t>(originalPoint[i]) * bytes, bytes);
          }
        });
      continue;
    }
    idLists();
    target->SetNumberOfTuples(0);
    target->InsertTuples(to, from, source);
  }
}

/**
 * The cell data of the output: the input's, each triangle of a strip (output
 * after the polygons, stripOfTriangle[i] its strip) getting its strip's.
 */
void CopyCellData(vtkPolyData* input,
  vtkCellData* outCD,
  const std::vector<vtkIdType>& stripOfTriangle)
{
  vtkCellData* inCD = input->GetCellData();
  if (input->GetNumberOfStrips() == 0)
  {
    outCD->PassData(inCD);
    return;
  }
  // Verts, lines and polygons keep their ids; each strip triangle copies its strip.
  const vtkIdType firstStrip =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfPolys();
  const vtkIdType numOutCells = firstStrip + static_cast<vtkIdType>(stripOfTriangle.size());
  outCD->CopyAllocate(inCD, numOutCells);
  vtkNew<vtkIdList> from;
  vtkNew<vtkIdList> to;
  from->SetNumberOfIds(numOutCells);
  to->SetNumberOfIds(numOutCells);
  for (vtkIdType i = 0; i < numOutCells; ++i)
  {
    from->SetId(i,
      i < firstStrip ? i : firstStrip + stripOfTriangle[static_cast<std::size_t>(i - firstStrip)]);
    to->SetId(i, i);
  }
  outCD->CopyData(inCD, from, to);
}

/**
 * The cells of one block and what depends on them alone: the edge structure
 * and the Consistency result. Kept between executions while the block's cell
 * arrays are the same objects with the same modification times (and the
 * number of points is the same); recomputed otherwise.
 */
struct BlockTopology
{
  // The key.
  vtkSmartPointer<vtkCellArray> polys; ///< held, so that its identity stays unique
  vtkSmartPointer<vtkCellArray> strips;
  vtkMTimeType polysTime = 0;
  vtkMTimeType stripsTime = 0;
  vtkIdType numberOfPoints = -1;

  // The polygons: the input's (viewed, or converted from 32-bit), then the
  // triangles of its strips.
  std::vector<std::int64_t> ownOffsets;
  std::vector<std::int64_t> ownConnectivity;
  li::PolygonCells cells;
  std::vector<vtkIdType> stripOfTriangle; ///< output polygon - polygons -> input strip

  bool hasTopology = false;
  li::PolygonTopology topology;

  // OrientConsistently's result, for NonManifoldTraversal == traversal.
  int traversal = -1; ///< -1: not computed
  std::vector<std::uint8_t> reversed;
  std::vector<std::int64_t> component;
  li::OrientationStatistics orientation;

  bool Matches(vtkPolyData* input) const
  {
    const auto time = [](vtkCellArray* a) { return a ? a->GetMTime() : 0; };
    return this->numberOfPoints == input->GetNumberOfPoints() && this->polys == input->GetPolys() &&
      this->strips == input->GetStrips() && this->polysTime == time(input->GetPolys()) &&
      this->stripsTime == time(input->GetStrips());
  }

  /// A new key: the input's cells, viewed; no topology, no orientation.
  void Reset(vtkPolyData* input)
  {
    this->polys = input->GetPolys();
    this->strips = input->GetStrips();
    this->polysTime = this->polys ? this->polys->GetMTime() : 0;
    this->stripsTime = this->strips ? this->strips->GetMTime() : 0;
    this->numberOfPoints = input->GetNumberOfPoints();
    this->hasTopology = false;
    this->traversal = -1;
    this->stripOfTriangle.clear();
    this->cells = ViewCells(this->polys, this->ownOffsets, this->ownConnectivity);
    const vtkIdType numStrips = input->GetNumberOfStrips();
    if (numStrips == 0)
    {
      return;
    }
    if (this->ownOffsets.empty())
    {
      this->ownOffsets.assign(this->cells.offsets.begin(), this->cells.offsets.end());
      this->ownConnectivity.assign(
        this->cells.connectivity.begin(), this->cells.connectivity.end());
    }
    std::vector<std::int64_t> stripOffsets;
    std::vector<std::int64_t> stripConnectivity;
    const li::PolygonCells strips = ViewCells(this->strips, stripOffsets, stripConnectivity);
    li::AppendStripTriangles(strips, this->ownOffsets, this->ownConnectivity);
    for (vtkIdType s = 0; s < numStrips; ++s)
    {
      const std::int64_t n = strips.offsets[s + 1] - strips.offsets[s];
      this->stripOfTriangle.insert(
        this->stripOfTriangle.end(), static_cast<std::size_t>(std::max<std::int64_t>(n - 2, 0)), s);
    }
    this->cells = { this->ownOffsets, this->ownConnectivity };
  }
};

/// The settings of one execution, read from the filter.
struct Settings
{
  li::NormalWeighting weighting;
  bool pointNormals;
  bool cellNormals;
  bool splitting;
  double featureAngle;
  bool consistency;
  bool autoOrient;
  bool flip;
  bool nonManifoldTraversal;
  bool reportInvalid;
  unsigned threads; ///< resolved
};

/// What the stages of one block's execution produce.
struct BlockResult
{
  vtkSmartPointer<vtkPoints> points;
  vtkSmartPointer<vtkCellArray> polys;
  vtkSmartPointer<vtkDataArray> cellNormals;
  vtkSmartPointer<vtkDataArray> pointNormals;
  vtkSmartPointer<vtkUnsignedCharArray> cellMask;
  vtkSmartPointer<vtkUnsignedCharArray> pointMask;
  li::Buffer<std::int64_t> originalPoint; ///< split point -> input point, empty if none
  std::size_t reversedCells = 0;
  bool outOfMemory = false; ///< an output array could not be allocated
  li::NormalsStatistics faceStatistics;
  li::NormalsStatistics pointStatistics;
};

/**
 * The stages of one block: orientation, polygon normals, splitting, point
 * normals. `progress(f)` reports and returns false when the user aborted.
 */
template<typename P, typename N>
class BlockStages
{
public:
  BlockStages(const Settings& settings,
    BlockTopology& cache,
    vtkPolyData* input,
    vtkPoints* points,
    li::NormalsWorkspace& workspace,
    li::Buffer<std::int64_t>& scratch,
    const std::function<bool(double)>& progress)
    : S(settings)
    , Cache(cache)
    , Input(input)
    , InputPoints(points)
    , Workspace(workspace)
    , Oriented(scratch)
    , Progress(progress)
  {
    if (points)
    {
      this->Points = AsConst(Vectors<P>(points->GetData()));
    }
  }

  /// Runs every stage; false when aborted.
  bool Run(BlockResult& result)
  {
    const std::size_t numPolys = this->Cache.cells.Size();
    this->FirstPoly = this->Input->GetNumberOfVerts() + this->Input->GetNumberOfLines();
    result.points = this->InputPoints;
    const bool wantSplit = this->S.splitting && this->S.pointNormals && numPolys > 0;
    const bool wantOrientation = (this->S.consistency || this->S.autoOrient) && numPolys > 0;
    if ((wantSplit || wantOrientation) && !this->Cache.hasTopology)
    {
      this->Cache.topology.Build(this->Points.size(), this->Cache.cells, this->S.threads);
      this->Cache.hasTopology = true;
    }
    const li::PolygonCells oriented = this->Orient(wantOrientation, result);
    if (!this->Progress(0.25))
    {
      return false;
    }
    li::Span<const li::Vec3<N>> faceNormals = this->PolygonNormals(oriented, wantSplit, result);
    if (result.outOfMemory || !this->Progress(0.45))
    {
      return false;
    }
    li::PolygonCells outCells = oriented;
    li::Span<const li::Vec3<P>> finalPoints = this->Points;
    li::SharpEdgeSplit split;
    if (wantSplit)
    {
      split = li::SplitSharpEdges<N>(this->Cache.topology,
        oriented.connectivity,
        faceNormals,
        this->S.featureAngle,
        this->S.threads);
      if (split.addedPoints > 0)
      {
        outCells.connectivity = split.connectivity;
        finalPoints = this->GatherPoints(split.originalPoint, result);
        result.originalPoint = std::move(split.originalPoint);
      }
    }
    result.polys = this->OutputPolys(outCells);
    if (!result.polys)
    {
      result.outOfMemory = true;
      return false;
    }
    if (!this->Progress(0.6))
    {
      return false;
    }
    this->PointNormals(finalPoints, outCells, result);
    result.outOfMemory = result.outOfMemory || (this->S.pointNormals && !result.pointNormals);
    return !result.outOfMemory;
  }

private:
  /// The cells oriented by Consistency / AutoOrientNormals / FlipNormals.
  li::PolygonCells Orient(bool wantOrientation, BlockResult& result)
  {
    BlockTopology& c = this->Cache;
    const std::size_t numPolys = c.cells.Size();
    li::Span<const std::uint8_t> reversed;
    std::vector<std::uint8_t> pieces; // AutoOrient's flags (they depend on the points)
    if (wantOrientation)
    {
      // The traversal depends on the cells alone: kept in the cache.
      const int traversal = this->S.nonManifoldTraversal ? 1 : 0;
      const bool stale = c.traversal != traversal;
      if (stale)
      {
        c.traversal = traversal;
        c.reversed.assign(numPolys, 0);
        c.component.clear();
        c.orientation = {};
      }
      // The traversal runs when AutoOrient needs its pieces, or when the
      // cells need reversing; an oriented mesh is told by one parallel pass.
      const bool needPieces = this->S.autoOrient && c.component.size() != numPolys;
      if (needPieces ||
        (stale && !li::IsConsistentlyOriented(c.topology, this->S.nonManifoldTraversal)))
      {
        c.component.resize(numPolys);
        c.orientation =
          li::OrientConsistently(c.topology, this->S.nonManifoldTraversal, c.reversed, c.component);
      }
      reversed = c.reversed;
      if (this->S.autoOrient)
      {
        pieces = c.reversed;
        li::OrientPieces<P>(this->Points, c.topology, c.component, c.orientation, pieces);
        reversed = pieces;
      }
    }
    std::vector<std::uint8_t> flipped;
    if (this->S.flip && numPolys > 0)
    {
      flipped.assign(numPolys, 1);
      for (std::size_t i = 0; i < reversed.size(); ++i)
      {
        flipped[i] = reversed[i] ^ 1;
      }
      reversed = flipped;
    }
    result.reversedCells =
      static_cast<std::size_t>(std::count(reversed.begin(), reversed.end(), std::uint8_t(1)));
    li::PolygonCells oriented = c.cells;
    if (result.reversedCells > 0)
    {
      this->Oriented.resize(c.cells.connectivity.size());
      li::ReverseCells(c.cells, reversed, this->Oriented, this->S.threads);
      oriented.connectivity = this->Oriented;
    }
    return oriented;
  }

  /// Unit polygon normals: the output's cell normals, or scratch for Splitting.
  li::Span<const li::Vec3<N>> PolygonNormals(const li::PolygonCells& oriented,
    bool wantSplit,
    BlockResult& result)
  {
    const auto numPolys = static_cast<vtkIdType>(oriented.Size());
    li::Span<li::Vec3<N>> normals;
    if (this->S.cellNormals)
    {
      result.cellNormals = NewVectors<N>(this->FirstPoly + numPolys, "Normals");
      if (!result.cellNormals)
      {
        result.outOfMemory = true;
        return {};
      }
      li::Span<li::Vec3<N>> all = Vectors<N>(result.cellNormals);
      std::fill(all.begin(), all.begin() + this->FirstPoly, li::Vec3<N>(N(0)));
      normals = { all.data() + this->FirstPoly, static_cast<std::size_t>(numPolys) };
    }
    else if (wantSplit)
    {
      this->OwnFaceNormals.resize(static_cast<std::size_t>(numPolys));
      normals = this->OwnFaceNormals;
    }
    else
    {
      return {};
    }
    li::Span<std::uint8_t> faceValid;
    if (this->S.reportInvalid && this->S.cellNormals)
    {
      result.cellMask = NewMask(this->FirstPoly + numPolys);
      std::fill(result.cellMask->GetPointer(0),
        result.cellMask->GetPointer(0) + this->FirstPoly + numPolys,
        0);
      faceValid = { result.cellMask->GetPointer(0) + this->FirstPoly,
        static_cast<std::size_t>(numPolys) };
    }
    result.faceStatistics =
      li::FaceNormals<P, N>(this->Points, oriented, normals, this->S.threads, faceValid);
    InvertMask(faceValid);
    return AsConst(normals);
  }

  /// The coordinates of the split points.
  li::Span<const li::Vec3<P>> GatherPoints(const li::Buffer<std::int64_t>& originalPoint,
    BlockResult& result)
  {
    result.points = vtkSmartPointer<vtkPoints>::New();
    result.points->SetDataType(this->InputPoints->GetDataType());
    result.points->SetNumberOfPoints(static_cast<vtkIdType>(originalPoint.size()));
    li::Span<li::Vec3<P>> gathered = Vectors<P>(result.points->GetData());
    li::ParallelRanges(gathered.size(),
      this->S.threads,
      [&](unsigned, std::size_t begin, std::size_t end)
      {
        for (std::size_t i = begin; i < end; ++i)
        {
          gathered[i] = this->Points[static_cast<std::size_t>(originalPoint[i])];
        }
      });
    return AsConst(gathered);
  }

  /// The output polygons: the input's cell array when nothing changed, else
  /// new connectivity (sharing the input's 64-bit offsets when it can).
  vtkSmartPointer<vtkCellArray> OutputPolys(const li::PolygonCells& outCells)
  {
    vtkCellArray* inputPolys = this->Input->GetPolys();
    const bool sameCells = this->Input->GetNumberOfStrips() == 0 &&
      outCells.connectivity.data() == this->Cache.cells.connectivity.data();
    if (sameCells)
    {
      return inputPolys;
    }
    vtkSmartPointer<vtkDataArray> offsets;
    if (this->Input->GetNumberOfStrips() == 0 && inputPolys->IsStorage64Bit())
    {
      offsets = inputPolys->GetOffsetsArray64();
    }
    else
    {
      offsets = NewIdArray(outCells.offsets, this->S.threads);
    }
    vtkSmartPointer<vtkDataArray> connectivity = NewIdArray(outCells.connectivity, this->S.threads);
    if (!offsets || !connectivity)
    {
      return nullptr;
    }
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->SetData(offsets, connectivity);
    return polys;
  }

  void PointNormals(li::Span<const li::Vec3<P>> points,
    const li::PolygonCells& cells,
    BlockResult& result)
  {
    if (!this->S.pointNormals)
    {
      return;
    }
    const auto n = static_cast<vtkIdType>(points.size());
    result.pointNormals = NewVectors<N>(n, "Normals");
    if (!result.pointNormals)
    {
      return;
    }
    li::Span<std::uint8_t> pointValid;
    if (this->S.reportInvalid)
    {
      result.pointMask = NewMask(n);
      pointValid = { result.pointMask->GetPointer(0), static_cast<std::size_t>(n) };
    }
    li::NormalsOptions options;
    options.weighting = this->S.weighting;
    options.doubleAccumulation = true;
    options.workspace = &this->Workspace;
    options.threads = this->S.threads;
    result.pointStatistics =
      li::PointNormals<P, N>(points, cells, options, Vectors<N>(result.pointNormals), pointValid);
    InvertMask(pointValid);
  }

  const Settings& S;
  BlockTopology& Cache;
  vtkPolyData* Input;
  vtkPoints* InputPoints;
  li::NormalsWorkspace& Workspace;
  li::Buffer<std::int64_t>& Oriented;
  const std::function<bool(double)>& Progress;
  li::Span<const li::Vec3<P>> Points;
  vtkIdType FirstPoly = 0;
  li::Buffer<li::Vec3<N>> OwnFaceNormals;
};
} // namespace

struct vtkSurfaceNormals::Internals
{
  li::NormalsWorkspace Workspace;
  std::vector<BlockTopology> Blocks;
  li::Buffer<std::int64_t> Oriented; ///< scratch: the oriented connectivity
  BlockTopology Seams;               ///< the piece with its ghost layer (not kept)
};

/// How Execute runs on one block.
struct vtkSurfaceNormals::Run
{
  BlockTopology& cache;
  /// Consistency and AutoOrientNormals apply (off: the cells come oriented).
  bool orientation = true;
  /// Add to NumberOfReusedTopologies, NumberOfReversedCells, NumberOfSplitPoints.
  bool counters = true;
  /// Receives the input point of each split output point (untouched if none).
  li::Buffer<std::int64_t>* originalPoint = nullptr;
};

vtkStandardNewMacro(vtkSurfaceNormals);
vtkCxxSetObjectMacro(vtkSurfaceNormals, Controller, vtkMultiProcessController);

vtkSurfaceNormals::vtkSurfaceNormals()
  : Internal(new Internals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}
vtkSurfaceNormals::~vtkSurfaceNormals()
{
  this->SetController(nullptr);
}

const char* vtkSurfaceNormals::GetWeightingModeAsString()
{
  return li::ToString(Weighting(this->WeightingMode));
}

int vtkSurfaceNormals::FillInputPortInformation(int, vtkInformation* info)
{
  // Any dataset is accepted so that a non-polygonal one (an unstructured grid
  // from RedistributeDataSet, say) gets an error saying what to do.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkSurfaceNormals::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  int ghostLevels = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  // A partitioned mesh (several pieces, or partitions of a composite input):
  // one ring of the neighbouring partition's polygons completes the sums at
  // the seam points.
  if (pieces > 1 || vtkCompositeDataSet::SafeDownCast(vtkDataObject::GetData(inInfo)))
  {
    ++ghostLevels;
  }
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghostLevels);
  return 1;
}

int vtkSurfaceNormals::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->NumberOfDegenerateCells = 0;
  this->NumberOfPointsWithoutNormal = 0;
  this->NumberOfReversedCells = 0;
  this->NumberOfSplitPoints = 0;
  this->NumberOfReusedTopologies = 0;
  this->LastExchangeBytes = 0;
  this->LastExchangeBytesTotal = 0;
  this->LastExchangeBytesMax = 0;
  this->LastSeamPoints = 0;
  this->LastSeamNeighbors = 0;
  this->LastGhostCells = 0;
  vtkDataObject* inputObject = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* outputObject = vtkDataObject::GetData(outputVector, 0);

  if (auto* input = vtkPolyData::SafeDownCast(inputObject))
  {
    auto* output = vtkPolyData::SafeDownCast(outputObject);
    if (!output)
    {
      vtkErrorMacro("The output of a vtkPolyData input must be vtkPolyData.");
      return 0;
    }
    this->Internal->Blocks.resize(1);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    using SDDP = vtkStreamingDemandDrivenPipeline;
    const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
      ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
      : 1;
    Run run{ this->Internal->Blocks[0] };
    const int seams = this->ExecuteWithSeams(input, output, pieces);
    const bool ok = seams < 0 ? this->Execute(input, output, run, 0.0, 1.0) : seams > 0;
    this->UpdateProgress(1.0);
    return ok ? 1 : 0;
  }

  auto* input = vtkCompositeDataSet::SafeDownCast(inputObject);
  auto* output = vtkCompositeDataSet::SafeDownCast(outputObject);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be vtkPolyData or a vtkCompositeDataSet of vtkPolyData, not "
      << (inputObject ? inputObject->GetClassName() : "nullptr")
      << ": apply Extract Surface (vtkDataSetSurfaceFilter) first.");
    return 0;
  }
  output->CopyStructure(input);
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(input->NewIterator());
  std::size_t blocks = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    ++blocks;
  }
  this->Internal->Blocks.resize(blocks);
  std::size_t block = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++block)
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    auto* polyData = vtkPolyData::SafeDownCast(leaf);
    if (!polyData)
    {
      vtkWarningMacro("Block " << block << " is a " << leaf->GetClassName()
                               << ", not vtkPolyData: passed through without normals "
                                  "(apply Extract Surface, vtkDataSetSurfaceFilter, first).");
      vtkSmartPointer<vtkDataObject> copy =
        vtkSmartPointer<vtkDataObject>::Take(leaf->NewInstance());
      copy->ShallowCopy(leaf);
      output->SetDataSet(it, copy);
      continue;
    }
    vtkNew<vtkPolyData> result;
    const double begin = static_cast<double>(block) / static_cast<double>(blocks);
    const double end = static_cast<double>(block + 1) / static_cast<double>(blocks);
    Run run{ this->Internal->Blocks[block] };
    if (!this->Execute(polyData, result, run, begin, end))
    {
      return 0;
    }
    output->SetDataSet(it, result);
    if (li::vtk::CheckAbort(this))
    {
      break;
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkSurfaceNormals::Execute(vtkPolyData* input,
  vtkPolyData* output,
  Run& run,
  double progressBegin,
  double progressEnd)
{
  if (!this->ComputePointNormals && !this->ComputeCellNormals)
  {
    output->ShallowCopy(input);
    return true;
  }
  const std::function<bool(double)> progress = [&](double f)
  {
    this->UpdateProgress(progressBegin + f * (progressEnd - progressBegin));
    return !li::vtk::CheckAbort(this);
  };

  // --- Input: points as float or double, the polygons (cached with the topology)
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numVerts = input->GetNumberOfVerts();
  const vtkIdType numLines = input->GetNumberOfLines();
  const vtkIdType firstPoly = numVerts + numLines;
  vtkSmartPointer<vtkPoints> points = FloatOrDoublePoints(input);
  BlockTopology& cache = run.cache;
  if (cache.Matches(input))
  {
    this->NumberOfReusedTopologies += run.counters ? 1 : 0;
  }
  else
  {
    cache.Reset(input);
  }
  const auto numOutPolys = static_cast<vtkIdType>(cache.cells.Size());
  const vtkIdType numOutCells = firstPoly + numOutPolys;
  if (numPoints == 0 && numOutCells == 0)
  {
    vtkWarningMacro("The input is empty (no points, no cells): the output is empty.");
  }
  else if (numOutPolys == 0)
  {
    vtkWarningMacro("The input has no polygons or triangle strips ("
      << numPoints << " points, " << numVerts << " vertices, " << numLines
      << " lines): there is no surface to take normals of; every \"Normals\" tuple is (0, 0, 0).");
  }

  const bool orientation = run.orientation && (this->Consistency || this->AutoOrientNormals);
  const bool wantTopology =
    numOutPolys > 0 && ((this->Splitting && this->ComputePointNormals) || orientation);
  if (wantTopology && !li::PolygonTopology::Fits(static_cast<std::size_t>(numPoints), cache.cells))
  {
    vtkErrorMacro("The mesh has " << numPoints << " points and " << cache.cells.connectivity.size()
                                  << " polygon corners: Splitting, Consistency and "
                                     "AutoOrientNormals handle fewer than 2^30 of each. Turn "
                                     "them off for this mesh.");
    return false;
  }

  // --- Stages: orientation, polygon normals, splitting, point normals
  Settings settings;
  settings.weighting = Weighting(this->WeightingMode);
  settings.pointNormals = this->ComputePointNormals;
  settings.cellNormals = this->ComputeCellNormals;
  settings.splitting = this->Splitting;
  settings.featureAngle = this->FeatureAngle;
  settings.consistency = run.orientation && this->Consistency;
  settings.autoOrient = run.orientation && this->AutoOrientNormals;
  settings.flip = this->FlipNormals;
  settings.nonManifoldTraversal = this->NonManifoldTraversal;
  settings.reportInvalid = this->ReportInvalid;
  // One thread count for every stage (li::ResolveThreads: vtkSMPTools'
  // budget, one thread per li::kItemsPerThread polygons).
  settings.threads = li::ResolveThreads(static_cast<unsigned>(this->NumberOfThreads),
    static_cast<std::size_t>(numOutPolys),
    static_cast<unsigned>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())));
  const bool doublePoints = points && points->GetDataType() == VTK_DOUBLE;
  const bool doubleNormals = this->OutputPrecision == DOUBLE_PRECISION ||
    (this->OutputPrecision == DEFAULT_PRECISION && doublePoints);
  BlockResult result;
  const auto runStages = [&](auto pointTag, auto normalTag)
  {
    using P = decltype(pointTag);
    using N = decltype(normalTag);
    BlockStages<P, N> stages(settings,
      cache,
      input,
      points,
      this->Internal->Workspace,
      this->Internal->Oriented,
      progress);
    return stages.Run(result);
  };
  const bool ok = doublePoints
    ? (doubleNormals ? runStages(double{}, double{}) : runStages(double{}, float{}))
    : (doubleNormals ? runStages(float{}, double{}) : runStages(float{}, float{}));
  if (result.outOfMemory)
  {
    vtkErrorMacro("Out of memory: an output array of " << numPoints << " points or " << numOutCells
                                                       << " cells failed.");
    return false;
  }
  if (!ok)
  {
    return true; // aborted: the output stays empty
  }
  progress(0.85);

  // --- Output: geometry, the input's arrays, the normals
  output->SetPoints(result.points);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  if (numOutPolys > 0)
  {
    output->SetPolys(result.polys);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkPointData* outPD = output->GetPointData();
  if (result.originalPoint.empty())
  {
    outPD->PassData(input->GetPointData());
  }
  else
  {
    GatherPointData(input->GetPointData(), outPD, result.originalPoint, settings.threads);
    if (run.counters)
    {
      this->NumberOfSplitPoints += static_cast<vtkIdType>(result.originalPoint.size()) - numPoints;
    }
    if (run.originalPoint)
    {
      *run.originalPoint = std::move(result.originalPoint);
    }
  }
  vtkCellData* outCD = output->GetCellData();
  CopyCellData(input, outCD, cache.stripOfTriangle);
  if (result.pointNormals)
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outPD, result.pointNormals);
    if (result.pointMask)
    {
      outPD->AddArray(result.pointMask);
    }
  }
  if (result.cellNormals)
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outCD, result.cellNormals);
    if (result.cellMask)
    {
      outCD->AddArray(result.cellMask);
    }
  }

  // --- Report
  if (run.counters)
  {
    this->NumberOfReversedCells += static_cast<vtkIdType>(result.reversedCells);
  }
  const li::NormalsStatistics& statistics =
    this->ComputePointNormals ? result.pointStatistics : result.faceStatistics;
  this->NumberOfDegenerateCells += static_cast<vtkIdType>(statistics.degenerateFaces);
  if (statistics.degenerateFaces > 0)
  {
    vtkWarningMacro(<< statistics.degenerateFaces << " of " << numOutPolys
                    << " polygons are degenerate (fewer than 3 points, zero area, repeated or "
                       "collinear points, NaN/Inf coordinates or point ids out of range) and "
                       "contribute no normal"
                    << (result.cellMask ? "; they are flagged in the cell array \"InvalidNormals\"."
                                        : "."));
  }
  if (this->ComputePointNormals)
  {
    const std::size_t missing = result.pointStatistics.pointsWithoutNormal;
    this->NumberOfPointsWithoutNormal += static_cast<vtkIdType>(missing);
    if (missing > 0 && numOutPolys > 0)
    {
      vtkWarningMacro(<< missing << " of " << result.pointNormals->GetNumberOfTuples()
                      << " points are used by no valid polygon and have no normal; they were given "
                         "(0, 0, 0)"
                      << (result.pointMask ? " and flagged in the point array \"InvalidNormals\"."
                                           : "."));
    }
  }
  progress(1.0);
  return true;
}

namespace
{
/// Tuples `ids` of `source` (a standard-layout array) in a new array of its type.
vtkSmartPointer<vtkDataArray> SubsetTuples(vtkDataArray* source, const std::vector<vtkIdType>& ids)
{
  vtkSmartPointer<vtkDataArray> subset = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
  subset->SetName(source->GetName());
  subset->SetNumberOfComponents(source->GetNumberOfComponents());
  subset->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  const std::size_t bytes = static_cast<std::size_t>(source->GetNumberOfComponents()) *
    static_cast<std::size_t>(source->GetDataTypeSize());
  const auto* from = static_cast<const unsigned char*>(source->GetVoidPointer(0));
  auto* to = static_cast<unsigned char*>(subset->GetVoidPointer(0));
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    std::memcpy(to + i * bytes, from + static_cast<std::size_t>(ids[i]) * bytes, bytes);
  }
  return subset;
}

/// The first n tuples of `source`.
vtkSmartPointer<vtkDataArray> FirstTuples(vtkDataArray* source, vtkIdType n)
{
  std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids[static_cast<std::size_t>(i)] = i;
  }
  return SubsetTuples(source, ids);
}

/// A 64-bit cell array of the given layout.
vtkSmartPointer<vtkCellArray> NewCells(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& connectivity)
{
  vtkNew<vtkTypeInt64Array> o;
  vtkNew<vtkTypeInt64Array> c;
  o->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  c->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(offsets.begin(), offsets.end(), o->GetPointer(0));
  std::copy(connectivity.begin(), connectivity.end(), c->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(o, c);
  return cells;
}
} // namespace

int vtkSurfaceNormals::ExecuteWithSeams(vtkPolyData* input, vtkPolyData* output, int pieces)
{
  const bool anyNormals = this->ComputePointNormals || this->ComputeCellNormals;
  // Cell normals alone, without orientation, are the same in every piece.
  const bool needed =
    anyNormals && (this->ComputePointNormals || this->Consistency) && !this->AutoOrientNormals;
  if (!this->SeamExchange || !needed || pieces <= 1)
  {
    return -1;
  }
  vtkMultiProcessController* controller = this->Controller;
  if (!controller || controller->GetNumberOfProcesses() <= 1)
  {
    if (!input->HasAnyGhostCells() && input->GetNumberOfCells() > 0)
    {
      vtkWarningMacro("The pipeline asks for " << pieces
                                               << " pieces, but there is no controller of more "
                                                  "than one process to match their seams with: "
                                                  "the normals at the piece boundaries miss the "
                                                  "other pieces' polygons. Add a Ghost Cells "
                                                  "Generator before Surface Normals (or run "
                                                  "under MPI).");
    }
    return -1;
  }

  // One collective decision: every process exchanges, or none does.
  BlockTopology& cache = this->Internal->Blocks[0];
  const bool reused = cache.Matches(input);
  if (!reused)
  {
    cache.Reset(input);
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const bool empty = numPoints == 0 && cache.cells.Size() == 0;
  vtkDataArray* pointIds = input->GetPointData()->GetGlobalIds();
  vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds();
  // [no ghost cells, fits the topology, global point ids, global cell ids]
  long long local[4] = { input->HasAnyGhostCells() ? 0 : 1,
    li::PolygonTopology::Fits(static_cast<std::size_t>(numPoints), cache.cells) ? 1 : 0,
    (empty || pointIds) ? 1 : 0,
    (empty || cellIds) ? 1 : 0 };
  long long global[4] = { 0, 0, 0, 0 };
  controller->AllReduce(local, global, 4, vtkCommunicator::MIN_OP);
  if (!global[0] || !global[1])
  {
    if (!reused)
    {
      cache.numberOfPoints = -1; // Execute starts afresh (and counts no reuse)
    }
    return -1; // ghost cells somewhere: they are used as before (or a piece is too large)
  }
  if (reused)
  {
    ++this->NumberOfReusedTopologies;
  }
  const std::function<bool(double)> progress = [&](double f)
  {
    this->UpdateProgress(0.9 * f);
    return !li::vtk::CheckAbort(this);
  };

  // --- The piece's edges and local orientation (kept in the block's cache)
  vtkSmartPointer<vtkPoints> points = FloatOrDoublePoints(input);
  const std::size_t numPolys = cache.cells.Size();
  const unsigned threads = li::ResolveThreads(static_cast<unsigned>(this->NumberOfThreads),
    numPolys,
    static_cast<unsigned>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())));
  if (!cache.hasTopology)
  {
    cache.topology.Build(static_cast<std::size_t>(numPoints), cache.cells, threads);
    cache.hasTopology = true;
  }
  const int traversal = this->NonManifoldTraversal ? 1 : 0;
  if (this->Consistency && (cache.traversal != traversal || cache.component.size() != numPolys))
  {
    cache.traversal = traversal;
    cache.reversed.assign(numPolys, 0);
    cache.component.assign(numPolys, 0);
    cache.orientation = li::OrientConsistently(
      cache.topology, this->NonManifoldTraversal, cache.reversed, cache.component);
  }

  // --- The ghost layer and the orientation across the processes
  li::vtk::detail::SeamInput seamInput;
  seamInput.controller = controller;
  seamInput.topology = &cache.topology;
  seamInput.points = points;
  seamInput.pointIds = global[2] ? pointIds : nullptr;
  std::vector<std::int64_t> polygonIds;
  if (this->Consistency)
  {
    seamInput.reversed = cache.reversed;
    seamInput.component = cache.component;
    seamInput.components = cache.orientation.components;
    if (global[3] && cellIds)
    {
      const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
      const vtkIdType numInputPolys = input->GetNumberOfPolys();
      polygonIds.resize(numPolys);
      for (std::size_t i = 0; i < numPolys; ++i)
      {
        const auto id = static_cast<vtkIdType>(i);
        const vtkIdType cell = id < numInputPolys ? firstPoly + id
                                                  : firstPoly + numInputPolys +
            cache.stripOfTriangle[i - static_cast<std::size_t>(numInputPolys)];
        polygonIds[i] = static_cast<std::int64_t>(cellIds->GetComponent(cell, 0));
      }
      seamInput.cellIds = polygonIds;
    }
  }
  seamInput.nonManifoldTraversal = this->NonManifoldTraversal;
  li::vtk::detail::SeamResult seams;
  li::vtk::detail::ExchangeSeams(seamInput, seams);
  ++this->NumberOfExchanges;
  this->LastExchangeBytes = seams.bytesSent + seams.bytesReceived;
  this->LastSeamPoints = static_cast<vtkIdType>(seams.seamPoints);
  this->LastSeamNeighbors = seams.neighbors;
  this->LastGhostCells = static_cast<vtkIdType>(seams.ghostOffsets.size() - 1);
  {
    // The traffic of all processes, so that process 0 (ParaView's
    // information properties) can tell it.
    const long long bytes[2] = { this->LastExchangeBytes, this->LastExchangeBytes };
    long long sum[2] = { 0, 0 };
    long long max[2] = { 0, 0 };
    controller->AllReduce(bytes, sum, 1, vtkCommunicator::SUM_OP);
    controller->AllReduce(bytes + 1, max + 1, 1, vtkCommunicator::MAX_OP);
    this->LastExchangeBytesTotal = static_cast<vtkIdType>(sum[0]);
    this->LastExchangeBytesMax = static_cast<vtkIdType>(max[1]);
  }
  if (seams.unmatchedProcesses > 0 && controller->GetLocalProcessId() == 0)
  {
    vtkWarningMacro(<< seams.unmatchedProcesses << " of " << seams.processesWithCells
                    << " processes with polygons have piece boundaries whose points match no "
                       "other process's points (by "
                    << (seamInput.pointIds ? "global point id" : "exact coordinates")
                    << "): their seams cannot be completed and the normals there miss the "
                       "neighbouring polygons. Give the pieces shared points (global point ids, "
                       "or the same coordinates), or add a Ghost Cells Generator before Surface "
                       "Normals.");
  }
  if (!progress(0.2))
  {
    return 1;
  }

  // --- The piece with its ghost layer, oriented
  const auto numOwn = static_cast<std::size_t>(numPoints);
  const std::size_t numGhostPoints = seams.ghostPoints.size() / 3;
  auto extendedPoints = vtkSmartPointer<vtkPoints>::New();
  extendedPoints->SetDataType(points ? points->GetDataType() : VTK_FLOAT);
  extendedPoints->SetNumberOfPoints(static_cast<vtkIdType>(numOwn + numGhostPoints));
  if (numOwn > 0)
  {
    // Same type (float or double xyz, contiguous): one copy.
    std::memcpy(extendedPoints->GetData()->GetVoidPointer(0),
      points->GetData()->GetVoidPointer(0),
      numOwn * 3 * static_cast<std::size_t>(points->GetData()->GetDataTypeSize()));
  }
  for (std::size_t p = 0; p < numGhostPoints; ++p)
  {
    extendedPoints->SetPoint(static_cast<vtkIdType>(numOwn + p), &seams.ghostPoints[3 * p]);
  }
  std::vector<std::int64_t> offsets(cache.cells.offsets.begin(), cache.cells.offsets.end());
  if (offsets.empty())
  {
    offsets.push_back(0);
  }
  std::vector<std::int64_t> connectivity = seams.reversed.empty()
    ? std::vector<std::int64_t>(cache.cells.connectivity.begin(), cache.cells.connectivity.end())
    : li::ReverseCells(cache.cells, seams.reversed);
  const auto ownCorners = static_cast<std::int64_t>(connectivity.size());
  for (std::size_t g = 1; g < seams.ghostOffsets.size(); ++g)
  {
    offsets.push_back(ownCorners + seams.ghostOffsets[g]);
  }
  connectivity.insert(
    connectivity.end(), seams.ghostConnectivity.begin(), seams.ghostConnectivity.end());
  vtkNew<vtkPolyData> extended;
  extended->SetPoints(extendedPoints);
  extended->SetVerts(input->GetVerts());
  extended->SetLines(input->GetLines());
  extended->SetPolys(NewCells(offsets, connectivity));

  // --- Normals of the extended piece, orientation fixed
  vtkNew<vtkPolyData> full;
  li::Buffer<std::int64_t> originalPoint;
  Run run{ this->Internal->Seams };
  run.orientation = false;
  run.counters = false;
  run.originalPoint = &originalPoint;
  const bool executed = this->Execute(extended, full, run, 0.2 * 0.9, 0.9);
  this->Internal->Seams = BlockTopology(); // the extended piece changes every time: not kept
  if (!executed)
  {
    return 0;
  }
  if (!full->GetPoints() && numPoints > 0)
  {
    return 1; // aborted
  }

  // --- The piece's own cells, points and split points
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType numOutCells = firstPoly + static_cast<vtkIdType>(numPolys);
  const std::size_t numExtended = numOwn + numGhostPoints;
  std::vector<std::int64_t> outOffsets;
  std::vector<std::int64_t> outConnectivity;
  const li::PolygonCells fullCells = ViewCells(full->GetPolys(), outOffsets, outConnectivity);
  std::vector<vtkIdType> keptPoints(numOwn);
  for (std::size_t p = 0; p < numOwn; ++p)
  {
    keptPoints[p] = static_cast<vtkIdType>(p);
  }
  std::vector<std::int64_t> newId;
  const std::size_t ownEnd =
    numPolys > 0 ? static_cast<std::size_t>(fullCells.offsets[numPolys]) : 0;
  if (!originalPoint.empty())
  {
    newId.assign(originalPoint.size(), -1);
    for (std::size_t k = 0; k < ownEnd; ++k)
    {
      const auto p = static_cast<std::size_t>(fullCells.connectivity[k]);
      if (p >= numExtended && newId[p] < 0)
      {
        newId[p] = 0; // marked; numbered below in point order
      }
    }
    for (std::size_t p = numExtended; p < originalPoint.size(); ++p)
    {
      if (newId[p] == 0)
      {
        newId[p] = static_cast<std::int64_t>(keptPoints.size());
        keptPoints.push_back(static_cast<vtkIdType>(p));
      }
    }
  }
  const std::size_t keptSplit = keptPoints.size() - numOwn;
  const std::size_t reversedCells = static_cast<std::size_t>(
    std::count(seams.reversed.begin(), seams.reversed.end(), std::uint8_t(1)));
  this->NumberOfSplitPoints += static_cast<vtkIdType>(keptSplit);
  this->NumberOfReversedCells +=
    static_cast<vtkIdType>(this->FlipNormals ? numPolys - reversedCells : reversedCells);

  if (keptSplit == 0)
  {
    output->SetPoints(points);
  }
  else
  {
    auto outPoints = vtkSmartPointer<vtkPoints>::New();
    outPoints->SetData(SubsetTuples(full->GetPoints()->GetData(), keptPoints));
    output->SetPoints(outPoints);
  }
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  if (numPolys > 0)
  {
    const bool same =
      keptSplit == 0 && reversedCells == 0 && !this->FlipNormals && input->GetNumberOfStrips() == 0;
    if (same)
    {
      output->SetPolys(input->GetPolys());
    }
    else
    {
      std::vector<std::int64_t> polyOffsets(
        fullCells.offsets.begin(), fullCells.offsets.begin() + static_cast<long>(numPolys) + 1);
      std::vector<std::int64_t> polyConnectivity(
        fullCells.connectivity.begin(), fullCells.connectivity.begin() + static_cast<long>(ownEnd));
      for (auto& p : polyConnectivity)
      {
        if (p >= static_cast<std::int64_t>(numExtended))
        {
          p = newId[static_cast<std::size_t>(p)];
        }
      }
      output->SetPolys(NewCells(polyOffsets, polyConnectivity));
    }
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkPointData* outPD = output->GetPointData();
  if (keptSplit == 0)
  {
    outPD->PassData(input->GetPointData());
  }
  else
  {
    li::Buffer<std::int64_t> from(keptPoints.size());
    for (std::size_t i = 0; i < keptPoints.size(); ++i)
    {
      from[i] = originalPoint[static_cast<std::size_t>(keptPoints[i])];
    }
    GatherPointData(input->GetPointData(), outPD, from, threads);
  }
  vtkCellData* outCD = output->GetCellData();
  CopyCellData(input, outCD, cache.stripOfTriangle);
  vtkPointData* fullPD = full->GetPointData();
  vtkCellData* fullCD = full->GetCellData();
  if (vtkDataArray* normals = fullPD->GetNormals())
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outPD, SubsetTuples(normals, keptPoints));
    if (vtkDataArray* mask = fullPD->GetArray("InvalidNormals"))
    {
      outPD->AddArray(SubsetTuples(mask, keptPoints));
    }
  }
  if (vtkDataArray* normals = fullCD->GetNormals())
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outCD, FirstTuples(normals, numOutCells));
    if (vtkDataArray* mask = fullCD->GetArray("InvalidNormals"))
    {
      outCD->AddArray(FirstTuples(mask, numOutCells));
    }
  }
  progress(1.0);
  return 1;
}

void vtkSurfaceNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WeightingMode: " << this->GetWeightingModeAsString() << "\n";
  os << indent << "ComputePointNormals: " << this->ComputePointNormals << "\n";
  os << indent << "ComputeCellNormals: " << this->ComputeCellNormals << "\n";
  os << indent << "Splitting: " << this->Splitting << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Consistency: " << this->Consistency << "\n";
  os << indent << "AutoOrientNormals: " << this->AutoOrientNormals << "\n";
  os << indent << "FlipNormals: " << this->FlipNormals << "\n";
  os << indent << "NonManifoldTraversal: " << this->NonManifoldTraversal << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "ReportInvalid: " << this->ReportInvalid << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfDegenerateCells: " << this->NumberOfDegenerateCells << "\n";
  os << indent << "NumberOfPointsWithoutNormal: " << this->NumberOfPointsWithoutNormal << "\n";
  os << indent << "NumberOfReversedCells: " << this->NumberOfReversedCells << "\n";
  os << indent << "NumberOfSplitPoints: " << this->NumberOfSplitPoints << "\n";
  os << indent << "NumberOfReusedTopologies: " << this->NumberOfReusedTopologies << "\n";
  os << indent << "SeamExchange: " << this->SeamExchange << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfExchanges: " << this->NumberOfExchanges << "\n";
  os << indent << "LastExchangeBytes: " << this->LastExchangeBytes << "\n";
  os << indent << "LastExchangeBytesTotal: " << this->LastExchangeBytesTotal << "\n";
  os << indent << "LastExchangeBytesMax: " << this->LastExchangeBytesMax << "\n";
  os << indent << "LastSeamPoints: " << this->LastSeamPoints << "\n";
  os << indent << "LastSeamNeighbors: " << this->LastSeamNeighbors << "\n";
  os << indent << "LastGhostCells: " << this->LastGhostCells << "\n";
}
