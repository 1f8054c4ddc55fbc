// SPDX-License-Identifier: BSD-3-Clause
#include "rvCellGrid.h"
#include "rvRadixSort.h"

#include <cmath>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

namespace
{
/// The indices of the points of `sorted` (3 doubles each) within h of x, by brute force.
std::set<std::size_t> WithinRadius(const std::vector<double>& sorted, const double x[3], double h)
{
  std::set<std::size_t> within;
  for (std::size_t i = 0; i < sorted.size() / 3; ++i)
  {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
      d2 += (x[a] - sorted[3 * i + a]) * (x[a] - sorted[3 * i + a]);
    if (d2 < h * h)
      within.insert(i);
  }
  return within;
}

/// The indices of the points of `sorted` within h of x among the grid's candidates.
std::set<std::size_t> FoundByTheGrid(
  const rv::CellGrid& grid, const std::vector<double>& sorted, const double x[3], double h)
{
  std::set<std::size_t> found;
  grid.ForEachNearbyRange(x,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        double d2 = 0;
        for (int a = 0; a < 3; ++a)
          d2 += (x[a] - sorted[3 * i + a]) * (x[a] - sorted[3 * i + a]);
        if (d2 < h * h)
          found.insert(i);
      }
    });
  return found;
}
} // namespace

TEST(CellGridTest, FindsExactlyThePointsWithinTheRadius)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const std::size_t n = 3000;
  std::vector<double> pts(3 * n);
  for (double& x : pts)
    x = u(rng);
  rv::CellGrid grid;
  const double h = 0.4;
  const auto order = grid.Build(pts.data(), n, h);
  ASSERT_EQ(order.size(), n);
  std::vector<double> sorted(3 * n);
  for (std::size_t j = 0; j < n; ++j)
    for (int a = 0; a < 3; ++a)
      sorted[3 * j + a] = pts[3 * order[j] + a];
  // The permutation is a permutation.
  std::vector<std::size_t> check(order.begin(), order.end());
  std::sort(check.begin(), check.end());
  for (std::size_t j = 0; j < n; ++j)
    ASSERT_EQ(check[j], j);
  for (int q = 0; q < 200; ++q)
  {
    const double x[3] = { u(rng) * 1.2, u(rng) * 1.2, u(rng) * 1.2 };
    const std::set<std::size_t> found = FoundByTheGrid(grid, sorted, x, h);
    EXPECT_EQ(found, WithinRadius(sorted, x, h));
  }
  // Queries far away or NaN find nothing and do not crash.
  const double far[3] = { 100, 0, 0 };
  const double nan[3] = { std::nan(""), 0, 0 };
  int visits = 0;
  grid.ForEachNearbyRange(far, [&](std::size_t, std::size_t) { ++visits; });
  grid.ForEachNearbyRange(nan, [&](std::size_t, std::size_t) { ++visits; });
  EXPECT_EQ(visits, 0);
}

TEST(CellGridTest, AnExtentOfMillionsOfRadiiGetsLargerBucketsAndStillFindsEveryNeighbour)
{
  // Two clusters 1e7 radii apart (two meshes far apart in one file; lines compared at a small
  // tolerance): 2^21 buckets of half a radius per axis cannot cover the extent.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 4000;
  const double h = 0.05, shift = 1e7 * h;
  std::vector<double> pts(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      pts[3 * i + a] = u(rng) + (a == 0 && i % 2 ? shift : 0.0);
  rv::CellGrid grid;
  const std::vector<double> sorted = grid.BuildSorted(pts.data(), n, h);
  for (int q = 0; q < 200; ++q)
  {
    const double x[3] = { u(rng) + (q % 2 ? shift : 0.0), u(rng), u(rng) };
    const std::set<std::size_t> found = FoundByTheGrid(grid, sorted, x, h);
    EXPECT_EQ(found, WithinRadius(sorted, x, h)) << "query " << q;
  }
  // Non-finite coordinates are the caller's error, reported as such.
  pts[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(grid.Build(pts.data(), n, h), std::invalid_argument);
}

TEST(CellGridTest, SparseGridsFindTheirRowsThroughTheHashTable)
{
  // Clusters spread over a cube 1,500 search radii wide: the grid's y-z cross-section (~3,000^2
  // rows) exceeds 8 n + 4096, so rows are hashed instead of indexed; the ranges must still hold
  // exactly the points within the radius.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spread(-300.0, 300.0), local(-1.0, 1.0);
  const double h = 0.4;
  std::vector<double> centres, pts;
  for (int c = 0; c < 12; ++c)
  {
    const double m[3] = { spread(rng), spread(rng), spread(rng) };
    centres.insert(centres.end(), m, m + 3);
    for (int i = 0; i < 60; ++i)
      for (int a = 0; a < 3; ++a)
        pts.push_back(m[a] + local(rng));
  }
  const std::size_t n = pts.size() / 3;
  rv::CellGrid grid;
  const auto order = grid.Build(pts.data(), n, h);
  std::vector<double> sorted(3 * n);
  for (std::size_t j = 0; j < n; ++j)
    for (int a = 0; a < 3; ++a)
      sorted[3 * j + a] = pts[3 * order[j] + a];
  std::size_t total = 0;
  for (int q = 0; q < 240; ++q)
  {
    const double* m = &centres[3 * (q % 12)];
    const double x[3] = { m[0] + local(rng), m[1] + local(rng), m[2] + local(rng) };
    std::set<std::size_t> found;
    grid.ForEachNearbyPoint(sorted, x,
      [&](std::size_t j, double d2)
      {
        if (d2 < h * h)
          found.insert(j);
      });
    const std::set<std::size_t> brute = WithinRadius(sorted, x, h);
    EXPECT_EQ(found, brute);
    total += brute.size();
  }
  EXPECT_GT(total, 240u); // the queries do find points
}

TEST(CellGridTest, FindsThePointsOfAPlaneAlongTheRows)
{
  // A dense sample of the plane z = 0.05 (rows of buckets along x full of points: the binary-search
  // path of the row clipping), queried on and beside the plane.
  std::vector<double> pts;
  for (int i = 0; i < 120; ++i)
    for (int j = 0; j < 40; ++j)
      pts.insert(pts.end(), { 0.05 * i, 0.05 * j, 0.05 });
  const std::size_t n = pts.size() / 3;
  rv::CellGrid grid;
  const double radius = 0.21;
  const std::vector<double> sorted = grid.BuildSorted(pts.data(), n, radius);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-0.3, 6.3), uy(-0.3, 2.3), uz(-0.2, 0.3);
  for (int q = 0; q < 300; ++q)
  {
    const double x[3] = { ux(rng), uy(rng), uz(rng) };
    std::size_t found = 0, brute = 0;
    grid.ForEachNearbyPoint(sorted, x, [&](std::size_t, double d2) { found += d2 < radius * radius; });
    for (std::size_t i = 0; i < n; ++i)
    {
      double d2 = 0;
      for (int a = 0; a < 3; ++a)
        d2 += (x[a] - sorted[3 * i + a]) * (x[a] - sorted[3 * i + a]);
      brute += d2 < radius * radius;
    }
    EXPECT_EQ(found, brute) << x[0] << " " << x[1] << " " << x[2];
  }
}

TEST(CellGridTest, FloorMatchesStdFloor)
{
  for (double v : { 0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.999999, -2.000001, 1e-300, -1e-300, 12345.75,
         -12345.25, 4503599627370495.0, -4503599627370495.5 })
  {
    EXPECT_EQ(rv::CellGrid::Floor(v), static_cast<long long>(std::floor(v))) << v;
  }
}

TEST(RadixSortTest, SortedOrderIsTheStableSortOfTheIndices)
{
  // Keys with many ties (a few distinct values), keys differing only in high digits, and full range.
  std::mt19937_64 rng(11);
  for (const std::uint64_t mask : { std::uint64_t(0x7), std::uint64_t(0x7) << 50, ~std::uint64_t(0),
         (std::uint64_t(1) << 63) - 1 })
  {
    for (std::size_t n : { std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(5000) })
    {
      std::vector<std::uint64_t> keys(n);
      for (auto& k : keys)
      {
        k = rng() & mask;
      }
      std::vector<std::uint32_t> expected(n);
      std::iota(expected.begin(), expected.end(), 0U);
      std::stable_sort(expected.begin(), expected.end(),
        [&keys](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
      const auto order = rv::SortedOrder<std::uint32_t>(keys.data(), n);
      EXPECT_EQ(std::vector<std::uint32_t>(order.begin(), order.end()), expected)
        << std::hex << mask << " " << n;
    }
  }
  const std::vector<std::uint64_t> same(100, 42);
  const auto identity = rv::SortedOrder<std::size_t>(same.data(), same.size());
  for (std::size_t i = 0; i < identity.size(); ++i)
  {
    EXPECT_EQ(identity[i], i);
  }
}
