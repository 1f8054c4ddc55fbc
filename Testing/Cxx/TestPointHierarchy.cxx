#include "rvPointHierarchy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

TEST(PointHierarchyTest, BoundingCubeIsCentredOnTheBox)
{
  const double pts[] = { 0, 0, 0, 4, 1, 2 };
  const rv::BoundingCube cube = rv::ComputeBoundingCube(pts, 2);
  EXPECT_DOUBLE_EQ(cube.Edge, 4.0);
  EXPECT_DOUBLE_EQ(cube.Origin[0], 0.0);
  EXPECT_DOUBLE_EQ(cube.Origin[1], -1.5);
  EXPECT_DOUBLE_EQ(cube.Origin[2], -1.0);
  EXPECT_DOUBLE_EQ(cube.CellSize(3), 0.5);
  const double same[] = { 1, 1, 1, 1, 1, 1 };
  EXPECT_EQ(rv::ComputeBoundingCube(same, 2).Edge, 0.0);
}

TEST(PointHierarchyTest, RepresentativesAreInputPointsNearestTheCentroidWithNormalSums)
{
  // Three points in one depth-1 octant, one in another, one pair with cancelling normals.
  const double pts[] = { 0.1, 0.1, 0.1, 0.3, 0.2, 0.1, 0.22, 0.16, 0.1, 3.9, 3.9, 3.9, 0.1, 3.9, 0.1,
    0.2, 3.8, 0.1, 4.0, 0.0, 0.0 };
  const double nrm[] = { 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, -1, 1, 0, 0 };
  const rv::BoundingCube cube = rv::ComputeBoundingCube(pts, 7);
  const rv::PointOctree tree(pts, 7, cube);
  EXPECT_EQ(tree.CountOccupiedCells(1), 4u);
  std::size_t dropped = 0;
  const rv::OrientedPoints level1 = tree.Cluster(pts, nrm, 1, &dropped);
  EXPECT_EQ(dropped, 1u); // the cancelling pair
  ASSERT_EQ(level1.Size(), 3u);
  // Morton order: octant (0,0,0) first; its centroid (0.2067, 0.1533, 0.1) is nearest (0.22, 0.16, 0.1).
  EXPECT_EQ(level1.Points[0], 0.22);
  EXPECT_EQ(level1.Points[1], 0.16);
  EXPECT_EQ(level1.Points[2], 0.1);
  // Normal: normalised sum (1, 0, 2) / sqrt(5).
  EXPECT_NEAR(level1.Normals[0], 1 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(level1.Normals[2], 2 / std::sqrt(5.0), 1e-15);
  // Deep enough, every point is its own cell.
  EXPECT_EQ(tree.CountOccupiedCells(10), 7u);
}

TEST(PointHierarchyTest, SpacingOfAUniformGridIsItsPitch)
{
  // A planar grid of pitch 0.1: one point per 0.01 of area.
  std::vector<double> pts;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j)
    {
      pts.push_back(0.1 * i);
      pts.push_back(0.1 * j);
      pts.push_back(0.0);
    }
  const double s = rv::EstimatePointSpacing(pts.data(), pts.size() / 3, 0.55);
  EXPECT_NEAR(s, 0.1, 0.005);
}
