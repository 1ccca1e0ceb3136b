// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PlaneNormal.h
 * @brief Normal of a plane, from its equation (Method I) or from three points
 * (Method II).
 */
#ifndef LI_PLANE_NORMAL_H
#define LI_PLANE_NORMAL_H

#include "li/Vector.h"

#include <limits>

namespace li
{

/**
 * Method I: the unit normal (a, b, c)/|(a, b, c)| of the plane ax+by+cz+d=0.
 * d does not move the normal but must be finite. a=b=c=0 is no plane:
 * Status::ZeroVector. NaN or Inf in any coefficient: Status::NonFinite.
 */
template<typename T>
inline NormalResult<T> PlaneNormal(T a, T b, T c, T d) noexcept
{
  if (!std::isfinite(d))
  {
    NormalResult<T> result;
    result.status = Status::NonFinite;
    return result;
  }
  return SafeNormalize(Vec3<T>(a, b, c));
}

/// Below this sine of the angle between the two shorter edges, three points
/// count as collinear (the cross product is then mostly rounding error).
constexpr double kCollinearSine = 1e-12;

/**
 * Method II: the unit normal of the plane through p0, p1, p2, oriented by the
 * point order (counter-clockwise seen from the side the normal points to):
 * n = (p1 - p0) x (p2 - p0) / |...|.
 *
 * Accurate where the textbook formula is not:
 * - edges are formed in double, so float points far from the origin lose
 *   nothing in the subtraction;
 * - the cross product uses the two shortest edges (those meeting at the vertex
 *   opposite the longest edge), the best-conditioned pair; cyclic order keeps
 *   the orientation;
 * - both edges are rescaled by exact powers of two, so triangles of size 1e-200
 *   or 1e200 neither underflow nor overflow.
 * Returns Status::Collinear when the points do not span a plane (including
 * repeated points) and Status::NonFinite for NaN/Inf coordinates.
 */
template<typename T>
inline NormalResult<T> PlaneNormal(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2) noexcept
{
  NormalResult<T> result;
  const glm::dvec3 q[3] = { glm::dvec3(p0), glm::dvec3(p1), glm::dvec3(p2) };
  // e[i] is the edge opposite vertex i: from q[i+1] to q[i+2].
  const glm::dvec3 e[3] = { q[2] - q[1], q[0] - q[2], q[1] - q[0] };
  if (!IsFinite(e[0]) || !IsFinite(e[1]) || !IsFinite(e[2]) || !IsFinite(q[0]) || !IsFinite(q[1]) ||
    !IsFinite(q[2]))
  {
    result.status = Status::NonFinite;
    return result;
  }
  const double m[3] = { MaxAbs(e[0]), MaxAbs(e[1]), MaxAbs(e[2]) };
  // The longest edge (by infinity norm, which is enough to pick a good pair).
  const int k = (m[0] >= m[1] && m[0] >= m[2]) ? 0 : (m[1] >= m[2] ? 1 : 2);
  // At vertex k the outgoing edges in cyclic order are q[k+1]-q[k] = e[k+2]
  // and q[k+2]-q[k] = -e[k+1]; their cross product equals the one at vertex 0.
  const glm::dvec3 a = e[(k + 2) % 3];
  const glm::dvec3 b = -e[(k + 1) % 3];
  const double ma = m[(k + 2) % 3];
  const double mb = m[(k + 1) % 3];
  if (ma == 0.0 || mb == 0.0)
  {
    result.status = Status::Collinear;
    return result;
  }
  const glm::dvec3 as = ScaleToUnitRange(a, ma);
  const glm::dvec3 bs = ScaleToUnitRange(b, mb);
  const glm::dvec3 c = glm::cross(as, bs);
  const double c2 = glm::dot(c, c);
  const double bound = kCollinearSine * kCollinearSine * glm::dot(as, as) * glm::dot(bs, bs);
  if (!(c2 > bound))
  {
    result.status = Status::Collinear;
    return result;
  }
  result.normal = Vec3<T>(c / std::sqrt(c2));
  return result;
}

} // namespace li

#endif
