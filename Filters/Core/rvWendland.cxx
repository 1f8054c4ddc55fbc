#include "rvWendland.h"

namespace rv
{

namespace
{
/// Fills phi's derivative tensors from the radial coefficients; uhat = u / r (zero at r = 0), r = |u|.
void FillKernelTensors(const RadialCoefficients& k, const double u[3], const double uhat[3], double r,
  int order, Jet& phi)
{
  phi.Value = k.Phi;
  if (order < 1)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    phi.Gradient[a] = k.A * u[a];
  }
  if (order < 2)
  {
    return;
  }
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    phi.Hessian[i] = (a == b ? k.A : 0.0) + k.B * u[a] * u[b];
  }
  if (order < 3)
  {
    return;
  }
  const double cr2 = k.Cr * r * r;
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    const double iso = (a == b ? u[c] : 0.0) + (a == c ? u[b] : 0.0) + (b == c ? u[a] : 0.0);
    phi.Third[i] = k.B * iso + cr2 * uhat[a] * uhat[b] * uhat[c];
  }
  if (order < 4)
  {
    return;
  }
  const double cr1 = k.Cr * r;
  const double dr1 = k.Dr3 * r;
  for (int i = 0; i < 15; ++i)
  {
    const int a = Sym4Indices[i][0], b = Sym4Indices[i][1], c = Sym4Indices[i][2],
              d = Sym4Indices[i][3];
    const double dd = (a == b && c == d ? 1.0 : 0.0) + (a == c && b == d ? 1.0 : 0.0) +
      (a == d && b == c ? 1.0 : 0.0);
    const double duu = (a == b ? uhat[c] * uhat[d] : 0.0) + (a == c ? uhat[b] * uhat[d] : 0.0) +
      (a == d ? uhat[b] * uhat[c] : 0.0) + (b == c ? uhat[a] * uhat[d] : 0.0) +
      (b == d ? uhat[a] * uhat[c] : 0.0) + (c == d ? uhat[a] * uhat[b] : 0.0);
    phi.Fourth[i] = k.B * dd + cr1 * duu + dr1 * uhat[a] * uhat[b] * uhat[c] * uhat[d];
  }
}
} // namespace

void KernelJet(const double u[3], double sigma, int order, Jet& phi)
{
  phi.Clear();
  const double r = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double s = r / sigma;
  if (s >= 1.0)
  {
    return;
  }
  RadialCoefficients k;
  k.Compute(s, 1.0 / sigma, order);
  double uhat[3] = { 0.0, 0.0, 0.0 };
  if (r > 0.0)
  {
    for (int a = 0; a < 3; ++a)
    {
      uhat[a] = u[a] / r;
    }
  }
  FillKernelTensors(k, u, uhat, r, order, phi);
}

void AccumulateLinearTerm(
  const double u[3], double r2, double invSigma, const double m[3], double lambda, int order, Jet& acc)
{
  const double r = std::sqrt(r2);
  const double s = r * invSigma;
  RadialCoefficients k;
  k.Compute(s, invSigma, order);
  const double w = m[0] * u[0] + m[1] * u[1] + m[2] * u[2] + lambda;
  acc.Value += w * k.Phi;
  if (order < 1)
  {
    return;
  }
  // phi_a = A u_a
  double pa[3];
  for (int a = 0; a < 3; ++a)
  {
    pa[a] = k.A * u[a];
    acc.Gradient[a] += m[a] * k.Phi + w * pa[a];
  }
  if (order < 2)
  {
    return;
  }
  double pab[6];
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    pab[i] = (a == b ? k.A : 0.0) + k.B * u[a] * u[b];
    acc.Hessian[i] += w * pab[i] + m[a] * pa[b] + m[b] * pa[a];
  }
  if (order < 3)
  {
    return;
  }
  // C u_a u_b u_c = (C r) u_a u_b u_c / r; it vanishes at r = 0.
  const double c3 = r > 0.0 ? k.Cr / r : 0.0;
  double pabc[10];
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    const double iso = (a == b ? u[c] : 0.0) + (a == c ? u[b] : 0.0) + (b == c ? u[a] : 0.0);
    pabc[i] = k.B * iso + c3 * u[a] * u[b] * u[c];
    acc.Third[i] += w * pabc[i] + m[a] * pab[Sym2(b, c)] + m[b] * pab[Sym2(a, c)] +
      m[c] * pab[Sym2(a, b)];
  }
  if (order < 4)
  {
    return;
  }
  Jet phi;
  double uhat[3] = { 0.0, 0.0, 0.0 };
  if (r > 0.0)
  {
    for (int a = 0; a < 3; ++a)
    {
      uhat[a] = u[a] / r;
    }
  }
  FillKernelTensors(k, u, uhat, r, 4, phi);
  for (int i = 0; i < 15; ++i)
  {
    const int a = Sym4Indices[i][0], b = Sym4Indices[i][1], c = Sym4Indices[i][2],
              d = Sym4Indices[i][3];
    acc.Fourth[i] += w * phi.Fourth[i] + m[a] * pabc[Sym3(b, c, d)] + m[b] * pabc[Sym3(a, c, d)] +
      m[c] * pabc[Sym3(a, b, d)] + m[d] * pabc[Sym3(a, b, c)];
  }
}

} // namespace rv
