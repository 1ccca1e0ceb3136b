// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImplicitNormal.h
 * @brief Normals of implicit surfaces f(p) = 0 from the gradient of f.
 */
#ifndef LI_IMPLICIT_NORMAL_H
#define LI_IMPLICIT_NORMAL_H

#include "li/Vector.h"

namespace li
{

/**
 * The unit normal grad f / |grad f| of an implicit surface, given the gradient
 * at the point. The normal points towards increasing f (outward for the usual
 * f < 0 inside). A zero gradient (a critical point: the surface has no normal
 * there) gives Status::ZeroVector; NaN/Inf gives Status::NonFinite.
 */
template<typename T>
inline NormalResult<T> ImplicitNormal(const Vec3<T>& gradient) noexcept
{
  return SafeNormalize(gradient);
}

/**
 * Sphere normal by the gradient of f(p) = |p - c|^2 - R^2:
 * n = (p - c)/|p - c|, outward. The difference is formed in double.
 * p at the centre gives Status::ZeroVector.
 */
template<typename T>
inline NormalResult<T> SphereNormal(const Vec3<T>& p, const Vec3<T>& center) noexcept
{
  const NormalResult<double> n = SafeNormalize(glm::dvec3(p) - glm::dvec3(center));
  return NormalResult<T>{ Vec3<T>(n.normal), n.status };
}

} // namespace li

#endif
