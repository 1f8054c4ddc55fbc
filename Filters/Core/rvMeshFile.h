// SPDX-License-Identifier: BSD-3-Clause
/**
 * Parsers for the mesh formats that are read here rather than by a VTK reader: PLY (the whole of
 * PLY 1.0: ascii, binary_little_endian and binary_big_endian; elements in any order; every scalar
 * and list type of the format) and OFF (ascii).
 *
 * Both work on the file's bytes in memory and trust nothing in them: every count in a header is
 * checked against the bytes that follow before anything is allocated, every read is bounded by the
 * end of the buffer, every vertex index is checked against the vertex count. A file that cannot be
 * read gives `false` and a one-line reason (no file name, no trailing period), e.g.
 * "element vertex declares 4000000000 vertices but the file holds 152 bytes after its header".
 *
 * PLY: points from the `vertex` element's x, y, z (required), normals from nx, ny, nz (optional,
 * all three); polygons from the `face` element's `vertex_indices` (or `vertex_index`) list; triangle
 * strips from the `tristrips` element's `vertex_indices` list, strips separated by -1. Other
 * elements and properties are parsed and skipped. Faces of fewer than 3 vertices are skipped.
 *
 * OFF: an optional line-prefix (C, N, CN, ST...) before "OFF", comments (# to the end of a line)
 * anywhere, the three counts on the header line or the next; per vertex the first three numbers of
 * its line (colours or normals after them are ignored); per face its vertex count and ids (a colour
 * after them is ignored). Binary OFF is refused with its own reason.
 */
#ifndef rvMeshFile_h
#define rvMeshFile_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rv
{
/// A polygonal mesh as read from a file: cells as offsets into one connectivity list (VTK's layout).
struct MeshFileData
{
  std::vector<double> Points;  ///< x, y, z per vertex
  bool SinglePrecision = false; ///< the file stored the coordinates as 32-bit floats
  std::vector<float> Normals;  ///< nx, ny, nz per vertex, or empty
  std::vector<std::int64_t> PolygonOffsets{ 0 }, PolygonConnectivity;
  std::vector<std::int64_t> StripOffsets{ 0 }, StripConnectivity;

  std::int64_t NumberOfPoints() const { return static_cast<std::int64_t>(this->Points.size() / 3); }
};

/// Parses a PLY file held in [data, data + size). On failure `error` says why; `mesh` is then
/// unspecified.
bool ReadPLY(const char* data, std::size_t size, MeshFileData& mesh, std::string& error);

/// Parses an ascii OFF file held in [data, data + size), as ReadPLY.
bool ReadOFF(const char* data, std::size_t size, MeshFileData& mesh, std::string& error);
} // namespace rv

#endif
