// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): hashed uniform grid for fixed-radius neighbour queries.
#ifndef rvCellGrid_h
#define rvCellGrid_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rvUninitializedAllocator.h"

namespace rv
{

/// A 64-bit mix (the first half of MurmurHash3's finaliser) for the open-addressing tables of
/// CellGrid and the octree's cell lookup (rvPointHierarchy.cxx).
inline std::uint64_t MixBits(std::uint64_t key)
{
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  return key;
}

/**
 * A uniform grid over a set of points for fixed-radius neighbour queries: ForEachNearbyRange(x) covers
 * every point within Radius of x (and some beyond it; the caller tests the distance).
 *
 * The buckets are cubes of edge h = Radius / Subdivision (larger when the points' extent exceeds 2^21
 * such edges: queries stay complete, with more candidates). Build() returns the permutation that sorts the
 * points by bucket, row-major over z, y, x (ties kept in input order); the owner stores its points in
 * that order, so every bucket, and every row of buckets along x, is one contiguous index range and a
 * query walks memory almost linearly (the cache-friendly centre ordering). A query visits the
 * (2 Subdivision + 1)^2 rows around x whose y-z cross-section comes within Radius of it and takes from
 * each only the buckets whose x-interval meets the sphere: one range per row. With Subdivision 2, 54 %
 * of the candidates of a surface sample lie within Radius, against 29 % for the 27 buckets of edge
 * Radius (measured on the 1e5-vertex Fig. 5 mesh). Rows are found by index in a table over the grid's
 * y-z cross-section when it has at most 8 n + 4096 rows (a surface sample's always has), else through
 * an open-addressing hash table of the occupied rows, so memory stays proportional to the number of
 * points, never to the grid's volume. Both give the same ranges.
 */
class CellGrid
{
public:
  static constexpr int Subdivision = 2;
  /// The most ranges one query visits (one per row).
  static constexpr int MaxRanges = (2 * Subdivision + 1) * (2 * Subdivision + 1);

  /// Builds the grid over n points (xyz interleaved) for queries of the given radius and returns the
  /// sorting permutation: sorted position j holds input point order[j].
  BigVector<std::size_t> Build(const double* points, std::size_t n, double radius);

  /// Builds the grid and returns the points themselves in grid order (what the ranges index).
  std::vector<double> BuildSorted(const double* points, std::size_t n, double radius);

  /// Calls visit(begin, end) for at most MaxRanges disjoint index ranges that together hold every point
  /// within Radius of x, in a fixed order (rows by z, then y).
  /// floor(v) for |v| < 2^52 without a libm call (std::floor is one in baseline x86-64 code, ~1.5 %
  /// of a 2e6-vertex run in the fit's assembly queries).
  static long long Floor(double v)
  {
    const long long t = static_cast<long long>(v); // truncation towards zero
    return t - (v < static_cast<double>(t) ? 1 : 0);
  }

  template <typename Visit>
  void ForEachNearbyRange(const double x[3], Visit&& visit) const
  {
    if (this->BucketColumn.empty())
    {
      return;
    }
    constexpr int m = Subdivision;
    double f[3];
    long long c[3];
    for (int a = 0; a < 3; ++a)
    {
      f[a] = (x[a] - this->Origin[a]) * this->InverseBucketSize;
      // Far outside the grid: nothing can be in range (also rejects NaN).
      if (!(f[a] > -(m + 1.0) && f[a] < static_cast<double>(this->Dims[a]) + m))
      {
        return;
      }
      c[a] = Floor(f[a]);
    }
    // In bucket units: the radius (with a margin for rounding) and its square.
    const double r = m * (1.0 + 1e-12);
    const double r2 = r * r;
    for (long long k = c[2] - m; k <= c[2] + m; ++k)
    {
      if (k < 0 || k >= this->Dims[2])
      {
        continue;
      }
      const double dz =
        std::max(0.0, std::max(static_cast<double>(k) - f[2], f[2] - static_cast<double>(k + 1)));
      for (long long j = c[1] - m; j <= c[1] + m; ++j)
      {
        if (j < 0 || j >= this->Dims[1])
        {
          continue;
        }
        const double dy =
          std::max(0.0, std::max(static_cast<double>(j) - f[1], f[1] - static_cast<double>(j + 1)));
        const double d2 = dy * dy + dz * dz;
        if (d2 > r2)
        {
          continue;
        }
        std::size_t rowBegin, rowEnd; // the row's buckets
        const std::uint64_t key = this->RowKey(j, k);
        if (!this->RowStart.empty())
        {
          rowBegin = this->RowStart[key];
          rowEnd = this->RowStart[key + 1];
          if (rowBegin == rowEnd)
          {
            continue;
          }
        }
        else
        {
          const Slot* row = this->Find(key);
          if (!row)
          {
            continue;
          }
          rowBegin = row->Begin;
          rowEnd = row->End;
        }
        // The buckets of this row whose x-interval meets the sphere.
        const double w = std::sqrt(r2 - d2);
        const long long i0 = Floor(f[0] - w);
        const long long i1 = Floor(f[0] + w);
        const std::int32_t* first = this->BucketColumn.data() + rowBegin;
        const std::int32_t* last = this->BucketColumn.data() + rowEnd;
        // Rows of a surface sample hold few buckets; a surface along x fills whole rows.
        const std::int32_t* b = first;
        const std::int32_t* e;
        if (last - first > 8)
        {
          b = std::lower_bound(first, last, i0);
          e = std::upper_bound(b, last, i1);
        }
        else
        {
          while (b != last && *b < i0)
          {
            ++b;
          }
          e = b;
          while (e != last && *e <= i1)
          {
            ++e;
          }
        }
        if (b != e)
        {
          const std::size_t bucket0 = static_cast<std::size_t>(b - this->BucketColumn.data());
          const std::size_t bucket1 = static_cast<std::size_t>(e - this->BucketColumn.data());
          visit(static_cast<std::size_t>(this->BucketStart[bucket0]),
            static_cast<std::size_t>(this->BucketStart[bucket1]));
        }
      }
    }
  }

  /**
   * Calls visit(j, d2) for every point j of `sorted` (the points in grid order, from BuildSorted)
   * in the ranges of ForEachNearbyRange, with its squared distance d2 to x; the caller applies its radius.
   */
  template <typename Visit>
  void ForEachNearbyPoint(const std::vector<double>& sorted, const double x[3], Visit&& visit) const
  {
    this->ForEachNearbyRange(x,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t j = b; j < e; ++j)
        {
          const double* y = &sorted[3 * j];
          const double d0 = x[0] - y[0], d1 = x[1] - y[1], d2 = x[2] - y[2];
          visit(j, d0 * d0 + d1 * d1 + d2 * d2);
        }
      });
  }

  double GetRadius() const { return this->Radius; }
  std::size_t GetNumberOfOccupiedBuckets() const { return this->BucketColumn.size(); }
  std::size_t GetMemorySize() const
  {
    return this->Slots.capacity() * sizeof(Slot) + this->BucketColumn.capacity() * sizeof(std::int32_t) +
      this->BucketStart.capacity() * sizeof(std::uint64_t) +
      this->RowStart.capacity() * sizeof(std::uint32_t);
  }

private:
  /// An occupied row of buckets: its buckets are BucketColumn/BucketStart[Begin, End).
  struct Slot
  {
    std::uint64_t Key = EmptyKey;
    std::uint64_t Begin = 0;
    std::uint64_t End = 0;
  };
  static constexpr std::uint64_t EmptyKey = ~std::uint64_t(0);

  std::uint64_t RowKey(long long j, long long k) const
  {
    return static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(this->Dims[1]) +
      static_cast<std::uint64_t>(j);
  }
  static std::uint64_t Hash(std::uint64_t key) { return MixBits(key); }
  const Slot* Find(std::uint64_t key) const
  {
    std::size_t h = static_cast<std::size_t>(Hash(key)) & this->Mask;
    while (true)
    {
      const Slot& s = this->Slots[h];
      if (s.Key == key)
      {
        return &s;
      }
      if (s.Key == EmptyKey)
      {
        return nullptr;
      }
      h = (h + 1) & this->Mask;
    }
  }

  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double InverseBucketSize = 1.0;
  long long Dims[3] = { 0, 0, 0 };
  std::vector<Slot> Slots;                ///< hash table of the occupied rows (when RowStart is empty)
  /// Per row key (z, y), the first bucket of the row, and the bucket count at the end: rows by index
  /// when the cross-section Dims[1] x Dims[2] is at most 8 n + 4096 rows.
  std::vector<std::uint32_t> RowStart;
  std::size_t Mask = 0;
  std::vector<std::int32_t> BucketColumn; ///< x index of every occupied bucket, in sort order
  std::vector<std::uint64_t> BucketStart; ///< first point of every bucket, and n at the end
};

} // namespace rv

#endif
