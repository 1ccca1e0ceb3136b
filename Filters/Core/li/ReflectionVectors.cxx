// SPDX-License-Identifier: BSD-3-Clause
#include "li/ReflectionVectors.h"

#include "li/Reflect.h"
#include "li/Vector.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/// With float outputs, when the CPU and the OS support AVX-512F, the output
/// loops stream 64-byte blocks (one whole cache line per store, which the
/// write-combining buffers flush at once), which beats 16-byte streaming
/// stores: fewer partial lines wait in the buffers. When the outputs are also
/// 64-byte aligned, LightTile16 evaluates each light in registers and streams the results
/// directly, without the scratch round trip, so the arithmetic overlaps the
/// stores. Both use the same IEEE operations in the same order as the
/// portable loops: the same bits.
#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__)) &&      \
  !defined(LI_NO_SIMD_CLONES)
#include <immintrin.h>
#define LI_AVX512_STORES 1
#endif

/// The tile loops are compiled three times on x86-64 Linux: for the baseline
/// ISA (SSE2, 4 float lanes), AVX2 (8) and AVX-512F (16), chosen at load time
/// by the CPU (GCC's function multiversioning, an ifunc): the library
/// runs on any x86-64 and uses the widest vectors the CPU has. The file is
/// compiled with -ffp-contract=off (no FMA in any clone) and every operation
/// is element-wise IEEE arithmetic (no reduction of values), so all clones
/// give bit-identical results.
/// Clang (14) cannot multiversion function templates: it builds the SSE2
/// version only, with the same results.
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__) &&       \
  !defined(LI_NO_SIMD_CLONES)
#define LI_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define LI_SIMD_CLONES
#endif

namespace li
{
namespace
{
/// Points per tile: the tile's positions, normals and eye vectors (9 arrays)
/// stay in the L1 cache while every light runs over them.
constexpr std::size_t kTile = 256;

/// x.x range in which x * (1 / sqrt(x.x)) is as good as li::SafeNormalize
/// (no overflow, no precision lost to underflow); outside it (zero, tiny,
/// huge, NaN, Inf) li::SafeNormalize decides.
template<typename T>
struct SafeRange
{
  static constexpr T lo = std::is_same<T, float>::value ? T(0x1p-100) : T(0x1p-900);
  static constexpr T hi = std::is_same<T, float>::value ? T(0x1p100) : T(0x1p900);
};

template<typename T>
inline bool InRange(T length2)
{
  return (length2 > SafeRange<T>::lo) & (length2 < SafeRange<T>::hi);
}

/// An integer as wide as T, so that flag reductions vectorize next to T.
template<typename T>
using Flag = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;

template<typename T>
struct Tile
{
  alignas(64) T px[kTile];
  alignas(64) T py[kTile];
  alignas(64) T pz[kTile];
  alignas(64) T nx[kTile]; ///< unit normal, 0 where the point is invalid
  alignas(64) T ny[kTile];
  alignas(64) T nz[kTile];
  alignas(64) T vx[kTile]; ///< unit eye vector, 0 where there is none
  alignas(64) T vy[kTile];
  alignas(64) T vz[kTile];
  alignas(64) T ok[kTile]; ///< 1: valid normal and point, else 0
};

/// The outputs of one light over a tile, gathered in the L1 cache and then
/// written to the output arrays by Interleave and Copy. Arithmetic loops
/// with stride-3 stores do not vectorize with SSE2, and the output arrays
/// are written with streaming stores (see Copy).
template<typename T>
struct LightScratch
{
  alignas(64) T rx[kTile]; ///< r = Reflect(l, n)
  alignas(64) T ry[kTile];
  alignas(64) T rz[kTile];
  alignas(64) T nDotL[kTile];
  alignas(64) T rDotV[kTile];
};

#if defined(__SSE2__)
/// *a = x with a non-temporal store, for the unaligned ends of a tile: a
/// regular store there would pull the line into the cache (read for
/// ownership) and mix with the streaming stores to the same line, which
/// makes the whole pass several times slower.
inline void StreamScalar(float* a, float x)
{
  int bits;
  std::memcpy(&bits, &x, sizeof bits);
  _mm_stream_si32(reinterpret_cast<int*>(a), bits);
}
#if defined(LI_AVX512_STORES)
/// True when the CPU and the OS support AVX-512F (checked once).
bool HasAvx512()
{
  static const bool has = []
  {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return has;
}

inline bool Aligned64(const void* p)
{
  return (reinterpret_cast<std::uintptr_t>(p) & 63) == 0;
}

/// Element k of the 48 floats x[0..15] y[0..15] z[0..15] taken at index
/// idx (k < 16: x, k < 32: y, else z).
__attribute__((target("avx512f"))) inline __m512 Gather48(__m512 x, __m512 y, __m512 z, __m512i idx)
{
  const __m512 xy = _mm512_permutex2var_ps(x, idx, y);
  const __m512 zz = _mm512_permutex2var_ps(z, idx, z); // z[idx mod 16]
  const __mmask16 fromZ = _mm512_cmpge_epi32_mask(idx, _mm512_set1_epi32(32));
  return _mm512_mask_blend_ps(fromZ, xy, zz);
}

/// a[0..47] = x0 y0 z0 x1 y1 z1 ... x15 y15 z15: three 64-byte streaming
/// stores; a must be 64-byte aligned.
__attribute__((target("avx512f"))) inline void StreamXyz16(float* a, __m512 x, __m512 y, __m512 z)
{
  // Source index of each output float: x0 y0 z0 x1 y1 z1 ...
  const __m512i i0 = _mm512_setr_epi32(0, 16, 32, 1, 17, 33, 2, 18, 34, 3, 19, 35, 4, 20, 36, 5);
  const __m512i i1 = _mm512_setr_epi32(21, 37, 6, 22, 38, 7, 23, 39, 8, 24, 40, 9, 25, 41, 10, 26);
  const __m512i i2 =
    _mm512_setr_epi32(42, 11, 27, 43, 12, 28, 44, 13, 29, 45, 14, 30, 46, 15, 31, 47);
  _mm512_stream_ps(a, Gather48(x, y, z, i0));
  _mm512_stream_ps(a + 16, Gather48(x, y, z, i1));
  _mm512_stream_ps(a + 32, Gather48(x, y, z, i2));
}

/// Interleave's blocks of 16 points from j while they fit in m; a + 3j must
/// be 64-byte aligned. Advances j.
__attribute__((target("avx512f"))) void Interleave16(const float* x,
  const float* y,
  const float* z,
  std::size_t m,
  float* a,
  std::size_t& j)
{
  for (; j + 16 <= m; j += 16)
  {
    StreamXyz16(a + 3 * j, _mm512_loadu_ps(x + j), _mm512_loadu_ps(y + j), _mm512_loadu_ps(z + j));
  }
}

/// Copy's blocks of 16 floats (one 64-byte streaming store) from j while they
/// fit in m; a + j must be 64-byte aligned. Advances j.
__attribute__((target("avx512f"))) void Copy16(const float* x,
  std::size_t m,
  float* a,
  std::size_t& j)
{
  for (; j + 16 <= m; j += 16)
  {
    _mm512_stream_ps(a + j, _mm512_loadu_ps(x + j));
  }
}
#endif

/// a[3j..3j+11] = x, y, z of points j..j+3, one 16-byte streaming store per
/// 4 floats; a + 3j must be 16-byte aligned.
inline void Interleave4(const float* x, const float* y, const float* z, std::size_t j, float* a)
{
  const __m128 vx = _mm_loadu_ps(x + j);
  const __m128 vy = _mm_loadu_ps(y + j);
  const __m128 vz = _mm_loadu_ps(z + j);
  const __m128 xy01 = _mm_unpacklo_ps(vx, vy);                           // x0 y0 x1 y1
  const __m128 xy23 = _mm_unpackhi_ps(vx, vy);                           // x2 y2 x3 y3
  const __m128 z0x1 = _mm_shuffle_ps(vz, xy01, _MM_SHUFFLE(2, 2, 0, 0)); // z0 z0 x1 x1
  const __m128 y1z1 = _mm_shuffle_ps(xy01, vz, _MM_SHUFFLE(1, 1, 3, 3)); // y1 y1 z1 z1
  const __m128 z2x3 = _mm_shuffle_ps(vz, xy23, _MM_SHUFFLE(3, 2, 2, 2)); // z2 z2 x3 y3
  const __m128 y3z3 = _mm_shuffle_ps(xy23, vz, _MM_SHUFFLE(3, 3, 3, 3)); // y3 y3 z3 z3
  _mm_stream_ps(a + 3 * j, _mm_shuffle_ps(xy01, z0x1, _MM_SHUFFLE(2, 0, 1, 0)));
  _mm_stream_ps(a + 3 * j + 4, _mm_shuffle_ps(y1z1, xy23, _MM_SHUFFLE(1, 0, 2, 0)));
  _mm_stream_ps(a + 3 * j + 8, _mm_shuffle_ps(z2x3, y3z3, _MM_SHUFFLE(2, 0, 2, 0)));
}
#endif

/**
 * a[3j], a[3j+1], a[3j+2] = x[j], y[j], z[j] for j < m. Only moves data (no
 * rounding). For float with SSE2, 4 points (12 floats) at a time are
 * shuffled together and written with non-temporal (streaming) stores: the
 * output arrays are far larger than the caches and are not read back here,
 * so streaming saves the read-for-ownership of every written cache line,
 * which would otherwise double the memory traffic; with AVX-512F, 16 points
 * (three whole cache lines)
 * at a time. ReflectionVectors ends with a store fence.
 */
template<typename T, typename OutT>
inline void Interleave(const T* x, const T* y, const T* z, std::size_t m, OutT* a)
{
#if defined(__SSE2__)
  if constexpr (std::is_same<T, float>::value && std::is_same<OutT, float>::value)
  {
    if ((reinterpret_cast<std::uintptr_t>(a) & 3) == 0)
    {
      std::size_t j = 0;
      // Streamed one by one until a + 3j is 16-byte aligned (at most 3 points).
      for (; j < m && (reinterpret_cast<std::uintptr_t>(a + 3 * j) & 15) != 0; ++j)
      {
        StreamScalar(a + 3 * j, x[j]);
        StreamScalar(a + 3 * j + 1, y[j]);
        StreamScalar(a + 3 * j + 2, z[j]);
      }
#if defined(LI_AVX512_STORES)
      if (HasAvx512())
      {
        // 16-byte blocks until a + 3j is 64-byte aligned, then whole lines.
        for (; j + 4 <= m && !Aligned64(a + 3 * j); j += 4)
        {
          Interleave4(x, y, z, j, a);
        }
        Interleave16(x, y, z, m, a, j);
      }
#endif
      for (; j + 4 <= m; j += 4)
      {
        Interleave4(x, y, z, j, a);
      }
      for (; j < m; ++j)
      {
        StreamScalar(a + 3 * j, x[j]);
        StreamScalar(a + 3 * j + 1, y[j]);
        StreamScalar(a + 3 * j + 2, z[j]);
      }
      return;
    }
  }
#endif
  for (std::size_t j = 0; j < m; ++j)
  {
    a[3 * j] = static_cast<OutT>(x[j]);
    a[3 * j + 1] = static_cast<OutT>(y[j]);
    a[3 * j + 2] = static_cast<OutT>(z[j]);
  }
}

/// a[j] = x[j] for j < m; streaming stores for float with SSE2 (see Interleave).
template<typename T, typename OutT>
inline void Copy(const T* x, std::size_t m, OutT* a)
{
#if defined(__SSE2__)
  if constexpr (std::is_same<T, float>::value && std::is_same<OutT, float>::value)
  {
    if ((reinterpret_cast<std::uintptr_t>(a) & 3) == 0)
    {
      std::size_t j = 0;
      for (; j < m && (reinterpret_cast<std::uintptr_t>(a + j) & 15) != 0; ++j)
      {
        StreamScalar(a + j, x[j]);
      }
#if defined(LI_AVX512_STORES)
      if (HasAvx512())
      {
        for (; j + 4 <= m && !Aligned64(a + j); j += 4)
        {
          _mm_stream_ps(a + j, _mm_loadu_ps(x + j));
        }
        Copy16(x, m, a, j);
      }
#endif
      for (; j + 4 <= m; j += 4)
      {
        _mm_stream_ps(a + j, _mm_loadu_ps(x + j));
      }
      for (; j < m; ++j)
      {
        StreamScalar(a + j, x[j]);
      }
      return;
    }
  }
#endif
  for (std::size_t j = 0; j < m; ++j)
  {
    a[j] = static_cast<OutT>(x[j]);
  }
}

/// One light at tile slot j from its unit (or zero) l: r, n.l and r.v into
/// the scratch; zero l gives zero outputs. Shared by the vector loops and the
/// scalar fix-ups, so that both round the same way.
template<bool WV, typename T>
inline void EvaluateLight(const Tile<T>& t, LightScratch<T>& o, std::size_t j, T lx, T ly, T lz)
{
  const T d = lx * t.nx[j] + ly * t.ny[j] + lz * t.nz[j];
  const T s = T(2) * d; // Reflect: r = 2(l.n)n - l
  const T rx = s * t.nx[j] - lx;
  const T ry = s * t.ny[j] - ly;
  const T rz = s * t.nz[j] - lz;
  o.rx[j] = rx;
  o.ry[j] = ry;
  o.rz[j] = rz;
  o.nDotL[j] = d;
  if constexpr (WV)
  {
    o.rDotV[j] = rx * t.vx[j] + ry * t.vy[j] + rz * t.vz[j];
  }
}

/// u = the unit vector from tile point j to q as x * (1 / sqrt(x.x)), zero
/// where the point is invalid; where the point is valid but x.x is out of
/// SafeRange, u is zero too and `redo` gets a bit set: the caller then redoes
/// those points with li::SafeNormalize.
template<typename T>
inline void
UnitToward(const Vec3<T>& q, const Tile<T>& t, std::size_t j, T& ux, T& uy, T& uz, Flag<T>& redo)
{
  const T dx = q.x - t.px[j];
  const T dy = q.y - t.py[j];
  const T dz = q.z - t.pz[j];
  const T length2 = dx * dx + dy * dy + dz * dz;
  const T inv = T(1) / std::sqrt(length2);
  const bool inRange = InRange(length2);
  const bool good = inRange & (t.ok[j] != T(0));
  redo |= static_cast<Flag<T>>(!inRange & (t.ok[j] != T(0)));
  // Computed unconditionally, then selected: a conditional division or
  // product would not be if-converted (-ftrapping-math) and not vectorize.
  ux = good ? dx * inv : T(0);
  uy = good ? dy * inv : T(0);
  uz = good ? dz * inv : T(0);
}

/// A point or spot light at tile slots [j0, j1) into the scratch: l = the
/// unit vector from the point to the light (zero where the point is invalid
/// or at the light).
template<bool WV, typename T, typename OutT>
inline void PositionalLight(const ReflectionLight<T, OutT>& light,
  const Tile<T>& t,
  LightScratch<T>& o,
  std::size_t j0,
  std::size_t j1)
{
  const Vec3<T> q = light.position;
  Flag<T> redo = 0;
  for (std::size_t j = j0; j < j1; ++j)
  {
    T ux, uy, uz;
    UnitToward(q, t, j, ux, uy, uz, redo);
    EvaluateLight<WV>(t, o, j, ux, uy, uz);
  }
  if (redo)
  {
    for (std::size_t j = j0; j < j1; ++j)
    {
      const Vec3<T> d = q - Vec3<T>(t.px[j], t.py[j], t.pz[j]);
      if (t.ok[j] != T(0) && !InRange(glm::dot(d, d)))
      {
        const NormalResult<T> l = SafeNormalize(d); // zero when d is zero or not finite
        EvaluateLight<WV>(t, o, j, l.normal.x, l.normal.y, l.normal.z);
      }
    }
  }
}

#if defined(LI_AVX512_STORES)
/**
 * LightTile for float outputs in AVX-512F, 16 points per block, every output
 * streamed from registers (no scratch round trip, so the arithmetic overlaps
 * the stores): the same operations in the same order as EvaluateLight and
 * PositionalLight, hence the same bits. A block in which a point light's
 * vector is out of SafeRange (at the light, tiny, huge or not finite) goes
 * through PositionalLight instead. Writes nothing and returns false unless m
 * is a multiple of 16 and every output of the light is 64-byte aligned at t0
 * (vtkReflectionVectors allocates its arrays so).
 */
template<bool WV>
__attribute__((target("avx512f"))) bool LightTile16(const ReflectionLight<float, float>& light,
  const Tile<float>& t,
  std::size_t t0,
  std::size_t m)
{
  float* r = light.reflection ? light.reflection + 3 * t0 : nullptr;
  float* nDotL = light.nDotL ? light.nDotL + t0 : nullptr;
  float* rDotV = WV && light.rDotV ? light.rDotV + t0 : nullptr;
  if (m % 16 != 0 || (r && !Aligned64(r)) || (nDotL && !Aligned64(nDotL)) ||
    (rDotV && !Aligned64(rDotV)))
  {
    return false;
  }
  const __m512 zero = _mm512_setzero_ps();
  const __m512 two = _mm512_set1_ps(2.0f);
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 lo = _mm512_set1_ps(SafeRange<float>::lo);
  const __m512 hi = _mm512_set1_ps(SafeRange<float>::hi);
  const __m512 qx = _mm512_set1_ps(light.distant ? light.toLight.x : light.position.x);
  const __m512 qy = _mm512_set1_ps(light.distant ? light.toLight.y : light.position.y);
  const __m512 qz = _mm512_set1_ps(light.distant ? light.toLight.z : light.position.z);
  LightScratch<float> o; // blocks that need PositionalLight's exact normalization
  for (std::size_t j = 0; j < m; j += 16)
  {
    const __m512 ok = _mm512_load_ps(t.ok + j);
    __m512 lx = zero, ly = zero, lz = zero;
    bool exact = false; // a vector out of SafeRange: the block goes through PositionalLight
    if (light.distant)
    {
      lx = _mm512_mul_ps(qx, ok);
      ly = _mm512_mul_ps(qy, ok);
      lz = _mm512_mul_ps(qz, ok);
    }
    else
    {
      const __m512 dx = _mm512_sub_ps(qx, _mm512_load_ps(t.px + j));
      const __m512 dy = _mm512_sub_ps(qy, _mm512_load_ps(t.py + j));
      const __m512 dz = _mm512_sub_ps(qz, _mm512_load_ps(t.pz + j));
      const __m512 length2 = _mm512_add_ps(
        _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
      const __mmask16 inRange =
        _mm512_cmp_ps_mask(length2, lo, _CMP_GT_OQ) & _mm512_cmp_ps_mask(length2, hi, _CMP_LT_OQ);
      const __mmask16 valid = _mm512_cmp_ps_mask(ok, zero, _CMP_NEQ_OQ);
      exact = (valid & ~inRange) != 0;
      // maskz with all lanes set is _mm512_sqrt_ps; GCC 12 warns (-Wmaybe-uninitialized)
      // about the undefined vector inside _mm512_sqrt_ps.
      const __m512 inv = _mm512_div_ps(one, _mm512_maskz_sqrt_ps(__mmask16(0xFFFF), length2));
      const __mmask16 good = valid & inRange;
      lx = _mm512_maskz_mov_ps(good, _mm512_mul_ps(dx, inv));
      ly = _mm512_maskz_mov_ps(good, _mm512_mul_ps(dy, inv));
      lz = _mm512_maskz_mov_ps(good, _mm512_mul_ps(dz, inv));
    }
    __m512 rx, ry, rz, d, rv = zero;
    if (exact)
    {
      PositionalLight<WV>(light, t, o, j, j + 16);
      rx = _mm512_load_ps(o.rx + j);
      ry = _mm512_load_ps(o.ry + j);
      rz = _mm512_load_ps(o.rz + j);
      d = _mm512_load_ps(o.nDotL + j);
      if (rDotV)
      {
        rv = _mm512_load_ps(o.rDotV + j);
      }
    }
    else
    {
      const __m512 nx = _mm512_load_ps(t.nx + j);
      const __m512 ny = _mm512_load_ps(t.ny + j);
      const __m512 nz = _mm512_load_ps(t.nz + j);
      d = _mm512_add_ps(
        _mm512_add_ps(_mm512_mul_ps(lx, nx), _mm512_mul_ps(ly, ny)), _mm512_mul_ps(lz, nz));
      const __m512 s = _mm512_mul_ps(two, d); // Reflect: r = 2(l.n)n - l
      rx = _mm512_sub_ps(_mm512_mul_ps(s, nx), lx);
      ry = _mm512_sub_ps(_mm512_mul_ps(s, ny), ly);
      rz = _mm512_sub_ps(_mm512_mul_ps(s, nz), lz);
      if (rDotV)
      {
        rv = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(rx, _mm512_load_ps(t.vx + j)),
                             _mm512_mul_ps(ry, _mm512_load_ps(t.vy + j))),
          _mm512_mul_ps(rz, _mm512_load_ps(t.vz + j)));
      }
    }
    if (r)
    {
      StreamXyz16(r + 3 * j, rx, ry, rz);
    }
    if (nDotL)
    {
      _mm512_stream_ps(nDotL + j, d);
    }
    if (rDotV)
    {
      _mm512_stream_ps(rDotV + j, rv);
    }
  }
  return true;
}
#endif

/// One light over a tile of m points starting at point t0; WV: with r.v.
template<bool WV, typename T, typename OutT>
LI_SIMD_CLONES void LightTile(const ReflectionLight<T, OutT>& light,
  const Tile<T>& t,
  std::size_t t0,
  std::size_t m)
{
#if defined(LI_AVX512_STORES)
  if constexpr (std::is_same<T, float>::value && std::is_same<OutT, float>::value)
  {
    if (HasAvx512() && LightTile16<WV>(light, t, t0, m))
    {
      return;
    }
  }
#endif
  LightScratch<T> o;
  if (light.distant)
  {
    const Vec3<T> l = light.toLight;
    for (std::size_t j = 0; j < m; ++j)
    {
      EvaluateLight<WV>(t, o, j, l.x * t.ok[j], l.y * t.ok[j], l.z * t.ok[j]);
    }
  }
  else
  {
    PositionalLight<WV>(light, t, o, 0, m);
  }
  if (light.reflection)
  {
    Interleave(o.rx, o.ry, o.rz, m, light.reflection + 3 * t0);
  }
  if (light.nDotL)
  {
    Copy(o.nDotL, m, light.nDotL + t0);
  }
  if (WV && light.rDotV)
  {
    Copy(o.rDotV, m, light.rDotV + t0);
  }
}

/// Positions and unit normals of the tile; ok = 0 where the normal is zero or
/// not finite or the position is not finite. Returns the invalid count.
template<typename T, typename NormalT, typename PointT>
LI_SIMD_CLONES std::size_t LoadTile(const NormalT* normals,
  const PointT* points,
  std::size_t t0,
  std::size_t m,
  Tile<T>& t)
{
  const NormalT* n = normals + 3 * t0;
  const PointT* p = points + 3 * t0;
  for (std::size_t j = 0; j < m; ++j)
  {
    t.px[j] = static_cast<T>(p[3 * j]);
    t.py[j] = static_cast<T>(p[3 * j + 1]);
    t.pz[j] = static_cast<T>(p[3 * j + 2]);
    t.nx[j] = static_cast<T>(n[3 * j]);
    t.ny[j] = static_cast<T>(n[3 * j + 1]);
    t.nz[j] = static_cast<T>(n[3 * j + 2]);
  }
  Flag<T> redo = 0;
  for (std::size_t j = 0; j < m; ++j)
  {
    // 0 * x is 0 for finite x and NaN for NaN or Inf.
    const bool pointFinite = T(0) * t.px[j] + T(0) * t.py[j] + T(0) * t.pz[j] == T(0);
    const T length2 = t.nx[j] * t.nx[j] + t.ny[j] * t.ny[j] + t.nz[j] * t.nz[j];
    const T inv = T(1) / std::sqrt(length2);
    const bool inRange = InRange(length2);
    const bool good = inRange & pointFinite;
    redo |= static_cast<Flag<T>>(!inRange & pointFinite);
    const T ux = t.nx[j] * inv;
    const T uy = t.ny[j] * inv;
    const T uz = t.nz[j] * inv;
    t.nx[j] = good ? ux : T(0);
    t.ny[j] = good ? uy : T(0);
    t.nz[j] = good ? uz : T(0);
    t.ok[j] = good ? T(1) : T(0);
  }
  if (redo)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      const Vec3<T> p3(t.px[j], t.py[j], t.pz[j]);
      const Vec3<T> n3(
        static_cast<T>(n[3 * j]), static_cast<T>(n[3 * j + 1]), static_cast<T>(n[3 * j + 2]));
      if (t.ok[j] == T(0) && IsFinite(p3) && !InRange(glm::dot(n3, n3)))
      {
        const NormalResult<T> r = SafeNormalize(n3);
        t.nx[j] = r.normal.x;
        t.ny[j] = r.normal.y;
        t.nz[j] = r.normal.z;
        t.ok[j] = r.Ok() ? T(1) : T(0);
      }
    }
  }
  std::size_t invalid = 0;
  for (std::size_t j = 0; j < m; ++j)
  {
    invalid += t.ok[j] != T(0) ? 0 : 1;
  }
  return invalid;
}

/// Unit eye vectors of the tile (zero where the point is invalid or at the eye).
template<typename T, typename OutT>
LI_SIMD_CLONES void EyeTile(const ReflectionScene<T, OutT>& scene, std::size_t m, Tile<T>& t)
{
  if (scene.parallel)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      t.vx[j] = scene.toEye.x * t.ok[j];
      t.vy[j] = scene.toEye.y * t.ok[j];
      t.vz[j] = scene.toEye.z * t.ok[j];
    }
    return;
  }
  const Vec3<T> e = scene.eye;
  Flag<T> redo = 0;
  for (std::size_t j = 0; j < m; ++j)
  {
    UnitToward(e, t, j, t.vx[j], t.vy[j], t.vz[j], redo);
  }
  if (redo)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      const Vec3<T> d = e - Vec3<T>(t.px[j], t.py[j], t.pz[j]);
      if (t.ok[j] != T(0) && !InRange(glm::dot(d, d)))
      {
        const NormalResult<T> v = SafeNormalize(d);
        t.vx[j] = v.normal.x;
        t.vy[j] = v.normal.y;
        t.vz[j] = v.normal.z;
      }
    }
  }
}

/// Reflect(v, n) over a tile (zero where v or n is zero).
template<typename T, typename OutT>
LI_SIMD_CLONES void ViewTile(const Tile<T>& t, std::size_t m, OutT* a)
{
  LightScratch<T> o;
  for (std::size_t j = 0; j < m; ++j)
  {
    const T d = t.vx[j] * t.nx[j] + t.vy[j] * t.ny[j] + t.vz[j] * t.nz[j];
    const T s = T(2) * d; // Reflect: r = 2(v.n)n - v
    o.rx[j] = s * t.nx[j] - t.vx[j];
    o.ry[j] = s * t.ny[j] - t.vy[j];
    o.rz[j] = s * t.nz[j] - t.vz[j];
  }
  Interleave(o.rx, o.ry, o.rz, m, a);
}
} // namespace

template<typename T, typename NormalT, typename PointT, typename OutT>
std::size_t ReflectionVectors(const NormalT* normals,
  const PointT* points,
  std::size_t begin,
  std::size_t end,
  const ReflectionScene<T, OutT>& scene)
{
  bool anyRdotV = false;
  for (std::size_t k = 0; k < scene.numberOfLights; ++k)
  {
    anyRdotV = anyRdotV || scene.lights[k].rDotV;
  }
  const bool needV = scene.viewReflection || anyRdotV;
  Tile<T> t;
  std::size_t invalid = 0;
  // Tiles on the global grid of multiples of kTile (the first and last of a
  // range may be shorter), so that every tile's outputs start at the same
  // alignment for any split of the points into ranges.
  for (std::size_t t0 = begin, t1; t0 < end; t0 = t1)
  {
    t1 = std::min(end, (t0 / kTile + 1) * kTile);
    const std::size_t m = t1 - t0;
    invalid += LoadTile(normals, points, t0, m, t);
    if (scene.invalid)
    {
      for (std::size_t j = 0; j < m; ++j)
      {
        scene.invalid[t0 + j] = t.ok[j] != T(0) ? 0 : 1;
      }
    }
    if (needV)
    {
      EyeTile(scene, m, t);
    }
    if (scene.viewReflection)
    {
      ViewTile(t, m, scene.viewReflection + 3 * t0);
    }
    for (std::size_t k = 0; k < scene.numberOfLights; ++k)
    {
      const ReflectionLight<T, OutT>& light = scene.lights[k];
      if (light.reflection || light.nDotL || (light.rDotV && needV))
      {
        if (light.rDotV && needV)
        {
          LightTile<true>(light, t, t0, m);
        }
        else
        {
          LightTile<false>(light, t, t0, m);
        }
      }
    }
  }
#if defined(__SSE2__)
  _mm_sfence(); // order the streaming stores before the caller reads the outputs
#endif
  return invalid;
}

#define LI_REFLECTION_VECTORS(T, N, P, O)                                                          \
  template std::size_t ReflectionVectors<T, N, P, O>(                                              \
    const N*, const P*, std::size_t, std::size_t, const ReflectionScene<T, O>&)
LI_REFLECTION_VECTORS(float, float, float, float);
LI_REFLECTION_VECTORS(double, float, float, float);
LI_REFLECTION_VECTORS(double, float, double, float);
LI_REFLECTION_VECTORS(double, double, float, float);
LI_REFLECTION_VECTORS(double, double, double, float);
LI_REFLECTION_VECTORS(double, float, float, double);
LI_REFLECTION_VECTORS(double, float, double, double);
LI_REFLECTION_VECTORS(double, double, float, double);
LI_REFLECTION_VECTORS(double, double, double, double);
#undef LI_REFLECTION_VECTORS

} // namespace li
