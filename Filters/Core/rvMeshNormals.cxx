#include "rvMeshNormals.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rv
{

void AccumulateAreaWeightedNormals(const double* points, std::size_t numPoints,
  const std::vector<std::int64_t>& triangles, std::vector<double>& sums)
{
  sums.assign(3 * numPoints, 0.0);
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
        sums[3 * v + q] += n[q];
      }
    }
  }
}

void NormalizeNormals(std::vector<double>& normals, std::vector<unsigned char>& valid)
{
  const std::size_t numPoints = normals.size() / 3;
  valid.assign(numPoints, 0);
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

void ComputeAreaWeightedNormals(const double* points, std::size_t numPoints,
  const std::vector<std::int64_t>& triangles, std::vector<double>& normals,
  std::vector<unsigned char>& valid)
{
  AccumulateAreaWeightedNormals(points, numPoints, triangles, normals);
  NormalizeNormals(normals, valid);
}

std::size_t OrientConsistently(std::vector<std::int64_t>& triangles)
{
  const std::size_t nt = triangles.size() / 3;
  // Half-edges (a, b) of every triangle, sorted by undirected edge to find neighbours.
  struct HalfEdge
  {
    std::int64_t Lo, Hi;
    std::size_t Triangle;
    bool Forward; // traversed Lo -> Hi
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
  {
    for (int q = 0; q < 3; ++q)
    {
      const std::int64_t a = triangles[3 * t + q], b = triangles[3 * t + (q + 1) % 3];
      half.push_back({ std::min(a, b), std::max(a, b), t, a < b });
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y)
    { return x.Lo != y.Lo ? x.Lo < y.Lo : (x.Hi != y.Hi ? x.Hi < y.Hi : x.Triangle < y.Triangle); });
  // Manifold neighbours: (triangle, neighbour, same direction on the shared edge?).
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(nt);
  for (std::size_t i = 0; i < half.size();)
  {
    std::size_t j = i + 1;
    while (j < half.size() && half[j].Lo == half[i].Lo && half[j].Hi == half[i].Hi)
    {
      ++j;
    }
    if (j - i == 2)
    {
      const bool same = half[i].Forward == half[i + 1].Forward; // inconsistent pair
      neighbours[half[i].Triangle].push_back({ half[i + 1].Triangle, same });
      neighbours[half[i + 1].Triangle].push_back({ half[i].Triangle, same });
    }
    i = j;
  }
  std::vector<signed char> flip(nt, -1); // -1 unvisited, 0 keep, 1 flip
  std::size_t flipped = 0;
  std::vector<std::size_t> component, queue;
  for (std::size_t seed = 0; seed < nt; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    component.clear();
    queue.assign(1, seed);
    flip[seed] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::size_t t = queue[head];
      component.push_back(t);
      for (const auto& nb : neighbours[t])
      {
        if (flip[nb.first] < 0)
        {
          flip[nb.first] = static_cast<signed char>(flip[t] ^ (nb.second ? 1 : 0));
          queue.push_back(nb.first);
        }
      }
    }
    std::size_t toFlip = 0;
    for (std::size_t t : component)
    {
      toFlip += flip[t] ? 1 : 0;
    }
    // Invert the whole component's choice when that flips fewer triangles: the majority orientation
    // wins, so a deliberately reversed mesh stays reversed (which swaps ridges and valleys).
    const bool invert = 2 * toFlip > component.size();
    for (std::size_t t : component)
    {
      if ((flip[t] != 0) != invert)
      {
        std::swap(triangles[3 * t + 1], triangles[3 * t + 2]);
        ++flipped;
      }
    }
  }
  return flipped;
}

} // namespace rv
