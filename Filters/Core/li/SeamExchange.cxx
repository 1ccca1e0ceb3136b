// SPDX-License-Identifier: BSD-3-Clause
#include "li/SeamExchange.h"

#include "li/Orientation.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace li
{
namespace
{
using Words = std::vector<std::uint64_t>;
using glm::dvec3;

/// A message of plain values, packed into bytes and sent as 64-bit words
/// (the first word holds the byte count).
class Packer
{
public:
  template<typename T>
  void Put(T value)
  {
    const std::size_t at = this->Bytes.size();
    this->Bytes.resize(at + sizeof(T));
    std::memcpy(this->Bytes.data() + at, &value, sizeof(T));
  }
  /// A point's coordinates: as float when the piece's points are float
  /// (exact), else as double.
  void PutPoint(const dvec3& x, bool single)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (single)
      {
        this->Put(static_cast<float>(x[i]));
      }
      else
      {
        this->Put(x[i]);
      }
    }
  }
  Words Finish() const
  {
    Words words(1 + (this->Bytes.size() + 7) / 8, 0);
    words[0] = static_cast<std::uint64_t>(this->Bytes.size());
    if (!this->Bytes.empty())
    {
      std::memcpy(words.data() + 1, this->Bytes.data(), this->Bytes.size());
    }
    return words;
  }

private:
  std::vector<unsigned char> Bytes;
};

/// Reads a Packer's message; reading past its end gives zeros.
class Reader
{
public:
  explicit Reader(const Words& words)
    : Data(reinterpret_cast<const unsigned char*>(words.data() + (words.empty() ? 0 : 1)))
    , Size(words.empty() ? 0 : static_cast<std::size_t>(words[0]))
  {
    this->Size = std::min(this->Size, words.empty() ? 0 : 8 * (words.size() - 1));
  }
  template<typename T>
  T Get()
  {
    T value{};
    if (this->At + sizeof(T) <= this->Size)
    {
      std::memcpy(&value, this->Data + this->At, sizeof(T));
    }
    this->At += sizeof(T);
    return value;
  }
  dvec3 GetPoint(bool single)
  {
    dvec3 x(0.0);
    for (int i = 0; i < 3; ++i)
    {
      x[i] = single ? static_cast<double>(this->Get<float>()) : this->Get<double>();
    }
    return x;
  }
  bool More() const { return this->At < this->Size; }

private:
  const unsigned char* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// The communicator with the bytes counted into the layer.
class Channel
{
public:
  Channel(Communicator& communicator, SeamLayer& layer)
    : C(communicator)
    , L(layer)
  {
  }

  /// Sends `send` to partner and receives its message; the lower rank sends first.
  void Exchange(int partner, const Words& send, Words& received)
  {
    if (this->C.Rank() < partner)
    {
      this->Send(partner, send);
      this->Receive(partner, received);
    }
    else
    {
      this->Receive(partner, received);
      this->Send(partner, send);
    }
  }

  template<typename T>
  void AllReduce(std::vector<T>& values, Communicator::Operation operation)
  {
    this->C.AllReduce(Span<T>(values.data(), values.size()), operation);
    this->L.bytesSent += static_cast<std::int64_t>(sizeof(T) * values.size());
    this->L.bytesReceived += static_cast<std::int64_t>(sizeof(T) * values.size());
  }

  /// Every process's `mine`, concatenated in rank order (an all-reduced sum
  /// of slots); offsets[r] is where process r's words begin.
  void AllGather(const std::vector<std::int64_t>& mine,
    std::vector<std::int64_t>& all,
    std::vector<std::size_t>& offsets)
  {
    const auto n = static_cast<std::size_t>(this->C.Size());
    const auto me = static_cast<std::size_t>(this->C.Rank());
    std::vector<std::int64_t> lengths(n, 0);
    lengths[me] = static_cast<std::int64_t>(mine.size());
    this->AllReduce(lengths, Communicator::Operation::Sum);
    offsets.assign(n + 1, 0);
    for (std::size_t r = 0; r < n; ++r)
    {
      offsets[r + 1] = offsets[r] + static_cast<std::size_t>(lengths[r]);
    }
    all.assign(offsets.back(), 0);
    std::copy(mine.begin(), mine.end(), all.begin() + static_cast<std::ptrdiff_t>(offsets[me]));
    this->AllReduce(all, Communicator::Operation::Sum);
  }

private:
  void Send(int to, const Words& words)
  {
    this->C.Send(words, to);
    this->L.bytesSent += static_cast<std::int64_t>(8 * (1 + words.size()));
  }
  void Receive(int from, Words& words)
  {
    this->C.Receive(words, from);
    this->L.bytesReceived += static_cast<std::int64_t>(8 * (1 + words.size()));
  }

  Communicator& C;
  SeamLayer& L;
};

/// The points of a list hashed by grid cell (of twice the radius, so that
/// the points within the radius of a point lie in at most 2 x 2 x 2 cells),
/// for the nearest point within that radius. Radius 0: exact coordinates
/// (-0 equals +0), one cell per distinct point.
class PointGrid
{
public:
  PointGrid(double radius, const std::vector<dvec3>& points)
    : Radius(radius > 0.0 ? radius : 0.0)
    , Cell(2.0 * this->Radius)
    , Points(points)
  {
    this->Cells.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      this->Insert(i);
    }
  }
  /// Adds point i of the vector (which may have grown since).
  void Insert(std::size_t i)
  {
    const dvec3& x = this->Points[i];
    this->Cells[this->Key(x, this->CellOf(x[0]), this->CellOf(x[1]), this->CellOf(x[2]))].push_back(
      i);
  }
  /// The nearest point within the radius (ties: the lowest index), or -1.
  std::int64_t Nearest(const dvec3& x) const
  {
    std::int64_t best = -1;
    double bestDistance = this->Radius * this->Radius;
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = this->CellOf(x[a] - this->Radius);
      hi[a] = this->CellOf(x[a] + this->Radius);
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
    {
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      {
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
        {
          const auto found = this->Cells.find(this->Key(x, i, j, k));
          if (found == this->Cells.end())
          {
            continue;
          }
          for (const std::size_t p : found->second)
          {
            const dvec3 d = this->Points[p] - x;
            const double d2 = glm::dot(d, d);
            const auto index = static_cast<std::int64_t>(p);
            if (d2 < bestDistance || (d2 == bestDistance && (best < 0 || index < best)))
            {
              best = index;
              bestDistance = d2;
            }
          }
        }
      }
    }
    return best;
  }

private:
  using Index = std::array<std::int64_t, 3>;
  struct KeyHash
  {
    std::size_t operator()(const Index& k) const noexcept
    {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (const std::int64_t v : k)
      {
        h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xBF58476D1CE4E5B9ull;
      }
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  /// The cell of a coordinate (0 without cells: exact keys).
  std::int64_t CellOf(double v) const
  {
    return this->Cell > 0.0
      ? static_cast<std::int64_t>(std::max(-4e18, std::min(4e18, std::floor(v / this->Cell))))
      : 0;
  }
  /// The key of cell (i, j, k), or of x's bits for exact matching.
  Index Key(const dvec3& x, std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    if (this->Cell > 0.0)
    {
      return { i, j, k };
    }
    Index key{};
    for (int a = 0; a < 3; ++a)
    {
      const double v = x[a] + 0.0; // -0 becomes +0
      std::memcpy(&key[static_cast<std::size_t>(a)], &v, sizeof v);
    }
    return key;
  }

  double Radius;
  double Cell;
  const std::vector<dvec3>& Points;
  std::unordered_map<Index, std::vector<std::size_t>, KeyHash> Cells;
};

/// Distance from x to the segment [a, b].
double SegmentDistance(const dvec3& x, const dvec3& a, const dvec3& b)
{
  const dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t =
    length2 > 0.0 ? std::max(0.0, std::min(1.0, glm::dot(x - a, ab) / length2)) : 0.0;
  return glm::length(x - (a + t * ab));
}

/// Union-find over (process, piece) nodes with the parity of their flips.
class ParityUnion
{
public:
  explicit ParityUnion(std::size_t n)
    : Parent(n)
    , Parity(n, 0)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Parent[i] = i;
    }
  }
  /// The root of x and the parity of x's flip relative to the root's.
  std::pair<std::size_t, int> Find(std::size_t x)
  {
    int parity = 0;
    std::size_t root = x;
    while (this->Parent[root] != root)
    {
      parity ^= this->Parity[root];
      root = this->Parent[root];
    }
    // Path compression, keeping each node's parity to the root.
    int toRoot = parity;
    while (this->Parent[x] != root && x != root)
    {
      const std::size_t next = this->Parent[x];
      const int own = this->Parity[x];
      this->Parent[x] = root;
      this->Parity[x] = toRoot;
      toRoot ^= own;
      x = next;
    }
    return { root, parity };
  }
  /// flip(a) ^ flip(b) == parity; a contradiction (a non-orientable loop
  /// across processes) is ignored, as the serial traversal's tree ignores it.
  void Unite(std::size_t a, std::size_t b, int parity)
  {
    const auto ra = this->Find(a);
    const auto rb = this->Find(b);
    if (ra.first == rb.first)
    {
      return;
    }
    this->Parent[rb.first] = ra.first;
    this->Parity[rb.first] = ra.second ^ rb.second ^ parity;
  }

private:
  std::vector<std::size_t> Parent;
  std::vector<int> Parity;
};

template<typename P>
dvec3 PointOf(const SeamInput<P>& in, std::int64_t p)
{
  return dvec3(in.points[static_cast<std::size_t>(p)]);
}

bool Inside(const dvec3& x, const double* box, double margin)
{
  return x.x >= box[0] - margin && x.x <= box[1] + margin && x.y >= box[2] - margin &&
    x.y <= box[3] + margin && x.z >= box[4] - margin && x.z <= box[5] + margin;
}

/// The shortest edge of positive length at point p of the piece.
template<typename P>
double ShortestEdge(const SeamInput<P>& in, std::int64_t p)
{
  const PolygonTopology& topology = *in.topology;
  const PolygonCells& cells = topology.Cells();
  const std::size_t numPoints = topology.NumberOfPoints();
  double shortest = std::numeric_limits<double>::infinity();
  const dvec3 x = PointOf(in, p);
  for (const TopologyIndex k : topology.PointCorners(static_cast<std::size_t>(p)))
  {
    for (const std::int64_t q :
      { cells.connectivity[static_cast<std::size_t>(topology.NextCorner(k))],
        cells.connectivity[static_cast<std::size_t>(topology.PreviousCorner(k))] })
    {
      if (q >= 0 && static_cast<std::size_t>(q) < numPoints)
      {
        const double d = glm::length(PointOf(in, q) - x);
        if (d > 0.0 && d < shortest)
        {
          shortest = d;
        }
      }
    }
  }
  return std::isfinite(shortest) ? shortest : 0.0;
}
} // namespace

SeamPlan PlanSeams(Communicator& communicator,
  bool noGhostCells,
  bool fits,
  bool hasPointIds,
  bool hasCellIds)
{
  std::int64_t flags[4] = {
    noGhostCells ? 1 : 0, fits ? 1 : 0, hasPointIds ? 1 : 0, hasCellIds ? 1 : 0
  };
  communicator.AllReduce(Span<std::int64_t>(flags, 4), Communicator::Operation::Min);
  SeamPlan plan;
  plan.exchange = flags[0] != 0 && flags[1] != 0;
  plan.byPointIds = flags[2] != 0;
  plan.withCellIds = flags[3] != 0;
  return plan;
}

template<typename P>
SeamBoundary FindSeamBoundary(const SeamInput<P>& in)
{
  SeamBoundary b;
  const PolygonTopology& topology = *in.topology;
  const PolygonCells& cells = topology.Cells();
  b.single = std::is_same<P, float>::value;
  b.hasCells = cells.Size() > 0;
  // The boundary edges and their points (sorted, only those with finite
  // coordinates): memory of the boundary's size, not the piece's.
  for (std::size_t e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeCellCount(e) != 1)
    {
      continue;
    }
    const std::int64_t k = topology.EdgeCorners(e)[0];
    const std::int64_t a = cells.connectivity[static_cast<std::size_t>(k)];
    const std::int64_t c = cells.connectivity[static_cast<std::size_t>(topology.NextCorner(k))];
    b.points.push_back(a);
    b.points.push_back(c);
    b.edges.emplace_back(a, c);
    const double length = glm::length(PointOf(in, a) - PointOf(in, c));
    b.longestEdge = std::isfinite(length) ? std::max(b.longestEdge, length) : b.longestEdge;
  }
  std::sort(b.points.begin(), b.points.end());
  b.points.erase(std::unique(b.points.begin(), b.points.end()), b.points.end());
  const auto infinite = [&](std::int64_t p)
  {
    const dvec3 x = PointOf(in, p);
    return !std::isfinite(x.x + x.y + x.z);
  };
  b.points.erase(std::remove_if(b.points.begin(), b.points.end(), infinite), b.points.end());
  const auto grow = [](double* box, const dvec3& x)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (box[2 * i] > box[2 * i + 1])
      {
        box[2 * i] = x[i];
        box[2 * i + 1] = x[i];
      }
      box[2 * i] = std::min(box[2 * i], x[i]);
      box[2 * i + 1] = std::max(box[2 * i + 1], x[i]);
    }
  };
  for (const std::int64_t p : b.points)
  {
    grow(b.box, PointOf(in, p));
  }
  for (std::size_t p = 0; p < in.points.size(); ++p)
  {
    const dvec3 x = PointOf(in, static_cast<std::int64_t>(p));
    if (std::isfinite(x.x + x.y + x.z))
    {
      grow(b.bounds, x);
    }
  }
  return b;
}

SeamPartners FindSeamPartners(Communicator& communicator,
  const SeamBoundary& boundary,
  double relativeTolerance,
  SeamLayer& layer)
{
  Channel channel(communicator, layer);
  const int processes = communicator.Size();
  const int me = communicator.Rank();
  // Per process, in one reduction (each process fills its own slot, the
  // others' are 0, so the sum is every slot exactly): [boundary points, box
  // (6), has cells, longest boundary edge, bounds of all its points (6),
  // float points].
  constexpr std::size_t kValues = SeamPartners::kBoxValues;
  std::vector<double> all(kValues * static_cast<std::size_t>(processes), 0.0);
  double* mine = all.data() + kValues * static_cast<std::size_t>(me);
  mine[0] = static_cast<double>(boundary.points.size());
  std::copy(boundary.box, boundary.box + 6, mine + 1);
  mine[7] = boundary.hasCells ? 1.0 : 0.0;
  mine[8] = boundary.longestEdge;
  std::copy(boundary.bounds, boundary.bounds + 6, mine + 9);
  mine[15] = boundary.single ? 1.0 : 0.0;
  channel.AllReduce(all, Communicator::Operation::Sum);

  SeamPartners partners;
  dvec3 lo(std::numeric_limits<double>::infinity());
  dvec3 hi(-std::numeric_limits<double>::infinity());
  bool single = false;
  for (int r = 0; r < processes; ++r)
  {
    const double* slot = all.data() + kValues * static_cast<std::size_t>(r);
    single = single || slot[15] != 0.0;
    if (slot[9] <= slot[10]) // not empty
    {
      lo = glm::min(lo, dvec3(slot[9], slot[11], slot[13]));
      hi = glm::max(hi, dvec3(slot[10], slot[12], slot[14]));
    }
  }
  if (lo.x <= hi.x)
  {
    const double largest = std::max({ std::abs(lo.x),
      std::abs(lo.y),
      std::abs(lo.z),
      std::abs(hi.x),
      std::abs(hi.y),
      std::abs(hi.z) });
    const double ulp = single ? std::ldexp(1.0, -23) : std::ldexp(1.0, -52);
    partners.tolerance = relativeTolerance > 0.0
      ? std::max(relativeTolerance * glm::length(hi - lo), 8.0 * ulp * largest)
      : 0.0;
  }
  layer.tolerance = partners.tolerance;
  partners.boxes.swap(all);
  const auto boxOf = [&](int r)
  { return partners.boxes.data() + kValues * static_cast<std::size_t>(r); };
  for (int r = 0; r < processes; ++r)
  {
    partners.processesWithCells += boxOf(r)[7] != 0.0 ? 1 : 0;
  }
  const double* a = boxOf(me);
  for (int r = 0; r < processes; ++r)
  {
    const double* b = boxOf(r);
    if (r == me || a[0] == 0.0 || b[0] == 0.0)
    {
      continue;
    }
    const double t = partners.Margin(me, r);
    if (a[1] <= b[2] + t && b[1] <= a[2] + t && a[3] <= b[4] + t && b[3] <= a[4] + t &&
      a[5] <= b[6] + t && b[5] <= a[6] + t)
    {
      partners.ranks.push_back(r);
    }
  }
  return partners;
}

double SeamPartners::Margin(int a, int b) const
{
  const double longest = std::max(this->boxes[kBoxValues * static_cast<std::size_t>(a) + 8],
    this->boxes[kBoxValues * static_cast<std::size_t>(b) + 8]);
  return std::max(this->tolerance, 0.25 * longest);
}

namespace
{
/// Boundary edges near points, for the unmatched-interface test: a grid of
/// cell size `cell` (at least the longest segment, so a segment covers at
/// most two cells per axis).
class SegmentGrid
{
public:
  SegmentGrid(const std::vector<dvec3>& points,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& segments)
    : Points(points)
    , Segments(segments)
  {
    for (const auto& s : segments)
    {
      this->Cell = std::max(this->Cell,
        glm::length(
          points[static_cast<std::size_t>(s.second)] - points[static_cast<std::size_t>(s.first)]));
    }
    if (!(this->Cell > 0.0) || !std::isfinite(this->Cell))
    {
      this->Cell = 0.0;
      return;
    }
    for (std::size_t i = 0; i < segments.size(); ++i)
    {
      const dvec3& a = points[static_cast<std::size_t>(segments[i].first)];
      const dvec3& b = points[static_cast<std::size_t>(segments[i].second)];
      this->ForCells(
        glm::min(a, b), glm::max(a, b), [&](const Key& k) { this->Cells[k].push_back(i); });
    }
  }
  /// Whether a segment passes closer than `radius` to x.
  bool Near(const dvec3& x, double radius) const
  {
    if (this->Cell == 0.0 || !(radius > 0.0))
    {
      return false;
    }
    const double r = std::min(radius, this->Cell);
    bool near = false;
    this->ForCells(x - dvec3(r),
      x + dvec3(r),
      [&](const Key& k)
      {
        const auto found = this->Cells.find(k);
        if (found == this->Cells.end())
        {
          return;
        }
        for (const std::size_t i : found->second)
        {
          const auto& s = this->Segments[i];
          near = near ||
            SegmentDistance(x,
              this->Points[static_cast<std::size_t>(s.first)],
              this->Points[static_cast<std::size_t>(s.second)]) < r;
        }
      });
    return near;
  }

private:
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const noexcept
    {
      return static_cast<std::size_t>((static_cast<std::uint64_t>(k[0]) * 73856093ull) ^
        (static_cast<std::uint64_t>(k[1]) * 19349663ull) ^
        (static_cast<std::uint64_t>(k[2]) * 83492791ull));
    }
  };
  template<typename Visit>
  void ForCells(const dvec3& lo, const dvec3& hi, const Visit& visit) const
  {
    Key a{};
    Key b{};
    for (int i = 0; i < 3; ++i)
    {
      a[static_cast<std::size_t>(i)] =
        static_cast<std::int64_t>(std::max(-4e18, std::min(4e18, std::floor(lo[i] / this->Cell))));
      b[static_cast<std::size_t>(i)] =
        static_cast<std::int64_t>(std::max(-4e18, std::min(4e18, std::floor(hi[i] / this->Cell))));
    }
    for (std::int64_t x = a[0]; x <= b[0]; ++x)
    {
      for (std::int64_t y = a[1]; y <= b[1]; ++y)
      {
        for (std::int64_t z = a[2]; z <= b[2]; ++z)
        {
          visit(Key{ x, y, z });
        }
      }
    }
  }

  const std::vector<dvec3>& Points;
  const std::vector<std::pair<std::int32_t, std::int32_t>>& Segments;
  double Cell = 0.0;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> Cells;
};

/// A piece's side of the keys exchange with one partner.
struct KeyList
{
  std::vector<std::int64_t> points;                         ///< local points, ascending
  std::vector<dvec3> coordinates;                           ///< theirs
  std::vector<std::int64_t> ids;                            ///< global ids (by ids)
  std::vector<std::pair<std::int32_t, std::int32_t>> edges; ///< indices into points
};

/// The pairs of two key lists: for each of `a`, the index in `b` it pairs
/// with, or -1. Mutual nearest within the tolerance (ties: the lowest
/// index), or equal ids (the lowest index of each id on each side); the same
/// pairs from either side.
std::vector<std::int64_t> PairKeys(const KeyList& a, const KeyList& b, bool byIds, double tolerance)
{
  std::vector<std::int64_t> pairOf(a.coordinates.size(), -1);
  if (byIds)
  {
    std::unordered_map<std::int64_t, std::int64_t> first;
    for (std::size_t j = b.ids.size(); j-- > 0;)
    {
      first[b.ids[j]] = static_cast<std::int64_t>(j);
    }
    std::unordered_map<std::int64_t, std::int64_t> seen;
    for (std::size_t i = 0; i < a.ids.size(); ++i)
    {
      const auto found = first.find(a.ids[i]);
      if (found != first.end() && seen.emplace(a.ids[i], static_cast<std::int64_t>(i)).second)
      {
        pairOf[i] = found->second;
      }
    }
    return pairOf;
  }
  // Points at distance 0 first (pieces cut from one mesh share their seam
  // points exactly): their nearest is the lowest index with the same
  // coordinates, one hash lookup each; only the others search the tolerance.
  const auto mutual = [&](const PointGrid& gridA, const PointGrid& gridB, std::size_t i)
  {
    const std::int64_t j = gridB.Nearest(a.coordinates[i]);
    return j >= 0 &&
        gridA.Nearest(b.coordinates[static_cast<std::size_t>(j)]) == static_cast<std::int64_t>(i)
      ? j
      : std::int64_t(-1);
  };
  const PointGrid exactA(0.0, a.coordinates);
  const PointGrid exactB(0.0, b.coordinates);
  std::vector<std::size_t> inexact;
  for (std::size_t i = 0; i < a.coordinates.size(); ++i)
  {
    if (exactB.Nearest(a.coordinates[i]) < 0)
    {
      inexact.push_back(i);
    }
    else
    {
      pairOf[i] = mutual(exactA, exactB, i);
    }
  }
  if (!inexact.empty() && tolerance > 0.0)
  {
    const PointGrid gridA(tolerance, a.coordinates);
    const PointGrid gridB(tolerance, b.coordinates);
    for (const std::size_t i : inexact)
    {
      pairOf[i] = mutual(gridA, gridB, i);
    }
  }
  return pairOf;
}

Words PackKeys(const KeyList& list, bool single, bool byIds)
{
  // [float flag; points (int32); per point: (global id), coordinates; edges
  //  (int32); per edge: two indices (int32)]
  Packer send;
  send.Put(static_cast<std::uint8_t>(single ? 1 : 0));
  send.Put(static_cast<std::int32_t>(list.coordinates.size()));
  for (std::size_t i = 0; i < list.coordinates.size(); ++i)
  {
    if (byIds)
    {
      send.Put(list.ids[i]);
    }
    send.PutPoint(list.coordinates[i], single);
  }
  send.Put(static_cast<std::int32_t>(list.edges.size()));
  for (const auto& e : list.edges)
  {
    send.Put(e.first);
    send.Put(e.second);
  }
  return send.Finish();
}

KeyList UnpackKeys(const Words& words, bool byIds)
{
  KeyList list;
  Reader in(words);
  const bool single = in.Get<std::uint8_t>() != 0;
  const auto n = static_cast<std::size_t>(std::max(0, in.Get<std::int32_t>()));
  for (std::size_t i = 0; i < n && in.More(); ++i)
  {
    if (byIds)
    {
      list.ids.push_back(in.Get<std::int64_t>());
    }
    list.coordinates.push_back(in.GetPoint(single));
  }
  const auto m = static_cast<std::size_t>(std::max(0, in.Get<std::int32_t>()));
  const auto valid = [&](std::int32_t v)
  { return v >= 0 && static_cast<std::size_t>(v) < list.coordinates.size(); };
  for (std::size_t i = 0; i < m && in.More(); ++i)
  {
    const auto a = in.Get<std::int32_t>();
    const auto b = in.Get<std::int32_t>();
    if (valid(a) && valid(b))
    {
      list.edges.emplace_back(a, b);
    }
  }
  return list;
}
} // namespace

template<typename P>
SeamMatches MatchSeamPoints(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamBoundary& boundary,
  const SeamPartners& partners,
  SeamLayer& layer)
{
  Channel channel(communicator, layer);
  const int me = communicator.Rank();
  const bool byIds = !in.pointIds.empty();
  const double t = partners.tolerance;
  // The boundary edges' two positions in the (ascending) boundary list (-1:
  // a point left out, its coordinates not finite).
  std::vector<std::int64_t> edgeAt;
  for (const auto& e : boundary.edges)
  {
    for (const std::int64_t p : { e.first, e.second })
    {
      const auto found = std::lower_bound(boundary.points.begin(), boundary.points.end(), p);
      edgeAt.push_back(
        found != boundary.points.end() && *found == p ? found - boundary.points.begin() : -1);
    }
  }
  // Per boundary position: paired with a partner; on a partner's boundary, unpaired with it.
  std::vector<std::uint8_t> paired(boundary.points.size(), 0);
  std::vector<std::uint8_t> onForeignBoundary(boundary.points.size(), 0);
  std::vector<double> shortest(boundary.points.size(), -1.0);
  SeamMatches matches;
  matches.shared.resize(partners.ranks.size());
  for (std::size_t r = 0; r < partners.ranks.size(); ++r)
  {
    const int partner = partners.ranks[r];
    const double* box =
      partners.boxes.data() + SeamPartners::kBoxValues * static_cast<std::size_t>(partner) + 1;
    const double margin = partners.Margin(me, partner);
    // The boundary points in the partner's box, and the other ends of
    // their boundary edges.
    std::vector<std::uint8_t> selected(boundary.points.size(), 0);
    for (std::size_t i = 0; i < boundary.points.size(); ++i)
    {
      selected[i] = Inside(PointOf(in, boundary.points[i]), box, margin) ? 1 : 0;
    }
    const std::vector<std::uint8_t> inBox = selected;
    for (std::size_t e = 0; e < boundary.edges.size(); ++e)
    {
      const std::int64_t a = edgeAt[2 * e];
      const std::int64_t b = edgeAt[2 * e + 1];
      if (a >= 0 && b >= 0 &&
        (inBox[static_cast<std::size_t>(a)] || inBox[static_cast<std::size_t>(b)]))
      {
        selected[static_cast<std::size_t>(a)] = 1;
        selected[static_cast<std::size_t>(b)] = 1;
      }
    }
    KeyList mine;
    std::vector<std::size_t> at; // boundary position of each of mine
    std::vector<std::int32_t> indexOf(boundary.points.size(), -1);
    for (std::size_t i = 0; i < boundary.points.size(); ++i)
    {
      if (selected[i])
      {
        indexOf[i] = static_cast<std::int32_t>(mine.points.size());
        at.push_back(i);
        mine.points.push_back(boundary.points[i]);
        mine.coordinates.push_back(PointOf(in, boundary.points[i]));
        if (byIds)
        {
          mine.ids.push_back(in.pointIds[static_cast<std::size_t>(boundary.points[i])]);
        }
      }
    }
    for (std::size_t e = 0; e < boundary.edges.size(); ++e)
    {
      const std::int64_t a = edgeAt[2 * e];
      const std::int64_t b = edgeAt[2 * e + 1];
      if (a >= 0 && b >= 0 && selected[static_cast<std::size_t>(a)] &&
        selected[static_cast<std::size_t>(b)])
      {
        mine.edges.emplace_back(
          indexOf[static_cast<std::size_t>(a)], indexOf[static_cast<std::size_t>(b)]);
      }
    }
    Words received;
    channel.Exchange(partner, PackKeys(mine, boundary.single, byIds), received);
    const KeyList theirs = UnpackKeys(received, byIds);
    const std::vector<std::int64_t> pairOf = PairKeys(mine, theirs, byIds, t);
    // The shared points in the canonical order: by the lower rank's index.
    std::vector<std::pair<std::int64_t, std::int64_t>> pairs; // (canonical key, my point)
    for (std::size_t i = 0; i < pairOf.size(); ++i)
    {
      if (pairOf[i] >= 0)
      {
        pairs.emplace_back(me < partner ? static_cast<std::int64_t>(i) : pairOf[i], mine.points[i]);
        paired[at[i]] = 1;
      }
    }
    std::sort(pairs.begin(), pairs.end());
    for (const auto& pair : pairs)
    {
      matches.shared[r].push_back(pair.second);
    }
    // Unmatched interface points: in the partner's box, on its boundary, not paired with it.
    const SegmentGrid segments(theirs.coordinates, theirs.edges);
    for (std::size_t i = 0; i < pairOf.size(); ++i)
    {
      const std::size_t j = at[i];
      if (pairOf[i] >= 0 || !inBox[j])
      {
        continue;
      }
      if (shortest[j] < 0.0)
      {
        shortest[j] = ShortestEdge(in, mine.points[i]);
      }
      if (segments.Near(mine.coordinates[i], 0.25 * shortest[j]))
      {
        onForeignBoundary[j] = 1;
      }
    }
  }
  for (std::size_t j = 0; j < boundary.points.size(); ++j)
  {
    matches.seamPoints += paired[j];
    matches.unmatchedPoints += onForeignBoundary[j];
  }
  layer.seamPoints = matches.seamPoints;
  layer.unmatchedPoints = matches.unmatchedPoints;
  return matches;
}

template<typename P>
void ExchangeSeamRings(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamPartners& partners,
  const SeamMatches& matches,
  SeamLayer& layer)
{
  Channel channel(communicator, layer);
  const PolygonTopology& topology = *in.topology;
  const std::size_t numPoints = topology.NumberOfPoints();
  const bool orient = !in.reversed.empty();
  const bool byIds = !in.pointIds.empty();
  const bool single = std::is_same<P, float>::value;
  layer.sentCells.clear();
  std::unordered_map<std::int64_t, std::size_t> ghostOfId;
  PointGrid ghostGrid(partners.tolerance, layer.ghostPoints);
  for (std::size_t r = 0; r < partners.ranks.size(); ++r)
  {
    const std::vector<std::int64_t>& shared = matches.shared[r];
    if (shared.empty())
    {
      continue; // the partner found no pair either
    }
    std::unordered_map<std::int64_t, std::int32_t> pairNumber;
    std::vector<std::int64_t> ring;
    for (std::size_t j = 0; j < shared.size(); ++j)
    {
      pairNumber.emplace(shared[j], static_cast<std::int32_t>(j));
      for (const TopologyIndex k : topology.PointCorners(static_cast<std::size_t>(shared[j])))
      {
        ring.push_back(topology.CornerCell(k));
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    std::vector<std::int64_t> ringPoints;
    for (const std::int64_t c : ring)
    {
      layer.sentCells.push_back(c);
      for (const std::int64_t p : topology.CellPoints(static_cast<std::size_t>(c)))
      {
        ringPoints.push_back(p);
      }
    }
    std::sort(ringPoints.begin(), ringPoints.end());
    ringPoints.erase(std::unique(ringPoints.begin(), ringPoints.end()), ringPoints.end());
    // [float flag, points, cells (int32); per point: its pair's number, or -1
    //  and (global id) and coordinates; per cell (int32): piece, size,
    //  indices into the points]
    Packer send;
    send.Put(static_cast<std::uint8_t>(single ? 1 : 0));
    send.Put(static_cast<std::int32_t>(ringPoints.size()));
    send.Put(static_cast<std::int32_t>(ring.size()));
    for (const std::int64_t p : ringPoints)
    {
      const auto number = pairNumber.find(p);
      send.Put(number != pairNumber.end() ? number->second : std::int32_t(-1));
      if (number == pairNumber.end())
      {
        if (byIds)
        {
          send.Put(in.pointIds[static_cast<std::size_t>(p)]);
        }
        send.PutPoint(PointOf(in, p), single);
      }
    }
    for (const std::int64_t c : ring)
    {
      const Span<const std::int64_t> pts = topology.CellPoints(static_cast<std::size_t>(c));
      send.Put(static_cast<std::int32_t>(orient ? in.component[static_cast<std::size_t>(c)] : -1));
      send.Put(static_cast<std::int32_t>(pts.size()));
      const bool flip = orient && in.reversed[static_cast<std::size_t>(c)];
      for (std::size_t j = 0; j < pts.size(); ++j)
      {
        const std::int64_t p = pts[flip ? pts.size() - 1 - j : j];
        send.Put(static_cast<std::int32_t>(
          std::lower_bound(ringPoints.begin(), ringPoints.end(), p) - ringPoints.begin()));
      }
    }
    Words received;
    channel.Exchange(partners.ranks[r], send.Finish(), received);
    Reader ringIn(received);
    const bool theirsSingle = ringIn.Get<std::uint8_t>() != 0;
    const auto nPoints = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
    const auto nCells = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
    std::vector<std::int64_t> local(nPoints, 0);
    for (std::size_t j = 0; j < nPoints && ringIn.More(); ++j)
    {
      const std::int32_t number = ringIn.Get<std::int32_t>();
      if (number >= 0)
      {
        local[j] = static_cast<std::size_t>(number) < shared.size()
          ? shared[static_cast<std::size_t>(number)]
          : 0;
        continue;
      }
      const std::int64_t id = byIds ? ringIn.Get<std::int64_t>() : 0;
      const dvec3 x = ringIn.GetPoint(theirsSingle);
      std::int64_t ghost = -1;
      if (byIds)
      {
        const auto found = ghostOfId.emplace(id, layer.ghostPoints.size());
        ghost = found.second ? -1 : static_cast<std::int64_t>(found.first->second);
      }
      else
      {
        ghost = ghostGrid.Nearest(x);
      }
      if (ghost < 0)
      {
        ghost = static_cast<std::int64_t>(layer.ghostPoints.size());
        layer.ghostPoints.push_back(x);
        if (!byIds)
        {
          ghostGrid.Insert(static_cast<std::size_t>(ghost));
        }
      }
      local[j] = static_cast<std::int64_t>(numPoints) + ghost;
    }
    for (std::size_t c = 0; c < nCells && ringIn.More(); ++c)
    {
      layer.ghostPiece.push_back(ringIn.Get<std::int32_t>());
      layer.ghostOwner.push_back(partners.ranks[r]);
      const auto size = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
      for (std::size_t j = 0; j < size; ++j)
      {
        const auto index = static_cast<std::size_t>(ringIn.Get<std::int32_t>());
        layer.ghostConnectivity.push_back(index < nPoints ? local[index] : 0);
      }
      layer.ghostOffsets.push_back(static_cast<std::int64_t>(layer.ghostConnectivity.size()));
    }
  }
}

template<typename P>
void ResolveSeamOrientation(Communicator& communicator,
  const SeamInput<P>& in,
  const SeamPartners& partners,
  const SeamMatches& matches,
  SeamLayer& layer)
{
  (void)matches;
  Channel channel(communicator, layer);
  const int processes = communicator.Size();
  const int me = communicator.Rank();
  const PolygonTopology& topology = *in.topology;
  const std::size_t numPoints = topology.NumberOfPoints();
  const std::size_t numCells = topology.NumberOfCells();
  const bool orient = !in.reversed.empty();
  const std::size_t numGhostCells = layer.ghostOwner.size();
  layer.processesWithCells = partners.processesWithCells;

  // Seed of each local piece: its polygon of lowest key, and whether the
  // local orientation reversed it.
  std::vector<std::int64_t> seedKey;
  std::vector<std::uint8_t> seedReversed;
  // [nodes, relations, unmatched interface points; the nodes' and the
  // relations' records]
  std::vector<std::int64_t> mine{ 0, 0, static_cast<std::int64_t>(layer.unmatchedPoints) };
  if (orient)
  {
    seedKey.assign(in.components, std::numeric_limits<std::int64_t>::max());
    seedReversed.assign(in.components, 0);
    for (std::size_t c = 0; c < numCells; ++c)
    {
      const auto piece = static_cast<std::size_t>(in.component[c]);
      const std::int64_t key = in.cellIds.empty() ? static_cast<std::int64_t>(c) : in.cellIds[c];
      if (key < seedKey[piece])
      {
        seedKey[piece] = key;
        seedReversed[piece] = in.reversed[c];
      }
    }
    // Nodes: the pieces of the polygons sent as ghosts.
    std::vector<std::uint8_t> isNode(in.components, 0);
    for (const std::int64_t c : layer.sentCells)
    {
      isNode[static_cast<std::size_t>(in.component[static_cast<std::size_t>(c)])] = 1;
    }
    // Relations: edges between a polygon of this piece and a ghost polygon.
    std::map<std::pair<std::int64_t, std::int64_t>, int> ghostEdgeCells;
    const auto edgeKey = [](std::int64_t a, std::int64_t b)
    { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
    const auto forGhostEdges = [&](auto&& visit)
    {
      for (std::size_t g = 0; g < numGhostCells; ++g)
      {
        const std::int64_t begin = layer.ghostOffsets[g];
        const std::int64_t end = layer.ghostOffsets[g + 1];
        for (std::int64_t j = begin; j < end; ++j)
        {
          const std::int64_t a = layer.ghostConnectivity[static_cast<std::size_t>(j)];
          const std::int64_t b =
            layer.ghostConnectivity[static_cast<std::size_t>(j + 1 < end ? j + 1 : begin)];
          if (a != b && a < static_cast<std::int64_t>(numPoints) &&
            b < static_cast<std::int64_t>(numPoints))
          {
            visit(g, a, b);
          }
        }
      }
    };
    forGhostEdges(
      [&](std::size_t, std::int64_t a, std::int64_t b) { ++ghostEdgeCells[edgeKey(a, b)]; });
    std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t>> relations;
    std::vector<std::int64_t> owners;
    forGhostEdges(
      [&](std::size_t g, std::int64_t a, std::int64_t b)
      {
        owners.clear();
        for (const TopologyIndex k : topology.PointCorners(static_cast<std::size_t>(a)))
        {
          const std::int64_t c = topology.CornerCell(k);
          if (owners.empty() || owners.back() != c)
          {
            owners.push_back(c);
          }
        }
        std::vector<std::pair<std::int64_t, int>> withEdge;
        for (const std::int64_t c : owners)
        {
          const int direction =
            EdgeDirection(topology.CellPoints(static_cast<std::size_t>(c)), a, b);
          if (direction != 0)
          {
            withEdge.emplace_back(
              c, in.reversed[static_cast<std::size_t>(c)] ? -direction : direction);
          }
        }
        const std::size_t sharing =
          withEdge.size() + static_cast<std::size_t>(ghostEdgeCells[edgeKey(a, b)]);
        if (sharing > 2 && !in.nonManifoldTraversal)
        {
          return;
        }
        for (const auto& cell : withEdge)
        {
          // The ghost runs a -> b: they agree when the local polygon runs b -> a.
          relations.emplace(in.component[static_cast<std::size_t>(cell.first)],
            layer.ghostOwner[g],
            layer.ghostPiece[g],
            cell.second == 1 ? 1 : 0);
        }
      });
    for (std::size_t k = 0; k < in.components; ++k)
    {
      if (isNode[k])
      {
        mine.insert(mine.end(), { static_cast<std::int64_t>(k), seedKey[k], seedReversed[k] });
        ++mine[0];
      }
    }
    mine[1] = static_cast<std::int64_t>(relations.size());
    for (const auto& r : relations)
    {
      mine.insert(mine.end(), { std::get<0>(r), std::get<1>(r), std::get<2>(r), std::get<3>(r) });
    }
  }
  std::vector<std::int64_t> all;
  std::vector<std::size_t> offsets;
  channel.AllGather(mine, all, offsets);
  // The totals for the warning.
  layer.unmatchedTotal = 0;
  layer.unmatchedProcesses = 0;
  for (int r = 0; r < processes; ++r)
  {
    const std::size_t at = offsets[static_cast<std::size_t>(r)];
    const std::int64_t count = offsets[static_cast<std::size_t>(r) + 1] - at >= 3 ? all[at + 2] : 0;
    layer.unmatchedTotal += count;
    layer.unmatchedProcesses += count > 0 ? 1 : 0;
  }
  if (!orient)
  {
    return;
  }
  std::map<std::pair<int, std::int64_t>, std::size_t> nodeOf;
  std::vector<std::array<std::int64_t, 3>> nodeInfo; // rank, seed key, seed reversed
  for (int r = 0; r < processes; ++r)
  {
    const std::int64_t* w = all.data() + offsets[static_cast<std::size_t>(r)];
    if (offsets[static_cast<std::size_t>(r) + 1] - offsets[static_cast<std::size_t>(r)] < 3)
    {
      continue;
    }
    for (std::int64_t j = 0; j < w[0]; ++j)
    {
      nodeOf.emplace(std::make_pair(r, w[3 + 3 * j]), nodeInfo.size());
      nodeInfo.push_back({ r, w[4 + 3 * j], w[5 + 3 * j] });
    }
  }
  ParityUnion unions(nodeInfo.size());
  for (int r = 0; r < processes; ++r)
  {
    const std::int64_t* w = all.data() + offsets[static_cast<std::size_t>(r)];
    if (offsets[static_cast<std::size_t>(r) + 1] - offsets[static_cast<std::size_t>(r)] < 3)
    {
      continue;
    }
    const std::int64_t* rel = w + 3 + 3 * w[0];
    for (std::int64_t j = 0; j < w[1]; ++j, rel += 4)
    {
      const auto a = nodeOf.find({ r, rel[0] });
      const auto b = nodeOf.find({ static_cast<int>(rel[1]), rel[2] });
      if (a != nodeOf.end() && b != nodeOf.end())
      {
        unions.Unite(a->second, b->second, static_cast<int>(rel[3]));
      }
    }
  }
  // The seed of each global piece: the lowest global cell id, else the
  // lowest (rank, local polygon id).
  const bool globalIds = !in.cellIds.empty();
  const auto before = [&](std::size_t a, std::size_t b)
  {
    const auto& x = nodeInfo[a];
    const auto& y = nodeInfo[b];
    return globalIds ? std::make_pair(x[1], x[0]) < std::make_pair(y[1], y[0])
                     : std::make_pair(x[0], x[1]) < std::make_pair(y[0], y[1]);
  };
  std::vector<std::size_t> seedOf(nodeInfo.size(), std::numeric_limits<std::size_t>::max());
  for (std::size_t n = 0; n < nodeInfo.size(); ++n)
  {
    const std::size_t root = unions.Find(n).first;
    if (seedOf[root] == std::numeric_limits<std::size_t>::max() || before(n, seedOf[root]))
    {
      seedOf[root] = n;
    }
  }
  const auto flipOf = [&](std::size_t n)
  {
    const auto found = unions.Find(n);
    const std::size_t seed = seedOf[found.first];
    return static_cast<std::uint8_t>(
      found.second ^ unions.Find(seed).second ^ static_cast<int>(nodeInfo[seed][2]));
  };
  std::vector<std::uint8_t> pieceFlip(in.components, 0);
  for (std::size_t k = 0; k < in.components; ++k)
  {
    const auto node = nodeOf.find({ me, static_cast<std::int64_t>(k) });
    pieceFlip[k] = node != nodeOf.end() ? flipOf(node->second) : seedReversed[k];
  }
  layer.reversed.resize(numCells);
  for (std::size_t c = 0; c < numCells; ++c)
  {
    layer.reversed[c] = in.reversed[c] ^ pieceFlip[static_cast<std::size_t>(in.component[c])];
  }
  for (std::size_t g = 0; g < numGhostCells; ++g)
  {
    const auto node = nodeOf.find({ layer.ghostOwner[g], layer.ghostPiece[g] });
    if (node != nodeOf.end() && flipOf(node->second))
    {
      std::reverse(layer.ghostConnectivity.begin() + layer.ghostOffsets[g],
        layer.ghostConnectivity.begin() + layer.ghostOffsets[g + 1]);
    }
  }
}

template<typename P>
void ExchangeSeams(Communicator& communicator, const SeamInput<P>& in, SeamLayer& layer)
{
  const SeamBoundary boundary = FindSeamBoundary(in);
  const SeamPartners partners =
    FindSeamPartners(communicator, boundary, in.relativeTolerance, layer);
  const SeamMatches matches = MatchSeamPoints(communicator, in, boundary, partners, layer);
  ExchangeSeamRings(communicator, in, partners, matches, layer);
  ResolveSeamOrientation(communicator, in, partners, matches, layer);
}

#define LI_INSTANTIATE_SEAMS(P)                                                                    \
  template SeamBoundary FindSeamBoundary<P>(const SeamInput<P>&);                                  \
  template SeamMatches MatchSeamPoints<P>(                                                         \
    Communicator&, const SeamInput<P>&, const SeamBoundary&, const SeamPartners&, SeamLayer&);     \
  template void ExchangeSeamRings<P>(                                                              \
    Communicator&, const SeamInput<P>&, const SeamPartners&, const SeamMatches&, SeamLayer&);      \
  template void ResolveSeamOrientation<P>(                                                         \
    Communicator&, const SeamInput<P>&, const SeamPartners&, const SeamMatches&, SeamLayer&);      \
  template void ExchangeSeams<P>(Communicator&, const SeamInput<P>&, SeamLayer&);
LI_INSTANTIATE_SEAMS(float)
LI_INSTANTIATE_SEAMS(double)
#undef LI_INSTANTIATE_SEAMS

} // namespace li
