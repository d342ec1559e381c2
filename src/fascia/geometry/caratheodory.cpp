#include "fascia/geometry/caratheodory.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fascia {
namespace {

/// Largest drift of the moments, relative to the largest moment, that the compression accepts.
constexpr double kMomentTolerance = 1e-12;

/// A null vector of the columns `support` of the basis (more columns than rows), unit length.
Eigen::VectorXd null_vector(const MatX& basis, const std::vector<int>& support) {
  MatX columns(basis.rows(), static_cast<Eigen::Index>(support.size()));
  for (std::size_t c = 0; c < support.size(); ++c) columns.col(static_cast<Eigen::Index>(c)) = basis.col(support[c]);
  const Eigen::FullPivLU<MatX> lu(columns);
  Eigen::VectorXd z = lu.kernel().col(0);
  return z / z.norm();
}

/// Removes one point of `support` (M + 1 points) by moving the weights along a null vector.
void eliminate_one(const MatX& basis, std::vector<int>& support, std::vector<double>& w) {
  Eigen::VectorXd z = null_vector(basis, support);
  if (z.maxCoeff() <= 0.0) z = -z;
  double step = INFINITY;
  std::size_t leaving = 0;
  for (std::size_t c = 0; c < support.size(); ++c)
    if (z[static_cast<Eigen::Index>(c)] > 0.0) {
      const double t = w[support[c]] / z[static_cast<Eigen::Index>(c)];
      if (t < step) {
        step = t;
        leaving = c;
      }
    }
  for (std::size_t c = 0; c < support.size(); ++c)
    w[support[c]] = std::max(0.0, w[support[c]] - step * z[static_cast<Eigen::Index>(c)]);
  w[support[leaving]] = 0.0;
}

}  // namespace

std::vector<double> caratheodory_compress(const MatX& basis, const std::vector<double>& weights) {
  if (static_cast<Eigen::Index>(weights.size()) != basis.cols())
    throw std::invalid_argument("caratheodory_compress: one weight per point is needed");
  const Eigen::Index rows = basis.rows();
  std::vector<double> w = weights;
  std::vector<int> active;
  for (std::size_t j = 0; j < w.size(); ++j)
    if (w[j] > 0.0) active.push_back(static_cast<int>(j));
  while (static_cast<Eigen::Index>(active.size()) > rows) {
    std::vector<int> support(active.begin(), active.begin() + rows + 1);
    eliminate_one(basis, support, w);
    active.erase(std::remove_if(active.begin(), active.end(), [&w](int j) { return !(w[j] > 0.0); }), active.end());
  }
  const Eigen::Map<const Eigen::VectorXd> before(weights.data(), static_cast<Eigen::Index>(weights.size()));
  const Eigen::Map<const Eigen::VectorXd> after(w.data(), static_cast<Eigen::Index>(w.size()));
  const Eigen::VectorXd expected = basis * before;
  const double scale = std::max(expected.cwiseAbs().maxCoeff(), 1e-300);
  if ((basis * after - expected).cwiseAbs().maxCoeff() > kMomentTolerance * scale) return weights;
  return w;
}

}  // namespace fascia
