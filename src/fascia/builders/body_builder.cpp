#include "fascia/builders/body_builder.hpp"

#include "fascia/builders/shell_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fascia {

namespace {

Vec3 diagonal_of(const std::vector<Vec3>& pts) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

/// Appends the neighbours of p to the table, keeping only frames with a global index and
/// renormalising the weights (and gradients) over them when some were dropped. The weights and
/// gradients are evaluated at `p - offset` (a point off a sheet's mid-surface or a rod's axis
/// takes those of its foot point), the local coordinates at p.
void append_skinned_point(SkinningTable& t, const Vec3& p, const ShapeFunction& shape,
                          const std::vector<int>& local_to_global, const Model& model,
                          std::vector<Neighbour>& scratch, const Vec3& offset = Vec3::Zero()) {
  shape.evaluate(p - offset, scratch);
  double kept = 0.0;
  Vec3 kept_gradient = Vec3::Zero();
  for (const Neighbour& n : scratch)
    if (local_to_global[n.frame] >= 0) {
      kept += n.weight;
      kept_gradient += n.gradient;
    }
  if (!(kept > 0.0))
    throw std::invalid_argument("point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                                ", " + std::to_string(p.z()) + ") has no frame of the body nearby");
  t.rest_position.push_back(p);
  for (const Neighbour& n : scratch) {
    const int i = local_to_global[n.frame];
    if (i < 0) continue;
    // w / W and its gradient (g W - w G) / W^2: still a partition of unity.
    const double w = n.weight / kept;
    const Vec3 g = (n.gradient * kept - n.weight * kept_gradient) / (kept * kept);
    t.frame.push_back(i);
    t.weight.push_back(w);
    t.gradient.push_back(g);
    t.local.push_back(model.rest_orientation[i].conjugate() * (p - model.rest_position[i]));
  }
  t.offset.push_back(static_cast<int>(t.frame.size()));
}

}  // namespace

int add_body(Model& model, const BodyDefinition& def) {
  if (def.points.empty()) throw std::invalid_argument("body '" + def.name + "' has no integration point");
  if (!def.shape || !def.law) throw std::invalid_argument("body '" + def.name + "' lacks a shape function or law");
  const int local_count = static_cast<int>(def.frame_positions.size());

  // Frames referenced by at least one integration point with a non-zero weight or gradient.
  if (!def.point_offsets.empty() && def.point_offsets.size() != def.points.size())
    throw std::invalid_argument("body '" + def.name + "': point_offsets must be empty or one per point");
  const auto offset_of = [&def](std::size_t s) { return def.point_offsets.empty() ? Vec3::Zero() : def.point_offsets[s]; };
  std::vector<char> used(local_count, 0);
  std::vector<Neighbour> scratch;
  for (std::size_t s = 0; s < def.points.size(); ++s) {
    def.shape->evaluate(def.points[s].position - offset_of(s), scratch);
    for (const Neighbour& n : scratch)
      if (n.weight != 0.0 || n.gradient.squaredNorm() != 0.0) used[n.frame] = 1;
  }

  Body body;
  body.name = def.name;
  body.geometry = def.geometry;
  body.grid = def.grid;
  body.shape_function = def.shape->name();
  body.shape = def.shape;
  body.law = def.law;
  body.density = def.density;
  body.gauge_stabilization = def.gauge_stabilization;
  body.first_frame = model.frame_count();
  body.local_to_global.assign(local_count, -1);
  if (!def.existing_frames.empty() && static_cast<int>(def.existing_frames.size()) != local_count)
    throw std::invalid_argument("body '" + def.name + "': existing_frames must be empty or one per frame");
  for (int l = 0; l < local_count; ++l) {
    if (!used[l]) continue;
    if (!def.existing_frames.empty() && def.existing_frames[l] >= 0) {
      const int shared = def.existing_frames[l];
      if (shared >= model.frame_count())
        throw std::invalid_argument("body '" + def.name + "': shared frame " + std::to_string(shared) + " does not exist");
      const double tolerance = 1e-9 * std::max(1.0, model.rest_position[shared].norm());
      if ((model.rest_position[shared] - def.frame_positions[l]).norm() > tolerance)
        throw std::invalid_argument("body '" + def.name + "': shared frame " + std::to_string(shared) + " is not at its position");
      body.local_to_global[l] = shared;
      continue;
    }
    body.local_to_global[l] = model.frame_count();
    model.rest_position.push_back(def.frame_positions[l]);
    model.rest_orientation.push_back(def.frame_orientations.empty() ? Quat::Identity()
                                                                    : def.frame_orientations[l].normalized());
    model.frame_body.push_back(static_cast<int>(model.bodies.size()));
  }
  body.frame_count = model.frame_count() - body.first_frame;
  body.characteristic_length = std::max(diagonal_of(def.frame_positions).norm(), 1e-300);

  for (std::size_t s = 0; s < def.points.size(); ++s) {
    const QuadraturePoint& q = def.points[s];
    if (!(q.volume > 0.0)) throw std::invalid_argument("body '" + def.name + "' has a point of non-positive volume");
    append_skinned_point(body.points, q.position, *def.shape, body.local_to_global, model, scratch, offset_of(s));
    body.points.volume.push_back(q.volume);
  }
  if (def.enhanced_strain) {
    std::vector<int> cell(def.points.size());
    for (std::size_t s = 0; s < def.points.size(); ++s) cell[s] = def.points[s].cell;
    body.strain_cells = build_strain_cells(body.points, cell);
  }
  body.surface = def.surface;
  for (const Vec3& p : def.surface.points)
    append_skinned_point(body.surface_skin, p, *def.shape, body.local_to_global, model, scratch);
  model.bodies.push_back(std::move(body));
  compute_frame_inertia(model);
  return static_cast<int>(model.bodies.size()) - 1;
}

int add_fem_body(Model& model, const std::string& name, const Primitive& geometry, FemBody fem) {
  Body body;
  body.name = name;
  body.geometry = geometry;
  body.shape_function = "fem_" + element_kind_name(fem.kind());
  body.law = fem.law;
  body.density = fem.density;
  body.gauge_stabilization = 0.0;
  body.first_frame = model.frame_count();
  const int index = static_cast<int>(model.bodies.size());
  fem.node_frame.clear();
  for (const Vec3& x : fem.mesh.nodes) {
    fem.node_frame.push_back(model.frame_count());
    model.rest_position.push_back(x);
    model.rest_orientation.push_back(Quat::Identity());
    model.frame_body.push_back(index);
  }
  body.frame_count = model.frame_count() - body.first_frame;
  body.characteristic_length = std::max(diagonal_of(fem.mesh.nodes).norm(), 1e-300);
  fem_boundary_surface(fem, body.surface, body.surface_skin);
  body.fem = std::make_shared<const FemBody>(std::move(fem));
  model.bodies.push_back(std::move(body));
  compute_frame_inertia(model);
  return index;
}

SkinningTable skin_points(const Model& model, int b, const std::vector<Vec3>& points) {
  const Body& body = model.bodies.at(b);
  if (body.fem) return fem_skin_points(*body.fem, points);
  if (body.shell) return shell_skin_points(model, b, points);
  SkinningTable t;
  std::vector<Neighbour> scratch;
  for (const Vec3& p : points) append_skinned_point(t, p, *body.shape, body.local_to_global, model, scratch);
  return t;
}

void compute_frame_inertia(Model& model) {
  model.frame_inertia.assign(model.frame_count(), FrameInertia{});
  for (const Body& body : model.bodies) {
    if (body.fem)
      for (std::size_t k = 0; k < body.fem->node_frame.size(); ++k)
        model.frame_inertia[body.fem->node_frame[k]].mass += body.fem->node_mass[k];
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s) {
      const double ms = body.density * t.volume[s];
      // Lumping weights: the shape functions' own when they are all non-negative (trilinear,
      // linear, Shepard, Wendland), else their positive parts renormalised. Moving least
      // squares weights can be negative, and a negative share would give a frame a negative
      // mass: an indefinite mass matrix and unstable dynamics (measured on a tissue block:
      // negative kinetic energy after 7 implicit Euler steps). The total mass is kept.
      double positive = 0.0, total = 0.0;
      for (int e = t.begin(s); e < t.end(s); ++e) {
        positive += std::max(t.weight[e], 0.0);
        total += t.weight[e];
      }
      const bool clamp = positive > total;
      for (int e = t.begin(s); e < t.end(s); ++e) {
        FrameInertia& fi = model.frame_inertia[t.frame[e]];
        const double w = clamp ? std::max(t.weight[e], 0.0) * total / positive : t.weight[e];
        const double m = w * ms;
        const Vec3& l = t.local[e];
        fi.mass += m;
        fi.first_moment += m * l;
        fi.inertia += m * (l.squaredNorm() * Mat3::Identity() - l * l.transpose());
      }
    }
  }
  add_shell_inertia(model, model.frame_inertia);
}

}  // namespace fascia
