#include "fascia/mesh/gmsh_reader.hpp"

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace fascia {

namespace {

constexpr int kGmshTriangle = 2;
constexpr int kGmshTet4 = 4;
constexpr int kGmshHex8 = 5;

/// Lines of the file with their numbers, read token by token.
class LineReader {
 public:
  LineReader(const std::string& text, std::string name) : m_name(std::move(name)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      m_lines.push_back(line);
    }
  }

  bool done() const { return m_next >= m_lines.size(); }
  /// Lines not read yet.
  long long remaining() const { return static_cast<long long>(m_lines.size() - std::min(m_next, m_lines.size())); }
  int line_number() const { return static_cast<int>(m_next); }  // 1-based number of the last line read
  std::string fail_prefix(int line) const { return m_name + ":" + std::to_string(line) + ": "; }
  [[noreturn]] void fail(const std::string& what) const {
    throw MeshFileError(m_name + ":" + std::to_string(line_number()) + ": " + what);
  }

  /// The next line, split into tokens ("" at the end of the file is an error naming `expected`).
  std::vector<std::string> tokens(const std::string& expected) {
    if (done()) {
      m_next = m_lines.size();
      fail("unexpected end of file, expected " + expected);
    }
    std::istringstream in(m_lines[m_next++]);
    std::vector<std::string> out;
    for (std::string t; in >> t;) out.push_back(t);
    return out;
  }
  std::string line(const std::string& expected) {
    const std::vector<std::string> t = tokens(expected);
    return t.empty() ? std::string() : t[0];
  }

  long long integer(const std::string& token, const std::string& what) const {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(token.c_str(), &end, 10);
    if (token.empty() || *end != '\0' || errno != 0) fail(what + " must be an integer, got '" + token + "'");
    return v;
  }
  double number(const std::string& token, const std::string& what) const {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
      fail(what + " must be a finite number, got '" + token + "'");
    return v;
  }
  /// Exactly `n` tokens (or at least n when `at_least`).
  void expect_count(const std::vector<std::string>& t, std::size_t n, const std::string& what,
                    bool at_least = false) const {
    if (at_least ? t.size() < n : t.size() != n)
      fail(what + ": expected " + (at_least ? "at least " : "") + std::to_string(n) + " values, got " +
           std::to_string(t.size()));
  }

 private:
  std::string m_name;
  std::vector<std::string> m_lines;
  std::size_t m_next = 0;
};

struct RawMesh {
  std::int64_t node_total = 0, element_total = 0;  // counts announced so far (size_limits.hpp)
  std::map<long long, Vec3> nodes;  // ordered: node numbering follows the tags
  std::vector<long long> tets, hexes, triangles;  // node tags
  std::vector<int> tet_lines, hex_lines, triangle_lines;
  int other_volume_type = 0;
  int other_volume_line = 0;
};

/// Node count of the element types that may appear (0: unknown). Lower-dimensional ones are skipped.
int gmsh_node_count(int type) {
  switch (type) {
    case 1: return 2;     // line
    case 2: return 3;     // triangle
    case 3: return 4;     // quadrangle
    case 4: return 4;     // tetrahedron
    case 5: return 8;     // hexahedron
    case 6: return 6;     // prism
    case 7: return 5;     // pyramid
    case 8: return 3;     // second-order line
    case 9: return 6;     // second-order triangle
    case 10: return 9;    // second-order quadrangle
    case 11: return 10;   // second-order tetrahedron
    case 12: return 27;   // second-order hexahedron
    case 15: return 1;    // point
    case 16: return 8;    // serendipity quadrangle
    case 17: return 20;   // serendipity hexahedron
    case 18: return 15;   // second-order prism
    case 19: return 13;   // serendipity pyramid
    default: return 0;
  }
}

bool is_lower_dimensional(int type) { return type == 1 || type == 2 || type == 3 || type == 8 || type == 9 ||
                                             type == 10 || type == 15 || type == 16; }

void add_element(LineReader& in, RawMesh& raw, int type, const std::vector<std::string>& t, std::size_t first_node) {
  const int n = gmsh_node_count(type);
  if (n == 0) in.fail("unknown element type " + std::to_string(type));
  in.expect_count(t, first_node + n, "element of type " + std::to_string(type));
  if (type == kGmshTriangle) {
    raw.triangle_lines.push_back(in.line_number());
    for (int a = 0; a < n; ++a) raw.triangles.push_back(in.integer(t[first_node + a], "node tag"));
    return;
  }
  if (is_lower_dimensional(type)) return;
  if (type != kGmshTet4 && type != kGmshHex8) {
    if (!raw.other_volume_type) {
      raw.other_volume_type = type;
      raw.other_volume_line = in.line_number();
    }
    return;
  }
  std::vector<long long>& out = type == kGmshTet4 ? raw.tets : raw.hexes;
  (type == kGmshTet4 ? raw.tet_lines : raw.hex_lines).push_back(in.line_number());
  for (int a = 0; a < n; ++a) out.push_back(in.integer(t[first_node + a], "node tag"));
}

void add_node(LineReader& in, RawMesh& raw, long long tag, const std::vector<std::string>& xyz, std::size_t first) {
  const Vec3 x(in.number(xyz[first], "x"), in.number(xyz[first + 1], "y"), in.number(xyz[first + 2], "z"));
  if (!raw.nodes.emplace(tag, x).second) in.fail("node " + std::to_string(tag) + " is defined twice");
}

void expect_end(LineReader& in, const std::string& section) {
  const std::string end = in.line("$End" + section);
  if (end != "$End" + section) in.fail("expected $End" + section + ", got '" + end + "'");
}

long long count_at_least_zero(LineReader& in, const std::string& token, const std::string& what) {
  const long long n = in.integer(token, what);
  if (n < 0) in.fail(what + " must be >= 0");
  return n;
}

/// A count of `items` that adds to `total` (checked against `limit` in 64 bits, before anything
/// is read or allocated) and needs `lines_each` lines of the file per item: a count the file
/// cannot hold fails at once, at the header's line.
long long announced_count(LineReader& in, const std::string& token, const std::string& what, std::int64_t& total,
                          std::int64_t limit, const char* items, double bytes_each, long long lines_each) {
  const long long n = count_at_least_zero(in, token, what);
  if (__builtin_add_overflow(total, static_cast<std::int64_t>(n), &total)) total = std::numeric_limits<std::int64_t>::max();
  std::string message;
  if (exceeds_size_limit(total, limit, items, bytes_each, " per mesh", message)) in.fail(what + ": the file " + message);
  if (lines_each > 0 && n > in.remaining() / lines_each)
    in.fail(what + " is " + std::to_string(n) + ", but only " + std::to_string(in.remaining()) + " lines follow");
  return n;
}

void read_nodes_v2(LineReader& in, RawMesh& raw) {
  std::vector<std::string> t = in.tokens("the node count");
  in.expect_count(t, 1, "$Nodes header");
  const long long n = announced_count(in, t[0], "node count", raw.node_total, kMaxMeshNodes, "nodes", kBytesPerNode, 1);
  for (long long k = 0; k < n; ++k) {
    t = in.tokens("a node");
    in.expect_count(t, 4, "node (tag x y z)");
    add_node(in, raw, in.integer(t[0], "node tag"), t, 1);
  }
  expect_end(in, "Nodes");
}

void read_elements_v2(LineReader& in, RawMesh& raw) {
  std::vector<std::string> t = in.tokens("the element count");
  in.expect_count(t, 1, "$Elements header");
  const long long n =
      announced_count(in, t[0], "element count", raw.element_total, kMaxMeshElements, "elements", kBytesPerElement, 1);
  for (long long k = 0; k < n; ++k) {
    t = in.tokens("an element");
    in.expect_count(t, 3, "element (tag type tag-count ...)", true);
    const int type = static_cast<int>(in.integer(t[1], "element type"));
    const long long tags = count_at_least_zero(in, t[2], "tag count");
    add_element(in, raw, type, t, 3 + static_cast<std::size_t>(tags));
  }
  expect_end(in, "Elements");
}

void read_nodes_v4(LineReader& in, RawMesh& raw) {
  std::vector<std::string> t = in.tokens("the $Nodes header");
  in.expect_count(t, 4, "$Nodes header (blocks nodes min-tag max-tag)");
  const long long blocks = count_at_least_zero(in, t[0], "block count");
  std::int64_t announced = 0;
  announced_count(in, t[1], "node count", announced, kMaxMeshNodes, "nodes", kBytesPerNode, 2);
  for (long long b = 0; b < blocks; ++b) {
    t = in.tokens("a node block header");
    in.expect_count(t, 4, "node block header (dim entity parametric count)");
    const bool parametric = in.integer(t[2], "parametric flag") != 0;
    const long long n =
        announced_count(in, t[3], "node count of the block", raw.node_total, kMaxMeshNodes, "nodes", kBytesPerNode, 2);
    std::vector<long long> tags;
    for (long long k = 0; k < n; ++k) {
      const std::vector<std::string> tag = in.tokens("a node tag");
      in.expect_count(tag, 1, "node tag");
      tags.push_back(in.integer(tag[0], "node tag"));
    }
    for (long long k = 0; k < n; ++k) {
      const std::vector<std::string> xyz = in.tokens("node coordinates");
      if (parametric)
        in.expect_count(xyz, 3, "node coordinates", true);
      else
        in.expect_count(xyz, 3, "node coordinates (x y z)");
      add_node(in, raw, tags[k], xyz, 0);
    }
  }
  expect_end(in, "Nodes");
}

void read_elements_v4(LineReader& in, RawMesh& raw) {
  std::vector<std::string> t = in.tokens("the $Elements header");
  in.expect_count(t, 4, "$Elements header (blocks elements min-tag max-tag)");
  const long long blocks = count_at_least_zero(in, t[0], "block count");
  std::int64_t announced = 0;
  announced_count(in, t[1], "element count", announced, kMaxMeshElements, "elements", kBytesPerElement, 1);
  for (long long b = 0; b < blocks; ++b) {
    t = in.tokens("an element block header");
    in.expect_count(t, 4, "element block header (dim entity type count)");
    const int type = static_cast<int>(in.integer(t[2], "element type"));
    const long long n = announced_count(in, t[3], "element count of the block", raw.element_total, kMaxMeshElements,
                                        "elements", kBytesPerElement, 1);
    for (long long k = 0; k < n; ++k) add_element(in, raw, type, in.tokens("an element"), 1);
  }
  expect_end(in, "Elements");
}

void skip_section(LineReader& in, const std::string& name) {
  const std::string end = "$End" + name.substr(1);
  while (in.line(end) != end) {
  }
}

/// Positions of all nodes (scaled) in tag order, and the index of each tag.
std::vector<Vec3> node_positions(const RawMesh& raw, double metres, std::unordered_map<long long, int>& index) {
  std::vector<Vec3> nodes;
  for (const auto& [tag, x] : raw.nodes) {
    index.emplace(tag, static_cast<int>(nodes.size()));
    nodes.push_back(metres * x);
  }
  return nodes;
}

/// Node indices of the element tags (`n` per element, read at `lines`).
std::vector<int> node_indices(const LineReader& in, const std::unordered_map<long long, int>& index,
                              const std::vector<long long>& tags, const std::vector<int>& lines, int n) {
  std::vector<int> out;
  out.reserve(tags.size());
  for (std::size_t k = 0; k < tags.size(); ++k) {
    const auto it = index.find(tags[k]);
    if (it == index.end())
      throw MeshFileError(in.fail_prefix(lines[k / n]) + "element references node " + std::to_string(tags[k]) +
                          ", which $Nodes does not define");
    out.push_back(it->second);
  }
  return out;
}

/// Converts the tags of one element kind to a VolumeMesh over all nodes.
VolumeMesh to_mesh(LineReader& in, const RawMesh& raw, ElementKind kind, double metres) {
  VolumeMesh mesh;
  mesh.kind = kind;
  std::unordered_map<long long, int> index;
  mesh.nodes = node_positions(raw, metres, index);
  mesh.connectivity = kind == ElementKind::Tet4 ? node_indices(in, index, raw.tets, raw.tet_lines, 4)
                                                : node_indices(in, index, raw.hexes, raw.hex_lines, 8);
  return mesh;
}

/// The sections of the file (nodes and elements), checked line by line.
RawMesh parse_raw(LineReader& in, const std::string& name) {
  std::string version;
  bool have_nodes = false, have_elements = false;
  RawMesh raw;
  while (!in.done()) {
    const std::vector<std::string> t = in.tokens("a section");
    if (t.empty()) continue;
    const std::string& section = t[0];
    if (section == "$MeshFormat") {
      const std::vector<std::string> f = in.tokens("the format line");
      in.expect_count(f, 3, "$MeshFormat (version file-type data-size)");
      version = f[0];
      if (version != "2.2" && version != "4.1")
        in.fail("unsupported .msh version " + version + " (Fascia reads ASCII 2.2 and 4.1)");
      if (f[1] != "0") in.fail("binary .msh files are not supported: save the mesh as ASCII");
      expect_end(in, "MeshFormat");
    } else if (section == "$Nodes" || section == "$Elements") {
      if (version.empty()) in.fail(section + " before $MeshFormat");
      if (section == "$Nodes") {
        version == "2.2" ? read_nodes_v2(in, raw) : read_nodes_v4(in, raw);
        have_nodes = true;
      } else {
        version == "2.2" ? read_elements_v2(in, raw) : read_elements_v4(in, raw);
        have_elements = true;
      }
    } else if (section.rfind("$", 0) == 0 && section.rfind("$End", 0) != 0) {
      skip_section(in, section);
    } else {
      in.fail("expected a section such as $Nodes, got '" + section + "'");
    }
  }
  if (version.empty()) throw MeshFileError(name + ": not a gmsh file (no $MeshFormat section)");
  if (!have_nodes || !have_elements) throw MeshFileError(name + ": no " + std::string(have_nodes ? "$Elements" : "$Nodes") + " section");
  return raw;
}

}  // namespace

VolumeMesh parse_gmsh(const std::string& text, const std::string& name, ElementKind kind, double metres) {
  LineReader in(text, name);
  const RawMesh raw = parse_raw(in, name);
  const std::size_t tets = raw.tets.size() / 4, hexes = raw.hexes.size() / 8;
  if (tets && hexes)
    throw MeshFileError(name + ": mixes " + std::to_string(tets) + " tetrahedra and " + std::to_string(hexes) +
                        " hexahedra; a body uses one kind");
  if ((kind == ElementKind::Tet4 ? tets : hexes) == 0) {
    std::string what = name + ": has no " + (kind == ElementKind::Tet4 ? "4-node tetrahedra" : "8-node hexahedra");
    if (tets || hexes) what += std::string(" (it has ") + (tets ? "tetrahedra: use model: fem_tet" : "hexahedra: use model: fem_hex") + ")";
    if (raw.other_volume_type)
      what += " (line " + std::to_string(raw.other_volume_line) + " has an element of unsupported type " +
              std::to_string(raw.other_volume_type) + ")";
    throw MeshFileError(what);
  }
  if (raw.other_volume_type)
    throw MeshFileError(name + ":" + std::to_string(raw.other_volume_line) + ": element type " +
                        std::to_string(raw.other_volume_type) +
                        " is not supported (only 4-node tetrahedra, type 4, and 8-node hexahedra, type 5)");
  VolumeMesh mesh = to_mesh(in, raw, kind, metres);
  drop_unused_nodes(mesh);
  orient_tetrahedra(mesh);
  try {
    validate_mesh(mesh);
  } catch (const std::invalid_argument& e) {
    throw MeshFileError(name + ": " + e.what());
  }
  return mesh;
}

TriangleMesh parse_gmsh_surface(const std::string& text, const std::string& name, double metres) {
  LineReader in(text, name);
  const RawMesh raw = parse_raw(in, name);
  if (raw.triangles.empty()) throw MeshFileError(name + ": has no 3-node triangles (gmsh element type 2)");
  TriangleMesh mesh;
  std::unordered_map<long long, int> index;
  mesh.nodes = node_positions(raw, metres, index);
  const std::vector<int> corners = node_indices(in, index, raw.triangles, raw.triangle_lines, 3);
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    if (corners[k] == corners[k + 1] || corners[k + 1] == corners[k + 2] || corners[k + 2] == corners[k])
      throw MeshFileError(in.fail_prefix(raw.triangle_lines[k / 3]) + "triangle repeats a node");
    mesh.triangles.push_back({corners[k], corners[k + 1], corners[k + 2]});
  }
  detail::finish_surface_mesh(mesh, name);
  return mesh;
}

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshFileError(path + ": cannot open the mesh file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

VolumeMesh read_gmsh(const std::string& path, ElementKind kind, double metres) {
  return parse_gmsh(file_text(path), path, kind, metres);
}

TriangleMesh read_gmsh_surface(const std::string& path, double metres) {
  return parse_gmsh_surface(file_text(path), path, metres);
}

}  // namespace fascia
