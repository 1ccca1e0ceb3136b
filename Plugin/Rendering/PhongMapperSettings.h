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
 * setters (Shininess, UseGlobalAmbient, GlobalAmbient), which only set
 * uniforms, never do, so they rebuild neither shaders nor buffers.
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
