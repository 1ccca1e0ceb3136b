// SPDX-License-Identifier: BSD-3-Clause
// The Phong model, light type by light type, against hand-computed answers.
#include "li/PhongShading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
using glm::dvec3;
using Light = li::Light<double>;
using Material = li::Material<double>;
using Options = li::ShadingOptions<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

::testing::AssertionResult ColorNear(const dvec3& actual, const dvec3& expected, double tol = 1e-14)
{
  if (li::MaxAbs(actual - expected) <= tol)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "colour (" << actual.x << ", " << actual.y << ", " << actual.z << "), expected ("
    << expected.x << ", " << expected.y << ", " << expected.z << ")";
}

Material MakeMaterial(dvec3 ka, dvec3 kd, dvec3 ks, double shininess)
{
  Material m;
  m.ka = ka;
  m.kd = kd;
  m.ks = ks;
  m.shininess = shininess;
  return m;
}

Light Distant(dvec3 towardsLight, dvec3 ld = dvec3(1), dvec3 ls = dvec3(1))
{
  Light light;
  light.type = li::LightType::Distant;
  light.toLight = towardsLight;
  light.diffuse = ld;
  light.specular = ls;
  return light;
}

Light Point(dvec3 position, dvec3 attenuation = dvec3(1, 0, 0))
{
  Light light;
  light.type = li::LightType::Point;
  light.position = position;
  light.attenuation = attenuation;
  return light;
}

Light Spot(dvec3 position, dvec3 axis, double cosCutoff, double exponent)
{
  Light light = Point(position);
  light.type = li::LightType::Spot;
  light.spotAxis = axis;
  light.cosCutoff = cosCutoff;
  light.spotExponent = exponent;
  return light;
}

li::ShadeResult<double> Shade(const li::SurfacePoint<double>& p,
  const Material& m,
  const std::vector<Light>& lights,
  const Options& o = {})
{
  return li::PhongShading(p, m, li::Span<const Light>(lights), o);
}

const li::SurfacePoint<double> kOrigin{ dvec3(0), dvec3(0, 0, 1), dvec3(0, 0, 1) };
} // namespace

TEST(PhongShading, DistantLightAt45Degrees)
{
  // n = v = z, l at 45 degrees: n.l = cos 45, r = (-1, 0, 1)/sqrt 2, r.v = cos 45.
  // alpha = 2: (r.v)^2 = 1/2. I = kd Ld cos45 + ks Ls / 2 per channel.
  const Material m = MakeMaterial(dvec3(0), dvec3(0.5, 0.4, 0.2), dvec3(0.25, 0.5, 0), 2.0);
  const std::vector<Light> lights{ Distant(dvec3(1, 0, 1), dvec3(1, 0.5, 0.25), dvec3(1, 1, 0.5)) };
  const li::ShadeResult<double> r = Shade(kOrigin, m, lights);
  ASSERT_EQ(r.status, li::Status::Ok);
  EXPECT_TRUE(ColorNear(
    r.color, dvec3(0.5 * M_SQRT1_2 + 0.125, 0.2 * M_SQRT1_2 + 0.25, 0.05 * M_SQRT1_2 + 0.0)));
}

TEST(PhongShading, DirectionNeedNotBeUnit)
{
  const Material m = MakeMaterial(dvec3(0), dvec3(1), dvec3(0), 1.0);
  const li::ShadeResult<double> a = Shade(kOrigin, m, { Distant(dvec3(1, 0, 1)) });
  const li::ShadeResult<double> b = Shade(kOrigin, m, { Distant(dvec3(7, 0, 7)) });
  EXPECT_TRUE(ColorNear(a.color, b.color));
  EXPECT_TRUE(ColorNear(a.color, dvec3(M_SQRT1_2)));
}

TEST(PhongShading, PointLightAttenuationAtSeveralDistances)
{
  // Light straight above at height q: n.l = 1, r = n, r.v = 1, so
  // I = att(q) (kd + ks) with att = 1/(1 + 0.5 q + 0.25 q^2).
  const Material m = MakeMaterial(dvec3(0), dvec3(0.3), dvec3(0.2), 8.0);
  for (double q : { 0.5, 1.0, 2.0, 10.0 })
  {
    const li::ShadeResult<double> r =
      Shade(kOrigin, m, { Point(dvec3(0, 0, q), dvec3(1, 0.5, 0.25)) });
    const double att = 1.0 / (1.0 + 0.5 * q + 0.25 * q * q);
    EXPECT_TRUE(ColorNear(r.color, dvec3(0.5 * att))) << "q = " << q;
  }
  // At q = 2 it is exactly a third.
  const li::ShadeResult<double> r =
    Shade(kOrigin, m, { Point(dvec3(0, 0, 2), dvec3(1, 0.5, 0.25)) });
  EXPECT_TRUE(ColorNear(r.color, dvec3(0.5 / 3.0)));
}

TEST(PhongShading, SpotInsideOnTheEdgeAndOutsideTheCone)
{
  // Spot at the origin shining down -z, cone cos = 0.6, exponent 2. A point
  // at (4, 0, -3) is at 5 from it and its direction has cos 0.6 with the axis:
  // exactly on the edge (3-4-5 keeps every number exact). Its normal faces
  // the light, so n.l = 1 and the colour is kd * 0.6^2.
  const Material m = MakeMaterial(dvec3(0), dvec3(0.5), dvec3(0), 1.0);
  const std::vector<Light> lights{ Spot(dvec3(0), dvec3(0, 0, -1), 0.6, 2.0) };
  const dvec3 p(4, 0, -3);
  const li::SurfacePoint<double> onEdge{ p, -p, -p };
  EXPECT_TRUE(ColorNear(Shade(onEdge, m, lights).color, dvec3(0.5 * 0.36)));

  const dvec3 inside(3, 0, -4); // cos = 0.8
  EXPECT_TRUE(ColorNear(Shade({ inside, -inside, -inside }, m, lights).color, dvec3(0.5 * 0.64)));

  const dvec3 outside(4.0001, 0, -3);
  EXPECT_TRUE(ColorNear(Shade({ outside, -outside, -outside }, m, lights).color, dvec3(0.0)));

  // Exponent 0: a hard cone, full light inside.
  const std::vector<Light> hard{ Spot(dvec3(0), dvec3(0, 0, -1), 0.6, 0.0) };
  EXPECT_TRUE(ColorNear(Shade(onEdge, m, hard).color, dvec3(0.5)));
}

TEST(PhongShading, SpotAttenuatesLikeAPointLight)
{
  const Material m = MakeMaterial(dvec3(0), dvec3(1), dvec3(0), 1.0);
  Light spot = Spot(dvec3(0, 0, 2), dvec3(0, 0, -1), 0.5, 3.0);
  spot.attenuation = dvec3(1, 0.5, 0.25);
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, { spot }).color, dvec3(1.0 / 3.0)));
}

TEST(PhongShading, GlobalAmbientOnly)
{
  const Material m = MakeMaterial(dvec3(0.5, 0.25, 1), dvec3(1), dvec3(1), 10);
  Options o;
  o.globalAmbient = dvec3(0.2, 0.4, 0.1);
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, {}, o).color, dvec3(0.1, 0.1, 0.1)));
}

TEST(PhongShading, AmbientOnlyLightIgnoresGeometry)
{
  Light ambient;
  ambient.type = li::LightType::Ambient;
  ambient.ambient = dvec3(0.2, 0.3, 0.4);
  ambient.position = dvec3(0, 0, -100); // irrelevant
  const Material m = MakeMaterial(dvec3(0.5), dvec3(1), dvec3(1), 10);
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, { ambient }).color, dvec3(0.1, 0.15, 0.2)));
  // Facing away changes nothing.
  EXPECT_TRUE(ColorNear(Shade({ dvec3(0), dvec3(0, 0, -1), dvec3(0, 0, 1) }, m, { ambient }).color,
    dvec3(0.1, 0.15, 0.2)));
}

TEST(PhongShading, LightAmbientIsNotAttenuatedNorConed)
{
  Light spot = Spot(dvec3(0, 0, 100), dvec3(1, 0, 0), 0.99, 1.0); // points away from the surface
  spot.attenuation = dvec3(0, 0, 1);
  spot.ambient = dvec3(0.5);
  const Material m = MakeMaterial(dvec3(0.5), dvec3(1), dvec3(1), 10);
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, { spot }).color, dvec3(0.25)));
}

TEST(PhongShading, LightBehindTheSurfaceGivesNoDiffuseNorSpecular)
{
  // The eye sees the mirror direction of the light (r.v would be 1 for the
  // flipped normal), yet the light is below the surface.
  const Material m = MakeMaterial(dvec3(0.1), dvec3(1), dvec3(1), 1.0);
  Light d = Distant(dvec3(0, 0, -1));
  d.ambient = dvec3(1);
  const li::SurfacePoint<double> p{ dvec3(0), dvec3(0, 0, 1), dvec3(0, 0, -1) };
  EXPECT_TRUE(ColorNear(Shade(p, m, { d }).color, dvec3(0.1)));
}

TEST(PhongShading, SumOfSeveralLights)
{
  const Material m = MakeMaterial(dvec3(0.1), dvec3(0.2, 0.3, 0.4), dvec3(0.1, 0.2, 0.3), 5.0);
  std::vector<Light> lights{ Distant(dvec3(1, 0, 1)),
    Point(dvec3(0, 3, 4), dvec3(0.5, 0.1, 0.01)),
    Spot(dvec3(1, 1, 3), dvec3(-0.2, -0.2, -1), 0.7, 4.0) };
  lights[0].ambient = dvec3(0.1, 0.2, 0.3);
  Options o;
  o.clamp = false;
  o.globalAmbient = dvec3(0.05);
  dvec3 sum = m.ka * o.globalAmbient;
  for (const Light& light : lights)
  {
    Options single = o;
    single.globalAmbient = dvec3(0);
    sum += Shade(kOrigin, m, { light }, single).color;
  }
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, lights, o).color, sum));
  EXPECT_GT(sum.x, m.ka.x * 0.05 + 0.1 * 0.1); // every light contributed something
}

TEST(PhongShading, ClampSaturatesAndCanBeSwitchedOff)
{
  const Material m = MakeMaterial(dvec3(0), dvec3(0.8, 0.8, 0.3), dvec3(0), 1.0);
  const std::vector<Light> lights{ Distant(dvec3(0, 0, 1)), Distant(dvec3(0, 0, 1)) };
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, lights).color, dvec3(1, 1, 0.6)));
  Options hdr;
  hdr.clamp = false;
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, lights, hdr).color, dvec3(1.6, 1.6, 0.6)));
}

TEST(PhongShading, BlinnPhongUsesTheHalfVector)
{
  // l at 45 degrees, v = n: h is at 22.5 degrees, n.h = cos 22.5 and
  // (n.h)^4 = ((1 + cos 45)/2)^2.
  const Material m = MakeMaterial(dvec3(0), dvec3(0), dvec3(1), 4.0);
  Options blinn;
  blinn.specular = li::SpecularModel::BlinnPhong;
  const double expected = std::pow((1.0 + M_SQRT1_2) / 2.0, 2.0);
  EXPECT_TRUE(
    ColorNear(Shade(kOrigin, m, { Distant(dvec3(1, 0, 1)) }, blinn).color, dvec3(expected)));
  // Phong on the same scene: (r.v)^4 = cos(45)^4 = 1/4.
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, { Distant(dvec3(1, 0, 1)) }).color, dvec3(0.25)));
}

TEST(PhongShading, ShininessTenThousandNeitherOverflowsNorNaNs)
{
  const Material m = MakeMaterial(dvec3(0), dvec3(0), dvec3(1), 1e4);
  // Exact mirror direction: 1.
  EXPECT_TRUE(ColorNear(Shade(kOrigin, m, { Distant(dvec3(0, 0, 1)) }).color, dvec3(1)));
  // Off the mirror direction: underflows cleanly to 0.
  const li::ShadeResult<double> r = Shade(kOrigin, m, { Distant(dvec3(1, 0, 1)) });
  EXPECT_EQ(r.color, dvec3(0));
  // Shininess 1: (r.v)^1 = cos 45.
  const Material one = MakeMaterial(dvec3(0), dvec3(0), dvec3(1), 1.0);
  EXPECT_TRUE(ColorNear(Shade(kOrigin, one, { Distant(dvec3(1, 0, 1)) }).color, dvec3(M_SQRT1_2)));
}

TEST(PhongShading, ShininessZeroIsUniformSpecularOnTheLitSide)
{
  // l = (1, 0, 1)/sqrt2 reflects to r = (-1, 0, 1)/sqrt2, orthogonal to
  // v = (1, 0, 1)/sqrt2: r.v = 0, and alpha = 0 makes it pow(0, 0) = 1.
  const Material m = MakeMaterial(dvec3(0), dvec3(0), dvec3(0.5), 0.0);
  const li::SurfacePoint<double> p{ dvec3(0), dvec3(0, 0, 1), dvec3(1, 0, 1) };
  const li::ShadeResult<double> r = Shade(p, m, { Distant(dvec3(1, 0, 1)) });
  EXPECT_TRUE(ColorNear(r.color, dvec3(0.5)));
}

TEST(PhongShading, TwoSidedFlipsANormalFacingAway)
{
  const Material m = MakeMaterial(dvec3(0), dvec3(1), dvec3(0), 1.0);
  const li::SurfacePoint<double> back{ dvec3(0), dvec3(0, 0, -1), dvec3(0, 0, 1) };
  EXPECT_TRUE(ColorNear(Shade(back, m, { Distant(dvec3(0, 0, 1)) }).color, dvec3(0)));
  Options twoSided;
  twoSided.twoSided = true;
  EXPECT_TRUE(ColorNear(Shade(back, m, { Distant(dvec3(0, 0, 1)) }, twoSided).color, dvec3(1)));
}

TEST(PhongShading, RejectsNaNAndZeroInputsWithAStatus)
{
  const Material m;
  const std::vector<Light> lights{ Distant(dvec3(0, 0, 1)) };
  li::ShadeResult<double> r =
    Shade({ dvec3(kNaN, 0, 0), dvec3(0, 0, 1), dvec3(0, 0, 1) }, m, lights);
  EXPECT_EQ(r.status, li::Status::NonFinite);
  EXPECT_EQ(r.color, dvec3(0));
  r = Shade({ dvec3(0), dvec3(0, kNaN, 1), dvec3(0, 0, 1) }, m, lights);
  EXPECT_EQ(r.status, li::Status::NonFinite);
  r = Shade({ dvec3(0), dvec3(0), dvec3(0, 0, 1) }, m, lights);
  EXPECT_EQ(r.status, li::Status::ZeroVector);
  r = Shade({ dvec3(0), dvec3(0, 0, 1), dvec3(0) }, m, lights);
  EXPECT_EQ(r.status, li::Status::ZeroVector);
  EXPECT_EQ(r.color, dvec3(0));
}

TEST(PhongShading, PointAtThePointLightGetsOnlyAmbient)
{
  Light p = Point(dvec3(0));
  p.ambient = dvec3(1);
  const Material m = MakeMaterial(dvec3(0.25), dvec3(1), dvec3(1), 1);
  const li::ShadeResult<double> r = Shade(kOrigin, m, { p });
  EXPECT_EQ(r.status, li::Status::Ok);
  EXPECT_TRUE(ColorNear(r.color, dvec3(0.25)));
}

TEST(PhongShading, OverflowIsReportedNotNaN)
{
  // Found by FuzzPhongShading: valid but extreme values (finite, non-negative)
  // make ks Ls = Inf, and Inf times a zero specular factor is NaN. The sum is
  // reported as Status::Overflow and the colour is black, clamped or not.
  const double big = std::numeric_limits<double>::max();
  Light light = Distant(dvec3(0, 0, 1), dvec3(1), dvec3(1e20, 1, big));
  ASSERT_TRUE(li::ValidateLight(light).Ok());
  const Material m = MakeMaterial(dvec3(0), dvec3(0.5), dvec3(big, 1, 1e20), 50);
  ASSERT_TRUE(li::ValidateMaterial(m).Ok());
  // The eye is opposite the reflected vector: the specular factor is 0.
  const li::SurfacePoint<double> p{ dvec3(0), dvec3(0, 0, 1), dvec3(1, 0, -0.1) };
  for (bool clamp : { true, false })
  {
    Options options;
    options.clamp = clamp;
    const std::vector<Light> lights{ light };
    const li::ShadeResult<double> r =
      li::PhongShading(p, m, li::Span<const Light>(lights), options);
    EXPECT_EQ(r.status, li::Status::Overflow) << "clamp " << clamp;
    EXPECT_TRUE(ColorNear(r.color, dvec3(0), 0)) << "clamp " << clamp;
  }
}

TEST(PhongShading, FloatAgreesWithDouble)
{
  li::Light<float> light;
  light.type = li::LightType::Point;
  light.position = glm::vec3(1, 2, 3);
  light.attenuation = glm::vec3(1, 0.1f, 0.01f);
  li::Material<float> m;
  li::SurfacePoint<float> p{ glm::vec3(0), glm::vec3(0.1f, 0.2f, 1), glm::vec3(0.3f, 0, 1) };
  const std::vector<li::Light<float>> lights{ light };
  const li::ShadeResult<float> rf =
    li::PhongShading(p, m, li::Span<const li::Light<float>>(lights), {});
  Light ld = Point(dvec3(1, 2, 3), dvec3(1, 0.1f, 0.01f));
  const Material md = MakeMaterial(dvec3(m.ka), dvec3(m.kd), dvec3(m.ks), m.shininess);
  const li::ShadeResult<double> rd =
    Shade({ dvec3(p.position), dvec3(p.normal), dvec3(p.toEye) }, md, { ld });
  EXPECT_TRUE(ColorNear(dvec3(rf.color), rd.color, 1e-6));
}

TEST(ValidateLight, AcceptsTheDefaults)
{
  for (li::LightType t : { li::LightType::Ambient, li::LightType::Point, li::LightType::Distant })
  {
    Light light;
    light.type = t;
    EXPECT_TRUE(li::ValidateLight(light).Ok()) << li::ToString(t);
  }
  EXPECT_TRUE(li::ValidateLight(Spot(dvec3(0), dvec3(0, 0, -1), 0.5, 1)).Ok());
}

TEST(ValidateLight, NamesTheInvalidField)
{
  struct Case
  {
    const char* what;
    Light light;
    li::Status status;
    const char* field;
  };
  std::vector<Case> cases;
  Light l = Point(dvec3(0), dvec3(0, 0, 0));
  cases.push_back({ "a = b = c = 0", l, li::Status::InvalidParameter, "attenuation" });
  l = Point(dvec3(0), dvec3(1, -0.1, 0));
  cases.push_back({ "negative attenuation", l, li::Status::InvalidParameter, "attenuation" });
  l = Point(dvec3(0), dvec3(1, kNaN, 0));
  cases.push_back({ "NaN attenuation", l, li::Status::NonFinite, "attenuation" });
  l = Point(dvec3(kNaN, 0, 0));
  cases.push_back({ "NaN position", l, li::Status::NonFinite, "position" });
  l = Spot(dvec3(0), dvec3(0, 0, -1), 1.0, 1.0);
  cases.push_back({ "cone angle 0", l, li::Status::InvalidParameter, "cosCutoff" });
  l = Spot(dvec3(0), dvec3(0, 0, -1), kNaN, 1.0);
  cases.push_back({ "NaN cone", l, li::Status::NonFinite, "cosCutoff" });
  l = Spot(dvec3(0), dvec3(0, 0, -1), 0.5, -1.0);
  cases.push_back({ "negative exponent", l, li::Status::InvalidParameter, "spotExponent" });
  l = Spot(dvec3(0), dvec3(0), 0.5, 1.0);
  cases.push_back({ "zero spot axis", l, li::Status::InvalidParameter, "spotAxis" });
  l = Distant(dvec3(0, kNaN, 1));
  cases.push_back({ "NaN direction", l, li::Status::NonFinite, "toLight" });
  l = Distant(dvec3(0, 0, 1), dvec3(kNaN, 0, 0));
  cases.push_back({ "NaN diffuse colour", l, li::Status::NonFinite, "diffuse" });
  l = Distant(dvec3(0, 0, 1), dvec3(1), dvec3(-1, 0, 0));
  cases.push_back({ "negative specular colour", l, li::Status::InvalidParameter, "specular" });
  l = Distant(dvec3(0, 0, 1));
  l.ambient = dvec3(0, 0, std::numeric_limits<double>::infinity());
  cases.push_back({ "Inf ambient colour", l, li::Status::NonFinite, "ambient" });
  for (const Case& c : cases)
  {
    const li::ParameterCheck check = li::ValidateLight(c.light);
    EXPECT_EQ(check.status, c.status) << c.what;
    EXPECT_STREQ(check.field, c.field) << c.what;
  }
}

TEST(ValidateMaterial, NamesTheInvalidField)
{
  Material m;
  EXPECT_TRUE(li::ValidateMaterial(m).Ok());
  m.shininess = -1;
  EXPECT_STREQ(li::ValidateMaterial(m).field, "shininess");
  m = Material();
  m.kd = dvec3(kNaN);
  EXPECT_EQ(li::ValidateMaterial(m).status, li::Status::NonFinite);
  EXPECT_STREQ(li::ValidateMaterial(m).field, "kd");
  m = Material();
  m.shininess = 1e6; // unbounded, unlike vtkProperty's 128
  EXPECT_TRUE(li::ValidateMaterial(m).Ok());
}
