// SPDX-License-Identifier: BSD-3-Clause
// vtkTriangleMeshReader on well-formed, unusual and hostile files: each file is written by the test,
// each outcome is exact (the points and cells read, or the one error line naming the file and the
// reason).
#include "rvTestUtilities.h"

#include "vtkTriangleMeshReader.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using MeshReaderTest = rvtest::Test;

namespace
{
std::string Dir()
{
  const std::string dir = std::string(RIDGEVALLEY_TEST_OUTPUT_DIR) + "/reader";
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::string Write(const std::string& name, const std::string& bytes)
{
  const std::string path = Dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkTriangleMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// Reading `path` gives exactly one error, "Cannot read 'PATH': REASON.", and an empty output.
void ExpectError(const std::string& path, const std::string& reason)
{
  rvtest::ScopedExpectMessages messages;
  vtkSmartPointer<vtkPolyData> out = Read(path);
  EXPECT_EQ(messages.NumberOfErrors(), 1) << messages.All();
  EXPECT_EQ(messages.NumberOfWarnings(), 0) << messages.All();
  EXPECT_TRUE(messages.HasError("Cannot read '" + path + "': " + reason + "."))
    << "expected: " << reason << "\ngot: " << messages.All();
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
}

/// The cells of a poly data as id lists (polygons first, then strips).
std::vector<std::vector<vtkIdType>> Cells(vtkCellArray* cells)
{
  std::vector<std::vector<vtkIdType>> out;
  vtkIdType n;
  const vtkIdType* ids;
  cells->InitTraversal();
  while (cells->GetNextCell(n, ids))
    out.emplace_back(ids, ids + n);
  return out;
}

/// A tetrahedron: 4 points, 4 triangles.
const double TetraPoints[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const std::vector<std::vector<vtkIdType>> TetraFaces = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 },
  { 1, 2, 3 } };

void ExpectTetrahedron(vtkPolyData* out)
{
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  for (int i = 0; i < 4; ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    EXPECT_EQ(p[0], TetraPoints[i][0]);
    EXPECT_EQ(p[1], TetraPoints[i][1]);
    EXPECT_EQ(p[2], TetraPoints[i][2]);
  }
  EXPECT_EQ(Cells(out->GetPolys()), TetraFaces);
}

std::string AsciiTetraBody()
{
  return "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

std::string AsciiTetra()
{
  return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n" +
    AsciiTetraBody();
}

/// Appends a value in little- or big-endian byte order.
template <typename T>
void Put(std::string& s, T v, bool big = false)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big)
    std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string BinaryTetraHeader(const std::string& format = "binary_little_endian")
{
  return "ply\nformat " + format +
    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string BinaryTetraVertices(bool big = false)
{
  std::string s;
  for (const auto& p : TetraPoints)
    for (double c : p)
      Put<float>(s, static_cast<float>(c), big);
  return s;
}

std::string BinaryTetraFaces(bool big = false)
{
  std::string s;
  for (const auto& f : TetraFaces)
  {
    Put<std::uint8_t>(s, 3);
    for (vtkIdType id : f)
      Put<std::int32_t>(s, static_cast<std::int32_t>(id), big);
  }
  return s;
}
} // namespace

TEST_F(MeshReaderTest, PlyInEveryEncodingAndElementOrder)
{
  ExpectTetrahedron(Read(Write("ascii.ply", AsciiTetra())));
  ExpectTetrahedron(
    Read(Write("little.ply", BinaryTetraHeader() + BinaryTetraVertices() + BinaryTetraFaces())));
  ExpectTetrahedron(Read(Write("big.ply",
    BinaryTetraHeader("binary_big_endian") + BinaryTetraVertices(true) + BinaryTetraFaces(true))));

  // Windows line ends, comments, tabs, an element before the vertices (whose values are not
  // vertices), faces before vertices, extra properties of every type.
  std::string h = "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement material 2\r\n"
                  "property uchar red\r\nproperty float shine\r\nelement face 4\r\n"
                  "property\tlist uint8 uint32 vertex_indices\r\nproperty short flags\r\n"
                  "element vertex 4\r\nproperty double x\r\nproperty int8 tag\r\nproperty double y\r\n"
                  "property double z\r\nproperty list ushort float weights\r\nend_header\r\n";
  std::string body = "255 0.5\r\n17 9.25\r\n3 0 2 1 7\r\n3 0 1 3 7\r\n3 0 3 2 7\r\n3 1 2 3 7\r\n"
                     "0 -1 0 0 2 0.5 0.5\r\n1 1 0 0 0\r\n0 2 1 0 1 1.0\r\n0 3 0 1 0\r\n";
  ExpectTetrahedron(Read(Write("order.ply", h + body)));

  // Normals come along as the point normals.
  std::string n = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0 -1 -1 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n"
                  "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  vtkSmartPointer<vtkPolyData> withNormals = Read(Write("normals.ply", n));
  ExpectTetrahedron(withNormals);
  ASSERT_NE(withNormals->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(withNormals->GetPointData()->GetNormals()->GetComponent(3, 2), 1.0);

  // Strips, separated by -1, with tabs in the header.
  std::string strips = "ply\nformat ascii 1.0\nelement\tvertex\t4\nproperty float x\nproperty float y\n"
                       "property float z\nelement\ttristrips\t1\nproperty\tlist int int vertex_indices\n"
                       "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n9 0 2 1 3 -1 1 2 3 0\n";
  vtkSmartPointer<vtkPolyData> s = Read(Write("strips.ply", strips));
  const std::vector<std::vector<vtkIdType>> expected = { { 0, 2, 1, 3 }, { 1, 2, 3, 0 } };
  EXPECT_EQ(Cells(s->GetStrips()), expected);
}

TEST_F(MeshReaderTest, PlyHeadersThatCannotBeReadAreNamed)
{
  const std::string tail = "element face 4\nproperty list uchar int vertex_indices\nend_header\n" +
    AsciiTetraBody();
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  ExpectError(Write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 4\n" + xyz),
    "the header has no end_header line");
  ExpectError(Write("notply.ply", "plx\nformat ascii 1.0\n"),
    "not a PLY file (the first line is not 'ply')");
  ExpectError(Write("format.ply", "ply\nformat ebcdic 1.0\nend_header\n"), "unknown format 'ebcdic'");
  ExpectError(Write("uint64.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\n" + xyz +
                  "element face 4\nproperty list uint64 int vertex_indices\nend_header\n" +
                  AsciiTetraBody()),
    "unknown property type 'uint64' in the list 'vertex_indices'");
  ExpectError(Write("type.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty quad x\n" + tail),
    "unknown property type 'quad' of 'x'");
  ExpectError(Write("noxyz.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                "property float w\n" +
                  tail),
    "the vertex element has no x, y and z properties");
  ExpectError(Write("negative.ply", "ply\nformat ascii 1.0\nelement vertex -4\n" + xyz + tail),
    "bad element line (expected 'element NAME COUNT' with a count >= 0)");
  ExpectError(Write("novertex.ply", "ply\nformat ascii 1.0\nend_header\n"), "no vertex element");
}

TEST_F(MeshReaderTest, PlyBodiesThatCannotBeReadAreNamed)
{
  const std::string header = BinaryTetraHeader();
  const std::string vertices = BinaryTetraVertices();
  const std::string faces = BinaryTetraFaces();
  ExpectError(Write("midvertex.ply", header + vertices.substr(0, 30)),
    "element 'vertex' declares 4 entries, more than the 30 bytes after the header can hold");
  ExpectError(Write("novertices.ply", AsciiTetra().substr(0, AsciiTetra().find("0 0 0\n"))),
    "element 'vertex' declares 4 entries, more than the 0 bytes after the header can hold");
  ExpectError(Write("midface.ply", header + vertices + faces.substr(0, 20)),
    "the file ends inside face 1 of 4 (its list 'vertex_indices' declares 3 items)");
  std::string count255 = header + vertices + faces;
  count255[header.size() + vertices.size() + 13] = static_cast<char>(255); // face 1's count
  ExpectError(Write("count255.ply", count255),
    "the file ends inside face 1 of 4 (its list 'vertex_indices' declares 255 items)");
  std::string signedCount = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 4\n"
                            "property list char int vertex_indices\nend_header\n" +
    vertices + faces;
  signedCount[signedCount.size() - faces.size()] = static_cast<char>(-1);
  ExpectError(Write("countminus1.ply", signedCount),
    "the list 'vertex_indices' of face 0 has a bad length");
  ExpectError(Write("asciishort.ply", AsciiTetra().substr(0, AsciiTetra().size() - 6)),
    "line 17: face 3 of 4 has fewer values than its list 'vertex_indices' declares (3)");
  std::string shortVertex = AsciiTetra();
  shortVertex.replace(shortVertex.find("0 0 1\n3"), 6, "0 0\n3 ");
  ExpectError(Write("asciivertex.ply", shortVertex), "line 13: vertex 3 of 4 has fewer values than the header declares");
  std::string word = AsciiTetra();
  word.replace(word.find("1 0 0\n"), 1, "one");
  ExpectError(Write("word.ply", word), "line 11: 'one' in vertex 1 is not a number");
  std::string extra = AsciiTetra();
  extra.replace(extra.find("0 1 0\n"), 6, "0 1 0 5\n");
  ExpectError(Write("extra.ply", extra), "line 12: vertex 2 of 4 has more values than the header declares");
  std::string range = AsciiTetra();
  range.replace(range.rfind("3 1 2 3"), 7, "3 1 2 4");
  ExpectError(Write("range.ply", range), "a face references vertex 4, but there are 4 vertices");
}

TEST_F(MeshReaderTest, CountsAreCheckedAgainstTheFileSize)
{
  std::string ply = BinaryTetraHeader();
  ply.replace(ply.find("vertex 4"), 8, "vertex 4000000000");
  const std::string body = BinaryTetraVertices() + BinaryTetraFaces();
  ExpectError(Write("huge.ply", ply + body),
    "element 'vertex' declares 4000000000 entries, more than the " + std::to_string(body.size()) +
      " bytes after the header can hold");
  ExpectError(Write("huge.off", "OFF\n4000000000 4 0\n0 0 0\n"),
    "the OFF header declares 4000000000 vertices and 4 faces, more than the 6 bytes after it can hold");
  const std::string vtk = "# vtk DataFile Version 3.0\nhuge\nASCII\nDATASET POLYDATA\n"
                          "POINTS 4000000000 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n";
  ExpectError(Write("huge.vtk", vtk),
    "its POINTS line declares 4000000000 entries, more than the " + std::to_string(vtk.size()) +
      " bytes of the file can hold");
}

TEST_F(MeshReaderTest, OnlyRegularFilesAreRead)
{
  const std::string fifo = Dir() + "/endless.ply";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectError(fifo, "not a regular file");
  ::unlink(fifo.c_str());
  const std::string dir = Dir() + "/folder.off";
  ::mkdir(dir.c_str(), 0755);
  ExpectError(dir, "is a directory");
}

TEST_F(MeshReaderTest, OffWithCommentsColoursAndCountsOnTheHeaderLine)
{
  const std::string body = "0 0 0\n1 0 0 \t 0.1 0.2 0.3\n0 1 0\n0 0 1\n3 0 2 1\n3\t0 1 3 255 0 0\n"
                           "# a comment\n\n3 0 3 2\n3 1 2 3 # last\n";
  ExpectTetrahedron(Read(Write("comment.off", "# made by hand\n\nOFF\n4 4 6\n" + body)));
  ExpectTetrahedron(Read(Write("oneline.off", "COFF 4 4 6\n" + body)));
  ExpectError(Write("binary.off", "OFF BINARY\n"), "binary OFF is not supported");
  ExpectError(Write("noheader.off", "4 4 6\n" + body), "missing OFF header (line 1 starts '4')");
  ExpectError(Write("shortface.off", "OFF\n4 1 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2\n"),
    "line 7: face 0 does not start with its number of vertices followed by that many indices");
  ExpectError(Write("offrange.off", "OFF\n4 1 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 9\n"),
    "line 7: face 0 has vertex index '9', but there are 4 vertices");
  ExpectError(Write("offvertex.off", "OFF\n4 1 6\n0 0 0\n1 0\n0 1 0\n0 0 1\n3 0 2 1\n"),
    "line 4: vertex 1 is not three numbers");
}

TEST_F(MeshReaderTest, ACrashOfVTKsReaderIsAnError)
{
  // A raw-appended .vtp of the tetrahedron whose last polygon offset is 10^15: vtkXMLPolyDataReader
  // aborts its process trying to allocate that many ids; here it runs in a child process, and the
  // crash is one error of this reader.
  vtkSmartPointer<vtkPolyData> tetra = Read(Write("tetra.ply", AsciiTetra()));
  const std::string path = Dir() + "/offsets.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(tetra);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  ASSERT_EQ(writer->Write(), 1);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t polys = bytes.find("<Polys>");
  const std::size_t array = bytes.find("Name=\"offsets\"", polys);
  const std::size_t at = bytes.find("offset=\"", array) + 8;
  const std::size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
  ASSERT_NE(polys, std::string::npos);
  const std::size_t offset = std::stoul(bytes.substr(at));
  // The array: a UInt64 byte count, then 4 Int64 offsets (3, 6, 9, 12).
  std::int64_t last;
  std::memcpy(&last, &bytes[data + offset + 8 + 3 * 8], 8);
  ASSERT_EQ(last, 12);
  last = 1000000000000000;
  std::memcpy(&bytes[data + offset + 8 + 3 * 8], &last, 8);
  const std::string corrupt = Write("offsets.vtp", bytes);
  {
    // How the child ends depends on the build (SIGABRT; a sanitizer's exit status): the message
    // says so after this fixed part.
    rvtest::ScopedExpectMessages messages;
    EXPECT_EQ(Read(corrupt)->GetNumberOfPoints(), 0);
    EXPECT_EQ(messages.NumberOfErrors(), 1) << messages.All();
    EXPECT_TRUE(messages.HasError(
      "Cannot read '" + corrupt + "': VTK's reader failed on this file (it ended with "))
      << messages.All();
  }
  // The reader goes on: the next file reads.
  ExpectTetrahedron(Read(Write("after.ply", AsciiTetra())));
}
