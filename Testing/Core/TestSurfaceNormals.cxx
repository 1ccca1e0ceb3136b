// SPDX-License-Identifier: BSD-3-Clause
// Face and point normals: accuracy against analytic normals on sphere meshes,
// a stress corpus of degenerate input, determinism across thread counts, and
// exact statistics; the whole pipeline (li/SurfaceNormals.h) against the
// reference topology, and a kept topology against a fresh one.
#include "li/PointNormals.h"

#include "CoreMeshes.h"
#include "Reference/ReferenceTopology.h"
#include "li/SurfaceNormals.h"

#include "li/Vector.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace
{
using glm::dvec3;
using glm::vec3;
using li::NormalWeighting;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NormalWeighting kWeightings[] = { NormalWeighting::Uniform,
  NormalWeighting::Area,
  NormalWeighting::Angle,
  NormalWeighting::Max };

// ---------------------------------------------------------------------------
// Meshes (VTK-free): Testing/Core/CoreMeshes.h.
using li::testing::BulgedCube;
using li::testing::Mesh;
using li::testing::UVSphere;

/// Icosphere of radius r about c: 20 * 4^level triangles, each edge midpoint
/// made once (no duplicated points), outward orientation.
Mesh Icosphere(int level, double r = 1.0, const dvec3& c = dvec3(0.0))
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<dvec3> p = { { -1, t, 0 },
    { 1, t, 0 },
    { -1, -t, 0 },
    { 1, -t, 0 },
    { 0, -1, t },
    { 0, 1, t },
    { 0, -1, -t },
    { 0, 1, -t },
    { t, 0, -1 },
    { t, 0, 1 },
    { -t, 0, -1 },
    { -t, 0, 1 } };
  for (dvec3& q : p)
  {
    q = glm::normalize(q);
  }
  std::vector<std::int64_t> tri = { 0,
    11,
    5,
    0,
    5,
    1,
    0,
    1,
    7,
    0,
    7,
    10,
    0,
    10,
    11,
    1,
    5,
    9,
    5,
    11,
    4,
    11,
    10,
    2,
    10,
    7,
    6,
    7,
    1,
    8,
    3,
    9,
    4,
    3,
    4,
    2,
    3,
    2,
    6,
    3,
    6,
    8,
    3,
    8,
    9,
    4,
    9,
    5,
    2,
    4,
    11,
    6,
    2,
    10,
    8,
    6,
    7,
    9,
    8,
    1 };
  for (int l = 0; l < level; ++l)
  {
    std::unordered_map<std::uint64_t, std::int64_t> mid;
    const auto midpoint = [&](std::int64_t a, std::int64_t b)
    {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
        static_cast<std::uint64_t>(std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      p.push_back(glm::normalize(p[a] + p[b]));
      const std::int64_t id = static_cast<std::int64_t>(p.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::int64_t> next;
    next.reserve(tri.size() * 4);
    for (std::size_t f = 0; f < tri.size(); f += 3)
    {
      const std::int64_t a = tri[f], b = tri[f + 1], cc = tri[f + 2];
      const std::int64_t ab = midpoint(a, b), bc = midpoint(b, cc), ca = midpoint(cc, a);
      next.insert(next.end(), { a, ab, ca, b, bc, ab, cc, ca, bc, ab, bc, ca });
    }
    tri.swap(next);
  }
  Mesh m;
  for (const dvec3& q : p)
  {
    m.points.push_back(c + r * q);
  }
  m.connectivity = tri;
  m.offsets.resize(tri.size() / 3 + 1);
  for (std::size_t i = 0; i < m.offsets.size(); ++i)
  {
    m.offsets[i] = static_cast<std::int64_t>(3 * i);
  }
  return m;
}

/// Moves every point tangentially by a random vector of length up to
/// fraction * (mean edge length), then back onto the sphere (fixed seed).
void Jitter(Mesh& m, double fraction, unsigned seed, double r = 1.0, const dvec3& c = dvec3(0.0))
{
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t f = 0; f < m.Cells(); ++f)
  {
    for (std::int64_t k = m.offsets[f]; k < m.offsets[f + 1]; ++k)
    {
      const std::int64_t next = k + 1 < m.offsets[f + 1] ? k + 1 : m.offsets[f];
      sum += glm::length(m.points[m.connectivity[k]] - m.points[m.connectivity[next]]);
      ++count;
    }
  }
  const double step = fraction * sum / static_cast<double>(count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (dvec3& p : m.points)
  {
    const dvec3 n = glm::normalize(p - c);
    dvec3 d;
    do
    {
      d = dvec3(u(rng), u(rng), u(rng));
      d -= glm::dot(d, n) * n;
    } while (glm::length(d) > 1.0 || glm::length(d) < 1e-3);
    p = c + r * glm::normalize(p - c + step * d);
  }
}

/// A planar grid of nx x ny quads split into triangles, in the plane through
/// origin spanned by u, v (right-handed: normal u x v), edge length h.
Mesh PlanarGrid(int nx, int ny, const dvec3& origin, const dvec3& u, const dvec3& v, double h)
{
  Mesh m;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      m.AddPoint(origin + h * (double(i) * u + double(j) * v));
    }
  }
  const auto id = [nx](int i, int j) -> std::int64_t { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      m.AddCell({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.AddCell({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

/// An orthonormal frame tilted away from the axes (fixed angles), so no
/// coordinate is trivially zero.
struct Frame
{
  dvec3 u, v, n;
};
Frame TiltedFrame()
{
  const glm::dmat4 r = glm::rotate(
    glm::rotate(glm::dmat4(1.0), 0.7, dvec3(1, 2, 3)), 0.3, glm::normalize(dvec3(-2, 1, 0.5)));
  Frame f;
  f.u = glm::normalize(dvec3(r * glm::dvec4(1, 0, 0, 0)));
  f.v = glm::normalize(dvec3(r * glm::dvec4(0, 1, 0, 0)));
  f.n = glm::normalize(glm::cross(f.u, f.v));
  return f;
}

// ---------------------------------------------------------------------------
// Running the kernels.
template<typename N>
struct Result
{
  std::vector<li::Vec3<N>> normals;
  std::vector<std::uint8_t> valid;
  li::NormalsStatistics stats;
};

template<typename P>
std::vector<li::Vec3<P>> PointsAs(const Mesh& m)
{
  return std::vector<li::Vec3<P>>(m.points.begin(), m.points.end());
}

template<typename P, typename N = double>
Result<N> RunPoints(const std::vector<li::Vec3<P>>& points,
  const Mesh& m,
  NormalWeighting w,
  bool doubleAccumulation = true,
  unsigned threads = 1)
{
  Result<N> r;
  r.normals.assign(points.size(), li::Vec3<N>(N(7))); // garbage the kernel must overwrite
  r.valid.assign(points.size(), 7);
  li::NormalsOptions options;
  options.weighting = w;
  options.doubleAccumulation = doubleAccumulation;
  options.threads = threads;
  r.stats = li::PointNormals<P, N>(
    { points.data(), points.size() }, m.Cells2(), options, r.normals, r.valid);
  return r;
}

template<typename P, typename N = double>
Result<N> RunPoints(const Mesh& m,
  NormalWeighting w,
  bool doubleAccumulation = true,
  unsigned threads = 1)
{
  return RunPoints<P, N>(PointsAs<P>(m), m, w, doubleAccumulation, threads);
}

template<typename P, typename N = double>
Result<N> RunFaces(const std::vector<li::Vec3<P>>& points, const Mesh& m, unsigned threads = 1)
{
  Result<N> r;
  r.normals.assign(m.Cells(), li::Vec3<N>(N(7)));
  r.valid.assign(m.Cells(), 7);
  r.stats = li::FaceNormals<P, N>(
    { points.data(), points.size() }, m.Cells2(), r.normals, threads, r.valid);
  return r;
}

/// Angle between two vectors in radians, accurate for tiny angles.
double AngleBetween(const dvec3& a, const dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

template<typename T>
bool AllFinite(const std::vector<li::Vec3<T>>& v)
{
  return std::all_of(v.begin(), v.end(), [](const li::Vec3<T>& x) { return li::IsFinite(x); });
}

struct ErrorStats
{
  double meanDeg = 0;
  double maxDeg = 0;
  std::size_t worst = 0;
};

/// Angular error of every point normal against (p - c)/|p - c|.
template<typename N>
ErrorStats SphereError(const Mesh& m, const std::vector<li::Vec3<N>>& normals, const dvec3& c)
{
  ErrorStats e;
  for (std::size_t i = 0; i < m.points.size(); ++i)
  {
    const double a = AngleBetween(dvec3(normals[i]), m.points[i] - c) * kDeg;
    e.meanDeg += a;
    if (!(a <= e.maxDeg)) // NaN counts as worst
    {
      e.maxDeg = std::isnan(a) ? kInf : a;
      e.worst = i;
    }
  }
  e.meanDeg /= static_cast<double>(std::max<std::size_t>(1, m.points.size()));
  return e;
}

std::string Describe(NormalWeighting w, bool doubleAccumulation, unsigned threads)
{
  std::ostringstream s;
  s << li::ToString(w) << " weighting, " << (doubleAccumulation ? "double" : "float")
    << " accumulation, " << threads << " thread(s)";
  return s.str();
}

template<typename T>
std::string Str(const li::Vec3<T>& v)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

/// Every normal finite, unit or zero, flagged consistently with the flags.
template<typename N>
::testing::AssertionResult WellFormed(const Result<N>& r)
{
  std::size_t zeros = 0;
  for (std::size_t i = 0; i < r.normals.size(); ++i)
  {
    const li::Vec3<N>& n = r.normals[i];
    if (!li::IsFinite(n))
    {
      return ::testing::AssertionFailure() << "normal " << i << " is not finite: " << Str(n);
    }
    const double len = glm::length(dvec3(n));
    const bool zero = n == li::Vec3<N>(N(0));
    const double tol = std::is_same<N, float>::value ? 1e-6 : 1e-14;
    if (!zero && std::abs(len - 1.0) > tol)
    {
      return ::testing::AssertionFailure() << "normal " << i << " has length " << len;
    }
    if ((r.valid[i] == 1) == zero || r.valid[i] > 1)
    {
      return ::testing::AssertionFailure()
        << "point " << i << ": flag " << int(r.valid[i]) << " but normal " << Str(n);
    }
    zeros += zero ? 1 : 0;
  }
  if (zeros != r.stats.pointsWithoutNormal)
  {
    return ::testing::AssertionFailure()
      << zeros << " zero normals but pointsWithoutNormal = " << r.stats.pointsWithoutNormal;
  }
  return ::testing::AssertionSuccess();
}

/// Points in `healthy` have a normal within tol radians of `truth`.
template<typename N>
::testing::AssertionResult NormalsNear(const Result<N>& r,
  const std::vector<std::int64_t>& healthy,
  const dvec3& truth,
  double tol)
{
  for (std::int64_t i : healthy)
  {
    const double a = AngleBetween(dvec3(r.normals[static_cast<std::size_t>(i)]), truth);
    if (!(a <= tol) || r.valid[static_cast<std::size_t>(i)] != 1)
    {
      return ::testing::AssertionFailure()
        << "point " << i << ": normal " << Str(r.normals[static_cast<std::size_t>(i)]) << " is "
        << a << " rad from " << Str(truth) << " (tolerance " << tol << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<std::int64_t> Range(std::int64_t n)
{
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i)
  {
    ids[static_cast<std::size_t>(i)] = i;
  }
  return ids;
}

/// Runs `check(result, label)` for every weighting, float and double points,
/// float and double accumulation, and 1 and 2 threads.
template<typename Check>
void ForAllConfigurations(const Mesh& m, const Check& check)
{
  for (NormalWeighting w : kWeightings)
  {
    for (bool dacc : { true, false })
    {
      for (unsigned threads : { 1u, 2u })
      {
        const std::string label = Describe(w, dacc, threads);
        {
          SCOPED_TRACE(label + ", double points");
          check(RunPoints<double>(m, w, dacc, threads), label + ", double points");
        }
        {
          SCOPED_TRACE(label + ", float points");
          check(RunPoints<float>(m, w, dacc, threads), label + ", float points");
        }
      }
    }
  }
}
} // namespace

// ===========================================================================
// Accuracy against the analytic normal of the sphere.

TEST(SurfaceNormalsAccuracy, MaxIsExactOnIcospheresOfEverySize)
{
  const dvec3 c(0.25, -1.5, 3.0);
  for (int level = 1; level <= 8; ++level)
  {
    const Mesh m = Icosphere(level, 2.0, c);
    for (bool dacc : { true, false })
    {
      const Result<double> r = RunPoints<double>(m, NormalWeighting::Max, dacc);
      const ErrorStats e = SphereError(m, r.normals, c);
      SCOPED_TRACE(::testing::Message()
        << "icosphere level " << level << " (" << m.Cells() << " triangles), "
        << Describe(NormalWeighting::Max, dacc, 1) << ": mean " << e.meanDeg << " deg, max "
        << e.maxDeg << " deg at point " << e.worst);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 0u);
      EXPECT_LE(e.maxDeg, 1e-3);
      // Max's weights are exact for vertices on a sphere: with double
      // accumulation only rounding remains.
      if (dacc)
      {
        EXPECT_LE(e.maxDeg, 1e-9);
      }
    }
  }
}

TEST(SurfaceNormalsAccuracy, MaxOnUVSpheres)
{
  const dvec3 c(-3.0, 0.5, 1.0);
  for (int n : { 16, 64, 250, 700 })
  {
    const Mesh m = UVSphere(2 * n, n, 0.5, c);
    const Result<double> r = RunPoints<double>(m, NormalWeighting::Max);
    const ErrorStats e = SphereError(m, r.normals, c);
    SCOPED_TRACE(::testing::Message()
      << "UV sphere " << 2 * n << "x" << n << " (" << m.Cells() << " triangles): mean " << e.meanDeg
      << " deg, max " << e.maxDeg << " deg at point " << e.worst);
    EXPECT_TRUE(WellFormed(r));
    EXPECT_LE(e.maxDeg, 1e-3);
    EXPECT_LE(e.maxDeg, 1e-9);
  }
}

TEST(SurfaceNormalsAccuracy, JitteredIcospheres)
{
  for (int level = 2; level <= 7; ++level)
  {
    Mesh m = Icosphere(level);
    Jitter(m, 0.25, 1234u + static_cast<unsigned>(level));
    ErrorStats e[4];
    for (NormalWeighting w : kWeightings)
    {
      const Result<double> r = RunPoints<double>(m, w);
      EXPECT_TRUE(WellFormed(r));
      e[int(w)] = SphereError(m, r.normals, dvec3(0.0));
    }
    SCOPED_TRACE(::testing::Message()
      << "jittered icosphere level " << level << " (" << m.Cells()
      << " triangles), mean/max deg: uniform " << e[0].meanDeg << "/" << e[0].maxDeg << ", area "
      << e[1].meanDeg << "/" << e[1].maxDeg << ", angle " << e[2].meanDeg << "/" << e[2].maxDeg
      << ", max " << e[3].meanDeg << "/" << e[3].maxDeg);
    EXPECT_LE(e[3].maxDeg, 1e-3);
    EXPECT_LT(e[2].meanDeg, e[0].meanDeg);
    // Max beats every other weighting on a sphere.
    EXPECT_LT(e[3].maxDeg, std::min({ e[0].maxDeg, e[1].maxDeg, e[2].maxDeg }));
  }
}

TEST(SurfaceNormalsAccuracy, ReferenceFiguresAtOneMillionTriangles)
{
  // Level 8: 1.3M triangles. On a 1M-triangle icosphere the max errors are
  // about 0.015 (uniform), 0.014 (area), 0.0019 (angle) and 4.5e-4 degrees
  // (Max); with the vertices jittered by a quarter edge 0.077, 0.13, 0.058 and
  // 1.0e-3. All weightings converge; Max is exact.
  for (bool jitter : { false, true })
  {
    Mesh m = Icosphere(8);
    if (jitter)
    {
      Jitter(m, 0.25, 99u);
    }
    ErrorStats e[4];
    for (NormalWeighting w : kWeightings)
    {
      const Result<float> r = RunPoints<double, float>(m, w, false, 2);
      EXPECT_TRUE(WellFormed(r));
      e[int(w)] = SphereError(m, r.normals, dvec3(0.0));
    }
    std::printf("icosphere level 8%s (%zu triangles, float accumulation), mean/max deg: "
                "uniform %.3g/%.3g, area %.3g/%.3g, angle %.3g/%.3g, max %.3g/%.3g\n",
      jitter ? " jittered" : "",
      m.Cells(),
      e[0].meanDeg,
      e[0].maxDeg,
      e[1].meanDeg,
      e[1].maxDeg,
      e[2].meanDeg,
      e[2].maxDeg,
      e[3].meanDeg,
      e[3].maxDeg);
    EXPECT_LE(e[3].maxDeg, 1e-3);
    EXPECT_LT(e[2].meanDeg, e[0].meanDeg);
    // Of the order of the 1M-triangle figures above (generous factor: the
    // meshes differ in detail).
    EXPECT_LT(e[0].maxDeg, jitter ? 0.5 : 0.05);
    EXPECT_LT(e[2].maxDeg, jitter ? 0.5 : 0.05);
  }
}

TEST(SurfaceNormalsAccuracy, FloatPathAgreesWithTheDoublePath)
{
  // Triangles of float points take the float path when well-conditioned;
  // the same points in double take the double path. Both see exactly the
  // same coordinates, so their normals must agree to float rounding of the
  // weights (~1e-7 relative): 1e-6 rad, also far from the origin, where float
  // edge differences are still correctly rounded.
  Mesh m = Icosphere(6);
  Jitter(m, 0.25, 17u);
  for (const double offset : { 0.0, 1000.0 })
  {
    std::vector<vec3> pf;
    for (const dvec3& p : m.points)
    {
      pf.push_back(vec3(p + dvec3(offset, -offset, 0.5 * offset)));
    }
    std::vector<dvec3> pd(pf.begin(), pf.end()); // exact
    for (NormalWeighting w : kWeightings)
    {
      for (unsigned threads : { 1u, 3u })
      {
        const Result<double> f = RunPoints<float, double>(pf, m, w, true, threads);
        const Result<double> d = RunPoints<double, double>(pd, m, w, true, threads);
        ASSERT_TRUE(WellFormed(f));
        double worst = 0.0;
        for (std::size_t i = 0; i < pf.size(); ++i)
        {
          worst = std::max(worst, AngleBetween(f.normals[i], d.normals[i]));
        }
        EXPECT_LE(worst, 1e-6) << Describe(w, true, threads) << ", offset " << offset;
        EXPECT_EQ(f.stats.degenerateFaces, d.stats.degenerateFaces);
        EXPECT_EQ(f.stats.pointsWithoutNormal, d.stats.pointsWithoutNormal);
      }
    }
  }
}

TEST(SurfaceNormalsAccuracy, FloatPointsOnASphere)
{
  // Float points are off the sphere by rounding (~6e-8): the error is that
  // rounding over the edge length, far below 1e-3 degrees at level 5.
  const Mesh m = Icosphere(5);
  for (bool dacc : { true, false })
  {
    const Result<float> r = RunPoints<float, float>(m, NormalWeighting::Max, dacc);
    ErrorStats e;
    for (std::size_t i = 0; i < m.points.size(); ++i)
    {
      const double a = AngleBetween(dvec3(r.normals[i]), dvec3(vec3(m.points[i]))) * kDeg;
      e.maxDeg = std::max(e.maxDeg, a);
    }
    EXPECT_TRUE(WellFormed(r));
    EXPECT_LE(e.maxDeg, 1e-3) << Describe(NormalWeighting::Max, dacc, 1);
  }
}

// ===========================================================================
// Face normals.

TEST(SurfaceNormalsFaces, OrientationPolygonsAndDegenerates)
{
  const Frame f = TiltedFrame();
  Mesh m;
  const dvec3 o(1, 2, 3);
  const std::int64_t a = m.AddPoint(o);
  const std::int64_t b = m.AddPoint(o + f.u);
  const std::int64_t c = m.AddPoint(o + f.v);
  const std::int64_t d = m.AddPoint(o + f.u + f.v);
  const std::int64_t e = m.AddPoint(o + 2.0 * f.u); // collinear with a, b
  m.AddCell({ a, b, c });                           // 0: +n
  m.AddCell({ a, c, b });                           // 1: -n
  m.AddCell({ a, b, d, c });                        // 2: planar quad, +n
  m.AddCell({ a, b, e });                           // 3: collinear
  m.AddCell({ a, a, b });                           // 4: repeated id
  m.AddCell({ a, b });                              // 5: two points
  m.AddCell({ a, b, 99 });                          // 6: id out of range
  m.AddCell({ a, b, -1, c });                       // 7: negative id
  m.AddCell({ a, b, e, d, c });                     // 8: pentagon with a straight corner, +n
  for (unsigned threads : { 1u, 2u })
  {
    const Result<double> r = RunFaces(m.points, m, threads);
    EXPECT_EQ(r.stats.degenerateFaces, 5u);
    const std::vector<std::uint8_t> expected = { 1, 1, 1, 0, 0, 0, 0, 0, 1 };
    EXPECT_EQ(r.valid, expected);
    EXPECT_LE(AngleBetween(r.normals[0], f.n), 1e-15) << Str(r.normals[0]);
    EXPECT_LE(AngleBetween(r.normals[1], -f.n), 1e-15) << Str(r.normals[1]);
    EXPECT_LE(AngleBetween(r.normals[2], f.n), 1e-15) << Str(r.normals[2]);
    EXPECT_LE(AngleBetween(r.normals[8], f.n), 1e-15) << Str(r.normals[8]);
    for (int i : { 3, 4, 5, 6, 7 })
    {
      EXPECT_EQ(r.normals[i], dvec3(0.0)) << "face " << i;
    }
  }
}

TEST(SurfaceNormalsFaces, NonPlanarQuadUsesTheAreaVector)
{
  // (0,0,0), (1,0,0), (1,1,h), (0,1,0): the area vector is (-h, -h, 2)/2.
  for (double h : { 0.0, 0.3, 2.0 })
  {
    Mesh m;
    m.AddPoint(dvec3(0, 0, 0));
    m.AddPoint(dvec3(1, 0, 0));
    m.AddPoint(dvec3(1, 1, h));
    m.AddPoint(dvec3(0, 1, 0));
    m.AddCell({ 0, 1, 2, 3 });
    const Result<double> r = RunFaces(m.points, m);
    const dvec3 truth = glm::normalize(dvec3(-h, -h, 2));
    EXPECT_LE(AngleBetween(r.normals[0], truth), 1e-15) << "h = " << h << ": " << Str(r.normals[0]);
    // Every weighting gives the one face's normal at all four corners.
    for (NormalWeighting w : kWeightings)
    {
      EXPECT_TRUE(NormalsNear(RunPoints<double>(m, w), Range(4), truth, 1e-15))
        << li::ToString(w) << ", h = " << h;
    }
  }
}

TEST(SurfaceNormalsFaces, FloatPointsFarFromTheOriginKeepTheirEdges)
{
  // A float triangle of size 1 at offset 1e6: edges formed in double are exact.
  const std::vector<vec3> p = {
    vec3(1e6f, 1e6f, 1e6f), vec3(1e6f + 1, 1e6f, 1e6f), vec3(1e6f, 1e6f + 1, 1e6f)
  };
  Mesh m;
  m.AddCell({ 0, 1, 2 });
  const Result<float> r = RunFaces<float, float>(p, m);
  EXPECT_EQ(r.normals[0], vec3(0, 0, 1));
}

// ===========================================================================
// Stress corpus: no NaN/Inf anywhere, healthy points within 1e-6 rad.

TEST(SurfaceNormalsStress, ZeroAreaFaces)
{
  const Frame f = TiltedFrame();
  Mesh m = PlanarGrid(4, 4, dvec3(-1, 0.5, 2), f.u, f.v, 0.25);
  const std::int64_t n = static_cast<std::int64_t>(m.points.size());
  const std::int64_t copy = m.AddPoint(m.points[6]); // coincident with point 6
  // Points on a line, exactly collinear in float too (dyadic coordinates):
  // points rounded to float off a line would make a genuine sliver.
  std::int64_t line[4];
  for (int k = 0; k < 4; ++k)
  {
    line[k] = m.AddPoint(dvec3(0.5, 0.25, -0.125) + double(k) * dvec3(0.25, 0.5, 0.75));
  }
  m.AddCell({ 6, 6, 7 });                            // repeated id
  m.AddCell({ 6, copy, 7 });                         // coincident points
  m.AddCell({ line[0], line[1], line[2] });          // collinear
  m.AddCell({ line[0], line[2], line[1], line[3] }); // collinear quad
  m.AddCell({ 12, 12, 12, 12 });                     // one point four times
  m.AddCell({ 12, 13, line[3] });                    // healthy, so line[3] has a normal
  ForAllConfigurations(m,
    [&](const auto& r, const std::string&)
    {
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 5u);
      EXPECT_EQ(r.stats.pointsWithoutNormal, 4u); // the copy, line[0..2]
      EXPECT_EQ(r.valid[static_cast<std::size_t>(copy)], 0);
      EXPECT_EQ(r.valid[static_cast<std::size_t>(line[3])], 1);
      std::vector<std::int64_t> healthy = Range(n);
      healthy.erase(
        std::remove_if(
          healthy.begin(), healthy.end(), [](std::int64_t i) { return i == 12 || i == 13; }),
        healthy.end());
      EXPECT_TRUE(NormalsNear(r, healthy, f.n, 1e-6));
    });
}

TEST(SurfaceNormalsStress, HugeAndTinyTriangles)
{
  const Frame f = TiltedFrame();
  for (double size : { 1e20, 1e-20, 1e30, 1e-30 })
  {
    SCOPED_TRACE(::testing::Message() << "size " << size);
    const Mesh m = PlanarGrid(3, 3, dvec3(0.25, -0.5, 0.125) * size, f.u, f.v, size);
    ForAllConfigurations(m,
      [&](const auto& r, const std::string&)
      {
        EXPECT_TRUE(WellFormed(r));
        EXPECT_EQ(r.stats.degenerateFaces, 0u);
        EXPECT_TRUE(NormalsNear(r, Range(static_cast<std::int64_t>(m.points.size())), f.n, 1e-6));
      });
    // The same on a sphere: Max stays exact at any scale.
    const Mesh s = Icosphere(3, size);
    for (bool dacc : { true, false })
    {
      const Result<double> r = RunPoints<double>(s, NormalWeighting::Max, dacc);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_LE(SphereError(s, r.normals, dvec3(0.0)).maxDeg, 1e-3) << (dacc ? "double" : "float");
    }
  }
  // Double points far beyond float's range.
  for (double size : { 1e200, 1e-200 })
  {
    const Mesh m = PlanarGrid(3, 3, dvec3(0.0), f.u, f.v, size);
    for (NormalWeighting w : kWeightings)
    {
      for (bool dacc : { true, false })
      {
        const Result<double> r = RunPoints<double>(m, w, dacc);
        EXPECT_TRUE(WellFormed(r));
        EXPECT_TRUE(NormalsNear(r, Range(static_cast<std::int64_t>(m.points.size())), f.n, 1e-6))
          << "size " << size << ", " << Describe(w, dacc, 1);
      }
    }
  }
}

TEST(SurfaceNormalsStress, SmallTriangleFarFromTheOrigin)
{
  // A 1e-4 triangle at offset 1e4 (double points): 1e-8 of relative precision.
  const Frame f = TiltedFrame();
  Mesh m;
  const dvec3 o(1e4, -1e4, 1e4);
  m.AddPoint(o);
  m.AddPoint(o + 1e-4 * f.u);
  m.AddPoint(o + 1e-4 * (0.3 * f.u + f.v));
  m.AddCell({ 0, 1, 2 });
  for (NormalWeighting w : kWeightings)
  {
    for (bool dacc : { true, false })
    {
      const Result<double> r = RunPoints<double>(m, w, dacc);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_TRUE(NormalsNear(r, Range(3), f.n, 1e-6)) << Describe(w, dacc, 1);
    }
  }
  const Result<double> faces = RunFaces(m.points, m);
  EXPECT_LE(AngleBetween(faces.normals[0], f.n), 1e-6) << Str(faces.normals[0]);
}

TEST(SurfaceNormalsStress, RotatedSliver)
{
  // Aspect ratio 1e8 in double points, rotated off the axes: the
  // best-conditioned edge pair keeps the normal to ~1e-8 rad.
  const Frame f = TiltedFrame();
  Mesh m;
  const dvec3 o(0.3, 0.2, -0.1);
  m.AddPoint(o);
  m.AddPoint(o + f.u);
  m.AddPoint(o + 0.5 * f.u + 1e-8 * f.v);
  m.AddCell({ 0, 1, 2 });
  const Result<double> faces = RunFaces(m.points, m);
  EXPECT_LE(AngleBetween(faces.normals[0], f.n), 1e-6) << Str(faces.normals[0]);
  for (NormalWeighting w : kWeightings)
  {
    for (bool dacc : { true, false })
    {
      const Result<double> r = RunPoints<double>(m, w, dacc);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 0u);
      EXPECT_TRUE(NormalsNear(r, Range(3), f.n, 1e-6)) << Describe(w, dacc, 1);
    }
  }
}

TEST(SurfaceNormalsStress, NeedleOnANonManifoldEdge)
{
  // A needle triangle standing on an interior edge of a planar grid (the edge
  // then has three faces): its normal lies in the grid's plane. Area, angle
  // and Max weighting give it a negligible weight; uniform weighting tilts the
  // two edge points by atan(1/k) for k grid faces around them.
  const Frame f = TiltedFrame();
  Mesh m = PlanarGrid(4, 4, dvec3(0.0), f.u, f.v, 1.0);
  const std::int64_t a = 6;  // (1, 1)
  const std::int64_t b = 12; // (2, 2), so ab is a diagonal of the grid
  const dvec3 mid = 0.5 * (m.points[a] + m.points[b]);
  const std::int64_t s = m.AddPoint(mid + 1e-8 * f.n);
  m.AddCell({ a, b, s });
  std::vector<std::int64_t> healthy = Range(25);
  for (NormalWeighting w : kWeightings)
  {
    for (bool dacc : { true, false })
    {
      const Result<double> r = RunPoints<double>(m, w, dacc);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 0u);
      if (w == NormalWeighting::Uniform)
      {
        const double tilt = AngleBetween(r.normals[a], f.n) * kDeg;
        std::printf("uniform weighting: the needle tilts its base points by %.2f degrees "
                    "(atan(1/6) = %.2f)\n",
          tilt,
          std::atan(1.0 / 6.0) * kDeg);
        EXPECT_NEAR(tilt, std::atan(1.0 / 6.0) * kDeg, 1e-4);
      }
      else
      {
        EXPECT_TRUE(NormalsNear(r, healthy, f.n, 1e-6)) << Describe(w, dacc, 1);
      }
    }
  }
}

TEST(SurfaceNormalsStress, NaNAndInfCoordinatesDoNotSpread)
{
  const Frame f = TiltedFrame();
  for (double bad : { kNaN, kInf, -kInf })
  {
    SCOPED_TRACE(::testing::Message() << "bad coordinate " << bad);
    Mesh m = PlanarGrid(6, 6, dvec3(1, 1, 1), f.u, f.v, 0.5);
    // Points (2,2) and (4,4) of the 7x7 grid: six faces each, none shared,
    // and every other point keeps a valid face.
    const std::int64_t p1 = 16;
    const std::int64_t p2 = 32;
    m.points[p1].y = bad;
    m.points[p2] = dvec3(bad, bad, bad);
    std::vector<std::int64_t> healthy;
    for (std::int64_t i = 0; i < 49; ++i)
    {
      if (i != p1 && i != p2)
      {
        healthy.push_back(i);
      }
    }
    ForAllConfigurations(m,
      [&](const auto& r, const std::string&)
      {
        EXPECT_TRUE(WellFormed(r));
        EXPECT_EQ(r.stats.degenerateFaces, 12u);
        EXPECT_EQ(r.stats.pointsWithoutNormal, 2u);
        EXPECT_EQ(r.valid[p1], 0);
        EXPECT_EQ(r.valid[p2], 0);
        EXPECT_TRUE(NormalsNear(r, healthy, f.n, 1e-6));
      });
  }
}

TEST(SurfaceNormalsStress, EmptyMeshes)
{
  for (NormalWeighting w : kWeightings)
  {
    // No points, no cells (offsets empty, or the single leading 0).
    li::PolygonCells none;
    li::NormalsOptions o;
    o.weighting = w;
    li::NormalsStatistics s =
      li::PointNormals<double, double>({}, none, o, li::Span<dvec3>(), li::Span<std::uint8_t>());
    EXPECT_EQ(s.degenerateFaces, 0u);
    EXPECT_EQ(s.pointsWithoutNormal, 0u);
    Mesh empty;
    const Result<double> r = RunPoints<double>(empty, w);
    EXPECT_EQ(r.stats.degenerateFaces, 0u);
    EXPECT_EQ(r.stats.pointsWithoutNormal, 0u);
    // Points without cells: all fall back to (0, 0, 0).
    Mesh loose;
    loose.AddPoint(dvec3(1, 2, 3));
    loose.AddPoint(dvec3(4, 5, 6));
    for (unsigned threads : { 1u, 2u })
    {
      const Result<float> q = RunPoints<float, float>(loose, w, true, threads);
      EXPECT_TRUE(WellFormed(q));
      EXPECT_EQ(q.stats.pointsWithoutNormal, 2u);
      EXPECT_EQ(q.normals[0], vec3(0.0f));
      EXPECT_EQ(q.valid[1], 0);
    }
  }
  const Result<double> faces = RunFaces(std::vector<dvec3>(), Mesh());
  EXPECT_EQ(faces.stats.degenerateFaces, 0u);
}

TEST(SurfaceNormalsStress, OutOfRangeIdsAndBrokenOffsets)
{
  const Frame f = TiltedFrame();
  Mesh m = PlanarGrid(3, 3, dvec3(0.0), f.u, f.v, 1.0);
  const std::int64_t n = static_cast<std::int64_t>(m.points.size());
  m.AddCell({ 0, 1, n });             // one past the end
  m.AddCell({ 0, -1, 1 });            // negative
  m.AddCell({ 5, 6, 1000000000000 }); // far out
  m.AddCell({ 0, 1, 5, n + 3 });      // quad
  m.AddCell({ 0, 1, std::numeric_limits<std::int64_t>::min() });
  ForAllConfigurations(m,
    [&](const auto& r, const std::string&)
    {
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 5u);
      EXPECT_EQ(r.stats.pointsWithoutNormal, 0u);
      EXPECT_TRUE(NormalsNear(r, Range(n), f.n, 1e-6));
    });
  // Offsets that decrease or run past the connectivity: those faces are
  // degenerate, nothing is read out of bounds.
  Mesh broken = PlanarGrid(1, 1, dvec3(0.0), f.u, f.v, 1.0);
  broken.offsets.push_back(2);   // face 2 decreases (6 -> 2)
  broken.offsets.push_back(100); // face 3 ends beyond the connectivity
  for (NormalWeighting w : kWeightings)
  {
    for (unsigned threads : { 1u, 2u })
    {
      const Result<double> r = RunPoints<double>(broken, w, true, threads);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 2u);
      EXPECT_TRUE(NormalsNear(r, Range(4), f.n, 1e-6));
    }
  }
  const Result<double> faces = RunFaces(broken.points, broken);
  EXPECT_EQ(faces.stats.degenerateFaces, 2u);
}

TEST(SurfaceNormalsStress, PlanarPolygonsIncludingNonConvex)
{
  // An L-shaped (non-convex) hexagon and a convex pentagon in a tilted plane:
  // every corner, the reflex one too, gets the plane's normal.
  const Frame f = TiltedFrame();
  Mesh m;
  const dvec3 o(2, -1, 0.5);
  const double uv[][2] = { { 0, 0 },
    { 2, 0 },
    { 2, 1 },
    { 1, 1 },
    { 1, 2 },
    { 0, 2 }, // L
    { 3, 0 },
    { 4, 0 },
    { 4.5, 1 },
    { 3.5, 1.8 },
    { 2.8, 1 } }; // pentagon
  for (const auto& q : uv)
  {
    m.AddPoint(o + q[0] * f.u + q[1] * f.v);
  }
  m.AddCell({ 0, 1, 2, 3, 4, 5 });
  m.AddCell({ 6, 7, 8, 9, 10 });
  ForAllConfigurations(m,
    [&](const auto& r, const std::string&)
    {
      EXPECT_TRUE(WellFormed(r));
      EXPECT_TRUE(NormalsNear(r, Range(11), f.n, 1e-6));
    });
}

TEST(SurfaceNormalsStress, NonPlanarQuadsOnASphere)
{
  // Latitude-longitude quads with every other ring turned by a quarter step:
  // the quads are not planar (the points stay on the sphere); each corner
  // uses the face's area-vector normal. The result must stay close to the
  // sphere's normal and converge with resolution.
  double previous = kInf;
  for (int n : { 16, 32, 64 })
  {
    Mesh m = UVSphere(2 * n, n);
    for (int i = 2; i < n; i += 2)
    {
      for (int j = 0; j < 2 * n; ++j)
      {
        dvec3& p = m.points[static_cast<std::size_t>(1 + (i - 1) * 2 * n + j)];
        const double turn = 0.25 * 2 * kPi / (2 * n);
        p = dvec3(std::cos(turn) * p.x - std::sin(turn) * p.y,
          std::sin(turn) * p.x + std::cos(turn) * p.y,
          p.z);
      }
    }
    const std::int64_t south = static_cast<std::int64_t>(m.points.size()) - 1;
    m.offsets = { 0 };
    m.connectivity.clear();
    const auto ring = [n](int i, int j) -> std::int64_t
    { return 1 + (i - 1) * 2 * n + (j % (2 * n)); };
    for (int j = 0; j < 2 * n; ++j)
    {
      m.AddCell({ 0, ring(1, j), ring(1, j + 1) });
      m.AddCell({ south, ring(n - 1, j + 1), ring(n - 1, j) });
    }
    for (int i = 1; i + 1 < n; ++i)
    {
      for (int j = 0; j < 2 * n; ++j)
      {
        m.AddCell({ ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1) });
      }
    }
    // The quads really are not planar: the fourth point is off the plane of
    // the first three
    // by more than 1e-5 of the edge.
    const std::int64_t* q = m.connectivity.data() + 6 * 2 * n;
    const dvec3 nq =
      glm::normalize(glm::cross(m.points[q[1]] - m.points[q[0]], m.points[q[2]] - m.points[q[0]]));
    EXPECT_GT(std::abs(glm::dot(nq, m.points[q[3]] - m.points[q[0]])),
      1e-5 * glm::length(m.points[q[3]] - m.points[q[0]]));
    for (NormalWeighting w : kWeightings)
    {
      const Result<double> r = RunPoints<double>(m, w);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.pointsWithoutNormal, 0u);
      const ErrorStats e = SphereError(m, r.normals, dvec3(0.0));
      EXPECT_LT(e.maxDeg, 180.0 / n) << li::ToString(w) << " at n = " << n;
      if (w == NormalWeighting::Max)
      {
        EXPECT_LT(e.maxDeg, previous) << "n = " << n;
        previous = e.maxDeg;
      }
    }
  }
}

TEST(SurfaceNormalsStress, TriangleStrips)
{
  // A strip zig-zagging along a row of a tilted grid: every triangle keeps
  // the strip's orientation, and the normals match the same row as triangles.
  const Frame f = TiltedFrame();
  Mesh strip;
  for (int i = 0; i < 6; ++i)
  {
    strip.AddPoint(f.u * double(i) + f.v * 0.0);
    strip.AddPoint(f.u * double(i) + f.v * 1.0);
  }
  // Points alternate bottom/top: 0=(0,0), 1=(0,1), 2=(1,0), ... A strip
  // (1, 0, 3, 2, 5, 4, ...) starts counter-clockwise: (1,0,3) has normal +n.
  std::vector<std::int64_t> stripOffsets = { 0, 12, 14 };
  std::vector<std::int64_t> stripIds = { 1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 0, 1 };
  const li::PolygonCells strips{ { stripOffsets.data(), stripOffsets.size() },
    { stripIds.data(), stripIds.size() } };
  std::vector<std::int64_t> offsets;
  std::vector<std::int64_t> connectivity;
  EXPECT_EQ(li::AppendStripTriangles(strips, offsets, connectivity), 1u); // the 2-point strip
  ASSERT_EQ(offsets.size(), 11u);
  strip.offsets = offsets;
  strip.connectivity = connectivity;
  const Result<double> faces = RunFaces(strip.points, strip);
  EXPECT_EQ(faces.stats.degenerateFaces, 0u);
  for (std::size_t i = 0; i < strip.Cells(); ++i)
  {
    EXPECT_LE(AngleBetween(faces.normals[i], f.n), 1e-15) << "strip triangle " << i;
  }
  ForAllConfigurations(strip,
    [&](const auto& r, const std::string&)
    {
      EXPECT_TRUE(WellFormed(r));
      EXPECT_TRUE(NormalsNear(r, Range(12), f.n, 1e-6));
    });
  // Appending keeps what is there: polygons first, then the strip triangles.
  std::vector<std::int64_t> o2 = { 0, 3 };
  std::vector<std::int64_t> c2 = { 0, 2, 1 };
  li::AppendStripTriangles(strips, o2, c2);
  ASSERT_EQ(o2.size(), 12u);
  EXPECT_EQ(o2[1], 3);
  EXPECT_EQ((std::vector<std::int64_t>(c2.begin() + 3, c2.begin() + 9)),
    (std::vector<std::int64_t>{ 1, 0, 3, 3, 0, 2 }));
}

// ===========================================================================
// Determinism and statistics.

template<typename P>
void ExpectBitIdenticalAcrossThreads(const Mesh& m)
{
  const std::vector<li::Vec3<P>> points = PointsAs<P>(m);
  for (NormalWeighting w : kWeightings)
  {
    for (bool dacc : { true, false })
    {
      const Result<float> reference = RunPoints<P, float>(points, m, w, dacc, 1);
      ASSERT_TRUE(WellFormed(reference));
      for (unsigned threads : { 2u, 3u, 4u, 7u, 0u })
      {
        for (int run = 0; run < (threads == 2u ? 2 : 1); ++run)
        {
          const Result<float> r = RunPoints<P, float>(points, m, w, dacc, threads);
          ASSERT_EQ(r.normals.size(), reference.normals.size());
          EXPECT_EQ(std::memcmp(
                      r.normals.data(), reference.normals.data(), r.normals.size() * sizeof(vec3)),
            0)
            << Describe(w, dacc, threads) << ", run " << run;
          EXPECT_EQ(r.valid, reference.valid);
          EXPECT_EQ(r.stats.degenerateFaces, reference.stats.degenerateFaces);
          EXPECT_EQ(r.stats.pointsWithoutNormal, reference.stats.pointsWithoutNormal);
        }
      }
    }
  }
}

TEST(SurfaceNormalsDeterminism, BitIdenticalForAnyThreadCount)
{
  // A jittered icosphere of 327k triangles (its coarse points have the lowest
  // ids and touch faces everywhere, so many faces straddle thread ranges),
  // plus some defects.
  Mesh m = Icosphere(7);
  Jitter(m, 0.25, 2024u);
  m.points[1000].x = kNaN;
  m.AddCell({ 5, 5, 6 });
  m.AddCell({ 1, 2, static_cast<std::int64_t>(m.points.size()) });
  m.AddCell({ 10, 20, 30, 40 });
  {
    SCOPED_TRACE("double points");
    ExpectBitIdenticalAcrossThreads<double>(m);
  }
  {
    SCOPED_TRACE("float points");
    ExpectBitIdenticalAcrossThreads<float>(m);
  }
}

TEST(SurfaceNormalsDeterminism, FaceNormalsBitIdenticalForAnyThreadCount)
{
  Mesh m = Icosphere(6);
  Jitter(m, 0.25, 5u);
  const Result<float> reference = RunFaces<double, float>(m.points, m, 1);
  for (unsigned threads : { 2u, 3u, 7u })
  {
    const Result<float> r = RunFaces<double, float>(m.points, m, threads);
    EXPECT_EQ(
      std::memcmp(r.normals.data(), reference.normals.data(), r.normals.size() * sizeof(vec3)), 0)
      << threads << " threads";
  }
}

TEST(SurfaceNormalsDeterminism, FloatOutputIsTheRoundedDoubleResult)
{
  Mesh m = Icosphere(4);
  Jitter(m, 0.25, 11u);
  for (NormalWeighting w : kWeightings)
  {
    const Result<double> d = RunPoints<double, double>(m, w, true, 2);
    const Result<float> f = RunPoints<double, float>(m, w, true, 3);
    for (std::size_t i = 0; i < m.points.size(); ++i)
    {
      ASSERT_EQ(f.normals[i], vec3(d.normals[i])) << li::ToString(w) << ", point " << i;
    }
  }
}

TEST(SurfaceNormalsStatistics, ExactCountsOnAConstructedMesh)
{
  // A 5x5-point grid (32 triangles) plus: 3 isolated points, one point used
  // only by a degenerate face, 4 degenerate faces (repeated id, collinear,
  // out of range, 2-point cell), and a NaN point with its 6 faces.
  const Frame f = TiltedFrame();
  Mesh m = PlanarGrid(4, 4, dvec3(0.0), f.u, f.v, 1.0);
  m.AddPoint(dvec3(10, 0, 0));
  m.AddPoint(dvec3(11, 0, 0));
  m.AddPoint(dvec3(12, 0, 0)); // 25, 26, 27 collinear, isolated otherwise
  const std::int64_t lonely = m.AddPoint(dvec3(5, 5, 5)); // 28
  m.AddCell({ 25, 26, 27 });                              // collinear
  m.AddCell({ lonely, lonely, 3 });                       // repeated id
  m.AddCell({ 0, 1, 29 });                                // out of range
  m.AddCell({ 2, 3 });                                    // two points
  m.points[12].z = kNaN;                                  // centre: 6 faces
  for (NormalWeighting w : kWeightings)
  {
    for (unsigned threads : { 1u, 2u, 3u })
    {
      const Result<double> r = RunPoints<double>(m, w, true, threads);
      EXPECT_TRUE(WellFormed(r));
      EXPECT_EQ(r.stats.degenerateFaces, 4u + 6u) << Describe(w, true, threads);
      // 25, 26, 27, 28 and the NaN point 12.
      EXPECT_EQ(r.stats.pointsWithoutNormal, 5u) << Describe(w, true, threads);
      for (std::size_t i : { 12, 25, 26, 27, 28 })
      {
        EXPECT_EQ(r.valid[i], 0) << "point " << i;
      }
    }
  }
  const Result<double> faces = RunFaces(m.points, m, 2);
  EXPECT_EQ(faces.stats.degenerateFaces, 10u);
}

TEST(SurfaceNormalsDeterminism, WorkspaceReuseChangesNothing)
{
  // One workspace across meshes of decreasing and increasing size, thread
  // counts and accumulation types: the results equal those without it.
  Mesh big = Icosphere(5);
  Jitter(big, 0.25, 3u);
  Mesh small = Icosphere(2);
  li::NormalsWorkspace workspace;
  for (const Mesh* m : { &big, &small, &big })
  {
    for (bool dacc : { true, false })
    {
      for (unsigned threads : { 1u, 3u })
      {
        li::NormalsOptions o;
        o.doubleAccumulation = dacc;
        o.threads = threads;
        std::vector<vec3> plain(m->points.size());
        std::vector<vec3> reused(m->points.size());
        li::PointNormals<double, float>(m->points, m->Cells2(), o, plain);
        o.workspace = &workspace;
        li::PointNormals<double, float>(m->points, m->Cells2(), o, reused);
        EXPECT_EQ(std::memcmp(plain.data(), reused.data(), plain.size() * sizeof(vec3)), 0)
          << m->Cells() << " triangles, " << Describe(NormalWeighting::Max, dacc, threads);
      }
    }
  }
}

TEST(SurfaceNormalsStatistics, PointsWithoutWeightTakeThePlainAverageOfTheirFaces)
{
  // Point 1 is a straight (180 degree) corner of two pentagons folded along
  // the x axis: Max gives it no weight from either, so its normal is the
  // plain average of the two unit normals (0, 0, 1) and (0, 1, 0) (the first
  // pentagon's is +z, the second's, which runs the shared edges the other way,
  // +y). Point 6 sits on a zero-length edge of
  // a hexagon (repeated consecutive id): Angle and Max give it nothing, the
  // average is the hexagon's normal. Point 9 is used by no face: (0, 0, 0).
  Mesh m;
  for (const dvec3& p : { dvec3(0, 0, 0),
         dvec3(1, 0, 0),
         dvec3(2, 0, 0),
         dvec3(2, 1, 0),
         dvec3(0, 1, 0),
         dvec3(2, 0, 1),
         dvec3(5, 0, 0),
         dvec3(6, 0, 0),
         dvec3(6, 1, 0),
         dvec3(9, 9, 9),
         dvec3(0, 0, 1) })
  {
    m.AddPoint(p);
  }
  m.AddCell({ 0, 1, 2, 3, 4 });  // z = 0, counter-clockwise from +z
  m.AddCell({ 2, 1, 0, 10, 5 }); // y = 0, normal +y
  m.AddCell({ 6, 6, 7, 8 });     // repeated id: the corners at 6 have a zero-length edge
  const dvec3 folded = glm::normalize(dvec3(0, 0, 1) + dvec3(0, 1, 0));
  for (NormalWeighting w : kWeightings)
  {
    for (unsigned threads : { 1u, 2u, 3u })
    {
      const Result<double> r = RunPoints<double>(m, w, true, threads);
      const std::string what = Describe(w, true, threads);
      EXPECT_TRUE(WellFormed(r)) << what;
      EXPECT_EQ(r.stats.degenerateFaces, 0u) << what;
      EXPECT_EQ(r.stats.pointsWithoutNormal, 1u) << what;
      EXPECT_EQ(r.valid[9], 0) << what;
      EXPECT_EQ(r.normals[9], dvec3(0.0)) << what;
      const bool weightless = w == NormalWeighting::Max || w == NormalWeighting::Angle;
      // Angle gives the straight corner its angle (pi): only Max has no weight at 1.
      EXPECT_EQ(r.stats.averagedPoints, w == NormalWeighting::Max ? 2u : (weightless ? 1u : 0u))
        << what;
      EXPECT_EQ(r.valid[1], 1) << what;
      EXPECT_LT(AngleBetween(r.normals[1], folded), 1e-12) << what << ": " << Str(r.normals[1]);
      EXPECT_EQ(r.valid[6], 1) << what;
      EXPECT_LT(AngleBetween(r.normals[6], dvec3(0, 0, 1)), 1e-12)
        << what << ": " << Str(r.normals[6]);
    }
  }
  // Float points and float accumulation: the same (the float path's unit normals).
  const Result<float> r = RunPoints<float, float>(m, NormalWeighting::Max, false, 2);
  EXPECT_EQ(r.stats.averagedPoints, 2u);
  EXPECT_LT(AngleBetween(dvec3(r.normals[1]), folded), 1e-6) << Str(r.normals[1]);
}

// ---------------------------------------------------------------------------
// The whole pipeline (li/SurfaceNormals.h): against the first implementation
// of the topology (Testing/Core/Reference) through the same kernels, and a
// re-execution on a kept topology against a fresh one.
namespace
{
using FloatPoints = std::vector<li::Vec3<float>>;

FloatPoints FloatPointsOf(const Mesh& m)
{
  return FloatPoints(m.points.begin(), m.points.end());
}

/// The defaults' pipeline on the reference topology, serial: Consistency,
/// face normals, the reference's split, Max point normals.
struct PipelineOutput
{
  FloatPoints points;
  std::vector<std::int64_t> connectivity;
  FloatPoints normals;
};

PipelineOutput ReferencePipeline(const Mesh& m, const FloatPoints& points, double featureAngle)
{
  const li::PolygonCells cells = m.Cells2();
  const li::reference::PolygonTopology topology(points.size(), cells);
  std::vector<std::uint8_t> reversed(cells.Size());
  li::reference::OrientConsistently(topology, true, reversed);
  const std::vector<std::int64_t> oriented = li::reference::ReverseCells(cells, reversed);
  const li::PolygonCells orientedCells{ cells.offsets, oriented };
  FloatPoints faces(cells.Size());
  li::FaceNormals<float, float>(points, orientedCells, faces, 1);
  const li::reference::SharpEdgeSplit split =
    li::reference::SplitSharpEdges<float>(topology, oriented, faces, featureAngle, 1);
  PipelineOutput out;
  for (const std::int64_t p : split.originalPoint)
  {
    out.points.push_back(points[static_cast<std::size_t>(p)]);
  }
  out.connectivity = split.connectivity;
  out.normals.resize(out.points.size());
  li::NormalsOptions options;
  li::PointNormals<float, float>(
    out.points, li::PolygonCells{ cells.offsets, out.connectivity }, options, out.normals);
  return out;
}

/// The pipeline's output in the same form (the input's points when it added none).
PipelineOutput PipelineOf(const li::SurfaceNormalsResult& result,
  const li::SurfaceNormalsArrays<float, float>& arrays,
  const FloatPoints& input)
{
  PipelineOutput out;
  out.points = arrays.points.empty() ? input : arrays.points;
  out.connectivity.assign(result.cells.connectivity.begin(), result.cells.connectivity.end());
  out.normals = arrays.pointNormals;
  return out;
}

::testing::AssertionResult SameOutput(const PipelineOutput& a, const PipelineOutput& b)
{
  if (a.points.size() != b.points.size() || a.normals.size() != b.normals.size())
  {
    return ::testing::AssertionFailure()
      << a.points.size() << " and " << b.points.size() << " points, " << a.normals.size() << " and "
      << b.normals.size() << " normals";
  }
  if (a.connectivity != b.connectivity)
  {
    return ::testing::AssertionFailure() << "the polygons differ";
  }
  for (std::size_t i = 0; i < a.points.size(); ++i)
  {
    if (std::memcmp(&a.points[i], &b.points[i], sizeof(vec3)) != 0 ||
      std::memcmp(&a.normals[i], &b.normals[i], sizeof(vec3)) != 0)
    {
      return ::testing::AssertionFailure()
        << "point " << i << ": " << Str(a.points[i]) << " " << Str(a.normals[i]) << " against "
        << Str(b.points[i]) << " " << Str(b.normals[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

/// A jittered lat-long sphere with random extra polygons over its points
/// (fins on existing edges, repeated ids) and some cells flipped.
Mesh StressSurface(unsigned seed)
{
  Mesh m = UVSphere(8 + 4 * static_cast<int>(seed), 5 + 2 * static_cast<int>(seed));
  Jitter(m, 0.2, seed);
  std::mt19937 rng(seed);
  const auto n = static_cast<std::int64_t>(m.points.size());
  std::uniform_int_distribution<std::int64_t> point(0, n - 1);
  std::uniform_int_distribution<std::size_t> anyCell(0, m.Cells() - 1);
  for (int extra = 0; extra < 6 * static_cast<int>(seed); ++extra)
  {
    const std::size_t c = anyCell(rng);
    const std::int64_t a = m.connectivity[static_cast<std::size_t>(m.offsets[c])];
    const std::int64_t b = m.connectivity[static_cast<std::size_t>(m.offsets[c]) + 1];
    if (extra % 2 == 0)
    {
      m.AddCell({ a, b, point(rng) }); // a fin
    }
    else
    {
      m.AddCell({ a, point(rng), point(rng), a, b }); // repeated id
    }
  }
  std::bernoulli_distribution coin(0.3);
  for (std::size_t c = 0; c < m.Cells(); ++c)
  {
    if (coin(rng))
    {
      std::reverse(
        m.connectivity.begin() + m.offsets[c], m.connectivity.begin() + m.offsets[c + 1]);
    }
  }
  return m;
}

} // namespace

TEST(SurfaceNormalsPipeline, DefaultsEqualTheReferenceForAnyThreadCount)
{
  for (unsigned seed = 1; seed <= 5; ++seed)
  {
    const Mesh m = StressSurface(seed);
    const FloatPoints points = FloatPointsOf(m);
    const PipelineOutput expected = ReferencePipeline(m, points, 30.0);
    for (const unsigned threads : { 1u, 2u, 3u })
    {
      li::SurfaceNormalsSettings settings;
      settings.threads = threads;
      li::SurfaceNormalsTopology topology;
      topology.Reset(points.size(), m.Cells2());
      li::SurfaceNormalsArrays<float, float> arrays;
      const li::SurfaceNormalsResult result =
        li::SurfaceNormals<float, float>(settings, topology, points, arrays);
      ASSERT_EQ(result.status, li::SurfaceNormalsStatus::Ok);
      EXPECT_TRUE(SameOutput(PipelineOf(result, arrays, points), expected))
        << "seed " << seed << ", " << threads << " threads";
      EXPECT_GT(result.reversedCells, 0u) << "seed " << seed;
      EXPECT_EQ(result.numberOfPoints, expected.points.size());
      EXPECT_EQ(result.splitPoints, expected.points.size() - points.size());
    }
  }
}

TEST(SurfaceNormalsPipeline, AKeptTopologyReusesTheSplitUntilAnEdgeChangesItsClass)
{
  const Mesh cube = BulgedCube(12, 0.05);
  FloatPoints points = FloatPointsOf(cube);
  li::SurfaceNormalsSettings settings;
  li::SurfaceNormalsTopology kept;
  kept.Reset(points.size(), cube.Cells2());
  li::SurfaceNormalsArrays<float, float> arrays;
  const auto fresh = [&]
  {
    li::SurfaceNormalsTopology topology;
    topology.Reset(points.size(), cube.Cells2());
    li::SurfaceNormalsArrays<float, float> out;
    const li::SurfaceNormalsResult result =
      li::SurfaceNormals<float, float>(settings, topology, points, out);
    return PipelineOf(result, out, points);
  };
  li::SurfaceNormalsResult first = li::SurfaceNormals<float, float>(settings, kept, points, arrays);
  EXPECT_FALSE(first.splitReused);
  EXPECT_EQ(first.splitPoints, 8u * 2u + 12u * (12u - 1u)); // corners 3 copies, edges 2
  const std::uint64_t version = first.cellsVersion;
  EXPECT_NE(version, 0u);
  // A smooth deformation (a twist of up to 2 degrees): every edge keeps its class.
  for (int step = 1; step <= 3; ++step)
  {
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      const dvec3 p = cube.points[i];
      const double a = 0.012 * step * p.z;
      points[i] = vec3(
        dvec3(p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z));
    }
    const li::SurfaceNormalsResult moved =
      li::SurfaceNormals<float, float>(settings, kept, points, arrays);
    EXPECT_TRUE(moved.splitReused) << "step " << step;
    EXPECT_EQ(moved.cellsVersion, version) << "step " << step;
    EXPECT_TRUE(SameOutput(PipelineOf(moved, arrays, points), fresh())) << "step " << step;
  }
  // One corner pulled out along its diagonal until the three faces around it
  // meet at a smooth enough angle there: classes change, the split is redone.
  const auto corner = static_cast<std::size_t>(std::distance(cube.points.begin(),
    std::max_element(cube.points.begin(),
      cube.points.end(),
      [](const dvec3& a, const dvec3& b) { return a.x + a.y + a.z < b.x + b.y + b.z; })));
  points[corner] = vec3(dvec3(points[corner]) * 1.6);
  const li::SurfaceNormalsResult changed =
    li::SurfaceNormals<float, float>(settings, kept, points, arrays);
  EXPECT_FALSE(changed.splitReused);
  EXPECT_NE(changed.cellsVersion, version);
  EXPECT_NE(changed.splitPoints, first.splitPoints);
  EXPECT_TRUE(SameOutput(PipelineOf(changed, arrays, points), fresh()));
  // And back: the first classes again, a new split (the last one was the pulled corner's).
  points = FloatPointsOf(cube);
  const li::SurfaceNormalsResult back =
    li::SurfaceNormals<float, float>(settings, kept, points, arrays);
  EXPECT_FALSE(back.splitReused);
  EXPECT_EQ(back.splitPoints, first.splitPoints);
  EXPECT_TRUE(SameOutput(PipelineOf(back, arrays, points), fresh()));
  // A new orientation (FlipNormals) redoes the split on the flipped polygons.
  settings.flipNormals = true;
  const li::SurfaceNormalsResult flipped =
    li::SurfaceNormals<float, float>(settings, kept, points, arrays);
  EXPECT_FALSE(flipped.splitReused);
  EXPECT_EQ(flipped.reversedCells, cube.Cells());
  EXPECT_TRUE(SameOutput(PipelineOf(flipped, arrays, points), fresh()));
}

TEST(SurfaceNormalsPipeline, StopsOnAbortAndOnMissingStorage)
{
  const Mesh m = StressSurface(2);
  const FloatPoints points = FloatPointsOf(m);
  struct Stopping : li::SurfaceNormalsArrays<float, float>
  {
    double stopAt = 2.0;
    bool starve = false;
    std::vector<double> seen;
    bool Progress(double f) override
    {
      this->seen.push_back(f);
      return f < this->stopAt;
    }
    li::Span<li::Vec3<float>> PointNormals(std::size_t n) override
    {
      return this->starve ? li::Span<li::Vec3<float>>()
                          : li::SurfaceNormalsArrays<float, float>::PointNormals(n);
    }
  };
  li::SurfaceNormalsSettings settings;
  const auto run = [&](Stopping& out)
  {
    li::SurfaceNormalsTopology topology;
    topology.Reset(points.size(), m.Cells2());
    return li::SurfaceNormals<float, float>(settings, topology, points, out).status;
  };
  for (const double stopAt : { 0.25, 0.45, 0.6 })
  {
    Stopping out;
    out.stopAt = stopAt;
    EXPECT_EQ(run(out), li::SurfaceNormalsStatus::Aborted);
    EXPECT_EQ(out.seen.back(), stopAt);
    EXPECT_TRUE(out.pointNormals.empty()) << "stopped at " << stopAt;
  }
  Stopping out;
  out.starve = true;
  EXPECT_EQ(run(out), li::SurfaceNormalsStatus::OutOfMemory);
  EXPECT_EQ(out.seen, (std::vector<double>{ 0.25, 0.45, 0.6 }));
}
