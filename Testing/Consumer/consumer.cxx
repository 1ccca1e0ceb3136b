// The README's example: exact sphere normals from the implicit function.
#include <vtkImplicitNormals.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSphere.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkSphere> sphere;
  vtkNew<vtkImplicitNormals> normals;
  normals->SetInputConnection(source->GetOutputPort());
  normals->SetImplicitFunction(sphere);
  normals->Update();
  double p[3], n[3];
  normals->GetOutput()->GetPoint(7, p);
  normals->GetOutput()->GetPointData()->GetNormals()->GetTuple(7, n);
  const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  std::cout << "point 7 normal (" << n[0] << ", " << n[1] << ", " << n[2] << ")\n";
  return std::abs(n[0] - p[0] / r) + std::abs(n[1] - p[1] / r) + std::abs(n[2] - p[2] / r) < 1e-6
    ? 0
    : 1;
}
