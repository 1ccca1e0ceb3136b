// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SeamExchange.h
 * @brief For a polygon mesh distributed over processes without ghost cells,
 * the one ring of the other processes' polygons around each piece's seam
 * points, and the orientation of its connected pieces resolved across the
 * processes: what li::SurfaceNormals needs on a piece to give the serial
 * answer. The processes talk through li::Communicator (the VTK filter adapts
 * vtkMultiProcessController to it; a test runs ranks as threads).
 *
 * Seam points are the points of a piece's boundary edges (edges of one
 * polygon) that another process has too. Two processes' boundary points are
 * the same point when
 * - every process has global point ids: their ids are equal;
 * - else: their coordinates agree within the tolerance, relative to the data:
 *   tolerance = relativeTolerance (1e-6) times the diagonal of the bounds of
 *   all processes' points, and at least 8 units in the last place of the
 *   largest coordinate in the points' precision (float if any process has
 *   float points). Pieces that a source or reader makes on its own
 *   (ParaView's Sphere and Cylinder sources make each piece's seam meridian
 *   anew, sin(2 pi) != 0) then match although their copies of a point differ
 *   in the last bits. Of several candidates, each point pairs with its
 *   nearest (ties: the lowest index), and only pairs nearest to each other
 *   both ways count, so both processes pair alike.
 *
 * The phases, each a function below (ExchangeSeams runs them in order):
 * 1. FindSeamBoundary: the piece's boundary points, their box, the bounds
 *    of its points.
 * 2. FindSeamPartners (collective): every process's box and the bounds of
 *    its points (16 doubles a process, one all-reduction): the tolerance,
 *    and the processes whose boxes overlap this one's.
 * 3. MatchSeamPoints: each pair of overlapping processes exchanges the keys
 *    of its boundary points inside the other's box (their coordinates: 12
 *    bytes for float points, 24 for double; with global ids 8 bytes more)
 *    and the boundary edges between them (8 bytes each); each side pairs
 *    them. A boundary point that lies on the other piece's boundary
 *    (closer to one of its boundary edges than a quarter of the point's
 *    shortest edge) but pairs with none of its points is an unmatched
 *    interface point: its normal misses that piece's polygons (counted, for
 *    one warning).
 * 4. ExchangeSeamRings: the same pairs exchange the polygons around their
 *    shared points (their points: a shared point as its pair's number, any
 *    other with its key and coordinates; per polygon, 32-bit: its connected
 *    piece, its size and its points in its local orientation); each
 *    process appends what it receives as ghost polygons, ghost points of
 *    several processes merged by key (within the tolerance).
 * 5. ResolveSeamOrientation (collective, one gathering): the totals of
 *    unmatched interface points, and with orientation: each process
 *    lists, for every edge between one of its polygons and a ghost polygon,
 *    whether their local orientations agree (a relation between two
 *    (process, piece) nodes), and every process gathers the nodes and
 *    relations of all (a few integers per piece on a seam); each global
 *    piece keeps the orientation of its seed, the polygon with the lowest
 *    global cell id when every process has global cell ids, else the lowest
 *    (process, local polygon id); a node's flip follows by the relations'
 *    parities (union-find).
 * Pairs exchange in the lexicographic order of (lower rank, higher rank), the
 * lower rank sending first: blocking sends cannot deadlock.
 */
#ifndef LI_SEAM_EXCHANGE_H
#define LI_SEAM_EXCHANGE_H

#include "li/MeshTopology.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace li
{

/**
 * The messages between the processes of one group (MPI ranks) that the seam
 * exchange needs: blocking point-to-point messages of 64-bit words and
 * all-reductions. Every process of the group must call the collective
 * functions in the same order.
 */
class Communicator
{
public:
  virtual ~Communicator() = default;
  virtual int Rank() const = 0;
  virtual int Size() const = 0;
  /// Sends `words` (any length, none included) to process `to`.
  virtual void Send(const std::vector<std::uint64_t>& words, int to) = 0;
  /// Receives the next message from process `from` into `words` (resized).
  virtual void Receive(std::vector<std::uint64_t>& words, int from) = 0;
  enum class Operation : std::uint8_t
  {
    Min,
    Max,
    Sum
  };
  /// Collective: each value becomes its reduction over the processes.
  virtual void AllReduce(Span<std::int64_t> values, Operation operation) = 0;
  virtual void AllReduce(Span<double> values, Operation operation) = 0;
};

/// What the processes decided together before an exchange (PlanSeams).
struct SeamPlan
{
  bool exchange = false;    ///< no process has ghost cells and every piece fits
  bool byPointIds = false;  ///< every process has global point ids
  bool withCellIds = false; ///< every process has global cell ids
};

/**
 * Collective: whether the processes exchange seams (every process has no
 * ghost cells, and every piece fits li::PolygonTopology), and whether every
 * process has global point and cell ids (an empty piece counts as having
 * them).
 */
SeamPlan PlanSeams(Communicator& communicator,
  bool noGhostCells,
  bool fits,
  bool hasPointIds,
  bool hasCellIds);

/// What the exchange of one piece starts from.
template<typename P>
struct SeamInput
{
  /// The piece's polygons and their edges (the cells stay in their input
  /// orientation; `reversed` says which the local orientation reverses).
  const PolygonTopology* topology = nullptr;
  /// The piece's points.
  Span<const Vec3<P>> points;
  /// Global point ids (when SeamPlan::byPointIds), else empty: coordinates.
  Span<const std::int64_t> pointIds;
  /// Orientation to resolve: the local consistent orientation (1 = reversed)
  /// and connected piece of each polygon; both empty: no orientation.
  Span<const std::uint8_t> reversed;
  Span<const std::int64_t> component;
  std::size_t components = 0;
  /// Seed keys of the polygons: global cell ids (SeamPlan::withCellIds), or
  /// empty: the local polygon ids with the process rank.
  Span<const std::int64_t> cellIds;
  bool nonManifoldTraversal = true;
  /// The tolerance of coordinate matching, relative to the diagonal of all
  /// processes' bounds (see the file comment); 0: exact coordinates.
  double relativeTolerance = 1e-6;
};

/// Phase 1: the piece's boundary points and bounds.
struct SeamBoundary
{
  std::vector<std::int64_t> points;        ///< boundary points with finite coordinates, ascending
  double box[6] = { 0, -1, 0, -1, 0, -1 }; ///< their bounds (empty: min > max)
  double bounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< bounds of the piece's finite points
  /// The boundary edges (their two points), in edge order, and the longest.
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  double longestEdge = 0.0;
  bool single = false; ///< float points
  bool hasCells = false;
};

/// Phase 2: the tolerance and the processes to talk to.
struct SeamPartners
{
  double tolerance = 0.0;     ///< absolute, the same on every process
  std::vector<int> ranks;     ///< overlapping processes, ascending
  int processesWithCells = 0; ///< the same on every process
  /// Per process (kBoxValues each): its boundary points, their box (6),
  /// whether it has polygons, its longest boundary edge, the bounds of all
  /// its points (6) and whether they are float.
  std::vector<double> boxes;
  static constexpr std::size_t kBoxValues = 16;
  /// How far outside each other's box two processes look for boundary
  /// points (the same for both): the tolerance, and a quarter of the longer
  /// of their longest boundary edges (the reach of the unmatched test).
  double Margin(int a, int b) const;
};

/// Phase 3: the points this piece shares with each partner.
struct SeamMatches
{
  /// Per partner (SeamPartners::ranks), the shared points as pairs in the
  /// canonical order (by the lower rank's index): this piece's point.
  std::vector<std::vector<std::int64_t>> shared;
  std::size_t seamPoints = 0;      ///< points of this piece that another process has
  std::size_t unmatchedPoints = 0; ///< unmatched interface points of this piece
};

/// The ghost layer, the resolved orientation and what the exchange cost.
struct SeamLayer
{
  /// Ghost points, numbered after the piece's points.
  std::vector<Vec3<double>> ghostPoints;
  /// Ghost polygons (vtkCellArray layout; point ids: the piece's, then the
  /// ghost points), oriented as the global pieces they belong to.
  std::vector<std::int64_t> ghostOffsets{ 0 };
  std::vector<std::int64_t> ghostConnectivity;
  /// Per ghost polygon: the process it comes from and its piece there.
  std::vector<int> ghostOwner;
  std::vector<std::int64_t> ghostPiece;
  /// The polygons of this piece sent to a partner as ghosts (each partner's ascending).
  std::vector<std::int64_t> sentCells;
  /// Final orientation of the piece's polygons (1 = reverse), or empty.
  std::vector<std::uint8_t> reversed;
  std::int64_t bytesSent = 0;
  std::int64_t bytesReceived = 0;
  double tolerance = 0.0;          ///< the absolute tolerance used
  std::size_t seamPoints = 0;      ///< points of this piece that another process has
  std::size_t unmatchedPoints = 0; ///< this piece's unmatched interface points
  std::int64_t unmatchedTotal = 0; ///< over all processes (the same on all)
  int unmatchedProcesses = 0;      ///< processes with unmatched interface points (same on all)
  int processesWithCells = 0;      ///< the same on all
};

/// Phase 1 (local).
template<typename P>
SeamBoundary FindSeamBoundary(const SeamInput<P>& in);

/// Phase 2 (collective).
SeamPartners FindSeamPartners(Communicator& communicator,
  const SeamBoundary& boundary,
  double relativeTolerance,
  SeamLayer& layer);

/// Phase 3 (with each partner).
template<typename P>
SeamMatches MatchSeamPoints(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamBoundary& boundary,
  const SeamPartners& partners,
  SeamLayer& layer);

/// Phase 4 (with each partner that shares points).
template<typename P>
void ExchangeSeamRings(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamPartners& partners,
  const SeamMatches& matches,
  SeamLayer& layer);

/// Phase 5 (collective): the orientation, and the counts for the warning.
template<typename P>
void ResolveSeamOrientation(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamPartners& partners,
  const SeamMatches& matches,
  SeamLayer& layer);

/// Collective: the phases in order. Every process of the communicator calls
/// it once, in the same execution (as ParaView's parallel pipelines do).
template<typename P>
void ExchangeSeams(Communicator& communicator, const SeamInput<P>& in, SeamLayer& layer);

} // namespace li

#endif
