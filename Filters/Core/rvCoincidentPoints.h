// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): points with exactly the same coordinates, merged.
#ifndef rvCoincidentPoints_h
#define rvCoincidentPoints_h

#include <cstddef>
#include <vector>

namespace rv
{

/**
 * Points (xyz interleaved) that coincide exactly with another point. Merged[i] is the merged index
 * of point i: the merged points are the first copies in input order (FirstCopy[m] the input index of
 * merged point m), so a set without coincident points maps to itself. Coordinates compare with ==
 * (0.0 and -0.0 coincide; a point with a NaN coordinate coincides with no other).
 */
struct CoincidentPoints
{
  std::vector<std::size_t> Merged;
  std::vector<std::size_t> FirstCopy;
  std::size_t NumberOfCopies() const { return this->Merged.size() - this->FirstCopy.size(); }
};

CoincidentPoints FindCoincidentPoints(const double* points, std::size_t n);

} // namespace rv

#endif
