// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Reflect.h
 * @brief The lecture's reflected vector r = 2(l.n)n - l.
 */
#ifndef LI_REFLECT_H
#define LI_REFLECT_H

#include "li/Types.h"

#include <glm/geometric.hpp>

namespace li
{

/**
 * Mirror image of l about the unit normal n: r = 2(l.n)n - l.
 * Both l and the result point away from the surface, so this is
 * -glm::reflect(l, n) (GLSL's reflect takes an incident vector pointing at the
 * surface). |r| = |l| when |n| = 1.
 */
template<typename T>
constexpr Vec3<T> Reflect(const Vec3<T>& l, const Vec3<T>& n) noexcept
{
  return T(2) * glm::dot(l, n) * n - l;
}

} // namespace li

#endif
