// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): how well one set of lines matches another.
#ifndef rvLineComparison_h
#define rvLineComparison_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/// Line segments: points (3 per point) and pairs of point ids.
struct SegmentSet
{
  std::vector<double> Points;
  std::vector<std::int64_t> Segments; ///< 2 per segment

  double Length() const;
};

struct LineComparison
{
  double Precision = 0.0;       ///< fraction of detected length within Tolerance of the reference
  double Recall = 0.0;          ///< fraction of reference length within Tolerance of the detection
  double MeanDistance = 0.0;    ///< mean distance of matched detected length to the reference
  double DetectedLength = 0.0;
  double ReferenceLength = 0.0;
};

/// The most samples CompareLines takes of a set (about that many; at least one per segment).
constexpr std::size_t MaximumComparisonSamples = 2000000;

/**
 * Compares detected lines with reference lines. Both are sampled every Tolerance / 8 along their
 * segments (or, for a tolerance below 8 / MaximumComparisonSamples of the longer set's length, every
 * length / MaximumComparisonSamples); a sample is matched when a sample of the other set lies within
 * Tolerance (so distances are resolved to Tolerance / 16, or half the spacing). Precision and recall are length-weighted; empty sets give 1 for the
 * fraction that has nothing to match and 0 for the other.
 */
LineComparison CompareLines(const SegmentSet& detected, const SegmentSet& reference, double tolerance);

} // namespace rv

#endif
