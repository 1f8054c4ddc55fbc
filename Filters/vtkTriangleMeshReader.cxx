// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTriangleMeshReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>
#include <cstdint>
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

/// Minimal PLY parser for files with a `tristrips` element.
class PLYStripParser
{
public:
  std::string Error;

  bool Parse(std::istream& in, vtkPolyData* out)
  {
    std::string line;
    if (!std::getline(in, line) || line.compare(0, 3, "ply") != 0)
    {
      return this->Fail("not a PLY file");
    }
    while (std::getline(in, line))
    {
      std::istringstream ls(line);
      std::string word;
      ls >> word;
      if (word == "format")
      {
        ls >> this->Format;
      }
      else if (word == "element")
      {
        Element e;
        ls >> e.Name >> e.Count;
        this->Elements.push_back(e);
      }
      else if (word == "property")
      {
        if (this->Elements.empty())
        {
          return this->Fail("property before any element");
        }
        Property p;
        std::string type;
        ls >> type;
        if (type == "list")
        {
          p.IsList = true;
          ls >> p.CountType >> p.Type >> p.Name;
        }
        else
        {
          p.Type = type;
          ls >> p.Name;
        }
        this->Elements.back().Properties.push_back(p);
      }
      else if (word == "end_header")
      {
        break;
      }
    }
    if (this->Format != "ascii" && this->Format != "binary_little_endian" &&
      this->Format != "binary_big_endian")
    {
      return this->Fail("unsupported PLY format '" + this->Format + "'");
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    vtkNew<vtkCellArray> strips, polys;
    for (const Element& e : this->Elements)
    {
      if (e.Name == "vertex")
      {
        points->SetNumberOfPoints(e.Count);
        for (long long i = 0; i < e.Count; ++i)
        {
          double xyz[3] = { 0, 0, 0 };
          for (const Property& p : e.Properties)
          {
            if (p.IsList)
            {
              return this->Fail("list properties on vertices are not supported");
            }
            double v;
            if (!this->ReadScalar(in, p.Type, v))
            {
              return this->Fail("truncated vertex data");
            }
            if (p.Name == "x")
              xyz[0] = v;
            else if (p.Name == "y")
              xyz[1] = v;
            else if (p.Name == "z")
              xyz[2] = v;
          }
          points->SetPoint(i, xyz);
        }
      }
      else
      {
        for (long long i = 0; i < e.Count; ++i)
        {
          for (const Property& p : e.Properties)
          {
            if (!p.IsList)
            {
              double ignored;
              if (!this->ReadScalar(in, p.Type, ignored))
              {
                return this->Fail("truncated " + e.Name + " data");
              }
              continue;
            }
            double count;
            if (!this->ReadScalar(in, p.CountType, count) || count < 0)
            {
              return this->Fail("truncated " + e.Name + " list");
            }
            std::vector<vtkIdType> ids(static_cast<std::size_t>(count));
            for (auto& id : ids)
            {
              double v;
              if (!this->ReadScalar(in, p.Type, v))
              {
                return this->Fail("truncated " + e.Name + " list");
              }
              id = static_cast<vtkIdType>(v);
            }
            const bool isIndexList = p.Name == "vertex_indices" || p.Name == "vertex_index";
            if (!isIndexList)
            {
              continue;
            }
            if (e.Name == "tristrips")
            {
              std::vector<vtkIdType> strip;
              for (std::size_t k = 0; k <= ids.size(); ++k)
              {
                if (k == ids.size() || ids[k] < 0)
                {
                  if (strip.size() >= 3)
                  {
                    strips->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
                  }
                  strip.clear();
                }
                else
                {
                  strip.push_back(ids[k]);
                }
              }
            }
            else if (e.Name == "face" && ids.size() >= 3)
            {
              polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
            }
          }
        }
      }
    }
    const vtkIdType n = points->GetNumberOfPoints();
    for (vtkCellArray* cells : { strips.GetPointer(), polys.GetPointer() })
    {
      vtkIdType npts;
      const vtkIdType* pts;
      cells->InitTraversal();
      while (cells->GetNextCell(npts, pts))
      {
        for (vtkIdType q = 0; q < npts; ++q)
        {
          if (pts[q] >= n)
          {
            return this->Fail("a face references vertex " + std::to_string(pts[q]) + " of " +
              std::to_string(n));
          }
        }
      }
    }
    out->SetPoints(points);
    out->SetStrips(strips);
    out->SetPolys(polys);
    return true;
  }

  bool HasStrips(std::istream& in)
  {
    std::string line;
    while (std::getline(in, line))
    {
      if (line.compare(0, 18, "element tristrips ") == 0)
      {
        return true;
      }
      if (line.compare(0, 10, "end_header") == 0)
      {
        return false;
      }
    }
    return false;
  }

private:
  struct Property
  {
    std::string Name, Type, CountType;
    bool IsList = false;
  };
  struct Element
  {
    std::string Name;
    long long Count = 0;
    std::vector<Property> Properties;
  };
  std::string Format;
  std::vector<Element> Elements;

  bool Fail(const std::string& why)
  {
    this->Error = why;
    return false;
  }

  template <typename T>
  bool ReadBinary(std::istream& in, double& v)
  {
    unsigned char bytes[sizeof(T)];
    if (!in.read(reinterpret_cast<char*>(bytes), sizeof(T)))
    {
      return false;
    }
    const bool big = this->Format == "binary_big_endian";
    const std::uint16_t one = 1;
    const bool hostLittle = *reinterpret_cast<const unsigned char*>(&one) == 1;
    if (big == hostLittle)
    {
      std::reverse(bytes, bytes + sizeof(T));
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    v = static_cast<double>(value);
    return true;
  }

  bool ReadScalar(std::istream& in, const std::string& type, double& v)
  {
    if (this->Format == "ascii")
    {
      return static_cast<bool>(in >> v);
    }
    if (type == "char" || type == "int8")
      return this->ReadBinary<std::int8_t>(in, v);
    if (type == "uchar" || type == "uint8")
      return this->ReadBinary<std::uint8_t>(in, v);
    if (type == "short" || type == "int16")
      return this->ReadBinary<std::int16_t>(in, v);
    if (type == "ushort" || type == "uint16")
      return this->ReadBinary<std::uint16_t>(in, v);
    if (type == "int" || type == "int32")
      return this->ReadBinary<std::int32_t>(in, v);
    if (type == "uint" || type == "uint32")
      return this->ReadBinary<std::uint32_t>(in, v);
    if (type == "float" || type == "float32")
      return this->ReadBinary<float>(in, v);
    if (type == "double" || type == "float64")
      return this->ReadBinary<double>(in, v);
    return false;
  }
};

bool ReadOFF(std::istream& in, vtkPolyData* out, std::string& error)
{
  std::string word;
  if (!(in >> word) || (word != "OFF" && word != "COFF" && word != "NOFF"))
  {
    error = "missing OFF header";
    return false;
  }
  long long nv = 0, nf = 0, ne = 0;
  if (!(in >> nv >> nf >> ne) || nv < 0 || nf < 0)
  {
    error = "bad OFF counts";
    return false;
  }
  std::string rest;
  std::getline(in, rest);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  for (long long i = 0; i < nv; ++i)
  {
    std::string line;
    if (!std::getline(in, line))
    {
      error = "truncated OFF vertices";
      return false;
    }
    std::istringstream ls(line);
    double x, y, z;
    if (!(ls >> x >> y >> z))
    {
      --i; // blank or comment line
      if (!in)
      {
        error = "truncated OFF vertices";
        return false;
      }
      continue;
    }
    points->SetPoint(i, x, y, z);
  }
  vtkNew<vtkCellArray> polys;
  for (long long f = 0; f < nf; ++f)
  {
    long long k;
    if (!(in >> k) || k < 0)
    {
      error = "truncated OFF faces";
      return false;
    }
    std::vector<vtkIdType> ids(static_cast<std::size_t>(k));
    for (auto& id : ids)
    {
      long long v;
      if (!(in >> v) || v < 0 || v >= nv)
      {
        error = "bad OFF face index";
        return false;
      }
      id = static_cast<vtkIdType>(v);
    }
    std::getline(in, rest); // optional colour
    if (k >= 3)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(k), ids.data());
    }
  }
  out->SetPoints(points);
  out->SetPolys(polys);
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
  if (!vtksys::SystemTools::FileExists(name, true))
  {
    vtkErrorMacro("Cannot read '" << name << "': no such file.");
    return 1;
  }
  const std::string ext = Extension(name);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".ply")
  {
    std::ifstream probe(name, std::ios::binary);
    PLYStripParser parser;
    if (parser.HasStrips(probe))
    {
      std::ifstream in(name, std::ios::binary);
      if (!parser.Parse(in, output))
      {
        output->Initialize();
        vtkErrorMacro("Cannot read '" << name << "': " << parser.Error << ".");
      }
      return 1;
    }
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(name.c_str());
    reader = ply;
  }
  else if (ext == ".off")
  {
    std::ifstream in(name);
    std::string error;
    if (!ReadOFF(in, output, error))
    {
      output->Initialize();
      vtkErrorMacro("Cannot read '" << name << "': " << error << ".");
    }
    return 1;
  }
  else if (ext == ".obj")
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
  else if (ext == ".vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(name.c_str());
    reader = r;
  }
  else
  {
    vtkErrorMacro("Cannot read '" << name << "': unknown extension '" << ext
                                  << "' (supported: .ply .obj .stl .vtp .vtk .off).");
    return 1;
  }
  reader->Update();
  vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (read)
  {
    output->ShallowCopy(read);
  }
  if (output->GetNumberOfPoints() == 0)
  {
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
