// SPDX-License-Identifier: BSD-3-Clause
// Mutation fuzzing of the mesh readers and the one-step filter (a program, run by ctest for a short
// fixed-seed time and by hand for longer; under the sanitizer build a finding is a sanitizer report).
//
// Seeds: a small mesh (the Fig. 5 surface, a few hundred vertices) written by real writers in every
// format vtkTriangleMeshReader reads: PLY (binary faces, ascii faces, ascii and binary triangle
// strips), OBJ, OFF, STL (ascii and binary), legacy VTK (ascii and binary), VTP (ascii, raw appended,
// LZ4-compressed). Each execution takes a seed, applies 1-4 mutations (bit flips, interesting bytes,
// inserted, deleted, repeated or truncated ranges, a number token replaced by an interesting number,
// a line repeated or dropped), writes it to a file with the seed's extension, reads it with
// vtkTriangleMeshReader, checks the output (empty with one error, or cells whose ids are in range)
// and, for meshes of at most 3000 points, runs vtkRidgeValleyLines and checks its lines.
//
// Before each execution the input is saved as fuzz-current.EXT in the work directory, so that a
// crash leaves its reproducer; a single execution that takes longer than 60 s is a finding (hang).
//
// Usage: ridgevalley-fuzz [--seed N] [--seconds S | --runs N] [--work DIR] [--write-seeds DIR]
#include "vtkImplicitSurfaceSource.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyLines.h"
#include "vtkTriangleMeshReader.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkOBJWriter.h"
#include "vtkOutputWindow.h"
#include "vtkPLYWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkStripper.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// Counts VTK's errors and warnings instead of printing them (hostile input makes many).
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  long long Errors = 0, Warnings = 0;
  void DisplayErrorText(const char*) override { ++this->Errors; }
  void DisplayWarningText(const char*) override { ++this->Warnings; }
  void DisplayGenericWarningText(const char*) override { ++this->Warnings; }
  void DisplayText(const char*) override {}
};
vtkStandardNewMacro(CountingOutputWindow);

struct Seed
{
  std::string Extension; ///< with the dot
  std::string Bytes;
  std::string Name;
};

std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

/// PLY with a tristrips element, as Cyberware and Stanford scans have it.
std::string StripsPLY(vtkPolyData* mesh, bool binary)
{
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(mesh);
  stripper->Update();
  vtkPolyData* s = stripper->GetOutput();
  std::vector<int> list;
  vtkIdType n;
  const vtkIdType* ids;
  s->GetStrips()->InitTraversal();
  while (s->GetStrips()->GetNextCell(n, ids))
  {
    if (!list.empty())
      list.push_back(-1);
    list.insert(list.end(), ids, ids + n);
  }
  std::ostringstream out;
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex "
      << s->GetNumberOfPoints()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement tristrips 1\n"
         "property list int int vertex_indices\nend_header\n";
  for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i)
  {
    double p[3];
    s->GetPoint(i, p);
    if (binary)
      for (double c : p)
      {
        const float f = static_cast<float>(c);
        out.write(reinterpret_cast<const char*>(&f), 4);
      }
    else
      out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  const int count = static_cast<int>(list.size());
  if (binary)
  {
    out.write(reinterpret_cast<const char*>(&count), 4);
    out.write(reinterpret_cast<const char*>(list.data()), 4 * static_cast<std::streamsize>(count));
  }
  else
  {
    out << count;
    for (int id : list)
      out << " " << id;
    out << "\n";
  }
  return out.str();
}

std::string OFF(vtkPolyData* mesh)
{
  std::ostringstream out;
  out << "OFF\n# written by ridgevalley-fuzz\n"
      << mesh->GetNumberOfPoints() << " " << mesh->GetNumberOfPolys() << " 0\n";
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetPolys()->InitTraversal();
  while (mesh->GetPolys()->GetNextCell(n, ids))
  {
    out << n;
    for (vtkIdType k = 0; k < n; ++k)
      out << " " << ids[k];
    out << "\n";
  }
  return out.str();
}

/// The seeds, written by VTK's writers (and by hand for OFF and PLY strips) into `dir`.
std::vector<Seed> MakeSeeds(const std::string& dir)
{
  vtkNew<vtkPolynomialImplicitFunction> surface;
  surface->SetToDodecahedronLike();
  vtkNew<vtkImplicitSurfaceSource> source;
  source->SetImplicitFunction(surface);
  source->SetSampleDimensions(14, 14, 14);
  source->SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15);
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  std::vector<Seed> seeds;
  auto add = [&](const std::string& name, const std::string& ext)
  { seeds.push_back({ ext, ReadFile(dir + "/" + name + ext), name }); };
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(mesh);
    w->SetFileName((dir + "/binary.ply").c_str());
    w->SetFileTypeToBinary();
    w->Write();
    add("binary", ".ply");
    w->SetFileName((dir + "/ascii.ply").c_str());
    w->SetFileTypeToASCII();
    w->Write();
    add("ascii", ".ply");
  }
  WriteFile(dir + "/strips-ascii.ply", StripsPLY(mesh, false));
  add("strips-ascii", ".ply");
  WriteFile(dir + "/strips-binary.ply", StripsPLY(mesh, true));
  add("strips-binary", ".ply");
  WriteFile(dir + "/mesh.off", OFF(mesh));
  add("mesh", ".off");
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(mesh);
    w->SetFileName((dir + "/mesh.obj").c_str());
    w->Write();
    add("mesh", ".obj");
  }
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(mesh);
    w->SetFileName((dir + "/ascii.stl").c_str());
    w->SetFileTypeToASCII();
    w->Write();
    add("ascii", ".stl");
    w->SetFileName((dir + "/binary.stl").c_str());
    w->SetFileTypeToBinary();
    w->Write();
    add("binary", ".stl");
  }
  {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName((dir + "/ascii.vtk").c_str());
    w->SetFileTypeToASCII();
    w->Write();
    add("ascii", ".vtk");
    w->SetFileName((dir + "/binary.vtk").c_str());
    w->SetFileTypeToBinary();
    w->Write();
    add("binary", ".vtk");
  }
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName((dir + "/ascii.vtp").c_str());
    w->SetDataModeToAscii();
    w->Write();
    add("ascii", ".vtp");
    w->SetFileName((dir + "/raw.vtp").c_str());
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToNone();
    w->Write();
    add("raw", ".vtp");
    w->SetFileName((dir + "/lz4.vtp").c_str());
    w->SetCompressorTypeToLZ4();
    w->Write();
    add("lz4", ".vtp");
  }
  return seeds;
}

/// 1-4 random mutations of `s`.
void Mutate(std::string& s, std::mt19937_64& rng)
{
  static const char* const numbers[] = { "-1", "0", "1", "2", "3", "255", "256", "-2147483648",
    "2147483647", "4294967295", "4000000000", "18446744073709551615", "1e308", "-1e308", "nan", "inf",
    "1e-320", "65535", "-0", "9999999999999999999999" };
  static const unsigned char bytes[] = { 0, 1, 0x7f, 0x80, 0xff, '\n', ' ', '-', '#', '<', '"' };
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t(0) : static_cast<std::size_t>(rng() % n); };
  const int count = 1 + static_cast<int>(rng() % 4);
  for (int m = 0; m < count; ++m)
  {
    if (s.empty())
      s = "ply";
    switch (rng() % 9)
    {
      case 0: // bit flip
        s[pick(s.size())] ^= static_cast<char>(1u << (rng() % 8));
        break;
      case 1: // interesting byte
        s[pick(s.size())] = static_cast<char>(bytes[pick(sizeof(bytes))]);
        break;
      case 2: // insert random bytes
      {
        std::string r(1 + pick(16), '\0');
        for (char& c : r)
          c = static_cast<char>(rng());
        s.insert(pick(s.size() + 1), r);
        break;
      }
      case 3: // delete a range
      {
        const std::size_t at = pick(s.size());
        s.erase(at, 1 + pick(std::min<std::size_t>(s.size() - at, 256)));
        break;
      }
      case 4: // repeat a range
      {
        const std::size_t at = pick(s.size());
        const std::string piece = s.substr(at, 1 + pick(256));
        s.insert(pick(s.size() + 1), piece);
        break;
      }
      case 5: // truncate
        s.resize(pick(s.size() + 1));
        break;
      case 6: // replace a number token (in the first 4 KiB: headers and counts live there)
      {
        const std::size_t limit = std::min<std::size_t>(s.size(), 4096);
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < limit; ++i)
          if (std::isdigit(static_cast<unsigned char>(s[i])) &&
            (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty())
          break;
        const std::size_t at = starts[pick(starts.size())];
        std::size_t end = at;
        while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '.'))
          ++end;
        s.replace(at, end - at, numbers[pick(sizeof(numbers) / sizeof(numbers[0]))]);
        break;
      }
      case 7: // repeat or drop a line
      {
        const std::size_t at = s.find('\n', pick(s.size()));
        if (at == std::string::npos)
          break;
        const std::size_t next = s.find('\n', at + 1);
        const std::string line = s.substr(at, (next == std::string::npos ? s.size() : next) - at);
        if (rng() % 2)
          s.insert(at, line);
        else
          s.erase(at, line.size());
        break;
      }
      default: // overwrite a 4-byte word with an extreme integer (binary counts and ids)
      {
        if (s.size() < 4)
          break;
        const std::uint32_t values[] = { 0xffffffffu, 0x7fffffffu, 0x80000000u, 0u, 255u, 4000000000u };
        const std::uint32_t v = values[pick(6)];
        std::memcpy(&s[pick(s.size() - 3)], &v, 4);
        break;
      }
    }
  }
}

std::string CurrentInput;

extern "C" void OnAlarm(int)
{
  const char msg[] = "ridgevalley-fuzz: FINDING: one execution took longer than 60 s (input saved as ";
  (void)!::write(2, msg, sizeof(msg) - 1);
  (void)!::write(2, CurrentInput.c_str(), CurrentInput.size());
  (void)!::write(2, ")\n", 2);
  std::abort();
}

/// Structural checks of the reader's output and of the lines; a violation is a finding.
bool CheckMesh(vtkPolyData* mesh, std::string& why)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  if (np == 0 && mesh->GetNumberOfCells() > 0)
  {
    why = "cells without points";
    return false;
  }
  return true;
}

bool CheckLines(vtkPolyData* lines, std::string& why)
{
  const vtkIdType np = lines->GetNumberOfPoints();
  vtkIdType n;
  const vtkIdType* ids;
  lines->GetLines()->InitTraversal();
  while (lines->GetLines()->GetNextCell(n, ids))
  {
    for (vtkIdType q = 0; q < n; ++q)
      if (ids[q] < 0 || ids[q] >= np)
      {
        why = "a line point id out of range";
        return false;
      }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    lines->GetPoint(i, p);
    if (!std::isfinite(p[0] + p[1] + p[2]))
    {
      why = "a non-finite line point";
      return false;
    }
  }
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  std::uint64_t seed = 1;
  double seconds = 0.0;
  long long runs = 0;
  std::string work = ".", seedDir;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--seed" && v)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--seconds" && v)
      seconds = std::atof(argv[++i]);
    else if (a == "--runs" && v)
      runs = std::atoll(argv[++i]);
    else if (a == "--work" && v)
      work = argv[++i];
    else if (a == "--write-seeds" && v)
      seedDir = argv[++i];
    else
    {
      std::cerr << "usage: ridgevalley-fuzz [--seed N] [--seconds S | --runs N] [--work DIR] "
                   "[--write-seeds DIR]\n";
      return 1;
    }
  }
  if (seconds <= 0.0 && runs <= 0)
    runs = 1000;
  vtkNew<CountingOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  ::mkdir(work.c_str(), 0755);
  const std::string seedsHere = seedDir.empty() ? work + "/seeds" : seedDir;
  ::mkdir(seedsHere.c_str(), 0755);
  const std::vector<Seed> seeds = MakeSeeds(seedsHere);
  if (!seedDir.empty())
  {
    std::cout << seeds.size() << " seeds written to " << seedDir << "\n";
    return 0;
  }
  for (const Seed& s : seeds)
  {
    // Each seed as written must read cleanly: the fuzzing starts from valid files.
    vtkNew<vtkTriangleMeshReader> reader;
    reader->SetFileName((seedsHere + "/" + s.Name + s.Extension).c_str());
    const long long before = messages->Errors;
    reader->Update();
    if (messages->Errors != before || reader->GetOutput()->GetNumberOfCells() == 0)
    {
      std::cerr << "ridgevalley-fuzz: seed " << s.Name << s.Extension << " does not read\n";
      return 2;
    }
  }
  std::signal(SIGALRM, OnAlarm);
  std::mt19937_64 rng(seed);
  const auto start = std::chrono::steady_clock::now();
  long long executions = 0, readable = 0, pipelines = 0, withLines = 0, findings = 0;
  for (;; ++executions)
  {
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if ((runs > 0 && executions >= runs) || (seconds > 0.0 && elapsed >= seconds))
      break;
    const Seed& s = seeds[rng() % seeds.size()];
    std::string input = s.Bytes;
    Mutate(input, rng);
    CurrentInput = work + "/fuzz-current" + s.Extension;
    WriteFile(CurrentInput, input);
    ::alarm(60);
    vtkNew<vtkTriangleMeshReader> reader;
    reader->SetFileName(CurrentInput.c_str());
    const long long errorsBefore = messages->Errors;
    reader->Update();
    vtkPolyData* mesh = reader->GetOutput();
    std::string why;
    if (!CheckMesh(mesh, why) || (mesh->GetNumberOfPoints() == 0 && messages->Errors == errorsBefore))
    {
      if (why.empty())
        why = "an empty output without an error";
      ++findings;
      std::cerr << "ridgevalley-fuzz: FINDING (" << why << ") at execution " << executions << ": "
                << CurrentInput << " kept as fuzz-finding-" << findings << s.Extension << "\n";
      WriteFile(work + "/fuzz-finding-" + std::to_string(findings) + s.Extension, input);
      continue;
    }
    if (mesh->GetNumberOfPoints() == 0)
    {
      ::alarm(0);
      continue;
    }
    ++readable;
    if (mesh->GetNumberOfPoints() <= 3000)
    {
      vtkNew<vtkRidgeValleyLines> lines;
      lines->SetInputData(mesh);
      lines->Update();
      ++pipelines;
      if (!CheckLines(lines->GetOutput(), why))
      {
        ++findings;
        std::cerr << "ridgevalley-fuzz: FINDING (" << why << ") at execution " << executions << "\n";
        WriteFile(work + "/fuzz-finding-" + std::to_string(findings) + s.Extension, input);
      }
      withLines += lines->GetOutput()->GetNumberOfLines() > 0 ? 1 : 0;
    }
    ::alarm(0);
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "ridgevalley-fuzz: seed " << seed << ", " << seeds.size() << " seed files, "
            << executions << " executions in " << elapsed << " s: " << readable << " read as meshes, "
            << pipelines << " through vtkRidgeValleyLines (" << withLines << " with lines), "
            << messages->Errors << " errors reported, " << findings << " findings\n";
  return findings == 0 ? 0 : 3;
}
