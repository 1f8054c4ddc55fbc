// SPDX-License-Identifier: BSD-3-Clause
#include "rvJet.h"

#include <gtest/gtest.h>

#include <set>

TEST(JetTest, SymmetricIndicesArePermutationInvariantAndDense)
{
  std::set<int> seen2, seen3, seen4;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
    {
      EXPECT_EQ(rv::Sym2(a, b), rv::Sym2(b, a));
      seen2.insert(rv::Sym2(a, b));
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(rv::Sym3(a, b, c), rv::Sym3(c, a, b));
        EXPECT_EQ(rv::Sym3(a, b, c), rv::Sym3(b, a, c));
        seen3.insert(rv::Sym3(a, b, c));
        for (int d = 0; d < 3; ++d)
        {
          EXPECT_EQ(rv::Sym4(a, b, c, d), rv::Sym4(d, c, b, a));
          EXPECT_EQ(rv::Sym4(a, b, c, d), rv::Sym4(b, a, d, c));
          seen4.insert(rv::Sym4(a, b, c, d));
        }
      }
    }
  EXPECT_EQ(seen2.size(), 6u);
  EXPECT_EQ(seen3.size(), 10u);
  EXPECT_EQ(seen4.size(), 15u);
  EXPECT_EQ(*seen4.rbegin(), 14);
  // The index tables and the Sym functions agree.
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(rv::Sym2(rv::Sym2Indices[i][0], rv::Sym2Indices[i][1]), i);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(rv::Sym3(rv::Sym3Indices[i][0], rv::Sym3Indices[i][1], rv::Sym3Indices[i][2]), i);
  for (int i = 0; i < 15; ++i)
    EXPECT_EQ(rv::Sym4(rv::Sym4Indices[i][0], rv::Sym4Indices[i][1], rv::Sym4Indices[i][2],
                rv::Sym4Indices[i][3]),
      i);
}

TEST(JetTest, PackUnpackRoundTrip)
{
  rv::Jet j;
  double v = 1.0;
  j.Value = v++;
  for (double& x : j.Gradient) x = v++;
  for (double& x : j.Hessian) x = v++;
  for (double& x : j.Third) x = v++;
  for (double& x : j.Fourth) x = v++;
  double packed[35];
  j.Pack(4, packed);
  for (int i = 0; i < 35; ++i)
    EXPECT_EQ(packed[i], i + 1.0);
  rv::Jet k;
  k.Unpack(4, packed);
  EXPECT_EQ(k.Q(2, 2, 2, 2), 35.0);
  EXPECT_EQ(k.T(0, 1, 2), j.T(2, 1, 0));
}

#include "rvPolynomial.h"

#include <random>

// ShiftJet is Taylor's formula: exact for a polynomial of degree <= the jet's order.
TEST(JetTest, ShiftJetIsExactForPolynomialsOfTheJetsDegree)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int order = 1; order <= 4; ++order)
  {
    rv::Polynomial p;
    for (int i = 0; i <= order; ++i)
      for (int j = 0; i + j <= order; ++j)
        for (int k = 0; i + j + k <= order; ++k)
          p.AddTerm(u(rng), i, j, k);
    const double x[3] = { 0.3, -0.2, 0.5 };
    const double d[3] = { 0.07, 0.11, -0.05 };
    const double y[3] = { x[0] + d[0], x[1] + d[1], x[2] + d[2] };
    rv::Jet at, shifted, exact;
    p.EvaluateJet(x, order, at);
    rv::ShiftJet(at, d, order, shifted);
    p.EvaluateJet(y, order, exact);
    EXPECT_NEAR(shifted.Value, exact.Value, 1e-13) << "order " << order;
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(shifted.Gradient[a], exact.Gradient[a], 1e-13) << "order " << order;
    for (int i = 0; order >= 2 && i < 6; ++i)
      EXPECT_NEAR(shifted.Hessian[i], exact.Hessian[i], 1e-12) << "order " << order;
    for (int i = 0; order >= 3 && i < 10; ++i)
      EXPECT_NEAR(shifted.Third[i], exact.Third[i], 1e-12) << "order " << order;
    for (int i = 0; order >= 4 && i < 15; ++i)
      EXPECT_NEAR(shifted.Fourth[i], exact.Fourth[i], 1e-12) << "order " << order;
  }
}
