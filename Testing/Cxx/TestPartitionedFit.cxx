// SPDX-License-Identifier: BSD-3-Clause
// The rank-local finest level of a distributed fit (rv::CSRBFPartition), without MPI: pieces of one
// point set fitted separately, their own coefficients exchanged, must evaluate the serial F.
#include "rvTestUtilities.h"

#include "rvCSRBFFit.h"
#include "rvMeshNormals.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

using PartitionedFitTest = rvtest::Test;

namespace
{
struct PieceComparison
{
  double MaxValueError = 0.0;    ///< max |F_piece - F_serial| / |grad F_serial| at the own points
  double MaxGradientAngle = 0.0; ///< degrees
  std::size_t SolvedCenters = 0; ///< rows of all pieces' systems, all levels
};

/// All-gather among piece threads (what MPI does between ranks).
class ThreadAllGather
{
public:
  explicit ThreadAllGather(int n) : Contributions(n), Count(n) {}
  std::vector<double> operator()(int piece, const std::vector<double>& own)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const int generation = this->Generation;
    this->Contributions[piece] = own;
    if (++this->Arrived == this->Count)
    {
      this->Result.clear();
      for (const auto& c : this->Contributions)
      {
        this->Result.insert(this->Result.end(), c.begin(), c.end());
      }
      this->Arrived = 0;
      ++this->Generation;
      this->Condition.notify_all();
    }
    else
    {
      this->Condition.wait(lock, [&] { return generation != this->Generation; });
    }
    return this->Result;
  }

private:
  std::mutex Mutex;
  std::condition_variable Condition;
  std::vector<std::vector<double>> Contributions;
  std::vector<double> Result;
  int Count, Arrived = 0, Generation = 0;
};

/// An ellipsoid mesh's vertices and area-weighted normals.
void OrientedEllipsoid(int subdivisions, std::vector<double>& points, std::vector<double>& normals)
{
  auto mesh = rvtest::MakeEllipsoid(1.0, 0.7, 0.5, subdivisions);
  points = vtkRidgeValleyMesh::GetPoints(mesh);
  const std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(mesh);
  std::vector<unsigned char> valid;
  rv::ComputeAreaWeightedNormals(points.data(), points.size() / 3, triangles, normals, valid);
}

/// Parameters whose CG error (1e-8) lies far below the halo's effect, which the tests measure.
rv::CSRBFFitParameters TightParameters()
{
  rv::CSRBFFitParameters params;
  params.SolverTolerance = 1e-8;
  return params;
}

/// The fits of all pieces of `owner`, run concurrently (one thread per piece, as ranks would).
std::vector<rv::CSRBFFitResult> FitPieces(const std::vector<double>& points,
  const std::vector<double>& normals, const std::vector<int>& owner, int pieces, double haloFactor)
{
  std::vector<rv::CSRBFFitResult> fits(pieces);
  ThreadAllGather gather(pieces);
  std::vector<std::thread> threads;
  for (int p = 0; p < pieces; ++p)
  {
    threads.emplace_back(
      [&, p]()
      {
        rv::CSRBFPartition partition;
        partition.Owner = owner.data();
        partition.Piece = p;
        partition.NumberOfPieces = pieces;
        partition.HaloFactor = haloFactor;
        partition.AllGather = [&gather, p](const std::vector<double>& own) { return gather(p, own); };
        fits[p] = rv::FitCSRBF(points.data(), normals.data(), points.size() / 3,
          TightParameters(), rv::ExecutionContext(), &partition);
      });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  return fits;
}

/**
 * Fits `pieces` pieces concurrently (owner of a point = the slab of x it lies in) with the given halo
 * and compares each piece's own part of F with the serial fit.
 */
PieceComparison ComparePieces(const std::vector<double>& points, const std::vector<double>& normals,
  const rv::CSRBFModel& serial, int pieces, double haloFactor)
{
  const std::size_t n = points.size() / 3;
  double lo = points[0], hi = points[0];
  for (std::size_t i = 0; i < n; ++i)
  {
    lo = std::min(lo, points[3 * i]);
    hi = std::max(hi, points[3 * i]);
  }
  std::vector<int> owner(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    // Uneven slabs (cut at 0.37 and 0.71 of the width for 3 pieces) so no cut is a symmetry plane.
    const double f = (points[3 * i] - lo) / (hi - lo);
    owner[i] = pieces == 2 ? (f < 0.43 ? 0 : 1) : (f < 0.37 ? 0 : (f < 0.71 ? 1 : 2));
  }
  const std::vector<rv::CSRBFFitResult> fits = FitPieces(points, normals, owner, pieces, haloFactor);
  PieceComparison out;
  for (int p = 0; p < pieces; ++p)
  {
    EXPECT_TRUE(fits[p].Success) << fits[p].Error;
    // Every piece ends with the same complete model.
    for (int k = 0; k < fits[p].Model.GetNumberOfLevels(); ++k)
    {
      EXPECT_EQ(fits[p].Model.Levels[k].Coefficients, fits[0].Model.Levels[k].Coefficients);
      for (std::size_t j = 0; j < fits[p].CenterInPiece[k].size(); ++j)
      {
        out.SolvedCenters += fits[p].CenterInPiece[k][j];
      }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      if (owner[i] != p)
      {
        continue;
      }
      rv::Jet a, b;
      serial.EvaluateJet(&points[3 * i], 1, a);
      fits[p].Model.EvaluateJet(&points[3 * i], 1, b);
      const double ga = std::sqrt(a.Gradient[0] * a.Gradient[0] + a.Gradient[1] * a.Gradient[1] +
        a.Gradient[2] * a.Gradient[2]);
      const double gb = std::sqrt(b.Gradient[0] * b.Gradient[0] + b.Gradient[1] * b.Gradient[1] +
        b.Gradient[2] * b.Gradient[2]);
      out.MaxValueError = std::max(out.MaxValueError, std::abs(a.Value - b.Value) / ga);
      const double c = (a.Gradient[0] * b.Gradient[0] + a.Gradient[1] * b.Gradient[1] +
                         a.Gradient[2] * b.Gradient[2]) /
        (ga * gb);
      out.MaxGradientAngle =
        std::max(out.MaxGradientAngle, std::acos(std::min(1.0, c)) * 180.0 / M_PI);
    }
  }
  return out;
}
} // namespace

TEST_F(PartitionedFitTest, PiecesWithAHaloReproduceTheSerialFit)
{
  std::vector<double> points, normals;
  OrientedEllipsoid(5, points, normals); // 10,242 vertices
  const std::size_t n = points.size() / 3;
  const rv::CSRBFFitResult serial =
    rv::FitCSRBF(points.data(), normals.data(), n, TightParameters(), rv::ExecutionContext());
  ASSERT_TRUE(serial.Success);
  ASSERT_TRUE(serial.Levels.back().InputPoints);
  ASSERT_EQ(serial.FinestPointIds.size(), n);

  // The error decays with the halo; at the default (2 support radii) it is ~1e-6 of the size.
  double previous = 1e300;
  for (double halo : { 1.0, 2.0, 3.0 })
  {
    const PieceComparison c = ComparePieces(points, normals, serial.Model, 2, halo);
    std::printf("2 pieces, halo %.0f sigma_k: max |dF|/|grad F| %.3g (diagonal %.3g), max normal "
                "angle %.3g deg, %zu rows solved (serial %zu)\n",
      halo, c.MaxValueError, serial.Cube.Diagonal(), c.MaxGradientAngle, c.SolvedCenters,
      serial.Model.GetNumberOfCenters());
    EXPECT_LT(c.MaxValueError, previous * 1.01);
    previous = c.MaxValueError;
  }
  const double defaultHalo = rv::CSRBFPartition().HaloFactor;
  for (int pieces : { 2, 3 })
  {
    const PieceComparison c = ComparePieces(points, normals, serial.Model, pieces, defaultHalo);
    EXPECT_LT(c.MaxValueError, 1e-5 * serial.Cube.Diagonal()) << pieces << " pieces";
    EXPECT_LT(c.MaxGradientAngle, 1e-3) << pieces << " pieces";
    EXPECT_GT(c.SolvedCenters, serial.Model.GetNumberOfCenters()) << "no halo";
  }
}

TEST_F(PartitionedFitTest, APieceWithoutPointsSolvesNothingAndGetsTheWholeFit)
{
  std::vector<double> points, normals;
  OrientedEllipsoid(3, points, normals);
  const std::size_t n = points.size() / 3;
  // Piece 1 owns no point: it solves nothing, and still ends with piece 0's complete model.
  const std::vector<rv::CSRBFFitResult> fits =
    FitPieces(points, normals, std::vector<int>(n, 0), 2, rv::CSRBFPartition().HaloFactor);
  ASSERT_TRUE(fits[1].Success) << fits[1].Error;
  const rv::CSRBFFitResult serial =
    rv::FitCSRBF(points.data(), normals.data(), n, TightParameters(), rv::ExecutionContext());
  for (int k = 0; k < serial.Model.GetNumberOfLevels(); ++k)
  {
    std::size_t inPiece = 0;
    for (unsigned char c : fits[1].CenterInPiece[k])
    {
      inPiece += c;
    }
    EXPECT_EQ(inPiece, 0u) << "level " << k + 1;
    EXPECT_EQ(fits[1].Model.Levels[k].Coefficients, serial.Model.Levels[k].Coefficients);
  }
}
