// SPDX-License-Identifier: BSD-3-Clause
#include "rvLevelSums.h"

#include "rvPlatform.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#ifdef RV_HAVE_WIDE_KERNELS
#include <immintrin.h>
#endif

namespace rv
{

namespace
{
constexpr int L = SumLanes;

/// Up to L centres in support: offsets u = x - c, scaled normals m = s n, coefficients w. AddBlock
/// reads the first L; the room for 2 L lets the wide gather append a whole compressed vector at once.
struct Block
{
  alignas(64) double ux[2 * L], uy[2 * L], uz[2 * L], mx[2 * L], my[2 * L], mz[2 * L], w[2 * L];
};

/// Lane-wise partial sums (only the first Order's parts are used).
struct LaneSums
{
  alignas(64) double V[3][L];
  alignas(64) double G[3][3][L];
  alignas(64) double H[3][6][L];
  alignas(64) double T[3][10][L];
};

template <int Order>
RV_ALWAYS_INLINE void Clear(LaneSums& s)
{
  std::fill(&s.V[0][0], &s.V[0][0] + 3 * L, 0.0);
  if (Order >= 1)
    std::fill(&s.G[0][0][0], &s.G[0][0][0] + 9 * L, 0.0);
  if (Order >= 2)
    std::fill(&s.H[0][0][0], &s.H[0][0][0] + 18 * L, 0.0);
  if (Order >= 3)
    std::fill(&s.T[0][0][0], &s.T[0][0][0] + 30 * L, 0.0);
}

/// The kernel terms of one block, added lane by lane. Padding lanes sit on the support's rim
/// (t = 0 after clamping), where every term vanishes.
template <int Order>
RV_ALWAYS_INLINE void AddBlock(const Block& b, double invSigma, double invSigma2,
  double invSigma4, double invSigma5, LaneSums& s, double* phiOut = nullptr)
{
  double phi[L], g[L], A[L], B[L], C[L];
  for (int l = 0; l < L; ++l)
  {
    const double r2 = b.ux[l] * b.ux[l] + b.uy[l] * b.uy[l] + b.uz[l] * b.uz[l];
    const double r = std::sqrt(r2);
    const double sr = r * invSigma;
    const double t = std::max(0.0, 1.0 - sr);
    const double t2 = t * t;
    const double t4 = t2 * t2;
    phi[l] = t4 * t2 * (35.0 * sr * sr + 18.0 * sr + 3.0) * (1.0 / 3.0);
    if (phiOut)
    {
      phiOut[l] = phi[l]; // the kernel values themselves (bitwise WendlandC4::Value(r / sigma))
    }
    g[l] = b.mx[l] * b.ux[l] + b.my[l] * b.uy[l] + b.mz[l] * b.uz[l];
    s.V[0][l] += g[l] * phi[l];
    s.V[1][l] += phi[l];
    s.V[2][l] += b.w[l] * phi[l];
    if (Order >= 1)
    {
      A[l] = -(56.0 / 3.0) * (5.0 * sr + 1.0) * t4 * t * invSigma2;
    }
    if (Order >= 2)
    {
      B[l] = 560.0 * t4 * invSigma4;
    }
    if (Order >= 3)
    {
      const double invR = r2 > 0.0 ? 1.0 / r : 0.0;
      C[l] = -2240.0 * t2 * t * invSigma5 * invR;
    }
  }
  if (Order < 1)
  {
    return;
  }
  // Derivatives: explicit fused multiply-adds (exactly rounded wherever they run: the AVX-512 and
  // Haswell clones inline them, the baseline clone calls libm), never compiler contraction, so every
  // instruction set gives the same bits. The values above stay unfused: EvaluateValue's order 0
  // and the fit's running sums are the same bits as every derivative order's value.
  using std::fma;
  double p[3][L];
  for (int l = 0; l < L; ++l)
  {
    p[0][l] = A[l] * b.ux[l];
    p[1][l] = A[l] * b.uy[l];
    p[2][l] = A[l] * b.uz[l];
    const double m[3] = { b.mx[l], b.my[l], b.mz[l] };
    for (int a = 0; a < 3; ++a)
    {
      s.G[0][a][l] = fma(g[l], p[a][l], fma(m[a], phi[l], s.G[0][a][l]));
      s.G[1][a][l] += p[a][l];
      s.G[2][a][l] = fma(b.w[l], p[a][l], s.G[2][a][l]);
    }
  }
  if (Order < 2)
  {
    return;
  }
  double h[6][L], Bu[3][L];
  for (int l = 0; l < L; ++l)
  {
    const double ux = b.ux[l], uy = b.uy[l], uz = b.uz[l];
    const double mx = b.mx[l], my = b.my[l], mz = b.mz[l];
    Bu[0][l] = B[l] * ux;
    Bu[1][l] = B[l] * uy;
    Bu[2][l] = B[l] * uz;
    // phi_ab = A d_ab + B u_a u_b
    h[0][l] = fma(Bu[0][l], ux, A[l]);
    h[1][l] = Bu[0][l] * uy;
    h[2][l] = Bu[0][l] * uz;
    h[3][l] = fma(Bu[1][l], uy, A[l]);
    h[4][l] = Bu[1][l] * uz;
    h[5][l] = fma(Bu[2][l], uz, A[l]);
    // m_a phi_b + m_b phi_a
    const double hm[6] = { 2 * mx * p[0][l], fma(mx, p[1][l], my * p[0][l]),
      fma(mx, p[2][l], mz * p[0][l]), 2 * my * p[1][l], fma(my, p[2][l], mz * p[1][l]),
      2 * mz * p[2][l] };
    for (int k = 0; k < 6; ++k)
    {
      s.H[0][k][l] = fma(g[l], h[k][l], s.H[0][k][l] + hm[k]);
      s.H[1][k][l] += h[k][l];
      s.H[2][k][l] = fma(b.w[l], h[k][l], s.H[2][k][l]);
    }
  }
  if (Order < 3)
  {
    return;
  }
  for (int l = 0; l < L; ++l)
  {
    const double ux = b.ux[l], uy = b.uy[l], uz = b.uz[l];
    const double mx = b.mx[l], my = b.my[l], mz = b.mz[l];
    const double Bx = Bu[0][l], By = Bu[1][l], Bz = Bu[2][l];
    const double Cx = C[l] * ux, Cy = C[l] * uy, Cz = C[l] * uz;
    // phi_abc = B (d_ab u_c + d_ac u_b + d_bc u_a) + C u_a u_b u_c
    const double q[10] = {
      fma(Cx, ux * ux, 3 * Bx), // xxx
      fma(Cx, ux * uy, By),     // xxy
      fma(Cx, ux * uz, Bz),     // xxz
      fma(Cx, uy * uy, Bx),     // xyy
      Cx * (uy * uz),           // xyz
      fma(Cx, uz * uz, Bx),     // xzz
      fma(Cy, uy * uy, 3 * By), // yyy
      fma(Cy, uy * uz, Bz),     // yyz
      fma(Cy, uz * uz, By),     // yzz
      fma(Cz, uz * uz, 3 * Bz), // zzz
    };
    // m_a phi_bc + m_b phi_ac + m_c phi_ab for each sorted (a, b, c); h in Sym2 order.
    const double qm[10] = {
      3 * mx * h[0][l],                               // xxx
      fma(2 * mx, h[1][l], my * h[0][l]),             // xxy
      fma(2 * mx, h[2][l], mz * h[0][l]),             // xxz
      fma(mx, h[3][l], 2 * my * h[1][l]),             // xyy
      fma(mx, h[4][l], fma(my, h[2][l], mz * h[1][l])), // xyz
      fma(mx, h[5][l], 2 * mz * h[2][l]),             // xzz
      3 * my * h[3][l],                               // yyy
      fma(2 * my, h[4][l], mz * h[3][l]),             // yyz
      fma(my, h[5][l], 2 * mz * h[4][l]),             // yzz
      3 * mz * h[5][l],                               // zzz
    };
    for (int k = 0; k < 10; ++k)
    {
      s.T[0][k][l] = fma(g[l], q[k], s.T[0][k][l] + qm[k]);
      s.T[1][k][l] += q[k];
      s.T[2][k][l] = fma(b.w[l], q[k], s.T[2][k][l]);
    }
  }
}

/// What every block of one level's query needs.
struct LevelQuery
{
  double Sigma, Sigma2, InvSigma, InvSigma2, InvSigma4, InvSigma5;
  const double* Centers;
  const double* Normals;
  const double* Lambda;
  std::size_t Ranges[CellGrid::MaxRanges][2];
  int NumRanges = 0;

  LevelQuery(const CSRBFLevel& level, const double x[3])
    : Sigma(level.SupportRadius)
    , Sigma2(Sigma * Sigma)
    , InvSigma(1.0 / Sigma)
    , InvSigma2(InvSigma * InvSigma)
    , InvSigma4(InvSigma2 * InvSigma2)
    , InvSigma5(InvSigma4 * InvSigma)
    , Centers(level.Centers.data())
    , Normals(level.Normals.data())
    , Lambda(level.Coefficients.data())
  {
    // The bucket ranges first (at most CellGrid::MaxRanges), so that the loops over them are
    // compiled in the callers, for their instruction set, rather than in the grid's traversal.
    level.Grid.ForEachNearbyRange(x,
      [&](std::size_t begin, std::size_t end)
      {
        this->Ranges[this->NumRanges][0] = begin;
        this->Ranges[this->NumRanges][1] = end;
        ++this->NumRanges;
      });
  }

  template <int Order>
  RV_ALWAYS_INLINE void Add(
    const Block& b, LaneSums& lanes, double* phiOut = nullptr) const
  {
    AddBlock<Order>(
      b, this->InvSigma, this->InvSigma2, this->InvSigma4, this->InvSigma5, lanes, phiOut);
  }

  /// Candidates in the ranges (an upper bound on the entries of a row).
  std::size_t NumberOfCandidates() const
  {
    std::size_t n = 0;
    for (int r = 0; r < this->NumRanges; ++r)
    {
      n += this->Ranges[r][1] - this->Ranges[r][0];
    }
    return n;
  }
};

/// The last, partial block (padded on the support's rim) and the lanes added in order into `out`.
template <int Order>
RV_ALWAYS_INLINE void Finish(
  const LevelQuery& q, Block& block, int count, LaneSums& lanes, LevelSums& out)
{
  if (count > 0)
  {
    for (int l = count; l < L; ++l)
    {
      block.ux[l] = q.Sigma;
      block.uy[l] = block.uz[l] = 0.0;
      block.mx[l] = block.my[l] = block.mz[l] = block.w[l] = 0.0;
    }
    q.Add<Order>(block, lanes);
  }
  auto sum = [](const double* lane)
  {
    double s = 0.0;
    for (int l = 0; l < L; ++l)
    {
      s += lane[l];
    }
    return s;
  };
  for (int k = 0; k < 3; ++k)
  {
    out.V[k] += sum(lanes.V[k]);
    for (int a = 0; Order >= 1 && a < 3; ++a)
      out.G[k][a] += sum(lanes.G[k][a]);
    for (int j = 0; Order >= 2 && j < 6; ++j)
      out.H[k][j] += sum(lanes.H[k][j]);
    for (int j = 0; Order >= 3 && j < 10; ++j)
      out.T[k][j] += sum(lanes.T[k][j]);
  }
}

/// The portable gather: candidates one at a time, the distance test in scalar code.
template <int Order>
RV_ALWAYS_INLINE void Accumulate(
  const CSRBFLevel& level, double gs, const double x[3], LevelSums& out)
{
  const LevelQuery q(level, x);
  const double* c = q.Centers;
  const double* nrm = q.Normals;
  Block block;
  LaneSums lanes;
  Clear<Order>(lanes);
  int count = 0;
  for (int r = 0; r < q.NumRanges; ++r)
  {
    for (std::size_t i = q.Ranges[r][0]; i < q.Ranges[r][1]; ++i)
    {
      const double ux = x[0] - c[3 * i], uy = x[1] - c[3 * i + 1], uz = x[2] - c[3 * i + 2];
      const bool inside = ux * ux + uy * uy + uz * uz < q.Sigma2;
      // Values only: write every candidate and advance past those inside (no mispredicted branch;
      // measured 6 % faster fits at 5e5). Derivatives: skip the writes of the outside ones (their
      // blocks cost more than a branch; 4 % faster curvature). The blocks come out the same.
      if (Order > 0 && !inside)
      {
        continue;
      }
      block.ux[count] = ux;
      block.uy[count] = uy;
      block.uz[count] = uz;
      block.mx[count] = gs * nrm[3 * i];
      block.my[count] = gs * nrm[3 * i + 1];
      block.mz[count] = gs * nrm[3 * i + 2];
      block.w[count] = q.Lambda[i];
      count += inside ? 1 : 0;
      if (count == L)
      {
        q.Add<Order>(block, lanes);
        count = 0;
      }
    }
  }
  Finish<Order>(q, block, count, lanes, out);
}

/// A lane of AccumulateLevelValues' blocks past the range's end: on the support's rim, as Finish pads.
RV_ALWAYS_INLINE void PadLane(const LevelQuery& q, Block& block, int l)
{
  block.ux[l] = q.Sigma;
  block.uy[l] = block.uz[l] = 0.0;
  block.mx[l] = block.my[l] = block.mz[l] = block.w[l] = 0.0;
}

/// What AccumulateLevelRow asks of the value sums besides them: its entries (see the header).
struct RowRequest
{
  std::size_t First = 0;
  double Radius2 = 0.0;
  std::size_t* Index = nullptr; ///< room for every candidate plus L
  double* Phi = nullptr;
  std::size_t Count = 0;
};

/**
 * AccumulateLevelValues, portable: candidate b + 8 j + l of a range to lane l of block j, every
 * candidate of the block fed to AddBlock<0> (those outside the support add exact zeros, t clamped to
 * 0), blocks with no candidate inside skipped (they would add only zeros). With a row request, the
 * kept candidates' kernel values are appended in candidate order.
 */
RV_ALWAYS_INLINE void AccumulateValues(
  const LevelQuery& q, double gs, const double x[3], LevelSums& out, RowRequest* row = nullptr)
{
  Block block;
  LaneSums lanes;
  Clear<0>(lanes);
  alignas(64) double phi[L];
  for (int r = 0; r < q.NumRanges; ++r)
  {
    const std::size_t end = q.Ranges[r][1];
    for (std::size_t i0 = q.Ranges[r][0]; i0 < end; i0 += L)
    {
      const int n = static_cast<int>(std::min<std::size_t>(L, end - i0));
      bool any = false;
      double r2[L];
      for (int l = 0; l < n; ++l)
      {
        const std::size_t i = i0 + l;
        block.ux[l] = x[0] - q.Centers[3 * i];
        block.uy[l] = x[1] - q.Centers[3 * i + 1];
        block.uz[l] = x[2] - q.Centers[3 * i + 2];
        r2[l] = block.ux[l] * block.ux[l] + block.uy[l] * block.uy[l] + block.uz[l] * block.uz[l];
        any |= r2[l] < q.Sigma2;
        block.mx[l] = gs * q.Normals[3 * i];
        block.my[l] = gs * q.Normals[3 * i + 1];
        block.mz[l] = gs * q.Normals[3 * i + 2];
        block.w[l] = q.Lambda[i];
      }
      if (!any)
      {
        continue;
      }
      for (int l = n; l < L; ++l)
      {
        PadLane(q, block, l);
      }
      q.Add<0>(block, lanes, row ? phi : nullptr);
      for (int l = 0; row && l < n; ++l)
      {
        if (r2[l] < row->Radius2 && i0 + l >= row->First)
        {
          row->Index[row->Count] = i0 + l;
          row->Phi[row->Count] = phi[l];
          ++row->Count;
        }
      }
    }
  }
  Finish<0>(q, block, 0, lanes, out);
}

#ifdef RV_HAVE_WIDE_KERNELS

/// Three vectors holding eight xyz triples (24 doubles, a = 0..7, b = 8..15, c = 16..23) to x, y, z.
RV_WIDE_TARGET("avx512f,popcnt") RV_ALWAYS_INLINE void Deinterleave(
  __m512d a, __m512d b, __m512d c, __m512d& x, __m512d& y, __m512d& z)
{
  // First the elements found in a and b (indices 0..15), then those in c (second operand, 8 + j).
  const __m512i x1 = _mm512_set_epi64(0, 0, 15, 12, 9, 6, 3, 0);
  const __m512i x2 = _mm512_set_epi64(8 + 5, 8 + 2, 5, 4, 3, 2, 1, 0);
  const __m512i y1 = _mm512_set_epi64(0, 0, 0, 13, 10, 7, 4, 1);
  const __m512i y2 = _mm512_set_epi64(8 + 6, 8 + 3, 8 + 0, 4, 3, 2, 1, 0);
  const __m512i z1 = _mm512_set_epi64(0, 0, 0, 14, 11, 8, 5, 2);
  const __m512i z2 = _mm512_set_epi64(8 + 7, 8 + 4, 8 + 1, 4, 3, 2, 1, 0);
  x = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, x1, b), x2, c);
  y = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, y1, b), y2, c);
  z = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, z1, b), z2, c);
}

/// Loads the xyz triples of n <= 8 consecutive points (masked: nothing past the n-th is read).
RV_WIDE_TARGET("avx512f,popcnt") RV_ALWAYS_INLINE void LoadTriples(
  const double* p, int n, __m512d& x, __m512d& y, __m512d& z)
{
  auto mask = [](int k) -> __mmask8
  { return static_cast<__mmask8>(k >= 8 ? 0xFF : (k <= 0 ? 0 : (1u << k) - 1u)); };
  const int m = 3 * n;
  const __m512d a = _mm512_maskz_loadu_pd(mask(m), p);
  const __m512d b = _mm512_maskz_loadu_pd(mask(m - 8), p + 8);
  const __m512d c = _mm512_maskz_loadu_pd(mask(m - 16), p + 16);
  Deinterleave(a, b, c, x, y, z);
}

/// Up to eight consecutive candidates (N of them) of a query, for the AVX-512 loops.
struct CandidateVector
{
  int N;
  __mmask8 Valid; ///< the first N lanes
  __m512d Ux, Uy, Uz, R2;
};

/**
 * Loads the candidates [i, min(i + 8, end)) of the query at x = (x0, y0, z0): u = x - c, the lanes
 * past the range on the support's rim (u = (rim, 0, 0), rim = sigma, as the portable code pads them),
 * and |u|^2 = (ux ux + uy uy) + uz uz without FMA, as the portable code computes it.
 */
RV_WIDE_TARGET("avx512f,popcnt") RV_ALWAYS_INLINE CandidateVector LoadCandidates(const LevelQuery& q,
  __m512d x0, __m512d y0, __m512d z0, __m512d rim, std::size_t i, std::size_t end)
{
  CandidateVector v;
  v.N = static_cast<int>(std::min<std::size_t>(L, end - i));
  v.Valid = static_cast<__mmask8>(v.N >= 8 ? 0xFF : (1u << v.N) - 1u);
  __m512d cx, cy, cz;
  LoadTriples(q.Centers + 3 * i, v.N, cx, cy, cz);
  v.Ux = _mm512_mask_sub_pd(rim, v.Valid, x0, cx);
  v.Uy = _mm512_maskz_sub_pd(v.Valid, y0, cy);
  v.Uz = _mm512_maskz_sub_pd(v.Valid, z0, cz);
  v.R2 = _mm512_add_pd(
    _mm512_add_pd(_mm512_mul_pd(v.Ux, v.Ux), _mm512_mul_pd(v.Uy, v.Uy)), _mm512_mul_pd(v.Uz, v.Uz));
  return v;
}

/**
 * The AVX-512 gather: eight candidates per step, the distance test as one vector compare, and those
 * inside compressed (in order) onto the end of the block. The block receives exactly the values and
 * the order of the portable gather, so the sums are bitwise the same (tested).
 */
template <int Order>
RV_WIDE_TARGET("avx512f,popcnt") void AccumulateWide(
  const CSRBFLevel& level, double gs, const double x[3], LevelSums& out)
{
  const LevelQuery q(level, x);
  Block block;
  LaneSums lanes;
  Clear<Order>(lanes);
  const __m512d x0 = _mm512_set1_pd(x[0]), y0 = _mm512_set1_pd(x[1]), z0 = _mm512_set1_pd(x[2]);
  const __m512d sigma2 = _mm512_set1_pd(q.Sigma2), scale = _mm512_set1_pd(gs);
  const __m512d rim = _mm512_set1_pd(q.Sigma);
  double* const dst[7] = { block.ux, block.uy, block.uz, block.mx, block.my, block.mz, block.w };
  int count = 0;
  for (int r = 0; r < q.NumRanges; ++r)
  {
    const std::size_t end = q.Ranges[r][1];
    for (std::size_t i = q.Ranges[r][0]; i < end; i += L)
    {
      const CandidateVector c = LoadCandidates(q, x0, y0, z0, rim, i, end);
      const int n = c.N;
      const __mmask8 valid = c.Valid;
      const __m512d ux = c.Ux, uy = c.Uy, uz = c.Uz;
      const __mmask8 inside = _mm512_mask_cmp_pd_mask(valid, c.R2, sigma2, _CMP_LT_OQ);
      if (inside == 0)
      {
        continue;
      }
      __m512d nx, ny, nz;
      LoadTriples(q.Normals + 3 * i, n, nx, ny, nz);
      const __m512d w = _mm512_maskz_loadu_pd(valid, q.Lambda + i);
      const __m512d v[7] = { ux, uy, uz, _mm512_mul_pd(scale, nx), _mm512_mul_pd(scale, ny),
        _mm512_mul_pd(scale, nz), w };
      for (int a = 0; a < 7; ++a)
      {
        _mm512_storeu_pd(dst[a] + count, _mm512_maskz_compress_pd(inside, v[a]));
      }
      count += __builtin_popcount(inside);
      if (count >= L)
      {
        q.Add<Order>(block, lanes);
        count -= L;
        for (int a = 0; a < 7; ++a)
        {
          _mm512_store_pd(dst[a], _mm512_load_pd(dst[a] + L));
        }
      }
    }
  }
  Finish<Order>(q, block, count, lanes, out);
}

/**
 * AccumulateLevelValues with AVX-512: eight consecutive candidates per step stored whole into the
 * block (lanes past the range's end on the rim, as the portable version pads them) and fed to
 * AddBlock<0>: for values alone that is cheaper than compressing the centres in support. The blocks
 * are the portable version's, so the sums are the same bits.
 */
RV_WIDE_TARGET("avx512f,popcnt") RV_ALWAYS_INLINE void AccumulateValuesWide(
  const LevelQuery& q, double gs, const double x[3], LevelSums& out, RowRequest* row = nullptr)
{
  Block block;
  LaneSums lanes;
  Clear<0>(lanes);
  alignas(64) double phi[L];
  const __m512i lane = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  const __m512i first = _mm512_set1_epi64(row ? static_cast<long long>(row->First) : 0);
  const __m512d radius2 = _mm512_set1_pd(row ? row->Radius2 : 0.0);
  const __m512d x0 = _mm512_set1_pd(x[0]), y0 = _mm512_set1_pd(x[1]), z0 = _mm512_set1_pd(x[2]);
  const __m512d sigma2 = _mm512_set1_pd(q.Sigma2), scale = _mm512_set1_pd(gs);
  const __m512d rim = _mm512_set1_pd(q.Sigma);
  for (int r = 0; r < q.NumRanges; ++r)
  {
    const std::size_t end = q.Ranges[r][1];
    for (std::size_t i = q.Ranges[r][0]; i < end; i += L)
    {
      const CandidateVector v = LoadCandidates(q, x0, y0, z0, rim, i, end);
      const int n = v.N;
      const __mmask8 valid = v.Valid;
      const __m512d ux = v.Ux, uy = v.Uy, uz = v.Uz, r2 = v.R2;
      if (_mm512_mask_cmp_pd_mask(valid, r2, sigma2, _CMP_LT_OQ) == 0)
      {
        continue;
      }
      __m512d nx, ny, nz;
      LoadTriples(q.Normals + 3 * i, n, nx, ny, nz);
      _mm512_store_pd(block.ux, ux);
      _mm512_store_pd(block.uy, uy);
      _mm512_store_pd(block.uz, uz);
      _mm512_store_pd(block.mx, _mm512_mul_pd(scale, nx));
      _mm512_store_pd(block.my, _mm512_mul_pd(scale, ny));
      _mm512_store_pd(block.mz, _mm512_mul_pd(scale, nz));
      _mm512_store_pd(block.w, _mm512_maskz_loadu_pd(valid, q.Lambda + i));
      q.Add<0>(block, lanes, row ? phi : nullptr);
      if (row)
      {
        const __m512i index = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(i)), lane);
        const __mmask8 keep = _mm512_mask_cmp_pd_mask(valid, r2, radius2, _CMP_LT_OQ) &
          _mm512_cmp_epu64_mask(index, first, _MM_CMPINT_NLT);
        _mm512_mask_compressstoreu_epi64(row->Index + row->Count, keep, index);
        _mm512_mask_compressstoreu_pd(row->Phi + row->Count, keep, _mm512_load_pd(phi));
        row->Count += static_cast<std::size_t>(__builtin_popcount(keep));
      }
    }
  }
  Finish<0>(q, block, 0, lanes, out);
}

RV_WIDE_TARGET("avx512f,popcnt") void AccumulateValuesWideOnly(
  const CSRBFLevel& level, double gs, const double x[3], LevelSums& out)
{
  AccumulateValuesWide(LevelQuery(level, x), gs, x, out);
}

RV_WIDE_TARGET("avx512f,popcnt") void AccumulateRowWide(
  const LevelQuery& q, double gs, const double x[3], LevelSums& out, RowRequest& row)
{
  AccumulateValuesWide(q, gs, x, out, &row);
}

RV_WIDE_TARGET("avx512f,popcnt") void AccumulateLevelSumsWide(
  const CSRBFLevel& level, double gradientScale, const double x[3], int order, LevelSums& sums)
{
  switch (order)
  {
    case 0:
      AccumulateWide<0>(level, gradientScale, x, sums);
      break;
    case 1:
      AccumulateWide<1>(level, gradientScale, x, sums);
      break;
    case 2:
      AccumulateWide<2>(level, gradientScale, x, sums);
      break;
    default:
      AccumulateWide<3>(level, gradientScale, x, sums);
      break;
  }
}

bool CPUHasWideGather()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt");
}
#endif

std::atomic<bool> WideGatherAllowed{ WideKernelsEnabled() };

RV_CLONES void AccumulateLevelSumsPortable(
  const CSRBFLevel& level, double gradientScale, const double x[3], int order, LevelSums& sums)
{
  switch (order)
  {
    case 0:
      Accumulate<0>(level, gradientScale, x, sums);
      break;
    case 1:
      Accumulate<1>(level, gradientScale, x, sums);
      break;
    case 2:
      Accumulate<2>(level, gradientScale, x, sums);
      break;
    default:
      Accumulate<3>(level, gradientScale, x, sums);
      break;
  }
}

RV_CLONES void AccumulateLevelValuesPortable(
  const CSRBFLevel& level, double gradientScale, const double x[3], LevelSums& sums)
{
  AccumulateValues(LevelQuery(level, x), gradientScale, x, sums);
}

RV_CLONES void AccumulateRowPortable(
  const LevelQuery& q, double gradientScale, const double x[3], LevelSums& sums, RowRequest& row)
{
  AccumulateValues(q, gradientScale, x, sums, &row);
}
} // namespace

bool HasWideLevelSums()
{
#ifdef RV_HAVE_WIDE_KERNELS
  static const bool cpu = CPUHasWideGather();
  return cpu;
#else
  return false;
#endif
}

void AllowWideLevelSums(bool allow)
{
  WideGatherAllowed.store(allow, std::memory_order_relaxed);
}

void AccumulateLevelSums(
  const CSRBFLevel& level, double gradientScale, const double x[3], int order, LevelSums& sums)
{
#ifdef RV_HAVE_WIDE_KERNELS
  if (HasWideLevelSums() && WideGatherAllowed.load(std::memory_order_relaxed))
  {
    AccumulateLevelSumsWide(level, gradientScale, x, order, sums);
    return;
  }
#endif
  AccumulateLevelSumsPortable(level, gradientScale, x, order, sums);
}

void AccumulateLevelValues(
  const CSRBFLevel& level, double gradientScale, const double x[3], LevelSums& sums)
{
#ifdef RV_HAVE_WIDE_KERNELS
  if (HasWideLevelSums() && WideGatherAllowed.load(std::memory_order_relaxed))
  {
    AccumulateValuesWideOnly(level, gradientScale, x, sums);
    return;
  }
#endif
  AccumulateLevelValuesPortable(level, gradientScale, x, sums);
}

std::size_t AccumulateLevelRow(const CSRBFLevel& level, double gradientScale, const double x[3],
  std::size_t first, double radius2, std::vector<std::size_t>& index, std::vector<double>& phi,
  LevelSums& sums)
{
  const LevelQuery q(level, x);
  const std::size_t candidates = q.NumberOfCandidates();
  if (index.size() < candidates + L)
  {
    index.resize(candidates + L);
    phi.resize(candidates + L);
  }
  RowRequest row;
  row.First = first;
  row.Radius2 = std::min(radius2, level.SupportRadius * level.SupportRadius);
  row.Index = index.data();
  row.Phi = phi.data();
#ifdef RV_HAVE_WIDE_KERNELS
  if (HasWideLevelSums() && WideGatherAllowed.load(std::memory_order_relaxed))
  {
    AccumulateRowWide(q, gradientScale, x, sums, row);
    return row.Count;
  }
#endif
  AccumulateRowPortable(q, gradientScale, x, sums, row);
  return row.Count;
}

} // namespace rv
