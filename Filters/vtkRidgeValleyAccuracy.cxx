// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyAccuracy.h"

#include "rvCurvature.h"
#include "rvLineComparison.h"
#include "rvProjection.h"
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
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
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

vtkRidgeValleyAccuracy::FieldErrors vtkRidgeValleyAccuracy::CompareCurvatureFields(
  vtkDifferentiableImplicitFunction* f, vtkPolyData* curvature)
{
  namespace names = vtkRidgeValleyArrayNames;
  FieldErrors r;
  vtkPointData* pd = curvature ? curvature->GetPointData() : nullptr;
  vtkDataArray* kmax = pd ? pd->GetArray(names::MaxCurvature) : nullptr;
  vtkDataArray* kmin = pd ? pd->GetArray(names::MinCurvature) : nullptr;
  vtkDataArray* tmax = pd ? pd->GetArray(names::MaxDirection) : nullptr;
  vtkDataArray* tmin = pd ? pd->GetArray(names::MinDirection) : nullptr;
  vtkDataArray* emax = pd ? pd->GetArray(names::MaxCurvatureDerivative) : nullptr;
  vtkDataArray* emin = pd ? pd->GetArray(names::MinCurvatureDerivative) : nullptr;
  if (!f || !kmax || !kmin || !tmax || !tmin || !emax || !emin)
  {
    return r;
  }
  const rv::JetFunction jet = [f](const double* x, int order, rv::Jet& j)
  { f->EvaluateJet(x, order, j); };
  std::vector<double> dkx, dkn, dex, den, kx, kn, ex, en;
  std::size_t wrongMax = 0, wrongMin = 0;
  for (vtkIdType i = 0; i < curvature->GetNumberOfPoints(); ++i)
  {
    const double values[4] = { kmax->GetComponent(i, 0), kmin->GetComponent(i, 0),
      emax->GetComponent(i, 0), emin->GetComponent(i, 0) };
    if (!std::all_of(values, values + 4, [](double v) { return std::isfinite(v); }))
    {
      continue;
    }
    double p[3];
    curvature->GetPoint(i, p);
    rv::SurfacePointParameters params;
    params.Tolerance = 1e-13;
    params.MaximumIterations = 50;
    const rv::SurfacePoint s = rv::EvaluateSurfacePoint(jet, p, params);
    if (!s.Projection.Converged || !s.Curvature.Valid)
    {
      continue;
    }
    const rv::SurfaceCurvature& c = s.Curvature;
    double t1[3], t2[3];
    tmax->GetTuple(i, t1);
    tmin->GetTuple(i, t2);
    const double sx = (t1[0] * c.TMax[0] + t1[1] * c.TMax[1] + t1[2] * c.TMax[2]) >= 0 ? 1.0 : -1.0;
    const double sn = (t2[0] * c.TMin[0] + t2[1] * c.TMin[1] + t2[2] * c.TMin[2]) >= 0 ? 1.0 : -1.0;
    const double fx = values[2] * sx, fn = values[3] * sn;
    dkx.push_back(std::abs(values[0] - c.KMax));
    dkn.push_back(std::abs(values[1] - c.KMin));
    dex.push_back(std::abs(fx - c.EMax));
    den.push_back(std::abs(fn - c.EMin));
    kx.push_back(std::abs(c.KMax));
    kn.push_back(std::abs(c.KMin));
    ex.push_back(std::abs(c.EMax));
    en.push_back(std::abs(c.EMin));
    wrongMax += fx * c.EMax < 0.0 ? 1 : 0;
    wrongMin += fn * c.EMin < 0.0 ? 1 : 0;
  }
  if (dex.empty())
  {
    return r;
  }
  r.ComparedPoints = static_cast<vtkIdType>(dex.size());
  r.KMax = Median(dkx) / Median(kx);
  r.KMin = Median(dkn) / Median(kn);
  r.MedianEMax = Median(ex);
  r.MedianEMin = Median(en);
  r.EMax = Median(dex) / r.MedianEMax;
  r.EMin = Median(den) / r.MedianEMin;
  r.WrongSignEMax = static_cast<double>(wrongMax) / static_cast<double>(dex.size());
  r.WrongSignEMin = static_cast<double>(wrongMin) / static_cast<double>(den.size());
  return r;
}
