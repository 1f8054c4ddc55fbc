// SPDX-License-Identifier: BSD-3-Clause
#include "rvLineSelection.h"

#include <algorithm>
#include <cmath>

namespace rv
{

LineSelection SelectLines(const RidgeLines& lines, const LineComponents& components, double threshold)
{
  LineSelection s;
  s.NumberOfLines = static_cast<std::int64_t>(components.Strength.size());
  std::vector<std::int64_t> newLineId(components.Strength.size(), -1);
  for (std::size_t c = 0; c < components.Strength.size(); ++c)
  {
    if (components.Strength[c] >= threshold)
    {
      newLineId[c] = s.NumberOfKeptLines++;
    }
  }
  const std::size_t np = lines.NumberOfPoints();
  s.NewPoint.assign(np, -1);
  std::int64_t numNew = 0;
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    const std::int64_t c = components.ComponentOfPolyline[l];
    if (c < 0 || newLineId[c] < 0)
    {
      continue;
    }
    const std::vector<std::int64_t>& line = lines.Lines[l];
    for (std::size_t q = 0; q < line.size(); ++q)
    {
      const std::int64_t p = line[q];
      if (s.NewPoint[p] < 0)
      {
        s.NewPoint[p] = numNew++;
      }
      if (q > 0)
      {
        const double* a = &lines.Points[3 * line[q - 1]];
        const double* b = &lines.Points[3 * p];
        s.SumSegmentLength += std::sqrt(
          (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        ++s.NumberOfSegments;
      }
    }
    s.Polylines.push_back(static_cast<std::int64_t>(l));
    s.Strength.push_back(components.Strength[c]);
    s.LineId.push_back(newLineId[c]);
  }
  s.OldPoint.assign(static_cast<std::size_t>(numNew), -1);
  for (std::size_t p = 0; p < np; ++p)
  {
    if (s.NewPoint[p] >= 0)
    {
      s.OldPoint[s.NewPoint[p]] = static_cast<std::int64_t>(p);
      s.SumAbsCurvature += std::abs(lines.Curvature[p]);
    }
  }
  return s;
}

double LineThickness(double k, double meanK, double meanLength, double scale)
{
  constexpr double maximumRatio = 4.0;
  return meanK > 0.0 ? scale * std::min(std::abs(k) / meanK, maximumRatio) * meanLength : 0.0;
}

} // namespace rv
