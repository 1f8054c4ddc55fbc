// SPDX-License-Identifier: BSD-3-Clause
#include "rvLineFiles.h"

#include "rvOutputFile.h"

#include "vtkRidgeValleyArrayNames.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace rvapp
{
namespace
{
namespace names = vtkRidgeValleyArrayNames;

std::string Extension(const std::string& file)
{
  const std::size_t dot = file.rfind('.');
  const std::size_t slash = file.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = file.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// The reason an ofstream failed (after close()).
std::string StreamFailure()
{
  const std::string reason = WriteFailure(errno);
  return reason.empty() ? "the write failed" : reason;
}

double Value(vtkDataArray* a, vtkIdType i)
{
  return a ? a->GetComponent(i, 0) : 0.0;
}

template <typename T>
void Put(std::ofstream& out, T v)
{
  // PLY binary_little_endian; the hosts this builds on are little-endian (checked below).
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

bool WritePLY(vtkPolyData* lines, const std::string& file, std::string& reason)
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  if (first != 1)
  {
    reason = "PLY output needs a little-endian host";
    return false;
  }
  vtkDataArray* k = lines->GetPointData()->GetArray(names::Curvature);
  vtkDataArray* type = lines->GetCellData()->GetArray(names::FeatureType);
  vtkDataArray* id = lines->GetCellData()->GetArray(names::LineId);
  vtkDataArray* strength = lines->GetCellData()->GetArray(names::Strength);
  vtkIdType edges = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, npts, pts);
    edges += std::max<vtkIdType>(0, npts - 1);
  }
  errno = 0;
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment ridge and valley lines (RidgeValley)\n"
      << "element vertex " << lines->GetNumberOfPoints()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double curvature\n"
      << "element edge " << edges
      << "\nproperty int vertex1\nproperty int vertex2\nproperty uchar feature_type\n"
         "property int line_id\nproperty double strength\nend_header\n";
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    double p[3];
    lines->GetPoint(i, p);
    Put(out, p[0]);
    Put(out, p[1]);
    Put(out, p[2]);
    Put(out, Value(k, i));
  }
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, npts, pts);
    for (vtkIdType q = 0; q + 1 < npts; ++q)
    {
      Put(out, static_cast<std::int32_t>(pts[q]));
      Put(out, static_cast<std::int32_t>(pts[q + 1]));
      Put(out, static_cast<std::uint8_t>(Value(type, c)));
      Put(out, static_cast<std::int32_t>(Value(id, c)));
      Put(out, Value(strength, c));
    }
  }
  out.close();
  if (!out)
  {
    reason = StreamFailure();
    return false;
  }
  return true;
}

bool WriteCSV(vtkPolyData* lines, const std::string& file, std::string& reason)
{
  vtkDataArray* k = lines->GetPointData()->GetArray(names::Curvature);
  vtkDataArray* type = lines->GetCellData()->GetArray(names::FeatureType);
  vtkDataArray* id = lines->GetCellData()->GetArray(names::LineId);
  vtkDataArray* strength = lines->GetCellData()->GetArray(names::Strength);
  errno = 0;
  std::ofstream out(file);
  out.precision(17);
  out << "LineId,FeatureType,Strength,x,y,z,Curvature\n";
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, npts, pts);
    for (vtkIdType q = 0; q < npts; ++q)
    {
      double p[3];
      lines->GetPoint(pts[q], p);
      out << static_cast<long long>(Value(id, c)) << "," << static_cast<int>(Value(type, c)) << ","
          << Value(strength, c) << "," << p[0] << "," << p[1] << "," << p[2] << ","
          << Value(k, pts[q]) << "\n";
    }
  }
  out.close();
  if (!out)
  {
    reason = StreamFailure();
    return false;
  }
  return true;
}
} // namespace

bool IsLineFormat(const std::string& file)
{
  const std::string ext = Extension(file);
  return ext.empty() || ext == ".vtp" || ext == ".vtk" || ext == ".ply" || ext == ".obj" || ext == ".csv";
}

bool WriteVTP(vtkPolyData* data, const std::string& file, std::string& error)
{
  return WriteAtomically(file,
    [&](const std::string& temporary, std::string& reason)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(data);
      writer->SetFileName(temporary.c_str());
      // Raw appended data (no base64, as ParaView writes .vtp) compressed with LZ4.
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      writer->SetCompressorTypeToLZ4();
      return RunWriter(writer, [&] { return writer->Write(); }, reason);
    },
    error);
}

bool WriteLines(vtkPolyData* lines, const std::string& file, std::string& error)
{
  const std::string ext = Extension(file);
  if (ext == ".vtp" || ext.empty())
    return WriteVTP(lines, file, error);
  return WriteAtomically(file,
    [&](const std::string& temporary, std::string& reason)
    {
      if (ext == ".vtk")
      {
        vtkNew<vtkPolyDataWriter> writer;
        writer->SetInputData(lines);
        writer->SetFileName(temporary.c_str());
        writer->SetFileTypeToBinary();
        return RunWriter(writer, [&] { return writer->Write(); }, reason);
      }
      if (ext == ".obj")
      {
        vtkNew<vtkOBJWriter> writer;
        writer->SetInputData(lines);
        writer->SetFileName(temporary.c_str());
        return RunWriter(writer, [&] { return writer->Write(); }, reason);
      }
      if (ext == ".ply")
        return WritePLY(lines, temporary, reason);
      if (ext == ".csv")
        return WriteCSV(lines, temporary, reason);
      reason = "unsupported extension '" + ext + "'";
      return false;
    },
    error);
}

bool WriteLineStatistics(vtkPolyData* lines, const std::string& file, std::string& error)
{
  return WriteAtomically(file,
    [&](const std::string& temporary, std::string& reason)
    {
      struct Row
      {
        int Type = 0;
        double Strength = 0.0, Length = 0.0, KLength = 0.0, MaxK = 0.0;
        vtkIdType Points = 0;
      };
      std::vector<Row> rows;
      vtkDataArray* types = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::FeatureType);
      vtkDataArray* ids = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::LineId);
      vtkDataArray* strength = lines->GetCellData()->GetArray(vtkRidgeValleyArrayNames::Strength);
      vtkDataArray* k = lines->GetPointData()->GetArray(vtkRidgeValleyArrayNames::Curvature);
      for (vtkIdType c = 0; types && ids && strength && k && c < lines->GetNumberOfCells(); ++c)
      {
        const int id = static_cast<int>(ids->GetComponent(c, 0));
        if (id < 0)
          continue;
        if (id >= static_cast<int>(rows.size()))
          rows.resize(id + 1);
        Row& r = rows[id];
        r.Type = static_cast<int>(types->GetComponent(c, 0));
        r.Strength = strength->GetComponent(c, 0);
        vtkIdType npts;
        const vtkIdType* pts;
        lines->GetCellPoints(c, npts, pts);
        r.Points += npts;
        for (vtkIdType q = 0; q < npts; ++q)
        {
          const double kq = std::abs(k->GetComponent(pts[q], 0));
          r.MaxK = std::max(r.MaxK, kq);
          if (q + 1 < npts)
          {
            double a[3], b[3];
            lines->GetPoint(pts[q], a);
            lines->GetPoint(pts[q + 1], b);
            const double d = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
            r.Length += d;
            r.KLength += 0.5 * (kq + std::abs(k->GetComponent(pts[q + 1], 0))) * d;
          }
        }
      }
      errno = 0;
      std::ofstream out(temporary);
      out << "LineId,FeatureType,Strength,Length,MeanAbsCurvature,MaxAbsCurvature,Points\n";
      out.precision(9);
      for (std::size_t id = 0; id < rows.size(); ++id)
      {
        const Row& r = rows[id];
        out << id << "," << (r.Type == 1 ? "ridge" : "valley") << "," << r.Strength << ","
            << r.Length << "," << (r.Length > 0.0 ? r.KLength / r.Length : 0.0) << "," << r.MaxK
            << "," << r.Points << "\n";
      }
      out.close();
      if (!out)
      {
        reason = StreamFailure();
        return false;
      }
      return true;
    },
    error);
}

} // namespace rvapp
