// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfaceNormals
 * @brief   point and cell normals of polygon meshes: four weightings,
 *          splitting along sharp edges, consistent and outward orientation
 *
 * vtkSurfaceNormals is a replacement for vtkPolyDataNormals, the VTK
 * adapter of the core's li::SurfaceNormals (li/SurfaceNormals.h: the whole
 * pipeline on spans, with its stages orient, face normals, split, point
 * normals and output; on one piece of a distributed mesh over a
 * li::Communicator, li/SeamExchange.h). The filter fetches the arrays, keeps
 * the core's topology per block, hands out the output arrays and reports. A
 * point normal is the weighted sum of the normals of the polygons around the
 * point (WeightingMode), normalized; a point whose weights are all zero takes
 * the plain average of its polygons' normals. The result never holds NaN and
 * does not depend on the number of threads (bit-identical).
 *
 * Input: vtkPolyData, or any vtkCompositeDataSet of vtkPolyData (e.g.
 * vtkMultiBlockDataSet, vtkPartitionedDataSetCollection): each polydata block
 * is processed on its own and the output has the input's composite structure.
 * A block that is not vtkPolyData is passed through unchanged with a warning
 * (apply vtkDataSetSurfaceFilter to it first).
 *
 * Output:
 * - "Normals" point array (ComputePointNormals) and/or cell array
 *   (ComputeCellNormals), set as the active normals, float or double
 *   (OutputPrecision). An input array of that name is replaced; every other
 *   input point, cell and field array is kept.
 * - Polygons keep their order and their cell data. With Consistency,
 *   AutoOrientNormals or FlipNormals, a polygon's point order may be reversed,
 *   so that each output polygon's right-hand normal is its output normal.
 * - Triangle strips are decomposed into triangles (as vtkTriangleStrip does,
 *   keeping the strip's orientation) and output as polygons after the input
 *   polygons; each triangle gets its strip's cell data. This is what
 *   vtkPolyDataNormals does.
 * - Vertices and lines pass through unchanged with their cell data. Their cell
 *   normals are (0, 0, 0) (vtkPolyDataNormals writes an arbitrary (1, 0, 0)).
 * - With Splitting, points on sharp edges are duplicated; a duplicate gets a
 *   copy of its original point's data (all arrays, vtkGhostType included).
 *   Point numbering of the duplicates is that of the vtkPolyDataNormals of
 *   the VTK this filter is built with: VTK 9.3 changed it (a point's region
 *   with the highest cell id keeps the point, where earlier the lowest did;
 *   the points, normals and cells are the same up to that numbering).
 * - Points stay as they are, except points of another type than float and
 *   double (or not stored as contiguous xyz), which become double points.
 *
 * Degenerate polygons (fewer than 3 points, zero area, repeated or collinear
 * points, NaN/Inf coordinates, ids out of range) contribute nothing, and a
 * point with no valid polygon (also a point used only by vertices or lines)
 * gets the normal (0, 0, 0). Both are counted and reported in one warning each;
 * ReportInvalid flags them in uint8 arrays. Splitting never duplicates a point
 * for a degenerate polygon (vtkPolyDataNormals does, which only adds points
 * without a normal). A mesh without polygons (empty, or
 * lines only) gives a warning and all-zero normals, so that the output always
 * has the same arrays (pieces of a partitioned mesh must agree); an empty
 * piece of several gives no warning (one process may get the whole file).
 *
 * Ghost cells (vtkGhostType) take part in the accumulation like any other
 * cell, so a point on a partition seam gets contributions from the polygons
 * of the neighbouring piece. When the pipeline asks for more than one piece,
 * or the input is composite (its partitions are pieces too, e.g. after
 * vtkGhostCellsGenerator), the filter asks its input for one ghost level more
 * than requested from it (RequestUpdateExtent), so a partitioned mesh gets the
 * normals of the whole mesh at every non-ghost point. Ghost cells and points
 * are kept in the output with their vtkGhostType flags, as other VTK filters
 * do.
 *
 * Distributed without ghost cells (in ParaView 5.11, RedistributeDataSet and
 * Extract Surface provide none even when asked), a vtkPolyData input is made
 * partition-independent by the filter itself (SeamExchange, on by default):
 * when the pipeline asks for several pieces, Controller has more than one
 * process and no process's input has a ghost cell, the processes
 * 1. match the points of their pieces' boundary edges with the other
 *    processes' (by global point ids when every process has them, else by
 *    coordinates within SeamTolerance times the diagonal of the data's
 *    bounds, so that pieces a source or reader makes on its own match; only
 *    boundary points inside the other process's bounding box travel),
 * 2. send each other the polygons around the shared points (one ring: every
 *    polygon at the point, so point normals and the splitting decision there
 *    are complete) with their points, kept as a ghost layer during the
 *    computation only, and
 * 3. with Consistency, agree on the orientation of every connected piece
 *    across the processes: each process orients its piece, the relations
 *    (agree or disagree) of the polygons on either side of the seams are
 *    gathered by every process, and each global piece keeps the orientation
 *    of its seed: the polygon of lowest global cell id (vtkGlobalIds of the
 *    cell data, e.g. RedistributeDataSet's GenerateGlobalCellIds) when every
 *    process has them, which is the serial answer for a mesh read whole and
 *    redistributed, else the lowest (process rank, local polygon id).
 * The output is then exactly the input's cells, the input's points and the
 * split points of the input's cells, with the input's arrays: no ghost cell
 * or point is added, and a seam point appears in each piece that has it,
 * with the same normal. The bytes moved (LastExchangeBytes) are about 300
 * per seam point of a float mesh. One warning (on process 0) states how many
 * boundary points lie on another process's piece boundary but match none of
 * its points (even when other seams matched), and one says when the pipeline
 * asks for several pieces with no controller of more than one process: add
 * a Ghost Cells Generator (or shared points) then. Every process must execute
 * the filter together, as ParaView's pipelines do (a standalone program
 * updating pieces on some processes only sets SeamExchange off or Controller
 * to nullptr). Not covered by the exchange: composite inputs, and
 * AutoOrientNormals (both work per piece as before: with AutoOrientNormals or
 * a composite input, a partitioned mesh must come with ghost cells, or
 * consistently oriented, for its pieces to agree); with
 * NonManifoldTraversal off, an edge that is non-manifold only across
 * processes is crossed like a manifold one. The degenerate polygons and
 * points without a normal that the warnings count include those of the ghost
 * layer.
 *
 * Nothing is computed that the output does not need: no polygon normals or
 * topology unless cell normals, splitting or orientation ask for them, no
 * masks unless ReportInvalid, and with ComputePointNormals and
 * ComputeCellNormals both off the input passes through untouched. A mesh
 * that is already consistently oriented reverses nothing and keeps the
 * input's cell array (Consistency is then one parallel pass over the edges);
 * a mesh without a sharp edge duplicates no point.
 *
 * The topology (the edge structure, and Consistency's result) depends on the
 * cells alone. It is kept, per block, between executions while the block's
 * polygon and strip cell arrays are the same objects with the same
 * modification times and the same storage buffers (address and size: a
 * buffer reallocated without Modified() makes a new topology, so the kept one
 * never reads memory the input gave back) and the number of points is
 * unchanged. A deforming mesh (a time series with fixed connectivity) then
 * re-executes with only the polygon normals, the class (smooth or sharp) of
 * every edge, AutoOrientNormals' volumes and the point normals redone: while
 * no edge changes its class, the split points, their numbering and the
 * output polygons of the last execution are reused (the output has the same
 * vtkCellArray); a class change redoes the split. NumberOfReusedTopologies
 * tells how many blocks reused their topology. The kept topology costs
 * about 30 bytes per polygon corner (a triangle mesh: about 90 bytes per
 * triangle), and the kept polygons 9 bytes per corner; Splitting,
 * Consistency and AutoOrientNormals accept meshes of fewer than 2^30 corners
 * and points (an error names the limit).
 *
 * Progress is reported between the stages (orientation, polygon normals,
 * splitting, point normals, output) and the filter checks for abort between
 * them; a stage itself runs to its end. An aborted execution leaves the output
 * empty.
 *
 * @sa vtkPolyDataNormals vtkTriangleMeshPointNormals vtkImplicitNormals
 */
#ifndef vtkSurfaceNormals_h
#define vtkSurfaceNormals_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkPolyData.h" // for GetOutput

#include <memory> // for std::unique_ptr

class vtkDataArray;
class vtkMultiProcessController;
class vtkPoints;
class vtkUnsignedCharArray;
namespace li
{
class Communicator;
struct SeamLayer;
struct SurfaceNormalsResult;
}

class LOCALILLUMINATIONFILTERS_EXPORT vtkSurfaceNormals : public vtkPassInputTypeAlgorithm
{
public:
  static vtkSurfaceNormals* New();
  vtkTypeMacro(vtkSurfaceNormals, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The output as vtkPolyData, as vtkPolyDataNormals::GetOutput() gives it
   * (nullptr for a composite input, whose output is of the input's type:
   * use GetOutputDataObject(0)).
   */
  vtkPolyData* GetOutput() { return this->GetPolyDataOutput(); }
  vtkPolyData* GetOutput(int port)
  {
    return vtkPolyData::SafeDownCast(this->GetOutputDataObject(port));
  }
  ///@}

  /// How the normals of the polygons around a point are weighted.
  enum WeightingModes
  {
    UNIFORM = 0, ///< each polygon once, as vtkPolyDataNormals
    AREA = 1,    ///< by polygon area, as vtkTriangleMeshPointNormals
    ANGLE = 2,   ///< by the polygon's angle at the point (Thurmer & Wuthrich 1998)
    MAX = 3      ///< sin(angle) / (|e1| |e2|) (Max 1999): exact on a sphere
  };

  ///@{
  /**
   * The weighting of point normals: UNIFORM, AREA, ANGLE or MAX.
   * Default: MAX, the most accurate one measured: on sphere meshes of 1M
   * triangles its mean/max error against the analytic normal is
   * 1.3e-4/4.5e-4 degrees, against 3.9e-4/0.015 (uniform), 6.3e-4/0.014
   * (area) and 3.0e-4/0.0019 (angle); with vertices jittered by a quarter
   * edge 1.5e-4/1.0e-3 against 0.025/0.077, 0.040/0.13 and 0.017/0.058
   * (icospheres; Testing/Benchmarks/REPORT.md has the current figures).
   * It costs one division per corner more than AREA.
   */
  vtkSetClampMacro(WeightingMode, int, UNIFORM, MAX);
  vtkGetMacro(WeightingMode, int);
  void SetWeightingModeToUniform() { this->SetWeightingMode(UNIFORM); }
  void SetWeightingModeToArea() { this->SetWeightingMode(AREA); }
  void SetWeightingModeToAngle() { this->SetWeightingMode(ANGLE); }
  void SetWeightingModeToMax() { this->SetWeightingMode(MAX); }
  const char* GetWeightingModeAsString();
  ///@}

  ///@{
  /**
   * Compute the "Normals" point array. Default: true.
   */
  vtkSetMacro(ComputePointNormals, bool);
  vtkGetMacro(ComputePointNormals, bool);
  vtkBooleanMacro(ComputePointNormals, bool);
  ///@}

  ///@{
  /**
   * Compute the "Normals" cell array (the unit normal of each polygon; (0,0,0)
   * for vertices, lines and degenerate polygons). Default: false.
   */
  vtkSetMacro(ComputeCellNormals, bool);
  vtkGetMacro(ComputeCellNormals, bool);
  vtkBooleanMacro(ComputeCellNormals, bool);
  ///@}

  ///@{
  /**
   * Duplicate points along sharp edges (dihedral angle above FeatureAngle),
   * boundary and non-manifold edges, so that point normals do not blend
   * across them (the look of a cube, a cylinder's rim). Changes the number of
   * points. Only used with ComputePointNormals. Default: true, as
   * vtkPolyDataNormals and ParaView's Generate Surface Normals, so that a
   * pipeline switching filters renders the same; turn it off to keep the
   * input's points (smooth shading, point data aligned with the input).
   */
  vtkSetMacro(Splitting, bool);
  vtkGetMacro(Splitting, bool);
  vtkBooleanMacro(Splitting, bool);
  ///@}

  ///@{
  /**
   * The angle in degrees, in [0, 180], between two polygons' normals above
   * which their shared edge is sharp (Splitting). Default: 30, as
   * vtkPolyDataNormals.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Reverse polygons so that neighbours agree in orientation (each connected
   * piece keeps the orientation of its lowest-id polygon). Default: true, as
   * vtkPolyDataNormals.
   */
  vtkSetMacro(Consistency, bool);
  vtkGetMacro(Consistency, bool);
  vtkBooleanMacro(Consistency, bool);
  ///@}

  ///@{
  /**
   * Make the normals of each closed connected piece point outward (by the sign
   * of its volume), after making it consistent (implies Consistency). An open
   * piece has no outside: it keeps the orientation of most of its input area
   * (a lone triangle is never flipped). See li::AutoOrient. Default: false.
   */
  vtkSetMacro(AutoOrientNormals, bool);
  vtkGetMacro(AutoOrientNormals, bool);
  vtkBooleanMacro(AutoOrientNormals, bool);
  ///@}

  ///@{
  /**
   * Reverse every polygon and so every normal, after the orientation steps
   * (with AutoOrientNormals: inward). Point and cell normals are flipped alike,
   * with or without Consistency. Default: false.
   */
  vtkSetMacro(FlipNormals, bool);
  vtkGetMacro(FlipNormals, bool);
  vtkBooleanMacro(FlipNormals, bool);
  ///@}

  ///@{
  /**
   * Let Consistency and AutoOrientNormals propagate the orientation across
   * non-manifold edges (three or more polygons); off, those edges stop the
   * traversal. Default: true, as vtkPolyDataNormals.
   */
  vtkSetMacro(NonManifoldTraversal, bool);
  vtkGetMacro(NonManifoldTraversal, bool);
  vtkBooleanMacro(NonManifoldTraversal, bool);
  ///@}

  ///@{
  /**
   * Precision of the "Normals" arrays: vtkAlgorithm::SINGLE_PRECISION (float),
   * DOUBLE_PRECISION (double) or DEFAULT_PRECISION (that of the input points;
   * float when the input has none). Sums are always accumulated in double.
   * Default: DEFAULT_PRECISION.
   */
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  ///@{
  /**
   * Add uint8 arrays "InvalidNormals": a point array (1 = the point has no
   * normal) with ComputePointNormals, a cell array (1 = a degenerate polygon;
   * vertices and lines are 0) with ComputeCellNormals. Default: false.
   */
  vtkSetMacro(ReportInvalid, bool);
  vtkGetMacro(ReportInvalid, bool);
  vtkBooleanMacro(ReportInvalid, bool);
  ///@}

  ///@{
  /**
   * Threads (std::thread) of every stage: the topology, the orientation
   * check, polygon normals, splitting, point normals and the output. 0 uses
   * vtkSMPTools::GetEstimatedNumberOfThreads() (1 with VTK's default
   * Sequential backend, the thread pool's size with STDThread or TBB), but at
   * most one thread per li::kItemsPerThread (32768) polygons, so small meshes
   * run on one (li::ResolveThreads, li/Parallel.h: the one policy of the
   * core). The result is bit-identical for every value. The traversal that
   * reverses inconsistent polygons and AutoOrientNormals' volumes are serial.
   * At most li::kMaxThreads (254).
   * Default: 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 254);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * What the last execution found, summed over the blocks of a composite
   * input: degenerate polygons, points without a normal, polygons reversed
   * (by Consistency, AutoOrientNormals and FlipNormals together), points added
   * by Splitting.
   */
  vtkGetMacro(NumberOfDegenerateCells, vtkIdType);
  vtkGetMacro(NumberOfPointsWithoutNormal, vtkIdType);
  vtkGetMacro(NumberOfReversedCells, vtkIdType);
  vtkGetMacro(NumberOfSplitPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Blocks of the last execution whose topology (edge structure and
   * Consistency result) was reused from the execution before, because their
   * cell arrays were unchanged (same objects, modification times and storage
   * buffers) and only points or parameters had changed.
   */
  vtkGetMacro(NumberOfReusedTopologies, vtkIdType);
  ///@}

  ///@{
  /**
   * Make a distributed mesh's normals partition-independent without ghost
   * cells: when the pipeline asks for several pieces, Controller has more
   * than one process and no process's input has ghost cells, the processes
   * exchange one ring of polygons around their shared boundary points and
   * agree on the orientation of the connected pieces (see the class
   * comment). Off: each piece is computed alone. Default: true.
   */
  vtkSetMacro(SeamExchange, bool);
  vtkGetMacro(SeamExchange, bool);
  vtkBooleanMacro(SeamExchange, bool);
  ///@}

  ///@{
  /**
   * When the pieces have no global point ids, two pieces' boundary points
   * are the same point when their coordinates agree within SeamTolerance
   * times the diagonal of the bounds of all pieces' points (and at least 8
   * units in the last place of the largest coordinate, in the points'
   * precision): the pieces that a source or reader makes on its own (e.g.
   * ParaView's Sphere source, whose pieces compute their seam meridian anew)
   * match although their copies of a point differ in the last bits. 0:
   * exact coordinates. In [0, 0.01]. Default: 1e-6.
   */
  vtkSetClampMacro(SeamTolerance, double, 0.0, 0.01);
  vtkGetMacro(SeamTolerance, double);
  ///@}

  ///@{
  /**
   * The processes that the seam exchange runs over. Default:
   * vtkMultiProcessController::GetGlobalController() at construction
   * (nullptr when there is none); nullptr: no exchange.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * The seam exchange of the last execution on this process: bytes sent plus
   * bytes received (0 when no exchange ran), the same summed over the
   * processes and its maximum over them (the same on every process), and the
   * points of this piece that another process has. NumberOfExchanges counts
   * the executions that ran the exchange since the filter was created.
   */
  vtkGetMacro(LastExchangeBytes, vtkIdType);
  vtkGetMacro(LastExchangeBytesTotal, vtkIdType);
  vtkGetMacro(LastExchangeBytesMax, vtkIdType);
  vtkGetMacro(LastSeamPoints, vtkIdType);
  vtkGetMacro(NumberOfExchanges, vtkIdType);
  ///@}

protected:
  vtkSurfaceNormals();
  ~vtkSurfaceNormals() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// One block's cells and the core's topology of them (kept while unchanged).
  struct Block;

  /// Normals of one block (of `pieces` pieces: the seam exchange may run,
  /// collectively over Controller); progress in [progressBegin, progressEnd].
  bool Execute(vtkPolyData* input,
    vtkPolyData* output,
    Block& block,
    double progressBegin,
    double progressEnd,
    int pieces);

  /// Whether the seam exchange may apply (SeamExchange, the options, several
  /// pieces, a controller of several processes); warns when it would but
  /// there is no controller.
  bool SeamsApply(vtkPolyData* input, int pieces);

  /// The exchange's counters and its one warning (collective).
  void ReportSeams(li::Communicator& communicator, const li::SeamLayer& layer, bool byPointIds);

  /// The output from the core's result and arrays; the counters and warnings.
  bool Assemble(vtkPolyData* input,
    vtkPolyData* output,
    Block& block,
    const li::SurfaceNormalsResult& result,
    vtkPoints* points,
    vtkDataArray* pointNormals,
    vtkDataArray* cellNormals,
    vtkUnsignedCharArray* pointMask,
    vtkUnsignedCharArray* cellMask);

  int WeightingMode = MAX;
  bool ComputePointNormals = true;
  bool ComputeCellNormals = false;
  bool Splitting = true;
  double FeatureAngle = 30.0;
  bool Consistency = true;
  bool AutoOrientNormals = false;
  bool FlipNormals = false;
  bool NonManifoldTraversal = true;
  int OutputPrecision = DEFAULT_PRECISION;
  bool ReportInvalid = false;
  int NumberOfThreads = 0;
  bool SeamExchange = true;
  double SeamTolerance = 1e-6;
  vtkMultiProcessController* Controller = nullptr;

  vtkIdType NumberOfDegenerateCells = 0;
  vtkIdType NumberOfPointsWithoutNormal = 0;
  vtkIdType NumberOfReversedCells = 0;
  vtkIdType NumberOfSplitPoints = 0;
  vtkIdType NumberOfReusedTopologies = 0;
  vtkIdType LastExchangeBytes = 0;
  vtkIdType LastExchangeBytesTotal = 0;
  vtkIdType LastExchangeBytesMax = 0;
  vtkIdType LastSeamPoints = 0;
  vtkIdType NumberOfExchanges = 0;

private:
  /// Per block, the topology of the last execution, kept while the block's
  /// cell arrays are unchanged.
  struct Internals;
  std::unique_ptr<Internals> Internal;

  vtkSurfaceNormals(const vtkSurfaceNormals&) = delete;
  void operator=(const vtkSurfaceNormals&) = delete;
};

#endif
