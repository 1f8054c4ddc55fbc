// SPDX-License-Identifier: BSD-3-Clause
// vtkCSRBFImplicitFunction: exact .vtp round trip, analytic derivatives, use by stock VTK filters.
#include "rvTestUtilities.h"

#include "rvCSRBFModel.h"
#include "rvLevelSums.h"
#include "rvSampledLevels.h"
#include "rvWendland.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"

#include "vtkClipPolyData.h"
#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <array>
#include <cmath>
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
  // Near the surface, at least 100 h from every centre: at a centre the 5th derivative of the C^4
  // kernel jumps, so a central difference of the 3rd derivatives straddling one (a centre within h)
  // is not even O(h) accurate there.
  const double points[][3] = { { 0.995, 0.013, 0.007 }, { 0.1, 0.69, 0.05 }, { 0.3, 0.3, 0.4 },
    { 0.004, 0.011, 0.497 } };
  const double h = 1e-5;
  vtkPolyData* centres = fitter->GetOutput();
  for (const auto& p : points)
  {
    double nearest = 1e300;
    for (vtkIdType i = 0; i < centres->GetNumberOfPoints(); ++i)
    {
      double c[3];
      centres->GetPoint(i, c);
      nearest = std::min(nearest, std::sqrt(vtkMath::Distance2BetweenPoints(c, p)));
    }
    ASSERT_GT(nearest, 100 * h);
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
          for (int d = 0; d < 3; ++d)
            EXPECT_NEAR((jp.T(b, c, d) - jm.T(b, c, d)) / (2 * h), j.Q(a, b, c, d),
              1e-4 * (1 + std::abs(j.Q(a, b, c, d))));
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
  std::size_t compared = 0, nonzero = 0, valueSumsDiffer = 0;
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
        if (order == 0)
        {
          // The fit's value sums: bitwise alike in both gathers, and the same sums up to rounding.
          rv::LevelSums wideValues, portableValues;
          rv::AccumulateLevelValues(level, model->GradientScale, p.data(), wideValues);
          rv::AllowWideLevelSums(false);
          rv::AccumulateLevelValues(level, model->GradientScale, p.data(), portableValues);
          rv::AllowWideLevelSums(true);
          ASSERT_EQ(std::memcmp(&wideValues, &portableValues, sizeof(rv::LevelSums)), 0)
            << "values at " << p[0] << " " << p[1] << " " << p[2];
          for (int k = 0; k < 3; ++k)
          {
            const double scale = std::abs(wide.V[k]) + wide.V[1] + 1e-300;
            ASSERT_NEAR(wideValues.V[k], wide.V[k], 1e-13 * scale) << k;
          }
          valueSumsDiffer += std::memcmp(&wideValues, &wide, sizeof(rv::LevelSums)) != 0 ? 1 : 0;
        }
      }
  EXPECT_GT(nonzero, compared / 4); // most points see some centres
  EXPECT_GT(valueSumsDiffer, 0u);    // a different summation order indeed (else the test proves little)
}

TEST_F(CSRBFFunctionTest, KernelRowsAreTheBruteForceEntriesWithTheValueSums)
{
  auto fitter = FitEllipsoid();
  const std::shared_ptr<const rv::CSRBFModel> model = fitter->GetImplicitFunction()->GetModel();
  ASSERT_TRUE(model);
  const double cut = 0.9;
  std::vector<std::size_t> index, index2[2];
  std::vector<double> phi, phi2[2];
  std::size_t rowsChecked = 0, entries = 0;
  for (const rv::CSRBFLevel& level : model->Levels)
  {
    const std::size_t n = level.GetNumberOfCenters();
    const double sigma = level.SupportRadius, radius2 = cut * cut * sigma * sigma;
    for (std::size_t j = 0; j < n; j += 1 + n / 200)
    {
      const double* x = level.Centers.data() + 3 * j;
      for (const bool wide : { true, false })
      {
        if (wide && !rv::HasWideLevelSums())
          continue;
        rv::AllowWideLevelSums(wide);
        // The strict upper triangle (first = j + 1) and a whole row (first = 0, as subsets ask).
        for (int f = 0; f < 2; ++f)
        {
          const std::size_t first = f == 0 ? j + 1 : 0;
          rv::LevelSums sums, values;
          const std::size_t count =
            rv::AccumulateLevelRow(level, model->GradientScale, x, first, radius2, index, phi, sums);
          rv::AccumulateLevelValues(level, model->GradientScale, x, values);
          ASSERT_EQ(std::memcmp(&sums, &values, sizeof(rv::LevelSums)), 0); // the same value sums
          // In ascending centre order, as the matrix rows need them.
          for (std::size_t e = 1; e < count; ++e)
            ASSERT_LT(index[e - 1], index[e]);
          // Brute force: every centre i >= first within the cut, each once, with psi(r / sigma).
          std::vector<std::pair<std::size_t, double>> expected;
          for (std::size_t i = first; i < n; ++i)
          {
            const double* c = level.Centers.data() + 3 * i;
            const double u0 = x[0] - c[0], u1 = x[1] - c[1], u2 = x[2] - c[2];
            const double r2 = u0 * u0 + u1 * u1 + u2 * u2;
            if (r2 < radius2)
            {
              expected.emplace_back(i, rv::WendlandC4::Value(std::sqrt(r2) * (1.0 / sigma)));
            }
          }
          ASSERT_EQ(count, expected.size());
          std::vector<std::pair<std::size_t, double>> got;
          for (std::size_t e = 0; e < count; ++e)
            got.emplace_back(index[e], phi[e]);
          std::sort(got.begin(), got.end());
          for (std::size_t e = 0; e < count; ++e)
          {
            ASSERT_EQ(got[e].first, expected[e].first);
            ASSERT_EQ(got[e].second, expected[e].second); // bitwise WendlandC4::Value
          }
          if (wide || !rv::HasWideLevelSums())
          {
            index2[f].assign(index.begin(), index.begin() + count);
            phi2[f].assign(phi.begin(), phi.begin() + count);
          }
          else
          {
            // Portable and AVX-512 rows: the same entries in the same order, bitwise.
            ASSERT_EQ(index2[f].size(), count);
            ASSERT_TRUE(std::equal(index2[f].begin(), index2[f].end(), index.begin()));
            ASSERT_EQ(std::memcmp(phi2[f].data(), phi.data(), count * sizeof(double)), 0);
          }
          entries += count;
          ++rowsChecked;
        }
      }
      rv::AllowWideLevelSums(true);
    }
  }
  EXPECT_GT(rowsChecked, 500u);
  EXPECT_GT(entries, 50 * rowsChecked); // rows with real neighbourhoods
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

TEST_F(CSRBFFunctionTest, SampledCoarseLevelsMatchTheDirectEvaluation)
{
  // rv::SampledLevels: the coarse levels' 4th-order expansions from grid cells, against the model's
  // own evaluation, at the vertices of a finer mesh of the same surface and at points off it.
  auto fitter = FitEllipsoid();
  const std::shared_ptr<const rv::CSRBFModel> model = fitter->GetImplicitFunction()->GetModel();
  ASSERT_TRUE(model);
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.7, 0.5, 5);
  std::vector<double> points(3 * mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    mesh->GetPoint(i, &points[3 * i]);
  const std::size_t n = points.size() / 3;
  double worstThird[2] = { 0.0, 0.0 };
  for (double samplesPerRadius : { 8.0, 24.0 })
  {
    rv::SampledLevelsParameters parameters;
    parameters.SamplesPerRadius = samplesPerRadius;
    parameters.MaximumSamplesPerPoint = 0.5;
    rv::SampledLevels sampled;
    sampled.Build(*model, 0, points.data(), n, parameters, rv::ExecutionContext());
    ASSERT_GT(sampled.GetNumberOfSampledLevels(), 1);
    ASSERT_LT(sampled.GetNumberOfSampledLevels(), model->GetNumberOfLevels());
    EXPECT_LE(sampled.GetNumberOfSamples(), n / 2);
    // Worst error of each order over the vertices, relative to the mean magnitude of that order.
    double err[4] = { 0, 0, 0, 0 }, mag[4] = { 0, 0, 0, 0 };
    for (std::size_t i = 0; i < n; i += 7)
    {
      rv::Jet direct, approx;
      model->EvaluateJet(&points[3 * i], 3, direct);
      sampled.EvaluateJet(&points[3 * i], 3, approx);
      err[0] = std::max(err[0], std::abs(direct.Value - approx.Value));
      mag[0] += 1.0; // F = 0 on the surface: the value error is measured against 1 (F far away)
      for (int a = 0; a < 3; ++a)
      {
        err[1] = std::max(err[1], std::abs(direct.Gradient[a] - approx.Gradient[a]));
        mag[1] += std::abs(direct.Gradient[a]) / 3;
      }
      for (int a = 0; a < 6; ++a)
      {
        err[2] = std::max(err[2], std::abs(direct.Hessian[a] - approx.Hessian[a]));
        mag[2] += std::abs(direct.Hessian[a]) / 6;
      }
      for (int a = 0; a < 10; ++a)
      {
        err[3] = std::max(err[3], std::abs(direct.Third[a] - approx.Third[a]));
        mag[3] += std::abs(direct.Third[a]) / 10;
      }
    }
    const double count = mag[0];
    for (int k = 1; k < 4; ++k)
      mag[k] /= count;
    std::cout << "SamplesPerRadius " << samplesPerRadius << ": " << sampled.GetNumberOfSampledLevels()
              << " of " << model->GetNumberOfLevels() << " levels sampled, " << sampled.GetNumberOfSamples()
              << " samples for " << n << " points; worst error / mean magnitude: value " << err[0]
              << ", gradient " << err[1] / mag[1] << ", Hessian " << err[2] / mag[2] << ", third "
              << err[3] / mag[3] << "\n";
    worstThird[samplesPerRadius > 10.0 ? 1 : 0] = err[3] / mag[3];
    if (samplesPerRadius > 10.0)
    {
      // Measured (the default 24) on the default fit: value 1.2e-5 (F's unit: lengths of the
      // normalised frame, where the projection tolerance is 1e-4), gradient 1.3e-4, Hessian 3.4e-3,
      // third 0.12 of the mean. Third derivatives off by up to 12 % at single points are why the
      // curvature stage samples no levels by default (vtkImplicitCurvature::SampleCoarseLevels).
      EXPECT_LT(err[0], 5e-5);
      EXPECT_LT(err[1] / mag[1], 2e-4);
      EXPECT_LT(err[2] / mag[2], 5e-3);
      EXPECT_LT(err[3] / mag[3], 0.2);
      // An anchor keeps the expansion of its cell for points around it; far from the points given to
      // Build, the model is evaluated directly.
      const double* v = &points[0];
      const double near[3] = { v[0] + 1e-3, v[1] - 1e-3, v[2] + 2e-3 };
      rv::Jet anchored, direct;
      sampled.EvaluateJet(near, 3, anchored, v);
      model->EvaluateJet(near, 3, direct);
      EXPECT_NEAR(anchored.Value, direct.Value, 5e-5);
      const double far[3] = { 5.0, 5.0, 5.0 };
      sampled.EvaluateJet(far, 2, anchored);
      model->EvaluateJet(far, 2, direct);
      EXPECT_EQ(anchored.Value, direct.Value);
    }
    const double* v = &points[0];
    rv::Jet anchored, direct;
    // 4th derivatives are never approximated.
    sampled.EvaluateJet(v, 4, anchored);
    model->EvaluateJet(v, 4, direct);
    EXPECT_EQ(std::memcmp(&anchored, &direct, sizeof(rv::Jet)), 0);
  }
  // The truncation error shrinks as (spacing / radius)^2 for the third derivatives: 3x finer, >= 9x.
  EXPECT_GT(worstThird[0], 9.0 * worstThird[1]);
}
