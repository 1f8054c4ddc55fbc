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

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <new>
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
  --max-level N         cap the number of fitted levels (default 20)
  --ridges-only         only ridges
  --valleys-only        only valleys
  --derivative-test T   how a crossing is told a maximum or a minimum: either (default; the paper's
                        test (4) or the sign of the analytic de/dt, and a line needs that sign at
                        one crossing at least), finite-difference (test (4) alone) or analytic
                        (de/dt alone); see vtkRidgeValleyExtractor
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
Exit status: 0 success, 1 bad usage, 2 unreadable or unusable input, 3 processing failed (also:
out of memory).
)";

/// Routes VTK errors and warnings to stderr as one line each, and counts errors.
class CommandLineOutputWindow : public vtkOutputWindow
{
public:
  static CommandLineOutputWindow* New();
  vtkTypeMacro(CommandLineOutputWindow, vtkOutputWindow);
  int Errors = 0;
  bool OutOfMemory = false; ///< an algorithm ran out of memory (vtkRidgeValleyGuard)
  void DisplayErrorText(const char* text) override
  {
    ++this->Errors;
    // An executive's "Algorithm ... returned failure for request: vtkInformation ..." follows the
    // algorithm's own error, which has been printed: not a second line.
    if (text && std::strstr(text, "returned failure for request"))
      return;
    const std::string message = Message(text);
    this->OutOfMemory = this->OutOfMemory || vtkRidgeValleyMessages::IsOutOfMemory(message);
    std::cerr << "ridgevalley: error: " << message << "\n";
  }
  /// After an out-of-memory error: says that no lines come of it (true), for exit status 3.
  bool EndedOutOfMemory() const
  {
    if (this->OutOfMemory)
      std::cerr << "ridgevalley: no lines: out of memory (see the error above)\n";
    return this->OutOfMemory;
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
  int MaxLevel = 20;
  bool Ridges = true, Valleys = true, Demo = false, Quiet = false, Verbose = false, BridgeGaps = true;
  int NoiseAdaptation = 1; // vtkRidgeValleyLines::NOISE_ADAPTATION_AUTO
  int Threads = 0;
  int DerivativeTest = 2; // vtkRidgeValleyExtractor::EITHER
  double Azimuth = 30.0, Elevation = 20.0;
};

/// What the options do not allow together (empty when all is well).
std::string CheckCombination(const Options& o)
{
  if (!o.DemoMesh.empty())
    return std::string();
  if (!o.Ridges && !o.Valleys)
    return "--ridges-only and --valleys-only exclude each other";
  if (o.Demo && !o.Input.empty())
    return "--demo takes no input file";
  if (!o.Demo && o.Input.empty())
    return "no input file (or use --demo)";
  if (!o.Demo && o.Output.empty() && o.Png.empty())
    return "nothing to write: give -o OUTPUT.vtp and/or --png FILE";
  if (o.MaxLevel < 1 || o.MaxLevel > 20)
    return "--max-level must be 1..20";
  return std::string();
}

/// A CLI11 check: the value is a finite number, at least `minimum`, a whole number if `whole`.
CLI::Validator Number(double minimum, bool whole)
{
  return CLI::Validator(
    [minimum, whole](std::string& v) -> std::string
    {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || end == v.c_str() || *end || !std::isfinite(x))
        return "not a finite number: " + v;
      if (whole && x != std::floor(x))
        return "needs a whole number >= " + std::to_string(static_cast<int>(minimum));
      if (x < minimum)
        return whole ? "needs a whole number >= " + std::to_string(static_cast<int>(minimum))
                     : "must be >= " + std::to_string(static_cast<int>(minimum));
      return std::string();
    },
    "");
}

/// A CLI11 check and conversion: one of the names ("must be a, b or c" otherwise).
CLI::Validator Choice(std::initializer_list<const char*> names)
{
  std::string list;
  std::vector<std::string> all(names.begin(), names.end());
  for (std::size_t k = 0; k < all.size(); ++k)
    list += (k == 0 ? "" : k + 1 == all.size() ? " or " : ", ") + all[k];
  return CLI::Validator(
    [all, list](std::string& v) -> std::string
    {
      return std::find(all.begin(), all.end(), v) != all.end() ? std::string() : "must be " + list;
    },
    "");
}

/// Reads the command line into `o` with CLI11. Returns -1 to go on, else the exit status (0 after
/// --help or --version, 1 on bad usage with the reason printed).
int Parse(int argc, char** argv, Options& o)
{
  CLI::App app;
  app.set_help_flag(); // the curated Usage text instead of CLI11's
  bool help = false, version = false, ridgesOnly = false, valleysOnly = false, noBridge = false,
       noisy = false;
  std::string threshold, smoothing, maxLevel, threads, view, derivativeTest, noiseAdaptation;
  app.add_flag("-h,--help", help);
  app.add_flag("--version", version);
  app.add_option("input", o.Input);
  app.add_option("-o,--output", o.Output)
    ->check(CLI::Validator(
      [](std::string& v) -> std::string
      {
        return rvapp::IsLineFormat(v)
          ? std::string()
          : v + ": unsupported extension (use .vtp, .vtk, .ply, .obj or .csv)";
      },
      ""));
  app.add_option("--write-demo-mesh", o.DemoMesh);
  app.add_option("--png", o.Png);
  app.add_option("--fit", o.Fit);
  app.add_option("--curvature", o.Curvature);
  app.add_option("--stats", o.Stats);
  app.add_option("--threshold", threshold)->check(Number(0.0, false));
  app.add_option("--smoothing", smoothing)->check(Number(0.0, true));
  app.add_option("--max-level", maxLevel)->check(Number(0.0, true));
  app.add_option("--threads", threads)->check(Number(0.0, true));
  app.add_option("--view", view)
    ->check(CLI::Validator(
      [](std::string& v) -> std::string
      {
        double az, el;
        char extra;
        return std::sscanf(v.c_str(), "%lf,%lf%c", &az, &el, &extra) == 2 ? std::string()
                                                                           : "needs AZ,EL";
      },
      ""));
  app.add_flag("--ridges-only", ridgesOnly);
  app.add_flag("--valleys-only", valleysOnly);
  app.add_option("--derivative-test", derivativeTest)
    ->check(Choice({ "either", "finite-difference", "analytic" }));
  app.add_flag("--no-bridge-gaps", noBridge);
  app.add_flag("--noisy", noisy);
  app.add_option("--noise-adaptation", noiseAdaptation)->check(Choice({ "auto", "on", "off" }));
  app.add_flag("--demo", o.Demo);
  app.add_flag("-q,--quiet", o.Quiet);
  app.add_flag("-v,--verbose", o.Verbose);
  std::string error;
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    error = e.what();
  }
  if (help)
  {
    std::cout << Usage;
    return 0;
  }
  if (version)
  {
    std::cout << "ridgevalley " << RIDGEVALLEY_VERSION << " (VTK " << vtkVersion::GetVTKVersion()
              << ")\n";
    return 0;
  }
  auto fail = [](const std::string& reason)
  {
    std::cerr << "ridgevalley: " << reason << "\n(see ridgevalley --help)\n";
    return 1;
  };
  if (!error.empty())
    return fail(error);
  // The values, checked above.
  if (!threshold.empty())
    o.Threshold = std::strtod(threshold.c_str(), nullptr);
  if (!smoothing.empty())
    o.Smoothing = std::atoi(smoothing.c_str());
  if (!maxLevel.empty())
    o.MaxLevel = std::atoi(maxLevel.c_str());
  if (!threads.empty())
    o.Threads = std::atoi(threads.c_str());
  if (!view.empty())
    std::sscanf(view.c_str(), "%lf,%lf", &o.Azimuth, &o.Elevation);
  o.Valleys = !ridgesOnly;
  o.Ridges = !valleysOnly;
  o.BridgeGaps = !noBridge;
  if (!derivativeTest.empty())
    o.DerivativeTest = derivativeTest == "either" ? 2 : derivativeTest == "analytic" ? 1 : 0;
  if (noisy)
    o.NoiseAdaptation = 2;
  if (!noiseAdaptation.empty())
    o.NoiseAdaptation = noiseAdaptation == "auto" ? 1 : noiseAdaptation == "on" ? 2 : 0;
  error = CheckCombination(o);
  return error.empty() ? -1 : fail(error);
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
/// The command line; main() adds the last word on running out of memory.
int Run(int argc, char** argv)
{
  Options o;
  if (const int status = Parse(argc, argv, o); status >= 0)
    return status;
  std::string error;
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
      return messages->EndedOutOfMemory() ? 3 : 2;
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
  if (messages->EndedOutOfMemory())
    return 3;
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
} // namespace

int main(int argc, char** argv)
{
  // The filters report running out of memory as their error (vtkRidgeValleyGuard), writes as a
  // failed write; this is for the rest (comparisons, statistics, the picture's rendering).
  try
  {
    return Run(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "ridgevalley: error: " << vtkRidgeValleyMessages::OutOfMemory << "\n";
    return 3;
  }
}
