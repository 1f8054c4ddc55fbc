// SPDX-License-Identifier: BSD-3-Clause
// rv::TraceRidges where e is exactly 0 at vertices (a mirror plane of a symmetric mesh evaluated
// with exact derivatives): the line passes through those vertices, one point each, unbroken.
#include "rvRidgeTracing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
/// A planar grid of (2 m + 1) x (rows + 1) vertices, spacing h, x from -m h to m h, split into
/// triangles along alternating diagonals; k_max = 2, k_min = 0, t_max = x, e_max = -(x - x0): a ridge
/// along x = x0.
struct Grid
{
  int Columns = 0, Rows = 0;
  std::vector<double> Points, KMax, KMin, TMax, TMin, EMax, EMin;
  std::vector<std::int64_t> Triangles;

  Grid(int m, int rows, double h, double x0)
    : Columns(2 * m + 1)
    , Rows(rows + 1)
  {
    for (int j = 0; j < this->Rows; ++j)
    {
      for (int i = 0; i < this->Columns; ++i)
      {
        const double x = (i - m) * h, y = j * h;
        this->Points.insert(this->Points.end(), { x, y, 0.0 });
        this->KMax.push_back(2.0);
        this->KMin.push_back(0.0);
        this->TMax.insert(this->TMax.end(), { 1.0, 0.0, 0.0 });
        this->TMin.insert(this->TMin.end(), { 0.0, 1.0, 0.0 });
        this->EMax.push_back(-(x - x0));
        this->EMin.push_back(1.0); // no valley: k_min does not dominate anyway
      }
    }
    for (int j = 0; j + 1 < this->Rows; ++j)
    {
      for (int i = 0; i + 1 < this->Columns; ++i)
      {
        const std::int64_t a = j * this->Columns + i, b = a + 1, c = a + this->Columns, d = c + 1;
        if ((i + j) % 2 == 0)
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, d, a, d, c });
        }
        else
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, c, b, d, c });
        }
      }
    }
  }

  rv::RidgeLines Trace() const
  {
    rv::RidgeInput in;
    in.NumberOfPoints = this->KMax.size();
    in.Points = this->Points.data();
    in.Triangles = this->Triangles.data();
    in.NumberOfTriangles = this->Triangles.size() / 3;
    in.KMax = this->KMax.data();
    in.KMin = this->KMin.data();
    in.TMax = this->TMax.data();
    in.TMin = this->TMin.data();
    in.EMax = this->EMax.data();
    in.EMin = this->EMin.data();
    rv::RidgeParameters params;
    params.BoundaryRings = 0; // the grid's border is not the point here
    return rv::TraceRidges(in, params, rv::ExecutionContext());
  }
};

void ExpectOneRidgeAlong(const rv::RidgeLines& lines, double x0, std::size_t points, double length)
{
  ASSERT_EQ(lines.Lines.size(), 1u);
  EXPECT_EQ(lines.LineType[0], 1);
  const std::vector<std::int64_t>& line = lines.Lines[0];
  EXPECT_EQ(line.size(), points);
  double total = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const double* p = &lines.Points[3 * line[i]];
    EXPECT_NEAR(p[0], x0, 1e-12);
    if (i > 0)
    {
      const double* q = &lines.Points[3 * line[i - 1]];
      const double step = std::hypot(p[0] - q[0], p[1] - q[1]);
      EXPECT_GT(step, 0.0) << "a repeated point at " << i;
      total += step;
    }
  }
  EXPECT_NEAR(total, length, 1e-12);
}
} // namespace

TEST(ZeroAtVerticesTest, ALineThroughVerticesWhereEIsExactlyZeroIsOneLineThroughThem)
{
  const double h = 0.1;
  const Grid grid(4, 8, h, 0.0); // the column x = 0 has e = 0 exactly
  const rv::RidgeLines lines = grid.Trace();
  ExpectOneRidgeAlong(lines, 0.0, 9, 8 * h);
  // Each point is a vertex of the column, recorded as MeshEdge v v with EdgeParameter 0.
  for (std::int64_t p : lines.Lines[0])
  {
    EXPECT_EQ(lines.EdgeA[p], lines.EdgeB[p]);
    EXPECT_EQ(lines.EdgeParameter[p], 0.0);
    EXPECT_EQ(lines.EdgeA[p] % grid.Columns, 4); // the middle column
  }
}

TEST(ZeroAtVerticesTest, ALineBetweenVerticesIsUnchanged)
{
  const double h = 0.1;
  const Grid grid(4, 8, h, 0.03); // between the columns x = 0 and x = 0.1
  const rv::RidgeLines lines = grid.Trace();
  // Crossings on the 9 horizontal edges and on the 8 diagonals of that strip.
  ExpectOneRidgeAlong(lines, 0.03, 17, 8 * h);
  for (std::int64_t p : lines.Lines[0])
  {
    EXPECT_NE(lines.EdgeA[p], lines.EdgeB[p]);
  }
}

TEST(ZeroAtVerticesTest, AnEdgeWithEZeroAtBothEndsHasNoCrossing)
{
  Grid grid(4, 8, 0.1, 0.0);
  for (double& e : grid.EMax)
  {
    e = 0.0; // no sign change anywhere: zeros count as positive
  }
  EXPECT_TRUE(grid.Trace().Lines.empty());
}
