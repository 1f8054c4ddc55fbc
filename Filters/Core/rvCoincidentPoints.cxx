// SPDX-License-Identifier: BSD-3-Clause
#include "rvCoincidentPoints.h"

#include "rvCellGrid.h" // MixBits
#include "rvRadixSort.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rv
{

CoincidentPoints FindCoincidentPoints(const double* points, std::size_t n)
{
  // Coincident points have equal hashes of their coordinates' bits (-0.0 counted as 0.0): sorted by
  // hash they are neighbours; within a run of equal hashes the coordinates decide (collisions).
  auto finite = [points](std::size_t i)
  {
    return std::isfinite(points[3 * i]) && std::isfinite(points[3 * i + 1]) &&
      std::isfinite(points[3 * i + 2]);
  };
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t key = 0x9e3779b97f4a7c15ULL;
    for (int c = 0; c < 3; ++c)
    {
      const double v = points[3 * i + c] + 0.0;
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      key = MixBits(key ^ bits) + static_cast<std::uint64_t>(c + 1);
    }
    keys[i] = key;
  }
  const auto order = SortedOrder<std::size_t>(keys.data(), n);
  auto same = [points](std::size_t a, std::size_t b)
  {
    return points[3 * a] == points[3 * b] && points[3 * a + 1] == points[3 * b + 1] &&
      points[3 * a + 2] == points[3 * b + 2];
  };
  std::vector<std::size_t> first(n);
  for (std::size_t j = 0; j < n;)
  {
    std::size_t end = j + 1;
    while (end < n && keys[order[end]] == keys[order[j]])
    {
      ++end;
    }
    // A run of equal hashes (ascending indices: the sort is stable): each point takes the first
    // earlier point of the run it equals.
    for (std::size_t a = j; a < end; ++a)
    {
      const std::size_t i = order[a];
      first[i] = i;
      if (finite(i))
      {
        for (std::size_t b = j; b < a; ++b)
        {
          if (first[order[b]] == order[b] && same(order[b], i))
          {
            first[i] = order[b];
            break;
          }
        }
      }
    }
    j = end;
  }
  CoincidentPoints result;
  result.Merged.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (first[i] == i)
    {
      result.Merged[i] = result.FirstCopy.size();
      result.FirstCopy.push_back(i);
    }
    else
    {
      result.Merged[i] = result.Merged[first[i]]; // first[i] < i: already numbered
    }
  }
  return result;
}

} // namespace rv
