// SPDX-License-Identifier: BSD-3-Clause
// Invariants of the ridge/valley lines: orientation flip, rigid rotation, scale, and the strength of
// an analytic closed ridge line.
#include "rvTestUtilities.h"

#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyLines.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

using RidgeInvariantsTest = rvtest::Test;
namespace names = vtkRidgeValleyArrayNames;

namespace
{
using rvtest::Figure5Bounds;


vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* data, vtkTransform* t)
{
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(data);
  f->SetTransform(t);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

/// Salient lines of `a` (T >= t) lie within tol of lines of `b` with T >= t / 2, and vice versa.
void ExpectSameSalientLines(vtkPolyData* a, vtkPolyData* b, int typeA, int typeB, double tol,
  double t, double minFraction, const char* label)
{
  // Compare() matches one FeatureType on both sides; relabel b's class when comparing across classes.
  vtkNew<vtkPolyData> bb;
  bb->DeepCopy(b);
  vtkDataArray* type = bb->GetCellData()->GetArray(names::FeatureType);
  for (vtkIdType c = 0; c < bb->GetNumberOfCells(); ++c)
  {
    const int v = static_cast<int>(type->GetComponent(c, 0));
    type->SetComponent(c, 0, v == typeB ? typeA : (v == typeA ? typeB : v));
  }
  double ab[5], ba[5];
  vtkRidgeValleyAccuracy::Compare(a, bb, typeA, tol, t, 0.5 * t, ab);
  vtkRidgeValleyAccuracy::Compare(bb, a, typeA, tol, t, 0.5 * t, ba);
  std::cout << label << ": salient (T >= " << t << ") length " << ab[3] << " / " << ba[3]
            << ", matched " << ab[0] << " / " << ba[0] << "\n";
  EXPECT_GT(ab[3], 0.0) << label;
  EXPECT_GE(ab[0], minFraction) << label;
  EXPECT_GE(ba[0], minFraction) << label;
}
} // namespace

TEST_F(RidgeInvariantsTest, FlippingTheNormalsSwapsRidgesAndValleys)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 80);
  vtkSmartPointer<vtkPolyData> original = rvtest::RidgeValleyLines(mesh);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  reverse->Update();
  vtkSmartPointer<vtkPolyData> flipped;
  {
    rvtest::ScopedExpectMessages expect; // the fitter warns that the mesh looks inward-oriented
    flipped = rvtest::RidgeValleyLines(reverse->GetOutput());
    EXPECT_TRUE(expect.HasWarning("inward")) << expect.All();
  }
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  ExpectSameSalientLines(original, flipped, names::Ridge, names::Valley, tol, 0.0, 0.97,
    "ridges vs flipped valleys");
  ExpectSameSalientLines(original, flipped, names::Valley, names::Ridge, tol, 0.0, 0.97,
    "valleys vs flipped ridges");
}

TEST_F(RidgeInvariantsTest, RigidRotationKeepsTheSalientLinesOfTheFigure5Surface)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 80);
  vtkNew<vtkTransform> rotation; // pi/4 about two orthogonal axes (paper, Fig. 6)
  rotation->RotateX(45.0);
  rotation->RotateZ(45.0);
  vtkSmartPointer<vtkPolyData> lines = rvtest::RidgeValleyLines(mesh);
  vtkSmartPointer<vtkPolyData> rotatedBack =
    Transformed(rvtest::RidgeValleyLines(Transformed(mesh, rotation)), vtkTransform::SafeDownCast(rotation->GetInverse()));
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  // Salient: ridges T >= 0.5 (the paper's Fig. 6 threshold); the Fig. 5 valleys are all weaker than
  // that (their strengths are 0.1-0.3), so valleys are compared at T >= 0.1.
  ExpectSameSalientLines(lines, rotatedBack, names::Ridge, names::Ridge, tol, 0.5, 0.97, "fig5 ridges");
  ExpectSameSalientLines(lines, rotatedBack, names::Valley, names::Valley, tol, 0.1, 0.97, "fig5 valleys");
}

namespace
{
/// Lines of a scan and of its rigid rotation (pi/4 about x, then z), rotated back: the salient ones
/// (T >= 2, the paper's Figs. 3-4 "salient" threshold) match both ways.
void ExpectRotationInvariantScan(const char* name, double minFraction)
{
  const std::string dir = rvtest::DataDirectory();
  if (dir.empty())
    GTEST_SKIP() << "no RIDGEVALLEY_DATA_DIR";
  vtkSmartPointer<vtkPolyData> mesh = rvtest::ReadMesh(dir + "/" + name);
  ASSERT_TRUE(mesh && mesh->GetNumberOfPoints() > 0) << name;
  vtkNew<vtkTransform> rotation;
  rotation->RotateX(45.0);
  rotation->RotateZ(45.0);
  vtkSmartPointer<vtkPolyData> lines, rotatedBack;
  {
    // Real scans have a few vertices where the fit cannot be evaluated: one summary warning each.
    rvtest::ScopedExpectMessages expect;
    lines = rvtest::RidgeValleyLines(mesh);
    rotatedBack = Transformed(
      rvtest::RidgeValleyLines(Transformed(mesh, rotation)), vtkTransform::SafeDownCast(rotation->GetInverse()));
    EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
  }
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  ExpectSameSalientLines(lines, rotatedBack, names::Ridge, names::Ridge, tol, 2.0, minFraction, name);
  ExpectSameSalientLines(lines, rotatedBack, names::Valley, names::Valley, tol, 2.0, minFraction, name);
}
} // namespace

TEST_F(RidgeInvariantsTest, RigidRotationKeepsTheSalientLinesOfTheBunny)
{
  // Measured at the defaults: ridges 0.988 / 0.989 of the length matched, valleys 0.981 / 0.986.
  ExpectRotationInvariantScan("stanford-bunny.obj", 0.95);
}

TEST_F(RidgeInvariantsTest, RigidRotationKeepsTheSalientLinesOfIgea)
{
  // Triangle strips, 134,345 vertices. Measured: ridges 0.997 / 0.997, valleys 0.997 / 0.999.
  ExpectRotationInvariantScan("igea.ply", 0.95);
}

TEST_F(RidgeInvariantsTest, LinesAndStrengthsAreScaleIndependent)
{
  // Scaling the mesh scales the lines and leaves the strengths (dimensionless) unchanged, from 1e-6
  // to 1e6 (every tolerance of the pipeline is relative to the mesh size), down to the fit's storage:
  // the matrices hold 16-bit codes (rvSparseSolver.h), and a rounding difference of the scaled
  // centres (~1e-15 relative) can move an entry across a code's half step, which changes the
  // coefficients by ~1e-6 and the lines by as much. Measured: at most 4.7e-6 (points, relative to
  // the surface's size 1) and 1.2e-6 (strengths).
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 60);
  vtkSmartPointer<vtkPolyData> a = rvtest::RidgeValleyLines(mesh);
  vtkDataArray* sa = a->GetCellData()->GetArray(names::Strength);
  for (double factor : { 1e-6, 1e3, 1e6 })
  {
    vtkNew<vtkTransform> scale;
    scale->Scale(factor, factor, factor);
    vtkSmartPointer<vtkPolyData> b = rvtest::RidgeValleyLines(Transformed(mesh, scale));
    ASSERT_EQ(b->GetNumberOfCells(), a->GetNumberOfCells()) << factor;
    ASSERT_EQ(b->GetNumberOfPoints(), a->GetNumberOfPoints()) << factor;
    vtkDataArray* sb = b->GetCellData()->GetArray(names::Strength);
    double strengthDifference = 0.0, pointDifference = 0.0;
    for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
    {
      strengthDifference = std::max(strengthDifference,
        std::abs(sb->GetComponent(c, 0) - sa->GetComponent(c, 0)) / (1 + sa->GetComponent(c, 0)));
    }
    for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
    {
      double pa[3], pb[3];
      a->GetPoint(p, pa);
      b->GetPoint(p, pb);
      for (int q = 0; q < 3; ++q)
      {
        pointDifference = std::max(pointDifference, std::abs(pb[q] / factor - pa[q]));
      }
    }
    std::cout << "scale " << factor << ": largest point difference " << pointDifference
              << ", strength " << strengthDifference << "\n";
    EXPECT_LT(pointDifference, 2e-5) << factor;
    EXPECT_LT(strengthDifference, 2e-5) << factor;
  }
}

TEST_F(RidgeInvariantsTest, StrengthOfTheEllipsoidEquatorIsTheIntegralOfItsCurvature)
{
  // Ellipsoid (1, 0.75, 0.5): the equator z = 0 is a closed ridge of k_max = kappa_z, the normal
  // curvature across it: kappa_z(t) = 1 / (c^2 sqrt(cos^2 t / a^2 + sin^2 t / b^2)) at
  // (a cos t, b sin t, 0), ds = sqrt(a^2 sin^2 t + b^2 cos^2 t) dt.
  const double a = 1.0, b = 0.75, c = 0.5;
  double exact = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * M_PI * (i + 0.5) / n;
    const double k = 1.0 / (c * c * std::sqrt(std::cos(t) * std::cos(t) / (a * a) + std::sin(t) * std::sin(t) / (b * b)));
    exact += k * std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t)) * 2 * M_PI / n;
  }
  vtkSmartPointer<vtkPolyData> lines = rvtest::RidgeValleyLines(rvtest::MakeEllipsoid(a, b, c, 6));
  // The line whose points all lie within 1 % of the size of the equator.
  vtkDataArray* ids = lines->GetCellData()->GetArray(names::LineId);
  vtkDataArray* strength = lines->GetCellData()->GetArray(names::Strength);
  vtkDataArray* type = lines->GetCellData()->GetArray(names::FeatureType);
  std::map<int, double> maxZ, lineStrength;
  for (vtkIdType cell = 0; cell < lines->GetNumberOfCells(); ++cell)
  {
    if (static_cast<int>(type->GetComponent(cell, 0)) != names::Ridge)
      continue;
    const int id = static_cast<int>(ids->GetComponent(cell, 0));
    lineStrength[id] = strength->GetComponent(cell, 0);
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(cell, npts, pts);
    for (vtkIdType q = 0; q < npts; ++q)
    {
      double p[3];
      lines->GetPoint(pts[q], p);
      maxZ[id] = std::max(maxZ[id], std::abs(p[2]));
    }
  }
  int equator = -1;
  for (const auto& entry : maxZ)
    if (entry.second < 0.01 && (equator < 0 || lineStrength[entry.first] > lineStrength[equator]))
      equator = entry.first;
  ASSERT_GE(equator, 0) << "no ridge line on the equator";
  std::cout << "equator strength " << lineStrength[equator] << ", exact " << exact << "\n";
  EXPECT_NEAR(lineStrength[equator], exact, 0.01 * exact);
}

