// SPDX-License-Identifier: BSD-3-Clause
// Plane normals: Method I (ax+by+cz+d=0) and Method II (three points).
#include "li/PlaneNormal.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
using glm::dvec3;
using glm::vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double AngleBetween(const dvec3& a, const dvec3& b)
{
  // atan2 of |a x b| and a.b is accurate for tiny angles, unlike acos.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

::testing::AssertionResult Near(const dvec3& actual, const dvec3& expected, double tol)
{
  const dvec3 d = actual - expected;
  if (li::MaxAbs(d) <= tol)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "actual (" << actual.x << ", " << actual.y << ", " << actual.z << ") expected ("
    << expected.x << ", " << expected.y << ", " << expected.z << "), tolerance " << tol;
}
} // namespace

TEST(PlaneNormalFromEquation, NormalizesTheCoefficients)
{
  // 2x + 5 = 0 is the plane x = -2.5, normal +x.
  li::NormalResult<double> r = li::PlaneNormal(2.0, 0.0, 0.0, 5.0);
  ASSERT_TRUE(r.Ok());
  EXPECT_TRUE(Near(r.normal, dvec3(1, 0, 0), 0.0));
  // |(1, 2, 2)| = 3.
  r = li::PlaneNormal(1.0, 2.0, 2.0, -3.0);
  ASSERT_TRUE(r.Ok());
  EXPECT_TRUE(Near(r.normal, dvec3(1.0 / 3, 2.0 / 3, 2.0 / 3), 1e-16));
  // Negative coefficients give the opposite orientation.
  r = li::PlaneNormal(0.0, 0.0, -4.0, 0.0);
  EXPECT_TRUE(Near(r.normal, dvec3(0, 0, -1), 0.0));
}

TEST(PlaneNormalFromEquation, FloatVersion)
{
  const li::NormalResult<float> r = li::PlaneNormal(0.0f, 3.0f, 4.0f, 1.0f);
  ASSERT_TRUE(r.Ok());
  EXPECT_FLOAT_EQ(r.normal.x, 0.0f);
  EXPECT_FLOAT_EQ(r.normal.y, 0.6f);
  EXPECT_FLOAT_EQ(r.normal.z, 0.8f);
}

TEST(PlaneNormalFromEquation, RejectsZeroCoefficients)
{
  const li::NormalResult<double> r = li::PlaneNormal(0.0, 0.0, 0.0, 1.0);
  EXPECT_EQ(r.status, li::Status::ZeroVector);
  EXPECT_EQ(r.normal, dvec3(0.0));
  EXPECT_STREQ(li::ToString(r.status), "zero-length vector");
}

TEST(PlaneNormalFromEquation, RejectsNonFiniteInput)
{
  EXPECT_EQ(li::PlaneNormal(kNaN, 1.0, 0.0, 0.0).status, li::Status::NonFinite);
  EXPECT_EQ(li::PlaneNormal(1.0, kInf, 0.0, 0.0).status, li::Status::NonFinite);
  EXPECT_EQ(li::PlaneNormal(1.0, 0.0, 0.0, kNaN).status, li::Status::NonFinite);
  EXPECT_EQ(li::PlaneNormal(1.0, 0.0, 0.0, kNaN).normal, dvec3(0.0));
}

TEST(PlaneNormalFromEquation, NeitherOverflowsNorUnderflows)
{
  // The textbook sqrt(a^2 + b^2 + c^2) overflows to Inf (normal 0) or
  // underflows to 0 (normal NaN) here.
  li::NormalResult<double> r = li::PlaneNormal(1e300, 1e300, 0.0, 0.0);
  ASSERT_TRUE(r.Ok());
  EXPECT_TRUE(Near(r.normal, dvec3(M_SQRT1_2, M_SQRT1_2, 0), 2.3e-16)); // 1 ulp
  r = li::PlaneNormal(3e-320, 4e-320, 0.0, 0.0);                        // denormals
  ASSERT_TRUE(r.Ok());
  EXPECT_TRUE(
    Near(r.normal, dvec3(0.6, 0.8, 0), 1e-3)); // the inputs themselves carry ~1e-4 relative error
}

TEST(PlaneNormalFromPoints, OrientationFollowsPointOrder)
{
  const dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(Near(li::PlaneNormal(a, b, c).normal, dvec3(0, 0, 1), 0.0));
  EXPECT_TRUE(Near(li::PlaneNormal(b, c, a).normal, dvec3(0, 0, 1), 0.0));
  EXPECT_TRUE(Near(li::PlaneNormal(c, a, b).normal, dvec3(0, 0, 1), 0.0));
  EXPECT_TRUE(Near(li::PlaneNormal(a, c, b).normal, dvec3(0, 0, -1), 0.0));
  EXPECT_TRUE(Near(li::PlaneNormal(c, b, a).normal, dvec3(0, 0, -1), 0.0));
}

TEST(PlaneNormalFromPoints, TiltedPlane)
{
  // Points on x + y + z = 1: normal (1, 1, 1)/sqrt(3).
  const li::NormalResult<double> r =
    li::PlaneNormal(dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1));
  ASSERT_TRUE(r.Ok());
  EXPECT_TRUE(Near(r.normal, dvec3(1.0 / std::sqrt(3.0)), 1e-16));
}

TEST(PlaneNormalFromPoints, ReportsCollinearAndRepeatedPoints)
{
  EXPECT_EQ(
    li::PlaneNormal(dvec3(0), dvec3(1, 1, 1), dvec3(2, 2, 2)).status, li::Status::Collinear);
  EXPECT_EQ(
    li::PlaneNormal(dvec3(0), dvec3(1, 1, 1), dvec3(-3, -3, -3)).status, li::Status::Collinear);
  EXPECT_EQ(
    li::PlaneNormal(dvec3(1, 2, 3), dvec3(1, 2, 3), dvec3(0, 5, 1)).status, li::Status::Collinear);
  EXPECT_EQ(
    li::PlaneNormal(dvec3(1, 2, 3), dvec3(1, 2, 3), dvec3(1, 2, 3)).status, li::Status::Collinear);
  // 0.1, 0.2, 0.3 are not exactly collinear in binary, but only by rounding.
  EXPECT_EQ(li::PlaneNormal(dvec3(0.1), dvec3(0.2), dvec3(0.3)).status, li::Status::Collinear);
  EXPECT_EQ(li::PlaneNormal(dvec3(0.1), dvec3(0.2), dvec3(0.3)).normal, dvec3(0.0));
}

TEST(PlaneNormalFromPoints, RejectsNonFiniteInput)
{
  EXPECT_EQ(li::PlaneNormal(dvec3(kNaN, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0)).status,
    li::Status::NonFinite);
  EXPECT_EQ(
    li::PlaneNormal(dvec3(0), dvec3(kInf, 0, 0), dvec3(0, 1, 0)).status, li::Status::NonFinite);
  // Finite points whose difference overflows.
  EXPECT_EQ(li::PlaneNormal(dvec3(-1.7e308, 0, 0), dvec3(1.7e308, 0, 0), dvec3(0, 1, 0)).status,
    li::Status::NonFinite);
}

TEST(PlaneNormalFromPoints, ExtremeScales)
{
  for (double s : { 1e-300, 1e-20, 1e20, 1e300 })
  {
    const li::NormalResult<double> r =
      li::PlaneNormal(dvec3(0), dvec3(3 * s, 0, 0), dvec3(0, 0, 4 * s));
    ASSERT_TRUE(r.Ok()) << "scale " << s;
    EXPECT_TRUE(Near(r.normal, dvec3(0, -1, 0), 0.0)) << "scale " << s;
  }
}

TEST(PlaneNormalFromPoints, FloatPointsAreEvaluatedInDouble)
{
  // Small float triangles far from the origin: the float result is the
  // correctly rounded unit normal of the exact float points (up to 1 ulp),
  // where a float cross product would carry the cancellation of its
  // products.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 1000; ++trial)
  {
    const vec3 o(1000.0f + u(rng), -2000.0f + u(rng), 500.0f + u(rng));
    const vec3 p[3] = {
      o, o + 0.01f * vec3(u(rng), u(rng), u(rng)), o + 0.01f * vec3(u(rng), u(rng), u(rng))
    };
    const dvec3 exact =
      glm::normalize(glm::cross(dvec3(p[1]) - dvec3(p[0]), dvec3(p[2]) - dvec3(p[0])));
    const li::NormalResult<float> r = li::PlaneNormal(p[0], p[1], p[2]);
    ASSERT_TRUE(r.Ok()) << "trial " << trial;
    EXPECT_LT(AngleBetween(dvec3(r.normal), exact), 2e-7) << "trial " << trial;
  }
}

TEST(PlaneNormalFromPoints, SmallTriangleFarFromOrigin)
{
  // A 1e-4 triangle at offset 1e4 (double points): edges keep ~1e-8 relative
  // accuracy, so the normal is good to well under 1e-6 rad.
  const dvec3 o(1e4, 1e4, 1e4);
  const dvec3 expected = glm::normalize(glm::cross(dvec3(1, 0, 0.5), dvec3(0, 1, 0.25)));
  const li::NormalResult<double> r =
    li::PlaneNormal(o, o + 1e-4 * dvec3(1, 0, 0.5), o + 1e-4 * dvec3(0, 1, 0.25));
  ASSERT_TRUE(r.Ok());
  EXPECT_LT(AngleBetween(r.normal, expected), 1e-6);
}

TEST(PlaneNormalFromPoints, RotatedSliverOfAspect1e8)
{
  std::mt19937_64 rng(20261211);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  for (int trial = 0; trial < 100; ++trial)
  {
    const double ax = angle(rng), ay = angle(rng), az = angle(rng);
    glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), ax, dvec3(1, 0, 0));
    rot = glm::rotate(rot, ay, dvec3(0, 1, 0));
    rot = glm::rotate(rot, az, dvec3(0, 0, 1));
    const glm::dmat3 R(rot);
    // Length 1, height 1e-8: the apex is near the middle of the long edge,
    // so the angle there is close to 180 degrees.
    const dvec3 p0 = R * dvec3(0, 0, 0), p1 = R * dvec3(1, 0, 0), p2 = R * dvec3(0.5, 1e-8, 0);
    const dvec3 expected = R * dvec3(0, 0, 1);
    const li::NormalResult<double> r = li::PlaneNormal(p0, p1, p2);
    ASSERT_TRUE(r.Ok()) << "trial " << trial;
    // Rotated points carry ~1e-16 absolute error against a 1e-8 height.
    EXPECT_LT(AngleBetween(r.normal, expected), 1e-6)
      << "trial " << trial << " rotation " << ax << " " << ay << " " << az;
  }
}

TEST(PlaneNormalFromPoints, RandomTrianglesMatchALongDoubleReference)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10000; ++trial)
  {
    const dvec3 p[3] = {
      { u(rng), u(rng), u(rng) }, { u(rng), u(rng), u(rng) }, { u(rng), u(rng), u(rng) }
    };
    using L = long double;
    const L e1[3] = { L(p[1].x) - L(p[0].x), L(p[1].y) - L(p[0].y), L(p[1].z) - L(p[0].z) };
    const L e2[3] = { L(p[2].x) - L(p[0].x), L(p[2].y) - L(p[0].y), L(p[2].z) - L(p[0].z) };
    const L c[3] = {
      e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]
    };
    const L len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const dvec3 expected(double(c[0] / len), double(c[1] / len), double(c[2] / len));
    const li::NormalResult<double> r = li::PlaneNormal(p[0], p[1], p[2]);
    ASSERT_TRUE(r.Ok()) << "trial " << trial;
    EXPECT_LT(AngleBetween(r.normal, expected), 1e-12) << "trial " << trial;
  }
}
