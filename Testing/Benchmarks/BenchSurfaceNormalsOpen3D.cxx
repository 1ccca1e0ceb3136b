// SPDX-License-Identifier: BSD-3-Clause
// Open3D's vertex normals on one benchmark mesh; BenchSurfaceNormals runs it.
// A process of its own: Debian's libOpen3D links VTK 9.1, which cannot share a
// process with ParaView's VTK 9.2.
//
// Usage: BenchSurfaceNormalsOpen3D MESH_SPEC RUNS
// Prints one line: median_ms min_ms runs inner mean_err_deg max_err_deg bad
// (errors are -1 for a mesh that is not the unit sphere). Threads: OMP_NUM_THREADS.
#include "BenchHarness.h"
#include "BenchMeshes.h"

#include <open3d/geometry/TriangleMesh.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s MESH_SPEC RUNS\n", argv[0]);
    return 2;
  }
  try
  {
    const bench::Mesh mesh = bench::MakeMesh(argv[1]);
    const int runs = std::atoi(argv[2]);
    open3d::geometry::TriangleMesh o3d;
    o3d.vertices_.reserve(mesh.points.size());
    for (const auto& p : mesh.points)
    {
      o3d.vertices_.emplace_back(p.x, p.y, p.z);
    }
    o3d.triangles_.reserve(mesh.Cells());
    for (std::size_t c = 0; c < mesh.Cells(); ++c)
    {
      const std::int64_t* ids = mesh.connectivity.data() + mesh.offsets[c];
      o3d.triangles_.emplace_back(
        static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]));
    }
    // ComputeVertexNormals adds into existing vertex normals and reuses
    // existing (unit) triangle normals: clear both so every call does the
    // area-weighted computation from scratch.
    const bench::Timing t = bench::TimeCalls(
      [&]
      {
        o3d.vertex_normals_.clear();
        o3d.triangle_normals_.clear();
        o3d.ComputeVertexNormals(true);
      },
      runs);
    bench::AngularError e{ -1, -1, 0 };
    if (mesh.onUnitSphere)
    {
      std::vector<glm::dvec3> normals;
      for (const auto& n : o3d.vertex_normals_)
      {
        normals.emplace_back(n.x(), n.y(), n.z());
      }
      e = bench::SphereError(mesh.points.data(), normals.data(), normals.size());
    }
    std::printf("%.6f %.6f %d %d %.6g %.6g %zu\n",
      t.medianMs,
      t.minMs,
      t.runs,
      t.inner,
      e.meanDeg,
      e.maxDeg,
      e.bad);
    return 0;
  }
  catch (const std::exception& ex)
  {
    std::fprintf(stderr, "BenchSurfaceNormalsOpen3D: %s\n", ex.what());
    return 1;
  }
}
