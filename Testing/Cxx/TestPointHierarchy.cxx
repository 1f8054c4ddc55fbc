// SPDX-License-Identifier: BSD-3-Clause
#include "rvPointHierarchy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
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
  const rv::ClusteredLevel clustered = tree.Cluster(nrm, 1);
  const rv::OrientedPoints& level1 = clustered.Centers;
  EXPECT_EQ(clustered.Dropped, 1u); // the cancelling pair
  EXPECT_EQ(clustered.NearestPoint, (std::vector<std::size_t>{ 2, 6, 3 }));
  EXPECT_EQ(clustered.Fitted, (std::vector<unsigned char>{ 0, 0, 0 }));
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

namespace
{
/// n points on the unit sphere (a Fibonacci spiral) with outward normals, radii perturbed by N(0, sigma).
void SampleSphere(std::size_t n, double sigma, std::vector<double>& pts, std::vector<double>& nrm)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, sigma);
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * static_cast<double>(i);
    const double d[3] = { r * std::cos(phi), r * std::sin(phi), z };
    const double radius = 1.0 + (sigma > 0.0 ? noise(rng) : 0.0);
    for (int a = 0; a < 3; ++a)
    {
      pts.push_back(radius * d[a]);
      nrm.push_back(d[a]);
    }
  }
}

struct CentreErrors
{
  double MaxRadial = 0.0, RmsRadial = 0.0, MaxNormalAngle = 0.0;
  std::size_t Fitted = 0, Total = 0;
};

CentreErrors MeasureCentres(const rv::ClusteredLevel& level)
{
  CentreErrors e;
  const rv::OrientedPoints& c = level.Centers;
  e.Total = c.Size();
  for (std::size_t i = 0; i < c.Size(); ++i)
  {
    const double* x = &c.Points[3 * i];
    const double* n = &c.Normals[3 * i];
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    e.MaxRadial = std::max(e.MaxRadial, std::abs(r - 1.0));
    e.RmsRadial += (r - 1.0) * (r - 1.0);
    const double cosine = (x[0] * n[0] + x[1] * n[1] + x[2] * n[2]) / r;
    e.MaxNormalAngle = std::max(e.MaxNormalAngle, std::acos(std::min(1.0, cosine)));
    e.Fitted += level.Fitted[i];
  }
  e.RmsRadial = std::sqrt(e.RmsRadial / static_cast<double>(std::max<std::size_t>(1, e.Total)));
  return e;
}

/// A sampled unit sphere's octree with the errors of its depth-4 centres, nearest input points and
/// on quadrics of 1.5 cell edges.
struct SphereCentres
{
  std::vector<double> Points, Normals;
  rv::BoundingCube Cube;
  rv::ClusterOptions Fit;
  CentreErrors Nearest, Quadric;
  explicit SphereCentres(double sigma)
  {
    SampleSphere(60000, sigma, this->Points, this->Normals);
    this->Cube = rv::ComputeBoundingCube(this->Points.data(), this->Points.size() / 3);
    this->Fit.FitRadius = 1.5;
    const rv::PointOctree tree = this->Tree();
    const rv::ClusteredLevel level = tree.Cluster(this->Normals.data(), 4);
    rv::ClusteredLevel placed = level;
    tree.PlaceOnQuadrics(4, this->Fit, placed);
    this->Nearest = MeasureCentres(level);
    this->Quadric = MeasureCentres(placed);
  }
  rv::PointOctree Tree() const { return rv::PointOctree(this->Points.data(), this->Points.size() / 3, this->Cube); }
};
} // namespace

TEST(PointHierarchyTest, QuadricCentresLieOnTheSurfaceWithItsNormals)
{
  // 60,000 points on the unit sphere; depth 4 cells (edge 0.125) hold ~30 points each.
  const SphereCentres sphere(0.0);
  const CentreErrors& nearest = sphere.Nearest;
  const CentreErrors& quadric = sphere.Quadric;
  std::cout << "sphere, depth 4, " << quadric.Total << " cells: nearest point max |r - 1| " << nearest.MaxRadial
            << ", normal " << nearest.MaxNormalAngle << " rad; quadric " << quadric.MaxRadial << ", "
            << quadric.MaxNormalAngle << " rad\n";
  EXPECT_EQ(nearest.Fitted, 0u);
  EXPECT_EQ(quadric.Total, nearest.Total);
  EXPECT_EQ(quadric.Fitted, quadric.Total); // every cell has enough points in reach
  // Exact points of the sphere with averaged normals (angles up to half a cell) ...
  EXPECT_LT(nearest.MaxRadial, 1e-12);
  EXPECT_GT(nearest.MaxNormalAngle, 0.01);
  // ... against points within the quadric's O(R^4) of it, with its normals.
  EXPECT_LT(quadric.MaxRadial, 3e-5); // measured 1.0e-5
  EXPECT_LT(quadric.MaxNormalAngle, 1e-6); // measured 6e-8
}

TEST(PointHierarchyTest, QuadricCentresAverageOutNoise)
{
  // Radial noise sigma = 0.005: the nearest input point carries all of it, the quadric through
  // ~100 points in reach a fraction.
  const SphereCentres sphere(0.005);
  const CentreErrors& nearest = sphere.Nearest;
  const CentreErrors& quadric = sphere.Quadric;
  std::cout << "noisy sphere, depth 4: rms |r - 1| nearest point " << nearest.RmsRadial << ", quadric "
            << quadric.RmsRadial << "\n";
  EXPECT_NEAR(nearest.RmsRadial, 0.005, 0.001);
  EXPECT_LT(quadric.RmsRadial, 0.2 * nearest.RmsRadial); // measured 0.12
  // Too few points in reach (depth 7: ~0.5 per cell) keep the nearest point.
  const rv::PointOctree tree = sphere.Tree();
  rv::ClusteredLevel fine = tree.Cluster(sphere.Normals.data(), 7);
  tree.PlaceOnQuadrics(7, sphere.Fit, fine);
  const CentreErrors fineErrors = MeasureCentres(fine);
  std::cout << "depth 7: " << fineErrors.Fitted << " of " << fineErrors.Total << " fitted\n";
  EXPECT_LT(fineErrors.Fitted, fineErrors.Total / 10);
  for (std::size_t i = 0; i < fine.Centers.Size(); ++i)
  {
    if (!fine.Fitted[i])
    {
      const std::size_t p = fine.NearestPoint[i];
      ASSERT_EQ(fine.Centers.Points[3 * i], sphere.Points[3 * p]);
      ASSERT_EQ(fine.Centers.Points[3 * i + 2], sphere.Points[3 * p + 2]);
    }
  }
}

