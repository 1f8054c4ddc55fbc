#include "rvPointHierarchy.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(PointHierarchyTest, ClustersAreCentroidsWithNormalisedNormalSums)
{
  // Two points in one depth-1 octant, one in another, one pair with cancelling normals.
  const double pts[] = { 0.1, 0.1, 0.1, 0.3, 0.2, 0.1, 3.9, 3.9, 3.9, 0.1, 3.9, 0.1, 0.2, 3.8, 0.1,
    4.0, 0.0, 0.0 };
  const double nrm[] = { 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 1, 0, 0 };
  const rv::BoundingCube cube = rv::ComputeBoundingCube(pts, 6);
  const rv::PointOctree tree(pts, 6, cube);
  EXPECT_EQ(tree.CountOccupiedCells(1), 4u);
  std::size_t dropped = 0;
  const rv::OrientedPoints level1 = tree.Cluster(pts, nrm, 1, &dropped);
  EXPECT_EQ(dropped, 1u); // the cancelling pair
  ASSERT_EQ(level1.Size(), 3u);
  // Morton order: octant (0,0,0) first.
  EXPECT_DOUBLE_EQ(level1.Points[0], 0.2);
  EXPECT_DOUBLE_EQ(level1.Points[1], 0.15);
  EXPECT_NEAR(level1.Normals[0], 1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(level1.Normals[2], 1 / std::sqrt(2.0), 1e-15);
  // Deep enough, every point is its own cell.
  EXPECT_EQ(tree.CountOccupiedCells(10), 6u);
}
