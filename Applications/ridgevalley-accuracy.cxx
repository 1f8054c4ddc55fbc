// SPDX-License-Identifier: BSD-3-Clause
// ridgevalley-accuracy: the accuracy of RidgeValley's defaults on a matrix of analytic surfaces,
// triangulations, resolutions, noise levels and seeds, against lines traced with the surfaces' exact
// derivatives (vtkRidgeValleyAccuracy); with --fields, the errors of the fitted curvature fields.
// Writes a Markdown table (stdout, or --markdown FILE); Documentation/accuracy.md is its output.
#include "rvAnalyticSurface.h"
#include "rvRender.h"
#include "vtkAnalyticSurfaceFunction.h"
#include "vtkAnalyticSurfaceMeshes.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkImplicitSurfaceSource.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyLines.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGeometryFilter.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkThreshold.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* const Usage = R"(usage: ridgevalley-accuracy [options]

Runs vtkRidgeValleyLines with its defaults (or --set values) on every combination of
surface x mesh x size x noise x seed and compares its lines with reference lines traced with
the surface's exact derivatives on a 4e5-vertex mesh (tolerance 0.5 % of the diagonal):
precision / recall of ridges and valleys at the threshold the filter applied (its automatic
default: 0 on a mesh taken as exact, 1 on a noise-adapted one), at T >= 1 and, on clean
meshes, for all lines with T >= 0.2.

  --surfaces LIST       fig5,ellipsoid,blob,torus,bumpy-sphere,bumpy-ellipsoid (default all)
  --meshes LIST         grid,decimated,marching-cubes (default grid,decimated; marching-cubes:
                        the grid mesh without projecting its vertices, see vtkAnalyticSurfaceMeshes)
  --sizes LIST          vertex counts (default 2e4,1e5)
  --noise LIST          noise as fractions of the diagonal (default 0,0.0005,0.001)
  --seeds LIST          noise seeds (default 1,2)
  --set NAME=VALUE      a vtkRidgeValleyLines setting (Threshold, NoiseAdaptation, SmoothingLevels,
                        DerivativeTest, Regularization, BoundaryRings, UmbilicTolerance,
                        BridgeGaps) or the fitter's FinestSupportFactor (its other settings
                        vtkRidgeValleyLines sets itself on every update); repeatable
  --fields              instead of lines: errors of k and e against the exact values
  --reference-cache DIR keep the reference lines in DIR and reuse them
  --pictures DIR        detected and reference lines with T >= 1 as PNGs (needs a display)
  --markdown FILE       write the table to FILE instead of stdout
  --threads N           threads (default 2)
)";

struct Options
{
  std::vector<std::string> Surfaces;
  std::vector<int> Meshes{ vtkAnalyticSurfaceMeshes::GRID, vtkAnalyticSurfaceMeshes::DECIMATED };
  std::vector<double> Sizes{ 2e4, 1e5 };
  std::vector<double> Noise{ 0.0, 0.0005, 0.001 };
  std::vector<unsigned int> Seeds{ 1, 2 };
  std::vector<std::pair<std::string, double>> Settings;
  bool Fields = false;
  std::string ReferenceCache, Pictures, Markdown;
  int Threads = 2;
};

/// Applies --set values; false for an unknown name.
bool Configure(const Options& o, vtkRidgeValleyLines* lines, std::string& error)
{
  for (const auto& s : o.Settings)
  {
    const std::string& n = s.first;
    const double v = s.second;
    if (n == "Threshold")
      lines->SetThreshold(v);
    else if (n == "NoiseAdaptation")
      lines->SetNoiseAdaptation(static_cast<int>(v));
    else if (n == "SmoothingLevels")
      lines->SetSmoothingLevels(static_cast<int>(v));
    else if (n == "DerivativeTest")
      lines->SetDerivativeTest(static_cast<int>(v));
    else if (n == "Regularization")
      lines->SetRegularization(v);
    else if (n == "BoundaryRings")
      lines->SetBoundaryRings(static_cast<int>(v));
    else if (n == "UmbilicTolerance")
      lines->SetUmbilicTolerance(v);
    else if (n == "BridgeGaps")
      lines->SetBridgeGaps(v != 0);
    else if (n == "FinestSupportFactor")
      lines->GetFitter()->SetFinestSupportFactor(v);
    else
    {
      error = "unknown setting " + n;
      return false;
    }
  }
  return true;
}

/// Reference lines of a surface (exact derivatives, 4e5-vertex grid mesh), computed once per run.
vtkPolyData* Reference(vtkAnalyticSurfaceFunction* f, const std::string& cacheDir)
{
  static std::map<std::string, vtkSmartPointer<vtkPolyData>> cache;
  vtkSmartPointer<vtkPolyData>& r = cache[f->GetSurfaceName()];
  if (r)
  {
    return r;
  }
  const std::string file =
    cacheDir.empty() ? "" : cacheDir + "/" + f->GetSurfaceName() + "-reference.vtp";
  if (!file.empty() && vtksys::SystemTools::FileExists(file))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    r = reader->GetOutput();
    return r;
  }
  r = vtkRidgeValleyAccuracy::ComputeReferenceLines(
    f, vtkAnalyticSurfaceMeshes::MakeMesh(f, 4e5, vtkAnalyticSurfaceMeshes::GRID));
  if (!file.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(r);
    writer->SetFileName(file.c_str());
    writer->Write();
  }
  return r;
}

struct Score
{
  double Precision[2] = { 0, 0 }, Recall[2] = { 0, 0 }; ///< ridges, valleys
  double Worst() const { return std::min({ Precision[0], Recall[0], Precision[1], Recall[1] }); }
};

Score Compare(vtkPolyData* lines, vtkPolyData* reference, double tolerance, double threshold)
{
  Score s;
  for (int type = 1; type <= 2; ++type)
  {
    double c[5];
    vtkRidgeValleyAccuracy::Compare(lines, reference, type, tolerance, threshold, threshold, c);
    s.Precision[type - 1] = c[0];
    s.Recall[type - 1] = c[1];
  }
  return s;
}

std::string Cell(const Score& s)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << s.Precision[0] << " / " << s.Recall[0] << ", "
     << s.Precision[1] << " / " << s.Recall[1];
  return os.str();
}

std::string Percent(double fraction)
{
  std::ostringstream os;
  os << std::setprecision(2) << fraction * 100 << " %";
  return os.str();
}

void WritePictures(const Options& o, const std::string& base, vtkPolyData* mesh,
  vtkPolyData* detected, vtkPolyData* reference)
{
  for (int which = 0; which < 2; ++which)
  {
    vtkNew<vtkThreshold> strong;
    strong->SetInputData(which ? reference : detected);
    strong->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkRidgeValleyArrayNames::Strength);
    strong->SetLowerThreshold(1.0);
    strong->SetUpperThreshold(1e300);
    vtkNew<vtkGeometryFilter> geometry;
    geometry->SetInputConnection(strong->GetOutputPort());
    geometry->Update();
    std::string error;
    const std::string file = o.Pictures + "/" + base + (which ? "-reference.png" : "-detected.png");
    if (!rvapp::RenderLines(mesh, geometry->GetOutput(), file, 700, 30.0, 20.0, error))
    {
      std::cerr << "ridgevalley-accuracy: " << file << ": " << error << "\n";
    }
  }
}

/// One run per matrix cell; calls visit(surface, function, mesh, triangulation, noise, seed).
template <typename Visit>
bool ForEachMesh(const Options& o, Visit visit)
{
  for (const std::string& name : o.Surfaces)
  {
    vtkNew<vtkAnalyticSurfaceFunction> f;
    if (!f->SetSurfaceByName(name.c_str()))
    {
      std::cerr << "ridgevalley-accuracy: unknown surface " << name << "\n";
      return false;
    }
    for (int t : o.Meshes)
      for (double size : o.Sizes)
        for (double noise : o.Noise)
          for (unsigned int seed : o.Seeds)
          {
            if (noise == 0.0 && seed != o.Seeds.front())
            {
              continue; // a clean mesh has no seed
            }
            vtkSmartPointer<vtkPolyData> mesh = vtkAnalyticSurfaceMeshes::MakeMesh(f, size, t);
            vtkImplicitSurfaceSource::AddNoise(mesh, noise, static_cast<int>(seed));
            if (!visit(name, f.Get(), mesh.Get(), t, noise, seed))
            {
              return false;
            }
          }
  }
  return true;
}

int RunLines(const Options& o, std::ostream& out)
{
  {
    vtkNew<vtkRidgeValleyLines> probe;
    std::string error;
    if (!Configure(o, probe, error))
    {
      std::cerr << "ridgevalley-accuracy: " << error << "\n";
      return 1;
    }
  }
  out << "| surface | mesh | vertices | noise | seed | filter's threshold T | at that T | T >= 1 | "
         "T >= 0.2 (clean) | seconds |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  double worstClean = 1.0, worstNoisy = 1.0;
  std::string worstCleanRow, worstNoisyRow;
  const bool ok = ForEachMesh(o,
    [&](const std::string& name, vtkAnalyticSurfaceFunction* f, vtkPolyData* mesh, int t,
      double noise, unsigned int seed)
    {
      vtkPolyData* reference = Reference(f, o.ReferenceCache);
      const double tolerance = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
      vtkNew<vtkRidgeValleyLines> lines;
      lines->SetInputData(mesh);
      std::string error;
      Configure(o, lines, error);
      const auto t0 = std::chrono::steady_clock::now();
      lines->Update();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // The threshold the filter applied (automatic by default: it depends on the noise decision),
      // then every line (only the strength stage re-runs) for the fixed thresholds.
      const double threshold =
        lines->GetOutput()
          ->GetFieldData()
          ->GetArray(vtkRidgeValleyArrayNames::StrengthThreshold)
          ->GetComponent(0, 0);
      const Score atDefault = Compare(lines->GetOutput(), reference, tolerance, threshold);
      lines->SetThreshold(0.0);
      lines->Update();
      vtkPolyData* detected = lines->GetOutput();
      const Score salient = Compare(detected, reference, tolerance, 1.0);
      std::ostringstream row;
      row << "| " << name << " | " << vtkAnalyticSurfaceMeshes::GetTriangulationName(t) << " | "
          << mesh->GetNumberOfPoints() << " | " << Percent(noise) << " | "
          << (noise > 0 ? std::to_string(seed) : "-") << " | " << threshold << " | "
          << Cell(atDefault) << " | "
          << Cell(salient) << " | ";
      double worst = std::min(atDefault.Worst(), salient.Worst());
      if (noise == 0.0)
      {
        const Score all = Compare(detected, reference, tolerance, 0.2);
        row << Cell(all);
        worst = std::min(worst, all.Worst());
      }
      else
      {
        row << "-";
      }
      row << " | " << std::fixed << std::setprecision(1) << seconds << " |";
      out << row.str() << std::endl;
      double& w = noise == 0.0 ? worstClean : worstNoisy;
      if (worst < w)
      {
        w = worst;
        (noise == 0.0 ? worstCleanRow : worstNoisyRow) = row.str();
      }
      if (!o.Pictures.empty())
      {
        std::ostringstream base;
        base << name << "-" << vtkAnalyticSurfaceMeshes::GetTriangulationName(t) << "-"
             << mesh->GetNumberOfPoints() << "-" << noise << "-" << seed;
        WritePictures(o, base.str(), mesh, detected, reference);
      }
      return true;
    });
  out << "\nLowest precision or recall: clean " << std::setprecision(2) << worstClean;
  out << ", noisy " << worstNoisy << ".\n";
  if (!worstCleanRow.empty())
  {
    out << "\nLowest clean row:\n\n" << worstCleanRow << "\n";
  }
  if (!worstNoisyRow.empty())
  {
    out << "\nLowest noisy row:\n\n" << worstNoisyRow << "\n";
  }
  return ok ? 0 : 1;
}

int RunFields(const Options& o, std::ostream& out)
{
  out << "| surface | mesh | vertices | noise | seed | k_max | k_min | e_max (median abs e) | e_min "
         "(median abs e) | wrong sign of e_max, e_min |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const bool ok = ForEachMesh(o,
    [&](const std::string& name, vtkAnalyticSurfaceFunction* f, vtkPolyData* mesh, int t,
      double noise, unsigned int seed)
    {
      vtkNew<vtkRidgeValleyLines> lines;
      lines->SetInputData(mesh);
      std::string error;
      Configure(o, lines, error);
      lines->Update();
      const vtkRidgeValleyAccuracy::FieldErrors e =
        vtkRidgeValleyAccuracy::CompareCurvatureFields(f, lines->GetCurvature()->GetOutput());
      out << std::setprecision(3) << "| " << name << " | "
          << vtkAnalyticSurfaceMeshes::GetTriangulationName(t) << " | " << mesh->GetNumberOfPoints()
          << " | " << Percent(noise) << " | " << (noise > 0 ? std::to_string(seed) : "-") << " | "
          << Percent(e.KMax) << " | " << Percent(e.KMin) << " | " << Percent(e.EMax) << " ("
          << e.MedianEMax << ") | " << Percent(e.EMin) << " (" << e.MedianEMin << ") | "
          << Percent(e.WrongSignEMax) << ", " << Percent(e.WrongSignEMin) << " |" << std::endl;
      return true;
    });
  return ok ? 0 : 1;
}

template <typename T, typename Parse>
bool ParseList(const std::string& text, std::vector<T>& out, Parse parse)
{
  out.clear();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    try
    {
      out.push_back(parse(item));
    }
    catch (const std::exception&)
    {
      return false;
    }
  }
  return !out.empty();
}
} // namespace

int main(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      std::cout << Usage;
      return 0;
    }
    if (a == "--fields")
    {
      o.Fields = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      std::cerr << "ridgevalley-accuracy: " << a << " needs a value (or is unknown)\n" << Usage;
      return 1;
    }
    const std::string v = argv[++i];
    bool good = true;
    if (a == "--surfaces")
      good = ParseList(v, o.Surfaces, [](const std::string& s) { return s; });
    else if (a == "--meshes")
      good = ParseList(v, o.Meshes,
        [](const std::string& s)
        {
          for (int t : { vtkAnalyticSurfaceMeshes::GRID, vtkAnalyticSurfaceMeshes::DECIMATED,
                 vtkAnalyticSurfaceMeshes::MARCHING_CUBES })
          {
            if (s == vtkAnalyticSurfaceMeshes::GetTriangulationName(t))
              return t;
          }
          throw std::invalid_argument(s);
        });
    else if (a == "--sizes")
      good = ParseList(v, o.Sizes, [](const std::string& s) { return std::stod(s); });
    else if (a == "--noise")
      good = ParseList(v, o.Noise, [](const std::string& s) { return std::stod(s); });
    else if (a == "--seeds")
      good = ParseList(v, o.Seeds,
        [](const std::string& s) { return static_cast<unsigned int>(std::stoul(s)); });
    else if (a == "--set")
    {
      const std::size_t eq = v.find('=');
      good = eq != std::string::npos;
      if (good)
      {
        try
        {
          o.Settings.emplace_back(v.substr(0, eq), std::stod(v.substr(eq + 1)));
        }
        catch (const std::exception&)
        {
          good = false;
        }
      }
    }
    else if (a == "--reference-cache")
      o.ReferenceCache = v;
    else if (a == "--pictures")
      o.Pictures = v;
    else if (a == "--markdown")
      o.Markdown = v;
    else if (a == "--threads")
      good = (o.Threads = std::atoi(v.c_str())) > 0;
    else
    {
      std::cerr << "ridgevalley-accuracy: unknown option " << a << "\n" << Usage;
      return 1;
    }
    if (!good)
    {
      std::cerr << "ridgevalley-accuracy: bad value for " << a << ": " << v << "\n";
      return 1;
    }
  }
  if (o.Surfaces.empty())
  {
    for (int k = 0; k < rv::NumberOfAnalyticSurfaces; ++k)
    {
      o.Surfaces.push_back(rv::AnalyticSurface::Name(static_cast<rv::AnalyticSurfaceKind>(k)));
    }
  }
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(o.Threads);
  std::ofstream file;
  if (!o.Markdown.empty())
  {
    file.open(o.Markdown);
    if (!file)
    {
      std::cerr << "ridgevalley-accuracy: cannot write " << o.Markdown << "\n";
      return 3;
    }
  }
  std::ostream& out = o.Markdown.empty() ? std::cout : file;
  const int status = o.Fields ? RunFields(o, out) : RunLines(o, out);
  if (!o.Markdown.empty() && !(file.flush()))
  {
    std::cerr << "ridgevalley-accuracy: writing " << o.Markdown << " failed\n";
    return 3;
  }
  return status;
}
