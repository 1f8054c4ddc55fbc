// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): an arena of mid-sized uninitialised arrays on huge pages.
#ifndef rvHugePageArena_h
#define rvHugePageArena_h

#include "rvUninitializedAllocator.h"

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <vector>

namespace rv
{

/**
 * Many mid-sized arrays (the sparse matrices' row blocks: ~0.6 MB each, 1,000 of them at 2e6
 * vertices) are each below BigVector's huge-page size, so they would be first touched 4 KiB at a time,
 * one page fault each (the finest matrix at 2e6 vertices: ~200,000 faults). An arena
 * hands them out back to back from slabs of at least SlabBytes on huge pages. Thread-safe; the memory
 * lives until the arena is destroyed.
 */
class HugePageArena
{
public:
  static constexpr std::size_t SlabBytes = std::size_t(64) << 20;

  /// `bytes` of uninitialised memory, 64-byte aligned.
  void* Allocate(std::size_t bytes)
  {
    bytes = (bytes + 63) / 64 * 64;
    std::lock_guard<std::mutex> lock(this->Mutex);
    if (this->Slabs.empty() || this->Used + bytes > this->Slabs.back().size())
    {
      this->Slabs.emplace_back();
      this->Slabs.back().resize(std::max(bytes, SlabBytes)); // 2 MiB aligned (UninitializedAllocator)
      this->Used = 0;
    }
    void* p = this->Slabs.back().data() + this->Used;
    this->Used += bytes;
    return p;
  }

  std::size_t GetMemorySize() const
  {
    std::size_t bytes = 0;
    for (const auto& slab : this->Slabs)
    {
      bytes += slab.capacity();
    }
    return bytes;
  }

private:
  std::mutex Mutex;
  std::vector<BigVector<unsigned char>> Slabs;
  std::size_t Used = 0;
};

} // namespace rv

#endif
