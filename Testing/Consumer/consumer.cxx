// SPDX-License-Identifier: BSD-3-Clause
// Ridge lines of the Fig. 5 surface through the installed RidgeValley module.
#include "vtkImplicitSurfaceSource.h"
#include "vtkPolyData.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyLines.h"

#include <iostream>

int main()
{
  vtkNew<vtkPolynomialImplicitFunction> surface;
  surface->SetToDodecahedronLike();
  vtkNew<vtkImplicitSurfaceSource> source;
  source->SetImplicitFunction(surface);
  source->SetSampleDimensions(40, 40, 40);
  source->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputConnection(source->GetOutputPort());
  lines->Update();
  const vtkIdType n = lines->GetOutput()->GetNumberOfCells();
  std::cout << (n > 0 ? "consumer OK: " : "consumer FAILED: ") << n << " lines\n";
  return n > 0 ? 0 : 1;
}
