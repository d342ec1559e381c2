/// @file
/// Normalised Wendland C2 shape functions (SPEC section 6):
/// \f$\phi(r) = (1 - r/h)^4 (4 r/h + 1)\f$ for \f$r < h\f$, 0 beyond, with
/// \f$r_i = |P(\bar p - \bar x_i)|\f$ measured in the affine hull of the frames, and
/// \f$w_i = \phi_i / \sum_j \phi_j\f$ over the frames within h. Since
/// \f$\phi'(r) = -20 (r / h^2) (1 - r/h)^3\f$, \f$\nabla \phi_i = -20 (1 - r_i/h)^3 P(\bar p - \bar x_i) / h^2\f$
/// (smooth at r = 0) and \f$\nabla w_i = (\nabla \phi_i - w_i \sum_j \nabla\phi_j) / \sum_j \phi_j\f$.
/// Reproduces constants only: it fails the linear patch test on irregular clouds (SPEC 6b item 2).

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fascia/shape/frame_cloud.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {
namespace {

class WendlandShape final : public ShapeFunction {
 public:
  WendlandShape(const std::vector<Vec3>& frames, double support_radius)
      : cloud_(frames, support_radius), support_(support_radius) {}

  void evaluate(const Vec3& p, std::vector<Neighbour>& out) const override {
    out.clear();
    const Vec3 y = cloud_.coordinates(p);
    std::vector<int> inside;
    cloud_.buckets().within(y, support_, inside);
    double sum = 0.0;
    Vec3 sum_gradient = Vec3::Zero();
    for (int i : inside) {
      const Vec3 dy = y - cloud_.frame_coordinates(i);
      const double s = dy.norm() / support_;
      const double one_minus = 1.0 - s;
      const double phi = one_minus * one_minus * one_minus * one_minus * (4.0 * s + 1.0);
      const Vec3 gradient = (-20.0 * one_minus * one_minus * one_minus / (support_ * support_)) *
                            cloud_.hull().to_world(dy);
      out.push_back({i, phi, gradient});
      sum += phi;
      sum_gradient += gradient;
    }
    if (out.empty() || !(sum > 0.0)) {
      std::ostringstream message;
      message << "wendland: no frame within the support radius h = " << support_ << " of point ("
              << p.x() << ", " << p.y() << ", " << p.z() << "): the support radius is too small";
      throw std::invalid_argument(message.str());
    }
    for (Neighbour& n : out) {
      n.weight /= sum;
      n.gradient = (n.gradient - n.weight * sum_gradient) / sum;
    }
  }

  std::string name() const override { return "wendland"; }

 private:
  FrameCloud cloud_;
  double support_;
};

}  // namespace

std::unique_ptr<ShapeFunction> make_wendland(const std::vector<Vec3>& frames, const RadialOptions& options) {
  if (frames.empty()) throw std::invalid_argument("wendland: no frames");
  if (!(options.support_radius > 0.0) || !std::isfinite(options.support_radius)) {
    throw std::invalid_argument("wendland: the support radius must be positive");
  }
  return std::make_unique<WendlandShape>(frames, options.support_radius);
}

}  // namespace fascia
