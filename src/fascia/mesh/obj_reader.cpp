/// @file
/// The reader of Wavefront OBJ files: the vertices (`v x y z`, with an optional `w` or an r g b
/// colour) and the polygon faces (`f`), whose corners are `v`, `v/vt`, `v//vn` or `v/vt/vn` with
/// 1-based or negative (relative) vertex indices; polygons are split into triangles
/// (polygon_triangulation.hpp). A line that ends with a backslash continues on the next one;
/// `#` starts a comment; a UTF-8 byte order mark is skipped. Texture coordinates, normals,
/// groups, objects, smoothing groups, materials, points and lines are not used; a free-form
/// surface (`surf`) is an error, since its shape would be lost, and so is a statement that is not
/// OBJ (a skipped "V 1 2 3" would shift every vertex index after it).

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/mesh/mesh_file_support.hpp"
#include "fascia/mesh/polygon_triangulation.hpp"

namespace fascia {

namespace {

/// One statement: its words and the line it starts on.
struct Statement {
  std::vector<std::string> words;
  int line = 0;
};

/// Reads the file statement by statement, joining continued lines and dropping comments.
class ObjStatements {
 public:
  explicit ObjStatements(std::string_view text) : m_text(text) {}

  bool next(Statement& s) {
    s.words.clear();
    while (s.words.empty()) {
      if (m_pos >= m_text.size()) return false;
      s.line = m_line + 1;
      read_logical_line(s.words);
    }
    return true;
  }

 private:
  /// Splits the next line (and the lines it continues on) into words.
  void read_logical_line(std::vector<std::string>& words) {
    std::string word;
    bool comment = false;
    while (m_pos < m_text.size()) {
      char c = m_text[m_pos++];
      if (c == '\r' && m_pos < m_text.size() && m_text[m_pos] == '\n') c = m_text[m_pos++];  // CRLF
      if (c == '\n') {
        ++m_line;
        if (!comment && !word.empty() && word.back() == '\\') {  // continued
          word.pop_back();
          if (!word.empty()) words.push_back(word);
          word.clear();
          continue;
        }
        break;
      }
      if (c == '#') comment = true;
      if (comment) continue;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        if (!word.empty()) words.push_back(word);
        word.clear();
      } else {
        word += c;
      }
    }
    if (!word.empty() && !(word == "\\")) words.push_back(word);
  }

  std::string_view m_text;
  std::size_t m_pos = 0;
  int m_line = 0;
};

/// The statements of the OBJ format that carry nothing Fascia uses (texture coordinates,
/// normals, groups, materials, points, lines, curves and their attributes, display options).
bool is_unused_keyword(const std::string& keyword) {
  static const char* const kUnused[] = {"vt",    "vn",    "vp",       "p",          "l",         "g",
                                        "o",     "s",     "mg",       "usemtl",     "mtllib",    "cstype",
                                        "deg",   "bmat",  "step",     "curv",       "curv2",     "parm",
                                        "trim",  "hole",  "scrv",     "sp",         "end",       "con",
                                        "bevel", "c_interp", "d_interp", "lod",     "shadow_obj", "trace_obj",
                                        "ctech", "stech", "maplib",   "usemap",     "call",      "csh"};
  for (const char* k : kUnused)
    if (keyword == k) return true;
  return false;
}

/// What the file holds: the vertices and each face's corners (0-based vertex indices, or
/// -1 - k for a 1-based index k not checked yet) and line.
struct ObjFile {
  std::vector<Vec3> vertices;
  std::vector<long long> corners;
  std::vector<std::size_t> face_begin{0};
  std::vector<int> face_line;
};

class ObjParser {
 public:
  ObjParser(std::string name, double metres) : m_name(std::move(name)), m_metres(metres) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw MeshFileError(m_name + ":" + std::to_string(line) + ": " + what);
  }

  double number(const Statement& s, std::size_t k) const {
    const std::string& t = s.words[k];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (*end != '\0' || (errno != 0 && std::abs(v) > 1.0) || !std::isfinite(v))
      fail(s.line, "number " + std::to_string(k) + " of the vertex must be a finite number, got '" + t + "'");
    return v;
  }

  /// v x y z [w] or v x y z r g b [a]: the colour is ignored.
  void vertex(const Statement& s) {
    const std::size_t n = s.words.size() - 1;
    if (n != 3 && n != 4 && n != 6 && n != 7)
      fail(s.line, "a vertex has 3 coordinates (and an optional w, or an r g b colour), this one has " +
                       std::to_string(n) + " numbers");
    if (static_cast<std::int64_t>(m_file.vertices.size()) >= kMaxMeshNodes)
      fail(s.line, "the file has more than " + std::to_string(kMaxMeshNodes) + " vertices, the limit per mesh");
    Vec3 x(number(s, 1), number(s, 2), number(s, 3));
    if (n == 4) {
      const double w = number(s, 4);
      if (w == 0.0) fail(s.line, "the vertex's weight w is 0 (a point at infinity)");
      x /= w;
    }
    x *= m_metres;
    if (!x.allFinite()) fail(s.line, "the vertex is not finite after scaling to metres");
    m_file.vertices.push_back(x);
  }

  /// The vertex index of one corner "v", "v/vt", "v//vn" or "v/vt/vn".
  long long corner(const Statement& s, const std::string& word) const {
    const std::size_t slash = word.find('/');
    const std::string index = word.substr(0, slash);
    char* end = nullptr;
    errno = 0;
    const long long k = std::strtoll(index.c_str(), &end, 10);
    if (index.empty() || *end != '\0' || errno != 0)
      fail(s.line, "a face corner must start with a vertex index, got '" + word + "'");
    if (slash != std::string::npos && word.find_first_not_of("0123456789-/", slash) != std::string::npos)
      fail(s.line, "a face corner is v, v/vt, v//vn or v/vt/vn, got '" + word + "'");
    if (k == 0) fail(s.line, "vertex index 0 in a face: OBJ indices start at 1");
    if (k > 0) return -k;  // checked once every vertex is read
    const long long defined = static_cast<long long>(m_file.vertices.size());
    if (-k > defined)
      fail(s.line, "relative vertex index " + std::to_string(k) + " in a face, but only " + std::to_string(defined) +
                       " vertices are defined before it");
    return defined + k;
  }

  void face(const Statement& s) {
    const std::size_t n = s.words.size() - 1;
    if (n < 3) fail(s.line, "a face needs at least 3 corners, this one has " + std::to_string(n));
    if (static_cast<std::int64_t>(m_file.corners.size() + n) > kMaxMeshConnectivity)
      fail(s.line, "the faces have more than " + std::to_string(kMaxMeshConnectivity) + " corners, the limit per mesh");
    for (std::size_t k = 1; k <= n; ++k) m_file.corners.push_back(corner(s, s.words[k]));
    m_file.face_begin.push_back(m_file.corners.size());
    m_file.face_line.push_back(s.line);
  }

  void statement(const Statement& s) {
    const std::string& keyword = s.words[0];
    if (keyword == "v") {
      vertex(s);
    } else if (keyword == "f" || keyword == "fo") {  // fo: the old name of f
      face(s);
    } else if (keyword == "surf") {
      fail(s.line, "free-form surfaces (surf) are not supported: export the surface as polygons");
    } else if (!is_unused_keyword(keyword)) {  // a typo such as "V" would shift every index after it
      fail(s.line, "unknown OBJ statement '" + keyword + "' (the keywords are lower case: v, f, vt, vn, g, o, ...)");
    }
  }

  /// Resolves the 1-based indices and splits the faces into triangles.
  TriangleMesh to_mesh() {
    TriangleMesh mesh;
    mesh.nodes = std::move(m_file.vertices);
    const long long count = static_cast<long long>(mesh.nodes.size());
    std::vector<int> corners;
    for (std::size_t f = 0; f + 1 < m_file.face_begin.size(); ++f) {
      corners.clear();
      for (std::size_t k = m_file.face_begin[f]; k < m_file.face_begin[f + 1]; ++k) {
        long long v = m_file.corners[k];
        if (v < 0) {
          if (-v > count)
            fail(m_file.face_line[f], "a face refers to vertex " + std::to_string(-v) + ", but the file defines " +
                                          std::to_string(count));
          v = -v - 1;
        }
        corners.push_back(static_cast<int>(v));
      }
      try {
        triangulate_polygon(corners, mesh.nodes, mesh.triangles);
      } catch (const std::invalid_argument& e) {
        fail(m_file.face_line[f], e.what());
      }
      if (static_cast<std::int64_t>(mesh.triangles.size()) > kMaxMeshElements)
        fail(m_file.face_line[f], "the faces make more than " + std::to_string(kMaxMeshElements) +
                                      " triangles, the limit per mesh");
    }
    return mesh;
  }

 private:
  std::string m_name;
  double m_metres;
  ObjFile m_file;
};

}  // namespace

TriangleMesh parse_obj_surface(const std::string& text, const std::string& name, double metres_per_unit) {
  if (text.empty()) throw MeshFileError(name + ": the file is empty");
  ObjParser parser(name, metres_per_unit);
  ObjStatements statements(detail::without_utf8_bom(text));
  Statement s;
  while (statements.next(s)) parser.statement(s);
  TriangleMesh mesh = parser.to_mesh();
  if (mesh.triangles.empty()) throw MeshFileError(name + ": has no triangles (no face with 3 or more corners)");
  detail::finish_surface_mesh(mesh, name);
  return mesh;
}

TriangleMesh read_obj_surface(const std::string& path, double metres_per_unit) {
  return parse_obj_surface(detail::read_mesh_file_bytes(path), path, metres_per_unit);
}

}  // namespace fascia
