// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSILightSpecularColorProperty
 * @brief   server side of the Light proxy's Specular Color
 *
 * ParaView's Light proxy sets its Diffuse Color with vtkLight::SetColor, which
 * also sets the light's SpecularColor: as in VTK, the specular colour follows
 * the light's colour. The Light proxy's Separate Specular Color switch
 * (vtkSILightSeparateSpecularColorProperty) and Specular Color (this property)
 * change that only when the switch is on: then the light's SpecularColor is the
 * Specular Color, recorded under li::vtk::SpecularColorKey() in the light's
 * vtkInformation, where the Phong mapping (li::vtk::LightSpecularColor) reads
 * it, so a later change of the diffuse colour keeps it. With the switch off the
 * key is removed and SpecularColor is the diffuse colour again, until the next
 * SetColor sets both.
 *
 * Both properties keep their values in the light's vtkInformation
 * (SPECULAR_COLOR(), SEPARATE_SPECULAR_COLOR()), so they may be pushed in
 * either order.
 *
 * @sa vtkSILightSeparateSpecularColorProperty, vtkSMLightSpecularColorProperty
 */
#ifndef vtkSILightSpecularColorProperty_h
#define vtkSILightSpecularColorProperty_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkSIDoubleVectorProperty.h"

class vtkInformation;
class vtkInformationDoubleVectorKey;
class vtkInformationIntegerKey;
class vtkLight;

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkSILightSpecularColorProperty
  : public vtkSIDoubleVectorProperty
{
public:
  static vtkSILightSpecularColorProperty* New();
  vtkTypeMacro(vtkSILightSpecularColorProperty, vtkSIDoubleVectorProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The Specular Color property's last value (3 doubles), kept while the
  /// switch is off.
  static vtkInformationDoubleVectorKey* SPECULAR_COLOR();

  /// The Separate Specular Color switch (absent: off).
  static vtkInformationIntegerKey* SEPARATE_SPECULAR_COLOR();

  /// Applies the two values kept in the light's information: switch on, the
  /// light's SpecularColor and li::vtk::SpecularColorKey() are the Specular
  /// Color; off, the key is removed and SpecularColor is the DiffuseColor.
  static void Apply(vtkLight* light);

  /// The light's vtkInformation, created if absent.
  static vtkInformation* LightInformation(vtkLight* light);

  /// Keeps a pushed value of the switch (isSwitch, 1 integer) or of Specular
  /// Color (3 doubles) in the information of the light object and applies it;
  /// false and an error from property (named name) if object is no light or
  /// the values do not fit.
  static bool Receive(vtkObject* property,
    const char* name,
    vtkObjectBase* object,
    vtkSMMessage* message,
    int offset,
    bool isSwitch);

protected:
  vtkSILightSpecularColorProperty() = default;
  ~vtkSILightSpecularColorProperty() override = default;

  /// Keeps the value under SPECULAR_COLOR() and applies it (no command runs).
  bool Push(vtkSMMessage* message, int offset) override;

  /// Keeps the XML default (ParaView does not push default values).
  bool ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element) override;

private:
  vtkSILightSpecularColorProperty(const vtkSILightSpecularColorProperty&) = delete;
  void operator=(const vtkSILightSpecularColorProperty&) = delete;
};

#endif
