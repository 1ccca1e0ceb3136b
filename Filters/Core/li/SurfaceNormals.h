// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceNormals.h
 * @brief Face and vertex normals of polygon meshes: four weightings, robust
 * to degenerate faces and NaN input, deterministic for any thread count.
 *
 * Cells use VTK's vtkCellArray layout (offsets + connectivity), so the VTK
 * filter hands its arrays over without copying.
 */
#ifndef LI_SURFACE_NORMALS_H
#define LI_SURFACE_NORMALS_H

#include "li/Types.h"

#include <cstdint>

namespace li
{

/// How the face normals around a vertex are weighted.
enum class NormalWeighting : std::uint8_t
{
  Uniform, ///< every incident face counts once (vtkPolyDataNormals)
  Area,    ///< by face area (vtkTriangleMeshPointNormals)
  Angle,   ///< by the face's angle at the vertex (Thurmer & Wuthrich 1998)
  Max      ///< sin(alpha)/(|e1||e2|) (Max 1999), exact for vertices on a sphere
};

const char* ToString(NormalWeighting weighting) noexcept;

/// Polygon cells in vtkCellArray's layout.
struct PolygonCells
{
  Span<const std::int64_t> offsets;      ///< number of cells + 1 entries, offsets[0] = 0
  Span<const std::int64_t> connectivity; ///< point ids, cell i is [offsets[i], offsets[i+1])
  std::size_t Size() const noexcept { return this->offsets.empty() ? 0 : this->offsets.size() - 1; }
};

/// What a normals pass met on its way.
struct NormalsStatistics
{
  /// Faces that contribute nothing: fewer than 3 points, zero area, repeated
  /// or collinear points, NaN/Inf coordinates, point ids out of range.
  std::size_t degenerateFaces = 0;
  /// Points used by no valid face: their normal is the fallback (0, 0, 0).
  std::size_t pointsWithoutNormal = 0;
};

struct NormalsOptions
{
  NormalWeighting weighting = NormalWeighting::Max;
  /// Accumulate the weighted sums in double (true) or float (false).
  bool doubleAccumulation = true;
  /// Worker threads (std::thread); 0 means std::thread::hardware_concurrency().
  /// The result is bit-identical for every value.
  unsigned threads = 1;
};

/**
 * Unit normal of each cell (Newell-free: the two best-conditioned edges of a
 * triangle, the area vector of a polygon), oriented by point order.
 * Degenerate cells get (0, 0, 0) and are counted. faceNormals.size() must be
 * cells.Size(). Optional: faceValid (size cells.Size()) receives 1 for a valid
 * face, 0 for a degenerate one.
 */
template <typename P, typename N>
NormalsStatistics FaceNormals(Span<const Vec3<P>> points, const PolygonCells& cells,
  Span<Vec3<N>> faceNormals, unsigned threads = 1, Span<std::uint8_t> faceValid = {});

/**
 * Unit normal of each point: the weighted sum of the normals of the valid
 * faces around it, normalized. A point with no valid face gets (0, 0, 0) and is
 * counted; NaN/Inf coordinates never reach a neighbour's normal (the faces
 * they touch are degenerate). pointNormals.size() must be points.size().
 * Optional: pointValid (size points.size()) receives 1 where a normal exists.
 */
template <typename P, typename N>
NormalsStatistics PointNormals(Span<const Vec3<P>> points, const PolygonCells& cells,
  const NormalsOptions& options, Span<Vec3<N>> pointNormals, Span<std::uint8_t> pointValid = {});

} // namespace li

#endif
