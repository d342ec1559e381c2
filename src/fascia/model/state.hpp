#pragma once
/// @file
/// State: the small, copyable part that changes while simulating (MuJoCo's mjData state):
/// frame positions and orientations, generalised velocities, time and step count.

#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

struct Model;

struct State {
  /// \f$u_i = x_i - \bar x_i\f$: displacements are stored rather than positions so that a stiff
  /// body far from the origin keeps the precision of its small motions.
  std::vector<Vec3> displacement;
  std::vector<Quat> orientation;  ///< \f$R_i\f$, unit quaternions
  VecX velocity;                  ///< 6 per frame: linear velocity, world angular velocity
  double time = 0.0;
  int step = 0;

  int frame_count() const { return static_cast<int>(displacement.size()); }
  /// Flat vector (3 displacement, 4 quaternion w x y z, 6 velocity per frame, then time) for
  /// checkpoints and benchmarks.
  VecX get_flat() const;
  /// Inverse of get_flat. Throws std::invalid_argument on a size mismatch.
  void set_flat(const VecX& flat);
};

/// \f$x_i = \bar x_i + u_i\f$.
Vec3 frame_position(const Model& model, const State& state, int frame);

/// The rest state of a model: rest frames, zero velocity, time 0.
State make_rest_state(const Model& model);

/// q <- q (+) dq: positions translated, orientations turned by exp([dtheta]x) on the left.
void apply_increment(State& state, const VecX& dq, double scale = 1.0);

}  // namespace fascia
