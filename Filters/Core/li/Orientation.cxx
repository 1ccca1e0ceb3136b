// SPDX-License-Identifier: BSD-3-Clause
#include "li/Orientation.h"

#include "li/Parallel.h"
#include "li/Vector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace li
{

int EdgeDirection(Span<const std::int64_t> cellPoints, std::int64_t a, std::int64_t b) noexcept
{
  const std::size_t n = cellPoints.size();
  int direction = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int64_t p = cellPoints[i];
    const std::int64_t q = cellPoints[i + 1 < n ? i + 1 : 0];
    if (p == a && q == b)
    {
      return 1;
    }
    if (p == b && q == a)
    {
      direction = -1;
    }
  }
  return direction;
}

bool IsConsistentlyOriented(const PolygonTopology& topology, bool nonManifoldTraversal)
{
  // Irregular edges, and non-manifold ones the traversal crosses: the
  // traversal decides.
  if (topology.NumberOfIrregularEdges() > 0 ||
    (nonManifoldTraversal && topology.NumberOfNonManifoldEdges() > 0))
  {
    return false;
  }
  // Every other crossed edge has twins, which must start at different points.
  const PolygonCells& cells = topology.Cells();
  const unsigned nThreads = topology.Threads();
  std::vector<std::uint8_t> consistent(nThreads, 1);
  ParallelRanges(cells.connectivity.size(),
    nThreads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      for (std::size_t h = begin; h < end; ++h)
      {
        const auto k = static_cast<std::int64_t>(h);
        if (topology.Twin(k) >= 0 && !topology.TwinAgrees(k))
        {
          consistent[t] = 0;
          return;
        }
      }
    });
  return std::all_of(consistent.begin(), consistent.end(), [](std::uint8_t c) { return c != 0; });
}

OrientationStatistics OrientConsistently(const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed,
  Span<std::int64_t> component)
{
  OrientationStatistics statistics;
  const std::size_t numberOfCells = topology.NumberOfCells();
  const PolygonCells& cells = topology.Cells();
  const std::int64_t* conn = cells.connectivity.data();
  std::fill(reversed.begin(), reversed.end(), std::uint8_t(0));
  std::vector<std::uint8_t> visited(numberOfCells, 0);
  std::vector<std::int64_t> wave;
  std::vector<std::int64_t> nextWave;
  for (std::size_t seed = 0; seed < numberOfCells; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    const auto piece = static_cast<std::int64_t>(statistics.components++);
    visited[seed] = 1;
    if (!component.empty())
    {
      component[seed] = piece;
    }
    wave.assign(1, static_cast<std::int64_t>(seed));
    // Breadth-first, wave by wave, as vtkPolyDataNormals::TraverseAndOrder.
    while (!wave.empty())
    {
      nextWave.clear();
      for (const std::int64_t cell : wave)
      {
        const std::int64_t begin = cells.offsets[static_cast<std::size_t>(cell)];
        const std::int64_t n = cells.offsets[static_cast<std::size_t>(cell) + 1] - begin;
        const bool flipped = reversed[static_cast<std::size_t>(cell)] != 0;
        // The cell's edges a -> b in its current order: half-edge j as
        // stored, or reversed (edges n-2, ..., 0, then n-1, each run
        // backwards).
        for (std::int64_t j = 0; j < n; ++j)
        {
          const std::int64_t h = begin + (!flipped ? j : (j <= n - 2 ? n - 2 - j : n - 1));
          const std::int64_t edge = topology.CornerEdge(h);
          if (edge < 0)
          {
            continue; // zero length or an id out of range: no neighbour
          }
          const auto e = static_cast<std::size_t>(edge);
          if (topology.EdgeCellCount(e) != 2 && !nonManifoldTraversal)
          {
            continue;
          }
          const std::int64_t from = conn[h];
          const std::int64_t to = conn[topology.NextCorner(h)];
          const std::int64_t b = flipped ? from : to; // we run a -> b
          const Span<const TopologyIndex> halfEdges = topology.EdgeCorners(e);
          for (std::size_t i = 0; i < halfEdges.size();)
          {
            const std::int64_t neighbor = topology.CornerCell(halfEdges[i]);
            // A consistent neighbour runs b -> a (one of its half-edges here
            // starts at b).
            bool runsBack = false;
            for (; i < halfEdges.size() && topology.CornerCell(halfEdges[i]) == neighbor; ++i)
            {
              runsBack = runsBack || conn[halfEdges[i]] == b;
            }
            if (neighbor == cell || visited[static_cast<std::size_t>(neighbor)])
            {
              continue;
            }
            if (!runsBack)
            {
              reversed[static_cast<std::size_t>(neighbor)] = 1;
              ++statistics.reversedCells;
            }
            visited[static_cast<std::size_t>(neighbor)] = 1;
            if (!component.empty())
            {
              component[static_cast<std::size_t>(neighbor)] = piece;
            }
            nextWave.push_back(neighbor);
          }
        }
      }
      std::swap(wave, nextWave);
    }
  }
  return statistics;
}

template<typename P>
OrientationStatistics OrientPieces(Span<const Vec3<P>> points,
  const PolygonTopology& topology,
  Span<const std::int64_t> component,
  OrientationStatistics statistics,
  Span<std::uint8_t> reversed)
{
  const std::size_t numberOfCells = topology.NumberOfCells();
  struct Piece
  {
    bool closed = true;
    bool hasReference = false;
    glm::dvec3 reference{ 0.0 };
    double volume = 0.0;         // 6 V, with the cells' current orientation
    double absoluteVolume = 0.0; // sum of |6 V| of the tetrahedra
    double keptArea = 0.0;       // area of cells in their input orientation
    double reversedArea = 0.0;   // area of cells the traversal reversed
  };
  std::vector<Piece> pieces(statistics.components);
  const std::size_t numberOfPoints = points.size();
  const std::int64_t* conn = topology.Cells().connectivity.data();
  const auto valid = [numberOfPoints](std::int64_t id)
  { return id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints; };

  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    Piece& piece = pieces[static_cast<std::size_t>(component[c])];
    const Span<const std::int64_t> pts = topology.CellPoints(c);
    const std::size_t n = pts.size();
    const std::int64_t begin = topology.Cells().offsets[c];
    // Open: an edge that no other cell shares (or an id out of range).
    for (std::size_t i = 0; i < n && piece.closed; ++i)
    {
      const auto h = begin + static_cast<std::int64_t>(i);
      if (conn[h] == conn[topology.NextCorner(h)])
      {
        continue;
      }
      const std::int64_t edge = topology.CornerEdge(h);
      piece.closed = edge >= 0 && topology.EdgeCellCount(static_cast<std::size_t>(edge)) > 1;
    }
    if (n < 3)
    {
      continue;
    }
    bool finite = true;
    for (std::size_t i = 0; i < n && finite; ++i)
    {
      finite = valid(pts[i]) && IsFinite(points[static_cast<std::size_t>(pts[i])]);
    }
    if (!finite)
    {
      continue;
    }
    const auto point = [&](std::size_t i)
    { return glm::dvec3(points[static_cast<std::size_t>(pts[i])]); };
    if (!piece.hasReference)
    {
      piece.reference = point(0);
      piece.hasReference = true;
    }
    // Fan from the first point, in the input order; the sign follows the flag.
    const double sign = reversed[c] ? -1.0 : 1.0;
    const glm::dvec3 p0 = point(0) - piece.reference;
    glm::dvec3 areaVector(0.0);
    double volume = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      const glm::dvec3 p1 = point(i) - piece.reference;
      const glm::dvec3 p2 = point(i + 1) - piece.reference;
      const double tetrahedron = glm::dot(p0, glm::cross(p1, p2));
      volume += tetrahedron;
      piece.absoluteVolume += std::abs(tetrahedron);
      areaVector += glm::cross(p1 - p0, p2 - p0);
    }
    piece.volume += sign * volume;
    const double area = 0.5 * glm::length(areaVector);
    (reversed[c] ? piece.reversedArea : piece.keptArea) += std::isfinite(area) ? area : 0.0;
  }

  statistics.closedComponents = 0;
  statistics.orientedByVolume = 0;
  std::vector<std::uint8_t> flipPiece(pieces.size(), 0);
  for (std::size_t k = 0; k < pieces.size(); ++k)
  {
    const Piece& piece = pieces[k];
    if (piece.closed)
    {
      ++statistics.closedComponents;
    }
    const bool volumeDecides = piece.closed && std::isfinite(piece.volume) &&
      std::abs(piece.volume) > 1e-6 * piece.absoluteVolume;
    if (volumeDecides)
    {
      ++statistics.orientedByVolume;
      flipPiece[k] = piece.volume < 0.0;
    }
    else
    {
      flipPiece[k] = piece.reversedArea > piece.keptArea;
    }
  }
  std::size_t reversedCells = 0;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    reversed[c] =
      static_cast<std::uint8_t>(reversed[c] ^ flipPiece[static_cast<std::size_t>(component[c])]);
    reversedCells += reversed[c];
  }
  statistics.reversedCells = reversedCells;
  return statistics;
}

template<typename P>
OrientationStatistics AutoOrient(Span<const Vec3<P>> points,
  const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed)
{
  std::vector<std::int64_t> component(topology.NumberOfCells(), 0);
  const OrientationStatistics statistics =
    OrientConsistently(topology, nonManifoldTraversal, reversed, component);
  return OrientPieces<P>(points, topology, component, statistics, reversed);
}

void ReverseCells(const PolygonCells& cells,
  Span<const std::uint8_t> reversed,
  Span<std::int64_t> connectivity,
  unsigned threads)
{
  const std::size_t numberOfCells = cells.Size();
  ParallelRanges(numberOfCells,
    ResolveThreads(threads, numberOfCells),
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      if (begin == end)
      {
        return;
      }
      std::copy(cells.connectivity.begin() + cells.offsets[begin],
        cells.connectivity.begin() + cells.offsets[end],
        connectivity.begin() + cells.offsets[begin]);
      for (std::size_t c = begin; c < end; ++c)
      {
        if (reversed[c])
        {
          std::reverse(
            connectivity.begin() + cells.offsets[c], connectivity.begin() + cells.offsets[c + 1]);
        }
      }
    });
}

std::vector<std::int64_t> ReverseCells(const PolygonCells& cells, Span<const std::uint8_t> reversed)
{
  std::vector<std::int64_t> connectivity(cells.connectivity.size());
  ReverseCells(cells, reversed, connectivity, 1);
  return connectivity;
}

template OrientationStatistics OrientPieces<float>(Span<const Vec3<float>>,
  const PolygonTopology&,
  Span<const std::int64_t>,
  OrientationStatistics,
  Span<std::uint8_t>);
template OrientationStatistics OrientPieces<double>(Span<const Vec3<double>>,
  const PolygonTopology&,
  Span<const std::int64_t>,
  OrientationStatistics,
  Span<std::uint8_t>);
template OrientationStatistics AutoOrient<float>(Span<const Vec3<float>>,
  const PolygonTopology&,
  bool,
  Span<std::uint8_t>);
template OrientationStatistics AutoOrient<double>(Span<const Vec3<double>>,
  const PolygonTopology&,
  bool,
  Span<std::uint8_t>);

} // namespace li
