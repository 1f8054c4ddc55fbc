// SPDX-License-Identifier: BSD-3-Clause
#include "rvMeshEdges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace rv
{

MeshEdges BuildEdges(const std::int64_t* tris, std::size_t numTriangles, std::size_t numPoints)
{
  MeshEdges t;
  const std::size_t m = 3 * numTriangles;
  // Counting sort of the triangle corner edges by their smaller end point, then each (short) bucket by
  // (larger end point, slot): the order of a full sort by (a, b, slot), in linear time.
  BigVector<std::size_t> start(numPoints + 1, 0);
  for (std::size_t j = 0; j < m; ++j)
  {
    const std::int64_t a = tris[j], b = tris[j - j % 3 + (j % 3 + 1) % 3];
    ++start[std::min(a, b) + 1];
  }
  for (std::size_t v = 0; v < numPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  struct Record
  {
    std::int64_t B;
    std::size_t Slot;
  };
  BigVector<Record> records(m);
  {
    BigVector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t j = 0; j < m; ++j) // slots ascend within each bucket
    {
      const std::int64_t a = tris[j], b = tris[j - j % 3 + (j % 3 + 1) % 3];
      records[next[std::min(a, b)]++] = { std::max(a, b), j };
    }
  }
  // Every slot is in exactly one record, so every TriangleEdges entry is written below; at most m edges.
  t.TriangleEdges.resize(m);
  t.A.resize(m);
  t.B.resize(m);
  t.TriangleCount.resize(m);
  std::size_t numEdges = 0;
  for (std::size_t v = 0; v < numPoints; ++v)
  {
    Record* begin = records.data() + start[v];
    Record* end = records.data() + start[v + 1];
    // Buckets hold a vertex's edges to larger ids (about 3 on a closed mesh): insertion sort, stable,
    // without the buffer std::stable_sort allocates per call.
    for (Record* r = begin + 1; r < end; ++r)
    {
      const Record key = *r;
      Record* q = r;
      while (q > begin && (q - 1)->B > key.B)
      {
        *q = *(q - 1);
        --q;
      }
      *q = key;
    }
    for (Record* r = begin; r != end; ++r)
    {
      if (r == begin || r->B != (r - 1)->B)
      {
        t.A[numEdges] = static_cast<std::int64_t>(v);
        t.B[numEdges] = r->B;
        t.TriangleCount[numEdges] = 0;
        ++numEdges;
      }
      t.TriangleEdges[r->Slot] = static_cast<std::int64_t>(numEdges - 1);
      ++t.TriangleCount[numEdges - 1];
    }
  }
  t.A.resize(numEdges); // shrinking: no reallocation; the untouched tail never had pages
  t.B.resize(numEdges);
  t.TriangleCount.resize(numEdges);
  return t;
}

std::size_t DuplicateTriangles(const std::int64_t* tris, std::size_t count, std::size_t numPoints,
  BigVector<unsigned char>& drop)
{
  drop.assign(count, 0);
  using Key = std::array<std::int64_t, 3>;
  auto sortedCorners = [tris](std::size_t t)
  {
    Key k{ tris[3 * t], tris[3 * t + 1], tris[3 * t + 2] };
    std::sort(k.begin(), k.end());
    return k;
  };
  const bool inRange = std::all_of(tris, tris + 3 * count,
    [numPoints](std::int64_t v) { return v >= 0 && static_cast<std::uint64_t>(v) < numPoints; });
  std::size_t dropped = 0;
  if (!inRange)
  {
    std::vector<std::pair<Key, std::size_t>> keys(count);
    for (std::size_t t = 0; t < count; ++t)
    {
      keys[t] = { sortedCorners(t), t };
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < count; ++i)
    {
      if (keys[i].first == keys[i - 1].first)
      {
        drop[keys[i].second] = 1; // the pair order keeps the earliest triangle of a set
        ++dropped;
      }
    }
    return dropped;
  }
  // Equal sets share their smallest corner: a counting sort by it (triangles ascending in each
  // bucket), then each bucket (about two triangles) sorted by (middle, largest, triangle).
  BigVector<std::size_t> start(numPoints + 1, 0);
  for (std::size_t t = 0; t < count; ++t)
  {
    ++start[std::min({ tris[3 * t], tris[3 * t + 1], tris[3 * t + 2] }) + 1];
  }
  for (std::size_t v = 0; v < numPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  struct Record
  {
    std::int64_t Middle, Largest;
    std::size_t Triangle;
    bool operator<(const Record& o) const
    {
      return Middle != o.Middle ? Middle < o.Middle
        : Largest != o.Largest  ? Largest < o.Largest
                                : Triangle < o.Triangle;
    }
  };
  BigVector<Record> records(count);
  {
    BigVector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < count; ++t)
    {
      const Key k = sortedCorners(t);
      records[next[k[0]]++] = { k[1], k[2], t };
    }
  }
  for (std::size_t v = 0; v < numPoints; ++v)
  {
    Record* begin = records.data() + start[v];
    Record* end = records.data() + start[v + 1];
    if (end - begin < 2)
    {
      continue;
    }
    std::sort(begin, end);
    for (Record* r = begin + 1; r < end; ++r)
    {
      if (r->Middle == (r - 1)->Middle && r->Largest == (r - 1)->Largest)
      {
        drop[r->Triangle] = 1;
        ++dropped;
      }
    }
  }
  return dropped;
}

double EdgeLengthSum(const MeshEdges& edges, const double* points)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < edges.A.size(); ++i)
  {
    const double* a = points + 3 * edges.A[i];
    const double* b = points + 3 * edges.B[i];
    const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
    sum += std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
  return sum;
}

} // namespace rv
