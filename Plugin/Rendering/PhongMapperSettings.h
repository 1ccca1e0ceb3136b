// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongMapperSettings.h
 * @brief The one definition of the setting API that vtkPhongMapper and
 * vtkCompositePhongMapper both declare (see vtkPhongMapper.h for each
 * setting and its default): LI_DEFINE_PHONG_MAPPER_SETTINGS, used once in
 * each class's .cxx, and li::vtk::PrintPhongSettings for their PrintSelf.
 * Not installed.
 */
#ifndef LI_VTK_PHONG_MAPPER_SETTINGS_H
#define LI_VTK_PHONG_MAPPER_SETTINGS_H

#include "PhongShaderGenerator.h"

#include "vtkIndent.h"

#include <algorithm>
#include <ostream>

namespace li
{
namespace vtk
{

/// field = value; true when that changed it.
template<typename T>
bool ChangeSetting(T& field, const T& value)
{
  if (field == value)
  {
    return false;
  }
  field = value;
  return true;
}

/// The settings and statistics in PrintSelf's format.
inline void PrintPhongSettings(std::ostream& os,
  vtkIndent indent,
  const PhongSettings& s,
  const PhongStatistics& statistics)
{
  os << indent << "Shininess: " << s.Shininess << "\n"
     << indent
     << "SpecularModel: " << (s.Specular == li::SpecularModel::Phong ? "Phong" : "BlinnPhong")
     << "\n"
     << indent << "Interpolation: " << (s.PerVertex ? "PerVertex" : "PerFragment") << "\n"
     << indent << "Clamp: " << s.Clamp << "\n"
     << indent << "UseGlobalAmbient: " << s.UseGlobalAmbient << "\n"
     << indent << "GlobalAmbient: (" << s.GlobalAmbient.x << ", " << s.GlobalAmbient.y << ", "
     << s.GlobalAmbient.z << ")\n"
     << indent << "Specialization: " << s.Specialize << "\n"
     << indent << "MaximumNumberOfLights: " << s.MaximumNumberOfLights << "\n"
     << indent << "Reflectivity: (" << s.Reflectivity.x << ", " << s.Reflectivity.y << ", "
     << s.Reflectivity.z << ")\n"
     << indent << "EnvironmentTexture: " << s.EnvironmentTexture.Get() << "\n"
     << indent << "MaximumEnvironmentSize: " << s.MaximumEnvironmentSize << "\n"
     << indent << "EnvironmentTextureSize: " << statistics.EnvironmentTextureSize[0] << " x "
     << statistics.EnvironmentTextureSize[1] << "\n"
     << indent << "ShaderRebuildCount: " << statistics.RebuildCount << "\n";
}

} // namespace vtk
} // namespace li

/**
 * Defines the setting API of a Phong mapper class `Class` (and its
 * ShallowCopy) over this->settings and this->statistics, pointers to its
 * li::vtk::PhongSettings and li::vtk::PhongStatistics (e.g. `Settings`, or
 * `Core->Settings`). Setters of what decides the generated code
 * (SpecularModel, Interpolation, Clamp, Specialization,
 * MaximumNumberOfLights) call Modified() when the value changes; value
 * setters (Shininess, UseGlobalAmbient, GlobalAmbient, Reflectivity), which
 * only set uniforms, never do, so they rebuild neither shaders nor buffers.
 * EnvironmentTexture and MaximumEnvironmentSize call Modified() when they
 * change (the environment is prepared again).
 */
#define LI_DEFINE_PHONG_MAPPER_SETTINGS(Class, settings, statistics)                               \
  void Class::SetShininess(double shininess)                                                       \
  {                                                                                                \
    (*this->settings).Shininess = shininess;                                                       \
  }                                                                                                \
  double Class::GetShininess() const                                                               \
  {                                                                                                \
    return (*this->settings).Shininess;                                                            \
  }                                                                                                \
  void Class::SetSpecularModel(int model)                                                          \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).Specular,                                         \
          model == BLINN_PHONG ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong))        \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int Class::GetSpecularModel() const                                                              \
  {                                                                                                \
    return (*this->settings).Specular == li::SpecularModel::BlinnPhong ? BLINN_PHONG : PHONG;      \
  }                                                                                                \
  void Class::SetInterpolation(int interpolation)                                                  \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).PerVertex, interpolation == PER_VERTEX))          \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int Class::GetInterpolation() const                                                              \
  {                                                                                                \
    return (*this->settings).PerVertex ? PER_VERTEX : PER_FRAGMENT;                                \
  }                                                                                                \
  void Class::SetClamp(bool clamp)                                                                 \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).Clamp, clamp))                                    \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  bool Class::GetClamp() const                                                                     \
  {                                                                                                \
    return (*this->settings).Clamp;                                                                \
  }                                                                                                \
  void Class::SetUseGlobalAmbient(bool use)                                                        \
  {                                                                                                \
    (*this->settings).UseGlobalAmbient = use;                                                      \
  }                                                                                                \
  bool Class::GetUseGlobalAmbient() const                                                          \
  {                                                                                                \
    return (*this->settings).UseGlobalAmbient;                                                     \
  }                                                                                                \
  void Class::SetGlobalAmbient(double r, double g, double b)                                       \
  {                                                                                                \
    (*this->settings).GlobalAmbient = glm::dvec3(r, g, b);                                         \
  }                                                                                                \
  void Class::GetGlobalAmbient(double rgb[3]) const                                                \
  {                                                                                                \
    rgb[0] = (*this->settings).GlobalAmbient.x;                                                    \
    rgb[1] = (*this->settings).GlobalAmbient.y;                                                    \
    rgb[2] = (*this->settings).GlobalAmbient.z;                                                    \
  }                                                                                                \
  void Class::SetSpecialization(bool specialize)                                                   \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).Specialize, specialize))                          \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  bool Class::GetSpecialization() const                                                            \
  {                                                                                                \
    return (*this->settings).Specialize;                                                           \
  }                                                                                                \
  void Class::SetMaximumNumberOfLights(int count)                                                  \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).MaximumNumberOfLights,                            \
          std::max(1, std::min(li::vtk::PhongShaderGenerator::MaximumNumberOfLights, count))))     \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int Class::GetMaximumNumberOfLights() const                                                      \
  {                                                                                                \
    return (*this->settings).MaximumNumberOfLights;                                                \
  }                                                                                                \
  void Class::SetReflectivity(double r, double g, double b)                                        \
  {                                                                                                \
    (*this->settings).Reflectivity = glm::dvec3(r, g, b);                                          \
  }                                                                                                \
  void Class::GetReflectivity(double rgb[3]) const                                                 \
  {                                                                                                \
    rgb[0] = (*this->settings).Reflectivity.x;                                                     \
    rgb[1] = (*this->settings).Reflectivity.y;                                                     \
    rgb[2] = (*this->settings).Reflectivity.z;                                                     \
  }                                                                                                \
  void Class::SetEnvironmentTexture(vtkTexture* texture)                                           \
  {                                                                                                \
    if ((*this->settings).EnvironmentTexture != texture)                                           \
    {                                                                                              \
      (*this->settings).EnvironmentTexture = texture;                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  vtkTexture* Class::GetEnvironmentTexture() const                                                 \
  {                                                                                                \
    return (*this->settings).EnvironmentTexture;                                                   \
  }                                                                                                \
  void Class::SetMaximumEnvironmentSize(int size)                                                  \
  {                                                                                                \
    if (li::vtk::ChangeSetting((*this->settings).MaximumEnvironmentSize, std::max(0, size)))       \
    {                                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int Class::GetMaximumEnvironmentSize() const                                                     \
  {                                                                                                \
    return (*this->settings).MaximumEnvironmentSize;                                               \
  }                                                                                                \
  void Class::GetEnvironmentTextureSize(int size[2]) const                                         \
  {                                                                                                \
    size[0] = (*this->statistics).EnvironmentTextureSize[0];                                       \
    size[1] = (*this->statistics).EnvironmentTextureSize[1];                                       \
  }                                                                                                \
  int Class::GetLightLimit() const                                                                 \
  {                                                                                                \
    return (*this->statistics).LightLimit;                                                         \
  }                                                                                                \
  int Class::GetShaderRebuildCount() const                                                         \
  {                                                                                                \
    return (*this->statistics).RebuildCount;                                                       \
  }                                                                                                \
  std::string Class::GetLastFragmentShaderSource() const                                           \
  {                                                                                                \
    return (*this->statistics).LastFragmentSource;                                                 \
  }                                                                                                \
  std::string Class::GetLastVertexShaderSource() const                                             \
  {                                                                                                \
    return (*this->statistics).LastVertexSource;                                                   \
  }                                                                                                \
  std::string Class::GetShaderSignature() const                                                    \
  {                                                                                                \
    return (*this->statistics).LastSignature;                                                      \
  }                                                                                                \
  void Class::ShallowCopy(vtkAbstractMapper* mapper)                                               \
  {                                                                                                \
    if (auto* other = Class::SafeDownCast(mapper))                                                 \
    {                                                                                              \
      (*this->settings) = *other->settings; /* the settings, not the statistics */                 \
      this->Modified();                                                                            \
    }                                                                                              \
    this->Superclass::ShallowCopy(mapper);                                                         \
  }

#endif
