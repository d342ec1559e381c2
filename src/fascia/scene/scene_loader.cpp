/// @file
/// Scene files (YAML, docs/scene-format.md) into a validated SceneSpec in SI units.

#include "fascia/scene/scene_loader.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>
#include <variant>

#include <yaml-cpp/yaml.h>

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

/// `box: {min, max}`, min < max on every axis.
BoxShape read_box(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"min", "max"});
  BoxShape box;
  box.min = units.point(m.at("min"));
  box.max = units.point(m.at("max"));
  check_ordered(box.min, box.max, m.at("max"), /*strict=*/true);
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
  s.thickness = units.positive_length(m.at("thickness"));
  return s;
}

/// `rod: {from, to, area}`; the area scales with the unit squared.
RodShape read_rod(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"from", "to", "area"});
  RodShape r;
  r.from = units.point(m.at("from"));
  r.to = units.point(m.at("to"));
  if (r.from == r.to) m.at("to").fail("must differ from 'from'");
  r.area = units.positive_area(m.at("area"));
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
  for (int a = 0; a < dim; ++a) {
    const int n = counts[a].integer();
    if (n < 2) {
      counts[a].fail("must be >= 2, got " + std::to_string(n) + ": a grid of fewer than 2 frames "
                     "along " + what + " axis cannot interpolate");
    }
    grid[a] = n;
  }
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
  for (const YamlValue& item : items) {
    const KeyReader f = item.map({"position", "orientation"});
    frames.positions.push_back(units.point(f.at("position")));
    const auto orientation = f.get("orientation");
    frames.orientations.push_back(orientation ? read_orientation(*orientation)
                                              : Quat::Identity());
  }
}

/// `frames:` a grid, or (shepard, wendland only) an explicit list.
FramesSpec read_frames(const YamlValue& v, const Primitive& geometry, const Units& units,
                       const std::string& shape_function) {
  const KeyReader m = v.map({"grid", "list"});
  FramesSpec frames;
  if (m.exactly_one_of({"grid", "list"}) == "grid") {
    frames.grid = read_grid(m.at("grid"), geometry);
    return frames;
  }
  if (shape_function != "shepard" && shape_function != "wendland" && shape_function != "mls") {
    m.at("list").fail("an explicit list of frames needs shape_function shepard, wendland or mls (" +
                      shape_function + " interpolates on a grid)");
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
      m.choice_or("shape_function", {"trilinear", "linear", "shepard", "wendland", "mls"}, "trilinear");
  if (body.shape_function == "shepard") {
    body.neighbours = m.integer_at_least_or("neighbours", 2, body.neighbours);
  } else {
    m.forbid("neighbours", "only used with shape_function: shepard");
  }
  if (body.shape_function == "wendland" || body.shape_function == "mls") {
    if (const auto r = m.get("support_radius")) body.support_radius = units.positive_length(*r);
  } else {
    m.forbid("support_radius", "only used with shape_function: wendland or mls");
  }
}

/// Shepard: an explicit `neighbours` must not exceed the frame count; the default is clamped to it.
void check_neighbours(const KeyReader& m, BodySpec& body) {
  if (body.shape_function != "shepard") return;
  const long long frames = frame_count(body.frames);
  if (body.neighbours <= frames) return;
  if (!m.has("neighbours")) {
    body.neighbours = static_cast<int>(frames);  // fewer than the default
    return;
  }
  m.at("neighbours").fail("must not exceed the number of frames (" + std::to_string(frames) +
                          "), got " + std::to_string(body.neighbours));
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
  spec.per_cell = m.integer_at_least_or("per_cell", 1, spec.per_cell);
  const bool sheet = std::holds_alternative<SheetShape>(geometry), rod = std::holds_alternative<RodShape>(geometry);
  const auto order = [&m](std::string_view key, int lo) {
    const YamlValue value = m.at(key);
    const int n = value.integer_at_least(lo);
    if (n > kMaxThinRuleOrder) value.fail("must be at most " + std::to_string(kMaxThinRuleOrder) + ", got " + std::to_string(n));
    return n;
  };
  if (m.has("through_thickness")) {
    if (!sheet) m.at("through_thickness").fail(std::string("only a sheet has a thickness, this body is a ") + shape_name(geometry));
    spec.through_thickness = order("through_thickness", 1);
  }
  for (const char* key : {"section_rings", "section_angles"})
    if (m.has(key) && !rod) m.at(key).fail(std::string("only a rod has a cross-section, this body is a ") + shape_name(geometry));
  if (m.has("section_angles") && !m.has("section_rings")) m.at("section_angles").fail("needs section_rings");
  if (m.has("section_rings")) spec.section_rings = order("section_rings", 1);
  if (m.has("section_angles")) spec.section_angles = m.at("section_angles").integer_at_least(3);
  return spec;
}

/// One entry of `bodies`; `previous` are the bodies read before it.
/// `mesh: {grid: [nx, ny, nz]}` or `mesh: {file: path.msh|.vtk|.vtu, unit: mm}` of an FEM body; a file
/// path is relative to the scene file, its unit defaults to the scene's.
FemMeshSpec read_fem_mesh(const YamlValue& v, const Units& units) {
  const KeyReader m = v.map({"grid", "file", "unit"});
  FemMeshSpec mesh;
  mesh.where = v.where();
  if (m.exactly_one_of({"grid", "file"}) == "grid") {
    m.forbid("unit", "only used with a mesh file");
    const std::vector<YamlValue> counts = m.at("grid").items();
    if (counts.size() != 3) m.at("grid").fail("expected 3 element counts [nx, ny, nz], got " + std::to_string(counts.size()));
    for (int a = 0; a < 3; ++a) mesh.grid[a] = counts[a].integer_at_least(1);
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
    m.forbid(key, "not used by model " + body.model + " (an FEM body is given by its mesh)");
  body.formulation = m.choice_or("formulation", {"corotational", "stvk"}, "corotational");
  body.mesh = read_fem_mesh(m.at("mesh"), units);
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
    if (found->model == "tissue") names[k].fail("'" + name + "' is a tissue: between needs organs given by a primitive or a mesh");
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
  for (const char* key : {"formulation", "mesh"}) m.forbid(key, "only used by FEM bodies (model fem_tet or fem_hex)");
  m.forbid("geometry", "a tissue fills its region: (same primitives as geometry:)");
  m.forbid("enhanced_strain", "not used by model tissue (no integration cells)");
  read_tissue_region(m.at("region"), units, previous, body);
  body.shape_function = m.choice_or("shape_function", {"mls", "wendland", "shepard"}, "mls");
  if (body.shape_function == "shepard") {
    body.neighbours = m.integer_at_least_or("neighbours", 2, body.neighbours);
  } else {
    m.forbid("neighbours", "only used with shape_function: shepard");
  }
  if (body.shape_function != "shepard") {
    if (const auto r = m.get("support_radius")) body.support_radius = units.positive_length(*r);
  } else {
    m.forbid("support_radius", "only used with shape_function: mls or wendland");
  }
  read_tissue_frames(m.at("frames"), units, body.tissue);
  if (const auto integration = m.get("integration")) read_tissue_integration(*integration, units, body.tissue);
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
  return mesh;
}

/// The keys of a shell body (model shell): thickness, mesh, and a sheet geometry for a grid mesh
/// (its thickness must be the shell's); frame and FEM keys are errors.
void read_shell_body(const KeyReader& m, const Units& units, BodySpec& body) {
  for (const char* key : {"frames", "integration", "shape_function", "neighbours", "support_radius",
                          "gauge_stabilization", "enhanced_strain", "formulation"})
    m.forbid(key, "not used by model shell (a shell is given by its triangle mesh and thickness)");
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
                             "region", "share", "share_tolerance", "thickness"});
  BodySpec body;
  body.where = v.where();
  body.name = m.at("name").string();
  if (body.name.empty()) m.at("name").fail("must not be empty");
  check_unique_body_name(m.at("name"), previous);
  body.model = m.choice_or("model", {"frames", "fem_tet", "fem_hex", "tissue", "shell"}, "frames");
  if (body.model != "tissue")
    for (const char* key : {"region", "share", "share_tolerance"}) m.forbid(key, "only used by model: tissue");
  if (body.model != "shell") m.forbid("thickness", "only used by shell bodies (model shell)");
  if (body.model == "tissue") {
    read_tissue_body(m, units, previous, body);
  } else if (body.model == "shell") {
    read_shell_body(m, units, body);
  } else if (body.model != "frames") {
    read_fem_body(m, units, body);
  } else {
    m.forbid("formulation", "only used by FEM bodies (model fem_tet or fem_hex)");
    m.forbid("mesh", "only used by FEM bodies (model fem_tet or fem_hex)");
    body.geometry = read_geometry(m.at("geometry"), units);
    read_shape_options(m, units, body);
    body.frames = read_frames(m.at("frames"), body.geometry, units, body.shape_function);
    check_neighbours(m, body);
    if (const auto integration = m.get("integration")) {
      body.integration = read_integration(*integration, body.geometry);
    }
    read_enhanced_strain(m, body);
  }
  body.material = read_material(m.at("material"));
  if (m.exactly_one_of({"mass", "density"}) == "mass") {
    body.mass = m.at("mass").number_above(0.0);
  } else {
    body.density = m.at("density").number_above(0.0);
  }
  if (const auto k = m.get("gauge_stabilization")) body.gauge_stabilization = k->number_between(0.0, 1.0);
  return body;
}

/// `bodies:` a non-empty list with unique names.
std::vector<BodySpec> read_bodies(const YamlValue& v, const Units& units) {
  const std::vector<YamlValue> items = v.items();
  if (items.empty()) v.fail("a scene needs at least one body");
  std::vector<BodySpec> bodies;
  for (const YamlValue& item : items) bodies.push_back(read_body(item, units, bodies));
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
  c.kind = ConstraintSpec::Kind::Fix;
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
  c.kind = ConstraintSpec::Kind::Rotate;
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
    c.kind = ConstraintSpec::Kind::Translate;
    c.translation = units.point(m.at("translate"));
    c.dofs = {true, true, true, false, false, false};
    if (const auto dofs = m.get("dofs")) c.dofs = read_dof_list(*dofs, 3);
  } else {
    read_rotate(m.at("rotate"), units, c);
  }
  if (const auto duration = m.get("duration")) c.duration = duration->number_above(0.0);
  return c;
}

/// One entry of `loads`: a force on a region or at a material point.
LoadSpec read_load(const YamlValue& v, const Units& units, const std::vector<BodySpec>& bodies) {
  const KeyReader m = v.map({"body", "region", "point", "force", "pressure"});
  LoadSpec load;
  load.where = v.where();
  load.body = read_body_reference(m.at("body"), bodies);
  if (m.has("pressure")) {  // a uniform dead pressure on a shell (Pa)
    for (const char* key : {"region", "point", "force"}) m.forbid(key, "not used with pressure (it loads the whole shell)");
    load.kind = LoadSpec::Kind::Pressure;
    load.pressure = m.at("pressure").number();
    for (const BodySpec& b : bodies)
      if (b.name == load.body && b.model != "shell") m.at("pressure").fail("pressure loads act on shell bodies; '" + load.body + "' is model " + b.model);
    return load;
  }
  if (m.exactly_one_of({"region", "point"}) == "region") {
    load.kind = LoadSpec::Kind::RegionForce;
    load.region = read_region(m.at("region"), units);
  } else {
    load.kind = LoadSpec::Kind::PointForce;
    load.point = units.point(m.at("point"));
  }
  load.force = m.at("force").vec3();
  return load;
}

/// One entry of `probes`; `previous` are the probes read before it (names are unique).
ProbeSpec read_probe(const YamlValue& v, const Units& units, const std::vector<BodySpec>& bodies,
                     const std::vector<ProbeSpec>& previous) {
  const KeyReader m = v.map({"name", "body", "point", "frame_near"});
  ProbeSpec probe;
  probe.where = v.where();
  probe.name = m.at("name").string();
  if (probe.name.empty()) m.at("name").fail("must not be empty");
  for (const ProbeSpec& other : previous) {
    if (other.name == probe.name) {
      m.at("name").fail("duplicate probe name '" + probe.name + "' (first on line " +
                        std::to_string(other.where.line) + ")");
    }
  }
  probe.body = read_body_reference(m.at("body"), bodies);
  const std::string kind = m.exactly_one_of({"point", "frame_near"});
  probe.kind = kind == "point" ? ProbeSpec::Kind::Point : ProbeSpec::Kind::Frame;
  probe.position = units.point(m.at(kind));
  return probe;
}

/// `probes:` a list, possibly empty.
std::vector<ProbeSpec> read_probes(const YamlValue& v, const Units& units,
                                   const std::vector<BodySpec>& bodies) {
  std::vector<ProbeSpec> probes;
  for (const YamlValue& item : v.items(/*null_is_empty=*/true)) {
    probes.push_back(read_probe(item, units, bodies, probes));
  }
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
}

/// Linear solver and assembly options.
void read_solver_linear(const KeyReader& m, SolverSpec& s) {
  s.linear_solver = m.choice_or("linear_solver", {"ldlt", "cg", "cg_assembled", "cg_matrix_free"}, s.linear_solver);
  s.preconditioner = m.choice_or("preconditioner", {"jacobi", "block_jacobi"}, s.preconditioner);
  if (const auto t = m.get("linear_tolerance")) s.linear_tolerance = t->number_between(0.0, 1.0);
  s.linear_max_iterations =
      m.integer_at_least_or("linear_max_iterations", 0, s.linear_max_iterations);
  s.geometric_stiffness =
      m.choice_or("geometric_stiffness", {"off", "full", "symmetric"}, s.geometric_stiffness);
  s.mass_matrix = m.choice_or("mass_matrix", {"lumped", "consistent"}, s.mass_matrix);
}

/// `solver:` every key optional; all keys are accepted with either kind.
SolverSpec read_solver(const YamlValue& v) {
  const KeyReader m =
      v.map({"kind", "load_steps", "tolerance", "max_iterations", "dt", "steps", "rayleigh_mass",
             "rayleigh_stiffness", "linear_solver", "preconditioner", "linear_tolerance",
             "linear_max_iterations", "geometric_stiffness", "mass_matrix", "output_every", "refactor_every"});
  SolverSpec s;
  s.where = v.where();
  const std::string kind = m.choice_or("kind", {"static", "implicit_euler"}, "static");
  s.kind = kind == "static" ? SolverSpec::Kind::Static : SolverSpec::Kind::ImplicitEuler;
  read_solver_steps(m, s);
  read_solver_linear(m, s);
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

/// Parses the text; syntax errors become SceneErrors at the offending line.
YAML::Node parse_yaml(const std::string& text, const std::string& file_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    throw_scene_error(SourceLocation{file_name, line, ""}, "YAML syntax error: " + e.msg);
  }
  if (documents.empty()) throw_scene_error(SourceLocation{file_name, 0, ""}, "the scene is empty");
  if (documents.size() > 1) {
    throw_scene_error(SourceLocation{file_name, scene_detail::line_of(documents[1]), ""},
                      "a scene file holds one YAML document, got " +
                          std::to_string(documents.size()));
  }
  return documents.front();
}

}  // namespace

SceneSpec load_scene_from_string(const std::string& yaml_text, const std::string& file_name) {
  const YAML::Node root = parse_yaml(yaml_text, file_name);
  SceneSpec scene = read_scene(YamlValue(root, "", &file_name, 1));
  scene.file = file_name.empty()
                   ? std::string()
                   : std::filesystem::absolute(file_name).lexically_normal().string();
  return scene;
}

SceneSpec load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_scene_error(SourceLocation{path, 0, ""}, "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_scene_from_string(text.str(), path);
}

}  // namespace fascia
