// SPDX-License-Identifier: BSD-3-Clause
// The ridgevalley command-line tool end to end: accuracy with default settings, readers, exit codes.
#include "rvTestUtilities.h"

#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkTriangleMeshReader.h"

#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkAlgorithm.h"
#include "vtkDelimitedTextReader.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataReader.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkCellArray.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

using CommandLineTest = rvtest::Test;

namespace
{
const std::string Tool = RIDGEVALLEY_TOOL;
const std::string Out = RIDGEVALLEY_TEST_OUTPUT_DIR;

// One log per test: ctest runs these tests in parallel processes, and a shared log was overwritten
// by the neighbouring test between a run and its check.
std::string LogFile()
{
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return Out + "/cli-" + (info ? info->name() : "none") + ".log";
}

int RunTool(const std::string& args)
{
  const std::string cmd = Tool + " " + args + " > " + LogFile() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Log()
{
  std::ifstream in(LogFile());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
} // namespace

TEST_F(CommandLineTest, Figure5AccuracyThroughTheToolWithDefaults)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  const double bounds[6] = { -1.15, 1.15, -1.15, 1.15, -1.15, 1.15 };
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, bounds, 80);
  const std::string meshFile = Out + "/fig5-2e4.vtp", linesFile = Out + "/fig5-2e4-lines.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(meshFile.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_EQ(RunTool(meshFile + " -o " + linesFile), 0) << Log();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(linesFile.c_str());
  reader->Update();
  vtkPolyData* lines = reader->GetOutput();
  ASSERT_GT(lines->GetNumberOfCells(), 0);
  for (const char* name : { "FeatureType", "Strength", "LineId" })
    EXPECT_TRUE(lines->GetCellData()->GetArray(name)) << name;
  for (const char* name : { "Curvature", "Thickness" })
    EXPECT_TRUE(lines->GetPointData()->GetArray(name)) << name;
  vtkSmartPointer<vtkPolyData> reference =
    vtkRidgeValleyAccuracy::ComputeReferenceLines(f, rvtest::MeshImplicit(f, bounds, 200));
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  for (int type = 1; type <= 2; ++type)
  {
    double c[5];
    vtkRidgeValleyAccuracy::Compare(lines, reference, type, tol, 0.0, 0.0, c);
    std::cout << "cli " << (type == 1 ? "ridges" : "valleys") << ": precision " << c[0] << " recall "
              << c[1] << " mean distance " << c[2] << "\n";
    EXPECT_GE(c[0], 0.98);
    EXPECT_GE(c[1], 0.98);
  }
}

TEST_F(CommandLineTest, BadInvocationsAndInputsFailClearly)
{
  EXPECT_EQ(RunTool(""), 1);
  EXPECT_NE(Log().find("no input file"), std::string::npos) << Log();
  EXPECT_EQ(RunTool("--bogus"), 1);
  EXPECT_EQ(RunTool("in.vtp"), 1); // nothing to write
  EXPECT_EQ(RunTool("--threshold -1 in.vtp -o x.vtp"), 1);
  EXPECT_EQ(RunTool(Out + "/does-not-exist.ply -o " + Out + "/x.vtp"), 2);
  EXPECT_NE(Log().find("no such file"), std::string::npos) << Log();
  {
    std::ofstream empty(Out + "/empty.off");
    empty << "OFF\n0 0 0\n";
  }
  EXPECT_EQ(RunTool(Out + "/empty.off -o " + Out + "/x.vtp"), 2);
  {
    std::ofstream pointsOnly(Out + "/points-only.off"); // points, no faces
    pointsOnly << "OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  }
  EXPECT_EQ(RunTool(Out + "/points-only.off -o " + Out + "/x.vtp"), 2);
  EXPECT_NE(Log().find("no triangles"), std::string::npos) << Log();
  {
    std::ofstream junk(Out + "/junk.ply");
    junk << "this is not a mesh\n";
  }
  EXPECT_EQ(RunTool(Out + "/junk.ply -o " + Out + "/x.vtp"), 2);
  {
    // A tiny valid OFF tetrahedron: too few points for a meaningful fit, but no crash.
    std::ofstream tet(Out + "/tet.off");
    tet << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  }
  // Four vertices fit one level; the lines are empty (one vertex's projection does not converge,
  // reported in one warning).
  EXPECT_EQ(RunTool(Out + "/tet.off -o " + Out + "/tet-lines.vtp"), 0) << Log();
  EXPECT_NE(Log().find("0 ridge lines (0 polylines, length 0), 0 valley lines (0 polylines, length 0)"),
    std::string::npos)
    << Log();
  EXPECT_EQ(RunTool("--help"), 0);
  EXPECT_NE(Log().find("Usage"), std::string::npos);
}

namespace
{
std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool Exists(const std::string& path)
{
  return std::ifstream(path).good();
}

/// The names in `dir` that start with `prefix`.
int CountFiles(const std::string& dir, const std::string& prefix)
{
  const std::string list = Out + "/ls.txt";
  std::system(("ls -a " + dir + " > " + list).c_str());
  std::ifstream in(list);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    n += line.compare(0, prefix.size(), prefix) == 0 ? 1 : 0;
  return n;
}

/// The log holds exactly `expected` (one line) and nothing else.
void ExpectOnlyLine(const std::string& expected)
{
  EXPECT_EQ(Log(), expected + "\n");
}
} // namespace

TEST_F(CommandLineTest, WritesAreWholeOrNotAtAll)
{
  const std::string dir = Out + "/writes";
  std::system(("rm -rf " + dir + " && mkdir -p " + dir + "/folder.vtp").c_str());
  const std::string mesh = dir + "/fig5.ply";
  ASSERT_EQ(RunTool("--write-demo-mesh " + mesh), 0) << Log();
  const std::string meshBytes = ReadFile(mesh);

  // Checked before any work: exit 3, one line naming the path and the reason.
  EXPECT_EQ(RunTool(mesh + " -o " + dir + "/missing/lines.vtp"), 3);
  ExpectOnlyLine("ridgevalley: error: cannot write " + dir + "/missing/lines.vtp: no such directory '" +
    dir + "/missing'");
  EXPECT_EQ(RunTool(mesh + " -o " + dir + "/folder.vtp"), 3);
  ExpectOnlyLine("ridgevalley: error: cannot write " + dir + "/folder.vtp: it is a directory");
  EXPECT_EQ(RunTool(mesh + " -o " + dir + "/lines.vtp --png " + dir + "/missing/picture.png"), 3);
  ExpectOnlyLine("ridgevalley: error: cannot write " + dir + "/missing/picture.png: no such directory '" +
    dir + "/missing'");
  EXPECT_FALSE(Exists(dir + "/lines.vtp"));

  // An output that is the input (by another name too) or another output: usage error, input kept.
  EXPECT_EQ(RunTool(mesh + " -o " + mesh), 1);
  ExpectOnlyLine("ridgevalley: -o " + mesh + " is the input file: refusing to overwrite it");
  EXPECT_EQ(RunTool(mesh + " -o " + dir + "/../writes/fig5.ply"), 1);
  EXPECT_EQ(RunTool(mesh + " -o " + dir + "/a.vtp --fit " + dir + "/a.vtp"), 1);
  ExpectOnlyLine("ridgevalley: -o and --fit name the same file " + dir + "/a.vtp");
  EXPECT_EQ(ReadFile(mesh), meshBytes);

  // A write that fails half-way (a file-size limit of 8 KiB; the lines take more): exit 3, the
  // earlier file at the target untouched, no temporary left behind.
  const std::string target = dir + "/limited.vtp";
  std::ofstream(target) << "earlier";
  const std::string limited = "bash -c 'ulimit -f 8; exec " + Tool + " " + mesh + " -q -o " + target +
    "' > " + LogFile() + " 2>&1";
  const int status = std::system(limited.c_str());
  EXPECT_TRUE(WIFEXITED(status)) << Log();
  EXPECT_EQ(WEXITSTATUS(status), 3) << Log();
  ExpectOnlyLine(
    "ridgevalley: error: cannot write " + target + ": the file-size limit was reached");
  EXPECT_EQ(ReadFile(target), "earlier");
  EXPECT_EQ(CountFiles(dir, ".limited.vtp"), 0);

  // A full device (written in place: a device is not replaced).
  EXPECT_EQ(RunTool(mesh + " -q -o /dev/full"), 3);
  ExpectOnlyLine("ridgevalley: error: cannot write /dev/full: no space left on the device");

  // The same run without the limit replaces the file, leaving no temporary either.
  EXPECT_EQ(RunTool(mesh + " -q -o " + target), 0) << Log();
  EXPECT_GT(ReadFile(target).size(), 8192u);
  EXPECT_EQ(CountFiles(dir, ".limited.vtp"), 0);
}

TEST_F(CommandLineTest, EveryWarningIsPrintedOnce)
{
  // The tetrahedron with one face repeated and one reversed: each warning is one line, printed once
  // (not also by VTK's logger), and nothing else is on stderr.
  const std::string off = Out + "/warnings.off";
  std::ofstream(off) << "OFF\n4 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n"
                        "3 1 2 3\n3 1 2 3\n3 1 3 2\n";
  const std::string cmd = Tool + " " + off + " -o " + Out + "/warnings.vtp > /dev/null 2> " + LogFile();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Log();
  std::istringstream log(Log());
  std::vector<std::string> lines;
  for (std::string line; std::getline(log, line);)
    lines.push_back(line);
  ASSERT_FALSE(lines.empty());
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    EXPECT_EQ(lines[i].compare(0, 21, "ridgevalley: warning:"), 0) << lines[i];
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_NE(lines[i], lines[j]);
  }
  EXPECT_NE(Log().find("2 repeated triangles"), std::string::npos) << Log();
  // -q: nothing that is not an error.
  ASSERT_EQ(RunTool(off + " -q -o " + Out + "/warnings.vtp"), 0);
  EXPECT_EQ(Log(), "");
}

TEST_F(CommandLineTest, VersionStatsQuietAndEarlyDisplayCheck)
{
  EXPECT_EQ(RunTool("--version"), 0);
  EXPECT_EQ(Log().compare(0, 18, "ridgevalley 0.1.0 "), 0) << Log();
  // -v: the fit's table, one row per level (the 1e4-vertex demo mesh fits 6).
  const std::string mesh = Out + "/verbose-mesh.ply";
  ASSERT_EQ(RunTool("--write-demo-mesh " + mesh), 0) << Log();
  EXPECT_EQ(RunTool(mesh + " -v -o " + Out + "/verbose.vtp"), 0) << Log();
  EXPECT_NE(Log().find("  level  centres  support radius  CG iterations  residual  seconds\n  1  "),
    std::string::npos) << Log();
  EXPECT_NE(Log().find("\n  6  "), std::string::npos) << Log();
  EXPECT_EQ(Log().find("\n  7  "), std::string::npos) << Log();

  // --png without a display fails before any work: the only line is the reason.
  const std::string png = Out + "/no-display.png";
  const std::string cmd = "env -u DISPLAY " + Tool + " --demo --png " + png + " > " + LogFile() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  ExpectOnlyLine("ridgevalley: error: cannot write " + png +
    ": rendering needs an X display: run under xvfb-run (e.g. xvfb-run -a ridgevalley ...)");

  // --stats (with --option=value): one row per line of the .vtp, T = mean |k| x length.
  const std::string vtp = Out + "/stats-lines.vtp", csv = Out + "/stats.csv";
  ASSERT_EQ(RunTool(mesh + " -q --threshold=0.1 -o " + vtp + " --stats=" + csv), 0) << Log();
  EXPECT_EQ(Log(), ""); // -q: nothing but errors
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "LineId,FeatureType,Strength,Length,MeanAbsCurvature,MaxAbsCurvature,Points");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkDataArray* ids = reader->GetOutput()->GetCellData()->GetArray("LineId");
  ASSERT_NE(ids, nullptr);
  int rows = 0, ridges = 0, valleys = 0;
  for (std::string line; std::getline(in, line); ++rows)
  {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(fields, x, ',');)
      f.push_back(x);
    ASSERT_EQ(f.size(), 7u) << line;
    EXPECT_EQ(std::stoi(f[0]), rows);
    ridges += f[1] == "ridge" ? 1 : 0;
    valleys += f[1] == "valley" ? 1 : 0;
    const double strength = std::stod(f[2]), length = std::stod(f[3]), mean = std::stod(f[4]);
    EXPECT_GE(strength, 0.1) << line;
    EXPECT_NEAR(strength, mean * length, 1e-6 * strength) << line;
    EXPECT_GE(std::stod(f[5]), mean) << line;
    EXPECT_GE(std::stoi(f[6]), 2) << line;
  }
  EXPECT_EQ(ridges + valleys, rows);
  EXPECT_EQ(rows, static_cast<int>(ids->GetRange()[1]) + 1);
  EXPECT_GT(ridges, 0);
  EXPECT_GT(valleys, 0);
}

TEST_F(CommandLineTest, WritesEveryLineFormatForItsStockReader)
{
  // The lines of the demo mesh (1e4 vertices) in each format, read back by VTK's reader of that
  // format, against the .vtp.
  const std::string base = Out + "/formats-lines", mesh = Out + "/formats-mesh.ply";
  ASSERT_EQ(RunTool("--write-demo-mesh " + mesh), 0) << Log();
  ASSERT_EQ(RunTool(mesh + " -q -o " + base + ".vtp"), 0) << Log();
  vtkNew<vtkXMLPolyDataReader> vtp;
  vtp->SetFileName((base + ".vtp").c_str());
  vtp->Update();
  vtkPolyData* ref = vtp->GetOutput();
  const vtkIdType points = ref->GetNumberOfPoints(), lines = ref->GetNumberOfLines();
  const vtkIdType ids = ref->GetLines()->GetNumberOfConnectivityIds();
  ASSERT_GT(lines, 10);
  for (const char* ext : { "vtk", "ply", "obj", "csv" })
    ASSERT_EQ(RunTool(mesh + " -q -o " + base + "." + ext), 0) << ext << Log();

  vtkNew<vtkPolyDataReader> legacy;
  legacy->SetFileName((base + ".vtk").c_str());
  legacy->Update();
  EXPECT_EQ(legacy->GetOutput()->GetNumberOfPoints(), points);
  EXPECT_EQ(legacy->GetOutput()->GetNumberOfLines(), lines);
  for (const char* name : { "FeatureType", "Strength", "LineId" })
    EXPECT_NE(legacy->GetOutput()->GetCellData()->GetArray(name), nullptr) << name;

  vtkNew<vtkOBJReader> obj;
  obj->SetFileName((base + ".obj").c_str());
  obj->Update();
  EXPECT_EQ(obj->GetOutput()->GetNumberOfPoints(), points);
  EXPECT_EQ(obj->GetOutput()->GetNumberOfLines(), lines);
  EXPECT_EQ(obj->GetOutput()->GetLines()->GetNumberOfConnectivityIds(), ids);

  // PLY: VTK's reader takes the vertices (it has no use for edges); one edge per segment.
  vtkNew<vtkPLYReader> ply;
  ply->SetFileName((base + ".ply").c_str());
  ply->Update();
  EXPECT_EQ(ply->GetOutput()->GetNumberOfPoints(), points);
  const std::string plyText = ReadFile(base + ".ply");
  EXPECT_NE(plyText.find("element edge " + std::to_string(ids - lines) + "\n"), std::string::npos);

  vtkNew<vtkDelimitedTextReader> csv;
  csv->SetFileName((base + ".csv").c_str());
  csv->SetHaveHeaders(true);
  csv->SetDetectNumericColumns(true);
  csv->Update();
  vtkTable* table = csv->GetOutput();
  EXPECT_EQ(table->GetNumberOfRows(), ids);
  ASSERT_EQ(table->GetNumberOfColumns(), 7);
  const char* columns[] = { "LineId", "FeatureType", "Strength", "x", "y", "z", "Curvature" };
  for (int c = 0; c < 7; ++c)
    EXPECT_STREQ(table->GetColumnName(c), columns[c]);
  double first[3];
  vtkIdType n;
  const vtkIdType* cell;
  ref->GetLines()->InitTraversal();
  ref->GetLines()->GetNextCell(n, cell);
  ref->GetPoint(cell[0], first);
  EXPECT_DOUBLE_EQ(table->GetValue(0, 3).ToDouble(), first[0]);
  EXPECT_DOUBLE_EQ(table->GetValue(0, 5).ToDouble(), first[2]);

  EXPECT_EQ(RunTool(mesh + " -q -o " + base + ".xyz"), 1);
  EXPECT_NE(Log().find("unsupported extension"), std::string::npos) << Log();
}

TEST_F(CommandLineTest, DegenerateInputAndValuesAreRefused)
{
  EXPECT_EQ(RunTool("--demo --threshold nan"), 1);
  EXPECT_EQ(Log(), "ridgevalley: --threshold: not a finite number: nan\n(see ridgevalley --help)\n");
  EXPECT_EQ(RunTool("--demo --threshold inf"), 1);

  // All points on a line (x = t, y = 2t + 0.1, z = 3t - 0.2), joined by slivers.
  const std::string line = Out + "/collinear.off";
  {
    std::ofstream off(line);
    off << "OFF\n50 48 0\n";
    for (int i = 0; i < 50; ++i)
    {
      const double t = 0.02 * ((i * 37) % 50);
      off << t << " " << 2 * t + 0.1 << " " << 3 * t - 0.2 << "\n";
    }
    for (int i = 0; i + 2 < 50; ++i)
      off << "3 " << i << " " << i + 1 << " " << i + 2 << "\n";
  }
  EXPECT_EQ(RunTool(line + " -o " + Out + "/collinear.vtp"), 2);
  EXPECT_NE(Log().find("ridgevalley: error: The points lie on a line"), std::string::npos) << Log();
  EXPECT_FALSE(Exists(Out + "/collinear.vtp"));

  // A file VTK's XML reader rejects: one line with its reason, not its executive's dump.
  const std::string vtp = Out + "/no-points.vtp";
  std::ofstream(vtp) << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"4\">"
                        "</Piece></PolyData></VTKFile>";
  EXPECT_EQ(RunTool(vtp + " -o " + Out + "/x.vtp"), 2);
  ExpectOnlyLine("ridgevalley: error: Cannot read '" + vtp +
    "': A piece is missing its Points element or element does not have exactly 1 array.");
}

TEST_F(CommandLineTest, ReadsTriangleStripsOfIgea)
{
  const std::string dir = rvtest::DataDirectory();
  if (dir.empty())
    GTEST_SKIP() << "no RIDGEVALLEY_DATA_DIR";
  vtkNew<vtkTriangleMeshReader> reader;
  reader->SetFileName((dir + "/igea.ply").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 134345);
  EXPECT_GT(reader->GetOutput()->GetNumberOfStrips(), 0);
  vtkNew<vtkTriangleMeshReader> obj;
  obj->SetFileName((dir + "/stanford-bunny.obj").c_str());
  obj->Update();
  EXPECT_EQ(obj->GetOutput()->GetNumberOfPoints(), 35947);
  EXPECT_EQ(obj->GetOutput()->GetNumberOfPolys(), 69451);
}

TEST_F(CommandLineTest, ReadsEveryDocumentedFormat)
{
  // The same mesh written as .stl, legacy .vtk, .ply, .vtp and .off reads back with its triangles.
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 2);
  const vtkIdType np = mesh->GetNumberOfPoints(), nt = mesh->GetNumberOfPolys();
  std::vector<std::pair<std::string, vtkSmartPointer<vtkAlgorithm>>> writers;
  {
    auto w = vtkSmartPointer<vtkSTLWriter>::New();
    w->SetFileName((Out + "/formats.stl").c_str());
    writers.emplace_back(Out + "/formats.stl", w);
    auto v = vtkSmartPointer<vtkPolyDataWriter>::New();
    v->SetFileName((Out + "/formats.vtk").c_str());
    writers.emplace_back(Out + "/formats.vtk", v);
    auto p = vtkSmartPointer<vtkPLYWriter>::New();
    p->SetFileName((Out + "/formats.ply").c_str());
    writers.emplace_back(Out + "/formats.ply", p);
    auto x = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    x->SetFileName((Out + "/formats.vtp").c_str());
    writers.emplace_back(Out + "/formats.vtp", x);
  }
  for (auto& w : writers)
  {
    w.second->SetInputDataObject(mesh);
    w.second->Update();
  }
  {
    std::ofstream off(Out + "/formats.off");
    off << "OFF\n" << np << " " << nt << " 0\n";
    for (vtkIdType i = 0; i < np; ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      off << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetPolys()->InitTraversal();
    while (mesh->GetPolys()->GetNextCell(n, ids))
      off << "3 " << ids[0] << " " << ids[1] << " " << ids[2] << "\n";
  }
  for (const char* ext : { "stl", "vtk", "ply", "vtp", "off" })
  {
    vtkNew<vtkTriangleMeshReader> reader;
    reader->SetFileName((Out + "/formats." + ext).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), nt) << ext;
    EXPECT_GE(reader->GetOutput()->GetNumberOfPoints(), np) << ext; // STL repeats points
    EXPECT_EQ(RunTool(Out + "/formats." + ext + " -q -o " + Out + "/formats-" + ext + "-lines.vtp"), 0)
      << ext << "\n" << Log();
  }
}
