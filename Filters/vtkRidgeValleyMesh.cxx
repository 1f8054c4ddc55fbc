// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyMesh.h"

#include "rvCoincidentPoints.h"
#include "rvMeshEdges.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace vtkRidgeValleyMesh
{

namespace
{
/**
 * The polygons read straight from the cell array's offsets and connectivity when every one is a
 * triangle (the usual mesh): the same triangles, degenerate ones skipped and counted, as the cell
 * iterator below gives, without its per-cell calls (4e6 triangles: ~0.25 s serial in the fitter and
 * again in the extractor). Returns false, with nothing changed, if some polygon is not a triangle.
 */
template <typename ArrayT>
bool ReadAllTriangles(ArrayT* offsets, ArrayT* connectivity, vtkIdType cells,
  std::vector<std::int64_t>& tris, TriangleStatistics& stats)
{
  const auto* off = offsets->GetPointer(0);
  const auto* conn = connectivity->GetPointer(0);
  for (vtkIdType c = 0; c <= cells; ++c)
  {
    if (off[c] != 3 * c)
    {
      return false;
    }
  }
  tris.resize(3 * static_cast<std::size_t>(cells));
  std::size_t kept = 0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const std::int64_t a = conn[3 * c], b = conn[3 * c + 1], d = conn[3 * c + 2];
    tris[kept] = a;
    tris[kept + 1] = b;
    tris[kept + 2] = d;
    kept += (a == b || b == d || a == d) ? 0 : 3;
  }
  tris.resize(kept);
  stats.Triangles = static_cast<vtkIdType>(kept / 3);
  stats.Degenerate = cells - stats.Triangles;
  return true;
}
} // namespace

namespace
{
/// Offsets that start at 0, never decrease and end at the connectivity's size (a cell array as a
/// reader can deliver it from a corrupted file may break any of these, and its cells then overlap
/// or reach outside the connectivity).
template <typename ArrayT>
bool WellFormed(ArrayT* offsets, ArrayT* connectivity)
{
  const vtkIdType n = offsets->GetNumberOfValues();
  if (n == 0)
  {
    return connectivity->GetNumberOfValues() == 0;
  }
  const auto* off = offsets->GetPointer(0);
  if (off[0] != 0 || off[n - 1] != connectivity->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType c = 1; c < n; ++c)
  {
    if (off[c] < off[c - 1])
    {
      return false;
    }
  }
  return true;
}

bool WellFormed(vtkCellArray* cells)
{
  if (!cells)
  {
    return true;
  }
  return cells->IsStorage64Bit()
    ? WellFormed(cells->GetOffsetsArray64(), cells->GetConnectivityArray64())
    : WellFormed(cells->GetOffsetsArray32(), cells->GetConnectivityArray32());
}

/// Removes every triangle whose vertex set equals an earlier one's; returns how many.
std::size_t DropDuplicateTriangles(std::vector<std::int64_t>& tris, vtkIdType numPoints)
{
  const std::size_t count = tris.size() / 3;
  rv::BigVector<unsigned char> drop;
  const std::size_t dropped = rv::DuplicateTriangles(
    tris.data(), count, static_cast<std::size_t>(std::max<vtkIdType>(numPoints, 0)), drop);
  if (dropped == 0)
  {
    return 0;
  }
  std::size_t out = 0;
  for (std::size_t t = 0; t < count; ++t)
  {
    if (!drop[t])
    {
      std::copy_n(&tris[3 * t], 3, &tris[3 * out++]);
    }
  }
  tris.resize(3 * out);
  return dropped;
}
} // namespace

std::vector<std::int64_t> ExtractTriangles(vtkPolyData* mesh, TriangleStatistics* stats)
{
  TriangleStatistics local;
  std::vector<std::int64_t> tris;
  if (!WellFormed(mesh->GetPolys()) || !WellFormed(mesh->GetStrips()))
  {
    local.Malformed = true;
    local.OutOfRange = 1;
    if (stats)
    {
      *stats = local;
    }
    return tris;
  }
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
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  const bool direct = numPolys > 0 &&
    (polys->IsStorage64Bit()
        ? ReadAllTriangles(polys->GetOffsetsArray64(), polys->GetConnectivityArray64(), numPolys,
            tris, local)
        : ReadAllTriangles(polys->GetOffsetsArray32(), polys->GetConnectivityArray32(), numPolys,
            tris, local));
  if (polys && !direct)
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
  const std::int64_t numPoints = mesh->GetNumberOfPoints();
  for (std::size_t t = 0; 3 * t < tris.size(); ++t)
  {
    for (int q = 0; q < 3; ++q)
    {
      const std::int64_t id = tris[3 * t + q];
      if (id < 0 || id >= numPoints)
      {
        local.BadId = local.OutOfRange == 0 ? id : local.BadId;
        ++local.OutOfRange;
        break;
      }
    }
  }
  if (local.OutOfRange > 0)
  {
    tris.clear();
  }
  local.Duplicates = static_cast<vtkIdType>(DropDuplicateTriangles(tris, mesh->GetNumberOfPoints()));
  if (stats)
  {
    *stats = local;
  }
  return tris;
}

std::string DescribeOutOfRange(const TriangleStatistics& stats, vtkIdType numberOfPoints)
{
  if (stats.Malformed)
  {
    return "Input has a malformed polygon or strip array (offsets not increasing from 0 to the "
           "connectivity's size): not a usable mesh.";
  }
  return "Input has " + std::to_string(stats.OutOfRange) + " cells with point ids outside 0.." +
    std::to_string(numberOfPoints - 1) + " (e.g. " + std::to_string(stats.BadId) +
    "): not a usable mesh.";
}

namespace
{
bool IsDuplicate(vtkUnsignedCharArray* ghosts, vtkIdType cell)
{
  return ghosts && (ghosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL);
}
} // namespace

vtkSmartPointer<vtkPolyData> AsSurface(vtkDataObject* input)
{
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    vtkUnsignedCharArray* ghosts = poly->GetCellGhostArray();
    if (!ghosts)
    {
      return poly;
    }
    // Keep the polygons and strips no other piece owns (cell ids run verts, lines, polys, strips).
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(poly->GetPoints());
    out->GetPointData()->ShallowCopy(poly->GetPointData());
    out->GetFieldData()->ShallowCopy(poly->GetFieldData());
    vtkIdType cell = poly->GetNumberOfVerts() + poly->GetNumberOfLines();
    vtkNew<vtkCellArray> polys, strips;
    for (auto pair : { std::make_pair(poly->GetPolys(), polys.Get()),
           std::make_pair(poly->GetStrips(), strips.Get()) })
    {
      if (!pair.first)
      {
        continue;
      }
      auto it = vtk::TakeSmartPointer(pair.first->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
      {
        vtkIdType npts;
        const vtkIdType* pts;
        it->GetCurrentCell(npts, pts);
        if (!IsDuplicate(ghosts, cell))
        {
          pair.second->InsertNextCell(npts, pts);
        }
      }
    }
    out->SetPolys(polys);
    out->SetStrips(strips);
    return out;
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (!grid)
  {
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (grid->GetPoints())
  {
    out->SetPoints(grid->GetPoints());
  }
  out->GetPointData()->ShallowCopy(grid->GetPointData());
  out->GetFieldData()->ShallowCopy(grid->GetFieldData());
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  vtkNew<vtkCellArray> polys, strips;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (IsDuplicate(ghosts, c))
    {
      continue;
    }
    const int type = grid->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD && type != VTK_POLYGON && type != VTK_PIXEL &&
      type != VTK_TRIANGLE_STRIP)
    {
      continue;
    }
    grid->GetCellPoints(c, ids);
    if (type == VTK_PIXEL) // pixel corners are in raster order: make them a quad's loop
    {
      const vtkIdType quad[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(3), ids->GetId(2) };
      polys->InsertNextCell(4, quad);
    }
    else
    {
      (type == VTK_TRIANGLE_STRIP ? strips.Get() : polys.Get())
        ->InsertNextCell(ids->GetNumberOfIds(), ids->GetPointer(0));
    }
  }
  out->SetPolys(polys);
  if (strips->GetNumberOfCells() > 0)
  {
    out->SetStrips(strips);
  }
  return out;
}

void AcceptSurfaces(vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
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

vtkSmartPointer<vtkPolyData> MergeCoincidentPoints(vtkPolyData* mesh, std::vector<vtkIdType>* firstCopy)
{
  const vtkIdType n = mesh ? mesh->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return nullptr;
  }
  const std::vector<double> xyz = GetPoints(mesh);
  const rv::CoincidentPoints c = rv::FindCoincidentPoints(xyz.data(), static_cast<std::size_t>(n));
  if (c.NumberOfCopies() == 0)
  {
    return nullptr;
  }
  // Cells with ids out of range or malformed cell arrays: left to the stages to report.
  TriangleStatistics stats;
  ExtractTriangles(mesh, &stats);
  if (stats.OutOfRange > 0)
  {
    return nullptr;
  }
  const vtkIdType m = static_cast<vtkIdType>(c.FirstCopy.size());
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(m);
  vtkPointData* in = mesh->GetPointData();
  vtkPointData* out = merged->GetPointData();
  out->CopyAllocate(in, m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    const vtkIdType i = static_cast<vtkIdType>(c.FirstCopy[j]);
    points->SetPoint(j, &xyz[3 * i]);
    out->CopyData(in, i, j);
  }
  merged->SetPoints(points);
  // The surface cells over the merged ids (vertices and lines, which no stage reads, are left out).
  auto remap = [&c](vtkCellArray* cells)
  {
    auto result = vtkSmartPointer<vtkCellArray>::New();
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      return result;
    }
    vtkNew<vtkIdList> ids;
    // 32-bit ids when they fit: the merged copy is held next to the input for the whole update.
    if (c.FirstCopy.size() < static_cast<std::size_t>(VTK_INT_MAX) &&
      cells->GetNumberOfConnectivityIds() < VTK_INT_MAX)
    {
      result->Use32BitStorage();
    }
    result->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
    for (vtkIdType k = 0; k < cells->GetNumberOfCells(); ++k)
    {
      cells->GetCellAtId(k, ids);
      for (vtkIdType q = 0; q < ids->GetNumberOfIds(); ++q)
      {
        const vtkIdType id = ids->GetId(q);
        ids->SetId(q, static_cast<vtkIdType>(c.Merged[static_cast<std::size_t>(id)]));
      }
      result->InsertNextCell(ids);
    }
    return result;
  };
  merged->SetPolys(remap(mesh->GetPolys()));
  merged->SetStrips(remap(mesh->GetStrips()));
  merged->GetFieldData()->ShallowCopy(mesh->GetFieldData());
  if (firstCopy)
  {
    firstCopy->assign(c.FirstCopy.begin(), c.FirstCopy.end());
  }
  return merged;
}

} // namespace vtkRidgeValleyMesh
