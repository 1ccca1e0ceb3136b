// SPDX-License-Identifier: BSD-3-Clause
// li::PolygonTopology, OrientConsistently, AutoOrient and SplitSharpEdges on
// small meshes whose answers are known by construction.
#include "li/MeshTopology.h"
#include "li/Orientation.h"
#include "li/SharpEdges.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using Ids = std::vector<std::int64_t>;

/// A polygon mesh owning its arrays.
struct Mesh
{
  std::vector<glm::dvec3> points;
  Ids offsets{ 0 };
  Ids connectivity;

  void Add(std::initializer_list<std::int64_t> cell)
  {
    this->connectivity.insert(this->connectivity.end(), cell.begin(), cell.end());
    this->offsets.push_back(static_cast<std::int64_t>(this->connectivity.size()));
  }
  li::PolygonCells Cells() const { return { this->offsets, this->connectivity }; }
  li::PolygonCells CellsWith(const Ids& connectivity) const
  {
    return { this->offsets, connectivity };
  }
  std::size_t Size() const { return this->offsets.size() - 1; }
};

/// Octahedron with outward (counter-clockwise seen from outside) faces.
Mesh Octahedron(const glm::dvec3& center = glm::dvec3(0.0), double radius = 1.0)
{
  Mesh m;
  const glm::dvec3 dirs[6] = {
    { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }
  };
  for (const auto& d : dirs)
  {
    m.points.push_back(center + radius * d);
  }
  // +x=0 -x=1 +y=2 -y=3 +z=4 -z=5
  m.Add({ 0, 2, 4 });
  m.Add({ 2, 1, 4 });
  m.Add({ 1, 3, 4 });
  m.Add({ 3, 0, 4 });
  m.Add({ 2, 0, 5 });
  m.Add({ 1, 2, 5 });
  m.Add({ 3, 1, 5 });
  m.Add({ 0, 3, 5 });
  return m;
}

/// Axis-aligned unit cube of six outward quads, as vtkCubeSource numbers it.
Mesh Cube()
{
  Mesh m;
  for (int i = 0; i < 8; ++i)
  {
    m.points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  m.Add({ 0, 4, 6, 2 }); // -x
  m.Add({ 1, 3, 7, 5 }); // +x
  m.Add({ 0, 1, 5, 4 }); // -y
  m.Add({ 2, 6, 7, 3 }); // +y
  m.Add({ 0, 2, 3, 1 }); // -z
  m.Add({ 4, 5, 7, 6 }); // +z
  return m;
}

/// Unit normals of each cell by Newell's method (zero for a degenerate cell,
/// and for a cell with a point id out of range).
std::vector<glm::dvec3> Normals(const Mesh& m, const Ids& connectivity)
{
  std::vector<glm::dvec3> normals;
  const auto valid = [&m](std::int64_t id)
  { return id >= 0 && static_cast<std::size_t>(id) < m.points.size(); };
  for (std::size_t c = 0; c < m.Size(); ++c)
  {
    glm::dvec3 n(0.0);
    const std::int64_t b = m.offsets[c];
    const std::int64_t e = m.offsets[c + 1];
    if (!std::all_of(connectivity.begin() + b, connectivity.begin() + e, valid))
    {
      normals.emplace_back(0.0);
      continue;
    }
    for (std::int64_t k = b; k < e; ++k)
    {
      const glm::dvec3& p = m.points[connectivity[k]];
      const glm::dvec3& q = m.points[connectivity[k + 1 < e ? k + 1 : b]];
      n += glm::cross(p, q);
    }
    const double l = glm::length(n);
    normals.push_back(l > 0 ? n / l : glm::dvec3(0.0));
  }
  return normals;
}

/// 6 x signed volume of a closed mesh (positive when outward).
double SignedVolume(const Mesh& m, const Ids& connectivity)
{
  double v = 0.0;
  for (std::size_t c = 0; c < m.Size(); ++c)
  {
    const std::int64_t b = m.offsets[c];
    for (std::int64_t k = b + 1; k + 1 < m.offsets[c + 1]; ++k)
    {
      v += glm::dot(m.points[connectivity[b]],
        glm::cross(m.points[connectivity[k]], m.points[connectivity[k + 1]]));
    }
  }
  return v;
}

/// Every directed edge of a consistently oriented closed manifold appears
/// once and its reverse once: returns the number of directed edges without
/// their reverse or appearing twice.
int InconsistentEdges(const Mesh& m, const Ids& connectivity)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (std::size_t c = 0; c < m.Size(); ++c)
  {
    const std::int64_t b = m.offsets[c];
    const std::int64_t e = m.offsets[c + 1];
    for (std::int64_t k = b; k < e; ++k)
    {
      ++directed[{ connectivity[k], connectivity[k + 1 < e ? k + 1 : b] }];
    }
  }
  int bad = 0;
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({ edge.second, edge.first });
    if (count != 1 || reverse == directed.end() || reverse->second != 1)
    {
      ++bad;
    }
  }
  return bad;
}

std::vector<std::uint8_t> RandomFlags(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  std::vector<std::uint8_t> flags(n);
  for (auto& f : flags)
  {
    f = coin(rng) ? 1 : 0;
  }
  return flags;
}
} // namespace

TEST(MeshTopology, PointCornersAreAscendingAndGroupedByCell)
{
  Mesh m;
  m.points.resize(4);
  m.Add({ 0, 1, 2 });
  m.Add({ 2, 1, 3 });
  m.Add({ 3, 3, 0 }); // repeats point 3
  m.Add({ 0, 7, 1 }); // 7 is out of range
  const li::PolygonTopology topology(4, m.Cells());
  EXPECT_EQ(topology.NumberOfCells(), 4u);
  const auto cornersOf = [&](std::size_t p)
  {
    const auto s = topology.PointCorners(p);
    return Ids(s.begin(), s.end());
  };
  const auto cellsOf = [&](std::size_t p)
  {
    Ids cells;
    for (const std::int64_t k : topology.PointCorners(p))
    {
      EXPECT_EQ(m.connectivity[static_cast<std::size_t>(k)], static_cast<std::int64_t>(p));
      cells.push_back(topology.CornerCell(k));
    }
    return cells;
  };
  EXPECT_EQ(cornersOf(0), (Ids{ 0, 8, 9 }));
  EXPECT_EQ(cellsOf(0), (Ids{ 0, 2, 3 }));
  EXPECT_EQ(cellsOf(1), (Ids{ 0, 1, 3 }));
  EXPECT_EQ(cellsOf(2), (Ids{ 0, 1 }));
  EXPECT_EQ(cellsOf(3), (Ids{ 1, 2, 2 })); // cell 2 has point 3 twice
  // Half-edges: 0 -> 7 and 7 -> 1 touch an id out of range: no edge.
  EXPECT_EQ(topology.CornerEdge(9), -1);
  EXPECT_EQ(topology.CornerEdge(10), -1);
  EXPECT_EQ(topology.CornerEdge(6), -1);                      // 3 -> 3 has zero length
  EXPECT_GE(topology.CornerEdge(11), 0);                      // 1 -> 0
  EXPECT_EQ(topology.CornerEdge(11), topology.CornerEdge(0)); // 0 -> 1 in cell 0
  EXPECT_EQ(topology.NextCorner(8), 6);
  EXPECT_EQ(topology.PreviousCorner(6), 8);
}

TEST(MeshTopology, EdgeNeighborsAndDirections)
{
  Mesh m;
  m.points.resize(5);
  m.Add({ 0, 1, 2 });
  m.Add({ 2, 1, 3 });
  m.Add({ 1, 2, 4 }); // third cell on edge {1, 2}
  const li::PolygonTopology topology(5, m.Cells());
  Ids neighbors;
  topology.EdgeNeighbors(0, 1, 2, neighbors);
  EXPECT_EQ(neighbors, (Ids{ 1, 2 }));
  topology.EdgeNeighbors(0, 2, 0, neighbors);
  EXPECT_TRUE(neighbors.empty());
  topology.EdgeNeighbors(1, 0, 3, neighbors); // not an edge of anything
  EXPECT_TRUE(neighbors.empty());
  EXPECT_EQ(li::EdgeDirection(topology.CellPoints(0), 1, 2), 1);
  EXPECT_EQ(li::EdgeDirection(topology.CellPoints(1), 1, 2), -1);
  EXPECT_EQ(li::EdgeDirection(topology.CellPoints(0), 2, 0), 1); // the closing edge
  EXPECT_EQ(li::EdgeDirection(topology.CellPoints(0), 1, 3), 0);
}

TEST(MeshTopology, CountsBoundaryManifoldAndNonManifoldEdges)
{
  {
    const Mesh m = Octahedron();
    const li::EdgeStatistics s = li::PolygonTopology(6, m.Cells()).CountEdges();
    EXPECT_EQ(s.boundary, 0u);
    EXPECT_EQ(s.manifold, 12u);
    EXPECT_EQ(s.nonManifold, 0u);
  }
  {
    Mesh m;
    m.points.resize(5);
    m.Add({ 0, 1, 2 });
    m.Add({ 2, 1, 3 });
    m.Add({ 1, 2, 4 });
    const li::EdgeStatistics s = li::PolygonTopology(5, m.Cells()).CountEdges();
    EXPECT_EQ(s.boundary, 6u);
    EXPECT_EQ(s.manifold, 0u);
    EXPECT_EQ(s.nonManifold, 1u);
  }
  {
    Mesh m;
    m.points.resize(3);
    m.Add({ 0, 1, 1, 2 }); // the zero-length edge 1-1 is no edge
    const li::EdgeStatistics s = li::PolygonTopology(3, m.Cells()).CountEdges();
    EXPECT_EQ(s.boundary, 3u);
  }
}

TEST(MeshTopology, OrientConsistentlyRepairsRandomFlipsOnAClosedMesh)
{
  // A cube of 12 triangles and an octahedron in one mesh: two pieces.
  Mesh m = Cube();
  {
    Mesh t;
    t.points = m.points;
    for (std::size_t c = 0; c < m.Size(); ++c)
    {
      const std::int64_t* q = &m.connectivity[m.offsets[c]];
      t.Add({ q[0], q[1], q[2] });
      t.Add({ q[0], q[2], q[3] });
    }
    const Mesh o = Octahedron(glm::dvec3(5, 0, 0));
    const auto shift = static_cast<std::int64_t>(t.points.size());
    t.points.insert(t.points.end(), o.points.begin(), o.points.end());
    for (std::size_t c = 0; c < o.Size(); ++c)
    {
      const std::int64_t* q = &o.connectivity[o.offsets[c]];
      t.Add({ q[0] + shift, q[1] + shift, q[2] + shift });
    }
    m = t;
  }
  ASSERT_EQ(InconsistentEdges(m, m.connectivity), 0);
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    std::vector<std::uint8_t> flips = RandomFlags(m.Size(), seed);
    const Ids scrambled = li::ReverseCells(m.Cells(), flips);
    const Mesh input{ m.points, m.offsets, scrambled };
    const li::PolygonTopology topology(m.points.size(), input.Cells());
    std::vector<std::uint8_t> reversed(m.Size());
    std::vector<std::int64_t> component(m.Size());
    const li::OrientationStatistics s = li::OrientConsistently(topology, true, reversed, component);
    const Ids repaired = li::ReverseCells(input.Cells(), reversed);
    EXPECT_EQ(InconsistentEdges(m, repaired), 0) << "seed " << seed;
    EXPECT_EQ(s.components, 2u) << "seed " << seed;
    // Each piece keeps the orientation of its lowest-id cell (0 and 12).
    EXPECT_EQ(reversed[0], 0);
    EXPECT_EQ(reversed[12], 0);
    for (std::size_t c = 0; c < m.Size(); ++c)
    {
      const std::size_t seedCell = c < 12 ? 0 : 12;
      EXPECT_EQ(reversed[c], flips[c] ^ flips[seedCell]) << "seed " << seed << " cell " << c;
      EXPECT_EQ(component[c], c < 12 ? 0 : 1);
    }
    std::size_t count = 0;
    for (const auto r : reversed)
    {
      count += r;
    }
    EXPECT_EQ(s.reversedCells, count);
  }
}

TEST(MeshTopology, NonManifoldTraversalDecidesWhetherFinsAreOriented)
{
  // Three triangles on the edge {0, 1}; the second runs it the same way as
  // the first (inconsistent), the third the opposite way.
  Mesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0 }, { 0.5, 0, 1 } };
  m.Add({ 0, 1, 2 });
  m.Add({ 0, 1, 3 });
  m.Add({ 1, 0, 4 });
  const li::PolygonTopology topology(5, m.Cells());
  std::vector<std::uint8_t> reversed(3);
  li::OrientationStatistics s = li::OrientConsistently(topology, true, reversed);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(reversed, (std::vector<std::uint8_t>{ 0, 1, 0 }));
  s = li::OrientConsistently(topology, false, reversed);
  EXPECT_EQ(s.components, 3u);
  EXPECT_EQ(s.reversedCells, 0u);
  EXPECT_EQ(reversed, (std::vector<std::uint8_t>{ 0, 0, 0 }));
}

TEST(MeshTopology, AutoOrientTurnsClosedPiecesOutward)
{
  // Two octahedra, one far from the origin; all faces scrambled.
  Mesh m = Octahedron();
  const Mesh far = Octahedron(glm::dvec3(1e3, -2e3, 5e2), 0.25);
  for (std::size_t c = 0; c < far.Size(); ++c)
  {
    const std::int64_t* q = &far.connectivity[far.offsets[c]];
    m.Add({ q[0] + 6, q[1] + 6, q[2] + 6 });
  }
  m.points.insert(m.points.end(), far.points.begin(), far.points.end());
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    std::vector<std::uint8_t> flips = RandomFlags(m.Size(), seed);
    if (seed == 1)
    {
      std::fill(flips.begin(), flips.end(), std::uint8_t(1)); // all inside out
    }
    const Ids scrambled = li::ReverseCells(m.Cells(), flips);
    const Mesh input{ m.points, m.offsets, scrambled };
    const li::PolygonTopology topology(m.points.size(), input.Cells());
    std::vector<std::uint8_t> reversed(m.Size());
    const li::OrientationStatistics s =
      li::AutoOrient<double>(input.points, topology, true, reversed);
    EXPECT_EQ(s.components, 2u);
    EXPECT_EQ(s.closedComponents, 2u);
    EXPECT_EQ(s.orientedByVolume, 2u);
    // The result is exactly the outward input: reversed == flips.
    EXPECT_EQ(reversed, flips) << "seed " << seed;
    EXPECT_GT(SignedVolume(m, li::ReverseCells(input.Cells(), reversed)), 0.0) << "seed " << seed;
  }
}

TEST(MeshTopology, AutoOrientKeepsALoneOpenTriangle)
{
  for (const bool facingPlusX : { true, false })
  {
    Mesh m;
    m.points = { { 0, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; // normal +x
    if (facingPlusX)
    {
      m.Add({ 0, 1, 2 });
    }
    else
    {
      m.Add({ 0, 2, 1 });
    }
    const li::PolygonTopology topology(3, m.Cells());
    std::vector<std::uint8_t> reversed(1, 7);
    const li::OrientationStatistics s = li::AutoOrient<double>(m.points, topology, true, reversed);
    EXPECT_EQ(reversed[0], 0) << "facing +x: " << facingPlusX;
    EXPECT_EQ(s.reversedCells, 0u);
    EXPECT_EQ(s.closedComponents, 0u);
  }
}

TEST(MeshTopology, AutoOrientKeepsTheMajorityOfAnOpenSurface)
{
  // A fan of three coplanar triangles around point 0; the input has one face
  // against the other two. Whichever face is odd, the result is the
  // orientation of the two.
  Mesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 } };
  m.Add({ 0, 1, 2 });
  m.Add({ 0, 2, 3 });
  m.Add({ 0, 3, 4 });
  for (std::size_t odd = 0; odd < 3; ++odd)
  {
    std::vector<std::uint8_t> flips(3, 0);
    flips[odd] = 1;
    const Ids scrambled = li::ReverseCells(m.Cells(), flips);
    const Mesh input{ m.points, m.offsets, scrambled };
    const li::PolygonTopology topology(5, input.Cells());
    std::vector<std::uint8_t> reversed(3);
    li::AutoOrient<float>(
      std::vector<glm::vec3>(m.points.begin(), m.points.end()), topology, true, reversed);
    EXPECT_EQ(reversed, flips) << "odd face " << odd;
  }
}

TEST(MeshTopology, AutoOrientIgnoresNonFinitePointsForTheVolume)
{
  Mesh m = Octahedron();
  m.points.push_back({ std::nan(""), 0, 0 });
  m.Add({ 6, 0, 2 }); // a dangling cell with a NaN point: the piece is open now
  std::vector<std::uint8_t> flips(m.Size(), 1);
  flips.back() = 0;
  const Ids scrambled = li::ReverseCells(m.Cells(), flips);
  const Mesh input{ m.points, m.offsets, scrambled };
  const li::PolygonTopology topology(m.points.size(), input.Cells());
  std::vector<std::uint8_t> reversed(m.Size());
  const li::OrientationStatistics s =
    li::AutoOrient<double>(input.points, topology, true, reversed);
  // Open (the dangling cell's edges): the majority decides, i.e. the 8
  // octahedron faces are left inside-out and the dangling cell follows them.
  EXPECT_EQ(s.closedComponents, 0u);
  for (std::size_t c = 0; c + 1 < m.Size(); ++c)
  {
    EXPECT_EQ(reversed[c], 0) << "cell " << c;
  }
}

TEST(MeshTopology, SplitSharpEdgesOfACube)
{
  const Mesh m = Cube();
  const li::PolygonTopology topology(8, m.Cells());
  const std::vector<glm::dvec3> normals = Normals(m, m.connectivity);
  const li::SharpEdgeSplit split =
    li::SplitSharpEdges<double>(topology, m.connectivity, normals, 30.0);
  ASSERT_EQ(split.originalPoint.size(), 24u);
  // Each output point belongs to exactly one cell, and is a copy of the input
  // point it replaced.
  std::set<std::int64_t> used;
  for (std::size_t k = 0; k < split.connectivity.size(); ++k)
  {
    const std::int64_t id = split.connectivity[k];
    EXPECT_TRUE(used.insert(id).second) << "point " << id << " shared after splitting";
    EXPECT_EQ(split.originalPoint[id], m.connectivity[k]) << "at " << k;
  }
  for (std::int64_t p = 0; p < 8; ++p)
  {
    EXPECT_EQ(split.originalPoint[p], p);
  }
  // vtkPolyDataNormals' numbering: duplicates ordered by the point they copy.
  for (std::size_t p = 8; p + 1 < split.originalPoint.size(); ++p)
  {
    EXPECT_LE(split.originalPoint[p], split.originalPoint[p + 1]);
  }
  // Which cell keeps each input point: the lowest of its three by default, the
  // highest with HighestCellFirst (VTK 9.3's numbering); the duplicates are
  // the same points either way.
  const li::SharpEdgeSplit highest = li::SplitSharpEdges<double>(
    topology, m.connectivity, normals, 30.0, 1, li::RegionOrder::HighestCellFirst);
  ASSERT_EQ(highest.originalPoint.size(), 24u);
  EXPECT_TRUE(highest.originalPoint == split.originalPoint);
  for (std::int64_t p = 0; p < 8; ++p)
  {
    std::vector<std::size_t> cells; // the cells around p, ascending
    std::size_t keptLowest = 99;
    std::size_t keptHighest = 99;
    for (std::size_t cell = 0; cell < m.Size(); ++cell)
    {
      for (auto k = static_cast<std::size_t>(m.offsets[cell]);
           k < static_cast<std::size_t>(m.offsets[cell + 1]);
           ++k)
      {
        if (m.connectivity[k] == p)
        {
          cells.push_back(cell);
          keptLowest = split.connectivity[k] == p ? cell : keptLowest;
          keptHighest = highest.connectivity[k] == p ? cell : keptHighest;
        }
      }
    }
    ASSERT_EQ(cells.size(), 3u) << "point " << p;
    EXPECT_EQ(keptLowest, cells.front()) << "point " << p;
    EXPECT_EQ(keptHighest, cells.back()) << "point " << p;
  }
  // The cube's 90-degree edges are no features at 100 degrees.
  const li::SharpEdgeSplit none =
    li::SplitSharpEdges<double>(topology, m.connectivity, normals, 100.0);
  EXPECT_EQ(none.addedPoints, 0u);
  EXPECT_TRUE(none.originalPoint.empty());
  EXPECT_TRUE(none.connectivity.empty()); // the input connectivity stands
}

TEST(MeshTopology, SplitSharpEdgesSeparatesFinsAndDegenerateCells)
{
  // Two coplanar triangles (no feature), a third on their shared edge (a
  // non-manifold edge: always a separation), and a zero-area triangle.
  Mesh m;
  m.points = {
    { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0 }, { 0.5, 0, 1 }, { 2, 0, 0 }
  };
  m.Add({ 0, 1, 2 });
  m.Add({ 1, 0, 3 });
  m.Add({ 0, 1, 4 });
  m.Add({ 1, 5, 5 }); // degenerate, through point 1
  const li::PolygonTopology topology(6, m.Cells());
  const std::vector<glm::dvec3> normals = Normals(m, m.connectivity);
  const li::SharpEdgeSplit split =
    li::SplitSharpEdges<double>(topology, m.connectivity, normals, 179.0);
  // Points 0 and 1 are on the fin edge: three regions each (+2 points each).
  // The degenerate cell keeps point 1 and adds none.
  EXPECT_EQ(split.originalPoint.size(), 6u + 2u + 2u);
  const Ids expected = { 0, 1, 2, 8, 6, 3, 7, 9, 4, 1, 5, 5 };
  EXPECT_EQ(Ids(split.connectivity.begin(), split.connectivity.end()), expected);
  // With no fin, two coplanar triangles share their points at any angle.
  Mesh flat;
  flat.points = m.points;
  flat.Add({ 0, 1, 2 });
  flat.Add({ 1, 0, 3 });
  const li::PolygonTopology flatTopology(6, flat.Cells());
  const li::SharpEdgeSplit flatSplit = li::SplitSharpEdges<double>(
    flatTopology, flat.connectivity, Normals(flat, flat.connectivity), 1.0);
  EXPECT_EQ(flatSplit.addedPoints, 0u);
}

namespace
{
/// The surface of the cube [0, n]^3 as 6 n^2 outward quads on an integer
/// grid of 6 n^2 + 2 points (points shared between faces).
Mesh SubdividedCube(int n)
{
  Mesh m;
  std::map<std::tuple<int, int, int>, std::int64_t> ids;
  const auto id = [&](int x, int y, int z)
  {
    const auto key = std::make_tuple(x, y, z);
    const auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    m.points.emplace_back(x, y, z);
    return ids[key] = static_cast<std::int64_t>(m.points.size() - 1);
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const int side : { 0, n })
    {
      for (int u = 0; u < n; ++u)
      {
        for (int v = 0; v < n; ++v)
        {
          const auto at = [&](int a, int b)
          {
            int c[3];
            c[axis] = side;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return id(c[0], c[1], c[2]);
          };
          // Counter-clockwise seen from outside: (u,v) (u+1,v) (u+1,v+1) (u,v+1)
          // faces +axis; reverse it on the low side.
          if (side == n)
          {
            m.Add({ at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1) });
          }
          else
          {
            m.Add({ at(u, v), at(u, v + 1), at(u + 1, v + 1), at(u + 1, v) });
          }
        }
      }
    }
  }
  return m;
}
} // namespace

TEST(MeshTopology, SplitSharpEdgesCountsOnASubdividedCubeForAnyThreadCount)
{
  const int n = 40; // 9602 points: several point ranges per thread count
  const Mesh m = SubdividedCube(n);
  ASSERT_EQ(m.points.size(), static_cast<std::size_t>(6 * n * n + 2));
  ASSERT_EQ(InconsistentEdges(m, m.connectivity), 0);
  const li::PolygonTopology topology(m.points.size(), m.Cells());
  const std::vector<glm::dvec3> normals = Normals(m, m.connectivity);
  // Corners are in 3 faces (+2 points each), other edge points in 2 (+1).
  const std::size_t expected = 6 * n * n + 2 + 8 * 2 + 12 * (n - 1);
  const li::SharpEdgeSplit serial =
    li::SplitSharpEdges<double>(topology, m.connectivity, normals, 30.0, 1);
  EXPECT_EQ(serial.originalPoint.size(), expected);
  for (const unsigned threads : { 2u, 3u, 7u, 0u })
  {
    const li::SharpEdgeSplit parallel =
      li::SplitSharpEdges<double>(topology, m.connectivity, normals, 30.0, threads);
    EXPECT_TRUE(parallel.originalPoint == serial.originalPoint) << "threads " << threads;
    EXPECT_TRUE(parallel.connectivity == serial.connectivity) << "threads " << threads;
  }
  // After splitting, every cell's points lie on its own face plane only:
  // no point is shared by two cells of different normals.
  std::map<std::int64_t, glm::dvec3> normalOfPoint;
  for (std::size_t c = 0; c < m.Size(); ++c)
  {
    for (std::int64_t k = m.offsets[c]; k < m.offsets[c + 1]; ++k)
    {
      const auto [it, inserted] = normalOfPoint.emplace(serial.connectivity[k], normals[c]);
      EXPECT_TRUE(inserted || it->second == normals[c]) << "point " << serial.connectivity[k];
      EXPECT_EQ(serial.originalPoint[serial.connectivity[k]], m.connectivity[k]);
    }
  }
}

// --- Against the reference implementation ---------------------------------
// The first implementation (Testing/Core/Reference) found edge neighbours by
// intersecting two points' cell lists; the edge structure must reproduce its
// every answer, bit for bit, on meshes with every irregularity: random flips,
// fins (non-manifold edges), repeated points, zero-length edges, ids out of
// range, polygons, lone cells and degenerate cells.
#include "Reference/ReferenceTopology.h"

namespace
{
/// A jittered lat-long sphere of triangles and quads, then `extra` random
/// polygons over its points (3 to 6 ids, some repeated, some out of range).
Mesh StressMesh(unsigned seed, int rings, int extra)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Mesh m;
  const int segments = 2 * rings;
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const double theta = 3.14159265358979 * (i + (i > 0 && i < rings ? jitter(rng) : 0)) / rings;
      const double phi = 2 * 3.14159265358979 * (j + jitter(rng)) / segments;
      m.points.emplace_back(
        std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  const auto id = [&](int i, int j) { return std::int64_t(i * segments + (j % segments)); };
  std::bernoulli_distribution quad(0.3);
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      if (quad(rng))
      {
        m.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        m.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  const auto n = static_cast<std::int64_t>(m.points.size());
  std::uniform_int_distribution<std::int64_t> point(-2, n + 1);
  std::uniform_int_distribution<int> size(3, 6);
  std::bernoulli_distribution repeat(0.2);
  for (int c = 0; c < extra; ++c)
  {
    const int k = size(rng);
    Ids cell;
    for (int i = 0; i < k; ++i)
    {
      cell.push_back(!cell.empty() && repeat(rng) ? cell.back() : point(rng));
    }
    m.connectivity.insert(m.connectivity.end(), cell.begin(), cell.end());
    m.offsets.push_back(static_cast<std::int64_t>(m.connectivity.size()));
  }
  // Fins: copies of existing cells' edges with a new apex (non-manifold edges).
  std::uniform_int_distribution<std::size_t> anyCell(0, m.Size() - 1);
  for (int f = 0; f < extra / 2; ++f)
  {
    const std::size_t c = anyCell(rng);
    m.Add({ m.connectivity[m.offsets[c]], m.connectivity[m.offsets[c] + 1], point(rng) });
  }
  return m;
}

li::reference::PolygonTopology ReferenceOf(const Mesh& m, const Ids& connectivity)
{
  return li::reference::PolygonTopology(m.points.size(), m.CellsWith(connectivity));
}
} // namespace

TEST(MeshTopology, EdgeStructureMatchesTheReferenceOnStressMeshes)
{
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    Mesh m = StressMesh(seed, 6 + static_cast<int>(seed), 8 * static_cast<int>(seed));
    const Ids scrambled = li::ReverseCells(m.Cells(), RandomFlags(m.Size(), seed + 100));
    const li::reference::PolygonTopology reference = ReferenceOf(m, scrambled);
    for (const unsigned threads : { 1u, 2u, 3u })
    {
      const li::PolygonTopology topology(m.points.size(), m.CellsWith(scrambled), threads);
      const std::string context =
        "seed " + std::to_string(seed) + ", threads " + std::to_string(threads);
      const li::EdgeStatistics mine = topology.CountEdges();
      const li::reference::EdgeStatistics theirs = reference.CountEdges();
      EXPECT_EQ(mine.boundary, theirs.boundary) << context;
      EXPECT_EQ(mine.manifold, theirs.manifold) << context;
      EXPECT_EQ(mine.nonManifold, theirs.nonManifold) << context;
      Ids a;
      Ids b;
      for (std::size_t c = 0; c < m.Size(); ++c)
      {
        const auto pts = topology.CellPoints(c);
        for (std::size_t i = 0; i < pts.size(); ++i)
        {
          const std::int64_t p = pts[i];
          const std::int64_t q = pts[(i + 1) % pts.size()];
          topology.EdgeNeighbors(static_cast<std::int64_t>(c), p, q, a);
          reference.EdgeNeighbors(static_cast<std::int64_t>(c), p, q, b);
          ASSERT_EQ(a, b) << context << ", cell " << c << ", edge " << p << "-" << q;
        }
      }
      for (const bool nonManifold : { true, false })
      {
        std::vector<std::uint8_t> mineReversed(m.Size());
        std::vector<std::uint8_t> theirReversed(m.Size());
        std::vector<std::int64_t> mineComponent(m.Size());
        std::vector<std::int64_t> theirComponent(m.Size());
        const li::OrientationStatistics s1 =
          li::OrientConsistently(topology, nonManifold, mineReversed, mineComponent);
        const li::reference::OrientationStatistics s2 =
          li::reference::OrientConsistently(reference, nonManifold, theirReversed, theirComponent);
        EXPECT_EQ(mineReversed, theirReversed) << context << ", non-manifold " << nonManifold;
        EXPECT_EQ(mineComponent, theirComponent) << context;
        EXPECT_EQ(s1.reversedCells, s2.reversedCells) << context;
        EXPECT_EQ(s1.components, s2.components) << context;
        if (li::IsConsistentlyOriented(topology, nonManifold))
        {
          EXPECT_EQ(s2.reversedCells, 0u) << context << ": called consistent, reference reverses";
        }
        li::AutoOrient<double>(m.points, topology, nonManifold, mineReversed);
        li::reference::AutoOrient<double>(m.points, reference, nonManifold, theirReversed);
        EXPECT_EQ(mineReversed, theirReversed) << context << ", AutoOrient";
      }
      // Splitting the consistently oriented mesh at several angles.
      std::vector<std::uint8_t> reversed(m.Size());
      li::reference::OrientConsistently(reference, true, reversed);
      const Ids oriented = li::ReverseCells(m.CellsWith(scrambled), reversed);
      const std::vector<glm::dvec3> normals = Normals(m, oriented);
      for (const double angle : { 1.0, 30.0, 60.0, 179.0 })
      {
        const li::SharpEdgeSplit mineSplit =
          li::SplitSharpEdges<double>(topology, oriented, normals, angle, threads);
        for (const li::RegionOrder order :
          { li::RegionOrder::LowestCellFirst, li::RegionOrder::HighestCellFirst })
        {
          const li::SharpEdgeSplit ordered =
            li::SplitSharpEdges<double>(topology, oriented, normals, angle, threads, order);
          const li::reference::SharpEdgeSplit theirSplit =
            li::reference::SplitSharpEdges<double>(reference, oriented, normals, angle, 1, order);
          const std::size_t added = theirSplit.originalPoint.size() - m.points.size();
          const std::string where = context + ", angle " + std::to_string(angle) +
            (order == li::RegionOrder::LowestCellFirst ? ", lowest cell first"
                                                       : ", highest cell first");
          ASSERT_EQ(ordered.addedPoints, added) << where;
          EXPECT_EQ(ordered.addedPoints, mineSplit.addedPoints) << where;
          if (added > 0)
          {
            EXPECT_EQ(Ids(ordered.connectivity.begin(), ordered.connectivity.end()),
              theirSplit.connectivity)
              << where;
            EXPECT_EQ(Ids(ordered.originalPoint.begin(), ordered.originalPoint.end()),
              theirSplit.originalPoint)
              << where;
          }
          else
          {
            EXPECT_EQ(theirSplit.connectivity, oriented) << where;
          }
          if (order == li::RegionOrder::LowestCellFirst)
          {
            EXPECT_TRUE(ordered.connectivity == mineSplit.connectivity) << where << ": the default";
          }
        }
        // The two passes apart, the fan steps made by the split itself: the same.
        li::EdgeClasses classes;
        li::ClassifyEdges<double>(topology, normals, angle, threads, classes, false);
        EXPECT_TRUE(classes.step.empty());
        const li::SharpEdgeSplit fromClasses =
          li::SplitByClasses(topology, oriented, classes, threads);
        EXPECT_EQ(fromClasses.addedPoints, mineSplit.addedPoints) << context;
        EXPECT_TRUE(fromClasses.connectivity == mineSplit.connectivity) << context;
        EXPECT_TRUE(fromClasses.originalPoint == mineSplit.originalPoint) << context;
        li::EdgeClasses withSteps;
        li::ClassifyEdges<double>(topology, normals, angle, 1, withSteps, true);
        EXPECT_TRUE(li::SameClasses(classes, withSteps)) << context;
        li::Buffer<li::TopologyIndex> steps;
        li::FanSteps(topology, classes, steps, threads);
        EXPECT_TRUE(steps == withSteps.step) << context;
        // Another angle that splits differently has other classes.
        li::EdgeClasses other;
        li::ClassifyEdges<double>(
          topology, normals, angle + 0.5 * (180.0 - angle), 1, other, false);
        const li::SharpEdgeSplit otherSplit = li::SplitByClasses(topology, oriented, other, 1);
        if (otherSplit.addedPoints != mineSplit.addedPoints)
        {
          EXPECT_FALSE(li::SameClasses(classes, other)) << context;
        }
      }
    }
  }
}

TEST(MeshTopology, IsConsistentlyOrientedSeesOneFlippedCell)
{
  const Mesh m = Octahedron();
  EXPECT_TRUE(li::IsConsistentlyOriented(li::PolygonTopology(6, m.Cells()), true));
  for (std::size_t flip = 0; flip < m.Size(); ++flip)
  {
    std::vector<std::uint8_t> flags(m.Size(), 0);
    flags[flip] = 1;
    const Ids one = li::ReverseCells(m.Cells(), flags);
    EXPECT_FALSE(li::IsConsistentlyOriented(li::PolygonTopology(6, m.CellsWith(one)), true))
      << "cell " << flip;
  }
}
