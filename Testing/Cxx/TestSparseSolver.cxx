#include "rvSparseSolver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

namespace
{
/// 1-D Laplacian-like SPD tridiagonal matrix (diag 2 + shift, off-diagonal -1), upper triangle stored.
rv::SparseSymmetricMatrix Tridiagonal(std::size_t n, double shift)
{
  rv::SparseSymmetricMatrix A;
  std::vector<rv::RowShape> shapes(n);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    rv::RowShaper s;
    s.Add(i + 1);
    shapes[i] = s.GetShape();
  }
  A.Allocate(shapes, 1.0); // -1 is stored exactly (the bound itself)
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i + 1 < n)
      A.GetRowWriter(i).Add(i + 1, -1.0);
    A.Diagonal[i] = 2.0 + shift;
  }
  return A;
}

/// A thread-pool-free ParallelFor that splits ranges into chunks run on std::threads.
rv::ExecutionContext Threaded(int threads)
{
  rv::ExecutionContext ctx;
  ctx.ParallelFor = [threads](std::size_t b, std::size_t e, std::size_t,
                      const rv::ExecutionContext::RangeBody& body)
  {
    std::vector<std::thread> pool;
    const std::size_t chunk = (e - b + threads - 1) / threads;
    for (int t = 0; t < threads; ++t)
    {
      const std::size_t lo = b + t * chunk, hi = std::min(e, lo + chunk);
      if (lo < hi)
        pool.emplace_back([&body, lo, hi] { body(lo, hi); });
    }
    for (auto& th : pool)
      th.join();
  };
  return ctx;
}
} // namespace

TEST(SparseSolverTest, SolvesSPDSystemToTolerance)
{
  const std::size_t n = 500;
  const rv::SparseSymmetricMatrix A = Tridiagonal(n, 0.1);
  std::vector<double> xTrue(n), b(n), x;
  for (std::size_t i = 0; i < n; ++i)
    xTrue[i] = std::sin(0.1 * i);
  rv::ExecutionContext seq;
  A.Multiply(seq, xTrue.data(), b.data());
  const auto report = rv::SolveJacobiPCG(seq, A, b, x, 1e-10, 1000);
  EXPECT_TRUE(report.Converged);
  EXPECT_LE(report.RelativeResidual, 1e-10);
  EXPECT_GT(report.Iterations, 1);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(x[i], xTrue[i], 1e-7);
}

TEST(SparseSolverTest, ResultIsIdenticalForAnyThreadCount)
{
  const std::size_t n = 20000;
  const rv::SparseSymmetricMatrix A = Tridiagonal(n, 0.01);
  std::vector<double> b(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = std::cos(0.37 * i);
  std::vector<double> x1, x3;
  const auto r1 = rv::SolveJacobiPCG(rv::ExecutionContext(), A, b, x1, 1e-9, 5000);
  const auto r3 = rv::SolveJacobiPCG(Threaded(3), A, b, x3, 1e-9, 5000);
  EXPECT_EQ(r1.Iterations, r3.Iterations);
  ASSERT_EQ(x1.size(), x3.size());
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(x1[i], x3[i]) << i;
}

TEST(SparseSolverTest, ReportsNonConvergenceAndAbort)
{
  const rv::SparseSymmetricMatrix A = Tridiagonal(2000, 0.0);
  std::vector<double> b(2000, 1.0), x;
  const auto capped = rv::SolveJacobiPCG(rv::ExecutionContext(), A, b, x, 1e-12, 5);
  EXPECT_FALSE(capped.Converged);
  EXPECT_EQ(capped.Iterations, 5);
  EXPECT_GT(capped.RelativeResidual, 1e-12);
  rv::ExecutionContext abort;
  abort.AbortRequested = [] { return true; };
  const auto aborted = rv::SolveJacobiPCG(abort, A, b, x, 1e-12, 100);
  EXPECT_TRUE(aborted.Aborted);
  EXPECT_FALSE(aborted.Converged);
}

TEST(SparseSolverTest, RowShaperPacksAscendingColumnsIntoChunksOfEight)
{
  rv::RowShaper s;
  EXPECT_EQ(s.Add(10), rv::RowShaper::OpensChunk);
  EXPECT_EQ(s.Add(11), 1u);
  EXPECT_EQ(s.Add(17), 7u); // the chunk's last column
  EXPECT_EQ(s.Add(18), rv::RowShaper::OpensChunk);
  EXPECT_EQ(s.Add(40), rv::RowShaper::OpensChunk);
  EXPECT_EQ(s.Add(41), 1u);
  const rv::RowShape shape = s.GetShape();
  EXPECT_EQ(shape.Entries, 6u);
  EXPECT_EQ(shape.Chunks, 3u);
  EXPECT_EQ(shape.LastChunk, 40u);
  EXPECT_EQ(shape.LastColumn, 41u);
}

TEST(SparseSolverTest, HalfStorageProductMatchesTheFullMatrixForAnyThreadCount)
{
  // Random symmetric entries in [-2, 2]: rows of scattered columns reaching up to 20,000 rows ahead
  // (one entry per chunk), rows of clustered columns (several per chunk, gaps within chunks), rows
  // whose chunks reach past the last row, some rows empty. The product must match the full matrix of
  // the stored (fixed-point) values, and the stored values the given ones to the documented rounding;
  // the AVX-512 rows (where the CPU has them) must give the portable rows' bits.
  const std::size_t n = 200000;
  const double bound = 2.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> farReach(1, 20000), nearReach(1, 60), count(0, 12);
  std::vector<std::vector<std::pair<std::size_t, double>>> upper(n);
  std::vector<rv::RowShape> shapes(n);
  std::size_t entries = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t m = (i % 97 == 0) ? 0 : (i % 3 == 0 ? 4 : 1) * count(rng);
    std::vector<std::size_t> columns;
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t j = i + (i % 3 == 0 ? nearReach(rng) : farReach(rng));
      if (j < n)
        columns.push_back(j);
    }
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    rv::RowShaper shaper;
    for (std::size_t j : columns)
    {
      upper[i].emplace_back(j, bound * u(rng));
      shaper.Add(j);
    }
    shapes[i] = shaper.GetShape();
    entries += columns.size();
  }
  rv::SparseSymmetricMatrix A;
  A.Allocate(shapes, bound);
  for (std::size_t i = 0; i < n; ++i)
  {
    rv::SparseSymmetricMatrix::RowWriter w = A.GetRowWriter(i);
    for (const auto& [j, v] : upper[i])
      w.Add(j, v);
    A.Diagonal[i] = 3.0 + u(rng);
  }
  EXPECT_EQ(A.GetNumberOfNonZeros(), n + 2 * entries);
  EXPECT_LT(A.GetNumberOfChunks(), entries * 3 / 4); // clustered rows share chunks
  std::vector<double> x(n), expected(n, 0.0);
  for (double& v : x)
    v = u(rng);
  double worstRounding = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    expected[i] += A.Diagonal[i] * x[i];
    for (const auto& [j, v] : upper[i])
    {
      const double a = A.StoredValue(v);
      worstRounding = std::max(worstRounding, std::abs(a - v));
      expected[i] += a * x[j];
      expected[j] += a * x[i];
    }
  }
  EXPECT_LE(worstRounding, bound / 65534.0 * (1.0 + 1e-12));
  EXPECT_GT(worstRounding, 0.5 * bound / 65534.0); // it is fixed point, not float
  EXPECT_EQ(A.StoredValue(5.0 * bound), bound);     // clamped to the bound
  // Values below ZeroCodeBound are stored as zero (assemblers may leave them out); a half step is not.
  const double zero = rv::SparseSymmetricMatrix::ZeroCodeBound(bound);
  EXPECT_EQ(A.StoredValue(zero), 0.0);
  EXPECT_EQ(A.StoredValue(-zero), 0.0);
  EXPECT_EQ(A.StoredValue(std::nextafter(zero, 0.0)), 0.0);
  EXPECT_GT(A.StoredValue(0.5 * bound / 32767.0 * (1.0 + 1e-9)), 0.0);
  std::vector<double> y1(n), y2(n), y3(n), yp(n);
  A.Multiply(rv::ExecutionContext(), x.data(), y1.data());
  A.Multiply(Threaded(2), x.data(), y2.data());
  A.Multiply(Threaded(3), x.data(), y3.data());
  rv::AllowWideMatrixProduct(false);
  A.Multiply(Threaded(2), x.data(), yp.data());
  rv::AllowWideMatrixProduct(true);
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_NEAR(y1[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << i;
    ASSERT_EQ(y1[i], y2[i]) << i;
    ASSERT_EQ(y1[i], y3[i]) << i;
    ASSERT_EQ(y1[i], yp[i]) << i;
  }
  // A product before Allocate is refused, and so is a shape outside the strict upper triangle.
  rv::SparseSymmetricMatrix unfinished;
  unfinished.Diagonal = { 1.0 };
  double one = 1.0, out = 0.0;
  EXPECT_THROW(unfinished.Multiply(rv::ExecutionContext(), &one, &out), std::logic_error);
  rv::RowShaper diagonal, beyond;
  diagonal.Add(0);
  beyond.Add(2);
  EXPECT_THROW(unfinished.Allocate({ diagonal.GetShape(), rv::RowShape() }, 1.0), std::invalid_argument);
  EXPECT_THROW(unfinished.Allocate({ beyond.GetShape(), rv::RowShape() }, 1.0), std::invalid_argument);
  EXPECT_THROW(unfinished.Allocate({ rv::RowShape() }, 0.0), std::invalid_argument);
}
