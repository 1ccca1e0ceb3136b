// SPDX-License-Identifier: BSD-3-Clause
// The scalar factors of the Phong model.
#include "li/PhongTerms.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(ShadingPow, ZeroToTheZeroIsOne)
{
  EXPECT_EQ(li::ShadingPow(0.0, 0.0), 1.0);
  EXPECT_EQ(li::ShadingPow(-0.5, 0.0), 1.0);
  EXPECT_EQ(li::ShadingPow(0.0f, 0.0f), 1.0f);
}

TEST(ShadingPow, NegativeBasesGiveZeroNotNaN)
{
  EXPECT_EQ(li::ShadingPow(-0.5, 2.5), 0.0);
  EXPECT_EQ(li::ShadingPow(-1.0, 1e4), 0.0);
  EXPECT_EQ(li::ShadingPow(0.0, 1.0), 0.0);
}

TEST(PhongSpecular, ShininessOneAndTenThousand)
{
  EXPECT_DOUBLE_EQ(li::PhongSpecular(0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(li::PhongSpecular(0.5, 10.0), 1.0 / 1024.0);
  // 0.9999^10000 = exp(10000 ln(0.9999)) = exp(-1.000050003...) = 0.367861...
  EXPECT_NEAR(li::PhongSpecular(0.9999, 1e4), 0.36786104643297046, 1e-14);
  EXPECT_EQ(li::PhongSpecular(1.0, 1e4), 1.0);
  // Underflow is clean.
  EXPECT_EQ(li::PhongSpecular(0.5, 1e4), 0.0);
  EXPECT_EQ(li::PhongSpecular(0.5f, 1e6f), 0.0f);
}

TEST(LambertDiffuse, ClampsBackFacingCosines)
{
  EXPECT_EQ(li::LambertDiffuse(0.25), 0.25);
  EXPECT_EQ(li::LambertDiffuse(-0.25), 0.0);
}

TEST(Attenuation, QuadraticFalloff)
{
  // 1/(a + b q + c q^2) at q = 2 with (1, 0.5, 0.25): 1/(1 + 1 + 1).
  EXPECT_DOUBLE_EQ(li::Attenuation(glm::dvec3(1, 0.5, 0.25), 2.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(li::Attenuation(glm::dvec3(1, 0, 0), 123.0), 1.0);
  EXPECT_DOUBLE_EQ(li::Attenuation(glm::dvec3(0, 1, 0), 4.0), 0.25);
  EXPECT_DOUBLE_EQ(li::Attenuation(glm::dvec3(0, 0, 1), 4.0), 1.0 / 16.0);
  // q = 0 with a = 0 would divide by zero: 0, never Inf.
  EXPECT_EQ(li::Attenuation(glm::dvec3(0, 1, 1), 0.0), 0.0);
}

TEST(SpotFactor, InsideOnTheEdgeAndOutside)
{
  EXPECT_DOUBLE_EQ(li::SpotFactor(0.9, 0.6, 2.0), 0.81);
  EXPECT_DOUBLE_EQ(li::SpotFactor(0.6, 0.6, 2.0), 0.36); // on the edge: inside
  EXPECT_EQ(li::SpotFactor(0.5999999, 0.6, 2.0), 0.0);
  EXPECT_EQ(li::SpotFactor(0.9, 0.6, 0.0), 1.0); // exponent 0: a hard-edged cone
  EXPECT_EQ(li::SpotFactor(-0.9, 0.6, 0.0), 0.0);
}

TEST(Saturate, ClampsEachChannel)
{
  EXPECT_EQ(li::Saturate(glm::dvec3(-0.5, 0.5, 1.5)), glm::dvec3(0, 0.5, 1));
}
