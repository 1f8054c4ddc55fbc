// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImplicitCurvature.h"

#include "rvCSRBFModel.h"
#include "rvCurvature.h"
#include "rvPointHierarchy.h"
#include "rvRidgeTracing.h"
#include "rvSampledLevels.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkDifferentiableImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkDoubleArray.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkImplicitCurvature);
vtkCxxSetObjectMacro(vtkImplicitCurvature, Controller, vtkMultiProcessController);
vtkCxxSetObjectMacro(vtkImplicitCurvature, ImplicitFunction, vtkImplicitFunction);

namespace names = vtkRidgeValleyArrayNames;

vtkImplicitCurvature::vtkImplicitCurvature()
  : FitFunction(vtkCSRBFImplicitFunction::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkImplicitCurvature::~vtkImplicitCurvature()
{
  this->SetController(nullptr);
  this->SetImplicitFunction(nullptr);
  this->FitFunction->Delete();
}

vtkMTimeType vtkImplicitCurvature::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ImplicitFunction)
  {
    t = std::max(t, this->ImplicitFunction->GetMTime());
  }
  return t;
}

int vtkImplicitCurvature::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    vtkRidgeValleyMesh::AcceptSurfaces(info);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
vtkSmartPointer<vtkDoubleArray> MakeArray(const char* name, int components, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}
} // namespace

int vtkImplicitCurvature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkSmartPointer<vtkPolyData> input =
    vtkRidgeValleyMesh::AsSurface(vtkDataObject::GetData(inputVector[0]));
  vtkPolyData* fitData = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfInvalidPoints = 0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    if (input && vtkRidgeValleyDistributed::Active(this->Controller))
    {
      return 1; // an empty piece of a distributed mesh: nothing to do here
    }
    vtkErrorMacro("Input mesh has no points.");
    return 1;
  }

  // The implicit function: the fit on port 1, else the one set by SetImplicitFunction.
  vtkImplicitFunction* function = this->ImplicitFunction;
  if (fitData)
  {
    if (this->FitFunctionBuildTime < fitData->GetMTime() || this->FitFunction->GetModel() == nullptr)
    {
      if (!this->FitFunction->SetFitData(fitData))
      {
        vtkErrorMacro("Input port 1 is not a usable CS-RBF fit (see the error above).");
        return 1;
      }
      this->FitFunctionBuildTime = fitData->GetMTime();
    }
    function = this->FitFunction;
  }
  if (!function)
  {
    vtkErrorMacro("No implicit surface: connect a fit (vtkCSRBFImplicitFitter) to input port 1 or "
                  "call SetImplicitFunction().");
    return 1;
  }

  const vtkIdType n = input->GetNumberOfPoints();
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(input);
  // Bounding cube of the finite points: its diagonal D scales the tolerances.
  std::vector<double> finite;
  finite.reserve(points.size());
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = &points[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      finite.insert(finite.end(), p, p + 3);
    }
  }
  const rv::BoundingCube cube = rv::ComputeBoundingCube(finite.data(), finite.size() / 3);
  finite.clear();
  finite.shrink_to_fit();
  const double D = cube.Diagonal() > 0.0 ? cube.Diagonal() : 1.0;
  const double dNormalised = 20.0 * std::sqrt(3.0);

  // How F is differentiated.
  rv::JetFunction jets;
  std::shared_ptr<rv::SampledLevels> sampled; // coarse levels sampled (see SampleCoarseLevels)
  auto* differentiable = vtkDifferentiableImplicitFunction::SafeDownCast(function);
  auto* csrbf = vtkCSRBFImplicitFunction::SafeDownCast(function);
  if (csrbf && csrbf->GetModel())
  {
    std::shared_ptr<const rv::CSRBFModel> model = csrbf->GetModel();
    const int level = this->EvaluationLevel > 0 ? this->EvaluationLevel : csrbf->GetEvaluationLevel();
    jets = [model, level](const double* x, int order, rv::Jet& jet)
    { model->EvaluateJet(x, order, jet, level); };
    if (this->SampleCoarseLevels)
    {
      sampled = std::make_shared<rv::SampledLevels>();
      sampled->Build(*model, level, points.data(), static_cast<std::size_t>(n), rv::SampledLevelsParameters(),
        vtkRidgeValleyExecution::Make(this));
      if (sampled->GetNumberOfSampledLevels() == 0)
      {
        sampled.reset();
      }
    }
  }
  else if (differentiable)
  {
    jets = [differentiable](const double* x, int order, rv::Jet& jet)
    { differentiable->EvaluateJet(x, order, jet); };
  }
  else
  {
    const double h = this->FiniteDifferenceStep * D;
    jets = [function, h](const double* x, int order, rv::Jet& jet)
    {
      auto value = [function](const double* y)
      {
        double p[3] = { y[0], y[1], y[2] };
        return function->FunctionValue(p);
      };
      auto gradient = [function](const double* y, double* g)
      {
        double p[3] = { y[0], y[1], y[2] };
        function->FunctionGradient(p, g);
      };
      if (order <= 1)
      {
        double p[3] = { x[0], x[1], x[2] };
        jet.Clear();
        jet.Value = function->FunctionValue(p);
        function->FunctionGradient(p, jet.Gradient.data());
        return;
      }
      rv::FiniteDifferenceJet(value, gradient, x, h, order, jet);
    };
  }

  rv::SurfacePointParameters params;
  params.Tolerance = this->Precision * D / (dNormalised * dNormalised);
  params.MaximumIterations = this->MaximumIterations;
  params.MaximumStep = 0.01 * D;
  params.MaximumDistance = this->MaximumProjectionDistance * D;
  params.SecondDerivatives = this->ComputeSecondDerivatives;
  params.UmbilicTolerance = 1e-9 / D;
  // With analytic jets, a first Newton step within 10 tolerances takes the start's jet Taylor-shifted
  // (rv::ProjectOntoSurface): one evaluation per vertex instead of two on a fitted mesh, with the
  // derivative error of evaluating anywhere within the tolerance band (see the README for the
  // measured effect). Finite-difference jets keep evaluating (their start is first order only).
  params.TaylorRadius = (csrbf && csrbf->GetModel()) || differentiable ? 10.0 * params.Tolerance : 0.0;
  // With SecondDerivativesAtCrossingsOnly the first pass evaluates to 3rd order everywhere and a
  // second pass the 4th-order de/dt at the vertices that need it.
  const bool crossingsOnly = this->ComputeSecondDerivatives && this->SecondDerivativesAtCrossingsOnly;
  // The triangles decide where de/dt is needed: read (and checked) before any evaluation.
  vtkRidgeValleyMesh::TriangleStatistics triangleStats;
  const std::vector<std::int64_t> triangles = crossingsOnly
    ? vtkRidgeValleyMesh::ExtractTriangles(input, &triangleStats)
    : std::vector<std::int64_t>();
  if (triangleStats.OutOfRange > 0)
  {
    vtkErrorMacro(<< vtkRidgeValleyMesh::DescribeOutOfRange(triangleStats, n));
    return 1;
  }
  rv::SurfacePointParameters firstPass = params;
  firstPass.SecondDerivatives = params.SecondDerivatives && !crossingsOnly;

  auto normals = MakeArray(names::Normals, 3, n);
  auto kmax = MakeArray(names::MaxCurvature, 1, n);
  auto kmin = MakeArray(names::MinCurvature, 1, n);
  auto tmax = MakeArray(names::MaxDirection, 3, n);
  auto tmin = MakeArray(names::MinDirection, 3, n);
  auto emax = MakeArray(names::MaxCurvatureDerivative, 1, n);
  auto emin = MakeArray(names::MinCurvatureDerivative, 1, n);
  auto distance = MakeArray(names::ProjectionDistance, 1, n);
  vtkSmartPointer<vtkDoubleArray> demax, demin;
  if (this->ComputeSecondDerivatives)
  {
    demax = MakeArray(names::MaxCurvatureSecondDerivative, 1, n);
    demin = MakeArray(names::MinCurvatureSecondDerivative, 1, n);
  }
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(names::IsValid);
  valid->SetNumberOfTuples(n);
  vtkNew<vtkPoints> projected;
  projected->SetDataTypeToDouble();
  projected->SetNumberOfPoints(this->ProjectPoints ? n : 0);

  // Vertices are visited in Morton order of their positions, so that consecutive evaluations of F
  // touch the same grid cells and centres (3x faster than file order on scans; results are written
  // at each vertex's own index, so the order does not change them).
  std::vector<double> ordered = points;
  for (double& x : ordered)
  {
    x = std::isfinite(x) ? x : 0.0;
  }
  const rv::BigVector<std::uint32_t> visit =
    rv::PointOctree(ordered.data(), static_cast<std::size_t>(n), cube).GetMortonOrder();
  ordered.clear();
  ordered.shrink_to_fit();

  // Failure classes, counted per vertex and summarised once.
  std::vector<unsigned char> failure(n, 0); // 1 non-finite, 2 projection, 3 directions
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Differenced 4th derivatives (see the header): step sigma_k / 10^4 of the evaluated level.
  double fourthStep = 0.0;
  if (this->DifferencedFourthDerivatives && this->ComputeSecondDerivatives && csrbf &&
    csrbf->GetModel())
  {
    const rv::CSRBFModel& m = *csrbf->GetModel();
    const int level = this->EvaluationLevel > 0 ? this->EvaluationLevel : csrbf->GetEvaluationLevel();
    fourthStep = m.Levels[m.ClampLevels(level) - 1].SupportRadius / 1e4;
  }
  // Orders 0-3 from `lower`; order 4 as orders 0-3 exact (what a direct 4th-order evaluation gives)
  // with the 4th derivatives differenced. Only built for passes that need 4th derivatives.
  auto withDifferencedFourth = [&jets, fourthStep](rv::JetFunction lower) -> rv::JetFunction
  {
    const rv::JetFunction& exact = jets;
    return [&exact, lower, h = fourthStep](const double* x, int order, rv::Jet& jet)
    {
      if (order < 4)
      {
        lower(x, order, jet);
        return;
      }
      exact(x, 3, jet);
      rv::DifferenceFourth(
        [&exact](const double* y, rv::Jet& out) { exact(y, 3, out); }, x, h, jet.Fourth);
    };
  };
  // One vertex's surface point, through the sampled levels when there are any.
  auto evaluate = [&](const double* v, const rv::SurfacePointParameters& pass)
  {
    const bool differenced = fourthStep > 0.0 && pass.SecondDerivatives;
    if (sampled)
    {
      // Every evaluation of this vertex's projection expands the sampled levels from the samples
      // of the vertex's cells: one smooth function for the whole Newton iteration.
      const rv::SampledLevels* s = sampled.get();
      const rv::JetFunction anchored = [s, v](const double* x, int order, rv::Jet& jet)
      { s->EvaluateJet(x, order, jet, v); };
      return rv::EvaluateSurfacePoint(
        differenced ? withDifferencedFourth(anchored) : anchored, v, pass);
    }
    return rv::EvaluateSurfacePoint(differenced ? withDifferencedFourth(jets) : jets, v, pass);
  };
  auto body = [&](std::size_t begin, std::size_t end)
  {
    for (std::size_t k = begin; k < end; ++k)
    {
      const std::size_t i = visit[k];
      const vtkIdType id = static_cast<vtkIdType>(i);
      const double* v = &points[3 * i];
      rv::SurfacePoint sp;
      if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      {
        failure[i] = 1;
      }
      else
      {
        sp = evaluate(v, firstPass);
        failure[i] = !sp.Projection.Converged ? 2 : (!sp.Curvature.Valid ? 3 : 0);
      }
      const rv::SurfaceCurvature& c = sp.Curvature;
      const bool haveCurvature = failure[i] == 0 || failure[i] == 3;
      const bool haveDirections = failure[i] == 0;
      const double nanVec[3] = { nan, nan, nan };
      normals->SetTypedTuple(id, haveCurvature ? c.Normal : nanVec);
      kmax->SetValue(id, haveCurvature ? c.KMax : nan);
      kmin->SetValue(id, haveCurvature ? c.KMin : nan);
      tmax->SetTypedTuple(id, haveDirections ? c.TMax : nanVec);
      tmin->SetTypedTuple(id, haveDirections ? c.TMin : nanVec);
      emax->SetValue(id, haveDirections ? c.EMax : nan);
      emin->SetValue(id, haveDirections ? c.EMin : nan);
      if (demax)
      {
        demax->SetValue(id, haveDirections && firstPass.SecondDerivatives ? c.DEMax : nan);
        demin->SetValue(id, haveDirections && firstPass.SecondDerivatives ? c.DEMin : nan);
      }
      distance->SetValue(id, failure[i] == 1 ? nan : sp.Projection.Distance);
      valid->SetValue(id, failure[i] == 0 ? 1 : 0);
      if (this->ProjectPoints)
      {
        projected->SetPoint(id, failure[i] == 0 || failure[i] == 3 ? sp.Projection.Point : v);
      }
    }
  };
  // Blocks of vertices between progress reports and abort checks (from this thread only).
  const rv::ExecutionContext ctx = vtkRidgeValleyExecution::Make(this);
  const std::size_t total = static_cast<std::size_t>(n);
  const std::size_t block = std::max<std::size_t>(4096, total / 50 + 1);
  for (std::size_t b = 0; b < total; b += block)
  {
    if (ctx.Aborted())
    {
      return 1;
    }
    ctx.For(b, std::min(total, b + block), 64, body);
    ctx.ReportProgress(static_cast<double>(std::min(total, b + block)) / total);
  }

  if (crossingsOnly)
  {
    // The vertices of the edges where the extractor's analytic test reads de/dt: both ends of an
    // edge passing rv::ZeroCrossingCondition for ridges or valleys.
    rv::RidgeInput in;
    in.KMax = kmax->GetPointer(0);
    in.KMin = kmin->GetPointer(0);
    in.TMax = tmax->GetPointer(0);
    in.TMin = tmin->GetPointer(0);
    in.EMax = emax->GetPointer(0);
    in.EMin = emin->GetPointer(0);
    in.Points = points.data();
    const bool eitherOnly = this->SecondDerivativesForEitherTest && !this->ProjectPoints; // the extractor sees these points
    std::vector<unsigned char> needed(total, 0);
    for (std::size_t t = 0; 3 * t < triangles.size(); ++t)
    {
      for (int side = 0; side < 3; ++side)
      {
        const std::int64_t a = triangles[3 * t + side], b = triangles[3 * t + (side + 1) % 3];
        if (failure[a] != 0 || failure[b] != 0)
        {
          continue;
        }
        double e1, e2, t2[3];
        for (const bool ridge : { true, false })
        {
          if (rv::ZeroCrossingCondition(in, ridge, a, b, e1, e2, t2) &&
            !(eitherOnly && rv::PassesDifferenceTest(in, ridge, a, b, e1, e2, t2)))
          {
            needed[a] = needed[b] = 1;
          }
        }
      }
    }
    std::vector<std::uint32_t> secondVisit;
    for (std::uint32_t i : visit)
    {
      if (needed[i])
      {
        secondVisit.push_back(i);
      }
    }
    this->NumberOfSecondDerivativePoints = static_cast<vtkIdType>(secondVisit.size());
    if (ctx.Aborted())
    {
      return 1;
    }
    ctx.For(0, secondVisit.size(), 16,
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::size_t i = secondVisit[k];
          const rv::SurfacePoint sp = evaluate(&points[3 * i], params);
          const bool ok = sp.Projection.Converged && sp.Curvature.Valid;
          demax->SetValue(static_cast<vtkIdType>(i), ok ? sp.Curvature.DEMax : nan);
          demin->SetValue(static_cast<vtkIdType>(i), ok ? sp.Curvature.DEMin : nan);
        }
      });
  }
  else
  {
    this->NumberOfSecondDerivativePoints = demax ? n : 0;
  }

  vtkIdType counts[4] = { 0, 0, 0, 0 };
  for (unsigned char f : failure)
  {
    ++counts[f];
  }
  this->NumberOfInvalidPoints = counts[1] + counts[2] + counts[3];
  if (this->NumberOfInvalidPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvalidPoints << " of " << n << " vertices are invalid (IsValid = 0): "
                    << counts[1] << " with non-finite coordinates, " << counts[2]
                    << " whose projection onto F = 0 did not converge, " << counts[3]
                    << " at umbilics (principal directions undefined).");
  }

  output->ShallowCopy(input);
  if (this->ProjectPoints)
  {
    output->SetPoints(projected);
  }
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(kmax);
  pd->AddArray(kmin);
  pd->AddArray(tmax);
  pd->AddArray(tmin);
  pd->AddArray(emax);
  pd->AddArray(emin);
  if (demax)
  {
    pd->AddArray(demax);
    pd->AddArray(demin);
  }
  pd->AddArray(distance);
  pd->AddArray(valid);
  pd->SetNormals(normals);
  return 1;
}

void vtkImplicitCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImplicitFunction: " << this->ImplicitFunction << "\n";
  os << indent << "EvaluationLevel: " << this->EvaluationLevel << "\n";
  os << indent << "Precision: " << this->Precision << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MaximumProjectionDistance: " << this->MaximumProjectionDistance << "\n";
  os << indent << "ProjectPoints: " << (this->ProjectPoints ? "On" : "Off") << "\n";
  os << indent << "DifferencedFourthDerivatives: " << (this->DifferencedFourthDerivatives ? "On" : "Off")
     << "\n";
  os << indent << "SecondDerivativesForEitherTest: " << (this->SecondDerivativesForEitherTest ? "On" : "Off")
     << "\n";
  os << indent << "SecondDerivativesAtCrossingsOnly: " << (this->SecondDerivativesAtCrossingsOnly ? "On" : "Off")
     << "\n";
  os << indent << "ComputeSecondDerivatives: " << (this->ComputeSecondDerivatives ? "On" : "Off")
     << "\n";
  os << indent << "FiniteDifferenceStep: " << this->FiniteDifferenceStep << "\n";
}
