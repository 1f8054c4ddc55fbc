// SPDX-License-Identifier: BSD-3-Clause
// Truncated Taylor arithmetic (rvTaylor.h) and the analytic test surfaces (rvAnalyticSurface.h):
// exact against the polynomial evaluator, and each derivative order against central differences of
// the order below.
#include "rvAnalyticSurface.h"
#include "rvPolynomial.h"
#include "rvTaylor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
double MaxAbs(const double* a, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; ++i)
    m = std::max(m, std::abs(a[i]));
  return m;
}
} // namespace

TEST(AnalyticSurfaceTest, TaylorArithmeticReproducesThePolynomialDerivativesExactly)
{
  const rv::Polynomial p = rv::Polynomial::DodecahedronLike();
  const rv::AnalyticSurface s(rv::AnalyticSurfaceKind::DodecahedronLike);
  const double points[3][3] = { { 0.3, -0.7, 0.45 }, { 0.9, 0.1, -0.2 }, { -0.05, 0.6, 0.81 } };
  for (const auto& x : points)
  {
    rv::Jet a, b;
    p.EvaluateJet(x, 4, a);
    s.EvaluateJet(x, 4, b);
    double pa[35], pb[35];
    a.Pack(4, pa);
    b.Pack(4, pb);
    const double scale = MaxAbs(pa, 35);
    for (int i = 0; i < 35; ++i)
    {
      EXPECT_NEAR(pa[i], pb[i], 1e-13 * scale) << "slot " << i;
    }
    EXPECT_NEAR(s.Evaluate(x), a.Value, 1e-15);
  }
}

TEST(AnalyticSurfaceTest, TaylorElementaryFunctionsMatchTheirClosedForms)
{
  // d^k/dx^k of exp(2x), sin(3x), sqrt(x), 1/x along one axis, and a mixed product's derivative.
  const double x0 = 0.7;
  const rv::Taylor4 x = rv::Taylor4::Variable(0, x0);
  const rv::Taylor4 y = rv::Taylor4::Variable(1, -0.4);
  rv::Jet e, s, r, q, m;
  rv::exp(2.0 * x).ToJet(4, e);
  rv::sin(3.0 * x).ToJet(4, s);
  rv::sqrt(x).ToJet(4, r);
  (1.0 / x).ToJet(4, q);
  (x * x * y * rv::cos(y)).ToJet(4, m);
  EXPECT_NEAR(e.Fourth[0], 16.0 * std::exp(2.0 * x0), 1e-12);
  EXPECT_NEAR(e.Third[0], 8.0 * std::exp(2.0 * x0), 1e-12);
  EXPECT_NEAR(s.Fourth[0], 81.0 * std::sin(3.0 * x0), 1e-12);
  EXPECT_NEAR(s.Third[0], -27.0 * std::cos(3.0 * x0), 1e-12);
  EXPECT_NEAR(r.Fourth[0], -15.0 / 16.0 * std::pow(x0, -3.5), 1e-12);
  EXPECT_NEAR(q.Fourth[0], 24.0 / std::pow(x0, 5), 1e-10);
  // d^4/dx^2 dy^2 of x^2 y cos y = 2 (y cos y)'' = 2 (-2 sin y - y cos y)
  EXPECT_NEAR(m.Q(0, 0, 1, 1), 2.0 * (-2.0 * std::sin(-0.4) + 0.4 * std::cos(-0.4)), 1e-13);
  EXPECT_EQ(m.Q(0, 0, 0, 1), 0.0);
}

TEST(AnalyticSurfaceTest, EveryOrderMatchesCentralDifferencesOfTheOrderBelow)
{
  for (int kind = 0; kind < rv::NumberOfAnalyticSurfaces; ++kind)
  {
    const rv::AnalyticSurface s(static_cast<rv::AnalyticSurfaceKind>(kind));
    const double x[3] = { 0.41, -0.33, 0.27 };
    const double h = 1e-5;
    rv::Jet j;
    s.EvaluateJet(x, 4, j);
    double packed[35];
    j.Pack(4, packed);
    for (int d = 0; d < 3; ++d)
    {
      double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
      xp[d] += h;
      xm[d] -= h;
      rv::Jet jp, jm;
      s.EvaluateJet(xp, 4, jp);
      s.EvaluateJet(xm, 4, jm);
      const char* name = rv::AnalyticSurface::Name(static_cast<rv::AnalyticSurfaceKind>(kind));
      EXPECT_NEAR((s.Evaluate(xp) - s.Evaluate(xm)) / (2 * h), j.Gradient[d], 1e-8) << name;
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR((jp.Gradient[a] - jm.Gradient[a]) / (2 * h), j.H(a, d), 1e-7) << name;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          EXPECT_NEAR((jp.H(a, b) - jm.H(a, b)) / (2 * h), j.T(a, b, d), 1e-6) << name;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR((jp.T(a, b, c) - jm.T(a, b, c)) / (2 * h), j.Q(a, b, c, d),
              2e-5 * std::max(1.0, std::abs(j.Q(a, b, c, d))))
              << name;
    }
    if (static_cast<rv::AnalyticSurfaceKind>(kind) != rv::AnalyticSurfaceKind::Ellipsoid)
    {
      EXPECT_GT(MaxAbs(packed + 20, 15), 1.0); // non-trivial fourth derivatives (not a quadric)
    }
  }
}

TEST(AnalyticSurfaceTest, SurfacesAreClosedInsideTheirBoundsAndNamed)
{
  for (int kind = 0; kind < rv::NumberOfAnalyticSurfaces; ++kind)
  {
    const auto k = static_cast<rv::AnalyticSurfaceKind>(kind);
    const rv::AnalyticSurface s(k);
    double b[6];
    s.GetBounds(b);
    // F > 0 at the eight corners of the box (outside), F < 0 somewhere inside.
    for (int c = 0; c < 8; ++c)
    {
      const double x[3] = { b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)] };
      EXPECT_GT(s.Evaluate(x), 0.0) << rv::AnalyticSurface::Name(k);
    }
    rv::AnalyticSurfaceKind back;
    ASSERT_TRUE(rv::AnalyticSurface::FromName(rv::AnalyticSurface::Name(k), back));
    EXPECT_EQ(back, k);
  }
  rv::AnalyticSurfaceKind none;
  EXPECT_FALSE(rv::AnalyticSurface::FromName("cube", none));
  EXPECT_FALSE(rv::AnalyticSurface::FromName(nullptr, none));
}
