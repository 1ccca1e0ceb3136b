// SPDX-License-Identifier: BSD-3-Clause
// r = 2(l.n)n - l, against hand values and glm::reflect.
#include "li/Reflect.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <random>

namespace
{
using glm::dvec3;
}

TEST(Reflect, LightAt45Degrees)
{
  const dvec3 n(0, 0, 1);
  const dvec3 l = glm::normalize(dvec3(1, 0, 1));
  const dvec3 r = li::Reflect(l, n);
  EXPECT_DOUBLE_EQ(r.x, -M_SQRT1_2);
  EXPECT_DOUBLE_EQ(r.y, 0.0);
  EXPECT_DOUBLE_EQ(r.z, M_SQRT1_2);
}

TEST(Reflect, NormalIncidenceAndGrazing)
{
  const dvec3 n(0, 1, 0);
  EXPECT_EQ(li::Reflect(n, n), n);                             // l = n: r = n
  EXPECT_EQ(li::Reflect(dvec3(1, 0, 0), n), dvec3(-1, 0, 0));  // grazing: r = -l
  EXPECT_EQ(li::Reflect(dvec3(0, -1, 0), n), dvec3(0, -1, 0)); // from behind: r = l mirrored = l
}

TEST(Reflect, IsMinusGlmReflectAndAnIsometry)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i)
  {
    const dvec3 n = glm::normalize(dvec3(u(rng), u(rng), u(rng)));
    const dvec3 l(u(rng), u(rng), u(rng));
    const dvec3 r = li::Reflect(l, n);
    const dvec3 g =
      -glm::reflect(l, n); // GLSL's reflect takes the incident vector towards the surface
    EXPECT_NEAR(glm::length(r - g), 0.0, 1e-15) << "i " << i;
    EXPECT_NEAR(glm::length(r), glm::length(l), 1e-15) << "i " << i;
    EXPECT_NEAR(glm::dot(r, n), glm::dot(l, n), 1e-15) << "i " << i;
    EXPECT_NEAR(glm::length(li::Reflect(r, n) - l), 0.0, 1e-14) << "i " << i;
    // r, l and n are coplanar.
    EXPECT_NEAR(glm::dot(glm::cross(l, n), r), 0.0, 1e-14) << "i " << i;
  }
}

TEST(Reflect, FloatVersion)
{
  const glm::vec3 r = li::Reflect(glm::vec3(0.6f, 0.0f, 0.8f), glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(r.x, -0.6f);
  EXPECT_FLOAT_EQ(r.z, 0.8f);
}
