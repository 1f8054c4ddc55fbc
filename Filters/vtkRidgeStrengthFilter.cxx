// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeStrengthFilter.h"

#include "rvRidgeTracing.h"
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

int vtkRidgeStrengthFilter::RequestData(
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

  // The polylines as the core's RidgeLines.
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
  const rv::LineComponents comps = rv::ConnectLines(lines);
  this->NumberOfLines = static_cast<vtkIdType>(comps.Strength.size());

  // Kept lines, renumbered; points compacted to those still used.
  std::vector<vtkIdType> newLineId(comps.Strength.size(), -1);
  for (std::size_t c = 0; c < comps.Strength.size(); ++c)
  {
    if (comps.Strength[c] >= this->Threshold)
    {
      newLineId[c] = this->NumberOfKeptLines++;
    }
  }
  std::vector<vtkIdType> newPoint(np, -1);
  vtkNew<vtkIdList> kept;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> strength;
  strength->SetName(names::Strength);
  vtkNew<vtkIdTypeArray> lineId;
  lineId->SetName(names::LineId);
  vtkIdType numNew = 0;
  double sumLength = 0.0;
  vtkIdType numSegments = 0;
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    const std::int64_t c = comps.ComponentOfPolyline[l];
    if (c < 0 || newLineId[c] < 0)
    {
      continue;
    }
    const auto& line = lines.Lines[l];
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (std::size_t q = 0; q < line.size(); ++q)
    {
      const std::int64_t p = line[q];
      if (newPoint[p] < 0)
      {
        newPoint[p] = numNew++;
      }
      cells->InsertCellPoint(newPoint[p]);
      if (q > 0)
      {
        const double* a = &lines.Points[3 * line[q - 1]];
        const double* b = &lines.Points[3 * p];
        sumLength += std::sqrt(
          (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        ++numSegments;
      }
    }
    kept->InsertNextId(firstLineCell + static_cast<vtkIdType>(l));
    strength->InsertNextValue(comps.Strength[c]);
    lineId->InsertNextValue(newLineId[c]);
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numNew);
  vtkNew<vtkIdList> oldIds;
  oldIds->SetNumberOfIds(numNew);
  double sumK = 0.0;
  for (vtkIdType p = 0; p < np; ++p)
  {
    if (newPoint[p] >= 0)
    {
      points->SetPoint(newPoint[p], &lines.Points[3 * p]);
      oldIds->SetId(newPoint[p], p);
      sumK += std::abs(lines.Curvature[p]);
    }
  }
  output->SetPoints(points);
  output->SetLines(cells);
  output->GetPointData()->CopyAllocate(input->GetPointData(), numNew);
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    output->GetPointData()->CopyData(input->GetPointData(), oldIds->GetId(p), p);
  }
  output->GetCellData()->CopyAllocate(input->GetCellData(), kept->GetNumberOfIds());
  for (vtkIdType c = 0; c < kept->GetNumberOfIds(); ++c)
  {
    output->GetCellData()->CopyData(input->GetCellData(), kept->GetId(c), c);
  }
  if (controller)
  {
    std::vector<vtkIdType> counts;
    vtkRidgeValleyDistributed::AllGather(
      controller, std::vector<double>(static_cast<std::size_t>(this->NumberOfKeptLines)), &counts);
    vtkIdType offset = 0;
    for (int r = 0; r < controller->GetLocalProcessId(); ++r)
    {
      offset += counts[r];
    }
    for (vtkIdType c = 0; c < lineId->GetNumberOfTuples(); ++c)
    {
      lineId->SetValue(c, lineId->GetValue(c) + offset);
    }
  }
  output->GetCellData()->AddArray(strength);
  output->GetCellData()->AddArray(lineId);
  output->GetCellData()->SetActiveScalars(names::FeatureType); // what ParaView colours by on Apply

  vtkNew<vtkDoubleArray> thickness;
  thickness->SetName(names::Thickness);
  thickness->SetNumberOfTuples(numNew);
  double totals[4] = { sumK, static_cast<double>(numNew), sumLength, static_cast<double>(numSegments) };
  if (controller)
  {
    double local[4] = { totals[0], totals[1], totals[2], totals[3] };
    controller->AllReduce(local, totals, 4, vtkCommunicator::SUM_OP);
  }
  const double meanK = totals[1] > 0 ? totals[0] / totals[1] : 0.0;
  const double meanLength = totals[3] > 0 ? totals[2] / totals[3] : 0.0;
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    const double k = std::abs(lines.Curvature[oldIds->GetId(p)]);
    // Capped: on a crease of a CAD-like part |k| is as large as the fit is tight, many times the mean.
    constexpr double maximumRatio = 4.0;
    thickness->SetValue(
      p, meanK > 0.0 ? this->ThicknessScale * std::min(k / meanK, maximumRatio) * meanLength : 0.0);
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
