// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief The one threading policy of the core: how many threads a pass uses,
 * how its items are cut into ranges, and how the threads of one pass wait for
 * each other.
 *
 * Every parallel pass of the core (point normals, face normals, the mesh
 * topology, orientation checks, splitting) cuts its items into contiguous
 * ranges, one per thread, and combines the ranges' results in range order.
 * Results therefore never depend on the number of threads; only speed does.
 *
 * The policy, stated once:
 * - An explicit thread count (requested > 0) is honoured as asked, up to
 *   kMaxThreads, even for tiny inputs (ranges may then be empty). Tests use
 *   this to exercise the parallel paths on small meshes.
 * - Automatic (requested = 0): at most `available` threads (the caller's
 *   budget, e.g. vtkSMPTools' thread count; 0 means the hardware's), and one
 *   thread per kItemsPerThread items, so a small input runs on the calling
 *   thread alone (starting a thread costs more than it saves).
 * - Threads of one pass that must wait for each other block on a condition
 *   variable (Barrier): a waiting thread never burns a core, which matters
 *   most on a loaded or oversubscribed machine.
 */
#ifndef LI_PARALLEL_H
#define LI_PARALLEL_H

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace li
{

/// Most threads any pass uses (the normals kernel labels owners in a byte).
constexpr unsigned kMaxThreads = 254;

/// Items (points, faces, corners) below which an automatic pass adds no thread.
constexpr std::size_t kItemsPerThread = 32768;

/**
 * Threads for a pass over `items` items: `requested` if non-zero (at most
 * kMaxThreads), else min(available or the hardware's threads,
 * items / kItemsPerThread), at least 1.
 */
inline unsigned ResolveThreads(unsigned requested, std::size_t items, unsigned available = 0)
{
  if (requested != 0)
  {
    return std::min(requested, kMaxThreads);
  }
  const unsigned budget = available != 0 ? available : std::thread::hardware_concurrency();
  const std::size_t useful = std::max<std::size_t>(1, items / kItemsPerThread);
  return static_cast<unsigned>(
    std::max<std::size_t>(1, std::min<std::size_t>({ budget, useful, kMaxThreads })));
}

/// Start of part t of n equal contiguous parts of [0, size).
inline std::size_t PartBegin(std::size_t size, unsigned t, unsigned n)
{
  return static_cast<std::size_t>((static_cast<unsigned long long>(size) * t) / n);
}

/// Runs body(t) for t in [0, n), t = 0 on the calling thread, and joins.
template<typename Body>
void RunThreads(unsigned n, const Body& body)
{
  if (n <= 1)
  {
    body(0u);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (unsigned t = 1; t < n; ++t)
  {
    pool.emplace_back([&body, t]() { body(t); });
  }
  body(0u);
  for (std::thread& thread : pool)
  {
    thread.join();
  }
}

/// Runs body(t, begin, end) on the n equal contiguous parts of [0, size).
template<typename Body>
void ParallelRanges(std::size_t size, unsigned n, const Body& body)
{
  RunThreads(n, [&](unsigned t) { body(t, PartBegin(size, t, n), PartBegin(size, t + 1, n)); });
}

/// A reusable barrier for the n threads of one RunThreads call; waiting
/// threads block (no spinning).
class Barrier
{
public:
  explicit Barrier(unsigned n)
    : Count(n)
  {
  }
  void Wait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const unsigned generation = this->Generation;
    if (++this->Arrived == this->Count)
    {
      this->Arrived = 0;
      ++this->Generation;
      lock.unlock();
      this->Released.notify_all();
      return;
    }
    this->Released.wait(lock, [&] { return this->Generation != generation; });
  }

private:
  const unsigned Count;
  unsigned Arrived = 0;
  unsigned Generation = 0;
  std::mutex Mutex;
  std::condition_variable Released;
};

} // namespace li

#endif
