// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSILightSeparateSpecularColorProperty
 * @brief   server side of the Light proxy's Separate Specular Color switch
 *
 * Keeps the switch under vtkSILightSpecularColorProperty::SEPARATE_SPECULAR_COLOR()
 * in the light's vtkInformation and applies it
 * (vtkSILightSpecularColorProperty::Apply): on, the light's specular colour
 * is the Specular Color property; off (the default), it follows the light's
 * colour as in VTK.
 *
 * @sa vtkSILightSpecularColorProperty
 */
#ifndef vtkSILightSeparateSpecularColorProperty_h
#define vtkSILightSeparateSpecularColorProperty_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkSIIntVectorProperty.h"

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkSILightSeparateSpecularColorProperty
  : public vtkSIIntVectorProperty
{
public:
  static vtkSILightSeparateSpecularColorProperty* New();
  vtkTypeMacro(vtkSILightSeparateSpecularColorProperty, vtkSIIntVectorProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSILightSeparateSpecularColorProperty() = default;
  ~vtkSILightSeparateSpecularColorProperty() override = default;

  /// Keeps the switch and applies it (no command runs).
  bool Push(vtkSMMessage* message, int offset) override;

private:
  vtkSILightSeparateSpecularColorProperty(const vtkSILightSeparateSpecularColorProperty&) = delete;
  void operator=(const vtkSILightSeparateSpecularColorProperty&) = delete;
};

#endif
