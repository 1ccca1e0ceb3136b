// SPDX-License-Identifier: BSD-3-Clause
#include "li/MeshTopology.h"

#include "li/Parallel.h"

#include <algorithm>
#include <utility>

namespace li
{

namespace
{
/// A half-edge seen from the smaller point of its edge: the larger point and
/// the half-edge. Sorting by (other, halfEdge) groups a point's edges.
struct Spoke
{
  std::int64_t other;
  std::int64_t halfEdge;
  bool operator<(const Spoke& s) const noexcept
  {
    return this->other < s.other || (this->other == s.other && this->halfEdge < s.halfEdge);
  }
};

void SortSpokes(std::vector<Spoke>& spokes)
{
  // A point has a handful of spokes: insertion sort, unless it is a hub.
  const std::size_t n = spokes.size();
  if (n > 32)
  {
    std::sort(spokes.begin(), spokes.end());
    return;
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    const Spoke s = spokes[i];
    std::size_t j = i;
    for (; j > 0 && s < spokes[j - 1]; --j)
    {
      spokes[j] = spokes[j - 1];
    }
    spokes[j] = s;
  }
}
} // namespace

PolygonTopology::PolygonTopology(std::size_t numberOfPoints,
  const PolygonCells& cells,
  unsigned threads)
{
  this->Build(numberOfPoints, cells, threads);
}

void PolygonTopology::Build(std::size_t numberOfPoints, const PolygonCells& cells, unsigned threads)
{
  this->CellArray = cells;
  this->NumPoints = numberOfPoints;
  const std::size_t numberOfCells = cells.Size();
  const std::size_t numberOfCorners =
    numberOfCells == 0 ? 0 : static_cast<std::size_t>(cells.offsets[numberOfCells]);
  const unsigned nThreads = ResolveThreads(threads, numberOfCorners);
  this->NumThreads = nThreads;
  const std::int64_t* off = cells.offsets.data();
  const std::int64_t* conn = cells.connectivity.data();
  const auto inRange = [numberOfPoints](std::int64_t id)
  { return static_cast<std::uint64_t>(id) < numberOfPoints; };

  // Corner -> cell; every half-edge starts without an edge.
  this->CornerCells.resize(numberOfCorners);
  this->CornerEdges.resize(numberOfCorners);
  ParallelRanges(numberOfCells,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        std::fill(this->CornerCells.begin() + off[c],
          this->CornerCells.begin() + off[c + 1],
          static_cast<std::int64_t>(c));
        std::fill(this->CornerEdges.begin() + off[c],
          this->CornerEdges.begin() + off[c + 1],
          std::int64_t(-1));
      }
    });

  // Corners by point: a counting sort, so each point's corners ascend.
  std::vector<std::int64_t>& start = this->PointCornerOffsets;
  start.assign(numberOfPoints + 1, 0);
  for (std::size_t k = 0; k < numberOfCorners; ++k)
  {
    if (inRange(conn[k]))
    {
      ++start[static_cast<std::size_t>(conn[k]) + 1];
    }
  }
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    start[p + 1] += start[p];
  }
  this->Corners.resize(static_cast<std::size_t>(start[numberOfPoints]));
  {
    // Fill positions: start[p] is advanced as corners arrive, then restored.
    for (std::size_t k = 0; k < numberOfCorners; ++k)
    {
      if (inRange(conn[k]))
      {
        this->Corners[static_cast<std::size_t>(start[static_cast<std::size_t>(conn[k])]++)] =
          static_cast<std::int64_t>(k);
      }
    }
    for (std::size_t p = numberOfPoints; p > 0; --p)
    {
      start[p] = start[p - 1];
    }
    start[0] = 0;
  }

  // Edges: each point p groups its spokes to larger points q, over point
  // ranges; range r's edges are numbered after those of ranges < r.
  const unsigned nRanges = numberOfPoints == 0 ? 1 : nThreads;
  this->Ranges.resize(std::max<std::size_t>(this->Ranges.size(), nRanges));
  ParallelRanges(numberOfPoints,
    nRanges,
    [&](unsigned r, std::size_t begin, std::size_t end)
    {
      RangeEdges& out = this->Ranges[r];
      out.offsets.clear();
      out.halfEdges.clear();
      out.flags.clear();
      std::vector<Spoke> spokes;
      for (std::size_t p = begin; p < end; ++p)
      {
        const auto point = static_cast<std::int64_t>(p);
        spokes.clear();
        for (std::int64_t i = start[p]; i < start[p + 1]; ++i)
        {
          const std::int64_t k = this->Corners[static_cast<std::size_t>(i)];
          const std::int64_t next = conn[this->NextCorner(k)];
          if (next > point && inRange(next))
          {
            spokes.push_back({ next, k }); // k runs p -> next
          }
          const std::int64_t previousCorner = this->PreviousCorner(k);
          const std::int64_t previous = conn[previousCorner];
          if (previous > point && inRange(previous))
          {
            spokes.push_back({ previous, previousCorner }); // runs previous -> p
          }
        }
        SortSpokes(spokes);
        for (std::size_t i = 0; i < spokes.size();)
        {
          std::size_t j = i;
          std::uint8_t cellCount = 0;
          std::int64_t lastCell = -1;
          const auto edge = static_cast<std::int64_t>(out.flags.size());
          out.offsets.push_back(static_cast<std::int64_t>(out.halfEdges.size()));
          for (; j < spokes.size() && spokes[j].other == spokes[i].other; ++j)
          {
            const std::int64_t h = spokes[j].halfEdge;
            out.halfEdges.push_back(h);
            this->CornerEdges[static_cast<std::size_t>(h)] = edge;
            const std::int64_t cell = this->CornerCells[static_cast<std::size_t>(h)];
            if (cell != lastCell)
            {
              lastCell = cell;
              cellCount = static_cast<std::uint8_t>(std::min(cellCount + 1, 3));
            }
          }
          const bool irregular = static_cast<std::size_t>(j - i) != cellCount;
          out.flags.push_back(static_cast<std::uint8_t>(cellCount | (irregular ? 4 : 0)));
          i = j;
        }
      }
    });

  // Number the ranges' edges globally.
  std::vector<std::int64_t> edgeBase(nRanges + 1, 0);
  std::vector<std::int64_t> halfEdgeBase(nRanges + 1, 0);
  for (unsigned r = 0; r < nRanges; ++r)
  {
    edgeBase[r + 1] = edgeBase[r] + static_cast<std::int64_t>(this->Ranges[r].flags.size());
    halfEdgeBase[r + 1] =
      halfEdgeBase[r] + static_cast<std::int64_t>(this->Ranges[r].halfEdges.size());
  }
  const auto numberOfEdges = static_cast<std::size_t>(edgeBase[nRanges]);
  if (nRanges == 1)
  {
    std::swap(this->EdgeOffsets, this->Ranges[0].offsets);
    std::swap(this->EdgeHalfEdges, this->Ranges[0].halfEdges);
    std::swap(this->EdgeFlags, this->Ranges[0].flags);
    this->EdgeOffsets.push_back(static_cast<std::int64_t>(this->EdgeHalfEdges.size()));
    return;
  }
  this->EdgeOffsets.resize(numberOfEdges + 1);
  this->EdgeHalfEdges.resize(static_cast<std::size_t>(halfEdgeBase[nRanges]));
  this->EdgeFlags.resize(numberOfEdges);
  this->EdgeOffsets[numberOfEdges] = halfEdgeBase[nRanges];
  RunThreads(nRanges,
    [&](unsigned r)
    {
      const RangeEdges& in = this->Ranges[r];
      const std::int64_t eBase = edgeBase[r];
      const std::int64_t hBase = halfEdgeBase[r];
      for (std::size_t e = 0; e < in.flags.size(); ++e)
      {
        this->EdgeOffsets[static_cast<std::size_t>(eBase) + e] = hBase + in.offsets[e];
      }
      std::copy(in.flags.begin(), in.flags.end(), this->EdgeFlags.begin() + eBase);
      std::copy(in.halfEdges.begin(), in.halfEdges.end(), this->EdgeHalfEdges.begin() + hBase);
      if (eBase != 0)
      {
        for (const std::int64_t h : in.halfEdges)
        {
          this->CornerEdges[static_cast<std::size_t>(h)] += eBase;
        }
      }
    });
}

std::int64_t PolygonTopology::OtherCell(std::size_t edge, std::int64_t cell) const noexcept
{
  for (const std::int64_t h : this->EdgeCorners(edge))
  {
    const std::int64_t c = this->CornerCell(h);
    if (c != cell)
    {
      return c;
    }
  }
  return -1;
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
  // The edge: a half-edge a -> b or b -> a at one of a's corners.
  const std::int64_t* conn = this->CellArray.connectivity.data();
  std::int64_t edge = -1;
  for (const std::int64_t k : this->PointCorners(static_cast<std::size_t>(a)))
  {
    if (conn[this->NextCorner(k)] == b)
    {
      edge = this->CornerEdge(k);
      break;
    }
    const std::int64_t previous = this->PreviousCorner(k);
    if (conn[previous] == b)
    {
      edge = this->CornerEdge(previous);
      break;
    }
  }
  if (edge < 0)
  {
    return;
  }
  for (const std::int64_t h : this->EdgeCorners(static_cast<std::size_t>(edge)))
  {
    const std::int64_t c = this->CornerCell(h);
    if (c != cell && (neighbors.empty() || neighbors.back() != c))
    {
      neighbors.push_back(c);
    }
  }
}

EdgeStatistics PolygonTopology::CountEdges() const
{
  EdgeStatistics statistics;
  for (std::size_t e = 0; e < this->NumberOfEdges(); ++e)
  {
    const int cells = this->EdgeCellCount(e);
    (cells == 1      ? statistics.boundary
        : cells == 2 ? statistics.manifold
                     : statistics.nonManifold)++;
  }
  return statistics;
}

} // namespace li
