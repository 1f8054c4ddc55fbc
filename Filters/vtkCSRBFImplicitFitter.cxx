// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSRBFImplicitFitter.h"

#include "rvCSRBFFit.h"
#include "rvMeshNormals.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkCSRBFImplicitFitter);

namespace names = vtkRidgeValleyArrayNames;

vtkCSRBFImplicitFitter::vtkCSRBFImplicitFitter()
  : ImplicitFunction(vtkCSRBFImplicitFunction::New())
{
}

vtkCSRBFImplicitFitter::~vtkCSRBFImplicitFitter()
{
  this->ImplicitFunction->Delete();
}

vtkCSRBFImplicitFunction* vtkCSRBFImplicitFitter::GetImplicitFunction()
{
  return this->ImplicitFunction;
}

int vtkCSRBFImplicitFitter::GetNumberOfLevels()
{
  return this->ImplicitFunction->GetNumberOfLevels();
}

namespace
{
void AddLevelArray(vtkFieldData* fd, const char* name, const std::vector<rv::CSRBFLevelReport>& levels,
  double (*get)(const rv::CSRBFLevelReport&))
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (const auto& level : levels)
  {
    a->InsertNextValue(get(level));
  }
  fd->AddArray(a);
}
} // namespace

int vtkCSRBFImplicitFitter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ImplicitFunction->SetFitData(nullptr);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Input has no points: nothing to fit.");
    return 1;
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  std::vector<double> points = vtkRidgeValleyMesh::GetPoints(input);

  // Normals: the input's, or area-weighted from its triangles.
  std::vector<double> normals;
  std::vector<unsigned char> usable;
  vtkDataArray* inputNormals = input->GetPointData()->GetNormals();
  if (!inputNormals)
  {
    inputNormals = input->GetPointData()->GetArray(names::Normals);
  }
  if (this->UseInputNormals && inputNormals && inputNormals->GetNumberOfComponents() == 3)
  {
    normals.resize(3 * numPoints);
    usable.assign(numPoints, 0);
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      double n[3];
      inputNormals->GetTuple(i, n);
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0.0 && std::isfinite(len))
      {
        for (int a = 0; a < 3; ++a)
        {
          normals[3 * i + a] = n[a] / len;
        }
        usable[i] = 1;
      }
    }
  }
  else
  {
    std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(input);
    if (triangles.empty())
    {
      vtkErrorMacro("Input has neither triangles (polygons or strips) nor a 3-component point array "
                    "'Normals': the fit needs oriented points.");
      return 1;
    }
    // Inconsistently oriented faces would cancel in the normal sums: orient them first.
    const std::size_t flipped = rv::OrientConsistently(triangles);
    if (flipped > 0)
    {
      vtkWarningMacro("" << flipped << " of " << triangles.size() / 3
                         << " triangles were inconsistently oriented; they are reoriented to agree "
                            "with the majority of their connected component for the normals.");
    }
    rv::ComputeAreaWeightedNormals(
      points.data(), static_cast<std::size_t>(numPoints), triangles, normals, usable);
  }

  // Keep finite points with a usable normal.
  std::vector<double> fitPoints, fitNormals;
  fitPoints.reserve(points.size());
  fitNormals.reserve(points.size());
  vtkIdType nonFinite = 0, noNormal = 0;
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    const double* p = &points[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      ++nonFinite;
      continue;
    }
    if (!usable[i])
    {
      ++noNormal;
      continue;
    }
    fitPoints.insert(fitPoints.end(), p, p + 3);
    fitNormals.insert(fitNormals.end(), &normals[3 * i], &normals[3 * i] + 3);
  }
  const std::size_t n = fitPoints.size() / 3;
  if (n < 4)
  {
    vtkErrorMacro("Only " << n << " of " << numPoints
                          << " points have finite coordinates and a usable normal; at least 4 are "
                             "needed to fit a surface.");
    return 1;
  }
  if (nonFinite > 0 || noNormal > 0)
  {
    vtkWarningMacro("Fit ignores " << nonFinite << " point(s) with non-finite coordinates and "
                                   << noNormal
                                   << " point(s) without a usable normal (isolated, in degenerate "
                                      "triangles only, or zero input normal).");
  }

  // Orientation heuristic: outward normals point away from the centroid on average.
  {
    double c[3] = { 0.0, 0.0, 0.0 };
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] += fitPoints[3 * i + a] / static_cast<double>(n);
      }
    }
    double outward = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      double d[3], len = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        d[a] = fitPoints[3 * i + a] - c[a];
        len += d[a] * d[a];
      }
      len = std::sqrt(len);
      if (len > 0.0)
      {
        outward += (d[0] * fitNormals[3 * i] + d[1] * fitNormals[3 * i + 1] +
                     d[2] * fitNormals[3 * i + 2]) /
          len;
      }
    }
    if (outward < -0.25 * static_cast<double>(n))
    {
      vtkWarningMacro("The normals point towards the centroid on average: the mesh looks inward-"
                      "oriented, so the fitted surface is mirrored (F > 0 inside) and ridges and "
                      "valleys will be swapped. Reverse the mesh orientation if this is unintended.");
    }
  }

  rv::CSRBFFitParameters params;
  params.SupportFactor = this->SupportFactor;
  params.FinestSupportFactor = this->FinestSupportFactor;
  params.Regularization = this->Regularization;
  params.MaximumLevel = this->MaximumLevel;
  params.SolverTolerance = this->SolverTolerance;
  params.MaximumIterations = this->MaximumIterations;
  const rv::ExecutionContext ctx = vtkRidgeValleyExecution::Make(this);
  rv::CSRBFFitResult fit = rv::FitCSRBF(fitPoints.data(), fitNormals.data(), n, params, ctx);
  if (fit.Aborted)
  {
    return 1;
  }
  if (!fit.Success)
  {
    vtkErrorMacro("Fit failed: " << fit.Error << ".");
    return 1;
  }

  std::ostringstream unconverged;
  int numUnconverged = 0;
  for (const auto& level : fit.Levels)
  {
    if (!level.Converged)
    {
      unconverged << (numUnconverged++ ? ", " : "") << level.Level << " (residual "
                  << level.RelativeResidual << " after " << level.Iterations << " iterations)";
    }
  }
  if (numUnconverged > 0)
  {
    vtkWarningMacro("The solver did not reach SolverTolerance " << this->SolverTolerance
                                                                << " on level(s) "
                                                                << unconverged.str() << ".");
  }

  vtkSmartPointer<vtkPolyData> fitData = vtkCSRBFImplicitFunction::CreateFitData(fit.Model);
  output->ShallowCopy(fitData);
  vtkFieldData* fd = output->GetFieldData();
  AddLevelArray(fd, names::FitLevelCenters, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.NumberOfCenters); });
  AddLevelArray(fd, names::FitLevelNonZeros, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.NumberOfNonZeros); });
  AddLevelArray(fd, names::FitLevelIterations, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.Iterations); });
  AddLevelArray(fd, names::FitLevelResidual, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.RelativeResidual; });
  AddLevelArray(fd, names::FitLevelConverged, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.Converged ? 1.0 : 0.0; });
  AddLevelArray(fd, names::FitLevelSeconds, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.Seconds; });
  AddLevelArray(fd, names::FitLevelSupportRadius, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.SupportRadius; });
  vtkNew<vtkDoubleArray> cube;
  cube->SetName(names::FitBoundingCube);
  cube->SetNumberOfComponents(4);
  const double cubeTuple[4] = { fit.Cube.Origin[0], fit.Cube.Origin[1], fit.Cube.Origin[2],
    fit.Cube.Edge };
  cube->InsertNextTypedTuple(cubeTuple);
  fd->AddArray(cube);

  this->ImplicitFunction->SetFitData(output);
  return 1;
}

void vtkCSRBFImplicitFitter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseInputNormals: " << (this->UseInputNormals ? "On" : "Off") << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "FinestSupportFactor: " << this->FinestSupportFactor << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "SolverTolerance: " << this->SolverTolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
}
