#pragma once
/// @file
/// State: the small, copyable part that changes while simulating (MuJoCo's mjData state):
/// frame positions and orientations, generalised velocities, time and step count.

#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

struct Model;

struct State {
  std::vector<Vec3> position;     ///< \f$x_i\f$
  std::vector<Quat> orientation;  ///< \f$R_i\f$, unit quaternions
  VecX velocity;                  ///< 6 per frame: linear velocity, world angular velocity
  double time = 0.0;
  int step = 0;

  int frame_count() const { return static_cast<int>(position.size()); }
  /// Flat vector (3 position, 4 quaternion w x y z, 6 velocity per frame, then time) for
  /// checkpoints and benchmarks.
  VecX get_flat() const;
  /// Inverse of get_flat. Throws std::invalid_argument on a size mismatch.
  void set_flat(const VecX& flat);
};

/// The rest state of a model: rest frames, zero velocity, time 0.
State make_rest_state(const Model& model);

/// q <- q (+) dq: positions translated, orientations turned by exp([dtheta]x) on the left.
void apply_increment(State& state, const VecX& dq, double scale = 1.0);

}  // namespace fascia
