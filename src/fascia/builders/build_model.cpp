#include "fascia/builders/build_model.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "fascia/geometry/point_bounds.hpp"
#include "fascia/geometry/gap_region.hpp"
#include "fascia/geometry/mesh_region.hpp"
#include "fascia/geometry/quadrature.hpp"
#include "fascia/geometry/surface_mesh.hpp"
#include "fascia/geometry/thickness_points.hpp"
#include "fascia/material/condensed_law.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/geometry/grid_mesh.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/builders/tissue_builder.hpp"
#include "fascia/fem/fem_body.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/shape/bucket_grid.hpp"
#include "fascia/shape/shape_factory.hpp"
#include "fascia/builders/shell_builder.hpp"
#include "fascia/builders/distributed_loads.hpp"
#include "fascia/builders/implied_rotations.hpp"

namespace fascia {

namespace {

/// Wendland's automatic support radius, in multiples of the largest frame spacing (grid) or
/// of the largest nearest-neighbour distance (listed frames): enough neighbours for a stable
/// model (2 spacings reach the next-but-one frame along every axis).
constexpr double kAutomaticSupportFactor = 2.0;

std::array<int, 3> grid_counts(const BodySpec& b) {
  std::array<int, 3> c = b.frames.grid;
  for (int& v : c)
    if (v < 1) v = 1;
  return c;
}

/// A bucket grid over the points for nearest-point queries (cells start small and grow until
/// there are at most kMaxBucketsPerPoint per point). The points must be finite, with a finite
/// extent (the loader checks listed frames).
BucketGrid point_index(const std::vector<Vec3>& pts) {
  Vec3 lo = pts.front(), hi = lo;
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  const double cell = diagonal > 0.0 && std::isfinite(diagonal) ? diagonal / static_cast<double>(pts.size()) : 1.0;
  return BucketGrid(pts, cell > 0.0 ? cell : 1.0);
}

/// The largest distance from a point to its nearest other point (0 for fewer than 2 points),
/// through a bucket grid: about n log n, where comparing all pairs took minutes for 16,000 frames.
double largest_nearest_neighbour_distance(const std::vector<Vec3>& pts) {
  if (pts.size() < 2) return 0.0;
  const BucketGrid index = point_index(pts);
  std::vector<int> near;
  double worst = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    index.nearest(pts[i], 2, near);  // i itself and its nearest other point (or a coincident one)
    double best = std::numeric_limits<double>::infinity();
    for (int j : near)
      if (static_cast<std::size_t>(j) != i) best = std::min(best, (pts[i] - pts[static_cast<std::size_t>(j)]).norm());
    if (std::isfinite(best)) worst = std::max(worst, best);
  }
  return worst;
}

/// A grid to place integration points and the output surface when frames are listed: cells of
/// about the mean frame spacing over the body's bounding box.
FrameGrid integration_grid_for_listed_frames(const Primitive& shape, std::size_t frame_count) {
  const int dim = dimension(shape);
  const FrameGrid probe = grid_for(shape, {2, 2, 2});
  double measure = 1.0;
  for (int a = 0; a < dim; ++a) measure *= probe.length[a];
  const double spacing = std::pow(measure / std::max<std::size_t>(frame_count, 1), 1.0 / dim);
  std::array<int, 3> count = {1, 1, 1};
  for (int a = 0; a < dim; ++a) count[a] = std::max(2, static_cast<int>(std::lround(probe.length[a] / spacing)) + 1);
  return grid_for(shape, count);
}

std::shared_ptr<const ShapeFunction> make_shape(const BodySpec& b, const std::vector<Vec3>& frames,
                                                const std::optional<FrameGrid>& grid) {
  if (needs_frame_grid(b.shape_function)) {
    if (!grid) throw_scene_error(b.where, "shape_function " + std::string(to_string(b.shape_function)) + " needs frames on a grid");
    if (b.shape_function == ShapeFunctionKind::Trilinear) return make_trilinear(*grid);
    return make_linear(*grid);
  }
  RadialOptions options;
  options.neighbours = b.neighbours;
  if (b.shape_function == ShapeFunctionKind::Shepard) return make_shepard(frames, options);
  double radius = b.support_radius;  // Wendland, MLS
  if (radius <= 0.0) {
    double spacing = 0.0;
    if (grid)
      for (int a = 0; a < 3; ++a) spacing = std::max(spacing, grid->spacing(a));
    else
      spacing = largest_nearest_neighbour_distance(frames);
    radius = kAutomaticSupportFactor * spacing;
  }
  options.support_radius = radius;
  if (b.shape_function == ShapeFunctionKind::Mls) return make_mls(frames, options);
  return make_wendland(frames, options);
}

/// Points through a sheet's thickness (`integration: through_thickness`) or over a rod's section
/// (`section_rings`, `section_angles`) in place of the mid-surface or axis points
/// (geometry/thickness_points.hpp); the points keep the shape functions of their foot point.
void expand_thin_structure_points(const BodySpec& b, BodyDefinition& def) {
  OffsetPoints expanded;
  if (const auto* sheet = std::get_if<SheetShape>(&b.geometry); sheet && b.integration.through_thickness > 0) {
    expanded = expand_through_thickness(*sheet, def.points, b.integration.through_thickness);
  } else if (const auto* rod = std::get_if<RodShape>(&b.geometry); rod && b.integration.section_rings > 0) {
    expanded = expand_over_section(*rod, def.points, {b.integration.section_rings, b.integration.section_angles});
  } else {
    return;
  }
  def.points = std::move(expanded.points);
  def.point_offsets = std::move(expanded.offsets);
}

/// The body's law, condensed where the kinematics hold a strain the structure would relax
/// (material/condensed_law.hpp): plane stress for a sheet with points through its thickness,
/// uniaxial stress for a rod with points over its section. Bodies with points on the
/// mid-surface or the axis only keep the plain law (the paper's model). Measured (tests/thin):
/// there the plain law is too stiff in the plane of a sheet by 1 / (1 - nu^2) and along a rod by
/// (1 - nu) / ((1 + nu)(1 - 2 nu)) (1.346 at nu = 0.3), but the section stresses it keeps are the
/// only torsional stiffness of an axis-only rod: with the uniaxial law the paper's figure 5 (half
/// a turn) has none and Newton cannot converge.
std::shared_ptr<const ConstitutiveLaw> thin_structure_law(const BodySpec& b, std::shared_ptr<const ConstitutiveLaw> law) {
  if (const auto* sheet = std::get_if<SheetShape>(&b.geometry); sheet && b.integration.through_thickness > 0)
    return make_plane_stress(std::move(law), Vec3::Unit(sheet_normal_axis(*sheet)));
  if (const auto* rod = std::get_if<RodShape>(&b.geometry); rod && b.integration.section_rings > 0)
    return make_uniaxial_stress(std::move(law), (rod->to - rod->from).normalized());
  return law;
}

void add_scene_body(Model& model, const BodySpec& b) {
  BodyDefinition def;
  def.name = b.name;
  def.geometry = b.geometry;
  FrameGrid point_grid;
  if (b.frames.explicit_list) {
    def.frame_positions = b.frames.positions;
    def.frame_orientations = b.frames.orientations;
    point_grid = integration_grid_for_listed_frames(b.geometry, def.frame_positions.size());
  } else {
    def.grid = grid_for(b.geometry, grid_counts(b));
    point_grid = *def.grid;
    for (int k = 0; k < point_grid.count[2]; ++k)
      for (int j = 0; j < point_grid.count[1]; ++j)
        for (int i = 0; i < point_grid.count[0]; ++i) def.frame_positions.push_back(point_grid.position(i, j, k));
  }
  try {
    def.shape = make_shape(b, def.frame_positions, def.grid);
    def.points = integration_points(b.geometry, point_grid, b.integration.per_cell, cell_rule_for(b.shape_function));
    expand_thin_structure_points(b, def);
    if (def.points.empty()) throw_scene_error(b.where, "body '" + b.name + "' has no integration point inside it");
    double total_volume = 0.0;
    for (const QuadraturePoint& q : def.points) total_volume += q.volume;
    def.density = b.density ? *b.density : *b.mass / total_volume;
    def.gauge_stabilization = b.gauge_stabilization;
    def.enhanced_strain = b.enhanced_strain;
    def.law = thin_structure_law(b, make_law(b.material.law, b.material.young, b.material.poisson));
    def.surface = surface_mesh(b.geometry, point_grid);
    add_body(model, def);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw_scene_error(b.where, std::string("body '") + b.name + "': " + e.what());
  }
}

/// The FEM body's mesh: a grid over its box or cylinder, or the mesh file (.msh, .vtk, .vtu;
/// whose bounding box becomes the body's geometry).
VolumeMesh fem_mesh(BodySpec& b) {
  const ElementKind kind = b.model == BodyModel::FemTet ? ElementKind::Tet4 : ElementKind::Hex8;
  if (b.mesh.file.empty()) {
    try {
      return grid_mesh(b.geometry, b.mesh.grid, kind);
    } catch (const std::invalid_argument& e) {
      throw_scene_error(b.mesh.where, e.what());
    }
  }
  VolumeMesh mesh = read_scene_mesh_file(b.mesh.where, [&] { return read_volume_mesh(b.mesh.file, kind, b.mesh.unit); });
  b.geometry = bounding_box_of(mesh.nodes);
  return mesh;
}

void add_fem_scene_body(Model& model, BodySpec b) {
  VolumeMesh mesh = fem_mesh(b);
  try {
    const double volume = mesh_volume(mesh);
    const double density = b.density ? *b.density : *b.mass / volume;
    std::shared_ptr<const ConstitutiveLaw> law = make_law(b.material.law, b.material.young, b.material.poisson);
    const FemFormulation formulation = b.formulation == "stvk" ? FemFormulation::StVK : FemFormulation::Corotational;
    add_fem_body(model, b.name, b.geometry, make_fem_body(std::move(mesh), formulation, law, density));
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw_scene_error(b.where, std::string("body '") + b.name + "': " + e.what());
  }
}

int body_index(const Model& model, const std::string& name, const SourceLocation& where);

/// The boundary faces of a volume mesh as triangles (quads split along a diagonal), over the
/// boundary nodes only.
TriangleMesh boundary_triangles(const VolumeMesh& mesh) {
  TriangleMesh surface;
  surface.nodes = mesh.nodes;
  for (const std::vector<int>& f : boundary_faces(mesh)) {
    surface.triangles.push_back({f[0], f[1], f[2]});
    if (f.size() == 4) surface.triangles.push_back({f[0], f[2], f[3]});
  }
  drop_unused_nodes(surface);
  return surface;
}

/// Side k of a tissue's `between` region: the body's primitive or, for a body meshed from a
/// file, its surface (a shell's triangles, the boundary of an FEM mesh).
GapBody gap_body(const Model& model, const BodySpec& tissue, int k) {
  const Body& body = model.bodies[static_cast<size_t>(body_index(model, tissue.tissue.between_bodies[k], tissue.where))];
  if (tissue.tissue.between_meshed[k]) {
    if (body.shell) return GapBody(TriangleMesh{body.shell->mesh.nodes, body.shell->mesh.triangles});
    if (body.fem) return GapBody(boundary_triangles(body.fem->mesh));
  }
  return GapBody(body.geometry);
}

/// The inside of a tissue's `region: {mesh: {file}}`; a missing, malformed or open surface is an
/// error at region.mesh.file.
SamplingDomain region_mesh_domain(const BodySpec& b) {
  const FemMeshSpec& spec = b.tissue.region_mesh;
  SourceLocation where = spec.where;
  where.key += ".file";
  TriangleMesh surface;
  try {
    surface = read_surface_mesh(spec.file, spec.unit);
  } catch (const std::invalid_argument& e) {
    throw_scene_error(where, e.what());
  }
  try {
    return mesh_domain(std::move(surface));
  } catch (const std::invalid_argument& e) {
    throw_scene_error(where, spec.file + ": " + e.what());
  }
}

/// The box of a sampling domain (the body geometry of a tissue whose region is no primitive).
BoxShape domain_box(const SamplingDomain& d) {
  BoxShape box;
  box.min = d.origin;
  box.max = d.point(Vec3(d.extent[0], d.extent[1], d.extent[2]));
  return box;
}

/// A connective-tissue body (model tissue, builders/tissue_builder.hpp): Poisson-disk frames and
/// points in its region, sharing the frames of the bodies declared before it.
void add_tissue_scene_body(Model& model, const BodySpec& b) {
  TissueDefinition def;
  def.name = b.name;
  def.geometry = b.geometry;
  def.frame_radius = b.tissue.frame_radius;
  def.frame_seed = static_cast<std::uint64_t>(b.tissue.frame_seed);
  def.point_radius = b.tissue.point_radius;
  def.point_seed = static_cast<std::uint64_t>(b.tissue.point_seed);
  def.shape_function = b.shape_function;
  def.support_radius = b.support_radius;
  def.neighbours = b.neighbours;
  def.coupling = b.tissue.penalty_coupling ? TissueCoupling::Penalty : TissueCoupling::SharedFrames;
  def.penalty_factor = b.tissue.penalty_factor;
  def.share_frames = b.tissue.share_frames;
  def.share_tolerance = b.tissue.share_tolerance;
  def.density = b.density;
  def.mass = b.mass;
  def.gauge_stabilization = b.gauge_stabilization;
  try {
    if (b.tissue.between) {
      def.domain = gap_domain(gap_body(model, b, 0), gap_body(model, b, 1), b.tissue.between_distance);
      def.geometry = domain_box(def.domain);
      def.output_surface = false;  // the gap's box is no surface of the tissue
    } else if (!b.tissue.region_mesh.file.empty()) {
      def.domain = region_mesh_domain(b);
      def.geometry = domain_box(def.domain);
      def.output_surface = false;  // the mesh's bounding box is no surface of the tissue
    } else {
      def.domain = primitive_domain(b.geometry);
    }
    def.law = make_law(b.material.law, b.material.young, b.material.poisson);
    add_tissue_body(model, def);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw_scene_error(b.where, e.what());
  }
}

int body_index(const Model& model, const std::string& name, const SourceLocation& where) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].name == name) return static_cast<int>(b);
  throw_scene_error(where, "no body named '" + name + "'");
}

std::string describe_span(const Model& model, int b) {
  const Body& body = model.bodies[b];
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (int i = body.first_frame; i < body.first_frame + body.frame_count; ++i) {
    lo = lo.cwiseMin(model.rest_position[i]);
    hi = hi.cwiseMax(model.rest_position[i]);
  }
  std::ostringstream s;
  s << "frames of '" << body.name << "' span [" << lo.x() << ", " << lo.y() << ", " << lo.z() << "] to ["
    << hi.x() << ", " << hi.y() << ", " << hi.z() << "] m";
  return s.str();
}

std::vector<int> selected_frames(const Model& model, int b, const RegionSpec& region) {
  std::vector<int> frames = frames_in_region(model, b, region);
  if (frames.empty()) throw_scene_error(region.where, "region selects no frame (" + describe_span(model, b) + ")");
  return frames;
}

void add_constraint(Model& model, const ConstraintSpec& c) {
  Constraint out;
  out.kind = c.kind;
  out.body = body_index(model, c.body, c.where);
  out.frames = selected_frames(model, out.body, c.region);
  out.dofs = c.dofs;
  out.translation = c.translation;
  out.axis = c.axis;
  out.angle = c.angle;
  out.center = c.center;
  out.duration = c.duration ? *c.duration : 0.0;
  const Body& body = model.bodies[static_cast<std::size_t>(out.body)];
  const bool lists_rotations = c.dofs[3] || c.dofs[4] || c.dofs[5];
  const bool translates = c.kind == ConstraintKind::Fix || c.kind == ConstraintKind::Translate;
  if (!body.fem && !body.shell && translates && !lists_rotations && (c.dofs[0] || c.dofs[1] || c.dofs[2])) {
    try {
      out.held_rotations = implied_rotation_holds(model, out.body, out.frames, {c.dofs[0], c.dofs[1], c.dofs[2]});
    } catch (const std::invalid_argument& e) {
      throw_scene_error(c.where, e.what());
    }
  }
  model.constraints.push_back(std::move(out));
}

void check_inside(const Model& model, int b, const Vec3& p, const SourceLocation& where) {
  if (model.bodies[b].fem) {  // inside an element: the mesh, not the primitive, is the body
    try {
      fem_skin_points(*model.bodies[b].fem, {p});
    } catch (const std::invalid_argument& e) {
      throw_scene_error(where, "body '" + model.bodies[b].name + "': " + e.what());
    }
    return;
  }
  if (!contains(model.bodies[b].geometry, p)) {
    std::ostringstream s;
    s << "point [" << p.x() << ", " << p.y() << ", " << p.z() << "] lies outside body '" << model.bodies[b].name << "'";
    throw_scene_error(where, s.str());
  }
}

void add_load(Model& model, const LoadSpec& l) {
  const int b = body_index(model, l.body, l.where);
  if (l.kind == LoadKind::Pressure) {
    add_pressure(model, b, l.region, l.pressure, l.value_where);
    return;
  }
  if (l.kind == LoadKind::BodyForce) {
    add_body_force(model, b, l.region, l.force_density);
    return;
  }
  if (l.kind == LoadKind::RegionForce) {
    const std::vector<int> frames = selected_frames(model, b, l.region);
    for (int i : frames) model.frame_forces.push_back({i, l.force / static_cast<double>(frames.size())});
    return;
  }
  check_inside(model, b, l.point, l.where);
  PointForce pf;
  pf.point = skin_points(model, b, {l.point});
  pf.force = l.force;
  model.point_forces.push_back(std::move(pf));
}

/// Point s of a skinning table as a table of its own.
SkinningTable one_point(const SkinningTable& t, int s) {
  SkinningTable out;
  append_point(t, s, out);
  return out;
}

/// The probes, body by body so that the lookups cost about n log n: a frame probe takes the
/// body's frame nearest to its position (the lowest index among equally near ones) from a bucket
/// grid of the body's frames; the point probes of a body are located (FEM: in an element, else
/// inside the body's primitive) and skinned in one call.
void add_probes(Model& model, const std::vector<ProbeSpec>& specs) {
  std::vector<Probe> out(specs.size());
  std::vector<std::vector<std::size_t>> frame_probes(model.bodies.size()), point_probes(model.bodies.size());
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const ProbeSpec& p = specs[k];
    out[k].kind = p.kind;
    out[k].name = p.name;
    out[k].body = body_index(model, p.body, p.where);
    const int b = out[k].body;
    if (p.kind == ProbeKind::Point) {
      if (!model.bodies[static_cast<std::size_t>(b)].fem) check_inside(model, b, p.position, p.where);
      point_probes[static_cast<std::size_t>(b)].push_back(k);
    } else {
      frame_probes[static_cast<std::size_t>(b)].push_back(k);
    }
  }
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (!frame_probes[b].empty() && body.frame_count > 0) {
      const auto first = model.rest_position.begin() + body.first_frame;
      const BucketGrid index = point_index(std::vector<Vec3>(first, first + body.frame_count));
      std::vector<int> near;
      for (std::size_t k : frame_probes[b]) {
        index.nearest(specs[k].position, 1, near);
        out[k].frame = body.first_frame + near.front();
      }
    }
    if (point_probes[b].empty()) continue;
    std::vector<Vec3> points;
    for (std::size_t k : point_probes[b]) points.push_back(specs[k].position);
    if (body.fem) {  // inside an element: the mesh, not the primitive, is the body
      std::vector<Vec3> xi;
      const std::vector<int> element = locate_points(body.fem->mesh, points, xi);
      for (std::size_t q = 0; q < points.size(); ++q)
        if (element[q] < 0) {
          const Vec3& p = points[q];
          std::ostringstream s;
          s << "body '" << body.name << "': point (" << p.x() << ", " << p.y() << ", " << p.z()
            << ") lies in no element of the mesh";
          throw_scene_error(specs[point_probes[b][q]].where, s.str());
        }
    }
    const SkinningTable table = skin_points(model, static_cast<int>(b), points);
    for (std::size_t q = 0; q < points.size(); ++q) out[point_probes[b][q]].point = one_point(table, static_cast<int>(q));
  }
  for (Probe& p : out) model.probes.push_back(std::move(p));
}

}  // namespace

std::vector<int> frames_in_region(const Model& model, int b, const RegionSpec& region) {
  const Body& body = model.bodies[b];
  const double tol = 1e-9 * body.characteristic_length;
  std::vector<int> out;
  for (int i = body.first_frame; i < body.first_frame + body.frame_count; ++i) {
    const Vec3& x = model.rest_position[i];
    bool inside = true;
    if (region.kind == RegionSpec::Kind::Box)
      inside = (x.array() >= region.min.array() - tol).all() && (x.array() <= region.max.array() + tol).all();
    else if (region.kind == RegionSpec::Kind::Sphere)
      inside = (x - region.center).norm() <= region.radius + tol;
    if (inside) out.push_back(i);
  }
  return out;
}

Model build_model(const SceneSpec& spec) {
  Model model;
  model.scene_file = spec.file;
  model.gravity = spec.gravity;
  model.solver = spec.solver;  // the spec's SolverOptions part (its options are checked by the loader)
  for (const BodySpec& b : spec.bodies) {
    switch (b.model) {
      case BodyModel::Frames: add_scene_body(model, b); break;
      case BodyModel::FemTet:
      case BodyModel::FemHex: add_fem_scene_body(model, b); break;
      case BodyModel::Tissue: add_tissue_scene_body(model, b); break;
      case BodyModel::Shell: add_shell_scene_body(model, b); break;
    }
    if (model.bodies.back().shell && model.solver.mass_matrix == MassMatrixKind::Consistent)
      throw_scene_error(spec.solver.where, "mass_matrix: consistent is not available with shell bodies (lumped node masses)");
    if (model.bodies.back().fem && model.solver.mass_matrix == MassMatrixKind::Consistent)
      throw_scene_error(spec.solver.where, "mass_matrix: consistent is not available with FEM bodies (lumped node masses)");
  }
  for (const ConstraintSpec& c : spec.constraints) add_constraint(model, c);
  for (const LoadSpec& l : spec.loads) {
    SceneLoad entries{l.kind, static_cast<int>(model.point_forces.size()), 0, static_cast<int>(model.frame_forces.size()), 0};
    add_load(model, l);
    entries.point_force_count = static_cast<int>(model.point_forces.size()) - entries.first_point_force;
    entries.frame_force_count = static_cast<int>(model.frame_forces.size()) - entries.first_frame_force;
    model.scene_loads.push_back(entries);
  }
  add_probes(model, spec.probes);
  return model;
}

}  // namespace fascia
