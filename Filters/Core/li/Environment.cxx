// SPDX-License-Identifier: BSD-3-Clause
#include "li/Environment.h"

#include "li/Vector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>

namespace li
{

namespace
{
template<typename T>
constexpr T Pi = T(3.14159265358979323846);

template<typename T>
using Vec2 = glm::vec<2, T, glm::defaultp>;

/// The frame's orthonormal axes (front = right x up, up, right), or false
/// when up is zero or not finite, or right has no component across up.
template<typename T>
bool FrameAxes(const EnvironmentFrame<T>& frame, Vec3<T>& front, Vec3<T>& up, Vec3<T>& right)
{
  const NormalResult<T> u = SafeNormalize(frame.up);
  if (!u.Ok() || !IsFinite(frame.right))
  {
    return false;
  }
  const NormalResult<T> r = SafeNormalize(frame.right - glm::dot(frame.right, u.normal) * u.normal);
  if (!r.Ok())
  {
    return false;
  }
  up = u.normal;
  right = r.normal;
  front = glm::cross(right, up);
  return true;
}

/// The texel (i, j) of `face` as T, indices already in range.
template<typename T>
Vec3<T> Fetch(const EnvironmentImage& image, int face, int i, int j) noexcept
{
  return Vec3<T>(image.Texel(face, i, j));
}

/// a + (b - a) f: exactly a when a = b, whatever f (a constant environment
/// stays exact). The GLSL twin writes this out, not mix(), whose rounding is
/// the implementation's.
template<typename T>
Vec3<T> Lerp(const Vec3<T>& a, const Vec3<T>& b, T f) noexcept
{
  return a + (b - a) * f;
}

/// x clamped to [0, 1]; NaN gives 0.
template<typename T>
T Clamp01(T x) noexcept
{
  return x >= T(0) ? std::min(x, T(1)) : T(0);
}

/// The 256 linear values of the 8-bit sRGB codes.
const std::array<float, 256>& SrgbTable()
{
  static const std::array<float, 256> table = []
  {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c)
    {
      t[static_cast<std::size_t>(c)] = static_cast<float>(SrgbToLinear(c / 255.0));
    }
    return t;
  }();
  return table;
}

/// Channel c of texel k of an 8-bit sRGB or a float face, as linear float.
float Channel(const EnvironmentImage::Source& source, const void* face, std::size_t k, int c)
{
  const std::size_t index = k * static_cast<std::size_t>(source.channels) + std::size_t(c);
  if (source.srgb8)
  {
    return SrgbTable()[static_cast<const std::uint8_t*>(face)[index]];
  }
  return static_cast<const float*>(face)[index];
}

/// The error of a source that is not an environment, or empty when it is one.
std::string ShapeError(const EnvironmentImage::Source& s)
{
  if (s.width <= 0 || s.height <= 0)
  {
    return "the image is empty (" + std::to_string(s.width) + " x " + std::to_string(s.height) +
      " texels)";
  }
  if (s.channels < 1 || s.channels > 4)
  {
    return "an environment has 1, 2, 3 or 4 channels, the image has " + std::to_string(s.channels);
  }
  if (s.layout == EnvironmentLayout::Equirectangular && s.faces != 1)
  {
    return "an equirectangular environment is one image, got " + std::to_string(s.faces) + " faces";
  }
  if (s.layout == EnvironmentLayout::CubeMap && (s.faces != 6 || s.width != s.height))
  {
    return "a cube map needs 6 square faces of one size, got " + std::to_string(s.faces) +
      " faces of " + std::to_string(s.width) + " x " + std::to_string(s.height);
  }
  // Texel counts beyond int's range cannot be indexed by Texel (nor uploaded).
  constexpr std::size_t limit = std::size_t(std::numeric_limits<int>::max()) / 4;
  if (std::size_t(s.width) * std::size_t(s.height) > limit / std::size_t(s.faces))
  {
    return "the image is too large (" + std::to_string(s.width) + " x " + std::to_string(s.height) +
      " texels x " + std::to_string(s.faces) + " faces)";
  }
  for (int f = 0; f < s.faces; ++f)
  {
    if (!s.data[f])
    {
      return "face " + std::to_string(f) + " has no pixels";
    }
  }
  return std::string();
}

/// One 2x2 box halving of every face: the new size is ceil(size / 2); at
/// an odd size the last column (row) averages the one column (row) there is.
void Halve(EnvironmentImage& image)
{
  const int w = image.width;
  const int h = image.height;
  const int hw = (w + 1) / 2;
  const int hh = (h + 1) / 2;
  Buffer<float> halved(std::size_t(image.faces) * std::size_t(hw) * std::size_t(hh) * 3);
  std::size_t out = 0;
  for (int f = 0; f < image.faces; ++f)
  {
    for (int j = 0; j < hh; ++j)
    {
      const int j1 = std::min(2 * j + 1, h - 1);
      for (int i = 0; i < hw; ++i)
      {
        const int i1 = std::min(2 * i + 1, w - 1);
        // The distinct texels of the box (1, 2 or 4), averaged in double so
        // that a sum of large finite floats cannot overflow.
        glm::dvec3 sum(0.0);
        int count = 0;
        for (int j0 = 2 * j; j0 <= j1; ++j0)
        {
          for (int i0 = 2 * i; i0 <= i1; ++i0)
          {
            sum += glm::dvec3(image.Texel(f, i0, j0));
            ++count;
          }
        }
        const glm::dvec3 mean = sum / double(count);
        for (int c = 0; c < 3; ++c)
        {
          halved[out++] = static_cast<float>(mean[c]);
        }
      }
    }
  }
  image.texels.swap(halved);
  image.width = hw;
  image.height = hh;
}
} // namespace

template<typename T>
Status ValidateEnvironmentFrame(const EnvironmentFrame<T>& frame) noexcept
{
  if (!IsFinite(frame.up) || !IsFinite(frame.right))
  {
    return Status::NonFinite;
  }
  Vec3<T> front, up, right;
  return FrameAxes(frame, front, up, right) ? Status::Ok : Status::ZeroVector;
}

template<typename T>
Vec3<T> EnvironmentDirection(const EnvironmentFrame<T>& frame, const Vec3<T>& d) noexcept
{
  Vec3<T> front, up, right;
  if (!FrameAxes(frame, front, up, right))
  {
    return Vec3<T>(T(0));
  }
  return Vec3<T>(glm::dot(d, front), glm::dot(d, up), glm::dot(d, right));
}

template<typename T>
glm::vec<2, T, glm::defaultp> EquirectangularCoordinates(const Vec3<T>& e) noexcept
{
  const T horizontal = std::sqrt(e.x * e.x + e.z * e.z);
  const T u =
    (e.x == T(0) && e.z == T(0)) ? T(0.5) : T(0.5) * std::atan2(e.x, e.z) / Pi<T> + T(0.5);
  const T v = std::atan2(e.y, horizontal) / Pi<T> + T(0.5);
  return Vec2<T>(u, v);
}

template<typename T>
CubeMapCoordinate<T> CubeMapCoordinates(const Vec3<T>& e) noexcept
{
  const T ax = std::abs(e.x);
  const T ay = std::abs(e.y);
  const T az = std::abs(e.z);
  CubeMapCoordinate<T> result;
  T sc, tc, ma;
  if (ax >= ay && ax >= az)
  {
    result.face = e.x >= T(0) ? 0 : 1;
    sc = e.x >= T(0) ? -e.z : e.z;
    tc = -e.y;
    ma = ax;
  }
  else if (ay >= az)
  {
    result.face = e.y >= T(0) ? 2 : 3;
    sc = e.x;
    tc = e.y >= T(0) ? e.z : -e.z;
    ma = ay;
  }
  else
  {
    result.face = e.z >= T(0) ? 4 : 5;
    sc = e.z >= T(0) ? e.x : -e.x;
    tc = -e.y;
    ma = az;
  }
  if (!(ma > T(0)) || !std::isfinite(ma))
  {
    return CubeMapCoordinate<T>{}; // no direction: face 0, its centre
  }
  result.st = Vec2<T>((sc / ma + T(1)) * T(0.5), (tc / ma + T(1)) * T(0.5));
  return result;
}

EnvironmentImage::Report EnvironmentImage::Prepare(const Source& source)
{
  Report report;
  *this = EnvironmentImage{};
  report.error = ShapeError(source);
  if (!report.error.empty())
  {
    report.status = Status::InvalidParameter;
    return report;
  }
  const std::size_t texelsPerFace = std::size_t(source.width) * std::size_t(source.height);
  try
  {
    this->texels.resize(std::size_t(source.faces) * texelsPerFace * 3);
    std::size_t out = 0;
    for (int f = 0; f < source.faces; ++f)
    {
      for (std::size_t k = 0; k < texelsPerFace; ++k)
      {
        // 1 or 2 channels: grey replicated; 2 and 4: the last (alpha) ignored.
        const bool grey = source.channels < 3;
        Vec3<float> rgb(Channel(source, source.data[f], k, 0));
        if (!grey)
        {
          rgb.y = Channel(source, source.data[f], k, 1);
          rgb.z = Channel(source, source.data[f], k, 2);
        }
        if (!IsFinite(rgb))
        {
          rgb = Vec3<float>(0.0f);
          ++report.nonFiniteTexels;
        }
        this->texels[out++] = rgb.x;
        this->texels[out++] = rgb.y;
        this->texels[out++] = rgb.z;
      }
    }
    this->layout = source.layout;
    this->width = source.width;
    this->height = source.height;
    this->faces = source.faces;
    while (source.maximumSize > 0 &&
      (this->width > source.maximumSize || this->height > source.maximumSize))
    {
      Halve(*this);
      ++report.halvings;
    }
  }
  catch (const std::bad_alloc&)
  {
    *this = EnvironmentImage{};
    report = Report{};
    report.status = Status::InvalidParameter;
    report.error = "cannot allocate the environment's texels (" + std::to_string(source.width) +
      " x " + std::to_string(source.height) + " x " + std::to_string(source.faces) + " faces)";
  }
  return report;
}

Vec3<float> EnvironmentImage::Texel(int face, int i, int j) const noexcept
{
  const std::size_t k =
    ((std::size_t(face) * std::size_t(this->height) + std::size_t(j)) * std::size_t(this->width) +
      std::size_t(i)) *
    3;
  return Vec3<float>(this->texels[k], this->texels[k + 1], this->texels[k + 2]);
}

template<typename T>
Vec3<T> BilinearLookup(const EnvironmentImage& image,
  int face,
  const glm::vec<2, T, glm::defaultp>& uv,
  bool wrapU) noexcept
{
  if (image.Empty() || face < 0 || face >= image.faces)
  {
    return Vec3<T>(T(0));
  }
  const int w = image.width;
  const int h = image.height;
  // Texel centres are at (i + 0.5) / W: x = u W - 0.5 is in texel units.
  const T x = Clamp01(uv.x) * T(w) - T(0.5);
  const T y = std::clamp(Clamp01(uv.y) * T(h) - T(0.5), T(0), T(h - 1));
  int i0, i1;
  T fx;
  if (wrapU)
  {
    const T fl = std::floor(x);
    fx = x - fl;
    i0 = static_cast<int>(fl);
    i0 = i0 < 0 ? i0 + w : (i0 >= w ? i0 - w : i0);
    i1 = i0 + 1 == w ? 0 : i0 + 1;
  }
  else
  {
    const T xc = std::clamp(x, T(0), T(w - 1));
    const T fl = std::floor(xc);
    fx = xc - fl;
    i0 = static_cast<int>(fl);
    i1 = std::min(i0 + 1, w - 1);
  }
  const T fl = std::floor(y);
  const T fy = y - fl;
  const int j0 = static_cast<int>(fl);
  const int j1 = std::min(j0 + 1, h - 1);
  const Vec3<T> bottom = Lerp(Fetch<T>(image, face, i0, j0), Fetch<T>(image, face, i1, j0), fx);
  const Vec3<T> top = Lerp(Fetch<T>(image, face, i0, j1), Fetch<T>(image, face, i1, j1), fx);
  return Lerp(bottom, top, fy);
}

template<typename T>
Vec3<T> SampleEnvironment(const EnvironmentImage& image,
  const EnvironmentFrame<T>& frame,
  const Vec3<T>& d) noexcept
{
  const NormalResult<T> unit = SafeNormalize(d);
  if (image.Empty() || !unit.Ok())
  {
    return Vec3<T>(T(0));
  }
  const Vec3<T> e = EnvironmentDirection(frame, unit.normal);
  if (e == Vec3<T>(T(0)))
  {
    return Vec3<T>(T(0)); // a degenerate frame
  }
  if (image.layout == EnvironmentLayout::CubeMap)
  {
    const CubeMapCoordinate<T> c = CubeMapCoordinates(e);
    return BilinearLookup(image, c.face, c.st, false);
  }
  return BilinearLookup(image, 0, EquirectangularCoordinates(e), true);
}

template<typename T>
T SrgbToLinear(T c) noexcept
{
  return c <= T(0.04045) ? c / T(12.92) : std::pow((c + T(0.055)) / T(1.055), T(2.4));
}

#define LI_ENVIRONMENT_INSTANTIATE(T)                                                              \
  template Status ValidateEnvironmentFrame(const EnvironmentFrame<T>&) noexcept;                   \
  template Vec3<T> EnvironmentDirection(const EnvironmentFrame<T>&, const Vec3<T>&) noexcept;      \
  template glm::vec<2, T, glm::defaultp> EquirectangularCoordinates(const Vec3<T>&) noexcept;      \
  template CubeMapCoordinate<T> CubeMapCoordinates(const Vec3<T>&) noexcept;                       \
  template Vec3<T> BilinearLookup(                                                                 \
    const EnvironmentImage&, int, const glm::vec<2, T, glm::defaultp>&, bool) noexcept;            \
  template Vec3<T> SampleEnvironment(                                                              \
    const EnvironmentImage&, const EnvironmentFrame<T>&, const Vec3<T>&) noexcept;                 \
  template T SrgbToLinear(T) noexcept;

LI_ENVIRONMENT_INSTANTIATE(float)
LI_ENVIRONMENT_INSTANTIATE(double)

#undef LI_ENVIRONMENT_INSTANTIATE

} // namespace li
