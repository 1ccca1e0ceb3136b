// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSMLightSpecularColorProperty
 * @brief   client side of the Light proxy's Specular Color
 *
 * A vtkSMDoubleVectorProperty (XML element LightSpecularColorProperty) that
 * turns its proxy's Separate Specular Color switch on when its value changes
 * (Light Inspector, Python), so a colour the user sets is the one used. While
 * the switch is off, its value follows the light's Diffuse Color (the colour
 * the highlights then take, as vtkLight::SetColor sets both), so reading it
 * tells the colour in use and setting any other colour is a change that turns
 * the switch on; setting the colour it already has changes nothing, switch
 * included, and the highlights look the same either way. Turning the switch
 * off makes it follow again. Reset to its default it leaves the switch alone. Loading a state
 * leaves the switch to the state, except for a state saved before the switch existed (no
 * SeparateSpecularColor in the light's element): there the saved Specular
 * Color was the one used, and it stays so (the switch is turned on).
 *
 * @sa vtkSILightSpecularColorProperty
 */
#ifndef vtkSMLightSpecularColorProperty_h
#define vtkSMLightSpecularColorProperty_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkSMDoubleVectorProperty.h"

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkSMLightSpecularColorProperty
  : public vtkSMDoubleVectorProperty
{
public:
  static vtkSMLightSpecularColorProperty* New();
  vtkTypeMacro(vtkSMLightSpecularColorProperty, vtkSMDoubleVectorProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the switch this property turns on.
  static const char* SwitchName() { return "SeparateSpecularColor"; }

  /// A changed value turns the switch on (not while loading or resetting).
  void Modified() override;

  void ResetToXMLDefaults() override;
  bool ResetToDomainDefaults(bool use_unchecked_values = false) override;

protected:
  vtkSMLightSpecularColorProperty() = default;
  ~vtkSMLightSpecularColorProperty() override;

  int LoadState(vtkPVXMLElement* element, vtkSMProxyLocator* loader) override;
  int ReadXMLAttributes(vtkSMProxy* parent, vtkPVXMLElement* element) override;

private:
  vtkSMLightSpecularColorProperty(const vtkSMLightSpecularColorProperty&) = delete;
  void operator=(const vtkSMLightSpecularColorProperty&) = delete;

  void SetSwitch(int value);
  /// The parent's PropertyModifiedEvent: follows Diffuse Color while the switch is off.
  void OnPropertyModified(vtkObject* caller, unsigned long event, void* callData);
  /// Copies Diffuse Color into this property, without touching the switch.
  void FollowDiffuseColor();

  bool Ready = false;            // set after ReadXMLAttributes
  bool Quiet = false;            // loading a state or resetting
  unsigned long ObserverTag = 0; // on the parent proxy's PropertyModifiedEvent
};

#endif
