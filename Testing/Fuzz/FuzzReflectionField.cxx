// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the core reflection pass li::ReflectionVectors (float
// and double) on normals, points, lights and an eye decoded from the input,
// extreme values included. Checks: every output finite; reflections unit or
// (0, 0, 0); cosines in [-1, 1]; invalid points (zero or non-finite normal,
// non-finite point) have all-zero outputs and are counted exactly; and a
// second evaluation split into two ranges at a decoded point, into outputs
// that are misaligned where the first's start on 64-byte boundaries, gives
// the same bits (the split invariance that makes threads deterministic, and
// the agreement of the AVX-512F register path with the portable one).
#include "FuzzInput.h"

#include "li/ReflectionVectors.h"
#include "li/Vector.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <vector>

namespace
{
using li::fuzz::FuzzInput;

[[noreturn]] void Fail(const char* what, std::size_t i)
{
  std::fprintf(stderr, "FuzzReflectionField: %s (point %zu)\n", what, i);
  std::abort();
}

/// Outputs of one evaluation. aligned: every output array starts on a 64-byte
/// boundary (the AVX-512F register path of li::ReflectionVectors); else one
/// element past one (the portable path).
template<typename T>
struct Outputs
{
  static constexpr std::size_t kSlack = 64 / sizeof(T) + 1;
  std::size_t n;
  std::vector<std::vector<T>> reflection, nDotL, rDotV;
  std::vector<T> view;
  std::vector<std::uint8_t> invalid;
  std::vector<li::ReflectionLight<T>> lights;
  li::ReflectionScene<T> scene;

  Outputs(std::size_t count,
    const std::vector<li::ReflectionLight<T>>& l,
    const li::ReflectionScene<T>& s,
    bool aligned)
    : n(count)
    , reflection(l.size(), std::vector<T>(3 * count + kSlack, T(-7)))
    , nDotL(l.size(), std::vector<T>(count + kSlack, T(-7)))
    , rDotV(l.size(), std::vector<T>(count + kSlack, T(-7)))
    , view(3 * count + kSlack, T(-7))
    , invalid(count, 7)
    , lights(l)
    , scene(s)
  {
    auto at = [aligned](std::vector<T>& a)
    {
      const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(a.data());
      return a.data() + ((64 - address % 64) % 64) / sizeof(T) + (aligned ? 0 : 1);
    };
    for (std::size_t k = 0; k < l.size(); ++k)
    {
      this->lights[k].reflection = at(this->reflection[k]);
      this->lights[k].nDotL = at(this->nDotL[k]);
      this->lights[k].rDotV = at(this->rDotV[k]);
    }
    this->scene.lights = this->lights.data();
    this->scene.numberOfLights = this->lights.size();
    this->scene.viewReflection = at(this->view);
    this->scene.invalid = this->invalid.data();
  }

  /// Bit-identical outputs.
  bool operator==(const Outputs& o) const
  {
    auto same = [](const T* a, const T* b, std::size_t count)
    { return count == 0 || std::memcmp(a, b, count * sizeof(T)) == 0; };
    for (std::size_t k = 0; k < this->lights.size(); ++k)
    {
      const li::ReflectionLight<T>& a = this->lights[k];
      const li::ReflectionLight<T>& b = o.lights[k];
      if (!same(a.reflection, b.reflection, 3 * this->n) || !same(a.nDotL, b.nDotL, this->n) ||
        !same(a.rDotV, b.rDotV, this->n))
      {
        return false;
      }
    }
    return same(this->scene.viewReflection, o.scene.viewReflection, 3 * this->n) &&
      this->invalid == o.invalid;
  }
};

template<typename T>
void CheckUnitOrZero(const T* v, std::size_t i)
{
  const double x = v[0], y = v[1], z = v[2];
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
  {
    Fail("non-finite vector", i);
  }
  const double length = std::sqrt(x * x + y * y + z * z);
  if (length != 0 && std::abs(length - 1) > 1e-5)
  {
    Fail("vector neither unit nor zero", i);
  }
}

template<typename T>
void CheckCosine(T c, std::size_t i)
{
  if (!(c >= T(-1) - T(1e-5) && c <= T(1) + T(1e-5)))
  {
    Fail("cosine outside [-1, 1] or NaN", i);
  }
}

template<typename T>
li::Vec3<T> Vector(FuzzInput& in)
{
  const std::array<double, 3> v = in.Plausible3();
  return li::Vec3<T>(static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2]));
}

template<typename T>
void Run(FuzzInput& in)
{
  const std::size_t n = in.Below(600);
  std::vector<T> normals(3 * n), points(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    normals[i] = static_cast<T>(in.Plausible());
    points[i] = static_cast<T>(in.Plausible());
  }
  std::vector<li::ReflectionLight<T>> lights(in.Below(5));
  for (auto& light : lights)
  {
    light.distant = in.Bool();
    light.position = Vector<T>(in);
    // A distant light's direction is a unit vector (the filter normalizes it).
    const li::NormalResult<T> d = li::SafeNormalize(Vector<T>(in));
    light.toLight = d.Ok() ? d.normal : li::Vec3<T>(T(0), T(0), T(1));
  }
  li::ReflectionScene<T> scene;
  scene.parallel = in.Bool();
  scene.eye = Vector<T>(in);
  const li::NormalResult<T> e = li::SafeNormalize(scene.eye);
  scene.toEye = e.Ok() ? e.normal : li::Vec3<T>(T(0), T(0), T(1));

  Outputs<T> whole(n, lights, scene, /*aligned=*/true);
  const std::size_t invalid =
    li::ReflectionVectors<T, T, T, T>(normals.data(), points.data(), 0, n, whole.scene);
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (whole.invalid[i] > 1)
    {
      Fail("mask not written", i);
    }
    flagged += whole.invalid[i];
    CheckUnitOrZero(whole.scene.viewReflection + 3 * i, i);
    for (std::size_t k = 0; k < lights.size(); ++k)
    {
      const li::ReflectionLight<T>& l = whole.lights[k];
      CheckUnitOrZero(l.reflection + 3 * i, i);
      CheckCosine(l.nDotL[i], i);
      CheckCosine(l.rDotV[i], i);
      if (whole.invalid[i] &&
        (l.nDotL[i] != T(0) || l.rDotV[i] != T(0) || l.reflection[3 * i] != T(0)))
      {
        Fail("an invalid point has a non-zero output", i);
      }
    }
  }
  if (flagged != invalid)
  {
    Fail("the returned count differs from the mask", flagged);
  }
  // The same field evaluated as two ranges split at a decoded point, into
  // misaligned outputs (the other code path for float).
  const std::size_t split = in.Below(n + 1);
  Outputs<T> halves(n, lights, scene, /*aligned=*/false);
  const std::size_t a =
    li::ReflectionVectors<T, T, T, T>(normals.data(), points.data(), 0, split, halves.scene);
  const std::size_t b =
    li::ReflectionVectors<T, T, T, T>(normals.data(), points.data(), split, n, halves.scene);
  if (a + b != invalid || !(halves == whole))
  {
    Fail("a split into two ranges or misaligned outputs changed the result", split);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput in(data, size);
  if (in.Bool())
  {
    Run<double>(in);
  }
  else
  {
    Run<float>(in);
  }
  return 0;
}
