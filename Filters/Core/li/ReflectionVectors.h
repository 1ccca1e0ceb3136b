// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReflectionVectors.h
 * @brief The reflection pass over many points: per point and light, the unit
 * light vector l, cos theta = n.l, the reflected vector r = Reflect(l, n) and
 * cos phi = r.v, and the reflected eye vector Reflect(v, n).
 *
 * This is the CPU twin of the per-fragment work of the Phong shader (GLSL
 * `reflect`, see li/Reflect.h), evaluated for a whole point field: the VTK
 * filter vtkReflectionVectors is a thin adapter over it.
 */
#ifndef LI_REFLECTION_VECTORS_H
#define LI_REFLECTION_VECTORS_H

#include "li/Types.h"

#include <cstddef>
#include <cstdint>

namespace li
{

/// One light of the reflection pass and the arrays it writes (each may be
/// null: not computed). Arrays are indexed by point: `reflection` holds 3
/// values per point (x, y, z interleaved), `nDotL` and `rDotV` one.
template<typename T, typename OutT = T>
struct ReflectionLight
{
  bool distant = false;       ///< true: l = toLight everywhere; false: l = |position - p|
  Vec3<T> position{ T(0) };   ///< point and spot lights
  Vec3<T> toLight{ T(0) };    ///< distant lights: the unit vector to the light
  OutT* reflection = nullptr; ///< r = 2(l.n)n - l, unit
  OutT* nDotL = nullptr;      ///< cos theta = n.l, signed
  OutT* rDotV = nullptr;      ///< cos phi = r.v, signed
};

/// The viewer and the light-independent outputs of the reflection pass.
template<typename T, typename OutT = T>
struct ReflectionScene
{
  const ReflectionLight<T, OutT>* lights = nullptr;
  std::size_t numberOfLights = 0;
  bool parallel = false;             ///< true: v = toEye everywhere; false: v = |eye - p|
  Vec3<T> eye{ T(0), T(0), T(1) };   ///< perspective: the eye position
  Vec3<T> toEye{ T(0), T(0), T(1) }; ///< parallel projection: the unit vector to the eye
  OutT* viewReflection = nullptr;    ///< Reflect(v, n), 3 per point, or null
  std::uint8_t* invalid = nullptr;   ///< 1 where the normal or point is unusable, or null
};

/**
 * Evaluates the reflection pass for the points [begin, end) of the arrays
 * `normals` and `points` (3 interleaved values per point) and writes the
 * requested outputs of `scene` at the same indices. Returns the number of
 * points in the range whose normal is zero or not finite or whose coordinates
 * are not finite: their outputs are all zero (never NaN), and scene.invalid
 * is 1 there. Where l or v does not exist (the point is at the light or the
 * eye, or too far away for T), the outputs that need it are zero.
 *
 * The computation is in T; normals and points are converted to T first.
 * Points are processed in tiles of 256 whose loops the compiler vectorizes
 * (SSE2 is enough; on x86-64 Linux AVX2 and AVX-512F clones are picked at
 * load time when the CPU has them, with identical results); the unit vectors
 * are x * (1 / sqrt(x.x)) while x.x is well inside T's range, and
 * li::SafeNormalize otherwise. Every point's result depends only on that
 * point's inputs, so it is bit-identical for any split of the points into
 * ranges (threads), any order of calls and any of the clones. Float outputs
 * are written with streaming (non-temporal) stores, followed by a store
 * fence before returning: they are not left in the caches. On CPUs with
 * AVX-512F, float outputs that start on a 64-byte boundary are fastest: each
 * light is then evaluated in registers and streamed a whole cache line per
 * store (the same bits as any other path).
 *
 * Instantiated for T = float (float inputs and outputs) and T = double (any
 * mix of float and double inputs and outputs).
 */
template<typename T, typename NormalT, typename PointT, typename OutT>
std::size_t ReflectionVectors(const NormalT* normals,
  const PointT* points,
  std::size_t begin,
  std::size_t end,
  const ReflectionScene<T, OutT>& scene);

} // namespace li

#endif
