// SPDX-License-Identifier: BSD-3-Clause
#include "rvRender.h"

#include "rvOutputFile.h"

#include "vtkRidgeValleyArrayNames.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkMath.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkThreshold.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkTubeFilter.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>

namespace rvapp
{
const char* const NoDisplayReason =
  "rendering needs an X display: run under xvfb-run (e.g. xvfb-run -a ridgevalley ...)";

bool HasDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

void FrontView(vtkPolyData* mesh, vtkPolyData* lines, double front[3], double up[3])
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  double c[3] = { 0, 0, 0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
      c[a] += p[a] / static_cast<double>(n);
  }
  double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        cov[a][b] += (p[a] - c[a]) * (p[b] - c[b]);
  }
  double* rows[3] = { cov[0], cov[1], cov[2] };
  double values[3], vectors[3][3];
  double* columns[3] = { vectors[0], vectors[1], vectors[2] };
  vtkMath::Jacobi(rows, values, columns); // decreasing eigenvalues, eigenvectors in the columns
  for (int a = 0; a < 3; ++a)
  {
    up[a] = vectors[a][0];
    front[a] = vectors[a][2];
  }
  // The side with more line length faces the camera.
  double side = 0.0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType cell = 0; cell < lines->GetNumberOfCells(); ++cell)
  {
    lines->GetCellPoints(cell, npts, pts);
    for (vtkIdType q = 0; q + 1 < npts; ++q)
    {
      double p0[3], p1[3];
      lines->GetPoint(pts[q], p0);
      lines->GetPoint(pts[q + 1], p1);
      const double mid = vtkMath::Dot(front, p0) + vtkMath::Dot(front, p1) - 2.0 * vtkMath::Dot(front, c);
      side += (mid > 0.0 ? 1.0 : -1.0) * std::sqrt(vtkMath::Distance2BetweenPoints(p0, p1));
    }
  }
  if (side < 0.0)
    for (int a = 0; a < 3; ++a)
      front[a] = -front[a];
}

bool RenderLines(vtkPolyData* mesh, vtkPolyData* lines, const std::string& png, int size,
  double azimuth, double elevation, std::string& error)
{
  if (!HasDisplay())
  {
    error = NoDisplayReason;
    return false;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputConnection(normals->GetOutputPort());
  meshMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  meshActor->GetProperty()->SetColor(0.78, 0.78, 0.78);
  meshActor->GetProperty()->SetSpecular(0.1);
  renderer->AddActor(meshActor);

  // Tubes need a radius >= 0 scalar; the Thickness array (absent: a constant fraction of the size).
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const bool hasThickness = lines->GetPointData()->GetArray(vtkRidgeValleyArrayNames::Thickness) != nullptr;
  for (int type = 1; type <= 2; ++type)
  {
    vtkNew<vtkThreshold> select;
    select->SetInputData(lines);
    select->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkRidgeValleyArrayNames::FeatureType);
    select->SetLowerThreshold(type - 0.5);
    select->SetUpperThreshold(type + 0.5);
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputConnection(select->GetOutputPort());
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputConnection(surface->GetOutputPort());
    tubes->SetNumberOfSides(8);
    if (hasThickness)
    {
      tubes->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkRidgeValleyArrayNames::Thickness);
      tubes->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
    }
    else
    {
      tubes->SetRadius(0.0015 * diag);
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(tubes->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(type == 1 ? 0.0 : 0.9, 0.0, type == 1 ? 0.9 : 0.0);
    actor->GetProperty()->SetAmbient(0.3);
    renderer->AddActor(actor);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  // The front: along the mesh's axis of least spread, from the side that holds more line length;
  // its axis of largest spread up. Then azimuth and elevation from there.
  double front[3], up[3];
  FrontView(mesh, lines, front, up);
  vtkCamera* camera = renderer->GetActiveCamera();
  double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + front[0], center[1] + front[1], center[2] + front[2]);
  camera->SetViewUp(up);
  renderer->ResetCamera();
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.15);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(png.c_str());
  return RunWriter(
    writer, [&] { writer->Write(); return 1; }, error);
}
} // namespace rvapp
