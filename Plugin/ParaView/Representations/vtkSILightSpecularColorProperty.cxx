// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSILightSpecularColorProperty.h"

#include "PhongMapping.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"

vtkStandardNewMacro(vtkSILightSpecularColorProperty);

bool vtkSILightSpecularColorProperty::Push(vtkSMMessage* message, int offset)
{
  return this->Superclass::Push(message, offset) && this->Record();
}

bool vtkSILightSpecularColorProperty::ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(proxy, element))
  {
    return false;
  }
  double defaults[3] = { 1.0, 1.0, 1.0 };
  element->GetVectorAttribute("default_values", 3, defaults);
  if (vtkLight* light = vtkLight::SafeDownCast(this->GetVTKObject()))
  {
    light->SetSpecularColor(defaults);
  }
  return this->Record();
}

bool vtkSILightSpecularColorProperty::Record()
{
  vtkLight* light = vtkLight::SafeDownCast(this->GetVTKObject());
  if (!light)
  {
    vtkErrorMacro("Specular Color is a property of lights, but its object is a "
      << (this->GetVTKObject() ? this->GetVTKObject()->GetClassName() : "null pointer"));
    return false;
  }
  if (!light->GetInformation())
  {
    vtkNew<vtkInformation> info;
    light->SetInformation(info);
  }
  light->GetInformation()->Set(li::vtk::SpecularColorKey(), light->GetSpecularColor(), 3);
  return true;
}

void vtkSILightSpecularColorProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
