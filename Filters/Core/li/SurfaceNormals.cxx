// SPDX-License-Identifier: BSD-3-Clause
#include "li/SurfaceNormals.h"

#include "li/Parallel.h"

#include <algorithm>
#include <type_traits>

namespace li
{

const char* ToString(SurfaceNormalsStatus status) noexcept
{
  switch (status)
  {
    case SurfaceNormalsStatus::Ok:
      return "ok";
    case SurfaceNormalsStatus::Aborted:
      return "aborted";
    case SurfaceNormalsStatus::OutOfMemory:
      return "out of memory";
    case SurfaceNormalsStatus::TooLarge:
      return "too large for the edge structure";
  }
  return "unknown";
}

/// The memory of a run with seams: the piece with its ghost layer (its
/// topology, points, cells) and what the pipeline writes for it.
struct SurfaceNormalsTopology::SeamScratch
{
  SurfaceNormalsTopology extended;
  Buffer<std::uint64_t> points; ///< Vec3<P> of the extended piece
  Buffer<std::int64_t> offsets;
  Buffer<std::int64_t> connectivity;
  Buffer<std::uint64_t> outPoints; ///< Vec3<P>, when the split adds points
  Buffer<std::uint64_t> pointNormals;
  Buffer<std::uint64_t> cellNormals;
  Buffer<std::uint8_t> invalidPoints;
  Buffer<std::uint8_t> invalidCells;
  Buffer<std::int64_t> kept;
  Buffer<std::int64_t> newId;
};

SurfaceNormalsTopology::SurfaceNormalsTopology() = default;
SurfaceNormalsTopology::~SurfaceNormalsTopology() = default;
SurfaceNormalsTopology::SurfaceNormalsTopology(SurfaceNormalsTopology&&) noexcept = default;
SurfaceNormalsTopology& SurfaceNormalsTopology::operator=(
  SurfaceNormalsTopology&&) noexcept = default;

void SurfaceNormalsTopology::Reset(std::size_t numberOfPoints, const PolygonCells& cells)
{
  this->CellArray = cells;
  this->NumPoints = numberOfPoints;
  this->EdgesBuilt = false;
  this->Traversal = -1;
  this->Reversed.clear();
  this->Component.clear();
  this->Orientation = {};
  this->OrientedStamp = 0;
  this->SplitStamp = 0;
}

template<typename P, typename N>
void SurfaceNormalsArrays<P, N>::Clear()
{
  this->points.clear();
  this->pointNormals.clear();
  this->cellNormals.clear();
  this->invalidPoints.clear();
  this->invalidCells.clear();
}

namespace
{
/// The topology's face-normal scratch of type N.
template<typename N>
Buffer<Vec3<N>>& FaceScratch(Buffer<Vec3<float>>& f, Buffer<Vec3<double>>& d)
{
  if constexpr (std::is_same<N, float>::value)
  {
    (void)d;
    return f;
  }
  else
  {
    (void)f;
    return d;
  }
}

/// valid -> invalid, in place.
void Invert(Span<std::uint8_t> mask)
{
  for (std::uint8_t& v : mask)
  {
    v = v ? 0 : 1;
  }
}
} // namespace

template<typename P, typename N>
SurfaceNormalsStages<P, N>::SurfaceNormalsStages(const SurfaceNormalsSettings& settings,
  SurfaceNormalsTopology& topology,
  Span<const Vec3<P>> points)
  : S(settings)
  , T(topology)
  , Points(points)
{
  this->NumPolys = topology.Cells().Size();
  this->NumThreads = ResolveThreads(settings.threads, this->NumPolys, settings.threadBudget);
  this->WantSplit = settings.splitting && settings.computePointNormals && this->NumPolys > 0;
  this->WantOrientation =
    (settings.consistency || settings.autoOrientNormals) && this->NumPolys > 0;
  this->MeshFits = !(this->WantSplit || this->WantOrientation) ||
    PolygonTopology::Fits(topology.NumberOfPoints(), topology.Cells());
  this->Oriented = topology.Cells();
  this->OutCells = topology.Cells();
  this->R.numberOfPoints = points.size();
}

template<typename P, typename N>
void SurfaceNormalsStages<P, N>::Orient()
{
  if (this->Done >= 1)
  {
    return;
  }
  this->Done = 1;
  SurfaceNormalsTopology& c = this->T;
  if ((this->WantSplit || this->WantOrientation) && !c.EdgesBuilt)
  {
    c.EdgeStructure.Build(c.NumPoints, c.CellArray, this->NumThreads);
    c.EdgesBuilt = true;
  }
  // The reversal flags: Consistency's traversal (it depends on the cells
  // alone: kept), AutoOrientNormals' pieces (on the points), FlipNormals.
  Span<const std::uint8_t> flags;
  if (this->WantOrientation)
  {
    const int traversal = this->S.nonManifoldTraversal ? 1 : 0;
    const bool stale = c.Traversal != traversal;
    if (stale)
    {
      c.Traversal = traversal;
      c.Reversed.assign(this->NumPolys, 0);
      c.Component.clear();
      c.Orientation = {};
    }
    // The traversal runs when AutoOrient needs its pieces, or when the cells
    // need reversing; an oriented mesh is told by one parallel pass.
    const bool needPieces = this->S.autoOrientNormals && c.Component.size() != this->NumPolys;
    if (needPieces ||
      (stale && !IsConsistentlyOriented(c.EdgeStructure, this->S.nonManifoldTraversal)))
    {
      c.Component.resize(this->NumPolys);
      c.Orientation =
        OrientConsistently(c.EdgeStructure, this->S.nonManifoldTraversal, c.Reversed, c.Component);
    }
    flags = c.Reversed;
    if (this->S.autoOrientNormals)
    {
      c.Flags = c.Reversed;
      OrientPieces<P>(this->Points, c.EdgeStructure, c.Component, c.Orientation, c.Flags);
      flags = c.Flags;
    }
  }
  if (this->S.flipNormals && this->NumPolys > 0)
  {
    std::vector<std::uint8_t> flipped(this->NumPolys, 1);
    for (std::size_t i = 0; i < flags.size(); ++i)
    {
      flipped[i] = flags[i] ^ 1;
    }
    c.Flags.swap(flipped);
    flags = c.Flags;
  }
  this->R.reversedCells =
    static_cast<std::size_t>(std::count(flags.begin(), flags.end(), std::uint8_t(1)));
  if (this->R.reversedCells == 0)
  {
    return;
  }
  // The rewrite depends on the flags alone: the last one stands while they do.
  if (c.OrientedStamp == 0 || c.OrientedFlags.size() != flags.size() ||
    !std::equal(flags.begin(), flags.end(), c.OrientedFlags.begin()))
  {
    c.OrientedFlags.assign(flags.begin(), flags.end());
    c.Oriented.resize(c.CellArray.connectivity.size());
    ReverseCells(c.CellArray, flags, c.Oriented, this->NumThreads);
    c.OrientedStamp = ++c.Stamps;
  }
  this->Oriented.connectivity = c.Oriented;
  this->OutCells = this->Oriented;
  this->OutVersion = c.OrientedStamp;
}

template<typename P, typename N>
const PolygonCells& SurfaceNormalsStages<P, N>::OrientedCells()
{
  this->Orient();
  return this->Oriented;
}

template<typename P, typename N>
void SurfaceNormalsStages<P, N>::FaceNormals(Span<Vec3<N>> cellNormals,
  Span<std::uint8_t> invalidCells)
{
  this->Orient();
  if (this->Done >= 2)
  {
    return;
  }
  this->Done = 2;
  Span<Vec3<N>> normals = cellNormals;
  if (normals.empty())
  {
    if (!this->WantSplit)
    {
      return;
    }
    Buffer<Vec3<N>>& scratch = FaceScratch<N>(this->T.FloatFaceNormals, this->T.DoubleFaceNormals);
    scratch.resize(this->NumPolys);
    normals = scratch;
  }
  this->FaceStatistics =
    li::FaceNormals<P, N>(this->Points, this->Oriented, normals, this->NumThreads, invalidCells);
  Invert(invalidCells);
  this->Faces = { normals.data(), normals.size() };
}

template<typename P, typename N>
void SurfaceNormalsStages<P, N>::Split()
{
  this->FaceNormals();
  if (this->Done >= 3)
  {
    return;
  }
  this->Done = 3;
  if (!this->WantSplit)
  {
    return;
  }
  SurfaceNormalsTopology& c = this->T;
  // The split is a function of the oriented cells, the edges' classes and the
  // region order: the last one stands while the orientation, the order and
  // every class do.
  const Span<const std::uint8_t> flags = this->R.reversedCells > 0
    ? Span<const std::uint8_t>(c.OrientedFlags)
    : Span<const std::uint8_t>();
  const bool sameCellsAndOrder = c.SplitStamp != 0 && c.SplitOrder == this->S.regionOrder &&
    c.SplitFlags.size() == flags.size() &&
    std::equal(flags.begin(), flags.end(), c.SplitFlags.begin());
  if (sameCellsAndOrder)
  {
    ClassifyEdges<N>(
      c.EdgeStructure, this->Faces, this->S.featureAngle, this->NumThreads, c.NewClasses, false);
    this->R.splitReused = SameClasses(c.NewClasses, c.Classes);
    if (!this->R.splitReused)
    {
      std::swap(c.NewClasses, c.Classes); // SplitByClasses makes the fan steps
    }
  }
  else
  {
    ClassifyEdges<N>(
      c.EdgeStructure, this->Faces, this->S.featureAngle, this->NumThreads, c.Classes, true);
  }
  if (!this->R.splitReused)
  {
    SplitByClasses(c.EdgeStructure,
      this->Oriented.connectivity,
      c.Classes,
      this->NumThreads,
      this->S.regionOrder,
      c.Split);
    c.SplitFlags.assign(flags.begin(), flags.end());
    c.SplitOrder = this->S.regionOrder;
    c.SplitStamp = ++c.Stamps;
  }
  this->R.splitPoints = c.Split.addedPoints;
  if (c.Split.addedPoints > 0)
  {
    this->OutCells.connectivity = c.Split.connectivity;
    this->OutVersion = c.SplitStamp;
    this->R.originalPoint = c.Split.originalPoint;
    this->R.numberOfPoints = c.Split.originalPoint.size();
  }
}

template<typename P, typename N>
std::size_t SurfaceNormalsStages<P, N>::NumberOfOutputPoints()
{
  this->Split();
  return this->R.numberOfPoints;
}

template<typename P, typename N>
const PolygonCells& SurfaceNormalsStages<P, N>::OutputCells()
{
  this->Split();
  return this->OutCells;
}

template<typename P, typename N>
void SurfaceNormalsStages<P, N>::SplitPoints(Span<Vec3<P>> points)
{
  this->Split();
  const Span<const std::int64_t> original = this->R.originalPoint;
  const Span<const Vec3<P>> in = this->Points;
  ParallelRanges(std::min(points.size(), original.size()),
    this->NumThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        points[i] = in[static_cast<std::size_t>(original[i])];
      }
    });
}

template<typename P, typename N>
void SurfaceNormalsStages<P, N>::PointNormals(Span<const Vec3<P>> points,
  Span<Vec3<N>> normals,
  Span<std::uint8_t> invalidPoints)
{
  this->Split();
  if (this->Done >= 4)
  {
    return;
  }
  this->Done = 4;
  NormalsOptions options;
  options.weighting = this->S.weighting;
  options.doubleAccumulation = true;
  options.threads = this->NumThreads;
  options.workspace = &this->T.Workspace;
  this->PointStatistics =
    li::PointNormals<P, N>(points, this->OutCells, options, normals, invalidPoints);
  Invert(invalidPoints);
  this->HavePointNormals = true;
}

template<typename P, typename N>
SurfaceNormalsResult SurfaceNormalsStages<P, N>::Output()
{
  this->Split();
  this->R.cells = this->OutCells;
  this->R.cellsVersion = this->OutVersion;
  const NormalsStatistics& statistics =
    this->HavePointNormals ? this->PointStatistics : this->FaceStatistics;
  this->R.degenerateCells = statistics.degenerateFaces;
  this->R.pointsWithoutNormal = this->PointStatistics.pointsWithoutNormal;
  this->R.averagedPoints = this->PointStatistics.averagedPoints;
  return this->R;
}

template<typename P, typename N>
SurfaceNormalsResult SurfaceNormals(const SurfaceNormalsSettings& settings,
  SurfaceNormalsTopology& topology,
  Span<const Vec3<P>> points,
  SurfaceNormalsOutput<P, N>& output)
{
  SurfaceNormalsResult stopped;
  stopped.numberOfPoints = points.size();
  if (!settings.computePointNormals && !settings.computeCellNormals)
  {
    stopped.cells = topology.Cells();
    return stopped;
  }
  SurfaceNormalsStages<P, N> stages(settings, topology, points);
  if (!stages.Fits())
  {
    stopped.status = SurfaceNormalsStatus::TooLarge;
    return stopped;
  }
  const auto stop = [&](SurfaceNormalsStatus status)
  {
    stopped.status = status;
    return stopped;
  };
  const std::size_t numPolys = topology.Cells().Size();
  stages.Orient();
  if (!output.Progress(0.25))
  {
    return stop(SurfaceNormalsStatus::Aborted);
  }
  Span<Vec3<N>> cellNormals;
  Span<std::uint8_t> invalidCells;
  if (settings.computeCellNormals)
  {
    cellNormals = output.CellNormals(numPolys);
    invalidCells = settings.reportInvalid ? output.InvalidCells(numPolys) : Span<std::uint8_t>();
    if (cellNormals.size() != numPolys ||
      (settings.reportInvalid && invalidCells.size() != numPolys))
    {
      return stop(SurfaceNormalsStatus::OutOfMemory);
    }
  }
  stages.FaceNormals(cellNormals, invalidCells);
  if (!output.Progress(0.45))
  {
    return stop(SurfaceNormalsStatus::Aborted);
  }
  stages.Split();
  if (!output.Progress(0.6))
  {
    return stop(SurfaceNormalsStatus::Aborted);
  }
  const std::size_t numOut = stages.NumberOfOutputPoints();
  Span<const Vec3<P>> outPoints = points;
  if (numOut != points.size())
  {
    const Span<Vec3<P>> split = output.Points(numOut);
    if (split.size() != numOut)
    {
      return stop(SurfaceNormalsStatus::OutOfMemory);
    }
    stages.SplitPoints(split);
    outPoints = { split.data(), split.size() };
  }
  if (settings.computePointNormals)
  {
    const Span<Vec3<N>> normals = output.PointNormals(numOut);
    const Span<std::uint8_t> invalid =
      settings.reportInvalid ? output.InvalidPoints(numOut) : Span<std::uint8_t>();
    if (normals.size() != numOut || (settings.reportInvalid && invalid.size() != numOut))
    {
      return stop(SurfaceNormalsStatus::OutOfMemory);
    }
    stages.PointNormals(outPoints, normals, invalid);
  }
  return stages.Output();
}

namespace
{
/// n values of type T in a kept buffer of words (its memory reused).
template<typename T>
Span<T> Words(Buffer<std::uint64_t>& words, std::size_t n)
{
  words.resize((n * sizeof(T) + 7) / 8);
  return { reinterpret_cast<T*>(words.data()), n };
}

/// out[i] = in[index[i]].
template<typename T>
void Gather(Span<T> out, Span<const T> in, Span<const std::int64_t> index)
{
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    out[i] = in[static_cast<std::size_t>(index[i])];
  }
}
} // namespace

/// The distributed run's access to a piece's topology.
struct SurfaceNormalsTopologyAccess
{
  using Scratch = SurfaceNormalsTopology::SeamScratch;

  /// An output into the kept memory of a run with seams; its progress goes
  /// to another output, rescaled.
  template<typename P, typename N>
  class KeptOutput : public SurfaceNormalsOutput<P, N>
  {
  public:
    KeptOutput(Scratch& scratch, SurfaceNormalsOutput<P, N>& to, double begin, double end)
      : S(scratch)
      , To(to)
      , Begin(begin)
      , End(end)
    {
    }
    Span<Vec3<P>> Points(std::size_t n) override
    {
      return this->points = Words<Vec3<P>>(this->S.outPoints, n);
    }
    Span<Vec3<N>> PointNormals(std::size_t n) override
    {
      return this->pointNormals = Words<Vec3<N>>(this->S.pointNormals, n);
    }
    Span<Vec3<N>> CellNormals(std::size_t n) override
    {
      return this->cellNormals = Words<Vec3<N>>(this->S.cellNormals, n);
    }
    Span<std::uint8_t> InvalidPoints(std::size_t n) override
    {
      this->S.invalidPoints.resize(n);
      return this->invalidPoints = this->S.invalidPoints;
    }
    Span<std::uint8_t> InvalidCells(std::size_t n) override
    {
      this->S.invalidCells.resize(n);
      return this->invalidCells = this->S.invalidCells;
    }
    bool Progress(double fraction) override
    {
      return this->To.Progress(this->Begin + fraction * (this->End - this->Begin));
    }

    Span<Vec3<P>> points;
    Span<Vec3<N>> pointNormals;
    Span<Vec3<N>> cellNormals;
    Span<std::uint8_t> invalidPoints;
    Span<std::uint8_t> invalidCells;

  private:
    Scratch& S;
    SurfaceNormalsOutput<P, N>& To;
    double Begin;
    double End;
  };

  /// The edge structure and Consistency's traversal with its pieces.
  static void Traverse(SurfaceNormalsTopology& t, bool nonManifoldTraversal, unsigned threads)
  {
    if (!t.EdgesBuilt)
    {
      t.EdgeStructure.Build(t.NumPoints, t.CellArray, threads);
      t.EdgesBuilt = true;
    }
    const int traversal = nonManifoldTraversal ? 1 : 0;
    const std::size_t numPolys = t.CellArray.Size();
    if (t.Traversal != traversal || t.Component.size() != numPolys)
    {
      t.Traversal = traversal;
      t.Reversed.assign(numPolys, 0);
      t.Component.assign(numPolys, 0);
      t.Orientation =
        OrientConsistently(t.EdgeStructure, nonManifoldTraversal, t.Reversed, t.Component);
    }
  }
  static const PolygonTopology& Edges(SurfaceNormalsTopology& t, unsigned threads)
  {
    if (!t.EdgesBuilt)
    {
      t.EdgeStructure.Build(t.NumPoints, t.CellArray, threads);
      t.EdgesBuilt = true;
    }
    return t.EdgeStructure;
  }
  template<typename P, typename N>
  static SurfaceNormalsResult Distributed(Communicator& communicator,
    const SurfaceNormalsSeams& seams,
    const SurfaceNormalsSettings& settings,
    SurfaceNormalsTopology& topology,
    Span<const Vec3<P>> points,
    SurfaceNormalsOutput<P, N>& output,
    SeamLayer& layer)
  {
    const PolygonCells& cells = topology.Cells();
    const std::size_t numPolys = cells.Size();
    const std::size_t numOwn = points.size();
    const unsigned threads = ResolveThreads(settings.threads, numPolys, settings.threadBudget);
    SurfaceNormalsResult result;
    result.numberOfPoints = numOwn;
    result.cells = cells;

    // --- The piece's edges and local orientation (kept in its topology)
    SeamInput<P> in;
    in.points = points;
    in.pointIds = seams.pointIds;
    in.nonManifoldTraversal = settings.nonManifoldTraversal;
    in.relativeTolerance = seams.relativeTolerance;
    if (settings.consistency)
    {
      Traverse(topology, settings.nonManifoldTraversal, threads);
      in.reversed = topology.Reversed;
      in.component = topology.Component;
      in.components = topology.Orientation.components;
      in.cellIds = seams.cellIds;
    }
    in.topology = &Edges(topology, threads);

    // --- The ghost layer and the orientation across the processes
    ExchangeSeams<P>(communicator, in, layer);
    if (!output.Progress(0.2))
    {
      result.status = SurfaceNormalsStatus::Aborted;
      return result;
    }

    // --- The piece with its ghost layer, oriented, in the kept memory (the
    // extended piece changes with every exchange, its memory stays)
    if (!topology.Seam)
    {
      topology.Seam.reset(new Scratch);
    }
    Scratch& kept = *topology.Seam;
    const std::size_t numGhostPoints = layer.ghostPoints.size();
    const std::size_t numExtended = numOwn + numGhostPoints;
    const Span<Vec3<P>> extendedPoints = Words<Vec3<P>>(kept.points, numExtended);
    std::copy(points.begin(), points.end(), extendedPoints.begin());
    for (std::size_t g = 0; g < numGhostPoints; ++g)
    {
      extendedPoints[numOwn + g] = Vec3<P>(layer.ghostPoints[g]);
    }
    const std::size_t ownCorners = cells.connectivity.size();
    const std::size_t numGhostCells = layer.ghostOffsets.size() - 1;
    kept.offsets.resize(numPolys + numGhostCells + 1);
    kept.offsets[0] = 0;
    std::copy(cells.offsets.begin(), cells.offsets.end(), kept.offsets.begin());
    for (std::size_t g = 1; g <= numGhostCells; ++g)
    {
      kept.offsets[numPolys + g] = static_cast<std::int64_t>(ownCorners) + layer.ghostOffsets[g];
    }
    kept.connectivity.resize(ownCorners + layer.ghostConnectivity.size());
    if (layer.reversed.empty())
    {
      std::copy(cells.connectivity.begin(), cells.connectivity.end(), kept.connectivity.begin());
    }
    else
    {
      ReverseCells(
        cells, layer.reversed, Span<std::int64_t>(kept.connectivity.data(), ownCorners), threads);
    }
    std::copy(layer.ghostConnectivity.begin(),
      layer.ghostConnectivity.end(),
      kept.connectivity.begin() + static_cast<std::ptrdiff_t>(ownCorners));

    // --- Its normals, the orientation fixed
    SurfaceNormalsSettings fixed = settings;
    fixed.consistency = false;
    fixed.autoOrientNormals = false;
    fixed.threads = threads;
    kept.extended.Reset(numExtended, { kept.offsets, kept.connectivity });
    KeptOutput<P, N> extended(kept, output, 0.2, 0.9);
    const SurfaceNormalsResult full = SurfaceNormals<P, N>(
      fixed, kept.extended, Span<const Vec3<P>>(extendedPoints.data(), numExtended), extended);
    result.status = full.status;
    if (full.status != SurfaceNormalsStatus::Ok)
    {
      return result;
    }

    // --- The piece's own cells, points and split points
    const std::size_t ownEnd =
      numPolys > 0 ? static_cast<std::size_t>(full.cells.offsets[numPolys]) : 0;
    Buffer<std::int64_t>& keptPoints = kept.kept; // output point -> extended point
    keptPoints.resize(numOwn);
    for (std::size_t p = 0; p < numOwn; ++p)
    {
      keptPoints[p] = static_cast<std::int64_t>(p);
    }
    Buffer<std::int64_t>& newId = kept.newId;
    if (!full.originalPoint.empty())
    {
      newId.assign(full.originalPoint.size(), -1);
      for (std::size_t k = 0; k < ownEnd; ++k)
      {
        const auto p = static_cast<std::size_t>(full.cells.connectivity[k]);
        if (p >= numExtended)
        {
          newId[p] = 0; // marked; numbered below in point order
        }
      }
      for (std::size_t p = numExtended; p < newId.size(); ++p)
      {
        if (newId[p] == 0)
        {
          newId[p] = static_cast<std::int64_t>(keptPoints.size());
          keptPoints.push_back(static_cast<std::int64_t>(p));
        }
      }
    }
    const std::size_t numOut = keptPoints.size();
    result.numberOfPoints = numOut;
    result.splitPoints = numOut - numOwn;
    const std::size_t reversedCells = static_cast<std::size_t>(
      std::count(layer.reversed.begin(), layer.reversed.end(), std::uint8_t(1)));
    result.reversedCells = settings.flipNormals ? numPolys - reversedCells : reversedCells;
    result.degenerateCells = full.degenerateCells;
    result.pointsWithoutNormal = full.pointsWithoutNormal;
    result.averagedPoints = full.averagedPoints;
    const auto outOfMemory = [&]
    {
      result.status = SurfaceNormalsStatus::OutOfMemory;
      return result;
    };
    if (result.splitPoints > 0)
    {
      const Span<Vec3<P>> outPoints = output.Points(numOut);
      if (outPoints.size() != numOut)
      {
        return outOfMemory();
      }
      Gather<Vec3<P>>(outPoints, { extended.points.data(), extended.points.size() }, keptPoints);
      Buffer<std::int64_t>& original = topology.SeamOriginalPoint;
      original.resize(numOut);
      for (std::size_t i = 0; i < numOut; ++i)
      {
        original[i] = full.originalPoint[static_cast<std::size_t>(keptPoints[i])];
      }
      result.originalPoint = original;
    }
    // The normals and masks of the kept points (index `keptPoints`) and of the
    // piece's polygons (the first numPolys of the extended piece).
    const auto put = [&](Span<Vec3<N>> normals,
                       Span<std::uint8_t> invalid,
                       Span<const Vec3<N>> extendedNormals,
                       Span<const std::uint8_t> extendedInvalid,
                       const Buffer<std::int64_t>* index)
    {
      const std::size_t n = index ? index->size() : numPolys;
      if (normals.size() != n || invalid.size() != (settings.reportInvalid ? n : 0))
      {
        return false;
      }
      for (std::size_t i = 0; i < n; ++i)
      {
        const auto from = index ? static_cast<std::size_t>((*index)[i]) : i;
        normals[i] = extendedNormals[from];
        if (settings.reportInvalid)
        {
          invalid[i] = extendedInvalid[from];
        }
      }
      return true;
    };
    if (settings.computePointNormals &&
      !put(output.PointNormals(numOut),
        settings.reportInvalid ? output.InvalidPoints(numOut) : Span<std::uint8_t>(),
        { extended.pointNormals.data(), extended.pointNormals.size() },
        { extended.invalidPoints.data(), extended.invalidPoints.size() },
        &keptPoints))
    {
      return outOfMemory();
    }
    if (settings.computeCellNormals &&
      !put(output.CellNormals(numPolys),
        settings.reportInvalid ? output.InvalidCells(numPolys) : Span<std::uint8_t>(),
        { extended.cellNormals.data(), extended.cellNormals.size() },
        { extended.invalidCells.data(), extended.invalidCells.size() },
        nullptr))
    {
      return outOfMemory();
    }
    if (result.splitPoints > 0 || result.reversedCells > 0)
    {
      Buffer<std::int64_t>& own = topology.SeamConnectivity;
      own.assign(full.cells.connectivity.begin(),
        full.cells.connectivity.begin() + static_cast<std::ptrdiff_t>(ownEnd));
      for (std::int64_t& p : own)
      {
        if (p >= static_cast<std::int64_t>(numExtended))
        {
          p = newId[static_cast<std::size_t>(p)];
        }
      }
      result.cells.connectivity = own;
      result.cellsVersion = ++topology.Stamps;
    }
    return result;
  }
};

template<typename P, typename N>
SurfaceNormalsResult SurfaceNormals(Communicator& communicator,
  const SurfaceNormalsSeams& seams,
  const SurfaceNormalsSettings& settings,
  SurfaceNormalsTopology& topology,
  Span<const Vec3<P>> points,
  SurfaceNormalsOutput<P, N>& output,
  SeamLayer& layer)
{
  return SurfaceNormalsTopologyAccess::Distributed<P, N>(
    communicator, seams, settings, topology, points, output, layer);
}

#define LI_INSTANTIATE_SURFACE_NORMALS(P, N)                                                       \
  template class SurfaceNormalsArrays<P, N>;                                                       \
  template class SurfaceNormalsStages<P, N>;                                                       \
  template SurfaceNormalsResult SurfaceNormals<P, N>(const SurfaceNormalsSettings&,                \
    SurfaceNormalsTopology&,                                                                       \
    Span<const Vec3<P>>,                                                                           \
    SurfaceNormalsOutput<P, N>&);                                                                  \
  template SurfaceNormalsResult SurfaceNormals<P, N>(Communicator&,                                \
    const SurfaceNormalsSeams&,                                                                    \
    const SurfaceNormalsSettings&,                                                                 \
    SurfaceNormalsTopology&,                                                                       \
    Span<const Vec3<P>>,                                                                           \
    SurfaceNormalsOutput<P, N>&,                                                                   \
    SeamLayer&);
LI_INSTANTIATE_SURFACE_NORMALS(float, float)
LI_INSTANTIATE_SURFACE_NORMALS(float, double)
LI_INSTANTIATE_SURFACE_NORMALS(double, float)
LI_INSTANTIATE_SURFACE_NORMALS(double, double)
#undef LI_INSTANTIATE_SURFACE_NORMALS

} // namespace li
