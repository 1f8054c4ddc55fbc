// SPDX-License-Identifier: BSD-3-Clause
#include "rvRender.h"

#include "vtkRidgeValleyArrayNames.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkPNGWriter.h"
#include "rvOutputFile.h"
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
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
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
