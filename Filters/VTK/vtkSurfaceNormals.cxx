// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceNormals.h"

#include "NormalsOutput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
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

#include "li/MeshTopology.h"
#include "li/SurfaceNormals.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkSurfaceNormals);

vtkSurfaceNormals::vtkSurfaceNormals()
  : Workspace(new li::NormalsWorkspace)
{
}
vtkSurfaceNormals::~vtkSurfaceNormals() = default;

namespace
{
static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids");

/// A vtkCellArray as li::PolygonCells: a view of its 64-bit storage, or a
/// converted copy of its 32-bit storage.
struct CellArrayView
{
  std::vector<std::int64_t> offsets;
  std::vector<std::int64_t> connectivity;
  li::PolygonCells cells;

  explicit CellArrayView(vtkCellArray* array)
  {
    if (!array || array->GetNumberOfCells() == 0)
    {
      return;
    }
    if (array->IsStorage64Bit())
    {
      vtkTypeInt64Array* o = array->GetOffsetsArray64();
      vtkTypeInt64Array* c = array->GetConnectivityArray64();
      this->cells.offsets = { reinterpret_cast<const std::int64_t*>(o->GetPointer(0)),
        static_cast<std::size_t>(o->GetNumberOfValues()) };
      this->cells.connectivity = { reinterpret_cast<const std::int64_t*>(c->GetPointer(0)),
        static_cast<std::size_t>(c->GetNumberOfValues()) };
      return;
    }
    vtkTypeInt32Array* o = array->GetOffsetsArray32();
    vtkTypeInt32Array* c = array->GetConnectivityArray32();
    this->offsets.assign(o->GetPointer(0), o->GetPointer(0) + o->GetNumberOfValues());
    this->connectivity.assign(c->GetPointer(0), c->GetPointer(0) + c->GetNumberOfValues());
    this->cells = { this->offsets, this->connectivity };
  }
};

/// A polygon vtkCellArray owning copies of the given arrays.
vtkSmartPointer<vtkCellArray> MakeCellArray(li::Span<const std::int64_t> offsets,
  li::Span<const std::int64_t> connectivity)
{
  vtkNew<vtkTypeInt64Array> o;
  o->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), o->GetPointer(0));
  vtkNew<vtkTypeInt64Array> c;
  c->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), c->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(o, c);
  return cells;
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

template<typename T>
vtkSmartPointer<vtkDataArray> NewVectors(vtkIdType n, const char* name)
{
  auto array = vtkSmartPointer<ArrayOf<T>>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(n);
  array->SetName(name);
  return array;
}

vtkSmartPointer<vtkUnsignedCharArray> NewMask(vtkIdType n)
{
  auto mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
  mask->SetName("InvalidNormals");
  mask->SetNumberOfTuples(n);
  return mask;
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
} // namespace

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

int vtkSurfaceNormals::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

vtkTypeBool vtkSurfaceNormals::ProcessRequest(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkSurfaceNormals::RequestDataObject(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (vtkCompositeDataSet::SafeDownCast(input))
  {
    if (!output || !output->IsA(input->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> newOutput =
        vtkSmartPointer<vtkDataObject>::Take(input->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), newOutput);
    }
    return 1;
  }
  if (!vtkPolyData::SafeDownCast(output))
  {
    outInfo->Set(vtkDataObject::DATA_OBJECT(), vtkSmartPointer<vtkPolyData>::New());
  }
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
    const bool ok = this->Execute(input, output, 0.0, 1.0);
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
  vtkIdType blocks = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    ++blocks;
  }
  vtkIdType block = 0;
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
    const double begin = static_cast<double>(block) / blocks;
    const double end = static_cast<double>(block + 1) / blocks;
    if (!this->Execute(polyData, result, begin, end))
    {
      return 0;
    }
    output->SetDataSet(it, result);
    if (this->CheckAbort())
    {
      break;
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkSurfaceNormals::Execute(vtkPolyData* input,
  vtkPolyData* output,
  double progressBegin,
  double progressEnd)
{
  const auto progress = [&](double f)
  { this->UpdateProgress(progressBegin + f * (progressEnd - progressBegin)); };

  if (!this->ComputePointNormals && !this->ComputeCellNormals)
  {
    output->ShallowCopy(input);
    return true;
  }

  const vtkIdType numPoints = input->GetNumberOfPoints();
  const vtkIdType numVerts = input->GetNumberOfVerts();
  const vtkIdType numLines = input->GetNumberOfLines();
  const vtkIdType numPolys = input->GetNumberOfPolys();
  const vtkIdType numStrips = input->GetNumberOfStrips();
  const vtkIdType firstPoly = numVerts + numLines;

  // --- Points, as float or double --------------------------------------
  vtkSmartPointer<vtkPoints> points = input->GetPoints();
  // The kernels read contiguous xyz: other types and layouts go through a
  // double copy.
  if (points && !vtkFloatArray::FastDownCast(points->GetData()) &&
    !vtkDoubleArray::FastDownCast(points->GetData()))
  {
    auto converted = vtkSmartPointer<vtkPoints>::New();
    converted->SetDataTypeToDouble();
    converted->SetNumberOfPoints(numPoints);
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      converted->SetPoint(i, points->GetPoint(i));
    }
    points = converted;
  }
  const bool doublePoints = points && points->GetDataType() == VTK_DOUBLE;
  bool doubleNormals = this->OutputPrecision == DOUBLE_PRECISION;
  if (this->OutputPrecision == DEFAULT_PRECISION)
  {
    doubleNormals = doublePoints;
  }

  // --- Polygons: the input's, plus the triangles of its strips ------------
  const CellArrayView polyView(input->GetPolys());
  std::vector<std::int64_t> ownOffsets;
  std::vector<std::int64_t> ownConnectivity;
  li::PolygonCells cells = polyView.cells;
  std::vector<vtkIdType> stripOfTriangle; // output polygon - numPolys -> input strip
  if (numStrips > 0)
  {
    ownOffsets.assign(polyView.cells.offsets.begin(), polyView.cells.offsets.end());
    ownConnectivity.assign(polyView.cells.connectivity.begin(), polyView.cells.connectivity.end());
    const CellArrayView stripView(input->GetStrips());
    li::AppendStripTriangles(stripView.cells, ownOffsets, ownConnectivity);
    for (vtkIdType s = 0; s < numStrips; ++s)
    {
      const std::int64_t n = stripView.cells.offsets[s + 1] - stripView.cells.offsets[s];
      stripOfTriangle.insert(
        stripOfTriangle.end(), static_cast<std::size_t>(std::max<std::int64_t>(n - 2, 0)), s);
    }
    cells = { ownOffsets, ownConnectivity };
  }
  const auto numOutPolys = static_cast<vtkIdType>(cells.Size());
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

  li::NormalsOptions options;
  options.weighting = Weighting(this->WeightingMode);
  options.doubleAccumulation = true;
  options.workspace = this->Workspace.get();
  // Automatic: vtkSMPTools' count, but no thread for fewer than kFacesPerThread
  // faces (starting one costs more than it saves; results never depend on it).
  constexpr vtkIdType kFacesPerThread = 32768;
  options.threads = this->NumberOfThreads > 0
    ? static_cast<unsigned>(this->NumberOfThreads)
    : static_cast<unsigned>(std::max<vtkIdType>(1,
        std::min<vtkIdType>(
          vtkSMPTools::GetEstimatedNumberOfThreads(), numOutPolys / kFacesPerThread)));

  const bool wantSplit = this->Splitting && this->ComputePointNormals && numOutPolys > 0;
  const bool wantOrientation = (this->Consistency || this->AutoOrientNormals) && numOutPolys > 0;
  const bool wantFaceNormals = this->ComputeCellNormals || wantSplit;

  vtkSmartPointer<vtkPoints> outPoints = points;
  vtkSmartPointer<vtkCellArray> outPolys = input->GetPolys();
  vtkSmartPointer<vtkDataArray> cellNormals;
  vtkSmartPointer<vtkDataArray> pointNormals;
  vtkSmartPointer<vtkUnsignedCharArray> cellMask;
  vtkSmartPointer<vtkUnsignedCharArray> pointMask;
  std::vector<std::int64_t> originalPoint; // split point -> input point, empty if none
  li::NormalsStatistics faceStatistics;
  li::NormalsStatistics pointStatistics;

  // Returns false when aborted.
  const auto compute = [&](auto pointTag, auto normalTag) -> bool
  {
    using P = decltype(pointTag);
    using N = decltype(normalTag);
    const li::Span<const li::Vec3<P>> pointSpan =
      points ? AsConst(Vectors<P>(points->GetData())) : li::Span<const li::Vec3<P>>();

    // --- Orientation ----------------------------------------------------
    std::unique_ptr<li::PolygonTopology> topology;
    if (wantOrientation || wantSplit)
    {
      topology = std::make_unique<li::PolygonTopology>(pointSpan.size(), cells);
    }
    std::vector<std::uint8_t> reversed;
    if (wantOrientation)
    {
      reversed.resize(cells.Size());
      if (this->AutoOrientNormals)
      {
        li::AutoOrient<P>(pointSpan, *topology, this->NonManifoldTraversal, reversed);
      }
      else
      {
        li::OrientConsistently(*topology, this->NonManifoldTraversal, reversed);
      }
    }
    if (this->FlipNormals && numOutPolys > 0)
    {
      reversed.resize(cells.Size(), 0);
      for (auto& r : reversed)
      {
        r ^= 1;
      }
    }
    const vtkIdType reversedCount = std::count(reversed.begin(), reversed.end(), std::uint8_t(1));
    this->NumberOfReversedCells += reversedCount;
    std::vector<std::int64_t> orientedConnectivity;
    li::PolygonCells oriented = cells;
    if (reversedCount > 0)
    {
      orientedConnectivity = li::ReverseCells(cells, reversed);
      oriented.connectivity = orientedConnectivity;
    }
    progress(0.25);
    if (this->CheckAbort())
    {
      return false;
    }

    // --- Polygon normals ------------------------------------------------
    std::vector<li::Vec3<N>> faceNormalsOwn;
    li::Span<li::Vec3<N>> faceNormals;
    if (this->ComputeCellNormals)
    {
      cellNormals = NewVectors<N>(numOutCells, "Normals");
      li::Span<li::Vec3<N>> all = Vectors<N>(cellNormals);
      std::fill(all.begin(), all.begin() + firstPoly, li::Vec3<N>(N(0)));
      faceNormals = { all.data() + firstPoly, static_cast<std::size_t>(numOutPolys) };
    }
    else if (wantFaceNormals)
    {
      faceNormalsOwn.resize(static_cast<std::size_t>(numOutPolys));
      faceNormals = faceNormalsOwn;
    }
    if (wantFaceNormals)
    {
      li::Span<std::uint8_t> faceValid;
      if (this->ReportInvalid && this->ComputeCellNormals)
      {
        cellMask = NewMask(numOutCells);
        std::fill(cellMask->GetPointer(0), cellMask->GetPointer(0) + numOutCells, 0);
        faceValid = { cellMask->GetPointer(0) + firstPoly, static_cast<std::size_t>(numOutPolys) };
      }
      faceStatistics =
        li::FaceNormals<P, N>(pointSpan, oriented, faceNormals, options.threads, faceValid);
      for (auto& v : faceValid)
      {
        v = v ? 0 : 1; // valid -> mask of invalid
      }
    }
    progress(0.45);
    if (this->CheckAbort())
    {
      return false;
    }

    // --- Splitting ------------------------------------------------------
    li::PolygonCells finalCells = oriented;
    li::SharpEdgeSplit split;
    li::Span<const li::Vec3<P>> finalPoints = pointSpan;
    if (wantSplit)
    {
      split = li::SplitSharpEdges<N>(*topology,
        oriented.connectivity,
        AsConst(faceNormals),
        this->FeatureAngle,
        options.threads);
      if (split.originalPoint.size() > pointSpan.size())
      {
        finalCells.connectivity = split.connectivity;
        outPoints = vtkSmartPointer<vtkPoints>::New();
        outPoints->SetDataType(points->GetDataType());
        outPoints->SetNumberOfPoints(static_cast<vtkIdType>(split.originalPoint.size()));
        li::Span<li::Vec3<P>> gathered = Vectors<P>(outPoints->GetData());
        for (std::size_t i = 0; i < gathered.size(); ++i)
        {
          gathered[i] = pointSpan[static_cast<std::size_t>(split.originalPoint[i])];
        }
        finalPoints = AsConst(gathered);
        originalPoint = std::move(split.originalPoint);
      }
    }
    if (finalCells.connectivity.data() != cells.connectivity.data() || numStrips > 0)
    {
      outPolys = MakeCellArray(finalCells.offsets, finalCells.connectivity);
    }
    progress(0.6);
    if (this->CheckAbort())
    {
      return false;
    }

    // --- Point normals --------------------------------------------------
    if (this->ComputePointNormals)
    {
      const auto n = static_cast<vtkIdType>(finalPoints.size());
      pointNormals = NewVectors<N>(n, "Normals");
      li::Span<std::uint8_t> pointValid;
      if (this->ReportInvalid)
      {
        pointMask = NewMask(n);
        pointValid = { pointMask->GetPointer(0), static_cast<std::size_t>(n) };
      }
      pointStatistics = li::PointNormals<P, N>(
        finalPoints, finalCells, options, Vectors<N>(pointNormals), pointValid);
      for (auto& v : pointValid)
      {
        v = v ? 0 : 1;
      }
    }
    return true;
  };

  bool ok = true;
  if (doublePoints)
  {
    ok = doubleNormals ? compute(double{}, double{}) : compute(double{}, float{});
  }
  else
  {
    ok = doubleNormals ? compute(float{}, double{}) : compute(float{}, float{});
  }
  if (!ok)
  {
    return true; // aborted: the output stays empty
  }
  progress(0.85);

  // --- Output ------------------------------------------------------------
  output->SetPoints(outPoints);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  if (numOutPolys > 0)
  {
    output->SetPolys(outPolys);
  }
  output->GetFieldData()->PassData(input->GetFieldData());

  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  if (originalPoint.empty())
  {
    outPD->PassData(inPD);
  }
  else
  {
    const auto n = static_cast<vtkIdType>(originalPoint.size());
    outPD->CopyAllocate(inPD, n);
    vtkNew<vtkIdList> from;
    vtkNew<vtkIdList> to;
    from->SetNumberOfIds(n);
    to->SetNumberOfIds(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      from->SetId(i, static_cast<vtkIdType>(originalPoint[static_cast<std::size_t>(i)]));
      to->SetId(i, i);
    }
    outPD->CopyData(inPD, from, to);
    this->NumberOfSplitPoints += n - numPoints;
  }

  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  if (numStrips == 0)
  {
    outCD->PassData(inCD);
  }
  else
  {
    // Verts, lines and polygons keep their ids; each strip triangle copies its strip.
    outCD->CopyAllocate(inCD, numOutCells);
    vtkNew<vtkIdList> from;
    vtkNew<vtkIdList> to;
    from->SetNumberOfIds(numOutCells);
    to->SetNumberOfIds(numOutCells);
    const vtkIdType firstStrip = firstPoly + numPolys;
    for (vtkIdType i = 0; i < numOutCells; ++i)
    {
      from->SetId(i,
        i < firstStrip ? i
                       : firstStrip + stripOfTriangle[static_cast<std::size_t>(i - firstStrip)]);
      to->SetId(i, i);
    }
    outCD->CopyData(inCD, from, to);
  }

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

  // --- Report --------------------------------------------------------------
  const li::NormalsStatistics& statistics =
    this->ComputePointNormals ? pointStatistics : faceStatistics;
  this->NumberOfDegenerateCells += static_cast<vtkIdType>(statistics.degenerateFaces);
  if (statistics.degenerateFaces > 0)
  {
    vtkWarningMacro(<< statistics.degenerateFaces << " of " << numOutPolys
                    << " polygons are degenerate (fewer than 3 points, zero area, repeated or "
                       "collinear points, NaN/Inf coordinates or point ids out of range) and "
                       "contribute no normal"
                    << (cellMask ? "; they are flagged in the cell array \"InvalidNormals\"."
                                 : "."));
  }
  if (this->ComputePointNormals)
  {
    this->NumberOfPointsWithoutNormal +=
      static_cast<vtkIdType>(pointStatistics.pointsWithoutNormal);
    if (pointStatistics.pointsWithoutNormal > 0 && numOutPolys > 0)
    {
      vtkWarningMacro(<< pointStatistics.pointsWithoutNormal << " of "
                      << pointNormals->GetNumberOfTuples()
                      << " points are used by no valid polygon and have no normal; they were given "
                         "(0, 0, 0)"
                      << (pointMask ? " and flagged in the point array \"InvalidNormals\"." : "."));
    }
  }
  progress(1.0);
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
}
