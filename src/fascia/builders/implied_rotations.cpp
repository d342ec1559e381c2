#include "fascia/builders/implied_rotations.hpp"

#include <Eigen/Eigenvalues>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace fascia {

namespace {

/// Union-find over the constrained frames (positions in `frames`).
struct Groups {
  std::vector<int> parent;
  explicit Groups(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int& parent_of(int k) { return parent[static_cast<std::size_t>(k)]; }
  int root(int k) {
    while (parent_of(k) != k) k = parent_of(k) = parent_of(parent_of(k));  // path halving
    return k;
  }
  void join(int a, int b) { parent_of(root(a)) = root(b); }
};

/// Joins the constrained frames that appear together in an integration point's stencil.
void join_through_points(const SkinningTable& points, const std::unordered_map<int, int>& position, Groups& groups) {
  for (int s = 0; s < points.size(); ++s) {
    int first = -1;
    for (int e = points.begin(s); e < points.end(s); ++e) {
      const auto it = position.find(points.frame[e]);
      if (it == position.end()) continue;
      if (first < 0)
        first = it->second;
      else
        groups.join(first, it->second);
    }
  }
}

/// An orthonormal basis of the span of `vectors` (eigenvectors of their scatter whose
/// eigenvalues exceed 1e-12 of the largest).
std::vector<Vec3> span_basis(const std::vector<Vec3>& vectors) {
  Mat3 scatter = Mat3::Zero();
  for (const Vec3& v : vectors) scatter += v * v.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
  const double largest = eigen.eigenvalues().maxCoeff();
  std::vector<Vec3> basis;
  if (!(largest > 0.0)) return basis;
  for (int k = 0; k < 3; ++k)
    if (eigen.eigenvalues()[k] > 1e-12 * largest) basis.push_back(eigen.eigenvectors().col(k));
  return basis;
}

/// Sets `axes` to the coordinate axes that span `basis`'s subspace; false when no set of axes
/// spans it.
bool axes_of(const std::vector<Vec3>& basis, std::array<bool, 3>& axes) {
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    double projection = 0.0;  // |P e_k|^2
    for (const Vec3& b : basis) projection += b[k] * b[k];
    if (projection > 1.0 - 1e-9) {
      axes[static_cast<std::size_t>(k)] = true;
      ++count;
    } else if (projection > 1e-9) {
      return false;
    }
  }
  return count == static_cast<int>(basis.size());
}

std::string describe(const Vec3& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

}  // namespace

std::vector<std::array<bool, 3>> implied_rotation_holds(const Model& model, int body, const std::vector<int>& frames,
                                                        const std::array<bool, 3>& translations) {
  const int n = static_cast<int>(frames.size());
  std::vector<std::array<bool, 3>> holds(static_cast<std::size_t>(n), {false, false, false});
  std::unordered_map<int, int> position;
  for (int k = 0; k < n; ++k) position.emplace(frames[static_cast<std::size_t>(k)], k);
  Groups groups(n);
  const Body& b = model.bodies.at(static_cast<std::size_t>(body));
  join_through_points(b.points, position, groups);
  bool held_any = false;
  std::unordered_map<int, std::vector<int>> members;
  for (int k = 0; k < n; ++k) members[groups.root(k)].push_back(k);
  for (const auto& [root, group] : members) {
    if (group.size() < 2) continue;  // a lone support turns freely
    const Vec3& origin = model.rest_position[frames[static_cast<std::size_t>(group.front())]];
    std::vector<Vec3> offsets;
    for (int k : group) offsets.push_back(model.rest_position[frames[static_cast<std::size_t>(k)]] - origin);
    std::vector<Vec3> moved;  // p x d: the rotations that move the group along a constrained axis
    for (const Vec3& p : span_basis(offsets))
      for (int d = 0; d < 3; ++d)
        if (translations[static_cast<std::size_t>(d)]) moved.push_back(p.cross(Vec3::Unit(d)));
    const std::vector<Vec3> held = span_basis(moved);
    std::array<bool, 3> axes = {false, false, false};
    if (!axes_of(held, axes)) {
      std::ostringstream s;
      s << "the " << group.size() << " constrained frames of '" << b.name << "' around " << describe(origin)
        << " lie on an oblique line or plane: the rotations that would move them along the constrained axes are"
        << " not about coordinate axes, which a constraint cannot hold; list the rotations to hold (rx, ry, rz)"
        << " in this constraint";
      throw std::invalid_argument(s.str());
    }
    for (int k : group) holds[static_cast<std::size_t>(k)] = axes;
    held_any = held_any || axes[0] || axes[1] || axes[2];
  }
  if (!held_any) holds.clear();
  return holds;
}

}  // namespace fascia
