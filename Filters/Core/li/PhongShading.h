// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongShading.h
 * @brief The lecture's Phong local illumination model, evaluated exactly on
 * the CPU: the reference (the "CPU twin") of the Phong mapper's shader.
 *
 * For a surface point with unit normal n, unit vector to the eye v, material
 * (ka, kd, ks per channel, shininess alpha) and global ambient G:
 *
 *   I = ka G + sum_i ka La_i
 *         + sum_i att_i spot_i (kd Ld_i max(0, n.l_i) + ks Ls_i S_i)
 *
 * with S_i = max(0, r_i.v)^alpha, r_i = 2(l_i.n)n - l_i (Phong), or
 * S_i = max(0, n.h_i)^alpha, h_i = (l_i + v)/|l_i + v| (Blinn-Phong), and
 * S_i = 0 and no diffuse when n.l_i <= 0 (the light is behind the surface).
 * att_i = 1/(a + b q + c q^2) at light distance q for point and spot lights
 * (1 for distant ones), spot_i = SpotFactor(...) for spot lights (1 otherwise).
 * Ambient terms are neither attenuated nor cut by a spot cone: ambient light is
 * non-directional, so the whole ambient sum is one constant per material.
 *
 * Beyond Phong, the mirror reflection of the surroundings (li/Environment.h):
 *
 *   I += kr E(r_v),   r_v = 2(n.v)n - v
 *
 * with kr the material's reflectivity and E the environment's linear RGB
 * radiance along r_v (SampleEnvironment, in ShadingOptions::environmentFrame),
 * n the normal after the two-sided flip. It is added only when
 * ShadingOptions::environment is set and not empty and kr is not zero
 * (otherwise nothing is sampled), before the clamp.
 *
 * Products of colours are per channel. The result is clamped to [0, 1] per
 * channel unless clamping is switched off.
 */
#ifndef LI_PHONG_SHADING_H
#define LI_PHONG_SHADING_H

#include "li/Environment.h"
#include "li/PhongTerms.h"
#include "li/Reflect.h"
#include "li/Vector.h"

namespace li
{

/// The four light types of the lecture.
enum class LightType : std::uint8_t
{
  Ambient, ///< contributes ka La only
  Point,   ///< positional, radiates in all directions, attenuated
  Distant, ///< at infinity: one direction for every point, not attenuated
  Spot     ///< positional, attenuated, restricted to a cone around its axis
};

const char* ToString(LightType type) noexcept;

/// One light of the lecture's model. Colours are per channel, already
/// multiplied by any intensity.
template<typename T>
struct Light
{
  LightType type = LightType::Point;
  Vec3<T> ambient{ T(0) };  ///< La
  Vec3<T> diffuse{ T(1) };  ///< Ld
  Vec3<T> specular{ T(1) }; ///< Ls
  /// Point and spot lights: the light's position.
  Vec3<T> position{ T(0) };
  /// Distant lights: the direction from the surface towards the light.
  /// Need not be unit length; must be non-zero.
  Vec3<T> toLight{ T(0), T(0), T(1) };
  /// Spot lights: the axis, the direction the light shines in (from the
  /// light into the scene, as in VTK). Need not be unit length; must be
  /// non-zero.
  Vec3<T> spotAxis{ T(0), T(0), T(1) };
  /// (a, b, c) of 1/(a + b q + c q^2); point and spot lights.
  Vec3<T> attenuation{ T(1), T(0), T(0) };
  /// Cosine of the cone's half angle, in [0, 1): spot lights.
  T cosCutoff = T(0);
  /// Exponent of cos(angle) inside the cone, >= 0: spot lights.
  T spotExponent = T(0);
};

/// Material of the lecture's model, per channel.
template<typename T>
struct Material
{
  Vec3<T> ka{ T(0.1) };
  Vec3<T> kd{ T(0.7) };
  Vec3<T> ks{ T(0.2) };
  T shininess = T(10); ///< alpha >= 0, unbounded
  Vec3<T> kr{ T(0) };  ///< reflectivity of the environment term, >= 0 (0: none)
};

enum class SpecularModel : std::uint8_t
{
  Phong,     ///< max(0, r.v)^alpha
  BlinnPhong ///< max(0, n.h)^alpha
};

template<typename T>
struct ShadingOptions
{
  Vec3<T> globalAmbient{ T(0) }; ///< G
  SpecularModel specular = SpecularModel::Phong;
  bool clamp = true;     ///< clamp the result to [0, 1]
  bool twoSided = false; ///< flip n when it faces away from the eye
  /// The environment of the term kr E(r_v); null or empty: no such term.
  /// Not owned: it must outlive the shading calls.
  const EnvironmentImage* environment = nullptr;
  EnvironmentFrame<T> environmentFrame; ///< its orientation (up, right)
};

/// Where and how a point is seen: all three vectors away from the surface.
template<typename T>
struct SurfacePoint
{
  Vec3<T> position{ T(0) };
  Vec3<T> normal{ T(0), T(0), T(1) }; ///< need not be unit length
  Vec3<T> toEye{ T(0), T(0), T(1) };  ///< need not be unit length
};

template<typename T>
struct ShadeResult
{
  Vec3<T> color{ T(0) };
  Status status = Status::Ok;
};

/// Which field of a light or material is invalid, if any.
struct ParameterCheck
{
  Status status = Status::Ok;
  const char* field = ""; ///< e.g. "attenuation", empty when valid
  bool Ok() const noexcept { return this->status == Status::Ok; }
};

/**
 * Checks a light against the model's domain: finite, non-negative colours;
 * finite position (point, spot); finite, non-zero toLight (distant) and
 * spotAxis (spot);
 * finite, non-negative attenuation, not all zero (point, spot); cosCutoff in
 * [0, 1) and a finite exponent >= 0 (spot).
 */
template<typename T>
ParameterCheck ValidateLight(const Light<T>& light) noexcept;

/// Checks a material: finite, non-negative ka, kd, ks, kr and shininess.
template<typename T>
ParameterCheck ValidateMaterial(const Material<T>& material) noexcept;

/// ka (G + sum_i La_i): everything ambient, one constant per material.
template<typename T>
inline Vec3<T> AmbientTerm(const Material<T>& material,
  Span<const Light<NoDeduce<T>>> lights,
  const ShadingOptions<T>& options) noexcept
{
  Vec3<T> ambient = options.globalAmbient;
  for (const Light<T>& light : lights)
  {
    ambient += light.ambient;
  }
  return material.ka * ambient;
}

/**
 * Diffuse plus specular light reflected from one light (without ambient),
 * for a unit normal n and unit eye vector v.
 */
template<typename T>
inline Vec3<T> DirectTerm(const Vec3<T>& position,
  const Vec3<T>& n,
  const Vec3<T>& v,
  const Material<T>& material,
  const Light<T>& light,
  SpecularModel model) noexcept
{
  Vec3<T> l(T(0));
  T factor = T(1);
  switch (light.type)
  {
    case LightType::Ambient:
      return Vec3<T>(T(0));
    case LightType::Distant:
    {
      const NormalResult<T> d = SafeNormalize(light.toLight);
      l = d.normal;
      break;
    }
    case LightType::Point:
    case LightType::Spot:
    {
      const Vec3<T> toLight = light.position - position;
      const NormalResult<T> d = SafeNormalize(toLight);
      if (!d.Ok())
      {
        return Vec3<T>(T(0)); // the point is at the light: no direction
      }
      l = d.normal;
      factor = Attenuation(light.attenuation, glm::length(toLight));
      if (light.type == LightType::Spot)
      {
        const Vec3<T> axis = SafeNormalize(light.spotAxis).normal;
        factor *= SpotFactor(-glm::dot(l, axis), light.cosCutoff, light.spotExponent);
      }
      break;
    }
  }
  const T nDotL = glm::dot(n, l);
  if (!(nDotL > T(0)) || factor == T(0))
  {
    return Vec3<T>(T(0)); // light behind the surface, outside the cone or attenuated away
  }
  T s = T(0);
  if (model == SpecularModel::Phong)
  {
    s = PhongSpecular(glm::dot(Reflect(l, n), v), material.shininess);
  }
  else
  {
    const NormalResult<T> h = SafeNormalize(l + v);
    s = h.Ok() ? BlinnPhongSpecular(glm::dot(n, h.normal), material.shininess) : T(0);
  }
  return factor *
    (material.kd * light.diffuse * LambertDiffuse(nDotL) + material.ks * light.specular * s);
}

/**
 * The Phong colour of one surface point (see the file comment for the model).
 * NaN/Inf in the point gives Status::NonFinite, a zero normal or eye vector
 * Status::ZeroVector, a sum beyond the type's range (possible only with
 * inputs far beyond a scene's, e.g. colours near its maximum)
 * Status::Overflow; the colour is then black. Lights and material are
 * assumed valid (see ValidateLight, ValidateMaterial).
 */
template<typename T>
inline ShadeResult<T> PhongShading(const SurfacePoint<T>& point,
  const Material<T>& material,
  Span<const Light<NoDeduce<T>>> lights,
  const ShadingOptions<T>& options) noexcept
{
  ShadeResult<T> result;
  if (!IsFinite(point.position))
  {
    result.status = Status::NonFinite;
    return result;
  }
  const NormalResult<T> n = SafeNormalize(point.normal);
  const NormalResult<T> v = SafeNormalize(point.toEye);
  if (!n.Ok() || !v.Ok())
  {
    result.status = n.Ok() ? v.status : n.status;
    return result;
  }
  Vec3<T> normal = n.normal;
  if (options.twoSided && glm::dot(normal, v.normal) < T(0))
  {
    normal = -normal;
  }
  Vec3<T> color = AmbientTerm(material, lights, options);
  for (const Light<T>& light : lights)
  {
    color += DirectTerm(point.position, normal, v.normal, material, light, options.specular);
  }
  if (options.environment && !options.environment->Empty() && material.kr != Vec3<T>(T(0)))
  {
    color += material.kr *
      SampleEnvironment(*options.environment, options.environmentFrame, Reflect(v.normal, normal));
  }
  if (!IsFinite(color))
  {
    // Valid but extreme inputs (colours near the type's maximum, attenuation
    // near zero) can overflow, and Inf times a zero factor is NaN: report it.
    result.status = Status::Overflow;
    return result;
  }
  result.color = options.clamp ? Saturate(color) : color;
  return result;
}

extern template ParameterCheck ValidateLight(const Light<float>&) noexcept;
extern template ParameterCheck ValidateLight(const Light<double>&) noexcept;
extern template ParameterCheck ValidateMaterial(const Material<float>&) noexcept;
extern template ParameterCheck ValidateMaterial(const Material<double>&) noexcept;

} // namespace li

#endif
