// SPDX-License-Identifier: BSD-3-Clause
#include "rvCurvature.h"

#include "rvDual.h"

#include <cmath>

namespace rv
{

namespace
{
/// The derivatives ComputeCurvature needs, on a generic scalar S (double or Dual).
template <typename S>
struct JetT
{
  S G[3];
  S H[6];
  S T[10];
};

template <typename S>
struct CurvatureT
{
  S N[3], KMax, KMin, TMax[3], TMin[3], EMax, EMin;
  bool GradientOk = false;
  bool DirectionsOk = false;
};

template <typename S>
S Dot(const S a[3], const S b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <typename S>
void HessianTimes(const JetT<S>& j, const S v[3], S out[3])
{
  for (int a = 0; a < 3; ++a)
  {
    out[a] = j.H[Sym2(a, 0)] * v[0] + j.H[Sym2(a, 1)] * v[1] + j.H[Sym2(a, 2)] * v[2];
  }
}

template <typename S>
S ThirdContract(const JetT<S>& j, const S t[3])
{
  S sum(0.0);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        sum += j.T[Sym3(a, b, c)] * t[a] * t[b] * t[c];
  return sum;
}

/// e = (F_ttt - 3 k F_tn) / |grad F| (see rvCurvature.h).
template <typename S>
S CurvatureDerivative(const JetT<S>& j, const S t[3], const S n[3], S k, S gradNorm)
{
  S Hn[3];
  HessianTimes(j, n, Hn);
  return (ThirdContract(j, t) - S(3.0) * k * Dot(t, Hn)) / gradNorm;
}

template <typename S>
CurvatureT<S> Compute(const JetT<S>& j, double umbilicTolerance)
{
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  CurvatureT<S> c;
  const S g2 = Dot(j.G, j.G);
  if (!(Value(g2) > 0.0) || !std::isfinite(Value(g2)))
  {
    return c;
  }
  c.GradientOk = true;
  const S gNorm = sqrt(g2);
  for (int a = 0; a < 3; ++a)
  {
    c.N[a] = j.G[a] / gNorm;
  }
  // Tangent basis from the axis least aligned with n (a locally constant choice, so the basis is
  // smooth wherever it is used, which the dual-number pass relies on).
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(Value(c.N[a])) < std::abs(Value(c.N[axis])))
    {
      axis = a;
    }
  }
  S b1[3], b2[3];
  for (int a = 0; a < 3; ++a)
  {
    b1[a] = S(a == axis ? 1.0 : 0.0) - c.N[axis] * c.N[a];
  }
  const S b1Norm = sqrt(Dot(b1, b1));
  for (S& x : b1)
  {
    x = x / b1Norm;
  }
  b2[0] = c.N[1] * b1[2] - c.N[2] * b1[1];
  b2[1] = c.N[2] * b1[0] - c.N[0] * b1[2];
  b2[2] = c.N[0] * b1[1] - c.N[1] * b1[0];

  S Hb1[3], Hb2[3];
  HessianTimes(j, b1, Hb1);
  HessianTimes(j, b2, Hb2);
  const S m11 = Dot(b1, Hb1) / gNorm;
  const S m12 = Dot(b1, Hb2) / gNorm;
  const S m22 = Dot(b2, Hb2) / gNorm;
  const S mean = (m11 + m22) * S(0.5);
  const S half = (m11 - m22) * S(0.5);
  const S d = sqrt(half * half + m12 * m12);
  c.KMax = mean + d;
  c.KMin = mean - d;
  // t_max at angle theta in (b1, b2), tan 2 theta = 2 m12 / (m11 - m22).
  const S theta = atan2(m12, half) * S(0.5);
  const S ct = cos(theta), st = sin(theta);
  for (int a = 0; a < 3; ++a)
  {
    c.TMax[a] = ct * b1[a] + st * b2[a];
    c.TMin[a] = ct * b2[a] - st * b1[a]; // n x t_max
  }
  c.DirectionsOk = Value(d) * 2.0 > umbilicTolerance && std::isfinite(Value(d));
  c.EMax = CurvatureDerivative(j, c.TMax, c.N, c.KMax, gNorm);
  c.EMin = CurvatureDerivative(j, c.TMin, c.N, c.KMin, gNorm);
  return c;
}

JetT<double> FromJet(const Jet& jet)
{
  JetT<double> j;
  for (int a = 0; a < 3; ++a)
    j.G[a] = jet.Gradient[a];
  for (int i = 0; i < 6; ++i)
    j.H[i] = jet.Hessian[i];
  for (int i = 0; i < 10; ++i)
    j.T[i] = jet.Third[i];
  return j;
}

/// The jet as dual numbers whose derivative parts are the directional derivatives along v.
JetT<Dual> DualAlong(const Jet& jet, const double v[3])
{
  JetT<Dual> j;
  for (int a = 0; a < 3; ++a)
  {
    double d = 0.0;
    for (int b = 0; b < 3; ++b)
      d += jet.H(a, b) * v[b];
    j.G[a] = Dual(jet.Gradient[a], d);
  }
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
      d += jet.T(a, b, c) * v[c];
    j.H[i] = Dual(jet.Hessian[i], d);
  }
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    double d = 0.0;
    for (int e = 0; e < 3; ++e)
      d += jet.Q(a, b, c, e) * v[e];
    j.T[i] = Dual(jet.Third[i], d);
  }
  return j;
}
} // namespace

SurfaceCurvature ComputeCurvature(const Jet& jet, bool secondDerivatives, double umbilicTolerance)
{
  SurfaceCurvature out;
  const CurvatureT<double> c = Compute(FromJet(jet), umbilicTolerance);
  if (!c.GradientOk)
  {
    return out;
  }
  for (int a = 0; a < 3; ++a)
  {
    out.Normal[a] = c.N[a];
    out.TMax[a] = c.TMax[a];
    out.TMin[a] = c.TMin[a];
  }
  out.KMax = c.KMax;
  out.KMin = c.KMin;
  out.EMax = c.EMax;
  out.EMin = c.EMin;
  out.Valid = c.DirectionsOk && std::isfinite(c.EMax) && std::isfinite(c.EMin);
  if (secondDerivatives)
  {
    out.DEMax = Compute(DualAlong(jet, c.TMax), umbilicTolerance).EMax.D;
    out.DEMin = Compute(DualAlong(jet, c.TMin), umbilicTolerance).EMin.D;
  }
  return out;
}

SurfacePoint EvaluateSurfacePoint(
  const JetFunction& f, const double x[3], const SurfacePointParameters& params)
{
  SurfacePoint p;
  const int order = params.SecondDerivatives ? 4 : 3;
  Jet jet;
  p.Projection = ProjectOntoSurface(f, x, params.Tolerance, params.MaximumIterations,
    params.MaximumStep, params.MaximumDistance, order, jet, params.TaylorRadius);
  p.Curvature = ComputeCurvature(jet, params.SecondDerivatives, params.UmbilicTolerance);
  return p;
}

void FiniteDifferenceJet(const std::function<double(const double*)>& value,
  const std::function<void(const double*, double*)>& gradient, const double x[3], double h,
  int order, Jet& jet)
{
  jet.Clear();
  jet.Value = value(x);
  double g0[3];
  gradient(x, g0);
  for (int a = 0; a < 3; ++a)
    jet.Gradient[a] = g0[a];
  if (order < 2)
  {
    return;
  }
  if (order >= 4)
  {
    // Fourth derivatives: central differences of third-order jets at x +- h e_d, symmetrised.
    Jet plus[3], minus[3];
    for (int d = 0; d < 3; ++d)
    {
      double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
      xp[d] += h;
      xm[d] -= h;
      FiniteDifferenceJet(value, gradient, xp, h, 3, plus[d]);
      FiniteDifferenceJet(value, gradient, xm, h, 3, minus[d]);
    }
    for (int i = 0; i < 15; ++i)
    {
      const auto& id = Sym4Indices[i];
      double sum = 0.0;
      for (int q = 0; q < 4; ++q)
      {
        const int d = id[q];
        int rest[3], r = 0;
        for (int s = 0; s < 4; ++s)
          if (s != q)
            rest[r++] = id[s];
        sum += (plus[d].T(rest[0], rest[1], rest[2]) - minus[d].T(rest[0], rest[1], rest[2])) /
          (2 * h);
      }
      jet.Fourth[i] = sum / 4.0;
    }
  }
  // Gradients at x +- h e_b and x +- h e_b +- h e_c.
  double gp[3][3], gm[3][3];
  for (int b = 0; b < 3; ++b)
  {
    double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
    xp[b] += h;
    xm[b] -= h;
    gradient(xp, gp[b]);
    gradient(xm, gm[b]);
  }
  for (int i = 0; i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    jet.Hessian[i] = 0.5 * ((gp[b][a] - gm[b][a]) + (gp[a][b] - gm[a][b])) / (2 * h);
  }
  if (order < 3)
  {
    return;
  }
  // d^2 g_a / dx_b dx_c
  double second[3][3][3];
  for (int b = 0; b < 3; ++b)
  {
    for (int c = b; c < 3; ++c)
    {
      double r[3];
      if (b == c)
      {
        for (int a = 0; a < 3; ++a)
          r[a] = (gp[b][a] - 2 * g0[a] + gm[b][a]) / (h * h);
      }
      else
      {
        double pp[3], pm[3], mp[3], mm[3];
        double y[3];
        auto at = [&](double sb, double sc, double* out)
        {
          y[0] = x[0];
          y[1] = x[1];
          y[2] = x[2];
          y[b] += sb * h;
          y[c] += sc * h;
          gradient(y, out);
        };
        at(1, 1, pp);
        at(1, -1, pm);
        at(-1, 1, mp);
        at(-1, -1, mm);
        for (int a = 0; a < 3; ++a)
          r[a] = (pp[a] - pm[a] - mp[a] + mm[a]) / (4 * h * h);
      }
      for (int a = 0; a < 3; ++a)
      {
        second[a][b][c] = r[a];
        second[a][c][b] = r[a];
      }
    }
  }
  for (int i = 0; i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    jet.Third[i] = (second[a][b][c] + second[b][a][c] + second[c][a][b]) / 3.0;
  }
}

} // namespace rv
