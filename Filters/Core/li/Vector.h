// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Vector.h
 * @brief Robust vector primitives: finiteness, normalization without overflow
 * or underflow.
 */
#ifndef LI_VECTOR_H
#define LI_VECTOR_H

#include "li/Types.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace li
{

template<typename T>
inline bool IsFinite(const Vec3<T>& v) noexcept
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Largest absolute component (the infinity norm).
template<typename T>
inline T MaxAbs(const Vec3<T>& v) noexcept
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

/// Multiplies v by a power of two that brings its largest component into
/// [0.5, 1). The scaling is exact, so direction is preserved to the last bit,
/// and squares of the components can neither overflow nor underflow.
template<typename T>
inline Vec3<T> ScaleToUnitRange(const Vec3<T>& v, T maxAbs) noexcept
{
  int exponent = 0;
  std::frexp(maxAbs, &exponent);
  return Vec3<T>(
    std::ldexp(v.x, -exponent), std::ldexp(v.y, -exponent), std::ldexp(v.z, -exponent));
}

/**
 * Unit vector along v. Works for any finite non-zero v, from denormals to
 * 1e308 (the length is taken after an exact power-of-two rescaling).
 * Returns Status::NonFinite for NaN/Inf input and Status::ZeroVector for zero.
 */
template<typename T>
inline NormalResult<T> SafeNormalize(const Vec3<T>& v) noexcept
{
  NormalResult<T> result;
  if (!IsFinite(v))
  {
    result.status = Status::NonFinite;
    return result;
  }
  const T m = MaxAbs(v);
  if (m == T(0))
  {
    result.status = Status::ZeroVector;
    return result;
  }
  // Where the squares can neither overflow nor leave the normal range, the
  // power-of-two rescaling changes no bit of the result (it commutes with
  // every rounding below), so skip its frexp/ldexp calls.
  constexpr T lo = std::is_same<T, float>::value ? T(0x1p-60) : T(0x1p-500);
  constexpr T hi = std::is_same<T, float>::value ? T(0x1p60) : T(0x1p500);
  if (m > lo && m < hi)
  {
    result.normal = v / std::sqrt(glm::dot(v, v));
    return result;
  }
  const Vec3<T> s = ScaleToUnitRange(v, m);
  result.normal = s / std::sqrt(glm::dot(s, s));
  return result;
}

} // namespace li

#endif
