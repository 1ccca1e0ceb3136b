// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMLightSpecularColorProperty.h"

#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMIntVectorProperty.h"
#include "vtkSMProxy.h"

#include <cstring>

vtkStandardNewMacro(vtkSMLightSpecularColorProperty);

namespace
{
/// Sets a flag for the lifetime of the guard.
struct QuietGuard
{
  explicit QuietGuard(bool& flag)
    : Flag(flag)
    , Old(flag)
  {
    flag = true;
  }
  ~QuietGuard() { this->Flag = this->Old; }
  bool& Flag;
  bool Old;
};

/// Whether a proxy's state element has a <Property name="name">.
bool HasProperty(vtkPVXMLElement* proxyElement, const char* name)
{
  for (unsigned int i = 0; i < proxyElement->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* child = proxyElement->GetNestedElement(i);
    const char* childName = child->GetAttribute("name");
    if (std::strcmp(child->GetName(), "Property") == 0 && childName &&
      std::strcmp(childName, name) == 0)
    {
      return true;
    }
  }
  return false;
}
}

void vtkSMLightSpecularColorProperty::SetSwitch(int value)
{
  vtkSMProxy* proxy = this->GetParent();
  vtkSMIntVectorProperty* separate =
    proxy ? vtkSMIntVectorProperty::SafeDownCast(proxy->GetProperty(SwitchName())) : nullptr;
  if (separate && separate->GetNumberOfElements() == 1 && separate->GetElement(0) != value)
  {
    separate->SetElement(0, value);
  }
}

void vtkSMLightSpecularColorProperty::Modified()
{
  this->Superclass::Modified();
  if (this->Ready && !this->Quiet)
  {
    this->SetSwitch(1);
  }
}

void vtkSMLightSpecularColorProperty::ResetToXMLDefaults()
{
  QuietGuard guard(this->Quiet);
  this->Superclass::ResetToXMLDefaults();
}

bool vtkSMLightSpecularColorProperty::ResetToDomainDefaults(bool use_unchecked_values)
{
  QuietGuard guard(this->Quiet);
  return this->Superclass::ResetToDomainDefaults(use_unchecked_values);
}

int vtkSMLightSpecularColorProperty::LoadState(vtkPVXMLElement* element, vtkSMProxyLocator* loader)
{
  int status = 0;
  {
    QuietGuard guard(this->Quiet);
    status = this->Superclass::LoadState(element, loader);
  }
  // A state saved before the switch existed used this colour: keep it so.
  vtkPVXMLElement* proxyElement = element ? element->GetParent() : nullptr;
  if (status && proxyElement && !HasProperty(proxyElement, SwitchName()))
  {
    this->SetSwitch(1);
  }
  return status;
}

int vtkSMLightSpecularColorProperty::ReadXMLAttributes(vtkSMProxy* parent, vtkPVXMLElement* element)
{
  const int status = this->Superclass::ReadXMLAttributes(parent, element);
  this->Ready = true;
  return status;
}

void vtkSMLightSpecularColorProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
