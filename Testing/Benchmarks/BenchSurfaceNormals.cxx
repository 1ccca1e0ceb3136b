// SPDX-License-Identifier: BSD-3-Clause
// Point normals: time against accuracy, ours against VTK, VTK-m, Open3D and a
// plain loop, with the memory floor from a triad measured in the same run;
// then the defaults section: vtkSurfaceNormals with its defaults (splitting,
// consistency) on CGAL's real meshes and vtkSphereSource spheres, against its
// kernel, a topology bound, ParaView's VTK and an optimized VTK 9.1.
//
// Usage: BenchSurfaceNormals [--out PREFIX] [--bunny PATH] [--quick]
//                            [--mesh SPEC]... [--ours-only] [--command TEXT]
//                            [--defaults-only] [--meshes DIR]
//                            [--defaults-mesh NAME]... [--no-defaults]
//                            [--previous CSV]
// Writes PREFIX.md and PREFIX.csv (default ./SurfaceNormals), and the defaults
// section's PREFIXDefaults.md and PREFIXDefaults.csv; --quick runs the 10k
// and 100k meshes only, --mesh only the meshes named (specs as in
// BenchMeshes.h, e.g. ico:224), --ours-only skips Open3D, VTK and VTK-m;
// --command is the command the Markdown names. --defaults-only runs only the
// defaults section, --no-defaults skips it; --meshes is the folder of CGAL's
// OFF files (default: the build tree's, where Scripts/benchmark.sh extracts
// them), --defaults-mesh runs only the defaults meshes named (e.g. armadillo,
// "sphere 1416x1416" or sphere1416). --previous names a PREFIXDefaults.csv
// written by another build in the same session (e.g. the one before a
// change): its first executions' ratios to its VTK 9.1 rows go beside this
// build's.
// Scripts/benchmark.sh runs it and plots.
#include "BenchHarness.h"
#include "BenchMeshes.h"
#include "BenchVtkMesh.h"

#include "li/MeshTopology.h"
#include "li/PointNormals.h"
#include "li/SharpEdges.h"
#include "li/SurfaceNormals.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkSurfaceNormals.h"
#include "vtkTriangleMeshPointNormals.h"
#include "vtkTypeInt64Array.h"
#include "vtkVersion.h"
#ifdef LI_BENCH_HAVE_VTKM
#include "vtkmPolyDataNormals.h"
#include "vtkmTriangleMeshPointNormals.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/utsname.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{

const char* const kOurBuild = "this project, Release (-O3)";
const char* const kPlainBuild = "this benchmark, Release (-O3)";
const char* const kVtkBuild = "ParaView's VTK 9.2, Debian -O0 build";
const char* const kOpen3DBuild = "Debian libopen3d 0.16 (-O2)";

// Samples per median. The -O0 VTK filters take seconds on 4M triangles (3
// samples there), VTK-m's Serial device 4-5 s on 1M and about 20 s on 4M (1).
constexpr int kFastRuns = 7;
constexpr int kVtkRuns = 5;
constexpr int kVtkRunsLarge = 3;
constexpr int kVtkmRuns = 3;
constexpr int kVtkmRunsLarge = 1;

struct Row
{
  std::string family, spec;
  std::size_t triangles = 0, points = 0;
  std::string method, build, weighting, accumulation;
  unsigned threads = 1;
  bool ours = false;
  bench::Timing time;
  bench::AngularError error{ -1, -1, 0 };
  std::size_t bytes = 0; ///< what a point-normals pass must move (see the Markdown)
  double floorMs = 0;    ///< memory floor at this row's thread count
  std::string status = "ok";
};

// ---------------------------------------------------------------- machine
std::string CpuInfoField(const std::string& key)
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      const auto colon = line.find(':');
      return colon == std::string::npos ? "" : line.substr(colon + 2);
    }
  }
  return "?";
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string UtcNow()
{
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buf;
}

// ---------------------------------------------------------------- bounds
/**
 * Lower bounds for any method that sums face contributions into the faces'
 * corners (every weighting: ours, the plain loop, VTK's), on 2 threads. Each
 * thread takes half of the triangles and sums into its own zeroed sums; no
 * merge of the halves, no normalization, no weights. ReadPoints false: the
 * scatter alone, a constant vector added at the three corners. ReadPoints
 * true: the memory-access skeleton of the pass, the three corner points read
 * and their sum added at the three corners (no cross product). Triangles only.
 */
template<bool ReadPoints>
void AccumulationBound(const bench::Mesh& m,
  std::vector<glm::vec3>& sums0,
  std::vector<glm::vec3>& sums1)
{
  const std::int64_t* c = m.connectivity.data();
  const glm::vec3* p = m.points.data();
  const std::size_t cells = m.Cells();
  auto scatter = [c, p](std::size_t begin, std::size_t end, std::vector<glm::vec3>& sums)
  {
    std::fill(sums.begin(), sums.end(), glm::vec3(0.0f));
    for (std::size_t t = begin; t < end; ++t)
    {
      const std::int64_t a = c[3 * t], b = c[3 * t + 1], d = c[3 * t + 2];
      const glm::vec3 n = ReadPoints ? p[a] + p[b] + p[d] : glm::vec3(1.0f, 2.0f, 3.0f);
      sums[a] += n;
      sums[b] += n;
      sums[d] += n;
    }
  };
  std::thread other([&] { scatter(0, cells / 2, sums0); });
  scatter(cells / 2, cells, sums1);
  other.join();
}

// ---------------------------------------------------------------- peers
/// The plain serial area-weighted scatter loop: unnormalized cross products
/// summed into the output in float, then normalized. Triangles only.
void PlainAreaWeighted(const bench::Mesh& m, std::vector<glm::vec3>& out)
{
  std::fill(out.begin(), out.end(), glm::vec3(0.0f));
  const glm::vec3* p = m.points.data();
  const std::int64_t* c = m.connectivity.data();
  const std::size_t cells = m.Cells();
  for (std::size_t t = 0; t < cells; ++t)
  {
    const std::int64_t a = c[3 * t], b = c[3 * t + 1], d = c[3 * t + 2];
    const glm::vec3 n = glm::cross(p[b] - p[a], p[d] - p[a]);
    out[a] += n;
    out[b] += n;
    out[d] += n;
  }
  for (auto& n : out)
  {
    const float len = glm::length(n);
    if (len > 0)
    {
      n /= len;
    }
  }
}

/// Counts the ErrorEvents of a filter (VTK-m errors, bad input).
struct ErrorCounter
{
  int errors = 0;
  static void Callback(vtkObject*, unsigned long, void* client, void*)
  {
    ++static_cast<ErrorCounter*>(client)->errors;
  }
};

// ---------------------------------------------------------------- runner
class Runner
{
public:
  bench::TriadResult triad1, triad2;
  std::string open3d; ///< path of BenchSurfaceNormalsOpen3D, empty if not built
  std::vector<Row> rows;
  std::map<std::string, double> scatterBoundMs;  ///< per mesh spec: AccumulationBound<false>
  std::map<std::string, double> skeletonBoundMs; ///< per mesh spec: AccumulationBound<true>
  bool oursOnly = false; ///< skip Open3D, VTK and VTK-m (quick checks of the kernels)

  void RunMesh(bench::Mesh& mesh)
  {
    const std::size_t bytes = 24 * mesh.points.size() + 32 * mesh.Cells();
    std::cerr << "== " << mesh.family << " " << mesh.spec << ": " << mesh.Cells() << " triangles, "
              << mesh.points.size() << " points (" << LoadAverage() << " load)\n";
    Row base;
    base.family = mesh.family;
    base.spec = mesh.family == "bunny" ? "bunny" : mesh.spec;
    base.bytes = bytes;
    base.triangles = mesh.Cells();
    base.points = mesh.points.size();
    auto floorAt = [&](unsigned threads)
    {
      const double gbs = threads >= 2 ? this->triad2.bestGBs : this->triad1.bestGBs;
      return static_cast<double>(bytes) / (gbs * 1e6);
    };
    const bool large = mesh.Cells() > 2000000;
    const int fastRuns = kFastRuns;
    const int vtkRuns = large ? kVtkRunsLarge : kVtkRuns;
#ifdef LI_BENCH_HAVE_VTKM
    const int vtkmRuns = mesh.Cells() > 500000 ? kVtkmRunsLarge : kVtkmRuns;
#endif
    std::vector<glm::vec3> normals(mesh.points.size());
    auto finish =
      [&](
        Row row, const bench::Timing& t, const glm::vec3* pts, const glm::vec3* nrm, std::size_t n)
    {
      row.time = t;
      row.floorMs = floorAt(row.threads);
      if (mesh.onUnitSphere && nrm)
      {
        row.error = bench::SphereError(pts, nrm, n);
      }
      this->Print(row);
      this->rows.push_back(row);
    };

    // Ours.
    const li::PolygonCells cells{ li::Span<const std::int64_t>(mesh.offsets),
      li::Span<const std::int64_t>(mesh.connectivity) };
    for (auto w : { li::NormalWeighting::Uniform,
           li::NormalWeighting::Area,
           li::NormalWeighting::Angle,
           li::NormalWeighting::Max })
    {
      for (bool dbl : { true, false })
      {
        for (unsigned threads : { 1u, 2u })
        {
          // A workspace reused across calls, as the API intends (and
          // vtkSurfaceNormals does): its scratch sums are not page-faulted
          // in anew by every call.
          li::NormalsWorkspace workspace;
          li::NormalsOptions options;
          options.weighting = w;
          options.doubleAccumulation = dbl;
          options.threads = threads;
          options.workspace = &workspace;
          Row row = base;
          row.ours = true;
          row.weighting = li::ToString(w);
          row.accumulation = dbl ? "double" : "float";
          row.method =
            std::string("li::PointNormals ") + row.weighting + ", " + row.accumulation + " sums";
          row.build = kOurBuild;
          row.threads = threads;
          std::fill(normals.begin(), normals.end(), glm::vec3(0.0f));
          const auto t = bench::TimeCalls(
            [&]
            {
              li::PointNormals<float, float>(li::Span<const glm::vec3>(mesh.points),
                cells,
                options,
                li::Span<glm::vec3>(normals));
            },
            fastRuns);
          finish(row, t, mesh.points.data(), normals.data(), normals.size());
        }
      }
    }

    // The plain loop.
    {
      Row row = base;
      row.method = "plain area-weighted loop, float sums";
      row.build = kPlainBuild;
      row.weighting = "Area";
      row.accumulation = "float";
      std::fill(normals.begin(), normals.end(), glm::vec3(0.0f));
      const auto t = bench::TimeCalls([&] { PlainAreaWeighted(mesh, normals); }, fastRuns);
      finish(row, t, mesh.points.data(), normals.data(), normals.size());
    }
    // The accumulation bounds (2 threads).
    {
      std::vector<glm::vec3> sums0(mesh.points.size()), sums1(mesh.points.size());
      this->scatterBoundMs[base.spec] =
        bench::TimeCalls([&] { AccumulationBound<false>(mesh, sums0, sums1); }, fastRuns).medianMs;
      this->skeletonBoundMs[base.spec] =
        bench::TimeCalls([&] { AccumulationBound<true>(mesh, sums0, sums1); }, fastRuns).medianMs;
    }

    // Open3D, in its own process, on one thread (OMP_NUM_THREADS=2 measured
    // the same: its vertex-normal loop is serial).
    if (this->oursOnly)
    {
      return;
    }
    if (!this->open3d.empty())
    {
      const unsigned threads = 1;
      Row row = base;
      row.method = "Open3D ComputeVertexNormals";
      row.build = kOpen3DBuild;
      row.weighting = "Area";
      row.accumulation = "double";
      row.threads = threads;
      const std::string cmd = "OMP_NUM_THREADS=" + std::to_string(threads) + " '" + this->open3d +
        "' '" + mesh.spec + "' " + std::to_string(fastRuns);
      std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
      char line[512] = { 0 };
      bench::Timing t;
      bench::AngularError e{ -1, -1, 0 };
      if (pipe && std::fgets(line, sizeof line, pipe.get()) &&
        std::sscanf(line,
          "%lf %lf %d %d %lf %lf %zu",
          &t.medianMs,
          &t.minMs,
          &t.runs,
          &t.inner,
          &e.meanDeg,
          &e.maxDeg,
          &e.bad) == 7)
      {
        row.time = t;
        row.error = e;
      }
      else
      {
        row.status = "failed to run";
      }
      row.floorMs = floorAt(threads);
      this->Print(row);
      this->rows.push_back(row);
    }

    // VTK and VTK-m filters (vtkSMPTools' default Sequential backend: 1 thread).
    vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);
    auto runVtk = [&](const std::string& method,
                    const std::string& weighting,
                    vtkPolyDataAlgorithm* filter,
                    int runs)
    {
      Row row = base;
      row.method = method;
      row.build = kVtkBuild;
      row.weighting = weighting;
      row.accumulation = "float/double";
      ErrorCounter counter;
      vtkNew<vtkCallbackCommand> onError;
      onError->SetCallback(&ErrorCounter::Callback);
      onError->SetClientData(&counter);
      filter->AddObserver(vtkCommand::ErrorEvent, onError);
      filter->SetInputData(input);
      const auto t = bench::TimeCalls(
        [&]
        {
          filter->Modified();
          filter->Update();
        },
        runs);
      vtkPolyData* out = filter->GetOutput();
      vtkDataArray* n = out->GetPointData()->GetNormals();
      if (counter.errors > 0 || !n || n->GetNumberOfTuples() != out->GetNumberOfPoints())
      {
        row.status = counter.errors ? "failed (VTK error)" : "failed (no point normals)";
        row.floorMs = floorAt(1);
        this->Print(row);
        this->rows.push_back(row);
        return;
      }
      const vtkIdType np = out->GetNumberOfPoints();
      std::vector<glm::vec3> outPoints(static_cast<std::size_t>(np)),
        outNormals(static_cast<std::size_t>(np));
      for (vtkIdType i = 0; i < np; ++i)
      {
        double p[3], v[3];
        out->GetPoint(i, p);
        n->GetTuple(i, v);
        outPoints[i] = glm::vec3(p[0], p[1], p[2]);
        outNormals[i] = glm::vec3(v[0], v[1], v[2]);
      }
      if (static_cast<std::size_t>(np) != mesh.points.size())
      {
        row.status = "split into " + std::to_string(np) + " points";
      }
      finish(row, t, outPoints.data(), outNormals.data(), outNormals.size());
    };
    {
      vtkNew<vtkPolyDataNormals> f;
      f->SetSplitting(false);
      f->SetConsistency(false);
      runVtk("vtkPolyDataNormals, splitting and consistency off", "Uniform", f, vtkRuns);
    }
    {
      vtkNew<vtkPolyDataNormals> f;
      runVtk("vtkPolyDataNormals, defaults", "Uniform", f, vtkRuns);
    }
    {
      vtkNew<vtkTriangleMeshPointNormals> f;
      runVtk("vtkTriangleMeshPointNormals", "Area", f, vtkRuns);
    }
#ifdef LI_BENCH_HAVE_VTKM
    {
      vtkNew<vtkmPolyDataNormals> f;
      f->SetSplitting(false);
      f->SetConsistency(false);
      f->ForceVTKmOn();
      runVtk("vtkmPolyDataNormals (VTK-m Serial), splitting and consistency off",
        "Uniform",
        f,
        vtkmRuns);
    }
    {
      vtkNew<vtkmTriangleMeshPointNormals> f;
      f->ForceVTKmOn();
      runVtk("vtkmTriangleMeshPointNormals (VTK-m Serial)", "Area", f, vtkmRuns);
    }
#endif
  }

  static std::string Num(double v, const char* fmt = "%.3g")
  {
    if (v < 0)
    {
      return "";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
  }

  static std::string Ms(double v)
  {
    return Num(v, v < 1 ? "%.3f" : (v < 100 ? "%.2f" : "%.0f"));
  }

  void Print(const Row& r) const
  {
    std::fprintf(stderr,
      "  %-70s %u thr  %10s ms  x%-7s  mean %-9s max %-9s %s\n",
      r.method.c_str(),
      r.threads,
      Ms(r.time.medianMs).c_str(),
      Num(r.time.medianMs / r.floorMs).c_str(),
      Num(r.error.meanDeg).c_str(),
      Num(r.error.maxDeg).c_str(),
      r.status == "ok" ? "" : r.status.c_str());
  }

  void WriteCsv(const std::string& path) const
  {
    std::ofstream out(path);
    out << "family,mesh,triangles,points,method,build,weighting,accumulation,threads,runs,inner,"
           "median_ms,min_ms,mean_err_deg,max_err_deg,bad_normals,floor_ms,x_floor,status\n";
    for (const auto& r : this->rows)
    {
      out << r.family << "," << r.spec << "," << r.triangles << "," << r.points << ",\"" << r.method
          << "\",\"" << r.build << "\"," << r.weighting << "," << r.accumulation << "," << r.threads
          << "," << r.time.runs << "," << r.time.inner << "," << Num(r.time.medianMs, "%.6g") << ","
          << Num(r.time.minMs, "%.6g") << "," << Num(r.error.meanDeg, "%.6g") << ","
          << Num(r.error.maxDeg, "%.6g") << "," << r.error.bad << "," << Num(r.floorMs, "%.6g")
          << "," << Num(r.time.medianMs / r.floorMs, "%.4g") << ",\"" << r.status << "\"\n";
    }
  }

  /// Our row of a weighting, accumulation and thread count on a mesh.
  const Row* Ours(const std::string& spec, li::NormalWeighting w, bool dbl, unsigned threads) const
  {
    for (const auto& r : this->rows)
    {
      if (r.ours && r.spec == spec && r.weighting == li::ToString(w) &&
        r.accumulation == (dbl ? "double" : "float") && r.threads == threads)
      {
        return &r;
      }
    }
    return nullptr;
  }

  struct Info
  {
    std::string machine, date, loadStart, loadEnd, command;
    bench::TriadResult start1, start2, end1, end2;
    double totalS = 0;
  };

  void WriteMarkdown(const std::string& path, const Info& info) const
  {
    std::ofstream md(path);
    md << "# Surface normals benchmark\n\n"
       << "Written by `" << info.command << "` (`BenchSurfaceNormals`, "
       << "Testing/Benchmarks/BenchSurfaceNormals.cxx) on " << info.date << ".\n\n"
       << "- Machine: " << info.machine << ". Shared: load average " << info.loadStart
       << " at the start, " << info.loadEnd << " at the end (1, 5, 15 min).\n"
       << "- Whole run: " << Num(info.totalS, "%.0f") << " s.\n"
       << "- Triad (STREAM-like `a = b + s*c`, 3 x 16M doubles, 24 B per element, best of 20 "
          "at the start and 20 at the end): 1 thread "
       << Num(std::max(info.start1.bestGBs, info.end1.bestGBs), "%.1f") << " GB/s (start "
       << Num(info.start1.bestGBs, "%.1f") << ", end " << Num(info.end1.bestGBs, "%.1f")
       << "; medians " << Num(info.start1.medianGBs, "%.1f") << ", "
       << Num(info.end1.medianGBs, "%.1f") << "), 2 threads "
       << Num(std::max(info.start2.bestGBs, info.end2.bestGBs), "%.1f") << " GB/s (start "
       << Num(info.start2.bestGBs, "%.1f") << ", end " << Num(info.end2.bestGBs, "%.1f")
       << "; medians " << Num(info.start2.medianGBs, "%.1f") << ", "
       << Num(info.end2.medianGBs, "%.1f") << ").\n"
       << "- **Floor** = bytes a point-normals pass must move / best triad bandwidth at the "
          "method's thread count. Bytes: 12 per point read (float xyz), 32 per triangle read "
          "(24 connectivity + 8 offsets, VTK's 64-bit vtkCellArray layout), 12 per point "
          "written (float normals). `x floor` = median time / floor. Below about 1M "
          "triangles the data fits in the caches and the floor is only nominal. The plain loop "
          "assumes triangles and reads no offsets (24 B per triangle).\n"
       << "- **Time**: median wall time of " << kFastRuns << " runs for the optimized code; of "
       << kVtkRuns << " (" << kVtkRunsLarge << " at 4M triangles) for the VTK filters and "
       << kVtkmRuns << " (" << kVtkmRunsLarge
       << " at 1M and 4M) for the VTK-m filters, which take seconds to tens of seconds there. One "
          "untimed warm-up call first (a call over 1 s counts as the first run instead); a run "
          "repeats the call until it lasts 20 ms and divides. Ours and the plain loop write "
          "into a preallocated array; the VTK filters allocate their output, as they must.\n"
       << "- **Error**: angle between each point's normal and the analytic normal p/|p| of the "
          "unit sphere, mean and max over all points, in degrees (sphere meshes only; points "
          "are float).\n"
       << "- **Builds**: ours and the plain serial loop are compiled -O3 in this build. The VTK "
          "and VTK-m peers are **"
       << kVtkBuild
       << "** (Debian compiles it -O0: its filters run 5-10x slower than an optimized VTK, "
          "so every ratio against them is inflated); they run on vtkSMPTools' default "
          "Sequential backend, VTK-m on its Serial device (the only one built). Open3D is "
          "Debian's optimized build, run in a separate process (its library links VTK 9.1).\n"
       << "- **Meshes**: unit spheres. UV: R rings of 2R points plus two poles, no seam "
          "(`uv:R`, 4R^2 triangles); icosphere: every icosahedron edge cut into F segments, "
          "points projected (`ico:F`, 20F^2 triangles); jittered: `ico:F` with every point "
          "moved a quarter of the mean edge length in a random tangent direction (seed 3) and "
          "reprojected; bunny: Data/Meshes/bunny.vtk (npm `bunny`, "
       << (this->BunnyTriangles() ? std::to_string(this->BunnyTriangles()) : "(not run)")
       << " triangles; no analytic normal).\n\n";

    // Targets.
    md << "## Targets: Max-weighted point normals on the largest meshes\n\n"
       << "Target: within 3x of the floor on 2 threads, and at least 2x faster than the plain "
          "serial area-weighted loop.\n\n"
       << "Bounds, on 2 threads, for every method that sums face contributions at the faces' "
          "corners (each thread takes half of the triangles into its own sums: no merge, no "
          "weights, no normalization; `AccumulationBound` in this file): `scatter` adds a "
          "constant vector at the three corners; `skeleton` reads the three corner points and "
          "adds their sum at the three corners, the memory accesses of the pass without its "
          "arithmetic. Each is shown as ms / x floor.\n\n"
       << "| mesh | triangles | li::PointNormals Max | threads | ms | floor ms | x floor "
          "(<= 3) | plain loop ms | speed-up (>= 2) | scatter bound | skeleton bound | met |\n"
       << "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
    for (const auto& spec : this->LargestSpecs())
    {
      const Row* plain = this->Peer(spec, "plain");
      for (bool dbl : { true, false })
      {
        for (unsigned threads : { 2u, 1u })
        {
          const Row* r = this->Ours(spec, li::NormalWeighting::Max, dbl, threads);
          if (!r || !plain)
          {
            continue;
          }
          const double xf = r->time.medianMs / r->floorMs;
          const double up = plain->time.medianMs / r->time.medianMs;
          const bool target = threads == 2;
          md << "| " << r->family << " | " << r->triangles << " | " << r->accumulation << " sums"
             << (dbl ? " (default)" : "") << " | " << threads << " | " << Ms(r->time.medianMs)
             << " | " << Ms(r->floorMs) << " | " << Num(xf) << " | " << Ms(plain->time.medianMs)
             << " | " << Num(up) << " | ";
          for (const auto* bounds : { &this->scatterBoundMs, &this->skeletonBoundMs })
          {
            const auto bound = bounds->find(spec);
            if (bound != bounds->end() && threads == 2)
            {
              md << Ms(bound->second) << " / " << Num(bound->second / r->floorMs) << "x | ";
            }
            else
            {
              md << " | ";
            }
          }
          md << (target ? (xf <= 3 && up >= 2
                              ? "yes"
                              : (xf <= 3 ? "floor only" : (up >= 2 ? "speed-up only" : "no")))
                        : "(1 thread: not a target)")
             << " |\n";
        }
      }
    }

    // Ratios against every peer: ours Max, then ours with the peer's weighting.
    const auto specs = this->LargestSpecs();
    auto ratioTable = [&](const std::string& title, const std::string& note, bool sameWeighting)
    {
      md << "\n## " << title << "\n\n"
         << note
         << " Peer median time / ours. Ratios against the VTK and VTK-m peers are inflated by "
            "their -O0 build.\n\n| peer | build | peer threads |";
      for (const auto& spec : specs)
      {
        for (unsigned threads : { 1u, 2u })
        {
          md << " " << spec << ", ours " << threads << " thr |";
        }
      }
      md << "\n| --- | --- | ---: |";
      for (std::size_t k = 0; k < 2 * specs.size(); ++k)
      {
        md << " ---: |";
      }
      md << "\n";
      for (const auto& peer : this->PeerMethods())
      {
        const Row* any = this->Peer(specs.front(), peer);
        md << "| " << peer << " | " << (any ? any->build : "") << " | "
           << (any ? std::to_string(any->threads) : "") << " |";
        for (const auto& spec : specs)
        {
          const Row* p = this->Peer(spec, peer);
          for (unsigned threads : { 1u, 2u })
          {
            li::NormalWeighting w = li::NormalWeighting::Max;
            if (sameWeighting && p)
            {
              w = p->weighting == "Uniform" ? li::NormalWeighting::Uniform
                                            : li::NormalWeighting::Area;
            }
            const Row* r = this->Ours(spec, w, true, threads);
            md << " "
               << (p && r && p->status.rfind("failed", 0) != 0
                      ? Num(p->time.medianMs / r->time.medianMs)
                      : std::string("n/a"))
               << " |";
          }
        }
        md << "\n";
      }
    };
    ratioTable("Speed-up of li::PointNormals Max (double sums) over every peer, largest meshes",
      "Ours: Max weighting (the most accurate), double sums.",
      false);
    ratioTable("Speed-up at equal weighting, largest meshes",
      "Ours with the peer's weighting (Uniform for vtkPolyDataNormals and "
      "vtkmPolyDataNormals, Area for the others), double sums.",
      true);

    // Everything.
    md << "\n## All results\n\nErrors in degrees; `x floor` at the row's thread count.\n";
    std::vector<std::string> families;
    for (const auto& r : this->rows)
    {
      if (std::find(families.begin(), families.end(), r.family) == families.end())
      {
        families.push_back(r.family);
      }
    }
    for (const auto& family : families)
    {
      md << "\n### " << family << "\n\n"
         << "| mesh | triangles | method | build | threads | median ms | runs | mean error | "
            "max error | x floor | note |\n"
         << "| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
      for (const auto& r : this->rows)
      {
        if (r.family != family)
        {
          continue;
        }
        const bool failed = r.status.rfind("failed", 0) == 0;
        md << "| " << r.spec << " | " << r.triangles << " | " << r.method << " | " << r.build
           << " | " << r.threads << " | " << (failed ? "" : Ms(r.time.medianMs)) << " | "
           << r.time.runs << " | " << Num(r.error.meanDeg, "%.2e") << " | "
           << Num(r.error.maxDeg, "%.2e") << " | "
           << (failed ? "" : Num(r.time.medianMs / r.floorMs)) << " | "
           << (r.status == "ok" ? "" : r.status)
           << (r.error.bad ? " " + std::to_string(r.error.bad) + " zero/NaN normals" : "")
           << " |\n";
      }
    }
  }

private:
  std::size_t BunnyTriangles() const
  {
    for (const auto& r : this->rows)
    {
      if (r.family == "bunny")
      {
        return r.triangles;
      }
    }
    return 0;
  }

  /// Per sphere family, the spec of its largest mesh.
  std::vector<std::string> LargestSpecs() const
  {
    std::vector<std::pair<std::string, const Row*>> best;
    for (const auto& r : this->rows)
    {
      if (r.family == "bunny")
      {
        continue;
      }
      auto it =
        std::find_if(best.begin(), best.end(), [&](const auto& b) { return b.first == r.family; });
      if (it == best.end())
      {
        best.emplace_back(r.family, &r);
      }
      else if (r.triangles > it->second->triangles)
      {
        it->second = &r;
      }
    }
    std::vector<std::string> specs;
    for (const auto& b : best)
    {
      specs.push_back(b.second->spec);
    }
    return specs;
  }

  std::vector<std::string> PeerMethods() const
  {
    std::vector<std::string> methods;
    for (const auto& r : this->rows)
    {
      if (!r.ours && std::find(methods.begin(), methods.end(), r.method) == methods.end())
      {
        methods.push_back(r.method);
      }
    }
    return methods;
  }

  /// A peer's row on a mesh; "plain" finds the plain loop.
  const Row* Peer(const std::string& spec, const std::string& method) const
  {
    for (const auto& r : this->rows)
    {
      if (!r.ours && r.spec == spec &&
        (r.method == method || (method == "plain" && r.method.rfind("plain", 0) == 0)))
      {
        return &r;
      }
    }
    return nullptr;
  }
};

// ---------------------------------------------------------------- defaults
// The filter as users get it: vtkSurfaceNormals with its defaults (Max
// weighting, Splitting at 30 degrees, Consistency on) on real meshes, against
// its own kernel, a topology bound and vtkPolyDataNormals in two builds.

const char* const kVtk91Build = "Debian's VTK 9.1 (libvtk9.1), optimized build";

/// Rows of the defaults section, one per method (and thread count) and mesh.
struct DefaultsRow
{
  std::string mesh, source;                            ///< name; where it comes from
  std::size_t polygons = 0, triangles = 0, points = 0; ///< triangles: sum of (size - 2)
  std::size_t boundaryEdges = 0, manifoldEdges = 0, nonManifoldEdges = 0;
  /// defaults, kernel, moved (split reused), moved-split (a class changed),
  /// topology, split, moved-bound, vtk92, vtk91
  std::string key, method, build;
  unsigned threads = 1;
  bench::Timing time;
  long long outputPoints = -1, outputPolys = -1;
  long long degenerate = -1; ///< ours: vtkSurfaceNormals::GetNumberOfDegenerateCells()
  long long noNormal = -1;   ///< ours: GetNumberOfPointsWithoutNormal()
  int warnings = 0;          ///< ours: vtkWarnings during the row's executions (not printed)
  std::string status = "ok";
};

/// Counts the WarningEvents of the filters it is attached to; an observed
/// warning is not printed (ours warns on every execution of a mesh with
/// degenerate polygons).
struct WarningCounter
{
  int count = 0;
  std::string first;
  vtkNew<vtkCallbackCommand> command;
  WarningCounter()
  {
    this->command->SetClientData(this);
    this->command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* message)
      {
        auto* self = static_cast<WarningCounter*>(client);
        if (self->count++ == 0 && message)
        {
          self->first = static_cast<const char*>(message);
        }
      });
  }
  void Attach(vtkObject* filter) { filter->AddObserver(vtkCommand::WarningEvent, this->command); }
};

/**
 * The topology bound: what the defaults path cannot avoid doing once per
 * change of the cells, i.e. building the mesh's edge structure, nothing else.
 * Today that is li::PolygonTopology (the point-to-cells links that every
 * edge query intersects). Median ms of `runs` constructions after a warm-up.
 */
double TopologyBoundMs(const bench::Mesh& mesh, int runs)
{
  const li::PolygonCells cells{ li::Span<const std::int64_t>(mesh.offsets),
    li::Span<const std::int64_t>(mesh.connectivity) };
  // Re-built into the same memory, as the filter rebuilds its cached
  // topology when the cells change: the edge structure alone, 1 thread.
  std::size_t sink = 0;
  li::PolygonTopology topology;
  const bench::Timing t = bench::TimeReexecutions([] {},
    [&]
    {
      topology.Build(mesh.points.size(), cells, 1);
      sink += topology.NumberOfEdges();
    },
    runs);
  volatile std::size_t keep = sink; // the constructions are observable
  (void)keep;
  return t.medianMs;
}

/**
 * The split on its own: the class of every edge (li::ClassifyEdges) and the
 * regions and rewrite (li::SplitByClasses) on a built topology and given face
 * normals, 1 thread: what a first execution, or a re-execution whose edges
 * changed class, spends on splitting. Median ms of `runs` after a warm-up.
 */
double SplitBoundMs(const bench::Mesh& mesh, int runs)
{
  const li::PolygonCells cells{ li::Span<const std::int64_t>(mesh.offsets),
    li::Span<const std::int64_t>(mesh.connectivity) };
  const li::PolygonTopology topology(mesh.points.size(), cells, 1);
  std::vector<glm::vec3> faces(mesh.Cells());
  li::FaceNormals<float, float>(mesh.points, cells, faces, 1);
  li::EdgeClasses classes;
  std::size_t sink = 0;
  const bench::Timing t = bench::TimeReexecutions([] {},
    [&]
    {
      li::ClassifyEdges<float>(topology, faces, 30.0, 1, classes, true);
      sink += li::SplitByClasses(topology, mesh.connectivity, classes, 1).addedPoints;
    },
    runs);
  volatile std::size_t keep = sink;
  (void)keep;
  return t.medianMs;
}

/**
 * The moved-points bound: what a re-execution with moved points and no class
 * change cannot skip, in the core without VTK, 1 thread: the polygon
 * normals, every edge's class (compared with the kept ones), the split
 * points' coordinates and the point normals of the split mesh
 * (li::SurfaceNormalsStages on a kept topology). Median ms of `runs`.
 */
double MovedBoundMs(const bench::Mesh& mesh, int runs)
{
  const li::PolygonCells cells{ li::Span<const std::int64_t>(mesh.offsets),
    li::Span<const std::int64_t>(mesh.connectivity) };
  li::SurfaceNormalsSettings settings;
  settings.threads = 1;
  li::SurfaceNormalsTopology topology;
  topology.Reset(mesh.points.size(), cells);
  std::vector<glm::vec3> points;
  std::vector<glm::vec3> normals;
  const bench::Timing t = bench::TimeReexecutions([] {},
    [&]
    {
      li::SurfaceNormalsStages<float, float> stages(settings, topology, mesh.points);
      stages.Split();
      const std::size_t n = stages.NumberOfOutputPoints();
      points.resize(n);
      normals.resize(n);
      if (n != mesh.points.size())
      {
        stages.SplitPoints(points);
      }
      stages.PointNormals(n != mesh.points.size() ? li::Span<const glm::vec3>(points)
                                                  : li::Span<const glm::vec3>(mesh.points),
        normals);
    },
    runs);
  return t.medianMs;
}

/// Undirected edges by the number of polygons that use them (a polygon's
/// repeated consecutive points make no edge), from a sort of the edge keys.
void CountEdges(const bench::Mesh& mesh, DefaultsRow& row)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  edges.reserve(mesh.connectivity.size());
  for (std::size_t c = 0; c < mesh.Cells(); ++c)
  {
    const std::int64_t begin = mesh.offsets[c], end = mesh.offsets[c + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      const std::int64_t a = mesh.connectivity[k];
      const std::int64_t b = mesh.connectivity[k + 1 < end ? k + 1 : begin];
      if (a != b)
      {
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    (j - i == 1 ? row.boundaryEdges : (j - i == 2 ? row.manifoldEdges : row.nonManifoldEdges))++;
    i = j;
  }
}

/// vtkSphereSource's sphere as a benchmark mesh (float points, its triangles).
bench::Mesh VtkSphere(int resolution)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution);
  source->Update();
  vtkPolyData* pd = source->GetOutput();
  bench::Mesh mesh;
  mesh.spec = "vtkSphereSource:" + std::to_string(resolution);
  mesh.family = "vtkSphereSource";
  mesh.points.resize(static_cast<std::size_t>(pd->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    mesh.points[i] = glm::vec3(p[0], p[1], p[2]); // float in, float out: exact
  }
  vtkCellArray* polys = pd->GetPolys();
  mesh.offsets.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()) + 1);
  mesh.connectivity.reserve(static_cast<std::size_t>(polys->GetNumberOfConnectivityIds()));
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, npts, pts);
    mesh.connectivity.insert(mesh.connectivity.end(), pts, pts + npts);
    mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
  }
  return mesh;
}

class DefaultsRunner
{
public:
  std::string vtk91; ///< path of BenchSurfaceNormalsVTK91, empty if not built
  std::vector<DefaultsRow> rows;
  /// Per mesh, the rows "defaults" and "vtk91" (1 thread) of the run --previous names.
  struct Previous
  {
    double defaultsMs = 0.0, vtk91Ms = 0.0;
    int defaultsRuns = 0, vtk91Runs = 0;
  };
  std::map<std::string, Previous> previous;
  std::string previousSource;
  WarningCounter warnings;

  /// Reads a defaults CSV of another build's run (this file's WriteCsv).
  void LoadPrevious(const std::string& path)
  {
    std::ifstream in(path);
    if (!in)
    {
      throw std::runtime_error("--previous: cannot read " + path);
    }
    this->previousSource = path;
    std::string line;
    std::getline(in, line); // the header
    while (std::getline(in, line))
    {
      // Fields; quoted ones may hold commas.
      std::vector<std::string> f(1);
      bool quoted = false;
      for (const char c : line)
      {
        if (c == '"')
        {
          quoted = !quoted;
        }
        else if (c == ',' && !quoted)
        {
          f.emplace_back();
        }
        else
        {
          f.back() += c;
        }
      }
      // mesh, ..., key (8), method, build, threads (11), runs (12), median_ms (13)
      if (f.size() < 14 || f[11] != "1" || f[13].empty() || (f[8] != "defaults" && f[8] != "vtk91"))
      {
        continue;
      }
      Previous& p = this->previous[f[0]];
      (f[8] == "defaults" ? p.defaultsMs : p.vtk91Ms) = std::stod(f[13]);
      (f[8] == "defaults" ? p.defaultsRuns : p.vtk91Runs) = std::stoi(f[12]);
    }
  }

  /// Samples per median: ours and the topology bound, the -O0 ParaView VTK
  /// filter, the VTK 9.1 peer (per backend).
  static int OursRuns(std::size_t triangles)
  {
    return triangles > 2000000 ? 3 : (triangles > 400000 ? 5 : 9);
  }
  static int Vtk92Runs(std::size_t triangles) { return triangles > 2000000 ? 3 : 5; }
  static int Vtk91Runs(std::size_t triangles) { return triangles > 2000000 ? 3 : 5; }

  void RunMesh(const std::string& name, const std::string& source, bench::Mesh& mesh)
  {
    DefaultsRow base;
    base.mesh = name;
    base.source = source;
    base.triangles = 0;
    for (std::size_t c = 0; c < mesh.Cells(); ++c)
    {
      const std::int64_t n = mesh.offsets[c + 1] - mesh.offsets[c];
      base.triangles += n >= 3 ? static_cast<std::size_t>(n - 2) : 0;
    }
    base.polygons = mesh.Cells();
    base.points = mesh.points.size();
    CountEdges(mesh, base);
    std::cerr << "== defaults: " << name << " (" << source << "): " << mesh.Cells() << " polygons, "
              << base.triangles << " triangles, " << base.points << " points; edges "
              << base.boundaryEdges << " boundary, " << base.manifoldEdges << " manifold, "
              << base.nonManifoldEdges << " non-manifold (" << LoadAverage() << " load)\n";
    const int oursRuns = OursRuns(base.triangles);
    const std::size_t first = this->rows.size();

    vtkSmartPointer<vtkPolyData> input = bench::WrapMesh(mesh);
    vtkCellArray* polys = input->GetPolys();
    auto add = [&](const std::string& key,
                 const std::string& method,
                 const std::string& build,
                 unsigned threads,
                 const bench::Timing& t,
                 vtkAlgorithm* filter)
    {
      DefaultsRow row = base;
      row.key = key;
      row.method = method;
      row.build = build;
      row.threads = threads;
      row.time = t;
      if (auto* out = filter ? vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)) : nullptr)
      {
        row.outputPoints = out->GetNumberOfPoints();
        row.outputPolys = out->GetNumberOfPolys();
      }
      if (auto* ours = vtkSurfaceNormals::SafeDownCast(filter))
      {
        row.degenerate = ours->GetNumberOfDegenerateCells();
        row.noNormal = ours->GetNumberOfPointsWithoutNormal();
      }
      if (this->warnings.count)
      {
        row.warnings = this->warnings.count;
        std::string w = this->warnings.first;
        std::replace(w.begin(), w.end(), '\n', ' ');
        std::cerr << "  (" << row.warnings
                  << " warnings, the first: " << w.substr(0, w.find_last_not_of(" \n") + 1)
                  << ")\n";
        this->warnings.count = 0;
      }
      this->Print(row);
      this->rows.push_back(row);
    };

    // Ours, defaults. The cells are marked modified before every
    // re-execution, so that a topology cached on the input's cell arrays
    // (object and MTime) is rebuilt: a full execution each time.
    // The kernel: the same without splitting and orientation.
    auto fullExecutions = [&](const std::string& key, const std::string& method, unsigned threads)
    {
      vtkNew<vtkSurfaceNormals> f;
      this->warnings.Attach(f);
      f->SetInputData(input);
      f->SetNumberOfThreads(static_cast<int>(threads));
      f->SetSplitting(key != "kernel");
      f->SetConsistency(key != "kernel");
      const auto t = bench::TimeReexecutions(
        [&]
        {
          polys->Modified();
          f->Modified();
        },
        [&] { f->Update(); },
        oursRuns);
      add(key, method, kOurBuild, threads, t, f);
    };
    fullExecutions("defaults", "vtkSurfaceNormals defaults", 1);
    fullExecutions("defaults", "vtkSurfaceNormals defaults", 2);
    fullExecutions("kernel", "vtkSurfaceNormals, Splitting and Consistency off", 1);
    // Ours, defaults, re-executed with moved points and untouched cells (a
    // deforming mesh in a time series), 1 thread; the points alternate
    // between the mesh's and a deformed copy's, untimed, before each
    // execution. Split reused: the copy is the mesh scaled by the first of
    // 1 + k/1000 (k = 1, 2, ...) whose edges all keep their class (checked:
    // every execution keeps the output's vtkCellArray). A class changed: the
    // copy has one more vertex pulled out by a tenth of the mesh's size, so
    // that edges around it change class (checked: every execution gets a new
    // vtkCellArray).
    {
      std::vector<glm::vec3> moved = mesh.points;
      vtkSmartPointer<vtkPoints> points = bench::WrapPoints(moved);
      vtkNew<vtkPolyData> deforming;
      deforming->SetPoints(points);
      deforming->SetPolys(polys);
      vtkNew<vtkSurfaceNormals> f;
      this->warnings.Attach(f);
      f->SetInputData(deforming);
      f->SetNumberOfThreads(1);
      const auto show = [&](const std::vector<glm::vec3>& x)
      {
        moved = x;
        points->Modified();
        f->Update();
        return f->GetOutput()->GetPolys();
      };
      std::vector<glm::vec3> scaled;
      std::string scale = "none found";
      for (int k = 1; k <= 20 && scale == "none found"; ++k)
      {
        scaled = mesh.points;
        for (glm::vec3& p : scaled)
        {
          p *= 1.0f + 0.001f * static_cast<float>(k);
        }
        vtkCellArray* first = show(mesh.points);
        if (show(scaled) == first && show(mesh.points) == first)
        {
          scale = "1 + " + std::to_string(k) + "/1000";
        }
      }
      glm::vec3 lo(mesh.points[0]), hi(mesh.points[0]);
      for (const glm::vec3& p : mesh.points)
      {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      std::vector<glm::vec3> pulled = scaled;
      pulled[0] += 0.1f * (hi - lo);
      const auto alternate = [&](const std::string& key,
                               const std::string& method,
                               const std::vector<glm::vec3>& other,
                               bool reuse)
      {
        int i = 0;
        int wrong = 0;
        vtkCellArray* last = show(mesh.points);
        const auto t = bench::TimeReexecutions(
          [&]
          {
            // The execution before this one (none before the warm-up's) kept
            // the cells, or made new ones, as expected.
            vtkCellArray* now = f->GetOutput()->GetPolys();
            wrong += i > 0 && (now == last) != reuse ? 1 : 0;
            last = now;
            moved = (i++ % 2 == 0) ? other : mesh.points;
            points->Modified();
          },
          [&] { f->Update(); },
          oursRuns);
        add(key, method, kOurBuild, 1, t, f);
        if (wrong > 0)
        {
          this->rows.back().status = std::to_string(wrong) + " of " + std::to_string(oursRuns) +
            " executions " + (reuse ? "redid" : "reused") + " the split";
        }
      };
      alternate("moved",
        "vtkSurfaceNormals defaults, moved points, split reused (scaled by " + scale + ")",
        scaled,
        true);
      alternate("moved-split",
        "vtkSurfaceNormals defaults, moved points, a class changed (one vertex pulled out)",
        pulled,
        false);
    }
    // The split on its own and the moved-points bound.
    for (const auto& [key, method] :
      { std::make_pair(std::string("split"), std::string("split alone (SplitBoundMs)")),
        std::make_pair(
          std::string("moved-bound"), std::string("moved-points bound (MovedBoundMs)")) })
    {
      bench::Timing t;
      t.medianMs = key == "split" ? SplitBoundMs(mesh, oursRuns) : MovedBoundMs(mesh, oursRuns);
      t.minMs = -1;
      t.runs = oursRuns;
      add(key, method, kOurBuild, 1, t, nullptr);
    }
    // The topology bound.
    {
      bench::Timing t;
      t.medianMs = TopologyBoundMs(mesh, oursRuns);
      t.minMs = -1;
      t.runs = oursRuns;
      add("topology", "topology bound (TopologyBoundMs)", kOurBuild, 1, t, nullptr);
    }
    // ParaView's vtkPolyDataNormals (vtkSMPTools' default Sequential backend).
    {
      vtkNew<vtkPolyDataNormals> f;
      f->SetInputData(input);
      const auto t = bench::TimeReexecutions(
        [&] { f->Modified(); }, [&] { f->Update(); }, Vtk92Runs(base.triangles), 1000.0);
      add("vtk92", "vtkPolyDataNormals defaults", kVtkBuild, 1, t, f);
    }
    // Debian's optimized VTK 9.1, in its own process, on the same arrays.
    this->RunVtk91(base, mesh);
    // The previous build's run (--previous), as rows of their own.
    const auto before = this->previous.find(name);
    if (before != this->previous.end() && before->second.defaultsMs > 0 &&
      before->second.vtk91Ms > 0)
    {
      for (const bool ours : { true, false })
      {
        DefaultsRow row = base;
        row.key = ours ? "previous-defaults" : "previous-vtk91";
        row.method = std::string(ours ? "vtkSurfaceNormals defaults"
                                      : "vtkPolyDataNormals defaults, Sequential") +
          ", the previous build's run";
        row.build = this->previousSource;
        row.time.medianMs = ours ? before->second.defaultsMs : before->second.vtk91Ms;
        row.time.minMs = -1;
        row.time.runs = ours ? before->second.defaultsRuns : before->second.vtk91Runs;
        this->rows.push_back(row);
      }
    }

    // Every peer's output point count against ours (1 thread).
    const DefaultsRow* ours = nullptr;
    for (std::size_t r = first; r < this->rows.size(); ++r)
    {
      if (this->rows[r].key == "defaults" && this->rows[r].threads == 1)
      {
        ours = &this->rows[r];
      }
    }
    for (std::size_t r = first; ours && r < this->rows.size(); ++r)
    {
      DefaultsRow& row = this->rows[r];
      const bool peer = row.key == "vtk92" || row.key == "vtk91" || row.key == "defaults";
      if (peer && row.status == "ok" && row.outputPoints != ours->outputPoints)
      {
        row.status = "POINT COUNT MISMATCH: " + std::to_string(row.outputPoints) +
          " output points, ours " + std::to_string(ours->outputPoints) +
          " (ours: " + std::to_string(ours->degenerate) + " degenerate polygons, " +
          std::to_string(ours->noNormal) + " points without a normal)";
        std::cerr << "  !! " << row.method << " " << row.threads << " thr: " << row.status << "\n";
      }
    }
  }

  void RunVtk91(const DefaultsRow& base, const bench::Mesh& mesh)
  {
    DefaultsRow row = base;
    row.key = "vtk91";
    row.method = "vtkPolyDataNormals defaults";
    row.build = kVtk91Build;
    if (this->vtk91.empty())
    {
      for (unsigned threads : { 1u, 2u })
      {
        row.threads = threads;
        row.status = "not built (no libvtk9.1 or its headers)";
        this->rows.push_back(row);
      }
      return;
    }
    char dump[] = "/tmp/BenchSurfaceNormalsVTK91-XXXXXX";
    const int fd = mkstemp(dump);
    if (fd < 0)
    {
      throw std::runtime_error("mkstemp failed");
    }
    close(fd);
    bench::WriteRaw(mesh, dump);
    const std::string cmd = "'" + this->vtk91 + "' 'raw:" + std::string(dump) + "' " +
      std::to_string(Vtk91Runs(base.triangles));
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    char line[512] = { 0 };
    bool any = false;
    while (pipe && std::fgets(line, sizeof line, pipe.get()))
    {
      char backend[64] = { 0 };
      int threads = 0;
      DefaultsRow r = row;
      if (std::sscanf(line,
            "%63s %d %lf %lf %d %lld %lld",
            backend,
            &threads,
            &r.time.medianMs,
            &r.time.minMs,
            &r.time.runs,
            &r.outputPoints,
            &r.outputPolys) == 7)
      {
        r.threads = static_cast<unsigned>(threads);
        r.method += std::string(", ") + backend;
        this->Print(r);
        this->rows.push_back(r);
        any = true;
      }
    }
    pipe.reset();
    std::remove(dump);
    if (!any)
    {
      row.status = "failed to run";
      this->Print(row);
      this->rows.push_back(row);
    }
  }

  void Print(const DefaultsRow& r) const
  {
    std::fprintf(stderr,
      "  %-62s %u thr  %10s ms  (%d runs)  %lld points  %s\n",
      r.method.c_str(),
      r.threads,
      Runner::Ms(r.time.medianMs).c_str(),
      r.time.runs,
      r.outputPoints,
      r.status == "ok" ? "" : r.status.c_str());
  }

  void WriteCsv(const std::string& path) const
  {
    std::ofstream out(path);
    out << "mesh,source,polygons,triangles,points,boundary_edges,manifold_edges,nonmanifold_edges,"
           "key,method,build,threads,runs,median_ms,min_ms,output_points,output_polys,"
           "degenerate_polygons,warnings,status\n";
    for (const auto& r : this->rows)
    {
      const bool failed = r.status.rfind("failed", 0) == 0 || r.status.rfind("not built", 0) == 0;
      out << r.mesh << ",\"" << r.source << "\"," << r.polygons << "," << r.triangles << ","
          << r.points << "," << r.boundaryEdges << "," << r.manifoldEdges << ","
          << r.nonManifoldEdges << "," << r.key << ",\"" << r.method << "\",\"" << r.build << "\","
          << r.threads << "," << r.time.runs << ","
          << (failed ? "" : Runner::Num(r.time.medianMs, "%.6g")) << ","
          << (failed ? "" : Runner::Num(r.time.minMs, "%.6g")) << ","
          << (r.outputPoints >= 0 ? std::to_string(r.outputPoints) : "") << ","
          << (r.outputPolys >= 0 ? std::to_string(r.outputPolys) : "") << ","
          << (r.degenerate >= 0 ? std::to_string(r.degenerate) : "") << "," << r.warnings << ",\""
          << r.status << "\"\n";
    }
  }

  const DefaultsRow* Find(const std::string& mesh, const std::string& key, unsigned threads) const
  {
    for (const auto& r : this->rows)
    {
      if (r.mesh == mesh && r.key == key && r.threads == threads)
      {
        return &r;
      }
    }
    return nullptr;
  }

  std::vector<std::string> Meshes() const
  {
    std::vector<std::string> meshes;
    for (const auto& r : this->rows)
    {
      if (std::find(meshes.begin(), meshes.end(), r.mesh) == meshes.end())
      {
        meshes.push_back(r.mesh);
      }
    }
    return meshes;
  }

  void WriteMarkdown(const std::string& path,
    const std::string& command,
    const std::string& date,
    const std::string& machine,
    const std::string& loadStart,
    double totalS) const
  {
    auto ms = [](const DefaultsRow* r) -> std::string
    {
      if (!r || r->status.rfind("failed", 0) == 0 || r->status.rfind("not built", 0) == 0)
      {
        return "n/a";
      }
      return Runner::Ms(r->time.medianMs);
    };
    auto ratio = [](const DefaultsRow* a, const DefaultsRow* b) -> std::string
    {
      const auto ok = [](const DefaultsRow* r)
      { return r && r->status.rfind("failed", 0) != 0 && r->status.rfind("not built", 0) != 0; };
      return ok(a) && ok(b) && b->time.medianMs > 0
        ? Runner::Num(a->time.medianMs / b->time.medianMs)
        : "n/a";
    };
    std::ofstream md(path);
    md << "# Surface Normals with its defaults, on real meshes\n\n"
       << "Written by `" << command << "` (`BenchSurfaceNormals`, its defaults section; "
       << "Testing/Benchmarks/BenchSurfaceNormals.cxx) on " << date << ".\n\n"
       << "- Machine: " << machine << ". Shared: load average " << loadStart << " at the start, "
       << LoadAverage()
       << " at the end (1, 5, 15 min). Section time: " << Runner::Num(totalS, "%.0f") << " s.\n"
       << "- **Ours**: `vtkSurfaceNormals` with its defaults (Max weighting, Splitting at 30 "
          "degrees, Consistency on), on `SetNumberOfThreads(1)` and `(2)`; before every "
          "re-execution the input's cell array and the filter are marked modified (`Modified()`), "
          "so a topology kept on the cells is rebuilt each time: a first execution. **Kernel**: "
          "the same with Splitting and Consistency off. **Moved points**: defaults, 1 thread, the "
          "cells untouched (a deforming mesh in a time series), the points alternating (untimed) "
          "between the mesh's and a copy's before every re-execution: with the split reused, the "
          "copy is the mesh scaled by the first factor 1 + k/1000 that keeps every edge's class "
          "(the factor is in the method column; every execution is checked to keep the output's "
          "`vtkCellArray`); with a class changed, the copy also has one vertex pulled out by a "
          "tenth of the mesh's size (every execution checked to make new cells). **Topology "
          "bound**: only building the mesh's edge structure (`TopologyBoundMs` in this file: "
          "the construction of `li::PolygonTopology`), 1 thread. **Split alone**: the class of "
          "every edge and the split on a built topology and given polygon normals "
          "(`SplitBoundMs`: `li::ClassifyEdges`, `li::SplitByClasses`). **Moved-points bound**: "
          "what a re-execution with moved points and no class change cannot skip, in the core "
          "without VTK (`MovedBoundMs`: the polygon normals, every edge's class, the split points' "
          "coordinates and the point normals, `li::SurfaceNormalsStages` on a kept topology). "
          "Ours is "
       << kOurBuild << ".\n"
       << "- **Peers**: `vtkPolyDataNormals` with its defaults (Splitting, FeatureAngle 30, "
          "Consistency; Uniform weighting) in two builds: **"
       << kVtkBuild
       << "** (in this process, vtkSMPTools' default Sequential backend; Debian compiles it -O0, "
          "so ratios against it are inflated), and **"
       << kVtk91Build
       << "** in its own process (`BenchSurfaceNormalsVTK91`, reading the same float points and "
          "cells), on vtkSMPTools' Sequential backend and on its TBB backend initialized to 2 "
          "threads (threads as reported by `GetEstimatedNumberOfThreads`).\n"
       << "- **Time**: median wall time of re-executions of the VTK object (`Update()` after "
          "`Modified()`), one untimed warm-up execution first (for the -O0 filter, a warm-up over "
          "1 s counts as the first run instead); runs per median: ours and the topology bound 9 "
          "below 400k triangles, 5 to 2M, 3 above; vtkPolyDataNormals 5, 3 above 2M triangles "
          "(each backend of the VTK 9.1 peer alike). The runs of each row are in the last "
          "table. Output is allocated by every filter, as in a pipeline.\n"
       << (this->previousSource.empty()
              ? std::string("- **The previous build**: not given (`--previous`).\n")
              : "- **The previous build**: the ratios of `" + this->previousSource +
                "`, another build's run of this section in the same session.\n")
       << "- **Output points**: ours (which duplicates points along sharp, boundary and "
          "non-manifold edges with `vtkPolyDataNormals`' numbering) must equal both peers'; a "
          "mismatch is printed in capitals in the note column.\n"
       << "- **Meshes**: CGAL's `data/meshes/*.off` (Debian package `libcgal-demo`, "
          "`/usr/share/doc/libcgal-dev/data.tar.gz`; read as float points): fandisk and "
          "fandisk_large (CAD, sharp features), armadillo, bunny00, refined_elephant, "
          "mech-holes-shark and holes (boundaries), polygon_mesh (triangles in this release), mpi "
          "and double-torus-example (polygons of 3 to 10 and 4 to 7 sides, small); and "
          "`vtkSphereSource` spheres with equal theta and phi resolutions R (2R(R-2) triangles, "
          "closed: R avoids the resolutions whose last meridian duplicates the first, e.g. "
          "1415). Edges: undirected, by the number of polygons using them (boundary 1, manifold "
          "2, non-manifold 3 or more).\n\n";

    md << "## Times (ms)\n\n"
       << "| mesh | polygons | triangles | points | edges boundary / non-manifold | defaults 1 thr "
          "| defaults 2 thr | kernel 1 thr | moved points, split reused | moved points, a class "
          "changed | topology bound | split alone | moved-points bound | vtkPolyDataNormals, "
          "ParaView's VTK 9.2 (-O0) | vtkPolyDataNormals, VTK 9.1 optimized, Sequential | "
          "vtkPolyDataNormals, VTK 9.1 optimized, TBB 2 thr |\n"
       << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
          "---: "
          "| ---: | ---: | ---: |\n";
    for (const auto& mesh : this->Meshes())
    {
      const DefaultsRow* any = &*std::find_if(
        this->rows.begin(), this->rows.end(), [&](const DefaultsRow& r) { return r.mesh == mesh; });
      md << "| " << mesh << " | " << any->polygons << " | " << any->triangles << " | "
         << any->points << " | " << any->boundaryEdges << " / " << any->nonManifoldEdges;
      const std::pair<const char*, unsigned> columns[] = { { "defaults", 1 },
        { "defaults", 2 },
        { "kernel", 1 },
        { "moved", 1 },
        { "moved-split", 1 },
        { "topology", 1 },
        { "split", 1 },
        { "moved-bound", 1 },
        { "vtk92", 1 },
        { "vtk91", 1 },
        { "vtk91", 2 } };
      for (const auto& [key, threads] : columns)
      {
        md << " | " << ms(this->Find(mesh, key, threads));
      }
      md << " |\n";
    }
    md << "\n## Ratios and output points\n\n"
       << "Issue #23's targets, on meshes of at least 50k triangles: moved points with no class "
          "change / kernel <= 3; a first execution (defaults 1 thr) no slower than the previous "
          "build's against the same run's VTK 9.1 (VTK 9.1 / defaults, this build and the "
          "previous one, when `--previous` names its run); the 2M-triangle sphere (1000x1000) "
          "VTK 9.1 / defaults >= 10. Where one is not met, its bound is beside it: the "
          "moved-points bound / kernel (what a moved re-execution cannot skip), and for a first "
          "execution VTK 9.1 / (topology bound + moved-points bound): the most a first execution "
          "could be faster than VTK 9.1 if splitting (split alone) cost nothing.\n\n"
       << "| mesh | triangles | VTK 9.1 Sequential / defaults 1 thr | the previous build's | "
          "bound: VTK 9.1 / (topology + moved-points bound) | moved, split reused / kernel | "
          "bound: moved-points bound / kernel | moved, a class changed / kernel | split alone / "
          "kernel | topology bound / kernel | defaults / kernel | defaults 1 thr / 2 thr | VTK 9.2 "
          "-O0 / defaults 1 thr | output points: ours / VTK 9.2 / VTK 9.1 | note |\n"
       << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
          "---: | ---: | --- |\n";
    for (const auto& mesh : this->Meshes())
    {
      const DefaultsRow* d1 = this->Find(mesh, "defaults", 1);
      const DefaultsRow* d2 = this->Find(mesh, "defaults", 2);
      const DefaultsRow* kernel = this->Find(mesh, "kernel", 1);
      const DefaultsRow* v92 = this->Find(mesh, "vtk92", 1);
      const DefaultsRow* v91 = this->Find(mesh, "vtk91", 1);
      const DefaultsRow* v91t = this->Find(mesh, "vtk91", 2);
      const DefaultsRow* topology = this->Find(mesh, "topology", 1);
      const DefaultsRow* split = this->Find(mesh, "split", 1);
      const DefaultsRow* movedBound = this->Find(mesh, "moved-bound", 1);
      auto count = [](const DefaultsRow* r)
      { return r && r->outputPoints >= 0 ? std::to_string(r->outputPoints) : std::string("n/a"); };
      std::string note, mismatched;
      for (const auto& r : this->rows)
      {
        if (r.mesh != mesh || r.status == "ok")
        {
          continue;
        }
        if (r.status.rfind("POINT COUNT MISMATCH", 0) == 0)
        {
          mismatched += (mismatched.empty() ? "" : ", ") +
            (r.key == "vtk92" ? std::string("VTK 9.2")
                              : (r.key == "vtk91" ? "VTK 9.1 " + std::to_string(r.threads) + " thr"
                                                  : "ours " + std::to_string(r.threads) + " thr"));
        }
        else
        {
          note += (note.empty() ? "" : "; ") + r.method + " " + std::to_string(r.threads) +
            " thr: " + r.status;
        }
      }
      if (!mismatched.empty())
      {
        note = "**POINT COUNT MISMATCH** with " + mismatched +
          " (ours: " + std::to_string(d1 ? d1->degenerate : -1) + " degenerate polygons, " +
          std::to_string(d1 ? d1->noNormal : -1) + " points without a normal)" +
          (note.empty() ? "" : "; " + note);
      }
      std::string floorRatio = "n/a";
      if (v91 && topology && movedBound && v91->status == "ok")
      {
        floorRatio =
          Runner::Num(v91->time.medianMs / (topology->time.medianMs + movedBound->time.medianMs));
      }
      md << "| " << mesh << " | " << (d1 ? d1->triangles : 0) << " | " << ratio(v91, d1) << " | "
         << ratio(this->Find(mesh, "previous-vtk91", 1), this->Find(mesh, "previous-defaults", 1))
         << " | " << floorRatio << " | " << ratio(this->Find(mesh, "moved", 1), kernel) << " | "
         << ratio(movedBound, kernel) << " | " << ratio(this->Find(mesh, "moved-split", 1), kernel)
         << " | " << ratio(split, kernel) << " | " << ratio(topology, kernel) << " | "
         << ratio(d1, kernel) << " | " << ratio(d1, d2) << " | " << ratio(v92, d1) << " | "
         << count(d1) << " / " << count(v92) << " / " << count(v91)
         << (v91t && v91 && v91t->outputPoints != v91->outputPoints ? " (TBB: " + count(v91t) + ")"
                                                                    : "")
         << " | " << note << " |\n";
    }
    md << "\n## All rows\n\n"
       << "| mesh | method | build | threads | runs | median ms | min ms | output points | "
          "output polygons | note |\n"
       << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
    for (const auto& r : this->rows)
    {
      const bool failed = r.status.rfind("failed", 0) == 0 || r.status.rfind("not built", 0) == 0;
      md << "| " << r.mesh << " | " << r.method << " | " << r.build << " | " << r.threads << " | "
         << r.time.runs << " | " << (failed ? "" : Runner::Ms(r.time.medianMs)) << " | "
         << (failed ? "" : Runner::Num(r.time.minMs, r.time.minMs < 1 ? "%.3f" : "%.3g")) << " | "
         << (r.outputPoints >= 0 ? std::to_string(r.outputPoints) : "") << " | "
         << (r.outputPolys >= 0 ? std::to_string(r.outputPolys) : "") << " | "
         << (r.status == "ok" ? "" : r.status) << " |\n";
    }
  }
};

/// The defaults section's meshes: CGAL's OFF files found in meshDir (a
/// missing one is reported and skipped), then vtkSphereSource spheres.
void RunDefaults(DefaultsRunner& runner,
  const std::string& meshDir,
  const std::vector<std::string>& only)
{

  // 2R(R-2) triangles: about 0.5M, 2M and 4M. 1416, not 1415: vtkSphereSource
  // duplicates the seam meridian at 1415 (an open sphere); each is checked.
  const int spheres[] = { 500, 1000, 1416 };
  auto wanted = [&](const std::string& name)
  { return only.empty() || std::find(only.begin(), only.end(), name) != only.end(); };
  for (const char* name : bench::kCgalMeshes)
  {
    if (!wanted(name))
    {
      continue;
    }
    const std::string file = meshDir + "/" + name + ".off";
    if (!std::ifstream(file))
    {
      std::cerr << "== defaults: " << file << " missing (Scripts/benchmark.sh extracts CGAL's "
                << "meshes), skipped\n";
      continue;
    }
    bench::Mesh mesh = bench::ReadOff(file, "CGAL");
    runner.RunMesh(name, std::string("CGAL data/meshes/") + name + ".off", mesh);
  }
  for (int r : spheres)
  {
    const std::string name = "sphere " + std::to_string(r) + "x" + std::to_string(r);
    if (!wanted(name) && !wanted("sphere" + std::to_string(r)))
    {
      continue;
    }
    bench::Mesh mesh = VtkSphere(r);
    const std::size_t closedPoints = static_cast<std::size_t>(r) * (r - 2) + 2;
    std::string source = "vtkSphereSource " + std::to_string(r) + "x" + std::to_string(r);
    if (mesh.points.size() != closedPoints)
    {
      source += ", duplicated seam (open)";
    }
    runner.RunMesh(name, source, mesh);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::string out = "SurfaceNormals";
  std::string bunny = LI_BENCH_BUNNY;
  std::string command = "bash Scripts/benchmark.sh";
  bool quick = false;
  std::vector<std::string> only;
  bool defaults = true, normals = true;
  std::string meshDir = LI_BENCH_MESHES;
  std::vector<std::string> defaultsOnly;
  std::string previous;
  Runner runner;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (a == "--bunny" && i + 1 < argc)
    {
      bunny = argv[++i];
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else if (a == "--ours-only")
    {
      runner.oursOnly = true;
    }
    else if (a == "--mesh" && i + 1 < argc)
    {
      only.push_back(argv[++i]);
    }
    else if (a == "--command" && i + 1 < argc)
    {
      command = argv[++i];
    }
    else if (a == "--defaults-only")
    {
      normals = false;
    }
    else if (a == "--no-defaults")
    {
      defaults = false;
    }
    else if (a == "--meshes" && i + 1 < argc)
    {
      meshDir = argv[++i];
    }
    else if (a == "--defaults-mesh" && i + 1 < argc)
    {
      defaultsOnly.push_back(argv[++i]);
    }
    else if (a == "--previous" && i + 1 < argc)
    {
      previous = argv[++i];
    }
    else
    {
      std::cerr << "usage: " << argv[0]
                << " [--out PREFIX] [--bunny PATH] [--quick] [--mesh SPEC]... [--ours-only] "
                   "[--command TEXT] [--defaults-only] [--no-defaults] [--meshes DIR] "
                   "[--defaults-mesh NAME]... [--previous CSV]\n";
      return 2;
    }
  }
  if (!normals && !defaults)
  {
    std::cerr << "--defaults-only and --no-defaults: nothing to run\n";
    return 2;
  }

  const double start = bench::NowMs();
#ifdef LI_BENCH_OPEN3D
  runner.open3d = LI_BENCH_OPEN3D;
#endif
  struct utsname un;
  uname(&un);
  const std::string machine = CpuInfoField("model name") + " (cpu family " +
    CpuInfoField("cpu family") + ", model " + CpuInfoField("model") + "), " +
    std::to_string(std::thread::hardware_concurrency()) + " logical CPUs (nproc), " + un.sysname +
    " " + un.release;
  const std::string date = UtcNow();
  const std::string loadStart = LoadAverage();
  std::cerr << "machine: " << machine << "\n";

  if (normals)
  {
    // STREAM-like triad, 3 x 16M doubles (384 MB, far beyond the caches).
    const std::size_t triadN = std::size_t(1) << 24;
    runner.triad1 = bench::Triad(1, triadN, 20);
    runner.triad2 = bench::Triad(2, triadN, 20);
    std::cerr << "triad: 1 thread " << runner.triad1.bestGBs << " GB/s (median "
              << runner.triad1.medianGBs << "), 2 threads " << runner.triad2.bestGBs
              << " GB/s (median " << runner.triad2.medianGBs << ")\n";

    // About 10k, 100k, 1M and 4M triangles.
    std::vector<std::string> specs;
    const int uv[] = { 50, 158, 500, 1000 };
    const int ico[] = { 22, 71, 224, 447 };
    const int sizes = quick ? 2 : 4;
    for (int s = 0; s < sizes; ++s)
    {
      specs.push_back("uv:" + std::to_string(uv[s]));
      specs.push_back("ico:" + std::to_string(ico[s]));
      specs.push_back("jitter:" + std::to_string(ico[s]));
    }
    specs.push_back("file:" + bunny);
    if (!only.empty())
    {
      specs = only;
    }
    for (const auto& spec : specs)
    {
      bench::Mesh mesh = bench::MakeMesh(spec);
      runner.RunMesh(mesh);
    }

    // The triad again at the end; the floor uses the best of both.
    Runner::Info info;
    info.start1 = runner.triad1;
    info.start2 = runner.triad2;
    info.end1 = bench::Triad(1, triadN, 20);
    info.end2 = bench::Triad(2, triadN, 20);
    std::cerr << "triad at the end: 1 thread " << info.end1.bestGBs << " GB/s, 2 threads "
              << info.end2.bestGBs << " GB/s\n";
    const double best1 = std::max(info.start1.bestGBs, info.end1.bestGBs);
    const double best2 = std::max(info.start2.bestGBs, info.end2.bestGBs);
    for (auto& r : runner.rows)
    {
      r.floorMs = static_cast<double>(r.bytes) / ((r.threads >= 2 ? best2 : best1) * 1e6);
    }
    info.machine = machine;
    info.date = date;
    info.loadStart = loadStart;
    info.loadEnd = LoadAverage();
    info.command = command;
    info.totalS = (bench::NowMs() - start) / 1000.0;
    runner.WriteCsv(out + ".csv");
    runner.WriteMarkdown(out + ".md", info);
    std::cerr << "wrote " << out << ".csv and " << out << ".md; total " << info.totalS << " s\n";
  }

  if (defaults)
  {
    const double defaultsStart = bench::NowMs();
    const std::string defaultsLoad = LoadAverage();
    DefaultsRunner dr;
    if (!previous.empty())
    {
      dr.LoadPrevious(previous);
    }
#ifdef LI_BENCH_VTK91
    dr.vtk91 = LI_BENCH_VTK91;
#else
    std::cerr << "BenchSurfaceNormalsVTK91 not built (libvtk9.1 or the libvtk9-dev headers "
                 "missing: Scripts/benchmark.sh installs them): its rows stay empty\n";
#endif
    RunDefaults(dr, meshDir, defaultsOnly);
    dr.WriteCsv(out + "Defaults.csv");
    dr.WriteMarkdown(out + "Defaults.md",
      command,
      normals ? date : UtcNow(),
      machine,
      defaultsLoad,
      (bench::NowMs() - defaultsStart) / 1000.0);
    std::cerr << "wrote " << out << "Defaults.csv and " << out << "Defaults.md; section "
              << (bench::NowMs() - defaultsStart) / 1000.0 << " s\n";
  }
  return 0;
}
