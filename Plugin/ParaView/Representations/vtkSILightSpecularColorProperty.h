// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSILightSpecularColorProperty
 * @brief   server side of the Light proxy's Specular Color
 *
 * ParaView's Light proxy sets its Diffuse Color with vtkLight::SetColor, which
 * also overwrites the light's SpecularColor. This property sets SpecularColor
 * as usual and also records the value under li::vtk::SpecularColorKey() in the
 * light's vtkInformation, where the Phong mapping (li::vtk::LightSpecularColor)
 * reads it, so a later change of the diffuse colour keeps the specular colour
 * the user chose (white, the property's default, until then).
 *
 * @sa vtkSIDoubleVectorProperty
 */
#ifndef vtkSILightSpecularColorProperty_h
#define vtkSILightSpecularColorProperty_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkSIDoubleVectorProperty.h"

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkSILightSpecularColorProperty
  : public vtkSIDoubleVectorProperty
{
public:
  static vtkSILightSpecularColorProperty* New();
  vtkTypeMacro(vtkSILightSpecularColorProperty, vtkSIDoubleVectorProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSILightSpecularColorProperty() = default;
  ~vtkSILightSpecularColorProperty() override = default;

  bool Push(vtkSMMessage* message, int offset) override;

  /// Records the XML default (ParaView does not push default values), so a
  /// new light's specular colour is the property's default, white.
  bool ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element) override;

  /// Records the light's SpecularColor under li::vtk::SpecularColorKey().
  bool Record();

private:
  vtkSILightSpecularColorProperty(const vtkSILightSpecularColorProperty&) = delete;
  void operator=(const vtkSILightSpecularColorProperty&) = delete;
};

#endif
