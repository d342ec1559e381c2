/// @file
/// ASCII VTK XML writers: UnstructuredGrid (.vtu) and Collection (.pvd).
///
/// All data are validated before a file is opened, so an invalid grid never leaves a file behind.
/// Output goes through one large in-memory buffer flushed to a C stream in big chunks; doubles are
/// written with std::to_chars (shortest representation that round-trips exactly).

#include "fascia/io/vtk_writer.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace fascia {
namespace {

/// Size at which the output buffer is handed to the OS.
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

/// Builds the message "<what>: <path>[: <detail>]".
std::string error_message(std::string_view what, const std::string& path,
                          std::string_view detail = {}) {
  std::string msg = "fascia::io: " + std::string(what) + ": '" + path + "'";
  if (!detail.empty()) msg += ": " + std::string(detail);
  return msg;
}

/// Throws std::runtime_error naming `path` and the current errno text.
[[noreturn]] void throw_os_error(std::string_view what, const std::string& path, int err) {
  throw std::runtime_error(error_message(what, path, std::strerror(err)));
}

/// A write-only file with a large user-space buffer. Errors (open, write, close) throw
/// std::runtime_error naming the path and the OS error. An unfinished file is removed when the
/// object is destroyed without commit(), so a failed write leaves no truncated output.
class BufferedFile {
 public:
  /// Opens (truncates) `path` for writing.
  explicit BufferedFile(std::string path) : path_(std::move(path)) {
    errno = 0;
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_ == nullptr) throw_os_error("cannot open file for writing", path_, errno);
    buffer_.reserve(kFlushBytes + 4096);
  }
  BufferedFile(const BufferedFile&) = delete;
  BufferedFile& operator=(const BufferedFile&) = delete;

  /// Closes and deletes the file if commit() was not reached.
  ~BufferedFile() {
    if (file_ != nullptr) {
      std::fclose(file_);
      std::remove(path_.c_str());
    }
  }

  /// Appends raw text.
  void put(std::string_view text) {
    buffer_.append(text);
    maybe_flush();
  }

  /// Appends one character.
  void put(char c) {
    buffer_.push_back(c);
    maybe_flush();
  }

  /// Appends a double in its shortest exactly round-tripping form.
  void put_double(double value) {
    std::array<char, 32> chars{};
    const auto result = std::to_chars(chars.data(), chars.data() + chars.size(), value);
    buffer_.append(chars.data(), result.ptr);
    maybe_flush();
  }

  /// Appends an integer.
  void put_int(std::int64_t value) {
    std::array<char, 24> chars{};
    const auto result = std::to_chars(chars.data(), chars.data() + chars.size(), value);
    buffer_.append(chars.data(), result.ptr);
    maybe_flush();
  }

  /// Writes the remaining buffer and closes the file; throws on any OS error.
  void commit() {
    flush();
    std::FILE* f = file_;
    file_ = nullptr;
    errno = 0;
    if (std::fclose(f) != 0) {
      const int err = errno;
      std::remove(path_.c_str());
      throw_os_error("cannot write file", path_, err);
    }
  }

 private:
  void maybe_flush() {
    if (buffer_.size() >= kFlushBytes) flush();
  }

  void flush() {
    if (buffer_.empty()) return;
    errno = 0;
    const std::size_t written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    if (written != buffer_.size()) throw_os_error("cannot write file", path_, errno);
    buffer_.clear();
  }

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

/// Escapes a string for use inside a double-quoted XML attribute.
std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Number of nodes of the fixed-size VTK cell types; 0 for types accepted with any node count.
int nodes_per_cell(int vtk_cell_type) {
  switch (vtk_cell_type) {
    case 1: return 1;   // VTK_VERTEX
    case 3: return 2;   // VTK_LINE
    case 5: return 3;   // VTK_TRIANGLE
    case 8: return 4;   // VTK_PIXEL
    case 9: return 4;   // VTK_QUAD
    case 10: return 4;  // VTK_TETRA
    case 11: return 8;  // VTK_VOXEL
    case 12: return 8;  // VTK_HEXAHEDRON
    case 13: return 6;  // VTK_WEDGE
    case 14: return 5;  // VTK_PYRAMID
    default: return 0;
  }
}

/// Throws a std::runtime_error about `path` for invalid data.
[[noreturn]] void throw_invalid(const std::string& path, const std::string& detail) {
  throw std::runtime_error(error_message("invalid VTU data", path, detail));
}

/// Checks that every point coordinate is finite.
void validate_points(const std::string& path, const VtuData& data) {
  for (std::size_t i = 0; i < data.points.size(); ++i) {
    if (!data.points[i].allFinite()) {
      throw_invalid(path, "array 'Points': non-finite coordinate at point " + std::to_string(i));
    }
  }
}

/// Checks the cell type, the node count of each cell and that every index names a point.
void validate_cells(const std::string& path, const VtuData& data) {
  if (data.vtk_cell_type < 1 || data.vtk_cell_type > 255) {
    throw_invalid(path, "VTK cell type " + std::to_string(data.vtk_cell_type) + " out of range");
  }
  const int expected = nodes_per_cell(data.vtk_cell_type);
  const auto point_count = static_cast<long long>(data.points.size());
  for (std::size_t c = 0; c < data.cells.size(); ++c) {
    const auto& cell = data.cells[c];
    const auto size = static_cast<int>(cell.size());
    if (cell.empty() || (expected != 0 && size != expected)) {
      throw_invalid(path, "cell " + std::to_string(c) + " has " + std::to_string(size) +
                              " nodes, VTK type " + std::to_string(data.vtk_cell_type) +
                              " needs " + std::to_string(expected));
    }
    for (const int index : cell) {
      if (index < 0 || index >= point_count) {
        throw_invalid(path, "cell " + std::to_string(c) + " index " + std::to_string(index) +
                                " out of range [0, " + std::to_string(point_count) + ")");
      }
    }
  }
}

/// Checks one point array: a name, a positive component count, the value count and finiteness.
void validate_array(const std::string& path, const PointArray& array, std::size_t point_count) {
  const std::string label = "array '" + array.name + "'";
  if (array.name.empty()) throw_invalid(path, "point array with an empty name");
  if (array.components < 1) {
    throw_invalid(path, label + ": NumberOfComponents " + std::to_string(array.components));
  }
  const std::size_t expected = static_cast<std::size_t>(array.components) * point_count;
  if (array.values.size() != expected) {
    throw_invalid(path, label + ": " + std::to_string(array.values.size()) + " values, expected " +
                            std::to_string(array.components) + " x " +
                            std::to_string(point_count) + " = " + std::to_string(expected));
  }
  for (std::size_t i = 0; i < array.values.size(); ++i) {
    if (!std::isfinite(array.values[i])) {
      throw_invalid(path, label + ": non-finite value at index " + std::to_string(i) + " (point " +
                              std::to_string(i / array.components) + ")");
    }
  }
}

/// Validates the whole grid before anything is written.
void validate(const std::string& path, const VtuData& data) {
  validate_points(path, data);
  validate_cells(path, data);
  for (const auto& array : data.point_data) validate_array(path, array, data.points.size());
}

/// Writes the <Points> element.
void write_points(BufferedFile& out, const VtuData& data) {
  out.put("      <Points>\n");
  out.put("        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
          "format=\"ascii\">\n");
  for (const Vec3& p : data.points) {
    out.put("          ");
    out.put_double(p.x());
    out.put(' ');
    out.put_double(p.y());
    out.put(' ');
    out.put_double(p.z());
    out.put('\n');
  }
  out.put("        </DataArray>\n");
  out.put("      </Points>\n");
}

/// Writes the <Cells> element: connectivity, offsets and types.
void write_cells(BufferedFile& out, const VtuData& data) {
  out.put("      <Cells>\n");
  out.put("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& cell : data.cells) {
    out.put("          ");
    for (std::size_t k = 0; k < cell.size(); ++k) {
      if (k > 0) out.put(' ');
      out.put_int(cell[k]);
    }
    out.put('\n');
  }
  out.put("        </DataArray>\n");
  out.put("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  std::int64_t offset = 0;
  for (const auto& cell : data.cells) {
    offset += static_cast<std::int64_t>(cell.size());
    out.put("          ");
    out.put_int(offset);
    out.put('\n');
  }
  out.put("        </DataArray>\n");
  out.put("        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t c = 0; c < data.cells.size(); ++c) {
    out.put("          ");
    out.put_int(data.vtk_cell_type);
    out.put('\n');
  }
  out.put("        </DataArray>\n");
  out.put("      </Cells>\n");
}

/// Writes one point-data array, one point (tuple) per line.
void write_point_array(BufferedFile& out, const PointArray& array) {
  out.put("        <DataArray type=\"Float64\" Name=\"");
  out.put(xml_escape(array.name));
  out.put("\" NumberOfComponents=\"");
  out.put_int(array.components);
  out.put("\" format=\"ascii\">\n");
  const auto components = static_cast<std::size_t>(array.components);
  for (std::size_t i = 0; i < array.values.size(); i += components) {
    out.put("          ");
    for (std::size_t k = 0; k < components; ++k) {
      if (k > 0) out.put(' ');
      out.put_double(array.values[i + k]);
    }
    out.put('\n');
  }
  out.put("        </DataArray>\n");
}

/// Writes the <PointData> element.
void write_point_data(BufferedFile& out, const VtuData& data) {
  out.put("      <PointData>\n");
  for (const auto& array : data.point_data) write_point_array(out, array);
  out.put("      </PointData>\n");
}

/// Renames `from` over `to`; on failure removes `from` and throws naming `to`.
void replace_file(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) {
    std::remove(from.c_str());
    throw std::runtime_error(error_message("cannot replace file", to, ec.message()));
  }
}

}  // namespace

void write_vtu(const std::string& path, const VtuData& data) {
  validate(path, data);
  BufferedFile out(path);
  out.put("<?xml version=\"1.0\"?>\n");
  out.put("<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  out.put("  <UnstructuredGrid>\n");
  out.put("    <Piece NumberOfPoints=\"");
  out.put_int(static_cast<std::int64_t>(data.points.size()));
  out.put("\" NumberOfCells=\"");
  out.put_int(static_cast<std::int64_t>(data.cells.size()));
  out.put("\">\n");
  write_points(out, data);
  write_cells(out, data);
  write_point_data(out, data);
  out.put("    </Piece>\n");
  out.put("  </UnstructuredGrid>\n");
  out.put("</VTKFile>\n");
  out.commit();
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!std::isfinite(entries[i].time)) {
      throw std::runtime_error(error_message("invalid PVD data", path,
                                             "entry " + std::to_string(i) + " ('" +
                                                 entries[i].file + "') has a non-finite time"));
    }
  }
  const std::string tmp = path + ".tmp";
  {
    BufferedFile out(tmp);
    out.put("<?xml version=\"1.0\"?>\n");
    out.put("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    out.put("  <Collection>\n");
    for (const auto& entry : entries) {
      out.put("    <DataSet timestep=\"");
      out.put_double(entry.time);
      out.put("\" part=\"");
      out.put_int(entry.part);
      out.put("\" name=\"");
      out.put(xml_escape(entry.name));
      out.put("\" file=\"");
      out.put(xml_escape(entry.file));
      out.put("\"/>\n");
    }
    out.put("  </Collection>\n");
    out.put("</VTKFile>\n");
    out.commit();
  }
  replace_file(tmp, path);
}

std::vector<std::vector<int>> vertex_cells(int point_count) {
  if (point_count < 0) {
    throw std::invalid_argument("fascia::vertex_cells: negative point count " +
                                std::to_string(point_count));
  }
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(point_count));
  for (int i = 0; i < point_count; ++i) cells[static_cast<std::size_t>(i)] = {i};
  return cells;
}

}  // namespace fascia
