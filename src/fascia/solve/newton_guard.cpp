#include "fascia/solve/newton_guard.hpp"

#include <cmath>
#include <cstdio>

#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[240];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

std::string NewtonGuard::check_residual(double residual) {
  if (!std::isfinite(residual))
    return "the residual is not finite (the loads, masses or time step overflow double precision, "
           "or the motion blew up)";
  if (std::isnan(m_first)) {
    m_first = residual;
    return "";
  }
  if (residual > kGrowthLimit * m_first && m_first > 0.0)
    return format("the residual grew to %.3g, %.3g times its value at the start of the step", residual,
                  residual / m_first);
  m_lowest = std::min(m_lowest, residual);
  if (residual < kProgressFactor * m_best) {
    m_best = residual;
    m_since_best = 0;
  } else if (++m_since_best >= kStallIterations) {
    return format("no progress in %.0f Newton iterations (the residual did not halve; lowest %.3g)", kStallIterations,
                  m_lowest);
  }
  return "";
}

std::string NewtonGuard::check_step_length(double alpha) {
  m_short = alpha <= kShortStep ? m_short + 1 : 0;
  if (m_short >= kShortSteps)
    return format("the line search accepted only steps of at most %.3g of Newton's for %.0f iterations", kShortStep,
                  kShortSteps);
  return "";
}

bool increment_at_roundoff(const Model& model, const State& state, const VecX& dq) {
  double size = model.characteristic_length();
  for (int i = 0; i < state.frame_count(); ++i)
    size = std::max(size, frame_position(model, state, i).cwiseAbs().maxCoeff());
  const double eps = std::numeric_limits<double>::epsilon();
  const double move = kRoundoffIncrementFactor * eps * size, turn = kRoundoffIncrementFactor * eps;
  for (Eigen::Index k = 0; k < dq.size(); ++k) {
    const double limit = (k % 6) < 3 ? move : turn;
    if (!(std::abs(dq[k]) <= limit)) return false;
  }
  return true;
}

}  // namespace fascia
