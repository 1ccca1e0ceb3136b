// SPDX-License-Identifier: BSD-3-Clause
#include "li/PointNormals.h"

#include "li/Parallel.h"
#include "li/PlaneNormal.h"
#include "li/Vector.h"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#if (defined(__SSE2__) || defined(_M_X64)) && !defined(LI_NORMALS_PORTABLE)
#include <emmintrin.h>
#define LI_NORMALS_SSE2 1
#else
#define LI_NORMALS_SSE2 0
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

/*
 * Design of PointNormals (why the result is bit-identical for any thread count)
 * -----------------------------------------------------------------------------
 * Each point's normal is the sum of its corners' weighted normals taken in
 * increasing face order (corners in cell order), then normalized. Whatever the
 * number of threads, exactly one thread forms each point's sum, and it forms
 * it in that order; the per-face arithmetic is one function of the face's
 * points, the same code in every thread. So every point sees the same sequence
 * of floating-point operations for any partition: the partition decides WHO
 * adds, never in WHICH ORDER. Counts are integers, min/max are exact.
 *
 * Who adds: the faces are cut into T contiguous ranges. A point belongs to the
 * thread whose range holds the point's first face: thread 0 owns every point
 * its range uses; for t > 0 a point is t's when none of the byte maps of the
 * points used by ranges 0..t-1 has it (one byte map per thread but the last,
 * built in a first pass that also finds the bounding box and zeroes the
 * sums). Pass 2: each thread adds the corners it owns in its own range, in
 * face order, and lists the valid faces of its range with a corner of an
 * earlier owner (the seam). Pass 3: each thread t adds its corners of the
 * seam faces of ranges t+1, t+2, ... in that order. A point's faces all lie
 * in its owner's range and later ones, so it gets them in increasing face
 * order. No thread scans beyond its own range: seam faces (a thin seam when
 * the face order is spatially coherent, as in scanned, subdivided or
 * lat-long meshes) are evaluated once per owner, every other face once.
 * Degenerate faces are counted by the thread whose range holds them.
 * Single-threaded runs skip the ownership passes entirely.
 *
 * Per-face arithmetic: triangles of float points take a float path when the
 * face is well-conditioned (scaled squared edge lengths in [2^-40, 2^40] and
 * the angle between 14.5 and 165.5 degrees at corner 0, else at the corner
 * opposite the longest edge, whose edges then give the area vector, as in
 * the double path): float differences of
 * float points are correctly rounded, so the edges are accurate to half an
 * ulp whatever the face's offset, and the cross product to a few ulps. Any
 * other face (and every face of double points, every polygon, the Angle
 * weighting) takes the double path. The choice is a function of the face
 * alone, so it is the same for any partition. On x86-64 the float path is
 * written with SSE2 intrinsics (part of the x86-64 baseline), four
 * consecutive triangles at once (one per lane, then added in face order;
 * lanes that fail the corner-0 test redo their face alone); the portable
 * code does the same operations in the same order and gives the same bits
 * (GCC's ISO modes do not contract a*b+c into fused multiply-adds).
 *
 * Scale: all edges are multiplied by one power of two 2^-k (exact), k taken from
 * the finite bounding box of the points and their number (a characteristic
 * edge length), so the weights (area ~ s^2, Max ~ s^-2) are near 1 whatever the
 * unit of the mesh (1e20 or 1e-20): this keeps float accumulation in range.
 */

namespace li
{

const char* ToString(NormalWeighting weighting) noexcept
{
  switch (weighting)
  {
    case NormalWeighting::Uniform:
      return "uniform";
    case NormalWeighting::Area:
      return "area";
    case NormalWeighting::Angle:
      return "angle";
    case NormalWeighting::Max:
      return "max";
  }
  return "unknown";
}

std::size_t AppendStripTriangles(const PolygonCells& strips,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& connectivity)
{
  if (offsets.empty())
  {
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  std::size_t shortStrips = 0;
  for (std::size_t s = 0; s < strips.Size(); ++s)
  {
    const std::int64_t begin = strips.offsets[s];
    const std::int64_t n = strips.offsets[s + 1] - begin;
    if (n < 3)
    {
      ++shortStrips;
      continue;
    }
    const std::int64_t* ids = strips.connectivity.data() + begin;
    for (std::int64_t j = 0; j + 2 < n; ++j)
    {
      // vtkTriangleStrip's decomposition: odd triangles swap their first two
      // points so every triangle keeps the strip's orientation.
      const bool odd = (j % 2) != 0;
      connectivity.push_back(odd ? ids[j + 1] : ids[j]);
      connectivity.push_back(odd ? ids[j] : ids[j + 1]);
      connectivity.push_back(ids[j + 2]);
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
  }
  return shortStrips;
}

namespace
{
using glm::dvec3;

// The per-face helpers must be inlined into the face loops (GCC does not
// always do so on its own when the loop is instantiated several times).
#if defined(__GNUC__) || defined(__clang__)
#define LI_FORCE_INLINE inline __attribute__((always_inline))
#define LI_NO_INLINE __attribute__((noinline))
#else
#define LI_FORCE_INLINE inline
#define LI_NO_INLINE
#endif

/// add(i_k, w_k) for the corners k the calling thread owns (o_k), in corner
/// order: the accumulation step shared by every face path.
template<typename Add, typename I, typename W0, typename W1, typename W2>
LI_FORCE_INLINE void AddOwnedCorners(const Add& add,
  bool o0,
  bool o1,
  bool o2,
  I i0,
  I i1,
  I i2,
  const W0& w0,
  const W1& w1,
  const W2& w2)
{
  if (o0)
  {
    add(i0, w0);
  }
  if (o1)
  {
    add(i1, w1);
  }
  if (o2)
  {
    add(i2, w2);
  }
}

/// Squared sine below which a face counts as collinear (as li::PlaneNormal).
constexpr double kCollinearSine2 = kCollinearSine * kCollinearSine;

/// Bounding box of the finite points among [begin, end), in the points' own
/// type (min and max are exact).
template<typename P>
void FiniteBox(Span<const Vec3<P>> points, std::size_t begin, std::size_t end, dvec3& lo, dvec3& hi)
{
  Vec3<P> l(std::numeric_limits<P>::infinity());
  Vec3<P> h(-std::numeric_limits<P>::infinity());
  for (std::size_t i = begin; i < end; ++i)
  {
    const Vec3<P> p = points[i];
    // p - p is 0 for finite components, NaN for NaN and Inf.
    const Vec3<P> z = p - p;
    if (z.x == P(0) && z.y == P(0) && z.z == P(0))
    {
      l = glm::min(l, p);
      h = glm::max(h, p);
    }
  }
  lo = dvec3(l);
  hi = dvec3(h);
}

/// The power of two 2^-k the edges are multiplied by: 1 / (a characteristic
/// edge length), from the finite bounding box [l, h] of n points.
double ScaleOfBox(const dvec3& l, const dvec3& h, std::size_t n)
{
  const dvec3 extent = h - l;
  double size = MaxAbs(extent);
  if (!(size > 0.0) || !std::isfinite(size))
  {
    // No two distinct finite points (or an overflowing extent): the largest
    // finite coordinate, else no scaling.
    size = std::isfinite(size) ? std::max(MaxAbs(l), MaxAbs(h)) : std::ldexp(1.0, 1000);
    if (!(size > 0.0) || !std::isfinite(size))
    {
      return 1.0;
    }
  }
  // A closed surface of n points over a box of this size has edges of about
  // size / sqrt(n); the exact value does not matter, only its order.
  const double edge = size / std::sqrt(static_cast<double>(std::max<std::size_t>(n, 1)));
  int exponent = 0;
  std::frexp(edge, &exponent);
  return std::ldexp(1.0, -exponent);
}

/// ScaleOfBox of all the points, the box found on nThreads threads.
template<typename P>
double EdgeScale(Span<const Vec3<P>> points, unsigned nThreads)
{
  std::vector<dvec3> lo(nThreads), hi(nThreads);
  RunThreads(nThreads,
    [&](unsigned t)
    {
      FiniteBox(points,
        PartBegin(points.size(), t, nThreads),
        PartBegin(points.size(), t + 1, nThreads),
        lo[t],
        hi[t]);
    });
  for (unsigned t = 1; t < nThreads; ++t)
  {
    lo[0] = glm::min(lo[0], lo[t]);
    hi[0] = glm::max(hi[0], hi[t]);
  }
  return ScaleOfBox(lo[0], hi[0], points.size());
}

/// Unit vector along c, where c2 = c.c > 0 (SafeNormalize outside the range
/// where squaring is exact enough).
LI_FORCE_INLINE dvec3 UnitFromSquared(const dvec3& c, double c2) noexcept
{
  if (c2 > 1e-280 && c2 < 1e280)
  {
    return c * (1.0 / std::sqrt(c2));
  }
  return SafeNormalize(c).normal;
}

/// The geometry of a triangle shared by the four weightings.
struct Triangle
{
  dvec3 e[3];  ///< e[i]: edge opposite corner i (scaled), e0 = q2-q1, e1 = q0-q2, e2 = q1-q0
  double L[3]; ///< squared lengths of e
  dvec3 c;     ///< area vector (twice the area times the unit normal, scaled)
  double c2;   ///< c.c
};

/// Squared sine of the angle at corner 0 above which its two edges give the
/// area vector to within ~100 ulp, so the best-conditioned pair is not needed.
constexpr double kWellShapedSine2 = 1e-4;

/// Edges of float points need no scaling in double: their squares and the
/// product of three cannot overflow or underflow (|e| in [1e-45, 7e38]), so
/// the weights are scaled instead (one multiplication). Double points are
/// scaled edge by edge.
template<typename P>
constexpr bool kScaleEdges = std::is_same<P, double>::value;

/// False for a degenerate triangle (collinear, repeated or non-finite points).
template<bool ScaleEdges>
LI_FORCE_INLINE bool MakeTriangle(const dvec3& q0,
  const dvec3& q1,
  const dvec3& q2,
  double scale,
  Triangle& t) noexcept
{
  t.e[0] = q2 - q1;
  t.e[1] = q0 - q2;
  t.e[2] = q1 - q0;
  if constexpr (ScaleEdges)
  {
    t.e[0] *= scale;
    t.e[1] *= scale;
    t.e[2] *= scale;
  }
  else
  {
    (void)scale;
  }
  t.L[0] = glm::dot(t.e[0], t.e[0]);
  t.L[1] = glm::dot(t.e[1], t.e[1]);
  t.L[2] = glm::dot(t.e[2], t.e[2]);
  // c = e[i] x e[i+1] for every i. The edges at corner 0 are accurate unless
  // its angle is tiny or close to pi; only then take the pair without the
  // longest edge, the best-conditioned one (as li::PlaneNormal). Both are the
  // same function of the face, so this choice is deterministic too.
  t.c = glm::cross(t.e[1], t.e[2]);
  t.c2 = glm::dot(t.c, t.c);
  // Non-finite coordinates make some L non-finite (Inf or NaN).
  const bool finite = std::isfinite(t.L[0] + t.L[1] + t.L[2]);
  if (t.c2 > kWellShapedSine2 * t.L[1] * t.L[2])
  {
    return finite;
  }
  const bool k0 = t.L[0] >= t.L[1] && t.L[0] >= t.L[2];
  const bool k1 = !k0 && t.L[1] >= t.L[2];
  const int i = k0 ? 1 : (k1 ? 2 : 0);
  const int j = (i + 1) % 3;
  t.c = glm::cross(t.e[i], t.e[j]);
  t.c2 = glm::dot(t.c, t.c);
  // c2 > bound is false for NaN and for zero area.
  return finite && t.c2 > kCollinearSine2 * t.L[i] * t.L[j];
}

/// Weighted normals of the three corners of a valid triangle.
/// weightScale: brings unscaled Area/Max weights to the scaled units (1 when
/// the edges were scaled).
template<NormalWeighting W>
LI_FORCE_INLINE void TriangleCorners(const Triangle& t, double weightScale, dvec3 w[3]) noexcept
{
  if constexpr (W == NormalWeighting::Uniform)
  {
    w[0] = UnitFromSquared(t.c, t.c2);
    w[1] = w[0];
    w[2] = w[0];
  }
  else if constexpr (W == NormalWeighting::Area)
  {
    w[0] = (0.5 * weightScale) * t.c;
    w[1] = w[0];
    w[2] = w[0];
  }
  else if constexpr (W == NormalWeighting::Angle)
  {
    // Interior angle at corner i between the two edges leaving it:
    // atan2(|a x b|, a.b), |a x b| = |c| at every corner of a triangle.
    const dvec3 n = UnitFromSquared(t.c, t.c2);
    const double s = std::sqrt(t.c2);
    w[0] = n * std::atan2(s, -glm::dot(t.e[1], t.e[2]));
    w[1] = n * std::atan2(s, -glm::dot(t.e[2], t.e[0]));
    w[2] = n * std::atan2(s, -glm::dot(t.e[0], t.e[1]));
  }
  else
  {
    // Max 1999: (a x b) / (|a|^2 |b|^2) with a, b the edges at the corner;
    // a x b = c at every corner. Corner 0 has edges e1 and e2, and so on.
    const double product = t.L[0] * t.L[1] * t.L[2];
    if (product > 1e-300 && product < 1e300)
    {
      // One division: 1 / (L1 L2) = L0 / (L0 L1 L2).
      const dvec3 u = t.c * (weightScale / product);
      w[0] = u * t.L[0];
      w[1] = u * t.L[1];
      w[2] = u * t.L[2];
    }
    else
    {
      w[0] = (t.c * weightScale) * (1.0 / (t.L[1] * t.L[2]));
      w[1] = (t.c * weightScale) * (1.0 / (t.L[2] * t.L[0]));
      w[2] = (t.c * weightScale) * (1.0 / (t.L[0] * t.L[1]));
    }
  }
}

/// A polygon of n >= 4 points: validity (ids and geometry) and area vector.
template<typename P>
inline bool MakePolygon(Span<const Vec3<P>> points,
  const std::int64_t* ids,
  std::int64_t n,
  double scale,
  dvec3& c,
  double& c2) noexcept
{
  const std::uint64_t size = points.size();
  const dvec3 q0(points[static_cast<std::size_t>(ids[0])]);
  c = dvec3(0.0);
  double perimeter2 = 0.0;
  dvec3 prev(0.0);
  for (std::int64_t i = 1; i < n; ++i)
  {
    const dvec3 d = (dvec3(points[static_cast<std::size_t>(ids[i])]) - q0) * scale;
    if (i >= 2)
    {
      c += glm::cross(prev, d);
    }
    perimeter2 += glm::dot(d - prev, d - prev);
    prev = d;
  }
  perimeter2 += glm::dot(prev, prev);
  (void)size;
  c2 = glm::dot(c, c);
  return std::isfinite(perimeter2) && std::isfinite(c2) &&
    c2 > kCollinearSine2 * perimeter2 * perimeter2;
}

/// Weighted normal of corner i of a valid polygon with area vector c, unit
/// normal n. Each corner uses its two incident edges: the angle is the
/// interior angle in [0, 2 pi) (reflex when a x b opposes n), Max's weight is
/// |a x b| / (|a|^2 |b|^2) on n. A corner with a zero-length edge has no angle
/// (Angle and Max give it nothing).
template<NormalWeighting W>
inline dvec3 PolygonCorner(const dvec3& qPrev,
  const dvec3& q,
  const dvec3& qNext,
  double scale,
  const dvec3& c,
  const dvec3& n) noexcept
{
  if constexpr (W == NormalWeighting::Uniform)
  {
    (void)qPrev, (void)q, (void)qNext, (void)scale, (void)c;
    return n;
  }
  else if constexpr (W == NormalWeighting::Area)
  {
    (void)qPrev, (void)q, (void)qNext, (void)scale, (void)n;
    return 0.5 * c;
  }
  else
  {
    (void)c;
    const dvec3 a = (qNext - q) * scale;
    const dvec3 b = (qPrev - q) * scale;
    const double la = glm::dot(a, a);
    const double lb = glm::dot(b, b);
    if (!(la > 0.0) || !(lb > 0.0))
    {
      return dvec3(0.0);
    }
    const dvec3 x = glm::cross(a, b);
    const double s = glm::length(x);
    if constexpr (W == NormalWeighting::Angle)
    {
      double alpha = std::atan2(s, glm::dot(a, b));
      if (glm::dot(x, n) < 0.0)
      {
        alpha = 2.0 * 3.14159265358979323846 - alpha;
      }
      return n * alpha;
    }
    else
    {
      return n * (s / (la * lb));
    }
  }
}

/// Number of points of face f, or -1 when its offsets are unusable (negative,
/// decreasing, or past the end of the connectivity).
inline std::int64_t FaceSize(const std::int64_t* off,
  std::size_t f,
  std::uint64_t connSize) noexcept
{
  const std::int64_t begin = off[f];
  const std::int64_t end = off[f + 1];
  return (begin >= 0 && end >= begin && static_cast<std::uint64_t>(end) <= connSize) ? end - begin
                                                                                     : -1;
}

inline bool IdsInRange(const std::int64_t* ids, std::int64_t n, std::uint64_t size) noexcept
{
  for (std::int64_t i = 0; i < n; ++i)
  {
    if (static_cast<std::uint64_t>(ids[i]) >= size)
    {
      return false;
    }
  }
  return true;
}

/// The float fast path for triangles of float points: the squared edge
/// lengths, scaled by the exact power of two scale^2, must lie in
/// [2^-40, 2^40] (within 2^20 of the characteristic edge), so products of
/// three and their inverses stay far inside float's normal range, and the
/// squared sine of the angle at corner 0 (else at the corner opposite the
/// longest edge) must exceed 1/16 (angle between 14.5 and 165.5 degrees), so
/// the float cross product of that corner's edges is accurate to a few ulps (float differences of
/// float points are correctly rounded, whatever the offset of the face). Any other triangle takes
/// the double path.
constexpr float kFastLow = 0x1p-40f;
constexpr float kFastHigh = 0x1p40f;
constexpr float kFastSine2 = 0.0625f;

#if LI_NORMALS_SSE2
/// (x, y, z, 0) from three floats (reads exactly those 12 bytes).
LI_FORCE_INLINE __m128 Load3(const float* p) noexcept
{
  // An unaligned 8-byte load (GCC and Clang declare it with an unaligned,
  // may-alias type).
  const __m128 xy = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
  return _mm_movelh_ps(xy, _mm_load_ss(p + 2));
}

/// (a x b) * s in the x, y, z lanes (as glm::cross, then the scaling).
LI_FORCE_INLINE __m128 Cross3(__m128 a, __m128 b, __m128 s) noexcept
{
  return _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1)),
                                 _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 1, 0, 2))),
                      _mm_mul_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2)),
                        _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1)))),
    s);
}

/// (x*x + y*y) + z*z in lane 0 (as glm::dot).
LI_FORCE_INLINE __m128 Dot3(__m128 c) noexcept
{
  const __m128 cc = _mm_mul_ps(c, c);
  return _mm_add_ss(_mm_add_ss(cc, _mm_shuffle_ps(cc, cc, _MM_SHUFFLE(1, 1, 1, 1))),
    _mm_shuffle_ps(cc, cc, _MM_SHUFFLE(2, 2, 2, 2)));
}

/// a += w (x, y, z lanes), float sums.
LI_FORCE_INLINE void Add3(Vec3<float>& a, __m128 w) noexcept
{
  float* p = &a.x;
  const __m128 s = _mm_add_ps(Load3(p), w);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(p), _mm_castps_si128(s));
  _mm_store_ss(p + 2, _mm_movehl_ps(s, s));
}

/// a += w (x, y, z lanes), double sums.
LI_FORCE_INLINE void Add3(Vec3<double>& a, __m128 w) noexcept
{
  double* p = &a.x;
  _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), _mm_cvtps_pd(w)));
  _mm_store_sd(p + 2, _mm_add_sd(_mm_load_sd(p + 2), _mm_cvtps_pd(_mm_movehl_ps(w, w))));
}
#endif

/// a += w for a weight of the double or the portable float path.
template<typename A, typename T>
LI_FORCE_INLINE void Add3(Vec3<A>& a, const Vec3<T>& w) noexcept
{
  a += Vec3<A>(w);
}

/// The per-face arithmetic of PointNormals: one function of the face's points
/// (and of the call's scale), the same for every thread.
template<typename P, NormalWeighting W>
struct FaceKernel
{
  Span<const Vec3<P>> points;
  const std::int64_t* off;
  const std::int64_t* conn;
  std::uint64_t connSize;
  double scale;
  double weightScale; ///< brings unscaled float-point weights to scaled units
  float scale2;       ///< scale^2 as a float (fast path only)
  bool fast;          ///< the float fast path is usable (scale^2 is a normal float)

  static constexpr bool kHasFastPath = std::is_same<P, float>::value && W != NormalWeighting::Angle;

  /// The call's scale 2^-k (ScaleOfBox) and what follows from it.
  void SetScale(double s) noexcept
  {
    this->scale = s;
    this->weightScale = kScaleEdges<P> ? 1.0
      : W == NormalWeighting::Area     ? s * s
      : W == NormalWeighting::Max      ? 1.0 / (s * s)
                                       : 1.0;
    // s = 2^-k; the fast path needs s^2 and the unscaled squared lengths it
    // admits (2^(2k +- 40)) well inside float's normal range.
    int exponent = 0;
    std::frexp(s, &exponent);
    this->fast = exponent >= -30 && exponent <= 30;
    this->scale2 = this->fast ? static_cast<float>(s * s) : 1.0f;
  }

  /**
   * Evaluates face f: calls add(id, weight) for its corners with owned(id),
   * in cell order, and returns true; returns false (adding nothing) for a
   * degenerate face. *allOwned is set to whether every corner was owned.
   */
  template<typename Owned, typename Add>
  LI_FORCE_INLINE bool Face(std::size_t f, const Owned& owned, const Add& add, bool* allOwned) const
  {
    const std::int64_t begin = this->off[f];
    const std::int64_t end = this->off[f + 1];
    const std::uint64_t nPoints = this->points.size();
    if (end - begin == 3 && begin >= 0 && static_cast<std::uint64_t>(end) <= this->connSize)
    {
      const std::int64_t* ids = this->conn + begin;
      const std::int64_t i0 = ids[0];
      const std::int64_t i1 = ids[1];
      const std::int64_t i2 = ids[2];
      if (static_cast<std::uint64_t>(i0) >= nPoints || static_cast<std::uint64_t>(i1) >= nPoints ||
        static_cast<std::uint64_t>(i2) >= nPoints)
      {
        return false;
      }
      const bool o0 = owned(i0);
      const bool o1 = owned(i1);
      const bool o2 = owned(i2);
      *allOwned = o0 && o1 && o2;
      if constexpr (kHasFastPath)
      {
        if (this->FastTriangle(i0, i1, i2, o0, o1, o2, add))
        {
          return true;
        }
      }
      return this->DoubleTriangle(i0, i1, i2, o0, o1, o2, add);
    }
    return this->Polygon(begin, end, owned, add, allOwned);
  }

  /// The float path; false when the face needs the double path (it then
  /// adds nothing). The SSE2 code (every x86-64 CPU has SSE2) and the
  /// portable code do the same float operations in the same order, lane by
  /// lane, so they give the same bits.
  template<typename Add>
  LI_FORCE_INLINE bool FastTriangle(std::int64_t i0,
    std::int64_t i1,
    std::int64_t i2,
    bool o0,
    bool o1,
    bool o2,
    const Add& add) const
  {
    if (!this->fast)
    {
      return false;
    }
    const float* pts = reinterpret_cast<const float*>(this->points.data());
#if LI_NORMALS_SSE2
    const __m128 p0 = Load3(pts + 3 * i0);
    const __m128 p1 = Load3(pts + 3 * i1);
    const __m128 p2 = Load3(pts + 3 * i2);
    const __m128 e0 = _mm_sub_ps(p2, p1);
    const __m128 e1 = _mm_sub_ps(p0, p2);
    const __m128 e2 = _mm_sub_ps(p1, p0);
    const __m128 s2 = _mm_set1_ps(this->scale2);
    // L = (L0, L1, L2, 0), each (x*x + y*y) + z*z, then scaled.
    const __m128 q0 = _mm_mul_ps(e0, e0);
    const __m128 q1 = _mm_mul_ps(e1, e1);
    const __m128 q2 = _mm_mul_ps(e2, e2);
    const __m128 zero = _mm_setzero_ps();
    const __m128 t0 = _mm_unpacklo_ps(q0, q1);   // q0x q1x q0y q1y
    const __m128 t1 = _mm_unpackhi_ps(q0, q1);   // q0z q1z 0 0
    const __m128 t2 = _mm_unpacklo_ps(q2, zero); // q2x 0 q2y 0
    const __m128 t3 = _mm_unpackhi_ps(q2, zero); // q2z 0 0 0
    const __m128 L = _mm_mul_ps(
      _mm_add_ps(_mm_add_ps(_mm_movelh_ps(t0, t2), _mm_movehl_ps(t2, t0)), _mm_movelh_ps(t1, t3)),
      s2);
    // c = e1 x e2, scaled; c2 = (cx*cx + cy*cy) + cz*cz.
    __m128 c = Cross3(e1, e2, s2);
    __m128 c2 = Dot3(c);
    const __m128 L1 = _mm_shuffle_ps(L, L, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 L2 = _mm_shuffle_ps(L, L, _MM_SHUFFLE(2, 2, 2, 2));
    // False for NaN/Inf coordinates (comparisons with NaN fail).
    const int inRange = _mm_movemask_ps(
      _mm_and_ps(_mm_cmpge_ps(L, _mm_set1_ps(kFastLow)), _mm_cmple_ps(L, _mm_set1_ps(kFastHigh))));
    if ((inRange & 7) != 7)
    {
      return false;
    }
    if (!_mm_comigt_ss(c2, _mm_mul_ss(_mm_set_ss(kFastSine2), _mm_mul_ss(L1, L2))))
    {
      // The best-conditioned pair: the two shortest edges.
      const float l0 = _mm_cvtss_f32(L);
      const float l1 = _mm_cvtss_f32(L1);
      const float l2 = _mm_cvtss_f32(L2);
      if (l0 >= l1 && l0 >= l2)
      {
        return false;
      }
      const bool k1 = l1 >= l2;
      c = k1 ? Cross3(e2, e0, s2) : Cross3(e0, e1, s2);
      c2 = Dot3(c);
      const float la = k1 ? l2 : l0;
      const float lb = k1 ? l0 : l1;
      if (!(_mm_cvtss_f32(c2) > kFastSine2 * (la * lb)))
      {
        return false;
      }
    }
    if constexpr (W == NormalWeighting::Max)
    {
      // c / (La Lb) at each corner with one division:
      // 1 / (L1 L2) = L0 / (L0 L1 L2).
      const __m128 inv = _mm_div_ss(_mm_set_ss(1.0f), _mm_mul_ss(_mm_mul_ss(L, L1), L2));
      const __m128 u = _mm_mul_ps(c, _mm_shuffle_ps(inv, inv, 0));
      AddOwnedCorners(add,
        o0,
        o1,
        o2,
        i0,
        i1,
        i2,
        _mm_mul_ps(u, _mm_shuffle_ps(L, L, 0)),
        _mm_mul_ps(u, L1),
        _mm_mul_ps(u, L2));
    }
    else
    {
      __m128 w;
      if constexpr (W == NormalWeighting::Area)
      {
        w = _mm_mul_ps(_mm_set1_ps(0.5f), c);
      }
      else
      {
        const __m128 r = _mm_div_ss(_mm_set_ss(1.0f), _mm_sqrt_ss(c2));
        w = _mm_mul_ps(c, _mm_shuffle_ps(r, r, 0));
      }
      AddOwnedCorners(add, o0, o1, o2, i0, i1, i2, w, w, w);
    }
    return true;
#else
    const glm::vec3 p0 = glm::make_vec3(pts + 3 * i0);
    const glm::vec3 p1 = glm::make_vec3(pts + 3 * i1);
    const glm::vec3 p2 = glm::make_vec3(pts + 3 * i2);
    const glm::vec3 e0 = p2 - p1;
    const glm::vec3 e1 = p0 - p2;
    const glm::vec3 e2 = p1 - p0;
    const float s2 = this->scale2;
    const float L0 = glm::dot(e0, e0) * s2;
    const float L1 = glm::dot(e1, e1) * s2;
    const float L2 = glm::dot(e2, e2) * s2;
    glm::vec3 c = glm::cross(e1, e2) * s2;
    float c2 = glm::dot(c, c);
    // False for NaN/Inf coordinates (comparisons with NaN fail).
    const bool inRange = (L0 >= kFastLow) & (L0 <= kFastHigh) & (L1 >= kFastLow) &
      (L1 <= kFastHigh) & (L2 >= kFastLow) & (L2 <= kFastHigh);
    if (!inRange)
    {
      return false;
    }
    if (!(c2 > kFastSine2 * (L1 * L2)))
    {
      // The best-conditioned pair: the two shortest edges.
      if (L0 >= L1 && L0 >= L2)
      {
        return false;
      }
      const bool k1 = L1 >= L2;
      c = (k1 ? glm::cross(e2, e0) : glm::cross(e0, e1)) * s2;
      c2 = glm::dot(c, c);
      const float la = k1 ? L2 : L0;
      const float lb = k1 ? L0 : L1;
      if (!(c2 > kFastSine2 * (la * lb)))
      {
        return false;
      }
    }
    if constexpr (W == NormalWeighting::Max)
    {
      const glm::vec3 u = c * (1.0f / (L0 * L1 * L2));
      AddOwnedCorners(add, o0, o1, o2, i0, i1, i2, u * L0, u * L1, u * L2);
    }
    else
    {
      const glm::vec3 w = W == NormalWeighting::Area ? 0.5f * c : c * (1.0f / std::sqrt(c2));
      AddOwnedCorners(add, o0, o1, o2, i0, i1, i2, w, w, w);
    }
    return true;
#endif
  }

  /// The double path (out of line: it keeps the fast loop small).
  template<typename Add>
  LI_NO_INLINE bool DoubleTriangle(std::int64_t i0,
    std::int64_t i1,
    std::int64_t i2,
    bool o0,
    bool o1,
    bool o2,
    const Add& add) const
  {
    const Vec3<P>* pts = this->points.data();
    li::Triangle t;
    if (!MakeTriangle<kScaleEdges<P>>(
          dvec3(pts[i0]), dvec3(pts[i1]), dvec3(pts[i2]), this->scale, t))
    {
      return false;
    }
    dvec3 w[3];
    TriangleCorners<W>(t, this->weightScale, w);
    AddOwnedCorners(add, o0, o1, o2, i0, i1, i2, w[0], w[1], w[2]);
    return true;
  }

  template<typename Owned, typename Add>
  LI_NO_INLINE bool Polygon(std::int64_t begin,
    std::int64_t end,
    const Owned& owned,
    const Add& add,
    bool* allOwned) const
  {
    if (begin < 0 || end < begin || static_cast<std::uint64_t>(end) > this->connSize)
    {
      return false; // unusable offsets
    }
    const std::int64_t n = end - begin;
    const std::int64_t* ids = this->conn + begin;
    if (n < 3 || !IdsInRange(ids, n, this->points.size()))
    {
      return false;
    }
    dvec3 c;
    double c2 = 0.0;
    if (!MakePolygon(this->points, ids, n, this->scale, c, c2))
    {
      return false;
    }
    const Vec3<P>* pts = this->points.data();
    const dvec3 unit = UnitFromSquared(c, c2);
    bool all = true;
    for (std::int64_t i = 0; i < n; ++i)
    {
      if (!owned(ids[i]))
      {
        all = false;
        continue;
      }
      const dvec3 q(pts[ids[i]]);
      const dvec3 qPrev(pts[ids[i == 0 ? n - 1 : i - 1]]);
      const dvec3 qNext(pts[ids[i + 1 == n ? 0 : i + 1]]);
      add(ids[i], PolygonCorner<W>(qPrev, q, qNext, this->scale, c, unit));
    }
    *allOwned = all;
    return true;
  }
};

/// Whether map k says point v is used (maps of `words` bytes, one after the
/// other; bytes, not bits: setting one is a plain store, where or-ing bits
/// into a word would chain the faces through memory).
LI_FORCE_INLINE bool UsedBy(const std::uint8_t* bits, std::size_t words, unsigned k, std::int64_t v)
{
  return bits[k * words + static_cast<std::size_t>(v)] != 0;
}

/// Ownership tests. A point is owned by the first thread whose face range
/// uses it (byte map k: the points used by range k, for k < threads - 1), by the
/// last thread if no earlier range uses it.
struct OwnAll
{
  LI_FORCE_INLINE bool operator()(std::int64_t) const { return true; }
};
/// Owned by thread t, for a face of t's own range (which uses the point):
/// no earlier range uses it.
struct OwnUnlessEarlier
{
  const std::uint8_t* bits;
  std::size_t words;
  unsigned t;
  LI_FORCE_INLINE bool operator()(std::int64_t v) const
  {
    for (unsigned k = 0; k < this->t; ++k)
    {
      if (UsedBy(this->bits, this->words, k, v))
      {
        return false;
      }
    }
    return true;
  }
};
/// Owned by thread t < threads - 1, for a face of a later range: range t uses
/// it and no earlier range does.
struct OwnExactly
{
  const std::uint8_t* bits;
  std::size_t words;
  unsigned t;
  LI_FORCE_INLINE bool operator()(std::int64_t v) const
  {
    return UsedBy(this->bits, this->words, this->t, v) &&
      OwnUnlessEarlier{ this->bits, this->words, this->t }(v);
  }
};

/**
 * Adds the weighted corner normals of faces [begin, end) to acc for the
 * corners owned(id), in increasing face order, and returns the number of
 * degenerate faces among them. With seam non-null, appends every valid face
 * with a corner not owned (its other owners add it later).
 */
#if LI_NORMALS_SSE2
/**
 * Faces f .. f+3 of a range, four float-path triangles at once (one per SSE
 * lane; each lane does the operations of FaceKernel::FastTriangle in the same
 * order, so the bits are the same). The faces are then added in order; a
 * face that is not a float-path triangle goes through kernel.Face alone.
 */
template<typename P, NormalWeighting W, typename Owned, typename Add>
LI_FORCE_INLINE void FourFaces(const FaceKernel<P, W>& k,
  std::size_t f,
  const Owned& owned,
  const Add& add,
  std::size_t& degenerate,
  std::vector<std::size_t>* seam)
{
  const std::int64_t* o = k.off + f;
  const std::uint64_t nPoints = k.points.size();
  int ok = 0; // lanes on the float path
  __m128 w[3][4];
  std::int64_t ids[12];
  const std::int64_t b0 = o[0];
  if (o[1] - b0 == 3 && o[2] - o[1] == 3 && o[3] - o[2] == 3 && o[4] - o[3] == 3 && b0 >= 0 &&
    static_cast<std::uint64_t>(o[4]) <= k.connSize)
  {
    const std::int64_t* c = k.conn + b0;
    bool inRange = true;
    for (int i = 0; i < 12; ++i)
    {
      ids[i] = c[i];
      inRange &= static_cast<std::uint64_t>(c[i]) < nPoints;
    }
    if (inRange)
    {
      const float* pts = reinterpret_cast<const float*>(k.points.data());
      __m128 X[3], Y[3], Z[3];
      for (int corner = 0; corner < 3; ++corner)
      {
        __m128 r0 = Load3(pts + 3 * ids[corner]);
        __m128 r1 = Load3(pts + 3 * ids[3 + corner]);
        __m128 r2 = Load3(pts + 3 * ids[6 + corner]);
        __m128 r3 = Load3(pts + 3 * ids[9 + corner]);
        _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
        X[corner] = r0;
        Y[corner] = r1;
        Z[corner] = r2;
      }
      const __m128 s2 = _mm_set1_ps(k.scale2);
      // e0 = p2 - p1, e1 = p0 - p2, e2 = p1 - p0.
      const __m128 e0x = _mm_sub_ps(X[2], X[1]), e0y = _mm_sub_ps(Y[2], Y[1]),
                   e0z = _mm_sub_ps(Z[2], Z[1]);
      const __m128 e1x = _mm_sub_ps(X[0], X[2]), e1y = _mm_sub_ps(Y[0], Y[2]),
                   e1z = _mm_sub_ps(Z[0], Z[2]);
      const __m128 e2x = _mm_sub_ps(X[1], X[0]), e2y = _mm_sub_ps(Y[1], Y[0]),
                   e2z = _mm_sub_ps(Z[1], Z[0]);
      const auto dot = [](__m128 x, __m128 y, __m128 z)
      { return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z)); };
      const __m128 L0 = _mm_mul_ps(dot(e0x, e0y, e0z), s2);
      const __m128 L1 = _mm_mul_ps(dot(e1x, e1y, e1z), s2);
      const __m128 L2 = _mm_mul_ps(dot(e2x, e2y, e2z), s2);
      const __m128 cx = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(e1y, e2z), _mm_mul_ps(e1z, e2y)), s2);
      const __m128 cy = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(e1z, e2x), _mm_mul_ps(e1x, e2z)), s2);
      const __m128 cz = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(e1x, e2y), _mm_mul_ps(e1y, e2x)), s2);
      const __m128 c2 = dot(cx, cy, cz);
      const __m128 lo = _mm_set1_ps(kFastLow);
      const __m128 hi = _mm_set1_ps(kFastHigh);
      const __m128 good =
        _mm_and_ps(_mm_and_ps(_mm_and_ps(_mm_cmpge_ps(L0, lo), _mm_cmple_ps(L0, hi)),
                     _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(L1, lo), _mm_cmple_ps(L1, hi)),
                       _mm_and_ps(_mm_cmpge_ps(L2, lo), _mm_cmple_ps(L2, hi)))),
          _mm_cmpgt_ps(c2, _mm_mul_ps(_mm_set1_ps(kFastSine2), _mm_mul_ps(L1, L2))));
      ok = _mm_movemask_ps(good);
      if (ok != 0)
      {
        __m128 wx[3], wy[3], wz[3];
        if constexpr (W == NormalWeighting::Max)
        {
          const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_mul_ps(_mm_mul_ps(L0, L1), L2));
          const __m128 ux = _mm_mul_ps(cx, inv), uy = _mm_mul_ps(cy, inv), uz = _mm_mul_ps(cz, inv);
          const __m128 L[3] = { L0, L1, L2 };
          for (int corner = 0; corner < 3; ++corner)
          {
            wx[corner] = _mm_mul_ps(ux, L[corner]);
            wy[corner] = _mm_mul_ps(uy, L[corner]);
            wz[corner] = _mm_mul_ps(uz, L[corner]);
          }
        }
        else
        {
          __m128 r;
          if constexpr (W == NormalWeighting::Area)
          {
            r = _mm_set1_ps(0.5f);
            wx[0] = _mm_mul_ps(r, cx);
            wy[0] = _mm_mul_ps(r, cy);
            wz[0] = _mm_mul_ps(r, cz);
          }
          else
          {
            r = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(c2));
            wx[0] = _mm_mul_ps(cx, r);
            wy[0] = _mm_mul_ps(cy, r);
            wz[0] = _mm_mul_ps(cz, r);
          }
          for (int corner = 1; corner < 3; ++corner)
          {
            wx[corner] = wx[0];
            wy[corner] = wy[0];
            wz[corner] = wz[0];
          }
        }
        for (int corner = 0; corner < 3; ++corner)
        {
          __m128 r0 = wx[corner], r1 = wy[corner], r2 = wz[corner], r3 = _mm_setzero_ps();
          _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
          w[corner][0] = r0;
          w[corner][1] = r1;
          w[corner][2] = r2;
          w[corner][3] = r3;
        }
      }
    }
  }
  for (int j = 0; j < 4; ++j)
  {
    bool allOwned = true;
    if ((ok >> j) & 1)
    {
      const std::int64_t* id = ids + 3 * j;
      const bool o0 = owned(id[0]);
      const bool o1 = owned(id[1]);
      const bool o2 = owned(id[2]);
      allOwned = o0 && o1 && o2;
      AddOwnedCorners(add, o0, o1, o2, id[0], id[1], id[2], w[0][j], w[1][j], w[2][j]);
    }
    else if (!k.Face(f + j, owned, add, &allOwned))
    {
      ++degenerate;
      continue;
    }
    if (seam && !allOwned)
    {
      seam->push_back(f + j);
    }
  }
}
#endif

template<typename A, typename Kernel, typename Owned>
std::size_t AccumulateRange(const Kernel& kernel,
  std::size_t begin,
  std::size_t end,
  const Owned& owned,
  Vec3<A>* acc,
  std::vector<std::size_t>* seam)
{
  std::size_t degenerate = 0;
  const Kernel k = kernel; // a local copy: its fields stay in registers
  const auto add = [acc](std::int64_t id, const auto& w) { Add3(acc[id], w); };
  std::size_t f = begin;
#if LI_NORMALS_SSE2
  if constexpr (Kernel::kHasFastPath)
  {
    if (k.fast)
    {
      for (; f + 4 <= end; f += 4)
      {
        FourFaces(k, f, owned, add, degenerate, seam);
      }
    }
  }
#endif
  for (; f < end; ++f)
  {
    bool allOwned = true;
    if (!k.Face(f, owned, add, &allOwned))
    {
      ++degenerate;
    }
    else if (seam && !allOwned)
    {
      seam->push_back(f);
    }
  }
  return degenerate;
}

/// Adds the corners owned(id) of the listed (valid) faces, in list order.
template<typename A, typename Kernel, typename Owned>
void AccumulateList(const Kernel& kernel,
  const std::vector<std::size_t>& faces,
  const Owned& owned,
  Vec3<A>* acc)
{
  const auto add = [acc](std::int64_t id, const auto& w) { Add3(acc[id], w); };
  const Kernel k = kernel;
  for (const std::size_t f : faces)
  {
    bool allOwned = true;
    k.Face(f, owned, add, &allOwned);
  }
}

template<typename A, typename N>
std::size_t NormalizeRange(const Vec3<A>* acc,
  std::int64_t lo,
  std::int64_t hi,
  Vec3<N>* out,
  std::uint8_t* valid)
{
  // Normalize in the wider of the accumulation and output types, so double
  // output is unit to double precision even after float accumulation.
  using T = std::conditional_t<(sizeof(N) > sizeof(A)), N, A>;
  // Squares of the components are exact enough between these bounds; outside
  // them li::SafeNormalize rescales by a power of two first.
  constexpr T kLow = std::is_same<T, float>::value ? T(1e-30) : T(1e-280);
  constexpr T kHigh = std::is_same<T, float>::value ? T(1e30) : T(1e280);
  std::size_t missing = 0;
  for (std::int64_t v = lo; v < hi; ++v)
  {
    const Vec3<T> s(acc[v - lo]);
    const T s2 = glm::dot(s, s);
    Vec3<T> n;
    bool ok = true;
    if (s2 > kLow && s2 < kHigh)
    {
      n = s * (T(1) / std::sqrt(s2));
    }
    else
    {
      const NormalResult<T> r = SafeNormalize(s);
      n = r.normal;
      ok = r.Ok();
    }
    out[v] = Vec3<N>(n);
    missing += ok ? 0 : 1;
    if (valid)
    {
      valid[v] = ok ? 1 : 0;
    }
  }
  return missing;
}

/**
 * The plain average of the unit normals of the valid faces around each point
 * that NormalizeRange left without a normal (pointNormals (0, 0, 0)): its
 * weights were all zero (Max and Angle at a straight or zero-length corner)
 * or their sum cancelled or left the range. The faces that touch such a
 * point are listed in parallel (ranges in face order), then added serially in
 * increasing face order, so the result is the same for any thread count.
 * Returns the number of points that got a normal.
 */
template<typename P, typename N>
std::size_t PlainAverageOfUnnormalized(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  double scale,
  unsigned nThreads,
  Span<Vec3<N>> pointNormals,
  std::uint8_t* valid)
{
  const std::size_t nPoints = points.size();
  const std::size_t nFaces = cells.Size();
  std::vector<std::uint8_t> missing(nPoints, 0);
  std::vector<std::int64_t> ids;
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    const Vec3<N>& n = pointNormals[v];
    if (n.x == N(0) && n.y == N(0) && n.z == N(0))
    {
      missing[v] = 1;
      ids.push_back(static_cast<std::int64_t>(v));
    }
  }
  if (ids.empty())
  {
    return 0;
  }
  std::vector<std::vector<std::size_t>> faces(nThreads);
  ParallelRanges(nFaces,
    nThreads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      for (std::size_t f = begin; f < end; ++f)
      {
        const std::int64_t n = FaceSize(cells.offsets.data(), f, cells.connectivity.size());
        const std::int64_t* face = cells.connectivity.data() + (n > 0 ? cells.offsets[f] : 0);
        for (std::int64_t i = 0; i < n; ++i)
        {
          if (static_cast<std::uint64_t>(face[i]) < nPoints &&
            missing[static_cast<std::size_t>(face[i])])
          {
            faces[t].push_back(f);
            break;
          }
        }
      }
    });
  FaceKernel<P, NormalWeighting::Uniform> kernel;
  kernel.points = points;
  kernel.off = cells.offsets.data();
  kernel.conn = cells.connectivity.data();
  kernel.connSize = cells.connectivity.size();
  kernel.SetScale(scale);
  std::vector<dvec3> sums(ids.size(), dvec3(0.0));
  const auto slot = [&](std::int64_t v)
  { return static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin()); };
  const auto owned = [&](std::int64_t v) { return missing[static_cast<std::size_t>(v)] != 0; };
  const auto add = [&](std::int64_t v, const auto& w) { Add3(sums[slot(v)], w); };
  for (const auto& list : faces)
  {
    for (const std::size_t f : list)
    {
      bool allOwned = true;
      kernel.Face(f, owned, add, &allOwned);
    }
  }
  std::size_t averaged = 0;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    const NormalResult<double> r = SafeNormalize(sums[i]);
    if (!r.Ok())
    {
      continue;
    }
    const auto v = static_cast<std::size_t>(ids[i]);
    pointNormals[v] = Vec3<N>(r.normal);
    if (valid)
    {
      valid[v] = 1;
    }
    ++averaged;
  }
  return averaged;
}

/// The workspace's scratch sums of type A.
template<typename A>
std::vector<Vec3<A>>& Sums(NormalsWorkspace& ws);
template<>
std::vector<Vec3<double>>& Sums<double>(NormalsWorkspace& ws)
{
  return ws.doubleSums;
}
template<>
std::vector<Vec3<float>>& Sums<float>(NormalsWorkspace& ws)
{
  return ws.floatSums;
}

template<typename P, typename N, typename A, NormalWeighting W>
NormalsStatistics PointNormalsImpl(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  unsigned requestedThreads,
  NormalsWorkspace* workspace,
  Span<Vec3<N>> pointNormals,
  Span<std::uint8_t> pointValid)
{
  NormalsStatistics stats;
  const std::size_t nPoints = points.size();
  const std::size_t nFaces = cells.Size();
  const unsigned nThreads = ResolveThreads(requestedThreads, std::max(nPoints, nFaces));
  std::uint8_t* valid = pointValid.size() == nPoints ? pointValid.data() : nullptr;
  // Accumulate straight into the output when the types agree, else into a
  // scratch array (left uninitialized: zeroing it is its first touch).
  NormalsWorkspace local;
  NormalsWorkspace& ws = workspace ? *workspace : local;
  Vec3<A>* acc = nullptr;
  if constexpr (std::is_same<A, N>::value)
  {
    acc = pointNormals.data();
  }
  else
  {
    std::vector<Vec3<A>>& sums = Sums<A>(ws);
    if (sums.size() < nPoints)
    {
      sums.resize(nPoints);
    }
    acc = sums.data();
  }
  FaceKernel<P, W> kernel;
  kernel.points = points;
  kernel.off = cells.offsets.data();
  kernel.conn = cells.connectivity.data();
  kernel.connSize = cells.connectivity.size();
  if (nThreads == 1)
  {
    kernel.SetScale(EdgeScale(points, 1));
    std::fill(acc, acc + nPoints, Vec3<A>(A(0)));
    stats.degenerateFaces = AccumulateRange<A>(kernel, 0, nFaces, OwnAll{}, acc, nullptr);
    stats.pointsWithoutNormal =
      NormalizeRange<A, N>(acc, 0, static_cast<std::int64_t>(nPoints), pointNormals.data(), valid);
    if (stats.pointsWithoutNormal > 0)
    {
      stats.averagedPoints =
        PlainAverageOfUnnormalized<P, N>(points, cells, kernel.scale, 1, pointNormals, valid);
      stats.pointsWithoutNormal -= stats.averagedPoints;
    }
    return stats;
  }

  // 1. In parallel: the bounding box (for the scale), one byte map per thread
  // but the last of the points its face range uses, and (last thread) the
  // zeroed sums.
  const std::size_t words = nPoints;
  std::vector<std::uint8_t>& used = ws.usedPoints;
  if (used.size() < static_cast<std::size_t>(nThreads - 1) * words)
  {
    used.resize(static_cast<std::size_t>(nThreads - 1) * words);
  }
  std::uint8_t* bits = used.data();
  std::vector<dvec3> lo(nThreads), hi(nThreads);
  std::vector<std::vector<std::size_t>>& seams = ws.seamFaces;
  seams.resize(std::max<std::size_t>(seams.size(), nThreads));
  std::vector<std::size_t> degenerate(nThreads, 0);
  std::vector<std::size_t> missing(nThreads, 0);
  // One team of threads for the four passes, with a barrier between them
  // (starting threads per pass costs more than the passes on busy machines).
  Barrier barrier(nThreads);
  // Face ranges: thread 0 checks no owners (it owns every point it meets),
  // so it gets 10% more faces. Only speed depends on the partition.
  const auto FaceBegin = [nFaces, nThreads](unsigned t) -> std::size_t
  {
    if (t >= nThreads)
    {
      return nFaces;
    }
    const unsigned long long units = 10ull * nThreads + 1;
    const unsigned long long before = t == 0 ? 0 : 10ull * t + 1;
    return static_cast<std::size_t>((static_cast<unsigned long long>(nFaces) * before) / units);
  };
  RunThreads(nThreads,
    [&](unsigned t)
    {
      FiniteBox(
        points, PartBegin(nPoints, t, nThreads), PartBegin(nPoints, t + 1, nThreads), lo[t], hi[t]);
      if (t + 1 == nThreads)
      {
        // The last thread has no map to build: it zeroes the sums.
        std::fill(acc, acc + nPoints, Vec3<A>(A(0)));
      }
      else
      {
        std::uint8_t* mine = bits + static_cast<std::size_t>(t) * words;
        std::fill(mine, mine + words, std::uint8_t(0));
        const std::int64_t* off = kernel.off;
        const std::int64_t* conn = kernel.conn;
        for (std::size_t f = FaceBegin(t); f < FaceBegin(t + 1); ++f)
        {
          const std::int64_t n = FaceSize(off, f, kernel.connSize);
          const std::int64_t* ids = conn + off[f];
          if (n < 3 || !IdsInRange(ids, n, nPoints))
          {
            continue;
          }
          for (std::int64_t i = 0; i < n; ++i)
          {
            mine[static_cast<std::size_t>(ids[i])] = 1;
          }
        }
      }
      barrier.Wait();
      // Every thread forms the same scale from the same boxes.
      dvec3 l = lo[0];
      dvec3 h = hi[0];
      for (unsigned k = 1; k < nThreads; ++k)
      {
        l = glm::min(l, lo[k]);
        h = glm::max(h, hi[k]);
      }
      FaceKernel<P, W> mineKernel = kernel;
      mineKernel.SetScale(ScaleOfBox(l, h, nPoints));
      // 2. Each thread adds the corners it owns in its own range, listing
      // the faces with corners of earlier owners (the seam).
      const std::size_t b = FaceBegin(t);
      const std::size_t e = FaceBegin(t + 1);
      seams[t].clear();
      if (t == 0)
      {
        degenerate[t] = AccumulateRange<A>(mineKernel, b, e, OwnAll{}, acc, nullptr);
      }
      else
      {
        degenerate[t] =
          AccumulateRange<A>(mineKernel, b, e, OwnUnlessEarlier{ bits, words, t }, acc, &seams[t]);
      }
      barrier.Wait();
      // 3. Each thread adds its corners of the later ranges' seam faces, in
      // increasing face order.
      for (unsigned u = t + 1; u < nThreads; ++u)
      {
        AccumulateList<A>(mineKernel, seams[u], OwnExactly{ bits, words, t }, acc);
      }
      barrier.Wait();
      // 4. Normalize (any partition: each point is independent).
      const std::int64_t vb = static_cast<std::int64_t>(PartBegin(nPoints, t, nThreads));
      const std::int64_t ve = static_cast<std::int64_t>(PartBegin(nPoints, t + 1, nThreads));
      missing[t] = NormalizeRange<A, N>(acc + vb, vb, ve, pointNormals.data(), valid);
    });
  for (unsigned t = 0; t < nThreads; ++t)
  {
    stats.degenerateFaces += degenerate[t];
    stats.pointsWithoutNormal += missing[t];
  }
  if (stats.pointsWithoutNormal > 0)
  {
    for (unsigned t = 1; t < nThreads; ++t)
    {
      lo[0] = glm::min(lo[0], lo[t]);
      hi[0] = glm::max(hi[0], hi[t]);
    }
    stats.averagedPoints = PlainAverageOfUnnormalized<P, N>(
      points, cells, ScaleOfBox(lo[0], hi[0], nPoints), nThreads, pointNormals, valid);
    stats.pointsWithoutNormal -= stats.averagedPoints;
  }
  return stats;
}

template<typename P, typename N, typename A>
NormalsStatistics PointNormalsDispatch(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  const NormalsOptions& options,
  Span<Vec3<N>> pointNormals,
  Span<std::uint8_t> pointValid)
{
  switch (options.weighting)
  {
    case NormalWeighting::Uniform:
      return PointNormalsImpl<P, N, A, NormalWeighting::Uniform>(
        points, cells, options.threads, options.workspace, pointNormals, pointValid);
    case NormalWeighting::Area:
      return PointNormalsImpl<P, N, A, NormalWeighting::Area>(
        points, cells, options.threads, options.workspace, pointNormals, pointValid);
    case NormalWeighting::Angle:
      return PointNormalsImpl<P, N, A, NormalWeighting::Angle>(
        points, cells, options.threads, options.workspace, pointNormals, pointValid);
    case NormalWeighting::Max:
      break;
  }
  return PointNormalsImpl<P, N, A, NormalWeighting::Max>(
    points, cells, options.threads, options.workspace, pointNormals, pointValid);
}

#undef LI_FORCE_INLINE
#undef LI_NO_INLINE

} // namespace

template<typename P, typename N>
NormalsStatistics FaceNormals(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  Span<Vec3<N>> faceNormals,
  unsigned threads,
  Span<std::uint8_t> faceValid)
{
  NormalsStatistics stats;
  const std::size_t nFaces = cells.Size();
  if (faceNormals.size() < nFaces)
  {
    // Unusable input: every face is degenerate (and nothing is written
    // beyond the spans given).
    stats.degenerateFaces = nFaces;
    const std::size_t m = std::min(nFaces, faceNormals.size());
    std::fill(faceNormals.begin(), faceNormals.begin() + m, Vec3<N>(N(0)));
    if (faceValid.size() >= m)
    {
      std::fill(faceValid.begin(), faceValid.begin() + m, std::uint8_t(0));
    }
    return stats;
  }
  const unsigned nThreads = ResolveThreads(threads, nFaces);
  const std::uint64_t nPoints = points.size();
  const std::int64_t* off = cells.offsets.data();
  const std::int64_t* conn = cells.connectivity.data();
  const std::uint64_t connSize = cells.connectivity.size();
  // The scale only matters to polygons and double points' triangles (float
  // points' triangles are formed unscaled): the bounds pass only for them.
  bool scaled = kScaleEdges<P>;
  for (std::size_t f = 0; f < nFaces && !scaled; ++f)
  {
    scaled = off[f + 1] - off[f] != 3;
  }
  const double scale = scaled ? EdgeScale(points, nThreads) : 1.0;
  std::uint8_t* valid = faceValid.size() == nFaces ? faceValid.data() : nullptr;
  std::vector<std::size_t> degenerate(nThreads, 0);
  RunThreads(nThreads,
    [&](unsigned t)
    {
      // Blocks of faces, each in passes the compiler vectorizes: the
      // triangles' corners gathered, their edges and area vectors (the
      // arithmetic of MakeTriangle's first answer), then the faces that need
      // more (an ill-conditioned corner 0, polygons) one by one, then the
      // square roots and divisions of the block, then the normals. Every face
      // gets the operations, in the order, of MakeTriangle or MakePolygon and
      // UnitFromSquared.
      constexpr std::size_t kBlock = 128;
      double q[9][kBlock];
      dvec3 area[kBlock];
      double area2[kBlock];
      double bound[kBlock];
      double sum[kBlock];
      double inverse[kBlock];
      std::uint8_t kind[kBlock]; // 0 invalid, 1 triangle, 2 polygon
      std::uint8_t ok[kBlock];
      std::size_t count = 0;
      const std::size_t last = PartBegin(nFaces, t + 1, nThreads);
      for (std::size_t first = PartBegin(nFaces, t, nThreads); first < last; first += kBlock)
      {
        const std::size_t m = std::min(kBlock, last - first);
        for (std::size_t i = 0; i < m; ++i)
        {
          const std::size_t f = first + i;
          const std::int64_t n = FaceSize(off, f, connSize);
          const std::int64_t* ids = conn + off[f];
          const bool good = n >= 3 && IdsInRange(ids, n, nPoints);
          kind[i] = !good ? 0 : (n == 3 ? 1 : 2);
          for (int k = 0; k < 3; ++k)
          {
            const dvec3 x =
              kind[i] == 1 ? dvec3(points[static_cast<std::size_t>(ids[k])]) : dvec3(0.0);
            q[3 * k][i] = x.x;
            q[3 * k + 1][i] = x.y;
            q[3 * k + 2][i] = x.z;
          }
        }
        for (std::size_t i = 0; i < m; ++i)
        {
          // e0 = q2 - q1, e1 = q0 - q2, e2 = q1 - q0 (scaled for double
          // points), L = e.e, c = e1 x e2 (glm::cross), c2 = c.c.
          double e[3][3];
          for (int a = 0; a < 3; ++a)
          {
            e[0][a] = q[6 + a][i] - q[3 + a][i];
            e[1][a] = q[a][i] - q[6 + a][i];
            e[2][a] = q[3 + a][i] - q[a][i];
            if constexpr (kScaleEdges<P>)
            {
              e[0][a] *= scale;
              e[1][a] *= scale;
              e[2][a] *= scale;
            }
          }
          const double l0 = e[0][0] * e[0][0] + e[0][1] * e[0][1] + e[0][2] * e[0][2];
          const double l1 = e[1][0] * e[1][0] + e[1][1] * e[1][1] + e[1][2] * e[1][2];
          const double l2 = e[2][0] * e[2][0] + e[2][1] * e[2][1] + e[2][2] * e[2][2];
          const double cx = e[1][1] * e[2][2] - e[2][1] * e[1][2];
          const double cy = e[1][2] * e[2][0] - e[2][2] * e[1][0];
          const double cz = e[1][0] * e[2][1] - e[2][0] * e[1][1];
          area[i] = dvec3(cx, cy, cz);
          area2[i] = cx * cx + cy * cy + cz * cz;
          bound[i] = kWellShapedSine2 * l1 * l2;
          sum[i] = l0 + l1 + l2;
        }
        for (std::size_t i = 0; i < m; ++i)
        {
          bool good = kind[i] != 0;
          if (kind[i] == 1 && area2[i] > bound[i])
          {
            good = std::isfinite(sum[i]);
          }
          else if (kind[i] != 0)
          {
            const std::size_t f = first + i;
            const std::int64_t* ids = conn + off[f];
            if (kind[i] == 1)
            {
              Triangle tri;
              good = MakeTriangle<kScaleEdges<P>>(dvec3(points[static_cast<std::size_t>(ids[0])]),
                dvec3(points[static_cast<std::size_t>(ids[1])]),
                dvec3(points[static_cast<std::size_t>(ids[2])]),
                scale,
                tri);
              area[i] = tri.c;
              area2[i] = tri.c2;
            }
            else
            {
              good = MakePolygon(points, ids, off[f + 1] - off[f], scale, area[i], area2[i]);
            }
          }
          ok[i] = good ? 1 : 0;
          area2[i] = good ? area2[i] : 1.0;
        }
        for (std::size_t i = 0; i < m; ++i)
        {
          inverse[i] = 1.0 / std::sqrt(area2[i]);
        }
        for (std::size_t i = 0; i < m; ++i)
        {
          const std::size_t f = first + i;
          dvec3 normal(0.0);
          if (ok[i])
          {
            // UnitFromSquared, its square root and division made above.
            const double c2 = area2[i];
            normal =
              c2 > 1e-280 && c2 < 1e280 ? area[i] * inverse[i] : SafeNormalize(area[i]).normal;
          }
          faceNormals[f] = Vec3<N>(normal);
          count += ok[i] ? 0 : 1;
          if (valid)
          {
            valid[f] = ok[i];
          }
        }
      }
      degenerate[t] = count;
    });
  for (std::size_t c : degenerate)
  {
    stats.degenerateFaces += c;
  }
  return stats;
}

template<typename P, typename N>
NormalsStatistics PointNormals(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  const NormalsOptions& options,
  Span<Vec3<N>> pointNormals,
  Span<std::uint8_t> pointValid)
{
  if (pointNormals.size() < points.size())
  {
    // Unusable input: no normal anywhere, every face degenerate.
    NormalsStatistics stats;
    stats.degenerateFaces = cells.Size();
    const std::size_t m = std::min(points.size(), pointNormals.size());
    std::fill(pointNormals.begin(), pointNormals.begin() + m, Vec3<N>(N(0)));
    if (pointValid.size() >= m)
    {
      std::fill(pointValid.begin(), pointValid.begin() + m, std::uint8_t(0));
    }
    stats.pointsWithoutNormal = points.size();
    return stats;
  }
  if (options.doubleAccumulation)
  {
    return PointNormalsDispatch<P, N, double>(points, cells, options, pointNormals, pointValid);
  }
  return PointNormalsDispatch<P, N, float>(points, cells, options, pointNormals, pointValid);
}

#define LI_INSTANTIATE_NORMALS(P, N)                                                               \
  template NormalsStatistics FaceNormals<P, N>(                                                    \
    Span<const Vec3<P>>, const PolygonCells&, Span<Vec3<N>>, unsigned, Span<std::uint8_t>);        \
  template NormalsStatistics PointNormals<P, N>(Span<const Vec3<P>>,                               \
    const PolygonCells&,                                                                           \
    const NormalsOptions&,                                                                         \
    Span<Vec3<N>>,                                                                                 \
    Span<std::uint8_t>);
LI_INSTANTIATE_NORMALS(float, float)
LI_INSTANTIATE_NORMALS(float, double)
LI_INSTANTIATE_NORMALS(double, float)
LI_INSTANTIATE_NORMALS(double, double)
#undef LI_INSTANTIATE_NORMALS

} // namespace li
