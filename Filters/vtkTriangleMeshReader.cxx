// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTriangleMeshReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include "rvMeshFile.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTriangleMeshReader);

namespace
{
std::string Extension(const std::string& name)
{
  std::string ext = vtksys::SystemTools::GetFilenameLastExtension(name);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// The whole file in memory, or false with the reason. Only regular files: a FIFO or a device
/// could be endless.
bool ReadBytes(const std::string& name, std::string& bytes, std::string& error)
{
  struct stat st;
  if (::stat(name.c_str(), &st) != 0)
  {
    error = std::strerror(errno);
    return false;
  }
  if (!S_ISREG(st.st_mode))
  {
    error = S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file";
    return false;
  }
  std::ifstream in(name, std::ios::binary);
  if (!in)
  {
    error = std::strerror(errno);
    return false;
  }
  try
  {
    bytes.resize(static_cast<std::size_t>(st.st_size));
  }
  catch (const std::exception&)
  {
    error = "too large to hold in memory (" + std::to_string(st.st_size) + " bytes)";
    return false;
  }
  in.read(&bytes[0], static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
  {
    error = "read error";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkIdTypeArray> IdArray(const std::vector<std::int64_t>& values)
{
  auto a = vtkSmartPointer<vtkIdTypeArray>::New();
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

void ToPolyData(const rv::MeshFileData& mesh, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  const vtkIdType n = static_cast<vtkIdType>(mesh.NumberOfPoints());
  if (mesh.SinglePrecision)
    points->SetDataTypeToFloat();
  else
    points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, &mesh.Points[3 * i]);
  out->SetPoints(points);
  if (!mesh.Normals.empty())
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    std::copy(mesh.Normals.begin(), mesh.Normals.end(), normals->GetPointer(0));
    out->GetPointData()->SetNormals(normals);
  }
  vtkNew<vtkCellArray> polys, strips;
  polys->SetData(IdArray(mesh.PolygonOffsets), IdArray(mesh.PolygonConnectivity));
  strips->SetData(IdArray(mesh.StripOffsets), IdArray(mesh.StripConnectivity));
  out->SetPolys(polys);
  out->SetStrips(strips);
}

/// .vtp: the counts its XML declares (NumberOfPoints, NumberOfPolys, ..., a DataArray's
/// NumberOfComponents times NumberOfTuples) must fit in the file, allowing for compression (up to
/// 10^4 entries per byte with a compressor, more than any of VTK's compressors reach; 1 without).
/// vtkXMLPolyDataReader aborts the process when an allocation of a declared count fails.
bool CheckXMLCounts(const std::string& bytes, std::string& error)
{
  const std::size_t appended = bytes.find("<AppendedData");
  const std::string xml = bytes.substr(0, appended == std::string::npos ? bytes.size() : appended);
  const bool compressed = xml.find("compressor=") != std::string::npos;
  const long double bound = static_cast<long double>(bytes.size()) * (compressed ? 1.0e4L : 1.0L);
  std::size_t tag = 0;
  while ((tag = xml.find('<', tag)) != std::string::npos)
  {
    const std::size_t close = std::min(xml.find('>', tag), xml.size());
    const std::string element = xml.substr(tag, close - tag);
    tag = close;
    long double components = 1.0L, tuples = 0.0L;
    std::size_t at = 0;
    while ((at = element.find("NumberOf", at)) != std::string::npos)
    {
      const std::size_t eq = element.find("=\"", at);
      if (eq == std::string::npos)
        break;
      const std::string name = element.substr(at, eq - at);
      at = eq + 2;
      const long double value = std::strtold(element.c_str() + at, nullptr);
      const long double entries = name == "NumberOfPoints" ? 3.0L * value : value;
      if (name == "NumberOfComponents")
        components = value;
      if (name == "NumberOfTuples")
        tuples = value;
      if (!(entries <= bound) || !(components * tuples <= bound))
      {
        error = "it declares " + name + "=\"" +
          element.substr(at, std::min<std::size_t>(element.find('"', at) - at, 24)) +
          "\", more than its " + std::to_string(bytes.size()) + " bytes can hold";
        return false;
      }
    }
  }
  return true;
}

/// Observer of a VTK reader's ErrorEvent: keeps the first message's text ("ERROR: In file, line N\n
/// vtkClass (0x...): text" -> "text").
void CaptureFirstMessage(vtkObject*, unsigned long, void* client, void* call)
{
  auto* first = static_cast<std::string*>(client);
  if (!first->empty() || !call)
    return;
  std::string text = static_cast<const char*>(call);
  const std::size_t colon = text.find("): ");
  if (colon != std::string::npos)
    text = text.substr(colon + 3);
  text = text.substr(0, text.find('\n'));
  *first = text.empty() ? "the file could not be read" : text;
}

/// Legacy .vtk: every count on a POINTS, cell or attribute line must fit in the file (an entry
/// takes at least one byte), so that vtkPolyDataReader never allocates for a count the file lies
/// about.
bool CheckLegacyCounts(const std::string& bytes, std::string& error)
{
  static const char* const keywords[] = { "POINTS", "VERTICES", "LINES", "POLYGONS",
    "TRIANGLE_STRIPS", "POINT_DATA", "CELL_DATA", "FIELD", "SCALARS", "NORMALS" };
  const long double size = static_cast<long double>(bytes.size());
  std::size_t p = 0;
  while (p < bytes.size())
  {
    std::size_t eol = bytes.find('\n', p);
    if (eol == std::string::npos)
      eol = bytes.size();
    const std::size_t length = std::min<std::size_t>(eol - p, 256);
    std::istringstream line(bytes.substr(p, length));
    p = eol + 1;
    std::string word;
    line >> word;
    if (std::find(std::begin(keywords), std::end(keywords), word) == std::end(keywords))
      continue;
    std::string token;
    while (line >> token)
    {
      if (token.empty() || !(std::isdigit(static_cast<unsigned char>(token[0])) || token[0] == '-'))
        continue;
      const long double count = std::strtold(token.c_str(), nullptr);
      const long double perEntry = word == "POINTS" ? 3.0L : 1.0L;
      if (count < 0.0L || count * perEntry > size)
      {
        error = "its " + word + " line declares " + token + " entries, more than the " +
          std::to_string(bytes.size()) + " bytes of the file can hold";
        return false;
      }
    }
  }
  return true;
}
} // namespace

vtkTriangleMeshReader::vtkTriangleMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

bool vtkTriangleMeshReader::IsSupported(const std::string& fileName)
{
  const std::string ext = Extension(fileName);
  return ext == ".ply" || ext == ".obj" || ext == ".stl" || ext == ".vtp" || ext == ".vtk" ||
    ext == ".off";
}

int vtkTriangleMeshReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Pieces are answered (in a distributed run ParaView asks every rank for its piece): piece 0 holds
  // the whole mesh, the others are empty, to be redistributed downstream (RedistributeDataSet).
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkTriangleMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // not piece 0: empty
  }
  const std::string& name = this->FileName;
  if (name.empty())
  {
    vtkErrorMacro("No file name set.");
    return 1;
  }
  if (!vtksys::SystemTools::FileExists(name))
  {
    vtkErrorMacro("Cannot read '" << name << "': no such file.");
    return 1;
  }
  const std::string ext = Extension(name);
  if (!IsSupported(name))
  {
    vtkErrorMacro("Cannot read '" << name << "': unknown extension '" << ext
                                  << "' (supported: .ply .obj .stl .vtp .vtk .off).");
    return 1;
  }
  std::string bytes, error;
  if (!ReadBytes(name, bytes, error))
  {
    vtkErrorMacro("Cannot read '" << name << "': " << error << ".");
    return 1;
  }
  if (ext == ".ply" || ext == ".off")
  {
    rv::MeshFileData mesh;
    const bool ok = ext == ".ply" ? rv::ReadPLY(bytes.data(), bytes.size(), mesh, error)
                                  : rv::ReadOFF(bytes.data(), bytes.size(), mesh, error);
    if (!ok)
    {
      vtkErrorMacro("Cannot read '" << name << "': " << error << ".");
      return 1;
    }
    ToPolyData(mesh, output);
  }
  else
  {
    if ((ext == ".vtk" && !CheckLegacyCounts(bytes, error)) ||
      (ext == ".vtp" && !CheckXMLCounts(bytes, error)))
    {
      vtkErrorMacro("Cannot read '" << name << "': " << error << ".");
      return 1;
    }
    bytes.clear();
    bytes.shrink_to_fit();
    vtkSmartPointer<vtkAlgorithm> reader;
    if (ext == ".obj")
    {
      auto r = vtkSmartPointer<vtkOBJReader>::New();
      r->SetFileName(name.c_str());
      reader = r;
    }
    else if (ext == ".stl")
    {
      auto r = vtkSmartPointer<vtkSTLReader>::New();
      r->SetFileName(name.c_str());
      reader = r;
    }
    else if (ext == ".vtp")
    {
      auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      r->SetFileName(name.c_str());
      reader = r;
    }
    else
    {
      auto r = vtkSmartPointer<vtkPolyDataReader>::New();
      r->SetFileName(name.c_str());
      reader = r;
    }
    // The VTK reader's errors (and its executive's) are caught here, and the first becomes this
    // reader's single error, so that a bad file gives one message.
    std::string first;
    vtkNew<vtkCallbackCommand> capture;
    capture->SetClientData(&first);
    capture->SetCallback(&CaptureFirstMessage);
    reader->AddObserver(vtkCommand::ErrorEvent, capture);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, capture);
    try
    {
      reader->Update();
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Cannot read '" << name << "': " << e.what() << ".");
      return 1;
    }
    if (!first.empty())
    {
      vtkErrorMacro("Cannot read '" << name << "': " << first);
      return 1;
    }
    vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (read)
    {
      output->ShallowCopy(read);
    }
  }
  if (output->GetNumberOfPoints() == 0)
  {
    output->Initialize();
    vtkErrorMacro("Cannot read '" << name << "': the file holds no points (or is not a valid "
                                  << ext << " file).");
  }
  return 1;
}

void vtkTriangleMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
