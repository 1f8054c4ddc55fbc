// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyMesh.h
 * @brief (private) triangle lists and point coordinates from a vtkPolyData, shared by the filters.
 */
#ifndef vtkRidgeValleyMesh_h
#define vtkRidgeValleyMesh_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataObject;
class vtkInformation;
class vtkPolyData;

namespace vtkRidgeValleyMesh
{
/// What ExtractTriangles found besides triangles.
struct TriangleStatistics
{
  vtkIdType Triangles = 0;      ///< from polys
  vtkIdType Triangulated = 0;   ///< triangles made from quads and polygons (fan triangulation)
  vtkIdType FromStrips = 0;     ///< triangles made from triangle strips
  vtkIdType Degenerate = 0;     ///< dropped: a repeated vertex id
  vtkIdType Duplicates = 0;     ///< dropped: the same three vertices as an earlier triangle
  vtkIdType OutOfRange = 0;     ///< triangles with a point id < 0 or >= the number of points
  std::int64_t BadId = 0;       ///< the first such id (with OutOfRange > 0)
  bool Malformed = false;       ///< the polygon or strip offsets are not a valid cell array (OutOfRange = 1)
  vtkIdType IgnoredCells = 0;   ///< vertices and lines (no surface)
};

/**
 * The triangles of a polydata, three point ids each: triangles as they are, quads and polygons
 * fan-triangulated from their first vertex, triangle strips decomposed with alternating winding so
 * that all triangles keep the strip's orientation. Triangles with a repeated vertex id are dropped, and
 * so are triangles on the same three vertices as an earlier one (in either orientation): a repeated
 * triangle would make its edges non-manifold, and the lines of a mesh are those of its distinct
 * triangles. A point id outside [0, number of points), or offsets that are not a valid cell array
 * (not starting at 0, decreasing, not ending at the connectivity's size), make the mesh unusable: the
 * result is then empty and stats (if given) says why (OutOfRange, BadId, Malformed).
 */
std::vector<std::int64_t> ExtractTriangles(vtkPolyData* mesh, TriangleStatistics* stats = nullptr);

/// The error text for a mesh whose cells ExtractTriangles found unusable (stats.OutOfRange > 0),
/// naming the count, the valid range and the first bad id (or the malformed cell array).
std::string DescribeOutOfRange(const TriangleStatistics& stats, vtkIdType numberOfPoints);

/**
 * The input as a surface vtkPolyData: a vtkPolyData as it is, or, for a vtkUnstructuredGrid (what
 * ParaView's RedistributeDataSet produces), its 2D cells (triangles, quads, pixels, polygons, strips)
 * over the same points and point data. Cells marked as duplicates in a ghost array (another piece
 * owns them) are left out. nullptr for any other type or no input.
 */
vtkSmartPointer<vtkPolyData> AsSurface(vtkDataObject* input);

/// Input port information accepting what AsSurface converts (vtkPolyData, vtkUnstructuredGrid).
void AcceptSurfaces(vtkInformation* info);

/**
 * The mesh with its exactly coincident points merged (rv::FindCoincidentPoints): the first copy of
 * each point in input order with its point data, the polygons and strips over the merged ids, the
 * field data; no vertex or line cells, no cell data. firstCopy (if given) receives the input id of
 * each merged point. nullptr when no two points coincide or the cells are unusable (ids out of
 * range, malformed: ExtractTriangles says so).
 */
vtkSmartPointer<vtkPolyData> MergeCoincidentPoints(
  vtkPolyData* mesh, std::vector<vtkIdType>* firstCopy = nullptr);

/// The points as doubles, xyz interleaved.
std::vector<double> GetPoints(vtkPolyData* mesh);
} // namespace vtkRidgeValleyMesh

#endif
