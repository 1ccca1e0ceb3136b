// SPDX-License-Identifier: BSD-3-Clause
#include "SeamExchange.h"

#include "vtkDataArray.h"
#include "vtkMultiProcessController.h"
#include "vtkPoints.h"

#include "li/Orientation.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace li
{
namespace vtk
{
namespace detail
{
namespace
{
/// Message tags of the exchange (a size, then the data).
constexpr int kSizeTag = 794150;
constexpr int kDataTag = 794151;

using Words = std::vector<long long>;

/// The key of a point: its global id, or the bits of its coordinates.
struct PointKey
{
  std::array<std::uint64_t, 3> w{};
  bool operator==(const PointKey& o) const noexcept { return this->w == o.w; }
};

struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const noexcept
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const std::uint64_t v : k.w)
    {
      h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ull;
    }
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

long long Bits(double v)
{
  v += 0.0; // -0 becomes +0
  long long u = 0;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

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
  void PutPoint(const std::array<double, 3>& x, bool single)
  {
    for (const double v : x)
    {
      if (single)
      {
        this->Put(static_cast<float>(v));
      }
      else
      {
        this->Put(v);
      }
    }
  }
  Words Finish() const
  {
    Words words(1 + (this->Bytes.size() + 7) / 8, 0);
    words[0] = static_cast<long long>(this->Bytes.size());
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
    , Size(words.empty() ? 0 : static_cast<std::size_t>(std::max(0LL, words[0])))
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
  std::array<double, 3> GetPoint(bool single)
  {
    std::array<double, 3> x{};
    for (double& v : x)
    {
      v = single ? static_cast<double>(this->Get<float>()) : this->Get<double>();
    }
    return x;
  }
  bool More() const { return this->At < this->Size; }

private:
  const unsigned char* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// Blocking exchanges with byte counts.
class Channel
{
public:
  Channel(vtkMultiProcessController* controller, SeamResult& result)
    : C(controller)
    , R(result)
    , Me(controller->GetLocalProcessId())
  {
  }

  /// Sends `send` to partner and receives its message into `received`; the
  /// lower rank sends first.
  void Exchange(int partner, const Words& send, Words& received)
  {
    if (this->Me < partner)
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

  /// Every process's `send`, concatenated in rank order; offsets[r] is where
  /// process r's words begin (offsets has processes + 1 entries).
  void AllGather(const Words& send, Words& all, std::vector<vtkIdType>& offsets)
  {
    const int n = this->C->GetNumberOfProcesses();
    const long long length = static_cast<long long>(send.size());
    std::vector<long long> lengths(static_cast<std::size_t>(n));
    this->C->AllGather(&length, lengths.data(), 1);
    std::vector<vtkIdType> counts(static_cast<std::size_t>(n));
    offsets.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int r = 0; r < n; ++r)
    {
      counts[static_cast<std::size_t>(r)] =
        static_cast<vtkIdType>(lengths[static_cast<std::size_t>(r)]);
      offsets[static_cast<std::size_t>(r) + 1] =
        offsets[static_cast<std::size_t>(r)] + counts[static_cast<std::size_t>(r)];
    }
    all.assign(static_cast<std::size_t>(offsets.back()), 0);
    Words sendCopy = send; // AllGatherV takes a non-const receive layout only
    this->C->AllGatherV(sendCopy.data(),
      all.data(),
      static_cast<vtkIdType>(sendCopy.size()),
      counts.data(),
      offsets.data());
    this->R.bytesSent += 8 * (1 + length);
    this->R.bytesReceived += 8 * (static_cast<long long>(n) - 1 + offsets.back() - length);
  }

  void AllGatherDoubles(const double* send, double* all, vtkIdType length)
  {
    this->C->AllGather(send, all, length);
    this->R.bytesSent += 8 * length;
    this->R.bytesReceived += 8 * length * (this->C->GetNumberOfProcesses() - 1);
  }

private:
  void Send(int to, const Words& words)
  {
    const long long n = static_cast<long long>(words.size());
    this->C->Send(&n, 1, to, kSizeTag);
    if (n > 0)
    {
      this->C->Send(words.data(), static_cast<vtkIdType>(n), to, kDataTag);
    }
    this->R.bytesSent += 8 * (1 + n);
  }
  void Receive(int from, Words& words)
  {
    long long n = 0;
    this->C->Receive(&n, 1, from, kSizeTag);
    words.assign(static_cast<std::size_t>(n), 0);
    if (n > 0)
    {
      this->C->Receive(words.data(), static_cast<vtkIdType>(n), from, kDataTag);
    }
    this->R.bytesReceived += 8 * (1 + n);
  }

  vtkMultiProcessController* C;
  SeamResult& R;
  int Me;
};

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
} // namespace

void ExchangeSeams(const SeamInput& in, SeamResult& out)
{
  vtkMultiProcessController* controller = in.controller;
  const int processes = controller->GetNumberOfProcesses();
  const int me = controller->GetLocalProcessId();
  const PolygonTopology& topology = *in.topology;
  const PolygonCells& cells = topology.Cells();
  const std::size_t numPoints = topology.NumberOfPoints();
  const std::size_t numCells = cells.Size();
  const bool orient = !in.reversed.empty();
  const bool byIds = in.pointIds != nullptr;
  Channel channel(controller, out);

  const auto coordinates = [&](std::size_t p)
  {
    std::array<double, 3> x{};
    in.points->GetPoint(static_cast<vtkIdType>(p), x.data());
    return x;
  };
  const auto idOf = [&](std::size_t p)
  { return static_cast<long long>(in.pointIds->GetComponent(static_cast<vtkIdType>(p), 0)); };
  const auto keyFrom = [&](long long id, const std::array<double, 3>& x)
  {
    PointKey key;
    if (byIds)
    {
      key.w[0] = static_cast<std::uint64_t>(id);
      return key;
    }
    for (std::size_t i = 0; i < 3; ++i)
    {
      key.w[i] = static_cast<std::uint64_t>(Bits(x[i]));
    }
    return key;
  };
  const auto keyOf = [&](std::size_t p) { return keyFrom(byIds ? idOf(p) : 0, coordinates(p)); };
  // Float points travel as floats (exact); a flag leads each message.
  const bool single = in.points && in.points->GetDataType() == VTK_FLOAT;

  // --- 1. Boundary points (of edges used by one polygon) and their box
  std::vector<std::uint8_t> boundary(numPoints, 0);
  for (std::size_t e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeCellCount(e) != 1)
    {
      continue;
    }
    const std::int64_t k = topology.EdgeCorners(e)[0];
    boundary[static_cast<std::size_t>(cells.connectivity[static_cast<std::size_t>(k)])] = 1;
    boundary[static_cast<std::size_t>(
      cells.connectivity[static_cast<std::size_t>(topology.NextCorner(k))])] = 1;
  }
  std::vector<std::size_t> candidates;
  std::unordered_map<PointKey, std::size_t, PointKeyHash> candidateOf;
  std::array<double, 8> box{ 0.0,
    std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(),
    numCells > 0 ? 1.0 : 0.0 };
  for (std::size_t p = 0; p < numPoints; ++p)
  {
    if (!boundary[p])
    {
      continue;
    }
    candidates.push_back(p);
    candidateOf.emplace(keyOf(p), p);
    const std::array<double, 3> x = coordinates(p);
    for (std::size_t i = 0; i < 3; ++i)
    {
      box[1 + 2 * i] = std::min(box[1 + 2 * i], x[i]);
      box[2 + 2 * i] = std::max(box[2 + 2 * i], x[i]);
    }
  }
  box[0] = static_cast<double>(candidates.size());
  std::vector<double> boxes(8 * static_cast<std::size_t>(processes));
  channel.AllGatherDoubles(box.data(), boxes.data(), 8);
  const auto boxOf = [&](int r) { return boxes.data() + 8 * static_cast<std::size_t>(r); };
  const auto inside = [&](const std::array<double, 3>& x, const double* b)
  {
    return x[0] >= b[1] && x[0] <= b[2] && x[1] >= b[3] && x[1] <= b[4] && x[2] >= b[5] &&
      x[2] <= b[6];
  };
  // Partners in the lexicographic order of the pairs: lower ranks, then higher.
  std::vector<int> partners;
  for (int r = 0; r < processes; ++r)
  {
    const double* a = boxOf(me);
    const double* b = boxOf(r);
    if (r == me || a[0] == 0.0 || b[0] == 0.0)
    {
      continue;
    }
    if (a[1] <= b[2] && b[1] <= a[2] && a[3] <= b[4] && b[3] <= a[4] && a[5] <= b[6] &&
      b[5] <= a[6])
    {
      partners.push_back(r);
    }
  }

  // --- 2. Keys of the boundary points in each partner's box; the shared ones
  std::vector<std::vector<std::size_t>> shared(partners.size());
  for (std::size_t i = 0; i < partners.size(); ++i)
  {
    // [float flag; per point: global id, or coordinates]
    Packer send;
    send.Put(static_cast<std::uint8_t>(single ? 1 : 0));
    const double* b = boxOf(partners[i]);
    for (const std::size_t p : candidates)
    {
      const std::array<double, 3> x = coordinates(p);
      if (inside(x, b))
      {
        if (byIds)
        {
          send.Put(idOf(p));
        }
        else
        {
          send.PutPoint(x, single);
        }
      }
    }
    Words received;
    channel.Exchange(partners[i], send.Finish(), received);
    Reader keys(received);
    const bool theirsSingle = keys.Get<std::uint8_t>() != 0;
    while (keys.More())
    {
      const long long id = byIds ? keys.Get<long long>() : 0;
      const PointKey key =
        keyFrom(id, byIds ? std::array<double, 3>{} : keys.GetPoint(theirsSingle));
      const auto found = candidateOf.find(key);
      if (found != candidateOf.end())
      {
        shared[i].push_back(found->second);
      }
    }
    std::sort(shared[i].begin(), shared[i].end());
    shared[i].erase(std::unique(shared[i].begin(), shared[i].end()), shared[i].end());
  }
  std::vector<std::uint8_t> isSeam(numPoints, 0);
  for (const auto& list : shared)
  {
    out.neighbors += list.empty() ? 0 : 1;
    for (const std::size_t p : list)
    {
      isSeam[p] = 1;
    }
  }
  out.seamPoints = static_cast<std::size_t>(std::count(isSeam.begin(), isSeam.end(), 1));

  // --- 3. The polygons around the shared points, both ways
  const auto cellPoints = [&](std::size_t c) { return topology.CellPoints(c); };
  std::vector<std::uint8_t> sentAsGhost(numCells, 0);
  std::unordered_map<PointKey, std::size_t, PointKeyHash> ghostOf;
  std::vector<int> ghostOwner;
  std::vector<std::int64_t> ghostPiece;
  for (std::size_t i = 0; i < partners.size(); ++i)
  {
    std::vector<std::size_t> ring;
    for (const std::size_t p : shared[i])
    {
      for (const TopologyIndex k : topology.PointCorners(p))
      {
        ring.push_back(static_cast<std::size_t>(topology.CornerCell(k)));
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    std::vector<std::int64_t> ringPoints;
    for (const std::size_t c : ring)
    {
      sentAsGhost[c] = 1;
      for (const std::int64_t p : cellPoints(c))
      {
        ringPoints.push_back(p);
      }
    }
    std::sort(ringPoints.begin(), ringPoints.end());
    ringPoints.erase(std::unique(ringPoints.begin(), ringPoints.end()), ringPoints.end());
    // [float flag, points, cells (int32); per point: (global id), coordinates;
    //  per cell (int32): piece, size, indices into the points]
    Packer send;
    send.Put(static_cast<std::uint8_t>(single ? 1 : 0));
    send.Put(static_cast<std::int32_t>(ringPoints.size()));
    send.Put(static_cast<std::int32_t>(ring.size()));
    for (const std::int64_t p : ringPoints)
    {
      if (byIds)
      {
        send.Put(idOf(static_cast<std::size_t>(p)));
      }
      send.PutPoint(coordinates(static_cast<std::size_t>(p)), single);
    }
    for (const std::size_t c : ring)
    {
      const Span<const std::int64_t> pts = cellPoints(c);
      send.Put(static_cast<std::int32_t>(orient ? in.component[c] : -1));
      send.Put(static_cast<std::int32_t>(pts.size()));
      const bool flip = orient && in.reversed[c];
      for (std::size_t j = 0; j < pts.size(); ++j)
      {
        const std::int64_t p = pts[flip ? pts.size() - 1 - j : j];
        send.Put(static_cast<std::int32_t>(
          std::lower_bound(ringPoints.begin(), ringPoints.end(), p) - ringPoints.begin()));
      }
    }
    Words received;
    channel.Exchange(partners[i], send.Finish(), received);
    Reader ringIn(received);
    const bool theirsSingle = ringIn.Get<std::uint8_t>() != 0;
    const auto nPoints = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
    const auto nCells = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
    std::vector<std::int64_t> local(nPoints);
    for (std::size_t j = 0; j < nPoints; ++j)
    {
      const long long id = byIds ? ringIn.Get<long long>() : 0;
      const std::array<double, 3> x = ringIn.GetPoint(theirsSingle);
      const PointKey key = keyFrom(id, x);
      const auto own = candidateOf.find(key);
      if (own != candidateOf.end())
      {
        local[j] = static_cast<std::int64_t>(own->second);
        continue;
      }
      const auto ghost = ghostOf.emplace(key, ghostOf.size());
      if (ghost.second)
      {
        out.ghostPoints.insert(out.ghostPoints.end(), x.begin(), x.end());
      }
      local[j] = static_cast<std::int64_t>(numPoints + ghost.first->second);
    }
    for (std::size_t c = 0; c < nCells && ringIn.More(); ++c)
    {
      ghostPiece.push_back(ringIn.Get<std::int32_t>());
      ghostOwner.push_back(partners[i]);
      const auto size = static_cast<std::size_t>(std::max(0, ringIn.Get<std::int32_t>()));
      for (std::size_t j = 0; j < size; ++j)
      {
        const auto index = static_cast<std::size_t>(ringIn.Get<std::int32_t>());
        out.ghostConnectivity.push_back(index < nPoints ? local[index] : 0);
      }
      out.ghostOffsets.push_back(static_cast<std::int64_t>(out.ghostConnectivity.size()));
    }
  }
  const std::size_t numGhostCells = ghostOwner.size();

  // --- 4. Orientation: relations across the seams, the seeds, the flips
  // Seed of each local piece: its polygon of lowest key, and whether the
  // local orientation reversed it.
  std::vector<std::int64_t> seedKey;
  std::vector<std::uint8_t> seedReversed;
  Words mine{ 0, 0, 0 };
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
    for (std::size_t c = 0; c < numCells; ++c)
    {
      isNode[static_cast<std::size_t>(in.component[c])] |= sentAsGhost[c];
    }
    // Relations: edges between a polygon of this piece and a ghost polygon.
    std::map<std::pair<std::int64_t, std::int64_t>, int> ghostEdgeCells;
    const auto edgeKey = [](std::int64_t a, std::int64_t b)
    { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
    const auto forGhostEdges = [&](auto&& visit)
    {
      for (std::size_t g = 0; g < numGhostCells; ++g)
      {
        const std::int64_t begin = out.ghostOffsets[g];
        const std::int64_t end = out.ghostOffsets[g + 1];
        for (std::int64_t j = begin; j < end; ++j)
        {
          const std::int64_t a = out.ghostConnectivity[static_cast<std::size_t>(j)];
          const std::int64_t b =
            out.ghostConnectivity[static_cast<std::size_t>(j + 1 < end ? j + 1 : begin)];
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
    std::set<std::tuple<long long, long long, long long, long long>> relations;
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
          int direction = EdgeDirection(cellPoints(static_cast<std::size_t>(c)), a, b);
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
            ghostOwner[g],
            ghostPiece[g],
            cell.second == 1 ? 1 : 0);
        }
      });
    std::size_t nodes = 0;
    for (std::size_t k = 0; k < in.components; ++k)
    {
      if (isNode[k])
      {
        mine.insert(mine.end(),
          { static_cast<long long>(k), static_cast<long long>(seedKey[k]), seedReversed[k] });
        ++nodes;
      }
    }
    mine[1] = static_cast<long long>(nodes);
    mine[2] = static_cast<long long>(relations.size());
    for (const auto& r : relations)
    {
      mine.insert(mine.end(), { std::get<0>(r), std::get<1>(r), std::get<2>(r), std::get<3>(r) });
    }
  }
  // Flags for the warning: bit 0 has polygons, bit 1 has boundary points,
  // bit 2 matched some.
  mine[0] = (numCells > 0 ? 1 : 0) | (candidates.empty() ? 0 : 2) | (out.seamPoints > 0 ? 4 : 0);
  Words all;
  std::vector<vtkIdType> offsets;
  channel.AllGather(mine, all, offsets);
  std::map<std::pair<int, long long>, std::size_t> nodeOf;
  std::vector<std::array<long long, 3>> nodeInfo; // rank, seed key, seed reversed
  for (int r = 0; r < processes; ++r)
  {
    const long long* w = all.data() + offsets[static_cast<std::size_t>(r)];
    out.processesWithCells += (w[0] & 1) ? 1 : 0;
    for (long long j = 0; j < w[1]; ++j)
    {
      nodeOf.emplace(std::make_pair(r, w[3 + 3 * j]), nodeInfo.size());
      nodeInfo.push_back({ r, w[4 + 3 * j], w[5 + 3 * j] });
    }
  }
  for (int r = 0; r < processes; ++r)
  {
    const long long flags = all[static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)])];
    out.unmatchedProcesses += (out.processesWithCells > 1 && (flags & 2) && !(flags & 4)) ? 1 : 0;
  }
  if (!orient)
  {
    return;
  }
  ParityUnion unions(nodeInfo.size());
  for (int r = 0; r < processes; ++r)
  {
    const long long* w = all.data() + offsets[static_cast<std::size_t>(r)];
    const long long* rel = w + 3 + 3 * w[1];
    for (long long j = 0; j < w[2]; ++j, rel += 4)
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
    const auto node = nodeOf.find({ me, static_cast<long long>(k) });
    pieceFlip[k] = node != nodeOf.end() ? flipOf(node->second) : seedReversed[k];
  }
  out.reversed.resize(numCells);
  for (std::size_t c = 0; c < numCells; ++c)
  {
    out.reversed[c] = in.reversed[c] ^ pieceFlip[static_cast<std::size_t>(in.component[c])];
  }
  for (std::size_t g = 0; g < numGhostCells; ++g)
  {
    const auto node = nodeOf.find({ ghostOwner[g], static_cast<long long>(ghostPiece[g]) });
    if (node != nodeOf.end() && flipOf(node->second))
    {
      std::reverse(out.ghostConnectivity.begin() + out.ghostOffsets[g],
        out.ghostConnectivity.begin() + out.ghostOffsets[g + 1]);
    }
  }
}

} // namespace detail
} // namespace vtk
} // namespace li
