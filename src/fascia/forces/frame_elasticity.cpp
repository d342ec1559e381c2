#include "fascia/forces/frame_elasticity.hpp"

#include <stdexcept>

#include "fascia/math/rotation.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

Mat69 strain_variation_map(const Mat3& F) {
  Mat69 L = Mat69::Zero();
  // vec index of dF(k, b) is 3 b + k.
  for (int k = 0; k < 3; ++k) {
    L(0, 0 + k) = F(k, 0);                          // dE11 = F_:1 . dF_:1
    L(1, 3 + k) = F(k, 1);                          // dE22
    L(2, 6 + k) = F(k, 2);                          // dE33
    L(3, 3 + k) = F(k, 0); L(3, 0 + k) = F(k, 1);   // 2 dE12 = F_:1.dF_:2 + F_:2.dF_:1
    L(4, 6 + k) = F(k, 1); L(4, 3 + k) = F(k, 2);   // 2 dE23
    L(5, 6 + k) = F(k, 0); L(5, 0 + k) = F(k, 2);   // 2 dE13
  }
  return L;
}

namespace {

/// The 9x9 matrix of \f$\delta F : (\Delta F S)\f$ on column-stacked vec(F): block (j, m) is S_jm I.
Mat9 stress_term(const Mat3& S) {
  Mat9 A = Mat9::Zero();
  for (int j = 0; j < 3; ++j)
    for (int m = 0; m < 3; ++m)
      for (int d = 0; d < 3; ++d) A(3 * j + d, 3 * m + d) = S(j, m);
  return A;
}

PointStress point_stress(const ConstitutiveLaw& law, const Mat3& H) {
  PointStress p;
  p.F = Mat3::Identity() + H;
  p.E = green_strain(H);
  p.S = law.stress(p.E);
  p.energy_density = law.energy(p.E);
  return p;
}

/// The 9x9 tangent \f$\mathbb{A}\f$ of one point for the given mode.
Mat9 point_tangent(const ConstitutiveLaw& law, const PointStress& ps, GeometricStiffness mode) {
  const Mat69 L = strain_variation_map(ps.F);
  Mat9 A = L.transpose() * law.tangent(ps.E) * L;
  if (mode != GeometricStiffness::Off) A += stress_term(ps.S);
  return A;
}

/// Rotational geometric block \f$G = \mathrm{sym}(T) - \mathrm{tr}(T) I\f$ of one entry.
Mat3 rotational_geometric_block(const Vec3& a, const Vec3& g, double w, const Mat3& C, const Mat3& P) {
  return rotation_hessian_of_trace((a * g.transpose() + w * C) * P.transpose());
}

/// Adds the Hessian of one integration point to the block matrix.
void add_point_hessian(const IntegrationTable& t, int s, const FrameRotations& r,
                       const ConstitutiveLaw& law, const PointStress& ps, double volume,
                       GeometricStiffness mode, const int* pair_block, BlockSparseMatrix& K,
                       std::vector<Mat96>& B, std::vector<Mat96>& AB) {
  const int first = t.begin(s);
  const int n = t.end(s) - first;
  const Mat9 A = point_tangent(law, ps, mode);
  B.resize(n);
  AB.resize(n);
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 a = lever_arm(t, e, r);
    B[k] = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], r.relative[t.frame[e]]);
    AB[k].noalias() = volume * A * B[k];
  }
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) K.block(pair_block[k * n + l]).noalias() += B[k].transpose() * AB[l];
  if (mode == GeometricStiffness::Off) return;
  const Mat3 P = ps.F * ps.S;
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    const Vec3 a = lever_arm(t, e, r);
    const Mat3& C = r.relative[t.frame[e]];
    Mat6& block = K.block(pair_block[k * n + k]);
    block.bottomRightCorner<3, 3>() += volume * rotational_geometric_block(a, t.gradient[e], t.weight[e], C, P);
    if (mode == GeometricStiffness::Full) {
      const Vec6 g = deformation_gradient_jacobian_transpose(a, t.gradient[e], t.weight[e], C, P);
      block.bottomRightCorner<3, 3>() -= 0.5 * volume * skew(g.tail<3>());
    }
  }
}

}  // namespace

void apply_elastic_hessian(const Model& model, const State& /*state*/, const FrameRotations& r,
                           GeometricStiffness mode, const VecX& x, VecX& y) {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("matrix-free stiffness is symmetric: use geometric_stiffness symmetric or off");
  for (const Body& body : model.bodies) {
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s) {
      const PointStress ps = point_stress(*body.law, displacement_gradient(t, s, r));
      const Mat9 A = point_tangent(*body.law, ps, mode);
      Mat3 dF = Mat3::Zero();
      for (int e = t.begin(s); e < t.end(s); ++e) {
        const int i = t.frame[e];
        const Vec3 dx = x.segment<3>(6 * i), dtheta = x.segment<3>(6 * i + 3);
        dF.noalias() += (dx + dtheta.cross(lever_arm(t, e, r))) * t.gradient[e].transpose();
        dF.noalias() += t.weight[e] * skew(dtheta) * r.relative[i];
      }
      Vec9 dP_vec = t.volume[s] * A * Eigen::Map<const Vec9>(dF.data());
      const Mat3 dP = Eigen::Map<const Mat3>(dP_vec.data());
      const Mat3 P = ps.F * ps.S;
      for (int e = t.begin(s); e < t.end(s); ++e) {
        const int i = t.frame[e];
        const Vec3 a = lever_arm(t, e, r);
        y.segment<6>(6 * i) +=
            deformation_gradient_jacobian_transpose(a, t.gradient[e], t.weight[e], r.relative[i], dP);
        if (mode != GeometricStiffness::Off)
          y.segment<3>(6 * i + 3) += t.volume[s] *
              rotational_geometric_block(a, t.gradient[e], t.weight[e], r.relative[i], P) * x.segment<3>(6 * i + 3);
      }
    }
  }
}

void add_elastic_hessian_diagonal(const Model& model, const State& /*state*/, const FrameRotations& r,
                                  GeometricStiffness mode, std::vector<Mat6>& blocks) {
  for (const Body& body : model.bodies) {
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s) {
      const PointStress ps = point_stress(*body.law, displacement_gradient(t, s, r));
      const Mat9 A = t.volume[s] * point_tangent(*body.law, ps, mode);
      const Mat3 P = ps.F * ps.S;
      for (int e = t.begin(s); e < t.end(s); ++e) {
        const int i = t.frame[e];
        const Vec3 a = lever_arm(t, e, r);
        const Mat96 B = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], r.relative[i]);
        blocks[i].noalias() += B.transpose() * A * B;
        if (mode != GeometricStiffness::Off)
          blocks[i].bottomRightCorner<3, 3>() += t.volume[s] *
              rotational_geometric_block(a, t.gradient[e], t.weight[e], r.relative[i], P);
      }
    }
  }
}

std::vector<std::vector<PointStress>> evaluate_point_stresses(const Model& model, const State& /*state*/,
                                                             const FrameRotations& rotations) {
  std::vector<std::vector<PointStress>> out(model.bodies.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    out[b].resize(body.points.size());
    for (int s = 0; s < body.points.size(); ++s)
      out[b][s] = point_stress(*body.law, displacement_gradient(body.points, s, rotations));
  }
  return out;
}

void evaluate_elasticity(const Model& model, const State& /*state*/, const FrameRotations& r,
                         const ElasticRequest& request) {
  std::vector<Mat96> B, AB;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s) {
      const PointStress ps = point_stress(*body.law, displacement_gradient(t, s, r));
      const double v = t.volume[s];
      if (request.energy) *request.energy += v * ps.energy_density;
      if (request.gradient) {
        const Mat3 P = ps.F * ps.S;
        for (int e = t.begin(s); e < t.end(s); ++e) {
          const int i = t.frame[e];
          const Vec6 contribution = v * deformation_gradient_jacobian_transpose(
                                           lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[i], P);
          request.gradient->segment<6>(6 * i) += contribution;
          if (request.gradient_magnitude) request.gradient_magnitude->segment<6>(6 * i) += contribution.cwiseAbs();
        }
      }
      if (request.hessian) {
        const int* pairs = request.pattern->pair_block[b].data() + request.pattern->pair_offset[b][s];
        add_point_hessian(t, s, r, *body.law, ps, v, request.geometric, pairs, *request.hessian, B, AB);
      }
    }
  }
}

}  // namespace fascia
