// SPDX-License-Identifier: BSD-3-Clause
#include "rvTestUtilities.h"

#include "vtkImplicitSurfaceSource.h"
#include "vtkRidgeValleyLines.h"
#include "vtkTriangleMeshReader.h"

#include "vtkCellArray.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <mutex>

namespace
{
struct Captured
{
  std::mutex Mutex;
  std::vector<std::string> Errors, Warnings;
  int ExpectDepth = 0;
};
Captured& State()
{
  static Captured state;
  return state;
}

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { Record(text, true); }
  void DisplayWarningText(const char* text) override { Record(text, false); }
  void DisplayGenericWarningText(const char* text) override { Record(text, false); }
  void DisplayText(const char* text) override
  {
    // vtkOutputWindow routes errors/warnings here as well in some paths; classify by prefix.
    const std::string s(text ? text : "");
    if (s.find("ERROR") != std::string::npos)
    {
      Record(text, true);
    }
    else if (s.find("Warning") != std::string::npos || s.find("WARN") != std::string::npos)
    {
      Record(text, false);
    }
  }

private:
  static void Record(const char* text, bool error)
  {
    Captured& st = State();
    std::lock_guard<std::mutex> lock(st.Mutex);
    (error ? st.Errors : st.Warnings).emplace_back(text ? text : "");
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

bool Contains(const std::vector<std::string>& v, const std::string& sub)
{
  for (const auto& s : v)
  {
    if (s.find(sub) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

namespace rvtest
{
ScopedExpectMessages::ScopedExpectMessages()
{
  Captured& st = State();
  std::lock_guard<std::mutex> lock(st.Mutex);
  if (st.ExpectDepth++ == 0)
  {
    // Messages before this scope must still fail the test: check them now.
    for (const auto& e : st.Errors)
    {
      ADD_FAILURE() << "VTK error: " << e;
    }
    for (const auto& w : st.Warnings)
    {
      ADD_FAILURE() << "VTK warning: " << w;
    }
    st.Errors.clear();
    st.Warnings.clear();
  }
}

ScopedExpectMessages::~ScopedExpectMessages()
{
  Captured& st = State();
  std::lock_guard<std::mutex> lock(st.Mutex);
  if (--st.ExpectDepth == 0)
  {
    st.Errors.clear();
    st.Warnings.clear();
  }
}

bool ScopedExpectMessages::HasError(const std::string& s) const
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  return Contains(State().Errors, s);
}
bool ScopedExpectMessages::HasWarning(const std::string& s) const
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  return Contains(State().Warnings, s);
}
int ScopedExpectMessages::NumberOfErrors() const
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  return static_cast<int>(State().Errors.size());
}
int ScopedExpectMessages::NumberOfWarnings() const
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  return static_cast<int>(State().Warnings.size());
}
std::string ScopedExpectMessages::All() const
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  std::string all;
  for (const auto& e : State().Errors)
  {
    all += "ERROR: " + e + "\n";
  }
  for (const auto& w : State().Warnings)
  {
    all += "WARNING: " + w + "\n";
  }
  return all;
}

void InstallVTKMessagePolicy()
{
  vtkNew<CapturingOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

void Test::SetUp()
{
  std::lock_guard<std::mutex> lock(State().Mutex);
  State().Errors.clear();
  State().Warnings.clear();
}

void Test::TearDown()
{
  Captured& st = State();
  std::lock_guard<std::mutex> lock(st.Mutex);
  if (st.ExpectDepth > 0)
  {
    return;
  }
  for (const auto& e : st.Errors)
  {
    ADD_FAILURE() << "VTK error: " << e;
  }
  for (const auto& w : st.Warnings)
  {
    ADD_FAILURE() << "VTK warning: " << w;
  }
  st.Errors.clear();
  st.Warnings.clear();
}

const double Figure5Bounds[6] = { -1.15, 1.15, -1.15, 1.15, -1.15, 1.15 };

vtkSmartPointer<vtkPolyData> RidgeValleyLines(vtkPolyData* mesh)
{
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(lines->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> MeshImplicit(
  vtkImplicitFunction* f, const double bounds[6], int n, double noise, int seed)
{
  vtkNew<vtkImplicitSurfaceSource> source;
  source->SetImplicitFunction(f);
  source->SetModelBounds(const_cast<double*>(bounds));
  source->SetSampleDimensions(n, n, n);
  source->SetNoiseLevel(noise);
  source->SetSeed(seed);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> MakeEllipsoid(double a, double b, double c, int subdiv)
{
  vtkNew<vtkPlatonicSolidSource> ico;
  ico->SetSolidTypeToIcosahedron();
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(ico->GetOutputPort());
  vtkNew<vtkLoopSubdivisionFilter> sub;
  sub->SetInputConnection(tri->GetOutputPort());
  sub->SetNumberOfSubdivisions(subdiv);
  sub->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sub->GetOutput());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    pts->SetPoint(i, a * p[0] / r, b * p[1] / r, c * p[2] / r);
  }
  mesh->SetPoints(pts);
  mesh->GetPointData()->Initialize();
  // Orient every triangle outwards (the ellipsoid is star-shaped about the origin).
  vtkNew<vtkCellArray> polys;
  vtkIdType npts;
  const vtkIdType* ids;
  mesh->GetPolys()->InitTraversal();
  while (mesh->GetPolys()->GetNextCell(npts, ids))
  {
    double p0[3], p1[3], p2[3];
    pts->GetPoint(ids[0], p0);
    pts->GetPoint(ids[1], p1);
    pts->GetPoint(ids[2], p2);
    double e1[3], e2[3], n[3];
    for (int q = 0; q < 3; ++q)
    {
      e1[q] = p1[q] - p0[q];
      e2[q] = p2[q] - p0[q];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const bool outward = n[0] * (p0[0] + p1[0] + p2[0]) + n[1] * (p0[1] + p1[1] + p2[1]) +
        n[2] * (p0[2] + p1[2] + p2[2]) >
      0.0;
    const vtkIdType tri[3] = { ids[0], outward ? ids[1] : ids[2], outward ? ids[2] : ids[1] };
    polys->InsertNextCell(3, tri);
  }
  mesh->SetPolys(polys);
  return mesh;
}

std::string DataDirectory()
{
  if (const char* env = std::getenv("RIDGEVALLEY_DATA_DIR"))
  {
    if (*env)
    {
      return env;
    }
  }
#ifdef RIDGEVALLEY_TEST_DATA_DIR
  return RIDGEVALLEY_TEST_DATA_DIR;
#else
  return std::string();
#endif
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  vtkNew<vtkTriangleMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}
void ExpectSameLines(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_GT(a->GetNumberOfCells(), 10);
  ASSERT_EQ(b->GetNumberOfPoints(), a->GetNumberOfPoints());
  ASSERT_EQ(b->GetNumberOfCells(), a->GetNumberOfCells());
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    ASSERT_EQ(x[0], y[0]) << p;
    ASSERT_EQ(x[1], y[1]) << p;
    ASSERT_EQ(x[2], y[2]) << p;
  }
}

} // namespace rvtest
