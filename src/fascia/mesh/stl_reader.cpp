/// @file
/// The reader of STL files, binary and ASCII. A file is binary when its size is exactly what the
/// facet count in its bytes 80-83 announces (84 + 50 per facet), whatever its first bytes say
/// (some CAD exporters begin a binary file's header with "solid"); otherwise it is ASCII if it
/// begins with "solid" (after a UTF-8 byte order mark, if any), and an error naming the size
/// mismatch if it does not. Facet normals are
/// not used (the corners' order gives the orientation), nor the binary attribute bytes.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/mesh/mesh_file_support.hpp"
#include "fascia/mesh/text_tokens.hpp"

namespace fascia {

namespace {

using detail::TextTokens;
using detail::upper;

constexpr std::size_t kHeaderBytes = 84;  // 80 bytes of text, the facet count
constexpr std::size_t kFacetBytes = 50;   // normal and 3 corners (12 float32), 2 attribute bytes

std::uint32_t little_endian_u32(const char* at) {
  const auto* b = reinterpret_cast<const unsigned char*>(at);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float little_endian_float(const char* at) { return std::bit_cast<float>(little_endian_u32(at)); }

bool starts_with_solid(std::string_view bytes) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  return first != std::string::npos && upper(std::string(bytes.substr(first, 5))) == "SOLID";
}

/// True if the file's size is the one its binary header announces.
bool is_binary_stl(const std::string& bytes) {
  if (bytes.size() < kHeaderBytes) return false;
  const std::uint64_t facets = little_endian_u32(bytes.data() + 80);
  return bytes.size() == kHeaderBytes + kFacetBytes * facets;
}

void check_facet_count(std::uint64_t facets, const std::string& where) {
  std::string message;
  if (exceeds_size_limit(static_cast<std::int64_t>(facets), kMaxMeshElements, "facets", kBytesPerElement, " per mesh",
                         message))
    throw MeshFileError(where + ": the file " + message);
}

TriangleMesh parse_binary(const std::string& bytes, const std::string& name, double metres) {
  const std::uint32_t facets = little_endian_u32(bytes.data() + 80);
  check_facet_count(facets, name);
  TriangleMesh mesh;
  mesh.nodes.reserve(3 * std::size_t{facets});
  mesh.triangles.reserve(facets);
  for (std::uint32_t f = 0; f < facets; ++f) {
    const char* facet = bytes.data() + kHeaderBytes + kFacetBytes * f;
    for (int corner = 0; corner < 3; ++corner) {
      Vec3 x;
      for (int d = 0; d < 3; ++d) x[d] = little_endian_float(facet + 12 * (1 + corner) + 4 * d);
      x *= metres;
      if (!x.allFinite())
        throw MeshFileError(name + ": corner " + std::to_string(corner) + " of facet " + std::to_string(f) +
                            " is not finite" + (metres != 1.0 ? " (after scaling to metres)" : ""));
      mesh.nodes.push_back(x);
    }
    const int n = 3 * static_cast<int>(f);
    mesh.triangles.push_back({n, n + 1, n + 2});
  }
  return mesh;
}

/// The next token, which must be `keyword` (any case).
void expect(TextTokens& in, const std::string& keyword, const std::string& context) {
  const std::string t = in.next(keyword + " " + context);
  if (upper(t) != upper(keyword)) in.fail(in.line(), "expected '" + keyword + "' " + context + ", got '" + t + "'");
}

/// Skips the rest of the line of the last token (the name after solid / endsolid).
void skip_rest_of_line(TextTokens& in) {
  const int line = in.line();
  while (in.next_token_line() == line) in.next("");
}

/// One "facet normal ... outer loop vertex x3 endloop endfacet" after its "facet".
void parse_ascii_facet(TextTokens& in, TriangleMesh& mesh, double metres) {
  const std::string facet = "in facet " + std::to_string(mesh.triangle_count());
  expect(in, "normal", facet);
  for (int d = 0; d < 3; ++d) in.next("a component of the facet normal");  // not used: exporters write nan
  expect(in, "outer", facet);
  expect(in, "loop", facet);
  for (int corner = 0; corner < 3; ++corner) {
    const std::string t = in.next("vertex " + facet);
    if (upper(t) != "VERTEX")
      in.fail(in.line(), "expected 'vertex' " + facet + " (an STL facet has 3 corners, this one " +
                             std::to_string(corner) + "), got '" + t + "'");
    Vec3 x;
    for (int d = 0; d < 3; ++d) x[d] = in.number("coordinate " + std::to_string(d) + " of a vertex " + facet);
    x *= metres;
    if (!x.allFinite()) in.fail(in.line(), "a vertex " + facet + " is not finite after scaling to metres");
    mesh.nodes.push_back(x);
  }
  const std::string t = in.next("endloop " + facet);
  if (upper(t) == "VERTEX")
    in.fail(in.line(), "facet " + std::to_string(mesh.triangle_count()) + " has more than 3 corners (an STL facet is a triangle)");
  if (upper(t) != "ENDLOOP") in.fail(in.line(), "expected 'endloop' " + facet + ", got '" + t + "'");
  expect(in, "endfacet", facet);
  const int n = mesh.node_count() - 3;
  mesh.triangles.push_back({n, n + 1, n + 2});
}

/// "solid name / facets / endsolid name", one or more times.
TriangleMesh parse_ascii(const std::string& text, const std::string& name, double metres) {
  TextTokens in(text, name);
  TriangleMesh mesh;
  expect(in, "solid", "at the start of an ASCII STL file");
  skip_rest_of_line(in);
  for (;;) {
    const std::string t = in.next("'facet' or 'endsolid'");
    const std::string keyword = upper(t);
    if (keyword == "FACET") {
      if (mesh.triangle_count() >= kMaxMeshElements)
        in.fail(in.line(), "the file has more than " + std::to_string(kMaxMeshElements) + " facets, the limit per mesh");
      parse_ascii_facet(in, mesh, metres);
    } else if (keyword == "ENDSOLID") {
      skip_rest_of_line(in);
      if (in.next_token_line() == 0) break;
      expect(in, "solid", "after endsolid (or the end of the file)");
      skip_rest_of_line(in);
    } else {
      in.fail(in.line(), "expected 'facet' or 'endsolid', got '" + t + "'");
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh parse_stl_surface(const std::string& bytes, const std::string& name, double metres_per_unit) {
  if (bytes.empty()) throw MeshFileError(name + ": the file is empty");
  TriangleMesh mesh;
  if (is_binary_stl(bytes)) {
    mesh = parse_binary(bytes, name, metres_per_unit);
  } else if (const std::string_view text = detail::without_utf8_bom(bytes); starts_with_solid(text)) {
    mesh = parse_ascii(text.size() == bytes.size() ? bytes : std::string(text), name, metres_per_unit);
  } else if (bytes.size() < kHeaderBytes) {
    throw MeshFileError(name + ": not an ASCII STL (no 'solid') and too short for a binary one (" +
                        std::to_string(bytes.size()) + " bytes, the header alone is 84)");
  } else {
    const std::uint32_t facets = little_endian_u32(bytes.data() + 80);
    const std::uint64_t expected = kHeaderBytes + std::uint64_t{kFacetBytes} * facets;
    throw MeshFileError(name + ": binary STL declares " + std::to_string(facets) + " facets, which take " +
                        std::to_string(expected) + " bytes, but the file has " + std::to_string(bytes.size()) +
                        (bytes.size() < expected ? " (truncated)" : ""));
  }
  if (mesh.triangles.empty()) throw MeshFileError(name + ": has no triangles");
  detail::finish_surface_mesh(mesh, name);
  return mesh;
}

TriangleMesh read_stl_surface(const std::string& path, double metres_per_unit) {
  return parse_stl_surface(detail::read_mesh_file_bytes(path), path, metres_per_unit);
}

}  // namespace fascia
