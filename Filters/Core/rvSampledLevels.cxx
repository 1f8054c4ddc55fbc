// SPDX-License-Identifier: BSD-3-Clause
#include "rvSampledLevels.h"

#include "rvWendland.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rv
{

namespace
{
constexpr std::uint64_t Multiplier = 0x9E3779B97F4A7C15ull;
constexpr std::int64_t CoordinateOffset = std::int64_t(1) << 20; // cell coordinates in [-2^20, 2^20)
constexpr int PackedOrder = 4;
constexpr int PackedSize = 35; // Jet::Pack(4): 1 + 3 + 6 + 10 + 15

/// Key of the cell of spacing h holding x, or false when x is outside the representable range.
bool CellKey(const double x[3], double h, std::uint64_t& key)
{
  std::uint64_t k = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::floor(x[a] / h);
    if (!(c >= -double(CoordinateOffset) && c < double(CoordinateOffset)))
    {
      return false; // also NaN
    }
    k = (k << 21) | static_cast<std::uint64_t>(static_cast<std::int64_t>(c) + CoordinateOffset);
  }
  key = k;
  return true;
}

/// The cell key of the cell of spacing 2^m h that holds the cell `key` of spacing h.
std::uint64_t CoarserKey(std::uint64_t key, int m)
{
  std::uint64_t out = 0;
  for (int a = 2; a >= 0; --a)
  {
    const std::int64_t c = static_cast<std::int64_t>((key >> (21 * a)) & ((1u << 21) - 1)) - CoordinateOffset;
    // floor(c / 2^m) for negative c too
    const std::int64_t coarse = c >= 0 ? (c >> m) : -((-c + (std::int64_t(1) << m) - 1) >> m);
    out = (out << 21) | static_cast<std::uint64_t>(coarse + CoordinateOffset);
  }
  return out;
}

void CellCentre(std::uint64_t key, double h, double c[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const std::int64_t i =
      static_cast<std::int64_t>((key >> (21 * (2 - a))) & ((1u << 21) - 1)) - CoordinateOffset;
    c[a] = (static_cast<double>(i) + 0.5) * h;
  }
}

/**
 * O_k's jet to 4th order at x: orders 0-3 from the model's lane sums, the 4th derivatives by central
 * differences of the third ones, F_abcd ~ (F_abc(x + e e_d) - F_abc(x - e e_d)) / (2 e) with
 * e = spacing / 16 (d the last index of the slot). Seven 3rd-order evaluations cost about a quarter of
 * one exact 4th-order evaluation (generic per-centre kernel tensors; from perf shares on the 5e5
 * benchmark mesh, ~64 us against ~2.3 us for a 3rd-order one); the difference's error, O(e) times
 * O_k's 5th derivatives, is below the expansion's own truncation error at |x - c| <= spacing.
 */
void LevelJet(const CSRBFModel& model, int k, const double x[3], double spacing, Jet& jet)
{
  model.AccumulateLevel(k, x, 3, jet);
  DifferenceFourth([&](const double* y, Jet& out) { model.AccumulateLevel(k, y, 3, out); }, x,
    spacing / 16.0, jet.Fourth);
}

/// Size (a power of two >= 2 expected, at least 16) and hash shift of an open-addressing table.
std::size_t TableSize(std::size_t expected, int& shift)
{
  std::size_t size = 16;
  shift = 60;
  while (size < 2 * expected)
  {
    size *= 2;
    --shift;
  }
  return size;
}

/// A set of cell keys by open addressing (load <= 1/2).
class KeySet
{
public:
  explicit KeySet(std::size_t expected)
  {
    this->Slots.assign(TableSize(expected, this->Shift), ~std::uint64_t(0));
  }
  void Insert(std::uint64_t key)
  {
    if (2 * (this->Count + 1) > this->Slots.size())
    {
      this->Grow();
    }
    const std::size_t mask = this->Slots.size() - 1;
    for (std::size_t s = (key * Multiplier) >> this->Shift;; s = (s + 1) & mask)
    {
      if (this->Slots[s] == key)
      {
        return;
      }
      if (this->Slots[s] == ~std::uint64_t(0))
      {
        this->Slots[s] = key;
        ++this->Count;
        return;
      }
    }
  }
  /// The keys, sorted (a deterministic sample order).
  std::vector<std::uint64_t> SortedKeys() const
  {
    std::vector<std::uint64_t> keys;
    keys.reserve(this->Count);
    for (std::uint64_t k : this->Slots)
    {
      if (k != ~std::uint64_t(0))
      {
        keys.push_back(k);
      }
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  }

private:
  void Grow()
  {
    std::vector<std::uint64_t> old;
    old.swap(this->Slots);
    this->Slots.assign(2 * old.size(), ~std::uint64_t(0));
    --this->Shift;
    this->Count = 0;
    for (std::uint64_t k : old)
    {
      if (k != ~std::uint64_t(0))
      {
        this->Insert(k);
      }
    }
  }
  std::vector<std::uint64_t> Slots;
  std::size_t Count = 0;
  int Shift = 60;
};

/// The sorted keys of the cells of twice the spacing that hold the given cells (nested grids).
std::vector<std::uint64_t> CoarserCells(const std::vector<std::uint64_t>& keys)
{
  KeySet coarser(keys.size() / 4 + 16);
  for (std::uint64_t k : keys)
  {
    coarser.Insert(CoarserKey(k, 1));
  }
  return coarser.SortedKeys();
}
} // namespace

void SampledLevels::Build(const CSRBFModel& model, int numLevels, const double* points, std::size_t n,
  const SampledLevelsParameters& parameters, const ExecutionContext& ctx)
{
  this->Model = &model;
  this->NumLevels = model.ClampLevels(numLevels);
  this->Finest = Grid();
  this->SampledCount = 0;
  const int finestCandidate = this->NumLevels - 2; // 0-based; the last evaluated level is never sampled
  if (finestCandidate < 0 || n == 0 || parameters.SamplesPerRadius <= 0.0)
  {
    return;
  }
  // The cells of the points at the finest candidate level, then coarser levels from those cells
  // (nested grids: spacing doubling per level) until one needs few enough samples.
  const double h0 = model.Levels[finestCandidate].SupportRadius / parameters.SamplesPerRadius;
  KeySet cells(n / 4 + 16);
  std::uint64_t last = ~std::uint64_t(0);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t key;
    if (CellKey(points + 3 * i, h0, key) && key != last)
    {
      cells.Insert(key);
      last = key;
    }
  }
  std::vector<std::uint64_t> keys = cells.SortedKeys();
  const double limit = parameters.MaximumSamplesPerPoint * static_cast<double>(n);
  int finest = finestCandidate;
  for (; finest >= 0 && static_cast<double>(keys.size()) > limit; --finest)
  {
    keys = CoarserCells(keys);
  }
  // Cells of levels finest, finest - 1, ..., 0 (nested grids, spacing h0 * 2^(finestCandidate - k)).
  if (finest < 0)
  {
    return;
  }
  std::vector<std::vector<std::uint64_t>> levelKeys(finest + 1);
  levelKeys[finest] = std::move(keys);
  for (int k = finest - 1; k >= 0; --k)
  {
    levelKeys[k] = CoarserCells(levelKeys[k + 1]);
  }
  // Coarse to fine: each cell's jet is its level's own jet at the cell centre plus the parent cell's
  // jet (levels 0..k-1) re-expanded about this centre. Re-expanding a 4th-degree Taylor polynomial is
  // exact, so the finest cells' jets are exactly the sum of every sampled level's expansion from the
  // cells holding them, and one expansion per evaluation serves all sampled levels.
  Grid parent;
  for (int k = 0; k <= finest; ++k)
  {
    const std::vector<std::uint64_t>& cellKeys = levelKeys[k];
    Grid grid;
    grid.Spacing = std::ldexp(h0, finestCandidate - k);
    const std::size_t m = cellKeys.size();
    grid.Centres.resize(3 * m);
    grid.Jets.resize(PackedSize * m);
    const std::size_t size = TableSize(m, grid.Shift);
    grid.Table.assign(size, Empty);
    grid.Sample.assign(size, 0);
    for (std::size_t c = 0; c < m; ++c)
    {
      for (std::size_t slot = (cellKeys[c] * Multiplier) >> grid.Shift;; slot = (slot + 1) & (size - 1))
      {
        if (grid.Table[slot] == Empty)
        {
          grid.Table[slot] = cellKeys[c];
          grid.Sample[slot] = static_cast<std::uint32_t>(c);
          break;
        }
      }
    }
    ctx.For(0, m, 64,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t c = b; c < e; ++c)
        {
          double* centre = &grid.Centres[3 * c];
          CellCentre(cellKeys[c], grid.Spacing, centre);
          Jet jet;
          LevelJet(model, k, centre, grid.Spacing, jet);
          if (k > 0)
          {
            const std::int64_t p = this->Find(parent, centre);
            if (p >= 0) // always: the grids nest
            {
              const double* pc = &parent.Centres[3 * p];
              const double d[3] = { centre[0] - pc[0], centre[1] - pc[1], centre[2] - pc[2] };
              Jet parentJet, shifted;
              parentJet.Unpack(PackedOrder, &parent.Jets[PackedSize * p]);
              ShiftJet(parentJet, d, PackedOrder, shifted);
              AccumulateScaled(1.0, shifted, PackedOrder, jet);
            }
          }
          jet.Pack(PackedOrder, &grid.Jets[PackedSize * c]);
        }
      });
    parent = std::move(grid);
  }
  this->Finest = std::move(parent);
  this->SampledCount = finest + 1;
}

std::size_t SampledLevels::GetNumberOfSamples() const
{
  return this->Finest.Centres.size() / 3;
}

std::int64_t SampledLevels::Find(const Grid& grid, const double x[3]) const
{
  std::uint64_t key;
  if (!CellKey(x, grid.Spacing, key))
  {
    return -1;
  }
  const std::size_t mask = grid.Table.size() - 1;
  for (std::size_t slot = (key * Multiplier) >> grid.Shift;; slot = (slot + 1) & mask)
  {
    if (grid.Table[slot] == key)
    {
      return grid.Sample[slot];
    }
    if (grid.Table[slot] == Empty)
    {
      return -1;
    }
  }
}

void SampledLevels::EvaluateJet(const double x[3], int order, Jet& jet, const double* anchor) const
{
  const std::int64_t s =
    (order >= 4 || this->SampledCount == 0) ? -1 : this->Find(this->Finest, anchor ? anchor : x);
  if (s < 0)
  {
    this->Model->EvaluateJet(x, order, jet, this->NumLevels);
    return;
  }
  // Levels 0..SampledCount-1: the finest cell's combined expansion; the others directly.
  const double* c = &this->Finest.Centres[3 * s];
  const double d[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
  Jet sample;
  sample.Unpack(PackedOrder, &this->Finest.Jets[PackedSize * s]);
  ShiftJet(sample, d, PackedOrder, jet);
  jet.Fourth = {};
  for (int k = this->SampledCount; k < this->NumLevels; ++k)
  {
    this->Model->AccumulateLevel(k, x, order, jet);
  }
  jet.Value += this->Model->BaseValue;
}

} // namespace rv
