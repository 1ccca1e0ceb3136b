// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Types.h
 * @brief Vocabulary of the VTK-free core: statuses, results and spans.
 *
 * Direction convention, stated once for the whole core: every direction vector
 * handed to or returned by a shading function points *away from the surface
 * point* (normal n, unit vector to the light l, unit vector to the eye v,
 * reflected vector r). The only exception is a spot light's axis, which is the
 * direction the light shines in (from the light into the scene), as in VTK.
 */
#ifndef LI_TYPES_H
#define LI_TYPES_H

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace li
{

/// Outcome of a core computation. Functions never return NaN: they return a
/// status instead, with a zero vector as the value.
enum class Status : std::uint8_t
{
  Ok = 0,
  NonFinite,        ///< an input held NaN or Inf
  ZeroVector,       ///< a vector to normalize had zero length (a=b=c=0, p at the centre, ...)
  Collinear,        ///< three points do not span a plane
  InvalidParameter, ///< a light or material parameter is out of its domain
  Overflow          ///< a result left the floating-point range (inputs far beyond a scene's)
};

/// A human-readable name of a status, for error messages.
const char* ToString(Status status) noexcept;

template<typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

/// Keeps T out of template argument deduction (C++20's std::type_identity_t).
template<typename T>
struct TypeIdentity
{
  using type = T;
};
template<typename T>
using NoDeduce = typename TypeIdentity<T>::type;

/// A unit normal, or a zero vector and the reason there is none.
template<typename T>
struct NormalResult
{
  Vec3<T> normal{ T(0) };
  Status status = Status::Ok;
  bool Ok() const noexcept { return this->status == Status::Ok; }
};

/// A minimal C++17 stand-in for std::span: a pointer and a length.
template<typename T>
class Span
{
public:
  constexpr Span() noexcept = default;
  constexpr Span(T* data, std::size_t size) noexcept
    : Data(data)
    , Size(size)
  {
  }
  template<typename U,
    typename A,
    typename = std::enable_if_t<std::is_convertible<U (*)[], T (*)[]>::value>>
  Span(std::vector<U, A>& v) noexcept // NOLINT(google-explicit-constructor)
    : Data(v.data())
    , Size(v.size())
  {
  }
  template<typename U,
    typename A,
    typename = std::enable_if_t<std::is_convertible<const U (*)[], T (*)[]>::value>>
  Span(const std::vector<U, A>& v) noexcept // NOLINT(google-explicit-constructor)
    : Data(v.data())
    , Size(v.size())
  {
  }

  constexpr T* data() const noexcept { return this->Data; }
  constexpr std::size_t size() const noexcept { return this->Size; }
  constexpr bool empty() const noexcept { return this->Size == 0; }
  constexpr T& operator[](std::size_t i) const noexcept { return this->Data[i]; }
  constexpr T* begin() const noexcept { return this->Data; }
  constexpr T* end() const noexcept { return this->Data + this->Size; }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace li

#endif
