// SPDX-License-Identifier: BSD-3-Clause
// vtkPhongMapper against its CPU twin: a finely tessellated unit sphere with
// exact normals, rendered offscreen, and li::PhongShading evaluated per pixel
// by ray-casting the exact sphere through the pixel centres with the same
// camera (the vtkCamera's projection and view, inverted) and the same lights
// and material (li::vtk::ConvertLights / ConvertMaterial). On pixels at
// least 2 px inside the silhouette: mean error <= 0.5/255 and max error
// <= 2/255 per channel. VTK's stock mapper is measured on the scenes its
// model can express (one distant light, no ambient) and reported.
#include "PhongAccuracy.h"

#include <gtest/gtest.h>

#include <iostream>

using li::testing::accuracy::AccuracyScene;
using li::testing::accuracy::Errors;
using li::testing::accuracy::Measure;

namespace
{
void ExpectAccurate(const AccuracyScene& scene, const std::string& name)
{
  const Errors e = Measure(scene);
  std::cout << name << ": " << e.ToString() << "\n";
  ASSERT_GT(e.pixels, 10000u) << name << ": too few interior pixels";
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_LE(e.mean[c], 0.5 / 255.0) << name << " channel " << c << ": " << e.ToString();
    EXPECT_LE(e.max[c], 2.0 / 255.0) << name << " channel " << c << ": " << e.ToString();
  }
}
} // namespace

TEST(PhongMapperAccuracy, Distant)
{
  ExpectAccurate(AccuracyScene::Distant(), "distant");
}

TEST(PhongMapperAccuracy, Point)
{
  ExpectAccurate(AccuracyScene::Point(), "point");
}

TEST(PhongMapperAccuracy, Spot)
{
  ExpectAccurate(AccuracyScene::Spot(), "spot");
}

TEST(PhongMapperAccuracy, Headlight)
{
  ExpectAccurate(AccuracyScene::Headlight(), "headlight");
}

TEST(PhongMapperAccuracy, AmbientOnlyLightAndGlobalAmbient)
{
  ExpectAccurate(AccuracyScene::Ambient(), "ambient");
}

TEST(PhongMapperAccuracy, Mixed)
{
  ExpectAccurate(AccuracyScene::Mixed(), "mixed");
}

TEST(PhongMapperAccuracy, MixedBlinnPhong)
{
  AccuracyScene s = AccuracyScene::Mixed();
  s.blinn = true;
  ExpectAccurate(s, "mixed, Blinn-Phong");
}

TEST(PhongMapperAccuracy, HighShininess)
{
  AccuracyScene s = AccuracyScene::Distant();
  s.shininess = 5000;
  s.ks = 0.9;
  ExpectAccurate(s, "distant, shininess 5000");
}

TEST(PhongMapperAccuracy, ShininessZeroIsPowZeroZeroEqualsOne)
{
  // alpha = 0: S = 1 wherever n.l > 0, including r.v <= 0 (pow(0, 0) = 1, no NaN).
  AccuracyScene s = AccuracyScene::Distant();
  s.shininess = 0;
  s.ks = 0.2;
  s.kd = 0.5;
  ExpectAccurate(s, "distant, shininess 0");
}

TEST(PhongMapperAccuracy, ShininessAMillion)
{
  // The highlight shrinks below a pixel; pow neither overflows nor gives NaN.
  AccuracyScene s = AccuracyScene::Distant();
  s.shininess = 1e6;
  s.ks = 0.9;
  ExpectAccurate(s, "distant, shininess 1e6");
}

TEST(PhongMapperAccuracy, MixedAllFeaturesShader)
{
  AccuracyScene s = AccuracyScene::Mixed();
  s.specialize = false;
  ExpectAccurate(s, "mixed, specialization off");
}

// VTK's stock mapper on the scenes its model can express. Reported; its
// headlight shortcut (n.z for diffuse and specular) must show as an error,
// which proves the comparison sees model differences.
TEST(PhongMapperAccuracy, StockMapperFigures)
{
  AccuracyScene distant = AccuracyScene::Distant();
  distant.stock = true;
  const Errors d = Measure(distant);
  std::cout << "VTK stock mapper, one distant light, no ambient: " << d.ToString() << "\n";
  ASSERT_GT(d.pixels, 10000u);

  AccuracyScene headlight = AccuracyScene::Headlight();
  headlight.stock = true;
  const Errors h = Measure(headlight);
  std::cout << "VTK stock mapper, one headlight, no ambient: " << h.ToString() << "\n";
  EXPECT_GT(std::max(h.max[0], std::max(h.max[1], h.max[2])), 2.0 / 255.0)
    << "VTK's headlight shortcut should differ from the model: " << h.ToString();
}

// Parallel projection: the view vector is the view direction at every
// fragment (v = (0, 0, 1) in view coordinates). The twin is evaluated
// orthographically; VTK's stock mapper takes v from the fragment's position
// as in a perspective view, which moves its highlight: measured beside ours.
TEST(PhongMapperAccuracy, ParallelProjectionIsOrthographic)
{
  for (const bool perVertex : { false, true })
  {
    AccuracyScene s = AccuracyScene::Distant();
    s.parallel = true;
    s.perVertex = perVertex;
    ExpectAccurate(s, perVertex ? "parallel projection, per vertex" : "parallel projection");
  }
  AccuracyScene stock = AccuracyScene::Distant();
  stock.parallel = true;
  stock.stock = true;
  const Errors e = Measure(stock);
  std::cout << "VTK stock mapper, parallel projection, one distant light: " << e.ToString() << "\n";
  EXPECT_GT(std::max(e.max[0], std::max(e.max[1], e.max[2])), 8.0 / 255.0)
    << "VTK's parallel-projection highlight should differ from the orthographic model: "
    << e.ToString();
}

// An HDR pass (vtkToneMappingPass, which draws the scene into a float
// target, as ParaView's tone mapping does): with Clamp Automatic (the
// default) the pass gets the model's unclamped colour, as from VTK's own
// lighting; with Clamp On it gets the colour clamped to [0, 1]. A scene whose
// highlight exceeds 1 tells them apart through the pass's exponential curve.
TEST(PhongMapperAccuracy, FloatTargetGetsTheUnclampedColour)
{
  AccuracyScene s = AccuracyScene::Distant();
  s.lights[0]->SetIntensity(1.8);
  s.kd = 0.8;
  s.ks = 0.9;
  s.toneMapping = 2; // Exponential
  s.exposure = 0.4;
  std::string signature;
  const Errors automatic = Measure(s, 0, &signature);
  std::cout << "tone mapping, Clamp Automatic: " << automatic.ToString() << " (" << signature
            << ")\n";
  EXPECT_EQ((" " + signature + " ").find(" clamp "), std::string::npos)
    << "Automatic clamps nothing into a float target: " << signature;
  ExpectAccurate(s, "tone mapping, Clamp Automatic (unclamped model)");

  s.clamp = 1; // vtkPhongSettings::CLAMP_ON
  Measure(s, 0, &signature);
  EXPECT_NE((" " + signature + " ").find(" clamp "), std::string::npos) << signature;
  ExpectAccurate(s, "tone mapping, Clamp On (clamped model)");

  // The comparison tells the two apart: a clamped frame against the unclamped
  // model is off at the highlight (what Automatic's check would see if the
  // shader clamped).
  s.twinClamp = 0;
  const Errors clampedFrame = Measure(s);
  std::cout << "tone mapping, Clamp On against the unclamped model: " << clampedFrame.ToString()
            << "\n";
  EXPECT_GT(
    std::max(clampedFrame.max[0], std::max(clampedFrame.max[1], clampedFrame.max[2])), 10.0 / 255.0)
    << clampedFrame.ToString();

  // Without the pass (an 8-bit target) Automatic clamps in the shader.
  AccuracyScene plain = AccuracyScene::Distant();
  Measure(plain, 0, &signature);
  EXPECT_NE((" " + signature + " ").find(" clamp "), std::string::npos) << signature;
}
