#include "rvSparseSolver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rv
{

namespace
{
constexpr std::size_t RowGrain = 1024;
}

std::size_t SparseSymmetricMatrix::GetMemorySize() const
{
  return this->RowStart.capacity() * sizeof(std::uint64_t) +
    this->Values.capacity() * sizeof(std::int16_t) +
    this->NarrowColumns.capacity() * sizeof(std::uint16_t) +
    this->WideColumns.capacity() * sizeof(std::uint32_t) +
    this->Diagonal.capacity() * sizeof(double) + this->Scratch.capacity() * sizeof(double) +
    (this->WindowEnd.capacity() + this->WindowOffset.capacity() + this->ColumnStart.capacity() +
      this->CoverStart.capacity()) * sizeof(std::size_t) +
    this->Narrow.capacity() + this->Cover.capacity() * sizeof(std::uint32_t);
}

void SparseSymmetricMatrix::Allocate(
  const std::vector<std::uint32_t>& counts, const std::vector<std::size_t>& reach, double maxMagnitude)
{
  const std::size_t n = counts.size();
  if (reach.size() != n || !(maxMagnitude > 0.0))
  {
    throw std::invalid_argument("rv::SparseSymmetricMatrix::Allocate: mismatched rows or bound");
  }
  this->MaximumMagnitude = maxMagnitude;
  this->RowStart.assign(n + 1, 0);
  for (std::size_t r = 0; r < n; ++r)
  {
    this->RowStart[r + 1] = this->RowStart[r] + counts[r];
  }
  this->Diagonal.assign(n, 0.0);
  this->BlockRows = 16384;
  std::size_t total = 0;
  while (true)
  {
    const std::size_t blocks = (n + this->BlockRows - 1) / this->BlockRows;
    this->WindowEnd.assign(blocks, 0);
    total = 0;
    for (std::size_t b = 0; b < blocks; ++b)
    {
      const std::size_t r0 = b * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
      std::size_t end = r1;
      for (std::size_t r = r0; r < r1; ++r)
      {
        end = std::max(end, reach[r]);
      }
      this->WindowEnd[b] = end;
      total += end - r0;
    }
    if (total <= 4 * n || this->BlockRows >= n)
    {
      break;
    }
    this->BlockRows *= 2;
  }
  const std::size_t blocks = this->WindowEnd.size();
  this->WindowOffset.assign(blocks + 1, 0);
  this->ColumnStart.assign(blocks, 0);
  this->Narrow.assign(blocks, 0);
  std::size_t narrowEntries = 0, wideEntries = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const std::size_t r0 = b * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
    this->WindowOffset[b + 1] = this->WindowOffset[b] + (this->WindowEnd[b] - r0);
    const std::size_t entries = this->RowStart[r1] - this->RowStart[r0];
    this->Narrow[b] = this->WindowEnd[b] - r0 <= std::size_t(65536) ? 1 : 0;
    std::size_t& used = this->Narrow[b] ? narrowEntries : wideEntries;
    this->ColumnStart[b] = used;
    used += entries;
  }
  this->Values.resize(this->RowStart[n]);
  this->NarrowColumns.resize(narrowEntries);
  this->WideColumns.resize(wideEntries);
  this->CoverStart.assign(blocks + 1, 0);
  this->Cover.clear();
  for (std::size_t c = 0; c < blocks; ++c)
  {
    for (std::size_t b = 0; b <= c; ++b)
    {
      if (this->WindowEnd[b] > c * this->BlockRows)
      {
        this->Cover.push_back(static_cast<std::uint32_t>(b));
      }
    }
    this->CoverStart[c + 1] = this->Cover.size();
  }
  this->Scratch.assign(total, 0.0);
}

SparseSymmetricMatrix::RowWriter SparseSymmetricMatrix::GetRowWriter(std::size_t r) const
{
  RowWriter w;
  const std::size_t b = r / this->BlockRows;
  const std::size_t r0 = b * this->BlockRows;
  const std::uint64_t e = this->RowStart[r];
  const std::size_t c = this->ColumnStart[b] + (e - this->RowStart[r0]);
  // The writer writes through its pointers: the entries are the matrix's, the view is const.
  auto* self = const_cast<SparseSymmetricMatrix*>(this);
  w.Value = self->Values.data() + e;
  if (this->Narrow[b])
  {
    w.Narrow = self->NarrowColumns.data() + c;
  }
  else
  {
    w.Wide = self->WideColumns.data() + c;
  }
  w.Origin = r0;
  w.Scale = QuantizationLevels / this->MaximumMagnitude;
  return w;
}

double SparseSymmetricMatrix::StoredValue(double a) const
{
  return Quantize(a * (QuantizationLevels / this->MaximumMagnitude)) *
    (this->MaximumMagnitude / QuantizationLevels);
}

template <typename Offset>
void SparseSymmetricMatrix::MultiplyBlock(
  std::size_t b, const Offset* columns, const double* x, double* y) const
{
  const std::size_t n = this->GetNumberOfRows();
  const std::size_t r0 = b * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
  const double step = this->MaximumMagnitude / QuantizationLevels;
  const double* xb = x + r0; // x_j = xb[j - r0]
  double* w = this->Scratch.data() + this->WindowOffset[b]; // w[j - r0], j in [r0, WindowEnd)
  std::fill(w, w + (this->WindowEnd[b] - r0), 0.0);
  const std::int16_t* v = this->Values.data();
  const std::uint64_t base = this->RowStart[r0]; // entry e's column offset: columns[e - base]
  for (std::size_t r = r0; r < r1; ++r)
  {
    // Sums in units of the fixed-point step, scaled once per row (x_r scaled once for the scatter).
    // Four partial sums (entry e to sum e mod 4) break the chain of dependent additions; the
    // unrolled main loop matters: one loop indexing s[(e - e0) & 3] made the 5e5 benchmark's
    // finest level 3.65 s instead of 2.85 s. (Fused multiply-adds in FMA clones: 10-20 % faster
    // products on one thread, none on two, where memory limits; not kept.)
    const double xr = x[r] * step;
    double s[4] = { 0.0, 0.0, 0.0, 0.0 };
    const std::uint64_t e0 = this->RowStart[r], e1 = this->RowStart[r + 1];
    std::uint64_t e = e0;
    for (; e + 4 <= e1; e += 4)
    {
      for (int q = 0; q < 4; ++q)
      {
        const std::size_t j = columns[e + q - base];
        const double a = static_cast<double>(v[e + q]);
        s[q] += a * xb[j];
        w[j] += a * xr;
      }
    }
    for (int q = 0; e < e1; ++e, ++q)
    {
      const std::size_t j = columns[e - base];
      const double a = static_cast<double>(v[e]);
      s[q] += a * xb[j];
      w[j] += a * xr;
    }
    y[r] = this->Diagonal[r] * x[r] + step * ((s[0] + s[1]) + (s[2] + s[3]));
  }
}

void SparseSymmetricMatrix::Multiply(const ExecutionContext& ctx, const double* x, double* y) const
{
  if (this->BlockRows == 0)
  {
    throw std::logic_error("rv::SparseSymmetricMatrix::Multiply before Allocate");
  }
  const std::size_t n = this->GetNumberOfRows();
  const std::size_t blocks = this->WindowEnd.size();
  // Per block: y_i = D_ii x_i + sum_j U_ij x_j for its rows, and its window w_j = sum_i U_ij x_i.
  ctx.For(0, blocks, 1,
    [&](std::size_t b0, std::size_t b1)
    {
      for (std::size_t b = b0; b < b1; ++b)
      {
        if (this->Narrow[b])
        {
          this->MultiplyBlock(b, this->NarrowColumns.data() + this->ColumnStart[b], x, y);
        }
        else
        {
          this->MultiplyBlock(b, this->WideColumns.data() + this->ColumnStart[b], x, y);
        }
      }
    });
  // Then y_j += the windows holding j, in block order.
  ctx.For(0, blocks, 1,
    [&](std::size_t c0, std::size_t c1)
    {
      for (std::size_t c = c0; c < c1; ++c)
      {
        const std::size_t r0 = c * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
        for (std::size_t k = this->CoverStart[c]; k < this->CoverStart[c + 1]; ++k)
        {
          const std::size_t b = this->Cover[k];
          const std::size_t wr0 = b * this->BlockRows;
          const double* w = this->Scratch.data() + this->WindowOffset[b];
          const std::size_t end = std::min(r1, this->WindowEnd[b]);
          for (std::size_t j = r0; j < end; ++j)
          {
            y[j] += w[j - wr0];
          }
        }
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
  // z = D^-1 r (Jacobi) with r.z in one pass, here and after every step.
  auto precondition = [&]()
  {
    return DeterministicSum(ctx, n,
      [&](std::size_t i)
      {
        z[i] = r[i] / A.Diagonal[i];
        return r[i] * z[i];
      });
  };
  double rz = precondition();
  p = z;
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
    // The updates fused with the reductions that read them (one pass instead of two; the same bits:
    // DeterministicSum calls the term once per index, in fixed blocks).
    report.Iterations = it + 1;
    rNorm = std::sqrt(DeterministicSum(ctx, n,
      [&](std::size_t i)
      {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        return r[i] * r[i];
      }));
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
    const double rzNew = precondition();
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
