// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongEnvironment.h
 * @brief The environment of the Phong mappers' mirror-reflection term on the
 * GPU: the vtkTexture prepared with li::vtk::EnvironmentFromTexture (the
 * adapter the CPU twin uses too), uploaded as float RGB texels (RGB32F,
 * nearest, read with texelFetch) to a vtkTextureObject of its own, the six
 * faces of a cube map stacked as one W x 6W image. Not installed.
 *
 * Nothing is prepared or uploaded while the term is off (kr = 0 or no
 * texture). The texture is prepared (li::vtk::EnvironmentCache) and uploaded
 * again only when the vtkTexture, one of its input images, or the size limit
 * changed (their MTime); it is bound only between SetUniforms and Finish of
 * a draw that uses the term.
 */
#ifndef LI_VTK_PHONG_ENVIRONMENT_H
#define LI_VTK_PHONG_ENVIRONMENT_H

#include "EnvironmentInput.h" // for li::vtk::EnvironmentCache

#include "li/Environment.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <string>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTexture;
class vtkTextureObject;
class vtkWindow;

namespace li
{
namespace vtk
{

/// The environment part of a shader's signature.
enum class EnvironmentKind : std::uint8_t
{
  None,            ///< no environment code, no sampler, nothing bound
  Equirectangular, ///< EquirectangularCoordinates and EquirectangularLookup
  CubeMap          ///< CubeMapCoordinates and CubeMapLookup
};

const char* ToString(EnvironmentKind kind);

/// The prepared, uploaded environment of one mapper (or composite helper).
class PhongEnvironment
{
public:
  PhongEnvironment();
  ~PhongEnvironment();
  PhongEnvironment(const PhongEnvironment&) = delete;
  PhongEnvironment& operator=(const PhongEnvironment&) = delete;

  /// What Update did, for the mapper's messages.
  struct Messages
  {
    std::string Error;   ///< the texture cannot be used (not equirectangular nor a cube map)
    std::string Warning; ///< downsampled, non-finite texels replaced
  };

  /**
   * Makes `texture` the uploaded environment (with `window`'s context
   * current) and returns its kind, None for a null or unusable texture.
   * Prepares and uploads only when the texture, its images or the limit
   * changed; `messages` are set only then. The limit is the driver's
   * GL_MAX_TEXTURE_SIZE (for a cube map, the stacked W x 6W image's), or
   * `maximumSize` when lower and > 0.
   */
  EnvironmentKind Update(vtkTexture* texture,
    vtkOpenGLRenderWindow* window,
    int maximumSize,
    Messages& messages);

  /// Binds the texture and sets li_environment and li_environmentSize.
  void Activate(vtkShaderProgram* program);
  /// Unbinds the texture if Activate bound it.
  void Deactivate();
  void ReleaseGraphicsResources(vtkWindow* window);

  /// The uploaded texture's width and height (W x 6W for a cube map), 0 when none.
  int UploadedWidth() const { return this->Width; }
  int UploadedHeight() const { return this->Height * this->Faces; }

private:
  EnvironmentCache Cache; ///< the prepared texels, converted again only when changed
  vtkSmartPointer<vtkTextureObject> Texture;
  bool Uploaded = false; ///< Texture holds the cached texels
  EnvironmentKind Kind = EnvironmentKind::None;
  int Width = 0, Height = 0, Faces = 0; ///< of the image or one face
  bool Active = false;
};

/**
 * The basis of li_environmentBasis, column-major: column k is row k of the
 * linear map d -> li::EnvironmentDirection(frame, d) (frame in world
 * coordinates, the renderer's EnvironmentUp and EnvironmentRight), turned
 * into view coordinates by `worldToView` (a rigid 4x4, row-major, VTK's view
 * transform). The GLSL EnvironmentDirection(basis, d) = d * basis is then the
 * core's function of the world direction of d.
 */
void EnvironmentBasis(const li::EnvironmentFrame<double>& frame,
  const double worldToView[16],
  float basis[9]);

} // namespace vtk
} // namespace li

#endif
