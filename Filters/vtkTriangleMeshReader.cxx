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
#include "vtkLogger.h"
#include "vtkOutputWindow.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkRidgeValleyGuard.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include "rvMeshFile.h"
#include "vtkRidgeValleyMessages.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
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

/// True for a regular file (a FIFO or a device could be endless), with its size; else the reason.
bool IsRegularFile(const std::string& name, std::size_t& size, std::string& error)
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
  size = static_cast<std::size_t>(st.st_size);
  return true;
}

/// The whole of a regular file in memory, or false with the reason.
bool ReadBytes(const std::string& name, std::string& bytes, std::string& error)
{
  std::size_t size = 0;
  if (!IsRegularFile(name, size, error))
  {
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
    bytes.resize(size); // std::bad_alloc goes to RequestData's guard: "Out of memory"
  }
  catch (const std::length_error&)
  {
    error = "too large to hold in memory (" + std::to_string(size) + " bytes)";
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

/// The value of attribute `name` in an XML start tag, or empty.
std::string Attribute(const std::string& element, const std::string& name)
{
  std::size_t at = 0;
  const std::string key = name + "=\"";
  while ((at = element.find(key, at)) != std::string::npos)
  {
    if (at == 0 || std::isspace(static_cast<unsigned char>(element[at - 1])))
    {
      const std::size_t start = at + key.size();
      const std::size_t end = element.find('"', start);
      return end == std::string::npos ? std::string() : element.substr(start, end - start);
    }
    at += key.size();
  }
  return std::string();
}

/// .vtp with raw appended data: every appended array's header (its byte count, or with a
/// compressor its block count, block sizes and compressed sizes) must be consistent and lie,
/// with the bytes it announces, inside the file. vtkXMLDataParser reads past its buffers otherwise
/// (SIGSEGV in ReadBlock on a corrupted block header).
bool CheckXMLAppended(const std::string& bytes, std::string& error)
{
  const std::size_t appended = bytes.find("<AppendedData");
  if (appended == std::string::npos)
    return true;
  const std::size_t tagEnd = bytes.find('>', appended);
  if (tagEnd == std::string::npos)
  {
    error = "its AppendedData element is not closed";
    return false;
  }
  if (Attribute(bytes.substr(appended, tagEnd - appended), "encoding") != "raw")
    return true; // base64: decoded and checked by the XML parser
  const std::size_t underscore = bytes.find('_', tagEnd);
  if (underscore == std::string::npos)
  {
    error = "its appended data has no '_' marker";
    return false;
  }
  const std::size_t data = underscore + 1;
  const std::size_t fileStart = bytes.find("<VTKFile");
  const std::string file =
    fileStart == std::string::npos ? std::string() : bytes.substr(fileStart, bytes.find('>', fileStart) - fileStart);
  const std::size_t word = Attribute(file, "header_type") == "UInt64" ? 8 : 4;
  const bool compressed = !Attribute(file, "compressor").empty();
  const bool swap = Attribute(file, "byte_order") == "BigEndian";
  const std::size_t available = bytes.size() - data;
  auto read = [&](std::size_t at, unsigned long long& v)
  {
    if (at > available || word > available - at)
      return false;
    unsigned char b[8] = { 0 };
    std::memcpy(b, bytes.data() + data + at, word);
    if (swap)
      std::reverse(b, b + word);
    v = 0;
    for (std::size_t k = word; k-- > 0;)
      v = (v << 8) | b[k];
    return true;
  };
  std::size_t tag = 0;
  while ((tag = bytes.find("<DataArray", tag)) != std::string::npos && tag < appended)
  {
    const std::size_t close = bytes.find('>', tag);
    const std::string element = bytes.substr(tag, close - tag);
    tag = close;
    if (Attribute(element, "format") != "appended")
      continue;
    const std::string offsetText = Attribute(element, "offset");
    char* end = nullptr;
    const unsigned long long offset = std::strtoull(offsetText.c_str(), &end, 10);
    const std::string name = Attribute(element, "Name");
    auto bad = [&](const std::string& what)
    {
      error = "the appended data of its array '" + name + "' " + what;
      return false;
    };
    if (offsetText.empty() || *end || offset >= available)
      return bad("starts outside the file (offset '" + offsetText + "')");
    unsigned long long total = 0;
    if (!compressed)
    {
      unsigned long long size;
      if (!read(offset, size) || size > available - offset - word)
        return bad("is larger than the file");
      continue;
    }
    unsigned long long blocks, blockSize, lastSize;
    if (!read(offset, blocks) || !read(offset + word, blockSize) || !read(offset + 2 * word, lastSize))
      return bad("has a truncated header");
    if (blocks > available / word || (blocks > 0 && (blockSize == 0 || blockSize > (1ull << 31))) ||
      lastSize > blockSize)
      return bad("has an inconsistent block header");
    total = (3 + blocks) * word;
    for (unsigned long long b = 0; b < blocks; ++b)
    {
      unsigned long long size;
      if (!read(offset + (3 + b) * word, size) || size > blockSize + blockSize / 8 + 1024)
        return bad("has an inconsistent block header");
      total += size;
    }
    if (total > available - offset)
      return bad("is larger than the file");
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
  const std::string text = vtkRidgeValleyMessages::Text(static_cast<const char*>(call));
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
/// The child process's output window: keeps the first error, prints nothing.
class FirstErrorWindow : public vtkOutputWindow
{
public:
  static FirstErrorWindow* New();
  vtkTypeMacro(FirstErrorWindow, vtkOutputWindow);
  std::string First;
  void DisplayErrorText(const char* text) override
  {
    if (this->First.empty())
      CaptureFirstMessage(nullptr, 0, &this->First, const_cast<char*>(text));
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(FirstErrorWindow);

/// Runs `reader` (file name set) and returns its first error message, or empty.
std::string RunReader(vtkAlgorithm* reader)
{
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
    first = e.what();
  }
  return first;
}

bool WriteAll(int fd, const char* data, std::size_t size)
{
  while (size > 0)
  {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/**
 * VTK's readers are not hardened against hostile files: on corrupt data they can read out of
 * bounds or abort the process (vtkXMLPolyDataReader on corrupted cell offsets or block headers).
 * So they run in a child process: it reads the file and writes its output as VTK XML with raw
 * appended data (exact: the same points, cells and arrays) to a temporary file, which is read back
 * and removed, and its error message, if any, through a pipe; a child that dies or fails is this
 * reader's error, and the calling process goes on.
 */
bool ReadInChildProcess(vtkAlgorithm* reader, vtkPolyData* output, std::string& error)
{
  // The mesh comes back through a temporary file (VTK's string streams are several times slower
  // than its file I/O for meshes of millions of points), the child's message through a pipe.
  const char* tmp = std::getenv("TMPDIR");
  std::string name = std::string(tmp && *tmp ? tmp : "/tmp") + "/ridgevalley-read-XXXXXX";
  std::vector<char> pattern(name.begin(), name.end());
  pattern.push_back('\0');
  const int file = ::mkstemp(pattern.data());
  if (file < 0)
  {
    error = std::string("cannot make a temporary file for the reader (") + std::strerror(errno) + ")";
    return false;
  }
  ::close(file);
  const std::string temporary(pattern.data());
  struct RemoveAtEnd
  {
    const std::string& Path;
    ~RemoveAtEnd() { ::unlink(this->Path.c_str()); }
  } remove{ temporary };
  int fds[2];
  if (::pipe(fds) != 0)
  {
    error = std::string("cannot start the reader process (") + std::strerror(errno) + ")";
    return false;
  }
  const pid_t pid = ::fork();
  if (pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    error = std::string("cannot start the reader process (") + std::strerror(errno) + ")";
    return false;
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    // Nothing of the child reaches the terminal (a sanitizer's report of an allocation VTK
    // attempts from a corrupt count included): its outcome is its message or its exit status.
    const int devNull = ::open("/dev/null", O_WRONLY);
    if (devNull >= 0)
      ::dup2(devNull, STDERR_FILENO);
    vtkNew<FirstErrorWindow> window;
    vtkOutputWindow::SetInstance(window);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    std::string message = RunReader(reader);
    if (message.empty())
      message = window->First;
    vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    char points = 0;
    if (message.empty() && read && read->GetNumberOfPoints() > 0)
    {
      // VTK XML with raw appended data: exact (the same points, cells and arrays) and fast.
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(read);
      writer->SetFileName(temporary.c_str());
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      writer->SetCompressorTypeToNone();
      writer->SetHeaderTypeToUInt64();
      if (writer->Write() != 1 || writer->GetErrorCode() != 0)
        message = "cannot write the temporary file " + temporary;
      points = 1;
    }
    const std::uint64_t length = message.size();
    const bool ok = WriteAll(fds[1], &points, 1) &&
      WriteAll(fds[1], reinterpret_cast<const char*>(&length), sizeof(length)) &&
      WriteAll(fds[1], message.data(), message.size());
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  std::string received;
  char buffer[4096];
  for (;;)
  {
    const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    received.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  std::uint64_t length = 0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.size() < 1 + sizeof(length))
  {
    error = "VTK's reader failed on this file (" +
      (WIFSIGNALED(status) ? "it ended with signal " + std::to_string(WTERMSIG(status))
                           : "it ended with status " + std::to_string(WEXITSTATUS(status))) +
      ")";
    return false;
  }
  std::memcpy(&length, received.data() + 1, sizeof(length));
  if (length != received.size() - 1 - sizeof(length))
  {
    error = "VTK's reader failed on this file";
    return false;
  }
  if (length > 0)
  {
    error = received.substr(1 + sizeof(length));
    return false;
  }
  if (received[0] == 0)
  {
    return true; // no points: reported by the caller
  }
  vtkNew<vtkXMLPolyDataReader> back;
  back->SetFileName(temporary.c_str());
  back->Update();
  output->ShallowCopy(back->GetOutput());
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

namespace
{
/// VTK's reader for .obj, .stl, .vtp or (otherwise) legacy .vtk, set to the file.
vtkSmartPointer<vtkAlgorithm> MakeVTKReader(const std::string& ext, const std::string& name)
{
  if (ext == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  auto r = vtkSmartPointer<vtkPolyDataReader>::New();
  r->SetFileName(name.c_str());
  return r;
}
} // namespace

int vtkTriangleMeshReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); });
}

int vtkTriangleMeshReader::Process(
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
  // The bytes are read where they are checked here (.ply .off, and the counts of .vtk .vtp);
  // .obj and .stl go to VTK's readers unread.
  std::string bytes, error;
  std::size_t size = 0;
  const bool checked = ext == ".ply" || ext == ".off" || ext == ".vtk" || ext == ".vtp";
  if (checked ? !ReadBytes(name, bytes, error) : !IsRegularFile(name, size, error))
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
      (ext == ".vtp" && (!CheckXMLCounts(bytes, error) || !CheckXMLAppended(bytes, error))))
    {
      vtkErrorMacro("Cannot read '" << name << "': " << error << ".");
      return 1;
    }
    bytes.clear();
    bytes.shrink_to_fit();
    if (!ReadInChildProcess(MakeVTKReader(ext, name), output, error))
    {
      output->Initialize();
      const bool period = !error.empty() && error.back() == '.';
      vtkErrorMacro("Cannot read '" << name << "': " << error << (period ? "" : "."));
      return 1;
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
