// SPDX-License-Identifier: BSD-3-Clause
// The multi-level CS-RBF fit: accuracy against analytic surfaces, determinism, smoothing, bad input.
#include "rvTestUtilities.h"

#include "rvCSRBFModel.h"
#include "rvPrincipalExtents.h"
#include "rvProjection.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkAnalyticSurfaceFunction.h"
#include "vtkAnalyticSurfaceMeshes.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyArrayNames.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSMPTools.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <limits>
#include <random>

using CSRBFFitterTest = rvtest::Test;

namespace
{
struct FitErrors
{
  double MaxDistance = 0.0;     ///< max over vertices of |projection - analytic surface|
  double MaxNormalAngle = 0.0;  ///< degrees
  double MeanNormalAngle = 0.0; ///< degrees
  double MaxResidual = 0.0;     ///< max |F| / |grad F| at the input vertices
  int NotConverged = 0;
};

/// Distance from x to the ellipsoid (a, b, c), by Newton steps on G = sum x_i^2/a_i^2 - 1 (exact to
/// second order in the offset, ample for offsets of 1e-3 of the size).
double EllipsoidDistance(const double x[3], const double abc[3], double normal[3])
{
  double p[3] = { x[0], x[1], x[2] };
  for (int it = 0; it < 20; ++it)
  {
    double g = -1.0, grad[3];
    for (int a = 0; a < 3; ++a)
    {
      g += p[a] * p[a] / (abc[a] * abc[a]);
      grad[a] = 2 * p[a] / (abc[a] * abc[a]);
    }
    const double g2 = grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2];
    for (int a = 0; a < 3; ++a)
      p[a] -= g * grad[a] / g2;
  }
  double len = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    normal[a] = 2 * p[a] / (abc[a] * abc[a]);
    len += normal[a] * normal[a];
  }
  len = std::sqrt(len);
  for (int a = 0; a < 3; ++a)
    normal[a] /= len;
  return std::sqrt((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) +
    (x[2] - p[2]) * (x[2] - p[2]));
}

FitErrors MeasureFit(vtkCSRBFImplicitFunction* f, vtkPolyData* mesh, const double abc[3])
{
  FitErrors e;
  auto model = f->GetModel();
  const int level = f->GetEffectiveEvaluationLevel();
  rv::JetFunction eval = [&](const double* x, int order, rv::Jet& j)
  { model->EvaluateJet(x, order, j, level); };
  double sumAngle = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double v[3];
    mesh->GetPoint(i, v);
    rv::Jet j;
    eval(v, 1, j);
    const double g = std::sqrt(j.Gradient[0] * j.Gradient[0] + j.Gradient[1] * j.Gradient[1] +
      j.Gradient[2] * j.Gradient[2]);
    e.MaxResidual = std::max(e.MaxResidual, std::abs(j.Value) / g);
    const rv::ProjectionResult p = rv::ProjectOntoSurface(eval, v, 1e-10, 20);
    if (!p.Converged)
    {
      ++e.NotConverged;
      continue;
    }
    double n[3];
    e.MaxDistance = std::max(e.MaxDistance, EllipsoidDistance(p.Point, abc, n));
    eval(p.Point, 1, j);
    double dot = 0.0, len = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      dot += j.Gradient[a] * n[a];
      len += j.Gradient[a] * j.Gradient[a];
    }
    const double angle = std::acos(std::min(1.0, dot / std::sqrt(len))) * 180.0 / M_PI;
    e.MaxNormalAngle = std::max(e.MaxNormalAngle, angle);
    sumAngle += angle;
  }
  e.MeanNormalAngle = sumAngle / mesh->GetNumberOfPoints();
  return e;
}

/// Distance of the fitted zero set, polygonised independently on a grid, to the analytic ellipsoid:
/// the other direction of the Hausdorff distance (also catches spurious sheets inside the box).
double ZeroSetToEllipsoid(vtkCSRBFImplicitFunction* f, const double abc[3], int n)
{
  const double m = 1.3;
  const double bounds[6] = { -m * abc[0], m * abc[0], -m * abc[1], m * abc[1], -m * abc[2],
    m * abc[2] };
  vtkSmartPointer<vtkPolyData> zero = rvtest::MeshImplicit(f, bounds, n);
  double worst = 0.0;
  for (vtkIdType i = 0; i < zero->GetNumberOfPoints(); ++i)
  {
    double x[3], nrm[3];
    zero->GetPoint(i, x);
    worst = std::max(worst, EllipsoidDistance(x, abc, nrm));
  }
  EXPECT_GT(zero->GetNumberOfPoints(), 1000);
  return worst;
}

double MeanEdgeLength(vtkPolyData* mesh)
{
  double sum = 0.0;
  vtkIdType count = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  auto polys = mesh->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(npts, pts))
  {
    for (vtkIdType q = 0; q < npts; ++q)
    {
      double a[3], b[3];
      mesh->GetPoint(pts[q], a);
      mesh->GetPoint(pts[(q + 1) % npts], b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return sum / count;
}
} // namespace

TEST_F(CSRBFFitterTest, SphereZeroSetIsCloseToTheSphere)
{
  const double abc[3] = { 1.0, 1.0, 1.0 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 1, 1, 5); // 10242 vertices
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  fitter->Update();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  ASSERT_GT(f->GetNumberOfLevels(), 3);
  const FitErrors e = MeasureFit(f, mesh, abc);
  const double h = MeanEdgeLength(mesh);
  std::cout << "sphere: levels " << f->GetNumberOfLevels() << " max distance " << e.MaxDistance
            << " max normal angle " << e.MaxNormalAngle << " deg, mean " << e.MeanNormalAngle
            << " max |F|/|gradF| " << e.MaxResidual << " (edge " << h << ")\n";
  EXPECT_EQ(e.NotConverged, 0);
  EXPECT_LT(e.MaxDistance, 2e-4);       // radius 1
  EXPECT_LT(e.MaxNormalAngle, 0.1);     // degrees
  EXPECT_LT(e.MaxResidual, 1e-2 * h);   // the regularised fit passes close to every vertex
  EXPECT_LT(ZeroSetToEllipsoid(f, abc, 60), 0.02); // grid polygonisation error dominates
}

TEST_F(CSRBFFitterTest, EllipsoidZeroSetIsCloseToTheEllipsoid)
{
  const double abc[3] = { 1.0, 0.75, 0.5 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(abc[0], abc[1], abc[2], 6);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  fitter->Update();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  const FitErrors e = MeasureFit(f, mesh, abc);
  const double h = MeanEdgeLength(mesh);
  std::cout << "ellipsoid: " << mesh->GetNumberOfPoints() << " vertices, levels "
            << f->GetNumberOfLevels() << " max distance " << e.MaxDistance << " max normal angle "
            << e.MaxNormalAngle << " deg, mean " << e.MeanNormalAngle << " max |F|/|gradF| "
            << e.MaxResidual << " (edge " << h << ")\n";
  EXPECT_EQ(e.NotConverged, 0);
  EXPECT_LT(e.MaxDistance, 2e-4);
  EXPECT_LT(e.MaxNormalAngle, 0.2);
  EXPECT_LT(e.MaxResidual, 1e-2 * h);
  EXPECT_LT(ZeroSetToEllipsoid(f, abc, 60), 0.02);

  // The per-level report is complete and every level converged.
  vtkFieldData* fd = fitter->GetOutput()->GetFieldData();
  vtkDataArray* iterations = fd->GetArray(vtkRidgeValleyArrayNames::FitLevelIterations);
  vtkDataArray* converged = fd->GetArray(vtkRidgeValleyArrayNames::FitLevelConverged);
  vtkDataArray* centers = fd->GetArray(vtkRidgeValleyArrayNames::FitLevelCenters);
  ASSERT_TRUE(iterations && converged && centers);
  ASSERT_EQ(iterations->GetNumberOfTuples(), f->GetNumberOfLevels());
  double total = 0;
  for (int k = 0; k < f->GetNumberOfLevels(); ++k)
  {
    EXPECT_EQ(converged->GetComponent(k, 0), 1.0);
    EXPECT_GT(iterations->GetComponent(k, 0), 0.0);
    total += centers->GetComponent(k, 0);
  }
  EXPECT_EQ(total, fitter->GetOutput()->GetNumberOfPoints());
  // The finest level is the input itself.
  EXPECT_EQ(centers->GetComponent(f->GetNumberOfLevels() - 1, 0), mesh->GetNumberOfPoints());
}

TEST_F(CSRBFFitterTest, CoarserLevelsAreSmootherOnANoisyMesh)
{
  // Noisy sphere: the finest level follows the noise, coarser levels do not (paper, Section 4).
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 1, 1, 5);
  vtkNew<vtkPoints> noisy;
  noisy->SetDataTypeToDouble();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002 * std::sqrt(12.0)); // 0.2 % of the diagonal
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    noisy->InsertNextPoint(p[0] + noise(rng), p[1] + noise(rng), p[2] + noise(rng));
  }
  mesh->SetPoints(noisy);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  fitter->Update();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  const int n = f->GetNumberOfLevels();
  // RMS error of the mean curvature (truth 1) at the projected vertices, per evaluation level.
  auto rmsMeanCurvatureError = [&](int level)
  {
    f->SetEvaluationLevel(level);
    auto model = f->GetModel();
    rv::JetFunction eval = [&](const double* x, int order, rv::Jet& j)
    { model->EvaluateJet(x, order, j, level); };
    double sum = 0.0;
    int count = 0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += 7)
    {
      double v[3];
      mesh->GetPoint(i, v);
      const rv::ProjectionResult p = rv::ProjectOntoSurface(eval, v, 1e-10, 30);
      if (!p.Converged)
        continue;
      rv::Jet j;
      eval(p.Point, 2, j);
      const double g = std::sqrt(j.Gradient[0] * j.Gradient[0] + j.Gradient[1] * j.Gradient[1] +
        j.Gradient[2] * j.Gradient[2]);
      double nHn = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          nHn += j.Gradient[a] * j.H(a, b) * j.Gradient[b] / (g * g);
      const double meanCurvature = (j.H(0, 0) + j.H(1, 1) + j.H(2, 2) - nHn) / (2 * g);
      sum += (meanCurvature - 1.0) * (meanCurvature - 1.0);
      ++count;
    }
    EXPECT_GT(count, 1000);
    return std::sqrt(sum / count);
  };
  const double fine = rmsMeanCurvatureError(n);
  const double coarser = rmsMeanCurvatureError(n - 1);
  const double coarsest = rmsMeanCurvatureError(n - 2);
  std::cout << "noisy sphere, RMS mean-curvature error: F_" << n << " " << fine << ", F_" << n - 1
            << " " << coarser << ", F_" << n - 2 << " " << coarsest << "\n";
  EXPECT_LT(coarser, 0.7 * fine);
  EXPECT_LT(coarsest, 0.5 * fine);
  EXPECT_LT(coarsest, 0.3);
}

TEST_F(CSRBFFitterTest, TheFitOfARotatedMeshIsTheRotatedFit)
{
  // The octree is built in the points' principal frame, so a rigid motion of the mesh moves F with
  // it: F'(R p + t) = F(p) up to rounding. The blob of four Gaussians has distinct principal spreads
  // and third moments, so the frame is its own (not the input axes).
  vtkNew<vtkAnalyticSurfaceFunction> blob;
  ASSERT_TRUE(blob->SetSurfaceByName("blob"));
  vtkSmartPointer<vtkPolyData> mesh =
    vtkAnalyticSurfaceMeshes::MakeMesh(blob, 1e4, vtkAnalyticSurfaceMeshes::DECIMATED);
  vtkNew<vtkTransform> motion;
  motion->Translate(3.0, -1.0, 2.0);
  motion->RotateX(45.0);
  motion->RotateZ(30.0);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputData(mesh);
  moved->SetTransform(motion);
  moved->Update();
  std::vector<double> points(3 * mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    mesh->GetPoint(i, &points[3 * i]);
  const rv::PrincipalFrame frame = rv::ComputePrincipalFrame(points.data(), points.size() / 3);
  EXPECT_FALSE(frame.Identity);

  auto fit = [](vtkPolyData* input)
  {
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(input);
    fitter->Update();
    auto f = vtkSmartPointer<vtkCSRBFImplicitFunction>::New();
    EXPECT_TRUE(f->SetFitData(fitter->GetOutput()));
    return f;
  };
  vtkSmartPointer<vtkCSRBFImplicitFunction> f = fit(mesh);
  vtkSmartPointer<vtkCSRBFImplicitFunction> g = fit(moved->GetOutput());
  const double diagonal = vtkRidgeValleyAccuracy::Diagonal(mesh);
  double worst = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += 7)
  {
    double p[3], q[3], grad[3];
    mesh->GetPoint(i, p);
    // Off the surface too: half a mean spacing along the normal.
    f->EvaluateGradient(p, grad);
    const double norm = vtkMath::Norm(grad);
    for (int a = 0; a < 3; ++a)
      p[a] += 0.01 * grad[a] / norm;
    motion->TransformPoint(p, q);
    worst = std::max(worst, std::abs(f->EvaluateFunction(p) - g->EvaluateFunction(q)) / norm);
  }
  // A distance: the two fits differ only by rounding, which moves the CG's stopping point (relative
  // residual 1e-4) and a few 16-bit kernel values; measured 5e-7 of the diagonal. An octree in the
  // input's axes gives 7e-4 here (the line comparisons' tolerance is 5e-3).
  EXPECT_LT(worst, 1e-5 * diagonal);
}

TEST_F(CSRBFFitterTest, SameResultWithOneAndTwoThreads)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 5);
  auto fitWith = [&](int threads)
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(mesh);
    fitter->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(fitter->GetOutput());
    return out;
  };
  vtkSmartPointer<vtkPolyData> one = fitWith(1);
  vtkSmartPointer<vtkPolyData> two = fitWith(2);
  vtkSMPTools::Initialize(2);
  ASSERT_EQ(one->GetNumberOfPoints(), two->GetNumberOfPoints());
  vtkDataArray* c1 = one->GetPointData()->GetArray(vtkRidgeValleyArrayNames::Coefficient);
  vtkDataArray* c2 = two->GetPointData()->GetArray(vtkRidgeValleyArrayNames::Coefficient);
  for (vtkIdType i = 0; i < one->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(c1->GetComponent(i, 0), c2->GetComponent(i, 0)) << i;
    double p1[3], p2[3];
    one->GetPoint(i, p1);
    two->GetPoint(i, p2);
    ASSERT_EQ(p1[0], p2[0]);
    ASSERT_EQ(p1[1], p2[1]);
    ASSERT_EQ(p1[2], p2[2]);
  }
}

TEST_F(CSRBFFitterTest, OrientedPointsWithoutTrianglesAreFitted)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 1, 1, 4);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    normals->InsertNextTuple(p); // unit sphere: the position is the outward normal
  }
  cloud->GetPointData()->AddArray(normals);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(cloud);
  fitter->Update();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  ASSERT_GT(f->GetNumberOfLevels(), 0);
  double inside[3] = { 0, 0, 0 }, outside[3] = { 0, 0, 1.3 }, onSurface[3] = { 0, 1, 0 };
  EXPECT_LT(f->EvaluateFunction(inside), 0.0);
  EXPECT_GT(f->EvaluateFunction(outside), 0.0);
  double g[3];
  f->EvaluateGradient(onSurface, g);
  EXPECT_GT(g[1], 0.0); // outward
  EXPECT_NEAR(g[0] / g[1], 0.0, 1e-3);
}

TEST_F(CSRBFFitterTest, InwardOrientationIsReportedAndMirrorsTheFunction)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 1, 1, 4);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputConnection(reverse->GetOutputPort());
  rvtest::ScopedExpectMessages expect;
  fitter->Update();
  EXPECT_TRUE(expect.HasWarning("inward")) << expect.All();
  double inside[3] = { 0, 0, 0 };
  EXPECT_GT(fitter->GetImplicitFunction()->EvaluateFunction(inside), 0.0);
}

TEST_F(CSRBFFitterTest, BadInputGivesAClearErrorAndAnEmptyOutput)
{
  auto run = [](vtkPolyData* input, const char* expectedError)
  {
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(input);
    rvtest::ScopedExpectMessages expect;
    fitter->Update();
    EXPECT_TRUE(expect.HasError(expectedError)) << "expected '" << expectedError << "', got:\n"
                                                << expect.All();
    EXPECT_EQ(fitter->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(fitter->GetImplicitFunction()->GetNumberOfLevels(), 0);
  };
  vtkNew<vtkPolyData> empty;
  run(empty, "no points");

  vtkNew<vtkPolyData> pointsOnly;
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 100; ++i)
    pts->InsertNextPoint(std::cos(i), std::sin(i), 0.01 * i);
  pointsOnly->SetPoints(pts);
  run(pointsOnly, "neither triangles");

  // All points coincide (with normals): no bounding box.
  vtkNew<vtkPolyData> coincident;
  vtkNew<vtkPoints> same;
  vtkNew<vtkDoubleArray> nrm;
  nrm->SetName("Normals");
  nrm->SetNumberOfComponents(3);
  for (int i = 0; i < 10; ++i)
  {
    same->InsertNextPoint(1, 2, 3);
    nrm->InsertNextTuple3(0, 0, 1);
  }
  coincident->SetPoints(same);
  coincident->GetPointData()->AddArray(nrm);
  run(coincident, "All 10 points coincide: there is no surface to fit.");

  // Points on a line (in float, so not exactly), in a strip of sliver triangles.
  vtkNew<vtkPolyData> collinear;
  vtkNew<vtkPoints> linePts;
  linePts->SetDataTypeToFloat();
  vtkNew<vtkCellArray> slivers;
  for (int i = 0; i < 200; ++i)
  {
    const double t = std::fmod(0.618034 * i, 1.0);
    linePts->InsertNextPoint(t, 2 * t + 0.1, 3 * t - 0.2);
    if (i >= 2)
    {
      const vtkIdType tri[3] = { i - 2, i - 1, i };
      slivers->InsertNextCell(3, tri);
    }
  }
  collinear->SetPoints(linePts);
  collinear->SetPolys(slivers);
  {
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(collinear);
    rvtest::ScopedExpectMessages expect;
    fitter->Update();
    EXPECT_EQ(expect.NumberOfErrors(), 1) << expect.All();
    EXPECT_TRUE(expect.HasError("The points lie on a line")) << expect.All();
    EXPECT_TRUE(expect.HasError("): there is no surface to fit.")) << expect.All();
    EXPECT_EQ(fitter->GetOutput()->GetNumberOfPoints(), 0);
  }

  // Every point NaN.
  vtkNew<vtkPolyData> allNaN;
  vtkNew<vtkPoints> nanPts;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 10; ++i)
    nanPts->InsertNextPoint(nan, 0, 0);
  allNaN->SetPoints(nanPts);
  allNaN->GetPointData()->AddArray(nrm);
  run(allNaN, "at least 4");
}

TEST_F(CSRBFFitterTest, NonFiniteAndDuplicatePointsAreHandled)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1, 1, 1, 4);
  const vtkIdType n = mesh->GetNumberOfPoints();
  // Duplicate every 10th point (unreferenced copies with their own normal array) and add NaNs.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    pts->InsertNextPoint(p);
    normals->InsertNextTuple(p);
    if (i % 10 == 0)
    {
      pts->InsertNextPoint(p);
      normals->InsertNextTuple(p);
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  pts->InsertNextPoint(nan, 0, 0);
  normals->InsertNextTuple3(0, 0, 1);
  pts->InsertNextPoint(0, std::numeric_limits<double>::infinity(), 0);
  normals->InsertNextTuple3(0, 0, 1);
  cloud->SetPoints(pts);
  cloud->GetPointData()->AddArray(normals);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(cloud);
  rvtest::ScopedExpectMessages expect;
  fitter->Update();
  EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
  EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All();
  EXPECT_TRUE(expect.HasWarning("2 point(s) with non-finite coordinates")) << expect.All();
  const double abc[3] = { 1, 1, 1 };
  const FitErrors e = MeasureFit(fitter->GetImplicitFunction(), mesh, abc);
  EXPECT_EQ(e.NotConverged, 0);
  EXPECT_LT(e.MaxDistance, 1e-3);
}
