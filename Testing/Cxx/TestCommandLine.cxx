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

#include <cstdlib>
#include <fstream>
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
// by the neighbouring test between a run and its check (CI failure of 2026-12-13).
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
  const int status = RunTool(Out + "/tet.off -o " + Out + "/tet-lines.vtp");
  EXPECT_TRUE(status == 0 || status == 2) << Log();
  EXPECT_EQ(RunTool("--help"), 0);
  EXPECT_NE(Log().find("Usage"), std::string::npos);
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
