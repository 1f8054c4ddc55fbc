// SPDX-License-Identifier: BSD-3-Clause
#include "rvCSRBFFit.h"

#include "rvLevelSums.h"
#include "rvSparseSolver.h"
#include "rvWendland.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>

namespace rv
{

namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/**
 * Assembles Phi + rho I for one level (its centres are already in the model, sorted by bucket) and the
 * right-hand side -F_{k-1}(c_j) - Q_k(c_j), Q_k the level's partition-of-unity blend of the g_i
 * (see CSRBFLevel). Only the strict upper triangle is stored (QuantizedSymmetricMatrix), built in one
 * pass: rows are independent, so threads fill disjoint blocks of rows.
 */
void AssembleLevel(const ExecutionContext& ctx, const CSRBFModel& model, int k, double rho,
  const std::vector<std::size_t>* rows, const double* previousSums, QuantizedSymmetricMatrix& A,
  std::vector<double>& rhs)
{
  const CSRBFLevel& level = model.Levels[k];
  const std::size_t n = rows ? rows->size() : level.GetNumberOfCenters();
  // A subset system (a piece of a partitioned fit): rows and columns are the subset's centres; the
  // blend Q_k still runs over all centres of the level.
  std::vector<std::int64_t> column;
  if (rows)
  {
    column.assign(level.GetNumberOfCenters(), -1);
    for (std::size_t s = 0; s < n; ++s)
    {
      column[(*rows)[s]] = static_cast<std::int64_t>(s);
    }
  }
  auto centerOfRow = [rows](std::size_t s) { return rows ? (*rows)[s] : s; };
  auto columnOf = [rows, &column](std::size_t i)
  { return rows ? column[i] : static_cast<std::int64_t>(i); };
  const double sigma = level.SupportRadius;
  // Entries beyond s = 0.901 of the support are stored as exact zeros (phi there is below the fixed
  // point's half step, QuantizedSymmetricMatrix::ZeroCodeBound): left out, the products are the same
  // but ~19 % of the entries and their memory traffic go. The blend below still uses the whole
  // support.
  const double stored =
    WendlandC4::RadiusBelowValue(QuantizedSymmetricMatrix::ZeroCodeBound(1.0)) * sigma;
  const double stored2 = stored * stored;
  const double gs = model.GradientScale;
  const double* c = level.Centers.data();

  // One pass: each row's kernel values with its blend, in one vectorised pass over the candidates
  // (AccumulateLevelRow). The rows of a whole level are its centres: the entries after the row are
  // exactly the stored ones. A subset keeps those whose column follows the row.
  rhs.assign(n, 0.0);
  A.Assemble(ctx, n, 1.0, // off-diagonal entries phi(r) lie in [0, phi(0)] = [0, 1]
    [&](std::size_t s0, std::size_t s1, QuantizedSymmetricMatrix::RowWriter& row)
    {
      std::vector<std::size_t> index;
      std::vector<double> phi;
      for (std::size_t s = s0; s < s1; ++s)
      {
        row.BeginRow(s);
        const std::size_t j = centerOfRow(s);
        const double* x = c + 3 * j;
        LevelSums sums;
        const std::size_t found =
          AccumulateLevelRow(level, gs, x, rows ? 0 : s + 1, stored2, index, phi, sums);
        for (std::size_t e = 0; e < found; ++e)
        {
          // Candidates come in ascending centre order and columnOf is monotone: ascending columns.
          const std::int64_t col = columnOf(index[e]);
          if (col > static_cast<std::int64_t>(s)) // (a whole level's are all after the row)
          {
            row.Add(static_cast<std::size_t>(col), phi[e]);
          }
        }
        // F_{k-1}: levels 1..k-1 only (this level's coefficients are still zero, but its g_i are not).
        // (previousSums[j]: the same sum of levels 1..k-1, kept up to date by the caller)
        const double previous = k == 0 ? model.BaseValue
                                       : (previousSums ? previousSums[j] + model.BaseValue
                                                       : model.FitValue(x, k));
        // g_i(c_j) = s n_i . (c_j - c_i), blended with partition-of-unity weights
        rhs[s] = -previous - sums.V[0] / (sums.V[1] + model.BlendFloor);
      }
    });
  std::fill(A.Diagonal.begin(), A.Diagonal.end(), 1.0 + rho);
}
} // namespace

bool BlendsLinearApproximations(
  const CSRBFFitParameters& params, const BoundingCube& cube, int k, double spacing)
{
  return k < AlwaysBlendingLevels || !(spacing > 0.0) ||
    cube.CellSize(k + 1) >= params.MinimumBlendCellSize * spacing;
}

int ChooseFinestDepth(const PointOctree& tree, std::size_t n, double occupancy)
{
  const double target = occupancy * static_cast<double>(n);
  for (int depth = 1; depth < PointOctree::MaxDepth; ++depth)
  {
    if (static_cast<double>(tree.CountOccupiedCells(depth)) >= target)
    {
      return depth;
    }
  }
  return PointOctree::MaxDepth;
}

std::vector<std::size_t> SelectPieceCenters(const ExecutionContext& ctx, const double* centers,
  std::size_t n, const int* owner, int piece, const std::vector<double>& own, double halo)
{
  std::vector<std::size_t> selected;
  if (own.empty())
  {
    return selected;
  }
  CellGrid grid;
  const std::vector<double> sorted = grid.BuildSorted(own.data(), own.size() / 3, halo);
  const double halo2 = halo * halo;
  std::vector<unsigned char> near(n, 0);
  ctx.For(0, n, 1024, [&](std::size_t i0, std::size_t i1)
  {
    for (std::size_t i = i0; i < i1; ++i)
    {
      if (owner[i] == piece)
      {
        near[i] = 1;
        continue;
      }
      const double* x = centers + 3 * i;
      bool found = false;
      grid.ForEachNearbyRange(x,
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t j = b; j < e && !found; ++j)
          {
            const double d0 = x[0] - sorted[3 * j], d1 = x[1] - sorted[3 * j + 1],
                         d2 = x[2] - sorted[3 * j + 2];
            found = d0 * d0 + d1 * d1 + d2 * d2 <= halo2;
          }
        });
      near[i] = found ? 1 : 0;
    }
  });
  for (std::size_t i = 0; i < n; ++i)
  {
    if (near[i])
    {
      selected.push_back(i);
    }
  }
  return selected;
}

CSRBFFitResult FitCSRBF(const double* points, const double* normals, std::size_t n,
  const CSRBFFitParameters& params, const ExecutionContext& ctx, const CSRBFPartition* partition)
{
  const auto t0 = Clock::now();
  CSRBFFitResult result;
  if (n == 0)
  {
    result.Error = "no points to fit";
    return result;
  }
  // The octree is built in the points' principal frame (rvPrincipalExtents.h): the clustering, the
  // cube and with them every level's support radius turn with the input.
  result.Frame = ComputePrincipalFrame(points, n);
  std::vector<double> framePoints, frameNormals;
  const double* treePoints = points;
  const double* treeNormals = normals;
  if (!result.Frame.Identity)
  {
    framePoints.resize(3 * n);
    frameNormals.resize(3 * n);
    result.Frame.ToFrame(points, n, framePoints.data());
    result.Frame.RotateToFrame(normals, n, frameNormals.data());
    treePoints = framePoints.data();
    treeNormals = frameNormals.data();
  }
  result.Cube = ComputeBoundingCube(treePoints, n);
  if (!(result.Cube.Edge > 0.0) || !std::isfinite(result.Cube.Edge))
  {
    result.Error = "the points do not span a bounding box (all coincide or are not finite)";
    return result;
  }
  const BoundingCube& cube = result.Cube;
  CSRBFModel& model = result.Model;
  model.BaseValue = params.BaseValue;
  // Normalised frame of the paper: cube edge 20, diagonal d = 20 sqrt(3).
  model.GradientScale = 20.0 / cube.Edge;

  const PointOctree tree(treePoints, n, cube);
  framePoints = std::vector<double>(); // the octree keeps its own (sorted) copy
  treePoints = nullptr;
  const int autoDepth = ChooseFinestDepth(tree, n, params.FinestLevelOccupancy);
  const int maxLevel = params.MaximumLevel < 1 ? 1 : params.MaximumLevel;
  const bool capped = autoDepth > maxLevel;
  result.RequiredLevels = autoDepth;
  const int numLevels = capped ? maxLevel : autoDepth;

  // The clustered levels and the point spacing are independent passes over the points: one task
  // each (serially 1.3 + 0.7 s at 2e6 vertices; every level's pass costs about the same).
  std::vector<OrientedPoints> levels(numLevels);
  std::vector<std::size_t> dropped(numLevels, 0);
  std::vector<std::vector<std::size_t>> representatives(numLevels); // input point of each centre
  std::vector<std::vector<unsigned char>> fitted(numLevels); // centres placed on a local quadric
  std::vector<ClusteredLevel> clustered(numLevels);
  const int numClustered = capped ? numLevels : numLevels - 1;
  ctx.For(0, static_cast<std::size_t>(numClustered) + 1, 1,
    [&](std::size_t t0, std::size_t t1)
    {
      for (std::size_t t = t0; t < t1; ++t)
      {
        const int k = static_cast<int>(t);
        if (k == numClustered)
        {
          result.PointSpacing = EstimatePointSpacing(points, n, 4.0 * cube.CellSize(autoDepth));
        }
        else
        {
          clustered[k] = tree.Cluster(treeNormals, k + 1);
        }
      }
    });
  frameNormals = std::vector<double>(); // Cluster was their last reader
  treeNormals = nullptr;
  // The centres onto local quadrics: a pass per level over its centres, each through ctx.
  ClusterOptions clusterOptions;
  clusterOptions.FitRadius = params.RepresentativeFitRadius;
  for (int k = 0; k < numClustered; ++k)
  {
    tree.PlaceOnQuadrics(k + 1, clusterOptions, clustered[k], ctx);
    levels[k] = std::move(clustered[k].Centers);
    if (!result.Frame.Identity)
    {
      // Back to the input's coordinates, in which F is fitted and evaluated.
      std::vector<double> frameCenters = std::move(levels[k].Points);
      std::vector<double> frameCenterNormals = std::move(levels[k].Normals);
      levels[k].Points.resize(frameCenters.size());
      levels[k].Normals.resize(frameCenterNormals.size());
      result.Frame.FromFrame(frameCenters.data(), frameCenters.size() / 3, levels[k].Points.data());
      result.Frame.RotateFromFrame(
        frameCenterNormals.data(), frameCenterNormals.size() / 3, levels[k].Normals.data());
    }
    representatives[k] = std::move(clustered[k].NearestPoint);
    fitted[k] = std::move(clustered[k].Fitted);
    dropped[k] = clustered[k].Dropped;
    clustered[k] = ClusteredLevel();
  }
  // Progress: each level's share is proportional to its number of centres (its cost).
  double totalWork = 0.0;
  for (int k = 0; k < numClustered; ++k)
  {
    totalWork += static_cast<double>(levels[k].Size());
  }
  // The input level's support radius (see CSRBFFitParameters).
  double inputSupport = 0.0;
  if (!capped)
  {
    const int k = numLevels - 1;
    inputSupport = params.SupportFactor * std::sqrt(3.0) * cube.CellSize(k + 1);
    if (result.PointSpacing > 0.0)
    {
      // The finest level follows the measured sampling density, not its octree cell (which can be up
      // to twice the spacing or half of it); it stays below the next coarser level's support.
      const double coarser =
        k > 0 ? params.SupportFactor * std::sqrt(3.0) * cube.CellSize(k) : inputSupport;
      inputSupport = std::min(params.FinestSupportFactor * result.PointSpacing, 0.9 * coarser);
    }
    totalWork += static_cast<double>(n); // its centres: the input points themselves
  }
  const bool partitioned = partition && partition->Owner && partition->AllGather;
  // Serial fits keep sum_{l<k} O_l at every input point, adding each level once it is solved: every
  // level's centres are input points, so the right-hand sides need no evaluation of the coarser
  // levels (bitwise the same sums as FitValue, added in the same order). A piece of a
  // partitioned fit evaluates instead, at its rows only.
  std::vector<double> sumAtPoint(partitioned ? 0 : n, 0.0);
  std::vector<double> ownPoints; // a piece's points: it needs every level near them
  for (std::size_t i = 0; partitioned && i < n; ++i)
  {
    if (partition->Owner[i] == partition->Piece)
    {
      ownPoints.insert(ownPoints.end(), points + 3 * i, points + 3 * i + 3);
    }
  }

  double doneWork = 0.0;
  for (int k = 0; k < numLevels; ++k)
  {
    const auto tLevel = Clock::now();
    CSRBFLevelReport report;
    report.Level = k + 1;
    report.InputPoints = (k == numLevels - 1) && !capped;
    report.DroppedCenters = dropped[k];
    report.SupportRadius = params.SupportFactor * std::sqrt(3.0) * cube.CellSize(k + 1);
    if (report.InputPoints)
    {
      report.SupportRadius = inputSupport;
    }
    const BigVector<std::size_t> order = report.InputPoints
      ? model.AddLevel(report.SupportRadius, points, normals, n)
      : model.AddLevel(report.SupportRadius, levels[k].Points, levels[k].Normals);
    if (report.InputPoints)
    {
      result.FinestPointIds.assign(order.begin(), order.end());
    }
    if (!BlendsLinearApproximations(params, cube, k, result.PointSpacing))
    {
      // A value correction only: no local linear approximations (see CSRBFFitParameters).
      std::fill(model.Levels[k].Normals.begin(), model.Levels[k].Normals.end(), 0.0);
    }
    levels[k] = OrientedPoints(); // the model holds the (sorted) copy now
    report.NumberOfCenters = model.Levels[k].GetNumberOfCenters();

    // A piece solves for its own centres and their halo only.
    std::vector<std::size_t> rows;
    std::vector<int> owner;
    if (partitioned)
    {
      owner.resize(order.size());
      for (std::size_t j = 0; j < order.size(); ++j)
      {
        owner[j] = partition->Owner[report.InputPoints ? order[j] : representatives[k][order[j]]];
      }
      rows = SelectPieceCenters(ctx, model.Levels[k].Centers.data(), order.size(), owner.data(),
        partition->Piece, ownPoints, partition->HaloFactor * report.SupportRadius);
      std::vector<unsigned char> inPiece(order.size(), 0);
      for (std::size_t j : rows)
      {
        inPiece[j] = 1;
      }
      result.CenterOwner.push_back(owner);
      result.CenterInPiece.push_back(std::move(inPiece));
    }
    std::vector<double> previousAtCenter;
    if (!partitioned && k > 0)
    {
      // A centre on an input point takes that point's running sum; a centre placed on a local
      // quadric is evaluated (levels 1..k-1 in the running sums' order, so the same bits as if it
      // were an input point).
      previousAtCenter.resize(order.size());
      const std::vector<unsigned char>& moved = fitted[k];
      const double* centers = model.Levels[k].Centers.data();
      ctx.For(0, order.size(), 256,
        [&](std::size_t j0, std::size_t j1)
        {
          for (std::size_t j = j0; j < j1; ++j)
          {
            const std::size_t i = order[j];
            if (moved.empty() || !moved[i])
            {
              previousAtCenter[j] = sumAtPoint[report.InputPoints ? i : representatives[k][i]];
              continue;
            }
            double sum = 0.0;
            for (int l = 0; l < k; ++l)
            {
              sum += model.FitLevelValue(l, centers + 3 * j);
            }
            previousAtCenter[j] = sum;
          }
        });
    }
    representatives[k].clear();
    representatives[k].shrink_to_fit();
    fitted[k].clear();
    fitted[k].shrink_to_fit();
    report.SolvedCenters = partitioned ? rows.size() : report.NumberOfCenters;

    QuantizedSymmetricMatrix A;
    std::vector<double> rhs;
    const auto tAssemble = Clock::now();
    try
    {
      AssembleLevel(ctx, model, k, params.Regularization, partitioned ? &rows : nullptr,
        previousAtCenter.empty() ? nullptr : previousAtCenter.data(), A, rhs);
    }
    catch (const std::bad_alloc&)
    {
      throw; // out of memory: the caller's to report (vtkRidgeValleyGuard)
    }
    catch (const std::exception& e)
    {
      // Rows come in ascending candidate order, so this is an internal error, reported, not thrown.
      result.Error = "internal error assembling level " + std::to_string(k + 1) + ": " + e.what();
      return result;
    }
    previousAtCenter = std::vector<double>();
    report.AssemblySeconds = SecondsSince(tAssemble);
    report.NumberOfNonZeros = A.GetNumberOfNonZeros();
    report.MatrixBytes = A.GetMemorySize();
    if (ctx.Aborted())
    {
      result.Aborted = true;
      return result;
    }
    // The solve reports its progress within this level's share of the whole fit.
    ExecutionContext levelCtx = ctx;
    const double share = static_cast<double>(report.NumberOfCenters) / totalWork;
    levelCtx.Progress = [&ctx, doneWork, share, totalWork](double f)
    { ctx.ReportProgress(doneWork / totalWork + share * std::min(1.0, std::max(0.0, f))); };
    std::vector<double> solution;
    if (partitioned)
    {
      solution.resize(rows.size());
    }
    double* x = partitioned ? solution.data() : model.Levels[k].Coefficients.data();
    const ConjugateGradientReport cg = SolveDiagonalPCG(levelCtx, A, rhs.data(), x,
      params.SolverTolerance, params.MaximumIterations, DiagonalPreconditioner::RowSums);
    if (cg.Aborted)
    {
      result.Aborted = true;
      return result;
    }
    if (partitioned)
    {
      // Every piece's own coefficients, in ascending centre order per piece, make the complete level.
      std::vector<double> own;
      for (std::size_t s = 0; s < rows.size(); ++s)
      {
        if (owner[rows[s]] == partition->Piece)
        {
          own.push_back(solution[s]);
        }
      }
      const std::vector<double> all = partition->AllGather(own);
      std::vector<std::size_t> next(partition->NumberOfPieces, 0);
      for (int o : owner)
      {
        ++next[o];
      }
      std::size_t offset = 0;
      for (std::size_t& c : next)
      {
        const std::size_t count = c;
        c = offset;
        offset += count;
      }
      if (offset != all.size())
      {
        result.Error = "the pieces of the partitioned fit disagree on the centres of level " +
          std::to_string(k + 1);
        return result;
      }
      BigVector<double>& coefficients = model.Levels[k].Coefficients;
      for (std::size_t j = 0; j < owner.size(); ++j)
      {
        coefficients[j] = all[next[owner[j]]++];
      }
    }
    if (!partitioned && k + 1 < numLevels)
    {
      ctx.For(0, n, 256,
        [&](std::size_t i0, std::size_t i1)
        {
          for (std::size_t i = i0; i < i1; ++i)
          {
            sumAtPoint[i] += model.FitLevelValue(k, points + 3 * i);
          }
        });
    }
    report.Iterations = cg.Iterations;
    report.RelativeResidual = cg.RelativeResidual;
    report.Converged = cg.Converged;
    report.Seconds = SecondsSince(tLevel);
    result.Levels.push_back(report);
    doneWork += static_cast<double>(report.NumberOfCenters);
    ctx.ReportProgress(doneWork / totalWork);
  }
  result.Success = true;
  result.Seconds = SecondsSince(t0);
  return result;
}

} // namespace rv
