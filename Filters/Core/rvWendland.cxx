// SPDX-License-Identifier: BSD-3-Clause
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

void KernelJetInRange(const double u[3], double r2, double invSigma, int order, Jet& phi)
{
  const double r = std::sqrt(r2);
  RadialCoefficients k;
  k.Compute(r * invSigma, invSigma, order);
  double uhat[3] = { 0.0, 0.0, 0.0 };
  if (order >= 3 && r > 0.0)
  {
    const double inv = 1.0 / r;
    for (int a = 0; a < 3; ++a)
    {
      uhat[a] = u[a] * inv;
    }
  }
  FillKernelTensors(k, u, uhat, r, order, phi);
}

void AccumulateLinearTimesKernel(const double u[3], const double m[3], const Jet& phi, int order, Jet& acc)
{
  const double g = m[0] * u[0] + m[1] * u[1] + m[2] * u[2];
  acc.Value += g * phi.Value;
  if (order < 1)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    acc.Gradient[a] += m[a] * phi.Value + g * phi.Gradient[a];
  }
  if (order < 2)
  {
    return;
  }
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    acc.Hessian[i] += g * phi.Hessian[i] + m[a] * phi.Gradient[b] + m[b] * phi.Gradient[a];
  }
  if (order < 3)
  {
    return;
  }
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    acc.Third[i] += g * phi.Third[i] + m[a] * phi.Hessian[Sym2(b, c)] +
      m[b] * phi.Hessian[Sym2(a, c)] + m[c] * phi.Hessian[Sym2(a, b)];
  }
  if (order < 4)
  {
    return;
  }
  for (int i = 0; i < 15; ++i)
  {
    const int a = Sym4Indices[i][0], b = Sym4Indices[i][1], c = Sym4Indices[i][2],
              d = Sym4Indices[i][3];
    acc.Fourth[i] += g * phi.Fourth[i] + m[a] * phi.Third[Sym3(b, c, d)] +
      m[b] * phi.Third[Sym3(a, c, d)] + m[c] * phi.Third[Sym3(a, b, d)] +
      m[d] * phi.Third[Sym3(a, b, c)];
  }
}

void AccumulateScaled(double w, const Jet& jet, int order, Jet& acc)
{
  acc.Value += w * jet.Value;
  if (order >= 1)
    for (int i = 0; i < 3; ++i)
      acc.Gradient[i] += w * jet.Gradient[i];
  if (order >= 2)
    for (int i = 0; i < 6; ++i)
      acc.Hessian[i] += w * jet.Hessian[i];
  if (order >= 3)
    for (int i = 0; i < 10; ++i)
      acc.Third[i] += w * jet.Third[i];
  if (order >= 4)
    for (int i = 0; i < 15; ++i)
      acc.Fourth[i] += w * jet.Fourth[i];
}

void QuotientJet(const Jet& N, const Jet& S, int order, Jet& Q)
{
  Q.Clear();
  const double inv = 1.0 / S.Value;
  Q.Value = N.Value * inv;
  if (order < 1)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    Q.Gradient[a] = (N.Gradient[a] - Q.Value * S.Gradient[a]) * inv;
  }
  if (order < 2)
  {
    return;
  }
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    Q.Hessian[i] = (N.Hessian[i] - Q.Gradient[a] * S.Gradient[b] - Q.Gradient[b] * S.Gradient[a] -
                     Q.Value * S.Hessian[i]) *
      inv;
  }
  if (order < 3)
  {
    return;
  }
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    const double t2 = Q.H(a, b) * S.Gradient[c] + Q.H(a, c) * S.Gradient[b] + Q.H(b, c) * S.Gradient[a];
    const double t1 = Q.Gradient[a] * S.H(b, c) + Q.Gradient[b] * S.H(a, c) + Q.Gradient[c] * S.H(a, b);
    Q.Third[i] = (N.Third[i] - t2 - t1 - Q.Value * S.Third[i]) * inv;
  }
  if (order < 4)
  {
    return;
  }
  for (int i = 0; i < 15; ++i)
  {
    const int a = Sym4Indices[i][0], b = Sym4Indices[i][1], c = Sym4Indices[i][2],
              d = Sym4Indices[i][3];
    const double t3 = Q.T(a, b, c) * S.Gradient[d] + Q.T(a, b, d) * S.Gradient[c] +
      Q.T(a, c, d) * S.Gradient[b] + Q.T(b, c, d) * S.Gradient[a];
    const double t2 = Q.H(a, b) * S.H(c, d) + Q.H(a, c) * S.H(b, d) + Q.H(a, d) * S.H(b, c) +
      Q.H(b, c) * S.H(a, d) + Q.H(b, d) * S.H(a, c) + Q.H(c, d) * S.H(a, b);
    const double t1 = Q.Gradient[a] * S.T(b, c, d) + Q.Gradient[b] * S.T(a, c, d) +
      Q.Gradient[c] * S.T(a, b, d) + Q.Gradient[d] * S.T(a, b, c);
    Q.Fourth[i] = (N.Fourth[i] - t3 - t2 - t1 - Q.Value * S.Fourth[i]) * inv;
  }
}

} // namespace rv
