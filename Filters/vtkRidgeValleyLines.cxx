// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyLines.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyExtractor.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkRidgeValleyLines);

namespace
{
/// Progress range of each stage within the one-step filter.
struct StageRange
{
  vtkAlgorithm* Stage;
  double Begin, End;
};
} // namespace

vtkRidgeValleyLines::vtkRidgeValleyLines()
  : Input(vtkSmartPointer<vtkPolyData>::New())
  , Fitter(vtkSmartPointer<vtkCSRBFImplicitFitter>::New())
  , CurvatureStage(vtkSmartPointer<vtkImplicitCurvature>::New())
  , Extractor(vtkSmartPointer<vtkRidgeValleyExtractor>::New())
  , Strength(vtkSmartPointer<vtkRidgeStrengthFilter>::New())
  , ProgressObserver(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->Fitter->SetInputData(this->Input);
  this->CurvatureStage->SetInputData(this->Input);
  this->CurvatureStage->SetFitConnection(this->Fitter->GetOutputPort());
  this->Extractor->SetInputConnection(this->CurvatureStage->GetOutputPort());
  this->Strength->SetInputConnection(this->Extractor->GetOutputPort());
  this->ProgressObserver->SetCallback(&vtkRidgeValleyLines::OnStageProgress);
  this->ProgressObserver->SetClientData(this);
  for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(this->Fitter),
         static_cast<vtkAlgorithm*>(this->CurvatureStage), static_cast<vtkAlgorithm*>(this->Extractor),
         static_cast<vtkAlgorithm*>(this->Strength) })
  {
    stage->AddObserver(vtkCommand::ProgressEvent, this->ProgressObserver);
  }
}

vtkRidgeValleyLines::~vtkRidgeValleyLines() = default;

vtkCSRBFImplicitFitter* vtkRidgeValleyLines::GetFitter()
{
  return this->Fitter;
}
vtkImplicitCurvature* vtkRidgeValleyLines::GetCurvature()
{
  return this->CurvatureStage;
}
vtkRidgeValleyExtractor* vtkRidgeValleyLines::GetExtractor()
{
  return this->Extractor;
}
vtkRidgeStrengthFilter* vtkRidgeValleyLines::GetStrengthFilter()
{
  return this->Strength;
}

void vtkRidgeValleyLines::OnStageProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<vtkRidgeValleyLines*>(clientData);
  auto* stage = vtkAlgorithm::SafeDownCast(caller);
  const double progress = callData ? *static_cast<double*>(callData) : 0.0;
  const StageRange ranges[4] = { { self->Fitter, 0.0, 0.5 }, { self->CurvatureStage, 0.5, 0.9 },
    { self->Extractor, 0.9, 0.98 }, { self->Strength, 0.98, 1.0 } };
  for (const StageRange& r : ranges)
  {
    if (r.Stage == stage)
    {
      self->UpdateProgress(r.Begin + (r.End - r.Begin) * progress);
    }
  }
  if (self->GetAbortExecute() && stage)
  {
    stage->SetAbortExecute(1);
  }
}

int vtkRidgeValleyLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro("No input.");
    return 1;
  }
  // Replace the stages' input only when the real input changed, so unchanged stages do not re-run.
  if (input->GetMTime() != this->InputTime)
  {
    this->Input->ShallowCopy(input);
    this->InputTime = input->GetMTime();
  }

  this->Fitter->SetMaximumLevel(this->MaximumLevel);
  this->Fitter->SetSupportFactor(this->SupportFactor);
  this->Fitter->SetRegularization(this->Regularization);
  this->Fitter->Update();
  if (this->GetAbortExecute())
  {
    this->Fitter->Modified(); // an aborted stage must run again next time
    return 1;
  }
  const int levels = this->Fitter->GetNumberOfLevels();
  if (levels == 0)
  {
    return 1; // the fitter reported why
  }
  this->CurvatureStage->SetEvaluationLevel(
    this->SmoothingLevels > 0 ? std::max(1, levels - this->SmoothingLevels) : 0);
  this->CurvatureStage->SetPrecision(this->Precision);
  this->Extractor->SetExtractRidges(this->ExtractRidges);
  this->Extractor->SetExtractValleys(this->ExtractValleys);
  this->Extractor->SetDerivativeTest(this->DerivativeTest);
  this->Extractor->SetUmbilicTolerance(this->UmbilicTolerance);
  this->Extractor->SetBoundaryRings(this->BoundaryRings);
  if (this->DerivativeTest == 1)
  {
    this->CurvatureStage->ComputeSecondDerivativesOn();
  }
  else
  {
    this->CurvatureStage->ComputeSecondDerivativesOff();
  }
  this->Strength->SetThreshold(this->Threshold);
  this->Strength->SetThicknessScale(this->ThicknessScale);
  this->Strength->Update();
  if (this->GetAbortExecute())
  {
    this->CurvatureStage->Modified();
    this->Extractor->Modified();
    this->Strength->Modified();
    return 1;
  }
  output->ShallowCopy(this->Strength->GetOutput());
  return 1;
}

void vtkRidgeValleyLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "SmoothingLevels: " << this->SmoothingLevels << "\n";
  os << indent << "Precision: " << this->Precision << "\n";
  os << indent << "ExtractRidges: " << (this->ExtractRidges ? "On" : "Off") << "\n";
  os << indent << "ExtractValleys: " << (this->ExtractValleys ? "On" : "Off") << "\n";
  os << indent << "DerivativeTest: " << this->DerivativeTest << "\n";
  os << indent << "UmbilicTolerance: " << this->UmbilicTolerance << "\n";
  os << indent << "BoundaryRings: " << this->BoundaryRings << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "ThicknessScale: " << this->ThicknessScale << "\n";
}
