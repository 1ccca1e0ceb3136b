// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceNormals.h
 * @brief Surface Normals, the whole pipeline of vtkSurfaceNormals without
 * VTK: orientation, polygon normals, splitting along sharp edges, point
 * normals and the output, on spans of a polygon mesh; on one piece of a
 * distributed mesh the seams are completed over a li::Communicator
 * (li/SeamExchange.h).
 *
 * The pieces:
 * - li::SurfaceNormalsSettings: the filter's properties, same names and
 *   defaults (the output precision is the template parameter N).
 * - li::SurfaceNormalsTopology: what depends on the cells alone (the edge
 *   structure, Consistency's traversal) and the last execution's rewritten
 *   polygons. The caller keeps it between executions while the cells are
 *   the same; a deforming mesh then redoes only what depends on the points.
 * - li::SurfaceNormalsOutput: where the arrays go. The caller hands out the
 *   storage of each output array when the pipeline asks for it (its size is
 *   known only after the split); li::SurfaceNormalsArrays keeps them in
 *   vectors, the VTK filter hands out VTK arrays. It also hears the progress
 *   between the stages and may stop the pipeline there.
 * - li::SurfaceNormalsStages: the stages as named functions, in their order:
 *   Orient, FaceNormals, Split, PointNormals, Output.
 * - li::SurfaceNormals(): all of them, as the filter runs them.
 *
 * Usage (a mesh of float points, float normals, the defaults):
 * @code
 *   #include "li/SurfaceNormals.h"
 *
 *   std::vector<li::Vec3<float>> points = ...;        // xyz
 *   std::vector<std::int64_t> offsets = { 0, 3, 6 }; // vtkCellArray's layout
 *   std::vector<std::int64_t> connectivity = { 0, 1, 2, 2, 1, 3 };
 *
 *   li::SurfaceNormalsSettings settings;              // Max, Splitting at 30 degrees, Consistency
 *   li::SurfaceNormalsTopology topology;              // keep it while the cells stay
 *   topology.Reset(points.size(), { offsets, connectivity });
 *   li::SurfaceNormalsArrays<float, float> out;
 *   const li::SurfaceNormalsResult result = li::SurfaceNormals<float, float>(
 *     settings, topology, points, out);
 *   // result.cells: the output polygons (reversed and split as needed);
 *   // out.points: the output points when the split added some (else the input's);
 *   // out.pointNormals: one unit normal (or (0, 0, 0)) per output point.
 *
 *   // The points move, the cells stay: only what depends on the points is redone.
 *   for (auto& p : points) p *= 1.01f;
 *   li::SurfaceNormals<float, float>(settings, topology, points, out);
 * @endcode
 *
 * What a re-execution on the same topology redoes:
 * - always: AutoOrientNormals' volumes (they depend on the points), the
 *   polygon normals, the class of every edge (smooth or sharp: one dot
 *   product per edge), the coordinates of the split points and the point
 *   normals;
 * - only when something changed: Consistency's traversal (NonManifoldTraversal
 *   changed), the rewrite of the reversed polygons (the orientation changed),
 *   the split (an edge changed its class, or the orientation changed).
 *   A reused split keeps the point numbering and the rewritten polygons of
 *   the last execution (SurfaceNormalsResult::cellsVersion says so).
 *
 * The result is bit-identical for every thread count, and equal to that of
 * a fresh topology.
 */
#ifndef LI_SURFACE_NORMALS_H
#define LI_SURFACE_NORMALS_H

#include "li/Memory.h"
#include "li/MeshTopology.h"
#include "li/Orientation.h"
#include "li/PointNormals.h"
#include "li/SeamExchange.h"
#include "li/SharpEdges.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace li
{

/// vtkSurfaceNormals' properties (the same names and defaults; see there).
struct SurfaceNormalsSettings
{
  NormalWeighting weighting = NormalWeighting::Max; ///< WeightingMode
  bool computePointNormals = true;                  ///< ComputePointNormals
  bool computeCellNormals = false;                  ///< ComputeCellNormals
  bool splitting = true;                            ///< Splitting (with point normals only)
  double featureAngle = 30.0;                       ///< FeatureAngle, degrees
  /// Which region around a point keeps it when it is split, and so the
  /// numbering of the duplicates (li::RegionOrder; vtkSurfaceNormals: that of
  /// the vtkPolyDataNormals it is built with).
  RegionOrder regionOrder = RegionOrder::LowestCellFirst;
  bool consistency = true;          ///< Consistency
  bool autoOrientNormals = false;   ///< AutoOrientNormals
  bool flipNormals = false;         ///< FlipNormals
  bool nonManifoldTraversal = true; ///< NonManifoldTraversal
  bool reportInvalid = false;       ///< ReportInvalid: the invalid masks
  /// NumberOfThreads: 0 is automatic, at most threadBudget threads and one per
  /// li::kItemsPerThread polygons (li::ResolveThreads).
  unsigned threads = 0;
  /// The automatic budget (the VTK filter: vtkSMPTools' thread count); 0: the hardware's.
  unsigned threadBudget = 0;
};

/// How a run ended.
enum class SurfaceNormalsStatus : std::uint8_t
{
  Ok = 0,
  Aborted,     ///< SurfaceNormalsOutput::Progress returned false
  OutOfMemory, ///< an output array could not be had (an empty span)
  TooLarge     ///< Splitting or orientation on a mesh of 2^30 corners or points or more
};

const char* ToString(SurfaceNormalsStatus status) noexcept;

/**
 * What depends on the cells of one mesh alone, kept by the caller between
 * executions: the edge structure (li::PolygonTopology, built on first use,
 * about 30 bytes per corner), Consistency's traversal, and the polygons
 * the last execution rewrote (reversed, split: 9 bytes per corner each,
 * reused while they stay right, see li/SurfaceNormals.h). Reset it whenever
 * the cells or the number of points change (its views must stay valid
 * until then: the caller owns the cells). One topology per concurrent run.
 */
class SurfaceNormalsTopology
{
public:
  SurfaceNormalsTopology();
  ~SurfaceNormalsTopology();
  SurfaceNormalsTopology(SurfaceNormalsTopology&&) noexcept;
  SurfaceNormalsTopology& operator=(SurfaceNormalsTopology&&) noexcept;

  /// Views the cells of a mesh of numberOfPoints points and forgets
  /// everything derived from the previous ones.
  void Reset(std::size_t numberOfPoints, const PolygonCells& cells);

  std::size_t NumberOfPoints() const noexcept { return this->NumPoints; }
  const PolygonCells& Cells() const noexcept { return this->CellArray; }
  /// Whether the edge structure has been built (a run needed it).
  bool HasEdges() const noexcept { return this->EdgesBuilt; }
  /// The edge structure (empty before a run needed it).
  const PolygonTopology& Edges() const noexcept { return this->EdgeStructure; }

private:
  template<typename P, typename N>
  friend class SurfaceNormalsStages;
  friend struct SurfaceNormalsTopologyAccess;

  PolygonCells CellArray;
  std::size_t NumPoints = 0;
  bool EdgesBuilt = false;
  PolygonTopology EdgeStructure;
  // Consistency's traversal, for NonManifoldTraversal == Traversal (-1: none).
  int Traversal = -1;
  std::vector<std::uint8_t> Reversed;
  std::vector<std::int64_t> Component;
  OrientationStatistics Orientation;
  // The polygons with the reversal flags OrientedFlags applied (stamp 0: none).
  std::vector<std::uint8_t> OrientedFlags;
  Buffer<std::int64_t> Oriented;
  std::uint64_t OrientedStamp = 0;
  // The split of the polygons oriented by SplitFlags, from Classes (stamp 0: none).
  std::vector<std::uint8_t> SplitFlags;
  RegionOrder SplitOrder = RegionOrder::LowestCellFirst; ///< the order it was numbered in
  EdgeClasses Classes;
  EdgeClasses NewClasses;
  SharpEdgeSplit Split;
  std::uint64_t SplitStamp = 0;
  std::uint64_t Stamps = 0; ///< the last stamp given (never reset)
  // Scratch of the stages, kept so that re-executions touch no fresh memory.
  Buffer<Vec3<float>> FloatFaceNormals;
  Buffer<Vec3<double>> DoubleFaceNormals;
  std::vector<std::uint8_t> Flags;
  NormalsWorkspace Workspace;
  // The output of a run with seams (li::SurfaceNormals with a communicator),
  // and the memory of the piece with its ghost layer, kept between runs.
  Buffer<std::int64_t> SeamConnectivity;
  Buffer<std::int64_t> SeamOriginalPoint;
  struct SeamScratch;
  std::unique_ptr<SeamScratch> Seam;
};

/**
 * Where a run puts its arrays. Each function is called at most once per run,
 * with the final size, and returns storage of that size (an empty span when
 * it cannot: the run stops with OutOfMemory). Every element is written.
 */
template<typename P, typename N>
class SurfaceNormalsOutput
{
public:
  virtual ~SurfaceNormalsOutput() = default;
  /// The output points, when the split added points (n = input + added;
  /// the first are the input's). Not called otherwise: the input's stand.
  virtual Span<Vec3<P>> Points(std::size_t n) = 0;
  /// One unit normal (or (0, 0, 0)) per output point (computePointNormals).
  virtual Span<Vec3<N>> PointNormals(std::size_t n) = 0;
  /// One per polygon (computeCellNormals).
  virtual Span<Vec3<N>> CellNormals(std::size_t n) = 0;
  /// 1 for a point without a normal (reportInvalid and computePointNormals).
  virtual Span<std::uint8_t> InvalidPoints(std::size_t n) = 0;
  /// 1 for a degenerate polygon (reportInvalid and computeCellNormals).
  virtual Span<std::uint8_t> InvalidCells(std::size_t n) = 0;
  /// After Orient (0.25), FaceNormals (0.45) and Split (0.6); false stops
  /// the run there (Aborted). The rest is the caller's to report.
  virtual bool Progress(double fraction)
  {
    (void)fraction;
    return true;
  }
};

/// A SurfaceNormalsOutput that keeps the arrays in vectors (empty when not asked for).
template<typename P, typename N>
class SurfaceNormalsArrays : public SurfaceNormalsOutput<P, N>
{
public:
  std::vector<Vec3<P>> points;
  std::vector<Vec3<N>> pointNormals;
  std::vector<Vec3<N>> cellNormals;
  std::vector<std::uint8_t> invalidPoints;
  std::vector<std::uint8_t> invalidCells;

  /// Empties every array (a run calls it first).
  void Clear();
  Span<Vec3<P>> Points(std::size_t n) override { return Sized(this->points, n); }
  Span<Vec3<N>> PointNormals(std::size_t n) override { return Sized(this->pointNormals, n); }
  Span<Vec3<N>> CellNormals(std::size_t n) override { return Sized(this->cellNormals, n); }
  Span<std::uint8_t> InvalidPoints(std::size_t n) override { return Sized(this->invalidPoints, n); }
  Span<std::uint8_t> InvalidCells(std::size_t n) override { return Sized(this->invalidCells, n); }

private:
  template<typename T>
  static Span<T> Sized(std::vector<T>& v, std::size_t n)
  {
    v.resize(n);
    return { v.data(), n };
  }
};

/// What a run produced besides the arrays, and what it met.
struct SurfaceNormalsResult
{
  SurfaceNormalsStatus status = SurfaceNormalsStatus::Ok;
  /// The output polygons: the input's, or polygons the topology owns
  /// (valid until the next run on it or its Reset).
  PolygonCells cells;
  /// Identifies the content of cells: 0 for the input's cells; any other
  /// value is the same as the previous run's exactly when the topology reused
  /// those polygons (no new reversal, no new split).
  std::uint64_t cellsVersion = 0;
  /// Output point -> the input point it copies (the identity, then the split
  /// points); empty when the output points are the input's.
  Span<const std::int64_t> originalPoint;
  std::size_t numberOfPoints = 0;  ///< output points
  std::size_t reversedCells = 0;   ///< by Consistency, AutoOrientNormals and FlipNormals
  std::size_t splitPoints = 0;     ///< points added by the split
  bool splitReused = false;        ///< the split of the last run, no edge changed class
  std::size_t degenerateCells = 0; ///< polygons that contribute no normal
  std::size_t pointsWithoutNormal = 0;
  std::size_t averagedPoints = 0; ///< points with no weight, given the plain average
};

/**
 * The stages of one run, as named functions. Call them in their order
 * (Orient, FaceNormals, Split, PointNormals, Output); each one that was not
 * called runs before the next one asks for it. li::SurfaceNormals calls them
 * with the storage of a SurfaceNormalsOutput; a caller may call them itself
 * (and report progress between them). The stages read the topology's cells
 * and `points`, which must stay valid until Output.
 */
template<typename P, typename N>
class SurfaceNormalsStages
{
public:
  SurfaceNormalsStages(const SurfaceNormalsSettings& settings,
    SurfaceNormalsTopology& topology,
    Span<const Vec3<P>> points);

  /// False when the stages need the edge structure and the mesh is too
  /// large for it (PolygonTopology::Fits): nothing may be called then.
  bool Fits() const noexcept { return this->MeshFits; }
  /// The thread count of every stage (resolved once).
  unsigned Threads() const noexcept { return this->NumThreads; }

  /**
   * 1. The orientation: Consistency's traversal (kept in the topology),
   * AutoOrientNormals' pieces turned outward, FlipNormals; the reversed
   * polygons rewritten (or the last run's rewrite reused).
   */
  void Orient();
  /// The polygons as oriented (the topology's cells when none is reversed).
  const PolygonCells& OrientedCells();

  /**
   * 2. The unit normal of each oriented polygon, into cellNormals when given
   * (size: the number of polygons), else into scratch when Split needs them;
   * invalidCells (optional, same size) receives 1 for a degenerate polygon.
   */
  void FaceNormals(Span<Vec3<N>> cellNormals = {}, Span<std::uint8_t> invalidCells = {});

  /**
   * 3. The split along sharp edges (Splitting with point normals): the class
   * of every edge, then the split, or the last run's when no class changed.
   */
  void Split();
  /// The number of output points (after Split).
  std::size_t NumberOfOutputPoints();
  /// The output polygons (after Split).
  const PolygonCells& OutputCells();
  /// The coordinates of the output points into `points` (size
  /// NumberOfOutputPoints()), when the split added points.
  void SplitPoints(Span<Vec3<P>> points);

  /**
   * 4. The point normals of the output mesh: `points` are the output
   * points (the input's, or what SplitPoints wrote), normals and
   * invalidPoints (optional) one per output point.
   */
  void PointNormals(Span<const Vec3<P>> points,
    Span<Vec3<N>> normals,
    Span<std::uint8_t> invalidPoints = {});

  /// 5. The output polygons, point map and statistics.
  SurfaceNormalsResult Output();

private:
  const SurfaceNormalsSettings& S;
  SurfaceNormalsTopology& T;
  Span<const Vec3<P>> Points;
  std::size_t NumPolys = 0;
  unsigned NumThreads = 1;
  bool WantSplit = false;
  bool WantOrientation = false;
  bool MeshFits = true;
  int Done = 0; ///< the last stage run (0: none)
  PolygonCells Oriented;
  PolygonCells OutCells;
  std::uint64_t OutVersion = 0;
  Span<const Vec3<N>> Faces;
  SurfaceNormalsResult R;
  NormalsStatistics FaceStatistics;
  NormalsStatistics PointStatistics;
  bool HavePointNormals = false;
};

/**
 * The whole pipeline on one mesh, as vtkSurfaceNormals runs it: the stages
 * in order, the arrays from `output`, its Progress between the stages. With
 * computePointNormals and computeCellNormals both off nothing is computed.
 */
template<typename P, typename N>
SurfaceNormalsResult SurfaceNormals(const SurfaceNormalsSettings& settings,
  SurfaceNormalsTopology& topology,
  Span<const Vec3<P>> points,
  SurfaceNormalsOutput<P, N>& output);

/// The seam exchange of a piece (li/SeamExchange.h).
struct SurfaceNormalsSeams
{
  /// Global point ids (when SeamPlan::byPointIds), else empty: coordinates.
  Span<const std::int64_t> pointIds;
  /// Global ids of the polygons, the seeds of the orientation (when
  /// SeamPlan::withCellIds), else empty.
  Span<const std::int64_t> cellIds;
  /// Coordinates match within this times the diagonal of all processes'
  /// bounds (li/SeamExchange.h); 0: exactly.
  double relativeTolerance = 1e-6;
};

/**
 * The pipeline on one piece of a mesh distributed over `communicator`'s
 * processes without ghost cells (collective: every process calls it, with the
 * same settings; SeamPlan decides whether to). The processes exchange one
 * ring of polygons around their shared seam points and, with Consistency,
 * agree on the orientation of each connected piece (li::ExchangeSeams); the
 * piece is computed with that ring as a ghost layer, and the output is the
 * piece's own polygons, its points and the split points of its polygons:
 * every output point's normal is the serial one. AutoOrientNormals is not
 * resolved across the processes and not applied here (the VTK filter runs
 * each piece alone then, and asks for ghost cells). `layer` receives the
 * exchange's figures (bytes, seam and unmatched points). The degenerate
 * polygons and points without a normal counted include the ghost layer's.
 */
template<typename P, typename N>
SurfaceNormalsResult SurfaceNormals(Communicator& communicator,
  const SurfaceNormalsSeams& seams,
  const SurfaceNormalsSettings& settings,
  SurfaceNormalsTopology& topology,
  Span<const Vec3<P>> points,
  SurfaceNormalsOutput<P, N>& output,
  SeamLayer& layer);

} // namespace li

#endif
