// SPDX-License-Identifier: BSD-3-Clause
#include "li/MeshTopology.h"

#include "li/Parallel.h"

#include <algorithm>
#include <limits>

namespace li
{

namespace
{
constexpr std::uint64_t kLow32 = 0xffffffffull;

/// Sorts a bucket of spokes (a handful, unless the point is a hub).
void SortBucket(std::uint64_t* begin, std::uint64_t* end)
{
  if (end - begin < 2)
  {
    return; // also an empty bucket of an empty mesh (null pointers)
  }
  if (end - begin > 32)
  {
    std::sort(begin, end);
    return;
  }
  for (std::uint64_t* i = begin + 1; i < end; ++i)
  {
    const std::uint64_t v = *i;
    std::uint64_t* j = i;
    for (; j > begin && v < *(j - 1); --j)
    {
      *j = *(j - 1);
    }
    *j = v;
  }
}

/**
 * A counting sort of items into buckets, in parallel and in item order
 * within each bucket: thread t counts its item range into its own row of
 * `counts` (threads x buckets), the rows are turned into write positions
 * (bucket-major, then thread), and each thread scatters its range again.
 * bucketOf(item, emit) calls emit(bucket, value) for each value the item
 * puts into a bucket. Returns the bucket offsets (buckets + 1 entries).
 */
template<typename Value, typename ForEach>
void BucketSort(std::size_t items,
  std::size_t buckets,
  unsigned threads,
  const ForEach& forEach,
  Buffer<TopologyIndex>& counts,
  Buffer<TopologyIndex>& offsets,
  Buffer<Value>& values)
{
  counts.assign(static_cast<std::size_t>(threads) * buckets, 0);
  ParallelRanges(items,
    threads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      TopologyIndex* row = counts.data() + static_cast<std::size_t>(t) * buckets;
      forEach(begin, end, [row](std::size_t bucket, Value) { ++row[bucket]; });
    });
  offsets.resize(buckets + 1);
  TopologyIndex running = 0;
  for (std::size_t b = 0; b < buckets; ++b)
  {
    offsets[b] = running;
    for (unsigned t = 0; t < threads; ++t)
    {
      TopologyIndex& c = counts[static_cast<std::size_t>(t) * buckets + b];
      const TopologyIndex n = c;
      c = running;
      running += n;
    }
  }
  offsets[buckets] = running;
  values.resize(static_cast<std::size_t>(running));
  ParallelRanges(items,
    threads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      TopologyIndex* position = counts.data() + static_cast<std::size_t>(t) * buckets;
      Value* out = values.data();
      forEach(
        begin, end, [position, out](std::size_t bucket, Value v) { out[position[bucket]++] = v; });
    });
}
} // namespace

PolygonTopology::PolygonTopology(std::size_t numberOfPoints,
  const PolygonCells& cells,
  unsigned threads)
{
  this->Build(numberOfPoints, cells, threads);
}

bool PolygonTopology::Fits(std::size_t numberOfPoints, const PolygonCells& cells) noexcept
{
  constexpr auto limit = static_cast<std::size_t>(std::numeric_limits<TopologyIndex>::max() / 2);
  return numberOfPoints < limit && cells.connectivity.size() < limit && cells.Size() < limit;
}

bool PolygonTopology::Build(std::size_t numberOfPoints, const PolygonCells& cells, unsigned threads)
{
  if (!Fits(numberOfPoints, cells))
  {
    this->Build(0, PolygonCells{}, 1);
    return false;
  }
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

  // Triangles only? Then a corner's cell and neighbours are arithmetic.
  {
    std::vector<std::uint8_t> triangles(nThreads, 1);
    ParallelRanges(numberOfCells,
      nThreads,
      [&](unsigned t, std::size_t begin, std::size_t end)
      {
        for (std::size_t c = begin; c < end && triangles[t]; ++c)
        {
          triangles[t] = off[c + 1] == 3 * static_cast<std::int64_t>(c + 1);
        }
      });
    this->Triangles =
      std::all_of(triangles.begin(), triangles.end(), [](std::uint8_t t) { return t != 0; });
  }
  // Corner -> cell (polygons); every half-edge starts without an edge or twin.
  this->CornerCells.resize(this->Triangles ? 0 : numberOfCorners);
  this->CornerEdges.resize(numberOfCorners);
  this->Twins.resize(numberOfCorners);
  ParallelRanges(numberOfCells,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      if (begin == end)
      {
        return;
      }
      if (!this->Triangles)
      {
        for (std::size_t c = begin; c < end; ++c)
        {
          std::fill(this->CornerCells.begin() + off[c],
            this->CornerCells.begin() + off[c + 1],
            static_cast<TopologyIndex>(c));
        }
      }
      std::fill(this->CornerEdges.begin() + off[begin],
        this->CornerEdges.begin() + off[end],
        TopologyIndex(-1));
      std::fill(
        this->Twins.begin() + off[begin], this->Twins.begin() + off[end], TopologyIndex(-1));
    });

  // Corners by point, in cell order: each point's corners ascend.
  BucketSort<TopologyIndex>(
    numberOfCells,
    numberOfPoints,
    nThreads,
    [&](std::size_t begin, std::size_t end, const auto& emit)
    {
      if (begin >= end)
      {
        return;
      }
      for (std::int64_t k = off[begin]; k < off[end]; ++k)
      {
        if (inRange(conn[k]))
        {
          emit(static_cast<std::size_t>(conn[k]), static_cast<TopologyIndex>(k));
        }
      }
    },
    this->Counts,
    this->PointCornerOffsets,
    this->Corners);

  // Half-edges by their smaller point, in cell order, as spokes
  // (larger point, half-edge, starts at the larger point).
  Buffer<TopologyIndex>& spokeOffsets = this->SpokeOffsets;
  BucketSort<std::uint64_t>(
    numberOfCells,
    numberOfPoints,
    nThreads,
    [&](std::size_t begin, std::size_t end, const auto& emit)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        const std::int64_t first = off[c];
        const std::int64_t last = off[c + 1] - 1;
        for (std::int64_t k = first; k <= last; ++k)
        {
          const std::int64_t a = conn[k];
          const std::int64_t b = conn[k < last ? k + 1 : first];
          if (a == b || !inRange(a) || !inRange(b))
          {
            continue;
          }
          const bool fromLarger = a > b;
          const auto larger = static_cast<std::uint64_t>(fromLarger ? a : b);
          emit(static_cast<std::size_t>(fromLarger ? b : a),
            (larger << 32) | (static_cast<std::uint64_t>(k) << 1) | (fromLarger ? 1u : 0u));
        }
      }
    },
    this->Counts,
    spokeOffsets,
    this->Spokes);

  // Edges: each bucket sorted by larger point and grouped; edges are numbered
  // in bucket order, so a first pass counts each range's edges.
  const std::size_t numberOfSpokes = this->Spokes.size();
  this->EdgeHalfEdges.resize(numberOfSpokes);
  std::vector<std::size_t> rangeEdges(nThreads + 1, 0);
  std::vector<std::size_t> rangeNonManifold(nThreads, 0);
  std::vector<std::size_t> rangeIrregular(nThreads, 0);
  ParallelRanges(numberOfPoints,
    nThreads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      std::size_t edges = 0;
      for (std::size_t p = begin; p < end; ++p)
      {
        std::uint64_t* first = this->Spokes.data() + spokeOffsets[p];
        std::uint64_t* last = this->Spokes.data() + spokeOffsets[p + 1];
        SortBucket(first, last);
        for (std::uint64_t* s = first; s < last; ++s)
        {
          edges += s == first || (*s >> 32) != (*(s - 1) >> 32);
        }
      }
      rangeEdges[t + 1] = edges;
    });
  for (unsigned t = 0; t < nThreads; ++t)
  {
    rangeEdges[t + 1] += rangeEdges[t];
  }
  const std::size_t numberOfEdges = rangeEdges[nThreads];
  this->EdgeOffsets.resize(numberOfEdges + 1);
  this->EdgeFlags.resize(numberOfEdges);
  this->EdgeOffsets[numberOfEdges] = static_cast<TopologyIndex>(numberOfSpokes);
  ParallelRanges(numberOfPoints,
    nThreads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      auto edge = static_cast<TopologyIndex>(rangeEdges[t]);
      for (std::size_t p = begin; p < end; ++p)
      {
        const auto bucketEnd = static_cast<std::size_t>(spokeOffsets[p + 1]);
        for (auto i = static_cast<std::size_t>(spokeOffsets[p]); i < bucketEnd;)
        {
          const std::uint64_t larger = this->Spokes[i] >> 32;
          std::size_t j = i;
          int cellCount = 0;
          std::int64_t lastCell = -1;
          for (; j < bucketEnd && (this->Spokes[j] >> 32) == larger; ++j)
          {
            const auto h = static_cast<TopologyIndex>((this->Spokes[j] & kLow32) >> 1);
            this->EdgeHalfEdges[j] = h;
            this->CornerEdges[static_cast<std::size_t>(h)] = edge;
            const std::int64_t cell = this->CornerCell(h);
            if (cell != lastCell)
            {
              lastCell = cell;
              cellCount = std::min(cellCount + 1, 3);
            }
          }
          const bool irregular = j - i != static_cast<std::size_t>(cellCount);
          this->EdgeOffsets[static_cast<std::size_t>(edge)] = static_cast<TopologyIndex>(i);
          this->EdgeFlags[static_cast<std::size_t>(edge)] =
            static_cast<std::uint8_t>(cellCount | (irregular ? 4 : 0));
          rangeNonManifold[t] += cellCount == 3;
          rangeIrregular[t] += irregular;
          if (cellCount == 2 && !irregular)
          {
            // Twins; -2 - t marks a twin that runs the same way.
            const TopologyIndex h0 = this->EdgeHalfEdges[i];
            const TopologyIndex h1 = this->EdgeHalfEdges[i + 1];
            const bool agree = (this->Spokes[i] & 1) != (this->Spokes[i + 1] & 1);
            this->Twins[static_cast<std::size_t>(h0)] = agree ? h1 : -2 - h1;
            this->Twins[static_cast<std::size_t>(h1)] = agree ? h0 : -2 - h0;
          }
          ++edge;
          i = j;
        }
      }
    });
  this->NonManifoldEdges = 0;
  this->IrregularEdges = 0;
  for (unsigned t = 0; t < nThreads; ++t)
  {
    this->NonManifoldEdges += rangeNonManifold[t];
    this->IrregularEdges += rangeIrregular[t];
  }
  return true;
}

std::int64_t PolygonTopology::OtherCell(std::size_t edge, std::int64_t cell) const noexcept
{
  for (const TopologyIndex h : this->EdgeCorners(edge))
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
  for (const TopologyIndex k : this->PointCorners(static_cast<std::size_t>(a)))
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
  for (const TopologyIndex h : this->EdgeCorners(static_cast<std::size_t>(edge)))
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
