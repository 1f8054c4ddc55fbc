// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): an allocator for large arrays that are written right after
// allocation (no zero-fill, transparent huge pages).
#ifndef rvUninitializedAllocator_h
#define rvUninitializedAllocator_h

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "rvPlatform.h"
#ifdef RV_HAVE_HUGE_PAGES
#include <sys/mman.h>
#endif

namespace rv
{

/**
 * An allocator whose value-less construction leaves elements uninitialised: resize() of a vector of
 * hundreds of millions of matrix entries that are written right after costs no memset (and no second
 * round of page faults from touching the memory twice).
 *
 * Blocks of 16 MiB and more are 2 MiB aligned; on Linux (RV_HAVE_HUGE_PAGES) they are also advised as
 * transparent huge pages (where the kernel offers them on request, as Debian's default "madvise" mode
 * does): one page fault per 2 MiB instead of per 4 KiB, and fewer TLB misses.
 */
template <typename T>
struct UninitializedAllocator : std::allocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept
  {
  }
  template <typename U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  static constexpr std::size_t HugePage = std::size_t(2) << 20;
  static constexpr std::size_t HugeBlock = std::size_t(16) << 20;

  T* allocate(std::size_t n)
  {
    if (n * sizeof(T) < HugeBlock)
    {
      return std::allocator<T>::allocate(n);
    }
    const std::size_t bytes = (n * sizeof(T) + HugePage - 1) / HugePage * HugePage;
#ifdef RV_HAVE_HUGE_PAGES
    void* p = nullptr;
    if (posix_memalign(&p, HugePage, bytes) != 0)
    {
      throw std::bad_alloc();
    }
    madvise(p, bytes, MADV_HUGEPAGE); // advice only: without huge pages the block still works
    return static_cast<T*>(p);
#else
    return static_cast<T*>(::operator new(bytes, std::align_val_t(HugePage)));
#endif
  }
  void deallocate(T* p, std::size_t n)
  {
    if (n * sizeof(T) < HugeBlock)
    {
      std::allocator<T>::deallocate(p, n);
    }
    else
    {
#ifdef RV_HAVE_HUGE_PAGES
      std::free(p);
#else
      ::operator delete(p, std::align_val_t(HugePage));
#endif
    }
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A std::vector on UninitializedAllocator: resize() leaves new elements uninitialised.
template <typename T>
using BigVector = std::vector<T, UninitializedAllocator<T>>;

} // namespace rv

#endif
