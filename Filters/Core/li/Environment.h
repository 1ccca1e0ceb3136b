// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Environment.h
 * @brief Mirror reflection of the surroundings, beyond Phong: the environment
 * E looked up along the view reflection r_v = 2(n.v)n - v.
 *
 *   I = Phong + kr E(r_v)      (then the clamp to [0, 1], as for Phong alone)
 *
 * kr is the material's reflectivity per channel (Material::kr), E the
 * environment's linear RGB radiance in direction r_v. Every function here has
 * a GLSL twin of the same name (Plugin/Rendering/glsl/Environment.glsl): the
 * GPU and the CPU do the same arithmetic on the same texels.
 *
 * Conventions (ParaView 5.11's skybox, vtkPVRenderView with vtkSkybox):
 * - The frame: `up` (vtkRenderer::EnvironmentUp) and `right`
 *   (EnvironmentRight), made orthonormal (right loses its component along
 *   up). A ParaView 5.11 view keeps up = +Y and turns right about it with its
 *   Skybox Rotate camera manipulator; its Environment North/East properties
 *   orient only OSPRay's path tracer. A direction d is expressed in
 *   environment coordinates as e = (d.(right x up), d.up, d.right):
 *   EnvironmentDirection. This is the skybox's (floorRight, floorPlane normal,
 *   floorFront) basis as ParaView sets it (FloorRight = right x up).
 * - Equirectangular (latitude-longitude) images: u = 0.5 atan2(e.x, e.z)/pi
 *   + 0.5, v = atan2(e.y, |(e.x, e.z)|)/pi + 0.5 (vtkOpenGLSkybox's Sphere
 *   projection). u wraps (longitude), v is clamped (poles); at a pole (e.x =
 *   e.z = 0) u = 0.5. The image's row 0 is v = 0 (straight down), as in a
 *   vtkImageData and a VTK texture.
 * - Cube maps: six square faces in OpenGL's order +X, -X, +Y, -Y, +Z, -Z
 *   (vtkTexture's inputs 0..5), face and (s, t) by the OpenGL specification's
 *   major-axis table applied to e; row 0 of a face is t = 0. Bilinear lookup
 *   clamps at a face's edges (no filtering across faces).
 * - Bilinear interpolation between texel centres ((i + 0.5)/W, (j + 0.5)/H).
 *
 * Texels are linear RGB floats. EnvironmentImage::Prepare turns a file's
 * pixels into them: 8-bit images are sRGB-encoded and decoded with the sRGB
 * transfer function (as an sRGB texture is decoded by OpenGL), float images
 * are linear; 1 or 2 channels: grey (channel 0) replicated; 4 channels: alpha
 * ignored; NaN and Inf texels become 0 (all three channels) and are counted;
 * an image larger than a size limit is halved (2x2 box average) until it
 * fits: each halving makes a size s into ceil(s/2), and at an odd size the
 * last column (row) averages the one column (row) that is left, so a box of
 * 2x1, 1x2 or 1x1 texels. Both sizes are halved together (a size of 1 stays
 * 1), so a cube map's faces stay square. An equirectangular image may have
 * any size (2:1 is typical, a 1x1 image is a constant environment); a cube
 * map must have 6 square faces of one size; anything else (no texels, 0 or
 * more than 4 channels, another number of faces, a missing face) is refused
 * with an error naming the problem, and the image is left empty.
 */
#ifndef LI_ENVIRONMENT_H
#define LI_ENVIRONMENT_H

#include "li/Memory.h"
#include "li/Types.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <string>

namespace li
{

/// How an environment image maps directions to texels.
enum class EnvironmentLayout : std::uint8_t
{
  Equirectangular, ///< one latitude-longitude image, 2:1 typically
  CubeMap          ///< six square faces, OpenGL order +X, -X, +Y, -Y, +Z, -Z
};

/// The orientation of the environment in world (or view) coordinates.
template<typename T>
struct EnvironmentFrame
{
  Vec3<T> up{ T(0), T(1), T(0) };    ///< vtkRenderer::EnvironmentUp
  Vec3<T> right{ T(1), T(0), T(0) }; ///< vtkRenderer::EnvironmentRight
};

/// Status::Ok when the frame has axes: up finite and non-zero, right finite
/// with a non-zero component across up; else NonFinite or ZeroVector. A
/// frame that is not Ok makes EnvironmentDirection zero and E black.
template<typename T>
Status ValidateEnvironmentFrame(const EnvironmentFrame<T>& frame) noexcept;

/// A direction d in environment coordinates e = (d.(right x up), d.up,
/// d.right), with up and right orthonormalized first: up/|up|, then right
/// minus its component along up, normalized. d need not be unit. Zero for a
/// frame that ValidateEnvironmentFrame refuses.
template<typename T>
Vec3<T> EnvironmentDirection(const EnvironmentFrame<T>& frame, const Vec3<T>& d) noexcept;

/// (u, v) in [0, 1]^2 of a direction in environment coordinates.
template<typename T>
glm::vec<2, T, glm::defaultp> EquirectangularCoordinates(const Vec3<T>& e) noexcept;

/// A cube-map face (0..5) and (s, t) in [0, 1]^2 of a direction in
/// environment coordinates (the OpenGL major-axis table: +X sc = -z,
/// tc = -y; -X sc = z, tc = -y; +Y sc = x, tc = z; -Y sc = x, tc = -z;
/// +Z sc = x, tc = -y; -Z sc = -x, tc = -y; s = (sc/|ma| + 1)/2,
/// t = (tc/|ma| + 1)/2). Ties of |x|, |y|, |z| go to the first in the order
/// x, y, z; a zero component's sign is +. e = 0 gives face 0, (0.5, 0.5).
template<typename T>
struct CubeMapCoordinate
{
  int face = 0;
  glm::vec<2, T, glm::defaultp> st{ T(0.5) };
};
template<typename T>
CubeMapCoordinate<T> CubeMapCoordinates(const Vec3<T>& e) noexcept;

/**
 * Prepared texels of an environment: linear RGB floats, 3 per texel, row
 * after row from row 0 (v = 0), the faces of a cube map one after the other
 * (faces * width * height texels). What the GPU uploads and the CPU samples.
 */
class EnvironmentImage
{
public:
  EnvironmentLayout layout = EnvironmentLayout::Equirectangular;
  int width = 0;  ///< of the image, or of one face
  int height = 0; ///< of the image, or of one face (= width)
  int faces = 1;  ///< 1, or 6 for a cube map
  Buffer<float> texels;

  bool Empty() const noexcept { return this->width <= 0 || this->height <= 0; }

  /// Pixels as read from a file or a vtkImageData, before Prepare.
  struct Source
  {
    EnvironmentLayout layout = EnvironmentLayout::Equirectangular;
    int width = 0, height = 0, faces = 1;
    int channels = 3;         ///< 1, 2, 3 or 4
    bool srgb8 = false;       ///< uint8 data, sRGB-encoded
    const void* data[6] = {}; ///< per face: uint8 or float, rows from row 0
    int maximumSize = 0;      ///< > 0: halve until width and height <= it
  };

  /// What Prepare did, for the caller's messages.
  struct Report
  {
    Status status = Status::Ok;
    std::string error;               ///< e.g. "a cube map needs 6 square faces of one size"
    std::size_t nonFiniteTexels = 0; ///< NaN or Inf texels replaced by 0
    int halvings = 0;                ///< times the image was halved to fit maximumSize
  };

  /// Fills this image from `source` (see the file comment for the rules).
  Report Prepare(const Source& source);

  /// The texel (i, j) of `face`, i in [0, width), j in [0, height).
  Vec3<float> Texel(int face, int i, int j) const noexcept;
};

/// Bilinear lookup at (u, v) in [0, 1]^2 on one face (u and v are clamped
/// to [0, 1] first, NaN to 0): x = u W - 0.5, y = v H - 0.5 in texel units,
/// y clamped to [0, H - 1]; with `wrapU` (longitude) columns floor(x) and
/// floor(x) + 1 wrap modulo W, else x is clamped to [0, W - 1]. Weights
/// fx = x - floor(x), fy likewise, combined as a + (b - a) f (written out,
/// not GLSL's mix, so that equal texels give exactly their value), first
/// along x (rows j0 and j1) then along y. Black for an empty image
/// or a face out of range.
template<typename T>
Vec3<T> BilinearLookup(const EnvironmentImage& image,
  int face,
  const glm::vec<2, T, glm::defaultp>& uv,
  bool wrapU) noexcept;

/// E(d): the environment's radiance in world direction d (need not be unit:
/// it is normalized first). A zero or non-finite d, an empty image or a
/// degenerate frame give black. Equirectangular: BilinearLookup of face 0 at
/// EquirectangularCoordinates, u wrapping; cube map: of the face of
/// CubeMapCoordinates, clamped at its edges.
template<typename T>
Vec3<T> SampleEnvironment(const EnvironmentImage& image,
  const EnvironmentFrame<T>& frame,
  const Vec3<T>& d) noexcept;

/// The sRGB transfer function's inverse (IEC 61966-2-1): c in [0, 1].
template<typename T>
T SrgbToLinear(T c) noexcept;

} // namespace li

#endif
