// SPDX-License-Identifier: BSD-3-Clause
#include "rvMeshFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

namespace rv
{
namespace
{
bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/// The whitespace-separated words of [begin, end).
std::vector<std::string_view> Words(const char* begin, const char* end)
{
  std::vector<std::string_view> words;
  const char* p = begin;
  while (p < end)
  {
    while (p < end && IsSpace(*p))
      ++p;
    const char* q = p;
    while (q < end && !IsSpace(*q))
      ++q;
    if (q > p)
      words.emplace_back(p, static_cast<std::size_t>(q - p));
    p = q;
  }
  return words;
}

bool ParseDouble(std::string_view word, double& v)
{
  const char* first = word.data();
  const char* last = first + word.size();
  if (first < last && *first == '+')
    ++first; // from_chars does not take a leading '+'
  const auto r = std::from_chars(first, last, v);
  return r.ec == std::errc() && r.ptr == last;
}

bool ParseCount(std::string_view word, std::uint64_t& v)
{
  const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
  return r.ec == std::errc() && r.ptr == word.data() + word.size();
}

/// An integral value that fits a vertex index (negative allowed: strips use -1 as separator).
bool ToIndex(double v, std::int64_t& id)
{
  if (!(v >= -9.0e18 && v <= 9.0e18) || v != std::floor(v))
    return false;
  id = static_cast<std::int64_t>(v);
  return true;
}

std::string Quote(std::string_view s)
{
  std::string q = "'";
  q.append(s.substr(0, 40));
  return q + (s.size() > 40 ? "...'" : "'");
}

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
  Invalid
};

PlyType ParsePlyType(std::string_view s)
{
  if (s == "char" || s == "int8")
    return PlyType::Int8;
  if (s == "uchar" || s == "uint8")
    return PlyType::UInt8;
  if (s == "short" || s == "int16")
    return PlyType::Int16;
  if (s == "ushort" || s == "uint16")
    return PlyType::UInt16;
  if (s == "int" || s == "int32")
    return PlyType::Int32;
  if (s == "uint" || s == "uint32")
    return PlyType::UInt32;
  if (s == "float" || s == "float32")
    return PlyType::Float32;
  if (s == "double" || s == "float64")
    return PlyType::Float64;
  return PlyType::Invalid;
}

std::size_t PlyTypeSize(PlyType t)
{
  switch (t)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsIntegral(PlyType t)
{
  return t != PlyType::Float32 && t != PlyType::Float64 && t != PlyType::Invalid;
}

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PlyProperty
{
  std::string Name;
  PlyType Type = PlyType::Invalid;
  bool IsList = false;
  PlyType CountType = PlyType::Invalid;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;

  /// Fewest bytes one entry takes in a binary body (lists counted empty).
  std::size_t MinimumBinaryBytes() const
  {
    std::size_t n = 0;
    for (const PlyProperty& p : this->Properties)
      n += PlyTypeSize(p.IsList ? p.CountType : p.Type);
    return n;
  }
};

/// Bounded reads of scalars from a PLY body. In ascii every element entry is one line (as PLY
/// defines it): an entry's values are taken from its line only, so that a line with too few or
/// too many values is an error rather than a shift of every value after it.
class PlyBody
{
public:
  PlyBody(const char* begin, const char* end, PlyFormat format, long long headerLines)
    : P(begin)
    , End(end)
    , Format(format)
    , Line(headerLines)
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    const bool hostLittle = first == 1;
    this->Swap = format == PlyFormat::BinaryBigEndian ? hostLittle
                                                      : (format == PlyFormat::BinaryLittleEndian && !hostLittle);
  }

  bool IsAscii() const { return this->Format == PlyFormat::Ascii; }

  /// Starts an element entry: in ascii, takes the next non-blank line; false at the end of the file.
  bool BeginEntry()
  {
    if (!this->IsAscii())
      return this->P < this->End;
    while (this->P < this->End)
    {
      const char* eol =
        static_cast<const char*>(std::memchr(this->P, '\n', static_cast<std::size_t>(this->End - this->P)));
      const char* lineEnd = eol ? eol : this->End;
      this->LineWords = Words(this->P, lineEnd);
      this->NextWord = 0;
      this->P = eol ? eol + 1 : this->End;
      ++this->Line;
      if (!this->LineWords.empty())
        return true;
    }
    return false;
  }

  /// True if the entry's line has no values left (always true in binary).
  bool EntryIsComplete() const { return !this->IsAscii() || this->NextWord == this->LineWords.size(); }

  /// How many more items of `type` the entry (ascii) or the file (binary) can hold.
  std::size_t Capacity(PlyType type) const
  {
    if (this->IsAscii())
      return this->LineWords.size() - this->NextWord;
    return static_cast<std::size_t>(this->End - this->P) / PlyTypeSize(type);
  }

  /// The next value; false at the end of the entry's line (ascii) or of the file (binary), or on a
  /// word that is not a number (then BadWord holds it).
  bool Scalar(PlyType type, double& v)
  {
    if (this->IsAscii())
    {
      if (this->NextWord == this->LineWords.size())
        return false;
      const std::string_view word = this->LineWords[this->NextWord++];
      if (!ParseDouble(word, v))
      {
        this->BadWord = std::string(word.substr(0, 40));
        return false;
      }
      return true;
    }
    switch (type)
    {
      case PlyType::Int8:
        return this->Binary<std::int8_t>(v);
      case PlyType::UInt8:
        return this->Binary<std::uint8_t>(v);
      case PlyType::Int16:
        return this->Binary<std::int16_t>(v);
      case PlyType::UInt16:
        return this->Binary<std::uint16_t>(v);
      case PlyType::Int32:
        return this->Binary<std::int32_t>(v);
      case PlyType::UInt32:
        return this->Binary<std::uint32_t>(v);
      case PlyType::Float32:
        return this->Binary<float>(v);
      case PlyType::Float64:
        return this->Binary<double>(v);
      default:
        return false;
    }
  }

  /// Where the reading stands, for messages: "line 12: " in ascii, nothing in binary.
  std::string Where() const { return this->IsAscii() ? "line " + std::to_string(this->Line) + ": " : ""; }

  std::string BadWord;

private:
  template <typename T>
  bool Binary(double& v)
  {
    if (static_cast<std::size_t>(this->End - this->P) < sizeof(T))
      return false;
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, this->P, sizeof(T));
    this->P += sizeof(T);
    if (this->Swap)
      std::reverse(bytes, bytes + sizeof(T));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    v = static_cast<double>(value);
    return true;
  }

  const char* P;
  const char* End;
  PlyFormat Format;
  bool Swap = false;
  long long Line;
  std::vector<std::string_view> LineWords;
  std::size_t NextWord = 0;
};

struct PlyHeader
{
  PlyFormat Format = PlyFormat::Ascii;
  std::vector<PlyElement> Elements;
  const char* Body = nullptr;
  long long Lines = 0; ///< lines of the header, end_header included
};

bool ReadPlyHeader(const char* data, std::size_t size, PlyHeader& header, std::string& error)
{
  const char* p = data;
  const char* end = data + size;
  bool haveFormat = false;
  for (int line = 0;; ++line)
  {
    if (p >= end)
    {
      error = "the header has no end_header line";
      return false;
    }
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* lineEnd = eol ? eol : end;
    const std::vector<std::string_view> w = Words(p, lineEnd);
    p = eol ? eol + 1 : end;
    if (line == 0)
    {
      if (w.size() != 1 || w[0] != "ply")
      {
        error = "not a PLY file (the first line is not 'ply')";
        return false;
      }
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if (w[0] == "end_header")
    {
      if (!haveFormat)
      {
        error = "the header has no format line";
        return false;
      }
      header.Body = p;
      header.Lines = line + 1;
      return true;
    }
    if (w[0] == "format")
    {
      if (w.size() < 2 || haveFormat)
      {
        error = "bad format line";
        return false;
      }
      if (w[1] == "ascii")
        header.Format = PlyFormat::Ascii;
      else if (w[1] == "binary_little_endian")
        header.Format = PlyFormat::BinaryLittleEndian;
      else if (w[1] == "binary_big_endian")
        header.Format = PlyFormat::BinaryBigEndian;
      else
      {
        error = "unknown format " + Quote(w[1]);
        return false;
      }
      haveFormat = true;
    }
    else if (w[0] == "element")
    {
      PlyElement e;
      if (w.size() != 3 || !ParseCount(w[2], e.Count))
      {
        error = "bad element line (expected 'element NAME COUNT' with a count >= 0)";
        return false;
      }
      e.Name = std::string(w[1]);
      header.Elements.push_back(e);
    }
    else if (w[0] == "property")
    {
      if (header.Elements.empty())
      {
        error = "a property line before any element line";
        return false;
      }
      PlyProperty prop;
      if (w.size() == 5 && w[1] == "list")
      {
        prop.IsList = true;
        prop.CountType = ParsePlyType(w[2]);
        prop.Type = ParsePlyType(w[3]);
        prop.Name = std::string(w[4]);
        if (prop.CountType == PlyType::Invalid || prop.Type == PlyType::Invalid)
        {
          error = "unknown property type " +
            Quote(prop.CountType == PlyType::Invalid ? w[2] : w[3]) + " in the list " + Quote(w[4]);
          return false;
        }
        if (!IsIntegral(prop.CountType))
        {
          error = "the list " + Quote(w[4]) + " has a count type that is not an integer type";
          return false;
        }
      }
      else if (w.size() == 3 && w[1] != "list")
      {
        prop.Type = ParsePlyType(w[1]);
        prop.Name = std::string(w[2]);
        if (prop.Type == PlyType::Invalid)
        {
          error = "unknown property type " + Quote(w[1]) + " of " + Quote(w[2]);
          return false;
        }
      }
      else
      {
        error = "bad property line";
        return false;
      }
      header.Elements.back().Properties.push_back(prop);
    }
    else
    {
      error = "unknown header line starting " + Quote(w[0]);
      return false;
    }
  }
}

/// The element's counts against the bytes left: no more entries than the body could hold.
bool CheckPlySizes(const PlyHeader& header, std::size_t bodyBytes, std::string& error)
{
  long double needed = 0.0L; // no overflow for any uint64 count
  for (const PlyElement& e : header.Elements)
  {
    const std::size_t perEntry = header.Format == PlyFormat::Ascii
      ? 2 * e.Properties.size() // a word and a separator each
      : e.MinimumBinaryBytes();
    needed += static_cast<long double>(e.Count) * static_cast<long double>(perEntry);
    if (needed > static_cast<long double>(bodyBytes) + 1.0L)
    {
      error = "element '" + e.Name + "' declares " + std::to_string(e.Count) +
        " entries, more than the " + std::to_string(bodyBytes) +
        " bytes after the header can hold";
      return false;
    }
  }
  return true;
}

int FindProperty(const PlyElement& e, const char* name)
{
  for (std::size_t i = 0; i < e.Properties.size(); ++i)
    if (e.Properties[i].Name == name)
      return static_cast<int>(i);
  return -1;
}
} // namespace

bool ReadPLY(const char* data, std::size_t size, MeshFileData& mesh, std::string& error)
{
  mesh = MeshFileData();
  PlyHeader header;
  if (!ReadPlyHeader(data, size, header, error))
    return false;
  const std::size_t bodyBytes = static_cast<std::size_t>(data + size - header.Body);
  if (!CheckPlySizes(header, bodyBytes, error))
    return false;

  const PlyElement* vertexElement = nullptr;
  for (const PlyElement& e : header.Elements)
    if (e.Name == "vertex")
    {
      if (vertexElement)
      {
        error = "two vertex elements";
        return false;
      }
      vertexElement = &e;
    }
  if (!vertexElement)
  {
    error = "no vertex element";
    return false;
  }
  int xyz[3] = { FindProperty(*vertexElement, "x"), FindProperty(*vertexElement, "y"),
    FindProperty(*vertexElement, "z") };
  int nxyz[3] = { FindProperty(*vertexElement, "nx"), FindProperty(*vertexElement, "ny"),
    FindProperty(*vertexElement, "nz") };
  for (int c = 0; c < 3; ++c)
    if (xyz[c] < 0 || vertexElement->Properties[xyz[c]].IsList)
    {
      error = "the vertex element has no x, y and z properties";
      return false;
    }
  const bool hasNormals = nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0 &&
    !vertexElement->Properties[nxyz[0]].IsList && !vertexElement->Properties[nxyz[1]].IsList &&
    !vertexElement->Properties[nxyz[2]].IsList;
  mesh.SinglePrecision = true;
  for (int c = 0; c < 3; ++c)
    mesh.SinglePrecision = mesh.SinglePrecision &&
      vertexElement->Properties[xyz[c]].Type != PlyType::Float64;

  PlyBody body(header.Body, data + size, header.Format, header.Lines);
  auto entry = [](const PlyElement& e, std::uint64_t i)
  { return e.Name + " " + std::to_string(i) + " of " + std::to_string(e.Count); };
  auto truncated = [&](const PlyElement& e, std::uint64_t i)
  {
    if (!body.BadWord.empty())
      error = body.Where() + "'" + body.BadWord + "' in " + e.Name + " " + std::to_string(i) +
        " is not a number";
    else if (body.IsAscii())
      error = body.Where() + entry(e, i) + " has fewer values than the header declares";
    else
      error = "the file ends inside " + entry(e, i);
    return false;
  };
  for (const PlyElement& e : header.Elements)
  {
    if (e.Properties.empty())
      continue; // nothing to read, however many entries
    const bool isVertex = &e == vertexElement;
    const bool isFace = e.Name == "face";
    const bool isStrips = e.Name == "tristrips";
    int indexList = -1;
    if (isFace || isStrips)
    {
      indexList = FindProperty(e, "vertex_indices");
      if (indexList < 0)
        indexList = FindProperty(e, "vertex_index");
      if (indexList < 0 || !e.Properties[indexList].IsList)
      {
        error = "the " + e.Name + " element has no vertex_indices list";
        return false;
      }
    }
    if (isVertex)
    {
      mesh.Points.reserve(3 * e.Count);
      if (hasNormals)
        mesh.Normals.reserve(3 * e.Count);
    }
    std::vector<std::int64_t>& offsets = isStrips ? mesh.StripOffsets : mesh.PolygonOffsets;
    std::vector<std::int64_t>& connectivity =
      isStrips ? mesh.StripConnectivity : mesh.PolygonConnectivity;
    if (isFace || isStrips)
      offsets.reserve(offsets.size() + (isFace ? e.Count : 0));
    std::vector<double> values(e.Properties.size());
    std::vector<std::int64_t> list;
    for (std::uint64_t i = 0; i < e.Count; ++i)
    {
      if (!body.BeginEntry())
      {
        error = "the file ends before " + entry(e, i);
        return false;
      }
      for (std::size_t k = 0; k < e.Properties.size(); ++k)
      {
        const PlyProperty& prop = e.Properties[k];
        if (!prop.IsList)
        {
          if (!body.Scalar(prop.Type, values[k]))
            return truncated(e, i);
          continue;
        }
        double countValue;
        if (!body.Scalar(prop.CountType, countValue))
          return truncated(e, i);
        std::int64_t count;
        if (!ToIndex(countValue, count) || count < 0)
        {
          error = body.Where() + "the list " + Quote(prop.Name) + " of " + e.Name + " " +
            std::to_string(i) + " has a bad length";
          return false;
        }
        if (static_cast<std::uint64_t>(count) > body.Capacity(prop.Type))
        {
          error = body.Where() +
            (body.IsAscii() ? entry(e, i) + " has fewer values than its list " + Quote(prop.Name) +
                  " declares (" + std::to_string(count) + ")"
                            : "the file ends inside " + entry(e, i) + " (its list " + Quote(prop.Name) +
                  " declares " + std::to_string(count) + " items)");
          return false;
        }
        const bool keep = static_cast<int>(k) == indexList;
        if (keep)
          list.clear();
        for (std::int64_t j = 0; j < count; ++j)
        {
          double v;
          if (!body.Scalar(prop.Type, v))
            return truncated(e, i);
          if (!keep)
            continue;
          std::int64_t id;
          if (!ToIndex(v, id))
          {
            error = body.Where() + e.Name + " " + std::to_string(i) +
              " has a vertex index that is not an integer";
            return false;
          }
          list.push_back(id);
        }
        if (!keep)
          continue;
        if (isFace)
        {
          if (list.size() >= 3)
          {
            connectivity.insert(connectivity.end(), list.begin(), list.end());
            offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
          }
          continue;
        }
        // Strips: runs separated by negative indices.
        std::size_t start = 0;
        for (std::size_t q = 0; q <= list.size(); ++q)
        {
          if (q < list.size() && list[q] >= 0)
            continue;
          if (q - start >= 3)
          {
            connectivity.insert(connectivity.end(), list.begin() + start, list.begin() + q);
            offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
          }
          start = q + 1;
        }
      }
      if (!body.EntryIsComplete())
      {
        error = body.Where() + entry(e, i) + " has more values than the header declares";
        return false;
      }
      if (isVertex)
      {
        for (int c = 0; c < 3; ++c)
          mesh.Points.push_back(values[xyz[c]]);
        if (hasNormals)
          for (int c = 0; c < 3; ++c)
            mesh.Normals.push_back(static_cast<float>(values[nxyz[c]]));
      }
    }
  }
  const std::int64_t n = mesh.NumberOfPoints();
  for (const auto* cells : { &mesh.PolygonConnectivity, &mesh.StripConnectivity })
    for (std::int64_t id : *cells)
      if (id < 0 || id >= n)
      {
        error = std::string(cells == &mesh.PolygonConnectivity ? "a face" : "a strip") +
          " references vertex " + std::to_string(id) + ", but there are " + std::to_string(n) +
          " vertices";
        return false;
      }
  return true;
}

// ---------------------------------------------------------------------------------------------
// OFF

namespace
{
/// Lines of an OFF file, comments removed, blank lines skipped, numbered from 1.
class OffLines
{
public:
  OffLines(const char* data, std::size_t size)
    : P(data)
    , End(data + size)
  {
  }

  /// The words of the next line that has any; false at the end of the file.
  bool Next(std::vector<std::string_view>& words)
  {
    while (this->P < this->End)
    {
      const char* eol =
        static_cast<const char*>(std::memchr(this->P, '\n', static_cast<std::size_t>(this->End - this->P)));
      const char* lineEnd = eol ? eol : this->End;
      const char* hash =
        static_cast<const char*>(std::memchr(this->P, '#', static_cast<std::size_t>(lineEnd - this->P)));
      words = Words(this->P, hash ? hash : lineEnd);
      this->P = eol ? eol + 1 : this->End;
      ++this->Line;
      if (!words.empty())
        return true;
    }
    return false;
  }

  std::size_t Remaining() const { return static_cast<std::size_t>(this->End - this->P); }
  long long Line = 0;

private:
  const char* P;
  const char* End;
};
} // namespace

bool ReadOFF(const char* data, std::size_t size, MeshFileData& mesh, std::string& error)
{
  mesh = MeshFileData();
  OffLines lines(data, size);
  std::vector<std::string_view> w;
  if (!lines.Next(w))
  {
    error = "empty file (no OFF header)";
    return false;
  }
  const std::string_view key = w[0];
  if (key.size() < 3 || key.substr(key.size() - 3) != "OFF")
  {
    error = "missing OFF header (line " + std::to_string(lines.Line) + " starts " + Quote(key) + ")";
    return false;
  }
  if (key.find('4') != std::string_view::npos || key.find('n') != std::string_view::npos)
  {
    error = "only three-dimensional OFF is supported (header " + Quote(key) + ")";
    return false;
  }
  std::size_t next = 1;
  if (w.size() > 1 && w[1] == "BINARY")
  {
    error = "binary OFF is not supported";
    return false;
  }
  if (w.size() == 1)
  {
    if (!lines.Next(w))
    {
      error = "the file ends before the OFF counts";
      return false;
    }
    next = 0;
  }
  std::uint64_t nv = 0, nf = 0;
  if (w.size() < next + 2 || !ParseCount(w[next], nv) || !ParseCount(w[next + 1], nf))
  {
    error = "bad OFF counts on line " + std::to_string(lines.Line) +
      " (expected vertex, face and edge counts >= 0)";
    return false;
  }
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 2.
  const long double needed = 6.0L * nv + 2.0L * nf;
  if (needed > static_cast<long double>(lines.Remaining()) + 1.0L)
  {
    error = "the OFF header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
      " faces, more than the " + std::to_string(lines.Remaining()) + " bytes after it can hold";
    return false;
  }
  mesh.Points.reserve(3 * nv);
  for (std::uint64_t i = 0; i < nv; ++i)
  {
    if (!lines.Next(w))
    {
      error = "the file ends at vertex " + std::to_string(i) + " of " + std::to_string(nv);
      return false;
    }
    double x[3];
    if (w.size() < 3 || !ParseDouble(w[0], x[0]) || !ParseDouble(w[1], x[1]) ||
      !ParseDouble(w[2], x[2]))
    {
      error = "line " + std::to_string(lines.Line) + ": vertex " + std::to_string(i) +
        " is not three numbers";
      return false;
    }
    mesh.Points.insert(mesh.Points.end(), x, x + 3);
  }
  mesh.PolygonOffsets.reserve(nf + 1);
  for (std::uint64_t f = 0; f < nf; ++f)
  {
    if (!lines.Next(w))
    {
      error = "the file ends at face " + std::to_string(f) + " of " + std::to_string(nf);
      return false;
    }
    std::uint64_t k;
    if (!ParseCount(w[0], k) || k > w.size() - 1)
    {
      error = "line " + std::to_string(lines.Line) + ": face " + std::to_string(f) +
        " does not start with its number of vertices followed by that many indices";
      return false;
    }
    const std::size_t first = mesh.PolygonConnectivity.size();
    for (std::uint64_t j = 1; j <= k; ++j)
    {
      std::uint64_t id;
      if (!ParseCount(w[j], id) || id >= nv)
      {
        error = "line " + std::to_string(lines.Line) + ": face " + std::to_string(f) +
          " has vertex index " + Quote(w[j]) + ", but there are " + std::to_string(nv) + " vertices";
        return false;
      }
      mesh.PolygonConnectivity.push_back(static_cast<std::int64_t>(id));
    }
    if (k >= 3)
      mesh.PolygonOffsets.push_back(static_cast<std::int64_t>(mesh.PolygonConnectivity.size()));
    else
      mesh.PolygonConnectivity.resize(first);
  }
  return true;
}
} // namespace rv
