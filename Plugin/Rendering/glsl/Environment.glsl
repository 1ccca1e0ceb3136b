// SPDX-License-Identifier: BSD-3-Clause
// Environment.glsl: the mirror-reflection term kr E(r_v), the GLSL twins of
// Filters/Core/li/Environment.h with the same names and arithmetic. The
// environment's prepared texels (linear RGB floats, li::EnvironmentImage) are
// in li_environment, an RGB32F texture read with texelFetch only (no
// hardware filtering, which cannot match the CPU): one W x H equirectangular
// image, or the six W x W faces of a cube map stacked as one W x 6W image,
// face f in rows [f W, (f + 1) W). li_environmentSize is (W, H) of the image
// or of one face. PhongShaderGenerator copies the sections a scene needs: a
// section runs from its "//LI::Section <name>" line to the next one.

//LI::Section EnvironmentDirection
// A direction d in environment coordinates e = (d.(right x up), d.up,
// d.right). The columns of `basis` are those three unit vectors, the frame
// made orthonormal and turned into view coordinates on the CPU.
vec3 EnvironmentDirection(mat3 basis, vec3 d)
{
  return d * basis;
}

//LI::Section EquirectangularCoordinates
// (u, v) of a direction in environment coordinates (vtkOpenGLSkybox's
// Sphere projection): u = 0.5 atan2(e.x, e.z)/pi + 0.5 (0.5 at a pole, where
// GLSL's atan(0, 0) is undefined), v = atan2(e.y, |(e.x, e.z)|)/pi + 0.5.
vec2 EquirectangularCoordinates(vec3 e)
{
  const float pi = 3.14159265358979;
  float horizontal = sqrt(e.x * e.x + e.z * e.z);
  float u = (e.x == 0.0 && e.z == 0.0) ? 0.5 : 0.5 * atan(e.x, e.z) / pi + 0.5;
  float v = atan(e.y, horizontal) / pi + 0.5;
  return vec2(u, v);
}

//LI::Section CubeMapCoordinates
// The face (0..5: +X, -X, +Y, -Y, +Z, -Z) and (s, t) of a direction in
// environment coordinates: the OpenGL specification's major-axis table; a
// tie goes to X before Y before Z.
struct CubeMapCoordinate
{
  int face;
  vec2 st;
};
CubeMapCoordinate CubeMapCoordinates(vec3 e)
{
  vec3 a = abs(e);
  CubeMapCoordinate c;
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z)
  {
    c.face = e.x >= 0.0 ? 0 : 1;
    sc = e.x >= 0.0 ? -e.z : e.z;
    tc = -e.y;
    ma = a.x;
  }
  else if (a.y >= a.z)
  {
    c.face = e.y >= 0.0 ? 2 : 3;
    sc = e.x;
    tc = e.y >= 0.0 ? e.z : -e.z;
    ma = a.y;
  }
  else
  {
    c.face = e.z >= 0.0 ? 4 : 5;
    sc = e.z >= 0.0 ? e.x : -e.x;
    tc = -e.y;
    ma = a.z;
  }
  if (!(ma > 0.0) || isinf(ma))
  {
    c.face = 0; // no direction: face 0, its centre
    c.st = vec2(0.5);
    return c;
  }
  c.st = vec2((sc / ma + 1.0) * 0.5, (tc / ma + 1.0) * 0.5);
  return c;
}

//LI::Section BilinearLookup
// Bilinear interpolation between texel centres ((i + 0.5)/W, (j + 0.5)/H) on
// one face, the core's arithmetic: u and v clamped to [0, 1] (NaN to 0),
// x = u W - 0.5, y = v H - 0.5 clamped to [0, H - 1]; with wrapU (longitude)
// columns floor(x) and floor(x) + 1 wrap modulo W, else x is clamped to
// [0, W - 1]. Weights combined as a + (b - a) f (not mix(), whose rounding is
// the implementation's), along x then along y.
vec3 EnvironmentTexel(int face, int i, int j)
{
  return texelFetch(li_environment, ivec2(i, face * li_environmentSize.y + j), 0).rgb;
}
float Clamp01(float x)
{
  return x >= 0.0 ? min(x, 1.0) : 0.0;
}
vec3 Lerp(vec3 a, vec3 b, float f)
{
  return a + (b - a) * f;
}
vec3 BilinearLookup(int face, vec2 uv, bool wrapU)
{
  int w = li_environmentSize.x;
  int h = li_environmentSize.y;
  float x = Clamp01(uv.x) * float(w) - 0.5;
  float y = clamp(Clamp01(uv.y) * float(h) - 0.5, 0.0, float(h - 1));
  int i0;
  int i1;
  float fx;
  if (wrapU)
  {
    float fl = floor(x);
    fx = x - fl;
    i0 = int(fl);
    i0 = i0 < 0 ? i0 + w : (i0 >= w ? i0 - w : i0);
    i1 = i0 + 1 == w ? 0 : i0 + 1;
  }
  else
  {
    float xc = clamp(x, 0.0, float(w - 1));
    float fl = floor(xc);
    fx = xc - fl;
    i0 = int(fl);
    i1 = min(i0 + 1, w - 1);
  }
  float fl = floor(y);
  float fy = y - fl;
  int j0 = int(fl);
  int j1 = min(j0 + 1, h - 1);
  vec3 bottom = Lerp(EnvironmentTexel(face, i0, j0), EnvironmentTexel(face, i1, j0), fx);
  vec3 top = Lerp(EnvironmentTexel(face, i0, j1), EnvironmentTexel(face, i1, j1), fx);
  return Lerp(bottom, top, fy);
}

//LI::Section EquirectangularLookup
// E of a direction in environment coordinates, equirectangular: u wraps.
vec3 EnvironmentLookup(vec3 e)
{
  return BilinearLookup(0, EquirectangularCoordinates(e), true);
}

//LI::Section CubeMapLookup
// E of a direction in environment coordinates, cube map: clamped at the
// face's edges.
vec3 EnvironmentLookup(vec3 e)
{
  CubeMapCoordinate c = CubeMapCoordinates(e);
  return BilinearLookup(c.face, c.st, false);
}

//LI::Section SampleEnvironment
// E(d): the radiance in view direction d (need not be unit: it is
// normalized first), by the EnvironmentLookup of the layout (one of the two
// sections above); a zero or non-finite d, or a degenerate frame, gives black.
vec3 SampleEnvironment(vec3 d)
{
  vec3 unit = SafeNormalize(d);
  if (!(dot(unit, unit) > 0.0) || any(isnan(unit)))
  {
    return vec3(0.0);
  }
  vec3 e = EnvironmentDirection(li_environmentBasis, unit);
  if (e == vec3(0.0))
  {
    return vec3(0.0);
  }
  return EnvironmentLookup(e);
}
