/// @file
/// The reader of VTK XML unstructured grids (.vtu), parsed with tinyxml2: the Points and the
/// Cells (connectivity, offsets, types) of every Piece, in ASCII or inline base64 binary
/// DataArrays. Binary data is one base64 stream (or a header and a data stream, each padded)
/// of a byte count (UInt32 or UInt64, the file's header_type) followed by the values,
/// little-endian. Compressed files, appended data and big-endian files are rejected with a
/// message that says so. PointData and CellData are not read.

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/mesh/mesh_file_support.hpp"
#include "fascia/mesh/vtk_cells.hpp"

namespace fascia {

namespace {

using tinyxml2::XMLElement;

struct Context {
  std::string name;
  int header_bytes = 4;  // UInt32 or UInt64 byte count before binary data

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw MeshFileError(detail::vtk_where(name, line) + what);
  }
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const { fail(e ? e->GetLineNum() : 0, what); }
};

/// Decodes base64, skipping white space; '=' padding may end a quartet anywhere (VTK writers
/// encode the byte-count header and the data together or separately).
std::vector<unsigned char> decode_base64(const char* text, const Context& cx, const XMLElement* e) {
  std::vector<unsigned char> out;
  int quartet[4];
  int n = 0, pad = 0;
  for (const char* c = text; *c; ++c) {
    const unsigned char ch = static_cast<unsigned char>(*c);
    if (std::isspace(ch)) continue;
    int v = -1;
    if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
    else if (ch == '+') v = 62;
    else if (ch == '/') v = 63;
    else if (ch == '=' && n >= 2) v = 0, ++pad;
    if (v < 0 || (pad && ch != '='))
      cx.fail(e, std::string("binary DataArray: '") + *c + "' is not base64 (is the format attribute right?)");
    quartet[n++] = v;
    if (n == 4) {
      const std::uint32_t bits = (quartet[0] << 18) | (quartet[1] << 12) | (quartet[2] << 6) | quartet[3];
      out.push_back(static_cast<unsigned char>(bits >> 16));
      if (pad < 2) out.push_back(static_cast<unsigned char>((bits >> 8) & 0xff));
      if (pad < 1) out.push_back(static_cast<unsigned char>(bits & 0xff));
      n = pad = 0;
    }
  }
  if (n != 0) cx.fail(e, "binary DataArray: the base64 text is truncated (its length is not a multiple of 4)");
  return out;
}

/// Byte size of a VTK XML scalar type (0: unknown).
int type_size(const std::string& type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  return 0;
}

template <typename Raw>
Raw load(const unsigned char* p) {
  Raw v;
  std::memcpy(&v, p, sizeof(Raw));
  return v;
}

/// One little-endian value of `type` as T.
template <typename T>
T binary_value(const std::string& type, const unsigned char* p) {
  if (type == "Int8") return static_cast<T>(load<std::int8_t>(p));
  if (type == "UInt8") return static_cast<T>(load<std::uint8_t>(p));
  if (type == "Int16") return static_cast<T>(load<std::int16_t>(p));
  if (type == "UInt16") return static_cast<T>(load<std::uint16_t>(p));
  if (type == "Int32") return static_cast<T>(load<std::int32_t>(p));
  if (type == "UInt32") return static_cast<T>(load<std::uint32_t>(p));
  if (type == "Int64") return static_cast<T>(load<std::int64_t>(p));
  if (type == "UInt64") return static_cast<T>(load<std::uint64_t>(p));
  if (type == "Float32") return static_cast<T>(load<float>(p));
  return static_cast<T>(load<double>(p));
}

/// The values of a DataArray (exactly `count`), as doubles or integers, with the line of each
/// value (ASCII) or of the element (binary) in `lines`.
template <typename T>
std::vector<T> read_array(const XMLElement* e, std::size_t count, const Context& cx, const std::string& what,
                          std::vector<int>* lines = nullptr) {
  const char* type_attr = e->Attribute("type");
  const std::string type = type_attr ? type_attr : "";
  if (type_size(type) == 0) cx.fail(e, what + ": unknown DataArray type '" + type + "'");
  constexpr bool integral = std::is_integral_v<T>;
  if (integral && (type == "Float32" || type == "Float64")) cx.fail(e, what + " must be an integer array, not " + type);
  const char* format_attr = e->Attribute("format");
  const std::string format = format_attr ? format_attr : "ascii";
  const char* text = e->GetText();
  if (!text) text = "";
  std::vector<T> out;
  if (format == "ascii") {
    // tinyxml2 gives a text node the line of its first non-blank character.
    int line = e->FirstChild() ? e->FirstChild()->GetLineNum() : e->GetLineNum();
    const char* c = text;
    bool first = true;
    while (true) {
      while (*c && std::isspace(static_cast<unsigned char>(*c))) line += *c++ == '\n' && !first ? 1 : 0;
      first = false;
      if (!*c) break;
      const char* begin = c;
      while (*c && !std::isspace(static_cast<unsigned char>(*c))) ++c;
      const std::string token(begin, c);
      char* end = nullptr;
      errno = 0;
      if constexpr (integral) {
        const long long v = std::strtoll(token.c_str(), &end, 10);
        if (*end != '\0' || errno != 0) cx.fail(line, what + ": expected an integer, got '" + token + "'");
        out.push_back(static_cast<T>(v));
      } else {
        const double v = std::strtod(token.c_str(), &end);
        if (*end != '\0' || (errno != 0 && std::abs(v) > 1.0) || !std::isfinite(v))
          cx.fail(line, what + ": expected a finite number, got '" + token + "'");
        out.push_back(v);
      }
      if (lines) lines->push_back(line);
    }
  } else if (format == "binary") {
    const std::vector<unsigned char> bytes = decode_base64(text, cx, e);
    if (bytes.size() < static_cast<std::size_t>(cx.header_bytes))
      cx.fail(e, what + ": binary DataArray shorter than its byte-count header");
    const std::uint64_t declared = cx.header_bytes == 4 ? load<std::uint32_t>(bytes.data()) : load<std::uint64_t>(bytes.data());
    const std::size_t size = static_cast<std::size_t>(type_size(type));
    const std::size_t available = bytes.size() - cx.header_bytes;
    if (declared != available)
      cx.fail(e, what + ": the binary header declares " + std::to_string(declared) + " bytes, the DataArray holds " +
                     std::to_string(available));
    if (available % size) cx.fail(e, what + ": " + std::to_string(available) + " bytes is not a whole number of " + type);
    for (std::size_t k = 0; k < available / size; ++k) {
      out.push_back(binary_value<T>(type, bytes.data() + cx.header_bytes + k * size));
      if constexpr (!integral)
        if (!std::isfinite(out.back())) cx.fail(e, what + ": value " + std::to_string(k) + " is not finite");
      if (lines) lines->push_back(e->GetLineNum());
    }
  } else if (format == "appended") {
    cx.fail(e, "appended data (format=\"appended\") is not supported: write the .vtu with inline ascii or binary DataArrays");
  } else {
    cx.fail(e, what + ": unknown DataArray format '" + format + "' (expected ascii or binary)");
  }
  if (out.size() != count)
    cx.fail(e, what + ": expected " + std::to_string(count) + " values, got " + std::to_string(out.size()));
  return out;
}

long long count_attribute(const XMLElement* e, const char* attr, const Context& cx) {
  const char* v = e->Attribute(attr);
  if (!v) cx.fail(e, std::string("<") + e->Name() + "> has no " + attr + " attribute");
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v, &end, 10);
  if (*end != '\0' || errno != 0 || n < 0) cx.fail(e, std::string(attr) + " must be an integer >= 0, got '" + v + "'");
  constexpr long long kAbsurd = 1LL << 40;  // the caller checks the limits; this keeps 3 n exact
  if (n > kAbsurd) cx.fail(e, std::string(attr) + " is " + v + ", more than any mesh may hold");
  return n;
}

const XMLElement* child(const XMLElement* e, const char* name, const Context& cx) {
  const XMLElement* c = e->FirstChildElement(name);
  if (!c) cx.fail(e, std::string("<") + e->Name() + "> has no <" + name + ">");
  return c;
}

/// The DataArray of <Cells> named `name`.
const XMLElement* named_array(const XMLElement* cells, const char* name, const Context& cx) {
  for (const XMLElement* a = cells->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
    if (const char* n = a->Attribute("Name"); n && std::strcmp(n, name) == 0) return a;
  cx.fail(cells, std::string("<Cells> has no DataArray named ") + name);
}

detail::VtkCells parse_vtu(const std::string& text, const std::string& name, double metres) {
  Context cx;
  cx.name = name;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    cx.fail(doc.ErrorLineNum(), std::string("not valid XML: ") + doc.ErrorStr());
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "VTKFile") != 0) cx.fail(root, "not a VTK XML file (no <VTKFile> root element)");
  const char* type = root->Attribute("type");
  if (!type || std::strcmp(type, "UnstructuredGrid") != 0)
    cx.fail(root, std::string("VTKFile type '") + (type ? type : "") + "' is not supported (Fascia reads UnstructuredGrid .vtu files)");
  if (const char* c = root->Attribute("compressor"); c && *c)
    cx.fail(root, std::string("compressed .vtu files (") + c +
                      ") are not supported: write the file without compression (ascii, or binary with no compressor)");
  if (const char* order = root->Attribute("byte_order"); order && std::strcmp(order, "LittleEndian") != 0)
    cx.fail(root, std::string("byte_order ") + order + " is not supported (only LittleEndian)");
  if (const char* h = root->Attribute("header_type")) {
    if (std::strcmp(h, "UInt64") == 0) cx.header_bytes = 8;
    else if (std::strcmp(h, "UInt32") != 0) cx.fail(root, std::string("header_type ") + h + " is not supported (UInt32 or UInt64)");
  }
  if (const XMLElement* appended = root->FirstChildElement("AppendedData"))
    cx.fail(appended, "appended data (<AppendedData>) is not supported: write the .vtu with inline ascii or binary DataArrays");
  const XMLElement* grid = child(root, "UnstructuredGrid", cx);
  detail::VtkCells cells;
  cells.offsets.push_back(0);
  int pieces = 0;
  std::int64_t point_total = 0, cell_total = 0;  // over all pieces (size_limits.hpp)
  for (const XMLElement* piece = grid->FirstChildElement("Piece"); piece; piece = piece->NextSiblingElement("Piece")) {
    ++pieces;
    const long long np = count_attribute(piece, "NumberOfPoints", cx);
    const long long nc = count_attribute(piece, "NumberOfCells", cx);
    point_total += np;  // each is below the limit: no overflow
    cell_total += nc;
    std::string message;
    if (exceeds_size_limit(point_total, kMaxMeshNodes, "points", kBytesPerNode, " per mesh", message) ||
        exceeds_size_limit(cell_total, kMaxMeshElements, "cells", kBytesPerElement, " per mesh", message))
      cx.fail(piece, "the file " + message);
    const long long base = static_cast<long long>(cells.points.size());
    const long long conn_base = cells.offsets.back();
    const XMLElement* points = child(child(piece, "Points", cx), "DataArray", cx);
    if (points->IntAttribute("NumberOfComponents", 1) != 3) cx.fail(points, "Points must have NumberOfComponents=\"3\"");
    const std::vector<double> xyz = read_array<double>(points, static_cast<std::size_t>(3 * np), cx, "Points");
    for (long long p = 0; p < np; ++p) cells.points.push_back(metres * Vec3(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]));
    const XMLElement* cell_element = child(piece, "Cells", cx);
    const XMLElement* offsets_array = named_array(cell_element, "offsets", cx);
    std::vector<int> offset_lines;
    const std::vector<long long> offsets = read_array<long long>(offsets_array, static_cast<std::size_t>(nc), cx, "offsets", &offset_lines);
    for (std::size_t c = 0; c < offsets.size(); ++c)
      if (offsets[c] < (c ? offsets[c - 1] : 0))
        cx.fail(offset_lines[c], "offsets: offset " + std::to_string(c) + " is " + std::to_string(offsets[c]) +
                                     ", smaller than the one before (offsets are the cells' ends and must not decrease)");
    const XMLElement* connectivity_array = named_array(cell_element, "connectivity", cx);
    std::vector<int> conn_lines;
    if (!offsets.empty() && offsets.back() > kMaxMeshConnectivity)
      cx.fail(offset_lines.back(), "offsets: the last offset is " + std::to_string(offsets.back()) +
                                       ", more connectivity entries than the limit of " +
                                       std::to_string(kMaxMeshConnectivity) + " per mesh");
    const std::vector<long long> conn = read_array<long long>(
        connectivity_array, static_cast<std::size_t>(offsets.empty() ? 0 : offsets.back()), cx, "connectivity", &conn_lines);
    std::vector<int> type_lines;
    const std::vector<long long> types =
        read_array<long long>(named_array(cell_element, "types", cx), static_cast<std::size_t>(nc), cx, "types", &type_lines);
    for (std::size_t c = 0; c < offsets.size(); ++c) {
      const long long begin = c ? offsets[c - 1] : 0;
      cells.types.push_back(static_cast<int>(types[c]));
      cells.type_lines.push_back(type_lines[c]);
      cells.lines.push_back(begin < static_cast<long long>(conn_lines.size()) ? conn_lines[begin] : connectivity_array->GetLineNum());
      cells.offsets.push_back(conn_base + offsets[c]);
    }
    for (std::size_t k = 0; k < conn.size(); ++k) {
      if (conn[k] < 0 || conn[k] >= np)
        cx.fail(conn_lines[k], "connectivity entry " + std::to_string(k) + " is point " + std::to_string(conn[k]) +
                                   ", but the Piece has " + std::to_string(np) + " points (indices start at 0)");
      cells.connectivity.push_back(base + conn[k]);
    }
  }
  if (pieces == 0) cx.fail(grid, "<UnstructuredGrid> has no <Piece>");
  return cells;
}

}  // namespace

VolumeMesh parse_vtu_volume(const std::string& text, const std::string& name, ElementKind kind, double metres_per_unit) {
  return detail::vtk_cells_to_volume(parse_vtu(text, name, metres_per_unit), kind, name);
}

TriangleMesh parse_vtu_surface(const std::string& text, const std::string& name, double metres_per_unit) {
  return detail::vtk_cells_to_surface(parse_vtu(text, name, metres_per_unit), name);
}

VolumeMesh read_vtu_volume(const std::string& path, ElementKind kind, double metres_per_unit) {
  return parse_vtu_volume(detail::read_mesh_file_bytes(path), path, kind, metres_per_unit);
}

TriangleMesh read_vtu_surface(const std::string& path, double metres_per_unit) {
  return parse_vtu_surface(detail::read_mesh_file_bytes(path), path, metres_per_unit);
}

}  // namespace fascia
