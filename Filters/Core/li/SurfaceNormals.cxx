// SPDX-License-Identifier: BSD-3-Clause
#include "li/SurfaceNormals.h"

#include "li/PlaneNormal.h"
#include "li/Vector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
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
 * thread whose range holds the point's first face (found with one bitmap of
 * used points per thread). Thread t walks the faces from the start of its own
 * range to the end of the mesh and adds the corners of the points it owns; all
 * faces of such a point lie in that stretch. Faces with corners of several
 * owners (a thin seam when the face order is spatially coherent, as in
 * scanned, subdivided or lat-long meshes) are evaluated once per owner, every
 * other face once. Degenerate faces are counted by the thread whose range
 * holds them. Single-threaded runs skip the ownership passes entirely.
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
#else
#define LI_FORCE_INLINE inline
#endif

/// Squared sine below which a face counts as collinear (as li::PlaneNormal).
constexpr double kCollinearSine2 = kCollinearSine * kCollinearSine;

unsigned ResolveThreads(unsigned requested, std::size_t work)
{
  if (requested != 0)
  {
    return requested; // as asked, even for tiny inputs (ranges may be empty)
  }
  // Automatic: the hardware's threads, but tiny inputs are not worth a
  // thread (only speed depends on this, never the result).
  const unsigned n = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t useful = std::max<std::size_t>(1, work / 4096);
  return static_cast<unsigned>(std::min<std::size_t>(n, useful));
}

/// Runs body(t) for t in [0, n): t = 0 on the calling thread.
template<typename Body>
void RunThreads(unsigned n, const Body& body)
{
  if (n <= 1)
  {
    body(0u);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (unsigned t = 1; t < n; ++t)
  {
    pool.emplace_back([&body, t]() { body(t); });
  }
  body(0u);
  for (std::thread& thread : pool)
  {
    thread.join();
  }
}

/// [begin, end) of part t of n equal parts of [0, size).
inline std::size_t PartBegin(std::size_t size, unsigned t, unsigned n)
{
  return static_cast<std::size_t>((static_cast<unsigned long long>(size) * t) / n);
}

/// The power of two 2^-k the edges are multiplied by: 1 / (a characteristic
/// edge length), from the finite bounding box and the number of points.
template<typename P>
double EdgeScale(Span<const Vec3<P>> points, unsigned nThreads)
{
  std::vector<dvec3> lo(nThreads, dvec3(std::numeric_limits<double>::infinity()));
  std::vector<dvec3> hi(nThreads, dvec3(-std::numeric_limits<double>::infinity()));
  RunThreads(nThreads,
    [&](unsigned t)
    {
      const std::size_t b = PartBegin(points.size(), t, nThreads);
      const std::size_t e = PartBegin(points.size(), t + 1, nThreads);
      dvec3 l = lo[t];
      dvec3 h = hi[t];
      for (std::size_t i = b; i < e; ++i)
      {
        const dvec3 p(points[i]);
        if (IsFinite(p))
        {
          l = glm::min(l, p);
          h = glm::max(h, p);
        }
      }
      lo[t] = l;
      hi[t] = h;
    });
  dvec3 l = lo[0];
  dvec3 h = hi[0];
  for (unsigned t = 1; t < nThreads; ++t)
  {
    l = glm::min(l, lo[t]);
    h = glm::max(h, hi[t]);
  }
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
  const double edge =
    size / std::sqrt(static_cast<double>(std::max<std::size_t>(points.size(), 1)));
  int exponent = 0;
  std::frexp(edge, &exponent);
  return std::ldexp(1.0, -exponent);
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

/// Owner of points used by no topologically valid face.
constexpr std::uint8_t kNoOwner = 255;
/// Most threads of the parallel path (owners are bytes).
constexpr unsigned kMaxThreads = 254;

/**
 * Adds the weighted corner normals of faces [begin, number of faces) to
 * acc[v] for the points v with owner[v] == self (every point when All), in
 * increasing face order, and counts the degenerate faces among [begin, ownEnd),
 * the thread's own faces (so each face is counted by exactly one thread).
 * Faces after ownEnd are evaluated only when they have an owned corner.
 */
template<typename P, typename A, NormalWeighting W, bool All>
std::size_t AccumulateFaces(Span<const Vec3<P>> points,
  const PolygonCells& cells,
  double scale,
  std::size_t begin,
  std::size_t ownEnd,
  const std::uint8_t* owner,
  std::uint8_t self,
  Vec3<A>* acc)
{
  // Weights of unscaled float edges, brought to the scaled units.
  const double weightScale = kScaleEdges<P> ? 1.0
    : W == NormalWeighting::Area            ? scale * scale
    : W == NormalWeighting::Max             ? 1.0 / (scale * scale)
                                            : 1.0;
  const std::uint64_t nPoints = points.size();
  const std::size_t nFaces = cells.Size();
  const std::int64_t* off = cells.offsets.data();
  const std::int64_t* conn = cells.connectivity.data();
  const std::uint64_t connSize = cells.connectivity.size();
  const Vec3<P>* pts = points.data();
  std::size_t degenerate = 0;
  const auto owned = [owner, self](std::int64_t id)
  {
    if constexpr (All)
    {
      (void)owner, (void)self, (void)id;
      return true;
    }
    else
    {
      return owner[id] == self;
    }
  };
  const auto add = [acc](std::int64_t id, const dvec3& w)
  {
    Vec3<A>& a = acc[id];
    a += Vec3<A>(w);
  };
  for (std::size_t f = begin; f < nFaces; ++f)
  {
    const bool own = All || f < ownEnd;
    const std::int64_t n = FaceSize(off, f, connSize);
    const std::int64_t* ids = conn + off[f];
    if (n == 3)
    {
      const std::int64_t i0 = ids[0];
      const std::int64_t i1 = ids[1];
      const std::int64_t i2 = ids[2];
      if (static_cast<std::uint64_t>(i0) >= nPoints || static_cast<std::uint64_t>(i1) >= nPoints ||
        static_cast<std::uint64_t>(i2) >= nPoints)
      {
        degenerate += own ? 1 : 0;
        continue;
      }
      const bool o0 = owned(i0);
      const bool o1 = owned(i1);
      const bool o2 = owned(i2);
      const bool any = o0 || o1 || o2;
      if (!any && !own)
      {
        continue;
      }
      Triangle t;
      if (!MakeTriangle<kScaleEdges<P>>(dvec3(pts[i0]), dvec3(pts[i1]), dvec3(pts[i2]), scale, t))
      {
        degenerate += own ? 1 : 0;
        continue;
      }
      if (!any)
      {
        continue;
      }
      dvec3 w[3];
      TriangleCorners<W>(t, weightScale, w);
      if (o0)
      {
        add(i0, w[0]);
      }
      if (o1)
      {
        add(i1, w[1]);
      }
      if (o2)
      {
        add(i2, w[2]);
      }
      continue;
    }
    if (n < 3 || !IdsInRange(ids, n, nPoints))
    {
      degenerate += own ? 1 : 0;
      continue;
    }
    bool any = false;
    for (std::int64_t i = 0; i < n && !any; ++i)
    {
      any = owned(ids[i]);
    }
    if (!any && !own)
    {
      continue;
    }
    dvec3 c;
    double c2 = 0.0;
    if (!MakePolygon(points, ids, n, scale, c, c2))
    {
      degenerate += own ? 1 : 0;
      continue;
    }
    if (!any)
    {
      continue;
    }
    const dvec3 unit = UnitFromSquared(c, c2);
    for (std::int64_t i = 0; i < n; ++i)
    {
      if (!owned(ids[i]))
      {
        continue;
      }
      const dvec3 q(pts[ids[i]]);
      const dvec3 qPrev(pts[ids[i == 0 ? n - 1 : i - 1]]);
      const dvec3 qNext(pts[ids[i + 1 == n ? 0 : i + 1]]);
      add(ids[i], PolygonCorner<W>(qPrev, q, qNext, scale, c, unit));
    }
  }
  return degenerate;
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
  const unsigned nThreads =
    std::min(kMaxThreads, ResolveThreads(requestedThreads, std::max(nPoints, nFaces)));
  const double scale = EdgeScale(points, nThreads);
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
  if (nThreads == 1)
  {
    std::fill(acc, acc + nPoints, Vec3<A>(A(0)));
    stats.degenerateFaces =
      AccumulateFaces<P, A, W, true>(points, cells, scale, 0, nFaces, nullptr, 0, acc);
    stats.pointsWithoutNormal =
      NormalizeRange<A, N>(acc, 0, static_cast<std::int64_t>(nPoints), pointNormals.data(), valid);
    return stats;
  }

  // 1. Which thread's faces use each point: one bitmap per thread.
  const std::size_t words = (nPoints + 63) / 64;
  std::vector<std::uint64_t>& used = ws.usedBits;
  used.assign(static_cast<std::size_t>(nThreads) * words, 0);
  const std::int64_t* off = cells.offsets.data();
  const std::int64_t* conn = cells.connectivity.data();
  const std::uint64_t connSize = cells.connectivity.size();
  RunThreads(nThreads,
    [&](unsigned t)
    {
      std::uint64_t* bits = used.data() + static_cast<std::size_t>(t) * words;
      for (std::size_t f = PartBegin(nFaces, t, nThreads); f < PartBegin(nFaces, t + 1, nThreads);
           ++f)
      {
        const std::int64_t n = FaceSize(off, f, connSize);
        const std::int64_t* ids = conn + off[f];
        if (n < 3 || !IdsInRange(ids, n, nPoints))
        {
          continue;
        }
        for (std::int64_t i = 0; i < n; ++i)
        {
          const std::uint64_t id = static_cast<std::uint64_t>(ids[i]);
          bits[id >> 6] |= std::uint64_t(1) << (id & 63);
        }
      }
    });
  // 2. A point's owner is the thread holding its first face; zero the sums.
  std::vector<std::uint8_t>& owner = ws.owners;
  if (owner.size() < nPoints)
  {
    owner.resize(nPoints);
  }
  RunThreads(nThreads,
    [&](unsigned t)
    {
      const std::size_t lo = PartBegin(nPoints, t, nThreads);
      const std::size_t hi = PartBegin(nPoints, t + 1, nThreads);
      for (std::size_t v = lo; v < hi; ++v)
      {
        std::uint8_t o = kNoOwner;
        for (unsigned k = 0; k < nThreads; ++k)
        {
          if ((used[k * words + (v >> 6)] >> (v & 63)) & 1u)
          {
            o = static_cast<std::uint8_t>(k);
            break;
          }
        }
        owner[v] = o;
      }
      std::fill(acc + lo, acc + hi, Vec3<A>(A(0)));
    });
  // 3. Each thread adds the corners it owns, from its first face to the last.
  std::vector<std::size_t> degenerate(nThreads, 0);
  RunThreads(nThreads,
    [&](unsigned t)
    {
      degenerate[t] = AccumulateFaces<P, A, W, false>(points,
        cells,
        scale,
        PartBegin(nFaces, t, nThreads),
        PartBegin(nFaces, t + 1, nThreads),
        owner.data(),
        static_cast<std::uint8_t>(t),
        acc);
    });
  // 4. Normalize (any partition: each point is independent).
  std::vector<std::size_t> missing(nThreads, 0);
  RunThreads(nThreads,
    [&](unsigned t)
    {
      const std::int64_t lo = static_cast<std::int64_t>(PartBegin(nPoints, t, nThreads));
      const std::int64_t hi = static_cast<std::int64_t>(PartBegin(nPoints, t + 1, nThreads));
      missing[t] = NormalizeRange<A, N>(acc + lo, lo, hi, pointNormals.data(), valid);
    });
  for (unsigned t = 0; t < nThreads; ++t)
  {
    stats.degenerateFaces += degenerate[t];
    stats.pointsWithoutNormal += missing[t];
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
  const double scale = EdgeScale(points, nThreads);
  const std::uint64_t nPoints = points.size();
  std::uint8_t* valid = faceValid.size() == nFaces ? faceValid.data() : nullptr;
  std::vector<std::size_t> degenerate(nThreads, 0);
  const std::int64_t* off = cells.offsets.data();
  const std::int64_t* conn = cells.connectivity.data();
  const std::uint64_t connSize = cells.connectivity.size();
  RunThreads(nThreads,
    [&](unsigned t)
    {
      std::size_t count = 0;
      for (std::size_t f = PartBegin(nFaces, t, nThreads); f < PartBegin(nFaces, t + 1, nThreads);
           ++f)
      {
        const std::int64_t n = FaceSize(off, f, connSize);
        const std::int64_t* ids = conn + off[f];
        bool ok = n >= 3 && IdsInRange(ids, n, nPoints);
        dvec3 normal(0.0);
        if (ok && n == 3)
        {
          Triangle tri;
          ok = MakeTriangle<kScaleEdges<P>>(dvec3(points[static_cast<std::size_t>(ids[0])]),
            dvec3(points[static_cast<std::size_t>(ids[1])]),
            dvec3(points[static_cast<std::size_t>(ids[2])]),
            scale,
            tri);
          if (ok)
          {
            normal = UnitFromSquared(tri.c, tri.c2);
          }
        }
        else if (ok)
        {
          dvec3 c;
          double c2 = 0.0;
          ok = MakePolygon(points, ids, n, scale, c, c2);
          if (ok)
          {
            normal = UnitFromSquared(c, c2);
          }
        }
        faceNormals[f] = Vec3<N>(normal);
        count += ok ? 0 : 1;
        if (valid)
        {
          valid[f] = ok ? 1 : 0;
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
