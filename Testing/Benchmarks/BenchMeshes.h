// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchMeshes.h
 * @brief Benchmark meshes without VTK: a seamless UV sphere, a geodesic
 * icosphere, a jittered icosphere, a reader for the legacy-VTK bunny, an OFF
 * reader (CGAL's meshes) and a binary dump that hands a mesh to a peer
 * process.
 *
 * Every sphere is the unit sphere centred at the origin, so the analytic
 * normal of a point p is p/|p|. Triangles are oriented outwards. Cells use
 * vtkCellArray's layout (offsets + connectivity, 64-bit), so VTK filters and
 * li::PointNormals read the same arrays without copies.
 *
 * A mesh is named by a spec string that both benchmark executables parse:
 * "uv:R" (R latitude rings, 2R meridians: 4R^2 triangles), "ico:F" (icosahedron
 * with every edge cut into F segments: 20F^2 triangles), "jitter:F" (ico:F with
 * every vertex moved a quarter of the mean edge length in a random tangent
 * direction, fixed seed, then reprojected onto the sphere), "file:PATH" (legacy
 * VTK), "off:PATH" (OFF), "raw:PATH" (WriteRaw's dump).
 */
#ifndef LI_BENCH_MESHES_H
#define LI_BENCH_MESHES_H

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bench
{

/// CGAL's meshes (data/meshes of Debian's libcgal-demo) that the benchmark
/// times and the tests check: real scans, sharp CAD edges (fandisk), holes,
/// polygons (mpi, double-torus-example).
constexpr const char* kCgalMeshes[] = { "fandisk",
  "fandisk_large",
  "armadillo",
  "bunny00",
  "refined_elephant",
  "mech-holes-shark",
  "holes",
  "polygon_mesh",
  "mpi",
  "double-torus-example" };

struct Mesh
{
  std::string spec;   ///< how it was made, e.g. "ico:224"
  std::string family; ///< "UV sphere", "icosphere", "jittered icosphere", "bunny"
  bool onUnitSphere = false;
  std::vector<glm::vec3> points;
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  std::size_t Cells() const { return this->offsets.size() - 1; }
};

namespace detail
{
inline void AddOutwardTriangle(Mesh& mesh,
  const std::vector<glm::dvec3>& p,
  std::int64_t a,
  std::int64_t b,
  std::int64_t c)
{
  const glm::dvec3 n = glm::cross(p[b] - p[a], p[c] - p[a]);
  if (glm::dot(n, p[a] + p[b] + p[c]) < 0)
  {
    std::swap(b, c);
  }
  mesh.connectivity.insert(mesh.connectivity.end(), { a, b, c });
  mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
}

inline void StoreFloatPoints(Mesh& mesh, const std::vector<glm::dvec3>& p)
{
  mesh.points.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    mesh.points[i] = glm::vec3(p[i]);
  }
}
} // namespace detail

/// UV sphere without a seam: two poles, `rings` latitude rings of 2*rings
/// points each, every ring closed onto its first point.
inline Mesh UVSphere(int rings)
{
  const double pi = 3.14159265358979323846;
  const int lon = 2 * rings;
  std::vector<glm::dvec3> p;
  p.reserve(2 + static_cast<std::size_t>(rings) * lon);
  p.emplace_back(0, 0, 1);
  for (int r = 0; r < rings; ++r)
  {
    const double theta = pi * (r + 1) / (rings + 1);
    for (int k = 0; k < lon; ++k)
    {
      const double phi = 2 * pi * k / lon;
      p.emplace_back(
        std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  p.emplace_back(0, 0, -1);
  const std::int64_t south = static_cast<std::int64_t>(p.size()) - 1;
  auto id = [lon](int r, int k) { return std::int64_t(1) + std::int64_t(r) * lon + (k % lon); };

  Mesh mesh;
  mesh.spec = "uv:" + std::to_string(rings);
  mesh.family = "UV sphere";
  mesh.onUnitSphere = true;
  mesh.offsets.reserve(static_cast<std::size_t>(4) * rings * rings + 1);
  mesh.connectivity.reserve(static_cast<std::size_t>(12) * rings * rings);
  for (int k = 0; k < lon; ++k)
  {
    detail::AddOutwardTriangle(mesh, p, 0, id(0, k), id(0, k + 1));
  }
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int k = 0; k < lon; ++k)
    {
      detail::AddOutwardTriangle(mesh, p, id(r, k), id(r + 1, k), id(r + 1, k + 1));
      detail::AddOutwardTriangle(mesh, p, id(r, k), id(r + 1, k + 1), id(r, k + 1));
    }
  }
  for (int k = 0; k < lon; ++k)
  {
    detail::AddOutwardTriangle(mesh, p, south, id(rings - 1, k + 1), id(rings - 1, k));
  }
  detail::StoreFloatPoints(mesh, p);
  return mesh;
}

/// Class-I geodesic sphere: each icosahedron face cut into f^2 triangles on a
/// barycentric grid, every grid point projected onto the sphere. Points on
/// the icosahedron's edges and corners are shared, never duplicated.
inline Mesh IcoSphere(int f)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<glm::dvec3, 12> corner = { glm::dvec3(-1, t, 0),
    glm::dvec3(1, t, 0),
    glm::dvec3(-1, -t, 0),
    glm::dvec3(1, -t, 0),
    glm::dvec3(0, -1, t),
    glm::dvec3(0, 1, t),
    glm::dvec3(0, -1, -t),
    glm::dvec3(0, 1, -t),
    glm::dvec3(t, 0, -1),
    glm::dvec3(t, 0, 1),
    glm::dvec3(-t, 0, -1),
    glm::dvec3(-t, 0, 1) };
  const int faces[20][3] = { { 0, 11, 5 },
    { 0, 5, 1 },
    { 0, 1, 7 },
    { 0, 7, 10 },
    { 0, 10, 11 },
    { 1, 5, 9 },
    { 5, 11, 4 },
    { 11, 10, 2 },
    { 10, 7, 6 },
    { 7, 1, 8 },
    { 3, 9, 4 },
    { 3, 4, 2 },
    { 3, 2, 6 },
    { 3, 6, 8 },
    { 3, 8, 9 },
    { 4, 9, 5 },
    { 2, 4, 11 },
    { 6, 2, 10 },
    { 8, 6, 7 },
    { 9, 8, 1 } };

  // Point ids: 12 corners, then f-1 per edge, then the face interiors.
  std::vector<glm::dvec3> p(corner.begin(), corner.end());
  std::map<std::pair<int, int>, std::int64_t> edgeBase;
  for (const auto& face : faces)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int a = std::min(face[e], face[(e + 1) % 3]);
      const int b = std::max(face[e], face[(e + 1) % 3]);
      if (edgeBase.emplace(std::make_pair(a, b), static_cast<std::int64_t>(p.size())).second)
      {
        for (int k = 1; k < f; ++k)
        {
          p.push_back(corner[a] + (corner[b] - corner[a]) * (double(k) / f));
        }
      }
    }
  }
  // Id of the point k steps from corner u towards corner v on edge (u, v).
  auto onEdge = [&](int u, int v, int k) -> std::int64_t
  {
    if (k == 0)
    {
      return u;
    }
    if (k == f)
    {
      return v;
    }
    const std::int64_t base = edgeBase.at({ std::min(u, v), std::max(u, v) });
    return u < v ? base + k - 1 : base + (f - k) - 1;
  };

  Mesh mesh;
  mesh.spec = "ico:" + std::to_string(f);
  mesh.family = "icosphere";
  mesh.onUnitSphere = true;
  mesh.offsets.reserve(static_cast<std::size_t>(20) * f * f + 1);
  mesh.connectivity.reserve(static_cast<std::size_t>(60) * f * f);
  std::vector<std::int64_t> grid(static_cast<std::size_t>(f + 1) * (f + 1));
  for (const auto& face : faces)
  {
    const int A = face[0], B = face[1], C = face[2];
    // Grid point (i, j) = A + (B - A) i/f + (C - A) j/f, i + j <= f.
    for (int i = 0; i <= f; ++i)
    {
      for (int j = 0; i + j <= f; ++j)
      {
        std::int64_t id;
        if (j == 0)
        {
          id = onEdge(A, B, i);
        }
        else if (i == 0)
        {
          id = onEdge(A, C, j);
        }
        else if (i + j == f)
        {
          id = onEdge(B, C, j);
        }
        else
        {
          id = static_cast<std::int64_t>(p.size());
          p.push_back(corner[A] + (corner[B] - corner[A]) * (double(i) / f) +
            (corner[C] - corner[A]) * (double(j) / f));
        }
        grid[static_cast<std::size_t>(i) * (f + 1) + j] = id;
      }
    }
    auto g = [&](int i, int j) { return grid[static_cast<std::size_t>(i) * (f + 1) + j]; };
    for (int i = 0; i < f; ++i)
    {
      for (int j = 0; i + j < f; ++j)
      {
        detail::AddOutwardTriangle(mesh, p, g(i, j), g(i + 1, j), g(i, j + 1));
        if (i + j + 1 < f)
        {
          detail::AddOutwardTriangle(mesh, p, g(i + 1, j), g(i + 1, j + 1), g(i, j + 1));
        }
      }
    }
  }
  for (auto& q : p)
  {
    q = glm::normalize(q);
  }
  detail::StoreFloatPoints(mesh, p);
  return mesh;
}

/// Mean edge length of a triangle mesh.
inline double MeanEdgeLength(const Mesh& mesh)
{
  double sum = 0;
  for (std::size_t c = 0; c < mesh.Cells(); ++c)
  {
    const std::int64_t* ids = mesh.connectivity.data() + mesh.offsets[c];
    const glm::dvec3 a(mesh.points[ids[0]]), b(mesh.points[ids[1]]), d(mesh.points[ids[2]]);
    sum += glm::length(b - a) + glm::length(d - b) + glm::length(a - d);
  }
  return sum / (3.0 * static_cast<double>(mesh.Cells()));
}

/// ico:f with every vertex moved by a quarter of the mean edge length in a
/// random tangent direction (std::mt19937, seed 3), then reprojected.
inline Mesh JitteredIcoSphere(int f)
{
  Mesh mesh = IcoSphere(f);
  mesh.spec = "jitter:" + std::to_string(f);
  mesh.family = "jittered icosphere";
  const double step = 0.25 * MeanEdgeLength(mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * 3.14159265358979323846);
  for (auto& q : mesh.points)
  {
    const glm::dvec3 n = glm::normalize(glm::dvec3(q));
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(n, helper));
    const glm::dvec3 v = glm::cross(n, u);
    const double a = angle(rng);
    q = glm::vec3(glm::normalize(n + step * (std::cos(a) * u + std::sin(a) * v)));
  }
  // Orientation is unchanged: a quarter edge cannot fold a triangle over.
  return mesh;
}

/// Reads the POINTS and POLYGONS sections of a legacy ASCII .vtk PolyData file
/// (the format Scripts/ConvertBunny.js writes).
inline Mesh ReadLegacyVtkPolyData(const std::string& path, const std::string& family)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  Mesh mesh;
  mesh.spec = "file:" + path;
  mesh.family = family;
  std::string word;
  while (in >> word)
  {
    if (word == "POINTS")
    {
      std::size_t n = 0;
      std::string type;
      in >> n >> type;
      mesh.points.resize(n);
      for (auto& q : mesh.points)
      {
        in >> q.x >> q.y >> q.z;
      }
    }
    else if (word == "POLYGONS")
    {
      std::size_t cells = 0, size = 0;
      in >> cells >> size;
      for (std::size_t c = 0; c < cells; ++c)
      {
        std::int64_t n = 0;
        in >> n;
        for (std::int64_t k = 0; k < n; ++k)
        {
          std::int64_t id = 0;
          in >> id;
          mesh.connectivity.push_back(id);
        }
        mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
      }
    }
  }
  if (!in.eof() || mesh.points.empty() || mesh.Cells() == 0)
  {
    throw std::runtime_error("no POINTS/POLYGONS read from " + path);
  }
  return mesh;
}

/**
 * Reads an OFF file (Object File Format, as CGAL's data/meshes): the keyword
 * OFF (or COFF, NOFF, CNOFF: per-vertex extras after x y z are skipped), the
 * counts "nv nf ne" on the keyword's line or the next, nv points (x y z
 * first on each line), then nf polygons "k i0 .. ik-1" of any size (extras
 * after the ids, e.g. a colour, skipped). '#' starts a comment; blank lines are
 * skipped. Points are read as float, as the VTK peers use them.
 */
inline Mesh ReadOff(const std::string& path, const std::string& family)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  std::string line;
  std::size_t lineNumber = 0;
  // The next line with content, comment stripped, as a stream.
  auto next = [&](std::istringstream& words) -> bool
  {
    while (std::getline(in, line))
    {
      ++lineNumber;
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        words.clear();
        words.str(line);
        return true;
      }
    }
    return false;
  };
  auto fail = [&](const std::string& what)
  { return std::runtime_error(path + ":" + std::to_string(lineNumber) + ": " + what); };

  std::istringstream words;
  std::string keyword;
  if (!next(words) || !(words >> keyword) || keyword.size() < 3 ||
    keyword.compare(keyword.size() - 3, 3, "OFF") != 0 ||
    keyword.find_first_not_of("CNOF") != std::string::npos)
  {
    throw fail("not an OFF file (OFF, COFF, NOFF or CNOFF expected)");
  }
  long long nv = -1, nf = -1;
  if (!(words >> nv))
  {
    if (!next(words) || !(words >> nv))
    {
      throw fail("no counts");
    }
  }
  if (!(words >> nf) || nv < 0 || nf < 0)
  {
    throw fail("bad counts");
  }
  Mesh mesh;
  mesh.spec = "off:" + path;
  mesh.family = family;
  mesh.points.resize(static_cast<std::size_t>(nv));
  for (auto& q : mesh.points)
  {
    if (!next(words) || !(words >> q.x >> q.y >> q.z))
    {
      throw fail("bad point");
    }
  }
  mesh.offsets.reserve(static_cast<std::size_t>(nf) + 1);
  mesh.connectivity.reserve(3 * static_cast<std::size_t>(nf));
  for (long long c = 0; c < nf; ++c)
  {
    long long k = 0;
    if (!next(words) || !(words >> k) || k < 0)
    {
      throw fail("bad polygon");
    }
    for (long long j = 0; j < k; ++j)
    {
      std::int64_t id = 0;
      if (!(words >> id))
      {
        throw fail("polygon with fewer ids than its size");
      }
      if (id < 0 || id >= nv)
      {
        throw fail("point id out of range");
      }
      mesh.connectivity.push_back(id);
    }
    mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
  }
  return mesh;
}

/**
 * A binary dump of a mesh for a peer process: the family as one line, then
 * point count, cell count, connectivity size (uint64 each), the float points,
 * the int64 offsets and connectivity, in native byte order. ReadRaw reads it
 * back (spec "raw:PATH").
 */
inline void WriteRaw(const Mesh& mesh, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  const std::uint64_t sizes[3] = { mesh.points.size(), mesh.Cells(), mesh.connectivity.size() };
  out << mesh.family << "\n";
  out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
  out.write(reinterpret_cast<const char*>(mesh.points.data()),
    static_cast<std::streamsize>(sizeof(glm::vec3) * mesh.points.size()));
  out.write(reinterpret_cast<const char*>(mesh.offsets.data()),
    static_cast<std::streamsize>(sizeof(std::int64_t) * mesh.offsets.size()));
  out.write(reinterpret_cast<const char*>(mesh.connectivity.data()),
    static_cast<std::streamsize>(sizeof(std::int64_t) * mesh.connectivity.size()));
  if (!out)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

inline Mesh ReadRaw(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  Mesh mesh;
  mesh.spec = "raw:" + path;
  std::getline(in, mesh.family);
  std::uint64_t sizes[3] = { 0, 0, 0 };
  in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
  mesh.points.resize(sizes[0]);
  mesh.offsets.resize(sizes[1] + 1);
  mesh.connectivity.resize(sizes[2]);
  in.read(reinterpret_cast<char*>(mesh.points.data()),
    static_cast<std::streamsize>(sizeof(glm::vec3) * mesh.points.size()));
  in.read(reinterpret_cast<char*>(mesh.offsets.data()),
    static_cast<std::streamsize>(sizeof(std::int64_t) * mesh.offsets.size()));
  in.read(reinterpret_cast<char*>(mesh.connectivity.data()),
    static_cast<std::streamsize>(sizeof(std::int64_t) * mesh.connectivity.size()));
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  return mesh;
}

/// Builds the mesh a spec names (see the file comment).
inline Mesh MakeMesh(const std::string& spec)
{
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "uv")
  {
    return UVSphere(std::stoi(arg));
  }
  if (kind == "ico")
  {
    return IcoSphere(std::stoi(arg));
  }
  if (kind == "jitter")
  {
    return JitteredIcoSphere(std::stoi(arg));
  }
  if (kind == "file")
  {
    return ReadLegacyVtkPolyData(arg, "bunny");
  }
  if (kind == "off")
  {
    return ReadOff(arg, "OFF mesh");
  }
  if (kind == "raw")
  {
    return ReadRaw(arg);
  }
  throw std::runtime_error("unknown mesh spec " + spec);
}

} // namespace bench

#endif
