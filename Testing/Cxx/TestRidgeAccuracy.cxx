// SPDX-License-Identifier: BSD-3-Clause
// Accuracy of the ridge/valley lines against reference lines computed with exact derivatives
// (the project's accuracy check, rvRidgeAccuracy.h), on the paper's Fig. 5 surface.
#include "rvTestUtilities.h"

#include "vtkRidgeValleyAccuracy.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyExtractor.h"
#include "vtkRidgeValleyLines.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkFieldData.h"
#include "vtkPoints.h"
#include "vtkCellData.h"
#include "vtkPolyData.h"

using RidgeAccuracyTest = rvtest::Test;
namespace names = vtkRidgeValleyArrayNames;

namespace
{
const double Bounds[6] = { -1.15, 1.15, -1.15, 1.15, -1.15, 1.15 };

vtkSmartPointer<vtkPolyData> Figure5Reference(vtkPolynomialImplicitFunction* f)
{
  static vtkSmartPointer<vtkPolyData> reference; // shared by the tests of this file
  if (!reference)
  {
    reference = vtkRidgeValleyAccuracy::ComputeReferenceLines(f, rvtest::MeshImplicit(f, Bounds, 200));
  }
  return reference;
}

void ExpectAccurate(vtkPolyData* detected, vtkPolyData* reference, double diagonal, const char* label,
  double minPrecision, double minRecall, double minValleyPrecision = -1.0)
{
  const double tol = 0.005 * diagonal; // 0.5 % of the bounding diagonal
  for (int type = 1; type <= 2; ++type)
  {
    const double precisionBound = (type == 2 && minValleyPrecision >= 0.0) ? minValleyPrecision : minPrecision;
    double c[5];
    vtkRidgeValleyAccuracy::Compare(detected, reference, type, tol, 0.0, 0.0, c);
    std::cout << label << (type == 1 ? " ridges" : " valleys") << ": precision " << c[0] << " recall "
              << c[1] << " mean distance " << c[2] << " (tolerance " << tol << ", lengths " << c[3]
              << " detected, " << c[4] << " reference)\n";
    EXPECT_GE(c[0], precisionBound) << label << " type " << type;
    EXPECT_GE(c[1], minRecall) << label << " type " << type;
    EXPECT_LT(c[2], 0.25 * tol) << label << " type " << type;
    EXPECT_GT(c[4], 1.0);
  }
}
} // namespace

TEST_F(RidgeAccuracyTest, TracingWithExactDerivativesOnACoarseMeshMatchesTheReference)
{
  // Separates tracing from fitting: exact derivatives at the vertices of a 2e4-vertex mesh.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 80);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetImplicitFunction(f);
  vtkNew<vtkRidgeValleyExtractor> extract;
  extract->SetInputConnection(curv->GetOutputPort());
  vtkNew<vtkRidgeStrengthFilter> strength;
  strength->SetInputConnection(extract->GetOutputPort());
  strength->Update();
  ExpectAccurate(strength->GetOutput(), Figure5Reference(f), vtkRidgeValleyAccuracy::Diagonal(mesh), "exact-fd-test",
    0.98, 0.98);
}

TEST_F(RidgeAccuracyTest, ExtractorReadsFloatArraysAndAnAbsentValidityArrayAlike)
{
  // The extractor reads double arrays in place and converts others; an absent IsValid array means
  // every vertex is valid. Curvature values rounded to float precision give the same lines whether
  // they come as double or as float arrays, with or without an all-valid IsValid array.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 50);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetImplicitFunction(f);
  curv->Update();
  vtkDataArray* isValid = curv->GetOutput()->GetPointData()->GetArray(names::IsValid);
  ASSERT_NE(isValid, nullptr);
  ASSERT_EQ(isValid->GetRange()[0], 1.0); // all valid, so leaving it out must not change anything
  const char* used[8] = { names::MaxCurvature, names::MinCurvature, names::MaxDirection,
    names::MinDirection, names::MaxCurvatureDerivative, names::MinCurvatureDerivative,
    names::MaxCurvatureSecondDerivative, names::MinCurvatureSecondDerivative };
  vtkSmartPointer<vtkPolyData> lines[3];
  for (int variant = 0; variant < 3; ++variant)
  {
    vtkNew<vtkPolyData> in;
    in->CopyStructure(curv->GetOutput());
    for (const char* name : used)
    {
      vtkDataArray* a = curv->GetOutput()->GetPointData()->GetArray(name);
      ASSERT_NE(a, nullptr) << name;
      vtkSmartPointer<vtkDataArray> b = variant == 1 ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkFloatArray>::New())
                                                     : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkDoubleArray>::New());
      b->SetName(name);
      b->SetNumberOfComponents(a->GetNumberOfComponents());
      b->SetNumberOfTuples(a->GetNumberOfTuples());
      for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
          b->SetComponent(t, c, static_cast<float>(a->GetComponent(t, c)));
      in->GetPointData()->AddArray(b);
    }
    if (variant == 2)
    {
      in->GetPointData()->AddArray(isValid);
    }
    vtkNew<vtkRidgeValleyExtractor> extract;
    extract->SetInputData(in);
    extract->Update();
    lines[variant] = extract->GetOutput();
  }
  ASSERT_GT(lines[0]->GetNumberOfCells(), 10);
  for (int variant = 1; variant < 3; ++variant)
  {
    ASSERT_EQ(lines[variant]->GetNumberOfPoints(), lines[0]->GetNumberOfPoints()) << variant;
    ASSERT_EQ(lines[variant]->GetNumberOfCells(), lines[0]->GetNumberOfCells()) << variant;
    for (vtkIdType p = 0; p < lines[0]->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3];
      lines[0]->GetPoint(p, a);
      lines[variant]->GetPoint(p, b);
      ASSERT_EQ(a[0], b[0]) << variant << " " << p;
      ASSERT_EQ(a[1], b[1]) << variant << " " << p;
      ASSERT_EQ(a[2], b[2]) << variant << " " << p;
    }
  }
}

TEST_F(RidgeAccuracyTest, Figure5At2e4VerticesWithDefaults)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 80);
  ASSERT_GT(mesh->GetNumberOfPoints(), 15000);
  ASSERT_LT(mesh->GetNumberOfPoints(), 25000);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->Update();
  // Measured: ridges precision 1.000 recall 0.988; valleys 1.000 / 1.000.
  ExpectAccurate(lines->GetOutput(), Figure5Reference(f), vtkRidgeValleyAccuracy::Diagonal(mesh), "fig5-2e4", 0.98,
    0.98);
}

TEST_F(RidgeAccuracyTest, GapBridgingKeepsTheSalientCrestsWhole)
{
  // The salient lines (T >= 1 on both sides) of the 2e4-vertex mesh under the finite-difference test
  // (4) alone: without gap bridging the crests break into pieces and those below the threshold
  // vanish; with it they stay whole. (The default test, Either, also accepts the crossings that test
  // (4) misses along a crest: there the lines are whole either way, checked below.)
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 80);
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  vtkPolyData* reference = Figure5Reference(f);
  double result[2][5];
  vtkIdType polylines[2];
  for (int bridge = 0; bridge < 2; ++bridge)
  {
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(mesh);
    lines->SetBridgeGaps(bridge == 1);
    lines->SetDerivativeTest(0);
    lines->Update();
    polylines[bridge] = lines->GetOutput()->GetNumberOfCells();
    vtkRidgeValleyAccuracy::Compare(lines->GetOutput(), reference, 1, tol, 1.0, 1.0, result[bridge]);
    std::cout << (bridge ? "bridged" : "unbridged") << ": " << polylines[bridge] << " polylines, T >= 1 ridges precision "
              << result[bridge][0] << " recall " << result[bridge][1] << "\n";
  }
  EXPECT_LT(result[0][1], 0.9);
  EXPECT_GE(result[1][0], 0.98);
  EXPECT_GE(result[1][1], 0.98);
  EXPECT_LT(polylines[1], polylines[0] / 2);
  vtkNew<vtkRidgeValleyLines> unbridged;
  unbridged->SetInputData(mesh);
  unbridged->SetBridgeGaps(false);
  unbridged->Update();
  double either[5];
  vtkRidgeValleyAccuracy::Compare(unbridged->GetOutput(), reference, 1, tol, 1.0, 1.0, either);
  std::cout << "default test, unbridged: " << unbridged->GetOutput()->GetNumberOfCells()
            << " polylines, T >= 1 ridges precision " << either[0] << " recall " << either[1] << "\n";
  EXPECT_GE(either[0], 0.98);
  EXPECT_GE(either[1], 0.98);
}

TEST_F(RidgeAccuracyTest, Figure5At1e5VerticesWithDefaults)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 184); // the benchmark's 1e5 mesh
  ASSERT_GT(mesh->GetNumberOfPoints(), 80000);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->Update();
  // The valleys of this surface are weak (T 0.1-0.3, e_min close to zero along them): they need an
  // e_min whose error is small against e_min itself.
  ExpectAccurate(lines->GetOutput(), Figure5Reference(f), vtkRidgeValleyAccuracy::Diagonal(mesh), "fig5-1e5", 0.98,
    0.98);
  // The surface's lines, whole: 18 ridges (12 of T 2.4 and 6 of T 9.7, between junctions) and 12
  // valleys (T 0.24), as the octahedral symmetry repeats them; none of them a piece next to a junction of crests that test (4) alone took for a maximum
  // (rv::SupportedLines; 16 such pieces, T < 0.03, without it). The exact-derivative reference is no
  // yardstick for the count: its analytic test breaks crests where de/dt changes sign at the junctions.
  const std::size_t expectedLines[2] = { 18, 12 };
  for (int type = 1; type <= 2; ++type)
  {
    const auto strengths = [type](vtkPolyData* data) // of the lines of this class
    {
      std::vector<double> t;
      vtkDataArray* ft = data->GetCellData()->GetArray("FeatureType");
      vtkDataArray* st = data->GetCellData()->GetArray("Strength");
      for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
      {
        if (ft->GetTuple1(c) == type)
        {
          t.push_back(st->GetTuple1(c));
        }
      }
      return t;
    };
    const std::vector<double> detected = strengths(lines->GetOutput());
    EXPECT_EQ(detected.size(), expectedLines[type - 1]) << (type == 1 ? "ridges" : "valleys");
    EXPECT_GE(detected.empty() ? 0.0 : *std::min_element(detected.begin(), detected.end()), 0.2);
  }
  // The four stages with their defaults give the one-step filter's lines.
  vtkNew<vtkCSRBFImplicitFitter> fit;
  fit->SetInputData(mesh);
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetInputConnection(1, fit->GetOutputPort());
  vtkNew<vtkRidgeValleyExtractor> extract;
  extract->SetInputConnection(curv->GetOutputPort());
  vtkNew<vtkRidgeStrengthFilter> strength;
  strength->SetInputConnection(extract->GetOutputPort());
  strength->Update();
  EXPECT_EQ(strength->GetOutput()->GetNumberOfCells(), lines->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(strength->GetOutput()->GetNumberOfPoints(), lines->GetOutput()->GetNumberOfPoints());
}

namespace
{
struct NoisyRun
{
  double Precision = 0.0, Recall = 0.0, SigmaOverTrue = 0.0;
  int Level = -1;
};

/// Ridges with T >= 1 on both sides, the paper's Fig. 5 surface with Gaussian vertex noise.
NoisyRun RunNoisy(int resolution, double noise, bool adaptive, int seed = 1)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, resolution, noise, seed);
  const double diagonal = vtkRidgeValleyAccuracy::Diagonal(mesh);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->SetNoiseAdaptive(adaptive);
  lines->Update();
  NoisyRun run;
  double c[5];
  vtkRidgeValleyAccuracy::Compare(lines->GetOutput(), Figure5Reference(f), 1, 0.005 * diagonal, 1.0, 1.0, c);
  run.Precision = c[0];
  run.Recall = c[1];
  vtkFieldData* fd = lines->GetOutput()->GetFieldData();
  run.Level = static_cast<int>(fd->GetArray("EvaluationLevel")->GetTuple1(0));
  if (vtkDataArray* estimate = fd->GetArray("NoiseEstimate"))
  {
    run.SigmaOverTrue = estimate->GetComponent(0, 0) / (noise * diagonal);
  }
  // The automatic threshold: T >= 1 on a noise-adapted mesh, every line on one taken as exact.
  EXPECT_EQ(fd->GetArray("StrengthThreshold")->GetTuple1(0), adaptive ? 1.0 : 0.0);
  vtkDataArray* strength = lines->GetOutput()->GetCellData()->GetArray("Strength");
  EXPECT_NE(strength, nullptr);
  EXPECT_GE(strength ? strength->GetRange()[0] : -1.0, adaptive ? 1.0 : 0.0);
  if (adaptive)
  {
    // Re-running a later stage keeps the noise decision and the (refitted) fit.
    const vtkMTimeType fitTime = lines->GetFitter()->GetOutput()->GetMTime();
    lines->SetThreshold(0.01);
    lines->Update();
    EXPECT_EQ(lines->GetFitter()->GetOutput()->GetMTime(), fitTime);
    EXPECT_EQ(lines->GetFitter()->GetRegularization(), 2.0);
    EXPECT_EQ(lines->GetOutput()->GetFieldData()->GetArray("StrengthThreshold")->GetTuple1(0), 0.01);
    EXPECT_LT(lines->GetOutput()->GetCellData()->GetArray("Strength")->GetRange()[0], 1.0);
  }
  std::cout << resolution << "^3 grid, " << mesh->GetNumberOfPoints() << " vertices, noise " << noise
            << (adaptive ? ", adaptive" : ", defaults") << ": level " << run.Level << " of "
            << lines->GetFitter()->GetNumberOfLevels() << ", sigma estimate / true " << run.SigmaOverTrue
            << ", T >= 1 ridges precision " << run.Precision << " recall " << run.Recall << "\n";
  return run;
}
} // namespace

TEST_F(RidgeAccuracyTest, NoiseAdaptationOnA2e4VertexNoisyMesh)
{
  // sigma = 0.1 % of the diagonal (0.12 mesh spacings). Measured: defaults precision 0.18 recall 0.15;
  // adaptive, three noise seeds (1, 7, 3): sigma estimated within 4 %, level 5 of 6, precision
  // 0.977 / 0.977 / 0.968, recall 0.908 / 0.911 / 0.907 (without joining line ends across gaps:
  // 0.898 / 0.911 / 0.907). The target: 0.90 / 0.90. Every detected piece, T >= 0, covers
  // 0.96 of the reference: what is missing at T >= 1 are short isolated pieces (see the README).
  const NoisyRun plain = RunNoisy(80, 0.001, false);
  const NoisyRun adaptive = RunNoisy(80, 0.001, true);
  const NoisyRun seed7 = RunNoisy(80, 0.001, true, 7);
  const NoisyRun seed3 = RunNoisy(80, 0.001, true, 3);
  EXPECT_LT(plain.Precision, 0.4);
  EXPECT_EQ(plain.Level, 0);
  EXPECT_NEAR(adaptive.SigmaOverTrue, 1.0, 0.1);
  EXPECT_EQ(adaptive.Level, 5);
  for (const NoisyRun& run : { adaptive, seed7, seed3 })
  {
    EXPECT_GE(run.Precision, 0.95);
    EXPECT_GE(run.Recall, 0.90);
  }
}

TEST_F(RidgeAccuracyTest, NoiseAdaptationOnA1e5VertexNoisyMesh)
{
  // sigma = 0.1 % of the diagonal (0.23 spacings). Measured: sigma estimate / true 0.99, level 5 of 7,
  // precision 0.986 recall 0.938 (the target: 0.90 / 0.90).
  const NoisyRun adaptive = RunNoisy(170, 0.001, true);
  EXPECT_NEAR(adaptive.SigmaOverTrue, 1.0, 0.1);
  EXPECT_EQ(adaptive.Level, 5);
  EXPECT_GE(adaptive.Precision, 0.95);
  EXPECT_GE(adaptive.Recall, 0.92);
}

TEST_F(RidgeAccuracyTest, NoiseAdaptationLeavesCleanMeshesAlone)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 60);
  // The default (AUTO) estimates the noise and, on a clean mesh, gives OFF's lines bit for bit.
  vtkNew<vtkRidgeValleyLines> plain, adaptive;
  EXPECT_EQ(adaptive->GetNoiseAdaptation(), vtkRidgeValleyLines::NOISE_ADAPTATION_AUTO);
  plain->SetInputData(mesh);
  plain->SetNoiseAdaptationToOff();
  adaptive->SetInputData(mesh);
  plain->Update();
  adaptive->Update();
  EXPECT_EQ(plain->GetOutput()->GetFieldData()->GetArray("NoiseEstimate"), nullptr);
  rvtest::ExpectSameLines(adaptive->GetOutput(), plain->GetOutput());
  vtkDataArray* estimate = adaptive->GetOutput()->GetFieldData()->GetArray("NoiseEstimate");
  ASSERT_NE(estimate, nullptr);
  ASSERT_EQ(estimate->GetNumberOfTuples(), 3); // sigma, h, sigma_{n-2}
  EXPECT_EQ(adaptive->GetOutput()->GetFieldData()->GetArray("StrengthThreshold")->GetTuple1(0), 0.0);
  EXPECT_LT(estimate->GetComponent(0, 0), 0.01 * estimate->GetComponent(1, 0)); // sigma < 0.01 h
  // The fitting error of a resolved surface falls fast from F_{n-2} to F_{n-1} (Fig. 5 on a 60^3
  // grid, projected: about 40x).
  EXPECT_GT(estimate->GetComponent(2, 0), 8.0 * estimate->GetComponent(0, 0));
  EXPECT_EQ(adaptive->GetOutput()->GetFieldData()->GetArray("EvaluationLevel")->GetTuple1(0), 0.0);
  EXPECT_EQ(adaptive->GetOutput()->GetNumberOfPoints(), plain->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(adaptive->GetOutput()->GetNumberOfCells(), plain->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(adaptive->GetFitter()->GetRegularization(), plain->GetFitter()->GetRegularization());
  // A second update with nothing changed does not refit (the noise decision is kept).
  const vtkMTimeType fitTime = adaptive->GetFitter()->GetOutput()->GetMTime();
  adaptive->SetThreshold(0.5);
  adaptive->Update();
  EXPECT_EQ(adaptive->GetFitter()->GetOutput()->GetMTime(), fitTime);
  // ON adapts whatever the estimate: the smoother refit and a coarser level; back to AUTO, the
  // decision is made again and the clean mesh gets the plain lines.
  adaptive->SetThreshold(0.0);
  adaptive->SetNoiseAdaptationToOn();
  adaptive->Update();
  EXPECT_GT(adaptive->GetOutput()->GetFieldData()->GetArray("EvaluationLevel")->GetTuple1(0), 0.0);
  EXPECT_GT(adaptive->GetFitter()->GetRegularization(), plain->GetFitter()->GetRegularization());
  adaptive->SetNoiseAdaptationToAuto();
  adaptive->Update();
  EXPECT_EQ(adaptive->GetOutput()->GetFieldData()->GetArray("EvaluationLevel")->GetTuple1(0), 0.0);
  rvtest::ExpectSameLines(adaptive->GetOutput(), plain->GetOutput());
}

TEST_F(RidgeAccuracyTest, NoiseAdaptationWarnsOncePerUpdate)
{
  // A noisy mesh with an extra vertex in no triangle: both fits of the adaptation warn about it, the
  // update reports it once (the curvature stage warns separately: that vertex cannot be projected).
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Bounds, 60, 0.001);
  mesh->GetPoints()->InsertNextPoint(0.0, 0.0, 0.0);
  vtkNew<vtkRidgeValleyLines> lines; // the defaults: AUTO finds the mesh noisy and adapts
  lines->SetInputData(mesh);
  int warnings = 0;
  {
    rvtest::ScopedExpectMessages expect;
    lines->Update();
    const std::string all = expect.All();
    for (std::size_t at = all.find("without a usable normal"); at != std::string::npos;
         at = all.find("without a usable normal", at + 1))
      ++warnings;
  }
  EXPECT_EQ(warnings, 1);
  EXPECT_GT(lines->GetOutput()->GetFieldData()->GetArray("EvaluationLevel")->GetTuple1(0), 0.0);
}

