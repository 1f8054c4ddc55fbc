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
#include "vtkRidgeValleyGuard.h"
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
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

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

/// Bounding cube of the finite points: its diagonal scales the tolerances.
rv::BoundingCube FiniteBoundingCube(const std::vector<double>& points)
{
  std::vector<double> finite;
  finite.reserve(points.size());
  for (std::size_t i = 0; 3 * i < points.size(); ++i)
  {
    const double* p = &points[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      finite.insert(finite.end(), p, p + 3);
    }
  }
  return rv::ComputeBoundingCube(finite.data(), finite.size() / 3);
}

/// Vertices in Morton order of their positions, so that consecutive evaluations of F touch the same
/// grid cells and centres (3x faster than file order on scans; results are written at each vertex's
/// own index, so the order does not change them).
rv::BigVector<std::uint32_t> MortonOrder(const std::vector<double>& points, const rv::BoundingCube& cube)
{
  std::vector<double> ordered = points;
  for (double& x : ordered)
  {
    x = std::isfinite(x) ? x : 0.0;
  }
  return rv::PointOctree(ordered.data(), ordered.size() / 3, cube).GetMortonOrder();
}

/// Why a vertex has no (full) result, counted per vertex and summarised once.
enum VertexFailure : unsigned char
{
  NO_FAILURE = 0,
  NON_FINITE = 1,     ///< non-finite coordinates
  NOT_PROJECTED = 2,  ///< the projection onto F = 0 did not converge
  UMBILIC = 3         ///< principal directions undefined (curvature still written)
};

} // namespace

/// The output arrays, written vertex by vertex.
struct vtkImplicitCurvature::OutputArrays
{
  vtkSmartPointer<vtkDoubleArray> Normals, KMax, KMin, TMax, TMin, EMax, EMin, Distance, DEMax, DEMin;
  vtkNew<vtkUnsignedCharArray> Valid;
  vtkNew<vtkPoints> Projected;

  OutputArrays(vtkIdType n, bool secondDerivatives, bool projectPoints)
  {
    this->Normals = MakeArray(names::Normals, 3, n);
    this->KMax = MakeArray(names::MaxCurvature, 1, n);
    this->KMin = MakeArray(names::MinCurvature, 1, n);
    this->TMax = MakeArray(names::MaxDirection, 3, n);
    this->TMin = MakeArray(names::MinDirection, 3, n);
    this->EMax = MakeArray(names::MaxCurvatureDerivative, 1, n);
    this->EMin = MakeArray(names::MinCurvatureDerivative, 1, n);
    this->Distance = MakeArray(names::ProjectionDistance, 1, n);
    if (secondDerivatives)
    {
      this->DEMax = MakeArray(names::MaxCurvatureSecondDerivative, 1, n);
      this->DEMin = MakeArray(names::MinCurvatureSecondDerivative, 1, n);
    }
    this->Valid->SetName(names::IsValid);
    this->Valid->SetNumberOfTuples(n);
    this->Projected->SetDataTypeToDouble();
    this->Projected->SetNumberOfPoints(projectPoints ? n : 0);
  }

  void Set(vtkIdType id, const rv::SurfacePoint& sp, unsigned char failure, bool withSecond,
    const double* v, bool projectPoints)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const rv::SurfaceCurvature& c = sp.Curvature;
    const bool haveCurvature = failure == NO_FAILURE || failure == UMBILIC;
    const bool haveDirections = failure == NO_FAILURE;
    const double nanVec[3] = { nan, nan, nan };
    this->Normals->SetTypedTuple(id, haveCurvature ? c.Normal : nanVec);
    this->KMax->SetValue(id, haveCurvature ? c.KMax : nan);
    this->KMin->SetValue(id, haveCurvature ? c.KMin : nan);
    this->TMax->SetTypedTuple(id, haveDirections ? c.TMax : nanVec);
    this->TMin->SetTypedTuple(id, haveDirections ? c.TMin : nanVec);
    this->EMax->SetValue(id, haveDirections ? c.EMax : nan);
    this->EMin->SetValue(id, haveDirections ? c.EMin : nan);
    if (this->DEMax)
    {
      this->DEMax->SetValue(id, haveDirections && withSecond ? c.DEMax : nan);
      this->DEMin->SetValue(id, haveDirections && withSecond ? c.DEMin : nan);
    }
    this->Distance->SetValue(id, failure == NON_FINITE ? nan : sp.Projection.Distance);
    this->Valid->SetValue(id, failure == NO_FAILURE ? 1 : 0);
    if (projectPoints)
    {
      this->Projected->SetPoint(id, haveCurvature ? sp.Projection.Point : v);
    }
  }

  void AddTo(vtkPointData* pd) const
  {
    for (vtkDoubleArray* a : { this->KMax.Get(), this->KMin.Get(), this->TMax.Get(), this->TMin.Get(),
           this->EMax.Get(), this->EMin.Get(), this->DEMax.Get(), this->DEMin.Get(), this->Distance.Get() })
    {
      if (a)
      {
        pd->AddArray(a);
      }
    }
    pd->AddArray(this->Valid);
    pd->SetNormals(this->Normals);
  }
};

/// How F is differentiated at a vertex: the CS-RBF model's analytic jets (through the sampled coarse
/// levels when SampleCoarseLevels), a vtkDifferentiableImplicitFunction's, or finite differences of
/// a plain vtkImplicitFunction's gradient; 4th derivatives optionally differenced.
struct vtkImplicitCurvature::SurfaceEvaluator
{
  rv::JetFunction Jets;
  std::shared_ptr<rv::SampledLevels> Sampled; // coarse levels sampled (see SampleCoarseLevels)
  double FourthStep = 0.0;                    // > 0: differenced 4th derivatives with this step
  bool Analytic = false;

  /// Orders 0-3 from `lower`; order 4 as orders 0-3 exact (what a direct 4th-order evaluation
  /// gives) with the 4th derivatives differenced.
  rv::JetFunction WithDifferencedFourth(rv::JetFunction lower) const
  {
    const rv::JetFunction& exact = this->Jets;
    return [&exact, lower, h = this->FourthStep](const double* x, int order, rv::Jet& jet)
    {
      if (order < 4)
      {
        lower(x, order, jet);
        return;
      }
      exact(x, 3, jet);
      rv::DifferenceFourth([&exact](const double* y, rv::Jet& out) { exact(y, 3, out); }, x, h, jet.Fourth);
    };
  }

  rv::SurfacePoint Evaluate(const double* v, const rv::SurfacePointParameters& pass) const
  {
    const bool differenced = this->FourthStep > 0.0 && pass.SecondDerivatives;
    if (this->Sampled)
    {
      // Every evaluation of this vertex's projection expands the sampled levels from the samples
      // of the vertex's cells: one smooth function for the whole Newton iteration.
      const rv::SampledLevels* s = this->Sampled.get();
      const rv::JetFunction anchored = [s, v](const double* x, int order, rv::Jet& jet)
      { s->EvaluateJet(x, order, jet, v); };
      return rv::EvaluateSurfacePoint(differenced ? this->WithDifferencedFourth(anchored) : anchored, v, pass);
    }
    return rv::EvaluateSurfacePoint(differenced ? this->WithDifferencedFourth(this->Jets) : this->Jets, v, pass);
  }
};

vtkImplicitFunction* vtkImplicitCurvature::ResolveFunction(vtkPolyData* fitData)
{
  // The implicit function: the fit on port 1, else the one set by SetImplicitFunction.
  vtkImplicitFunction* function = this->ImplicitFunction;
  if (fitData)
  {
    if (this->FitFunctionBuildTime < fitData->GetMTime() || this->FitFunction->GetModel() == nullptr)
    {
      if (!this->FitFunction->SetFitData(fitData))
      {
        vtkErrorMacro("Input port 1 is not a usable CS-RBF fit (see the error above).");
        return nullptr;
      }
      this->FitFunctionBuildTime = fitData->GetMTime();
    }
    function = this->FitFunction;
  }
  if (!function)
  {
    vtkErrorMacro("No implicit surface: connect a fit (vtkCSRBFImplicitFitter) to input port 1 or "
                  "call SetImplicitFunction().");
  }
  return function;
}

void vtkImplicitCurvature::MakeEvaluator(
  vtkImplicitFunction* function, const std::vector<double>& points, double D, SurfaceEvaluator& e)
{
  auto* differentiable = vtkDifferentiableImplicitFunction::SafeDownCast(function);
  auto* csrbf = vtkCSRBFImplicitFunction::SafeDownCast(function);
  if (csrbf && csrbf->GetModel())
  {
    std::shared_ptr<const rv::CSRBFModel> model = csrbf->GetModel();
    const int level = this->EvaluationLevel > 0 ? this->EvaluationLevel : csrbf->GetEvaluationLevel();
    e.Jets = [model, level](const double* x, int order, rv::Jet& jet)
    { model->EvaluateJet(x, order, jet, level); };
    if (this->SampleCoarseLevels)
    {
      e.Sampled = std::make_shared<rv::SampledLevels>();
      e.Sampled->Build(*model, level, points.data(), points.size() / 3, rv::SampledLevelsParameters(),
        vtkRidgeValleyExecution::Make(this));
      if (e.Sampled->GetNumberOfSampledLevels() == 0)
      {
        e.Sampled.reset();
      }
    }
    // Differenced 4th derivatives (see the header): step sigma_k / 10^4 of the evaluated level.
    if (this->DifferencedFourthDerivatives && this->ComputeSecondDerivatives)
    {
      e.FourthStep = model->Levels[model->ClampLevels(level) - 1].SupportRadius / 1e4;
    }
    e.Analytic = true;
  }
  else if (differentiable)
  {
    e.Jets = [differentiable](const double* x, int order, rv::Jet& jet)
    { differentiable->EvaluateJet(x, order, jet); };
    e.Analytic = true;
  }
  else
  {
    const double h = this->FiniteDifferenceStep * D;
    e.Jets = [function, h](const double* x, int order, rv::Jet& jet)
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
}

rv::SurfacePointParameters vtkImplicitCurvature::ProjectionParameters(double D, bool analytic) const
{
  const double dNormalised = 20.0 * std::sqrt(3.0);
  rv::SurfacePointParameters params;
  params.Tolerance = this->Precision * D / (dNormalised * dNormalised);
  params.MaximumIterations = this->MaximumIterations;
  params.MaximumStep = 0.01 * D;
  params.MaximumDistance = this->MaximumProjectionDistance * D;
  params.SecondDerivatives = this->ComputeSecondDerivatives;
  params.UmbilicTolerance = 1e-9 / D;
  // With analytic jets, a first Newton step within 10 tolerances takes the start's jet Taylor-shifted
  // (rv::ProjectOntoSurface): one evaluation per vertex instead of two on a fitted mesh, with the
  // derivative error of evaluating anywhere within the tolerance band. Finite-difference jets keep
  // evaluating (their start is first order only).
  params.TaylorRadius = analytic ? 10.0 * params.Tolerance : 0.0;
  return params;
}

/// The vertices of the edges where the extractor's analytic test reads de/dt (both ends of an edge
/// passing rv::ZeroCrossingCondition for ridges or valleys), in visiting order.
std::vector<std::uint32_t> vtkImplicitCurvature::CrossingVertices(const OutputArrays& arrays,
  const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
  const std::vector<unsigned char>& failure, const std::uint32_t* visit) const
{
  rv::RidgeInput in;
  in.KMax = arrays.KMax->GetPointer(0);
  in.KMin = arrays.KMin->GetPointer(0);
  in.TMax = arrays.TMax->GetPointer(0);
  in.TMin = arrays.TMin->GetPointer(0);
  in.EMax = arrays.EMax->GetPointer(0);
  in.EMin = arrays.EMin->GetPointer(0);
  in.Points = points.data();
  std::vector<unsigned char> needed(failure.size(), 0);
  for (std::size_t t = 0; 3 * t < triangles.size(); ++t)
  {
    for (int side = 0; side < 3; ++side)
    {
      const std::int64_t a = triangles[3 * t + side], b = triangles[3 * t + (side + 1) % 3];
      if (failure[a] != NO_FAILURE || failure[b] != NO_FAILURE)
      {
        continue;
      }
      double e1, e2, t2[3];
      for (const bool ridge : { true, false })
      {
        if (rv::ZeroCrossingCondition(in, ridge, a, b, e1, e2, t2))
        {
          needed[a] = needed[b] = 1;
        }
      }
    }
  }
  std::vector<std::uint32_t> vertices;
  for (std::size_t k = 0; k < failure.size(); ++k)
  {
    if (needed[visit[k]])
    {
      vertices.push_back(visit[k]);
    }
  }
  return vertices;
}

bool vtkImplicitCurvature::EvaluateVertices(const SurfaceEvaluator& evaluator,
  const rv::SurfacePointParameters& pass, const std::vector<double>& points, const std::uint32_t* visit,
  OutputArrays& arrays, std::vector<unsigned char>& failure)
{
  auto body = [&](std::size_t begin, std::size_t end)
  {
    for (std::size_t k = begin; k < end; ++k)
    {
      const std::size_t i = visit[k];
      const double* v = &points[3 * i];
      rv::SurfacePoint sp;
      if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      {
        failure[i] = NON_FINITE;
      }
      else
      {
        sp = evaluator.Evaluate(v, pass);
        failure[i] = !sp.Projection.Converged ? NOT_PROJECTED : (!sp.Curvature.Valid ? UMBILIC : NO_FAILURE);
      }
      arrays.Set(static_cast<vtkIdType>(i), sp, failure[i], pass.SecondDerivatives, v, this->ProjectPoints);
    }
  };
  // Blocks of vertices between progress reports and abort checks (from this thread only).
  const rv::ExecutionContext ctx = vtkRidgeValleyExecution::Make(this);
  const std::size_t total = failure.size();
  const std::size_t block = std::max<std::size_t>(4096, total / 50 + 1);
  for (std::size_t b = 0; b < total; b += block)
  {
    if (ctx.Aborted())
    {
      return false;
    }
    ctx.For(b, std::min(total, b + block), 64, body);
    ctx.ReportProgress(static_cast<double>(std::min(total, b + block)) / total);
  }
  return true;
}

bool vtkImplicitCurvature::EvaluateSecondDerivatives(const SurfaceEvaluator& evaluator,
  const rv::SurfacePointParameters& params, const std::vector<double>& points,
  const std::vector<std::uint32_t>& vertices, OutputArrays& arrays)
{
  const rv::ExecutionContext ctx = vtkRidgeValleyExecution::Make(this);
  if (ctx.Aborted())
  {
    return false;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ctx.For(0, vertices.size(), 16,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::size_t i = vertices[k];
        const rv::SurfacePoint sp = evaluator.Evaluate(&points[3 * i], params);
        const bool ok = sp.Projection.Converged && sp.Curvature.Valid;
        arrays.DEMax->SetValue(static_cast<vtkIdType>(i), ok ? sp.Curvature.DEMax : nan);
        arrays.DEMin->SetValue(static_cast<vtkIdType>(i), ok ? sp.Curvature.DEMin : nan);
      }
    });
  return true;
}

int vtkImplicitCurvature::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); },
    this->Controller);
}

int vtkImplicitCurvature::Process(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkSmartPointer<vtkPolyData> input =
    vtkRidgeValleyMesh::AsSurface(vtkDataObject::GetData(inputVector[0]));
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
  vtkImplicitFunction* function = this->ResolveFunction(vtkPolyData::GetData(inputVector[1]));
  if (!function)
  {
    return 1;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(input);
  const rv::BoundingCube cube = FiniteBoundingCube(points);
  const double D = cube.Diagonal() > 0.0 ? cube.Diagonal() : 1.0;
  SurfaceEvaluator evaluator;
  this->MakeEvaluator(function, points, D, evaluator);
  const rv::SurfacePointParameters params = this->ProjectionParameters(D, evaluator.Analytic);
  // With SecondDerivativesAtCrossingsOnly the first pass evaluates to 3rd order everywhere and a
  // second pass the 4th-order de/dt at the vertices that need it. The triangles decide where de/dt
  // is needed: read (and checked) before any evaluation.
  const bool crossingsOnly = this->ComputeSecondDerivatives && this->SecondDerivativesAtCrossingsOnly;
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
  OutputArrays arrays(n, this->ComputeSecondDerivatives, this->ProjectPoints);
  const rv::BigVector<std::uint32_t> visit = MortonOrder(points, cube);
  std::vector<unsigned char> failure(n, NO_FAILURE);
  if (!this->EvaluateVertices(evaluator, firstPass, points, visit.data(), arrays, failure))
  {
    return 1; // aborted
  }
  this->NumberOfSecondDerivativePoints = arrays.DEMax ? n : 0;
  if (crossingsOnly)
  {
    const std::vector<std::uint32_t> second =
      this->CrossingVertices(arrays, points, triangles, failure, visit.data());
    this->NumberOfSecondDerivativePoints = static_cast<vtkIdType>(second.size());
    if (!this->EvaluateSecondDerivatives(evaluator, params, points, second, arrays))
    {
      return 1; // aborted
    }
  }
  this->ReportInvalidPoints(failure);
  output->ShallowCopy(input);
  if (this->ProjectPoints)
  {
    output->SetPoints(arrays.Projected);
  }
  arrays.AddTo(output->GetPointData());
  return 1;
}

void vtkImplicitCurvature::ReportInvalidPoints(const std::vector<unsigned char>& failure)
{
  vtkIdType counts[4] = { 0, 0, 0, 0 };
  for (unsigned char f : failure)
  {
    ++counts[f];
  }
  this->NumberOfInvalidPoints = counts[NON_FINITE] + counts[NOT_PROJECTED] + counts[UMBILIC];
  if (this->NumberOfInvalidPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvalidPoints << " of " << failure.size()
                    << " vertices are invalid (IsValid = 0): " << counts[NON_FINITE]
                    << " with non-finite coordinates, " << counts[NOT_PROJECTED]
                    << " whose projection onto F = 0 did not converge, " << counts[UMBILIC]
                    << " at umbilics (principal directions undefined).");
  }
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
  os << indent << "SecondDerivativesAtCrossingsOnly: " << (this->SecondDerivativesAtCrossingsOnly ? "On" : "Off")
     << "\n";
  os << indent << "ComputeSecondDerivatives: " << (this->ComputeSecondDerivatives ? "On" : "Off")
     << "\n";
  os << indent << "FiniteDifferenceStep: " << this->FiniteDifferenceStep << "\n";
}
