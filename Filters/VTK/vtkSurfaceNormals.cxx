// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceNormals.h"

#include "ArrayRecycler.h"
#include "ControllerCommunicator.h"
#include "NormalsOutput.h"
#include "PolyDataArrays.h"
#include "VtkCompatibility.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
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
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include "li/Parallel.h"
#include "li/SurfaceNormals.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <sstream>
#include <type_traits>
#include <vector>

namespace
{
using li::vtk::detail::CopyCellData;
using li::vtk::detail::FloatOrDoublePoints;
using li::vtk::detail::GatherPointData;
using li::vtk::detail::KeyOf;
using li::vtk::detail::NewIdArray;
using li::vtk::detail::StorageKey;
using li::vtk::detail::ViewCells;

template<typename T>
using ArrayOf = std::conditional_t<std::is_same<T, float>::value, vtkFloatArray, vtkDoubleArray>;

template<typename T>
li::Span<li::Vec3<T>> Vectors(vtkDataArray* array)
{
  auto* typed = ArrayOf<T>::FastDownCast(array);
  return { reinterpret_cast<li::Vec3<T>*>(typed->GetPointer(0)),
    static_cast<std::size_t>(typed->GetNumberOfTuples()) };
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

/**
 * Where li::SurfaceNormals writes for a VTK output: VTK arrays (64-byte
 * aligned, huge pages from 2 MiB), cell arrays with zeros for the vertices and
 * lines before the polygons; progress and abort through the filter.
 */
template<typename P, typename N>
class VtkOutput : public li::SurfaceNormalsOutput<P, N>
{
public:
  VtkOutput(vtkAlgorithm* filter, vtkIdType firstPoly, double begin, double end)
    : Filter(filter)
    , FirstPoly(firstPoly)
    , Begin(begin)
    , End(end)
  {
  }

  li::Span<li::Vec3<P>> Points(std::size_t n) override
  {
    vtkSmartPointer<vtkDataArray> data = NewVectors<P>(n, nullptr);
    if (!data)
    {
      return {};
    }
    this->points = vtkSmartPointer<vtkPoints>::New();
    this->points->SetData(data);
    return Vectors<P>(data);
  }
  li::Span<li::Vec3<N>> PointNormals(std::size_t n) override
  {
    this->pointNormals = NewVectors<N>(n, "Normals");
    return this->pointNormals ? Vectors<N>(this->pointNormals) : li::Span<li::Vec3<N>>();
  }
  li::Span<li::Vec3<N>> CellNormals(std::size_t n) override
  {
    this->cellNormals = NewVectors<N>(static_cast<std::size_t>(this->FirstPoly) + n, "Normals");
    if (!this->cellNormals)
    {
      return {};
    }
    const li::Span<li::Vec3<N>> all = Vectors<N>(this->cellNormals);
    std::fill(all.begin(), all.begin() + this->FirstPoly, li::Vec3<N>(N(0)));
    return { all.data() + this->FirstPoly, n };
  }
  li::Span<std::uint8_t> InvalidPoints(std::size_t n) override
  {
    this->pointMask = NewMask(static_cast<vtkIdType>(n));
    return { this->pointMask->GetPointer(0), n };
  }
  li::Span<std::uint8_t> InvalidCells(std::size_t n) override
  {
    this->cellMask = NewMask(this->FirstPoly + static_cast<vtkIdType>(n));
    std::fill(this->cellMask->GetPointer(0), this->cellMask->GetPointer(0) + this->FirstPoly, 0);
    return { this->cellMask->GetPointer(0) + this->FirstPoly, n };
  }
  bool Progress(double fraction) override
  {
    this->Filter->UpdateProgress(this->Begin + fraction * (this->End - this->Begin));
    return !li::vtk::CheckAbort(this->Filter);
  }

  vtkSmartPointer<vtkPoints> points; ///< when the split added points
  vtkSmartPointer<vtkDataArray> pointNormals;
  vtkSmartPointer<vtkDataArray> cellNormals;
  vtkSmartPointer<vtkUnsignedCharArray> pointMask;
  vtkSmartPointer<vtkUnsignedCharArray> cellMask;

private:
  template<typename T>
  static vtkSmartPointer<vtkDataArray> NewVectors(std::size_t n, const char* name)
  {
    return li::vtk::detail::ArrayRecycler::NewArray(
      std::is_same<T, float>::value ? VTK_FLOAT : VTK_DOUBLE, name, 3, static_cast<vtkIdType>(n));
  }
  static vtkSmartPointer<vtkUnsignedCharArray> NewMask(vtkIdType n)
  {
    auto mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
    mask->SetName("InvalidNormals");
    mask->SetNumberOfTuples(n);
    return mask;
  }

  vtkAlgorithm* Filter;
  vtkIdType FirstPoly;
  double Begin;
  double End;
};
} // namespace

/**
 * The cells of one block and what depends on them alone (the core's
 * li::SurfaceNormalsTopology), kept between executions while the block's
 * polygon and strip cell arrays are the same objects with the same
 * modification times and the same storage buffers (address and size: a
 * buffer reallocated without Modified() is a new key, so the topology never
 * reads memory the input gave back), and the number of points is the same.
 */
struct vtkSurfaceNormals::Block
{
  vtkSmartPointer<vtkCellArray> polys; ///< held, so that its identity stays unique
  vtkSmartPointer<vtkCellArray> strips;
  vtkMTimeType polysTime = 0;
  vtkMTimeType stripsTime = 0;
  StorageKey polysStorage;
  StorageKey stripsStorage;
  vtkIdType numberOfPoints = -1;

  // The polygons: the input's (viewed, or converted from 32-bit), then the
  // triangles of its strips.
  std::vector<std::int64_t> ownOffsets;
  std::vector<std::int64_t> ownConnectivity;
  std::vector<vtkIdType> stripOfTriangle; ///< output polygon - polygons -> input strip
  li::SurfaceNormalsTopology topology;
  /// The output polygons of the last execution, for the core's cellsVersion.
  vtkSmartPointer<vtkCellArray> outputPolys;
  std::uint64_t outputVersion = 0;

  bool Matches(vtkPolyData* input) const
  {
    const auto time = [](vtkCellArray* a) { return a ? a->GetMTime() : 0; };
    return this->numberOfPoints == input->GetNumberOfPoints() && this->polys == input->GetPolys() &&
      this->strips == input->GetStrips() && this->polysTime == time(input->GetPolys()) &&
      this->stripsTime == time(input->GetStrips()) &&
      this->polysStorage == KeyOf(input->GetPolys()) &&
      this->stripsStorage == KeyOf(input->GetStrips());
  }

  /// A new key: the input's cells, viewed.
  void Reset(vtkPolyData* input)
  {
    this->polys = input->GetPolys();
    this->strips = input->GetStrips();
    this->polysTime = this->polys ? this->polys->GetMTime() : 0;
    this->stripsTime = this->strips ? this->strips->GetMTime() : 0;
    this->polysStorage = KeyOf(this->polys);
    this->stripsStorage = KeyOf(this->strips);
    this->numberOfPoints = input->GetNumberOfPoints();
    this->outputPolys = nullptr;
    this->stripOfTriangle.clear();
    li::PolygonCells cells = ViewCells(this->polys, this->ownOffsets, this->ownConnectivity);
    const vtkIdType numStrips = input->GetNumberOfStrips();
    if (numStrips > 0)
    {
      if (this->ownOffsets.empty())
      {
        this->ownOffsets.assign(cells.offsets.begin(), cells.offsets.end());
        this->ownConnectivity.assign(cells.connectivity.begin(), cells.connectivity.end());
      }
      std::vector<std::int64_t> stripOffsets;
      std::vector<std::int64_t> stripConnectivity;
      const li::PolygonCells strips = ViewCells(this->strips, stripOffsets, stripConnectivity);
      li::AppendStripTriangles(strips, this->ownOffsets, this->ownConnectivity);
      for (vtkIdType s = 0; s < numStrips; ++s)
      {
        const std::int64_t n = strips.offsets[s + 1] - strips.offsets[s];
        this->stripOfTriangle.insert(this->stripOfTriangle.end(),
          static_cast<std::size_t>(std::max<std::int64_t>(n - 2, 0)),
          s);
      }
      cells = { this->ownOffsets, this->ownConnectivity };
    }
    this->topology.Reset(static_cast<std::size_t>(this->numberOfPoints), cells);
  }

  /// Makes the block's key the input's; true when the topology is reused.
  bool Update(vtkPolyData* input)
  {
    if (this->Matches(input))
    {
      return true;
    }
    this->Reset(input);
    return false;
  }
};

struct vtkSurfaceNormals::Internals
{
  std::vector<Block> Blocks;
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
    using SDDP = vtkStreamingDemandDrivenPipeline;
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
      ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
      : 1;
    const bool ok = this->Execute(input, output, this->Internal->Blocks[0], 0.0, 1.0, pieces);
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
    if (!this->Execute(polyData, result, this->Internal->Blocks[block], begin, end, 1))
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

bool vtkSurfaceNormals::SeamsApply(vtkPolyData* input, int pieces)
{
  const bool needed = (this->ComputePointNormals || this->Consistency) &&
    (this->ComputePointNormals || this->ComputeCellNormals) && !this->AutoOrientNormals;
  if (!this->SeamExchange || !needed || pieces <= 1)
  {
    return false;
  }
  if (!this->Controller || this->Controller->GetNumberOfProcesses() <= 1)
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
    return false;
  }
  return true;
}

bool vtkSurfaceNormals::Execute(vtkPolyData* input,
  vtkPolyData* output,
  Block& block,
  double progressBegin,
  double progressEnd,
  int pieces)
{
  if (!this->ComputePointNormals && !this->ComputeCellNormals)
  {
    output->ShallowCopy(input);
    return true;
  }
  // --- Input: points as float or double, the polygons (kept with the topology)
  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkSmartPointer<vtkPoints> points = FloatOrDoublePoints(input);
  const bool reused = block.Update(input);
  const li::PolygonCells& cells = block.topology.Cells();
  const auto numPolys = static_cast<vtkIdType>(cells.Size());

  li::SurfaceNormalsSettings settings;
  settings.weighting = Weighting(this->WeightingMode);
  settings.computePointNormals = this->ComputePointNormals;
  settings.computeCellNormals = this->ComputeCellNormals;
  settings.splitting = this->Splitting;
  settings.featureAngle = this->FeatureAngle;
  settings.regionOrder = li::vtk::PolyDataNormalsRegionOrder();
  settings.consistency = this->Consistency;
  settings.autoOrientNormals = this->AutoOrientNormals;
  settings.flipNormals = this->FlipNormals;
  settings.nonManifoldTraversal = this->NonManifoldTraversal;
  settings.reportInvalid = this->ReportInvalid;
  settings.threads = static_cast<unsigned>(this->NumberOfThreads);
  settings.threadBudget =
    static_cast<unsigned>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));

  // --- Distributed without ghost cells: the processes decide together.
  std::unique_ptr<li::vtk::detail::ControllerCommunicator> communicator;
  li::SeamPlan plan;
  vtkDataArray* pointIds = input->GetPointData()->GetGlobalIds();
  vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds();
  if (this->SeamsApply(input, pieces))
  {
    communicator.reset(new li::vtk::detail::ControllerCommunicator(this->Controller));
    const bool empty = numPoints == 0 && numPolys == 0;
    plan = li::PlanSeams(*communicator,
      !input->HasAnyGhostCells(),
      li::PolygonTopology::Fits(static_cast<std::size_t>(numPoints), cells),
      empty || pointIds,
      empty || cellIds);
  }
  this->NumberOfReusedTopologies += reused ? 1 : 0;
  if (numPoints == 0 && firstPoly + numPolys == 0)
  {
    // One piece of several may be empty (a reader that gives one process the
    // whole file): no warning on every other process.
    if (pieces <= 1)
    {
      vtkWarningMacro("The input is empty (no points, no cells): the output is empty.");
    }
  }
  else if (numPolys == 0)
  {
    vtkWarningMacro("The input has no polygons or triangle strips ("
      << numPoints << " points, " << input->GetNumberOfVerts() << " vertices, "
      << input->GetNumberOfLines()
      << " lines): there is no surface to take normals of; every \"Normals\" tuple is (0, 0, 0).");
  }

  const bool doublePoints = points && points->GetDataType() == VTK_DOUBLE;
  const bool doubleNormals = this->OutputPrecision == DOUBLE_PRECISION ||
    (this->OutputPrecision == DEFAULT_PRECISION && doublePoints);
  const auto run = [&](auto pointTag, auto normalTag)
  {
    using P = decltype(pointTag);
    using N = decltype(normalTag);
    VtkOutput<P, N> out(
      this, firstPoly, progressBegin, progressBegin + 0.9 * (progressEnd - progressBegin));
    const li::Span<const li::Vec3<P>> in = points
      ? li::Span<const li::Vec3<P>>(
          Vectors<P>(points->GetData()).data(), static_cast<std::size_t>(numPoints))
      : li::Span<const li::Vec3<P>>();
    li::SurfaceNormalsResult result;
    if (plan.exchange)
    {
      // The global ids the seams use: of the points, and of the polygons (the
      // strips' triangles take their strip's).
      std::vector<std::int64_t> globalPoints;
      std::vector<std::int64_t> globalPolygons;
      li::SurfaceNormalsSeams seams;
      seams.relativeTolerance = this->SeamTolerance;
      if (plan.byPointIds && pointIds)
      {
        globalPoints.resize(static_cast<std::size_t>(numPoints));
        for (vtkIdType i = 0; i < numPoints; ++i)
        {
          globalPoints[static_cast<std::size_t>(i)] =
            static_cast<std::int64_t>(pointIds->GetComponent(i, 0));
        }
        seams.pointIds = globalPoints;
      }
      if (plan.withCellIds && cellIds)
      {
        const vtkIdType numInputPolys = input->GetNumberOfPolys();
        globalPolygons.resize(static_cast<std::size_t>(numPolys));
        for (vtkIdType i = 0; i < numPolys; ++i)
        {
          const vtkIdType cell = i < numInputPolys ? firstPoly + i
                                                   : firstPoly + numInputPolys +
              block.stripOfTriangle[static_cast<std::size_t>(i - numInputPolys)];
          globalPolygons[static_cast<std::size_t>(i)] =
            static_cast<std::int64_t>(cellIds->GetComponent(cell, 0));
        }
        seams.cellIds = globalPolygons;
      }
      li::SeamLayer layer;
      result =
        li::SurfaceNormals<P, N>(*communicator, seams, settings, block.topology, in, out, layer);
      this->ReportSeams(*communicator, layer, plan.byPointIds);
    }
    else
    {
      result = li::SurfaceNormals<P, N>(settings, block.topology, in, out);
    }
    return this->Assemble(input,
      output,
      block,
      result,
      out.points ? out.points : points,
      out.pointNormals,
      out.cellNormals,
      out.pointMask,
      out.cellMask);
  };
  const bool ok = doublePoints ? (doubleNormals ? run(double{}, double{}) : run(double{}, float{}))
                               : (doubleNormals ? run(float{}, double{}) : run(float{}, float{}));
  this->UpdateProgress(progressEnd);
  return ok;
}

void vtkSurfaceNormals::ReportSeams(li::Communicator& communicator,
  const li::SeamLayer& layer,
  bool byPointIds)
{
  ++this->NumberOfExchanges;
  this->LastExchangeBytes = layer.bytesSent + layer.bytesReceived;
  this->LastSeamPoints = static_cast<vtkIdType>(layer.seamPoints);
  // The traffic of all processes, so that process 0 (ParaView's information
  // properties) can tell it.
  std::int64_t sum = this->LastExchangeBytes;
  std::int64_t max = this->LastExchangeBytes;
  communicator.AllReduce(li::Span<std::int64_t>(&sum, 1), li::Communicator::Operation::Sum);
  communicator.AllReduce(li::Span<std::int64_t>(&max, 1), li::Communicator::Operation::Max);
  this->LastExchangeBytesTotal = static_cast<vtkIdType>(sum);
  this->LastExchangeBytesMax = static_cast<vtkIdType>(max);
  if (layer.unmatchedTotal > 0 && communicator.Rank() == 0)
  {
    std::ostringstream how;
    if (byPointIds)
    {
      how << "by global point id";
    }
    else if (layer.tolerance > 0.0)
    {
      how << "by coordinates within " << layer.tolerance;
    }
    else
    {
      how << "by exact coordinates";
    }
    vtkWarningMacro(<< layer.unmatchedTotal << " piece boundary points on "
                    << layer.unmatchedProcesses << " of " << layer.processesWithCells
                    << " processes with polygons lie on another process's piece boundary but match "
                       "none of its points ("
                    << how.str()
                    << "): the normals there miss the neighbouring polygons. Give the pieces "
                       "shared points (global point ids, or the same coordinates"
                    << (!byPointIds ? ", or a larger SeamTolerance" : "")
                    << "), or add a Ghost Cells Generator before Surface Normals.");
  }
}

bool vtkSurfaceNormals::Assemble(vtkPolyData* input,
  vtkPolyData* output,
  Block& block,
  const li::SurfaceNormalsResult& result,
  vtkPoints* points,
  vtkDataArray* pointNormals,
  vtkDataArray* cellNormals,
  vtkUnsignedCharArray* pointMask,
  vtkUnsignedCharArray* cellMask)
{
  const vtkIdType numPolys = static_cast<vtkIdType>(block.topology.Cells().Size());
  switch (result.status)
  {
    case li::SurfaceNormalsStatus::Ok:
      break;
    case li::SurfaceNormalsStatus::Aborted:
      return true; // the output stays empty
    case li::SurfaceNormalsStatus::TooLarge:
      vtkErrorMacro("The mesh has " << input->GetNumberOfPoints() << " points and "
                                    << block.topology.Cells().connectivity.size()
                                    << " polygon corners: Splitting, Consistency and "
                                       "AutoOrientNormals handle fewer than 2^30 of each. Turn "
                                       "them off for this mesh.");
      return false;
    case li::SurfaceNormalsStatus::OutOfMemory:
      vtkErrorMacro("Out of memory: an output array of " << result.numberOfPoints << " points or "
                                                         << numPolys << " polygons failed.");
      return false;
  }
  const unsigned threads = li::ResolveThreads(static_cast<unsigned>(this->NumberOfThreads),
    static_cast<std::size_t>(numPolys),
    static_cast<unsigned>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())));

  // --- Geometry: the points, vertices and lines, the polygons
  output->SetPoints(points);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  if (numPolys > 0)
  {
    vtkCellArray* inputPolys = input->GetPolys();
    if (result.cellsVersion == 0 && input->GetNumberOfStrips() == 0)
    {
      output->SetPolys(inputPolys);
    }
    else if (block.outputPolys && block.outputVersion == result.cellsVersion)
    {
      output->SetPolys(block.outputPolys); // the polygons of the last execution
    }
    else
    {
      vtkSmartPointer<vtkDataArray> offsets =
        input->GetNumberOfStrips() == 0 && inputPolys->IsStorage64Bit()
        ? vtkSmartPointer<vtkDataArray>(inputPolys->GetOffsetsArray64())
        : NewIdArray(result.cells.offsets, threads);
      vtkSmartPointer<vtkDataArray> connectivity = NewIdArray(result.cells.connectivity, threads);
      if (!offsets || !connectivity)
      {
        vtkErrorMacro("Out of memory: the output polygons (" << result.cells.connectivity.size()
                                                             << " corners) failed.");
        return false;
      }
      block.outputPolys = vtkSmartPointer<vtkCellArray>::New();
      block.outputPolys->SetData(offsets, connectivity);
      block.outputVersion = result.cellsVersion;
      output->SetPolys(block.outputPolys);
    }
  }

  // --- The input's arrays, then the normals
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkPointData* outPD = output->GetPointData();
  if (result.originalPoint.empty())
  {
    outPD->PassData(input->GetPointData());
  }
  else
  {
    GatherPointData(input->GetPointData(), outPD, result.originalPoint, threads);
  }
  vtkCellData* outCD = output->GetCellData();
  CopyCellData(input, outCD, block.stripOfTriangle);
  if (pointNormals)
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outPD, pointNormals);
    if (pointMask)
    {
      outPD->AddArray(pointMask);
    }
  }
  if (cellNormals)
  {
    li::vtk::detail::SetNormalsKeepingPrevious(outCD, cellNormals);
    if (cellMask)
    {
      outCD->AddArray(cellMask);
    }
  }

  // --- Report
  this->NumberOfReversedCells += static_cast<vtkIdType>(result.reversedCells);
  this->NumberOfSplitPoints += static_cast<vtkIdType>(result.splitPoints);
  this->NumberOfDegenerateCells += static_cast<vtkIdType>(result.degenerateCells);
  if (result.degenerateCells > 0)
  {
    vtkWarningMacro(<< result.degenerateCells << " of " << numPolys
                    << " polygons are degenerate (fewer than 3 points, zero area, repeated or "
                       "collinear points, NaN/Inf coordinates or point ids out of range) and "
                       "contribute no normal"
                    << (cellMask ? "; they are flagged in the cell array \"InvalidNormals\"."
                                 : "."));
  }
  if (this->ComputePointNormals)
  {
    this->NumberOfPointsWithoutNormal += static_cast<vtkIdType>(result.pointsWithoutNormal);
    if (result.pointsWithoutNormal > 0 && numPolys > 0)
    {
      vtkWarningMacro(<< result.pointsWithoutNormal << " of " << result.numberOfPoints
                      << " points have no normal (used by no valid polygon, or their polygons' "
                         "normals cancel); they were given (0, 0, 0)"
                      << (pointMask ? " and flagged in the point array \"InvalidNormals\"." : "."));
    }
  }
  return true;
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
  os << indent << "SeamTolerance: " << this->SeamTolerance << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfExchanges: " << this->NumberOfExchanges << "\n";
  os << indent << "LastExchangeBytes: " << this->LastExchangeBytes << "\n";
  os << indent << "LastExchangeBytesTotal: " << this->LastExchangeBytesTotal << "\n";
  os << indent << "LastExchangeBytesMax: " << this->LastExchangeBytesMax << "\n";
  os << indent << "LastSeamPoints: " << this->LastSeamPoints << "\n";
}
