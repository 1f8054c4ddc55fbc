// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the edges of a triangle mesh and the triangles around them.
#ifndef rvMeshEdges_h
#define rvMeshEdges_h

#include "rvUninitializedAllocator.h"

#include <cstddef>
#include <cstdint>

namespace rv
{

/// Unique undirected edges of a triangle mesh, and for each triangle its three edge ids (edge q of
/// triangle t joins corners q and (q + 1) % 3). Edges are ordered by (A, B).
struct MeshEdges
{
  BigVector<std::int64_t> A, B;           ///< end points, A < B
  BigVector<std::int64_t> TriangleEdges;  ///< 3 per triangle
  BigVector<std::uint32_t> TriangleCount; ///< number of triangles per edge
};

/// The edges of triangles with vertex ids in [0, numPoints), in linear time (a counting sort). The
/// arrays are BigVectors: on huge pages, and without zero-filling what is written anyway (a 2e6-vertex
/// mesh's tables are ~400 MB, and their first touch in 4 KiB pages took most of the time).
MeshEdges BuildEdges(const std::int64_t* triangles, std::size_t numTriangles, std::size_t numPoints);

/**
 * Marks each triangle whose vertex set equals that of an earlier triangle (drop[t] = 1; the first
 * of each set stays 0) and returns how many. Linear in the triangles (a counting sort by the
 * smallest corner) when every id is in [0, numPoints); a comparison sort otherwise.
 */
std::size_t DuplicateTriangles(const std::int64_t* triangles, std::size_t numTriangles,
  std::size_t numPoints, BigVector<unsigned char>& drop);

/// The summed length of the edges, over `points` (3 doubles per point), in edge order.
double EdgeLengthSum(const MeshEdges& edges, const double* points);

} // namespace rv

#endif
