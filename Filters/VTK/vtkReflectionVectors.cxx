// SPDX-License-Identifier: BSD-3-Clause
#include "vtkReflectionVectors.h"
#include "vtkLight.h"
#include "vtkNew.h"

#include "ArrayRecycler.h"
#include "LightingInputs.h"

#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "li/ReflectionVectors.h"
#include "li/Vector.h"

#include <atomic>
#include <cmath>
#include <type_traits>

vtkStandardNewMacro(vtkReflectionVectors);

vtkReflectionVectors::vtkReflectionVectors() = default;

vtkReflectionVectors::~vtkReflectionVectors() = default;

namespace
{
/// One light as the kernel needs it.
struct KernelLight
{
  bool distant = false;
  glm::dvec3 position{ 0.0 };
  glm::dvec3 toLight{ 0.0 }; ///< distant: unit vector to the light
};

template<typename OutT>
struct Outputs
{
  std::vector<OutT*> reflection; ///< per kernel light, or null
  std::vector<OutT*> nDotL;
  std::vector<OutT*> rDotV;
  OutT* viewReflection = nullptr;
  unsigned char* mask = nullptr;
};

/**
 * The core's reflection pass (li::ReflectionVectors) over all points, in
 * chunks run by vtkSMPTools (progress and abort between chunks). Computes in
 * float when normals, points and outputs are all float, else in double.
 */
template<typename NormalT, typename PointT, typename OutT>
vtkIdType ReflectionKernel(vtkAlgorithm* self,
  const NormalT* normals,
  const PointT* points,
  vtkIdType n,
  const std::vector<KernelLight>& lights,
  const li::vtk::detail::Scene& scene,
  const Outputs<OutT>& out,
  double progressBase,
  double progressScale,
  bool& aborted)
{
  constexpr bool allFloat = std::is_same<NormalT, float>::value &&
    std::is_same<PointT, float>::value && std::is_same<OutT, float>::value;
  using T = std::conditional_t<allFloat, float, double>;
  std::vector<li::ReflectionLight<T, OutT>> coreLights(lights.size());
  for (std::size_t k = 0; k < lights.size(); ++k)
  {
    li::ReflectionLight<T, OutT>& c = coreLights[k];
    c.distant = lights[k].distant;
    c.position = li::Vec3<T>(lights[k].position);
    c.toLight = li::Vec3<T>(lights[k].toLight);
    c.reflection = out.reflection[k];
    c.nDotL = out.nDotL[k];
    c.rDotV = out.rDotV.empty() ? nullptr : out.rDotV[k];
  }
  li::ReflectionScene<T, OutT> coreScene;
  coreScene.lights = coreLights.data();
  coreScene.numberOfLights = coreLights.size();
  coreScene.parallel = scene.parallel;
  coreScene.eye = li::Vec3<T>(scene.eye);
  coreScene.toEye = li::Vec3<T>(scene.toEye);
  coreScene.viewReflection = out.viewReflection;
  coreScene.invalid = out.mask;
  std::atomic<vtkIdType> invalid{ 0 };
  auto body = [&](vtkIdType begin, vtkIdType end)
  {
    invalid += static_cast<vtkIdType>(li::ReflectionVectors(
      normals, points, static_cast<std::size_t>(begin), static_cast<std::size_t>(end), coreScene));
  };
  aborted = !li::vtk::detail::ForChunks(self, n, progressBase, progressScale, body);
  return invalid.load();
}

template<typename OutT>
OutT* RawPointer(vtkDataArray* a)
{
  return a ? static_cast<OutT*>(a->GetVoidPointer(0)) : nullptr;
}

/// EnvironmentColor = E(r_v) at every point from the view reflections
/// (3 per point), in chunks with abort checks.
template<typename OutT>
void EnvironmentKernel(vtkAlgorithm* self,
  const OutT* viewReflection,
  vtkIdType n,
  const li::EnvironmentImage& image,
  const li::EnvironmentFrame<double>& frame,
  float* color,
  double progress,
  bool& aborted)
{
  auto body = [&](vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const OutT* r = viewReflection + 3 * i;
      const glm::dvec3 e = li::SampleEnvironment(image, frame, glm::dvec3(r[0], r[1], r[2]));
      for (int c = 0; c < 3; ++c)
      {
        color[3 * i + c] = static_cast<float>(e[c]);
      }
    }
  };
  aborted = !li::vtk::detail::ForChunks(self, n, progress, 0.0, body);
}
} // namespace

int vtkReflectionVectors::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  li::vtk::detail::Execution execution;
  if (!this->BeginExecution(inputVector, outputVector, "reflection vectors", execution))
  {
    return 0;
  }
  const li::vtk::detail::Scene& scene = execution.scene;

  // Lights with a direction; ambient-only ones get no arrays.
  std::vector<KernelLight> lights;
  std::vector<int> lightIndex;
  for (std::size_t k = 0; k < scene.lights.size(); ++k)
  {
    const li::Light<double>& light = scene.lights[k];
    if (light.type == li::LightType::Ambient)
    {
      continue;
    }
    KernelLight kl;
    kl.distant = light.type == li::LightType::Distant;
    kl.position = light.position;
    kl.toLight = kl.distant ? li::SafeNormalize(light.toLight).normal : glm::dvec3(0.0);
    lights.push_back(kl);
    lightIndex.push_back(scene.indices[k]);
  }
  li::EnvironmentFrame<double> frame;
  const li::EnvironmentImage* environment = nullptr;
  if (this->GenerateEnvironmentColor)
  {
    std::string error;
    std::string warning;
    if (!this->ResolveEnvironment(inputVector, environment, frame, error, warning))
    {
      return this->RefuseExecution(
        execution, "Invalid environment, no EnvironmentColor computed: " + error);
    }
    if (!environment || environment->Empty())
    {
      return this->RefuseExecution(execution,
        "GenerateEnvironmentColor is on but there is no environment (input port 1, "
        "EnvironmentTexture or the Renderer's environment texture); nothing computed.");
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
  }
  const bool anyLightArray = this->ComputeReflection || this->ComputeNdotL || this->ComputeRdotV;
  if (!this->ComputeViewReflection && !this->GenerateEnvironmentColor &&
    (!anyLightArray || lights.empty()))
  {
    vtkWarningMacro(
      "Nothing to compute: " << (anyLightArray ? "no light that is switched on and has a direction"
                                               : "every output array is switched off")
                             << "; the output is the input.");
  }

  auto process = [&](vtkDataSet* in,
                   vtkDataSet* out,
                   const li::vtk::detail::PointInputs& inputs,
                   vtkDataArray* normals,
                   double base,
                   double scale) -> bool
  {
    const vtkIdType n = in->GetNumberOfPoints();
    const bool useDouble = this->OutputPrecision == DOUBLE_PRECISION ||
      (this->OutputPrecision == DEFAULT_PRECISION && normals &&
        normals->GetDataType() == VTK_DOUBLE);
    std::vector<vtkSmartPointer<vtkDataArray>> arrays;
    bool allocated = true;
    auto make = [&](bool wanted, const std::string& name, int components) -> vtkDataArray*
    {
      if (!wanted)
      {
        return nullptr;
      }
      arrays.push_back(
        this->NewOutputArray(useDouble ? VTK_DOUBLE : VTK_FLOAT, name.c_str(), components, n));
      allocated = allocated && arrays.back();
      return arrays.back();
    };
    std::vector<vtkDataArray*> refl(lights.size()), ndl(lights.size()), rdv(lights.size());
    for (std::size_t k = 0; k < lights.size(); ++k)
    {
      const std::string suffix = "_" + std::to_string(lightIndex[k]);
      refl[k] = make(this->ComputeReflection, "Reflection" + suffix, 3);
      ndl[k] = make(this->ComputeNdotL, "NdotL" + suffix, 1);
      rdv[k] = make(this->ComputeRdotV, "RdotV" + suffix, 1);
    }
    vtkDataArray* view = make(this->ComputeViewReflection, "ViewReflection", 3);
    // EnvironmentColor samples along the view reflections: computed into a
    // scratch array (not output) when ViewReflection itself is not wanted.
    vtkSmartPointer<vtkDataArray> scratchView;
    vtkSmartPointer<vtkFloatArray> environmentColor;
    if (this->GenerateEnvironmentColor)
    {
      if (!view)
      {
        scratchView = li::vtk::detail::ArrayRecycler::NewArray(
          useDouble ? VTK_DOUBLE : VTK_FLOAT, "ViewReflection", 3, n);
        view = scratchView;
        if (!scratchView)
        {
          vtkErrorMacro(
            "Cannot allocate the view reflections of EnvironmentColor (" << n << " points).");
        }
      }
      environmentColor =
        vtkFloatArray::SafeDownCast(this->NewOutputArray(VTK_FLOAT, "EnvironmentColor", 3, n));
      allocated = allocated && view && environmentColor;
    }
    vtkSmartPointer<vtkUnsignedCharArray> mask;
    if (this->ReportInvalid)
    {
      mask = vtkUnsignedCharArray::SafeDownCast(
        this->NewOutputArray(VTK_UNSIGNED_CHAR, "InvalidNormals", 1, n));
      allocated = allocated && mask;
    }
    if (!allocated)
    {
      return false; // NewOutputArray has reported it
    }
    auto run = [&](auto outTag)
    {
      using OutT = decltype(outTag);
      Outputs<OutT> o;
      for (std::size_t k = 0; k < lights.size(); ++k)
      {
        o.reflection.push_back(RawPointer<OutT>(refl[k]));
        o.nDotL.push_back(RawPointer<OutT>(ndl[k]));
        if (this->ComputeRdotV)
        {
          o.rDotV.push_back(RawPointer<OutT>(rdv[k]));
        }
      }
      o.viewReflection = RawPointer<OutT>(view);
      o.mask = mask ? mask->GetPointer(0) : nullptr;
      li::vtk::detail::WithTuples(inputs.normals,
        [&](auto normals)
        {
          li::vtk::detail::WithTuples(inputs.points,
            [&](auto points)
            {
              execution.invalid += ReflectionKernel(
                this, normals, points, n, lights, scene, o, base, scale, execution.aborted);
            });
        });
      if (environmentColor && !execution.aborted)
      {
        EnvironmentKernel(this,
          o.viewReflection,
          n,
          *environment,
          frame,
          environmentColor->GetPointer(0),
          base + scale,
          execution.aborted);
      }
    };
    if (n > 0)
    {
      if (useDouble)
      {
        run(double{});
      }
      else
      {
        run(float{});
      }
    }
    if (execution.aborted)
    {
      return false;
    }
    for (const auto& a : arrays)
    {
      out->GetPointData()->AddArray(a);
    }
    if (environmentColor)
    {
      out->GetPointData()->AddArray(environmentColor);
    }
    if (mask)
    {
      out->GetPointData()->AddArray(mask);
    }
    return true;
  };
  return this->ExecuteDataSets(execution,
    process,
    this->GenerateEnvironmentColor
      ? "have a zero or non-finite normal or non-finite coordinates; their reflection vectors, "
        "cosines and environment colours were set to 0"
      : "have a zero or non-finite normal or non-finite coordinates; their reflection vectors and "
        "cosines were set to 0");
}

void vtkReflectionVectors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeReflection: " << this->ComputeReflection << "\n";
  os << indent << "ComputeNdotL: " << this->ComputeNdotL << "\n";
  os << indent << "ComputeRdotV: " << this->ComputeRdotV << "\n";
  os << indent << "ComputeViewReflection: " << this->ComputeViewReflection << "\n";
  os << indent << "GenerateEnvironmentColor: " << this->GenerateEnvironmentColor << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
}
