// SPDX-License-Identifier: BSD-3-Clause
#include "rvLineComparison.h"

#include "rvCellGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rv
{

namespace
{
struct Samples
{
  std::vector<double> Points;  ///< 3 per sample
  std::vector<double> Weights; ///< length represented by each sample
};

Samples Sample(const SegmentSet& set, double spacing)
{
  Samples s;
  for (std::size_t i = 0; i + 1 < set.Segments.size(); i += 2)
  {
    const double* a = &set.Points[3 * set.Segments[i]];
    const double* b = &set.Points[3 * set.Segments[i + 1]];
    const double len = std::sqrt(
      (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = 0; k < n; ++k)
    {
      const double t = (k + 0.5) / n;
      for (int q = 0; q < 3; ++q)
      {
        s.Points.push_back((1 - t) * a[q] + t * b[q]);
      }
      s.Weights.push_back(len / n);
    }
  }
  return s;
}

/// Distance from each sample of `query` to the nearest sample of `target` (infinity beyond `radius`).
std::vector<double> NearestDistances(const Samples& query, const Samples& target, double radius)
{
  const std::size_t nq = query.Weights.size(), nt = target.Weights.size();
  std::vector<double> d(nq, std::numeric_limits<double>::infinity());
  if (nt == 0)
  {
    return d;
  }
  CellGrid grid;
  const std::vector<double> sorted = grid.BuildSorted(target.Points.data(), nt, radius);
  for (std::size_t i = 0; i < nq; ++i)
  {
    const double* x = &query.Points[3 * i];
    double best = radius * radius;
    bool found = false;
    grid.ForEachNearbyPoint(sorted, x,
      [&](std::size_t, double d2)
      {
        if (d2 <= best)
        {
          best = d2;
          found = true;
        }
      });
    if (found)
    {
      d[i] = std::sqrt(best);
    }
  }
  return d;
}
} // namespace

double SegmentSet::Length() const
{
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < this->Segments.size(); i += 2)
  {
    const double* a = &this->Points[3 * this->Segments[i]];
    const double* b = &this->Points[3 * this->Segments[i + 1]];
    total += std::sqrt(
      (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return total;
}

LineComparison CompareLines(const SegmentSet& detected, const SegmentSet& reference, double tolerance)
{
  LineComparison c;
  // Tolerance / 8, but at most MaximumSamples per set: a tolerance tiny against the lines' length
  // (1e-9 of it: 8e9 samples) would exhaust the memory.
  const double longest = std::max(detected.Length(), reference.Length());
  const double spacing =
    std::max(tolerance / 8.0, longest / static_cast<double>(MaximumComparisonSamples));
  const Samples det = Sample(detected, spacing);
  const Samples ref = Sample(reference, spacing);
  const std::vector<double> dDet = NearestDistances(det, ref, tolerance);
  const std::vector<double> dRef = NearestDistances(ref, det, tolerance);
  double matched = 0.0, matchedDistance = 0.0;
  for (std::size_t i = 0; i < dDet.size(); ++i)
  {
    c.DetectedLength += det.Weights[i];
    if (dDet[i] <= tolerance)
    {
      matched += det.Weights[i];
      matchedDistance += det.Weights[i] * dDet[i];
    }
  }
  double recalled = 0.0;
  for (std::size_t i = 0; i < dRef.size(); ++i)
  {
    c.ReferenceLength += ref.Weights[i];
    if (dRef[i] <= tolerance)
    {
      recalled += ref.Weights[i];
    }
  }
  c.Precision = c.DetectedLength > 0.0 ? matched / c.DetectedLength : (c.ReferenceLength > 0 ? 0.0 : 1.0);
  c.Recall = c.ReferenceLength > 0.0 ? recalled / c.ReferenceLength : 1.0;
  c.MeanDistance = matched > 0.0 ? matchedDistance / matched : 0.0;
  return c;
}

} // namespace rv
