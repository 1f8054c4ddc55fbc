// SPDX-License-Identifier: BSD-3-Clause
// Kernel derivative tensors against finite differences, and the kernel's defining properties.
#include "rvPolynomial.h"
#include "rvWendland.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
/// Central difference of a jet component: d/dx_a of the order-(o-1) tensor equals the order-o tensor.
void CheckAgainstFiniteDifferences(
  const std::function<void(const double*, rv::Jet&)>& eval, const double x[3], double h, double tol)
{
  rv::Jet j0;
  eval(x, j0);
  for (int a = 0; a < 3; ++a)
  {
    double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
    xp[a] += h;
    xm[a] -= h;
    rv::Jet jp, jm;
    eval(xp, jp);
    eval(xm, jm);
    // Relative tolerance: the tensors' magnitudes grow like 1/sigma^order.
    auto rel = [tol](double v) { return tol * (1.0 + std::abs(v)); };
    EXPECT_NEAR((jp.Value - jm.Value) / (2 * h), j0.Gradient[a], rel(j0.Gradient[a])) << "grad " << a;
    for (int b = 0; b < 3; ++b)
    {
      EXPECT_NEAR((jp.Gradient[b] - jm.Gradient[b]) / (2 * h), j0.H(a, b), rel(j0.H(a, b))) << "H " << a << b;
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR((jp.H(b, c) - jm.H(b, c)) / (2 * h), j0.T(a, b, c), rel(j0.T(a, b, c)))
          << "T " << a << b << c;
        for (int d = 0; d < 3; ++d)
        {
          EXPECT_NEAR((jp.T(b, c, d) - jm.T(b, c, d)) / (2 * h), j0.Q(a, b, c, d), rel(j0.Q(a, b, c, d)))
            << "Q " << a << b << c << d;
        }
      }
    }
  }
}
} // namespace

TEST(WendlandTest, NormalisedPositiveCompactAndSmoothAtBoundary)
{
  EXPECT_DOUBLE_EQ(rv::WendlandC4::Value(0.0), 1.0);
  EXPECT_EQ(rv::WendlandC4::Value(1.0), 0.0);
  EXPECT_EQ(rv::WendlandC4::Value(1.5), 0.0);
  for (double s = 0.01; s < 1.0; s += 0.01)
  {
    EXPECT_GT(rv::WendlandC4::Value(s), 0.0);
    EXPECT_LT(rv::WendlandC4::Derivative(s), 0.0);
    // psi' against a central difference
    const double h = 1e-6;
    EXPECT_NEAR((rv::WendlandC4::Value(s + h) - rv::WendlandC4::Value(s - h)) / (2 * h),
      rv::WendlandC4::Derivative(s), 1e-8);
  }
  // (1-s)^6 at the boundary: value and derivatives up to 5th order vanish; check the value decays
  // like (1-s)^6 near s = 1.
  const double e = 1e-2;
  EXPECT_NEAR(rv::WendlandC4::Value(1 - e) / std::pow(e, 6), (35 + 18 + 3) / 3.0, 0.5);
}

TEST(WendlandTest, RadiusBelowValueIsWherePsiFallsBelowIt)
{
  for (double v : { 0.9, 0.5, 1e-3, 1.5e-5, 1e-12 })
  {
    const double s = rv::WendlandC4::RadiusBelowValue(v);
    EXPECT_GT(s, 0.0);
    EXPECT_LE(s, 1.0);
    EXPECT_LT(rv::WendlandC4::Value(s), v) << v;
    EXPECT_GE(rv::WendlandC4::Value(s * (1.0 - 1e-12)), v) << v; // and not before (bisection)
    for (double t = s; t < 1.0; t += 1e-3)
    {
      ASSERT_LT(rv::WendlandC4::Value(t), v) << v << " " << t; // psi stays below v beyond it
    }
  }
  EXPECT_EQ(rv::WendlandC4::RadiusBelowValue(0.0), 1.0);
  EXPECT_NEAR(rv::WendlandC4::RadiusBelowValue(0.49 / 32767.0), 0.90099, 1e-5); // the matrix cut
}

TEST(WendlandTest, KernelJetMatchesFiniteDifferencesAwayFromCentre)
{
  const double sigma = 1.7;
  auto eval = [sigma](const double* x, rv::Jet& j) { rv::KernelJet(x, sigma, 4, j); };
  const double points[][3] = { { 0.3, -0.2, 0.5 }, { 1.0, 0.4, -0.6 }, { -0.05, 0.02, 0.01 },
    { 1.2, 0.9, 0.3 } };
  for (const auto& p : points)
  {
    CheckAgainstFiniteDifferences(eval, p, 1e-5, 2e-5);
  }
}

TEST(WendlandTest, KernelJetAtCentreIsIsotropic)
{
  const double sigma = 0.8;
  const double zero[3] = { 0, 0, 0 };
  rv::Jet j;
  rv::KernelJet(zero, sigma, 4, j);
  EXPECT_DOUBLE_EQ(j.Value, 1.0);
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(j.Gradient[a], 0.0);
  const double A0 = -(56.0 / 3.0) / (sigma * sigma);
  const double B0 = 560.0 / std::pow(sigma, 4);
  EXPECT_NEAR(j.H(0, 0), A0, 1e-12);
  EXPECT_EQ(j.H(0, 1), 0.0);
  for (double t : j.Third)
    EXPECT_EQ(t, 0.0);
  EXPECT_NEAR(j.Q(0, 0, 0, 0), 3 * B0, 1e-9);
  EXPECT_NEAR(j.Q(0, 0, 1, 1), B0, 1e-9);
  EXPECT_EQ(j.Q(0, 0, 0, 1), 0.0);
  // Continuity of the 3rd and 4th derivatives at the centre (C^4 kernel): tiny offsets give nearly
  // the centre's values, from any direction.
  const double tiny[3] = { 1e-7, -2e-7, 3e-7 };
  rv::Jet k;
  rv::KernelJet(tiny, sigma, 4, k);
  // |phi_abc| <= 3 B r + |C r| r^2: the third derivatives vanish linearly at the centre.
  const double r = std::sqrt(tiny[0] * tiny[0] + tiny[1] * tiny[1] + tiny[2] * tiny[2]);
  for (int i = 0; i < 10; ++i)
    EXPECT_LE(std::abs(k.Third[i]), 4.0 * B0 * r);
  for (int i = 0; i < 15; ++i)
    EXPECT_NEAR(k.Fourth[i], j.Fourth[i], 1e-3 * std::abs(B0));
  // Finite differences straddling the centre agree with the analytic tensors too.
  auto eval = [sigma](const double* x, rv::Jet& jj) { rv::KernelJet(x, sigma, 4, jj); };
  CheckAgainstFiniteDifferences(eval, zero, 1e-5, 1e-4);
}

TEST(WendlandTest, LinearTimesKernelMatchesFiniteDifferences)
{
  const double sigma = 2.3;
  const double m[3] = { 0.2, -0.5, 0.9 };
  auto eval = [&](const double* x, rv::Jet& j)
  {
    j.Clear();
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    if (r2 < sigma * sigma)
    {
      rv::Jet phi;
      rv::KernelJetInRange(x, r2, 1.0 / sigma, 4, phi);
      rv::AccumulateLinearTimesKernel(x, m, phi, 4, j);
    }
  };
  const double points[][3] = { { 0.4, -0.3, 1.1 }, { -1.0, 0.7, 0.2 }, { 1e-3, 2e-3, -1e-3 } };
  for (const auto& p : points)
  {
    CheckAgainstFiniteDifferences(eval, p, 1e-5, 5e-5);
  }
  // The fast in-range kernel equals the reference KernelJet.
  const double x[3] = { 0.4, -0.3, 1.1 };
  rv::Jet a, b;
  rv::KernelJet(x, sigma, 4, a);
  rv::KernelJetInRange(x, x[0] * x[0] + x[1] * x[1] + x[2] * x[2], 1.0 / sigma, 4, b);
  for (int i = 0; i < 15; ++i)
    EXPECT_NEAR(a.Fourth[i], b.Fourth[i], 1e-12 * (1 + std::abs(a.Fourth[i])));
  EXPECT_EQ(a.Value, b.Value);
}

TEST(WendlandTest, QuotientJetMatchesFiniteDifferences)
{
  // Q = N / S for two polynomials with S > 0 near the test point.
  rv::Polynomial N, S;
  N.AddTerm(1.0, 3, 1, 0);
  N.AddTerm(-2.0, 0, 2, 2);
  N.AddTerm(0.5, 1, 0, 0);
  S.AddTerm(2.0, 0, 0, 0);
  S.AddTerm(0.3, 2, 0, 0);
  S.AddTerm(0.2, 1, 1, 1);
  S.AddTerm(0.4, 0, 0, 4);
  auto eval = [&](const double* x, rv::Jet& q)
  {
    rv::Jet n, s;
    N.EvaluateJet(x, 4, n);
    S.EvaluateJet(x, 4, s);
    rv::QuotientJet(n, s, 4, q);
  };
  const double x[3] = { 0.3, -0.7, 0.5 };
  CheckAgainstFiniteDifferences(eval, x, 1e-5, 1e-5);
  rv::Jet q;
  eval(x, q);
  EXPECT_NEAR(q.Value, N.Evaluate(x) / S.Evaluate(x), 1e-15);
}

TEST(PolynomialTest, JetMatchesFiniteDifferences)
{
  const rv::Polynomial p = rv::Polynomial::DodecahedronLike();
  auto eval = [&p](const double* x, rv::Jet& j) { p.EvaluateJet(x, 4, j); };
  const double x[3] = { 0.5, -0.3, 0.7 };
  CheckAgainstFiniteDifferences(eval, x, 1e-5, 1e-5);
  rv::Jet j;
  p.EvaluateJet(x, 4, j);
  // x^6 + ...: F_xxxx = 360 x^2 + 20*24 y^2 ... check one exact value.
  const double fxxxx = 360 * x[0] * x[0] + 20 * 24 * x[1] * x[1];
  EXPECT_NEAR(j.Q(0, 0, 0, 0), fxxxx, 1e-12);
}
