// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSettings.h"

#include "vtkObjectFactory.h"
#include "vtkTexture.h"

vtkStandardNewMacro(vtkPhongSettings);

vtkPhongSettings::vtkPhongSettings() = default;

vtkPhongSettings::~vtkPhongSettings() = default;

void vtkPhongSettings::SetEnvironmentTexture(vtkTexture* texture)
{
  if (this->EnvironmentTexture != texture)
  {
    this->EnvironmentTexture = texture;
    this->Modified();
  }
}

vtkTexture* vtkPhongSettings::GetEnvironmentTexture() const
{
  return this->EnvironmentTexture;
}

void vtkPhongSettings::DeepCopy(vtkPhongSettings* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetShininess(other->Shininess);
  this->SetSpecularModel(other->SpecularModel);
  this->SetInterpolation(other->Interpolation);
  this->SetClamp(other->Clamp);
  this->SetUseGlobalAmbient(other->UseGlobalAmbient);
  this->SetGlobalAmbient(other->GlobalAmbient);
  this->SetSpecialization(other->Specialization);
  this->SetMaximumNumberOfLights(other->MaximumNumberOfLights);
  this->SetReflectivity(other->Reflectivity);
  this->SetEnvironmentTexture(other->EnvironmentTexture);
  this->SetMaximumEnvironmentSize(other->MaximumEnvironmentSize);
}

void vtkPhongSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* clamp[] = { "Off", "On", "Automatic" };
  os << indent << "Shininess: " << this->Shininess << "\n"
     << indent << "SpecularModel: " << (this->SpecularModel == PHONG ? "Phong" : "BlinnPhong")
     << "\n"
     << indent
     << "Interpolation: " << (this->Interpolation == PER_VERTEX ? "PerVertex" : "PerFragment")
     << "\n"
     << indent << "Clamp: " << clamp[this->Clamp] << "\n"
     << indent << "UseGlobalAmbient: " << this->UseGlobalAmbient << "\n"
     << indent << "GlobalAmbient: (" << this->GlobalAmbient[0] << ", " << this->GlobalAmbient[1]
     << ", " << this->GlobalAmbient[2] << ")\n"
     << indent << "Specialization: " << this->Specialization << "\n"
     << indent << "MaximumNumberOfLights: " << this->MaximumNumberOfLights << "\n"
     << indent << "Reflectivity: (" << this->Reflectivity[0] << ", " << this->Reflectivity[1]
     << ", " << this->Reflectivity[2] << ")\n"
     << indent << "EnvironmentTexture: " << this->EnvironmentTexture.Get() << "\n"
     << indent << "MaximumEnvironmentSize: " << this->MaximumEnvironmentSize << "\n";
}
