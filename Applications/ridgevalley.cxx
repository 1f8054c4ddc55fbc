// SPDX-License-Identifier: BSD-3-Clause
// ridgevalley: ridge and valley lines of a triangle mesh from the command line.
//
// A thin main over vtkTriangleMeshReader -> vtkRidgeValleyLines -> vtkXMLPolyDataWriter (+ rendering).
#include "rvLineFiles.h"
#include "rvOutputFile.h"
#include "rvRender.h"

#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkImplicitCurvature.h"
#include "vtkImplicitSurfaceSource.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeStrengthFilter.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyLines.h"
#include "vtkRidgeValleyMessages.h"
#include "vtkTriangleMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkVersion.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>
#include <unistd.h>

namespace
{
const char* Usage = R"(Usage: ridgevalley INPUT -o OUTPUT.vtp [options]
       ridgevalley --demo [-o OUTPUT.vtp] [--png FILE] [options]

Ridge (blue) and valley (red) lines of a triangle mesh by implicit surface fitting (Ohtake, Belyaev
and Seidel, SIGGRAPH 2004). INPUT: .ply (faces or triangle strips), .obj, .stl, .vtp, .vtk, .off.
OUTPUT: polylines with cell arrays FeatureType (1 ridge, 2 valley), Strength, LineId and point arrays
Curvature, Thickness, MeshEdge, EdgeParameter.

Options:
  -o, --output FILE     write the lines: .vtp (all arrays), .vtk (legacy), .obj (l polylines),
                        .ply (vertices with curvature, edges with type, line id and strength) or
                        .csv (one row per line point: LineId, FeatureType, Strength, x, y, z, Curvature)
  --threshold T         drop lines whose strength (integral of |k| ds) is below T (default: 0 on
                        a mesh taken as exact, 1 on a noise-adapted one; 0 keeps every line)
  --smoothing N         evaluate curvature on the fit without its N finest levels (default 0)
  --noise-adaptation M  auto (default): estimate the vertex noise after the fit and, if it is
                        above 4 % of the mesh spacing or does not shrink on a finer level
                        (marching cubes without projection, a scanner's texture), refit
                        smoother and trace on a coarser level chosen from it with the analytic
                        test (a clean mesh keeps the lines of off); off: take the mesh as exact;
                        on: adapt whatever the estimate (see vtkRidgeValleyLines)
  --noisy               the same as --noise-adaptation on
  --max-level N         cap the number of fitted levels (default 16)
  --ridges-only         only ridges
  --valleys-only        only valleys
  --derivative-test T   how a crossing is told a maximum or a minimum: either (default; the paper's
                        test (4) or the sign of the analytic de/dt), finite-difference (test (4)
                        alone) or analytic (de/dt alone); see vtkRidgeValleyExtractor
  --no-bridge-gaps      do not join line ends across single mesh edges (see vtkRidgeValleyExtractor)
  --threads N           threads (default: all cores)
  --png FILE            render mesh and lines to a PNG (needs an X display: xvfb-run -a ...)
  --view AZ,EL          for --png: azimuth and elevation in degrees from the mesh's front (default
                        30,20; front: along its axis of least spread, from its side with more lines)
  --fit FILE            also write the fitted implicit surface (.vtp, see vtkCSRBFImplicitFunction)
  --curvature FILE      also write the mesh with its curvature arrays (.vtp)
  --stats FILE          also write one row per line (.csv): LineId, FeatureType, Strength, length,
                        mean and max |k|, number of points
  --demo                run on the built-in example (the paper's Fig. 5 surface) and report accuracy
  --write-demo-mesh F   write the demo surface polygonised on a 60^3 grid (about 1e4 vertices) to F
                        (.ply or .vtp) and exit
  -q, --quiet           no progress, summary or warnings (errors only)
  -v, --verbose         also the fit's report per level (centres, support radius, CG iterations,
                        relative residual, seconds)
  --version             the version and exit
  -h, --help            this text
Options taking a value accept --option=value too.
Exit status: 0 success, 1 bad usage, 2 unreadable or unusable input, 3 processing failed.
)";

/// Routes VTK errors and warnings to stderr as one line each, and counts errors.
class CommandLineOutputWindow : public vtkOutputWindow
{
public:
  static CommandLineOutputWindow* New();
  vtkTypeMacro(CommandLineOutputWindow, vtkOutputWindow);
  int Errors = 0;
  void DisplayErrorText(const char* text) override
  {
    ++this->Errors;
    // An executive's "Algorithm ... returned failure for request: vtkInformation ..." follows the
    // algorithm's own error, which has been printed: not a second line.
    if (text && std::strstr(text, "returned failure for request"))
      return;
    std::cerr << "ridgevalley: error: " << Message(text) << "\n";
  }
  bool Quiet = false;
  void DisplayWarningText(const char* text) override
  {
    if (!this->Quiet)
      std::cerr << "ridgevalley: warning: " << Message(text) << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << text; }

private:
  static std::string Message(const char* text) { return vtkRidgeValleyMessages::Text(text); }
};
vtkStandardNewMacro(CommandLineOutputWindow);

struct Options
{
  std::string Input, Output, Png, Fit, Curvature, DemoMesh, Stats;
  double Threshold = -1.0; ///< < 0: vtkRidgeValleyLines' automatic threshold
  int Smoothing = 0;
  int MaxLevel = 16;
  bool Ridges = true, Valleys = true, Demo = false, Quiet = false, Verbose = false, BridgeGaps = true;
  int NoiseAdaptation = 1; // vtkRidgeValleyLines::NOISE_ADAPTATION_AUTO
  int Threads = 0;
  int DerivativeTest = 2; // vtkRidgeValleyExtractor::EITHER
  double Azimuth = 30.0, Elevation = 20.0;
};

bool Parse(int argc, char** argv, Options& o, std::string& error)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> const char*
    {
      if (i + 1 >= argc)
      {
        error = a + " needs " + what;
        return nullptr;
      }
      return argv[++i];
    };
    auto number = [&](const char* v, double& out)
    {
      char* end = nullptr;
      out = v ? std::strtod(v, &end) : 0.0;
      if (!v || end == v || *end || !std::isfinite(out))
      {
        error = a + ": not a finite number: " + (v ? v : "");
        return false;
      }
      return true;
    };
    // A value that must be one of the names ("a, b or c" in the messages).
    auto choice = [&](std::initializer_list<std::pair<const char*, int>> names, int& out)
    {
      std::string list;
      std::size_t k = 0;
      for (const auto& n : names)
      {
        list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + std::string(n.first);
        ++k;
      }
      const char* v = value(list.c_str());
      if (!v)
        return false;
      for (const auto& n : names)
      {
        if (std::string(v) == n.first)
        {
          out = n.second;
          return true;
        }
      }
      error = a + " must be " + list;
      return false;
    };
    double x;
    if (a == "-h" || a == "--help")
    {
      std::cout << Usage;
      std::exit(0);
    }
    else if (a == "--version")
    {
      std::cout << "ridgevalley " << RIDGEVALLEY_VERSION << " (VTK " << vtkVersion::GetVTKVersion()
                << ")\n";
      std::exit(0);
    }
    else if (a == "-o" || a == "--output")
    {
      const char* v = value("a file name");
      if (!v)
        return false;
      o.Output = v;
      if (!rvapp::IsLineFormat(o.Output))
      {
        error = "-o " + o.Output + ": unsupported extension (use .vtp, .vtk, .ply, .obj or .csv)";
        return false;
      }
    }
    else if (a == "--write-demo-mesh")
    {
      const char* v = value("a file name");
      if (!v)
        return false;
      o.DemoMesh = v;
    }
    else if (a == "--png" || a == "--fit" || a == "--curvature" || a == "--stats")
    {
      const char* v = value("a file name");
      if (!v)
        return false;
      (a == "--png" ? o.Png : a == "--fit" ? o.Fit : a == "--curvature" ? o.Curvature : o.Stats) = v;
    }
    else if (a == "--threshold")
    {
      if (!number(value("a number"), x) || x < 0)
        return error.empty() ? (error = "--threshold must be >= 0", false) : false;
      o.Threshold = x;
    }
    else if (a == "--smoothing" || a == "--max-level" || a == "--threads")
    {
      if (!number(value("a whole number"), x) || x < 0 || x != static_cast<int>(x))
        return error.empty() ? (error = a + " needs a whole number >= 0", false) : false;
      (a == "--smoothing" ? o.Smoothing : a == "--max-level" ? o.MaxLevel : o.Threads) =
        static_cast<int>(x);
    }
    else if (a == "--view")
    {
      const char* v = value("AZ,EL");
      if (!v || std::sscanf(v, "%lf,%lf", &o.Azimuth, &o.Elevation) != 2)
        return error.empty() ? (error = "--view needs AZ,EL", false) : false;
    }
    else if (a == "--ridges-only")
      o.Valleys = false;
    else if (a == "--valleys-only")
      o.Ridges = false;
    else if (a == "--derivative-test")
    {
      if (!choice({ { "either", 2 }, { "finite-difference", 0 }, { "analytic", 1 } }, o.DerivativeTest))
        return false;
    }
    else if (a == "--no-bridge-gaps")
      o.BridgeGaps = false;
    else if (a == "--noisy")
      o.NoiseAdaptation = 2;
    else if (a == "--noise-adaptation")
    {
      if (!choice({ { "auto", 1 }, { "on", 2 }, { "off", 0 } }, o.NoiseAdaptation))
        return false;
    }
    else if (a == "--demo")
      o.Demo = true;
    else if (a == "-q" || a == "--quiet")
      o.Quiet = true;
    else if (a == "-v" || a == "--verbose")
      o.Verbose = true;
    else if (!a.empty() && a[0] == '-')
    {
      error = "unknown option " + a;
      return false;
    }
    else if (o.Input.empty())
      o.Input = a;
    else
    {
      error = "more than one input file: " + o.Input + ", " + a;
      return false;
    }
  }
  if (!o.DemoMesh.empty())
  {
    return true;
  }
  if (!o.Ridges && !o.Valleys)
  {
    error = "--ridges-only and --valleys-only exclude each other";
    return false;
  }
  if (o.Demo && !o.Input.empty())
  {
    error = "--demo takes no input file";
    return false;
  }
  if (!o.Demo && o.Input.empty())
  {
    error = "no input file (or use --demo)";
    return false;
  }
  if (!o.Demo && o.Output.empty() && o.Png.empty())
  {
    error = "nothing to write: give -o OUTPUT.vtp and/or --png FILE";
    return false;
  }
  if (o.MaxLevel < 1 || o.MaxLevel > 20)
  {
    error = "--max-level must be 1..20";
    return false;
  }
  return true;
}

/// A one-line progress display on a terminal.
struct Progress
{
  bool Enabled = false;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  static void Callback(vtkObject*, unsigned long, void* client, void* call)
  {
    auto* self = static_cast<Progress*>(client);
    const double p = *static_cast<double*>(call);
    const char* stage = p < 0.5 ? "fitting" : p < 0.9 ? "curvature" : "tracing";
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - self->Start).count();
    std::fprintf(stderr, "\r%-10s %5.1f %%  %6.1f s", stage, 100.0 * p, s);
    std::fflush(stderr);
  }
};

/// The outputs of a run: none may be the input or another output, each must be writable. Exit
/// status 1 (usage) or 3 (cannot write), 0 if all is well.
int CheckOutputs(const Options& o)
{
  std::vector<std::pair<const char*, std::string>> outputs = { { "-o", o.Output }, { "--png", o.Png },
    { "--fit", o.Fit }, { "--curvature", o.Curvature }, { "--stats", o.Stats },
    { "--write-demo-mesh", o.DemoMesh } };
  for (std::size_t i = 0; i < outputs.size(); ++i)
  {
    const std::string& out = outputs[i].second;
    if (out.empty())
      continue;
    if (!o.Input.empty() && (out == o.Input || rvapp::SameFile(out, o.Input)))
    {
      std::cerr << "ridgevalley: " << outputs[i].first << " " << out
                << " is the input file: refusing to overwrite it\n";
      return 1;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (out == outputs[j].second || rvapp::SameFile(out, outputs[j].second))
      {
        std::cerr << "ridgevalley: " << outputs[j].first << " and " << outputs[i].first
                  << " name the same file " << out << "\n";
        return 1;
      }
    const std::string reason = rvapp::CheckWritable(out);
    if (!reason.empty())
    {
      std::cerr << "ridgevalley: error: cannot write " << out << ": " << reason << "\n";
      return 3;
    }
  }
  return 0;
}

/// The lines (distinct LineIds) of one type, their polylines (cells) and total length.
int CountLines(vtkPolyData* lines, int type, double& length, int& polylines)
{
  vtkDataArray* types = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::FeatureType);
  vtkDataArray* ids = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::LineId);
  length = 0.0;
  polylines = 0;
  if (!types || !ids)
    return 0;
  int maxId = -1, count = 0;
  std::vector<char> seen;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(types->GetComponent(c, 0)) != type)
      continue;
    ++polylines;
    const int id = static_cast<int>(ids->GetComponent(c, 0));
    if (id >= static_cast<int>(seen.size()))
      seen.resize(id + 1, 0);
    if (!seen[id])
    {
      seen[id] = 1;
      ++count;
    }
    maxId = std::max(maxId, id);
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(c, npts, pts);
    for (vtkIdType q = 0; q + 1 < npts; ++q)
    {
      double a[3], b[3];
      lines->GetPoint(pts[q], a);
      lines->GetPoint(pts[q + 1], b);
      length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  return count;
}
} // namespace

int main(int argc, char** argv)
{
  Options o;
  std::string error;
  // --option=value as --option value.
  std::vector<std::string> words;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    if (i > 0 && a.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      words.push_back(a.substr(0, eq));
      words.push_back(a.substr(eq + 1));
    }
    else
    {
      words.push_back(a);
    }
  }
  std::vector<char*> args;
  for (std::string& w : words)
    args.push_back(&w[0]);
  if (!Parse(static_cast<int>(args.size()), args.data(), o, error))
  {
    std::cerr << "ridgevalley: " << error << "\n(see ridgevalley --help)\n";
    return 1;
  }
  if (const int status = CheckOutputs(o))
    return status;
  if (!o.Png.empty() && !rvapp::HasDisplay())
  {
    std::cerr << "ridgevalley: error: cannot write " << o.Png << ": " << rvapp::NoDisplayReason << "\n";
    return 3;
  }
  vtkNew<CommandLineOutputWindow> messages;
  messages->Quiet = o.Quiet;
  vtkOutputWindow::SetInstance(messages);
  // Messages are printed once, by the output window above, not also by VTK's logger.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(o.Threads > 0 ? o.Threads : static_cast<int>(std::thread::hardware_concurrency()));

  if (!o.DemoMesh.empty())
  {
    vtkNew<vtkPolynomialImplicitFunction> surface;
    surface->SetToDodecahedronLike();
    vtkNew<vtkImplicitSurfaceSource> source;
    source->SetImplicitFunction(surface);
    source->SetSampleDimensions(60, 60, 60);
    source->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
    source->Update();
    const bool ply =
      o.DemoMesh.size() > 4 && o.DemoMesh.compare(o.DemoMesh.size() - 4, 4, ".ply") == 0;
    const bool ok = ply ? rvapp::WriteAtomically(o.DemoMesh,
                            [&](const std::string& temporary, std::string& reason)
                            {
                              vtkNew<vtkPLYWriter> writer;
                              writer->SetInputConnection(source->GetOutputPort());
                              writer->SetFileName(temporary.c_str());
                              writer->SetFileTypeToBinary();
                              return rvapp::RunWriter(writer, [&] { return writer->Write(); }, reason);
                            },
                            error)
                        : rvapp::WriteVTP(source->GetOutput(), o.DemoMesh, error);
    if (!ok)
    {
      std::cerr << "ridgevalley: error: " << error << "\n";
      return 3;
    }
    std::cout << "demo mesh (" << source->GetOutput()->GetNumberOfPoints() << " vertices) written to "
              << o.DemoMesh << "\n";
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkPolyData> mesh;
  vtkNew<vtkPolynomialImplicitFunction> demoSurface;
  if (o.Demo)
  {
    // The paper's Fig. 5 surface, polygonised (about 3.4e4 vertices).
    demoSurface->SetToDodecahedronLike();
    vtkNew<vtkImplicitSurfaceSource> source;
    source->SetImplicitFunction(demoSurface);
    source->SetSampleDimensions(110, 110, 110);
    source->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
    source->Update();
    mesh = source->GetOutput();
    if (o.Output.empty())
      o.Output = "fig5-lines.vtp";
  }
  else
  {
    vtkNew<vtkTriangleMeshReader> reader;
    reader->SetFileName(o.Input.c_str());
    reader->Update();
    mesh = reader->GetOutput();
    if (messages->Errors > 0 || mesh->GetNumberOfPoints() == 0)
    {
      if (messages->Errors == 0)
        std::cerr << "ridgevalley: error: " << o.Input << " holds no points\n";
      return 2;
    }
    if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
    {
      std::cerr << "ridgevalley: error: " << o.Input << " has no triangles (polygons or strips)\n";
      return 2;
    }
  }
  const double readSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  lines->SetThreshold(o.Threshold);
  lines->SetSmoothingLevels(o.Smoothing);
  lines->SetMaximumLevel(o.MaxLevel);
  lines->SetExtractRidges(o.Ridges);
  lines->SetExtractValleys(o.Valleys);
  lines->SetDerivativeTest(o.DerivativeTest);
  lines->SetBridgeGaps(o.BridgeGaps);
  lines->SetNoiseAdaptation(o.NoiseAdaptation);
  Progress progress;
  progress.Enabled = !o.Quiet && isatty(STDERR_FILENO);
  vtkNew<vtkCallbackCommand> progressCommand;
  progressCommand->SetCallback(&Progress::Callback);
  progressCommand->SetClientData(&progress);
  if (progress.Enabled)
    lines->AddObserver(vtkCommand::ProgressEvent, progressCommand);
  lines->Update();
  if (progress.Enabled)
    std::fprintf(stderr, "\r%40s\r", "");
  if (messages->Errors > 0)
  {
    std::cerr << "ridgevalley: no lines: the input cannot be processed (see the error above)\n";
    return 2;
  }
  const double totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkPolyData* result = lines->GetOutput();

  if (!o.Output.empty() && !rvapp::WriteLines(result, o.Output, error))
  {
    std::cerr << "ridgevalley: error: " << error << "\n";
    return 3;
  }
  const std::pair<const std::string*, vtkPolyData*> files[] = {
    { &o.Fit, lines->GetFitter()->GetOutput() }, { &o.Curvature, lines->GetCurvature()->GetOutput() } };
  for (const auto& file : files)
  {
    if (!file.first->empty() && !rvapp::WriteVTP(file.second, *file.first, error))
    {
      std::cerr << "ridgevalley: error: " << error << "\n";
      return 3;
    }
  }
  if (!o.Stats.empty() && !rvapp::WriteLineStatistics(result, o.Stats, error))
  {
    std::cerr << "ridgevalley: error: " << error << "\n";
    return 3;
  }
  // The threshold applied (the automatic one depends on the noise decision).
  vtkDataArray* applied = result->GetFieldData()->GetArray(vtkRidgeValleyArrayNames::StrengthThreshold);
  const double threshold = applied ? applied->GetComponent(0, 0) : o.Threshold;
  if (!o.Quiet)
  {
    double ridgeLength, valleyLength;
    int ridgePolylines, valleyPolylines;
    const int ridges = CountLines(result, vtkRidgeValleyArrayNames::Ridge, ridgeLength, ridgePolylines);
    const int valleys =
      CountLines(result, vtkRidgeValleyArrayNames::Valley, valleyLength, valleyPolylines);
    vtkCSRBFImplicitFunction* f = lines->GetFitter()->GetImplicitFunction();
    // The stages' wall times of this run (the fit's includes a noise-adapted refit).
    vtkDataArray* stages = result->GetFieldData()->GetArray(vtkRidgeValleyArrayNames::StageSeconds);
    auto stage = [stages](int k) { return stages ? stages->GetComponent(k, 0) : 0.0; };
    std::cout << (o.Demo ? "demo (Fig. 5 surface)" : o.Input) << ": " << mesh->GetNumberOfPoints()
              << " vertices; fit " << f->GetNumberOfLevels() << " levels, " << f->GetNumberOfCenters()
              << " centres; " << lines->GetCurvature()->GetNumberOfInvalidPoints()
              << " invalid vertices\n"
              << "  " << ridges << " ridge lines (" << ridgePolylines << " polylines, length "
              << ridgeLength << "), " << valleys << " valley lines (" << valleyPolylines
              << " polylines, length " << valleyLength << ") with strength >= " << threshold
              << (o.Threshold < 0.0 ? " (the default for this mesh)" : "") << "\n"
              << "  " << totalSeconds << " s: input " << readSeconds << " s, fit " << stage(0)
              << " s, curvature " << stage(1) << " s, lines " << stage(2) + stage(3) << " s\n";
    vtkFieldData* out = result->GetFieldData();
    if (vtkDataArray* noise = out->GetArray(vtkRidgeValleyArrayNames::NoiseEstimate))
    {
      const double sigma = noise->GetComponent(0, 0), h = noise->GetComponent(1, 0);
      const double coarse = noise->GetNumberOfTuples() > 2 ? noise->GetComponent(2, 0) : 0.0;
      std::cout << "  noise estimate " << sigma << " (" << (h > 0.0 ? sigma / h : 0.0)
                << " of the mean edge length; " << (sigma > 0.0 ? coarse / sigma : 0.0)
                << " times that on the next coarser level); traced on level "
                << out->GetArray(vtkRidgeValleyArrayNames::EvaluationLevel)->GetComponent(0, 0) << " of "
                << f->GetNumberOfLevels() << " (0: all)\n";
    }
    if (o.Verbose)
    {
      vtkFieldData* fit = lines->GetFitter()->GetOutput()->GetFieldData();
      namespace names = vtkRidgeValleyArrayNames;
      vtkDataArray* columns[] = { fit->GetArray(names::FitLevelCenters),
        fit->GetArray(names::FitLevelSupportRadius), fit->GetArray(names::FitLevelIterations),
        fit->GetArray(names::FitLevelResidual), fit->GetArray(names::FitLevelSeconds) };
      std::cout << "  level  centres  support radius  CG iterations  residual  seconds\n";
      const vtkIdType levels = columns[0] ? columns[0]->GetNumberOfTuples() : 0;
      for (vtkIdType k = 0; k < levels; ++k)
      {
        std::cout << "  " << k + 1;
        for (vtkDataArray* c : columns)
          std::cout << "  " << (c && k < c->GetNumberOfTuples() ? c->GetComponent(k, 0) : 0.0);
        std::cout << "\n";
      }
    }
    if (!o.Output.empty())
      std::cout << "  lines written to " << o.Output << "\n";
  }
  if (o.Demo && !o.Quiet)
  {
    // Accuracy against lines traced with the surface's exact derivatives on a finer mesh.
    vtkNew<vtkImplicitSurfaceSource> fine;
    fine->SetImplicitFunction(demoSurface);
    fine->SetSampleDimensions(200, 200, 200);
    fine->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
    fine->Update();
    vtkSmartPointer<vtkPolyData> reference =
      vtkRidgeValleyAccuracy::ComputeReferenceLines(demoSurface, fine->GetOutput());
    const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
    for (int type = 1; type <= 2; ++type)
    {
      if ((type == 1 && !o.Ridges) || (type == 2 && !o.Valleys))
        continue;
      double c[5];
      vtkRidgeValleyAccuracy::Compare(result, reference, type, tol, threshold, threshold, c);
      std::cout << "  accuracy of " << (type == 1 ? "ridges" : "valleys")
                << " against exact-derivative lines (tolerance 0.5 % of the diagonal): precision "
                << c[0] << ", recall " << c[1] << ", mean distance " << c[2] / tol * 0.5
                << " % of the diagonal\n";
    }
  }
  if (!o.Png.empty())
  {
    const bool ok = rvapp::WriteAtomically(o.Png,
      [&](const std::string& temporary, std::string& reason)
      { return rvapp::RenderLines(mesh, result, temporary, 1000, o.Azimuth, o.Elevation, reason); },
      error);
    if (!ok)
    {
      std::cerr << "ridgevalley: error: " << error << "\n";
      return 3;
    }
    if (!o.Quiet)
      std::cout << "  picture written to " << o.Png << "\n";
  }
  return 0;
}
