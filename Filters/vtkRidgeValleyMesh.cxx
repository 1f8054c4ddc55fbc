// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace vtkRidgeValleyMesh
{

std::vector<std::int64_t> ExtractTriangles(vtkPolyData* mesh, TriangleStatistics* stats)
{
  TriangleStatistics local;
  std::vector<std::int64_t> tris;
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    if (a == b || b == c || a == c)
    {
      ++local.Degenerate;
      return false;
    }
    tris.push_back(a);
    tris.push_back(b);
    tris.push_back(c);
    return true;
  };
  if (vtkCellArray* polys = mesh->GetPolys())
  {
    tris.reserve(3 * static_cast<std::size_t>(polys->GetNumberOfCells()));
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      if (npts < 3)
      {
        ++local.IgnoredCells;
        continue;
      }
      for (vtkIdType q = 1; q + 1 < npts; ++q)
      {
        if (add(pts[0], pts[q], pts[q + 1]))
        {
          ++(npts == 3 ? local.Triangles : local.Triangulated);
        }
      }
    }
  }
  if (vtkCellArray* strips = mesh->GetStrips())
  {
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      it->GetCurrentCell(npts, pts);
      for (vtkIdType q = 0; q + 2 < npts; ++q)
      {
        const bool added = (q % 2 == 0) ? add(pts[q], pts[q + 1], pts[q + 2])
                                        : add(pts[q + 1], pts[q], pts[q + 2]);
        if (added)
        {
          ++local.FromStrips;
        }
      }
    }
  }
  local.IgnoredCells += mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  if (stats)
  {
    *stats = local;
  }
  return tris;
}

std::vector<double> GetPoints(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> pts(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, &pts[3 * i]);
  }
  return pts;
}

} // namespace vtkRidgeValleyMesh
