#include "rvMeshNormals.h"

#include <cmath>

namespace rv
{

void ComputeAreaWeightedNormals(const double* points, std::size_t numPoints,
  const std::vector<std::int64_t>& triangles, std::vector<double>& normals,
  std::vector<unsigned char>& valid)
{
  normals.assign(3 * numPoints, 0.0);
  valid.assign(numPoints, 0);
  const std::size_t numTriangles = triangles.size() / 3;
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const std::int64_t id[3] = { triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
    const double* a = points + 3 * id[0];
    const double* b = points + 3 * id[1];
    const double* c = points + 3 * id[2];
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    if (!std::isfinite(n[0] + n[1] + n[2]))
    {
      continue;
    }
    for (std::int64_t v : id)
    {
      for (int q = 0; q < 3; ++q)
      {
        normals[3 * v + q] += n[q];
      }
    }
  }
  for (std::size_t p = 0; p < numPoints; ++p)
  {
    double* n = &normals[3 * p];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0.0 && std::isfinite(len))
    {
      n[0] /= len;
      n[1] /= len;
      n[2] /= len;
      valid[p] = 1;
    }
    else
    {
      n[0] = n[1] = n[2] = 0.0;
    }
  }
}

} // namespace rv
