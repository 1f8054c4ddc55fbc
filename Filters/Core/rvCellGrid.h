// RidgeValley numerical core (no VTK): hashed uniform grid for fixed-radius neighbour queries.
#ifndef rvCellGrid_h
#define rvCellGrid_h

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/**
 * A uniform grid of cubic buckets of edge `CellSize` over a set of points, for queries of all points
 * within CellSize of a position: they lie in the 27 buckets around the position's bucket.
 *
 * Build() returns the permutation that sorts the points by bucket (row-major over z, y, x, ties kept in
 * input order); the owner stores its points in that order, so each occupied bucket is one contiguous
 * range [begin, end) and a query walks memory almost linearly (the cache-friendly centre ordering).
 * Occupied buckets are found through an open-addressing hash table, so memory is proportional to the
 * number of points, not to the grid's volume.
 */
class CellGrid
{
public:
  /// Builds the grid over n points (xyz interleaved) and returns the sorting permutation:
  /// sorted position j holds input point order[j].
  std::vector<std::size_t> Build(const double* points, std::size_t n, double cellSize);

  /// Builds the grid and returns the points themselves in grid order (what the ranges index).
  std::vector<double> BuildSorted(const double* points, std::size_t n, double cellSize);

  /// Calls visit(begin, end) for the index range of every occupied bucket among the 27 around x.
  template <typename Visit>
  void ForEachNearbyRange(const double x[3], Visit&& visit) const
  {
    if (this->Slots.empty())
    {
      return;
    }
    long long c[3];
    for (int a = 0; a < 3; ++a)
    {
      const double f = (x[a] - this->Origin[a]) * this->InverseCellSize;
      // Far outside the grid: nothing can be in range (also rejects NaN).
      if (!(f > -2.0 && f < static_cast<double>(this->Dims[a]) + 1.0))
      {
        return;
      }
      c[a] = static_cast<long long>(std::floor(f));
    }
    for (long long k = c[2] - 1; k <= c[2] + 1; ++k)
    {
      if (k < 0 || k >= this->Dims[2])
      {
        continue;
      }
      for (long long j = c[1] - 1; j <= c[1] + 1; ++j)
      {
        if (j < 0 || j >= this->Dims[1])
        {
          continue;
        }
        for (long long i = c[0] - 1; i <= c[0] + 1; ++i)
        {
          if (i < 0 || i >= this->Dims[0])
          {
            continue;
          }
          const std::uint64_t key = this->Key(i, j, k);
          const Slot* slot = this->Find(key);
          if (slot)
          {
            visit(static_cast<std::size_t>(slot->Begin), static_cast<std::size_t>(slot->End));
          }
        }
      }
    }
  }

  /**
   * Calls visit(j, d2) for every point j of `sorted` (the points in grid order, from BuildSorted)
   * in the 27 buckets around x, with its squared distance d2 to x; the caller applies its radius.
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

  double GetCellSize() const { return this->CellSize; }
  std::size_t GetNumberOfOccupiedCells() const { return this->NumberOfOccupied; }
  std::size_t GetMemorySize() const { return this->Slots.capacity() * sizeof(Slot); }

private:
  struct Slot
  {
    std::uint64_t Key = EmptyKey;
    std::uint64_t Begin = 0;
    std::uint64_t End = 0;
  };
  static constexpr std::uint64_t EmptyKey = ~std::uint64_t(0);

  std::uint64_t Key(long long i, long long j, long long k) const
  {
    return (static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(this->Dims[1]) +
             static_cast<std::uint64_t>(j)) *
      static_cast<std::uint64_t>(this->Dims[0]) +
      static_cast<std::uint64_t>(i);
  }
  static std::uint64_t Hash(std::uint64_t key)
  {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return key;
  }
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
  double CellSize = 1.0;
  double InverseCellSize = 1.0;
  long long Dims[3] = { 0, 0, 0 };
  std::vector<Slot> Slots;
  std::size_t Mask = 0;
  std::size_t NumberOfOccupied = 0;
};

} // namespace rv

#endif
