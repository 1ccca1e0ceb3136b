// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: vtkReflectionVectors and vtkPhongShading on polydata
// with point normals decoded from the input (FuzzMesh.h) and vtkLights with
// every field decoded (type, position, focal point, cone angle, exponent,
// attenuation, colours, intensity, switch). Checks: no crash; when a filter
// reports no error, every array it adds is finite, reflections are unit or
// (0, 0, 0), cosines lie in [-1, 1] and clamped colours in [0, 1]; when it
// reports an error, it adds no array; every input array is kept.
#include "FuzzMesh.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPhongShading.h"
#include "vtkReflectionVectors.h"

namespace
{
using namespace li::fuzz;

class ErrorFlag : public vtkCommand
{
public:
  static ErrorFlag* New() { return new ErrorFlag; }
  void Execute(vtkObject*, unsigned long, void*) override { this->Raised = true; }
  bool Raised = false;
};

vtkSmartPointer<vtkLightCollection> DecodeLights(FuzzInput& in)
{
  auto lights = vtkSmartPointer<vtkLightCollection>::New();
  const std::size_t n = in.Below(6);
  for (std::size_t i = 0; i < n; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightType(1 + static_cast<int>(in.Below(3))); // head, camera, scene
    light->SetPositional(in.Bool());
    // Every value read in input order (see FuzzInput::Plausible3).
    light->SetPosition(in.Plausible3().data());
    light->SetFocalPoint(in.Plausible3().data());
    light->SetConeAngle(in.Bool() ? 90.0 * in.PlausibleNonNegative() : in.Plausible() * 30);
    light->SetExponent(in.Plausible() * 16);
    const double attenuation[3] = {
      in.PlausibleNonNegative(), in.PlausibleNonNegative(), in.Plausible()
    };
    light->SetAttenuationValues(attenuation);
    const double ambient[3] = { in.PlausibleNonNegative(), 0.1, in.PlausibleNonNegative() };
    light->SetAmbientColor(ambient);
    const double diffuse[3] = { in.PlausibleNonNegative(), 1, in.Plausible() };
    light->SetDiffuseColor(diffuse);
    light->SetSpecularColor(1, in.PlausibleNonNegative(), 1);
    light->SetIntensity(in.Byte() < 240 ? 1.0 : in.Plausible());
    light->SetSwitch(in.Byte() < 230);
    lights->AddItem(light);
  }
  return lights;
}

/// Runs `filter` and returns whether it reported an error.
bool Run(vtkLightingAlgorithm* filter, vtkPolyData* input)
{
  vtkNew<ErrorFlag> flag;
  filter->AddObserver(vtkCommand::ErrorEvent, flag);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, flag);
  filter->SetGlobalWarningDisplay(false);
  filter->SetInputData(input);
  filter->Update();
  return flag->Raised;
}

void CheckAdded(vtkPolyData* input, vtkDataSet* output, bool error)
{
  CheckArraysKept(input, output);
  vtkPointData* pd = output->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    const char* name = pd->GetArrayName(i);
    if (!name || input->GetPointData()->GetAbstractArray(name))
    {
      continue;
    }
    if (error)
    {
      Fail(std::string("array ") + name + " added despite an error");
    }
    vtkDataArray* a = pd->GetArray(i);
    CheckFinite(a);
    const std::string s = name;
    if (s.rfind("Reflection", 0) == 0 || s == "ViewReflection")
    {
      CheckUnitOrZero(a, 1e-5);
    }
    if (s.rfind("NdotL", 0) == 0 || s.rfind("RdotV", 0) == 0)
    {
      double range[2];
      a->GetRange(range);
      if (range[0] < -1 - 1e-6 || range[1] > 1 + 1e-6)
      {
        Fail(s + " outside [-1, 1]");
      }
    }
    if (s == "PhongColor")
    {
      for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
      {
        const double v = a->GetVariantValue(k).ToDouble();
        if (v < 0 || v > 1)
        {
          Fail("clamped PhongColor outside [0, 1]: " + std::to_string(v));
        }
      }
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput in(data, size);
  vtkSmartPointer<vtkPolyData> input = DecodeMesh(in, true);
  vtkSmartPointer<vtkLightCollection> lights = DecodeLights(in);
  const double eye[3] = { in.Plausible(), in.Plausible(), in.Plausible() + 5 };

  vtkNew<vtkReflectionVectors> reflection;
  reflection->SetLights(lights);
  reflection->SetEyePosition(eye);
  reflection->SetComputeViewReflection(in.Bool());
  reflection->SetComputeNdotL(in.Byte() < 200);
  reflection->SetReportInvalid(in.Bool());
  reflection->SetOutputPrecision(static_cast<int>(in.Below(3)));
  const bool reflectionError = Run(reflection, input);
  CheckAdded(input, vtkDataSet::SafeDownCast(reflection->GetOutputDataObject(0)), reflectionError);

  vtkNew<vtkPhongShading> shading;
  shading->SetLights(lights);
  shading->SetEyePosition(eye);
  shading->SetAmbient(in.PlausibleNonNegative());
  shading->SetSpecular(in.PlausibleNonNegative());
  shading->SetShininessOverride(in.Bool() ? -1 : in.PlausibleNonNegative(1e6));
  shading->SetSpecularModel(static_cast<int>(in.Below(2)));
  shading->SetTwoSided(in.Bool());
  shading->SetGenerateUnsignedCharColors(in.Bool());
  shading->SetGlobalAmbient(in.PlausibleNonNegative(), 0.2, 0.1);
  const bool shadingError = Run(shading, input);
  CheckAdded(input, vtkDataSet::SafeDownCast(shading->GetOutputDataObject(0)), shadingError);
  return 0;
}
