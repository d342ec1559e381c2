#include "fascia/shell/shell_mesh.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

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
    if (!m_in) throw std::invalid_argument(path + ": cannot open the shell mesh file");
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
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(m_path + ":" + std::to_string(m_line) + ": " + what);
  }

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

struct RawMesh {
  std::map<long, Vec3> nodes;
  std::vector<std::array<long, 3>> triangles;
};

void read_nodes(LineReader& r, double version, RawMesh& raw) {
  if (version < 4.0) {
    std::istringstream h = r.fields();
    const long n = read_value<long>(h, r, "the node count");
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      const long tag = read_value<long>(s, r, "a node tag");
      Vec3 x;
      for (int d = 0; d < 3; ++d) x[d] = read_value<double>(s, r, "3 node coordinates");
      raw.nodes[tag] = x;
    }
    return;
  }
  std::istringstream h = r.fields();
  const long blocks = read_value<long>(h, r, "the number of node blocks");
  for (long bl = 0; bl < blocks; ++bl) {
    std::istringstream bh = r.fields();
    read_value<int>(bh, r, "the entity dimension");
    read_value<int>(bh, r, "the entity tag");
    const int parametric = read_value<int>(bh, r, "the parametric flag");
    const long n = read_value<long>(bh, r, "the block's node count");
    if (parametric) r.fail("parametric node coordinates are not supported");
    std::vector<long> tags(n);
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      tags[k] = read_value<long>(s, r, "a node tag");
    }
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      Vec3 x;
      for (int d = 0; d < 3; ++d) x[d] = read_value<double>(s, r, "3 node coordinates");
      raw.nodes[tags[k]] = x;
    }
  }
}

void read_triangle_nodes(std::istringstream& s, const LineReader& r, RawMesh& raw) {
  std::array<long, 3> t;
  for (long& v : t) v = read_value<long>(s, r, "3 triangle nodes");
  raw.triangles.push_back(t);
}

void read_elements(LineReader& r, double version, RawMesh& raw) {
  constexpr int kTriangle = 2;
  if (version < 4.0) {
    std::istringstream h = r.fields();
    const long n = read_value<long>(h, r, "the element count");
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      read_value<long>(s, r, "an element tag");
      const int type = read_value<int>(s, r, "an element type");
      const int ntags = read_value<int>(s, r, "the number of tags");
      for (int t = 0; t < ntags; ++t) read_value<long>(s, r, "a tag");
      if (type == kTriangle) read_triangle_nodes(s, r, raw);
    }
    return;
  }
  std::istringstream h = r.fields();
  const long blocks = read_value<long>(h, r, "the number of element blocks");
  for (long bl = 0; bl < blocks; ++bl) {
    std::istringstream bh = r.fields();
    read_value<int>(bh, r, "the entity dimension");
    read_value<int>(bh, r, "the entity tag");
    const int type = read_value<int>(bh, r, "the element type");
    const long n = read_value<long>(bh, r, "the block's element count");
    for (long k = 0; k < n; ++k) {
      std::istringstream s = r.fields();
      read_value<long>(s, r, "an element tag");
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
  for (const std::array<long, 3>& t : raw.triangles) {
    std::array<int, 3> tri;
    for (int a = 0; a < 3; ++a) {
      const auto node = raw.nodes.find(t[a]);
      if (node == raw.nodes.end()) r.fail("a triangle uses node " + std::to_string(t[a]) + ", which is not in $Nodes");
      auto [it, fresh] = compact.try_emplace(t[a], static_cast<int>(mesh.nodes.size()));
      if (fresh) mesh.nodes.push_back(metres_per_unit * node->second);
      tri[a] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

}  // namespace fascia
