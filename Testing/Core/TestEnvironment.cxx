// SPDX-License-Identifier: BSD-3-Clause
// The environment term kr E(r_v): the direction-to-texel conventions, the
// bilinear lookup, cube-map faces, the preparation of the texels and the term
// inside PhongShading, against hand-computed answers.
#include "li/Environment.h"
#include "li/PhongShading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
using glm::dvec2;
using glm::dvec3;
using Frame = li::EnvironmentFrame<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Str(const dvec3& v)
{
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

::testing::AssertionResult Near(const dvec3& actual, const dvec3& expected, double tol)
{
  if (li::MaxAbs(actual - expected) <= tol)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << Str(actual) << ", expected " << Str(expected) << " (tolerance " << tol << ")";
}

/// A prepared float RGB image whose texel (i, j) of face f is given by `texel`.
template<typename F>
li::EnvironmentImage MakeImage(li::EnvironmentLayout layout, int w, int h, int faces, F texel)
{
  std::vector<std::vector<float>> pixels(static_cast<std::size_t>(faces));
  li::EnvironmentImage::Source source;
  source.layout = layout;
  source.width = w;
  source.height = h;
  source.faces = faces;
  source.channels = 3;
  for (int f = 0; f < faces; ++f)
  {
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const dvec3 c = texel(f, i, j);
        for (int k = 0; k < 3; ++k)
        {
          pixels[f].push_back(float(c[k]));
        }
      }
    }
    source.data[f] = pixels[f].data();
  }
  li::EnvironmentImage image;
  const li::EnvironmentImage::Report report = image.Prepare(source);
  EXPECT_EQ(report.status, li::Status::Ok) << report.error;
  return image;
}

/// Red = column i, green = row j, blue = face: a sample returns the texel
/// coordinates it interpolated at (away from the seam).
li::EnvironmentImage Ramp(li::EnvironmentLayout layout, int w, int h, int faces)
{
  return MakeImage(layout, w, h, faces, [](int f, int i, int j) { return dvec3(i, j, f); });
}

dvec3 Sample(const li::EnvironmentImage& image, const Frame& frame, const dvec3& d)
{
  return li::SampleEnvironment(image, frame, d);
}

Frame MakeFrame(dvec3 up, dvec3 right)
{
  Frame frame;
  frame.up = up;
  frame.right = right;
  return frame;
}

/// A rotation about a unit axis (Rodrigues).
dvec3 Rotate(const dvec3& p, const dvec3& axis, double angle)
{
  return p * std::cos(angle) + glm::cross(axis, p) * std::sin(angle) +
    axis * glm::dot(axis, p) * (1.0 - std::cos(angle));
}

li::Light<double> Distant(dvec3 toLight)
{
  li::Light<double> light;
  light.type = li::LightType::Distant;
  light.toLight = toLight;
  light.diffuse = dvec3(0.9, 0.8, 0.7);
  light.specular = dvec3(0.6, 0.7, 0.8);
  return light;
}
} // namespace

TEST(Environment, ConstantEnvironmentAddsExactlyKrE0)
{
  const dvec3 e0(0.25, 0.5, 1.5);
  const li::EnvironmentImage constant =
    MakeImage(li::EnvironmentLayout::Equirectangular, 1, 1, 1, [&](int, int, int) { return e0; });
  const li::EnvironmentImage cube =
    MakeImage(li::EnvironmentLayout::CubeMap, 2, 2, 6, [&](int, int, int) { return e0; });
  li::Material<double> m;
  m.ka = dvec3(0.1, 0.2, 0.05);
  m.kd = dvec3(0.5, 0.4, 0.3);
  m.ks = dvec3(0.3, 0.3, 0.4);
  m.shininess = 12.0;
  m.kr = dvec3(0.5, 0.75, 0.125);
  const std::vector<li::Light<double>> lights{ Distant(dvec3(1, 2, 3)), Distant(dvec3(-1, 0, 1)) };
  const li::Span<const li::Light<double>> span(lights);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const li::EnvironmentImage* image : { &constant, &cube })
  {
    for (int k = 0; k < 200; ++k)
    {
      li::SurfacePoint<double> p;
      p.position = dvec3(uniform(rng), uniform(rng), uniform(rng));
      p.normal = dvec3(uniform(rng), uniform(rng), uniform(rng));
      p.toEye = dvec3(uniform(rng), uniform(rng), uniform(rng));
      for (bool clamp : { false, true })
      {
        li::ShadingOptions<double> plain;
        plain.clamp = false;
        plain.twoSided = (k % 2) == 0;
        li::ShadingOptions<double> withEnvironment = plain;
        withEnvironment.clamp = clamp;
        withEnvironment.environment = image;
        withEnvironment.environmentFrame = MakeFrame(dvec3(0.3, 1, 0.2), dvec3(1, 0, -0.1));
        const li::ShadeResult<double> phong = li::PhongShading(p, m, span, plain);
        const li::ShadeResult<double> total = li::PhongShading(p, m, span, withEnvironment);
        ASSERT_EQ(phong.status, li::Status::Ok);
        ASSERT_EQ(total.status, li::Status::Ok);
        const dvec3 unclamped = phong.color + m.kr * e0;
        const dvec3 expected = clamp ? li::Saturate(unclamped) : unclamped;
        EXPECT_EQ(total.color, expected)
          << "point " << k << " clamp " << clamp << " faces " << image->faces << ": "
          << Str(total.color) << " vs " << Str(expected);
      }
    }
  }
}

TEST(Environment, NoTermWithoutReflectivityOrImage)
{
  const li::EnvironmentImage white = MakeImage(
    li::EnvironmentLayout::Equirectangular, 4, 2, 1, [](int, int, int) { return dvec3(1); });
  const li::EnvironmentImage empty;
  li::Material<double> m;
  const std::vector<li::Light<double>> lights{ Distant(dvec3(0, 1, 1)) };
  const li::SurfacePoint<double> p{ dvec3(0), dvec3(0, 0.3, 1), dvec3(0.2, 0, 1) };
  li::ShadingOptions<double> plain;
  plain.clamp = false;
  const dvec3 reference =
    li::PhongShading(p, m, li::Span<const li::Light<double>>(lights), plain).color;
  li::ShadingOptions<double> o = plain;
  o.environment = &white; // kr = 0: no term
  EXPECT_EQ(li::PhongShading(p, m, li::Span<const li::Light<double>>(lights), o).color, reference);
  m.kr = dvec3(1);
  o.environment = &empty; // kr != 0 but no texels: no term
  EXPECT_EQ(li::PhongShading(p, m, li::Span<const li::Light<double>>(lights), o).color, reference);
  o.environment = &white; // and both present: the term
  EXPECT_EQ(li::PhongShading(p, m, li::Span<const li::Light<double>>(lights), o).color,
    reference + dvec3(1));
}

TEST(Environment, ValidateMaterialChecksReflectivity)
{
  li::Material<double> m;
  EXPECT_TRUE(li::ValidateMaterial(m).Ok());
  m.kr = dvec3(0.5, -0.1, 0);
  li::ParameterCheck check = li::ValidateMaterial(m);
  EXPECT_EQ(check.status, li::Status::InvalidParameter);
  EXPECT_STREQ(check.field, "kr");
  m.kr = dvec3(0.5, kNaN, 0);
  check = li::ValidateMaterial(m);
  EXPECT_EQ(check.status, li::Status::NonFinite);
  EXPECT_STREQ(check.field, "kr");
  m.kr = dvec3(kInf, 0, 0);
  EXPECT_EQ(li::ValidateMaterial(m).status, li::Status::NonFinite);
}

TEST(Environment, AxisDirectionsMapToTheDocumentedTexels)
{
  // 8 x 4 ramp: a sample returns (x, y) = (u W - 0.5, v H - 0.5), y clamped.
  const li::EnvironmentImage ramp = Ramp(li::EnvironmentLayout::Equirectangular, 8, 4, 1);
  const Frame frame; // up +y, right +x, so right x up = +z
  struct Case
  {
    dvec3 d;
    double x, y; // expected texel coordinates
    const char* what;
  } cases[] = {
    { dvec3(1, 0, 0), 3.5, 1.5, "right: the centre column (u = 0.5), the horizon" },
    { dvec3(0, 0, 1), 5.5, 1.5, "right x up: u = 0.75" },
    { dvec3(0, 0, -1), 1.5, 1.5, "-(right x up): u = 0.25" },
    { dvec3(0, 1, 0), 3.5, 3.0, "up: the top row, u = 0.5" },
    { dvec3(0, -1, 0), 3.5, 0.0, "down: row 0, u = 0.5" },
    { dvec3(1, 1, 0), 3.5, 2.5, "45 degrees up from right: v = 0.75" },
  };
  for (const Case& c : cases)
  {
    EXPECT_TRUE(Near(Sample(ramp, frame, c.d), dvec3(c.x, c.y, 0), 1e-12)) << c.what;
  }
  // -right is on the seam u = 0 = 1: halfway between the last column and the first.
  EXPECT_TRUE(Near(Sample(ramp, frame, dvec3(-1, 0, 0)), dvec3(3.5, 1.5, 0), 1e-12));
  const dvec2 uv = li::EquirectangularCoordinates(li::EnvironmentDirection(frame, dvec3(-1, 0, 0)));
  EXPECT_TRUE(uv.x == 0.0 || uv.x == 1.0) << uv.x;
}

TEST(Environment, EveryFrameOrientationIsHonoured)
{
  const li::EnvironmentImage ramp = Ramp(li::EnvironmentLayout::Equirectangular, 8, 4, 1);
  // The 24 axis-aligned frames: up samples the top row, right the centre
  // column, right x up u = 0.75, whatever the axes.
  const dvec3 axes[] = { dvec3(1, 0, 0),
    dvec3(-1, 0, 0),
    dvec3(0, 1, 0),
    dvec3(0, -1, 0),
    dvec3(0, 0, 1),
    dvec3(0, 0, -1) };
  int frames = 0;
  for (const dvec3& up : axes)
  {
    for (const dvec3& right : axes)
    {
      if (glm::dot(up, right) != 0.0)
      {
        continue;
      }
      ++frames;
      const Frame frame = MakeFrame(up, right);
      const std::string what = "up " + Str(up) + " right " + Str(right);
      EXPECT_TRUE(Near(Sample(ramp, frame, up), dvec3(3.5, 3.0, 0), 1e-12)) << what;
      EXPECT_TRUE(Near(Sample(ramp, frame, -up), dvec3(3.5, 0.0, 0), 1e-12)) << what;
      EXPECT_TRUE(Near(Sample(ramp, frame, right), dvec3(3.5, 1.5, 0), 1e-12)) << what;
      EXPECT_TRUE(Near(Sample(ramp, frame, glm::cross(right, up)), dvec3(5.5, 1.5, 0), 1e-12))
        << what;
      EXPECT_TRUE(Near(Sample(ramp, frame, glm::cross(up, right)), dvec3(1.5, 1.5, 0), 1e-12))
        << what;
    }
  }
  EXPECT_EQ(frames, 24);
  // Any rotation of the frame, and of the direction with it, samples the
  // same colour; a right with a component along up loses it; the lengths of
  // up and right do not matter.
  const li::EnvironmentImage smooth = MakeImage(li::EnvironmentLayout::Equirectangular,
    16,
    8,
    1,
    [](int, int i, int j) { return dvec3(std::sin(0.4 * i) + 2.0, 0.1 * j * j, i * j); });
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k < 100; ++k)
  {
    const dvec3 axis = glm::normalize(dvec3(uniform(rng), uniform(rng), uniform(rng)));
    const double angle = 3.0 * uniform(rng);
    const dvec3 d(uniform(rng), uniform(rng), uniform(rng));
    const dvec3 reference = Sample(smooth, Frame{}, d);
    const Frame rotated =
      MakeFrame(2.5 * Rotate(dvec3(0, 1, 0), axis, angle), Rotate(dvec3(0.7, 0.3, 0), axis, angle));
    EXPECT_TRUE(Near(Sample(smooth, rotated, Rotate(d, axis, angle)), reference, 1e-9))
      << "rotation " << k << " about " << Str(axis) << " by " << angle;
  }
}

TEST(Environment, DegenerateFramesAndDirectionsGiveBlack)
{
  const li::EnvironmentImage white = MakeImage(
    li::EnvironmentLayout::Equirectangular, 4, 2, 1, [](int, int, int) { return dvec3(1); });
  EXPECT_EQ(li::ValidateEnvironmentFrame(Frame{}), li::Status::Ok);
  const Frame zeroUp = MakeFrame(dvec3(0), dvec3(1, 0, 0));
  const Frame parallel = MakeFrame(dvec3(0, 2, 0), dvec3(0, -1, 0));
  const Frame nanRight = MakeFrame(dvec3(0, 1, 0), dvec3(kNaN, 0, 0));
  EXPECT_EQ(li::ValidateEnvironmentFrame(zeroUp), li::Status::ZeroVector);
  EXPECT_EQ(li::ValidateEnvironmentFrame(parallel), li::Status::ZeroVector);
  EXPECT_EQ(li::ValidateEnvironmentFrame(nanRight), li::Status::NonFinite);
  for (const Frame& f : { zeroUp, parallel, nanRight })
  {
    EXPECT_EQ(Sample(white, f, dvec3(1, 2, 3)), dvec3(0));
  }
  EXPECT_EQ(Sample(white, Frame{}, dvec3(0)), dvec3(0));
  EXPECT_EQ(Sample(white, Frame{}, dvec3(kNaN, 0, 1)), dvec3(0));
  EXPECT_EQ(Sample(white, Frame{}, dvec3(0, kInf, 0)), dvec3(0));
  EXPECT_EQ(Sample(white, Frame{}, dvec3(1e300, 1e300, 0)), dvec3(1)); // not an overflow
  EXPECT_EQ(Sample(li::EnvironmentImage{}, Frame{}, dvec3(1, 0, 0)), dvec3(0));
}

TEST(Environment, BilinearIsExactAtTexelCentresAndMidway)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uniform(0.0, 4.0);
  std::vector<dvec3> values(8 * 4);
  for (dvec3& v : values)
  {
    v = dvec3(float(uniform(rng)), float(uniform(rng)), float(uniform(rng)));
  }
  auto texel = [&](int i, int j) { return values[static_cast<std::size_t>(j * 8 + i)]; };
  const li::EnvironmentImage image = MakeImage(li::EnvironmentLayout::Equirectangular,
    8,
    4,
    1,
    [&](int, int i, int j) { return texel(i, j); });
  for (bool wrap : { true, false })
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 8; ++i)
      {
        const std::string at = "texel (" + std::to_string(i) + ", " + std::to_string(j) +
          ") wrap " + std::to_string(wrap);
        const dvec2 centre((i + 0.5) / 8.0, (j + 0.5) / 4.0);
        EXPECT_EQ(li::BilinearLookup(image, 0, centre, wrap), texel(i, j)) << at;
        if (i + 1 < 8)
        {
          const dvec2 midway((i + 1) / 8.0, (j + 0.5) / 4.0);
          EXPECT_EQ(
            li::BilinearLookup(image, 0, midway, wrap), 0.5 * (texel(i, j) + texel(i + 1, j)))
            << at << " and its right neighbour";
        }
        if (i + 1 < 8 && j + 1 < 4)
        {
          const dvec2 middle((i + 1) / 8.0, (j + 1) / 4.0);
          const dvec3 mean =
            0.25 * (texel(i, j) + texel(i + 1, j) + texel(i, j + 1) + texel(i + 1, j + 1));
          EXPECT_TRUE(Near(li::BilinearLookup(image, 0, middle, wrap), mean, 1e-15))
            << at << " and the three neighbours above right";
        }
      }
    }
  }
  // Off the centres: the weights (0.3, 0.6) of texels (2, 1) to (3, 2).
  const dvec2 uv((2.5 + 0.3) / 8.0, (1.5 + 0.6) / 4.0);
  const dvec3 expected =
    (texel(2, 1) * 0.7 + texel(3, 1) * 0.3) * 0.4 + (texel(2, 2) * 0.7 + texel(3, 2) * 0.3) * 0.6;
  EXPECT_TRUE(Near(li::BilinearLookup(image, 0, uv, true), expected, 1e-12));
  // A face out of range is black.
  EXPECT_EQ(li::BilinearLookup(image, 1, uv, true), dvec3(0));
}

TEST(Environment, LongitudeWrapsAndPolesClamp)
{
  const li::EnvironmentImage ramp = Ramp(li::EnvironmentLayout::Equirectangular, 8, 4, 1);
  // u = 0.01: x = -0.42, between the last column (7) and the first (0), 0.58 of the way to 0.
  const dvec3 nearZero = li::BilinearLookup(ramp, 0, dvec2(0.01, 0.5), true);
  EXPECT_NEAR(nearZero.x, 7.0 + (0.0 - 7.0) * 0.58, 1e-12);
  // u = 0.99: x = 7.42, 0.42 of the way from 7 to 0.
  const dvec3 nearOne = li::BilinearLookup(ramp, 0, dvec2(0.99, 0.5), true);
  EXPECT_NEAR(nearOne.x, 7.0 + (0.0 - 7.0) * 0.42, 1e-12);
  // u = 0 and u = 1 are the same place; without wrapping they are the edges.
  EXPECT_EQ(li::BilinearLookup(ramp, 0, dvec2(0.0, 0.5), true),
    li::BilinearLookup(ramp, 0, dvec2(1.0, 0.5), true));
  EXPECT_EQ(li::BilinearLookup(ramp, 0, dvec2(0.01, 0.5), false).x, 0.0);
  EXPECT_EQ(li::BilinearLookup(ramp, 0, dvec2(0.99, 0.5), false).x, 7.0);
  // Directions either side of the seam (e.x = +-tiny, e.z = -1) meet.
  const Frame frame;
  const dvec3 left = Sample(ramp, frame, dvec3(-1, 0, 1e-9));
  const dvec3 right = Sample(ramp, frame, dvec3(-1, 0, -1e-9));
  EXPECT_TRUE(Near(left, right, 1e-6)) << "either side of the seam";
  // Poles: u = 0.5 exactly, v = 0 or 1, rows clamped, no NaN.
  for (const dvec3& e : { dvec3(0, 1, 0), dvec3(-0.0, 1, -0.0), dvec3(0, -3, 0) })
  {
    const dvec2 pole = li::EquirectangularCoordinates(e);
    EXPECT_EQ(pole.x, 0.5) << Str(e);
    EXPECT_EQ(pole.y, e.y > 0 ? 1.0 : 0.0) << Str(e);
  }
  EXPECT_EQ(Sample(ramp, frame, dvec3(0, 1, 0)), dvec3(3.5, 3, 0));
  EXPECT_EQ(Sample(ramp, frame, dvec3(0, -1, 0)), dvec3(3.5, 0, 0));
  // Near a pole every longitude gives the top row.
  for (int k = 0; k < 16; ++k)
  {
    const double phi = k * M_PI / 8.0;
    const dvec3 s = Sample(ramp, frame, dvec3(1e-3 * std::cos(phi), 1, 1e-3 * std::sin(phi)));
    EXPECT_TRUE(li::IsFinite(s));
    EXPECT_EQ(s.y, 3.0) << "longitude " << phi;
  }
  // Coordinates out of [0, 1] or NaN are clamped, never out of the image.
  EXPECT_TRUE(li::IsFinite(li::BilinearLookup(ramp, 0, dvec2(kNaN, -5.0), true)));
  EXPECT_EQ(li::BilinearLookup(ramp, 0, dvec2(kNaN, 7.0), false), dvec3(0, 3, 0));
}

TEST(Environment, CubeMapFacesFollowTheOpenGLTable)
{
  // Major axis, then the expected (sc, tc) of the table, for each face.
  struct Face
  {
    int face;
    dvec3 major;
    dvec3 sAxis; // e along which sc grows
    dvec3 tAxis; // e along which tc grows
  } faces[] = {
    { 0, dvec3(1, 0, 0), dvec3(0, 0, -1), dvec3(0, -1, 0) },
    { 1, dvec3(-1, 0, 0), dvec3(0, 0, 1), dvec3(0, -1, 0) },
    { 2, dvec3(0, 1, 0), dvec3(1, 0, 0), dvec3(0, 0, 1) },
    { 3, dvec3(0, -1, 0), dvec3(1, 0, 0), dvec3(0, 0, -1) },
    { 4, dvec3(0, 0, 1), dvec3(1, 0, 0), dvec3(0, -1, 0) },
    { 5, dvec3(0, 0, -1), dvec3(-1, 0, 0), dvec3(0, -1, 0) },
  };
  const li::EnvironmentImage ramp = Ramp(li::EnvironmentLayout::CubeMap, 4, 4, 6);
  const double a = 1.0 - std::ldexp(1.0, -10); // inside the face, no tie
  for (const Face& f : faces)
  {
    const li::CubeMapCoordinate<double> centre = li::CubeMapCoordinates(f.major);
    EXPECT_EQ(centre.face, f.face);
    EXPECT_EQ(centre.st, dvec2(0.5, 0.5)) << "face " << f.face;
    EXPECT_EQ(li::BilinearLookup(ramp, centre.face, centre.st, false), dvec3(1.5, 1.5, f.face));
    for (double sSign : { -1.0, 1.0 })
    {
      for (double tSign : { -1.0, 1.0 })
      {
        const dvec3 e = 3.0 * (f.major + a * (sSign * f.sAxis + tSign * f.tAxis));
        const li::CubeMapCoordinate<double> corner = li::CubeMapCoordinates(e);
        const std::string what = "face " + std::to_string(f.face) + " corner " + Str(e);
        EXPECT_EQ(corner.face, f.face) << what;
        EXPECT_EQ(corner.st, dvec2(0.5 * (sSign * a + 1), 0.5 * (tSign * a + 1))) << what;
        // The corner texel (edges clamp, no wrap).
        const dvec3 expected(sSign > 0 ? 3 : 0, tSign > 0 ? 3 : 0, f.face);
        EXPECT_EQ(li::BilinearLookup(ramp, corner.face, corner.st, false), expected) << what;
      }
    }
  }
  // Ties go to x, then y.
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(1, 1, 1)).face, 0);
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(-1, -1, 1)).face, 1);
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(0, 1, -1)).face, 2);
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(0, -1, 1)).face, 3);
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(0)).face, 0);
  EXPECT_EQ(li::CubeMapCoordinates(dvec3(0)).st, dvec2(0.5));
  // Through SampleEnvironment with the default frame, e = (d.z, d.y, d.x):
  // world +z is the +X face, world +x the +Z face.
  EXPECT_EQ(Sample(ramp, Frame{}, dvec3(0, 0, 1)), dvec3(1.5, 1.5, 0));
  EXPECT_EQ(Sample(ramp, Frame{}, dvec3(1, 0, 0)), dvec3(1.5, 1.5, 4));
  EXPECT_EQ(Sample(ramp, Frame{}, dvec3(0, -1, 0)), dvec3(1.5, 1.5, 3));
}

TEST(Environment, SrgbToLinear)
{
  EXPECT_EQ(li::SrgbToLinear(0.0), 0.0);
  EXPECT_EQ(li::SrgbToLinear(1.0), 1.0);
  EXPECT_EQ(li::SrgbToLinear(0.04045), 0.04045 / 12.92);
  EXPECT_EQ(li::SrgbToLinear(0.02), 0.02 / 12.92);
  EXPECT_NEAR(li::SrgbToLinear(0.5), 0.21404114048223255, 1e-15);
  EXPECT_NEAR(li::SrgbToLinear(128.0 / 255.0), 0.21586050011389926, 1e-15);
  // The two branches meet at the threshold (to the formula's 4 digits).
  EXPECT_NEAR(li::SrgbToLinear(0.0404501), li::SrgbToLinear(0.04045), 1e-7);
  EXPECT_NEAR(li::SrgbToLinear(0.5f), 0.21404114f, 1e-7f);
}

TEST(Environment, PrepareChannelsAndEncodings)
{
  li::EnvironmentImage image;
  li::EnvironmentImage::Source source;
  source.width = 2;
  source.height = 1;
  // 1 channel: grey replicated.
  const float grey[] = { 0.25f, 3.0f };
  source.channels = 1;
  source.data[0] = grey;
  ASSERT_EQ(image.Prepare(source).status, li::Status::Ok);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(0.25f));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(3.0f));
  // 2 channels: grey and alpha, alpha ignored (even a NaN one).
  const float greyAlpha[] = { 0.5f, 0.0f, 2.0f, std::nanf("") };
  source.channels = 2;
  source.data[0] = greyAlpha;
  li::EnvironmentImage::Report report = image.Prepare(source);
  EXPECT_EQ(report.nonFiniteTexels, 0u);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(0.5f));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(2.0f));
  // 4 channels: alpha ignored.
  const float rgba[] = { 0.1f, 0.2f, 0.3f, 0.0f, 4.0f, 5.0f, 6.0f, 1.0f };
  source.channels = 4;
  source.data[0] = rgba;
  ASSERT_EQ(image.Prepare(source).status, li::Status::Ok);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(4.0f, 5.0f, 6.0f));
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.faces, 1);
  // 8-bit sRGB: decoded to linear.
  const unsigned char srgb[] = { 0, 128, 255, 10, 200, 64 };
  source.channels = 3;
  source.srgb8 = true;
  source.data[0] = srgb;
  ASSERT_EQ(image.Prepare(source).status, li::Status::Ok);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(0.0f, float(li::SrgbToLinear(128.0 / 255.0)), 1.0f));
  EXPECT_EQ(image.Texel(0, 1, 0).x, float(li::SrgbToLinear(10.0 / 255.0)));
  EXPECT_EQ(image.Texel(0, 1, 0).y, float(li::SrgbToLinear(200.0 / 255.0)));
  EXPECT_NEAR(image.Texel(0, 1, 0).z, 0.05126945837404324, 1e-7);
  // 8-bit grey with alpha.
  const unsigned char srgbGrey[] = { 128, 0, 255, 7 };
  source.channels = 2;
  source.data[0] = srgbGrey;
  ASSERT_EQ(image.Prepare(source).status, li::Status::Ok);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(float(li::SrgbToLinear(128.0 / 255.0))));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(1.0f));
}

TEST(Environment, PrepareReplacesAndCountsNonFiniteTexels)
{
  const float nan = std::nanf("");
  const float inf = std::numeric_limits<float>::infinity();
  // 4 texels of 3 channels: a NaN, a clean one, a -Inf, an Inf and a NaN in one.
  const float pixels[] = { 1, nan, 2, 0.5f, 0.25f, 0.125f, -inf, 0, 0, inf, 1, nan };
  li::EnvironmentImage::Source source;
  source.width = 2;
  source.height = 2;
  source.channels = 3;
  source.data[0] = pixels;
  li::EnvironmentImage image;
  const li::EnvironmentImage::Report report = image.Prepare(source);
  EXPECT_EQ(report.status, li::Status::Ok);
  EXPECT_EQ(report.nonFiniteTexels, 3u);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(0));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(image.Texel(0, 0, 1), glm::vec3(0));
  EXPECT_EQ(image.Texel(0, 1, 1), glm::vec3(0));
  for (float t : image.texels)
  {
    EXPECT_TRUE(std::isfinite(t));
  }
}

TEST(Environment, PrepareHalvesUntilItFits)
{
  // 5 x 3, red = i + 10 j: 5x3 -> 3x2 -> 2x1 for a limit of 2.
  std::vector<float> pixels;
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 5; ++i)
    {
      for (const float c : { float(i + 10 * j), 1.0f, float(j) })
      {
        pixels.push_back(c);
      }
    }
  }
  li::EnvironmentImage::Source source;
  source.width = 5;
  source.height = 3;
  source.data[0] = pixels.data();
  li::EnvironmentImage image;
  source.maximumSize = 5;
  li::EnvironmentImage::Report report = image.Prepare(source);
  EXPECT_EQ(report.halvings, 0);
  EXPECT_EQ(image.width, 5);
  source.maximumSize = 4;
  report = image.Prepare(source);
  ASSERT_EQ(report.status, li::Status::Ok);
  EXPECT_EQ(report.halvings, 1);
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  // Boxes: (0..1, 0..1), (2..3, 0..1), (4, 0..1), (0..1, 2), (2..3, 2), (4, 2).
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(5.5f, 1.0f, 0.5f));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(7.5f, 1.0f, 0.5f));
  EXPECT_EQ(image.Texel(0, 2, 0), glm::vec3(9.0f, 1.0f, 0.5f));
  EXPECT_EQ(image.Texel(0, 0, 1), glm::vec3(20.5f, 1.0f, 2.0f));
  EXPECT_EQ(image.Texel(0, 2, 1), glm::vec3(24.0f, 1.0f, 2.0f));
  source.maximumSize = 2;
  report = image.Prepare(source);
  EXPECT_EQ(report.halvings, 2);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 1);
  EXPECT_EQ(image.Texel(0, 0, 0), glm::vec3(14.0f, 1.0f, 1.25f));
  EXPECT_EQ(image.Texel(0, 1, 0), glm::vec3(16.5f, 1.0f, 1.25f));
  EXPECT_EQ(image.texels.size(), 6u);
  // A cube map stays six square faces, each averaged on its own.
  const li::EnvironmentImage cube = [&]
  {
    std::vector<std::vector<float>> faces(6);
    li::EnvironmentImage::Source s;
    s.layout = li::EnvironmentLayout::CubeMap;
    s.width = s.height = 5;
    s.faces = 6;
    s.maximumSize = 2;
    for (int f = 0; f < 6; ++f)
    {
      faces[f].assign(5 * 5 * 3, float(f));
      s.data[f] = faces[f].data();
    }
    li::EnvironmentImage c;
    const li::EnvironmentImage::Report r = c.Prepare(s);
    EXPECT_EQ(r.halvings, 2);
    return c;
  }();
  ASSERT_EQ(cube.width, 2);
  ASSERT_EQ(cube.height, 2);
  ASSERT_EQ(cube.faces, 6);
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_EQ(cube.Texel(f, 1, 1), glm::vec3(float(f))) << "face " << f;
  }
}

TEST(Environment, PrepareRefusesBadShapes)
{
  const float pixels[4 * 4 * 4] = {};
  struct Case
  {
    li::EnvironmentLayout layout;
    int w, h, faces, channels;
    bool nullFace;
    const char* message;
  } cases[] = {
    { li::EnvironmentLayout::Equirectangular, 0, 2, 1, 3, false, "the image is empty (0 x 2" },
    { li::EnvironmentLayout::Equirectangular, 2, -1, 1, 3, false, "the image is empty" },
    { li::EnvironmentLayout::Equirectangular, 2, 2, 1, 5, false, "has 5" },
    { li::EnvironmentLayout::Equirectangular, 2, 2, 1, 0, false, "1, 2, 3 or 4 channels" },
    { li::EnvironmentLayout::Equirectangular, 2, 2, 6, 3, false, "is one image, got 6 faces" },
    { li::EnvironmentLayout::CubeMap, 2, 2, 5, 3, false, "6 square faces of one size, got 5" },
    { li::EnvironmentLayout::CubeMap, 4, 2, 6, 3, false, "got 6 faces of 4 x 2" },
    { li::EnvironmentLayout::CubeMap, 2, 2, 6, 3, true, "face 5 has no pixels" },
    { li::EnvironmentLayout::Equirectangular, 1 << 20, 1 << 20, 1, 3, false, "too large" },
  };
  for (const Case& c : cases)
  {
    li::EnvironmentImage::Source source;
    source.layout = c.layout;
    source.width = c.w;
    source.height = c.h;
    source.faces = c.faces;
    source.channels = c.channels;
    for (int f = 0; f < 6; ++f)
    {
      source.data[f] = (c.nullFace && f == 5) ? nullptr : pixels;
    }
    li::EnvironmentImage image = MakeImage(
      li::EnvironmentLayout::Equirectangular, 1, 1, 1, [](int, int, int) { return dvec3(1); });
    const li::EnvironmentImage::Report report = image.Prepare(source);
    EXPECT_EQ(report.status, li::Status::InvalidParameter) << c.message;
    EXPECT_NE(report.error.find(c.message), std::string::npos)
      << "error \"" << report.error << "\", expected to contain \"" << c.message << "\"";
    EXPECT_TRUE(image.Empty()) << c.message;
    EXPECT_TRUE(image.texels.empty()) << c.message;
  }
}

TEST(Environment, MirrorSphereHorizonWhereTheModelPredicts)
{
  // White above the horizon, black below: E(r_v) = 0.5 exactly on it
  // (v = 0.5 is midway between rows H/2 - 1 and H/2), more above, less below.
  const int h = 32;
  const li::EnvironmentImage sky = MakeImage(li::EnvironmentLayout::Equirectangular,
    64,
    h,
    1,
    [&](int, int, int j) { return dvec3(j >= h / 2 ? 1.0 : 0.0); });
  li::Material<double> mirror;
  mirror.ka = mirror.kd = mirror.ks = dvec3(0);
  mirror.kr = dvec3(1);
  const std::vector<li::Light<double>> none;
  // A view along -z (v = +z); the environment's up tilted by beta about x:
  // up = (0, cos beta, sin beta). A normal at polar angle theta (from +z) and
  // azimuth phi reflects v to r_v = (sin 2theta cos phi, sin 2theta sin phi,
  // cos 2theta), so r_v.up = sin 2theta sin phi cos beta + cos 2theta sin beta
  // vanishes at theta* = atan2(-sin beta, sin phi cos beta) / 2 (mod pi/2).
  for (double beta : { 0.0, 0.3, -0.5, 1.0 })
  {
    li::ShadingOptions<double> o;
    o.environment = &sky;
    o.environmentFrame = MakeFrame(dvec3(0, std::cos(beta), std::sin(beta)), dvec3(1, 0, 0));
    int crossings = 0;
    for (int k = 0; k < 24; ++k)
    {
      const double phi = (k + 0.5) * 2.0 * M_PI / 24.0;
      double theta = 0.5 * std::atan2(-std::sin(beta), std::sin(phi) * std::cos(beta));
      theta = theta < 0 ? theta + M_PI / 2 : theta;
      if (theta > 1.5)
      {
        continue; // at the sphere's silhouette
      }
      ++crossings;
      auto shade = [&](double t)
      {
        li::SurfacePoint<double> p;
        p.normal = dvec3(std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi), std::cos(t));
        p.toEye = dvec3(0, 0, 1);
        const li::ShadeResult<double> r =
          li::PhongShading(p, mirror, li::Span<const li::Light<double>>(none), o);
        EXPECT_EQ(r.status, li::Status::Ok);
        return r.color.x;
      };
      const std::string at = "beta " + std::to_string(beta) + " phi " + std::to_string(phi) +
        " predicted theta " + std::to_string(theta);
      EXPECT_NEAR(shade(theta), 0.5, 1e-9) << at;
      // Which side is white: where r_v.up grows with theta.
      const double slope = 2.0 *
        (std::cos(2 * theta) * std::sin(phi) * std::cos(beta) -
          std::sin(2 * theta) * std::sin(beta));
      const double above = shade(theta + 0.01);
      const double below = shade(theta - 0.01);
      EXPECT_GT(slope > 0 ? above : below, 0.5) << at;
      EXPECT_LT(slope > 0 ? below : above, 0.5) << at;
    }
    EXPECT_GT(crossings, 12) << "beta " << beta;
  }
}

TEST(Environment, FloatAgreesWithDouble)
{
  // The GLSL twin computes in float: the float instantiation stays within
  // float rounding of the double one (away from the seam, where a rounding
  // can pick the other side of the wrap, which is continuous anyway).
  const li::EnvironmentImage smooth = MakeImage(li::EnvironmentLayout::Equirectangular,
    64,
    32,
    1,
    [](int, int i, int j) { return dvec3(std::sin(0.2 * i) + 1.5, 0.05 * j, 0.5); });
  const li::EnvironmentImage cube = MakeImage(li::EnvironmentLayout::CubeMap,
    16,
    16,
    6,
    [](int f, int i, int j) { return dvec3(f + 0.1 * i, 0.2 * j, 1.0); });
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Frame frame = MakeFrame(dvec3(0.1, 1, 0.2), dvec3(1, 0, 0.3));
  li::EnvironmentFrame<float> frameF;
  frameF.up = glm::vec3(0.1f, 1.0f, 0.2f);
  frameF.right = glm::vec3(1.0f, 0.0f, 0.3f);
  for (const li::EnvironmentImage* image : { &smooth, &cube })
  {
    for (int k = 0; k < 500; ++k)
    {
      const glm::vec3 d(float(uniform(rng)), float(uniform(rng)), float(uniform(rng)));
      const dvec3 reference = Sample(*image, frame, dvec3(d.x, d.y, d.z));
      const glm::vec3 f = li::SampleEnvironment(*image, frameF, d);
      EXPECT_TRUE(Near(dvec3(f.x, f.y, f.z), reference, 2e-4 * (1.0 + li::MaxAbs(reference))))
        << "direction " << k << " faces " << image->faces;
    }
  }
}
