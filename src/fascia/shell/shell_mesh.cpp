#include "fascia/shell/shell_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file_error.hpp"

namespace fascia {

ShellMesh sheet_mesh(const SheetShape& sheet, int nx, int ny) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("a shell grid needs at least 1 x 1 cells");
  const int normal = sheet_normal_axis(sheet);
  const int a = normal == 0 ? 1 : 0;
  const int b = normal == 2 ? 1 : 2;
  ShellMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      Vec3 x = sheet.min;
      x[a] += (sheet.max[a] - sheet.min[a]) * i / nx;
      x[b] += (sheet.max[b] - sheet.min[b]) * j / ny;
      m.nodes.push_back(x);
    }
  const auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n00 = id(i, j), n10 = id(i + 1, j), n01 = id(i, j + 1), n11 = id(i + 1, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({n00, n10, n11});
        m.triangles.push_back({n00, n11, n01});
      } else {
        m.triangles.push_back({n00, n10, n01});
        m.triangles.push_back({n10, n11, n01});
      }
    }
  return m;
}

namespace {

/// Line reader that remembers the line number for "file:line: message" errors.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : m_path(path), m_in(path) {
    if (!m_in) throw MeshFileError(path + ": cannot open the shell mesh file");
  }
  bool next(std::string& line) {
    while (std::getline(m_in, line)) {
      ++m_line;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  }
  std::istringstream fields() {
    std::string line;
    if (!next(line)) fail("unexpected end of file");
    return std::istringstream(line);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(m_line, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw MeshFileError(m_path + ":" + std::to_string(line) + ": " + what);
  }
  int line() const { return m_line; }

 private:
  std::string m_path;
  std::ifstream m_in;
  int m_line = 0;
};

template <class T>
T read_value(std::istringstream& s, const LineReader& r, const char* what) {
  T v{};
  if (!(s >> v)) r.fail(std::string("expected ") + what);
  return v;
}

/// A count of a header: >= 0, and the running total (`total`, in 64 bits) within `limit`
/// (geometry/size_limits.hpp), checked before anything of that size is read.
long read_count(std::istringstream& s, const LineReader& r, const char* what, std::int64_t& total,
                std::int64_t limit, const char* items, double bytes_each) {
  const long n = read_value<long>(s, r, what);
  if (n < 0) r.fail(std::string(what) + " must be >= 0, got " + std::to_string(n));
  if (__builtin_add_overflow(total, static_cast<std::int64_t>(n), &total)) total = std::numeric_limits<std::int64_t>::max();
  std::string message;
  if (exceeds_size_limit(total, limit, items, bytes_each, " per mesh", message)) r.fail(std::string(what) + ": the file " + message);
  return n;
}

struct RawMesh {
  std::map<long, Vec3> nodes;
  std::vector<std::array<long, 3>> triangles;
  std::vector<int> triangle_lines;
  std::unordered_map<long, int> element_lines;  ///< line of each element tag
  std::map<std::array<long, 3>, int> triangle_of;  ///< sorted node tags -> line
  std::int64_t node_total = 0, element_total = 0;
};

void add_node(LineReader& r, RawMesh& raw, long tag, const Vec3& x) {
  if (!raw.nodes.emplace(tag, x).second) r.fail("node " + std::to_string(tag) + " is defined twice");
}

void read_nodes(LineReader& r, double version, RawMesh& raw) {
  const auto coordinates = [&r]() {
    std::istringstream s = r.fields();
    Vec3 x;
    for (int d = 0; d < 3; ++d) x[d] = read_value<double>(s, r, "3 node coordinates");
    return x;
  };
  if (version < 4.0) {
    std::istringstream h = r.fields();
    const long n = read_count(h, r, "the node count", raw.node_total, kMaxMeshNodes, "nodes", kBytesPerNode);
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      const long tag = read_value<long>(s, r, "a node tag");
      Vec3 x;
      for (int d = 0; d < 3; ++d) x[d] = read_value<double>(s, r, "3 node coordinates");
      add_node(r, raw, tag, x);
    }
    return;
  }
  std::istringstream h = r.fields();
  const long blocks = read_value<long>(h, r, "the number of node blocks");
  std::int64_t announced = 0;
  read_count(h, r, "the total node count", announced, kMaxMeshNodes, "nodes", kBytesPerNode);
  for (long bl = 0; bl < blocks; ++bl) {
    std::istringstream bh = r.fields();
    read_value<int>(bh, r, "the entity dimension");
    read_value<int>(bh, r, "the entity tag");
    const int parametric = read_value<int>(bh, r, "the parametric flag");
    const long n = read_count(bh, r, "the block's node count", raw.node_total, kMaxMeshNodes, "nodes", kBytesPerNode);
    if (parametric) r.fail("parametric node coordinates are not supported");
    std::vector<long> tags;  // filled as read: the count is not trusted for an allocation
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      tags.push_back(read_value<long>(s, r, "a node tag"));
    }
    for (long k = 0; k < n; ++k) add_node(r, raw, tags[static_cast<std::size_t>(k)], coordinates());
  }
}

/// An element tag, which must be new.
void add_element_tag(const LineReader& r, RawMesh& raw, long tag) {
  const auto [it, fresh] = raw.element_lines.emplace(tag, r.line());
  if (!fresh) r.fail("element " + std::to_string(tag) + " is defined twice (first on line " + std::to_string(it->second) + ")");
}

void read_triangle_nodes(std::istringstream& s, const LineReader& r, RawMesh& raw) {
  std::array<long, 3> t;
  for (long& v : t) v = read_value<long>(s, r, "3 triangle nodes");
  std::array<long, 3> key = t;
  std::sort(key.begin(), key.end());
  const auto [it, fresh] = raw.triangle_of.emplace(key, r.line());
  if (!fresh) r.fail("the triangle repeats the nodes of the triangle on line " + std::to_string(it->second));
  raw.triangles.push_back(t);
  raw.triangle_lines.push_back(r.line());
}

void read_elements(LineReader& r, double version, RawMesh& raw) {
  constexpr int kTriangle = 2;
  if (version < 4.0) {
    std::istringstream h = r.fields();
    const long n = read_count(h, r, "the element count", raw.element_total, kMaxMeshElements, "elements", kBytesPerElement);
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      add_element_tag(r, raw, read_value<long>(s, r, "an element tag"));
      const int type = read_value<int>(s, r, "an element type");
      const int ntags = read_value<int>(s, r, "the number of tags");
      for (int t = 0; t < ntags; ++t) read_value<long>(s, r, "a tag");
      if (type == kTriangle) read_triangle_nodes(s, r, raw);
    }
    return;
  }
  std::istringstream h = r.fields();
  const long blocks = read_value<long>(h, r, "the number of element blocks");
  std::int64_t announced = 0;
  read_count(h, r, "the total element count", announced, kMaxMeshElements, "elements", kBytesPerElement);
  for (long bl = 0; bl < blocks; ++bl) {
    std::istringstream bh = r.fields();
    read_value<int>(bh, r, "the entity dimension");
    read_value<int>(bh, r, "the entity tag");
    const int type = read_value<int>(bh, r, "the element type");
    const long n = read_count(bh, r, "the block's element count", raw.element_total, kMaxMeshElements, "elements", kBytesPerElement);
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      add_element_tag(r, raw, read_value<long>(s, r, "an element tag"));
      if (type == kTriangle) read_triangle_nodes(s, r, raw);
    }
  }
}

}  // namespace

ShellMesh read_shell_gmsh(const std::string& path, double metres_per_unit) {
  LineReader r(path);
  RawMesh raw;
  double version = 0.0;
  std::string line;
  while (r.next(line)) {
    if (line.rfind("$MeshFormat", 0) == 0) {
      std::istringstream s = r.fields();
      version = read_value<double>(s, r, "the MSH version");
      const int binary = read_value<int>(s, r, "the file type");
      if (binary != 0) r.fail("binary MSH files are not supported (save as ASCII)");
      if (!(version >= 2.0 && version < 5.0)) r.fail("unsupported MSH version (2.2 and 4.1 are read)");
    } else if (line.rfind("$Nodes", 0) == 0) {
      if (version == 0.0) r.fail("$Nodes before $MeshFormat");
      read_nodes(r, version, raw);
    } else if (line.rfind("$Elements", 0) == 0) {
      if (version == 0.0) r.fail("$Elements before $MeshFormat");
      read_elements(r, version, raw);
    }
  }
  if (raw.triangles.empty()) r.fail("no 3-node triangle in the file");
  ShellMesh mesh;
  std::map<long, int> compact;
  for (std::size_t k = 0; k < raw.triangles.size(); ++k) {
    const std::array<long, 3>& t = raw.triangles[k];
    std::array<int, 3> tri;
    for (int a = 0; a < 3; ++a) {
      const auto node = raw.nodes.find(t[a]);
      if (node == raw.nodes.end())
        r.fail_at(raw.triangle_lines[k], "a triangle uses node " + std::to_string(t[a]) + ", which is not in $Nodes");
      auto [it, fresh] = compact.try_emplace(t[a], static_cast<int>(mesh.nodes.size()));
      if (fresh) mesh.nodes.push_back(metres_per_unit * node->second);
      tri[a] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

}  // namespace fascia
