// SPDX-License-Identifier: BSD-3-Clause
// Debian's optimized VTK 9.1 vtkPolyDataNormals with its defaults on one
// benchmark mesh; BenchSurfaceNormals runs it for its defaults section.
// A process of its own, built against libvtk9.1 only: that VTK cannot share a
// process with ParaView's VTK 9.2.
//
// Usage: BenchSurfaceNormalsVTK91 MESH_SPEC RUNS
// MESH_SPEC as in BenchMeshes.h (BenchSurfaceNormals passes off:PATH, or
// raw:PATH for the meshes it makes with its own VTK). Prints one line per
// vtkSMPTools backend, Sequential then TBB at 2 threads:
//   BACKEND THREADS median_ms min_ms runs output_points output_polys
// THREADS is vtkSMPTools::GetEstimatedNumberOfThreads() after Initialize.
// Each run re-executes the filter (Modified() before it), untimed warm-up first.
#include "BenchHarness.h"
#include "BenchMeshes.h"
#include "BenchVtkMesh.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSMPTools.h>
#include <vtkVersion.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s MESH_SPEC RUNS\n", argv[0]);
    return 2;
  }
  try
  {
    bench::Mesh mesh = bench::MakeMesh(argv[1]);
    const int runs = std::max(1, std::atoi(argv[2]));
    if (std::strncmp(vtkVersion::GetVTKVersion(), "9.1", 3) != 0)
    {
      std::fprintf(
        stderr, "BenchSurfaceNormalsVTK91: loaded VTK %s, not 9.1\n", vtkVersion::GetVTKVersion());
      return 1;
    }

    // The mesh's arrays, without copies: float points, 64-bit cells.
    vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);

    struct Backend
    {
      const char* name;
      int threads;
    };
    for (const Backend backend : { Backend{ "Sequential", 1 }, Backend{ "TBB", 2 } })
    {
      if (!vtkSMPTools::SetBackend(backend.name))
      {
        std::fprintf(stderr,
          "BenchSurfaceNormalsVTK91: backend %s unavailable (in use: %s)\n",
          backend.name,
          vtkSMPTools::GetBackend());
        continue;
      }
      vtkSMPTools::Initialize(backend.threads);
      // Defaults: Splitting on, FeatureAngle 30, Consistency on, AutoOrient
      // off, ComputePointNormals on, ComputeCellNormals off.
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(input);
      const bench::Timing t =
        bench::TimeReexecutions([&] { normals->Modified(); }, [&] { normals->Update(); }, runs);
      vtkPolyData* out = normals->GetOutput();
      std::printf("%s %d %.6f %.6f %d %lld %lld\n",
        vtkSMPTools::GetBackend(),
        vtkSMPTools::GetEstimatedNumberOfThreads(),
        t.medianMs,
        t.minMs,
        t.runs,
        static_cast<long long>(out->GetNumberOfPoints()),
        static_cast<long long>(out->GetNumberOfPolys()));
      std::fflush(stdout);
    }
    return 0;
  }
  catch (const std::exception& ex)
  {
    std::fprintf(stderr, "BenchSurfaceNormalsVTK91: %s\n", ex.what());
    return 1;
  }
}
