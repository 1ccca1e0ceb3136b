// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshTopology.h
 * @brief The edge structure of a polygon mesh, built once in linear time:
 * the corners of each point, the edge of each half-edge, the half-edges of
 * each edge and how many cells share it. Orientation (li/Orientation.h) and
 * splitting (li/SharpEdges.h) are built on it.
 *
 * Cells use vtkCellArray's layout (li::PolygonCells). Vocabulary:
 * - A *corner* is a position k of the connectivity: point connectivity[k]
 *   of cell CornerCell(k). Corner k is also the *half-edge* from that point
 *   to the cell's next point (the last point is followed by the first).
 * - An *edge* {a, b} is a pair of distinct points joined by at least one
 *   half-edge, in either direction. Half-edges of zero length (repeated
 *   consecutive points) and half-edges touching a point id outside
 *   [0, numberOfPoints) belong to no edge.
 * - An edge is a *boundary* edge when one cell has it, *manifold* when two
 *   cells have it, *non-manifold* when three or more do (cells are counted
 *   once even if they use the edge twice).
 * - Reversing a cell reverses its whole point list (p0 p1 ... pn-1 becomes
 *   pn-1 ... p1 p0), as vtkPolyData::ReverseCell does.
 *
 * Construction is linear in the connectivity's size: the corners are
 * bucketed by point with a counting sort; each point's half-edges to
 * higher-numbered points are then sorted by that point (a handful per point)
 * and grouped into edges. Edges are numbered by (smaller point, larger
 * point); every list is ascending, so the structure is the same for any
 * thread count. The topology depends on the cells and the number of points
 * only, never on coordinates: it can be kept while only the points move.
 */
#ifndef LI_MESH_TOPOLOGY_H
#define LI_MESH_TOPOLOGY_H

#include "li/SurfaceNormals.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace li
{

/// Undirected edges of a mesh by the number of cells that share them.
struct EdgeStatistics
{
  std::size_t boundary = 0;    ///< used by one cell
  std::size_t manifold = 0;    ///< used by two cells
  std::size_t nonManifold = 0; ///< used by three or more cells
};

/**
 * The edge structure of a polygon mesh. Holds a view of the cells: their
 * arrays must outlive the topology (or the next Build).
 */
class PolygonTopology
{
public:
  PolygonTopology() = default;
  /// Build(numberOfPoints, cells, threads).
  PolygonTopology(std::size_t numberOfPoints, const PolygonCells& cells, unsigned threads = 1);

  /**
   * (Re)builds the structure for a mesh, reusing this object's memory.
   * threads: as li::ResolveThreads (0: automatic); the structure is the
   * same for every value.
   */
  void Build(std::size_t numberOfPoints, const PolygonCells& cells, unsigned threads = 1);

  std::size_t NumberOfPoints() const noexcept { return this->NumPoints; }
  std::size_t NumberOfCells() const noexcept { return this->CellArray.Size(); }
  std::size_t NumberOfEdges() const noexcept { return this->EdgeFlags.size(); }
  const PolygonCells& Cells() const noexcept { return this->CellArray; }

  /// The point ids of a cell, in the cell's order.
  Span<const std::int64_t> CellPoints(std::size_t cell) const noexcept
  {
    const std::int64_t begin = this->CellArray.offsets[cell];
    const std::int64_t end = this->CellArray.offsets[cell + 1];
    return { this->CellArray.connectivity.data() + begin, static_cast<std::size_t>(end - begin) };
  }

  /// The cell of corner k.
  std::int64_t CornerCell(std::int64_t k) const noexcept
  {
    return this->CornerCells[static_cast<std::size_t>(k)];
  }
  /// The corner after k in its cell (the end of half-edge k).
  std::int64_t NextCorner(std::int64_t k) const noexcept
  {
    const std::int64_t end =
      this->CellArray.offsets[static_cast<std::size_t>(this->CornerCell(k)) + 1];
    return k + 1 < end ? k + 1
                       : this->CellArray.offsets[static_cast<std::size_t>(this->CornerCell(k))];
  }
  /// The corner before k in its cell (half-edge PreviousCorner(k) ends at k).
  std::int64_t PreviousCorner(std::int64_t k) const noexcept
  {
    const auto cell = static_cast<std::size_t>(this->CornerCell(k));
    return k > this->CellArray.offsets[cell] ? k - 1 : this->CellArray.offsets[cell + 1] - 1;
  }

  /// The corners at a point, ascending (so grouped by cell, cells ascending;
  /// a cell that repeats the point has several).
  Span<const std::int64_t> PointCorners(std::size_t point) const noexcept
  {
    const std::int64_t begin = this->PointCornerOffsets[point];
    const std::int64_t end = this->PointCornerOffsets[point + 1];
    return { this->Corners.data() + begin, static_cast<std::size_t>(end - begin) };
  }

  /// The edge of half-edge k, or -1 if it belongs to none.
  std::int64_t CornerEdge(std::int64_t k) const noexcept
  {
    return this->CornerEdges[static_cast<std::size_t>(k)];
  }
  /// The half-edges of an edge, ascending (so their cells ascend).
  Span<const std::int64_t> EdgeCorners(std::size_t edge) const noexcept
  {
    const std::int64_t begin = this->EdgeOffsets[edge];
    const std::int64_t end = this->EdgeOffsets[edge + 1];
    return { this->EdgeHalfEdges.data() + begin, static_cast<std::size_t>(end - begin) };
  }
  /// Distinct cells sharing an edge: 1, 2, or 3 for three or more.
  int EdgeCellCount(std::size_t edge) const noexcept { return this->EdgeFlags[edge] & 3; }
  /// Whether every cell of the edge has it once (one half-edge per cell).
  bool EdgeIsRegular(std::size_t edge) const noexcept { return (this->EdgeFlags[edge] & 4) == 0; }
  /// The cell of a manifold edge other than `cell`.
  std::int64_t OtherCell(std::size_t edge, std::int64_t cell) const noexcept;

  /**
   * Replaces `neighbors` by the cells other than `cell` that have {a, b} as an
   * edge (in either direction), ascending. One neighbour: a manifold edge;
   * none: a boundary edge (or no edge); several: a non-manifold edge.
   */
  void EdgeNeighbors(std::int64_t cell,
    std::int64_t a,
    std::int64_t b,
    std::vector<std::int64_t>& neighbors) const;

  /// Counts the undirected edges of the mesh by how many cells share them.
  EdgeStatistics CountEdges() const;

  /// The thread count Build resolved (for passes built on this topology).
  unsigned Threads() const noexcept { return this->NumThreads; }

private:
  /// The edges one thread found for its point range, before numbering.
  struct RangeEdges
  {
    std::vector<std::int64_t> offsets; ///< local edge -> first half-edge in halfEdges
    std::vector<std::int64_t> halfEdges;
    std::vector<std::uint8_t> flags;
  };

  PolygonCells CellArray;
  std::size_t NumPoints = 0;
  unsigned NumThreads = 1;
  std::vector<std::int64_t> CornerCells;        ///< corner -> cell
  std::vector<std::int64_t> PointCornerOffsets; ///< NumPoints + 1 entries
  std::vector<std::int64_t> Corners;            ///< corners, ascending per point
  std::vector<std::int64_t> CornerEdges;        ///< half-edge -> edge, or -1
  std::vector<std::int64_t> EdgeOffsets;        ///< NumberOfEdges() + 1 entries
  std::vector<std::int64_t> EdgeHalfEdges;      ///< half-edges, ascending per edge
  std::vector<std::uint8_t> EdgeFlags;          ///< bits 0-1: cells (1, 2, 3+); bit 2: irregular
  std::vector<RangeEdges> Ranges;               ///< scratch of a parallel Build
};

} // namespace li

#endif
