// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Memory.h
 * @brief Scratch buffers of the core whose first touch is cheap: blocks of
 * 2 MiB and more are 2 MiB aligned with transparent huge pages requested
 * (Linux), so touching fresh memory takes 512 times fewer page faults.
 *
 * The topology and splitting passes write tens of bytes per corner into
 * memory that is often fresh; with 4 KiB pages the page faults of that first
 * touch cost more than the passes themselves (Testing/Benchmarks/REPORT.md
 * has the figures). Smaller blocks are 64-byte aligned.
 */
#ifndef LI_MEMORY_H
#define LI_MEMORY_H

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(_WIN32)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace li
{

/// A std::allocator replacement: 64-byte aligned, 2 MiB aligned with huge
/// pages advised from 2 MiB up. Stateless.
template<typename T>
struct HugePageAllocator
{
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template<typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept // NOLINT(google-explicit-constructor)
  {
  }

  T* allocate(std::size_t n)
  {
    constexpr std::size_t hugePage = std::size_t(2) << 20;
    const std::size_t bytes = n * sizeof(T);
    const std::size_t alignment = bytes >= hugePage ? hugePage : 64;
#if defined(_WIN32)
    void* block = _aligned_malloc(bytes == 0 ? 1 : bytes, alignment);
    if (!block)
    {
      throw std::bad_alloc();
    }
#else
    void* block = nullptr;
    if (posix_memalign(&block, alignment, bytes == 0 ? 1 : bytes) != 0)
    {
      throw std::bad_alloc();
    }
#endif
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= hugePage)
    {
      madvise(block, bytes / hugePage * hugePage, MADV_HUGEPAGE); // advice: failure is harmless
    }
#endif
    return static_cast<T*>(block);
  }
  void deallocate(T* p, std::size_t) noexcept
  {
#if defined(_WIN32)
    _aligned_free(p);
#else
    std::free(p);
#endif
  }

  /// Default-initializes (no zeroing of trivial types): a resized Buffer's
  /// new elements are left for their first write, which is then also their
  /// first touch, in whichever thread writes them.
  template<typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template<typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template<typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template<typename U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A std::vector on HugePageAllocator. resize(n) leaves new trivial elements
/// uninitialized (write every one); resize(n, value) and assign fill them.
template<typename T>
using Buffer = std::vector<T, HugePageAllocator<T>>;

} // namespace li

#endif
