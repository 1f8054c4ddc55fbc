// SPDX-License-Identifier: BSD-3-Clause
#include "rvCellGrid.h"

#include "rvRadixSort.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rv
{

BigVector<std::size_t> CellGrid::Build(const double* points, std::size_t n, double radius)
{
  *this = CellGrid();
  if (n == 0 || !(radius > 0.0))
  {
    BigVector<std::size_t> identity(n);
    std::iota(identity.begin(), identity.end(), std::size_t(0));
    return identity;
  }
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::numeric_limits<double>::max();
    hi[a] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], points[3 * p + a]);
      hi[a] = std::max(hi[a], points[3 * p + a]);
    }
  }
  this->Radius = radius;
  this->InverseBucketSize = Subdivision / radius;
  // At most 2^21 buckets per axis keep the 63-bit bucket key and the int32 columns exact: an extent
  // wider than that many half radii (points far apart against the radius) gets larger buckets, which
  // still hold every point within Radius in the Subdivision buckets around a query, with more
  // candidates.
  constexpr double MaxCells = 2097152.0;
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  if (!std::isfinite(extent))
  {
    throw std::invalid_argument("rv::CellGrid: points with non-finite coordinates");
  }
  if (!(std::floor(extent * this->InverseBucketSize) + 1.0 < MaxCells))
  {
    this->InverseBucketSize = (MaxCells - 2.0) / extent;
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Origin[a] = lo[a];
    this->Dims[a] = static_cast<long long>(std::floor((hi[a] - lo[a]) * this->InverseBucketSize) + 1.0);
  }

  // Bucket key, row-major over z, y, x: a row of buckets along x is a run of consecutive keys.
  BigVector<std::uint64_t> keys(n); // (huge pages)
  for (std::size_t p = 0; p < n; ++p)
  {
    long long c[3];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = static_cast<long long>((points[3 * p + a] - this->Origin[a]) * this->InverseBucketSize);
      c[a] = std::min(std::max(c[a], 0LL), this->Dims[a] - 1);
    }
    keys[p] = this->RowKey(c[1], c[2]) * static_cast<std::uint64_t>(this->Dims[0]) +
      static_cast<std::uint64_t>(c[0]);
  }
  BigVector<std::size_t> order = SortedOrder<std::size_t>(keys.data(), n);

  const std::uint64_t dx = static_cast<std::uint64_t>(this->Dims[0]);
  std::size_t rows = 0;
  for (std::size_t j = 0; j < n; ++j)
  {
    if (j == 0 || keys[order[j]] != keys[order[j - 1]])
    {
      this->BucketColumn.push_back(static_cast<std::int32_t>(keys[order[j]] % dx));
      this->BucketStart.push_back(j);
      if (j == 0 || keys[order[j]] / dx != keys[order[j - 1]] / dx)
      {
        ++rows;
      }
    }
  }
  this->BucketStart.push_back(n);
  const std::size_t buckets = this->BucketColumn.size();
  // Rows by index when the grid's cross-section is small (always for a surface sample: at 2e6
  // points the finest level's is ~360^2): no hashing, and neighbouring rows are adjacent in memory.
  const std::uint64_t rowKeys =
    static_cast<std::uint64_t>(this->Dims[1]) * static_cast<std::uint64_t>(this->Dims[2]);
  if (rowKeys <= 8 * static_cast<std::uint64_t>(n) + 4096 && buckets < (std::size_t(1) << 32))
  {
    this->RowStart.resize(rowKeys + 1);
    std::size_t b = 0;
    for (std::uint64_t r = 0; r <= rowKeys; ++r)
    {
      while (b < buckets && keys[order[this->BucketStart[b]]] / dx < r)
      {
        ++b;
      }
      this->RowStart[r] = static_cast<std::uint32_t>(b);
    }
    return order;
  }
  std::size_t capacity = 16;
  while (capacity < 2 * rows)
  {
    capacity *= 2;
  }
  this->Slots.assign(capacity, Slot());
  this->Mask = capacity - 1;
  std::size_t begin = 0;
  for (std::size_t b = 1; b <= buckets; ++b)
  {
    const std::uint64_t row = keys[order[this->BucketStart[begin]]] / dx;
    if (b == buckets || keys[order[this->BucketStart[b]]] / dx != row)
    {
      std::size_t h = static_cast<std::size_t>(Hash(row)) & this->Mask;
      while (this->Slots[h].Key != EmptyKey)
      {
        h = (h + 1) & this->Mask;
      }
      this->Slots[h].Key = row;
      this->Slots[h].Begin = begin;
      this->Slots[h].End = b;
      begin = b;
    }
  }
  return order;
}

std::vector<double> CellGrid::BuildSorted(const double* points, std::size_t n, double radius)
{
  const BigVector<std::size_t> order = this->Build(points, n, radius);
  std::vector<double> sorted(3 * n);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (int a = 0; a < 3; ++a)
    {
      sorted[3 * j + a] = points[3 * order[j] + a];
    }
  }
  return sorted;
}

} // namespace rv
