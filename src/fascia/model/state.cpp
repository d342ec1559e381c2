#include "fascia/model/state.hpp"

#include <stdexcept>

#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

namespace {
constexpr int kFlatPerFrame = 3 + 4 + kFrameDofs;
}

VecX State::get_flat() const {
  const int n = frame_count();
  VecX flat(n * kFlatPerFrame + 1);
  for (int i = 0; i < n; ++i) {
    auto f = flat.segment(i * kFlatPerFrame, kFlatPerFrame);
    f.head<3>() = displacement[i];
    f.segment<4>(3) << orientation[i].w(), orientation[i].x(), orientation[i].y(), orientation[i].z();
    f.tail<kFrameDofs>() = velocity.segment<kFrameDofs>(kFrameDofs * i);
  }
  flat[n * kFlatPerFrame] = time;
  return flat;
}

void State::set_flat(const VecX& flat) {
  if (flat.size() < 1 || (flat.size() - 1) % kFlatPerFrame != 0)
    throw std::invalid_argument("State::set_flat: vector size does not match a state");
  const int n = static_cast<int>((flat.size() - 1) / kFlatPerFrame);
  displacement.resize(n);
  orientation.resize(n);
  velocity.resize(kFrameDofs * n);
  for (int i = 0; i < n; ++i) {
    const auto f = flat.segment(i * kFlatPerFrame, kFlatPerFrame);
    displacement[i] = f.head<3>();
    orientation[i] = Quat(f[3], f[4], f[5], f[6]).normalized();
    velocity.segment<kFrameDofs>(kFrameDofs * i) = f.tail<kFrameDofs>();
  }
  time = flat[n * kFlatPerFrame];
}

Vec3 frame_position(const Model& model, const State& state, int frame) {
  return model.rest_position[frame] + state.displacement[frame];
}

State make_rest_state(const Model& model) {
  State s;
  s.displacement.assign(model.frame_count(), Vec3::Zero());
  s.orientation = model.rest_orientation;
  s.velocity = VecX::Zero(model.dof_count());
  return s;
}

void apply_increment(State& state, const VecX& dq, double scale) {
  for (int i = 0; i < state.frame_count(); ++i) {
    state.displacement[i] += scale * dq.segment<3>(kFrameDofs * i);
    state.orientation[i] =
        apply_rotation_increment(state.orientation[i], scale * dq.segment<3>(kFrameDofs * i + 3));
  }
}

}  // namespace fascia
