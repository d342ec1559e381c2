/// @file
/// The reader of legacy VTK files (.vtk), ASCII only: DATASET UNSTRUCTURED_GRID (POINTS, CELLS,
/// CELL_TYPES) and POLYDATA (POINTS, POLYGONS; VERTICES and LINES skipped), with the CELLS /
/// POLYGONS of both file versions: "n size" followed by "count i0 i1 ..." per cell (up to 4.2),
/// or OFFSETS and CONNECTIVITY arrays (5.1). Reading stops at POINT_DATA or CELL_DATA: the
/// attributes are not used.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/mesh/mesh_file_support.hpp"
#include "fascia/mesh/text_tokens.hpp"
#include "fascia/mesh/vtk_cells.hpp"

namespace fascia {

namespace {

using detail::TextTokens;
using detail::upper;
using detail::VtkCells;

/// What a legacy file holds.
struct LegacyFile {
  std::string dataset;  // UNSTRUCTURED_GRID | POLYDATA
  VtkCells cells;
  bool have_points = false, have_cells = false, have_types = false;
  int cells_line = 0;
};

/// The point coordinates after "POINTS n type".
void read_points(TextTokens& in, LegacyFile& f, double metres) {
  if (f.have_points) in.fail(in.line(), "POINTS given twice");
  const long long n = in.count("the point count");
  in.check_announced(n, 3, kMaxMeshNodes, "the point count", "points", kBytesPerNode);
  in.next("the data type of POINTS");
  f.cells.points.reserve(static_cast<std::size_t>(std::min(n, 1LL << 20)));  // not trusting n
  for (long long p = 0; p < n; ++p) {
    Vec3 x;
    for (int a = 0; a < 3; ++a) x[a] = in.number("coordinate " + std::to_string(a) + " of point " + std::to_string(p));
    f.cells.points.push_back(metres * x);
  }
  f.have_points = true;
}

/// The cells after "CELLS n size" or "POLYGONS n size" (either layout); `store` false skips them
/// (VERTICES, LINES), reading them only to find what follows.
void read_cell_list(TextTokens& in, LegacyFile& f, const std::string& keyword, bool store) {
  const int header_line = in.line();
  const long long n = in.count("the " + keyword + " count");
  in.check_announced(n, 0, kMaxMeshElements + 1, "the " + keyword + " count", "cells", kBytesPerElement);
  const long long size = in.count("the " + keyword + " size");
  in.check_announced(size, 1, kMaxMeshConnectivity, "the " + keyword + " size", "connectivity integers", kBytesPerInteger);
  VtkCells& cells = f.cells;
  std::vector<long long> offsets, connectivity;
  std::vector<int> lines;
  // Version 5.1 writes OFFSETS and CONNECTIVITY arrays (at least one offset), older versions
  // the cells themselves (none when n is 0).
  const std::string first = n > 0 ? in.next("the cells of " + keyword) : std::string();
  if (n > 0 && upper(first) == "OFFSETS") {
    in.next("the data type of OFFSETS");
    if (n < 1) in.fail(header_line, keyword + " with OFFSETS needs at least 1 offset (cells + 1), got " + std::to_string(n));
    for (long long c = 0; c < n; ++c) {
      const long long o = in.integer("offset " + std::to_string(c));
      if ((c == 0 && o != 0) || (c > 0 && o < offsets.back()) || o > size)
        in.fail(in.line(), "offset " + std::to_string(c) + " is " + std::to_string(o) +
                               (c == 0 ? ", the first must be 0" : ", offsets must increase up to the size " + std::to_string(size)));
      offsets.push_back(o);
      lines.push_back(in.line());
    }
    lines.pop_back();
    if (offsets.back() != size)
      in.fail(in.line(), "the last offset is " + std::to_string(offsets.back()) + ", but " + keyword + " declares " +
                             std::to_string(size) + " connectivity entries");
    const std::string conn = in.next("CONNECTIVITY");
    if (upper(conn) != "CONNECTIVITY") in.fail(in.line(), "expected CONNECTIVITY, got '" + conn + "'");
    in.next("the data type of CONNECTIVITY");
    for (long long k = 0; k < size; ++k) connectivity.push_back(in.integer("connectivity entry " + std::to_string(k)));
  } else {
    // Up to 4.2: "count i0 i1 ..." per cell, n + sum(count) == size integers in all.
    offsets.push_back(0);
    long long read = 0;
    for (long long c = 0; c < n; ++c) {
      long long count = 0;
      if (c == 0) {
        char* end = nullptr;
        errno = 0;
        count = std::strtoll(first.c_str(), &end, 10);
        if (*end != '\0' || errno != 0) in.fail(in.line(), "the point count of cell 0 must be an integer, got '" + first + "'");
      } else {
        count = in.integer("the point count of cell " + std::to_string(c));
      }
      lines.push_back(in.line());
      if (count < 0 || read + 1 + count > size)
        in.fail(in.line(), "cell " + std::to_string(c) + " has " + std::to_string(count) + " points, more than the " +
                               std::to_string(size) + " integers " + keyword + " declares");
      for (long long k = 0; k < count; ++k)
        connectivity.push_back(in.integer("point " + std::to_string(k) + " of cell " + std::to_string(c)));
      read += 1 + count;
      offsets.push_back(static_cast<long long>(connectivity.size()));
    }
    if (read != size)
      in.fail(header_line, keyword + " declares " + std::to_string(size) + " integers, but its " + std::to_string(n) +
                               " cells hold " + std::to_string(read));
  }
  if (!store) return;
  if (f.have_cells) in.fail(header_line, keyword + " given twice");
  f.have_cells = true;
  f.cells_line = header_line;
  cells.offsets = std::move(offsets);
  cells.connectivity = std::move(connectivity);
  cells.lines = std::move(lines);
  if (keyword == "POLYGONS") cells.types.assign(cells.lines.size(), detail::kVtkPolygon);
}

void read_cell_types(TextTokens& in, LegacyFile& f) {
  const int header_line = in.line();
  const long long n = in.count("the CELL_TYPES count");
  in.check_announced(n, 1, kMaxMeshElements, "the CELL_TYPES count", "cells", kBytesPerElement);
  if (f.have_types) in.fail(header_line, "CELL_TYPES given twice");
  if (!f.have_cells) in.fail(header_line, "CELL_TYPES before CELLS");
  if (n != static_cast<long long>(f.cells.lines.size()))
    in.fail(header_line, "CELL_TYPES has " + std::to_string(n) + " entries, but CELLS (line " +
                             std::to_string(f.cells_line) + ") has " + std::to_string(f.cells.lines.size()) + " cells");
  for (long long c = 0; c < n; ++c) {
    f.cells.types.push_back(static_cast<int>(in.integer("the type of cell " + std::to_string(c))));
    f.cells.type_lines.push_back(in.line());
  }
  f.have_types = true;
}

LegacyFile parse_legacy(const std::string& text, const std::string& name, double metres) {
  TextTokens in(text, name);
  std::string line;
  if (!in.next_line(line) || line.rfind("# vtk DataFile Version", 0) != 0)
    throw MeshFileError(name + ":1: not a legacy VTK file (the first line must be '# vtk DataFile Version x.y')");
  if (!in.next_line(line)) throw MeshFileError(name + ":2: unexpected end of file, expected the title line");
  if (!in.next_line(line)) throw MeshFileError(name + ":3: unexpected end of file, expected ASCII or BINARY");
  std::string format = upper(line);
  while (!format.empty() && std::isspace(static_cast<unsigned char>(format.back()))) format.pop_back();
  if (format == "BINARY") in.fail(3, "binary legacy VTK files are not supported: save the file as ASCII");
  if (format != "ASCII") in.fail(3, "expected ASCII or BINARY, got '" + line + "'");
  LegacyFile f;
  const std::string dataset = upper(in.next("DATASET"));
  if (dataset != "DATASET") in.fail(in.line(), "expected DATASET, got '" + dataset + "'");
  f.dataset = upper(in.next("the dataset type"));
  if (f.dataset != "UNSTRUCTURED_GRID" && f.dataset != "POLYDATA")
    in.fail(in.line(), "DATASET " + f.dataset + " is not supported (Fascia reads UNSTRUCTURED_GRID and POLYDATA)");
  const bool grid = f.dataset == "UNSTRUCTURED_GRID";
  while (in.more()) {
    const std::string keyword = upper(in.next("a section"));
    if (keyword == "POINT_DATA" || keyword == "CELL_DATA") break;  // attributes: not used
    if (keyword == "POINTS") {
      read_points(in, f, metres);
    } else if (keyword == "FIELD" || keyword == "METADATA") {
      in.fail(in.line(), keyword + " before the cells is not supported");
    } else if (grid && keyword == "CELLS") {
      read_cell_list(in, f, "CELLS", true);
    } else if (grid && keyword == "CELL_TYPES") {
      read_cell_types(in, f);
    } else if (!grid && keyword == "POLYGONS") {
      read_cell_list(in, f, "POLYGONS", true);
    } else if (!grid && (keyword == "VERTICES" || keyword == "LINES")) {
      read_cell_list(in, f, keyword, false);
    } else if (!grid && keyword == "TRIANGLE_STRIPS") {
      in.fail(in.line(), "TRIANGLE_STRIPS are not supported (save the surface as POLYGONS)");
    } else {
      in.fail(in.line(), "unexpected '" + keyword + "' in a " + f.dataset + " dataset");
    }
  }
  if (!f.have_points) throw MeshFileError(name + ": no POINTS section");
  if (!f.have_cells) throw MeshFileError(name + ": no " + std::string(grid ? "CELLS" : "POLYGONS") + " section");
  if (grid && !f.have_types) throw MeshFileError(name + ": no CELL_TYPES section");
  return f;
}

}  // namespace

VolumeMesh parse_vtk_legacy_volume(const std::string& text, const std::string& name, ElementKind kind,
                                   double metres_per_unit) {
  LegacyFile f = parse_legacy(text, name, metres_per_unit);
  if (f.dataset != "UNSTRUCTURED_GRID")
    throw MeshFileError(name + ": a " + f.dataset + " dataset holds a surface; a volume mesh is an UNSTRUCTURED_GRID");
  return detail::vtk_cells_to_volume(f.cells, kind, name);
}

TriangleMesh parse_vtk_legacy_surface(const std::string& text, const std::string& name, double metres_per_unit) {
  return detail::vtk_cells_to_surface(parse_legacy(text, name, metres_per_unit).cells, name);
}

VolumeMesh read_vtk_legacy_volume(const std::string& path, ElementKind kind, double metres_per_unit) {
  return parse_vtk_legacy_volume(detail::read_mesh_file_bytes(path), path, kind, metres_per_unit);
}

TriangleMesh read_vtk_legacy_surface(const std::string& path, double metres_per_unit) {
  return parse_vtk_legacy_surface(detail::read_mesh_file_bytes(path), path, metres_per_unit);
}

}  // namespace fascia
