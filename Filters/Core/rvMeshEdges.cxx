// SPDX-License-Identifier: BSD-3-Clause
#include "rvMeshEdges.h"

#include <algorithm>
#include <cmath>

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
