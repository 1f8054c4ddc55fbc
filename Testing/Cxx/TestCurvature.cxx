// SPDX-License-Identifier: BSD-3-Clause
// Curvatures, directions and their derivatives from F's jet, against closed forms and numerical
// derivatives along curvature lines.
#include "rvCurvature.h"
#include "rvPolynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <random>

namespace
{
rv::JetFunction Eval(const rv::Polynomial& p)
{
  return [&p](const double* x, int order, rv::Jet& j) { p.EvaluateJet(x, order, j); };
}

rv::SurfaceCurvature CurvatureAt(const rv::Polynomial& p, const double x[3], bool second = true)
{
  rv::Jet j;
  p.EvaluateJet(x, 4, j);
  return rv::ComputeCurvature(j, second, 0.0);
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Projects x onto p = 0 (tight tolerance).
void Project(const rv::Polynomial& p, const double x[3], double out[3])
{
  const rv::ProjectionResult r = rv::ProjectOntoSurface(Eval(p), x, 1e-14, 50);
  ASSERT_TRUE(r.Converged);
  for (int a = 0; a < 3; ++a)
    out[a] = r.Point[a];
}

/// Numerical d k/dt and d e/dt along the principal direction (max or min) at surface point x: project
/// x +- h t onto the surface, evaluate there with t aligned to the centre's t.
void NumericalDerivatives(
  const rv::Polynomial& p, const double x[3], bool useMax, double h, double& dk, double& de)
{
  const rv::SurfaceCurvature c = CurvatureAt(p, x);
  const double* t = useMax ? c.TMax : c.TMin;
  double q[2][3];
  double k[2], e[2];
  for (int s = 0; s < 2; ++s)
  {
    const double sign = s == 0 ? 1.0 : -1.0;
    const double y[3] = { x[0] + sign * h * t[0], x[1] + sign * h * t[1], x[2] + sign * h * t[2] };
    Project(p, y, q[s]);
    const rv::SurfaceCurvature cs = CurvatureAt(p, q[s]);
    const double* ts = useMax ? cs.TMax : cs.TMin;
    const double align = Dot(ts, t) < 0 ? -1.0 : 1.0;
    k[s] = useMax ? cs.KMax : cs.KMin;
    e[s] = align * (useMax ? cs.EMax : cs.EMin);
  }
  const double dist = std::sqrt((q[0][0] - q[1][0]) * (q[0][0] - q[1][0]) +
    (q[0][1] - q[1][1]) * (q[0][1] - q[1][1]) + (q[0][2] - q[1][2]) * (q[0][2] - q[1][2]));
  dk = (k[0] - k[1]) / dist;
  de = (e[0] - e[1]) / dist;
}

/// An asymmetric closed quartic with non-zero third derivatives everywhere.
rv::Polynomial Asymmetric()
{
  rv::Polynomial p;
  p.AddTerm(1.0, 2, 0, 0);
  p.AddTerm(2.0, 0, 2, 0);
  p.AddTerm(3.0, 0, 0, 2);
  p.AddTerm(0.3, 3, 0, 0);
  p.AddTerm(-0.4, 1, 2, 0);
  p.AddTerm(0.25, 0, 1, 2);
  p.AddTerm(0.2, 1, 1, 1);
  p.AddTerm(0.5, 4, 0, 0);
  p.AddTerm(0.5, 0, 4, 0);
  p.AddTerm(0.5, 0, 0, 4);
  p.AddTerm(-1.0, 0, 0, 0);
  return p;
}

/// Random points on p = 0 (rays from the origin, projected).
std::vector<std::array<double, 3>> SurfacePoints(const rv::Polynomial& p, int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<std::array<double, 3>> pts;
  while (static_cast<int>(pts.size()) < n)
  {
    double d[3] = { g(rng), g(rng), g(rng) };
    const double len = std::sqrt(Dot(d, d));
    double x[3] = { 0.8 * d[0] / len, 0.8 * d[1] / len, 0.8 * d[2] / len };
    const rv::ProjectionResult r = rv::ProjectOntoSurface(Eval(p), x, 1e-14, 50);
    if (r.Converged)
      pts.push_back({ r.Point[0], r.Point[1], r.Point[2] });
  }
  return pts;
}
} // namespace

TEST(CurvatureTest, SphereHasCurvatureOneOverRAndNoDerivative)
{
  const double R = 2.5;
  const rv::Polynomial sphere = rv::Polynomial::Ellipsoid(R, R, R);
  const double x[3] = { R * 0.6, R * 0.8, 0.0 };
  rv::Jet j;
  sphere.EvaluateJet(x, 4, j);
  const rv::SurfaceCurvature c = rv::ComputeCurvature(j, true, 1e-9);
  EXPECT_NEAR(c.KMax, 1.0 / R, 1e-14);
  EXPECT_NEAR(c.KMin, 1.0 / R, 1e-14);
  EXPECT_NEAR(c.EMax, 0.0, 1e-14);
  EXPECT_NEAR(c.EMin, 0.0, 1e-14);
  EXPECT_FALSE(c.Valid); // umbilic: directions undefined
  EXPECT_NEAR(c.Normal[0], 0.6, 1e-14);
  EXPECT_NEAR(c.Normal[1], 0.8, 1e-14);
}

TEST(CurvatureTest, CylinderHasOneZeroCurvatureAlongItsAxis)
{
  rv::Polynomial cyl; // x^2 + y^2 - R^2
  const double R = 0.5;
  cyl.AddTerm(1, 2, 0, 0);
  cyl.AddTerm(1, 0, 2, 0);
  cyl.AddTerm(-R * R, 0, 0, 0);
  const double x[3] = { 0.3, -0.4, 7.0 };
  const rv::SurfaceCurvature c = CurvatureAt(cyl, x);
  EXPECT_TRUE(c.Valid);
  EXPECT_NEAR(c.KMax, 1.0 / R, 1e-13);
  EXPECT_NEAR(c.KMin, 0.0, 1e-13);
  EXPECT_NEAR(std::abs(c.TMin[2]), 1.0, 1e-13);
  EXPECT_NEAR(std::abs(c.TMax[2]), 0.0, 1e-13);
  EXPECT_NEAR(c.EMax, 0.0, 1e-12);
  EXPECT_NEAR(c.EMin, 0.0, 1e-12);
}

TEST(CurvatureTest, EllipsoidMatchesClosedForms)
{
  const double a = 3, b = 2, c = 1;
  const rv::Polynomial e = rv::Polynomial::Ellipsoid(a, b, c);
  // Vertices: principal curvatures a/b^2, a/c^2 at (a,0,0), directions along the axes.
  const double vx[3] = { a, 0, 0 };
  rv::SurfaceCurvature k = CurvatureAt(e, vx);
  EXPECT_NEAR(k.KMax, a / (c * c), 1e-13);
  EXPECT_NEAR(k.KMin, a / (b * b), 1e-13);
  EXPECT_NEAR(std::abs(k.TMax[2]), 1.0, 1e-13);
  EXPECT_NEAR(std::abs(k.TMin[1]), 1.0, 1e-13);
  const double vz[3] = { 0, 0, c };
  k = CurvatureAt(e, vz);
  EXPECT_NEAR(k.KMax, c / (b * b), 1e-13);
  EXPECT_NEAR(k.KMin, c / (a * a), 1e-13);
  // Everywhere: Gaussian K = 1/(a^2 b^2 c^2 h^4), mean H = (a^2+b^2+c^2-|x|^2)/(2 a^2 b^2 c^2 h^3),
  // h^2 = x^2/a^4 + y^2/b^4 + z^2/c^4.
  for (const auto& p : SurfacePoints(e, 200, 5))
  {
    const double x = p[0], y = p[1], z = p[2];
    const double h = std::sqrt(x * x / std::pow(a, 4) + y * y / std::pow(b, 4) + z * z / std::pow(c, 4));
    const double K = 1.0 / (a * a * b * b * c * c * std::pow(h, 4));
    const double H = (a * a + b * b + c * c - x * x - y * y - z * z) / (2 * a * a * b * b * c * c * std::pow(h, 3));
    const rv::SurfaceCurvature s = CurvatureAt(e, p.data());
    EXPECT_NEAR(s.KMax * s.KMin, K, 1e-12 * std::abs(K) + 1e-13);
    EXPECT_NEAR(0.5 * (s.KMax + s.KMin), H, 1e-12 * std::abs(H) + 1e-13);
    EXPECT_GE(s.KMax, s.KMin);
  }
}

TEST(CurvatureTest, ParabolicCylinderCrestHasTheSignOfFormula2ForOutwardNormals)
{
  // F = z + x^2/2: outside above, a crest along x = 0. Along t = +x, k decreases away from the crest,
  // so e > 0 for x < 0; closed form e = -3x / (1 + x^2)^3 (algorithm notes, Section 8).
  rv::Polynomial p;
  p.AddTerm(1, 0, 0, 1);
  p.AddTerm(0.5, 2, 0, 0);
  for (double x : { -0.7, -0.2, 0.3, 0.9 })
  {
    const double pt[3] = { x, 0.4, -0.5 * x * x };
    const rv::SurfaceCurvature c = CurvatureAt(p, pt);
    const double sign = c.TMax[0] > 0 ? 1.0 : -1.0; // orient t_max along +x
    EXPECT_NEAR(sign * c.EMax, -3 * x / std::pow(1 + x * x, 3), 1e-12) << x;
    EXPECT_NEAR(c.KMax, 1.0 / std::pow(1 + x * x, 1.5), 1e-12);
  }
}

TEST(CurvatureTest, DerivativesMatchNumericalDerivativesAlongCurvatureLines)
{
  const rv::Polynomial surfaces[2] = { rv::Polynomial::DodecahedronLike(), Asymmetric() };
  for (int s = 0; s < 2; ++s)
  {
    const rv::Polynomial& p = surfaces[s];
    int checked = 0;
    double worstE = 0, worstDE = 0;
    for (const auto& x : SurfacePoints(p, 150, 17 + s))
    {
      const rv::SurfaceCurvature c = CurvatureAt(p, x.data());
      // Skip near-umbilic points, where directions (and hence the numerical reference) are unstable.
      if (c.KMax - c.KMin < 0.05 * (std::abs(c.KMax) + std::abs(c.KMin)))
        continue;
      for (int m = 0; m < 2; ++m)
      {
        double dk, de;
        NumericalDerivatives(p, x.data(), m == 0, 3e-5, dk, de);
        const double e = m == 0 ? c.EMax : c.EMin;
        const double d2 = m == 0 ? c.DEMax : c.DEMin;
        EXPECT_NEAR(e, dk, 1e-5 * (1 + std::abs(e))) << "surface " << s << " max " << (m == 0);
        EXPECT_NEAR(d2, de, 1e-4 * (1 + std::abs(d2))) << "surface " << s << " max " << (m == 0);
        worstE = std::max(worstE, std::abs(e - dk) / (1 + std::abs(e)));
        worstDE = std::max(worstDE, std::abs(d2 - de) / (1 + std::abs(d2)));
      }
      ++checked;
    }
    EXPECT_GT(checked, 100);
    std::cout << "surface " << s << ": " << checked << " points, worst relative error e "
              << worstE << ", de/dt " << worstDE << "\n";
  }
}

TEST(CurvatureTest, FrameIsOrthonormalAndRightHanded)
{
  const rv::Polynomial p = Asymmetric();
  for (const auto& x : SurfacePoints(p, 100, 3))
  {
    const rv::SurfaceCurvature c = CurvatureAt(p, x.data());
    EXPECT_GE(c.KMax, c.KMin);
    EXPECT_NEAR(Dot(c.Normal, c.Normal), 1.0, 1e-13);
    EXPECT_NEAR(Dot(c.TMax, c.TMax), 1.0, 1e-13);
    EXPECT_NEAR(Dot(c.TMin, c.TMin), 1.0, 1e-13);
    EXPECT_NEAR(Dot(c.TMax, c.Normal), 0.0, 1e-13);
    EXPECT_NEAR(Dot(c.TMin, c.Normal), 0.0, 1e-13);
    EXPECT_NEAR(Dot(c.TMax, c.TMin), 0.0, 1e-13);
    const double cross[3] = { c.Normal[1] * c.TMax[2] - c.Normal[2] * c.TMax[1],
      c.Normal[2] * c.TMax[0] - c.Normal[0] * c.TMax[2],
      c.Normal[0] * c.TMax[1] - c.Normal[1] * c.TMax[0] };
    EXPECT_NEAR(Dot(cross, c.TMin), 1.0, 1e-13); // t_min = n x t_max
    // The curvature along t_max is k_max: t^T H t / |grad F|.
    rv::Jet j;
    p.EvaluateJet(x.data(), 2, j);
    double tHt = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        tHt += c.TMax[a] * j.H(a, b) * c.TMax[b];
    EXPECT_NEAR(tHt / std::sqrt(Dot(j.Gradient.data(), j.Gradient.data())), c.KMax, 1e-12);
  }
}

TEST(CurvatureTest, FlippingTheOrientationNegatesCurvaturesAndSwapsMaxAndMin)
{
  const rv::Polynomial p = Asymmetric();
  rv::Polynomial q; // -p
  for (const auto& t : p.GetTerms())
    q.AddTerm(-t.Coefficient, t.Powers[0], t.Powers[1], t.Powers[2]);
  for (const auto& x : SurfacePoints(p, 100, 9))
  {
    const rv::SurfaceCurvature a = CurvatureAt(p, x.data());
    const rv::SurfaceCurvature b = CurvatureAt(q, x.data());
    EXPECT_NEAR(b.KMax, -a.KMin, 1e-12);
    EXPECT_NEAR(b.KMin, -a.KMax, 1e-12);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(b.Normal[c], -a.Normal[c], 1e-14);
      // e t is independent of t's sign: e'_max t'_max = -e_min t_min, and likewise for max.
      EXPECT_NEAR(b.EMax * b.TMax[c], -a.EMin * a.TMin[c], 1e-10 * (1 + std::abs(a.EMin)));
      EXPECT_NEAR(b.EMin * b.TMin[c], -a.EMax * a.TMax[c], 1e-10 * (1 + std::abs(a.EMax)));
    }
    EXPECT_NEAR(b.DEMax, -a.DEMin, 1e-9 * (1 + std::abs(a.DEMin)));
    EXPECT_NEAR(b.DEMin, -a.DEMax, 1e-9 * (1 + std::abs(a.DEMax)));
  }
}

TEST(CurvatureTest, RotatingTheSurfaceRotatesTheFrameAndKeepsTheScalars)
{
  const rv::Polynomial p = Asymmetric();
  // R = rotation by pi/4 about x then about z (the paper's Fig. 6 test).
  const double c4 = std::cos(M_PI / 4), s4 = std::sin(M_PI / 4);
  const double Rx[3][3] = { { 1, 0, 0 }, { 0, c4, -s4 }, { 0, s4, c4 } };
  const double Rz[3][3] = { { c4, -s4, 0 }, { s4, c4, 0 }, { 0, 0, 1 } };
  double R[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        R[i][j] += Rz[i][k] * Rx[k][j];
  // Jet of G(y) = F(R^T y) at y = R x: tensors rotate by R in every index.
  for (const auto& x : SurfacePoints(p, 50, 21))
  {
    rv::Jet j, r;
    p.EvaluateJet(x.data(), 4, j);
    r.Value = j.Value;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i)
        r.Gradient[a] += R[a][i] * j.Gradient[i];
    for (int s = 0; s < 6; ++s)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          r.Hessian[s] += R[rv::Sym2Indices[s][0]][i] * R[rv::Sym2Indices[s][1]][k] * j.H(i, k);
    for (int s = 0; s < 10; ++s)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            r.Third[s] += R[rv::Sym3Indices[s][0]][i] * R[rv::Sym3Indices[s][1]][k] *
              R[rv::Sym3Indices[s][2]][l] * j.T(i, k, l);
    for (int s = 0; s < 15; ++s)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            for (int m = 0; m < 3; ++m)
              r.Fourth[s] += R[rv::Sym4Indices[s][0]][i] * R[rv::Sym4Indices[s][1]][k] *
                R[rv::Sym4Indices[s][2]][l] * R[rv::Sym4Indices[s][3]][m] * j.Q(i, k, l, m);
    const rv::SurfaceCurvature a = rv::ComputeCurvature(j, true, 0.0);
    const rv::SurfaceCurvature b = rv::ComputeCurvature(r, true, 0.0);
    EXPECT_NEAR(a.KMax, b.KMax, 1e-12);
    EXPECT_NEAR(a.KMin, b.KMin, 1e-12);
    EXPECT_NEAR(a.DEMax, b.DEMax, 1e-9 * (1 + std::abs(a.DEMax)));
    EXPECT_NEAR(a.DEMin, b.DEMin, 1e-9 * (1 + std::abs(a.DEMin)));
    for (int q = 0; q < 3; ++q)
    {
      double rt = 0, rn = 0;
      for (int i = 0; i < 3; ++i)
      {
        rt += R[q][i] * a.EMax * a.TMax[i];
        rn += R[q][i] * a.Normal[i];
      }
      EXPECT_NEAR(b.EMax * b.TMax[q], rt, 1e-10 * (1 + std::abs(a.EMax)));
      EXPECT_NEAR(b.Normal[q], rn, 1e-13);
    }
  }
}

TEST(CurvatureTest, FiniteDifferenceJetApproximatesTheAnalyticJet)
{
  const rv::Polynomial p = Asymmetric();
  auto value = [&p](const double* x) { return p.Evaluate(x); };
  auto gradient = [&p](const double* x, double* g)
  {
    rv::Jet j;
    p.EvaluateJet(x, 1, j);
    g[0] = j.Gradient[0];
    g[1] = j.Gradient[1];
    g[2] = j.Gradient[2];
  };
  const double x[3] = { 0.3, -0.2, 0.4 };
  rv::Jet exact, fd;
  p.EvaluateJet(x, 4, exact);
  rv::FiniteDifferenceJet(value, gradient, x, 1e-3, 4, fd);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(fd.Hessian[i], exact.Hessian[i], 1e-5);
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(fd.Third[i], exact.Third[i], 1e-5);
  for (int i = 0; i < 15; ++i)
    EXPECT_NEAR(fd.Fourth[i], exact.Fourth[i], 1e-4);
}

// The Taylor-shifted first Newton step (SurfacePointParameters::TaylorRadius) against evaluating at
// the projected point, from starts within 10 tolerances of the Fig. 5 and the asymmetric surface
// (non-zero 3rd and 4th derivatives, so the shift is not exact).
TEST(CurvatureTest, TaylorShiftedStepMatchesEvaluatingAtTheProjection)
{
  const rv::Polynomial surfaces[2] = { rv::Polynomial::DodecahedronLike(), Asymmetric() };
  for (int s = 0; s < 2; ++s)
  {
    const rv::Polynomial& p = surfaces[s];
    rv::SurfacePointParameters exact;
    exact.Tolerance = 1e-4 * 2.0 / (20.0 * std::sqrt(3.0)); // the filter's default for a unit-ish box
    exact.SecondDerivatives = true;
    rv::SurfacePointParameters shifted = exact;
    shifted.TaylorRadius = 10.0 * exact.Tolerance;
    std::mt19937 rng(5 + s);
    std::uniform_real_distribution<double> offset(-8.0, 8.0);
    double worstK = 0.0, worstE = 0.0, worstDE = 0.0;
    int compared = 0;
    for (const auto& x : SurfacePoints(p, 150, 31 + s))
    {
      // Start off the surface along the normal by up to 8 tolerances.
      rv::Jet j;
      p.EvaluateJet(x.data(), 1, j);
      const double g = std::sqrt(Dot(j.Gradient.data(), j.Gradient.data()));
      const double t = offset(rng) * exact.Tolerance;
      const double start[3] = { x[0] + t * j.Gradient[0] / g, x[1] + t * j.Gradient[1] / g,
        x[2] + t * j.Gradient[2] / g };
      const rv::SurfacePoint a = rv::EvaluateSurfacePoint(Eval(p), start, exact);
      const rv::SurfacePoint b = rv::EvaluateSurfacePoint(Eval(p), start, shifted);
      ASSERT_TRUE(a.Projection.Converged && b.Projection.Converged);
      const rv::SurfaceCurvature &ca = a.Curvature, &cb = b.Curvature;
      if (ca.KMax - ca.KMin < 0.05 * (std::abs(ca.KMax) + std::abs(ca.KMin)))
        continue; // near umbilics the directions, hence e, are unstable
      const double k = std::abs(ca.KMax) + std::abs(ca.KMin);
      worstK = std::max({ worstK, std::abs(ca.KMax - cb.KMax) / k, std::abs(ca.KMin - cb.KMin) / k });
      const double e = std::abs(ca.EMax) + std::abs(ca.EMin) + k;
      worstE = std::max({ worstE, std::abs(ca.EMax - cb.EMax) / e, std::abs(ca.EMin - cb.EMin) / e });
      const double de = std::abs(ca.DEMax) + std::abs(ca.DEMin) + k;
      worstDE =
        std::max({ worstDE, std::abs(ca.DEMax - cb.DEMax) / de, std::abs(ca.DEMin - cb.DEMin) / de });
      ++compared;
    }
    std::cout << "surface " << s << ": " << compared << " points, worst relative difference k "
              << worstK << ", e " << worstE << ", de/dt " << worstDE << "\n";
    EXPECT_GT(compared, 100);
    EXPECT_LT(worstK, 1e-5);
    EXPECT_LT(worstE, 1e-4);
    EXPECT_LT(worstDE, 1e-3);
  }
}
