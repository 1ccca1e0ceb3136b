// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReferenceTopology.h
 * @brief The first implementation of the mesh topology (cells around points,
 * edge neighbours found by intersecting two points' cell lists, orientation
 * and splitting on top), kept in the tests only as the reference that
 * li/MeshTopology.h, li/Orientation.h and li/SharpEdges.h must reproduce
 * bit for bit. Quadratic in a point's valence and serial: never use it in
 * product code.
 *
 * Cells use vtkCellArray's layout (li::PolygonCells). Every function here is
 * deterministic: cells are visited in ascending id order and the cells around
 * a point are listed in ascending id order, so the same input always gives the
 * same output. All are serial except SplitSharpEdges, which may use threads
 * with a result independent of their number.
 *
 * Conventions:
 * - An edge {a, b} of a cell is a pair of consecutive points of the cell
 *   (the last point is followed by the first); a != b. Repeated consecutive
 *   points (a zero-length edge) make no edge.
 * - Reversing a cell reverses its whole point list (p0 p1 ... pn-1 becomes
 *   pn-1 ... p1 p0), as vtkPolyData::ReverseCell does.
 * - Point ids outside [0, numberOfPoints) are ignored by the topology (the
 *   cell is not linked to them); they are left unchanged when rewriting.
 */
#ifndef LI_REFERENCE_TOPOLOGY_H
#define LI_REFERENCE_TOPOLOGY_H

#include "li/PointNormals.h"
#include "li/SharpEdges.h" // li::RegionOrder
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace li
{
namespace reference
{

/// Undirected edges of a mesh by the number of cells that share them.
struct EdgeStatistics
{
  std::size_t boundary = 0;    ///< used by one cell
  std::size_t manifold = 0;    ///< used by two cells
  std::size_t nonManifold = 0; ///< used by three or more cells
};

/**
 * The cells around each point of a polygon mesh (vtkPolyData's "links"), in a
 * compressed row layout, and the edge-neighbour queries built on them. Holds a
 * view of the cells: the arrays must outlive the topology.
 */
class PolygonTopology
{
public:
  PolygonTopology(std::size_t numberOfPoints, const PolygonCells& cells);

  std::size_t NumberOfPoints() const noexcept { return this->NumPoints; }
  std::size_t NumberOfCells() const noexcept { return this->CellArray.Size(); }
  const PolygonCells& Cells() const noexcept { return this->CellArray; }

  /// The point ids of a cell, in the cell's order.
  Span<const std::int64_t> CellPoints(std::size_t cell) const noexcept;

  /// The cells that use a point, ascending, each once.
  Span<const std::int64_t> PointCells(std::size_t point) const noexcept;

  /**
   * Replaces `neighbors` by the cells other than `cell` that have {a, b} as an
   * edge (in either direction), ascending. One neighbour: a manifold edge;
   * none: a boundary edge; several: a non-manifold edge.
   */
  void EdgeNeighbors(std::int64_t cell,
    std::int64_t a,
    std::int64_t b,
    std::vector<std::int64_t>& neighbors) const;

  /// Counts the undirected edges of the mesh by how many cells share them.
  EdgeStatistics CountEdges() const;

private:
  PolygonCells CellArray;
  std::size_t NumPoints = 0;
  std::vector<std::int64_t> LinkOffsets; ///< NumPoints + 1 entries
  std::vector<std::int64_t> Links;       ///< cell ids, ascending per point
};

/**
 * +1 if the point list has the directed edge a -> b, -1 if it has b -> a
 * (and not a -> b), 0 if {a, b} is not an edge of it.
 */
int EdgeDirection(Span<const std::int64_t> cellPoints, std::int64_t a, std::int64_t b) noexcept;

/// What an orientation pass did.
struct OrientationStatistics
{
  std::size_t reversedCells = 0;    ///< cells whose point order must be reversed
  std::size_t components = 0;       ///< connected pieces traversed (each from its own seed)
  std::size_t closedComponents = 0; ///< AutoOrient only: pieces without a boundary edge
  std::size_t orientedByVolume = 0; ///< AutoOrient only: pieces oriented by their signed volume
};

/**
 * Makes neighbouring cells agree in orientation: across a shared edge, one
 * cell must run a -> b and the other b -> a. Each connected piece is
 * traversed breadth-first from its lowest-id cell, which keeps its input
 * order; a neighbour is reversed when it runs the shared edge the same way.
 * The traversal crosses manifold edges always and non-manifold edges only
 * with nonManifoldTraversal (vtkPolyDataNormals' NonManifoldTraversal; on
 * there, pieces joined only by a non-manifold edge are oriented
 * separately). Non-orientable meshes (a Moebius strip) get an orientation
 * that is consistent along the traversal tree.
 *
 * reversed (size cells) receives 1 for each cell to reverse; optional
 * component (size cells) receives the piece index of each cell, numbered in
 * order of their seeds.
 */
OrientationStatistics OrientConsistently(const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed,
  Span<std::int64_t> component = {});

/**
 * OrientConsistently, then turns each connected piece as a whole:
 * - a closed piece (no boundary edge) faces outward: it is reversed when its
 *   signed volume (the sum of the tetrahedra from a reference point over its
 *   fan-triangulated cells, in double) is negative. A volume too small to
 *   trust (|V| <= 1e-6 of the sum of the tetrahedra's absolute volumes, e.g.
 *   a flat double-sided sheet) falls back to the rule for open pieces.
 * - an open piece has no outside. It keeps the orientation of the majority
 *   of its input area: it is reversed only when the cells the traversal
 *   reversed cover more area than the others. So a lone open triangle, or any
 *   open surface that was already consistent, keeps its input orientation
 *   (vtkPolyDataNormals' AutoOrientNormals makes the left-most cell face -x
 *   instead, which flips half of all lone triangles).
 * Cells with NaN/Inf coordinates add neither volume nor area.
 */
template<typename P>
OrientationStatistics AutoOrient(Span<const Vec3<P>> points,
  const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed);

/**
 * The connectivity with every cell flagged in `reversed` reversed (same
 * offsets). reversed.size() must be cells.Size().
 */
std::vector<std::int64_t> ReverseCells(const PolygonCells& cells,
  Span<const std::uint8_t> reversed);

/// A mesh split along its sharp edges.
struct SharpEdgeSplit
{
  /// The rewritten point ids, with the input cells' offsets.
  std::vector<std::int64_t> connectivity;
  /// Output point -> input point it duplicates. Entries [0, numberOfPoints)
  /// are the identity; the duplicates follow, ordered by the input point
  /// they copy, then by the region they serve.
  std::vector<std::int64_t> originalPoint;
};

/**
 * Duplicates points along sharp edges, as vtkPolyDataNormals' Splitting does,
 * so that point normals do not blend across them. Around each point, its cells
 * form regions: two cells that share a manifold edge through the point are in
 * one region when the angle between their normals is below featureAngle
 * (dot > cos(featureAngle)); boundary and non-manifold edges always separate.
 * The region of the point's lowest-id cell (highest-id with HighestCellFirst:
 * seeds are taken in that order) keeps the point; every other region
 * gets a new point. Degenerate cells (normal (0, 0, 0)) neither join nor split
 * regions: they keep the original point (vtkPolyDataNormals splits them off,
 * which only adds points without a normal).
 *
 * connectivity: the cells to rewrite (e.g. after ReverseCells), with the
 * topology's offsets and the same point sets per cell. faceNormals: one unit
 * normal (or zero) per cell of that connectivity. The point numbering equals
 * vtkPolyDataNormals' for the same mesh. threads: std::threads labelling the
 * regions over point ranges (0: hardware concurrency); the result is the same
 * for every value.
 */
template<typename N>
SharpEdgeSplit SplitSharpEdges(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads = 1,
  RegionOrder order = RegionOrder::LowestCellFirst);

} // namespace reference
} // namespace li

#endif
