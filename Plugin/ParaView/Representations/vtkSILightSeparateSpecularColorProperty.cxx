// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSILightSeparateSpecularColorProperty.h"

#include "vtkSILightSpecularColorProperty.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSILightSeparateSpecularColorProperty);

bool vtkSILightSeparateSpecularColorProperty::Push(vtkSMMessage* message, int offset)
{
  return vtkSILightSpecularColorProperty::Receive(
    this, this->GetXMLName(), this->GetVTKObject(), message, offset, true);
}

void vtkSILightSeparateSpecularColorProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
