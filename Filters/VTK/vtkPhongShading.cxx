// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongShading.h"
#include "vtkLight.h"

#include "LightingInputs.h"
#include "PhongMapping.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "li/PhongShading.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkPhongShading);

vtkCxxSetObjectMacro(vtkPhongShading, Property, vtkProperty);

vtkPhongShading::vtkPhongShading()
{
  this->Property = vtkProperty::New();
}

vtkPhongShading::~vtkPhongShading()
{
  this->SetProperty(nullptr);
}

vtkProperty* vtkPhongShading::EnsureProperty()
{
  if (!this->Property)
  {
    vtkNew<vtkProperty> property;
    this->SetProperty(property);
  }
  return this->Property;
}

// Property's MTime is part of the filter's (GetMTime), so these need no Modified().
void vtkPhongShading::SetAmbient(double ambient)
{
  this->EnsureProperty()->SetAmbient(ambient);
}

void vtkPhongShading::SetAmbientColor(double r, double g, double b)
{
  this->EnsureProperty()->SetAmbientColor(r, g, b);
}

void vtkPhongShading::SetDiffuse(double diffuse)
{
  this->EnsureProperty()->SetDiffuse(diffuse);
}

void vtkPhongShading::SetDiffuseColor(double r, double g, double b)
{
  this->EnsureProperty()->SetDiffuseColor(r, g, b);
}

void vtkPhongShading::SetSpecular(double specular)
{
  this->EnsureProperty()->SetSpecular(specular);
}

void vtkPhongShading::SetSpecularColor(double r, double g, double b)
{
  this->EnsureProperty()->SetSpecularColor(r, g, b);
}

void vtkPhongShading::SetSpecularPower(double power)
{
  this->EnsureProperty()->SetSpecularPower(power);
}

bool vtkPhongShading::UsesEnvironment()
{
  // NaN counts: it is refused at execution.
  return !(
    this->Reflectivity[0] == 0.0 && this->Reflectivity[1] == 0.0 && this->Reflectivity[2] == 0.0);
}

vtkMTimeType vtkPhongShading::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Property)
  {
    t = std::max(t, this->Property->GetMTime());
  }
  return t;
}

namespace
{
template<typename NormalT, typename PointT>
vtkIdType ShadingKernel(vtkAlgorithm* self,
  const NormalT* normals,
  const PointT* points,
  vtkIdType n,
  const li::vtk::detail::Scene& scene,
  const li::Material<double>& material,
  const li::ShadingOptions<double>& options,
  float* color,
  unsigned char* rgb,
  unsigned char* mask,
  double progressBase,
  double progressScale,
  bool& aborted)
{
  std::atomic<vtkIdType> invalid{ 0 };
  const li::Span<const li::Light<double>> lights(scene.lights.data(), scene.lights.size());
  auto body = [&](vtkIdType begin, vtkIdType end)
  {
    vtkIdType localInvalid = 0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      li::SurfacePoint<double> point;
      point.position = glm::dvec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
      point.normal = glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
      point.toEye = scene.parallel ? scene.toEye : scene.eye - point.position;
      const li::ShadeResult<double> result = li::PhongShading(point, material, lights, options);
      // An unclamped colour beyond float's range would be Inf in PhongColor.
      const bool ok = result.status == li::Status::Ok &&
        li::MaxAbs(result.color) <= static_cast<double>(std::numeric_limits<float>::max());
      localInvalid += ok ? 0 : 1;
      const glm::dvec3 shaded = ok ? result.color : glm::dvec3(0.0);
      for (int c = 0; c < 3; ++c)
      {
        color[3 * i + c] = static_cast<float>(shaded[c]);
        if (rgb)
        {
          const double s = std::min(1.0, std::max(0.0, shaded[c]));
          rgb[3 * i + c] = static_cast<unsigned char>(std::lround(255.0 * s));
        }
      }
      if (mask)
      {
        mask[i] = ok ? 0 : 1;
      }
    }
    invalid += localInvalid;
  };
  aborted = !li::vtk::detail::ForChunks(self, n, progressBase, progressScale, body);
  return invalid.load();
}
} // namespace

int vtkPhongShading::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  li::vtk::detail::Execution execution;
  if (!this->BeginExecution(inputVector, outputVector, "PhongColor", execution))
  {
    return 0;
  }
  const li::vtk::detail::Scene& scene = execution.scene;
  li::Material<double> material;
  std::string error;
  if (!li::vtk::ConvertMaterial(this->Property, this->ShininessOverride, material, error))
  {
    return this->RefuseExecution(
      execution, "Invalid material (Property), no PhongColor computed: " + error);
  }
  li::ShadingOptions<double> options;
  options.globalAmbient = this->Renderer
    ? li::vtk::GlobalAmbient(this->Renderer)
    : glm::dvec3(this->GlobalAmbient[0], this->GlobalAmbient[1], this->GlobalAmbient[2]);
  if (!li::IsFinite(options.globalAmbient) || options.globalAmbient.x < 0 ||
    options.globalAmbient.y < 0 || options.globalAmbient.z < 0)
  {
    std::ostringstream message;
    message << (this->Renderer ? "the Renderer's Ambient" : "GlobalAmbient")
            << " must be finite and non-negative, got (" << options.globalAmbient.x << ", "
            << options.globalAmbient.y << ", " << options.globalAmbient.z
            << "); no PhongColor computed.";
    return this->RefuseExecution(execution, message.str());
  }
  options.specular =
    this->SpecularModel == BLINN_PHONG ? li::SpecularModel::BlinnPhong : li::SpecularModel::Phong;
  options.clamp = this->Clamp;
  options.twoSided = this->TwoSided;
  if (this->UsesEnvironment())
  {
    material.kr = glm::dvec3(this->Reflectivity[0], this->Reflectivity[1], this->Reflectivity[2]);
    if (!li::ValidateMaterial(material).Ok())
    {
      std::ostringstream message;
      message << "Reflectivity must be finite and non-negative, got (" << material.kr.x << ", "
              << material.kr.y << ", " << material.kr.z << "); no PhongColor computed.";
      return this->RefuseExecution(execution, message.str());
    }
    std::string warning;
    if (!this->ResolveEnvironment(
          inputVector, options.environment, options.environmentFrame, error, warning))
    {
      return this->RefuseExecution(
        execution, "Invalid environment, no PhongColor computed: " + error);
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
    if (!options.environment || options.environment->Empty())
    {
      vtkWarningMacro("Reflectivity is non-zero but there is no environment (input port 1, "
                      "EnvironmentTexture or the Renderer's environment texture): no kr E(r_v) "
                      "term.");
    }
  }

  auto process = [&](vtkDataSet* in,
                   vtkDataSet* out,
                   const li::vtk::detail::PointInputs& inputs,
                   vtkDataArray*,
                   double base,
                   double scale) -> bool
  {
    const vtkIdType n = in->GetNumberOfPoints();
    vtkSmartPointer<vtkFloatArray> color =
      vtkFloatArray::SafeDownCast(this->NewOutputArray(VTK_FLOAT, "PhongColor", 3, n));
    vtkSmartPointer<vtkUnsignedCharArray> rgb;
    if (this->GenerateUnsignedCharColors)
    {
      rgb = vtkUnsignedCharArray::SafeDownCast(
        this->NewOutputArray(VTK_UNSIGNED_CHAR, "PhongColorRGB", 3, n));
    }
    vtkSmartPointer<vtkUnsignedCharArray> mask;
    if (this->ReportInvalid)
    {
      mask = vtkUnsignedCharArray::SafeDownCast(
        this->NewOutputArray(VTK_UNSIGNED_CHAR, "InvalidNormals", 1, n));
    }
    if (!color || (this->GenerateUnsignedCharColors && !rgb) || (this->ReportInvalid && !mask))
    {
      return false; // NewOutputArray has reported it
    }
    if (n > 0)
    {
      li::vtk::detail::WithTuples(inputs.normals,
        [&](auto normals)
        {
          li::vtk::detail::WithTuples(inputs.points,
            [&](auto points)
            {
              execution.invalid += ShadingKernel(this,
                normals,
                points,
                n,
                scene,
                material,
                options,
                color->GetPointer(0),
                rgb ? rgb->GetPointer(0) : nullptr,
                mask ? mask->GetPointer(0) : nullptr,
                base,
                scale,
                execution.aborted);
            });
        });
    }
    if (execution.aborted)
    {
      return false;
    }
    out->GetPointData()->AddArray(color);
    if (rgb)
    {
      out->GetPointData()->SetScalars(rgb);
    }
    if (mask)
    {
      out->GetPointData()->AddArray(mask);
    }
    return true;
  };
  return this->ExecuteDataSets(execution,
    process,
    "have a zero or non-finite normal, non-finite coordinates, lie at the eye or have a colour "
    "beyond float's range (from lights or a material far beyond a scene's); they were shaded "
    "black");
}

void vtkPhongShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Property: " << this->Property << "\n";
  os << indent << "ShininessOverride: " << this->ShininessOverride << "\n";
  os << indent << "Reflectivity: (" << this->Reflectivity[0] << ", " << this->Reflectivity[1]
     << ", " << this->Reflectivity[2] << ")\n";
  os << indent << "GlobalAmbient: (" << this->GlobalAmbient[0] << ", " << this->GlobalAmbient[1]
     << ", " << this->GlobalAmbient[2] << ")\n";
  os << indent << "SpecularModel: " << (this->SpecularModel == BLINN_PHONG ? "BlinnPhong" : "Phong")
     << "\n";
  os << indent << "Clamp: " << this->Clamp << "\n";
  os << indent << "TwoSided: " << this->TwoSided << "\n";
  os << indent << "GenerateUnsignedCharColors: " << this->GenerateUnsignedCharColors << "\n";
}
