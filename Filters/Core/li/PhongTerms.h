// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongTerms.h
 * @brief The scalar factors of the Phong model, one pure function each.
 *
 * The GLSL of the Phong mapper defines functions of the same names and
 * semantics; this file is their CPU reference.
 */
#ifndef LI_PHONG_TERMS_H
#define LI_PHONG_TERMS_H

#include "li/Types.h"

#include <algorithm>
#include <cmath>

namespace li
{

/**
 * base^exponent for shading: x^0 = 1 for every base (so pow(0, 0) = 1, the
 * limit of x^e as e -> 0), and a base <= 0 with a positive exponent gives 0
 * (cosines are clamped before the power, never NaN from a negative base).
 * Large exponents underflow cleanly to 0.
 */
template<typename T>
inline T ShadingPow(T base, T exponent) noexcept
{
  if (exponent == T(0))
  {
    return T(1);
  }
  return base > T(0) ? std::pow(base, exponent) : T(0);
}

/// Lambert's cosine max(0, n.l).
template<typename T>
constexpr T LambertDiffuse(T nDotL) noexcept
{
  return std::max(T(0), nDotL);
}

/// Phong's specular factor max(0, r.v)^alpha (see ShadingPow for alpha = 0).
template<typename T>
inline T PhongSpecular(T rDotV, T shininess) noexcept
{
  return ShadingPow(rDotV, shininess);
}

/// Blinn's specular factor max(0, n.h)^alpha, h = (l + v)/|l + v|.
template<typename T>
inline T BlinnPhongSpecular(T nDotH, T shininess) noexcept
{
  return ShadingPow(nDotH, shininess);
}

/**
 * Distance attenuation 1/(a + b q + c q^2) of a point or spot light at
 * distance q. Coefficients are validated elsewhere (non-negative, not all
 * zero); a denominator that is not positive (q = 0 with a = 0) gives 0, never
 * Inf.
 */
template<typename T>
inline T Attenuation(const Vec3<T>& abc, T q) noexcept
{
  const T denominator = abc.x + q * (abc.y + q * abc.z);
  return denominator > T(0) ? T(1) / denominator : T(0);
}

/**
 * Spot light factor: cos(angle)^exponent inside the cone, 0 outside.
 * cosAngle is the cosine between the spot axis and the direction from the
 * light to the surface point; a point exactly on the cone edge
 * (cosAngle == cosCutoff) is inside.
 */
template<typename T>
inline T SpotFactor(T cosAngle, T cosCutoff, T exponent) noexcept
{
  return cosAngle >= cosCutoff ? ShadingPow(cosAngle, exponent) : T(0);
}

/// Clamps each channel to [0, 1].
template<typename T>
inline Vec3<T> Saturate(const Vec3<T>& c) noexcept
{
  return Vec3<T>(
    std::clamp(c.x, T(0), T(1)), std::clamp(c.y, T(0), T(1)), std::clamp(c.z, T(0), T(1)));
}

} // namespace li

#endif
