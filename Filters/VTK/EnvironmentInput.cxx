// SPDX-License-Identifier: BSD-3-Clause
#include "EnvironmentInput.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include "li/Vector.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

namespace li
{
namespace vtk
{
namespace
{

/// One face's pixels as Prepare reads them: a pointer into the image's
/// scalars, or into `converted` when they had to be converted to float.
struct FacePixels
{
  int width = 0;
  int height = 0;
  int channels = 0;
  int dataType = VTK_VOID;
  bool srgb8 = false;
  const void* data = nullptr;
  std::vector<unsigned char> bytes; ///< copied unsigned char texels
  std::vector<float> converted;     ///< copied texels of other types
};

std::string Size(int w, int h)
{
  return std::to_string(w) + " x " + std::to_string(h);
}

bool IsUnsignedInteger(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_SHORT:
    case VTK_UNSIGNED_INT:
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      return true;
    default:
      return false;
  }
}

/// The pixels of one 2-D image; `what` names it in messages ("the image",
/// "cube-map face 3").
bool ReadFace(vtkImageData* image, const std::string& what, FacePixels& face, std::string& error)
{
  if (!image)
  {
    error = what + " is missing (no vtkImageData)";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    error = what + " has no points";
    return false;
  }
  std::array<int, 2> size{ 0, 0 };
  int n = 0;
  for (int d = 0; d < 3; ++d)
  {
    if (dims[d] != 1)
    {
      if (n == 2)
      {
        error = what + " is 3-D (" + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
          " x " + std::to_string(dims[2]) + " points); an environment is a 2-D image";
        return false;
      }
      size[static_cast<std::size_t>(n++)] = dims[d];
    }
  }
  if (n < 2)
  {
    size[1] = 1; // a row, or a single texel (a constant environment)
    size[0] = n == 1 ? size[0] : 1;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    error = what + " has no point scalars (an environment's texels are its active point scalars)";
    return false;
  }
  const vtkIdType texels = vtkIdType(size[0]) * vtkIdType(size[1]);
  if (scalars->GetNumberOfTuples() < texels)
  {
    error = what + "'s scalars \"" + std::string(scalars->GetName() ? scalars->GetName() : "") +
      "\" have " + std::to_string(scalars->GetNumberOfTuples()) + " tuples for " +
      std::to_string(texels) + " points";
    return false;
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels < 1 || channels > 4)
  {
    error = what + "'s scalars have " + std::to_string(channels) +
      " components; an environment has 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)";
    return false;
  }
  face.width = size[0];
  face.height = size[1];
  face.channels = channels;
  face.dataType = scalars->GetDataType();
  face.srgb8 = false;
  face.bytes.clear();
  face.converted.clear();
  if (auto* bytes = vtkUnsignedCharArray::FastDownCast(scalars))
  {
    face.srgb8 = true;
    face.data = bytes->GetPointer(0);
    return true;
  }
  if (auto* floats = vtkFloatArray::FastDownCast(scalars))
  {
    face.data = floats->GetPointer(0);
    return true;
  }
  const int type = scalars->GetDataType();
  const bool unsignedInteger = IsUnsignedInteger(type);
  if (type != VTK_UNSIGNED_CHAR && type != VTK_FLOAT && type != VTK_DOUBLE && !unsignedInteger)
  {
    error = what + "'s scalars are of type " + std::string(scalars->GetDataTypeAsString()) +
      "; an environment is unsigned char (sRGB), float or double (linear), or another unsigned "
      "integer type (normalized, linear)";
    return false;
  }
  // Not a plain array of unsigned char or float (double, other unsigned
  // integers, or another memory layout): copied, unsigned char as bytes
  // (still sRGB), the others as float.
  const std::size_t count = std::size_t(texels) * std::size_t(channels);
  const double scale = unsignedInteger ? 1.0 / scalars->GetDataTypeMax() : 1.0;
  face.srgb8 = type == VTK_UNSIGNED_CHAR;
  if (face.srgb8)
  {
    face.bytes.resize(count);
  }
  else
  {
    face.converted.resize(count);
  }
  std::size_t k = 0;
  for (vtkIdType t = 0; t < texels; ++t)
  {
    for (int c = 0; c < channels; ++c, ++k)
    {
      const double value = scalars->GetComponent(t, c);
      if (face.srgb8)
      {
        face.bytes[k] = static_cast<unsigned char>(value);
      }
      else
      {
        face.converted[k] = static_cast<float>(value * scale);
      }
    }
  }
  face.data = face.srgb8 ? static_cast<const void*>(face.bytes.data())
                         : static_cast<const void*>(face.converted.data());
  return true;
}

/// Prepare over faces already read, and the warning of what it did.
bool PrepareFaces(li::EnvironmentLayout layout,
  std::vector<FacePixels>& faces,
  int maximumSize,
  li::EnvironmentImage& out,
  std::string& error,
  std::string& warning)
{
  li::EnvironmentImage::Source source;
  source.layout = layout;
  source.width = faces[0].width;
  source.height = faces[0].height;
  source.faces = static_cast<int>(faces.size());
  source.channels = faces[0].channels;
  source.srgb8 = faces[0].srgb8;
  source.maximumSize = maximumSize;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    source.data[f] = faces[f].data;
  }
  const li::EnvironmentImage::Report report = out.Prepare(source);
  if (report.status != li::Status::Ok)
  {
    error = "not an environment: " + report.error;
    return false;
  }
  std::ostringstream w;
  if (report.nonFiniteTexels > 0)
  {
    w << report.nonFiniteTexels << " environment texels were NaN or Inf and were replaced by 0";
  }
  if (report.halvings > 0)
  {
    w << (report.nonFiniteTexels > 0 ? "; " : "") << "the environment was downsampled from "
      << Size(source.width, source.height) << " to " << Size(out.width, out.height) << " texels ("
      << report.halvings << " 2x2 halvings) to fit the size limit of " << maximumSize;
  }
  warning = w.str();
  return true;
}

std::string Format(const double v[3])
{
  std::ostringstream os;
  os << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return os.str();
}

/// The images of a texture, its inputs brought up to date: six for a cube
/// map, else one. A missing input is null.
std::vector<vtkImageData*> TextureImages(vtkTexture* texture)
{
  const int ports = texture->GetCubeMap() ? 6 : 1;
  std::vector<vtkImageData*> images(static_cast<std::size_t>(ports), nullptr);
  for (int p = 0; p < ports && p < texture->GetNumberOfInputPorts(); ++p)
  {
    if (texture->GetNumberOfInputConnections(p) < 1)
    {
      continue;
    }
    if (vtkAlgorithm* producer = texture->GetInputAlgorithm(p, 0))
    {
      producer->Update();
    }
    images[static_cast<std::size_t>(p)] =
      vtkImageData::SafeDownCast(texture->GetInputDataObject(p, 0));
  }
  return images;
}

/// The state of a conversion that has not run yet.
void Reset(li::EnvironmentImage& out, std::string& error, std::string& warning)
{
  out = li::EnvironmentImage{};
  error.clear();
  warning.clear();
}

vtkMTimeType LatestTime(vtkMTimeType t, const std::vector<vtkImageData*>& images)
{
  for (vtkImageData* image : images)
  {
    t = image ? std::max(t, image->GetMTime()) : t;
  }
  return t;
}
} // namespace

bool EnvironmentFromImage(vtkImageData* image,
  int maximumSize,
  li::EnvironmentImage& out,
  std::string& error,
  std::string& warning)
{
  Reset(out, error, warning);
  std::vector<FacePixels> faces(1);
  if (!ReadFace(image, "the environment image", faces[0], error))
  {
    return false;
  }
  return PrepareFaces(
    li::EnvironmentLayout::Equirectangular, faces, maximumSize, out, error, warning);
}

bool EnvironmentFromTexture(vtkTexture* texture,
  int maximumSize,
  li::EnvironmentImage& out,
  std::string& error,
  std::string& warning)
{
  Reset(out, error, warning);
  if (!texture)
  {
    error = "no environment texture";
    return false;
  }
  const std::vector<vtkImageData*> images = TextureImages(texture);
  if (!texture->GetCubeMap())
  {
    if (!images[0])
    {
      error = "the environment texture has no input image";
      return false;
    }
    return EnvironmentFromImage(images[0], maximumSize, out, error, warning);
  }
  const auto present =
    std::count_if(images.begin(), images.end(), [](vtkImageData* i) { return i != nullptr; });
  if (present < 6)
  {
    error = "the environment texture is a cube map with " + std::to_string(present) +
      " of its 6 input images (one per face, +X, -X, +Y, -Y, +Z, -Z)";
    return false;
  }
  std::vector<FacePixels> faces(6);
  for (std::size_t f = 0; f < 6; ++f)
  {
    if (!ReadFace(images[f], "cube-map face " + std::to_string(f), faces[f], error))
    {
      return false;
    }
    const FacePixels& first = faces[0];
    const FacePixels& face = faces[f];
    if (face.width != face.height || face.width != first.width)
    {
      error = "the cube map's faces must be square and of one size: face " + std::to_string(f) +
        " is " + Size(face.width, face.height) + ", face 0 " + Size(first.width, first.height);
      return false;
    }
    if (face.channels != first.channels || face.dataType != first.dataType)
    {
      error = "the cube map's faces must have one scalar type and number of components: face " +
        std::to_string(f) + " differs from face 0";
      return false;
    }
  }
  return PrepareFaces(li::EnvironmentLayout::CubeMap, faces, maximumSize, out, error, warning);
}

vtkMTimeType EnvironmentTextureMTime(vtkTexture* texture)
{
  if (!texture)
  {
    return 0;
  }
  vtkMTimeType t = texture->GetMTime();
  for (int p = 0; p < texture->GetNumberOfInputPorts(); ++p)
  {
    if (texture->GetNumberOfInputConnections(p) < 1)
    {
      continue;
    }
    if (vtkAlgorithm* producer = texture->GetInputAlgorithm(p, 0))
    {
      t = std::max(t, producer->GetMTime());
    }
    if (vtkDataObject* data = texture->GetInputDataObject(p, 0))
    {
      t = std::max(t, data->GetMTime());
    }
  }
  return t;
}

bool MakeEnvironmentFrame(const double up[3],
  const double right[3],
  const char* upName,
  const char* rightName,
  li::EnvironmentFrame<double>& out,
  std::string& error)
{
  out.up = glm::dvec3(up[0], up[1], up[2]);
  out.right = glm::dvec3(right[0], right[1], right[2]);
  switch (li::ValidateEnvironmentFrame(out))
  {
    case li::Status::Ok:
      return true;
    case li::Status::NonFinite:
      error = std::string(upName) + " " + Format(up) + " and " + rightName + " " + Format(right) +
        " must be finite";
      return false;
    default:
      error = std::string(upName) + " " + Format(up) + " must be non-zero and " + rightName + " " +
        Format(right) + " not parallel to it";
      return false;
  }
}

bool RendererEnvironmentFrame(vtkRenderer* renderer,
  li::EnvironmentFrame<double>& out,
  std::string& error)
{
  if (!renderer)
  {
    out = li::EnvironmentFrame<double>{};
    return true;
  }
  return MakeEnvironmentFrame(renderer->GetEnvironmentUp(),
    renderer->GetEnvironmentRight(),
    "the renderer's EnvironmentUp",
    "EnvironmentRight",
    out,
    error);
}

template<typename Object>
bool EnvironmentCache::Use(Object* object,
  vtkMTimeType time,
  int maximumSize,
  Converter<Object> convert,
  std::string& error,
  std::string& warning)
{
  Key key;
  key.object = object;
  key.time = time;
  key.maximumSize = maximumSize;
  this->LastChanged = !(this->Valid && key == this->Cached);
  if (this->LastChanged)
  {
    this->Ok = convert(object, maximumSize, this->Prepared, this->Error, this->Warning);
    this->Cached = key;
    this->Valid = true;
  }
  error = this->Error;
  warning = this->Warning;
  return this->Ok;
}

bool EnvironmentCache::Update(vtkTexture* texture,
  int maximumSize,
  std::string& error,
  std::string& warning)
{
  const vtkMTimeType time = texture ? LatestTime(texture->GetMTime(), TextureImages(texture)) : 0;
  return this->Use(texture, time, maximumSize, &EnvironmentFromTexture, error, warning);
}

bool EnvironmentCache::Update(vtkImageData* image,
  int maximumSize,
  std::string& error,
  std::string& warning)
{
  const vtkMTimeType time = image ? image->GetMTime() : 0;
  return this->Use(image, time, maximumSize, &EnvironmentFromImage, error, warning);
}

void EnvironmentCache::Clear()
{
  *this = EnvironmentCache{};
}

} // namespace vtk
} // namespace li
