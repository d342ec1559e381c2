#include "fascia/builders/shell_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fascia/geometry/point_bounds.hpp"
#include "fascia/material/constitutive_law.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/shape/bucket_grid.hpp"

namespace fascia {

int add_shell_body(Model& model, const std::string& name, const Primitive& geometry, ShellBody shell) {
  Body body;
  body.name = name;
  body.geometry = geometry;
  body.shape_function = "shell_tri3";
  body.density = shell.density;
  // The 3D law of the material, for the outputs and checks that read Body::law (the shell's own
  // stiffness is plane stress, shell_stiffness.hpp).
  body.law = make_law("stvk", shell.material.young, shell.material.poisson);
  body.gauge_stabilization = 0.0;
  body.first_frame = model.frame_count();
  const int index = static_cast<int>(model.bodies.size());
  shell.node_frame.clear();
  Vec3 lo = shell.mesh.nodes.front(), hi = lo;
  for (const Vec3& x : shell.mesh.nodes) {
    shell.node_frame.push_back(model.frame_count());
    model.rest_position.push_back(x);
    model.rest_orientation.push_back(Quat::Identity());
    model.frame_body.push_back(index);
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  body.frame_count = model.frame_count() - body.first_frame;
  body.characteristic_length = std::max((hi - lo).norm(), 1e-300);
  body.surface.vtk_cell_type = 5;
  body.surface.points = shell.mesh.nodes;
  for (const std::array<int, 3>& t : shell.mesh.triangles) body.surface.cells.push_back({t[0], t[1], t[2]});
  for (std::size_t a = 0; a < shell.mesh.nodes.size(); ++a) {
    SkinningTable& s = body.surface_skin;
    s.rest_position.push_back(shell.mesh.nodes[a]);
    s.frame.push_back(shell.node_frame[a]);
    s.weight.push_back(1.0);
    s.gradient.push_back(Vec3::Zero());
    s.local.push_back(Vec3::Zero());
    s.offset.push_back(static_cast<int>(s.frame.size()));
  }
  body.shell = std::make_shared<const ShellBody>(std::move(shell));
  model.bodies.push_back(std::move(body));
  compute_frame_inertia(model);
  return index;
}

void add_shell_inertia(const Model& model, std::vector<FrameInertia>& inertia) {
  for (const Body& body : model.bodies) {
    if (!body.shell) continue;
    for (std::size_t a = 0; a < body.shell->node_frame.size(); ++a) {
      FrameInertia& fi = inertia[body.shell->node_frame[a]];
      fi.mass += body.shell->node_mass[a];
      fi.inertia += body.shell->node_inertia[a] * Mat3::Identity();
    }
  }
}

void add_shell_pressure(Model& model, int body, double pressure) {
  const ShellBody& shell = *model.bodies.at(body).shell;
  std::vector<Vec3> force(shell.mesh.nodes.size(), Vec3::Zero());
  for (const ShellElementRest& e : shell.elements) {
    const Vec3 n = e.frame.col(2);
    for (int a = 0; a < 3; ++a) force[e.node[a]] += pressure * e.area / 3.0 * n;
  }
  for (std::size_t a = 0; a < force.size(); ++a) model.frame_forces.push_back({shell.node_frame[a], force[a]});
}

namespace {

ShellMesh scene_shell_mesh(BodySpec& b) {
  if (b.mesh.file.empty()) {
    const auto* sheet = std::get_if<SheetShape>(&b.geometry);
    if (!sheet) throw_scene_error(b.where, "a structured shell mesh needs a sheet geometry");
    try {
      return sheet_mesh(*sheet, b.mesh.grid[0], b.mesh.grid[1]);
    } catch (const std::invalid_argument& e) {
      throw_scene_error(b.mesh.where, e.what());
    }
  }
  ShellMesh mesh = read_scene_mesh_file(b.mesh.where, [&] { return read_shell_gmsh(b.mesh.file, b.mesh.unit); });
  b.geometry = bounding_box_of(mesh.nodes);
  return mesh;
}

}  // namespace

void add_shell_scene_body(Model& model, BodySpec b) {
  ShellMesh mesh = scene_shell_mesh(b);
  try {
    ShellMaterial material;
    material.young = b.material.young;
    material.poisson = b.material.poisson;
    material.thickness = b.thickness;
    material.membrane = b.formulation == "stvk" ? ShellMembraneStrain::Green : ShellMembraneStrain::Small;
    double area = 0.0;
    for (const std::array<int, 3>& t : mesh.triangles)
      area += 0.5 * (mesh.nodes[t[1]] - mesh.nodes[t[0]]).cross(mesh.nodes[t[2]] - mesh.nodes[t[0]]).norm();
    const double density = b.density ? *b.density : *b.mass / (area * b.thickness);
    add_shell_body(model, b.name, b.geometry, make_shell_body(std::move(mesh), material, density));
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw_scene_error(b.where, std::string("body '") + b.name + "': " + e.what());
  }
}

SkinningTable shell_skin_points(const Model& model, int body, const std::vector<Vec3>& points) {
  const ShellBody& shell = *model.bodies.at(body).shell;
  SkinningTable t;
  if (points.empty()) return t;
  // The nearest node (lowest index among equally near ones) from a bucket grid of the nodes.
  Vec3 lo = shell.mesh.nodes.front(), hi = lo;
  for (const Vec3& x : shell.mesh.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double diagonal = (hi - lo).norm();
  const BucketGrid nodes(shell.mesh.nodes, diagonal > 0.0 ? diagonal / static_cast<double>(shell.mesh.nodes.size()) : 1.0);
  std::vector<int> nearest;
  for (const Vec3& p : points) {
    nodes.nearest(p, 1, nearest);
    const std::size_t best = static_cast<std::size_t>(nearest.front());
    t.rest_position.push_back(p);
    t.frame.push_back(shell.node_frame[best]);
    t.weight.push_back(1.0);
    t.gradient.push_back(Vec3::Zero());
    t.local.push_back(p - shell.mesh.nodes[best]);
    t.offset.push_back(static_cast<int>(t.frame.size()));
  }
  return t;
}

}  // namespace fascia
