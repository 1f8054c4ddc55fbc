// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the lines kept at a strength threshold, and their display
// thickness (what vtkRidgeStrengthFilter writes).
#ifndef rvLineSelection_h
#define rvLineSelection_h

#include "rvRidgeTracing.h"

#include <cstdint>
#include <vector>

namespace rv
{

/**
 * The polylines of the connected lines with strength >= threshold, in input order, and the points
 * they use, compacted in order of first use along them.
 */
struct LineSelection
{
  std::vector<std::int64_t> Polylines; ///< input index of each kept polyline
  std::vector<std::int64_t> LineId;    ///< per kept polyline: its line, numbered 0.. in line order
  std::vector<double> Strength;        ///< per kept polyline: the strength of its whole line
  std::vector<std::int64_t> NewPoint;  ///< per input point: its index among the kept ones, or -1
  std::vector<std::int64_t> OldPoint;  ///< per kept point: its input index
  std::int64_t NumberOfLines = 0;      ///< connected lines before the threshold
  std::int64_t NumberOfKeptLines = 0;
  /// For the thickness: sum of |k| over the kept points; length and number of their segments.
  double SumAbsCurvature = 0.0;
  double SumSegmentLength = 0.0;
  std::int64_t NumberOfSegments = 0;
};
LineSelection SelectLines(const RidgeLines& lines, const LineComponents& components, double threshold);

/**
 * Display thickness of a line point of curvature k: scale * min(|k| / meanK, 4) * meanLength (0 when
 * meanK is 0), meanK the mean |k| of the kept points and meanLength their mean segment length. The
 * cap keeps the creases of CAD-like parts, where |k| is as large as the fit is tight, readable.
 */
double LineThickness(double k, double meanK, double meanLength, double scale);

} // namespace rv

#endif
