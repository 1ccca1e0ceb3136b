// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMLightSpecularColorProperty.h"

#include "vtkCommand.h"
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
  {
    QuietGuard guard(this->Quiet);
    this->Superclass::ResetToXMLDefaults();
  }
  this->OnPropertyModified(nullptr, 0, const_cast<char*>(SwitchName())); // follows when off
}

bool vtkSMLightSpecularColorProperty::ResetToDomainDefaults(bool use_unchecked_values)
{
  bool changed = false;
  {
    QuietGuard guard(this->Quiet);
    changed = this->Superclass::ResetToDomainDefaults(use_unchecked_values);
  }
  this->OnPropertyModified(nullptr, 0, const_cast<char*>(SwitchName())); // follows when off
  return changed;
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
  if (parent && !this->ObserverTag)
  {
    this->ObserverTag = parent->AddObserver(vtkCommand::PropertyModifiedEvent,
      this,
      &vtkSMLightSpecularColorProperty::OnPropertyModified);
  }
  return status;
}

vtkSMLightSpecularColorProperty::~vtkSMLightSpecularColorProperty()
{
  if (vtkSMProxy* parent = this->GetParent()) // a weak pointer: null once the proxy is gone
  {
    parent->RemoveObserver(this->ObserverTag);
  }
}

void vtkSMLightSpecularColorProperty::OnPropertyModified(vtkObject*, unsigned long, void* callData)
{
  const char* name = static_cast<const char*>(callData);
  if (name && (std::strcmp(name, "DiffuseColor") == 0 || std::strcmp(name, SwitchName()) == 0))
  {
    vtkSMProxy* proxy = this->GetParent();
    vtkSMIntVectorProperty* separate =
      proxy ? vtkSMIntVectorProperty::SafeDownCast(proxy->GetProperty(SwitchName())) : nullptr;
    if (separate && separate->GetNumberOfElements() == 1 && separate->GetElement(0) == 0)
    {
      this->FollowDiffuseColor();
    }
  }
}

void vtkSMLightSpecularColorProperty::FollowDiffuseColor()
{
  vtkSMProxy* proxy = this->GetParent();
  vtkSMDoubleVectorProperty* diffuse =
    proxy ? vtkSMDoubleVectorProperty::SafeDownCast(proxy->GetProperty("DiffuseColor")) : nullptr;
  if (diffuse && diffuse->GetNumberOfElements() == 3 && this->GetNumberOfElements() == 3)
  {
    QuietGuard guard(this->Quiet);
    this->SetElements(diffuse->GetElements());
  }
}

void vtkSMLightSpecularColorProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
