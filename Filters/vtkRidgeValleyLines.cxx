// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyLines.h"

#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyExtractor.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <chrono>

vtkStandardNewMacro(vtkRidgeValleyLines);

namespace names = vtkRidgeValleyArrayNames;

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
  for (vtkAlgorithm* stage : this->Stages())
  {
    stage->AddObserver(vtkCommand::ProgressEvent, this->ProgressObserver);
    stage->SetContainerAlgorithm(this); // stage->CheckAbort() sees this filter's abort
  }
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkRidgeValleyLines::~vtkRidgeValleyLines()
{
  this->SetController(nullptr);
}

void vtkRidgeValleyLines::SetController(vtkMultiProcessController* controller)
{
  if (controller == this->Controller)
  {
    return;
  }
  if (this->Controller)
  {
    this->Controller->UnRegister(this);
  }
  this->Controller = controller;
  if (controller)
  {
    controller->Register(this);
  }
  this->Fitter->SetController(controller);
  this->CurvatureStage->SetController(controller);
  this->Extractor->SetController(controller);
  this->Strength->SetController(controller);
  this->Modified();
}

int vtkRidgeValleyLines::FillInputPortInformation(int, vtkInformation* info)
{
  vtkRidgeValleyMesh::AcceptSurfaces(info);
  return 1;
}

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
}

std::array<vtkAlgorithm*, 4> vtkRidgeValleyLines::Stages()
{
  return { this->Fitter, this->CurvatureStage, this->Extractor, this->Strength };
}

int vtkRidgeValleyLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkSmartPointer<vtkPolyData> surface = vtkRidgeValleyMesh::AsSurface(input);
  if (!surface)
  {
    vtkErrorMacro("No input.");
    return 1;
  }
  // Replace the stages' input only when the real input changed, so unchanged stages do not re-run.
  if (input->GetMTime() != this->InputTime)
  {
    this->Input->ShallowCopy(surface);
    this->InputTime = input->GetMTime();
  }

  // Stages run one by one, so that an abort stops at the running stage; an aborted stage is marked
  // modified so that it runs again next time, and its outputs are not passed on.
  for (vtkAlgorithm* stage : this->Stages())
  {
    stage->SetAbortExecute(0);
  }
  auto aborted = [this](vtkAlgorithm* stage)
  {
    if (!this->CheckAbort() && !stage->GetAbortOutput())
    {
      return false;
    }
    for (vtkAlgorithm* s : this->Stages())
    {
      s->Modified();
    }
    return true;
  };

  // Wall time of each stage's update in this call (0 for a stage that did not need to re-run) and the
  // bytes this process received from the others (distributed runs), reported as field data.
  double seconds[4] = { 0.0, 0.0, 0.0, 0.0 };
  const std::uint64_t bytesBefore = vtkRidgeValleyDistributed::GetReceivedBytes();
  auto timed = [&seconds](int stage, vtkAlgorithm* algorithm)
  {
    const auto t0 = std::chrono::steady_clock::now();
    algorithm->Update();
    seconds[stage] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  this->Fitter->SetMaximumLevel(this->MaximumLevel);
  this->Fitter->SetSupportFactor(this->SupportFactor);
  this->Fitter->SetRegularization(this->Regularization);
  timed(0, this->Fitter);
  if (aborted(this->Fitter))
  {
    return 1;
  }
  const int levels = this->Fitter->GetNumberOfLevels();
  // The fit failed (the fitter reported why). Distributed, the fit is global, but a rank with an
  // empty piece has no part of F: the ranks decide together, so that all run the next stages.
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  if (controller ? vtkRidgeValleyDistributed::AllSum(controller, levels > 0 ? 1.0 : 0.0) == 0.0
                 : levels == 0)
  {
    return 1;
  }
  this->CurvatureStage->SetEvaluationLevel(
    this->SmoothingLevels > 0 ? std::max(1, levels - this->SmoothingLevels) : 0);
  this->CurvatureStage->SetPrecision(this->Precision);
  this->CurvatureStage->SetComputeSecondDerivatives(this->DerivativeTest == 1);
  timed(1, this->CurvatureStage);
  if (aborted(this->CurvatureStage))
  {
    return 1;
  }
  this->Extractor->SetExtractRidges(this->ExtractRidges);
  this->Extractor->SetExtractValleys(this->ExtractValleys);
  this->Extractor->SetDerivativeTest(this->DerivativeTest);
  this->Extractor->SetUmbilicTolerance(this->UmbilicTolerance);
  this->Extractor->SetBoundaryRings(this->BoundaryRings);
  this->Extractor->SetBridgeGaps(this->BridgeGaps);
  timed(2, this->Extractor);
  if (aborted(this->Extractor))
  {
    return 1;
  }
  this->Strength->SetThreshold(this->Threshold);
  this->Strength->SetThicknessScale(this->ThicknessScale);
  timed(3, this->Strength);
  if (aborted(this->Strength))
  {
    return 1;
  }
  output->ShallowCopy(this->Strength->GetOutput());
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(output->GetFieldData());
  vtkNew<vtkDoubleArray> stageSeconds;
  stageSeconds->SetName(names::StageSeconds);
  for (double t : seconds)
  {
    stageSeconds->InsertNextValue(t);
  }
  fd->AddArray(stageSeconds);
  vtkNew<vtkDoubleArray> received;
  received->SetName(names::ReceivedBytes);
  received->InsertNextValue(
    static_cast<double>(vtkRidgeValleyDistributed::GetReceivedBytes() - bytesBefore));
  fd->AddArray(received);
  output->SetFieldData(fd);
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
  os << indent << "BridgeGaps: " << this->BridgeGaps << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "ThicknessScale: " << this->ThicknessScale << "\n";
}
