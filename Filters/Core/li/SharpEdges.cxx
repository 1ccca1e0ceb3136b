// SPDX-License-Identifier: BSD-3-Clause
#include "li/SharpEdges.h"

#include "li/Parallel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace li
{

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

/// The regions of the cells around one point, by union-find over positions
/// in the point's (ascending) cell list.
class PointRegions
{
public:
  /// Labels the cells around `point`; returns the number of regions.
  template<typename Joins>
  int Label(const PolygonTopology& topology,
    std::int64_t point,
    const std::uint8_t* degenerate,
    const Joins& joins,
    RegionOrder order)
  {
    const Span<const TopologyIndex> corners =
      topology.PointCorners(static_cast<std::size_t>(point));
    this->Cells.clear();
    for (const std::int64_t k : corners)
    {
      const std::int64_t cell = topology.CornerCell(k);
      if (this->Cells.empty() || this->Cells.back() != cell)
      {
        this->Cells.push_back(cell);
      }
    }
    const std::size_t count = this->Cells.size();
    if (count <= 1)
    {
      return 1;
    }
    this->Parent.resize(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      this->Parent[i] = static_cast<int>(i);
    }
    // The edges through the point at each corner: out (corner k) and in (the
    // previous corner); a smooth manifold edge joins its two cells.
    std::size_t at = 0;
    for (const std::int64_t k : corners)
    {
      const std::int64_t cell = topology.CornerCell(k);
      while (this->Cells[at] != cell)
      {
        ++at;
      }
      for (const std::int64_t h : { k, topology.PreviousCorner(k) })
      {
        // joins(h): the other cell when the edge of half-edge h joins, else -1.
        const std::int64_t other = joins(h, cell);
        if (other < 0)
        {
          continue;
        }
        const auto otherAt = static_cast<std::size_t>(
          std::lower_bound(this->Cells.begin(), this->Cells.end(), other) - this->Cells.begin());
        this->Union(static_cast<int>(at), static_cast<int>(otherAt));
      }
    }
    // Regions numbered in order of their lowest cell (or highest, descending);
    // degenerate cells -1.
    this->RootRegion.assign(count, -1);
    this->Region.resize(count);
    int regions = 0;
    const bool ascending = order == RegionOrder::LowestCellFirst;
    for (std::size_t j = 0; j < count; ++j)
    {
      const std::size_t i = ascending ? j : count - 1 - j;
      if (degenerate[this->Cells[i]])
      {
        this->Region[i] = -1;
        continue;
      }
      const int root = this->Find(static_cast<int>(i));
      if (this->RootRegion[static_cast<std::size_t>(root)] < 0)
      {
        this->RootRegion[static_cast<std::size_t>(root)] = regions++;
      }
      this->Region[i] = this->RootRegion[static_cast<std::size_t>(root)];
    }
    return regions;
  }

  std::vector<std::int64_t> Cells; ///< the point's cells, ascending
  std::vector<int> Region;         ///< region of each, -1 for degenerate cells

private:
  int Find(int i)
  {
    while (this->Parent[static_cast<std::size_t>(i)] != i)
    {
      int& parent = this->Parent[static_cast<std::size_t>(i)];
      parent = this->Parent[static_cast<std::size_t>(parent)]; // path halving
      i = parent;
    }
    return i;
  }
  void Union(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }

  std::vector<int> Parent;
  std::vector<int> RootRegion; ///< region of each root, -1 before it is numbered
};
} // namespace

template<typename N>
void ClassifyEdges(const PolygonTopology& topology,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads,
  EdgeClasses& classes,
  bool withSteps)
{
  constexpr double degreesToRadians = 3.14159265358979323846 / 180.0;
  const double cosAngle = std::cos(featureAngle * degreesToRadians);
  const std::size_t numberOfCells = topology.NumberOfCells();
  const PolygonCells& cells = topology.Cells();
  const unsigned nThreads = ResolveThreads(threads, cells.connectivity.size());

  // Degenerate cells, then the smooth half-edges (a twin, both cells with a
  // normal, dot > cos), in parallel.
  classes.degenerate.resize(numberOfCells);
  Buffer<std::uint8_t>& degenerate = classes.degenerate;
  ParallelRanges(numberOfCells,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        const Vec3<N>& n = faceNormals[c];
        degenerate[c] = n.x == N(0) && n.y == N(0) && n.z == N(0);
      }
    });
  const auto smoothPair = [&](std::int64_t a, std::int64_t b)
  {
    return !degenerate[static_cast<std::size_t>(a)] && !degenerate[static_cast<std::size_t>(b)] &&
      glm::dot(glm::dvec3(faceNormals[static_cast<std::size_t>(a)]),
        glm::dvec3(faceNormals[static_cast<std::size_t>(b)])) > cosAngle;
  };
  // Every half-edge tests its own edge, against its twin's cell: the test is
  // symmetric (the same products and sums either way), so both halves agree,
  // and the loop writes in order without a branch on which half comes first.
  // A manifold edge without twins (a cell has it twice) is tested against
  // the edge's other cell. With steps, also the step around a smooth fan
  // (see SplitByClasses), in the same pass.
  classes.joined.resize(cells.connectivity.size());
  if (withSteps)
  {
    classes.step.resize(cells.connectivity.size());
  }
  else
  {
    classes.step.clear();
  }
  EdgeClass* joined = classes.joined.data();
  TopologyIndex* step = withSteps ? classes.step.data() : nullptr;
  // A cell without a normal has (0, 0, 0): its dot product 0 is not above a
  // non-negative cosine, so only a feature angle above 90 degrees reads the
  // flags.
  const bool positiveCosine = cosAngle >= 0.0;
  const Vec3<N>* normals = faceNormals.data();
  const std::uint8_t* flags = degenerate.data();
  const bool triangles = topology.AllTriangles();
  ParallelRanges(numberOfCells,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      const double cosine = cosAngle;
      // Half-edge h of cell c, whose normal is n.
      const auto classify = [&](std::size_t c, const glm::dvec3& n, bool flat, std::int64_t h)
      {
        const std::int64_t twin = topology.Twin(h);
        bool smooth = false;
        if (twin >= 0)
        {
          const std::size_t other = triangles ? static_cast<std::size_t>(twin) / 3
                                              : static_cast<std::size_t>(topology.CornerCell(twin));
          smooth = (glm::dot(n, glm::dvec3(normals[other])) > cosine) &
            (positiveCosine || (!flat && !flags[other]));
        }
        else
        {
          const std::int64_t edge = topology.CornerEdge(h);
          smooth = edge >= 0 && topology.EdgeCellCount(static_cast<std::size_t>(edge)) == 2 &&
            smoothPair(static_cast<std::int64_t>(c),
              topology.OtherCell(static_cast<std::size_t>(edge), static_cast<std::int64_t>(c)));
        }
        joined[static_cast<std::size_t>(h)] = smooth ? EdgeClass::Joins : EdgeClass::Separates;
        if (step)
        {
          step[static_cast<std::size_t>(topology.NextCorner(h))] =
            smooth && twin >= 0 && topology.TwinAgrees(h) ? static_cast<TopologyIndex>(twin)
                                                          : TopologyIndex(-1);
        }
      };
      for (std::size_t c = begin; c < end; ++c)
      {
        const bool flat = flags[c] != 0;
        const glm::dvec3 n(normals[c]);
        if (triangles)
        {
          const auto h = static_cast<std::int64_t>(3 * c);
          classify(c, n, flat, h);
          classify(c, n, flat, h + 1);
          classify(c, n, flat, h + 2);
          continue;
        }
        for (std::int64_t h = cells.offsets[c]; h < cells.offsets[c + 1]; ++h)
        {
          classify(c, n, flat, h);
        }
      }
    });
}

void FanSteps(const PolygonTopology& topology,
  const EdgeClasses& classes,
  Buffer<TopologyIndex>& step,
  unsigned threads)
{
  const std::size_t corners = topology.Cells().connectivity.size();
  const EdgeClass* joined = classes.joined.data();
  step.resize(corners);
  ParallelRanges(corners,
    ResolveThreads(threads, corners),
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::int64_t h = topology.PreviousCorner(static_cast<std::int64_t>(k));
        const std::int64_t twin = topology.Twin(h);
        step[k] = twin >= 0 && joined[static_cast<std::size_t>(h)] == EdgeClass::Joins &&
            topology.TwinAgrees(h)
          ? static_cast<TopologyIndex>(twin)
          : TopologyIndex(-1);
      }
    });
}

bool SameClasses(const EdgeClasses& a, const EdgeClasses& b) noexcept
{
  return a.degenerate.size() == b.degenerate.size() && a.joined.size() == b.joined.size() &&
    std::memcmp(a.degenerate.data(), b.degenerate.data(), a.degenerate.size()) == 0 &&
    std::memcmp(a.joined.data(), b.joined.data(), a.joined.size() * sizeof(EdgeClass)) == 0;
}

SharpEdgeSplit SplitByClasses(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  const EdgeClasses& classes,
  unsigned threads,
  RegionOrder order)
{
  SharpEdgeSplit split;
  SplitByClasses(topology, connectivity, classes, threads, order, split);
  return split;
}

void SplitByClasses(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  const EdgeClasses& classes,
  unsigned threads,
  RegionOrder order,
  SharpEdgeSplit& split)
{
  const std::size_t numberOfPoints = topology.NumberOfPoints();
  const std::size_t numberOfCells = topology.NumberOfCells();
  const PolygonCells& cells = topology.Cells();
  const unsigned nThreads = ResolveThreads(threads, cells.connectivity.size());
  const std::uint8_t* degenerate = classes.degenerate.data();
  const EdgeClass* joined = classes.joined.data();
  // The fan steps (ClassifyEdges makes them when asked).
  Buffer<TopologyIndex> ownSteps;
  const TopologyIndex* step = classes.step.data();
  if (classes.step.size() != cells.connectivity.size())
  {
    FanSteps(topology, classes, ownSteps, nThreads);
    step = ownSteps.data();
  }
  // The cell that the edge of half-edge h joins to `cell` (a smooth manifold
  // edge), else -1.
  const auto joins = [&](std::int64_t h, std::int64_t cell) -> std::int64_t
  {
    if (joined[static_cast<std::size_t>(h)] != EdgeClass::Joins)
    {
      return -1;
    }
    const std::int64_t twin = topology.Twin(h);
    return twin >= 0 ? topology.CornerCell(twin)
                     : topology.OtherCell(static_cast<std::size_t>(topology.CornerEdge(h)), cell);
  };

  // Regions around each point, over point ranges; each range's entries are
  // in ascending point order, so their concatenation is the serial order.
  // Most points sit in one smooth fan: walking around it visits every corner
  // of the point only if the fan is whole and smooth; any other point takes
  // the union-find.
  std::vector<std::vector<SplitEntry>> entries(nThreads);
  std::vector<std::size_t> added(nThreads, 0);
  ParallelRanges(numberOfPoints,
    nThreads,
    [&](unsigned t, std::size_t begin, std::size_t end)
    {
      PointRegions regions;
      for (std::size_t p = begin; p < end; ++p)
      {
        const Span<const TopologyIndex> corners = topology.PointCorners(p);
        const std::size_t m = corners.size();
        if (m <= 1)
        {
          continue;
        }
        // Every corner must step on (independent loads), then the walk around
        // the fan (now from the cache) must visit all of them.
        bool smooth = true;
        for (const TopologyIndex k : corners)
        {
          smooth = smooth && step[static_cast<std::size_t>(k)] >= 0;
        }
        if (smooth)
        {
          const std::int64_t first = corners[0];
          std::int64_t k = first;
          std::size_t steps = 0;
          do
          {
            k = step[static_cast<std::size_t>(k)];
            ++steps;
          } while (k > first && steps < m);
          if (k == first && steps == m)
          {
            continue; // one smooth fan: one region
          }
        }
        const auto point = static_cast<std::int64_t>(p);
        const int count = regions.Label(topology, point, degenerate, joins, order);
        if (count <= 1)
        {
          continue;
        }
        added[t] += static_cast<std::size_t>(count - 1);
        for (std::size_t i = 0; i < regions.Cells.size(); ++i)
        {
          // Degenerate cells (region -1) keep the point, as region 0 does.
          if (regions.Region[i] > 0)
          {
            entries[t].push_back({ point, regions.Cells[i], regions.Region[i], count });
          }
        }
      }
    });

  split.addedPoints = 0;
  for (const std::size_t a : added)
  {
    split.addedPoints += a;
  }
  if (split.addedPoints == 0)
  {
    split.connectivity.clear();
    split.originalPoint.clear();
    return;
  }

  // New ids: the duplicates of point p follow those of p - 1, one per region
  // beyond the first, as vtkPolyDataNormals numbers them. Each range writes
  // its own points' duplicates and their corners (the input connectivity is
  // only read, so ranges never read what another writes).
  split.connectivity.resize(connectivity.size());
  split.originalPoint.resize(numberOfPoints + split.addedPoints);
  std::vector<std::size_t> base(nThreads + 1, numberOfPoints);
  for (unsigned t = 0; t < nThreads; ++t)
  {
    base[t + 1] = base[t] + added[t];
  }
  ParallelRanges(numberOfCells,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      if (begin < end)
      {
        std::copy(connectivity.begin() + cells.offsets[begin],
          connectivity.begin() + cells.offsets[end],
          split.connectivity.begin() + cells.offsets[begin]);
      }
    });
  ParallelRanges(numberOfPoints,
    nThreads,
    [&](unsigned, std::size_t begin, std::size_t end)
    {
      for (std::size_t p = begin; p < end; ++p)
      {
        split.originalPoint[p] = static_cast<std::int64_t>(p);
      }
    });
  RunThreads(nThreads,
    [&](unsigned t)
    {
      std::int64_t current = -1;
      auto next = static_cast<std::int64_t>(base[t]);
      std::int64_t first = 0; // id of the current point's region 1
      for (const SplitEntry& e : entries[t])
      {
        if (e.point != current)
        {
          current = e.point;
          first = next;
          std::fill(split.originalPoint.begin() + first,
            split.originalPoint.begin() + first + (e.regions - 1),
            e.point);
          next += e.regions - 1;
        }
        const std::int64_t replacement = first + e.region - 1;
        for (std::int64_t k = cells.offsets[static_cast<std::size_t>(e.cell)];
             k < cells.offsets[static_cast<std::size_t>(e.cell) + 1];
             ++k)
        {
          if (connectivity[static_cast<std::size_t>(k)] == e.point)
          {
            split.connectivity[static_cast<std::size_t>(k)] = replacement;
          }
        }
      }
    });
}

template<typename N>
SharpEdgeSplit SplitSharpEdges(const PolygonTopology& topology,
  Span<const std::int64_t> connectivity,
  Span<const Vec3<N>> faceNormals,
  double featureAngle,
  unsigned threads,
  RegionOrder order)
{
  EdgeClasses classes;
  ClassifyEdges<N>(topology, faceNormals, featureAngle, threads, classes, true);
  return SplitByClasses(topology, connectivity, classes, threads, order);
}

#define LI_INSTANTIATE_SPLIT(N)                                                                    \
  template void ClassifyEdges<N>(                                                                  \
    const PolygonTopology&, Span<const Vec3<N>>, double, unsigned, EdgeClasses&, bool);            \
  template SharpEdgeSplit SplitSharpEdges<N>(const PolygonTopology&,                               \
    Span<const std::int64_t>,                                                                      \
    Span<const Vec3<N>>,                                                                           \
    double,                                                                                        \
    unsigned,                                                                                      \
    RegionOrder);
LI_INSTANTIATE_SPLIT(float)
LI_INSTANTIATE_SPLIT(double)
#undef LI_INSTANTIATE_SPLIT

} // namespace li
