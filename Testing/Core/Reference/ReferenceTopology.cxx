// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceTopology.h"

#include "li/Vector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

namespace li
{
namespace reference
{

PolygonTopology::PolygonTopology(std::size_t numberOfPoints, const PolygonCells& cells)
  : CellArray(cells)
  , NumPoints(numberOfPoints)
  , LinkOffsets(numberOfPoints + 1, 0)
{
  const std::size_t numberOfCells = cells.Size();
  const auto inRange = [numberOfPoints](std::int64_t id)
  { return id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints; };
  // A cell is linked to a point once, even when it repeats the point.
  std::vector<std::int64_t> lastCell(numberOfPoints, -1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
    {
      const std::int64_t p = cells.connectivity[k];
      if (inRange(p) && lastCell[p] != static_cast<std::int64_t>(c))
      {
        lastCell[p] = static_cast<std::int64_t>(c);
        ++this->LinkOffsets[p + 1];
      }
    }
  }
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    this->LinkOffsets[p + 1] += this->LinkOffsets[p];
  }
  this->Links.resize(static_cast<std::size_t>(this->LinkOffsets[numberOfPoints]));
  // Cells are visited in ascending order, so each point's list is ascending
  // and a repeat of the same cell is the list's last entry.
  std::vector<std::int64_t> fill(this->LinkOffsets.begin(), this->LinkOffsets.end() - 1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
    {
      const std::int64_t p = cells.connectivity[k];
      if (inRange(p) &&
        (fill[p] == this->LinkOffsets[p] ||
          this->Links[fill[p] - 1] != static_cast<std::int64_t>(c)))
      {
        this->Links[fill[p]++] = static_cast<std::int64_t>(c);
      }
    }
  }
}

Span<const std::int64_t> PolygonTopology::CellPoints(std::size_t cell) const noexcept
{
  const std::int64_t begin = this->CellArray.offsets[cell];
  const std::int64_t end = this->CellArray.offsets[cell + 1];
  return { this->CellArray.connectivity.data() + begin, static_cast<std::size_t>(end - begin) };
}

Span<const std::int64_t> PolygonTopology::PointCells(std::size_t point) const noexcept
{
  const std::int64_t begin = this->LinkOffsets[point];
  const std::int64_t end = this->LinkOffsets[point + 1];
  return { this->Links.data() + begin, static_cast<std::size_t>(end - begin) };
}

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

void PolygonTopology::EdgeNeighbors(std::int64_t cell,
  std::int64_t a,
  std::int64_t b,
  std::vector<std::int64_t>& neighbors) const
{
  neighbors.clear();
  if (a == b || a < 0 || b < 0 || static_cast<std::uint64_t>(a) >= this->NumPoints ||
    static_cast<std::uint64_t>(b) >= this->NumPoints)
  {
    return;
  }
  // The cells using both points: the intersection of the two ascending
  // lists, which touches no connectivity. A triangle with both points has the
  // edge; a larger polygon may have them apart, so it is checked.
  const Span<const std::int64_t> aCells = this->PointCells(static_cast<std::size_t>(a));
  const Span<const std::int64_t> bCells = this->PointCells(static_cast<std::size_t>(b));
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < aCells.size() && j < bCells.size())
  {
    if (aCells[i] < bCells[j])
    {
      ++i;
    }
    else if (bCells[j] < aCells[i])
    {
      ++j;
    }
    else
    {
      const std::int64_t other = aCells[i];
      ++i;
      ++j;
      if (other == cell)
      {
        continue;
      }
      const Span<const std::int64_t> pts = this->CellPoints(static_cast<std::size_t>(other));
      if (pts.size() == 3 || EdgeDirection(pts, a, b) != 0)
      {
        neighbors.push_back(other);
      }
    }
  }
}

EdgeStatistics PolygonTopology::CountEdges() const
{
  EdgeStatistics statistics;
  std::vector<std::int64_t> neighbors;
  const std::size_t numberOfCells = this->NumberOfCells();
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const Span<const std::int64_t> pts = this->CellPoints(c);
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::int64_t a = pts[i];
      const std::int64_t b = pts[i + 1 < n ? i + 1 : 0];
      if (a == b || a < 0 || b < 0 || static_cast<std::uint64_t>(a) >= this->NumPoints ||
        static_cast<std::uint64_t>(b) >= this->NumPoints)
      {
        continue;
      }
      // Count the edge once: at its lowest-id cell, at its first occurrence there.
      bool first = true;
      for (std::size_t j = 0; j < i && first; ++j)
      {
        const std::int64_t p = pts[j];
        const std::int64_t q = pts[j + 1 < n ? j + 1 : 0];
        first = !((p == a && q == b) || (p == b && q == a));
      }
      if (!first)
      {
        continue;
      }
      this->EdgeNeighbors(static_cast<std::int64_t>(c), a, b, neighbors);
      if (!neighbors.empty() && neighbors.front() < static_cast<std::int64_t>(c))
      {
        continue;
      }
      if (neighbors.empty())
      {
        ++statistics.boundary;
      }
      else if (neighbors.size() == 1)
      {
        ++statistics.manifold;
      }
      else
      {
        ++statistics.nonManifold;
      }
    }
  }
  return statistics;
}

OrientationStatistics OrientConsistently(const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed,
  Span<std::int64_t> component)
{
  OrientationStatistics statistics;
  const std::size_t numberOfCells = topology.NumberOfCells();
  std::fill(reversed.begin(), reversed.end(), std::uint8_t(0));
  std::vector<std::uint8_t> visited(numberOfCells, 0);
  std::vector<std::int64_t> wave;
  std::vector<std::int64_t> nextWave;
  std::vector<std::int64_t> neighbors;
  std::vector<std::int64_t> current; // a cell's points in its current order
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
        const Span<const std::int64_t> pts = topology.CellPoints(static_cast<std::size_t>(cell));
        current.assign(pts.begin(), pts.end());
        if (reversed[cell])
        {
          std::reverse(current.begin(), current.end());
        }
        const std::size_t n = current.size();
        for (std::size_t j = 0; j < n; ++j)
        {
          const std::int64_t a = current[j];
          const std::int64_t b = current[j + 1 < n ? j + 1 : 0];
          topology.EdgeNeighbors(cell, a, b, neighbors);
          if (neighbors.size() != 1 && !nonManifoldTraversal)
          {
            continue;
          }
          for (const std::int64_t neighbor : neighbors)
          {
            if (visited[neighbor])
            {
              continue;
            }
            // We run a -> b; a consistent neighbour runs b -> a.
            const Span<const std::int64_t> neighborPts =
              topology.CellPoints(static_cast<std::size_t>(neighbor));
            if (EdgeDirection(neighborPts, b, a) != 1)
            {
              reversed[neighbor] = 1;
              ++statistics.reversedCells;
            }
            visited[neighbor] = 1;
            if (!component.empty())
            {
              component[neighbor] = piece;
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
OrientationStatistics AutoOrient(Span<const Vec3<P>> points,
  const PolygonTopology& topology,
  bool nonManifoldTraversal,
  Span<std::uint8_t> reversed)
{
  const std::size_t numberOfCells = topology.NumberOfCells();
  std::vector<std::int64_t> component(numberOfCells, 0);
  OrientationStatistics statistics =
    OrientConsistently(topology, nonManifoldTraversal, reversed, component);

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
  std::vector<std::int64_t> neighbors;
  const std::size_t numberOfPoints = points.size();
  const auto valid = [numberOfPoints](std::int64_t id)
  { return id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints; };

  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    Piece& piece = pieces[component[c]];
    const Span<const std::int64_t> pts = topology.CellPoints(c);
    const std::size_t n = pts.size();
    // Open: an edge that no other cell shares.
    for (std::size_t i = 0; i < n && piece.closed; ++i)
    {
      const std::int64_t a = pts[i];
      const std::int64_t b = pts[i + 1 < n ? i + 1 : 0];
      if (a == b)
      {
        continue;
      }
      topology.EdgeNeighbors(static_cast<std::int64_t>(c), a, b, neighbors);
      piece.closed = !neighbors.empty();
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
    reversed[c] = static_cast<std::uint8_t>(reversed[c] ^ flipPiece[component[c]]);
    reversedCells += reversed[c];
  }
  statistics.reversedCells = reversedCells;
  return statistics;
}

std::vector<std::int64_t> ReverseCells(const PolygonCells& cells, Span<const std::uint8_t> reversed)
{
  std::vector<std::int64_t> connectivity(cells.connectivity.begin(), cells.connectivity.end());
  const std::size_t numberOfCells = cells.Size();
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    if (reversed[c])
    {
      std::reverse(
        connectivity.begin() + cells.offsets[c], connectivity.begin() + cells.offsets[c + 1]);
    }
  }
  return connectivity;
}

namespace
{
/// A cell around a point that gets a duplicate of the point: region > 0 of
/// the point's `regions` regions.
struct SplitEntry
{
  std::int64_t point;
  std::int64_t cell;
  int region;
  int regions;
};

/// Labels the regions around each point of [begin, end) and appends the
/// cells outside region 0, in ascending point order.
template<typename N>
void LabelRegions(const PolygonTopology& topology,
  Span<const Vec3<N>> faceNormals,
  double cosAngle,
  RegionOrder order,
  std::size_t begin,
  std::size_t end,
  std::vector<SplitEntry>& entries)
{
  std::vector<int> region;        // region of each cell around the point
  std::vector<std::size_t> stack; // positions in the point's cell list
  std::vector<std::int64_t> neighbors;
  const auto degenerate = [&faceNormals](std::int64_t cell)
  {
    const Vec3<N>& n = faceNormals[static_cast<std::size_t>(cell)];
    return n.x == N(0) && n.y == N(0) && n.z == N(0);
  };
  for (std::size_t p = begin; p < end; ++p)
  {
    const Span<const std::int64_t> around = topology.PointCells(p);
    const std::size_t count = around.size();
    if (count <= 1)
    {
      continue;
    }
    region.assign(count, -1);
    int numberOfRegions = 0;
    const auto pointId = static_cast<std::int64_t>(p);
    // Seeds in the order of the point's cell list (ascending ids), or reversed.
    for (std::size_t s = 0; s < count; ++s)
    {
      const std::size_t seed = order == RegionOrder::LowestCellFirst ? s : count - 1 - s;
      if (region[seed] >= 0 || degenerate(around[seed]))
      {
        continue;
      }
      region[seed] = numberOfRegions;
      stack.assign(1, seed);
      while (!stack.empty())
      {
        const std::size_t at = stack.back();
        stack.pop_back();
        const std::int64_t cell = around[at];
        const Span<const std::int64_t> pts = topology.CellPoints(static_cast<std::size_t>(cell));
        const std::size_t n = pts.size();
        const glm::dvec3 normal(faceNormals[static_cast<std::size_t>(cell)]);
        // The edges through p: (previous, p) and (p, next) at each use of p.
        for (std::size_t i = 0; i < n; ++i)
        {
          if (pts[i] != pointId)
          {
            continue;
          }
          const std::int64_t ends[2] = { pts[i + 1 < n ? i + 1 : 0], pts[i > 0 ? i - 1 : n - 1] };
          for (const std::int64_t q : ends)
          {
            topology.EdgeNeighbors(cell, pointId, q, neighbors);
            if (neighbors.size() != 1)
            {
              continue; // boundary or non-manifold: always a separation
            }
            const std::int64_t other = neighbors.front();
            const std::size_t otherAt = static_cast<std::size_t>(
              std::lower_bound(around.begin(), around.end(), other) - around.begin());
            if (otherAt >= count || around[otherAt] != other || region[otherAt] >= 0 ||
              degenerate(other))
            {
              continue;
            }
            const glm::dvec3 otherNormal(faceNormals[static_cast<std::size_t>(other)]);
            if (glm::dot(normal, otherNormal) > cosAngle)
            {
              region[otherAt] = numberOfRegions;
              stack.push_back(otherAt);
            }
          }
        }
      }
      ++numberOfRegions;
    }
    if (numberOfRegions <= 1)
    {
      continue;
    }
    // Degenerate cells (no normal) keep the point (region -1 counts as 0).
    for (std::size_t at = 0; at < count; ++at)
    {
      if (region[at] > 0)
      {
        entries.push_back({ pointId, around[at], region[at], numberOfRegions });
      }
    }
  }
}
} // namespace

template<typename N>
SharpEdgeSplit SplitSharpEdges(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads,
  RegionOrder order)
{
  constexpr double degreesToRadians = 3.14159265358979323846 / 180.0;
  const double cosAngle = std::cos(featureAngle * degreesToRadians);
  const std::size_t numberOfPoints = topology.NumberOfPoints();
  const PolygonCells& cells = topology.Cells();

  // Regions, in parallel over contiguous point ranges; each range's entries
  // are in ascending point order, so their concatenation is the serial order.
  if (threads == 0)
  {
    threads = std::max(1u, std::thread::hardware_concurrency());
  }
  constexpr std::size_t minimumPointsPerThread = 4096;
  const std::size_t ranges = std::max<std::size_t>(
    1, std::min<std::size_t>(threads, numberOfPoints / minimumPointsPerThread));
  std::vector<std::vector<SplitEntry>> entries(ranges);
  const auto rangeBegin = [&](std::size_t r) { return numberOfPoints * r / ranges; };
  if (ranges == 1)
  {
    LabelRegions(topology, faceNormals, cosAngle, order, 0, numberOfPoints, entries[0]);
  }
  else
  {
    std::vector<std::thread> workers;
    for (std::size_t r = 0; r < ranges; ++r)
    {
      workers.emplace_back(
        [&, r]
        {
          LabelRegions(
            topology, faceNormals, cosAngle, order, rangeBegin(r), rangeBegin(r + 1), entries[r]);
        });
    }
    for (auto& worker : workers)
    {
      worker.join();
    }
  }

  // New ids, serially: the duplicates of point p follow those of p - 1, one
  // per region beyond the first, as vtkPolyDataNormals numbers them.
  SharpEdgeSplit split;
  split.connectivity.assign(connectivity.begin(), connectivity.end());
  split.originalPoint.resize(numberOfPoints);
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    split.originalPoint[p] = static_cast<std::int64_t>(p);
  }
  std::int64_t current = -1;
  std::int64_t base = 0;
  for (const auto& range : entries)
  {
    for (const SplitEntry& e : range)
    {
      if (e.point != current)
      {
        current = e.point;
        base = static_cast<std::int64_t>(split.originalPoint.size());
        split.originalPoint.resize(split.originalPoint.size() + e.regions - 1, e.point);
      }
      const std::int64_t replacement = base + e.region - 1;
      for (std::int64_t k = cells.offsets[e.cell]; k < cells.offsets[e.cell + 1]; ++k)
      {
        if (split.connectivity[k] == e.point)
        {
          split.connectivity[k] = replacement;
        }
      }
    }
  }
  return split;
}

template OrientationStatistics AutoOrient<float>(Span<const Vec3<float>>,
  const PolygonTopology&,
  bool,
  Span<std::uint8_t>);
template OrientationStatistics AutoOrient<double>(Span<const Vec3<double>>,
  const PolygonTopology&,
  bool,
  Span<std::uint8_t>);
template SharpEdgeSplit SplitSharpEdges<float>(const PolygonTopology&,
  Span<const std::int64_t>,
  Span<const Vec3<float>>,
  double,
  unsigned,
  RegionOrder);
template SharpEdgeSplit SplitSharpEdges<double>(const PolygonTopology&,
  Span<const std::int64_t>,
  Span<const Vec3<double>>,
  double,
  unsigned,
  RegionOrder);

} // namespace reference
} // namespace li
