// SPDX-License-Identifier: BSD-3-Clause
// rv::JoinLineEnds: line ends facing each other across a gap are joined; others are not.
#include "rvRidgeTracing.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace
{
using Segments = std::vector<std::pair<std::int64_t, std::int64_t>>;

/// Appends a polyline through the given points (3 doubles each) to points/segments.
void AddLine(std::vector<double>& points, Segments& segments, const std::vector<double>& xyz)
{
  const std::int64_t first = static_cast<std::int64_t>(points.size() / 3);
  points.insert(points.end(), xyz.begin(), xyz.end());
  for (std::size_t i = 1; i < xyz.size() / 3; ++i)
  {
    segments.emplace_back(first + static_cast<std::int64_t>(i) - 1, first + static_cast<std::int64_t>(i));
  }
}
} // namespace

TEST(LineJoiningTest, FacingEndsWithinTheGapAreJoinedClosestFirst)
{
  std::vector<double> points;
  Segments segments;
  AddLine(points, segments, { 0, 0, 0, 1, 0, 0 });       // ends 0, 1 (1 points along +x)
  AddLine(points, segments, { 1.5, 0.1, 0, 2.5, 0.1, 0 }); // ends 2, 3: facing 1 across 0.51
  AddLine(points, segments, { 1.8, 0, 0, 1.8, 1, 0 });   // ends 4, 5: 4 is 0.8 from 1, along y
  const std::size_t before = segments.size();
  EXPECT_EQ(rv::JoinLineEnds(points, 0.6, segments), 1u);
  ASSERT_EQ(segments.size(), before + 1);
  EXPECT_EQ(segments.back(), std::make_pair(std::int64_t(1), std::int64_t(2)));
}

TEST(LineJoiningTest, EndsBeyondTheGapOrNotFacingEachOtherStayApart)
{
  std::vector<double> points;
  Segments segments;
  AddLine(points, segments, { 0, 0, 0, 1, 0, 0 });
  AddLine(points, segments, { 1.5, 0, 0, 2.5, 0, 0 }); // 0.5 ahead of end 1
  Segments copy = segments;
  EXPECT_EQ(rv::JoinLineEnds(points, 0.49, copy), 0u); // too far
  // A line whose end lies beside the gap, perpendicular to it: end 1's direction is +x, the other
  // line arrives along -y, so the gap (+x) is 90 degrees off its direction.
  std::vector<double> side;
  Segments sideSegments;
  AddLine(side, sideSegments, { 0, 0, 0, 1, 0, 0 });
  AddLine(side, sideSegments, { 1.4, 1, 0, 1.4, 0, 0 });
  EXPECT_EQ(rv::JoinLineEnds(side, 1.0, sideSegments), 0u);
  // Both ends pointing away from each other (back to back): no join.
  std::vector<double> back;
  Segments backSegments;
  AddLine(back, backSegments, { 1, 0, 0, 0, 0, 0 });
  AddLine(back, backSegments, { 0.5, 0, 0, 1.5, 0, 0 });
  EXPECT_EQ(rv::JoinLineEnds(back, 1.0, backSegments), 0u);
  EXPECT_EQ(rv::JoinLineEnds(points, 0.0, segments), 0u); // off
}
