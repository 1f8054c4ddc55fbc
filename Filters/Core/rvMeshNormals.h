// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): vertex normals of a triangle mesh.
#ifndef rvMeshNormals_h
#define rvMeshNormals_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/**
 * Vertex normals as the normalised sum of the incident triangles' normals weighted by triangle area
 * (the sum of the un-normalised cross products (b - a) x (c - a), which are 2 area n_T). The winding of
 * the triangles sets the orientation (counter-clockwise seen from outside gives outward normals).
 * Vertices with no incident triangle of non-zero area get a zero normal; `valid` marks the others.
 */
void ComputeAreaWeightedNormals(const double* points, std::size_t numPoints,
  const std::vector<std::int64_t>& triangles, std::vector<double>& normals,
  std::vector<unsigned char>& valid);

/**
 * The un-normalised sums of ComputeAreaWeightedNormals (3 per point). Sums over several pieces of one
 * mesh add up to the whole mesh's sums, which is how a partitioned mesh gets the same normals at the
 * points its pieces share.
 */
void AccumulateAreaWeightedNormals(const double* points, std::size_t numPoints,
  const std::vector<std::int64_t>& triangles, std::vector<double>& sums);

/// Normalises 3-vectors in place; zero or non-finite ones become 0 with valid = 0.
void NormalizeNormals(std::vector<double>& normals, std::vector<unsigned char>& valid);

/**
 * Sum over the points of the cosine between the normal and the direction from the points' centroid
 * (points at the centroid count 0): near +n for outward normals of a closed, roughly star-shaped
 * surface, near -n for inward ones.
 */
double OutwardNormalSum(const double* points, const double* normals, std::size_t n);

/**
 * Makes the orientation of a triangle list consistent across its manifold edges (each interior edge
 * traversed once in each direction), in place. Breadth-first over each edge-connected component, each
 * triangle is flipped to agree with the one it was reached from; then each component keeps the
 * orientation that most of its triangles had (so a deliberately reversed mesh stays reversed).
 * Non-manifold edges (3+ triangles) do not propagate. Returns the number of triangles flipped.
 */
std::size_t OrientConsistently(std::vector<std::int64_t>& triangles);

} // namespace rv

#endif
