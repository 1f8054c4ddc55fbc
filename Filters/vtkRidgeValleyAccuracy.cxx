// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyAccuracy.h"

#include "rvLineComparison.h"
#include "vtkDifferentiableImplicitFunction.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExtractor.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkRidgeValleyAccuracy);

namespace
{
rv::SegmentSet Segments(vtkPolyData* lines, int type, double minStrength)
{
  rv::SegmentSet s;
  s.Points.resize(3 * lines->GetNumberOfPoints());
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    lines->GetPoint(i, &s.Points[3 * i]);
  }
  vtkDataArray* types = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::FeatureType);
  vtkDataArray* strength = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::Strength);
  if (!lines->GetLines())
  {
    return s;
  }
  auto it = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  const vtkIdType offset = lines->GetNumberOfVerts();
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    const vtkIdType cell = offset + it->GetCurrentCellId();
    if (types && static_cast<int>(types->GetComponent(cell, 0)) != type)
    {
      continue;
    }
    if (strength && strength->GetComponent(cell, 0) < minStrength)
    {
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    for (vtkIdType q = 0; q + 1 < npts; ++q)
    {
      s.Segments.push_back(pts[q]);
      s.Segments.push_back(pts[q + 1]);
    }
  }
  return s;
}
} // namespace

vtkSmartPointer<vtkPolyData> vtkRidgeValleyAccuracy::ComputeReferenceLines(
  vtkDifferentiableImplicitFunction* f, vtkPolyData* mesh)
{
  vtkNew<vtkImplicitCurvature> curv;
  curv->SetInputData(mesh);
  curv->SetImplicitFunction(f);
  curv->ProjectPointsOn();
  curv->ComputeSecondDerivativesOn();
  vtkNew<vtkRidgeValleyExtractor> extract;
  extract->SetInputConnection(curv->GetOutputPort());
  extract->SetDerivativeTestToAnalytic();
  extract->BridgeGapsOff(); // the oracle stays independent of the bridging heuristic under test
  vtkNew<vtkRidgeStrengthFilter> strength;
  strength->SetInputConnection(extract->GetOutputPort());
  strength->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(strength->GetOutput());
  return out;
}

void vtkRidgeValleyAccuracy::Compare(vtkPolyData* detected, vtkPolyData* reference, int type,
  double tolerance, double minDetected, double minReference, double result[5])
{
  const rv::LineComparison c = rv::CompareLines(
    Segments(detected, type, minDetected), Segments(reference, type, minReference), tolerance);
  result[0] = c.Precision;
  result[1] = c.Recall;
  result[2] = c.MeanDistance;
  result[3] = c.DetectedLength;
  result[4] = c.ReferenceLength;
}

double vtkRidgeValleyAccuracy::Diagonal(vtkPolyData* data)
{
  double b[6];
  data->GetBounds(b);
  return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
}
