#include "rvSparseSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

namespace
{
/// 1-D Laplacian-like SPD tridiagonal matrix (diag 2 + shift, off-diagonal -1), upper triangle stored.
rv::SparseSymmetricMatrix Tridiagonal(std::size_t n, double shift)
{
  rv::SparseSymmetricMatrix A;
  std::vector<std::uint32_t> counts(n, 1);
  std::vector<std::size_t> reach(n);
  for (std::size_t i = 0; i < n; ++i)
    reach[i] = i + 2;
  counts[n - 1] = 0;
  reach[n - 1] = n;
  A.Allocate(counts, reach, 1.0); // -1 is stored exactly (the bound itself)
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

TEST(SparseSolverTest, HalfStorageProductMatchesTheFullMatrixForAnyThreadCount)
{
  // Random symmetric entries in [-2, 2] with columns reaching far ahead: up to 20,000 rows in the
  // first half (blocks with 16-bit column offsets), up to 90,000 in the second (32-bit), rows in
  // random column order, some rows empty. The product must match the full matrix of the stored
  // (fixed-point) values, and the stored values the given ones to the documented rounding.
  const std::size_t n = 200000;
  const double bound = 2.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> nearReach(1, 20000), farReach(1, 90000), count(0, 12);
  std::vector<std::vector<std::pair<std::size_t, double>>> upper(n);
  std::vector<std::uint32_t> counts(n, 0);
  std::vector<std::size_t> reach(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t m = (i % 97 == 0) ? 0 : count(rng);
    reach[i] = i + 1;
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t j = i + (i < n / 2 ? nearReach(rng) : farReach(rng));
      if (j < n)
      {
        upper[i].emplace_back(j, bound * u(rng));
        reach[i] = std::max(reach[i], j + 1);
      }
    }
    counts[i] = static_cast<std::uint32_t>(upper[i].size());
  }
  rv::SparseSymmetricMatrix A;
  A.Allocate(counts, reach, bound);
  std::size_t entries = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    rv::SparseSymmetricMatrix::RowWriter w = A.GetRowWriter(i);
    for (const auto& [j, v] : upper[i])
      w.Add(j, v);
    entries += upper[i].size();
    A.Diagonal[i] = 3.0 + u(rng);
  }
  EXPECT_EQ(A.GetNumberOfNonZeros(), n + 2 * entries);
  EXPECT_GT(A.GetNumberOfWideEntries(), entries / 4); // both kinds of blocks are exercised
  EXPECT_LT(A.GetNumberOfWideEntries(), 3 * entries / 4);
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
  std::vector<double> y1(n), y2(n), y3(n);
  A.Multiply(rv::ExecutionContext(), x.data(), y1.data());
  A.Multiply(Threaded(2), x.data(), y2.data());
  A.Multiply(Threaded(3), x.data(), y3.data());
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_NEAR(y1[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << i;
    ASSERT_EQ(y1[i], y2[i]) << i;
    ASSERT_EQ(y1[i], y3[i]) << i;
  }
  // A product before Allocate is refused, and so is a structure that does not match.
  rv::SparseSymmetricMatrix unfinished;
  unfinished.Diagonal = { 1.0 };
  double one = 1.0, out = 0.0;
  EXPECT_THROW(unfinished.Multiply(rv::ExecutionContext(), &one, &out), std::logic_error);
  EXPECT_THROW(unfinished.Allocate({ 0, 0 }, { 1 }, 1.0), std::invalid_argument);
  EXPECT_THROW(unfinished.Allocate({ 0 }, { 1 }, 0.0), std::invalid_argument);
}
