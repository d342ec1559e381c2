#include "fascia/forces/external_loads.hpp"

#include "fascia/math/rotation.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

namespace {

/// Adds the potential \f$V = -f \cdot (\alpha u + b - \bar b)\f$ of frame i (u its displacement),
/// where \f$b = R \beta\f$ is a body-fixed vector turned with the frame (\f$\bar b\f$ its rest value).
void add_frame_potential(int i, const Vec3& f, double alpha, const Vec3& u, const Vec3& b,
                         const Vec3& b_rest, const ExternalRequest& rq) {
  if (rq.energy) *rq.energy -= f.dot(alpha * u + b - b_rest);
  Vec3 torque_gradient = -b.cross(f);
  if (rq.gradient) {
    rq.gradient->segment<3>(6 * i) -= alpha * f;
    rq.gradient->segment<3>(6 * i + 3) += torque_gradient;
  }
  if (rq.hessian && rq.geometric != GeometricStiffness::Off) {
    Mat3 h = -(0.5 * (b * f.transpose() + f * b.transpose()) - f.dot(b) * Mat3::Identity());
    if (rq.geometric == GeometricStiffness::Full) h -= 0.5 * skew(torque_gradient);
    Mat6 block = Mat6::Zero();
    block.bottomRightCorner<3, 3>() = h;
    rq.hessian->add(i, i, block);
  }
}

void add_gravity(const Model& model, const State& state, const FrameRotations& r,
                 const ExternalRequest& rq) {
  const Vec3 g = rq.load_factor * model.gravity;
  if (g.squaredNorm() == 0.0) return;
  for (int i = 0; i < model.frame_count(); ++i) {
    const FrameInertia& m = model.frame_inertia[i];
    const Vec3 b = r.rotation[i] * m.first_moment;
    const Vec3 b_rest = model.rest_orientation[i] * m.first_moment;
    add_frame_potential(i, g, m.mass, state.displacement[i], b, b_rest, rq);
  }
}

void add_point_forces(const Model& model, const State& state, const FrameRotations& r,
                      const ExternalRequest& rq) {
  for (const PointForce& pf : model.point_forces) {
    const Vec3 f = rq.load_factor * pf.force;
    const SkinningTable& t = pf.point;
    for (int e = t.begin(0); e < t.end(0); ++e) {
      const int i = t.frame[e];
      const double w = t.weight[e];
      const Vec3 b = w * lever_arm(t, e, r);
      const Vec3 b_rest = w * (model.rest_orientation[i] * t.local[e]);
      add_frame_potential(i, f, w, state.displacement[i], b, b_rest, rq);
    }
  }
}

void add_frame_forces(const Model& model, const State& state, const ExternalRequest& rq) {
  for (const FrameForce& ff : model.frame_forces) {
    const Vec3 f = rq.load_factor * ff.force;
    const Vec3& u = state.displacement[ff.frame];
    if (rq.energy) *rq.energy -= f.dot(u);
    if (rq.gradient) rq.gradient->segment<3>(6 * ff.frame) -= f;
  }
}

}  // namespace

void evaluate_external_loads(const Model& model, const State& state, const FrameRotations& rotations,
                             const ExternalRequest& request) {
  add_gravity(model, state, rotations, request);
  add_point_forces(model, state, rotations, request);
  add_frame_forces(model, state, request);
}

double gravity_energy(const Model& model, const State& state, const FrameRotations& rotations) {
  double energy = 0.0;
  ExternalRequest rq;
  rq.energy = &energy;
  add_gravity(model, state, rotations, rq);
  return energy;
}

}  // namespace fascia
