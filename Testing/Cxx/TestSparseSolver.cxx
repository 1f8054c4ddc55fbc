// SPDX-License-Identifier: BSD-3-Clause
#include "rvSparseSolver.h"
#include "rvWendland.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

namespace
{
/// 1-D Laplacian-like SPD tridiagonal matrix (diag 2 + shift, off-diagonal -1), upper triangle stored.
rv::QuantizedSymmetricMatrix Tridiagonal(std::size_t n, double shift)
{
  rv::QuantizedSymmetricMatrix A;
  // -1 is stored exactly (the bound itself)
  A.Assemble(rv::ExecutionContext(), n, 1.0,
    [n](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
    {
      for (std::size_t i = r0; i < r1; ++i)
      {
        w.BeginRow(i);
        if (i + 1 < n)
          w.Add(i + 1, -1.0);
      }
    });
  for (std::size_t i = 0; i < n; ++i)
    A.Diagonal[i] = 2.0 + shift;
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
  const rv::QuantizedSymmetricMatrix A = Tridiagonal(n, 0.1);
  std::vector<double> xTrue(n), b(n), x;
  for (std::size_t i = 0; i < n; ++i)
    xTrue[i] = std::sin(0.1 * i);
  rv::ExecutionContext seq;
  A.Multiply(seq, xTrue.data(), b.data());
  const auto report = rv::SolveDiagonalPCG(seq, A, b, x, 1e-10, 1000);
  EXPECT_TRUE(report.Converged);
  EXPECT_LE(report.RelativeResidual, 1e-10);
  EXPECT_GT(report.Iterations, 1);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(x[i], xTrue[i], 1e-7);
}

TEST(SparseSolverTest, ResultIsIdenticalForAnyThreadCount)
{
  const std::size_t n = 20000;
  const rv::QuantizedSymmetricMatrix A = Tridiagonal(n, 0.01);
  std::vector<double> b(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = std::cos(0.37 * i);
  std::vector<double> x1, x3;
  const auto r1 = rv::SolveDiagonalPCG(rv::ExecutionContext(), A, b, x1, 1e-9, 5000);
  const auto r3 = rv::SolveDiagonalPCG(Threaded(3), A, b, x3, 1e-9, 5000);
  EXPECT_EQ(r1.Iterations, r3.Iterations);
  ASSERT_EQ(x1.size(), x3.size());
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(x1[i], x3[i]) << i;
}

TEST(SparseSolverTest, RowSumPreconditionerSolvesKernelSystemsOfVaryingDensity)
{
  // Phi + rho I of Wendland kernels on 1-D centres whose spacing grows 30-fold along the line (a
  // constant diagonal, as the fit's matrices have): the row sums run from ~1.5 to ~20. Whether the
  // row sums take fewer iterations than Jacobi depends on the spectrum (here 96 against 81; the
  // 2e6-vertex benchmark's finest level 60 against 88, the scans' within +-10 %): what holds for any
  // SPD system is the solution.
  const std::size_t n = 3000;
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    c[i] = t + 14.5 * t * t; // spacing (1 + 29 t) / (n - 1)
  }
  const double sigma = 40.0 / static_cast<double>(n - 1), rho = 0.1;
  rv::QuantizedSymmetricMatrix A;
  A.Assemble(rv::ExecutionContext(), n, 1.0,
    [&](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
    {
      for (std::size_t i = r0; i < r1; ++i)
      {
        w.BeginRow(i);
        for (std::size_t j = i + 1; j < n && c[j] - c[i] < sigma; ++j)
          w.Add(j, rv::WendlandC4::Value((c[j] - c[i]) / sigma));
      }
    });
  std::fill(A.Diagonal.begin(), A.Diagonal.end(), 1.0 + rho);
  std::vector<double> b(n), ones(n, 1.0), sums(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = std::sin(3.0 * c[i]) + 0.1 * std::cos(977.0 * c[i]);
  A.Multiply(rv::ExecutionContext(), ones.data(), sums.data());
  EXPECT_LT(*std::min_element(sums.begin(), sums.end()), 5.0);
  EXPECT_GT(*std::max_element(sums.begin(), sums.end()), 15.0);

  std::vector<double> xJacobi, xRowSums;
  const auto jacobi = rv::SolveDiagonalPCG(rv::ExecutionContext(), A, b, xJacobi, 1e-8, 5000);
  const auto rowSums = rv::SolveDiagonalPCG(rv::ExecutionContext(), A, b, xRowSums, 1e-8, 5000,
    rv::DiagonalPreconditioner::RowSums);
  std::printf("kernel system, %zu rows: Jacobi %d iterations, row sums %d\n", n, jacobi.Iterations,
    rowSums.Iterations);
  ASSERT_TRUE(jacobi.Converged);
  ASSERT_TRUE(rowSums.Converged);
  EXPECT_LE(rowSums.RelativeResidual, 1e-8);
  double scale = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    scale = std::max(scale, std::abs(xJacobi[i]));
    difference = std::max(difference, std::abs(xJacobi[i] - xRowSums[i]));
  }
  EXPECT_LT(difference, 1e-5 * scale);
}

TEST(SparseSolverTest, ReportsNonConvergenceAndAbort)
{
  const rv::QuantizedSymmetricMatrix A = Tridiagonal(2000, 0.0);
  std::vector<double> b(2000, 1.0), x;
  const auto capped = rv::SolveDiagonalPCG(rv::ExecutionContext(), A, b, x, 1e-12, 5);
  EXPECT_FALSE(capped.Converged);
  EXPECT_EQ(capped.Iterations, 5);
  EXPECT_GT(capped.RelativeResidual, 1e-12);
  rv::ExecutionContext abort;
  abort.AbortRequested = [] { return true; };
  const auto aborted = rv::SolveDiagonalPCG(abort, A, b, x, 1e-12, 100);
  EXPECT_TRUE(aborted.Aborted);
  EXPECT_FALSE(aborted.Converged);
}

TEST(SparseSolverTest, RowsArePackedIntoChunksOfEightColumns)
{
  // Row 0: columns 10, 11, 17 share a chunk (17 is its last column), 18 opens one, 40 and 41 a third.
  rv::QuantizedSymmetricMatrix A;
  A.Assemble(rv::ExecutionContext(), 50, 1.0,
    [](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
    {
      for (std::size_t r = r0; r < r1; ++r)
      {
        w.BeginRow(r);
        if (r == 0)
          for (std::size_t j : { 10, 11, 17, 18, 40, 41 })
            w.Add(j, 0.5);
      }
    });
  EXPECT_EQ(A.GetNumberOfChunks(), 3u);
  EXPECT_EQ(A.GetNumberOfNonZeros(), 50u + 12u);
  // Columns out of order, on or before the diagonal, or past the last row are refused, and so are
  // rows skipped or begun twice.
  for (const int bad : { 0, 3, 50, -1, -2 })
  {
    rv::QuantizedSymmetricMatrix B;
    EXPECT_THROW(B.Assemble(rv::ExecutionContext(), 50, 1.0,
                   [bad](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
                   {
                     for (std::size_t r = r0; r < r1; ++r)
                     {
                       if (bad == -1 && r == 7)
                         continue; // skipped
                       w.BeginRow(r);
                       if (bad == -2 && r == 7)
                         w.BeginRow(r); // twice
                       if (r == 3 && bad >= 0)
                       {
                         w.Add(5, 1.0);
                         w.Add(bad == 3 ? 4 : static_cast<std::size_t>(bad), 1.0);
                       }
                     }
                   }),
      std::invalid_argument)
      << bad;
  }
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
  std::vector<double> diagonal(n);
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
    for (std::size_t j : columns)
      upper[i].emplace_back(j, bound * u(rng));
    entries += columns.size();
    diagonal[i] = 3.0 + u(rng);
  }
  rv::QuantizedSymmetricMatrix A;
  A.Assemble(Threaded(3), n, bound,
    [&](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
    {
      for (std::size_t i = r0; i < r1; ++i)
      {
        w.BeginRow(i);
        for (const auto& [j, v] : upper[i])
          w.Add(j, v);
      }
    });
  A.Diagonal = diagonal;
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
  const double zero = rv::QuantizedSymmetricMatrix::ZeroCodeBound(bound);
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
  // A product before Assemble is refused, and so is a bound that is not positive.
  rv::QuantizedSymmetricMatrix unfinished;
  unfinished.Diagonal = { 1.0 };
  double one = 1.0, out = 0.0;
  EXPECT_THROW(unfinished.Multiply(rv::ExecutionContext(), &one, &out), std::logic_error);
  EXPECT_THROW(unfinished.Assemble(rv::ExecutionContext(), 1, 0.0,
                 [](std::size_t, std::size_t, rv::QuantizedSymmetricMatrix::RowWriter&) {}),
    std::invalid_argument);
}
