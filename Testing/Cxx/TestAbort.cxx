// SPDX-License-Identifier: BSD-3-Clause
// Aborting a run (vtkAlgorithm::AbortExecute, ParaView's progress-bar button) leaves an empty output
// and no stale state: the next run gives the normal result.
#include "rvTestUtilities.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeValleyLines.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkPolyData.h"

#include <vector>

using AbortTest = rvtest::Test;

namespace
{
struct AbortAt
{
  double Fraction;
  int Calls = 0;
  static void Callback(vtkObject* caller, unsigned long, void* client, void* call)
  {
    auto* self = static_cast<AbortAt*>(client);
    ++self->Calls;
    if (*static_cast<double*>(call) >= self->Fraction)
    {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
    }
  }
};
} // namespace

TEST_F(AbortTest, AbortedRunsAreEmptyAndTheNextRunIsNormal)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.75, 0.5, 5);
  vtkNew<vtkRidgeValleyLines> reference;
  reference->SetInputData(mesh);
  reference->Update();
  const vtkIdType expected = reference->GetOutput()->GetNumberOfCells();
  const vtkIdType expectedPoints = reference->GetOutput()->GetNumberOfPoints();
  ASSERT_GT(expected, 0);

  for (double fraction : { 0.1, 0.6, 0.95 }) // during the fit, the curvature, the tracing
  {
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(mesh);
    AbortAt abort{ fraction };
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(&AbortAt::Callback);
    observer->SetClientData(&abort);
    const unsigned long tag = lines->AddObserver(vtkCommand::ProgressEvent, observer);
    lines->Update();
    EXPECT_GT(abort.Calls, 0) << "no progress was reported";
    EXPECT_EQ(lines->GetOutput()->GetNumberOfCells(), 0) << "aborted at " << fraction;
    // Whoever aborted clears the flag (VTK does not; ParaView's progress handler does), then updates.
    lines->RemoveObserver(tag);
    lines->SetAbortExecute(0);
    lines->Update();
    EXPECT_EQ(lines->GetOutput()->GetNumberOfCells(), expected) << "rerun after abort at " << fraction;
    EXPECT_EQ(lines->GetOutput()->GetNumberOfPoints(), expectedPoints) << fraction;
  }
}

TEST_F(AbortTest, ProgressMovesThroughTheFitAndTheCurvatureStage)
{
  // ParaView's progress bar follows ProgressEvent: it must move during the long finest-level solve and
  // the per-vertex evaluation, never backwards, and end at 1.
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.75, 0.5, 6);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  std::vector<double> values;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
    { static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call)); });
  observer->SetClientData(&values);
  lines->AddObserver(vtkCommand::ProgressEvent, observer);
  lines->Update();
  ASSERT_GT(values.size(), 20u);
  int duringFit = 0, duringCurvature = 0;
  for (std::size_t i = 1; i < values.size(); ++i)
  {
    EXPECT_GE(values[i], values[i - 1] - 1e-12) << i;
    duringFit += (values[i] > 0.0 && values[i] < 0.5) ? 1 : 0;
    duringCurvature += (values[i] > 0.5 && values[i] < 0.9) ? 1 : 0;
  }
  EXPECT_GT(duringFit, 10);
  EXPECT_GT(duringCurvature, 5);
  EXPECT_NEAR(values.back(), 1.0, 1e-12);
}

TEST_F(AbortTest, ChangingTheThresholdDoesNotRefit)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.75, 0.5, 4);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  int fits = 0, curvatures = 0;
  vtkNew<vtkCallbackCommand> countFit, countCurvature;
  countFit->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  countFit->SetClientData(&fits);
  countCurvature->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  countCurvature->SetClientData(&curvatures);
  lines->GetFitter()->AddObserver(vtkCommand::StartEvent, countFit);
  lines->GetCurvature()->AddObserver(vtkCommand::StartEvent, countCurvature);
  lines->Update();
  EXPECT_EQ(fits, 1);
  lines->SetThreshold(2.0);
  lines->Update();
  lines->SetExtractValleys(false);
  lines->Update();
  EXPECT_EQ(fits, 1) << "a strength or tracing change refitted";
  EXPECT_EQ(curvatures, 1) << "a strength or tracing change re-evaluated the curvature";
  lines->SetSmoothingLevels(1);
  lines->Update();
  EXPECT_EQ(fits, 1) << "smoothing (evaluation level) refitted";
  EXPECT_EQ(curvatures, 2);
  lines->SetSupportFactor(5.0);
  lines->Update();
  EXPECT_EQ(fits, 2); // a fit property refits
  mesh->Modified();
  lines->Modified();
  lines->Update();
  EXPECT_EQ(fits, 3); // a modified input refits
}
