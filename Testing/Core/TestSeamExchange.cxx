// SPDX-License-Identifier: BSD-3-Clause
// The seam exchange (li/SeamExchange.h) and li::SurfaceNormals on the pieces
// of a distributed mesh, without VTK or MPI: the ranks are threads talking
// through a li::Communicator of queues and barriers. Each piece's output
// against the whole mesh's, point by point; coordinates matched within the
// tolerance and not exactly; unmatched interface points counted exactly;
// global ids winning over coordinates; the orientation of the global seed.
#include "CoreMeshes.h"
#include "li/Parallel.h"
#include "li/SeamExchange.h"
#include "li/SurfaceNormals.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using glm::dvec3;
using glm::vec3;
constexpr double kPi = 3.14159265358979323846;

/// The ranks of one group, as threads: mailboxes per (from, to) and a barrier.
class ThreadGroup
{
public:
  explicit ThreadGroup(int size)
    : Size(size)
    , Sync(static_cast<unsigned>(size))
    , IntegerSlots(static_cast<std::size_t>(size))
    , DoubleSlots(static_cast<std::size_t>(size))
  {
  }

  class Member : public li::Communicator
  {
  public:
    Member(ThreadGroup& group, int rank)
      : G(group)
      , Me(rank)
    {
    }
    int Rank() const override { return this->Me; }
    int Size() const override { return this->G.Size; }
    void Send(const std::vector<std::uint64_t>& words, int to) override
    {
      {
        std::lock_guard<std::mutex> lock(this->G.Mutex);
        this->G.Mail[{ this->Me, to }].push_back(words);
      }
      this->G.Arrived.notify_all();
    }
    void Receive(std::vector<std::uint64_t>& words, int from) override
    {
      std::unique_lock<std::mutex> lock(this->G.Mutex);
      auto& box = this->G.Mail[{ from, this->Me }];
      this->G.Arrived.wait(lock, [&] { return !box.empty(); });
      words = std::move(box.front());
      box.pop_front();
    }
    void AllReduce(li::Span<std::int64_t> values, Operation operation) override
    {
      this->Reduce(this->G.IntegerSlots, values, operation);
    }
    void AllReduce(li::Span<double> values, Operation operation) override
    {
      this->Reduce(this->G.DoubleSlots, values, operation);
    }

  private:
    template<typename T>
    void Reduce(std::vector<std::vector<T>>& slots, li::Span<T> values, Operation operation)
    {
      slots[static_cast<std::size_t>(this->Me)].assign(values.begin(), values.end());
      this->G.Sync.Wait();
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        T r = slots[0][i];
        for (std::size_t k = 1; k < slots.size(); ++k)
        {
          const T v = slots[k][i];
          r = operation == Operation::Min ? std::min(r, v)
                                          : (operation == Operation::Max ? std::max(r, v) : r + v);
        }
        values[i] = r;
      }
      this->G.Sync.Wait(); // nobody writes a slot before everyone has read them
    }
    ThreadGroup& G;
    int Me;
  };

  /// Runs body(communicator) on `size` threads and joins them.
  static void Run(int size, const std::function<void(li::Communicator&)>& body)
  {
    ThreadGroup group(size);
    std::vector<std::thread> threads;
    for (int r = 0; r < size; ++r)
    {
      threads.emplace_back(
        [&group, &body, r]
        {
          Member member(group, r);
          body(member);
        });
    }
    for (std::thread& t : threads)
    {
      t.join();
    }
  }

private:
  int Size;
  li::Barrier Sync;
  std::mutex Mutex;
  std::condition_variable Arrived;
  std::map<std::pair<int, int>, std::deque<std::vector<std::uint64_t>>> Mail;
  std::vector<std::vector<std::int64_t>> IntegerSlots;
  std::vector<std::vector<double>> DoubleSlots;
};

using li::testing::BulgedCube;
using li::testing::Centroid;
using li::testing::Mesh;
using li::testing::UVSphere;

/// One rank's piece: its cells (local point ids), its points, and where
/// they come from in the whole mesh.
struct Piece
{
  Mesh mesh;
  std::vector<std::int64_t> globalPoint; ///< local point -> whole-mesh point
  std::vector<std::int64_t> globalCell;  ///< local cell -> whole-mesh cell
};

/// The pieces of `m` for rank(c) of each cell.
std::vector<Piece> Partition(const Mesh& m, int ranks, const std::function<int(std::size_t)>& rank)
{
  std::vector<Piece> pieces(static_cast<std::size_t>(ranks));
  std::vector<std::map<std::int64_t, std::int64_t>> local(static_cast<std::size_t>(ranks));
  for (std::size_t c = 0; c < m.Cells(); ++c)
  {
    const auto r = static_cast<std::size_t>(rank(c));
    Piece& piece = pieces[r];
    for (std::int64_t k = m.offsets[c]; k < m.offsets[c + 1]; ++k)
    {
      const std::int64_t g = m.connectivity[static_cast<std::size_t>(k)];
      const auto found = local[r].emplace(g, static_cast<std::int64_t>(piece.globalPoint.size()));
      if (found.second)
      {
        piece.globalPoint.push_back(g);
        piece.mesh.points.push_back(m.points[static_cast<std::size_t>(g)]);
      }
      piece.mesh.connectivity.push_back(found.first->second);
    }
    piece.mesh.offsets.push_back(static_cast<std::int64_t>(piece.mesh.connectivity.size()));
    piece.globalCell.push_back(static_cast<std::int64_t>(c));
  }
  return pieces;
}

/// Cells by the angle of their centroid around z: `ranks` sectors.
std::function<int(std::size_t)> Sectors(const Mesh& m, int ranks)
{
  return [&m, ranks](std::size_t c)
  {
    const dvec3 x = Centroid(m, c);
    const double a = std::atan2(x.y, x.x) + kPi; // [0, 2 pi]
    return std::min(ranks - 1, static_cast<int>(a / (2 * kPi) * ranks));
  };
}

/// What one rank produced (float normals).
template<typename P>
struct RankOutput
{
  li::SurfaceNormalsResult result;
  li::SurfaceNormalsArrays<P, float> arrays;
  li::SeamLayer layer;
  std::vector<std::int64_t> connectivity; ///< a copy of result.cells (valid after the run)
  std::vector<std::int64_t> original;     ///< output point -> local input point
};

template<typename P>
std::vector<li::Vec3<P>> PointsOf(const Mesh& m)
{
  return std::vector<li::Vec3<P>>(m.points.begin(), m.points.end());
}

/// li::SurfaceNormals on every piece, one thread each, points of type P.
template<typename P = float>
std::vector<RankOutput<P>> RunPieces(std::vector<Piece>& pieces,
  const li::SurfaceNormalsSettings& settings,
  double relativeTolerance,
  bool pointIds = false,
  bool cellIds = false)
{
  std::vector<RankOutput<P>> outputs(pieces.size());
  ThreadGroup::Run(static_cast<int>(pieces.size()),
    [&](li::Communicator& communicator)
    {
      const auto r = static_cast<std::size_t>(communicator.Rank());
      Piece& piece = pieces[r];
      RankOutput<P>& out = outputs[r];
      const std::vector<li::Vec3<P>> points = PointsOf<P>(piece.mesh);
      li::SurfaceNormalsTopology topology;
      topology.Reset(piece.mesh.points.size(), piece.mesh.Cells2());
      li::SurfaceNormalsSeams seams;
      seams.relativeTolerance = relativeTolerance;
      if (pointIds)
      {
        seams.pointIds = piece.globalPoint;
      }
      if (cellIds)
      {
        seams.cellIds = piece.globalCell;
      }
      out.result = li::SurfaceNormals<P, float>(
        communicator, seams, settings, topology, points, out.arrays, out.layer);
      out.connectivity.assign(
        out.result.cells.connectivity.begin(), out.result.cells.connectivity.end());
      out.original.assign(out.result.originalPoint.begin(), out.result.originalPoint.end());
    });
  return outputs;
}

/// The whole mesh's normals: for each input point, the normals of its copies.
template<typename P = float>
std::vector<std::vector<vec3>> Serial(const Mesh& m, const li::SurfaceNormalsSettings& settings)
{
  li::SurfaceNormalsTopology topology;
  topology.Reset(m.points.size(), m.Cells2());
  li::SurfaceNormalsArrays<P, float> arrays;
  const li::SurfaceNormalsResult result =
    li::SurfaceNormals<P, float>(settings, topology, PointsOf<P>(m), arrays);
  std::vector<std::vector<vec3>> copies(m.points.size());
  for (std::size_t i = 0; i < arrays.pointNormals.size(); ++i)
  {
    const std::size_t p =
      result.originalPoint.empty() ? i : static_cast<std::size_t>(result.originalPoint[i]);
    copies[p].push_back(arrays.pointNormals[i]);
  }
  return copies;
}

double Degrees(const vec3& a, const vec3& b)
{
  const dvec3 x(a), y(b);
  return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)) * 180.0 / kPi;
}

/// The largest angle, both ways, between a piece's copies of a point and
/// the whole mesh's copies of it, over every point of every piece.
template<typename P>
double WorstDegrees(const std::vector<Piece>& pieces,
  const std::vector<RankOutput<P>>& outputs,
  const std::vector<std::vector<vec3>>& serial)
{
  double worst = 0.0;
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    const RankOutput<P>& out = outputs[r];
    std::map<std::int64_t, std::vector<vec3>> copies;
    for (std::size_t i = 0; i < out.arrays.pointNormals.size(); ++i)
    {
      const auto p = out.original.empty() ? static_cast<std::int64_t>(i) : out.original[i];
      copies[pieces[r].globalPoint[static_cast<std::size_t>(p)]].push_back(
        out.arrays.pointNormals[i]);
    }
    for (const auto& entry : copies)
    {
      const auto& theirs = serial[static_cast<std::size_t>(entry.first)];
      const std::pair<const std::vector<vec3>*, const std::vector<vec3>*> ways[] = {
        { &entry.second, &theirs }, { &theirs, &entry.second }
      };
      for (const auto& [from, to] : ways)
      {
        for (const vec3& n : *from)
        {
          double best = 180.0;
          for (const vec3& m : *to)
          {
            best = std::min(best, Degrees(n, m));
          }
          worst = std::max(worst, best);
        }
      }
    }
  }
  return worst;
}

/// Moves every coordinate of the piece's points by one unit in the last
/// place (of double).
void OneUlp(Piece& piece)
{
  for (auto& p : piece.mesh.points)
  {
    for (int a = 0; a < 3; ++a)
    {
      p[a] = std::nextafter(p[a], std::numeric_limits<double>::infinity());
    }
  }
}
} // namespace

TEST(SeamExchange, PiecesGiveTheWholeMeshsNormalsAtEveryPoint)
{
  struct Case
  {
    const char* name;
    Mesh mesh;
    bool splitting;
  };
  const Case cases[] = { { "sphere", UVSphere(48, 24), false },
    { "bulged box", BulgedCube(10, 0.1), true } };
  for (const Case& c : cases)
  {
    li::SurfaceNormalsSettings settings;
    settings.splitting = c.splitting;
    const auto serial = Serial(c.mesh, settings);
    for (const int ranks : { 2, 3, 4 })
    {
      std::vector<Piece> pieces = Partition(c.mesh, ranks, Sectors(c.mesh, ranks));
      const std::vector<RankOutput<float>> outputs = RunPieces(pieces, settings, 1e-6);
      const std::string what = std::string(c.name) + ", " + std::to_string(ranks) + " ranks";
      EXPECT_LE(WorstDegrees(pieces, outputs, serial), 1e-5) << what;
      for (const RankOutput<float>& out : outputs)
      {
        EXPECT_EQ(out.result.status, li::SurfaceNormalsStatus::Ok) << what;
        EXPECT_GT(out.layer.seamPoints, 0u) << what;
        EXPECT_EQ(out.layer.unmatchedTotal, 0) << what;
        EXPECT_GT(out.layer.bytesSent, 0) << what;
      }
      // Without the exchange (each piece alone) the seams are wrong.
      std::vector<RankOutput<float>> alone(pieces.size());
      for (std::size_t r = 0; r < pieces.size(); ++r)
      {
        li::SurfaceNormalsTopology topology;
        topology.Reset(pieces[r].mesh.points.size(), pieces[r].mesh.Cells2());
        alone[r].result = li::SurfaceNormals<float, float>(
          settings, topology, PointsOf<float>(pieces[r].mesh), alone[r].arrays);
        alone[r].original.assign(
          alone[r].result.originalPoint.begin(), alone[r].result.originalPoint.end());
      }
      EXPECT_GT(WorstDegrees(pieces, alone, serial), 0.1) << what << ", pieces alone";
    }
  }
}

TEST(SeamExchange, CoordinatesMatchWithinTheToleranceNotExactly)
{
  // Every other rank's points (double) moved by one unit in the last place,
  // as pieces made on their own are: within the tolerance the whole mesh's
  // answer; with exact coordinates the seams are left open, and counted.
  const Mesh box = BulgedCube(10, 0.1);
  li::SurfaceNormalsSettings settings;
  const auto serial = Serial<double>(box, settings);
  for (const int ranks : { 2, 3, 4 })
  {
    std::vector<Piece> pieces = Partition(box, ranks, Sectors(box, ranks));
    for (std::size_t r = 1; r < pieces.size(); r += 2)
    {
      OneUlp(pieces[r]);
    }
    const std::string what = std::to_string(ranks) + " ranks";
    const std::vector<RankOutput<double>> tolerant = RunPieces<double>(pieces, settings, 1e-6);
    EXPECT_LE(WorstDegrees(pieces, tolerant, serial), 1e-5) << what;
    EXPECT_EQ(tolerant[0].layer.unmatchedTotal, 0) << what;
    EXPECT_GT(tolerant[0].layer.tolerance, 0.0);
    const std::vector<RankOutput<double>> exact = RunPieces<double>(pieces, settings, 0.0);
    EXPECT_GT(WorstDegrees(pieces, exact, serial), 0.1) << what << ", exact coordinates";
    EXPECT_GT(exact[0].layer.unmatchedTotal, 0) << what << ", exact coordinates";
    EXPECT_EQ(exact[0].layer.tolerance, 0.0);
  }
}

TEST(SeamExchange, UnmatchedInterfacePointsAreCountedEvenWhereOtherSeamsMatch)
{
  // A bulged grid cut in two along x = 0.5: 11 seam points on each side.
  Mesh grid;
  const int n = 10;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = i / double(n), y = j / double(n);
      grid.AddPoint(dvec3(x, y, 0.1 * std::sin(3.0 * x) * std::cos(2.0 * y)));
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const std::int64_t a = j * (n + 1) + i;
      grid.AddCell({ a, a + 1, a + n + 2 });
      grid.AddCell({ a, a + n + 2, a + n + 1 });
    }
  }
  const auto halves = [&grid](std::size_t c) { return Centroid(grid, c).x < 0.5 ? 0 : 1; };
  li::SurfaceNormalsSettings settings;
  {
    std::vector<Piece> pieces = Partition(grid, 2, halves);
    const std::vector<RankOutput<float>> matched = RunPieces(pieces, settings, 1e-6);
    EXPECT_EQ(matched[0].layer.seamPoints, 11u);
    EXPECT_EQ(matched[0].layer.unmatchedTotal, 0);
  }
  for (const double above : { -1.0, 0.45 })
  {
    // The right half's seam points above y = `above` moved by 1e-3 in x
    // (a hundredth of an edge, far beyond the tolerance).
    std::vector<Piece> pieces = Partition(grid, 2, halves);
    std::size_t moved = 0;
    for (auto& p : pieces[1].mesh.points)
    {
      if (std::abs(p.x - 0.5) < 1e-9 && p.y > above)
      {
        p.x += 1e-3;
        ++moved;
      }
    }
    const std::vector<RankOutput<float>> outputs = RunPieces(pieces, settings, 1e-6);
    EXPECT_EQ(outputs[0].layer.seamPoints, 11u - moved) << "above " << above;
    EXPECT_EQ(outputs[1].layer.unmatchedTotal, static_cast<std::int64_t>(2 * moved))
      << "above " << above;
    EXPECT_EQ(outputs[0].layer.unmatchedProcesses, 2) << "above " << above;
    EXPECT_EQ(outputs[0].layer.unmatchedPoints, moved) << "above " << above;
  }
}

TEST(SeamExchange, GlobalPointIdsWinOverCoordinates)
{
  const Mesh sphere = UVSphere(32, 16);
  li::SurfaceNormalsSettings settings;
  settings.splitting = false;
  std::vector<Piece> pieces = Partition(sphere, 3, Sectors(sphere, 3));
  const std::vector<RankOutput<float>> byCoordinates = RunPieces(pieces, settings, 1e-6);
  // Rank 1's points moved by 1e-3 (beyond the tolerance): its ids still match.
  for (auto& p : pieces[1].mesh.points)
  {
    p *= 1.001;
  }
  const std::vector<RankOutput<float>> byIds = RunPieces(pieces, settings, 1e-6, true);
  const std::vector<RankOutput<float>> moved = RunPieces(pieces, settings, 1e-6, false);
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    EXPECT_EQ(byIds[r].layer.seamPoints, byCoordinates[r].layer.seamPoints) << "rank " << r;
    EXPECT_EQ(byIds[r].layer.unmatchedTotal, 0) << "rank " << r;
    EXPECT_GT(moved[r].layer.unmatchedTotal, 0) << "rank " << r;
  }
  // Ids that name other points do not match, coordinates or not.
  for (auto& id : pieces[1].globalPoint)
  {
    id += 100000;
  }
  const std::vector<RankOutput<float>> wrongIds = RunPieces(pieces, settings, 1e-6, true);
  EXPECT_GT(wrongIds[0].layer.unmatchedTotal, 0);
}

TEST(SeamExchange, ConsistencyFollowsTheGlobalSeed)
{
  // The whole sphere with random cells reversed (not cell 0): Consistency
  // turns every piece to the orientation of global cell 0, as serial does.
  // Rank 0's first cell is reversed too: without global cell ids, that cell
  // is the seed and every normal points inward.
  for (const int ranks : { 2, 4 })
  {
    Mesh sphere = UVSphere(32, 16);
    const auto sector = Sectors(sphere, ranks);
    // Sectors turned so that global cell 0 is on rank 1.
    const int shift = (ranks + 1 - sector(0)) % ranks;
    const auto rank = [&](std::size_t c) { return (sector(c) + shift) % ranks; };
    std::mt19937 rng(7);
    std::bernoulli_distribution coin(0.4);
    bool firstOfRank0 = true;
    for (std::size_t c = 0; c < sphere.Cells(); ++c)
    {
      const bool seed = rank(c) == 0 && firstOfRank0;
      firstOfRank0 = firstOfRank0 && !seed;
      if (c > 0 && (seed || coin(rng)))
      {
        std::reverse(sphere.connectivity.begin() + sphere.offsets[c],
          sphere.connectivity.begin() + sphere.offsets[c + 1]);
      }
    }
    li::SurfaceNormalsSettings settings;
    settings.splitting = false;
    const auto serial = Serial(sphere, settings);
    std::vector<Piece> pieces = Partition(sphere, ranks, rank);
    const std::vector<RankOutput<float>> outputs = RunPieces(pieces, settings, 1e-6, false, true);
    EXPECT_LE(WorstDegrees(pieces, outputs, serial), 1e-5) << ranks << " ranks";
    std::size_t reversed = 0;
    for (const RankOutput<float>& out : outputs)
    {
      reversed += out.result.reversedCells;
    }
    EXPECT_GT(reversed, 0u);
    const std::vector<RankOutput<float>> local = RunPieces(pieces, settings, 1e-6, false, false);
    EXPECT_GT(WorstDegrees(pieces, local, serial), 179.0) << ranks << " ranks, local seeds";
  }
}
