// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Orientation.h
 * @brief Consistent and outward orientation of polygon meshes, on the edge
 * structure of li::PolygonTopology.
 *
 * Two cells that share an edge agree in orientation when one runs it a -> b
 * and the other b -> a. Every function here is deterministic: cells are
 * visited in ascending id order and neighbours in ascending id order, so the
 * same input always gives the same output, as vtkPolyDataNormals'
 * TraverseAndOrder does.
 */
#ifndef LI_ORIENTATION_H
#define LI_ORIENTATION_H

#include "li/Memory.h"
#include "li/MeshTopology.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace li
{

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
 * Whether OrientConsistently would reverse no cell, decided edge by edge (in
 * parallel, on the topology's threads) without a traversal: true when every
 * edge the traversal crosses is already consistent, i.e. every manifold
 * edge is run both ways by its two cells and, with nonManifoldTraversal,
 * there is no non-manifold edge. False also when a cell has an edge twice
 * (the traversal then decides). A false answer says nothing more: call
 * OrientConsistently.
 */
bool IsConsistentlyOriented(const PolygonTopology& topology, bool nonManifoldTraversal);

/**
 * Makes neighbouring cells agree in orientation. Each connected piece is
 * traversed breadth-first from its lowest-id cell, which keeps its input
 * order; a neighbour is reversed when it runs the shared edge the same way.
 * The traversal crosses manifold edges always and non-manifold edges only
 * with nonManifoldTraversal (vtkPolyDataNormals' NonManifoldTraversal; on
 * there, pieces joined only by a non-manifold edge are oriented
 * separately). Non-orientable meshes (a Moebius strip) get an orientation
 * that is consistent along the traversal tree. Serial, linear in the number
 * of half-edges.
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
 * Turns each connected piece found by OrientConsistently as a whole
 * (`component` and `statistics` are its outputs; `reversed` is updated):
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
 * Cells with NaN/Inf coordinates add neither volume nor area. Depends on the
 * points, so it is the part of AutoOrient to redo when only the points move.
 */
template<typename P>
OrientationStatistics OrientPieces(Span<const Vec3<P>> points,
  const PolygonTopology& topology,
  Span<const std::int64_t> component,
  OrientationStatistics statistics,
  Span<std::uint8_t> reversed);

/// OrientConsistently, then OrientPieces.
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

/// ReverseCells into `connectivity` (size cells.connectivity.size()), on
/// `threads` threads.
void ReverseCells(const PolygonCells& cells,
  Span<const std::uint8_t> reversed,
  Span<std::int64_t> connectivity,
  unsigned threads);

} // namespace li

#endif
