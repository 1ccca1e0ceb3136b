// SPDX-License-Identifier: BSD-3-Clause
// PhongTerms.glsl: the scalar factors of the Phong model, one function each,
// with the names and semantics of their CPU twins in Filters/Core/li
// (PhongTerms.h, Reflect.h, Vector.h). Every vector points away from the
// surface point. PhongShaderGenerator copies only the sections a scene needs
// into the shader; a section runs from its "//LI::Section <name>" line to the
// next one.

//LI::Section ShadingPow
// base^exponent: x^0 = 1 for every base (pow(0, 0) = 1); a base <= 0 with a
// positive exponent gives 0, so GLSL's undefined pow(<0, e) never runs.
float ShadingPow(float base, float exponent)
{
  if (exponent == 0.0)
  {
    return 1.0;
  }
  return base > 0.0 ? pow(base, exponent) : 0.0;
}

//LI::Section LambertDiffuse
// Lambert's cosine max(0, n.l).
float LambertDiffuse(float nDotL)
{
  return max(0.0, nDotL);
}

//LI::Section PhongSpecular
// Phong's specular factor max(0, r.v)^alpha.
float PhongSpecular(float rDotV, float shininess)
{
  return ShadingPow(rDotV, shininess);
}

//LI::Section BlinnPhongSpecular
// Blinn's specular factor max(0, n.h)^alpha, h = (l + v)/|l + v|.
float BlinnPhongSpecular(float nDotH, float shininess)
{
  return ShadingPow(nDotH, shininess);
}

//LI::Section Attenuation
// 1/(a + b q + c q^2); a denominator that is not positive gives 0, never Inf.
float Attenuation(vec3 abc, float q)
{
  float denominator = abc.x + q * (abc.y + q * abc.z);
  return denominator > 0.0 ? 1.0 / denominator : 0.0;
}

//LI::Section SpotFactor
// cos(angle)^exponent inside the cone, 0 outside; the edge
// (cosAngle == cosCutoff) is inside.
float SpotFactor(float cosAngle, float cosCutoff, float exponent)
{
  return cosAngle >= cosCutoff ? ShadingPow(cosAngle, exponent) : 0.0;
}

//LI::Section Reflect
// r = 2(l.n)n - l (= -reflect(l, n): GLSL's reflect takes an incident vector).
vec3 Reflect(vec3 l, vec3 n)
{
  return 2.0 * dot(l, n) * n - l;
}

//LI::Section Saturate
// Clamps each channel to [0, 1].
vec3 Saturate(vec3 c)
{
  return clamp(c, 0.0, 1.0);
}

//LI::Section SafeNormalize
// Unit vector along v, or (0, 0, 0) for a zero vector (a zero interpolated
// normal, a light at the surface point): never NaN. The largest component is
// scaled to 1 first, so tiny vectors do not underflow. The scaling multiplies
// by one reciprocal: llvmpipe emits a full-precision division for each '/', and
// the result is renormalized anyway.
vec3 SafeNormalize(vec3 v)
{
  float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
  if (!(m > 0.0))
  {
    return vec3(0.0);
  }
  vec3 s = v * (1.0 / m);
  return s * inversesqrt(dot(s, s));
}
