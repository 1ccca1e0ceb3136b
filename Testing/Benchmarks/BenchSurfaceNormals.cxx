// SPDX-License-Identifier: BSD-3-Clause
// Point normals: time against accuracy, ours against VTK, VTK-m, Open3D and a
// plain loop, with the memory floor from a triad measured in the same run.
//
// Usage: BenchSurfaceNormals [--out PREFIX] [--bunny PATH] [--quick]
//                            [--mesh SPEC]... [--ours-only] [--command TEXT]
// Writes PREFIX.md and PREFIX.csv (default ./SurfaceNormals); --quick runs
// the 10k and 100k meshes only, --mesh only the meshes named (specs as in
// BenchMeshes.h, e.g. ico:224), --ours-only skips Open3D, VTK and VTK-m;
// --command is the command the Markdown names.
// Scripts/benchmark.sh runs it and plots.
#include "BenchHarness.h"
#include "BenchMeshes.h"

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
#include <string>
#include <sys/utsname.h>
#include <thread>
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

/// A vtkPolyData over the mesh's arrays, without copies.
vtkSmartPointer<vtkPolyData> WrapMesh(bench::Mesh& m)
{
  vtkNew<vtkFloatArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetArray(reinterpret_cast<float*>(m.points.data()),
    static_cast<vtkIdType>(3 * m.points.size()),
    /*save=*/1);
  vtkNew<vtkPoints> points;
  points->SetData(coords);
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
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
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
    const int vtkmRuns = mesh.Cells() > 500000 ? kVtkmRunsLarge : kVtkmRuns;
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
    vtkSmartPointer<vtkPolyData> input = WrapMesh(mesh);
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

} // namespace

int main(int argc, char* argv[])
{
  std::string out = "SurfaceNormals";
  std::string bunny = LI_BENCH_BUNNY;
  std::string command = "bash Scripts/benchmark.sh";
  bool quick = false;
  std::vector<std::string> only;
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
    else
    {
      std::cerr << "usage: " << argv[0]
                << " [--out PREFIX] [--bunny PATH] [--quick] [--mesh SPEC]... [--ours-only] "
                   "[--command TEXT]\n";
      return 2;
    }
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
  return 0;
}
