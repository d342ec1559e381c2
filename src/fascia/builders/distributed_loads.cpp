#include "fascia/builders/distributed_loads.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include "fascia/builders/body_builder.hpp"
#include "fascia/geometry/cut_cells.hpp"
#include "fascia/mesh/volume_mesh.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

namespace {

double region_tolerance(const Body& body) { return 1e-9 * body.characteristic_length; }

[[noreturn]] void selects_nothing(const RegionSpec& region, const Body& body, const char* what) {
  throw_scene_error(region.where, std::string("region selects no ") + what + " of body '" + body.name + "'");
}

Vec3 centroid(const std::vector<Vec3>& nodes, const int* index, int count) {
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < count; ++k) c += nodes[index[k]];
  return c / static_cast<double>(count);
}

/// \f$\int N_a\, n\, dA\f$ of each node of a flat triangle (a third of its vector area) or of a
/// bilinear quad (2 x 2 Gauss, exact: the integrand is quadratic in each natural coordinate).
/// Corners in cyclic order; n follows the right-hand rule.
std::array<Vec3, 4> face_node_areas(const std::array<Vec3, 4>& x, int corners) {
  std::array<Vec3, 4> out{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  if (corners == 3) {
    const Vec3 a = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]) / 3.0;
    out[0] = out[1] = out[2] = a;
    return out;
  }
  constexpr std::array<double, 4> xi = {-1.0, 1.0, 1.0, -1.0}, eta = {-1.0, -1.0, 1.0, 1.0};
  const double g = 1.0 / std::sqrt(3.0);
  for (double s : {-g, g}) {
    for (double t : {-g, g}) {
      Vec3 xs = Vec3::Zero(), xt = Vec3::Zero();
      std::array<double, 4> n{};
      for (int a = 0; a < 4; ++a) {
        n[a] = 0.25 * (1.0 + xi[a] * s) * (1.0 + eta[a] * t);
        xs += 0.25 * xi[a] * (1.0 + eta[a] * t) * x[a];
        xt += 0.25 * eta[a] * (1.0 + xi[a] * s) * x[a];
      }
      const Vec3 da = xs.cross(xt);  // Gauss weights 1
      for (int a = 0; a < 4; ++a) out[a] += n[a] * da;
    }
  }
  return out;
}

/// Adds `force[k]` to frame `frames[k]` for every non-zero entry.
void push_frame_forces(Model& model, const std::vector<int>& frames, const std::vector<Vec3>& force) {
  for (std::size_t k = 0; k < frames.size(); ++k)
    if (force[k] != Vec3::Zero()) model.frame_forces.push_back({frames[k], force[k]});
}

double frame_body_force(Model& model, int b, const RegionSpec& region, const Vec3& density) {
  const Body& body = model.bodies[b];
  const IntegrationTable& t = body.points;
  const double tol = region_tolerance(body);
  std::vector<double> alpha(model.frame_count(), 0.0), magnitude(model.frame_count(), 0.0);
  std::vector<Vec3> moment(model.frame_count(), Vec3::Zero());
  std::vector<bool> in(t.size(), false);
  double volume = 0.0;
  Vec3 weighted_position = Vec3::Zero();
  for (int s = 0; s < t.size(); ++s) {
    if (!region_contains(region, t.rest_position[s], tol)) continue;
    in[s] = true;
    volume += t.volume[s];
    weighted_position += t.volume[s] * t.rest_position[s];
    for (int e = t.begin(s); e < t.end(s); ++e) {
      const double wv = t.weight[e] * t.volume[s];
      alpha[t.frame[e]] += wv;
      magnitude[t.frame[e]] += std::abs(wv);
      moment[t.frame[e]] += wv * t.local[e];
    }
  }
  if (volume == 0.0) selects_nothing(region, body, "integration point");
  PointForce pf;
  pf.force = density * volume;
  SkinningTable& skin = pf.point;
  skin.rest_position.push_back(weighted_position / volume);
  auto entry = [&](int frame, double weight, const Vec3& local) {
    skin.frame.push_back(frame);
    skin.weight.push_back(weight);
    skin.gradient.push_back(Vec3::Zero());
    skin.local.push_back(local);
  };
  // One entry per frame, unless its weights cancel (MLS weights can be negative): then the
  // offset c_i / alpha_i is ill-defined and the frame keeps one entry per point.
  std::vector<bool> per_point(model.frame_count(), false);
  for (int i = 0; i < model.frame_count(); ++i) {
    if (magnitude[i] == 0.0) continue;
    if (std::abs(alpha[i]) > 1e-9 * magnitude[i]) entry(i, alpha[i] / volume, moment[i] / alpha[i]);
    else per_point[i] = true;
  }
  for (int s = 0; s < t.size(); ++s) {
    if (!in[s]) continue;
    for (int e = t.begin(s); e < t.end(s); ++e)
      if (per_point[t.frame[e]]) entry(t.frame[e], t.weight[e] * t.volume[s] / volume, t.local[e]);
  }
  skin.offset.push_back(static_cast<int>(skin.frame.size()));
  model.point_forces.push_back(std::move(pf));
  return volume;
}

double fem_body_force(Model& model, int b, const RegionSpec& region, const Vec3& density) {
  const Body& body = model.bodies[b];
  const FemBody& fem = *body.fem;
  const int n = fem.nodes_per_element();
  const double tol = region_tolerance(body);
  std::vector<Vec3> force(fem.mesh.nodes.size(), Vec3::Zero());
  double volume = 0.0;
  for (int e = 0; e < fem.mesh.element_count(); ++e) {
    if (!region_contains(region, centroid(fem.mesh.nodes, fem.mesh.element(e), n), tol)) continue;
    const FemElementData& d = fem.elements[e];
    volume += d.volume;
    for (int a = 0; a < n; ++a) force[fem.mesh.element(e)[a]] += d.lumped_volume[a] * density;
  }
  if (volume == 0.0) selects_nothing(region, body, "element (by centroid)");
  push_frame_forces(model, fem.node_frame, force);
  return volume;
}

/// Spreads a load over the triangles of shell body b whose centroid lies in the region: `load(e)`
/// gives a triangle's measure (its volume or its area) and the force on each of its 3 nodes.
/// Returns the total measure.
template <class TriangleLoad>
double load_shell_triangles(Model& model, int b, const RegionSpec& region, TriangleLoad load) {
  const Body& body = model.bodies[b];
  const ShellBody& shell = *body.shell;
  const double tol = region_tolerance(body);
  std::vector<Vec3> force(shell.mesh.nodes.size(), Vec3::Zero());
  double measure = 0.0;
  for (const ShellElementRest& e : shell.elements) {
    if (!region_contains(region, centroid(shell.mesh.nodes, e.node.data(), 3), tol)) continue;
    const auto [element_measure, node_force] = load(e);
    measure += element_measure;
    for (int a = 0; a < 3; ++a) force[e.node[a]] += node_force;
  }
  if (measure == 0.0) selects_nothing(region, body, "triangle (by centroid)");
  push_frame_forces(model, shell.node_frame, force);
  return measure;
}

double shell_body_force(Model& model, int b, const RegionSpec& region, const Vec3& density) {
  const double thickness = model.bodies[b].shell->material.thickness;
  return load_shell_triangles(model, b, region, [&](const ShellElementRest& e) {
    const double v = e.area * thickness;
    return std::pair<double, Vec3>{v, v / 3.0 * density};
  });
}

double shell_pressure(Model& model, int b, const RegionSpec& region, double pressure) {
  return load_shell_triangles(model, b, region, [&](const ShellElementRest& e) {
    const Vec3 n = e.frame.col(2);
    return std::pair<double, Vec3>{e.area, pressure * e.area / 3.0 * n};
  });
}

/// Pressure on faces (cyclic corner lists into `nodes`), `sign` times the right-hand normal;
/// returns the loaded area and adds the node forces to `force`.
double face_pressure(const std::vector<Vec3>& nodes, const std::vector<std::vector<int>>& faces,
                     const RegionSpec& region, double tol, double pressure, double sign,
                     std::vector<Vec3>& force) {
  double area = 0.0;
  for (const std::vector<int>& f : faces) {
    const int corners = static_cast<int>(f.size());
    if (!region_contains(region, centroid(nodes, f.data(), corners), tol)) continue;
    std::array<Vec3, 4> x{};
    for (int a = 0; a < corners; ++a) x[a] = nodes[f[a]];
    const std::array<Vec3, 4> share = face_node_areas(x, corners);
    Vec3 vector_area = Vec3::Zero();
    for (int a = 0; a < corners; ++a) {
      force[f[a]] += sign * pressure * share[a];
      vector_area += share[a];
    }
    area += vector_area.norm();
  }
  return area;
}

double fem_pressure(Model& model, int b, const RegionSpec& region, double pressure) {
  const Body& body = model.bodies[b];
  const FemBody& fem = *body.fem;
  std::vector<Vec3> force(fem.mesh.nodes.size(), Vec3::Zero());
  const double area = face_pressure(fem.mesh.nodes, boundary_faces(fem.mesh), region, region_tolerance(body),
                                    pressure, -1.0, force);
  if (area == 0.0) selects_nothing(region, body, "boundary face (by centroid)");
  push_frame_forces(model, fem.node_frame, force);
  return area;
}

/// A dead force at point k of a skinning table, carried by that point's frames.
void add_skinned_force(Model& model, const SkinningTable& skin, int k, const Vec3& force) {
  PointForce pf;
  pf.force = force;
  pf.point.rest_position.push_back(skin.rest_position[k]);
  for (int e = skin.begin(k); e < skin.end(k); ++e) {
    pf.point.frame.push_back(skin.frame[e]);
    pf.point.weight.push_back(skin.weight[e]);
    pf.point.gradient.push_back(skin.gradient[e]);
    pf.point.local.push_back(skin.local[e]);
  }
  pf.point.offset.push_back(static_cast<int>(pf.point.frame.size()));
  model.point_forces.push_back(std::move(pf));
}

/// Pressure on a frame cylinder over an axis-aligned grid, on its true surface
/// (cylinder_surface_points): one skinned point force per surface point in the region, so that
/// the frames' loads are the exact integrals of their fields times -p n. Returns the area.
double cylinder_pressure(Model& model, int b, const CylinderShape& cylinder, const RegionSpec& region,
                         double pressure) {
  const Body& body = model.bodies[b];
  const double tol = region_tolerance(body);
  std::vector<Vec3> positions, forces;
  double area = 0.0;
  const CellRule rule = cell_rule_for(shape_function_kind(body.shape_function).value_or(ShapeFunctionKind::Trilinear));
  for (const SurfacePoint& q : cylinder_surface_points(cylinder, *body.grid, rule)) {
    if (!region_contains(region, q.position, tol)) continue;
    positions.push_back(q.position);
    forces.push_back(-pressure * q.area);
    area += q.area.norm();
  }
  if (area == 0.0) selects_nothing(region, body, "surface point");
  const SkinningTable skin = skin_points(model, b, positions);
  for (std::size_t k = 0; k < positions.size(); ++k) add_skinned_force(model, skin, static_cast<int>(k), forces[k]);
  return area;
}

double frame_pressure(Model& model, int b, const RegionSpec& region, double pressure, const SourceLocation& where) {
  const Body& body = model.bodies[b];
  if (const auto* cylinder = std::get_if<CylinderShape>(&body.geometry);
      cylinder && body.grid && grid_is_axis_aligned(*body.grid))
    return cylinder_pressure(model, b, *cylinder, region, pressure);
  const SurfaceMesh& surface = body.surface;
  if (surface.cells.empty() || (surface.vtk_cell_type != 5 && surface.vtk_cell_type != 9))
    throw_scene_error(where, "body '" + body.name +
                                 "' has no surface to load (pressure acts on shells, FEM bodies, and frame bodies over "
                                 "a box, cylinder or sheet); use force_density or force");
  for (const std::vector<int>& c : surface.cells)
    if (c.size() != 3 && c.size() != 4) throw_scene_error(where, "body '" + body.name + "': surface cells must be triangles or quads");
  // A sheet is open: along its normal (the shells' convention). A volume's surface is outward:
  // a positive pressure pushes on the body.
  const double sign = std::holds_alternative<SheetShape>(body.geometry) ? 1.0 : -1.0;
  std::vector<Vec3> force(surface.points.size(), Vec3::Zero());
  const double area = face_pressure(surface.points, surface.cells, region, region_tolerance(body), pressure, sign, force);
  if (area == 0.0) selects_nothing(region, body, "surface face (by centroid)");
  const SkinningTable& skin = body.surface_skin;
  for (std::size_t v = 0; v < force.size(); ++v)
    if (force[v] != Vec3::Zero()) add_skinned_force(model, skin, static_cast<int>(v), force[v]);
  return area;
}

}  // namespace

bool region_contains(const RegionSpec& region, const Vec3& x, double tolerance) {
  switch (region.kind) {
    case RegionSpec::Kind::All:
      return true;
    case RegionSpec::Kind::Box:
      return (x.array() >= region.min.array() - tolerance).all() && (x.array() <= region.max.array() + tolerance).all();
    case RegionSpec::Kind::Sphere:
      return (x - region.center).norm() <= region.radius + tolerance;
  }
  return false;
}

double add_body_force(Model& model, int b, const RegionSpec& region, const Vec3& force_density) {
  const Body& body = model.bodies.at(b);
  if (body.fem) return fem_body_force(model, b, region, force_density);
  if (body.shell) return shell_body_force(model, b, region, force_density);
  return frame_body_force(model, b, region, force_density);
}

double add_pressure(Model& model, int b, const RegionSpec& region, double pressure, const SourceLocation& where) {
  const Body& body = model.bodies.at(b);
  if (body.fem) return fem_pressure(model, b, region, pressure);
  if (body.shell) return shell_pressure(model, b, region, pressure);
  return frame_pressure(model, b, region, pressure, where);
}

}  // namespace fascia
