// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the multi-level CS-RBF fit of oriented points.
#ifndef rvCSRBFFit_h
#define rvCSRBFFit_h

#include "rvCSRBFModel.h"
#include "rvExecution.h"
#include "rvPointHierarchy.h"
#include "rvPrincipalExtents.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rv
{

/**
 * Parameters of the fit (Ohtake, Belyaev & Seidel 2004, Section 2; Ohtake et al., SMI 2003).
 *
 * Levels k = 1..n use the octree of the points' bounding cube (edge a) at depth k, cells of edge
 * h_k = a / 2^k, built in the points' principal frame (ComputePrincipalFrame): a rigid motion of the
 * input moves the clustering, the cube and so F with it. Level k's support radius is sigma_k = SupportFactor * sqrt(3) * h_k, i.e. SupportFactor
 * cell diagonals. The finest level n is the input points themselves, with support radius
 * FinestSupportFactor * s, s the measured point spacing (EstimatePointSpacing), at most 0.9 sigma_{n-1};
 * n is the smallest depth at
 * which at least FinestLevelOccupancy * N cells are occupied (the depth whose cells match the point
 * spacing), capped at MaximumLevel; when the cap applies, every level including the last is a
 * clustering and the input is never interpolated directly.
 *
 * Local linear approximations: a level k blends the tangent planes of its centres (the partition-of-
 * unity part of O_k, see CSRBFLevel) only if its octree cells are at least MinimumBlendCellSize point
 * spacings wide, and the AlwaysBlendingLevels coarsest levels always do; the finer levels are value
 * corrections, O_k = sum_i lambda_i phi_i. The blend is what gives F its gradient, and the coarse
 * levels give it; on the fine levels the blend of tangent planes of a curved surface carries a bias
 * that depends on how the points happen to be spaced (a tangent plane at c_i is off the surface by
 * about k |x - c_i|^2 / 2 at x), and those levels' coefficients cannot remove its ripple between the
 * points: the third derivatives, hence e, then err by more than e itself on round shapes.
 */
struct CSRBFFitParameters
{
  double SupportFactor = 4.0;
  double FinestSupportFactor = 6.0;
  double Regularization = 0.1;
  int MaximumLevel = 20;
  double FinestLevelOccupancy = 0.5;
  double SolverTolerance = 1e-4;
  int MaximumIterations = 2000;
  double BaseValue = 1.0;
  /// Cluster centres placed on a local quadric fitted within this many cell edges of the cell's
  /// centroid (PointOctree::PlaceOnQuadrics); 0: the input point nearest the centroid.
  double RepresentativeFitRadius = 0.0;
  /// Levels with octree cells narrower than this many point spacings blend no linear approximations.
  double MinimumBlendCellSize = 4.0;
};

/// The coarsest levels, which always blend their linear approximations (they carry F's gradient).
constexpr int AlwaysBlendingLevels = 3;

/// Whether level k (0-based) of a fit with these parameters blends its linear approximations.
bool BlendsLinearApproximations(
  const CSRBFFitParameters& params, const BoundingCube& cube, int k, double spacing);

/**
 * A piece of a partitioned point set (a distributed fit). Every piece holds all points and builds the
 * same hierarchy; each level's system is solved by every piece only for its own centres (a centre
 * belongs to the piece owning its input point) and those in a halo around them: the centres within
 * HaloFactor * sigma_k of one of the piece's points. AllGather then gives every piece every piece's own
 * coefficients, so all pieces continue with the same complete level (its right-hand sides and the next
 * level's need it). The CS-RBF system is local (compact support, regularised), so cutting the halo's
 * outer rim perturbs the own coefficients by an amount that decays fast with HaloFactor (measured in
 * TestPartitionedFit: max |dF|/|grad F| 1.2e-5, 7.5e-7, 1.1e-7 of a unit-size ellipsoid for 1, 2, 3).
 */
struct CSRBFPartition
{
  const int* Owner = nullptr; ///< per input point, the piece that owns it
  int Piece = 0;              ///< this piece
  int NumberOfPieces = 1;
  double HaloFactor = 2.0;    ///< halo width in support radii of the level
  /// Collective over all pieces: the concatenation, in piece order, of every piece's `own`.
  std::function<std::vector<double>(const std::vector<double>& own)> AllGather;
};

struct CSRBFLevelReport
{
  int Level = 0;                    ///< 1-based, coarse to fine
  bool InputPoints = false;         ///< this level's centres are the input points
  std::size_t NumberOfCenters = 0;
  std::size_t SolvedCenters = 0;    ///< rows of this piece's system (all centres unless partitioned)
  std::size_t DroppedCenters = 0;   ///< cells left out for cancelling normals
  std::size_t NumberOfNonZeros = 0; ///< stored ones of Phi + rho I (not those below half a code step)
  double SupportRadius = 0.0;       ///< in input units
  int Iterations = 0;
  double RelativeResidual = 0.0;
  bool Converged = false;
  double Seconds = 0.0;             ///< assembly and solve
  double AssemblySeconds = 0.0;     ///< of which the matrix and the right-hand side -F_{k-1} - Q_k
  std::size_t MatrixBytes = 0;
};

struct CSRBFFitResult
{
  bool Success = false;
  bool Aborted = false;
  std::string Error;
  CSRBFModel Model;
  PrincipalFrame Frame; ///< the frame the octree was built in (rvPrincipalExtents.h)
  BoundingCube Cube;    ///< the octree's cube, in Frame's coordinates
  double PointSpacing = 0.0; ///< median nearest-neighbour distance of the input points
  /// The levels the points need (ChooseFinestDepth); more than Levels.size() when MaximumLevel capped
  /// the fit, whose finest cells are then wider than the point spacing.
  int RequiredLevels = 0;
  std::vector<CSRBFLevelReport> Levels;
  double Seconds = 0.0;
  /// When the finest level is the input points: the input point of each of its centres (model order).
  std::vector<std::size_t> FinestPointIds;
  /// Partitioned fits: per level and centre (model order), the owning piece, and whether the centre
  /// is in this piece's system (own or halo; what the piece needs to evaluate F near its points).
  std::vector<std::vector<int>> CenterOwner;
  std::vector<std::vector<unsigned char>> CenterInPiece;
};

/**
 * Fits F = 1 + sum_k O_k to n points with unit normals (xyz interleaved), bottom-up: level k's
 * coefficients solve
 *
 *   (Phi_k + rho I) lambda = -F_{k-1}(c_j) - Q_k(c_j),   (Phi_k)_ji = psi(|c_j - c_i| / sigma_k)
 *
 * with Q_k the partition-of-unity blend of the level's local linear approximations (CSRBFLevel), by
 * CG preconditioned by the row sums (DiagonalPreconditioner::RowSums), so that
 * F_k(c_j) = -rho lambda_j ~ 0 at the level's centres. Points and normals must be finite and the
 * normals unit length and consistently oriented (outwards); the caller validates input (the VTK
 * filter does). Work runs through ctx (threads, progress, abort).
 */
CSRBFFitResult FitCSRBF(const double* points, const double* normals, std::size_t n,
  const CSRBFFitParameters& params, const ExecutionContext& ctx, const CSRBFPartition* partition = nullptr);

/// The centres (n, xyz interleaved) owned by `piece` or within `halo` of one of its points (`own`,
/// xyz interleaved), ascending.
std::vector<std::size_t> SelectPieceCenters(const ExecutionContext& ctx, const double* centers,
  std::size_t n, const int* owner, int piece, const std::vector<double>& own, double halo);

/// The finest depth the rule of CSRBFFitParameters picks for this octree and point count (uncapped).
int ChooseFinestDepth(const PointOctree& tree, std::size_t n, double occupancy);

} // namespace rv

#endif
