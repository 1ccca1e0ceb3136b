// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchVtkMesh.h
 * @brief A benchmark mesh (BenchMeshes.h) as vtkPolyData, without copies.
 *
 * Header-only, so that executables built against different VTKs share it:
 * BenchSurfaceNormals (ParaView's VTK 9.2) and BenchSurfaceNormalsVTK91
 * (Debian's VTK 9.1), each with its own VTK's headers.
 */
#ifndef LI_BENCH_VTK_MESH_H
#define LI_BENCH_VTK_MESH_H

#include "BenchMeshes.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt64Array.h"

#include <cstdint>
#include <vector>

namespace bench
{

/// vtkPoints over float xyz points, without a copy (the vector must outlive them).
inline vtkSmartPointer<vtkPoints> WrapPoints(std::vector<glm::vec3>& points)
{
  vtkNew<vtkFloatArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetArray(reinterpret_cast<float*>(points.data()),
    static_cast<vtkIdType>(3 * points.size()),
    /*save=*/1);
  auto wrapped = vtkSmartPointer<vtkPoints>::New();
  wrapped->SetData(coords);
  return wrapped;
}

/// A vtkPolyData over the mesh's arrays (float points, 64-bit cells), without copies.
inline vtkSmartPointer<vtkPolyData> WrapMesh(Mesh& m)
{
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids");
  offsets->SetArray(
    reinterpret_cast<vtkTypeInt64*>(m.offsets.data()), static_cast<vtkIdType>(m.offsets.size()), 1);
  connectivity->SetArray(reinterpret_cast<vtkTypeInt64*>(m.connectivity.data()),
    static_cast<vtkIdType>(m.connectivity.size()),
    1);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(WrapPoints(m.points));
  pd->SetPolys(polys);
  return pd;
}

} // namespace bench

#endif
