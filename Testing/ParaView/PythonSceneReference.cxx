// SPDX-License-Identifier: BSD-3-Clause
// PythonSceneReference <out.png>: the scene of TestPythonPipeline.py rendered
// from C++ (vtkSphereSource -> vtkSurfaceNormals -> vtkPhongMapper, a distant
// and a positional vtkLight, offscreen, 300x300), written as PNG. The Python
// test renders the same scene through the wrapped classes and compares.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPhongMapper.h>
#include <vtkPhongSettings.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkSurfaceNormals.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: PythonSceneReference <out.png>\n";
    return 2;
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkSurfaceNormals> normals;
  normals->SetInputConnection(sphere->GetOutputPort());
  normals->SetSplitting(false);
  vtkNew<vtkPhongMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->GetSettings()->SetShininess(60.0);
  mapper->GetSettings()->SetSpecularModelToPhong();

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(0.8, 0.5, 0.3);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.5);
  property->SetSpecularColor(1.0, 1.0, 1.0);

  vtkNew<vtkLight> distant; // a scene light from (1, 1, 1)
  distant->SetLightTypeToSceneLight();
  distant->SetPositional(false);
  distant->SetPosition(1.0, 1.0, 1.0);
  distant->SetFocalPoint(0.0, 0.0, 0.0);
  distant->SetIntensity(0.8);
  vtkNew<vtkLight> point; // a bluish positional light, no cone
  point->SetLightTypeToSceneLight();
  point->SetPositional(true);
  point->SetConeAngle(180.0);
  point->SetPosition(-2.0, 1.0, 3.0);
  point->SetColor(0.3, 0.6, 1.0);
  point->SetAttenuationValues(1.0, 0.05, 0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.2);
  renderer->AutomaticLightCreationOff();
  renderer->AddLight(distant);
  renderer->AddLight(point);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  std::cout << "shader: " << mapper->GetShaderSignature() << "\n";
  return mapper->GetShaderRebuildCount() > 0 ? 0 : 1;
}
