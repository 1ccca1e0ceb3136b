// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SharpEdges.h
 * @brief Splitting a polygon mesh along its sharp edges (vtkPolyDataNormals'
 * Splitting), on the edge structure of li::PolygonTopology.
 */
#ifndef LI_SHARP_EDGES_H
#define LI_SHARP_EDGES_H

#include "li/Memory.h"
#include "li/MeshTopology.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace li
{

/**
 * Which of the regions around a point keeps the point, and so how the
 * duplicates are numbered: regions are numbered in the order in which a walk
 * over the point's cells meets them, region 0 keeps the point and region
 * r > 0 gets duplicate r. vtkPolyDataNormals walks a point's cells in the
 * order of its cell links, which VTK 9.3 changed (vtkPolyData's static cell
 * links list them in descending id order; earlier vtkCellLinks ascending).
 * Both give the same points, normals and cells up to the numbering of the
 * duplicates.
 */
enum class RegionOrder : std::uint8_t
{
  LowestCellFirst = 0, ///< regions by their lowest cell id (vtkPolyDataNormals up to VTK 9.2)
  HighestCellFirst = 1 ///< regions by their highest cell id, descending (VTK 9.3 and later)
};

/// A mesh split along its sharp edges.
struct SharpEdgeSplit
{
  /// Points added (duplicates). 0: nothing was split, and connectivity and
  /// originalPoint are empty (the input connectivity stands).
  std::size_t addedPoints = 0;
  /// The rewritten point ids, with the input cells' offsets.
  Buffer<std::int64_t> connectivity;
  /// Output point -> input point it duplicates. Entries [0, numberOfPoints)
  /// are the identity; the duplicates follow, ordered by the input point
  /// they copy, then by the region they serve.
  Buffer<std::int64_t> originalPoint;
};

/**
 * Duplicates points along sharp edges, as vtkPolyDataNormals' Splitting does,
 * so that point normals do not blend across them. Around each point, its cells
 * form regions: two cells that share a manifold edge through the point are in
 * one region when the angle between their normals is below featureAngle
 * (dot > cos(featureAngle)); boundary and non-manifold edges always separate.
 * The region of the point's lowest-id cell (`order` LowestCellFirst, the
 * default) or highest-id cell (HighestCellFirst) keeps the point; every other
 * region gets a new point (li::RegionOrder). Degenerate cells (normal (0, 0, 0)) neither join nor
 * split regions: they keep the original point (vtkPolyDataNormals splits them off, which only adds
 * points without a normal).
 *
 * connectivity: the cells to rewrite (e.g. after ReverseCells), with the
 * topology's offsets and the same point sets per cell. faceNormals: one unit
 * normal (or zero) per cell of that connectivity. The point numbering equals
 * vtkPolyDataNormals' for the same mesh, with the `order` of its VTK.
 *
 * Work: one pass over the edges (is each manifold edge smooth? ClassifyEdges)
 * and one over the points (a union-find over each point's cells;
 * SplitByClasses), both in parallel on
 * `threads` (li::ResolveThreads; the result is the same for every value),
 * then the rewrite of the cells that get a new point.
 */
template<typename N>
SharpEdgeSplit SplitSharpEdges(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads = 1,
  RegionOrder order = RegionOrder::LowestCellFirst);

/**
 * What SplitSharpEdges decides from the face normals alone, its first pass:
 * the class (smooth or sharp) of every edge. Everything the split does after
 * it depends on these classes and the cells only, so two meshes with the same
 * cells and the same classes split alike (a deforming mesh whose edges keep
 * their class reuses its split: SameClasses).
 */
/// The class of a half-edge's edge (a byte that, unlike a char, aliases no
/// other data, so the classification loop keeps its loads in registers).
enum class EdgeClass : std::uint8_t
{
  Separates = 0, ///< sharp, boundary, non-manifold, or a cell without a normal
  Joins = 1      ///< manifold and smooth: its two cells are in one region
};

struct EdgeClasses
{
  /// Per cell: 1 when its normal is (0, 0, 0) (it neither joins nor splits).
  Buffer<std::uint8_t> degenerate;
  /// Per half-edge: 1 when its edge is manifold and joins its two cells, both
  /// with a normal, at an angle below the feature angle.
  Buffer<EdgeClass> joined;
  /// Per corner, optional: the step around a smooth fan (the twin of the
  /// half-edge arriving at the corner when its two cells join and agree in
  /// orientation, else -1). Empty: SplitByClasses makes it.
  Buffer<TopologyIndex> step;
};

/**
 * SplitSharpEdges' first pass: the classes of the edges of `topology` for
 * the cells' unit normals (or zero), in parallel (the same for any thread
 * count). withSteps: also the fan steps (one pass for both, as a split that
 * follows needs them; without, for comparing classes only).
 */
template<typename N>
void ClassifyEdges(const PolygonTopology& topology,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads,
  EdgeClasses& classes,
  bool withSteps = true);

/**
 * The fan steps of `classes` (EdgeClasses::step) into `step`, one parallel
 * pass over the corners: what ClassifyEdges writes with withSteps.
 */
void FanSteps(const PolygonTopology& topology,
  const EdgeClasses& classes,
  Buffer<TopologyIndex>& step,
  unsigned threads = 1);

/// Whether two classifications are the same (degenerate cells and joined
/// half-edges; the steps follow from them).
bool SameClasses(const EdgeClasses& a, const EdgeClasses& b) noexcept;

/// SplitSharpEdges' regions and rewrite from classes that ClassifyEdges made
/// on the same topology.
SharpEdgeSplit SplitByClasses(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  const EdgeClasses& classes,
  unsigned threads = 1,
  RegionOrder order = RegionOrder::LowestCellFirst);

/// SplitByClasses into `split`, reusing its memory (a kept split's: no
/// fresh memory to touch).
void SplitByClasses(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  const EdgeClasses& classes,
  unsigned threads,
  RegionOrder order,
  SharpEdgeSplit& split);

} // namespace li

#endif
