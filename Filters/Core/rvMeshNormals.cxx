// SPDX-License-Identifier: BSD-3-Clause
#include "rvMeshNormals.h"

#include "rvMeshEdges.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace
{
/// The corner after `slot` in its triangle (slot 3 t + q is corner q of triangle t).
std::int64_t NextCorner(const std::vector<std::int64_t>& triangles, std::size_t slot)
{
  return triangles[slot - slot % 3 + (slot % 3 + 1) % 3];
}

/**
 * True when no directed edge a -> b (a != b) occurs in two triangles: then every edge shared by two
 * triangles is traversed once in each direction, the consistency OrientConsistently checks, and
 * nothing needs its edge tables. False (undecided, the full check follows) for a repeated directed
 * edge (an inconsistent or non-manifold mesh), a degenerate edge, or ids beyond 32 bits. The
 * directed edges bucketed by their first vertex, 4 bytes each: 56 MB at 4e6 triangles where the
 * edge tables take ~550 MB (their first touch cost 0.8 s there).
 */
bool NoRepeatedDirectedEdge(const std::vector<std::int64_t>& triangles, std::int64_t maxId)
{
  const std::size_t m = triangles.size() - triangles.size() % 3;
  if (maxId >= std::numeric_limits<std::int32_t>::max() ||
    m >= std::numeric_limits<std::uint32_t>::max())
  {
    return false;
  }
  auto next = [&triangles](std::size_t slot) { return NextCorner(triangles, slot); };
  const std::size_t n = static_cast<std::size_t>(maxId + 1);
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::size_t slot = 0; slot < m; ++slot)
  {
    if (triangles[slot] < 0 || triangles[slot] == next(slot))
    {
      return false;
    }
    ++start[static_cast<std::size_t>(triangles[slot]) + 1];
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  BigVector<std::int32_t> target(m);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t slot = 0; slot < m; ++slot)
    {
      target[fill[static_cast<std::size_t>(triangles[slot])]++] = static_cast<std::int32_t>(next(slot));
    }
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    std::int32_t* begin = target.data() + start[v];
    std::int32_t* end = target.data() + start[v + 1];
    if (end - begin > 32)
    {
      std::sort(begin, end);
      if (std::adjacent_find(begin, end) != end)
      {
        return false;
      }
      continue;
    }
    for (std::int32_t* a = begin; a < end; ++a) // a vertex's fan: about 6 edges
    {
      for (std::int32_t* b = a + 1; b < end; ++b)
      {
        if (*a == *b)
        {
          return false;
        }
      }
    }
  }
  return true;
}
} // namespace

std::size_t OrientConsistently(std::vector<std::int64_t>& triangles)
{
  const std::size_t nt = triangles.size() / 3;
  std::int64_t maxId = -1;
  for (std::int64_t v : triangles)
  {
    maxId = std::max(maxId, v);
  }
  if (NoRepeatedDirectedEdge(triangles, maxId))
  {
    return 0; // consistent (the check below would find it so, after building the edge tables)
  }
  const MeshEdges edges =
    BuildEdges(triangles.data(), nt, static_cast<std::size_t>(maxId + 1));
  const std::size_t ne = edges.A.size();
  auto forward = [&triangles](std::size_t slot)
  { return triangles[slot] < NextCorner(triangles, slot); };
  // The usual case first, with one byte per edge: every manifold edge traversed once in each
  // direction means every manifold pair agrees, and the walk below would keep every triangle.
  // (The tables of the walk, 200 MB at 4e6 triangles, took most of this function's 1.5 s there.)
  {
    BigVector<unsigned char> forwardCount(ne, 0);
    for (std::size_t slot = 0; slot < 3 * nt; ++slot)
    {
      forwardCount[edges.TriangleEdges[slot]] += forward(slot) ? 1 : 0;
    }
    bool consistent = true;
    for (std::size_t e = 0; e < ne && consistent; ++e)
    {
      consistent = edges.TriangleCount[e] != 2 || forwardCount[e] == 1;
    }
    if (consistent)
    {
      return 0;
    }
  }
  // The two triangle corners (slots 3 t + q) of every manifold edge.
  BigVector<std::int64_t> slotsOfEdge(2 * ne, -1); // (huge pages: see BuildEdges)
  for (std::size_t slot = 0; slot < 3 * nt; ++slot)
  {
    const std::int64_t e = edges.TriangleEdges[slot];
    if (edges.TriangleCount[e] == 2)
    {
      slotsOfEdge[2 * e + (slotsOfEdge[2 * e] < 0 ? 0 : 1)] = static_cast<std::int64_t>(slot);
    }
  }
  // Manifold neighbour across each corner edge (-1: none), and whether both triangles traverse the
  // shared edge in the same direction (an inconsistent pair).
  BigVector<std::int64_t> neighbour(3 * nt, -1);
  BigVector<unsigned char> sameDirection(3 * nt, 0);
  for (std::size_t e = 0; e < ne; ++e)
  {
    const std::int64_t s0 = slotsOfEdge[2 * e], s1 = slotsOfEdge[2 * e + 1];
    if (s0 < 0 || s1 < 0)
    {
      continue;
    }
    const bool same = forward(s0) == forward(s1);
    neighbour[s0] = s1 / 3;
    neighbour[s1] = s0 / 3;
    sameDirection[s0] = sameDirection[s1] = same ? 1 : 0;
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
      for (std::size_t slot = 3 * t; slot < 3 * t + 3; ++slot)
      {
        const std::int64_t nb = neighbour[slot];
        if (nb >= 0 && flip[nb] < 0)
        {
          flip[nb] = static_cast<signed char>(flip[t] ^ sameDirection[slot]);
          queue.push_back(static_cast<std::size_t>(nb));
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

double OutwardNormalSum(const double* points, const double* normals, std::size_t n)
{
  double c[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      c[a] += points[3 * i + a] / static_cast<double>(n);
    }
  }
  double outward = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double d[3], len = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      d[a] = points[3 * i + a] - c[a];
      len += d[a] * d[a];
    }
    len = std::sqrt(len);
    if (len > 0.0)
    {
      outward += (d[0] * normals[3 * i] + d[1] * normals[3 * i + 1] + d[2] * normals[3 * i + 2]) / len;
    }
  }
  return outward;
}

} // namespace rv
