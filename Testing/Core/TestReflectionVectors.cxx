// SPDX-License-Identifier: BSD-3-Clause
// li::ReflectionVectors (the reflection pass over a point field) against
// li::Reflect point by point, invalid inputs, the slow-path ranges, and
// bit-identical results for any split of the points and output alignment.
#include "li/ReflectionVectors.h"

#include "li/Reflect.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace
{
template<typename T>
using V3 = li::Vec3<T>;

/// Field's offset that aligns every output array to 64 bytes.
constexpr std::size_t kAlign64 = ~std::size_t(0);

/// Inputs and outputs of one run: per light reflection (3n), nDotL, rDotV (n).
template<typename T>
struct Field
{
  static constexpr std::size_t kSlack = 16; ///< room for an offset or alignment
  std::vector<T> normals, points;
  std::vector<std::vector<T>> reflection, nDotL, rDotV;
  std::vector<T> view;
  std::vector<std::uint8_t> invalid;
  std::vector<li::ReflectionLight<T>> lights;
  li::ReflectionScene<T> scene;

  /// `offset` shifts every output array by that many elements (alignment);
  /// kAlign64 starts every output array on a 64-byte boundary.
  Field(std::size_t n, const std::vector<li::ReflectionLight<T>>& l, std::size_t offset = 0)
    : normals(3 * n)
    , points(3 * n)
    , reflection(l.size(), std::vector<T>(3 * n + kSlack, T(-7)))
    , nDotL(l.size(), std::vector<T>(n + kSlack, T(-7)))
    , rDotV(l.size(), std::vector<T>(n + kSlack, T(-7)))
    , view(3 * n + kSlack, T(-7))
    , invalid(n, 7)
    , lights(l)
  {
    auto at = [offset](std::vector<T>& a)
    {
      if (offset != kAlign64)
      {
        return a.data() + offset;
      }
      const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(a.data());
      return a.data() + ((64 - address % 64) % 64) / sizeof(T);
    };
    for (std::size_t k = 0; k < l.size(); ++k)
    {
      this->lights[k].reflection = at(this->reflection[k]);
      this->lights[k].nDotL = at(this->nDotL[k]);
      this->lights[k].rDotV = at(this->rDotV[k]);
    }
    this->scene.lights = this->lights.data();
    this->scene.numberOfLights = this->lights.size();
    this->scene.eye = V3<T>(T(0.5), T(0.5), T(5));
    this->scene.viewReflection = at(this->view);
    this->scene.invalid = this->invalid.data();
  }
  std::size_t Run(std::size_t begin, std::size_t end)
  {
    return li::ReflectionVectors(
      this->normals.data(), this->points.data(), begin, end, this->scene);
  }
  V3<T> R(std::size_t k, std::size_t i) const
  {
    const T* r = this->lights[k].reflection + 3 * i;
    return V3<T>(r[0], r[1], r[2]);
  }
  V3<T> View(std::size_t i) const
  {
    const T* r = this->scene.viewReflection + 3 * i;
    return V3<T>(r[0], r[1], r[2]);
  }
};

template<typename T>
std::vector<li::ReflectionLight<T>> TwoLights()
{
  std::vector<li::ReflectionLight<T>> lights(2);
  lights[0].distant = true;
  lights[0].toLight = V3<T>(glm::normalize(glm::dvec3(2, 1, 3)));
  lights[1].position = V3<T>(T(3), T(-1), T(2));
  return lights;
}

template<typename T>
void FillRandom(Field<T>& f, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& x : f.normals)
  {
    x = static_cast<T>(u(rng));
  }
  for (auto& x : f.points)
  {
    x = static_cast<T>(u(rng));
  }
}

/// Compares every output of f with li::Reflect evaluated in double.
template<typename T>
void ExpectMatchesReflect(const Field<T>& f, std::size_t n, double tolerance)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const glm::dvec3 p(f.points[3 * i], f.points[3 * i + 1], f.points[3 * i + 2]);
    const glm::dvec3 nn =
      glm::normalize(glm::dvec3(f.normals[3 * i], f.normals[3 * i + 1], f.normals[3 * i + 2]));
    const glm::dvec3 v = glm::normalize(glm::dvec3(f.scene.eye) - p);
    const glm::dvec3 view = li::Reflect(v, nn);
    ASSERT_LT(glm::length(glm::dvec3(f.View(i)) - view), tolerance) << "point " << i;
    for (std::size_t k = 0; k < f.lights.size(); ++k)
    {
      const glm::dvec3 l = f.lights[k].distant
        ? glm::dvec3(f.lights[k].toLight)
        : glm::normalize(glm::dvec3(f.lights[k].position) - p);
      const glm::dvec3 r = li::Reflect(l, nn);
      ASSERT_LT(glm::length(glm::dvec3(f.R(k, i)) - r), tolerance)
        << "point " << i << " light " << k;
      ASSERT_NEAR(f.lights[k].nDotL[i], glm::dot(nn, l), tolerance)
        << "point " << i << " light " << k;
      ASSERT_NEAR(f.lights[k].rDotV[i], glm::dot(r, v), tolerance)
        << "point " << i << " light " << k;
    }
    ASSERT_EQ(f.invalid[i], 0) << "point " << i;
  }
}
} // namespace

TEST(ReflectionVectors, MatchesReflectPerPointDouble)
{
  const std::size_t n = 1000; // not a multiple of the tile or the vector width
  Field<double> f(n, TwoLights<double>());
  FillRandom(f, 5);
  EXPECT_EQ(f.Run(0, n), 0u);
  ExpectMatchesReflect(f, n, 1e-14);
}

TEST(ReflectionVectors, MatchesReflectPerPointFloat)
{
  const std::size_t n = 1001;
  Field<float> f(n, TwoLights<float>());
  FillRandom(f, 6);
  EXPECT_EQ(f.Run(0, n), 0u);
  ExpectMatchesReflect(f, n, 2e-6); // a few float ulps of unit vectors
}

TEST(ReflectionVectors, LightAt45Degrees)
{
  // n = z, distant light along (1, 0, 1): r = (-1, 0, 1)/sqrt2, n.l = 1/sqrt2;
  // eye straight above the point at the origin: v = z, r.v = 1/sqrt2.
  std::vector<li::ReflectionLight<double>> lights(1);
  lights[0].distant = true;
  lights[0].toLight = glm::normalize(glm::dvec3(1, 0, 1));
  Field<double> f(1, lights);
  f.normals = { 0, 0, 1 };
  f.points = { 0, 0, 0 };
  f.scene.eye = glm::dvec3(0, 0, 3);
  EXPECT_EQ(f.Run(0, 1), 0u);
  EXPECT_NEAR(f.R(0, 0).x, -M_SQRT1_2, 1e-15);
  EXPECT_NEAR(f.R(0, 0).y, 0.0, 1e-15);
  EXPECT_NEAR(f.R(0, 0).z, M_SQRT1_2, 1e-15);
  EXPECT_NEAR(f.nDotL[0][0], M_SQRT1_2, 1e-15);
  EXPECT_NEAR(f.rDotV[0][0], M_SQRT1_2, 1e-15);
  EXPECT_EQ(f.View(0), glm::dvec3(0, 0, 1)); // v = n: reflected onto itself
}

TEST(ReflectionVectors, ZeroAndNonFiniteNormalsAndPointsGiveZeroAndAreCounted)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t n = 9;
  Field<float> f(n, TwoLights<float>());
  FillRandom(f, 7);
  const std::vector<std::size_t> bad = { 1, 3, 4, 6, 8 };
  f.normals[3 * 1 + 0] = f.normals[3 * 1 + 1] = f.normals[3 * 1 + 2] = 0.0f; // zero normal
  f.normals[3 * 3 + 1] = nan;
  f.normals[3 * 4 + 2] = inf;
  f.points[3 * 6 + 0] = nan;
  f.points[3 * 8 + 2] = -inf;
  EXPECT_EQ(f.Run(0, n), bad.size());
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool isBad = std::find(bad.begin(), bad.end(), i) != bad.end();
    EXPECT_EQ(f.invalid[i], isBad ? 1 : 0) << "point " << i;
    for (std::size_t k = 0; k < 2; ++k)
    {
      const V3<float> r = f.R(k, i);
      EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)) << i;
      EXPECT_TRUE(std::isfinite(f.nDotL[k][i]) && std::isfinite(f.rDotV[k][i])) << i;
      if (isBad)
      {
        EXPECT_EQ(r, V3<float>(0.0f)) << "point " << i << " light " << k;
        EXPECT_EQ(f.nDotL[k][i], 0.0f) << "point " << i << " light " << k;
        EXPECT_EQ(f.rDotV[k][i], 0.0f) << "point " << i << " light " << k;
      }
      else
      {
        EXPECT_NEAR(glm::length(glm::dvec3(r)), 1.0, 1e-6) << "point " << i << " light " << k;
      }
    }
    if (isBad)
    {
      EXPECT_EQ(f.View(i), V3<float>(0.0f)) << "point " << i;
    }
  }
}

TEST(ReflectionVectors, PointAtTheLightOrEyeGivesZeroForThatVectorOnly)
{
  std::vector<li::ReflectionLight<double>> lights(1);
  lights[0].position = glm::dvec3(1, 2, 3);
  Field<double> f(2, lights);
  f.normals = { 0, 0, 1, 0, 0, 1 };
  f.points = { 1, 2, 3, 0.5, 0.5, 5 }; // at the light; at the eye (0.5, 0.5, 5)
  EXPECT_EQ(f.Run(0, 2), 0u) << "valid normals and points are not counted";
  EXPECT_EQ(f.R(0, 0), glm::dvec3(0.0));
  EXPECT_EQ(f.nDotL[0][0], 0.0);
  EXPECT_NE(f.View(0), glm::dvec3(0.0)) << "v exists at the light";
  EXPECT_EQ(f.View(1), glm::dvec3(0.0));
  EXPECT_EQ(f.rDotV[0][1], 0.0);
  EXPECT_NE(f.R(0, 1), glm::dvec3(0.0)) << "l exists at the eye";
}

TEST(ReflectionVectors, TinyAndHugeVectorsAreNormalizedExactly)
{
  // Outside the fast path's range x.x is computed after an exact rescaling
  // (li::SafeNormalize): the direction survives 1e-30 and 1e30 in float.
  std::vector<li::ReflectionLight<float>> lights(1);
  lights[0].position = V3<float>(3e25f, 0.0f, 4e25f); // |l| = 5e25: l.l overflows float
  Field<float> f(3, lights);
  f.normals = { 0, 0, 1e-30f, 0, 0, 3e30f, 0, 0, 1 };
  f.points = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  EXPECT_EQ(f.Run(0, 3), 0u);
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(f.nDotL[0][i], 0.8f, 1e-6f) << "point " << i; // n = z, l = (0.6, 0, 0.8)
    EXPECT_NEAR(f.R(0, i).x, -0.6f, 1e-6f) << "point " << i;
    EXPECT_NEAR(f.R(0, i).z, 0.8f, 1e-6f) << "point " << i;
  }
}

TEST(ReflectionVectors, BitIdenticalForAnySplitAndOutputAlignment)
{
  const std::size_t n = 3001;
  Field<float> whole(n, TwoLights<float>());
  FillRandom(whole, 8);
  whole.normals[3 * 17] = std::numeric_limits<float>::quiet_NaN();
  const std::size_t invalidWhole = whole.Run(0, n);
  EXPECT_EQ(invalidWhole, 1u);
  for (std::size_t offset : { 0, 1, 2, 3 })
  {
    Field<float> parts(n, TwoLights<float>(), offset);
    parts.normals = whole.normals;
    parts.points = whole.points;
    std::mt19937 rng(static_cast<unsigned>(offset));
    std::uniform_int_distribution<std::size_t> step(1, 700);
    std::size_t invalid = 0;
    for (std::size_t b = 0; b < n;)
    {
      const std::size_t e = std::min(n, b + step(rng));
      invalid += parts.Run(b, e);
      b = e;
    }
    EXPECT_EQ(invalid, invalidWhole);
    for (std::size_t k = 0; k < 2; ++k)
    {
      EXPECT_EQ(std::memcmp(whole.lights[k].reflection, parts.lights[k].reflection, 12 * n), 0)
        << "light " << k << " offset " << offset;
      EXPECT_EQ(std::memcmp(whole.lights[k].nDotL, parts.lights[k].nDotL, 4 * n), 0);
      EXPECT_EQ(std::memcmp(whole.lights[k].rDotV, parts.lights[k].rDotV, 4 * n), 0);
    }
    EXPECT_EQ(std::memcmp(whole.scene.viewReflection, parts.scene.viewReflection, 12 * n), 0);
    EXPECT_EQ(whole.invalid, parts.invalid);
  }
}

TEST(ReflectionVectors, AlignedOutputsGiveTheSameBitsAsUnalignedOnes)
{
  // 64-byte aligned float outputs take the AVX-512F path on CPUs that have it
  // (whole tiles evaluated in registers, LightTile16); misaligned ones the
  // scratch path. Both must give the same bits, including the blocks with a
  // point at a light, a light vector that overflows float or an invalid
  // normal (exact normalization), lights without r.v (LightTile16<false>) or
  // without some outputs, and any split of the points into ranges.
#if defined(__x86_64__) && defined(__GNUC__)
  if (!__builtin_cpu_supports("avx512f"))
  {
    std::cout << "note: this CPU has no AVX-512F; the aligned path is the portable one\n";
  }
#endif
  const std::size_t n = 4096 + 37;
  std::vector<li::ReflectionLight<float>> lights = TwoLights<float>();
  lights.push_back(lights[1]);
  lights[2].position = V3<float>(3e25f, 0.0f, 4e25f); // l.l overflows float everywhere
  li::ReflectionLight<float> spot;
  spot.position = V3<float>(0.25f, -0.5f, 0.75f);
  lights.push_back(spot);
  lights.push_back(lights[0]); // 4: a distant light without r.v
  lights.push_back(lights[1]); // 5: a point light without r.v or n.l
  Field<float> aligned(n, lights, kAlign64);
  FillRandom(aligned, 12);
  aligned.points[3 * 700] = 0.25f; // point 700 is at light 3
  aligned.points[3 * 700 + 1] = -0.5f;
  aligned.points[3 * 700 + 2] = 0.75f;
  aligned.normals[3 * 1234 + 1] = std::numeric_limits<float>::quiet_NaN();
  Field<float> unaligned(n, lights, 1);
  unaligned.normals = aligned.normals;
  unaligned.points = aligned.points;
  for (Field<float>* f : { &aligned, &unaligned })
  {
    f->lights[4].rDotV = nullptr;
    f->lights[5].rDotV = nullptr;
    f->lights[5].nDotL = nullptr;
  }
  EXPECT_EQ(unaligned.Run(0, n), 1u);
  const std::vector<std::size_t> cuts = {
    0, 256, 1001, 2048, 2049, 4000, n
  }; // ranges of every alignment
  std::size_t invalid = 0;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
  {
    invalid += aligned.Run(cuts[c], cuts[c + 1]);
  }
  EXPECT_EQ(invalid, 1u);
  for (std::size_t k = 0; k < lights.size(); ++k)
  {
    EXPECT_EQ(std::memcmp(aligned.lights[k].reflection, unaligned.lights[k].reflection, 12 * n), 0)
      << "light " << k;
    if (aligned.lights[k].nDotL)
    {
      EXPECT_EQ(std::memcmp(aligned.lights[k].nDotL, unaligned.lights[k].nDotL, 4 * n), 0)
        << "light " << k;
    }
    if (aligned.lights[k].rDotV)
    {
      EXPECT_EQ(std::memcmp(aligned.lights[k].rDotV, unaligned.lights[k].rDotV, 4 * n), 0)
        << "light " << k;
    }
  }
  EXPECT_EQ(std::memcmp(aligned.scene.viewReflection, unaligned.scene.viewReflection, 12 * n), 0);
  // And both are right: the point at light 3 gets zero for it; light 2's
  // vector, normalized exactly, is (0.6, 0, 0.8) to float precision.
  EXPECT_EQ(aligned.R(3, 700), V3<float>(0.0f));
  const glm::dvec3 nn =
    glm::normalize(glm::dvec3(aligned.normals[15], aligned.normals[16], aligned.normals[17]));
  EXPECT_NEAR(aligned.lights[2].nDotL[5], glm::dot(nn, glm::dvec3(0.6, 0.0, 0.8)), 1e-6);
  EXPECT_TRUE(std::all_of(
    aligned.nDotL[5].begin(), aligned.nDotL[5].end(), [](float x) { return x == -7.0f; }))
    << "an output that is not requested was written";
}

TEST(ReflectionVectors, OnlyRequestedArraysAreWritten)
{
  const std::size_t n = 300;
  Field<float> f(n, TwoLights<float>());
  FillRandom(f, 9);
  f.lights[0].nDotL = nullptr;
  f.lights[1].reflection = nullptr;
  f.scene.viewReflection = nullptr;
  f.scene.invalid = nullptr;
  f.Run(0, n);
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(f.nDotL[0][i], -7.0f) << i;
    ASSERT_EQ(f.reflection[1][3 * i], -7.0f) << i;
    ASSERT_EQ(f.view[3 * i], -7.0f) << i;
    ASSERT_NE(f.reflection[0][3 * i], -7.0f) << i;
    ASSERT_NE(f.rDotV[1][i], -7.0f) << i;
  }
}
