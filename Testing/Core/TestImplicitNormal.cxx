// SPDX-License-Identifier: BSD-3-Clause
// Sphere and general implicit-surface normals from the gradient.
#include "li/ImplicitNormal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
using glm::dvec3;
using glm::vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

TEST(SphereNormal, IsTheUnitRadiusVector)
{
  const dvec3 c(1, 1, 1);
  li::NormalResult<double> r = li::SphereNormal(c + dvec3(3, 4, 0), c);
  ASSERT_TRUE(r.Ok());
  EXPECT_DOUBLE_EQ(r.normal.x, 0.6);
  EXPECT_DOUBLE_EQ(r.normal.y, 0.8);
  EXPECT_DOUBLE_EQ(r.normal.z, 0.0);
  r = li::SphereNormal(c - dvec3(0, 0, 2), c);
  EXPECT_EQ(r.normal, dvec3(0, 0, -1));
}

TEST(SphereNormal, FloatSphereFarFromOrigin)
{
  // The difference is formed in double: exact even at 1e6.
  const vec3 c(1e6f, 1e6f, -1e6f);
  const li::NormalResult<float> r = li::SphereNormal(c + vec3(0.0f, 0.375f, 0.5f), c);
  ASSERT_TRUE(r.Ok());
  EXPECT_FLOAT_EQ(r.normal.y, 0.6f);
  EXPECT_FLOAT_EQ(r.normal.z, 0.8f);
}

TEST(SphereNormal, CentreAndNaNHaveNoNormal)
{
  EXPECT_EQ(li::SphereNormal(dvec3(2, 3, 4), dvec3(2, 3, 4)).status, li::Status::ZeroVector);
  EXPECT_EQ(li::SphereNormal(dvec3(kNaN, 3, 4), dvec3(2, 3, 4)).status, li::Status::NonFinite);
  EXPECT_EQ(li::SphereNormal(dvec3(kNaN, 3, 4), dvec3(2, 3, 4)).normal, dvec3(0.0));
}

TEST(ImplicitNormal, EllipsoidMatchesTheParametricNormal)
{
  // f = x^2/a^2 + y^2/b^2 + z^2/c^2 - 1, grad f = 2(x/a^2, y/b^2, z/c^2).
  // The parametric surface p(u, v) = (a cos u cos v, b sin u cos v, c sin v)
  // has normal dp/du x dp/dv (outward for this order, up to sign checked
  // against p): an independent analytic answer.
  const double a = 3, b = 2, c = 0.5;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uu(-M_PI, M_PI), vv(-1.4, 1.4);
  for (int i = 0; i < 1000; ++i)
  {
    const double u = uu(rng), v = vv(rng);
    const dvec3 p(a * std::cos(u) * std::cos(v), b * std::sin(u) * std::cos(v), c * std::sin(v));
    const dvec3 du(-a * std::sin(u) * std::cos(v), b * std::cos(u) * std::cos(v), 0);
    const dvec3 dv(-a * std::cos(u) * std::sin(v), -b * std::sin(u) * std::sin(v), c * std::cos(v));
    dvec3 expected = glm::normalize(glm::cross(du, dv));
    if (glm::dot(expected, p) < 0)
    {
      expected = -expected;
    }
    const li::NormalResult<double> r =
      li::ImplicitNormal(dvec3(2 * p.x / (a * a), 2 * p.y / (b * b), 2 * p.z / (c * c)));
    ASSERT_TRUE(r.Ok());
    const double angle =
      std::atan2(glm::length(glm::cross(r.normal, expected)), glm::dot(r.normal, expected));
    EXPECT_LT(angle, 1e-12) << "u " << u << " v " << v;
  }
}

TEST(ImplicitNormal, ZeroGradientIsACriticalPoint)
{
  // f = x^2 + y^2 - z^2 (a cone) has grad f = 0 at its apex.
  EXPECT_EQ(li::ImplicitNormal(dvec3(0.0)).status, li::Status::ZeroVector);
  EXPECT_EQ(li::ImplicitNormal(vec3(0.0f)).status, li::Status::ZeroVector);
  EXPECT_EQ(li::ImplicitNormal(dvec3(1, kNaN, 0)).status, li::Status::NonFinite);
}

TEST(SafeNormalize, DirectionIsScaleInvariant)
{
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i)
  {
    const dvec3 v(u(rng), u(rng), u(rng));
    const dvec3 n = li::SafeNormalize(v).normal;
    EXPECT_NEAR(glm::length(n), 1.0, 4.5e-16); // 2 ulps
    for (double s : { 0x1p-1000, 0x1p1000 })   // powers of two: v * s is exact
    {
      const li::NormalResult<double> r = li::SafeNormalize(v * s);
      ASSERT_TRUE(r.Ok());
      EXPECT_EQ(r.normal, n) << "scale " << s;
    }
  }
}
