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
 * The region of the point's lowest-id cell keeps the point; every other region
 * gets a new point. Degenerate cells (normal (0, 0, 0)) neither join nor split
 * regions: they keep the original point (vtkPolyDataNormals splits them off,
 * which only adds points without a normal).
 *
 * connectivity: the cells to rewrite (e.g. after ReverseCells), with the
 * topology's offsets and the same point sets per cell. faceNormals: one unit
 * normal (or zero) per cell of that connectivity. The point numbering equals
 * vtkPolyDataNormals' for the same mesh.
 *
 * Work: one pass over the edges (is each manifold edge smooth?) and one over
 * the points (a union-find over each point's cells), both in parallel on
 * `threads` (li::ResolveThreads; the result is the same for every value),
 * then the rewrite of the cells that get a new point.
 */
template<typename N>
SharpEdgeSplit SplitSharpEdges(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads = 1);

} // namespace li

#endif
