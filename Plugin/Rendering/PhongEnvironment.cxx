// SPDX-License-Identifier: BSD-3-Clause
#include "PhongEnvironment.h"

#include "EnvironmentInput.h"

#include "vtk_glew.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTexture.h"
#include "vtkTextureObject.h"

#include <algorithm>

namespace li
{
namespace vtk
{
const char* ToString(EnvironmentKind kind)
{
  switch (kind)
  {
    case EnvironmentKind::Equirectangular:
      return "equirectangular";
    case EnvironmentKind::CubeMap:
      return "cube-map";
    case EnvironmentKind::None:
      break;
  }
  return "none";
}

PhongEnvironment::PhongEnvironment() = default;
PhongEnvironment::~PhongEnvironment() = default;

EnvironmentKind PhongEnvironment::Update(vtkTexture* texture,
  vtkOpenGLRenderWindow* window,
  int maximumSize,
  Messages& messages)
{
  if (!texture || !window)
  {
    return EnvironmentKind::None;
  }
  // The stacked faces of a cube map must fit the driver's limit too.
  int limit = vtkTextureObject::GetMaximumTextureSize(window) / (texture->GetCubeMap() ? 6 : 1);
  if (maximumSize > 0)
  {
    limit = std::min(limit, maximumSize);
  }
  std::string error, warning;
  const bool ok = this->Cache.Update(texture, limit, error, warning);
  const bool uploaded = this->Texture && this->Texture->GetHandle() != 0 && this->Uploaded;
  if (!this->Cache.Changed() && (uploaded || !ok))
  {
    return this->Kind;
  }
  this->Kind = EnvironmentKind::None;
  this->Width = this->Height = this->Faces = 0;
  this->Uploaded = false;
  if (this->Cache.Changed())
  {
    messages.Error = ok ? std::string() : "the environment texture is not used: " + error;
    messages.Warning = warning;
  }
  const li::EnvironmentImage& image = this->Cache.Image();
  if (!ok || image.Empty())
  {
    return this->Kind;
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetInternalFormat(GL_RGB32F);
  this->Texture->SetFormat(GL_RGB);
  this->Texture->SetDataType(GL_FLOAT);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  // The prepared texels are faces one after the other, rows from row 0: as
  // one image they are the faces stacked bottom to top.
  if (!this->Texture->Create2DFromRaw(static_cast<unsigned int>(image.width),
        static_cast<unsigned int>(image.height * image.faces),
        3,
        VTK_FLOAT,
        const_cast<float*>(image.texels.data())))
  {
    messages.Error = "the environment texture could not be uploaded (" +
      std::to_string(image.width) + " x " + std::to_string(image.height * image.faces) +
      " RGB32F texels)";
    return this->Kind;
  }
  this->Uploaded = true;
  this->Width = image.width;
  this->Height = image.height;
  this->Faces = image.faces;
  this->Kind = image.layout == li::EnvironmentLayout::CubeMap ? EnvironmentKind::CubeMap
                                                              : EnvironmentKind::Equirectangular;
  return this->Kind;
}

void PhongEnvironment::Activate(vtkShaderProgram* program)
{
  if (!this->Texture || this->Kind == EnvironmentKind::None)
  {
    return;
  }
  this->Texture->Activate();
  this->Active = true;
  program->SetUniformi("li_environment", this->Texture->GetTextureUnit());
  const int size[2] = { this->Width, this->Height };
  program->SetUniform2i("li_environmentSize", size);
}

void PhongEnvironment::Deactivate()
{
  if (this->Active)
  {
    this->Texture->Deactivate();
    this->Active = false;
  }
}

void PhongEnvironment::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Active = false;
  this->Uploaded = false; // uploaded again (from the cached texels) in the next context
}

void EnvironmentBasis(const li::EnvironmentFrame<double>& frame,
  const double worldToView[16],
  float basis[9])
{
  // Column j of the map is the image of the world axis j.
  glm::dvec3 image[3];
  for (int j = 0; j < 3; ++j)
  {
    glm::dvec3 axis(0.0);
    axis[j] = 1.0;
    image[j] = li::EnvironmentDirection(frame, axis);
  }
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 row(image[0][k], image[1][k], image[2][k]); // world vector of e_k
    for (int r = 0; r < 3; ++r)
    {
      basis[3 * k + r] = static_cast<float>(worldToView[4 * r + 0] * row.x +
        worldToView[4 * r + 1] * row.y + worldToView[4 * r + 2] * row.z);
    }
  }
}

} // namespace vtk
} // namespace li
