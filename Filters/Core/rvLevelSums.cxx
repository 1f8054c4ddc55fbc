#include "rvLevelSums.h"

#include <algorithm>
#include <cmath>

namespace rv
{

namespace
{
constexpr int L = SumLanes;

/// Up to L centres in support: offsets u = x - c, scaled normals m = s n, coefficients w.
struct Block
{
  alignas(64) double ux[L], uy[L], uz[L], mx[L], my[L], mz[L], w[L];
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
inline __attribute__((always_inline)) void Clear(LaneSums& s)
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
inline __attribute__((always_inline)) void AddBlock(
  const Block& b, double invSigma, double invSigma2, double invSigma4, double invSigma5, LaneSums& s)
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
  double p[3][L];
  for (int l = 0; l < L; ++l)
  {
    p[0][l] = A[l] * b.ux[l];
    p[1][l] = A[l] * b.uy[l];
    p[2][l] = A[l] * b.uz[l];
    const double m[3] = { b.mx[l], b.my[l], b.mz[l] };
    for (int a = 0; a < 3; ++a)
    {
      s.G[0][a][l] += m[a] * phi[l] + g[l] * p[a][l];
      s.G[1][a][l] += p[a][l];
      s.G[2][a][l] += b.w[l] * p[a][l];
    }
  }
  if (Order < 2)
  {
    return;
  }
  double h[6][L];
  for (int l = 0; l < L; ++l)
  {
    const double ux = b.ux[l], uy = b.uy[l], uz = b.uz[l];
    const double mx = b.mx[l], my = b.my[l], mz = b.mz[l];
    h[0][l] = A[l] + B[l] * ux * ux;
    h[1][l] = B[l] * ux * uy;
    h[2][l] = B[l] * ux * uz;
    h[3][l] = A[l] + B[l] * uy * uy;
    h[4][l] = B[l] * uy * uz;
    h[5][l] = A[l] + B[l] * uz * uz;
    const double hm[6] = { 2 * mx * p[0][l], mx * p[1][l] + my * p[0][l], mx * p[2][l] + mz * p[0][l],
      2 * my * p[1][l], my * p[2][l] + mz * p[1][l], 2 * mz * p[2][l] };
    for (int k = 0; k < 6; ++k)
    {
      s.H[0][k][l] += g[l] * h[k][l] + hm[k];
      s.H[1][k][l] += h[k][l];
      s.H[2][k][l] += b.w[l] * h[k][l];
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
    const double Bl = B[l];
    const double Cx = C[l] * ux, Cy = C[l] * uy, Cz = C[l] * uz;
    const double q[10] = {
      3 * Bl * ux + Cx * ux * ux, // xxx
      Bl * uy + Cx * ux * uy,     // xxy
      Bl * uz + Cx * ux * uz,     // xxz
      Bl * ux + Cx * uy * uy,     // xyy
      Cx * uy * uz,               // xyz
      Bl * ux + Cx * uz * uz,     // xzz
      3 * Bl * uy + Cy * uy * uy, // yyy
      Bl * uz + Cy * uy * uz,     // yyz
      Bl * uy + Cy * uz * uz,     // yzz
      3 * Bl * uz + Cz * uz * uz, // zzz
    };
    // m_a phi_bc + m_b phi_ac + m_c phi_ab for each sorted (a, b, c); h in Sym2 order.
    const double qm[10] = {
      3 * mx * h[0][l],                               // xxx
      2 * mx * h[1][l] + my * h[0][l],                // xxy
      2 * mx * h[2][l] + mz * h[0][l],                // xxz
      mx * h[3][l] + 2 * my * h[1][l],                // xyy
      mx * h[4][l] + my * h[2][l] + mz * h[1][l],     // xyz
      mx * h[5][l] + 2 * mz * h[2][l],                // xzz
      3 * my * h[3][l],                               // yyy
      2 * my * h[4][l] + mz * h[3][l],                // yyz
      my * h[5][l] + 2 * mz * h[4][l],                // yzz
      3 * mz * h[5][l],                               // zzz
    };
    for (int k = 0; k < 10; ++k)
    {
      s.T[0][k][l] += g[l] * q[k] + qm[k];
      s.T[1][k][l] += q[k];
      s.T[2][k][l] += b.w[l] * q[k];
    }
  }
}

template <int Order>
inline __attribute__((always_inline)) void Accumulate(
  const CSRBFLevel& level, double gs, const double x[3], LevelSums& out)
{
  const double sigma = level.SupportRadius;
  const double sigma2 = sigma * sigma;
  const double invSigma = 1.0 / sigma;
  const double invSigma2 = invSigma * invSigma;
  const double invSigma4 = invSigma2 * invSigma2;
  const double invSigma5 = invSigma4 * invSigma;
  const double* c = level.Centers.data();
  const double* nrm = level.Normals.data();
  const double* lambda = level.Coefficients.data();
  Block block;
  LaneSums lanes;
  Clear<Order>(lanes);
  // The bucket ranges first (at most CellGrid::MaxRanges), so that the loops below are compiled in
  // this function, for its instruction set, rather than in the grid's (generic) traversal.
  std::size_t ranges[CellGrid::MaxRanges][2];
  int numRanges = 0;
  level.Grid.ForEachNearbyRange(x,
    [&](std::size_t begin, std::size_t end)
    {
      ranges[numRanges][0] = begin;
      ranges[numRanges][1] = end;
      ++numRanges;
    });
  int count = 0;
  for (int q = 0; q < numRanges; ++q)
  {
    for (std::size_t i = ranges[q][0]; i < ranges[q][1]; ++i)
    {
      const double ux = x[0] - c[3 * i], uy = x[1] - c[3 * i + 1], uz = x[2] - c[3 * i + 2];
      const bool inside = ux * ux + uy * uy + uz * uz < sigma2;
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
      block.w[count] = lambda[i];
      count += inside ? 1 : 0;
      if (count == L)
      {
        AddBlock<Order>(block, invSigma, invSigma2, invSigma4, invSigma5, lanes);
        count = 0;
      }
    }
  }
  if (count > 0)
  {
    for (int l = count; l < L; ++l)
    {
      block.ux[l] = sigma;
      block.uy[l] = block.uz[l] = 0.0;
      block.mx[l] = block.my[l] = block.mz[l] = block.w[l] = 0.0;
    }
    AddBlock<Order>(block, invSigma, invSigma2, invSigma4, invSigma5, lanes);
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
  for (int q = 0; q < 3; ++q)
  {
    out.V[q] += sum(lanes.V[q]);
    for (int a = 0; Order >= 1 && a < 3; ++a)
      out.G[q][a] += sum(lanes.G[q][a]);
    for (int k = 0; Order >= 2 && k < 6; ++k)
      out.H[q][k] += sum(lanes.H[q][k]);
    for (int k = 0; Order >= 3 && k < 10; ++k)
      out.T[q][k] += sum(lanes.T[q][k]);
  }
}
} // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) void AccumulateLevelSums(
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

} // namespace rv
