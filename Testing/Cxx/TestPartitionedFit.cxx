// The rank-local finest level of a distributed fit (rv::CSRBFPartition), without MPI: pieces of one
// point set fitted separately, their own coefficients exchanged, must evaluate the serial F.
#include "rvTestUtilities.h"

#include "rvCSRBFFit.h"
#include "rvMeshNormals.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using PartitionedFitTest = rvtest::Test;

namespace
{
struct PieceComparison
{
  double MaxValueError = 0.0;    ///< max |F_piece - F_serial| / |grad F_serial| at the own points
  double MaxGradientAngle = 0.0; ///< degrees
  std::size_t HaloPoints = 0;    ///< summed over pieces
};

/// Fits `pieces` pieces (owner of a point = slab of x it lies in) with the given halo and compares.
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
  std::vector<rv::CSRBFFitResult> fits(pieces);
  std::vector<double> coefficient(n, 0.0);
  PieceComparison out;
  for (int p = 0; p < pieces; ++p)
  {
    rv::CSRBFPartition partition;
    partition.Owner = owner.data();
    partition.Piece = p;
    partition.HaloFactor = haloFactor;
    fits[p] = rv::FitCSRBF(points.data(), normals.data(), n, rv::CSRBFFitParameters(),
      rv::ExecutionContext(), &partition);
    EXPECT_TRUE(fits[p].Success);
    const rv::CSRBFLevel& finest = fits[p].Model.Levels.back();
    for (std::size_t j = 0; j < fits[p].FinestPointIds.size(); ++j)
    {
      const std::size_t i = fits[p].FinestPointIds[j];
      if (owner[i] == p)
      {
        coefficient[i] = finest.Coefficients[j];
      }
      else
      {
        ++out.HaloPoints;
      }
    }
  }
  for (int p = 0; p < pieces; ++p)
  {
    rv::CSRBFLevel& finest = fits[p].Model.Levels.back();
    for (std::size_t j = 0; j < fits[p].FinestPointIds.size(); ++j)
    {
      finest.Coefficients[j] = coefficient[fits[p].FinestPointIds[j]];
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
      const double ga = std::sqrt(a.Gradient[0] * a.Gradient[0] + a.Gradient[1] * a.Gradient[1] + a.Gradient[2] * a.Gradient[2]);
      const double gb = std::sqrt(b.Gradient[0] * b.Gradient[0] + b.Gradient[1] * b.Gradient[1] + b.Gradient[2] * b.Gradient[2]);
      out.MaxValueError = std::max(out.MaxValueError, std::abs(a.Value - b.Value) / ga);
      const double c = (a.Gradient[0] * b.Gradient[0] + a.Gradient[1] * b.Gradient[1] + a.Gradient[2] * b.Gradient[2]) / (ga * gb);
      out.MaxGradientAngle =
        std::max(out.MaxGradientAngle, std::acos(std::min(1.0, c)) * 180.0 / M_PI);
    }
  }
  return out;
}
} // namespace

TEST_F(PartitionedFitTest, PiecesWithAHaloReproduceTheSerialFit)
{
  auto mesh = rvtest::MakeEllipsoid(1.0, 0.7, 0.5, 5); // 10,242 vertices
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(mesh);
  const std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(mesh);
  std::vector<double> normals;
  std::vector<unsigned char> valid;
  rv::ComputeAreaWeightedNormals(points.data(), points.size() / 3, triangles, normals, valid);
  const std::size_t n = points.size() / 3;
  const rv::CSRBFFitResult serial =
    rv::FitCSRBF(points.data(), normals.data(), n, rv::CSRBFFitParameters(), rv::ExecutionContext());
  ASSERT_TRUE(serial.Success);
  ASSERT_TRUE(serial.Levels.back().InputPoints);
  ASSERT_EQ(serial.FinestPointIds.size(), n);

  // The error decays with the halo; the default (3 support radii) is at the solver's tolerance.
  double previous = 1e300;
  for (double halo : { 1.0, 2.0, 3.0 })
  {
    const PieceComparison c = ComparePieces(points, normals, serial.Model, 2, halo);
    std::printf("2 pieces, halo %.0f sigma_n: max |dF|/|grad F| %.3g (diagonal %.3g), max normal "
                "angle %.3g deg, %zu halo points\n",
      halo, c.MaxValueError, serial.Cube.Diagonal(), c.MaxGradientAngle, c.HaloPoints);
    EXPECT_LT(c.MaxValueError, previous * 1.01);
    previous = c.MaxValueError;
  }
  const double defaultHalo = rv::CSRBFPartition().HaloFactor;
  for (int pieces : { 2, 3 })
  {
    const PieceComparison c = ComparePieces(points, normals, serial.Model, pieces, defaultHalo);
    EXPECT_LT(c.MaxValueError, 1e-5 * serial.Cube.Diagonal()) << pieces << " pieces";
    EXPECT_LT(c.MaxGradientAngle, 1e-3) << pieces << " pieces";
    EXPECT_GT(c.HaloPoints, 0u);
  }
}

TEST_F(PartitionedFitTest, APieceWithoutPointsHasAnEmptyFinestLevel)
{
  auto mesh = rvtest::MakeEllipsoid(1.0, 0.7, 0.5, 3);
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(mesh);
  const std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(mesh);
  std::vector<double> normals;
  std::vector<unsigned char> valid;
  rv::ComputeAreaWeightedNormals(points.data(), points.size() / 3, triangles, normals, valid);
  const std::size_t n = points.size() / 3;
  std::vector<int> owner(n, 0);
  rv::CSRBFPartition partition;
  partition.Owner = owner.data();
  partition.Piece = 1;
  const rv::CSRBFFitResult fit =
    rv::FitCSRBF(points.data(), normals.data(), n, rv::CSRBFFitParameters(), rv::ExecutionContext(),
      &partition);
  ASSERT_TRUE(fit.Success);
  EXPECT_EQ(fit.Model.Levels.back().GetNumberOfCenters(), 0u);
  EXPECT_GT(fit.Model.Levels.front().GetNumberOfCenters(), 0u);
}
