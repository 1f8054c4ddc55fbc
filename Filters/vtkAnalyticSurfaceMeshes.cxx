// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnalyticSurfaceMeshes.h"

#include "rvProjection.h"
#include "vtkAnalyticSurfaceFunction.h"
#include "vtkImplicitSurfaceSource.h"

#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkAnalyticSurfaceMeshes);

namespace
{
/// Moves every point onto f = 0 by Newton steps with the exact gradient.
void Project(vtkAnalyticSurfaceFunction* f, vtkPolyData* mesh, double step)
{
  const rv::JetFunction jet = [f](const double* x, int order, rv::Jet& j)
  { f->EvaluateJet(x, order, j); };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  vtkSMPTools::For(0, mesh->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double p[3];
        mesh->GetPoint(i, p);
        const rv::ProjectionResult r = rv::ProjectOntoSurface(jet, p, 1e-13, 50, step, 10 * step);
        points->SetPoint(i, r.Converged ? r.Point : p);
      }
    });
  mesh->SetPoints(points);
}

/// Flying edges of f on a grid of about n samples along the longest side of its box.
vtkSmartPointer<vtkPolyData> FlyingEdges(vtkAnalyticSurfaceFunction* f, int n)
{
  double b[6];
  f->GetSurfaceBounds(b);
  const double edge = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkImplicitSurfaceSource> source;
  source->SetImplicitFunction(f);
  source->SetModelBounds(b);
  source->SetSampleDimensions(std::max(8, static_cast<int>(n * (b[1] - b[0]) / edge)),
    std::max(8, static_cast<int>(n * (b[3] - b[2]) / edge)),
    std::max(8, static_cast<int>(n * (b[5] - b[4]) / edge)));
  source->ProjectVerticesOff();
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(source->GetOutput());
  return mesh;
}
} // namespace

const char* vtkAnalyticSurfaceMeshes::GetTriangulationName(int triangulation)
{
  return triangulation == DECIMATED ? "decimated"
    : triangulation == MARCHING_CUBES ? "marching-cubes"
                                      : "grid";
}

vtkSmartPointer<vtkPolyData> vtkAnalyticSurfaceMeshes::MakeMesh(
  vtkAnalyticSurfaceFunction* f, double vertices, int triangulation)
{
  double b[6];
  f->GetSurfaceBounds(b);
  const double edge = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  const double target = triangulation == DECIMATED ? 3.0 * vertices : vertices;
  // The vertex count grows as n^2: calibrate on a coarse grid.
  const int n0 = 60;
  const double v0 = static_cast<double>(FlyingEdges(f, n0)->GetNumberOfPoints());
  const int n = std::max(16, static_cast<int>(std::lround(n0 * std::sqrt(target / v0))));
  vtkSmartPointer<vtkPolyData> mesh = FlyingEdges(f, n);
  if (triangulation == DECIMATED)
  {
    vtkNew<vtkQuadricDecimation> decimate;
    decimate->SetInputData(mesh);
    decimate->SetTargetReduction(1.0 - vertices / static_cast<double>(mesh->GetNumberOfPoints()));
    decimate->VolumePreservationOn();
    decimate->Update();
    mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->ShallowCopy(decimate->GetOutput());
  }
  if (triangulation != MARCHING_CUBES)
  {
    Project(f, mesh, 2.0 * edge / n);
  }
  return mesh;
}
