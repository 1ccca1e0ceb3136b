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
 * Construction is linear in the connectivity's size and reads the cells in
 * their order (a mesh whose neighbouring cells lie far apart in memory, as
 * scanned meshes often do, costs scattered writes, not scattered reads):
 * the half-edges are bucketed by their smaller point with a counting sort,
 * each bucket (a handful of half-edges) is sorted by the larger point and
 * grouped into edges; the corners are bucketed by point likewise. Edges are
 * numbered by (smaller point, larger point); every list is ascending, so the
 * structure is the same for any thread count. The topology depends on the
 * cells and the number of points only, never on coordinates: it can be kept
 * while only the points move.
 */
#ifndef LI_MESH_TOPOLOGY_H
#define LI_MESH_TOPOLOGY_H

#include "li/Memory.h"
#include "li/PointNormals.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace li
{

/// The topology's stored indices (corners, cells, points, edges): 32 bits,
/// so a mesh may have fewer than 2^30 corners and points (357 million
/// triangles); Build refuses larger ones.
using TopologyIndex = std::int32_t;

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
   * same for every value. Returns false, leaving an empty topology, when the
   * mesh has more corners or points than TopologyIndex holds.
   */
  bool Build(std::size_t numberOfPoints, const PolygonCells& cells, unsigned threads = 1);

  /// Whether a mesh of that size fits (see TopologyIndex).
  static bool Fits(std::size_t numberOfPoints, const PolygonCells& cells) noexcept;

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

  /// Whether every cell is a triangle (corner arithmetic needs no lookup).
  bool AllTriangles() const noexcept { return this->Triangles; }

  /// The cell of corner k.
  std::int64_t CornerCell(std::int64_t k) const noexcept
  {
    return this->Triangles ? k / 3 : this->CornerCells[static_cast<std::size_t>(k)];
  }
  /// The corner after k in its cell (the end of half-edge k).
  std::int64_t NextCorner(std::int64_t k) const noexcept
  {
    if (this->Triangles)
    {
      return k % 3 == 2 ? k - 2 : k + 1;
    }
    const auto cell = static_cast<std::size_t>(this->CornerCells[static_cast<std::size_t>(k)]);
    return k + 1 < this->CellArray.offsets[cell + 1] ? k + 1 : this->CellArray.offsets[cell];
  }
  /// The corner before k in its cell (half-edge PreviousCorner(k) ends at k).
  std::int64_t PreviousCorner(std::int64_t k) const noexcept
  {
    if (this->Triangles)
    {
      return k % 3 == 0 ? k + 2 : k - 1;
    }
    const auto cell = static_cast<std::size_t>(this->CornerCells[static_cast<std::size_t>(k)]);
    return k > this->CellArray.offsets[cell] ? k - 1 : this->CellArray.offsets[cell + 1] - 1;
  }

  /// The corners at a point, ascending (so grouped by cell, cells ascending;
  /// a cell that repeats the point has several).
  Span<const TopologyIndex> PointCorners(std::size_t point) const noexcept
  {
    const TopologyIndex begin = this->PointCornerOffsets[point];
    const TopologyIndex end = this->PointCornerOffsets[point + 1];
    return { this->Corners.data() + begin, static_cast<std::size_t>(end - begin) };
  }

  /// The edge of half-edge k, or -1 if it belongs to none.
  std::int64_t CornerEdge(std::int64_t k) const noexcept
  {
    return this->CornerEdges[static_cast<std::size_t>(k)];
  }
  /// The half-edges of an edge, ascending (so their cells ascend).
  Span<const TopologyIndex> EdgeCorners(std::size_t edge) const noexcept
  {
    const TopologyIndex begin = this->EdgeOffsets[edge];
    const TopologyIndex end = this->EdgeOffsets[edge + 1];
    return { this->EdgeHalfEdges.data() + begin, static_cast<std::size_t>(end - begin) };
  }
  /// Distinct cells sharing an edge: 1, 2, or 3 for three or more.
  int EdgeCellCount(std::size_t edge) const noexcept { return this->EdgeFlags[edge] & 3; }
  /// Whether every cell of the edge has it once (one half-edge per cell).
  bool EdgeIsRegular(std::size_t edge) const noexcept { return (this->EdgeFlags[edge] & 4) == 0; }
  /// The cell of a manifold edge other than `cell`.
  std::int64_t OtherCell(std::size_t edge, std::int64_t cell) const noexcept;
  /**
   * The twin of half-edge k: the other half-edge of its edge when the edge
   * is manifold and regular (two cells, one half-edge each), else -1.
   */
  std::int64_t Twin(std::int64_t k) const noexcept
  {
    const TopologyIndex t = this->Twins[static_cast<std::size_t>(k)];
    return t >= -1 ? t : -2 - static_cast<std::int64_t>(t);
  }
  /// Whether half-edge k has a twin that runs the other way (its two cells
  /// agree in orientation).
  bool TwinAgrees(std::int64_t k) const noexcept
  {
    return this->Twins[static_cast<std::size_t>(k)] >= 0;
  }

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

  /// Edges shared by three or more cells.
  std::size_t NumberOfNonManifoldEdges() const noexcept { return this->NonManifoldEdges; }
  /// Edges that a cell has twice (EdgeIsRegular false).
  std::size_t NumberOfIrregularEdges() const noexcept { return this->IrregularEdges; }

  /// The thread count Build resolved (for passes built on this topology).
  unsigned Threads() const noexcept { return this->NumThreads; }

private:
  PolygonCells CellArray;
  std::size_t NumPoints = 0;
  unsigned NumThreads = 1;
  bool Triangles = false;
  std::size_t NonManifoldEdges = 0;
  std::size_t IrregularEdges = 0;
  Buffer<TopologyIndex> CornerCells;        ///< corner -> cell (empty for triangles)
  Buffer<TopologyIndex> PointCornerOffsets; ///< NumPoints + 1 entries
  Buffer<TopologyIndex> Corners;            ///< corners, ascending per point
  Buffer<TopologyIndex> CornerEdges;        ///< half-edge -> edge, or -1
  /// half-edge -> twin t (t >= 0: runs the other way; -2 - t: the same way),
  /// or -1.
  Buffer<TopologyIndex> Twins;
  Buffer<TopologyIndex> EdgeOffsets;   ///< NumberOfEdges() + 1 entries
  Buffer<TopologyIndex> EdgeHalfEdges; ///< half-edges, ascending per edge
  Buffer<std::uint8_t> EdgeFlags;      ///< bits 0-1: cells (1, 2, 3+); bit 2: irregular
  /// Scratch of Build: half-edges bucketed by smaller point, as
  /// (larger point << 32) | (half-edge << 1) | (starts at the larger point).
  Buffer<std::uint64_t> Spokes;
  Buffer<TopologyIndex> Counts;       ///< scratch of Build: per thread and point
  Buffer<TopologyIndex> SpokeOffsets; ///< scratch of Build: buckets of Spokes
};

} // namespace li

#endif
