// SPDX-License-Identifier: BSD-3-Clause
// The defaults on analytic surfaces beyond the paper's Fig. 5 (a small part of the matrix of
// Applications/ridgevalley-accuracy): the fitted curvature derivatives against the exact ones, and
// the lines against lines traced with the exact derivatives.
#include "rvTestUtilities.h"

#include "vtkAnalyticSurfaceFunction.h"
#include "vtkAnalyticSurfaceMeshes.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyLines.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace
{
using DefaultsAccuracyTest = rvtest::Test;

vtkSmartPointer<vtkAnalyticSurfaceFunction> Surface(const char* name)
{
  auto f = vtkSmartPointer<vtkAnalyticSurfaceFunction>::New();
  EXPECT_TRUE(f->SetSurfaceByName(name)) << name;
  return f;
}

/// The defaults' lines of a 2e4-vertex mesh of `surface` against the exact-derivative lines of a
/// 4e5-vertex grid mesh (tolerance 0.5 % of the diagonal): precision and recall >= 0.95 for each of
/// `types` (1 ridges, 2 valleys) at T >= 1 and for all lines with T >= 0.2 (the filter keeps every
/// line, Threshold 0; the comparison thresholds both sides). Returns the EvaluationLevel traced.
double ExpectDefaultLinesMatchTheReference(
  const char* surface, int triangulation, std::initializer_list<int> types)
{
  vtkSmartPointer<vtkAnalyticSurfaceFunction> f = Surface(surface);
  vtkSmartPointer<vtkPolyData> reference = vtkRidgeValleyAccuracy::ComputeReferenceLines(
    f, vtkAnalyticSurfaceMeshes::MakeMesh(f, 4e5, vtkAnalyticSurfaceMeshes::GRID));
  vtkSmartPointer<vtkPolyData> mesh = vtkAnalyticSurfaceMeshes::MakeMesh(f, 2e4, triangulation);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->SetThreshold(0.0);
  lines->Update();
  const double tolerance = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  for (double threshold : { 1.0, 0.2 })
  {
    for (int type : types)
    {
      double r[5];
      vtkRidgeValleyAccuracy::Compare(
        lines->GetOutput(), reference, type, tolerance, threshold, threshold, r);
      const std::string what = std::string(surface) + " " +
        vtkAnalyticSurfaceMeshes::GetTriangulationName(triangulation) + " T >= " +
        std::to_string(threshold) + (type == 1 ? " ridges" : " valleys");
      std::cout << what << ": precision " << r[0] << " recall " << r[1] << " (reference length "
                << r[4] << ")\n";
      EXPECT_GT(r[4], 0.0) << what;
      EXPECT_GE(r[0], 0.95) << what;
      EXPECT_GE(r[1], 0.95) << what;
    }
  }
  vtkDataArray* level = lines->GetOutput()->GetFieldData()->GetArray("EvaluationLevel");
  EXPECT_NE(level, nullptr);
  return level ? level->GetComponent(0, 0) : -1.0;
}
} // namespace

TEST_F(DefaultsAccuracyTest, CurvatureDerivativesOfRoundShapesAt4e4Vertices)
{
  // The median error of the fitted e_max and e_min, relative to the median exact |e|, on the blob of
  // four Gaussians and the ellipsoid with sinusoidal bumps (flying edges, 4e4 vertices). Round lobes
  // have small e; e is right only if the fit's third derivatives are. Measured: blob e_max 0.40 %,
  // e_min 0.044 %; bumpy ellipsoid 0.030 %, 0.032 % (k: 0.001-0.003 %).
  for (const char* name : { "blob", "bumpy-ellipsoid" })
  {
    vtkSmartPointer<vtkAnalyticSurfaceFunction> f = Surface(name);
    vtkSmartPointer<vtkPolyData> mesh =
      vtkAnalyticSurfaceMeshes::MakeMesh(f, 4e4, vtkAnalyticSurfaceMeshes::GRID);
    ASSERT_GT(mesh->GetNumberOfPoints(), 35000) << name;
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(mesh);
    lines->Update();
    const vtkRidgeValleyAccuracy::FieldErrors e =
      vtkRidgeValleyAccuracy::CompareCurvatureFields(f, lines->GetCurvature()->GetOutput());
    std::cout << name << " (" << mesh->GetNumberOfPoints() << " vertices): median error k_max "
              << e.KMax << ", k_min " << e.KMin << ", e_max " << e.EMax << ", e_min " << e.EMin
              << "; wrong sign of e_max at " << e.WrongSignEMax << " of the points\n";
    EXPECT_GT(e.ComparedPoints, mesh->GetNumberOfPoints() * 9 / 10) << name;
    EXPECT_LE(e.EMax, 0.10) << name;
    EXPECT_LE(e.EMin, 0.10) << name;
    EXPECT_LE(e.KMax, 0.01) << name;
    EXPECT_LE(e.KMin, 0.01) << name;
  }
}

TEST_F(DefaultsAccuracyTest, LinesOfTheBlobAndTheTorusOnTwoTriangulations)
{
  // Precision and recall of ridges and valleys (tolerance 0.5 % of the diagonal) at T >= 1 and for
  // all lines with T >= 0.2, on the blob meshed by flying edges and the oval torus meshed by
  // decimation, 2e4 vertices each, against the exact-derivative lines of a 4e5-vertex mesh.
  EXPECT_EQ(ExpectDefaultLinesMatchTheReference("blob", vtkAnalyticSurfaceMeshes::GRID, { 1, 2 }), 0.0);
  EXPECT_EQ(
    ExpectDefaultLinesMatchTheReference("torus", vtkAnalyticSurfaceMeshes::DECIMATED, { 1, 2 }), 0.0);
}

TEST_F(DefaultsAccuracyTest, LinesOfMarchingCubesMeshesWithoutProjection)
{
  // Flying edges with the vertices left where the grid interpolation put them (an iso-surface of a
  // CT volume): O(h^2) offsets that repeat with the grid. Taken as exact, the fit follows them into
  // e (2e4 vertices, T >= 1: ellipsoid ridges precision 0.08, recall 0.64; torus valleys 0.08 /
  // 0.41); the default noise adaptation tells them from a fitting error by the residual ratio of
  // F_{n-2} and F_{n-1} and traces on a smoother fit. Measured: 1.00 / 1.00 in all four cases
  // (the ellipsoid has no valleys; the torus's ridges reach 1.00 / 0.87).
  const int mc = vtkAnalyticSurfaceMeshes::MARCHING_CUBES;
  EXPECT_GT(ExpectDefaultLinesMatchTheReference("ellipsoid", mc, { 1 }), 0.0)
    << "the ellipsoid's mesh was taken as exact";
  EXPECT_GT(ExpectDefaultLinesMatchTheReference("torus", mc, { 2 }), 0.0)
    << "the torus's mesh was taken as exact";
}
