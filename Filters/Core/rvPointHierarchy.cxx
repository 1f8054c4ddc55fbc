// SPDX-License-Identifier: BSD-3-Clause
#include "rvPointHierarchy.h"

#include "rvCellGrid.h"
#include "rvRadixSort.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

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

/// Cell coordinate at PointOctree::MaxDepth of a coordinate value (scale: cells per unit), clamped
/// to the cube.
std::uint64_t FinestCell(double x, double origin, double scale)
{
  const double f = (x - origin) * scale;
  const auto maxCell = (std::uint64_t(1) << PointOctree::MaxDepth) - 1;
  return f <= 0.0 ? 0 : std::min(static_cast<std::uint64_t>(f), maxCell);
}

/// The occupied cells of one depth: Morton key and point range [Begin[c], Begin[c + 1]) in sorted
/// order, with an open-addressing table from key to cell.
class LevelCells
{
public:
  LevelCells(const BigVector<std::uint64_t>& codes, int shift)
  {
    for (std::size_t j = 0; j < codes.size(); ++j)
    {
      if (j == 0 || (codes[j] >> shift) != (codes[j - 1] >> shift))
      {
        this->Keys.push_back(codes[j] >> shift);
        this->Begin.push_back(j);
      }
    }
    this->Begin.push_back(codes.size());
    std::size_t size = 16;
    while (size < 2 * this->Keys.size())
    {
      size *= 2;
    }
    this->Mask = size - 1;
    this->Table.assign(size, Empty);
    for (std::size_t c = 0; c < this->Keys.size(); ++c)
    {
      std::size_t h = Hash(this->Keys[c]) & this->Mask;
      while (this->Table[h] != Empty)
      {
        h = (h + 1) & this->Mask;
      }
      this->Table[h] = c;
    }
  }
  std::size_t Size() const { return this->Keys.size(); }
  /// Cell of a key, or Empty.
  std::size_t Find(std::uint64_t key) const
  {
    std::size_t h = Hash(key) & this->Mask;
    while (this->Table[h] != Empty && this->Keys[this->Table[h]] != key)
    {
      h = (h + 1) & this->Mask;
    }
    return this->Table[h];
  }
  static constexpr std::size_t Empty = ~std::size_t(0);
  std::vector<std::uint64_t> Keys;
  std::vector<std::size_t> Begin;

private:
  static std::size_t Hash(std::uint64_t key) { return static_cast<std::size_t>(MixBits(key)); }
  std::vector<std::size_t> Table;
  std::size_t Mask = 0;
};

/// Cell coordinate at `depth` of a coordinate value, as PointOctree's codes compute it (clamped).
long long CellCoordinate(double x, double origin, double scale, int depth)
{
  return static_cast<long long>(FinestCell(x, origin, scale) >> (PointOctree::MaxDepth - depth));
}

/**
 * The quadric placement of PointOctree::PlaceOnQuadrics (see the header) around centroid c with frame
 * normal n, `sorted` the points in Morton order, `cells` the occupied cells of depth cellDepth (their
 * ranges index `sorted`): on success writes the centre and its normal and returns true.
 */
bool FitQuadric(const double* sorted, const LevelCells& cells,
  const BoundingCube& cube, int cellDepth, const double c[3], const double n[3], double R,
  std::size_t stride, double minWeight, double centre[3], double normal[3])
{
  // Tangent frame (u, v, n).
  double u[3];
  if (std::fabs(n[0]) < 0.6)
  {
    u[0] = 0.0;
    u[1] = n[2];
    u[2] = -n[1];
  }
  else
  {
    u[0] = -n[2];
    u[1] = 0.0;
    u[2] = n[0];
  }
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u)
  {
    x /= ul;
  }
  const double v[3] = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0] };

  const double scale = std::ldexp(1.0, PointOctree::MaxDepth) / cube.Edge;
  const double w = cube.CellSize(cellDepth);
  long long lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = CellCoordinate(c[a] - R, cube.Origin[a], scale, cellDepth);
    hi[a] = CellCoordinate(c[a] + R, cube.Origin[a], scale, cellDepth);
  }
  const double R2 = R * R;
  const double inverseR = 1.0 / R;
  const double inverseR2 = 1.0 / R2;
  // Weighted moments sum w x^i y^j (i + j <= 4) and sum w z x^i y^j (i + j <= 2), x and y scaled
  // by 1 / R: the normal equations of the basis (1, x, y, x^2, x y, y^2) are made of them.
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0;
  double m40 = 0, m31 = 0, m22 = 0, m13 = 0, m04 = 0;
  double z00 = 0, z10 = 0, z01 = 0, z20 = 0, z11 = 0, z02 = 0;
  for (long long k = lo[2]; k <= hi[2]; ++k)
  {
    const double bz = cube.Origin[2] + static_cast<double>(k) * w;
    const double gz = std::max(0.0, std::max(bz - c[2], c[2] - (bz + w)));
    for (long long j = lo[1]; j <= hi[1]; ++j)
    {
      const double by = cube.Origin[1] + static_cast<double>(j) * w;
      const double gy = std::max(0.0, std::max(by - c[1], c[1] - (by + w)));
      for (long long i = lo[0]; i <= hi[0]; ++i)
      {
        // Skip cells whose box does not meet the sphere.
        const double bx = cube.Origin[0] + static_cast<double>(i) * w;
        const double gx = std::max(0.0, std::max(bx - c[0], c[0] - (bx + w)));
        if (gx * gx + gy * gy + gz * gz > R2)
        {
          continue;
        }
        const std::uint64_t key = Spread3(static_cast<std::uint64_t>(i)) |
          (Spread3(static_cast<std::uint64_t>(j)) << 1) | (Spread3(static_cast<std::uint64_t>(k)) << 2);
        const std::size_t cell = cells.Find(key);
        if (cell == LevelCells::Empty)
        {
          continue;
        }
        // Every stride-th point in Morton order (stride 1 but on coarse levels).
        const std::size_t first = (cells.Begin[cell] + stride - 1) / stride * stride;
        for (std::size_t q = first; q < cells.Begin[cell + 1]; q += stride)
        {
          const double* y = sorted + 3 * q;
          const double d0 = y[0] - c[0], d1 = y[1] - c[1], d2 = y[2] - c[2];
          const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
          if (!(r2 < R2))
          {
            continue;
          }
          const double x = (d0 * u[0] + d1 * u[1] + d2 * u[2]) * inverseR;
          const double yy = (d0 * v[0] + d1 * v[1] + d2 * v[2]) * inverseR;
          const double z = d0 * n[0] + d1 * n[1] + d2 * n[2];
          const double t = 1.0 - r2 * inverseR2;
          const double wt = t * t;
          const double wx = wt * x, wy = wt * yy;
          const double wxx = wx * x, wxy = wx * yy, wyy = wy * yy;
          m00 += wt;
          m10 += wx;
          m01 += wy;
          m20 += wxx;
          m11 += wxy;
          m02 += wyy;
          m30 += wxx * x;
          m21 += wxx * yy;
          m12 += wxy * yy;
          m03 += wyy * yy;
          m40 += wxx * x * x;
          m31 += wxx * x * yy;
          m22 += wxx * yy * yy;
          m13 += wxy * yy * yy;
          m04 += wyy * yy * yy;
          z00 += wt * z;
          z10 += wx * z;
          z01 += wy * z;
          z20 += wxx * z;
          z11 += wxy * z;
          z02 += wyy * z;
        }
      }
    }
  }
  // A continuous measure of the points in reach, so that rounding (e.g. after scaling the input)
  // cannot flip the decision for a point at distance R.
  if (!(m00 * static_cast<double>(stride) >= minWeight))
  {
    return false;
  }
  Eigen::Matrix<double, 6, 6> M;
  M << m00, m10, m01, m20, m11, m02, //
    m10, m20, m11, m30, m21, m12,    //
    m01, m11, m02, m21, m12, m03,    //
    m20, m30, m21, m40, m31, m22,    //
    m11, m21, m12, m31, m22, m13,    //
    m02, m12, m03, m22, m13, m04;
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << z00, z10, z01, z20, z11, z02;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
  const auto D = ldlt.vectorD();
  // Collinear or clustered points: the quadric is not determined.
  if (ldlt.info() != Eigen::Success || !(D.minCoeff() > 1e-8 * D.maxCoeff()))
  {
    return false;
  }
  const Eigen::Matrix<double, 6, 1> q = ldlt.solve(rhs);
  const double height = q[0];
  const double m[3] = { n[0] - q[1] * inverseR * u[0] - q[2] * inverseR * v[0],
    n[1] - q[1] * inverseR * u[1] - q[2] * inverseR * v[1],
    n[2] - q[1] * inverseR * u[2] - q[2] * inverseR * v[2] };
  const double ml = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  // |n - b u - c v| = sqrt(1 + slope^2): a tilt of at most 60 degrees is ml <= 2.
  if (!std::isfinite(height) || !(std::fabs(height) <= 0.5 * R) || !(ml <= 2.0))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = c[a] + height * n[a];
    normal[a] = m[a] / ml;
  }
  return true;
}
} // namespace

PointOctree::PointOctree(const double* points, std::size_t n, const BoundingCube& cube)
  : Cube(cube)
{
  const double scale = cube.Edge > 0.0 ? std::ldexp(1.0, MaxDepth) / cube.Edge : 0.0;
  BigVector<std::uint64_t> codes(n);
  for (std::size_t p = 0; p < n; ++p)
  {
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = FinestCell(points[3 * p + a], cube.Origin[a], scale);
    }
    codes[p] = Spread3(c[0]) | (Spread3(c[1]) << 1) | (Spread3(c[2]) << 2);
  }
  this->Order = SortedOrder<std::uint32_t>(codes.data(), n);
  this->Codes.resize(n);
  this->SortedPoints.resize(3 * n);
  for (std::size_t j = 0; j < n; ++j)
  {
    this->Codes[j] = codes[this->Order[j]];
    for (int a = 0; a < 3; ++a)
    {
      this->SortedPoints[3 * j + a] = points[3 * this->Order[j] + a];
    }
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

ClusteredLevel PointOctree::Cluster(const double* normals, int depth) const
{
  ClusteredLevel out;
  const int shift = 3 * (MaxDepth - depth);
  const std::size_t n = this->Codes.size();
  // Sized once: growing by doubling copies and first-touches each array about twice.
  const std::size_t cells = this->CountOccupiedCells(depth);
  out.NearestPoint.reserve(cells);
  out.Fitted.reserve(cells);
  out.Centers.Points.reserve(3 * cells);
  out.Centers.Normals.reserve(3 * cells);
  out.Centroids.reserve(3 * cells);
  std::size_t begin = 0;
  while (begin < n)
  {
    const std::uint64_t key = this->Codes[begin] >> shift;
    std::size_t end = begin + 1;
    while (end < n && (this->Codes[end] >> shift) == key)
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
        c[a] += this->SortedPoints[3 * j + a];
        s[a] += normals[3 * p + a];
      }
    }
    const double count = static_cast<double>(end - begin);
    const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (len < 0.1 * count)
    {
      ++out.Dropped;
      begin = end;
      continue;
    }
    for (double& x : c)
    {
      x /= count;
    }
    // The cell's input point nearest to the centroid. Only a clearly closer point replaces the
    // current one: near-ties (symmetric meshes have exact ones) keep the first point in Morton
    // order, so that rounding, e.g. after scaling the input, cannot change the choice.
    std::size_t best = begin; // in sorted order
    double bestD2 = std::numeric_limits<double>::max();
    for (std::size_t j = begin; j < end; ++j)
    {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = this->SortedPoints[3 * j + a] - c[a];
        d2 += d * d;
      }
      if (d2 < bestD2 * (1.0 - 1e-9))
      {
        bestD2 = d2;
        best = j;
      }
    }
    out.NearestPoint.push_back(this->Order[best]);
    out.Fitted.push_back(0);
    for (int a = 0; a < 3; ++a)
    {
      out.Centers.Points.push_back(this->SortedPoints[3 * best + a]);
      out.Centers.Normals.push_back(s[a] / len);
      out.Centroids.push_back(c[a]);
    }
    begin = end;
  }
  return out;
}

void PointOctree::PlaceOnQuadrics(int depth, const ClusterOptions& options,
  ClusteredLevel& level, const ExecutionContext& ctx) const
{
  const std::size_t numCenters = level.Centers.Size();
  if (numCenters == 0 || depth < 1 || !(options.FitRadius > 0.0) || !(this->Cube.Edge > 0.0) ||
    level.Centroids.size() != 3 * numCenters)
  {
    return;
  }
  // Points in reach are found through the cells one depth coarser (edge 2 w): a ball of radius
  // 1.5 w meets at most 3 of them per axis, each a contiguous run of points, so a centre looks up
  // ~15 cells instead of ~40 of its own depth (the lookups, cache misses, dominated the cost).
  const int lookupDepth = depth - 1;
  const LevelCells cells(this->Codes, 3 * (MaxDepth - lookupDepth));
  const double R = options.FitRadius * this->Cube.CellSize(depth);
  // Coarse levels reach ~10^5 points per centre: a regular subsample of about 4096 in reach
  // determines the quadric as well (a ball of radius 1.5 cell edges holds ~7 cells' points).
  const double perCell = static_cast<double>(this->Codes.size()) / static_cast<double>(numCenters);
  const double inReach = 7.0 * perCell * (options.FitRadius / 1.5) * (options.FitRadius / 1.5);
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(inReach / 4096.0));
  // Coarse levels have few centres, each with many points in reach: one centre per job there.
  ctx.For(0, numCenters, numCenters < 8192 ? 1 : 256,
    [&](std::size_t c0, std::size_t c1)
    {
      for (std::size_t i = c0; i < c1; ++i)
      {
        double* centre = &level.Centers.Points[3 * i];
        double* normal = &level.Centers.Normals[3 * i];
        const double sumNormal[3] = { normal[0], normal[1], normal[2] };
        level.Fitted[i] = FitQuadric(this->SortedPoints.data(), cells, this->Cube, lookupDepth,
                            &level.Centroids[3 * i], sumNormal, R, stride, options.MinimumFitWeight, centre, normal)
          ? 1
          : 0;
      }
    });
}

} // namespace rv
