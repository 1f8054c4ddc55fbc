// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyLines.h"

#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyGuard.h"
#include "vtkRidgeValleyMesh.h"

#include "rvCSRBFModel.h"
#include "rvJet.h"
#include "rvNoiseAdaptation.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyExtractor.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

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

/// Runs the stages one by one, timing each (0 for a stage that did not need to re-run), so that
/// an abort stops at the running stage.
struct vtkRidgeValleyLines::StageClock
{
  double Seconds[4] = { 0.0, 0.0, 0.0, 0.0 };
  vtkRidgeValleyLines* Self;
  /// Updates the stage; false when it (or this filter) was aborted.
  bool Run(int stage, vtkAlgorithm* algorithm)
  {
    const auto t0 = std::chrono::steady_clock::now();
    algorithm->Update();
    this->Seconds[stage] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return !this->Self->StageAborted(algorithm);
  }
};

bool vtkRidgeValleyLines::StageAborted(vtkAlgorithm* stage)
{
  if (!this->CheckAbort() && !stage->GetAbortOutput())
  {
    return false;
  }
  // An aborted stage is marked modified so that it runs again next time; its outputs are not passed on.
  for (vtkAlgorithm* s : this->Stages())
  {
    s->Modified();
  }
  return true;
}

int vtkRidgeValleyLines::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); },
    this->Controller);
}

int vtkRidgeValleyLines::Process(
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
    // Points that coincide exactly are one vertex of the surface: a reader may have split them
    // (VTK's OBJ reader gives every corner of a textured mesh its own point), and triangles that
    // share no vertex leave the tracing no edge to cross.
    vtkSmartPointer<vtkPolyData> merged =
      vtkRidgeValleyMesh::MergeCoincidentPoints(surface, &this->InputFirstCopy);
    if (!merged)
    {
      this->InputFirstCopy.clear();
    }
    this->Input->ShallowCopy(merged ? merged : surface);
    this->InputTime = input->GetMTime();
  }
  for (vtkAlgorithm* stage : this->Stages())
  {
    stage->SetAbortExecute(0);
  }
  StageClock clock{ {}, this };
  const std::uint64_t bytesBefore = vtkRidgeValleyDistributed::GetReceivedBytes();
  if (!this->Fit(clock))
  {
    return 1;
  }
  const bool adapted = this->NoiseAdaptation != NOISE_ADAPTATION_OFF && this->Noise.Noisy;
  const int evaluationLevel = this->EvaluationLevel(adapted);
  // On a noisy mesh the analytic test: the finite-difference test (4) on the edge's end values
  // breaks the lines of the smoothed F_k into pieces that a threshold drops (Fig. 5 with 0.1 % noise,
  // 86,688 vertices: T >= 1 ridge recall 0.79 -> 0.94; see the class description).
  const int derivativeTest = adapted ? vtkRidgeValleyExtractor::ANALYTIC : this->DerivativeTest;
  this->CurvatureStage->SetEvaluationLevel(evaluationLevel);
  this->CurvatureStage->SetPrecision(this->Precision);
  this->CurvatureStage->SetComputeSecondDerivatives(
    derivativeTest != vtkRidgeValleyExtractor::FINITE_DIFFERENCE);
  this->CurvatureStage->SetSecondDerivativesAtCrossingsOnly(true); // all the extractor reads
  if (!clock.Run(1, this->CurvatureStage))
  {
    return 1;
  }
  this->Extractor->SetExtractRidges(this->ExtractRidges);
  this->Extractor->SetExtractValleys(this->ExtractValleys);
  this->Extractor->SetDerivativeTest(derivativeTest);
  this->Extractor->SetUmbilicTolerance(this->UmbilicTolerance);
  this->Extractor->SetBoundaryRings(this->BoundaryRings);
  this->Extractor->SetBridgeGaps(this->BridgeGaps);
  this->Extractor->SetJoinGaps(adapted ? rv::NoisyJoinGaps : 0.0);
  if (!clock.Run(2, this->Extractor))
  {
    return 1;
  }
  const double threshold =
    this->Threshold >= 0.0 ? this->Threshold : (adapted ? rv::AdaptedThreshold : 0.0);
  this->Strength->SetThreshold(threshold);
  this->Strength->SetThicknessScale(this->ThicknessScale);
  if (!clock.Run(3, this->Strength))
  {
    return 1;
  }
  output->ShallowCopy(this->Strength->GetOutput());
  this->MapMeshEdgesToInput(output);
  this->AddFieldData(output, clock.Seconds, evaluationLevel, threshold,
    vtkRidgeValleyDistributed::GetReceivedBytes() - bytesBefore);
  return 1;
}

void vtkRidgeValleyLines::MapMeshEdgesToInput(vtkPolyData* output)
{
  vtkDataArray* edges = output->GetPointData()->GetArray(names::MeshEdge);
  if (this->InputFirstCopy.empty() || !edges)
  {
    return;
  }
  vtkSmartPointer<vtkDataArray> mapped = vtkSmartPointer<vtkDataArray>::Take(edges->NewInstance());
  mapped->DeepCopy(edges);
  const vtkIdType merged = static_cast<vtkIdType>(this->InputFirstCopy.size());
  for (vtkIdType i = 0; i < mapped->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < mapped->GetNumberOfComponents(); ++c)
    {
      const double v = mapped->GetComponent(i, c);
      if (v >= 0.0 && v < static_cast<double>(merged))
      {
        mapped->SetComponent(i, c, static_cast<double>(this->InputFirstCopy[static_cast<std::size_t>(v)]));
      }
    }
  }
  output->GetPointData()->AddArray(mapped); // replaces the array of the same name
}

void vtkRidgeValleyLines::ConfigureFit(bool noisy)
{
  const rv::AdaptedFitSettings s = rv::FitSettingsFor(noisy, this->NoiseEstimate(), this->SupportFactor,
    this->Regularization, vtkCSRBFImplicitFitter::DefaultRepresentativeFitRadius,
    vtkCSRBFImplicitFitter::DefaultMinimumBlendCellSize);
  this->Fitter->SetMaximumLevel(this->MaximumLevel);
  this->Fitter->SetSupportFactor(s.SupportFactor);
  this->Fitter->SetRegularization(s.Regularization);
  this->Fitter->SetRepresentativeFitRadius(s.RepresentativeFitRadius);
  this->Fitter->SetMinimumBlendCellSize(s.MinimumBlendCellSize);
}

rv::NoiseEstimate vtkRidgeValleyLines::NoiseEstimate() const
{
  rv::NoiseEstimate e;
  e.Sigma = this->Noise.Sigma;
  e.CoarseSigma = this->Noise.CoarseSigma;
  e.Spacing = this->Noise.Spacing;
  return e;
}

namespace
{
/// Relays the warnings of a stage that may run twice in one update (a noise decision refits) once
/// each: the fitter's warnings about the input (points without a usable normal, ...).
class WarningRelay
{
public:
  explicit WarningRelay(vtkAlgorithm* stage)
    : Stage(stage)
  {
    this->Command->SetClientData(&this->Shown);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void* callData)
      {
        auto* shown = static_cast<std::vector<std::string>*>(clientData);
        const std::string text = callData ? static_cast<const char*>(callData) : "";
        if (std::find(shown->begin(), shown->end(), text) == shown->end())
        {
          shown->push_back(text);
          vtkOutputWindowDisplayWarningText(text.c_str());
        }
      });
    this->Tag = stage->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  ~WarningRelay() { this->Stage->RemoveObserver(this->Tag); }
  WarningRelay(const WarningRelay&) = delete;
  WarningRelay& operator=(const WarningRelay&) = delete;

private:
  vtkAlgorithm* Stage;
  unsigned long Tag = 0;
  std::vector<std::string> Shown;
  vtkNew<vtkCallbackCommand> Command;
};
} // namespace

bool vtkRidgeValleyLines::Fit(StageClock& clock)
{
  // Fit with the user's settings, or with the noisy-mesh ones when the (still valid) last noise
  // decision said so; a new decision may then refit once.
  const double fitProperties[3] = { static_cast<double>(this->MaximumLevel), this->SupportFactor,
    this->Regularization };
  const bool estimate = this->NoiseAdaptation != NOISE_ADAPTATION_OFF;
  const bool decided = estimate && this->Noise.InputTime == this->InputTime &&
    this->Noise.Mode == this->NoiseAdaptation &&
    std::equal(fitProperties, fitProperties + 3, this->Noise.FitProperties);
  this->ConfigureFit(decided && this->Noise.Noisy);
  std::unique_ptr<WarningRelay> relay;
  if (estimate && !decided)
  {
    relay.reset(new WarningRelay(this->Fitter));
  }
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  // The fit failed (the fitter reported why). Distributed, the fit is global, but a rank with an
  // empty piece has no part of F: the ranks decide together, so that all run the next stages.
  auto fitFailed = [this, controller]()
  {
    const int levels = this->Fitter->GetNumberOfLevels();
    return controller ? vtkRidgeValleyDistributed::AllSum(controller, levels > 0 ? 1.0 : 0.0) == 0.0
                      : levels == 0;
  };
  if (!clock.Run(0, this->Fitter) || fitFailed())
  {
    return false;
  }
  if (estimate && !decided)
  {
    this->Noise = NoiseDecision();
    this->Noise.InputTime = this->InputTime;
    this->Noise.Mode = this->NoiseAdaptation;
    std::copy(fitProperties, fitProperties + 3, this->Noise.FitProperties);
    this->EstimateNoise(this->Noise.Sigma, this->Noise.CoarseSigma, this->Noise.Spacing);
    this->Noise.Noisy =
      this->NoiseAdaptation == NOISE_ADAPTATION_ON || rv::IsNoisy(this->NoiseEstimate());
    if (this->Noise.Noisy)
    {
      const double first = clock.Seconds[0];
      this->ConfigureFit(true);
      const bool fitted = clock.Run(0, this->Fitter);
      clock.Seconds[0] += first;
      if (!fitted || fitFailed())
      {
        return false;
      }
    }
  }
  return true;
}

int vtkRidgeValleyLines::EvaluationLevel(bool adapted)
{
  const int levels = this->Fitter->GetNumberOfLevels();
  if (this->SmoothingLevels > 0)
  {
    return std::max(1, levels - this->SmoothingLevels);
  }
  if (adapted && levels >= 2)
  {
    vtkCSRBFImplicitFunction* f = this->Fitter->GetImplicitFunction();
    return rv::AdaptedEvaluationLevel(this->NoiseEstimate(), levels, this->Fitter->GetSupportFactor(),
      [f](int k) { return f->GetLevelSupportRadius(k); });
  }
  return 0;
}

void vtkRidgeValleyLines::AddFieldData(vtkPolyData* output, const double seconds[4],
  int evaluationLevel, double threshold, std::uint64_t receivedBytes)
{
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(output->GetFieldData());
  auto add = [&fd](const char* name, std::initializer_list<double> values)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    for (double v : values)
    {
      a->InsertNextValue(v);
    }
    fd->AddArray(a);
  };
  add(names::StageSeconds, { seconds[0], seconds[1], seconds[2], seconds[3] });
  add(names::EvaluationLevel, { static_cast<double>(evaluationLevel) });
  add(names::StrengthThreshold, { threshold });
  if (this->NoiseAdaptation != NOISE_ADAPTATION_OFF)
  {
    add(names::NoiseEstimate, { this->Noise.Sigma, this->Noise.Spacing, this->Noise.CoarseSigma });
  }
  add(names::ReceivedBytes, { static_cast<double>(receivedBytes) });
  output->SetFieldData(fd);
}

void vtkRidgeValleyLines::EstimateNoise(double& sigma, double& coarseSigma, double& spacing)
{
  // Distances of sampled vertices to F_{n-1} and F_{n-2}, and edge lengths of sampled cells, on
  // this piece.
  std::vector<double> distances[2];
  double edgeSum = 0.0, edgeCount = 0.0;
  vtkNew<vtkCSRBFImplicitFunction> f;
  const int levels = this->Fitter->GetNumberOfLevels();
  const vtkIdType n = this->Input->GetNumberOfPoints();
  if (levels >= 2 && n > 0 && f->SetFitData(this->Fitter->GetOutput()))
  {
    const vtkIdType stride = std::max<vtkIdType>(1, n / static_cast<vtkIdType>(rv::NoiseSamples));
    const vtkIdType samples = (n + stride - 1) / stride;
    const std::shared_ptr<const rv::CSRBFModel> model = f->GetModel();
    vtkPolyData* input = this->Input;
    const rv::ExecutionContext execution = vtkRidgeValleyExecution::Make(nullptr);
    for (int c = 0; c < 2 && levels - 1 - c >= 1; ++c)
    {
      // Sample s is vertex s * stride; a sample whose distance is undefined stays NaN and is left out.
      const int level = levels - 1 - c;
      std::vector<double> sampled(static_cast<std::size_t>(samples));
      execution.For(0, static_cast<std::size_t>(samples), 64,
        [&](std::size_t s0, std::size_t s1)
        {
          rv::Jet jet;
          for (std::size_t s = s0; s < s1; ++s)
          {
            double x[3];
            input->GetPoint(static_cast<vtkIdType>(s) * stride, x);
            const double value = model->EvaluateValue(x, level);
            model->EvaluateJet(x, 1, jet, level);
            const double* g = jet.Gradient.data();
            const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
            sampled[s] = norm > 0.0 && std::isfinite(value) && std::isfinite(norm)
              ? std::abs(value) / norm
              : std::numeric_limits<double>::quiet_NaN();
          }
        });
      std::copy_if(sampled.begin(), sampled.end(), std::back_inserter(distances[c]),
        [](double d) { return !std::isnan(d); });
    }
    for (vtkCellArray* cells : { this->Input->GetPolys(), this->Input->GetStrips() })
    {
      const vtkIdType numCells = cells ? cells->GetNumberOfCells() : 0;
      const vtkIdType cellStride = std::max<vtkIdType>(1, numCells / static_cast<vtkIdType>(rv::NoiseSamples));
      for (vtkIdType c = 0; c < numCells; c += cellStride)
      {
        vtkIdType npts = 0;
        const vtkIdType* pts = nullptr;
        cells->GetCellAtId(c, npts, pts);
        for (vtkIdType q = 0; q + 1 < npts && q < 2; ++q)
        {
          if (pts[q] < 0 || pts[q] >= n || pts[q + 1] < 0 || pts[q + 1] >= n)
          {
            continue; // (the stages report such a mesh as unusable)
          }
          double a[3], b[3];
          this->Input->GetPoint(pts[q], a);
          this->Input->GetPoint(pts[q + 1], b);
          edgeSum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
          edgeCount += 1.0;
        }
      }
    }
  }
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  // Median over this piece; distributed, the pieces' medians weighted by their sample counts. For
  // Gaussian noise the median of |distance| is 0.6745 sigma.
  double* estimates[2] = { &sigma, &coarseSigma };
  for (int c = 0; c < 2; ++c)
  {
    std::vector<double>& d = distances[c];
    double median = 0.0;
    if (!d.empty())
    {
      auto mid = d.begin() + d.size() / 2;
      std::nth_element(d.begin(), mid, d.end());
      median = *mid;
    }
    double weighted = median * static_cast<double>(d.size());
    double count = static_cast<double>(d.size());
    if (controller)
    {
      weighted = vtkRidgeValleyDistributed::AllSum(controller, weighted);
      count = vtkRidgeValleyDistributed::AllSum(controller, count);
    }
    *estimates[c] = count > 0.0 ? rv::SigmaFromMedianDistance(weighted / count) : 0.0;
  }
  if (controller)
  {
    edgeSum = vtkRidgeValleyDistributed::AllSum(controller, edgeSum);
    edgeCount = vtkRidgeValleyDistributed::AllSum(controller, edgeCount);
  }
  spacing = edgeCount > 0.0 ? edgeSum / edgeCount : 0.0;
}

void vtkRidgeValleyLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "SmoothingLevels: " << this->SmoothingLevels << "\n";
  os << indent << "NoiseAdaptation: "
     << (this->NoiseAdaptation == NOISE_ADAPTATION_OFF    ? "Off"
            : this->NoiseAdaptation == NOISE_ADAPTATION_ON ? "On"
                                                           : "Auto")
     << "\n";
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
