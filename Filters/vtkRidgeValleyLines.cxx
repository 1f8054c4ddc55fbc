// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyLines.h"

#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyMesh.h"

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
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRidgeValleyLines);

namespace names = vtkRidgeValleyArrayNames;

namespace
{
/// Noise adaptation (see the header): the noisy-mesh threshold on sigma / h, the fit settings for a
/// noisy mesh, the largest sigma / (octree cell edge) of the level traced, and the coarsest level
/// that noise adaptation may choose (cells of 1/32 of the bounding cube).
constexpr double NoisySigma = 0.04;
/// Below NoisySigma a mesh still counts as noisy when its residual hardly shrinks from F_{n-2} to
/// F_{n-1}: sigma_{n-2} < ResidualRatio sigma_{n-1}, slower than third order in the cell size. The
/// fitting error of a resolved surface falls faster (exact meshes of the six analytic surfaces,
/// 3e3-1e5 vertices, two triangulations: ratios 11-150, >= 24 from 6e3 vertices); vertices off the
/// surface below the sampling scale (a mesher's interpolation error, a scanner's texture) leave it
/// near 1 (flying edges without projection: 0.9-7.5 from 6e3 vertices; igea 3.2, nefertiti 1.7).
/// Sigma must also be above the fit's own floor.
constexpr double ResidualRatio = 8.0;
constexpr double ResidualFloor = 1e-4;
constexpr double NoisyRegularization = 2.0;
constexpr double NoisySupportFactor = 8.0;
constexpr double NoisyRepresentativeFitRadius = 4.0;
/// Line ends joined across up to this many mean edge lengths on a noisy mesh (rv::JoinLineEnds).
/// Fig. 5, 18,888 vertices, sigma 0.1 %, T >= 1 ridge recall, seeds 1 / 7 / 3: 0.898 / 0.911 /
/// 0.907 without, 0.908 / 0.911 / 0.907 with 2-4 (6: seed 7's precision 0.977 -> 0.972).
constexpr double NoisyJoinGaps = 3.0;
constexpr double SigmaPerCell = 0.05;
constexpr int CoarsestAdaptiveLevel = 5;
/// The strength threshold of the automatic setting (Threshold < 0) on a noise-adapted mesh.
constexpr double AdaptedThreshold = 1.0;
constexpr vtkIdType NoiseSamples = 4000;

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

  // Fit with the user's settings, or with the noisy-mesh ones when the (still valid) last noise
  // decision said so; a new decision may then refit once.
  const double fitProperties[3] = { static_cast<double>(this->MaximumLevel), this->SupportFactor,
    this->Regularization };
  const bool estimate = this->NoiseAdaptation != NOISE_ADAPTATION_OFF;
  const bool decided = estimate && this->Noise.InputTime == this->InputTime &&
    this->Noise.Mode == this->NoiseAdaptation &&
    std::equal(fitProperties, fitProperties + 3, this->Noise.FitProperties);
  auto configureFit = [this](bool noisy)
  {
    this->Fitter->SetMaximumLevel(this->MaximumLevel);
    this->Fitter->SetSupportFactor(noisy ? std::max(this->SupportFactor, NoisySupportFactor) : this->SupportFactor);
    this->Fitter->SetRegularization(
      noisy ? std::max(this->Regularization, NoisyRegularization) : this->Regularization);
    this->Fitter->SetRepresentativeFitRadius(noisy ? NoisyRepresentativeFitRadius
                                                   : vtkCSRBFImplicitFitter::DefaultRepresentativeFitRadius);
    // Curvature of a noisy mesh comes from a coarse level, which needs its own tangent planes; on
    // a mesh that is noisy only by its residual ratio (sigma <= NoisySigma h) that level is fine
    // enough to keep the default rule (no blending on levels narrower than 4 point spacings).
    const bool blendAll = noisy && this->Noise.Sigma > NoisySigma * this->Noise.Spacing;
    this->Fitter->SetMinimumBlendCellSize(
      blendAll ? 0.0 : vtkCSRBFImplicitFitter::DefaultMinimumBlendCellSize);
  };
  configureFit(decided && this->Noise.Noisy);
  // A noise decision may fit twice; the fitter's warnings about the input (points without a usable
  // normal, ...) would then be printed twice. They are relayed once each for this update.
  struct WarningRelay
  {
    vtkAlgorithm* Stage = nullptr;
    unsigned long Tag = 0;
    std::vector<std::string> Shown;
    vtkNew<vtkCallbackCommand> Command;
    ~WarningRelay()
    {
      if (this->Stage && this->Tag)
      {
        this->Stage->RemoveObserver(this->Tag);
      }
    }
  } relay;
  if (estimate && !decided)
  {
    relay.Command->SetClientData(&relay.Shown);
    relay.Command->SetCallback(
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
    relay.Stage = this->Fitter;
    relay.Tag = this->Fitter->AddObserver(vtkCommand::WarningEvent, relay.Command);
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
  timed(0, this->Fitter);
  if (aborted(this->Fitter) || fitFailed())
  {
    return 1;
  }
  if (estimate && !decided)
  {
    this->Noise = NoiseDecision();
    this->Noise.InputTime = this->InputTime;
    this->Noise.Mode = this->NoiseAdaptation;
    std::copy(fitProperties, fitProperties + 3, this->Noise.FitProperties);
    this->EstimateNoise(this->Noise.Sigma, this->Noise.CoarseSigma, this->Noise.Spacing);
    const double sigma = this->Noise.Sigma, h = this->Noise.Spacing;
    this->Noise.Noisy = this->NoiseAdaptation == NOISE_ADAPTATION_ON || sigma > NoisySigma * h ||
      (sigma > ResidualFloor * h && this->Noise.CoarseSigma > 0.0 &&
        this->Noise.CoarseSigma < ResidualRatio * sigma);
    if (this->Noise.Noisy)
    {
      const double first = seconds[0];
      configureFit(true);
      timed(0, this->Fitter);
      seconds[0] += first;
      if (aborted(this->Fitter) || fitFailed())
      {
        return 1;
      }
    }
  }
  const int levels = this->Fitter->GetNumberOfLevels();
  int evaluationLevel = this->SmoothingLevels > 0 ? std::max(1, levels - this->SmoothingLevels) : 0;
  const bool adapted = estimate && this->Noise.Noisy; // noisy-mesh level, test and joining
  if (adapted && this->SmoothingLevels == 0 && levels >= 2)
  {
    // The finest level below n whose cell edge (support radius / (support factor sqrt 3)) is at
    // least sigma / SigmaPerCell, but none coarser than CoarsestAdaptiveLevel.
    vtkCSRBFImplicitFunction* f = this->Fitter->GetImplicitFunction();
    const double toCell = 1.0 / (this->Fitter->GetSupportFactor() * std::sqrt(3.0));
    int k = levels - 1;
    while (k > std::max(1, CoarsestAdaptiveLevel) &&
      this->Noise.Sigma > SigmaPerCell * f->GetLevelSupportRadius(k) * toCell)
    {
      --k;
    }
    evaluationLevel = k;
  }
  // On a noisy mesh the analytic test: the finite-difference test (4) on the edge's end values
  // breaks the lines of the smoothed F_k into pieces that a threshold drops (Fig. 5 with 0.1 % noise,
  // 86,688 vertices: T >= 1 ridge recall 0.79 -> 0.94; see the class description).
  const int derivativeTest = adapted ? 1 : this->DerivativeTest;
  this->CurvatureStage->SetEvaluationLevel(evaluationLevel);
  this->CurvatureStage->SetPrecision(this->Precision);
  this->CurvatureStage->SetComputeSecondDerivatives(derivativeTest != 0);
  this->CurvatureStage->SetSecondDerivativesAtCrossingsOnly(true); // all the extractor reads
  this->CurvatureStage->SetSecondDerivativesForEitherTest(derivativeTest == 2);
  timed(1, this->CurvatureStage);
  if (aborted(this->CurvatureStage))
  {
    return 1;
  }
  this->Extractor->SetExtractRidges(this->ExtractRidges);
  this->Extractor->SetExtractValleys(this->ExtractValleys);
  this->Extractor->SetDerivativeTest(derivativeTest);
  this->Extractor->SetUmbilicTolerance(this->UmbilicTolerance);
  this->Extractor->SetBoundaryRings(this->BoundaryRings);
  this->Extractor->SetBridgeGaps(this->BridgeGaps);
  this->Extractor->SetJoinGaps(adapted ? NoisyJoinGaps : 0.0);
  timed(2, this->Extractor);
  if (aborted(this->Extractor))
  {
    return 1;
  }
  const double threshold =
    this->Threshold >= 0.0 ? this->Threshold : (adapted ? AdaptedThreshold : 0.0);
  this->Strength->SetThreshold(threshold);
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
  vtkNew<vtkDoubleArray> level;
  level->SetName(names::EvaluationLevel);
  level->InsertNextValue(evaluationLevel);
  fd->AddArray(level);
  vtkNew<vtkDoubleArray> thresholdUsed;
  thresholdUsed->SetName(names::StrengthThreshold);
  thresholdUsed->InsertNextValue(threshold);
  fd->AddArray(thresholdUsed);
  if (estimate)
  {
    vtkNew<vtkDoubleArray> noise;
    noise->SetName(names::NoiseEstimate);
    noise->InsertNextValue(this->Noise.Sigma);
    noise->InsertNextValue(this->Noise.Spacing);
    noise->InsertNextValue(this->Noise.CoarseSigma);
    fd->AddArray(noise);
  }
  vtkNew<vtkDoubleArray> received;
  received->SetName(names::ReceivedBytes);
  received->InsertNextValue(
    static_cast<double>(vtkRidgeValleyDistributed::GetReceivedBytes() - bytesBefore));
  fd->AddArray(received);
  output->SetFieldData(fd);
  return 1;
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
    const vtkIdType stride = std::max<vtkIdType>(1, n / NoiseSamples);
    for (int c = 0; c < 2 && levels - 1 - c >= 1; ++c)
    {
      f->SetEvaluationLevel(levels - 1 - c);
      for (vtkIdType i = 0; i < n; i += stride)
      {
        double x[3], g[3];
        this->Input->GetPoint(i, x);
        const double value = f->EvaluateFunction(x);
        f->EvaluateGradient(x, g);
        const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        if (norm > 0.0 && std::isfinite(value) && std::isfinite(norm))
        {
          distances[c].push_back(std::abs(value) / norm);
        }
      }
    }
    for (vtkCellArray* cells : { this->Input->GetPolys(), this->Input->GetStrips() })
    {
      const vtkIdType numCells = cells ? cells->GetNumberOfCells() : 0;
      const vtkIdType cellStride = std::max<vtkIdType>(1, numCells / NoiseSamples);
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
    *estimates[c] = count > 0.0 ? weighted / count / 0.6745 : 0.0;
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
