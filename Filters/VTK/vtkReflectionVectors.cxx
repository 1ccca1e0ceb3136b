// SPDX-License-Identifier: BSD-3-Clause
#include "vtkReflectionVectors.h"
#include "vtkLight.h"
#include "vtkNew.h"

#include "LightingInputs.h"

#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "li/Reflect.h"
#include "li/Vector.h"

#include <atomic>
#include <cmath>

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

/// |v|^2 range in which v / |v| needs no rescaling (neither the squares nor
/// the reciprocal overflow or lose precision to underflow).
constexpr double kMinLength2 = 1e-280;
constexpr double kMaxLength2 = 1e280;

/// Points are processed in tiles: normals, eye vectors and positions of a tile
/// are prepared once, then each light runs a branch-free loop over the tile
/// that the compiler can vectorize.
constexpr int kTile = 256;

struct Tile
{
  double px[kTile], py[kTile], pz[kTile]; ///< positions
  double nx[kTile], ny[kTile], nz[kTile]; ///< unit normals, 0 where invalid
  double vx[kTile], vy[kTile], vz[kTile]; ///< unit eye vectors, 0 where none
  double lx[kTile], ly[kTile], lz[kTile]; ///< unit light vectors of the current light
  double rx[kTile], ry[kTile], rz[kTile]; ///< reflected vectors of the current light
  double ok[kTile];                       ///< 1: valid normal and point, else 0
  double vOk[kTile];                      ///< 1: ok and v exists
  double lOk[kTile];                      ///< 1: ok and l exists (current light)
};

/**
 * Normalizes the m vectors (x[j], y[j], z[j]) in place and multiplies w[j] by
 * 1 (unit vector) or 0 (zero vector stored). The fast path, x / |x| with one
 * reciprocal square root, is branch-free so that it vectorizes; vectors whose
 * squared length is outside the safe range (zero, tiny, huge, NaN, Inf) are
 * then redone by the core's li::SafeNormalize (exact power-of-two rescaling,
 * status instead of NaN).
 */
inline void NormalizeTile(double* x, double* y, double* z, double* w, int m)
{
  double ux[kTile], uy[kTile], uz[kTile], length2[kTile];
  for (int j = 0; j < m; ++j)
  {
    // No branch, select or reduction, so that the loop vectorizes:
    // out-of-range vectors give garbage here and are redone below.
    const double len2 = x[j] * x[j] + y[j] * y[j] + z[j] * z[j];
    const double inv = 1.0 / std::sqrt(len2);
    ux[j] = x[j] * inv;
    uy[j] = y[j] * inv;
    uz[j] = z[j] * inv;
    length2[j] = len2;
  }
  for (int j = 0; j < m; ++j)
  {
    if (!(length2[j] > kMinLength2 && length2[j] < kMaxLength2))
    {
      const li::NormalResult<double> r = li::SafeNormalize(glm::dvec3(x[j], y[j], z[j]));
      ux[j] = r.normal.x;
      uy[j] = r.normal.y;
      uz[j] = r.normal.z;
      w[j] = r.Ok() ? w[j] : 0.0;
    }
  }
  std::copy(ux, ux + m, x);
  std::copy(uy, uy + m, y);
  std::copy(uz, uz + m, z);
}

template<typename OutT>
inline void Store3(OutT* a, vtkIdType i, double x, double y, double z)
{
  a[3 * i] = static_cast<OutT>(x);
  a[3 * i + 1] = static_cast<OutT>(y);
  a[3 * i + 2] = static_cast<OutT>(z);
}

/// r = w Reflect(l, n) over the tile: zero where w = 0 (no n, l or v).
inline void ReflectTile(const double* lx,
  const double* ly,
  const double* lz,
  const double* w,
  Tile& t,
  int m)
{
  for (int j = 0; j < m; ++j)
  {
    const glm::dvec3 r =
      w[j] * li::Reflect(glm::dvec3(lx[j], ly[j], lz[j]), glm::dvec3(t.nx[j], t.ny[j], t.nz[j]));
    t.rx[j] = r.x;
    t.ry[j] = r.y;
    t.rz[j] = r.z;
  }
}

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
  std::atomic<vtkIdType> invalid{ 0 };
  const std::size_t nl = lights.size();
  const bool needV = out.viewReflection || !out.rDotV.empty();
  auto body = [&](vtkIdType begin, vtkIdType end)
  {
    Tile t;
    vtkIdType localInvalid = 0;
    for (vtkIdType t0 = begin; t0 < end; t0 += kTile)
    {
      const int m = static_cast<int>(std::min<vtkIdType>(kTile, end - t0));
      // Positions and unit normals of the tile; ok = 0 for a bad normal or point.
      for (int j = 0; j < m; ++j)
      {
        const vtkIdType i = t0 + j;
        t.px[j] = points[3 * i];
        t.py[j] = points[3 * i + 1];
        t.pz[j] = points[3 * i + 2];
        t.nx[j] = normals[3 * i];
        t.ny[j] = normals[3 * i + 1];
        t.nz[j] = normals[3 * i + 2];
        t.ok[j] = std::isfinite(t.px[j] + t.py[j] + t.pz[j]) ? 1.0 : 0.0;
      }
      NormalizeTile(t.nx, t.ny, t.nz, t.ok, m);
      for (int j = 0; j < m; ++j)
      {
        t.nx[j] *= t.ok[j];
        t.ny[j] *= t.ok[j];
        t.nz[j] *= t.ok[j];
        localInvalid += t.ok[j] != 0.0 ? 0 : 1;
      }
      if (out.mask)
      {
        for (int j = 0; j < m; ++j)
        {
          out.mask[t0 + j] = t.ok[j] != 0.0 ? 0 : 1;
        }
      }
      if (needV)
      {
        for (int j = 0; j < m; ++j)
        {
          // times ok: a bad point gives a zero vector (not NaN) to normalize
          t.vx[j] = scene.parallel ? scene.toEye.x : (scene.eye.x - t.px[j]) * t.ok[j];
          t.vy[j] = scene.parallel ? scene.toEye.y : (scene.eye.y - t.py[j]) * t.ok[j];
          t.vz[j] = scene.parallel ? scene.toEye.z : (scene.eye.z - t.pz[j]) * t.ok[j];
          t.vOk[j] = t.ok[j];
        }
        if (!scene.parallel)
        {
          NormalizeTile(t.vx, t.vy, t.vz, t.vOk, m);
        }
      }
      if (out.viewReflection)
      {
        ReflectTile(t.vx, t.vy, t.vz, t.vOk, t, m);
        for (int j = 0; j < m; ++j)
        {
          Store3(out.viewReflection, t0 + j, t.rx[j], t.ry[j], t.rz[j]);
        }
      }
      for (std::size_t k = 0; k < nl; ++k)
      {
        const KernelLight& light = lights[k];
        if (light.distant)
        {
          for (int j = 0; j < m; ++j)
          {
            t.lx[j] = light.toLight.x;
            t.ly[j] = light.toLight.y;
            t.lz[j] = light.toLight.z;
            t.lOk[j] = t.ok[j];
          }
        }
        else
        {
          for (int j = 0; j < m; ++j)
          {
            t.lx[j] = (light.position.x - t.px[j]) * t.ok[j];
            t.ly[j] = (light.position.y - t.py[j]) * t.ok[j];
            t.lz[j] = (light.position.z - t.pz[j]) * t.ok[j];
            t.lOk[j] = t.ok[j];
          }
          NormalizeTile(t.lx, t.ly, t.lz, t.lOk, m);
        }
        ReflectTile(t.lx, t.ly, t.lz, t.lOk, t, m);
        if (OutT* const a = out.reflection[k])
        {
          for (int j = 0; j < m; ++j)
          {
            Store3(a, t0 + j, t.rx[j], t.ry[j], t.rz[j]);
          }
        }
        if (OutT* const a = out.nDotL[k])
        {
          for (int j = 0; j < m; ++j)
          {
            a[t0 + j] = static_cast<OutT>(
              t.lOk[j] * (t.lx[j] * t.nx[j] + t.ly[j] * t.ny[j] + t.lz[j] * t.nz[j]));
          }
        }
        if (OutT* const a = out.rDotV.empty() ? nullptr : out.rDotV[k])
        {
          for (int j = 0; j < m; ++j)
          {
            a[t0 + j] = static_cast<OutT>(
              t.vOk[j] * (t.rx[j] * t.vx[j] + t.ry[j] * t.vy[j] + t.rz[j] * t.vz[j]));
          }
        }
      }
    }
    invalid += localInvalid;
  };
  aborted = !li::vtk::detail::ForChunks(self, n, progressBase, progressScale, body);
  return invalid.load();
}

template<typename OutT>
OutT* RawPointer(vtkDataArray* a)
{
  return a ? static_cast<OutT*>(a->GetVoidPointer(0)) : nullptr;
}
} // namespace

int vtkReflectionVectors::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  this->NumberOfInvalidPoints = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSet or vtkCompositeDataSet.");
    return 0;
  }
  li::vtk::detail::Scene scene;
  std::string error;
  if (!li::vtk::detail::ResolveScene(this->Lights,
        this->Renderer,
        this->Camera,
        { this->EyePosition, this->EyeFocalPoint, this->EyeViewUp },
        scene,
        error))
  {
    output->ShallowCopy(input); // keep the input's arrays, add none
    vtkErrorMacro("Invalid lighting parameters, no output arrays computed: " << error);
    return 0;
  }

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
    kl.toLight = li::SafeNormalize(light.direction).normal;
    lights.push_back(kl);
    lightIndex.push_back(scene.indices[k]);
  }
  const bool anyLightArray = this->ComputeReflection || this->ComputeNdotL || this->ComputeRdotV;
  if (!this->ComputeViewReflection && (!anyLightArray || lights.empty()))
  {
    vtkWarningMacro(
      "Nothing to compute: " << (anyLightArray ? "no light that is switched on and has a direction"
                                               : "every output array is switched off")
                             << "; the output is the input.");
  }

  vtkIdType invalidTotal = 0;
  bool aborted = false;
  auto process = [&](vtkDataSet* in, vtkDataSet* out, double base, double scale) -> bool
  {
    const vtkIdType n = in->GetNumberOfPoints();
    li::vtk::detail::PointInputs inputs;
    std::string why;
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* normals = this->GetInputNormals(in, association);
    if (!li::vtk::detail::FetchPointInputs(normals, association, in, inputs, why))
    {
      vtkErrorMacro("Cannot compute reflection vectors: " << why);
      return false;
    }
    const bool useDouble = this->OutputPrecision == DOUBLE_PRECISION ||
      (this->OutputPrecision == DEFAULT_PRECISION && normals &&
        normals->GetDataType() == VTK_DOUBLE);
    std::vector<vtkSmartPointer<vtkDataArray>> arrays;
    auto make = [&](bool wanted, const std::string& name, int components) -> vtkDataArray*
    {
      if (!wanted)
      {
        return nullptr;
      }
      arrays.push_back(li::vtk::detail::NewVectorArray(useDouble, name.c_str(), components, n));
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
    vtkSmartPointer<vtkUnsignedCharArray> mask;
    if (this->ReportInvalid)
    {
      mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
      mask->SetName("InvalidNormals");
      mask->SetNumberOfTuples(n);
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
              invalidTotal +=
                ReflectionKernel(this, normals, points, n, lights, scene, o, base, scale, aborted);
            });
        });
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
    if (aborted)
    {
      return false;
    }
    for (const auto& a : arrays)
    {
      out->GetPointData()->AddArray(a);
    }
    if (mask)
    {
      out->GetPointData()->AddArray(mask);
    }
    return true;
  };
  const bool ok = li::vtk::detail::ForEachDataSet(input, output, process);
  return this->FinishExecution(ok,
    aborted,
    invalidTotal,
    "have a zero or non-finite normal or non-finite coordinates; their reflection vectors and "
    "cosines were set to 0");
}

void vtkReflectionVectors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeReflection: " << this->ComputeReflection << "\n";
  os << indent << "ComputeNdotL: " << this->ComputeNdotL << "\n";
  os << indent << "ComputeRdotV: " << this->ComputeRdotV << "\n";
  os << indent << "ComputeViewReflection: " << this->ComputeViewReflection << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
}
