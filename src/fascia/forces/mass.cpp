#include "fascia/forces/mass.hpp"

#include "fascia/math/rotation.hpp"
#include "fascia/model/body_stencils.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

void declare_mass_stencils(const Model& model, PatternBuilder& pattern) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const IntegrationTable& t = model.bodies[b].points;
    if (t.size() > 0) pattern.declare({StencilKind::IntegrationPoints, static_cast<int>(b)}, [&] { return point_stencils(t); });
  }
}

std::vector<Mat6> lumped_mass(const Model& model, const FrameRotations& r) {
  std::vector<Mat6> m;
  lumped_mass(model, r, m);
  return m;
}

void lumped_mass(const Model& model, const FrameRotations& r, std::vector<Mat6>& m) {
  m.resize(model.frame_count());
  for (int i = 0; i < model.frame_count(); ++i) {
    const FrameInertia& fi = model.frame_inertia[i];
    const Mat3& R = r.rotation[i];
    const Mat3 b = skew(R * fi.first_moment);
    m[i].topLeftCorner<3, 3>() = fi.mass * Mat3::Identity();
    m[i].topRightCorner<3, 3>() = -b;
    m[i].bottomLeftCorner<3, 3>() = b;
    m[i].bottomRightCorner<3, 3>() = R * fi.inertia * R.transpose();
  }
}

void consistent_mass(const Model& model, const FrameRotations& r, const AssemblyPattern& pattern,
                     BlockSparseMatrix& mass) {
  mass.set_zero();
  std::vector<Eigen::Matrix<double, 3, 6>> J;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const IntegrationTable& t = body.points;
    if (t.size() == 0) continue;
    const StencilBlocks& blocks = pattern.blocks({StencilKind::IntegrationPoints, static_cast<int>(b)});
    for (int s = 0; s < t.size(); ++s) {
      const int first = t.begin(s), n = t.end(s) - first;
      const double ms = body.density * t.volume[s];
      J.resize(n);
      for (int k = 0; k < n; ++k) J[k] = point_jacobian(lever_arm(t, first + k, r), t.weight[first + k]);
      const int* pairs = blocks.of(s);
      for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) mass.block(pairs[k * n + l]).noalias() += ms * J[k].transpose() * J[l];
    }
  }
}

double kinetic_energy(const Model& model, const State& state, const FrameRotations& r,
                      const AssemblyPattern& pattern) {
  VecX Mv;
  if (model.solver.mass_matrix == MassMatrixKind::Consistent) {
    BlockSparseMatrix m = pattern.matrix;
    consistent_mass(model, r, pattern, m);
    m.multiply(state.velocity, Mv);
  } else {
    const std::vector<Mat6> m = lumped_mass(model, r);
    Mv.resize(state.velocity.size());
    for (int i = 0; i < model.frame_count(); ++i)
      Mv.segment<6>(6 * i) = m[i] * state.velocity.segment<6>(6 * i);
  }
  return 0.5 * state.velocity.dot(Mv);
}

}  // namespace fascia
