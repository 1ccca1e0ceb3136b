// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzInput.h
 * @brief Decodes a fuzzer's bytes into numbers, meshes and lights. Every
 * reader is total: once the bytes run out it returns zeros, so any input
 * decodes to something. Values come in three flavours: raw (any bit pattern,
 * NaN, Inf and subnormals included), "plausible" (mostly ordinary values of a
 * scene, sometimes extreme) and small integers.
 */
#ifndef LI_FUZZ_INPUT_H
#define LI_FUZZ_INPUT_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace li::fuzz
{

class FuzzInput
{
public:
  FuzzInput(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::size_t Remaining() const { return this->Size - this->Offset; }

  template<typename T>
  T Raw()
  {
    T value{};
    if (this->Remaining() >= sizeof(T))
    {
      std::memcpy(&value, this->Data + this->Offset, sizeof(T));
      this->Offset += sizeof(T);
    }
    else
    {
      this->Offset = this->Size;
    }
    return value;
  }

  std::uint8_t Byte() { return this->Raw<std::uint8_t>(); }
  bool Bool() { return this->Byte() & 1u; }

  /// An integer in [0, n) (0 when n == 0).
  std::size_t Below(std::size_t n) { return n == 0 ? 0 : this->Raw<std::uint16_t>() % n; }

  /**
   * A double a scene might hold: 3/4 of the time a value in [-4, 4] on a
   * 1/64 grid (coincident points, exact zeros, axis-aligned vectors happen),
   * otherwise one of the extremes (0, +-1e-20, +-1e20, max, min, denormal,
   * NaN, +-Inf) or raw bits.
   */
  double Plausible()
  {
    const std::uint8_t kind = this->Byte();
    if (kind < 192)
    {
      return static_cast<double>(
               static_cast<std::int16_t>(this->Raw<std::uint16_t>() % 513) - 256) /
        64.0;
    }
    switch (kind % 12)
    {
      case 0:
        return 0.0;
      case 1:
        return 1e-20;
      case 2:
        return -1e20;
      case 3:
        return 1e20;
      case 4:
        return std::numeric_limits<double>::max();
      case 5:
        return std::numeric_limits<double>::denorm_min();
      case 6:
        return std::numeric_limits<double>::quiet_NaN();
      case 7:
        return std::numeric_limits<double>::infinity();
      case 8:
        return -std::numeric_limits<double>::infinity();
      case 9:
        return static_cast<double>(this->Raw<float>());
      case 10:
        return 1e4 + static_cast<double>(this->Raw<std::uint16_t>()) * 1e-8;
      default:
        return this->Raw<double>();
    }
  }

  /// A plausible value in [0, scale] most of the time (colours, attenuation).
  double PlausibleNonNegative(double scale = 1.0)
  {
    const double v = this->Plausible();
    return v >= -4.0 && v <= 4.0 ? (v < 0 ? -v : v) * scale / 4.0 : v;
  }

  /**
   * Three Plausible() values in input order. Read them this way, never as the
   * three arguments of one call: C++ leaves the order in which arguments are
   * evaluated open (GCC goes last to first, Clang first to last), so such a
   * vector would decode mirrored in the GCC replay of a finding of the Clang
   * fuzzer. (A braced list is evaluated in order.)
   */
  std::array<double, 3> Plausible3()
  {
    return { this->Plausible(), this->Plausible(), this->Plausible() };
  }

  /// Three PlausibleNonNegative(scale) values in input order.
  std::array<double, 3> PlausibleNonNegative3(double scale = 1.0)
  {
    return { this->PlausibleNonNegative(scale),
      this->PlausibleNonNegative(scale),
      this->PlausibleNonNegative(scale) };
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};

} // namespace li::fuzz

#endif
