// RidgeValley numerical core (no VTK): bounding cube and octree clustering of oriented points.
#ifndef rvPointHierarchy_h
#define rvPointHierarchy_h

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
  const std::vector<std::uint32_t>& GetMortonOrder() const { return this->Order; }

  /// Number of non-empty cells at depth d (1..MaxDepth).
  std::size_t CountOccupiedCells(int depth) const;

  /**
   * One representative per non-empty cell of depth d: the cell's input point nearest to the centroid of
   * its points (a point on the surface: the centroid of a curved patch lies inside it by ~h^2 kappa / 8,
   * a pseudo-random offset from cell to cell that every finer level would have to undo, which shows up
   * as noise in third derivatives), with the normalised sum of the cell's normals. A cell whose normals nearly cancel (|sum| < 0.1 count, e.g. the
   * two sheets of a thin plate) has no reliable orientation and is left out; `dropped` counts them.
   * `representatives`, if given, receives the input point index of each representative.
   */
  OrientedPoints Cluster(const double* points, const double* normals, int depth,
    std::size_t* dropped = nullptr, std::vector<std::size_t>* representatives = nullptr) const;

private:
  std::vector<std::uint64_t> Codes;     ///< sorted Morton codes
  std::vector<std::uint32_t> Order;     ///< point index of each sorted code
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
