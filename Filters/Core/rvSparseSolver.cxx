#include "rvSparseSolver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define RV_HAVE_WIDE_PRODUCT 1
#endif

namespace rv
{

namespace
{
constexpr std::size_t RowGrain = 1024;

/// What the row kernel reads of a matrix.
struct RowsView
{
  const std::uint64_t* ChunkStart;
  const std::int16_t* Values;
  const std::uint32_t* ChunkColumn;
  const double* Diagonal;
  double Step; ///< M / QuantizationLevels
};

constexpr int Lanes = static_cast<int>(RowShaper::ChunkColumns);

/// The eight partial sums of a row added in a fixed order (the same in every version).
inline double SumLanes(const double* s)
{
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

/**
 * Rows [r0, r1) of one block: y_r = D_r x_r + step sum_chunks sum_t a_t x_{c+t}, and the window
 * w[c + t - r0] += a_t x_r step. Position t of a chunk goes to partial sum t; a chunk reaching past
 * the last row (column r0 + limit) takes only its columns before it. Portable version (cloned per
 * instruction set; the same bits in all of them: no contraction).
 */
__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void MultiplyRowsPortable(
  const RowsView& m, std::size_t r0, std::size_t r1, std::size_t limit, const double* x, double* w,
  double* y)
{
  const double* xb = x + r0; // x_j = xb[j - r0]
  for (std::size_t r = r0; r < r1; ++r)
  {
    const double xr = x[r] * m.Step;
    double s[Lanes] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    for (std::uint64_t q = m.ChunkStart[r]; q < m.ChunkStart[r + 1]; ++q)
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

#ifdef RV_HAVE_WIDE_PRODUCT
/// The same rows with AVX-512, a chunk per step (masked only where it reaches past the last row):
/// the portable version's bits.
__attribute__((target("avx512f"))) void MultiplyRowsWide(const RowsView& m, std::size_t r0,
  std::size_t r1, std::size_t limit, const double* x, double* w, double* y)
{
  const double* xb = x + r0;
  for (std::size_t r = r0; r < r1; ++r)
  {
    const __m512d xr = _mm512_set1_pd(x[r] * m.Step);
    __m512d s = _mm512_setzero_pd();
    for (std::uint64_t q = m.ChunkStart[r]; q < m.ChunkStart[r + 1]; ++q)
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

std::atomic<bool> WideProductAllowed{ true };

void MultiplyRows(const RowsView& m, std::size_t r0, std::size_t r1, std::size_t limit,
  const double* x, double* w, double* y)
{
#ifdef RV_HAVE_WIDE_PRODUCT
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

std::size_t SparseSymmetricMatrix::GetMemorySize() const
{
  return this->ChunkStart.capacity() * sizeof(std::uint64_t) +
    this->Values.capacity() * sizeof(std::int16_t) +
    this->ChunkColumn.capacity() * sizeof(std::uint32_t) +
    this->Diagonal.capacity() * sizeof(double) + this->Scratch.capacity() * sizeof(double) +
    (this->WindowEnd.capacity() + this->WindowOffset.capacity() + this->CoverStart.capacity()) *
    sizeof(std::size_t) +
    this->Cover.capacity() * sizeof(std::uint32_t);
}

void SparseSymmetricMatrix::Allocate(const std::vector<RowShape>& shapes, double maxMagnitude)
{
  const std::size_t n = shapes.size();
  if (!(maxMagnitude > 0.0) || n >= (std::size_t(1) << 32))
  {
    throw std::invalid_argument("rv::SparseSymmetricMatrix::Allocate: bad bound or too many rows");
  }
  this->MaximumMagnitude = maxMagnitude;
  this->ChunkStart.assign(n + 1, 0);
  this->Entries = 0;
  for (std::size_t r = 0; r < n; ++r)
  {
    const RowShape& shape = shapes[r];
    if ((shape.Entries > 0) != (shape.Chunks > 0) ||
      (shape.Entries > 0 && (shape.LastChunk <= r || shape.LastColumn >= n ||
                              shape.LastColumn < shape.LastChunk || shape.Chunks > shape.Entries)))
    {
      throw std::invalid_argument("rv::SparseSymmetricMatrix::Allocate: row outside the upper triangle");
    }
    this->ChunkStart[r + 1] = this->ChunkStart[r] + shape.Chunks;
    this->Entries += shape.Entries;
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
        if (shapes[r].Chunks > 0)
        {
          end = std::max(end, std::min(n, shapes[r].LastChunk + RowShaper::ChunkColumns));
        }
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
  this->Values.resize(RowShaper::ChunkColumns * this->ChunkStart[n]);
  this->ChunkColumn.resize(this->ChunkStart[n]);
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
  // The writer writes through its pointers: the entries are the matrix's, the view is const.
  auto* self = const_cast<SparseSymmetricMatrix*>(this);
  w.Value = self->Values.data() + RowShaper::ChunkColumns * this->ChunkStart[r];
  w.ChunkColumn = self->ChunkColumn.data() + this->ChunkStart[r];
  w.Origin = (r / this->BlockRows) * this->BlockRows;
  w.Scale = QuantizationLevels / this->MaximumMagnitude;
  return w;
}

double SparseSymmetricMatrix::StoredValue(double a) const
{
  return Quantize(a * (QuantizationLevels / this->MaximumMagnitude)) *
    (this->MaximumMagnitude / QuantizationLevels);
}

void SparseSymmetricMatrix::Multiply(const ExecutionContext& ctx, const double* x, double* y) const
{
  if (this->BlockRows == 0)
  {
    throw std::logic_error("rv::SparseSymmetricMatrix::Multiply before Allocate");
  }
  const std::size_t n = this->GetNumberOfRows();
  const std::size_t blocks = this->WindowEnd.size();
  const RowsView view{ this->ChunkStart.data(), this->Values.data(), this->ChunkColumn.data(),
    this->Diagonal.data(), this->MaximumMagnitude / QuantizationLevels };
  // Per block: y_i = D_ii x_i + sum_j U_ij x_j for its rows, and its window w_j = sum_i U_ij x_i.
  ctx.For(0, blocks, 1,
    [&](std::size_t b0, std::size_t b1)
    {
      for (std::size_t b = b0; b < b1; ++b)
      {
        const std::size_t r0 = b * this->BlockRows, r1 = std::min(n, r0 + this->BlockRows);
        double* w = this->Scratch.data() + this->WindowOffset[b]; // w[j - r0], j in [r0, WindowEnd)
        std::fill(w, w + (this->WindowEnd[b] - r0), 0.0);
        MultiplyRows(view, r0, r1, n - r0, x, w, y);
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
