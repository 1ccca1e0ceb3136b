// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongMapping.h
 * @brief The one mapping from VTK's vtkLight, vtkProperty and vtkRenderer to
 * the lecture's model (li::Light, li::Material, global ambient), shared by
 * vtkReflectionVectors, vtkPhongShading and the Phong mapper.
 *
 * | VTK                                   | model                                      |
 * |---------------------------------------|--------------------------------------------|
 * | vtkLight::Switch off                  | light absent                               |
 * | AmbientColor x Intensity              | La (light.ambient)                         |
 * | DiffuseColor x Intensity              | Ld (light.diffuse)                         |
 * | SpecularColor x Intensity             | Ls (light.specular)                        |
 * | Ld = Ls = 0                           | LightType::Ambient (contributes ka La only) |
 * | Positional and ConeAngle < 90         | LightType::Spot                            |
 * | Positional, ConeAngle >= 90           | LightType::Point                           |
 * | not Positional                        | LightType::Distant                         |
 * | Position (world, see below)           | light.position (point, spot)               |
 * | Position - FocalPoint                 | light.toLight, towards the light (distant) |
 * | FocalPoint - Position                 | light.spotAxis, the way it shines (spot)   |
 * | AttenuationValues (a, b, c)           | light.attenuation, 1/(a + b q + c q^2)     |
 * | ConeAngle (half angle, degrees)       | light.cosCutoff = cos(ConeAngle)           |
 * | Exponent                              | light.spotExponent                         |
 * | Headlight                             | Position = camera position, FocalPoint = camera focal
 * point | | CameraLight                           | Position, FocalPoint mapped by
 * vtkCamera::GetCameraLightTransformMatrix() | | SceneLight                            |
 * GetTransformedPosition/FocalPoint (TransformMatrix if set) | | vtkProperty Ambient x AmbientColor
 * | ka                                         | | vtkProperty Diffuse x DiffuseColor    | kd | |
 * vtkProperty Specular x SpecularColor  | ks                                         | |
 * vtkProperty SpecularPower, or override | shininess (override >= 0 is not clamped)  | |
 * vtkRenderer::Ambient                  | global ambient G                           |
 *
 * VTK's own OpenGL lighting ignores AmbientColor, SpecularColor and
 * vtkRenderer::Ambient; this mapping honours all three.
 *
 * Validation: every numeric field of the light must be finite, Intensity and
 * the colours non-negative; then, for the type the light maps to, the core's
 * li::ValidateLight (attenuation finite, non-negative, not all zero; non-zero
 * direction) and VTK-level checks (ConeAngle in (0, 90) for a spot, Exponent
 * >= 0). Error messages name the VTK field, e.g.
 * "ConeAngle must be in (0, 90) degrees, got -5"; ConvertLights prefixes them
 * with the light's index and type: "light 2 (spot): ...".
 */
#ifndef LI_VTK_PHONG_MAPPING_H
#define LI_VTK_PHONG_MAPPING_H

#include "LocalIlluminationFiltersModule.h" // for export macro

#include "li/PhongShading.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

class vtkCamera;
class vtkLight;
class vtkLightCollection;
class vtkProperty;
class vtkInformationDoubleVectorKey;
class vtkRenderer;

namespace li
{
namespace vtk
{

/// World-space lights of the model from a VTK light. Headlights and camera lights are resolved with
/// `camera` (may be null only if the light is a scene light). Switch off => returns true with
/// `present = false`. Returns false and sets `error` (naming the field, e.g. "AttenuationValues")
/// for invalid parameters.
LOCALILLUMINATIONFILTERS_EXPORT bool ConvertLight(vtkLight* light,
  vtkCamera* camera,
  li::Light<double>& out,
  bool& present,
  std::string& error);

/// All lights of a collection, switched-off ones skipped; error names the light's index and the
/// field. A null collection gives no lights.
LOCALILLUMINATIONFILTERS_EXPORT bool ConvertLights(vtkLightCollection* lights,
  vtkCamera* camera,
  std::vector<li::Light<double>>& out,
  std::string& error);

/// As above, and `collectionIndex[k]` is the index in the collection of `out[k]` (switched-off
/// lights keep their index, so output names stay stable when a light is switched).
LOCALILLUMINATIONFILTERS_EXPORT bool ConvertLights(vtkLightCollection* lights,
  vtkCamera* camera,
  std::vector<li::Light<double>>& out,
  std::vector<int>& collectionIndex,
  std::string& error);

/// ka = Ambient x AmbientColor, kd = Diffuse x DiffuseColor, ks = Specular x SpecularColor;
/// shininess = shininessOverride >= 0 ? shininessOverride : SpecularPower (the override is not
/// clamped to 128). A NaN override is an error. A null property is an error.
LOCALILLUMINATIONFILTERS_EXPORT bool ConvertMaterial(vtkProperty* property,
  double shininessOverride,
  li::Material<double>& out,
  std::string& error);

/// vtkRenderer::Ambient (global ambient G); (0,0,0) for a null renderer.
LOCALILLUMINATIONFILTERS_EXPORT glm::dvec3 GlobalAmbient(vtkRenderer* renderer);

/**
 * A light's specular colour Ls (before Intensity): the value recorded under
 * SpecularColorKey() in the light's vtkInformation when there is one, else
 * vtkLight::SpecularColor. ParaView's Light proxy sets the diffuse colour with
 * vtkLight::SetColor, which sets SpecularColor too (the highlights follow the
 * light's colour, as in VTK); when the light's Separate Specular Color is on,
 * the plugin records its Specular Color in the key so that a later diffuse
 * change does not lose it.
 */
LOCALILLUMINATIONFILTERS_EXPORT glm::dvec3 LightSpecularColor(vtkLight* light);

/// The information key of LightSpecularColor (3 doubles).
LOCALILLUMINATIONFILTERS_EXPORT vtkInformationDoubleVectorKey* SpecularColorKey();

/// The model type a VTK light maps to, from its fields alone (no validation):
/// Positional and !(ConeAngle >= 90) => Spot (so a NaN cone angle is a bad spot),
/// Positional => Point, otherwise Distant; Ambient when DiffuseColor x Intensity
/// and SpecularColor x Intensity are both black.
LOCALILLUMINATIONFILTERS_EXPORT li::LightType MappedLightType(vtkLight* light);

/// "spot", "point, headlight", "distant, camera light", ...: the mapped type and,
/// unless it is a scene light, VTK's light type. For error messages.
LOCALILLUMINATIONFILTERS_EXPORT std::string DescribeLight(vtkLight* light);

} // namespace vtk
} // namespace li

#endif
