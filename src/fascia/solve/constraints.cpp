#include "fascia/solve/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fascia/math/rotation.hpp"
#include "fascia/material/constitutive_law.hpp"

namespace fascia {

std::vector<char> prescribed_mask(const Model& model) {
  std::vector<char> mask(model.dof_count(), 0);
  for (const Constraint& c : model.constraints)
    for (std::size_t k = 0; k < c.frames.size(); ++k)
      for (int d = 0; d < 6; ++d)
        if (c.holds(k, d)) mask[6 * c.frames[k] + d] = 1;
  return mask;
}

namespace {

void apply_one(const Model& model, const Constraint& c, double t, State& state) {
  const Quat Q = quat_from_rotation_vector(t * c.angle * c.axis);
  for (std::size_t k = 0; k < c.frames.size(); ++k) {
    const int i = c.frames[k];
    const bool all_rotations = c.holds(k, 3) && c.holds(k, 4) && c.holds(k, 5);
    const Vec3& x_rest = model.rest_position[i];
    Vec3 u = Vec3::Zero();
    Quat R = model.rest_orientation[i];
    if (c.kind == ConstraintKind::Translate) u = t * c.translation;
    if (c.kind == ConstraintKind::Rotate) {
      u = (Q * (x_rest - c.center) - (x_rest - c.center));
      R = Q * model.rest_orientation[i];
    }
    for (int d = 0; d < 3; ++d)
      if (c.dofs[d]) state.displacement[i][d] = u[d];
    if (all_rotations) state.orientation[i] = R.normalized();
  }
}

}  // namespace

void apply_prescribed(const Model& model, const std::vector<double>& ramp, State& state) {
  for (std::size_t c = 0; c < model.constraints.size(); ++c) apply_one(model, model.constraints[c], ramp[c], state);
}

std::vector<double> static_ramp(const Model& model, double t) {
  return std::vector<double>(model.constraints.size(), t);
}

std::vector<double> dynamic_ramp(const Model& model, double time, double total_time) {
  std::vector<double> ramp;
  dynamic_ramp(model, time, total_time, ramp);
  return ramp;
}

void dynamic_ramp(const Model& model, double time, double total_time, std::vector<double>& ramp) {
  ramp.clear();
  for (const Constraint& c : model.constraints) {
    const double duration = c.duration > 0.0 ? c.duration : total_time;
    ramp.push_back(duration > 0.0 ? std::clamp(time / duration, 0.0, 1.0) : 1.0);
  }
}

void zero_prescribed(const std::vector<char>& mask, VecX& v) {
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) v[static_cast<Eigen::Index>(k)] = 0.0;
}

double generalized_norm(const VecX& f, double length) {
  // Scaled by the largest entry, so that the sum of squares cannot overflow: the norm is finite
  // for finite entries, and infinite or NaN only when an entry is.
  const auto entry = [&](Eigen::Index k) { return (k % 6) < 3 ? f[k] : f[k] / length; };
  double scale = 0.0;
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const double a = std::abs(entry(k));
    if (!std::isfinite(a)) return a;
    scale = std::max(scale, a);
  }
  if (scale == 0.0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const double v = entry(k) / scale;
    sum += v * v;
  }
  return scale * std::sqrt(sum);
}

double roundoff_floor(const VecX& magnitude, double length) {
  return kRoundoffFloorFactor * std::numeric_limits<double>::epsilon() * generalized_norm(magnitude, length);
}

double position_roundoff_force(const Model& model) {
  double sum = 0.0;
  for (const Body& b : model.bodies) {
    if (!b.law || !(b.characteristic_length > 0.0)) continue;
    const double f = std::numeric_limits<double>::epsilon() * p_wave_modulus(*b.law) * volume_of(b) / b.characteristic_length;
    if (std::isfinite(f)) sum += f;
  }
  return sum;
}

std::vector<Reaction> constraint_reactions(const Model& model, const State& state, const VecX& support) {
  // A DOF held by several constraints reports its support once, in the last of them: the one
  // whose prescribed value apply_prescribed leaves in the state.
  std::vector<int> owner(model.dof_count(), -1);
  for (std::size_t n = 0; n < model.constraints.size(); ++n) {
    const Constraint& c = model.constraints[n];
    for (std::size_t k = 0; k < c.frames.size(); ++k)
      for (int d = 0; d < 6; ++d)
        if (c.holds(k, d)) owner[6 * c.frames[k] + d] = static_cast<int>(n);
  }
  std::vector<Reaction> out;
  for (std::size_t n = 0; n < model.constraints.size(); ++n) {
    const Constraint& c = model.constraints[n];
    const auto reports = [&](std::size_t k, int d) { return owner[6 * c.frames[k] + d] == static_cast<int>(n); };
    Reaction r;
    r.frames = static_cast<int>(c.frames.size());
    Vec3 centroid = Vec3::Zero();
    for (int i : c.frames) centroid += frame_position(model, state, i);
    if (!c.frames.empty()) centroid /= static_cast<double>(c.frames.size());
    for (std::size_t k = 0; k < c.frames.size(); ++k) {
      const int i = c.frames[k];
      Vec3 f = Vec3::Zero(), m = Vec3::Zero();
      for (int d = 0; d < 3; ++d) {
        if (reports(k, d)) f[d] = support[6 * i + d];
        if (reports(k, 3 + d)) m[d] = support[6 * i + 3 + d];
      }
      r.force += f;
      r.torque += (frame_position(model, state, i) - centroid).cross(f) + m;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace fascia
