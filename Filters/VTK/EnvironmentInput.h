// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EnvironmentInput.h
 * @brief The one conversion from VTK's environment data (a vtkTexture, an
 * equirectangular or cube-map one, or a vtkImageData) to the core's
 * li::EnvironmentImage, shared by the Phong mapper (GPU) and the CPU filters
 * (vtkPhongShading, vtkReflectionVectors), so that both sample the same
 * texels.
 *
 * Rules:
 * - The image is 2-D: of its three dimensions, the two that are not 1 (as
 *   vtkOpenGLTexture takes them; x before y before z), rows from row 0
 *   (v = 0, the bottom). A 3-D image is an error.
 * - The texels are the active point scalars (as for a vtkTexture), with 1 to
 *   4 components: 1 or 2 = grey (the first replicated, the second ignored as
 *   alpha), 3 = RGB, 4 = RGBA (alpha ignored). No scalars, or more than 4
 *   components, is an error.
 * - unsigned char scalars are sRGB-encoded and decoded to linear: ParaView
 *   5.11's rule (vtkPVRenderView::ConfigureTexture switches
 *   UseSRGBColorSpace on exactly for unsigned char images), applied whatever
 *   the texture's own UseSRGBColorSpace says. float and double scalars are
 *   linear radiance (double is rounded to float; a value beyond float's range
 *   becomes Inf and is replaced as below). Other unsigned integer types
 *   (unsigned short, int, long, long long) are normalized to [0, 1] by their
 *   type's maximum and linear (OpenGL's unsigned normalized textures, which
 *   have no sRGB decoding beyond 8 bits). Signed integer and other types are
 *   an error.
 * - A vtkTexture with CubeMap on has six inputs, one per face in OpenGL's
 *   order +X, -X, +Y, -Y, +Z, -Z (input ports 0..5); each must be present,
 *   square, of one size, of one scalar type and component count. Otherwise
 *   the texture's input 0 is an equirectangular image. A texture's inputs
 *   are brought up to date (their producers updated) first, as
 *   vtkTexture::Render does.
 * - Warnings (one string, parts separated by "; "): NaN or Inf texels
 *   replaced by 0, with their count; an image larger than `maximumSize`
 *   (> 0) downsampled by 2x2 box halvings, from W x H to w x h.
 *
 * Conversion reads every texel; callers that run often keep the result in an
 * EnvironmentCache, which converts again only when the texture, its images,
 * their scalars or the size limit changed (by MTime).
 */
#ifndef LI_VTK_ENVIRONMENT_INPUT_H
#define LI_VTK_ENVIRONMENT_INPUT_H

#include "LocalIlluminationFiltersModule.h" // for export macro

#include "li/Environment.h"

#include "vtkType.h" // for vtkMTimeType

#include <string>

class vtkImageData;
class vtkRenderer;
class vtkTexture;

namespace li
{
namespace vtk
{

/**
 * An equirectangular environment from a 2-D image (see the file comment for
 * the rules). Returns false with `error` (and `out` empty) when the image is
 * not one; `warning` is empty or says what was replaced or downsampled.
 * `maximumSize` > 0: halve until width and height are at most that.
 */
LOCALILLUMINATIONFILTERS_EXPORT bool EnvironmentFromImage(vtkImageData* image,
  int maximumSize,
  li::EnvironmentImage& out,
  std::string& error,
  std::string& warning);

/**
 * The environment of a texture: a cube map (CubeMap on, six inputs) or an
 * equirectangular image (input 0). As EnvironmentFromImage otherwise.
 */
LOCALILLUMINATIONFILTERS_EXPORT bool EnvironmentFromTexture(vtkTexture* texture,
  int maximumSize,
  li::EnvironmentImage& out,
  std::string& error,
  std::string& warning);

/**
 * The latest MTime of a texture, its input producers and their current
 * outputs, without updating anything (for an algorithm's GetMTime). 0 for
 * null.
 */
LOCALILLUMINATIONFILTERS_EXPORT vtkMTimeType EnvironmentTextureMTime(vtkTexture* texture);

/**
 * The frame of vtkRenderer::EnvironmentUp and EnvironmentRight (ParaView's
 * Environment North and East). Returns false with `error` naming them when
 * they have no axes (li::ValidateEnvironmentFrame).
 */
LOCALILLUMINATIONFILTERS_EXPORT bool RendererEnvironmentFrame(vtkRenderer* renderer,
  li::EnvironmentFrame<double>& out,
  std::string& error);

/**
 * A frame from up and right vectors; false with an error naming `upName` and
 * `rightName` (e.g. "EnvironmentUp") when they are not finite, up is zero or
 * right is parallel to up.
 */
LOCALILLUMINATIONFILTERS_EXPORT bool MakeEnvironmentFrame(const double up[3],
  const double right[3],
  const char* upName,
  const char* rightName,
  li::EnvironmentFrame<double>& out,
  std::string& error);

/**
 * The prepared environment of the last texture or image asked for, converted
 * again only when it changed: another object, a newer MTime of the texture,
 * of any of its input images (their scalars included), or another
 * maximumSize. The messages of the conversion are kept and returned again
 * with the cached image, so a caller reports them on every use, or only when
 * Changed() is true.
 */
class LOCALILLUMINATIONFILTERS_EXPORT EnvironmentCache
{
public:
  /// EnvironmentFromTexture, cached. Returns its result.
  bool Update(vtkTexture* texture, int maximumSize, std::string& error, std::string& warning);
  /// EnvironmentFromImage, cached. Returns its result.
  bool Update(vtkImageData* image, int maximumSize, std::string& error, std::string& warning);

  /// The prepared texels of the last Update (empty after a failure).
  const li::EnvironmentImage& Image() const { return this->Prepared; }
  /// Whether the last Update converted (true) or reused the cached texels.
  bool Changed() const { return this->LastChanged; }
  /// Forgets the cached texels.
  void Clear();

private:
  struct Key
  {
    const void* object = nullptr; ///< identity only, never dereferenced
    vtkMTimeType time = 0;        ///< latest MTime of the object and its images
    int maximumSize = 0;
    bool operator==(const Key& other) const
    {
      return this->object == other.object && this->time == other.time &&
        this->maximumSize == other.maximumSize;
    }
  };
  template<typename Object>
  using Converter = bool (*)(Object*, int, li::EnvironmentImage&, std::string&, std::string&);
  template<typename Object>
  bool Use(Object* object,
    vtkMTimeType time,
    int maximumSize,
    Converter<Object> convert,
    std::string& error,
    std::string& warning);

  Key Cached;
  bool Valid = false;
  bool Ok = false;
  bool LastChanged = false;
  std::string Error;
  std::string Warning;
  li::EnvironmentImage Prepared;
};

} // namespace vtk
} // namespace li

#endif
