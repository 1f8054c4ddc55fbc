// SPDX-License-Identifier: BSD-3-Clause
#include "rvSparseSolver.h"

#include "rvPlatform.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#ifdef RV_HAVE_WIDE_KERNELS
#include <immintrin.h>
#endif

namespace rv
{

namespace
{
constexpr std::size_t RowGrain = 1024;

/// What the row kernel reads of a matrix.
struct RowsView
{
  const std::uint32_t* ChunkStart; ///< per row of the storage block
  const std::int16_t* Values;
  const std::uint32_t* ChunkColumn;
  const double* Diagonal;
  double Step; ///< M / QuantizationLevels
};

constexpr int Lanes = static_cast<int>(QuantizedSymmetricMatrix::ChunkColumns);

/// The eight partial sums of a row added in a fixed order (the same in every version).
inline double SumLanes(const double* s)
{
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

/**
 * Rows [r0, r1) of one storage block (r0 its first row): y_r = D_r x_r + step sum_chunks sum_t
 * a_t x_{c+t}, and the window w[c + t - r0] += a_t x_r step. Position t of a chunk goes to partial sum t; a chunk reaching past
 * the last row (column r0 + limit) takes only its columns before it. Portable version (cloned per
 * instruction set; the same bits in all of them: no contraction).
 */
RV_CLONES void MultiplyRowsPortable(
  const RowsView& m, std::size_t r0, std::size_t r1, std::size_t limit, const double* x, double* w,
  double* y)
{
  const double* xb = x + r0; // x_j = xb[j - r0]
  for (std::size_t r = r0; r < r1; ++r)
  {
    const double xr = x[r] * m.Step;
    double s[Lanes] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    for (std::uint32_t q = m.ChunkStart[r - r0]; q < m.ChunkStart[r - r0 + 1]; ++q)
    {
      const std::size_t c = m.ChunkColumn[q];
      const std::int16_t* a = m.Values + Lanes * q;
      const double* xj = xb + c;
      double* wj = w + c;
      const std::size_t lanes = std::min<std::size_t>(Lanes, limit - c);
      for (int l = 0; l < Lanes; ++l)
      {
        if (static_cast<std::size_t>(l) < lanes) // fixed lane indices keep the sums in registers
        {
          const double v = static_cast<double>(a[l]);
          s[l] += v * xj[l];
          wj[l] += v * xr;
        }
      }
    }
    y[r] = m.Diagonal[r] * x[r] + m.Step * SumLanes(s);
  }
}

#ifdef RV_HAVE_WIDE_KERNELS
/// The same rows with AVX-512, a chunk per step (masked only where it reaches past the last row):
/// the portable version's bits.
RV_WIDE_TARGET("avx512f") void MultiplyRowsWide(const RowsView& m, std::size_t r0,
  std::size_t r1, std::size_t limit, const double* x, double* w, double* y)
{
  const double* xb = x + r0;
  for (std::size_t r = r0; r < r1; ++r)
  {
    const __m512d xr = _mm512_set1_pd(x[r] * m.Step);
    __m512d s = _mm512_setzero_pd();
    for (std::uint32_t q = m.ChunkStart[r - r0]; q < m.ChunkStart[r - r0 + 1]; ++q)
    {
      const std::size_t c = m.ChunkColumn[q];
      const __m512d v = _mm512_cvtepi32_pd(_mm256_cvtepi16_epi32(
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(m.Values + Lanes * q))));
      const double* xj = xb + c;
      double* wj = w + c;
      if (c + Lanes <= limit)
      {
        s = _mm512_add_pd(s, _mm512_mul_pd(v, _mm512_loadu_pd(xj)));
        _mm512_storeu_pd(wj, _mm512_add_pd(_mm512_loadu_pd(wj), _mm512_mul_pd(v, xr)));
      }
      else
      {
        // Lanes past the last row: v * 0 = +-0 added to a sum leaves it as it is (sums are never -0).
        const __mmask8 k = static_cast<__mmask8>((1u << (limit - c)) - 1u);
        s = _mm512_add_pd(s, _mm512_mul_pd(v, _mm512_maskz_loadu_pd(k, xj)));
        _mm512_mask_storeu_pd(
          wj, k, _mm512_add_pd(_mm512_maskz_loadu_pd(k, wj), _mm512_mul_pd(v, xr)));
      }
    }
    alignas(64) double lanes[Lanes];
    _mm512_store_pd(lanes, s);
    y[r] = m.Diagonal[r] * x[r] + m.Step * SumLanes(lanes);
  }
}

bool CPUHasWideProduct()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
}
#endif

std::atomic<bool> WideProductAllowed{ WideKernelsEnabled() };

void MultiplyRows(const RowsView& m, std::size_t r0, std::size_t r1, std::size_t limit,
  const double* x, double* w, double* y)
{
#ifdef RV_HAVE_WIDE_KERNELS
  static const bool wide = CPUHasWideProduct();
  if (wide && WideProductAllowed.load(std::memory_order_relaxed))
  {
    MultiplyRowsWide(m, r0, r1, limit, x, w, y);
    return;
  }
#endif
  MultiplyRowsPortable(m, r0, r1, limit, x, w, y);
}
} // namespace

void AllowWideMatrixProduct(bool allow)
{
  WideProductAllowed.store(allow, std::memory_order_relaxed);
}

std::size_t QuantizedSymmetricMatrix::GetNumberOfChunks() const
{
  std::size_t chunks = 0;
  for (const RowBlock& block : this->Blocks)
  {
    chunks += block.Chunks;
  }
  return chunks;
}

std::size_t QuantizedSymmetricMatrix::GetMemorySize() const
{
  const std::size_t bytes = this->Blocks.capacity() * sizeof(RowBlock) +
    (this->Storage ? this->Storage->GetMemorySize() : 0);
  return bytes + this->Diagonal.capacity() * sizeof(double) +
    this->Scratch.capacity() * sizeof(double) +
    (this->WindowEnd.capacity() + this->WindowOffset.capacity() + this->CoverStart.capacity()) *
    sizeof(std::size_t) +
    this->Cover.capacity() * sizeof(std::uint32_t);
}

void QuantizedSymmetricMatrix::RowWriter::Grow()
{
  // Called only to open a chunk, so no pointer into the values survives it.
  const std::size_t chunks = std::max<std::size_t>(1024, 2 * this->Columns->size());
  this->Columns->resize(chunks);
  this->Values->resize(ChunkColumns * chunks);
}

void QuantizedSymmetricMatrix::Assemble(const ExecutionContext& ctx, std::size_t n,
  double maxMagnitude, const std::function<void(std::size_t r0, std::size_t r1, RowWriter& w)>& fill)
{
  if (!(maxMagnitude > 0.0) || n >= (std::size_t(1) << 32))
  {
    throw std::invalid_argument("rv::QuantizedSymmetricMatrix::Assemble: bad bound or too many rows");
  }
  this->MaximumMagnitude = maxMagnitude;
  const std::size_t storageBlocks = (n + StorageRows - 1) / StorageRows;
  this->Blocks.assign(storageBlocks, RowBlock());
  this->Storage = std::make_unique<HugePageArena>();
  std::atomic<bool> bad{ false };
  ctx.For(0, storageBlocks, 1,
    [&](std::size_t b0, std::size_t b1)
    {
      // Reused across this range's blocks, then copied to exact size (no growth slack is kept).
      std::vector<std::int16_t> values;
      std::vector<std::uint32_t> columns;
      for (std::size_t sb = b0; sb < b1; ++sb)
      {
        RowBlock& block = this->Blocks[sb];
        const std::size_t r0 = sb * StorageRows, r1 = std::min(n, r0 + StorageRows);
        block.ChunkStart = static_cast<std::uint32_t*>(
          this->Storage->Allocate((r1 - r0 + 1) * sizeof(std::uint32_t)));
        std::fill(block.ChunkStart, block.ChunkStart + (r1 - r0 + 1), 0u);
        RowWriter w;
        w.Values = &values;
        w.Columns = &columns;
        w.ChunkStart = block.ChunkStart;
        w.Origin = r0;
        w.Next = r0;
        w.End = r1;
        w.Rows = n;
        w.Scale = QuantizationLevels / maxMagnitude;
        fill(r0, r1, w);
        if (w.Bad || w.Next != r1 || w.Chunks >= (std::size_t(1) << 32))
        {
          bad = true;
          continue;
        }
        block.ChunkStart[r1 - r0] = static_cast<std::uint32_t>(w.Chunks);
        std::size_t end = r1; // the furthest its chunks reach (at most the last row)
        for (std::size_t q = 0; q < w.Chunks; ++q)
        {
          end = std::max(end, std::min(n, r0 + columns[q] + ChunkColumns));
        }
        block.Entries = w.Entries;
        block.Chunks = w.Chunks;
        block.Values = static_cast<std::int16_t*>(
          this->Storage->Allocate(ChunkColumns * w.Chunks * sizeof(std::int16_t)));
        block.ChunkColumn =
          static_cast<std::uint32_t*>(this->Storage->Allocate(w.Chunks * sizeof(std::uint32_t)));
        std::copy(values.begin(), values.begin() + ChunkColumns * w.Chunks, block.Values);
        std::copy(columns.begin(), columns.begin() + w.Chunks, block.ChunkColumn);
        block.End = end;
      }
    });
  if (bad)
  {
    *this = QuantizedSymmetricMatrix();
    throw std::invalid_argument(
      "rv::QuantizedSymmetricMatrix::Assemble: a row missing or out of order, or its columns not "
      "ascending within (row, n)");
  }
  this->Entries = 0;
  for (const RowBlock& block : this->Blocks)
  {
    this->Entries += block.Entries;
  }
  this->Diagonal.assign(n, 0.0);
  // Product blocks: whole storage blocks, 16,384 rows, doubled until the windows total at most 4 n.
  this->BlockRows = 8 * StorageRows;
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
      for (std::size_t sb = r0 / StorageRows; sb * StorageRows < r1; ++sb)
      {
        end = std::max(end, this->Blocks[sb].End);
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
  for (std::size_t b = 0; b < blocks; ++b)
  {
    this->WindowOffset[b + 1] = this->WindowOffset[b] + (this->WindowEnd[b] - b * this->BlockRows);
  }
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

double QuantizedSymmetricMatrix::StoredValue(double a) const
{
  return Quantize(a * (QuantizationLevels / this->MaximumMagnitude)) *
    (this->MaximumMagnitude / QuantizationLevels);
}

void QuantizedSymmetricMatrix::Multiply(const ExecutionContext& ctx, const double* x, double* y) const
{
  if (this->BlockRows == 0)
  {
    throw std::logic_error("rv::QuantizedSymmetricMatrix::Multiply before Assemble");
  }
  const std::size_t n = this->GetNumberOfRows();
  const std::size_t blocks = this->WindowEnd.size();
  const double step = this->MaximumMagnitude / QuantizationLevels;
  // Per block: y_i = D_ii x_i + sum_j U_ij x_j for its rows, and its window w_j = sum_i U_ij x_i.
  ctx.For(0, blocks, 1,
    [&](std::size_t b0, std::size_t b1)
    {
      for (std::size_t b = b0; b < b1; ++b)
      {
        const std::size_t r0 = b * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
        double* w = this->Scratch.data() + this->WindowOffset[b]; // w[j - r0], j in [r0, WindowEnd)
        std::fill(w, w + (this->WindowEnd[b] - r0), 0.0);
        for (std::size_t sb = r0 / StorageRows; sb * StorageRows < r1; ++sb)
        {
          const RowBlock& block = this->Blocks[sb];
          const std::size_t s0 = sb * StorageRows, s1 = std::min(n, s0 + StorageRows);
          const RowsView view{ block.ChunkStart, block.Values, block.ChunkColumn,
            this->Diagonal.data(), step };
          MultiplyRows(view, s0, s1, n - s0, x, w + (s0 - r0), y);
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

ConjugateGradientReport SolveDiagonalPCG(const ExecutionContext& ctx, const QuantizedSymmetricMatrix& A,
  const double* b, double* x, double tolerance, int maxIterations,
  DiagonalPreconditioner preconditioner)
{
  ConjugateGradientReport report;
  const std::size_t n = A.GetNumberOfRows();
  std::fill(x, x + n, 0.0);
  const double bNorm = std::sqrt(DeterministicSum(ctx, n, [&](std::size_t i) { return b[i] * b[i]; }));
  if (bNorm == 0.0)
  {
    report.Converged = true;
    return report;
  }
  // (BigVectors: huge pages, and p and q need no zero-fill: both are written before they are read)
  BigVector<double> r(b, b + n), p(n), q(n);
  BigVector<double> rowSums;
  if (preconditioner == DiagonalPreconditioner::RowSums)
  {
    const BigVector<double> ones(n, 1.0);
    rowSums.resize(n);
    A.Multiply(ctx, ones.data(), rowSums.data());
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!(rowSums[i] > 0.0 && std::isfinite(rowSums[i])))
      {
        rowSums[i] = A.Diagonal[i];
      }
    }
  }
  const double* D = rowSums.empty() ? A.Diagonal.data() : rowSums.data();
  // z = D^-1 r is not stored; r.z comes with |r|^2 from the pass that updates r, and the
  // direction update recomputes z_i = r_i / D_i (the same bits as a stored z).
  double rz = DeterministicSum(ctx, n, [&](std::size_t i) { return r[i] * (r[i] / D[i]); });
  ctx.For(0, n, RowGrain,
    [&](std::size_t i0, std::size_t i1)
    {
      for (std::size_t i = i0; i < i1; ++i)
      {
        p[i] = r[i] / D[i];
      }
    });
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
    // The updates fused with the reductions that read them: one pass for x, r, |r|^2 and r.z.
    report.Iterations = it + 1;
    const std::array<double, 2> sums = DeterministicSums<2>(ctx, n,
      [&](std::size_t i)
      {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        return std::array<double, 2>{ r[i] * r[i], r[i] * (r[i] / D[i]) };
      });
    rNorm = std::sqrt(sums[0]);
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
    const double rzNew = sums[1];
    const double beta = rzNew / rz;
    rz = rzNew;
    ctx.For(0, n, RowGrain,
      [&](std::size_t i0, std::size_t i1)
      {
        for (std::size_t i = i0; i < i1; ++i)
        {
          p[i] = r[i] / D[i] + beta * p[i];
        }
      });
  }
  // Report the true residual, not the recurrence's (they drift apart in long runs).
  A.Multiply(ctx, x, q.data());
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
