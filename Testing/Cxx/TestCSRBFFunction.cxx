// vtkCSRBFImplicitFunction: exact .vtp round trip, analytic derivatives, use by stock VTK filters.
#include "rvTestUtilities.h"

#include "rvCSRBFModel.h"
#include "rvLevelSums.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"

#include "vtkClipPolyData.h"
#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <array>
#include <cstring>
#include <random>

using CSRBFFunctionTest = rvtest::Test;

namespace
{
vtkSmartPointer<vtkCSRBFImplicitFitter> FitEllipsoid()
{
  auto fitter = vtkSmartPointer<vtkCSRBFImplicitFitter>::New();
  fitter->SetInputData(rvtest::MakeEllipsoid(1.0, 0.7, 0.5, 4));
  fitter->Update();
  return fitter;
}
} // namespace

TEST_F(CSRBFFunctionTest, VTPRoundTripReproducesTheFunctionExactly)
{
  auto fitter = FitEllipsoid();
  const std::string file = std::string(RIDGEVALLEY_TEST_OUTPUT_DIR) + "/roundtrip_fit.vtp";
  for (int mode = 0; mode < 2; ++mode) // binary appended, then ASCII
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(fitter->GetOutputPort());
    writer->SetFileName(file.c_str());
    if (mode == 1)
      writer->SetDataModeToAscii();
    ASSERT_EQ(writer->Write(), 1);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkNew<vtkCSRBFImplicitFunction> readBack;
    ASSERT_TRUE(readBack->SetFitData(reader->GetOutput()));
    vtkCSRBFImplicitFunction* original = fitter->GetImplicitFunction();
    ASSERT_EQ(readBack->GetNumberOfLevels(), original->GetNumberOfLevels());
    ASSERT_EQ(readBack->GetNumberOfCenters(), original->GetNumberOfCenters());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    for (int i = 0; i < 500; ++i)
    {
      double x[3] = { u(rng), u(rng), u(rng) };
      double a[35], b[35];
      original->EvaluateDerivatives(x, 4, a);
      readBack->EvaluateDerivatives(x, 4, b);
      for (int c = 0; c < 35; ++c)
        ASSERT_EQ(a[c], b[c]) << "mode " << mode << " component " << c;
    }
  }
}

TEST_F(CSRBFFunctionTest, AnalyticDerivativesMatchFiniteDifferences)
{
  auto fitter = FitEllipsoid();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  const double points[][3] = { { 1.0, 0.0, 0.0 }, { 0.1, 0.69, 0.05 }, { 0.3, 0.3, 0.4 },
    { 0.0, 0.0, 0.5 } };
  const double h = 1e-5;
  for (const auto& p : points)
  {
    rv::Jet j, jp, jm;
    f->EvaluateJet(p, 4, j);
    for (int a = 0; a < 3; ++a)
    {
      double xp[3] = { p[0], p[1], p[2] }, xm[3] = { p[0], p[1], p[2] };
      xp[a] += h;
      xm[a] -= h;
      f->EvaluateJet(xp, 4, jp);
      f->EvaluateJet(xm, 4, jm);
      EXPECT_NEAR((jp.Value - jm.Value) / (2 * h), j.Gradient[a], 1e-6 * (1 + std::abs(j.Gradient[a])));
      for (int b = 0; b < 3; ++b)
      {
        EXPECT_NEAR((jp.Gradient[b] - jm.Gradient[b]) / (2 * h), j.H(a, b), 1e-5 * (1 + std::abs(j.H(a, b))));
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR((jp.H(b, c) - jm.H(b, c)) / (2 * h), j.T(a, b, c), 1e-4 * (1 + std::abs(j.T(a, b, c))));
          // Some points are kernel centres, where the 5th derivative of the C^4 kernel jumps: the
          // central difference of the 3rd derivatives is then only O(h) accurate.
          for (int d = 0; d < 3; ++d)
            EXPECT_NEAR((jp.T(b, c, d) - jm.T(b, c, d)) / (2 * h), j.Q(a, b, c, d),
              1e-2 * (1 + std::abs(j.Q(a, b, c, d))));
        }
      }
    }
    // EvaluateFunction/EvaluateGradient agree with the jet.
    double x[3] = { p[0], p[1], p[2] }, g[3];
    EXPECT_EQ(f->EvaluateFunction(x), j.Value);
    f->EvaluateGradient(x, g);
    EXPECT_EQ(g[0], j.Gradient[0]);
  }
}

TEST_F(CSRBFFunctionTest, StockVTKFiltersUseTheFunction)
{
  auto fitter = FitEllipsoid();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  // vtkSampleFunction + vtkContourFilter rebuild the surface (both evaluate through the
  // vtkImplicitFunction API; vtkSampleFunction does so from several threads).
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(f);
  sample->SetModelBounds(-1.3, 1.3, -1.0, 1.0, -0.8, 0.8);
  sample->SetSampleDimensions(40, 40, 40);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 1000);
  double bounds[6];
  surface->GetBounds(bounds);
  EXPECT_NEAR(bounds[1], 1.0, 0.02);
  EXPECT_NEAR(bounds[3], 0.7, 0.02);
  EXPECT_NEAR(bounds[5], 0.5, 0.02);

  // vtkClipPolyData keeps the part of a plane inside the ellipsoid (F < 0).
  vtkNew<vtkPolyData> plane;
  {
    vtkSmartPointer<vtkPolyData> grid = rvtest::MakeEllipsoid(2, 2, 2, 3);
    plane->DeepCopy(grid);
  }
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(plane);
  clip->SetClipFunction(f);
  clip->InsideOutOn();
  clip->Update();
  EXPECT_EQ(clip->GetOutput()->GetNumberOfPoints(), 0); // a sphere of radius 2 is all outside
  clip->InsideOutOff();
  clip->Update();
  EXPECT_EQ(clip->GetOutput()->GetNumberOfCells(), plane->GetNumberOfCells());
}

TEST_F(CSRBFFunctionTest, EvaluationLevelSelectsCoarserSurfaces)
{
  auto fitter = FitEllipsoid();
  vtkCSRBFImplicitFunction* f = fitter->GetImplicitFunction();
  const int n = f->GetNumberOfLevels();
  double x[3] = { 0.7, 0.3, 0.2 };
  const double full = f->EvaluateFunction(x);
  f->SetEvaluationLevel(n + 5);
  EXPECT_EQ(f->GetEffectiveEvaluationLevel(), n);
  EXPECT_EQ(f->EvaluateFunction(x), full);
  f->SetEvaluationLevel(1);
  const double coarse = f->EvaluateFunction(x);
  EXPECT_NE(coarse, full);
  // F_1 = 1 + O_1(x), evaluated by the model directly.
  EXPECT_EQ(coarse, f->GetModel()->EvaluateValue(x, 1));
  EXPECT_GT(f->GetLevelSupportRadius(1), f->GetLevelSupportRadius(n));
}

TEST_F(CSRBFFunctionTest, InvalidFitDataIsRejectedClearly)
{
  auto fitter = FitEllipsoid();
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(fitter->GetOutput());
  broken->GetPointData()->RemoveArray(vtkRidgeValleyArrayNames::Coefficient);
  vtkNew<vtkCSRBFImplicitFunction> f;
  {
    rvtest::ScopedExpectMessages expect;
    EXPECT_FALSE(f->SetFitData(broken));
    EXPECT_TRUE(expect.HasError("Coefficient")) << expect.All();
  }
  EXPECT_EQ(f->GetNumberOfLevels(), 0);
  double x[3] = { 0, 0, 0 };
  EXPECT_EQ(f->EvaluateFunction(x), 1.0); // empty function: F = 1
  vtkNew<vtkPolyData> noField;
  noField->DeepCopy(fitter->GetOutput());
  noField->GetFieldData()->Initialize();
  {
    rvtest::ScopedExpectMessages expect;
    EXPECT_FALSE(f->SetFitData(noField));
    EXPECT_TRUE(expect.HasError("CSRBFBaseValue")) << expect.All();
  }
}

TEST_F(CSRBFFunctionTest, WideAndPortableGathersGiveBitwiseTheSameSums)
{
  if (!rv::HasWideLevelSums())
    GTEST_SKIP() << "this CPU has no AVX-512: only the portable gather exists";
  auto fitter = FitEllipsoid();
  const std::shared_ptr<const rv::CSRBFModel> model = fitter->GetImplicitFunction()->GetModel();
  ASSERT_TRUE(model);
  // Points on, near and away from the surface, and exactly at centres (r = 0), at every level.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 300; ++i)
    points.push_back({ u(rng), u(rng), u(rng) });
  for (const rv::CSRBFLevel& level : model->Levels)
    for (std::size_t i = 0; i < level.GetNumberOfCenters(); i += 97)
      points.push_back({ level.Centers[3 * i], level.Centers[3 * i + 1], level.Centers[3 * i + 2] });
  std::size_t compared = 0, nonzero = 0;
  for (const rv::CSRBFLevel& level : model->Levels)
    for (const auto& p : points)
      for (int order = 0; order <= 3; ++order)
      {
        rv::LevelSums wide, portable;
        rv::AllowWideLevelSums(true);
        rv::AccumulateLevelSums(level, model->GradientScale, p.data(), order, wide);
        rv::AllowWideLevelSums(false);
        rv::AccumulateLevelSums(level, model->GradientScale, p.data(), order, portable);
        rv::AllowWideLevelSums(true);
        ASSERT_EQ(std::memcmp(&wide, &portable, sizeof(rv::LevelSums)), 0)
          << "order " << order << " at " << p[0] << " " << p[1] << " " << p[2];
        ++compared;
        nonzero += wide.V[1] != 0.0 ? 1 : 0;
      }
  EXPECT_GT(nonzero, compared / 4); // most points see some centres
}

TEST_F(CSRBFFunctionTest, TheFittersOutputSharesItsModelUntilModified)
{
  auto fitter = FitEllipsoid();
  vtkPolyData* output = fitter->GetOutput();
  const std::shared_ptr<const rv::CSRBFModel> fitted = fitter->GetImplicitFunction()->GetModel();
  ASSERT_TRUE(fitted);
  // The fitter's very output, through the pipeline as a downstream filter sees it: shared.
  vtkNew<vtkCSRBFImplicitFunction> downstream;
  ASSERT_TRUE(downstream->SetFitData(output));
  EXPECT_EQ(downstream->GetModel(), fitted);
  // A copy of it is rebuilt (and is the same function).
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(output);
  vtkNew<vtkCSRBFImplicitFunction> rebuilt;
  ASSERT_TRUE(rebuilt->SetFitData(copy));
  EXPECT_NE(rebuilt->GetModel(), fitted);
  double x[3] = { 0.3, 0.5, 0.2 };
  EXPECT_EQ(rebuilt->EvaluateFunction(x), downstream->EvaluateFunction(x));
  // A modified output is rebuilt from its arrays: the edit takes effect.
  vtkDataArray* coefficients = output->GetPointData()->GetArray("Coefficient");
  ASSERT_TRUE(coefficients);
  const double before = downstream->EvaluateFunction(x);
  for (vtkIdType i = 0; i < coefficients->GetNumberOfTuples(); ++i)
    coefficients->SetComponent(i, 0, 0.0);
  coefficients->Modified();
  vtkNew<vtkCSRBFImplicitFunction> edited;
  ASSERT_TRUE(edited->SetFitData(output));
  EXPECT_NE(edited->GetModel(), fitted);
  EXPECT_NE(edited->EvaluateFunction(x), before);
}
