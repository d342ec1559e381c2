/// @file
/// Shepard (inverse distance) shape functions on the k nearest frames (SPEC section 6):
/// \f$w_i = d_i^{-p} / \sum_j d_j^{-p}\f$, with \f$d_i = |P (\bar p - \bar x_i)|\f$ measured in the
/// affine hull of the frames (P its projector). With \f$g_i = \nabla \log d_i^{-p} =
/// -p\, P(\bar p - \bar x_i) / d_i^2\f$ the gradient is \f$\nabla w_i = w_i (g_i - \sum_j w_j g_j)\f$,
/// which lies in the hull and sums to zero. Shepard reproduces constants only: on irregular
/// clouds it fails the linear patch test (SPEC 6b item 2).

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fascia/shape/frame_cloud.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {
namespace {

/// A point closer to a frame than this fraction of the typical spacing coincides with it: the
/// frame takes weight 1 and gradient 0 (d^-p is singular there; 1e-12 is round-off level for
/// positions of order the spacing, so no genuine neighbour is mistaken for a coincidence).
constexpr double kCoincidenceFraction = 1e-12;

class ShepardShape final : public ShapeFunction {
 public:
  ShepardShape(const std::vector<Vec3>& frames, const RadialOptions& options)
      : cloud_(frames, 0.0),
        neighbours_(std::min(options.neighbours, static_cast<int>(frames.size()))),
        exponent_(options.exponent) {}

  void evaluate(const Vec3& p, std::vector<Neighbour>& out) const override {
    out.clear();
    const Vec3 y = cloud_.coordinates(p);
    std::vector<int> nearest;
    cloud_.buckets().nearest(y, neighbours_, nearest);
    const double coincidence = kCoincidenceFraction * cloud_.spacing();
    // Ratios (d_min / d_i)^p in (0, 1]: the weights without overflow for any exponent.
    const double d_min = (y - cloud_.frame_coordinates(nearest.front())).norm();
    if (d_min < coincidence) {
      out.push_back({nearest.front(), 1.0, Vec3::Zero()});
      return;
    }
    double sum = 0.0;
    Vec3 mean_log_gradient = Vec3::Zero();
    for (int i : nearest) {
      const Vec3 dy = y - cloud_.frame_coordinates(i);
      const double d2 = dy.squaredNorm();
      const double ratio = std::pow(d_min / std::sqrt(d2), exponent_);
      const Vec3 log_gradient = (-exponent_ / d2) * cloud_.hull().to_world(dy);
      out.push_back({i, ratio, log_gradient});
      sum += ratio;
    }
    for (Neighbour& n : out) {
      n.weight /= sum;
      mean_log_gradient += n.weight * n.gradient;
    }
    for (Neighbour& n : out) n.gradient = n.weight * (n.gradient - mean_log_gradient);
  }

  std::string name() const override { return "shepard"; }

 private:
  FrameCloud cloud_;
  int neighbours_;
  double exponent_;
};

void validate(const std::vector<Vec3>& frames, const RadialOptions& options) {
  if (frames.empty()) throw std::invalid_argument("shepard: no frames");
  if (options.neighbours < 1) throw std::invalid_argument("shepard: the number of neighbours must be >= 1");
  if (!(options.exponent > 0.0) || !std::isfinite(options.exponent)) {
    throw std::invalid_argument("shepard: the inverse-distance exponent must be positive");
  }
}

}  // namespace

std::unique_ptr<ShapeFunction> make_shepard(const std::vector<Vec3>& frames, const RadialOptions& options) {
  validate(frames, options);
  return std::make_unique<ShepardShape>(frames, options);
}

}  // namespace fascia
