/// @file
/// Scene files (YAML, docs/scene-format.md) into a validated SceneSpec in SI units.

#include "fascia/scene/scene_loader.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <variant>

#include <yaml-cpp/yaml.h>

#include "fascia/geometry/cut_cells.hpp"
#include "fascia/geometry/quadrature.hpp"
#include "fascia/math/size_limits.hpp"
#include "fascia/scene/yaml_document.hpp"
#include "fascia/scene/yaml_reader.hpp"

namespace fascia {

std::string SourceLocation::str() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (!key.empty()) out += ": " + key;
  return out;
}

void throw_scene_error(const SourceLocation& where, const std::string& what) {
  throw SceneError(where.str() + ": " + what);
}

namespace {

using scene_detail::KeyReader;
using scene_detail::YamlValue;

/// Names of the six frame DOF, in ConstraintSpec::dofs order.
constexpr std::array<std::string_view, 6> kDofNames = {"x", "y", "z", "rx", "ry", "rz"};

/// Reads values whose meaning depends on the scene's length unit.
struct Units {
  double metres = 1.0;  ///< metres per scene length unit

  Vec3 point(const YamlValue& v) const { return v.vec3() * metres; }
  double positive_length(const YamlValue& v) const { return v.number_above(0.0) * metres; }
  double positive_area(const YamlValue& v) const {
    return v.number_above(0.0) * metres * metres;
  }
};

// --- geometry -------------------------------------------------------------------------------

/// Checks lo < hi (strict) or lo <= hi on every axis; the error is located at `max_value`.
void check_ordered(const Vec3& lo, const Vec3& hi, const YamlValue& max_value, bool strict) {
  for (int a = 0; a < 3; ++a) {
    const bool ok = strict ? lo[a] < hi[a] : lo[a] <= hi[a];
    if (!ok) {
      max_value.fail(std::string("must be ") + (strict ? "> min" : ">= min") + " on every axis (" +
                     std::string(kDofNames[a]) + ": min " + std::to_string(lo[a]) + ", max " +
                     std::to_string(hi[a]) + ")");
    }
  }
}

/// Fails at `at` unless max - min is finite on every axis (numbers near the largest double
/// overflow: -1e308 to 1e308 spans infinity).
void check_finite_extent(const Vec3& lo, const Vec3& hi, const YamlValue& at) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(hi[a] - lo[a]))
      at.fail("the extent along " + std::string(kDofNames[a]) + " (max - min) overflows double precision");
}

/// Fails at `at` unless the shape's measure (volume) is a finite number.
void check_finite_measure(double measure, const char* shape, const YamlValue& at) {
  if (!std::isfinite(measure)) at.fail(std::string("the ") + shape + "'s volume overflows double precision");
}

/// `box: {min, max}`, min < max on every axis.
BoxShape read_box(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"min", "max"});
  BoxShape box;
  box.min = units.point(m.at("min"));
  box.max = units.point(m.at("max"));
  check_ordered(box.min, box.max, m.at("max"), /*strict=*/true);
  check_finite_extent(box.min, box.max, m.at("max"));
  const Vec3 e = box.max - box.min;
  check_finite_measure(e.x() * e.y() * e.z(), "box", m.at("max"));
  return box;
}

/// `cylinder: {axis, radius, length, origin}`.
CylinderShape read_cylinder(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"axis", "radius", "length", "origin"});
  CylinderShape c;
  const std::string axis = m.at("axis").choice({"x", "y", "z"});
  c.axis = axis == "x" ? 0 : (axis == "y" ? 1 : 2);
  c.radius = units.positive_length(m.at("radius"));
  c.length = units.positive_length(m.at("length"));
  if (const auto origin = m.get("origin")) c.origin = units.point(*origin);
  const Vec3 far = c.origin + Vec3::Constant(c.length + c.radius);
  const Vec3 near = c.origin - Vec3::Constant(c.radius);
  if (!far.allFinite() || !near.allFinite())
    m.self().fail("the cylinder reaches beyond double precision (origin + length, origin +- radius)");
  check_finite_measure(std::numbers::pi * c.radius * c.radius * c.length, "cylinder", m.at("radius"));
  return c;
}

/// `sheet: {min, max, thickness}` with exactly one zero extent.
SheetShape read_sheet(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"min", "max", "thickness"});
  SheetShape s;
  s.min = units.point(m.at("min"));
  s.max = units.point(m.at("max"));
  int zero_extents = 0;
  for (int a = 0; a < 3; ++a) {
    if (s.max[a] == s.min[a]) {
      ++zero_extents;
    } else if (s.max[a] < s.min[a]) {
      m.at("max").fail("must be >= min on every axis (" + std::string(kDofNames[a]) + ")");
    }
  }
  if (zero_extents != 1) {
    m.at("max").fail("a sheet needs exactly one zero extent (max = min along its normal), got " +
                     std::to_string(zero_extents));
  }
  check_finite_extent(s.min, s.max, m.at("max"));
  s.thickness = units.positive_length(m.at("thickness"));
  const Vec3 e = s.max - s.min;
  check_finite_measure((e.x() * e.y() + e.y() * e.z() + e.z() * e.x()) * s.thickness, "sheet", m.at("thickness"));
  return s;
}

/// `rod: {from, to, area}`; the area scales with the unit squared.
RodShape read_rod(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"from", "to", "area"});
  RodShape r;
  r.from = units.point(m.at("from"));
  r.to = units.point(m.at("to"));
  if (r.from == r.to) m.at("to").fail("must differ from 'from'");
  check_finite_extent(r.from, r.to, m.at("to"));
  if (!std::isfinite((r.to - r.from).norm())) m.at("to").fail("the rod's length overflows double precision");
  r.area = units.positive_area(m.at("area"));
  check_finite_measure(r.area * (r.to - r.from).norm(), "rod", m.at("area"));
  return r;
}

/// `geometry:` exactly one of box, cylinder, sheet, rod.
Primitive read_geometry(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"box", "cylinder", "sheet", "rod"});
  const std::string kind = m.exactly_one_of({"box", "cylinder", "sheet", "rod"});
  const YamlValue shape = m.at(kind);
  if (kind == "box") return read_box(shape, units);
  if (kind == "cylinder") return read_cylinder(shape, units);
  if (kind == "sheet") return read_sheet(shape, units);
  return read_rod(shape, units);
}

// --- frames ---------------------------------------------------------------------------------

/// Axes of the frame grid: 3 for box and cylinder, 2 for a sheet, 1 for a rod.
int grid_dimension(const Primitive& geometry) {
  if (std::holds_alternative<SheetShape>(geometry)) return 2;
  if (std::holds_alternative<RodShape>(geometry)) return 1;
  return 3;
}

/// "box", "cylinder", "sheet" or "rod".
const char* shape_name(const Primitive& geometry) {
  static constexpr std::array<const char*, 4> kNames = {"box", "cylinder", "sheet", "rod"};
  return kNames[geometry.index()];
}

/// Fails at `at` when `count` exceeds `limit` (size_limits.hpp): the message says what the scene
/// asks for, the estimated memory and the limit. Checked before anything of that size exists.
void check_size(std::int64_t count, std::int64_t limit, const std::string& what, double bytes_each,
                const std::string& per, const YamlValue& at) {
  std::string message;
  if (exceeds_size_limit(count, limit, what, bytes_each, per, message)) at.fail(message);
}

/// `grid: [..]`: one count per non-degenerate axis of the geometry, each >= 2; unused entries 1.
std::array<int, 3> read_grid(const YamlValue& v, const Primitive& geometry) {
  const int dim = grid_dimension(geometry);
  const std::string shape = shape_name(geometry);
  const char* what = dim == 3 ? "a volume's" : (dim == 2 ? "a sheet's" : "a rod's");
  const std::vector<YamlValue> counts = v.items();
  if (static_cast<int>(counts.size()) != dim) {
    v.fail("a " + shape + " takes " + std::to_string(dim) + " frame count" +
           (dim > 1 ? "s" : "") + ", got " + std::to_string(counts.size()));
  }
  std::array<int, 3> grid = {1, 1, 1};
  std::int64_t frames = 1;
  for (int a = 0; a < dim; ++a) {
    const int n = counts[a].integer();
    if (n < 2) {
      counts[a].fail("must be >= 2, got " + std::to_string(n) + ": a grid of fewer than 2 frames "
                     "along " + what + " axis cannot interpolate");
    }
    grid[a] = n;
    frames = saturating_product(frames, n);
  }
  check_size(frames, kMaxFramesPerBody, "frames", kBytesPerFrame, " per body", v);
  return grid;
}

/// An optional `[w, x, y, z]` orientation, normalised.
Quat read_orientation(const YamlValue& v) {
  const std::vector<YamlValue> c = v.items();
  if (c.size() != 4) v.fail("expected a quaternion [w, x, y, z], got " + std::to_string(c.size()) +
                            " numbers");
  Quat q(c[0].number(), c[1].number(), c[2].number(), c[3].number());
  if (!(q.norm() > 0.0)) v.fail("the quaternion must not be zero");
  q.normalize();
  return q;
}

/// `list: [{position, orientation}, ...]`, non-empty.
void read_frame_list(const YamlValue& v, const Units& units, FramesSpec& frames) {
  const std::vector<YamlValue> items = v.items();
  if (items.empty()) v.fail("the list of frames is empty");
  check_size(static_cast<std::int64_t>(items.size()), kMaxFramesPerBody, "frames", kBytesPerFrame, " per body", v);
  frames.positions.reserve(items.size());
  frames.orientations.reserve(items.size());
  for (const YamlValue& item : items) {
    const KeyReader f = item.map({"position", "orientation"});
    frames.positions.push_back(units.point(f.at("position")));
    const auto orientation = f.get("orientation");
    frames.orientations.push_back(orientation ? read_orientation(*orientation)
                                              : Quat::Identity());
  }
  Vec3 lo = frames.positions.front(), hi = lo;
  for (const Vec3& p : frames.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  check_finite_extent(lo, hi, v);
}

/// `frames:` a grid, or (shepard, wendland only) an explicit list.
FramesSpec read_frames(const YamlValue& v, const Primitive& geometry, const Units& units,
                       ShapeFunctionKind shape_function) {
  const KeyReader m = v.map({"grid", "list"});
  FramesSpec frames;
  if (m.exactly_one_of({"grid", "list"}) == "grid") {
    frames.grid = read_grid(m.at("grid"), geometry);
    return frames;
  }
  if (needs_frame_grid(shape_function)) {
    m.at("list").fail("an explicit list of frames needs shape_function shepard, wendland or mls (" +
                      std::string(to_string(shape_function)) + " interpolates on a grid)");
  }
  frames.explicit_list = true;
  read_frame_list(m.at("list"), units, frames);
  return frames;
}

/// Number of frames the spec describes (64-bit: a grid's product overflows int).
long long frame_count(const FramesSpec& frames) {
  if (frames.explicit_list) return static_cast<long long>(frames.positions.size());
  return static_cast<long long>(frames.grid[0]) * frames.grid[1] * frames.grid[2];
}

// --- bodies ---------------------------------------------------------------------------------

/// `material: {law, young, poisson}`.
MaterialSpec read_material(const YamlValue& v) {
  const KeyReader m = v.map({"law", "young", "poisson"});
  MaterialSpec material;
  material.law = m.choice_or("law", {"stvk"}, "stvk");
  material.young = m.at("young").number_above(0.0);
  material.poisson = m.at("poisson").number_between(-1.0, 0.5);
  return material;
}

/// shape_function, neighbours and support_radius, each only where it has a meaning.
void read_shape_options(const KeyReader& m, const Units& units, BodySpec& body) {
  body.shape_function =
      *shape_function_kind(m.choice_or("shape_function", {"trilinear", "linear", "shepard", "wendland", "mls"}, "trilinear"));
  if (body.shape_function == ShapeFunctionKind::Shepard) {
    body.neighbours = m.integer_at_least_or("neighbours", 2, body.neighbours);
  } else {
    m.forbid("neighbours", "only used with shape_function: shepard");
  }
  if (body.shape_function == ShapeFunctionKind::Wendland || body.shape_function == ShapeFunctionKind::Mls) {
    if (const auto r = m.get("support_radius")) body.support_radius = units.positive_length(*r);
  } else {
    m.forbid("support_radius", "only used with shape_function: wendland or mls");
  }
}

/// Shepard: an explicit `neighbours` must not exceed the frame count; the default is clamped to it.
void check_neighbours(const KeyReader& m, BodySpec& body) {
  if (body.shape_function != ShapeFunctionKind::Shepard) return;
  const long long frames = frame_count(body.frames);
  if (body.neighbours <= frames) return;
  if (!m.has("neighbours")) {
    body.neighbours = static_cast<int>(frames);  // fewer than the default
    return;
  }
  m.at("neighbours").fail("must not exceed the number of frames (" + std::to_string(frames) +
                          "), got " + std::to_string(body.neighbours));
}

// --- names ----------------------------------------------------------------------------------

/// Decodes the UTF-8 text into code points; false at the first ill-formed sequence (a stray
/// continuation byte, a truncated sequence, an overlong encoding, a surrogate, > U+10FFFF), with
/// its byte offset in `bad`.
bool decode_utf8(std::string_view text, std::vector<char32_t>& out, std::size_t& bad) {
  out.clear();
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = [&text](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    int length = 0;
    char32_t c = 0, least = 0;
    if (b < 0x80) { length = 1; c = b; }
    else if ((b & 0xE0) == 0xC0) { length = 2; c = b & 0x1F; least = 0x80; }
    else if ((b & 0xF0) == 0xE0) { length = 3; c = b & 0x0F; least = 0x800; }
    else if ((b & 0xF8) == 0xF0) { length = 4; c = b & 0x07; least = 0x10000; }
    else { bad = i; return false; }
    if (i + length > text.size()) { bad = i; return false; }
    for (int k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) { bad = i; return false; }
      c = (c << 6) | (byte(i + k) & 0x3F);
    }
    if (c < least || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) { bad = i; return false; }
    out.push_back(c);
    i += static_cast<std::size_t>(length);
  }
  return true;
}

/// Fails at `v` unless its text is valid UTF-8 (names go into summary.json).
std::vector<char32_t> utf8_code_points(const YamlValue& v, const std::string& text) {
  std::vector<char32_t> points;
  std::size_t bad = 0;
  if (!decode_utf8(text, points, bad)) {
    std::ostringstream s;
    s << "is not valid UTF-8 (byte " << bad + 1 << " is 0x" << std::hex << std::uppercase
      << static_cast<int>(static_cast<unsigned char>(text[bad])) << "): save the scene file as UTF-8";
    v.fail(s.str());
  }
  return points;
}

/// Control characters (C0, DEL, C1).
bool is_control(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

/// Non-ASCII characters that are no part of a file name: no-break and other spaces, invisible
/// format characters (soft hyphen, zero-width and direction marks, separators, BOM), specials.
bool is_space_or_format(char32_t c) {
  return c == 0xA0 || c == 0xAD || c == 0x1680 || (c >= 0x2000 && c <= 0x200F) || (c >= 0x2028 && c <= 0x202F) ||
         (c >= 0x205F && c <= 0x206F) || c == 0x3000 || c == 0xFEFF || (c >= 0xFFF0 && c <= 0xFFFF);
}

/// Longest body name in bytes (UTF-8): it becomes part of output file names
/// (`<name>_surface_0001.vtu`), which must stay well within the 255 bytes of a file name.
constexpr std::size_t kMaxBodyNameBytes = 64;

/// A body name: 1 to kMaxBodyNameBytes bytes of valid UTF-8, made of letters (any non-ASCII
/// character but spaces, controls and format characters), digits, '_', '-' and '.', not starting
/// with '.': it is used in output file names, so '/', '\', spaces and ".." are errors.
std::string read_body_name(const YamlValue& v) {
  const std::string name = v.string();
  if (name.empty()) v.fail("must not be empty");
  const std::vector<char32_t> points = utf8_code_points(v, name);
  if (name.size() > kMaxBodyNameBytes)
    v.fail("is " + std::to_string(name.size()) + " bytes long, at most " + std::to_string(kMaxBodyNameBytes) +
           " (it is part of output file names)");
  if (name.front() == '.') v.fail("must not start with '.' (it is part of output file names)");
  for (char32_t c : points) {
    const bool ascii_ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                          c == '-' || c == '.';
    if (c < 0x80 ? ascii_ok : !(is_control(c) || is_space_or_format(c))) continue;
    std::string shown;
    if (c >= 0x21 && c < 0x7F) {
      shown = "'" + std::string(1, static_cast<char>(c)) + "'";
    } else {
      std::ostringstream s;
      s << "U+" << std::hex << std::uppercase << static_cast<std::uint32_t>(c);
      shown = s.str();
    }
    v.fail("'" + name + "' contains " + shown + ": a body name is part of output file names and may hold only "
           "letters, digits, '_', '-' and '.'");
  }
  return name;
}

/// A probe name (a key of summary.json): non-empty valid UTF-8 without control characters.
std::string read_probe_name(const YamlValue& v) {
  const std::string name = v.string();
  if (name.empty()) v.fail("must not be empty");
  for (char32_t c : utf8_code_points(v, name))
    if (is_control(c)) v.fail("must not contain control characters");
  return name;
}

/// Fails if `name` is already taken by one of `bodies`.
void check_unique_body_name(const YamlValue& name, const std::vector<BodySpec>& bodies) {
  for (const BodySpec& other : bodies) {
    if (other.name == name.string()) {
      name.fail("duplicate body name '" + other.name + "' (first on line " +
                std::to_string(other.where.line) + ")");
    }
  }
}

/// `integration: {per_cell, through_thickness, section_rings, section_angles}`: Gauss points per
/// cell, and points through a sheet's thickness or over a rod's section (errors on other shapes).
IntegrationSpec read_integration(const YamlValue& v, const Primitive& geometry) {
  const KeyReader m = v.map({"per_cell", "through_thickness", "section_rings", "section_angles"});
  IntegrationSpec spec;
  const bool sheet = std::holds_alternative<SheetShape>(geometry), rod = std::holds_alternative<RodShape>(geometry);
  const auto order = [&m](std::string_view key, int lo) {
    const YamlValue value = m.at(key);
    const int n = value.integer_at_least(lo);
    if (n > kMaxThinRuleOrder) value.fail("must be at most " + std::to_string(kMaxThinRuleOrder) + ", got " + std::to_string(n));
    return n;
  };
  if (m.has("per_cell")) spec.per_cell = order("per_cell", 1);
  if (m.has("through_thickness")) {
    if (!sheet) m.at("through_thickness").fail(std::string("only a sheet has a thickness, this body is a ") + shape_name(geometry));
    spec.through_thickness = order("through_thickness", 1);
  }
  for (const char* key : {"section_rings", "section_angles"})
    if (m.has(key) && !rod) m.at(key).fail(std::string("only a rod has a cross-section, this body is a ") + shape_name(geometry));
  if (m.has("section_angles") && !m.has("section_rings")) m.at("section_angles").fail("needs section_rings");
  if (m.has("section_rings")) spec.section_rings = order("section_rings", 1);
  if (m.has("section_angles")) {
    spec.section_angles = m.at("section_angles").integer_at_least(3);
    if (spec.section_angles > kMaxSectionAngles)
      m.at("section_angles").fail("must be at most " + std::to_string(kMaxSectionAngles) + ", got " +
                                  std::to_string(spec.section_angles));
  }
  return spec;
}

/// Fails when the integration points of a frame body (estimated from its frame grid or list,
/// the rule per cell, a cylinder's cut cells, and the points through a sheet or over a rod's
/// section, before any is placed; an upper bound) exceed kMaxIntegrationPointsPerBody; the error is at `integration`, else `frames`.
void check_point_count(const KeyReader& m, const BodySpec& body) {
  const int dim = grid_dimension(body.geometry);
  std::int64_t cells = 1;  // listed frames: integration cells of about the mean frame spacing
  if (body.frames.explicit_list) {
    cells = static_cast<std::int64_t>(body.frames.positions.size());
  } else {
    for (int a = 0; a < dim; ++a) cells = saturating_product(cells, body.frames.grid[a] - 1);
  }
  std::int64_t per_cell = 1;
  for (int a = 0; a < dim; ++a) per_cell *= body.integration.per_cell;
  if (body.shape_function == ShapeFunctionKind::Linear)  // Kuhn split: d! simplices, up to max(n^d, d + 1) points each
    per_cell = (dim == 3 ? 6 : dim) * std::max<std::int64_t>(per_cell, dim + 1);
  if (std::holds_alternative<CylinderShape>(body.geometry))  // a cut cell may hold more (cut_cells.hpp)
    per_cell = std::max<std::int64_t>(
        per_cell, max_cut_cell_points(body.integration.per_cell, cell_rule_for(body.shape_function)));
  std::int64_t thin = 1;
  if (body.integration.through_thickness > 0) thin = body.integration.through_thickness;
  if (body.integration.section_rings > 0) thin = std::int64_t{body.integration.section_rings} * body.integration.section_angles;
  const std::int64_t points = saturating_product(saturating_product(cells, per_cell), thin);
  check_size(points, kMaxIntegrationPointsPerBody, "integration points", kBytesPerPoint, " per body",
             m.has("integration") ? m.at("integration") : m.at("frames"));
}

/// Fails at `at` when a structured mesh of `elements` elements over `nodes` nodes exceeds
/// kMaxMeshElements or kMaxMeshNodes.
void check_mesh_size(std::int64_t nodes, std::int64_t elements, const YamlValue& at) {
  check_size(elements, kMaxMeshElements, "elements", kBytesPerElement, " per mesh", at);
  check_size(nodes, kMaxMeshNodes, "nodes", kBytesPerNode, " per mesh", at);
}

/// One entry of `bodies`; `previous` are the bodies read before it.
/// `mesh: {grid: [nx, ny, nz]}` or `mesh: {file: path.msh|.vtk|.vtu, unit: mm}` of an FEM body; a file
/// path is relative to the scene file, its unit defaults to the scene's. A grid cell holds
/// `elements_per_cell` elements (6 Kuhn tetrahedra, 1 hexahedron).
FemMeshSpec read_fem_mesh(const YamlValue& v, const Units& units, int elements_per_cell = 1) {
  const KeyReader m = v.map({"grid", "file", "unit"});
  FemMeshSpec mesh;
  mesh.where = v.where();
  if (m.exactly_one_of({"grid", "file"}) == "grid") {
    m.forbid("unit", "only used with a mesh file");
    const std::vector<YamlValue> counts = m.at("grid").items();
    if (counts.size() != 3) m.at("grid").fail("expected 3 element counts [nx, ny, nz], got " + std::to_string(counts.size()));
    std::int64_t cells = 1, nodes = 1;
    for (int a = 0; a < 3; ++a) {
      mesh.grid[a] = counts[a].integer_at_least(1);
      cells = saturating_product(cells, mesh.grid[a]);
      nodes = saturating_product(nodes, std::int64_t{mesh.grid[a]} + 1);
    }
    check_mesh_size(nodes, saturating_product(cells, elements_per_cell), m.at("grid"));
    return mesh;
  }
  const YamlValue file = m.at("file");
  const std::filesystem::path path = file.string();
  if (path.empty()) file.fail("must not be empty");
  mesh.file = (path.is_absolute() ? path : std::filesystem::path(v.where().file).parent_path() / path).string();
  // The file is read (and a missing one reported at this key) by build_model.
  const std::string unit = m.choice_or("unit", {"m", "cm", "mm"}, "");
  mesh.unit = unit.empty() ? units.metres : (unit == "m" ? 1.0 : (unit == "cm" ? 0.01 : 0.001));
  return mesh;
}

/// `enhanced_strain: true | false`: the Poisson modes of forces/enhanced_strain.hpp, on by default
/// for volumes; sheets and rods have none (their thickness is handled by condensed laws).
void read_enhanced_strain(const KeyReader& m, BodySpec& body) {
  const bool volume = std::holds_alternative<BoxShape>(body.geometry) || std::holds_alternative<CylinderShape>(body.geometry);
  body.enhanced_strain = m.choice_or("enhanced_strain", {"true", "false"}, volume ? "true" : "false") == "true";
  if (body.enhanced_strain && !volume)
    m.at("enhanced_strain").fail(std::string("only volumes (box, cylinder) have enhanced strain, not a ") + shape_name(body.geometry));
}

/// The keys of an FEM body (model fem_tet / fem_hex): mesh and formulation; frame keys are errors.
void read_fem_body(const KeyReader& m, const Units& units, BodySpec& body) {
  for (const char* key : {"frames", "integration", "shape_function", "neighbours", "support_radius",
                          "gauge_stabilization", "enhanced_strain"})
    m.forbid(key, std::string("not used by model ") + to_string(body.model) + " (an FEM body is given by its mesh)");
  body.formulation = m.choice_or("formulation", {"corotational", "stvk"}, "corotational");
  body.mesh = read_fem_mesh(m.at("mesh"), units, body.model == BodyModel::FemTet ? 6 : 1);
  if (body.mesh.file.empty()) {
    body.geometry = read_geometry(m.at("geometry"), units);
    if (!std::holds_alternative<BoxShape>(body.geometry) && !std::holds_alternative<CylinderShape>(body.geometry))
      m.at("geometry").fail(std::string("a structured FEM mesh needs a box or a cylinder, not a ") + shape_name(body.geometry));
  } else {
    m.forbid("geometry", "a mesh file gives the body's shape");
  }
}

/// `between: {bodies: [a, b], distance: d}`: two distinct earlier organs, given by a primitive
/// (frame bodies, bodies on a grid mesh) or meshed from a file (distances to their surface).
void read_between(const YamlValue& v, const Units& units, const std::vector<BodySpec>& previous, TissueSpec& tissue) {
  const KeyReader m = v.map({"bodies", "distance"});
  const std::vector<YamlValue> names = m.at("bodies").items();
  if (names.size() != 2) m.at("bodies").fail("expected two body names, got " + std::to_string(names.size()));
  for (size_t k = 0; k < 2; ++k) {
    const std::string name = names[k].string();
    const BodySpec* found = nullptr;
    for (const BodySpec& b : previous)
      if (b.name == name) found = &b;
    if (!found) names[k].fail("no body named '" + name + "' before this tissue (declare the organs first)");
    if (found->model == BodyModel::Tissue) names[k].fail("'" + name + "' is a tissue: between needs organs given by a primitive or a mesh");
    tissue.between_bodies[k] = name;
    tissue.between_meshed[k] = !found->mesh.file.empty();
  }
  if (tissue.between_bodies[0] == tissue.between_bodies[1]) names[1].fail("the two bodies must differ");
  tissue.between_distance = units.positive_length(m.at("distance"));
  tissue.between = true;
}

/// `region: {mesh: {file: path, unit: mm}}` of a tissue: a closed surface file (read, and a
/// missing or open one reported at this key, by build_model).
FemMeshSpec read_region_mesh(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"file", "unit"});
  m.at("file");  // required
  return read_fem_mesh(v, units);
}

/// `region:` of a tissue: a primitive as in `geometry:`, `between` two earlier bodies, or the
/// inside of a closed surface `mesh`.
void read_tissue_region(const YamlValue& v, const Units& units, const std::vector<BodySpec>& previous, BodySpec& body) {
  const KeyReader m = v.map({"box", "cylinder", "sheet", "rod", "between", "mesh"});
  const std::string kind = m.exactly_one_of({"box", "cylinder", "sheet", "rod", "between", "mesh"});
  if (kind == "between") {
    read_between(m.at("between"), units, previous, body.tissue);
    return;
  }
  if (kind == "mesh") {
    body.tissue.region_mesh = read_region_mesh(m.at("mesh"), units);
    return;
  }
  body.geometry = read_geometry(v, units);
}

/// `frames: {poisson_radius, seed}` of a tissue.
void read_tissue_frames(const YamlValue& v, const Units& units, TissueSpec& tissue) {
  const KeyReader m = v.map({"poisson_radius", "seed"});
  tissue.frame_radius = units.positive_length(m.at("poisson_radius"));
  tissue.frame_seed = m.integer_at_least_or("seed", 0, tissue.frame_seed);
}

/// `integration: {poisson_radius, seed}` of a tissue; the radius must be below the frames'.
void read_tissue_integration(const YamlValue& v, const Units& units, TissueSpec& tissue) {
  const KeyReader m = v.map({"poisson_radius", "seed"});
  if (const auto r = m.get("poisson_radius")) {
    tissue.point_radius = units.positive_length(*r);
    if (!(tissue.point_radius < tissue.frame_radius))
      r->fail("must be smaller than frames.poisson_radius (" + std::to_string(tissue.frame_radius) +
              " m): integration points are denser than frames");
  }
  tissue.point_seed = m.integer_at_least_or("seed", 0, tissue.point_seed);
}

/// The keys of a tissue body (model tissue): region, Poisson frames and points, shape function
/// (mls by default), sharing; grid and FEM keys are errors.
void read_tissue_body(const KeyReader& m, const Units& units, const std::vector<BodySpec>& previous, BodySpec& body) {
  m.forbid("formulation", "only used by FEM and shell bodies (model fem_tet, fem_hex or shell)");
  m.forbid("mesh", "only used by FEM bodies (model fem_tet or fem_hex)");
  m.forbid("geometry", "a tissue fills its region: (same primitives as geometry:)");
  m.forbid("enhanced_strain", "not used by model tissue (no integration cells)");
  read_tissue_region(m.at("region"), units, previous, body);
  body.shape_function = *shape_function_kind(m.choice_or("shape_function", {"mls", "wendland", "shepard"}, "mls"));
  if (body.shape_function == ShapeFunctionKind::Shepard) {
    body.neighbours = m.integer_at_least_or("neighbours", 2, body.neighbours);
  } else {
    m.forbid("neighbours", "only used with shape_function: shepard");
  }
  if (body.shape_function != ShapeFunctionKind::Shepard) {
    if (const auto r = m.get("support_radius")) body.support_radius = units.positive_length(*r);
  } else {
    m.forbid("support_radius", "only used with shape_function: mls or wendland");
  }
  read_tissue_frames(m.at("frames"), units, body.tissue);
  if (const auto integration = m.get("integration")) read_tissue_integration(*integration, units, body.tissue);
  body.tissue.penalty_coupling = m.choice_or("coupling", {"shared_frames", "penalty"}, "penalty") == "penalty";
  if (body.tissue.penalty_coupling) {
    m.forbid("share", "only used with coupling: shared_frames");
    m.forbid("share_tolerance", "only used with coupling: shared_frames");
    if (const auto k = m.get("penalty_factor")) body.tissue.penalty_factor = k->number_above(0.0);
  } else {
    m.forbid("penalty_factor", "only used with coupling: penalty");
  }
  body.tissue.share_frames = m.choice_or("share", {"true", "false"}, "true") == "true";
  if (const auto t = m.get("share_tolerance")) {
    if (!body.tissue.share_frames) t->fail("only used with share: true");
    body.tissue.share_tolerance = units.positive_length(*t);
  }
  body.enhanced_strain = false;
}

/// `mesh: {grid: [nx, ny]}` (over a sheet) or `mesh: {file: path.msh, unit: mm}` of a shell body.
FemMeshSpec read_shell_mesh(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"grid", "file", "unit"});
  if (!m.has("grid")) return read_fem_mesh(v, units);
  m.forbid("file", "give either grid or file");
  m.forbid("unit", "only used with a mesh file");
  FemMeshSpec mesh;
  mesh.where = v.where();
  const std::vector<YamlValue> counts = m.at("grid").items();
  if (counts.size() != 2) m.at("grid").fail("expected 2 triangle-pair counts [nx, ny] over the sheet, got " + std::to_string(counts.size()));
  for (int a = 0; a < 2; ++a) mesh.grid[a] = counts[a].integer_at_least(1);
  const std::int64_t nx = mesh.grid[0], ny = mesh.grid[1];
  check_mesh_size(saturating_product(nx + 1, ny + 1), saturating_product(2 * nx, ny), m.at("grid"));
  return mesh;
}

/// The keys of a shell body (model shell): thickness, mesh, formulation (the membrane strain), and a
/// sheet geometry for a grid mesh (its thickness must be the shell's); frame keys are errors.
void read_shell_body(const KeyReader& m, const Units& units, BodySpec& body) {
  for (const char* key : {"frames", "integration", "shape_function", "neighbours", "support_radius",
                          "gauge_stabilization", "enhanced_strain"})
    m.forbid(key, "not used by model shell (a shell is given by its triangle mesh and thickness)");
  // Shells default to the Green-Lagrange membrane: the law is StVK, and a shell must carry what a
  // 3D StVK body does at moderate stretch (docs/validation.md, "Large deflection").
  body.formulation = m.choice_or("formulation", {"corotational", "stvk"}, "stvk");
  body.thickness = units.positive_length(m.at("thickness"));
  body.mesh = read_shell_mesh(m.at("mesh"), units);
  if (body.mesh.file.empty()) {
    body.geometry = read_geometry(m.at("geometry"), units);
    const auto* sheet = std::get_if<SheetShape>(&body.geometry);
    if (!sheet) m.at("geometry").fail(std::string("a structured shell mesh needs a sheet, not a ") + shape_name(body.geometry));
    if (std::abs(sheet->thickness - body.thickness) > 1e-12 * body.thickness)
      m.at("geometry").fail("the sheet's thickness differs from the shell's thickness");
  } else {
    m.forbid("geometry", "a mesh file gives the body's shape");
  }
}

BodySpec read_body(const YamlValue& v, const Units& units, const std::vector<BodySpec>& previous) {
  const KeyReader m = v.map({"name", "model", "geometry", "frames", "integration",
                             "shape_function", "neighbours", "support_radius", "material", "mass",
                             "density", "gauge_stabilization", "enhanced_strain", "formulation", "mesh",
                             "region", "share", "share_tolerance", "coupling", "penalty_factor", "thickness"});
  BodySpec body;
  body.where = v.where();
  body.name = read_body_name(m.at("name"));
  check_unique_body_name(m.at("name"), previous);
  body.model = *value_in(kBodyModelNames, m.choice_or("model", {"frames", "fem_tet", "fem_hex", "tissue", "shell"}, "frames"));
  if (body.model != BodyModel::Tissue)
    for (const char* key : {"region", "share", "share_tolerance", "coupling", "penalty_factor"}) m.forbid(key, "only used by model: tissue");
  if (body.model != BodyModel::Shell) m.forbid("thickness", "only used by shell bodies (model shell)");
  if (body.model == BodyModel::Tissue) {
    read_tissue_body(m, units, previous, body);
  } else if (body.model == BodyModel::Shell) {
    read_shell_body(m, units, body);
  } else if (body.model != BodyModel::Frames) {
    read_fem_body(m, units, body);
  } else {
    m.forbid("formulation", "only used by FEM and shell bodies (model fem_tet, fem_hex or shell)");
    m.forbid("mesh", "only used by FEM bodies (model fem_tet or fem_hex)");
    body.geometry = read_geometry(m.at("geometry"), units);
    read_shape_options(m, units, body);
    body.frames = read_frames(m.at("frames"), body.geometry, units, body.shape_function);
    check_neighbours(m, body);
    if (const auto integration = m.get("integration")) {
      body.integration = read_integration(*integration, body.geometry);
    }
    check_point_count(m, body);
    read_enhanced_strain(m, body);
  }
  body.material = read_material(m.at("material"));
  if (m.exactly_one_of({"mass", "density"}) == "mass") {
    body.mass = m.at("mass").number_above(0.0);
  } else {
    body.density = m.at("density").number_above(0.0);
  }
  if (body.model == BodyModel::Tissue && body.tissue.penalty_coupling) body.gauge_stabilization = kTissueTieGaugeStabilization;
  if (const auto k = m.get("gauge_stabilization")) body.gauge_stabilization = k->number_between(0.0, 1.0);
  return body;
}

/// `bodies:` a non-empty list with unique names.
std::vector<BodySpec> read_bodies(const YamlValue& v, const Units& units) {
  const std::vector<YamlValue> items = v.items();
  if (items.empty()) v.fail("a scene needs at least one body");
  std::vector<BodySpec> bodies;
  std::int64_t frames = 0;  // of the bodies given by grids and lists (mesh files and tissues: capped per mesh / sampling)
  for (const YamlValue& item : items) {
    bodies.push_back(read_body(item, units, bodies));
    const BodySpec& b = bodies.back();
    if (b.model == BodyModel::Frames) frames += frame_count(b.frames);
    if (is_fem(b.model) && b.mesh.file.empty())
      frames += (std::int64_t{b.mesh.grid[0]} + 1) * (std::int64_t{b.mesh.grid[1]} + 1) * (std::int64_t{b.mesh.grid[2]} + 1);
    if (b.model == BodyModel::Shell && b.mesh.file.empty()) frames += (std::int64_t{b.mesh.grid[0]} + 1) * (std::int64_t{b.mesh.grid[1]} + 1);
    check_size(frames, kMaxFramesPerScene, "frames", kBytesPerFrame, " per scene (all bodies together)", item);
  }
  return bodies;
}

/// The `body:` of a constraint, load or probe: must name a body.
std::string read_body_reference(const YamlValue& v, const std::vector<BodySpec>& bodies) {
  const std::string name = v.string();
  std::string known;
  for (const BodySpec& body : bodies) {
    if (body.name == name) return name;
    known += (known.empty() ? "" : ", ") + body.name;
  }
  v.fail("no body named '" + name + "' (bodies: " + known + ")");
}

// --- regions, constraints, loads, probes ----------------------------------------------------

/// `region:` all, a box or a sphere.
RegionSpec read_region(const YamlValue& v, const Units& units) {
  RegionSpec region;
  region.where = v.where();
  if (v.is_scalar()) {
    if (v.string() != "all") v.fail("expected 'all' or a map with box or sphere, got " +
                                    v.describe());
    region.kind = RegionSpec::Kind::All;
    return region;
  }
  const KeyReader m = v.map({"box", "sphere"});
  if (m.exactly_one_of({"box", "sphere"}) == "box") {
    const KeyReader box = m.at("box").map({"min", "max"});
    region.kind = RegionSpec::Kind::Box;
    region.min = units.point(box.at("min"));
    region.max = units.point(box.at("max"));
    check_ordered(region.min, region.max, box.at("max"), /*strict=*/false);
  } else {
    const KeyReader sphere = m.at("sphere").map({"center", "radius"});
    region.kind = RegionSpec::Kind::Sphere;
    region.center = units.point(sphere.at("center"));
    region.radius = units.positive_length(sphere.at("radius"));
  }
  return region;
}

/// Index of a DOF name among `names`; `v` must be one of them.
template <std::size_t N>
int read_dof_name(const YamlValue& v, const std::array<std::string_view, N>& names) {
  const std::string name = v.string();
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  std::string list;
  for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  v.fail("unknown DOF '" + name + "' (accepted: " + list + ")");
}

/// A non-empty list of distinct DOF names taken from the first `count` of x y z rx ry rz.
std::array<bool, 6> read_dof_list(const YamlValue& v, int count) {
  const std::vector<YamlValue> items = v.items();
  if (items.empty()) v.fail("the list of DOF is empty");
  std::array<bool, 6> dofs = {false, false, false, false, false, false};
  for (const YamlValue& item : items) {
    const int d = count == 3 ? read_dof_name(item, std::array<std::string_view, 3>{"x", "y", "z"})
                             : read_dof_name(item, kDofNames);
    if (dofs[d]) item.fail("DOF '" + std::string(kDofNames[d]) + "' is listed twice");
    dofs[d] = true;
  }
  return dofs;
}

/// `fix: all` or a list of DOF names.
void read_fix(const YamlValue& v, ConstraintSpec& c) {
  c.kind = ConstraintKind::Fix;
  if (v.is_scalar()) {
    if (v.string() != "all") v.fail("expected 'all' or a list of x, y, z, rx, ry, rz, got " +
                                    v.describe());
    c.dofs = {true, true, true, true, true, true};
    return;
  }
  c.dofs = read_dof_list(v, 6);
}

/// `rotate: {axis, angle_deg, center}`: a rigid motion of all six DOF.
void read_rotate(const YamlValue& v, const Units& units, ConstraintSpec& c) {
  const KeyReader m = v.map({"axis", "angle_deg", "center"});
  c.kind = ConstraintKind::Rotate;
  const Vec3 axis = m.at("axis").vec3();
  if (!(axis.norm() > 0.0)) m.at("axis").fail("must not be zero");
  c.axis = axis.normalized();
  c.angle = m.at("angle_deg").number() * std::numbers::pi / 180.0;
  c.center = units.point(m.at("center"));
  c.dofs = {true, true, true, true, true, true};
}

/// One entry of `constraints`: exactly one of fix, translate, rotate.
ConstraintSpec read_constraint(const YamlValue& v, const Units& units,
                               const std::vector<BodySpec>& bodies) {
  const KeyReader m = v.map({"body", "region", "fix", "translate", "dofs", "rotate", "duration"});
  ConstraintSpec c;
  c.where = v.where();
  c.body = read_body_reference(m.at("body"), bodies);
  c.region = read_region(m.at("region"), units);
  const std::string kind = m.exactly_one_of({"fix", "translate", "rotate"});
  if (kind != "translate") m.forbid("dofs", "only used with translate");
  if (kind == "fix") {
    read_fix(m.at("fix"), c);
  } else if (kind == "translate") {
    c.kind = ConstraintKind::Translate;
    c.translation = units.point(m.at("translate"));
    c.dofs = {true, true, true, false, false, false};
    if (const auto dofs = m.get("dofs")) c.dofs = read_dof_list(*dofs, 3);
  } else {
    read_rotate(m.at("rotate"), units, c);
  }
  if (const auto duration = m.get("duration")) c.duration = duration->number_above(0.0);
  return c;
}

/// Why body `b` has no surface that a pressure could load; empty when it has one (shells, FEM
/// bodies, frame bodies over a box, cylinder or sheet, tissues over a box or cylinder).
std::string pressure_surface_problem(const BodySpec& b) {
  if (b.model == BodyModel::Shell || is_fem(b.model)) return "";
  if (b.model == BodyModel::Tissue && (b.tissue.between || !b.tissue.region_mesh.file.empty()))
    return "a tissue over a 'between' or 'mesh' region has no surface to load (use force_density or force)";
  if (std::holds_alternative<RodShape>(b.geometry))
    return "a rod has no surface to load (use force_density or force)";
  return "";
}

/// `pressure` (Pa) or `force_density` (N/m^3) on the part of a body inside an optional `region`
/// (default: all of it). Neither is scaled by `units`.
LoadSpec read_distributed_load(const KeyReader& m, const Units& units, const std::vector<BodySpec>& bodies,
                               LoadSpec load) {
  const std::string kind = m.exactly_one_of({"pressure", "force_density"});
  for (const char* key : {"point", "force"})
    m.forbid(key, "not used with " + kind + " (it loads the body, or the part of it inside region)");
  if (const auto region = m.get("region")) {
    load.region = read_region(*region, units);
  } else {
    load.region.kind = RegionSpec::Kind::All;
    load.region.where = load.where;
  }
  const YamlValue value = m.at(kind);
  load.value_where = value.where();
  if (kind == "force_density") {
    load.kind = LoadKind::BodyForce;
    load.force_density = value.vec3();
    return load;
  }
  load.kind = LoadKind::Pressure;
  load.pressure = value.number();
  for (const BodySpec& b : bodies) {
    if (b.name != load.body) continue;
    const std::string problem = pressure_surface_problem(b);
    if (!problem.empty()) value.fail("body '" + b.name + "' (model " + to_string(b.model) + "): " + problem);
  }
  return load;
}

/// One entry of `loads`: a force on a region or at a material point, a pressure or a body force.
LoadSpec read_load(const YamlValue& v, const Units& units, const std::vector<BodySpec>& bodies) {
  const KeyReader m = v.map({"body", "region", "point", "force", "pressure", "force_density"});
  LoadSpec load;
  load.where = v.where();
  load.body = read_body_reference(m.at("body"), bodies);
  if (m.has("pressure") || m.has("force_density")) return read_distributed_load(m, units, bodies, load);
  if (m.exactly_one_of({"region", "point"}) == "region") {
    load.kind = LoadKind::RegionForce;
    load.region = read_region(m.at("region"), units);
  } else {
    load.kind = LoadKind::PointForce;
    load.point = units.point(m.at("point"));
  }
  load.force = m.at("force").vec3();
  return load;
}

/// One entry of `probes`; `seen` maps the names of the probes read before it to their lines
/// (names are unique).
ProbeSpec read_probe(const YamlValue& v, const Units& units, const std::vector<BodySpec>& bodies,
                     std::unordered_map<std::string, int>& seen) {
  const KeyReader m = v.map({"name", "body", "point", "frame_near"});
  ProbeSpec probe;
  probe.where = v.where();
  probe.name = read_probe_name(m.at("name"));
  if (const auto [it, fresh] = seen.emplace(probe.name, probe.where.line); !fresh)
    m.at("name").fail("duplicate probe name '" + probe.name + "' (first on line " + std::to_string(it->second) + ")");
  probe.body = read_body_reference(m.at("body"), bodies);
  const std::string kind = m.exactly_one_of({"point", "frame_near"});
  probe.kind = kind == "point" ? ProbeKind::Point : ProbeKind::Frame;
  probe.position = units.point(m.at(kind));
  return probe;
}

/// `probes:` a list, possibly empty.
std::vector<ProbeSpec> read_probes(const YamlValue& v, const Units& units,
                                   const std::vector<BodySpec>& bodies) {
  const std::vector<YamlValue> items = v.items(/*null_is_empty=*/true);
  check_size(static_cast<std::int64_t>(items.size()), kMaxProbes, "probes", kBytesPerProbe, " per scene", v);
  std::vector<ProbeSpec> probes;
  probes.reserve(items.size());
  std::unordered_map<std::string, int> seen;
  for (const YamlValue& item : items) probes.push_back(read_probe(item, units, bodies, seen));
  return probes;
}

// --- solver ---------------------------------------------------------------------------------

/// Newton and time-stepping options.
void read_solver_steps(const KeyReader& m, SolverSpec& s) {
  s.load_steps = m.integer_at_least_or("load_steps", 1, s.load_steps);
  if (const auto t = m.get("tolerance")) s.tolerance = t->number_between(0.0, 1.0);
  s.max_iterations = m.integer_at_least_or("max_iterations", 1, s.max_iterations);
  if (const auto dt = m.get("dt")) s.dt = dt->number_above(0.0);
  s.steps = m.integer_at_least_or("steps", 1, s.steps);
  if (const auto a = m.get("rayleigh_mass")) s.rayleigh_mass = a->number_at_least(0.0);
  if (const auto b = m.get("rayleigh_stiffness")) s.rayleigh_stiffness = b->number_at_least(0.0);
  s.output_every = m.integer_at_least_or("output_every", 1, s.output_every);
  s.refactor_every = m.integer_at_least_or("refactor_every", 0, s.refactor_every);
  s.tangent_predictor = m.choice_or("predictor", {"tangent", "none"}, "tangent") == "tangent";
}

/// Linear solver and assembly options.
void read_solver_linear(const KeyReader& m, SolverSpec& s) {
  const std::string solver = m.choice_or("linear_solver", {"cholmod", "ldlt", "cg", "cg_assembled", "cg_matrix_free", "ldlt_reused"},
                                         to_string(s.linear_solver));
  s.linear_solver = *linear_solver_kind(solver);
  s.preconditioner = m.choice_or("preconditioner", {"jacobi", "block_jacobi"}, to_string(s.preconditioner)) == "jacobi"
                         ? PreconditionerKind::Jacobi
                         : PreconditionerKind::BlockJacobi;
  if (const auto t = m.get("linear_tolerance")) s.linear_tolerance = t->number_between(0.0, 1.0);
  s.linear_max_iterations =
      m.integer_at_least_or("linear_max_iterations", 0, s.linear_max_iterations);
  const std::string geometric =
      m.choice_or("geometric_stiffness", {"off", "full", "symmetric"}, to_string(s.geometric_stiffness));
  s.geometric_stiffness = geometric == "off"    ? GeometricStiffness::Off
                          : geometric == "full" ? GeometricStiffness::Full
                                                : GeometricStiffness::Symmetric;
  s.mass_matrix = m.choice_or("mass_matrix", {"lumped", "consistent"}, to_string(s.mass_matrix)) == "consistent"
                      ? MassMatrixKind::Consistent
                      : MassMatrixKind::Lumped;
}

/// `solver:` every key optional; all keys are accepted with either kind.
SolverSpec read_solver(const YamlValue& v) {
  const KeyReader m =
      v.map({"kind", "mode", "load_steps", "tolerance", "max_iterations", "dt", "steps", "rayleigh_mass",
             "rayleigh_stiffness", "linear_solver", "preconditioner", "linear_tolerance",
             "linear_max_iterations", "geometric_stiffness", "mass_matrix", "output_every", "refactor_every",
             "predictor"});
  SolverSpec s;
  s.where = v.where();
  const std::string kind = m.choice_or("kind", {"static", "implicit_euler"}, "static");
  s.kind = kind == "static" ? SolverKind::Static : SolverKind::ImplicitEuler;
  if (m.choice_or("mode", {"converged", "interactive"}, "converged") == "interactive") {
    if (s.kind != SolverKind::ImplicitEuler)
      m.at("mode").fail("mode: interactive needs kind: implicit_euler (a static solve has no real-time loop)");
    s.mode = SolverMode::Interactive;
    use_interactive_defaults(s);
  }
  read_solver_steps(m, s);
  read_solver_linear(m, s);
  if (const std::string conflict = solver_options_conflict(s); !conflict.empty()) m.at("geometric_stiffness").fail(conflict);
  return s;
}

// --- document -------------------------------------------------------------------------------

/// Metres per length unit of the file (`units: m | cm | mm`).
double read_length_unit(const KeyReader& top) {
  const std::string unit = top.choice_or("units", {"m", "cm", "mm"}, "m");
  return unit == "m" ? 1.0 : (unit == "cm" ? 0.01 : 0.001);
}

/// The whole document: top-level keys, bodies first so that references can be checked.
SceneSpec read_scene(const YamlValue& root) {
  if (root.is_null()) root.fail("the scene is empty");
  const KeyReader top =
      root.map({"gravity", "units", "bodies", "constraints", "loads", "probes", "solver"});
  SceneSpec scene;
  scene.length_unit = read_length_unit(top);
  const Units units{scene.length_unit};
  if (const auto g = top.get("gravity")) scene.gravity = g->vec3();
  scene.bodies = read_bodies(top.at("bodies"), units);
  if (const auto list = top.get("constraints")) {
    for (const YamlValue& item : list->items(/*null_is_empty=*/true)) {
      scene.constraints.push_back(read_constraint(item, units, scene.bodies));
    }
  }
  if (const auto list = top.get("loads")) {
    for (const YamlValue& item : list->items(/*null_is_empty=*/true)) {
      scene.loads.push_back(read_load(item, units, scene.bodies));
    }
  }
  if (const auto list = top.get("probes")) scene.probes = read_probes(*list, units, scene.bodies);
  if (const auto solver = top.get("solver")) {
    scene.solver = read_solver(*solver);
  } else {
    scene.solver.where = SourceLocation{root.where().file, 0, "solver"};
  }
  return scene;
}

/// Fails at the first node carrying an explicit YAML tag (`!foo`, `!!str`): a scene file uses
/// none, and an unknown tag would otherwise be ignored silently. Walks the document without
/// recursion and visits each node once (aliases share their anchor's node).
void reject_tags(const YAML::Node& root, const std::string& file_name) {
  std::vector<YAML::Node> stack{root};
  std::unordered_set<std::size_t> visited;
  while (!stack.empty()) {
    const YAML::Node node = stack.back();
    stack.pop_back();
    const YAML::Mark mark = node.Mark();  // a map and its first key share a position: maps,
    const bool container = node.IsMap() || node.IsSequence();  // sequences are told apart by it
    if (container && mark.pos >= 0 && !visited.insert(static_cast<std::size_t>(mark.pos)).second) continue;
    const std::string& tag = node.Tag();
    if (!tag.empty() && tag != "?" && tag != "!")
      throw_scene_error(SourceLocation{file_name, scene_detail::line_of(node), ""},
                        "YAML tag '" + tag + "' is not supported: scene files use no tags");
    if (node.IsMap()) {
      for (const auto& kv : node) {
        stack.push_back(kv.second);
        stack.push_back(kv.first);
      }
    } else if (node.IsSequence()) {
      for (const YAML::Node& item : node) stack.push_back(item);
    }
  }
}

/// Parses the text (yaml_document.hpp: one document; syntax errors at their line).
YAML::Node parse_yaml(const std::string& text, const std::string& file_name) {
  return scene_detail::parse_single_yaml_document(text, file_name);
}

/// Fails when the scene text exceeds kMaxSceneFileBytes, before it is parsed.
void check_scene_bytes(std::int64_t bytes, const std::string& file_name) {
  if (bytes <= kMaxSceneFileBytes) return;
  throw_scene_error(SourceLocation{file_name, 0, ""},
                    "the scene file holds " + std::to_string(bytes) + " bytes, more than the limit of " +
                        std::to_string(kMaxSceneFileBytes) + " (64 MiB): parsing it would take minutes and " +
                        approximate_bytes(static_cast<double>(bytes) * 100.0) + " of memory");
}

}  // namespace

SceneSpec load_scene_from_string(const std::string& yaml_text, const std::string& file_name) {
  check_scene_bytes(static_cast<std::int64_t>(yaml_text.size()), file_name);
  const YAML::Node root = parse_yaml(yaml_text, file_name);
  reject_tags(root, file_name);
  SceneSpec scene = read_scene(YamlValue(root, "", &file_name, 1));
  scene.file = file_name.empty()
                   ? std::string()
                   : std::filesystem::absolute(file_name).lexically_normal().string();
  return scene;
}

SceneSpec load_scene(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw_scene_error(SourceLocation{path, 0, ""}, "is a directory, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_scene_error(SourceLocation{path, 0, ""}, "cannot open the scene file");
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec) check_scene_bytes(static_cast<std::int64_t>(bytes), path);
  std::ostringstream text;
  text << in.rdbuf();
  return load_scene_from_string(text.str(), path);
}

}  // namespace fascia
