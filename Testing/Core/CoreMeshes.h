// SPDX-License-Identifier: BSD-3-Clause
// Meshes of the core's tests (VTK-free): polygon cells in vtkCellArray's
// layout, double points.
#ifndef LI_TESTING_CORE_MESHES_H
#define LI_TESTING_CORE_MESHES_H

#include "li/PointNormals.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <tuple>
#include <vector>

namespace li
{
namespace testing
{
using glm::dvec3;

struct Mesh
{
  std::vector<dvec3> points;
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  std::size_t Cells() const { return this->offsets.size() - 1; }
  std::int64_t AddPoint(const dvec3& p)
  {
    this->points.push_back(p);
    return static_cast<std::int64_t>(this->points.size()) - 1;
  }
  void AddCell(std::initializer_list<std::int64_t> ids)
  {
    this->connectivity.insert(this->connectivity.end(), ids.begin(), ids.end());
    this->offsets.push_back(static_cast<std::int64_t>(this->connectivity.size()));
  }
  li::PolygonCells Cells2() const
  {
    return { { this->offsets.data(), this->offsets.size() },
      { this->connectivity.data(), this->connectivity.size() } };
  }
};

/// The mean of a cell's points.
inline dvec3 Centroid(const Mesh& m, std::size_t c)
{
  dvec3 sum(0.0);
  for (std::int64_t k = m.offsets[c]; k < m.offsets[c + 1]; ++k)
  {
    sum += m.points[static_cast<std::size_t>(m.connectivity[static_cast<std::size_t>(k)])];
  }
  return sum / static_cast<double>(m.offsets[c + 1] - m.offsets[c]);
}

/// UV sphere: two poles and nLat - 1 rings of nLon points (no seam
/// duplicates), 2 nLon (nLat - 1) triangles.
inline Mesh UVSphere(int nLon, int nLat, double r = 1.0, const dvec3& c = dvec3(0.0))
{
  Mesh m;
  m.AddPoint(c + dvec3(0, 0, r));
  for (int i = 1; i < nLat; ++i)
  {
    const double th = 3.14159265358979323846 * i / nLat;
    for (int j = 0; j < nLon; ++j)
    {
      const double ph = 2 * 3.14159265358979323846 * j / nLon;
      m.AddPoint(
        c + r * dvec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  const std::int64_t south = m.AddPoint(c + dvec3(0, 0, -r));
  const auto ring = [nLon](int i, int j) -> std::int64_t
  { return 1 + (i - 1) * nLon + (j % nLon); };
  for (int j = 0; j < nLon; ++j)
  {
    m.AddCell({ 0, ring(1, j), ring(1, j + 1) });
  }
  for (int i = 1; i + 1 < nLat; ++i)
  {
    for (int j = 0; j < nLon; ++j)
    {
      m.AddCell({ ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) });
      m.AddCell({ ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) });
    }
  }
  for (int j = 0; j < nLon; ++j)
  {
    m.AddCell({ south, ring(nLat - 1, j + 1), ring(nLat - 1, j) });
  }
  return m;
}

/// A cube of 6 n x n quads split into triangles, its faces bulged outward
/// by `bulge` (the edges stay sharp, about 90 degrees), outward oriented.
inline Mesh BulgedCube(int n, double bulge)
{
  Mesh m;
  std::map<std::tuple<int, int, int>, std::int64_t> ids;
  const auto id = [&](int i, int j, int k)
  {
    const auto key = std::make_tuple(i, j, k);
    const auto found = ids.find(key);
    if (found != ids.end())
    {
      return found->second;
    }
    const dvec3 p = dvec3(i, j, k) * (2.0 / n) - dvec3(1.0);
    const double r = std::max({ std::abs(p.x), std::abs(p.y), std::abs(p.z) });
    const dvec3 onFace = p * (1.0 + bulge * (1.0 - glm::dot(p, p) / (3.0 * r * r)));
    return ids[key] = m.AddPoint(onFace);
  };
  // Each face: the axis it is normal to, its side; (u, v) on it, right-handed outward.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          const auto corner = [&](int da, int db)
          {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = side ? a + da : b + db;
            c[(axis + 2) % 3] = side ? b + db : a + da;
            return id(c[0], c[1], c[2]);
          };
          const std::int64_t p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1),
                             p01 = corner(0, 1);
          m.AddCell({ p00, p10, p11 });
          m.AddCell({ p00, p11, p01 });
        }
      }
    }
  }
  return m;
}

} // namespace testing
} // namespace li

#endif
