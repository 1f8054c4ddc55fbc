// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnalyticSurfaceFunction.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkAnalyticSurfaceFunction);

void vtkAnalyticSurfaceFunction::SetSurface(int surface)
{
  if (surface < 0 || surface >= rv::NumberOfAnalyticSurfaces)
  {
    vtkErrorMacro("No analytic surface " << surface << " (0.." << rv::NumberOfAnalyticSurfaces - 1
                                         << ").");
    return;
  }
  if (surface != this->GetSurface())
  {
    this->Function = rv::AnalyticSurface(static_cast<rv::AnalyticSurfaceKind>(surface));
    this->Modified();
  }
}

bool vtkAnalyticSurfaceFunction::SetSurfaceByName(const char* name)
{
  rv::AnalyticSurfaceKind kind;
  if (!rv::AnalyticSurface::FromName(name, kind))
  {
    return false;
  }
  this->SetSurface(static_cast<int>(kind));
  return true;
}

void vtkAnalyticSurfaceFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Surface: " << this->GetSurfaceName() << "\n";
}
