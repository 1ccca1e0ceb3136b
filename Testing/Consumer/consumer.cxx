// The README's example: exact sphere normals from the implicit function,
// rendered offscreen by the Phong mapper with a spot light; and the
// OpenImageIO reader of LocalIllumination::IO.
#include <vtkActor.h>
#include <vtkImplicitNormals.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkOpenImageIOReader.h>
#include <vtkPhongMapper.h>
#include <vtkPhongSettings.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphere.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <iostream>
#include <string>

int main()
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkSphere> sphere;           // the exact implicit surface
  vtkNew<vtkImplicitNormals> normals; // n = grad f / |grad f|
  normals->SetInputConnection(source->GetOutputPort());
  normals->SetImplicitFunction(sphere);
  vtkNew<vtkPhongMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->GetSettings()->SetShininess(500); // beyond vtkProperty's 128
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkLight> spot; // a scene light: positional with a cone
  spot->SetPositional(true);
  spot->SetPosition(1, 1, 2);
  spot->SetConeAngle(20);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddLight(spot);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->Render();

  double p[3], n[3];
  normals->GetOutput()->GetPoint(7, p);
  normals->GetOutput()->GetPointData()->GetNormals()->GetTuple(7, n);
  const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const double error =
    std::abs(n[0] - p[0] / r) + std::abs(n[1] - p[1] / r) + std::abs(n[2] - p[2] / r);
  std::cout << "point 7 normal error " << error << ", shader rebuilds "
            << mapper->GetShaderRebuildCount() << "\n";

  // LocalIllumination::IO links OpenImageIO privately: no OIIO files here.
  vtkNew<vtkOpenImageIOReader> reader;
  const std::string extensions = reader->GetFileExtensions();
  const bool io =
    extensions.find(".exr") != std::string::npos && !reader->CanReadFile("missing.exr");
  std::cout << "OpenImageIO reader extensions: " << extensions << "\n";
  return error < 1e-6 && mapper->GetShaderRebuildCount() == 1 && io ? 0 : 1;
}
