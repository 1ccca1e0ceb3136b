// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PointNormals.h
 * @brief Face and vertex normals of polygon meshes: four weightings, robust
 * to degenerate faces and NaN input, deterministic for any thread count.
 *
 * Cells use VTK's vtkCellArray layout (offsets + connectivity), so the VTK
 * filter hands its arrays over without copying.
 */
#ifndef LI_POINT_NORMALS_H
#define LI_POINT_NORMALS_H

#include "li/Types.h"

#include <cstdint>
#include <vector>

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
  /// Points without a normal: used by no valid face, or whose valid faces'
  /// unit normals cancel; their normal is (0, 0, 0).
  std::size_t pointsWithoutNormal = 0;
  /// Points whose weighted sum was zero (all their weights zero, e.g. Max at a
  /// polygon's straight corner) or unusable, given the plain average of their
  /// valid faces' unit normals instead (PointNormals only).
  std::size_t averagedPoints = 0;
};

/**
 * Scratch memory of PointNormals, kept between calls (optional). Without one,
 * each call allocates its scratch (the double sums when doubleAccumulation is
 * on and the output is float, 24 bytes per point; with more than one thread
 * one byte per point and thread plus the seam face lists) and frees it; on this
 * project's VMs the page faults of fresh memory cost more than the sums.
 * Give the same workspace to repeated calls to reuse it. One workspace per
 * concurrent call; its content between calls is meaningless.
 */
struct NormalsWorkspace
{
  std::vector<Vec3<double>> doubleSums;
  std::vector<Vec3<float>> floatSums;
  std::vector<std::uint8_t> usedPoints;
  std::vector<std::vector<std::size_t>> seamFaces;
};

struct NormalsOptions
{
  NormalWeighting weighting = NormalWeighting::Max;
  /// Accumulate the weighted sums in double (true) or float (false).
  bool doubleAccumulation = true;
  /// Worker threads (std::thread); 0 is automatic (li::ResolveThreads, Parallel.h).
  /// The result is bit-identical for every value.
  unsigned threads = 1;
  /// Optional scratch memory reused across calls (nullptr: allocate per call).
  NormalsWorkspace* workspace = nullptr;
};

/**
 * Unit normal of each cell (Newell-free: the two best-conditioned edges of a
 * triangle, the area vector of a polygon), oriented by point order.
 * Degenerate cells get (0, 0, 0) and are counted. faceNormals.size() must be
 * cells.Size(). Optional: faceValid (size cells.Size()) receives 1 for a valid
 * face, 0 for a degenerate one.
 */
template<typename P, typename N>
NormalsStatistics FaceNormals(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  Span<Vec3<N>> faceNormals,
  unsigned threads = 1,
  Span<std::uint8_t> faceValid = {});

/**
 * Unit normal of each point: the weighted sum of the normals of the valid
 * faces around it, normalized. A point whose weights are all zero (Angle and
 * Max give a corner with a zero-length edge nothing, Max a straight 180 degree
 * corner too), or whose sum cancels or leaves the range, takes the plain
 * average of its valid faces' unit normals (counted in averagedPoints); only
 * if that is zero too, or the point has no valid face, it gets (0, 0, 0) and
 * is counted in pointsWithoutNormal. NaN/Inf coordinates never reach a
 * neighbour's normal (the faces they touch are degenerate).
 * pointNormals.size() must be points.size(). Optional: pointValid (size
 * points.size()) receives 1 where a normal exists.
 *
 * Weights of a corner with unit face normal n, interior angle alpha and
 * incident edges a, b (from the corner to its two neighbours in the cell):
 * - Uniform: n.
 * - Area: (face area) n; for a polygon the whole polygon's area at each corner.
 * - Angle: alpha n, alpha = atan2(|a x b|, a.b); at a reflex corner of a
 *   polygon (a x b against n), 2 pi - alpha.
 * - Max: sin(alpha) / (|a| |b|) n = (a x b) / (|a|^2 |b|^2) for a triangle;
 *   for a polygon |a x b| / (|a|^2 |b|^2) on the polygon's n. A polygon corner
 *   with a zero-length edge (repeated consecutive point) has no angle: Angle
 *   and Max give it nothing (nor Max a straight 180 degree corner); a point
 *   with no weight at all takes the plain average above.
 * Polygons (more than 3 points): n is the area vector (sum of the cross
 * products of the fan from the first point, in double), so non-planar cells
 * get their mean plane's normal.
 *
 * Degenerate faces (counted in degenerateFaces, contributing nothing): fewer
 * than 3 points, unusable offsets, an id outside [0, points.size()), a
 * non-finite coordinate, or a sine of the sharpest angle below 1e-12 (zero
 * area, repeated or collinear points; as li::PlaneNormal). Each face counts
 * once. Triangles use the best-conditioned edge pair (the two shortest edges)
 * when the corner-0 pair is ill-conditioned.
 *
 * Precision: triangles of float points are computed in float when
 * well-conditioned (squared edge lengths within 2^20 of the characteristic
 * edge, see Range, and an angle between 14.5 and 165.5 degrees at the first
 * corner, else at the corner opposite the longest edge, whose two edges then
 * form the area vector): float edges of float points are exact to half an
 * ulp, so the weights are accurate to a few float ulps (about 1e-7
 * relative). Every other
 * face, all faces of double points, polygons and the Angle weighting use
 * double edges. The choice depends on the face alone (never on threads).
 *
 * Range: edges are formed in double (or float as above); the weights are
 * rescaled by one exact power of two (a characteristic edge length taken
 * from the finite points' bounding box and count), so meshes of any unit
 * (1e-30 to 1e30, double points 1e-200 to 1e200) work with float
 * accumulation. Within one mesh,
 * faces whose sizes differ by more than ~1e9 (Max, float accumulation) or
 * ~1e19 (Area, float accumulation) can leave the float range; such a point's
 * sum is rejected by li::SafeNormalize and the point takes the plain average
 * (never NaN).
 *
 * The plain average costs nothing unless a point is left without a normal:
 * then one parallel pass over the faces lists those that touch such a point
 * and they are added serially in face order (bit-identical for any thread
 * count); a mesh with points that no face uses pays that pass every call.
 *
 * Threads: faces are cut into contiguous ranges, one per thread; a point is
 * owned by the thread whose range holds its first face, and only its owner
 * adds to its sum, in increasing face order. Every point's sum is therefore
 * the same sequence of floating-point additions for any thread count, and the
 * result is bit-identical for every options.threads (up to li::kMaxThreads are used).
 * Each thread walks only its own range, then the few faces of later ranges
 * that touch its points (listed by their threads): faces with corners of
 * several owners are evaluated by each owner, a thin seam on meshes with a
 * spatially coherent face order; it costs speed-up, never correctness. Extra
 * memory with more than one thread: one byte per point and thread (but the
 * last) plus one index per seam face. Double accumulation into float
 * output allocates 24 bytes per point of scratch; float accumulation into
 * float output (or double into double) accumulates in pointNormals itself.
 */
template<typename P, typename N>
NormalsStatistics PointNormals(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  const NormalsOptions& options,
  Span<Vec3<N>> pointNormals,
  Span<std::uint8_t> pointValid = {});

/**
 * Appends the triangles of triangle strips (vtkCellArray layout) to a polygon
 * cell list, as vtkTriangleStrip decomposes them: triangle j of a strip is
 * (s_j, s_j+1, s_j+2) for even j and (s_j+1, s_j, s_j+2) for odd j, so all keep
 * the strip's orientation. A strip of n >= 3 points gives n - 2 triangles, in
 * order. If offsets is empty, the leading 0 is added first. Returns the number
 * of strips with fewer than 3 points (they give no triangle). To get normals of
 * a mesh with polygons and strips, append the strips to a copy of the polygon
 * arrays and call PointNormals once (face i of the result is polygon i for
 * i < number of polygons, then the strip triangles).
 */
std::size_t AppendStripTriangles(const PolygonCells& strips,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& connectivity);

} // namespace li

#endif
