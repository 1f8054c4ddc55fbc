#include "rvSparseSolver.h"

#include <cmath>

namespace rv
{

namespace
{
constexpr std::size_t RowGrain = 1024;
}

std::size_t SparseSymmetricMatrix::GetMemorySize() const
{
  return this->RowStart.capacity() * sizeof(std::uint64_t) +
    this->Columns.capacity() * sizeof(std::uint32_t) + this->Values.capacity() * sizeof(float) +
    this->Diagonal.capacity() * sizeof(double);
}

void SparseSymmetricMatrix::Multiply(const ExecutionContext& ctx, const double* x, double* y) const
{
  ctx.For(0, this->GetNumberOfRows(), RowGrain,
    [&](std::size_t r0, std::size_t r1)
    {
      for (std::size_t r = r0; r < r1; ++r)
      {
        double s = 0.0;
        for (std::uint64_t e = this->RowStart[r]; e < this->RowStart[r + 1]; ++e)
        {
          s += static_cast<double>(this->Values[e]) * x[this->Columns[e]];
        }
        y[r] = s;
      }
    });
}

ConjugateGradientReport SolveJacobiPCG(const ExecutionContext& ctx, const SparseSymmetricMatrix& A,
  const std::vector<double>& b, std::vector<double>& x, double tolerance, int maxIterations)
{
  ConjugateGradientReport report;
  const std::size_t n = A.GetNumberOfRows();
  x.assign(n, 0.0);
  const double bNorm = std::sqrt(DeterministicSum(ctx, n, [&](std::size_t i) { return b[i] * b[i]; }));
  if (bNorm == 0.0)
  {
    report.Converged = true;
    return report;
  }
  std::vector<double> r(b), z(n), p(n), q(n);
  auto precondition = [&]()
  {
    ctx.For(0, n, RowGrain,
      [&](std::size_t i0, std::size_t i1)
      {
        for (std::size_t i = i0; i < i1; ++i)
        {
          z[i] = r[i] / A.Diagonal[i];
        }
      });
  };
  precondition();
  p = z;
  double rz = DeterministicSum(ctx, n, [&](std::size_t i) { return r[i] * z[i]; });
  double rNorm = bNorm;
  double reported = 0.0;
  for (int it = 0; it < maxIterations; ++it)
  {
    if (ctx.Aborted())
    {
      report.Aborted = true;
      break;
    }
    A.Multiply(ctx, p.data(), q.data());
    const double pq = DeterministicSum(ctx, n, [&](std::size_t i) { return p[i] * q[i]; });
    if (!(pq > 0.0))
    {
      break; // breakdown: A is not positive definite on p (cannot happen for Phi + rho I, rho > 0)
    }
    const double alpha = rz / pq;
    ctx.For(0, n, RowGrain,
      [&](std::size_t i0, std::size_t i1)
      {
        for (std::size_t i = i0; i < i1; ++i)
        {
          x[i] += alpha * p[i];
          r[i] -= alpha * q[i];
        }
      });
    report.Iterations = it + 1;
    rNorm = std::sqrt(DeterministicSum(ctx, n, [&](std::size_t i) { return r[i] * r[i]; }));
    if (rNorm <= tolerance * bNorm)
    {
      report.Converged = true;
      break;
    }
    // CG residuals are not monotone: report the best reduction so far, so progress never goes back.
    if (tolerance < 1.0 && rNorm < bNorm)
    {
      const double fraction = std::log(rNorm / bNorm) / std::log(tolerance);
      if (fraction > reported)
      {
        reported = fraction;
        ctx.ReportProgress(fraction);
      }
    }
    precondition();
    const double rzNew = DeterministicSum(ctx, n, [&](std::size_t i) { return r[i] * z[i]; });
    const double beta = rzNew / rz;
    rz = rzNew;
    ctx.For(0, n, RowGrain,
      [&](std::size_t i0, std::size_t i1)
      {
        for (std::size_t i = i0; i < i1; ++i)
        {
          p[i] = z[i] + beta * p[i];
        }
      });
  }
  // Report the true residual, not the recurrence's (they drift apart in long runs).
  A.Multiply(ctx, x.data(), q.data());
  rNorm = std::sqrt(DeterministicSum(ctx, n,
    [&](std::size_t i)
    {
      const double d = b[i] - q[i];
      return d * d;
    }));
  report.RelativeResidual = rNorm / bNorm;
  return report;
}

} // namespace rv
