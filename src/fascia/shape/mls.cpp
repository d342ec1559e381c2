/// @file
/// Moving least squares shape functions with a linear basis (SPEC section 6b item 2): the
/// linearly consistent correction of the Wendland weights that makes the affine patch test pass
/// on irregular clouds.
///
/// At a rest point p, over the frames i within the support radius h (distances in the affine
/// hull of the whole cloud, as for Shepard and Wendland), with the Wendland C2 weight
/// \f$\phi_i = (1 - r_i/h)^4 (4 r_i/h + 1)\f$ and the linear basis in scaled local coordinates
/// \f$b(p) = [1, z(p)]\f$, \f$z = B^T (p - c) / h\f$ (B, c: the affine hull of the neighbours,
/// dimension m = 3, 2 or 1: a locally flat or straight cloud keeps only its plane or line),
/// \f[ A = \sum_i \phi_i b_i b_i^T, \qquad w_i = \phi_i\, b^T A^{-1} b_i = \phi_i\, c^T b_i,
///     \quad c = A^{-1} b . \f]
/// Then \f$\sum_i w_i b_i = b\f$: \f$\sum_i w_i = 1\f$ and \f$\sum_i w_i \bar x_i = p\f$ in the hull.
/// Gradient, from \f$\partial A^{-1} = -A^{-1} \partial A\, A^{-1}\f$, per world direction k:
/// \f[ \partial_k c = A^{-1} \big(\partial_k b - \textstyle\sum_j \partial_k\phi_j\, b_j (b_j^T c)\big),
///     \qquad \partial_k w_i = \partial_k\phi_i\, (c^T b_i) + \phi_i\, (\partial_k c)^T b_i , \f]
/// with \f$\partial_k b = [0, B^T e_k / h]\f$ and
/// \f$\nabla\phi_i = -20 (1 - r_i/h)^3 P(p - \bar x_i)/h^2\f$. Hence \f$\sum_i \nabla w_i = 0\f$ and
/// \f$\sum_i \bar x_i \nabla w_i^T = B B^T\f$ (the identity in the hull) to round-off.
///
/// Conditioning: if the reciprocal condition number of A (eigenvalue ratio) is below
/// kMlsMinReciprocalCondition, or the neighbours span fewer dimensions than needed (fewer than
/// m + 1 frames, or locally of lower dimension than the cloud while not flat within
/// kMlsFlatTolerance), the radius grows for that point by kMlsRadiusGrowth, at most
/// kMlsMaxGrowths times; then evaluate throws naming the point. Never NaN.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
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

/// Relative deviation (smallest / largest principal deviation of the neighbours) below which a
/// neighbourhood counts as flat (plane) or straight (line): its basis drops that direction.
constexpr double kMlsFlatTolerance = 1e-3;
/// Smallest accepted \f$\lambda_{min}/\lambda_{max}\f$ of the moment matrix A (scaled coordinates).
constexpr double kMlsMinReciprocalCondition = 1e-8;
constexpr double kMlsRadiusGrowth = 1.25;
constexpr int kMlsMaxGrowths = 8;

class MlsShape final : public ShapeFunction {
 public:
  MlsShape(const std::vector<Vec3>& frames, double support_radius)
      : cloud_(frames, support_radius), support_(support_radius) {}

  void evaluate(const Vec3& p, std::vector<Neighbour>& out) const override {
    const Vec3 y = cloud_.coordinates(p);
    double h = support_;
    std::vector<int> inside;
    for (int growth = 0; growth <= kMlsMaxGrowths; ++growth, h *= kMlsRadiusGrowth) {
      cloud_.buckets().within(y, h, inside);
      if (try_evaluate(y, h, inside, out)) return;
    }
    std::ostringstream message;
    message << "mls: point (" << p.x() << ", " << p.y() << ", " << p.z() << ") has too few or degenerate neighbour frames ("
            << inside.size() << " within the grown radius " << h / kMlsRadiusGrowth << ", support radius " << support_
            << "): the moment matrix stays singular; use a larger support_radius or more frames";
    throw std::invalid_argument(message.str());
  }

  std::string name() const override { return "mls"; }

 private:
  /// Fills `out` and returns true if the neighbours `inside` of hull point y (radius h) give a
  /// well-conditioned moment matrix.
  bool try_evaluate(const Vec3& y, double h, const std::vector<int>& inside, std::vector<Neighbour>& out) const {
    out.clear();
    const int global_dim = cloud_.hull().dimension;
    if (inside.empty()) return false;
    std::vector<Vec3> local_points;
    for (int i : inside) local_points.push_back(cloud_.frame_coordinates(i));
    const AffineHull local = affine_hull(local_points, kMlsFlatTolerance);
    const int m = local.dimension;
    if (global_dim > 0 && m == 0) return false;
    if (static_cast<int>(inside.size()) < m + 1) return false;

    // Scaled local coordinates, weights and their gradients (world).
    const int n = static_cast<int>(inside.size());
    const MatX to_local = local.basis.leftCols(m).transpose() / h;  // m x 3, hull coordinates -> z
    const Mat3 hull_to_world = cloud_.hull().basis;                 // dy -> world
    // dz/dp (m x 3): z = to_local (y - c), y = Bg^T (p - o).
    const MatX dz = to_local * hull_to_world.transpose();
    const VecX b = basis_of(to_local * (y - local.origin));
    MatX a = MatX::Zero(m + 1, m + 1);
    std::vector<VecX> bi(static_cast<size_t>(n));
    std::vector<double> phi(static_cast<size_t>(n));
    std::vector<Vec3> grad_phi(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      const Vec3 d = y - cloud_.frame_coordinates(inside[static_cast<size_t>(k)]);
      const double s = d.norm() / h, t = 1.0 - s;
      phi[static_cast<size_t>(k)] = t * t * t * t * (4.0 * s + 1.0);
      grad_phi[static_cast<size_t>(k)] = (-20.0 * t * t * t / (h * h)) * cloud_.hull().to_world(d);
      bi[static_cast<size_t>(k)] = basis_of(to_local * (cloud_.frame_coordinates(inside[static_cast<size_t>(k)]) - local.origin));
      a += phi[static_cast<size_t>(k)] * bi[static_cast<size_t>(k)] * bi[static_cast<size_t>(k)].transpose();
    }
    const Eigen::SelfAdjointEigenSolver<MatX> eigen(a, Eigen::EigenvaluesOnly);
    const VecX lambda = eigen.eigenvalues();
    if (!(lambda[0] > kMlsMinReciprocalCondition * lambda[m])) return false;

    const Eigen::LDLT<MatX> solve(a);
    const VecX c = solve.solve(b);
    std::vector<double> t(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) t[static_cast<size_t>(k)] = bi[static_cast<size_t>(k)].dot(c);
    // dc_k = A^{-1} (db_k - sum_j dphi_j,k t_j b_j), one column per world direction.
    MatX rhs = MatX::Zero(m + 1, 3);
    rhs.bottomRows(m) = dz;
    for (int k = 0; k < n; ++k)
      rhs -= bi[static_cast<size_t>(k)] * (t[static_cast<size_t>(k)] * grad_phi[static_cast<size_t>(k)].transpose());
    const MatX dc = solve.solve(rhs);
    for (int k = 0; k < n; ++k) {
      const size_t ks = static_cast<size_t>(k);
      const Vec3 gradient = grad_phi[ks] * t[ks] + phi[ks] * (dc.transpose() * bi[ks]);
      out.push_back({inside[ks], phi[ks] * t[ks], gradient});
    }
    for (const Neighbour& nb : out)
      if (!std::isfinite(nb.weight) || !nb.gradient.allFinite()) return false;
    return true;
  }

  static VecX basis_of(const VecX& z) {
    VecX b(z.size() + 1);
    b[0] = 1.0;
    b.tail(z.size()) = z;
    return b;
  }

  FrameCloud cloud_;
  double support_;
};

}  // namespace

std::unique_ptr<ShapeFunction> make_mls(const std::vector<Vec3>& frames, const RadialOptions& options) {
  if (frames.empty()) throw std::invalid_argument("mls: no frames");
  if (!(options.support_radius > 0.0) || !std::isfinite(options.support_radius))
    throw std::invalid_argument("mls: the support radius must be positive");
  return std::make_unique<MlsShape>(frames, options.support_radius);
}

}  // namespace fascia
