// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyExtractor.h"

#include "rvRidgeTracing.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <string>

vtkStandardNewMacro(vtkRidgeValleyExtractor);

namespace names = vtkRidgeValleyArrayNames;

vtkRidgeValleyExtractor::vtkRidgeValleyExtractor()
{
  const char* defaults[9] = { names::MaxCurvature, names::MinCurvature, names::MaxDirection,
    names::MinDirection, names::MaxCurvatureDerivative, names::MinCurvatureDerivative, names::IsValid,
    names::MaxCurvatureSecondDerivative, names::MinCurvatureSecondDerivative };
  for (int i = 0; i < 9; ++i)
  {
    this->SetInputArrayToProcess(
      i, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, defaults[i]);
  }
}

int vtkRidgeValleyExtractor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Input has no points.");
    return 1;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  const std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(input);
  if (triangles.empty())
  {
    vtkErrorMacro("Input has no triangles (polygons or strips): ridges are traced on mesh edges.");
    return 1;
  }

  // Input arrays as contiguous doubles.
  const bool analytic = this->DerivativeTest == ANALYTIC;
  const char* roles[9] = { "k_max", "k_min", "t_max", "t_min", "e_max", "e_min", "validity",
    "de_max/dt", "de_min/dt" };
  const int components[9] = { 1, 1, 3, 3, 1, 1, 1, 1, 1 };
  std::vector<double> data[9];
  for (int i = 0; i < 9; ++i)
  {
    const bool required = i < 6 || (i >= 7 && analytic);
    vtkDataArray* a = this->GetInputArrayToProcess(i, input);
    if (!a)
    {
      if (required)
      {
        vtkErrorMacro("Missing input array for " << roles[i]
                                                 << (i >= 7 ? " (the Analytic derivative test needs "
                                                              "vtkImplicitCurvature's "
                                                              "ComputeSecondDerivatives)"
                                                            : " (run vtkImplicitCurvature first)")
                                                 << ".");
        return 1;
      }
      continue;
    }
    if (a->GetNumberOfComponents() != components[i] || a->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("Input array " << (a->GetName() ? a->GetName() : "(unnamed)") << " for "
                                   << roles[i] << " must have " << components[i]
                                   << " component(s) and one tuple per point.");
      return 1;
    }
    data[i].resize(static_cast<std::size_t>(n) * components[i]);
    for (vtkIdType p = 0; p < n; ++p)
    {
      for (int c = 0; c < components[i]; ++c)
      {
        data[i][p * components[i] + c] = a->GetComponent(p, c);
      }
    }
  }
  std::vector<unsigned char> valid;
  if (!data[6].empty())
  {
    valid.resize(n);
    for (vtkIdType p = 0; p < n; ++p)
    {
      valid[p] = data[6][p] != 0.0 ? 1 : 0;
    }
  }
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(input);

  rv::RidgeInput in;
  in.NumberOfPoints = static_cast<std::size_t>(n);
  in.Points = points.data();
  in.Triangles = triangles.data();
  in.NumberOfTriangles = triangles.size() / 3;
  in.KMax = data[0].data();
  in.KMin = data[1].data();
  in.TMax = data[2].data();
  in.TMin = data[3].data();
  in.EMax = data[4].data();
  in.EMin = data[5].data();
  in.Valid = valid.empty() ? nullptr : valid.data();
  in.DEMax = data[7].empty() ? nullptr : data[7].data();
  in.DEMin = data[8].empty() ? nullptr : data[8].data();
  rv::RidgeParameters params;
  params.Ridges = this->ExtractRidges;
  params.Valleys = this->ExtractValleys;
  params.Test = analytic ? rv::DerivativeTest::Analytic : rv::DerivativeTest::FiniteDifference;
  params.UmbilicTolerance = this->UmbilicTolerance;
  params.BoundaryRings = this->BoundaryRings;
  const rv::RidgeLines lines = rv::TraceRidges(in, params, vtkRidgeValleyExecution::Make(this));
  this->UpdateProgress(0.9);

  const vtkIdType np = static_cast<vtkIdType>(lines.NumberOfPoints());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(np);
  vtkNew<vtkDoubleArray> curvature;
  curvature->SetName(names::Curvature);
  curvature->SetNumberOfTuples(np);
  vtkNew<vtkIdTypeArray> edge;
  edge->SetName(names::MeshEdge);
  edge->SetNumberOfComponents(2);
  edge->SetNumberOfTuples(np);
  vtkNew<vtkDoubleArray> parameter;
  parameter->SetName(names::EdgeParameter);
  parameter->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->SetPoint(i, &lines.Points[3 * i]);
    curvature->SetValue(i, lines.Curvature[i]);
    edge->SetTypedComponent(i, 0, static_cast<vtkIdType>(lines.EdgeA[i]));
    edge->SetTypedComponent(i, 1, static_cast<vtkIdType>(lines.EdgeB[i]));
    parameter->SetValue(i, lines.EdgeParameter[i]);
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> type;
  type->SetName(names::FeatureType);
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    const auto& line = lines.Lines[l];
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (std::int64_t p : line)
    {
      cells->InsertCellPoint(static_cast<vtkIdType>(p));
    }
    type->InsertNextValue(lines.LineType[l]);
  }
  output->SetPoints(pts);
  output->SetLines(cells);
  output->GetPointData()->AddArray(curvature);
  output->GetPointData()->AddArray(edge);
  output->GetPointData()->AddArray(parameter);
  output->GetCellData()->AddArray(type);
  return 1;
}

void vtkRidgeValleyExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DerivativeTest: "
     << (this->DerivativeTest == ANALYTIC ? "Analytic" : "FiniteDifference") << "\n";
  os << indent << "ExtractRidges: " << (this->ExtractRidges ? "On" : "Off") << "\n";
  os << indent << "ExtractValleys: " << (this->ExtractValleys ? "On" : "Off") << "\n";
  os << indent << "UmbilicTolerance: " << this->UmbilicTolerance << "\n";
  os << indent << "BoundaryRings: " << this->BoundaryRings << "\n";
}
