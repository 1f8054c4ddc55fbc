#include "rvMeshEdges.h"

#include <algorithm>

namespace rv
{

MeshEdges BuildEdges(const std::int64_t* tris, std::size_t numTriangles, std::size_t numPoints)
{
  MeshEdges t;
  const std::size_t m = 3 * numTriangles;
  // Counting sort of the triangle corner edges by their smaller end point, then each (short) bucket by
  // (larger end point, slot): the order of a full sort by (a, b, slot), in linear time.
  std::vector<std::size_t> start(numPoints + 1, 0);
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
  std::vector<Record> records(m);
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t j = 0; j < m; ++j) // slots ascend within each bucket
    {
      const std::int64_t a = tris[j], b = tris[j - j % 3 + (j % 3 + 1) % 3];
      records[next[std::min(a, b)]++] = { std::max(a, b), j };
    }
  }
  t.TriangleEdges.assign(m, -1);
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
        t.A.push_back(static_cast<std::int64_t>(v));
        t.B.push_back(r->B);
        t.TriangleCount.push_back(0);
      }
      t.TriangleEdges[r->Slot] = static_cast<std::int64_t>(t.A.size() - 1);
      ++t.TriangleCount.back();
    }
  }
  return t;
}

} // namespace rv
