#pragma once
/// @file
/// When to give up a Newton iteration, so that a diverging solve fails in seconds instead of
/// spending its whole iteration budget: a non-finite residual, a residual that grows far above
/// its start, no progress over many iterations, or line-search steps that have collapsed. And
/// when a Newton correction is at the round-off level of the positions: the iterate cannot be
/// improved in double precision whatever the model (shells, frames, FEM), so it is converged.

#include <limits>
#include <string>

#include "fascia/math/types.hpp"

namespace fascia {

struct State;
struct Model;

class NewtonGuard {
 public:
  /// Iterations without the best residual (of the iterates after the first, since the first
  /// Newton step of a load increment often overshoots) falling by kProgressFactor before
  /// giving up.
  static constexpr int kStallIterations = 12;
  static constexpr double kProgressFactor = 0.5;
  /// A residual this many times the step's first one means the iteration runs away.
  static constexpr double kGrowthLimit = 1e8;
  /// Consecutive accepted line-search steps at most kShortStep long before giving up.
  static constexpr int kShortSteps = 6;
  static constexpr double kShortStep = 1.0 / 4096.0;

  /// Records the residual of a new iterate. Returns "" while the iteration may go on, else the
  /// reason to stop it.
  std::string check_residual(double residual);
  /// Records the length of an accepted line-search step; "" or the reason to stop.
  std::string check_step_length(double alpha);
  /// True once an iterate has gone below the first residual.
  bool made_progress() const { return m_lowest < m_first; }

 private:
  double m_first = std::numeric_limits<double>::quiet_NaN();
  double m_best = std::numeric_limits<double>::infinity();
  double m_lowest = std::numeric_limits<double>::infinity();
  int m_since_best = 0;
  int m_short = 0;
};

/// Largest multiple of machine epsilon times the positions' size that a Newton correction may
/// have and still count as round-off.
inline constexpr double kRoundoffIncrementFactor = 1e3;

/// True when the correction `dq` (6 per frame) moves no frame by more than
/// kRoundoffIncrementFactor * eps * (largest frame coordinate + length) and turns none by more
/// than kRoundoffIncrementFactor * eps: applying it changes the state only in its last digits.
bool increment_at_roundoff(const Model& model, const State& state, const VecX& dq);

}  // namespace fascia
