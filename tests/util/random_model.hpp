#pragma once
/// @file
/// Small models with random neighbour tables, for derivative and invariance tests of the
/// mechanics independently of any shape function.

#include <memory>
#include <random>

#include "fascia/material/constitutive_law.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia::test {

inline Vec3 random_vector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vec3(u(rng), u(rng), u(rng));
}

inline Quat random_rotation(std::mt19937& rng, double max_angle) {
  Vec3 axis = random_vector(rng).normalized();
  std::uniform_real_distribution<double> u(0.0, max_angle);
  return quat_from_rotation_vector(u(rng) * axis);
}

/// A model of `frames` frames (random rest positions and orientations) and `points` integration
/// points, each linked to every frame. With `partition_of_unity`, weights sum to 1 and gradients
/// to 0 (as a real shape function gives); otherwise they are arbitrary.
inline Model random_model(std::mt19937& rng, int frames, int points, bool partition_of_unity,
                          double young = 1000.0, double poisson = 0.3) {
  Model model;
  for (int i = 0; i < frames; ++i) {
    model.rest_position.push_back(random_vector(rng));
    model.rest_orientation.push_back(random_rotation(rng, 3.0));
    model.frame_body.push_back(0);
  }
  Body body;
  body.name = "random";
  body.first_frame = 0;
  body.frame_count = frames;
  body.law = std::make_shared<SaintVenantKirchhoff>(young, poisson);
  body.density = 1000.0;
  std::uniform_real_distribution<double> u(0.1, 1.0);
  IntegrationTable& t = body.points;
  for (int s = 0; s < points; ++s) {
    const Vec3 p = random_vector(rng, 0.5);
    t.rest_position.push_back(p);
    t.volume.push_back(u(rng) * 1e-3);
    double wsum = 0.0;
    Vec3 gsum = Vec3::Zero();
    const int first = t.entry_count();
    for (int i = 0; i < frames; ++i) {
      t.frame.push_back(i);
      t.weight.push_back(u(rng));
      t.gradient.push_back(random_vector(rng));
      t.local.push_back(model.rest_orientation[i].conjugate() * (p - model.rest_position[i]));
      wsum += t.weight.back();
      gsum += t.gradient.back();
    }
    if (partition_of_unity)
      for (int e = first; e < t.entry_count(); ++e) {
        t.weight[e] /= wsum;
        t.gradient[e] -= gsum / frames;
      }
    t.offset.push_back(t.entry_count());
  }
  body.characteristic_length = 2.0;
  model.bodies.push_back(std::move(body));
  compute_frame_inertia(model);
  return model;
}

/// A random deformed state: positions moved by up to `move`, orientations turned by up to
/// `max_angle` radians.
inline State random_state(const Model& model, std::mt19937& rng, double move, double max_angle) {
  State s = make_rest_state(model);
  for (int i = 0; i < s.frame_count(); ++i) {
    s.displacement[i] += random_vector(rng, move);
    s.orientation[i] = (random_rotation(rng, max_angle) * s.orientation[i]).normalized();
  }
  return s;
}

/// The state turned by the increment eps * e_j.
inline State perturbed(const State& s, int j, double eps) {
  State out = s;
  VecX dq = VecX::Zero(6 * s.frame_count());
  dq[j] = eps;
  apply_increment(out, dq);
  return out;
}

}  // namespace fascia::test
