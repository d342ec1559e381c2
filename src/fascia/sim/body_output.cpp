#include "fascia/sim/body_output.hpp"

#include "fascia/forces/fem_forces.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/math/rotation.hpp"

#include <vector>

namespace fascia {

namespace {

void push(PointArray& a, const Vec3& v) { a.values.insert(a.values.end(), {v.x(), v.y(), v.z()}); }

void push_row_major(PointArray& a, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.values.push_back(m(r, c));
}

}  // namespace

double cauchy_von_mises(const Mat3& F, const Mat3& S) {
  const double J = F.determinant();
  if (!(std::abs(J) > 0.0)) return von_mises(F * S * F.transpose());
  return von_mises(F * S * F.transpose() / J);
}

namespace {

/// FEM bodies: the stress is constant per element (its centre's), so a surface node gets the
/// volume-weighted mean of the von Mises stress of the elements around it. Indexed by frame.
std::vector<double> fem_von_mises_per_frame(const Model& model, int b, const State& state) {
  const FemBody& fem = *model.bodies[b].fem;
  const std::vector<FemElementStress> stresses = fem_element_stresses(model, b, state);
  std::vector<double> weighted(static_cast<std::size_t>(model.frame_count()), 0.0);
  std::vector<double> volume(weighted.size(), 0.0);
  for (std::size_t e = 0; e < stresses.size(); ++e) {
    const double v = fem.elements[e].volume;
    const double value = cauchy_von_mises(stresses[e].F, stresses[e].stress);
    const int* nodes = fem.mesh.element(static_cast<int>(e));
    for (int a = 0; a < fem.nodes_per_element(); ++a) {
      const auto frame = static_cast<std::size_t>(fem.node_frame[nodes[a]]);
      weighted[frame] += v * value;
      volume[frame] += v;
    }
  }
  for (std::size_t i = 0; i < weighted.size(); ++i)
    if (volume[i] > 0.0) weighted[i] /= volume[i];
  return weighted;
}

}  // namespace

VtuData surface_output(const Model& model, int b, const State& state, const FrameRotations& r) {
  const Body& body = model.bodies[b];
  const SkinningTable& t = body.surface_skin;
  VtuData out;
  out.cells = body.surface.cells;
  out.vtk_cell_type = body.surface.vtk_cell_type;
  PointArray displacement{"displacement", 3, {}}, vm{"von_mises", 1, {}};
  // A shell's surface is its mid-surface, skinned by its nodes alone: no strain there to give a
  // stress (its membrane and bending stresses are the elements'), so no von Mises array rather
  // than a false zero.
  const bool has_stress = !body.shell;
  const std::vector<double> fem_von_mises = body.fem ? fem_von_mises_per_frame(model, b, state) : std::vector<double>{};
  for (int s = 0; s < t.size(); ++s) {
    out.points.push_back(skinned_position(t, s, state, r));
    push(displacement, skinned_displacement(t, s, r));
    if (!has_stress) continue;
    if (body.fem) {
      // An FEM surface vertex is one node, skinned by its frame alone.
      vm.values.push_back(fem_von_mises[static_cast<std::size_t>(t.frame[t.begin(s)])]);
      continue;
    }
    const Mat3 H = displacement_gradient(t, s, r);
    const Mat3 F = Mat3::Identity() + H;
    const Mat3 E = green_strain(H);
    vm.values.push_back(cauchy_von_mises(F, body.law->stress(E)));
  }
  out.point_data = {displacement};
  if (has_stress) out.point_data.push_back(vm);
  return out;
}

VtuData frames_output(const Model& model, int b, const State& state, const FrameRotations& r) {
  const Body& body = model.bodies[b];
  VtuData out;
  PointArray displacement{"displacement", 3, {}}, rotation{"rotation_vector", 3, {}};
  PointArray ax{"axis_x", 3, {}}, ay{"axis_y", 3, {}}, az{"axis_z", 3, {}};
  for (int i = body.first_frame; i < body.first_frame + body.frame_count; ++i) {
    out.points.push_back(frame_position(model, state, i));
    push(displacement, state.displacement[i]);
    push(rotation, rotation_vector_from_quat(state.orientation[i] * model.rest_orientation[i].conjugate()));
    push(ax, r.rotation[i].col(0));
    push(ay, r.rotation[i].col(1));
    push(az, r.rotation[i].col(2));
  }
  out.cells = vertex_cells(body.frame_count);
  out.vtk_cell_type = 1;
  out.point_data = {displacement, rotation, ax, ay, az};
  return out;
}

namespace {

/// FEM bodies: one point per element at its deformed centre (strain and stress there).
VtuData element_centres_output(const Model& model, int b, const State& state) {
  const Body& body = model.bodies[b];
  VtuData out;
  PointArray strain{"green_strain", 9, {}}, stress{"pk2_stress", 9, {}}, vm{"von_mises", 1, {}},
      volume{"volume", 1, {}}, displacement{"displacement", 3, {}};
  const std::vector<FemElementStress> stresses = fem_element_stresses(model, b, state);
  for (std::size_t e = 0; e < stresses.size(); ++e) {
    const FemElementStress& s = stresses[e];
    Vec3 rest_centre = Vec3::Zero();
    const std::array<double, kMaxElementNodes> N = shape_values(body.fem->kind(), element_centre(body.fem->kind()));
    for (int a = 0; a < body.fem->nodes_per_element(); ++a)
      rest_centre += N[a] * body.fem->mesh.nodes[body.fem->mesh.element(static_cast<int>(e))[a]];
    out.points.push_back(s.centre);
    push(displacement, s.centre - rest_centre);
    push_row_major(strain, s.strain);
    push_row_major(stress, s.stress);
    vm.values.push_back(cauchy_von_mises(s.F, s.stress));
    volume.values.push_back(body.fem->elements[e].volume);
  }
  out.cells = vertex_cells(static_cast<int>(stresses.size()));
  out.vtk_cell_type = 1;
  out.point_data = {displacement, strain, stress, vm, volume};
  return out;
}

}  // namespace

VtuData points_output(const Model& model, int b, const State& state, const FrameRotations& r) {
  const Body& body = model.bodies[b];
  if (body.fem) return element_centres_output(model, b, state);
  const IntegrationTable& t = body.points;
  VtuData out;
  PointArray strain{"green_strain", 9, {}}, stress{"pk2_stress", 9, {}}, vm{"von_mises", 1, {}},
      volume{"volume", 1, {}}, displacement{"displacement", 3, {}};
  for (int s = 0; s < t.size(); ++s) {
    out.points.push_back(skinned_position(t, s, state, r));
    push(displacement, skinned_displacement(t, s, r));
    const Mat3 H = displacement_gradient(t, s, r);
    const Mat3 F = Mat3::Identity() + H;
    const Mat3 E = green_strain(H);
    const Mat3 S = body.law->stress(E);
    push_row_major(strain, E);
    push_row_major(stress, S);
    vm.values.push_back(cauchy_von_mises(F, S));
    volume.values.push_back(t.volume[s]);
  }
  out.cells = vertex_cells(t.size());
  out.vtk_cell_type = 1;
  out.point_data = {displacement, strain, stress, vm, volume};
  return out;
}

}  // namespace fascia
