// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): bounding cube and octree clustering of oriented points.
#ifndef rvPointHierarchy_h
#define rvPointHierarchy_h

#include "rvExecution.h"
#include "rvUninitializedAllocator.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/// The axis-aligned cube the octree subdivides: centred on the points' bounding box, edge = its
/// largest extent. Depth d has cells of edge Edge / 2^d.
struct BoundingCube
{
  double Origin[3] = { 0.0, 0.0, 0.0 }; ///< lower corner
  double Edge = 0.0;

  double CellSize(int depth) const;
  /// Length of the main diagonal, sqrt(3) Edge.
  double Diagonal() const;
};

/// Points (xyz interleaved) with unit normals, in a fixed order.
struct OrientedPoints
{
  std::vector<double> Points;
  std::vector<double> Normals;
  std::size_t Size() const { return this->Points.size() / 3; }
};

/// How PointOctree::PlaceOnQuadrics places the centres (see there).
struct ClusterOptions
{
  double FitRadius = 0.0;            ///< in cell edges; 0: the input point nearest the centroid
  /// Less total weight within reach keeps the nearest point: the weights average 1/3 over a disc
  /// of radius R, so 4 is about 12 points.
  double MinimumFitWeight = 4.0;
};

/// One clustered level: the centres with their normals, in Morton order of their cells.
struct ClusteredLevel
{
  OrientedPoints Centers;
  /// Per centre: the cell's input point nearest its centroid (the centre itself unless Fitted).
  std::vector<std::size_t> NearestPoint;
  /// Per centre: 1 if placed on the fitted quadric, 0 if it is NearestPoint.
  std::vector<unsigned char> Fitted;
  /// Per centre: the centroid of the cell's points (3 per centre).
  std::vector<double> Centroids;
  std::size_t Dropped = 0; ///< cells left out for cancelling normals
};

/**
 * The octree over a point set, stored as the points' Morton codes at depth MaxDepth in sorted order:
 * the cells of any coarser depth d are contiguous runs of equal (code >> 3 (MaxDepth - d)), so every
 * level of the hierarchy is one linear pass and its cells come out in Morton order.
 */
class PointOctree
{
public:
  static constexpr int MaxDepth = 21;

  PointOctree(const double* points, std::size_t n, const BoundingCube& cube);

  /// Point indices in Morton order (spatially coherent: neighbouring entries are close in space).
  const BigVector<std::uint32_t>& GetMortonOrder() const { return this->Order; }

  /// Number of non-empty cells at depth d (1..MaxDepth).
  std::size_t CountOccupiedCells(int depth) const;

  /**
   * One centre per non-empty cell of depth d: the cell's input point nearest to the centroid of its
   * points, with the normalised sum of the cell's normals (PlaceOnQuadrics may then move it onto the
   * local surface). A cell whose normals nearly cancel (|sum| < 0.1 count, e.g. the two sheets of a
   * thin plate) has no reliable orientation and is left out (counted in Dropped). The positions are
   * the octree's own; `normals` are those of its points, in input order.
   */
  ClusteredLevel Cluster(const double* normals, int depth) const;

  /**
   * Moves the centres of a level from Cluster(..., depth) onto the local surface of the octree's
   * points, with
   * FitRadius r > 0 (in cell edges w of depth d): the points within R = r w of the cell's centroid c
   * are written in the frame (u, v, n) of the normal sum n, and the height field
   * z = a + b x + c y + d x^2 + e x y + f y^2 (x, y, z the coordinates of p - c along u, v, n) is
   * fitted by weighted least squares, weights (1 - |p - c|^2 / R^2)^2. The centre becomes c + a n, the
   * quadric's point above the centroid, and its normal the quadric's normal there, (n - b u - c v)
   * normalised. This removes both defects of the other two choices: the centroid of a curved patch
   * lies inside it by ~w^2 kappa / 8, and the nearest input point is off the centroid by a
   * pseudo-random tangential and (with noisy input) normal offset; both show up as noise in the third
   * derivatives of the fit. A cell whose points within R weigh less than
   * `MinimumFitWeight` in total (about 12 points), an ill-conditioned fit (collinear points), a fitted
   * point more than R / 2 from the centroid or a normal turned by more than 60 degrees from n keeps
   * the nearest input point and the normal sum (Fitted 0). Where more than ~4,096 points are in
   * reach (coarse levels), every k-th point in Morton order is used, about 4,096 of them. Centres
   * are independent: the loop runs through ctx, with the same result for any number of threads.
   */
  void PlaceOnQuadrics(int depth, const ClusterOptions& options,
    ClusteredLevel& level, const ExecutionContext& ctx = ExecutionContext()) const;

private:
  // (BigVectors: huge pages, see rvUninitializedAllocator.h)
  BigVector<std::uint64_t> Codes;       ///< sorted Morton codes
  BigVector<std::uint32_t> Order;       ///< point index of each sorted code
  BigVector<double> SortedPoints;       ///< the points in that order (3 per point)
  BoundingCube Cube;
};

/// The cube for a point set; Edge == 0 when all points coincide (or n == 0).
BoundingCube ComputeBoundingCube(const double* points, std::size_t n);

/**
 * Sampling spacing of a point set sampled from a surface: s such that the surface carries one point per
 * s^2 of area, estimated at a deterministic subsample of at most `maxSamples` points (every
 * (n / maxSamples)-th) from the number c of points within `radius` (a disc of area pi r^2 on the
 * surface): s = r sqrt(pi / c); the median over the samples. Counting neighbours in a disc, unlike
 * nearest-neighbour distances, is insensitive to the very short edges of marching-cubes meshes.
 * Samples with fewer than three neighbours are ignored; returns 0 when none has enough.
 */
double EstimatePointSpacing(
  const double* points, std::size_t n, double radius, std::size_t maxSamples = 20000);

} // namespace rv

#endif
