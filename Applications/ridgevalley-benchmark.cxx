// SPDX-License-Identifier: BSD-3-Clause
// ridgevalley-benchmark: per-stage wall time, throughput and peak memory of the RidgeValley pipeline
// on a scale series, with 1 and 2 threads, printed as JSON (one object per line).
//
// Meshes: the paper's Fig. 5 surface polygonised on an n^3 grid (about 2.95 n^2 vertices), n chosen
// so that k linear subdivisions (x4 vertices each, vertices projected onto the exact surface) land
// near the requested size with n <= 200; or a mesh file (--input) subdivided until it has at least the
// requested size (without projection). Each run is a forked child,
// so its peak resident memory is its own.
#include "rvLevelSums.h"
#include "rvProjection.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkImplicitCurvature.h"
#include "vtkImplicitSurfaceSource.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExtractor.h"
#include "vtkTriangleMeshReader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

vtkSmartPointer<vtkPolyData> MakeMesh(const std::string& input, double vertices)
{
  vtkSmartPointer<vtkPolyData> mesh;
  vtkNew<vtkPolynomialImplicitFunction> fig5;
  fig5->SetToDodecahedronLike();
  int subdivisions = 0;
  if (input.empty())
  {
    int n = 0;
    while ((n = static_cast<int>(std::sqrt(vertices / 2.95 / std::pow(4.0, subdivisions)) + 0.5)) > 200)
    {
      ++subdivisions;
    }
    n = std::max(n, 10);
    vtkNew<vtkImplicitSurfaceSource> source;
    source->SetImplicitFunction(fig5);
    source->SetSampleDimensions(n, n, n);
    source->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
    source->Update();
    mesh = source->GetOutput();
  }
  else
  {
    vtkNew<vtkTriangleMeshReader> reader;
    reader->SetFileName(input.c_str());
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(reader->GetOutputPort());
    tri->Update();
    mesh = tri->GetOutput();
  }
  while (input.empty() ? subdivisions-- > 0 : mesh->GetNumberOfPoints() < vertices)
  {
    vtkNew<vtkLinearSubdivisionFilter> sub;
    sub->SetInputData(mesh);
    sub->SetNumberOfSubdivisions(1);
    sub->Update();
    mesh = sub->GetOutput();
    if (input.empty())
    {
      rv::JetFunction f = [&fig5](const double* x, int o, rv::Jet& j) { fig5->EvaluateJet(x, o, j); };
      vtkPoints* pts = mesh->GetPoints();
      vtkNew<vtkPoints> projected;
      projected->SetDataTypeToDouble();
      projected->SetNumberOfPoints(pts->GetNumberOfPoints());
      vtkSMPTools::For(0, pts->GetNumberOfPoints(), [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType i = b; i < e; ++i)
        {
          double p[3];
          pts->GetPoint(i, p);
          const rv::ProjectionResult r = rv::ProjectOntoSurface(f, p, 1e-12, 30, 0.05, 0.1);
          projected->SetPoint(i, r.Converged ? r.Point : p);
        }
      });
      mesh->SetPoints(projected);
    }
  }
  return mesh;
}

bool SampledLevels = false; ///< --sampled-levels (vtkImplicitCurvature::SampleCoarseLevels)

struct Result
{
  double Vertices = 0, Fit = 0, Curvature = 0, Extract = 0, Strength = 0, Lines = 0;
  double Levels = 0, Centers = 0, NonZeros = 0, Iterations = 0;
  std::string LevelsJson; ///< per fitted level: centres, entries, CG iterations, assembly and total time
};

Result RunPipeline(vtkPolyData* mesh)
{
  Result r;
  r.Vertices = static_cast<double>(mesh->GetNumberOfPoints());
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  auto t = Clock::now();
  fitter->Update();
  r.Fit = Since(t);
  vtkFieldData* fd = fitter->GetOutput()->GetFieldData();
  r.Levels = fitter->GetNumberOfLevels();
  r.Centers = static_cast<double>(fitter->GetOutput()->GetNumberOfPoints());
  namespace names = vtkRidgeValleyArrayNames;
  auto level = [fd](const char* name, vtkIdType k) { return fd->GetArray(name)->GetComponent(k, 0); };
  for (vtkIdType k = 0; k < r.Levels; ++k)
  {
    r.NonZeros += level(names::FitLevelNonZeros, k);
    r.Iterations += level(names::FitLevelIterations, k);
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer),
      "%s{\"centers\": %.0f, \"nonzeros\": %.0f, \"iterations\": %.0f, \"assembly_seconds\": %.3f, "
      "\"seconds\": %.3f}",
      k ? ", " : "", level(names::FitLevelCenters, k), level(names::FitLevelNonZeros, k),
      level(names::FitLevelIterations, k), level(names::FitLevelAssemblySeconds, k),
      level(names::FitLevelSeconds, k));
    r.LevelsJson += buffer;
  }
  vtkNew<vtkImplicitCurvature> curvature;
  curvature->SetInputData(mesh);
  curvature->SetFitConnection(fitter->GetOutputPort());
  curvature->SetSampleCoarseLevels(SampledLevels);
  t = Clock::now();
  curvature->Update();
  r.Curvature = Since(t);
  vtkNew<vtkRidgeValleyExtractor> extract;
  extract->SetInputConnection(curvature->GetOutputPort());
  t = Clock::now();
  extract->Update();
  r.Extract = Since(t);
  vtkNew<vtkRidgeStrengthFilter> strength;
  strength->SetInputConnection(extract->GetOutputPort());
  t = Clock::now();
  strength->Update();
  r.Strength = Since(t);
  r.Lines = static_cast<double>(strength->GetNumberOfLines());
  return r;
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<double> sizes = { 1e5, 5e5, 2e6 };
  std::vector<int> threads = { 1, 2 };
  std::string input, writeMesh;
  bool portableSums = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto list = [&](auto& out)
    {
      out.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ','))
        out.push_back(static_cast<typename std::decay_t<decltype(out)>::value_type>(std::atof(item.c_str())));
    };
    if (a == "--sizes" && i + 1 < argc)
      list(sizes);
    else if (a == "--threads" && i + 1 < argc)
      list(threads);
    else if (a == "--input" && i + 1 < argc)
      input = argv[++i];
    else if (a == "--write-mesh" && i + 1 < argc)
      writeMesh = argv[++i];
    else if (a == "--portable-sums")
    {
      portableSums = true; // A/B of the AVX-512 candidate gather
      rv::AllowWideLevelSums(false);
    }
    else if (a == "--sampled-levels")
      SampledLevels = true; // A/B of vtkImplicitCurvature's sampled coarse levels
    else if (a == "--quick")
    {
      sizes = { 2e4 };
      threads = { 1, 2 };
    }
    else
    {
      std::cerr << "usage: ridgevalley-benchmark [--sizes N,N,...] [--threads T,T] [--input MESH] [--quick]\n"
                   "                             [--portable-sums]  (no AVX-512 gather in the kernel sums)\n"
                   "                             [--sampled-levels]  (curvature with sampled coarse levels)\n"
                   "       ridgevalley-benchmark --sizes N [--input MESH] --write-mesh OUT.vtp\n"
                   "         (writes the benchmark mesh of size N, e.g. for the distributed benchmark)\n";
      return 1;
    }
  }
  vtkSMPTools::SetBackend("STDThread");
  if (!writeMesh.empty())
  {
    vtkSMPTools::Initialize(2);
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(input, sizes.front());
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(writeMesh.c_str());
    writer->SetInputData(mesh);
    // Raw appended data, as ParaView writes .vtp files (vtkXMLWriter's default encodes it in base64,
    // which made reading the 2e6-vertex mesh 2-2.7 s of base64 decoding, one thread).
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    if (!writer->Write())
      return 2;
    std::cout << "wrote " << mesh->GetNumberOfPoints() << " vertices, " << mesh->GetNumberOfPolys()
              << " triangles to " << writeMesh << std::endl;
    return 0;
  }
  for (double size : sizes)
  {
    for (int nt : threads)
    {
      int pipefd[2];
      if (pipe(pipefd) != 0)
        return 2;
      const pid_t pid = fork();
      if (pid == 0)
      {
        close(pipefd[0]);
        vtkSMPTools::Initialize(2); // mesh generation always on 2 threads
        const auto t0 = Clock::now();
        vtkSmartPointer<vtkPolyData> mesh = MakeMesh(input, size);
        const double make = Since(t0);
        vtkSMPTools::Initialize(nt);
        const Result r = RunPipeline(mesh);
        char buffer[1024];
        const double total = r.Fit + r.Curvature + r.Extract + r.Strength;
        const int n = std::snprintf(buffer, sizeof(buffer),
          "\"vertices\": %.0f, \"threads\": %d, \"mesh_seconds\": %.2f, \"fit_seconds\": %.3f, "
          "\"curvature_seconds\": %.3f, \"extract_seconds\": %.3f, \"strength_seconds\": %.3f, "
          "\"total_seconds\": %.3f, \"vertices_per_second\": %.0f, \"levels\": %.0f, \"centers\": %.0f, "
          "\"nonzeros\": %.0f, \"cg_iterations\": %.0f, \"lines\": %.0f, \"wide_sums\": %s, \"sampled_levels\": %s",
          r.Vertices, nt, make, r.Fit, r.Curvature, r.Extract, r.Strength, total, r.Vertices / total,
          r.Levels, r.Centers, r.NonZeros, r.Iterations, r.Lines,
          rv::HasWideLevelSums() && !portableSums ? "true" : "false", SampledLevels ? "true" : "false");
        const std::string levels = ", \"fit_levels\": [" + r.LevelsJson + "]";
        if (write(pipefd[1], buffer, n) != n ||
          write(pipefd[1], levels.data(), levels.size()) != static_cast<ssize_t>(levels.size()))
          _exit(3);
        _exit(0);
      }
      close(pipefd[1]);
      std::string json;
      char buf[512];
      ssize_t got;
      while ((got = read(pipefd[0], buf, sizeof(buf))) > 0)
        json.append(buf, static_cast<std::size_t>(got));
      close(pipefd[0]);
      int status = 0;
      struct rusage usage;
      wait4(pid, &status, 0, &usage);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      {
        std::cout << "{\"requested_vertices\": " << size << ", \"threads\": " << nt
                  << ", \"failed\": true}" << std::endl;
        continue;
      }
      std::cout << "{" << json << ", \"peak_rss_mb\": " << usage.ru_maxrss / 1024.0 << "}" << std::endl;
    }
  }
  return 0;
}
