// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongLobeSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "li/PhongTerms.h"
#include "li/Reflect.h"
#include "li/Vector.h"

#include <cmath>

vtkStandardNewMacro(vtkPhongLobeSource);

vtkPhongLobeSource::vtkPhongLobeSource()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
vtkSmartPointer<vtkDoubleArray> FieldVector(const char* name, const glm::dvec3& v)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->InsertNextTuple3(v.x, v.y, v.z);
  return array;
}

/// Two unit vectors completing the unit vector a to an orthonormal basis.
void Basis(const glm::dvec3& a, glm::dvec3& u, glm::dvec3& w)
{
  const glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, helper));
  w = glm::cross(a, u);
}
} // namespace

int vtkPhongLobeSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const li::NormalResult<double> l = li::SafeNormalize(
    glm::dvec3(this->LightDirection[0], this->LightDirection[1], this->LightDirection[2]));
  const li::NormalResult<double> n =
    li::SafeNormalize(glm::dvec3(this->Normal[0], this->Normal[1], this->Normal[2]));
  if (!l.Ok() || !n.Ok())
  {
    vtkErrorMacro(<< (l.Ok() ? "Normal" : "LightDirection") << " must be finite and non-zero ("
                  << li::ToString(l.Ok() ? n.status : l.status) << ").");
    return 0;
  }
  const glm::dvec3 r = li::Reflect(l.normal, n.normal);
  const glm::dvec3 origin(this->Origin[0], this->Origin[1], this->Origin[2]);
  const bool lit = glm::dot(l.normal, n.normal) > 0.0;

  // Sample directions v on the unit sphere in coordinates around r:
  // v = cos(phi) r + sin(phi) (cos(theta) u + sin(theta) w), phi in [0, pi].
  glm::dvec3 u, w;
  Basis(r, u, w);
  const int nt = this->ThetaResolution;
  const int np = this->PhiResolution;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto specular = vtkSmartPointer<vtkDoubleArray>::New();
  specular->SetName("Specular");
  points->Allocate(static_cast<vtkIdType>(nt) * (np + 1));
  for (int j = 0; j <= np; ++j)
  {
    const double phi = M_PI * j / np;
    for (int i = 0; i < nt; ++i)
    {
      const double theta = 2.0 * M_PI * i / nt;
      glm::dvec3 v =
        std::cos(phi) * r + std::sin(phi) * (std::cos(theta) * u + std::sin(theta) * w);
      double s = lit ? li::PhongSpecular(glm::dot(r, v), this->Shininess) : 0.0;
      if (this->ClipBelowSurface && glm::dot(v, n.normal) < 0.0)
      {
        s = 0.0;
      }
      const glm::dvec3 p = origin + this->Scale * s * v;
      points->InsertNextPoint(p.x, p.y, p.z);
      specular->InsertNextValue(s);
    }
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j < np; ++j)
  {
    for (int i = 0; i < nt; ++i)
    {
      const vtkIdType a = static_cast<vtkIdType>(j) * nt + i;
      const vtkIdType b = static_cast<vtkIdType>(j) * nt + (i + 1) % nt;
      const vtkIdType quad[4] = { a, b, b + nt, a + nt };
      polys->InsertNextCell(4, quad);
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetScalars(specular);
  output->GetFieldData()->AddArray(FieldVector("LightDirection", l.normal));
  output->GetFieldData()->AddArray(FieldVector("Normal", n.normal));
  output->GetFieldData()->AddArray(FieldVector("Reflection", r));
  return 1;
}

void vtkPhongLobeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LightDirection: " << this->LightDirection[0] << " " << this->LightDirection[1]
     << " " << this->LightDirection[2] << "\n";
  os << indent << "Normal: " << this->Normal[0] << " " << this->Normal[1] << " " << this->Normal[2]
     << "\n";
  os << indent << "Shininess: " << this->Shininess << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "ThetaResolution: " << this->ThetaResolution << "\n";
  os << indent << "PhiResolution: " << this->PhiResolution << "\n";
  os << indent << "ClipBelowSurface: " << this->ClipBelowSurface << "\n";
}
