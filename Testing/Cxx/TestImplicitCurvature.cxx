// SPDX-License-Identifier: BSD-3-Clause
// vtkImplicitCurvature: closed forms through the filter, the finite-difference fallback, the fit path,
// invariants and bad input.
#include "rvTestUtilities.h"

#include "rvCurvature.h"
#include "rvPolynomial.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkImplicitCurvature.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExtractor.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadric.h"
#include "vtkSMPTools.h"
#include "vtkSphere.h"

#include <cmath>
#include <limits>

using ImplicitCurvatureTest = rvtest::Test;
namespace names = vtkRidgeValleyArrayNames;

namespace
{
vtkDataArray* Array(vtkPolyData* p, const char* name)
{
  vtkDataArray* a = p->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

/// Closed-form Gaussian and mean curvature of the ellipsoid (a, b, c) at a surface point.
void EllipsoidKH(const double abc[3], const double x[3], double& K, double& H)
{
  const double a2 = abc[0] * abc[0], b2 = abc[1] * abc[1], c2 = abc[2] * abc[2];
  const double h = std::sqrt(x[0] * x[0] / (a2 * a2) + x[1] * x[1] / (b2 * b2) + x[2] * x[2] / (c2 * c2));
  K = 1.0 / (a2 * b2 * c2 * std::pow(h, 4));
  H = (a2 + b2 + c2 - x[0] * x[0] - x[1] * x[1] - x[2] * x[2]) / (2 * a2 * b2 * c2 * std::pow(h, 3));
}
} // namespace

TEST_F(ImplicitCurvatureTest, AnalyticEllipsoidThroughTheFilter)
{
  const double abc[3] = { 1.0, 0.7, 0.5 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(abc[0], abc[1], abc[2], 4);
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToEllipsoid(abc[0], abc[1], abc[2]);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetImplicitFunction(f);
  curv->ProjectPointsOn();
  curv->ComputeSecondDerivativesOn();
  curv->Update();
  vtkPolyData* out = curv->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  vtkDataArray* kmax = Array(out, names::MaxCurvature);
  vtkDataArray* kmin = Array(out, names::MinCurvature);
  vtkDataArray* valid = Array(out, names::IsValid);
  ASSERT_TRUE(Array(out, names::MaxCurvatureSecondDerivative));
  ASSERT_TRUE(out->GetPointData()->GetNormals());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(valid->GetComponent(i, 0), 1.0) << i;
    double x[3], K, H;
    out->GetPoint(i, x); // projected (ProjectPoints on)
    EllipsoidKH(abc, x, K, H);
    const double k1 = kmax->GetComponent(i, 0), k2 = kmin->GetComponent(i, 0);
    EXPECT_GE(k1, k2);
    EXPECT_NEAR(k1 * k2, K, 1e-9 * K);
    EXPECT_NEAR(0.5 * (k1 + k2), H, 1e-9 * H);
  }
  EXPECT_EQ(curv->GetNumberOfInvalidPoints(), 0);
}

TEST_F(ImplicitCurvatureTest, SphereIsUmbilicEverywhereWithCurvatureOneOverR)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(2, 2, 2, 3);
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToSphere(2.0);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetImplicitFunction(f);
  rvtest::ScopedExpectMessages expect;
  curv->Update();
  EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All(); // one summary, not one per vertex
  EXPECT_TRUE(expect.HasWarning("umbilic")) << expect.All();
  vtkPolyData* out = curv->GetOutput();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_NEAR(Array(out, names::MaxCurvature)->GetComponent(i, 0), 0.5, 1e-12);
    EXPECT_NEAR(Array(out, names::MinCurvature)->GetComponent(i, 0), 0.5, 1e-12);
    EXPECT_EQ(Array(out, names::IsValid)->GetComponent(i, 0), 0.0);
    EXPECT_TRUE(std::isnan(Array(out, names::MaxCurvatureDerivative)->GetComponent(i, 0)));
  }
}

TEST_F(ImplicitCurvatureTest, FiniteDifferenceFallbackForPlainImplicitFunctions)
{
  // vtkQuadric is a plain vtkImplicitFunction: second and third derivatives come from finite
  // differences of its gradient; compare with the exact polynomial ellipsoid.
  const double abc[3] = { 1.0, 0.8, 0.6 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(abc[0], abc[1], abc[2], 3);
  vtkNew<vtkQuadric> quadric;
  quadric->SetCoefficients(1 / (abc[0] * abc[0]), 1 / (abc[1] * abc[1]), 1 / (abc[2] * abc[2]), 0, 0,
    0, 0, 0, 0, -1);
  vtkNew<vtkPolynomialImplicitFunction> exact;
  exact->SetToEllipsoid(abc[0], abc[1], abc[2]);
  vtkNew<vtkImplicitCurvature> fd, an;
  fd->SetInputData(mesh);
  fd->SetImplicitFunction(quadric);
  fd->Update();
  an->SetInputData(mesh);
  an->SetImplicitFunction(exact);
  an->Update();
  for (const char* name : { names::MaxCurvature, names::MinCurvature })
  {
    vtkDataArray* a = Array(fd->GetOutput(), name);
    vtkDataArray* b = Array(an->GetOutput(), name);
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      EXPECT_NEAR(a->GetComponent(i, 0), b->GetComponent(i, 0), 1e-6) << name;
  }
  // A quadric has zero third derivatives: e is (numerically) what the exact e is.
  vtkDataArray* e1 = Array(fd->GetOutput(), names::MaxCurvatureDerivative);
  vtkDataArray* e2 = Array(an->GetOutput(), names::MaxCurvatureDerivative);
  vtkDataArray* t1 = Array(fd->GetOutput(), names::MaxDirection);
  vtkDataArray* t2 = Array(an->GetOutput(), names::MaxDirection);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    t1->GetTuple(i, a);
    t2->GetTuple(i, b);
    const double sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0 ? -1 : 1;
    EXPECT_NEAR(sign * e1->GetComponent(i, 0), e2->GetComponent(i, 0), 1e-4);
  }
}

TEST_F(ImplicitCurvatureTest, FittedEllipsoidReproducesAnalyticCurvaturesAndDerivatives)
{
  // ~1.6e5 vertices: the fitted function's k and e against the analytic ellipsoid's.
  const double abc[3] = { 1.0, 0.75, 0.5 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(abc[0], abc[1], abc[2], 7);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetFitConnection(fitter->GetOutputPort());
  curv->ProjectPointsOn();
  curv->Update();
  vtkPolyData* out = curv->GetOutput();
  const rv::Polynomial exact = rv::Polynomial::Ellipsoid(abc[0], abc[1], abc[2]);
  vtkDataArray* kmax = Array(out, names::MaxCurvature);
  vtkDataArray* kmin = Array(out, names::MinCurvature);
  vtkDataArray* emax = Array(out, names::MaxCurvatureDerivative);
  vtkDataArray* tmax = Array(out, names::MaxDirection);
  vtkDataArray* valid = Array(out, names::IsValid);
  double maxRelK = 0, sumRelK = 0, sumAbsE = 0, sumE = 0, maxAbsE = 0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (valid->GetComponent(i, 0) != 1.0)
      continue;
    double x[3];
    out->GetPoint(i, x);
    // Exact values at the projected point's closest point on the ellipsoid (offset ~1e-6).
    rv::JetFunction ev = [&](const double* y, int o, rv::Jet& j) { exact.EvaluateJet(y, o, j); };
    const rv::ProjectionResult p = rv::ProjectOntoSurface(ev, x, 1e-14, 30);
    rv::Jet j;
    exact.EvaluateJet(p.Point, 3, j);
    const rv::SurfaceCurvature c = rv::ComputeCurvature(j, false, 0.0);
    if (c.KMax - c.KMin < 0.1 * c.KMax)
      continue; // near the umbilics the directions (and e) are ill-defined
    const double r1 = std::abs(kmax->GetComponent(i, 0) - c.KMax) / c.KMax;
    const double r2 = std::abs(kmin->GetComponent(i, 0) - c.KMin) / c.KMin;
    maxRelK = std::max(maxRelK, std::max(r1, r2));
    sumRelK += 0.5 * (r1 + r2);
    double t[3];
    tmax->GetTuple(i, t);
    const double sign = t[0] * c.TMax[0] + t[1] * c.TMax[1] + t[2] * c.TMax[2] < 0 ? -1 : 1;
    const double de = std::abs(sign * emax->GetComponent(i, 0) - c.EMax);
    sumAbsE += de;
    maxAbsE = std::max(maxAbsE, de);
    sumE += std::abs(c.EMax);
    ++count;
  }
  ASSERT_GT(count, out->GetNumberOfPoints() / 2);
  const double meanRelK = sumRelK / count;
  const double relE = sumAbsE / sumE; // mean |e error| relative to mean |e|
  std::cout << "fitted ellipsoid (" << out->GetNumberOfPoints() << " vertices, "
            << fitter->GetImplicitFunction()->GetNumberOfLevels() << " levels): k relative error mean "
            << meanRelK << " max " << maxRelK << "; e_max error mean " << sumAbsE / count << " max "
            << maxAbsE << " (mean |e_max| " << sumE / count << ", relative " << relE << ")\n";
  // Measured with the defaults: k mean 2.0e-4, max 1.8e-3; e_max 1.4 % of mean |e_max|.
  EXPECT_LT(meanRelK, 5e-4);
  EXPECT_LT(maxRelK, 5e-3);
  EXPECT_LT(relE, 0.03);
}

TEST_F(ImplicitCurvatureTest, FlippedOrientationSwapsMaxAndMin)
{
  vtkNew<vtkPolynomialImplicitFunction> f, g;
  f->SetToDodecahedronLike();
  const double bounds[6] = { -1.2, 1.2, -1.2, 1.2, -1.2, 1.2 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, bounds, 30);
  for (const auto& t : f->GetPolynomial().GetTerms())
    g->AddTerm(-t.Coefficient, t.Powers[0], t.Powers[1], t.Powers[2]);
  vtkNew<vtkImplicitCurvature> a, b;
  a->SetInputData(mesh);
  a->SetImplicitFunction(f);
  b->SetInputData(mesh);
  b->SetImplicitFunction(g);
  a->Update();
  b->Update();
  vtkPolyData* A = a->GetOutput();
  vtkPolyData* B = b->GetOutput();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    if (Array(A, names::IsValid)->GetComponent(i, 0) != 1.0)
      continue;
    EXPECT_NEAR(Array(B, names::MaxCurvature)->GetComponent(i, 0),
      -Array(A, names::MinCurvature)->GetComponent(i, 0), 1e-9);
    EXPECT_NEAR(Array(B, names::MinCurvature)->GetComponent(i, 0),
      -Array(A, names::MaxCurvature)->GetComponent(i, 0), 1e-9);
  }
}

TEST_F(ImplicitCurvatureTest, SameResultWithOneAndTwoThreads)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 5);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  auto run = [&](int threads)
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(mesh);
    curv->SetFitConnection(fitter->GetOutputPort());
    curv->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(curv->GetOutput());
    return out;
  };
  auto one = run(1);
  auto two = run(2);
  vtkSMPTools::Initialize(2);
  for (const char* name : { names::MaxCurvature, names::MinCurvature, names::MaxCurvatureDerivative })
  {
    vtkDataArray* a = Array(one, name);
    vtkDataArray* b = Array(two, name);
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      ASSERT_EQ(a->GetComponent(i, 0), b->GetComponent(i, 0)) << name << " " << i;
  }
}

TEST_F(ImplicitCurvatureTest, BadInputIsReportedClearly)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 0.8, 0.6, 2);
  {
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(mesh);
    rvtest::ScopedExpectMessages expect;
    curv->Update();
    EXPECT_TRUE(expect.HasError("No implicit surface")) << expect.All();
    EXPECT_EQ(curv->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkPolynomialImplicitFunction> f;
    f->SetToSphere(1);
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(empty);
    curv->SetImplicitFunction(f);
    rvtest::ScopedExpectMessages expect;
    curv->Update();
    EXPECT_TRUE(expect.HasError("no points")) << expect.All();
  }
  {
    // A NaN vertex and a vertex far from the surface: invalid, one summary warning, the rest fine.
    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(mesh);
    bad->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    vtkNew<vtkPolynomialImplicitFunction> f;
    f->SetToEllipsoid(1, 0.8, 0.6);
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(bad);
    curv->SetImplicitFunction(f);
    rvtest::ScopedExpectMessages expect;
    curv->Update();
    EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All();
    EXPECT_TRUE(expect.HasWarning("1 with non-finite coordinates")) << expect.All();
    EXPECT_EQ(Array(curv->GetOutput(), names::IsValid)->GetComponent(0, 0), 0.0);
    EXPECT_EQ(Array(curv->GetOutput(), names::IsValid)->GetComponent(1, 0), 1.0);
    EXPECT_EQ(curv->GetNumberOfInvalidPoints(), 1);
  }
}


TEST_F(ImplicitCurvatureTest, SecondDerivativesAtCrossingsOnlyGiveTheSameLines)
{
  // de/dt only where the extractor's analytic test reads it: the same values there as a full run,
  // NaN elsewhere, and, with exact jets (the other arrays are then the same too), the same lines.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, rvtest::Figure5Bounds, 60);
  vtkSmartPointer<vtkPolyData> out[2];
  vtkSmartPointer<vtkPolyData> lines[2];
  vtkIdType evaluated[2];
  for (int only = 0; only < 2; ++only)
  {
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(mesh);
    curv->SetImplicitFunction(f);
    curv->ComputeSecondDerivativesOn();
    curv->SetSecondDerivativesAtCrossingsOnly(only == 1);
    vtkNew<vtkRidgeValleyExtractor> extract;
    extract->SetInputConnection(curv->GetOutputPort());
    extract->SetDerivativeTest(1);
    extract->Update();
    out[only] = curv->GetOutput();
    lines[only] = extract->GetOutput();
    evaluated[only] = curv->GetNumberOfSecondDerivativePoints();
  }
  const vtkIdType n = mesh->GetNumberOfPoints();
  EXPECT_EQ(evaluated[0], n);
  std::cout << "de/dt at " << evaluated[1] << " of " << n << " vertices\n";
  EXPECT_GT(evaluated[1], 0);
  EXPECT_LT(evaluated[1], n / 3);
  for (const char* name : { names::MaxCurvatureSecondDerivative, names::MinCurvatureSecondDerivative })
  {
    vtkDataArray* full = out[0]->GetPointData()->GetArray(name);
    vtkDataArray* some = out[1]->GetPointData()->GetArray(name);
    ASSERT_NE(full, nullptr);
    ASSERT_NE(some, nullptr);
    vtkIdType finite = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (std::isfinite(some->GetTuple1(i)))
      {
        ++finite;
        ASSERT_EQ(some->GetTuple1(i), full->GetTuple1(i)) << name << " " << i;
      }
    }
    EXPECT_EQ(finite, evaluated[1]) << name;
  }
  rvtest::ExpectSameLines(lines[0], lines[1]);
}

TEST_F(ImplicitCurvatureTest, SecondDerivativesAtCrossingsOnlyGiveTheSameLinesForTheEitherTest)
{
  // The defaults of both stages: de/dt only on candidate edges, which the Either test reads (at
  // every crossing, for rv::SupportedLines); the lines equal those of de/dt at every vertex.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, rvtest::Figure5Bounds, 60);
  vtkSmartPointer<vtkPolyData> lines[2];
  vtkIdType evaluated[2];
  for (int only = 0; only < 2; ++only)
  {
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(mesh);
    curv->SetImplicitFunction(f);
    curv->SetSecondDerivativesAtCrossingsOnly(only == 1);
    vtkNew<vtkRidgeValleyExtractor> extract; // default test: Either
    extract->SetInputConnection(curv->GetOutputPort());
    extract->Update();
    lines[only] = extract->GetOutput();
    evaluated[only] = curv->GetNumberOfSecondDerivativePoints();
  }
  std::cout << "de/dt at " << evaluated[1] << " of " << evaluated[0] << " vertices\n";
  EXPECT_GT(evaluated[1], 0);
  EXPECT_LT(evaluated[1], evaluated[0] / 3);
  rvtest::ExpectSameLines(lines[0], lines[1]);
}

TEST_F(ImplicitCurvatureTest, DifferencedFourthDerivativesGiveTheExactSecondDerivatives)
{
  // de/dt of a CS-RBF fit (the Fig. 5 surface, 60^3 grid) from differenced 4th derivatives against
  // the exact 4th-order evaluation, at the vertices where the analytic test reads it.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, rvtest::Figure5Bounds, 60);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  vtkSmartPointer<vtkPolyData> out[2];
  for (int differenced = 0; differenced < 2; ++differenced)
  {
    vtkNew<vtkImplicitCurvature> curv;
    curv->SetInputData(mesh);
    curv->SetFitConnection(fitter->GetOutputPort());
    curv->ComputeSecondDerivativesOn();
    curv->SecondDerivativesAtCrossingsOnlyOn();
    curv->SetDifferencedFourthDerivatives(differenced == 1);
    curv->Update();
    out[differenced] = curv->GetOutput();
  }
  for (const char* name : { names::MaxCurvatureSecondDerivative, names::MinCurvatureSecondDerivative })
  {
    vtkDataArray* exact = out[0]->GetPointData()->GetArray(name);
    vtkDataArray* differenced = out[1]->GetPointData()->GetArray(name);
    ASSERT_NE(exact, nullptr);
    ASSERT_NE(differenced, nullptr);
    double maxError = 0.0, scale = 0.0;
    vtkIdType count = 0, signs = 0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      const double a = exact->GetTuple1(i), b = differenced->GetTuple1(i);
      ASSERT_EQ(std::isfinite(a), std::isfinite(b)) << i;
      if (!std::isfinite(a))
        continue;
      maxError = std::max(maxError, std::abs(a - b));
      scale = std::max(scale, std::abs(a));
      signs += (a > 0) != (b > 0) ? 1 : 0;
      ++count;
    }
    std::cout << name << ": " << count << " vertices, max |differenced - exact| " << maxError
              << " (max |de/dt| " << scale << "), " << signs << " sign changes\n";
    // Measured: 0.047 (max |de/dt| 13,408) and 0.044 (573), no sign change; the error is O(h) with
    // the step h (sigma / 400: 4.1, sigma / 2000: 0.62): the C^4 kernel's 5th derivatives jump at
    // its centres.
    ASSERT_GT(count, 100);
    EXPECT_EQ(signs, 0);
    EXPECT_LT(maxError, 1e-3 * scale);
  }
}
