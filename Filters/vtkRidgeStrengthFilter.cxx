// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeStrengthFilter.h"

#include "rvRidgeTracing.h"
#include "vtkRidgeValleyArrayNames.h"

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
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkRidgeStrengthFilter);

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
  if (input->GetNumberOfLines() == 0)
  {
    return 1; // no lines: an empty result, not an error
  }
  vtkDataArray* curvature = input->GetPointData()->GetArray(names::Curvature);
  vtkDataArray* type = input->GetCellData()->GetArray(names::FeatureType);
  if (!curvature || curvature->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Input lines lack the point array " << names::Curvature
                                                      << " (run vtkRidgeValleyExtractor first).");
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
    lines.Curvature[i] = curvature->GetComponent(i, 0);
  }
  // Cell ids of the lines: the input may hold only lines, but count verts first to be safe.
  const vtkIdType firstLineCell = input->GetNumberOfVerts();
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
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
  output->GetCellData()->AddArray(strength);
  output->GetCellData()->AddArray(lineId);

  vtkNew<vtkDoubleArray> thickness;
  thickness->SetName(names::Thickness);
  thickness->SetNumberOfTuples(numNew);
  const double meanK = numNew > 0 ? sumK / numNew : 0.0;
  const double meanLength = numSegments > 0 ? sumLength / numSegments : 0.0;
  for (vtkIdType p = 0; p < numNew; ++p)
  {
    const double k = std::abs(lines.Curvature[oldIds->GetId(p)]);
    thickness->SetValue(p, meanK > 0.0 ? this->ThicknessScale * (k / meanK) * meanLength : 0.0);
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
