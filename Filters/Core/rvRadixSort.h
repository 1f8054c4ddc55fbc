// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the sorting permutation of 64-bit keys by radix sort.
#ifndef rvRadixSort_h
#define rvRadixSort_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "rvUninitializedAllocator.h"

namespace rv
{

/**
 * The permutation that sorts n keys ascending with ties in index order, i.e. exactly what
 * std::stable_sort of the indices 0..n-1 by keys[i] returns: order[j] is the index of the j-th
 * smallest key. LSD radix sort on (key, index) pairs in 8-bit digits, with passes only over the
 * digits in which the keys differ (each pass stable, so ties keep index order): linear in n whatever
 * the key order. Index must hold n - 1. The buffers are BigVectors (huge pages where the system
 * grants them), so that their first touch does not fault 4 KiB at a time.
 */
template <typename Index>
BigVector<Index> SortedOrder(const std::uint64_t* keys, std::size_t n)
{
  BigVector<Index> order(n);
  std::iota(order.begin(), order.end(), Index(0));
  if (n < 2)
  {
    return order;
  }
  constexpr int Bits = 8;
  constexpr std::size_t Buckets = std::size_t(1) << Bits;
  std::uint64_t all = keys[0], any = keys[0]; // bits set in all keys / in some key
  for (std::size_t i = 1; i < n; ++i)
  {
    all &= keys[i];
    any |= keys[i];
  }
  const std::uint64_t varying = all ^ any;
  BigVector<std::uint64_t> key(keys, keys + n), keyOut(n); // (huge pages: see BigVector)
  BigVector<Index> orderOut(n);
  for (int shift = 0; shift < 64; shift += Bits)
  {
    if (((varying >> shift) & (Buckets - 1)) == 0)
    {
      continue; // every key has the same digit here
    }
    std::array<std::size_t, Buckets> start{};
    for (std::size_t i = 0; i < n; ++i)
    {
      ++start[(key[i] >> shift) & (Buckets - 1)];
    }
    std::size_t offset = 0;
    for (std::size_t& s : start)
    {
      const std::size_t count = s;
      s = offset;
      offset += count;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t t = start[(key[i] >> shift) & (Buckets - 1)]++;
      keyOut[t] = key[i];
      orderOut[t] = order[i];
    }
    key.swap(keyOut);
    order.swap(orderOut);
  }
  return order;
}

} // namespace rv

#endif
