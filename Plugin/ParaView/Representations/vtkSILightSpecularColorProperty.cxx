// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSILightSpecularColorProperty.h"

#include "PhongMapping.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMMessage.h"

vtkStandardNewMacro(vtkSILightSpecularColorProperty);
vtkInformationKeyRestrictedMacro(vtkSILightSpecularColorProperty, SPECULAR_COLOR, DoubleVector, 3);
vtkInformationKeyMacro(vtkSILightSpecularColorProperty, SEPARATE_SPECULAR_COLOR, Integer);

vtkInformation* vtkSILightSpecularColorProperty::LightInformation(vtkLight* light)
{
  if (!light->GetInformation())
  {
    vtkNew<vtkInformation> info;
    light->SetInformation(info);
  }
  return light->GetInformation();
}

void vtkSILightSpecularColorProperty::Apply(vtkLight* light)
{
  vtkInformation* info = LightInformation(light);
  const bool separate =
    info->Has(SEPARATE_SPECULAR_COLOR()) && info->Get(SEPARATE_SPECULAR_COLOR());
  if (separate && info->Has(SPECULAR_COLOR()))
  {
    light->SetSpecularColor(info->Get(SPECULAR_COLOR()));
    info->Set(li::vtk::SpecularColorKey(), info->Get(SPECULAR_COLOR()), 3);
  }
  else
  {
    info->Remove(li::vtk::SpecularColorKey());
    light->SetSpecularColor(light->GetDiffuseColor());
  }
}

bool vtkSILightSpecularColorProperty::Receive(vtkObject* property,
  const char* name,
  vtkObjectBase* object,
  vtkSMMessage* message,
  int offset,
  bool isSwitch)
{
  vtkLight* light = vtkLight::SafeDownCast(object);
  const Variant& value = message->GetExtension(ProxyState::property, offset).value();
  const int count = isSwitch ? value.integer_size() : value.float64_size();
  const int expected = isSwitch ? 1 : 3;
  if (!light || count != expected)
  {
    vtkErrorWithObjectMacro(property,
      << name << " takes " << expected << " values of a light; got " << count << " values of a "
      << (object ? object->GetClassName() : "null pointer"));
    return false;
  }
  vtkInformation* info = LightInformation(light);
  if (isSwitch)
  {
    info->Set(SEPARATE_SPECULAR_COLOR(), value.integer(0) != 0 ? 1 : 0);
  }
  else
  {
    const double color[3] = { value.float64(0), value.float64(1), value.float64(2) };
    info->Set(SPECULAR_COLOR(), color, 3);
  }
  Apply(light);
  return true;
}

bool vtkSILightSpecularColorProperty::Push(vtkSMMessage* message, int offset)
{
  return Receive(this, this->GetXMLName(), this->GetVTKObject(), message, offset, false);
}

bool vtkSILightSpecularColorProperty::ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(proxy, element))
  {
    return false;
  }
  double defaults[3] = { 1.0, 1.0, 1.0 };
  element->GetVectorAttribute("default_values", 3, defaults);
  vtkLight* light = vtkLight::SafeDownCast(this->GetVTKObject());
  if (!light)
  {
    vtkErrorMacro(<< this->GetXMLName() << " is a property of lights, not of a "
                  << (this->GetVTKObject() ? this->GetVTKObject()->GetClassName()
                                           : "null pointer"));
    return false;
  }
  LightInformation(light)->Set(SPECULAR_COLOR(), defaults, 3);
  Apply(light);
  return true;
}

void vtkSILightSpecularColorProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
