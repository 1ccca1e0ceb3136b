// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongAccuracy.h
 * @brief Renders a unit sphere with exact normals through vtkPhongMapper (or
 * VTK's stock mapper) and compares every pixel with the CPU twin
 * (li::PhongShading) evaluated on the exact sphere, ray-cast through the pixel
 * centres with the vtkCamera's own projection and view. Used by
 * TestPhongMapperAccuracy and BenchPhongMapper.
 */
#ifndef LI_TESTING_PHONG_ACCURACY_H
#define LI_TESTING_PHONG_ACCURACY_H

#include "vtkLight.h"
#include "vtkSmartPointer.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

class vtkCamera;
class vtkPolyData;

namespace li::testing::accuracy
{

struct AccuracyScene
{
  std::vector<vtkSmartPointer<vtkLight>> lights;
  double color[3] = { 1.0, 0.7, 0.4 };
  double ka = 0.0, kd = 0.7, ks = 0.5;
  double specularPower = 40;
  double shininess = -1; ///< the mapper's override
  double globalAmbient[3] = { 0, 0, 0 };
  bool blinn = false;
  bool perVertex = false;
  bool specialize = true;
  bool stock = false;         ///< VTK's vtkOpenGLPolyDataMapper instead
  int theta = 512, phi = 256; ///< tessellation of the sphere
  int size = 256;             ///< window width = height
  bool parallel = false;      ///< parallel projection (v = the view direction everywhere)
  int clamp = 2;              ///< vtkPhongSettings::Clamp (2: CLAMP_AUTOMATIC)
  /// Render through vtkToneMappingPass (which draws into a float target) with
  /// this ToneMappingType (-1: no pass) and Exposure; the twin's colour then
  /// goes through the pass's curve (ToneMap).
  int toneMapping = -1;
  double exposure = 1.0;
  /// The twin clamps where the shader does (-1, from the signature), or
  /// never (0) or always (1): to show that a comparison tells them apart.
  int twinClamp = -1;

  static AccuracyScene Distant();
  static AccuracyScene Point();
  static AccuracyScene Spot();
  static AccuracyScene Headlight();
  static AccuracyScene Ambient();
  static AccuracyScene Mixed();
};

struct Errors
{
  double mean[3] = { 0, 0, 0 }; ///< 0-1 scale, per channel
  double max[3] = { 0, 0, 0 };
  std::size_t pixels = 0; ///< compared (>= 2 px inside the silhouette)
  std::size_t excluded =
    0; ///< interior pixels whose ray crosses a spot cone edge within 2e-4 of the sphere
  double milliseconds = 0;      ///< median time of a frame (only when timed)
  std::string ToString() const; ///< in 1/255 units

  /// Accumulates |actual - expected| per channel for the pixel (row, col).
  void Add(const float actual[3], const glm::dvec3& expected, int row = -1, int col = -1);
  /// The pixel of the largest error, and its values (for failure messages).
  int worstRow = -1, worstCol = -1;
  glm::dvec3 worstActual{ 0.0 }, worstExpected{ 0.0 };
  /// Turns the sums of Add into means.
  void Finish();
  /// mean <= 0.5/255 and max <= 2/255 in every channel (the accuracy target).
  bool WithinTarget() const;

private:
  double sum[3] = { 0, 0, 0 };
};

/**
 * The pixel rays of `camera` (its own projection and view, inverted) in a
 * size x size window, and their first hits on the unit sphere at the origin;
 * row 0 at the top, as in a captured image.
 */
struct SphereHits
{
  int size = 0;
  glm::dvec3 eye{ 0.0 };
  std::vector<char> hit;                   ///< per pixel
  std::vector<glm::dvec3> where;           ///< the hit point, when hit
  std::vector<glm::dvec3> from, direction; ///< the ray: from + t direction, unit direction

  std::size_t Index(int row, int col) const { return std::size_t(row) * std::size_t(size) + col; }
  /// The pixel and every pixel within `margin` of it hit the sphere.
  bool Interior(int row, int col, int margin = 2) const;
};
SphereHits CastSphere(vtkCamera* camera, int size);

/// vtkToneMappingPass's curve for `type` (0 Clamp, 1 Reinhard, 2 Exponential)
/// on a linear colour c: c^2.2, the tone curve, then the power 1/2.2, as its
/// fragment shader does.
glm::dvec3 ToneMap(const glm::dvec3& c, int type, double exposure);

/// The unit sphere with exact normals n = p/|p| (vtkSphereSource's tessellation).
vtkSmartPointer<vtkPolyData> ExactSphere(int theta, int phi);

/// Renders `scene` and compares it with the CPU twin. `timedFrames` > 0 also
/// times that many further frames (median in Errors::milliseconds). The
/// twin's colour is clamped where the mapper's signature says the shader
/// clamps; `signature`, when given, receives it.
Errors Measure(const AccuracyScene& scene, int timedFrames = 0, std::string* signature = nullptr);

/// The fragment shader vtkPhongMapper generates for `scene` (renders once).
std::string FragmentSource(const AccuracyScene& scene);

} // namespace li::testing::accuracy

#endif
