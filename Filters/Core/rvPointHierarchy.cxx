#include "rvPointHierarchy.h"

#include "rvCellGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace rv
{

double BoundingCube::CellSize(int depth) const
{
  return std::ldexp(this->Edge, -depth);
}

double BoundingCube::Diagonal() const
{
  return std::sqrt(3.0) * this->Edge;
}

BoundingCube ComputeBoundingCube(const double* points, std::size_t n)
{
  BoundingCube cube;
  if (n == 0)
  {
    return cube;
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
  double edge = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    edge = std::max(edge, hi[a] - lo[a]);
  }
  cube.Edge = edge;
  for (int a = 0; a < 3; ++a)
  {
    cube.Origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * edge;
  }
  return cube;
}

double EstimatePointSpacing(const double* points, std::size_t n, double radius, std::size_t maxSamples)
{
  if (n < 2 || !(radius > 0.0))
  {
    return 0.0;
  }
  CellGrid grid;
  const std::vector<double> sorted = grid.BuildSorted(points, n, radius);
  const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, maxSamples));
  const double r2 = radius * radius;
  std::vector<double> spacing;
  for (std::size_t p = 0; p < n; p += stride)
  {
    const double* x = points + 3 * p;
    std::size_t count = 0;
    grid.ForEachNearbyPoint(sorted, x, [&](std::size_t, double d2) { count += d2 < r2 ? 1 : 0; });
    if (count >= 4) // the point itself and at least three neighbours: a surface patch
    {
      spacing.push_back(radius * std::sqrt(3.14159265358979323846 / static_cast<double>(count)));
    }
  }
  if (spacing.empty())
  {
    return 0.0;
  }
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

namespace
{
/// Spreads the low 21 bits of v so that bit i lands on bit 3i.
std::uint64_t Spread3(std::uint64_t v)
{
  v &= 0x1fffffULL;
  v = (v | (v << 32)) & 0x1f00000000ffffULL;
  v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
  v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x1249249249249249ULL;
  return v;
}
} // namespace

PointOctree::PointOctree(const double* points, std::size_t n, const BoundingCube& cube)
{
  const double cells = std::ldexp(1.0, MaxDepth);
  const double scale = cube.Edge > 0.0 ? cells / cube.Edge : 0.0;
  const auto maxCell = static_cast<std::uint64_t>(cells) - 1;
  std::vector<std::uint64_t> codes(n);
  for (std::size_t p = 0; p < n; ++p)
  {
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a)
    {
      const double f = (points[3 * p + a] - cube.Origin[a]) * scale;
      c[a] = f <= 0.0 ? 0 : std::min(static_cast<std::uint64_t>(f), maxCell);
    }
    codes[p] = Spread3(c[0]) | (Spread3(c[1]) << 1) | (Spread3(c[2]) << 2);
  }
  this->Order.resize(n);
  std::iota(this->Order.begin(), this->Order.end(), 0U);
  std::stable_sort(this->Order.begin(), this->Order.end(),
    [&codes](std::uint32_t a, std::uint32_t b) { return codes[a] < codes[b]; });
  this->Codes.resize(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    this->Codes[j] = codes[this->Order[j]];
  }
}

std::size_t PointOctree::CountOccupiedCells(int depth) const
{
  const int shift = 3 * (MaxDepth - depth);
  std::size_t count = 0;
  for (std::size_t j = 0; j < this->Codes.size(); ++j)
  {
    if (j == 0 || (this->Codes[j] >> shift) != (this->Codes[j - 1] >> shift))
    {
      ++count;
    }
  }
  return count;
}

OrientedPoints PointOctree::Cluster(const double* points, const double* normals, int depth,
  std::size_t* dropped, std::vector<std::size_t>* representatives) const
{
  if (representatives)
  {
    representatives->clear();
  }
  OrientedPoints out;
  std::size_t droppedCount = 0;
  const int shift = 3 * (MaxDepth - depth);
  const std::size_t n = this->Codes.size();
  std::size_t begin = 0;
  while (begin < n)
  {
    const std::uint64_t cell = this->Codes[begin] >> shift;
    std::size_t end = begin + 1;
    while (end < n && (this->Codes[end] >> shift) == cell)
    {
      ++end;
    }
    double c[3] = { 0.0, 0.0, 0.0 };
    double s[3] = { 0.0, 0.0, 0.0 };
    for (std::size_t j = begin; j < end; ++j)
    {
      const std::size_t p = this->Order[j];
      for (int a = 0; a < 3; ++a)
      {
        c[a] += points[3 * p + a];
        s[a] += normals[3 * p + a];
      }
    }
    const double count = static_cast<double>(end - begin);
    const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (len < 0.1 * count)
    {
      ++droppedCount;
    }
    else
    {
      // Representative: the cell's input point nearest to the centroid (on the surface, unlike the
      // centroid, which a curved surface puts inside by ~h^2 kappa).
      std::size_t best = this->Order[begin];
      double bestD2 = std::numeric_limits<double>::max();
      for (std::size_t j = begin; j < end; ++j)
      {
        const std::size_t p = this->Order[j];
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          const double d = points[3 * p + a] - c[a] / count;
          d2 += d * d;
        }
        // Only a clearly closer point replaces the current one: near-ties (symmetric meshes have
        // exact ones) keep the first point in Morton order, so that rounding, e.g. after scaling the
        // input, cannot change the choice.
        if (d2 < bestD2 * (1.0 - 1e-9))
        {
          bestD2 = d2;
          best = p;
        }
      }
      if (representatives)
      {
        representatives->push_back(best);
      }
      for (int a = 0; a < 3; ++a)
      {
        out.Points.push_back(points[3 * best + a]);
        out.Normals.push_back(s[a] / len);
      }
    }
    begin = end;
  }
  if (dropped)
  {
    *dropped = droppedCount;
  }
  return out;
}

} // namespace rv
