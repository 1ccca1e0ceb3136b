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

#include <cstddef>
#include <string>
#include <vector>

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
};

/// Renders `scene` and compares it with the CPU twin. `timedFrames` > 0 also
/// times that many further frames (median in Errors::milliseconds).
Errors Measure(const AccuracyScene& scene, int timedFrames = 0);

/// The fragment shader vtkPhongMapper generates for `scene` (renders once).
std::string FragmentSource(const AccuracyScene& scene);

} // namespace li::testing::accuracy

#endif
