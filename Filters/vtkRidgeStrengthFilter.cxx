// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeStrengthFilter.h"

#include "rvLineSelection.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyDistributed.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRidgeValleyGuard.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkRidgeStrengthFilter);
vtkCxxSetObjectMacro(vtkRidgeStrengthFilter, Controller, vtkMultiProcessController);

vtkRidgeStrengthFilter::vtkRidgeStrengthFilter()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkRidgeStrengthFilter::~vtkRidgeStrengthFilter()
{
  this->SetController(nullptr);
}

namespace names = vtkRidgeValleyArrayNames;

namespace
{
/// The input polylines as the core's RidgeLines (points, Curvature, FeatureType per polyline).
rv::RidgeLines ReadLines(vtkPolyData* input, vtkDataArray* curvature, vtkDataArray* type)
{
  rv::RidgeLines lines;
  const vtkIdType np = input->GetNumberOfPoints();
  lines.Points.resize(3 * np);
  lines.Curvature.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, &lines.Points[3 * i]);
    lines.Curvature[i] = curvature ? curvature->GetComponent(i, 0) : 0.0;
  }
  // Cell ids of the lines: the input may hold only lines, but count verts first to be safe.
  const vtkIdType firstLineCell = input->GetNumberOfVerts();
  vtkNew<vtkCellArray> noLines;
  auto it = vtk::TakeSmartPointer(
    (input->GetLines() ? input->GetLines() : noLines.Get())->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    lines.Lines.emplace_back(pts, pts + npts);
    const vtkIdType cellId = firstLineCell + it->GetCurrentCellId();
    lines.LineType.push_back(type ? static_cast<int>(type->GetComponent(cellId, 0)) : 0);
  }
  return lines;
}

/// The kept polylines and points, with the input's point and cell data, plus Strength and LineId
/// (numbered from lineIdOffset).
void WriteKeptLines(vtkPolyData* input, const rv::RidgeLines& lines, const rv::LineSelection& kept,
  vtkIdType lineIdOffset, vtkPolyData* output)
{
  const vtkIdType numNew = static_cast<vtkIdType>(kept.OldPoint.size());
  const vtkIdType firstLineCell = input->GetNumberOfVerts();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numNew);
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    points->SetPoint(p, &lines.Points[3 * kept.OldPoint[p]]);
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> strength;
  strength->SetName(names::Strength);
  vtkNew<vtkIdTypeArray> lineId;
  lineId->SetName(names::LineId);
  for (std::size_t c = 0; c < kept.Polylines.size(); ++c)
  {
    const std::vector<std::int64_t>& line = lines.Lines[kept.Polylines[c]];
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const std::int64_t p : line)
    {
      cells->InsertCellPoint(kept.NewPoint[p]);
    }
    strength->InsertNextValue(kept.Strength[c]);
    lineId->InsertNextValue(kept.LineId[c] + lineIdOffset);
  }
  output->SetPoints(points);
  output->SetLines(cells);
  output->GetPointData()->CopyAllocate(input->GetPointData(), numNew);
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    output->GetPointData()->CopyData(input->GetPointData(), kept.OldPoint[p], p);
  }
  const vtkIdType numCells = static_cast<vtkIdType>(kept.Polylines.size());
  output->GetCellData()->CopyAllocate(input->GetCellData(), numCells);
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    output->GetCellData()->CopyData(input->GetCellData(), firstLineCell + kept.Polylines[c], c);
  }
  output->GetCellData()->AddArray(strength);
  output->GetCellData()->AddArray(lineId);
  output->GetCellData()->SetActiveScalars(names::FeatureType); // what ParaView colours by on Apply
}

/// Distributed: the kept lines of the ranks before this one (LineId is numbered across ranks).
vtkIdType LineIdOffset(vtkMultiProcessController* controller, vtkIdType keptLines)
{
  if (!controller)
  {
    return 0;
  }
  std::vector<vtkIdType> counts;
  vtkRidgeValleyDistributed::AllGather(
    controller, std::vector<double>(static_cast<std::size_t>(keptLines)), &counts);
  vtkIdType offset = 0;
  for (int r = 0; r < controller->GetLocalProcessId(); ++r)
  {
    offset += counts[r];
  }
  return offset;
}
} // namespace

int vtkRidgeStrengthFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); },
    this->Controller);
}

int vtkRidgeStrengthFilter::Process(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfLines = this->NumberOfKeptLines = 0;
  if (!input)
  {
    vtkErrorMacro("No input.");
    return 1;
  }
  if (!std::isfinite(this->Threshold))
  {
    vtkErrorMacro("Threshold is not a number (" << this->Threshold << "): no lines.");
    return 1;
  }
  // Distributed (lines from vtkRidgeValleyExtractor: each connected line whole on one rank): the
  // strengths are local, LineId is numbered across ranks and the thickness uses global means.
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  if (input->GetNumberOfLines() == 0 && !controller)
  {
    return 1; // no lines: an empty result, not an error
  }
  vtkDataArray* curvature = input->GetPointData()->GetArray(names::Curvature);
  vtkDataArray* type = input->GetCellData()->GetArray(names::FeatureType);
  const bool missing = input->GetNumberOfLines() > 0 &&
    (!curvature || curvature->GetNumberOfComponents() != 1);
  if (missing)
  {
    vtkErrorMacro("Input lines lack the point array " << names::Curvature
                                                      << " (run vtkRidgeValleyExtractor first).");
  }
  if (controller ? vtkRidgeValleyDistributed::AllSum(controller, missing ? 1.0 : 0.0) > 0.0 : missing)
  {
    return 1;
  }

  const rv::RidgeLines lines = ReadLines(input, curvature, type);
  const rv::LineSelection kept = rv::SelectLines(lines, rv::ConnectLines(lines), this->Threshold);
  this->NumberOfLines = static_cast<vtkIdType>(kept.NumberOfLines);
  this->NumberOfKeptLines = static_cast<vtkIdType>(kept.NumberOfKeptLines);
  WriteKeptLines(input, lines, kept, LineIdOffset(controller, this->NumberOfKeptLines), output);

  // Thickness from the mean |k| and segment length of the kept lines (of all ranks).
  const vtkIdType numNew = static_cast<vtkIdType>(kept.OldPoint.size());
  double totals[4] = { kept.SumAbsCurvature, static_cast<double>(numNew), kept.SumSegmentLength,
    static_cast<double>(kept.NumberOfSegments) };
  if (controller)
  {
    double local[4] = { totals[0], totals[1], totals[2], totals[3] };
    controller->AllReduce(local, totals, 4, vtkCommunicator::SUM_OP);
  }
  const double meanK = totals[1] > 0 ? totals[0] / totals[1] : 0.0;
  const double meanLength = totals[3] > 0 ? totals[2] / totals[3] : 0.0;
  vtkNew<vtkDoubleArray> thickness;
  thickness->SetName(names::Thickness);
  thickness->SetNumberOfTuples(numNew);
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    thickness->SetValue(p,
      rv::LineThickness(lines.Curvature[kept.OldPoint[p]], meanK, meanLength, this->ThicknessScale));
  }
  output->GetPointData()->AddArray(thickness);
  return 1;
}

void vtkRidgeStrengthFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "ThicknessScale: " << this->ThicknessScale << "\n";
}
