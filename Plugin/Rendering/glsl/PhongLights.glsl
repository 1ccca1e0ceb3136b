// SPDX-License-Identifier: BSD-3-Clause
// PhongLights.glsl: the sums over lights of the Phong model (li::PhongShading
// and li::DirectTerm in Filters/Core/li/PhongShading.h), in view coordinates.
// The material is applied once after the sums:
//   I = ambient + kd * diffuseSum + ks * specularSum,
//   diffuseSum  = sum_i att_i spot_i Ld_i max(0, n.l_i),
//   specularSum = sum_i att_i spot_i Ls_i S_i,
// with no contribution from a light with n.l_i <= 0. PhongShaderGenerator
// copies only the sections a scene needs and replaces the @NAME@ tokens:
// @COUNT@ (the number of lights of the type, or a uniform in the all-features
// shader), @ATTENUATION@ (the attenuation factor, or 1.0 when every positional
// light has (1, 0, 0)) and @ADD@ (AddLight or AddLightDiffuse with arguments).

//LI::Section AddLight
// One light's diffuse and specular factors, without the material, for unit n
// and v, the unit vector l to the light and factor = att * spot.
void AddLight(vec3 n, vec3 v, vec3 l, float factor, vec3 Ld, vec3 Ls,
  inout vec3 diffuseSum, inout vec3 specularSum)
{
  float nDotL = dot(n, l);
  if (!(nDotL > 0.0) || factor == 0.0)
  {
    return; // behind the surface, outside the cone or attenuated away
  }
  diffuseSum += (factor * LambertDiffuse(nDotL)) * Ld;
  //LI::SpecularTerm
}

//LI::Section PhongTerm
  specularSum += (factor * PhongSpecular(dot(Reflect(l, n), v), li_shininess)) * Ls;

//LI::Section BlinnPhongTerm
  vec3 h = SafeNormalize(l + v);
  float s = dot(h, h) > 0.0 ? BlinnPhongSpecular(dot(n, h), li_shininess) : 0.0;
  specularSum += (factor * s) * Ls;

//LI::Section AddLightDiffuse
// AddLight for a scene without specular light (ks = 0 or every Ls = 0).
void AddLightDiffuse(vec3 n, vec3 l, float factor, vec3 Ld, inout vec3 diffuseSum)
{
  float nDotL = dot(n, l);
  if (!(nDotL > 0.0) || factor == 0.0)
  {
    return;
  }
  diffuseSum += (factor * LambertDiffuse(nDotL)) * Ld;
}

//LI::Section DistantLights
// Distant lights: li_distantToLight is the unit vector towards the light.
void AddDistantLights(vec3 p, vec3 n, vec3 v, inout vec3 diffuseSum, inout vec3 specularSum)
{
  for (int i = 0; i < @COUNT@; ++i)
  {
    vec3 l = li_distantToLight[i];
    float factor = 1.0;
    @ADD@(distant);
  }
}

//LI::Section PointLights
// Point lights at li_pointPosition, attenuated with distance.
void AddPointLights(vec3 p, vec3 n, vec3 v, inout vec3 diffuseSum, inout vec3 specularSum)
{
  for (int i = 0; i < @COUNT@; ++i)
  {
    vec3 toLight = li_pointPosition[i] - p;
    vec3 l = SafeNormalize(toLight); // zero at the light: n.l = 0, no light
    float factor = @ATTENUATION@(point);
    @ADD@(point);
  }
}

//LI::Section SpotLights
// Spot lights at li_spotPosition shining along the unit axis li_spotAxis;
// li_spotCone = (cos of the half angle, exponent).
void AddSpotLights(vec3 p, vec3 n, vec3 v, inout vec3 diffuseSum, inout vec3 specularSum)
{
  for (int i = 0; i < @COUNT@; ++i)
  {
    vec3 toLight = li_spotPosition[i] - p;
    vec3 l = SafeNormalize(toLight);
    float factor = @ATTENUATION@(spot) *
      SpotFactor(dot(-l, li_spotAxis[i]), li_spotCone[i].x, li_spotCone[i].y);
    @ADD@(spot);
  }
}

//LI::Section AllLights
// The all-features shader (specialization off): one loop over every light,
// its type a uniform (li_distantLight, li_pointLight or li_spotLight, the
// constants PhongShaderGenerator declares from li::LightType), attenuation,
// cone and specular always evaluated. li_lightAxis is the unit direction the
// light shines in: a spot's axis, the opposite of a distant light's
// direction towards the light.
void AddAllLights(vec3 p, vec3 n, vec3 v, inout vec3 diffuseSum, inout vec3 specularSum)
{
  for (int i = 0; i < li_lightCount; ++i)
  {
    int type = li_lightType[i];
    vec3 l = -li_lightAxis[i];
    float factor = 1.0;
    if (type != li_distantLight)
    {
      vec3 toLight = li_lightPosition[i] - p;
      l = SafeNormalize(toLight);
      factor = Attenuation(li_lightAttenuation[i], length(toLight));
      if (type == li_spotLight)
      {
        factor *= SpotFactor(dot(-l, li_lightAxis[i]), li_lightCone[i].x, li_lightCone[i].y);
      }
    }
    AddLight(n, v, l, factor, li_lightDiffuse[i], li_lightSpecular[i], diffuseSum, specularSum);
  }
}
